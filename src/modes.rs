//! Mode shapes: the eigenfunction polynomial of Eq. (39) at a computed
//! eigenvalue, with the coefficient pair of Eq. (38) and the normalisation of
//! Eq. (40); builds on `poly`, `series`, `boundary`, `roots`, `truncated` and
//! `certify`.
//!
//! For mode i, λ1 is fixed to an exact rational inside the mode's enclosure
//! (the midpoint of the λ1 enclosure, which is a dyadic rational). With λ1 and
//! λ2 both rational, the recurrence of [`crate::series`] gives the Taylor
//! coefficients of the two basis solutions of [`crate::boundary::initial_basis`]
//! as exact rationals. The two conditions at η = 1 applied to the truncated
//! series form the 2×2 matrix F of Eq. (34)–(36); at an eigenvalue it is
//! singular, and Eq. (38) takes the null vector from one of its rows,
//! (w0, w1) = (F_r1, −F_r0). amdm uses the row with the larger entry (exact
//! comparison), so a row that vanishes identically is never used. Then
//!
//! ```text
//! φ_i[n](η) = Σ_{m<n} (w0 C_m^(0) + w1 C_m^(1)) η^m            (Eq. 39)
//! ```
//!
//! is scaled exactly so that its first non-zero initial value among φ(0),
//! φ'(0), φ''(0), φ'''(0) equals 1. That is the **sign convention**: the first
//! of these that is not zero is positive (φ(0) > 0 at a free base, φ''(0) > 0
//! at a clamped one). The normalised shape of Eq. (40) is
//!
//! ```text
//! φ̄_i = φ_i / √N,   N = ∫₀¹ φ_i² dη,
//! ```
//!
//! where N is exact over Q (the integral of a polynomial with rational
//! coefficients) and √N is computed in MPFR with 32 guard bits and then
//! rounded to nearest, so it is within one unit in the last place of the
//! requested precision. Values on a grid are MPFR Horner evaluations at a
//! working precision chosen from Higham's a-priori error bound for Horner's
//! rule (see [`ModeShape::sample`]).

use crate::boundary::{End, Problem, initial_basis, stiffness_slope};

mod distance;
mod modal;
mod piecewise;
mod request;
use crate::certify::{Certificate, NegativeEigenvalue};
use crate::error::{AmdmError, Parameter, Result};
use crate::poly::{QPoly, QTerm};
use crate::roots::RootBounds;
use crate::series::{AtLambda, taylor_coefficients, values_at_one};
use crate::truncated::Solution;
pub use distance::{DISTANCE_GUARD_DIGITS, DistanceUnproved, NormalisedPiece, ShapeDistance, shape_distance};
pub use modal::{
    EIGENVALUE_GUARD_DIGITS, LeftEigenvectors, MAX_EXTRA_STATIONS, MAX_MODAL_DIGITS, ModalMode, ModalRequest, ModalSet,
    ModalStop, modal_certify_options, modal_data, modal_data_of_beams, modal_mode, modal_stations, normalisation_named,
    select_stations, station_at,
};
pub use piecewise::{PiecewiseResiduals, PiecewiseShape, ShapePiece, certified_piecewise_shape};
use request::certified_mode;
pub use request::{CertifiedShape, ShapeError, ShapeRequest, certified_shape, estimate_missing, shape_is_piecewise};
use rug::float::Round;
use rug::{Float, Integer, Rational};

/// Largest grid accepted by [`ModeShape::sample`] (and `--samples`).
pub const MAX_SAMPLES: usize = crate::limits::MAX_SAMPLES;

/// A solved mode as this module needs it.
///
/// [`solved_modes`] is the only place that reads [`crate::truncated::Solution`],
/// so a change in what the solver returns (for example a `certified` flag)
/// is absorbed there.
#[derive(Clone, Debug)]
pub struct SolvedMode {
    /// Mode number, from 1.
    pub index: usize,
    /// Rigorous enclosures of λ1 and Ω for the truncated determinant.
    pub bounds: RootBounds,
    /// Truncation order n of the determinant the enclosure belongs to.
    pub terms: usize,
    /// Whether two successive orders agreed to the requested digits.
    pub converged: bool,
    /// A short status for tables: "converged" or the reason it is not.
    pub status: String,
}

