//! Analytic continuation of the solutions along [0, 1] with rigorous bounds:
//! the AMDM series is re-expanded at interior points, each step short enough
//! that the recurrence's geometric majorant converges fast (docs/method.md §5.1),
//! and at a sharp tip the bounded Frobenius solutions are expanded about the tip.
//!
//! A state is (φ, φ', φ'', φ''') at one point, each a [`TaylorModel`] in λ1, so
//! every value carries its own proof: the series tails beyond the order used
//! are bounded by [`super::tail`] and added to the remainders.

use super::tail::{geometric_ratio, tail_bounds};
use crate::model::OdeCoefficients;
use crate::series::{
    CoefficientRing, PreparedWeight, TaylorModel, TaylorModelRing, extend_taylor_models, majorant_ratios,
    tip_coefficients, tip_majorant_ratios,
};
use rug::float::Round;
use rug::{Float, Integer, Rational};

/// (φ, φ', φ'', φ''') at one point, as Taylor models in λ1.
pub type State = [TaylorModel; 4];

/// Resolution of the step lengths: h = k / 2^STEP_BITS (finer grids, up to
/// 2^-MAX_STEP_BITS, only where no step of the coarse grid fits).
const STEP_BITS: u32 = 20;
const MAX_STEP_BITS: u32 = 244;

/// Limits and statistics of a continuation.
#[derive(Clone, Debug, Default)]
pub struct ContinuationStats {
    /// Re-expansion steps taken.
    pub steps: usize,
    /// Largest order n used in one step.
    pub max_terms: usize,
    /// Sum of the orders over steps (the work done).
    pub total_terms: usize,
    /// Steps taken shorter than the step rule's (by a power of 13/16),
    /// because the rule's step would have passed the order cap.
    pub shortened_steps: usize,
}

/// The stiffness part of the majorant at R = 1/base: Σ_{k≥1} |p̃_k/p̃_0| base^k
/// with p̃(t) = p(c + h t).  Steps keep it ≤ 1/2, leaving the other half of
/// Σ ρ_s R^-s ≤ 1 to the λ terms, which decay like n^-2…n^-4.
fn stiffness_load(taylor_at_c: &[Rational], h: &Rational, base: &Rational) -> Rational {
    let scaled_h = Rational::from(h * base);
    let mut pow = Rational::from(1);
    let mut sum = Rational::new();
    for t in taylor_at_c.iter().skip(1) {
        pow *= &scaled_h;
        sum += Rational::from(t.abs_ref()) * &pow;
    }
    sum / Rational::from(taylor_at_c[0].abs_ref())
}

/// The base of the certified path's step rule: the stiffness load is taken at
/// R = 8/9.  The tail bound of a step is a posteriori (K R^n with K from the
/// last computed coefficients, docs/method.md §5.2), so the order a step needs
/// follows the true decay of its coefficients and R only has to exist below 1;
/// R = 8/9 lets the steps grow to h ≈ 0.095 (1/β − c) on the cone, where
/// R = 1/3 held them at 0.036 (1/β − c).
const CERTIFIED_STEP_BASE: (u32, u32) = (9, 8);

/// The longest step h = k/2^b ≤ `remaining` from `center` whose stiffness
/// load at R = 1/3 is at most 1/2, on the grid b = 20 or, when even 2^-20 is
/// too long (a section that nearly vanishes ahead, as at a near-sharp tip), on
/// finer grids b = 36, 52, … 244; `None` if none fits (a zero of p nearby).
pub fn choose_step(ode: &OdeCoefficients, center: &Rational, remaining: &Rational) -> Option<Rational> {
    longest_step(ode, center, remaining, &Rational::from(3))
}

