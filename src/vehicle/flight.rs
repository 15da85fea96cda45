//! The flight profile (docs/vehicle-file.md, "Flight states"): `[[flight]]`
//! states in time order, each a thrust, the fill of every tank and the parts
//! dropped from it on; every state checked when the file is read; the linear
//! interpolation between states; and a state → its own [`VehicleFile`],
//! whose beam is solved exactly as `solve --beam` solves a file.
//!
//! A drop removes named segments and attachments at the base or the nose
//! end. The remaining beam is measured from its own base: its length is the
//! span left, and, unless `[reference]` fixes them, EI_ref and ρA_ref are
//! those of its new base, as they would be in a file of the remaining beam
//! alone (docs/vehicle-file.md, "Units and the nondimensional form").

use super::document::{FlightDoc, Lit, Scalar};
use super::lower::{Reader, fail, number, word};
use super::tank::{Parts, SettledEnd};
use super::{Reference, Thrust, Units, VehicleFile};
use crate::error::{AmdmError, Parameter, Result};
use crate::model::{LoadLaw, NamedStation, ThrustAt};
use crate::poly::{compose_affine, poly_axpby, poly_eval, poly_scale};
use rug::Rational;

/// Most states in one file.
pub const MAX_FLIGHT_STATES: usize = crate::limits::MAX_FLIGHT_STATES;

/// What is gone in a state: one flag per segment and per attachment of the
/// file (in the file's order, a station table's intervals counting one each).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Dropped {
    /// Per segment: dropped.
    pub segments: Vec<bool>,
    /// Per attachment: dropped.
    pub attachments: Vec<bool>,
}

/// One state of the flight, lowered and checked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FlightState {
    /// The state's `name` (an event such as "max-q"), if given.
    pub name: Option<String>,
    /// Time t in s.
    pub t: Rational,
    /// The thrust as the state gives it (newtons, λ2 or P l²/(E I_ref)).
    pub thrust: Thrust,
    /// Per tank of the file: its fill in [0, 1], `None` once dropped.
    pub fills: Vec<Option<Rational>>,
    /// The segments and attachments gone by this state.
    pub dropped: Dropped,
    /// The names this state drops (empty when it drops nothing).
    pub drops_here: Vec<String>,
    /// Where the state is: `flight[k]` (with its line), or the two states an
    /// interpolated one lies between.
    pub origin: String,
}

impl FlightState {
    /// `flight[k] (t = … s)`, for messages.
    pub fn label(&self) -> String {
        format!("{} (t = {} s)", self.origin, self.t)
    }
}

fn state_error(s: &FlightState, field: &str, message: impl Into<String>) -> AmdmError {
    let field = if field.is_empty() {
        String::new()
    } else {
        format!(".{field}")
    };
    AmdmError::description(format!("{}{field} (t = {} s)", s.origin, s.t), message)
}

/// The `[[flight]]` states of `file` (already lowered, tanks included), each
/// checked: time order, fills in [0, 1], propellant within the full load,
/// names that exist, a beam left after the drops, a thrust within
/// [`crate::limits::MAX_THRUST`] as λ2.
pub(super) fn lower_flight<N: Scalar>(
    rd: &Reader,
    docs: &[FlightDoc<N>],
    file: &VehicleFile,
) -> Result<Vec<FlightState>> {
    if docs.len() > MAX_FLIGHT_STATES {
        return Err(AmdmError::description_too_large(
            "flight",
            format!("more than {MAX_FLIGHT_STATES} states"),
        ));
    }
    if let (Some(d), Units::Nondimensional) = (docs.first(), file.units) {
        return Err(fail(
            rd.lit(&d.t)?.line,
            "flight[1]",
            "a flight profile needs units = \"si\" (t in s, thrust in N, frequencies in Hz)",
        ));
    }
    let mut states: Vec<FlightState> = Vec::with_capacity(docs.len());
    for (i, d) in docs.iter().enumerate() {
        let previous = states.last();
        let s = lower_state(rd, d, i + 1, previous, file)?;
        file.state(&s)?;
        states.push(s);
    }
    Ok(states)
}

