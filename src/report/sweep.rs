//! The outputs of `amdm sweep`: one CSV row per (thrust, mode), the JSON
//! object, the readable table, and the label of the stability map's marker.

use super::{InputEcho, decimal};
use crate::roots::precision_for;
use crate::stability::sweep::{FirstChange, ModeKind, SweepOptions, SweepPoint};
use rug::Float;
use rug::Rational;
use rug::float::Round;
use serde_json::{Value, json};

/// The columns of [`stability_map_rows`] (the CSV header and the JSON's
/// `columns`).
pub const SWEEP_COLUMNS: [&str; 10] = [
    "lambda2_exact",
    "lambda2",
    "mode",
    "kind",
    "omega_re",
    "growth_rate",
    "omega_lower",
    "omega_upper",
    "growth_rate_lower",
    "growth_rate_upper",
];

/// The data a stability-map plot needs, one row per (grid point, mode), in
/// the order of [`SWEEP_COLUMNS`]: λ2 (exact and decimal), the mode index, its
/// kind, Re Ω (solid line), the growth rate (dashed line), the proved Ω
/// bounds of a real mode or the proved Re Ω bounds of an enclosed complex
/// pair's member, and that member's proved growth-rate bounds (all rounded
/// outward; empty where nothing is proved).
///
/// ```
/// use amdm::report::sweep::stability_map_rows;
/// assert!(stability_map_rows(&[], 10).is_empty());
/// ```
pub fn stability_map_rows(points: &[SweepPoint], digits: u32) -> Vec<[String; 10]> {
    let mut rows = Vec::new();
    for p in points {
        let l2 = decimal(
            &Float::with_val(precision_for(digits), &p.lambda2),
            digits,
            Round::Nearest,
        );
        for m in &p.modes {
            let [lo, hi, g_lo, g_hi] = match (&m.bounds, pair_bounds(m, digits)) {
                (Some(b), _) => [
                    decimal(&b.omega_lo, digits + 3, Round::Down),
                    decimal(&b.omega_hi, digits + 3, Round::Up),
                    String::new(),
                    String::new(),
                ],
                (None, Some(p)) => p,
                (None, None) => Default::default(),
            };
            rows.push([
                p.lambda2.to_string(),
                l2.clone(),
                m.index.to_string(),
                match m.kind {
                    ModeKind::Real => "real",
                    ModeKind::ComplexPair => "complex-pair",
                    ModeKind::Negative => "negative",
                }
                .to_string(),
                decimal(&m.omega_re, digits, Round::Nearest),
                decimal(&m.growth_rate, digits, Round::Nearest),
                lo,
                hi,
                g_lo,
                g_hi,
            ]);
        }
    }
    rows
}

/// The proved Re Ω and growth-rate bounds of an enclosed complex pair's
/// member (docs/method.md §5.12) to `digits + 3` digits, rounded outward:
/// the growth rate with this member's sign (−|Im Ω| for the decaying one).
fn pair_bounds(m: &crate::stability::sweep::SweepMode, digits: u32) -> Option<[String; 4]> {
    let e = m.pair_enclosure.as_ref()?;
    let d = digits + 3;
    let (g_lo, g_hi) = if m.growth_rate.is_sign_negative() {
        (
            Float::with_val(e.growth_hi.prec(), -&e.growth_hi),
            Float::with_val(e.growth_lo.prec(), -&e.growth_lo),
        )
    } else {
        (e.growth_lo.clone(), e.growth_hi.clone())
    };
    Some([
        decimal(&e.omega_re_lo, d, Round::Down),
        decimal(&e.omega_re_hi, d, Round::Up),
        decimal(&g_lo, d, Round::Down),
        decimal(&g_hi, d, Round::Up),
    ])
}

/// The CSV of a sweep: the header of [`SWEEP_COLUMNS`], then one line per row
/// of [`stability_map_rows`].
pub fn sweep_csv(points: &[SweepPoint], digits: u32) -> String {
    let mut s = format!("{}\n", SWEEP_COLUMNS.join(","));
    for r in stability_map_rows(points, digits) {
        s.push_str(&r.join(","));
        s.push('\n');
    }
    s
}

