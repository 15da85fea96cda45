//! The proof below the bracket (docs/method.md §6.8) on the uniform free–free
//! beam: every window holds a real eigenvalue below Beal's flutter, the proof
//! never reaches past the flutter thrust of the shooting reference
//! (tests/common/references.rs, another method), and `critical` says exactly
//! what was proved.

mod common;

use amdm::model::{Taper, ThrustModel};
use amdm::stability::scan::{FirstStop, prove_first_stable};
use common::cli::json;
use common::engine::problem;
use common::references;
use rug::{Float, Rational};

fn uniform() -> amdm::boundary::Problem {
    problem(Taper::Uniform, "0", "free", "free", ThrustModel::Eq17)
}

#[test]
fn below_beals_flutter_every_window_holds_a_real_eigenvalue() {
    let to = Rational::from((73, 2)); // 36.5, below the flutter at 36.563…
    assert!(Float::with_val(256, &to) < references::beal_flutter().0);
    let f = prove_first_stable(&uniform(), &to, 3, 200, 1000).unwrap();
    assert!(f.windows_proved(), "{:?}", f.stopped);
    assert_eq!(f.reached, to);
    assert_eq!(f.modes, 3);
    assert!(f.cells >= 1 && f.closed <= f.cells && f.tries >= f.cells, "{f:?}");
    // the whole statement holds exactly when every cell's circle does, and a
    // cell left open is named
    assert_eq!(f.proved(), f.closed == f.cells);
    assert_eq!(f.open_cell.is_none(), f.proved());
    // Λ lies above mode 3 and below mode 4 at λ2 = 0 (β_n⁴ of cos β cosh β = 1:
    // 14 617.3 and 39 943.8), where the edges x_3 of the cells start
    let r = f.radius.clone().unwrap();
    assert!(r > 3804 && r < 39944, "{}", Float::with_val(64, &r));
}

#[test]
fn the_proof_never_reaches_past_the_flutter() {
    // asked up to 40: the modes 1 and 2 meet at 36.563… (shooting), so no
    // cell may be proved past it
    let f = prove_first_stable(&uniform(), &Rational::from(40), 2, 200, 1000).unwrap();
    assert!(!f.windows_proved() && !f.proved());
    let reached = Float::with_val(256, &f.reached);
    assert!(reached < references::beal_flutter().0, "{reached}");
    assert!(reached > 30, "{reached}: the cells below the flutter close");
    assert!(
        matches!(
            f.stopped,
            Some(FirstStop::Unstable { .. } | FirstStop::TooNarrow { .. } | FirstStop::Budget { .. })
        ),
        "{:?}",
        f.stopped
    );
}

#[test]
fn nothing_to_prove_below_zero_thrust() {
    let f = prove_first_stable(&uniform(), &Rational::new(), 3, 200, 1000).unwrap();
    assert!(matches!(f.stopped, Some(FirstStop::Refused(_))) && !f.proved());
}

#[test]
fn critical_says_what_the_proof_below_the_bracket_holds() {
    let v = json(&["critical", "--taper", "uniform", "--digits", "10", "--json"]);
    let first = &v["first_instability"];
    assert_eq!(first["windows_proved"], true, "{first}");
    let proved = v["first_proved"].as_bool().unwrap();
    let statement = first["statement"].as_str().unwrap();
    let certificate = v["certificate"].as_str().unwrap();
    // the bracket keeps "the scan's finding" exactly when the first is not proved
    assert_eq!(certificate.contains("the scan's finding"), !proved, "{certificate}");
    assert_eq!(statement.starts_with("stable for every λ2"), proved, "{statement}");
    if !proved {
        assert!(statement.starts_with("first instability not proved"), "{statement}");
        assert!(first["open_cell"]["reason"].is_string(), "{first}");
    }
    assert!(first["cells"].as_u64().unwrap() >= first["closed_cells"].as_u64().unwrap());
    let skipped = json(&[
        "critical",
        "--taper",
        "uniform",
        "--digits",
        "10",
        "--json",
        "--no-first-proof",
    ]);
    assert!(skipped["first_instability"].is_null());
    assert_eq!(skipped["first_proved"], false);
    assert!(skipped["certificate"].as_str().unwrap().contains("the scan's finding"));
}
