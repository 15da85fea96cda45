//! Command-line front end (thin: parse, call the library, print).

mod critical;
mod dimensional;
mod mode;
mod reproduce;
mod sweep;

use amdm::boundary::{EndCondition, Problem, determinant_in, frequency_determinant};
use amdm::certify::{self, CertifyOptions, SolveOptions};
use amdm::error::{AmdmError, Result};
use amdm::exact::parse_rational;
use amdm::model::{Beam, Taper, TaperInput, ThrustModel};
use amdm::report::{self, InputEcho};
use amdm::series::Bivariate;
use clap::{Args, Parser, Subcommand};
use rug::Rational;

#[derive(Parser)]
#[command(
    name = "amdm",
    version,
    about = "Exact AMDM frequencies of nonuniform beams under thrust"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Certified frequencies Ω_i = √λ1 of the first modes (default: the paper's rocket).
    Solve(SolveArgs),
    /// Ω_i[n] for a range of truncation orders and the n at which Eq. (37) holds.
    Convergence(ConvergenceArgs),
    /// The exact frequency determinant and the factors divided out.
    Determinant(DeterminantArgs),
    /// Frequency–thrust curves Ω_i(λ2) on an exact grid; complex pairs past a coalescence.
    Sweep(sweep::SweepArgs),
    /// The first critical thrust (flutter or divergence), from the exact discriminant.
    Critical(critical::CriticalArgs),
    /// The normalised shape of one mode (Eq. 38–40): summary, JSON, CSV, SVG or PNG.
    Mode(mode::ModeArgs),
    /// Regenerate every table and figure of the paper, beside amdm's values.
    Reproduce(reproduce::ReproduceArgs),
}

#[derive(Args, Clone)]
struct ModelArgs {
    /// Taper: cone (the paper), wedge or uniform.
    #[arg(long, default_value = "cone")]
    taper: String,
    /// Diameter ratio α = b1/b0 = 1 − β (the label of the paper's Tables 3–4).
    #[arg(long, conflicts_with = "beta", allow_hyphen_values = true)]
    alpha: Option<String>,
    /// The paper's taper parameter β (Eq. 11–12), in [0, 1]; 1 is the sharp tip.
    #[arg(long, allow_hyphen_values = true)]
    beta: Option<String>,
    /// Nondimensional thrust λ2 (Eq. 16), any rational; negative allowed.
    #[arg(long, default_value = "0", allow_hyphen_values = true)]
    thrust: String,
    /// End condition at η = 0: free, clamped, pinned, sliding, spring:kt=A,kr=B.
    #[arg(long, default_value = "free")]
    left: String,
    /// End condition at η = 1 (same forms as --left).
    #[arg(long, default_value = "free")]
    right: String,
    /// Thrust model: eq17 (default) or paper-eq18 (drops N'φ', for comparison).
    #[arg(long, default_value = "eq17")]
    model: String,
}

#[derive(Args)]
struct SolveArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Number of modes.
    #[arg(long, default_value_t = 3)]
    modes: usize,
    /// Significant digits.
    #[arg(long, default_value_t = 20)]
    digits: u32,
    /// Fixed truncation order n of the plain AMDM series (not certified: Eq. 37 only).
    #[arg(long)]
    terms: Option<usize>,
    /// The plain AMDM series about η = 0 with n chosen by convergence (issue 2's
    /// estimate), instead of the certified path.
    #[arg(long, conflicts_with = "terms")]
    uncertified: bool,
    /// Fixed λ1-degree c (default: chosen automatically).
    #[arg(long)]
    lambda1_degree: Option<usize>,
    /// Cap on the series order: per re-expansion step when certifying (default
    /// 400), or the ceiling of the search in n with --uncertified (default 600).
    #[arg(long)]
    max_terms: Option<usize>,
    /// Exit with code 3 unless every requested mode is certified.
    #[arg(long)]
    require_certified: bool,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    dimensional: dimensional::DimensionalArgs,
}

#[derive(Args)]
struct ConvergenceArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// First order n.
    #[arg(long)]
    from: usize,
    /// Last order n.
    #[arg(long)]
    to: usize,
    /// ε of Eq. (37).
    #[arg(long, default_value = "1e-5")]
    epsilon: String,
    #[arg(long, default_value_t = 3)]
    modes: usize,
    /// Significant digits printed.
    #[arg(long, default_value_t = 10)]
    digits: u32,
    #[arg(long)]
    json: bool,
}

#[derive(Args)]
struct DeterminantArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Truncation order n.
    #[arg(long)]
    terms: usize,
    /// Keep only λ1^0 … λ1^c (default: the whole D_n).
    #[arg(long)]
    lambda1_degree: Option<usize>,
    /// Keep λ2 symbolic: D_n(λ1, λ2) (then --thrust is ignored).
    #[arg(long)]
    bivariate: bool,
    #[arg(long)]
    json: bool,
}

/// Largest order for the bivariate determinant (its size grows like n³).
const MAX_BIVARIATE_TERMS: usize = 120;
/// Largest span of a convergence study.
const MAX_CONVERGENCE_ROWS: usize = 400;

