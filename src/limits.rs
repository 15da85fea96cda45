//! Every limit on a request, in one place.
//!
//! Each limit keeps the largest accepted request of its kind within minutes
//! at most on one core and within a few hundred megabytes (the measured times
//! are in the README's "Limits" section); a request beyond a limit is refused
//! before any work, with the limit in the message. The other modules refer to
//! these constants, and `amdm --help` prints [`summary`].

/// Largest truncation order n of the plain AMDM series (`--terms`,
/// `--max-terms` with `--uncertified`, `convergence --to`, `mode --max-terms`).
pub const MAX_TERMS: usize = 1000;

/// Largest order of one re-expansion step on the certified path (also its
/// default, `certify::DEFAULT_MAX_STEP_TERMS`): 1000 certified digits of the
/// rocket need about 1030 terms per step at 3400 bits. A step holds
/// n·4·(c + 1) coefficients of prec bits, c the λ1-degree: at this cap,
/// 3400 bits and c = 5 (the local models of 1000 digits) about 15 MB
/// (`solve --digits 1000` peaks at 15 MB resident).
pub const MAX_STEP_TERMS: usize = 1400;

/// Largest number of significant digits of the plain AMDM series.
pub const MAX_DIGITS: u32 = 1000;

/// Largest number of significant digits of a certified result (solve, mode,
/// sweep; critical: [`MAX_CRITICAL_DIGITS`]; a mode shape: [`MAX_MODE_DIGITS`]): `solve --digits 1000` takes about 9 s (three modes) and
/// `solve --modes 24 --digits 1000` 116 s (CPU seconds on the reference
/// machine), within 18 MB.
pub const MAX_CERTIFIED_DIGITS: u32 = 1000;

/// Largest number of significant digits of a critical thrust (`critical
/// --digits`): its scan proves many spectra at those digits, so `critical
/// --digits 300` takes 68 s (CPU seconds on the reference machine) and 1000
/// digits did not finish within the default time limit.
pub const MAX_CRITICAL_DIGITS: u32 = 300;

/// Largest number of modes of one request (solve, convergence, sweep,
/// critical): `solve --modes 24` takes 0.8 s and `solve --modes 24 --digits
/// 1000` 116 s (CPU seconds on the reference machine), within 18 MB.
pub const MAX_MODES: usize = 24;

/// The highest mode number of `mode --mode`: the shape comes from the plain
/// series, which for the rocket finds 22 positive roots at most (`mode --mode
/// 24` stopped there even with `--max-terms 1000`); `mode --mode 20` takes
/// 4.7 s within 34 MB.
pub const MAX_MODE_NUMBER: usize = 20;

/// Largest |λ2| of any thrust (`--thrust`, the sweep's ends, `critical
/// --max-thrust`): the order the series needs grows with |λ2| (`solve
/// --thrust 1000` takes 0.5 s, 6 s before Aberth stopped at the rounding
/// level, and `--thrust -10000` took 141 s).
pub const MAX_THRUST: u32 = 1000;

/// Smallest positive end of the critical-thrust search window.
pub const MIN_CRITICAL_WINDOW: (u32, u32) = (1, 100);

/// Largest number of bits of the numerator and of the denominator of any
/// rational input (α, β, λ2, spring stiffnesses, ε, dimensional values):
/// every exact coefficient of the series grows with them.
pub const MAX_INPUT_BITS: u32 = 128;

/// Largest number of bits of the numerator and of the denominator of the
/// taper parameter (`--alpha`, `--beta`) within 2^-64 of the sharp tip
/// (1 − β < 2^-64; elsewhere [`MAX_INPUT_BITS`]), about 451 decimal digits:
/// there the near-sharp tip's Frobenius expansion (docs/method.md §5.9) solves
/// it at a cost that hardly grows with the bits (`--alpha 1e-450`, 5 modes at
/// 30 digits: 0.4 s), while a long generic β slows every re-expansion step
/// (`--beta 1e-450`: 42 s, and no mode certified).
pub const MAX_TAPER_BITS: u32 = 1500;

