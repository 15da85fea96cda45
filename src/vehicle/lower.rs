//! From the document's literals to the model (docs/vehicle-file.md,
//! docs/method.md §7): every number parsed exactly, every segment, table and
//! attachment checked and nondimensionalised, or the whole file refused with
//! the line and the field.

use super::document::{Doc, Lit, MaterialDoc, PolyNode, Scalar, SegmentDoc, abbreviate};
use super::{FORMAT_VERSION, MAX_ATTACHMENTS, MAX_SEGMENTS, Reference, Thrust, Units, VehicleFile, printable};
use crate::boundary::EndCondition;
use crate::error::{AmdmError, Parameter, Result};
use crate::exact::parse_rational;
use crate::model::{Attachment, Beam, LoadLaw, NamedStation, RationalPoly, Segment, Taper, ThrustAt, positive_on};
use crate::poly::{compose_affine, poly_axpby, poly_mul, poly_pow, poly_scale};
use rug::Rational;

pub(super) fn fail(lit_line: usize, field: &str, message: impl Into<String>) -> AmdmError {
    AmdmError::description(format!("line {lit_line}, {field}"), message)
}

/// `x` (the value of `l`, a position along the beam) if it lies in
/// [0, `length`], else the error naming `field` on `l`'s line.
fn within_beam(x: Rational, l: &Lit, field: &str, length: &Rational) -> Result<Rational> {
    if x < 0 || x > *length {
        return Err(fail(
            l.line,
            field,
            format!("x = {x} lies outside the beam [0, {length}]"),
        ));
    }
    Ok(x)
}

pub(super) fn number(l: &Lit, field: &str) -> Result<Rational> {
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

pub(super) fn word(l: &Lit, field: &str) -> Result<String> {
    if !l.quoted {
        return Err(fail(l.line, field, format!("expected a string, found {}", l.text)));
    }
    Ok(l.text.clone())
}

pub(super) struct Reader<'s> {
    src: &'s str,
}

impl Reader<'_> {
    pub(super) fn lit<N: Scalar>(&self, n: &N) -> Result<Lit> {
        n.lit(self.src)
    }
    pub(super) fn num<N: Scalar>(&self, n: &N, field: &str) -> Result<Rational> {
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
    /// The segment's `name`, if given (a `drop` of a flight state names it).
    name: Option<String>,
    /// EA, GJ and ρI_p in the global x, where the segment gives them (from
    /// its fields or its tube's material): the second-order data of
    /// docs/method.md §8.
    ea: Option<RationalPoly>,
    gj: Option<RationalPoly>,
    rho_ip: Option<RationalPoly>,
}

/// A `material = { e, g, rho }` read exactly: E (Pa), G (Pa, optional: a
/// tube without it has no torsional data) and ρ (kg/m³).
#[derive(Clone)]
pub(super) struct Material {
    e: Rational,
    g: Option<Rational>,
    rho: Rational,
}

/// π to 40 decimals, the one irrational of a tube's section (A = 2π r t,
/// I = π r³ t, J = 2π r³ t): amdm solves the problem with this π, within
/// 10⁻⁴⁰ relative of the true one in every section constant, far below any
/// material datum (docs/vehicle-file.md).
const PI_40: (&str, &str) = (
    "31415926535897932384626433832795028841971",
    "10000000000000000000000000000000000000000",
);

fn pi_40() -> Rational {
    let n: rug::Integer = PI_40.0.parse().expect("digits");
    let d: rug::Integer = PI_40.1.parse().expect("digits");
    Rational::from((n, d))
}

/// Read a `material` table at `field`.
pub(super) fn read_material<N: Scalar>(rd: &Reader, m: &MaterialDoc<N>, field: &str) -> Result<Material> {
    let positive = |n: &Option<N>, key: &str| -> Result<Option<Rational>> {
        let Some(n) = n else { return Ok(None) };
        let l = rd.lit(n)?;
        let v = number(&l, &format!("{field}.{key}"))?;
        if v <= 0 {
            return Err(fail(
                l.line,
                &format!("{field}.{key}"),
                format!("must be positive (got {v})"),
            ));
        }
        Ok(Some(v))
    };
    let e = positive(&m.e, "e")?;
    let g = positive(&m.g, "g")?;
    let rho = positive(&m.rho, "rho")?;
    match (e, rho) {
        (Some(e), Some(rho)) => Ok(Material { e, g, rho }),
        _ => Err(AmdmError::description(
            format!("{field}.{}", if m.e.is_none() { "e" } else { "rho" }),
            "missing: a material gives e (Pa) and rho (kg/m³), and g (Pa) for torsion",
        )),
    }
}

