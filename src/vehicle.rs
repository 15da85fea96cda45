//! The vehicle description file → [`crate::model::Beam`]: a general beam
//! (segments, station tables, non-structural mass, point masses, springs),
//! its ends and its axial load, read from TOML or JSON (docs/vehicle-file.md);
//! builds on `model`, `boundary` and `exact`. Its propellant tanks and the
//! settled-liquid rule are in [`tank`], its flight profile (states, their
//! interpolation, a state → its own file) in [`flight`].
//!
//! Every number is read from the file's own text and parsed exactly by
//! [`crate::exact::parse_rational`] (`0.1` is 1/10, `"1/3"` is 1/3): a TOML
//! float or a JSON number is never passed through binary floating point.
//! Every error names the line and the field, and a file is either turned into
//! a whole validated model or refused; nothing is computed on part of one.
//!
//! Nondimensionalisation (Eq. 16 generalised, docs/method.md §7): with the
//! length l, the reference stiffness EI_ref and the reference mass per length
//! ρA_ref, η = x/l, p = EI/EI_ref, q = ρA/ρA_ref, a point mass m is given in
//! ρA_ref·l, a rotary inertia J in ρA_ref·l³, a translational spring k_t in
//! EI_ref/l³, a rotational spring k_r in EI_ref/l, λ1 = ω² ρA_ref l⁴/EI_ref,
//! and a thrust P gives P l²/EI_ref = F·λ2 with F the beam's
//! [`Beam::load_factor`].
//!
//! ```
//! use amdm::vehicle::{Format, VehicleFile};
//! let text = r#"
//! version = 1
//! units = "nondimensional"
//! [[segment]]
//! from = 0
//! to = 1
//! ei = 1
//! rho_a = 1
//! [[attachment]]
//! at = 1
//! mass = 0.5
//! "#;
//! let v = VehicleFile::parse(text, Format::Toml).unwrap();
//! assert_eq!(v.beam().total_mass(), rug::Rational::from((3, 2)));
//! let bad = text.replace("mass = 0.5", "mas = 0.5");
//! let e = VehicleFile::parse(&bad, Format::Toml).unwrap_err().to_string();
//! assert!(e.starts_with("line 11"), "{e}");
//! ```

use crate::boundary::EndCondition;
use crate::error::{AmdmError, Result};
use crate::model::{Attachment, Beam, LoadLaw, NamedStation, RationalPoly, Segment, Taper};
use rug::Rational;
use serde_json::value::RawValue;
use serde_json::{Value, json};
use std::path::Path;
use toml::Spanned;

mod document;
pub mod flight;
mod lower;
mod motion;
mod problem;
pub mod tank;

use document::{Doc, TomlValue, VersionDoc, json_error, toml_error};
use lower::{check_version, lower};
pub use problem::{ProblemOverrides, default_load};

/// The one version of the format this build reads.
pub const FORMAT_VERSION: u32 = 1;
/// Largest file accepted, in bytes.
pub const MAX_FILE_BYTES: u64 = crate::limits::MAX_VEHICLE_FILE_BYTES;
/// Most segments, counting each interval of a station table as one.
pub const MAX_SEGMENTS: usize = crate::limits::MAX_VEHICLE_SEGMENTS;
/// Most attachments (point masses and springs).
pub const MAX_ATTACHMENTS: usize = crate::limits::MAX_VEHICLE_ATTACHMENTS;
/// Most coefficients of one polynomial as given (degree ≤ 15).
pub const MAX_COEFFICIENTS: usize = crate::limits::MAX_VEHICLE_COEFFICIENTS;

/// `text` as it may be printed in a text output: control characters
/// (newline, carriage return, ESC, ...), the Unicode line and paragraph
/// separators and the bidirectional controls are written as escapes (`\n`,
/// `\u{1b}`), and a backslash as `\\`, so a name from a file can neither
/// start a line of its own nor redraw the terminal; other characters are
/// kept.
///
/// ```
/// assert_eq!(amdm::vehicle::printable("a\nmode  1\u{1b}[2J é"), "a\\nmode  1\\u{1b}[2J é");
/// ```
pub fn printable(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        let hidden = matches!(
            c,
            '\u{061c}' | '\u{200e}' | '\u{200f}' | '\u{2028}' | '\u{2029}' | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}'
        );
        if c == '\\' || c.is_control() || hidden {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// The syntax of a vehicle file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// TOML (the documented form).
    Toml,
    /// JSON with the same fields.
    Json,
}

