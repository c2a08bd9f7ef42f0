//! Every output format of `kinematics-gen`, checked by running or rendering
//! what it prints, for all 24 sequences: the C header compiled with
//! `cc -std=c99 -Wall -Wextra -Werror` and the Python module run with
//! `python3`, both compared with the exact formulas at random points; the
//! LaTeX and Markdown math rendered by KaTeX; the JSON parsed back; the SVG
//! figure parsed and its geometry checked. Body 3-2-1 is snapshotted in every
//! format.
//!
//! `cc`, `python3` and `node`/`npm` are the only tools outside the Rust
//! toolchain the tests run. Where one is missing, the test that needs it says
//! so on standard error and what it did not check, then passes;
//! `KINEMATICS_REQUIRE_TOOLS=1` (which `.ci/run` sets) makes that a failure.

use kinematics_gen::emit::{c, figure, json, latex, markdown, python, rust, text};
use kinematics_gen::{Kinematics, Poly, Quantity, Spec, Var};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

fn all() -> Vec<Kinematics> {
    Spec::all().map(|s| kinematics_gen::derive(&s)).collect()
}

fn body_321() -> Kinematics {
    kinematics_gen::derive(&"3-2-1 body".parse::<Spec>().unwrap())
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Deterministic points away from every singularity: θ2 in [0.3, 1.2].
fn points() -> Vec<[f64; 15]> {
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..20)
        .map(|_| {
            let mut p = [0.0; 15];
            for (i, x) in p.iter_mut().enumerate() {
                *x = if i == 1 {
                    0.3 + 0.9 * next()
                } else {
                    6.0 * next() - 3.0
                };
            }
            p
        })
        .collect()
}

/// The value of a symbol at a point (angles, rates, accels, omega,
/// omega_dot; ω and ω̇ are read in whichever frame the quantity takes them).
fn value(v: Var, p: &[f64; 15]) -> f64 {
    let k = v.index().get();
    match v {
        Var::Sin(_) => p[k].sin(),
        Var::Cos(_) => p[k].cos(),
        Var::HalfSin(_) => (p[k] / 2.0).sin(),
        Var::HalfCos(_) => (p[k] / 2.0).cos(),
        Var::Rate(_) => p[3 + k],
        Var::Accel(_) => p[6 + k],
        Var::Omega(..) => p[9 + k],
        Var::OmegaDot(..) => p[12 + k],
    }
}

/// The exact formulas of a quantity evaluated at a point, row-major: what
/// the emitted code must compute (the formulas themselves are checked against
/// independent numerics in the workspace's `tests` crate).
fn exact(k: &Kinematics, q: Quantity, p: &[f64; 15]) -> Vec<f64> {
    k.outputs(q)
        .iter()
        .map(|poly| poly.eval(|v| value(v, p)))
        .collect()
}

/// The call's arguments, each input array as `name(offset)` of its place
/// in a point: angles at 0, rates 3, accels 6, omega 9, omega_dot 12.
fn arguments(q: Quantity, name: impl Fn(usize) -> String) -> String {
    let offset = |input: &str| match input {
        "angles" => 0,
        "rates" => 3,
        "accels" => 6,
        "omega" => 9,
        "omega_dot" => 12,
        other => unreachable!("no quantity reads {other}"),
    };
    let args: Vec<String> = q.inputs().iter().map(|n| name(offset(n.name()))).collect();
    args.join(", ")
}

/// Compares lines of numbers printed by a foreign program with the formulas,
/// in the order sequence × quantity × point.
fn compare(output: &str, ks: &[Kinematics]) -> usize {
    let mut lines = output.lines();
    let mut checked = 0;
    for k in ks {
        let s = k.sequence;
        for q in Quantity::ALL {
            for p in points() {
                let line = lines
                    .next()
                    .unwrap_or_else(|| panic!("output ends before {s} {}", q.name()));
                let got: Vec<f64> = line
                    .split_whitespace()
                    .map(|x| x.parse().unwrap())
                    .collect();
                let expected = exact(k, q, &p);
                assert_eq!(got.len(), expected.len(), "{s} {}", q.name());
                for (g, e) in got.iter().zip(&expected) {
                    assert!(
                        (g - e).abs() <= 1e-13 * (1.0 + e.abs()),
                        "{s} {} at {p:?}: {g} vs {e}",
                        q.name()
                    );
                }
                checked += 1;
            }
        }
    }
    assert!(lines.next().is_none(), "extra output");
    checked
}

