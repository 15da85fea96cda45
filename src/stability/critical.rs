//! The first critical thrust: where two eigenvalue branches coalesce into a
//! complex pair (flutter) or one reaches λ1 = 0 (divergence).
//!
//! The route (docs/method.md §6):
//! 1. **Candidates, exactly.** The real roots in (0, B] of the discriminant
//!    Δ(λ2) of a coarse bivariate truncation D_{n1,W}(λ1, λ2)
//!    ([`super::discriminant`]), isolated by a Sturm sequence; for divergence,
//!    the real roots of its λ1⁰ coefficient.  The truncation keeps the
//!    weighted degree 4i + 3j ≤ W with W the largest value whose Δ has degree
//!    ≤ [`DISCRIMINANT_DEGREE_BUDGET`] (the Sturm chain of Δ is the cost).
//! 2. **Confirmation at full accuracy.** Around each candidate, in increasing
//!    order, the univariate D_{n,c}(λ1) of `solve` at exact dyadic λ2 gives the
//!    exact sign of its discriminant (flutter) or constant term (divergence) at
//!    the two ends of a bracket; a sign change proves a coalescence of the
//!    truncated determinant inside.  Sturm counts of the real roots in a λ1
//!    window at both ends classify it: two real roots lost = flutter (modes
//!    i, i+1 meet), one lost at λ1 = 0 = divergence.
//! 3. **Refinement** of the bracket by the Illinois variant of regula falsi,
//!    every sign exact, until its width is 2^−bits of λ2.
//! 4. **Convergence in n** as for a frequency: orders n < n' < … until two
//!    successive brackets agree to the requested digits.
//!
//! [`critical_by_root_count`] is a second, independent computation of the
//! same coalescence (bisection in λ2 on the number of real roots counted by
//! Sturm in a λ1 window; no resultant), used by the tests.

use super::discriminant::ThrustDeterminant;
use super::illinois::refine_bracket;
pub use super::kind::CriticalKind;
use super::resultant::discriminant;
use crate::boundary::{Problem, frequency_determinant};
use crate::error::{AmdmError, Parameter, Result};
use crate::poly::{QPoly, zpoly_derivative};
use crate::roots::precision_for;
use crate::roots::{Dyadic, SturmSequence, isolate_positive_roots, refine_root};
use crate::truncated::{self, SolveOptions};
use rug::ops::Pow;
use rug::{Float, Integer, Rational};

/// Largest degree of the coarse discriminant Δ(λ2) (its Sturm chain costs
/// about 0.5 s at degree 74 and 6 s at degree 120 for the uniform beam).
pub const DISCRIMINANT_DEGREE_BUDGET: usize = 80;

/// What to search for.
#[derive(Clone, Debug)]
pub struct CriticalOptions {
    /// Significant digits of the critical λ2.
    pub digits: u32,
    /// Search (0, max_thrust] in λ2.
    pub max_thrust: Rational,
    /// Coalescences among the first `modes` modes count.
    pub modes: usize,
    /// The term ceiling, read per route ([`CriticalOptions::terms_ceiling`]):
    /// on the discriminant route the ceiling of the order n of the truncated
    /// D_n (`None`: [`crate::truncated::DEFAULT_MAX_TERMS`]); on the scan
    /// route the most terms per re-expansion step of every certified
    /// spectrum and determinant model (`None`:
    /// [`crate::certify::DEFAULT_MAX_STEP_TERMS`]), a proof that needs more
    /// stopping with its typed error.
    pub max_terms: Option<usize>,
    /// Which route [`critical_thrust`] takes.
    pub route: CriticalRoute,
    /// On the scan route, prove below the bracket that the instability is
    /// the first (`scan::prove_first_stable`, docs/method.md §6.8).
    pub prove_first: bool,
}

/// The two routes to the first critical thrust (docs/method.md §6).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum CriticalRoute {
    /// Follow the certified spectrum from λ2 = 0 upward and refine on the
    /// Taylor model of the true determinant ([`super::scan`]); the default.
    #[default]
    Scan,
    /// The real roots of the exact discriminant of a coarse truncation,
    /// confirmed and converged in n ([`first_critical_by_discriminant`]).
    Discriminant,
}

