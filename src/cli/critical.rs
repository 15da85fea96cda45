//! `amdm critical`: the first critical thrust (flutter or divergence).

use super::error::{Error, Result, flag_name};
use super::{ModelArgs, build, echo};
use amdm::error::Parameter;
use amdm::exact::parse_rational;
use amdm::report::critical::{
    CriticalMapEntry, critical_json, critical_map_json, critical_map_points, critical_map_table, critical_map_title,
    critical_text, margin_json, margin_text,
};
use amdm::stability::critical::{Critical, CriticalOptions, CriticalRoute, critical_thrust};
use amdm::stability::margin::thrust_margin;
use clap::Args;

#[derive(Args)]
pub(crate) struct CriticalArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Significant digits of the critical λ2.
    #[arg(long, default_value_t = 20)]
    digits: u32,
    /// Search 0 < λ2 ≤ B.
    #[arg(long, default_value = "100", allow_hyphen_values = true)]
    max_thrust: String,
    /// Coalescences among the first M modes count.
    #[arg(long, default_value_t = 3)]
    modes: usize,
    /// Term ceiling: with --route scan the most terms per re-expansion step
    /// of the certified spectra and determinant models [default: 1400]; with
    /// --route discriminant the ceiling of the truncation order n [default: 600].
    #[arg(long)]
    max_terms: Option<usize>,
    /// scan (default: follow the certified spectrum, refine on the true
    /// determinant) or discriminant (the exact discriminant of the truncated
    /// D_n, for comparison).
    #[arg(long, default_value = "scan")]
    route: String,
    /// A map instead of one value: the first critical thrust for each α in
    /// this comma-separated list (same taper and ends; scan route).
    #[arg(long, conflicts_with_all = ["alpha", "beta", "beam"])]
    alphas: Option<String>,
    /// With --alphas: draw the map to PATH (.svg or .png).
    #[arg(long, requires = "alphas")]
    plot: Option<std::path::PathBuf>,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
    /// Skip the proof below the bracket that the instability is the first
    /// (docs/method.md §6.8).
    #[arg(long)]
    no_first_proof: bool,
}

pub(crate) fn run(a: &CriticalArgs) -> Result<()> {
    super::refuse_thrust_flags(&a.model, "critical searches λ2 itself; give --max-thrust instead")?;
    let max_thrust = parse_rational(&a.max_thrust, Parameter::MaxThrust)?;
    super::check_thrust(&max_thrust, "--max-thrust")?;
    let (min_n, min_d) = amdm::limits::MIN_CRITICAL_WINDOW;
    if max_thrust > 0 && max_thrust < rug::Rational::from((min_n, min_d)) {
        return Err(Error::invalid(
            "--max-thrust",
            format!("the search window 0 < λ2 ≤ {max_thrust} is below the smallest allowed, {min_n}/{min_d}"),
        ));
    }
    let route = match a.route.as_str() {
        "scan" => CriticalRoute::Scan,
        "discriminant" => CriticalRoute::Discriminant,
        other => {
            return Err(Error::invalid(
                "--route",
                format!("unknown route '{other}' (scan, discriminant)"),
            ));
        }
    };
    if a.digits > amdm::limits::MAX_CRITICAL_DIGITS {
        return Err(Error::too_large(
            "--digits",
            format!(
                "at most {} digits (the critical thrust is found on the certified spectrum)",
                amdm::limits::MAX_CRITICAL_DIGITS
            ),
        ));
    }
    if let Some(list) = &a.alphas {
        if route == CriticalRoute::Discriminant {
            return Err(Error::invalid(
                "--route",
                "--alphas maps the critical thrust by the scan route only",
            ));
        }
        return run_map(a, list, &max_thrust);
    }
    if a.plot.is_some() {
        return Err(Error::invalid("--plot", "a plot is drawn only for a map (--alphas)"));
    }
    let b = build(&a.model)?;
    // the thrust of an error is one of the search's
    super::name_given(&a.model, "--max-thrust");
    if route == CriticalRoute::Discriminant {
        super::check_not_sharp(&a.model, &b, "--route discriminant")?;
    }
    let o = CriticalOptions {
        digits: a.digits,
        max_thrust: max_thrust.clone(),
        modes: a.modes,
        max_terms: a.max_terms,
        route,
        prove_first: !a.no_first_proof,
    };
    let found = critical_thrust(&b.problem, &o)?;
    let input = echo(&b);
    // an SI vehicle file: the critical thrust in newtons and the margin
    let margin = match (&found, b.vehicle_file()) {
        (Some(Critical::Scan(c)), Some(file)) if !c.event.from_zero_thrust => {
            thrust_margin(c, file, &b.problem.beam, &b.lambda2)
        }
        _ => None,
    };
    if a.json {
        let mut v = critical_json(&input, found.as_ref(), &max_thrust, a.digits, &flag_name);
        if let (Some(m), Some(obj)) = (&margin, v.as_object_mut()) {
            obj.insert("margin".into(), margin_json(m, a.digits));
        }
        outln!("{v}");
    } else {
        out!(
            "{}",
            critical_text(&input, found.as_ref(), &max_thrust, a.digits, &flag_name)
        );
        if let Some(m) = &margin {
            out!("{}", margin_text(m, a.digits));
        }
    }
    Ok(())
}

/// `--alphas`: the first critical thrust against α, as a table (and a plot).
fn run_map(a: &CriticalArgs, list: &str, max_thrust: &rug::Rational) -> Result<()> {
    let o = CriticalOptions {
        digits: a.digits,
        max_thrust: max_thrust.clone(),
        modes: a.modes,
        max_terms: a.max_terms,
        route: CriticalRoute::Scan,
        // the map gives values; the proof of the first is per beam
        prove_first: false,
    };
    amdm::stability::critical::check_options(&o)?;
    let alphas: Vec<String> = list.split(',').map(|t| t.trim().to_string()).collect();
    if alphas.is_empty() || alphas.len() > amdm::limits::MAX_ALPHAS {
        return Err(Error::too_large(
            "--alphas",
            format!("give 1 to {} comma-separated values", amdm::limits::MAX_ALPHAS),
        ));
    }
    let plot = match &a.plot {
        Some(p) => Some(super::mode::image_target(p, "--plot")?),
        None => None,
    };
    // validate every α before any work
    let mut builts = Vec::with_capacity(alphas.len());
    for alpha in &alphas {
        let mut m = a.model.clone();
        m.alpha = Some(alpha.clone());
        builts.push(build(&m).map_err(|e| Error::invalid("--alphas", e.to_string()))?);
    }
    let mut entries = Vec::with_capacity(alphas.len());
    for (alpha, b) in alphas.iter().zip(&builts) {
        let critical = match critical_thrust(&b.problem, &o)? {
            Some(Critical::Scan(c)) => Some(*c),
            _ => None,
        };
        entries.push(CriticalMapEntry {
            alpha_text: alpha.clone(),
            alpha: parse_rational(alpha, Parameter::Alphas)?,
            critical,
        });
    }
    if let Some((out, format)) = plot {
        let title = critical_map_title(
            &a.model.taper,
            a.model.left.as_deref().unwrap_or("free"),
            a.model.right.as_deref().unwrap_or("free"),
            &a.model.model,
        );
        let points = critical_map_points(&entries, a.digits);
        out.write(&amdm::report::stability_map::critical_map(&points, &title).to_bytes(format)?)?;
    }
    if a.json {
        outln!("{}", critical_map_json(&entries, max_thrust, a.digits));
    } else {
        out!("{}", critical_map_table(&entries, max_thrust, a.digits));
    }
    Ok(())
}