impl Format {
    /// By extension (`.toml`, `.json`), else by content (a first non-blank
    /// `{` is JSON).
    ///
    /// ```
    /// use amdm::vehicle::Format;
    /// use std::path::Path;
    /// assert_eq!(Format::detect(Path::new("a.json"), "version = 1"), Format::Json);
    /// assert_eq!(Format::detect(Path::new("a.txt"), " {\"version\": 1}"), Format::Json);
    /// assert_eq!(Format::detect(Path::new("a"), "version = 1"), Format::Toml);
    /// ```
    pub fn detect(path: &Path, text: &str) -> Format {
        match path.extension().and_then(|e| e.to_str()) {
            Some(e) if e.eq_ignore_ascii_case("json") => Format::Json,
            Some(e) if e.eq_ignore_ascii_case("toml") => Format::Toml,
            _ if text.trim_start().starts_with('{') => Format::Json,
            _ => Format::Toml,
        }
    }
}

/// Units of the numbers in a file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Units {
    /// SI: x in m, EI in N·m², ρA and added mass in kg/m, point masses in kg,
    /// rotary inertia in kg·m², k_t in N/m, k_r in N·m/rad, thrust in N.
    Si,
    /// Already nondimensional: x = η ∈ [0, 1], EI/EI_ref, ρA/ρA_ref, and the
    /// attachments in the units of the module documentation.
    Nondimensional,
}

impl Units {
    /// `si` or `nondimensional`.
    pub fn name(self) -> &'static str {
        match self {
            Units::Si => "si",
            Units::Nondimensional => "nondimensional",
        }
    }
}

/// The scales that make the file nondimensional.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Reference {
    /// l: the beam's length (m in SI; 1 when nondimensional).
    pub length: Rational,
    /// EI_ref (N·m² in SI; 1 when nondimensional); EA_ref (N) or GJ_ref
    /// (N·m²) for axial or torsional motion.
    pub ei: Rational,
    /// ρA_ref (kg/m in SI; 1 when nondimensional); ρI_p,ref (kg·m) for
    /// torsion.
    pub rho_a: Rational,
    /// The motion the references belong to.
    pub motion: crate::model::Motion,
}

impl Reference {
    /// EI_ref/(ρA_ref l⁴) in s⁻² (SI): ω² = λ1 times this, exactly;
    /// EA_ref/(ρA_ref l²) (GJ_ref/(ρI_p,ref l²)) for the second-order motions.
    pub fn frequency_scale(&self) -> Rational {
        let l2 = Rational::from(self.length.square_ref());
        let scale = match self.motion.order() {
            crate::model::Order::Fourth => Rational::from(l2.square_ref()),
            crate::model::Order::Second => l2,
        };
        Rational::from(&self.ei / &self.rho_a) / scale
    }

    /// EI_ref/l² (N in SI): a thrust P is (P l²/EI_ref) times this.
    pub fn force_scale(&self) -> Rational {
        Rational::from(&self.ei / &Rational::from(self.length.square_ref()))
    }
}

/// A thrust magnitude as the file gives it.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Thrust {
    /// The paper's λ2 (Eq. 16).
    Lambda2(Rational),
    /// P l²/(E I_ref).
    LoadOverStiffness(Rational),
    /// P in newtons (SI files).
    Newtons(Rational),
}

