//! Proved enclosures of the true eigenfunction of a certified eigenvalue, at
//! named stations, and of the integrals of its modal data (generalised mass,
//! participation), docs/method.md §5.11.
//!
//! The eigenvalue λ1 is known to lie in a proved enclosure [a, b]. On the disc
//! |λ1 − c| ≤ r ⊇ [a, b] the two basis solutions Y_0, Y_1 of the conditions at
//! η = 0 are continued along the beam as Taylor models in λ1 (the same
//! continuation, station jumps and tail bounds as the determinant,
//! [`super::determinant_model`]), so at every station and for every λ1 of the
//! disc the true (φ, φ', φ'', φ''') of each lies in its model. At η = 1 the
//! 2×2 matrix F of the far end's conditions is singular at the true
//! eigenvalue; if a row (F_r0, F_r1) of it is proved nonzero on the disc,
//! F has rank one there and v = (F_r1, −F_r0) spans its null space, so the
//! eigenfunction is w = v_0 Y_0 + v_1 Y_1, unique up to a factor. Its values
//! at the stations, and ∫ q w² along the beam (each re-expansion step's
//! series times the exact moments of q, the step's tails bounded), are
//! enclosed by the Taylor-model arithmetic and then divided by the
//! normalising value, itself proved nonzero.

use super::continuation::{ContinuationStats, ModelFailure, State, StepLimit, StepSeries, continue_states_observed};
use super::tip::near_tip;
use crate::boundary::{
    End, Problem, apply_jump, beam_adjoint_jumps, beam_jumps, has_sharp_tip, initial_basis, stiffness_slope,
};
use crate::poly::{compose_affine, poly_derivative, poly_eval, poly_mul};
use crate::series::{
    CoefficientRing, PreparedWeight, TaylorModel, TaylorModelRing, Term, bound_add, bound_mul, bound_of,
};
use rug::float::Round;
use rug::{Float, Rational};
use std::cmp::Ordering;

/// A proved enclosure [lo, hi] of a real number, rounded outward.
///
/// ```
/// use amdm::certify::Enclosure;
/// use rug::{Float, Rational};
/// let e = Enclosure::new(Float::with_val(64, 1), Float::with_val(64, 2));
/// assert!(e.contains(&Rational::from((3, 2))) && !e.contains(&Rational::from(3)));
/// assert!(e.excludes_zero());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Enclosure {
    /// Lower bound.
    pub lo: Float,
    /// Upper bound.
    pub hi: Float,
}

impl Enclosure {
    /// [lo, hi]; `lo ≤ hi` is the caller's contract.
    pub fn new(lo: Float, hi: Float) -> Self {
        debug_assert!(lo <= hi, "an enclosure's lower bound above its upper");
        Enclosure { lo, hi }
    }

    /// Whether `x` lies in [lo, hi].
    pub fn contains(&self, x: &Rational) -> bool {
        self.lo <= *x && self.hi >= *x
    }

    /// Whether 0 lies outside [lo, hi] (the value's sign is proved).
    pub fn excludes_zero(&self) -> bool {
        self.lo > 0 || self.hi < 0
    }

    /// hi − lo, rounded up (64 bits).
    pub fn width(&self) -> Float {
        Float::with_val_round(64, &self.hi - &self.lo, Round::Up).0
    }

    /// The midpoint, to nearest at the bounds' precision (an estimate).
    pub fn midpoint(&self) -> Float {
        let prec = self.lo.prec().max(self.hi.prec());
        Float::with_val(prec, &self.lo + &self.hi) / 2u32
    }

    /// The enclosure of a Taylor model's values on its disc: a_0 ∓ (Σ_{k≥1}
    /// |a_k| + remainder), since |u| ≤ 1.
    pub(super) fn of_model(m: &TaylorModel, prec: u32) -> Self {
        let a0 = m.coeffs().first().cloned().unwrap_or_else(|| Float::new(prec));
        let mut spread = m.remainder().clone();
        for a in m.coeffs().iter().skip(1) {
            spread = bound_add(&spread, &a.as_abs());
        }
        Enclosure {
            lo: Float::with_val_round(prec, &a0 - &spread, Round::Down).0,
            hi: Float::with_val_round(prec, &a0 + &spread, Round::Up).0,
        }
    }

    fn endpoints<F>(&self, other: &Enclosure, op: F) -> Self
    where
        F: Fn(&Float, &Float, Round) -> Float,
    {
        let pairs = [
            (&self.lo, &other.lo),
            (&self.lo, &other.hi),
            (&self.hi, &other.lo),
            (&self.hi, &other.hi),
        ];
        let lo = pairs
            .iter()
            .map(|(a, b)| op(a, b, Round::Down))
            .fold(None, min_of)
            .expect("four");
        let hi = pairs
            .iter()
            .map(|(a, b)| op(a, b, Round::Up))
            .fold(None, max_of)
            .expect("four");
        Enclosure { lo, hi }
    }

    fn mul(&self, other: &Enclosure) -> Self {
        let prec = self.lo.prec().max(other.lo.prec());
        self.endpoints(other, |a, b, r| Float::with_val_round(prec, a * b, r).0)
    }