/// The first critical thrust found by one of the routes.
#[derive(Clone, Debug)]
pub enum Critical {
    /// By the scan route (with the proved bracket, or the proof of
    /// instability for every thrust, when there is one).
    Scan(Box<super::scan::ScannedCritical>),
    /// By the discriminant route (converged in n; not certified).
    Discriminant(Box<CriticalThrust>),
}

/// The first critical thrust in (0, B] by the route `o.route` asks for, or
/// `None` if there is none; the options are checked first.
///
/// ```no_run
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::stability::critical::{Critical, CriticalOptions, critical_thrust};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// let o = CriticalOptions { digits: 10, ..CriticalOptions::default() };
/// let Some(Critical::Scan(c)) = critical_thrust(&p, &o).unwrap() else { panic!() };
/// // Beal (1965): P l²/(EI) ≈ 109.9 = 3 λ2 for the uniform beam
/// assert!(c.refined.lambda2_lo > 36.56 && c.refined.lambda2_hi < 36.57);
/// ```
///
/// # Errors
///
/// Those of [`check_options`]; of [`crate::certify::certify`] along the
/// scan (a [`crate::certify::Cancellation`] in effect stops it); and
/// [`AmdmError::ProofNotReached`] when a route cannot reach its answer.
pub fn critical_thrust(problem: &Problem, o: &CriticalOptions) -> Result<Option<Critical>> {
    problem.beam.refuse_sprung("critical thrusts")?;
    match o.route {
        CriticalRoute::Discriminant => {
            Ok(first_critical_by_discriminant(problem, o)?.map(|c| Critical::Discriminant(Box::new(c))))
        }
        CriticalRoute::Scan => {
            check_options(o)?;
            Ok(super::scan::first_critical_by_scan_proving(
                problem,
                o.modes,
                &o.max_thrust,
                o.digits,
                o.terms_ceiling(),
                o.prove_first,
            )?
            .map(|c| Critical::Scan(Box::new(c))))
        }
    }
}

impl Default for CriticalOptions {
    /// What `amdm critical` searches by default: 20 digits, 0 < λ2 ≤ 100,
    /// coalescences among the first 3 modes, the route's own term ceiling,
    /// by the scan route, with the proof that it is the first.
    ///
    /// ```
    /// let o = amdm::stability::critical::CriticalOptions::default();
    /// assert_eq!((o.digits, o.modes, o.max_terms, o.terms_ceiling()), (20, 3, None, 1400));
    /// assert_eq!(o.max_thrust, 100);
    /// assert!(o.prove_first);
    /// ```
    fn default() -> Self {
        CriticalOptions {
            digits: 20,
            max_thrust: Rational::from(100),
            modes: 3,
            max_terms: None,
            route: CriticalRoute::Scan,
            prove_first: true,
        }
    }
}

impl CriticalOptions {
    /// The term ceiling in force: `max_terms`, or the route's default
    /// ([`crate::truncated::DEFAULT_MAX_TERMS`] in n on the discriminant
    /// route, [`crate::certify::DEFAULT_MAX_STEP_TERMS`] per step on the scan).
    ///
    /// ```
    /// use amdm::stability::critical::{CriticalOptions, CriticalRoute};
    /// let o = CriticalOptions { route: CriticalRoute::Discriminant, ..CriticalOptions::default() };
    /// assert_eq!(o.terms_ceiling(), 600);
    /// ```
    pub fn terms_ceiling(&self) -> usize {
        self.max_terms.unwrap_or(match self.route {
            CriticalRoute::Scan => crate::certify::DEFAULT_MAX_STEP_TERMS,
            CriticalRoute::Discriminant => crate::truncated::DEFAULT_MAX_TERMS,
        })
    }
}

/// The critical λ2 at one truncation (n, c): an exact dyadic bracket with a
/// proved sign change of Δ (or of the λ1⁰ coefficient) of D_{n,c}.
#[derive(Clone, Debug)]
pub struct CriticalAtOrder {
    /// Truncation order n.
    pub terms: usize,
    /// λ1-degree c.
    pub lambda1_degree: usize,
    /// Lower end of the λ2 bracket.
    pub lambda2_lo: Rational,
    /// Upper end of the λ2 bracket.
    pub lambda2_hi: Rational,
    /// λ1 where the branches meet: the root of ∂D/∂λ1 between the merging
    /// pair at `lambda2_lo` (0 for divergence), enclosed.
    pub lambda1_lo: Float,
    /// Upper end of the λ1 enclosure.
    pub lambda1_hi: Float,
}

