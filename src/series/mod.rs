//! The C_m recurrence (AMDM series φ = Σ C_m η^m) over exact polynomials and
//! Taylor models in λ1; builds on `poly` and `model` only.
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

mod fixed_point;
mod taylor_model;

pub use taylor_model::{PreparedWeight, TaylorModel, TaylorModelRing, bound_abs, bound_add, bound_mul, bound_of};

use crate::model::{OdeCoefficients, Order};
use crate::poly::{QPoly, QTerm};
use rug::Rational;

/// One term of a linear combination: `weight · λ1^[lambda1] · λ2^[lambda2] · poly`.
pub struct Term<'a, P> {
    /// The rational factor.
    pub weight: Rational,
    /// Whether the term is multiplied by λ1.
    pub lambda1: bool,
    /// Whether the term is multiplied by λ2.
    pub lambda2: bool,
    /// The element of the ring.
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
    /// True when every λ2 term is exactly zero (λ2 fixed to 0), so the
    /// recurrence may leave those terms out.
    fn lambda2_vanishes(&self) -> bool {
        false
    }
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
    /// The fixed value of λ2.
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

    fn lambda2_vanishes(&self) -> bool {
        self.lambda2 == 0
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
    /// `by_lambda2[b]`: the coefficient of λ2^b, a polynomial in λ1.
    pub by_lambda2: Vec<QPoly>,
}

impl BiPoly {
    /// Drop trailing zero λ2-coefficients (the canonical form).
    pub fn normalised(mut self) -> Self {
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
        bipoly_combine(terms, None, None)
    }

    fn mul(&self, a: &BiPoly, b: &BiPoly) -> BiPoly {
        bipoly_mul(a, b, None, None)
    }
}

