//! `amdm reproduce [--output DIR]`: every table and figure of Adair et al.
//! (2020) regenerated beside amdm's values.
//!
//! Tables 1–4 come from `data/paper_tables.csv` (embedded at build time) with
//! the paper's value, the published reference value where there is one,
//! amdm's value and the number of agreeing digits, as Markdown and CSV.
//! Figures 3–6 and Table 4 as curves are drawn as SVG and PNG. `index.md`
//! says where amdm and the paper differ and why. Nothing here is run in
//! parallel: the slowest cases (α = 0.05 under thrust) dominate, and the
//! machine is shared.

use amdm::boundary::{EndCondition, Problem};
use amdm::certify::{self, CertifyOptions, SolveOptions, convergence_study, precision_for};
use amdm::error::{AmdmError, Result};
use amdm::exact::parse_rational;
use amdm::model::{Beam, LoadLaw, Taper, ThrustModel};
use amdm::modes::{ModeShape, Sample, SolvedMode, certified_modes, solved_modes};
use amdm::report::files::{replace_directory, write_atomic};
use amdm::report::mode::curve;
use amdm::report::plot::{Figure, ImageFormat, Legend, Panel, Series, Style};
use amdm::report::{decimal, midpoint};
use amdm::units::{PhysicalBeam, Section};
use clap::Args;
use rug::float::Round;
use rug::{Float, Rational};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

#[derive(Args)]
pub(super) struct ReproduceArgs {
    /// Directory for the tables (Markdown, CSV), figures (SVG, PNG) and
    /// index.md; it is replaced as a whole when the set is complete.
    #[arg(long, default_value = "reproduce")]
    output: PathBuf,
}

/// The paper's tables with provenance (data/README.md).
const PAPER_TABLES: &str = include_str!("../../data/paper_tables.csv");

/// Digits amdm computes every table entry to (the paper prints 6 significant
/// digits; 8 is what data/table4_amdm.csv holds).
const DIGITS: u32 = 8;

/// Samples of each mode-shape curve.
const SHAPE_SAMPLES: usize = 201;

struct PaperRow {
    table: u32,
    alpha: String,
    lambda2: String,
    mode: usize,
    source: String,
    value: String,
    note: String,
}

fn paper_rows() -> Vec<PaperRow> {
    PAPER_TABLES
        .lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            PaperRow {
                table: f[0].parse().expect("table number"),
                alpha: f[1].to_string(),
                lambda2: f[3].to_string(),
                mode: f[4].parse().expect("mode number"),
                source: f[5].to_string(),
                value: f[6].to_string(),
                note: f.get(7).unwrap_or(&"").to_string(),
            }
        })
        .collect()
}

fn find<'a>(
    rows: &'a [PaperRow],
    table: u32,
    alpha: &str,
    lambda2: &str,
    mode: usize,
    source: &str,
) -> Option<&'a PaperRow> {
    rows.iter()
        .find(|r| r.table == table && r.alpha == alpha && r.lambda2 == lambda2 && r.mode == mode && r.source == source)
}

fn q(s: &str) -> Rational {
    parse_rational(s, "data").expect("the embedded data are exact decimals")
}

/// One beam case of the paper.
#[derive(Clone)]
struct Case {
    taper: Taper,
    beta: Rational,
    left: EndCondition,
    right: EndCondition,
}

impl Case {
    fn free_free(alpha: &str) -> Case {
        let a = q(alpha);
        let (taper, beta) = if a == 1 {
            (Taper::Uniform, Rational::new())
        } else {
            (Taper::Cone, Rational::from(1) - a)
        };
        Case {
            taper,
            beta,
            left: EndCondition::Free,
            right: EndCondition::Free,
        }
    }

    fn problem(&self, model: ThrustModel) -> Problem {
        let beam = Beam::preset(self.taper, self.beta.clone())
            .and_then(|b| b.with_load(LoadLaw::paper()))
            .expect("the paper's cases are valid");
        Problem::new(beam, model, self.left.clone(), self.right.clone())
    }