    /// self / other, or `None` unless other's sign is proved.
    pub(super) fn div(&self, other: &Enclosure) -> Option<Self> {
        if !other.excludes_zero() {
            return None;
        }
        let prec = self.lo.prec().max(other.lo.prec());
        Some(self.endpoints(other, |a, b, r| Float::with_val_round(prec, a / b, r).0))
    }

    fn scale(&self, s: &Rational) -> Self {
        let prec = self.lo.prec();
        let point = |r: Round| Float::with_val_round(prec, s, r).0;
        let s = Enclosure {
            lo: point(Round::Down),
            hi: point(Round::Up),
        };
        self.mul(&s)
    }

    fn add(&self, other: &Enclosure) -> Self {
        let prec = self.lo.prec().max(other.lo.prec());
        Enclosure {
            lo: Float::with_val_round(prec, &self.lo + &other.lo, Round::Down).0,
            hi: Float::with_val_round(prec, &self.hi + &other.hi, Round::Up).0,
        }
    }

    fn square(&self) -> Self {
        let m = self.mul(self);
        if self.lo <= 0 && self.hi >= 0 {
            let zero = Float::new(m.lo.prec());
            return Enclosure { lo: zero, hi: m.hi };
        }
        m
    }

    fn sqrt(&self) -> Option<Self> {
        if self.lo <= 0 {
            return None;
        }
        let prec = self.lo.prec();
        Some(Enclosure {
            lo: Float::with_val_round(prec, self.lo.sqrt_ref(), Round::Down).0,
            hi: Float::with_val_round(prec, self.hi.sqrt_ref(), Round::Up).0,
        })
    }

    fn neg(&self) -> Self {
        Enclosure {
            lo: Float::with_val(self.hi.prec(), -&self.hi),
            hi: Float::with_val(self.lo.prec(), -&self.lo),
        }
    }
}

fn min_of(acc: Option<Float>, x: Float) -> Option<Float> {
    Some(match acc {
        Some(a) if a.partial_cmp(&x) != Some(Ordering::Greater) => a,
        _ => x,
    })
}

fn max_of(acc: Option<Float>, x: Float) -> Option<Float> {
    Some(match acc {
        Some(a) if a.partial_cmp(&x) != Some(Ordering::Less) => a,
        _ => x,
    })
}

/// Which value of the eigenfunction is made 1 (or, for `Mass`, which makes the
/// generalised mass 1).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Normalisation {
    /// w(1) = 1: the nose, η = 1 (what loads and control models use).
    Nose,
    /// w(0) = 1: the base, η = 0.
    Base,
    /// w(η) = 1 at a station η.
    Station(Rational),
    /// The generalised mass is 1; the sign makes w(1) > 0 where that is proved.
    Mass,
}

/// Which side of a station a value belongs to, where the station's jump
/// conditions (docs/method.md §7: a point mass, a rotary inertia, a spring)
/// make φ'' or φ''' jump.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// No jump at the station (or an end of the beam, where the value is the
    /// beam's own).
    Only,
    /// Just aft of the station (η⁻, smaller η).
    Aft,
    /// Just forward of it (η⁺).
    Fore,
}

/// The enclosures of the normalised eigenfunction at one station.
#[derive(Clone, Debug)]
pub struct StationEnclosure {
    /// η of the station.
    pub at: Rational,
    /// Which side, where the values jump there.
    pub side: Side,
    /// w, w', w'', w''' (derivatives in η).
    pub values: [Enclosure; 4],
    /// The bending moment p w'' (in E I_ref per unit of the normalisation).
    pub moment: Enclosure,
    /// The shear (p w'')' + λ2 N w' of the jump conditions (docs/method.md §7).
    pub shear: Enclosure,
}

/// What [`enclose_eigenfunction`] proves about one mode.
#[derive(Clone, Debug)]
pub struct EigenfunctionEnclosure {
    /// The normalisation the values are under.
    pub normalisation: Normalisation,
    /// The stations asked for, in order of η (two entries where a station's
    /// values jump: aft, then fore).
    pub stations: Vec<StationEnclosure>,
    /// M = ∫ q w² dη + Σ m_k w(η_k)² + Σ J_k w'(η_k)² (in ρA_ref l).
    pub generalised_mass: Enclosure,
    /// L_t = ∫ q w dη + Σ m_k w(η_k): the participation in translation.
    pub translation_participation: Enclosure,
    /// L_r = ∫ q η w dη + Σ m_k η_k w(η_k) + Σ J_k w'(η_k): the
    /// participation in rotation about the base η = 0.
    pub rotation_participation: Enclosure,
    /// L_t²/M: the effective mass in translation (independent of the
    /// normalisation; 0 for an elastic mode of a free–free beam).
    pub effective_mass_translation: Enclosure,
    /// L_r²/M: the effective rotary inertia about the base.
    pub effective_mass_rotation: Enclosure,
    /// The left (adjoint) eigenfunction, when asked for.
    pub left: Option<LeftEigenfunction>,
    /// The working precision, bits.
    pub precision: u32,
}

/// The left eigenfunction ψ of the same eigenvalue: the adjoint problem's
/// (docs/method.md §5.11), normalised like w (with the mass normalisation,
/// ⟨ψ, w⟩ = 1).
#[derive(Clone, Debug)]
pub struct LeftEigenfunction {
    /// ψ, ψ′, ψ″, ψ‴, its moment and shear at the stations.
    pub stations: Vec<StationEnclosure>,
    /// ⟨ψ, w⟩ = ∫ q ψ w + Σ m_k ψ w + Σ J_k ψ′ w′: the bi-orthogonal
    /// generalised mass.
    pub biorthogonal_mass: Enclosure,
}

