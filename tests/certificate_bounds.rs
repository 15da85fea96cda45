//! The proved bounds of the certificate, each against a value computed here
//! from outside the engine: the uniform beam's exact series. Its solution
//! with φ^(j)(0) = δ_ij is φ_i(η) = Σ_k λ1^k η^{4k+i}/(4k+i)!, so
//! φ_i^(d)(1) = Σ_k λ1^k/(4k+i−d)! (terms with 4k + i − d < 0 left out),
//! summed here in exact (Gaussian) rationals with a bound on the rest.
//!
//! - the tail bound of a series ([`amdm::certify::tail_bounds`]) is above the
//!   exact tail Σ_{m≥n} m^(d)|C_m| and not far above it;
//! - a re-expansion whose remainder is mostly the series tail (the solution
//!   with φ(0) = 1 on |λ1| ≤ 2^-8, whose coefficients fall from the start, so
//!   the roundings stay far below the tolerance 2^-prec at which the tail is
//!   cut): the enclosure holds the exact values, and the true error takes up
//!   most of it, so without the tail it misses;
//! - a certificate's E bounds |D/u^k − P| at real and complex points of the
//!   disc |u| ≤ 1 (u = λ1/Λ), D the uniform beam's determinant from the
//!   exact series.

mod common;

use amdm::certify::{
    CertifyOptions, ContinuationStats, State, StepLimit, certify, continue_states_within, geometric_ratio, tail_bounds,
};
use amdm::model::{Taper, ThrustModel};
use amdm::series::{CoefficientRing, TaylorModel, TaylorModelRing};
use common::engine::problem;
use rug::ops::Pow;
use rug::{Float, Integer, Rational};

/// A Gaussian rational re + i·im.
#[derive(Clone, Debug)]
struct Gauss {
    re: Rational,
    im: Rational,
}

impl Gauss {
    fn real(re: Rational) -> Self {
        Gauss {
            re,
            im: Rational::new(),
        }
    }
    fn add(&self, o: &Gauss) -> Gauss {
        Gauss {
            re: Rational::from(&self.re + &o.re),
            im: Rational::from(&self.im + &o.im),
        }
    }
    fn sub(&self, o: &Gauss) -> Gauss {
        Gauss {
            re: Rational::from(&self.re - &o.re),
            im: Rational::from(&self.im - &o.im),
        }
    }
    fn mul(&self, o: &Gauss) -> Gauss {
        Gauss {
            re: Rational::from(&self.re * &o.re) - Rational::from(&self.im * &o.im),
            im: Rational::from(&self.re * &o.im) + Rational::from(&self.im * &o.re),
        }
    }
    fn scale(&self, s: &Rational) -> Gauss {
        Gauss {
            re: Rational::from(&self.re * s),
            im: Rational::from(&self.im * s),
        }
    }
    fn norm2(&self) -> Rational {
        Rational::from(&self.re * &self.re) + Rational::from(&self.im * &self.im)
    }
    fn div(&self, o: &Gauss) -> Gauss {
        let n = o.norm2();
        let conj = Gauss {
            re: o.re.clone(),
            im: Rational::from(-&o.im),
        };
        self.mul(&conj).scale(&Rational::from(n.recip_ref()))
    }
    fn pow(&self, k: u32) -> Gauss {
        (0..k).fold(Gauss::real(Rational::from(1)), |acc, _| acc.mul(self))
    }
}

