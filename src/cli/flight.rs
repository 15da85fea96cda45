//! `amdm flight`: every state of a vehicle file's flight profile certified,
//! in SI units (docs/vehicle-file.md, "Flight states").

use super::error::{Error, Result};
use super::{ModelArgs, beam, echo};
use amdm::certify::{self, CertifyOptions, Normalisation};
use amdm::error::Parameter;
use amdm::exact::parse_rational;
use amdm::model::NamedStation;
use amdm::modes::{MAX_MODAL_DIGITS, ModalRequest, ModalSet, modal_data_of_beams};
use amdm::report::flight::{
    FlightRow, flight_csv, flight_figure, flight_heading, flight_json, flight_row, flight_table, states_description,
};
use amdm::report::modal::{flight_modal_csv, modal_json, modal_table};
use amdm::stability::critical::{CriticalOptions, check_options};
use amdm::stability::flight::{check_margin_states, close_approaches, flight_criticals, flight_points};
use amdm::stability::margin::{StateMargin, state_margin};
use amdm::stability::sweep::SweepOptions;
use amdm::vehicle::Reference;
use amdm::vehicle::flight::FlightState;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;

#[derive(Args)]
pub(crate) struct FlightArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Number of modes at each state.
    #[arg(long, default_value_t = 4)]
    modes: usize,
    /// Significant digits.
    #[arg(long, default_value_t = 10)]
    digits: u32,
    /// Cap on the order of one re-expansion step (certified path).
    #[arg(long, default_value_t = certify::DEFAULT_MAX_STEP_TERMS)]
    max_terms: usize,
    /// Print one JSON object.
    #[arg(long, conflicts_with = "csv")]
    json: bool,
    /// Print CSV, one row per (state, mode).
    #[arg(long)]
    csv: bool,
    /// Also draw f_i (Hz) against t (s) to PATH (.svg or .png).
    #[arg(long)]
    plot: Option<std::path::PathBuf>,
    /// Instead of the file's states, the grid T0 + k (T1 − T0)/K (s), the
    /// fills and the thrust linear in t between the states around each time.
    #[arg(long, num_args = 2, value_names = ["T0", "T1"], allow_hyphen_values = true, requires = "steps")]
    between: Option<Vec<String>>,
    /// Number of steps K of --between.
    #[arg(long, requires = "between")]
    steps: Option<usize>,
    /// Also the modal data set of every state, as `amdm modal` gives it: the
    /// generalised and effective masses and the proved mode shapes at the
    /// state's stations, w = 1 at the nose (with --csv: that CSV alone).
    #[arg(long)]
    modal: bool,
    /// With --modal: list only these stations (comma-separated names; a
    /// station on a dropped part is left out of the states after the drop).
    #[arg(long, requires = "modal")]
    stations: Option<String>,
    /// Also the stability margin of every state: the first critical thrust
    /// of the state's beam, as `amdm critical` finds it, in N, and P_crit/P
    /// to the state's thrust (a column, CSV columns, a second plot panel).
    #[arg(long)]
    margins: bool,
    /// With --margins: search the critical thrust in 0 < λ2 ≤ B (as
    /// `critical --max-thrust`).
    #[arg(long, requires = "margins", default_value = "100", allow_hyphen_values = true)]
    max_thrust: String,
}

