//! The paper's printed numbers: `data/paper_tables.csv`, embedded at build
//! time (provenance and column meanings in `data/README.md`).

/// The CSV text of `data/paper_tables.csv`.
pub const PAPER_TABLES: &str = include_str!("../../data/paper_tables.csv");

/// One number printed in the paper's Tables 1–4.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PaperRow {
    /// The paper's table number, 1–4.
    pub table: u32,
    /// Diameter ratio α = b1/b0 as printed (an exact decimal; Tables 3–4 head
    /// this column "β", docs/paper-errata.md §4).
    pub alpha: String,
    /// β = 1 − α, the taper parameter of Eq. (17), as an exact decimal.
    pub beta: String,
    /// Dimensionless thrust λ2 (0 in Tables 1–3).
    pub lambda2: String,
    /// Mode number, from 1.
    pub mode: usize,
    /// `paper` for the paper's own ("Current") value, `reference` for the
    /// published reference it quotes.
    pub source: String,
    /// Ω = √λ1 exactly as printed, trailing zeros kept.
    pub value: String,
    /// Empty, or why the printed value should not be trusted as printed.
    pub note: String,
}

/// Every row of `data/paper_tables.csv`, in file order.
///
/// ```
/// let rows = amdm::reproduce::paper::rows();
/// assert_eq!(rows.len(), 89);
/// let r = amdm::reproduce::paper::find(&rows, 1, "1", "0", 3, "reference").unwrap();
/// assert_eq!(r.value, "120.9030");
/// ```
pub fn rows() -> Vec<PaperRow> {
    PAPER_TABLES
        .lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            // the embedded file is fixed at build time and checked by the
            // tests, so a malformed row is a build defect, not user input
            let f: Vec<&str> = l.split(',').collect();
            PaperRow {
                table: f[0].parse().expect("table number"),
                alpha: f[1].to_string(),
                beta: f[2].to_string(),
                lambda2: f[3].to_string(),
                mode: f[4].parse().expect("mode number"),
                source: f[5].to_string(),
                value: f[6].to_string(),
                note: f.get(7).unwrap_or(&"").to_string(),
            }
        })
        .collect()
}

/// The row of `table` with the printed α, λ2, mode and source, if the paper
/// prints one.
pub fn find<'a>(
    rows: &'a [PaperRow],
    table: u32,
    alpha: &str,
    lambda2: &str,
    mode: usize,
    source: &str,
) -> Option<&'a PaperRow> {
    rows.iter()
        .find(|r| r.table == table && r.alpha == alpha && r.lambda2 == lambda2 && r.mode == mode && r.source == source)
}
