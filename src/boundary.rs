//! End conditions (Eq. 21–23) and the frequency determinant (Eq. 34–36);
//! builds on `poly`, `model` and `series`.
//!
//! Each end condition is two linear functionals on (φ, φ', φ'', φ''') at the
//! end.  With the moment `p φ''` and the shear `(p φ'')' = p φ''' + p' φ''`
//! divided by the local stiffness p(end), the spring conditions of Eq. 21–22 are
//!
//! ```text
//! η = 0:  φ'' − K_R φ' = 0,   φ''' + (p'/p) φ'' + K_T φ = 0
//! η = 1:  φ'' + K_R φ' = 0,   φ''' + (p'/p) φ'' − K_T φ = 0
//! ```
//!
//! (for the cone p'/p = −4β at η = 0 and −4β/(1 − β) at η = 1, as printed), and
//! K_T, K_R are nondimensional as in Eq. 23 (scaled by the local EI).  Clamped
//! and pinned are the exact limits, not large numbers.  The conditions at η = 0
//! fix a 2-dimensional space of initial data; its basis gives two series, and
//! the conditions at η = 1 applied to them give the 2×2 frequency determinant.

use crate::error::{AmdmError, Parameter, Result};
use crate::exact::parse_rational;
use crate::model::{Beam, LoadLaw, OdeCoefficients, Order, SprungKind, ThrustModel};
use crate::poly::QPoly;
use crate::poly::{poly_derivative, poly_eval};
use crate::series::{CoefficientRing, Term, Univariate, determinant_2x2, taylor_coefficients, values_at_one};
use rug::Rational;
use serde::Serialize;
use std::fmt;

/// The support at one end of the beam.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum EndCondition {
    /// Moment and shear vanish: φ'' = 0, (pφ'')' = 0.
    Free,
    /// φ = 0, φ' = 0.
    Clamped,
    /// φ = 0, moment φ'' = 0.
    Pinned,
    /// φ' = 0, shear (pφ'')' = 0.
    Sliding,
    /// Translational spring K_T and rotational spring K_R (Eq. 21–23), both ≥ 0.
    Spring {
        /// K_T, the translational stiffness.
        kt: Rational,
        /// K_R, the rotational stiffness.
        kr: Rational,
    },
}

/// Which end of the beam.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    /// η = 0 (the base, x = 0).
    Left,
    /// η = 1.
    Right,
}

impl std::str::FromStr for EndCondition {
    type Err = AmdmError;

    /// Parse `free`, `clamped`, `pinned`, `sliding` or `spring:kt=A,kr=B`
    /// (an omitted stiffness is 0; both zero is `free`). Errors name
    /// [`Parameter::EndCondition`]; [`AmdmError::for_parameter`] assigns them
    /// to an end.
    ///
    /// ```
    /// use amdm::boundary::EndCondition;
    /// use amdm::error::Parameter;
    /// use rug::Rational;
    /// let s: EndCondition = "spring:kt=1/2".parse().unwrap();
    /// assert_eq!(s, EndCondition::Spring { kt: Rational::from((1, 2)), kr: Rational::new() });
    /// assert_eq!("clamped".parse::<EndCondition>().unwrap(), EndCondition::Clamped);
    /// assert_eq!("spring:kt=0".parse::<EndCondition>().unwrap(), EndCondition::Free);
    /// let e = "spring:kt=-1".parse::<EndCondition>().unwrap_err();
    /// assert_eq!(e.parameter(), Some(Parameter::EndCondition));
    /// ```
    fn from_str(text: &str) -> Result<EndCondition> {
        let parameter = Parameter::EndCondition;
        match text {
            "free" => return Ok(EndCondition::Free),
            "clamped" => return Ok(EndCondition::Clamped),
            "pinned" => return Ok(EndCondition::Pinned),
            "sliding" => return Ok(EndCondition::Sliding),
            _ => {}
        }
        let Some(spec) = text
            .strip_prefix("spring:")
            .or(if text == "spring" { Some("") } else { None })
        else {
            return Err(AmdmError::invalid(
                parameter,
                format!("unknown end condition '{text}' (free, clamped, pinned, sliding, spring:kt=A,kr=B)"),
            ));
        };
        let (mut kt, mut kr) = (Rational::new(), Rational::new());
        let (mut seen_t, mut seen_r) = (false, false);
        for part in spec.split(',').filter(|s| !s.is_empty()) {
            let (key, value) = part
                .split_once('=')
                .ok_or_else(|| AmdmError::invalid(parameter, format!("'{part}' should be kt=A or kr=B")))?;
            let v = parse_rational(value, parameter)?;
            if v < 0 {
                return Err(AmdmError::invalid(
                    parameter,
                    format!("spring stiffness {key} = {v} must be ≥ 0"),
                ));
            }
            match key.trim() {
                "kt" if !seen_t => (kt, seen_t) = (v, true),
                "kr" if !seen_r => (kr, seen_r) = (v, true),
                "kt" | "kr" => return Err(AmdmError::invalid(parameter, format!("{key} given twice"))),
                other => {
                    return Err(AmdmError::invalid(
                        parameter,
                        format!("unknown spring stiffness '{other}' (kt, kr)"),
                    ));
                }
            }
        }
        // both stiffnesses zero give the rows of the free end exactly; one
        // name for one condition keeps the tests on `Free` (rigid-body modes
        // under thrust) from treating them differently
        if kt.is_zero() && kr.is_zero() {
            return Ok(EndCondition::Free);
        }
        Ok(EndCondition::Spring { kt, kr })
    }
}

impl EndCondition {
    /// The two rows of coefficients of (φ, φ', φ'', φ''') at `end`.
    /// `slope` is p'(end)/p(end), the shear's φ'' coefficient.
    pub fn rows(&self, end: End, slope: &Rational) -> [[Rational; 4]; 2] {
        let z = Rational::new;
        let one = || Rational::from(1);
        // orientation: the outward normal is −η at the left end, +η at the right.
        let sign = match end {
            End::Left => Rational::from(-1),
            End::Right => Rational::from(1),
        };
        let shear = |kt: Rational| [-Rational::from(&sign * &kt), z(), slope.clone(), one()];
        match self {
            EndCondition::Free => [[z(), z(), one(), z()], shear(z())],
            EndCondition::Clamped => [[one(), z(), z(), z()], [z(), one(), z(), z()]],
            EndCondition::Pinned => [[one(), z(), z(), z()], [z(), z(), one(), z()]],
            EndCondition::Sliding => [[z(), one(), z(), z()], shear(z())],
            EndCondition::Spring { kt, kr } => [[z(), Rational::from(&sign * kr), one(), z()], shear(kt.clone())],
        }
    }
}

