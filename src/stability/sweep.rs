//! Frequency–thrust curves Ω_i(λ2) on an exact rational grid, in parallel.
//!
//! At each grid point λ2_k = A + k(B − A)/K (exact rationals) the real modes
//! are certified ([`frequencies_at`]: each enclosure and the mode index
//! proved, docs/method.md §5).  The numbering is the one of `solve` (§5.7):
//! by Re λ1, negative real eigenvalues (divergence, Ω = i√|λ1|, proved)
//! first, a complex pair (flutter, counted by proof, located by estimate)
//! taking two numbers.

use crate::boundary::Problem;
use crate::certify::{self, Certificate, CertifyOptions};
use crate::error::{AmdmError, Message, Parameter, Result};
use crate::roots::{RootBounds, precision_for};
#[cfg(feature = "parallel")]
use rayon::prelude::*;
use rug::{Float, Rational};

/// Largest number of grid steps K.
pub const MAX_STEPS: usize = crate::limits::MAX_SWEEP_STEPS;
/// Largest |λ2| accepted in a sweep (the series needs ever more terms).
pub const MAX_SWEEP_THRUST: u32 = crate::limits::MAX_THRUST;

/// The grid and what to compute at each point.
#[derive(Clone, Debug)]
pub struct SweepOptions {
    /// First thrust A (λ2).
    pub from: Rational,
    /// Last thrust B (λ2), B > A.
    pub to: Rational,
    /// Number of steps K: the grid A + k(B − A)/K, k = 0..=K.
    pub steps: usize,
    /// Number of modes at each thrust.
    pub modes: usize,
    /// Significant digits.
    pub digits: u32,
    /// Cap on the order of one re-expansion step.
    pub max_terms: usize,
}

impl Default for SweepOptions {
    /// The defaults of `amdm sweep`: 4 modes, 10 digits, steps of at most
    /// [`crate::certify::DEFAULT_MAX_STEP_TERMS`] terms. The command has no
    /// default grid; this one is 0 ≤ λ2 ≤ 10 in 10 steps.
    ///
    /// ```
    /// let o = amdm::stability::sweep::SweepOptions::default();
    /// assert_eq!((o.modes, o.digits, o.steps, o.max_terms), (4, 10, 10, 1400));
    /// ```
    fn default() -> Self {
        SweepOptions {
            from: Rational::new(),
            to: Rational::from(10),
            steps: 10,
            modes: 4,
            digits: 10,
            max_terms: crate::certify::DEFAULT_MAX_STEP_TERMS,
        }
    }
}

/// What a mode is at one thrust.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ModeKind {
    /// A real positive λ1: a vibration, Ω real.
    Real,
    /// One of a complex-conjugate pair λ1 (flutter): Ω = x ± iy.
    ComplexPair,
    /// A negative λ1 (divergence): Ω = i√|λ1|.
    Negative,
}

/// One mode at one grid point.
#[derive(Clone, Debug)]
pub struct SweepMode {
    /// Its number in the spectrum (docs/method.md §5.7).
    pub index: usize,
    /// Real, negative or one of a complex pair.
    pub kind: ModeKind,
    /// Re Ω.
    pub omega_re: Float,
    /// Growth rate: |Im Ω| for the growing member of a pair (and for a
    /// negative λ1), −|Im Ω| for the decaying one, 0 for a real mode.
    pub growth_rate: Float,
    /// Rigorous Ω enclosure (real modes only).
    pub bounds: Option<RootBounds>,
    /// Real and negative modes: the enclosure is certified to the digits
    /// asked; a complex pair: its count in the disc is proved (its value is
    /// an estimate either way).
    pub converged: bool,
    /// The two numbers of the complex pair this mode belongs to.
    pub pair: Option<(usize, usize)>,
    /// A complex pair's proved enclosure (docs/method.md §5.12), when the
    /// point's certificate proved one.
    pub pair_enclosure: Option<crate::certify::PairEnclosure>,
}

/// All modes at one grid point.
#[derive(Clone, Debug)]
pub struct SweepPoint {
    /// The thrust λ2 of the point.
    pub lambda2: Rational,
    /// Largest series order used.
    pub terms: usize,
    /// λ1-degree of the determinant's model.
    pub lambda1_degree: usize,
    /// The modes, in the one numbering.
    pub modes: Vec<SweepMode>,
}

/// The real frequencies at one thrust, certified (`certify::certify`).
///
/// # Errors
///
/// Those of [`certify::certify`].
pub fn frequencies_at(problem: &Problem, lambda2: &Rational, o: &SweepOptions) -> Result<Certificate> {
    certify::certify(problem, lambda2, &certify_options(o))
}