/// Σ_{k<terms} λ^k/(4k + m)! (m ≥ −3; terms with 4k + m < 0 left out), and
/// a bound on the rest for |λ| ≤ `radius`: past the k where
/// radius/(4k+m+1)…(4k+m+4) ≤ 1/2 the rest is below twice the first term
/// left out (asserted).
fn series(lambda: &Gauss, m: i32, terms: u32, radius: &Rational) -> (Gauss, Rational) {
    let fact = |top: i32| Rational::from(Integer::from(Integer::factorial(top as u32)));
    let mut sum = Gauss::real(Rational::new());
    let mut pow = Gauss::real(Rational::from(1));
    for k in 0..terms {
        let top = 4 * k as i32 + m;
        if top >= 0 {
            sum = sum.add(&pow.scale(&Rational::from(fact(top).recip_ref())));
        }
        pow = pow.mul(lambda);
    }
    let top = 4 * terms as i32 + m;
    assert!(top >= 0);
    let ratio = Rational::from(radius / Integer::from((top + 1) * (top + 2) * (top + 3) * (top + 4)));
    assert!(ratio <= Rational::from((1, 2)), "sum more terms");
    let first = radius.clone().pow(terms) / fact(top);
    (sum, first * 2u32)
}

/// P(u) of a Taylor model, exactly (its coefficients are dyadic).
fn polynomial_at(coeffs: &[Float], u: &Gauss) -> Gauss {
    coeffs.iter().rev().fold(Gauss::real(Rational::new()), |acc, a| {
        acc.mul(u).add(&Gauss::real(a.to_rational().unwrap()))
    })
}

fn float_q(x: &Float) -> Rational {
    x.to_rational().unwrap()
}

// ---------------------------------------------------------------------------
// tail_bounds against the exact tails

/// Σ_{m≥n, m ≡ i (4)} m(m−1)…(m−d+1) Λ^k/m! (m = 4k + i) = Σ Λ^k/(m−d)!:
/// the exact tail of φ_i's series at t = 1 on the disc |λ1| ≤ Λ (all terms
/// are largest at λ1 = Λ), summed over 100 terms, with twice the next term
/// added for the rest (the terms fall by more than half each).
fn exact_tail(lambda: &Rational, i: usize, d: usize, n: usize) -> Rational {
    let first = (n..n + 4).find(|m| m % 4 == i).unwrap();
    let term = |j: usize| {
        let m = first + 4 * j;
        let k = ((m - i) / 4) as u32;
        lambda.clone().pow(k) / Integer::from(Integer::factorial((m - d) as u32))
    };
    let sum = (0..100).map(term).fold(Rational::new(), |a, t| a + t);
    sum + term(100) * 2u32
}

/// sup|C_m| on the disc, C_m = λ1^k/m! for m = 4k + i, else 0.
fn coefficient_bound(lambda: &Rational, i: usize, m: usize) -> Float {
    if m % 4 != i {
        return Float::with_val(64, 0);
    }
    let k = ((m - i) / 4) as u32;
    let c = lambda.clone().pow(k) / Integer::from(Integer::factorial(m as u32));
    Float::with_val_round(64, &c, rug::float::Round::Up).0
}

#[test]
fn tail_bounds_hold_the_exact_tails_of_the_uniform_series_and_are_tight() {
    let mut worst = 0f64;
    for (lambda, n) in [
        (1u32, 24usize),
        (1 << 8, 40),
        (1 << 12, 64),
        (1 << 16, 24),
        (1 << 20, 40),
        (1 << 20, 160),
        (1 << 20, 240),
    ] {
        let lambda = Rational::from(lambda);
        // the recurrence C_m = λ1 C_{m−4}/(m(m−1)(m−2)(m−3)), majorised for
        // m ≥ n by ρ_4 = Λ/(n(n−1)(n−2)(n−3)) (the ratio falls with m)
        let rho4 = Rational::from(&lambda / Integer::from(n * (n - 1) * (n - 2) * (n - 3)));
        let rho = vec![Rational::new(), Rational::new(), Rational::new(), Rational::new(), rho4];
        let r = geometric_ratio(&rho, n).expect("a ratio exists");
        for i in 0..4 {
            let window: Vec<Float> = (n - 4..n).map(|m| coefficient_bound(&lambda, i, m)).collect();
            let t = tail_bounds(&window, &r, n);
            for (d, td) in t.iter().enumerate() {
                let exact = exact_tail(&lambda, i, d, n);
                let bound = float_q(td);
                assert!(
                    bound >= exact,
                    "Λ = {lambda}, n = {n}, φ_{i}, d = {d}: bound {} below the exact tail {}",
                    td,
                    exact.to_f64()
                );
                let over = Rational::from(&bound / &exact).to_f64();
                // the majorant K R^m charges every m ≥ n, also the residues
                // before φ_i's first term m0 ≥ n, and sums them geometrically:
                // within 4 R^-(m0 − n)/(1 − R) of the exact tail
                let m0 = (n..n + 4).find(|m| m % 4 == i).unwrap();
                let rf = r.to_f64();
                let allowed = 4.0 / (rf.powi((m0 - n) as i32) * (1.0 - rf));
                assert!(
                    over < allowed,
                    "Λ = {lambda}, n = {n}, φ_{i}, d = {d}: bound {td} is {over} times the exact tail (allowed {allowed})"
                );
                worst = worst.max(over / allowed);
            }
        }
    }
    eprintln!("largest (bound / exact tail) / allowed: {worst}");
}