/// The first critical thrust, converged in n.
#[derive(Clone, Debug)]
pub struct CriticalThrust {
    /// Flutter or divergence.
    pub kind: CriticalKind,
    /// The modes that meet (1-based, counted below the critical thrust); for
    /// divergence both are the mode that reaches λ1 = 0.
    pub modes: (usize, usize),
    /// The result at the highest order tried.
    pub last: CriticalAtOrder,
    /// The result at the order before, for the convergence check.
    pub previous: Option<CriticalAtOrder>,
    /// Whether the two orders agree to the digits asked.
    pub converged: bool,
    /// 3 ∫₀¹ q: the factor with P l²/(E I0) = λ2 · 3∫q (docs/method.md §1).
    pub load_factor: Rational,
    /// What the coarse discriminant stage used: (n1, W, deg Δ, candidates).
    pub coarse: CoarseInfo,
}

/// The candidate stage, for the report.
#[derive(Clone, Debug, serde::Serialize)]
pub struct CoarseInfo {
    /// Truncation order n1 of the candidate stage.
    pub terms: usize,
    /// Total degree W kept in (λ1, λ2).
    pub weight: usize,
    /// Degree of the discriminant Δ(λ2).
    pub discriminant_degree: usize,
    /// Candidate λ2 values (flutter and divergence) in (0, B], ≈ 10 digits.
    pub candidates: Vec<String>,
}

/// The factor F with P l²/(E I0) = F λ2: 3∫₀¹ q (point masses included)
/// under inertia relief, 1 for an end force ([`crate::model::Beam::load_factor`]).
pub fn load_factor(problem: &Problem) -> Rational {
    problem.beam.load_factor()
}

/// D_{n,c}(λ1) at an exact λ2 with λ1^k removed, unnormalised: the same
/// polynomial (up to a constant) whose roots `solve` encloses.
pub fn fine_poly(problem: &Problem, lambda2: &Rational, n: usize, c: usize, k: usize) -> QPoly {
    frequency_determinant(problem, lambda2, n, Some(c + k))
        .raw
        .shift_down(k)
}

/// Exact sign and an MPFR value (round-to-nearest, used only to steer the
/// secant steps) of the discriminant of `p` in λ1.
fn disc_value(p: &QPoly, prec: u32) -> (i32, Float) {
    let num = p.numerators();
    if num.len() < 2 {
        return (0, Float::new(prec));
    }
    let d = discriminant(num);
    let e = 2 * (num.len() as u32 - 1) - 2;
    let scale = Float::with_val(prec, p.denominator()).pow(e);
    (d.cmp0() as i32, Float::with_val(prec, &d) / scale)
}

/// Exact sign and MPFR value of the λ1⁰ coefficient (divergence).
fn constant_value(p: &QPoly, prec: u32) -> (i32, Float) {
    let c = p.coeff(0);
    (c.cmp0() as i32, Float::with_val(prec, &c))
}

/// Real positive roots of `p`, the first `count`, enclosed to `bits`.
fn positive_roots(p: &QPoly, count: usize, bits: u32) -> (SturmSequence, Vec<(Float, Float)>) {
    let (_, prim) = p.content_and_primitive();
    let s = SturmSequence::new(&prim);
    let iso = isolate_positive_roots(&s, count);
    let r = iso
        .iter()
        .map(|it| {
            let e = refine_root(s.polynomial(), it, bits);
            (e.lo, e.hi)
        })
        .collect();
    (s, r)
}

/// A dyadic point at or just above the rational x (for Sturm counts).
fn dyadic_above(x: &Float) -> Dyadic {
    let mut y = Float::with_val(64, x);
    y.next_up();
    let (m, e) = y.to_integer_exp().expect("finite");
    Dyadic {
        mantissa: m,
        exponent: e,
    }
}

