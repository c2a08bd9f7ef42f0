//! The kernels of the build this test runs in (unoptimised, with debug
//! assertions, under `cargo test`) give the bits of a release build's: the
//! crate's binary is built with the `kernel-bits` profile (release's
//! settings) into `target/kernel-bits` and prints its table, which must equal
//! this process's line for line.

use std::path::Path;
use std::process::Command;

#[test]
fn an_unoptimised_build_gives_the_release_bits() {
    let here = kernel_bits::table(kernel_bits::POINTS);
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let run = Command::new(cargo)
        .args([
            "run",
            "--quiet",
            "--profile",
            "kernel-bits",
            "--package",
            "kernel-bits",
        ])
        .arg("--manifest-path")
        .arg(root.join("Cargo.toml"))
        .env("CARGO_TARGET_DIR", root.join("target/kernel-bits"))
        .output()
        .expect("cargo runs");
    assert!(
        run.status.success(),
        "the release build failed:\n{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let release = String::from_utf8(run.stdout).expect("the table is text");
    let differ: Vec<String> = here
        .lines()
        .zip(release.lines())
        .filter(|(a, b)| a != b)
        .map(|(a, b)| format!("  this build: {a}\n  release:    {b}"))
        .collect();
    assert!(
        differ.is_empty(),
        "kernels whose bits differ:\n{}",
        differ.join("\n")
    );
    assert_eq!(
        here.lines().count(),
        release.lines().count(),
        "the same kernels"
    );
    assert!(
        here.lines().count() > 600,
        "every kernel of the 24 sequences and the arm"
    );
}
