//! The outputs of `amdm critical`: the first critical thrust by either route
//! (text and JSON, with one statement of what is proved), the beam unstable
//! for every thrust, nothing found, and the map against α.

use super::{InputEcho, decimal};
use crate::error::Parameter;
use crate::roots::precision_for;
use crate::stability::critical::{Critical, CriticalKind, CriticalThrust};
use crate::stability::margin::ThrustMargin;
use crate::stability::scan::ScannedCritical;
use rug::float::Round;
use rug::{Float, Rational};
use serde_json::{Value, json};

/// The working precision of the printed critical values at `digits` digits.
pub(super) fn precision(digits: u32) -> u32 {
    precision_for(digits) + 16
}

/// The midpoint of [lo, hi] at `prec` bits.
fn centre(lo: &Rational, hi: &Rational, prec: u32) -> Float {
    Float::with_val(prec, &Rational::from(lo + hi)) / 2u32
}

/// The first critical thrust in (0, B], or none: the JSON object `amdm
/// critical --json` prints (`max_thrust` is B). A proof that was not reached
/// says why, with each parameter named by `name` (a front end's names).
pub fn critical_json(
    input: &InputEcho,
    found: Option<&Critical>,
    max_thrust: &Rational,
    digits: u32,
    name: &dyn Fn(Parameter) -> String,
) -> Value {
    match found {
        None => none_json(input, max_thrust),
        Some(Critical::Discriminant(c)) => discriminant_json(input, c, digits),
        Some(Critical::Scan(c)) if c.event.from_zero_thrust => unstable_json(input, c, max_thrust, digits, name),
        Some(Critical::Scan(c)) => scan_json(input, c, digits, name),
    }
}

/// The text `amdm critical` prints for the same result as [`critical_json`].
pub fn critical_text(
    input: &InputEcho,
    found: Option<&Critical>,
    max_thrust: &Rational,
    digits: u32,
    name: &dyn Fn(Parameter) -> String,
) -> String {
    match found {
        None => format!("no critical thrust below {max_thrust}\n"),
        Some(Critical::Discriminant(c)) => discriminant_text(input, c, digits),
        Some(Critical::Scan(c)) if c.event.from_zero_thrust => unstable_text(input, c, digits, name),
        Some(Critical::Scan(c)) => scan_text(input, c, digits, name),
    }
}

fn none_json(input: &InputEcho, max_thrust: &Rational) -> Value {
    json!({"input": input, "max_thrust": max_thrust.to_string(), "critical": null,
    "message": format!("no critical thrust below {max_thrust}")})
}

/// The values both routes print: λ2 (the midpoint), P l²/(E I_ref) = F λ2,
/// λ1 and Ω at the meeting point.
struct Values {
    lambda2: Float,
    load: Float,
    lambda1: Float,
    omega: Float,
}

impl Values {
    fn new(lambda2: Float, lambda1: Float, load_factor: &Rational) -> Values {
        let prec = lambda2.prec();
        let load = Float::with_val(prec, &lambda2 * load_factor);
        let omega = Float::with_val(prec, lambda1.sqrt_ref());
        Values {
            lambda2,
            load,
            lambda1,
            omega,
        }
    }
}

/// The lines both routes print: header, kind, λ2, the load and Ω at the
/// meeting point.
fn common_text(
    input: &InputEcho,
    kind: CriticalKind,
    modes: (usize, usize),
    v: &Values,
    load_factor: &Rational,
    d: u32,
) -> String {
    let mut s = format!(
        "amdm critical: {}, ends {}–{}, model {}\n",
        input.beam_words(),
        input.left,
        input.right,
        input.model
    );
    if let Some(note) = &input.model_note {
        s.push_str(&format!("note: {note}\n"));
    }
    if let Some(b) = &input.beam_text {
        s.push_str(&format!("beam: {b}\n"));
    }
    s.push_str(&format!("load: {}\n", input.load));
    s.push_str(&match kind {
        CriticalKind::Flutter => format!(
            "first critical thrust: flutter — modes {} and {} meet and become a complex pair\n",
            modes.0, modes.1
        ),
        CriticalKind::Divergence => format!("first critical thrust: divergence — mode {} reaches λ1 = 0\n", modes.0),
    });
    s.push_str(&format!("λ2          = {}\n", decimal(&v.lambda2, d, Round::Nearest)));
    s.push_str(&format!(
        "P l²/(E I_ref) = F λ2 = {}   (F = {load_factor})\n",
        decimal(&v.load, d, Round::Nearest)
    ));
    s.push_str(&format!(
        "Ω = √λ1     = {} at the meeting point (λ1 = {})\n",
        decimal(&v.omega, d.min(15), Round::Nearest),
        decimal(&v.lambda1, d.min(15), Round::Nearest)
    ));
    s
}

