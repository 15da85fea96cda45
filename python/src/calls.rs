//! The calls of the Python API. Each returns the command line's JSON
//! for the same request (as text, from the same report functions) and,
//! where the engine proves bounds, those bounds exactly: MPFR's bounds are
//! dyadic rationals, given as `"p/q"` text for `fractions.Fraction`.

use crate::engine::{self, CancelToken, Stop};
use crate::errors::{argument, input, to_py, to_py_as};
use crate::inputs::{Built, ModelArgs, Vehicle};
use amdm::certify::{self, CertifyOptions};
use amdm::error::{AmdmError, Parameter};
use amdm::exact::parse_rational;
use amdm::modes::{self, ShapeError, ShapeRequest, certified_shape};
use amdm::report;
use amdm::rug::Float;
use amdm::stability::critical::{Critical, CriticalOptions, CriticalRoute, critical_thrust};
use amdm::stability::flight::{check_margin_states, close_approaches, flight_criticals, flight_points};
use amdm::stability::margin::state_margin;
use amdm::stability::sweep::{SweepOptions, sweep as sweep_grid};
use amdm::vehicle::ProblemOverrides;
use amdm::vehicle::flight::FlightState;
use pyo3::prelude::*;

/// An MPFR number as the exact rational it is.
fn exact(x: &Float) -> String {
    x.to_rational().map_or_else(|| "nan".to_string(), |r| r.to_string())
}

/// The parameter names of the Python API, for the reports' sentences.
fn names(p: Parameter) -> String {
    argument(p)
}

/// Exact bounds of one eigenvalue: (index, λ1 lower, λ1 upper, Ω or growth
/// rate lower, upper), each `"p/q"`.
type ExactBounds = (usize, String, String, String, String);

/// The SI vehicle file's `dimensional` object, as `solve --beam` adds it.
fn vehicle_dimensional(b: &Built, solved: &[amdm::modes::SolvedMode], digits: u32, v: &mut serde_json::Value) {
    if let Some(f) = b.vehicle.as_ref().filter(|f| f.units == amdm::vehicle::Units::Si) {
        v["dimensional"] = report::dimensional::vehicle_dimensional_json(
            &f.reference,
            &b.lambda2,
            &b.problem.beam.load_factor(),
            solved,
            digits,
        );
    }
}

/// `amdm solve`: the certified first `modes` eigenvalues.
#[pyfunction]
#[pyo3(signature = (beam, modes=3, digits=20, max_terms=None, model=None, left=None, right=None,
    thrust_at=None, load=None, thrust=None, thrust_pl2=None, thrust_newtons=None,
    time_limit=None, cancel=None))]
#[allow(clippy::too_many_arguments)]
pub fn solve(
    py: Python<'_>,
    beam: &Bound<'_, PyAny>,
    modes: usize,
    digits: u32,
    max_terms: Option<usize>,
    model: Option<String>,
    left: Option<String>,
    right: Option<String>,
    thrust_at: Option<String>,
    load: Option<String>,
    thrust: Option<String>,
    thrust_pl2: Option<String>,
    thrust_newtons: Option<String>,
    time_limit: Option<f64>,
    cancel: Option<PyRef<'_, CancelToken>>,
) -> PyResult<(String, Vec<ExactBounds>)> {
    let args = ModelArgs {
        model,
        left,
        right,
        thrust_at,
        load,
        thrust,
        thrust_pl2,
        thrust_newtons,
    };
    let b = args.build(beam)?;
    let stop = Stop::new(cancel.as_deref(), time_limit)?;
    let options = CertifyOptions {
        modes,
        digits,
        max_terms: max_terms.unwrap_or(certify::DEFAULT_MAX_STEP_TERMS),
        ..CertifyOptions::default()
    };
    engine::run(py, stop, move || {
        let mut cert = certify::certify(&b.problem, &b.lambda2, &options)?;
        amdm::modes::estimate_missing(&b.problem, &b.lambda2, &mut cert, modes, digits);
        if cert.modes.is_empty() {
            let why = cert
                .stopped
                .as_ref()
                .map(|s| s.message().render(&names))
                .unwrap_or_default();
            return Err(AmdmError::limit_exceeded(
                Parameter::Modes,
                format!("no eigenvalue could be certified or estimated: {why}"),
            ));
        }
        let solved = amdm::modes::certified_modes(&cert);
        let mut v = report::certificate_json(&b.input, &cert, digits, &names);
        vehicle_dimensional(&b, &solved, digits, &mut v);
        let mut bounds: Vec<ExactBounds> = cert
            .modes
            .iter()
            .map(|m| {
                let r = &m.bounds;
                (
                    m.index,
                    exact(&r.lambda1_lo),
                    exact(&r.lambda1_hi),
                    exact(&r.omega_lo),
                    exact(&r.omega_hi),
                )
            })
            .collect();
        if let Some(s) = &cert.spectrum {
            bounds.extend(s.negative.iter().map(|n| {
                (
                    n.index,
                    exact(&n.lambda1_lo),
                    exact(&n.lambda1_hi),
                    exact(&n.growth_lo),
                    exact(&n.growth_hi),
                )
            }));
        }
        Ok((v.to_string(), bounds))
    })
}