/// The exact grid A + k(B − A)/K, k = 0..=K.
///
/// ```
/// use amdm::stability::sweep::grid;
/// use rug::Rational;
/// let g = grid(&Rational::from(1), &Rational::from(2), 3);
/// assert_eq!(g[1], Rational::from((4, 3)));
/// assert_eq!(g.len(), 4);
/// ```
pub fn grid(a: &Rational, b: &Rational, k: usize) -> Vec<Rational> {
    let step = Rational::from(b - a) / k as u32;
    (0..=k).map(|i| a + Rational::from(&step * i as u32)).collect()
}

/// Validate the options.
pub fn check_options(o: &SweepOptions) -> Result<()> {
    if o.steps == 0 {
        return Err(AmdmError::invalid(
            Parameter::Steps,
            "must be at least 1 (K = 0 gives no grid)",
        ));
    }
    if o.steps > MAX_STEPS {
        return Err(AmdmError::limit_exceeded(
            Parameter::Steps,
            format!("at most {MAX_STEPS}"),
        ));
    }
    if o.from >= o.to {
        return Err(AmdmError::invalid(
            Parameter::ThrustTo,
            Message::text("the range must increase: ")
                .name(Parameter::ThrustFrom)
                .then(format!(" {} is not below ", o.from))
                .name(Parameter::ThrustTo)
                .then(format!(" {}", o.to)),
        ));
    }
    for (x, name) in [(&o.from, Parameter::ThrustFrom), (&o.to, Parameter::ThrustTo)] {
        if Rational::from(x.abs_ref()) > MAX_SWEEP_THRUST {
            return Err(AmdmError::limit_exceeded(
                name,
                Message::text(format!(
                    "|λ2| ≤ {MAX_SWEEP_THRUST}: beyond it the series about η = 0 needs more than "
                ))
                .name(Parameter::MaxTerms)
                .then(" terms"),
            ));
        }
        if x.numer().significant_bits() > 4096 || x.denom().significant_bits() > 4096 {
            return Err(AmdmError::limit_exceeded(
                name,
                "numerator and denominator are limited to 4096 bits",
            ));
        }
    }
    certify::check_certify_options(&certify_options(o))
}

fn certify_options(o: &SweepOptions) -> CertifyOptions {
    CertifyOptions {
        modes: o.modes,
        digits: o.digits,
        max_terms: o.max_terms,
        lambda1_degree: None,
        ..Default::default()
    }
}

fn mid(lo: &Float, hi: &Float) -> Float {
    Float::with_val(lo.prec().max(hi.prec()), lo + hi) / 2u32
}

/// The modes at one thrust in the one numbering of `solve` (docs/method.md
/// §5.7): the positive and negative real eigenvalues certified, the complex
/// pairs counted by proof and located by estimate, all from the same
/// certificate; the first `o.modes` numbers are kept (a pair starting there
/// whole).
///
/// # Errors
///
/// Those of [`certify::certify`].
pub fn point(problem: &Problem, lambda2: &Rational, o: &SweepOptions) -> Result<SweepPoint> {
    point_from(problem, lambda2, o, None).map(|(p, _)| p)
}

/// [`point`] with the proof's first pass at `start` (the neighbour's last
/// pass, [`certify::FirstPass`]); also returns where this proof ended.
///
/// # Errors
/// As [`point`].
pub fn point_from(
    problem: &Problem,
    lambda2: &Rational,
    o: &SweepOptions,
    start: Option<&certify::FirstPass>,
) -> Result<(SweepPoint, certify::FirstPass)> {
    let cert = certify::certify_starting_at(problem, lambda2, &certify_options(o), start).map_err(|e| match e {
        // the caller stopped the whole sweep, not this point
        AmdmError::Cancelled | AmdmError::DeadlinePassed { .. } => e,
        _ => AmdmError::limit_exceeded(
            Parameter::ThrustTo,
            Message::text(format!("at λ2 = {lambda2}: ")).then_error(&e),
        ),
    })?;
    let prec = precision_for(o.digits) + 32;
    let zero = || Float::with_val(prec, 0);
    let mut all: Vec<SweepMode> = cert
        .modes
        .iter()
        .map(|m| SweepMode {
            index: m.index,
            kind: ModeKind::Real,
            omega_re: mid(&m.bounds.omega_lo, &m.bounds.omega_hi),
            growth_rate: zero(),
            bounds: Some(m.bounds.clone()),
            converged: m.certified,
            pair: None,
            pair_enclosure: None,
        })
        .collect();
    if let Some(sp) = &cert.spectrum {
        for n in &sp.negative {
            all.push(SweepMode {
                index: n.index,
                kind: ModeKind::Negative,
                omega_re: zero(),
                growth_rate: mid(&n.growth_lo, &n.growth_hi),
                bounds: None,
                converged: n.certified,
                pair: None,
                pair_enclosure: None,
            });
        }
        for p in &sp.pairs {
            for (k, sign) in [(0, 1i32), (1, -1)] {
                all.push(SweepMode {
                    index: p.index + k,
                    kind: ModeKind::ComplexPair,
                    omega_re: p.omega_re.clone(),
                    growth_rate: Float::with_val(prec, &p.omega_im * sign),
                    bounds: None,
                    converged: sp.count_failure.is_none(),
                    pair: Some((p.index, p.index + 1)),
                    pair_enclosure: p.enclosure.as_ref().ok().cloned(),
                });
            }
        }
    }
    all.retain(|m| m.index <= o.modes || m.pair.is_some_and(|(i, _)| i <= o.modes));
    all.sort_by_key(|m| m.index);
    let point = SweepPoint {
        lambda2: lambda2.clone(),
        terms: cert.truncation.max_terms,
        lambda1_degree: cert.truncation.lambda1_degree,
        modes: all,
    };
    Ok((point, cert.lean_pass(o.digits)))
}