/// The discriminant route's values: the bracket's ends and midpoint, λ1 at
/// the meeting point, and the order compared with (n, its λ2).
fn discriminant_values(c: &CriticalThrust, d: u32) -> (Float, Float, Values, Option<(usize, String)>) {
    let prec = precision(d);
    let lo = Float::with_val(prec, &c.last.lambda2_lo);
    let hi = Float::with_val(prec, &c.last.lambda2_hi);
    let mid = Float::with_val(prec, &lo + &hi) / 2u32;
    let l1 = Float::with_val(prec, &c.last.lambda1_lo + &c.last.lambda1_hi) / 2u32;
    let prev = c.previous.as_ref().map(|p| {
        let m = centre(&p.lambda2_lo, &p.lambda2_hi, prec);
        (p.terms, decimal(&m, d, Round::Nearest))
    });
    (lo, hi, Values::new(mid, l1, &c.load_factor), prev)
}

fn discriminant_json(input: &InputEcho, c: &CriticalThrust, d: u32) -> Value {
    let (lo, hi, v, prev) = discriminant_values(c, d);
    json!({
        "input": input,
        "kind": c.kind,
        "modes": [c.modes.0, c.modes.1],
        "lambda2": decimal(&v.lambda2, d, Round::Nearest),
        "lambda2_lower": decimal(&lo, d + 5, Round::Down),
        "lambda2_upper": decimal(&hi, d + 5, Round::Up),
        "load_factor": c.load_factor.to_string(),
        "p_l2_over_ei0": decimal(&v.load, d, Round::Nearest),
        "lambda1": decimal(&v.lambda1, d.min(15), Round::Nearest),
        "omega": decimal(&v.omega, d.min(15), Round::Nearest),
        "terms": c.last.terms,
        "lambda1_degree": c.last.lambda1_degree,
        "compared_with": prev.as_ref().map(|p| json!({"terms": p.0, "lambda2": p.1})),
        "converged": c.converged,
        "certified": false,
        "enclosure_of": "a sign change of the discriminant (flutter) or of the λ1⁰ coefficient (divergence) of the truncated D_{n,c}, proved exactly; agreement of successive n is evidence, not proof",
        "coarse_discriminant": c.coarse,
    })
}

fn discriminant_text(input: &InputEcho, c: &CriticalThrust, d: u32) -> String {
    let (_, _, v, prev) = discriminant_values(c, d);
    let mut s = common_text(input, c.kind, c.modes, &v, &c.load_factor, d);
    s.push_str(&match (&prev, c.converged) {
        (Some((n, _)), true) => format!(
            "n = {}, c = {}: converged (n = {n} agrees; an estimate, not a certificate)\n",
            c.last.terms, c.last.lambda1_degree
        ),
        (Some((n, v)), false) => format!(
            "n = {}, c = {}: NOT CONVERGED (n = {n} gives {v})\n",
            c.last.terms, c.last.lambda1_degree
        ),
        (None, _) => format!(
            "n = {}, c = {}: NOT CONVERGED (no second order)\n",
            c.last.terms, c.last.lambda1_degree
        ),
    });
    s.push_str(&format!(
        "candidates from the exact discriminant of D_{{{},W={}}} (degree {} in λ2): {}\n",
        c.coarse.terms,
        c.coarse.weight,
        c.coarse.discriminant_degree,
        c.coarse.candidates.join(", ")
    ));
    s
}

