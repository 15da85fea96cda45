//! Exports of one mode shape (`amdm mode`): JSON, CSV, a readable summary and
//! a figure.

use crate::boundary::Problem;
use crate::modes::{CertifiedShape, ModeShape, Residuals, Sample, ShapeDistance, SolvedMode};
use crate::report::plot::{Figure, Panel, Series, Style};
use crate::report::{InputEcho, decimal, midpoint};
use crate::units::PhysicalBeam;
use rug::float::Round;
use serde_json::{Value, json};

/// The sign convention, as stated in every export.
pub const SIGN_CONVENTION: &str = "the first non-zero of φ(0), φ'(0), φ''(0), φ'''(0) is positive";

/// The normalisation, as stated in every export.
pub const NORMALISATION: &str = "Eq. (40): φ̄ = φ/√N with N = ∫₀¹ φ² dη exact over Q; √N and each coefficient c_m/√N computed in MPFR with 32 guard bits, rounded to nearest";

/// `x` with `digits` significant digits: plain decimal notation from 10⁻⁶ up,
/// scientific below (so a value that is 0 to the working precision, such as
/// φ̄''(1) at a free end, does not print as a long run of zeros), rounded in
/// the given direction.
///
/// ```
/// use amdm::report::mode::number;
/// use rug::{Float, float::Round};
/// assert_eq!(number(&Float::with_val(64, 0.25), 3, Round::Nearest), "0.250");
/// assert_eq!(number(&Float::with_val(64, -6.9e-24), 2, Round::Nearest), "-6.9e-24");
/// assert_eq!(number(&Float::with_val(64, 0), 2, Round::Nearest), "0");
/// ```
pub fn number(x: &rug::Float, digits: u32, round: Round) -> String {
    let tiny = rug::Float::with_val(64, 1e-6);
    if x.is_zero() || x.clone().abs() >= tiny {
        return decimal(x, digits, round);
    }
    let (negative, s, exp) = x.to_sign_string_exp_round(10, Some(digits.max(1) as usize), round);
    let exp = exp.unwrap_or(0) - 1;
    let (head, tail) = s.split_at(1);
    let mantissa = if tail.is_empty() {
        head.to_string()
    } else {
        format!("{head}.{tail}")
    };
    format!("{}{mantissa}e{exp}", if negative { "-" } else { "" })
}

fn residuals_json(r: &Residuals, of: &str) -> Value {
    let up = |x: &rug::Float| number(x, 3, Round::Up);
    json!({
        "ode_sup_bound": up(&r.ode),
        "left": r.left.iter().map(up).collect::<Vec<_>>(),
        "right": r.right.iter().map(up).collect::<Vec<_>>(),
        "meaning": format!("upper bounds: sup over [0,1] of |(pφ̄″)″ + λ2(a2φ̄″ + a1φ̄′) − λ1 qφ̄| (sum of |exact residual coefficients|), and |condition| at each end, for {of}"),
    })
}

/// The `mode` object of a shape's JSON: index, Ω with its outward-rounded
/// bounds, the status, and the determinant's order where there is one.
pub fn mode_object(solved: &SolvedMode, index: usize, digits: u32, determinant_terms: Option<usize>) -> Value {
    let b = &solved.bounds;
    let mut v = json!({
        "index": index,
        "omega": decimal(&midpoint(&b.omega_lo, &b.omega_hi), digits, Round::Nearest),
        "omega_lower": decimal(&b.omega_lo, digits + 5, Round::Down),
        "omega_upper": decimal(&b.omega_hi, digits + 5, Round::Up),
        "status": solved.status,
    });
    if b.lambda1_hi < 0 {
        // the Ω fields hold the growth rate √(−λ1) (modes::negative_mode)
        v = json!({
            "index": index,
            "kind": "negative",
            "lambda1_lower": decimal(&b.lambda1_lo, digits + 5, Round::Down),
            "lambda1_upper": decimal(&b.lambda1_hi, digits + 5, Round::Up),
            "growth_rate": decimal(&midpoint(&b.omega_lo, &b.omega_hi), digits, Round::Nearest),
            "growth_rate_lower": decimal(&b.omega_lo, digits + 5, Round::Down),
            "growth_rate_upper": decimal(&b.omega_hi, digits + 5, Round::Up),
            "status": solved.status,
        });
    }
    if let Some(n) = determinant_terms {
        v["determinant_terms"] = json!(n);
    }
    v
}