fn lower_state<N: Scalar>(
    rd: &Reader,
    d: &FlightDoc<N>,
    index: usize,
    previous: Option<&FlightState>,
    file: &VehicleFile,
) -> Result<FlightState> {
    let f = |name: &str| format!("flight[{index}].{name}");
    let t_lit = rd.lit(&d.t)?;
    let line = t_lit.line;
    let t = number(&t_lit, &f("t"))?;
    if let Some(p) = previous
        && t < p.t
    {
        return Err(fail(
            line,
            &f("t"),
            format!(
                "t = {t} s comes before the state above it (t = {} s): states run in time order",
                p.t
            ),
        ));
    }
    let name = match &d.name {
        Some(n) => Some(word(&rd.lit(n)?, &f("name"))?),
        None => None,
    };
    let thrust = state_thrust(rd, d, &f, line, file)?;
    // drops, cumulative
    let mut dropped = previous.map_or_else(
        || Dropped {
            segments: vec![false; file.dry.segments.len()],
            attachments: vec![false; file.dry.attachments.len()],
        },
        |p| p.dropped.clone(),
    );
    let mut drops_here = Vec::new();
    for (k, n) in d.drop.iter().flatten().enumerate() {
        let l = rd.lit(n)?;
        let field = format!("flight[{index}].drop[{k}]");
        let what = word(&l, &field)?;
        let mut found = false;
        let mut fresh = false;
        for (names, gone) in [
            (&file.dry.segment_names, &mut dropped.segments),
            (&file.dry.attachment_names, &mut dropped.attachments),
        ] {
            for (j, nm) in names.iter().enumerate() {
                if nm.as_deref() == Some(what.as_str()) {
                    found = true;
                    fresh |= !gone[j];
                    gone[j] = true;
                }
            }
        }
        if !found {
            return Err(fail(
                l.line,
                &field,
                format!("no segment or attachment is named '{what}'"),
            ));
        }
        if !fresh {
            return Err(fail(
                l.line,
                &field,
                format!("'{what}' was dropped by an earlier state"),
            ));
        }
        drops_here.push(what);
    }
    let fills = state_fills(rd, d, index, line, previous, file, &dropped)?;
    Ok(FlightState {
        name,
        t,
        thrust,
        fills,
        dropped,
        drops_here,
        origin: format!("line {line}, flight[{index}]"),
    })
}

/// The state's thrust: `thrust` (N, SI), `lambda2` or `p_l2_over_ei`, at
/// most one; the file's `[load]` magnitude when the state gives none.
fn state_thrust<N: Scalar>(
    rd: &Reader,
    d: &FlightDoc<N>,
    f: &dyn Fn(&str) -> String,
    line: usize,
    file: &VehicleFile,
) -> Result<Thrust> {
    let given: Vec<(Thrust, Lit, &str)> = [
        (&d.thrust, "thrust"),
        (&d.lambda2, "lambda2"),
        (&d.p_l2_over_ei, "p_l2_over_ei"),
    ]
    .into_iter()
    .filter_map(|(n, k)| n.as_ref().map(|n| (n, k)))
    .map(|(n, k)| {
        let l = rd.lit(n)?;
        let v = number(&l, &f(k))?;
        let t = match k {
            "thrust" => Thrust::Newtons(v),
            "lambda2" => Thrust::Lambda2(v),
            _ => Thrust::LoadOverStiffness(v),
        };
        Ok((t, l, k))
    })
    .collect::<Result<_>>()?;
    if given.len() > 1 {
        return Err(fail(
            given[1].1.line,
            &f(given[1].2),
            format!("give one of thrust (N), lambda2, p_l2_over_ei (also {})", given[0].2),
        ));
    }
    match given.into_iter().next() {
        Some((Thrust::Newtons(p), l, k)) => {
            if file.units != Units::Si {
                return Err(fail(l.line, &f(k), "a thrust in newtons needs units = \"si\""));
            }
            Ok(Thrust::Newtons(p))
        }
        Some((t, _, _)) => Ok(t),
        None => file.thrust.clone().ok_or_else(|| {
            fail(
                line,
                &f("thrust"),
                "missing: give the state's thrust (thrust in N, lambda2 or p_l2_over_ei), or a magnitude in [load]",
            )
        }),
    }
}

