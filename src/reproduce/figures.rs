//! Figures 3–5 and Table 4 as curves: the plotted data, computed by amdm.

use super::paper::{PaperRow, find};
use super::tables::{TABLE4_ALPHAS, TABLE4_THRUSTS};
use super::{Case, DIGITS, SHAPE_SAMPLES, Solver, omega, q};
use crate::model::ThrustModel;
use crate::modes::{ModeShape, Sample, SolvedMode};
use crate::report::mode::curve;
use crate::report::plot::{Figure, Legend, Panel, Series, Style};
use crate::report::{decimal, midpoint};
use crate::roots::precision_for;
use crate::truncated::convergence_study;
use rug::float::Round;
use rug::{Float, Rational};

/// Figure 3: Ω_i[n] against n, and |Ω_i[n] − Ω_i[n−1]| with the ε of Eq. (37).
pub(super) fn figure3() -> (Figure, String) {
    let case = Case::free_free("0.25");
    let eps = q("1e-5");
    let (from, to, digits) = (16, 100, 12);
    let (rows, met) = convergence_study(
        &case.problem(ThrustModel::Eq17),
        &Rational::new(),
        from,
        to,
        3,
        digits,
        &eps,
    );
    let mut values: Vec<Series> = Vec::new();
    let mut diffs: Vec<Series> = Vec::new();
    let mut csv = String::from("n,omega1,omega2,omega3\n");
    for r in &rows {
        csv.push_str(&r.terms.to_string());
        for i in 0..3 {
            csv.push(',');
            if let Some(b) = r.omegas.get(i) {
                csv.push_str(&decimal(&midpoint(&b.omega_lo, &b.omega_hi), digits, Round::Nearest));
            }
        }
        csv.push('\n');
    }
    for (i, met_i) in met.iter().enumerate() {
        let pts: Vec<(usize, Float)> = rows
            .iter()
            .filter_map(|r| r.omegas.get(i).map(|b| (r.terms, midpoint(&b.omega_lo, &b.omega_hi))))
            .collect();
        let met_at = met_i.map_or("not met".to_string(), |n| format!("met at n = {n}"));
        values.push(Series {
            label: format!("Ω{}[n]", i + 1),
            points: pts.iter().map(|(n, w)| (*n as f64, w.to_f64())).collect(),
            style: Style::Line,
            colour: i,
        });
        let d: Vec<(f64, f64)> = pts
            .windows(2)
            .filter(|w| w[1].0 == w[0].0 + 1)
            .map(|w| {
                let diff = Float::with_val(w[1].1.prec(), &w[1].1 - &w[0].1).abs();
                (w[1].0 as f64, diff.to_f64())
            })
            .collect();
        diffs.push(Series {
            label: format!("mode {} (Eq. 37 {met_at})", i + 1),
            points: d,
            style: Style::Line,
            colour: i,
        });
    }
    diffs.push(Series {
        label: "ε = 10⁻⁵".into(),
        points: vec![(from as f64, 1e-5), (to as f64, 1e-5)],
        style: Style::Dashed,
        colour: 6,
    });
    let fig = Figure {
        title: "Figure 3: convergence in the truncation order n, α = 0.25, λ2 = 0, free–free".into(),
        panels: vec![
            Panel {
                title: "Ωi[n], roots of the truncated determinant D_n".into(),
                x_label: "truncation order n".into(),
                y_label: "Ω = √λ1".into(),
                series: values,
                x_range: Some((from as f64, to as f64)),
                y_range: Some((0.0, 100.0)),
                legend: Legend::UpperRight,
                ..Default::default()
            },
            Panel {
                title: "successive differences (Eq. 37)".into(),
                x_label: "truncation order n".into(),
                y_label: "|Ωi[n] − Ωi[n−1]|".into(),
                series: diffs,
                log_y: true,
                x_range: Some((from as f64, to as f64)),
                legend: Legend::LowerLeft,
                ..Default::default()
            },
        ],
        size: (1600, 640),
    };
    (fig, csv)
}

