//! The certified solver: enclosures of the true eigenvalues of Eq. (17), with
//! the mode index proved (docs/method.md §5).
//!
//! A pass fixes Λ (the λ1 range), the working precision and the λ1-degree c,
//! builds the Taylor model of D on |λ1| ≤ Λ ([`super::enclosure`]) and proves
//! its roots ([`super::proof`]).  A coarse pass finds Λ ≈ 2–4 λ_K; the fine
//! passes raise the precision (and with it the series orders, which follow
//! the tolerance 2^-prec) until every enclosure is as narrow as the digits
//! asked.  What is printed as certified is what the last pass proved.

use super::continuation::{ContinuationStats, ModelFailure};
pub use super::degree::choose_degree;
use super::degree::{distributed_wave_length, phase_root, second_order, wave_length_of};
use super::enclosure::determinant_model;
use super::local::{
    LocalModel, LocalRefinement, model_cost, predicted_local_cost, refine_eigenvalue, refine_in_bracket,
};
use super::proof::{
    ProvedRoot, RootProof, Spectrum, number_spectrum, prove_roots, prove_spectrum, real_by_theorem,
    spectrum_by_theorem, spectrum_of,
};
use super::stop::ProofStop;
use crate::boundary::has_sharp_tip;
use crate::boundary::{EndCondition, Problem, zero_root_order};
use crate::error::{AmdmError, Message, Parameter, Result};
use crate::limits::{MAX_DIGITS, MAX_TERMS, check_modes_and_digits};
use crate::roots::RootBounds;
use crate::series::{TaylorModel, TaylorModelRing};
use rug::float::Round;
use rug::ops::Pow;
use rug::{Float, Rational};

/// Default cap on the order of one re-expansion step, the largest accepted
/// ([`crate::limits::MAX_STEP_TERMS`]): on the rocket 300 digits need ≈ 340
/// terms per step and 1000 digits ≈ 1030; a step that would pass it is
/// shortened ([`StepLimit::for_cap`](crate::certify::StepLimit::for_cap)).
pub const DEFAULT_MAX_STEP_TERMS: usize = crate::limits::MAX_STEP_TERMS;
/// Most digits the certified path accepts ([`crate::limits::MAX_CERTIFIED_DIGITS`]):
/// 1000 digits of the rocket's three lowest modes take about 9 s on the
/// reference machine, on local models about each eigenvalue (docs/method.md
/// §5.10).
pub const MAX_CERTIFIED_DIGITS: u32 = crate::limits::MAX_CERTIFIED_DIGITS;
/// Passes at rising precision before giving up.
const MAX_PASSES: usize = 4;
/// Bits a fine pass carries beyond the deficit the pass before measured: the
/// rounding of the long re-expansion steps (docs/method.md §5.2) and of the
/// determinant eats a few, and the enclosures must come out narrower than the
/// digits asked, not just as narrow.  44, not the 28 of
/// [`ANSWER_MARGIN_BITS`]: with 28, the fine passes that replaced local
/// models (a first range and a cost model that chose them) gave 30-digit
/// enclosures up to 8 times wider than the recorded ones, not inside them.
const FINE_MARGIN_BITS: u32 = 44;

/// A pass is the answer, with no fine pass after it, when every root is
/// this many bits narrower than the digits asked: as narrow as a fine pass
/// of old would make it.  A pass that only just reaches the digits may be
/// wider than the enclosure a fine pass would give.
const ANSWER_MARGIN_BITS: u32 = 28;

/// The λ1-degree of a local model, for the route's predictions (the local
/// models measured had c = 3 to 9).
const LOCAL_DEGREE: usize = 4;
/// The proofs cover u = λ1/Λ ∈ [0, 7/8] (Cauchy's estimate degrades near 1).
const U_END: (u32, u32) = (7, 8);

/// What to certify.
#[derive(Clone, Debug)]
pub struct CertifyOptions {
    /// Number of flexible modes, from the lowest.
    pub modes: usize,
    /// Significant digits of each Ω enclosure.
    pub digits: u32,
    /// Cap on the order n of one re-expansion step.
    pub max_terms: usize,
    /// A fixed λ1-degree c of the Taylor models (`None`: chosen).
    pub lambda1_degree: Option<usize>,
    /// When to stop the request from outside: a cancel flag or a deadline
    /// (default: never), checked at every re-expansion step.
    pub cancellation: super::Cancellation,
}

impl Default for CertifyOptions {
    /// What `amdm solve` certifies by default: 3 modes, 20 digits, steps of
    /// at most [`DEFAULT_MAX_STEP_TERMS`] terms, c chosen.
    ///
    /// ```
    /// let o = amdm::certify::CertifyOptions::default();
    /// assert_eq!((o.modes, o.digits, o.max_terms), (3, 20, 1400));
    /// ```
    fn default() -> Self {
        CertifyOptions {
            modes: 3,
            digits: 20,
            max_terms: DEFAULT_MAX_STEP_TERMS,
            lambda1_degree: None,
            cancellation: super::Cancellation::never(),
        }
    }
}

/// One eigenvalue with its certificate status.
#[derive(Clone, Debug)]
pub struct CertifiedMode {
    /// Its number in the spectrum (docs/method.md §5.7).
    pub index: usize,
    /// Enclosures of λ1 and Ω.
    pub bounds: RootBounds,
    /// Whether the enclosure is proved to the digits asked (a certificate).
    pub certified: bool,
    /// Why it is not certified (`None` when it is).
    pub reason: Option<NotCertifiedReason>,
}

/// Why a mode carries no certificate.
///
/// ```
/// use amdm::certify::NotCertifiedReason;
/// let r = NotCertifiedReason::EnclosureTooWide { digits: 20, passes: 4, precision: 256 };
/// assert_eq!(
///     r.to_string(),
///     "the proved enclosure is wider than 20 digits within 4 passes (precision 256 bits)"
/// );
/// ```
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum NotCertifiedReason {
    /// The root is proved, but its enclosure stayed wider than `digits`
    /// digits in every pass.
    EnclosureTooWide {
        /// Digits asked.
        digits: u32,
        /// Passes made.
        passes: usize,
        /// Working precision of the last pass (bits).
        precision: u32,
    },
    /// The proof did not reach the mode; its value is an estimate of the
    /// plain AMDM series at order `terms` (Eq. 37 met or not).
    EstimatedByPlainSeries {
        /// Two successive orders agreed to the digits asked.
        converged: bool,
        /// The order n of the estimate.
        terms: usize,
        /// Why the certified path stopped.
        stopped: ProofStop,
    },
}

impl NotCertifiedReason {
    /// The sentence, with the parameters it names kept as [`Parameter`]s
    /// (a front end names them its own way, [`Message::render`]).
    pub fn message(&self) -> Message {
        match self {
            NotCertifiedReason::EnclosureTooWide {
                digits,
                passes,
                precision,
            } => Message::text(format!(
                "the proved enclosure is wider than {digits} digits within {passes} passes (precision {precision} bits)"
            )),
            NotCertifiedReason::EstimatedByPlainSeries {
                converged,
                terms,
                stopped,
            } => {
                let status = if *converged { "converged" } else { "NOT converged" };
                Message::text(format!(
                    "estimated by the plain AMDM series ({status} at n = {terms}); no certificate: "
                ))
                .then_message(stopped.message())
            }
        }
    }
}

impl std::fmt::Display for NotCertifiedReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.message().fmt(f)
    }
}

