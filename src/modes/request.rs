//! The modes of a request, as the front end asks for them: a certificate
//! completed by labelled estimates where the proof stopped, and the
//! certified shape of one mode by the single series or the piecewise route.

use super::{
    ModeShape, PiecewiseShape, Sample, SolvedMode, certified_modes, certified_piecewise_shape, lambda1_midpoint,
    negative_mode, solved_modes,
};
use crate::boundary::{Problem, has_sharp_tip, plain_series_applies};
use crate::certify::{self, Certificate, CertifiedMode};
use crate::error::{AmdmError, Message, Parameter, Result};
use crate::roots::precision_for;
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
/// let o = CertifyOptions { modes: 2, digits: 10, max_terms: 16, lambda1_degree: None, ..Default::default() };
/// let mut cert = certify(&p, &Rational::new(), &o).unwrap();
/// estimate_missing(&p, &Rational::new(), &mut cert, 2, 10);
/// assert_eq!(cert.modes.len(), 2);
/// assert!(cert.modes.iter().all(|m| !m.certified));
/// assert!(cert.modes[1].reason.as_ref().unwrap().to_string().starts_with("estimated by the plain AMDM series"));
/// // Ω1 of the uniform free–free beam is 22.37328… (cos x cosh x = 1, Ω = x²)
/// assert!(cert.modes[0].bounds.omega_lo < 22.3733 && cert.modes[0].bounds.omega_hi > 22.3732);
/// ```
pub fn estimate_missing(problem: &Problem, lambda2: &Rational, cert: &mut Certificate, modes: usize, digits: u32) {
    if cert.modes.len() >= modes || truncated::check_series_reaches_end(problem).is_err() {
        return;
    }
    // fewer modes than asked always come with the reason
    let Some(why) = cert.stopped.clone() else {
        return;
    };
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
        cert.modes.push(CertifiedMode {
            index: m.index,
            bounds: m.bounds,
            certified: false,
            reason: Some(certify::NotCertifiedReason::EstimatedByPlainSeries {
                converged: m.converged,
                terms: m.terms,
                stopped: why.clone(),
            }),
        });
    }
}

/// What [`certified_shape`] is asked for.
#[derive(Clone, Debug)]
pub struct ShapeRequest {
    /// Mode number, from 1.
    pub mode: usize,
    /// Significant digits of Ω and of the shape's working precision.
    pub digits: u32,
    /// A fixed order n of the single series (default: chosen by convergence).
    pub terms: Option<usize>,
    /// Ceiling of the automatic search in n of the single series.
    pub max_terms: usize,
}

/// A mode shape at its certified eigenvalue: the single series about η = 0
/// (Eq. 39) or, for a beam with stations, point masses, springs or a dead end
/// load, the piecewise shape.
#[derive(Clone, Debug)]
pub enum CertifiedShape {
    /// The single series of Eq. (39).
    Series {
        /// The certified mode (its `terms` the order of the series).
        solved: SolvedMode,
        /// The shape.
        shape: ModeShape,
    },
    /// The piecewise shape of [`PiecewiseShape`].
    Piecewise {
        /// The certified mode.
        solved: SolvedMode,
        /// The shape (boxed: it is the larger variant).
        shape: Box<PiecewiseShape>,
    },
}

impl CertifiedShape {
    /// The certified mode the shape belongs to.
    pub fn solved(&self) -> &SolvedMode {
        match self {
            CertifiedShape::Series { solved, .. } | CertifiedShape::Piecewise { solved, .. } => solved,
        }
    }

    /// The shape on the grid η_k = k/(K−1), k = 0 … K−1.
    pub fn sample(&self, samples: usize) -> Result<Vec<Sample>> {
        match self {
            CertifiedShape::Series { shape, .. } => shape.sample(samples),
            CertifiedShape::Piecewise { shape, .. } => shape.sample(samples),
        }
    }
}

/// Why [`certified_shape`] failed: in the plain series about η = 0 that
/// chooses the order of the single series (its errors speak of modes, terms
/// and digits of that solve), or elsewhere.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ShapeError {
    /// The plain series could not solve the modes up to the one asked.
    Series(AmdmError),
    /// Any other failure (the certificate, the mode's kind, the shape).
    Other(AmdmError),
}

impl From<AmdmError> for ShapeError {
    fn from(e: AmdmError) -> Self {
        ShapeError::Other(e)
    }
}

impl From<ShapeError> for AmdmError {
    fn from(e: ShapeError) -> Self {
        match e {
            ShapeError::Series(e) | ShapeError::Other(e) => e,
        }
    }
}

