//! `kinematics-gen`: the formulas of any rotation sequence, for people and
//! for other languages. See `--help`; the command itself is
//! [`kinematics_gen::cli::run`].

use std::process::ExitCode;

fn main() -> ExitCode {
    let code = kinematics_gen::cli::run(
        std::env::args_os(),
        &mut std::io::stdout().lock(),
        &mut std::io::stderr().lock(),
    );
    ExitCode::from(code)
}
