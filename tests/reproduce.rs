//! `amdm reproduce`: the committed tables under docs/reproduce/ are what the
//! command prints now, and every table and figure is written (SVG and PNG),
//! with nothing half-written left behind; an earlier set is replaced whole.

mod common;
use common::cli::{amdm, scratch};
use std::path::Path;

const DOCS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/reproduce");

#[test]
fn reproduce_writes_every_table_and_figure_and_matches_the_committed_docs() {
    let scratch_dir = scratch("reproduce");
    let dir = scratch_dir.path();
    // an earlier set (its manifest lists its files) is replaced as a whole
    std::fs::write(dir.join("table1.md"), "an earlier set").unwrap();
    std::fs::write(dir.join("figure9.svg"), "a file the new set does not have").unwrap();
    std::fs::write(
        dir.join("amdm-manifest.txt"),
        "# an earlier set\ntable1.md\nfigure9.svg\n",
    )
    .unwrap();
    let (code, _, err) = amdm(&["reproduce", "--output", dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");

    let tables = ["table1", "table2", "table3", "table4", "figure6"];
    for t in tables {
        for ext in ["md", "csv"] {
            let name = format!("{t}.{ext}");
            let now = std::fs::read_to_string(dir.join(&name)).unwrap();
            let committed = std::fs::read_to_string(Path::new(DOCS).join(&name))
                .unwrap_or_else(|e| panic!("docs/reproduce/{name}: {e}"));
            assert_eq!(
                now, committed,
                "docs/reproduce/{name} is stale: run `amdm reproduce --output docs/reproduce`"
            );
        }
    }
    let index = std::fs::read_to_string(dir.join("index.md")).unwrap();
    assert_eq!(
        index,
        std::fs::read_to_string(Path::new(DOCS).join("index.md")).unwrap()
    );
    assert!(index.contains("Where amdm and the paper differ"));
    // the committed copy carries the manifest, so that `amdm reproduce
    // --output docs/reproduce` may replace it
    assert_eq!(
        std::fs::read_to_string(dir.join("amdm-manifest.txt")).unwrap(),
        std::fs::read_to_string(Path::new(DOCS).join("amdm-manifest.txt")).unwrap(),
        "docs/reproduce/amdm-manifest.txt is stale"
    );

    for f in ["figure3", "figure4", "figure5", "figure6", "table4_curves"] {
        let svg = std::fs::read_to_string(dir.join(format!("{f}.svg"))).unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"), "{f}.svg");
        let png = std::fs::read(dir.join(format!("{f}.png"))).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{f}.png");
    }

    // Table 1 against the closed form cos x cosh x = 1 (docs/paper-errata.md §7's exception)
    let t1 = std::fs::read_to_string(dir.join("table1.csv")).unwrap();
    assert!(t1.contains(",120.90339,"), "{t1}");

    // no temporary file is left, nothing of the earlier set survives, and no
    // staging directory is left beside the output
    for e in std::fs::read_dir(dir).unwrap() {
        let name = e.unwrap().file_name().to_string_lossy().into_owned();
        assert!(!name.starts_with('.'), "left over: {name}");
    }
    assert!(!dir.join("figure9.svg").exists());
    let stem = dir.file_name().unwrap().to_string_lossy().into_owned();
    for e in std::fs::read_dir(dir.parent().unwrap()).unwrap() {
        let name = e.unwrap().file_name().to_string_lossy().into_owned();
        assert!(
            !name.starts_with(&format!(".{stem}.")),
            "left beside the output: {name}"
        );
    }
}

#[test]
fn reproduce_refuses_a_directory_holding_other_files_and_leaves_it_as_it_was() {
    let scratch_dir = scratch("reproduce-foreign");
    let dir = scratch_dir.path();
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    std::fs::write(dir.join("table1.md"), "an earlier set").unwrap();
    let (code, _, err) = amdm(&["reproduce", "--output", dir.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("notes.txt") && err.lines().count() == 1, "{err}");
    assert_eq!(std::fs::read_to_string(dir.join("notes.txt")).unwrap(), "mine");
    assert_eq!(
        std::fs::read_to_string(dir.join("table1.md")).unwrap(),
        "an earlier set"
    );
    assert_eq!(std::fs::read_dir(dir).unwrap().count(), 2);
}
