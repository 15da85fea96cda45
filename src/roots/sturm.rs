//! Sturm sequences over Z (primitive pseudo-remainder sequence, signs kept).

use super::{Dyadic, IntervalPoly, sign_at};
use crate::poly::{
    SubresultantChain, zpoly_derivative, zpoly_divexact_primitive, zpoly_make_primitive, zvec_normalise,
};
use rug::Integer;

/// The Sturm sequence p_0 = p, p_1 = p', p_{i+1} = −rem(p_{i−1}, p_i), each
/// scaled by a positive constant to be primitive over Z (positive scaling does
/// not change sign variations).
///
/// ```
/// use amdm::roots::{SturmSequence, Dyadic};
/// use rug::Integer;
/// // x^2 − 2 has one positive root.
/// let s = SturmSequence::new(&[Integer::from(-2), Integer::new(), Integer::from(1)]);
/// assert_eq!(s.count_positive(), 1);
/// ```
#[derive(Clone, Debug)]
pub struct SturmSequence {
    polys: Vec<Vec<Integer>>,
    signs: Vec<i32>,
    enclosures: Vec<IntervalPoly>,
}

/// Working precision (bits) of the MPFR enclosures used to read off signs;
/// exact evaluation takes over whenever an enclosure straddles zero.
const STURM_PREC: u32 = 256;

/// The Sturm chain of `p` computed as the subresultant PRS of p and p'
/// ([`SubresultantChain`]): no content gcds, only exact divisions.
/// Returns the polynomials and, for each, the sign ε with
/// `S_i = ε_i · (positive constant) · R_i`, where S is the Sturm sequence
/// p, p', −rem(·,·), ….  The last entry is gcd(p, p') up to a constant.
fn chain(p: &[Integer]) -> (Vec<Vec<Integer>>, Vec<i32>) {
    let mut a = p.to_vec();
    zpoly_make_primitive(&mut a);
    let mut b = zpoly_derivative(&a);
    zvec_normalise(&mut b);
    let mut seq = vec![a.clone()];
    let mut signs = vec![1];
    if b.is_empty() {
        return (seq, signs);
    }
    seq.push(b.clone());
    signs.push(1);
    let mut chain = SubresultantChain::new(a, b);
    while chain.b().len() > 1 {
        // the next subresultant's sign relative to −rem: prem = lc(b)^(δ+1) ·
        // rem, divided by g·h^δ; rem(A, B) = ε_A · rem(S_{i−1}, S_i).
        let b = chain.b();
        let lb_sign = b[b.len() - 1].cmp0() as i32;
        let sign_g = chain.g().cmp0() as i32;
        let sign_h = chain.h().cmp0() as i32;
        let Some(delta) = chain.step() else {
            break;
        };
        let n = signs.len();
        let eps = -signs[n - 2] * lb_sign.pow(delta + 1) * sign_g * sign_h.pow(delta);
        seq.push(chain.b().to_vec());
        signs.push(eps);
    }
    (seq, signs)
}

/// Square-free part of an integer polynomial, primitive with positive leading
/// coefficient: `p / gcd(p, p')`.
///
/// ```
/// use amdm::roots::square_free_part;
/// use rug::Integer;
/// // (x − 1)^2 (x + 2) = x^3 − 3x + 2  →  (x − 1)(x + 2) = x^2 + x − 2
/// let p: Vec<Integer> = [2, -3, 0, 1].iter().map(|&c| Integer::from(c)).collect();
/// let s: Vec<Integer> = [-2, 1, 1].iter().map(|&c| Integer::from(c)).collect();
/// assert_eq!(square_free_part(&p), s);
/// ```
pub fn square_free_part(p: &[Integer]) -> Vec<Integer> {
    let (seq, _) = chain(p);
    square_free_from_chain(&seq)
}

fn square_free_from_chain(seq: &[Vec<Integer>]) -> Vec<Integer> {
    let g = seq.last().expect("non-empty chain");
    if g.len() <= 1 {
        seq[0].clone()
    } else {
        zpoly_divexact_primitive(&seq[0], g)
    }
}

impl SturmSequence {
    /// The Sturm sequence of the square-free part of `p` (a non-zero integer
    /// polynomial).
    pub fn new(p: &[Integer]) -> Self {
        let (mut seq, mut signs) = chain(p);
        if seq.last().is_some_and(|g| g.len() > 1) {
            let sf = square_free_from_chain(&seq);
            (seq, signs) = chain(&sf);
        }
        let enclosures = seq.iter().map(|q| IntervalPoly::new(q, STURM_PREC)).collect();
        SturmSequence {
            polys: seq,
            signs,
            enclosures,
        }
    }

    /// The square-free polynomial the sequence starts with.
    pub fn polynomial(&self) -> &[Integer] {
        &self.polys[0]
    }

    /// Number of polynomials in the chain.
    pub fn len(&self) -> usize {
        self.polys.len()
    }

    /// Always false: the chain holds at least p.
    pub fn is_empty(&self) -> bool {
        self.polys.is_empty()
    }

    /// Proved sign of the i-th chain polynomial at `x ≥ 0`.
    pub fn sign_at(&self, i: usize, x: &Dyadic) -> i32 {
        self.signs[i] * sign_at(&self.polys[i], &self.enclosures[i], x)
    }

    /// Number of sign variations of the chain at `x ≥ 0` (zeros skipped).
    pub fn variations_at(&self, x: &Dyadic) -> usize {
        let mut last = 0;
        let mut v = 0;
        for i in 0..self.polys.len() {
            let s = self.sign_at(i, x);
            if s != 0 {
                if last != 0 && s != last {
                    v += 1;
                }
                last = s;
            }
        }
        v
    }

    /// Variations at +∞: signs of the leading coefficients.
    fn variations_at_infinity(&self) -> usize {
        let signs: Vec<i32> = self
            .polys
            .iter()
            .zip(&self.signs)
            .map(|(q, e)| e * q.last().map_or(0, |c| c.cmp0() as i32))
            .collect();
        count_variations(&signs)
    }

    /// Number of distinct roots in (0, ∞).
    pub fn count_positive(&self) -> usize {
        self.variations_at(&Dyadic::zero()) - self.variations_at_infinity()
    }
}

fn count_variations(signs: &[i32]) -> usize {
    let nz: Vec<i32> = signs.iter().copied().filter(|&s| s != 0).collect();
    nz.windows(2).filter(|w| w[0] != w[1]).count()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn z(v: &[i64]) -> Vec<Integer> {
        v.iter().map(|&c| Integer::from(c)).collect()
    }

    #[test]
    fn counts_roots_of_a_product() {
        // (x-1)(x-2)(x-3)(x+1) = x^4 - 5x^3 + 5x^2 + 5x - 6
        let s = SturmSequence::new(&z(&[-6, 5, 5, -5, 1]));
        assert_eq!(s.count_positive(), 3);
        let d = |m: i64, e: i32| Dyadic {
            mantissa: Integer::from(m),
            exponent: e,
        };
        assert_eq!(s.variations_at(&d(0, 0)) - s.variations_at(&d(5, -1)), 2); // (0, 2.5]
    }

    #[test]
    fn repeated_roots_counted_once() {
        // (x-1)^2 (x-4)
        let s = SturmSequence::new(&z(&[-4, 9, -6, 1]));
        assert_eq!(s.count_positive(), 2);
    }
}