/// [`choose_step`] with the stiffness load taken at R = 1/`base`.
fn longest_step(ode: &OdeCoefficients, center: &Rational, remaining: &Rational, base: &Rational) -> Option<Rational> {
    let taylor = ode.recentred(center, &Rational::from(1)).p;
    if taylor.first().is_none_or(|c| c.is_zero()) {
        return None;
    }
    let half = Rational::from((1, 2));
    let fits = |h: &Rational| stiffness_load(&taylor, h, base) <= half;
    if fits(remaining) {
        return Some(remaining.clone());
    }
    let mut bits = STEP_BITS;
    while bits <= MAX_STEP_BITS {
        let scale = Rational::from(Integer::from(1) << bits);
        let top = Rational::from(remaining * &scale).floor().numer().clone();
        let at = |k: &Integer| Rational::from((k.clone(), Integer::from(1) << bits));
        let one = Integer::from(1);
        if top >= 1 && fits(&at(&one)) {
            let (mut lo, mut hi) = (one, top);
            while Integer::from(&hi - &lo) > 1 {
                let mid = Integer::from(&lo + &hi) >> 1u32;
                if fits(&at(&mid)) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return Some(at(&lo));
        }
        bits += 16;
    }
    None
}

/// A cap on the step from the λ1 terms: the local series needs about
/// e·h·(Λ q/p)^{1/4} terms before it converges (the coefficients of
/// cosh-like solutions peak there), so steps keep h (Λ|q0/p0|)^{1/4} ≤ 32 and
/// large Λ (many modes) costs more steps instead of orders beyond the cap.
/// `None` when the cap does not bind anywhere near (q0 = 0).
fn eigenvalue_step_cap(ode: &OdeCoefficients, center: &Rational, lambda: &Rational) -> Option<Rational> {
    let local = ode.recentred(center, &Rational::from(1));
    let (p0, q0) = (local.p.first()?, local.q.first()?);
    if p0.is_zero() || q0.is_zero() {
        return None;
    }
    let x4 = Rational::from(lambda * q0) / p0;
    // the phase grows like (Λ q/p)^{1/4} in bending, (Λ q/p)^{1/2} in the
    // second-order equation (cos √λ1 η)
    let x = match ode.order {
        crate::model::Order::Fourth => Float::with_val(64, &x4.abs()).sqrt().sqrt(),
        crate::model::Order::Second => Float::with_val(64, &x4.abs()).sqrt(),
    };
    let cap = Float::with_val(64, 32u32) / x;
    let k = Float::with_val(64, &cap * f64::from(1u32 << STEP_BITS)).floor();
    let k = k.to_integer()?.max(Integer::from(1));
    Some(Rational::from((k, Integer::from(1) << STEP_BITS)))
}

/// The weights of (Σ_m m^(d) C_m / h^d)_{d=0..3} for m < n: the η-derivatives
/// at the end of a step of signed length h, formed once and shared by every
/// solution continued over the step.
fn end_weights(ring: &TaylorModelRing, h: &Rational, n: usize) -> [Vec<PreparedWeight>; 4] {
    let inv = Rational::from(h.recip_ref());
    std::array::from_fn(|d| {
        let mut scale = Rational::from(1);
        for _ in 0..d {
            scale *= &inv;
        }
        let weights: Vec<Rational> = (d..n)
            .map(|m| {
                let falling: u64 = (0..d as u64).map(|i| m as u64 - i).product();
                Rational::from(&scale * falling)
            })
            .collect();
        // one denominator for the sum (k^d for h = k/2^b) at high precision
        ring.prepare_terms(weights.iter().map(|w| (w, false, false)))
    })
}

/// The end values of a step from the local coefficients (tails not included).
fn end_values(ring: &TaylorModelRing, weights: &[Vec<PreparedWeight>; 4], coeffs: &[TaylorModel]) -> State {
    std::array::from_fn(|d| {
        let polys: Vec<&TaylorModel> = coeffs.iter().skip(d).collect();
        ring.combine_prepared(&weights[d][..polys.len()], &polys)
    })
}

/// Add the tail bounds T_d / |h|^d to the state.
fn widen_by_tails(state: &mut State, tails: &[Float; 4], h: &Rational) {
    let inv = Float::with_val_round(64, &Rational::from(h.recip_ref()).abs(), Round::Up).0;
    let mut scale = Float::with_val(64, 1);
    for (v, t) in state.iter_mut().zip(tails) {
        v.widen(&Float::with_val_round(64, t * &scale, Round::Up).0);
        scale = Float::with_val_round(64, &scale * &inv, Round::Up).0;
    }
}

fn sup_window(coeffs: &[TaylorModel], width: usize) -> Vec<Float> {
    coeffs[coeffs.len() - width..]
        .iter()
        .map(TaylorModel::sup_bound)
        .collect()
}

/// The tolerance for a series tail: 2^-prec of the size of the data.
fn tolerance(ring: &TaylorModelRing, data: &[TaylorModel]) -> Float {
    let mut size = Float::with_val(64, 0);
    for d in data {
        let s = d.sup_bound();
        if s > size {
            size = s;
        }
    }
    if size == 0 {
        size = Float::with_val(64, 1);
    }
    size >> ring.prec as i32
}

/// An estimate (nothing rests on it) of the terms a step still needs: the
/// largest excess log2(T_d/tol) of the tails over the decay in bits per term of
/// the last computed coefficients' bounds, plus two.  `None` when the
/// coefficients do not visibly decay.
fn predicted_extra_terms(coeffs: &[Vec<TaylorModel>], tails: &[[Float; 4]], tols: &[Float]) -> Option<usize> {
    const SPAN: usize = 8;
    let mut need = 0f64;
    for ((c, t), tol) in coeffs.iter().zip(tails).zip(tols) {
        if c.len() <= SPAN {
            return None;
        }
        let newest = c[c.len() - 1].sup_bound().max(&c[c.len() - 2].sup_bound()).clone();
        let older = c[c.len() - 1 - SPAN]
            .sup_bound()
            .max(&c[c.len() - 2 - SPAN].sup_bound())
            .clone();
        let decay = Float::with_val(64, &older / &newest).log2().to_f64() / (SPAN as f64);
        let excess = t
            .iter()
            .map(|x| Float::with_val(64, x / tol).log2().to_f64())
            .fold(0f64, f64::max);
        if !(decay.is_finite() && decay > 0.1 && excess.is_finite()) {
            return None;
        }
        need = need.max(excess / decay);
    }
    Some(need.ceil() as usize + 2)
}

/// Why a Taylor-model continuation (and with it the determinant model of
/// [`crate::certify::determinant_model`]) could not be formed.
///
/// ```
/// use amdm::certify::ModelFailure;
/// let f = ModelFailure::NotSharpTip;
/// assert_eq!(f.to_string(), "the tip η = 1 is not a sharp cone or wedge tip");
/// ```
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum ModelFailure {
    /// No step of positive length avoids the zero of the section near `at`.
    NoAdmissibleStep {
        /// The station η of the step.
        at: Rational,
    },
    /// The series tail of the step at `at` stayed above 2^-`precision`
    /// with `max_terms` terms.
    TailTooLarge {
        /// The station η of the step.
        at: Rational,
        /// The working precision (bits), the tolerance's exponent.
        precision: u32,
        /// The cap on the order of one step.
        max_terms: usize,
    },
    /// The Frobenius series at the sharp tip did not reach `tolerance` with
    /// `max_terms` terms.
    TipSeriesTooLong {
        /// The cap on the order.
        max_terms: usize,
        /// The tolerance asked.
        tolerance: Float,
    },
    /// The section does not vanish like a cone's or a wedge's at η = 1.
    NotSharpTip,
    /// A sharp tip (zero section) with another end condition than free.
    SharpTipNotFree,
    /// A sharp tip under a thrust it cannot be solved for
    /// ([`super::sharp_tip_thrust_refusal`] gives the reason).
    SharpTipUnderThrust(&'static str),
    /// A near-sharp tip under a thrust other than at the base (Eq. 17), its
    /// singular point 1/β closer than 2^-64 past the free end (`gap` =
    /// 1/β − 1): re-expansion cannot reach η = 1 and the point is irregular
    /// (N(1/β) ≠ 0), while N does not vanish at the free end like the mass
    /// ahead of the section.
    NearTipUnderThrust {
        /// 1/β − 1.
        gap: Rational,
    },
    /// The two free-end solutions built from the near-sharp tip's Frobenius
    /// solutions could not be proved independent.
    NearTipNotSeparated,
    /// A step at `at` would hold more Taylor models than
    /// [`crate::limits::MAX_MODEL_BYTES`] allows: `terms` orders of the
    /// solutions, each of `degree` + 1 coefficients at `precision` bits.
    MemoryLimit {
        /// The station η of the step.
        at: Rational,
        /// The most orders that fit.
        terms: usize,
        /// The λ1-degree c of the models.
        degree: usize,
        /// The working precision (bits).
        precision: u32,
    },
    /// The caller's [`super::Cancellation`] asked to stop before the step at `at`.
    Cancelled {
        /// The station η of the step not taken.
        at: Rational,
    },
    /// An end condition with no meaning for a second-order (axial or
    /// torsional) equation: pinned, sliding or a rotational spring
    /// (`Problem::check_ends` refuses them first).
    NotSecondOrderEnd,
}

/// The most orders of one step whose Taylor models fit in `max_bytes`: each
/// of `solutions` series holds one model per order, c + 2 MPFR numbers (the
/// coefficients and the remainder) of `prec` bits in whole limbs, each with
/// its header of 32 bytes.
///
/// ```
/// use amdm::certify::memory_terms;
/// use amdm::limits::MAX_MODEL_BYTES;
/// // the default's models (c = 42, 164 bits, 4 solutions): 10 kB an order
/// assert!(memory_terms(164, 42, 4, MAX_MODEL_BYTES) > 100_000);
/// // c = 1000 at 16 301 bits (a point mass of 10^15 beam masses): 8 MB an
/// // order, so 1 GiB holds about 130 orders
/// assert!(memory_terms(16_301, 1000, 4, MAX_MODEL_BYTES) < 200);
/// ```
pub fn memory_terms(prec: u32, degree: usize, solutions: usize, max_bytes: usize) -> usize {
    let number = (prec as usize).div_ceil(64) * 8 + 32;
    let per_order = solutions.max(1) * (degree + 2) * number;
    max_bytes / per_order
}

impl std::fmt::Display for ModelFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModelFailure::NoAdmissibleStep { at } => {
                write!(f, "no admissible step at η = {at}: the section vanishes nearby")
            }
            ModelFailure::TailTooLarge {
                at,
                precision,
                max_terms,
            } => write!(
                f,
                "the series tail at η = {at} did not fall below 2^-{precision} within {max_terms} terms per step"
            ),
            ModelFailure::TipSeriesTooLong { max_terms, tolerance } => write!(
                f,
                "the tip series did not converge within {max_terms} terms (tolerance {tolerance})"
            ),
            ModelFailure::NotSharpTip => f.write_str("the tip η = 1 is not a sharp cone or wedge tip"),
            ModelFailure::SharpTipNotFree => {
                f.write_str("a sharp tip (β = 1) has zero section: only a free tip is meaningful")
            }
            ModelFailure::NearTipUnderThrust { gap } => write!(
                f,
                "under this load the point η = 1/β, {} past the free end, is an irregular singular point (N(1/β) ≠ 0 where p and q vanish; the solutions behave like exp(c/σ) (cone) or exp(c/√σ) (wedge) there): re-expansion cannot reach η = 1 closer than 2^-64 to it, and it is solved only with the thrust at the base under Eq. (17) (one piece; N vanishes at the free end like the mass ahead of the section)",
                Float::with_val(32, gap).to_string_radix(10, Some(3))
            ),
            ModelFailure::NearTipNotSeparated => {
                f.write_str("the free-end solutions of the near-sharp tip could not be proved independent")
            }
            ModelFailure::SharpTipUnderThrust(reason) => f.write_str(reason),
            ModelFailure::MemoryLimit {
                at,
                terms,
                degree,
                precision,
            } => write!(
                f,
                "the step at η = {at} needs more than {terms} terms, whose Taylor models (λ1-degree {degree}, {precision} bits) would pass the memory limit of {} MiB: the beam's dynamic range, the modes or the digits asked are too large together",
                crate::limits::MAX_MODEL_BYTES >> 20
            ),
            ModelFailure::Cancelled { at } => write!(f, "stopped by the caller before the step at η = {at}"),
            ModelFailure::NotSecondOrderEnd => f.write_str(
                "an axial or torsional end is free, clamped (fixed) or a translational spring, not pinned, sliding or a rotational spring",
            ),
        }
    }
}

