//! Real roots of the exact frequency determinant: square-free part, Sturm
//! isolation (exact), and refinement in MPFR with controlled rounding; builds
//! on `poly` only.
//!
//! Every sign used here is proved: either an outward-rounded MPFR enclosure
//! excludes zero, or the sign is computed exactly over Q.  Points are dyadic
//! rationals, so they convert to MPFR without rounding.

mod interval;
mod sturm;

pub use interval::IntervalPoly;
pub use sturm::{SturmSequence, square_free_part};

use rug::float::Round;
use rug::{Float, Integer, Rational};

/// A dyadic point `mantissa · 2^exponent`, exact in both Q and MPFR.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Dyadic {
    pub mantissa: Integer,
    pub exponent: i32,
}

impl Dyadic {
    /// `2^k`.
    pub fn power_of_two(k: i32) -> Self {
        Dyadic {
            mantissa: Integer::from(1),
            exponent: k,
        }
    }

    /// Zero.
    pub fn zero() -> Self {
        Dyadic {
            mantissa: Integer::new(),
            exponent: 0,
        }
    }

    /// The exact rational value.
    pub fn to_rational(&self) -> Rational {
        let mut r = Rational::from(&self.mantissa);
        if self.exponent >= 0 {
            r <<= self.exponent as u32;
        } else {
            r >>= (-self.exponent) as u32;
        }
        r
    }

    /// The exact MPFR value (precision large enough to hold the mantissa).
    pub fn to_float(&self, min_prec: u32) -> Float {
        let prec = min_prec.max(self.mantissa.significant_bits() + 2);
        let mut f = Float::with_val(prec, &self.mantissa);
        f <<= self.exponent;
        f
    }

    /// The midpoint of `self` and `other`, exact.
    pub fn midpoint(&self, other: &Dyadic) -> Dyadic {
        let e = self.exponent.min(other.exponent);
        let a = Integer::from(&self.mantissa << (self.exponent - e) as u32);
        let b = Integer::from(&other.mantissa << (other.exponent - e) as u32);
        // (A + B)·2^e is the sum, so the midpoint is (A + B)·2^(e−1).
        let mut d = Dyadic {
            mantissa: a + b,
            exponent: e - 1,
        };
        d.reduce();
        d
    }

    fn reduce(&mut self) {
        if self.mantissa.is_zero() {
            self.exponent = 0;
            return;
        }
        let tz = self.mantissa.find_one(0).unwrap_or(0);
        if tz > 0 {
            self.mantissa >>= tz;
            self.exponent += tz as i32;
        }
    }
}

/// The sign of the integer polynomial `p` at a dyadic point `x ≥ 0`, proved:
/// by an MPFR enclosure when that decides it, otherwise exactly.
pub fn sign_at(p: &[Integer], enclosure: &IntervalPoly, x: &Dyadic) -> i32 {
    let xf = x.to_float(enclosure.prec());
    if xf.prec() <= enclosure.prec()
        && let Some(s) = enclosure.sign_at(&xf)
    {
        return s;
    }
    crate::poly::zpoly_sign_at(p, &x.to_rational())
}

/// An isolating interval `(lo, hi)` holding exactly one root of the square-free
/// determinant, with `lo`, `hi` not roots.
#[derive(Clone, Debug)]
pub struct IsolatingInterval {
    pub lo: Dyadic,
    pub hi: Dyadic,
}

/// The first `count` positive real roots (in increasing order) of the
/// square-free integer polynomial `p` with `p(0) ≠ 0`, isolated by its Sturm
/// sequence.  Returns fewer if `p` has fewer positive roots.
pub fn isolate_positive_roots(sturm: &SturmSequence, count: usize) -> Vec<IsolatingInterval> {
    let want = count.min(sturm.count_positive());
    if want == 0 {
        return Vec::new();
    }
    let zero = Dyadic::zero();
    let v0 = sturm.variations_at(&zero);
    // An upper end 2^k with at least `want` roots in (0, 2^k], found by doubling
    // (cheap: short dyadic points), then bisection.
    let mut k: i32 = -4;
    let mut hi = Dyadic::power_of_two(k);
    while sturm.sign_at(0, &hi) == 0 || v0 - sturm.variations_at(&hi) < want {
        k += 1;
        hi = Dyadic::power_of_two(k);
    }
    bisect_isolate(sturm, &zero, &hi, Some(want))
}