fn mid(a: &(Float, Float)) -> Float {
    Float::with_val(a.0.prec(), &a.0 + &a.1) / 2u32
}

/// The classification of a confirmed bracket: kind and 1-based modes.
#[allow(clippy::too_many_arguments)]
fn classify(
    problem: &Problem,
    a: &Rational,
    b: &Rational,
    n: usize,
    c: usize,
    k: usize,
    modes: usize,
    kind: CriticalKind,
) -> Option<(usize, usize)> {
    let pa = fine_poly(problem, a, n, c, k);
    let pb = fine_poly(problem, b, n, c, k);
    let (sa, ra) = positive_roots(&pa, modes + 2, 24);
    let (sb, _) = positive_roots(&pb, modes + 2, 24);
    match kind {
        CriticalKind::Flutter => {
            // the merging pair: the adjacent pair of smallest relative gap
            // among the first `modes` at the real side a
            let m = ra.len().min(modes);
            let i = (0..m.saturating_sub(1)).min_by(|&x, &y| {
                let gx = Float::with_val(64, mid(&ra[x + 1]) / mid(&ra[x]));
                let gy = Float::with_val(64, mid(&ra[y + 1]) / mid(&ra[y]));
                gx.partial_cmp(&gy).expect("finite")
            })?;
            // a window that holds the pair and nothing above it
            let top = if i + 2 < ra.len() {
                Float::with_val(64, mid(&ra[i + 1]) + mid(&ra[i + 2])) / 2u32
            } else {
                Float::with_val(64, mid(&ra[i + 1]) * 2u32)
            };
            let x = dyadic_above(&top);
            let count_a = sa.variations_at(&Dyadic::zero()) - sa.variations_at(&x);
            let count_b = sb.variations_at(&Dyadic::zero()) - sb.variations_at(&x);
            (count_a == count_b + 2).then_some((i + 1, i + 2))
        }
        CriticalKind::Divergence => {
            if ra.is_empty() {
                return None;
            }
            let top = if ra.len() > 1 {
                Float::with_val(64, mid(&ra[0]) + mid(&ra[1])) / 2u32
            } else {
                Float::with_val(64, mid(&ra[0]) * 2u32)
            };
            let x = dyadic_above(&top);
            let count_a = sa.variations_at(&Dyadic::zero()) - sa.variations_at(&x);
            let count_b = sb.variations_at(&Dyadic::zero()) - sb.variations_at(&x);
            (count_a == count_b + 1).then_some((1, 1))
        }
    }
}

/// Where the branches meet: the root of ∂D/∂λ1 between the merging roots
/// r_i < r_{i+1} of D_{n,c} at the real side `a` (Rolle), enclosed.
fn meeting_lambda1(p: &QPoly, i: usize, bits: u32) -> Option<(Float, Float)> {
    // the pair is only ~2^(−bits/2) apart this close to the fold
    let (_, roots) = positive_roots(p, i + 1, bits + 8);
    let (lo, hi) = (roots.get(i - 1)?.1.clone(), roots.get(i)?.0.clone());
    let (_, prim) = p.content_and_primitive();
    let dp = zpoly_derivative(&prim);
    let (_, droots) = positive_roots(&QPoly::from_integers(dp), i + 2, bits);
    droots.into_iter().find(|r| r.0 >= lo && r.1 <= hi)
}

/// The sign-change function of `kind` at one truncation.
fn kind_value(
    problem: &Problem,
    n: usize,
    c: usize,
    k: usize,
    kind: CriticalKind,
    prec: u32,
) -> impl Fn(&Rational) -> (i32, Float) + '_ {
    move |x: &Rational| {
        let p = fine_poly(problem, x, n, c, k);

        match kind {
            CriticalKind::Flutter => disc_value(&p, prec),
            CriticalKind::Divergence => constant_value(&p, prec),
        }
    }
}