/// What the scan route proved, for the text and the JSON alike: certified,
/// the bracket's ends, and the one statement of it.
fn scan_statement(
    c: &ScannedCritical,
    d: u32,
    name: &dyn Fn(Parameter) -> String,
) -> (bool, Option<[String; 2]>, String) {
    let prec = precision(d);
    match &c.bracket {
        Ok(br) if c.event.kind == CriticalKind::Divergence => {
            let lo = decimal(&Float::with_val(prec, &br.lo), d + 2, Round::Down);
            let hi = decimal(&Float::with_val(prec, &br.hi), d + 2, Round::Up);
            let text = format!(
                "certified: λ1 = 0 is an eigenvalue at some λ2 in [{lo}, {hi}] (D/λ1^k at λ1 = 0 proved of opposite signs at both ends){}",
                first_clause(c)
            );
            (true, Some([lo, hi]), text)
        }
        Ok(br) => {
            let lo = decimal(&Float::with_val(prec, &br.lo), d + 2, Round::Down);
            let hi = decimal(&Float::with_val(prec, &br.hi), d + 2, Round::Up);
            let text = format!(
                "certified: modes {} and {} meet at some λ2 in [{lo}, {hi}] (spectra proved at both ends; no eigenvalue crosses λ1 = {} or {} in between){}",
                c.event.modes.0,
                c.event.modes.1,
                decimal(&Float::with_val(64, &br.window.0), 6, Round::Down),
                decimal(&Float::with_val(64, &br.window.1), 6, Round::Up),
                first_clause(c),
            );
            (true, Some([lo, hi]), text)
        }
        Err(why) => (false, None, format!("not certified: {}", why.render(name))),
    }
}

/// Whether the instability is proved the first (docs/method.md §6.8).
fn first_proved(c: &ScannedCritical) -> bool {
    c.first.as_ref().is_some_and(|f| f.proved())
}

/// The end of the bracket's statement: nothing when the first is proved
/// (the line of [`first_statement`] says so), else the scan's word for it.
fn first_clause(c: &ScannedCritical) -> &'static str {
    if first_proved(c) {
        ""
    } else {
        "; that it is the first is the scan's finding, not proved"
    }
}

/// The line on the first instability: proved, the windows only, or where
/// the proof stopped; `None` when it was not run.
fn first_statement(c: &ScannedCritical) -> Option<String> {
    let f = c.first.as_ref()?;
    let x = |r: &Rational, d: u32, round: Round| decimal(&Float::with_val(precision(20), r), d, round);
    let to = x(&f.to, 20, Round::Down);
    let radius = f.radius.as_ref().map(|r| x(r, 6, Round::Down)).unwrap_or_default();
    let cells = |n: usize| format!("{n} {}", if n == 1 { "cell" } else { "cells" });
    Some(if f.proved() {
        format!(
            "stable for every λ2 in [0, {to}] (proved; eigenvalues with |λ1| < {radius}): in each of {} of λ2 the {} lowest eigenvalues stay real, simple and one in each window of λ1, and D has no other zero in the disc (no complex pair, no negative eigenvalue, none at λ1 = 0)",
            cells(f.cells),
            f.modes
        )
    } else if f.windows_proved() {
        let (a, b, why) = f.open_cell.clone().unwrap_or_default();
        format!(
            "first instability not proved: for every λ2 in [0, {to}] each of {} windows of λ1 holds a real eigenvalue (proved, {}), but that no complex pair or negative eigenvalue enters the disc |λ1| < {radius} is proved on {} of them (from λ2 = {}: {why})",
            f.modes,
            cells(f.cells),
            f.closed,
            format_args!("{} to {}", x(&a, 8, Round::Down), x(&b, 8, Round::Up)),
        )
    } else {
        format!(
            "first instability not proved: the proof below the bracket stopped at λ2 = {} ({})",
            x(&f.reached, 10, Round::Down),
            f.stopped.as_ref().map(|s| s.to_string()).unwrap_or_default()
        )
    })
}

