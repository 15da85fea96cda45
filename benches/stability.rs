//! Criterion benchmark: the first critical thrust of the uniform free-free
//! beam (Beal's flutter) to 20 digits.  The 200-point sweep is timed with
//! /usr/bin/time instead (README), being too long for repeated sampling.

use amdm::boundary::{EndCondition, Problem};
use amdm::model::{Beam, Taper, ThrustModel};
use amdm::stability::critical::{CriticalOptions, first_critical};
use criterion::{Criterion, criterion_group, criterion_main};
use rug::Rational;

fn benches(c: &mut Criterion) {
    let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
    let p = Problem {
        ode: beam.ode(ThrustModel::Eq17),
        beam,
        left: EndCondition::Free,
        right: EndCondition::Free,
    };
    let mut g = c.benchmark_group("stability");
    g.sample_size(10);
    g.bench_function("first critical thrust, uniform free-free, 20 digits", |b| {
        let o = CriticalOptions {
            digits: 20,
            max_thrust: Rational::from(100),
            modes: 3,
            max_terms: 600,
        };
        b.iter(|| first_critical(&p, &o).unwrap().unwrap())
    });
    g.finish();
}

criterion_group!(stability_benches, benches);
criterion_main!(stability_benches);