/// The worst case the bound is built for: coefficients exactly on the
/// majorant, |C_m| = R^m (K = 1), so that the tail Σ_{m≥n} m(m−1)…(m−d+1) R^m
/// grows with the factor m^(d) as well as falls with R. The bound
/// n^d R^n/(1 − R(1 + 1/n)^d) must hold it; dropping the factor (1 + 1/n)^d,
/// which the uniform series above does not need (its coefficients fall far
/// faster than R^m), leaves it below for d ≥ 1.
#[test]
fn tail_bounds_hold_a_tail_exactly_on_the_geometric_majorant() {
    for (r, n) in [((1u32, 2u32), 24usize), ((7, 8), 24), ((7, 8), 100), ((1, 4), 8)] {
        let r = Rational::from(r);
        let rho = vec![Rational::new(), r.clone()];
        assert_eq!(geometric_ratio(&rho, n), Some(r.clone()), "R = {r} is on the grid");
        let window = vec![Float::with_val_round(64, &r.clone().pow((n - 1) as u32), rug::float::Round::Up).0];
        let t = tail_bounds(&window, &r, n);
        for (d, td) in t.iter().enumerate() {
            // Σ_{m≥n} m^(d) R^m to 4000 terms, a hair below the tail (the
            // rest is below 2^-300 of it; for d = 0, R = 1/2 the bound is the
            // tail exactly, 2^-23)
            let falling = |m: usize| (0..d).map(|i| (m - i) as u64).product::<u64>();
            let term = |m: usize| r.clone().pow(m as u32) * falling(m);
            let partial = (n..n + 4000).map(term).fold(Rational::new(), |a, x| a + x);
            assert!(
                float_q(td) >= partial,
                "R = {r}, n = {n}, d = {d}: bound {td} below the tail {}",
                partial.to_f64()
            );
        }
    }
}

// ---------------------------------------------------------------------------
// a re-expansion whose remainder is mostly the tail

/// Λ = 2^-SCALE_BITS.
const SCALE_BITS: u32 = 8;

/// The uniform beam's solution with φ(0) = 1 and φ', φ'', φ''' zero at 0,
/// carried to η = 1 through the stations `through` (each piece is one step
/// here) at `prec` bits on |λ1| ≤ 2^-8. Its coefficients C_4k = λ1^k/(4k)!
/// fall from the start, so the kernel's roundings (relative to them, about
/// 2^-prec·Λ/24) stay far below the tolerance 2^-prec at which the series is
/// cut; at these precisions the cut falls at n = 24 with the tail of φ''' just
/// below it, so the tail is the largest part of the remainder.
fn tail_dominated_state(through: &[Rational], prec: u32) -> (State, ContinuationStats) {
    let p = problem(Taper::Uniform, "0", "free", "free", ThrustModel::Eq17);
    let ring = TaylorModelRing::new(prec, 64, Rational::from((1, 1u32 << SCALE_BITS)), Rational::new());
    let mut states: Vec<State> = vec![std::array::from_fn(|k| ring.constant(&Rational::from((k == 0) as u32)))];
    let limit = StepLimit {
        max_terms: 1400,
        max_shortenings: 0,
        max_bytes: amdm::limits::MAX_MODEL_BYTES,
    };
    let mut stats = ContinuationStats::default();
    let mut from = Rational::new();
    for to in through {
        states = continue_states_within(&p.ode, &ring, states, [&from, to], limit, &mut stats).unwrap();
        from = to.clone();
    }
    (states.pop().unwrap(), stats)
}

