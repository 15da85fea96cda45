//! The C_m recurrence (AMDM series φ = Σ C_m η^m) over exact polynomials.
//!
//! Substituting the series into `(p φ'')'' + λ2 (a2 φ'' + a1 φ') − λ1 q φ = 0`
//! and collecting η^j gives, for every j ≥ 0 (docs/method.md, Eq. M3),
//!
//! ```text
//! (j+2)(j+1) Σ_k p_k (j+4−k)(j+3−k) C_{j+4−k}
//!   + λ2 Σ_k a2_k (j+2−k)(j+1−k) C_{j+2−k} + λ2 Σ_k a1_k (j+1−k) C_{j+1−k}
//!   − λ1 Σ_k q_k C_{j−k} = 0,
//! ```
//!
//! which is solved for C_{j+4} (the k = 0 stiffness term, p_0 = p(0) ≠ 0).  The
//! number of terms is fixed by the degrees of p, N and q, so n coefficients cost
//! O(n) polynomial operations.  Each C_m is a polynomial in λ1 (for a fixed
//! rational λ2, [`Univariate`]) or in λ1 and λ2 ([`Bivariate`]).

use crate::model::OdeCoefficients;
use crate::poly::{QPoly, QTerm};
use rug::Rational;

/// One term of a linear combination: `weight · λ1^[lambda1] · λ2^[lambda2] · poly`.
pub struct Term<'a, P> {
    pub weight: Rational,
    pub lambda1: bool,
    pub lambda2: bool,
    pub poly: &'a P,
}

