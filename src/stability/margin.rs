//! The critical thrust in newtons and the margin to a vehicle's own thrust
//! (an SI vehicle file): P_crit = λ2_crit · F · EI_ref/l², F the load factor
//! P l²/(E I_ref) = F λ2, and the margin P_crit/P = λ2_crit/λ2, both exact
//! over Q from the λ2 bracket of the critical thrust, so their bounds are
//! the bracket's (docs/method.md §6.7).

use super::critical::Critical;
use super::kind::CriticalKind;
use super::scan::ScannedCritical;
use crate::model::Beam;
use crate::vehicle::{Units, VehicleFile};
use rug::Rational;

/// The critical thrust in newtons, and its margin to the vehicle's thrust.
#[derive(Clone, Debug, PartialEq)]
pub struct ThrustMargin {
    /// Newtons per unit λ2: F · EI_ref/l² (exact).
    pub newtons_per_lambda2: Rational,
    /// Lower end of the critical thrust P_crit (N).
    pub critical_lo: Rational,
    /// Upper end of P_crit (N).
    pub critical_hi: Rational,
    /// Whether [critical_lo, critical_hi] comes from the proved bracket of
    /// the critical λ2 (else from the refinement's bracket, an estimate).
    pub proved: bool,
    /// The vehicle's thrust P (N), when the file gives one (> 0).
    pub thrust: Option<Rational>,
    /// The margin P_crit/P: lower and upper ends (with `thrust`).
    pub margin: Option<(Rational, Rational)>,
}

/// Newtons per unit λ2 for `beam` of the SI file `file` (`None` for a
/// nondimensional file): F · EI_ref/l², with F = P l²/(E I_ref λ2) the beam's
/// load factor.
///
/// ```
/// use amdm::stability::margin::newtons_per_lambda2;
/// use amdm::vehicle::{Format, VehicleFile};
/// let text = "version = 1\nunits = \"si\"\n[[segment]]\nfrom = 0\nto = 2\nei = 8\nrho_a = 1\n";
/// let v = VehicleFile::parse(text, Format::Toml).unwrap();
/// // uniform under inertia relief: F = 3; EI/l² = 8/4 = 2 N
/// assert_eq!(newtons_per_lambda2(&v, v.beam()), Some(rug::Rational::from(6)));
/// ```
pub fn newtons_per_lambda2(file: &VehicleFile, beam: &Beam) -> Option<Rational> {
    (file.units == Units::Si).then(|| beam.load_factor() * file.reference.force_scale())
}

/// The margin of the critical thrust `critical` (scan route) of `beam` from
/// the SI file `file` whose own thrust is `lambda2` (0: the file gives
/// none); `None` for a nondimensional file.
pub fn thrust_margin(
    critical: &ScannedCritical,
    file: &VehicleFile,
    beam: &Beam,
    lambda2: &Rational,
) -> Option<ThrustMargin> {
    let per = newtons_per_lambda2(file, beam)?;
    let (lo, hi, proved) = match &critical.bracket {
        Ok(b) => (b.lo.clone(), b.hi.clone(), true),
        Err(_) => (
            critical.refined.lambda2_lo.clone(),
            critical.refined.lambda2_hi.clone(),
            false,
        ),
    };
    let thrust = (*lambda2 > 0).then(|| Rational::from(lambda2 * &per));
    let margin = (*lambda2 > 0).then(|| (Rational::from(&lo / lambda2), Rational::from(&hi / lambda2)));
    Some(ThrustMargin {
        critical_lo: Rational::from(&lo * &per),
        critical_hi: Rational::from(&hi * &per),
        newtons_per_lambda2: per,
        proved,
        thrust,
        margin,
    })
}

/// What the first critical thrust of one state of a flight is, against that
/// state's own thrust (`amdm flight --margins`, docs/method.md §6.7).
#[derive(Clone, Debug, PartialEq)]
pub enum StateMargin {
    /// A flutter or divergence at P_crit, with its margin P_crit/P.
    Critical {
        /// Flutter or divergence.
        kind: CriticalKind,
        /// P_crit in N and P_crit/P, with their bounds.
        margin: ThrustMargin,
    },
    /// Unstable for every thrust > 0 (a divergence from λ2 = 0⁺): the state
    /// has no margin at all.
    UnstableFromZero,
    /// No critical thrust below the search's limit B (in λ2): P_crit > B in
    /// N, so the margin exceeds B/λ2 (the scan's finding, docs/method.md
    /// §6.4).
    NoneBelow {
        /// The limit B · F · EI_ref/l² in N.
        limit_newtons: Rational,
        /// B/λ2 of the state (with a thrust).
        margin_above: Option<Rational>,
    },
}

/// The margin of one state of an SI flight: `found` is [`super::critical::critical_thrust`]'s
/// answer on the state's beam `beam` (scan route) searched in (0, `max_thrust`],
/// `lambda2` the state's thrust; `None` for a nondimensional file or a
/// discriminant-route answer.
///
/// ```
/// use amdm::stability::margin::{StateMargin, state_margin};
/// use amdm::vehicle::{Format, VehicleFile};
/// use rug::Rational;
/// let text = "version = 1\nunits = \"si\"\n[[segment]]\nfrom = 0\nto = 2\nei = 8\nrho_a = 1\n";
/// let v = VehicleFile::parse(text, Format::Toml).unwrap();
/// // nothing found below λ2 = 10 at a thrust λ2 = 2: P_crit > 60 N, margin > 5
/// let m = state_margin(None, &v, v.beam(), &Rational::from(2), &Rational::from(10)).unwrap();
/// assert_eq!(m, StateMargin::NoneBelow { limit_newtons: Rational::from(60), margin_above: Some(Rational::from(5)) });
/// ```
pub fn state_margin(
    found: Option<&Critical>,
    file: &VehicleFile,
    beam: &Beam,
    lambda2: &Rational,
    max_thrust: &Rational,
) -> Option<StateMargin> {
    let per = newtons_per_lambda2(file, beam)?;
    match found {
        None => Some(StateMargin::NoneBelow {
            limit_newtons: Rational::from(max_thrust * &per),
            margin_above: (*lambda2 > 0).then(|| Rational::from(max_thrust / lambda2)),
        }),
        Some(Critical::Scan(c)) if c.event.from_zero_thrust => Some(StateMargin::UnstableFromZero),
        Some(Critical::Scan(c)) => Some(StateMargin::Critical {
            kind: c.event.kind,
            margin: thrust_margin(c, file, beam, lambda2)?,
        }),
        Some(Critical::Discriminant(_)) => None,
    }
}