/// Confirm, classify and refine one candidate at the truncation (n, c); None
/// if the full-accuracy determinant shows no coalescence of the wanted kind
/// among the first `modes` modes near it.
#[allow(clippy::too_many_arguments)]
fn confirm_at_order(
    problem: &Problem,
    centre: &Rational,
    start_width: &Rational,
    n: usize,
    c: usize,
    k: usize,
    kind: CriticalKind,
    o: &CriticalOptions,
) -> Option<(CriticalAtOrder, (usize, usize))> {
    let prec = precision_for(o.digits) + 32;
    let f = kind_value(problem, n, c, k, kind, prec);
    let mut w = start_width.clone();
    for _ in 0..8 {
        let a = Rational::from(centre - &w);
        let b = Rational::from(centre + &w);
        if a <= 0 {
            break;
        }
        let (sa, _) = f(&a);
        let (sb, _) = f(&b);
        if sa != 0 && sb != 0 && sa != sb {
            let modes = classify(problem, &a, &b, n, c, k, o.modes, kind)?;
            let bits = precision_for(o.digits) + 8;
            let (lo, hi) = refine_bracket(&f, a, b, bits, prec);
            let (l1lo, l1hi) = match kind {
                CriticalKind::Flutter => {
                    let p = fine_poly(problem, &lo, n, c, k);
                    meeting_lambda1(&p, modes.0, bits)?
                }
                CriticalKind::Divergence => (Float::new(prec), Float::new(prec)),
            };
            return Some((
                CriticalAtOrder {
                    terms: n,
                    lambda1_degree: c,
                    lambda2_lo: lo,
                    lambda2_hi: hi,
                    lambda1_lo: l1lo,
                    lambda1_hi: l1hi,
                },
                modes,
            ));
        }
        w *= 4u32;
        if w > Rational::from(centre.abs_ref()) / 4u32 {
            break;
        }
    }
    None
}

/// The coarse candidates: (λ2 approximations as rationals, kind), sorted.
fn coarse_candidates(problem: &Problem, o: &CriticalOptions) -> (CoarseInfo, Vec<(Rational, CriticalKind)>) {
    // the largest weight W whose discriminant fits the degree budget
    let mut weight = 16;
    let det;
    for w in (16..=200).step_by(2) {
        let k_guess = 2usize.min(w / 8);
        let c = (w - 4 * k_guess) / 4;
        let bound = ((2 * c).saturating_sub(1) * (w - 4 * k_guess)).saturating_sub(4 * c * c) / 3;
        if bound > DISCRIMINANT_DEGREE_BUDGET {
            break;
        }
        weight = w;
    }
    let n1 = (weight + 2).max(truncated::initial_order(problem.beam.beta(), 8, o.modes));
    let mut t = ThrustDeterminant::new(problem, n1, weight / 4, weight / 3);
    // if fewer λ1 powers were removed than guessed, shrink W to stay in budget
    loop {
        let mut tt = t.clone();
        tt.truncate_weight(weight);
        let c = tt.degree_lambda1();
        let wk = weight as i64 - 4 * tt.lambda1_power as i64;
        let bound = ((2 * c as i64 - 1) * wk - 4 * (c * c) as i64).max(0) as usize / 3;
        if bound <= DISCRIMINANT_DEGREE_BUDGET || weight <= 12 {
            det = Some(tt);
            break;
        }
        weight -= 2;
        t = ThrustDeterminant::new(problem, n1, weight / 4, weight / 3);
    }
    let det = det.expect("set in the loop");
    let disc = det.discriminant_in_lambda2();
    let mut cands: Vec<(Rational, CriticalKind)> = Vec::new();
    let bmax = &o.max_thrust * Rational::from((21, 20));
    let mut push_roots = |p: &[Integer], kind: CriticalKind| {
        if p.len() < 2 {
            return;
        }
        let s = SturmSequence::new(p);
        let total = s.count_positive();
        for it in isolate_positive_roots(&s, total) {
            if it.lo.to_rational() > bmax {
                break;
            }
            let e = refine_root(s.polynomial(), &it, 40);
            let x = Float::with_val(64, &e.lo + &e.hi).to_rational().expect("finite") / 2u32;
            cands.push((x, kind));
        }
    };
    push_roots(&disc, CriticalKind::Flutter);
    if let Some(a0) = det.coeffs.first() {
        let mut a0 = a0.clone();
        let z = a0.iter().take_while(|c| c.is_zero()).count();
        a0.drain(..z);
        push_roots(&a0, CriticalKind::Divergence);
    }
    cands.sort_by(|x, y| x.0.cmp(&y.0));
    let info = CoarseInfo {
        terms: n1,
        weight,
        discriminant_degree: disc.len().saturating_sub(1),
        candidates: cands
            .iter()
            .map(|(x, k)| {
                format!(
                    "{} ({})",
                    Float::with_val(40, x).to_string_radix(10, Some(10)),
                    k.name()
                )
            })
            .collect(),
    };
    (info, cands)
}

