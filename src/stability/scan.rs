//! The first critical thrust found by following the certified spectrum in λ2,
//! then refined on the Taylor model of the true determinant (docs/method.md §6.4).
//!
//! 1. **Scan.** From λ2 = 0 upward, the certified solver gives the first real
//!    eigenvalues λ1 (each enclosure proved, the mode index proved) at grid
//!    points.  A step is accepted when every tracked eigenvalue moved by less
//!    than a third of its distance to its neighbours, so the branches are
//!    matched unambiguously; otherwise the step is halved.  Near a coalescence
//!    the merging pair moves like √(λ2* − λ2), the steps shrink onto it, and
//!    the cell where two neighbours disappear together is the flutter bracket;
//!    the lowest eigenvalue falling to 0 and disappearing is divergence.
//! 2. **Refinement.** In the bracket the determinant is formed as a Taylor
//!    model in λ1 (`certify::determinant_model`: every series tail and
//!    rounding bounded), and the secant (Illinois) method is run on
//!    h(λ2) = P(u_e)/P''(u_e), u_e the critical point of P between the merging
//!    pair: h < 0 while the pair is real, h > 0 past the coalescence, h = 0
//!    where P = P' = 0.  For divergence h is the constant term of P with the
//!    rigid-body order divided out.
//! 3. **Convergence.** The refinement is repeated at 1.5 times the precision;
//!    the two results must agree to the digits asked.
//!
//! This route follows the true determinant (no truncation in n), so it finds
//! the first coalescence also where the series about η = 0 converges slowly
//! (cones); it is an estimate (the secant's last bracket is not a proof).

use super::critical::{CriticalKind, refine_bracket};
use crate::boundary::{Problem, zero_root_order};
use crate::certify::{
    CertifyOptions, ContinuationStats, DEFAULT_MAX_STEP_TERMS, choose_degree, determinant_model, has_sharp_tip,
    power_of_two_at_least,
};
use crate::error::{AmdmError, Result};
use crate::series::{TaylorModel, TaylorModelRing};
use rug::{Float, Rational};
use std::cell::RefCell;

/// Digits of the scan's spectra (enough to match branches).
const SCAN_DIGITS: u32 = 8;
/// The scan's largest step is B / STEPS_PER_RANGE.
const STEPS_PER_RANGE: u32 = 256;
/// Cells narrower than 2^-CELL_BITS · λ2 end the scan's bisection.
const CELL_BITS: u32 = 12;

/// The first change of the real spectrum found by the scan.
#[derive(Clone, Debug)]
pub struct Event {
    pub kind: CriticalKind,
    /// The modes that meet (1-based, below the event); (i, i) for divergence.
    pub modes: (usize, usize),
    /// The cell [lo, hi] of λ2 that holds it.
    pub lo: Rational,
    pub hi: Rational,
    /// λ1 of the merging pair at `lo` (its midpoint; 0 for divergence).
    pub lambda1: Float,
    /// λ1 of the mode above the pair at `lo` (the scale of the window).
    pub lambda1_above: Float,
    /// Grid points evaluated.
    pub evaluations: usize,
}

/// The certified real eigenvalues λ1 (midpoints of proved enclosures) of the
/// first `count` modes at `lambda2`; fewer if the proof stopped (as it does
/// when two eigenvalues are closer than its resolution).
pub fn certified_spectrum(problem: &Problem, lambda2: &Rational, count: usize) -> Result<Vec<Float>> {
    let o = CertifyOptions {
        modes: count,
        digits: SCAN_DIGITS,
        max_terms: DEFAULT_MAX_STEP_TERMS,
        lambda1_degree: None,
    };
    let c = crate::certify::certify(problem, lambda2, &o)?;
    Ok(c.modes
        .iter()
        .take_while(|m| m.certified)
        .map(|m| Float::with_val(128, &m.bounds.lambda1_lo + &m.bounds.lambda1_hi) / 2u32)
        .collect())
}

/// Distance from a[j] to its nearest neighbour (0 counts below a[0]).
fn spacing(a: &[Float], j: usize) -> Float {
    let below = if j == 0 {
        a[0].clone()
    } else {
        Float::with_val(128, &a[j] - &a[j - 1])
    };
    match a.get(j + 1) {
        Some(next) => {
            let above = Float::with_val(128, next - &a[j]);
            if above < below { above } else { below }
        }
        None => below,
    }
}

