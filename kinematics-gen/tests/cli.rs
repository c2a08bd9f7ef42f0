//! The `kinematics-gen` command as a user runs it: arguments, exit codes,
//! error reports and that each flag selects what it says.

use kinematics_gen::emit::{latex, text};
use kinematics_gen::{Quantity, Spec};
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kinematics-gen"))
        .args(args)
        .output()
        .unwrap()
}

fn stdout(args: &[&str]) -> String {
    let out = run(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn the_readme_command_prints_the_table() {
    let k = kinematics_gen::derive(&"3-2-1 body".parse::<Spec>().unwrap());
    assert_eq!(stdout(&["3-2-1", "body"]), text::table(&k));
    assert_eq!(stdout(&["zyx", "intrinsic"]), text::table(&k));
    assert_eq!(stdout(&["3-2-1,", "body"]), text::table(&k));
    assert_eq!(stdout(&["body", "3-2-1"]), text::table(&k));
}

#[test]
fn list_and_all_cover_24_sequences() {
    let list = stdout(&["--list"]);
    assert_eq!(list.lines().count(), 24);
    assert_eq!(list.lines().next(), Some("body 1-2-3"));
    let all = stdout(&["--all"]);
    assert_eq!(all.matches("base_to_body [R]").count(), 24);
}

#[test]
fn a_bad_spec_is_reported_with_a_caret_and_exit_code_2() {
    let out = run(&["3-4-1", "body"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.starts_with("error: axis must be 1, 2 or 3 (or x, y, z); did you mean `3-2-1`?\n"),
        "{err}"
    );
    assert!(err.contains("  | 3-4-1 body\n  |   ^\n"), "{err}");
    let err = String::from_utf8(run(&["3-2-1", "bdoy"]).stderr).unwrap();
    assert!(err.contains("did you mean `body`?"), "{err}");
    assert!(err.contains("  | 3-2-1 bdoy\n  |       ^^^^\n"), "{err}");
    assert!(
        err.ends_with(
            "valid: axes such as 3-2-1, x-y-z or ZYX, and body, intrinsic, space or extrinsic\n"
        ),
        "{err}"
    );
    let err = String::from_utf8(run(&["3-3-1", "body"]).stderr).unwrap();
    assert!(
        err.contains("consecutive rotations must use different axes"),
        "{err}"
    );
    assert!(err.contains("  | 3-3-1 body\n  |   ^\n"), "{err}");
    assert_eq!(run(&[]).status.code(), Some(2));
    assert_eq!(
        run(&["3-2-1", "body", "--format", "pdf"]).status.code(),
        Some(2)
    );
}

#[test]
fn quantity_and_matrix_select_the_sections() {
    let rates = stdout(&["3-1-3", "space", "--quantity", "rates"]);
    assert!(rates.contains("rates_from_omega_body") && rates.contains("rates_from_omega_base"));
    assert!(!rates.contains("base_to_body") && !rates.contains("omega_dot"));
    let m = stdout(&[
        "3-1-3",
        "space",
        "--quantity",
        "matrix",
        "--matrix",
        "body-to-base",
    ]);
    assert!(m.contains("body_to_base [R]ᵀ") && !m.contains("omega_body"));
    let tex = stdout(&[
        "3-1-3",
        "space",
        "--format",
        "latex",
        "--quantity",
        "omega-dot",
    ]);
    assert_eq!(tex.matches("\\begin{align}").count(), 2);
    let c = stdout(&["3-1-3", "space", "--format", "c", "--quantity", "omega"]);
    assert!(c.contains("space_313_omega_map_body") && c.contains("space_313_omega_base("));
    assert!(!c.contains("space_313_rates"));
}

#[test]
fn code_formats_get_the_omega_maps_and_both_matrices() {
    let text = stdout(&["3-2-1", "body", "--quantity", "omega"]);
    assert!(!text.contains("omega_map"), "{text}");
    let c = stdout(&["3-2-1", "body", "--format", "c"]);
    for &q in Quantity::MAPS {
        assert!(
            c.contains(&format!("body_321_{}(", q.name())),
            "{}",
            q.name()
        );
    }
    let c = stdout(&["3-2-1", "body", "--format", "c", "--matrix", "body-to-base"]);
    assert!(c.contains("body_321_body_to_base(") && !c.contains("body_321_base_to_body("));
    assert!(!c.contains("omega_map"));
}

#[test]
fn an_error_at_the_end_underlines_the_whole_spec() {
    let err = String::from_utf8(run(&["3-2-1"]).stderr).unwrap();
    assert!(err.contains("expected a frame after the axes"), "{err}");
    assert!(err.contains("  | 3-2-1\n  | ^^^^^\n"), "{err}");
}

#[test]
fn every_format_is_produced() {
    for (format, marker) in [
        ("text", "base_to_body [R]"),
        ("latex", "\\begin{bmatrix}"),
        ("markdown", "| component | formula |"),
        ("rust", "pub struct Body321;"),
        ("c", "static inline void body_321_base_to_body"),
        ("python", "def body_321_base_to_body(angles):"),
        ("json", "\"sequence\": \"body 3-2-1\""),
    ] {
        assert!(
            stdout(&["3-2-1", "body", "--format", format]).contains(marker),
            "{format}"
        );
    }
}

#[test]
fn the_supplementary_quantities_print_in_every_format() {
    let k = kinematics_gen::derive(&"3-1-3 space".parse::<Spec>().unwrap());
    let out = stdout(&["3-1-3", "space", "--quantity", "supplementary"]);
    assert_eq!(out, text::supplementary(&k));
    assert!(out.contains("angles_from_base_to_body") && out.contains("q0 = "));
    let all = stdout(&["--all", "--quantity", "supplementary"]);
    assert_eq!(all.matches("body_to_base_partials").count(), 24);
    let latex = stdout(&[
        "3-1-3",
        "space",
        "--quantity",
        "supplementary",
        "--format",
        "latex",
    ]);
    assert_eq!(latex, latex::document(&k, Quantity::SUPPLEMENTARY));
    assert!(latex.contains(r"q_0 &= ") && latex.contains(r"\tfrac{\theta_1}{2}"));
    let refused = run(&[
        "3-1-3",
        "space",
        "--quantity",
        "supplementary",
        "--format",
        "rust",
    ]);
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("drop --quantity"));
}

#[test]
fn stats_report_the_engine_counts() {
    let out = stdout(&["3-2-1", "body", "--stats"]);
    let k = kinematics_gen::derive(&"3-2-1 body".parse::<Spec>().unwrap());
    for q in Quantity::ALL {
        let n = k.op_count(q);
        let line = out
            .lines()
            .find(|l| l.split_whitespace().nth(2) == Some(q.name()))
            .unwrap();
        let numbers: Vec<usize> = line
            .split_whitespace()
            .skip(3)
            .map(|x| x.parse().unwrap())
            .collect();
        assert_eq!(
            numbers,
            vec![n.mul, n.add, n.neg, n.div, n.sin_cos, n.arithmetic()],
            "{line}"
        );
    }
    let micros: f64 = out
        .lines()
        .find_map(|l| {
            l.split_once("derived in ")
                .map(|(_, r)| r.trim_end_matches(" µs").parse().unwrap())
        })
        .unwrap();
    assert!((1.0..500_000.0).contains(&micros), "derived in {micros} µs");
    assert_eq!(
        stdout(&["--all", "--stats"]).matches("derived in").count(),
        24
    );
}

#[test]
fn figure_is_written_to_the_file() {
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("frames.svg");
    let _ = std::fs::remove_file(&path);
    stdout(&[
        "1-2-3",
        "body",
        "--figure",
        path.to_str().unwrap(),
        "--angles",
        "-30,20,10",
    ]);
    let svg = std::fs::read_to_string(&path).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    assert!(svg.contains("θ1 = -30° about n1"));
    assert_eq!(
        run(&[
            "1-2-3",
            "body",
            "--figure",
            path.to_str().unwrap(),
            "--angles",
            "1,2"
        ])
        .status
        .code(),
        Some(2)
    );
}

#[test]
fn help_shows_examples() {
    let help = stdout(&["--help"]);
    assert!(help.contains("Examples:") && help.contains("kinematics-gen 3-2-1 body"));
    assert!(
        help.contains("text, latex, markdown, rust, c, python, json")
            || help.contains("possible values")
    );
}

/// Runs a command that must be refused: exit code 2, nothing on standard
/// output, and a message on standard error that contains `message`.
fn refused(args: &[&str], message: &str) {
    let out = run(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(out.stdout.is_empty(), "{args:?} printed output");
    assert!(err.starts_with("error: "), "{args:?}: {err}");
    assert!(err.contains(message), "{args:?}: {err}");
}

fn scratch_svg(name: &str) -> String {
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_file(&path);
    path.to_str().unwrap().to_owned()
}

#[test]
fn figure_of_all_sequences_is_refused() {
    let svg = scratch_svg("all.svg");
    refused(
        &["--all", "--figure", &svg],
        "--figure draws one sequence; name it instead of --all",
    );
    assert!(!std::path::Path::new(&svg).exists());
}

#[test]
fn non_finite_angles_are_refused() {
    let svg = scratch_svg("nan.svg");
    refused(
        &["3-2-1", "body", "--angles", "nan,inf,1", "--figure", &svg],
        "--angles takes three finite numbers in degrees separated by commas, such as --angles 30,20,10 (got NaN,inf,1)",
    );
    assert!(!std::path::Path::new(&svg).exists());
}

#[test]
fn angles_without_a_figure_are_refused() {
    refused(
        &["3-2-1", "body", "--angles", "30,20,10"],
        "--angles sets the angles of the figure; add --figure FILE",
    );
}

#[test]
fn angles_separated_by_spaces_are_answered_about_angles() {
    let svg = scratch_svg("spaces.svg");
    for args in [
        vec!["3-2-1", "body", "--angles", "30", "20", "10"],
        vec![
            "--angles", "30", "20", "10", "3-2-1", "body", "--figure", &svg,
        ],
    ] {
        refused(
            &args,
            "--angles takes three finite numbers in degrees separated by commas",
        );
    }
}

#[test]
fn figure_with_a_format_is_refused() {
    let svg = scratch_svg("format.svg");
    refused(
        &["3-2-1", "body", "--figure", &svg, "--format", "latex"],
        "--figure writes an SVG drawing of the frames; --format does not apply to it",
    );
    refused(
        &["3-2-1", "body", "--figure", &svg, "--quantity", "rates"],
        "--quantity does not apply",
    );
    refused(
        &["3-2-1", "body", "--figure", &svg, "--stats"],
        "--stats does not apply",
    );
}

#[test]
fn stats_in_another_format_are_refused() {
    refused(
        &["3-2-1", "body", "--stats", "--format", "json"],
        "--stats prints a text table; for counts in another form, --format json gives each quantity's under \"ops\"",
    );
    refused(
        &["3-2-1", "body", "--stats", "--quantity", "rates"],
        "--stats counts every generated quantity",
    );
    // Asking for the text format explicitly is what --stats prints.
    assert!(stdout(&["3-2-1", "body", "--stats", "--format", "text"]).contains("derived in"));
}

#[test]
fn matrix_without_a_matrix_quantity_is_refused() {
    for quantity in ["omega", "rates", "omega-dot", "supplementary"] {
        refused(
            &[
                "3-2-1",
                "body",
                "--quantity",
                quantity,
                "--matrix",
                "body-to-base",
            ],
            &format!("--matrix picks the rotation matrix, but --quantity {quantity} prints none"),
        );
    }
    let both = stdout(&[
        "3-2-1",
        "body",
        "--quantity",
        "all",
        "--matrix",
        "body-to-base",
    ]);
    assert!(both.contains("body_to_base [R]ᵀ") && !both.contains("base_to_body [R]"));
}

#[test]
fn list_takes_no_other_argument() {
    refused(
        &["--list", "--format", "json"],
        "--list prints the 24 sequences and takes no other argument",
    );
    refused(&["--list", "3-2-1", "body"], "takes no other argument");
    // Each other argument on its own, so that no one of them is let through
    // for want of another beside it.
    let svg = scratch_svg("list.svg");
    for other in [
        &["--all"][..],
        &["--quantity", "rates"],
        &["--matrix", "body-to-base"],
        &["--stats"],
        &["--figure", &svg],
        &["--angles", "30,20,10"],
    ] {
        refused(
            &[&["--list"][..], other].concat(),
            "takes no other argument",
        );
    }
    assert!(!std::path::Path::new(&svg).exists());
}

#[test]
fn help_gives_the_units() {
    let help = stdout(&["--help"]);
    assert!(help.contains("in degrees"), "{help}");
    assert!(help.contains("radians"), "{help}");
}

/// `--chain` prints what the library's printers give for the same chain, in
/// every format (text without `--format`), and a bad chain is reported with
/// a caret under its token.
#[test]
fn a_chain_prints_in_every_format() {
    use kinematics_gen::emit::{chain_code, chain_table, json, markdown, rust};
    let text = "Rz(q1) Tx(1) Rz(q2) Tx(0.5)";
    let k = kinematics_gen::chain::derive::derive(&text.parse().unwrap());
    assert_eq!(stdout(&["--chain", text]), chain_table::table(&k));
    for (format, expected) in [
        ("text", chain_table::table(&k)),
        ("rust", rust::chain::pretty(&k)),
        ("python", chain_code::python(&k)),
        ("c", chain_code::c(&k)),
        ("latex", latex::chain(&k)),
        ("markdown", markdown::chain(&k)),
        ("json", json::chain(&k)),
    ] {
        assert_eq!(
            stdout(&["--chain", text, "--format", format]),
            expected,
            "{format}"
        );
    }
    let bad = "Rz(q1) Tw(1)";
    let e = bad
        .parse::<kinematics_spec::chain::Chain>()
        .expect_err("Tw is no factor");
    assert!(bad[e.range()].starts_with("Tw"), "{e}");
    let caret = " ".repeat(e.range().start) + &"^".repeat(e.range().len());
    let out = run(&["--chain", bad]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    assert_eq!(
        String::from_utf8(out.stderr).unwrap(),
        format!("error: {e}\n  {bad}\n  {caret}\n")
    );
}