/// The truncation bound and the parameters of the pass that proved the result.
#[derive(Clone, Debug)]
pub struct TruncationBound {
    /// E: |D/λ1^k − P| ≤ E on |λ1| ≤ Λ (λ1 scaled to u = λ1/Λ), all truncations
    /// and roundings included.
    pub bound: Rational,
    /// Σ|p_k|, the scale of P, for reading E relatively.
    pub scale: Rational,
    /// Λ.
    pub lambda1_range: Rational,
    /// c: the λ1-degree of the polynomial part P.
    pub lambda1_degree: usize,
    /// Working precision of the pass, bits.
    pub precision: u32,
    /// Re-expansion steps along the beam.
    pub steps: usize,
    /// Largest series order n used in one step.
    pub max_terms: usize,
    /// Series terms summed over all steps.
    pub total_terms: usize,
    /// Order k of the rigid-body root λ1 = 0 divided out (proved exactly).
    pub rigid_modes: usize,
    /// Whether the beam ends in a sharp tip (Frobenius expansion at η = 1).
    pub sharp_tip: bool,
    /// The local models on which the eigenvalues were narrowed after this
    /// pass proved their count and brackets (docs/method.md §5.10); `None`
    /// when this pass's model itself gave the enclosures.
    pub local: Option<LocalRefinement>,
}

/// Result of [`certify`].
#[derive(Clone, Debug)]
pub struct Certificate {
    /// The number of modes asked for.
    pub requested: usize,
    /// The modes, from the lowest, certified or labelled with the reason.
    pub modes: Vec<CertifiedMode>,
    /// Why modes beyond the certified ones are missing, or why the result is
    /// incomplete (`None`: nothing stopped the proof); always given when
    /// fewer modes than requested are listed.
    pub stopped: Option<ProofStop>,
    /// The truncation bound of the pass that proved them.
    pub truncation: TruncationBound,
    /// Passes made (coarse and fine).
    pub passes: usize,
    /// The Taylor model of D(Λu) the proof ran on (λ1^k not divided out),
    /// for callers that need more than the real roots (complex pairs).
    pub determinant: Option<TaylorModel>,
    /// The negative eigenvalues and the complex pairs of the same proof, and
    /// the count that numbers them with `modes` (docs/method.md §5.7).
    pub spectrum: Option<Spectrum>,
}

impl Certificate {
    /// Whether every number 1..=`requested` of the one numbering
    /// (docs/method.md §5.7) belongs to a real eigenvalue, positive or
    /// negative, or to a complex pair, whose enclosure is certified to the
    /// digits asked (a pair's by Rouché on a small disc, docs/method.md
    /// §5.12); a number no listed eigenvalue holds is not.
    pub fn modes_certified(&self) -> bool {
        let mut held = vec![false; self.requested];
        let mut hold = |index: usize, certified: bool| {
            if certified && (1..=self.requested).contains(&index) {
                held[index - 1] = true;
            }
        };
        for m in &self.modes {
            hold(m.index, m.certified);
        }
        if let Some(sp) = &self.spectrum {
            for n in &sp.negative {
                hold(n.index, n.certified);
            }
            // a pair holds its two numbers when its enclosure is proved to
            // the digits asked (docs/method.md §5.12)
            for p in &sp.pairs {
                let enclosed = p.enclosure.as_ref().is_ok_and(|e| e.certified);
                hold(p.index, enclosed);
                hold(p.index + 1, enclosed);
            }
        }
        held.iter().all(|h| *h)
    }

    /// Whether the rest of the spectrum in the disc is proved: no other
    /// negative eigenvalue in the range, and the count of complex pairs, so
    /// that the numbering of every listed eigenvalue is proved.
    pub fn spectrum_certified(&self) -> bool {
        self.spectrum.as_ref().is_some_and(Spectrum::numbering_proved)
    }

    /// Whether everything asked is certified: [`Certificate::modes_certified`]
    /// and [`Certificate::spectrum_certified`].
    pub fn complete(&self) -> bool {
        self.modes_certified() && self.spectrum_certified()
    }
}

/// The least power of two (as an exact rational, ≥ 1) at or above `x`.
pub fn power_of_two_at_least(x: &Float) -> Rational {
    let mut r = Rational::from(1);
    let mut p = Float::with_val(64, 1);
    while p < *x {
        p *= 2u32;
        r *= 2u32;
    }
    r
}

/// The relative bits of λ1 a pass aims at for `digits` digits of Ω: those
/// of the digits and one more.
fn target_bits_for(digits: u32) -> u32 {
    crate::roots::bits_for_digits(digits) + 1
}

/// A first λ1 range Λ, a power of two, from the WKB count of the K-th
/// eigenvalue: λ_K = Ω_K² ≈ k⁴ (+ |λ2| k² for the axial load, either sign)
/// with k = (K + δ)π/L, L the wave length of [`wave_length_of`].  δ = 1/2 is
/// the free–free and clamped–clamped count of the uniform beam (the highest
/// of the end conditions); a tip of small section shifts the phase, δ → 2 at
/// the sharp tip, here δ = 1/2 + (3/2)(1 − √(1 − β))³.  The margin 5/4 + 1/K
/// covers the count's O(1/K) error at low K.  Measured on the cone and the
/// wedge, β = 1/2, 3/4, 9/10, 99/100 and 1, free–free and clamped–free,
/// K = 1…8: Λ was at least 1.2 times the 8λ_K/7 needed.  An estimate,
/// checked and not assumed: a pass that finds fewer than K roots in
/// (0, 7Λ/8] widens Λ.
fn first_range(problem: &Problem, lambda2: &Rational, modes: usize) -> Rational {
    let prec = 64;
    let pi = Float::with_val(prec, rug::float::Constant::Pi);
    let beta = Float::with_val(prec, problem.beam.beta()).clamp(&0, &1);
    let tip = Float::with_val(prec, 1 - Float::with_val(prec, 1 - &beta).sqrt());
    let delta = Float::with_val(prec, tip.pow(3u32) * 1.5f64) + 0.5f64;
    let phase = Float::with_val(prec, Float::with_val(prec, delta + modes as f64) * &pi);
    let k = Float::with_val(prec, &phase / wave_length_of(problem, prec));
    let k2 = Float::with_val(prec, k.square_ref());
    let load = Float::with_val(prec, &k2 * &Float::with_val(prec, lambda2).abs());
    // λ_K ≈ k⁴ in bending, k² for the second-order equation (no thrust term)
    let estimate = if second_order(problem) {
        k2.clone()
    } else {
        Float::with_val(prec, k2.square_ref()) + load
    };
    let margin = 1.25 + 1.0 / modes.max(1) as f64;
    let range = Float::with_val(prec, &estimate * margin);
    // below 1 only where the distributed mass alone says so: a heavy point
    // mass lengthens L but pins only its station, and the eigenvalues of the
    // rest of the beam stay where the distributed part puts them
    let floor = match problem.beam.taper() {
        None => {
            let k = Float::with_val(prec, &phase / distributed_wave_length(&problem.beam, prec));
            let k2 = Float::with_val(prec, k.square_ref());
            let power = if second_order(problem) { k2 } else { k2.square() };
            power.min(&Float::with_val(prec, 1))
        }
        Some(_) => Float::with_val(prec, 1),
    };
    power_of_two_around(&range.max(&floor))
}