impl EndCondition {
    /// The one condition of a second-order end (axial or torsional motion,
    /// docs/method.md §8.3) as coefficients of (u, u′, ·, ·): `free` is zero
    /// force, u′ = 0; `clamped` (fixed) is u = 0; `spring:kt=K` a spring of
    /// K = k l/p(end) to ground, u′ ∓ K u = 0 (− at η = 0, + at η = 1: the
    /// force p u′ on the end balances the spring).
    ///
    /// ```
    /// use amdm::boundary::{End, EndCondition};
    /// use rug::Rational;
    /// let spring = EndCondition::Spring { kt: Rational::from(3), kr: Rational::new() };
    /// assert_eq!(spring.second_order_row(End::Left).unwrap()[0], -3);
    /// assert!(EndCondition::Pinned.second_order_row(End::Right).is_err());
    /// ```
    ///
    /// # Errors
    ///
    /// [`AmdmError::Invalid`] for [`Parameter::EndCondition`]: `pinned`,
    /// `sliding` and a rotational spring have no meaning for a second-order
    /// equation.
    pub fn second_order_row(&self, end: End) -> Result<[Rational; 4]> {
        let z = Rational::new;
        let sign = match end {
            End::Left => Rational::from(-1),
            End::Right => Rational::from(1),
        };
        match self {
            EndCondition::Free => Ok([z(), Rational::from(1), z(), z()]),
            EndCondition::Clamped => Ok([Rational::from(1), z(), z(), z()]),
            EndCondition::Spring { kt, kr } if kr.is_zero() => Ok([sign * kt, Rational::from(1), z(), z()]),
            other => Err(AmdmError::invalid(
                Parameter::EndCondition,
                format!(
                    "'{other}' is a bending end; axial and torsional ends are free, clamped (fixed) or spring:kt=K"
                ),
            )),
        }
    }
}

impl fmt::Display for EndCondition {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EndCondition::Free => write!(f, "free"),
            EndCondition::Clamped => write!(f, "clamped"),
            EndCondition::Pinned => write!(f, "pinned"),
            EndCondition::Sliding => write!(f, "sliding"),
            EndCondition::Spring { kt, kr } => write!(f, "spring:kt={kt},kr={kr}"),
        }
    }
}

/// p'(η)/p(η) at an end: the φ'' coefficient of the shear divided by p (the
/// first piece's p at η = 0, the last piece's elsewhere).
pub fn stiffness_slope(beam: &Beam, at: &Rational) -> Rational {
    let piece = if *at == 0 {
        &beam.pieces()[0]
    } else {
        beam.pieces().last().expect("one piece at least")
    };
    let p = poly_eval(&piece.stiffness, at);
    let dp = poly_eval(&poly_derivative(&piece.stiffness), at);
    dp / p
}

/// A basis of the initial data (φ(0), φ'(0), φ''(0), φ'''(0)) that satisfy the
/// two conditions at η = 0, as Taylor coefficients C_0..C_3 (Eq. 32).
///
/// For free-free this is C_0, C_1 free and C_2 = C_3 = 0 (docs/paper-errata.md §3).
pub fn initial_basis(beam: &Beam, left: &EndCondition) -> [[Rational; 4]; 2] {
    debug_assert_eq!(
        beam.motion().order(),
        Order::Fourth,
        "second order: second_order_initial"
    );
    let rows = left.rows(End::Left, &stiffness_slope(beam, &Rational::new()));
    let null = null_space_2x4(&rows);
    // values → Taylor coefficients: C_k = φ^{(k)}(0) / k!
    let fact = [1u32, 1, 2, 6];
    null.map(|v| std::array::from_fn(|k| Rational::from(&v[k] / fact[k])))
}

/// The initial data (u(0), u′(0)) of the one solution of a second-order
/// equation that meets the condition at η = 0 ([`EndCondition::second_order_row`]),
/// as C_0, C_1 (C_2, C_3 follow from the recurrence and are left 0).
///
/// ```
/// use amdm::boundary::{second_order_initial, EndCondition};
/// use rug::Rational;
/// let start = second_order_initial(&EndCondition::Clamped).unwrap();
/// assert_eq!((start[0].clone(), start[1].clone()), (Rational::new(), Rational::from(1)));
/// ```
///
/// # Errors
///
/// As [`EndCondition::second_order_row`].
pub fn second_order_initial(left: &EndCondition) -> Result<[Rational; 4]> {
    let row = left.second_order_row(End::Left)?;
    let z = Rational::new;
    Ok(if row[1].is_zero() {
        [z(), Rational::from(1), z(), z()]
    } else {
        [Rational::from(1), -Rational::from(&row[0] / &row[1]), z(), z()]
    })
}

/// Null space of a rank-2 matrix with 2 rows and 4 columns, by exact row
/// reduction; the basis vectors have a 1 in each free column.
fn null_space_2x4(rows: &[[Rational; 4]; 2]) -> [[Rational; 4]; 2] {
    let mut m = rows.clone();
    let mut pivots = Vec::new();
    let mut r = 0;
    for col in 0..4 {
        if r == 2 {
            break;
        }
        let Some(pr) = (r..2).find(|&i| !m[i][col].is_zero()) else {
            continue;
        };
        m.swap(r, pr);
        let lead = m[r][col].clone();
        for x in m[r].iter_mut() {
            *x /= &lead;
        }
        let pivot_row = m[r].clone();
        for (i, row) in m.iter_mut().enumerate() {
            if i != r && !row[col].is_zero() {
                let f = row[col].clone();
                for (x, p) in row.iter_mut().zip(&pivot_row) {
                    *x -= Rational::from(&f * p);
                }
            }
        }
        pivots.push(col);
        r += 1;
    }
    assert_eq!(pivots.len(), 2, "end conditions always have rank 2");
    let free: Vec<usize> = (0..4).filter(|c| !pivots.contains(c)).collect();
    std::array::from_fn(|b| {
        let mut v: [Rational; 4] = std::array::from_fn(|_| Rational::new());
        v[free[b]] = Rational::from(1);
        for (i, &pc) in pivots.iter().enumerate() {
            v[pc] = -m[i][free[b]].clone();
        }
        v
    })
}

/// c + c₁ λ1 + c₂ λ2: an entry of a [`Jump`].
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LinearInLambda {
    /// c.
    pub constant: Rational,
    /// c₁, the λ1 coefficient.
    pub lambda1: Rational,
    /// c₂, the λ2 coefficient.
    pub lambda2: Rational,
}

impl LinearInLambda {
    fn constant(c: Rational) -> Self {
        LinearInLambda {
            constant: c,
            ..Default::default()
        }
    }

    /// The value at λ1 = 0 and the given λ2.
    pub fn at_zero(&self, lambda2: &Rational) -> Rational {
        Rational::from(&self.constant + &Rational::from(&self.lambda2 * lambda2))
    }
}