/// `Σ weight · λ1^a · λ2^b · poly` of bivariate polynomials, one λ2 power at a
/// time, optionally modulo λ1^(c+1) (`lambda1_degree = Some(c)`) and
/// λ2^(d+1) (`lambda2_degree = Some(d)`).
fn bipoly_combine(terms: &[Term<'_, BiPoly>], lambda1_degree: Option<usize>, lambda2_degree: Option<usize>) -> BiPoly {
    let mut len = terms
        .iter()
        .map(|t| t.poly.by_lambda2.len() + usize::from(t.lambda2))
        .max()
        .unwrap_or(0);
    if let Some(d) = lambda2_degree {
        len = len.min(d + 1);
    }
    let by_lambda2 = (0..len)
        .map(|b| {
            let q: Vec<QTerm> = terms
                .iter()
                .filter_map(|t| {
                    let src = b.checked_sub(usize::from(t.lambda2))?;
                    Some(QTerm {
                        weight: &t.weight,
                        shift: usize::from(t.lambda1),
                        poly: t.poly.by_lambda2.get(src)?,
                    })
                })
                .collect();
            let p = QPoly::linear_combination(&q);
            match lambda1_degree {
                Some(c) => p.truncate(c),
                None => p,
            }
        })
        .collect();
    BiPoly { by_lambda2 }.normalised()
}

/// The product of two bivariate polynomials, optionally truncated as in
/// [`bipoly_combine`] (each λ1-product truncated before the sum).
fn bipoly_mul(a: &BiPoly, b: &BiPoly, lambda1_degree: Option<usize>, lambda2_degree: Option<usize>) -> BiPoly {
    if a.by_lambda2.is_empty() || b.by_lambda2.is_empty() {
        return BiPoly { by_lambda2: Vec::new() };
    }
    let mut len = a.by_lambda2.len() + b.by_lambda2.len() - 1;
    if let Some(d) = lambda2_degree {
        len = len.min(d + 1);
    }
    let by_lambda2 = (0..len)
        .map(|s| {
            let products: Vec<QPoly> = (0..=s)
                .filter_map(|i| {
                    let (pa, pb) = (a.by_lambda2.get(i)?, b.by_lambda2.get(s - i)?);
                    let p = pa.mul(pb);
                    Some(match lambda1_degree {
                        Some(c) => p.truncate(c),
                        None => p,
                    })
                })
                .collect();
            QPoly::sum(&products)
        })
        .collect();
    BiPoly { by_lambda2 }.normalised()
}

/// Polynomials in λ1 and λ2 computed modulo λ1^(c+1) and λ2^(d+1): the
/// recurrence of Eq. (M3) in a ring where the high powers, which only carry the
/// η-truncation (docs/method.md §4), never appear.
///
/// ```
/// use amdm::series::{CoefficientRing, Term};
/// use amdm::series::TruncatedBivariate;
/// use rug::Rational;
/// let ring = TruncatedBivariate { lambda1_degree: 1, lambda2_degree: 0 };
/// let one = ring.constant(&Rational::from(1));
/// // λ2·1 vanishes modulo λ2^1
/// let p = ring.combine(&[Term { weight: Rational::from(3), lambda1: false, lambda2: true, poly: &one }]);
/// assert!(p.by_lambda2.is_empty());
/// ```
#[derive(Clone, Copy, Debug)]
pub struct TruncatedBivariate {
    /// Highest power of λ1 kept (c).
    pub lambda1_degree: usize,
    /// Highest power of λ2 kept (d).
    pub lambda2_degree: usize,
}

impl CoefficientRing for TruncatedBivariate {
    type Poly = BiPoly;

    fn constant(&self, c: &Rational) -> BiPoly {
        Bivariate.constant(c)
    }

    fn combine(&self, terms: &[Term<'_, BiPoly>]) -> BiPoly {
        bipoly_combine(terms, Some(self.lambda1_degree), Some(self.lambda2_degree))
    }

    fn mul(&self, a: &BiPoly, b: &BiPoly) -> BiPoly {
        bipoly_mul(a, b, Some(self.lambda1_degree), Some(self.lambda2_degree))
    }
}

/// The coefficient ring with λ1 and λ2 both fixed to exact rationals: the
/// "polynomials" are plain rational numbers.
///
/// ```
/// use amdm::series::AtLambda;
/// use amdm::series::{CoefficientRing, Term};
/// use rug::Rational;
/// let ring = AtLambda { lambda1: Rational::from(2), lambda2: Rational::from(3) };
/// let one = ring.constant(&Rational::from(1));
/// let x = ring.combine(&[
///     Term { weight: Rational::from(5), lambda1: true, lambda2: false, poly: &one },
///     Term { weight: Rational::from(1), lambda1: false, lambda2: true, poly: &one },
/// ]);
/// assert_eq!(x, Rational::from(13)); // 5·λ1 + λ2
/// ```
#[derive(Clone, Debug)]
pub struct AtLambda {
    /// The eigenvalue parameter λ1 = Ω².
    pub lambda1: Rational,
    /// The thrust λ2.
    pub lambda2: Rational,
}

impl CoefficientRing for AtLambda {
    type Poly = Rational;

    fn constant(&self, c: &Rational) -> Rational {
        c.clone()
    }

    fn combine(&self, terms: &[Term<'_, Rational>]) -> Rational {
        let mut acc = Rational::new();
        for t in terms {
            if t.weight.is_zero() || t.poly.is_zero() {
                continue;
            }
            let mut x = Rational::from(&t.weight * t.poly);
            if t.lambda1 {
                x *= &self.lambda1;
            }
            if t.lambda2 {
                x *= &self.lambda2;
            }
            acc += x;
        }
        acc
    }

    fn mul(&self, a: &Rational, b: &Rational) -> Rational {
        Rational::from(a * b)
    }

    fn lambda2_vanishes(&self) -> bool {
        self.lambda2 == 0
    }
}

/// The 2×2 determinant |a b; c d| = a·d − b·c in any coefficient ring: the
/// two products (in that operand order) and one combination.  The frequency
/// determinant of Eq. (36) and the minors of a Laplace expansion are this.
///
/// ```
/// use amdm::series::{AtLambda, determinant_2x2};
/// use rug::Rational;
/// let ring = AtLambda { lambda1: Rational::new(), lambda2: Rational::new() };
/// let r = |n: i64| Rational::from(n);
/// assert_eq!(determinant_2x2(&ring, &r(3), &r(5), &r(2), &r(7)), 11);
/// ```
pub fn determinant_2x2<R: CoefficientRing>(ring: &R, a: &R::Poly, b: &R::Poly, c: &R::Poly, d: &R::Poly) -> R::Poly {
    let ad = ring.mul(a, d);
    let bc = ring.mul(b, c);
    let term = |weight: i32, poly| Term {
        weight: Rational::from(weight),
        lambda1: false,
        lambda2: false,
        poly,
    };
    ring.combine(&[term(1, &ad), term(-1, &bc)])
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
    taylor_coefficients_from(ode, ring, initial.map(|v| ring.constant(v)), n)
}

/// [`taylor_coefficients`] with initial data C_0..C_3 that are themselves ring
/// elements (the state carried over from a previous expansion, as in the
/// re-expansion of `crate::certify`).
///
/// ```
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::series::{taylor_coefficients_from, CoefficientRing, Univariate};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let ring = Univariate { lambda2: Rational::new(), lambda1_degree: None };
/// let (one, zero) = (ring.constant(&Rational::from(1)), ring.constant(&Rational::new()));
/// let c = taylor_coefficients_from(&beam.ode(ThrustModel::Eq17), &ring, [zero.clone(), one, zero.clone(), zero], 6);
/// assert_eq!(c[5].coeff(1), Rational::from((1, 120))); // φ = η + λ1 η^5/5! + …
/// ```
pub fn taylor_coefficients_from<R: CoefficientRing>(
    ode: &OdeCoefficients,
    ring: &R,
    initial: [R::Poly; 4],
    n: usize,
) -> Vec<R::Poly> {
    // a second-order solution is fixed by C_0, C_1; the recurrence gives the rest
    let mut c: Vec<R::Poly> = initial.into_iter().take(n.min(ode.order.count())).collect();
    extend_taylor_coefficients(ode, ring, &mut c, n);
    c
}

/// Extend the coefficients `c` (at least C_0..C_3) of [`taylor_coefficients_from`]
/// to C_0..C_{n−1}: the recurrence is resumable, so an order found too small
/// costs only the new terms.
pub fn extend_taylor_coefficients<R: CoefficientRing>(ode: &OdeCoefficients, ring: &R, c: &mut Vec<R::Poly>, n: usize) {
    let ode = &monic(ode);
    let mut plan = Vec::with_capacity(16);
    for m in c.len().max(ode.order.count())..n {
        recurrence_plan(ode, m, !ring.lambda2_vanishes(), &mut plan);
        let next = ring.combine(&plan_terms(&plan, c));
        c.push(next);
    }
}

/// [`extend_taylor_coefficients`] for several solutions of one ODE at once in
/// the Taylor-model ring: each weight of Eq. M3 is formed and rounded once per
/// order m and shared by all solutions (the results are those of
/// [`extend_taylor_coefficients`] applied to each).
pub fn extend_taylor_models(
    ode: &OdeCoefficients,
    ring: &TaylorModelRing,
    solutions: &mut [Vec<TaylorModel>],
    n: usize,
) {
    let Some(first) = solutions.first() else { return };
    let ode = &monic(ode);
    let from = first.len().max(ode.order.count());
    debug_assert!(solutions.iter().all(|c| c.len() == first.len()));
    let mut plan = Vec::with_capacity(16);
    for m in from..n {
        recurrence_plan(ode, m, !ring.lambda2_vanishes(), &mut plan);
        // at λ2 = 0 the plan has no thrust terms and nothing shares an index
        if let Some(lambda2) = ring.fixed_lambda2().filter(|l| **l != 0) {
            fold_fixed_terms(&mut plan, None, Some(lambda2));
        } else if let Some(lambda1) = ring.fixed_lambda1() {
            fold_fixed_terms(&mut plan, Some(lambda1), None);
        }
        let weights = ring.prepare_terms(plan.iter().map(|t| (&t.weight, t.lambda1, t.lambda2)));
        for c in solutions.iter_mut() {
            let polys: Vec<&TaylorModel> = plan.iter().map(|t| &c[t.index]).collect();
            let next = ring.combine_prepared(&weights, &polys);
            c.push(next);
        }
    }
}

/// Fold the terms of a plan whose parameter is one number into the plain
/// terms of the same index, and merge the terms of one kind and one index.
/// With λ2 fixed (`lambda2`): the stiffness term p_k·C_i and the thrust
/// terms λ2·a2_k·C_i, λ2·a1_k·C_i of Eq. M3 multiply the same C_i, so one
/// exact weight replaces up to three (the rocket's 14 terms become 8), rounded
/// once instead of three times; λ1 terms keep their own (shifted) place.  With
/// λ1 fixed in a ring whose variable is λ2 (`lambda1`, the cover of
/// docs/method.md §6.5): each λ1 term, now a number, joins the plain term of
/// its index, and the λ2 terms of one index become one (14 → 10).
fn fold_fixed_terms(plan: &mut Vec<PlanTerm>, lambda1: Option<&Rational>, lambda2: Option<&Rational>) {
    let mut folded: Vec<PlanTerm> = Vec::with_capacity(plan.len());
    for mut t in plan.drain(..) {
        if let (true, Some(l1)) = (t.lambda1, lambda1) {
            t.weight *= l1;
            t.lambda1 = false;
        }
        if let (true, Some(l2)) = (t.lambda2, lambda2) {
            t.weight *= l2;
            t.lambda2 = false;
        }
        match folded
            .iter_mut()
            .find(|f| (f.lambda1, f.lambda2, f.index) == (t.lambda1, t.lambda2, t.index))
        {
            Some(f) => f.weight += &t.weight,
            None => folded.push(t),
        }
    }
    folded.retain(|t| !t.weight.is_zero());
    *plan = folded;
}

/// The equation divided by p(0), so that the lead of M3 is the integer
/// (j+4)(j+3)(j+2)(j+1): each weight is then a product of a coefficient and a
/// small rational, whose reduction takes gcds with small integers only (the
/// weights are the same rationals; only their cost changes).
fn monic(ode: &OdeCoefficients) -> std::borrow::Cow<'_, OdeCoefficients> {
    let p0 = match ode.p.first() {
        Some(p0) if *p0 != 1 && !p0.is_zero() => p0.clone(),
        _ => return std::borrow::Cow::Borrowed(ode),
    };
    let divide = |c: &[Rational]| c.iter().map(|x| Rational::from(x / &p0)).collect();
    std::borrow::Cow::Owned(OdeCoefficients {
        p: divide(&ode.p),
        a2: divide(&ode.a2),
        a1: divide(&ode.a1),
        q: divide(&ode.q),
        order: ode.order,
    })
}

/// One term of Eq. M3 solved for C_m: `weight · λ1^a · λ2^b · C_index`.
struct PlanTerm {
    weight: Rational,
    lambda1: bool,
    lambda2: bool,
    index: usize,
}

fn plan_terms<'a, P>(plan: &[PlanTerm], c: &'a [P]) -> Vec<Term<'a, P>> {
    plan.iter()
        .map(|t| Term {
            weight: t.weight.clone(),
            lambda1: t.lambda1,
            lambda2: t.lambda2,
            poly: &c[t.index],
        })
        .collect()
}

