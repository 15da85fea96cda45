//! Output: readable tables, one JSON object per run, plots and files, for the
//! results of any engine module (which it may all use; they do not use it).
//!
//! Submodules: [`files`] (writing through a temporary file), [`plot`] (SVG and
//! PNG figures), [`mode`] (mode-shape exports) and [`dimensional`] (ω and f
//! beside Ω).

pub mod dimensional;
pub mod files;
pub mod mode;
pub mod mode_pieces;
pub mod plot;
pub mod stability_map;

use crate::boundary::{FrequencyDeterminant, Problem};
use crate::certify::{Certificate, ConvergenceRow, Mode, RootBounds, Solution};
use crate::model::{TaperInput, ThrustModel};
use rug::float::Round;
use rug::{Float, Rational};
use serde::Serialize;
use serde_json::{Value, json};

/// `x` in plain decimal notation with `digits` significant digits, rounded in
/// the given direction (so `Round::Down`/`Round::Up` give rigorous bounds).
///
/// ```
/// use amdm::report::decimal;
/// use rug::{Float, float::Round};
/// let x = Float::with_val(64, 22.3732854480613);
/// assert_eq!(decimal(&x, 6, Round::Nearest), "22.3733");
/// assert_eq!(decimal(&x, 6, Round::Down), "22.3732");
/// assert_eq!(decimal(&Float::with_val(64, 0.0625), 2, Round::Up), "0.063");
/// ```
pub fn decimal(x: &Float, digits: u32, round: Round) -> String {
    let (negative, s, exp) = x.to_sign_string_exp_round(10, Some(digits as usize), round);
    let Some(exp) = exp else { return "0".to_string() };
    let sign = if negative { "-" } else { "" };
    let body = if exp <= 0 {
        format!("0.{}{}", "0".repeat((-exp) as usize), s)
    } else if exp as usize >= s.len() {
        format!("{}{}", s, "0".repeat(exp as usize - s.len()))
    } else {
        let (a, b) = s.split_at(exp as usize);
        format!("{a}.{b}")
    };
    format!("{sign}{body}")
}

/// The midpoint of an enclosure.
pub fn midpoint(lo: &Float, hi: &Float) -> Float {
    Float::with_val(lo.prec().max(hi.prec()), lo + hi) / 2u32
}

/// What the user asked for, exactly.
#[derive(Clone, Debug, Serialize)]
pub struct InputEcho {
    pub taper: String,
    /// Which taper parameter was given: `alpha`, `beta`, or `default`.
    pub given: String,
    pub alpha: String,
    pub beta: String,
    pub thrust_lambda2: String,
    pub left: String,
    pub right: String,
    pub model: String,
    pub model_note: Option<String>,
    /// Where the thrust acts and how the axial force is carried.
    pub load: String,
    /// F with P l²/(E I0) = F λ2 (3 M̄ under inertia relief).
    pub load_factor: String,
    /// P l²/(E I_ref) = F λ2 at this thrust, exactly.
    pub p_l2_over_ei_ref: String,
    /// The vehicle file the beam came from (units, references, segments,
    /// attachments), when it came from one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub beam_file: Option<Value>,
    /// The same in one line, for the text outputs.
    #[serde(skip)]
    pub beam_text: Option<String>,
}

impl InputEcho {
    /// Describe `problem` at thrust `lambda2`.
    pub fn new(problem: &Problem, given: Option<TaperInput>, lambda2: &Rational, model: ThrustModel) -> Self {
        let beta = problem.beam.beta().clone();
        let alpha = Rational::from(1) - &beta;
        InputEcho {
            taper: problem.beam.taper().map_or("general", |t| t.name()).to_string(),
            given: match given {
                Some(TaperInput::Alpha) => "alpha",
                Some(TaperInput::Beta) => "beta",
                None => "default",
            }
            .to_string(),
            alpha: alpha.to_string(),
            beta: beta.to_string(),
            thrust_lambda2: lambda2.to_string(),
            left: problem.left.to_string(),
            right: problem.right.to_string(),
            model: model.name().to_string(),
            load: problem.beam.load().describe(),
            load_factor: problem.beam.load_factor().to_string(),
            p_l2_over_ei_ref: (problem.beam.load_factor() * lambda2).to_string(),
            beam_file: None,
            beam_text: None,
            model_note: (model == ThrustModel::PaperEq18).then(|| {
                "paper-eq18: the paper's printed Eq. (18), which drops the N'φ' term of Eq. (17) (docs/paper-errata.md §1); for comparison only".to_string()
            }),
        }
    }
}