impl std::error::Error for ModelFailure {}

/// Most shortenings of the step rule (by 13/16 each) over one continuation,
/// each taken when a step's order would otherwise pass the cap: the factor
/// stays on every later step, so the continuation takes at most
/// (16/13)^8 ≈ 5.3 times the steps of the rule, each of at most the capped
/// order, and its work stays bounded; past that the step fails with the cap
/// named.
pub const MAX_STEP_SHORTENINGS: u32 = 8;

/// The bounds on the steps of one continuation: the order of a step and how
/// often the step rule may be shortened to stay within it.
///
/// ```
/// use amdm::certify::{DEFAULT_MAX_STEP_TERMS, MAX_STEP_SHORTENINGS, StepLimit};
/// assert_eq!(StepLimit::for_cap(DEFAULT_MAX_STEP_TERMS).max_shortenings, MAX_STEP_SHORTENINGS);
/// assert_eq!(StepLimit::for_cap(400).max_shortenings, 0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StepLimit {
    /// The cap on the order n of one step.
    pub max_terms: usize,
    /// How many times the step rule may be shortened by 13/16 (the factor
    /// stays on the later steps) when a step would pass `max_terms`.
    pub max_shortenings: u32,
    /// The most bytes one step's Taylor models may hold ([`memory_terms`];
    /// [`crate::limits::MAX_MODEL_BYTES`] on the certified path).
    pub max_bytes: usize,
}