/// Largest number of bits of a tolerance (`convergence --epsilon`), which
/// is only compared, never enters the series.
pub const MAX_TOLERANCE_BITS: u32 = 4096;

/// Largest dynamic range of a general beam: the ratio of the largest to the
/// smallest stiffness, and of mass per length, along the beam, and of a point
/// mass or rotary inertia to the beam's own mass.  The determinant cancels
/// over bits that grow with it: a point mass of 10^12 beam masses takes 5 s
/// and 113 MB (3 modes, 20 digits), 10^15 took 982 MB and found no
/// eigenvalue, 10^38 asked GMP for more than 4 GB.
pub const MAX_DYNAMIC_RANGE: u64 = 1_000_000_000_000;

/// Largest ratio of mass per length to stiffness, either way, at any
/// segment's end (in the reference units): the eigenvalues scale like its
/// inverse, and the proof's λ1 range stays within 2^-64…2^64.
pub const MAX_MASS_STIFFNESS_RATIO: u64 = 1_000_000_000_000_000_000;

/// Most bytes the Taylor models of one re-expansion step may hold (1 GiB): a
/// step whose order would pass it stops with the reason
/// (`certify::ModelFailure::MemoryLimit`), so no accepted request grows
/// past about twice this.  The default holds about 10 kB per order.
pub const MAX_MODEL_BYTES: usize = 1 << 30;

/// Longest text of one numeric input.
pub const MAX_INPUT_CHARS: usize = 1000;

/// Largest decimal exponent written in a number (`1e-300`).
pub const MAX_EXPONENT: i64 = 10_000;

/// Largest span `--to − --from` of a convergence study.
pub const MAX_CONVERGENCE_ROWS: usize = 400;

/// Largest order of the bivariate determinant D_n(λ1, λ2) (its size grows
/// like n³).
pub const MAX_BIVARIATE_TERMS: usize = 120;

/// Largest number of grid points of a mode shape (`--samples`).
pub const MAX_SAMPLES: usize = 100_000;

/// Largest product of the grid points and the digits of a mode shape
/// (`mode --samples` × `--digits`): every sample holds φ̄, φ̄′ and φ̄″ to
/// the digits, so time, memory and the export's size grow with the product
/// (at 10⁸, `--samples 100000 --digits 1000 --export json` took 142 s and
/// 631 MB and wrote 94 MB). At this limit `mode --taper uniform --mode 1
/// --terms 100 --digits 300 --samples 33333 --export json` takes 3.7 s
/// within 101 MB and writes 31 MB, and `--digits 100 --samples 100000`
/// 7.1 s within 139 MB, writing 34 MB.
pub const MAX_SAMPLE_DIGITS: u64 = 10_000_000;

/// Largest number of significant digits of a mode shape (`mode --digits`):
/// the shape's series are exact rationals at a λ1 of the digits' bits, so
/// memory grows with the digits times the orders: at 300 digits the sharp
/// tip's shape takes 82 s within 483 MB and `mode --taper uniform --mode 1
/// --terms 1000` 42 s within 1.32 GB; at 1000 digits the sharp tip passed
/// 0.9 GB and was still running after 120 s, `--terms 1000` more.
pub const MAX_MODE_DIGITS: u32 = 300;

/// `mode --samples` × `--digits` ≤ [`MAX_SAMPLE_DIGITS`], and `--digits` ≤
/// [`MAX_MODE_DIGITS`].
///
/// ```
/// assert!(amdm::limits::check_shape_request(10_000, 300).is_ok());
/// assert!(amdm::limits::check_shape_request(100_000, 300).is_err());
/// assert!(amdm::limits::check_shape_request(2, 1000).is_err());
/// ```
///
/// # Errors
///
/// [`AmdmError::LimitExceeded`](crate::error::AmdmError::LimitExceeded) for
/// the digits or the samples beyond their limit.
pub fn check_shape_request(samples: usize, digits: u32) -> crate::error::Result<()> {
    use crate::error::{AmdmError, Message, Parameter};
    if digits > MAX_MODE_DIGITS {
        return Err(AmdmError::limit_exceeded(
            Parameter::Digits,
            format!("a mode shape takes at most {MAX_MODE_DIGITS} digits (its exact series grow with the digits)"),
        ));
    }
    let product = samples as u64 * u64::from(digits);
    if product > MAX_SAMPLE_DIGITS {
        return Err(AmdmError::limit_exceeded(
            Parameter::Samples,
            Message::default()
                .name(Parameter::Samples)
                .then(" × ")
                .name(Parameter::Digits)
                .then(format!(
                    " = {samples} × {digits} = {product} is above the limit of {MAX_SAMPLE_DIGITS} (every sample holds the shape to the digits)"
                )),
        ));
    }
    Ok(())
}