/// Depth-first bisection of (lo, hi] on Sturm counts, left half first, so the
/// intervals come out in increasing order; stops after `limit` roots.
fn bisect_isolate(sturm: &SturmSequence, lo: &Dyadic, hi: &Dyadic, limit: Option<usize>) -> Vec<IsolatingInterval> {
    let mut out = Vec::new();
    let mut stack = vec![(lo.clone(), sturm.variations_at(lo), hi.clone(), sturm.variations_at(hi))];
    while let Some((a, va, b, vb)) = stack.pop() {
        if limit.is_some_and(|l| out.len() >= l) {
            break;
        }
        match va.saturating_sub(vb) {
            0 => continue,
            1 => {
                out.push(IsolatingInterval { lo: a, hi: b });
                continue;
            }
            _ => {}
        }
        // never split at a root (finitely many, so this terminates).
        let mut m = a.midpoint(&b);
        while sturm.sign_at(0, &m) == 0 {
            m = m.midpoint(&b);
        }
        let vm = sturm.variations_at(&m);
        stack.push((m.clone(), vm, b, vb));
        stack.push((a, va, m, vm));
    }
    out
}

/// Every real root in (lo, hi] of the square-free polynomial of `sturm`, in
/// increasing order, each in an isolating interval; `lo` and `hi` must not be
/// roots (the caller checks the signs there).
///
/// ```
/// use amdm::roots::{isolate_roots_in, Dyadic, SturmSequence};
/// use rug::Integer;
/// // (4x − 1)(4x − 3) = 16x² − 16x + 3 has roots 1/4 and 3/4 in (0, 1].
/// let s = SturmSequence::new(&[Integer::from(3), Integer::from(-16), Integer::from(16)]);
/// let roots = isolate_roots_in(&s, &Dyadic::zero(), &Dyadic::power_of_two(0));
/// assert_eq!(roots.len(), 2);
/// ```
pub fn isolate_roots_in(sturm: &SturmSequence, lo: &Dyadic, hi: &Dyadic) -> Vec<IsolatingInterval> {
    bisect_isolate(sturm, lo, hi, None)
}

/// An outward-rounded enclosure `[lo, hi]` of one real root.
#[derive(Clone, Debug)]
pub struct RootEnclosure {
    pub lo: Float,
    pub hi: Float,
}

/// Bisect an isolating interval of the square-free `p` until its width is at
/// most `2^-rel_bits` times its lower end (or `2^-rel_bits` absolutely when the
/// root is near 0), deciding each sign by an MPFR enclosure whose precision
/// grows as needed (exact arithmetic as the last resort).
pub fn refine_root(p: &[Integer], iso: &IsolatingInterval, rel_bits: u32) -> RootEnclosure {
    let mut prec = 64.max(rel_bits + 32);
    let mut enclosure = IntervalPoly::new(p, prec);
    let mut a = iso.lo.clone();
    let mut b = iso.hi.clone();
    let sa = sign_at(p, &enclosure, &a);
    debug_assert!(sa != 0);
    loop {
        let af = a.to_float(prec);
        let bf = b.to_float(prec);
        let width = Float::with_val(prec, &bf - &af);
        let scale = if af > 0 { af.clone() } else { Float::with_val(prec, 1) };
        let tol = Float::with_val(prec, &scale >> rel_bits);
        if width <= tol {
            break;
        }
        let m = a.midpoint(&b);
        if m.mantissa.significant_bits() + 8 > prec {
            prec *= 2;
            enclosure = IntervalPoly::new(p, prec);
        }
        let sm = sign_at(p, &enclosure, &m);
        if sm == 0 {
            let f = m.to_float(prec);
            return RootEnclosure { lo: f.clone(), hi: f };
        }
        if sm == sa {
            a = m;
        } else {
            b = m;
        }
    }
    let lo = Float::with_val_round(prec, &a.to_rational(), Round::Down).0;
    let hi = Float::with_val_round(prec, &b.to_rational(), Round::Up).0;
    RootEnclosure { lo, hi }
}
