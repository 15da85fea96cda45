//! Outward-rounded MPFR evaluation of integer polynomials at non-negative
//! points: the value is enclosed in `[lo, hi]` by rounding every lower-bound
//! operation down and every upper-bound operation up.

use rug::float::Round;
use rug::{Float, Integer};

/// An integer polynomial with each coefficient enclosed at a fixed precision.
#[derive(Clone, Debug)]
pub struct IntervalPoly {
    prec: u32,
    lo: Vec<Float>,
    hi: Vec<Float>,
}

impl IntervalPoly {
    /// Enclose the coefficients of `v` at `prec` bits.
    pub fn new(v: &[Integer], prec: u32) -> Self {
        Self::enclose(v, prec)
    }

    /// Enclose MPFR coefficients (exact dyadics of any precision) at `prec` bits.
    pub fn from_floats(v: &[Float], prec: u32) -> Self {
        Self::enclose(v, prec)
    }

    /// Each coefficient rounded down and up at `prec` bits.
    fn enclose<T>(v: &[T], prec: u32) -> Self
    where
        for<'a> Float: rug::ops::AssignRound<&'a T, Round = Round, Ordering = std::cmp::Ordering>,
    {
        let lo = v
            .iter()
            .map(|c| Float::with_val_round(prec, c, Round::Down).0)
            .collect();
        let hi = v.iter().map(|c| Float::with_val_round(prec, c, Round::Up).0).collect();
        IntervalPoly { prec, lo, hi }
    }

    /// The working precision in bits.
    pub fn prec(&self) -> u32 {
        self.prec
    }

    /// Enclosure `[lo, hi]` of the polynomial's value at `x ≥ 0` (Horner with
    /// directed rounding; exact `x` is required: the caller passes a dyadic).
    pub fn enclose_at(&self, x: &Float) -> (Float, Float) {
        debug_assert!(*x >= 0);
        let n = self.lo.len();
        if n == 0 {
            return (Float::new(self.prec), Float::new(self.prec));
        }
        let mut lo = self.lo[n - 1].clone();
        let mut hi = self.hi[n - 1].clone();
        for i in (0..n - 1).rev() {
            // x ≥ 0, so [lo, hi]·x = [lo·x, hi·x] with the same orientation.
            lo.mul_add_round(x, &self.lo[i], Round::Down);
            hi.mul_add_round(x, &self.hi[i], Round::Up);
        }
        (lo, hi)
    }

    /// The sign of the value at `x ≥ 0` if the enclosure decides it.
    pub fn sign_at(&self, x: &Float) -> Option<i32> {
        let (lo, hi) = self.enclose_at(x);
        if lo > 0 {
            Some(1)
        } else if hi < 0 {
            Some(-1)
        } else if lo == 0 && hi == 0 {
            Some(0)
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn encloses_value() {
        // x^2 - 2 at 1.5 = 0.25
        let p = IntervalPoly::new(&[Integer::from(-2), Integer::new(), Integer::from(1)], 64);
        let (lo, hi) = p.enclose_at(&Float::with_val(64, 1.5));
        assert!(lo <= 0.25 && hi >= 0.25);
        assert_eq!(p.sign_at(&Float::with_val(64, 1)), Some(-1));
    }
}
