//! The modes of a request, as the front end asks for them: a certificate
//! completed by labelled estimates where the proof stopped, and the
//! certified shape of one mode by the single series or the piecewise route.

use crate::boundary::Problem;
use crate::certify::{Certificate, CertifiedMode};
use crate::truncated::{self, SolveOptions};
use rug::Rational;

/// Complete `cert` to `modes` modes: the modes the certified path did not
/// reach (it stopped, `cert.stopped` says why) are estimated by the plain
/// AMDM series about η = 0 (its convergence check in n, Eq. 37) and appended
/// with `certified: false` and a reason that says they are estimates, whether
/// the series converged, and why there is no certificate.  Nothing is
/// appended when the series cannot reach η = 1 (a general beam with stations)
/// or fails.
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::certify::{CertifyOptions, certify};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::modes::estimate_missing;
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// // 16 terms per step cannot carry a proof; the modes are estimated instead
/// let o = CertifyOptions { modes: 2, digits: 10, max_terms: 16, lambda1_degree: None };
/// let mut cert = certify(&p, &Rational::new(), &o).unwrap();
/// estimate_missing(&p, &Rational::new(), &mut cert, 2, 10);
/// assert_eq!(cert.modes.len(), 2);
/// assert!(cert.modes.iter().all(|m| !m.certified));
/// assert!(cert.modes[1].reason.as_deref().unwrap().starts_with("estimated by the plain AMDM series"));
/// // Ω1 of the uniform free–free beam is 22.37328… (cos x cosh x = 1, Ω = x²)
/// assert!(cert.modes[0].bounds.omega_lo < 22.3733 && cert.modes[0].bounds.omega_hi > 22.3732);
/// ```
pub fn estimate_missing(problem: &Problem, lambda2: &Rational, cert: &mut Certificate, modes: usize, digits: u32) {
    if cert.modes.len() >= modes || truncated::check_series_reaches_end(problem).is_err() {
        return;
    }
    let why = cert.stopped.clone().unwrap_or_default();
    let opts = SolveOptions {
        modes,
        digits,
        terms: None,
        lambda1_degree: None,
        max_terms: truncated::DEFAULT_MAX_TERMS,
    };
    let Ok(sol) = truncated::solve(problem, lambda2, &opts) else {
        return;
    };
    for m in sol.modes.into_iter().skip(cert.modes.len()) {
        let status = if m.converged { "converged" } else { "NOT converged" };
        cert.modes.push(CertifiedMode {
            index: m.index,
            bounds: m.bounds,
            certified: false,
            reason: Some(format!(
                "estimated by the plain AMDM series ({status} at n = {}); no certificate: {why}",
                m.terms
            )),
        });
    }
}