pub(crate) fn run(a: &FlightArgs) -> Result<()> {
    super::refuse_thrust_flags(
        &a.model,
        "flight takes each state's thrust from the file's [[flight]] states",
    )?;
    // the tanks' liquid settles at the file's thrust end: the load is the file's
    for (given, flag) in [
        (a.model.load.is_some(), "--load"),
        (a.model.thrust_at.is_some(), "--thrust-at"),
        (a.model.model != "eq17", "--model"),
    ] {
        if given {
            return Err(Error::invalid(
                flag,
                "flight solves Eq. (17) under the vehicle file's own [load] (its tanks settle at that thrust end)",
            ));
        }
    }
    let Some(path) = &a.model.beam else {
        return Err(Error::invalid(
            "--beam",
            "flight needs a vehicle file with [[flight]] states",
        ));
    };
    let (shown, file) = beam::read(path)?;
    if file.flight().is_empty() {
        return Err(Error::invalid(
            "--beam",
            format!("{shown} has no [[flight]] states (docs/vehicle-file.md)"),
        ));
    }
    let states: Vec<FlightState> = match (&a.between, a.steps) {
        (Some(t), Some(k)) => {
            let t0 = parse_rational(&t[0], Parameter::Beam).map_err(|e| super::error::for_flag(e, "--between"))?;
            let t1 = parse_rational(&t[1], Parameter::Beam).map_err(|e| super::error::for_flag(e, "--between"))?;
            file.flight_between(&t0, &t1, k).map_err(|e| match e.parameter() {
                Some(Parameter::Steps) => Error::from(e),
                _ => beam::in_file(&shown, e),
            })?
        }
        _ => file.flight().to_vec(),
    };
    let critical_options = if a.margins {
        check_margin_states(states.len())?;
        let max_thrust = parse_rational(&a.max_thrust, Parameter::MaxThrust)?;
        let o = CriticalOptions {
            digits: a.digits,
            max_thrust,
            max_terms: Some(a.max_terms),
            // a margin per state; the proof below each bracket (docs/method.md
            // §6.8) is `critical`'s
            prove_first: false,
            ..CriticalOptions::default()
        };
        check_options(&o)?;
        Some(o)
    } else {
        None
    };
    if a.modal && states.len() > MAX_MODAL_STATES {
        return Err(Error::too_large(
            "--modal",
            format!(
                "at most {MAX_MODAL_STATES} states with --modal (each a proof of its modal data, about 0.3 s), not {}",
                states.len()
            ),
        ));
    }
    let opts = CertifyOptions {
        modes: a.modes,
        digits: a.digits,
        max_terms: a.max_terms,
        ..CertifyOptions::default()
    };
    certify::check_certify_options(&opts)?;
    let plot = match &a.plot {
        Some(p) => Some(super::mode::image_target(p, "--plot")?),
        None => None,
    };
    // every state's own vehicle, through the rules of --beam, before any work
    let mut built = Vec::with_capacity(states.len());
    for s in &states {
        let v = file.state(s).map_err(|e| beam::in_file(&shown, e))?;
        built.push(beam::build_file(&a.model, shown.clone(), v, None)?);
    }
    let problems: Vec<_> = built.iter().map(|b| (b.problem.clone(), b.lambda2.clone())).collect();
    let o = SweepOptions {
        modes: a.modes,
        digits: a.digits,
        max_terms: a.max_terms,
        ..SweepOptions::default()
    };
    let bar = if std::io::stderr().is_terminal() {
        let pb = ProgressBar::new(states.len() as u64);
        if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} states, {eta} left") {
            pb.set_style(style);
        }
        pb
    } else {
        ProgressBar::hidden()
    };
    let points = flight_points(&problems, &o, &|| bar.inc(1));
    bar.finish_and_clear();
    let mut rows: Vec<FlightRow> = Vec::with_capacity(states.len());
    let mut clean = Vec::with_capacity(states.len());
    for ((s, b), p) in states.iter().zip(&built).zip(points) {
        let p = p.map_err(|e| unfinished(&shown, s, "the proof", &e))?;
        let v = b.vehicle_file().expect("a state has its vehicle");
        rows.push(flight_row(s, v, &b.lambda2, &p, a.digits));
        clean.push(p);
    }
    if let Some(o) = &critical_options {
        let margins = margins_of_states(&problems, &built, o, &shown, &states)?;
        for (row, m) in rows.iter_mut().zip(margins) {
            row.margin = m;
        }
    }
    let modal = if a.modal {
        Some(modal_of_states(a, &states, &built)?)
    } else {
        None
    };
    let same_parts = |k: usize| states[k].dropped == states[k + 1].dropped;
    let approaches = close_approaches(&clean, &same_parts);
    let name = file
        .name
        .as_deref()
        .map(amdm::vehicle::printable)
        .unwrap_or_else(|| shown.clone());
    if let Some((out, format)) = plot {
        let title = format!("{name}: bending frequencies through the flight");
        out.write(&flight_figure(&rows, &approaches, &title).to_bytes(format)?)?;
    }
    let between = match (&a.between, a.steps) {
        (Some(t), Some(k)) => Some((t[0].as_str(), t[1].as_str(), k)),
        _ => None,
    };
    let interpolated = states_description(between, states.len());
    if a.json {
        let heading = flight_heading(
            Some(&shown),
            file.name.as_deref(),
            &interpolated,
            a.modes,
            &echo(&built[0]),
        );
        let mut v = flight_json(heading, &rows, &approaches, a.digits);
        if let Some(m) = &modal {
            v["modal"] = serde_json::Value::Array(
                m.iter()
                    .map(|(s, set, reference)| {
                        let mut o = modal_json(set, &Normalisation::Nose, Some(reference), a.digits);
                        o["t_s"] = serde_json::json!(s.t.to_string());
                        o["state"] = serde_json::json!(state_title(s));
                        o
                    })
                    .collect(),
            );
        }
        outln!("{v}");
    } else if a.csv {
        match &modal {
            Some(m) => {
                let rows: Vec<_> = m
                    .iter()
                    .map(|(s, set, reference)| (s.t.to_string(), state_title(s), set, reference))
                    .collect();
                out!("{}", flight_modal_csv(&rows, a.digits));
            }
            None => out!("{}", flight_csv(&rows, a.digits)),
        }
    } else {
        let first = echo(&built[0]);
        let heading = format!(
            "amdm flight: {name} ({}): {interpolated}; {} modes, {} digits\nload: {}; ends {}–{}, model {}; each state's beam certified as solve certifies it\n",
            amdm::vehicle::printable(&shown),
            a.modes,
            a.digits,
            first.load,
            first.left,
            first.right,
            first.model
        );
        out!("{}", flight_table(&heading, &rows, &approaches, a.digits));
        for (s, set, reference) in modal.iter().flatten() {
            outln!("\nmodal data at {}:", state_title(s));
            out!("{}", modal_table(set, &Normalisation::Nose, Some(reference), a.digits));
        }
    }
    Ok(())
}