impl StepLimit {
    /// The limit of the certified path for the order cap `max_terms`:
    /// [`MAX_STEP_SHORTENINGS`] shortenings at the default cap or above;
    /// none below it, where the cap is a request to bound the work of a step
    /// and is honoured as it stands (a step that would pass it fails).
    pub fn for_cap(max_terms: usize) -> Self {
        let max_shortenings = if max_terms >= super::DEFAULT_MAX_STEP_TERMS {
            MAX_STEP_SHORTENINGS
        } else {
            0
        };
        StepLimit {
            max_terms,
            max_shortenings,
            max_bytes: crate::limits::MAX_MODEL_BYTES,
        }
    }
}

/// One step's local series: the order n, each state's coefficients C_0..C_{n−1}
/// and their tail bounds.
struct ExpandedStep {
    order: usize,
    coeffs: Vec<Vec<TaylorModel>>,
    tails: Vec<[Float; 4]>,
}

/// The local coefficients of every state over the step of length `h` from
/// `center`, to the order n at which every tail is below its tolerance, with
/// n and the tails; `None` when n would pass `max_terms`: once n reaches it,
/// or, with `give_up_early` (a shorter step is still to be tried), as soon as
/// the decay of the coefficients predicts it (an estimate: the tails decide
/// otherwise).  `order` is where the search for n starts;
/// `lambda_abs` = (|λ1|, |λ2|) bound the majorant.
#[allow(clippy::too_many_arguments)]
fn expand_step(
    ode: &OdeCoefficients,
    ring: &TaylorModelRing,
    states: &[State],
    center: &Rational,
    h: &Rational,
    order: usize,
    (max_terms, give_up_early): (usize, bool),
    lambda_abs: [&Rational; 2],
) -> Option<ExpandedStep> {
    let [lambda1_abs, lambda2_abs] = lambda_abs;
    let local = ode.recentred(center, h);
    // C_0..C_3 = φ, hφ', h²φ''/2, h³φ'''/6 (Eq. 32 in the local variable)
    let h2 = Rational::from(h * h);
    let h3 = Rational::from(&h2 * h);
    let scales = [
        ring.prepare(h, false, false),
        ring.prepare(&Rational::from(&h2 / 2u32), false, false),
        ring.prepare(&Rational::from(&h3 / 6u32), false, false),
    ];
    // a second-order solution is fixed by (u, u′): C_2, C_3 come from the
    // recurrence, not from the state (whose rows 2, 3 a jump leaves zero)
    let given = ode.order.count();
    let mut coeffs: Vec<Vec<TaylorModel>> = states
        .iter()
        .map(|state| {
            let mut c = Vec::with_capacity(order + order / 2);
            c.push(state[0].clone());
            for (w, v) in scales.iter().zip(&state[1..given]) {
                c.push(ring.combine_prepared(std::slice::from_ref(w), &[v]));
            }
            c
        })
        .collect();
    let tols: Vec<Float> = coeffs.iter().map(|c| tolerance(ring, c)).collect();
    let mut n = order.max(16);
    let tails = loop {
        if n > max_terms {
            return None;
        }
        extend_taylor_models(&local, ring, &mut coeffs, n);
        let rho = majorant_ratios(&local, lambda1_abs, lambda2_abs, n - 4);
        let mut more = (n / 4).max(8);
        if let Some(r) = geometric_ratio(&rho, n) {
            let tails: Vec<[Float; 4]> = coeffs
                .iter()
                .map(|c| tail_bounds(&sup_window(c, rho.len() - 1), &r, n))
                .collect();
            if tails.iter().zip(&tols).all(|(t, tol)| t.iter().all(|x| x <= tol)) {
                break tails;
            }
            if let Some(k) = predicted_extra_terms(&coeffs, &tails, &tols) {
                if give_up_early && n + k > max_terms {
                    return None;
                }
                more = k.clamp(4, more);
            }
        }
        n += more;
    };
    Some(ExpandedStep {
        order: n,
        coeffs,
        tails,
    })
}