/// Validate the options.
pub fn check_options(o: &CriticalOptions) -> Result<()> {
    if o.max_thrust <= 0 {
        return Err(AmdmError::invalid(Parameter::MaxThrust, "must be positive"));
    }
    if o.max_thrust > 100_000 {
        return Err(AmdmError::limit_exceeded(Parameter::MaxThrust, "at most 100000"));
    }
    // the scan's ceiling caps one certified re-expansion step, the
    // discriminant's the order of the plain series
    let ceiling = o.terms_ceiling();
    if o.route == CriticalRoute::Scan && ceiling > crate::limits::MAX_STEP_TERMS {
        return Err(AmdmError::limit_exceeded(
            Parameter::MaxTerms,
            format!("at most {} terms per step", crate::limits::MAX_STEP_TERMS),
        ));
    }
    truncated::check_options(&SolveOptions {
        modes: o.modes,
        digits: o.digits,
        terms: None,
        lambda1_degree: None,
        max_terms: match o.route {
            CriticalRoute::Scan => ceiling.min(crate::limits::MAX_TERMS),
            CriticalRoute::Discriminant => ceiling,
        },
    })?;
    if o.modes < 2 {
        return Err(AmdmError::invalid(
            Parameter::Modes,
            "a coalescence needs at least 2 modes",
        ));
    }
    // both routes follow one mode above the last asked, so that a pair
    // meeting there is seen; refused here, not as a request for one more
    // mode than was given
    if o.modes >= crate::limits::MAX_MODES {
        return Err(AmdmError::limit_exceeded(
            Parameter::Modes,
            format!(
                "at most {} modes (the search follows one mode above the last)",
                crate::limits::MAX_MODES - 1
            ),
        ));
    }
    Ok(())
}

/// (n, c, k) of `solve` at λ2 = x for `modes` modes at `digits` digits: the
/// order at which the frequencies there converged, its λ1-degree c and the
/// removed power k of λ1.
fn solve_orders(
    problem: &Problem,
    x: &Rational,
    modes: usize,
    o: &CriticalOptions,
) -> Result<Vec<(usize, usize, usize)>> {
    let so = SolveOptions {
        modes,
        digits: o.digits,
        terms: None,
        lambda1_degree: None,
        max_terms: o.terms_ceiling(),
    };
    let sol = truncated::solve(problem, x, &so)?;
    let k = sol.removed.lambda1_power;
    let tried = &sol.orders_tried;
    let tail = &tried[tried.len().saturating_sub(2)..];
    Ok(tail
        .iter()
        .map(|&n| {
            let r = truncated::roots_at_order(problem, x, n, None, modes, o.digits);
            (n, r.lambda1_degree, k)
        })
        .collect())
}

fn agree(a: &CriticalAtOrder, b: &CriticalAtOrder, digits: u32) -> bool {
    let lo = a.lambda2_lo.clone().min(b.lambda2_lo.clone());
    let hi = a.lambda2_hi.clone().max(b.lambda2_hi.clone());
    let spread = Float::with_val(precision_for(digits), &(hi - &lo));
    let l = Float::with_val(precision_for(digits), &lo);
    spread <= truncated::digit_unit(&l, digits, precision_for(digits))
}

