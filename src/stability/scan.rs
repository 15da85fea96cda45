//! The first critical thrust found by following the certified spectrum in λ2,
//! then refined on the Taylor model of the true determinant (docs/method.md §6.4).
//!
//! 1. **Scan.** From λ2 = 0 upward, the certified solver gives the first real
//!    eigenvalues λ1 (each enclosure proved, the mode index proved) at grid
//!    points.  A step is accepted when every tracked eigenvalue moved by less
//!    than a third of its distance to its neighbours, so the branches are
//!    matched unambiguously; otherwise the step is halved (and doubled after
//!    a step that used under a quarter of that room).  The first step where
//!    the proved counts change cleanly (one more negative eigenvalue, or one
//!    more complex pair with one adjacent pair gone) is the cell handed to the
//!    refinement; when that fails, or the change is not clean, the cell is
//!    halved to 2^-12 λ2 first: two neighbours disappearing together is
//!    flutter, the lowest eigenvalue falling below 0 is divergence.
//! 2. **Refinement.** In the bracket the determinant is formed as a Taylor
//!    model in λ1 (`certify::determinant_model`: every series tail and
//!    rounding bounded), and the secant (Illinois) method is run on
//!    h(λ2) = P(u_e)/P''(u_e), u_e the critical point of P between the merging
//!    pair: h < 0 while the pair is real, h > 0 past the coalescence, h = 0
//!    where P = P' = 0.  For divergence h is the constant term of P with the
//!    rigid-body order divided out, on the unit disc in λ1.
//! 3. **Convergence.** The refinement is repeated at 1.5 times the precision;
//!    the two results must agree to the digits asked.
//!
//! This route follows the true determinant (no truncation in n), so it finds
//! the first coalescence also where the series about η = 0 converges slowly
//! (cones); it is an estimate (the secant's last bracket is not a proof).

mod bracket;
mod cover;
mod first;
mod follow;
mod lambda2_models;
mod refine;

pub use bracket::{CertifiedBracket, certify_bracket};
pub use cover::{CoverStop, INSTABILITY_MIN_CELL_BITS, INSTABILITY_TRIES, StaticInstability, prove_static_instability};
pub use first::{FIRST_MIN_CELL_BITS, FIRST_TRIES, FirstStability, FirstStop, prove_first_stable};
pub use follow::{Event, ScanSpectrum, certified_spectrum, first_event, spectrum_at, spectrum_from};
pub use lambda2_models::model_in_lambda2;
pub use refine::{Refined, refine};

use crate::boundary::Problem;
use crate::certify::DEFAULT_MAX_STEP_TERMS;
use crate::error::{AmdmError, Message, Result};
use follow::first_event_in;
use rug::Rational;

/// A step of a proof about the critical thrust (a bracket, a range of static
/// instability) that did not go through, and why.
fn not_proved(why: impl Into<String>) -> AmdmError {
    AmdmError::ProofNotReached {
        quantity: None,
        reason: Message::text(why),
    }
}

/// The scan's event whose refinement failed (`why`): the value is the scan
/// cell's, not converged, and nothing is certified; the reason is the
/// bracket's (a valid beam whose refinement does not close is reported, not an
/// error).
fn unrefined(problem: &Problem, event: Event, why: AmdmError) -> ScannedCritical {
    // precision 0: not refined (the report prints the cell's midpoint as such)
    let cell = Refined {
        lambda2_lo: event.lo.clone(),
        lambda2_hi: event.hi.clone(),
        lambda1: event.lambda1.clone(),
        precision: 0,
    };
    ScannedCritical {
        refined: cell.clone(),
        check: cell,
        converged: false,
        load_factor: problem.beam.load_factor(),
        bracket: Err(AmdmError::ProofNotReached {
            quantity: None,
            reason: why
                .message()
                .then("; the value printed is the midpoint of the scan's cell, an estimate"),
        }),
        static_instability: None,
        first: None,
        event,
    }
}

/// The first critical thrust by the scan route.
#[derive(Clone, Debug)]
pub struct ScannedCritical {
    /// The event the scan found.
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
    pub bracket: Result<CertifiedBracket>,
    /// For a divergence from λ2 = 0⁺ (`event.from_zero_thrust`): the proof
    /// that a negative eigenvalue exists at every thrust of a range, or why
    /// there is none.
    pub static_instability: Option<Result<StaticInstability>>,
    /// The proof that the instability is the first (docs/method.md §6.8):
    /// the cells of [0, bracket.lo], when a bracket is proved and the proof
    /// was asked for.
    pub first: Option<FirstStability>,
}

impl ScannedCritical {
    /// Whether the value is a refinement's: false for an event whose
    /// refinement did not close (its `refined` is the scan's cell, precision
    /// 0; a divergence from λ2 = 0⁺ has nothing to refine and counts as
    /// refined).
    pub fn is_refined(&self) -> bool {
        self.refined.precision != 0 || self.event.from_zero_thrust
    }
}

