//! The beam: taper, thrust and the coefficients of the governing ODE; builds
//! on `poly` and `exact`.
//!
//! The paper's Eq. (17), in its own divergence form,
//!
//! ```text
//! d²/dη² [ p(η) φ'' ] + λ2 d/dη [ N(η) φ' ] − λ1 q(η) φ = 0,   0 ≤ η ≤ 1,
//! ```
//!
//! is kept with polynomial coefficients (nothing is divided by (1 − βη)^k,
//! docs/paper-errata.md §2), so the recurrence of [`crate::series`] has a fixed number of terms.
//! The axial force is the thrust's inertia relief, `N(η) = 3 ∫₀^η q`, which for
//! the cone is the paper's `3η − 3βη² + β²η³` (Eq. 13); `λ2 = P l² / (3 E I0 ∫₀¹ q)`
//! for every taper (docs/method.md).

use crate::error::{AmdmError, Parameter, Result};
use crate::poly::{antiderivative, compose_affine, poly_axpby, poly_derivative, poly_eval};
use rug::Rational;
use serde::Serialize;

/// Cross-section families; β is the paper's taper parameter, α = 1 − β.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Taper {
    /// Solid circular cone (the paper): q = (1 − βη)², p = (1 − βη)⁴.
    Cone,
    /// Wedge of constant width: q = 1 − βη, p = (1 − βη)³.
    Wedge,
    /// Prismatic beam: q = p = 1 (β is irrelevant and must be 0).
    Uniform,
}

impl std::str::FromStr for Taper {
    type Err = AmdmError;

    /// Parse `cone`, `wedge` or `uniform` (the names of [`Taper::name`]).
    ///
    /// ```
    /// use amdm::model::Taper;
    /// assert_eq!("wedge".parse::<Taper>().unwrap(), Taper::Wedge);
    /// assert_eq!(
    ///     "conical".parse::<Taper>().unwrap_err().to_string(),
    ///     "taper: unknown taper 'conical' (cone, wedge, uniform)"
    /// );
    /// ```
    fn from_str(s: &str) -> Result<Taper> {
        match s {
            "cone" => Ok(Taper::Cone),
            "wedge" => Ok(Taper::Wedge),
            "uniform" => Ok(Taper::Uniform),
            _ => Err(AmdmError::invalid(
                Parameter::Taper,
                format!("unknown taper '{s}' (cone, wedge, uniform)"),
            )),
        }
    }
}

impl Taper {
    /// Name as used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Taper::Cone => "cone",
            Taper::Wedge => "wedge",
            Taper::Uniform => "uniform",
        }
    }

    /// Exponents (k_q, k_p) with q = (1 − βη)^k_q and p = (1 − βη)^k_p.
    fn exponents(self) -> (u32, u32) {
        match self {
            Taper::Cone => (2, 4),
            Taper::Wedge => (1, 3),
            Taper::Uniform => (0, 0),
        }
    }
}

/// Which form of the thrust term is solved.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub enum ThrustModel {
    /// The paper's Eq. (17): λ2 (N φ')' = λ2 (N φ'' + N' φ').  The default.
    #[serde(rename = "eq17")]
    #[default]
    Eq17,
    /// The paper's printed expansion Eq. (18), which drops N' φ' (docs/paper-errata.md §1).
    /// Offered only for comparison with the paper.
    #[serde(rename = "paper-eq18")]
    PaperEq18,
}

impl std::str::FromStr for ThrustModel {
    type Err = AmdmError;

    /// Parse `eq17` or `paper-eq18` (the names of [`ThrustModel::name`]).
    ///
    /// ```
    /// use amdm::model::ThrustModel;
    /// assert_eq!("paper-eq18".parse::<ThrustModel>().unwrap(), ThrustModel::PaperEq18);
    /// assert!("eq18".parse::<ThrustModel>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<ThrustModel> {
        match s {
            "eq17" => Ok(ThrustModel::Eq17),
            "paper-eq18" => Ok(ThrustModel::PaperEq18),
            _ => Err(AmdmError::invalid(
                Parameter::ThrustModel,
                format!("unknown model '{s}' (eq17, paper-eq18)"),
            )),
        }
    }
}

impl ThrustModel {
    /// Name as used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ThrustModel::Eq17 => "eq17",
            ThrustModel::PaperEq18 => "paper-eq18",
        }
    }
}

/// Which taper parameter the user gave (outputs report both).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TaperInput {
    /// The paper's β (Eq. 11–12).
    Beta,
    /// α = b1/b0 = 1 − β (the label of the paper's Tables 3–4, docs/paper-errata.md §4).
    Alpha,
}

/// A polynomial with rational coefficients, constant term first.
pub type RationalPoly = Vec<Rational>;

/// Where a thrust acts (docs/method.md §7).  η = 0 is the base (the aft
/// end, section A0), η = 1 the nose.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ThrustAt {
    /// The base, η = 0, pushing towards the nose: the engine of a rocket.
    Base,
    /// The nose, η = 1, pushing towards the base: the paper's load (its Eq. 13).
    Nose,
    /// An interior station η_T ∈ (0, 1), pushing towards the nose.
    Station(Rational),
}

impl ThrustAt {
    /// Parse `base`, `nose` or a station η_T ∈ [0, 1] (an exact number).
    ///
    /// ```
    /// use amdm::model::ThrustAt;
    /// use rug::Rational;
    /// assert_eq!(ThrustAt::parse("base").unwrap(), ThrustAt::Base);
    /// assert_eq!(ThrustAt::parse("1/2").unwrap(), ThrustAt::Station(Rational::from((1, 2))));
    /// assert_eq!(ThrustAt::parse("1").unwrap(), ThrustAt::Nose);
    /// assert!(ThrustAt::parse("3/2").is_err());
    /// ```
    ///
    /// # Errors
    ///
    /// [`AmdmError::Invalid`] for [`Parameter::ThrustStation`]: a word other than
    /// `base` or `nose`, or a station outside [0, 1].
    pub fn parse(s: &str) -> Result<ThrustAt> {
        match s {
            "base" => return Ok(ThrustAt::Base),
            "nose" => return Ok(ThrustAt::Nose),
            _ => {}
        }
        let eta = crate::exact::parse_rational(s, Parameter::ThrustStation).map_err(|_| {
            AmdmError::invalid(
                Parameter::ThrustStation,
                format!("'{s}' is not base, nose or a station η in [0, 1]"),
            )
        })?;
        ThrustAt::station(eta)
    }

    /// The thrust at station η_T: `Base` for 0, `Nose` for 1 (which then pushes
    /// towards the base, the paper's load), `Station` inside.
    ///
    /// # Errors
    ///
    /// [`AmdmError::Invalid`] for [`Parameter::ThrustStation`] outside [0, 1].
    pub fn station(eta: Rational) -> Result<ThrustAt> {
        if eta == 0 {
            Ok(ThrustAt::Base)
        } else if eta == 1 {
            Ok(ThrustAt::Nose)
        } else if eta > 0 && eta < 1 {
            Ok(ThrustAt::Station(eta))
        } else {
            Err(AmdmError::invalid(
                Parameter::ThrustStation,
                format!("station η = {eta} lies outside [0, 1]"),
            ))
        }
    }

    /// The station η_T.
    pub fn eta(&self) -> Rational {
        match self {
            ThrustAt::Base => Rational::new(),
            ThrustAt::Nose => Rational::from(1),
            ThrustAt::Station(e) => e.clone(),
        }
    }

    /// Short name for outputs: `base`, `nose` or the station.
    pub fn name(&self) -> String {
        match self {
            ThrustAt::Base => "base".into(),
            ThrustAt::Nose => "nose".into(),
            ThrustAt::Station(e) => e.to_string(),
        }
    }
}