/// The terms of Eq. M3 at j = m − 4 that give C_m (`plan` is cleared first);
/// the λ2 terms only `with_lambda2`.
fn recurrence_plan(ode: &OdeCoefficients, m: usize, with_lambda2: bool, plan: &mut Vec<PlanTerm>) {
    plan.clear();
    if ode.order == Order::Second {
        second_order_plan(ode, m, plan);
        return;
    }
    let j = m - 4;
    // Divide the whole equation by the C_{j+4} factor p0 (j+4)(j+3)(j+2)(j+1).
    let lead = Rational::from(&ode.p[0] * ((j as u64 + 4) * (j as u64 + 3) * (j as u64 + 2) * (j as u64 + 1)));
    let jj = j as i64;
    // −(j+2)(j+1) Σ_{k≥1} p_k (j+4−k)(j+3−k) C_{j+4−k}
    stiffness_terms(&ode.p, 1, jj, &lead, plan);
    if with_lambda2 {
        thrust_terms(ode, jj, &lead, plan);
    }
    // +λ1 Σ_k q_k C_{j−k}
    mass_terms(&ode.q, jj, &lead, plan);
}

/// The terms of the second-order recurrence (docs/method.md §8.2) at
/// j = m − 2 that give C_m: the coefficient of η^j in (p u′)′ + λ1 q u = 0 is
///
/// ```text
/// (j+1) Σ_k p_k (j+2−k) C_{j+2−k} + λ1 Σ_k q_k C_{j−k} = 0,            (A2)
/// ```
///
/// whose k = 0 term holds C_{j+2} with the factor p_0 (j+2)(j+1).
fn second_order_plan(ode: &OdeCoefficients, m: usize, plan: &mut Vec<PlanTerm>) {
    let j = m as i64 - 2;
    let lead = Rational::from(&ode.p[0] * ((j + 2) * (j + 1)));
    for (k, pk) in ode.p.iter().enumerate().skip(1) {
        let idx = j + 2 - k as i64;
        let f = (j + 1) * idx;
        if pk.is_zero() || idx < 0 || f == 0 {
            continue;
        }
        plan.push(PlanTerm {
            weight: -Rational::from(pk * f) / &lead,
            lambda1: false,
            lambda2: false,
            index: idx as usize,
        });
    }
    for (k, qk) in ode.q.iter().enumerate() {
        let idx = j - k as i64;
        if qk.is_zero() || idx < 0 {
            continue;
        }
        plan.push(PlanTerm {
            weight: -Rational::from(qk / &lead),
            lambda1: true,
            lambda2: false,
            index: idx as usize,
        });
    }
}

