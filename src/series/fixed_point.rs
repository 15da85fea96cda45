//! Fixed-point coefficient blocks: the kernel of the Taylor-model recurrence
//! at working precisions up to [`MAX_LIMBS`]·64 bits (docs/method.md §5.1).
//!
//! A block holds the coefficients a_0..a_c of one model as signed integers
//! with one exponent, a_k = ±m_k·2^exp with m_k < 2^(64L) and the largest m_k
//! using its top bit, L limbs each.  A sum Σ_i w_i·u^(s_i)·f_i of such blocks,
//! each weight w_i a signed L-limb integer times a power of two, is
//! accumulated exactly in 2L+1 limbs per coefficient and truncated once.  The
//! only errors are then the weights' (each aligned to the largest product by
//! a truncation whose size is returned) and one truncation per output
//! coefficient (returned as a bound), so the caller can add each to the
//! model's remainder.  MPFR would round every product and every sum; here one
//! product costs L² word multiplications and nothing is allocated per term.
//!
//! All bounds leave as 64-bit MPFR numbers rounded up.

use rug::float::Round;
use rug::integer::Order;
use rug::{Float, Integer};

/// The widest block: 16 limbs (1024 bits).  Wider products are cheaper in
/// MPFR, whose multiplication is GMP's (measured: 300 and 500 digits, whose
/// last local models have 18 and more limbs, were slower through the kernel;
/// near-sharp re-expansions at 526–803 bits were 1.5–2.3× faster).
pub const MAX_LIMBS: usize = 16;

/// The coefficients of one polynomial in fixed point: a_k = ±m_k·2^exp.
#[derive(Clone, Debug)]
pub struct Block {
    exp: i64,
    limbs: usize,
    /// m_k, `limbs` words each, least significant first.
    mag: Vec<u64>,
    neg: Vec<bool>,
}

/// A weight ±W·2^exp with W an L-limb magnitude whose top bit is set (or
/// zero).
#[derive(Clone, Debug)]
pub struct Scalar {
    exp: i64,
    mag: [u64; MAX_LIMBS],
    neg: bool,
    zero: bool,
}

/// The limbs needed for `prec` bits, when a block serves that precision.
pub fn limbs_for(prec: u32) -> Option<usize> {
    let l = (prec as usize).div_ceil(64).max(1);
    (l <= MAX_LIMBS).then_some(l)
}

fn bit_length(v: &[u64]) -> usize {
    v.iter()
        .rposition(|&w| w != 0)
        .map_or(0, |i| 64 * i + 64 - v[i].leading_zeros() as usize)
}

/// dst = src·2^-s truncated toward zero (s ≥ 0), or src·2^(-s) for s < 0
/// (a left shift, exact when dst is wide enough); dst is overwritten.
fn shift_into(src: &[u64], s: i64, dst: &mut [u64]) {
    for (i, d) in dst.iter_mut().enumerate() {
        // bit position in src of bit 64·i of dst
        let from = 64 * i as i64 + s;
        let word = |j: i64| -> u64 { usize::try_from(j).ok().and_then(|j| src.get(j)).copied().unwrap_or(0) };
        let (q, r) = (from.div_euclid(64), from.rem_euclid(64) as u32);
        *d = if r == 0 {
            word(q)
        } else {
            (word(q) >> r) | (word(q + 1) << (64 - r))
        };
    }
}

/// Whether any bit of src below bit s (s ≥ 0) is set: what a right shift
/// by s drops.
fn drops_bits(src: &[u64], s: i64) -> bool {
    if s <= 0 {
        return false;
    }
    let full = (s / 64) as usize;
    let rest = (s % 64) as u32;
    src.iter().take(full).any(|&w| w != 0) || (rest > 0 && src.get(full).is_some_and(|w| w & ((1u64 << rest) - 1) != 0))
}