/// True when `b` continues `a` branch by branch on the first `track` modes.
fn continues(a: &[Float], b: &[Float], track: usize) -> bool {
    if a.len() < track || b.len() < track {
        return false;
    }
    (0..track).all(|j| {
        let moved = Float::with_val(128, &b[j] - &a[j]).abs();
        moved * 3u32 < spacing(a, j)
    })
}

/// Follow the certified spectrum from λ2 = 0 to `max_thrust` and return the
/// first cell where two of the first `modes` eigenvalues vanish together
/// (flutter) or the lowest vanishes at λ1 = 0 (divergence); `None` if the
/// spectrum continues to the end.
pub fn first_event(problem: &Problem, modes: usize, max_thrust: &Rational) -> Result<Option<Event>> {
    if has_sharp_tip(problem) {
        return Err(AmdmError::invalid(
            "--beta",
            "the sharp tip (β = 1) is certified only without thrust",
        ));
    }
    let track = modes;
    let count = modes + 1;
    let mut evaluations = 1;
    let mut a = Rational::new();
    let mut spec_a = certified_spectrum(problem, &a, count)?;
    if spec_a.len() < track {
        return Err(AmdmError::too_large(
            "--modes",
            format!("only {} eigenvalues were certified at λ2 = 0", spec_a.len()),
        ));
    }
    let h_max = Rational::from(max_thrust / STEPS_PER_RANGE);
    let mut h = h_max.clone();
    while a < *max_thrust {
        let b = Rational::from(&a + &h).min(max_thrust.clone());
        let spec_b = certified_spectrum(problem, &b, count)?;
        evaluations += 1;
        if continues(&spec_a, &spec_b, track) {
            a = b;
            spec_a = spec_b;
            h = Rational::from(&h * 2u32).min(h_max.clone());
            continue;
        }
        let scale = Rational::from(b.abs_ref()).max(Rational::from(1));
        if Rational::from(&b - &a) > scale >> CELL_BITS {
            h /= 2u32;
            continue;
        }
        // a cell too narrow to split further: classify what changed
        let j = (0..track)
            .find(|&j| {
                spec_b
                    .get(j)
                    .is_none_or(|x| Float::with_val(128, x - &spec_a[j]).abs() * 3u32 >= spacing(&spec_a, j))
            })
            .unwrap_or(0);
        let near = |x: &Float, y: &Float| Float::with_val(128, x - y).abs() * 3u32 < spacing(&spec_a, j + 2);
        let lost_pair = spec_a.len() > j + 2 && spec_b.get(j).is_none_or(|x| near(x, &spec_a[j + 2]));
        if j == 0 && spec_b.first().is_none_or(|x| x > &spec_a[0]) && !lost_pair {
            return Ok(Some(Event {
                kind: CriticalKind::Divergence,
                modes: (1, 1),
                lo: a,
                hi: b,
                lambda1: Float::with_val(128, 0),
                lambda1_above: spec_a[1].clone(),
                evaluations,
            }));
        }
        if lost_pair && j + 1 < modes {
            let pair = Float::with_val(128, &spec_a[j] + &spec_a[j + 1]) / 2u32;
            return Ok(Some(Event {
                kind: CriticalKind::Flutter,
                modes: (j + 1, j + 2),
                lo: a,
                hi: b,
                lambda1: pair,
                lambda1_above: spec_a[j + 2].clone(),
                evaluations,
            }));
        }
        // a pair appearing, or a change above the tracked modes: go on
        a = b;
        spec_a = spec_b;
        h = h_max.clone();
        if spec_a.len() < track {
            return Err(AmdmError::too_large(
                "--max-thrust",
                format!("at λ2 = {a} fewer than {track} real eigenvalues could be followed"),
            ));
        }
    }
    Ok(None)
}

/// P and its first two derivatives at u (MPFR, round to nearest: steering only).
fn eval3(p: &[Float], u: &Float, prec: u32) -> [Float; 3] {
    let mut v = [Float::new(prec), Float::new(prec), Float::new(prec)];
    for c in p.iter().rev() {
        v[2] = Float::with_val(prec, &v[2] * u) + Float::with_val(prec, &v[1] * 2u32);
        v[1] = Float::with_val(prec, &v[1] * u) + &v[0];
        v[0] = Float::with_val(prec, &v[0] * u) + c;
    }
    v
}