    fn key(&self, lambda2: &Rational, model: ThrustModel, modes: usize, digits: u32) -> String {
        format!(
            "{}|{}|{}|{}|{}|{}|{modes}|{digits}",
            self.taper.name(),
            self.beta,
            self.left,
            self.right,
            lambda2,
            model.name()
        )
    }
}

/// Solutions computed so far: Table 4's λ2 points are reused by its curves.
#[derive(Default)]
struct Solver {
    memo: HashMap<String, Option<Vec<SolvedMode>>>,
}

impl Solver {
    /// The first `modes` modes, or `None` when the solver finds fewer (e.g.
    /// past the flutter point, where two frequencies have merged).
    fn modes(&mut self, case: &Case, lambda2: &Rational, model: ThrustModel, modes: usize) -> Option<Vec<SolvedMode>> {
        // At λ2 = 0 the two thrust models are the same equation.
        let model = if lambda2.is_zero() { ThrustModel::Eq17 } else { model };
        let key = case.key(lambda2, model, modes, DIGITS);
        if let Some(v) = self.memo.get(&key) {
            return v.clone();
        }
        let v = {
            let o = SolveOptions {
                modes,
                digits: DIGITS,
                terms: None,
                lambda1_degree: None,
                max_terms: certify::DEFAULT_MAX_TERMS,
            };
            certify::solve(&case.problem(model), lambda2, &o)
                .ok()
                .map(|s| solved_modes(&s))
        };
        self.memo.insert(key, v.clone());
        v
    }
}

impl Solver {
    /// The first `modes` eigenvalues, certified (docs/method.md §5): the
    /// tables' values.  Modes whose proof did not finish are returned
    /// uncertified (and marked `*`); `None` when fewer were found.
    fn certified(
        &mut self,
        case: &Case,
        lambda2: &Rational,
        model: ThrustModel,
        modes: usize,
    ) -> Option<Vec<SolvedMode>> {
        let model = if lambda2.is_zero() { ThrustModel::Eq17 } else { model };
        let key = format!("certified {}", case.key(lambda2, model, modes, DIGITS));
        if let Some(v) = self.memo.get(&key) {
            return v.clone();
        }
        let o = CertifyOptions {
            modes,
            digits: DIGITS,
            max_terms: certify::DEFAULT_MAX_STEP_TERMS,
            lambda1_degree: None,
        };
        let v = certify::certify(&case.problem(model), lambda2, &o)
            .ok()
            .map(|c| certified_modes(&c))
            .filter(|m| m.len() >= modes);
        self.memo.insert(key, v.clone());
        v
    }
}

fn omega(m: &SolvedMode) -> Float {
    midpoint(&m.bounds.omega_lo, &m.bounds.omega_hi)
}

fn shown(m: &SolvedMode) -> String {
    let v = decimal(&omega(m), DIGITS, Round::Nearest);
    if m.converged { v } else { format!("{v}*") }
}

/// Significant digits in a printed decimal.
fn significant_digits(printed: &str) -> u32 {
    printed
        .chars()
        .filter(char::is_ascii_digit)
        .skip_while(|c| *c == '0')
        .count() as u32
}

/// The number of significant digits in which a printed value agrees with
/// amdm's: ⌊−log10(|printed − amdm| / |amdm|)⌋, at most the printed digits,
/// and all of them when the printed value is amdm's rounded to its decimals.
fn agreeing_digits(printed: &str, ours: &Float) -> String {
    let p = q(printed);
    let sig = significant_digits(printed);
    let decimals = printed.split_once('.').map_or(0, |(_, d)| d.len());
    let int_digits = decimal(ours, 40, Round::Nearest).split('.').next().unwrap_or("").len();
    if decimal(ours, (int_digits + decimals) as u32, Round::Nearest) == printed {
        return sig.to_string();
    }
    let prec = 64;
    let diff = Float::with_val(prec, Float::with_val(prec, &p) - ours).abs();
    let rel = Float::with_val(prec, &diff / Float::with_val(prec, ours.abs_ref()));
    let d = Float::with_val(prec, -rel.log10()).floor();
    let d = d.to_i32_saturating().unwrap_or(0).clamp(0, sig as i32);
    d.to_string()
}

