//! The outputs of `amdm flight`: per state t, thrust, mass, acceleration and
//! each mode's frequency in Hz with its proved enclosure (a table, CSV, JSON),
//! and the figure of f_i against t with the staging events marked.
//!
//! The frequencies are the certified Ω of each state's own beam times
//! √(EI_ref/(ρA_ref l⁴)) of that state's references, over 2π (Eq. 16; the
//! rounding of [`crate::units::frequencies_for_scale`] is outward).

use super::plot::{Figure, Legend, Panel, Series, Style};
use super::{InputEcho, decimal};
use crate::roots::precision_for;
use crate::stability::critical::CriticalKind;
use crate::stability::flight::CloseApproach;
use crate::stability::margin::StateMargin;
use crate::stability::sweep::{ModeKind, SweepPoint};
use crate::units::frequencies_for_scale;
use crate::vehicle::VehicleFile;
use crate::vehicle::flight::FlightState;
use rug::float::{Constant, Round};
use rug::{Float, Rational};
use serde_json::{Value, json};

/// The CSV columns of [`flight_csv`].
pub const FLIGHT_COLUMNS: [&str; 12] = [
    "t_s",
    "thrust_N",
    "mass_kg",
    "accel_m_s2",
    "mode",
    "f_Hz",
    "f_lower_Hz",
    "f_upper_Hz",
    "kind",
    "growth_rate_per_s",
    "growth_rate_lower_per_s",
    "growth_rate_upper_per_s",
];

/// One mode at one state, in SI units.
#[derive(Clone, Debug)]
pub struct FlightMode {
    /// Its number in the spectrum (docs/method.md §5.7).
    pub index: usize,
    /// Real, negative (divergence) or one of a complex pair (flutter).
    pub kind: ModeKind,
    /// The two numbers of its complex pair.
    pub pair: Option<(usize, usize)>,
    /// f = ω/2π in Hz (Re f of a complex pair; 0 for a negative λ1).
    pub hertz: Float,
    /// The proved enclosure of f (real modes) or of Re f (an enclosed complex
    /// pair, docs/method.md §5.12), rounded outward.
    pub hertz_bounds: Option<(Float, Float)>,
    /// Growth rate in 1/s: √(−λ1)·√(EI_ref/(ρA_ref l⁴)) of a negative λ1,
    /// ±|Im ω| of a complex pair, 0 for a real mode.
    pub growth_per_s: Float,
    /// The proved enclosure of the growth rate of an enclosed complex pair's
    /// member (with its sign), in 1/s, rounded outward.
    pub growth_bounds: Option<(Float, Float)>,
    /// An enclosed pair: whether its enclosure reaches the digits asked.
    pub pair_certified: Option<bool>,
    /// Certified (real, negative) or counted by proof (a pair).
    pub converged: bool,
}

/// One state of the flight with its modes.
#[derive(Clone, Debug)]
pub struct FlightRow {
    /// The state (time, fills, drops, where it comes from).
    pub state: FlightState,
    /// Thrust P in N.
    pub thrust_n: Rational,
    /// The whole mass in kg.
    pub mass_kg: Rational,
    /// λ2 of the state's own beam (Eq. 16).
    pub lambda2: Rational,
    /// The modes, in the one numbering.
    pub modes: Vec<FlightMode>,
    /// The first critical thrust of the state's beam and its margin to the
    /// state's thrust (`flight --margins`; `None` when not asked).
    pub margin: Option<StateMargin>,
}