/// A parsed, validated vehicle file.
#[derive(Clone, Debug)]
pub struct VehicleFile {
    /// The file's `name`, if any.
    pub name: Option<String>,
    /// The file's units.
    pub units: Units,
    /// l, EI_ref, ρA_ref.
    pub reference: Reference,
    /// End condition at η = 0, if the file sets it.
    pub left: Option<EndCondition>,
    /// End condition at η = 1, if the file sets it.
    pub right: Option<EndCondition>,
    /// The load law, if the file sets `load.law` or `load.at`.
    pub load: Option<LoadLaw>,
    /// The thrust magnitude, if the file sets one.
    pub thrust: Option<Thrust>,
    segments: Vec<Segment>,
    /// The non-structural part of each segment's q (η, ρA_ref), for reports.
    added: Vec<RationalPoly>,
    attachments: Vec<Attachment>,
    /// The named stations: `[[station]]` tables and named attachments, in
    /// the file's order.
    stations: Vec<NamedStation>,
    /// Some when the whole file is one preset cone, wedge or uniform beam in
    /// the reference units: it is then built by [`Beam::preset`], so that its
    /// results are the preset's to the last digit.
    preset: Option<(Taper, Rational)>,
    beam: Beam,
    /// The parts without the tanks' propellant, named (flight states start here).
    dry: tank::Parts,
    /// The `[[tank]]` tables.
    tanks: Vec<tank::Tank>,
    /// The `[[flight]]` states, checked.
    flight: Vec<flight::FlightState>,
    /// Whether `[reference]` sets EI_ref and ρA_ref (else they follow the base).
    fixed_reference: [bool; 2],
    /// The axial and torsional data ([`VehicleFile::for_motion`]).
    second: motion::SecondOrder,
    /// The motion the beam is read for.
    motion: crate::model::Motion,
    /// The sprung attachments (`spring_kt`, `pivot_kr`), nondimensional.
    sprung: Vec<crate::model::SprungAttachment>,
}

impl VehicleFile {
    /// Read `path` (at most [`MAX_FILE_BYTES`]) and parse it; errors name the
    /// line and the field (the caller adds the path).
    ///
    /// # Errors
    ///
    /// [`AmdmError::Description`] at `file` when it cannot be read, is too
    /// large or is not UTF-8; those of [`VehicleFile::parse`].
    pub fn read(path: &Path) -> Result<VehicleFile> {
        let io = |e: std::io::Error| AmdmError::description("file", format!("cannot read: {e}"));
        let meta = std::fs::metadata(path).map_err(io)?;
        if !meta.is_file() {
            return Err(AmdmError::description("file", "not a regular file"));
        }
        if meta.len() > MAX_FILE_BYTES {
            return Err(AmdmError::description_too_large(
                "file",
                format!("{} bytes; the limit is {MAX_FILE_BYTES}", meta.len()),
            ));
        }
        use std::io::Read;
        let mut bytes = Vec::new();
        std::fs::File::open(path)
            .map_err(io)?
            .take(MAX_FILE_BYTES + 1)
            .read_to_end(&mut bytes)
            .map_err(io)?;
        if bytes.len() as u64 > MAX_FILE_BYTES {
            return Err(AmdmError::description_too_large(
                "file",
                format!("the limit is {MAX_FILE_BYTES} bytes"),
            ));
        }
        let text = String::from_utf8(bytes).map_err(|_| AmdmError::description("file", "not UTF-8 text"))?;
        VehicleFile::parse(&text, Format::detect(path, &text))
    }

    /// Parse the text of a vehicle file.
    ///
    /// # Errors
    ///
    /// [`AmdmError::Description`] naming the line and the field of what is
    /// malformed or beyond a limit.
    pub fn parse(text: &str, format: Format) -> Result<VehicleFile> {
        if text.len() as u64 > MAX_FILE_BYTES {
            return Err(AmdmError::description_too_large(
                "file",
                format!("the limit is {MAX_FILE_BYTES} bytes"),
            ));
        }
        match format {
            Format::Toml => {
                let version: VersionDoc<Spanned<TomlValue>> = toml::from_str(text).map_err(|e| toml_error(text, &e))?;
                check_version(version.version.as_ref(), text)?;
                let doc: Doc<Spanned<TomlValue>, Spanned<TomlValue>> =
                    toml::from_str(text).map_err(|e| toml_error(text, &e))?;
                lower(&doc, text)
            }
            Format::Json => {
                let version: VersionDoc<&RawValue> = serde_json::from_str(text).map_err(|e| json_error(&e))?;
                check_version(version.version.as_ref(), text)?;
                let doc: Doc<&RawValue, &RawValue> = serde_json::from_str(text).map_err(|e| json_error(&e))?;
                lower(&doc, text)
            }
        }
    }

    /// The named stations (`[[station]]` and named attachments), η = x/l,
    /// in the file's order; names are unique.
    pub fn stations(&self) -> &[NamedStation] {
        &self.stations
    }

    /// The beam under the file's load law (or the default, thrust at the base).
    pub fn beam(&self) -> &Beam {
        &self.beam
    }