/// p, p′ and N on one side of a station.
#[derive(Clone, Debug)]
pub struct SideValues {
    /// p at the station.
    pub p: Rational,
    /// p′ at the station.
    pub dp: Rational,
    /// N at the station (0 outside the beam).
    pub n: Rational,
}

impl SideValues {
    fn of_piece(beam: &Beam, piece: usize, at: &Rational) -> SideValues {
        let pc = &beam.pieces()[piece];
        SideValues {
            p: poly_eval(&pc.stiffness, at),
            dp: poly_eval(&poly_derivative(&pc.stiffness), at),
            n: poly_eval(&pc.axial, at),
        }
    }

    /// Outside the beam next to `inside`: the same p and p′ (the end rows of
    /// Eq. 21–23 are written with them), no axial force.
    fn outside(inside: &SideValues) -> SideValues {
        SideValues {
            n: Rational::new(),
            ..inside.clone()
        }
    }
}

/// The map ψ⁺ = J ψ⁻ of (φ, φ′, φ″, φ‴) across a station, from the jump
/// conditions of [`crate::model::Station`]: with M = pφ″ and
/// S = pφ‴ + p′φ″ + λ2 N φ′ on each side,
/// \[M\] = (k_r − λ1 J) φ′ and \[S\] = (λ1 m − k_t) φ + λ2 F φ′.  At the ends the
/// outer side has N = 0 and the end conditions of Eq. 21–23 apply to it.
/// `None` from [`station_jump`] means J = I.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Jump {
    /// J[row][column].
    pub entries: [[LinearInLambda; 4]; 4],
}

/// The jump across `station` between the sides `before` (smaller η) and
/// `after`; `None` when it is the identity (no arithmetic to do).
///
/// ```
/// use amdm::boundary::{station_jump, SideValues};
/// use amdm::model::Station;
/// use rug::Rational;
/// let side = SideValues { p: Rational::from(1), dp: Rational::new(), n: Rational::new() };
/// assert!(station_jump(&Station::at(Rational::new()), &side, &side).is_none());
/// let mass = Station { mass: Rational::from(2), ..Station::at(Rational::new()) };
/// let j = station_jump(&mass, &side, &side).unwrap();
/// assert_eq!(j.entries[3][0].lambda1, Rational::from(2)); // φ‴ jumps by λ1 m φ / p
/// ```
pub fn station_jump(station: &crate::model::Station, before: &SideValues, after: &SideValues) -> Option<Jump> {
    jump_matrix(station, before, after, false)
}

/// The jump of the adjoint problem across `station` (docs/method.md §5.11):
/// the same ODE and masses, with the follower force's term moved from the
/// shear to the moment, \[M\] = (k_r − λ1 J) ψ′ − λ2 F ψ and
/// \[S\] = (λ1 m − k_t) ψ, so that ∫ ψ Lφ = ∫ φ L*ψ with every jump's
/// boundary terms cancelling; `None` when it is the identity.
///
/// ```
/// use amdm::boundary::{adjoint_station_jump, station_jump, SideValues};
/// use amdm::model::Station;
/// use rug::Rational;
/// let inside = SideValues { p: Rational::from(1), dp: Rational::new(), n: Rational::from(1) };
/// let outside = SideValues { n: Rational::new(), ..inside.clone() };
/// // a follower force at the free end η = 1 (Beck's column): N⁻ + F = N⁺
/// let end = Station { follower: Rational::from(-1), ..Station::at(Rational::from(1)) };
/// assert!(station_jump(&end, &inside, &outside).is_none()); // φ‴ = 0 carries over
/// let j = adjoint_station_jump(&end, &inside, &outside).unwrap();
/// assert_eq!(j.entries[2][0].lambda2, Rational::from(1)); // ψ″ jumps by −λ2 F ψ
/// assert_eq!(j.entries[3][1].lambda2, Rational::from(1)); // and ψ‴ by λ2 (N⁻ − N⁺) ψ′
/// ```
pub fn adjoint_station_jump(station: &crate::model::Station, before: &SideValues, after: &SideValues) -> Option<Jump> {
    jump_matrix(station, before, after, true)
}

/// The matrix of [`station_jump`] (`adjoint` false) or of
/// [`adjoint_station_jump`].
fn jump_matrix(
    station: &crate::model::Station,
    before: &SideValues,
    after: &SideValues,
    adjoint: bool,
) -> Option<Jump> {
    // a sharp tip (p = 0 at η = 1, presets only) has no section beyond it: its
    // condition is boundedness at the regular singular point (docs/method.md
    // §5.5), not a jump, and p⁺ = 0 has no inverse (an end force there gives
    // N ≠ 0 outside, which is refused under thrust and immaterial at λ2 = 0)
    if after.p == 0 {
        return None;
    }
    let same = before.p == after.p && before.dp == after.dp;
    // the λ2 φ′ coefficient of [p φ‴ + p′ φ″]: N⁻ + F − N⁺ directly, N⁻ − N⁺
    // in the adjoint (whose F moves to the moment)
    let follower = if adjoint {
        Rational::new()
    } else {
        station.follower.clone()
    };
    let axial = Rational::from(&before.n + &follower) - &after.n;
    let moment_follower = if adjoint {
        station.follower.clone()
    } else {
        Rational::new()
    };
    if same
        && axial == 0
        && moment_follower == 0
        && station.mass == 0
        && station.rotary_inertia == 0
        && !station.has_spring()
    {
        return None;
    }
    let inv = Rational::from(after.p.recip_ref());
    let ratio = Rational::from(&before.p * &inv);
    let z = LinearInLambda::default;
    let c = LinearInLambda::constant;
    // (k_r − λ1 J)/p⁺: the φ′ coefficient of φ″⁺
    let moment = LinearInLambda {
        constant: Rational::from(&station.kr * &inv),
        lambda1: -Rational::from(&station.rotary_inertia * &inv),
        lambda2: Rational::new(),
    };
    // −λ2 F/p⁺: the adjoint's φ coefficient of φ″⁺
    let moment_from_phi = LinearInLambda {
        constant: Rational::new(),
        lambda1: Rational::new(),
        lambda2: -Rational::from(&moment_follower * &inv),
    };
    // φ‴⁺ = (S⁺ − λ2 N⁺ φ′ − p′⁺ φ″⁺)/p⁺
    let dp_after_over_p = Rational::from(&after.dp * &inv);
    let phi3_from_phi = LinearInLambda {
        constant: -Rational::from(&station.kt * &inv),
        lambda1: Rational::from(&station.mass * &inv),
        lambda2: -Rational::from(&dp_after_over_p * &moment_from_phi.lambda2),
    };
    let phi3_from_dphi = LinearInLambda {
        constant: -Rational::from(&dp_after_over_p * &moment.constant),
        lambda1: -Rational::from(&dp_after_over_p * &moment.lambda1),
        lambda2: Rational::from(&axial * &inv),
    };
    let phi3_from_phi2 = c(Rational::from(&before.dp - &Rational::from(&dp_after_over_p * &before.p)) * &inv);
    let entries = [
        [c(Rational::from(1)), z(), z(), z()],
        [z(), c(Rational::from(1)), z(), z()],
        [moment_from_phi, moment, c(ratio.clone()), z()],
        [phi3_from_phi, phi3_from_dphi, phi3_from_phi2, c(ratio)],
    ];
    Some(Jump { entries })
}

