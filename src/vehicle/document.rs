//! The vehicle file's document as serde reads it (docs/vehicle-file.md):
//! scalars are `N`, polynomials `P`; for TOML spanned values whose literal is
//! re-read from the source, for JSON raw values borrowed from the source, so
//! both keep their text and their line. Nothing here knows the model.

use super::MAX_COEFFICIENTS;
use crate::error::{AmdmError, Result};
use serde::Deserialize;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde_json::value::RawValue;
use std::fmt;
use toml::Spanned;

#[derive(Deserialize)]
pub(super) struct VersionDoc<N> {
    pub(super) version: Option<N>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Doc<N, P> {
    #[allow(dead_code)]
    pub(super) version: N,
    pub(super) units: N,
    pub(super) name: Option<N>,
    #[allow(dead_code)]
    pub(super) description: Option<N>,
    pub(super) reference: Option<ReferenceDoc<N>>,
    pub(super) ends: Option<EndsDoc<N>>,
    pub(super) load: Option<LoadDoc<N>>,
    #[serde(default = "Vec::new")]
    pub(super) segment: Vec<SegmentDoc<N, P>>,
    #[serde(default = "Vec::new")]
    pub(super) attachment: Vec<AttachmentDoc<N>>,
    #[serde(default = "Vec::new")]
    pub(super) station: Vec<StationDoc<N>>,
    #[serde(default = "Vec::new")]
    pub(super) tank: Vec<TankDoc<N>>,
    #[serde(default = "Vec::new")]
    pub(super) flight: Vec<FlightDoc<N>>,
    /// The default material of `tube` segments.
    pub(super) material: Option<MaterialDoc<N>>,
}

/// A `material = { e, g, rho }`: Young's modulus, shear modulus, density.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct MaterialDoc<N> {
    pub(super) e: Option<N>,
    pub(super) g: Option<N>,
    pub(super) rho: Option<N>,
}

/// A `[[tank]]`: propellant that settles at the aft end (docs/vehicle-file.md).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct TankDoc<N> {
    pub(super) name: N,
    pub(super) from: N,
    pub(super) to: N,
    pub(super) mass: Option<N>,
    pub(super) density: Option<N>,
    pub(super) area: Option<N>,
}

/// A `[[flight]]` state: a time, its thrust, the tanks' fills and the parts
/// dropped from it on.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct FlightDoc<N> {
    pub(super) name: Option<N>,
    pub(super) t: N,
    pub(super) thrust: Option<N>,
    pub(super) lambda2: Option<N>,
    pub(super) p_l2_over_ei: Option<N>,
    pub(super) fill: Option<std::collections::BTreeMap<String, N>>,
    pub(super) propellant: Option<std::collections::BTreeMap<String, N>>,
    pub(super) drop: Option<Vec<N>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ReferenceDoc<N> {
    pub(super) ei: Option<N>,
    pub(super) rho_a: Option<N>,
    pub(super) ea: Option<N>,
    pub(super) gj: Option<N>,
    pub(super) rho_ip: Option<N>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct EndsDoc<N> {
    pub(super) left: Option<N>,
    pub(super) right: Option<N>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct LoadDoc<N> {
    pub(super) law: Option<N>,
    pub(super) at: Option<N>,
    pub(super) lambda2: Option<N>,
    pub(super) p_l2_over_ei: Option<N>,
    pub(super) newtons: Option<N>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SegmentDoc<N, P> {
    pub(super) name: Option<N>,
    pub(super) shape: Option<N>,
    pub(super) from: Option<N>,
    pub(super) to: Option<N>,
    pub(super) ei: Option<P>,
    pub(super) rho_a: Option<P>,
    pub(super) added_mass: Option<P>,
    pub(super) ratio: Option<N>,
    pub(super) radius: Option<Vec<N>>,
    pub(super) thickness: Option<Vec<N>>,
    pub(super) table: Option<Vec<Vec<N>>>,
    pub(super) ea: Option<P>,
    pub(super) gj: Option<P>,
    pub(super) rho_ip: Option<P>,
    pub(super) material: Option<MaterialDoc<N>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct AttachmentDoc<N> {
    pub(super) name: Option<N>,
    pub(super) at: N,
    pub(super) mass: Option<N>,
    pub(super) rotary_inertia: Option<N>,
    pub(super) kt: Option<N>,
    pub(super) kr: Option<N>,
    pub(super) torsional_inertia: Option<N>,
    pub(super) ka: Option<N>,
    pub(super) ktheta: Option<N>,
    pub(super) spring_kt: Option<N>,
    pub(super) spring_ka: Option<N>,
    pub(super) pivot_kr: Option<N>,
    pub(super) cg_offset: Option<N>,
    pub(super) inertia_cg: Option<N>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct StationDoc<N> {
    pub(super) name: N,
    pub(super) at: N,
}

/// A scalar literal: its text (string contents, or the number as written)
/// and its line.
#[derive(Clone, Debug)]
pub(super) struct Lit {
    pub(super) line: usize,
    pub(super) text: String,
    pub(super) quoted: bool,
}

/// What both syntaxes give the reader: literals with lines.
pub(super) trait Scalar {
    fn lit(&self, src: &str) -> Result<Lit>;
}

/// A polynomial field: one literal or a list of them.
pub(super) trait PolyNode {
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

/// A TOML string, number, or array of them; numbers are re-read from their
/// source span.  Scalar fields take `One`, polynomial fields either.
pub(super) enum TomlValue {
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
pub(super) fn toml_error(src: &str, e: &toml::de::Error) -> AmdmError {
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

pub(super) fn json_error(e: &serde_json::Error) -> AmdmError {
    let msg = e.to_string();
    // serde_json ends its messages with " at line L column C"
    let (message, line) = match msg.rsplit_once(" at line ") {
        Some((m, rest)) => (m.to_string(), rest.split(' ').next().unwrap_or("?").to_string()),
        None => (msg.clone(), "?".to_string()),
    };
    AmdmError::description(format!("line {line}"), message)
}

pub(super) fn abbreviate(s: &str) -> String {
    let s: String = s.chars().take(30).collect();
    format!("'{s}'")
}
