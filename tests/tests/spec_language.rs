//! One table of written specs, accepted and rejected, run through all three
//! readers of the language: the `seq!` macro (its token reader and its whole
//! expansion), the `kinematics-gen` command line, and
//! `kinematics::Sequence::from_str`. Each must give the same verdict, the
//! same sequence, and the same message.

use kinematics::Sequence;
use proc_macro2::TokenStream;

/// `(spec, the sequence it names)`; `None` where it must be refused.
const CASES: &[(&str, Option<&str>)] = &[
    // The forms the docs show.
    ("3-2-1 body", Some("body 3-2-1")),
    ("3-2-1, body", Some("body 3-2-1")),
    ("3-2-1,body", Some("body 3-2-1")),
    ("321 body", Some("body 3-2-1")),
    ("zyx body", Some("body 3-2-1")),
    ("z-y-x, body", Some("body 3-2-1")),
    ("zyx intrinsic", Some("body 3-2-1")),
    ("zyx extrinsic", Some("space 3-2-1")),
    ("x-y-x space", Some("space 1-2-1")),
    ("3-1-3, space,", Some("space 3-1-3")),
    // Whitespace separates words and is otherwise ignored.
    ("3 - 2 - 1 body", Some("body 3-2-1")),
    ("  3-2-1   body  ", Some("body 3-2-1")),
    ("3-2-1\tbody", Some("body 3-2-1")),
    // Letters are case-blind, in axes and frame words.
    ("ZYX body", Some("body 3-2-1")),
    ("Z-y-X body", Some("body 3-2-1")),
    ("3-2-1 Body", Some("body 3-2-1")),
    ("313 BODY", Some("body 3-1-3")),
    ("1-2-3 Space", Some("space 1-2-3")),
    // The frame may come first, as the crates print the names.
    ("body 3-2-1", Some("body 3-2-1")),
    ("space, 1-2-3", Some("space 1-2-3")),
    ("Intrinsic zyx", Some("body 3-2-1")),
    // Missing parts.
    ("", None),
    ("3-2-1", None),
    ("body", None),
    ("3-2-1,", None),
    (", 3-2-1 body", None),
    // Too much.
    ("3-2-1 body body", None),
    ("3-2-1 body, extra", None),
    ("3-2-1 body,,", None),
    ("3-2-1,, body", None),
    ("body 3-2-1 space", None),
    // Three axes, all dashed or none.
    ("32-1 body", None),
    ("3-21 body", None),
    ("3-2 body", None),
    ("32 body", None),
    ("3-2-1-3 body", None),
    ("3214 body", None),
    ("3-2-1- body", None),
    ("-3-2-1 body", None),
    // Digits or letters, not both.
    ("3-y-1 body", None),
    ("3yx body", None),
    // Consecutive axes differ.
    ("3-3-1 body", None),
    ("331 body", None),
    ("x-x-z space", None),
    // Axes 1..3 or x..z.
    ("3-4-1 body", None),
    ("0-2-1 body", None),
    ("w-y-z body", None),
    ("3u8-2-1 body", None),
    ("3_2_1 body", None),
    ("θ-2-1 body", None),
    // Frame words.
    ("3-2-1 bdy", None),
    ("3-2-1 fixed", None),
    ("3-2-1 bodies", None),
    ("3-2-1 \"body\"", None),
    // Other characters.
    ("3.2.1 body", None),
    ("3-2-1 body;", None),
    ("(3-2-1) body", None),
    ("\"3-2-1\" body", None),
    ("3–2–1 body", None),
];

/// The runtime's verdict: the name, or the problem's message.
fn runtime(spec: &str) -> Result<String, String> {
    spec.parse::<Sequence>()
        .map(|s| s.name().to_owned())
        .map_err(|e| e.problem().to_string())
}

/// The macro's verdict, from its token reader, checked against its whole
/// expansion; `None` when the text is not Rust tokens at all (then rustc
/// refuses it before `seq!` runs).
fn seq(spec: &str) -> Option<Result<String, String>> {
    let tokens: TokenStream = spec.parse().ok()?;
    let verdict = kinematics_gen::spec_from_tokens(tokens.clone())
        .map(|s| s.to_string())
        .map_err(|e| e.to_string());
    let expansion = kinematics_gen::seq(tokens).to_string();
    match &verdict {
        Ok(name) => {
            let s: Sequence = name.parse().unwrap();
            let path = format!(":: kinematics :: sequences :: {s:?}");
            assert_eq!(
                expansion, path,
                "`{spec}`: the expansion names another type"
            );
        }
        Err(message) => assert!(
            expansion.contains(":: core :: compile_error !")
                && expansion.contains(&format!("{message:?}")),
            "`{spec}`: the expansion does not carry the error: {expansion}"
        ),
    }
    Some(verdict)
}

/// The command line's verdict: the sequence of the table's header line, or
/// the first line of its error without `error: `.
fn cli(spec: &str) -> Result<String, String> {
    let (mut out, mut err) = (Vec::new(), Vec::new());
    let code = kinematics_gen::cli::run(
        ["kinematics-gen", spec, "--quantity", "matrix"],
        &mut out,
        &mut err,
    );
    let (out, err) = (
        String::from_utf8(out).unwrap(),
        String::from_utf8(err).unwrap(),
    );
    match code {
        0 => Ok(out.split(':').next().unwrap().to_owned()),
        2 => Err(err
            .lines()
            .next()
            .unwrap()
            .trim_start_matches("error: ")
            .to_owned()),
        other => panic!("`{spec}`: exit code {other}: {err}"),
    }
}

#[test]
fn the_three_readers_agree_on_every_case() {
    for &(spec, expected) in CASES {
        let runtime = runtime(spec);
        assert_eq!(
            runtime.as_ref().ok().map(String::as_str),
            expected,
            "`{spec}` at run time"
        );
        match seq(spec) {
            Some(macro_verdict) => assert_eq!(macro_verdict, runtime, "`{spec}` in seq!"),
            None => assert!(expected.is_none(), "`{spec}` is not Rust tokens"),
        }
        let cli = cli(spec);
        match (&cli, &runtime) {
            (Ok(a), Ok(b)) => assert_eq!(a, b, "`{spec}` on the command line"),
            (Err(a), Err(b)) => {
                // clap answers a leading dash itself, before the spec is read.
                if !spec.starts_with('-') {
                    assert_eq!(a, b, "`{spec}` on the command line")
                }
            }
            _ => panic!("`{spec}`: the command line says {cli:?}, the runtime {runtime:?}"),
        }
    }
}

#[test]
fn every_printed_name_is_a_case_that_reads_back() {
    for s in Sequence::ALL {
        assert_eq!(runtime(s.name()), Ok(s.name().to_owned()));
        assert_eq!(seq(s.name()), Some(Ok(s.name().to_owned())));
        assert_eq!(cli(s.name()), Ok(s.name().to_owned()));
    }
}

/// Rust drops comments before a macro sees its tokens, so a spec with a
/// comment is the one text `seq!` accepts and a string parser refuses: the
/// documented exception to the shared verdicts.
#[test]
fn comments_are_the_one_difference() {
    let spec = "3-2-1 body /* yaw, pitch, roll */";
    assert_eq!(seq(spec), Some(Ok("body 3-2-1".to_owned())));
    assert!(runtime(spec).is_err());
}