/// The fill of every tank in a state: `fill` (0–1) or `propellant` (mass
/// left, ≤ the full load) by tank name; a tank not named keeps the fill of
/// the state before (full in the first state); a tank on dropped segments is
/// gone (`None`), and one only partly on them is refused.
#[allow(clippy::too_many_arguments)]
fn state_fills<N: Scalar>(
    rd: &Reader,
    d: &FlightDoc<N>,
    index: usize,
    line: usize,
    previous: Option<&FlightState>,
    file: &VehicleFile,
    dropped: &Dropped,
) -> Result<Vec<Option<Rational>>> {
    let mut fills: Vec<Option<Rational>> = match previous {
        Some(p) => p.fills.clone(),
        None => vec![Some(Rational::from(1)); file.tanks.len()],
    };
    for (key, map) in [("fill", &d.fill), ("propellant", &d.propellant)] {
        for (tank_name, n) in map.iter().flatten() {
            let l = rd.lit(n)?;
            let field = format!("flight[{index}].{key}.{tank_name}");
            let v = number(&l, &field)?;
            let Some(j) = file.tanks.iter().position(|t| t.name == *tank_name) else {
                let known: Vec<&str> = file.tanks.iter().map(|t| t.name.as_str()).collect();
                return Err(fail(
                    l.line,
                    &field,
                    format!("no tank is named '{tank_name}' (tanks: {})", known.join(", ")),
                ));
            };
            let tank = &file.tanks[j];
            let fill = if key == "fill" {
                if !(Rational::new()..=Rational::from(1)).contains(&v) {
                    return Err(fail(l.line, &field, format!("the fill {v} is not in [0, 1]")));
                }
                v
            } else {
                if v < 0 || v > tank.full_mass {
                    return Err(fail(
                        l.line,
                        &field,
                        format!(
                            "the propellant left, {v}, is not in [0, {}] (the full load)",
                            tank.full_mass
                        ),
                    ));
                }
                v / &tank.full_mass
            };
            if d.fill.as_ref().is_some_and(|m| m.contains_key(tank_name))
                && d.propellant.as_ref().is_some_and(|m| m.contains_key(tank_name))
            {
                return Err(fail(
                    l.line,
                    &field,
                    format!("give the fill of '{tank_name}' or its propellant left, not both"),
                ));
            }
            fills[j] = Some(fill);
        }
    }
    // tanks on the dropped segments go with them
    let (lo, hi) = kept_span(file, dropped).unwrap_or((Rational::new(), Rational::new()));
    for (j, tank) in file.tanks.iter().enumerate() {
        let inside = tank.from >= lo && tank.to <= hi;
        let outside = tank.to <= lo || tank.from >= hi;
        if !inside && !outside {
            return Err(fail(
                line,
                &format!("flight[{index}].drop"),
                format!(
                    "tank '{}' lies partly on the dropped segments; drop all of its segments or none",
                    tank.name
                ),
            ));
        }
        if outside {
            let named = [&d.fill, &d.propellant]
                .iter()
                .any(|m| m.as_ref().is_some_and(|m| m.contains_key(&tank.name)));
            if named {
                return Err(fail(
                    line,
                    &format!("flight[{index}].fill"),
                    format!("tank '{}' was dropped with its segments; it has no fill", tank.name),
                ));
            }
            fills[j] = None;
        }
    }
    Ok(fills)
}

/// [η0, η1]: the span of the segments left, when they are left whole.
fn kept_span(file: &VehicleFile, dropped: &Dropped) -> Option<(Rational, Rational)> {
    let segs = &file.dry.segments;
    let first = dropped.segments.iter().position(|d| !d)?;
    let last = dropped.segments.iter().rposition(|d| !d)?;
    Some((segs[first].start.clone(), segs[last].end.clone()))
}

impl VehicleFile {
    /// The flight profile's states, in time order (empty without `[[flight]]`).
    pub fn flight(&self) -> &[FlightState] {
        &self.flight
    }

    /// The file's tanks (empty without `[[tank]]`).
    pub fn tanks(&self) -> &[super::tank::Tank] {
        &self.tanks
    }