impl std::fmt::Display for ShapeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ShapeError::Series(e) | ShapeError::Other(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for ShapeError {}

/// Mode `index` of a certificate (a certified positive mode, or a certified
/// negative real eigenvalue, shaped at its λ1 < 0), refused with the reason
/// otherwise: one of a complex pair (its shape is complex and its value an
/// estimate), an enclosure wider than the digits asked, or a number the
/// proof did not reach (with why it stopped).
pub(super) fn certified_mode(cert: &Certificate, index: usize) -> Result<SolvedMode> {
    if let Some(sp) = &cert.spectrum {
        if let Some(p) = sp.pairs.iter().find(|p| p.index == index || p.index + 1 == index) {
            return Err(AmdmError::invalid(
                Parameter::Mode,
                format!(
                    "mode {index} is one of the complex pair {}–{} (flutter), proved by the count of the argument principle: its shape is complex and its value an estimate, so no shape is exported",
                    p.index,
                    p.index + 1
                ),
            ));
        }
        if let Some(n) = sp.negative.iter().find(|n| n.index == index && n.certified) {
            return Ok(negative_mode(n, cert.truncation.max_terms));
        }
    }
    if let Some(m) = certified_modes(cert)
        .into_iter()
        .find(|m| m.index == index && m.converged)
    {
        return Ok(m);
    }
    let listed = cert.modes.iter().any(|m| m.index == index)
        || cert
            .spectrum
            .as_ref()
            .is_some_and(|sp| sp.negative.iter().any(|n| n.index == index));
    let why = match (&cert.stopped, listed) {
        (Some(s), _) => s.message(),
        (None, true) => Message::text("its enclosure is wider than the digits asked"),
        (None, false) => Message::text("the proof did not reach it"),
    };
    Err(AmdmError::limit_exceeded(
        Parameter::Mode,
        Message::text(format!("mode {index} is not certified: ")).then_message(why),
    ))
}

/// Whether the shape of `problem` is piecewise (several pieces, point masses,
/// springs or a dead end load, a sharp tip, or a zero of p within 21/20 of
/// η = 0, as the flare with β ≤ −1 has, where the series about η = 0
/// converges only for |η| < 1/|β|): the single series about η = 0 does not
/// apply.
pub fn shape_is_piecewise(problem: &Problem) -> bool {
    has_sharp_tip(problem) || !plain_series_applies(problem) || !single_series_converges_briskly(problem)
}

/// The smallest distance from η = 0 to a singular point of Eq. (17) (a zero
/// of p, complex ones included) that the single series about η = 0 is taken
/// at: it converges at η = 1 like (1/ρ)^m, so ρ ≤ 21/20 (the wedge of α = 2,
/// p = (1 + η)³, has ρ = 1 and no convergence at all) would take orders far
/// beyond any cap, and the piecewise route, which re-expands, takes it.
const MIN_SINGLE_SERIES_RADIUS: (u32, u32) = (21, 20);

/// Whether every zero of the one piece's p lies farther than
/// [`MIN_SINGLE_SERIES_RADIUS`] from η = 0.  A routing estimate (MPFR roots of
/// p by Aberth's method): both routes are certified, only their cost differs.
fn single_series_converges_briskly(problem: &Problem) -> bool {
    let Some(piece) = problem.beam.pieces().first() else {
        return true;
    };
    // p over one common denominator: its zeros are those of the numerators
    let p = crate::poly::QPoly::from_rationals(&piece.stiffness);
    if p.numerators().len() < 2 {
        return true;
    }
    let radius = rug::Float::with_val(64, Rational::from(MIN_SINGLE_SERIES_RADIUS));
    crate::roots::complex::all_roots(p.numerators(), 64)
        .iter()
        .all(|z| z.abs() > radius)
}

/// The shape of mode `request.mode` at its certified eigenvalue (docs/method.md
/// §5): the order of the single series is the one at which the plain series
/// converged for the mode; the eigenvalue is the certified one.  A mode the
/// proof does not reach, or one of a complex pair, is refused rather than
/// shaped; a negative real eigenvalue (λ1 < 0, statically unstable) is shaped
/// at its certified λ1 (docs/modes.md).
///
/// ```no_run
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::modes::{ShapeRequest, certified_shape};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// let r = ShapeRequest { mode: 1, digits: 12, terms: None, max_terms: 600 };
/// let s = certified_shape(&p, &Rational::new(), &r).unwrap();
/// assert!(s.solved().converged);
/// ```
pub fn certified_shape(
    problem: &Problem,
    lambda2: &Rational,
    request: &ShapeRequest,
) -> std::result::Result<CertifiedShape, ShapeError> {
    problem.beam.refuse_sprung("mode shapes")?;
    let index = request.mode;
    if shape_is_piecewise(problem) {
        let (solved, shape) = certified_piecewise_shape(problem, lambda2, index, request.digits)?;
        return Ok(CertifiedShape::Piecewise {
            solved,
            shape: Box::new(shape),
        });
    }
    let opts = SolveOptions {
        modes: index,
        digits: request.digits,
        terms: request.terms,
        lambda1_degree: None,
        max_terms: request.max_terms,
    };
    let sol = truncated::solve(problem, lambda2, &opts).map_err(ShapeError::Series)?;
    let modes = solved_modes(&sol);
    let Some(series_mode) = modes.iter().find(|m| m.index == index) else {
        return Err(ShapeError::Other(AmdmError::limit_exceeded(
            Parameter::Mode,
            format!("mode {index} was not solved: only {} mode(s) found", modes.len()),
        )));
    };
    // The eigenvalue the shape is evaluated at is the certified one (docs/method.md §5);
    // a mode the proof does not reach is refused rather than shaped.
    let cert = certify::certify(
        problem,
        lambda2,
        &certify::CertifyOptions {
            modes: index,
            digits: request.digits,
            max_terms: certify::DEFAULT_MAX_STEP_TERMS,
            lambda1_degree: None,
            ..Default::default()
        },
    )?;
    // a negative real eigenvalue is shaped like the others (at the exact λ1
    // inside its enclosure); a complex pair is refused (docs/modes.md)
    let solved = certified_mode(&cert, index)?;
    let shape = ModeShape::at(
        problem,
        lambda2,
        &lambda1_midpoint(&solved.bounds),
        index,
        series_mode.terms,
        precision_for(request.digits),
    )?;
    Ok(CertifiedShape::Series { solved, shape })
}
