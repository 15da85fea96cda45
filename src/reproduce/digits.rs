//! How many digits of a printed value agree with amdm's.

use crate::exact::parse_rational;
use crate::report::decimal;
use rug::Float;
use rug::float::Round;

/// Significant digits in a printed decimal (leading zeros do not count).
///
/// ```
/// use amdm::reproduce::digits::significant_digits;
/// assert_eq!(significant_digits("120.9030"), 7);
/// assert_eq!(significant_digits("0.0050"), 2);
/// ```
pub fn significant_digits(printed: &str) -> u32 {
    printed
        .chars()
        .filter(char::is_ascii_digit)
        .skip_while(|c| *c == '0')
        .count() as u32
}

/// The number of significant digits in which a printed value agrees with
/// amdm's: ⌊−log10(|printed − amdm| / |amdm|)⌋, at most the printed digits,
/// and all of them when the printed value is amdm's rounded to its decimals.
/// `None` when `printed` is not a decimal number.
///
/// ```
/// use amdm::reproduce::digits::agreeing_digits;
/// use rug::Float;
/// // the third root of cos x cosh x = 1, squared, is 120.90339…
/// let ours = Float::with_val(64, Float::parse("120.903391727").unwrap());
/// assert_eq!(agreeing_digits("120.9034", &ours), Some(7)); // correctly rounded
/// assert_eq!(agreeing_digits("120.9030", &ours), Some(5)); // off by 3.9 units of the last place
/// assert_eq!(agreeing_digits("121.0452", &ours), Some(2));
/// ```
pub fn agreeing_digits(printed: &str, ours: &Float) -> Option<u32> {
    let p = parse_rational(printed, crate::error::Parameter::Digits).ok()?;
    let sig = significant_digits(printed);
    let decimals = printed.split_once('.').map_or(0, |(_, d)| d.len());
    let int_digits = decimal(ours, 40, Round::Nearest).split('.').next().unwrap_or("").len();
    if decimal(ours, (int_digits + decimals) as u32, Round::Nearest) == printed {
        return Some(sig);
    }
    let prec = 64;
    let diff = Float::with_val(prec, Float::with_val(prec, &p) - ours).abs();
    let rel = Float::with_val(prec, &diff / Float::with_val(prec, ours.abs_ref()));
    let d = Float::with_val(prec, -rel.log10()).floor();
    Some(d.to_i32_saturating().unwrap_or(0).clamp(0, sig as i32) as u32)
}