/// The first critical thrust in (0, B], or `None` if there is none.
///
/// ```no_run
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::stability::critical::{first_critical_by_discriminant, CriticalOptions, CriticalRoute};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// let o = CriticalOptions { digits: 12, route: CriticalRoute::Discriminant, ..CriticalOptions::default() };
/// let c = first_critical_by_discriminant(&p, &o).unwrap().unwrap();
/// // Beal (1965): P l²/(EI) ≈ 109.9 = 3 λ2 for the uniform beam
/// assert!(c.last.lambda2_lo > 36 && c.last.lambda2_hi < 37);
/// ```
///
/// # Errors
///
/// Those of [`check_options`]; [`AmdmError::ProofNotReached`] when the
/// discriminant does not converge in n within the ceiling.
pub fn first_critical_by_discriminant(problem: &Problem, o: &CriticalOptions) -> Result<Option<CriticalThrust>> {
    check_options(o)?;
    let (info, cands) = coarse_candidates(problem, o);
    for (x, kind) in cands {
        // the real side: a little below the candidate
        let below = &x * Rational::from((63, 64));
        let orders = match solve_orders(problem, &below, o.modes, o) {
            Ok(v) => v,
            Err(_) => continue,
        };
        let width = Rational::from(&x >> 12u32);
        let (n0, c0, k) = orders[0];
        let Some((first, modes)) = confirm_at_order(problem, &x, &width, n0, c0, k, kind, o) else {
            continue;
        };
        if first.lambda2_lo > o.max_thrust {
            continue;
        }
        // converge in n: the next orders as `solve` steps them
        let mut prev = first;
        let mut rest: Vec<(usize, usize)> = orders[1..].iter().map(|&(n, c, _)| (n, c)).collect();
        let mut converged = false;
        let mut last = prev.clone();
        let mut previous = None;
        loop {
            let (n, c) = match rest.pop() {
                Some(v) => v,
                None => {
                    let n = last.terms + (last.terms / 10).max(8);
                    if n > o.terms_ceiling() {
                        break;
                    }
                    let mid = Rational::from(&last.lambda2_lo + &last.lambda2_hi) / 2u32;
                    let r = truncated::roots_at_order(problem, &mid, n, None, o.modes + 1, o.digits);
                    (n, r.lambda1_degree.max(last.lambda1_degree))
                }
            };
            let centre = Rational::from(&prev.lambda2_lo + &prev.lambda2_hi) / 2u32;
            let w = Rational::from(&centre >> 20u32);
            let Some((cur, _)) = confirm_at_order(problem, &centre, &w, n, c, k, kind, o) else {
                break;
            };
            previous = Some(prev.clone());
            last = cur.clone();
            if agree(&prev, &cur, o.digits) {
                converged = true;
                break;
            }
            prev = cur;
        }
        return Ok(Some(CriticalThrust {
            kind,
            modes,
            last,
            previous,
            converged,
            load_factor: load_factor(problem),
            coarse: info,
        }));
    }
    Ok(None)
}

/// A second computation of a flutter coalescence, independent of resultants:
/// bisection in λ2 on the number of real roots of D_{n,c} that Sturm counts in
/// the λ1 window (0, top], between `lo` (where the count is `count_lo`) and
/// `hi` (where it is lower), to `bits` relative bits.
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::stability::critical::critical_by_root_count;
/// use rug::{Float, Rational};
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// // modes 1 and 2 (λ1 ≈ 500 and 3800 at λ2 = 0) lie below λ1 = 5000
/// let (lo, hi) = critical_by_root_count(&p, 64, 16, 2, &Rational::from(36), &Rational::from(37),
///     &Float::with_val(64, 5000), 20);
/// assert!(lo > 36.5 && hi < 36.7);
/// ```
#[allow(clippy::too_many_arguments)]
pub fn critical_by_root_count(
    problem: &Problem,
    n: usize,
    c: usize,
    k: usize,
    lo: &Rational,
    hi: &Rational,
    top: &Float,
    bits: u32,
) -> (Rational, Rational) {
    let x = dyadic_above(top);
    let count = |l2: &Rational| {
        let p = fine_poly(problem, l2, n, c, k);
        let (_, prim) = p.content_and_primitive();
        let s = SturmSequence::new(&prim);
        s.variations_at(&Dyadic::zero()) - s.variations_at(&x)
    };
    let (mut a, mut b) = (lo.clone(), hi.clone());
    let ca = count(&a);
    loop {
        let w = Rational::from(&b - &a);
        if w <= Rational::from(&a >> bits) {
            return (a, b);
        }
        let m = Rational::from(&a + &b) / 2u32;
        if count(&m) == ca {
            a = m;
        } else {
            b = m;
        }
    }
}
