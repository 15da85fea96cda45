//! Criterion benchmarks: the default `solve` (cone α = 1/4, free-free, 3 modes,
//! 20 digits) and the exact determinant at n = 160.
//!
//! Run with `cargo bench`; the figures quoted in the README came from here.

// criterion_group! defines a public function and has no place for its doc
// comment; nothing else in a benchmark is public.
#![allow(missing_docs)]

use amdm::boundary::{EndCondition, Problem, frequency_determinant};
use amdm::model::{Beam, Taper, ThrustModel};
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
    let mut g = c.benchmark_group("amdm");
    g.sample_size(10);
    g.bench_function("default solve (alpha 1/4, 3 modes, 20 digits)", |b| {
        let o = SolveOptions {
            modes: 3,
            digits: 20,
            terms: None,
            lambda1_degree: None,
            max_terms: DEFAULT_MAX_TERMS,
        };
        b.iter(|| solve(&p, &zero, &o).unwrap())
    });
    g.bench_function("exact determinant D_n, n = 160, whole", |b| {
        b.iter(|| frequency_determinant(&p, &zero, 160, None))
    });
    g.bench_function("exact determinant D_n,c, n = 160, c = 42", |b| {
        b.iter(|| frequency_determinant(&p, &zero, 160, Some(42)))
    });
    g.finish();
}

criterion_group!(amdm_benches, benches);
criterion_main!(amdm_benches);