/// Why the eigenfunction could not be enclosed.
#[derive(Clone, Debug, PartialEq)]
pub enum EigenfunctionStop {
    /// A sharp or near-sharp tip: its Frobenius matching is not carried to
    /// stations yet.
    Tip,
    /// Sprung attachments (docs/method.md §7.6): their own unknowns are not
    /// carried into the eigenfunction yet.
    Sprung,
    /// The continuation failed (the same reasons as the determinant's).
    Model(ModelFailure),
    /// No row of the far end's 2×2 matrix was proved nonzero on the
    /// eigenvalue's disc (its enclosure too wide, or a double eigenvalue).
    EndRowsNotProvedNonzero,
    /// The normalising value w(η) at `at` (or the generalised mass, `None`)
    /// was not proved nonzero: the mode may have a node there.
    NormaliserNotProvedNonzero {
        /// η of the normalising station; `None` for the generalised mass.
        at: Option<Rational>,
    },
    /// A station outside [0, 1].
    StationOutsideBeam(Rational),
    /// The exported pieces whose distance is asked for do not run from
    /// η = 0 to η = 1 one after another (docs/method.md §5.11.1).
    PiecesDoNotCoverBeam,
    /// The left eigenfunction of the paper's Eq. (18) form, whose thrust term
    /// N φ″ is not formally self-adjoint: its adjoint is not formed.
    AdjointNotFormed,
}

impl std::fmt::Display for EigenfunctionStop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EigenfunctionStop::Tip => write!(f, "the mode shape at a sharp or near-sharp tip is not enclosed"),
            EigenfunctionStop::Sprung => write!(
                f,
                "the mode shape of a beam with sprung attachments is not enclosed yet"
            ),
            EigenfunctionStop::Model(m) => write!(f, "the continuation failed: {m:?}"),
            EigenfunctionStop::EndRowsNotProvedNonzero => write!(
                f,
                "the far end's conditions were not proved to have rank one on the eigenvalue's enclosure"
            ),
            EigenfunctionStop::NormaliserNotProvedNonzero { at: Some(at) } => write!(
                f,
                "w at η = {} was not proved nonzero (a node of the mode there?): it cannot be normalised to 1",
                Float::with_val(64, at).to_string_radix(10, Some(10))
            ),
            EigenfunctionStop::NormaliserNotProvedNonzero { at: None } => {
                write!(f, "the generalised mass was not proved positive")
            }
            EigenfunctionStop::AdjointNotFormed => {
                write!(
                    f,
                    "the left eigenfunction is formed for Eq. (17) only, not the paper's Eq. (18)"
                )
            }
            EigenfunctionStop::PiecesDoNotCoverBeam => {
                write!(
                    f,
                    "the exported pieces do not run from η = 0 to η = 1 one after another"
                )
            }
            EigenfunctionStop::StationOutsideBeam(at) => {
                write!(
                    f,
                    "station η = {} is outside the beam [0, 1]",
                    Float::with_val(64, at).to_string_radix(10, Some(10))
                )
            }
        }
    }
}

/// What to enclose: stations (η in [0, 1]), the normalisation, the working
/// precision and the cap on a step's order.
#[derive(Clone, Debug)]
pub struct EigenfunctionRequest {
    /// η of each station asked for.
    pub stations: Vec<Rational>,
    /// The normalisation.
    pub normalisation: Normalisation,
    /// Working precision, bits.
    pub precision: u32,
    /// Cap on the order of one re-expansion step.
    pub max_terms: usize,
    /// Also enclose the left eigenfunction (the adjoint problem's).
    pub left: bool,
}

/// The integrals along the beam of the two basis solutions: ∫ q Y_a Y_b
/// (I_00, I_01, I_11), ∫ q Y_a and ∫ q η Y_a.
struct Integrals {
    /// The pairs (a, b) whose ∫ q Y_a Y_b is formed.
    pairs: Vec<(usize, usize)>,
    products: Vec<TaylorModel>,
    first: [TaylorModel; 2],
    moment: [TaylorModel; 2],
}

fn term(poly: &TaylorModel) -> Term<'_, TaylorModel> {
    Term {
        weight: Rational::from(1),
        lambda1: false,
        lambda2: false,
        poly,
    }
}

pub(super) fn sum(ring: &TaylorModelRing, a: &TaylorModel, b: &TaylorModel) -> TaylorModel {
    ring.combine(&[term(a), term(b)])
}

/// ∫_0^1 f(t) t^k dt for k < `count`, times `h`, for a polynomial f: exact.
fn scaled_moments(f: &[Rational], h: &Rational, count: usize) -> Vec<Rational> {
    (0..count)
        .map(|k| {
            let mut s = Rational::new();
            for (l, c) in f.iter().enumerate() {
                s += Rational::from(c / (k + l + 1) as u64);
            }
            s * h
        })
        .collect()
}

