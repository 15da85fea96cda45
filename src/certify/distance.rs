//! A proved sup-norm distance between an exported piecewise polynomial and
//! the true normalised eigenfunction, and between their first three
//! derivatives, on each piece (docs/method.md §5.11.1).
//!
//! The two basis solutions are continued over the eigenvalue's disc as for
//! the modal data (§5.11), stopping at every boundary of the exported pieces,
//! and every re-expansion step's series is kept. On a step η = c + h s,
//! 0 ≤ s ≤ 1, the true eigenfunction normalised by its value at η_N is
//! w = Σ_m E_m s^m + e, where E_m ∋ (v_0 C_{0,m} + v_1 C_{1,m})(λ*)/N(λ*)
//! is enclosed from the Taylor models and |e^(k)| ≤ (|v_0| T_{0,k} +
//! |v_1| T_{1,k})/|N|. The exported polynomial, rewritten exactly in s, has
//! coefficients p_m, and
//!
//! ```text
//! sup |P^(k) − w^(k)| ≤ h^-k [ Σ m^(k) |p_m − mid E_m|      (the exported series and its rounding)
//!                             + Σ m^(k) rad E_m              (λ1 over its enclosure, null vector, normaliser)
//!                             + (|v_0| T_0,k + |v_1| T_1,k)/|N| ]  (the true series' tail)
//! ```
//!
//! with m^(k) = m(m − 1)…(m − k + 1); each of the three is one function here.

use super::eigenfunction::{
    Along, EigenfunctionStop, Enclosure, StoredStep, combine_state, continue_recording, disc, null_vector, sum,
};
use super::tip::near_tip;
use crate::boundary::{Problem, has_sharp_tip};
use crate::poly::compose_affine;
use crate::series::{CoefficientRing, TaylorModel, TaylorModelRing, bound_add, bound_mul, bound_of};
use rug::float::Round;
use rug::{Float, Rational};

/// One exported piece: P(t) = Σ_m `coefficients[m]` t^m on
/// η = `start` + (`end` − `start`) t, 0 ≤ t ≤ 1.
#[derive(Clone, Debug)]
pub struct ExportedPiece {
    /// η at t = 0.
    pub start: Rational,
    /// η at t = 1 (> `start`).
    pub end: Rational,
    /// The coefficients in t, exact (the decimals exported, read back exactly).
    pub coefficients: Vec<Rational>,
}

/// The three parts of a piece's bound, each for k = 0..3 (η-derivatives),
/// rounded up; their sum is [`PieceDistance::bound`].
#[derive(Clone, Debug)]
pub struct DistanceParts {
    /// h^-k Σ m^(k) |p_m − mid E_m|: the exported polynomial against the
    /// true series' enclosed coefficients (its own truncation, the rounding
    /// of its coefficients and its λ1 against the disc's centre).
    pub series: [Float; 4],
    /// h^-k Σ m^(k) rad E_m: λ1 over its enclosure, with the null vector and
    /// the normaliser taken over it.
    pub spread: [Float; 4],
    /// h^-k (|v_0| T_0,k + |v_1| T_1,k)/|N|: the tail of the true solution's
    /// series on each step.
    pub tail: [Float; 4],
}

/// The proved distance on one exported piece.
#[derive(Clone, Debug)]
pub struct PieceDistance {
    /// η at the piece's start.
    pub start: Rational,
    /// η at its end.
    pub end: Rational,
    /// δ_k ≥ sup over the piece of |P^(k) − w^(k)| (η-derivatives), k = 0..3.
    pub bound: [Float; 4],
    /// The largest of each part over the piece's steps (the bound is the
    /// largest sum, so it may be below the sum of these).
    pub parts: DistanceParts,
}

