//! The exported mode shape's proved distance to the true eigenfunction
//! (docs/method.md §5.11.1): the exported pieces, normalised at the nose,
//! against closed-form eigenfunctions computed here in MPFR (the uniform
//! free–free beam's cosh/cos shape; a cantilever with a tip mass, its
//! frequency equation solved here), at many points of every piece and for
//! the first three derivatives: every difference is within the piece's δ_k,
//! and δ_k is small. Each of the bound's three parts is seen by a case where
//! it is the one that matters.

mod common;
use amdm::boundary::{EndCondition, Problem};
use amdm::certify::{DistanceRequest, ExportedPiece, PieceDistance, exported_shape_distance};
use amdm::model::{Beam, Taper, ThrustModel};
use amdm::modes::{CertifiedShape, ModeShape, ShapeRequest, SolvedMode, certified_shape, shape_distance};
use amdm::roots::RootBounds;
use common::closed_form::{UniformEnds, bisect, uniform_roots, uniform_shape, uniform_shape_sigma};
use rug::ops::Pow;
use rug::{Float, Rational};

const PREC: u32 = 320;

fn uniform(left: EndCondition, right: EndCondition) -> Problem {
    let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
    Problem::new(beam, ThrustModel::Eq17, left, right)
}

/// The decimal as MPFR reads it, far finer than any bound here.
fn read(text: &str) -> Float {
    Float::with_val(PREC, Float::parse(text).expect("a decimal"))
}

/// P, P', P'', P''' in η of a piece at η, by Horner in t = (η − a)/(b − a).
fn piece_values(coefficients: &[Float], start: &Float, end: &Float, eta: &Float) -> [Float; 4] {
    let h = Float::with_val(PREC, end - start);
    let t = Float::with_val(PREC, eta - start) / &h;
    let mut d: [Float; 4] = std::array::from_fn(|_| Float::new(PREC));
    for c in coefficients.iter().rev() {
        for k in (1..4).rev() {
            d[k] = Float::with_val(PREC, &d[k] * &t) + Float::with_val(PREC, &d[k - 1] * k as u32);
        }
        d[0] = Float::with_val(PREC, &d[0] * &t) + c;
    }
    let mut scale = Float::with_val(PREC, 1);
    d.map(|v| {
        let out = Float::with_val(PREC, &v / &scale);
        scale *= &h;
        out
    })
}

/// The largest |P^(k) − w^(k)| on `points` + 1 points of a piece, and the
/// largest |w^(k)|, for the reference `w` (η ↦ w, w', w'', w''').
fn worst_on_piece(
    coefficients: &[Float],
    start: &Rational,
    end: &Rational,
    points: u32,
    w: &dyn Fn(&Float) -> [Float; 4],
) -> ([Float; 4], [Float; 4]) {
    let (a, b) = (Float::with_val(PREC, start), Float::with_val(PREC, end));
    let mut gap: [Float; 4] = std::array::from_fn(|_| Float::new(64));
    let mut size: [Float; 4] = std::array::from_fn(|_| Float::new(64));
    for j in 0..=points {
        let eta = Float::with_val(PREC, &a + Float::with_val(PREC, &b - &a) * j / points);
        let p = piece_values(coefficients, &a, &b, &eta);
        let r = w(&eta);
        for k in 0..4 {
            let g = Float::with_val(64, Float::with_val(PREC, &p[k] - &r[k]).abs());
            gap[k] = gap[k].clone().max(&g);
            size[k] = size[k].clone().max(&Float::with_val(64, &*r[k].as_abs()));
        }
    }
    (gap, size)
}

/// Every sampled difference within δ_k; δ_k ≤ `rel` × max(1, sup|w^(k)|).
fn assert_within(d: &PieceDistance, gap: &[Float; 4], size: &[Float; 4], rel: f64, what: &str) {
    for k in 0..4 {
        assert!(
            gap[k] <= d.bound[k],
            "{what}, k = {k} on [{}, {}]: |P^(k) − w^(k)| = {} above δ = {} (parts {:?})",
            d.start,
            d.end,
            gap[k],
            d.bound[k],
            d.parts
        );
        let limit = Float::with_val(64, size[k].clone().max(&Float::with_val(64, 1))) * rel;
        assert!(d.bound[k] <= limit, "{what}, k = {k}: δ = {} above {limit}", d.bound[k]);
    }
}

