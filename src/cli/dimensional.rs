//! The optional dimensional flags shared by `solve` and `mode`.

use super::error::Result;
use amdm::units::{PhysicalBeam, from_flags};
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
        Ok(from_flags(
            self.length.as_deref(),
            self.youngs_modulus.as_deref(),
            self.density.as_deref(),
            self.area.as_deref(),
            self.second_moment.as_deref(),
            self.diameter.as_deref(),
            self.side.as_deref(),
        )?)
    }
}