/// A state's row: its vehicle (the state's own file), λ2 and its certified
/// point.
pub fn flight_row(
    state: &FlightState,
    vehicle: &VehicleFile,
    lambda2: &Rational,
    p: &SweepPoint,
    digits: u32,
) -> FlightRow {
    let prec = precision_for(digits) + 32;
    let k = vehicle.reference.frequency_scale();
    let root_k = Float::with_val(prec, &k).sqrt();
    let two_pi = Float::with_val(prec, Constant::Pi) * 2u32;
    let modes = p
        .modes
        .iter()
        .map(|m| {
            let estimate = || Float::with_val(prec, &m.omega_re * &root_k) / &two_pi;
            let (hertz, hertz_bounds) = match (&m.bounds, &m.pair_enclosure) {
                (Some(b), _) => {
                    let f = frequencies_for_scale(&k, &b.omega_lo, &b.omega_hi, prec);
                    (
                        super::midpoint(&f.hertz_lo, &f.hertz_hi),
                        Some((f.hertz_lo, f.hertz_hi)),
                    )
                }
                (None, Some(e)) => {
                    let f = frequencies_for_scale(&k, &e.omega_re_lo, &e.omega_re_hi, prec);
                    (estimate(), Some((f.hertz_lo, f.hertz_hi)))
                }
                (None, None) => (estimate(), None),
            };
            // the growth rate |Im Ω| √(EI_ref/(ρA_ref l⁴)) in 1/s: scaled as
            // Ω is (the same outward rounding), the decaying member negated
            let growth_bounds = m.pair_enclosure.as_ref().map(|e| {
                let g = frequencies_for_scale(&k, &e.growth_lo, &e.growth_hi, prec);
                if m.growth_rate.is_sign_negative() {
                    (Float::with_val(prec, -&g.omega_hi), Float::with_val(prec, -&g.omega_lo))
                } else {
                    (g.omega_lo, g.omega_hi)
                }
            });
            FlightMode {
                index: m.index,
                kind: m.kind,
                pair: m.pair,
                hertz,
                hertz_bounds,
                growth_per_s: Float::with_val(prec, &m.growth_rate * &root_k),
                growth_bounds,
                pair_certified: m.pair_enclosure.as_ref().map(|e| e.certified),
                converged: m.converged,
            }
        })
        .collect();
    FlightRow {
        state: state.clone(),
        thrust_n: vehicle.thrust_force(lambda2),
        mass_kg: vehicle.total_mass_dimensional(),
        lambda2: lambda2.clone(),
        modes,
        margin: None,
    }
}

/// A rational to `digits` significant digits, trailing zeros dropped.
fn short(x: &Rational, digits: u32) -> String {
    let s = decimal(&Float::with_val(precision_for(digits) + 16, x), digits, Round::Nearest);
    trim(s)
}

fn trim(s: String) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

fn acceleration(r: &FlightRow) -> Rational {
    Rational::from(&r.thrust_n / &r.mass_kg)
}

fn kind_word(kind: ModeKind) -> &'static str {
    match kind {
        ModeKind::Real => "real",
        ModeKind::ComplexPair => "complex-pair",
        ModeKind::Negative => "negative",
    }
}

/// The growth-rate bounds of an enclosed pair's member as text (empty
/// otherwise).
fn growth_texts(m: &FlightMode, digits: u32) -> [String; 2] {
    match &m.growth_bounds {
        Some((lo, hi)) => [decimal(lo, digits + 3, Round::Down), decimal(hi, digits + 3, Round::Up)],
        None => Default::default(),
    }
}

/// f, its bounds (real modes; Re f of an enclosed pair) and the growth rate
/// as text.
fn mode_texts(m: &FlightMode, digits: u32) -> [String; 4] {
    let (lo, hi) = match &m.hertz_bounds {
        Some((lo, hi)) => (decimal(lo, digits + 3, Round::Down), decimal(hi, digits + 3, Round::Up)),
        None => (String::new(), String::new()),
    };
    let f = match m.kind {
        ModeKind::Negative => "0".to_string(),
        _ => decimal(&m.hertz, digits, Round::Nearest),
    };
    [f, lo, hi, decimal(&m.growth_per_s, digits, Round::Nearest)]
}

/// The CSV of a flight: [`FLIGHT_COLUMNS`], one line per (state, mode).
///
/// Rows that carry margins (`flight --margins`) add [`MARGIN_COLUMNS`], the
/// state's margin repeated on each of its modes' lines.
pub fn flight_csv(rows: &[FlightRow], digits: u32) -> String {
    let margins = rows.iter().any(|r| r.margin.is_some());
    let mut s = FLIGHT_COLUMNS.join(",");
    if margins {
        s.push(',');
        s.push_str(&MARGIN_COLUMNS.join(","));
    }
    s.push('\n');
    for r in rows {
        let head = [
            short(&r.state.t, 12),
            short(&r.thrust_n, 12),
            short(&r.mass_kg, 12),
            short(&acceleration(r), 10),
        ]
        .join(",");
        let tail = match (&r.margin, margins) {
            (Some(m), _) => {
                let ([p, plo, phi], [q, qlo, qhi]) = margin_values(m, digits);
                format!(",{p},{plo},{phi},{q},{qlo},{qhi},{}", margin_status(m))
            }
            (None, true) => ",,,,,,,".to_string(),
            (None, false) => String::new(),
        };
        for m in &r.modes {
            let [f, lo, hi, g] = mode_texts(m, digits);
            let [g_lo, g_hi] = growth_texts(m, digits);
            s.push_str(&format!(
                "{head},{},{f},{lo},{hi},{},{g},{g_lo},{g_hi}{tail}\n",
                m.index,
                kind_word(m.kind)
            ));
        }
    }
    s
}