/// [`majorant_ratios`] of the second-order recurrence (A2): the stiffness
/// weight |p_k| (j+1)(j+2−k)/(|p_0| (j+2)(j+1)) ≤ |p_k/p_0| (shift k), the
/// λ1 weight |q_k| Λ/(|p_0| (j+2)(j+1)) (shift k + 2), non-increasing in j.
fn second_order_majorant(ode: &OdeCoefficients, lambda1_bound: &Rational, j0: usize) -> Vec<Rational> {
    let p0 = Rational::from(ode.p[0].abs_ref());
    let j = j0 as u64;
    let d2 = Rational::from((j + 2) * (j + 1)) * &p0;
    let len = ode.p.len().max(ode.q.len() + 2).max(3);
    let mut rho = vec![Rational::new(); len];
    for (k, pk) in ode.p.iter().enumerate().skip(1) {
        rho[k] += Rational::from(pk.abs_ref()) / &p0;
    }
    for (k, qk) in ode.q.iter().enumerate() {
        rho[k + 2] += Rational::from(qk.abs_ref()) * lambda1_bound / &d2;
    }
    rho
}

/// Bounds ρ_s ≥ 0 on the recurrence of [`taylor_coefficients`] seen as a
/// majorant: for every j ≥ `j0`, every λ1 with |λ1| ≤ `lambda1_bound` (complex
/// too) and |λ2| ≤ `lambda2_abs`,
///
/// ```text
/// |C_{j+4}| ≤ Σ_{s=1..S} ρ_s |C_{j+4−s}|.
/// ```
///
/// `rho[s]` is ρ_s (`rho[0]` is 0).  Each weight of Eq. M3 divided by the lead
/// p0 (j+4)(j+3)(j+2)(j+1) is a ratio of polynomials in j that does not grow
/// with j: |p_k/p0|·(j+4−k)(j+3−k)/((j+4)(j+3)) ≤ |p_k/p0| for the stiffness
/// terms (shift k), and the λ2 and λ1 terms decay like j^-2, j^-3 and j^-4
/// (shifts k+2, k+3, k+4), so their values at j0 bound them for all j ≥ j0.
/// `crate::certify` turns this into a geometric tail bound.
///
/// ```
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::series::majorant_ratios;
/// use rug::Rational;
/// // Uniform beam: only C_{j+4} = λ1 C_j/((j+4)(j+3)(j+2)(j+1)) remains.
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let rho = majorant_ratios(&beam.ode(ThrustModel::Eq17), &Rational::from(24), &Rational::new(), 0);
/// assert_eq!(rho[4], Rational::from(1));
/// assert!(rho[1..4].iter().all(|r| *r == 0));
/// ```
pub fn majorant_ratios(
    ode: &OdeCoefficients,
    lambda1_bound: &Rational,
    lambda2_abs: &Rational,
    j0: usize,
) -> Vec<Rational> {
    if ode.order == Order::Second {
        // |C_{j+2}| ≤ Σ ρ_s |C_{j+2−s}| for j ≥ j0 + 2 (the caller's j0 counts
        // from the fourth-order lead m − 4)
        return second_order_majorant(ode, lambda1_bound, j0 + 2);
    }
    let p0 = Rational::from(ode.p[0].abs_ref());
    let j = j0 as u64;
    let d2 = Rational::from((j + 4) * (j + 3)) * &p0;
    let d3 = Rational::from(&d2 * (j + 2));
    let d4 = Rational::from(&d3 * (j + 1));
    let len = [ode.p.len(), ode.a2.len() + 2, ode.a1.len() + 3, ode.q.len() + 4]
        .into_iter()
        .max()
        .unwrap_or(0)
        .max(5);
    let mut rho = vec![Rational::new(); len];
    for (k, pk) in ode.p.iter().enumerate().skip(1) {
        rho[k] += Rational::from(pk.abs_ref()) / &p0;
    }
    for (k, a) in ode.a2.iter().enumerate() {
        rho[k + 2] += Rational::from(a.abs_ref()) * lambda2_abs / &d2;
    }
    for (k, a) in ode.a1.iter().enumerate() {
        rho[k + 3] += Rational::from(a.abs_ref()) * lambda2_abs / &d3;
    }
    for (k, qk) in ode.q.iter().enumerate() {
        rho[k + 4] += Rational::from(qk.abs_ref()) * lambda1_bound / &d4;
    }
    rho
}

