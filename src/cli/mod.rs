//! Command-line front end (thin: parse, call the library, print); uses only
//! the library's public items.
//!
//! Standard output is written through [`write_stdout`]: a reader that closes
//! the pipe early ends amdm quietly with exit code 141 (as if by SIGPIPE),
//! any other write error (a full disk, a closed descriptor) prints one line
//! and exits with 1, so a result is never lost silently.

/// `print!` to standard output through [`write_stdout`].
macro_rules! out {
    ($($t:tt)*) => { $crate::cli::write_stdout(format_args!($($t)*)) };
}

/// `println!` to standard output through [`write_stdout`].
macro_rules! outln {
    () => { $crate::cli::write_stdout(format_args!("\n")) };
    ($($t:tt)*) => { $crate::cli::write_stdout(format_args!("{}\n", format_args!($($t)*))) };
}

mod beam;
mod critical;
mod dimensional;
mod error;
mod flight;
mod modal;
mod mode;
mod reproduce;
mod sweep;

use amdm::boundary::{EndCondition, Problem, determinant_in, frequency_determinant};
use amdm::certify::{self, CertifyOptions};
use amdm::error::Parameter;
use amdm::exact::{parse_rational, parse_rational_within};
use amdm::model::{Beam, LoadLaw, Motion, Taper, TaperInput, ThrustAt, ThrustModel};
use amdm::report::{self, InputEcho};
use amdm::series::Bivariate;
use amdm::truncated::{self, SolveOptions};
use clap::{Args, CommandFactory, FromArgMatches, Parser, Subcommand};
use error::{Error, Result};
use rug::Rational;
use std::io::Write;

#[derive(Parser)]
#[command(
    name = "amdm",
    version,
    about = "Exact AMDM frequencies of nonuniform beams under thrust"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// Stop with exit code 2 if the request has not finished after this
    /// many seconds of wall time (temporary files are removed; no output is
    /// replaced).
    #[arg(long, global = true, default_value_t = amdm::limits::DEFAULT_TIME_LIMIT_SECONDS,
          value_parser = clap::value_parser!(u64).range(1..=amdm::limits::MAX_TIME_LIMIT_SECONDS))]
    time_limit: u64,
    /// Print exact rationals in the text outputs' headers (by default a long
    /// fraction is shown as ≈ its 10 significant digits; JSON is always exact).
    #[arg(long, global = true)]
    exact: bool,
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
    /// The first critical thrust (flutter or divergence), found along the certified spectrum.
    Critical(critical::CriticalArgs),
    /// The normalised shape of one mode (Eq. 38–40): summary, JSON, CSV, SVG or PNG.
    Mode(mode::ModeArgs),
    /// The modal data set: proved mode shapes at the stations, generalised and effective masses.
    Modal(modal::ModalArgs),
    /// Certified frequencies (Hz) of every state of a vehicle file's flight profile.
    Flight(flight::FlightArgs),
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
    /// Nondimensional thrust λ2 (Eq. 16), any rational; negative allowed
    /// [default: 0].
    #[arg(long, allow_hyphen_values = true)]
    thrust: Option<String>,
    /// End condition at η = 0: free (default), clamped, pinned, sliding,
    /// spring:kt=A,kr=B.
    #[arg(long)]
    left: Option<String>,
    /// End condition at η = 1 (same forms as --left; default free).
    #[arg(long)]
    right: Option<String>,
    /// Thrust model: eq17 (default) or paper-eq18 (drops N'φ', for comparison).
    #[arg(long, default_value = "eq17")]
    model: String,
    /// Where the thrust acts: base (η = 0, the engine; default), nose (η = 1,
    /// the paper's Eq. 13 load; the default with --model paper-eq18) or a
    /// station η in (0, 1).
    #[arg(long)]
    thrust_at: Option<String>,
    /// How the axial force is carried: inertia-relief (a free-flying body,
    /// default), follower (a constant tangential end force, Beck's column) or
    /// dead (a constant end force of fixed direction); the end forces act at
    /// --thrust-at (base or nose) and λ2 = P l²/(E I0).
    #[arg(long)]
    load: Option<String>,
    /// A general beam from a vehicle file (TOML or JSON, docs/vehicle-file.md)
    /// instead of a preset; the file's ends and load, where it sets them,
    /// may not also be given here.
    #[arg(long, conflicts_with_all = ["taper", "alpha", "beta"])]
    beam: Option<std::path::PathBuf>,
    /// Thrust as P l²/(E I_ref) (E I0 for the presets), beside --thrust's λ2:
    /// λ2 = this / the load factor (3 M̄ under inertia relief, 1 for an end force).
    #[arg(long, conflicts_with_all = ["thrust", "thrust_newtons"], allow_hyphen_values = true)]
    thrust_pl2: Option<String>,
    /// Thrust P in newtons: with an SI vehicle file, or (solve) with the
    /// dimensional flags and a section of rational I0 (--area/--second-moment or --side).
    #[arg(long, conflicts_with = "thrust", allow_hyphen_values = true)]
    thrust_newtons: Option<String>,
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
    /// The plain AMDM series about η = 0 with n chosen by convergence (not
    /// certified), instead of the certified path.
    #[arg(long, conflicts_with = "terms")]
    uncertified: bool,
    /// Fixed λ1-degree c (default: chosen automatically).
    #[arg(long)]
    lambda1_degree: Option<usize>,
    #[arg(long, help = format!(
        "Cap on the series order: per re-expansion step when certifying (default {}), or the ceiling of the search in n with --uncertified (default {})",
        certify::DEFAULT_MAX_STEP_TERMS,
        truncated::DEFAULT_MAX_TERMS
    ))]
    max_terms: Option<usize>,
    /// Exit with code 3 unless every requested mode is certified.
    #[arg(long)]
    require_certified: bool,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
    /// The motion: bending (default; Eq. 17), axial or torsion (the
    /// second-order equation; with --beam the file's ea, or gj and rho_ip).
    #[arg(long, default_value = "bending")]
    motion: String,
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