/// One step over [0, 1] at 112 bits, and two of length 1/2 at 134 bits
/// (where the tail of φ^(d) is T_d/h^d, 8 T_3 for the third derivative):
/// each φ^(d)(1) encloses the exact series at real points of the disc, and
/// the true error takes up most of the remainder. Without the tails the
/// remainders are the roundings alone, and the enclosure of φ'''(1) misses
/// the exact value (by 93 and 247 times the remainder left, measured with
/// the widening deleted; docs/testing.md).
#[test]
fn an_enclosure_whose_remainder_is_the_series_tail_holds_the_exact_values() {
    for (through, prec) in [
        (vec![Rational::from(1)], 112),
        (vec![Rational::from((1, 2)), Rational::from(1)], 134),
    ] {
        let (state, stats) = tail_dominated_state(&through, prec);
        assert_eq!((stats.steps, stats.max_terms), (through.len(), 24), "{stats:?}");
        let largest_share = largest_share_of_remainder(&state);
        assert!(
            largest_share > 0.5,
            "{} steps: the true error is only {largest_share} of the remainder: the tail does not dominate",
            through.len()
        );
        eprintln!(
            "{} steps: largest share of the remainder taken by the true error: {largest_share}",
            through.len()
        );
    }
}

/// Asserts |P(u) − exact| ≤ remainder + the series' rest for every entry
/// φ^(d)(1) of `state` (φ(0) = 1, the other initial values 0) at real u,
/// and returns the largest (|P(u) − exact| − rest)/remainder.
fn largest_share_of_remainder(state: &State) -> f64 {
    let scale = Rational::from((1, 1u32 << SCALE_BITS));
    let mut largest_share = 0f64;
    for (d, model) in state.iter().enumerate() {
        let e = float_q(model.remainder());
        let mut worst = Rational::new();
        for u in [(1, 1), (-1, 1), (1, 2), (-1, 3), (7, 8)] {
            let u = Gauss::real(Rational::from(u));
            let (want, rest) = series(&u.scale(&scale), -(d as i32), 60, &scale);
            let off = polynomial_at(model.coeffs(), &u).sub(&want);
            let off = Rational::from(off.re.abs_ref());
            assert!(
                off <= Rational::from(&e + &rest),
                "φ^({d})(1) at u = {:?}: |P − exact| = {} above the remainder {}",
                u.re,
                off.to_f64(),
                model.remainder()
            );
            let net = off - rest;
            if net > worst {
                worst = net;
            }
        }
        largest_share = largest_share.max(Rational::from(&worst / &e).to_f64());
    }
    largest_share
}

// ---------------------------------------------------------------------------
// E of a certificate against the exact determinant

/// The uniform beam's frequency determinant, as the engine forms it
/// (src/boundary.rs): the left end's basis solutions φ_a, φ_b (free:
/// φ(0) = 1 and φ'(0) = 1; clamped: φ''(0) = 1 and φ'''(0) = 1) and the right
/// end's rows (free: φ'', φ'''), D = r1(φ_a) r2(φ_b) − r1(φ_b) r2(φ_a), with a
/// bound on the error of the summed series.
fn determinant(lambda: &Gauss, left: &str, radius: &Rational) -> (Gauss, Rational) {
    let (a, b) = match left {
        "free" => (0, 1),
        "clamped" => (2, 3),
        _ => unreachable!(),
    };
    let terms = 90;
    let f = |i: i32, d: i32| series(lambda, i - d, terms, radius);
    let (a2, ea2) = f(a, 2);
    let (a3, ea3) = f(a, 3);
    let (b2, eb2) = f(b, 2);
    let (b3, eb3) = f(b, 3);
    // |x| ≤ the series at |λ| = radius, plus its rest
    let size = |i: i32, d: i32| {
        let (s, e) = series(&Gauss::real(radius.clone()), i - d, terms, radius);
        s.re + e
    };
    let d = a2.mul(&b3).sub(&b2.mul(&a3));
    let (sa2, sa3, sb2, sb3) = (size(a, 2), size(a, 3), size(b, 2), size(b, 3));
    // |xy − x'y'| ≤ |x||y − y'| + |y'||x − x'|, each factor ≤ its size
    let err = Rational::from(&sa2 * &eb3)
        + Rational::from(&sb3 * &ea2)
        + Rational::from(&sb2 * &ea3)
        + Rational::from(&sa3 * &eb2);
    (d, err)
}

