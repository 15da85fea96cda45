//! The second-order data of a vehicle file: EA (axial), GJ and ρI_p
//! (torsion) per segment, and each attachment's axial mass and spring `ka`
//! or torsional inertia and spring `ktheta`, nondimensional as in
//! docs/method.md §8 (λ1 = ω² ρA_ref l²/EA_ref, or ω² ρI_p,ref l²/GJ_ref).
//! [`VehicleFile::for_motion`] swaps them in for the bending data.

use super::{Reference, VehicleFile};
use crate::error::{AmdmError, Result};
use crate::model::{Attachment, Motion, RationalPoly, Segment, SprungAttachment, SprungKind};
use crate::poly::compose_affine;
use rug::Rational;

/// A segment's sections in file units and the global x.
pub(super) struct RawSection {
    pub(super) line: usize,
    pub(super) field: String,
    pub(super) from: Rational,
    pub(super) to: Rational,
    /// ρA with the added mass: what moves axially (propellant included).
    pub(super) rho_a: RationalPoly,
    pub(super) ea: Option<RationalPoly>,
    pub(super) gj: Option<RationalPoly>,
    pub(super) rho_ip: Option<RationalPoly>,
}

/// An attachment's second-order data in file units, at η.
pub(super) struct RawAttachment {
    pub(super) at: Rational,
    pub(super) mass: Rational,
    pub(super) torsional_inertia: Rational,
    pub(super) ka: Rational,
    pub(super) ktheta: Rational,
    /// A sprung mass's axial spring (N/m), when it has one: it is then a
    /// sprung mass of the axial beam, not a lumped mass.
    pub(super) sprung_ka: Option<Rational>,
}

impl RawAttachment {
    /// Nothing for axial or torsional motion.
    pub(super) fn is_empty(&self) -> bool {
        self.torsional_inertia == 0 && self.ka == 0 && self.ktheta == 0
    }
}

/// One motion's beam data, nondimensional, and its references.
#[derive(Clone, Debug)]
pub(super) struct Variant {
    segments: Vec<Segment>,
    attachments: Vec<Attachment>,
    sprung: Vec<SprungAttachment>,
    reference: Reference,
}

/// The axial and torsional variants, or why the file has none (the first
/// segment without the data, named by line and field).
#[derive(Clone, Debug)]
pub(super) struct SecondOrder {
    axial: std::result::Result<Variant, AmdmError>,
    torsion: std::result::Result<Variant, AmdmError>,
}

impl SecondOrder {
    /// No second-order data, for `why` (at `flight`).
    pub(super) fn unavailable(why: &str) -> SecondOrder {
        let e = AmdmError::description("flight", why);
        SecondOrder {
            axial: Err(e.clone()),
            torsion: Err(e),
        }
    }