use amdm::limits::{MAX_BIVARIATE_TERMS, MAX_CONVERGENCE_ROWS};

pub(super) struct Built {
    problem: Problem,
    lambda2: Rational,
    given: Option<TaperInput>,
    model: ThrustModel,
    /// The vehicle file of `--beam`.
    vehicle: Option<beam::Loaded>,
}

fn build(m: &ModelArgs) -> Result<Built> {
    build_with(m, None, Motion::Bending)
}

/// α or β (`alpha` says which), exact and within
/// [`amdm::limits::check_taper`].
fn parse_taper(text: &str, parameter: Parameter) -> Result<Rational> {
    // the text itself is bounded by limits::MAX_INPUT_CHARS and MAX_EXPONENT
    let value = parse_rational_within(text, parameter, u32::MAX)?;
    amdm::limits::check_taper(&value, parameter)?;
    Ok(value)
}

/// [`build`] with the dimensional flags of `solve` (for `--thrust-newtons` on a preset).
fn build_with(m: &ModelArgs, dims: Option<&amdm::units::PhysicalBeam>, motion: Motion) -> Result<Built> {
    name_given(m, thrust_flag(m));
    if let Some(path) = &m.beam {
        return beam::build(m, path, dims, motion);
    }
    let taper: Taper = m.taper.parse()?;
    let (beta, given) = match (&m.alpha, &m.beta) {
        (Some(a), _) => (
            amdm::model::beta_of_alpha(&parse_taper(a, Parameter::Alpha)?)?,
            Some(TaperInput::Alpha),
        ),
        (None, Some(b)) => (parse_taper(b, Parameter::Beta)?, Some(TaperInput::Beta)),
        (None, None) => match taper {
            Taper::Uniform => (Rational::new(), None),
            _ => (Rational::from((3, 4)), None),
        },
    };
    let model: ThrustModel = m.model.parse()?;
    let beam = Beam::preset_for_motion(taper, beta, motion)?.with_load(load_law(m, model)?)?;
    let lambda2 = match beam::thrust_flags(m, &beam, dims)? {
        Some(l) => l,
        None => parse_rational(m.thrust.as_deref().unwrap_or("0"), Parameter::Thrust)?,
    };
    check_thrust(&lambda2, thrust_flag(m))?;
    let left = end_condition(m.left.as_deref(), Parameter::Left)?;
    let right = end_condition(m.right.as_deref(), Parameter::Right)?;
    Ok(Built {
        problem: Problem::new(beam, model, left, right),
        lambda2,
        given,
        model,
        vehicle: None,
    })
}

