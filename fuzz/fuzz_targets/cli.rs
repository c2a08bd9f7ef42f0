//! Any bytes as a command line (arguments split at NUL bytes): nothing may
//! panic, a failure exits with a message, and every caret line under a spec
//! or chain in an error (for arguments without line breaks) points inside the
//! text above it.

#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    // Long inputs only repeat what short ones reach, and a long chain's
    // derivation would read as a hang.
    if data.len() > 512 {
        return;
    }
    let text = String::from_utf8_lossy(data);
    let args: Vec<&str> = text.split('\0').collect();
    // `--figure` writes a file: not from a fuzzer.
    if args.iter().any(|a| a.starts_with("--fi")) {
        return;
    }
    let (mut out, mut err) = (Vec::new(), Vec::new());
    let code = kinematics_gen::cli::run(
        std::iter::once("kinematics-gen").chain(args.iter().copied()),
        &mut out,
        &mut err,
    );
    let err = String::from_utf8(err).expect("messages are text");
    // A failure says why; a success reports no error.
    assert!(
        code == 0 || !err.is_empty(),
        "{args:?}: exit code {code} and no message"
    );
    assert!(
        code != 0 || !err.contains("error"),
        "{args:?}: exit code 0 after {err}"
    );
    // An argument with a line break breaks the picture into lines of its
    // own, which the check below cannot pair up.
    if args.iter().any(|a| a.contains(['\n', '\r'])) {
        return;
    }
    // A spec's or a chain's error ends with the text and a line of carets.
    let lines: Vec<&str> = err.lines().collect();
    let [.., above, carets] = lines.as_slice() else {
        return;
    };
    let prefix = if carets.starts_with("  | ") {
        "  | "
    } else {
        "  "
    };
    let (Some(marks), Some(input)) = (carets.strip_prefix(prefix), above.strip_prefix(prefix))
    else {
        return;
    };
    if marks.trim_start().is_empty() || !marks.trim_start().chars().all(|c| c == '^') {
        return;
    }
    let end = marks.chars().count();
    assert!(
        end <= input.chars().count().max(1),
        "{args:?}: the carets end at column {end}, past {input:?}"
    );
});