/// h ∫_0^1 |f(t)| dt ≤ |h| Σ |f_l|/(l + 1).
fn abs_integral_bound(f: &[Rational], h: &Rational) -> Float {
    let mut s = Rational::new();
    for (l, c) in f.iter().enumerate() {
        s += Rational::from(c.abs_ref()) / (l as u64 + 1);
    }
    bound_of(&(s * Rational::from(h.abs_ref())))
}

/// How many leading terms of the step's series the integrals keep, and for
/// each solution a bound of the sup of the terms left out (Σ_{m≥n0} sup|C_m|,
/// as |t| ≤ 1): the terms are dropped from the end while what is left out
/// stays below 2^-(prec − 48) of the whole, since the values are wanted to 64
/// bits fewer than the models carry (modes::modal) and the integrals are
/// n0² in cost.
fn kept_terms(coeffs: &[Vec<TaylorModel>], prec: u32) -> (usize, Vec<Float>) {
    let n = coeffs.iter().map(Vec::len).max().unwrap_or(0);
    let sups: Vec<Vec<Float>> = coeffs
        .iter()
        .map(|c| c.iter().map(TaylorModel::sup_bound).collect())
        .collect();
    let totals: Vec<Float> = sups
        .iter()
        .map(|s| s.iter().fold(Float::new(64), |acc, x| bound_add(&acc, x)))
        .collect();
    let limits: Vec<Float> = totals
        .iter()
        .map(|t| Float::with_val(64, t >> (prec as i32 - 48)))
        .collect();
    let mut dropped = vec![Float::new(64); coeffs.len()];
    let mut keep = n;
    while keep > 1 {
        let next: Vec<Float> = sups
            .iter()
            .zip(&dropped)
            .map(|(s, d)| s.get(keep - 1).map_or(d.clone(), |x| bound_add(d, x)))
            .collect();
        if next.iter().zip(&limits).any(|(d, l)| d > l) {
            break;
        }
        dropped = next;
        keep -= 1;
    }
    (keep, dropped)
}

/// Σ_j weight_j · poly_j with prepared weights.
fn weighted_sum(ring: &TaylorModelRing, weights: &[PreparedWeight], polys: &[TaylorModel]) -> TaylorModel {
    debug_assert!(weights.len() >= polys.len());
    let refs: Vec<&TaylorModel> = polys.iter().collect();
    ring.combine_prepared(&weights[..refs.len()], &refs)
}

/// Σ_j a_j b_j of two lists of models.
fn dot(ring: &TaylorModelRing, a: &[TaylorModel], b: &[TaylorModel]) -> TaylorModel {
    let products: Vec<TaylorModel> = a.iter().zip(b).map(|(x, y)| ring.mul(x, y)).collect();
    let terms: Vec<Term<'_, TaylorModel>> = products.iter().map(term).collect();
    ring.combine(&terms)
}

impl Integrals {
    /// The integrals of the two basis solutions, and with `adjoint` those of
    /// the adjoint's two (solutions 2 and 3) against them.
    fn new(ring: &TaylorModelRing, adjoint: bool) -> Self {
        let zero = || ring.constant(&Rational::new());
        let mut pairs = vec![(0, 0), (0, 1), (1, 1)];
        if adjoint {
            pairs.extend([(2, 0), (2, 1), (3, 0), (3, 1)]);
        }
        Integrals {
            products: pairs.iter().map(|_| zero()).collect(),
            pairs,
            first: [zero(), zero()],
            moment: [zero(), zero()],
        }
    }

    /// ∫ q Y_a Y_b.
    fn product(&self, a: usize, b: usize) -> &TaylorModel {
        let k = self
            .pairs
            .iter()
            .position(|&p| p == (a, b) || p == (b, a))
            .expect("a pair that is integrated");
        &self.products[k]
    }

    /// Add one step's share: q on the step is q(c + h t), and the solutions
    /// are their series plus tails bounded by T_0 (docs/method.md §5.11).
    fn add_step(&mut self, ring: &TaylorModelRing, mass: &[Rational], step: &StepSeries<'_>) {
        let q = compose_affine(mass, step.centre, step.h);
        let eta_q = poly_mul(&q, &[step.centre.clone(), step.h.clone()]);
        // the terms past n0 are folded into the tails: Y_a = Σ_{m<n0} C_a,m t^m + e_a
        let (n, dropped) = kept_terms(step.coeffs, ring.prec);
        let coeffs: Vec<&[TaylorModel]> = step.coeffs.iter().map(|c| &c[..n]).collect();
        let prepare =
            |w: &[Rational]| -> Vec<PreparedWeight> { w.iter().map(|x| ring.prepare(x, false, false)).collect() };
        let mu = prepare(&scaled_moments(&q, step.h, 2 * n));
        let mu_eta = prepare(&scaled_moments(&eta_q, step.h, n));
        let q_abs = abs_integral_bound(&q, step.h);
        let eta_q_abs = abs_integral_bound(&eta_q, step.h);
        // z_b[j] = Σ_i h μ_{i+j} C_b,i
        // only the direct solutions 0 and 1 are ever the second of a pair
        let z: Vec<Vec<TaylorModel>> = coeffs[..2]
            .iter()
            .map(|c| (0..n).map(|j| weighted_sum(ring, &mu[j..j + n], c)).collect())
            .collect();
        let sup: Vec<Float> = coeffs
            .iter()
            .map(|c| c.iter().fold(Float::new(64), |s, m| bound_add(&s, &m.sup_bound())))
            .collect();
        let tails: Vec<Float> = step
            .tails
            .iter()
            .zip(&dropped)
            .map(|(t, d)| bound_add(&t[0], d))
            .collect();
        let tail: Vec<&Float> = tails.iter().collect();
        for (k, &(a, b)) in self.pairs.iter().enumerate() {
            let mut share = dot(ring, coeffs[a], &z[b]);
            // |∫q (Y_a + e_a)(Y_b + e_b) − ∫q Y_a Y_b| ≤ ∫|q| (S_a E_b + S_b E_a + E_a E_b)
            let cross = bound_add(
                &bound_add(&bound_mul(&sup[a], tail[b]), &bound_mul(&sup[b], tail[a])),
                &bound_mul(tail[a], tail[b]),
            );
            share.widen(&bound_mul(&q_abs, &cross));
            self.products[k] = sum(ring, &self.products[k], &share);
        }
        for (a, (c, t)) in coeffs.iter().zip(&tail).take(2).enumerate() {
            let mut first = weighted_sum(ring, &mu[..n], c);
            first.widen(&bound_mul(&q_abs, t));
            self.first[a] = sum(ring, &self.first[a], &first);
            let mut moment = weighted_sum(ring, &mu_eta, c);
            moment.widen(&bound_mul(&eta_q_abs, t));
            self.moment[a] = sum(ring, &self.moment[a], &moment);
        }
    }
}