/// Runs `cmd` with `stdin` as its input and returns what it did.
fn output(cmd: &mut Command, stdin: &str) -> std::process::Output {
    let mut child = cmd
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    child
        .stdin
        .take()
        .unwrap()
        .write_all(stdin.as_bytes())
        .unwrap();
    child.wait_with_output().unwrap()
}

/// Runs `cmd`, which must succeed, and returns its standard output.
fn run(cmd: &mut Command, stdin: &str) -> String {
    let out = output(cmd, stdin);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{cmd:?} failed:\n{stderr}");
    String::from_utf8(out.stdout).unwrap()
}

/// Whether `tool` runs here. When it does not, the caller skips what needs
/// it: this says which tool is missing and what goes unchecked, or fails
/// when `KINEMATICS_REQUIRE_TOOLS` is set.
fn have(tool: &str, unchecked: &str) -> bool {
    let runs = Command::new(tool)
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if runs {
        return true;
    }
    assert!(
        std::env::var_os("KINEMATICS_REQUIRE_TOOLS").is_none(),
        "`{tool}` does not run here and KINEMATICS_REQUIRE_TOOLS is set: {unchecked} would go unchecked"
    );
    // Straight to standard error, past the test harness's capture, so that
    // the skip shows in a passing run.
    let _ = writeln!(
        std::io::stderr(),
        "skipped: `{tool}` does not run here, so {unchecked} was not checked \
         (KINEMATICS_REQUIRE_TOOLS=1 makes this a failure)"
    );
    false
}

/// Compiles `main` (with the headers beside it in `dir`) as strict C99.
fn compile_c(dir: &Path, main: &str) -> PathBuf {
    let exe = dir.join(main.trim_end_matches(".c"));
    let status = Command::new("cc")
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-o"])
        .arg(&exe)
        .arg(dir.join(main))
        .arg("-lm")
        .status()
        .expect("a C compiler `cc`");
    assert!(status.success(), "cc rejected {main}");
    exe
}

#[test]
fn c_header_compiles_strictly_and_matches_rust() {
    if !have(
        "cc",
        "the C header (compiled as strict C99, compared with the formulas)",
    ) {
        return;
    }
    let ks = all();
    let dir = scratch("c");
    std::fs::write(dir.join("kinematics.h"), c::header(&ks, &Quantity::ALL)).unwrap();
    let mut driver = String::from(
        "#include <stdio.h>\n#include \"kinematics.h\"\n\nstatic void show(const double *x, int n) {\n    \
         for (int i = 0; i < n; i++) printf(\"%.17g \", x[i]);\n    printf(\"\\n\");\n}\n\n\
         int main(void) {\n    int n;\n    if (scanf(\"%d\", &n) != 1) return 1;\n    double pts[64][15];\n    \
         for (int i = 0; i < n; i++) for (int j = 0; j < 15; j++) if (scanf(\"%lf\", &pts[i][j]) != 1) return 1;\n",
    );
    for k in &ks {
        for q in Quantity::ALL {
            let width = q.shape().size();
            let call = format!("{}_{}", c::prefix(k), q.name());
            let args = arguments(q, |offset| format!("p + {offset}"));
            let check = if q.is_fallible() { "if (" } else { "" };
            let close = if q.is_fallible() {
                " != 0) return 2"
            } else {
                ""
            };
            driver.push_str(&format!(
                "    for (int i = 0; i < n; i++) {{ const double *p = pts[i]; double out[27]; {check}{call}({args}, out){close}; show(out, {width}); }}\n"
            ));
        }
    }
    driver.push_str("    return 0;\n}\n");
    std::fs::write(dir.join("driver.c"), driver).unwrap();
    let exe = compile_c(&dir, "driver.c");
    let input = std::iter::once(points().len().to_string())
        .chain(
            points()
                .iter()
                .map(|p| p.map(|x| format!("{x:.17e}")).join(" ")),
        )
        .collect::<Vec<_>>()
        .join("\n");
    let checked = compare(&run(&mut Command::new(&exe), &input), &ks);
    assert_eq!(checked, 24 * 15 * 20);
}