/// The JSON of the proof below the bracket (`null` when it was not run).
fn first_json(c: &ScannedCritical) -> Value {
    let Some(f) = c.first.as_ref() else {
        return Value::Null;
    };
    json!({
        "to": f.to.to_string(),
        "reached": f.reached.to_string(),
        "cells": f.cells,
        "closed_cells": f.closed,
        "tries": f.tries,
        "modes": f.modes,
        "radius": f.radius.as_ref().map(|r| r.to_string()),
        "windows_proved": f.windows_proved(),
        "open_cell": f.open_cell.as_ref().map(|(a, b, why)| json!({"lo": a.to_string(), "hi": b.to_string(), "reason": why})),
        "stopped": f.stopped.as_ref().map(|s| s.to_string()),
        "statement": first_statement(c),
    })
}

/// The scan route's values and the midpoint of the lower-precision check.
fn scan_values(c: &ScannedCritical, d: u32) -> (Values, Float) {
    let prec = precision(d);
    let mid = centre(&c.refined.lambda2_lo, &c.refined.lambda2_hi, prec);
    let other = centre(&c.check.lambda2_lo, &c.check.lambda2_hi, prec);
    let l1 = Float::with_val(prec, &c.refined.lambda1);
    (Values::new(mid, l1, &c.load_factor), other)
}

/// The digits a scan's value is printed to: those asked, or 4 for an event
/// whose refinement did not close (its value is the scan cell's midpoint, an
/// estimate that more digits would dress as a result).
fn shown_digits(c: &ScannedCritical, d: u32) -> u32 {
    if c.is_refined() { d } else { d.min(4) }
}

fn scan_json(input: &InputEcho, c: &ScannedCritical, d: u32, name: &dyn Fn(Parameter) -> String) -> Value {
    let d = shown_digits(c, d);
    let (v, other) = scan_values(c, d);
    let (certified, bracket, statement) = scan_statement(c, d, name);
    json!({
        "input": input,
        "route": "scan",
        "kind": c.event.kind,
        "modes": [c.event.modes.0, c.event.modes.1],
        "lambda2": decimal(&v.lambda2, d, Round::Nearest),
        "load_factor": c.load_factor.to_string(),
        "p_l2_over_ei0": decimal(&v.load, d, Round::Nearest),
        "lambda1": decimal(&v.lambda1, d.min(15), Round::Nearest),
        "omega": decimal(&v.omega, d.min(15), Round::Nearest),
        "precision_bits": c.refined.precision,
        "compared_with": {"precision_bits": c.check.precision, "lambda2": decimal(&other, d, Round::Nearest)},
        "converged": c.converged,
        "certified": certified,
        "certified_bracket": bracket,
        "certificate": statement,
        "first_proved": first_proved(c),
        "first_instability": first_json(c),
        "scan": {"cell": [c.event.lo.to_string(), c.event.hi.to_string()], "evaluations": c.event.evaluations},
        "enclosure_of": "the spectrum is certified at every scan point; the value is the root of h(λ2) = P(u_e)/P''(u_e) on the Taylor model of the true determinant (all tails bounded), refined by the secant method and checked at two precisions; certified_bracket, when present, is proved to hold the coalescence",
    })
}

fn scan_text(input: &InputEcho, c: &ScannedCritical, d: u32, name: &dyn Fn(Parameter) -> String) -> String {
    let d = shown_digits(c, d);
    let (v, other) = scan_values(c, d);
    let (_, _, statement) = scan_statement(c, d, name);
    let mut s = common_text(input, c.event.kind, c.event.modes, &v, &c.load_factor, d);
    if !c.is_refined() {
        s.push_str(&format!(
            "found between λ2 = {} and {} by following the certified spectrum ({} points); NOT REFINED: the value is the midpoint of that cell\n",
            decimal(&Float::with_val(64, &c.event.lo), 8, Round::Down),
            decimal(&Float::with_val(64, &c.event.hi), 8, Round::Up),
            c.event.evaluations,
        ));
        s.push_str(&statement);
        s.push('\n');
        return s;
    }
    s.push_str(&format!(
        "found between λ2 = {} and {} by following the certified spectrum ({} points); refined on the true determinant at {} and {} bits: {}\n",
        decimal(&Float::with_val(64, &c.event.lo), 8, Round::Down),
        decimal(&Float::with_val(64, &c.event.hi), 8, Round::Up),
        c.event.evaluations,
        c.check.precision,
        c.refined.precision,
        if c.converged {
            "they agree".to_string()
        } else {
            format!(
                "NOT CONVERGED (the lower precision gives {})",
                decimal(&other, d, Round::Nearest)
            )
        }
    ));
    s.push_str(&statement);
    s.push('\n');
    if let Some(first) = first_statement(c) {
        s.push_str(&first);
        s.push('\n');
    }
    s
}

