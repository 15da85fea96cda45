//! A proof that an integer polynomial has no root in [0, e] by Descartes'
//! rule of signs on subintervals: on (0, 1) the roots of q are those of
//! (1 + x)^d q(1/(1 + x)) on (0, ∞), whose count is at most, and of the same
//! parity as, the number of sign variations of its coefficients; no variation
//! means no root.  Cheaper than a Sturm chain when the interval is far from
//! the roots (the negative half-line of a frequency determinant).

use super::Dyadic;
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
    // q(x) = 2^{k d} p(m x / 2^k) for e = m 2^-k, or p(m 2^k x) for k ≥ 0
    let m = &e.mantissa;
    let mut q = Vec::with_capacity(d + 1);
    let mut mpow = Integer::from(1);
    for (i, c) in p[..=d].iter().enumerate() {
        let mut t = Integer::from(c * &mpow);
        if e.exponent < 0 {
            t <<= (-e.exponent) as u32 * (d - i) as u32;
        } else {
            t <<= e.exponent as u32 * i as u32;
        }
        q.push(t);
        mpow *= m;
    }
    let at_end: Integer = q.iter().sum();
    at_end != 0 && free_on_unit(&q, 0)
}