/// Carry `states` (at η = `from`) to η = `to` > `from` by re-expansion.
/// `max_terms` caps the order of one step, with the shortenings of
/// [`StepLimit::for_cap`].
pub fn continue_states(
    ode: &OdeCoefficients,
    ring: &TaylorModelRing,
    states: Vec<State>,
    from: &Rational,
    to: &Rational,
    max_terms: usize,
    stats: &mut ContinuationStats,
) -> Result<Vec<State>, ModelFailure> {
    continue_states_within(ode, ring, states, [from, to], StepLimit::for_cap(max_terms), stats)
}

/// [`continue_states`] from η = `from` to η = `to` (`[from, to]`) within
/// `limit`: a step whose order would pass `limit.max_terms` is retried 13/16
/// as long, at most `limit.max_shortenings` times over the continuation, and
/// then fails with [`ModelFailure::TailTooLarge`] naming the cap.
pub fn continue_states_within(
    ode: &OdeCoefficients,
    ring: &TaylorModelRing,
    states: Vec<State>,
    span: [&Rational; 2],
    limit: StepLimit,
    stats: &mut ContinuationStats,
) -> Result<Vec<State>, ModelFailure> {
    continue_states_observed(ode, ring, states, span, limit, stats, &mut |_| {})
}

/// One re-expansion step as the continuation took it: on η = `centre` + `h`·t,
/// 0 ≤ t ≤ 1, solution s is Σ_{m < n} `coeffs[s][m]` t^m plus a term whose
/// d-th t-derivative is at most `tails[s][d]` in magnitude for every such t
/// and every λ1 of the ring's disc (the series tail of docs/method.md §5.2:
/// Σ_{m≥n} m^(d) |C_m| bounds it, as |t| ≤ 1).
pub struct StepSeries<'a> {
    /// η at the start of the step.
    pub centre: &'a Rational,
    /// The step's signed length.
    pub h: &'a Rational,
    /// C_0..C_{n−1} of each solution in the local variable t.
    pub coeffs: &'a [Vec<TaylorModel>],
    /// The tail bounds T_0..T_3 of each solution.
    pub tails: &'a [[Float; 4]],
}