/// The modes of a solution, in order.
pub fn solved_modes(sol: &Solution) -> Vec<SolvedMode> {
    sol.modes
        .iter()
        .map(|m| SolvedMode {
            index: m.index,
            bounds: m.bounds.clone(),
            terms: m.terms,
            converged: m.converged,
            status: if m.converged {
                "converged".to_string()
            } else {
                format!(
                    "not converged: {}",
                    m.reason.as_ref().map(ToString::to_string).unwrap_or_default()
                )
            },
        })
        .collect()
}

/// The modes of a certified solve ([`crate::certify::certify`]) in the form
/// the mode shapes and the dimensional tables take; `converged` is `certified`
/// there, and `terms` the largest order of one re-expansion step.
pub fn certified_modes(cert: &Certificate) -> Vec<SolvedMode> {
    // the numbers asked for, as the certificate's table lists them
    cert.modes
        .iter()
        .filter(|m| m.index <= cert.requested)
        .map(|m| SolvedMode {
            index: m.index,
            bounds: m.bounds.clone(),
            terms: cert.truncation.max_terms,
            converged: m.certified,
            status: if m.certified {
                "certified".to_string()
            } else {
                format!(
                    "not certified: {}",
                    m.reason.as_ref().map(ToString::to_string).unwrap_or_default()
                )
            },
        })
        .collect()
}

/// The record of a proved negative real eigenvalue λ1 < 0 (a statically
/// unstable, divergent mode) in the form the mode shapes take: `bounds` hold
/// its λ1 enclosure and, in the Ω fields, the growth rate √(−λ1), which is
/// what the shape reports print for λ1 < 0 (docs/modes.md).
pub fn negative_mode(negative: &NegativeEigenvalue, terms: usize) -> SolvedMode {
    SolvedMode {
        index: negative.index,
        bounds: RootBounds {
            lambda1_lo: negative.lambda1_lo.clone(),
            lambda1_hi: negative.lambda1_hi.clone(),
            omega_lo: negative.growth_lo.clone(),
            omega_hi: negative.growth_hi.clone(),
        },
        terms,
        converged: negative.certified,
        status: if negative.certified {
            "certified: λ1 < 0, statically unstable (divergence), growth rate √(−λ1)".to_string()
        } else {
            "not certified: the proved enclosure of λ1 < 0 is wider than the digits asked".to_string()
        },
    }
}

/// The midpoint of the λ1 enclosure as an exact rational.
///
/// ```
/// use amdm::roots::RootBounds;
/// use amdm::modes::lambda1_midpoint;
/// use rug::{Float, Rational};
/// let f = |x: f64| Float::with_val(53, x);
/// let b = RootBounds { lambda1_lo: f(1.0), lambda1_hi: f(1.5), omega_lo: f(1.0), omega_hi: f(1.25) };
/// assert_eq!(lambda1_midpoint(&b), Rational::from((5, 4)));
/// ```
pub fn lambda1_midpoint(b: &RootBounds) -> Rational {
    let lo = b.lambda1_lo.to_rational().expect("finite enclosure");
    let hi = b.lambda1_hi.to_rational().expect("finite enclosure");
    (lo + hi) / 2u32
}

/// Σ |coefficients|: a bound for sup |p| on [0, 1].
fn abs_coefficient_sum(p: &QPoly) -> Rational {
    let mut s = Integer::new();
    for c in p.numerators() {
        s += Integer::from(c.abs_ref());
    }
    Rational::from((s, p.denominator().clone()))
}