/// The CSV columns [`flight_csv`] adds when the rows carry margins
/// (`flight --margins`): P_crit in N and P_crit/P, each with its bounds
/// rounded outward, and a status word ([`margin_status`]).
pub const MARGIN_COLUMNS: [&str; 7] = [
    "p_crit_N",
    "p_crit_lower_N",
    "p_crit_upper_N",
    "margin",
    "margin_lower",
    "margin_upper",
    "margin_status",
];

/// The status word of a state's margin: `flutter` or `divergence` with
/// `-proved` (the critical thrust lies in its certified bracket) or
/// `-estimated` (the refinement's bracket), `unstable-for-every-thrust`, or
/// `none-below-limit` (P_crit above the search's limit: only a lower bound).
pub fn margin_status(m: &StateMargin) -> String {
    match m {
        StateMargin::Critical { kind, margin } => {
            format!("{}-{}", kind.name(), if margin.proved { "proved" } else { "estimated" })
        }
        StateMargin::UnstableFromZero => "unstable-for-every-thrust".into(),
        StateMargin::NoneBelow { .. } => "none-below-limit".into(),
    }
}

/// P_crit (N) and P_crit/P as [value, lower, upper] texts (empty where there
/// is no such number; a limit gives the lower bound alone).
fn margin_values(m: &StateMargin, digits: u32) -> ([String; 3], [String; 3]) {
    let prec = super::critical::precision(digits);
    let triple = |lo: &Rational, hi: &Rational| {
        let (mid, lo, hi) = super::critical::shown_bounds(lo, hi, digits, prec);
        [mid, lo, hi]
    };
    let below = |x: &Rational| decimal(&Float::with_val_round(prec, x, Round::Down).0, digits + 1, Round::Down);
    let none = || [String::new(), String::new(), String::new()];
    match m {
        StateMargin::Critical { margin, .. } => (
            triple(&margin.critical_lo, &margin.critical_hi),
            margin.margin.as_ref().map(|(a, b)| triple(a, b)).unwrap_or_else(none),
        ),
        StateMargin::UnstableFromZero => (none(), none()),
        StateMargin::NoneBelow {
            limit_newtons,
            margin_above,
        } => (
            [String::new(), below(limit_newtons), String::new()],
            [
                String::new(),
                margin_above.as_ref().map(below).unwrap_or_default(),
                String::new(),
            ],
        ),
    }
}

/// A state's margin as one sentence of the table.
fn margin_sentence(m: &StateMargin, digits: u32) -> String {
    let ([p, plo, phi], [r, rlo, rhi]) = margin_values(m, digits);
    match m {
        StateMargin::Critical { kind, margin } => {
            let ratio = if r.is_empty() {
                "no margin: the state gives no thrust".to_string()
            } else {
                format!("P_crit/P = {r} ∈ [{rlo}, {rhi}]")
            };
            let basis = if margin.proved {
                "bracket proved"
            } else {
                "estimated: no proved bracket"
            };
            format!(
                "P_crit = {p} N ∈ [{plo}, {phi}] N, {ratio} ({}; {basis}; that it is the first is the scan's finding)",
                kind.name()
            )
        }
        StateMargin::UnstableFromZero => {
            "unstable for every thrust > 0 (divergence from λ2 = 0⁺): no margin".to_string()
        }
        StateMargin::NoneBelow { .. } => {
            let ratio = if rlo.is_empty() {
                String::new()
            } else {
                format!(", P_crit/P > {rlo}")
            };
            format!("none below the search's limit: P_crit > {plo} N{ratio} (the scan's finding)")
        }
    }
}

/// The margins block of the table: one line per state that carries one.
fn margins_block(rows: &[FlightRow], digits: u32) -> String {
    let mut s = String::new();
    for r in rows {
        if let Some(m) = &r.margin {
            if s.is_empty() {
                s.push_str(
                    "margins: the first critical thrust of each state's beam (flutter or divergence, as amdm critical finds it) against the state's thrust P\n",
                );
            }
            s.push_str(&format!(
                "{:>9}  {:<16}  {}\n",
                short(&r.state.t, 8),
                state_words(&r.state),
                margin_sentence(m, digits)
            ));
        }
    }
    s
}