/// The jumps at every station of the beam, in order: `[0]` from outside into
/// the first piece, the last from the last piece to outside.
pub fn beam_jumps(beam: &Beam) -> Vec<Option<Jump>> {
    jumps_of(beam, false)
}

/// [`beam_jumps`] of the adjoint problem ([`adjoint_station_jump`]).
pub fn beam_adjoint_jumps(beam: &Beam) -> Vec<Option<Jump>> {
    jumps_of(beam, true)
}

fn jumps_of(beam: &Beam, adjoint: bool) -> Vec<Option<Jump>> {
    jumps_with(beam, adjoint, true)
}

/// The jumps at every station; with `sprung`, each station's own jump takes
/// in the diagonal part of its sprung attachments' forces (docs/method.md
/// §7.6): a sprung mass's spring pulls the beam by −k φ, as a spring to
/// ground would (its k z part is the attachment's own column), and a
/// pivoting body adds its mass m (its m c θ part is its column) and k_r φ′
/// to the moment.  Without, the station alone: the rigid modes at λ1 = 0
/// (z = φ, θ = φ′) leave every attachment force zero.
fn jumps_with(beam: &Beam, adjoint: bool, sprung: bool) -> Vec<Option<Jump>> {
    if beam.motion().order() == Order::Second {
        return second_order_jumps(beam, sprung);
    }
    beam.stations()
        .iter()
        .enumerate()
        .map(|(i, st)| {
            let (before, after) = side_values(beam, i);
            if sprung && beam.sprung().iter().any(|s| s.at == st.at) {
                let mut coupled = st.clone();
                for s in beam.sprung().iter().filter(|s| s.at == st.at) {
                    match &s.kind {
                        SprungKind::Translational { k } => coupled.kt += k,
                        SprungKind::Pivoting { kr, .. } => {
                            coupled.kr += kr;
                            coupled.mass += &s.mass;
                        }
                    }
                }
                return jump_matrix(&coupled, &before, &after, adjoint);
            }
            jump_matrix(st, &before, &after, adjoint)
        })
        .collect()
}

/// p, p′ and N on both sides of station `i` (outside the beam at the ends).
fn side_values(beam: &Beam, i: usize) -> (SideValues, SideValues) {
    let pieces = beam.pieces().len();
    let at = &beam.stations()[i].at;
    let after = (i < pieces).then(|| SideValues::of_piece(beam, i, at));
    let before = (i > 0).then(|| SideValues::of_piece(beam, i - 1, at));
    let before = before.unwrap_or_else(|| SideValues::outside(after.as_ref().expect("one piece at least")));
    let after = after.unwrap_or_else(|| SideValues::outside(&before));
    (before, after)
}

/// One sprung attachment's border of the frequency determinant
/// (docs/method.md §7.6): its column is the solution v started at its
/// station with the state its unit unknown (z or θ) produces there, zero
/// before; its row is `own`·x − coupling·(φ, φ′) at the station = 0.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SprungBorder {
    /// The index of its station in [`Beam::stations`].
    pub station: usize,
    /// The state (φ, φ′, φ″, φ‴) of v just past the station (larger η):
    /// φ = φ′ = 0, p⁺φ″ = \[M\], p⁺φ‴ + p′⁺φ″ = \[S\] of the unit unknown.
    pub start: [LinearInLambda; 4],
    /// The coefficients of φ and φ′ at the station in its row, negated:
    /// (k, 0) for a sprung mass, (λ1 m c, k_r) for a pivoting body.
    pub coupling: [LinearInLambda; 2],
    /// Its own coefficient: k − λ1 m, or k_r − λ1 J_p.
    pub own: LinearInLambda,
}

/// The borders of every sprung attachment of `beam`, in the order given
/// (docs/method.md §7.6).  With z the mass's lateral coordinate, the spring
/// pushes the beam by k(z − φ), and m z̈ = k(φ − z) reads
/// (k − λ1 m) z − k φ = 0; with θ the body's angle, its cg moves by
/// φ + c θ, the beam takes \[S\] = λ1 m (φ + c θ), \[M\] = k_r (φ′ − θ), and the
/// body's moment equation about the pivot reads
/// (k_r − λ1 J_p) θ − k_r φ′ − λ1 m c φ = 0, J_p = J_cg + m c².
///
/// ```
/// use amdm::boundary::sprung_borders;
/// use amdm::model::{Beam, SprungAttachment, SprungKind, Taper};
/// use rug::Rational;
/// let r = |a: i32| Rational::from(a);
/// let slosh = SprungAttachment { at: Rational::from((1, 2)), mass: r(2), kind: SprungKind::Translational { k: r(30) } };
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap().with_sprung(vec![slosh]).unwrap();
/// let b = &sprung_borders(&beam)[0];
/// assert_eq!(b.station, 1);
/// assert_eq!((b.own.constant.clone(), b.own.lambda1.clone()), (r(30), r(-2)));
/// assert_eq!(b.start[3].constant, r(30)); // φ‴ = k z / p
/// ```
pub fn sprung_borders(beam: &Beam) -> Vec<SprungBorder> {
    let z = LinearInLambda::default;
    let c = LinearInLambda::constant;
    beam.sprung()
        .iter()
        .map(|s| {
            let station = beam
                .stations()
                .iter()
                .position(|st| st.at == s.at)
                .expect("a sprung attachment's station is a cut");
            if beam.motion().order() == Order::Second {
                return second_order_border(beam, station, s);
            }
            let (_, after) = side_values(beam, station);
            // [M] and [S] of the unit unknown, each c + c₁ λ1
            let (moment, shear, coupling, own) = match &s.kind {
                SprungKind::Translational { k } => (
                    z(),
                    c(k.clone()),
                    [c(k.clone()), z()],
                    LinearInLambda {
                        constant: k.clone(),
                        lambda1: -s.mass.clone(),
                        lambda2: Rational::new(),
                    },
                ),
                SprungKind::Pivoting { kr, cg_offset, .. } => {
                    let mc = Rational::from(&s.mass * cg_offset);
                    let lam = |x: Rational| LinearInLambda {
                        lambda1: x,
                        ..LinearInLambda::default()
                    };
                    (
                        c(-kr.clone()),
                        lam(mc.clone()),
                        [lam(mc), c(kr.clone())],
                        LinearInLambda {
                            constant: kr.clone(),
                            lambda1: -s.pivot_inertia(),
                            lambda2: Rational::new(),
                        },
                    )
                }
            };
            // p⁺ > 0: a sharp tip is refused before (Beam::with_sprung's callers)
            let inv = Rational::from(after.p.recip_ref());
            let scale = |e: &LinearInLambda, w: &Rational| LinearInLambda {
                constant: Rational::from(&e.constant * w),
                lambda1: Rational::from(&e.lambda1 * w),
                lambda2: Rational::new(),
            };
            let phi2 = scale(&moment, &inv);
            let dp_phi2 = scale(&phi2, &after.dp);
            let phi3 = LinearInLambda {
                constant: Rational::from(&shear.constant - &dp_phi2.constant) * &inv,
                lambda1: Rational::from(&shear.lambda1 - &dp_phi2.lambda1) * &inv,
                lambda2: Rational::new(),
            };
            SprungBorder {
                station,
                start: [z(), z(), phi2, phi3],
                coupling,
                own,
            }
        })
        .collect()
}

