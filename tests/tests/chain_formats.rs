//! `kinematics-gen --chain … --format python` and `--format c`, run: the
//! printed module and header, executed by `python3` and compiled by `cc`
//! (strict C99), give the `chain!` type's numbers at random configurations.
//! A missing tool skips its check with a message, or fails the run when
//! `KINEMATICS_REQUIRE_TOOLS` is set (as `.ci/run` sets it).

use kinematics::nalgebra::SVector;
use kinematics_tests::Rng;
use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};

const PUMA: &str = "MDH(theta=q1) MDH(alpha=-90°, theta=q2) MDH(a=a2, theta=q3, d=d3) \
                    MDH(alpha=-90°, a=a3, theta=q4, d=d4) MDH(alpha=90°, theta=q5) \
                    MDH(alpha=-90°, theta=q6)";
kinematics::chain!(pub Puma560 = "MDH(theta=q1) MDH(alpha=-90°, theta=q2) MDH(a=a2, theta=q3, d=d3) \
                    MDH(alpha=-90°, a=a3, theta=q4, d=d4) MDH(alpha=90°, theta=q5) \
                    MDH(alpha=-90°, theta=q6)");
const ARM: Puma560 = Puma560 {
    a2: 0.4318,
    d3: 0.15005,
    a3: 0.0203,
    d4: 0.4318,
};

fn print(format: &str) -> String {
    let mut out = Vec::new();
    let mut err = Vec::new();
    let code = kinematics_gen::cli::run(
        ["kinematics-gen", "--chain", PUMA, "--format", format],
        &mut out,
        &mut err,
    );
    assert_eq!(code, 0, "{}", String::from_utf8_lossy(&err));
    String::from_utf8(out).unwrap()
}

fn have(tool: &str, unchecked: &str) -> bool {
    let runs = Command::new(tool)
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !runs {
        assert!(
            std::env::var_os("KINEMATICS_REQUIRE_TOOLS").is_none(),
            "`{tool}` does not run here and KINEMATICS_REQUIRE_TOOLS is set: {unchecked} would go unchecked"
        );
        let _ = writeln!(
            std::io::stderr(),
            "skipped: `{tool}` does not run here, so {unchecked} was not checked"
        );
    }
    runs
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Random configurations and rates, one line of 12 numbers each.
fn points() -> Vec<([f64; 6], [f64; 6])> {
    let mut rng = Rng(61);
    (0..20)
        .map(|_| {
            (
                std::array::from_fn(|_| rng.uniform(-3.0, 3.0)),
                std::array::from_fn(|_| rng.uniform(-2.0, 2.0)),
            )
        })
        .collect()
}

/// The Rust type's pose (row-major 4×4), J̇ (row-major 6×6) and velocity.
fn expected(q: &[f64; 6], qd: &[f64; 6]) -> Vec<f64> {
    let (qv, qdv) = (SVector::from(*q), SVector::from(*qd));
    let pose = ARM.tool_to_base_matrix(&qv);
    let mut v: Vec<f64> = (0..16).map(|k| pose[(k / 4, k % 4)]).collect();
    let jd = ARM.jacobian_base_dot(&qv, &qdv);
    v.extend((0..36).map(|k| jd[(k / 6, k % 6)]));
    v.extend(ARM.tool_velocity(&qv, &qdv).to_vector().iter());
    v
}

fn compare(output: &str) {
    let lines: Vec<&str> = output.lines().collect();
    let points = points();
    assert_eq!(lines.len(), points.len());
    for (line, (q, qd)) in lines.iter().zip(&points) {
        let got: Vec<f64> = line
            .split_whitespace()
            .map(|x| x.parse().unwrap())
            .collect();
        let want = expected(q, qd);
        assert_eq!(got.len(), want.len());
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).abs() < 1e-12, "{g} against {w}");
        }
    }
}