fn shape_of(case: &Case, lambda2: &Rational, modes: &[SolvedMode], index: usize) -> Option<Vec<Sample>> {
    let m = modes.get(index - 1)?;
    let shape = ModeShape::at(
        &case.problem(ThrustModel::Eq17),
        lambda2,
        &crate::modes::lambda1_midpoint(&m.bounds),
        index,
        m.terms,
        precision_for(DIGITS),
    )
    .ok()?;
    shape.sample(SHAPE_SAMPLES).ok()
}

/// The sampled curves as CSV (η, then one column per curve), from the MPFR
/// samples, `DIGITS` significant digits.
fn curves_csv(curves: &[(String, Vec<Sample>)]) -> String {
    let mut s = String::from("eta");
    for (label, _) in curves {
        s.push(',');
        s.push_str(&label.replace(',', ";"));
    }
    s.push('\n');
    let n = curves.iter().map(|c| c.1.len()).max().unwrap_or(0);
    for k in 0..n {
        let eta = curves
            .iter()
            .find_map(|c| c.1.get(k))
            .map(|p| p.eta.clone())
            .unwrap_or_default();
        s.push_str(&eta.to_string());
        for (_, c) in curves {
            s.push(',');
            if let Some(p) = c.get(k) {
                s.push_str(&decimal(&p.values[0], DIGITS, Round::Nearest));
            }
        }
        s.push('\n');
    }
    s
}

/// One panel of mode shapes over 0 ≤ η ≤ 1 (Figures 4 and 5).
fn shape_figure(title: &str, panel: &str, x_label: &str, y_label: &str, series: Vec<Series>) -> Figure {
    Figure {
        title: title.into(),
        panels: vec![Panel {
            title: panel.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series,
            x_range: Some((0.0, 1.0)),
            legend: Legend::LowerLeft,
            ..Default::default()
        }],
        size: (900, 620),
    }
}

/// Figure 4: the first four mode shapes, α = 0.5 (the paper's "β = 0.5" is
/// the same cone either way), λ2 = 0, free–free.
pub(super) fn figure4(solver: &mut Solver) -> (Figure, String) {
    let case = Case::free_free("0.5");
    let modes = solver
        .modes(&case, &Rational::new(), ThrustModel::Eq17, 4)
        .unwrap_or_default();
    let curves: Vec<(String, Vec<Sample>)> = (1..=4)
        .filter_map(|i| Some((format!("mode {i}"), shape_of(&case, &Rational::new(), &modes, i)?)))
        .collect();
    let series = curves
        .iter()
        .enumerate()
        .map(|(k, (_, samples))| Series {
            label: format!(
                "mode {}, Ω{} = {}",
                k + 1,
                k + 1,
                decimal(&omega(&modes[k]), 6, Round::Nearest)
            ),
            points: curve(samples, 0),
            style: Style::Line,
            colour: k,
        })
        .collect();
    let fig = shape_figure(
        "Figure 4: the first four mode shapes, α = β = 0.5, λ2 = 0, free–free",
        "normalised so that ∫₀¹ φi² dη = 1 (Eq. 40), φi(0) > 0",
        "η = x/l",
        "mode shape φi(η)",
        series,
    );
    (fig, curves_csv(&curves))
}

const FIGURE5_THRUSTS: [&str; 4] = ["0", "1", "2", "3"];