/// A beam with a negative eigenvalue from λ2 = 0⁺ on: what is proved over the
/// range of thrusts (certified, the range, the statement).
fn unstable_statement(c: &ScannedCritical, name: &dyn Fn(Parameter) -> String) -> (bool, Option<[String; 2]>, String) {
    match c.static_instability.as_ref() {
        Some(Ok(p)) => {
            let from = decimal(&Float::with_val(64, &p.from), 6, Round::Down);
            let to = decimal(&Float::with_val(64, &p.to), 6, Round::Down);
            let cells = format!(
                "{} {}, each with two Taylor models in λ2 over the cell, at window edges x < y ≤ 0: D(x, λ2) and D(y, λ2) keep opposite signs for every λ2 of the cell",
                p.cells,
                if p.cells == 1 { "cell" } else { "cells" }
            );
            let short = p
                .stopped
                .as_ref()
                .map(|w| format!("; not proved above {to}: {w}"))
                .unwrap_or_default();
            let (range, statement) = if p.onset {
                (
                    ["0".to_string(), p.to.to_string()],
                    format!(
                        "certified: a negative eigenvalue λ1 < 0 exists for every λ2 in (0, {to}] (on (0, {from}]: D(0, λ2)/λ2 and D(−Kλ2, λ2)/λ2 keep opposite signs, two Taylor models along rays λ1 = μλ2 from the rigid-body root at the origin; on [{from}, {to}]: {cells}){short}"
                    ),
                )
            } else {
                (
                    [p.from.to_string(), p.to.to_string()],
                    format!(
                        "certified: a negative eigenvalue λ1 < 0 exists for every λ2 in [{from}, {to}] ({cells}){short}; below {from} the rigid-body root of λ2 = 0 leaves λ1 = 0 downward (the scan's finding, not proved)"
                    ),
                )
            };
            (true, Some(range), statement)
        }
        Some(Err(why)) => (
            false,
            None,
            format!("not certified over the range: {}", why.render(name)),
        ),
        None => (false, None, "not certified over the range".to_string()),
    }
}

/// The growth rate √(−λ1) at the scan's first thrust.
fn growth_rate(c: &ScannedCritical) -> Float {
    let l1 = &c.refined.lambda1;
    Float::with_val(l1.prec(), -l1).sqrt()
}

fn unstable_json(
    input: &InputEcho,
    c: &ScannedCritical,
    max_thrust: &Rational,
    digits: u32,
    name: &dyn Fn(Parameter) -> String,
) -> Value {
    let (certified, range, statement) = unstable_statement(c, name);
    json!({
        "input": input,
        "route": "scan",
        "kind": "divergence",
        "unstable_for_every_thrust": true,
        "modes": [1, 1],
        "lambda2": "0",
        "max_thrust": max_thrust.to_string(),
        "first_thrust": c.event.hi.to_string(),
        "lambda1_at_first_thrust": decimal(&c.refined.lambda1, digits.min(15), Round::Nearest),
        "growth_rate_at_first_thrust": decimal(&growth_rate(c), digits.min(15), Round::Nearest),
        "certified": certified,
        "certified_range": range,
        // (0, to]: λ2 = 0 itself has the rigid-body root, no negative eigenvalue
        "certified_range_open_at_zero": matches!(c.static_instability.as_ref(), Some(Ok(p)) if p.onset),
        "certificate": statement,
    })
}