/// The order i0 of a sharp tip at x = 0 of a local ODE (p and q; the thrust
/// terms are classified by [`tip_thrust`]): p starts at p_i0 x^i0 with
/// i0 ∈ {3, 4} (wedge, cone) and q at x^(i0−2).
/// Then at λ2 = 0 the solutions bounded at the tip are the power series with
/// C_0, C_1 free (the indicial roots are 0, 1 and two roots ≤ 0 whose solutions
/// carry x^-1, x^-2 or log x); `None` if the point is not such a tip.
pub fn sharp_tip_order(ode: &OdeCoefficients) -> Option<usize> {
    let i0 = ode.p.iter().position(|c| !c.is_zero())?;
    if !(3..=4).contains(&i0) || ode.q.iter().take(i0 - 2).any(|c| !c.is_zero()) {
        return None;
    }
    Some(i0)
}

/// How the thrust terms λ2 (a2 φ'' + a1 φ') of a local ODE act at a sharp tip
/// x = 0 of order i0 ([`sharp_tip_order`]).  Divided by p ~ x^i0, Eq. M1 is
/// regular singular (Fuchs) when a2/p has a pole of order ≤ 2 and a1/p one of
/// order ≤ 3, i.e. ord a2 ≥ i0 − 2 and ord a1 ≥ i0 − 3; its exponents are those
/// of λ2 = 0 when the thrust terms of M3 fall on lower indices than C_i,
/// ord a2 ≥ i0 − 1 and ord a1 ≥ i0 − 2.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TipThrust {
    /// N vanishes at the tip to order ≥ i0 − 1 (the mass ahead of a section,
    /// thrust at the base: N = σ³/β for the cone, 3σ²/(2β) for the wedge):
    /// the exponents of λ2 = 0, and the bounded solutions are the power series
    /// of [`tip_coefficients`] with the thrust terms.
    Unchanged,
    /// ord N = i0 − 2: regular singular, but the exponents depend on λ2.
    ShiftedExponents,
    /// ord N < i0 − 2 (N(tip) ≠ 0, as under the paper's nose load or an end
    /// force): an irregular singular point.
    Irregular,
}

/// The order of vanishing of a polynomial at 0 (`usize::MAX` for zero).
fn vanishing_order(c: &[Rational]) -> usize {
    c.iter().position(|x| !x.is_zero()).unwrap_or(usize::MAX)
}

