//! The summary, JSON and figure of a general beam's mode shape
//! ([`crate::modes::PiecewiseShape`]); the CSV is [`super::mode::mode_csv`].

use super::mode::{SIGN_CONVENTION, mode_object, number, shape_figure};
use super::plot::Figure;
use super::{InputEcho, decimal, midpoint};
use crate::modes::{PiecewiseResiduals, PiecewiseShape, Sample, ShapeDistance, SolvedMode};
use rug::Float;
use rug::float::Round;
use serde_json::{Value, json};

/// What the shape is, in one sentence for outputs.
const PIECEWISE: &str = "piecewise: on each sub-piece [a, b], φ̄(η) = Σ_m c̄_m t^m with t = (η − a)/(b − a); exact series at an exact λ1 inside the certified enclosure, the state handed between sub-pieces rounded to prec + 64 bits, across stations by their jump conditions";

fn residuals_json(r: &PiecewiseResiduals) -> Value {
    let up = |x: &Float| number(x, 3, Round::Up);
    json!({
        "ode_sup_bound": up(&r.ode),
        "left": r.left.iter().map(up).collect::<Vec<_>>(),
        "right": r.right.iter().map(up).collect::<Vec<_>>(),
        "continuity": up(&r.continuity),
        "meaning": "upper bounds for the normalised shape φ/√N with the exact sub-piece polynomials, before their coefficients were rounded to the decimals exported (those are not bounded here): sup of |Eq. (17) residual| on each sub-piece (sum of |exact residual coefficients|), |condition| at each end, and the largest mismatch of (φ, φ', φ'', φ''') where one sub-piece hands over to the next",
    })
}

/// `mode --export json` for a general beam.
pub fn piecewise_json(
    input: &InputEcho,
    solved: &SolvedMode,
    shape: &PiecewiseShape,
    residuals: &PiecewiseResiduals,
    digits: u32,
    dimensional: Option<Value>,
) -> Value {
    let pieces: Vec<Value> = shape
        .pieces
        .iter()
        .map(|p| {
            let coeffs: Vec<String> = p
                .polynomial
                .coefficients()
                .iter()
                .map(|c| {
                    let x = Float::with_val(shape.prec + 32, c) / &shape.norm;
                    number(&Float::with_val(shape.prec, &x), digits, Round::Nearest)
                })
                .collect();
            json!({ "start": p.start.to_string(), "end": p.end.to_string(), "coefficients": coeffs })
        })
        .collect();
    let mut v = json!({
        "input": input,
        "mode": mode_object(solved, shape.index, digits, None),
        "lambda1_exact": shape.lambda1.to_string(),
        "lambda1": decimal(&Float::with_val(shape.prec, &shape.lambda1), digits, Round::Nearest),
        "lambda1_is": "the midpoint of the mode's certified λ1 enclosure, an exact (dyadic) rational",
        "terms": shape.terms,
        "boundary_row_used": shape.row,
        "normalisation_constant": decimal(&shape.norm, digits, Round::Nearest),
        "normalisation": "Eq. (40): φ̄ = φ/√N with N = ∫₀¹ φ² dη exact over Q",
        "sign_convention": SIGN_CONVENTION,
        "shape": PIECEWISE,
        "pieces": pieces,
        "residuals": residuals_json(residuals),
    });
    if let Some(d) = dimensional {
        v.as_object_mut().expect("object").insert("dimensional".into(), d);
    }
    v
}

/// The readable summary of `amdm mode` for a general beam.
pub fn piecewise_summary(
    input: &InputEcho,
    solved: &SolvedMode,
    shape: &PiecewiseShape,
    residuals: &PiecewiseResiduals,
    samples: &[Sample],
    digits: u32,
) -> String {
    let b = &solved.bounds;
    let mut out = format!(
        "amdm mode {}: {} beam, λ2 {}, ends {}–{}, model {}\n",
        shape.index,
        input.taper,
        input.show(&input.thrust_lambda2),
        input.left,
        input.right,
        input.model
    );
    out.push_str(&format!(
        "Ω = {} ({}), λ1 = {} (an exact rational inside the enclosure)\n",
        decimal(&midpoint(&b.omega_lo, &b.omega_hi), digits, Round::Nearest),
        solved.status,
        decimal(&Float::with_val(shape.prec, &shape.lambda1), digits, Round::Nearest),
    ));
    out.push_str(&format!(
        "φ̄ on {} sub-pieces (n ≤ {} terms each), normalised ∫₀¹ φ̄² dη = 1 (√N = {}); sign: {}\n",
        shape.pieces.len(),
        shape.terms,
        decimal(&shape.norm, digits.min(12), Round::Nearest),
        SIGN_CONVENTION
    ));
    let up = |x: &Float| number(x, 3, Round::Up);
    out.push_str(&format!(
        "residual bounds: ODE ≤ {}, η = 0: {} {}, η = 1: {} {}, hand-over ≤ {}\n",
        up(&residuals.ode),
        up(&residuals.left[0]),
        up(&residuals.left[1]),
        up(&residuals.right[0]),
        up(&residuals.right[1]),
        up(&residuals.continuity)
    ));
    out.push_str(&super::mode::sample_table(samples, digits));
    out
}