/// `amdm critical`: the first critical thrust, by the scan route.
#[pyfunction]
#[pyo3(signature = (beam, digits=20, max_thrust="100".to_string(), modes=3, max_terms=None, model=None,
    left=None, right=None, thrust_at=None, load=None, time_limit=None, cancel=None))]
#[allow(clippy::too_many_arguments)]
pub fn critical(
    py: Python<'_>,
    beam: &Bound<'_, PyAny>,
    digits: u32,
    max_thrust: String,
    modes: usize,
    max_terms: Option<usize>,
    model: Option<String>,
    left: Option<String>,
    right: Option<String>,
    thrust_at: Option<String>,
    load: Option<String>,
    time_limit: Option<f64>,
    cancel: Option<PyRef<'_, CancelToken>>,
) -> PyResult<(String, Option<(String, String)>)> {
    let args = ModelArgs {
        model,
        left,
        right,
        thrust_at,
        load,
        ..ModelArgs::default()
    };
    let b = args.build(beam)?;
    let max_thrust = parse_rational(&max_thrust, Parameter::MaxThrust).map_err(|e| to_py(&e))?;
    amdm::limits::check_thrust(&max_thrust, Parameter::MaxThrust).map_err(|e| to_py(&e))?;
    let (n, d) = amdm::limits::MIN_CRITICAL_WINDOW;
    if max_thrust > 0 && max_thrust < amdm::rug::Rational::from((n, d)) {
        return Err(input(
            "max_thrust",
            format!("the search window is below the smallest allowed, {n}/{d}"),
        ));
    }
    if digits > amdm::limits::MAX_CRITICAL_DIGITS {
        return Err(to_py(&AmdmError::limit_exceeded(
            Parameter::Digits,
            format!("at most {} digits", amdm::limits::MAX_CRITICAL_DIGITS),
        )));
    }
    let o = CriticalOptions {
        digits,
        max_thrust: max_thrust.clone(),
        modes,
        max_terms,
        route: CriticalRoute::Scan,
        prove_first: true,
    };
    let stop = Stop::new(cancel.as_deref(), time_limit)?;
    engine::run(py, stop, move || {
        let found = critical_thrust(&b.problem, &o)?;
        let v = report::critical::critical_json(&b.input, found.as_ref(), &max_thrust, digits, &names);
        let bracket = match &found {
            Some(Critical::Scan(c)) => c.bracket.as_ref().ok().map(|k| (k.lo.to_string(), k.hi.to_string())),
            _ => None,
        };
        Ok((v.to_string(), bracket))
    })
}

/// `amdm sweep`: Ω_i(λ2) on the exact grid from `thrust_from` to
/// `thrust_to` in `steps` steps.
#[pyfunction]
#[pyo3(signature = (beam, thrust_from, thrust_to, steps, modes=4, digits=10, max_terms=None, model=None,
    left=None, right=None, thrust_at=None, load=None, time_limit=None, cancel=None))]