#[test]
fn c_rate_maps_report_the_singularity() {
    if !have("cc", "the C rate map's singularity report") {
        return;
    }
    let k = body_321();
    let dir = scratch("c-singular");
    std::fs::write(
        dir.join("k.h"),
        c::header(std::slice::from_ref(&k), &[Quantity::RatesFromOmegaBody]),
    )
    .unwrap();
    std::fs::write(
        dir.join("main.c"),
        "#include <stdio.h>\n#include \"k.h\"\nint main(void) {\n    const double a[3] = {0.1, 1.5707963267948966, 0.2};\n    \
         const double w[3] = {1, 2, 3};\n    double out[3] = {7, 7, 7};\n    \
         printf(\"%d %g\\n\", body_321_rates_from_omega_body(a, w, out), out[0]);\n    return 0;\n}\n",
    )
    .unwrap();
    let exe = compile_c(&dir, "main.c");
    assert_eq!(run(&mut Command::new(&exe), "").trim(), "-1 7");
}

#[test]
fn python_module_runs_and_matches_rust() {
    if !have(
        "python3",
        "the Python module (run, compared with the formulas)",
    ) {
        return;
    }
    let ks = all();
    let dir = scratch("python");
    std::fs::write(
        dir.join("kinematics_generated.py"),
        python::module(&ks, &Quantity::ALL),
    )
    .unwrap();
    let mut script = String::from(
        "import sys\nsys.path.insert(0, sys.argv[1])\nimport kinematics_generated as k\n\
         pts = [list(map(float, l.split())) for l in sys.stdin if l.strip()]\n\
         def flat(x):\n    return [v for r in x for v in flat(r)] if isinstance(x, list) else [x]\n\
         def show(x):\n    print(' '.join(repr(v) for v in flat(x)))\n",
    );
    for kin in &ks {
        for q in Quantity::ALL {
            script.push_str(&format!(
                "for p in pts:\n    show(k.{}_{}({}))\n",
                c::prefix(kin),
                q.name(),
                arguments(q, |offset| format!("p[{offset}:{}]", offset + 3))
            ));
        }
    }
    script.push_str(
        "try:\n    k.body_321_rates_from_omega_body([0.1, 1.5707963267948966, 0.2], [1, 2, 3])\n    sys.exit(3)\n\
         except k.Singularity as e:\n    assert 'cos θ2 = 0' in str(e), e\n",
    );
    std::fs::write(dir.join("check.py"), script).unwrap();
    let input = points()
        .iter()
        .map(|p| p.map(|x| format!("{x:.17e}")).join(" "))
        .collect::<Vec<_>>()
        .join("\n");
    let out = run(
        Command::new("python3").arg(dir.join("check.py")).arg(&dir),
        &input,
    );
    assert_eq!(compare(&out, &ks), 24 * 15 * 20);
}

/// The KaTeX check's folder under the build directory, with KaTeX
/// installed by `npm ci` from the committed lock file (once per test run,
/// even when several tests ask at the same time), or `None` where `node` or
/// `npm` is missing, so that `unchecked` goes unchecked.
fn katex_dir(unchecked: &str) -> Option<&'static Path> {
    if !have("node", unchecked) || !have("npm", unchecked) {
        return None;
    }
    static INSTALLED: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    Some(INSTALLED.get_or_init(|| {
        let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/katex");
        let dir = scratch("katex");
        let lock = std::fs::read(source.join("package-lock.json")).unwrap();
        let fresh = std::fs::read(dir.join("package-lock.json")).is_ok_and(|l| l == lock)
            && dir.join("node_modules/katex").exists();
        for file in ["package.json", "package-lock.json", "render.js"] {
            std::fs::copy(source.join(file), dir.join(file)).unwrap();
        }
        if !fresh {
            let status = Command::new("npm")
                .args(["ci", "--no-audit", "--no-fund"])
                .current_dir(&dir)
                .status()
                .expect("npm runs");
            assert!(status.success(), "npm ci failed in {}", dir.display());
        }
        dir
    }))
}

fn katex(dir: &Path, display: &[String], inline: &[String]) -> String {
    let input = serde_json::json!({ "display": display, "inline": inline }).to_string();
    run(Command::new("node").arg(dir.join("render.js")), &input)
}

/// The math between `$…$` and `$$…$$` in a Markdown document.
fn math(md: &str) -> (Vec<String>, Vec<String>) {
    let mut display = Vec::new();
    let mut inline = Vec::new();
    for (i, block) in md.split("$$").enumerate() {
        if i % 2 == 1 {
            display.push(block.trim().to_owned());
        } else {
            inline.extend(block.split('$').skip(1).step_by(2).map(str::to_owned));
        }
    }
    (display, inline)
}

