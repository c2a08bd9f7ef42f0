//! The quantities are declared once: in the descriptor table of
//! `kinematics-spec` and in the engine's derivation, which says how each is
//! derived. Every other source file of the crates and of the Python package
//! reads the table (the runtime trait and the run-time `Sequence` dispatch
//! are expanded from it, the binding and the package build their tables and
//! methods from it), so none of them names 12 or more of the 15 quantities;
//! a file that did would be a hand-copied list that a new quantity could
//! miss. The package's `.pyi` stubs do list them, and its test suite checks
//! them against the table.

use kinematics::spec::Quantity;
use std::path::{Path, PathBuf};

/// The Rust sources of the published crates and the Python package's
/// sources (Rust and Python), without their test modules.
fn sources(root: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut dirs: Vec<PathBuf> = [
        "kinematics-spec/src",
        "kinematics-gen/src",
        "kinematics-macros/src",
        "kinematics/src",
        "kinematics-py/src",
        "kinematics-py/python",
    ]
    .iter()
    .map(|c| root.join(c))
    .collect();
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "rs" || e == "py") {
                out.push(path);
            }
        }
    }
    out.sort();
    out
}

/// Whether `text` holds `word` as a whole identifier.
fn names(text: &str, word: &str) -> bool {
    text.match_indices(word).any(|(i, _)| {
        let before = text[..i].chars().next_back();
        let after = text[i + word.len()..].chars().next();
        let ident = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_');
        !ident(before) && !ident(after)
    })
}

#[test]
fn only_the_descriptor_and_the_derivation_list_the_quantities() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let camel = |name: &str| -> String {
        name.split('_')
            .map(|w| w[..1].to_uppercase() + &w[1..])
            .collect()
    };
    let mut listing = Vec::new();
    for path in sources(root) {
        let text = std::fs::read_to_string(&path).unwrap();
        let code = text.split("#[cfg(test)]\nmod tests").next().unwrap();
        let named = Quantity::ALL
            .iter()
            .filter(|q| names(code, q.name()) || names(code, &camel(q.name())))
            .count();
        if named >= 12 {
            let rel = path
                .strip_prefix(root)
                .unwrap()
                .to_string_lossy()
                .replace('\\', "/");
            listing.push((rel, named));
        }
    }
    let files: Vec<&str> = listing.iter().map(|(f, _)| f.as_str()).collect();
    assert_eq!(
        files,
        [
            "kinematics-gen/src/derivation.rs",
            "kinematics-spec/src/quantity.rs"
        ],
        "files naming 12 or more of the quantities: {listing:?}"
    );
}
