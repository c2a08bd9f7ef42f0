//! `kinematics-gen SPEC...`: prints the formula table of a rotation sequence,
//! e.g. `kinematics-gen 3-2-1 body`, or of all 24 with `--all`.

use kinematics_gen::Sequence;
use std::process::ExitCode;

const USAGE: &str =
    "usage: kinematics-gen AXES FRAME   (e.g. 3-2-1 body, zyx intrinsic, 1-2-3 space)
       kinematics-gen --all             (all 24 sequences)
       kinematics-gen --list            (their names)";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        None | Some("-h" | "--help") => {
            println!("{USAGE}");
            ExitCode::SUCCESS
        }
        Some("--list") => {
            for s in Sequence::all() {
                println!("{s}");
            }
            ExitCode::SUCCESS
        }
        Some("--all") => {
            let tables: Vec<String> = Sequence::all().map(|s| s.derive().table()).collect();
            println!("{}", tables.join("\n"));
            ExitCode::SUCCESS
        }
        Some(_) => match args.join(" ").parse::<Sequence>() {
            Ok(seq) => {
                print!("{}", seq.derive().table());
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("error: {e}\n\n{USAGE}");
                ExitCode::from(2)
            }
        },
    }
}
