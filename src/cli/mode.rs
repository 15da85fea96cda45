//! `amdm mode`: the normalised shape of one mode (Eq. 38–40), printed or
//! exported as JSON, CSV, SVG or PNG.

use super::dimensional::DimensionalArgs;
use super::error::{Error, Result, for_flag, message};
use super::{ModelArgs, build, echo};
use amdm::certify;
use amdm::error::{AmdmError, Parameter};
use amdm::modes::{ModeShape, certified_modes, check_samples, solved_modes};
use amdm::report::dimensional::dimensional_json;
use amdm::report::files::OutputFile;
use amdm::report::mode::{mode_csv, mode_figure, mode_json, mode_summary};
use amdm::report::plot::ImageFormat;
use amdm::roots::precision_for;
use amdm::truncated::{self, SolveOptions};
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
    if export == Export::Image(ImageFormat::Png) && a.output.is_none() {
        return Err(Error::invalid("--output", "a PNG export needs --output PATH"));
    }
    let output = match &a.output {
        Some(p) => Some(OutputFile::check(p).map_err(|e| for_flag(e, "--output"))?),
        None => None,
    };
    let dims = a.dimensional.parse()?;
    if a.mode == 0 {
        return Err(Error::invalid("--mode", "modes are numbered from 1"));
    }
    if a.mode > amdm::limits::MAX_MODES {
        return Err(Error::too_large(
            "--mode",
            format!("at most mode {}", amdm::limits::MAX_MODES),
        ));
    }
    if !amdm::boundary::has_sharp_tip(&b.problem) && !amdm::boundary::plain_series_applies(&b.problem) {
        return run_general(a, &b, export, samples, dims.as_ref(), output.as_ref());
    }
    super::check_not_sharp(&a.model, &b, "the mode shape")?;
    let opts = SolveOptions {
        modes: a.mode,
        digits: a.digits,
        terms: a.terms,
        lambda1_degree: None,
        max_terms: a.max_terms,
    };
    let sol = truncated::solve(&b.problem, &b.lambda2, &opts).map_err(|e| match e {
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
    })?;
    let modes = solved_modes(&sol);
    let Some(series_mode) = modes.iter().find(|m| m.index == a.mode) else {
        return Err(Error::too_large(
            "--mode",
            format!("mode {} was not solved: only {} mode(s) found", a.mode, modes.len()),
        ));
    };
    // The eigenvalue the shape is evaluated at is the certified one (docs/method.md §5);
    // a mode the proof does not reach is refused rather than shaped.
    let cert = certify::certify(
        &b.problem,
        &b.lambda2,
        &certify::CertifyOptions {
            modes: a.mode,
            digits: a.digits,
            max_terms: certify::DEFAULT_MAX_STEP_TERMS,
            lambda1_degree: None,
        },
    )?;
    // a negative real eigenvalue is shaped like the others (at the exact λ1
    // inside its enclosure); a complex pair is refused (docs/modes.md)
    let mut negative = None;
    if let Some(sp) = &cert.spectrum {
        if sp.pairs.iter().any(|p| p.index == a.mode || p.index + 1 == a.mode) {
            return Err(Error::invalid(
                "--mode",
                format!(
                    "mode {} is one of a complex pair (flutter): its shape is complex and its enclosure not certified, so no shape is exported",
                    a.mode
                ),
            ));
        }
        negative = sp
            .negative
            .iter()
            .find(|n| n.index == a.mode)
            .map(|n| amdm::modes::negative_mode(n, cert.truncation.max_terms));
    }
    let certified = certified_modes(&cert);
    let Some(solved) = negative
        .iter()
        .chain(&certified)
        .find(|m| m.index == a.mode && m.converged)
    else {
        return Err(Error::too_large(
            "--mode",
            format!(
                "mode {} is not certified: {}",
                a.mode,
                cert.stopped
                    .clone()
                    .unwrap_or_else(|| "its enclosure is too wide".into())
            ),
        ));
    };
    let shape = ModeShape::at(
        &b.problem,
        &b.lambda2,
        &amdm::modes::lambda1_midpoint(&solved.bounds),
        a.mode,
        series_mode.terms,
        precision_for(a.digits),
    )?;
    let residuals = shape.residuals(&b.problem);
    let grid = shape.sample(samples)?;
    let input = echo(&b);
    let text = match export {
        Export::Summary => {
            let mut s = mode_summary(&input, solved, &shape, &residuals, &grid, a.digits);
            if let Some(i) = s.find('\n') {
                s.insert_str(i + 1, &input.context_lines());
            }
            if let Some(d) = &dims {
                s.push_str(&amdm::report::dimensional::dimensional_table(
                    d,
                    std::slice::from_ref(solved),
                    a.digits,
                ));
            }
            s.into_bytes()
        }
        Export::Json => {
            let d = dims
                .as_ref()
                .map(|d| dimensional_json(d, std::slice::from_ref(solved), a.digits));
            let mut v = mode_json(&b.problem, &input, solved, &shape, &residuals, a.digits, d);
            if a.samples.is_some() {
                v["samples"] = samples_json(&mode_csv(&grid, a.digits));
            }
            format!("{v}\n").into_bytes()
        }
        Export::Csv => mode_csv(&grid, a.digits).into_bytes(),
        Export::Image(format) => mode_figure(&input, solved, &shape, &grid).to_bytes(format)?,
    };
    emit(output.as_ref(), &text)
}

/// `amdm mode` for a beam with several pieces, point masses, springs or a dead
/// end load: the piecewise shape of [`amdm::modes::PiecewiseShape`].
fn run_general(
    a: &ModeArgs,
    b: &super::Built,
    export: Export,
    samples: usize,
    dims: Option<&amdm::units::PhysicalBeam>,
    output: Option<&OutputFile>,
) -> Result<()> {
    use amdm::report::mode_pieces::{piecewise_figure, piecewise_json, piecewise_summary};
    let (solved, shape) = amdm::modes::certified_piecewise_shape(&b.problem, &b.lambda2, a.mode, a.digits)?;
    let residuals = shape.residuals(&b.problem);
    let grid = shape.sample(samples)?;
    let input = echo(b);
    let text = match export {
        Export::Summary => {
            let mut s = piecewise_summary(&input, &solved, &shape, &residuals, &grid, a.digits);
            if let Some(i) = s.find('\n') {
                s.insert_str(i + 1, &input.context_lines());
            }
            if let Some(d) = dims {
                s.push_str(&amdm::report::dimensional::dimensional_table(
                    d,
                    std::slice::from_ref(&solved),
                    a.digits,
                ));
            }
            s.into_bytes()
        }
        Export::Json => {
            let d = dims.map(|d| dimensional_json(d, std::slice::from_ref(&solved), a.digits));
            let mut v = piecewise_json(&input, &solved, &shape, &residuals, a.digits, d);
            if a.samples.is_some() {
                v["samples"] = samples_json(&mode_csv(&grid, a.digits));
            }
            format!("{v}\n").into_bytes()
        }
        Export::Csv => mode_csv(&grid, a.digits).into_bytes(),
        Export::Image(format) => piecewise_figure(&input, &solved, &shape, &grid).to_bytes(format)?,
    };
    emit(output, &text)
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

/// The sampled shape in JSON: the CSV's columns and rows (the same rounding).
fn samples_json(csv: &str) -> serde_json::Value {
    let mut lines = csv.lines();
    let columns: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    serde_json::json!({"columns": columns, "rows": rows})
}
