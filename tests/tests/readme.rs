//! The repository README as a new user reads it: its two commands are the
//! ones the project runs, and its sample output is what the first prints.

use kinematics_gen::Spec;
use kinematics_gen::emit::text;

fn readme() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../README.md")).unwrap()
}

/// The fenced block after `marker`, without its fences.
fn block_after(doc: &str, marker: &str) -> String {
    let rest = &doc[doc.find(marker).expect("the marker is in the README")..];
    let start = rest.find("```text\n").expect("a text block follows") + "```text\n".len();
    let end = rest[start..].find("```").expect("the block ends");
    rest[start..start + end].to_owned()
}

#[test]
fn the_two_commands_are_the_ones_the_project_runs() {
    let readme = readme();
    assert!(readme.contains("\ncargo run -p kinematics-gen -- 3-2-1 body "));
    assert!(readme.contains("\ncargo test --workspace "));
    let ci = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../.ci/run")).unwrap();
    assert!(
        ci.lines().any(|l| l.trim() == "cargo test --workspace"),
        "{ci}"
    );
}

/// Each paragraph of the abridged sample is a paragraph of the real output,
/// in the same order (`kinematics-gen`'s own tests check that the command
/// prints `text::table`).
#[test]
fn the_sample_output_is_what_the_first_command_prints() {
    let sample = block_after(&readme(), "The first prints");
    let k = kinematics_gen::derive(&"3-2-1 body".parse::<Spec>().unwrap());
    let real = text::table(&k);
    let real: Vec<&str> = real.split("\n\n").map(str::trim_end).collect();
    let mut from = 0;
    for paragraph in sample.split("\n\n").map(str::trim_end) {
        let at = real[from..]
            .iter()
            .position(|p| *p == paragraph)
            .unwrap_or_else(|| panic!("not in the output, in order:\n{paragraph}"));
        from += at + 1;
    }
    assert_eq!(sample.split("\n\n").count(), 4);
}
