//! Criterion benchmark: one mode-shape export, as `amdm mode --mode 1
//! --export csv` does it after the solve: the exact shape at the solved λ1
//! (Eq. 38–40), 101 grid samples of φ̄, φ̄', φ̄'' and the residuals. The
//! solve itself is benchmarked in `benches/solve.rs`.
//!
//! Run with `cargo bench --bench modes`; the figures quoted in the README came
//! from here.

// criterion_group! defines a public function and has no place for its doc
// comment; nothing else in a benchmark is public.
#![allow(missing_docs)]

use amdm::boundary::{EndCondition, Problem};
use amdm::model::{Beam, Taper, ThrustModel};
use amdm::modes::ModeShape;
use amdm::roots::precision_for;
use amdm::truncated::{DEFAULT_MAX_TERMS, SolveOptions, solve};
use criterion::{Criterion, criterion_group, criterion_main};
use rug::Rational;

fn rocket() -> Problem {
    let beam = Beam::preset(Taper::Cone, Rational::from((3, 4))).unwrap();
    Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free)
}

fn benches(c: &mut Criterion) {
    let p = rocket();
    let zero = Rational::new();
    let o = SolveOptions {
        modes: 3,
        digits: 20,
        terms: None,
        lambda1_degree: None,
        max_terms: DEFAULT_MAX_TERMS,
    };
    let sol = solve(&p, &zero, &o).unwrap();
    let prec = precision_for(20);
    let mut g = c.benchmark_group("amdm modes");
    g.sample_size(10);
    g.bench_function("mode 3 shape + 101 samples + residuals (alpha 1/4, n = 242)", |b| {
        b.iter(|| {
            let s = ModeShape::from_solution(&p, &zero, &sol, 3, None, prec).unwrap();
            let samples = s.sample(101).unwrap();
            let r = s.residuals(&p);
            (samples.len(), r.ode)
        })
    });
    g.bench_function("mode 1 shape only (alpha 1/4, n = 242)", |b| {
        b.iter(|| ModeShape::from_solution(&p, &zero, &sol, 1, None, prec).unwrap())
    });
    g.finish();
}

criterion_group!(amdm_modes, benches);
criterion_main!(amdm_modes);