/// The coefficients of φ̄ as exported, their number of significant digits, and
/// the bounds of exactly those decimals (read back exactly, never through a
/// bounded parser).  A coefficient's rounding error reaches the residual of
/// Eq. (17) amplified by up to m⁴ (through (pφ̄'')''), so when `digits` digits
/// would leave the exported bounds above 10^-digits (or above twice those of
/// the unrounded polynomial, when larger), more digits are exported, as many
/// as the shape's working precision carries.
pub fn exported_coefficients(
    problem: &Problem,
    shape: &ModeShape,
    before: &Residuals,
    digits: u32,
) -> (Vec<String>, u32, crate::modes::ExportedBounds) {
    let prec = shape.prec;
    // a tolerance, not a bound: its rounding does not matter
    let tol = rug::Float::with_val(
        64,
        rug::ops::Pow::pow(rug::Float::with_val(64, 10u32), -(digits as i32)),
    );
    let allowed = |b: &rug::Float| {
        let twice = rug::Float::with_val(64, b * 2u32);
        if twice > tol { twice } else { tol.clone() }
    };
    // digits the working precision carries (4 guard bits kept)
    let carried = ((prec.saturating_sub(4)) as f64 * std::f64::consts::LOG10_2) as u32;
    let mut d = digits;
    loop {
        let exported: Vec<String> = shape
            .coefficients()
            .iter()
            .map(|c| number(c, d, Round::Nearest))
            .collect();
        let exact: Option<Vec<rug::Rational>> = exported.iter().map(|t| crate::exact::decimal_value(t)).collect();
        let bounds = match &exact {
            Some(e) => crate::modes::exported_bounds(problem, shape, e, 64),
            None => crate::modes::ExportedBounds::unknown(),
        };
        let r = &bounds.residuals;
        let good = r.ode <= allowed(&before.ode)
            && r.right.iter().zip(&before.right).all(|(x, b)| *x <= allowed(b))
            && r.left.iter().zip(&before.left).all(|(x, b)| *x <= allowed(b))
            && bounds.normalisation_error <= tol;
        if good || d >= carried || exact.is_none() {
            return (exported, d, bounds);
        }
        d = (d + 3).min(carried);
    }
}