fn unstable_text(input: &InputEcho, c: &ScannedCritical, digits: u32, name: &dyn Fn(Parameter) -> String) -> String {
    let (_, _, statement) = unstable_statement(c, name);
    format!(
        "amdm critical: {} taper, α {}, β {} (given: {}), ends {}–{}, model {}\n\
         first critical thrust: none above zero — unstable for every thrust > 0 (divergence: a negative eigenvalue λ1 < 0 from λ2 = 0⁺ on)\n\
         at λ2 = {}: λ1 = {} (certified), growth rate √(−λ1) = {}\n\
         {statement}\n",
        input.taper,
        input.show(&input.alpha),
        input.show(&input.beta),
        input.given,
        input.left,
        input.right,
        input.model,
        decimal(&Float::with_val(64, &c.event.hi), 6, Round::Nearest),
        decimal(&c.refined.lambda1, digits.min(15), Round::Nearest),
        decimal(&growth_rate(c), digits.min(15), Round::Nearest)
    )
}

/// One α of the map of the first critical thrust against the taper.
#[derive(Clone, Debug)]
pub struct CriticalMapEntry {
    /// α as the user wrote it.
    pub alpha_text: String,
    /// α, exactly.
    pub alpha: Rational,
    /// The first critical thrust by the scan route, if one lies below B.
    pub critical: Option<ScannedCritical>,
}

/// The map's λ2 of one entry (the refined midpoint).
fn map_lambda2(c: &ScannedCritical, digits: u32) -> Float {
    centre(&c.refined.lambda2_lo, &c.refined.lambda2_hi, precision(digits))
}

/// The points of the map's figure: (α, λ2, kind) for each α with a critical
/// thrust.
pub fn critical_map_points(entries: &[CriticalMapEntry], digits: u32) -> Vec<(f64, f64, String)> {
    entries
        .iter()
        .filter_map(|e| {
            let c = e.critical.as_ref()?;
            Some((
                Float::with_val(64, &e.alpha).to_f64(),
                map_lambda2(c, digits).to_f64(),
                c.event.kind.name().to_string(),
            ))
        })
        .collect()
}

/// One JSON object per α of the map.
fn map_objects(entries: &[CriticalMapEntry], max_thrust: &Rational, digits: u32) -> Vec<Value> {
    entries
        .iter()
        .map(|e| match &e.critical {
            Some(c) => json!({
                "alpha": e.alpha_text, "kind": c.event.kind, "modes": [c.event.modes.0, c.event.modes.1],
                "lambda2": decimal(&map_lambda2(c, digits), digits, Round::Nearest), "converged": c.converged,
            }),
            None => json!({"alpha": e.alpha_text, "kind": null, "message": format!("no critical thrust below {max_thrust}")}),
        })
        .collect()
}

/// The JSON object of the map (`critical --alphas --json`).
pub fn critical_map_json(entries: &[CriticalMapEntry], max_thrust: &Rational, digits: u32) -> Value {
    json!({"max_thrust": max_thrust.to_string(), "map": map_objects(entries, max_thrust, digits)})
}

/// The table of the map: α, the kind, the modes that meet and λ2 (or why
/// there is none).
pub fn critical_map_table(entries: &[CriticalMapEntry], max_thrust: &Rational, digits: u32) -> String {
    let mut s = format!("{:>8}  {:<11}  {:<7}  λ2\n", "α", "kind", "modes");
    for v in &map_objects(entries, max_thrust, digits) {
        s.push_str(&format!(
            "{:>8}  {:<11}  {:<7}  {}\n",
            v["alpha"].as_str().unwrap_or(""),
            v["kind"].as_str().unwrap_or("none"),
            v["modes"]
                .as_array()
                .map(|m| format!("{}, {}", m[0], m[1]))
                .unwrap_or_default(),
            v["lambda2"].as_str().or(v["message"].as_str()).unwrap_or("")
        ));
    }
    s
}

