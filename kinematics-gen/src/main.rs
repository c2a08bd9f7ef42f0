//! `kinematics-gen`: the formulas of any rotation sequence, for people and
//! for other languages. See `--help`.

use clap::{Parser, ValueEnum};
use kinematics_gen::emit::{c, figure, json, latex, markdown, python, rust, text};
use kinematics_gen::{Kinematics, Quantity, Sequence};
use std::process::ExitCode;
use std::time::Instant;

/// Closed-form rigid-body kinematics of rotation sequences.
///
/// Prints the rotation matrix, the angular-velocity maps, the inverse rate
/// maps and the angular acceleration of a sequence, derived exactly. Angles
/// (θ1, θ2, θ3) are in order of application; base_to_body is Kamman's [R]
/// (body components = [R] · base components).
#[derive(Parser)]
#[command(
    name = "kinematics-gen",
    version,
    after_help = "Examples:\n  \
        kinematics-gen 3-2-1 body                  the formula table of body 3-2-1\n  \
        kinematics-gen zyx intrinsic --quantity rates\n  \
        kinematics-gen 3-1-3 space --format latex  LaTeX align blocks\n  \
        kinematics-gen --all --format c > kinematics.h\n  \
        kinematics-gen 1-2-3 body --figure frames.svg --angles 30,20,10\n  \
        kinematics-gen --list"
)]
struct Args {
    /// The sequence: axes (3-2-1, x-y-z, ZYX) then frame (body, intrinsic, space, extrinsic)
    spec: Vec<String>,
    /// Output format
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Which quantities to print
    #[arg(long, value_enum, default_value_t = Which::All)]
    quantity: Which,
    /// Which rotation matrix to print
    #[arg(long, value_enum, default_value_t = MatrixChoice::BaseToBody)]
    matrix: MatrixChoice,
    /// All 24 sequences
    #[arg(long, conflicts_with = "spec")]
    all: bool,
    /// List the 24 sequences and exit
    #[arg(long)]
    list: bool,
    /// Print operation counts and derivation time instead of formulas
    #[arg(long)]
    stats: bool,
    /// Write an SVG figure of the frames to this file
    #[arg(long, value_name = "FILE")]
    figure: Option<std::path::PathBuf>,
    /// Angles for the figure, in degrees
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, default_values_t = [30.0, 20.0, 10.0])]
    angles: Vec<f64>,
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Format {
    Text,
    Latex,
    Markdown,
    Rust,
    C,
    Python,
    Json,
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Which {
    Matrix,
    Omega,
    Rates,
    OmegaDot,
    All,
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum MatrixChoice {
    BaseToBody,
    BodyToBase,
}

impl Args {
    /// The quantities to print: code and JSON get the omega maps and both
    /// matrices with `all`, the human formats the table's choice.
    fn quantities(&self) -> Vec<Quantity> {
        let matrix = match self.matrix {
            MatrixChoice::BaseToBody => Quantity::BaseToBody,
            MatrixChoice::BodyToBase => Quantity::BodyToBase,
        };
        let code = matches!(self.format, Format::C | Format::Python | Format::Json);
        match self.quantity {
            Which::Matrix => vec![matrix],
            Which::Omega if code => vec![
                Quantity::OmegaMapBody,
                Quantity::OmegaMapBase,
                Quantity::OmegaBody,
                Quantity::OmegaBase,
            ],
            Which::Omega => vec![Quantity::OmegaBody, Quantity::OmegaBase],
            Which::Rates => vec![Quantity::RatesFromOmegaBody, Quantity::RatesFromOmegaBase],
            Which::OmegaDot => vec![Quantity::OmegaDotBody, Quantity::OmegaDotBase],
            Which::All if code && self.matrix == MatrixChoice::BaseToBody => Quantity::ALL.to_vec(),
            Which::All => {
                let mut t = text::TABLE.to_vec();
                t[0] = matrix;
                t
            }
        }
    }
}

/// A spec error as rustc shows a macro error: the message, the spec, and a
/// caret under the offending characters.
fn report(spec: &str, error: syn::Error) -> String {
    let mut out = String::new();
    for e in error {
        let (start, end) = (e.span().start().column, e.span().end().column);
        let width = if end > start {
            end - start
        } else {
            spec.chars().count().max(1)
        };
        let start = if end > start { start } else { 0 };
        out.push_str(&format!(
            "error: {e}\n  |\n  | {spec}\n  | {}{}\n",
            " ".repeat(start),
            "^".repeat(width)
        ));
    }
    out
}

fn stats(ks: &[(Kinematics, f64)]) -> String {
    let mut s =
        String::from("sequence     quantity                 mul  add  neg  div  sin_cos  ops\n");
    for (k, micros) in ks {
        for q in Quantity::ALL {
            let n = q.op_count(k);
            s.push_str(&format!(
                "{:<12} {:<23} {:>4} {:>4} {:>4} {:>4} {:>8} {:>4}\n",
                k.sequence.to_string(),
                q.name(),
                n.mul,
                n.add,
                n.neg,
                n.div,
                n.sin_cos,
                n.arithmetic()
            ));
        }
        s.push_str(&format!(
            "{:<12} derived in {micros:.0} µs\n",
            k.sequence.to_string()
        ));
    }
    s
}

fn main() -> ExitCode {
    let args = Args::parse();
    if args.list {
        for s in Sequence::all() {
            println!("{s}");
        }
        return ExitCode::SUCCESS;
    }
    let sequences: Vec<Sequence> = if args.all {
        Sequence::all().collect()
    } else if args.spec.is_empty() {
        eprintln!("error: name a sequence (for example `3-2-1 body`) or pass --all; see --help");
        return ExitCode::from(2);
    } else {
        let words = args.spec.join(" ");
        match words.parse() {
            Ok(s) => vec![s],
            Err(e) => {
                let shown = kinematics_gen::sequence::canonical_spec(&words);
                eprint!("{}", report(&shown, e));
                eprintln!(
                    "\nvalid: axes such as 3-2-1, x-y-z or ZYX, then body, intrinsic, space or extrinsic"
                );
                return ExitCode::from(2);
            }
        }
    };
    let timed: Vec<(Kinematics, f64)> = sequences
        .iter()
        .map(|s| {
            let t = Instant::now();
            let k = s.derive();
            (k, t.elapsed().as_secs_f64() * 1e6)
        })
        .collect();
    if let Some(path) = &args.figure {
        let [t1, t2, t3] = args.angles[..] else {
            eprintln!("error: --angles takes three numbers, such as 30,20,10");
            return ExitCode::from(2);
        };
        if let Err(e) = svg::save(path, &figure::figure(&sequences[0], [t1, t2, t3])) {
            eprintln!("error: cannot write {}: {e}", path.display());
            return ExitCode::FAILURE;
        }
        return ExitCode::SUCCESS;
    }
    if args.stats {
        print!("{}", stats(&timed));
        return ExitCode::SUCCESS;
    }
    let ks: Vec<Kinematics> = timed.into_iter().map(|(k, _)| k).collect();
    let qs = args.quantities();
    let out = match args.format {
        Format::Text => ks
            .iter()
            .map(|k| text::sections(k, &qs))
            .collect::<Vec<_>>()
            .join("\n"),
        Format::Latex => ks
            .iter()
            .map(|k| latex::document(k, &qs))
            .collect::<Vec<_>>()
            .join("\n"),
        Format::Markdown => markdown::document(&ks, &qs),
        Format::Rust => ks.iter().map(rust::pretty).collect::<Vec<_>>().join("\n"),
        Format::C => c::header(&ks, &qs),
        Format::Python => python::module(&ks, &qs),
        Format::Json => json::document(&ks, &qs) + "\n",
    };
    print!("{out}");
    ExitCode::SUCCESS
}