struct Built {
    problem: Problem,
    lambda2: Rational,
    given: Option<TaperInput>,
    model: ThrustModel,
}

fn build(m: &ModelArgs) -> Result<Built> {
    let taper = Taper::parse(&m.taper)?;
    let (beta, given) = match (&m.alpha, &m.beta) {
        (Some(a), _) => {
            let alpha = parse_rational(a, "--alpha")?;
            if !(0..=1).contains(&alpha) {
                return Err(AmdmError::invalid(
                    "--alpha",
                    format!("α = {alpha} must lie in [0, 1] (α = b1/b0 = 1 − β; α = 0 is the sharp tip)"),
                ));
            }
            (Rational::from(1) - alpha, Some(TaperInput::Alpha))
        }
        (None, Some(b)) => (parse_rational(b, "--beta")?, Some(TaperInput::Beta)),
        (None, None) => match taper {
            Taper::Uniform => (Rational::new(), None),
            _ => (Rational::from((3, 4)), None),
        },
    };
    let beam = Beam::preset(taper, beta)?;
    let model = ThrustModel::parse(&m.model)?;
    let lambda2 = parse_rational(&m.thrust, "--thrust")?;
    if lambda2.numer().significant_bits() > 4096 || lambda2.denom().significant_bits() > 4096 {
        return Err(AmdmError::too_large(
            "--thrust",
            "numerator and denominator are limited to 4096 bits",
        ));
    }
    let left = EndCondition::parse(&m.left, "--left")?;
    let right = EndCondition::parse(&m.right, "--right")?;
    Ok(Built {
        problem: Problem {
            ode: beam.ode(model),
            beam,
            left,
            right,
        },
        lambda2,
        given,
        model,
    })
}

fn echo(b: &Built) -> InputEcho {
    InputEcho::new(&b.problem, b.given, &b.lambda2, b.model)
}

/// Exit code of `solve --require-certified` when a mode is not certified.
const EXIT_NOT_CERTIFIED: i32 = 3;

fn solve(a: &SolveArgs) -> Result<i32> {
    let b = build(&a.model)?;
    let dims = a.dimensional.parse()?;
    let input = echo(&b);
    if a.terms.is_some() || a.uncertified {
        certify::check_series_reaches_end(&b.problem)?;
        let opts = SolveOptions {
            modes: a.modes,
            digits: a.digits,
            terms: a.terms,
            lambda1_degree: a.lambda1_degree,
            max_terms: a.max_terms.unwrap_or(certify::DEFAULT_MAX_TERMS),
        };
        let sol = certify::solve(&b.problem, &b.lambda2, &opts)?;
        let solved = amdm::modes::solved_modes(&sol);
        if a.json {
            let mut v = report::solve_json(&input, &sol, a.digits);
            if let Some(d) = &dims {
                v["dimensional"] = report::dimensional::dimensional_json(d, &solved, a.digits);
            }
            println!("{v}");
        } else {
            print!("{}", report::solve_table(&input, &sol, a.digits));
            if let Some(d) = &dims {
                print!("{}", report::dimensional::dimensional_table(d, &solved, a.digits));
            }
        }
        return Ok(if a.require_certified { EXIT_NOT_CERTIFIED } else { 0 });
    }
    let opts = CertifyOptions {
        modes: a.modes,
        digits: a.digits,
        max_terms: a.max_terms.unwrap_or(certify::DEFAULT_MAX_STEP_TERMS),
        lambda1_degree: a.lambda1_degree,
    };
    let mut cert = certify::certify(&b.problem, &b.lambda2, &opts)?;
    if let Some(c) = a.lambda1_degree
        && !report::certificate_complete(&cert)
    {
        // a fixed c below the one the range needs shows only as a large E
        let needed = certify::choose_degree(&b.problem, &cert.truncation.lambda1_range, cert.truncation.precision);
        if c < needed {
            let why = cert.stopped.take().unwrap_or_default();
            cert.stopped = Some(format!(
                "--lambda1-degree {c} is below the {needed} that |λ1| ≤ {} needs at {} bits, so the bound E is too large ({why})",
                cert.truncation.lambda1_range, cert.truncation.precision
            ));
        }
    }
    if cert.modes.len() < a.modes {
        estimate_missing(&b, a, &mut cert);
    }
    let solved = amdm::modes::certified_modes(&cert);
    if a.json {
        let mut v = report::certificate_json(&input, &cert, a.digits);
        if let Some(d) = &dims {
            v["dimensional"] = report::dimensional::dimensional_json(d, &solved, a.digits);
        }
        println!("{v}");
    } else {
        print!("{}", report::certificate_table(&input, &cert, a.digits));
        if let Some(d) = &dims {
            print!("{}", report::dimensional::dimensional_table(d, &solved, a.digits));
        }
    }
    let all = cert.modes.len() == a.modes && cert.modes.iter().all(|m| m.certified);
    Ok(if a.require_certified && !all {
        EXIT_NOT_CERTIFIED
    } else {
        0
    })
}