/// acc += a·b (`subtract`: acc −= a·b) in two's complement over A limbs,
/// row by row, with L and A known at compile time so the loops unroll.
#[inline(always)]
fn mul_acc<const L: usize, const A: usize>(acc: &mut [u64; A], a: &[u64; L], b: &[u64; L], subtract: bool) {
    for i in 0..L {
        let x = u128::from(a[i]);
        if x == 0 {
            continue;
        }
        let mut carry = 0u64;
        for j in 0..L {
            let p = x * u128::from(b[j]) + u128::from(carry);
            let (lo, hi) = (p as u64, (p >> 64) as u64);
            if subtract {
                let (d, o) = acc[i + j].overflowing_sub(lo);
                acc[i + j] = d;
                carry = hi + u64::from(o);
            } else {
                let (d, o) = acc[i + j].overflowing_add(lo);
                acc[i + j] = d;
                carry = hi + u64::from(o);
            }
        }
        // ripple the carry (borrow) up; it stops within the room of A limbs
        let mut k = i + L;
        while carry != 0 && k < A {
            let (d, o) = if subtract {
                acc[k].overflowing_sub(carry)
            } else {
                acc[k].overflowing_add(carry)
            };
            acc[k] = d;
            carry = u64::from(o);
            k += 1;
        }
    }
}

/// 2^e as a 64-bit float, `None` outside MPFR's exponent range (never a
/// 0 or an ∞ standing for it).
pub fn power_of_two(e: i64) -> Option<Float> {
    let e = i32::try_from(e).ok()?;
    let mut f = Float::with_val(64, 1);
    f <<= e;
    f.is_finite().then_some(f).filter(|f| !f.is_zero())
}

/// An upper bound of m·2^e for a magnitude m (limbs, least significant
/// first): its top 64 bits, plus one unit when a bit below them is set.
fn bound_of_limbs(m: &[u64], e: i64) -> Option<Float> {
    let bits = bit_length(m) as i64;
    if bits == 0 {
        return Some(Float::new(64));
    }
    let s = (bits - 64).max(0);
    let mut top = [0u64; 1];
    shift_into(m, s, &mut top);
    let mut f = Float::with_val(64, top[0]);
    if drops_bits(m, s) {
        // 2^64 when top is all ones: exact in 64 bits
        f += 1u32;
    }
    f <<= i32::try_from(e + s).ok()?;
    f.is_finite().then_some(f)
}

impl Scalar {
    /// The exact value of `x` (whose precision is at most 64·limbs bits), or
    /// `None` when it is not finite or its exponent is out of range.
    pub fn from_float(x: &Float, limbs: usize) -> Option<Scalar> {
        let mut s = Scalar {
            exp: 0,
            mag: [0; MAX_LIMBS],
            neg: x.is_sign_negative(),
            zero: x.is_zero(),
        };
        if s.zero {
            return Some(s);
        }
        let (m, e) = x.to_integer_exp()?;
        let digits = m.as_abs().to_digits::<u64>(Order::Lsf);
        let bits = bit_length(&digits) as i64;
        // normalise: the top bit at 64·limbs − 1 (a left shift, exact)
        let up = 64 * limbs as i64 - bits;
        if up < 0 {
            return None;
        }
        shift_into(&digits, -up, &mut s.mag[..limbs]);
        s.exp = i64::from(e) - up;
        Some(s)
    }
}

/// What [`combine`] computed: the block of Σ w_i u^(s_i) f_i up to u^(keep−1)
/// and bounds of everything it left out.
pub struct Combined {
    /// The kept coefficients.
    pub block: Block,
    /// Σ over the kept coefficients of their truncation errors.
    pub rounding: Float,
    /// Σ |a_k| over the coefficients at u^keep and above (dropped).
    pub dropped: Float,
    /// Per term, e with |w_i − W_i'| < 2^e for the aligned weight W_i'
    /// actually multiplied (`None` when the alignment was exact).
    pub weight_errors: Vec<Option<i64>>,
}

impl Block {
    /// The number of coefficients.
    pub fn len(&self) -> usize {
        self.neg.len()
    }

    /// Limbs per coefficient.
    pub fn limbs(&self) -> usize {
        self.limbs
    }

