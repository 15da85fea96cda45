//! The modal data set of a certified solve: for each certified mode, the
//! proved enclosures of its normalised eigenfunction at the named stations,
//! its generalised mass and participations ([`crate::certify::enclose_eigenfunction`],
//! docs/method.md §5.11), and what is known of its left eigenvector.

use crate::boundary::Problem;
use crate::certify::{
    Certificate, CertifiedMode, CertifyOptions, DEFAULT_MAX_STEP_TERMS, EigenfunctionEnclosure, EigenfunctionRequest,
    EigenfunctionStop, Normalisation, enclose_eigenfunction, real_by_theorem,
};
use crate::error::{AmdmError, Parameter, Result};
use crate::model::{NamedStation, ThrustModel};
use crate::roots::RootBounds;
use crate::vehicle::printable;
#[cfg(feature = "parallel")]
use rayon::prelude::*;
use rug::Rational;

/// What the modal data set is asked for.
#[derive(Clone, Debug)]
pub struct ModalRequest {
    /// The stations listed, in the order given.
    pub stations: Vec<NamedStation>,
    /// The normalisation of the shapes.
    pub normalisation: Normalisation,
    /// Significant digits the values are wanted to (the precision and the
    /// disc of the eigenfunction's models follow from it).
    pub digits: u32,
}

/// Why a mode has no proved modal data.
#[derive(Clone, Debug, PartialEq)]
pub enum ModalStop {
    /// The eigenvalue itself is not certified (a complex pair, an estimate):
    /// there is nothing to enclose the eigenfunction of.
    EigenvalueNotCertified,
    /// The eigenvalue is certified, but the proof of its eigenfunction stopped.
    Proof(EigenfunctionStop),
}

impl std::fmt::Display for ModalStop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModalStop::EigenvalueNotCertified => write!(f, "the eigenvalue is not certified"),
            ModalStop::Proof(s) => s.fmt(f),
        }
    }
}

/// The left (adjoint) eigenvectors, as far as they are known.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LeftEigenvectors {
    /// The problem is self-adjoint ([`crate::certify::real_by_theorem`]): ψ_i = φ_i,
    /// and the generalised masses are the bi-orthogonal ones.
    EqualToRight,
    /// Under a thrust the problem is not self-adjoint: each mode's ψ_i is
    /// enclosed from the adjoint problem (`EigenfunctionEnclosure::left`).
    Enclosed,
    /// The paper's Eq. (18) form has no adjoint formed: not computed.
    NotComputed,
    /// Under a thrust, but not asked for ([`modal_mode`] of the right
    /// eigenfunction alone).
    NotAsked,
}

/// One mode of the modal data set.
#[derive(Clone, Debug)]
pub struct ModalMode {
    /// Its number in the spectrum.
    pub index: usize,
    /// The enclosures of λ1 and Ω.
    pub bounds: RootBounds,
    /// The proved modal data, or why there are none.
    pub data: std::result::Result<EigenfunctionEnclosure, ModalStop>,
}

/// The modal data set of the first modes.
#[derive(Clone, Debug)]
pub struct ModalSet {
    /// Each mode asked for, in order.
    pub modes: Vec<ModalMode>,
    /// The stations, as asked.
    pub stations: Vec<NamedStation>,
    /// What is known of the left eigenvectors.
    pub left: LeftEigenvectors,
}

/// Digits the eigenvalue is certified to beyond those the modal data are
/// asked for, so that its enclosure is narrow beside them.
pub const EIGENVALUE_GUARD_DIGITS: u32 = 4;

/// Most digits a modal data set is asked for.
pub const MAX_MODAL_DIGITS: u32 = crate::limits::MAX_CERTIFIED_DIGITS - EIGENVALUE_GUARD_DIGITS;

/// The options of the certificate under a modal data set of `modes` modes
/// to `digits` digits: the eigenvalues [`EIGENVALUE_GUARD_DIGITS`] further.
///
/// ```
/// let o = amdm::modes::modal_certify_options(3, 10);
/// assert_eq!((o.modes, o.digits), (3, 14));
/// ```
pub fn modal_certify_options(modes: usize, digits: u32) -> CertifyOptions {
    CertifyOptions {
        modes,
        digits: digits + EIGENVALUE_GUARD_DIGITS,
        ..CertifyOptions::default()
    }
}

/// Most stations a caller adds to those of the vehicle file.
pub const MAX_EXTRA_STATIONS: usize = crate::limits::MAX_VEHICLE_ATTACHMENTS;