/// The thrust terms' behaviour at a sharp tip x = 0 ([`TipThrust`]); `None`
/// if the point is not a sharp tip.
///
/// ```
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::series::{tip_thrust, TipThrust};
/// use rug::Rational;
/// // the complete cone about its tip x = 2(1 − η), thrust at the base: N = (x/2)³
/// let ode = Beam::preset(Taper::Cone, Rational::from(1)).unwrap().ode(ThrustModel::Eq17);
/// let tip = ode.recentred(&Rational::from(1), &Rational::from((-1, 2)));
/// assert_eq!(tip_thrust(&tip), Some(TipThrust::Unchanged));
/// ```
pub fn tip_thrust(ode: &OdeCoefficients) -> Option<TipThrust> {
    let i0 = sharp_tip_order(ode)?;
    let (n2, n1) = (vanishing_order(&ode.a2), vanishing_order(&ode.a1));
    Some(if n2 >= i0 - 1 && n1 >= i0 - 2 {
        TipThrust::Unchanged
    } else if n2 >= i0 - 2 && n1 >= i0 - 3 {
        TipThrust::ShiftedExponents
    } else {
        TipThrust::Irregular
    })
}

/// The Taylor coefficients C_0..C_{n−1} of a solution bounded at a sharp tip
/// x = 0 ([`sharp_tip_order`]) with C_0, C_1 given.  The thrust terms enter
/// unless `ring` fixes λ2 = 0; then the tip must be [`TipThrust::Unchanged`]
/// (else `None`, as when the point is not a sharp tip).
///
/// Equation M3 at j = i + i0 − 4 is solved for C_i (i ≥ 2):
/// `p_i0 (j+2)(j+1) i (i−1) C_i = −(j+2)(j+1) Σ_{k>i0} p_k (j+4−k)(j+3−k) C_{j+4−k}
///  − λ2 Σ_k a2_k (j+2−k)(j+1−k) C_{j+2−k} − λ2 Σ_k a1_k (j+1−k) C_{j+1−k}
///  + λ1 Σ_k q_k C_{j−k}`.
///
/// The thrust indices are below i, and at i = 0, 1 every term vanishes (the
/// factors (j+2−k)(j+1−k) and (j+1−k) are zero on C_0, C_1): C_0, C_1 stay free.
///
/// ```
/// use amdm::model::OdeCoefficients;
/// use amdm::series::{tip_coefficients, CoefficientRing, Univariate};
/// use rug::Rational;
/// // Sharp cone about its tip: (x⁴ φ'')'' = λ1 x² φ, so C_2 = λ1 C_0 / (2·1·4·3).
/// let r = |n: i32| Rational::from(n);
/// let ode = OdeCoefficients { p: vec![r(0), r(0), r(0), r(0), r(1)], a2: vec![], a1: vec![], q: vec![r(0), r(0), r(1)], order: Default::default() };
/// let ring = Univariate { lambda2: Rational::new(), lambda1_degree: None };
/// let c = tip_coefficients(&ode, &ring, [ring.constant(&r(1)), ring.constant(&r(0))], 3).unwrap();
/// assert_eq!(c[2].coeff(1), Rational::from((1, 24)));
/// // under a thrust with N = x³: (x⁴φ'')'' + λ2 (x³φ')' = λ1 x²φ; from φ = x + C_2 x²,
/// // 24 C_2 + 3 λ2 = 0 at x², so C_2 = −λ2/8
/// let thrust = OdeCoefficients { a2: vec![r(0), r(0), r(0), r(1)], a1: vec![r(0), r(0), r(3)], ..ode };
/// let ring = Univariate { lambda2: r(1), lambda1_degree: None };
/// let c = tip_coefficients(&thrust, &ring, [ring.constant(&r(0)), ring.constant(&r(1))], 3).unwrap();
/// assert_eq!(c[2].coeff(0), Rational::from((-1, 8)));
/// ```
pub fn tip_coefficients<R: CoefficientRing>(
    ode: &OdeCoefficients,
    ring: &R,
    initial: [R::Poly; 2],
    n: usize,
) -> Option<Vec<R::Poly>> {
    let i0 = sharp_tip_order(ode)?;
    let with_thrust = !ring.lambda2_vanishes();
    if with_thrust && tip_thrust(ode) != Some(TipThrust::Unchanged) {
        return None;
    }
    let mut c: Vec<R::Poly> = initial.into_iter().take(n).collect();
    let mut plan = Vec::with_capacity(8);
    for i in 2..n {
        let j = (i + i0 - 4) as i64;
        let ii = i as i64;
        let lead = Rational::from(&ode.p[i0] * ((j + 2) * (j + 1) * ii * (ii - 1)));
        plan.clear();
        stiffness_terms(&ode.p, i0 + 1, j, &lead, &mut plan);
        if with_thrust {
            thrust_terms(ode, j, &lead, &mut plan);
        }
        mass_terms(&ode.q, j, &lead, &mut plan);
        let next = ring.combine(&plan_terms(&plan, &c));
        c.push(next);
    }
    Some(c)
}