    /// The state's vehicle as a file of its own: its tanks' liquid settled
    /// (docs/vehicle-file.md, "Tanks"), its dropped parts removed, measured
    /// from its own base, with the state's thrust.
    ///
    /// # Errors
    /// A description error naming the state when the drops leave no beam or
    /// a beam in two parts, an attachment or the thrust station on a dropped
    /// part, or the beam or its thrust beyond a limit.
    pub fn state(&self, s: &FlightState) -> Result<VehicleFile> {
        let file = self.configured(&s.fills, &s.dropped, Some(s.thrust.clone()), &|field, message| {
            state_error(s, field, message)
        })?;
        let lambda2 = file.lambda2_of(&s.thrust, file.beam())?;
        if Rational::from(lambda2.abs_ref()) > crate::limits::MAX_THRUST {
            return Err(state_error(
                s,
                "thrust",
                format!(
                    "λ2 = {:.6} is above the limit of {} in magnitude (P l²/(E I_ref) = {:.6})",
                    lambda2.to_f64(),
                    crate::limits::MAX_THRUST,
                    Rational::from(&lambda2 * &file.beam().load_factor()).to_f64()
                ),
            ));
        }
        Ok(file)
    }

    /// The vehicle with the tanks at `fills` and the `dropped` parts gone;
    /// `error` makes the error of a field of the state.
    pub(super) fn configured(
        &self,
        fills: &[Option<Rational>],
        dropped: &Dropped,
        thrust: Option<Thrust>,
        error: &dyn Fn(&str, String) -> AmdmError,
    ) -> Result<VehicleFile> {
        let dry = &self.dry;
        let kept: Vec<usize> = (0..dry.segments.len()).filter(|&i| !dropped.segments[i]).collect();
        let (Some(&first), Some(&last)) = (kept.first(), kept.last()) else {
            return Err(error("drop", "no beam is left: every segment is dropped".into()));
        };
        if last - first + 1 != kept.len() {
            return Err(error(
                "drop",
                "the segments left are in two parts (a drop removes segments at the base or the nose end)".into(),
            ));
        }
        let (eta0, eta1) = (dry.segments[first].start.clone(), dry.segments[last].end.clone());
        let mut parts = Parts {
            segments: kept.iter().map(|&i| dry.segments[i].clone()).collect(),
            added: kept.iter().map(|&i| dry.added[i].clone()).collect(),
            segment_names: kept.iter().map(|&i| dry.segment_names[i].clone()).collect(),
            ..Parts::default()
        };
        for (i, a) in dry.attachments.iter().enumerate() {
            if dropped.attachments[i] {
                continue;
            }
            if a.at < eta0 || a.at > eta1 {
                let name = dry.attachment_names[i].as_deref().unwrap_or("(unnamed)");
                return Err(error(
                    "drop",
                    format!("attachment '{name}' lies on the dropped segments; drop it too"),
                ));
            }
            parts.attachments.push(a.clone());
            parts.attachment_names.push(dry.attachment_names[i].clone());
        }
        let load = self.load.clone().unwrap_or_default();
        let end = SettledEnd::of(&load);
        for (tank, fill) in self.tanks.iter().zip(fills) {
            if let Some(f) = fill
                && let Some((a, b)) = tank.liquid(f, end)
            {
                parts.add_liquid(&a, &b, &tank.mass_per_length);
            }
        }
        let mut reference = self.reference.clone();
        let mut load = self.load.clone();
        if eta0 != 0 || eta1 != 1 {
            let scaled = self.rebased(&parts, &eta0, &eta1);
            reference = scaled.1;
            parts = scaled.0;
            if let Some(LoadLaw::InertiaRelief(ThrustAt::Station(e))) = &load {
                if *e < eta0 || *e > eta1 {
                    return Err(error("drop", "the thrust acts on a dropped segment".into()));
                }
                let at = ThrustAt::station(Rational::from(e - &eta0) / Rational::from(&eta1 - &eta0))?;
                load = Some(LoadLaw::InertiaRelief(at));
            }
        }
        // the stations on what is left, measured from its new base (those on
        // a dropped part went with it)
        let span = Rational::from(&eta1 - &eta0);
        let stations = self
            .stations
            .iter()
            .filter(|s| s.at >= eta0 && s.at <= eta1)
            .map(|s| NamedStation::new(s.name.clone(), Rational::from(&s.at - &eta0) / &span))
            .collect();
        let mut file = VehicleFile {
            name: self.name.clone(),
            units: self.units,
            reference,
            left: self.left.clone(),
            right: self.right.clone(),
            load: load.clone(),
            thrust: thrust.or_else(|| self.thrust.clone()),
            segments: parts.segments.clone(),
            added: parts.added.clone(),
            attachments: parts.attachments.clone(),
            stations,
            // unchanged and without tanks: the file's own beam, digit for digit
            preset: if self.tanks.is_empty()
                && kept.len() == dry.segments.len()
                && parts.attachments.len() == dry.attachments.len()
            {
                self.preset.clone()
            } else {
                None
            },
            beam: self.beam.clone(),
            dry: parts,
            tanks: Vec::new(),
            flight: Vec::new(),
            fixed_reference: self.fixed_reference,
            // a flight state is solved for bending (`amdm flight`)
            second: super::motion::SecondOrder::unavailable("a flight state is solved for bending only"),
            motion: crate::model::Motion::Bending,
            // a file with flight states has no sprung attachments (refused
            // when it is read)
            sprung: Vec::new(),
        };
        file.beam = file
            .beam_with(load.unwrap_or_default())
            .map_err(|e| error("", super::lower::strip_argument(&e)))?;
        Ok(file)
    }

