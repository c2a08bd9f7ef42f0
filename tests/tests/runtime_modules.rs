//! The runtime crate's modules are layered as the engine's are: each module
//! imports only modules below it in [`LAYERS`], so the picture of
//! `kinematics/src` has no arrow running back up and no cycle. A name
//! imported through the crate root (`crate::Sequence`) counts as an import of
//! the module that defines it, which the root's `pub use` lines say.
//! References in comments, doc comments and test modules do not count.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The modules, lowest first: the errors and the `sin_cos` kernel at the
/// bottom, the run-time `Sequence` as a value below the trait and the
/// generated types, the chains' trait on the rotation sequences' (its analytic
/// Jacobian runs through their rate maps), the dispatch and the propagators
/// on top, and the prelude, which names items of all of them, last.
const LAYERS: [&str; 21] = [
    "error",
    "sin_cos::scalar",
    "sin_cos",
    "interpreter",
    "batch::x86",
    "batch::avx2",
    "batch",
    "euler",
    "orientation",
    "quaternion",
    "motion",
    "sequence",
    "continuous",
    "rotation_sequence",
    "chain",
    "sequences",
    "dynamic",
    "dynamic_chain",
    "propagate::adaptive",
    "propagate",
    "prelude",
];

/// The runtime crate's module sources.
fn modules() -> BTreeMap<String, String> {
    kinematics_tests::modules::sources(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../kinematics/src"),
    )
}

/// The first segment of each path after `crate::` (a braced group gives one
/// per item).
fn heads(text: &str) -> Vec<String> {
    let ident = |c: char| c.is_alphanumeric() || c == '_';
    let mut out = Vec::new();
    for (i, _) in text.match_indices("crate::") {
        if text[..i].ends_with(ident) {
            continue;
        }
        let rest = &text[i + "crate::".len()..];
        let items: Vec<&str> = match rest.strip_prefix('{') {
            Some(group) => group[..group.find('}').unwrap()].split(',').collect(),
            None => vec![rest],
        };
        for item in items {
            let item = item.trim();
            let head = &item[..item.find(|c| !ident(c)).unwrap_or(item.len())];
            if !head.is_empty() {
                out.push(head.to_owned());
            }
        }
    }
    out
}

/// The root's re-exports: name -> the module it comes from (`None` for other
/// crates: `nalgebra`, `kinematics_spec`).
fn reexports(root: &str) -> BTreeMap<String, Option<String>> {
    let mut out = BTreeMap::new();
    for stmt in root.split(';') {
        let Some(at) = stmt.find("pub use ") else {
            continue;
        };
        let rest = stmt[at + "pub use ".len()..].trim();
        let (module, names): (&str, Vec<&str>) = match rest.split_once("::{") {
            Some((m, names)) => (m, names.trim().trim_end_matches('}').split(',').collect()),
            None => match rest.rsplit_once("::") {
                Some((m, name)) => (m, vec![name]),
                None => (rest, vec![rest]),
            },
        };
        let module = module.trim();
        let local = module.strip_prefix("crate::").unwrap_or(module);
        for name in names.into_iter().map(str::trim).filter(|n| !n.is_empty()) {
            let name = name.split(" as ").last().unwrap().trim().to_owned();
            let from = LAYERS.contains(&local).then(|| local.to_owned());
            out.insert(name, from);
        }
    }
    out
}

#[test]
fn every_module_imports_only_modules_below_it() {
    let modules = modules();
    let root = &modules["crate"];
    let exports = reexports(root);
    let rank = |m: &str| LAYERS.iter().position(|l| *l == m);
    for m in modules.keys().filter(|m| *m != "crate") {
        assert!(rank(m).is_some(), "{m} is not in LAYERS: place it");
    }
    let mut edges: BTreeMap<&str, BTreeSet<String>> = BTreeMap::new();
    for (m, code) in &modules {
        if m == "crate" {
            continue;
        }
        for head in heads(code) {
            let target = if rank(&head).is_some() || head == "batch" || head == "propagate" {
                Some(head.clone())
            } else {
                exports
                    .get(&head)
                    .unwrap_or_else(|| {
                        panic!("{m}: crate::{head} is neither a module nor a re-export")
                    })
                    .clone()
            };
            if let Some(t) = target.filter(|t| t != m && !t.starts_with(&format!("{m}::"))) {
                edges.entry(m).or_default().insert(t);
            }
        }
    }
    for (m, targets) in &edges {
        for t in targets {
            assert!(
                rank(t) < rank(m),
                "{m} imports {t}, which is not below it in LAYERS"
            );
        }
    }
    // The picture this asserts, for the record: the sequence value sits
    // below the trait, the errors and the propagators name it there, and no
    // module reaches up to the dispatch.
    assert!(edges["rotation_sequence"].contains("sequence"));
    assert!(edges["propagate"].contains("sequence"));
    assert!(edges["dynamic"].contains("rotation_sequence"));
    assert!(edges.values().all(|targets| !targets.contains("dynamic")));
}

#[test]
fn the_reexports_resolve() {
    let modules = modules();
    let exports = reexports(&modules["crate"]);
    assert_eq!(exports["Sequence"].as_deref(), Some("sequence"));
    assert_eq!(exports["Singularity"].as_deref(), Some("error"));
    assert_eq!(
        exports["RotationSequence"].as_deref(),
        Some("rotation_sequence")
    );
    assert_eq!(exports["Frame"], None);
    assert_eq!(
        heads("use crate::{a::b, c};\nlet x = crate::d::e;"),
        ["a", "c", "d"]
    );
}