/// The `mode --export json` object: the mode, the exact λ1 the coefficients
/// were evaluated at, the normalisation constant √N, the coefficients of φ̄ as
/// decimal strings with `digits` significant digits, and the residuals.
pub fn mode_json(
    problem: &crate::boundary::Problem,
    input: &InputEcho,
    solved: &SolvedMode,
    shape: &ModeShape,
    residuals: &Residuals,
    digits: u32,
    dimensional: Option<Value>,
) -> Value {
    let (exported, coefficient_digits, bounds) = exported_coefficients(problem, shape, residuals, digits);
    let mut v = json!({
        "input": input,
        "mode": mode_object(solved, shape.index, digits, Some(solved.terms)),
        "lambda1_exact": shape.lambda1.to_string(),
        "lambda1": decimal(&rug::Float::with_val(shape.prec, &shape.lambda1), digits, Round::Nearest),
        "lambda1_is": "the midpoint of the mode's λ1 enclosure, an exact (dyadic) rational",
        "terms": shape.terms,
        "boundary_row_used": shape.row,
        "normalisation_constant": decimal(&shape.norm, digits, Round::Nearest),
        "normalisation_constant_is": "√N for φ scaled so that its first non-zero initial value is 1 (φ̄ = φ/√N)",
        "normalisation": NORMALISATION,
        "sign_convention": SIGN_CONVENTION,
        "variable": "eta",
        "coefficients": exported,
        "coefficient_digits": coefficient_digits,
        "coefficient_digits_are": "significant digits of each exported coefficient: the digits asked, or more where the rounding to those would leave the exported polynomial's bounds above 10^-digits (or above twice the unrounded polynomial's)",
        "residuals": residuals_json(&bounds.residuals, "the polynomial with exactly the exported decimal coefficients (evaluated exactly at lambda1_exact)"),
        "normalisation_error": number(&bounds.normalisation_error, 3, Round::Up),
        "normalisation_error_is": "|∫₀¹ φ̄² dη − 1| for the exported coefficients, exactly, rounded up",
        "residuals_before_rounding": residuals_json(residuals, "φ/√N with φ the exact polynomial, before its coefficients were rounded to the digits asked"),
    });
    if let Some(d) = dimensional {
        v.as_object_mut().expect("object").insert("dimensional".into(), d);
    }
    v
}

/// `mode --export csv`: η, φ̄, φ̄', φ̄'' (the curvature is what strain gauges
/// and IMUs respond to), `digits` significant digits each.
///
/// ```
/// use amdm::modes::Sample;
/// use amdm::report::mode::mode_csv;
/// use rug::{Float, Rational};
/// let s = Sample { eta: Rational::from((1, 2)), values: [Float::with_val(53, 1.5), Float::with_val(53, -2), Float::with_val(53, 0.25)] };
/// assert_eq!(mode_csv(&[s], 3), "eta,phi,dphi_deta,d2phi_deta2\n0.5,1.50,-2.00,0.250\n");
/// ```
pub fn mode_csv(samples: &[Sample], digits: u32) -> String {
    let mut out = String::from("eta,phi,dphi_deta,d2phi_deta2\n");
    for s in samples {
        let eta = rug::Float::with_val(64, &s.eta);
        let eta = if s.eta.is_zero() {
            "0".to_string()
        } else {
            trim_decimal(&decimal(&eta, 17, Round::Nearest))
        };
        out.push_str(&eta);
        for v in &s.values {
            out.push(',');
            out.push_str(&number(v, digits, Round::Nearest));
        }
        out.push('\n');
    }
    out
}