/// The end condition of `--left` or `--right` (free when not given).
fn end_condition(text: Option<&str>, end: Parameter) -> Result<EndCondition> {
    Ok(text
        .unwrap_or("free")
        .parse::<EndCondition>()
        .map_err(|e| e.for_parameter(end))?)
}

/// The load law of `--load` and `--thrust-at`.
fn load_law(m: &ModelArgs, model: ThrustModel) -> Result<LoadLaw> {
    let at = match &m.thrust_at {
        Some(s) => ThrustAt::parse(s)?,
        None if model == ThrustModel::PaperEq18 => ThrustAt::Nose,
        None => ThrustAt::Base,
    };
    match m.load.as_deref().unwrap_or("inertia-relief") {
        "inertia-relief" => Ok(LoadLaw::InertiaRelief(at)),
        "follower" | "dead" => {
            if matches!(at, ThrustAt::Station(_)) {
                return Err(Error::invalid(
                    "--thrust-at",
                    "an end force acts at the base or the nose",
                ));
            }
            Ok(LoadLaw::EndForce {
                at,
                follower: m.load.as_deref() == Some("follower"),
            })
        }
        other => Err(Error::invalid(
            "--load",
            format!("unknown load '{other}' (inertia-relief, follower, dead)"),
        )),
    }
}

/// Name the library's β, beam and thrust in later errors by the arguments
/// `m` gave ([`error::Given`]); `thrust` names the thrust.
fn name_given(m: &ModelArgs, thrust: &'static str) {
    let beta = first_given(&[(m.alpha.is_some(), "--alpha")], "--beta");
    let beam = first_given(
        &[
            (m.beam.is_some(), "--beam"),
            (m.load.is_some(), "--load"),
            (m.thrust_at.is_some(), "--thrust-at"),
            (m.alpha.is_some(), "--alpha"),
            (m.beta.is_some(), "--beta"),
        ],
        "--taper",
    );
    error::set_given(error::Given { beta, beam, thrust });
}

/// The name of the first flag given among `flags`, or `default`.
fn first_given(flags: &[(bool, &'static str)], default: &'static str) -> &'static str {
    flags.iter().find(|(given, _)| *given).map_or(default, |(_, name)| name)
}

/// The thrust flags given: `sweep` and `critical` search over the thrust
/// themselves and refuse each of them (the first one given is named).
fn refuse_thrust_flags(m: &ModelArgs, why: &str) -> Result<()> {
    let given = [
        (m.thrust.is_some(), "--thrust"),
        (m.thrust_pl2.is_some(), "--thrust-pl2"),
        (m.thrust_newtons.is_some(), "--thrust-newtons"),
    ];
    match given.iter().find(|(g, _)| *g) {
        Some((_, flag)) => Err(Error::invalid(*flag, why.to_string())),
        None => Ok(()),
    }
}

/// The flag a thrust was given by (`--thrust` also when none was).
fn thrust_flag(m: &ModelArgs) -> &'static str {
    first_given(
        &[
            (m.thrust_pl2.is_some(), "--thrust-pl2"),
            (m.thrust_newtons.is_some(), "--thrust-newtons"),
        ],
        "--thrust",
    )
}

/// |λ2| ≤ [`amdm::limits::MAX_THRUST`] for any thrust the user gives, named
/// by the `argument` that gave it.
fn check_thrust(lambda2: &Rational, argument: &str) -> Result<()> {
    amdm::limits::check_thrust(lambda2, Parameter::Thrust).map_err(|e| Error::too_large(argument, error::message(&e)))
}