/// The least power of two at or above `x`, below 1 too (down to 2^-64):
/// where the mass per length dwarfs the stiffness (q/p = 10^9 puts the first
/// eigenvalues near 10^-7), a range of 1 would hold hundreds of eigenvalues
/// and a model of their degree; the problem is the same one scaled.
fn power_of_two_around(x: &Float) -> Rational {
    let mut r = power_of_two_at_least(x);
    let floor = Rational::from((1, rug::Integer::from(1) << 64u32));
    while r > floor && Float::with_val(64, &r) / 2u32 >= *x {
        r /= 2u32;
    }
    r
}

/// The precision of the first coarse pass on |λ1| ≤ Λ, predicted.  The two
/// solutions that D combines grow like e^x on the disc, x = L Λ^{1/4}
/// ([`wave_length_of`]), so D loses about 2 log2(e) x bits to cancellation.
/// - To separate the first K eigenvalues it needs [`bits_short`]'s 48 + 8K
///   bits above that (measured on the cone, 3 to 40 modes: the precision the
///   passes climbed to lay 2–4 % below the prediction).  From 160 bits on,
///   that is the precision.
/// - Below, where a 96-bit pass separates them, the pass can as well be the
///   answer, with `target_bits` + [`FINE_MARGIN_BITS`] + 8 bits above the
///   cancellation (as narrow as a fine pass makes it: 16 bits less gave
///   30-digit enclosures outside the recorded ones).  That one pass is
///   taken when its model is predicted
///   ([`model_cost`]) to cost no more than one local model per eigenvalue at
///   that precision, the least the 96-bit pass would hand on: it then saves
///   the coarse pass (the default 3 modes, 20 digits: one model instead of
///   two).  Otherwise, or when the 96-bit pass is itself predicted to be
///   the answer (the digits' bits + 28 above the cancellation: few
///   digits), 96 bits, as before the prediction.
///
/// A prediction, not a bound: a pass that falls short costs one more pass
/// (with the precision its bound shows lacking, or the fine pass), never a
/// wrong result.
fn first_precision(problem: &Problem, lambda: &Rational, modes: usize, target_bits: u32) -> u32 {
    let prec = 64;
    let x = phase_root(problem, &Float::with_val(prec, lambda)) * wave_length_of(problem, prec);
    // bending's D combines two growing solutions (2x); the second-order D
    // is one solution's end value (docs/method.md §8.3), so it loses about x
    let solutions = if second_order(problem) { 1.0 } else { 2.0 };
    let cancellation = x.to_f64() * solutions * std::f64::consts::LOG2_E;
    if !cancellation.is_finite() {
        return 96;
    }
    let separate = (cancellation + 48.0 + 8.0 * modes as f64).ceil() as u32;
    if separate >= 160 {
        return separate;
    }
    // a 96-bit pass predicted to be the answer already (few digits): the
    // loss its widths show is about the cancellation (41 bits of 43.5
    // predicted for the default range; with 3/4 of it, 10 digits took a
    // 96-bit pass that fell short and a fine pass)
    if cancellation + f64::from(target_bits + ANSWER_MARGIN_BITS) <= 96.0 {
        return 96;
    }
    let answer = (cancellation + f64::from(target_bits + FINE_MARGIN_BITS + 8)).ceil() as u32;
    let one_model = model_cost(choose_degree(problem, lambda, answer), answer);
    if one_model <= modes as f64 * model_cost(LOCAL_DEGREE, answer) {
        answer.max(96)
    } else {
        96
    }
}

struct Pass {
    proof: RootProof,
    degree: usize,
    stats: ContinuationStats,
    determinant: TaylorModel,
}

/// What one pass fixes: the λ1 range Λ, the precision and the λ1-degree.
struct PassSettings<'a> {
    lambda: &'a Rational,
    prec: u32,
    degree: usize,
    rigid: usize,
    rel_bits: u32,
}

fn run_pass(
    problem: &Problem,
    lambda2: &Rational,
    o: &CertifyOptions,
    set: PassSettings<'_>,
    brackets: Option<&Bracketed>,
) -> std::result::Result<Pass, ModelFailure> {
    let PassSettings {
        lambda,
        prec,
        degree,
        rigid,
        rel_bits,
    } = set;
    let ring = TaylorModelRing::new(prec, degree, lambda.clone(), lambda2.clone());
    let mut stats = ContinuationStats::default();
    let det = determinant_model(problem, &ring, o.max_terms, &mut stats)?;
    let proof = match brackets {
        Some(b) => refine_locally(&det, rigid, b),
        None => prove_roots(&det, rigid, o.modes, &Rational::from(U_END), rel_bits),
    };
    Ok(Pass {
        proof,
        degree,
        stats,
        determinant: det,
    })
}

/// What an earlier pass proved about the first eigenvalues, in u of the pass
/// that narrows them: the i-th is the only eigenvalue in `brackets[i]`, and no
/// eigenvalue lies in (`brackets.last().1`, `gap_top`).
struct Bracketed {
    brackets: Vec<(Rational, Rational)>,
    /// The top of the proved root-free gap above the last bracket: what the
    /// spectrum's circle is placed below (docs/method.md §5.7).
    gap_top: Rational,
}

/// The pass's proof by local refinement: the i-th eigenvalue is the only one in
/// `brackets[i]` (u of this pass), each narrowed by [`refine_in_bracket`]; the
/// gap above them is the earlier pass's, as a property of D (not of this
/// model), so `next_event` is its top, never `None` (which would claim the gap
/// up to the end of this pass's range).
fn refine_locally(det: &TaylorModel, rigid: usize, bracketed: &Bracketed) -> RootProof {
    let brackets = &bracketed.brackets;
    let fail = |why: ProofStop| RootProof {
        roots: Vec::new(),
        stopped: Some(why),
        range_exhausted: false,
        bound: Rational::new(),
        scale: Rational::new(),
        next_event: Some(Rational::new()),
    };
    let Some(m) = LocalModel::new(det, rigid) else {
        return fail(ProofStop::DegenerateModel);
    };
    let mut scale = Rational::new();
    for c in &m.coeffs {
        scale += c.to_rational().unwrap_or_default().abs();
    }
    let mut roots = Vec::with_capacity(brackets.len());
    for (lo, hi) in brackets {
        match refine_in_bracket(&m, lo, hi) {
            Some(r) => roots.push(r),
            None => break,
        }
    }
    let stopped = (roots.len() < brackets.len()).then_some(ProofStop::BracketNotKept);
    // the gap holds above the last bracket only when every bracket is kept
    let next_event = if stopped.is_none() {
        Some(bracketed.gap_top.clone())
    } else {
        Some(roots.last().map_or_else(Rational::new, |r| r.hi.clone()))
    };
    RootProof {
        roots,
        stopped,
        range_exhausted: false,
        bound: m.bound.to_rational().unwrap_or_default(),
        scale,
        next_event,
    }
}

/// What the local refinement of a pass's eigenvalues needs (docs/method.md
/// §5.10).
struct Refiner<'a> {
    problem: &'a Problem,
    lambda2: &'a Rational,
    max_terms: usize,
    coarse_prec: u32,
    target_bits: u32,
}