/// A station's states of both basis solutions, with the side and the piece
/// whose p and N hold there.
pub(super) struct Recorded {
    pub(super) at: Rational,
    side: Side,
    piece: usize,
    pub(super) states: Vec<State>,
}

/// One re-expansion step of the two basis solutions as the continuation took
/// it ([`StepSeries`], owned): kept for the exported shape's distance
/// (docs/method.md §5.11.1).
pub(super) struct StoredStep {
    /// η at the start of the step.
    pub(super) centre: Rational,
    /// The step's signed length.
    pub(super) h: Rational,
    /// C_0..C_{n−1} of Y_0 and Y_1 in the step's variable t.
    pub(super) coeffs: [Vec<TaylorModel>; 2],
    /// T_0..T_3 of Y_0 and Y_1 (t-derivatives, every |t| ≤ 1 and λ1 of the disc).
    pub(super) tails: [[Float; 4]; 2],
}

impl StoredStep {
    fn of(step: &StepSeries<'_>) -> Self {
        StoredStep {
            centre: step.centre.clone(),
            h: step.h.clone(),
            coeffs: [step.coeffs[0].clone(), step.coeffs[1].clone()],
            tails: [step.tails[0].clone(), step.tails[1].clone()],
        }
    }
}

/// What the continuation along the beam does at each step besides carrying
/// the states: integrate (the modal data) or keep the steps (the distance of
/// an exported shape, which needs no integrals).
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Along {
    Integrate,
    KeepSteps,
}

/// The continuation's results: the states at η = 1, the recorded stations,
/// the integrals (zero unless integrated) and the kept steps (empty unless
/// kept).
pub(super) struct Continued {
    pub(super) end: Vec<State>,
    pub(super) recorded: Vec<Recorded>,
    integrals: Integrals,
    pub(super) steps: Vec<StoredStep>,
}

/// The disc of the models: centre the midpoint of [lo, hi], radius a power of
/// two at least half its width (and > 0).
pub(super) fn disc(lo: &Rational, hi: &Rational, prec: u32) -> (Rational, Rational) {
    let centre = Rational::from(lo + hi) / 2u32;
    let half = Rational::from(hi - lo) / 2u32;
    let floor = Rational::from(centre.abs_ref()) >> prec;
    let want = if half > floor {
        half
    } else {
        floor.max(Rational::from((1, 1u64 << 62)))
    };
    let mut r = Rational::from(1);
    while r < want {
        r *= 2u32;
    }
    while Rational::from(&r / 2u32) >= want {
        r /= 2u32;
    }
    (centre, r)
}

