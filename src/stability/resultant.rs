//! Exact resultants and discriminants of integer polynomials in one variable.
//!
//! The resultant is computed along the subresultant pseudo-remainder sequence
//! of [`crate::poly::SubresultantChain`] (Collins 1967; Brown–Traub 1971), in the form of Cohen, *A Course in
//! Computational Algebraic Number Theory*, Algorithm 3.3.7: only exact
//! divisions, no gcds, so the coefficient size grows linearly along the chain.
//! The sign is kept exactly, because the critical-thrust search reads the sign
//! of the discriminant (docs/method.md §6).

use crate::poly::{SubresultantChain, zpoly_derivative, zvec_content, zvec_divexact, zvec_normalise};
use rug::ops::Pow;
use rug::{Complete, Integer};

fn degree(v: &[Integer]) -> usize {
    v.len() - 1
}

/// The resultant Res(a, b) of two integer polynomials (constant term first),
/// exactly, with its sign.  The zero polynomial gives 0.
///
/// ```
/// use amdm::stability::resultant::resultant;
/// use rug::Integer;
/// let z = |v: &[i64]| v.iter().map(|&c| Integer::from(c)).collect::<Vec<_>>();
/// // Res(x − 2, x − 5) = 2 − 5 = −3 (product of a's lc^deg b · b(roots of a))
/// assert_eq!(resultant(&z(&[-2, 1]), &z(&[-5, 1])), -3);
/// // Res(x² − 1, x − 1) = 0 (common root)
/// assert_eq!(resultant(&z(&[-1, 0, 1]), &z(&[-1, 1])), 0);
/// ```
pub fn resultant(a: &[Integer], b: &[Integer]) -> Integer {
    let mut a = a.to_vec();
    let mut b = b.to_vec();
    zvec_normalise(&mut a);
    zvec_normalise(&mut b);
    if a.is_empty() || b.is_empty() {
        return Integer::new();
    }
    // Cohen 3.3.7, step 1: remove contents (Res(ca, b) = c^deg b Res(a, b)).
    let ca = zvec_content(&a);
    let cb = zvec_content(&b);
    zvec_divexact(&mut a, &ca);
    zvec_divexact(&mut b, &cb);
    let t = (&ca).pow(degree(&b) as u32).complete() * (&cb).pow(degree(&a) as u32).complete();
    let mut s = 1i32;
    if degree(&a) < degree(&b) {
        // Res(a, b) = (−1)^{deg a · deg b} Res(b, a)
        if degree(&a) % 2 == 1 && degree(&b) % 2 == 1 {
            s = -1;
        }
        std::mem::swap(&mut a, &mut b);
    }
    if degree(&b) == 0 {
        // Res(a, c) = c^deg a for a constant c.
        return Integer::from(s) * t * b[0].clone().pow(degree(&a) as u32);
    }
    let mut chain = SubresultantChain::new(a, b);
    loop {
        // step 2: one pseudo-division of the subresultant chain.
        if degree(chain.a()) % 2 == 1 && degree(chain.b()) % 2 == 1 {
            s = -s;
        }
        if chain.step().is_none() {
            return Integer::new(); // a common factor: the resultant vanishes
        }
        // step 3
        if degree(chain.b()) == 0 {
            let da = degree(chain.a()) as u32;
            let lb = chain.b()[0].clone();
            let h = chain.h();
            // h ← h^{1−deg a} lc(b)^{deg a}
            let num = lb.pow(da);
            let res = if da == 0 {
                Integer::from(h * &num)
            } else {
                num.div_exact(&h.pow(da - 1).complete())
            };
            return Integer::from(s) * t * res;
        }
    }
}