/// Largest number of steps of a sweep.
pub const MAX_SWEEP_STEPS: usize = 200;

/// Most states of a flight whose margins are asked (`flight --margins`):
/// each is a critical-thrust search of seconds.
pub const MAX_MARGIN_STATES: usize = 51;

/// Largest number of α values of `critical --alphas`.
pub const MAX_ALPHAS: usize = 10;

/// Wall time after which a request is stopped unless `--time-limit` says
/// otherwise (seconds).
pub const DEFAULT_TIME_LIMIT_SECONDS: u64 = 300;

/// Measured cost of one order n of a convergence study, in seconds per n²
/// (`convergence --from 100 --to 200` took 75 s on the reference machine, 2
/// cores shared with other builds; Σ n² = 2.35·10⁶): what
/// [`plain_series_seconds`] estimates a study from.
pub const PLAIN_SERIES_SECONDS_PER_ORDER_SQUARED: f64 = 3.2e-5;

/// Estimated wall time in seconds of solving the plain series at each order
/// in `orders` (a convergence study), for refusing before the work a study
/// that cannot finish within the time limit. A timing estimate only: it
/// never enters a computed value.
///
/// ```
/// let t = amdm::limits::plain_series_seconds(600..=999);
/// assert!(t > 1000.0);
/// ```
pub fn plain_series_seconds(orders: std::ops::RangeInclusive<usize>) -> f64 {
    orders.map(|n| (n * n) as f64).sum::<f64>() * PLAIN_SERIES_SECONDS_PER_ORDER_SQUARED
}

/// Largest `--time-limit` (seconds; one day).
pub const MAX_TIME_LIMIT_SECONDS: u64 = 86_400;

/// Largest vehicle file (`--beam`), in bytes.
pub const MAX_VEHICLE_FILE_BYTES: u64 = 1 << 20;

/// Most segments of a vehicle file, counting each interval of a station
/// table as one.
pub const MAX_VEHICLE_SEGMENTS: usize = 64;

/// Most attachments (point masses and springs) of a vehicle file.
pub const MAX_VEHICLE_ATTACHMENTS: usize = 64;

/// Most sprung attachments on one beam ([`crate::model::Beam::with_sprung`]):
/// the bordered determinant of docs/method.md §7.6 has 2 + s rows and is
/// expanded over the subsets of its rows, 2^(2+s) minors.
pub const MAX_SPRUNG_ATTACHMENTS: usize = 8;

/// Most coefficients of one polynomial in a vehicle file (degree ≤ 15).
pub const MAX_VEHICLE_COEFFICIENTS: usize = 16;

/// Most `[[tank]]`s in a vehicle file.
pub const MAX_VEHICLE_TANKS: usize = 32;

/// Most `[[flight]]` states in a vehicle file.
pub const MAX_FLIGHT_STATES: usize = 200;

/// Longest file name of an output (bytes; the usual `NAME_MAX`).
pub const MAX_FILE_NAME_BYTES: usize = 255;