/// The continuation of both basis solutions over the beam, recording the
/// states at the requested stations and at every station with a mass or a
/// rotary inertia, and integrating along the way.
pub(super) fn continue_recording(
    problem: &Problem,
    ring: &TaylorModelRing,
    stations: &[Rational],
    max_terms: usize,
    adjoint: bool,
    along: Along,
) -> Result<Continued, ModelFailure> {
    let fact = [1u32, 1, 2, 6];
    let basis: Vec<State> = initial_basis(&problem.beam, &problem.left)
        .iter()
        .map(|c| std::array::from_fn(|k| ring.constant(&Rational::from(&c[k] * fact[k]))))
        .collect();
    // solutions 0, 1 of the problem; with `adjoint`, 2, 3 of its adjoint (the
    // same conditions at η = 0, docs/method.md §5.11)
    let mut states = basis.clone();
    if adjoint {
        states.extend(basis);
    }
    let direct = beam_jumps(&problem.beam);
    let dual = if adjoint {
        beam_adjoint_jumps(&problem.beam)
    } else {
        vec![None; direct.len()]
    };
    let jumps: Vec<bool> = direct
        .iter()
        .zip(&dual)
        .map(|(a, b)| a.is_some() || b.is_some())
        .collect();
    let model_stations = problem.beam.stations();
    let pieces = problem.beam.pieces();
    let odes = problem.piece_odes();
    let limit = StepLimit::for_cap(max_terms);
    let mut stats = ContinuationStats::default();
    let mut integrals = Integrals::new(ring, adjoint);
    let mut recorded = Vec::new();
    let mut steps = Vec::new();
    let wanted = |eta: &Rational| stations.iter().any(|s| s == eta);
    let carries_mass = |i: usize| {
        let s = &model_stations[i];
        s.mass != 0 || s.rotary_inertia != 0
    };
    let across = |states: Vec<State>, i: usize| -> Vec<State> {
        states
            .iter()
            .enumerate()
            .map(|(k, s)| match if k < 2 { &direct[i] } else { &dual[i] } {
                Some(j) => apply_jump(ring, j, s),
                None => s.clone(),
            })
            .collect()
    };
    states = across(states, 0);
    for (i, (piece, ode)) in pieces.iter().zip(&odes).enumerate() {
        let start = &piece.start;
        if (wanted(start) || carries_mass(i)) && (i == 0 || jumps[i]) {
            let side = if i == 0 { Side::Only } else { Side::Fore };
            recorded.push(Recorded {
                at: start.clone(),
                side,
                piece: i,
                states: states.clone(),
            });
        }
        let mut inner: Vec<&Rational> = stations.iter().filter(|s| *s > start && *s < &piece.end).collect();
        inner.sort();
        inner.dedup();
        let mut from = start.clone();
        for to in inner.into_iter().chain(std::iter::once(&piece.end)) {
            let mut observe = |step: StepSeries<'_>| match along {
                Along::Integrate => integrals.add_step(ring, &piece.mass, &step),
                Along::KeepSteps => steps.push(StoredStep::of(&step)),
            };
            states = continue_states_observed(ode, ring, states, [&from, to], limit, &mut stats, &mut observe)?;
            let at_end = *to == piece.end;
            if !at_end || wanted(to) || carries_mass(i + 1) {
                let last = i + 1 == pieces.len();
                let side = if at_end && !last && jumps[i + 1] {
                    Side::Aft
                } else {
                    Side::Only
                };
                recorded.push(Recorded {
                    at: to.clone(),
                    side,
                    piece: i,
                    states: states.clone(),
                });
            }
            from = to.clone();
        }
        states = across(states, i + 1);
    }
    Ok(Continued {
        end: states,
        recorded,
        integrals,
        steps,
    })
}

/// v = (F_r1, −F_r0) from a row r of the far end's matrix F proved nonzero.
pub(super) fn null_vector(problem: &Problem, ring: &TaylorModelRing, end: &[State]) -> Option<[TaylorModel; 2]> {
    let one = Rational::from(1);
    let rows = problem.right.rows(End::Right, &stiffness_slope(&problem.beam, &one));
    let prec = ring.prec;
    let mut best: Option<(Float, [TaylorModel; 2])> = None;
    for row in &rows {
        let f: Vec<TaylorModel> = end
            .iter()
            .map(|y| {
                let terms: Vec<Term<'_, TaylorModel>> = row
                    .iter()
                    .zip(y.iter())
                    .filter(|(w, _)| !w.is_zero())
                    .map(|(w, p)| Term {
                        weight: w.clone(),
                        lambda1: false,
                        lambda2: false,
                        poly: p,
                    })
                    .collect();
                ring.combine(&terms)
            })
            .collect();
        // the smallest |value| each entry is proved to keep
        let margin = f
            .iter()
            .map(|m| {
                let e = Enclosure::of_model(m, prec);
                if e.lo > 0 {
                    e.lo
                } else if e.hi < 0 {
                    Float::with_val(prec, -&e.hi)
                } else {
                    Float::new(prec)
                }
            })
            .fold(Float::new(prec), |a, b| if b > a { b } else { a });
        if margin > 0 && best.as_ref().is_none_or(|(m, _)| margin > *m) {
            let minus = ring.combine(&[Term {
                weight: Rational::from(-1),
                lambda1: false,
                lambda2: false,
                poly: &f[0],
            }]);
            best = Some((margin, [f[1].clone(), minus]));
        }
    }
    best.map(|(_, v)| v)
}

/// w = v_0 Y_0 + v_1 Y_1 at one station.
pub(super) fn combine_state(ring: &TaylorModelRing, v: &[TaylorModel; 2], states: &[State]) -> [TaylorModel; 4] {
    std::array::from_fn(|d| sum(ring, &ring.mul(&v[0], &states[0][d]), &ring.mul(&v[1], &states[1][d])))
}