/// [`continue_states_within`], handing every step's series to `observe`
/// before the states are carried to its end (for integrals along the beam,
/// such as a mode's generalised mass).
pub fn continue_states_observed(
    ode: &OdeCoefficients,
    ring: &TaylorModelRing,
    mut states: Vec<State>,
    [from, to]: [&Rational; 2],
    limit: StepLimit,
    stats: &mut ContinuationStats,
    observe: &mut dyn FnMut(StepSeries<'_>),
) -> Result<Vec<State>, ModelFailure> {
    let StepLimit {
        max_terms,
        max_shortenings,
        max_bytes,
    } = limit;
    // a step never holds more models than the memory limit allows
    let memory = memory_terms(ring.prec, ring.degree, states.len(), max_bytes);
    let max_terms = max_terms.min(memory);
    let lambda2_abs = Rational::from(ring.lambda2.abs_ref()) + &ring.lambda2_radius;
    let lambda1_abs = ring.lambda1_bound();
    let mut center = from.clone();
    let mut order = 24usize;
    // a shorter step's local series converges faster (about 0.3 bit per
    // term for 13/16 of the length), and the factor stays on every later
    // step, so the steps after the first long one are not tried in vain
    let mut shortenings = 0u32;
    let mut shortening = Rational::from(1);
    while center < *to {
        if super::cancel::check_current().is_err() {
            return Err(ModelFailure::Cancelled { at: center });
        }
        let remaining = Rational::from(to - &center);
        let base = Rational::from(CERTIFIED_STEP_BASE);
        // the rule's length over reach = remaining/factor, times the factor:
        // the last step still ends on `to`
        let step_length = |factor: &Rational| -> Result<Rational, ModelFailure> {
            let reach = Rational::from(&remaining / factor);
            let h = longest_step(ode, &center, &reach, &base)
                .ok_or_else(|| ModelFailure::NoAdmissibleStep { at: center.clone() })?;
            let h = match eigenvalue_step_cap(ode, &center, &lambda1_abs) {
                Some(cap) if cap < h => cap,
                _ => h,
            };
            Ok(Rational::from(&h * factor).min(remaining.clone()))
        };
        let mut h = step_length(&shortening)?;
        let (n, coeffs, tails) = loop {
            match expand_step(
                ode,
                ring,
                &states,
                &center,
                &h,
                order,
                (max_terms, shortenings < max_shortenings),
                [&lambda1_abs, &lambda2_abs],
            ) {
                Some(step) => break (step.order, step.coeffs, step.tails),
                None if shortenings < max_shortenings => {
                    shortenings += 1;
                    shortening *= Rational::from((13, 16));
                    h = step_length(&shortening)?;
                    order = 24;
                }
                None if max_terms == memory => {
                    return Err(ModelFailure::MemoryLimit {
                        at: center.clone(),
                        terms: memory,
                        degree: ring.degree,
                        precision: ring.prec,
                    });
                }
                None => {
                    return Err(ModelFailure::TailTooLarge {
                        at: center.clone(),
                        precision: ring.prec,
                        max_terms,
                    });
                }
            }
        };
        observe(StepSeries {
            centre: &center,
            h: &h,
            coeffs: &coeffs,
            tails: &tails,
        });
        let weights = end_weights(ring, &h, n);
        states = coeffs
            .iter()
            .zip(&tails)
            .map(|(c, t)| {
                let mut next = end_values(ring, &weights, c);
                widen_by_tails(&mut next, t, &h);
                next
            })
            .collect();
        stats.steps += 1;
        stats.max_terms = stats.max_terms.max(n);
        stats.total_terms += n;
        if shortenings > 0 {
            stats.shortened_steps += 1;
        }
        // the next step is similar: start a little below this order
        order = n.saturating_sub(8);
        center += h;
    }
    Ok(states)
}

/// The two solutions bounded at a sharp tip η = 1 (C_0 = 1, C_1 = 0 and
/// C_0 = 0, C_1 = 1 in x = (1 − η)/(1 − η_m)), evaluated at η = `matching`.
pub fn tip_states(
    ode: &OdeCoefficients,
    ring: &TaylorModelRing,
    matching: &Rational,
    max_terms: usize,
    stats: &mut ContinuationStats,
) -> Result<[State; 2], ModelFailure> {
    let [first, second] = tip_series(ode, ring, &Rational::from(1), matching, max_terms, stats)?;
    Ok([first.state, second.state])
}

/// One Frobenius solution bounded at a tip: its coefficients C_0..C_{n−1} in
/// x, the tail bounds T_d ≥ Σ_{m≥n} m^(d)|C_m| and its state at the
/// matching point.
pub struct TipSolution {
    /// C_0..C_{n−1}.
    pub coeffs: Vec<TaylorModel>,
    /// T_0..T_3.
    pub tails: [Float; 4],
    /// (φ, φ', φ'', φ''') at the matching point, tails included.
    pub state: State,
}

/// The two Frobenius solutions bounded at the singular point η = `tip` of a
/// cone or wedge (C_0 = 1, C_1 = 0 and C_0 = 0, C_1 = 1 in
/// x = (tip − η)/(tip − η_m)), with the state at η = `matching`.
pub fn tip_series(
    ode: &OdeCoefficients,
    ring: &TaylorModelRing,
    tip: &Rational,
    matching: &Rational,
    max_terms: usize,
    stats: &mut ContinuationStats,
) -> Result<[TipSolution; 2], ModelFailure> {
    let h = Rational::from(matching - tip); // η = tip + h x, h < 0
    let local = ode.recentred(tip, &h);
    let lambda2_abs = Rational::from(ring.lambda2.abs_ref()) + &ring.lambda2_radius;
    let one = ring.constant(&Rational::from(1));
    let zero = ring.constant(&Rational::new());
    let mut out = Vec::with_capacity(2);
    for init in [[one.clone(), zero.clone()], [zero, one]] {
        let tol = tolerance(ring, &init);
        let mut n = 24usize;
        let (coeffs, tails) = loop {
            if super::cancel::check_current().is_err() {
                return Err(ModelFailure::Cancelled { at: tip.clone() });
            }
            if n > max_terms {
                return Err(ModelFailure::TipSeriesTooLong {
                    max_terms,
                    tolerance: tol,
                });
            }
            let coeffs = tip_coefficients(&local, ring, init.clone(), n).ok_or(ModelFailure::NotSharpTip)?;
            let rho = tip_majorant_ratios(&local, &ring.lambda1_bound(), &lambda2_abs, n)
                .expect("checked by tip_coefficients");
            if let Some(r) = geometric_ratio(&rho, n) {
                let tails = tail_bounds(&sup_window(&coeffs, rho.len() - 1), &r, n);
                if tails.iter().all(|t| *t <= tol) {
                    break (coeffs, tails);
                }
            }
            n += (n / 4).max(8);
        };
        stats.max_terms = stats.max_terms.max(n);
        stats.total_terms += n;
        let mut state = end_values(ring, &end_weights(ring, &h, n), &coeffs);
        widen_by_tails(&mut state, &tails, &h);
        out.push(TipSolution { coeffs, tails, state });
    }
    let second = out.pop().expect("two states");
    let first = out.pop().expect("two states");
    Ok([first, second])
}