/// Figure 5: mode 1 for several thrusts, α = 0.5, Eq. (17).
pub(super) fn figure5(solver: &mut Solver) -> (Figure, String) {
    let case = Case::free_free("0.5");
    let mut curves: Vec<(String, Vec<Sample>)> = Vec::new();
    let mut series = Vec::new();
    for (k, l2) in FIGURE5_THRUSTS.iter().enumerate() {
        let l2q = q(l2);
        let Some(modes) = solver.modes(&case, &l2q, ThrustModel::Eq17, 1) else {
            continue;
        };
        let Some(samples) = shape_of(&case, &l2q, &modes, 1) else {
            continue;
        };
        series.push(Series {
            label: format!("λ2 = {l2}, Ω1 = {}", decimal(&omega(&modes[0]), 6, Round::Nearest)),
            points: curve(&samples, 0),
            style: Style::Line,
            colour: k,
        });
        curves.push((format!("lambda2 = {l2}"), samples));
    }
    let fig = shape_figure(
        "Figure 5: first mode shape under thrust, α = β = 0.5, free–free, Eq. (17)",
        "normalised so that ∫₀¹ φ1² dη = 1 (Eq. 40), φ1(0) > 0",
        "η = x/l (base at η = 0, nose end at η = 1)",
        "first mode shape φ1(η)",
        series,
    );
    (fig, curves_csv(&curves))
}

/// Table 4 as curves: Ω_i against λ2 for each α, amdm (Eq. 17 solid, the
/// paper's Eq. 18 dashed) and the paper's printed values (markers).
pub(super) fn table4_curves(rows: &[PaperRow], solver: &mut Solver) -> Figure {
    let mut panels = Vec::new();
    for alpha in TABLE4_ALPHAS {
        let case = Case::free_free(alpha);
        // quarter steps where a solve is cheap; α = 0.05 only at the table's
        // λ2 (each of those solves runs to the 600-term ceiling)
        let thrusts: Vec<Rational> = if alpha == "0.05" {
            TABLE4_THRUSTS.iter().map(|s| q(s)).collect()
        } else {
            (0..=12).map(|k| Rational::from((k, 4))).collect()
        };
        let mut series = Vec::new();
        for (model, style) in [
            (ThrustModel::Eq17, Style::Line),
            (ThrustModel::PaperEq18, Style::Dashed),
        ] {
            let sols: Vec<(f64, Option<Vec<SolvedMode>>)> = thrusts
                .iter()
                .map(|l2| (l2.to_f64(), solver.certified(&case, l2, model, 3)))
                .collect();
            for i in 0..3 {
                let pts = sols
                    .iter()
                    .filter_map(|(x, m)| m.as_ref().and_then(|m| m.get(i)).map(|m| (*x, omega(m).to_f64())))
                    .collect();
                // the legend names the modes once (solid lines) and the
                // styles once (the empty series below)
                let label = if model == ThrustModel::Eq17 {
                    format!("mode {}, amdm Eq. (17)", i + 1)
                } else {
                    String::new()
                };
                series.push(Series {
                    label,
                    points: pts,
                    style,
                    colour: i,
                });
            }
        }
        series.push(Series {
            label: "amdm, paper's Eq. (18) (dashed)".into(),
            points: Vec::new(),
            style: Style::Dashed,
            colour: 6,
        });
        for i in 1..=3 {
            let pts = TABLE4_THRUSTS
                .iter()
                .filter_map(|l2| find(rows, 4, alpha, l2, i, "paper").map(|r| (q(l2).to_f64(), q(&r.value).to_f64())))
                .collect();
            series.push(Series {
                label: String::new(),
                points: pts,
                style: Style::Markers,
                colour: i - 1,
            });
        }
        series.push(Series {
            label: "paper's Table 4 (dots, colour = mode)".into(),
            points: Vec::new(),
            style: Style::Markers,
            colour: 6,
        });
        panels.push(Panel {
            title: format!("α = {alpha}"),
            x_label: "thrust λ2".into(),
            y_label: "Ω = √λ1".into(),
            series,
            x_range: Some((0.0, 3.0)),
            y_range: Some((0.0, 150.0)),
            legend: Legend::UpperRight,
            ..Default::default()
        });
    }
    Figure {
        title: "Table 4 as curves: frequencies against thrust, free–free cones".into(),
        panels,
        size: (2100, 700),
    }
}