/// The proved modal data of the eigenvalue λ1 ∈ \[`lambda1[0]`, `lambda1[1]`\]
/// (a certified enclosure holding exactly one eigenvalue) of `problem` at
/// λ2 = `lambda2`: the normalised eigenfunction at each station, its
/// generalised mass and participations (docs/method.md §5.11).
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::certify::{EigenfunctionRequest, Normalisation, enclose_eigenfunction};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// // the first free–free eigenvalue, (4.7300407448627040…)^4 = 500.5639…
/// let (lo, hi) = (Rational::from((5005639, 10000)), Rational::from((5005640, 10000)));
/// let request = EigenfunctionRequest {
///     stations: vec![Rational::new(), Rational::from((1, 2))],
///     normalisation: Normalisation::Nose,
///     precision: 96,
///     max_terms: 400,
///     left: false,
/// };
/// let e = enclose_eigenfunction(&p, &Rational::new(), [&lo, &hi], &request).unwrap();
/// // a symmetric mode: w(0) = w(1) = 1, and M = 1/4 for every mode of the free–free beam
/// assert!(e.stations[0].values[0].contains(&Rational::from(1)));
/// assert!(e.generalised_mass.contains(&Rational::from((1, 4))));
/// ```
///
/// # Errors
///
/// [`EigenfunctionStop`]: a sharp tip, a failed continuation, end rows or a
/// normalising value not proved nonzero, a station outside the beam.
pub fn enclose_eigenfunction(
    problem: &Problem,
    lambda2: &Rational,
    lambda1: [&Rational; 2],
    request: &EigenfunctionRequest,
) -> Result<EigenfunctionEnclosure, EigenfunctionStop> {
    if !problem.beam.sprung().is_empty() {
        return Err(EigenfunctionStop::Sprung);
    }
    if has_sharp_tip(problem) || near_tip(problem).is_some() {
        return Err(EigenfunctionStop::Tip);
    }
    if let Some(s) = request.stations.iter().find(|s| **s < 0 || **s > 1) {
        return Err(EigenfunctionStop::StationOutsideBeam(s.clone()));
    }
    let prec = request.precision;
    let mut stations = request.stations.clone();
    let normaliser = match &request.normalisation {
        Normalisation::Nose => Some(Rational::from(1)),
        Normalisation::Base => Some(Rational::new()),
        Normalisation::Station(at) => {
            if *at < 0 || *at > 1 {
                return Err(EigenfunctionStop::StationOutsideBeam(at.clone()));
            }
            Some(at.clone())
        }
        Normalisation::Mass => None,
    };
    stations.push(Rational::from(1));
    if let Some(at) = &normaliser {
        stations.push(at.clone());
    }
    if request.left && problem.model != crate::model::ThrustModel::Eq17 {
        return Err(EigenfunctionStop::AdjointNotFormed);
    }
    let (centre, radius) = disc(lambda1[0], lambda1[1], prec);
    let ring = TaylorModelRing::new(prec, 1, radius, lambda2.clone()).with_lambda1_centre(centre);
    let Continued {
        end,
        recorded,
        integrals,
        ..
    } = continue_recording(
        problem,
        &ring,
        &stations,
        request.max_terms,
        request.left,
        Along::Integrate,
    )
    .map_err(EigenfunctionStop::Model)?;
    let v = null_vector(problem, &ring, &end[..2]).ok_or(EigenfunctionStop::EndRowsNotProvedNonzero)?;
    let enclose = |v: &[TaylorModel; 2], offset: usize| -> Vec<[Enclosure; 4]> {
        recorded
            .iter()
            .map(|r| combine_state(&ring, v, &r.states[offset..offset + 2]).map(|m| Enclosure::of_model(&m, prec)))
            .collect()
    };
    let values = enclose(&v, 0);
    // M, L_t, L_r of the unnormalised w (TM arithmetic, then enclosures)
    let quadratic = |u: &[TaylorModel; 2], a0: usize| -> TaylorModel {
        let mut terms = Vec::new();
        let products: Vec<TaylorModel> = (0..2)
            .flat_map(|a| (0..2).map(move |b| (a, b)))
            .map(|(a, b)| ring.mul(&ring.mul(&u[a], &v[b]), integrals.product(a0 + a, b)))
            .collect();
        terms.extend(products.iter().map(term));
        ring.combine(&terms)
    };
    let lin = |pair: &[TaylorModel; 2]| sum(&ring, &ring.mul(&v[0], &pair[0]), &ring.mul(&v[1], &pair[1]));
    let point = point_terms(problem, &recorded, &values, &values);
    let mass = Enclosure::of_model(&quadratic(&v, 0), prec).add(&point.mass);
    let translation = Enclosure::of_model(&lin(&integrals.first), prec).add(&point.translation);
    let rotation = Enclosure::of_model(&lin(&integrals.moment), prec).add(&point.rotation);
    let norm = normaliser_value(&normaliser, &recorded, &values, || {
        let root = mass.sqrt()?;
        Some(if nose_value(&recorded, &values).hi < 0 {
            root.neg()
        } else {
            root
        })
    })?;
    let effective_t = translation.square().div(&mass);
    let effective_r = rotation.square().div(&mass);
    let not_positive = EigenfunctionStop::NormaliserNotProvedNonzero { at: None };
    let divide = |e: &Enclosure| e.div(&norm).expect("the normaliser's sign is proved");
    let stations_out = normalised_stations(problem, lambda2, request, &recorded, &values, &norm);
    let generalised_mass = mass.div(&norm.square()).ok_or(not_positive.clone())?;
    let left = if request.left {
        let u = null_vector(problem, &ring, &end[2..]).ok_or(EigenfunctionStop::EndRowsNotProvedNonzero)?;
        let dual = enclose(&u, 2);
        let point = point_terms(problem, &recorded, &dual, &values);
        let biorthogonal = Enclosure::of_model(&quadratic(&u, 2), prec).add(&point.mass);
        // ψ at the same station is 1; with the mass normalisation ⟨ψ, φ⟩ = 1
        let dual_norm = normaliser_value(&normaliser, &recorded, &dual, || biorthogonal.div(&norm))?;
        let both = norm.mul(&dual_norm);
        Some(LeftEigenfunction {
            stations: normalised_stations(problem, lambda2, request, &recorded, &dual, &dual_norm),
            biorthogonal_mass: biorthogonal.div(&both).ok_or(not_positive.clone())?,
        })
    } else {
        None
    };
    Ok(EigenfunctionEnclosure {
        normalisation: request.normalisation.clone(),
        stations: stations_out,
        generalised_mass,
        translation_participation: divide(&translation),
        rotation_participation: divide(&rotation),
        effective_mass_translation: effective_t.ok_or(not_positive.clone())?,
        effective_mass_rotation: effective_r.ok_or(not_positive)?,
        left,
        precision: prec,
    })
}