impl Refiner<'_> {
    /// One proved root (u of the pass's Λ) narrowed on local models, in u of
    /// the same Λ; `None` when the refinement did not finish.
    fn refine_root(&self, r: &ProvedRoot, lambda: &Rational, work: &mut LocalRefinement) -> Option<ProvedRoot> {
        let lo = Rational::from(&r.lo * lambda);
        let hi = Rational::from(&r.hi * lambda);
        let (l, h) = refine_eigenvalue(
            self.problem,
            self.lambda2,
            self.max_terms,
            (&lo, &hi),
            self.coarse_prec,
            self.target_bits,
            work,
        )?;
        Some(ProvedRoot {
            lo: l / lambda,
            hi: h / lambda,
        })
    }

    /// The pass's proof with its first `modes` roots narrowed, or `None`
    /// when one of them could not be.
    fn refine_proof(
        &self,
        proof: &RootProof,
        lambda: &Rational,
        modes: usize,
        work: &mut LocalRefinement,
    ) -> Option<RootProof> {
        let mut out = proof.clone();
        for r in out.roots.iter_mut().take(modes) {
            *r = self.refine_root(r, lambda, work)?;
        }
        Some(out)
    }
}

/// Bits of the working precision that the cancellation in D cost in a pass:
/// prec − log2(scale/E).
fn lost_bits(proof: &RootProof, prec: u32) -> u32 {
    if proof.bound <= 0 || proof.scale <= 0 {
        return 0;
    }
    let ratio = Float::with_val(64, &proof.scale) / Float::with_val(64, &proof.bound);
    let accuracy = ratio.log2().to_f64().floor().max(0.0) as u32;
    prec.saturating_sub(accuracy)
}

/// The precision a pass that did not separate the eigenvalues lacked,
/// predicted: log2(E/|p_k|) (the bound against the value of D/λ1^k at 0,
/// below which |D| stays between eigenvalues) plus 48 + 8K bits for the
/// smaller maxima of |D| between the first K eigenvalues (measured on the
/// presets; a shortfall costs one more pass, never a wrong result).
fn bits_short(pass: &Pass, rigid: usize, modes: usize) -> Option<u32> {
    let p0 = pass.determinant.coeffs().get(rigid)?;
    if p0.is_zero() || pass.proof.bound <= 0 {
        return None;
    }
    let ratio = Float::with_val(64, &pass.proof.bound) / Float::with_val(64, &*p0.as_abs());
    let short = ratio.log2().to_f64().ceil() + 48.0 + 8.0 * modes as f64;
    (short.is_finite() && short > 0.0).then_some(short as u32)
}

/// Relative width (r − l)/l of a proved root, as a power-of-two exponent.
fn width_bits(lo: &Rational, hi: &Rational) -> i64 {
    if *lo <= 0 {
        return 0;
    }
    let w = Float::with_val(64, &Rational::from(hi - lo)) / Float::with_val(64, lo);
    if w == 0 {
        return -100_000;
    }
    w.log2().to_f64().ceil() as i64
}

/// Whether the λ1 enclosure is narrow enough for `digits` digits of Ω:
/// (hi − lo)/lo ≤ 2·10^-digits (Ω = √λ1 halves relative widths), exactly.
fn narrow_enough(lo: &Rational, hi: &Rational, digits: u32) -> bool {
    let width = Rational::from(hi - lo);
    let allowed = Rational::from(lo * 2u32) / Rational::from(Pow::pow(rug::Integer::from(10), digits));
    *lo > 0 && width <= allowed
}

fn bounds_of(lambda: &Rational, lo: &Rational, hi: &Rational, prec: u32) -> RootBounds {
    let l = Float::with_val_round(prec, &Rational::from(lambda * lo), Round::Down).0;
    let h = Float::with_val_round(prec, &Rational::from(lambda * hi), Round::Up).0;
    RootBounds::from_lambda1(l, h)
}

/// Check the options of [`certify`].
///
/// # Errors
///
/// [`AmdmError::Invalid`] or [`AmdmError::LimitExceeded`] naming the
/// option (modes, digits, the order cap, the λ1-degree) beyond its limit.
pub fn check_certify_options(o: &CertifyOptions) -> Result<()> {
    check_modes_and_digits(o.modes, o.digits)?;
    if o.digits > MAX_CERTIFIED_DIGITS {
        let mut why = Message::text(format!("at most {MAX_CERTIFIED_DIGITS} certified digits"));
        // the plain series is offered only where it reaches further
        if MAX_DIGITS > MAX_CERTIFIED_DIGITS {
            why = why
                .then("; ")
                .name(Parameter::Uncertified)
                .then(format!(" allows up to {MAX_DIGITS}"));
        }
        return Err(AmdmError::limit_exceeded(Parameter::Digits, why));
    }
    if o.max_terms < 16 || o.max_terms > crate::limits::MAX_STEP_TERMS {
        return Err(AmdmError::invalid(
            Parameter::MaxTerms,
            format!("must lie in 16..={}", crate::limits::MAX_STEP_TERMS),
        ));
    }
    if let Some(c) = o.lambda1_degree
        && !(2..=MAX_TERMS).contains(&c)
    {
        return Err(AmdmError::invalid(
            Parameter::Lambda1Degree,
            format!("must lie in 2..={MAX_TERMS}"),
        ));
    }
    Ok(())
}

/// Certified enclosures of the first `o.modes` eigenvalues Ω_i = √λ1 of
/// Eq. (17), each at relative width ≤ 10^-digits, with the mode index proved.
/// What cannot be certified within the limits is not an error: modes proved
/// only to a wider enclosure have `certified = false` and a reason, and modes
/// with no proved enclosure are left out, with `stopped` saying why.  With
/// a fixed `lambda1_degree` below the one [`choose_degree`] picks for the
/// range, an incomplete certificate says so first
/// ([`ProofStop::FixedDegreeTooLow`]).
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::certify::{certify, CertifyOptions};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let problem = Problem::new(beam, ThrustModel::Eq17, EndCondition::Clamped, EndCondition::Free);
/// let o = CertifyOptions { modes: 1, digits: 10, max_terms: 400, lambda1_degree: None, ..Default::default() };
/// let c = certify(&problem, &Rational::new(), &o).unwrap();
/// // the cantilever: Ω_1 = 1.8751040687…² = 3.51601526850…
/// assert!(c.modes[0].certified);
/// assert!(c.modes[0].bounds.omega_lo > 3.5160152684 && c.modes[0].bounds.omega_hi < 3.5160152686);
/// ```
///
/// # Errors
///
/// [`AmdmError::Invalid`] or [`AmdmError::LimitExceeded`] for options or a
/// thrust beyond the limits ([`check_certify_options`],
/// [`crate::limits::check_thrust`]) and for a sharp tip under an end
/// condition or a load it cannot carry; [`AmdmError::Cancelled`] or
/// [`AmdmError::DeadlinePassed`] when `o.cancellation` stopped it.
pub fn certify(problem: &Problem, lambda2: &Rational, o: &CertifyOptions) -> Result<Certificate> {
    certify_by(problem, lambda2, o, false)
}