/// The JSON object of a state's margin.
fn margin_object(m: &StateMargin, digits: u32) -> Value {
    let ([p, plo, phi], [r, rlo, rhi]) = margin_values(m, digits + 4);
    let some = |t: String| (!t.is_empty()).then_some(t);
    let (kind, proved) = match m {
        StateMargin::Critical { kind, margin } => (Some(*kind), margin.proved),
        _ => (None::<CriticalKind>, false),
    };
    json!({
        "status": margin_status(m),
        "kind": kind,
        "bracket_proved": proved,
        "first": "the scan's finding, not proved",
        "critical_thrust_newtons": some(p),
        "critical_thrust_newtons_lower": some(plo),
        "critical_thrust_newtons_upper": some(phi),
        "margin": some(r),
        "margin_lower": some(rlo),
        "margin_upper": some(rhi),
    })
}

/// The status words of one mode, as `solve` reports a mode of its kind.
fn status(m: &FlightMode, digits: u32) -> String {
    let [_, lo, hi, g] = mode_texts(m, digits);
    match (m.kind, m.converged) {
        (ModeKind::Real, true) => format!("certified: f ∈ [{lo}, {hi}]"),
        (ModeKind::Real, false) => format!("not certified to the digits asked: f ∈ [{lo}, {hi}]"),
        (ModeKind::Negative, c) => format!(
            "{}: λ1 < 0, statically unstable (divergence), growth rate {g} 1/s",
            if c { "certified" } else { "not certified" }
        ),
        (ModeKind::ComplexPair, _) if m.pair_certified.is_some() => {
            let [g_lo, g_hi] = growth_texts(m, digits);
            format!(
                "complex pair (flutter): Re f ∈ [{lo}, {hi}], growth rate ∈ [{g_lo}, {g_hi}] 1/s ({})",
                if m.pair_certified == Some(true) {
                    "certified: enclosed by proof"
                } else {
                    "enclosed by proof, wider than the digits asked"
                }
            )
        }
        (ModeKind::ComplexPair, c) => format!(
            "complex pair (flutter), growth rate {g} 1/s: {}",
            if c {
                "counted by proof, value estimated"
            } else {
                "estimated"
            }
        ),
    }
}

/// The state's name or where it lies between two states.
fn state_words(s: &FlightState) -> String {
    match &s.name {
        Some(n) => crate::vehicle::printable(n),
        None if s.origin.starts_with("between") => "(interpolated)".into(),
        None => String::new(),
    }
}