    /// `parts` on [η0, η1] measured from η0 over the new length l (η1 − η0),
    /// in the new references (the new base's EI and structural ρA, unless
    /// `[reference]` fixes them; a nondimensional file keeps its units).
    fn rebased(&self, parts: &Parts, eta0: &Rational, eta1: &Rational) -> (Parts, Reference) {
        let r = &self.reference;
        let sl = Rational::from(eta1 - eta0);
        let base = &parts.segments[0];
        let structural = poly_axpby(&Rational::from(1), &base.mass, &Rational::from(-1), &parts.added[0]);
        let si = self.units == Units::Si;
        let ei = if si && !self.fixed_reference[0] {
            Rational::from(&r.ei * &poly_eval(&base.stiffness, eta0))
        } else {
            r.ei.clone()
        };
        let rho_a = if si && !self.fixed_reference[1] {
            Rational::from(&r.rho_a * &poly_eval(&structural, eta0))
        } else {
            r.rho_a.clone()
        };
        let se = Rational::from(&r.ei / &ei);
        let sr = Rational::from(&r.rho_a / &rho_a);
        let sl3 = Rational::from(&sl * &Rational::from(sl.square_ref()));
        let map = |p: &[Rational], s: &Rational| poly_scale(&compose_affine(p, eta0, &sl), s);
        let at = |x: &Rational| Rational::from(x - eta0) / &sl;
        let mut out = parts.clone();
        for (s, a) in out.segments.iter_mut().zip(out.added.iter_mut()) {
            s.start = at(&s.start);
            s.end = at(&s.end);
            s.stiffness = map(&s.stiffness, &se);
            s.mass = map(&s.mass, &sr);
            *a = map(a, &sr);
        }
        for a in &mut out.attachments {
            a.at = at(&a.at);
            a.mass = Rational::from(&a.mass * &sr) / &sl;
            a.rotary_inertia = Rational::from(&a.rotary_inertia * &sr) / &sl3;
            a.kt = Rational::from(&a.kt * &se) * &sl3;
            a.kr = Rational::from(&a.kr * &se) * &sl;
        }
        let reference = Reference {
            length: Rational::from(&r.length * &sl),
            ei,
            rho_a,
            motion: r.motion,
        };
        (out, reference)
    }

    /// The whole mass, M̄ ρA_ref l: kg in SI (ρA_ref·l of the file otherwise).
    pub fn total_mass_dimensional(&self) -> Rational {
        self.beam.total_mass() * &self.reference.rho_a * &self.reference.length
    }

    /// The thrust P = F λ2 EI_ref/l² of `lambda2` on this vehicle: N in SI.
    pub fn thrust_force(&self, lambda2: &Rational) -> Rational {
        Rational::from(lambda2 * &self.beam.load_factor()) * self.reference.force_scale()
    }

