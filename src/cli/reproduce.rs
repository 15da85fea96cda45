//! `amdm reproduce [--output DIR]`: every table and figure of Adair et al.
//! (2020) regenerated beside amdm's values ([`amdm::reproduce`]).

use super::error::Result;
use amdm::report::files::replace_directory;
use amdm::reproduce::reproduce;
use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub(super) struct ReproduceArgs {
    /// Directory for the tables (Markdown, CSV), figures (SVG, PNG) and
    /// index.md; it is replaced as a whole when the new set is complete, and
    /// only if it is new, empty or holds nothing but a set amdm wrote (the
    /// names its amdm-manifest.txt lists).
    #[arg(long, default_value = "reproduce")]
    output: PathBuf,
}

pub(super) fn run(a: &ReproduceArgs) -> Result<()> {
    let output = |e: amdm::error::AmdmError| super::error::for_flag(e, "--output");
    let staging = replace_directory(&a.output).map_err(output)?;
    let set = reproduce()?;
    set.write_into(staging.path()).map_err(output)?;
    staging.commit().map_err(output)?;
    outln!(
        "amdm reproduce: wrote the paper's tables, figures and index.md to {}",
        amdm::vehicle::printable(&a.output.display().to_string())
    );
    for t in &set.tables {
        outln!("  {}.md, {}.csv: {}", t.file, t.file, t.title);
    }
    outln!("  figure3, figure4, figure5, figure6, table4_curves: .svg and .png");
    Ok(())
}
