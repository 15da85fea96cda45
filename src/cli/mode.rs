//! `amdm mode`: the normalised shape of one mode (Eq. 38–40), printed or
//! exported as JSON, CSV, SVG or PNG.

use super::dimensional::DimensionalArgs;
use super::error::{Error, Result, for_flag, message};
use super::{ModelArgs, build, echo};
use amdm::certify::{self, Normalisation};
use amdm::error::{AmdmError, Parameter};
use amdm::model::NamedStation;
use amdm::modes::{ModalRequest, modal_certify_options, modal_mode};
use amdm::modes::{ShapeError, ShapeRequest, certified_shape, check_samples, shape_distance, shape_is_piecewise};
use amdm::report::files::OutputFile;
use amdm::report::modal::mode_csv_si;
use amdm::report::mode::{
    certified_shape_figure, certified_shape_json, certified_shape_summary, mode_csv, si_shape_figure,
};
use amdm::report::plot::ImageFormat;
use amdm::truncated;
use amdm::vehicle::{Reference, Units};
use clap::Args;
use std::path::{Path, PathBuf};

#[derive(Args)]
pub(super) struct ModeArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Mode number I (1 = lowest flexible mode).
    #[arg(long)]
    mode: usize,
    /// Fixed truncation order n for the frequency and the shape (default: automatic).
    #[arg(long)]
    terms: Option<usize>,
    /// Significant digits of Ω and of the exported numbers.
    #[arg(long, default_value_t = 16)]
    digits: u32,
    /// Ceiling of the automatic search in n.
    #[arg(long, default_value_t = truncated::DEFAULT_MAX_TERMS)]
    max_terms: usize,
    /// Export format: json, csv, svg or png (default: a readable summary;
    /// with --output, the file's extension).
    #[arg(long)]
    export: Option<String>,
    /// Write the export to PATH (a regular file is replaced by a rename of a
    /// new file; a device or FIFO is written directly; links are refused).
    #[arg(long)]
    output: Option<PathBuf>,
    /// Grid points η_k = k/(K−1), k = 0 … K−1 (default 11 for the summary, 101
    /// for CSV and figures; the JSON export lists them only when given).
    #[arg(long)]
    samples: Option<usize>,
    #[command(flatten)]
    dimensional: DimensionalArgs,
}

/// Most grid points of an SI vehicle file's CSV, whose SI columns are proved
/// at every point (a station of the eigenfunction's continuation each).
const MAX_SI_SAMPLES: usize = 1001;
/// Most samples × digits of those SI columns (101 samples at 100 digits
/// take about 7 s, 1001 at 20 about 3 s).
const MAX_SI_SAMPLE_DIGITS: usize = 20_020;

#[derive(Clone, Copy, PartialEq, Eq)]
enum Export {
    Summary,
    Json,
    Csv,
    Image(ImageFormat),
}

fn parse_export(name: &str, argument: &str) -> Result<Export> {
    match name {
        "json" => Ok(Export::Json),
        "csv" => Ok(Export::Csv),
        "svg" => Ok(Export::Image(ImageFormat::Svg)),
        "png" => Ok(Export::Image(ImageFormat::Png)),
        _ => Err(Error::invalid(
            argument,
            format!("unknown export format '{name}' (json, csv, svg, png)"),
        )),
    }
}

/// The format an extension names, if it names one.
fn format_of_extension(path: &Path) -> Option<Export> {
    let ext = path.extension()?.to_str()?.to_ascii_lowercase();
    parse_export(&ext, "--output").ok()
}

fn export_of(a: &ModeArgs) -> Result<Export> {
    match (&a.export, &a.output) {
        (Some(e), p) => {
            let export = parse_export(e, "--export")?;
            // a file named .csv that holds a PNG would mislead whoever opens it
            if let Some(named) = p.as_deref().and_then(format_of_extension)
                && named != export
            {
                return Err(Error::invalid(
                    "--output",
                    format!(
                        "'{}' names another format than --export {e}; give a matching extension",
                        p.as_deref().unwrap_or(Path::new("")).display()
                    ),
                ));
            }
            Ok(export)
        }
        (None, Some(p)) => format_of_extension(p).ok_or_else(|| {
            Error::invalid(
                "--output",
                format!(
                    "cannot tell the format of '{}' from its extension; give --export json|csv|svg|png",
                    p.display()
                ),
            )
        }),
        (None, None) => Ok(Export::Summary),
    }
}