/// φ, φ', φ'', φ''' of an exact polynomial at η = 1 or η = 0.
fn end_values(p: &QPoly, end: End) -> [Rational; 4] {
    match end {
        End::Left => std::array::from_fn(|d| {
            let fact: u32 = (1..=d as u32).product();
            p.coeff(d) * fact
        }),
        End::Right => {
            let mut v: [Rational; 4] = std::array::from_fn(|_| Rational::new());
            let mut q = p.clone();
            for slot in v.iter_mut() {
                *slot = q.eval(&Rational::from(1));
                q = q.derivative();
            }
            v
        }
    }
}

/// One sample of a mode shape on the grid.
#[derive(Clone, Debug)]
pub struct Sample {
    /// η, exactly.
    pub eta: Rational,
    /// φ̄(η), φ̄'(η), φ̄''(η), rounded to nearest at the shape's precision.
    pub values: [Float; 3],
}

/// Residuals of the exported (normalised, truncated) polynomial.
#[derive(Clone, Debug)]
pub struct Residuals {
    /// An upper bound of sup_{\[0,1\]} |(p φ̄'')'' + λ2 (a2 φ̄'' + a1 φ̄') − λ1 q φ̄|:
    /// the sum of the absolute values of the residual's exact coefficients,
    /// rounded up.
    pub ode: Float,
    /// |row · (φ̄, φ̄', φ̄'', φ̄''')| for the two conditions at η = 0 (exactly 0
    /// by construction) and at η = 1 (non-zero only because λ1 is a rational
    /// approximation and the series is truncated), rounded up.
    pub left: [Float; 2],
    /// The two conditions at η = 1, as for `left`.
    pub right: [Float; 2],
}

/// The normalised i-th mode shape (Eq. 38–40); see the module documentation.
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::modes::ModeShape;
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let problem = Problem::new(beam, ThrustModel::Eq17, EndCondition::Clamped, EndCondition::Free);
/// // λ1 near (1.8751040687)^4 = 12.3623630…, clamped–free mode 1
/// let lambda1 = Rational::from((123623630, 10000000));
/// let s = ModeShape::at(&problem, &Rational::new(), &lambda1, 1, 60, 64).unwrap();
/// let [phi0, slope0, curv0] = s.values_at(&Rational::new());
/// assert!(phi0.is_zero() && slope0.is_zero() && curv0 > 0); // clamped, sign convention
/// let r = s.residuals(&problem);
/// assert!(r.right[0] < 1e-5 && r.right[1] < 1e-5);
/// ```
#[derive(Clone, Debug)]
pub struct ModeShape {
    /// Mode number.
    pub index: usize,
    /// The exact λ1 at which the coefficients were evaluated.
    pub lambda1: Rational,
    /// The exact thrust λ2.
    pub lambda2: Rational,
    /// Truncation order n: φ has the coefficients C_0 … C_{n−1}.
    pub terms: usize,
    /// Which condition at η = 1 (0 or 1, the order of
    /// [`crate::boundary::EndCondition::rows`]) gave the null vector of Eq. (38).
    pub row: usize,
    /// φ_i\[n\] of Eq. (39), exact, scaled so that its first non-zero initial
    /// value is 1.
    pub polynomial: QPoly,
    /// N = ∫₀¹ φ_i² dη, exact.
    pub norm_squared: Rational,
    /// √N, rounded to nearest at `prec` bits: φ̄ = φ_i / √N (Eq. 40).
    pub norm: Float,
    /// Output precision in bits.
    pub prec: u32,
}

