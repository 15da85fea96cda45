//! Tables 1–4 and the values of Figure 6: the paper's value, the published
//! reference where there is one, amdm's certified value and the agreeing
//! digits, as Markdown and CSV.

use super::digits::agreeing_digits;
use super::paper::{PaperRow, find};
use super::{Case, DIGITS, Solver, omega, q, shown};
use crate::boundary::EndCondition;
use crate::model::{Taper, ThrustModel};
use crate::modes::SolvedMode;
use crate::report::plot::{Figure, Legend, Panel, Series, Style};
use crate::report::{decimal, midpoint};
use crate::roots::precision_for;
use crate::units::{PhysicalBeam, Section};
use rug::Rational;
use rug::float::Round;

/// A table to write as Markdown and CSV.
#[derive(Clone, Debug)]
pub struct Table {
    /// File stem: `table1` is written as `table1.md` and `table1.csv`.
    pub file: &'static str,
    /// The heading, with the paper's table or figure number.
    pub title: String,
    /// Column headings.
    pub columns: Vec<&'static str>,
    /// The cells, row by row.
    pub rows: Vec<Vec<String>>,
    /// Paragraphs printed under the Markdown table.
    pub notes: Vec<String>,
}

impl Table {
    /// The table as Markdown: heading, table, notes.
    pub fn markdown(&self) -> String {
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

    /// The table as CSV: the column headings, then the rows (fields with a
    /// comma or a quote are quoted).
    pub fn csv(&self) -> String {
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

/// The columns of a table with a reference column: `first`, then the
/// paper's value, the reference's, amdm's, the agreeing digits and a note.
fn reference_columns(first: &[&'static str], reference: &'static str) -> Vec<&'static str> {
    let mut c = first.to_vec();
    c.extend([
        "paper",
        reference,
        "amdm",
        "digits (paper)",
        "digits (reference)",
        "note",
    ]);
    c
}

pub(super) fn table1(rows: &[PaperRow], solver: &mut Solver) -> Table {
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
        columns: reference_columns(&["mode"], "reference [26]"),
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
        (Some(r), Some(m)) => agreeing_digits(&r.value, &omega(m)).map_or_else(dash, |d| d.to_string()),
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

pub(super) fn table2(rows: &[PaperRow], solver: &mut Solver) -> Table {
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
        columns: reference_columns(&["mode"], "reference [27]"),
        rows: out,
        notes: vec![
            "At β = 1 the section vanishes at η = 1, a regular singular point of Eq. (17). A series about η = 0 converges there too slowly to give trustworthy digits (the paper's own values differ from Naguleswaran's in the 4th digit, docs/paper-errata.md §5). amdm expands the two solutions bounded at the tip by Frobenius and matches them at η = 1/2 with the base solutions continued from η = 0 (docs/method.md §5.5); the values are certified. Naguleswaran's mode 1, 17.4164, is the certified 17.41645767… truncated rather than rounded.".into(),
            DIGITS_NOTE.into(),
        ],
    }
}

pub(super) fn table3(rows: &[PaperRow], solver: &mut Solver) -> Table {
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
        title: "Table 3: truncated cones, free–free, λ2 = 0 (the paper's column \"β\" is α = 1 − β, docs/paper-errata.md §4)".into(),
        columns: reference_columns(&["α", "mode"], "reference [27]"),
        rows: out,
        notes: vec![DIGITS_NOTE.into()],
    }
}

pub(super) const TABLE4_ALPHAS: [&str; 3] = ["0.05", "0.25", "0.65"];
pub(super) const TABLE4_THRUSTS: [&str; 4] = ["0", "1", "2", "3"];

pub(super) fn table4(rows: &[PaperRow], solver: &mut Solver) -> Table {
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
                    (Some(p), Some(m)) => agreeing_digits(&p.value, &omega(m)).map_or("—".into(), |d| d.to_string()),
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
            "No published reference exists for this table, and the paper's thrust values cannot be reproduced from its equations (docs/paper-errata.md §6): with the correct Eq. (17) the first frequency rises with thrust at α = 0.05 and 0.25 (towards the second: flutter) and falls by only a few per cent at α = 0.65; the printed Eq. (18), which drops N′φ′, does not give the paper's values either. At λ2 = 0 both models are the same equation. Most α = 0.05 values under thrust do not settle to 8 digits within the 600 terms allowed.".into(),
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

pub(super) fn figure6(solver: &mut Solver) -> (Table, Figure) {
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