/// [`certify`], narrowing the eigenvalues on local models about each one
/// (docs/method.md §5.10) whatever a global fine pass is predicted to cost;
/// the global fine passes remain the fallback when the local refinement does
/// not finish.  The enclosures are proved the same way; only the route and
/// the cost differ.
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::certify::{certify_on_local_models, CertifyOptions};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let problem = Problem::new(beam, ThrustModel::Eq17, EndCondition::Clamped, EndCondition::Free);
/// let o = CertifyOptions { modes: 1, digits: 30, max_terms: 400, lambda1_degree: None, ..Default::default() };
/// let c = certify_on_local_models(&problem, &Rational::new(), &o).unwrap();
/// assert!(c.modes[0].certified && c.truncation.local.is_some());
/// assert!(c.modes[0].bounds.omega_lo > 3.5160152684 && c.modes[0].bounds.omega_hi < 3.5160152686);
/// ```
///
/// # Errors
///
/// Those of [`certify`].
pub fn certify_on_local_models(problem: &Problem, lambda2: &Rational, o: &CertifyOptions) -> Result<Certificate> {
    certify_by(problem, lambda2, o, true)
}

/// Where the first pass of a proof starts: the λ1 range Λ and the working
/// precision.  [`certify`] starts at a range and a precision predicted from
/// the beam (`first_range`, `first_precision`); a sweep starts each point
/// where its neighbour's proof ended ([`Certificate::last_pass`]), which
/// saves the passes a prediction may fall short by.  Only the cost
/// depends on it: every pass proves what it reports, and a first pass that
/// falls short is followed by the usual ones.
#[derive(Clone, Debug, PartialEq)]
pub struct FirstPass {
    /// Λ: the pass models D on |λ1| ≤ Λ (a power of two, at least 1).
    pub lambda1_range: Rational,
    /// Working precision in bits.
    pub precision: u32,
}

impl Certificate {
    /// The settings of the pass this certificate's model comes from, as the
    /// first pass of a proof at a nearby thrust ([`certify_starting_at`]).
    pub fn last_pass(&self) -> FirstPass {
        FirstPass {
            lambda1_range: self.truncation.lambda1_range.clone(),
            precision: self.truncation.precision,
        }
    }

    /// [`Certificate::last_pass`] with the precision lowered by the bits the
    /// pass had to spare at `digits` digits: the narrowest of its certified
    /// enclosures against the width a pass needs to be the answer (the
    /// digits' bits + `ANSWER_MARGIN_BITS`), less 8 bits of slack.  Along a
    /// sweep the next thrust loses about as many bits, so its one pass stays
    /// the answer at less cost.  The last pass itself when the enclosures
    /// came from local models (their widths say nothing of the pass's
    /// precision) or when a mode is not certified.
    ///
    /// ```
    /// use amdm::boundary::{EndCondition, Problem};
    /// use amdm::certify::{certify, CertifyOptions};
    /// use amdm::model::{Beam, Taper, ThrustModel};
    /// use rug::Rational;
    /// let beam = Beam::preset(Taper::Cone, Rational::from((3, 4))).unwrap();
    /// let problem = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
    /// let o = CertifyOptions { modes: 4, digits: 10, max_terms: 400, lambda1_degree: None, ..Default::default() };
    /// let c = certify(&problem, &Rational::from(5), &o).unwrap();
    /// let (last, lean) = (c.last_pass(), c.lean_pass(10));
    /// assert_eq!(lean.lambda1_range, last.lambda1_range);
    /// assert!(lean.precision < last.precision);
    /// ```
    pub fn lean_pass(&self, digits: u32) -> FirstPass {
        let last = self.last_pass();
        if self.truncation.local.is_some() || self.modes.is_empty() || !self.modes.iter().all(|m| m.certified) {
            return last;
        }
        let narrowest = self
            .modes
            .iter()
            .map(|m| {
                let lo = m.bounds.lambda1_lo.to_rational().unwrap_or_default();
                let hi = m.bounds.lambda1_hi.to_rational().unwrap_or_default();
                -width_bits(&lo, &hi)
            })
            .min()
            .unwrap_or(0);
        let needed = i64::from(target_bits_for(digits) + ANSWER_MARGIN_BITS);
        let spare = (narrowest - needed - 8).clamp(0, i64::from(last.precision.saturating_sub(96)));
        FirstPass {
            precision: last.precision - spare as u32,
            ..last
        }
    }
}

/// [`certify`] with the first pass at `start` instead of the predicted range
/// and precision ([`FirstPass`]); `None`, or a `start` whose range is not a power of
/// two in [1, 2^64] or whose precision lies outside 64..=4096 bits, is
/// [`certify`] itself.
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::certify::{certify, certify_starting_at, CertifyOptions};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Cone, Rational::from((3, 4))).unwrap();
/// let problem = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// let o = CertifyOptions { modes: 4, digits: 20, max_terms: 400, lambda1_degree: None, ..Default::default() };
/// let here = certify(&problem, &Rational::from(5), &o).unwrap();
/// let next = certify_starting_at(&problem, &Rational::from((51, 10)), &o, Some(&here.last_pass())).unwrap();
/// assert!(next.complete());
/// // the neighbour's pass is the answer at once
/// assert_eq!(next.passes, 1);
/// assert!(next.passes <= here.passes);
/// ```
///
/// # Errors
///
/// Those of [`certify`].
pub fn certify_starting_at(
    problem: &Problem,
    lambda2: &Rational,
    o: &CertifyOptions,
    start: Option<&FirstPass>,
) -> Result<Certificate> {
    let usable = |s: &&FirstPass| {
        s.lambda1_range >= 1
            && s.lambda1_range.denom() == &1
            && s.lambda1_range.numer().significant_bits() <= 65
            && s.lambda1_range.numer().is_power_of_two()
            && (64..=4096).contains(&s.precision)
    };
    let mut cert = stoppable(o, || {
        let mut cert = certify_in_passes(problem, lambda2, o, false, start.filter(usable))?;
        enclose_pairs(problem, lambda2, o, &mut cert);
        Ok(cert)
    })?;
    note_fixed_degree(problem, o, &mut cert);
    Ok(cert)
}

/// `proof` with the caller's cancellation in effect: a proof cut short by
/// it is no result, whatever it reached.
fn stoppable(o: &CertifyOptions, proof: impl FnOnce() -> Result<Certificate>) -> Result<Certificate> {
    let _scope = o.cancellation.enter();
    super::cancel::check_current()?;
    let cert = proof();
    super::cancel::check_current()?;
    cert
}

/// [`certify`] or [`certify_on_local_models`] (`force_local`), with the note
/// on a fixed λ1-degree.
fn certify_by(problem: &Problem, lambda2: &Rational, o: &CertifyOptions, force_local: bool) -> Result<Certificate> {
    check_sprung(problem, lambda2)?;
    let mut cert = stoppable(o, || {
        let mut cert = certify_in_passes(problem, lambda2, o, force_local, None)?;
        enclose_pairs(problem, lambda2, o, &mut cert);
        Ok(cert)
    })?;
    note_fixed_degree(problem, o, &mut cert);
    Ok(cert)
}

/// Refuse what the bordered determinant of sprung attachments
/// (docs/method.md §7.6) is not derived for: a thrust (a body swinging in
/// the accelerating frame, the thrust turning with the engine) and a sharp
/// or near-sharp tip (matched at η = 1/2, past stations the border needs).
fn check_sprung(problem: &Problem, lambda2: &Rational) -> Result<()> {
    if problem.beam.sprung().is_empty() {
        return Ok(());
    }
    if *lambda2 != 0 {
        return Err(AmdmError::NotForSprung {
            what: "frequencies under thrust (λ2 ≠ 0)",
        });
    }
    if has_sharp_tip(problem) || super::tip::near_tip(problem).is_some() {
        return Err(AmdmError::NotForSprung {
            what: "sharp and near-sharp tips",
        });
    }
    Ok(())
}