/// What [`exported_shape_distance`] is asked for.
#[derive(Clone, Debug)]
pub struct DistanceRequest {
    /// η_N, where the true eigenfunction (and, by the caller, the exported
    /// polynomial) is 1: 1 for the nose.
    pub normalised_at: Rational,
    /// Working precision of the models, bits.
    pub precision: u32,
    /// Cap on the order of one re-expansion step.
    pub max_terms: usize,
    /// At most this many leading terms of the true series are compared term
    /// by term on each step; the terms past it are folded into the tail
    /// (Σ_{m ≥ kept} m^(k) sup|C_m| added to T_k): a coarser, cheaper bound.
    /// `None` compares all of them.
    pub kept_terms: Option<usize>,
}

/// The proved distance between the exported `pieces` (which must run from
/// η = 0 to η = 1 one after another) and the true eigenfunction of the
/// eigenvalue λ1 ∈ \[`lambda1[0]`, `lambda1[1]`\] (a certified enclosure
/// holding exactly one eigenvalue) of `problem` at λ2 = `lambda2`,
/// normalised to 1 at `request.normalised_at` (docs/method.md §5.11.1).
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::certify::{DistanceRequest, ExportedPiece, exported_shape_distance};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// let (lo, hi) = (Rational::from((5005639, 10000)), Rational::from((5005640, 10000)));
/// // a crude shape: the constant 1 (the mode's w runs from 1 at η = 0 through
/// // about −0.61 at η = 1/2 back to 1 at the nose)
/// let piece = ExportedPiece { start: Rational::new(), end: Rational::from(1), coefficients: vec![Rational::from(1)] };
/// let request = DistanceRequest { normalised_at: Rational::from(1), precision: 96, max_terms: 400, kept_terms: None };
/// let d = exported_shape_distance(&p, &Rational::new(), [&lo, &hi], &[piece], &request).unwrap();
/// // at least the true distance sup|1 − w| ≈ 1.61; the comparison goes term
/// // by term on each step, so it is loose for a shape this far off (about
/// // 55 here; an exported shape's δ is tight, tests/mode_export.rs)
/// assert!(d[0].bound[0] > 1.61 && d[0].bound[0] < 100, "{:?}", d[0].bound);
/// ```
///
/// # Errors
///
/// [`EigenfunctionStop`]: a sharp or near-sharp tip, pieces that do not
/// cover [0, 1], a failed continuation, end rows or the normalising value not
/// proved nonzero.
pub fn exported_shape_distance(
    problem: &Problem,
    lambda2: &Rational,
    lambda1: [&Rational; 2],
    pieces: &[ExportedPiece],
    request: &DistanceRequest,
) -> Result<Vec<PieceDistance>, EigenfunctionStop> {
    if has_sharp_tip(problem) || near_tip(problem).is_some() {
        return Err(EigenfunctionStop::Tip);
    }
    if !covers_beam(pieces) {
        return Err(EigenfunctionStop::PiecesDoNotCoverBeam);
    }
    let at = &request.normalised_at;
    if *at < 0 || *at > 1 {
        return Err(EigenfunctionStop::StationOutsideBeam(at.clone()));
    }
    let prec = request.precision;
    let mut stations: Vec<Rational> = pieces.iter().map(|p| p.start.clone()).collect();
    stations.push(Rational::from(1));
    stations.push(at.clone());
    let (centre, radius) = disc(lambda1[0], lambda1[1], prec);
    let ring = TaylorModelRing::new(prec, 1, radius, lambda2.clone()).with_lambda1_centre(centre);
    let run = continue_recording(problem, &ring, &stations, request.max_terms, false, Along::KeepSteps)
        .map_err(EigenfunctionStop::Model)?;
    let v = null_vector(problem, &ring, &run.end[..2]).ok_or(EigenfunctionStop::EndRowsNotProvedNonzero)?;
    let k = run
        .recorded
        .iter()
        .position(|r| r.at == *at)
        .expect("the normalising station is recorded");
    let norm = Enclosure::of_model(&combine_state(&ring, &v, &run.recorded[k].states[..2])[0], prec);
    let Some(norm_min) = smallest_magnitude(&norm) else {
        return Err(EigenfunctionStop::NormaliserNotProvedNonzero { at: Some(at.clone()) });
    };
    let weights = [v[0].sup_bound(), v[1].sup_bound()];
    let mut out: Vec<PieceDistance> = pieces.iter().map(PieceDistance::zero).collect();
    for step in &run.steps {
        let end = Rational::from(&step.centre + &step.h);
        let i = pieces
            .iter()
            .position(|p| p.start <= step.centre && end <= p.end)
            .expect("the steps stop at every piece's boundary");
        let exported = exported_on_step(&pieces[i], step);
        let folded;
        let step = match request.kept_terms {
            Some(kept) => {
                folded = fold_terms(step, kept);
                &folded
            }
            None => step,
        };
        let truth = true_coefficients(&ring, &v, step, &norm, prec);
        let scale = step_scales(&step.h);
        let parts = DistanceParts {
            series: std::array::from_fn(|d| bound_mul(&series_part(&exported, &truth, d), &scale[d])),
            spread: std::array::from_fn(|d| bound_mul(&spread_part(&truth, d), &scale[d])),
            tail: std::array::from_fn(|d| bound_mul(&tail_part(&weights, &step.tails, &norm_min, d), &scale[d])),
        };
        out[i].take(&parts);
    }
    Ok(out)
}