/// The sweep over the whole grid, in parallel (rayon) with the `parallel`
/// feature, else point after point; `progress` is called once per finished
/// point (for a progress bar).
///
/// ```no_run
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::stability::sweep::{sweep, SweepOptions};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// let o = SweepOptions { from: Rational::from(30), to: Rational::from(40), steps: 10,
///     modes: 3, digits: 8, max_terms: 600 };
/// let points = sweep(&p, &o, &|| {}).unwrap();
/// assert_eq!(points.len(), 11);
/// ```
///
/// # Errors
///
/// Those of [`check_options`] for the grid, and of [`certify::certify`] at
/// any point (a [`certify::Cancellation`] in effect stops every point).
pub fn sweep(problem: &Problem, o: &SweepOptions, progress: &(dyn Fn() + Sync)) -> Result<Vec<SweepPoint>> {
    check_options(o)?;
    problem.beam.refuse_sprung("thrust sweeps")?;
    let g = grid(&o.from, &o.to, o.steps);
    // consecutive points in runs, each point's proof starting where its
    // neighbour's ended (certify::FirstPass); two runs per thread keep the
    // threads busy when some points cost more (past a flutter)
    #[cfg(feature = "parallel")]
    let runs = g.par_chunks(g.len().div_ceil(2 * rayon::current_num_threads()).max(1));
    #[cfg(not(feature = "parallel"))]
    let runs = g.chunks(g.len().max(1));
    // the caller's cancellation, carried to the worker threads
    let cancellation = certify::Cancellation::current();
    let runs: Vec<Vec<SweepPoint>> = runs
        .map(|run| {
            let _scope = cancellation.enter();
            let mut start = None;
            run.iter()
                .map(|x| {
                    let r = point_from(problem, x, o, start.as_ref());
                    progress();
                    let (p, last) = r?;
                    start = Some(last);
                    Ok(p)
                })
                .collect::<Result<Vec<_>>>()
        })
        .collect::<Result<_>>()?;
    Ok(runs.concat())
}

/// The first grid cell [λ2_k, λ2_{k+1}] where the spectrum's kinds change: a
/// complex pair or a negative λ1 more than at the point before.
pub fn first_change(points: &[SweepPoint]) -> Option<(&SweepPoint, &SweepPoint)> {
    let unstable = |p: &SweepPoint| p.modes.iter().filter(|m| m.kind != ModeKind::Real).count();
    points
        .windows(2)
        .find(|w| unstable(&w[1]) > unstable(&w[0]))
        .map(|w| (&w[0], &w[1]))
}

/// A sweep's [`first_change`] cell and the critical thrust inside it.
pub struct FirstChange<'a> {
    /// The grid point before the change.
    pub before: &'a SweepPoint,
    /// The grid point after it.
    pub after: &'a SweepPoint,
    /// The critical thrust inside the cell, or why it was not found.
    pub critical: Result<Option<super::scan::ScannedCritical>>,
}

/// The [`FirstChange`] of `points` (the stability map's marker): the critical
/// thrust in the first cell where the kinds change, found, refined and
/// bracketed by the scan route at 10 digits among the first `modes` modes
/// ([`super::scan::critical_in_cell`]); `None` when the kinds never change.
pub fn critical_in_first_change<'a>(
    problem: &Problem,
    points: &'a [SweepPoint],
    modes: usize,
) -> Option<FirstChange<'a>> {
    let (before, after) = first_change(points)?;
    Some(FirstChange {
        before,
        after,
        critical: super::scan::critical_in_cell(problem, modes, &before.lambda2, &after.lambda2, 10),
    })
}