/// Finer models of D on the certificate's disc tried for the complex pairs'
/// enclosures, each at the precision the last one was short by.
const MAX_PAIR_MODELS: usize = 2;

/// The proved enclosure of each complex pair of the certificate's spectrum
/// (docs/method.md §5.12): Rouché on a small disc about its estimate, on the
/// certificate's own model of D; where that is wider than the digits asked,
/// on finer models of D over the same disc |λ1| ≤ Λ (at most
/// [`MAX_PAIR_MODELS`]), keeping the narrowest proved.  Discs that overlap
/// prove nothing (each must hold an eigenvalue of its own).
fn enclose_pairs(problem: &Problem, lambda2: &Rational, o: &CertifyOptions, cert: &mut Certificate) {
    let (Some(det), Some(sp)) = (cert.determinant.as_ref(), cert.spectrum.as_mut()) else {
        return;
    };
    if sp.pairs.is_empty() {
        return;
    }
    let lambda = cert.truncation.lambda1_range.clone();
    let rigid = cert.truncation.rigid_modes;
    let start_bits = crate::roots::bits_for_digits(o.digits) + 192;
    let in_u = |x: &Float| Float::with_val(x.prec().max(192), x / &lambda);
    let estimate = |p: &super::ComplexPair| match &p.enclosure {
        Ok(e) => (
            Float::with_val(start_bits, &Rational::from(&e.centre_re / &lambda)),
            Float::with_val(start_bits, &Rational::from(&e.centre_im / &lambda)),
        ),
        Err(_) => (in_u(&p.lambda1_re), in_u(&p.lambda1_im)),
    };
    for p in sp.pairs.iter_mut() {
        let (x, y) = estimate(p);
        p.enclosure = super::enclose_pair(det, rigid, &lambda, (&x, &y), o.digits);
    }
    let mut prec = det.coeffs().first().map_or(cert.truncation.precision, Float::prec);
    let want = crate::roots::bits_for_digits(o.digits);
    for _ in 0..MAX_PAIR_MODELS {
        let short = sp
            .pairs
            .iter()
            .filter_map(|p| match &p.enclosure {
                Ok(e) if e.certified => None,
                Ok(e) => Some(want.saturating_sub(crate::roots::bits_for_digits(e.digits))),
                Err(_) => Some(want),
            })
            .max();
        let Some(short) = short else { break };
        prec += short + FINE_MARGIN_BITS;
        let degree = o
            .lambda1_degree
            .unwrap_or_else(|| choose_degree(problem, &lambda, prec));
        let ring = TaylorModelRing::new(prec, degree, lambda.clone(), lambda2.clone());
        let mut stats = ContinuationStats::default();
        let Ok(fine) = determinant_model(problem, &ring, o.max_terms, &mut stats) else {
            break;
        };
        for p in sp.pairs.iter_mut() {
            if p.enclosure.as_ref().is_ok_and(|e| e.certified) {
                continue;
            }
            let (x, y) = estimate(p);
            let better = super::enclose_pair(&fine, rigid, &lambda, (&x, &y), o.digits).map(|e| super::PairEnclosure {
                finer_model: Some(prec),
                ..e
            });
            let digits = |e: &std::result::Result<super::PairEnclosure, super::PairStop>| {
                e.as_ref().map_or(-1, |e| i64::from(e.digits))
            };
            if digits(&better) > digits(&p.enclosure) {
                p.enclosure = better;
            }
        }
    }
    let mut all: Vec<_> = sp.pairs.iter().map(|p| p.enclosure.clone()).collect();
    super::pair::check_disjoint(&mut all, &lambda, sp.disc_radius.as_ref());
    for (p, e) in sp.pairs.iter_mut().zip(all) {
        p.enclosure = e;
    }
}

/// The note on a fixed λ1-degree too low for the range.
fn note_fixed_degree(problem: &Problem, o: &CertifyOptions, cert: &mut Certificate) {
    // a fixed c below the one the range needs shows only as a large E: say so
    if let Some(degree) = o.lambda1_degree
        && !cert.complete()
    {
        let t = &cert.truncation;
        let needed = choose_degree(problem, &t.lambda1_range, t.precision);
        if degree < needed {
            cert.stopped = Some(ProofStop::FixedDegreeTooLow {
                degree,
                needed,
                range: t.lambda1_range.clone(),
                precision: t.precision,
                cause: cert.stopped.take().map(Box::new),
            });
        }
    }
}