/// Whether the pieces run from 0 to 1, each starting where the last ended.
fn covers_beam(pieces: &[ExportedPiece]) -> bool {
    let (Some(first), Some(last)) = (pieces.first(), pieces.last()) else {
        return false;
    };
    first.start == 0
        && last.end == 1
        && pieces.iter().all(|p| p.start < p.end)
        && pieces.windows(2).all(|w| w[0].end == w[1].start)
}

/// min |x| over a proved nonzero enclosure (rounded down: its bounds are
/// exact), or `None` where 0 is not excluded.
fn smallest_magnitude(e: &Enclosure) -> Option<Float> {
    if e.lo > 0 {
        Some(e.lo.clone())
    } else if e.hi < 0 {
        Some(Float::with_val(e.hi.prec(), -&e.hi))
    } else {
        None
    }
}

/// The step with at most `kept` terms of each series, the rest folded into
/// its tails: |Σ_{m≥kept} C_m^(k)-th derivative| ≤ Σ_{m≥kept} m^(k) sup|C_m|
/// at |s| ≤ 1.
fn fold_terms(step: &StoredStep, kept: usize) -> StoredStep {
    let n = step.coeffs[0].len().min(step.coeffs[1].len());
    let kept = kept.min(n);
    let tails: [[Float; 4]; 2] = std::array::from_fn(|a| {
        std::array::from_fn(|d| {
            step.coeffs[a][kept..]
                .iter()
                .enumerate()
                .fold(step.tails[a][d].clone(), |acc, (j, c)| {
                    bound_add(&acc, &bound_mul(&falling_factorial(kept + j, d), &c.sup_bound()))
                })
        })
    });
    StoredStep {
        centre: step.centre.clone(),
        h: step.h.clone(),
        coeffs: std::array::from_fn(|a| step.coeffs[a][..kept].to_vec()),
        tails,
    }
}

/// The exported polynomial rewritten exactly in the step's variable s:
/// η = c + h s is t = (c − a)/L + (h/L) s on the piece [a, a + L].
fn exported_on_step(piece: &ExportedPiece, step: &StoredStep) -> Vec<Rational> {
    let length = Rational::from(&piece.end - &piece.start);
    let shift = Rational::from(&step.centre - &piece.start) / &length;
    let scale = Rational::from(&step.h / &length);
    compose_affine(&piece.coefficients, &shift, &scale)
}

/// E_m ∋ (v_0 C_{0,m} + v_1 C_{1,m})(λ*)/N(λ*): each model enclosed over the
/// disc, divided by the normaliser's enclosure (proved nonzero).
fn true_coefficients(
    ring: &TaylorModelRing,
    v: &[TaylorModel; 2],
    step: &StoredStep,
    norm: &Enclosure,
    prec: u32,
) -> Vec<Enclosure> {
    let [c0, c1] = &step.coeffs;
    c0.iter()
        .zip(c1)
        .map(|(a, b)| {
            let m = sum(ring, &ring.mul(&v[0], a), &ring.mul(&v[1], b));
            Enclosure::of_model(&m, prec)
                .div(norm)
                .expect("the normaliser's sign is proved")
        })
        .collect()
}