/// What the refinement needs at one λ2: Λ, the precision, the λ1-degree.
struct Model<'a> {
    problem: &'a Problem,
    lambda: Rational,
    prec: u32,
    degree: usize,
    rigid: usize,
}

impl Model<'_> {
    fn determinant(&self, lambda2: &Rational) -> Result<TaylorModel> {
        let ring = TaylorModelRing::new(self.prec, self.degree, self.lambda.clone(), lambda2.clone());
        let mut stats = ContinuationStats::default();
        determinant_model(self.problem, &ring, DEFAULT_MAX_STEP_TERMS, &mut stats)
            .map_err(|why| AmdmError::too_large("--digits", format!("the determinant model failed: {why}")))
    }

    /// h(λ2) and the critical point u_e (see the module notes).
    fn h(&self, lambda2: &Rational, kind: CriticalKind, u_guess: &Float) -> Result<(Float, Float)> {
        let det = self.determinant(lambda2)?;
        let p: Vec<Float> = det.coeffs[self.rigid.min(det.coeffs.len())..].to_vec();
        let prec = self.prec;
        if kind == CriticalKind::Divergence {
            let scale = p
                .iter()
                .fold(Float::new(prec), |s, c| s + Float::with_val(prec, c.abs_ref()));
            return Ok((Float::with_val(prec, &p[0] / &scale), Float::new(prec)));
        }
        // Newton on P'(u) = 0 from the guess
        let mut u = u_guess.clone();
        for _ in 0..200 {
            let [_, d1, d2] = eval3(&p, &u, prec);
            if d2.is_zero() {
                break;
            }
            let step = Float::with_val(prec, &d1 / &d2);
            u -= &step;
            if step.is_zero() || step.abs() < Float::with_val(prec, u.abs_ref()) >> (prec as i32 - 8) {
                break;
            }
        }
        let [v, _, d2] = eval3(&p, &u, prec);
        let h = Float::with_val(prec, &v / &d2) / Float::with_val(prec, u.square_ref());
        Ok((h, u))
    }
}

/// A refined critical thrust.
#[derive(Clone, Debug)]
pub struct Refined {
    pub lambda2_lo: Rational,
    pub lambda2_hi: Rational,
    /// λ1 where the branches meet (0 for divergence).
    pub lambda1: Float,
    pub precision: u32,
}

/// Refine the event's cell to 2^-bits relative by Illinois on h(λ2) at
/// working precision `prec`.
fn refine_at(problem: &Problem, e: &Event, bits: u32, prec: u32) -> Result<Refined> {
    // Λ only has to hold the meeting point (no proof is drawn here)
    let top = if e.kind == CriticalKind::Divergence {
        Float::with_val(64, &e.lambda1_above)
    } else {
        Float::with_val(64, &e.lambda1 * 1.5f64)
    };
    let lambda = power_of_two_at_least(&top);
    let sharp = has_sharp_tip(problem);
    let model = Model {
        problem,
        degree: choose_degree(problem, &lambda, prec),
        lambda: lambda.clone(),
        prec,
        rigid: zero_root_order(problem, &e.lo, sharp).max(zero_root_order(problem, &e.hi, sharp)),
    };
    let u = RefCell::new(Float::with_val(prec, &e.lambda1) / Float::with_val(prec, &lambda));
    let failure: RefCell<Option<AmdmError>> = RefCell::new(None);
    // h with its exact sign for the shared Illinois refinement; the critical
    // point u_e found at one λ2 starts Newton at the next.  An error ends the
    // refinement (sign 0) and is reported below.
    let h = |x: &Rational| -> (i32, Float) {
        let guess = u.borrow().clone();
        match model.h(x, e.kind, &guess) {
            Ok((v, ue)) => {
                *u.borrow_mut() = ue;
                (v.cmp0().map_or(0, |o| o as i32), v)
            }
            Err(err) => {
                *failure.borrow_mut() = Some(err);
                (0, Float::new(prec))
            }
        }
    };
    let (sa, _) = h(&e.lo);
    let (sb, _) = h(&e.hi);
    if let Some(err) = failure.borrow_mut().take() {
        return Err(err);
    }
    if sa == 0 || sa == sb {
        return Err(AmdmError::too_large(
            "--digits",
            "the refinement lost the sign change of h in the scan's cell",
        ));
    }
    let (a, b) = refine_bracket(&h, e.lo.clone(), e.hi.clone(), bits, prec);
    if let Some(err) = failure.borrow_mut().take() {
        return Err(err);
    }
    let u = u.into_inner();
    Ok(Refined {
        lambda2_lo: a,
        lambda2_hi: b,
        lambda1: Float::with_val(prec, &u * Float::with_val(prec, &lambda)),
        precision: prec,
    })
}