/// Eq. (38): the weights (w0, w1) = (F_r1, −F_r0) that make condition r at
/// η = 1 vanish on w0·Y1 + w1·Y2, F_rb = row r applied to the state of basis
/// solution b there; r is the row with the larger entries, returned with them.
pub(crate) fn null_combination(rows: &[[Rational; 4]; 2], states: &[[Rational; 4]]) -> Result<(usize, [Rational; 2])> {
    let dot = |row: &[Rational; 4], v: &[Rational; 4]| -> Rational {
        row.iter().zip(v).map(|(a, b)| Rational::from(a * b)).sum()
    };
    let f: Vec<[Rational; 2]> = rows.iter().map(|r| [dot(r, &states[0]), dot(r, &states[1])]).collect();
    let size = |r: &[Rational; 2]| -> Rational {
        let (a, b) = (Rational::from(r[0].abs_ref()), Rational::from(r[1].abs_ref()));
        if a > b { a } else { b }
    };
    let row = usize::from(size(&f[1]) > size(&f[0]));
    if size(&f[row]).is_zero() {
        return Err(AmdmError::invalid(
            Parameter::Mode,
            "both end conditions at η = 1 vanish for both basis solutions (a double eigenvalue); the shape is not unique",
        ));
    }
    Ok((row, [f[row][1].clone(), -f[row][0].clone()]))
}

impl ModeShape {
    /// The shape of mode `index` at an exact `lambda1`, truncation order
    /// `terms`, output precision `prec` bits.
    pub fn at(
        problem: &Problem,
        lambda2: &Rational,
        lambda1: &Rational,
        index: usize,
        terms: usize,
        prec: u32,
    ) -> Result<ModeShape> {
        if terms < 8 {
            return Err(AmdmError::invalid(Parameter::Terms, "at least 8 terms are needed"));
        }
        if !crate::boundary::plain_series_applies(problem) {
            return Err(AmdmError::invalid(
                Parameter::Beam,
                "the shape polynomial of Eq. (39) is one series about η = 0: beams with several pieces, point masses, springs or a dead end load have no shape export (their frequencies are certified by `amdm solve`)",
            ));
        }
        let ring = AtLambda {
            lambda1: lambda1.clone(),
            lambda2: lambda2.clone(),
        };
        let basis = initial_basis(&problem.beam, &problem.left);
        let series: Vec<Vec<Rational>> = basis
            .iter()
            .map(|b| taylor_coefficients(&problem.ode, &ring, [&b[0], &b[1], &b[2], &b[3]], terms))
            .collect();
        let rows = problem
            .right
            .rows(End::Right, &stiffness_slope(&problem.beam, &Rational::from(1)));
        let vals: Vec<[Rational; 4]> = series.iter().map(|c| values_at_one(&ring, c, terms)).collect();
        let (row, [w0, w1]) = null_combination(&rows, &vals)?;
        // The combination runs over one common denominator (QPoly), not
        // coefficient by coefficient.
        let (b0, b1) = (QPoly::from_rationals(&series[0]), QPoly::from_rationals(&series[1]));
        let combined = QPoly::linear_combination(&[
            QTerm {
                weight: &w0,
                shift: 0,
                poly: &b0,
            },
            QTerm {
                weight: &w1,
                shift: 0,
                poly: &b1,
            },
        ]);
        // Sign convention and scale: the first non-zero initial value is 1.
        // C_0..C_3 are φ(0), φ'(0), φ''(0)/2, φ'''(0)/6 (Eq. 32), so their
        // signs are those of the derivatives.
        let Some(lead) = (0..4).map(|k| combined.coeff(k)).find(|c| !c.is_zero()) else {
            return Err(AmdmError::invalid(Parameter::Mode, "the combined initial data vanish"));
        };
        let inverse = Rational::from(lead.recip_ref());
        let polynomial = QPoly::linear_combination(&[QTerm {
            weight: &inverse,
            shift: 0,
            poly: &combined,
        }]);
        let norm_squared = polynomial.mul(&polynomial).integral_01();
        let guard = Float::with_val(prec + 32, &norm_squared).sqrt();
        let norm = Float::with_val(prec, &guard);
        Ok(ModeShape {
            index,
            lambda1: lambda1.clone(),
            lambda2: lambda2.clone(),
            terms,
            row,
            polynomial,
            norm_squared,
            norm,
            prec,
        })
    }