/// [`certify`] without the note on a fixed λ1-degree: the coarse and the
/// fine passes.
fn certify_in_passes(
    problem: &Problem,
    lambda2: &Rational,
    o: &CertifyOptions,
    force_local: bool,
    start: Option<&FirstPass>,
) -> Result<Certificate> {
    check_certify_options(o)?;
    crate::limits::check_thrust(lambda2, Parameter::Thrust)?;
    problem.check_ends()?;
    // the thrust enters no second-order equation (docs/method.md §8.1): the
    // axial and torsional spectra are those of λ2 = 0, real by theorem
    let zero = Rational::new();
    let lambda2 = if second_order(problem) { &zero } else { lambda2 };
    let sharp = has_sharp_tip(problem);
    if sharp && problem.right != EndCondition::Free {
        return Err(AmdmError::invalid(
            Parameter::Right,
            Message::text("a sharp tip (β = 1) has zero section: only ")
                .name(Parameter::Right)
                .then(" free is meaningful there"),
        ));
    }
    if *lambda2 != 0
        && let Some(reason) = super::tip::sharp_tip_thrust_refusal(problem)
    {
        return Err(AmdmError::invalid(Parameter::Thrust, reason));
    }
    // refused up front, like the sharp tip, not as a pass that found nothing
    if *lambda2 != 0
        && let Some(gap) = super::tip::near_tip_unsolvable_under_thrust(problem)
    {
        let why = super::continuation::ModelFailure::NearTipUnderThrust { gap };
        return Err(AmdmError::invalid(Parameter::Thrust, why.to_string()));
    }
    let rigid = zero_root_order(problem, lambda2, sharp);
    let kind = (sharp, real_by_theorem(problem, lambda2));
    let target_bits = target_bits_for(o.digits);
    // coarse passes: find Λ with λ_K ≤ Λ/2 and the bits the cancellation costs
    let (mut lambda, mut coarse_prec) = match start {
        Some(s) => (s.lambda1_range.clone(), s.precision),
        None => {
            let lambda = first_range(problem, lambda2, o.modes);
            let prec = first_precision(problem, &lambda, o.modes, target_bits);
            (lambda, prec)
        }
    };
    let mut coarse_passes = 1;
    let mut coarse = None;
    let mut why_not = None;
    for _ in 0..10 {
        let degree = o
            .lambda1_degree
            .unwrap_or_else(|| choose_degree(problem, &lambda, coarse_prec));
        let set = PassSettings {
            lambda: &lambda,
            prec: coarse_prec,
            degree,
            rigid,
            rel_bits: coarse_prec,
        };
        let pass = match run_pass(problem, lambda2, o, set, None) {
            Ok(p) => p,
            Err(why) => {
                why_not = Some(ProofStop::Model(why));
                break;
            }
        };
        if pass.proof.roots.len() >= o.modes {
            coarse = Some(pass);
            break;
        }
        why_not = pass.proof.stopped.clone();
        coarse_passes += 1;
        if pass.proof.range_exhausted {
            lambda *= 4u32;
        } else {
            coarse_prec += bits_short(&pass, rigid, o.modes)
                .unwrap_or_else(|| lost_bits(&pass.proof, coarse_prec))
                .max(64);
        }
    }
    let Some(coarse) = coarse else {
        let why = ProofStop::FirstPass(Box::new(why_not.unwrap_or(ProofStop::NoPassCompleted)));
        return Ok(finish(
            None,
            &lambda,
            coarse_prec,
            rigid,
            kind,
            coarse_passes,
            o,
            Some(why),
            None,
        ));
    };
    // the certificate of the coarse pass's model (its roots narrowed or not)
    let from_coarse = |pass: Pass, local: Option<(&Refiner<'_>, LocalRefinement)>| {
        finish(
            Some(pass),
            &lambda,
            coarse_prec,
            rigid,
            kind,
            coarse_passes,
            o,
            None,
            local,
        )
    };
    // a coarse pass is the answer when it is as narrow as a fine pass would
    // make it (ANSWER_MARGIN_BITS below the digits asked)
    let coarse_roots = &coarse.proof.roots[..o.modes];
    let as_fine = i64::from(target_bits + ANSWER_MARGIN_BITS);
    if coarse_roots
        .iter()
        .all(|r| narrow_enough(&r.lo, &r.hi, o.digits) && -width_bits(&r.lo, &r.hi) >= as_fine)
    {
        return Ok(from_coarse(coarse, None));
    }
    // the widths the coarse pass reached tell the bits the fine pass needs
    let achieved = coarse
        .proof
        .roots
        .iter()
        .take(o.modes)
        .map(|r| -width_bits(&r.lo, &r.hi))
        .min()
        .unwrap_or(0)
        .max(0) as u32;
    let top = Float::with_val(64, &Rational::from(&lambda * &coarse.proof.roots[o.modes - 1].hi));
    let fine_lambda = power_of_two_at_least(&Float::with_val(64, &top * 2u32));
    let fine_prec = coarse_prec + target_bits.saturating_sub(achieved) + FINE_MARGIN_BITS;
    // refine each eigenvalue on local models about it (docs/method.md §5.10);
    // global fine passes remain the route when that fails or c is fixed
    let refiner = Refiner {
        problem,
        lambda2,
        max_terms: o.max_terms,
        coarse_prec,
        target_bits: target_bits + 1,
    };
    // when predicted cheaper than a global fine pass
    let in_lambda1: Vec<(Rational, Rational)> = coarse_roots
        .iter()
        .map(|r| (Rational::from(&r.lo * &lambda), Rational::from(&r.hi * &lambda)))
        .collect();
    let global_cost = model_cost(choose_degree(problem, &fine_lambda, fine_prec), fine_prec);
    if o.lambda1_degree.is_none()
        && (force_local || predicted_local_cost(problem, &in_lambda1, coarse_prec, target_bits + 1) < global_cost)
    {
        let mut work = LocalRefinement::default();
        if let Some(proof) = refiner.refine_proof(&coarse.proof, &lambda, o.modes, &mut work) {
            return Ok(from_coarse(Pass { proof, ..coarse }, Some((&refiner, work))));
        }
    }
    let coarse_lambda = lambda.clone();
    lambda = fine_lambda;
    // the coarse pass proved the count and a bracket of each eigenvalue; the
    // fine passes only narrow them (in u of the fine Λ)
    let rescale = Rational::from(&coarse_lambda / &lambda);
    // the coarse walk's gap above its last root (or the next root it found
    // beyond the modes asked, or the end of its range) bounds the circle of
    // the fine pass's count
    let coarse_gap_top = coarse
        .proof
        .roots
        .get(o.modes)
        .map(|r| r.lo.clone())
        .or_else(|| coarse.proof.next_event.clone())
        .unwrap_or_else(|| Rational::from(U_END));
    let mut bracketed = Bracketed {
        brackets: coarse_roots
            .iter()
            .map(|r| (Rational::from(&r.lo * &rescale), Rational::from(&r.hi * &rescale)))
            .collect(),
        gap_top: Rational::from(&coarse_gap_top * &rescale),
    };
    // fine passes
    let mut prec = fine_prec;
    let mut passes = coarse_passes;
    let mut last: Option<Pass> = None;
    for _ in 0..MAX_PASSES {
        passes += 1;
        let degree = o
            .lambda1_degree
            .unwrap_or_else(|| choose_degree(problem, &lambda, prec));
        let set = PassSettings {
            lambda: &lambda,
            prec,
            degree,
            rigid,
            rel_bits: target_bits + 1,
        };
        let pass = run_pass(problem, lambda2, o, set, Some(&bracketed));
        let pass = match pass {
            Ok(p) => p,
            Err(why) => {
                // e.g. the per-step order cap: report what the last pass proved
                return Ok(finish(
                    last,
                    &lambda,
                    prec,
                    rigid,
                    kind,
                    passes,
                    o,
                    Some(ProofStop::Model(why)),
                    None,
                ));
            }
        };
        let widest = pass
            .proof
            .roots
            .iter()
            .map(|r| width_bits(&r.lo, &r.hi))
            .max()
            .unwrap_or(0);
        let complete = pass.proof.roots.len() >= o.modes;
        let narrow = pass.proof.roots.iter().all(|r| narrow_enough(&r.lo, &r.hi, o.digits));
        if complete && narrow {
            return Ok(finish(Some(pass), &lambda, prec, rigid, kind, passes, o, None, None));
        }
        // raise the precision by the deficit (at least by half)
        let deficit = (widest + target_bits as i64 + i64::from(FINE_MARGIN_BITS) - 8).max(0) as u32;
        prec += deficit.max(prec / 2);
        for (b, r) in bracketed.brackets.iter_mut().zip(&pass.proof.roots) {
            *b = (r.lo.clone(), r.hi.clone());
        }
        if complete || last.is_none() {
            last = Some(pass);
        }
    }
    Ok(finish(last, &lambda, prec, rigid, kind, passes, o, None, None))
}