/// The point masses' and inertias' shares Σ m ψ w, Σ m w, Σ m η w + J w′
/// (each station once), for ψ = `left` and w = `right` at the records.
struct PointTerms {
    mass: Enclosure,
    translation: Enclosure,
    rotation: Enclosure,
}

fn point_terms(
    problem: &Problem,
    recorded: &[Recorded],
    left: &[[Enclosure; 4]],
    right: &[[Enclosure; 4]],
) -> PointTerms {
    let zero = || Enclosure::new(Float::new(64), Float::new(64));
    let mut out = PointTerms {
        mass: zero(),
        translation: zero(),
        rotation: zero(),
    };
    let mut counted: Vec<&Rational> = Vec::new();
    for ((r, psi), w) in recorded.iter().zip(left).zip(right) {
        if counted.contains(&&r.at) {
            continue;
        }
        let Some(st) = problem.beam.stations().iter().find(|s| s.at == r.at) else {
            continue;
        };
        if st.mass == 0 && st.rotary_inertia == 0 {
            continue;
        }
        counted.push(&r.at);
        out.mass = out
            .mass
            .add(&psi[0].mul(&w[0]).scale(&st.mass))
            .add(&psi[1].mul(&w[1]).scale(&st.rotary_inertia));
        out.translation = out.translation.add(&w[0].scale(&st.mass));
        out.rotation = out
            .rotation
            .add(&w[0].scale(&Rational::from(&st.mass * &st.at)))
            .add(&w[1].scale(&st.rotary_inertia));
    }
    out
}

fn nose_value<'a>(recorded: &[Recorded], values: &'a [[Enclosure; 4]]) -> &'a Enclosure {
    let nose = recorded.iter().position(|r| r.at == 1).expect("the nose is recorded");
    &values[nose][0]
}

/// The value that is made 1: w at the normalising station, proved nonzero, or
/// (no station: the mass normalisation) what `otherwise` gives.
fn normaliser_value(
    at: &Option<Rational>,
    recorded: &[Recorded],
    values: &[[Enclosure; 4]],
    otherwise: impl FnOnce() -> Option<Enclosure>,
) -> Result<Enclosure, EigenfunctionStop> {
    let n = match at {
        Some(at) => {
            let k = recorded
                .iter()
                .position(|r| r.at == *at)
                .expect("the normalising station is recorded");
            values[k][0].clone()
        }
        None => otherwise().ok_or(EigenfunctionStop::NormaliserNotProvedNonzero { at: None })?,
    };
    if !n.excludes_zero() {
        return Err(EigenfunctionStop::NormaliserNotProvedNonzero { at: at.clone() });
    }
    Ok(n)
}

/// The stations asked for, their values divided by `norm` (proved nonzero),
/// with the moment p w″ and the shear p′ w″ + p w‴ + λ2 N w′ of their side.
fn normalised_stations(
    problem: &Problem,
    lambda2: &Rational,
    request: &EigenfunctionRequest,
    recorded: &[Recorded],
    values: &[[Enclosure; 4]],
    norm: &Enclosure,
) -> Vec<StationEnclosure> {
    let pieces = problem.beam.pieces();
    let mut out: Vec<StationEnclosure> = Vec::new();
    for (r, val) in recorded.iter().zip(values) {
        if !request.stations.contains(&r.at) || out.iter().any(|s| s.at == r.at && s.side == r.side) {
            continue;
        }
        let w: [Enclosure; 4] = std::array::from_fn(|d| val[d].div(norm).expect("the normaliser's sign is proved"));
        let piece = &pieces[r.piece];
        let p = poly_eval(&piece.stiffness, &r.at);
        let dp = poly_eval(&poly_derivative(&piece.stiffness), &r.at);
        let axial = Rational::from(lambda2 * &poly_eval(&piece.axial, &r.at));
        let moment = w[2].scale(&p);
        let shear = w[2].scale(&dp).add(&w[3].scale(&p)).add(&w[1].scale(&axial));
        out.push(StationEnclosure {
            at: r.at.clone(),
            side: r.side,
            values: w,
            moment,
            shear,
        });
    }
    out.sort_by(|a, b| {
        a.at.cmp(&b.at)
            .then((a.side == Side::Fore).cmp(&(b.side == Side::Fore)))
    });
    out
}