/// The taper argument the user gave (what to name when the taper makes a
/// request impossible or too large).
fn taper_argument(m: &ModelArgs) -> &'static str {
    first_given(
        &[(m.alpha.is_some(), "--alpha"), (m.beta.is_some(), "--beta")],
        "--taper",
    )
}

/// The plain AMDM series about η = 0 cannot reach a sharp tip; `what` says
/// which request needed it, and the error names the taper argument the user
/// gave.
fn check_not_sharp(m: &ModelArgs, b: &Built, what: &str) -> Result<()> {
    if amdm::boundary::has_sharp_tip(&b.problem) {
        return Err(Error::invalid(
            taper_argument(m),
            format!(
                "{what} uses the plain AMDM series about η = 0, which does not converge up to a sharp tip (α = 0, β = 1, section zero at η = 1)"
            ),
        ));
    }
    // a general beam: the plain series does not cross stations
    Ok(truncated::check_series_reaches_end(&b.problem)?)
}

fn echo(b: &Built) -> InputEcho {
    let mut input = InputEcho::new(&b.problem, b.given, &b.lambda2, b.model);
    input.exact_in_text = EXACT.load(std::sync::atomic::Ordering::Relaxed);
    if let Some(v) = &b.vehicle {
        v.annotate(&mut input, &b.problem.beam);
    }
    input
}

/// Exit code of `solve --require-certified` when a mode is not certified.
const EXIT_NOT_CERTIFIED: i32 = 3;

fn solve(a: &SolveArgs) -> Result<i32> {
    let dims = a.dimensional.parse()?;
    let motion: Motion = a.motion.parse()?;
    if motion != Motion::Bending {
        // the plain series and the dimensional flags are bending's (EI, ρA)
        if a.terms.is_some() || a.uncertified {
            return Err(Error::invalid(
                if a.uncertified { "--uncertified" } else { "--terms" },
                format!("{} motion is solved on the certified path only; drop it", motion.name()),
            ));
        }
        if dims.is_some() {
            return Err(Error::invalid(
                "--length",
                format!(
                    "the dimensional flags give a bending section; for {} motion in SI units use --beam with an SI vehicle file",
                    motion.name()
                ),
            ));
        }
    }
    let b = build_with(&a.model, dims.as_ref(), motion)?;
    let input = echo(&b);
    if a.terms.is_some() || a.uncertified {
        check_not_sharp(&a.model, &b, "--terms or --uncertified")?;
        let opts = SolveOptions {
            modes: a.modes,
            digits: a.digits,
            terms: a.terms,
            lambda1_degree: a.lambda1_degree,
            max_terms: a.max_terms.unwrap_or(truncated::DEFAULT_MAX_TERMS),
        };
        let sol = truncated::solve(&b.problem, &b.lambda2, &opts)?;
        let solved = amdm::modes::solved_modes(&sol);
        if a.json {
            let mut v = report::solve_json(&input, &sol, a.digits);
            if let Some(d) = &dims {
                v["dimensional"] = report::dimensional::dimensional_json(d, &solved, a.digits);
            }
            beam::dimensional_json(&b, &solved, a.digits, &mut v);
            outln!("{v}");
        } else {
            out!("{}", report::solve_table(&input, &sol, a.digits));
            if let Some(d) = &dims {
                out!("{}", report::dimensional::dimensional_table(d, &solved, a.digits));
            }
            out!("{}", beam::dimensional_table(&b, &solved, a.digits));
        }
        return Ok(if a.require_certified { EXIT_NOT_CERTIFIED } else { 0 });
    }
    let opts = CertifyOptions {
        modes: a.modes,
        digits: a.digits,
        max_terms: a.max_terms.unwrap_or(certify::DEFAULT_MAX_STEP_TERMS),
        lambda1_degree: a.lambda1_degree,
        ..Default::default()
    };
    let mut cert = certify::certify(&b.problem, &b.lambda2, &opts)?;
    amdm::modes::estimate_missing(&b.problem, &b.lambda2, &mut cert, a.modes, a.digits);
    if cert.modes.is_empty() {
        // never an empty table with exit 0
        let why = cert
            .stopped
            .as_ref()
            .map(|s| s.message().render(&error::flag_name))
            .unwrap_or_default();
        return Err(Error::too_large(
            "--modes",
            format!("no eigenvalue could be certified or estimated: {why}"),
        ));
    }
    let solved = amdm::modes::certified_modes(&cert);
    if a.json {
        let mut v = report::certificate_json(&input, &cert, a.digits, &error::flag_name);
        if let Some(d) = &dims {
            v["dimensional"] = report::dimensional::dimensional_json(d, &solved, a.digits);
        }
        beam::dimensional_json(&b, &solved, a.digits, &mut v);
        outln!("{v}");
    } else {
        out!(
            "{}",
            report::certificate_table(&input, &cert, a.digits, &error::flag_name)
        );
        if let Some(d) = &dims {
            out!("{}", report::dimensional::dimensional_table(d, &solved, a.digits));
        }
        out!("{}", beam::dimensional_table(&b, &solved, a.digits));
    }
    Ok(if a.require_certified && !cert.complete() {
        EXIT_NOT_CERTIFIED
    } else {
        0
    })
}

