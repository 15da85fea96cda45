//! Rigorous bounds on the tail Σ_{m ≥ n} of a series whose coefficients obey a
//! fixed-length recurrence majorised by `|C_m| ≤ Σ_s ρ_s |C_{m−s}|` for m ≥ n
//! (the ρ_s come from `crate::series::majorant_ratios` or
//! `tip_majorant_ratios`).
//!
//! The argument (a Cauchy-type geometric majorant, docs/method.md §5.2): if
//! R > 0 satisfies Σ_s ρ_s R^-s ≤ 1 and K = max_{n−S ≤ m < n} B_m R^-m, where
//! B_m ≥ sup|C_m| on the λ1-disc, then by induction |C_m| ≤ K R^m for every
//! m ≥ n − S.  Hence, for the d-th derivative at the end of the step (t = 1),
//!
//! ```text
//! Σ_{m≥n} m(m−1)…(m−d+1) |C_m| ≤ K n^d R^n / (1 − R (1 + 1/n)^d),
//! ```
//!
//! since consecutive terms of Σ m^d R^m have ratio at most R (1 + 1/n)^d.

use rug::float::Round;
use rug::ops::Pow;
use rug::{Float, Rational};

const PREC: u32 = 64;
/// Resolution of the search for R: R = k / 2^RESOLUTION_BITS.
const RESOLUTION_BITS: u32 = 10;

/// Σ_s ρ_s R^-s for R = k/2^10, exactly.
fn characteristic(rho: &[Rational], r: &Rational) -> Rational {
    let inv = Rational::from(r.recip_ref());
    let mut pow = Rational::from(1);
    let mut sum = Rational::new();
    for rs in rho.iter().skip(1) {
        pow *= &inv;
        if !rs.is_zero() {
            sum += Rational::from(rs * &pow);
        }
    }
    sum
}

/// The smallest R = k/1024 < 1 with Σ ρ_s R^-s ≤ 1 and R (1 + 1/n)^3 < 1, or
/// `None` if there is none (the step is too long or n too small).
///
/// ```
/// use amdm::certify::geometric_ratio;
/// use rug::Rational;
/// // |C_m| ≤ |C_{m−1}|/4: R = 1/4.
/// let rho = vec![Rational::new(), Rational::from((1, 4))];
/// assert_eq!(geometric_ratio(&rho, 100), Some(Rational::from((1, 4))));
/// ```
pub fn geometric_ratio(rho: &[Rational], n: usize) -> Option<Rational> {
    let scale = 1u32 << RESOLUTION_BITS;
    let growth = Rational::from((n as u64 + 1, n as u64)).pow(3u32);
    let ok = |k: u32| {
        let r = Rational::from((k, scale));
        Rational::from(&r * &growth) < 1 && characteristic(rho, &r) <= 1
    };
    // the largest k with (k/1024)(1 + 1/n)^3 < 1
    let mut top = scale - 1;
    while top > 0 && (Rational::from((top, scale)) * &growth) >= 1 {
        top -= 1;
    }
    if top == 0 || !ok(top) {
        return None;
    }
    // characteristic(R) decreases in R, so the admissible k form an interval.
    let (mut lo, mut hi) = (0u32, top);
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if ok(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(Rational::from((hi, scale)))
}

/// Upper bounds T_d (d = 0..3) of Σ_{m≥n} m(m−1)…(m−d+1) |C_m| given the
/// bounds `window[i] ≥ sup|C_{n−S+i}|` of the last S = ρ.len() − 1 computed
/// coefficients and an admissible R from [`geometric_ratio`].
///
/// ```
/// use amdm::certify::tail_bounds;
/// use rug::{Float, Rational};
/// // |C_m| ≤ 2^-m: Σ_{m≥10} 2^-m = 2^-9.
/// let window = vec![Float::with_val(64, 2f64.powi(-9))];
/// let t = tail_bounds(&window, &Rational::from((1, 2)), 10);
/// assert!(t[0] >= 2f64.powi(-9) && t[0] < 2.05 * 2f64.powi(-10) * 2.0);
/// ```
pub fn tail_bounds(window: &[Float], r: &Rational, n: usize) -> [Float; 4] {
    let s = window.len();
    let r_up = Float::with_val_round(PREC, r, Round::Up).0;
    let inv_up = Float::with_val_round(PREC, &Rational::from(r.recip_ref()), Round::Up).0;
    // K = max B_m R^-m over m = n−S … n−1
    let mut k = Float::new(PREC);
    for (i, b) in window.iter().enumerate() {
        let m = (n - s + i) as u32;
        let scale = Float::with_val_round(PREC, (&inv_up).pow(m), Round::Up).0;
        let v = Float::with_val_round(PREC, b * &scale, Round::Up).0;
        if v > k {
            k = v;
        }
    }
    let rn = Float::with_val_round(PREC, (&r_up).pow(n as u32), Round::Up).0;
    let first = Float::with_val_round(PREC, &k * &rn, Round::Up).0;
    std::array::from_fn(|d| {
        let growth = Rational::from((n as u64 + 1, n as u64)).pow(d as u32);
        let ratio = Rational::from(r * &growth);
        let gap = Float::with_val_round(PREC, &(1 - ratio), Round::Down).0;
        let nd = Float::with_val_round(PREC, (n as u64).pow(d as u32), Round::Up).0;
        let t = Float::with_val_round(PREC, &first * &nd, Round::Up).0;
        Float::with_val_round(PREC, &t / &gap, Round::Up).0
    })
}