/// The law that gives the axial compression C(η) = λ2 N(η) E I_ref / l²
/// (the paper's Eq. 9–13 generalised, docs/method.md §7).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LoadLaw {
    /// A free-flying body pushed by a follower thrust P at one station, held
    /// by its own inertia (inertia relief): the section at η carries the
    /// inertia of the mass on the far side of it from the thrust,
    /// N(η) = 3·(that mass)/(ρA_ref l), so that P l²/(E I_ref) = 3 λ2 M̄ with
    /// M̄ the whole mass (point masses included) over ρA_ref l — the paper's λ2
    /// for every taper.  The follower's sideways part cancels N φ′ where it
    /// acts, so a thrusting end stays plainly free.
    InertiaRelief(ThrustAt),
    /// A constant compression N = 1 from a force at one end (`Base` or `Nose`),
    /// reacted at the other end: λ2 = P l²/(E I_ref).  `follower: true` is a
    /// tangential force (Beck's column: clamped at the base, follower force at
    /// the free nose); `false` a dead load of fixed direction, for which the
    /// shear at the loaded end includes N φ′.
    EndForce {
        /// The end the force acts at.
        at: ThrustAt,
        /// Tangential (follower) rather than of fixed direction (dead).
        follower: bool,
    },
    /// A given shape N(η) (compression positive, exact polynomial), a dead
    /// load: λ2 N(η) is C(η) l²/(E I_ref).
    Given(RationalPoly),
}

impl LoadLaw {
    /// The paper's load: inertia relief with the thrust at the nose (Eq. 13).
    pub fn paper() -> LoadLaw {
        LoadLaw::InertiaRelief(ThrustAt::Nose)
    }

    /// A sentence for outputs: where the load acts and how it is carried.
    pub fn describe(&self) -> String {
        match self {
            LoadLaw::InertiaRelief(ThrustAt::Base) => "thrust at the base (η = 0), inertia relief".into(),
            LoadLaw::InertiaRelief(ThrustAt::Nose) => {
                "thrust at the nose (η = 1), inertia relief: the paper's load (Eq. 13)".into()
            }
            LoadLaw::InertiaRelief(at) => format!("thrust at η = {}, inertia relief", at.name()),
            LoadLaw::EndForce { at, follower } => format!(
                "constant {} force at the {}",
                if *follower { "follower" } else { "dead" },
                if *at == ThrustAt::Base {
                    "base (η = 0)"
                } else {
                    "nose (η = 1)"
                }
            ),
            LoadLaw::Given(_) => "given axial force N(η), dead load".into(),
        }
    }
}

impl Default for LoadLaw {
    /// Thrust at the base with inertia relief: the rocket's engine.
    fn default() -> Self {
        LoadLaw::InertiaRelief(ThrustAt::Base)
    }
}

/// One piece of the beam on [start, end] ⊂ [0, 1], with polynomial stiffness,
/// mass and axial force in the global η (nondimensional: EI/EI_ref,
/// ρA/ρA_ref, λ2-scaled compression).  Pieces meet at [`Station`]s.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Piece {
    /// Left end η_a.
    pub start: Rational,
    /// Right end η_b > η_a.
    pub end: Rational,
    /// p(η) = EI(η)/EI_ref.
    pub stiffness: RationalPoly,
    /// q(η) = ρA(η)/ρA_ref, non-structural mass (propellant) included.
    pub mass: RationalPoly,
    /// N(η) on this piece.
    pub axial: RationalPoly,
}

/// What sits at one station η_s (an end, a junction of pieces, or a point
/// inside a segment): a point mass m with rotary inertia J, springs to ground
/// (translational k_t, rotational k_r), and the part of the jump of N carried
/// by a follower force there.  All nondimensional: m in ρA_ref l, J in
/// ρA_ref l³, k_t in E I_ref / l³, k_r in E I_ref / l.  The jump conditions
/// (docs/method.md §7) are, with M = p φ″ and S = (p φ″)′ + λ2 N φ′,
///
/// ```text
/// [φ] = [φ′] = 0,   [M] = (k_r − λ1 J) φ′,   [S] = (λ1 m − k_t) φ + λ2 F φ′,
/// ```
///
/// F the follower part of \[N\] (a dead jump, e.g. the inertia of a point mass
/// under inertia relief, sits inside S and needs no term).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Station {
    /// η_s.
    pub at: Rational,
    /// Point mass m.
    pub mass: Rational,
    /// Rotary inertia J.
    pub rotary_inertia: Rational,
    /// Translational spring to ground k_t.
    pub kt: Rational,
    /// Rotational spring to ground k_r.
    pub kr: Rational,
    /// F: the jump of N (going towards larger η) carried by a follower force.
    pub follower: Rational,
}

impl Station {
    /// A bare junction at η.
    pub fn at(eta: Rational) -> Station {
        Station {
            at: eta,
            ..Station::default()
        }
    }

    /// True when the station changes nothing: no mass, inertia, springs or
    /// follower force.
    pub fn is_trivial(&self) -> bool {
        self.mass == 0 && self.rotary_inertia == 0 && self.kt == 0 && self.kr == 0 && self.follower == 0
    }

    /// True when the station carries a spring to ground.
    pub fn has_spring(&self) -> bool {
        self.kt != 0 || self.kr != 0
    }
}

/// A segment of a general beam as a user gives it: stiffness and mass
/// polynomials in the global η on [start, end].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Segment {
    /// η_a.
    pub start: Rational,
    /// η_b.
    pub end: Rational,
    /// p(η) = EI/EI_ref, positive on [η_a, η_b].
    pub stiffness: RationalPoly,
    /// Structural mass ρA/ρA_ref, positive on [η_a, η_b].
    pub mass: RationalPoly,
    /// Non-structural mass (propellant, equipment), ≥ 0: mass without stiffness.
    pub added_mass: RationalPoly,
}

/// A point of the beam the user names (a gimbal, an IMU, an attachment),
/// where the modal data are reported.
///
/// ```
/// use amdm::model::NamedStation;
/// let imu = NamedStation::new("IMU", rug::Rational::from((9, 10)));
/// assert_eq!((imu.name.as_str(), imu.at.clone()), ("IMU", rug::Rational::from((9, 10))));
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NamedStation {
    /// Its name, as given.
    pub name: String,
    /// η = x/l of the station.
    pub at: Rational,
}

impl NamedStation {
    /// The station `name` at η = `at`.
    pub fn new(name: impl Into<String>, at: Rational) -> Self {
        NamedStation { name: name.into(), at }
    }
}

/// A point mass, rotary inertia or spring at a station, as a user gives it.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Attachment {
    /// η ∈ [0, 1].
    pub at: Rational,
    /// Point mass m (ρA_ref l).
    pub mass: Rational,
    /// Rotary inertia J (ρA_ref l³).
    pub rotary_inertia: Rational,
    /// Translational spring k_t (E I_ref / l³).
    pub kt: Rational,
    /// Rotational spring k_r (E I_ref / l).
    pub kr: Rational,
}

/// How a sprung attachment is held at its station (docs/method.md §7.6).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SprungKind {
    /// A mass on a lateral spring k (E I_ref / l³) between it and the
    /// station: the mass has its own lateral coordinate z, and the spring
    /// pushes the beam with k (z − φ).
    Translational {
        /// The spring k between the mass and the station.
        k: Rational,
    },
    /// A rigid body pinned at the station (its pivot moves with φ there) and
    /// held by a rotational spring k_r (E I_ref / l) between its angle θ and
    /// the beam's slope φ′: the engine on its gimbal and actuator.
    Pivoting {
        /// The rotational spring k_r between θ and φ′.
        kr: Rational,
        /// c: the centre of mass's offset from the pivot along the axis (l),
        /// negative towards η = 0 (aft).
        cg_offset: Rational,
        /// J_cg: the body's moment of inertia about its centre of mass
        /// (ρA_ref l³).
        inertia_cg: Rational,
    },
}