fn convergence(a: &ConvergenceArgs) -> Result<()> {
    let b = build(&a.model)?;
    check_not_sharp(&a.model, &b, "convergence")?;
    if a.from < 8 || a.from > a.to {
        return Err(Error::invalid("--from", "need 8 ≤ --from ≤ --to"));
    }
    if a.to > amdm::limits::MAX_TERMS || a.to - a.from + 1 > MAX_CONVERGENCE_ROWS {
        return Err(Error::too_large(
            "--to",
            format!(
                "at most {} terms and {MAX_CONVERGENCE_ROWS} rows (--to − --from + 1)",
                amdm::limits::MAX_TERMS
            ),
        ));
    }
    truncated::check_options(&SolveOptions {
        modes: a.modes,
        digits: a.digits,
        terms: None,
        lambda1_degree: None,
        max_terms: a.to,
    })?;
    let estimate = amdm::limits::plain_series_seconds(a.from..=a.to);
    let limit = TIME_LIMIT.load(std::sync::atomic::Ordering::Relaxed);
    if estimate > limit as f64 {
        return Err(Error::too_large(
            "--to",
            format!(
                "orders {}..={} would take about {estimate:.0} s (Σ n² at {:e} s each), above --time-limit {limit} s",
                a.from,
                a.to,
                amdm::limits::PLAIN_SERIES_SECONDS_PER_ORDER_SQUARED
            ),
        ));
    }
    // ε is only compared with relative changes, never enters the series
    let eps = amdm::exact::parse_rational_within(&a.epsilon, Parameter::Tolerance, amdm::limits::MAX_TOLERANCE_BITS)?;
    if eps <= 0 {
        return Err(Error::invalid("--epsilon", "must be positive"));
    }
    b.problem.beam.refuse_sprung("the plain truncated series")?;
    let (rows, met) = truncated::convergence_study(&b.problem, &b.lambda2, a.from, a.to, a.modes, a.digits, &eps);
    if a.json {
        outln!("{}", report::convergence_json(&echo(&b), &rows, &met, &eps, a.digits));
    } else {
        out!("{}", echo(&b).context_lines());
        out!("{}", report::convergence_table(&rows, &met, &eps, a.digits));
    }
    Ok(())
}

fn determinant(a: &DeterminantArgs) -> Result<()> {
    let b = build(&a.model)?;
    check_not_sharp(&a.model, &b, "determinant")?;
    b.problem.beam.refuse_sprung("the plain truncated series")?;
    if a.terms < 4 || a.terms > amdm::limits::MAX_TERMS {
        return Err(Error::invalid(
            "--terms",
            format!("must lie in 4..={}", amdm::limits::MAX_TERMS),
        ));
    }
    let input = echo(&b);
    if a.bivariate {
        if a.terms > MAX_BIVARIATE_TERMS {
            return Err(Error::too_large(
                "--terms",
                format!("at most {MAX_BIVARIATE_TERMS} with --bivariate"),
            ));
        }
        let d = determinant_in(&b.problem, &Bivariate, a.terms);
        let v = report::bivariate_determinant_json(&input, a.terms, &d);
        outln!("{v}");
        return Ok(());
    }
    let det = frequency_determinant(&b.problem, &b.lambda2, a.terms, a.lambda1_degree);
    if det.reduced.degree().is_none() {
        return Err(Error::invalid(
            "--terms",
            format!(
                "D_n is identically zero at n = {}: the truncated series is too short for these end conditions; use a larger --terms",
                a.terms
            ),
        ));
    }
    if a.json {
        outln!("{}", report::determinant_json(&input, &det));
    } else {
        out!("{}", report::determinant_text(&det));
    }
    Ok(())
}

