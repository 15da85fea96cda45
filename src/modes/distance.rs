//! The exported shape normalised at a station (the nose by default, as
//! `amdm modal`), with the proved distance of each piece to the true
//! eigenfunction under the same normalisation (docs/method.md §5.11.1).
//!
//! The shape of [`super::CertifiedShape`] keeps its own normalisation
//! (Eq. 40, ∫₀¹ φ̄² dη = 1); its pieces divided exactly by the shape's value
//! at η_N are rounded to decimals, read back exactly, and those exact
//! polynomials are what [`crate::certify::exported_shape_distance`] bounds.

use super::CertifiedShape;
use crate::boundary::Problem;
use crate::certify::{
    DEFAULT_MAX_STEP_TERMS, DistanceRequest, EigenfunctionStop, ExportedPiece, PieceDistance, exported_shape_distance,
};
use crate::poly::poly_eval;
use rug::float::Round;
use rug::{Float, Rational};

/// Significant digits the normalised coefficients carry beyond those asked:
/// their rounding then stays far below the distance the proof gives.
pub const DISTANCE_GUARD_DIGITS: u32 = 4;

/// One piece of the normalised shape: the exact polynomial the distance is
/// proved for and its coefficients as the decimals that are that polynomial.
#[derive(Clone, Debug)]
pub struct NormalisedPiece {
    /// The piece, its coefficients the decimals' exact values.
    pub piece: ExportedPiece,
    /// The coefficients in t as decimal strings.
    pub decimals: Vec<String>,
}

/// Why no distance is proved.
#[derive(Clone, Debug, PartialEq)]
pub enum DistanceUnproved {
    /// The eigenfunction's proof stopped.
    Proof(EigenfunctionStop),
    /// The exported shape is 0 at the normalising station: it cannot be
    /// scaled to 1 there.
    ExportedVanishes,
}

impl std::fmt::Display for DistanceUnproved {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DistanceUnproved::Proof(stop) => stop.fmt(f),
            DistanceUnproved::ExportedVanishes => {
                write!(f, "the exported shape is 0 at the normalising station")
            }
        }
    }
}

/// The normalised shape and, where proved, the distance of each piece.
#[derive(Clone, Debug)]
pub struct ShapeDistance {
    /// η_N, where the shape and the true eigenfunction are 1.
    pub normalised_at: Rational,
    /// Significant digits of the decimals.
    pub digits: u32,
    /// The pieces (empty when the shape vanishes at η_N).
    pub pieces: Vec<NormalisedPiece>,
    /// The λ1 enclosure the proof is over (the certified one).
    pub lambda1: [Rational; 2],
    /// The proved distances, piece by piece, or why there are none.
    pub distance: Result<Vec<PieceDistance>, DistanceUnproved>,
}

/// The pieces of a shape in their own variable (the single series: one
/// piece, [0, 1] in η), unnormalised and exact.
fn raw_pieces(shape: &CertifiedShape) -> Vec<ExportedPiece> {
    match shape {
        CertifiedShape::Series { shape, .. } => vec![ExportedPiece {
            start: Rational::new(),
            end: Rational::from(1),
            coefficients: shape.polynomial.coefficients(),
        }],
        CertifiedShape::Piecewise { shape, .. } => shape
            .pieces
            .iter()
            .map(|p| ExportedPiece {
                start: p.start.clone(),
                end: p.end.clone(),
                coefficients: p.polynomial.coefficients(),
            })
            .collect(),
    }
}

/// The shape's value at η (the first piece holding it), exactly.
fn value_at(pieces: &[ExportedPiece], eta: &Rational) -> Option<Rational> {
    pieces.iter().find_map(|p| {
        let (lo, hi) = if p.start <= p.end {
            (&p.start, &p.end)
        } else {
            (&p.end, &p.start)
        };
        (lo <= eta && eta <= hi).then(|| {
            let t = Rational::from(eta - &p.start) / Rational::from(&p.end - &p.start);
            poly_eval(&p.coefficients, &t)
        })
    })
}