    /// The shape of the `index`-th mode of a solution (1-based), at the
    /// midpoint of its λ1 enclosure and its truncation order, unless `terms`
    /// overrides the order.
    pub fn from_solution(
        problem: &Problem,
        lambda2: &Rational,
        sol: &Solution,
        index: usize,
        terms: Option<usize>,
        prec: u32,
    ) -> Result<ModeShape> {
        let modes = solved_modes(sol);
        let Some(m) = modes.iter().find(|m| m.index == index) else {
            return Err(AmdmError::invalid(
                Parameter::Mode,
                format!("mode {index} was not solved ({} mode(s) available)", modes.len()),
            ));
        };
        let n = terms.unwrap_or(m.terms);
        ModeShape::at(problem, lambda2, &lambda1_midpoint(&m.bounds), index, n, prec)
    }

    /// The coefficients of φ̄ = Σ c̄_m η^m, each c_m/√N with 32 guard bits,
    /// rounded to nearest at `prec` bits.
    pub fn coefficients(&self) -> Vec<Float> {
        self.scaled_coefficients(self.prec)
    }

    fn scaled_coefficients(&self, prec: u32) -> Vec<Float> {
        let wp = prec + 32;
        let norm = Float::with_val(wp, &self.norm_squared).sqrt();
        (0..self.terms)
            .map(|m| Float::with_val(prec, Float::with_val(wp, &self.polynomial.coeff(m)) / &norm))
            .collect()
    }

    /// The working precision of the grid evaluation. Higham's bound for
    /// Horner's rule at η ∈ [0, 1] is |error| ≤ γ_{2n} Σ_m |c̄_m| m^d with
    /// γ_{2n} ≈ 2n·2^−W for the d-th derivative; with S = Σ |c̄_m| m³ (which
    /// also covers the rounding of η, through φ̄''') and
    /// W = prec + log2(2n) + log2(S) + 8, the absolute error of every sampled
    /// value stays below 2^−prec, and the normalised values are of order 1.
    fn working_precision(&self) -> u32 {
        let mut s = Integer::new();
        for (m, c) in self.polynomial.numerators().iter().enumerate() {
            let m3 = (m as u64).max(1).pow(3);
            s += Integer::from(c.abs_ref()) * m3;
        }
        let sum = Float::with_val(64, &Rational::from((s, self.polynomial.denominator().clone())));
        let n2 = Float::with_val(64, &self.norm_squared);
        let log_s = (sum.log2() - n2.log2() / 2u32).to_f64().max(0.0).ceil() as u32;
        let log_n = (usize::BITS - (2 * self.terms).leading_zeros()) + 1;
        self.prec + log_n + log_s + 8
    }

    /// φ̄, φ̄', φ̄'' at an exact η (evaluated as at a grid point).
    pub fn values_at(&self, eta: &Rational) -> [Float; 3] {
        let wp = self.working_precision();
        let c = self.scaled_coefficients(wp);
        let d = Horner::new(c);
        d.eval(eta, wp, self.prec)
    }

    /// φ̄, φ̄', φ̄'' on the grid η_k = k/(K − 1), k = 0 … K − 1, with K =
    /// `samples` (2 ≤ K ≤ [`MAX_SAMPLES`]). Each value is an MPFR Horner sum at
    /// the working precision above (η rounded to nearest), rounded to nearest
    /// at `prec` bits.
    pub fn sample(&self, samples: usize) -> Result<Vec<Sample>> {
        check_samples(samples)?;
        let wp = self.working_precision();
        let h = Horner::new(self.scaled_coefficients(wp));
        let last = samples as u64 - 1;
        Ok((0..=last)
            .map(|k| {
                let eta = Rational::from((k, last));
                let values = h.eval(&eta, wp, self.prec);
                Sample { eta, values }
            })
            .collect())
    }

    /// Residuals of the ODE and the end conditions of φ̄ = φ/√N with φ the
    /// exact polynomial (before any rounding of its coefficients).
    pub fn residuals(&self, problem: &Problem) -> Residuals {
        let (ode, left, right) = exact_residuals(problem, &self.lambda1, &self.lambda2, &self.polynomial);
        Residuals {
            ode: self.bound_over_norm(&ode),
            left: left.map(|x| self.bound_over_norm(&x)),
            right: right.map(|x| self.bound_over_norm(&x)),
        }
    }