/// Exit code when standard output or an output file cannot be written.
const EXIT_OUTPUT_FAILED: i32 = 1;
/// Exit code when the reader of standard output went away (128 + SIGPIPE,
/// what a shell reports for a process ended by the signal).
const EXIT_BROKEN_PIPE: i32 = 141;

/// The `--time-limit` of this run, in seconds.
/// `--exact`: the headers' exact rationals in full.
static EXACT: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

static TIME_LIMIT: std::sync::atomic::AtomicU64 =
    std::sync::atomic::AtomicU64::new(amdm::limits::DEFAULT_TIME_LIMIT_SECONDS);

/// Set when the process started with descriptor 1 closed (see [`run`]).
static STDOUT_CLOSED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Write to standard output; on failure end the process (see the module
/// documentation): nothing after a failed write can reach the user anyway.
pub(crate) fn write_stdout(args: std::fmt::Arguments) {
    clear_spinner();
    let result = if STDOUT_CLOSED.load(std::sync::atomic::Ordering::Relaxed) {
        Err(std::io::Error::from_raw_os_error(libc::EBADF))
    } else {
        std::io::stdout().lock().write_fmt(args)
    };
    if let Err(e) = result {
        stdout_failed(&e);
    }
}

fn stdout_failed(e: &std::io::Error) -> ! {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        std::process::exit(EXIT_BROKEN_PIPE);
    }
    let why = e.to_string();
    let why = why.split(" (os error").next().unwrap_or_default();
    let _ = writeln!(std::io::stderr(), "amdm: error: cannot write to standard output: {why}");
    std::process::exit(EXIT_OUTPUT_FAILED);
}

/// Whether descriptor 1 was closed when the process was started, recorded
/// before anything else runs.
///
/// The Rust runtime opens `/dev/null` read-write on every standard
/// descriptor that is closed before `main`, so by then a closed standard
/// output cannot be told from one that the caller pointed at `/dev/null`
/// read-write (a shell's `1<>/dev/null`, Python's `subprocess.DEVNULL`),
/// which is a valid place to send the output. On Linux a constructor in
/// `.init_array` runs before the runtime's start-up code and records what
/// descriptor 1 was. Elsewhere nothing is recorded: a standard output closed
/// at start then writes to `/dev/null` like the runtime arranged, which
/// loses the result silently but never refuses a valid `/dev/null`.
mod stdout_at_start {
    use std::sync::atomic::{AtomicBool, Ordering};

    static CLOSED: AtomicBool = AtomicBool::new(false);

    #[cfg(target_os = "linux")]
    extern "C" fn record() {
        // SAFETY: fcntl(F_GETFD) only queries the descriptor; nothing else
        // of the process is touched before the runtime's own start-up.
        if unsafe { libc::fcntl(1, libc::F_GETFD) } == -1 {
            CLOSED.store(true, Ordering::Relaxed);
        }
    }

    #[cfg(target_os = "linux")]
    #[used]
    #[unsafe(link_section = ".init_array")]
    static RECORD: extern "C" fn() = record;

    /// Descriptor 1 was closed when the process started.
    pub(super) fn closed() -> bool {
        CLOSED.load(Ordering::Relaxed)
    }
}