/// An attachment with its own degree of freedom: a sprung mass or a body on
/// a rotational spring at station η ∈ [0, 1] (docs/method.md §7.6).  Its
/// unknown (z or θ) joins the beam's two basis amplitudes in a bordered
/// determinant, so the frequency determinant stays entire and its zeros are
/// exactly the coupled system's eigenvalues, the attachment's own included.
///
/// ```
/// use amdm::model::{Beam, SprungAttachment, SprungKind, Taper};
/// use rug::Rational;
/// let slosh = SprungAttachment {
///     at: Rational::from((1, 2)),
///     mass: Rational::from((1, 10)),
///     kind: SprungKind::Translational { k: Rational::from(20) },
/// };
/// assert_eq!(slosh.own_lambda1(), Rational::from(200)); // k/m
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap().with_sprung(vec![slosh]).unwrap();
/// assert_eq!(beam.sprung().len(), 1);
/// assert_eq!(beam.pieces().len(), 2); // the station η = 1/2 is a cut
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SprungAttachment {
    /// η of the station (of the pivot, for a pivoting body).
    pub at: Rational,
    /// The attachment's mass m (ρA_ref l), > 0.
    pub mass: Rational,
    /// How it is held.
    pub kind: SprungKind,
}

impl SprungAttachment {
    /// The attachment's own eigenvalue on a clamped station, the pole of the
    /// eliminated jump: k/m, or k_r/J_p with J_p = J_cg + m c² the inertia
    /// about the pivot.
    pub fn own_lambda1(&self) -> Rational {
        match &self.kind {
            SprungKind::Translational { k } => Rational::from(k / &self.mass),
            SprungKind::Pivoting { kr, .. } => Rational::from(kr / &self.pivot_inertia()),
        }
    }

    /// J_p = J_cg + m c², the inertia about the pivot (0 for a sprung mass).
    pub fn pivot_inertia(&self) -> Rational {
        match &self.kind {
            SprungKind::Translational { .. } => Rational::new(),
            SprungKind::Pivoting {
                cg_offset, inertia_cg, ..
            } => Rational::from(cg_offset.square_ref()) * &self.mass + inertia_cg,
        }
    }

    /// Check the attachment's data: η ∈ [0, 1], m > 0, the spring > 0,
    /// J_cg ≥ 0, and the body's centre of mass η + c inside [0, 1] (a body
    /// whose centre lies beyond the vehicle's ends is not an attachment of
    /// it).
    ///
    /// # Errors
    ///
    /// [`AmdmError::Description`] at `attachment`, naming the quantity.
    pub fn check(&self) -> Result<()> {
        let bad = |m: String| Err(AmdmError::description("attachment", m));
        if self.at < 0 || self.at > 1 {
            return bad(format!("sprung attachment at η = {} lies outside [0, 1]", self.at));
        }
        if self.mass <= 0 {
            return bad(format!("a sprung attachment's mass must be > 0 (got {})", self.mass));
        }
        match &self.kind {
            SprungKind::Translational { k } if *k <= 0 => bad(format!("spring_kt must be > 0 (got {k})")),
            SprungKind::Pivoting { kr, .. } if *kr <= 0 => bad(format!("pivot_kr must be > 0 (got {kr})")),
            SprungKind::Pivoting { inertia_cg, .. } if *inertia_cg < 0 => {
                bad(format!("inertia_cg must be ≥ 0 (got {inertia_cg})"))
            }
            SprungKind::Pivoting { cg_offset, .. } => {
                let cg = Rational::from(&self.at + cg_offset);
                if !(0..=1).contains(&cg) {
                    return bad(format!(
                        "cg_offset {cg_offset} puts the centre of mass at η = {cg}, outside the vehicle [0, 1]"
                    ));
                }
                Ok(())
            }
            SprungKind::Translational { .. } => Ok(()),
        }
    }
}

/// The beam of Eq. (17): pieces with polynomial stiffness p, mass q and axial
/// force N, the stations between them, and the load law that gave N.  A
/// preset is one piece with bare stations at its ends.
///
/// ```
/// use amdm::model::{Beam, LoadLaw, Taper};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Cone, Rational::from((3, 4))).unwrap().with_load(LoadLaw::paper()).unwrap();
/// // the paper's load: N(η) = 3η − 3βη² + β²η³ (Eq. 13, 17)
/// assert_eq!(beam.axial_force()[1], Rational::from(3));
/// assert_eq!(beam.axial_force()[2], Rational::from((-9, 4)));
/// assert_eq!(beam.axial_force()[3], Rational::from((9, 16)));
/// ```
#[derive(Clone, Debug)]
pub struct Beam {
    taper: Option<Taper>,
    beta: Rational,
    segments: Vec<Segment>,
    attachments: Vec<Attachment>,
    load: LoadLaw,
    pieces: Vec<Piece>,
    stations: Vec<Station>,
    motion: Motion,
    sprung: Vec<SprungAttachment>,
}

/// The motion a beam's equation describes (docs/method.md §8).
///
/// Bending is Eq. (17), fourth order.  Axial and torsional motion are the
/// second-order wave equations (p u′)′ + λ1 q u = 0 with p = EA/EA_ref,
/// q = ρA/ρA_ref (axial) or p = GJ/GJ_ref, q = ρI_p/ρI_p,ref (torsion),
/// λ1 = ω² q_ref l²/p_ref; the two differ only in what the vehicle file
/// reads into p, q and the stations, so the engine treats them alike.
///
/// ```
/// use amdm::model::{Motion, Order};
/// assert_eq!("axial".parse::<Motion>().unwrap().order(), Order::Second);
/// assert_eq!(Motion::default(), Motion::Bending);
/// assert!("twist".parse::<Motion>().is_err());
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Motion {
    /// Lateral bending, Eq. (17).
    #[default]
    Bending,
    /// Longitudinal (axial) motion u(η): (EA u′)′ + ω² ρA u = 0.
    Axial,
    /// Twist θ(η) about the axis: (GJ θ′)′ + ω² ρI_p θ = 0.
    Torsion,
}

impl Motion {
    /// The order of the motion's differential equation.
    pub fn order(self) -> Order {
        match self {
            Motion::Bending => Order::Fourth,
            Motion::Axial | Motion::Torsion => Order::Second,
        }
    }

    /// The name used on the command line and in outputs.
    pub fn name(self) -> &'static str {
        match self {
            Motion::Bending => "bending",
            Motion::Axial => "axial",
            Motion::Torsion => "torsion",
        }
    }
}

impl std::str::FromStr for Motion {
    type Err = AmdmError;

    /// Parse `bending`, `axial` or `torsion`.
    fn from_str(s: &str) -> Result<Motion> {
        match s {
            "bending" => Ok(Motion::Bending),
            "axial" => Ok(Motion::Axial),
            "torsion" => Ok(Motion::Torsion),
            _ => Err(AmdmError::invalid(
                Parameter::Motion,
                format!("unknown motion '{s}' (bending, axial, torsion)"),
            )),
        }
    }
}

/// The order of the equation an [`OdeCoefficients`] belongs to.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Order {
    /// (p φ″)″ + λ2 (a2 φ″ + a1 φ′) − λ1 q φ = 0: bending, Eq. (17).
    #[default]
    Fourth,
    /// (p u′)′ + λ1 q u = 0: axial or torsional motion (a2, a1 unused).
    Second,
}

impl Order {
    /// The number of initial data of a solution: 4 or 2.
    pub fn count(self) -> usize {
        match self {
            Order::Fourth => 4,
            Order::Second => 2,
        }
    }
}

