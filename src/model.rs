//! The beam: taper, thrust and the coefficients of the governing ODE.
//!
//! The paper's Eq. (17), in its own divergence form,
//!
//! ```text
//! d²/dη² [ p(η) φ'' ] + λ2 d/dη [ N(η) φ' ] − λ1 q(η) φ = 0,   0 ≤ η ≤ 1,
//! ```
//!
//! is kept with polynomial coefficients (nothing is divided by (1 − βη)^k,
//! docs/paper-errata.md §2), so the recurrence of [`crate::series`] has a fixed number of terms.
//! The axial force is the thrust's inertia relief, `N(η) = 3 ∫₀^η q`, which for
//! the cone is the paper's `3η − 3βη² + β²η³` (Eq. 13); `λ2 = P l² / (3 E I0 ∫₀¹ q)`
//! for every taper (docs/method.md).

use crate::error::{AmdmError, Result};
use rug::Rational;
use serde::Serialize;

/// Cross-section families; β is the paper's taper parameter, α = 1 − β.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Taper {
    /// Solid circular cone (the paper): q = (1 − βη)², p = (1 − βη)⁴.
    Cone,
    /// Wedge of constant width: q = 1 − βη, p = (1 − βη)³.
    Wedge,
    /// Prismatic beam: q = p = 1 (β is irrelevant and must be 0).
    Uniform,
}

impl Taper {
    /// Parse `cone`, `wedge` or `uniform`.
    pub fn parse(s: &str) -> Result<Taper> {
        match s {
            "cone" => Ok(Taper::Cone),
            "wedge" => Ok(Taper::Wedge),
            "uniform" => Ok(Taper::Uniform),
            _ => Err(AmdmError::invalid(
                "--taper",
                format!("unknown taper '{s}' (cone, wedge, uniform)"),
            )),
        }
    }

    /// Name as used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Taper::Cone => "cone",
            Taper::Wedge => "wedge",
            Taper::Uniform => "uniform",
        }
    }

    /// Exponents (k_q, k_p) with q = (1 − βη)^k_q and p = (1 − βη)^k_p.
    fn exponents(self) -> (u32, u32) {
        match self {
            Taper::Cone => (2, 4),
            Taper::Wedge => (1, 3),
            Taper::Uniform => (0, 0),
        }
    }
}

/// Which form of the thrust term is solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum ThrustModel {
    /// The paper's Eq. (17): λ2 (N φ')' = λ2 (N φ'' + N' φ').  The default.
    #[serde(rename = "eq17")]
    Eq17,
    /// The paper's printed expansion Eq. (18), which drops N' φ' (docs/paper-errata.md §1).
    /// Offered only for comparison with the paper.
    #[serde(rename = "paper-eq18")]
    PaperEq18,
}

impl ThrustModel {
    /// Parse `eq17` or `paper-eq18`.
    pub fn parse(s: &str) -> Result<ThrustModel> {
        match s {
            "eq17" => Ok(ThrustModel::Eq17),
            "paper-eq18" => Ok(ThrustModel::PaperEq18),
            _ => Err(AmdmError::invalid(
                "--model",
                format!("unknown model '{s}' (eq17, paper-eq18)"),
            )),
        }
    }

    /// Name as used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ThrustModel::Eq17 => "eq17",
            ThrustModel::PaperEq18 => "paper-eq18",
        }
    }
}

/// Which taper parameter the user gave (outputs report both).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TaperInput {
    /// The paper's β (Eq. 11–12).
    Beta,
    /// α = b1/b0 = 1 − β (the label of the paper's Tables 3–4, docs/paper-errata.md §4).
    Alpha,
}

/// A polynomial with rational coefficients, constant term first.
pub type RationalPoly = Vec<Rational>;

/// The beam of Eq. (17): stiffness p, mass q and axial force shape N, all
/// polynomials in η with rational coefficients, plus the taper parameter.
///
/// ```
/// use amdm::model::{Beam, Taper};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Cone, Rational::from((3, 4))).unwrap();
/// // N(η) = 3η − 3βη² + β²η³ (Eq. 13, 17)
/// assert_eq!(beam.axial_force()[1], Rational::from(3));
/// assert_eq!(beam.axial_force()[2], Rational::from((-9, 4)));
/// assert_eq!(beam.axial_force()[3], Rational::from((9, 16)));
/// ```
#[derive(Clone, Debug)]
pub struct Beam {
    taper: Option<Taper>,
    beta: Rational,
    stiffness: RationalPoly,
    mass: RationalPoly,
    axial: RationalPoly,
}