/// `x` in scientific decimal with `digits` significant digits, rounded to
/// nearest, and its exact value.
fn decimal_of(x: &Rational, digits: u32) -> (String, Rational) {
    if x.is_zero() {
        return ("0".to_string(), Rational::new());
    }
    let bits = (f64::from(digits) * std::f64::consts::LOG2_10) as u32 + 32;
    let f = Float::with_val(bits, x);
    let (negative, s, exp) = f.to_sign_string_exp_round(10, Some(digits as usize), Round::Nearest);
    let exp = exp.unwrap_or(0) - 1;
    let (head, tail) = s.split_at(1);
    let sign = if negative { "-" } else { "" };
    let text = if tail.is_empty() {
        format!("{sign}{head}e{exp}")
    } else {
        format!("{sign}{head}.{tail}e{exp}")
    };
    let exact = crate::exact::decimal_value(&text).expect("a decimal just written");
    (text, exact)
}

/// The pieces divided by `scale` and rounded to `digits` significant digits.
fn normalised_pieces(pieces: &[ExportedPiece], scale: &Rational, digits: u32) -> Vec<NormalisedPiece> {
    pieces
        .iter()
        .map(|p| {
            let (decimals, coefficients): (Vec<String>, Vec<Rational>) = p
                .coefficients
                .iter()
                .map(|c| decimal_of(&Rational::from(c / scale), digits))
                .unzip();
            NormalisedPiece {
                piece: ExportedPiece {
                    start: p.start.clone(),
                    end: p.end.clone(),
                    coefficients,
                },
                decimals,
            }
        })
        .collect()
}

/// The certified shape of `problem` at λ2 = `lambda2`, normalised to 1 at
/// `normalised_at` (1: the nose) with `digits` + [`DISTANCE_GUARD_DIGITS`]
/// significant digits, and the proved distance of each piece to the true
/// eigenfunction so normalised, with its first three derivatives
/// (docs/method.md §5.11.1).
///
/// ```no_run
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::modes::{ShapeRequest, certified_shape, shape_distance};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// let r = ShapeRequest { mode: 1, digits: 12, terms: None, max_terms: 600 };
/// let s = certified_shape(&p, &Rational::new(), &r).unwrap();
/// let d = shape_distance(&p, &Rational::new(), &s, &Rational::from(1), 12);
/// let delta = &d.distance.unwrap()[0].bound;
/// assert!(delta[0] < 1e-9);
/// ```
pub fn shape_distance(
    problem: &Problem,
    lambda2: &Rational,
    shape: &CertifiedShape,
    normalised_at: &Rational,
    digits: u32,
) -> ShapeDistance {
    let b = &shape.solved().bounds;
    let lambda1 = [
        b.lambda1_lo.to_rational().expect("a finite enclosure"),
        b.lambda1_hi.to_rational().expect("a finite enclosure"),
    ];
    let raw = raw_pieces(shape);
    let digits = digits + DISTANCE_GUARD_DIGITS;
    let scale = value_at(&raw, normalised_at).filter(|v| !v.is_zero());
    let pieces = scale
        .as_ref()
        .map_or_else(Vec::new, |s| normalised_pieces(&raw, s, digits));
    let distance = match scale {
        None => Err(DistanceUnproved::ExportedVanishes),
        Some(_) => {
            let exact: Vec<ExportedPiece> = pieces.iter().map(|p| p.piece.clone()).collect();
            let request = DistanceRequest {
                normalised_at: normalised_at.clone(),
                precision: crate::roots::precision_for(digits) + 64,
                max_terms: DEFAULT_MAX_STEP_TERMS,
                kept_terms: None,
            };
            exported_shape_distance(problem, lambda2, [&lambda1[0], &lambda1[1]], &exact, &request)
                .map_err(DistanceUnproved::Proof)
        }
    };
    ShapeDistance {
        normalised_at: normalised_at.clone(),
        digits,
        pieces,
        lambda1,
        distance,
    }
}