/// Coefficients of the ODE in the form used by the recurrence:
/// `(p φ'')'' + λ2 (a2 φ'' + a1 φ') − λ1 q φ = 0` ([`Order::Fourth`]), or
/// `(p u')' + λ1 q u = 0` ([`Order::Second`], a2 and a1 empty).
#[derive(Clone, Debug)]
pub struct OdeCoefficients {
    /// Bending stiffness p(η) = EI(η)/EI0.
    pub p: RationalPoly,
    /// Multiplier of λ2 φ'': N(η).
    pub a2: RationalPoly,
    /// Multiplier of λ2 φ': N'(η) for Eq. (17), zero for the paper's Eq. (18).
    pub a1: RationalPoly,
    /// Mass per length q(η) = ρA(η)/(ρA0).
    pub q: RationalPoly,
    /// Which equation: fourth order (bending) or second (axial, torsion).
    pub order: Order,
}

impl OdeCoefficients {
    /// The same equation in the local variable t of η = center + step·t:
    /// p(center + step·t), step² N, step³ N' and step⁴ q (the chain rule
    /// d/dη = step⁻¹ d/dt applied to Eq. 17, multiplied through by step⁴;
    /// step² q for the second-order equation, multiplied by step²).  A
    /// negative step expands towards smaller η (the tip expansion of
    /// `crate::certify` uses center 1, step −h).
    ///
    /// ```
    /// use amdm::model::{Beam, Taper, ThrustModel};
    /// use rug::Rational;
    /// let ode = Beam::preset(Taper::Cone, Rational::from(1)).unwrap().ode(ThrustModel::Eq17);
    /// // the sharp cone about its tip: p = (1 − η)⁴ = (x/2)⁴ with η = 1 − x/2
    /// let tip = ode.recentred(&Rational::from(1), &Rational::from((-1, 2)));
    /// assert_eq!(tip.p, vec![Rational::new(), Rational::new(), Rational::new(), Rational::new(), Rational::from((1, 16))]);
    /// ```
    pub fn recentred(&self, center: &Rational, step: &Rational) -> OdeCoefficients {
        let scaled = |poly: &[Rational], power: u32| {
            let w = rug::ops::Pow::pow(step.clone(), power);
            compose_affine(poly, center, step).into_iter().map(|c| c * &w).collect()
        };
        OdeCoefficients {
            p: compose_affine(&self.p, center, step),
            a2: scaled(&self.a2, 2),
            a1: scaled(&self.a1, 3),
            q: scaled(&self.q, self.order.count() as u32),
            order: self.order,
        }
    }
}

/// `(1 − βη)^k` expanded exactly.
fn one_minus_beta_eta_pow(beta: &Rational, k: u32) -> RationalPoly {
    let mut poly = vec![Rational::from(1)];
    for _ in 0..k {
        let mut next = vec![Rational::new(); poly.len() + 1];
        for (i, c) in poly.iter().enumerate() {
            next[i] += c;
            next[i + 1] -= Rational::from(c * beta);
        }
        poly = next;
    }
    poly
}

/// Most subdivisions [`positive_on`] tries before giving up.
const POSITIVITY_DEPTH: u32 = 24;

/// Whether `poly > 0` on [a, b], proved exactly: the Bernstein coefficients of
/// poly(a + (b − a)t) on [0, 1], subdivided by de Casteljau until all are
/// positive (then poly > 0) or a sampled value is ≤ 0 (then it is not).
/// `None` if neither is settled within 2^24 pieces (a root very close to the
/// interval).
///
/// ```
/// use amdm::model::positive_on;
/// use rug::Rational;
/// let p = vec![Rational::from(1), Rational::from(-2), Rational::from(1)]; // (1 − η)²
/// assert_eq!(positive_on(&p, &Rational::new(), &Rational::from((1, 2))), Some(true));
/// assert_eq!(positive_on(&p, &Rational::new(), &Rational::from(1)), Some(false));
/// ```
pub fn positive_on(poly: &[Rational], a: &Rational, b: &Rational) -> Option<bool> {
    let local = compose_affine(poly, a, &Rational::from(b - a));
    if local.is_empty() {
        return Some(false);
    }
    // power basis → Bernstein basis: b_i = Σ_{k≤i} C(i,k)/C(n,k) c_k
    let n = local.len() - 1;
    let binom = |n: usize, k: usize| -> rug::Integer { rug::Integer::from(n).binomial(k as u32) };
    let bern: Vec<Rational> = (0..=n)
        .map(|i| {
            (0..=i)
                .map(|k| Rational::from((binom(i, k), binom(n, k))) * &local[k])
                .sum()
        })
        .collect();
    let mut stack = vec![(bern, 0u32)];
    while let Some((b, depth)) = stack.pop() {
        if b[0] <= 0 || b[n] <= 0 {
            return Some(false); // the values at the piece's ends
        }
        if b.iter().all(|c| *c > 0) {
            continue;
        }
        if depth >= POSITIVITY_DEPTH {
            return None;
        }
        // de Casteljau at t = 1/2
        let mut work = b.clone();
        let mut left = vec![work[0].clone()];
        let mut right = vec![work[n].clone()];
        for level in 1..=n {
            for i in 0..=(n - level) {
                work[i] = Rational::from(&work[i] + &work[i + 1]) / 2u32;
            }
            left.push(work[0].clone());
            right.push(work[n - level].clone());
        }
        right.reverse();
        stack.push((left, depth + 1));
        stack.push((right, depth + 1));
    }
    Some(true)
}

/// The largest flare accepted for the presets: α = 1 − β ≤ 16 (β ≥ −15).
pub const MIN_PRESET_BETA: i32 = -15;

/// β = 1 − α of a preset given by its diameter ratio α = b1/b0 (the label of
/// the paper's Tables 3–4), checked: α ∈ [0, 1 − [`MIN_PRESET_BETA`]] and no
/// longer than [`crate::limits::check_taper`] allows.
///
/// ```
/// use amdm::model::beta_of_alpha;
/// use rug::Rational;
/// assert_eq!(beta_of_alpha(&Rational::from((1, 4))).unwrap(), Rational::from((3, 4)));
/// assert!(beta_of_alpha(&Rational::from(17)).is_err());
/// ```
///
/// # Errors
///
/// [`AmdmError::Invalid`] for [`Parameter::Alpha`] outside the range,
/// [`AmdmError::LimitExceeded`] for one too long.
pub fn beta_of_alpha(alpha: &Rational) -> Result<Rational> {
    crate::limits::check_taper(alpha, Parameter::Alpha)?;
    let max_alpha = 1 - MIN_PRESET_BETA;
    if *alpha < 0 || *alpha > max_alpha {
        return Err(AmdmError::invalid(
            Parameter::Alpha,
            format!(
                "α = {alpha} must lie in [0, {max_alpha}] (α = b1/b0 = 1 − β; α = 0 is the sharp tip, α > 1 flares)"
            ),
        ));
    }
    Ok(Rational::from(1) - alpha)
}

impl Beam {
    /// One of the preset tapers with exact β ∈ [−15, 1], thrust at the base
    /// ([`LoadLaw::default`]; [`Beam::with_load`] changes it).  β = 1 is the
    /// sharp tip (complete cone, paper Table 2): the section vanishes at
    /// η = 1, a regular singular point that only the certified path handles
    /// (Frobenius expansion at the tip, docs/method.md §5); β < 0 (α > 1) is a
    /// body that flares towards η = 1; the uniform beam needs β = 0.
    ///
    /// # Errors
    ///
    /// [`AmdmError::Invalid`] for [`Parameter::Beta`]: β ≠ 0 on the uniform
    /// taper, or β below [`MIN_PRESET_BETA`] or above 1.
    pub fn preset(taper: Taper, beta: Rational) -> Result<Beam> {
        if taper == Taper::Uniform && beta != 0 {
            return Err(AmdmError::invalid(
                Parameter::Beta,
                "the uniform taper has β = 0 (α = 1); give a cone or wedge for a tapered beam",
            ));
        }
        if !(MIN_PRESET_BETA..=1).contains(&beta) {
            return Err(AmdmError::invalid(
                Parameter::Beta,
                format!(
                    "β = {beta} is outside [{MIN_PRESET_BETA}, 1] (α = 1 − β must lie in [0, {}]; β = 1 is the sharp tip)",
                    1 - MIN_PRESET_BETA
                ),
            ));
        }
        let (kq, kp) = taper.exponents();
        let segment = Segment {
            start: Rational::new(),
            end: Rational::from(1),
            stiffness: one_minus_beta_eta_pow(&beta, kp),
            mass: one_minus_beta_eta_pow(&beta, kq),
            added_mass: Vec::new(),
        };
        let mut beam = Beam::assemble(vec![segment], Vec::new(), LoadLaw::default(), true)?;
        beam.taper = Some(taper);
        beam.beta = beta;
        Ok(beam)
    }