    /// Both variants from the sections, attachments and references
    /// (`refs` = EA_ref, GJ_ref, ρI_p,ref; `None` where the first segment
    /// lacks the datum and the file sets no reference).
    pub(super) fn lower(
        sections: &[RawSection],
        attachments: &[RawAttachment],
        bending: &Reference,
        refs: [Option<Rational>; 3],
    ) -> SecondOrder {
        let [ea_ref, gj_ref, rho_ip_ref] = refs;
        let l = &bending.length;
        let to_eta = |p: &RationalPoly, scale: &Rational| -> RationalPoly {
            compose_affine(p, &Rational::new(), l)
                .into_iter()
                .map(|c| c / scale)
                .collect()
        };
        let missing = |s: &RawSection, key: &str, motion: &str, what: &str| {
            AmdmError::description(
                format!("line {}, {}.{key}", s.line, s.field),
                format!("missing: {motion} motion needs {what} on every segment (or a tube's material)"),
            )
        };
        let segments = |stiffness: fn(&RawSection) -> Option<&RationalPoly>,
                        mass: fn(&RawSection) -> Option<&RationalPoly>,
                        [p_ref, q_ref]: [&Rational; 2],
                        missing: &dyn Fn(&RawSection, bool) -> AmdmError|
         -> std::result::Result<Vec<Segment>, AmdmError> {
            sections
                .iter()
                .map(|s| {
                    let p = stiffness(s).ok_or_else(|| missing(s, true))?;
                    let q = mass(s).ok_or_else(|| missing(s, false))?;
                    Ok(Segment {
                        start: Rational::from(&s.from / l),
                        end: Rational::from(&s.to / l),
                        stiffness: to_eta(p, p_ref),
                        mass: to_eta(q, q_ref),
                        added_mass: Vec::new(),
                    })
                })
                .collect()
        };
        let reference = |p_ref: &Rational, q_ref: &Rational, motion: Motion| Reference {
            length: l.clone(),
            ei: p_ref.clone(),
            rho_a: q_ref.clone(),
            motion,
        };
        let lumps = |pick: fn(&RawAttachment) -> [&Rational; 2], [p_ref, q_ref]: [&Rational; 2]| -> Vec<Attachment> {
            attachments
                .iter()
                .filter(|a| a.sprung_ka.is_none())
                .filter_map(|a| {
                    let [m, k] = pick(a);
                    (*m != 0 || *k != 0).then(|| Attachment {
                        at: a.at.clone(),
                        // m in q_ref l, k in p_ref/l
                        mass: Rational::from(m / q_ref) / l,
                        kt: Rational::from(k * l) / p_ref,
                        ..Attachment::default()
                    })
                })
                .collect()
        };
        let first = &sections[0];
        let axial = match &ea_ref {
            None => Err(missing(first, "ea", "axial", "ea (N)")),
            Some(ea) => segments(|s| s.ea.as_ref(), |s| Some(&s.rho_a), [ea, &bending.rho_a], &|s, _| {
                missing(s, "ea", "axial", "ea (N)")
            })
            .map(|segments| Variant {
                segments,
                attachments: lumps(|a| [&a.mass, &a.ka], [ea, &bending.rho_a]),
                // m in ρA_ref l, k in EA_ref/l, as the lumps
                sprung: attachments
                    .iter()
                    .filter_map(|a| {
                        let k = a.sprung_ka.as_ref()?;
                        Some(SprungAttachment {
                            at: a.at.clone(),
                            mass: Rational::from(&a.mass / &bending.rho_a) / l,
                            kind: SprungKind::Translational {
                                k: Rational::from(k * l) / ea,
                            },
                        })
                    })
                    .collect(),
                reference: reference(ea, &bending.rho_a, Motion::Axial),
            }),
        };
        let torsion_missing = |s: &RawSection, stiffness: bool| {
            if stiffness {
                missing(s, "gj", "torsional", "gj (N·m²) and rho_ip (kg·m)")
            } else {
                missing(s, "rho_ip", "torsional", "gj (N·m²) and rho_ip (kg·m)")
            }
        };
        let torsion = match (&gj_ref, &rho_ip_ref) {
            (Some(gj), Some(rho_ip)) => {
                segments(|s| s.gj.as_ref(), |s| s.rho_ip.as_ref(), [gj, rho_ip], &torsion_missing).map(|segments| {
                    Variant {
                        segments,
                        attachments: lumps(|a| [&a.torsional_inertia, &a.ktheta], [gj, rho_ip]),
                        sprung: Vec::new(),
                        reference: reference(gj, rho_ip, Motion::Torsion),
                    }
                })
            }
            (None, _) => Err(torsion_missing(first, true)),
            (_, None) => Err(torsion_missing(first, false)),
        };
        SecondOrder { axial, torsion }
    }
}

impl VehicleFile {
    /// The same file read for `motion`: for axial motion the segments' EA
    /// and ρA (propellant included: it moves axially with its tank) and the
    /// attachments' `mass` and `ka`; for torsion GJ and ρI_p (the
    /// propellant does not twist with the wall) and `torsional_inertia` and
    /// `ktheta`; the references EA_ref (GJ_ref) and ρA_ref (ρI_p,ref) at
    /// x = 0 unless `[reference]` sets them (docs/vehicle-file.md).
    ///
    /// ```
    /// use amdm::model::Motion;
    /// use amdm::vehicle::{Format, VehicleFile};
    /// let text = "version = 1\nunits = \"nondimensional\"\n[[segment]]\nshape = \"uniform\"\nfrom = 0\nto = 1\nei = 1\nrho_a = 1\nea = 1\n";
    /// let v = VehicleFile::parse(text, Format::Toml).unwrap();
    /// assert_eq!(v.for_motion(Motion::Axial).unwrap().beam().motion(), Motion::Axial);
    /// let e = v.for_motion(Motion::Torsion).unwrap_err();
    /// assert!(e.to_string().starts_with("line 5, segment[1].gj: missing"), "{e}");
    /// ```
    ///
    /// # Errors
    ///
    /// [`AmdmError::Description`] naming the line and field of the first
    /// segment without the motion's data, at `tank` for a file with tanks
    /// (solved for bending only), and those of [`crate::model::Beam::for_motion`].
    pub fn for_motion(&self, motion: Motion) -> Result<VehicleFile> {
        let variant = match motion {
            Motion::Bending => return Ok(self.clone()),
            Motion::Axial => &self.second.axial,
            Motion::Torsion => &self.second.torsion,
        };
        let variant = variant.clone()?;
        if !self.tanks.is_empty() {
            return Err(AmdmError::description(
                "tank",
                format!(
                    "a file with [[tank]] tables is solved for bending only, not for {} motion",
                    motion.name()
                ),
            ));
        }
        let mut file = self.clone();
        file.added = vec![Vec::new(); variant.segments.len()];
        file.segments = variant.segments;
        file.attachments = variant.attachments;
        file.sprung = variant.sprung;
        file.reference = variant.reference;
        file.preset = None;
        file.motion = motion;
        file.beam = file.beam_with(self.beam.load().clone())?;
        Ok(file)
    }

    /// The motion the file's beam is read for ([`VehicleFile::for_motion`]).
    pub fn motion(&self) -> Motion {
        self.motion
    }
}