/// The discriminant of an integer polynomial p of degree d ≥ 1 with leading
/// coefficient a_d: `disc(p) = (−1)^{d(d−1)/2} Res(p, p′) / a_d`.  It vanishes
/// exactly when p has a repeated root, and for a real square-free p its sign is
/// (−1)^s with s the number of pairs of complex-conjugate roots.
///
/// ```
/// use amdm::stability::resultant::discriminant;
/// use rug::Integer;
/// let z = |v: &[i64]| v.iter().map(|&c| Integer::from(c)).collect::<Vec<_>>();
/// // x² + bx + c: b² − 4c
/// assert_eq!(discriminant(&z(&[3, 5, 1])), 25 - 12);
/// assert_eq!(discriminant(&z(&[1, 0, 1])), -4); // one complex pair
/// ```
pub fn discriminant(p: &[Integer]) -> Integer {
    let mut p = p.to_vec();
    zvec_normalise(&mut p);
    assert!(p.len() >= 2, "the discriminant needs degree ≥ 1");
    let d = degree(&p);
    let r = resultant(&p, &zpoly_derivative(&p));
    let q = r.div_exact(&p[d]);
    if (d * (d - 1) / 2) % 2 == 1 { -q } else { q }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rug::Rational;

    fn z(v: &[i64]) -> Vec<Integer> {
        v.iter().map(|&c| Integer::from(c)).collect()
    }

    /// The Sylvester determinant, by fraction-free Gaussian elimination over Q.
    fn sylvester(a: &[Integer], b: &[Integer]) -> Integer {
        let (m, n) = (a.len() - 1, b.len() - 1);
        let size = m + n;
        let mut rows: Vec<Vec<Rational>> = Vec::new();
        for i in 0..n {
            let mut r = vec![Rational::new(); size];
            for (k, c) in a.iter().rev().enumerate() {
                r[i + k] = Rational::from(c);
            }
            rows.push(r);
        }
        for i in 0..m {
            let mut r = vec![Rational::new(); size];
            for (k, c) in b.iter().rev().enumerate() {
                r[i + k] = Rational::from(c);
            }
            rows.push(r);
        }
        let mut det = Rational::from(1);
        for col in 0..size {
            let Some(p) = (col..size).find(|&r| !rows[r][col].is_zero()) else {
                return Integer::new();
            };
            if p != col {
                rows.swap(p, col);
                det = -det;
            }
            let piv = rows[col][col].clone();
            det *= &piv;
            let pivot_row = rows[col].clone();
            for row in rows.iter_mut().skip(col + 1) {
                let f = Rational::from(&row[col] / &piv);
                for (x, p) in row.iter_mut().zip(&pivot_row).skip(col) {
                    *x -= Rational::from(&f * p);
                }
            }
        }
        det.numer().clone()
    }

    #[test]
    fn agrees_with_sylvester_determinant() {
        let cases: &[(&[i64], &[i64])] = &[
            (&[1, 2, 3, 4], &[5, -1, 2]),
            (&[2, 0, 0, 0, 1], &[0, 3, 0, 7]),
            (&[-3, 1, 4, 1, 5, 9], &[2, 6, 5]),
            (&[6, 0, 4], &[9, 0, 0, 0, 0, 2]),
            (&[1, -1, 1, -1, 1, -1, 1], &[0, 1, 2, 3, 4, 5]),
            (&[4, 4, 1], &[2, 1]),
            (&[7, 3], &[2, 5, 1, 1]),
        ];
        for (a, b) in cases {
            let (a, b) = (z(a), z(b));
            assert_eq!(resultant(&a, &b), sylvester(&a, &b), "{a:?} {b:?}");
            assert_eq!(resultant(&b, &a), sylvester(&b, &a), "{b:?} {a:?}");
        }
    }

    #[test]
    fn discriminant_of_a_cubic() {
        // (x−1)(x−2)(x−4): Π (ri − rj)² = 1·9·4 = 36
        assert_eq!(discriminant(&z(&[-8, 14, -7, 1])), 36);
        // x³ + x: roots 0, ±i → one complex pair, negative: −4
        assert_eq!(discriminant(&z(&[0, 1, 0, 1])), -4);
    }
}
