//! The module sources of a crate, for the tests that assert its layering
//! (`engine_modules.rs`, `runtime_modules.rs`).

use std::collections::BTreeMap;
use std::path::Path;

/// Module path (`emit::text`, `crate` for the root) -> source without
/// comments and test modules, for the crate whose `src` is `src`.
pub fn sources(src: &Path) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    let mut dirs = vec![src.to_path_buf()];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
                continue;
            }
            let rel = path.strip_prefix(src).unwrap().with_extension("");
            let parts: Vec<String> = rel
                .iter()
                .map(|p| p.to_string_lossy().into_owned())
                .filter(|p| p != "mod")
                .collect();
            let name = match parts.join("::").as_str() {
                "lib" => "crate".to_owned(),
                "main" => continue,
                other => other.to_owned(),
            };
            let text = std::fs::read_to_string(&path).unwrap();
            let text = text.split("#[cfg(test)]\nmod tests").next().unwrap();
            let code: Vec<&str> = text
                .lines()
                .filter(|l| !l.trim_start().starts_with("//"))
                .collect();
            out.insert(name, code.join("\n"));
        }
    }
    out
}