/// The JSON object of a sweep: the input, the grid, and per point its modes
/// with the values of [`stability_map_rows`] and what each is (certified,
/// counted by proof, estimated).
pub fn sweep_json(input: &InputEcho, o: &SweepOptions, points: &[SweepPoint]) -> Value {
    let rows = stability_map_rows(points, o.digits);
    json!({
        "input": input,
        "grid": {"from": o.from.to_string(), "to": o.to.to_string(), "steps": o.steps},
        "digits": o.digits,
        "columns": SWEEP_COLUMNS,
        "note": "modes are numbered as in solve (by Re λ1, negative real eigenvalues first, a complex pair taking two numbers); real and negative modes: certified enclosures from the proof of each point; complex pairs: counted by proof (argument principle), located by estimate (roots of the same Taylor model, MPFR Aberth–Ehrlich) and, where status says so, enclosed by proof (Rouché on a small disc, docs/method.md §5.12: omega_re_lower/upper, growth_rate_lower/upper); in the CSV, omega_lower/upper are a real mode's Ω bounds or an enclosed pair member's Re Ω bounds, growth_rate_lower/upper that member's growth-rate bounds",
        "points": points.iter().map(|p| json!({
            "lambda2": p.lambda2.to_string(),
            "terms": p.terms,
            "lambda1_degree": p.lambda1_degree,
            "modes": p.modes.iter().map(|m| {
                let r = rows.iter().find(|r| r[0] == p.lambda2.to_string() && r[2] == m.index.to_string());
                let mut v = json!({
                    "index": m.index,
                    "kind": m.kind,
                    "pair": m.pair.map(|(i, j)| [i, j]),
                    "omega_re": r.map(|r| r[4].clone()),
                    "growth_rate": r.map(|r| r[5].clone()),
                    "omega_lower": m.bounds.as_ref().map(|_| r.map(|r| r[6].clone())),
                    "omega_upper": m.bounds.as_ref().map(|_| r.map(|r| r[7].clone())),
                    "converged": m.converged,
                    "status": match (m.pair.is_some(), m.converged, &m.pair_enclosure) {
                        (false, true, _) => "certified",
                        (false, false, _) => "not certified",
                        (true, _, Some(e)) if e.certified => "certified: enclosed by proof",
                        (true, _, Some(_)) => "enclosed by proof, wider than the digits asked",
                        (true, true, None) => "counted by proof, value estimated",
                        (true, false, None) => "estimated",
                    },
                });
                if let (Some(e), Some([re_lo, re_hi, g_lo, g_hi]), Some(obj)) =
                    (&m.pair_enclosure, pair_bounds(m, o.digits), v.as_object_mut())
                {
                    obj.insert("omega_re_lower".into(), json!(re_lo));
                    obj.insert("omega_re_upper".into(), json!(re_hi));
                    obj.insert("growth_rate_lower".into(), json!(g_lo));
                    obj.insert("growth_rate_upper".into(), json!(g_hi));
                    obj.insert("enclosure_digits".into(), json!(e.digits));
                }
                v
            }).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
    })
}

/// The readable table of a sweep: the input's context lines, one line per
/// (thrust, mode) with λ2, the mode (a pair as `i–j`), its kind, Re Ω and the
/// growth rate, and what is proved.
pub fn sweep_table(input: &InputEcho, points: &[SweepPoint], digits: u32) -> String {
    let rows = stability_map_rows(points, digits);
    let w = digits as usize + 3;
    let mut s = input.context_lines();
    s.push_str(&format!(
        "{:>w$}  {:>4}  {:<12}  {:<w$}  {:<w$}\n",
        "λ2", "mode", "kind", "Re Ω", "growth"
    ));
    for p in points {
        for (m, r) in p
            .modes
            .iter()
            .zip(rows.iter().filter(|r| r[0] == p.lambda2.to_string()))
        {
            let mode = match m.pair {
                Some((i, j)) => format!("{i}–{j}"),
                None => r[2].clone(),
            };
            s.push_str(&format!(
                "{:>w$}  {:>4}  {:<12}  {:<w$}  {:<w$}\n",
                r[1], mode, r[3], r[4], r[5]
            ));
        }
    }
    s.push_str(
        "real and negative modes: certified enclosures; complex pairs: counted by proof, and enclosed by proof where the JSON's status says so (else estimated); numbered as in solve (by Re λ1)\n",
    );
    s
}

/// The stability map's marker for a sweep's first change of kinds: the
/// critical thrust found in the cell (with its certified bracket when one was
/// proved, else labelled estimated), or the cell's midpoint when none was
/// found there.
pub fn critical_marker(change: &FirstChange) -> (f64, String) {
    let (p, q) = (change.before, change.after);
    match &change.critical {
        Ok(Some(c)) => {
            let x = Rational::from(&c.refined.lambda2_lo + &c.refined.lambda2_hi) / 2u32;
            let label = match &c.bracket {
                Ok(br) => format!(
                    "critical thrust λ2 = {:.6} (certified bracket [{:.8}, {:.8}])",
                    x.to_f64(),
                    br.lo.to_f64(),
                    br.hi.to_f64()
                ),
                Err(_) => format!("critical thrust λ2 ≈ {:.6} (estimated)", x.to_f64()),
            };
            (x.to_f64(), label)
        }
        _ => (
            (p.lambda2.to_f64() + q.lambda2.to_f64()) / 2.0,
            format!(
                "first change between grid points λ2 = {:.4} and {:.4}",
                p.lambda2.to_f64(),
                q.lambda2.to_f64()
            ),
        ),
    }
}

/// The title of the stability map of a sweep: the vehicle's name for a
/// vehicle file that has one, else the taper.
pub fn stability_map_title(input: &InputEcho) -> String {
    if let Some(name) = input.beam_file.as_ref().and_then(|b| b["name"].as_str()) {
        return format!(
            "Stability map: {}, ends {}–{}, model {}",
            crate::vehicle::printable(name),
            input.left,
            input.right,
            input.model
        );
    }
    format!(
        "Stability map: {} taper, α {}, ends {}–{}, model {}",
        input.taper,
        input.show(&input.alpha),
        input.left,
        input.right,
        input.model
    )
}