/// m^(d) = m(m − 1)…(m − d + 1), the factor the d-th derivative puts on
/// s^m at |s| ≤ 1.
fn falling_factorial(m: usize, d: usize) -> Float {
    let f: u64 = (0..d).map(|j| m.saturating_sub(j) as u64).product();
    Float::with_val(64, f)
}

/// Σ_m m^(d) |p_m − mid E_m| (missing entries are 0), rounded up: the
/// exported series against the centre of the true one's coefficients.
fn series_part(exported: &[Rational], truth: &[Enclosure], d: usize) -> Float {
    let n = exported.len().max(truth.len());
    let zero = Rational::new();
    (d..n).fold(Float::new(64), |acc, m| {
        let p = exported.get(m).unwrap_or(&zero);
        let mid = truth
            .get(m)
            .map_or_else(Rational::new, |e| e.midpoint().to_rational().expect("finite"));
        bound_add(
            &acc,
            &bound_mul(&falling_factorial(m, d), &bound_of(&Rational::from(p - &mid).abs())),
        )
    })
}

/// Σ_m m^(d) rad E_m, rad = max(hi − mid, mid − lo) rounded up: how far the
/// true coefficients may lie from the centres.
fn spread_part(truth: &[Enclosure], d: usize) -> Float {
    truth.iter().enumerate().skip(d).fold(Float::new(64), |acc, (m, e)| {
        let mid = e.midpoint();
        let up = |a: &Float, b: &Float| Float::with_val_round(64, a - b, Round::Up).0;
        let rad = up(&e.hi, &mid).max(&up(&mid, &e.lo));
        bound_add(&acc, &bound_mul(&falling_factorial(m, d), &rad))
    })
}

/// (sup|v_0| T_{0,d} + sup|v_1| T_{1,d}) / min|N|, rounded up: the d-th
/// s-derivative of the true eigenfunction's series tail on the step.
fn tail_part(weights: &[Float; 2], tails: &[[Float; 4]; 2], norm_min: &Float, d: usize) -> Float {
    let sum = bound_add(
        &bound_mul(&weights[0], &tails[0][d]),
        &bound_mul(&weights[1], &tails[1][d]),
    );
    Float::with_val_round(64, &sum / norm_min, Round::Up).0
}

/// |h|^-d for d = 0..3, rounded up: s-derivatives to η-derivatives.
fn step_scales(h: &Rational) -> [Float; 4] {
    let inv = Rational::from(h.abs_ref()).recip();
    let mut power = Rational::from(1);
    std::array::from_fn(|_| {
        let out = bound_of(&power);
        power *= &inv;
        out
    })
}

impl PieceDistance {
    fn zero(p: &ExportedPiece) -> Self {
        let zeros = || std::array::from_fn(|_| Float::new(64));
        PieceDistance {
            start: p.start.clone(),
            end: p.end.clone(),
            bound: zeros(),
            parts: DistanceParts {
                series: zeros(),
                spread: zeros(),
                tail: zeros(),
            },
        }
    }

    /// One step's parts: the piece's bound is the largest step's sum.
    fn take(&mut self, parts: &DistanceParts) {
        for d in 0..4 {
            let sum = bound_add(&bound_add(&parts.series[d], &parts.spread[d]), &parts.tail[d]);
            raise(&mut self.bound[d], &sum);
            raise(&mut self.parts.series[d], &parts.series[d]);
            raise(&mut self.parts.spread[d], &parts.spread[d]);
            raise(&mut self.parts.tail[d], &parts.tail[d]);
        }
    }
}

fn raise(x: &mut Float, y: &Float) {
    if *y > *x {
        *x = y.clone();
    }
}
