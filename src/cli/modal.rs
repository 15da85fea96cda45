//! `amdm modal`: the modal data set of the first modes (proved shapes at the
//! stations, generalised masses, effective masses), as a table, JSON or CSV.

use super::error::{Error, Result};
use super::{ModelArgs, build, echo};
use amdm::certify::{self, EigenfunctionStop, Normalisation};
use amdm::error::Parameter;
use amdm::exact::parse_rational;
use amdm::model::NamedStation;
use amdm::modes::{
    MAX_EXTRA_STATIONS, MAX_MODAL_DIGITS, ModalRequest, ModalStop, estimate_missing, modal_certify_options, modal_data,
    modal_stations, normalisation_named, select_stations, station_at,
};
use amdm::report;
use amdm::report::modal::{modal_csv, modal_json, modal_table};
use amdm::vehicle::{Units, printable};
use clap::Args;
use rug::Rational;

#[derive(Args)]
pub(super) struct ModalArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Number of modes.
    #[arg(long, default_value_t = 3)]
    modes: usize,
    /// Significant digits of each printed value (the eigenvalues are proved
    /// to 4 more).
    #[arg(long, default_value_t = 10)]
    digits: u32,
    /// Normalisation: nose (w = 1 at η = 1, default), base, station:NAME, or
    /// mass (generalised mass 1).
    #[arg(long, default_value = "nose")]
    normalise: String,
    /// A station NAME=VALUE (η; x in metres for an SI vehicle file); may be
    /// repeated. The vehicle file's [[station]] tables and named attachments,
    /// the base and the nose are stations already.
    #[arg(long)]
    station: Vec<String>,
    /// List only these stations (comma-separated names).
    #[arg(long)]
    stations: Option<String>,
    /// Print one JSON object.
    #[arg(long, conflicts_with = "csv")]
    json: bool,
    /// Print CSV, one row per mode and station.
    #[arg(long)]
    csv: bool,
}

/// A `--station NAME=VALUE` entry (η; x in metres for an SI file).
fn parse_station(text: &str, length: Option<&Rational>) -> Result<NamedStation> {
    let (name, value) = text
        .split_once('=')
        .ok_or_else(|| Error::invalid("--station", format!("'{}' should be NAME=VALUE", printable(text))))?;
    if name.trim().is_empty() {
        return Err(Error::invalid("--station", "a station needs a name before '='"));
    }
    let v = parse_rational(value.trim(), Parameter::Beam).map_err(|_| {
        Error::invalid(
            "--station",
            format!(
                "'{}' is not an exact number (forms like 1/4, 0.25)",
                printable(value.trim())
            ),
        )
    })?;
    Ok(station_at(name, &v, length)?)
}

/// The stations of the file and of the `--station` entries `flags`, between
/// the base and the nose (the library's rules: [`modal_stations`]).
pub(super) fn stations_with(
    flags: &[String],
    file: &[NamedStation],
    length: Option<&Rational>,
) -> Result<Vec<NamedStation>> {
    if flags.len() > MAX_EXTRA_STATIONS {
        return Err(Error::too_large(
            "--station",
            format!("at most {MAX_EXTRA_STATIONS} stations"),
        ));
    }
    let extra = flags
        .iter()
        .map(|f| parse_station(f, length))
        .collect::<Result<Vec<_>>>()?;
    Ok(modal_stations(file, &extra)?)
}

/// `--stations A,B`: those of `stations`, or all of them.
pub(super) fn select(stations: Vec<NamedStation>, list: Option<&str>) -> Result<Vec<NamedStation>> {
    match list {
        None => Ok(stations),
        Some(l) => Ok(select_stations(&stations, &l.split(',').collect::<Vec<_>>())?),
    }
}

pub(super) fn run(a: &ModalArgs) -> Result<()> {
    let b = build(&a.model)?;
    let si = b
        .vehicle
        .as_ref()
        .map(|v| v.file())
        .filter(|f| f.units == Units::Si)
        .map(|f| f.reference.clone());
    let file_stations = b
        .vehicle
        .as_ref()
        .map(|v| v.file().stations().to_vec())
        .unwrap_or_default();
    let all = stations_with(&a.station, &file_stations, si.as_ref().map(|r| &r.length))?;
    let norm = normalisation_named(&a.normalise, &all)?;
    let stations = select(all, a.stations.as_deref())?;
    b.problem.beam.refuse_sprung("modal data sets")?;
    let opts = modal_certify_options(a.modes, a.digits);
    certify::check_certify_options(&opts).map_err(|e| {
        if a.digits > MAX_MODAL_DIGITS {
            Error::too_large("--digits", format!("at most {MAX_MODAL_DIGITS} digits"))
        } else {
            e.into()
        }
    })?;
    let mut cert = certify::certify(&b.problem, &b.lambda2, &opts)?;
    estimate_missing(&b.problem, &b.lambda2, &mut cert, a.modes, opts.digits);
    let request = ModalRequest {
        stations,
        normalisation: norm.clone(),
        digits: a.digits,
    };
    let set = modal_data(&b.problem, &b.lambda2, &cert, &request);
    if let Normalisation::Station(_) = &norm {
        for m in &set.modes {
            if let Err(ModalStop::Proof(EigenfunctionStop::NormaliserNotProvedNonzero { .. })) = &m.data {
                return Err(Error::invalid(
                    "--normalise",
                    format!(
                        "mode {}: w at {} was not proved nonzero (a node of the mode there?); choose another station",
                        m.index,
                        printable(a.normalise.trim_start_matches("station:"))
                    ),
                ));
            }
        }
    }
    let input = echo(&b);
    if a.json {
        let mut v = report::certificate_json(&input, &cert, opts.digits, &super::error::flag_name);
        v["modal"] = modal_json(&set, &norm, si.as_ref(), a.digits);
        outln!("{v}");
    } else if a.csv {
        out!("{}", modal_csv(&set, si.as_ref(), a.digits));
    } else {
        let table = report::certificate_table(&input, &cert, opts.digits, &super::error::flag_name);
        // the same header as solve's, named for this command
        out!("{}", table.replacen("amdm solve:", "amdm modal:", 1));
        out!("{}", modal_table(&set, &norm, si.as_ref(), a.digits));
    }
    Ok(())
}