/// Every state's margin (`flight --margins`): the first critical thrust of
/// its beam and P_crit/P; a search that does not finish names its state.
fn margins_of_states(
    problems: &[(amdm::boundary::Problem, rug::Rational)],
    built: &[super::Built],
    o: &CriticalOptions,
    shown: &str,
    states: &[FlightState],
) -> Result<Vec<Option<StateMargin>>> {
    let bar = if std::io::stderr().is_terminal() {
        let pb = ProgressBar::new(problems.len() as u64);
        if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} margins, {eta} left") {
            pb.set_style(style);
        }
        pb
    } else {
        ProgressBar::hidden()
    };
    let found = flight_criticals(problems, o, &|| bar.inc(1))?;
    bar.finish_and_clear();
    found
        .into_iter()
        .zip(built.iter().zip(states))
        .map(|(c, (b, s))| {
            let c = c.map_err(|e| unfinished(shown, s, "the critical-thrust search", &e))?;
            let v = b.vehicle_file().expect("a state has its vehicle");
            Ok(state_margin(c.as_ref(), v, &b.problem.beam, &b.lambda2, &o.max_thrust))
        })
        .collect()
}

/// Most states of `flight --modal`.
const MAX_MODAL_STATES: usize = 101;

/// Every state's modal data set (`flight --modal`), with the state and its
/// references; the stations those of each state's own file (after its drops),
/// limited by `--stations`.
fn modal_of_states(
    a: &FlightArgs,
    states: &[FlightState],
    built: &[super::Built],
) -> Result<Vec<(FlightState, ModalSet, Reference)>> {
    if a.digits > MAX_MODAL_DIGITS {
        return Err(Error::too_large(
            "--digits",
            format!("at most {MAX_MODAL_DIGITS} digits with --modal"),
        ));
    }
    let mut stations = Vec::with_capacity(built.len());
    let mut references = Vec::with_capacity(built.len());
    let mut listed: Vec<&str> = a
        .stations
        .as_deref()
        .map(|l| l.split(',').map(str::trim).filter(|n| !n.is_empty()).collect())
        .unwrap_or_default();
    for b in built {
        let v = b.vehicle_file().expect("a state has its vehicle");
        let all = super::modal::stations_with(&[], v.stations(), Some(&v.reference.length))?;
        let kept: Vec<NamedStation> = match &a.stations {
            Some(_) => all.into_iter().filter(|s| listed.contains(&s.name.as_str())).collect(),
            None => all,
        };
        stations.push(kept);
        references.push(v.reference.clone());
    }
    // a name no state has is a typo, not a dropped part
    listed.retain(|n| !stations.iter().flatten().any(|s| s.name == *n));
    if let Some(n) = listed.first() {
        return Err(Error::invalid(
            "--stations",
            format!("no state has a station named '{}'", amdm::vehicle::printable(n)),
        ));
    }
    if a.stations.is_some() && stations.iter().all(Vec::is_empty) {
        return Err(Error::invalid("--stations", "no station named"));
    }
    let problems: Vec<_> = built.iter().map(|b| (b.problem.clone(), b.lambda2.clone())).collect();
    let request = ModalRequest {
        stations: Vec::new(),
        normalisation: Normalisation::Nose,
        digits: a.digits,
    };
    let sets = modal_data_of_beams(&problems, &stations, a.modes, &request);
    states
        .iter()
        .zip(sets)
        .zip(references)
        .map(|((s, set), r)| Ok((s.clone(), set?, r)))
        .collect()
}

/// A state as the modal data name it: its name and time, or where the file
/// gives it.
/// A state whose `what` (the proof, the critical-thrust search) stopped
/// short: named by the file and the state, with the engine's reason.
fn unfinished(shown: &str, s: &FlightState, what: &str, e: &amdm::error::AmdmError) -> Error {
    Error::too_large(
        format!("{shown}: {}", s.label()),
        format!(
            "{what} did not finish: {}",
            e.message().render(&super::error::flag_name)
        ),
    )
}

fn state_title(s: &FlightState) -> String {
    match &s.name {
        Some(n) => amdm::vehicle::printable(&format!("{n} (t = {} s)", s.t)),
        None => amdm::vehicle::printable(&s.label()),
    }
}