/// The title of the map's figure (the taper, ends and model as given).
pub fn critical_map_title(taper: &str, left: &str, right: &str, model: &str) -> String {
    format!("First critical thrust, {taper} taper, ends {left}–{right}, model {model}")
}

/// The lines `critical --beam F` adds for an SI file: the critical thrust in
/// newtons and the margin P_crit/P to the file's thrust, each with its
/// bounds (rounded outward from the exact ones), and what they rest on.
///
/// ```
/// use amdm::report::critical::margin_text;
/// use amdm::stability::margin::ThrustMargin;
/// use rug::Rational;
/// let m = ThrustMargin {
///     newtons_per_lambda2: Rational::from(2),
///     critical_lo: Rational::from(20),
///     critical_hi: Rational::from(21),
///     proved: true,
///     thrust: Some(Rational::from(10)),
///     margin: Some((Rational::from(2), Rational::from((9, 4)))),
/// };
/// let t = margin_text(&m, 4);
/// assert!(t.contains("P_crit = 20.50 N ∈ [20.000, 21.000] N"), "{t}");
/// assert!(t.contains("P_crit/P = 2.125 ∈ [2.0000, 2.2500]"), "{t}");
/// ```
pub fn margin_text(m: &ThrustMargin, digits: u32) -> String {
    let prec = precision(digits);
    let (mid, lo, hi) = shown_bounds(&m.critical_lo, &m.critical_hi, digits, prec);
    let basis = if m.proved {
        "proved: the certified bracket of λ2"
    } else {
        "estimated: the refinement's bracket of λ2, no proved bracket"
    };
    let mut s = format!(
        "critical thrust P_crit = {mid} N ∈ [{lo}, {hi}] N ({basis}, times F·EI_ref/l² = {} N)\n",
        decimal(&Float::with_val(prec, &m.newtons_per_lambda2), digits, Round::Nearest)
    );
    match (&m.thrust, &m.margin) {
        (Some(p), Some((a, b))) => {
            let (mid, lo, hi) = shown_bounds(a, b, digits, prec);
            s.push_str(&format!(
                "margin to the file's thrust P = {} N: P_crit/P = {mid} ∈ [{lo}, {hi}]{}\n",
                decimal(&Float::with_val(prec, p), digits, Round::Nearest),
                if m.proved { "" } else { " (estimated)" }
            ));
        }
        _ => s.push_str("margin: the file gives no thrust (load.newtons, load.lambda2 or load.p_l2_over_ei)\n"),
    }
    s
}

/// The midpoint to `digits` digits and the bounds to `digits + 1`, rounded
/// outward.
pub(super) fn shown_bounds(lo: &Rational, hi: &Rational, digits: u32, prec: u32) -> (String, String, String) {
    (
        decimal(&centre(lo, hi, prec), digits, Round::Nearest),
        decimal(&Float::with_val_round(prec, lo, Round::Down).0, digits + 1, Round::Down),
        decimal(&Float::with_val_round(prec, hi, Round::Up).0, digits + 1, Round::Up),
    )
}

/// The JSON object of [`margin_text`] (the field `margin` of `critical
/// --beam F --json` for an SI file).
pub fn margin_json(m: &ThrustMargin, digits: u32) -> Value {
    let prec = precision(digits);
    let (mid, lo, hi) = shown_bounds(&m.critical_lo, &m.critical_hi, digits + 4, prec);
    let margin = m.margin.as_ref().map(|(a, b)| {
        let (mid, lo, hi) = shown_bounds(a, b, digits + 4, prec);
        json!({"value": mid, "lower": lo, "upper": hi})
    });
    json!({
        "critical_thrust_newtons": mid,
        "critical_thrust_newtons_lower": lo,
        "critical_thrust_newtons_upper": hi,
        "newtons_per_lambda2": m.newtons_per_lambda2.to_string(),
        "proved": m.proved,
        "thrust_newtons": m.thrust.as_ref().map(ToString::to_string),
        "margin": margin,
        "statement": "P_crit = λ2 · F · EI_ref/l² and P_crit/P = λ2/λ2_file, exact over the λ2 bracket (the certified one when proved), rounded outward",
    })
}