/// The border of a sprung mass on a second-order beam (docs/method.md
/// §8.5): the spring k pulls the bar by k(u − z) at η_j, so the unit z makes
/// the force p u′ jump by −k (v_j starts with u = 0, u′ = −k/p⁺), and the
/// mass's equation m z̈ = k(u − z) reads (k − λ1 m) z − k u = 0.  Callers
/// refuse pivoting bodies on second-order beams ([`Beam::with_sprung`]).
fn second_order_border(beam: &Beam, station: usize, s: &crate::model::SprungAttachment) -> SprungBorder {
    let SprungKind::Translational { k } = &s.kind else {
        unreachable!("Beam::with_sprung refuses a pivoting body on a second-order beam")
    };
    let at = &beam.stations()[station].at;
    // the stiffness just past the station (the last piece's at η = 1, as
    // second_order_jumps writes the end)
    let piece = station.min(beam.pieces().len() - 1);
    let after = poly_eval(&beam.pieces()[piece].stiffness, at);
    let z = LinearInLambda::default;
    let c = LinearInLambda::constant;
    SprungBorder {
        station,
        start: [z(), c(-Rational::from(k / &after)), z(), z()],
        coupling: [c(k.clone()), z()],
        own: LinearInLambda {
            constant: k.clone(),
            lambda1: -s.mass.clone(),
            lambda2: Rational::new(),
        },
    }
}

/// The jumps of a second-order beam (docs/method.md §8.3): u is continuous
/// and the force p u′ jumps by (k − λ1 m) u at a station with a lumped mass
/// (or polar inertia) m and a spring k to ground, so
/// u′⁺ = (p⁻ u′⁻ + (k − λ1 m) u)/p⁺.  Rows 2 and 3 are zero: a second-order
/// state carries only (u, u′), and each step recomputes the rest from them.
/// The problem is self-adjoint, so the adjoint jumps are the same.
///
/// With `sprung`, a sprung mass's axial spring pulls the bar by k u at its
/// station, as a spring to ground would (its −k z part is the attachment's
/// own column, docs/method.md §8.5).
fn second_order_jumps(beam: &Beam, sprung: bool) -> Vec<Option<Jump>> {
    let pieces = beam.pieces().len();
    beam.stations()
        .iter()
        .enumerate()
        .map(|(i, st)| {
            let mut st = st.clone();
            if sprung {
                for s in beam.sprung().iter().filter(|s| s.at == st.at) {
                    if let SprungKind::Translational { k } = &s.kind {
                        st.kt += k;
                    }
                }
            }
            let after = (i < pieces).then(|| poly_eval(&beam.pieces()[i].stiffness, &st.at));
            let before = (i > 0).then(|| poly_eval(&beam.pieces()[i - 1].stiffness, &st.at));
            // outside the beam the force is p u′ with the inside's p (the end
            // row is written with it)
            let after = after.unwrap_or_else(|| before.clone().expect("one piece at least"));
            let before = before.unwrap_or_else(|| after.clone());
            if before == after && st.mass == 0 && st.kt == 0 {
                return None;
            }
            let inv = Rational::from(after.recip_ref());
            let z = LinearInLambda::default;
            let c = LinearInLambda::constant;
            let from_u = LinearInLambda {
                constant: Rational::from(&st.kt * &inv),
                lambda1: -Rational::from(&st.mass * &inv),
                lambda2: Rational::new(),
            };
            Some(Jump {
                entries: [
                    [c(Rational::from(1)), z(), z(), z()],
                    [from_u, c(before * &inv), z(), z()],
                    [z(), z(), z(), z()],
                    [z(), z(), z(), z()],
                ],
            })
        })
        .collect()
}

/// Whether the beam ends in a sharp tip at η = 1 (cone or wedge with β = 1).
pub fn has_sharp_tip(problem: &Problem) -> bool {
    matches!(
        problem.beam.taper(),
        Some(crate::model::Taper::Cone | crate::model::Taper::Wedge)
    ) && *problem.beam.beta() == 1
}

/// Whether the plain series about η = 0 solves `problem`: one piece, and the
/// jumps at both ends are the identity (the end rows of Eq. 21–23 then apply
/// to the series itself).
pub fn plain_series_applies(problem: &Problem) -> bool {
    problem.beam.pieces().len() == 1 && beam_jumps(&problem.beam).iter().all(Option::is_none)
}

/// ψ⁺ = J ψ⁻ over any coefficient ring (λ1 and λ2 as the ring's parameters).
pub fn apply_jump<R: CoefficientRing>(ring: &R, jump: &Jump, state: &[R::Poly; 4]) -> [R::Poly; 4] {
    std::array::from_fn(|row| {
        let mut terms: Vec<Term<'_, R::Poly>> = Vec::with_capacity(12);
        for (entry, v) in jump.entries[row].iter().zip(state) {
            for (w, l1, l2) in [
                (&entry.constant, false, false),
                (&entry.lambda1, true, false),
                (&entry.lambda2, false, true),
            ] {
                if !w.is_zero() {
                    terms.push(Term {
                        weight: w.clone(),
                        lambda1: l1,
                        lambda2: l2,
                        poly: v,
                    });
                }
            }
        }
        ring.combine(&terms)
    })
}

/// The jump at λ1 = 0 as a rational matrix.
fn jump_at_zero(jump: &Option<Jump>, lambda2: &Rational) -> [[Rational; 4]; 4] {
    std::array::from_fn(|r| {
        std::array::from_fn(|c| match jump {
            Some(j) => j.entries[r][c].at_zero(lambda2),
            None => Rational::from(u32::from(r == c)),
        })
    })
}