#[allow(clippy::too_many_arguments)]
pub fn sweep(
    py: Python<'_>,
    beam: &Bound<'_, PyAny>,
    thrust_from: String,
    thrust_to: String,
    steps: usize,
    modes: usize,
    digits: u32,
    max_terms: Option<usize>,
    model: Option<String>,
    left: Option<String>,
    right: Option<String>,
    thrust_at: Option<String>,
    load: Option<String>,
    time_limit: Option<f64>,
    cancel: Option<PyRef<'_, CancelToken>>,
) -> PyResult<String> {
    let args = ModelArgs {
        model,
        left,
        right,
        thrust_at,
        load,
        ..ModelArgs::default()
    };
    let b = args.build(beam)?;
    let e = |e: AmdmError| to_py(&e);
    let o = SweepOptions {
        from: parse_rational(&thrust_from, Parameter::ThrustFrom).map_err(e)?,
        to: parse_rational(&thrust_to, Parameter::ThrustTo).map_err(e)?,
        steps,
        modes,
        digits,
        max_terms: max_terms.unwrap_or(certify::DEFAULT_MAX_STEP_TERMS),
    };
    amdm::stability::sweep::check_options(&o).map_err(e)?;
    let stop = Stop::new(cancel.as_deref(), time_limit)?;
    engine::run(py, stop, move || {
        let points = sweep_grid(&b.problem, &o, &|| {})?;
        Ok(report::sweep::sweep_json(&b.input, &o, &points).to_string())
    })
}

/// `amdm mode --export json`: the normalised shape of one mode (Eq. 38–40)
/// on `samples` points.
#[pyfunction]
#[pyo3(signature = (beam, mode=1, samples=101, digits=16, terms=None, max_terms=None, model=None,
    left=None, right=None, thrust_at=None, load=None, thrust=None, thrust_pl2=None, thrust_newtons=None,
    time_limit=None, cancel=None))]
#[allow(clippy::too_many_arguments)]
pub fn mode_shape(
    py: Python<'_>,
    beam: &Bound<'_, PyAny>,
    mode: usize,
    samples: usize,
    digits: u32,
    terms: Option<usize>,
    max_terms: Option<usize>,
    model: Option<String>,
    left: Option<String>,
    right: Option<String>,
    thrust_at: Option<String>,
    load: Option<String>,
    thrust: Option<String>,
    thrust_pl2: Option<String>,
    thrust_newtons: Option<String>,
    time_limit: Option<f64>,
    cancel: Option<PyRef<'_, CancelToken>>,
) -> PyResult<String> {
    let args = ModelArgs {
        model,
        left,
        right,
        thrust_at,
        load,
        thrust,
        thrust_pl2,
        thrust_newtons,
    };
    let b = args.build(beam)?;
    let e = |e: AmdmError| to_py(&e);
    amdm::modes::check_samples(samples).map_err(e)?;
    amdm::limits::check_shape_request(samples, digits).map_err(e)?;
    if mode == 0 {
        return Err(input("mode", "modes are numbered from 1"));
    }
    if mode > amdm::limits::MAX_MODE_NUMBER {
        return Err(to_py(&AmdmError::limit_exceeded(
            Parameter::Mode,
            format!("at most mode {}", amdm::limits::MAX_MODE_NUMBER),
        )));
    }
    if !amdm::modes::shape_is_piecewise(&b.problem) {
        amdm::truncated::check_series_reaches_end(&b.problem).map_err(e)?;
    }
    let request = ShapeRequest {
        mode,
        digits,
        terms,
        max_terms: max_terms.unwrap_or(amdm::truncated::DEFAULT_MAX_TERMS),
    };
    let stop = Stop::new(cancel.as_deref(), time_limit)?;
    engine::run(py, stop, move || {
        let shape = certified_shape(&b.problem, &b.lambda2, &request).map_err(|e| match e {
            ShapeError::Series(e) | ShapeError::Other(e) => e,
        })?;
        let grid = shape.sample(samples)?;
        // normalised at the nose, as `amdm mode --export json`
        let nose = amdm::rug::Rational::from(1);
        let distance = amdm::modes::shape_distance(&b.problem, &b.lambda2, &shape, &nose, digits);
        let v = report::mode::certified_shape_json(&b.problem, &b.input, &shape, &grid, true, digits, None, &distance);
        Ok(v.to_string())
    })
}

