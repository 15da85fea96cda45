//! The paper's rocket through the library: the certified first three
//! frequencies of the free–free cone with α = b1/b0 = 1/4, no thrust (what
//! `amdm solve` prints by default).
//!
//! ```sh
//! cargo run --release --example certified_default          # 20 digits
//! cargo run --release --example certified_default -- 40    # 40 digits
//! ```

use amdm::boundary::{EndCondition, Problem};
use amdm::certify::{CertifyOptions, certify};
use amdm::model::{Beam, Taper, ThrustModel};
use amdm::report::decimal;
use amdm::rug::Rational;
use amdm::rug::float::Round;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let digits: u32 = match std::env::args().nth(1) {
        Some(d) => d
            .parse()
            .map_err(|_| format!("digits must be a whole number, not '{d}'"))?,
        None => 20,
    };
    // β = 1 − α is the taper parameter of the paper's Eq. (17)
    let beam = Beam::preset(Taper::Cone, Rational::from((3, 4)))?;
    let problem = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
    let options = CertifyOptions {
        digits,
        ..CertifyOptions::default()
    };
    let cert = certify(&problem, &Rational::new(), &options)?;
    let shown = digits as usize + 3;
    for m in &cert.modes {
        // outward rounding keeps the printed interval a proved enclosure
        let lo = decimal(&m.bounds.omega_lo, shown as u32, Round::Down);
        let hi = decimal(&m.bounds.omega_hi, shown as u32, Round::Up);
        let status = if m.certified { "certified" } else { "not certified" };
        println!("mode {}: Ω ∈ [{lo}, {hi}] ({status})", m.index);
    }
    if let Some(why) = &cert.stopped {
        println!("stopped: {why}");
    }
    Ok(())
}