/// The first critical thrust below `max_thrust` among the first `modes`
/// modes, to `digits` digits (module notes); `None` if the spectrum
/// continues to `max_thrust`.
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::stability::scan::first_critical_by_scan;
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// let c = first_critical_by_scan(&p, 3, &Rational::from(100), 10).unwrap().unwrap();
/// // Beal (1965): P l²/(EI) ≈ 109.9 = 3 λ2 for the uniform beam
/// assert!(c.refined.lambda2_lo > 36.56 && c.refined.lambda2_hi < 36.57);
/// ```
pub fn first_critical_by_scan(
    problem: &Problem,
    modes: usize,
    max_thrust: &Rational,
    digits: u32,
) -> Result<Option<ScannedCritical>> {
    first_critical_by_scan_capped(problem, modes, max_thrust, digits, DEFAULT_MAX_STEP_TERMS)
}

/// [`first_critical_by_scan`] with at most `step_terms` terms per re-expansion step
/// of every certified spectrum and determinant model it draws on (the
/// default is [`DEFAULT_MAX_STEP_TERMS`]); a proof that needs more stops with
/// its typed error.
pub fn first_critical_by_scan_capped(
    problem: &Problem,
    modes: usize,
    max_thrust: &Rational,
    digits: u32,
    step_terms: usize,
) -> Result<Option<ScannedCritical>> {
    first_critical_by_scan_proving(problem, modes, max_thrust, digits, step_terms, false)
}

/// [`first_critical_by_scan_capped`], and when `prove_first` and the bracket
/// is proved, the proof that nothing happens below it
/// ([`prove_first_stable`] on [0, bracket.lo], docs/method.md §6.8; the field
/// `first`).
///
/// ```no_run
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::stability::scan::first_critical_by_scan_proving;
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// let c = first_critical_by_scan_proving(&p, 3, &Rational::from(100), 10, 1000, true).unwrap().unwrap();
/// assert!(c.first.unwrap().windows_proved());
/// ```
///
/// # Errors
///
/// Those of [`first_critical_by_scan`]; a [`crate::certify::Cancellation`]
/// in effect stops the proof of the first too.
pub fn first_critical_by_scan_proving(
    problem: &Problem,
    modes: usize,
    max_thrust: &Rational,
    digits: u32,
    step_terms: usize,
    prove_first: bool,
) -> Result<Option<ScannedCritical>> {
    let Some(event) = first_event(problem, modes, max_thrust, step_terms)? else {
        return Ok(None);
    };
    let mut found = finish_critical(problem, modes, event, max_thrust, digits, step_terms)?;
    if prove_first
        && let Some(c) = found.as_mut()
        && let Ok(b) = &c.bracket
    {
        // the windows follow the modes asked and the pair that meets
        let k = modes.max(c.event.positive_position + 1);
        c.first = Some(prove_first_stable(problem, &b.lo, k, FIRST_TRIES, step_terms)?);
    }
    Ok(found)
}

/// The first critical thrust in the cell [lo, hi] of a grid (a sweep's cell
/// where the kinds change), found, refined and bracketed as by
/// [`first_critical_by_scan`].
pub fn critical_in_cell(
    problem: &Problem,
    modes: usize,
    lo: &Rational,
    hi: &Rational,
    digits: u32,
) -> Result<Option<ScannedCritical>> {
    let h_max = Rational::from(hi - lo) / 8u32;
    let Some(event) = first_event_in(problem, modes, lo, hi, &h_max, true, DEFAULT_MAX_STEP_TERMS)? else {
        return Ok(None);
    };
    finish_critical(problem, modes, event, hi, digits, DEFAULT_MAX_STEP_TERMS)
}

/// Refine, check and bracket the scan's event; a wide cell whose refinement
/// fails is first narrowed as the scan does (halving to 2^-CELL_BITS λ2).
fn finish_critical(
    problem: &Problem,
    modes: usize,
    event: Event,
    max_thrust: &Rational,
    digits: u32,
    step_terms: usize,
) -> Result<Option<ScannedCritical>> {
    if event.from_zero_thrust {
        // unstable from λ2 = 0⁺: nothing to refine; prove it on the range
        let at_start = Refined {
            lambda2_lo: Rational::new(),
            lambda2_hi: Rational::new(),
            lambda1: event.lambda1.clone(),
            precision: 0,
        };
        let proof = prove_static_instability(problem, max_thrust, step_terms);
        return Ok(Some(ScannedCritical {
            refined: at_start.clone(),
            check: at_start,
            converged: true,
            load_factor: problem.beam.load_factor(),
            bracket: Err(not_proved("a divergence from λ2 = 0⁺ has no bracket")),
            static_instability: Some(proof),
            first: None,
            event,
        }));
    }
    let (event, (check, refined, converged)) = match refine(problem, &event, digits, step_terms) {
        Ok(r) => (event, r),
        Err(first_try) => {
            let h_max = Rational::from(&event.hi - &event.lo) / 2u32;
            match first_event_in(problem, modes, &event.lo, &event.hi, &h_max, false, step_terms)? {
                Some(mut narrow) if !narrow.from_zero_thrust => {
                    narrow.evaluations += event.evaluations;
                    match refine(problem, &narrow, digits, step_terms) {
                        Ok(r) => (narrow, r),
                        Err(why) => return Ok(Some(unrefined(problem, narrow, why))),
                    }
                }
                _ => return Ok(Some(unrefined(problem, event, first_try))),
            }
        }
    };
    let bracket = certify_bracket(problem, &event, &refined, digits, step_terms);
    Ok(Some(ScannedCritical {
        event,
        refined,
        check,
        converged,
        load_factor: problem.beam.load_factor(),
        bracket,
        static_instability: None,
        first: None,
    }))
}