/// Coefficients of the ODE in the form used by the recurrence:
/// `(p φ'')'' + λ2 (a2 φ'' + a1 φ') − λ1 q φ = 0`.
#[derive(Clone, Debug)]
pub struct OdeCoefficients {
    /// Bending stiffness p(η) = EI(η)/EI0.
    pub p: RationalPoly,
    /// Multiplier of λ2 φ'': N(η).
    pub a2: RationalPoly,
    /// Multiplier of λ2 φ': N'(η) for Eq. (17), zero for the paper's Eq. (18).
    pub a1: RationalPoly,
    /// Mass per length q(η) = ρA(η)/(ρA0).
    pub q: RationalPoly,
}

impl OdeCoefficients {
    /// The same equation in the local variable t of η = center + step·t:
    /// p(center + step·t), step² N, step³ N' and step⁴ q (the chain rule
    /// d/dη = step⁻¹ d/dt applied to Eq. 17, multiplied through by step⁴).  A
    /// negative step expands towards smaller η (the tip expansion of
    /// `crate::certify` uses center 1, step −h).
    ///
    /// ```
    /// use amdm::model::{Beam, Taper, ThrustModel};
    /// use rug::Rational;
    /// let ode = Beam::preset(Taper::Cone, Rational::from(1)).unwrap().ode(ThrustModel::Eq17);
    /// // the sharp cone about its tip: p = (1 − η)⁴ = (x/2)⁴ with η = 1 − x/2
    /// let tip = ode.recentred(&Rational::from(1), &Rational::from((-1, 2)));
    /// assert_eq!(tip.p, vec![Rational::new(), Rational::new(), Rational::new(), Rational::new(), Rational::from((1, 16))]);
    /// ```
    pub fn recentred(&self, center: &Rational, step: &Rational) -> OdeCoefficients {
        let scaled = |poly: &[Rational], power: u32| {
            let w = rug::ops::Pow::pow(step.clone(), power);
            compose_affine(poly, center, step).into_iter().map(|c| c * &w).collect()
        };
        OdeCoefficients {
            p: compose_affine(&self.p, center, step),
            a2: scaled(&self.a2, 2),
            a1: scaled(&self.a1, 3),
            q: scaled(&self.q, 4),
        }
    }
}

/// The coefficients of `poly(a + b·t)` in t, exactly (Horner on polynomials).
fn compose_affine(poly: &[Rational], a: &Rational, b: &Rational) -> RationalPoly {
    let mut out: RationalPoly = Vec::new();
    for c in poly.iter().rev() {
        // out ← out·(a + b t) + c
        let mut next = vec![Rational::new(); out.len() + 1];
        for (i, o) in out.iter().enumerate() {
            next[i] += Rational::from(o * a);
            next[i + 1] += Rational::from(o * b);
        }
        next[0] += c;
        out = next;
    }
    while out.last().is_some_and(|c| c.is_zero()) {
        out.pop();
    }
    out
}

/// `(1 − βη)^k` expanded exactly.
fn one_minus_beta_eta_pow(beta: &Rational, k: u32) -> RationalPoly {
    let mut poly = vec![Rational::from(1)];
    for _ in 0..k {
        let mut next = vec![Rational::new(); poly.len() + 1];
        for (i, c) in poly.iter().enumerate() {
            next[i] += c;
            next[i + 1] -= Rational::from(c * beta);
        }
        poly = next;
    }
    poly
}

/// `3 ∫₀^η q(s) ds`: the inertia-relief axial force shape.
fn inertia_relief(q: &[Rational]) -> RationalPoly {
    let mut n = vec![Rational::new()];
    for (i, c) in q.iter().enumerate() {
        n.push(Rational::from(c * 3u32) / (i as u32 + 1));
    }
    n
}

/// Value of a rational polynomial at `x`.
pub fn poly_eval(poly: &[Rational], x: &Rational) -> Rational {
    let mut acc = Rational::new();
    for c in poly.iter().rev() {
        acc *= x;
        acc += c;
    }
    acc
}