impl InputEcho {
    /// The lines every text output prints under its title: the beam file (if
    /// any) and where the thrust acts, by which load law, with P l²/(E I_ref).
    ///
    /// ```
    /// use amdm::boundary::{EndCondition, Problem};
    /// use amdm::model::{Beam, Taper, ThrustModel};
    /// use amdm::report::InputEcho;
    /// use rug::Rational;
    /// let p = Problem::new(Beam::preset(Taper::Uniform, Rational::new()).unwrap(), ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
    /// let e = InputEcho::new(&p, None, &Rational::from(2), ThrustModel::Eq17);
    /// assert_eq!(e.context_lines(), "load: thrust at the base (η = 0), inertia relief; P l²/(E I_ref) = 3 λ2 = 6\n");
    /// ```
    pub fn context_lines(&self) -> String {
        let mut out = String::new();
        if let Some(b) = &self.beam_text {
            out.push_str(&format!("beam: {b}\n"));
        }
        out.push_str(&format!(
            "load: {}; P l²/(E I_ref) = {} λ2 = {}\n",
            self.load, self.load_factor, self.p_l2_over_ei_ref
        ));
        out
    }

    /// The problem in a few words: the taper and α, β for a preset, or
    /// "general beam".
    pub fn beam_words(&self) -> String {
        if self.taper == "general" {
            "general beam".to_string()
        } else {
            format!(
                "{} taper, α = {}, β = {} (given: {})",
                self.taper, self.alpha, self.beta, self.given
            )
        }
    }
}

/// Ω as printed: the enclosure's midpoint to `digits` significant digits.
fn omega_text(b: &RootBounds, digits: u32) -> String {
    decimal(&midpoint(&b.omega_lo, &b.omega_hi), digits, Round::Nearest)
}

fn bounds_json(b: &RootBounds, digits: u32) -> Value {
    json!({
        "omega": omega_text(b, digits),
        "omega_lower": decimal(&b.omega_lo, digits + 5, Round::Down),
        "omega_upper": decimal(&b.omega_hi, digits + 5, Round::Up),
        "lambda1": decimal(&midpoint(&b.lambda1_lo, &b.lambda1_hi), digits, Round::Nearest),
        "lambda1_lower": decimal(&b.lambda1_lo, digits + 5, Round::Down),
        "lambda1_upper": decimal(&b.lambda1_hi, digits + 5, Round::Up),
    })
}

/// Why a result of the plain AMDM series is not certified.
const UNCERTIFIED_SERIES: &str = "estimated: the enclosure is of a root of the truncated determinant D_{n,c}; successive orders agree, but no truncation bound was computed (omit --terms/--uncertified for a certificate)";

fn mode_json(m: &Mode, digits: u32) -> Value {
    let mut v = bounds_json(&m.bounds, digits);
    let obj = v.as_object_mut().expect("object");
    obj.insert("index".into(), json!(m.index));
    obj.insert("terms".into(), json!(m.terms));
    obj.insert("lambda1_degree".into(), json!(m.lambda1_degree));
    obj.insert("converged".into(), json!(m.converged));
    obj.insert("certified".into(), json!(false));
    obj.insert(
        "reason".into(),
        json!(m.reason.clone().unwrap_or_else(|| UNCERTIFIED_SERIES.to_string())),
    );
    obj.insert(
        "status".into(),
        json!(if m.converged {
            "converged (estimated: successive orders agree)"
        } else {
            "not converged"
        }),
    );
    if let Some((n, b)) = &m.previous {
        obj.insert("compared_with_terms".into(), json!(n));
        obj.insert(
            "omega_at_compared_terms".into(),
            json!(decimal(&midpoint(&b.omega_lo, &b.omega_hi), digits, Round::Nearest)),
        );
    }
    v
}

/// The JSON object printed by `solve --json`.
pub fn solve_json(input: &InputEcho, sol: &Solution, digits: u32) -> Value {
    json!({
        "input": input,
        "digits": digits,
        "enclosure_of": "roots of the truncated determinant D_{n,c} (rigorous); agreement of successive orders is evidence, not a proof, for the eigenvalues of Eq. (17)",
        "removed_factors": sol.removed,
        "orders_tried": sol.orders_tried,
        "modes": sol.modes.iter().map(|m| mode_json(m, digits)).collect::<Vec<_>>(),
    })
}