/// A table to write as Markdown and CSV.
struct Table {
    file: &'static str,
    title: String,
    columns: Vec<&'static str>,
    rows: Vec<Vec<String>>,
    notes: Vec<String>,
}

impl Table {
    fn markdown(&self) -> String {
        let mut s = format!("# {}\n\n", self.title);
        s.push_str(&format!("| {} |\n", self.columns.join(" | ")));
        s.push_str(&format!("|{}\n", "---|".repeat(self.columns.len())));
        for r in &self.rows {
            s.push_str(&format!("| {} |\n", r.join(" | ")));
        }
        for n in &self.notes {
            s.push_str(&format!("\n{n}\n"));
        }
        s
    }

    fn csv(&self) -> String {
        let field = |f: &str| {
            if f.contains(',') || f.contains('"') {
                format!("\"{}\"", f.replace('"', "\"\""))
            } else {
                f.to_string()
            }
        };
        let mut s = self.columns.iter().map(|c| field(c)).collect::<Vec<_>>().join(",");
        s.push('\n');
        for r in &self.rows {
            s.push_str(&r.iter().map(|c| field(c)).collect::<Vec<_>>().join(","));
            s.push('\n');
        }
        s
    }
}

const DIGITS_NOTE: &str = "\"Digits\" counts the significant digits in which a printed value agrees with amdm's: ⌊−log10(|printed − amdm| / amdm)⌋, or all printed digits when the printed value is amdm's value correctly rounded. amdm's values are certified eigenvalues of Eq. (17) at 8 significant digits (the midpoint of a proved enclosure no wider than 10⁻⁸ relative, docs/method.md §5); a `*` would mark a value whose proof did not finish.";

fn table1(rows: &[PaperRow], solver: &mut Solver) -> Table {
    let m = solver.certified(&Case::free_free("1"), &Rational::new(), ThrustModel::Eq17, 3);
    let mut out = Vec::new();
    for i in 1..=3 {
        let paper = find(rows, 1, "1", "0", i, "paper");
        let reference = find(rows, 1, "1", "0", i, "reference");
        let ours = m.as_ref().and_then(|m| m.get(i - 1));
        out.push(row_with_reference(i.to_string(), paper, reference, ours));
    }
    Table {
        file: "table1",
        title: "Table 1: uniform free–free beam (α = 1), λ2 = 0".into(),
        columns: vec![
            "mode",
            "paper",
            "reference [26]",
            "amdm",
            "digits (paper)",
            "digits (reference)",
            "note",
        ],
        rows: out,
        notes: vec![DIGITS_NOTE.into()],
    }
}

fn row_with_reference(
    first: String,
    paper: Option<&PaperRow>,
    reference: Option<&PaperRow>,
    ours: Option<&SolvedMode>,
) -> Vec<String> {
    let dash = || "—".to_string();
    let digits = |r: Option<&PaperRow>| match (r, ours) {
        (Some(r), Some(m)) => agreeing_digits(&r.value, &omega(m)),
        _ => dash(),
    };
    let mut note: Vec<String> = Vec::new();
    for r in [paper, reference].into_iter().flatten() {
        if !r.note.is_empty() {
            note.push(format!("{}: {}", r.source, r.note));
        }
    }
    vec![
        first,
        paper.map_or_else(dash, |r| r.value.clone()),
        reference.map_or_else(dash, |r| r.value.clone()),
        ours.map_or_else(|| "not computed".into(), shown),
        digits(paper),
        digits(reference),
        note.join("; "),
    ]
}