/// `amdm modal --json`: the modal data set of the first `modes` modes at the
/// stations (the base, the vehicle file's, `extra` as (name, value) with
/// value x in m for an SI file and η otherwise, the nose; `listed` limits
/// them), normalised as `normalise` names.
#[pyfunction]
#[pyo3(signature = (beam, modes=3, digits=10, normalise="nose".to_string(), extra=Vec::new(), listed=None,
    model=None, left=None, right=None, thrust_at=None, load=None, thrust=None, thrust_pl2=None,
    thrust_newtons=None, time_limit=None, cancel=None))]
#[allow(clippy::too_many_arguments)]
pub fn modal(
    py: Python<'_>,
    beam: &Bound<'_, PyAny>,
    modes: usize,
    digits: u32,
    normalise: String,
    extra: Vec<(String, String)>,
    listed: Option<Vec<String>>,
    model: Option<String>,
    left: Option<String>,
    right: Option<String>,
    thrust_at: Option<String>,
    load: Option<String>,
    thrust: Option<String>,
    thrust_pl2: Option<String>,
    thrust_newtons: Option<String>,
    time_limit: Option<f64>,
    cancel: Option<PyRef<'_, CancelToken>>,
) -> PyResult<String> {
    let args = ModelArgs {
        model,
        left,
        right,
        thrust_at,
        load,
        thrust,
        thrust_pl2,
        thrust_newtons,
    };
    let b = args.build(beam)?;
    let e = |e: AmdmError| to_py(&e);
    let si = b
        .vehicle
        .as_ref()
        .filter(|f| f.units == amdm::vehicle::Units::Si)
        .map(|f| f.reference.clone());
    let length = si.as_ref().map(|r| r.length.clone());
    let mut added = Vec::with_capacity(extra.len());
    for (name, value) in &extra {
        let v = parse_rational(value, Parameter::Station).map_err(e)?;
        added.push(modes::station_at(name, &v, length.as_ref()).map_err(e)?);
    }
    let file_stations = b.vehicle.as_ref().map(|f| f.stations().to_vec()).unwrap_or_default();
    let all = modes::modal_stations(&file_stations, &added).map_err(e)?;
    let norm = modes::normalisation_named(&normalise, &all).map_err(e)?;
    let stations = match &listed {
        Some(names) => {
            let names: Vec<&str> = names.iter().map(String::as_str).collect();
            modes::select_stations(&all, &names).map_err(e)?
        }
        None => all,
    };
    let options = modes::modal_certify_options(modes, digits);
    certify::check_certify_options(&options).map_err(e)?;
    let stop = Stop::new(cancel.as_deref(), time_limit)?;
    engine::run(py, stop, move || {
        let mut cert = certify::certify(&b.problem, &b.lambda2, &options)?;
        modes::estimate_missing(&b.problem, &b.lambda2, &mut cert, modes, options.digits);
        let request = modes::ModalRequest {
            stations,
            normalisation: norm.clone(),
            digits,
        };
        let set = modes::modal_data(&b.problem, &b.lambda2, &cert, &request);
        let mut v = report::certificate_json(&b.input, &cert, options.digits, &names);
        v["modal"] = report::modal::modal_json(&set, &norm, si.as_ref(), digits);
        Ok(v.to_string())
    })
}

/// `amdm flight --json`: every state of a vehicle file's flight profile
/// certified (the file's states, or with `between` = (t0, t1, steps) the
/// grid t0 + k (t1 − t0)/steps, the fills and the thrust linear in t).
#[pyfunction]
#[pyo3(signature = (vehicle, modes=4, digits=10, between=None, max_terms=None, margins=false,
    max_thrust="100".to_string(), time_limit=None, cancel=None))]