/// Majorant bounds for [`tip_coefficients`], as [`majorant_ratios`] for the
/// ordinary recurrence: for every i ≥ `i_start` ≥ 2, |λ1| ≤ `lambda1_bound` and
/// |λ2| ≤ `lambda2_abs`, `|C_i| ≤ Σ_s ρ_s |C_{i−s}|`.  Stiffness terms k > i0
/// have shift k − i0 and weight ≤ |p_k/p_i0|; the λ1 terms have shift
/// k + 4 − i0 and weight |q_k| λ1/(|p_i0| (j+2)(j+1) i (i−1)); the a2 terms shift
/// k + 2 − i0 and weight ≤ |a2_k| λ2/(|p_i0| (j+2)(j+1)) (their factor
/// m(m−1) ≤ i(i−1)), the a1 terms shift k + 3 − i0 and weight
/// ≤ |a1_k| λ2/(|p_i0| (j+2)(j+1) i) (m ≤ i − 1); all decrease in i.  `None`
/// unless the tip is sharp and, for λ2 ≠ 0, [`TipThrust::Unchanged`].
pub fn tip_majorant_ratios(
    ode: &OdeCoefficients,
    lambda1_bound: &Rational,
    lambda2_abs: &Rational,
    i_start: usize,
) -> Option<Vec<Rational>> {
    let i0 = sharp_tip_order(ode)?;
    let with_thrust = *lambda2_abs != 0;
    if with_thrust && tip_thrust(ode) != Some(TipThrust::Unchanged) {
        return None;
    }
    let i = i_start.max(2) as u64;
    let j = i + i0 as u64 - 4;
    let pl = Rational::from(ode.p[i0].abs_ref());
    let d2 = Rational::from((j + 2) * (j + 1)) * &pl;
    let d = Rational::from(&d2 * (i * (i - 1)));
    let mut len = (ode.p.len() - i0).max(ode.q.len() + 4 - i0).max(3);
    if with_thrust {
        len = len
            .max((ode.a2.len() + 2).saturating_sub(i0))
            .max((ode.a1.len() + 3).saturating_sub(i0));
    }
    let mut rho = vec![Rational::new(); len];
    for (k, pk) in ode.p.iter().enumerate().skip(i0 + 1) {
        rho[k - i0] += Rational::from(pk.abs_ref()) / &pl;
    }
    for (k, qk) in ode.q.iter().enumerate() {
        if !qk.is_zero() {
            rho[k + 4 - i0] += Rational::from(qk.abs_ref()) * lambda1_bound / &d;
        }
    }
    if with_thrust {
        // Unchanged: every nonzero a2_k has k ≥ i0 − 1, every a1_k has k ≥ i0 − 2
        for (k, a) in ode.a2.iter().enumerate().filter(|(_, a)| !a.is_zero()) {
            rho[k + 2 - i0] += Rational::from(a.abs_ref()) * lambda2_abs / &d2;
        }
        for (k, a) in ode.a1.iter().enumerate().filter(|(_, a)| !a.is_zero()) {
            rho[k + 3 - i0] += Rational::from(a.abs_ref()) * lambda2_abs / Rational::from(&d2 * i);
        }
    }
    Some(rho)
}

/// The stiffness terms of M3 at index j, divided by `lead`:
/// −(j+2)(j+1) p_k (j+4−k)(j+3−k) C_{j+4−k} for k ≥ `from`.
fn stiffness_terms(p: &[Rational], from: usize, j: i64, lead: &Rational, terms: &mut Vec<PlanTerm>) {
    for (k, pk) in p.iter().enumerate().skip(from) {
        let idx = j + 4 - k as i64;
        if pk.is_zero() || idx < 0 {
            continue;
        }
        let f = (j + 2) * (j + 1) * idx * (idx - 1);
        if f != 0 {
            terms.push(PlanTerm {
                weight: -Rational::from(pk * f) / lead,
                lambda1: false,
                lambda2: false,
                index: idx as usize,
            });
        }
    }
}

/// The thrust terms of M3 at index j, divided by `lead`:
/// −λ2 a2_k (j+2−k)(j+1−k) C_{j+2−k} and −λ2 a1_k (j+1−k) C_{j+1−k}.
fn thrust_terms(ode: &OdeCoefficients, j: i64, lead: &Rational, plan: &mut Vec<PlanTerm>) {
    // a2 multiplies φ'' (index j+2−k, factor idx(idx−1)), a1 multiplies φ'
    // (index j+1−k, factor idx)
    for (poly, shift, second) in [(&ode.a2, 2, true), (&ode.a1, 1, false)] {
        for (k, ak) in poly.iter().enumerate() {
            let idx = j + shift - k as i64;
            let f = if second { idx * (idx - 1) } else { idx };
            if ak.is_zero() || idx < 0 || f == 0 {
                continue;
            }
            plan.push(PlanTerm {
                weight: -Rational::from(ak * f) / lead,
                lambda1: false,
                lambda2: true,
                index: idx as usize,
            });
        }
    }
}

