//! The `kinematics-gen` command line as a library function, so that tests
//! (and the fuzzing of its argument parser) can run it without a process:
//! [`run`] takes the arguments and two writers and returns the exit code.

use crate::derivation::Kinematics;
use crate::emit::{c, figure, json, latex, markdown, python, rust, text};
use clap::{Parser, ValueEnum};
use kinematics_spec::Quantity;
use kinematics_spec::Spec;
use kinematics_spec::{Frame, ParseSpecError};
use std::io::Write;
use std::time::Instant;

/// Closed-form rigid-body kinematics of rotation sequences.
///
/// Prints the rotation matrix, the angular-velocity maps, the inverse rate
/// maps and the angular acceleration of a sequence, derived exactly. Angles
/// (θ1, θ2, θ3) are in order of application; base_to_body is Kamman's [R]
/// (body components = [R] · base components). The formulas take angles in
/// radians, as the kinematics crate does; only --angles, for the figure, is
/// in degrees.
#[derive(Parser)]
#[command(
    name = "kinematics-gen",
    version,
    after_help = "Examples:\n  \
        kinematics-gen 3-2-1 body                  the formula table of body 3-2-1\n  \
        kinematics-gen zyx intrinsic --quantity rates\n  \
        kinematics-gen 3-2-1 body --quantity supplementary  angles from [R], quaternion, Jacobians\n  \
        kinematics-gen 3-1-3 space --format latex  LaTeX align blocks\n  \
        kinematics-gen --all --format c > kinematics.h\n  \
        kinematics-gen 1-2-3 body --figure frames.svg --angles 30,20,10\n  \
        kinematics-gen --list"
)]
struct Args {
    /// The sequence: axes (3-2-1, x-y-z, ZYX) and frame (body, intrinsic, space, extrinsic), as `seq!` reads them
    spec: Vec<String>,
    /// Output format [default: text]
    #[arg(long, value_enum)]
    format: Option<Format>,
    /// Which quantities to print [default: all]
    #[arg(long, value_enum)]
    quantity: Option<Which>,
    /// Which rotation matrix to print, with --quantity matrix or all [default: base-to-body]
    #[arg(long, value_enum)]
    matrix: Option<MatrixChoice>,
    /// All 24 sequences
    #[arg(long, conflicts_with = "spec")]
    all: bool,
    /// A serial chain instead of a sequence, in the language of `chain!`:
    /// "Rz(q1) Tz(0.333) Rx(-90°) Rz(q2)" or DH rows "DH(theta=q1, d=0.1, alpha=90°)"
    #[arg(
        long,
        value_name = "CHAIN",
        conflicts_with_all = ["spec", "all", "list", "figure", "quantity", "matrix", "stats"]
    )]
    chain: Option<String>,
    /// List the 24 sequences and exit
    #[arg(long)]
    list: bool,
    /// Print operation counts and derivation time instead of formulas (text only)
    #[arg(long)]
    stats: bool,
    /// Write an SVG figure of one sequence's frames to this file
    #[arg(long, value_name = "FILE")]
    figure: Option<std::path::PathBuf>,
    /// The figure's angles θ1,θ2,θ3 in degrees, comma-separated [default: 30,20,10]
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "DEGREES"
    )]
    angles: Option<Vec<f64>>,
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
    /// Euler parameters, matrix rate, Jacobians and second-order inverse
    /// (in text, after the recipe that reads the angles back from [R])
    Supplementary,
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum MatrixChoice {
    BaseToBody,
    BodyToBase,
}

impl Args {
    fn format(&self) -> Format {
        self.format.unwrap_or(Format::Text)
    }

    fn quantity(&self) -> Which {
        self.quantity.unwrap_or(Which::All)
    }

    /// The quantities to print: code and JSON get the omega maps and both
    /// matrices with `all`, the human formats the table's choice.
    fn quantities(&self) -> Vec<Quantity> {
        let chosen = self.matrix.unwrap_or(MatrixChoice::BaseToBody);
        let matrix = match chosen {
            MatrixChoice::BaseToBody => Quantity::BaseToBody,
            MatrixChoice::BodyToBase => Quantity::BodyToBase,
        };
        let code = matches!(self.format(), Format::C | Format::Python | Format::Json);
        match self.quantity() {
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
            Which::All if code && self.matrix.is_none() => Quantity::MAPS.to_vec(),
            Which::All => {
                let mut t = text::TABLE.to_vec();
                t[0] = matrix;
                t
            }
            Which::Supplementary => Quantity::SUPPLEMENTARY.to_vec(),
        }
    }