    /// The same beam under `load` (a command line's load law when the file
    /// sets none).
    ///
    /// # Errors
    ///
    /// Those of [`Beam::with_load`].
    pub fn beam_with(&self, load: LoadLaw) -> Result<Beam> {
        let beam = match &self.preset {
            Some((taper, beta)) => Beam::preset(*taper, beta.clone())?.with_load(load),
            None => Beam::from_segments(self.segments.clone(), self.attachments.clone(), load)?.for_motion(self.motion),
        }?;
        if self.sprung.is_empty() {
            Ok(beam)
        } else {
            beam.with_sprung(self.sprung.clone())
        }
    }

    /// λ2 of a thrust on `beam`: λ2 itself, or P l²/(E I_ref) divided by the
    /// beam's load factor (3 M̄ under inertia relief, 1 for an end force).
    /// Newtons need an SI file.
    ///
    /// # Errors
    ///
    /// [`AmdmError::Description`] at `thrust` for newtons on a nondimensional
    /// file.
    pub fn lambda2_of(&self, thrust: &Thrust, beam: &Beam) -> Result<Rational> {
        let pl2 = match thrust {
            Thrust::Lambda2(l) => return Ok(l.clone()),
            Thrust::LoadOverStiffness(x) => x.clone(),
            Thrust::Newtons(p) => {
                if self.units != Units::Si {
                    return Err(AmdmError::description(
                        "thrust",
                        "a thrust in newtons needs a file in SI units (units = \"si\")",
                    ));
                }
                Rational::from(p / &self.reference.force_scale())
            }
        };
        Ok(pl2 / beam.load_factor())
    }

    /// The description of the file for the JSON outputs: units, references,
    /// segments and attachments (exact, nondimensional), load law and ends.
    pub fn describe_json(&self, beam: &Beam) -> Value {
        let r = &self.reference;
        let poly = |p: &[Rational]| p.iter().map(|c| c.to_string()).collect::<Vec<_>>();
        let mut reference = json!({
            "length": r.length.to_string(),
            "ei": r.ei.to_string(),
            "rho_a": r.rho_a.to_string(),
        });
        if self.units == Units::Si {
            reference["units"] = json!({"length": "m", "ei": "N m^2", "rho_a": "kg/m"});
            reference["frequency_scale_per_s2"] = json!(r.frequency_scale().to_string());
            reference["force_scale_n"] = json!(r.force_scale().to_string());
        }
        let mut v = json!({
            "format_version": FORMAT_VERSION,
            "motion": self.motion.name(),
            "name": self.name,
            "units": self.units.name(),
            "reference": reference,
            "nondimensional": match self.motion {
                crate::model::Motion::Bending => "eta = x/l, p = EI/EI_ref, q = rhoA/rhoA_ref, m in rhoA_ref l, J in rhoA_ref l^3, kt in EI_ref/l^3, kr in EI_ref/l, lambda1 = omega^2 rhoA_ref l^4/EI_ref, P l^2/EI_ref = load_factor * lambda2",
                crate::model::Motion::Axial => "eta = x/l, p = EA/EA_ref (reference.ei), q = rhoA/rhoA_ref, m in rhoA_ref l, kt = ka in EA_ref/l, lambda1 = omega^2 rhoA_ref l^2/EA_ref",
                crate::model::Motion::Torsion => "eta = x/l, p = GJ/GJ_ref (reference.ei), q = rhoIp/rhoIp_ref (reference.rho_a), m = torsional inertia in rhoIp_ref l, kt = ktheta in GJ_ref/l, lambda1 = omega^2 rhoIp_ref l^2/GJ_ref",
            },
            "load": beam.load().describe(),
            "load_factor": beam.load_factor().to_string(),
            "total_mass": beam.total_mass().to_string(),
            "segments": self.segments.iter().zip(&self.added).map(|(s, a)| json!({
                "eta": [s.start.to_string(), s.end.to_string()],
                "p": poly(&s.stiffness),
                "q": poly(&s.mass),
                "added_q": poly(a),
            })).collect::<Vec<_>>(),
            "attachments": self.attachments.iter().map(|a| json!({
                "eta": a.at.to_string(),
                "mass": a.mass.to_string(),
                "rotary_inertia": a.rotary_inertia.to_string(),
                "kt": a.kt.to_string(),
                "kr": a.kr.to_string(),
            })).collect::<Vec<_>>(),
        });
        if !self.sprung.is_empty() {
            v["sprung_attachments"] = json!(
                self.sprung
                    .iter()
                    .map(|s| match &s.kind {
                        crate::model::SprungKind::Translational { k } => json!({
                            "eta": s.at.to_string(),
                            "mass": s.mass.to_string(),
                            "spring_kt": k.to_string(),
                        }),
                        crate::model::SprungKind::Pivoting {
                            kr,
                            cg_offset,
                            inertia_cg,
                        } => json!({
                            "eta": s.at.to_string(),
                            "mass": s.mass.to_string(),
                            "pivot_kr": kr.to_string(),
                            "cg_offset": cg_offset.to_string(),
                            "inertia_cg": inertia_cg.to_string(),
                        }),
                    })
                    .collect::<Vec<_>>()
            );
        }
        v
    }