    /// [`Beam::preset`] with the request limits a caller's input must meet:
    /// β no longer than [`crate::limits::check_taper`] allows (the series'
    /// exact coefficients grow with its bits).
    ///
    /// ```
    /// use amdm::model::{Beam, Taper};
    /// use rug::{Integer, Rational};
    /// assert!(Beam::preset_checked(Taper::Cone, Rational::from((3, 4))).is_ok());
    /// let long = Rational::from((1, Integer::from(1) << 300u32));
    /// assert!(Beam::preset_checked(Taper::Cone, long).is_err());
    /// ```
    ///
    /// # Errors
    ///
    /// [`AmdmError::LimitExceeded`] for [`Parameter::Beta`] when β is too
    /// long; the errors of [`Beam::preset`].
    pub fn preset_checked(taper: Taper, beta: Rational) -> Result<Beam> {
        crate::limits::check_taper(&beta, Parameter::Beta)?;
        Beam::preset(taper, beta)
    }

    /// A preset's section read for `motion`: for axial motion p = q = A/A0,
    /// (1 − βη)² for the solid cone, 1 − βη for the wedge, 1 for the uniform
    /// bar; for torsion p = q = J/J0 = (1 − βη)⁴ (cone) or 1 (uniform); for
    /// bending [`Beam::preset_checked`].  The wave speed √(E/ρ) (√(G/ρ)) is the
    /// same along the body, only the section changes (docs/method.md §8).
    ///
    /// ```
    /// use amdm::model::{Beam, Motion, Taper};
    /// use rug::Rational;
    /// let cone = Beam::preset_for_motion(Taper::Cone, Rational::from((1, 2)), Motion::Axial).unwrap();
    /// assert_eq!(cone.stiffness(), cone.mass()); // (1 − η/2)² both
    /// assert!(Beam::preset_for_motion(Taper::Wedge, Rational::from((1, 2)), Motion::Torsion).is_err());
    /// ```
    ///
    /// # Errors
    ///
    /// Those of [`Beam::preset_checked`]; [`AmdmError::Invalid`] for
    /// [`Parameter::Taper`] for the wedge in torsion (a rectangle's polar
    /// moment is not a power of its depth) and for [`Parameter::Beta`] at the
    /// sharp tip (no section to carry a force at η = 1).
    pub fn preset_for_motion(taper: Taper, beta: Rational, motion: Motion) -> Result<Beam> {
        let bending = Beam::preset_checked(taper, beta.clone())?;
        if motion == Motion::Bending {
            return Ok(bending);
        }
        if beta == 1 && taper != Taper::Uniform {
            return Err(AmdmError::invalid(
                Parameter::Beta,
                format!(
                    "the sharp tip (β = 1) has no section at η = 1: {} motion needs β < 1",
                    motion.name()
                ),
            ));
        }
        let power = match (taper, motion) {
            (Taper::Uniform, _) => 0,
            (Taper::Cone, Motion::Axial) => 2,
            (Taper::Cone, _) => 4,
            (Taper::Wedge, Motion::Axial) => 1,
            (Taper::Wedge, _) => {
                return Err(AmdmError::invalid(
                    Parameter::Taper,
                    "the wedge's polar moment is not a power of its depth: torsion is solved for the cone and the uniform shaft",
                ));
            }
        };
        let section = one_minus_beta_eta_pow(&beta, power);
        let segment = Segment {
            start: Rational::new(),
            end: Rational::from(1),
            stiffness: section.clone(),
            mass: section,
            added_mass: Vec::new(),
        };
        let mut beam =
            Beam::from_segments(vec![segment], Vec::new(), LoadLaw::Given(Vec::new()))?.for_motion(motion)?;
        beam.taper = Some(taper);
        beam.beta = beta;
        Ok(beam)
    }

    /// A one-piece beam with polynomial stiffness `p` and mass `q` (rational
    /// coefficients, constant term first), both proved positive on [0, 1],
    /// normalised p(0) = q(0) = 1 (Eq. 16); thrust at the base.
    ///
    /// # Errors
    ///
    /// [`AmdmError::Description`] when p(0) or q(0) is not 1 or p, q are not
    /// proved positive on [0, 1].
    pub fn general(stiffness: RationalPoly, mass: RationalPoly) -> Result<Beam> {
        let at0 = |p: &[Rational]| poly_eval(p, &Rational::new());
        if at0(&stiffness) != 1 || at0(&mass) != 1 {
            return Err(AmdmError::description("stiffness/mass", "p(0) and q(0) must equal 1"));
        }
        let segment = Segment {
            start: Rational::new(),
            end: Rational::from(1),
            stiffness,
            mass,
            added_mass: Vec::new(),
        };
        Beam::assemble(vec![segment], Vec::new(), LoadLaw::default(), false)
    }

    /// A general beam: segments covering [0, 1] in order, point masses and
    /// springs at any stations, and the load law.  Every stiffness and mass is
    /// proved positive on its segment (added mass ≥ 0); the pieces are the
    /// segments split at every attachment and at the thrust station, and N is
    /// formed on each piece from the load law (docs/method.md §7).
    ///
    /// ```
    /// use amdm::model::{Attachment, Beam, LoadLaw, Segment};
    /// use rug::Rational;
    /// let r = |a: i32, b: i32| Rational::from((a, b));
    /// // a uniform beam with half its mass at the nose, thrust at the base
    /// let seg = Segment { start: r(0, 1), end: r(1, 1), stiffness: vec![r(1, 1)], mass: vec![r(1, 1)], added_mass: vec![] };
    /// let tip = Attachment { at: r(1, 1), mass: r(1, 2), ..Attachment::default() };
    /// let beam = Beam::from_segments(vec![seg], vec![tip], LoadLaw::default()).unwrap();
    /// // N(η) = 3·(mass ahead) = 3(1 − η + 1/2)
    /// assert_eq!(beam.pieces()[0].axial, vec![r(9, 2), r(-3, 1)]);
    /// assert_eq!(beam.total_mass(), r(3, 2));
    /// ```
    ///
    /// # Errors
    ///
    /// [`AmdmError::Description`] naming the segment or attachment that does
    /// not fit (gaps, non-positive stiffness or mass, a range beyond the limits).
    pub fn from_segments(segments: Vec<Segment>, attachments: Vec<Attachment>, load: LoadLaw) -> Result<Beam> {
        Beam::assemble(segments, attachments, load, false)
    }

    /// The same beam under another load law.
    ///
    /// # Errors
    ///
    /// Those of [`Beam::from_segments`] under the new load (a load this beam
    /// cannot carry, such as an end force on a sharp tip).
    pub fn with_load(&self, load: LoadLaw) -> Result<Beam> {
        let mut beam = Beam::assemble(
            self.segments.clone(),
            self.attachments.clone(),
            load,
            self.taper.is_some(),
        )?;
        beam.taper = self.taper;
        beam.beta = self.beta.clone();
        beam.motion = self.motion;
        beam.sprung = self.sprung.clone();
        Ok(beam)
    }