pub(super) fn check_version(v: Option<&impl Scalar>, src: &str) -> Result<()> {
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

pub(super) fn lower<N: Scalar, P: PolyNode>(doc: &Doc<N, P>, src: &str) -> Result<VehicleFile> {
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
    let default_material = match &doc.material {
        Some(m) => Some(read_material(&rd, m, "material")?),
        None => None,
    };
    let mut raw: Vec<RawSegment> = Vec::new();
    for (i, s) in doc.segment.iter().enumerate() {
        raw.extend(read_segment(&rd, s, i + 1, default_material.as_ref())?);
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
        let second = [("ea", &s.ea), ("gj", &s.gj), ("rho_ip", &s.rho_ip)];
        let given = second.into_iter().filter_map(|(w, p)| p.as_ref().map(|p| (w, p)));
        for (what, p) in [("ei", &s.ei), ("rho_a", &s.rho_a)].into_iter().chain(given) {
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
                    .or(r.ea.as_ref())
                    .or(r.gj.as_ref())
                    .or(r.rho_ip.as_ref())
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
    // the second-order references: the file's, or the first segment's value at x = 0
    let second_reference =
        |pick: fn(&RawSegment) -> &Option<RationalPoly>, given: Option<&N>, field: &str| -> Result<Option<Rational>> {
            if units == Units::Nondimensional {
                return Ok(Some(Rational::from(1)));
            }
            if let Some((v, line)) = rd.opt_num(given, field)? {
                if v <= 0 {
                    return Err(fail(line, field, format!("must be positive (got {v})")));
                }
                return Ok(Some(v));
            }
            Ok(pick(&raw[0])
                .as_ref()
                .map(|p| crate::poly::poly_eval(p, &Rational::new())))
        };
    let r_doc = doc.reference.as_ref();
    let ea_ref = second_reference(|r| &r.ea, r_doc.and_then(|r| r.ea.as_ref()), "reference.ea")?;
    let gj_ref = second_reference(|r| &r.gj, r_doc.and_then(|r| r.gj.as_ref()), "reference.gj")?;
    let rho_ip_ref = second_reference(|r| &r.rho_ip, r_doc.and_then(|r| r.rho_ip.as_ref()), "reference.rho_ip")?;
    let fixed_reference = doc
        .reference
        .as_ref()
        .map_or([false; 2], |r| [r.ei.is_some(), r.rho_a.is_some()]);
    let reference = Reference {
        length: if units == Units::Si {
            length.clone()
        } else {
            Rational::from(1)
        },
        ei: ei_ref,
        rho_a: rho_a_ref,
        motion: crate::model::Motion::Bending,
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
            mass: to_eta(
                &poly_axpby(&Rational::from(1), &s.rho_a, &Rational::from(1), &s.added),
                &reference.rho_a,
            ),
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
    // each attachment's axial (mass, ka) and torsional (torsional_inertia,
    // kθ) data, in file units
    let mut second_attachments: Vec<super::motion::RawAttachment> = Vec::with_capacity(doc.attachment.len());
    let mut stations: Vec<(usize, String, NamedStation)> = Vec::new();
    let mut attachment_names = Vec::with_capacity(doc.attachment.len());
    let mut sprung: Vec<crate::model::SprungAttachment> = Vec::new();
    for (i, a) in doc.attachment.iter().enumerate() {
        let f = |name: &str| format!("attachment[{}].{name}", i + 1);
        let name = match &a.name {
            Some(n) => {
                let lit = rd.lit(n)?;
                Some((word(&lit, &f("name"))?, lit.line))
            }
            None => None,
        };
        let at_lit = rd.lit(&a.at)?;
        let x = within_beam(number(&at_lit, &f("at"))?, &at_lit, &f("at"), &length)?;
        // a named attachment is a station too
        if let Some((name, line)) = &name {
            stations.push((
                *line,
                f("name"),
                NamedStation::new(name.clone(), Rational::from(&x / l)),
            ));
        }
        attachment_names.push(name.map(|(n, _)| n));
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
        // a sprung attachment: a mass on spring_kt, or a body on pivot_kr
        // (docs/method.md §7.6); its mass is its own, not the station's
        let sprung_given = [
            ("spring_kt", a.spring_kt.is_some()),
            ("spring_ka", a.spring_ka.is_some()),
            ("pivot_kr", a.pivot_kr.is_some()),
            ("cg_offset", a.cg_offset.is_some()),
            ("inertia_cg", a.inertia_cg.is_some()),
        ];
        if let Some((key, _)) = sprung_given.iter().find(|(_, given)| *given) {
            let eta = Rational::from(&x / l);
            let line_of = |n: &Option<N>| -> Result<usize> {
                Ok(match n {
                    Some(n) => rd.lit(n)?.line,
                    None => at_lit.line,
                })
            };
            let positive = |n: &Option<N>, name: &str, scale: &Rational| -> Result<Rational> {
                match rd.opt_num(n.as_ref(), &f(name))? {
                    Some((v, line)) if v <= 0 => Err(fail(line, &f(name), format!("must be > 0 (got {v})"))),
                    Some((v, _)) => Ok(v / scale),
                    None => Err(fail(
                        at_lit.line,
                        &f(name),
                        "missing: a sprung attachment needs its spring and its mass",
                    )),
                }
            };
            if a.spring_kt.is_some() && a.pivot_kr.is_some() {
                return Err(fail(
                    line_of(&a.pivot_kr)?,
                    &f("pivot_kr"),
                    "give spring_kt (a sprung mass) or pivot_kr (a pivoting body), not both",
                ));
            }
            if a.spring_ka.is_some() && a.spring_kt.is_none() {
                return Err(fail(
                    line_of(&a.spring_ka)?,
                    &f("spring_ka"),
                    "spring_ka is the axial spring of a sprung mass, which needs spring_kt (N/m) too",
                ));
            }
            if a.spring_kt.is_none() && a.pivot_kr.is_none() {
                return Err(fail(
                    line_of(if a.cg_offset.is_some() {
                        &a.cg_offset
                    } else {
                        &a.inertia_cg
                    })?,
                    &f("pivot_kr"),
                    format!("missing: {key} belongs to a body on a rotational spring, which needs pivot_kr (N·m/rad)"),
                ));
            }
            for (key, n) in [
                ("rotary_inertia", &a.rotary_inertia),
                ("kt", &a.kt),
                ("kr", &a.kr),
                ("torsional_inertia", &a.torsional_inertia),
                ("ka", &a.ka),
                ("ktheta", &a.ktheta),
            ] {
                if n.is_some() {
                    return Err(fail(
                        line_of(n)?,
                        &f(key),
                        "a sprung attachment carries only its mass and spring (and a body's cg_offset, inertia_cg); give the rest as another [[attachment]] at the same station",
                    ));
                }
            }
            if a.spring_kt.is_some() && (a.cg_offset.is_some() || a.inertia_cg.is_some()) {
                let n = if a.cg_offset.is_some() {
                    &a.cg_offset
                } else {
                    &a.inertia_cg
                };
                return Err(fail(
                    line_of(n)?,
                    &f(if a.cg_offset.is_some() {
                        "cg_offset"
                    } else {
                        "inertia_cg"
                    }),
                    "a sprung mass (spring_kt) has no cg_offset or inertia_cg; a body on its pivot takes pivot_kr",
                ));
            }
            let mass = positive(&a.mass, "mass", &Rational::from(&reference.rho_a * l))?;
            let kind = if a.spring_kt.is_some() {
                crate::model::SprungKind::Translational {
                    k: positive(&a.spring_kt, "spring_kt", &Rational::from(&reference.ei / &l3))?,
                }
            } else {
                let kr = positive(&a.pivot_kr, "pivot_kr", &Rational::from(&reference.ei / l))?;
                let cg_offset = match rd.opt_num(a.cg_offset.as_ref(), &f("cg_offset"))? {
                    Some((c, line)) => {
                        let cg = Rational::from(&x + &c);
                        if cg < 0 || cg > length {
                            return Err(fail(
                                line,
                                &f("cg_offset"),
                                format!(
                                    "puts the centre of mass at x = {cg}, outside the beam [0, {length}] (the offset runs from the pivot along the axis, negative aft)"
                                ),
                            ));
                        }
                        c / l
                    }
                    None => Rational::new(),
                };
                let inertia_cg = match rd.opt_num(a.inertia_cg.as_ref(), &f("inertia_cg"))? {
                    Some((v, line)) if v < 0 => {
                        return Err(fail(line, &f("inertia_cg"), format!("must be ≥ 0 (got {v})")));
                    }
                    Some((v, _)) => v / Rational::from(&reference.rho_a * &l3),
                    None => Rational::new(),
                };
                crate::model::SprungKind::Pivoting {
                    kr,
                    cg_offset,
                    inertia_cg,
                }
            };
            // axially a sprung mass rides its spring_ka, or moves with its
            // station without one, and a body moves with its pivot
            // (docs/method.md §8.5); neither twists with the beam
            let axial_spring = match rd.opt_num(a.spring_ka.as_ref(), &f("spring_ka"))? {
                Some((v, line)) if v <= 0 => {
                    return Err(fail(line, &f("spring_ka"), format!("must be > 0 (got {v})")));
                }
                Some((v, _)) => Some(v),
                None => None,
            };
            second_attachments.push(super::motion::RawAttachment {
                at: eta.clone(),
                mass: Rational::from(&mass * &Rational::from(&reference.rho_a * l)),
                torsional_inertia: Rational::new(),
                ka: Rational::new(),
                ktheta: Rational::new(),
                sprung_ka: axial_spring,
            });
            sprung.push(crate::model::SprungAttachment { at: eta, mass, kind });
            continue;
        }
        let att = Attachment {
            at: Rational::from(&x / l),
            mass: value(&a.mass, "mass", &mass_scale)?,
            rotary_inertia: value(&a.rotary_inertia, "rotary_inertia", &inertia_scale)?,
            kt: value(&a.kt, "kt", &kt_scale)?,
            kr: value(&a.kr, "kr", &kr_scale)?,
        };
        let one = Rational::from(1);
        let second = super::motion::RawAttachment {
            at: att.at.clone(),
            mass: value(&a.mass, "mass", &one)?,
            torsional_inertia: value(&a.torsional_inertia, "torsional_inertia", &one)?,
            ka: value(&a.ka, "ka", &one)?,
            ktheta: value(&a.ktheta, "ktheta", &one)?,
            sprung_ka: None,
        };
        if att
            == (Attachment {
                at: att.at.clone(),
                ..Attachment::default()
            })
            && second.is_empty()
        {
            return Err(fail(
                at_lit.line,
                &f("at"),
                "an attachment needs a mass, rotary_inertia, kt, kr, torsional_inertia, ka or ktheta",
            ));
        }
        attachments.push(att);
        second_attachments.push(second);
    }
    // named stations: [[station]] and every named attachment
    if doc.station.len() > MAX_ATTACHMENTS {
        return Err(AmdmError::description_too_large(
            "station",
            format!("more than {MAX_ATTACHMENTS} stations"),
        ));
    }
    for (i, st) in doc.station.iter().enumerate() {
        let f = |name: &str| format!("station[{}].{name}", i + 1);
        let name_lit = rd.lit(&st.name)?;
        let name = word(&name_lit, &f("name"))?;
        let at_lit = rd.lit(&st.at)?;
        let x = within_beam(number(&at_lit, &f("at"))?, &at_lit, &f("at"), &length)?;
        stations.push((
            name_lit.line,
            f("name"),
            NamedStation::new(name, Rational::from(&x / l)),
        ));
    }
    for (k, (line, field, st)) in stations.iter().enumerate() {
        if st.name.is_empty() {
            return Err(fail(*line, field, "a station's name may not be empty"));
        }
        if stations[..k].iter().any(|(_, _, other)| other.name == st.name) {
            return Err(fail(
                *line,
                field,
                format!("the name '{}' is given twice", printable(&st.name)),
            ));
        }
    }
    let stations: Vec<NamedStation> = stations.into_iter().map(|(_, _, s)| s).collect();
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
                        let x = within_beam(x, &lt, "load.at", &length)?;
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
    let tanks = super::tank::lower_tanks(&rd, &doc.tank, &reference, units, &length)?;
    if !sprung.is_empty() && (!doc.tank.is_empty() || !doc.flight.is_empty()) {
        return Err(AmdmError::description(
            "attachment",
            "sprung attachments (spring_kt, pivot_kr) are not carried through [[tank]] or [[flight]] states yet",
        ));
    }
    let dry = super::tank::Parts {
        segments: segments.clone(),
        added: added.clone(),
        segment_names: raw.iter().map(|r| r.name.clone()).collect(),
        attachments: attachments.clone(),
        attachment_names,
    };
    let second = super::motion::SecondOrder::lower(
        &raw.iter()
            .map(|r| super::motion::RawSection {
                line: r.line,
                field: r.field.clone(),
                from: r.from.clone(),
                to: r.to.clone(),
                rho_a: poly_axpby(&Rational::from(1), &r.rho_a, &Rational::from(1), &r.added),
                ea: r.ea.clone(),
                gj: r.gj.clone(),
                rho_ip: r.rho_ip.clone(),
            })
            .collect::<Vec<_>>(),
        &second_attachments,
        &reference,
        [ea_ref, gj_ref, rho_ip_ref],
    );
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
        stations,
        preset: if tanks.is_empty() { preset } else { None },
        beam: Beam::preset(Taper::Uniform, Rational::new())?,
        dry,
        tanks,
        flight: Vec::new(),
        fixed_reference,
        second,
        motion: crate::model::Motion::Bending,
        sprung,
    };
    if !file.tanks.is_empty() {
        // the file's own beam has every tank full
        file = file.with_tanks_full()?;
    }
    file.beam = file.beam_with(load.unwrap_or_default()).map_err(|e| match e {
        // a beam beyond a limit names where (an attachment, a segment)
        AmdmError::Description {
            limit_exceeded: true, ..
        } => e,
        other => AmdmError::description("segment", strip_argument(&other)),
    })?;
    file.flight = super::flight::lower_flight(&rd, &doc.flight, &file)?;
    Ok(file)
}

/// The message of a library error without its parameter or location.
pub(super) fn strip_argument(e: &AmdmError) -> String {
    match e {
        AmdmError::Invalid { .. } | AmdmError::LimitExceeded { .. } | AmdmError::Description { .. } => {
            e.message().to_string()
        }
        other => other.to_string(),
    }
}

/// One `[[segment]]` → one segment, or one per interval of a station table.
fn read_segment<N: Scalar, P: PolyNode>(
    rd: &Reader,
    s: &SegmentDoc<N, P>,
    index: usize,
    default_material: Option<&Material>,
) -> Result<Vec<RawSegment>> {
    let field = format!("segment[{index}]");
    let f = |name: &str| format!("{field}.{name}");
    let name = match &s.name {
        Some(n) => Some(word(&rd.lit(n)?, &f("name"))?),
        None => None,
    };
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
    let present: [(&str, bool); 13] = [
        ("ea", s.ea.is_some()),
        ("gj", s.gj.is_some()),
        ("rho_ip", s.rho_ip.is_some()),
        ("material", s.material.is_some()),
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
    let own_material = match &s.material {
        Some(m) => Some(read_material(rd, m, &f("material"))?),
        None => None,
    };
    // a tube's section comes from its own material, or from the file's when
    // it gives no ei and rho_a of its own
    let material = match (&own_material, shape.as_str()) {
        (Some(m), _) => Some(m.clone()),
        (None, "tube") if s.ei.is_none() && s.rho_a.is_none() => default_material.cloned(),
        _ => None,
    };
    let allowed: &[&str] = match shape.as_str() {
        "polynomial" | "uniform" => &["from", "to", "ei", "rho_a", "added_mass", "ea", "gj", "rho_ip"],
        "cone" => &["from", "to", "ei", "rho_a", "added_mass", "ratio", "ea", "gj", "rho_ip"],
        // a rectangle's polar moment is not a power of its depth
        "wedge" => &["from", "to", "ei", "rho_a", "added_mass", "ratio", "ea"],
        "tube" if material.is_some() => &["from", "to", "added_mass", "radius", "thickness", "material"],
        "tube" => &[
            "from",
            "to",
            "ei",
            "rho_a",
            "added_mass",
            "radius",
            "thickness",
            "ea",
            "gj",
            "rho_ip",
        ],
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
        "tube" if material.is_some() => &["from", "to", "radius", "thickness"],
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
        let mut rows = read_table(rd, s.table.as_ref().expect("checked"), &field)?;
        for r in &mut rows {
            r.name = name.clone();
        }
        return Ok(rows);
    }
    let from_lit = rd.lit(s.from.as_ref().expect("checked"))?;
    let line = from_lit.line;
    let from = number(&from_lit, &f("from"))?;
    let to = rd.num(s.to.as_ref().expect("checked"), &f("to"))?;
    if to <= from {
        return Err(fail(line, &f("to"), format!("to = {to} must exceed from = {from}")));
    }
    let len = Rational::from(&to - &from);
    // a material tube's section constants at its start (thin wall, π as PI_40)
    let from_material = |m: &Material| -> Result<[Option<(RationalPoly, usize)>; 5]> {
        let pair0 = |v: &Option<Vec<N>>, name: &str| -> Result<Rational> {
            let first = v.as_ref().and_then(|v| v.first()).expect("checked");
            let l = rd.lit(first)?;
            number(&l, &f(name))
        };
        let (r, t) = (pair0(&s.radius, "radius")?, pair0(&s.thickness, "thickness")?);
        let pi = pi_40();
        let rt = Rational::from(&r * &t);
        let r3t = Rational::from(&rt * &Rational::from(r.square_ref()));
        let two_pi = Rational::from(&pi * 2u32);
        let one = |v: Rational| Some((vec![v], line));
        Ok([
            one(Rational::from(&pi * &m.e) * &r3t),
            one(Rational::from(&two_pi * &m.rho) * &rt),
            one(Rational::from(&two_pi * &m.e) * &rt),
            m.g.as_ref().and_then(|g| one(Rational::from(&two_pi * g) * &r3t)),
            one(Rational::from(&two_pi * &m.rho) * &r3t),
        ])
    };
    let opt_poly = |p: &Option<P>, name: &str| -> Result<Option<(RationalPoly, usize)>> {
        p.as_ref().map(|p| rd.poly(p, &f(name))).transpose()
    };
    let [ei, rho_a, ea, gj, rho_ip] = match &material {
        Some(m) => from_material(m)?,
        None => [
            opt_poly(&s.ei, "ei")?,
            opt_poly(&s.rho_a, "rho_a")?,
            opt_poly(&s.ea, "ea")?,
            opt_poly(&s.gj, "gj")?,
            opt_poly(&s.rho_ip, "rho_ip")?,
        ],
    };
    let (ei, ei_line) = ei.expect("checked");
    let (rho_a, rho_line) = rho_a.expect("checked");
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
    // EA, GJ, ρI_p along the segment: the shape's powers of g (docs/vehicle-file.md)
    let mut second: [Option<RationalPoly>; 3] = [None, None, None];
    let second_data = [(ea, "ea"), (gj, "gj"), (rho_ip, "rho_ip")];
    let (ei_local, rho_local, preset) = match shape.as_str() {
        "polynomial" => {
            for (slot, (d, _)) in second.iter_mut().zip(second_data) {
                *slot = d.map(|d| d.0);
            }
            (ei, rho_a, None)
        }
        "uniform" => {
            let e = scalar(&ei, ei_line, "ei")?;
            let r = scalar(&rho_a, rho_line, "rho_a")?;
            for (slot, (d, name)) in second.iter_mut().zip(second_data) {
                if let Some((p, l)) = d {
                    *slot = Some(vec![scalar(&p, l, name)?]);
                }
            }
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
            // solid circle: A ∝ g², J ∝ g⁴; the wedge's A ∝ g
            for ((slot, (d, name)), power) in second.iter_mut().zip(second_data).zip([kq, 4, 4]) {
                if let Some((p, l)) = d {
                    *slot = Some(poly_scale(&poly_pow(&g, power), &scalar(&p, l, name)?));
                }
            }
            (
                poly_scale(&poly_pow(&g, kp), &e),
                poly_scale(&poly_pow(&g, kq), &r),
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
            let ei_shape = poly_mul(&poly_pow(&rr, 3), &tt);
            let rho_shape = poly_mul(&rr, &tt);
            // thin wall: A ∝ r t, J = I_p ∝ r³ t
            for ((slot, (d, name)), shape) in second
                .iter_mut()
                .zip(second_data)
                .zip([&rho_shape, &ei_shape, &ei_shape])
            {
                if let Some((p, l)) = d {
                    *slot = Some(poly_scale(shape, &scalar(&p, l, name)?));
                }
            }
            (poly_scale(&ei_shape, &e), poly_scale(&rho_shape, &r), None)
        }
        _ => unreachable!("shape checked above"),
    };
    // local s = x − from → global x
    let minus_from = Rational::from(-&from);
    let global = |p: &RationalPoly| compose_affine(p, &minus_from, &Rational::from(1));
    let [ea, gj, rho_ip] = second.map(|p| p.map(|p| global(&p)));
    Ok(vec![RawSegment {
        line,
        field,
        ei: global(&ei_local),
        rho_a: global(&rho_local),
        added: global(&added),
        from,
        to,
        preset,
        name,
        ea,
        gj,
        rho_ip,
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
                name: None,
                ea: None,
                gj: None,
                rho_ip: None,
            }
        })
        .collect())
}