/// The image format of a figure path (.svg or .png) and the checked output,
/// before any work is done; errors name `argument`.
pub(super) fn image_target(path: &Path, argument: &str) -> Result<(OutputFile, ImageFormat)> {
    let format = match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("svg") => ImageFormat::Svg,
        Some("png") => ImageFormat::Png,
        _ => {
            return Err(Error::invalid(
                argument,
                format!("'{}' must end in .svg or .png", path.display()),
            ));
        }
    };
    let out = OutputFile::check(path).map_err(|e| for_flag(e, argument))?;
    Ok((out, format))
}

pub(super) fn run(a: &ModeArgs, digits_given: bool) -> Result<()> {
    let b = build(&a.model)?;
    let export = export_of(a)?;
    let samples = a.samples.unwrap_or(if export == Export::Summary { 11 } else { 101 });
    check_samples(samples)?;
    amdm::limits::check_shape_request(samples, a.digits)?;
    if export == Export::Image(ImageFormat::Png) && a.output.is_none() {
        return Err(Error::invalid("--output", "a PNG export needs --output PATH"));
    }
    if export == Export::Csv && si_reference(&b).is_some() {
        check_si_samples(samples, a.digits)?;
    }
    let output = match &a.output {
        Some(p) => Some(OutputFile::check(p).map_err(|e| for_flag(e, "--output"))?),
        None => None,
    };
    let dims = a.dimensional.parse()?;
    if a.mode == 0 {
        return Err(Error::invalid("--mode", "modes are numbered from 1"));
    }
    if a.mode > amdm::limits::MAX_MODE_NUMBER {
        return Err(Error::too_large(
            "--mode",
            format!("at most mode {}", amdm::limits::MAX_MODE_NUMBER),
        ));
    }
    if !shape_is_piecewise(&b.problem) {
        super::check_not_sharp(&a.model, &b, "the mode shape")?;
    }
    let request = ShapeRequest {
        mode: a.mode,
        digits: a.digits,
        terms: a.terms,
        max_terms: a.max_terms,
    };
    let shape = certified_shape(&b.problem, &b.lambda2, &request).map_err(|e| match e {
        ShapeError::Series(e) => series_error(a, digits_given, e),
        ShapeError::Other(e) => e.into(),
    })?;
    let grid = shape.sample(samples)?;
    let input = echo(&b);
    let text = match export {
        Export::Summary => {
            certified_shape_summary(&b.problem, &input, &shape, &grid, a.digits, dims.as_ref()).into_bytes()
        }
        Export::Json => {
            // normalised at the nose, as `amdm modal` (docs/method.md §5.11.1)
            let nose = rug::Rational::from(1);
            let distance = shape_distance(&b.problem, &b.lambda2, &shape, &nose, a.digits);
            let v = certified_shape_json(
                &b.problem,
                &input,
                &shape,
                &grid,
                a.samples.is_some(),
                a.digits,
                dims.as_ref(),
                &distance,
            );
            format!("{v}\n").into_bytes()
        }
        Export::Csv => match si_reference(&b) {
            Some(reference) => si_csv(&b, a, &grid, &reference)?.into_bytes(),
            None => mode_csv(&grid, a.digits).into_bytes(),
        },
        Export::Image(format) => match (si_reference(&b), &b.vehicle) {
            (Some(reference), Some(v)) => si_shape_figure(
                v.file().name.as_deref().unwrap_or("the vehicle file's beam"),
                &reference,
                v.file().stations(),
                shape.solved(),
                a.mode,
                &grid,
            )
            .to_bytes(format)?,
            _ => certified_shape_figure(&input, &shape, &grid).to_bytes(format)?,
        },
    };
    emit(output.as_ref(), &text)
}