    /// The coefficients `coeffs` at `limbs` limbs on their largest one's
    /// scale, and a bound of what truncating the smaller ones lost (the sum
    /// over coefficients of |a_k − a_k'|); `None` for a non-finite
    /// coefficient or an exponent out of range.
    pub fn from_floats(coeffs: &[Float], limbs: usize) -> Option<(Block, Float)> {
        let mut top: Option<i64> = None;
        for c in coeffs {
            if !c.is_finite() {
                return None;
            }
            if let Some(e) = c.get_exp() {
                top = Some(top.map_or(i64::from(e), |t| t.max(i64::from(e))));
            }
        }
        let exp = top.map_or(0, |t| t - 64 * limbs as i64);
        // the unit must stay within MPFR's exponents (`Block::to_floats`)
        power_of_two(exp)?;
        let mut block = Block {
            exp,
            limbs,
            mag: vec![0; coeffs.len() * limbs],
            neg: coeffs.iter().map(Float::is_sign_negative).collect(),
        };
        let mut lost = false;
        for (k, c) in coeffs.iter().enumerate() {
            if c.is_zero() {
                continue;
            }
            let (m, e) = c.to_integer_exp()?;
            let digits = m.as_abs().to_digits::<u64>(Order::Lsf);
            let s = block.exp - i64::from(e);
            lost |= drops_bits(&digits, s);
            shift_into(&digits, s, &mut block.mag[k * limbs..(k + 1) * limbs]);
        }
        let err = if lost {
            let mut b = power_of_two(block.exp)?;
            b *= coeffs.len() as u64;
            b
        } else {
            Float::new(64)
        };
        Some((block, err))
    }

    /// The coefficients as MPFR numbers of 64·limbs bits (exact).
    pub fn to_floats(&self) -> Vec<Float> {
        let prec = 64 * self.limbs as u32;
        (0..self.len())
            .map(|k| {
                let m = Integer::from_digits(&self.mag[k * self.limbs..(k + 1) * self.limbs], Order::Lsf);
                let mut f = Float::with_val(prec, m);
                if !f.is_zero() {
                    // the exponent was checked when the block was formed
                    f <<= i32::try_from(self.exp).unwrap_or(0);
                }
                if self.neg[k] { -f } else { f }
            })
            .collect()
    }

    /// An upper bound of Σ_k |a_k| (64 bits, rounded up).
    pub fn abs_sum_up(&self) -> Float {
        let mut sum = [0u64; MAX_LIMBS + 2];
        for m in self.mag.chunks(self.limbs) {
            // the coefficient's own limbs, then its carry rippled up only as
            // far as it goes (the sum of fewer than 2^64 coefficients fits in
            // limbs + 1 words, so a carry never leaves the array)
            let mut carry = 0u64;
            for (s, &x) in sum.iter_mut().zip(m) {
                let (a, c1) = s.overflowing_add(x);
                let (b, c2) = a.overflowing_add(carry);
                *s = b;
                carry = u64::from(c1 | c2);
            }
            for s in sum[m.len()..].iter_mut() {
                if carry == 0 {
                    break;
                }
                let (a, c) = s.overflowing_add(carry);
                *s = a;
                carry = u64::from(c);
            }
        }
        bound_of_limbs(&sum, self.exp).unwrap_or_else(|| Float::with_val(64, rug::float::Special::Infinity))
    }
}