    fn counts(&self) -> String {
        let plural = |n: usize, what: &str| format!("{n} {what}{}", if n == 1 { "" } else { "s" });
        let sprung = if self.sprung.is_empty() {
            String::new()
        } else {
            format!(" and {} sprung", self.sprung.len())
        };
        format!(
            "{}, {}{sprung}",
            plural(self.segments.len(), "segment"),
            plural(self.attachments.len(), "attachment")
        )
    }

    /// One line for the text outputs: the units and the references.
    pub fn describe_text(&self) -> String {
        let r = &self.reference;
        // the name as printable text (the JSON escapes it by itself)
        let name = self
            .name
            .as_deref()
            .map(|n| format!("{}: ", printable(n)))
            .unwrap_or_default();
        use crate::model::Motion;
        match (self.units, self.motion) {
            (Units::Si, Motion::Axial) => format!(
                "{name}{}; SI units, axial, l = {} m, EA_ref = {} N, ρA_ref = {} kg/m (λ1 = ω² ρA_ref l²/EA_ref)",
                self.counts(),
                r.length,
                r.ei,
                r.rho_a
            ),
            (Units::Si, Motion::Torsion) => format!(
                "{name}{}; SI units, torsion, l = {} m, GJ_ref = {} N·m², ρI_p,ref = {} kg·m (λ1 = ω² ρI_p,ref l²/GJ_ref)",
                self.counts(),
                r.length,
                r.ei,
                r.rho_a
            ),
            (Units::Si, Motion::Bending) => format!(
                "{name}{}; SI units, l = {} m, EI_ref = {} N·m², ρA_ref = {} kg/m (λ1 = ω² ρA_ref l⁴/EI_ref)",
                self.counts(),
                r.length,
                r.ei,
                r.rho_a
            ),
            (Units::Nondimensional, _) => format!(
                "{name}{}; nondimensional (x = η, EI and ρA in the file's EI_ref and ρA_ref)",
                self.counts()
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const UNIFORM: &str = "version = 1\nunits = \"nondimensional\"\n[[segment]]\nfrom = 0\nto = 1\nei = 1\nrho_a = 1\n";

    #[test]
    fn toml_floats_are_exact() {
        let t = UNIFORM.replace("ei = 1", "ei = [1, -0.1]");
        let v = VehicleFile::parse(&t, Format::Toml).unwrap();
        assert_eq!(v.beam().stiffness(), &[Rational::from(1), Rational::from((-1, 10))]);
    }

    #[test]
    fn json_numbers_are_exact_and_located() {
        let j = r#"{"version": 1, "units": "nondimensional",
"segment": [{"from": 0, "to": 1, "ei": [1, -0.1], "rho_a": "1"}]}"#;
        let v = VehicleFile::parse(j, Format::Json).unwrap();
        assert_eq!(v.beam().stiffness()[1], Rational::from((-1, 10)));
        let bad = j.replace("-0.1", "\"x\"");
        let e = VehicleFile::parse(&bad, Format::Json).unwrap_err().to_string();
        assert!(e.starts_with("line 2, segment[1].ei[1]"), "{e}");
    }

    #[test]
    fn table_is_piecewise_linear() {
        let t = "version = 1\nunits = \"nondimensional\"\n[[segment]]\ntable = [[0, 1, 1], [0.5, 2, 1], [1, 1, 3]]\n";
        let v = VehicleFile::parse(t, Format::Toml).unwrap();
        let s = &v.segments;
        assert_eq!(s.len(), 2);
        assert_eq!(s[0].stiffness, vec![Rational::from(1), Rational::from(2)]);
        assert_eq!(s[1].stiffness, vec![Rational::from(3), Rational::from(-2)]);
        assert_eq!(s[1].mass, vec![Rational::from(-1), Rational::from(4)]);
    }
}