/// The mass terms of M3 at index j, divided by `lead`: +λ1 q_k C_{j−k}.
fn mass_terms(q: &[Rational], j: i64, lead: &Rational, terms: &mut Vec<PlanTerm>) {
    for (k, qk) in q.iter().enumerate() {
        let idx = j - k as i64;
        if qk.is_zero() || idx < 0 {
            continue;
        }
        terms.push(PlanTerm {
            weight: Rational::from(qk / lead),
            lambda1: true,
            lambda2: false,
            index: idx as usize,
        });
    }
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

    /// The models of the solution C = (0, 1, 0, 0) to order n in `ring`.
    fn models_of_the_slope_solution(ode: &OdeCoefficients, ring: &TaylorModelRing, n: usize) -> Vec<TaylorModel> {
        let (one, zero) = (Rational::from(1), Rational::new());
        let mut models = vec![vec![
            ring.constant(&zero),
            ring.constant(&one),
            ring.constant(&zero),
            ring.constant(&zero),
        ]];
        extend_taylor_models(ode, ring, &mut models, n);
        models.pop().unwrap()
    }

    /// Each model at u encloses `exact(m)`.
    fn assert_encloses(models: &[TaylorModel], u: &Rational, exact: impl Fn(usize) -> Rational) {
        for (m, model) in models.iter().enumerate() {
            let mut p = Rational::new();
            for c in model.coeffs().iter().rev() {
                p = p * u + c.to_rational().unwrap();
            }
            let gap = Rational::from(&exact(m) - &p).abs();
            assert!(gap <= model.remainder().to_rational().unwrap(), "C_{m} off by {gap}");
        }
    }

    #[test]
    fn folded_lambda2_terms_keep_the_exact_series() {
        // the cone under thrust: stiffness, a2, a1 and mass terms share indices
        let beam = Beam::preset(Taper::Cone, Rational::from((1, 3))).unwrap();
        let ode = beam.ode(ThrustModel::Eq17);
        let l2 = Rational::from((5, 7));
        let mut plan = Vec::new();
        recurrence_plan(&ode, 12, true, &mut plan);
        let before = plan.len();
        let mut folded = Vec::new();
        recurrence_plan(&ode, 12, true, &mut folded);
        fold_fixed_terms(&mut folded, None, Some(&l2));
        assert!(folded.len() < before && folded.iter().all(|t| !t.lambda2));
        // each index's folded weight is the exact sum of its plain and λ2 terms
        for f in folded.iter().filter(|f| !f.lambda1) {
            let mut want = Rational::new();
            for t in plan.iter().filter(|t| !t.lambda1 && t.index == f.index) {
                want += if t.lambda2 {
                    Rational::from(&t.weight * &l2)
                } else {
                    t.weight.clone()
                };
            }
            assert_eq!(f.weight, want);
        }
        // and the models built with folding enclose the exact series
        let n = 30;
        let (one, zero) = (Rational::from(1), Rational::new());
        let exact = taylor_coefficients(
            &ode,
            &Univariate {
                lambda2: l2.clone(),
                lambda1_degree: None,
            },
            [&zero, &one, &zero, &zero],
            n,
        );
        let scale = Rational::from(64);
        let ring = TaylorModelRing::new(96, 12, scale.clone(), l2.clone());
        let models = models_of_the_slope_solution(&ode, &ring, n);
        let u = Rational::from((1, 2));
        assert_encloses(&models, &u, |m| exact[m].eval(&Rational::from(&scale * &u)));
    }

    #[test]
    fn folded_lambda1_terms_in_a_ring_in_lambda2_keep_the_exact_series() {
        let beam = Beam::preset(Taper::Cone, Rational::from((1, 3))).unwrap();
        let ode = beam.ode(ThrustModel::Eq17);
        let x = Rational::from((-7, 2));
        let mut plan = Vec::new();
        recurrence_plan(&ode, 12, true, &mut plan);
        let before = plan.len();
        fold_fixed_terms(&mut plan, Some(&x), None);
        assert!(plan.len() < before && plan.iter().all(|t| !t.lambda1));
        // D's series at λ1 = x along λ2 = c + w u, against the exact series at u = 1/2
        let (c, w) = (Rational::from(2), Rational::from((1, 2)));
        let n = 30;
        let (one, zero) = (Rational::from(1), Rational::new());
        let ring = TaylorModelRing::in_lambda2(96, 16, x.clone(), c.clone(), w.clone());
        let models = models_of_the_slope_solution(&ode, &ring, n);
        let u = Rational::from((1, 2));
        let exact = taylor_coefficients(
            &ode,
            &Univariate {
                lambda2: Rational::from(&c + &Rational::from(&w * &u)),
                lambda1_degree: None,
            },
            [&zero, &one, &zero, &zero],
            n,
        );
        assert_encloses(&models, &u, |m| exact[m].eval(&x));
    }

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