/// For each sample u of the disc, |D(Λu)/u^k − P(u)| ≤ E, with P the
/// certificate's polynomial part with the rigid-body coefficients left out
/// (the proof moves them, and the rounding of P to its grid, into E).
fn assert_bound_holds(left: &str, modes: usize, digits: u32) {
    let p = problem(Taper::Uniform, "0", left, "free", ThrustModel::Eq17);
    let o = CertifyOptions {
        modes,
        digits,
        ..CertifyOptions::default()
    };
    let c = certify(&p, &Rational::new(), &o).unwrap();
    assert!(c.complete(), "{:?}", c.stopped);
    let t = &c.truncation;
    assert!(t.local.is_none(), "the coarse model gave the enclosures");
    let model: &TaylorModel = c.determinant.as_ref().unwrap();
    let k = t.rigid_modes;
    assert_eq!(k, if left == "free" { 2 } else { 0 });
    let reduced: Vec<Float> = model.coeffs().iter().skip(k).cloned().collect();
    let e = &t.bound;
    let lambda = &t.lambda1_range;
    let g = |re: (i32, i32), im: (i32, i32)| Gauss {
        re: Rational::from(re),
        im: Rational::from(im),
    };
    let samples = [
        g((1, 1), (0, 1)),
        g((-1, 1), (0, 1)),
        g((1, 2), (0, 1)),
        g((-3, 4), (0, 1)),
        g((3, 5), (4, 5)),
        g((-5, 13), (12, 13)),
        g((1, 4), (1, 3)),
        g((0, 1), (-1, 1)),
    ];
    let mut largest = 0f64;
    for u in &samples {
        let (d, err) = determinant(&u.scale(lambda), left, lambda);
        let uk = u.pow(k as u32);
        let diff = d.div(&uk).sub(&polynomial_at(&reduced, u));
        // the series' own error, divided by |u|^k
        let slack = &err / uk.norm2().sqrt_or_bound();
        let allowed = Rational::from(e + &slack);
        assert!(
            diff.norm2() <= Rational::from(&allowed * &allowed),
            "{left}–free, u = {u:?}: |D/u^k − P|² = {} above E² = {}",
            diff.norm2().to_f64(),
            Rational::from(e * e).to_f64()
        );
        largest = largest.max(Float::with_val(64, diff.norm2()).sqrt().to_f64() / e.to_f64());
    }
    eprintln!("{left}–free: largest |D/u^k − P| / E = {largest}");
}

/// A lower bound of √x for the rationals used (|u|^k with |u| ≤ 1): a
/// power of two at most √x.
trait SqrtBound {
    fn sqrt_or_bound(&self) -> Rational;
}

impl SqrtBound for Rational {
    fn sqrt_or_bound(&self) -> Rational {
        let mut s = Rational::from(1);
        while Rational::from(&s * &s) > *self {
            s /= 2u32;
        }
        s
    }
}

#[test]
fn e_bounds_the_uniform_free_free_determinant_on_the_disc() {
    assert_bound_holds("free", 3, 20);
}

#[test]
fn e_bounds_the_uniform_clamped_free_determinant_on_the_disc() {
    assert_bound_holds("clamped", 4, 30);
}