    /// The same beam with the sprung attachments `sprung` (docs/method.md
    /// §7.6), replacing any it had: each is checked
    /// ([`SprungAttachment::check`]) and its station becomes a cut, so the
    /// continuation stops there.  On a beam read for axial motion a sprung
    /// mass moves along the axis on its spring (docs/method.md §8.5).
    ///
    /// # Errors
    ///
    /// [`AmdmError::Description`] at `attachment` for data that fail the
    /// check, for more than [`crate::limits::MAX_SPRUNG_ATTACHMENTS`], or for
    /// a pivoting body on a beam read for axial or torsional motion.
    pub fn with_sprung(&self, sprung: Vec<SprungAttachment>) -> Result<Beam> {
        if sprung.len() > crate::limits::MAX_SPRUNG_ATTACHMENTS {
            return Err(AmdmError::description_too_large(
                "attachment",
                format!(
                    "more than {} sprung attachments (the bordered determinant grows as 2^s)",
                    crate::limits::MAX_SPRUNG_ATTACHMENTS
                ),
            ));
        }
        // a second-order beam carries sprung masses on their axial springs
        // (docs/method.md §8.5); a pivoting body has no second-order own
        // coordinate (its pivot moves it axially: a point mass there)
        if self.motion.order() == Order::Second && sprung.iter().any(|s| matches!(s.kind, SprungKind::Pivoting { .. }))
        {
            return Err(AmdmError::description(
                "attachment",
                format!(
                    "a body on its pivot (pivot_kr) is solved for bending only, not {} motion",
                    self.motion.name()
                ),
            ));
        }
        for s in &sprung {
            s.check()?;
        }
        let mut attachments = self.attachments.clone();
        for s in &sprung {
            if !self.stations.iter().any(|st| st.at == s.at) {
                // a bare cut: the station's own jump is the identity
                attachments.push(Attachment {
                    at: s.at.clone(),
                    ..Attachment::default()
                });
            }
        }
        let mut beam = Beam::assemble(
            self.segments.clone(),
            attachments,
            self.load.clone(),
            self.taper.is_some(),
        )?;
        beam.taper = self.taper;
        beam.beta = self.beta.clone();
        beam.motion = self.motion;
        beam.sprung = sprung;
        Ok(beam)
    }

    /// The sprung attachments ([`Beam::with_sprung`]), in the order given.
    pub fn sprung(&self) -> &[SprungAttachment] {
        &self.sprung
    }

    /// Refuse a beam with sprung attachments on a path that does not carry
    /// their own unknowns yet (`what`: mode shapes, the plain series, ...),
    /// rather than give an answer that leaves them out.
    ///
    /// # Errors
    ///
    /// [`AmdmError::NotForSprung`] naming `what`, when the beam has any.
    pub fn refuse_sprung(&self, what: &'static str) -> Result<()> {
        if self.sprung.is_empty() {
            Ok(())
        } else {
            Err(AmdmError::NotForSprung { what })
        }
    }

    /// The same beam read as the equation of `motion`: for axial or
    /// torsional motion the pieces' stiffness is EA/EA_ref or GJ/GJ_ref and
    /// their mass ρA/ρA_ref or ρI_p/ρI_p,ref, a station's `mass` the lumped
    /// mass (or polar inertia) and its `kt` the spring to ground (ka, kθ),
    /// all in the units of docs/method.md §8; the load enters no
    /// second-order equation (§8.1).
    ///
    /// ```
    /// use amdm::model::{Beam, Motion, Order, Taper, ThrustModel};
    /// use rug::Rational;
    /// let bar = Beam::preset(Taper::Uniform, Rational::new()).unwrap().for_motion(Motion::Axial).unwrap();
    /// assert_eq!(bar.ode(ThrustModel::Eq17).order, Order::Second);
    /// ```
    ///
    /// # Errors
    ///
    /// [`AmdmError::Description`] at `attachment` for a rotary inertia or a
    /// rotational spring on a second-order beam (they have no meaning there),
    /// at `segments` for a sharp tip (the section vanishes).
    pub fn for_motion(mut self, motion: Motion) -> Result<Beam> {
        if motion.order() == Order::Second && !self.sprung.is_empty() {
            return Err(AmdmError::description(
                "attachment",
                format!(
                    "sprung attachments are solved for bending only, not {} motion",
                    motion.name()
                ),
            ));
        }
        if motion.order() == Order::Second {
            if let Some(s) = self.stations.iter().find(|s| s.rotary_inertia != 0 || s.kr != 0) {
                return Err(AmdmError::description(
                    "attachment",
                    format!(
                        "the station at η = {} has a rotary inertia or rotational spring, which {} motion has no place for",
                        s.at,
                        motion.name()
                    ),
                ));
            }
            if self.pieces.iter().any(|p| poly_eval(&p.stiffness, &p.end) == 0) {
                return Err(AmdmError::description(
                    "segments",
                    format!(
                        "a sharp tip has no {} stiffness: it is solved for bending only",
                        motion.name()
                    ),
                ));
            }
        }
        self.motion = motion;
        Ok(self)
    }

    /// The motion the beam's equation describes ([`Beam::for_motion`]).
    pub fn motion(&self) -> Motion {
        self.motion
    }

    fn assemble(segments: Vec<Segment>, attachments: Vec<Attachment>, load: LoadLaw, preset: bool) -> Result<Beam> {
        check_segments(&segments, preset)?;
        for a in &attachments {
            if a.at < 0 || a.at > 1 {
                return Err(AmdmError::description(
                    "attachment",
                    format!("station η = {} lies outside [0, 1]", a.at),
                ));
            }
            for (name, v) in [
                ("mass", &a.mass),
                ("rotary inertia", &a.rotary_inertia),
                ("kt", &a.kt),
                ("kr", &a.kr),
            ] {
                if *v < 0 {
                    return Err(AmdmError::description(
                        "attachment",
                        format!("{name} = {v} at η = {} must be ≥ 0", a.at),
                    ));
                }
            }
        }
        // the stations: ends, segment junctions, attachments, thrust station
        let mut cuts: Vec<Rational> = vec![Rational::new(), Rational::from(1)];
        cuts.extend(segments.iter().map(|s| s.start.clone()));
        cuts.extend(attachments.iter().map(|a| a.at.clone()));
        if let LoadLaw::InertiaRelief(ThrustAt::Station(e)) = &load {
            cuts.push(e.clone());
        }
        cuts.sort();
        cuts.dedup();
        let mut stations: Vec<Station> = cuts.iter().cloned().map(Station::at).collect();
        for a in &attachments {
            let s = stations
                .iter_mut()
                .find(|s| s.at == a.at)
                .expect("every attachment is a cut");
            s.mass += &a.mass;
            s.rotary_inertia += &a.rotary_inertia;
            s.kt += &a.kt;
            s.kr += &a.kr;
        }
        let mut pieces = Vec::with_capacity(cuts.len() - 1);
        for w in cuts.windows(2) {
            let seg = segments
                .iter()
                .find(|s| s.start <= w[0] && w[1] <= s.end)
                .expect("segments cover [0, 1]");
            pieces.push(Piece {
                start: w[0].clone(),
                end: w[1].clone(),
                stiffness: seg.stiffness.clone(),
                mass: poly_axpby(&Rational::from(1), &seg.mass, &Rational::from(1), &seg.added_mass),
                axial: Vec::new(),
            });
        }
        let mut beam = Beam {
            taper: None,
            beta: Rational::new(),
            segments,
            attachments,
            load,
            pieces,
            stations,
            motion: Motion::Bending,
            sprung: Vec::new(),
        };
        if !preset {
            beam.check_dynamic_range()?;
        }
        beam.form_axial_force()?;
        Ok(beam)
    }