#[test]
fn python_module_runs_and_matches_rust() {
    if !have("python3", "the Python printer of chains") {
        return;
    }
    let dir = scratch("chain-python");
    std::fs::write(dir.join("puma.py"), print("python")).unwrap();
    let mut script = String::from("import sys\nsys.path.insert(0, sys.argv[1])\nimport puma\n");
    script.push_str("d = dict(a2=0.4318, d3=0.15005, a3=0.0203, d4=0.4318)\n");
    for (q, qd) in points() {
        script.push_str(&format!(
            "q = {q:?}\nqd = {qd:?}\nv = puma.tool_to_base(q, **d) + puma.jacobian_base_dot(q, qd, **d) + puma.tool_velocity(q, qd, **d)\nprint(' '.join(repr(x) for x in v))\n"
        ));
    }
    std::fs::write(dir.join("check.py"), script).unwrap();
    let out = Command::new("python3")
        .arg(dir.join("check.py"))
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    compare(&String::from_utf8(out.stdout).unwrap());
}

#[test]
fn c_header_compiles_strictly_and_matches_rust() {
    if !have("cc", "the C printer of chains") {
        return;
    }
    let dir = scratch("chain-c");
    std::fs::write(dir.join("puma.h"), print("c")).unwrap();
    let mut main = String::from(
        "#include <stdio.h>\n#include \"puma.h\"\nint main(void) {\n    double p[16], jd[36], v[6];\n",
    );
    for (q, qd) in points() {
        let list = |x: &[f64; 6]| {
            x.iter()
                .map(|v| format!("{v:?}"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        main.push_str(&format!(
            "    {{ const double q[6] = {{{}}}, qd[6] = {{{}}};\n      chain_tool_to_base(q, 0.4318, 0.15005, 0.0203, 0.4318, p);\n      chain_jacobian_base_dot(q, qd, 0.4318, 0.15005, 0.0203, 0.4318, jd);\n      chain_tool_velocity(q, qd, 0.4318, 0.15005, 0.0203, 0.4318, v);\n      for (int i = 0; i < 16; i++) printf(\"%.17g \", p[i]);\n      for (int i = 0; i < 36; i++) printf(\"%.17g \", jd[i]);\n      for (int i = 0; i < 6; i++) printf(\"%.17g \", v[i]);\n      printf(\"\\n\"); }}\n",
            list(&q),
            list(&qd)
        ));
    }
    main.push_str("    return 0;\n}\n");
    std::fs::write(dir.join("main.c"), main).unwrap();
    let exe = dir.join("main");
    let status = Command::new("cc")
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-o"])
        .arg(&exe)
        .arg(dir.join("main.c"))
        .arg("-lm")
        .status()
        .unwrap();
    assert!(status.success(), "cc rejected the header");
    let out = Command::new(&exe).output().unwrap();
    assert!(out.status.success());
    compare(&String::from_utf8(out.stdout).unwrap());
}

#[test]
fn the_cli_points_at_the_token_and_prints_every_format() {
    let run = |args: &[&str]| {
        let (mut out, mut err) = (Vec::new(), Vec::new());
        let code = kinematics_gen::cli::run(
            std::iter::once("kinematics-gen").chain(args.iter().copied()),
            &mut out,
            &mut err,
        );
        (
            code,
            String::from_utf8(out).unwrap(),
            String::from_utf8(err).unwrap(),
        )
    };
    let (code, _, err) = run(&["--chain", "Rz(q1) Tx(0.5°)"]);
    assert_eq!(code, 2);
    assert_eq!(
        err,
        "error: a unit of angle on a length: `°`, `deg` and `rad` belong in rotations\n  Rz(q1) Tx(0.5°)\n               ^\n"
    );
    // Found by the `cli` fuzz target: a chain that ends too soon was marked one
    // column past its end; like a spec, it is underlined whole.
    let (code, _, err) = run(&["--chain", "DH(d"]);
    assert_eq!(code, 2);
    assert!(err.ends_with("\n  DH(d\n  ^^^^\n"), "{err}");
    for format in ["latex", "markdown", "json", "rust"] {
        let (code, out, err) = run(&["--chain", "Rz(q1) Tx(1)", "--format", format]);
        assert_eq!(code, 0, "{format}: {err}");
        assert!(!out.is_empty(), "{format}");
    }
    let (code, _, err) = run(&["--chain", "Rz(q1)", "--all"]);
    assert_eq!(code, 2);
    assert!(err.contains("cannot be used with"), "{err}");
    let (code, out, _) = run(&["--chain", "Rz(q1) Tx(1)"]);
    assert_eq!(code, 0);
    assert!(out.contains("  px = C1\n"), "{out}");
}
