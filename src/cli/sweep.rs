//! `amdm sweep`: frequency–thrust curves on an exact rational grid.

use super::error::{Error, Result};
use super::{ModelArgs, build, echo};
use amdm::certify;
use amdm::error::Parameter;
use amdm::exact::parse_rational;
use amdm::report::stability_map::stability_map;
use amdm::stability::sweep::{SweepOptions, stability_map_rows, sweep};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use rug::Rational;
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

/// The marker of the stability map: the critical thrust in the first grid
/// cell where the kinds change, refined and (for flutter) bracketed by proof;
/// the cell itself when that fails.
fn critical_marker(
    problem: &amdm::boundary::Problem,
    points: &[amdm::stability::sweep::SweepPoint],
    modes: usize,
) -> Option<(f64, String)> {
    let (p, q) = amdm::report::stability_map::first_change(points)?;
    let found = amdm::stability::scan::critical_in_cell(problem, modes, &p.lambda2, &q.lambda2, 10);
    let cell = format!(
        "first change between grid points λ2 = {:.4} and {:.4}",
        p.lambda2.to_f64(),
        q.lambda2.to_f64()
    );
    match found {
        Ok(Some(c)) => {
            let x = Rational::from(&c.refined.lambda2_lo + &c.refined.lambda2_hi) / 2u32;
            let label = match &c.bracket {
                Ok(br) => format!(
                    "critical thrust λ2 = {:.6} (certified bracket [{:.8}, {:.8}])",
                    x.to_f64(),
                    br.lo.to_f64(),
                    br.hi.to_f64()
                ),
                Err(_) => format!("critical thrust λ2 ≈ {:.6} (estimated)", x.to_f64()),
            };
            Some((x.to_f64(), label))
        }
        _ => Some(((p.lambda2.to_f64() + q.lambda2.to_f64()) / 2.0, cell)),
    }
}

pub(crate) fn run(a: &SweepArgs, thrust_given: bool) -> Result<()> {
    if thrust_given {
        return Err(Error::invalid(
            "--thrust",
            "sweep takes --thrust-from and --thrust-to instead",
        ));
    }
    let b = build(&a.model)?;
    let o = SweepOptions {
        from: parse_rational(&a.thrust_from, Parameter::ThrustFrom)?,
        to: parse_rational(&a.thrust_to, Parameter::ThrustTo)?,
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
        out.write(&stability_map(&points, &title, critical_marker(&b.problem, &points, a.modes)).to_bytes(format)?)?;
    }
    if a.json {
        let v = json!({
            "input": echo(&b),
            "grid": {"from": o.from.to_string(), "to": o.to.to_string(), "steps": o.steps},
            "digits": a.digits,
            "columns": HEADER,
            "note": "modes are numbered as in solve (by Re λ1, negative real eigenvalues first, a complex pair taking two numbers); real and negative modes: certified enclosures from the proof of each point; complex pairs: counted by proof (argument principle), located by estimate (roots of the same Taylor model, MPFR Aberth–Ehrlich)",
            "points": points.iter().map(|p| json!({
                "lambda2": p.lambda2.to_string(),
                "terms": p.terms,
                "lambda1_degree": p.lambda1_degree,
                "modes": p.modes.iter().map(|m| {
                    let r = rows.iter().find(|r| r[0] == p.lambda2.to_string() && r[2] == m.index.to_string());
                    json!({
                        "index": m.index,
                        "kind": m.kind,
                        "pair": m.pair.map(|(i, j)| [i, j]),
                        "omega_re": r.map(|r| r[4].clone()),
                        "growth_rate": r.map(|r| r[5].clone()),
                        "omega_lower": m.bounds.as_ref().map(|_| r.map(|r| r[6].clone())),
                        "omega_upper": m.bounds.as_ref().map(|_| r.map(|r| r[7].clone())),
                        "converged": m.converged,
                        "status": match (m.pair.is_some(), m.converged) {
                            (false, true) => "certified",
                            (false, false) => "not certified",
                            (true, true) => "counted by proof, value estimated",
                            (true, false) => "estimated",
                        },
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
        for p in &points {
            for (m, r) in p
                .modes
                .iter()
                .zip(rows.iter().filter(|r| r[0] == p.lambda2.to_string()))
            {
                let mode = match m.pair {
                    Some((i, j)) => format!("{i}–{j}"),
                    None => r[2].clone(),
                };
                outln!("{:>w$}  {:>4}  {:<12}  {:<w$}  {:<w$}", r[1], mode, r[3], r[4], r[5]);
            }
        }
        outln!(
            "real and negative modes: certified enclosures; complex pairs: counted by proof, values estimated; numbered as in solve (by Re λ1)"
        );
    }
    Ok(())
}