/// The exact polynomial ring the coefficients C_m live in.
pub trait CoefficientRing {
    /// A polynomial in the eigenvalue parameters.
    type Poly: Clone;
    /// A constant polynomial.
    fn constant(&self, c: &Rational) -> Self::Poly;
    /// `Σ weight · λ1^a · λ2^b · poly`, exactly.
    fn combine(&self, terms: &[Term<'_, Self::Poly>]) -> Self::Poly;
    /// Exact product.
    fn mul(&self, a: &Self::Poly, b: &Self::Poly) -> Self::Poly;
}

/// Polynomials in λ1 with λ2 fixed to an exact rational.
///
/// ```
/// use amdm::series::{CoefficientRing, Univariate, Term};
/// use rug::Rational;
/// let ring = Univariate { lambda2: Rational::from(2), lambda1_degree: None };
/// let one = ring.constant(&Rational::from(1));
/// // 3·λ2·1 + λ1·1 = 6 + λ1
/// let p = ring.combine(&[
///     Term { weight: Rational::from(3), lambda1: false, lambda2: true, poly: &one },
///     Term { weight: Rational::from(1), lambda1: true, lambda2: false, poly: &one },
/// ]);
/// assert_eq!(p.coefficients(), vec![Rational::from(6), Rational::from(1)]);
/// ```
#[derive(Clone, Debug)]
pub struct Univariate {
    pub lambda2: Rational,
    /// Keep only the powers λ1^0 … λ1^c (arithmetic modulo λ1^(c+1)); `None`
    /// keeps every power.
    pub lambda1_degree: Option<usize>,
}

impl CoefficientRing for Univariate {
    type Poly = QPoly;

    fn constant(&self, c: &Rational) -> QPoly {
        QPoly::constant(c)
    }

    fn combine(&self, terms: &[Term<'_, QPoly>]) -> QPoly {
        let weights: Vec<Rational> = terms
            .iter()
            .map(|t| {
                if t.lambda2 {
                    Rational::from(&t.weight * &self.lambda2)
                } else {
                    t.weight.clone()
                }
            })
            .collect();
        let q: Vec<QTerm> = terms
            .iter()
            .zip(&weights)
            .map(|(t, w)| QTerm {
                weight: w,
                shift: usize::from(t.lambda1),
                poly: t.poly,
            })
            .collect();
        let p = QPoly::linear_combination(&q);
        match self.lambda1_degree {
            Some(c) => p.truncate(c),
            None => p,
        }
    }

    fn mul(&self, a: &QPoly, b: &QPoly) -> QPoly {
        let p = a.mul(b);
        match self.lambda1_degree {
            Some(c) => p.truncate(c),
            None => p,
        }
    }
}

/// Polynomials in λ1 and λ2: a vector indexed by the power of λ2 whose entries
/// are polynomials in λ1.
#[derive(Clone, Debug, Default)]
pub struct Bivariate;

/// A polynomial in λ1 and λ2: `by_lambda2[b]` is the coefficient of λ2^b, a
/// polynomial in λ1.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BiPoly {
    pub by_lambda2: Vec<QPoly>,
}

impl BiPoly {
    fn normalised(mut self) -> Self {
        while self.by_lambda2.last().is_some_and(QPoly::is_zero) {
            self.by_lambda2.pop();
        }
        self
    }

    /// Specialise λ2 to an exact rational value.
    pub fn at_lambda2(&self, lambda2: &Rational) -> QPoly {
        let mut weights = Vec::with_capacity(self.by_lambda2.len());
        let mut w = Rational::from(1);
        for _ in &self.by_lambda2 {
            weights.push(w.clone());
            w *= lambda2;
        }
        let terms: Vec<QTerm> = self
            .by_lambda2
            .iter()
            .zip(&weights)
            .map(|(p, w)| QTerm {
                weight: w,
                shift: 0,
                poly: p,
            })
            .collect();
        QPoly::linear_combination(&terms)
    }
}

impl CoefficientRing for Bivariate {
    type Poly = BiPoly;

    fn constant(&self, c: &Rational) -> BiPoly {
        BiPoly {
            by_lambda2: vec![QPoly::constant(c)],
        }
        .normalised()
    }

    fn combine(&self, terms: &[Term<'_, BiPoly>]) -> BiPoly {
        let len = terms
            .iter()
            .map(|t| t.poly.by_lambda2.len() + usize::from(t.lambda2))
            .max()
            .unwrap_or(0);
        let by_lambda2 = (0..len)
            .map(|b| {
                let q: Vec<QTerm> = terms
                    .iter()
                    .filter_map(|t| {
                        let src = b.checked_sub(usize::from(t.lambda2))?;
                        let poly = t.poly.by_lambda2.get(src)?;
                        Some(QTerm {
                            weight: &t.weight,
                            shift: usize::from(t.lambda1),
                            poly,
                        })
                    })
                    .collect();
                QPoly::linear_combination(&q)
            })
            .collect();
        BiPoly { by_lambda2 }.normalised()
    }

    fn mul(&self, a: &BiPoly, b: &BiPoly) -> BiPoly {
        if a.by_lambda2.is_empty() || b.by_lambda2.is_empty() {
            return BiPoly { by_lambda2: Vec::new() };
        }
        let one = Rational::from(1);
        let len = a.by_lambda2.len() + b.by_lambda2.len() - 1;
        let mut products: Vec<Vec<QPoly>> = vec![Vec::new(); len];
        for (i, pa) in a.by_lambda2.iter().enumerate() {
            for (j, pb) in b.by_lambda2.iter().enumerate() {
                products[i + j].push(pa.mul(pb));
            }
        }
        let by_lambda2 = products
            .iter()
            .map(|ps| {
                let q: Vec<QTerm> = ps
                    .iter()
                    .map(|p| QTerm {
                        weight: &one,
                        shift: 0,
                        poly: p,
                    })
                    .collect();
                QPoly::linear_combination(&q)
            })
            .collect();
        BiPoly { by_lambda2 }.normalised()
    }
}

/// The exact Taylor coefficients C_0 … C_{n−1} of one solution of the ODE.
///
/// `initial` holds C_0..C_3 = (φ(0), φ'(0), φ''(0)/2, φ'''(0)/6) (Eq. 32).
///
/// ```
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::series::{taylor_coefficients, Univariate};
/// use rug::Rational;
/// // Uniform beam, φ(0) = 1: φ = Σ λ1^k η^{4k}/(4k)!, so C_4 = λ1/24.
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let ring = Univariate { lambda2: Rational::new(), lambda1_degree: None };
/// let one = Rational::from(1);
/// let zero = Rational::new();
/// let c = taylor_coefficients(&beam.ode(ThrustModel::Eq17), &ring, [&one, &zero, &zero, &zero], 9);
/// assert_eq!(c[4].coefficients(), vec![Rational::new(), Rational::from((1, 24))]);
/// assert_eq!(c[8].coeff(2), Rational::from((1, 40320)));
/// ```
pub fn taylor_coefficients<R: CoefficientRing>(
    ode: &OdeCoefficients,
    ring: &R,
    initial: [&Rational; 4],
    n: usize,
) -> Vec<R::Poly> {
    let mut c: Vec<R::Poly> = initial.iter().take(n).map(|v| ring.constant(v)).collect();
    let p0 = &ode.p[0];
    for m in 4..n {
        let j = m - 4;
        // Divide the whole equation by the C_{j+4} factor p0 (j+4)(j+3)(j+2)(j+1).
        let lead = Rational::from(p0 * ((j as u64 + 4) * (j as u64 + 3) * (j as u64 + 2) * (j as u64 + 1)));
        let mut terms: Vec<Term<'_, R::Poly>> = Vec::with_capacity(16);
        let jj = j as i64;
        // −(j+2)(j+1) Σ_{k≥1} p_k (j+4−k)(j+3−k) C_{j+4−k}
        for (k, pk) in ode.p.iter().enumerate().skip(1) {
            let idx = jj + 4 - k as i64;
            if pk.is_zero() || idx < 0 {
                continue;
            }
            let f = (jj + 2) * (jj + 1) * idx * (idx - 1);
            if f == 0 {
                continue;
            }
            terms.push(Term {
                weight: -Rational::from(pk * f) / &lead,
                lambda1: false,
                lambda2: false,
                poly: &c[idx as usize],
            });
        }
        // −λ2 Σ_k a2_k (j+2−k)(j+1−k) C_{j+2−k}
        for (k, ak) in ode.a2.iter().enumerate() {
            let idx = jj + 2 - k as i64;
            if ak.is_zero() || idx < 0 {
                continue;
            }
            let f = idx * (idx - 1);
            if f == 0 {
                continue;
            }
            terms.push(Term {
                weight: -Rational::from(ak * f) / &lead,
                lambda1: false,
                lambda2: true,
                poly: &c[idx as usize],
            });
        }
        // −λ2 Σ_k a1_k (j+1−k) C_{j+1−k}
        for (k, ak) in ode.a1.iter().enumerate() {
            let idx = jj + 1 - k as i64;
            if ak.is_zero() || idx <= 0 {
                continue;
            }
            terms.push(Term {
                weight: -Rational::from(ak * idx) / &lead,
                lambda1: false,
                lambda2: true,
                poly: &c[idx as usize],
            });
        }
        // +λ1 Σ_k q_k C_{j−k}
        for (k, qk) in ode.q.iter().enumerate() {
            let idx = jj - k as i64;
            if qk.is_zero() || idx < 0 {
                continue;
            }
            terms.push(Term {
                weight: Rational::from(qk / &lead),
                lambda1: true,
                lambda2: false,
                poly: &c[idx as usize],
            });
        }
        let next = ring.combine(&terms);
        c.push(next);
    }
    c
}

/// φ, φ', φ'', φ''' of the truncated series Σ_{m<n} C_m η^m at η = 1:
/// `φ^{(d)}(1) = Σ_m m!/(m−d)! C_m`.
pub fn values_at_one<R: CoefficientRing>(ring: &R, coeffs: &[R::Poly], n: usize) -> [R::Poly; 4] {
    let n = n.min(coeffs.len());
    std::array::from_fn(|d| {
        let terms: Vec<Term<'_, R::Poly>> = (d..n)
            .map(|m| {
                let falling: u64 = (0..d as u64).map(|i| m as u64 - i).product();
                Term {
                    weight: Rational::from(falling),
                    lambda1: false,
                    lambda2: false,
                    poly: &coeffs[m],
                }
            })
            .collect();
        ring.combine(&terms)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Beam, Taper, ThrustModel};

    #[test]
    fn bivariate_specialises_to_univariate() {
        let beam = Beam::preset(Taper::Cone, Rational::from((1, 3))).unwrap();
        let ode = beam.ode(ThrustModel::Eq17);
        let (one, zero) = (Rational::from(1), Rational::new());
        let init = [&zero, &one, &zero, &zero];
        let bi = taylor_coefficients(&ode, &Bivariate, init, 20);
        let l2 = Rational::from((5, 7));
        let uni = taylor_coefficients(
            &ode,
            &Univariate {
                lambda2: l2.clone(),
                lambda1_degree: None,
            },
            init,
            20,
        );
        for (b, u) in bi.iter().zip(&uni) {
            assert_eq!(&b.at_lambda2(&l2), u);
        }
    }
}
