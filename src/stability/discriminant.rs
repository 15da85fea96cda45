//! The thrust determinant D_{n,c,d}(λ1, λ2) and its discriminant in λ2.
//!
//! Two eigenvalues λ1 coalesce at the thrust λ2 where D and ∂D/∂λ1 vanish
//! together, i.e. at a root of
//!
//! ```text
//! Δ(λ2) = disc_λ1 D(·, λ2) = (−1)^{c(c−1)/2} Res_λ1(D, ∂D/∂λ1) / a_c(λ2)
//! ```
//!
//! (a_c the leading λ1-coefficient).  Δ is computed exactly by evaluation and
//! interpolation: at an integer λ2 = x the specialised polynomial has integer
//! coefficients and its discriminant is an exact integer
//! ([`super::resultant::discriminant`]); Δ has degree at most
//! (2c − 1)·d − deg a_c, so that many + 1 values at points where a_c does not
//! vanish (so the λ1-degree does not drop and specialisation commutes with the
//! Sylvester determinant) fix it exactly, by Newton's divided differences over Q.
//! This avoids a subresultant chain over Q\[λ2\], whose intermediate coefficients
//! are rational functions of much higher degree (docs/method.md §6).

use super::resultant::discriminant;
use crate::boundary::{Problem, determinant_in};
use crate::poly::{QPoly, zpoly_eval_integer, zpoly_make_primitive, zvec_content, zvec_divexact, zvec_normalise};
use crate::series::TruncatedBivariate;
use rug::{Integer, Rational};

/// The exact, reduced thrust determinant: D_n(λ1, λ2) modulo λ1^(c+1) and
/// λ2^(d+1), with the common factor λ1^k (rigid-body modes) and the rational
/// content divided out.  `coeffs[i][j]` is the integer coefficient of λ1^i λ2^j.
#[derive(Clone, Debug)]
pub struct ThrustDeterminant {
    /// Truncation order n of the series.
    pub terms: usize,
    /// λ1-degree c kept (before removing λ1^k).
    pub lambda1_degree: usize,
    /// λ2-degree d kept.
    pub lambda2_degree: usize,
    /// The power k of λ1 common to every λ2-coefficient, divided out.
    pub lambda1_power: usize,
    /// Integer coefficients by λ1 power, then λ2 power; primitive.
    pub coeffs: Vec<Vec<Integer>>,
    /// The weighted-degree bound 4i + 3j ≤ W applied, if any
    /// ([`ThrustDeterminant::truncate_weight`]).
    pub weight: Option<usize>,
}

impl ThrustDeterminant {
    /// Compute D_{n,c,d} exactly.
    ///
    /// ```
    /// use amdm::boundary::{EndCondition, Problem};
    /// use amdm::model::{Beam, Taper, ThrustModel};
    /// use amdm::stability::discriminant::ThrustDeterminant;
    /// use rug::Rational;
    /// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
    /// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
    /// let d = ThrustDeterminant::new(&p, 40, 6, 8);
    /// assert_eq!(d.lambda1_power, 2); // free-free: both rigid-body modes stay at λ1 = 0
    /// ```
    pub fn new(problem: &Problem, n: usize, lambda1_degree: usize, lambda2_degree: usize) -> Self {
        let ring = TruncatedBivariate {
            lambda1_degree,
            lambda2_degree,
        };
        let bi = determinant_in(problem, &ring, n);
        let k = bi
            .by_lambda2
            .iter()
            .filter(|p| !p.is_zero())
            .map(QPoly::zero_root_multiplicity)
            .min()
            .unwrap_or(0);
        // common denominator of all λ2-coefficients, then integer numerators
        let mut den = Integer::from(1);
        for p in &bi.by_lambda2 {
            den.lcm_mut(p.denominator());
        }
        let width = bi.by_lambda2.iter().map(|p| p.numerators().len()).max().unwrap_or(0);
        let mut coeffs = vec![vec![Integer::new(); bi.by_lambda2.len()]; width.saturating_sub(k)];
        for (j, p) in bi.by_lambda2.iter().enumerate() {
            let f = Integer::from(&den / p.denominator());
            for (i, c) in p.numerators().iter().enumerate().skip(k) {
                coeffs[i - k][j] = Integer::from(c * &f);
            }
        }
        let mut flat: Vec<Integer> = coeffs.iter().flatten().cloned().collect();
        let mut g = zvec_content(&flat);
        if g.is_zero() {
            g = Integer::from(1);
        }
        flat.clear();
        for row in coeffs.iter_mut() {
            zvec_divexact(row, &g);
            zvec_normalise(row);
        }
        while coeffs.last().is_some_and(|r| r.is_empty()) {
            coeffs.pop();
        }
        ThrustDeterminant {
            terms: n,
            lambda1_degree,
            lambda2_degree,
            lambda1_power: k,
            coeffs,
            weight: None,
        }
    }