/// The station `name` at `value`: x in metres when `length` (an SI file's l)
/// is given, η otherwise.
///
/// # Errors
///
/// [`AmdmError::Invalid`] naming [`Parameter::Station`] for an empty name or
/// a position outside the beam.
///
/// ```
/// use amdm::modes::station_at;
/// use rug::Rational;
/// let s = station_at("IMU", &Rational::from(24), Some(&Rational::from(30))).unwrap();
/// assert_eq!(s.at, Rational::from((4, 5)));
/// assert!(station_at("IMU", &Rational::from(31), Some(&Rational::from(30))).is_err());
/// ```
pub fn station_at(name: &str, value: &Rational, length: Option<&Rational>) -> Result<NamedStation> {
    let name = name.trim();
    if name.is_empty() {
        return Err(AmdmError::invalid(Parameter::Station, "a station needs a name"));
    }
    let at = match length {
        Some(l) => Rational::from(value / l),
        None => value.clone(),
    };
    if !(Rational::new()..=Rational::from(1)).contains(&at) {
        let range = length.map_or("η in [0, 1]".to_string(), |l| format!("x in [0, {l}] m"));
        return Err(AmdmError::invalid(
            Parameter::Station,
            format!("station '{}' lies outside the beam ({range})", printable(name)),
        ));
    }
    Ok(NamedStation::new(name, at))
}

/// The stations of a modal data set: the base (η = 0), the vehicle file's
/// (`file`: `[[station]]` tables and named attachments), a caller's `extra`
/// ones, and the nose (η = 1), in that order. A station named `base` or
/// `nose` replaces the default one.
///
/// # Errors
///
/// [`AmdmError::Invalid`] naming [`Parameter::Station`] when a name is given
/// twice; [`AmdmError::LimitExceeded`] beyond [`MAX_EXTRA_STATIONS`] extra
/// stations.
///
/// ```
/// use amdm::model::NamedStation;
/// use amdm::modes::modal_stations;
/// use rug::Rational;
/// let s = modal_stations(&[], &[NamedStation::new("gyro", Rational::from((1, 2)))]).unwrap();
/// let names: Vec<&str> = s.iter().map(|s| s.name.as_str()).collect();
/// assert_eq!(names, ["base", "gyro", "nose"]);
/// ```
pub fn modal_stations(file: &[NamedStation], extra: &[NamedStation]) -> Result<Vec<NamedStation>> {
    if extra.len() > MAX_EXTRA_STATIONS {
        return Err(AmdmError::limit_exceeded(
            Parameter::Station,
            format!("at most {MAX_EXTRA_STATIONS} stations"),
        ));
    }
    let mut all = vec![NamedStation::new("base", Rational::new())];
    all.extend(file.iter().cloned());
    all.extend(extra.iter().cloned());
    all.push(NamedStation::new("nose", Rational::from(1)));
    for (k, s) in all.iter().enumerate() {
        if all[..k].iter().any(|o| o.name == s.name) && k + 1 != all.len() && s.name != "base" {
            return Err(AmdmError::invalid(
                Parameter::Station,
                format!("the station name '{}' is given twice", printable(&s.name)),
            ));
        }
    }
    // a file's or a caller's station named base or nose replaces the default one
    let mut unique: Vec<NamedStation> = Vec::new();
    for s in all.into_iter().rev() {
        if !unique.iter().any(|u| u.name == s.name) {
            unique.push(s);
        }
    }
    unique.reverse();
    Ok(unique)
}