    /// Refuses a combination of flags of which one would be ignored, or
    /// would do something other than it says, naming the conflict.
    fn check(&self) -> Result<(), String> {
        let format = self.format.map(|f| {
            f.to_possible_value()
                .expect("every format has a name")
                .get_name()
                .to_owned()
        });
        if self.list {
            let others = !self.spec.is_empty()
                || self.all
                || self.format.is_some()
                || self.quantity.is_some()
                || self.matrix.is_some()
                || self.stats
                || self.figure.is_some()
                || self.angles.is_some();
            if others {
                return Err("--list prints the 24 sequences and takes no other argument".into());
            }
            return Ok(());
        }
        if let Some(angles) = &self.angles {
            let finite = angles.iter().all(|a| a.is_finite());
            if angles.len() != 3 || !finite {
                return Err(format!(
                    "--angles takes three finite numbers in degrees separated by commas, \
                     such as --angles 30,20,10 (got {})",
                    angles
                        .iter()
                        .map(f64::to_string)
                        .collect::<Vec<_>>()
                        .join(",")
                ));
            }
            if self.figure.is_none() {
                return Err("--angles sets the angles of the figure; add --figure FILE".into());
            }
        }
        if self.figure.is_some() {
            if self.all {
                return Err("--figure draws one sequence; name it instead of --all".into());
            }
            let ignored = [
                (format.is_some(), "--format"),
                (self.quantity.is_some(), "--quantity"),
                (self.matrix.is_some(), "--matrix"),
                (self.stats, "--stats"),
            ];
            if let Some((_, flag)) = ignored.iter().find(|(given, _)| *given) {
                return Err(format!(
                    "--figure writes an SVG drawing of the frames; {flag} does not apply to it"
                ));
            }
        }
        if self.stats {
            if let Some(f) = format.as_deref().filter(|f| *f != "text") {
                return Err(format!(
                    "--stats prints a text table; for counts in another form, --format json \
                     gives each quantity's under \"ops\" (not --format {f} with --stats)"
                ));
            }
            if self.quantity.is_some() || self.matrix.is_some() {
                return Err(
                    "--stats counts every generated quantity; --quantity and --matrix do not apply"
                        .into(),
                );
            }
        }
        if let (Some(_), Some(which)) = (self.matrix, self.quantity)
            && !matches!(which, Which::Matrix | Which::All)
        {
            let name = which
                .to_possible_value()
                .expect("every quantity has a name");
            return Err(format!(
                "--matrix picks the rotation matrix, but --quantity {} prints none; \
                 use --quantity matrix or all",
                name.get_name()
            ));
        }
        if self.quantity == Some(Which::Supplementary) && self.format() == Format::Rust {
            return Err(
                "--format rust prints the whole generated type, supplementary methods \
                 included; drop --quantity"
                    .into(),
            );
        }
        Ok(())
    }
}

/// A spec error as rustc shows a macro error: the message, the spec, and a
/// caret under the offending characters (under all of it when something is
/// missing at the end).
fn report(spec: &str, error: &ParseSpecError) -> String {
    format!(
        "error: {error}\n  |\n  | {spec}\n  | {}\n",
        underline(spec, error.range())
    )
}

/// Spaces and carets under the characters of `range` in `text`, or under all
/// of it when the range is empty (something is missing at the end), so that
/// the carets never reach past the text.
fn underline(text: &str, range: core::ops::Range<usize>) -> String {
    let columns = |bytes: &str| bytes.chars().count();
    let (start, width) = if range.is_empty() {
        (0, columns(text).max(1))
    } else {
        (columns(&text[..range.start]), columns(&text[range]))
    };
    format!("{}{}", " ".repeat(start), "^".repeat(width))
}

