//! The certified continuation's shortened steps (src/certify/continuation.rs):
//! a step whose order would pass the cap is retried 13/16 as long, at most
//! `MAX_STEP_SHORTENINGS` times, and then fails naming the cap.
//!
//! The case is the uniform beam, φ'''' = λ1 φ, on a large λ1 disc
//! (|λ1| ≤ Λ = 2^20): its local series are cosh-like with x = Λ^{1/4} = 32,
//! so the order a step needs falls clearly with its length. The reference is
//! the exact series of the solution with φ^(j)(0) = δ_ij,
//! φ^(d)(1) = Σ_k λ1^k / (4k + i − d)!, summed in rationals.

mod common;

use amdm::certify::{ContinuationStats, MAX_STEP_SHORTENINGS, ModelFailure, State, StepLimit, continue_states_within};
use amdm::model::{Taper, ThrustModel};
use amdm::series::{CoefficientRing, TaylorModel, TaylorModelRing};
use common::engine::problem;
use rug::ops::Pow;
use rug::{Integer, Rational};

const PREC: u32 = 128;
const SCALE_BITS: u32 = 20;

fn ring() -> TaylorModelRing {
    // c = 64: Λ^64/256! < 2^-400, far below the tolerance 2^-128
    TaylorModelRing::new(
        PREC,
        64,
        Rational::from(Integer::from(1) << SCALE_BITS),
        Rational::new(),
    )
}

/// The uniform beam carried from η = 0 to 1 from the basis φ^(j)(0) = δ_ij,
/// within `max_terms` per step and `max_shortenings` shortenings.
fn continued(
    max_terms: usize,
    max_shortenings: u32,
    stats: &mut ContinuationStats,
) -> Result<Vec<State>, ModelFailure> {
    continued_within(
        StepLimit {
            max_terms,
            max_shortenings,
            max_bytes: amdm::limits::MAX_MODEL_BYTES,
        },
        stats,
    )
}

/// [`continued`] within any [`StepLimit`].
fn continued_within(limit: StepLimit, stats: &mut ContinuationStats) -> Result<Vec<State>, ModelFailure> {
    let p = problem(Taper::Uniform, "0", "free", "free", ThrustModel::Eq17);
    let ring = ring();
    let basis: Vec<State> = (0..4)
        .map(|i| std::array::from_fn(|k| ring.constant(&Rational::from((k == i) as u32))))
        .collect();
    continue_states_within(
        &p.ode,
        &ring,
        basis,
        [&Rational::new(), &Rational::from(1)],
        limit,
        stats,
    )
}

/// Σ_k λ1^k / (4k + m)! (m = i − d ≥ −3, terms with 4k + m < 0 left out),
/// summed to k = 120, and a bound on the rest (for |λ1| ≤ Λ each later term
/// is below 2^-40 of the one before, so the rest is below twice the first).
fn exact_series(lambda1: &Rational, m: i32) -> (Rational, Rational) {
    let term = |k: u32| -> Rational {
        let top = 4 * k as i32 + m;
        if top < 0 {
            return Rational::new();
        }
        let fact = Integer::from(Integer::factorial(top as u32));
        lambda1.clone().pow(k) / fact
    };
    let sum = (0..120).map(term).fold(Rational::new(), |a, t| a + t);
    (sum, term(120).abs() * 2u32)
}

/// P(u) of a Taylor model, exactly (its coefficients are dyadic).
fn polynomial_at(model: &TaylorModel, u: &Rational) -> Rational {
    model
        .coeffs()
        .iter()
        .rev()
        .fold(Rational::new(), |acc, a| acc * u + a.to_rational().unwrap())
}