#[allow(clippy::too_many_arguments)]
pub fn flight(
    py: Python<'_>,
    vehicle: PyRef<'_, Vehicle>,
    modes: usize,
    digits: u32,
    between: Option<(String, String, usize)>,
    max_terms: Option<usize>,
    margins: bool,
    max_thrust: String,
    time_limit: Option<f64>,
    cancel: Option<PyRef<'_, CancelToken>>,
) -> PyResult<String> {
    let e = |e: AmdmError| to_py(&e);
    let file = &vehicle.file;
    if file.flight().is_empty() {
        return Err(input(
            "vehicle",
            "the vehicle file has no [[flight]] states (docs/vehicle-file.md)",
        ));
    }
    let states: Vec<FlightState> = match &between {
        Some((t0, t1, k)) => {
            let t0 = parse_rational(t0, Parameter::Beam).map_err(|_| input("between", "t0 is not an exact number"))?;
            let t1 = parse_rational(t1, Parameter::Beam).map_err(|_| input("between", "t1 is not an exact number"))?;
            file.flight_between(&t0, &t1, *k).map_err(|err| match err.parameter() {
                Some(Parameter::Steps) => to_py_as(&err, "between"),
                _ => e(err),
            })?
        }
        None => file.flight().to_vec(),
    };
    let options = SweepOptions {
        modes,
        digits,
        max_terms: max_terms.unwrap_or(certify::DEFAULT_MAX_STEP_TERMS),
        ..SweepOptions::default()
    };
    certify::check_certify_options(&CertifyOptions {
        modes,
        digits,
        max_terms: options.max_terms,
        ..CertifyOptions::default()
    })
    .map_err(e)?;
    let critical_options = if margins {
        check_margin_states(states.len()).map_err(e)?;
        let o = CriticalOptions {
            digits,
            max_thrust: parse_rational(&max_thrust, Parameter::MaxThrust).map_err(e)?,
            max_terms: Some(options.max_terms),
            // a margin per state; the proof below each bracket (docs/method.md
            // §6.8) is `critical`'s
            prove_first: false,
            ..CriticalOptions::default()
        };
        amdm::stability::critical::check_options(&o).map_err(e)?;
        Some(o)
    } else {
        None
    };
    // every state's own vehicle and problem, before any work
    let mut files = Vec::with_capacity(states.len());
    let mut problems = Vec::with_capacity(states.len());
    for s in &states {
        let v = file.state(s).map_err(e)?;
        problems.push(v.problem(&ProblemOverrides::default()).map_err(e)?);
        files.push(v);
    }
    let path = vehicle.path.clone();
    let name = file.name.clone();
    let interpolated = report::flight::states_description(
        between.as_ref().map(|(t0, t1, k)| (t0.as_str(), t1.as_str(), *k)),
        states.len(),
    );
    let stop = Stop::new(cancel.as_deref(), time_limit)?;
    engine::run(py, stop, move || {
        let points = flight_points(&problems, &options, &|| {});
        let mut rows = Vec::with_capacity(states.len());
        let mut clean = Vec::with_capacity(states.len());
        for (((s, v), (_, lambda2)), p) in states.iter().zip(&files).zip(&problems).zip(points) {
            let p = p?;
            rows.push(report::flight::flight_row(s, v, lambda2, &p, digits));
            clean.push(p);
        }
        if let Some(o) = &critical_options {
            let found = flight_criticals(&problems, o, &|| {})?;
            for ((row, c), (v, (problem, lambda2))) in rows.iter_mut().zip(found).zip(files.iter().zip(&problems)) {
                row.margin = state_margin(c?.as_ref(), v, &problem.beam, lambda2, &o.max_thrust);
            }
        }
        let same_parts = |k: usize| states[k].dropped == states[k + 1].dropped;
        let approaches = close_approaches(&clean, &same_parts);
        let (problem, lambda2) = &problems[0];
        let first = report::InputEcho::new(problem, None, lambda2, problem.model);
        let heading = report::flight::flight_heading(path.as_deref(), name.as_deref(), &interpolated, modes, &first);
        Ok(report::flight::flight_json(heading, &rows, &approaches, digits).to_string())
    })
}