fn trim_decimal(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

/// The readable summary printed by `amdm mode` without `--export`.
pub fn mode_summary(
    input: &InputEcho,
    solved: &SolvedMode,
    shape: &ModeShape,
    residuals: &Residuals,
    samples: &[Sample],
    digits: u32,
) -> String {
    let b = &solved.bounds;
    let mut out = format!(
        "amdm mode {}: {} taper, α {}, β {}, λ2 {}, ends {}–{}, model {}\n",
        shape.index,
        input.taper,
        input.show(&input.alpha),
        input.show(&input.beta),
        input.show(&input.thrust_lambda2),
        input.left,
        input.right,
        input.model
    );
    out.push_str(&format!(
        "{} = {} ({}), λ1 = {} (exact rational at which C_m were evaluated: {})\n",
        frequency_name(solved),
        decimal(&midpoint(&b.omega_lo, &b.omega_hi), digits, Round::Nearest),
        solved.status,
        decimal(
            &rug::Float::with_val(shape.prec, &shape.lambda1),
            digits,
            Round::Nearest
        ),
        abbreviate(&shape.lambda1.to_string())
    ));
    out.push_str(&format!(
        "φ̄ = Σ_{{m<{}}} c̄_m η^m, normalised ∫₀¹ φ̄² dη = 1 (√N = {}); sign: {}\n",
        shape.terms,
        decimal(&shape.norm, digits.min(12), Round::Nearest),
        SIGN_CONVENTION
    ));
    let up = |x: &rug::Float| number(x, 3, Round::Up);
    out.push_str(&format!(
        "residual bounds: ODE ≤ {}, η = 0: {} {}, η = 1: {} {}\n",
        up(&residuals.ode),
        up(&residuals.left[0]),
        up(&residuals.left[1]),
        up(&residuals.right[0]),
        up(&residuals.right[1])
    ));
    out.push_str(&sample_table(samples, digits));
    out
}

/// The table of η, φ̄, φ̄', φ̄'' printed by `amdm mode`.
pub fn sample_table(samples: &[Sample], digits: u32) -> String {
    let w = digits as usize + 4;
    let mut out = format!("{:>6}  {:<w$}  {:<w$}  {:<w$}\n", "η", "φ̄", "φ̄'", "φ̄''");
    for s in samples {
        let eta = rug::Float::with_val(64, &s.eta);
        out.push_str(&format!(
            "{:>6}  {:<w$}  {:<w$}  {:<w$}\n",
            trim_decimal(&decimal(&eta, 4, Round::Nearest)),
            number(&s.values[0], digits, Round::Nearest),
            number(&s.values[1], digits, Round::Nearest),
            number(&s.values[2], digits, Round::Nearest),
        ));
    }
    out
}

fn abbreviate(s: &str) -> String {
    if s.len() > 60 {
        format!("{}…({} chars; full value in --export json)", &s[..30], s.len())
    } else {
        s.to_string()
    }
}

/// Drawing coordinates of φ̄ (or a derivative, `which` = 0, 1, 2) on a grid.
pub fn curve(samples: &[Sample], which: usize) -> Vec<(f64, f64)> {
    samples
        .iter()
        .map(|s| (s.eta.to_f64(), s.values[which].to_f64()))
        .collect()
}

/// `mode --export svg|png`: φ̄, and φ̄''/Ω (the curvature, scaled by 1/Ω to
/// the size of φ̄) on the same axes. Drawn labels avoid the combining macron
/// of φ̄, which the embedded font renderer does not compose.
pub fn mode_figure(input: &InputEcho, solved: &SolvedMode, shape: &ModeShape, samples: &[Sample]) -> Figure {
    let title = format!(
        "Mode {} of the {} beam, α {}, λ2 {}, {}–{}",
        shape.index,
        input.taper,
        input.show(&input.alpha),
        input.show(&input.thrust_lambda2),
        input.left,
        input.right
    );
    shape_figure(
        title,
        &format!("n = {} terms", shape.terms),
        solved,
        shape.index,
        samples,
    )
}

/// "Ω", or "√(−λ1)" for a negative real eigenvalue (a statically unstable
/// mode, whose bounds carry the growth rate in the Ω fields).
fn frequency_name(solved: &SolvedMode) -> &'static str {
    if solved.bounds.lambda1_hi < 0 {
        "√(−λ1)"
    } else {
        "Ω"
    }
}

/// φ̄ and φ̄''/Ω of mode `index` on one set of axes, under `title`; `detail`
/// (the truncation order or the sub-pieces) goes into the panel's title.
pub fn shape_figure(title: String, detail: &str, solved: &SolvedMode, index: usize, samples: &[Sample]) -> Figure {
    let b = &solved.bounds;
    let omega = decimal(&midpoint(&b.omega_lo, &b.omega_hi), 8, Round::Nearest);
    let omega_f = midpoint(&b.omega_lo, &b.omega_hi);
    let curvature: Vec<(f64, f64)> = samples
        .iter()
        .map(|s| {
            (
                s.eta.to_f64(),
                rug::Float::with_val(64, &s.values[2] / &omega_f).to_f64(),
            )
        })
        .collect();
    Figure {
        title,
        panels: vec![Panel {
            title: format!(
                "{}{index} = {omega}, {detail}, normalised ∫₀¹ φ² dη = 1",
                frequency_name(solved)
            ),
            x_label: "η = x/l".into(),
            y_label: "normalised deflection".into(),
            series: vec![
                Series {
                    label: format!("φ{index}(η)"),
                    points: curve(samples, 0),
                    style: Style::Line,
                    colour: 0,
                },
                Series {
                    label: format!("curvature φ{index}''(η) / {}{index}", frequency_name(solved)),
                    points: curvature,
                    style: Style::Dashed,
                    colour: 1,
                },
            ],
            ..Default::default()
        }],
        size: (900, 620),
    }
}