/// The first lines of `solve`'s table: the problem, and the model's note.
fn solve_header(input: &InputEcho) -> String {
    let mut out = format!(
        "amdm solve: {}, λ2 = {}, ends {}–{}, model {}\n",
        input.beam_words(),
        input.thrust_lambda2,
        input.left,
        input.right,
        input.model
    );
    if let Some(note) = &input.model_note {
        out.push_str(&format!("note: {note}\n"));
    }
    out.push_str(&input.context_lines());
    out
}

/// The readable table printed by `solve`.
pub fn solve_table(input: &InputEcho, sol: &Solution, digits: u32) -> String {
    let mut out = String::new();
    out.push_str(&solve_header(input));
    if sol.removed.lambda1_power > 0 {
        out.push_str(&format!(
            "removed from the determinant: λ1^{} (rigid-body modes at λ1 = 0) and the constant {}\n",
            sol.removed.lambda1_power,
            abbreviate(&sol.removed.content)
        ));
    }
    out.push_str(&format!(
        "{:>4}  {:<w$}  {:>6}  {:>4}  status\n",
        "mode",
        "Ω = √λ1",
        "n",
        "c",
        w = digits as usize + 2
    ));
    for m in &sol.modes {
        let omega = omega_text(&m.bounds, digits);
        let status = if m.converged {
            format!("converged: n = {} agrees", m.previous.as_ref().map_or(0, |p| p.0))
        } else {
            format!("NOT CONVERGED: {}", m.reason.clone().unwrap_or_default())
        };
        out.push_str(&format!(
            "{:>4}  {:<w$}  {:>6}  {:>4}  {}\n",
            m.index,
            omega,
            m.terms,
            m.lambda1_degree,
            status,
            w = digits as usize + 2
        ));
    }
    out.push_str(
        "enclosures are rigorous for the truncated determinant; \"converged\" is an estimate, not a certificate\n",
    );
    out
}

fn abbreviate(s: &str) -> String {
    if s.len() > 40 {
        format!("{}…({} chars)", &s[..20], s.len())
    } else {
        s.to_string()
    }
}