/// Descriptors 0–2 that are closed at start are opened on /dev/null, so that
/// no output file is ever opened as descriptor 1 and receives what is meant
/// for standard output; a standard output closed at start
/// ([`stdout_at_start`]) is remembered and reported at the first write. The
/// Rust runtime normally does the opening already.
fn guard_standard_descriptors() {
    if stdout_at_start::closed() {
        STDOUT_CLOSED.store(true, std::sync::atomic::Ordering::Relaxed);
    }
    for fd in 0..3 {
        // SAFETY: fcntl(F_GETFD) only queries the descriptor.
        if unsafe { libc::fcntl(fd, libc::F_GETFD) } == -1 {
            if fd == 1 {
                STDOUT_CLOSED.store(true, std::sync::atomic::Ordering::Relaxed);
            }
            let flags = if fd == 0 { libc::O_RDONLY } else { libc::O_WRONLY };
            // SAFETY: a NUL-terminated constant path; the lowest free
            // descriptor, which is `fd`, is taken.
            unsafe { libc::open(c"/dev/null".as_ptr(), flags) };
        }
    }
}

/// The "still working" line shown on a terminal while a command runs.
static SPINNER: std::sync::Mutex<Option<indicatif::ProgressBar>> = std::sync::Mutex::new(None);

/// On a terminal, show the command's name and the elapsed time until the
/// first output (a sweep shows its own bar instead).
fn start_spinner(name: &str) {
    use std::io::IsTerminal;
    if !std::io::stderr().is_terminal() {
        return;
    }
    let bar = indicatif::ProgressBar::new_spinner();
    if let Ok(style) =
        indicatif::ProgressStyle::with_template("{spinner} amdm {msg}: working ({elapsed}; Ctrl-C stops cleanly)")
    {
        bar.set_style(style);
    }
    bar.set_message(name.to_string());
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    if let Ok(mut s) = SPINNER.lock() {
        *s = Some(bar);
    }
}

fn clear_spinner() {
    if let Ok(mut s) = SPINNER.lock()
        && let Some(bar) = s.take()
    {
        bar.finish_and_clear();
    }
}

/// SIGINT, SIGTERM and SIGHUP are taken by one thread (blocked in every
/// other, which inherit the mask), which removes the temporary files and
/// staging directories and exits with 128 + the signal: an interrupted run
/// leaves every output as it was.
fn handle_interrupts() {
    // SAFETY: plain libc signal-mask calls on a local, zero-initialised set;
    // sigwait runs in an ordinary thread, so the cleanup after it may
    // allocate and take locks.
    unsafe {
        let mut set: libc::sigset_t = std::mem::zeroed();
        libc::sigemptyset(&mut set);
        for sig in [libc::SIGINT, libc::SIGTERM, libc::SIGHUP] {
            libc::sigaddset(&mut set, sig);
        }
        if libc::pthread_sigmask(libc::SIG_BLOCK, &set, std::ptr::null_mut()) != 0 {
            return;
        }
        std::thread::spawn(move || {
            let mut sig = 0;
            if libc::sigwait(&set, &mut sig) == 0 {
                clear_spinner();
                amdm::report::files::remove_temporaries();
                std::process::exit(128 + sig);
            }
        });
    }
}

/// Seconds the watchdog waits past the time limit, for the library's own
/// stop at its deadline to end the request first with its line.
const WATCHDOG_GRACE_SECONDS: u64 = 2;

/// Shortly after `seconds` ([`WATCHDOG_GRACE_SECONDS`]), stop the process:
/// one line, the temporaries removed, exit 2 (the request was too large for
/// the time allowed).
fn start_watchdog(seconds: u64) {
    std::thread::spawn(move || {
        std::thread::sleep(std::time::Duration::from_secs(seconds + WATCHDOG_GRACE_SECONDS));
        clear_spinner();
        amdm::report::files::remove_temporaries();
        let _ = writeln!(
            std::io::stderr(),
            "amdm: error: --time-limit: {}",
            error::time_limit_message(seconds)
        );
        std::process::exit(2);
    });
}