    /// Drop every term λ1^i λ2^j (i counted before removing λ1^k) with weighted
    /// degree 4(i + k) + 3j above `weight`.  Each λ1 raises the series index m
    /// by 4 and each λ2 by at least 3 in Eq. (M3) (N(0) = 0), so these terms
    /// are the ones the η-truncation reaches last; keeping the support under a
    /// line of slope −4/3 instead of a box roughly halves the degree of Δ.
    pub fn truncate_weight(&mut self, weight: usize) {
        let k = self.lambda1_power;
        for (i, row) in self.coeffs.iter_mut().enumerate() {
            let wi = 4 * (i + k);
            let keep = if wi > weight { 0 } else { (weight - wi) / 3 + 1 };
            row.truncate(keep);
            zvec_normalise(row);
        }
        while self.coeffs.last().is_some_and(|r| r.is_empty()) {
            self.coeffs.pop();
        }
        self.weight = Some(weight);
    }

    /// Degree in λ1 after removing λ1^k.
    pub fn degree_lambda1(&self) -> usize {
        self.coeffs.len().saturating_sub(1)
    }

    /// Largest λ2-degree of any coefficient.
    pub fn degree_lambda2(&self) -> usize {
        self.coeffs.iter().map(|r| r.len().saturating_sub(1)).max().unwrap_or(0)
    }

    /// The polynomial in λ1 at a rational λ2 = p/q, scaled by q^d > 0 so that its
    /// coefficients are integers.  A positive factor moves no root and keeps
    /// the sign of the discriminant (disc(s·P) = s^{2c−2} disc P).
    pub fn at_lambda2(&self, lambda2: &Rational) -> Vec<Integer> {
        let d = self.degree_lambda2();
        let (p, q) = (lambda2.numer(), lambda2.denom());
        // powers q^0 … q^d, shared by every row
        let mut qpow = Vec::with_capacity(d + 1);
        let mut t = Integer::from(1);
        for _ in 0..=d {
            qpow.push(t.clone());
            t *= q;
        }
        let mut out: Vec<Integer> = self
            .coeffs
            .iter()
            .map(|row| {
                // Σ_j c_j p^j q^(d−j)
                let mut s = Integer::new();
                let mut ppow = Integer::from(1);
                for (j, c) in row.iter().enumerate() {
                    if !c.is_zero() {
                        s += Integer::from(c * &ppow) * &qpow[d - j];
                    }
                    ppow *= p;
                }
                s
            })
            .collect();
        zvec_normalise(&mut out);
        out
    }