#[test]
fn latex_and_markdown_math_render_in_katex() {
    let Some(dir) = katex_dir("the LaTeX and Markdown math (rendered by KaTeX)") else {
        return;
    };
    let ks = all();
    let mut display: Vec<String> = Vec::new();
    for k in &ks {
        for q in Quantity::ALL {
            let block = latex::block(q, k);
            let body: String = block
                .lines()
                .filter(|l| !l.starts_with('%'))
                .collect::<Vec<_>>()
                .join("\n");
            display.push(body);
        }
    }
    let (md_display, md_inline) = math(&markdown::document(&ks, &Quantity::ALL));
    // Matrices: four maps, the matrix rate and three Jacobians; components:
    // six vectors of three, four Euler parameters, two θ̈ maps of three,
    // each a `$lhs$` and a `$formula$`.
    assert_eq!(md_display.len(), 24 * 8);
    assert_eq!(md_inline.len(), 24 * (6 * 3 + 4 + 2 * 3) * 2);
    let n_display = display.len() + md_display.len();
    display.extend(md_display);
    let out = katex(dir, &display, &md_inline);
    assert_eq!(
        out.trim(),
        format!("rendered {}", n_display + md_inline.len())
    );
}

#[test]
fn katex_rejects_broken_math() {
    let Some(dir) = katex_dir("that the KaTeX check rejects broken math") else {
        return;
    };
    let out = output(
        Command::new("node").arg(dir.join("render.js")),
        r#"{"display": ["\\frac{1}{"], "inline": []}"#,
    );
    assert!(
        !out.status.success(),
        "the render check must be able to fail"
    );
}

#[test]
fn json_reads_back_exactly() {
    for k in all() {
        let v: serde_json::Value =
            serde_json::from_str(&json::document(std::slice::from_ref(&k), Quantity::MAPS))
                .unwrap();
        assert_eq!(v["sequence"], k.sequence.to_string());
        assert_eq!(v["singularity"], k.sequence.singular_factor().condition());
        for &q in Quantity::MAPS {
            let entry = &v["quantities"][q.name()];
            let outputs = k.outputs(q);
            let texts = entry["text"].as_array().unwrap();
            assert_eq!(texts.len(), outputs.len());
            for ((t, p), terms) in texts
                .iter()
                .zip(&outputs)
                .zip(entry["terms"].as_array().unwrap())
            {
                assert_eq!(&t.as_str().unwrap().parse::<Poly>().unwrap(), p);
                assert_eq!(terms.as_array().unwrap().len(), p.len());
            }
            let n = k.op_count(q);
            assert_eq!(entry["ops"]["mul"], n.mul);
            assert_eq!(entry["ops"]["sin_cos"], n.sin_cos);
            assert_eq!(entry["fallible"], q.is_fallible());
        }
    }
}

#[test]
fn figure_draws_each_frame_where_the_rotation_puts_it() {
    for k in all() {
        let degrees = [30.0, 20.0, 10.0];
        let svg = figure::figure(&k.sequence, degrees).to_string();
        let doc = roxmltree::Document::parse(&svg).expect("well-formed SVG");
        let lines: Vec<_> = doc
            .descendants()
            .filter(|n| n.has_tag_name("line"))
            .collect();
        let texts: Vec<String> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .map(|n| n.text().unwrap_or("").trim().to_owned())
            .collect();
        assert_eq!(lines.len(), 3 + 3 * 6);
        assert_eq!(texts.len(), 1 + 4 * 4);
        let s = k.sequence;
        let axis = s.axes();
        // θ1 is about base axis A in both kinds of sequence.
        assert!(
            texts
                .iter()
                .any(|t| t == &format!("A: θ1 = 30° about n{}", axis[0])),
            "{texts:?}"
        );
        assert!(
            texts
                .iter()
                .any(|t| t.starts_with("E: body: θ3 = 10° about"))
        );
        // The body frame's axes (last group) end where body_to_base sends them.
        let mut p = [0.0; 15];
        p[..3].copy_from_slice(&degrees.map(f64::to_radians));
        let q = exact(&k, Quantity::BodyToBase, &p);
        let body = &lines[lines.len() - 3..];
        for (i, line) in body.iter().enumerate() {
            let column = [q[i], q[3 + i], q[6 + i]];
            let (x, y) = figure::tip(3, column);
            let at = |name| line.attribute(name).unwrap().parse::<f64>().unwrap();
            assert!(
                (at("x2") - x).abs() < 1e-9 && (at("y2") - y).abs() < 1e-9,
                "{s} axis {i}"
            );
        }
    }
}