/// The limits as printed at the end of `amdm --help`.
///
/// ```
/// assert!(amdm::limits::summary().contains("--modes"));
/// ```
pub fn summary() -> String {
    let (wn, wd) = MIN_CRITICAL_WINDOW;
    let rows = [
        ("--modes".to_string(), format!("≤ {MAX_MODES}")),
        ("--mode".to_string(), format!("≤ {MAX_MODE_NUMBER}")),
        (
            "--digits".into(),
            if MAX_DIGITS > MAX_CERTIFIED_DIGITS {
                format!("≤ {MAX_CERTIFIED_DIGITS} certified, ≤ {MAX_DIGITS} with --terms/--uncertified")
            } else {
                format!("≤ {MAX_CERTIFIED_DIGITS}, certified or with --terms/--uncertified")
            },
        ),
        ("critical --digits".into(), format!("≤ {MAX_CRITICAL_DIGITS}")),
        (
            "--terms, --max-terms".into(),
            format!("≤ {MAX_TERMS} (series order); ≤ {MAX_STEP_TERMS} per certified step"),
        ),
        ("--thrust, sweep ends".into(), format!("|λ2| ≤ {MAX_THRUST}")),
        ("critical --max-thrust".into(), format!("{wn}/{wd} ≤ B ≤ {MAX_THRUST}")),
        (
            "every number".into(),
            format!("numerator, denominator ≤ {MAX_INPUT_BITS} bits; ≤ {MAX_INPUT_CHARS} characters"),
        ),
        (
            "--alpha, --beta".into(),
            format!("≤ {MAX_TAPER_BITS} bits within 2^-64 of the sharp tip (1 − β < 2^-64)"),
        ),
        (
            "convergence".into(),
            format!("--to − --from + 1 ≤ {MAX_CONVERGENCE_ROWS} rows"),
        ),
        (
            "determinant --bivariate".into(),
            format!("--terms ≤ {MAX_BIVARIATE_TERMS}"),
        ),
        ("sweep --steps".into(), format!("≤ {MAX_SWEEP_STEPS}")),
        ("critical --alphas".into(), format!("≤ {MAX_ALPHAS} values")),
        ("flight --margins".into(), format!("≤ {MAX_MARGIN_STATES} states")),
        (
            "mode --samples".into(),
            format!("≤ {MAX_SAMPLES}; --samples × --digits ≤ {MAX_SAMPLE_DIGITS}; mode --digits ≤ {MAX_MODE_DIGITS}"),
        ),
        (
            "--beam FILE".into(),
            format!(
                "≤ {} KiB, ≤ {MAX_VEHICLE_SEGMENTS} segments, ≤ {MAX_VEHICLE_ATTACHMENTS} attachments, degree ≤ {}, ≤ {MAX_VEHICLE_TANKS} tanks, ≤ {MAX_FLIGHT_STATES} flight states",
                MAX_VEHICLE_FILE_BYTES / 1024,
                MAX_VEHICLE_COEFFICIENTS - 1
            ),
        ),
        (
            "--beam dynamic range".into(),
            format!(
                "EI, ρA ratios along the beam and point mass, inertia over the beam's mass ≤ {:.0e}; ρA/EI ≤ {:.0e} either way",
                MAX_DYNAMIC_RANGE as f64, MAX_MASS_STIFFNESS_RATIO as f64
            ),
        ),
        (
            "--time-limit".into(),
            format!("default {DEFAULT_TIME_LIMIT_SECONDS} s, at most {MAX_TIME_LIMIT_SECONDS} s of wall time"),
        ),
    ];
    let mut s = String::from("Limits (a request beyond one is refused before any work, exit 2):\n");
    for (what, limit) in rows {
        s.push_str(&format!("  {what:<25}  {limit}\n"));
    }
    s.push_str(
        "Exit codes: 0 done; 1 an output could not be written; 2 a bad or too large request;\n  \
         3 not certified (solve --require-certified); 141 standard output closed by its reader.",
    );
    s
}