fn table2(rows: &[PaperRow], solver: &mut Solver) -> Table {
    let m = solver.certified(&Case::free_free("0"), &Rational::new(), ThrustModel::Eq17, 4);
    let out = (1..=4)
        .map(|i| {
            let ours = m.as_ref().and_then(|m| m.get(i - 1));
            row_with_reference(
                i.to_string(),
                find(rows, 2, "0", "0", i, "paper"),
                find(rows, 2, "0", "0", i, "reference"),
                ours,
            )
        })
        .collect();
    Table {
        file: "table2",
        title: "Table 2: complete cone (β = 1, sharp tip at η = 1), free–free, λ2 = 0".into(),
        columns: vec!["mode", "paper", "reference [27]", "amdm", "digits (paper)", "digits (reference)", "note"],
        rows: out,
        notes: vec![
            "At β = 1 the section vanishes at η = 1, a regular singular point of Eq. (17). A series about η = 0 converges there too slowly to give trustworthy digits (the paper's own values differ from Naguleswaran's in the 4th digit, ERRATA 5). amdm expands the two solutions bounded at the tip by Frobenius and matches them at η = 1/2 with the base solutions continued from η = 0 (docs/method.md §5.5); the values are certified. Naguleswaran's mode 1, 17.4164, is the certified 17.41645767… truncated rather than rounded.".into(),
            DIGITS_NOTE.into(),
        ],
    }
}

fn table3(rows: &[PaperRow], solver: &mut Solver) -> Table {
    let mut alphas: Vec<String> = rows.iter().filter(|r| r.table == 3).map(|r| r.alpha.clone()).collect();
    alphas.dedup();
    let mut out = Vec::new();
    for alpha in &alphas {
        let m = solver.certified(&Case::free_free(alpha), &Rational::new(), ThrustModel::Eq17, 3);
        for i in 1..=3 {
            let mut r = row_with_reference(
                i.to_string(),
                find(rows, 3, alpha, "0", i, "paper"),
                find(rows, 3, alpha, "0", i, "reference"),
                m.as_ref().and_then(|m| m.get(i - 1)),
            );
            r.insert(0, alpha.clone());
            out.push(r);
        }
    }
    Table {
        file: "table3",
        title: "Table 3: truncated cones, free–free, λ2 = 0 (the paper's column \"β\" is α = 1 − β, ERRATA 4)".into(),
        columns: vec![
            "α",
            "mode",
            "paper",
            "reference [27]",
            "amdm",
            "digits (paper)",
            "digits (reference)",
            "note",
        ],
        rows: out,
        notes: vec![DIGITS_NOTE.into()],
    }
}

const TABLE4_ALPHAS: [&str; 3] = ["0.05", "0.25", "0.65"];
const TABLE4_THRUSTS: [&str; 4] = ["0", "1", "2", "3"];

fn table4(rows: &[PaperRow], solver: &mut Solver) -> Table {
    let mut out = Vec::new();
    for alpha in TABLE4_ALPHAS {
        let case = Case::free_free(alpha);
        for l2 in TABLE4_THRUSTS {
            let e17 = solver.certified(&case, &q(l2), ThrustModel::Eq17, 3);
            let e18 = solver.certified(&case, &q(l2), ThrustModel::PaperEq18, 3);
            for i in 1..=3 {
                let paper = find(rows, 4, alpha, l2, i, "paper");
                let a = e17.as_ref().and_then(|m| m.get(i - 1));
                let b = e18.as_ref().and_then(|m| m.get(i - 1));
                let digits = |m: Option<&SolvedMode>| match (paper, m) {
                    (Some(p), Some(m)) => agreeing_digits(&p.value, &omega(m)),
                    _ => "—".into(),
                };
                out.push(vec![
                    alpha.to_string(),
                    l2.to_string(),
                    i.to_string(),
                    paper.map_or("—".into(), |p| p.value.clone()),
                    a.map_or("not found".into(), shown),
                    b.map_or("not found".into(), shown),
                    digits(a),
                    digits(b),
                ]);
            }
        }
    }
    Table {
        file: "table4",
        title: "Table 4: truncated cones under thrust λ2, free–free (the paper's column \"β\" is α)".into(),
        columns: vec![
            "α",
            "λ2",
            "mode",
            "paper",
            "amdm Eq. (17)",
            "amdm paper-Eq. (18)",
            "digits (paper vs Eq. 17)",
            "digits (paper vs Eq. 18)",
        ],
        rows: out,
        notes: vec![
            DIGITS_NOTE.into(),
            "No published reference exists for this table, and the paper's thrust values cannot be reproduced from its equations (ERRATA 6): with the correct Eq. (17) the first frequency rises with thrust at α = 0.05 and 0.25 (towards the second: flutter) and falls by only a few per cent at α = 0.65; the printed Eq. (18), which drops N′φ′, does not give the paper's values either. At λ2 = 0 both models are the same equation. Most α = 0.05 values under thrust do not settle to 8 digits within the 600 terms allowed.".into(),
        ],
    }
}