/// Σ_i w_i·u^(s_i)·f_i for `terms` (weight, shift, block), all at `limbs`
/// limbs, keeping the coefficients of u^0..u^(keep−1) (module notes).
/// `None` when an exponent leaves the range the bounds can express.
pub fn combine(limbs: usize, terms: &[(&Scalar, usize, &Block)], keep: usize) -> Option<Combined> {
    // A = 2L + 1: the product of two L-limb magnitudes and 64 bits of room
    // for the sum of the terms
    match limbs {
        1 => combine_in::<1, 3>(terms, keep),
        2 => combine_in::<2, 5>(terms, keep),
        3 => combine_in::<3, 7>(terms, keep),
        4 => combine_in::<4, 9>(terms, keep),
        5 => combine_in::<5, 11>(terms, keep),
        6 => combine_in::<6, 13>(terms, keep),
        7 => combine_in::<7, 15>(terms, keep),
        8 => combine_in::<8, 17>(terms, keep),
        9 => combine_in::<9, 19>(terms, keep),
        10 => combine_in::<10, 21>(terms, keep),
        11 => combine_in::<11, 23>(terms, keep),
        12 => combine_in::<12, 25>(terms, keep),
        13 => combine_in::<13, 27>(terms, keep),
        14 => combine_in::<14, 29>(terms, keep),
        15 => combine_in::<15, 31>(terms, keep),
        16 => combine_in::<16, 33>(terms, keep),
        _ => None,
    }
}