    /// x / √N rounded up (√N rounded down), for bounds.
    fn bound_over_norm(&self, x: &Rational) -> Float {
        let p = self.prec.max(64);
        let (n, _) = Float::with_val_round(p, &self.norm_squared, Round::Down);
        let (n, _) = Float::with_val_round(p, n.sqrt_ref(), Round::Down);
        let (x, _) = Float::with_val_round(p, x, Round::Up);
        let (q, _) = Float::with_val_round(p, &x / &n, Round::Up);
        q
    }
}

/// The exact residual sizes of a polynomial shape φ at (λ1, λ2): the sum of
/// the absolute values of the coefficients of (pφ″)″ + λ2(a2φ″ + a1φ′) −
/// λ1 qφ (a bound of its sup on [0, 1]), and |row · (φ, φ′, φ″, φ‴)| of the
/// two conditions at each end.
fn exact_residuals(
    problem: &Problem,
    lambda1: &Rational,
    lambda2: &Rational,
    p: &QPoly,
) -> (Rational, [Rational; 2], [Rational; 2]) {
    let r = piecewise::local_residual(&problem.ode, lambda1, lambda2, p);
    let ends = |end: End, at: Rational, cond: &crate::boundary::EndCondition| -> [Rational; 2] {
        let rows = cond.rows(end, &stiffness_slope(&problem.beam, &at));
        let v = end_values(p, end);
        rows.map(|row| {
            let x: Rational = row.iter().zip(&v).map(|(a, b)| Rational::from(a * b)).sum();
            x.abs()
        })
    };
    (
        abs_coefficient_sum(&r),
        ends(End::Left, Rational::new(), &problem.left),
        ends(End::Right, Rational::from(1), &problem.right),
    )
}

/// What the exported (rounded) coefficients satisfy: the residuals of the
/// polynomial with exactly those coefficients, and |∫₀¹ φ̄² dη − 1|.
#[derive(Clone, Debug)]
pub struct ExportedBounds {
    /// Residual bounds of the polynomial with exactly the exported coefficients.
    pub residuals: Residuals,
    /// |∫₀¹ φ̄² dη − 1| for the exported φ̄, rounded up.
    pub normalisation_error: Float,
}

/// Bounds of the polynomial whose coefficients are exactly `coeffs` (the
/// decimals as exported), evaluated exactly at the shape's λ1 and λ2 and
/// rounded up to `prec` bits.
pub fn exported_bounds(problem: &Problem, shape: &ModeShape, coeffs: &[Rational], prec: u32) -> ExportedBounds {
    let p = QPoly::from_rationals(coeffs);
    let (ode, left, right) = exact_residuals(problem, &shape.lambda1, &shape.lambda2, &p);
    let up = |x: &Rational| Float::with_val_round(prec, x, Round::Up).0;
    let norm = p.mul(&p).integral_01() - Rational::from(1);
    ExportedBounds {
        residuals: Residuals {
            ode: up(&ode),
            left: left.map(|x| up(&x)),
            right: right.map(|x| up(&x)),
        },
        normalisation_error: up(&norm.abs()),
    }
}

impl ExportedBounds {
    /// Bounds that claim nothing (+∞), for coefficients that could not be read
    /// back exactly.
    pub fn unknown() -> Self {
        let inf = || Float::with_val(64, rug::float::Special::Infinity);
        ExportedBounds {
            residuals: Residuals {
                ode: inf(),
                left: [inf(), inf()],
                right: [inf(), inf()],
            },
            normalisation_error: inf(),
        }
    }
}