/// The readable table: `heading` (the vehicle and the options), one line per
/// (state, mode), then the staging events and the close approaches.
pub fn flight_table(heading: &str, rows: &[FlightRow], approaches: &[CloseApproach], digits: u32) -> String {
    let mut s = heading.to_string();
    let w = digits as usize + 2;
    s.push_str(&format!(
        "{:>9}  {:<16}  {:>12}  {:>11}  {:>12}  {:>4}  {:<w$}  status\n",
        "t [s]", "state", "thrust [N]", "mass [kg]", "accel [m/s²]", "mode", "f [Hz]"
    ));
    for r in rows {
        for (k, m) in r.modes.iter().enumerate() {
            let [f, ..] = mode_texts(m, digits);
            let mode = match m.pair {
                Some((i, j)) => format!("{i}–{j}"),
                None => m.index.to_string(),
            };
            let head = if k == 0 {
                format!(
                    "{:>9}  {:<16}  {:>12}  {:>11}  {:>12}",
                    short(&r.state.t, 8),
                    state_words(&r.state),
                    short(&r.thrust_n, 8),
                    short(&r.mass_kg, 8),
                    short(&acceleration(r), 6)
                )
            } else {
                " ".repeat(9 + 2 + 16 + 2 + 12 + 2 + 11 + 2 + 12)
            };
            s.push_str(&format!("{head}  {mode:>4}  {f:<w$}  {}\n", status(m, digits)));
        }
    }
    s.push_str(&margins_block(rows, digits));
    for r in rows.iter().filter(|r| !r.state.drops_here.is_empty()) {
        s.push_str(&format!(
            "staging: at t = {} s{} drops {}\n",
            short(&r.state.t, 8),
            match state_words(&r.state).as_str() {
                "" => String::new(),
                w => format!(" ({w})"),
            },
            r.state
                .drops_here
                .iter()
                .map(|d| format!("'{}'", crate::vehicle::printable(d)))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    for a in approaches {
        s.push_str(&format!(
            "close approach: modes {} and {} come closest at t = {} s (relative gap {:.3} %): a crossing or a veering; at each state the modes are numbered by frequency (proved), which curve continues which across it is not\n",
            a.mode,
            a.mode + 1,
            short(&rows[a.at].state.t, 8),
            a.gap * 100.0
        ));
    }
    s
}

/// What a flight's states are, in words: the file's own, or the grid
/// `between` = (t0, t1, K) of `flight --between`.
///
/// ```
/// use amdm::report::flight::states_description;
/// assert_eq!(states_description(None, 5), "the file's 5 states");
/// assert!(states_description(Some(("0", "10", 4)), 5).starts_with("5 times from t = 0 s to 10 s"));
/// ```
pub fn states_description(between: Option<(&str, &str, usize)>, count: usize) -> String {
    match between {
        Some((t0, t1, k)) => format!(
            "{} times from t = {t0} s to {t1} s, the fills and the thrust linear in t between the file's states",
            k + 1
        ),
        None => format!("the file's {count} states"),
    }
}

/// The `input` object of [`flight_json`]: the file (as shown), the
/// vehicle's name, the states ([`states_description`]), the modes asked and
/// the first state's load, ends and model.
pub fn flight_heading(
    beam_file: Option<&str>,
    name: Option<&str>,
    states: &str,
    modes: usize,
    first: &InputEcho,
) -> Value {
    json!({
        "beam_file": beam_file.map(crate::vehicle::printable),
        "name": name,
        "states": states,
        "modes": modes,
        "load": first.load,
        "ends": [first.left, first.right],
        "model": first.model,
    })
}

/// The JSON of a flight: per state its time, thrust, mass, acceleration,
/// fills, drops and modes (the values of [`flight_csv`], exact inputs as
/// fractions), and the close approaches.
pub fn flight_json(heading: Value, rows: &[FlightRow], approaches: &[CloseApproach], digits: u32) -> Value {
    json!({
        "input": heading,
        "digits": digits,
        "units": {"t": "s", "thrust": "N", "mass": "kg", "acceleration": "m/s^2", "frequency": "Hz", "growth_rate": "1/s"},
        "note": "each state's beam is certified as solve certifies it; modes are numbered by Re λ1 at each state (proved); real and negative modes: certified enclosures; complex pairs: counted by proof and, where enclosed_by_proof, Re f and the growth rate enclosed by proof (docs/method.md §5.12; frequency_hz_lower/upper are then Re f's), else estimated",
        "states": rows.iter().map(|r| json!({
            "t": r.state.t.to_string(),
            "name": r.state.name,
            "origin": r.state.origin,
            "drops": r.state.drops_here,
            "fills": r.state.fills.iter().map(|f| f.as_ref().map(|f| f.to_string())).collect::<Vec<_>>(),
            "thrust_n": r.thrust_n.to_string(),
            "mass_kg": r.mass_kg.to_string(),
            "acceleration_m_s2": short(&acceleration(r), 12),
            "lambda2": r.lambda2.to_string(),
            "modes": r.modes.iter().map(|m| {
                let [f, lo, hi, g] = mode_texts(m, digits);
                json!({
                    "index": m.index,
                    "kind": m.kind,
                    "pair": m.pair.map(|(i, j)| [i, j]),
                    "frequency_hz": f,
                    "frequency_hz_lower": m.hertz_bounds.as_ref().map(|_| lo),
                    "frequency_hz_upper": m.hertz_bounds.as_ref().map(|_| hi),
                    "growth_rate_per_s": g,
                    "growth_rate_per_s_lower": m.growth_bounds.as_ref().map(|_| growth_texts(m, digits)[0].clone()),
                    "growth_rate_per_s_upper": m.growth_bounds.as_ref().map(|_| growth_texts(m, digits)[1].clone()),
                    "enclosed_by_proof": m.pair_certified.is_some(),
                    "converged": m.converged,
                })
            }).collect::<Vec<_>>(),
        })).zip(rows).map(|(mut o, r)| {
            // only a flight asked for its margins carries them
            if let Some(m) = &r.margin {
                o["margin"] = margin_object(m, digits);
            }
            o
        }).collect::<Vec<_>>(),
        "close_approaches": approaches.iter().map(|a| json!({
            "modes": [a.mode, a.mode + 1],
            "t": rows[a.at].state.t.to_string(),
            "relative_gap": a.gap,
        })).collect::<Vec<_>>(),
    })
}

/// f_i (Hz) against t (s), one curve per mode number (Re f of a complex
/// pair; a negative λ1 left out), staging events as vertical dashed lines,
/// close approaches as markers; titled `title`.
pub fn flight_figure(rows: &[FlightRow], approaches: &[CloseApproach], title: &str) -> Figure {
    let modes = rows
        .iter()
        .flat_map(|r| r.modes.iter().map(|m| m.index))
        .max()
        .unwrap_or(0);
    let mut series = Vec::new();
    let top = rows
        .iter()
        .flat_map(|r| r.modes.iter().map(|m| m.hertz.to_f64()))
        .fold(0.0, f64::max);
    for i in 1..=modes {
        let points: Vec<(f64, f64)> = rows
            .iter()
            .filter_map(|r| {
                r.modes
                    .iter()
                    .find(|m| m.index == i && m.kind != ModeKind::Negative)
                    .map(|m| (r.state.t.to_f64(), m.hertz.to_f64()))
            })
            .collect();
        series.push(Series {
            label: format!("mode {i}"),
            points,
            style: Style::Line,
            colour: i - 1,
        });
    }
    for (k, r) in rows.iter().filter(|r| !r.state.drops_here.is_empty()).enumerate() {
        let t = r.state.t.to_f64();
        series.push(Series {
            label: if k == 0 {
                "staging (parts dropped)".into()
            } else {
                String::new()
            },
            points: vec![(t, 0.0), (t, top * 1.05)],
            style: Style::Dashed,
            colour: 6,
        });
    }
    if !approaches.is_empty() {
        series.push(Series {
            label: "closest approach of two modes (crossing or veering)".into(),
            points: approaches
                .iter()
                .filter_map(|a| {
                    let r = &rows[a.at];
                    r.modes
                        .iter()
                        .find(|m| m.index == a.mode)
                        .map(|m| (r.state.t.to_f64(), m.hertz.to_f64()))
                })
                .collect(),
            style: Style::Markers,
            colour: 6,
        });
    }
    let mut panels = vec![Panel {
        title: String::new(),
        x_label: "time t [s]".into(),
        y_label: "frequency f [Hz] (certified at each state)".into(),
        series,
        legend: Legend::UpperLeft,
        ..Panel::default()
    }];
    if rows.iter().any(|r| r.margin.is_some()) {
        panels.push(margin_panel(rows));
    }
    let width = 1000 + 600 * (panels.len() as u32 - 1);
    Figure {
        title: title.to_string(),
        panels,
        size: (width, 640),
    }
}

/// The margin P_crit/P against t (`flight --margins`), on a logarithmic
/// axis: the bracket's midpoint where there is a critical thrust, the lower
/// bound B/λ2 as a marker where none lies below the search's limit.
fn margin_panel(rows: &[FlightRow]) -> Panel {
    let mut found = Vec::new();
    let mut above = Vec::new();
    for r in rows {
        let t = r.state.t.to_f64();
        match &r.margin {
            Some(StateMargin::Critical { margin, .. }) => {
                if let Some((lo, hi)) = &margin.margin {
                    found.push((t, (Rational::from(lo + hi) / 2u32).to_f64()));
                }
            }
            Some(StateMargin::NoneBelow {
                margin_above: Some(b), ..
            }) => above.push((t, b.to_f64())),
            _ => {}
        }
    }
    let mut series = vec![Series {
        label: "P_crit/P (first critical thrust over the state's thrust)".into(),
        points: found,
        style: Style::Line,
        colour: 0,
    }];
    if !above.is_empty() {
        series.push(Series {
            label: "none below the search's limit: P_crit/P above this".into(),
            points: above,
            style: Style::Markers,
            colour: 6,
        });
    }
    series.push(Series {
        label: "P_crit/P = 1".into(),
        points: rows.iter().map(|r| (r.state.t.to_f64(), 1.0)).collect(),
        style: Style::Dashed,
        colour: 3,
    });
    Panel {
        title: "stability margin".into(),
        x_label: "time t [s]".into(),
        y_label: "P_crit / P".into(),
        series,
        log_y: true,
        legend: Legend::UpperLeft,
        ..Panel::default()
    }
}
