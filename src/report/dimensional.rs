//! ω (rad/s) and f (Hz) beside Ω, for `solve` and `mode` with the dimensional
//! flags (the conversion itself is [`crate::units`]).

use crate::modes::SolvedMode;
use crate::report::decimal;
use crate::roots::precision_for;
use crate::units::{Frequency, PhysicalBeam};
use rug::float::Round;
use serde_json::{Value, json};

/// The frequencies of one mode (enclosures at the working precision of
/// `digits`).
pub fn frequency_of(beam: &PhysicalBeam, m: &SolvedMode, digits: u32) -> Frequency {
    beam.frequencies(&m.bounds.omega_lo, &m.bounds.omega_hi, precision_for(digits))
}

fn mid(lo: &rug::Float, hi: &rug::Float, digits: u32) -> String {
    decimal(&crate::report::midpoint(lo, hi), digits, Round::Nearest)
}

/// The `dimensional` object of the JSON: the inputs, the units and, per mode,
/// ω and f with outward-rounded bounds.
///
/// ```
/// use amdm::report::dimensional::dimensional_json;
/// use amdm::units::{PhysicalBeam, Section};
/// use rug::Rational;
/// let b = PhysicalBeam::new(Rational::from(1), Rational::from(1), Rational::from(1),
///     Section::Square { side: Rational::from(1) }).unwrap();
/// let v = dimensional_json(&b, &[], 6);
/// assert_eq!(v["units"]["omega"], "rad/s");
/// ```
pub fn dimensional_json(beam: &PhysicalBeam, modes: &[SolvedMode], digits: u32) -> Value {
    json!({
        "units": {
            "length": "m",
            "youngs_modulus": "Pa",
            "density": "kg/m^3",
            "area": "m^2",
            "second_moment": "m^4",
            "omega": "rad/s",
            "frequency": "Hz",
        },
        "beam": beam.describe(),
        "modes": modes.iter().map(|m| {
            let f = frequency_of(beam, m, digits);
            json!({
                "index": m.index,
                "omega_rad_per_s": mid(&f.omega_lo, &f.omega_hi, digits),
                "omega_rad_per_s_lower": decimal(&f.omega_lo, digits + 5, Round::Down),
                "omega_rad_per_s_upper": decimal(&f.omega_hi, digits + 5, Round::Up),
                "frequency_hz": mid(&f.hertz_lo, &f.hertz_hi, digits),
                "frequency_hz_lower": decimal(&f.hertz_lo, digits + 5, Round::Down),
                "frequency_hz_upper": decimal(&f.hertz_hi, digits + 5, Round::Up),
            })
        }).collect::<Vec<_>>(),
    })
}

/// The readable block printed after the `solve` table.
pub fn dimensional_table(beam: &PhysicalBeam, modes: &[SolvedMode], digits: u32) -> String {
    let d = beam.describe();
    let mut out = format!(
        "dimensional: l = {} m, E = {} Pa, ρ = {} kg/m³, I0/A0 = {} m² (section: {}); ω = Ω·√(E I0/(ρ A0 l⁴)), f = ω/2π\n",
        beam.length,
        beam.youngs_modulus,
        beam.density,
        beam.section.inertia_over_area(),
        d["section"]["kind"].as_str().unwrap_or("")
    );
    let w = digits as usize + 2;
    out.push_str(&format!(
        "{:>4}  {:<w$}  {:<w$}  {:<w$}\n",
        "mode", "Ω", "ω [rad/s]", "f [Hz]"
    ));
    for m in modes {
        let f = frequency_of(beam, m, digits);
        out.push_str(&format!(
            "{:>4}  {:<w$}  {:<w$}  {:<w$}\n",
            m.index,
            mid(&m.bounds.omega_lo, &m.bounds.omega_hi, digits),
            mid(&f.omega_lo, &f.omega_hi, digits),
            mid(&f.hertz_lo, &f.hertz_hi, digits),
        ));
    }
    out
}
