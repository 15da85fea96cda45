//! A proof that an integer polynomial has no root in [0, e] by Descartes'
//! rule of signs on subintervals: on (0, 1) the roots of q are those of
//! (1 + x)^d q(1/(1 + x)) on (0, ∞), whose count is at most, and of the same
//! parity as, the number of sign variations of its coefficients; no variation
//! means no root.  Cheaper than a Sturm chain when the interval is far from
//! the roots (the negative half-line of a frequency determinant).

use super::{Dyadic, IsolatingInterval};
use rug::Integer;

/// Levels of halving tried before giving up.
const MAX_DEPTH: u32 = 5;

fn variations(v: &[Integer]) -> usize {
    let mut last = 0;
    let mut count = 0;
    for c in v {
        let s = c.cmp0() as i32;
        if s != 0 {
            if last != 0 && s != last {
                count += 1;
            }
            last = s;
        }
    }
    count
}

/// In place q(x) → q(x + 1).
fn shift_by_one(v: &mut [Integer]) {
    let d = v.len();
    for i in 0..d {
        for j in (i..d - 1).rev() {
            let (lo, hi) = v.split_at_mut(j + 1);
            lo[j] += &hi[0];
        }
    }
}

/// No root of q in (0, 1): the variations of (1 + x)^d q(1/(1 + x)).
fn no_root_inside(q: &[Integer]) -> bool {
    let mut r: Vec<Integer> = q.iter().rev().cloned().collect();
    shift_by_one(&mut r);
    variations(&r) == 0
}

fn free_on_unit(q: &[Integer], depth: u32) -> bool {
    // the endpoints are checked by the caller
    if no_root_inside(q) {
        return true;
    }
    if depth >= MAX_DEPTH {
        return false;
    }
    // q_L(x) = 2^d q(x/2) on the left half, q_R(x) = q_L(x + 1) on the right
    let d = q.len() - 1;
    let left: Vec<Integer> = q
        .iter()
        .enumerate()
        .map(|(i, c)| Integer::from(c << (d - i) as u32))
        .collect();
    let mid: Integer = left.iter().sum();
    if mid == 0 {
        return false;
    }
    let mut right = left.clone();
    shift_by_one(&mut right);
    free_on_unit(&left, depth + 1) && free_on_unit(&right, depth + 1)
}

/// Whether `p` (coefficients from the constant term) is proved to have no
/// root in [0, e], e > 0 dyadic; `false` means only that the test did not
/// decide (a Sturm sequence then has to).
///
/// ```
/// use amdm::roots::{Dyadic, descartes_root_free};
/// use amdm::rug::Integer;
/// // (x − 3/4)(x + 2) = x² + 5x/4 − 3/2, times 4
/// let p = [Integer::from(-6), Integer::from(5), Integer::from(4)];
/// assert!(descartes_root_free(&p, &Dyadic { mantissa: Integer::from(1), exponent: -1 })); // [0, 1/2]
/// assert!(!descartes_root_free(&p, &Dyadic { mantissa: Integer::from(1), exponent: 0 })); // [0, 1]
/// ```
pub fn descartes_root_free(p: &[Integer], e: &Dyadic) -> bool {
    let d = match p.iter().rposition(|c| *c != 0) {
        Some(d) if d > 0 => d,
        Some(_) => return true,
        None => return false,
    };
    if e.mantissa <= 0 || p[0] == 0 {
        return false;
    }
    let q = on_unit(&p[..=d], e);
    let at_end: Integer = q.iter().sum();
    at_end != 0 && free_on_unit(&q, 0)
}

/// q(x) = 2^{k d} p(m x / 2^k) for e = m 2^-k, or p(m 2^k x) for k ≥ 0: the
/// roots of p in [0, e] are those of q in [0, 1] (a positive factor apart).
fn on_unit(p: &[Integer], e: &Dyadic) -> Vec<Integer> {
    let d = p.len() - 1;
    let m = &e.mantissa;
    let mut q = Vec::with_capacity(d + 1);
    let mut mpow = Integer::from(1);
    for (i, c) in p.iter().enumerate() {
        let mut t = Integer::from(c * &mpow);
        if e.exponent < 0 {
            t <<= (-e.exponent) as u32 * (d - i) as u32;
        } else {
            t <<= e.exponent as u32 * i as u32;
        }
        q.push(t);
        mpow *= m;
    }
    q
}

/// Levels of halving before [`isolate_by_descartes`] gives up (a root of
/// multiplicity above one, or two roots closer than 2^-48 of the range).
const MAX_ISOLATION_DEPTH: u32 = 48;

/// q → 2^d q(x/2) divided by the power of two its coefficients share: the
/// left half of the interval of q, on [0, 1] again.
fn left_half(q: &[Integer]) -> Vec<Integer> {
    let d = q.len() - 1;
    let mut l: Vec<Integer> = q
        .iter()
        .enumerate()
        .map(|(i, c)| Integer::from(c << (d - i) as u32))
        .collect();
    let shared = l
        .iter()
        .filter(|c| **c != 0)
        .filter_map(|c| c.find_one(0))
        .min()
        .unwrap_or(0);
    if shared > 0 {
        for c in &mut l {
            *c >>= shared;
        }
    }
    l
}