#[test]
fn body_321_in_every_format() {
    let k = body_321();
    let one = std::slice::from_ref(&k);
    insta::assert_snapshot!("text", text::table(&k));
    insta::assert_snapshot!("latex", latex::document(&k, &text::TABLE));
    insta::assert_snapshot!("markdown", markdown::document(one, &text::TABLE));
    insta::assert_snapshot!("rust", rust::pretty(&k));
    insta::assert_snapshot!("c", c::header(one, Quantity::MAPS));
    insta::assert_snapshot!("python", python::module(one, Quantity::MAPS));
    insta::assert_snapshot!("json", json::document(one, Quantity::MAPS));
    insta::assert_snapshot!(
        "figure",
        figure::figure(&k.sequence, [30.0, 20.0, 10.0]).to_string()
    );
}

/// The MathML of the rendered documentation: every block of every quantity
/// of the 24 sequences is well-formed XML whose dotted symbols are
/// over-scripts, and no combining dot is left in a method's prose, where the
/// browser would place it by font.
#[test]
fn mathml_docs_are_well_formed_and_dot_every_rate() {
    use kinematics_gen::emit::mathml;
    for k in all() {
        let mut docs = vec![mathml::table(&k)];
        for q in Quantity::ALL {
            let block = mathml::block(q, &k);
            let xml = format!("<root>{block}</root>");
            let doc = roxmltree::Document::parse(&xml)
                .unwrap_or_else(|e| panic!("{} {}: {e}", k.sequence, q.name()));
            for over in doc.descendants().filter(|n| n.has_tag_name("mover")) {
                let parts: Vec<_> = over.children().filter(|n| n.is_element()).collect();
                assert_eq!(parts.len(), 2, "{} {}", k.sequence, q.name());
                assert!(["\u{2d9}", "\u{a8}"].contains(&parts[1].text().unwrap()));
            }
            // Laid out alike, the text table writes a combining dot where
            // the MathML has an over-script.
            let marks = |t: &str| t.matches(['\u{307}', '\u{308}']).count();
            assert_eq!(
                block.matches("<mover>").count(),
                marks(&text::section(q, &k)) - marks(&text::heading(q)),
                "{} {}",
                k.sequence,
                q.name()
            );
        }
        // Every item's documentation, as the expansion carries it.
        let expansion = rust::pretty(&k);
        let methods: Vec<String> = expansion
            .split("/**")
            .skip(1)
            .map(|doc| doc.split("*/").next().unwrap().to_owned())
            .collect();
        assert!(methods.len() > Quantity::ALL.len(), "{expansion}");
        docs.extend(methods);
        for doc in docs {
            let prose: String = doc.split('`').step_by(2).collect();
            assert!(
                !prose.contains(['\u{307}', '\u{308}']),
                "{}: a combining dot in prose: {doc}",
                k.sequence
            );
        }
    }
}

/// JSON lists each formula as the text prints it, in the same term order:
/// matrix entries in their matrix's order (`C1S2S3 - S1C3`, as in the
/// table), and the term list in the order of the text beside it.
#[test]
fn json_terms_read_in_the_order_of_the_text() {
    for k in all() {
        let v: serde_json::Value =
            serde_json::from_str(&json::document(std::slice::from_ref(&k), &Quantity::ALL))
                .unwrap();
        let table = text::sections(&k, &Quantity::ALL);
        for q in Quantity::ALL {
            let entry = &v["quantities"][q.name()];
            for (t, terms) in entry["text"]
                .as_array()
                .unwrap()
                .iter()
                .zip(entry["terms"].as_array().unwrap())
            {
                let t = t.as_str().unwrap();
                assert!(
                    table.contains(t),
                    "{} {}: `{t}` is not in the table",
                    k.sequence,
                    q.name()
                );
                if t.contains('/') || t == "0" {
                    continue;
                }
                let rebuilt: String = terms
                    .as_array()
                    .unwrap()
                    .iter()
                    .enumerate()
                    .map(|(i, term)| {
                        let c = term["coef"].as_i64().unwrap();
                        let product: String = term["factors"]
                            .as_object()
                            .unwrap()
                            .iter()
                            .map(|(s, e)| format!("*{s}^{e}"))
                            .collect();
                        let one: Poly = format!("{}{product}", c.abs()).parse().unwrap();
                        let magnitude = text::poly(&one);
                        let sign = match (i, c < 0) {
                            (0, true) => "-",
                            (0, false) => "",
                            (_, true) => " - ",
                            (_, false) => " + ",
                        };
                        format!("{sign}{magnitude}")
                    })
                    .collect();
                assert_eq!(rebuilt, t, "{} {}", k.sequence, q.name());
            }
        }
    }
}