    /// Refuse a beam whose values span more than the limits allow
    /// ([`crate::limits::MAX_DYNAMIC_RANGE`], [`crate::limits::MAX_MASS_STIFFNESS_RATIO`]):
    /// a point mass or rotary inertia of 10^15 beam masses, or a stiffness
    /// ratio of 10^15 along the beam, makes the determinant cancel over
    /// thousands of bits (the model's precision and memory grow with the
    /// range: 982 MB and no result at 10^15, beyond 4 GB at 10^38), so it is
    /// refused before any work, naming the value.  The ratios are taken at the
    /// segments' ends (p and q are proved positive on each segment).
    fn check_dynamic_range(&self) -> Result<()> {
        use crate::limits::{MAX_DYNAMIC_RANGE, MAX_MASS_STIFFNESS_RATIO};
        let range = Rational::from(MAX_DYNAMIC_RANGE);
        let scale = Rational::from(MAX_MASS_STIFFNESS_RATIO);
        let too_large = |what: String, ratio: &Rational, limit: &Rational, of: &str| {
            AmdmError::description_too_large(
                what,
                format!(
                    "{of} is {:.3e}; the limit is 1e{} (the proof's working precision and memory grow with the beam's dynamic range)",
                    rug::Float::with_val(64, ratio),
                    limit.numer().to_string().len() - 1
                ),
            )
        };
        // the values of p and q at every segment's ends
        let mut p_values = Vec::new();
        let mut q_values = Vec::new();
        for (i, seg) in self.segments.iter().enumerate() {
            for at in [&seg.start, &seg.end] {
                let s = Rational::from(at - &seg.start);
                let p = poly_eval(&seg.stiffness, &s);
                let q = Rational::from(&poly_eval(&seg.mass, &s) + &poly_eval(&seg.added_mass, &s));
                if p > 0 && q > 0 {
                    let ratio = Rational::from(&q / &p);
                    let inverse = Rational::from(&p / &q);
                    if ratio > scale || inverse > scale {
                        return Err(too_large(
                            format!("segment {}", i + 1),
                            &ratio.max(inverse),
                            &scale,
                            &format!(
                                "the ratio of mass per length to stiffness at η = {at} (in the reference units, either way)"
                            ),
                        ));
                    }
                }
                p_values.push((i, p));
                q_values.push((i, q));
            }
        }
        for (values, name) in [(&p_values, "stiffness"), (&q_values, "mass per length")] {
            let positive = || values.iter().filter(|(_, v)| *v > 0);
            let (Some(lo), Some(hi)) = (
                positive().min_by(|a, b| a.1.cmp(&b.1)),
                positive().max_by(|a, b| a.1.cmp(&b.1)),
            ) else {
                continue;
            };
            let ratio = Rational::from(&hi.1 / &lo.1);
            if ratio > range {
                return Err(too_large(
                    format!("segment {}", hi.0.max(lo.0) + 1),
                    &ratio,
                    &range,
                    &format!("the ratio of the largest to the smallest {name} along the beam"),
                ));
            }
        }
        let distributed = self.distributed_mass();
        for a in &self.attachments {
            for (name, v) in [("mass", &a.mass), ("rotary inertia", &a.rotary_inertia)] {
                let ratio = Rational::from(v / &distributed);
                if ratio > range {
                    return Err(too_large(
                        format!("attachment at η = {}", a.at),
                        &ratio,
                        &range,
                        &format!(
                            "its {name} over the beam's own mass{}",
                            if name == "mass" { "" } else { " times l²" }
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    /// N on every piece and the follower parts of its jumps, from the load law.
    fn form_axial_force(&mut self) -> Result<()> {
        let three = Rational::from(3);
        match self.load.clone() {
            LoadLaw::InertiaRelief(at) => {
                // B(η) = mass behind η (point masses at stations < η included)
                let eta_t = at.eta();
                let total = self.total_mass();
                let mut behind_at_start = Rational::new();
                let toward_nose = at != ThrustAt::Nose;
                for (i, piece) in self.pieces.iter_mut().enumerate() {
                    behind_at_start += &self.stations[i].mass;
                    // B(η) = behind_at_start + ∫_{start}^{η} q on this piece
                    let big_q = antiderivative(&piece.mass);
                    let offset = Rational::from(&behind_at_start - &poly_eval(&big_q, &piece.start));
                    let behind = poly_axpby(&Rational::from(1), &big_q, &Rational::from(1), &[offset]);
                    behind_at_start +=
                        Rational::from(&poly_eval(&big_q, &piece.end) - &poly_eval(&big_q, &piece.start));
                    piece.axial = if toward_nose && piece.start >= eta_t {
                        // ahead of a forward thrust: the mass ahead, M − B(η)
                        poly_axpby(&Rational::from(-3), &behind, &three, std::slice::from_ref(&total))
                    } else if toward_nose {
                        // behind a forward thrust: in tension, −3 B(η)
                        poly_axpby(&Rational::from(-3), &behind, &Rational::new(), &[])
                    } else {
                        // pushed at the nose towards the base: 3 B(η) (Eq. 13)
                        poly_axpby(&three, &behind, &Rational::new(), &[])
                    };
                }
                let f = Rational::from(&three * &total);
                let s = self
                    .stations
                    .iter_mut()
                    .find(|s| s.at == eta_t)
                    .expect("the thrust station is a cut");
                s.follower = if toward_nose { f } else { -f };
            }
            LoadLaw::EndForce { at, follower } => {
                for piece in &mut self.pieces {
                    piece.axial = vec![Rational::from(1)];
                }
                if follower {
                    match at {
                        ThrustAt::Base => self.stations[0].follower = Rational::from(1),
                        ThrustAt::Nose => self.stations.last_mut().expect("two ends").follower = Rational::from(-1),
                        ThrustAt::Station(_) => {
                            return Err(AmdmError::description(
                                "load",
                                "an end force acts at the base or the nose, not inside",
                            ));
                        }
                    }
                }
            }
            LoadLaw::Given(n) => {
                for piece in &mut self.pieces {
                    piece.axial = n.clone();
                }
            }
        }
        Ok(())
    }

    /// The preset this beam came from, if any.
    pub fn taper(&self) -> Option<Taper> {
        self.taper
    }

    /// The taper parameter β (0 for general beams).
    pub fn beta(&self) -> &Rational {
        &self.beta
    }

    /// The load law N came from.
    pub fn load(&self) -> &LoadLaw {
        &self.load
    }

    /// The pieces, in order along [0, 1].
    pub fn pieces(&self) -> &[Piece] {
        &self.pieces
    }

    /// The stations: `stations()[i]` is the left end of piece i, the last one η = 1.
    pub fn stations(&self) -> &[Station] {
        &self.stations
    }

    /// The segments as given.
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// The attachments as given.
    pub fn attachments(&self) -> &[Attachment] {
        &self.attachments
    }

    /// True for one piece with nothing at its ends but the load law's
    /// follower force: the beams the plain series about η = 0 can solve.
    pub fn is_single_piece(&self) -> bool {
        self.sprung.is_empty()
            && self.pieces.len() == 1
            && self
                .stations
                .iter()
                .all(|s| s.mass == 0 && s.rotary_inertia == 0 && !s.has_spring())
    }

    /// M̄ = ∫₀¹ q + Σ m: the whole mass over ρA_ref l.
    pub fn total_mass(&self) -> Rational {
        let point: Rational = self.stations.iter().map(|s| s.mass.clone()).sum();
        let sprung: Rational = self.sprung.iter().map(|s| s.mass.clone()).sum();
        point + sprung + self.distributed_mass()
    }

    /// ∫₀¹ q dη: the beam's own mass with its added mass, point masses left out.
    fn distributed_mass(&self) -> Rational {
        let mut m = Rational::new();
        for p in &self.pieces {
            let big_q = antiderivative(&p.mass);
            m += poly_eval(&big_q, &p.end) - poly_eval(&big_q, &p.start);
        }
        m
    }

    /// The factor F with P l²/(E I_ref) = F λ2: 3 M̄ under inertia relief
    /// (3∫₀¹q for the presets), 1 for an end force or a given N.
    pub fn load_factor(&self) -> Rational {
        match self.load {
            LoadLaw::InertiaRelief(_) => self.total_mass() * 3u32,
            _ => Rational::from(1),
        }
    }

    /// Stiffness p(η) of the first piece, constant term first.
    pub fn stiffness(&self) -> &[Rational] {
        &self.pieces[0].stiffness
    }

    /// Mass q(η) of the first piece, constant term first.
    pub fn mass(&self) -> &[Rational] {
        &self.pieces[0].mass
    }

    /// Axial force shape N(η) of the first piece, constant term first.
    pub fn axial_force(&self) -> &[Rational] {
        &self.pieces[0].axial
    }

    /// The ODE coefficients of the first piece for the chosen thrust model.
    pub fn ode(&self, model: ThrustModel) -> OdeCoefficients {
        self.piece_ode(0, model)
    }

    /// The ODE coefficients of piece `i` (global η) for the chosen thrust model.
    pub fn piece_ode(&self, i: usize, model: ThrustModel) -> OdeCoefficients {
        let piece = &self.pieces[i];
        if self.motion.order() == Order::Second {
            // no thrust term: the axial load is a prestress, which enters the
            // axial and torsional equations only at second order in the strain
            // (docs/method.md §8.1)
            return OdeCoefficients {
                p: piece.stiffness.clone(),
                a2: Vec::new(),
                a1: Vec::new(),
                q: piece.mass.clone(),
                order: Order::Second,
            };
        }
        let a1 = match model {
            ThrustModel::Eq17 => poly_derivative(&piece.axial),
            ThrustModel::PaperEq18 => Vec::new(),
        };
        OdeCoefficients {
            p: piece.stiffness.clone(),
            a2: piece.axial.clone(),
            a1,
            q: piece.mass.clone(),
            order: Order::Fourth,
        }
    }
}

/// Segments must cover [0, 1] in order, with positive stiffness and mass.
fn check_segments(segments: &[Segment], allow_sharp_tip: bool) -> Result<()> {
    let Some(first) = segments.first() else {
        return Err(AmdmError::description("segments", "a beam needs at least one segment"));
    };
    if first.start != 0 {
        return Err(AmdmError::description(
            "segments",
            format!("the first segment starts at η = {}, not 0", first.start),
        ));
    }
    for (i, s) in segments.iter().enumerate() {
        if s.end <= s.start {
            return Err(AmdmError::description(
                "segments",
                format!("segment {} has end {} ≤ start {}", i + 1, s.end, s.start),
            ));
        }
        if let Some(next) = segments.get(i + 1)
            && next.start != s.end
        {
            return Err(AmdmError::description(
                "segments",
                format!(
                    "segment {} ends at η = {} but segment {} starts at η = {}",
                    i + 1,
                    s.end,
                    i + 2,
                    next.start
                ),
            ));
        }
        let positive = |p: &[Rational], what: &str| -> Result<()> {
            match positive_on(p, &s.start, &s.end) {
                Some(true) => Ok(()),
                Some(false) => Err(AmdmError::description(
                    "segments",
                    format!(
                        "segment {}: the {what} is not positive on [{}, {}]",
                        i + 1,
                        s.start,
                        s.end
                    ),
                )),
                None => Err(AmdmError::description(
                    "segments",
                    format!(
                        "segment {}: could not prove the {what} positive on [{}, {}]",
                        i + 1,
                        s.start,
                        s.end
                    ),
                )),
            }
        };
        // a preset's sharp tip: the section vanishes at η = 1 and only there
        let sharp_end = allow_sharp_tip && i + 1 == segments.len() && poly_eval(&s.stiffness, &s.end) == 0;
        if !sharp_end {
            positive(&s.stiffness, "stiffness EI")?;
            positive(&s.mass, "mass ρA")?;
        }
        if !s.added_mass.iter().all(|c| c.is_zero()) {
            positive(&s.added_mass, "added mass")?;
        }
    }
    if segments.last().expect("non-empty").end != 1 {
        return Err(AmdmError::description("segments", "the last segment must end at η = 1"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(a: i64, b: i64) -> Rational {
        Rational::from((a, b))
    }

    #[test]
    fn wedge_axial_force_both_ends() {
        let b = Beam::preset(Taper::Wedge, r(1, 2)).unwrap();
        // base thrust: 3 ∫_η^1 (1 − s/2) ds = 9/4 − 3η + 3η²/4
        assert_eq!(b.axial_force(), &[r(9, 4), r(-3, 1), r(3, 4)]);
        assert_eq!(b.stations()[0].follower, r(9, 4));
        // the paper's: 3 ∫₀^η (1 − s/2) ds = 3η − 3η²/4
        let p = b.with_load(LoadLaw::paper()).unwrap();
        assert_eq!(p.axial_force(), &[r(0, 1), r(3, 1), r(-3, 4)]);
        assert_eq!(p.stations()[1].follower, r(-9, 4));
        assert_eq!(b.stiffness().len(), 4);
        assert_eq!(b.load_factor(), r(9, 4));
    }

    #[test]
    fn interior_thrust_splits_and_jumps() {
        let b = Beam::preset(Taper::Uniform, Rational::new())
            .unwrap()
            .with_load(LoadLaw::InertiaRelief(ThrustAt::Station(r(1, 4))))
            .unwrap();
        assert_eq!(b.pieces().len(), 2);
        // behind: −3η (tension); ahead: 3(1 − η)
        assert_eq!(b.pieces()[0].axial, vec![r(0, 1), r(-3, 1)]);
        assert_eq!(b.pieces()[1].axial, vec![r(3, 1), r(-3, 1)]);
        assert_eq!(b.stations()[1].follower, r(3, 1));
        assert!(!b.is_single_piece());
    }

    #[test]
    fn point_mass_jumps_n_under_inertia_relief() {
        let seg = Segment {
            start: r(0, 1),
            end: r(1, 1),
            stiffness: vec![r(1, 1)],
            mass: vec![r(1, 1)],
            added_mass: vec![r(1, 2)],
        };
        let m = Attachment {
            at: r(1, 2),
            mass: r(1, 4),
            ..Attachment::default()
        };
        let b = Beam::from_segments(vec![seg], vec![m], LoadLaw::default()).unwrap();
        assert_eq!(b.total_mass(), r(7, 4));
        // N = 3(M − B): at η = 1/2 from below 3(7/4 − 3/4) = 3, above 3(7/4 − 1) = 9/4
        let n0 = &b.pieces()[0].axial;
        let n1 = &b.pieces()[1].axial;
        assert_eq!(poly_eval(n0, &r(1, 2)), r(3, 1));
        assert_eq!(poly_eval(n1, &r(1, 2)), r(9, 4));
        assert_eq!(poly_eval(n1, &r(1, 1)), r(0, 1));
    }

    #[test]
    fn rejects_bad_segments() {
        let seg = |a: i64, b: i64, p: Vec<Rational>| Segment {
            start: r(a, 2),
            end: r(b, 2),
            stiffness: p,
            mass: vec![r(1, 1)],
            added_mass: vec![],
        };
        let law = LoadLaw::default;
        assert!(Beam::from_segments(vec![seg(0, 1, vec![r(1, 1)])], vec![], law()).is_err()); // gap
        assert!(Beam::from_segments(vec![seg(0, 2, vec![r(1, 1), r(-2, 1)])], vec![], law()).is_err()); // EI < 0
        assert!(Beam::from_segments(vec![seg(0, 2, vec![r(1, 1), r(-1, 1)])], vec![], law()).is_err()); // EI(1) = 0
        assert!(Beam::from_segments(vec![seg(0, 2, vec![r(1, 1)])], vec![], law()).is_ok());
    }

    #[test]
    fn rejects_out_of_range_beta() {
        assert!(Beam::preset(Taper::Cone, Rational::from(2)).is_err());
        assert!(Beam::preset(Taper::Cone, Rational::from(-16)).is_err());
        assert!(Beam::preset(Taper::Cone, Rational::from(-3)).is_ok()); // α = 4, flaring
        assert!(Beam::preset(Taper::Uniform, Rational::from((1, 2))).is_err());
    }
}
