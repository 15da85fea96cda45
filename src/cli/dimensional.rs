//! The optional dimensional flags shared by `solve` and `mode`.

use super::error::Result;
use amdm::error::Parameter;
use amdm::exact::parse_rational;
use amdm::units::{PhysicalBeam, PhysicalBeamParts};
use clap::Args;

/// Length, material and base section: give all of --length,
/// --youngs-modulus, --density and one section to get ω and f beside Ω.
#[derive(Args, Clone, Debug, Default)]
pub(super) struct DimensionalArgs {
    /// Beam length l in m (dimensional output).
    #[arg(
        long,
        allow_hyphen_values = true,
        help_heading = "Dimensional frequencies (SI units)"
    )]
    length: Option<String>,
    /// Young's modulus E in Pa, e.g. 70e9.
    #[arg(
        long,
        allow_hyphen_values = true,
        help_heading = "Dimensional frequencies (SI units)"
    )]
    youngs_modulus: Option<String>,
    /// Density ρ in kg/m³.
    #[arg(
        long,
        allow_hyphen_values = true,
        help_heading = "Dimensional frequencies (SI units)"
    )]
    density: Option<String>,
    /// Base section area A0 in m² (with --second-moment).
    #[arg(
        long,
        allow_hyphen_values = true,
        help_heading = "Dimensional frequencies (SI units)"
    )]
    area: Option<String>,
    /// Base section second moment of area I0 in m⁴ (with --area).
    #[arg(
        long,
        allow_hyphen_values = true,
        help_heading = "Dimensional frequencies (SI units)"
    )]
    second_moment: Option<String>,
    /// Base diameter in m of a solid circular section.
    #[arg(
        long,
        allow_hyphen_values = true,
        help_heading = "Dimensional frequencies (SI units)"
    )]
    diameter: Option<String>,
    /// Base side in m of a square section.
    #[arg(
        long,
        allow_hyphen_values = true,
        help_heading = "Dimensional frequencies (SI units)"
    )]
    side: Option<String>,
}

impl DimensionalArgs {
    /// `None` when no dimensional flag was given.
    pub(super) fn parse(&self) -> Result<Option<PhysicalBeam>> {
        let value = |text: &Option<String>, p: Parameter| text.as_deref().map(|t| parse_rational(t, p)).transpose();
        let parts = PhysicalBeamParts {
            length: value(&self.length, Parameter::Length)?,
            youngs_modulus: value(&self.youngs_modulus, Parameter::YoungsModulus)?,
            density: value(&self.density, Parameter::Density)?,
            area: value(&self.area, Parameter::Area)?,
            second_moment: value(&self.second_moment, Parameter::SecondMoment)?,
            diameter: value(&self.diameter, Parameter::Diameter)?,
            side: value(&self.side, Parameter::Side)?,
        };
        Ok(parts.build()?)
    }
}