/// The sampled shape in JSON: the CSV's columns and rows (the same rounding).
///
/// ```
/// use amdm::report::mode::samples_json;
/// let v = samples_json("eta,phi\n0,1.0\n1,-1.0\n");
/// assert_eq!(v["columns"][1], "phi");
/// assert_eq!(v["rows"][1][1], "-1.0");
/// ```
pub fn samples_json(csv: &str) -> Value {
    let mut lines = csv.lines();
    let columns: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    json!({"columns": columns, "rows": rows})
}

/// The readable summary of `amdm mode` for either shape: its first line, the
/// input's context lines, Ω, the shape, its residual bounds and the sampled
/// table, and ω and f when `dimensional` gives the SI beam.
pub fn certified_shape_summary(
    problem: &Problem,
    input: &InputEcho,
    shape: &CertifiedShape,
    grid: &[Sample],
    digits: u32,
    dimensional: Option<&PhysicalBeam>,
) -> String {
    let mut s = match shape {
        CertifiedShape::Series { solved, shape } => {
            mode_summary(input, solved, shape, &shape.residuals(problem), grid, digits)
        }
        CertifiedShape::Piecewise { solved, shape } => {
            super::mode_pieces::piecewise_summary(input, solved, shape, &shape.residuals(problem), grid, digits)
        }
    };
    if let Some(i) = s.find('\n') {
        s.insert_str(i + 1, &input.context_lines());
    }
    if let Some(d) = dimensional {
        s.push_str(&super::dimensional::dimensional_table(
            d,
            std::slice::from_ref(shape.solved()),
            digits,
        ));
    }
    s
}

/// `mode --export json` for either shape, with ω and f when `dimensional`
/// gives the SI beam, the sampled `grid` when `with_samples`, and the
/// `true_distance` block of `distance` (the shape normalised at the nose,
/// as `amdm modal`, with its proved distance to the true eigenfunction:
/// [`crate::modes::shape_distance`], docs/method.md §5.11.1).
#[allow(clippy::too_many_arguments)]
pub fn certified_shape_json(
    problem: &Problem,
    input: &InputEcho,
    shape: &CertifiedShape,
    grid: &[Sample],
    with_samples: bool,
    digits: u32,
    dimensional: Option<&PhysicalBeam>,
    distance: &ShapeDistance,
) -> Value {
    let d = dimensional.map(|d| super::dimensional::dimensional_json(d, std::slice::from_ref(shape.solved()), digits));
    let mut v = match shape {
        CertifiedShape::Series { solved, shape } => {
            mode_json(problem, input, solved, shape, &shape.residuals(problem), digits, d)
        }
        CertifiedShape::Piecewise { solved, shape } => {
            super::mode_pieces::piecewise_json(input, solved, shape, &shape.residuals(problem), digits, d)
        }
    };
    if with_samples {
        v["samples"] = samples_json(&mode_csv(grid, digits));
    }
    v["true_distance"] = super::mode_pieces::distance_json(distance);
    v
}