    /// The profile on the exact grid t0 + k (t1 − t0)/K, k = 0..=K: at a
    /// state's own time that state (every state of that time, in order), in
    /// between the fills and the thrust linear in t between the two states
    /// around it, the parts of the earlier one.
    ///
    /// # Errors
    /// K = 0 or above [`crate::limits::MAX_SWEEP_STEPS`] (typed,
    /// [`Parameter::Steps`]); t1 ≤ t0, a time outside the profile, two states around a
    /// time that give their thrusts in different forms, or one that drops a
    /// tank the other holds over a time interval (give the staging as two
    /// states at one time).
    pub fn flight_between(&self, t0: &Rational, t1: &Rational, steps: usize) -> Result<Vec<FlightState>> {
        let states = &self.flight;
        let (Some(first), Some(last)) = (states.first(), states.last()) else {
            return Err(AmdmError::description("flight", "the file has no [[flight]] states"));
        };
        if steps > crate::limits::MAX_SWEEP_STEPS {
            return Err(AmdmError::limit_exceeded(
                Parameter::Steps,
                format!("at most {} steps", crate::limits::MAX_SWEEP_STEPS),
            ));
        }
        if steps == 0 {
            return Err(AmdmError::invalid(Parameter::Steps, "must be at least 1"));
        }
        if t1 <= t0 {
            return Err(AmdmError::description("flight", "interpolation needs t0 < t1"));
        }
        if *t0 < first.t || *t1 > last.t {
            return Err(AmdmError::description(
                "flight",
                format!("[{t0}, {t1}] s is not inside the profile's [{}, {}] s", first.t, last.t),
            ));
        }
        let step = Rational::from(t1 - t0) / steps as u32;
        let mut out = Vec::with_capacity(steps + 1);
        for k in 0..=steps {
            let t = Rational::from(t0 + &Rational::from(&step * k as u32));
            out.extend(self.flight_at(&t)?);
        }
        Ok(out)
    }

    /// The profile at time `t` (see [`VehicleFile::flight_between`]), checked
    /// as the states are: every state of that time (a staging event is two),
    /// or the one interpolated state.
    fn flight_at(&self, t: &Rational) -> Result<Vec<FlightState>> {
        let states = &self.flight;
        let at_t: Vec<FlightState> = states.iter().filter(|s| s.t == *t).cloned().collect();
        if !at_t.is_empty() {
            return Ok(at_t);
        }
        let i = states.iter().rposition(|s| s.t <= *t).unwrap_or(0);
        let a = &states[i];
        if i + 1 == states.len() {
            return Ok(vec![a.clone()]);
        }
        let b = &states[i + 1];
        let u = Rational::from(t - &a.t) / Rational::from(&b.t - &a.t);
        let mix = |x: &Rational, y: &Rational| Rational::from(x + &Rational::from(&u * &Rational::from(y - x)));
        let thrust = match (&a.thrust, &b.thrust) {
            (Thrust::Newtons(x), Thrust::Newtons(y)) => Thrust::Newtons(mix(x, y)),
            (Thrust::Lambda2(x), Thrust::Lambda2(y)) => Thrust::Lambda2(mix(x, y)),
            (Thrust::LoadOverStiffness(x), Thrust::LoadOverStiffness(y)) => Thrust::LoadOverStiffness(mix(x, y)),
            _ => {
                return Err(AmdmError::description(
                    format!("{} and {}", a.origin, b.origin),
                    "give the thrust of both in the same form (thrust, lambda2 or p_l2_over_ei) to interpolate between them",
                ));
            }
        };
        let mut fills = Vec::with_capacity(a.fills.len());
        for (j, (x, y)) in a.fills.iter().zip(&b.fills).enumerate() {
            fills.push(match (x, y) {
                (Some(x), Some(y)) => Some(mix(x, y)),
                (None, _) => None,
                (Some(_), None) => {
                    return Err(AmdmError::description(
                        format!("{} and {}", a.origin, b.origin),
                        format!(
                            "tank '{}' is dropped between t = {} s and {} s; give the staging as two states at one time (before and after the drop)",
                            self.tanks[j].name, a.t, b.t
                        ),
                    ));
                }
            });
        }
        let s = FlightState {
            name: None,
            t: t.clone(),
            thrust,
            fills,
            dropped: a.dropped.clone(),
            drops_here: Vec::new(),
            origin: format!("between {} and {}", a.origin, b.origin),
        };
        self.state(&s)?;
        Ok(vec![s])
    }

    /// The file's own beam: every tank full, nothing dropped.
    pub(super) fn with_tanks_full(&self) -> Result<VehicleFile> {
        let fills = vec![Some(Rational::from(1)); self.tanks.len()];
        let none = Dropped {
            segments: vec![false; self.dry.segments.len()],
            attachments: vec![false; self.dry.attachments.len()],
        };
        let mut full = self.configured(&fills, &none, None, &|field, message| {
            AmdmError::description(
                if field.is_empty() {
                    "tank".into()
                } else {
                    format!("tank.{field}")
                },
                message,
            )
        })?;
        full.dry = self.dry.clone();
        full.tanks = self.tanks.clone();
        Ok(full)
    }
}
