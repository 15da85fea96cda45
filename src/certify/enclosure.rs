//! The true frequency determinant D(λ1) of Eq. (17) as one Taylor model: an
//! exact polynomial in u = λ1/Λ (dyadic coefficients) plus a proved bound of
//! everything the truncations and roundings left out, valid for |λ1| ≤ Λ.
//!
//! - Ordinary far end: the two basis solutions of the conditions at η = 0
//!   (`boundary::initial_basis`) are carried into the first piece, continued
//!   along each piece, across each station by its jump conditions
//!   (`boundary::station_jump`, docs/method.md §7) and out of the last piece,
//!   and the 2×2 determinant of the conditions at η = 1 is formed (Eq. 34–36).
//! - Sharp tip (β = 1, paper Table 2): they are continued to η = 1/2 and
//!   matched with the two solutions bounded at the tip, D = det[Y1 Y2 Z1 Z2].

use super::continuation::{ContinuationStats, ModelFailure, State, continue_states, tip_series, tip_states};
use super::tip::{near_tip, near_tip_states, near_tip_unsolvable_under_thrust, sharp_tip_thrust_refusal};
use crate::boundary::{
    End, EndCondition, Jump, LinearInLambda, Problem, apply_jump, beam_jumps, end_determinant, end_value,
    has_sharp_tip, initial_basis, second_order_initial, sprung_borders, square_determinant, stiffness_slope,
};
use crate::model::Order;
use crate::series::{CoefficientRing, TaylorModel, TaylorModelRing, Term, determinant_2x2};
use rug::{Integer, Rational};

fn weighted<'a>(weight: &Rational, poly: &'a TaylorModel) -> Term<'a, TaylorModel> {
    Term {
        weight: weight.clone(),
        lambda1: false,
        lambda2: false,
        poly,
    }
}

/// The determinant of a 4×4 matrix of models, columns given, by Laplace
/// expansion along the first two columns (six 2×2 minors of each pair).
fn determinant_4x4(ring: &TaylorModelRing, cols: [&State; 4]) -> TaylorModel {
    let minor = |a: &State, b: &State, i: usize, j: usize| determinant_2x2(ring, &a[i], &a[j], &b[i], &b[j]);
    let pairs = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];
    let mut products = Vec::with_capacity(6);
    let mut signs = Vec::with_capacity(6);
    for &(i, j) in &pairs {
        let (k, l) = {
            let rest: Vec<usize> = (0..4).filter(|r| *r != i && *r != j).collect();
            (rest[0], rest[1])
        };
        // sign of the permutation (i j k l) of (0 1 2 3)
        let perm = [i, j, k, l];
        let inversions = (0..4)
            .flat_map(|a| (a + 1..4).map(move |b| (a, b)))
            .filter(|&(a, b)| perm[a] > perm[b])
            .count();
        signs.push(if inversions % 2 == 0 { 1 } else { -1 });
        let left = minor(cols[0], cols[1], i, j);
        let right = minor(cols[2], cols[3], k, l);
        products.push(ring.mul(&left, &right));
    }
    let terms: Vec<Term<'_, TaylorModel>> = products
        .iter()
        .zip(&signs)
        .map(|(p, s)| weighted(&Rational::from(*s), p))
        .collect();
    ring.combine(&terms)
}