/// The SI columns' limits, checked before any work.
fn check_si_samples(samples: usize, digits: u32) -> Result<()> {
    if samples > MAX_SI_SAMPLES {
        return Err(Error::too_large(
            "--samples",
            format!("at most {MAX_SI_SAMPLES} samples for the SI columns of an SI vehicle file's CSV"),
        ));
    }
    if samples * digits as usize > MAX_SI_SAMPLE_DIGITS {
        return Err(Error::too_large(
            "--samples",
            format!(
                "samples × digits at most {MAX_SI_SAMPLE_DIGITS} for the SI columns of an SI vehicle file's CSV (1001 × 20 takes about 3 s)"
            ),
        ));
    }
    Ok(())
}

/// The reference values of an SI vehicle file (`None` for presets and
/// nondimensional files).
fn si_reference(b: &super::Built) -> Option<Reference> {
    b.vehicle
        .as_ref()
        .map(|v| v.file())
        .filter(|f| f.units == Units::Si)
        .map(|f| f.reference.clone())
}

/// The CSV of an SI vehicle file: the series columns and, at every grid
/// point, the proved enclosures of the true eigenfunction in SI, w = 1 at
/// the nose (as `amdm modal`'s default; docs/method.md §5.11).
fn si_csv(b: &super::Built, a: &ModeArgs, grid: &[amdm::modes::Sample], reference: &Reference) -> Result<String> {
    let opts = modal_certify_options(a.mode, a.digits);
    certify::check_certify_options(&opts)?;
    let cert = certify::certify(&b.problem, &b.lambda2, &opts)?;
    let request = ModalRequest {
        stations: grid.iter().map(|s| NamedStation::new("", s.eta.clone())).collect(),
        normalisation: Normalisation::Nose,
        digits: a.digits,
    };
    let set = modal_mode(&b.problem, &b.lambda2, &cert, a.mode, &request);
    match set.as_ref().map(|s| &s.modes[0].data) {
        Some(Ok(data)) => Ok(mode_csv_si(grid, data, reference, a.digits)),
        Some(Err(why)) => Err(Error::invalid(
            "--mode",
            format!(
                "mode {}: the SI columns are proved enclosures of the eigenfunction, and its proof stopped: {why}",
                a.mode
            ),
        )),
        None => Err(Error::invalid(
            "--mode",
            format!(
                "mode {}: its eigenvalue was not certified, so the SI columns (proved enclosures) cannot be given",
                a.mode
            ),
        )),
    }
}

/// An error of the plain series that chose the shape's order, said of the
/// mode asked for.
fn series_error(a: &ModeArgs, digits_given: bool, e: AmdmError) -> Error {
    match e {
        // The solver names --modes (or --terms, when a fixed order has too
        // few roots); here the request was for mode --mode.
        _ if matches!(e, AmdmError::RootsNotFound { .. }) || e.parameter() == Some(Parameter::Modes) => {
            Error::too_large(
                "--mode",
                format!("mode {} could not be solved: {}", a.mode, message(&e)),
            )
        }
        // the order the digits need grows as the taper nears the sharp tip;
        // name --digits only when the user gave it
        AmdmError::OrderOutOfReach { .. } => {
            let named = if digits_given {
                "--digits"
            } else {
                super::taper_argument(&a.model)
            };
            Error::too_large(
                named,
                format!("the mode shape uses the plain AMDM series about η = 0: {}", message(&e)),
            )
        }
        other => other.into(),
    }
}

/// Write the export to its file, or print it (a PNG without --output is
/// refused before the work, so printed bytes are text).
fn emit(output: Option<&OutputFile>, bytes: &[u8]) -> Result<()> {
    match output {
        Some(out) => Ok(out.write(bytes)?),
        None => {
            out!("{}", String::from_utf8_lossy(bytes));
            Ok(())
        }
    }
}
