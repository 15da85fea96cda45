//! Property tests of the two arithmetics the engine rests on.
//!
//! - `QPoly` (exact polynomials over Q): ring identities that hold exactly,
//!   so any failure is a bug, not a rounding: associativity of the product,
//!   the division identity a = q·b + r with deg r < deg b, the product rule.
//! - `TaylorModel` (MPFR coefficients plus a remainder bound on |u| ≤ 1):
//!   containment, as for ball arithmetic. Each operand stands for a definite
//!   function — an exact rational polynomial in λ1 = Λu plus a perturbation
//!   e(u) = r·w·u^j with |w| ≤ 1, which the operand's remainder must cover —
//!   and at random complex points u of the closed unit disc the exact value
//!   of the combined or multiplied function must lie within the result's
//!   remainder of its polynomial part. The check is done in exact complex
//!   rationals (the MPFR coefficients converted exactly), so it cannot be
//!   fooled by rounding in the test itself.

use amdm::poly::QPoly;
use amdm::series::{CoefficientRing, TaylorModel, TaylorModelRing, Term};
use proptest::prelude::*;
use rug::float::Round;
use rug::{Float, Rational};

fn rational() -> impl Strategy<Value = Rational> {
    (-2000i64..=2000, 1u32..=60).prop_map(|(n, d)| Rational::from((n, d)))
}

fn qpoly(max_len: usize) -> impl Strategy<Value = QPoly> {
    prop::collection::vec(rational(), 0..=max_len).prop_map(|c| QPoly::from_rationals(&c))
}

fn add(a: &QPoly, b: &QPoly) -> QPoly {
    QPoly::sum(&[a.clone(), b.clone()])
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn qpoly_product_is_associative_and_commutative(a in qpoly(7), b in qpoly(7), c in qpoly(7)) {
        prop_assert_eq!(a.mul(&b).mul(&c), a.mul(&b.mul(&c)));
        prop_assert_eq!(a.mul(&b), b.mul(&a));
    }

    #[test]
    fn qpoly_product_distributes_and_evaluates(a in qpoly(7), b in qpoly(7), c in qpoly(7), x in rational()) {
        prop_assert_eq!(a.mul(&add(&b, &c)), add(&a.mul(&b), &a.mul(&c)));
        prop_assert_eq!(a.mul(&b).eval(&x), a.eval(&x) * b.eval(&x));
        prop_assert!(add(&a, &b).sub(&b) == a);
    }

    #[test]
    fn qpoly_div_rem_reconstructs_the_dividend(a in qpoly(10), b in qpoly(6)) {
        prop_assume!(!b.is_zero());
        let (q, r) = a.div_rem(&b);
        prop_assert_eq!(add(&q.mul(&b), &r), a);
        if let Some(dr) = r.degree() {
            prop_assert!(dr < b.degree().unwrap());
        }
    }

    #[test]
    fn qpoly_derivative_obeys_the_product_rule(a in qpoly(8), b in qpoly(8)) {
        let lhs = a.mul(&b).derivative();
        let rhs = add(&a.derivative().mul(&b), &a.mul(&b.derivative()));
        prop_assert_eq!(lhs, rhs);
    }
}

/// A complex rational x + iy.
#[derive(Clone, Debug)]
struct C(Rational, Rational);

impl C {
    fn real(x: &Rational) -> C {
        C(x.clone(), Rational::new())
    }
    fn add(&self, o: &C) -> C {
        C(Rational::from(&self.0 + &o.0), Rational::from(&self.1 + &o.1))
    }
    fn sub(&self, o: &C) -> C {
        C(Rational::from(&self.0 - &o.0), Rational::from(&self.1 - &o.1))
    }
    fn mul(&self, o: &C) -> C {
        let re = Rational::from(&self.0 * &o.0) - Rational::from(&self.1 * &o.1);
        let im = Rational::from(&self.0 * &o.1) + Rational::from(&self.1 * &o.0);
        C(re, im)
    }
    fn scale(&self, k: &Rational) -> C {
        C(Rational::from(&self.0 * k), Rational::from(&self.1 * k))
    }
    fn pow(&self, j: usize) -> C {
        (0..j).fold(C::real(&Rational::from(1)), |acc, _| acc.mul(self))
    }
    fn abs_sq(&self) -> Rational {
        Rational::from(&self.0 * &self.0) + Rational::from(&self.1 * &self.1)
    }
}

/// A point of the closed unit disc (|z| ≤ 1), exact.
fn unit_disc() -> impl Strategy<Value = C> {
    (-64i32..=64, -64i32..=64).prop_map(|(x, y)| {
        let z = C(Rational::from((x, 64)), Rational::from((y, 64)));
        if z.abs_sq() > 1 {
            // pull it back inside along the ray, keeping it exact
            let k = Rational::from((1, 2));
            z.scale(&k)
        } else {
            z
        }
    })
}