/// The JSON object printed by `convergence --json`.
pub fn convergence_json(
    input: &InputEcho,
    rows: &[ConvergenceRow],
    met: &[Option<usize>],
    epsilon: &Rational,
    digits: u32,
) -> Value {
    json!({
        "input": input,
        "epsilon": epsilon.to_string(),
        "criterion": "Eq. (37): |Ω[n] − Ω[n−1]| ≤ ε",
        "rows": rows.iter().map(|r| json!({
            "terms": r.terms,
            "omegas": r.omegas.iter().map(|b| decimal(&midpoint(&b.omega_lo, &b.omega_hi), digits, Round::Nearest)).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
        "eq37_met_at": met,
    })
}

/// The readable table printed by `convergence`.
pub fn convergence_table(rows: &[ConvergenceRow], met: &[Option<usize>], epsilon: &Rational, digits: u32) -> String {
    let mut out = String::new();
    let w = digits as usize + 3;
    out.push_str(&format!("{:>5}", "n"));
    for i in 0..met.len() {
        out.push_str(&format!("  {:<w$}", format!("Ω{}[n]", i + 1)));
    }
    out.push('\n');
    for r in rows {
        out.push_str(&format!("{:>5}", r.terms));
        for b in &r.omegas {
            out.push_str(&format!(
                "  {:<w$}",
                decimal(&midpoint(&b.omega_lo, &b.omega_hi), digits, Round::Nearest)
            ));
        }
        out.push('\n');
    }
    for (i, m) in met.iter().enumerate() {
        match m {
            Some(n) => out.push_str(&format!(
                "mode {}: Eq. (37) with ε = {} first met at n = {n}\n",
                i + 1,
                epsilon
            )),
            None => out.push_str(&format!(
                "mode {}: Eq. (37) with ε = {} not met in this range\n",
                i + 1,
                epsilon
            )),
        }
    }
    out
}

/// The JSON object printed by `determinant --json`.
pub fn determinant_json(input: &InputEcho, det: &FrequencyDeterminant) -> Value {
    json!({
        "input": input,
        "terms": det.terms,
        "lambda1_degree": det.lambda1_degree,
        "variable": "lambda1",
        "raw_coefficients": det.raw.coefficients().iter().map(|c| c.to_string()).collect::<Vec<_>>(),
        "reduced_coefficients": det.reduced.coefficients().iter().map(|c| c.to_string()).collect::<Vec<_>>(),
        "removed_factors": det.removed,
        "relation": "raw = content · λ1^lambda1_power · reduced",
    })
}

/// The JSON object printed by `solve --json` on the certified path.
pub fn certificate_json(input: &InputEcho, cert: &Certificate, digits: u32) -> Value {
    let t = &cert.truncation;
    let modes: Vec<Value> = cert
        .modes
        .iter()
        .map(|m| {
            let mut v = bounds_json(&m.bounds, digits);
            let obj = v.as_object_mut().expect("object");
            obj.insert("index".into(), json!(m.index));
            obj.insert("certified".into(), json!(m.certified));
            if let Some(r) = &m.reason {
                obj.insert("reason".into(), json!(r));
            }
            v
        })
        .collect();
    let all = cert.modes.len() >= cert.requested && cert.modes.iter().all(|m| m.certified);
    json!({
        "input": input,
        "digits": digits,
        "method": "certified",
        "enclosure_of": "eigenvalues of Eq. (17) itself: each [lower, upper] is proved to hold exactly one eigenvalue, and the i-th is the i-th real eigenvalue above the rigid-body modes (under thrust complex pairs are not counted)",
        "certified": all,
        "reason": cert.stopped,
        "truncation_bound": if t.steps == 0 && !t.sharp_tip { Value::Null } else { json!({
            "statement": "|D(λ1)/λ1^k − P(λ1)| ≤ bound for every complex λ1 with |λ1| ≤ lambda1_range, P the exact polynomial whose band |P| ≤ bound is isolated by Sturm sequences; all series tails, λ1-truncations and roundings included",
            "bound": format!("{:.6e}", Float::with_val(64, &t.bound)),
            "relative_to_sup_of_p": format!("{:.6e}", Float::with_val(64, &t.bound) / Float::with_val(64, &t.scale)),
            "lambda1_range": t.lambda1_range.to_string(),
            "rigid_modes_removed": t.rigid_modes,
            "lambda1_degree": t.lambda1_degree,
            "precision_bits": t.precision,
            "steps": t.steps,
            "max_terms_per_step": t.max_terms,
            "total_terms": t.total_terms,
            "sharp_tip": t.sharp_tip,
            "passes": cert.passes,
        })},
        "truncation_bound_reason": if t.steps == 0 && !t.sharp_tip {
            json!(format!("no pass of the proof completed: {}", cert.stopped.as_deref().unwrap_or("it was not run")))
        } else {
            Value::Null
        },
        "modes": modes,
    })
}

/// The readable table printed by `solve` on the certified path.
pub fn certificate_table(input: &InputEcho, cert: &Certificate, digits: u32) -> String {
    let t = &cert.truncation;
    let mut out = String::new();
    out.push_str(&solve_header(input));
    if t.steps == 0 && !t.sharp_tip {
        out.push_str("proof: no pass completed\n");
    } else {
        out.push_str(&format!(
            "proof: |D/λ1^{} − P| ≤ {:.3e} on |λ1| ≤ {} ({} steps, n ≤ {} per step, c = {}, {} bits){}\n",
            t.rigid_modes,
            Float::with_val(64, &t.bound),
            t.lambda1_range,
            t.steps,
            t.max_terms,
            t.lambda1_degree,
            t.precision,
            if t.sharp_tip {
                ", Frobenius expansion at the sharp tip"
            } else {
                ""
            }
        ));
    }
    out.push_str(&format!(
        "{:>4}  {:<w$}  status\n",
        "mode",
        "Ω = √λ1",
        w = digits as usize + 2
    ));
    for m in &cert.modes {
        let omega = omega_text(&m.bounds, digits);
        let status = if m.certified {
            format!(
                "certified: Ω ∈ [{}, {}]",
                decimal(&m.bounds.omega_lo, digits + 2, Round::Down),
                decimal(&m.bounds.omega_hi, digits + 2, Round::Up)
            )
        } else {
            format!("NOT CERTIFIED: {}", m.reason.clone().unwrap_or_default())
        };
        out.push_str(&format!(
            "{:>4}  {:<w$}  {}\n",
            m.index,
            omega,
            status,
            w = digits as usize + 2
        ));
    }
    if input.thrust_lambda2 != "0" {
        out.push_str(
            "under thrust the problem is not self-adjoint: modes are numbered among the real eigenvalues; complex pairs (past a coalescence) are not listed here (see `amdm sweep` and `amdm critical`)\n",
        );
    }
    let proved = cert.modes.iter().filter(|m| m.certified).count();
    if let Some(why) = &cert.stopped
        && proved < cert.requested
    {
        out.push_str(&format!("not certified beyond mode {proved}: {why}\n"));
    }
    out
}