/// Every printer on every quantity of every sequence: nothing panics, and
/// each prints as many entries as the quantity's shape has.
#[test]
fn every_printer_prints_every_quantity() {
    use kinematics_gen::Shape;
    let ks = all();
    for k in &ks {
        for q in Quantity::ALL {
            let shape = q.shape();
            let (equations, matrices) = match shape {
                Shape::Vector(_) => (3, 0),
                Shape::Quaternion => (4, 0),
                Shape::Matrix(_) => (1, 1),
                Shape::Partials(_) => (3, 3),
            };
            let tex = latex::block(q, k);
            assert_eq!(tex.matches(" &= ").count(), equations, "{q:?}\n{tex}");
            assert_eq!(tex.matches("\\begin{bmatrix}").count(), matrices, "{q:?}");
            let md = markdown::section(k, &[q]);
            assert_eq!(md.matches("\\begin{bmatrix}").count(), matrices, "{q:?}");
            if matrices == 0 {
                assert_eq!(md.matches("\n| $").count(), equations, "{q:?}\n{md}");
            }
            let ml = kinematics_gen::emit::mathml::block(q, k);
            assert_eq!(
                ml.matches("<math display=\"block\">").count(),
                matrices.max(1),
                "{q:?}"
            );
            let txt = text::section(q, k);
            let rows = txt
                .lines()
                .filter(|l| l.starts_with("  ") && l.contains(" = "));
            let bracketed = txt.lines().filter(|l| l.starts_with("  [ ")).count();
            assert_eq!(
                rows.count(),
                if matrices == 0 { equations } else { 0 },
                "{q:?}\n{txt}"
            );
            assert_eq!(bracketed, 3 * matrices, "{q:?}\n{txt}");
            let c = c::function(q, k);
            assert!(
                c.contains(&format!("double out[{}]", shape.size())),
                "{q:?}"
            );
            let py = python::function(q, k);
            let returned = py.split("    return ").nth(1).expect("a return list");
            let returned = returned.lines().next().unwrap().replace(['[', ']'], "");
            assert_eq!(returned.split(", ").count(), shape.size(), "{q:?}\n{py}");
        }
        let every = json::document(std::slice::from_ref(k), &Quantity::ALL);
        let v: serde_json::Value = serde_json::from_str(&every).unwrap();
        for q in Quantity::ALL {
            let dims: Vec<usize> =
                serde_json::from_value(v["quantities"][q.name()]["shape"].clone()).unwrap();
            assert_eq!(dims.iter().product::<usize>(), q.shape().size(), "{q:?}");
        }
        assert!(latex::document(k, &Quantity::ALL).contains("accels_from_omega_dot_base"));
        assert!(text::supplementary(k).contains("body_to_base_partials"));
    }
    // One second-level heading per sequence.
    assert_eq!(
        markdown::document(&ks, &Quantity::ALL)
            .matches("\n## ")
            .count(),
        24
    );
    assert!(c::header(&ks, &Quantity::ALL).contains("body_to_base_partials"));
    assert!(python::module(&ks, &Quantity::ALL).contains("def space_323_quaternion("));
}