/// Solve J x = y for the triangular-by-blocks jump at λ1 = 0 (rows 0, 1 are
/// the identity, J[2][2] and J[3][3] are p⁻/p⁺ ≠ 0).
fn solve_jump(j: &[[Rational; 4]; 4], y: &[Rational; 4]) -> [Rational; 4] {
    let x0 = y[0].clone();
    let x1 = y[1].clone();
    let x2 = (Rational::from(&y[2] - &Rational::from(&j[2][1] * &x1)) - Rational::from(&j[2][0] * &x0)) / &j[2][2];
    let rest = Rational::from(&j[3][0] * &x0) + Rational::from(&j[3][1] * &x1) + Rational::from(&j[3][2] * &x2);
    let x3 = Rational::from(&y[3] - &rest) / &j[3][3];
    [x0, x1, x2, x3]
}

fn mat_vec(j: &[[Rational; 4]; 4], v: &[Rational; 4]) -> [Rational; 4] {
    std::array::from_fn(|r| j[r].iter().zip(v).map(|(a, b)| Rational::from(a * b)).sum())
}

/// The number of independent rigid-body modes φ = a + bη that are exact
/// eigenfunctions at λ1 = 0: they satisfy Eq. (17) at λ1 = 0 on every piece
/// (the bending term vanishes; the thrust term leaves λ2 b N'(η), so rotation
/// survives only without thrust or without N'φ'), every station's jump
/// conditions and both end conditions.  With `sharp_tip`, η = 1 is a sharp
/// tip and only boundedness is asked there.
///
/// Each such mode is a null vector of the determinant's matrix at λ1 = 0, so
/// λ1 = 0 is a root of order at least this count (`crate::certify` divides it
/// out with that proof).
///
/// ```
/// use amdm::boundary::{rigid_mode_count, EndCondition, Problem};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Cone, Rational::from((3, 4))).unwrap();
/// let free = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// assert_eq!(rigid_mode_count(&free, &Rational::new(), false), 2);
/// assert_eq!(rigid_mode_count(&free, &Rational::from(1), false), 1); // rotation needs N'φ' = 0
/// let clamped = Problem { left: EndCondition::Clamped, ..free };
/// assert_eq!(rigid_mode_count(&clamped, &Rational::new(), false), 0);
/// ```
pub fn rigid_mode_count(problem: &Problem, lambda2: &Rational, sharp_tip: bool) -> usize {
    let beam = &problem.beam;
    if beam.motion().order() == Order::Second {
        // u = const solves (p u′)′ = 0 and every jump at λ1 = 0 when no spring
        // holds it, and both ends when they are free; u = η solves neither
        // end's u′ = 0, so at most one rigid mode (docs/method.md §8.4)
        let free = problem.left == EndCondition::Free && problem.right == EndCondition::Free;
        return usize::from(free && beam.stations().iter().all(|s| s.kt == 0));
    }
    // each condition is linear in (a, b): evaluate it on φ = 1 and on φ = η
    let mut conditions: Vec<[Rational; 2]> = Vec::new();
    if *lambda2 != 0 && problem.piece_odes().iter().any(|o| o.a1.iter().any(|c| !c.is_zero())) {
        conditions.push([Rational::new(), Rational::from(1)]);
    }
    let linear = |eta: &Rational, which: usize| -> [Rational; 4] {
        let z = Rational::new;
        if which == 0 {
            [Rational::from(1), z(), z(), z()]
        } else {
            [eta.clone(), Rational::from(1), z(), z()]
        }
    };
    // the bare stations: at λ1 = 0 the rigid motion with z = φ, θ = φ′
    // leaves every sprung attachment's force zero (docs/method.md §7.6)
    let jumps = jumps_with(beam, false, false);
    let last = jumps.len() - 1;
    for (i, (st, jump)) in beam.stations().iter().zip(&jumps).enumerate() {
        let j = jump_at_zero(jump, lambda2);
        let mut rows: Vec<[Rational; 4]> = Vec::new();
        let states: [[Rational; 4]; 2];
        if i == 0 {
            rows.extend(problem.left.rows(End::Left, &stiffness_slope(beam, &st.at)));
            states = [0, 1].map(|w| solve_jump(&j, &linear(&st.at, w)));
        } else if i == last {
            if sharp_tip {
                continue;
            }
            rows.extend(problem.right.rows(End::Right, &stiffness_slope(beam, &st.at)));
            states = [0, 1].map(|w| mat_vec(&j, &linear(&st.at, w)));
        } else {
            // ψ⁺ − ψ⁻ must vanish: rows 2 and 3 of (J − I)ψ⁻
            let z = Rational::new;
            rows.push([z(), z(), Rational::from(1), z()]);
            rows.push([z(), z(), z(), Rational::from(1)]);
            states = [0, 1].map(|w| mat_vec(&j, &linear(&st.at, w)));
        }
        for row in &rows {
            let apply = |v: &[Rational; 4]| -> Rational { row.iter().zip(v).map(|(w, x)| Rational::from(w * x)).sum() };
            conditions.push([apply(&states[0]), apply(&states[1])]);
        }
    }
    2 - rank_2_columns(&conditions)
}

/// A proved lower bound on the order of λ1 = 0 as a root of the frequency
/// determinant: [`rigid_mode_count`], raised to 2 for a free–free body under
/// inertia-relief thrust with Eq. (17).  There translation is the only rigid
/// mode, but λ1 = 0 is still a double root (a Jordan chain): with
/// N′ = ∓3q (distributionally, point masses included), the λ1-derivative of the
/// translation solution is Z = (±η − W)/(3λ2), W the λ1 = 0 solution with
/// W'(0) = 1; Z meets every jump condition (the follower part of \[N\] is what
/// \[S\] asks of ±η/(3λ2), a point mass's \[S\] = m is its dead jump of N), and
/// the conditions at the far end applied to Z are those of W (at a sharp tip,
/// boundedness: Z is bounded there when W is), so the order-λ1 term of the
/// determinant cancels (docs/method.md §5.4).
///
/// ```
/// use amdm::boundary::{zero_root_order, EndCondition, Problem};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Cone, Rational::from((3, 4))).unwrap();
/// let free = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// assert_eq!(zero_root_order(&free, &Rational::from(1), false), 2);
/// ```
pub fn zero_root_order(problem: &Problem, lambda2: &Rational, sharp_tip: bool) -> usize {
    let rigid = rigid_mode_count(problem, lambda2, sharp_tip);
    if problem.beam.motion().order() == Order::Second {
        return rigid;
    }
    let eq17_thrust = *lambda2 != 0 && problem.model == ThrustModel::Eq17;
    let inertia_relief = matches!(problem.beam.load(), LoadLaw::InertiaRelief(_));
    let no_springs = problem.beam.stations().iter().all(|s| !s.has_spring());
    if eq17_thrust
        && inertia_relief
        && no_springs
        && problem.left == EndCondition::Free
        && problem.right == EndCondition::Free
    {
        return rigid.max(2);
    }
    rigid
}