/// D(λ1) as a Taylor model in `ring` (valid for |λ1 − λ*| ≤ Λ, λ* =
/// `ring.lambda1_centre`, Λ = `ring.lambda1_scale`),
/// or the reason it cannot be formed.  `max_terms` caps the order per step.
pub fn determinant_model(
    problem: &Problem,
    ring: &TaylorModelRing,
    max_terms: usize,
    stats: &mut ContinuationStats,
) -> Result<TaylorModel, ModelFailure> {
    if !problem.beam.sprung().is_empty() {
        return sprung_model(problem, ring, max_terms, stats);
    }
    if problem.beam.motion().order() == Order::Second {
        return second_order_model(problem, ring, max_terms, stats);
    }
    let sharp = has_sharp_tip(problem);
    if sharp {
        if problem.right != EndCondition::Free {
            return Err(ModelFailure::SharpTipNotFree);
        }
        if (ring.lambda2 != 0 || ring.lambda2_radius != 0)
            && let Some(reason) = sharp_tip_thrust_refusal(problem)
        {
            return Err(ModelFailure::SharpTipUnderThrust(reason));
        }
    }
    // initial_basis gives Taylor coefficients C_k; states hold φ^(k)(0) = k! C_k.
    let fact = [1u32, 1, 2, 6];
    let mut states: Vec<State> = initial_basis(&problem.beam, &problem.left)
        .iter()
        .map(|c| std::array::from_fn(|k| ring.constant(&Rational::from(&c[k] * fact[k]))))
        .collect();
    let zero = Rational::new();
    let jumps = beam_jumps(&problem.beam);
    let across = |states: Vec<State>, jump: &Option<Jump>| match jump {
        Some(j) => states.iter().map(|s| apply_jump(ring, j, s)).collect(),
        None => states,
    };
    if sharp {
        let matching = Rational::from((1, 2));
        let y = continue_states(&problem.ode, ring, states, &zero, &matching, max_terms, stats)?;
        let z = tip_states(&problem.ode, ring, &matching, max_terms, stats)?;
        return Ok(determinant_4x4(ring, [&y[0], &y[1], &z[0], &z[1]]));
    }
    // a near-sharp tip: match at η = 1/2 with the free-end solutions built
    // from the Frobenius solutions about η_s = 1/β (docs/method.md §5.9),
    // unless their correction costs accuracy and re-expansion to η = 1 can
    // still reach the end (ε ≥ 2^-64); under thrust only there, and only with
    // N of the base thrust's form about η_s
    let far = Rational::from((1, Integer::from(1) << 64u32));
    let thrust = ring.lambda2 != 0 || ring.lambda2_radius != 0;
    if thrust && let Some(gap) = near_tip_unsolvable_under_thrust(problem) {
        return Err(ModelFailure::NearTipUnderThrust { gap });
    }
    if let Some(near) = near_tip(problem)
        && (!thrust || near.gap < far)
    {
        let matching = Rational::from((1, 2));
        let mut tip_stats = ContinuationStats::default();
        let lambda2_abs = Rational::from(ring.lambda2.abs_ref()) + &ring.lambda2_radius;
        let ode = match &near.base_thrust {
            Some(base) if thrust => &base.shifted_ode,
            _ => &problem.ode,
        };
        let z = tip_series(ode, ring, &near.tip, &matching, max_terms, &mut tip_stats).and_then(|series| {
            near_tip_states(
                &near,
                series,
                ring.prec,
                [&ring.lambda1_bound(), &lambda2_abs],
                &matching,
            )
        });
        let unreachable = near.gap < far;
        match z {
            Ok((z, accurate)) if accurate || unreachable => {
                stats.max_terms = stats.max_terms.max(tip_stats.max_terms);
                stats.total_terms += tip_stats.total_terms;
                let y = continue_states(&problem.ode, ring, states, &zero, &matching, max_terms, stats)?;
                return Ok(determinant_4x4(ring, [&y[0], &y[1], &z[0], &z[1]]));
            }
            Err(why) if unreachable => return Err(why),
            _ => {}
        }
    }
    // outside → first piece, along each piece, across each station, → outside
    states = across(states, &jumps[0]);
    for (i, (piece, ode)) in problem.beam.pieces().iter().zip(problem.piece_odes()).enumerate() {
        states = continue_states(&ode, ring, states, &piece.start, &piece.end, max_terms, stats)?;
        states = across(states, &jumps[i + 1]);
    }
    let y = states;
    let one = Rational::from(1);
    let rows = problem.right.rows(End::Right, &stiffness_slope(&problem.beam, &one));
    Ok(end_determinant(ring, &rows, &y))
}