/// Chains whose tables cover every section: the PUMA 560 (angle sums,
/// named lengths, the singular factors), the Stanford arm (a prismatic
/// joint, a power), a planar arm (J̇ written out) with a dimension named
/// with an underscore.
fn chains() -> Vec<kinematics_gen::chain::derive::ChainKinematics> {
    [
        "MDH(theta=q1) MDH(alpha=-90°, theta=q2) MDH(a=a2, theta=q3, d=d3) \
         MDH(alpha=-90°, a=a3, theta=q4, d=d4) MDH(alpha=90°, theta=q5) MDH(alpha=-90°, theta=q6)",
        "DH(theta=q1, alpha=-90°) DH(theta=q2, d=d2, alpha=90°) DH(d=q3) \
         DH(theta=q4, alpha=-90°) DH(theta=q5, alpha=90°) DH(theta=q6, d=d6)",
        "Rz(q1) Tx(l1) Rz(-q2 + 30°) Tx(l_2)",
    ]
    .iter()
    .map(|s| kinematics_gen::chain::derive::derive(&s.parse().unwrap()))
    .collect()
}

#[test]
fn chain_latex_and_markdown_render_in_katex() {
    let Some(dir) = katex_dir("the chain tables' LaTeX and Markdown (rendered by KaTeX)") else {
        return;
    };
    let mut display = Vec::new();
    let mut inline = Vec::new();
    for k in chains() {
        let tex = latex::chain(&k);
        for block in tex.split("\\begin{align}").skip(1) {
            let body = block.split("\\end{align}").next().unwrap();
            display.push(format!("\\begin{{aligned}}{body}\\end{{aligned}}"));
        }
        let (d, i) = math(&markdown::chain(&k));
        display.extend(d);
        inline.extend(i);
    }
    assert!(
        display.len() >= 9 && inline.len() > 200,
        "{} {}",
        display.len(),
        inline.len()
    );
    let out = katex(dir, &display, &inline);
    assert_eq!(
        out.trim(),
        format!("rendered {}", display.len() + inline.len())
    );
}

#[test]
fn chain_json_holds_the_tables_entries() {
    for k in chains() {
        let v: serde_json::Value = serde_json::from_str(&json::chain(&k)).unwrap();
        assert_eq!(v["chain"], k.chain.to_string());
        assert_eq!(v["dof"], k.chain.dof());
        let table = kinematics_gen::emit::chain_table::table(&k);
        let mut entries = 0;
        for section in v["sections"].as_array().unwrap() {
            for e in section["entries"].as_array().unwrap() {
                let (label, text) = (e["label"].as_str().unwrap(), e["text"].as_str().unwrap());
                let line = if section["name"] == "singular" {
                    format!("  {label}: {text} = 0\n")
                } else {
                    format!("  {label} = {text}\n")
                };
                if text.chars().count() <= 480 {
                    assert!(table.contains(&line), "{line}");
                }
                assert!(!e["latex"].as_str().unwrap().contains('−'));
                entries += 1;
            }
        }
        assert!(entries >= 12 + 6 * k.chain.dof());
    }
}

/// The LaTeX and Markdown of the planar two-link arm, entry for entry the
/// text table that `tests/tests/snapshots/chain_tables__planar_two_link.snap`
/// pins against Craig's closed forms, in the LaTeX names (`s_{12}`, `l_{1}`,
/// `\dot{q}_{1}`); and the PUMA 560's singular factors, which are printed
/// as equations rather than entries (the KaTeX test above only shows that
/// they render).
#[test]
fn chain_tables_in_latex_and_markdown() {
    let k = kinematics_gen::chain::derive::derive(&"Rz(q1) Tx(l1) Rz(q2) Tx(l2)".parse().unwrap());
    insta::assert_snapshot!("chain_latex", latex::chain(&k));
    insta::assert_snapshot!("chain_markdown", markdown::chain(&k));
    let puma = &chains()[0];
    assert!(latex::chain(puma).ends_with(
        "\\begin{align}\n\\text{wrist} &: -s_{5} = 0 \\\\\n\\text{shoulder} &: a_{2}c_{2} + a_{3}c_{23} \
         - d_{4}s_{23} = 0 \\\\\n\\text{elbow} &: a_{2}\\left(a_{3}s_{3} + d_{4}c_{3}\\right) = 0\n\\end{align}\n"
    ));
    assert!(markdown::chain(puma).ends_with(
        "| $\\text{wrist}$ | $-s_{5} = 0$ |\n\
         | $\\text{shoulder}$ | $a_{2}c_{2} + a_{3}c_{23} - d_{4}s_{23} = 0$ |\n\
         | $\\text{elbow}$ | $a_{2}\\left(a_{3}s_{3} + d_{4}c_{3}\\right) = 0$ |\n\n"
    ));
}

