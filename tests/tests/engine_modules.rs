//! The engine's modules import one another without a cycle, and none imports
//! the crate root (which only re-exports): each stage depends only on the
//! stages before it. References in comments and test modules do not count.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The engine's module sources.
fn modules() -> BTreeMap<String, String> {
    kinematics_tests::modules::sources(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../kinematics-gen/src"),
    )
}

/// The paths following each occurrence of `prefix` (`crate::`, `super::`),
/// a braced group counting as one path per item.
fn paths(text: &str, prefix: &str) -> Vec<Vec<String>> {
    let ident = |c: char| c.is_alphanumeric() || c == '_' || c == ':';
    let mut out = Vec::new();
    for (i, _) in text.match_indices(prefix) {
        if text[..i].ends_with(|c: char| c.is_alphanumeric() || c == '_') {
            continue;
        }
        let rest = &text[i + prefix.len()..];
        let items: Vec<&str> = if let Some(group) = rest.strip_prefix('{') {
            group[..group.find('}').unwrap()].split(',').collect()
        } else {
            vec![&rest[..rest.find(|c| !ident(c)).unwrap_or(rest.len())]]
        };
        for item in items {
            let segs: Vec<String> = item
                .trim()
                .split("::")
                .filter(|s| !s.is_empty())
                .map(str::to_owned)
                .collect();
            if !segs.is_empty() {
                out.push(segs);
            }
        }
    }
    out
}

fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let modules = modules();
    let resolve = |segs: &[String]| -> Option<String> {
        (1..=segs.len())
            .rev()
            .map(|n| segs[..n].join("::"))
            .find(|m| modules.contains_key(m))
    };
    let mut graph = BTreeMap::new();
    for (m, text) in &modules {
        let parent: Vec<String> = m.split("::").map(str::to_owned).collect();
        let parent = &parent[..parent.len() - 1];
        let mut edges = BTreeSet::new();
        for segs in paths(text, "crate::") {
            // A name that is no module is one of the root's re-exports.
            let target = resolve(&segs).unwrap_or_else(|| "crate".to_owned());
            edges.insert(target);
        }
        for segs in paths(text, "super::") {
            let full: Vec<String> = parent.iter().cloned().chain(segs).collect();
            edges.extend(resolve(&full));
        }
        edges.retain(|t| t != m && !t.starts_with(&format!("{m}::")));
        if m == "crate" {
            edges.clear();
        }
        graph.insert(m.clone(), edges);
    }
    graph
}

#[test]
fn no_module_imports_a_module_that_imports_it() {
    let graph = graph();
    for (m, edges) in &graph {
        assert!(!edges.contains("crate"), "{m} imports the crate root");
    }
    // Depth-first search: a grey node met again closes a cycle.
    fn visit<'a>(
        m: &'a str,
        graph: &'a BTreeMap<String, BTreeSet<String>>,
        state: &mut BTreeMap<&'a str, bool>,
        stack: &mut Vec<&'a str>,
    ) {
        state.insert(m, false);
        stack.push(m);
        for t in &graph[m] {
            match state.get(t.as_str()) {
                Some(false) => panic!("import cycle: {} -> {t}", stack.join(" -> ")),
                Some(true) => {}
                None => visit(t, graph, state, stack),
            }
        }
        stack.pop();
        state.insert(m, true);
    }
    let mut state = BTreeMap::new();
    for m in graph.keys() {
        if !state.contains_key(m.as_str()) {
            visit(m, &graph, &mut state, &mut Vec::new());
        }
    }
    // The check sees the edges that matter.
    assert!(graph["derivation"].contains("model"));
    assert!(graph["emit::text"].contains("emit::layout"));
    assert!(graph["emit::rust"].contains("emit::program"));
}
