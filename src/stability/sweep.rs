//! Frequency–thrust curves Ω_i(λ2) on an exact rational grid, in parallel.
//!
//! At each grid point λ2_k = A + k(B − A)/K (exact rationals) the real modes
//! are certified ([`frequencies_at`]: each enclosure and the mode index
//! proved, docs/method.md §5).  Past a coalescence two real branches are
//! missing; the complex pair that replaced them is taken from all roots of the
//! Taylor model of the true determinant on the same λ1 disc
//! ([`super::complex_roots`], MPFR, estimated: the model is within E of D
//! there, so its roots inside the disc approximate D's).  A branch through
//! λ1 = 0 (divergence) appears as a negative λ1: Ω = i√|λ1|.

use super::complex_roots::{Complex, all_roots};
use crate::boundary::Problem;
use crate::certify::{self, Certificate, CertifyOptions, RootBounds, precision_for};
use crate::error::{AmdmError, Result};
#[cfg(feature = "parallel")]
use rayon::prelude::*;
use rug::{Float, Integer, Rational};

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
    /// assert_eq!((o.modes, o.digits, o.steps, o.max_terms), (4, 10, 10, 1000));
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
    pub index: usize,
    pub kind: ModeKind,
    /// Re Ω.
    pub omega_re: Float,
    /// Growth rate: |Im Ω| for the growing member of a pair (and for a
    /// negative λ1), −|Im Ω| for the decaying one, 0 for a real mode.
    pub growth_rate: Float,
    /// Rigorous Ω enclosure (real modes only).
    pub bounds: Option<RootBounds>,
    /// Successive orders agree (real: to the digits; complex: Newton from
    /// order n to order n′ moves the root by less than a unit in the digits).
    pub converged: bool,
}

/// All modes at one grid point.
#[derive(Clone, Debug)]
pub struct SweepPoint {
    pub lambda2: Rational,
    pub terms: usize,
    pub lambda1_degree: usize,
    pub modes: Vec<SweepMode>,
}