/// D(λ1) of a beam with sprung attachments: the bordered determinant of
/// docs/method.md §7.6.  Beside the two basis solutions y1, y2 from η = 0,
/// each attachment j carries the solution v_j that is zero before its
/// station and starts there with the state of its unit unknown (z_j or
/// θ_j), all continued along the pieces and across the stations alike; the
/// unknowns (α1, α2, x_1..x_s) of α1 y1 + α2 y2 + Σ x_j v_j meet the two
/// conditions at η = 1 and one row per attachment,
/// q_j x_j − coupling_j · (φ, φ′)(η_j) = 0, and D is the determinant of
/// that (2 + s)-square system: entire in λ1, with no division, its zeros the
/// coupled system's eigenvalues.  A second-order beam has the one solution
/// Y and one row at η = 1, so a (1 + s)-square system (§8.5).
fn sprung_model(
    problem: &Problem,
    ring: &TaylorModelRing,
    max_terms: usize,
    stats: &mut ContinuationStats,
) -> Result<TaylorModel, ModelFailure> {
    // the proof's callers refuse sharp and near-sharp tips with sprung
    // attachments (their matching at η = 1/2 would skip stations)
    let second = problem.beam.motion().order() == Order::Second;
    // the basis that meets the conditions at η = 0: two bending solutions,
    // or the one second-order solution (docs/method.md §8.5), and as many
    // rows at η = 1
    let mut states: Vec<State> = if second {
        let Ok(init) = second_order_initial(&problem.left) else {
            return Err(ModelFailure::NotSecondOrderEnd);
        };
        vec![std::array::from_fn(|k| ring.constant(&init[k]))]
    } else {
        let fact = [1u32, 1, 2, 6];
        initial_basis(&problem.beam, &problem.left)
            .iter()
            .map(|c| std::array::from_fn(|k| ring.constant(&Rational::from(&c[k] * fact[k]))))
            .collect()
    };
    let base = states.len();
    // in station order, so that attachment j's column (made at its station)
    // is column base + j under its row base + j; permuting rows and columns
    // alike leaves D as it is
    let mut borders = sprung_borders(&problem.beam);
    borders.sort_by_key(|b| b.station);
    let n = base + borders.len();
    let one = ring.constant(&Rational::from(1));
    let linear = |e: &LinearInLambda, poly: &TaylorModel| -> Option<TaylorModel> {
        let mut terms = Vec::with_capacity(2);
        for (w, l1) in [(&e.constant, false), (&e.lambda1, true)] {
            if !w.is_zero() {
                terms.push(Term {
                    weight: w.clone(),
                    lambda1: l1,
                    lambda2: false,
                    poly,
                });
            }
        }
        (!terms.is_empty()).then(|| ring.combine(&terms))
    };
    // matrix[row][column]: rows below base the end conditions, base + j
    // attachment j's
    let mut matrix: Vec<Vec<Option<TaylorModel>>> = vec![vec![None; n]; n];
    let jumps = beam_jumps(&problem.beam);
    let pieces = problem.beam.pieces();
    let odes = problem.piece_odes();
    for i in 0..=pieces.len() {
        if let Some(j) = &jumps[i] {
            states = states.iter().map(|s| apply_jump(ring, j, s)).collect();
        }
        // the rows of the attachments here, from (φ, φ′) of every column so
        // far (φ, φ′ are continuous; the columns started here are zero)
        for (j, b) in borders.iter().enumerate().filter(|(_, b)| b.station == i) {
            for (col, state) in states.iter().enumerate() {
                let products: Vec<TaylorModel> = (0..2).filter_map(|d| linear(&b.coupling[d], &state[d])).collect();
                if !products.is_empty() {
                    let terms: Vec<Term<'_, TaylorModel>> =
                        products.iter().map(|p| weighted(&Rational::from(-1), p)).collect();
                    matrix[base + j][col] = Some(ring.combine(&terms));
                }
            }
            // its own column is made below, after its row: q_j alone
            matrix[base + j][base + j] = linear(&b.own, &one);
        }
        for b in borders.iter().filter(|b| b.station == i) {
            let zero = ring.constant(&Rational::new());
            states.push(std::array::from_fn(|k| {
                linear(&b.start[k], &one).unwrap_or_else(|| zero.clone())
            }));
        }
        if i < pieces.len() {
            states = continue_states(
                &odes[i],
                ring,
                states,
                &pieces[i].start,
                &pieces[i].end,
                max_terms,
                stats,
            )?;
        }
    }
    let rows = if second {
        let Ok(row) = problem.right.second_order_row(End::Right) else {
            return Err(ModelFailure::NotSecondOrderEnd);
        };
        vec![row]
    } else {
        problem
            .right
            .rows(End::Right, &stiffness_slope(&problem.beam, &Rational::from(1)))
            .to_vec()
    };
    for (r, row) in rows.iter().enumerate() {
        for (col, state) in states.iter().enumerate() {
            matrix[r][col] = Some(end_value(ring, row, state));
        }
    }
    Ok(square_determinant(ring, &matrix))
}

/// D(λ1) of a second-order beam (axial or torsional motion, docs/method.md
/// §8.3): the one solution that meets the condition at η = 0 is carried
/// along each piece and across each station exactly as the bending basis is,
/// and the one condition at η = 1 applied to it is D, a 1×1 determinant.
fn second_order_model(
    problem: &Problem,
    ring: &TaylorModelRing,
    max_terms: usize,
    stats: &mut ContinuationStats,
) -> Result<TaylorModel, ModelFailure> {
    // the ends were checked when the problem was certified (Problem::check_ends)
    let (Ok(init), Ok(row)) = (
        second_order_initial(&problem.left),
        problem.right.second_order_row(End::Right),
    ) else {
        return Err(ModelFailure::NotSecondOrderEnd);
    };
    let state: State = std::array::from_fn(|k| ring.constant(&init[k]));
    let jumps = beam_jumps(&problem.beam);
    let across = |states: Vec<State>, jump: &Option<Jump>| match jump {
        Some(j) => states.iter().map(|s| apply_jump(ring, j, s)).collect(),
        None => states,
    };
    let mut states = across(vec![state], &jumps[0]);
    for (i, (piece, ode)) in problem.beam.pieces().iter().zip(problem.piece_odes()).enumerate() {
        states = continue_states(&ode, ring, states, &piece.start, &piece.end, max_terms, stats)?;
        states = across(states, &jumps[i + 1]);
    }
    Ok(end_value(ring, &row, &states[0]))
}