/// One line from clap's error: its first paragraph (which names the
/// argument) and its tip, without the usage block.
fn one_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let mut paragraphs = text.split("\n\n");
    let first = paragraphs.next().unwrap_or_default();
    let mut line = first
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(" ");
    if let Some(rest) = line.strip_prefix("error: ") {
        line = rest.to_string();
    }
    for p in paragraphs {
        for l in p.lines().map(str::trim) {
            if let Some(tip) = l.strip_prefix("tip: ") {
                line.push_str(&format!(" ({tip})"));
            }
        }
    }
    format!("{line}; see 'amdm --help'")
}

/// The command line with the limits at the end of every help page.
fn command() -> clap::Command {
    let limits = amdm::limits::summary();
    Cli::command()
        .after_help(limits.clone())
        .mut_subcommands(|s| s.after_help(limits.clone()))
}

/// Options given on the command line, for the checks clap cannot express
/// (an option whose default is a value but whose presence matters).
fn given(matches: &clap::ArgMatches, id: &str) -> bool {
    matches
        .subcommand()
        .and_then(|(_, m)| m.try_contains_id(id).ok().filter(|&c| c).map(|_| m))
        .is_some_and(|m| m.value_source(id) == Some(clap::parser::ValueSource::CommandLine))
}

/// Run the CLI; returns the process exit code (2 for any user error).
pub fn run() -> i32 {
    guard_standard_descriptors();
    let matches = match command().try_get_matches() {
        Ok(m) => m,
        Err(e) => return clap_exit(&e),
    };
    let cli = match Cli::from_arg_matches(&matches) {
        Ok(c) => c,
        Err(e) => return clap_exit(&e),
    };
    handle_interrupts();
    TIME_LIMIT.store(cli.time_limit, std::sync::atomic::Ordering::Relaxed);
    EXACT.store(cli.exact, std::sync::atomic::Ordering::Relaxed);
    start_watchdog(cli.time_limit);
    match matches.subcommand_name() {
        Some("sweep" | "flight") => {}
        name => start_spinner(name.unwrap_or("solve")),
    }
    // solve and sweep stop at the library's deadline, with its error; the
    // other commands (whose searches read a stopped proof as a failed step)
    // and the work between the proofs' checks stop by the watchdog
    let deadline = match &cli.command {
        None | Some(Command::Solve(_) | Command::Sweep(_)) => {
            certify::Cancellation::never().within(std::time::Duration::from_secs(cli.time_limit))
        }
        Some(_) => certify::Cancellation::never(),
    };
    let result = deadline.run(|| match &cli.command {
        Some(Command::Solve(a)) => solve(a),
        Some(Command::Convergence(a)) => convergence(a).map(|()| 0),
        Some(Command::Determinant(a)) => determinant(a).map(|()| 0),
        Some(Command::Sweep(a)) => sweep::run(a).map(|()| 0),
        Some(Command::Critical(a)) => critical::run(a).map(|()| 0),
        Some(Command::Mode(a)) => mode::run(a, given(&matches, "digits")).map(|()| 0),
        Some(Command::Modal(a)) => modal::run(a).map(|()| 0),
        Some(Command::Flight(a)) => flight::run(a).map(|()| 0),
        Some(Command::Reproduce(a)) => reproduce::run(a).map(|()| 0),
        None => {
            let a = SolveArgs::parse_default();
            solve(&a)
        }
    });
    let code = match result {
        Ok(code) => code,
        Err(e) => {
            clear_spinner();
            // one line, whatever a path or a file's text holds
            let line = amdm::vehicle::printable(&e.to_string());
            let _ = writeln!(std::io::stderr(), "amdm: error: {line}");
            e.exit_code()
        }
    };
    clear_spinner();
    if let Err(e) = std::io::stdout().flush() {
        stdout_failed(&e);
    }
    code
}

/// Help and version go to standard output with exit 0; a usage error is
/// one line on standard error with exit 2.
fn clap_exit(e: &clap::Error) -> i32 {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            outln!("{}", e.render().to_string().trim_end());
            if let Err(w) = std::io::stdout().flush() {
                stdout_failed(&w);
            }
            if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                2
            } else {
                0
            }
        }
        _ => {
            let _ = writeln!(
                std::io::stderr(),
                "amdm: error: {}",
                amdm::vehicle::printable(&one_line(e))
            );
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
