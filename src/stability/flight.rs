//! The spectrum through a flight: each state's beam certified as `solve`
//! certifies one (docs/method.md §5), states in parallel with the `parallel`
//! feature, and the places where two neighbouring modes come closest between
//! states (a crossing or a veering: docs/vehicle-file.md, "Flight states").

use super::critical::{Critical, CriticalOptions, check_options, critical_thrust};
use super::sweep::{ModeKind, SweepOptions, SweepPoint, point_from};
use crate::boundary::Problem;
use crate::error::{AmdmError, Parameter, Result};
#[cfg(feature = "parallel")]
use rayon::prelude::*;
use rug::{Float, Rational};

/// The modes of every state (`problems[k]` at its thrust λ2), in the one
/// numbering of `solve` (docs/method.md §5.7); `progress` is called once per
/// finished state. One result per state, in order. Consecutive states are
/// taken in runs, each proof starting where the one before it ended
/// ([`crate::certify::FirstPass`]: only the cost depends on it), two runs
/// per thread.
pub fn flight_points(
    problems: &[(Problem, Rational)],
    o: &SweepOptions,
    progress: &(dyn Fn() + Sync),
) -> Vec<Result<SweepPoint>> {
    let run = |run: &[(Problem, Rational)]| {
        let mut start = None;
        run.iter()
            .map(|(p, l2)| {
                let r = point_from(p, l2, o, start.as_ref());
                progress();
                r.map(|(point, last)| {
                    start = Some(last);
                    point
                })
            })
            .collect::<Vec<_>>()
    };
    #[cfg(feature = "parallel")]
    let runs: Vec<Vec<Result<SweepPoint>>> = problems
        .par_chunks(problems.len().div_ceil(2 * rayon::current_num_threads()).max(1))
        .map(run)
        .collect();
    #[cfg(not(feature = "parallel"))]
    let runs: Vec<Vec<Result<SweepPoint>>> = problems.chunks(problems.len().max(1)).map(run).collect();
    runs.into_iter().flatten().collect()
}

/// The first critical thrust of every state's beam (`problems[k]`; its own
/// thrust is not used), searched as [`critical_thrust`] searches it with `o`,
/// states in parallel with the `parallel` feature; `progress` is called once
/// per finished state. One result per state, in order: the margins of
/// `amdm flight --margins` ([`super::margin::state_margin`]).
///
/// # Errors
/// More than [`crate::limits::MAX_MARGIN_STATES`] states (refused before
/// any work, [`Parameter::Margins`]) or options [`check_options`] refuses;
/// then per state those of [`critical_thrust`].
pub fn flight_criticals(
    problems: &[(Problem, Rational)],
    o: &CriticalOptions,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<Result<Option<Critical>>>> {
    check_margin_states(problems.len())?;
    check_options(o)?;
    let one = |(p, _): &(Problem, Rational)| {
        let r = critical_thrust(p, o);
        progress();
        r
    };
    #[cfg(feature = "parallel")]
    let out = problems.par_iter().map(one).collect();
    #[cfg(not(feature = "parallel"))]
    let out = problems.iter().map(one).collect();
    Ok(out)
}

/// Refuses more than [`crate::limits::MAX_MARGIN_STATES`] states with
/// margins, so a caller can refuse before any work.
///
/// ```
/// use amdm::stability::flight::check_margin_states;
/// assert!(check_margin_states(5).is_ok());
/// assert!(check_margin_states(amdm::limits::MAX_MARGIN_STATES + 1).is_err());
/// ```
///
/// # Errors
/// [`AmdmError::LimitExceeded`] for [`Parameter::Margins`].
pub fn check_margin_states(count: usize) -> Result<()> {
    if count > crate::limits::MAX_MARGIN_STATES {
        return Err(AmdmError::limit_exceeded(
            Parameter::Margins,
            format!(
                "at most {} states with margins (each a critical-thrust search, seconds each), not {count}",
                crate::limits::MAX_MARGIN_STATES
            ),
        ));
    }
    Ok(())
}

/// Two neighbouring modes that come closest at a state between others.
#[derive(Clone, Debug, PartialEq)]
pub struct CloseApproach {
    /// The lower of the two mode numbers (the other is `mode + 1`).
    pub mode: usize,
    /// The state (index into the points) where their relative gap is least.
    pub at: usize,
    /// The relative gap (Ω_{i+1} − Ω_i)/Ω_i there (a drawing value, f64).
    pub gap: f64,
}

/// The relative gap of real modes `i` and `i + 1` at a point, when both are
/// real there.
fn relative_gap(p: &SweepPoint, i: usize) -> Option<f64> {
    let real = |k: usize| {
        p.modes
            .iter()
            .find(|m| m.index == k && m.kind == ModeKind::Real)
            .map(|m| m.omega_re.clone())
    };
    let (a, b) = (real(i)?, real(i + 1)?);
    let gap = Float::with_val(a.prec(), &b - &a) / &a;
    Some(gap.to_f64())
}

/// The relative gap below which a closest approach is marked.
pub const CLOSE_APPROACH_GAP: f64 = 0.1;

/// Where neighbouring real modes come closest: at a state whose relative gap
/// is below [`CLOSE_APPROACH_GAP`] and below those of the states on both sides (within one `run` of states
/// with the same parts: `same_parts(k)` says whether states k and k + 1
/// have them). The numbering at each state is by frequency and proved, so
/// a mode is never swapped silently; across such a minimum the two modes
/// may have crossed or veered, and which curve continues which is not proved.
pub fn close_approaches(points: &[SweepPoint], same_parts: &dyn Fn(usize) -> bool) -> Vec<CloseApproach> {
    let modes = points.iter().map(|p| p.modes.len()).max().unwrap_or(0);
    let mut out = Vec::new();
    for i in 1..modes {
        for k in 1..points.len().saturating_sub(1) {
            if !(same_parts(k - 1) && same_parts(k)) {
                continue;
            }
            let (Some(a), Some(g), Some(c)) = (
                relative_gap(&points[k - 1], i),
                relative_gap(&points[k], i),
                relative_gap(&points[k + 1], i),
            ) else {
                continue;
            };
            if g < CLOSE_APPROACH_GAP && g < a && g < c {
                out.push(CloseApproach { mode: i, at: k, gap: g });
            }
        }
    }
    out
}