/// Figure 6's beam: E = 70 GPa, ρ = 2700 kg/m³, l = 3 m, square section of
/// area 0.03 m² (I0 = A0²/12).
fn figure6_beam() -> PhysicalBeam {
    PhysicalBeam::new(
        q("3"),
        q("70e9"),
        q("2700"),
        Section::AreaAndSecondMoment {
            area: q("0.03"),
            second_moment: q("0.03") * q("0.03") / 12u32,
        },
    )
    .expect("positive")
}

const FIGURE6_MODES: usize = 5;

fn figure6(solver: &mut Solver) -> (Table, Figure) {
    let beam = figure6_beam();
    let mut rows = Vec::new();
    let mut series = Vec::new();
    for (k, (left, right, label)) in [
        (EndCondition::Clamped, EndCondition::Clamped, "clamped–clamped"),
        (EndCondition::Clamped, EndCondition::Free, "clamped–free"),
    ]
    .into_iter()
    .enumerate()
    {
        let case = Case {
            taper: Taper::Uniform,
            beta: Rational::new(),
            left,
            right,
        };
        let modes = solver
            .modes(&case, &Rational::new(), ThrustModel::Eq17, FIGURE6_MODES)
            .unwrap_or_default();
        let mut pts = Vec::new();
        for m in &modes {
            let f = beam.frequencies(&m.bounds.omega_lo, &m.bounds.omega_hi, precision_for(DIGITS));
            let hz = midpoint(&f.hertz_lo, &f.hertz_hi);
            rows.push(vec![
                label.to_string(),
                m.index.to_string(),
                shown(m),
                decimal(&midpoint(&f.omega_lo, &f.omega_hi), DIGITS, Round::Nearest),
                decimal(&hz, DIGITS, Round::Nearest),
            ]);
            pts.push((m.index as f64, hz.to_f64()));
        }
        series.push(Series {
            label: String::new(),
            points: pts.clone(),
            style: Style::Dashed,
            colour: k,
        });
        series.push(Series {
            label: format!("{label}, amdm"),
            points: pts,
            style: Style::Markers,
            colour: k,
        });
    }
    let table = Table {
        file: "figure6",
        title: "Figure 6: uniform square beam, E = 70 GPa, ρ = 2700 kg/m³, l = 3 m, A = 0.03 m² (I = A²/12)".into(),
        columns: vec!["ends", "mode", "Ω = √λ1", "ω [rad/s]", "f [Hz]"],
        rows,
        notes: vec![
            "ω = Ω √(E I0 / (ρ A0 l⁴)) (Eq. 16), f = ω/(2π). The paper compares with finite-element values (ANSYS, Avcar) that it plots but does not print, so there is no column to compare with here; `tests/dimensional.rs` checks these frequencies against the closed forms cos β cosh β = ±1.".into(),
        ],
    };
    let fig = Figure {
        title: "Figure 6: natural frequencies of the uniform square beam".into(),
        panels: vec![Panel {
            title: "E = 70 GPa, ρ = 2700 kg/m³, l = 3 m, A = 0.03 m²".into(),
            x_label: "mode number n".into(),
            y_label: "natural frequency fₙ [Hz]".into(),
            series,
            x_range: Some((0.5, FIGURE6_MODES as f64 + 0.5)),
            integer_x: true,
            legend: Legend::UpperLeft,
            ..Default::default()
        }],
        size: (900, 620),
    };
    (table, fig)
}