    /// The exact discriminant Δ(λ2) = disc_λ1 D_{n,c,d}(·, λ2) as an integer
    /// polynomial in λ2 (primitive, positive leading coefficient).
    pub fn discriminant_in_lambda2(&self) -> Vec<Integer> {
        let c = self.degree_lambda1();
        if c < 2 {
            return vec![Integer::from(1)];
        }
        let lead = &self.coeffs[c];
        let d = self.degree_lambda2();
        // Each term of Res(P, P') is a product of 2c − 1 coefficients a_{k_i}
        // with Σ k_i = c² (the resultant is isobaric), so under 4i + 3j ≤ W
        // (i = k_i + power removed) its λ2-degree is at most
        // Σ (W − 4(k_i + k))/3 = ((2c − 1)(W − 4k) − 4c²)/3.
        let mut res_bound = (2 * c - 1) * d;
        if let Some(w) = self.weight {
            let wk = w as i64 - 4 * self.lambda1_power as i64;
            let b = ((2 * c as i64 - 1) * wk - 4 * (c * c) as i64).max(0) / 3;
            res_bound = res_bound.min(b as usize);
        }
        let bound = res_bound.saturating_sub(lead.len() - 1);
        // nodes: the integers 0, 1, 2, … where a_c does not vanish
        let mut xs: Vec<Integer> = Vec::with_capacity(bound + 1);
        let mut ys: Vec<Rational> = Vec::with_capacity(bound + 1);
        let mut x = Integer::new();
        while xs.len() <= bound {
            let xr = Rational::from(&x);
            let lead_at = zpoly_eval_integer(lead, &x);
            if !lead_at.is_zero() {
                let p = self.at_lambda2(&xr);
                ys.push(Rational::from(discriminant(&p)));
                xs.push(x.clone());
            }
            x += 1;
        }
        let mut poly = newton_interpolate(&xs, ys);
        zpoly_make_primitive(&mut poly);
        poly
    }
}

/// The interpolating polynomial through (x_i, y_i), exactly, by Newton's
/// divided differences; returned as integer numerators (scaled by a positive
/// common denominator, which does not move roots or signs).
fn newton_interpolate(xs: &[Integer], mut ys: Vec<Rational>) -> Vec<Integer> {
    let n = xs.len();
    for j in 1..n {
        for i in (j..n).rev() {
            let num = Rational::from(&ys[i] - &ys[i - 1]);
            let den = Integer::from(&xs[i] - &xs[i - j]);
            ys[i] = num / den;
        }
    }
    // Horner on the Newton form: p = y0 + (x − x0)(y1 + (x − x1)(…))
    let mut p: Vec<Rational> = vec![ys[n - 1].clone()];
    for i in (0..n - 1).rev() {
        // p ← p·(x − x_i) + y_i
        let mut next = vec![Rational::new(); p.len() + 1];
        for (k, c) in p.iter().enumerate() {
            next[k + 1] += c;
            next[k] -= Rational::from(c * &xs[i]);
        }
        next[0] += &ys[i];
        p = next;
    }
    let q = QPoly::from_rationals(&p);
    let (_, prim) = q.content_and_primitive();
    prim
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolation_recovers_a_polynomial() {
        // y = 2x³ − x + 5 at 0..=4 (degree bound 4)
        let xs: Vec<Integer> = (0..5).map(Integer::from).collect();
        let ys: Vec<Rational> = (0..5i64).map(|x| Rational::from(2 * x * x * x - x + 5)).collect();
        let p = newton_interpolate(&xs, ys);
        let want: Vec<Integer> = [5, -1, 0, 2].iter().map(|&c| Integer::from(c)).collect();
        assert_eq!(p, want);
    }

    #[test]
    fn discriminant_of_a_known_bivariate() {
        // P = λ1² − λ2 λ1 + 1: disc = λ2² − 4 (roots meet at λ2 = ±2)
        let t = ThrustDeterminant {
            terms: 0,
            lambda1_degree: 2,
            lambda2_degree: 1,
            lambda1_power: 0,
            coeffs: vec![
                vec![Integer::from(1)],
                vec![Integer::new(), Integer::from(-1)],
                vec![Integer::from(1)],
            ],
            weight: None,
        };
        let want: Vec<Integer> = [-4, 0, 1].iter().map(|&c| Integer::from(c)).collect();
        assert_eq!(t.discriminant_in_lambda2(), want);
        assert_eq!(
            t.at_lambda2(&Rational::from((1, 2))),
            vec![Integer::from(2), Integer::from(-1), Integer::from(2)]
        );
    }
}