/// Entries past what a reader can check are replaced by their length in the
/// text table (480 characters) and by a pointer to the code in LaTeX (960,
/// since LaTeX spends more characters on the same formula); the Panda has
/// entries on both sides of both bounds.
#[test]
fn long_entries_are_left_to_the_generated_code() {
    use kinematics_gen::chain::expr::Infix;
    use kinematics_gen::emit::chain_table;
    let k = kinematics_gen::chain::derive::derive(
        &"MDH(theta=q1, d=0.333) MDH(alpha=-90°, theta=q2) MDH(alpha=90°, theta=q3, d=0.316) \
          MDH(alpha=90°, a=0.0825, theta=q4) MDH(alpha=-90°, a=-0.0825, theta=q5, d=0.384) \
          MDH(alpha=90°, theta=q6) MDH(alpha=90°, a=0.088, theta=q7) Tz(0.107) Rz(-45°) Tz(0.1034)"
            .parse()
            .unwrap(),
    );
    let table = chain_table::table(&k);
    let tex = latex::chain(&k);
    let (mut text_long, mut text_short, mut tex_long, mut tex_short) = (0, 0, 0, 0);
    for section in chain_table::sections(&k) {
        for e in section.entries {
            let written = |latex| {
                Infix {
                    graph: &k.graph,
                    id: e.value,
                    dims: k.chain.dimensions(),
                    latex,
                }
                .to_string()
            };
            let (text, latex) = (written(false), written(true));
            let n = text.chars().count();
            if n > 480 {
                text_long += 1;
                let note = format!(
                    "{} = ({n} characters written out; read the generated code)\n",
                    e.label
                );
                assert!(table.contains(&note) && !table.contains(&text), "{n}");
            } else {
                text_short += usize::from(n > 240);
                assert!(table.contains(&format!("{} = {text}\n", e.label)), "{text}");
            }
            let n = latex.chars().count();
            let omitted = format!("% {}: too long to read; see the generated code\n", e.label);
            if n > 960 {
                tex_long += 1;
                assert!(tex.contains(&omitted) && !tex.contains(&latex), "{n}");
            } else {
                tex_short += usize::from(n > 480);
                assert!(
                    tex.contains(&format!("&= {latex}")) && !tex.contains(&omitted),
                    "{latex}"
                );
            }
        }
    }
    assert!(
        text_long > 0 && text_short > 0 && tex_long > 0 && tex_short > 0,
        "{text_long} {text_short} {tex_long} {tex_short}"
    );
}

/// Every method of a `chain!` type reads the joint vectors it uses as
/// slices, once (unoptimised, nalgebra's `Index` is a chain of calls per
/// element), and no other: a revolute joint's angle through its sine and
/// cosine, a prismatic joint's value directly, the rates where they appear.
#[test]
fn chain_methods_read_the_joint_vectors_they_use_as_slices() {
    let code = |chain: &str| {
        kinematics_gen::emit::rust::chain::pretty(&kinematics_gen::chain::derive::derive(
            &chain.parse().unwrap(),
        ))
    };
    let reads = |code: &str, method: &str| -> Vec<&'static str> {
        let start = code.find(&format!("pub fn {method}<T>(")).expect(method);
        let end = code[start + 1..]
            .find("pub fn ")
            .map_or(code.len(), |e| start + 1 + e);
        ["q", "qd", "qdd"]
            .into_iter()
            .filter(|a| code[start..end].contains(&format!("let {a}: &[T] = {a}.as_slice();")))
            .collect()
    };
    // Revolute joints: the pose and the Jacobian read q, the velocity q and q̇.
    let planar = code("Rz(q1) Tx(l1) Rz(q2) Tx(l2)");
    assert_eq!(reads(&planar, "tool_to_base"), ["q"]);
    assert_eq!(reads(&planar, "jacobian_base"), ["q"]);
    assert_eq!(reads(&planar, "tool_velocity"), ["q", "qd"]);
    assert_eq!(reads(&planar, "tool_acceleration"), ["q", "qd", "qdd"]);
    // Prismatic joints: the pose reads q, the constant Jacobian nothing.
    let sliding = code("Tz(q1) Rx(90°) Tz(q2)");
    assert_eq!(reads(&sliding, "tool_to_base"), ["q"]);
    assert!(reads(&sliding, "jacobian_base").is_empty());
    assert_eq!(reads(&sliding, "tool_velocity"), ["qd"]);
}