/// |λ2| ≤ [`MAX_THRUST`] for a thrust given as `parameter` (λ2, P l²/(E I),
/// newtons, a sweep's end): the order the series needs grows with |λ2|.
///
/// ```
/// use amdm::error::Parameter;
/// use rug::Rational;
/// assert!(amdm::limits::check_thrust(&Rational::from(-1000), Parameter::Thrust).is_ok());
/// let e = amdm::limits::check_thrust(&Rational::from(1001), Parameter::Thrust).unwrap_err();
/// assert!(e.to_string().starts_with("λ2: |λ2| = 1001 is above the limit of 1000"), "{e}");
/// ```
///
/// # Errors
///
/// [`AmdmError::LimitExceeded`](crate::error::AmdmError::LimitExceeded) for
/// `parameter` when |λ2| is above the limit.
pub fn check_thrust(lambda2: &rug::Rational, parameter: crate::error::Parameter) -> crate::error::Result<()> {
    let magnitude = rug::Rational::from(lambda2.abs_ref());
    if magnitude > MAX_THRUST {
        // exact when whole, else to the nearest integer (it is above 1000)
        let shown = if *magnitude.denom() == 1 {
            format!("= {}", magnitude.numer())
        } else {
            format!("≈ {}", magnitude.clone().round().numer())
        };
        return Err(crate::error::AmdmError::limit_exceeded(
            parameter,
            format!(
                "|λ2| {shown} is above the limit of {MAX_THRUST} (the series about η = 0 needs ever more terms as |λ2| grows)"
            ),
        ));
    }
    Ok(())
}

/// The size of a taper parameter given as `parameter` ([`Parameter::Alpha`]
/// or [`Parameter::Beta`], `value` being α or β): at most [`MAX_INPUT_BITS`]
/// bits in its numerator and denominator, or [`MAX_TAPER_BITS`] within 2^-64
/// of the sharp tip (1 − β = α < 2^-64), where the near-sharp tip's
/// expansion solves it at a cost that hardly grows with the bits.
///
/// [`Parameter::Alpha`]: crate::error::Parameter::Alpha
/// [`Parameter::Beta`]: crate::error::Parameter::Beta
///
/// ```
/// use amdm::error::Parameter;
/// use rug::{Integer, Rational};
/// let long = Rational::from((1, Integer::from(1) << 300u32));
/// assert!(amdm::limits::check_taper(&long, Parameter::Alpha).is_ok()); // near the tip
/// assert!(amdm::limits::check_taper(&long, Parameter::Beta).is_err());
/// ```
///
/// # Errors
///
/// [`AmdmError::LimitExceeded`](crate::error::AmdmError::LimitExceeded) for
/// `parameter` when the value is too long.
pub fn check_taper(value: &rug::Rational, parameter: crate::error::Parameter) -> crate::error::Result<()> {
    use rug::{Integer, Rational};
    let bits = value.numer().significant_bits().max(value.denom().significant_bits());
    let gap = if parameter == crate::error::Parameter::Alpha {
        value.clone()
    } else {
        Rational::from(1) - value
    };
    let near_tip = gap >= 0 && gap < Rational::from((1, Integer::from(1) << 64u32));
    let limit = if near_tip { MAX_TAPER_BITS } else { MAX_INPUT_BITS };
    if bits > limit {
        return Err(crate::error::AmdmError::limit_exceeded(
            parameter,
            format!(
                "the value needs {bits} bits in its numerator or denominator; the limit is {MAX_INPUT_BITS} bits (about {} digits), or {MAX_TAPER_BITS} bits (about {} digits) within 2^-64 of the sharp tip (1 − β < 2^-64)",
                MAX_INPUT_BITS * 30103 / 100000,
                MAX_TAPER_BITS * 30103 / 100000
            ),
        ));
    }
    Ok(())
}

/// The limits both solvers share: 1 ≤ modes ≤ [`MAX_MODES`] and digits ≥ 1.
///
/// # Errors
///
/// [`AmdmError::Invalid`](crate::error::AmdmError::Invalid) for no mode or
/// no digit, [`AmdmError::LimitExceeded`](crate::error::AmdmError::LimitExceeded)
/// for too many modes.
pub fn check_modes_and_digits(modes: usize, digits: u32) -> crate::error::Result<()> {
    use crate::error::{AmdmError, Parameter};
    if modes == 0 {
        return Err(AmdmError::invalid(Parameter::Modes, "must be at least 1"));
    }
    if modes > MAX_MODES {
        return Err(AmdmError::limit_exceeded(
            Parameter::Modes,
            format!("at most {MAX_MODES} modes"),
        ));
    }
    if digits == 0 {
        return Err(AmdmError::invalid(Parameter::Digits, "must be at least 1"));
    }
    Ok(())
}
