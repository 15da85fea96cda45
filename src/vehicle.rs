//! The vehicle description file → [`crate::model::Beam`]: a general beam
//! (segments, station tables, non-structural mass, point masses, springs),
//! its ends and its axial load, read from TOML or JSON (docs/vehicle-file.md);
//! builds on `model`, `boundary` and `exact`.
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
use crate::error::{AmdmError, Parameter, Result};
use crate::exact::parse_rational;
use crate::model::{Attachment, Beam, LoadLaw, RationalPoly, Segment, Taper, ThrustAt, positive_on};
use crate::poly::compose_affine;
use rug::Rational;
use serde::Deserialize;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde_json::value::RawValue;
use serde_json::{Value, json};
use std::fmt;
use std::path::Path;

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
    /// EI_ref (N·m² in SI; 1 when nondimensional).
    pub ei: Rational,
    /// ρA_ref (kg/m in SI; 1 when nondimensional).
    pub rho_a: Rational,
}

impl Reference {
    /// EI_ref/(ρA_ref l⁴) in s⁻² (SI): ω² = λ1 times this, exactly.
    pub fn frequency_scale(&self) -> Rational {
        let l2 = Rational::from(self.length.square_ref());
        let l4 = Rational::from(l2.square_ref());
        Rational::from(&self.ei / &self.rho_a) / l4
    }

    /// EI_ref/l² (N in SI): a thrust P is (P l²/EI_ref) times this.
    pub fn force_scale(&self) -> Rational {
        Rational::from(&self.ei / &Rational::from(self.length.square_ref()))
    }
}

/// A thrust magnitude as the file gives it.
#[derive(Clone, Debug, PartialEq, Eq)]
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
    /// Some when the whole file is one preset cone, wedge or uniform beam in
    /// the reference units: it is then built by [`Beam::preset`], so that its
    /// results are the preset's to the last digit.
    preset: Option<(Taper, Rational)>,
    beam: Beam,
}

impl VehicleFile {
    /// Read `path` (at most [`MAX_FILE_BYTES`]) and parse it; errors name the
    /// line and the field (the caller adds the path).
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

    /// The beam under the file's load law (or the default, thrust at the base).
    pub fn beam(&self) -> &Beam {
        &self.beam
    }

    /// The same beam under `load` (a command line's load law when the file
    /// sets none).
    pub fn beam_with(&self, load: LoadLaw) -> Result<Beam> {
        match &self.preset {
            Some((taper, beta)) => Beam::preset(*taper, beta.clone())?.with_load(load),
            None => Beam::from_segments(self.segments.clone(), self.attachments.clone(), load),
        }
    }

    /// λ2 of a thrust on `beam`: λ2 itself, or P l²/(E I_ref) divided by the
    /// beam's load factor (3 M̄ under inertia relief, 1 for an end force).
    /// Newtons need an SI file.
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
        json!({
            "format_version": FORMAT_VERSION,
            "name": self.name,
            "units": self.units.name(),
            "reference": reference,
            "nondimensional": "eta = x/l, p = EI/EI_ref, q = rhoA/rhoA_ref, m in rhoA_ref l, J in rhoA_ref l^3, kt in EI_ref/l^3, kr in EI_ref/l, lambda1 = omega^2 rhoA_ref l^4/EI_ref, P l^2/EI_ref = load_factor * lambda2",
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
        })
    }

    fn counts(&self) -> String {
        let plural = |n: usize, what: &str| format!("{n} {what}{}", if n == 1 { "" } else { "s" });
        format!(
            "{}, {}",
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
        match self.units {
            Units::Si => format!(
                "{name}{}; SI units, l = {} m, EI_ref = {} N·m², ρA_ref = {} kg/m (λ1 = ω² ρA_ref l⁴/EI_ref)",
                self.counts(),
                r.length,
                r.ei,
                r.rho_a
            ),
            Units::Nondimensional => format!(
                "{name}{}; nondimensional (x = η, EI and ρA in the file's EI_ref and ρA_ref)",
                self.counts()
            ),
        }
    }
}

// ---------------------------------------------------------------------------
// The document as serde reads it.  Scalars are `N`, polynomials `P`: for TOML
// spanned values whose literal is re-read from the source, for JSON raw values
// borrowed from the source (so both keep their text and their position).