/// Modes the certified path could not reach are estimated by the plain AMDM
/// series (issue 2's convergence check) and labelled as such, so the user gets
/// a value and the reason it is not certified.
fn estimate_missing(b: &Built, a: &SolveArgs, cert: &mut certify::Certificate) {
    let why = cert.stopped.clone().unwrap_or_default();
    if certify::check_series_reaches_end(&b.problem).is_err() {
        return;
    }
    let opts = SolveOptions {
        modes: a.modes,
        digits: a.digits,
        terms: None,
        lambda1_degree: None,
        max_terms: certify::DEFAULT_MAX_TERMS,
    };
    let Ok(sol) = certify::solve(&b.problem, &b.lambda2, &opts) else {
        return;
    };
    for m in sol.modes.into_iter().skip(cert.modes.len()) {
        let status = if m.converged { "converged" } else { "NOT converged" };
        cert.modes.push(certify::CertifiedMode {
            index: m.index,
            bounds: m.bounds,
            certified: false,
            reason: Some(format!(
                "estimated by the plain AMDM series ({status} at n = {}); no certificate: {why}",
                m.terms
            )),
        });
    }
}

fn convergence(a: &ConvergenceArgs) -> Result<()> {
    let b = build(&a.model)?;
    certify::check_series_reaches_end(&b.problem)?;
    if a.from < 8 || a.from > a.to {
        return Err(AmdmError::invalid("--from", "need 8 ≤ --from ≤ --to"));
    }
    if a.to > certify::MAX_TERMS || a.to - a.from > MAX_CONVERGENCE_ROWS {
        return Err(AmdmError::too_large(
            "--to",
            format!("at most {} terms and {MAX_CONVERGENCE_ROWS} rows", certify::MAX_TERMS),
        ));
    }
    certify::check_options(&SolveOptions {
        modes: a.modes,
        digits: a.digits,
        terms: None,
        lambda1_degree: None,
        max_terms: a.to,
    })?;
    let eps = parse_rational(&a.epsilon, "--epsilon")?;
    if eps <= 0 {
        return Err(AmdmError::invalid("--epsilon", "must be positive"));
    }
    let (rows, met) = certify::convergence_study(&b.problem, &b.lambda2, a.from, a.to, a.modes, a.digits, &eps);
    if a.json {
        println!("{}", report::convergence_json(&echo(&b), &rows, &met, &eps, a.digits));
    } else {
        print!("{}", report::convergence_table(&rows, &met, &eps, a.digits));
    }
    Ok(())
}

fn determinant(a: &DeterminantArgs) -> Result<()> {
    let b = build(&a.model)?;
    certify::check_series_reaches_end(&b.problem)?;
    if a.terms < 4 || a.terms > certify::MAX_TERMS {
        return Err(AmdmError::invalid(
            "--terms",
            format!("must lie in 4..={}", certify::MAX_TERMS),
        ));
    }
    let input = echo(&b);
    if a.bivariate {
        if a.terms > MAX_BIVARIATE_TERMS {
            return Err(AmdmError::too_large(
                "--terms",
                format!("at most {MAX_BIVARIATE_TERMS} with --bivariate"),
            ));
        }
        let d = determinant_in(&b.problem, &Bivariate, a.terms);
        let rows: Vec<Vec<String>> = d
            .by_lambda2
            .iter()
            .map(|p| p.coefficients().iter().map(|c| c.to_string()).collect())
            .collect();
        let v = serde_json::json!({
            "input": input,
            "terms": a.terms,
            "variables": ["lambda1", "lambda2"],
            "coefficients_by_lambda2_then_lambda1": rows,
        });
        println!("{v}");
        return Ok(());
    }
    let det = frequency_determinant(&b.problem, &b.lambda2, a.terms, a.lambda1_degree);
    if a.json {
        println!("{}", report::determinant_json(&input, &det));
    } else {
        println!(
            "D_n(λ1) for n = {}: degree {:?} after removing λ1^{} and the constant {}",
            a.terms,
            det.reduced.degree(),
            det.removed.lambda1_power,
            det.removed.content
        );
        for (k, c) in det.reduced.coefficients().iter().enumerate() {
            println!("λ1^{k}: {c}");
        }
    }
    Ok(())
}

/// Run the CLI; returns the process exit code (2 for any user error).
pub fn run() -> i32 {
    let cli = Cli::parse();
    let result = match &cli.command {
        Some(Command::Solve(a)) => solve(a),
        Some(Command::Convergence(a)) => convergence(a).map(|()| 0),
        Some(Command::Determinant(a)) => determinant(a).map(|()| 0),
        Some(Command::Sweep(a)) => sweep::run(a).map(|()| 0),
        Some(Command::Critical(a)) => critical::run(a).map(|()| 0),
        Some(Command::Mode(a)) => mode::run(a).map(|()| 0),
        Some(Command::Reproduce(a)) => reproduce::run(a).map(|()| 0),
        None => {
            let a = SolveArgs::parse_default();
            solve(&a)
        }
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("amdm: error: {e}");
            2
        }
    }
}

impl SolveArgs {
    fn parse_default() -> SolveArgs {
        #[derive(Parser)]
        struct Wrapper {
            #[command(flatten)]
            inner: SolveArgs,
        }
        Wrapper::parse_from(["amdm"]).inner
    }
}