/// `mode --export svg|png` of an SI vehicle file: w (= 1 at the nose, or at
/// its largest |w| if the nose is a node) against x in metres on the left,
/// the curvature d²w/dx² (1/m²) on the right, the named stations marked on
/// both, titled with the vehicle's name and f in Hz (the midpoint of the
/// certified enclosure). The points are the shape's samples, scaled for
/// drawing; a station between samples is drawn on the line between them.
pub fn si_shape_figure(
    vehicle: &str,
    reference: &crate::vehicle::Reference,
    stations: &[crate::model::NamedStation],
    solved: &SolvedMode,
    index: usize,
    samples: &[Sample],
) -> Figure {
    let l = reference.length.to_f64();
    let b = &solved.bounds;
    let f = crate::units::frequencies_for_scale(&reference.frequency_scale(), &b.omega_lo, &b.omega_hi, 64);
    let hz = decimal(&midpoint(&f.hertz_lo, &f.hertz_hi), 6, Round::Nearest);
    let nose = samples.last().map_or(0.0, |s| s.values[0].to_f64());
    let largest = samples.iter().map(|s| s.values[0].to_f64().abs()).fold(0.0, f64::max);
    let (scale, norm) = if nose.abs() > 1e-6 * largest {
        (nose, "w = 1 at the nose")
    } else {
        (largest, "max |w| = 1 (the nose is a node)")
    };
    let scale = if scale == 0.0 { 1.0 } else { scale };
    let w: Vec<(f64, f64)> = samples
        .iter()
        .map(|s| (s.eta.to_f64() * l, s.values[0].to_f64() / scale))
        .collect();
    let curvature: Vec<(f64, f64)> = samples
        .iter()
        .map(|s| (s.eta.to_f64() * l, s.values[2].to_f64() / scale / (l * l)))
        .collect();
    // a station's point on a drawn curve: linear between the samples around it
    let at = |curve: &[(f64, f64)], x: f64| -> f64 {
        let k = curve.partition_point(|p| p.0 < x).clamp(1, curve.len().max(2) - 1);
        let (a, b) = (curve[k - 1], curve[k]);
        if b.0 == a.0 {
            a.1
        } else {
            a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0)
        }
    };
    let marks = |curve: &[(f64, f64)], labelled: bool| -> Vec<Series> {
        stations
            .iter()
            .enumerate()
            .map(|(k, st)| {
                let x = st.at.to_f64() * l;
                Series {
                    label: if labelled {
                        crate::vehicle::printable(&st.name)
                    } else {
                        String::new()
                    },
                    points: if curve.len() >= 2 {
                        vec![(x, at(curve, x))]
                    } else {
                        Vec::new()
                    },
                    style: Style::Markers,
                    colour: 2 + k % 5,
                }
            })
            .collect()
    };
    let mut left = vec![Series {
        label: format!("w{index}(x), {norm}"),
        points: w.clone(),
        style: Style::Line,
        colour: 0,
    }];
    left.extend(marks(&w, true));
    let mut right = vec![Series {
        label: format!("curvature w{index}''(x)"),
        points: curvature.clone(),
        style: Style::Line,
        colour: 1,
    }];
    right.extend(marks(&curvature, false));
    Figure {
        title: format!("Mode {index} of {}, f = {hz} Hz", crate::vehicle::printable(vehicle)),
        panels: vec![
            Panel {
                title: "deflection".into(),
                x_label: "x [m] from the base".into(),
                y_label: "w (nondimensional)".into(),
                series: left,
                ..Default::default()
            },
            Panel {
                title: "curvature".into(),
                x_label: "x [m] from the base".into(),
                y_label: "d²w/dx² [1/m²]".into(),
                series: right,
                ..Default::default()
            },
        ],
        size: (1200, 560),
    }
}

/// The figure of either shape (φ̄, φ̄', φ̄'' on the grid).
pub fn certified_shape_figure(input: &InputEcho, shape: &CertifiedShape, grid: &[Sample]) -> Figure {
    match shape {
        CertifiedShape::Series { solved, shape } => mode_figure(input, solved, shape, grid),
        CertifiedShape::Piecewise { solved, shape } => super::mode_pieces::piecewise_figure(input, solved, shape, grid),
    }
}