/// Figure 3: Ω_i[n] against n, and |Ω_i[n] − Ω_i[n−1]| with the ε of Eq. (37).
fn figure3() -> (Figure, String) {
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
        &amdm::modes::lambda1_midpoint(&m.bounds),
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

/// Figure 4: the first four mode shapes, α = 0.5 (the paper's "β = 0.5" is
/// the same cone either way), λ2 = 0, free–free.
fn figure4(solver: &mut Solver) -> (Figure, String) {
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
    let fig = Figure {
        title: "Figure 4: the first four mode shapes, α = β = 0.5, λ2 = 0, free–free".into(),
        panels: vec![Panel {
            title: "normalised so that ∫₀¹ φi² dη = 1 (Eq. 40), φi(0) > 0".into(),
            x_label: "η = x/l".into(),
            y_label: "mode shape φi(η)".into(),
            series,
            x_range: Some((0.0, 1.0)),
            legend: Legend::LowerLeft,
            ..Default::default()
        }],
        size: (900, 620),
    };
    (fig, curves_csv(&curves))
}

const FIGURE5_THRUSTS: [&str; 4] = ["0", "1", "2", "3"];

/// Figure 5: mode 1 for several thrusts, α = 0.5, Eq. (17).
fn figure5(solver: &mut Solver) -> (Figure, String) {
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
    let fig = Figure {
        title: "Figure 5: first mode shape under thrust, α = β = 0.5, free–free, Eq. (17)".into(),
        panels: vec![Panel {
            title: "normalised so that ∫₀¹ φ1² dη = 1 (Eq. 40), φ1(0) > 0".into(),
            x_label: "η = x/l (base at η = 0, nose end at η = 1)".into(),
            y_label: "first mode shape φ1(η)".into(),
            series,
            x_range: Some((0.0, 1.0)),
            legend: Legend::LowerLeft,
            ..Default::default()
        }],
        size: (900, 620),
    };
    (fig, curves_csv(&curves))
}

/// Table 4 as curves: Ω_i against λ2 for each α, amdm (Eq. 17 solid, the
/// paper's Eq. 18 dashed) and the paper's printed values (markers).
fn table4_curves(rows: &[PaperRow], solver: &mut Solver) -> Figure {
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

fn write_figure(dir: &Path, name: &str, fig: &Figure) -> Result<()> {
    fig.write(&dir.join(format!("{name}.svg")), ImageFormat::Svg)?;
    fig.write(&dir.join(format!("{name}.png")), ImageFormat::Png)
}

fn write_table(dir: &Path, t: &Table) -> Result<()> {
    write_atomic(&dir.join(format!("{}.md", t.file)), t.markdown().as_bytes())?;
    write_atomic(&dir.join(format!("{}.csv", t.file)), t.csv().as_bytes())
}

/// The index page: what is where, and where amdm and the paper differ.
fn index(tables: &[&Table]) -> String {
    let mut s = String::from(
        "# The paper reproduced\n\n\
Generated by `amdm reproduce` from Adair, Nagimova & Jaeger, *Effect of Thrust on the Structural \
Vibrations of a Nonuniform Slender Rocket*, Math. Comput. Appl. 25(2) 29 (2020). The paper's numbers \
and their provenance are in `data/paper_tables.csv` (see `data/README.md`); ERRATA items refer to \
`../shared/ERRATA.md`.\n\n## Tables\n\n",
    );
    for t in tables {
        s.push_str(&format!("- [{}]({}.md) ([CSV]({}.csv))\n", t.title, t.file, t.file));
    }
    s.push_str(
        "\n## Figures\n\n\
Each figure is written as SVG and PNG; the SVG is shown here (the copy under `docs/reproduce/` keeps \
only the SVG).\n\n\
- Figure 3, convergence in n (data: figure3.csv): ![Figure 3](figure3.svg)\n\
- Figure 4, the first four mode shapes (data: figure4.csv): ![Figure 4](figure4.svg)\n\
- Figure 5, mode 1 under thrust (data: figure5.csv): ![Figure 5](figure5.svg)\n\
- Figure 6, dimensional frequencies (data: figure6.csv): ![Figure 6](figure6.svg)\n\
- Table 4 as curves: ![Table 4 as curves](table4_curves.svg)\n\
\n## Where amdm and the paper differ, and why\n\n\
1. **What is solved.** amdm solves Eq. (17) as written, with (N φ′)′ kept whole. The paper's expanded \
form, Eq. (18), loses the N′φ′ part of that derivative, and its recurrence, Eq. (33), still contains η, \
so it cannot be the recurrence for constant coefficients C_m. amdm derives its own recurrence from \
Eq. (17) with polynomial coefficients. The printed Eq. (18) is available as `--model paper-eq18`, \
for comparison only (ERRATA 1, 2).\n\
2. **Which taper parameter.** Tables 3 and 4 head their first column β, but the numbers are α = b1/b0 \
= 1 − β: with that reading every one of Naguleswaran's reference values is reproduced. Figures 4 and 5 \
use 0.5, which is the same cone under both readings (ERRATA 4).\n\
3. **Free ends.** At a free base φ″(0) = 0 and φ‴(0) = 4βφ″(0) = 0, so C0 and C1 are the free \
constants and C2 = C3 = 0; the text states the reverse, which belongs to a clamped base (ERRATA 3).\n\
4. **The paper's own digits.** The paper's \"Current\" values are a little high in the 4th–6th digit, \
and two third modes (α = 0.55 and 0.65) are low by 2.5 % and 5.4 %. amdm agrees with the published \
reference values, except three reference values that are themselves off in the last printed digit: \
120.9030 (Table 1; the root of cos x cosh x = 1 gives 120.90339…), 56.5484 (α = 0.05; 56.54835) and \
34.8535 (α = 0.15; 34.85345) (ERRATA 5, 7).\n\
5. **Table 2** (a cone with a sharp tip): the tip is a singular end, where a series about η = 0 \
converges too slowly to give trustworthy digits (ERRATA 5); amdm expands the bounded solutions about \
the tip by Frobenius instead and certifies all four values. Naguleswaran's 17.4164 is the exact \
17.41645767… truncated, not rounded.\n\
6. **Table 4 and thrust.** No reading of the paper's equations gives its thrust values. The paper \
prints all three frequencies falling steeply with thrust (Ω1 at α = 0.25 from 15.13 to 5.99 at λ2 = 3). \
Under Eq. (17), at α = 0.05 and 0.25 the first frequency rises instead (at α = 0.25 to 26.55) while the \
second stays near 36–38, so the lowest two approach each other, towards the merging of two frequencies \
(flutter) that a follower thrust produces; for the uniform free–free beam that happens at λ2 ≈ 36.6, \
i.e. P l²/(EI) ≈ 110, as Beal found. At α = 0.65 all three fall, but by a few per cent. The paper's \
printed Eq. (18) stays within a few per cent of Eq. (17) and is as far from the printed table. Both \
amdm columns are shown beside the paper's, and the curves make the difference visible (ERRATA 6). \
Every amdm value in the tables is certified, α = 0.05 included.\n\
7. **Figure 3.** The truncated series is the Taylor polynomial of the exact solution, so every correct \
recurrence gives the same Ω[n]. At n = 42 Ω1 is still about 15.18, not the paper's 15.1278, and \
|Ω[n] − Ω[n−1]| ≤ 10⁻⁵ holds only well past n = 60 (the figure's legend gives the n). Eq. (37) is also a \
weak test: two successive truncations can agree while both are wrong, and for the uniform beam \
successive determinants coincide for every other n (ERRATA 8).\n\
8. **Mode shapes (Figures 4–5).** The paper states no sign convention; amdm makes the first non-zero \
of φ(0), φ′(0), φ″(0), φ‴(0) positive, and normalises ∫₀¹ φ² dη = 1 as in Eq. (40). At α = 0.5 (the \
cone of Figures 4–5) Eq. (17) lowers Ω1 only slightly, from 17.079 at λ2 = 0 to 16.515 at λ2 = 3. \
The first shape's deflection at the base η = 0 falls with thrust (from 1.19 to 0.45) and its minimum \
becomes shallower, while the nose end changes little; the paper describes a smaller deflection near the \
aft and a larger one towards the nose. Which end the thrust acts at is not settled here: Eq. (10) makes \
N vanish at η = 0 and equal P at η = 1.\n\
9. **Dimensional frequencies (Figure 6).** ω = Ω √(E I0/(ρ A0 l⁴)), from λ1 = ρ A0 ω² l⁴/(E I0) of \
Eq. (16); the uniform clamped–clamped and clamped–free values agree with the closed forms. The paper's \
finite-element values are only plotted, so they are not compared here (ERRATA 9).\n",
    );
    s
}

/// The names this command writes: an existing output directory holding
/// anything else is not replaced.
fn is_reproduce_output(name: &str) -> bool {
    let known_stem = name.starts_with("table") || name.starts_with("figure") || name == "index.md";
    known_stem && [".md", ".csv", ".svg", ".png"].iter().any(|e| name.ends_with(e))
}

pub(super) fn run(a: &ReproduceArgs) -> Result<()> {
    let staging = replace_directory(&a.output, &is_reproduce_output).map_err(|e| e.for_argument("--output"))?;
    let dir = staging.path();
    let rows = paper_rows();
    if rows.is_empty() {
        return Err(AmdmError::invalid("data", "the embedded paper tables are empty"));
    }
    let mut solver = Solver::default();
    let t1 = table1(&rows, &mut solver);
    let t2 = table2(&rows, &mut solver);
    let t3 = table3(&rows, &mut solver);
    let t4 = table4(&rows, &mut solver);
    let (t6, f6) = figure6(&mut solver);
    for t in [&t1, &t2, &t3, &t4, &t6] {
        write_table(dir, t)?;
    }
    let (f3, f3csv) = figure3();
    write_figure(dir, "figure3", &f3)?;
    write_atomic(&dir.join("figure3.csv"), f3csv.as_bytes())?;
    let (f4, f4csv) = figure4(&mut solver);
    write_figure(dir, "figure4", &f4)?;
    write_atomic(&dir.join("figure4.csv"), f4csv.as_bytes())?;
    let (f5, f5csv) = figure5(&mut solver);
    write_figure(dir, "figure5", &f5)?;
    write_atomic(&dir.join("figure5.csv"), f5csv.as_bytes())?;
    write_figure(dir, "figure6", &f6)?;
    let tc = table4_curves(&rows, &mut solver);
    write_figure(dir, "table4_curves", &tc)?;
    write_atomic(&dir.join("index.md"), index(&[&t1, &t2, &t3, &t4, &t6]).as_bytes())?;
    staging.commit()?;
    outln!(
        "amdm reproduce: wrote the paper's tables, figures and index.md to {}",
        a.output.display()
    );
    for t in [&t1, &t2, &t3, &t4, &t6] {
        outln!("  {}.md, {}.csv: {}", t.file, t.file, t.title);
    }
    outln!("  figure3, figure4, figure5, figure6, table4_curves: .svg and .png");
    Ok(())
}