/// A definite function f(u) = P(Λu) + r·w·u^j and its Taylor model.
#[derive(Clone, Debug)]
struct Operand {
    /// P's coefficients, in powers of λ1.
    p: Vec<Rational>,
    /// The perturbation: |r·w·u^j| ≤ r on the disc.
    r: Rational,
    w: C,
    j: usize,
}

impl Operand {
    fn value(&self, scale: &Rational, u: &C) -> C {
        let lambda1 = u.scale(scale);
        let mut v = C::real(&Rational::new());
        for c in self.p.iter().rev() {
            v = v.mul(&lambda1).add(&C::real(c));
        }
        v.add(&self.w.mul(&u.pow(self.j)).scale(&self.r))
    }

    /// The model, built only through the ring: Horner in λ1 (each step a
    /// shift by λ1 plus a constant), then widened by r.
    fn model(&self, ring: &TaylorModelRing) -> TaylorModel {
        let mut t = ring.constant(&Rational::new());
        for c in self.p.iter().rev() {
            let k = ring.constant(c);
            t = ring.combine(&[
                Term {
                    weight: Rational::from(1),
                    lambda1: true,
                    lambda2: false,
                    poly: &t,
                },
                Term {
                    weight: Rational::from(1),
                    lambda1: false,
                    lambda2: false,
                    poly: &k,
                },
            ]);
        }
        // r rounded up, so the widened remainder covers r·w·u^j
        let rem = Float::with_val_round(64, &self.r, Round::Up).0;
        t.widen(&rem);
        t
    }
}

fn operand() -> impl Strategy<Value = Operand> {
    (
        prop::collection::vec((-50i64..=50, 1u32..=9).prop_map(|(n, d)| Rational::from((n, d))), 0..=7),
        (0u32..=20).prop_map(|k| Rational::from((k, 1000))),
        unit_disc(),
        0usize..=4,
    )
        .prop_map(|(p, r, w, j)| Operand { p, r, w, j })
}

fn ring() -> impl Strategy<Value = TaylorModelRing> {
    (53u32..=160, 1usize..=8, 1u32..=40, -8i32..=8).prop_map(|(prec, degree, scale, l2)| {
        TaylorModelRing::new(prec, degree, Rational::from((scale, 8)), Rational::from((l2, 4)))
    })
}

/// |exact − Σ a_k u^k| ≤ rem, checked as squares in exact rationals.
fn contains(m: &TaylorModel, exact: &C, u: &C) -> bool {
    let mut poly = C::real(&Rational::new());
    for a in m.coeffs().iter().rev() {
        let a = a.to_rational().expect("finite coefficient");
        poly = poly.mul(u).add(&C::real(&a));
    }
    let rem = m.remainder().to_rational().expect("finite remainder");
    rem >= 0 && exact.sub(&poly).abs_sq() <= Rational::from(&rem * &rem)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    #[test]
    fn taylor_model_product_contains_the_true_product(ring in ring(), a in operand(), b in operand(), u in unit_disc()) {
        let (ma, mb) = (a.model(&ring), b.model(&ring));
        let s = &ring.lambda1_scale;
        prop_assert!(contains(&ma, &a.value(s, &u), &u));
        prop_assert!(contains(&mb, &b.value(s, &u), &u));
        let prod = ring.mul(&ma, &mb);
        prop_assert!(contains(&prod, &a.value(s, &u).mul(&b.value(s, &u)), &u));
    }

    #[test]
    fn taylor_model_combination_contains_the_true_combination(
        ring in ring(),
        ops in prop::collection::vec((operand(), rational(), any::<bool>(), any::<bool>()), 1..=3),
        radius in 0u32..=4,
        t in -8i32..=8,
        u in unit_disc(),
    ) {
        // λ2 anywhere in [λ2 − radius, λ2 + radius] (radius/16), the model must cover it
        let radius = Rational::from((radius, 16));
        let ring = ring.with_lambda2_radius(radius.clone());
        let lambda2: Rational = &ring.lambda2 + &radius * Rational::from((t, 8));
        let models: Vec<TaylorModel> = ops.iter().map(|(o, ..)| o.model(&ring)).collect();
        let terms: Vec<Term<'_, TaylorModel>> = ops
            .iter()
            .zip(&models)
            .map(|((_, w, l1, l2), m)| Term { weight: w.clone(), lambda1: *l1, lambda2: *l2, poly: m })
            .collect();
        let combined = ring.combine(&terms);
        let s = &ring.lambda1_scale;
        let mut exact = C::real(&Rational::new());
        for (o, w, l1, l2) in &ops {
            let mut v = o.value(s, &u).scale(w);
            if *l1 {
                v = v.mul(&u.scale(s));
            }
            if *l2 {
                v = v.scale(&lambda2);
            }
            exact = exact.add(&v);
        }
        prop_assert!(contains(&combined, &exact, &u));
        // and a product of the combination with the first operand
        let prod = ring.mul(&combined, &models[0]);
        prop_assert!(contains(&prod, &exact.mul(&ops[0].0.value(s, &u)), &u));
    }
}