/// φ̄ and φ̄''/Ω of a general beam's mode on one set of axes.
pub fn piecewise_figure(input: &InputEcho, solved: &SolvedMode, shape: &PiecewiseShape, samples: &[Sample]) -> Figure {
    let title = format!(
        "Mode {} of the {} beam, λ2 {}, {}–{}",
        shape.index,
        input.taper,
        input.show(&input.thrust_lambda2),
        input.left,
        input.right
    );
    shape_figure(
        title,
        &format!("{} sub-pieces", shape.pieces.len()),
        solved,
        shape.index,
        samples,
    )
}

/// What the `true_distance` block of `mode --export json` is, in one sentence.
const TRUE_DISTANCE: &str = "the shape above divided exactly by its value at the normalising station, rounded to coefficient_digits significant digits; on each piece, with t = (η − start)/(end − start), delta[k] is a proved bound of sup over the piece of |P^(k)(η) − w^(k)(η)| (η-derivatives, k = 0..3) for P the polynomial with exactly these decimal coefficients and w the true eigenfunction with w = 1 there (docs/method.md §5.11.1); delta_parts: the exported series against the true one's enclosed coefficients, λ1 over its certified enclosure (with the null vector and the normaliser), the true series' tail (their largest values over the piece's steps)";

/// The `true_distance` block of `mode --export json`: the shape normalised
/// at the nose with the proved distance δ_k of each piece to the true
/// eigenfunction so normalised, or `distance_proved: false` and the reason
/// (docs/method.md §5.11.1).
///
/// ```no_run
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::modes::{ShapeRequest, certified_shape, shape_distance};
/// use amdm::report::mode_pieces::distance_json;
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// let r = ShapeRequest { mode: 1, digits: 12, terms: None, max_terms: 600 };
/// let s = certified_shape(&p, &Rational::new(), &r).unwrap();
/// let v = distance_json(&shape_distance(&p, &Rational::new(), &s, &Rational::from(1), 12));
/// assert_eq!(v["distance_proved"], true);
/// ```
pub fn distance_json(d: &ShapeDistance) -> Value {
    let up = |x: &Float| number(x, 3, Round::Up);
    let four = |x: &[Float; 4]| x.iter().map(up).collect::<Vec<_>>();
    let normalisation = if d.normalised_at == 1 {
        "nose: w(1) = 1, as amdm modal's default".to_string()
    } else {
        format!("w = 1 at η = {}", d.normalised_at)
    };
    let enclosure = |r: &rug::Rational, round: Round| number(&Float::with_val_round(64, r, round).0, 17, round);
    let mut v = json!({
        "normalisation": normalisation,
        "exported_normalisation": "the pieces or coefficients above keep Eq. (40)'s normalisation, ∫₀¹ φ̄² dη = 1, and its sign convention",
        "lambda1_enclosure": [enclosure(&d.lambda1[0], Round::Down), enclosure(&d.lambda1[1], Round::Up)],
        "coefficient_digits": d.digits,
        "variable": "t = (eta - start)/(end - start) on each piece",
    });
    let bounds = d.distance.as_ref().ok();
    let pieces: Vec<Value> = d
        .pieces
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let mut piece = json!({
                "start": p.piece.start.to_string(),
                "end": p.piece.end.to_string(),
                "coefficients": p.decimals,
            });
            if let Some(b) = bounds.and_then(|b| b.get(i)) {
                piece["delta"] = json!(four(&b.bound));
                piece["delta_parts"] = json!({
                    "series": four(&b.parts.series),
                    "spread": four(&b.parts.spread),
                    "tail": four(&b.parts.tail),
                });
            }
            piece
        })
        .collect();
    v["pieces"] = json!(pieces);
    match &d.distance {
        Ok(_) => {
            v["distance_proved"] = json!(true);
            v["meaning"] = json!(TRUE_DISTANCE);
        }
        Err(why) => {
            v["distance_proved"] = json!(false);
            v["reason"] = json!(format!("not proved: {why}"));
            v["meaning"] = json!(
                "the shape above divided by its value at the normalising station; no distance to the true eigenfunction is proved (see reason)"
            );
        }
    }
    v
}