/// Refine `e` to `digits` significant digits, twice (at precision p and 1.5 p);
/// returns both and whether they agree.
pub fn refine(problem: &Problem, e: &Event, digits: u32) -> Result<(Refined, Refined, bool)> {
    let bits = (f64::from(digits) * std::f64::consts::LOG2_10).ceil() as u32 + 4;
    let prec = bits + 80;
    let first = refine_at(problem, e, bits, prec)?;
    let second = refine_at(problem, e, bits, prec + prec / 2)?;
    let centre = |r: &Refined| Rational::from(&r.lambda2_lo + &r.lambda2_hi) / 2u32;
    let diff = (centre(&first) - centre(&second)).abs();
    let agree = diff <= Rational::from(centre(&second).abs_ref()) >> (bits - 2);
    Ok((first, second, agree))
}

/// A proved enclosure of one coalescence (docs/method.md §6.5): for every λ2
/// in [lo, hi] D(a, λ2) ≠ 0 and D(b, λ2) ≠ 0; at `lo` exactly two real
/// eigenvalues lie in (a, b) and at `hi` none.  A real analytic family loses
/// real zeros only by a collision, so two eigenvalues meet in (a, b) at some
/// λ2 ∈ (lo, hi).
#[derive(Clone, Debug)]
pub struct CertifiedBracket {
    pub lo: Rational,
    pub hi: Rational,
    /// The λ1 window (a, b).
    pub window: (Rational, Rational),
}

fn centre_of(r: &Refined) -> Rational {
    Rational::from(&r.lambda2_lo + &r.lambda2_hi) / 2u32
}

fn mid_rational(b: &crate::certify::RootBounds) -> (Rational, Rational) {
    (
        b.lambda1_lo.to_rational().unwrap_or_default(),
        b.lambda1_hi.to_rational().unwrap_or_default(),
    )
}

/// Prove that the flutter coalescence of `e` lies in a bracket of relative
/// width 10^-digits around the refined value, or say why not.
///
/// The model over the λ2 interval widens with its radius (first order, no
/// cancellation), so when an edge check fails the value is refined to six more
/// digits and the narrower bracket is tried, twice at most.
pub fn certify_bracket(
    problem: &Problem,
    e: &Event,
    r: &Refined,
    digits: u32,
) -> std::result::Result<CertifiedBracket, String> {
    if e.kind != CriticalKind::Flutter {
        return Err("only flutter brackets are certified (a divergence meets the rigid-body root at λ1 = 0)".into());
    }
    let mut last = String::new();
    for extra in [0u32, 6, 12] {
        let refined;
        let r = if extra == 0 {
            r
        } else {
            let bits = (f64::from(digits + extra) * std::f64::consts::LOG2_10).ceil() as u32 + 4;
            refined = refine_at(problem, e, bits, bits + 80).map_err(|e| e.to_string())?;
            &refined
        };
        match bracket_at(problem, e, r, digits + extra) {
            Ok(b) => return Ok(b),
            Err(why) => last = why,
        }
    }
    Err(last)
}