#[derive(Deserialize)]
struct VersionDoc<N> {
    version: Option<N>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Doc<N, P> {
    #[allow(dead_code)]
    version: N,
    units: N,
    name: Option<N>,
    #[allow(dead_code)]
    description: Option<N>,
    reference: Option<ReferenceDoc<N>>,
    ends: Option<EndsDoc<N>>,
    load: Option<LoadDoc<N>>,
    #[serde(default = "Vec::new")]
    segment: Vec<SegmentDoc<N, P>>,
    #[serde(default = "Vec::new")]
    attachment: Vec<AttachmentDoc<N>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ReferenceDoc<N> {
    ei: Option<N>,
    rho_a: Option<N>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct EndsDoc<N> {
    left: Option<N>,
    right: Option<N>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LoadDoc<N> {
    law: Option<N>,
    at: Option<N>,
    lambda2: Option<N>,
    p_l2_over_ei: Option<N>,
    newtons: Option<N>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SegmentDoc<N, P> {
    name: Option<N>,
    shape: Option<N>,
    from: Option<N>,
    to: Option<N>,
    ei: Option<P>,
    rho_a: Option<P>,
    added_mass: Option<P>,
    ratio: Option<N>,
    radius: Option<Vec<N>>,
    thickness: Option<Vec<N>>,
    table: Option<Vec<Vec<N>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct AttachmentDoc<N> {
    name: Option<N>,
    at: N,
    mass: Option<N>,
    rotary_inertia: Option<N>,
    kt: Option<N>,
    kr: Option<N>,
}

/// A scalar literal: its text (string contents, or the number as written)
/// and its line.
#[derive(Clone, Debug)]
struct Lit {
    line: usize,
    text: String,
    quoted: bool,
}

/// What both syntaxes give the reader: literals with lines.
trait Scalar {
    fn lit(&self, src: &str) -> Result<Lit>;
}

/// A polynomial field: one literal or a list of them.
trait PolyNode {
    fn lits(&self, src: &str) -> Result<(usize, Vec<Lit>)>;
}

fn line_of(src: &str, offset: usize) -> usize {
    src.as_bytes()[..offset.min(src.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

// TOML ----------------------------------------------------------------------

use toml::Spanned;

/// A TOML string, number, or array of them; numbers are re-read from their
/// source span.  Scalar fields take `One`, polynomial fields either.
enum TomlValue {
    One(Option<String>),
    Many(Vec<Spanned<TomlValue>>),
}

struct TomlVisitor;

impl<'de> Visitor<'de> for TomlVisitor {
    type Value = TomlValue;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a number, a string, or an array of numbers")
    }
    fn visit_str<E: de::Error>(self, v: &str) -> std::result::Result<TomlValue, E> {
        Ok(TomlValue::One(Some(v.to_string())))
    }
    fn visit_i64<E: de::Error>(self, _: i64) -> std::result::Result<TomlValue, E> {
        Ok(TomlValue::One(None))
    }
    fn visit_u64<E: de::Error>(self, _: u64) -> std::result::Result<TomlValue, E> {
        Ok(TomlValue::One(None))
    }
    fn visit_f64<E: de::Error>(self, _: f64) -> std::result::Result<TomlValue, E> {
        Ok(TomlValue::One(None))
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> std::result::Result<TomlValue, A::Error> {
        let mut out = Vec::new();
        while let Some(x) = seq.next_element()? {
            if out.len() == MAX_COEFFICIENTS {
                return Err(de::Error::custom(format!(
                    "more than {MAX_COEFFICIENTS} coefficients (the degree limit is {})",
                    MAX_COEFFICIENTS - 1
                )));
            }
            out.push(x);
        }
        Ok(TomlValue::Many(out))
    }
}

impl<'de> Deserialize<'de> for TomlValue {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        d.deserialize_any(TomlVisitor)
    }
}

impl Scalar for Spanned<TomlValue> {
    fn lit(&self, src: &str) -> Result<Lit> {
        let line = line_of(src, self.span().start);
        match self.get_ref() {
            TomlValue::One(Some(s)) => Ok(Lit {
                line,
                text: s.clone(),
                quoted: true,
            }),
            TomlValue::One(None) => Ok(Lit {
                line,
                text: src.get(self.span()).unwrap_or("").replace('_', ""),
                quoted: false,
            }),
            TomlValue::Many(_) => Err(AmdmError::description(
                line_and_key(src, line),
                "expected a number or a string, found an array",
            )),
        }
    }
}

impl PolyNode for Spanned<TomlValue> {
    fn lits(&self, src: &str) -> Result<(usize, Vec<Lit>)> {
        let line = line_of(src, self.span().start);
        match self.get_ref() {
            TomlValue::One(_) => Ok((line, vec![self.lit(src)?])),
            TomlValue::Many(v) => Ok((line, v.iter().map(|x| x.lit(src)).collect::<Result<_>>()?)),
        }
    }
}

/// `line L, key`: the key written on TOML line L (when there is one).
fn line_and_key(src: &str, line: usize) -> String {
    let text = src.lines().nth(line.saturating_sub(1)).unwrap_or("").trim();
    match text.split_once('=') {
        Some((key, _)) if !key.trim().is_empty() && key.len() <= 60 => format!("line {line}, {}", key.trim()),
        _ => format!("line {line}"),
    }
}

/// One line: the line, the key written there, and toml's message.
fn toml_error(src: &str, e: &toml::de::Error) -> AmdmError {
    let message = e.message().trim().replace('\n', " ");
    match e.span() {
        Some(span) => AmdmError::description(line_and_key(src, line_of(src, span.start)), message),
        None => AmdmError::description("file", message),
    }
}

// JSON ----------------------------------------------------------------------

fn json_lit(src: &str, raw: &RawValue) -> Result<Lit> {
    let text = raw.get();
    let offset = (text.as_ptr() as usize).wrapping_sub(src.as_ptr() as usize);
    let line = line_of(src, offset);
    let t = text.trim();
    if t.starts_with('"') {
        let s: String = serde_json::from_str(t)
            .map_err(|e| AmdmError::description(format!("line {line}"), format!("bad string: {e}")))?;
        Ok(Lit {
            line,
            text: s,
            quoted: true,
        })
    } else if t.starts_with(['-', '0', '1', '2', '3', '4', '5', '6', '7', '8', '9']) {
        Ok(Lit {
            line,
            text: t.to_string(),
            quoted: false,
        })
    } else {
        Err(AmdmError::description(
            format!("line {line}"),
            format!("expected a number or a string, found {}", abbreviate(t)),
        ))
    }
}

impl Scalar for &RawValue {
    fn lit(&self, src: &str) -> Result<Lit> {
        json_lit(src, self)
    }
}

impl PolyNode for &RawValue {
    fn lits(&self, src: &str) -> Result<(usize, Vec<Lit>)> {
        let t = self.get().trim_start();
        if t.starts_with('[') {
            let line = line_of(src, (self.get().as_ptr() as usize).wrapping_sub(src.as_ptr() as usize));
            let items: Vec<&RawValue> = serde_json::from_str(self.get())
                .map_err(|e| AmdmError::description(format!("line {line}"), e.to_string()))?;
            if items.len() > MAX_COEFFICIENTS {
                return Err(AmdmError::description_too_large(
                    format!("line {line}"),
                    format!("more than {MAX_COEFFICIENTS} coefficients"),
                ));
            }
            Ok((line, items.iter().map(|x| json_lit(src, x)).collect::<Result<_>>()?))
        } else {
            let l = json_lit(src, self)?;
            Ok((l.line, vec![l]))
        }
    }
}

fn json_error(e: &serde_json::Error) -> AmdmError {
    let msg = e.to_string();
    // serde_json ends its messages with " at line L column C"
    let (message, line) = match msg.rsplit_once(" at line ") {
        Some((m, rest)) => (m.to_string(), rest.split(' ').next().unwrap_or("?").to_string()),
        None => (msg.clone(), "?".to_string()),
    };
    AmdmError::description(format!("line {line}"), message)
}

fn abbreviate(s: &str) -> String {
    let s: String = s.chars().take(30).collect();
    format!("'{s}'")
}

// ---------------------------------------------------------------------------
// From literals to the model.

fn fail(lit_line: usize, field: &str, message: impl Into<String>) -> AmdmError {
    AmdmError::description(format!("line {lit_line}, {field}"), message)
}

fn number(l: &Lit, field: &str) -> Result<Rational> {
    // the limits of every numeric input (crate::limits) hold here too
    parse_rational(&l.text, Parameter::Beam).map_err(|e| match e {
        AmdmError::LimitExceeded { message, .. } => {
            AmdmError::description_too_large(format!("line {}, {field}", l.line), message.to_string())
        }
        _ => fail(
            l.line,
            field,
            format!(
                "{} is not an exact number (forms like 1/4, 0.25, 25e-2)",
                abbreviate(&l.text)
            ),
        ),
    })
}

fn word(l: &Lit, field: &str) -> Result<String> {
    if !l.quoted {
        return Err(fail(l.line, field, format!("expected a string, found {}", l.text)));
    }
    Ok(l.text.clone())
}

struct Reader<'s> {
    src: &'s str,
}

impl Reader<'_> {
    fn lit<N: Scalar>(&self, n: &N) -> Result<Lit> {
        n.lit(self.src)
    }
    fn num<N: Scalar>(&self, n: &N, field: &str) -> Result<Rational> {
        number(&self.lit(n)?, field)
    }
    fn opt_num<N: Scalar>(&self, n: Option<&N>, field: &str) -> Result<Option<(Rational, usize)>> {
        match n {
            Some(n) => {
                let l = self.lit(n)?;
                Ok(Some((number(&l, field)?, l.line)))
            }
            None => Ok(None),
        }
    }
    fn poly<P: PolyNode>(&self, p: &P, field: &str) -> Result<(RationalPoly, usize)> {
        let (line, lits) = p.lits(self.src)?;
        if lits.is_empty() {
            return Err(fail(line, field, "an empty polynomial"));
        }
        let coefficients = lits
            .iter()
            .enumerate()
            .map(|(k, l)| number(l, &format!("{field}[{k}]")))
            .collect::<Result<_>>()?;
        Ok((coefficients, line))
    }
}

/// A segment in the file's own units, before nondimensionalisation: x, and
/// EI, ρA, added mass as polynomials in the global x.
struct RawSegment {
    line: usize,
    field: String,
    from: Rational,
    to: Rational,
    ei: RationalPoly,
    rho_a: RationalPoly,
    added: RationalPoly,
    /// (taper, ratio, ei, ρA at the start) for the cone/wedge/uniform presets.
    preset: Option<(Taper, Rational)>,
}

fn check_version(v: Option<&impl Scalar>, src: &str) -> Result<()> {
    let Some(v) = v else {
        return Err(AmdmError::description(
            "line 1, version",
            format!("missing: a vehicle file starts with version = {FORMAT_VERSION}"),
        ));
    };
    let l = v.lit(src)?;
    if l.quoted || l.text.trim() != FORMAT_VERSION.to_string() {
        return Err(fail(
            l.line,
            "version",
            format!(
                "unsupported version {}; this amdm reads version {FORMAT_VERSION}",
                l.text
            ),
        ));
    }
    Ok(())
}

fn lower<N: Scalar, P: PolyNode>(doc: &Doc<N, P>, src: &str) -> Result<VehicleFile> {
    let rd = Reader { src };
    let units_lit = rd.lit(&doc.units)?;
    let units = match word(&units_lit, "units")?.as_str() {
        "si" | "SI" => Units::Si,
        "nondimensional" => Units::Nondimensional,
        other => {
            return Err(fail(
                units_lit.line,
                "units",
                format!("unknown units '{other}' (si, nondimensional)"),
            ));
        }
    };
    let name = match &doc.name {
        Some(n) => Some(word(&rd.lit(n)?, "name")?),
        None => None,
    };
    if doc.segment.is_empty() {
        return Err(AmdmError::description(
            "segment",
            "a beam needs at least one [[segment]]",
        ));
    }
    // segments in file units
    let mut raw: Vec<RawSegment> = Vec::new();
    for (i, s) in doc.segment.iter().enumerate() {
        raw.extend(read_segment(&rd, s, i + 1)?);
        if raw.len() > MAX_SEGMENTS {
            return Err(AmdmError::description_too_large(
                format!("line {}, segment", raw.last().map_or(1, |r| r.line)),
                format!("more than {MAX_SEGMENTS} segments (station-table intervals count one each)"),
            ));
        }
    }
    if raw[0].from != 0 {
        return Err(fail(
            raw[0].line,
            &format!("{}.from", raw[0].field),
            format!(
                "the first segment starts at x = {}, not 0 (x = 0 is the base)",
                raw[0].from
            ),
        ));
    }
    for w in raw.windows(2) {
        if w[1].from != w[0].to {
            return Err(fail(
                w[1].line,
                &format!("{}.from", w[1].field),
                format!(
                    "starts at x = {} but the segment before ends at x = {} (segments run in order from the base, without gaps or overlaps)",
                    w[1].from, w[0].to
                ),
            ));
        }
    }
    let length = raw.last().expect("one segment").to.clone();
    if units == Units::Nondimensional && length != 1 {
        return Err(fail(
            raw.last().expect("one").line,
            &format!("{}.to", raw.last().expect("one").field),
            format!("a nondimensional beam ends at η = 1, not {length}"),
        ));
    }
    // the physical values must be positive where they are defined
    for s in &raw {
        // added mass ≥ 0: zero, proved positive, or linear with ends ≥ 0 (a
        // propellant column may run out at one end of a table interval)
        let a = &s.added;
        let ends_nonnegative = || crate::poly::poly_eval(a, &s.from) >= 0 && crate::poly::poly_eval(a, &s.to) >= 0;
        if !(a.is_empty() || (a.len() <= 2 && ends_nonnegative()) || positive_on(a, &s.from, &s.to) == Some(true)) {
            return Err(fail(
                s.line,
                &format!("{}.added_mass", s.field),
                format!(
                    "must be ≥ 0 on [{}, {}] (proved: zero, linear with ends ≥ 0, or positive)",
                    s.from, s.to
                ),
            ));
        }
        for (what, p) in [("ei", &s.ei), ("rho_a", &s.rho_a)] {
            let why = match positive_on(p, &s.from, &s.to) {
                Some(true) => continue,
                Some(false) => "not positive",
                None => "could not prove it positive (a root very close to the segment)",
            };
            return Err(fail(
                s.line,
                &format!("{}.{what}", s.field),
                format!("{why} on [{}, {}]", s.from, s.to),
            ));
        }
    }
    // references
    let (ei_ref, rho_a_ref) = match (&doc.reference, units) {
        (Some(r), Units::Nondimensional) => {
            let line =
                r.ei.as_ref()
                    .or(r.rho_a.as_ref())
                    .map_or(Ok(1), |n| rd.lit(n).map(|l| l.line))?;
            return Err(fail(
                line,
                "reference",
                "a nondimensional file is already in its reference units; [reference] is for units = \"si\"",
            ));
        }
        (r, Units::Si) => {
            let ei0 = crate::poly::poly_eval(&raw[0].ei, &Rational::new());
            let rho0 = crate::poly::poly_eval(&raw[0].rho_a, &Rational::new());
            let ei = rd.opt_num(r.as_ref().and_then(|r| r.ei.as_ref()), "reference.ei")?;
            let rho = rd.opt_num(r.as_ref().and_then(|r| r.rho_a.as_ref()), "reference.rho_a")?;
            for (v, f) in [(&ei, "reference.ei"), (&rho, "reference.rho_a")] {
                if let Some((v, line)) = v
                    && *v <= 0
                {
                    return Err(fail(*line, f, format!("must be positive (got {v})")));
                }
            }
            (ei.map_or(ei0, |x| x.0), rho.map_or(rho0, |x| x.0))
        }
        (None, Units::Nondimensional) => (Rational::from(1), Rational::from(1)),
    };
    let reference = Reference {
        length: if units == Units::Si {
            length.clone()
        } else {
            Rational::from(1)
        },
        ei: ei_ref,
        rho_a: rho_a_ref,
    };
    let l = &reference.length;
    let l2 = Rational::from(l.square_ref());
    let l3 = Rational::from(&l2 * l);
    // segments → η
    let to_eta = |p: &RationalPoly, scale: &Rational| -> RationalPoly {
        compose_affine(p, &Rational::new(), l)
            .into_iter()
            .map(|c| c / scale)
            .collect()
    };
    let segments: Vec<Segment> = raw
        .iter()
        .map(|s| Segment {
            start: Rational::from(&s.from / l),
            end: Rational::from(&s.to / l),
            stiffness: to_eta(&s.ei, &reference.ei),
            // the model's added mass must be > 0; carried in q, where it acts
            mass: to_eta(&add(&s.rho_a, &s.added), &reference.rho_a),
            added_mass: Vec::new(),
        })
        .collect();
    let added: Vec<RationalPoly> = raw.iter().map(|s| to_eta(&s.added, &reference.rho_a)).collect();
    // attachments
    if doc.attachment.len() > MAX_ATTACHMENTS {
        return Err(AmdmError::description_too_large(
            "attachment",
            format!("more than {MAX_ATTACHMENTS} attachments"),
        ));
    }
    let mut attachments = Vec::with_capacity(doc.attachment.len());
    for (i, a) in doc.attachment.iter().enumerate() {
        let f = |name: &str| format!("attachment[{}].{name}", i + 1);
        if let Some(n) = &a.name {
            word(&rd.lit(n)?, &f("name"))?;
        }
        let at_lit = rd.lit(&a.at)?;
        let x = number(&at_lit, &f("at"))?;
        if x < 0 || x > length {
            return Err(fail(
                at_lit.line,
                &f("at"),
                format!("x = {x} lies outside the beam [0, {length}]"),
            ));
        }
        let value = |n: &Option<N>, name: &str, scale: &Rational| -> Result<Rational> {
            match rd.opt_num(n.as_ref(), &f(name))? {
                Some((v, line)) if v < 0 => Err(fail(line, &f(name), format!("must be ≥ 0 (got {v})"))),
                Some((v, _)) => Ok(v / scale),
                None => Ok(Rational::new()),
            }
        };
        let mass_scale = Rational::from(&reference.rho_a * l);
        let inertia_scale = Rational::from(&reference.rho_a * &l3);
        let kt_scale = Rational::from(&reference.ei / &l3);
        let kr_scale = Rational::from(&reference.ei / l);
        let att = Attachment {
            at: Rational::from(&x / l),
            mass: value(&a.mass, "mass", &mass_scale)?,
            rotary_inertia: value(&a.rotary_inertia, "rotary_inertia", &inertia_scale)?,
            kt: value(&a.kt, "kt", &kt_scale)?,
            kr: value(&a.kr, "kr", &kr_scale)?,
        };
        if att
            == (Attachment {
                at: att.at.clone(),
                ..Attachment::default()
            })
        {
            return Err(fail(
                at_lit.line,
                &f("at"),
                "an attachment needs a mass, rotary_inertia, kt or kr",
            ));
        }
        attachments.push(att);
    }
    // ends
    let end = |n: &Option<N>, field: &str| -> Result<Option<EndCondition>> {
        let Some(n) = n else { return Ok(None) };
        let l = rd.lit(n)?;
        let text = word(&l, field)?;
        let e: EndCondition = text.parse().map_err(|e| fail(l.line, field, strip_argument(&e)))?;
        if units == Units::Si && matches!(e, EndCondition::Spring { .. }) {
            return Err(fail(
                l.line,
                field,
                "in SI units give an end spring as an [[attachment]] at the end with kt (N/m) and kr (N·m/rad)",
            ));
        }
        Ok(Some(e))
    };
    let (left, right) = match &doc.ends {
        Some(e) => (end(&e.left, "ends.left")?, end(&e.right, "ends.right")?),
        None => (None, None),
    };
    // load
    let mut load = None;
    let mut thrust = None;
    if let Some(ld) = &doc.load {
        let at = match &ld.at {
            None => None,
            Some(n) => {
                let lt = rd.lit(n)?;
                let at = match (lt.quoted, lt.text.as_str()) {
                    (true, "base") => ThrustAt::Base,
                    (true, "nose") => ThrustAt::Nose,
                    _ => {
                        let x = number(&lt, "load.at").map_err(|_| {
                            fail(
                                lt.line,
                                "load.at",
                                format!("'{}' is not base, nose or a position x", lt.text),
                            )
                        })?;
                        if x < 0 || x > length {
                            return Err(fail(
                                lt.line,
                                "load.at",
                                format!("x = {x} lies outside the beam [0, {length}]"),
                            ));
                        }
                        ThrustAt::station(Rational::from(&x / l))
                            .map_err(|e| fail(lt.line, "load.at", strip_argument(&e)))?
                    }
                };
                Some((at, lt.line))
            }
        };
        let law = match &ld.law {
            None => None,
            Some(n) => {
                let lw = rd.lit(n)?;
                Some((word(&lw, "load.law")?, lw.line))
            }
        };
        if at.is_some() || law.is_some() {
            let place = at.as_ref().map_or(ThrustAt::Base, |a| a.0.clone());
            load = Some(match law.as_ref().map_or("inertia-relief", |w| w.0.as_str()) {
                "inertia-relief" => LoadLaw::InertiaRelief(place),
                w @ ("follower" | "dead") => {
                    if let (ThrustAt::Station(_), Some((_, line))) = (&place, &at) {
                        return Err(fail(*line, "load.at", "an end force acts at the base or the nose"));
                    }
                    LoadLaw::EndForce {
                        at: place,
                        follower: w == "follower",
                    }
                }
                other => {
                    return Err(fail(
                        law.as_ref().map_or(1, |w| w.1),
                        "load.law",
                        format!("unknown load law '{other}' (inertia-relief, follower, dead)"),
                    ));
                }
            });
        }
        let given: Vec<(Thrust, usize, &str)> = [
            (&ld.lambda2, "load.lambda2"),
            (&ld.p_l2_over_ei, "load.p_l2_over_ei"),
            (&ld.newtons, "load.newtons"),
        ]
        .into_iter()
        .filter_map(|(n, f)| n.as_ref().map(|n| (n, f)))
        .map(|(n, f)| {
            let lt = rd.lit(n)?;
            let v = number(&lt, f)?;
            let t = match f {
                "load.lambda2" => Thrust::Lambda2(v),
                "load.p_l2_over_ei" => Thrust::LoadOverStiffness(v),
                _ => Thrust::Newtons(v),
            };
            Ok((t, lt.line, f))
        })
        .collect::<Result<_>>()?;
        if given.len() > 1 {
            return Err(fail(
                given[1].1,
                given[1].2,
                format!(
                    "give one of load.lambda2, load.p_l2_over_ei, load.newtons (also {})",
                    given[0].2
                ),
            ));
        }
        if let Some((t, line, f)) = given.into_iter().next() {
            if matches!(t, Thrust::Newtons(_)) && units != Units::Si {
                return Err(fail(line, f, "a thrust in newtons needs units = \"si\""));
            }
            thrust = Some(t);
        }
    }
    // a whole-beam preset in the reference units is the preset itself
    let preset = match (&raw[..], attachments.is_empty()) {
        ([s], true)
            if s.added.is_empty()
                && crate::poly::poly_eval(&s.ei, &Rational::new()) == reference.ei
                && crate::poly::poly_eval(&s.rho_a, &Rational::new()) == reference.rho_a =>
        {
            s.preset
                .clone()
                .filter(|(_, ratio)| *ratio <= 1 - crate::model::MIN_PRESET_BETA)
                .map(|(t, ratio)| (t, Rational::from(1) - ratio))
        }
        _ => None,
    };
    let mut file = VehicleFile {
        name,
        units,
        reference,
        left,
        right,
        load: load.clone(),
        thrust,
        segments,
        added,
        attachments,
        preset,
        beam: Beam::preset(Taper::Uniform, Rational::new())?,
    };
    file.beam = file.beam_with(load.unwrap_or_default()).map_err(|e| match e {
        // a beam beyond a limit names where (an attachment, a segment)
        AmdmError::Description {
            limit_exceeded: true, ..
        } => e,
        other => AmdmError::description("segment", strip_argument(&other)),
    })?;
    Ok(file)
}

/// The message of a library error without its parameter or location.
fn strip_argument(e: &AmdmError) -> String {
    match e {
        AmdmError::Invalid { .. } | AmdmError::LimitExceeded { .. } | AmdmError::Description { .. } => {
            e.message().to_string()
        }
        other => other.to_string(),
    }
}

/// One `[[segment]]` → one segment, or one per interval of a station table.
fn read_segment<N: Scalar, P: PolyNode>(rd: &Reader, s: &SegmentDoc<N, P>, index: usize) -> Result<Vec<RawSegment>> {
    let field = format!("segment[{index}]");
    let f = |name: &str| format!("{field}.{name}");
    if let Some(n) = &s.name {
        word(&rd.lit(n)?, &f("name"))?;
    }
    let shape_lit = match &s.shape {
        Some(n) => Some(rd.lit(n)?),
        None => None,
    };
    let shape = match &shape_lit {
        Some(l) => word(l, &f("shape"))?,
        None if s.table.is_some() => "table".to_string(),
        None => "polynomial".to_string(),
    };
    let shape_line = shape_lit.as_ref().map(|l| l.line);
    // which keys each shape takes
    let present: [(&str, bool); 9] = [
        ("from", s.from.is_some()),
        ("to", s.to.is_some()),
        ("ei", s.ei.is_some()),
        ("rho_a", s.rho_a.is_some()),
        ("added_mass", s.added_mass.is_some()),
        ("ratio", s.ratio.is_some()),
        ("radius", s.radius.is_some()),
        ("thickness", s.thickness.is_some()),
        ("table", s.table.is_some()),
    ];
    let allowed: &[&str] = match shape.as_str() {
        "polynomial" | "uniform" => &["from", "to", "ei", "rho_a", "added_mass"],
        "cone" | "wedge" => &["from", "to", "ei", "rho_a", "added_mass", "ratio"],
        "tube" => &["from", "to", "ei", "rho_a", "added_mass", "radius", "thickness"],
        "table" => &["table"],
        other => {
            return Err(fail(
                shape_line.unwrap_or(1),
                &f("shape"),
                format!("unknown shape '{other}' (polynomial, uniform, cone, wedge, tube, table)"),
            ));
        }
    };
    let required: &[&str] = match shape.as_str() {
        "polynomial" | "uniform" => &["from", "to", "ei", "rho_a"],
        "cone" | "wedge" => &["from", "to", "ei", "rho_a", "ratio"],
        "tube" => &["from", "to", "ei", "rho_a", "radius", "thickness"],
        _ => &["table"],
    };
    let anchor = |rd: &Reader| -> usize {
        s.from
            .as_ref()
            .and_then(|n| rd.lit(n).ok())
            .map(|l| l.line)
            .or(shape_line)
            .unwrap_or(1)
    };
    for (key, there) in present {
        if there && !allowed.contains(&key) {
            return Err(fail(
                anchor(rd),
                &f(key),
                format!("not a field of a '{shape}' segment (it takes {})", allowed.join(", ")),
            ));
        }
        if !there && required.contains(&key) {
            return Err(fail(
                anchor(rd),
                &f(key),
                format!("missing: a '{shape}' segment needs {}", required.join(", ")),
            ));
        }
    }
    if shape == "table" {
        return read_table(rd, s.table.as_ref().expect("checked"), &field);
    }
    let from_lit = rd.lit(s.from.as_ref().expect("checked"))?;
    let line = from_lit.line;
    let from = number(&from_lit, &f("from"))?;
    let to = rd.num(s.to.as_ref().expect("checked"), &f("to"))?;
    if to <= from {
        return Err(fail(line, &f("to"), format!("to = {to} must exceed from = {from}")));
    }
    let len = Rational::from(&to - &from);
    let (ei, ei_line) = rd.poly(s.ei.as_ref().expect("checked"), &f("ei"))?;
    let (rho_a, rho_line) = rd.poly(s.rho_a.as_ref().expect("checked"), &f("rho_a"))?;
    let added = match &s.added_mass {
        Some(p) => rd.poly(p, &f("added_mass"))?.0,
        None => Vec::new(),
    };
    let scalar = |p: &RationalPoly, l: usize, name: &str| -> Result<Rational> {
        if p.len() != 1 {
            return Err(fail(
                l,
                &f(name),
                format!("a '{shape}' segment takes one value here (at the segment's start), not a polynomial"),
            ));
        }
        Ok(p[0].clone())
    };
    // the shape function g(t), t = s/len ∈ [0, 1], as a polynomial in s
    let linear = |a: &Rational, b: &Rational| -> RationalPoly { vec![a.clone(), Rational::from(b - a) / &len] };
    let (ei_local, rho_local, preset) = match shape.as_str() {
        "polynomial" => (ei, rho_a, None),
        "uniform" => {
            let e = scalar(&ei, ei_line, "ei")?;
            let r = scalar(&rho_a, rho_line, "rho_a")?;
            (vec![e], vec![r], Some((Taper::Uniform, Rational::from(1))))
        }
        "cone" | "wedge" => {
            let e = scalar(&ei, ei_line, "ei")?;
            let r = scalar(&rho_a, rho_line, "rho_a")?;
            let rl = rd.lit(s.ratio.as_ref().expect("checked"))?;
            let ratio = number(&rl, &f("ratio"))?;
            if ratio <= 0 {
                return Err(fail(
                    rl.line,
                    &f("ratio"),
                    format!("the end-to-start ratio must be positive (got {ratio}); a sharp tip is not a segment"),
                ));
            }
            let g = linear(&Rational::from(1), &ratio);
            let (taper, kp, kq) = if shape == "cone" {
                (Taper::Cone, 4, 2)
            } else {
                (Taper::Wedge, 3, 1)
            };
            (
                scale(&power(&g, kp), &e),
                scale(&power(&g, kq), &r),
                Some((taper, ratio)),
            )
        }
        "tube" => {
            let e = scalar(&ei, ei_line, "ei")?;
            let r = scalar(&rho_a, rho_line, "rho_a")?;
            let pair = |v: &[N], name: &str| -> Result<(Rational, Rational)> {
                if v.len() != 2 {
                    return Err(fail(
                        anchor(rd),
                        &f(name),
                        "give [start, end] (m in SI), tapering linearly",
                    ));
                }
                let a = rd.lit(&v[0])?;
                let b = rd.lit(&v[1])?;
                let (a_v, b_v) = (number(&a, &f(name))?, number(&b, &f(name))?);
                if a_v <= 0 || b_v <= 0 {
                    return Err(fail(a.line, &f(name), "must be positive at both ends"));
                }
                Ok((a_v, b_v))
            };
            let (ra, rb) = pair(s.radius.as_ref().expect("checked"), "radius")?;
            let (ta, tb) = pair(s.thickness.as_ref().expect("checked"), "thickness")?;
            // thin wall: I = π r³ t, A = 2π r t, relative to the start
            let rr = linear(&Rational::from(1), &Rational::from(&rb / &ra));
            let tt = linear(&Rational::from(1), &Rational::from(&tb / &ta));
            let ei_shape = multiply(&power(&rr, 3), &tt);
            let rho_shape = multiply(&rr, &tt);
            (scale(&ei_shape, &e), scale(&rho_shape, &r), None)
        }
        _ => unreachable!("shape checked above"),
    };
    // local s = x − from → global x
    let minus_from = Rational::from(-&from);
    let global = |p: &RationalPoly| compose_affine(p, &minus_from, &Rational::from(1));
    Ok(vec![RawSegment {
        line,
        field,
        ei: global(&ei_local),
        rho_a: global(&rho_local),
        added: global(&added),
        from,
        to,
        preset,
    }])
}

/// A station table: rows (x, EI, ρA[, added mass]) with x increasing; each
/// interval is a segment on which every column is the straight line between
/// its two rows (exact linear interpolation).
fn read_table<N: Scalar>(rd: &Reader, rows: &[Vec<N>], field: &str) -> Result<Vec<RawSegment>> {
    if rows.len() < 2 {
        return Err(AmdmError::description(
            format!("{field}.table"),
            "a station table needs at least two rows [x, ei, rho_a]",
        ));
    }
    if rows.len() > MAX_SEGMENTS + 1 {
        return Err(AmdmError::description_too_large(
            format!("{field}.table"),
            format!("more than {} rows", MAX_SEGMENTS + 1),
        ));
    }
    let mut parsed = Vec::with_capacity(rows.len());
    for (k, row) in rows.iter().enumerate() {
        let f = format!("{field}.table[{k}]");
        if row.len() != 3 && row.len() != 4 {
            let line = row.first().and_then(|n| rd.lit(n).ok()).map_or(1, |l| l.line);
            return Err(fail(
                line,
                &f,
                format!(
                    "a row is [x, ei, rho_a] or [x, ei, rho_a, added_mass], not {} values",
                    row.len()
                ),
            ));
        }
        let lits: Vec<Lit> = row.iter().map(|n| rd.lit(n)).collect::<Result<_>>()?;
        let names = ["x", "ei", "rho_a", "added_mass"];
        let vals: Vec<Rational> = lits
            .iter()
            .zip(names)
            .map(|(l, n)| number(l, &format!("{f}.{n}")))
            .collect::<Result<_>>()?;
        for (j, v) in vals.iter().enumerate().skip(1) {
            if (j < 3 && *v <= 0) || *v < 0 {
                return Err(fail(
                    lits[j].line,
                    &format!("{f}.{}", names[j]),
                    format!("must be {} (got {v})", if j < 3 { "positive" } else { "≥ 0" }),
                ));
            }
        }
        if let Some((prev, _)) = parsed.last()
            && vals[0] <= *prev
        {
            return Err(fail(lits[0].line, &format!("{f}.x"), "x must increase down the table"));
        }
        parsed.push((vals[0].clone(), (vals, lits[0].line)));
    }
    let interpolate = |x0: &Rational, x1: &Rational, y0: &Rational, y1: &Rational| -> RationalPoly {
        // y0 + (y1 − y0)(x − x0)/(x1 − x0) in the global x
        let slope = Rational::from(y1 - y0) / Rational::from(x1 - x0);
        let c0 = Rational::from(y0 - &Rational::from(&slope * x0));
        let mut p = vec![c0, slope];
        while p.last().is_some_and(|c| c.is_zero()) {
            p.pop();
        }
        p
    };
    let zero = Rational::new();
    Ok(parsed
        .windows(2)
        .enumerate()
        .map(|(k, w)| {
            let (x0, (a, line)) = (&w[0].0, &w[0].1);
            let (x1, (b, _)) = (&w[1].0, &w[1].1);
            let col = |j: usize| interpolate(x0, x1, a.get(j).unwrap_or(&zero), b.get(j).unwrap_or(&zero));
            RawSegment {
                line: *line,
                field: format!("{field}.table[{k}]"),
                from: x0.clone(),
                to: x1.clone(),
                ei: col(1),
                rho_a: col(2),
                added: col(3),
                preset: None,
            }
        })
        .collect())
}

fn multiply(a: &[Rational], b: &[Rational]) -> RationalPoly {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![Rational::new(); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += Rational::from(x * y);
        }
    }
    out
}

fn power(a: &[Rational], k: u32) -> RationalPoly {
    (0..k).fold(vec![Rational::from(1)], |acc, _| multiply(&acc, a))
}

fn add(a: &[Rational], b: &[Rational]) -> RationalPoly {
    let mut out: RationalPoly = (0..a.len().max(b.len()))
        .map(|i| {
            let mut c = a.get(i).cloned().unwrap_or_default();
            if let Some(x) = b.get(i) {
                c += x;
            }
            c
        })
        .collect();
    while out.last().is_some_and(|c| c.is_zero()) {
        out.pop();
    }
    out
}

fn scale(a: &[Rational], s: &Rational) -> RationalPoly {
    a.iter().map(|c| Rational::from(c * s)).collect()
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