fn known(stations: &[NamedStation]) -> String {
    stations
        .iter()
        .map(|s| printable(&s.name))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The stations of `all` named in `names`, in the order named.
///
/// # Errors
///
/// [`AmdmError::Invalid`] naming [`Parameter::Stations`] for an unknown name
/// (the message lists the known ones) or an empty list.
pub fn select_stations(all: &[NamedStation], names: &[&str]) -> Result<Vec<NamedStation>> {
    let mut out = Vec::new();
    for name in names.iter().map(|n| n.trim()).filter(|n| !n.is_empty()) {
        match all.iter().find(|s| s.name == name) {
            Some(s) => out.push(s.clone()),
            None => {
                return Err(AmdmError::invalid(
                    Parameter::Stations,
                    format!("unknown station '{}' (known: {})", printable(name), known(all)),
                ));
            }
        }
    }
    if out.is_empty() {
        return Err(AmdmError::invalid(Parameter::Stations, "no station named"));
    }
    Ok(out)
}

/// The normalisation `text` names: `nose` (w = 1 at η = 1), `base`, `mass`
/// (generalised mass 1) or `station:NAME` (w = 1 at that station of
/// `stations`).
///
/// # Errors
///
/// [`AmdmError::Invalid`] naming [`Parameter::Normalisation`] for another
/// text or an unknown station.
///
/// ```
/// use amdm::certify::Normalisation;
/// use amdm::modes::{modal_stations, normalisation_named};
/// let s = modal_stations(&[], &[]).unwrap();
/// assert_eq!(normalisation_named("station:base", &s).unwrap(), Normalisation::Station(rug::Rational::new()));
/// assert!(normalisation_named("wobble", &s).is_err());
/// ```
pub fn normalisation_named(text: &str, stations: &[NamedStation]) -> Result<Normalisation> {
    match text {
        "nose" => Ok(Normalisation::Nose),
        "base" => Ok(Normalisation::Base),
        "mass" => Ok(Normalisation::Mass),
        _ => match text.strip_prefix("station:") {
            Some(name) => stations
                .iter()
                .find(|s| s.name == name)
                .map(|s| Normalisation::Station(s.at.clone()))
                .ok_or_else(|| {
                    AmdmError::invalid(
                        Parameter::Normalisation,
                        format!("unknown station '{}' (known: {})", printable(name), known(stations)),
                    )
                }),
            None => Err(AmdmError::invalid(
                Parameter::Normalisation,
                format!(
                    "unknown normalisation '{}' (nose, base, station:NAME, mass)",
                    printable(text)
                ),
            )),
        },
    }
}

/// Bits the eigenfunction's values are wanted to: `digits` decimal digits
/// and 24 bits to spare for the conditioning of the normalisation.
fn wanted_bits(digits: u32) -> u32 {
    digits * 3322 / 1000 + 24
}

/// The λ1 interval the eigenfunction's models are built on: the certified
/// enclosure, widened about its midpoint to a relative half-width of
/// 2^-`bits` where it is narrower (any interval holding the eigenvalue will
/// do, docs/method.md §5.11; a narrower one only costs precision).
fn model_interval(bounds: &RootBounds, bits: u32) -> Option<(Rational, Rational)> {
    let lo = bounds.lambda1_lo.to_rational()?;
    let hi = bounds.lambda1_hi.to_rational()?;
    let centre = Rational::from(&lo + &hi) / 2u32;
    let half = Rational::from(centre.abs_ref()) >> bits;
    let (lo2, hi2) = (Rational::from(&centre - &half), Rational::from(&centre + &half));
    Some((lo.min(lo2), hi.max(hi2)))
}

/// One mode's modal data.
fn mode_data(
    problem: &Problem,
    lambda2: &Rational,
    m: &CertifiedMode,
    etas: &[Rational],
    request: &ModalRequest,
    left: LeftEigenvectors,
) -> ModalMode {
    let bits = wanted_bits(request.digits);
    let data = match (m.certified, model_interval(&m.bounds, bits)) {
        (true, Some((lo, hi))) => {
            let r = EigenfunctionRequest {
                stations: etas.to_vec(),
                normalisation: request.normalisation.clone(),
                precision: bits + 64,
                max_terms: DEFAULT_MAX_STEP_TERMS,
                left: left == LeftEigenvectors::Enclosed,
            };
            enclose_eigenfunction(problem, lambda2, [&lo, &hi], &r).map_err(ModalStop::Proof)
        }
        _ => Err(ModalStop::EigenvalueNotCertified),
    };
    ModalMode {
        index: m.index,
        bounds: m.bounds.clone(),
        data,
    }
}

/// The modal data set of the certified modes of `cert` (the solve of `problem`
/// at λ2 = `lambda2`), each mode asked for up to `cert.requested`.
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::certify::{CertifyOptions, Normalisation, certify};
/// use amdm::model::{Beam, NamedStation, Taper, ThrustModel};
/// use amdm::modes::{ModalRequest, modal_data};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// let o = CertifyOptions { modes: 2, digits: 12, ..CertifyOptions::default() };
/// let cert = certify(&p, &Rational::new(), &o).unwrap();
/// let request = ModalRequest {
///     stations: vec![NamedStation::new("base", Rational::new())],
///     normalisation: Normalisation::Nose,
///     digits: 10,
/// };
/// let set = modal_data(&p, &Rational::new(), &cert, &request);
/// let mode2 = set.modes[1].data.as_ref().unwrap();
/// // the second mode is antisymmetric: w(0) = −w(1) = −1
/// assert!(mode2.stations[0].values[0].contains(&Rational::from(-1)));
/// ```
pub fn modal_data(problem: &Problem, lambda2: &Rational, cert: &Certificate, request: &ModalRequest) -> ModalSet {
    modal_data_of(problem, lambda2, cert, request, true, |m| m.index <= cert.requested)
}

/// The modal data of mode `index` alone (numbered as in `cert`), or `None`
/// when `cert` has no such mode; the set's other fields as [`modal_data`]'s,
/// except that the left eigenvector is not enclosed (it costs a second
/// continuation under thrust): [`LeftEigenvectors::NotAsked`] where
/// [`modal_data`] would give [`LeftEigenvectors::Enclosed`].
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::certify::{CertifyOptions, Normalisation, certify};
/// use amdm::model::{Beam, NamedStation, Taper, ThrustModel};
/// use amdm::modes::{ModalRequest, modal_mode};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// let o = CertifyOptions { modes: 2, digits: 12, ..CertifyOptions::default() };
/// let cert = certify(&p, &Rational::new(), &o).unwrap();
/// let request = ModalRequest {
///     stations: vec![NamedStation::new("middle", Rational::from((1, 2)))],
///     normalisation: Normalisation::Nose,
///     digits: 10,
/// };
/// let set = modal_mode(&p, &Rational::new(), &cert, 2, &request).unwrap();
/// // the second mode is antisymmetric: w(1/2) = 0
/// let w = &set.modes[0].data.as_ref().unwrap().stations[0].values[0];
/// assert!(w.contains(&Rational::new()));
/// ```
pub fn modal_mode(
    problem: &Problem,
    lambda2: &Rational,
    cert: &Certificate,
    index: usize,
    request: &ModalRequest,
) -> Option<ModalSet> {
    let set = modal_data_of(problem, lambda2, cert, request, false, |m| m.index == index);
    (!set.modes.is_empty()).then_some(set)
}

/// The modal data set of `modes` modes of each of several beams (the states
/// of a flight profile): each certified as `solve` certifies it at
/// `request.digits` + 4 digits, then [`modal_data`] at its own stations
/// (`stations[k]` for `problems[k]`, the request's list ignored). One result
/// per beam, in order; the beams are taken one after another (the modes of
/// each in parallel).
///
/// # Errors
///
/// Those of [`crate::certify::certify`] for a beam, in its place.
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::certify::Normalisation;
/// use amdm::model::{Beam, NamedStation, Taper, ThrustModel};
/// use amdm::modes::{ModalRequest, modal_data_of_beams};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// let request = ModalRequest { stations: Vec::new(), normalisation: Normalisation::Nose, digits: 8 };
/// let stations = vec![vec![NamedStation::new("base", Rational::new())]];
/// let sets = modal_data_of_beams(&[(p, Rational::new())], &stations, 1, &request);
/// let w0 = &sets[0].as_ref().unwrap().modes[0].data.as_ref().unwrap().stations[0].values[0];
/// // the first free–free mode is symmetric: w(0) = w(1) = 1
/// assert!(w0.contains(&Rational::from(1)));
/// ```
pub fn modal_data_of_beams(
    problems: &[(Problem, Rational)],
    stations: &[Vec<NamedStation>],
    modes: usize,
    request: &ModalRequest,
) -> Vec<Result<ModalSet>> {
    problems
        .iter()
        .zip(stations)
        .map(|((problem, lambda2), at)| {
            problem.beam.refuse_sprung("modal data sets")?;
            let o = modal_certify_options(modes, request.digits);
            let cert = crate::certify::certify(problem, lambda2, &o)?;
            let r = ModalRequest {
                stations: at.clone(),
                ..request.clone()
            };
            Ok(modal_data(problem, lambda2, &cert, &r))
        })
        .collect()
}

/// [`modal_data`] of the modes of `cert` that `wanted` picks.
fn modal_data_of(
    problem: &Problem,
    lambda2: &Rational,
    cert: &Certificate,
    request: &ModalRequest,
    with_left: bool,
    wanted: impl Fn(&CertifiedMode) -> bool,
) -> ModalSet {
    let mut etas: Vec<Rational> = request.stations.iter().map(|s| s.at.clone()).collect();
    etas.sort();
    etas.dedup();
    let left = if real_by_theorem(problem, lambda2) {
        LeftEigenvectors::EqualToRight
    } else if problem.model == ThrustModel::Eq17 && with_left {
        LeftEigenvectors::Enclosed
    } else if problem.model == ThrustModel::Eq17 {
        LeftEigenvectors::NotAsked
    } else {
        LeftEigenvectors::NotComputed
    };
    let wanted: Vec<&CertifiedMode> = cert.modes.iter().filter(|m| wanted(m)).collect();
    // the modes are independent: one per thread
    #[cfg(feature = "parallel")]
    let modes = wanted
        .par_iter()
        .map(|m| mode_data(problem, lambda2, m, &etas, request, left))
        .collect();
    #[cfg(not(feature = "parallel"))]
    let modes = wanted
        .iter()
        .map(|m| mode_data(problem, lambda2, m, &etas, request, left))
        .collect();
    ModalSet {
        modes,
        stations: request.stations.clone(),
        left,
    }
}