/// Every root of `p` in (0, e] (e > 0 dyadic, p(0) ≠ 0 and p(e) ≠ 0 checked
/// by the caller), each in an isolating interval, in increasing order, by
/// Descartes' rule on halvings of the range: an interval whose transform
/// (1 + x)^d q(1/(1 + x)) has no sign variation holds no root, one with a
/// single variation holds exactly one, and it is simple.  `None` when the
/// rule does not decide within `MAX_ISOLATION_DEPTH` (48) halvings or a
/// halving point is a root: a Sturm sequence then decides.  Much cheaper than
/// a Sturm chain at high degree (the chain's subresultants grow to degree ×
/// the coefficients' bits).
///
/// ```
/// use amdm::roots::{Dyadic, isolate_by_descartes};
/// use amdm::rug::Integer;
/// // (4x − 1)(4x − 3)(x + 1) = 16x³ − 13x + 3: roots 1/4 and 3/4 in (0, 1]
/// let p = [Integer::from(3), Integer::from(-13), Integer::new(), Integer::from(16)];
/// let roots = isolate_by_descartes(&p, &Dyadic::power_of_two(0)).unwrap();
/// assert_eq!(roots.len(), 2);
/// let (lo, hi) = (roots[0].lo.to_rational(), roots[0].hi.to_rational());
/// assert!(lo < 0.25 && 0.25 < hi && hi <= roots[1].lo.to_rational());
/// ```
pub fn isolate_by_descartes(p: &[Integer], e: &Dyadic) -> Option<Vec<IsolatingInterval>> {
    let d = p.iter().rposition(|c| *c != 0)?;
    if d == 0 {
        return Some(Vec::new());
    }
    if e.mantissa <= 0 || p[0] == 0 {
        return None;
    }
    // depth-first, left half first: (q on [0, 1] of the node, depth k, index c)
    // for the node [c/2^k, (c+1)/2^k] of [0, 1]
    let mut out = Vec::new();
    let mut stack = vec![(on_unit(&p[..=d], e), 0u32, Integer::new())];
    while let Some((q, k, c)) = stack.pop() {
        let mut r: Vec<Integer> = q.iter().rev().cloned().collect();
        shift_by_one(&mut r);
        match variations(&r) {
            0 => continue,
            1 => {
                // x ∈ (c/2^k, (c+1)/2^k) → u = e·x
                let at = |j: &Integer| Dyadic {
                    mantissa: Integer::from(j * &e.mantissa),
                    exponent: e.exponent - k as i32,
                };
                out.push(IsolatingInterval {
                    lo: at(&c),
                    hi: at(&Integer::from(&c + 1u32)),
                });
                continue;
            }
            _ => {}
        }
        if k >= MAX_ISOLATION_DEPTH {
            return None;
        }
        let left = left_half(&q);
        // q at the halving point is the sum of the left half's coefficients
        if left.iter().sum::<Integer>() == 0 {
            return None;
        }
        let mut right = left.clone();
        shift_by_one(&mut right);
        let c2 = Integer::from(&c << 1u32);
        stack.push((right, k + 1, Integer::from(&c2 + 1u32)));
        stack.push((left, k + 1, c2));
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::roots::{SturmSequence, isolate_roots_in};
    use rug::Rational;

    /// Π (d_i x − n_i) · (x² + x + 1)^2: the roots n_i/d_i and two double
    /// complex pairs, which Descartes' rule must see past.
    fn with_roots(roots: &[(i64, i64)]) -> Vec<Integer> {
        let mut p = vec![Integer::from(1)];
        let mut times = |f: &[Integer]| {
            let mut out = vec![Integer::new(); p.len() + f.len() - 1];
            for (i, a) in p.iter().enumerate() {
                for (j, b) in f.iter().enumerate() {
                    out[i + j] += Integer::from(a * b);
                }
            }
            p = out;
        };
        for &(n, d) in roots {
            times(&[Integer::from(-n), Integer::from(d)]);
        }
        let pair = [Integer::from(1), Integer::from(1), Integer::from(1)];
        times(&pair);
        times(&pair);
        p
    }

    #[test]
    fn descartes_isolates_the_roots_sturm_isolates() {
        let roots = [
            (1, 7),
            (2, 13),
            (1, 5),
            (3, 7),
            (5, 11),
            (17, 20),
            (99, 100),
            (1001, 1000),
        ];
        let p = with_roots(&roots);
        let end = Dyadic::power_of_two(0);
        let d = isolate_by_descartes(&p, &end).expect("simple roots are isolated");
        let s = isolate_roots_in(&SturmSequence::new(&p), &Dyadic::zero(), &end);
        // the seven roots in (0, 1], one per interval, in order; 1001/1000 is outside
        assert_eq!((d.len(), s.len()), (7, 7));
        let mut inside: Vec<Rational> = roots
            .iter()
            .map(|&(n, d)| Rational::from((n, d)))
            .filter(|r| *r <= 1)
            .collect();
        inside.sort();
        for (iso, r) in d.iter().zip(&inside) {
            assert!(iso.lo.to_rational() < *r && *r < iso.hi.to_rational(), "{r}");
        }
        assert!(d.windows(2).all(|w| w[0].hi.to_rational() <= w[1].lo.to_rational()));
    }

    #[test]
    fn a_double_root_is_left_to_sturm() {
        // (3x − 1)² (x² + x + 1)²: Descartes' rule never sees one variation
        let p = with_roots(&[(1, 3), (1, 3)]);
        assert!(isolate_by_descartes(&p, &Dyadic::power_of_two(0)).is_none());
        // a root at a halving point is left to Sturm too
        let p = with_roots(&[(1, 2), (1, 3)]);
        assert!(isolate_by_descartes(&p, &Dyadic::power_of_two(0)).is_none());
    }
}
