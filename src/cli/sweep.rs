//! `amdm sweep`: frequency–thrust curves on an exact rational grid.

use super::{ModelArgs, build, echo};
use amdm::certify;
use amdm::error::{AmdmError, Result};
use amdm::exact::parse_rational;
use amdm::report::stability_map::stability_map;
use amdm::stability::sweep::{SweepOptions, stability_map_rows, sweep};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::json;
use std::io::IsTerminal;

#[derive(Args)]
pub(crate) struct SweepArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// First thrust A (λ2).
    #[arg(long, allow_hyphen_values = true)]
    thrust_from: String,
    /// Last thrust B (λ2), B > A.
    #[arg(long, allow_hyphen_values = true)]
    thrust_to: String,
    /// Number of steps K: the grid A + k(B − A)/K, k = 0..=K.
    #[arg(long)]
    steps: usize,
    /// Number of modes at each thrust.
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
    /// Also draw the stability map (Re Ω solid, growth rate dashed) to PATH
    /// (.svg or .png).
    #[arg(long)]
    plot: Option<std::path::PathBuf>,
    /// Print CSV, one row per (thrust, mode).
    #[arg(long)]
    csv: bool,
}

const HEADER: [&str; 8] = [
    "lambda2_exact",
    "lambda2",
    "mode",
    "kind",
    "omega_re",
    "growth_rate",
    "omega_lower",
    "omega_upper",
];

pub(crate) fn run(a: &SweepArgs, thrust_given: bool) -> Result<()> {
    if thrust_given {
        return Err(AmdmError::invalid(
            "--thrust",
            "sweep takes --thrust-from and --thrust-to instead",
        ));
    }
    let b = build(&a.model)?;
    let o = SweepOptions {
        from: parse_rational(&a.thrust_from, "--thrust-from")?,
        to: parse_rational(&a.thrust_to, "--thrust-to")?,
        steps: a.steps,
        modes: a.modes,
        digits: a.digits,
        max_terms: a.max_terms,
    };
    amdm::stability::sweep::check_options(&o)?;
    let plot = match &a.plot {
        Some(p) => Some(super::mode::image_target(p, "--plot")?),
        None => None,
    };
    // a bar only on a terminal: piped or redirected stderr stays clean
    let bar = if std::io::stderr().is_terminal() {
        let pb = ProgressBar::new(a.steps as u64 + 1);
        if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} thrusts, {eta} left") {
            pb.set_style(style);
        }
        pb
    } else {
        ProgressBar::hidden()
    };
    let points = sweep(&b.problem, &o, &|| bar.inc(1))?;
    bar.finish_and_clear();
    let rows = stability_map_rows(&points, a.digits);
    if let Some((out, format)) = plot {
        let input = echo(&b);
        let title = format!(
            "Stability map: {} taper, α = {}, ends {}–{}, model {}",
            input.taper, input.alpha, input.left, input.right, input.model
        );
        out.write(&stability_map(&points, &title).to_bytes(format)?)?;
    }
    if a.json {
        let v = json!({
            "input": echo(&b),
            "grid": {"from": o.from.to_string(), "to": o.to.to_string(), "steps": o.steps},
            "digits": a.digits,
            "columns": HEADER,
            "note": "real modes: certified Ω enclosures of the eigenvalues of Eq. (17) (mode index proved); complex-pair and negative modes: estimated from the roots of the same Taylor model (MPFR Aberth–Ehrlich, round to nearest)",
            "points": points.iter().map(|p| json!({
                "lambda2": p.lambda2.to_string(),
                "terms": p.terms,
                "lambda1_degree": p.lambda1_degree,
                "modes": p.modes.iter().map(|m| {
                    let r = rows.iter().find(|r| r[0] == p.lambda2.to_string() && r[2] == m.index.to_string());
                    json!({
                        "index": m.index,
                        "kind": m.kind,
                        "omega_re": r.map(|r| r[4].clone()),
                        "growth_rate": r.map(|r| r[5].clone()),
                        "omega_lower": m.bounds.as_ref().map(|_| r.map(|r| r[6].clone())),
                        "omega_upper": m.bounds.as_ref().map(|_| r.map(|r| r[7].clone())),
                        "converged": m.converged,
                        "status": if m.bounds.is_some() { if m.converged { "certified" } else { "not certified" } } else { "estimated" },
                    })
                }).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
        });
        outln!("{v}");
    } else if a.csv {
        outln!("{}", HEADER.join(","));
        for r in &rows {
            outln!("{}", r.join(","));
        }
    } else {
        let w = a.digits as usize + 3;
        out!("{}", echo(&b).context_lines());
        outln!(
            "{:>w$}  {:>4}  {:<12}  {:<w$}  {:<w$}",
            "λ2",
            "mode",
            "kind",
            "Re Ω",
            "growth"
        );
        for r in &rows {
            outln!("{:>w$}  {:>4}  {:<12}  {:<w$}  {:<w$}", r[1], r[2], r[3], r[4], r[5]);
        }
        outln!("real modes: certified enclosures; complex pairs and negative λ1: estimated");
    }
    Ok(())
}