/// The uniform free–free beam, modes 1–3, at 16 and 30 digits: the exported
/// single series (one piece, [0, 1] in η), normalised at the nose, against
/// φ(η)/φ(1) of the closed form at 201 points, with three derivatives.
#[test]
fn free_free_export_is_within_its_distance_of_the_closed_form() {
    let p = uniform(EndCondition::Free, EndCondition::Free);
    let zero = Rational::new();
    let roots = uniform_roots(UniformEnds::FreeFree, 3, PREC);
    for digits in [16u32, 30] {
        for (i, x) in roots.iter().enumerate() {
            let request = ShapeRequest {
                mode: i + 1,
                digits,
                terms: None,
                max_terms: 800,
            };
            let shape = certified_shape(&p, &zero, &request).unwrap();
            let d = shape_distance(&p, &zero, &shape, &Rational::from(1), digits);
            let bounds = d.distance.as_ref().expect("a proved distance");
            assert_eq!(d.pieces.len(), 1);
            let sigma = uniform_shape_sigma(true, x);
            let nose = uniform_shape(true, x, &sigma, &Float::with_val(PREC, 1))[0].clone();
            let w = |eta: &Float| uniform_shape(true, x, &sigma, eta).map(|v| v / &nose);
            for (piece, bound) in d.pieces.iter().zip(bounds) {
                let c: Vec<Float> = piece.decimals.iter().map(|s| read(s)).collect();
                let (gap, size) = worst_on_piece(&c, &piece.piece.start, &piece.piece.end, 200, &w);
                let what = format!("free–free mode {} at {digits} digits", i + 1);
                eprintln!(
                    "{what}: gap {gap:?} size {size:?} bound {:?} parts {:?}",
                    bound.bound, bound.parts
                );
                assert_within(bound, &gap, &size, 10f64.powi(3 - digits as i32), &what);
            }
        }
    }
}

/// A cantilever carrying half its mass at the free tip, a general beam whose
/// shape is piecewise: every sub-piece against the closed form
/// φ = cosh xη − cos xη − σ (sinh xη − sin xη) of the root x of
/// 1 + cos x cosh x + μ x (cos x sinh x − sin x cosh x) = 0, μ = 1/2.
#[test]
fn tip_mass_cantilever_pieces_are_within_their_distance_of_the_closed_form() {
    let p = common::engine::tip_mass_cantilever();
    let mu = Float::with_val(PREC, 0.5);
    let g = |x: &Float| {
        let (ch, sh) = (Float::with_val(PREC, x.cosh_ref()), Float::with_val(PREC, x.sinh_ref()));
        let (s, c) = x.clone().sin_cos(Float::new(PREC));
        let a = Float::with_val(PREC, &c * &ch) + 1u32;
        let b = Float::with_val(PREC, &c * &sh) - Float::with_val(PREC, &s * &ch);
        (a + Float::with_val(PREC, &mu * x) * b) / &ch
    };
    let zero = Rational::new();
    let digits = 16;
    for (i, (a, b)) in [(1.0, 2.0), (3.0, 5.0)].iter().enumerate() {
        let x = bisect(g, &Float::with_val(PREC, *a), &Float::with_val(PREC, *b), PREC - 8);
        let request = ShapeRequest {
            mode: i + 1,
            digits,
            terms: None,
            max_terms: 800,
        };
        let shape = certified_shape(&p, &zero, &request).unwrap();
        let d = shape_distance(&p, &zero, &shape, &Rational::from(1), digits);
        let bounds = d.distance.as_ref().expect("a proved distance");
        assert!(matches!(shape, amdm::modes::CertifiedShape::Piecewise { .. }));
        let sigma = uniform_shape_sigma(false, &x);
        let nose = uniform_shape(false, &x, &sigma, &Float::with_val(PREC, 1))[0].clone();
        let w = |eta: &Float| uniform_shape(false, &x, &sigma, eta).map(|v| v / &nose);
        for (piece, bound) in d.pieces.iter().zip(bounds) {
            let c: Vec<Float> = piece.decimals.iter().map(|s| read(s)).collect();
            let (gap, size) = worst_on_piece(&c, &piece.piece.start, &piece.piece.end, 40, &w);
            let what = format!("tip-mass cantilever mode {}", i + 1);
            eprintln!(
                "{what}: gap {gap:?} size {size:?} bound {:?} parts {:?}",
                bound.bound, bound.parts
            );
            assert_within(bound, &gap, &size, 10f64.powi(3 - digits as i32), &what);
        }
    }
}

/// λ1 = x⁴ of the closed form as an exact rational (a 320-bit dyadic).
fn lambda_of(x: &Float) -> Rational {
    Float::with_val(PREC, x.pow(4u32)).to_rational().unwrap()
}

/// w^(m) of the nose-normalised free–free shape, any m: the derivatives
/// repeat with period 4 times x⁴.
fn derivative(x: &Float, sigma: &Float, nose: &Float, eta: &Float, m: usize) -> Float {
    let base = uniform_shape(true, x, sigma, eta)[m % 4].clone() / nose;
    base * Float::with_val(PREC, x.pow(4 * (m / 4) as u32))
}