/// Rank of a matrix with two columns, exactly.
fn rank_2_columns(rows: &[[Rational; 2]]) -> usize {
    let nonzero: Vec<&[Rational; 2]> = rows.iter().filter(|r| !r[0].is_zero() || !r[1].is_zero()).collect();
    let Some(first) = nonzero.first() else {
        return 0;
    };
    let independent = nonzero
        .iter()
        .any(|r| Rational::from(&first[0] * &r[1]) != Rational::from(&first[1] * &r[0]));
    if independent { 2 } else { 1 }
}

/// Everything that fixes the frequency determinant of a beam.
#[derive(Clone, Debug)]
pub struct Problem {
    /// The beam: pieces, stations, load law.
    pub beam: Beam,
    /// Which form of the thrust term is solved.
    pub model: ThrustModel,
    /// The ODE of the first piece (the one the plain series about η = 0 solves).
    pub ode: OdeCoefficients,
    /// The support at η = 0.
    pub left: EndCondition,
    /// The support at η = 1.
    pub right: EndCondition,
}

impl Problem {
    /// The problem of `beam` under the thrust form `model` with the given ends.
    ///
    /// ```
    /// use amdm::boundary::{EndCondition, Problem};
    /// use amdm::model::{Beam, Taper, ThrustModel};
    /// use rug::Rational;
    /// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
    /// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Clamped, EndCondition::Free);
    /// assert_eq!(p.ode.q, vec![Rational::from(1)]);
    /// ```
    pub fn new(beam: Beam, model: ThrustModel, left: EndCondition, right: EndCondition) -> Problem {
        Problem {
            ode: beam.ode(model),
            beam,
            model,
            left,
            right,
        }
    }

    /// Check that the ends suit the beam's motion: a second-order equation
    /// (axial, torsion) takes free, clamped (fixed) and translational-spring
    /// ends only ([`EndCondition::second_order_row`]).
    ///
    /// # Errors
    ///
    /// [`AmdmError::Invalid`] for [`Parameter::Left`] or [`Parameter::Right`].
    pub fn check_ends(&self) -> Result<()> {
        if self.beam.motion().order() == Order::Second {
            self.left
                .second_order_row(End::Left)
                .map_err(|e| e.for_parameter(Parameter::Left))?;
            self.right
                .second_order_row(End::Right)
                .map_err(|e| e.for_parameter(Parameter::Right))?;
        }
        Ok(())
    }

    /// The ODE of every piece, in order.
    pub fn piece_odes(&self) -> Vec<OdeCoefficients> {
        (0..self.beam.pieces().len())
            .map(|i| self.beam.piece_ode(i, self.model))
            .collect()
    }
}

/// Factors divided out of the determinant because they are not frequencies.
#[derive(Clone, Debug, Serialize)]
pub struct RemovedFactors {
    /// Power k of λ1^k removed (rigid-body modes at λ1 = 0).
    pub lambda1_power: usize,
    /// The rational constant (content) removed, as an exact string.
    pub content: String,
}

/// The exact frequency determinant D_{n,c}(λ1) for one truncation order n.
#[derive(Clone, Debug)]
pub struct FrequencyDeterminant {
    /// Truncation order n: the series Σ_{m<n} C_m η^m.
    pub terms: usize,
    /// λ1-degree c kept (`None`: the whole D_n, degree ≈ n/2).
    pub lambda1_degree: Option<usize>,
    /// The determinant as computed, before anything was divided out.
    pub raw: QPoly,
    /// The reduced determinant: primitive integer polynomial, positive leading
    /// coefficient, with λ1^k and the content divided out.
    pub reduced: QPoly,
    /// What was divided out, `raw = content · λ1^k · reduced`.
    pub removed: RemovedFactors,
}

/// The 2×2 determinant of the conditions at η = 1 applied to the two basis
/// series (Eq. 34–36), over any coefficient ring.
pub fn determinant_in<R: CoefficientRing>(problem: &Problem, ring: &R, n: usize) -> R::Poly {
    if problem.beam.motion().order() == Order::Second {
        // one solution, one condition: D = row · (u(1), u′(1)) (docs/method.md §8.3)
        let (Ok(init), Ok(row)) = (
            second_order_initial(&problem.left),
            problem.right.second_order_row(End::Right),
        ) else {
            return ring.constant(&Rational::new());
        };
        let c = taylor_coefficients(&problem.ode, ring, [&init[0], &init[1], &init[2], &init[3]], n);
        return end_value(ring, &row, &values_at_one(ring, &c, n));
    }
    let basis = initial_basis(&problem.beam, &problem.left);
    let rows = problem
        .right
        .rows(End::Right, &stiffness_slope(&problem.beam, &Rational::from(1)));
    let vals: Vec<[R::Poly; 4]> = basis
        .iter()
        .map(|init| {
            let c = taylor_coefficients(&problem.ode, ring, [&init[0], &init[1], &init[2], &init[3]], n);
            values_at_one(ring, &c, n)
        })
        .collect();
    end_determinant(ring, &rows, &vals)
}

/// det [row_r · state_b] (r, b = 0, 1): the 2×2 frequency determinant of the
/// two conditions at η = 1 applied to the two basis solutions (Eq. 34–36),
/// over any coefficient ring.
///
/// ```
/// use amdm::boundary::end_determinant;
/// use amdm::series::AtLambda;
/// use rug::Rational;
/// let r = |x: i32| Rational::from(x);
/// let ring = AtLambda { lambda1: r(0), lambda2: r(0) };
/// let rows = [[r(1), r(0), r(0), r(0)], [r(0), r(1), r(0), r(0)]];
/// let states = [[r(2), r(3), r(0), r(0)], [r(5), r(7), r(0), r(0)]];
/// assert_eq!(end_determinant(&ring, &rows, &states), r(2 * 7 - 5 * 3));
/// ```
pub fn end_determinant<R: CoefficientRing>(ring: &R, rows: &[[Rational; 4]; 2], states: &[[R::Poly; 4]]) -> R::Poly {
    let term = |weight: Rational, poly| Term {
        weight,
        lambda1: false,
        lambda2: false,
        poly,
    };
    // f[r][b] = row r applied to basis solution b
    let f: Vec<Vec<R::Poly>> = rows
        .iter()
        .map(|row| {
            states
                .iter()
                .map(|v| {
                    let terms: Vec<Term<'_, R::Poly>> = row
                        .iter()
                        .zip(v.iter())
                        .filter(|(w, _)| !w.is_zero())
                        .map(|(w, p)| term(w.clone(), p))
                        .collect();
                    ring.combine(&terms)
                })
                .collect()
        })
        .collect();
    determinant_2x2(ring, &f[0][0], &f[0][1], &f[1][0], &f[1][1])
}