/// The real frequencies at one thrust, certified (`certify::certify`).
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
            "--steps",
            "must be at least 1 (K = 0 gives no grid)",
        ));
    }
    if o.steps > MAX_STEPS {
        return Err(AmdmError::too_large("--steps", format!("at most {MAX_STEPS}")));
    }
    if o.from >= o.to {
        return Err(AmdmError::invalid(
            "--thrust-to",
            format!(
                "the range must increase: --thrust-from {} is not below --thrust-to {}",
                o.from, o.to
            ),
        ));
    }
    for (x, name) in [(&o.from, "--thrust-from"), (&o.to, "--thrust-to")] {
        if Rational::from(x.abs_ref()) > MAX_SWEEP_THRUST {
            return Err(AmdmError::too_large(
                name,
                format!(
                    "|λ2| ≤ {MAX_SWEEP_THRUST}: beyond it the series about η = 0 needs more than --max-terms terms"
                ),
            ));
        }
        if x.numer().significant_bits() > 4096 || x.denom().significant_bits() > 4096 {
            return Err(AmdmError::too_large(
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
    }
}

/// The determinant's Taylor model on the certificate's λ1 range, with the
/// rigid-body order divided out, as an integer polynomial in v = 4λ1/(3Λ).
fn model_polynomial(lambda2: &Rational, cert: &Certificate) -> Result<Vec<Integer>> {
    let t = &cert.truncation;
    let det = cert
        .determinant
        .as_ref()
        .ok_or_else(|| AmdmError::too_large("--thrust-to", format!("at λ2 = {lambda2}: no determinant model")))?;
    let coeffs = &det.coeffs[t.rigid_modes.min(det.coeffs.len())..];
    // Only roots with |u| ≤ 3/4 are used: scale u = 3v/4, drop the tail that
    // is negligible on |v| ≤ 1, and round to `prec` bits below the largest
    // term (an estimate only; the real roots come certified).
    let prec = coeffs.first().map_or(64, |c| c.prec());
    let mut scaled: Vec<Float> = Vec::with_capacity(coeffs.len());
    let mut w = Float::with_val(prec, 1);
    for c in coeffs {
        scaled.push(Float::with_val(prec, c * &w));
        w *= 0.75f64;
    }
    let big = scaled
        .iter()
        .map(|c| c.get_exp().unwrap_or(i32::MIN))
        .max()
        .unwrap_or(0);
    let floor = big - prec as i32;
    while scaled.len() > 2 && scaled.last().is_some_and(|c| c.get_exp().unwrap_or(i32::MIN) < floor) {
        scaled.pop();
    }
    let ints: Vec<Integer> = scaled
        .iter()
        .map(|c| {
            let mut x = c.clone();
            x >>= floor;
            x.to_integer().unwrap_or_default()
        })
        .collect();
    Ok(ints)
}

fn mid(lo: &Float, hi: &Float) -> Float {
    Float::with_val(lo.prec().max(hi.prec()), lo + hi) / 2u32
}

/// The modes at one thrust: the real ones certified (`certify::certify`), the
/// complex pairs and negative λ1 estimated from all roots of the same Taylor
/// model of the true determinant (MPFR, [`super::complex_roots`]) that lie
/// well inside its disc |λ1| ≤ Λ, where the model is within E of D.
pub fn point(problem: &Problem, lambda2: &Rational, o: &SweepOptions) -> Result<SweepPoint> {
    let cert = frequencies_at(problem, lambda2, o)
        .map_err(|e| AmdmError::too_large("--thrust-to", format!("at λ2 = {lambda2}: {e}")))?;
    let prec = precision_for(o.digits) + 32;
    let lambda = Float::with_val(prec, &cert.truncation.lambda1_range);
    let prim = model_polynomial(lambda2, &cert)?;
    // Re Ω of the highest certified mode: complex ones above it are not
    // among the first `modes`
    let top = cert
        .modes
        .last()
        .map(|m| mid(&m.bounds.omega_lo, &m.bounds.omega_hi))
        .unwrap_or_else(|| Float::with_val(prec, 0));
    let mut extra: Vec<(Float, Float, ModeKind, bool)> = Vec::new();
    for v in all_roots(&prim, prec) {
        if v.abs() > 1 {
            continue; // |u| > 3/4: near the edge of the disc the model says little
        }
        let u = Complex {
            re: Float::with_val(prec, &v.re * 0.75f64),
            im: Float::with_val(prec, &v.im * 0.75f64),
        };
        let tiny = Float::with_val(prec, u.abs() >> (prec as i32 / 2));
        let is_real = Float::with_val(prec, u.im.abs_ref()) <= tiny;
        if is_real && u.re > 0 {
            continue; // the real positive roots come certified
        }
        if !is_real && u.im < 0 {
            continue; // one member of each conjugate pair
        }
        let z = Complex {
            re: Float::with_val(prec, &u.re * &lambda),
            im: Float::with_val(prec, &u.im * &lambda),
        };
        let w = z.sqrt();
        if w.re > top && !(is_real && z.re < 0) {
            continue;
        }
        if is_real {
            // λ1 < 0: Ω = i√|λ1|, a divergent (exponentially growing) mode
            let g = Float::with_val(prec, z.re.abs_ref()).sqrt();
            extra.push((Float::with_val(prec, 0), g, ModeKind::Negative, false));
        } else {
            let g = Float::with_val(prec, w.im.abs_ref());
            extra.push((w.re.clone(), g, ModeKind::ComplexPair, false));
        }
    }
    // merge by Re Ω
    let mut all: Vec<SweepMode> = cert
        .modes
        .iter()
        .map(|m| SweepMode {
            index: 0,
            kind: ModeKind::Real,
            omega_re: mid(&m.bounds.omega_lo, &m.bounds.omega_hi),
            growth_rate: Float::with_val(prec, 0),
            bounds: Some(m.bounds.clone()),
            converged: m.certified,
        })
        .collect();
    for (re, g, kind, converged) in extra {
        let mk = |growth: Float| SweepMode {
            index: 0,
            kind,
            omega_re: re.clone(),
            growth_rate: growth,
            bounds: None,
            converged,
        };
        all.push(mk(g.clone()));
        if kind == ModeKind::ComplexPair {
            all.push(mk(-g));
        }
    }
    all.sort_by(|a, b| {
        a.omega_re
            .partial_cmp(&b.omega_re)
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(
                b.growth_rate
                    .partial_cmp(&a.growth_rate)
                    .unwrap_or(std::cmp::Ordering::Equal),
            )
    });
    all.truncate(o.modes);
    for (i, m) in all.iter_mut().enumerate() {
        m.index = i + 1;
    }
    Ok(SweepPoint {
        lambda2: lambda2.clone(),
        terms: cert.truncation.max_terms,
        lambda1_degree: cert.truncation.lambda1_degree,
        modes: all,
    })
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
pub fn sweep(problem: &Problem, o: &SweepOptions, progress: &(dyn Fn() + Sync)) -> Result<Vec<SweepPoint>> {
    check_options(o)?;
    let g = grid(&o.from, &o.to, o.steps);
    #[cfg(feature = "parallel")]
    let points = g.par_iter();
    #[cfg(not(feature = "parallel"))]
    let points = g.iter();
    points
        .map(|x| {
            let r = point(problem, x, o);
            progress();
            r
        })
        .collect()
}

/// The data a stability-map plot needs, one row per (grid point, mode): λ2
/// (exact and decimal), the mode index, its kind, Re Ω (solid line) and the
/// growth rate (dashed line).  The plot (`report::stability_map`) draws these
/// rows, with the critical
/// thrust of [`super::critical::first_critical`] marked.
pub fn stability_map_rows(points: &[SweepPoint], digits: u32) -> Vec<[String; 8]> {
    use crate::report::decimal;
    use rug::float::Round;
    let mut rows = Vec::new();
    for p in points {
        let l2 = decimal(
            &Float::with_val(precision_for(digits), &p.lambda2),
            digits,
            Round::Nearest,
        );
        for m in &p.modes {
            let (lo, hi) = match &m.bounds {
                Some(b) => (
                    decimal(&b.omega_lo, digits + 3, Round::Down),
                    decimal(&b.omega_hi, digits + 3, Round::Up),
                ),
                None => (String::new(), String::new()),
            };
            rows.push([
                p.lambda2.to_string(),
                l2.clone(),
                m.index.to_string(),
                match m.kind {
                    ModeKind::Real => "real",
                    ModeKind::ComplexPair => "complex-pair",
                    ModeKind::Negative => "negative",
                }
                .to_string(),
                decimal(&m.omega_re, digits, Round::Nearest),
                decimal(&m.growth_rate, digits, Round::Nearest),
                lo,
                hi,
            ]);
        }
    }
    rows
}