#[allow(clippy::too_many_arguments)]
fn finish(
    pass: Option<Pass>,
    lambda: &Rational,
    prec: u32,
    rigid: usize,
    (sharp, theorem): (bool, bool),
    passes: usize,
    o: &CertifyOptions,
    failure: Option<ProofStop>,
    local: Option<(&Refiner<'_>, LocalRefinement)>,
) -> Certificate {
    let target_bits = i64::from(target_bits_for(o.digits));
    let out_prec = target_bits as u32 + 64;
    let determinant = pass.as_ref().map(|p| p.determinant.clone());
    // the rest of the spectrum: by theorem where the problem is self-adjoint,
    // else from the same model; then the one numbering
    let mut spectrum = pass.as_ref().map(|p| {
        if theorem {
            return spectrum_by_theorem(&Rational::from(lambda * &Rational::from(U_END)));
        }
        // on the local route the walk only brackets the negative eigenvalues,
        // which are then narrowed like the positive ones
        let walk_bits = if local.is_some() { 24 } else { target_bits as u32 + 1 };
        let mut sp = prove_spectrum(&p.determinant, rigid, &p.proof, &Rational::from(U_END), walk_bits);
        if let Some((refiner, _)) = &local {
            let mut work = LocalRefinement::default();
            for r in sp.negative.iter_mut() {
                if let Some(narrow) = refiner.refine_root(r, lambda, &mut work) {
                    *r = narrow;
                }
            }
        }
        spectrum_of(
            &sp,
            &p.determinant,
            rigid,
            lambda,
            &|lo, hi| narrow_enough(lo, hi, o.digits),
            out_prec,
        )
    });
    let (mut modes, stopped, truncation) = match pass {
        Some(p) => {
            let modes: Vec<CertifiedMode> = p
                .proof
                .roots
                .iter()
                .take(o.modes)
                .enumerate()
                .map(|(i, r)| {
                    let narrow = narrow_enough(&r.lo, &r.hi, o.digits);
                    CertifiedMode {
                        index: i + 1,
                        bounds: bounds_of(lambda, &r.lo, &r.hi, out_prec),
                        certified: narrow,
                        reason: (!narrow).then_some(NotCertifiedReason::EnclosureTooWide {
                            digits: o.digits,
                            passes: MAX_PASSES,
                            precision: prec,
                        }),
                    }
                })
                .collect();
            let stopped = if modes.len() < o.modes {
                failure.clone().or(p.proof.stopped.clone())
            } else {
                failure.clone()
            };
            let t = TruncationBound {
                bound: p.proof.bound.clone(),
                scale: p.proof.scale.clone(),
                lambda1_range: lambda.clone(),
                lambda1_degree: p.degree,
                precision: prec,
                steps: p.stats.steps,
                max_terms: p.stats.max_terms,
                total_terms: p.stats.total_terms,
                rigid_modes: rigid,
                sharp_tip: sharp,
                local: local.as_ref().map(|(_, w)| w.clone()),
            };
            (modes, stopped, t)
        }
        None => (
            Vec::new(),
            Some(failure.unwrap_or(ProofStop::NoPassCompleted)),
            TruncationBound {
                bound: Rational::new(),
                scale: Rational::new(),
                lambda1_range: lambda.clone(),
                lambda1_degree: 0,
                precision: prec,
                steps: 0,
                max_terms: 0,
                total_terms: 0,
                rigid_modes: rigid,
                sharp_tip: sharp,
                local: None,
            },
        ),
    };
    if let Some(sp) = spectrum.as_mut() {
        let centres: Vec<Float> = modes
            .iter()
            .map(|m| Float::with_val(out_prec, &m.bounds.lambda1_lo + &m.bounds.lambda1_hi) / 2u32)
            .collect();
        for (m, i) in modes.iter_mut().zip(number_spectrum(sp, &centres)) {
            m.index = i;
        }
    }
    Certificate {
        requested: o.modes,
        modes,
        stopped,
        truncation,
        passes,
        determinant,
        spectrum,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Beam, Taper, ThrustModel};

    fn free_free(taper: Taper, beta: (u32, u32)) -> Problem {
        let beam = Beam::preset(taper, Rational::from(beta)).unwrap();
        Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free)
    }

    /// The first range holds λ_K in its proved part (0, 7Λ/8], against
    /// independent values: the uniform beam's cos β cosh β = 1 (λ = β⁴) and
    /// the sharp cone's Ω from Naguleswaran as the paper prints them
    /// (data/paper_tables.csv), where the wave-length count alone falls 3×
    /// short at K = 1.
    #[test]
    fn the_first_range_holds_the_kth_eigenvalue() {
        let uniform = [
            4.730040744862704,
            7.853204624095838,
            10.995607838001671,
            14.137165491257464,
        ];
        let sharp = [17.4164f64, 35.0270, 57.3796, 84.6028];
        let cases = [
            (free_free(Taper::Uniform, (0, 1)), uniform.map(|b: f64| b.powi(4))),
            (free_free(Taper::Cone, (1, 1)), sharp.map(|w| w * w)),
        ];
        for (problem, lambdas) in cases {
            for (k, lambda_k) in lambdas.iter().enumerate() {
                let range = first_range(&problem, &Rational::new(), k + 1);
                let proved = range.to_f64() * 7.0 / 8.0;
                assert!(proved > *lambda_k, "K = {}: 7Λ/8 = {proved} ≤ λ_K = {lambda_k}", k + 1);
                // and not wastefully wide: within 2^5 of λ_K
                assert!(proved < 32.0 * lambda_k, "K = {}: Λ = {range}", k + 1);
            }
        }
        // an axial load raises the range with the count |λ2| k²
        let p = free_free(Taper::Uniform, (0, 1));
        assert!(first_range(&p, &Rational::from(1000), 3) > first_range(&p, &Rational::new(), 3));
    }

    /// The precision of the first pass: 96 bits where a 96-bit pass
    /// separates the eigenvalues and one pass would cost more than the
    /// local models after it (300 digits); the one-pass precision, above
    /// the digits asked, for the default; the separation's for many modes.
    #[test]
    fn the_first_precision_follows_the_route() {
        let p = free_free(Taper::Cone, (3, 4));
        let range = first_range(&p, &Rational::new(), 3);
        let default = first_precision(&p, &range, 3, target_bits_for(20));
        assert!(default > target_bits_for(20) + ANSWER_MARGIN_BITS, "{default}");
        assert_eq!(first_precision(&p, &range, 3, target_bits_for(300)), 96);
        let range20 = first_range(&p, &Rational::new(), 20);
        let many = first_precision(&p, &range20, 20, target_bits_for(20));
        assert!((300..600).contains(&many), "{many}");
    }

    /// A bracket of an earlier pass that the finer model does not keep: P =
    /// 1 − 4u (root 1/4) and the bracket [1/10, 1/5], where P keeps one sign.
    #[test]
    fn a_bracket_the_finer_model_does_not_keep_is_not_proved() {
        let coeffs = vec![Float::with_val(128, 1), Float::with_val(128, -4)];
        let det = TaylorModel::new(coeffs, &Float::with_val(64, 1e-12));
        let bracketed = Bracketed {
            brackets: vec![(Rational::from((1, 10)), Rational::from((1, 5)))],
            gap_top: Rational::from((1, 2)),
        };
        let proof = refine_locally(&det, 0, &bracketed);
        assert!(proof.roots.is_empty());
        assert_eq!(proof.stopped, Some(ProofStop::BracketNotKept));
        // a bracket that holds the root is kept
        let kept = Bracketed {
            brackets: vec![(Rational::from((1, 5)), Rational::from((3, 10)))],
            gap_top: Rational::from((1, 2)),
        };
        let proof = refine_locally(&det, 0, &kept);
        assert_eq!(proof.stopped, None);
        assert!(proof.roots[0].lo <= Rational::from((1, 4)) && Rational::from((1, 4)) <= proof.roots[0].hi);
    }

    /// Too few terms per step for any pass: the first pass stops with the
    /// model's typed failure, and nothing is certified.
    #[test]
    fn a_first_pass_that_cannot_build_its_model_says_why() {
        let p = free_free(Taper::Uniform, (0, 1));
        let o = CertifyOptions {
            modes: 1,
            digits: 10,
            max_terms: 16,
            lambda1_degree: None,
            ..Default::default()
        };
        let c = certify(&p, &Rational::new(), &o).unwrap();
        assert!(c.modes.is_empty());
        match c.stopped {
            Some(ProofStop::FirstPass(why)) => {
                assert!(
                    matches!(*why, ProofStop::Model(ModelFailure::TailTooLarge { max_terms: 16, .. })),
                    "{why:?}"
                )
            }
            other => panic!("expected a first-pass stop, got {other:?}"),
        }
    }
}