/// The determinant of a square matrix over any coefficient ring, `None`
/// entries exact zeros, by Laplace expansion column after column over the
/// subsets of rows (2^n minors, no division: the bordered determinant of
/// docs/method.md §7.6 stays an exact polynomial, or entire function, in λ1).
///
/// ```
/// use amdm::boundary::square_determinant;
/// use amdm::series::AtLambda;
/// use rug::Rational;
/// let r = |x: i32| Some(Rational::from(x));
/// let ring = AtLambda { lambda1: Rational::new(), lambda2: Rational::new() };
/// let m = vec![vec![r(2), r(1), None], vec![r(1), r(3), r(1)], vec![None, r(1), r(4)]];
/// assert_eq!(square_determinant(&ring, &m), Rational::from(2 * (12 - 1) - 4));
/// ```
pub fn square_determinant<R: CoefficientRing>(ring: &R, matrix: &[Vec<Option<R::Poly>>]) -> R::Poly {
    let n = matrix.len();
    // minors[mask]: the determinant of rows `mask` (in order) × the first
    // popcount(mask) columns
    let mut minors: Vec<Option<R::Poly>> = vec![None; 1 << n];
    minors[0] = Some(ring.constant(&Rational::from(1)));
    // k is the column of the Laplace expansion, not an index into one slice
    #[allow(clippy::needless_range_loop)]
    for k in 0..n {
        let mut next: Vec<Option<R::Poly>> = vec![None; 1 << n];
        for mask in 0..(1usize << n) {
            if mask.count_ones() as usize != k + 1 {
                continue;
            }
            let mut products = Vec::new();
            for r in (0..n).filter(|r| mask & (1 << r) != 0) {
                let (Some(a), Some(minor)) = (&matrix[r][k], &minors[mask & !(1 << r)]) else {
                    continue;
                };
                // r is the i-th row of the mask; it sits in the last column k
                let i = (mask & ((1 << r) - 1)).count_ones() as usize;
                let sign = if (i + k).is_multiple_of(2) { 1 } else { -1 };
                products.push((sign, ring.mul(a, minor)));
            }
            if !products.is_empty() {
                let terms: Vec<Term<'_, R::Poly>> = products
                    .iter()
                    .map(|(sign, poly)| Term {
                        weight: Rational::from(*sign),
                        lambda1: false,
                        lambda2: false,
                        poly,
                    })
                    .collect();
                next[mask] = Some(ring.combine(&terms));
            }
        }
        minors = next;
    }
    minors[(1 << n) - 1]
        .take()
        .unwrap_or_else(|| ring.constant(&Rational::new()))
}

/// row · state: the one condition of a second-order end applied to the one
/// solution (the 1×1 frequency determinant of docs/method.md §8.3).
pub fn end_value<R: CoefficientRing>(ring: &R, row: &[Rational; 4], state: &[R::Poly; 4]) -> R::Poly {
    let terms: Vec<Term<'_, R::Poly>> = row
        .iter()
        .zip(state.iter())
        .filter(|(w, _)| !w.is_zero())
        .map(|(w, poly)| Term {
            weight: w.clone(),
            lambda1: false,
            lambda2: false,
            poly,
        })
        .collect();
    ring.combine(&terms)
}

/// The frequency determinant at a fixed rational λ2, with the factors that are
/// not vibration frequencies divided out exactly.
///
/// With `lambda1_degree = Some(c)` the arithmetic runs modulo λ1^(c+1), giving
/// D_{n,c}, the degree-c Taylor polynomial in λ1 of D_n (docs/method.md §4):
/// the coefficients of D_n above degree ≈ n/4 are dominated by the η-truncation
/// and only add spurious roots and cost.
///
/// ```
/// use amdm::boundary::{frequency_determinant, EndCondition, Problem};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let problem = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// let d = frequency_determinant(&problem, &Rational::new(), 40, None);
/// assert_eq!(d.removed.lambda1_power, 2); // the two rigid-body modes
/// ```
pub fn frequency_determinant(
    problem: &Problem,
    lambda2: &Rational,
    n: usize,
    lambda1_degree: Option<usize>,
) -> FrequencyDeterminant {
    let ring = Univariate {
        lambda2: lambda2.clone(),
        lambda1_degree,
    };
    let raw = determinant_in(problem, &ring, n);
    let k = raw.zero_root_multiplicity();
    let shifted = raw.shift_down(k);
    let (content, primitive) = if shifted.is_zero() {
        (Rational::new(), Vec::new())
    } else {
        shifted.content_and_primitive()
    };
    FrequencyDeterminant {
        terms: n,
        lambda1_degree,
        reduced: QPoly::from_integers(primitive),
        removed: RemovedFactors {
            lambda1_power: if raw.is_zero() { 0 } else { k },
            content: content.to_string(),
        },
        raw,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn free_free_basis_is_c0_c1() {
        let beam = Beam::preset(crate::model::Taper::Cone, Rational::from((3, 4))).unwrap();
        let b = initial_basis(&beam, &EndCondition::Free);
        let one = Rational::from(1);
        let zero = Rational::new();
        assert_eq!(b[0], [one.clone(), zero.clone(), zero.clone(), zero.clone()]);
        assert_eq!(b[1], [zero.clone(), one, zero.clone(), zero]);
    }

    #[test]
    fn spring_rows_match_eq21() {
        // η = 0: φ''' − 4βφ'' + K_T φ = 0 for the cone.
        let beam = Beam::preset(crate::model::Taper::Cone, Rational::from((1, 2))).unwrap();
        let s = EndCondition::Spring {
            kt: Rational::from(5),
            kr: Rational::from(7),
        };
        let rows = s.rows(End::Left, &stiffness_slope(&beam, &Rational::new()));
        assert_eq!(rows[0][1], Rational::from(-7));
        assert_eq!(rows[1][0], Rational::from(5));
        assert_eq!(rows[1][2], Rational::from(-2));
        // η = 1: φ''' − 4β/(1−β) φ'' − K_T φ = 0.
        let rows = s.rows(End::Right, &stiffness_slope(&beam, &Rational::from(1)));
        assert_eq!(rows[1][2], Rational::from(-4));
        assert_eq!(rows[1][0], Rational::from(-5));
        assert_eq!(rows[0][1], Rational::from(7));
    }
}