/// Validate a grid size.
///
/// # Errors
///
/// [`AmdmError::Invalid`] for fewer than 2 samples,
/// [`AmdmError::LimitExceeded`] above [`crate::limits::MAX_SAMPLES`].
pub fn check_samples(samples: usize) -> Result<()> {
    if samples < 2 {
        return Err(AmdmError::invalid(
            Parameter::Samples,
            format!("must be at least 2 (got {samples}): the grid includes both ends"),
        ));
    }
    if samples > MAX_SAMPLES {
        return Err(AmdmError::limit_exceeded(
            Parameter::Samples,
            format!("at most {MAX_SAMPLES} (got {samples})"),
        ));
    }
    Ok(())
}

/// Horner evaluation of a polynomial and its first two derivatives.
struct Horner {
    c: Vec<Float>,
}

impl Horner {
    fn new(c: Vec<Float>) -> Self {
        Horner { c }
    }

    /// (p, p', p'') at η, at `wp` bits, each rounded to nearest at `prec`.
    fn eval(&self, eta: &Rational, wp: u32, prec: u32) -> [Float; 3] {
        let x = Float::with_val(wp, eta);
        let mut p0 = Float::new(wp);
        let mut p1 = Float::new(wp);
        let mut p2 = Float::new(wp);
        // the usual simultaneous Horner scheme: p2 ← p2·x + p1, p1 ← p1·x + p0,
        // p0 ← p0·x + c; at the end p'' = 2·p2.
        for c in self.c.iter().rev() {
            p2 *= &x;
            p2 += &p1;
            p1 *= &x;
            p1 += &p0;
            p0 *= &x;
            p0 += c;
        }
        p2 *= 2u32;
        [
            Float::with_val(prec, &p0),
            Float::with_val(prec, &p1),
            Float::with_val(prec, &p2),
        ]
    }
}

/// ∫₀¹ w φ̄_a φ̄_b dη, with w a polynomial weight (the mass q(η) for the
/// orthogonality of Eq. 17 at λ2 = 0); exact up to the final division by the
/// two norms, which is rounded to nearest at `prec` bits.
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::modes::{ModeShape, weighted_inner_product};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let problem = Problem::new(beam, ThrustModel::Eq17, EndCondition::Pinned, EndCondition::Pinned);
/// // pinned–pinned: λ1 = (kπ)^4, k = 1, 2 (rational approximations)
/// let l1 = Rational::from((974090910, 10000000));
/// let l2 = Rational::from((1558545457, 1000000));
/// let a = ModeShape::at(&problem, &Rational::new(), &l1, 1, 80, 64).unwrap();
/// let b = ModeShape::at(&problem, &Rational::new(), &l2, 2, 80, 64).unwrap();
/// let q = problem.beam.mass().to_vec();
/// assert!(weighted_inner_product(&a, &b, &q, 64).abs() < 1e-6);
/// assert!((weighted_inner_product(&a, &a, &q, 64) - 1u32).abs() < 1e-15);
/// ```
pub fn weighted_inner_product(a: &ModeShape, b: &ModeShape, weight: &[Rational], prec: u32) -> Float {
    let w = QPoly::from_rationals(weight);
    let exact = w.mul(&a.polynomial).mul(&b.polynomial).integral_01();
    let wp = prec + 32;
    let denom = Float::with_val(wp, &a.norm_squared).sqrt() * Float::with_val(wp, &b.norm_squared).sqrt();
    Float::with_val(prec, Float::with_val(wp, &exact) / denom)
}

/// max_k |φ̄_a(η_k) − φ̄_b(η_k)| over the grid of `samples` points (rounded to
/// nearest), e.g. to compare the same mode at two truncation orders.
pub fn sup_difference(a: &ModeShape, b: &ModeShape, samples: usize) -> Result<Float> {
    let sa = a.sample(samples)?;
    let sb = b.sample(samples)?;
    let prec = a.prec.max(b.prec);
    let mut max = Float::new(prec);
    for (x, y) in sa.iter().zip(&sb) {
        let d = Float::with_val(prec, &x.values[0] - &y.values[0]).abs();
        if d > max {
            max = d;
        }
    }
    Ok(max)
}