fn bracket_at(problem: &Problem, e: &Event, r: &Refined, digits: u32) -> std::result::Result<CertifiedBracket, String> {
    let c = centre_of(r);
    let ten = Rational::from(rug::Integer::from(rug::Integer::u_pow_u(10, digits)));
    let half = Rational::from(c.abs_ref()) / ten / 2u32;
    let w = half.max(Rational::from(&r.lambda2_hi - &r.lambda2_lo));
    let (lo, hi) = (Rational::from(&c - &w), Rational::from(&c + &w));
    let p = e.modes.0;
    let run = |l2: &Rational, modes: usize, digits: u32| {
        let o = CertifyOptions {
            modes,
            digits,
            max_terms: DEFAULT_MAX_STEP_TERMS,
            lambda1_degree: None,
        };
        let cert = crate::certify::certify(problem, l2, &o).map_err(|e| e.to_string())?;
        if cert.modes.len() < modes || cert.modes.iter().any(|m| !m.certified) {
            return Err(format!(
                "the spectrum at λ2 = {:.10} was not certified: {}",
                Float::with_val(64, l2),
                cert.stopped.unwrap_or_default()
            ));
        }
        Ok(cert.modes.iter().map(|m| mid_rational(&m.bounds)).collect::<Vec<_>>())
    };
    // below: modes p, p+1 real, inside (a, b), with their neighbours outside
    let below = run(&lo, p + 2, digits + 6)?;
    let a = if p == 1 {
        Rational::from(&below[0].0 / 2u32)
    } else {
        Rational::from(&below[p - 2].1 + &below[p - 1].0) / 2u32
    };
    let b = Rational::from(&below[p].1 + &below[p + 1].0) / 2u32;
    // above: no real eigenvalue in (a, b)
    let above = run(&hi, p, 8)?;
    if (p >= 2 && above[p - 2].1 >= a) || above[p - 1].0 <= b {
        return Err("at the upper end the window (a, b) is not empty".into());
    }
    // and no eigenvalue crosses a or b for any λ2 in [lo, hi]
    // the disc only has to hold the window (no Cauchy estimate is used here),
    // and the smaller Λ the less the λ2 interval widens the model
    let lambda = power_of_two_at_least(&Float::with_val(64, &b));
    let prec = 160;
    let ring = TaylorModelRing::new(prec, choose_degree(problem, &lambda, prec), lambda.clone(), c.clone())
        .with_lambda2_radius(w.clone());
    let mut stats = ContinuationStats::default();
    let det = determinant_model(problem, &ring, DEFAULT_MAX_STEP_TERMS, &mut stats)?;
    let rem = det.rem.to_rational().ok_or("the model's bound is not finite")?;
    for edge in [&a, &b] {
        let u = Rational::from(edge / &lambda);
        let mut value = Rational::new();
        for coeff in det.coeffs.iter().rev() {
            value *= &u;
            value += coeff.to_rational().ok_or("a coefficient is not finite")?;
        }
        if value.abs() <= rem {
            return Err(format!(
                "|D| is not proved away from 0 at the window edge λ1 = {:.8} over the bracket",
                Float::with_val(64, edge)
            ));
        }
    }
    Ok(CertifiedBracket { lo, hi, window: (a, b) })
}

/// The first critical thrust by the scan route.
#[derive(Clone, Debug)]
pub struct ScannedCritical {
    pub event: Event,
    /// The refinement at the higher precision (the printed value).
    pub refined: Refined,
    /// The refinement at the lower precision (the comparison).
    pub check: Refined,
    /// The two refinements agree to the digits asked.
    pub converged: bool,
    /// F with P l²/(E I_ref) = F λ2 (`critical::load_factor`).
    pub load_factor: Rational,
    /// The proved bracket of this coalescence, or why there is none.
    pub bracket: std::result::Result<CertifiedBracket, String>,
}

/// The first critical thrust below `max_thrust` among the first `modes`
/// modes, to `digits` digits (module notes); `None` if the spectrum
/// continues to `max_thrust`.
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::stability::scan::first_critical;
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// let c = first_critical(&p, 3, &Rational::from(100), 10).unwrap().unwrap();
/// // Beal (1965): P l²/(EI) ≈ 109.9 = 3 λ2 for the uniform beam
/// assert!(c.refined.lambda2_lo > 36.56 && c.refined.lambda2_hi < 36.57);
/// ```
pub fn first_critical(
    problem: &Problem,
    modes: usize,
    max_thrust: &Rational,
    digits: u32,
) -> Result<Option<ScannedCritical>> {
    let Some(event) = first_event(problem, modes, max_thrust)? else {
        return Ok(None);
    };
    let (check, refined, converged) = refine(problem, &event, digits)?;
    let bracket = certify_bracket(problem, &event, &refined, digits);
    Ok(Some(ScannedCritical {
        event,
        refined,
        check,
        converged,
        load_factor: super::critical::load_factor(problem),
        bracket,
    }))
}