/// Every entry φ_i^(d)(1) of `states` encloses the exact series at several
/// λ1 = Λu of the disc, with a remainder below 2^-96 of the state's size.
fn assert_encloses_exact(states: &[State]) {
    let scale = Rational::from(Integer::from(1) << SCALE_BITS);
    for (i, state) in states.iter().enumerate() {
        // the state's size: its largest entry at λ1 = Λ (positive series)
        let size = (0..4)
            .map(|d| exact_series(&scale, i as i32 - d).0)
            .fold(Rational::new(), |a, b| if b > a { b } else { a });
        for (d, model) in state.iter().enumerate() {
            let e = model.remainder().to_rational().unwrap();
            assert!(
                e < Rational::from(&size >> 96u32),
                "φ_{i}^({d})(1): remainder {} against a size {}",
                model.remainder(),
                size.to_f64()
            );
            for u in [(1, 1), (-1, 1), (1, 2), (-1, 3), (7, 8)] {
                let u = Rational::from(u);
                let (want, rest) = exact_series(&Rational::from(&scale * &u), i as i32 - d as i32);
                let off = (polynomial_at(model, &u) - want).abs();
                assert!(
                    off <= Rational::from(&e + &rest),
                    "φ_{i}^({d})(1) at u = {u}: |P − exact| = {} above the remainder {}",
                    off.to_f64(),
                    model.remainder()
                );
            }
        }
    }
}

#[test]
fn a_step_past_the_cap_is_shortened_and_still_encloses_the_exact_solution() {
    // the step rule's one step over [0, 1] needs about 190 terms
    let mut whole = ContinuationStats::default();
    let states = continued(1400, 0, &mut whole).unwrap();
    assert_eq!((whole.steps, whole.shortened_steps), (1, 0));
    let cap = 120;
    assert!(whole.max_terms > cap, "{whole:?}");
    assert_encloses_exact(&states);
    // within 120 terms the step fails unless it may be shortened
    let refused = continued(cap, 0, &mut ContinuationStats::default());
    assert!(
        matches!(refused, Err(ModelFailure::TailTooLarge { max_terms: 120, .. })),
        "{refused:?}"
    );
    // shortened, every step stays within the cap and the result is as good
    let mut stats = ContinuationStats::default();
    let states = continued(cap, MAX_STEP_SHORTENINGS, &mut stats).unwrap();
    assert!(stats.steps > 1 && stats.shortened_steps == stats.steps, "{stats:?}");
    assert!(stats.max_terms <= cap, "{stats:?}");
    assert_encloses_exact(&states);
}

#[test]
fn eight_shortenings_too_few_fail_naming_the_cap() {
    // (13/16)^8 ≈ 0.19 of the step still needs more than 60 terms
    let mut stats = ContinuationStats::default();
    let failed = continued(60, MAX_STEP_SHORTENINGS, &mut stats);
    match failed {
        Err(
            why @ ModelFailure::TailTooLarge {
                max_terms: 60,
                precision: PREC,
                ..
            },
        ) => {
            assert!(why.to_string().contains("within 60 terms per step"), "{why}");
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(stats.steps, 0, "{stats:?}");
}

/// The memory limit of a step: with room for 40 orders (4 solutions of
/// c + 2 = 66 numbers of 128 bits, 48 bytes each: 12 672 bytes an order) a step
/// that needs more stops with the limit named, and no shortening is tried
/// against it; with room for 2000 orders the same continuation finishes.
#[test]
fn a_step_past_the_memory_limit_stops_with_the_limit_named() {
    let per_order = 4 * 66 * 48;
    let mut stats = ContinuationStats::default();
    let tight = StepLimit {
        max_terms: 1400,
        max_shortenings: 0,
        max_bytes: 40 * per_order,
    };
    match continued_within(tight, &mut stats) {
        Err(ModelFailure::MemoryLimit {
            terms,
            degree,
            precision,
            ..
        }) => {
            assert_eq!((terms, degree, precision), (40, 64, PREC));
        }
        other => panic!("expected the memory limit, got {other:?}"),
    }
    let roomy = StepLimit {
        max_bytes: 2000 * per_order,
        ..tight
    };
    assert!(continued_within(roomy, &mut stats).is_ok());
}
