//! `amdm mode`: the normalised shape of one mode (Eq. 38–40), printed or
//! exported as JSON, CSV, SVG or PNG.

use super::dimensional::DimensionalArgs;
use super::{ModelArgs, build, echo};
use amdm::certify::{self, SolveOptions, precision_for};
use amdm::error::{AmdmError, Result};
use amdm::modes::{ModeShape, certified_modes, check_samples, solved_modes};
use amdm::report::dimensional::dimensional_json;
use amdm::report::files::write_atomic;
use amdm::report::mode::{mode_csv, mode_figure, mode_json, mode_summary};
use amdm::report::plot::ImageFormat;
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
    #[arg(long, default_value_t = certify::DEFAULT_MAX_TERMS)]
    max_terms: usize,
    /// Export format: json, csv, svg or png (default: a readable summary;
    /// with --output, the file's extension).
    #[arg(long)]
    export: Option<String>,
    /// Write the export to PATH (through a temporary file and a rename).
    #[arg(long)]
    output: Option<PathBuf>,
    /// Grid points η_k = k/(K−1), k = 0 … K−1 (default 11 for the summary, 101 otherwise).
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
        _ => Err(AmdmError::invalid(
            argument,
            format!("unknown export format '{name}' (json, csv, svg, png)"),
        )),
    }
}

fn export_of(a: &ModeArgs) -> Result<Export> {
    match (&a.export, &a.output) {
        (Some(e), _) => parse_export(e, "--export"),
        (None, Some(p)) => {
            let ext = p.extension().and_then(|e| e.to_str()).unwrap_or("");
            parse_export(ext, "--output").map_err(|_| {
                AmdmError::invalid(
                    "--output",
                    format!(
                        "cannot tell the format of '{}' from its extension; give --export json|csv|svg|png",
                        p.display()
                    ),
                )
            })
        }
        (None, None) => Ok(Export::Summary),
    }
}

/// Refuse an output path that cannot be written before any work is done.
/// The image format of a figure path (.svg or .png) after checking that the
/// path can be written; errors name `argument`.
pub(super) fn image_target(path: &Path, argument: &str) -> Result<ImageFormat> {
    let format = match path.extension().and_then(|e| e.to_str()) {
        Some("svg") => ImageFormat::Svg,
        Some("png") => ImageFormat::Png,
        _ => {
            return Err(AmdmError::invalid(
                argument,
                format!("'{}' must end in .svg or .png", path.display()),
            ));
        }
    };
    check_output(path).map_err(|e| AmdmError::invalid(argument, e.to_string()))?;
    Ok(format)
}

pub(super) fn check_output(path: &Path) -> Result<()> {
    if path.is_dir() {
        return Err(AmdmError::invalid(
            "--output",
            format!("'{}' is a directory", path.display()),
        ));
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    if !parent.is_dir() {
        return Err(AmdmError::invalid(
            "--output",
            format!(
                "cannot write '{}': directory '{}' does not exist",
                path.display(),
                parent.display()
            ),
        ));
    }
    let probe = parent.join(format!(".amdm-probe-{}", std::process::id()));
    std::fs::write(&probe, b"")
        .map_err(|e| AmdmError::invalid("--output", format!("cannot write '{}': {e}", path.display())))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

pub(super) fn run(a: &ModeArgs) -> Result<()> {
    let b = build(&a.model)?;
    let export = export_of(a)?;
    let samples = a.samples.unwrap_or(if export == Export::Summary { 11 } else { 101 });
    check_samples(samples)?;
    if export == Export::Image(ImageFormat::Png) && a.output.is_none() {
        return Err(AmdmError::invalid("--output", "a PNG export needs --output PATH"));
    }
    if let Some(p) = &a.output {
        check_output(p)?;
    }
    let dims = a.dimensional.parse()?;
    if a.mode == 0 {
        return Err(AmdmError::invalid("--mode", "modes are numbered from 1"));
    }
    if a.mode > certify::MAX_MODES {
        return Err(AmdmError::too_large(
            "--mode",
            format!("at most mode {}", certify::MAX_MODES),
        ));
    }
    let opts = SolveOptions {
        modes: a.mode,
        digits: a.digits,
        terms: a.terms,
        lambda1_degree: None,
        max_terms: a.max_terms,
    };
    let sol = certify::solve(&b.problem, &b.lambda2, &opts).map_err(|e| match e {
        // The solver names --modes (or --terms, when a fixed order has too
        // few roots); here the request was for mode --mode.
        AmdmError::TooLarge { argument, message } | AmdmError::Invalid { argument, message }
            if argument == "--modes" || (argument == "--terms" && message.contains("positive root")) =>
        {
            AmdmError::too_large("--mode", format!("mode {} could not be solved: {message}", a.mode))
        }
        other => other,
    })?;
    let modes = solved_modes(&sol);
    let Some(series_mode) = modes.iter().find(|m| m.index == a.mode) else {
        return Err(AmdmError::too_large(
            "--mode",
            format!("mode {} was not solved: only {} mode(s) found", a.mode, modes.len()),
        ));
    };
    // The eigenvalue the shape is evaluated at is the certified one (issue 3);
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
    if let Some(sp) = &cert.spectrum {
        let pair = sp.pairs.iter().find(|p| p.index == a.mode || p.index + 1 == a.mode);
        if sp.negative.iter().any(|n| n.index == a.mode) || pair.is_some() {
            let what = if pair.is_some() {
                "one of a complex pair (flutter)"
            } else {
                "a negative real eigenvalue (divergence)"
            };
            return Err(AmdmError::invalid(
                "--mode",
                format!(
                    "mode {} is {what}: shapes are exported for vibration modes (λ1 > 0) only",
                    a.mode
                ),
            ));
        }
    }
    let certified = certified_modes(&cert);
    let Some(solved) = certified.iter().find(|m| m.index == a.mode && m.converged) else {
        return Err(AmdmError::too_large(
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
            if let Some(d) = &dims {
                s.push_str(&amdm::report::dimensional::dimensional_table(
                    d,
                    std::slice::from_ref(solved),
                    a.digits,
                ));
            }
            Some(s)
        }
        Export::Json => {
            let d = dims
                .as_ref()
                .map(|d| dimensional_json(d, std::slice::from_ref(solved), a.digits));
            Some(format!(
                "{}\n",
                mode_json(&b.problem, &input, solved, &shape, &residuals, a.digits, d)
            ))
        }
        Export::Csv => Some(mode_csv(&grid, a.digits)),
        Export::Image(ImageFormat::Svg) => Some(mode_figure(&input, solved, &shape, &grid).to_svg()?),
        Export::Image(ImageFormat::Png) => None,
    };
    match (&a.output, text) {
        (Some(p), Some(t)) => write_atomic(p, t.as_bytes()),
        (None, Some(t)) => {
            print!("{t}");
            Ok(())
        }
        (Some(p), None) => mode_figure(&input, solved, &shape, &grid).write(p, ImageFormat::Png),
        (None, None) => unreachable!("PNG without --output is refused above"),
    }
}