/// Derivative of a rational polynomial.
pub fn poly_derivative(poly: &[Rational]) -> RationalPoly {
    poly.iter()
        .enumerate()
        .skip(1)
        .map(|(i, c)| Rational::from(c * i as u32))
        .collect()
}

impl Beam {
    /// One of the preset tapers with exact β ∈ [0, 1].  β = 1 is the sharp tip
    /// (complete cone, paper Table 2): the section vanishes at η = 1, a regular
    /// singular point that only the certified path handles (Frobenius expansion
    /// at the tip, docs/method.md §5); the uniform beam needs β = 0.
    pub fn preset(taper: Taper, beta: Rational) -> Result<Beam> {
        if taper == Taper::Uniform && beta != 0 {
            return Err(AmdmError::invalid(
                "--beta",
                "the uniform taper has β = 0 (α = 1); give a cone or wedge for a tapered beam",
            ));
        }
        if !(0..=1).contains(&beta) {
            return Err(AmdmError::invalid(
                "--beta",
                format!("β = {beta} is outside [0, 1] (α = 1 − β must lie in [0, 1]; β = 1 is the sharp tip)"),
            ));
        }
        let (kq, kp) = taper.exponents();
        let mass = one_minus_beta_eta_pow(&beta, kq);
        let stiffness = one_minus_beta_eta_pow(&beta, kp);
        let axial = inertia_relief(&mass);
        Ok(Beam {
            taper: Some(taper),
            beta,
            stiffness,
            mass,
            axial,
        })
    }

    /// A general beam with polynomial stiffness `p` and mass `q` (rational
    /// coefficients, constant term first).  Both must be positive on [0, 1]; this
    /// is checked at the ends and by requiring p(0) = q(0) = 1 (the normalisation
    /// of Eq. 16), and positivity inside is the caller's responsibility.
    pub fn general(stiffness: RationalPoly, mass: RationalPoly) -> Result<Beam> {
        let at = |p: &[Rational], x: i32| poly_eval(p, &Rational::from(x));
        if at(&stiffness, 0) != 1 || at(&mass, 0) != 1 {
            return Err(AmdmError::invalid("stiffness/mass", "p(0) and q(0) must equal 1"));
        }
        if at(&stiffness, 1) <= 0 || at(&mass, 1) <= 0 {
            return Err(AmdmError::invalid("stiffness/mass", "p(1) and q(1) must be positive"));
        }
        let axial = inertia_relief(&mass);
        Ok(Beam {
            taper: None,
            beta: Rational::new(),
            stiffness,
            mass,
            axial,
        })
    }

    /// The preset this beam came from, if any.
    pub fn taper(&self) -> Option<Taper> {
        self.taper
    }

    /// The taper parameter β (0 for general beams).
    pub fn beta(&self) -> &Rational {
        &self.beta
    }

    /// Stiffness p(η), constant term first.
    pub fn stiffness(&self) -> &[Rational] {
        &self.stiffness
    }

    /// Mass q(η), constant term first.
    pub fn mass(&self) -> &[Rational] {
        &self.mass
    }

    /// Axial force shape N(η) = 3 ∫₀^η q, constant term first.
    pub fn axial_force(&self) -> &[Rational] {
        &self.axial
    }

    /// The ODE coefficients for the chosen thrust model.
    pub fn ode(&self, model: ThrustModel) -> OdeCoefficients {
        let a1 = match model {
            ThrustModel::Eq17 => poly_derivative(&self.axial),
            ThrustModel::PaperEq18 => Vec::new(),
        };
        OdeCoefficients {
            p: self.stiffness.clone(),
            a2: self.axial.clone(),
            a1,
            q: self.mass.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wedge_axial_force() {
        let b = Beam::preset(Taper::Wedge, Rational::from((1, 2))).unwrap();
        // 3 ∫ (1 − η/2) = 3η − 3η²/4
        assert_eq!(
            b.axial_force(),
            &[Rational::new(), Rational::from(3), Rational::from((-3, 4))]
        );
        assert_eq!(b.stiffness().len(), 4);
    }

    #[test]
    fn rejects_out_of_range_beta() {
        assert!(Beam::preset(Taper::Cone, Rational::from(2)).is_err());
        assert!(Beam::preset(Taper::Cone, Rational::from(-1)).is_err());
        assert!(Beam::preset(Taper::Uniform, Rational::from((1, 2))).is_err());
    }
}
