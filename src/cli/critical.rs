//! `amdm critical`: the first critical thrust (flutter or divergence).

use super::error::{Error, Result};
use super::{Built, ModelArgs, build, echo};
use amdm::certify;
use amdm::error::Parameter;
use amdm::exact::parse_rational;
use amdm::report::decimal;
use amdm::stability::critical::{CriticalOptions, CriticalThrust, first_critical};
use clap::Args;
use rug::Float;
use rug::float::Round;
use serde_json::json;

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
    /// Ceiling of the truncation order n (discriminant route).
    #[arg(long, default_value_t = amdm::truncated::DEFAULT_MAX_TERMS)]
    max_terms: usize,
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
}

fn value(c: &CriticalThrust, digits: u32) -> (Float, Float, Float) {
    let prec = amdm::roots::precision_for(digits) + 16;
    let lo = Float::with_val(prec, &c.last.lambda2_lo);
    let hi = Float::with_val(prec, &c.last.lambda2_hi);
    let mid = Float::with_val(prec, &lo + &hi) / 2u32;
    (lo, hi, mid)
}

pub(crate) fn run(a: &CriticalArgs, thrust_given: bool) -> Result<()> {
    if thrust_given {
        return Err(Error::invalid(
            "--thrust",
            "critical searches λ2 itself; give --max-thrust instead",
        ));
    }
    let max_thrust = parse_rational(&a.max_thrust, Parameter::MaxThrust)?;
    super::check_thrust(&max_thrust, "--max-thrust")?;
    let (min_n, min_d) = amdm::limits::MIN_CRITICAL_WINDOW;
    if max_thrust > 0 && max_thrust < rug::Rational::from((min_n, min_d)) {
        return Err(Error::invalid(
            "--max-thrust",
            format!("the search window 0 < λ2 ≤ {max_thrust} is below the smallest allowed, {min_n}/{min_d}"),
        ));
    }
    let discriminant = match a.route.as_str() {
        "scan" => false,
        "discriminant" => true,
        other => {
            return Err(Error::invalid(
                "--route",
                format!("unknown route '{other}' (scan, discriminant)"),
            ));
        }
    };
    if a.digits > certify::MAX_CERTIFIED_DIGITS {
        return Err(Error::too_large(
            "--digits",
            format!(
                "at most {} digits (the critical thrust is found on the certified spectrum)",
                certify::MAX_CERTIFIED_DIGITS
            ),
        ));
    }
    if let Some(list) = &a.alphas {
        if discriminant {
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
    if !discriminant {
        return run_scan(a, &b, &max_thrust);
    }
    super::check_not_sharp(&a.model, &b, "--route discriminant")?;
    let o = CriticalOptions {
        digits: a.digits,
        max_thrust: max_thrust.clone(),
        modes: a.modes,
        max_terms: a.max_terms,
    };
    let found = first_critical(&b.problem, &o)?;
    let input = echo(&b);
    let Some(c) = found else {
        no_critical(a, &b, &max_thrust);
        return Ok(());
    };
    let d = a.digits;
    let (lo, hi, mid) = value(&c, d);
    let prec = mid.prec();
    let load = Float::with_val(prec, &mid * &c.load_factor);
    let l1 = Float::with_val(prec, &c.last.lambda1_lo + &c.last.lambda1_hi) / 2u32;
    let omega = Float::with_val(prec, l1.sqrt_ref());
    let prev = c.previous.as_ref().map(|p| {
        let m = Float::with_val(prec, &rug::Rational::from(&p.lambda2_lo + &p.lambda2_hi)) / 2u32;
        (p.terms, decimal(&m, d, Round::Nearest))
    });
    if a.json {
        let v = json!({
            "input": input,
            "kind": c.kind,
            "modes": [c.modes.0, c.modes.1],
            "lambda2": decimal(&mid, d, Round::Nearest),
            "lambda2_lower": decimal(&lo, d + 5, Round::Down),
            "lambda2_upper": decimal(&hi, d + 5, Round::Up),
            "load_factor": c.load_factor.to_string(),
            "p_l2_over_ei0": decimal(&load, d, Round::Nearest),
            "lambda1": decimal(&l1, d.min(15), Round::Nearest),
            "omega": decimal(&omega, d.min(15), Round::Nearest),
            "terms": c.last.terms,
            "lambda1_degree": c.last.lambda1_degree,
            "compared_with": prev.as_ref().map(|p| json!({"terms": p.0, "lambda2": p.1})),
            "converged": c.converged,
            "certified": false,
            "enclosure_of": "a sign change of the discriminant (flutter) or of the λ1⁰ coefficient (divergence) of the truncated D_{n,c}, proved exactly; agreement of successive n is evidence, not proof",
            "coarse_discriminant": c.coarse,
        });
        outln!("{v}");
        return Ok(());
    }
    print_common(&input, c.kind, c.modes, &mid, &load, &c.load_factor, &omega, &l1, d);
    match (&prev, c.converged) {
        (Some((n, _)), true) => outln!(
            "n = {}, c = {}: converged (n = {n} agrees; an estimate, not a certificate)",
            c.last.terms,
            c.last.lambda1_degree
        ),
        (Some((n, v)), false) => outln!(
            "n = {}, c = {}: NOT CONVERGED (n = {n} gives {v})",
            c.last.terms,
            c.last.lambda1_degree
        ),
        (None, _) => outln!(
            "n = {}, c = {}: NOT CONVERGED (no second order)",
            c.last.terms,
            c.last.lambda1_degree
        ),
    }
    outln!(
        "candidates from the exact discriminant of D_{{{},W={}}} (degree {} in λ2): {}",
        c.coarse.terms,
        c.coarse.weight,
        c.coarse.discriminant_degree,
        c.coarse.candidates.join(", ")
    );
    Ok(())
}

fn no_critical(a: &CriticalArgs, b: &Built, max_thrust: &rug::Rational) {
    if a.json {
        outln!(
            "{}",
            json!({"input": echo(b), "max_thrust": max_thrust.to_string(), "critical": null,
            "message": format!("no critical thrust below {max_thrust}")})
        );
    } else {
        outln!("no critical thrust below {max_thrust}");
    }
}

/// The default route: follow the certified spectrum, refine on the Taylor
/// model of the true determinant (`amdm::stability::scan`).
fn run_scan(a: &CriticalArgs, b: &Built, max_thrust: &rug::Rational) -> Result<()> {
    let o = CriticalOptions {
        digits: a.digits,
        max_thrust: max_thrust.clone(),
        modes: a.modes,
        max_terms: a.max_terms,
    };
    amdm::stability::critical::check_options(&o)?;
    let Some(c) = amdm::stability::scan::first_critical(&b.problem, a.modes, max_thrust, a.digits)? else {
        no_critical(a, b, max_thrust);
        return Ok(());
    };
    let d = a.digits;
    let input = echo(b);
    if c.event.from_zero_thrust {
        print_unstable_from_zero(a, &input, &c, max_thrust);
        return Ok(());
    }
    let prec = amdm::roots::precision_for(d) + 16;
    let centre = |lo: &rug::Rational, hi: &rug::Rational| Float::with_val(prec, &rug::Rational::from(lo + hi)) / 2u32;
    let mid = centre(&c.refined.lambda2_lo, &c.refined.lambda2_hi);
    let other = centre(&c.check.lambda2_lo, &c.check.lambda2_hi);
    let load = Float::with_val(prec, &mid * &c.load_factor);
    let l1 = Float::with_val(prec, &c.refined.lambda1);
    let omega = Float::with_val(prec, l1.sqrt_ref());
    // one statement of what is proved, for the text and the JSON alike
    let (certified, bracket, statement) = match &c.bracket {
        Ok(br) if c.event.kind == amdm::stability::critical::CriticalKind::Divergence => {
            let lo = decimal(&Float::with_val(prec, &br.lo), d + 2, Round::Down);
            let hi = decimal(&Float::with_val(prec, &br.hi), d + 2, Round::Up);
            let text = format!(
                "certified: λ1 = 0 is an eigenvalue at some λ2 in [{lo}, {hi}] (D/λ1^k at λ1 = 0 proved of opposite signs at both ends); that it is the first is the scan's finding, not proved"
            );
            (true, Some([lo, hi]), text)
        }
        Ok(br) => {
            let lo = decimal(&Float::with_val(prec, &br.lo), d + 2, Round::Down);
            let hi = decimal(&Float::with_val(prec, &br.hi), d + 2, Round::Up);
            let text = format!(
                "certified: modes {} and {} meet at some λ2 in [{lo}, {hi}] (spectra proved at both ends; no eigenvalue crosses λ1 = {} or {} in between); that it is the first is the scan's finding, not proved",
                c.event.modes.0,
                c.event.modes.1,
                decimal(&Float::with_val(64, &br.window.0), 6, Round::Down),
                decimal(&Float::with_val(64, &br.window.1), 6, Round::Up),
            );
            (true, Some([lo, hi]), text)
        }
        Err(why) => (false, None, format!("not certified: {}", super::error::line(why))),
    };
    if a.json {
        let v = json!({
            "input": input,
            "route": "scan",
            "kind": c.event.kind,
            "modes": [c.event.modes.0, c.event.modes.1],
            "lambda2": decimal(&mid, d, Round::Nearest),
            "load_factor": c.load_factor.to_string(),
            "p_l2_over_ei0": decimal(&load, d, Round::Nearest),
            "lambda1": decimal(&l1, d.min(15), Round::Nearest),
            "omega": decimal(&omega, d.min(15), Round::Nearest),
            "precision_bits": c.refined.precision,
            "compared_with": {"precision_bits": c.check.precision, "lambda2": decimal(&other, d, Round::Nearest)},
            "converged": c.converged,
            "certified": certified,
            "certified_bracket": bracket,
            "certificate": statement,
            "scan": {"cell": [c.event.lo.to_string(), c.event.hi.to_string()], "evaluations": c.event.evaluations},
            "enclosure_of": "the spectrum is certified at every scan point; the value is the root of h(λ2) = P(u_e)/P''(u_e) on the Taylor model of the true determinant (all tails bounded), refined by the secant method and checked at two precisions; certified_bracket, when present, is proved to hold the coalescence",
        });
        outln!("{v}");
        return Ok(());
    }
    print_common(
        &input,
        c.event.kind,
        c.event.modes,
        &mid,
        &load,
        &c.load_factor,
        &omega,
        &l1,
        d,
    );
    outln!(
        "found between λ2 = {} and {} by following the certified spectrum ({} points); refined on the true determinant at {} and {} bits: {}",
        decimal(&Float::with_val(64, &c.event.lo), 8, Round::Down),
        decimal(&Float::with_val(64, &c.event.hi), 8, Round::Up),
        c.event.evaluations,
        c.check.precision,
        c.refined.precision,
        if c.converged {
            "they agree".to_string()
        } else {
            format!(
                "NOT CONVERGED (the lower precision gives {})",
                decimal(&other, d, Round::Nearest)
            )
        }
    );
    outln!("{statement}");
    Ok(())
}

/// A beam with a negative eigenvalue from λ2 = 0⁺ on: no critical thrust
/// above zero, the proof over the range, and the eigenvalue at the first point.
fn print_unstable_from_zero(
    a: &CriticalArgs,
    input: &amdm::report::InputEcho,
    c: &amdm::stability::scan::ScannedCritical,
    max_thrust: &rug::Rational,
) {
    let l1 = &c.refined.lambda1;
    let growth = Float::with_val(l1.prec(), -l1).sqrt();
    let first = Float::with_val(64, &c.event.hi);
    let (certified, range, statement) = match c.static_instability.as_ref() {
        Some(Ok(p)) => {
            let from = decimal(&Float::with_val(64, &p.from), 6, Round::Down);
            (
                true,
                Some([p.from.to_string(), p.to.to_string()]),
                format!(
                    "certified: a negative eigenvalue λ1 < 0 exists for every λ2 in [{from}, {}] ({} cells, each with one Taylor model over its λ2 interval: D keeps opposite signs at two negative λ1){}; below {from} the rigid-body root of λ2 = 0 leaves λ1 = 0 downward (the scan's finding, not proved)",
                    decimal(&Float::with_val(64, &p.to), 6, Round::Down),
                    p.cells,
                    p.stopped
                        .as_ref()
                        .map(|w| format!(
                            "; not proved above {}: {w}",
                            decimal(&Float::with_val(64, &p.to), 6, Round::Down)
                        ))
                        .unwrap_or_default()
                ),
            )
        }
        Some(Err(why)) => (
            false,
            None,
            format!("not certified over the range: {}", super::error::line(why)),
        ),
        None => (false, None, "not certified over the range".to_string()),
    };
    if a.json {
        let v = json!({
            "input": input,
            "route": "scan",
            "kind": "divergence",
            "unstable_for_every_thrust": true,
            "modes": [1, 1],
            "lambda2": "0",
            "max_thrust": max_thrust.to_string(),
            "first_thrust": c.event.hi.to_string(),
            "lambda1_at_first_thrust": decimal(l1, a.digits.min(15), Round::Nearest),
            "growth_rate_at_first_thrust": decimal(&growth, a.digits.min(15), Round::Nearest),
            "certified": certified,
            "certified_range": range,
            "certificate": statement,
        });
        println!("{v}");
        return;
    }
    println!(
        "amdm critical: {} taper, α = {}, β = {} (given: {}), ends {}–{}, model {}",
        input.taper, input.alpha, input.beta, input.given, input.left, input.right, input.model
    );
    println!(
        "first critical thrust: none above zero — unstable for every thrust > 0 (divergence: a negative eigenvalue λ1 < 0 from λ2 = 0⁺ on)"
    );
    println!(
        "at λ2 = {}: λ1 = {} (certified), growth rate √(−λ1) = {}",
        decimal(&first, 6, Round::Nearest),
        decimal(l1, a.digits.min(15), Round::Nearest),
        decimal(&growth, a.digits.min(15), Round::Nearest)
    );
    println!("{statement}");
}

/// `--alphas`: the first critical thrust against α, as a table (and a plot).
fn run_map(a: &CriticalArgs, list: &str, max_thrust: &rug::Rational) -> Result<()> {
    amdm::stability::critical::check_options(&CriticalOptions {
        digits: a.digits,
        max_thrust: max_thrust.clone(),
        modes: a.modes,
        max_terms: a.max_terms,
    })?;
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
    let mut rows = Vec::new();
    let mut out = Vec::new();
    for (alpha, b) in alphas.iter().zip(&builts) {
        let found = amdm::stability::scan::first_critical(&b.problem, a.modes, max_thrust, a.digits)?;
        let alpha_f = Float::with_val(64, &parse_rational(alpha, Parameter::Alphas)?);
        match found {
            Some(c) => {
                let prec = amdm::roots::precision_for(a.digits) + 16;
                let mid = Float::with_val(
                    prec,
                    &rug::Rational::from(&c.refined.lambda2_lo + &c.refined.lambda2_hi),
                ) / 2u32;
                rows.push((alpha_f.to_f64(), mid.to_f64(), c.event.kind.name().to_string()));
                out.push(json!({
                    "alpha": alpha, "kind": c.event.kind, "modes": [c.event.modes.0, c.event.modes.1],
                    "lambda2": decimal(&mid, a.digits, Round::Nearest), "converged": c.converged,
                }));
            }
            None => out.push(
                json!({"alpha": alpha, "kind": null, "message": format!("no critical thrust below {max_thrust}")}),
            ),
        }
    }
    if let Some((out, format)) = plot {
        let title = format!(
            "First critical thrust, {} taper, ends {}–{}, model {}",
            a.model.taper,
            a.model.left.as_deref().unwrap_or("free"),
            a.model.right.as_deref().unwrap_or("free"),
            a.model.model
        );
        out.write(&amdm::report::stability_map::critical_map(&rows, &title).to_bytes(format)?)?;
    }
    if a.json {
        outln!("{}", json!({"max_thrust": max_thrust.to_string(), "map": out}));
    } else {
        outln!("{:>8}  {:<11}  {:<7}  λ2", "α", "kind", "modes");
        for v in &out {
            outln!(
                "{:>8}  {:<11}  {:<7}  {}",
                v["alpha"].as_str().unwrap_or(""),
                v["kind"].as_str().unwrap_or("none"),
                v["modes"]
                    .as_array()
                    .map(|m| format!("{}, {}", m[0], m[1]))
                    .unwrap_or_default(),
                v["lambda2"].as_str().or(v["message"].as_str()).unwrap_or("")
            );
        }
    }
    Ok(())
}

/// The lines both routes print: header, kind, λ2, the load and Ω at the
/// meeting point.
#[allow(clippy::too_many_arguments)]
fn print_common(
    input: &amdm::report::InputEcho,
    kind: amdm::stability::critical::CriticalKind,
    modes: (usize, usize),
    mid: &Float,
    load: &Float,
    load_factor: &rug::Rational,
    omega: &Float,
    l1: &Float,
    d: u32,
) {
    outln!(
        "amdm critical: {}, ends {}–{}, model {}",
        input.beam_words(),
        input.left,
        input.right,
        input.model
    );
    if let Some(note) = &input.model_note {
        outln!("note: {note}");
    }
    if let Some(b) = &input.beam_text {
        outln!("beam: {b}");
    }
    outln!("load: {}", input.load);
    match kind {
        amdm::stability::critical::CriticalKind::Flutter => outln!(
            "first critical thrust: flutter — modes {} and {} meet and become a complex pair",
            modes.0,
            modes.1
        ),
        amdm::stability::critical::CriticalKind::Divergence => {
            outln!("first critical thrust: divergence — mode {} reaches λ1 = 0", modes.0)
        }
    }
    outln!("λ2          = {}", decimal(mid, d, Round::Nearest));
    outln!(
        "P l²/(E I_ref) = F λ2 = {}   (F = {load_factor})",
        decimal(load, d, Round::Nearest)
    );
    outln!(
        "Ω = √λ1     = {} at the meeting point (λ1 = {})",
        decimal(omega, d.min(15), Round::Nearest),
        decimal(l1, d.min(15), Round::Nearest)
    );
}