/// [`combine`] at L limbs with accumulators of A = 2L + 1 limbs.
fn combine_in<const L: usize, const A: usize>(terms: &[(&Scalar, usize, &Block)], keep: usize) -> Option<Combined> {
    let limbs = L;
    // the unit of each product and the largest
    let unit = |w: &Scalar, f: &Block| w.exp + f.exp;
    let live = |w: &Scalar, f: &Block| !w.zero && f.mag.iter().any(|&x| x != 0);
    let acc_exp = terms
        .iter()
        .filter(|(w, _, f)| live(w, f))
        .map(|(w, _, f)| unit(w, f))
        .max();
    let len = terms.iter().map(|(_, s, f)| s + f.len()).max().unwrap_or(0);
    let mut weight_errors = vec![None; terms.len()];
    let Some(acc_exp) = acc_exp else {
        let block = Block {
            exp: 0,
            limbs,
            mag: vec![0; len.min(keep) * limbs],
            neg: vec![false; len.min(keep)],
        };
        let zero = Float::new(64);
        return Some(Combined {
            block,
            rounding: zero.clone(),
            dropped: zero,
            weight_errors,
        });
    };
    let mut acc = vec![[0u64; A]; len];
    for (t, &(w, shift, f)) in terms.iter().enumerate() {
        if !live(w, f) {
            continue;
        }
        // align the weight to the largest product: W' = W·2^-d (d ≥ 0)
        let d = acc_exp - unit(w, f);
        let mut aligned = [0u64; L];
        shift_into(&w.mag[..L], d, &mut aligned);
        if drops_bits(&w.mag[..L], d) {
            weight_errors[t] = Some(w.exp + d);
        }
        if aligned.iter().all(|&x| x == 0) {
            continue;
        }
        for ((m, &negative), a) in f.mag.chunks_exact(L).zip(&f.neg).zip(&mut acc[shift..]) {
            let m: &[u64; L] = m.try_into().ok()?;
            mul_acc(a, &aligned, m, w.neg != negative);
        }
    }
    // signs and magnitudes
    let mut neg = vec![false; len];
    for (k, a) in acc.iter_mut().enumerate() {
        if a[A - 1] >> 63 == 1 {
            neg[k] = true;
            let mut carry = 1u64;
            for w in a.iter_mut() {
                let (s, c) = (!*w).overflowing_add(carry);
                *w = s;
                carry = u64::from(c);
            }
        }
    }
    let kept = len.min(keep);
    let top = acc.iter().take(kept).map(|a| bit_length(a)).max().unwrap_or(0);
    // the largest kept coefficient's top bit at 64·limbs − 1
    let s = if top == 0 { 0 } else { top as i64 - 64 * limbs as i64 };
    let mut mag = vec![0u64; kept * limbs];
    let mut lost = false;
    for (k, a) in acc.iter().take(kept).enumerate() {
        lost |= drops_bits(a, s);
        shift_into(a, s, &mut mag[k * limbs..(k + 1) * limbs]);
    }
    let exp = acc_exp + s;
    let rounding = if lost {
        let mut b = power_of_two(exp)?;
        b *= kept as u64;
        b
    } else {
        Float::new(64)
    };
    let mut dropped = Float::new(64);
    for a in acc.iter().skip(kept) {
        use rug::ops::AddAssignRound;
        dropped.add_assign_round(&bound_of_limbs(a, acc_exp)?, Round::Up);
    }
    neg.truncate(kept);
    // a zero coefficient carries no sign
    for (k, n) in neg.iter_mut().enumerate() {
        *n &= mag[k * limbs..(k + 1) * limbs].iter().any(|&x| x != 0);
    }
    // the unit must stay within MPFR's exponents (`Block::to_floats`)
    power_of_two(exp)?;
    Some(Combined {
        block: Block { exp, limbs, mag, neg },
        rounding,
        dropped,
        weight_errors,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rug::Rational;

    fn exact(b: &Block) -> Vec<Rational> {
        b.to_floats().iter().map(|f| f.to_rational().unwrap()).collect()
    }

    #[test]
    fn a_combination_is_the_exact_sum_within_its_bounds() {
        for limbs in [1usize, 2, 3] {
            let prec = 64 * limbs as u32;
            let fl = |x: f64| Float::with_val(prec, x);
            let f = [fl(1.5), fl(-3.25e-7), fl(0.0), fl(7.0)];
            let g = [fl(-2.0), fl(1e10), fl(-5.5)];
            let (bf, ef) = Block::from_floats(&f, limbs).unwrap();
            let (bg, eg) = Block::from_floats(&g, limbs).unwrap();
            let w1 = Scalar::from_float(&(Float::with_val(prec, 1) / 3u32), limbs).unwrap();
            let w2 = Scalar::from_float(&fl(-1e-30), limbs).unwrap();
            let c = combine(limbs, &[(&w1, 0, &bf), (&w2, 1, &bg)], 3).unwrap();
            let fr = |v: &[Float]| v.iter().map(|x| x.to_rational().unwrap()).collect::<Vec<_>>();
            let (f, g) = (fr(&f), fr(&g));
            let (a, b) = (
                (Float::with_val(prec, 1) / 3u32).to_rational().unwrap(),
                fl(-1e-30).to_rational().unwrap(),
            );
            let mut want = vec![Rational::new(); 4];
            for (k, x) in f.iter().enumerate() {
                want[k] += Rational::from(&a * x);
            }
            for (k, x) in g.iter().enumerate() {
                want[k + 1] += Rational::from(&b * x);
            }
            let got = exact(&c.block);
            let mut err = Rational::new();
            for k in 0..3 {
                err += Rational::from(&want[k] - &got[k]).abs();
            }
            // what the bounds allow: truncations, aligned weights (times Σ|f|)
            let norm_f: Rational = f.iter().map(|x| x.clone().abs()).sum();
            let norm_g: Rational = g.iter().map(|x| x.clone().abs()).sum();
            let allowed = c.rounding.to_rational().unwrap()
                + c.weight_errors[0].map_or(Rational::new(), |e| Rational::from(1) << e as i32) * &norm_f
                + c.weight_errors[1].map_or(Rational::new(), |e| Rational::from(1) << e as i32) * &norm_g
                + ef.to_rational().unwrap()
                + eg.to_rational().unwrap();
            assert!(err <= allowed, "limbs {limbs}: {err} > {allowed}");
            assert!(Rational::from(&want[3]).abs() <= c.dropped.to_rational().unwrap());
            // and the result is as precise as its limbs: relative 2^-(64L−4)
            let scale: Rational = want.iter().take(3).map(|x| x.clone().abs()).sum();
            assert!(err <= scale >> (64 * limbs as u32 - 4));
        }
    }

    #[test]
    fn floats_convert_exactly_when_they_fit() {
        let v = [Float::with_val(128, 3), Float::with_val(128, -0.75), Float::new(128)];
        let (b, e) = Block::from_floats(&v, 2).unwrap();
        assert!(e.is_zero());
        assert_eq!(b.to_floats(), v.to_vec());
        assert_eq!(b.abs_sum_up(), 3.75);
    }
}