/// The spread part (λ1 over its enclosure, the null vector and the
/// normaliser taken over it) is what matters when the enclosure is wide: an
/// enclosure [λ* − 2ε, λ* + ε/128] of the free–free λ*, the shape exported
/// at its midpoint as `amdm mode` does. The true shape at λ* is then about
/// ε |∂w/∂λ1| away, and the series part sees only the exported series'
/// truncation.
#[test]
fn a_wide_enclosure_is_covered_by_the_spread_part() {
    let p = uniform(EndCondition::Free, EndCondition::Free);
    let zero = Rational::new();
    let x = uniform_roots(UniformEnds::FreeFree, 1, PREC).remove(0);
    let lambda = lambda_of(&x);
    let eps = Rational::from((11, 1u64 << 18));
    let lo = &lambda - Rational::from(&eps * 2u32);
    let hi = &lambda + Rational::from(&eps / 128u32);
    let mid = Rational::from(&lo + &hi) / 2u32;
    let shape = ModeShape::at(&p, &zero, &mid, 1, 160, 256).unwrap();
    // the bounds are dyadic and 400 bits hold them exactly
    let exact = |r: &Rational| {
        let f = Float::with_val(400, r);
        assert_eq!(f.to_rational().as_ref(), Some(r));
        f
    };
    let solved = SolvedMode {
        index: 1,
        bounds: RootBounds::from_lambda1(exact(&lo), exact(&hi)),
        terms: 160,
        converged: true,
        status: "certified".into(),
    };
    let shape = CertifiedShape::Series { solved, shape };
    let d = shape_distance(&p, &zero, &shape, &Rational::from(1), 30);
    let bound = &d.distance.as_ref().expect("a proved distance")[0];
    let sigma = uniform_shape_sigma(true, &x);
    let nose = uniform_shape(true, &x, &sigma, &Float::with_val(PREC, 1))[0].clone();
    let w = |eta: &Float| uniform_shape(true, &x, &sigma, eta).map(|v| v / &nose);
    let piece = &d.pieces[0];
    let c: Vec<Float> = piece.decimals.iter().map(|s| read(s)).collect();
    let (gap, size) = worst_on_piece(&c, &piece.piece.start, &piece.piece.end, 200, &w);
    // δ within 10^-4 of the scale: ε ≈ 4·10^-5 and ∂w/∂λ1 = O(1/λ1)
    assert_within(bound, &gap, &size, 1e-4, "free–free mode 1, wide enclosure");
    for (k, g) in gap.iter().enumerate() {
        let without = Float::with_val(64, &bound.parts.series[k] + &bound.parts.tail[k]);
        assert!(
            *g > without,
            "k = {k}: the gap {g} is within the series and tail parts {without} alone"
        );
    }
}

/// The tail part is what matters on a coarse truncation: 32 pieces, each
/// the degree-7 Taylor polynomial of the closed form about its start, and
/// the true series kept to 8 terms on each step (the rest folded into the
/// tail). The exported and kept coefficients then agree, and the distance,
/// (x/32)^8/8! or so, is the tail's.
#[test]
fn a_coarse_truncation_is_covered_by_the_tail_part() {
    let p = uniform(EndCondition::Free, EndCondition::Free);
    let zero = Rational::new();
    let x = uniform_roots(UniformEnds::FreeFree, 1, PREC).remove(0);
    let lambda = lambda_of(&x);
    let tiny = Rational::from(1) >> 200u32;
    let (lo, hi) = (Rational::from(&lambda - &tiny), Rational::from(&lambda + &tiny));
    let sigma = uniform_shape_sigma(true, &x);
    let nose = uniform_shape(true, &x, &sigma, &Float::with_val(PREC, 1))[0].clone();
    let count = 32u32;
    let pieces: Vec<ExportedPiece> = (0..count)
        .map(|j| {
            let (a, b) = (Rational::from((j, count)), Rational::from((j + 1, count)));
            let at = Float::with_val(PREC, &a);
            let h = Float::with_val(PREC, Rational::from((1, count)));
            let mut scale = Float::with_val(PREC, 1);
            let coefficients = (0..8)
                .map(|m| {
                    if m > 0 {
                        scale = Float::with_val(PREC, &scale * &h) / m as u32;
                    }
                    let c = Float::with_val(PREC, derivative(&x, &sigma, &nose, &at, m) * &scale);
                    c.to_rational().unwrap()
                })
                .collect();
            ExportedPiece {
                start: a,
                end: b,
                coefficients,
            }
        })
        .collect();
    let request = DistanceRequest {
        normalised_at: Rational::from(1),
        precision: 256,
        max_terms: amdm::certify::DEFAULT_MAX_STEP_TERMS,
        kept_terms: Some(8),
    };
    let d = exported_shape_distance(&p, &zero, [&lo, &hi], &pieces, &request).unwrap();
    let w = |eta: &Float| uniform_shape(true, &x, &sigma, eta).map(|v| v / &nose);
    let mut tail_needed = 0;
    for (piece, bound) in pieces.iter().zip(&d) {
        let c: Vec<Float> = piece.coefficients.iter().map(|r| Float::with_val(PREC, r)).collect();
        let (gap, size) = worst_on_piece(&c, &piece.start, &piece.end, 40, &w);
        for (k, g) in gap.iter().enumerate() {
            assert!(*g <= bound.bound[k], "k = {k}: {g} above δ = {}", bound.bound[k]);
        }
        // the value to (x/32)^8/8! or so, with room
        assert!(
            bound.bound[0] <= 1e-9 * size[0].to_f64().max(1.0),
            "δ0 = {}",
            bound.bound[0]
        );
        let without = Float::with_val(64, &bound.parts.series[0] + &bound.parts.spread[0]);
        if gap[0] > without {
            tail_needed += 1;
        }
    }
    assert_eq!(tail_needed, count, "the tail part is needed on every piece");
}