fn stats(ks: &[(Kinematics, f64)]) -> String {
    let mut s =
        String::from("sequence     quantity                    mul  add  neg  div  sin_cos  ops\n");
    for (k, micros) in ks {
        for q in Quantity::ALL {
            let n = k.op_count(q);
            s.push_str(&format!(
                "{:<12} {:<26} {:>4} {:>4} {:>4} {:>4} {:>8} {:>4}\n",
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

/// Runs the command with `args` (the first is the program name), writing
/// the output to `out` and messages to `err`; returns the exit code: 0, 1 when
/// a file cannot be written or output fails, 2 for bad arguments or a bad spec.
pub fn run<I, S>(args: I, out: &mut dyn Write, err: &mut dyn Write) -> u8
where
    I: IntoIterator<Item = S>,
    S: Into<std::ffi::OsString> + Clone,
{
    let args = match Args::try_parse_from(args) {
        Ok(args) => args,
        Err(e) => {
            let _ = if e.use_stderr() {
                write!(err, "{}", e.render())
            } else {
                write!(out, "{}", e.render())
            };
            return u8::try_from(e.exit_code()).unwrap_or(2);
        }
    };
    if let Err(message) = args.check() {
        let _ = writeln!(err, "error: {message}");
        return 2;
    }
    match execute(&args, out) {
        Ok(()) => 0,
        Err(Failure::Usage(message)) => {
            let _ = write!(err, "{message}");
            2
        }
        Err(Failure::Io(message)) => {
            let _ = writeln!(err, "error: {message}");
            1
        }
    }
}

enum Failure {
    Usage(String),
    Io(String),
}

fn io(e: std::io::Error) -> Failure {
    Failure::Io(e.to_string())
}

fn execute(args: &Args, out: &mut dyn Write) -> Result<(), Failure> {
    if let Some(chain) = &args.chain {
        return write!(out, "{}", chain_output(chain, args.format())?).map_err(io);
    }
    if args.list {
        for s in Spec::all() {
            writeln!(out, "{s}").map_err(io)?;
        }
        return Ok(());
    }
    let sequences: Vec<Spec> = if args.all {
        Spec::all().collect()
    } else if args.spec.is_empty() {
        return Err(Failure::Usage(
            "error: name a sequence (for example `3-2-1 body`) or pass --all; see --help\n".into(),
        ));
    } else {
        let words = args.spec.join(" ");
        match words.parse() {
            Ok(s) => vec![s],
            Err(e) => {
                return Err(Failure::Usage(format!(
                    "{}\nvalid: axes such as 3-2-1, x-y-z or ZYX, and {}\n",
                    report(&words, &e),
                    frame_words()
                )));
            }
        }
    };
    let timed: Vec<(Kinematics, f64)> = sequences
        .iter()
        .map(|s| {
            let t = Instant::now();
            let k = crate::derivation::derive(s);
            (k, t.elapsed().as_secs_f64() * 1e6)
        })
        .collect();
    if let Some(path) = &args.figure {
        let degrees = match args.angles.as_deref() {
            Some(&[t1, t2, t3]) => [t1, t2, t3],
            _ => [30.0, 20.0, 10.0],
        };
        return svg::save(path, &figure::figure(&sequences[0], degrees))
            .map_err(|e| Failure::Io(format!("cannot write {}: {e}", path.display())));
    }
    if args.stats {
        return write!(out, "{}", stats(&timed)).map_err(io);
    }
    let ks: Vec<Kinematics> = timed.into_iter().map(|(k, _)| k).collect();
    if args.quantity() == Which::Supplementary && args.format() == Format::Text {
        let tables: Vec<String> = ks.iter().map(text::supplementary).collect();
        return write!(out, "{}", tables.join("\n")).map_err(io);
    }
    let qs = args.quantities();
    let text = match args.format() {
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
    write!(out, "{text}").map_err(io)
}

/// A chain's table (text) or its generated type (rust).
fn chain_output(spec: &str, format: Format) -> Result<String, Failure> {
    let chain: kinematics_spec::chain::Chain =
        spec.parse()
            .map_err(|e: kinematics_spec::chain::ParseChainError| {
                Failure::Usage(format!(
                    "error: {e}\n  {spec}\n  {}\n",
                    underline(spec, e.range())
                ))
            })?;
    let k = crate::chain::derive::derive(&chain);
    match format {
        Format::Text => Ok(crate::emit::chain_table::table(&k)),
        Format::Rust => Ok(rust::chain::pretty(&k)),
        Format::Python => Ok(crate::emit::chain_code::python(&k)),
        Format::C => Ok(crate::emit::chain_code::c(&k)),
        Format::Latex => Ok(latex::chain(&k)),
        Format::Markdown => Ok(markdown::chain(&k)),
        Format::Json => Ok(json::chain(&k)),
    }
}

/// Every frame word of the spec language, as a list: "body, intrinsic, space
/// or extrinsic".
fn frame_words() -> String {
    let words: Vec<&str> = Frame::ALL.iter().flat_map(|f| f.words()).copied().collect();
    match words.split_last() {
        Some((last, [])) => (*last).to_string(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}
