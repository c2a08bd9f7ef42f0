//! The grammar of the [module docs](super), on a string: a small lexer (words,
//! numbers, punctuation, each with its byte range) and a recursive-descent
//! reader that checks each rule at the token that breaks it.

use super::{Chain, ChainProblem, Factor, Joint, JointRef, Motion, Value};
use crate::grammar::edit_distance;
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use core::ops::Range;

type Failure = (ChainProblem, Range<usize>);

#[derive(Clone, Debug, PartialEq)]
enum Token {
    Word(String),
    Number(String),
    Punct(char),
}

impl Token {
    fn text(&self) -> String {
        match self {
            Token::Word(w) | Token::Number(w) => w.clone(),
            Token::Punct(c) => c.to_string(),
        }
    }
}

fn lex(s: &str) -> Vec<(Token, Range<usize>)> {
    let mut out = Vec::new();
    let bytes: Vec<(usize, char)> = s.char_indices().collect();
    let mut i = 0;
    let end_of = |k: usize| bytes.get(k).map_or(s.len(), |&(b, _)| b);
    while i < bytes.len() {
        let (start, c) = bytes[i];
        let digit_at = |k: usize| bytes.get(k).is_some_and(|&(_, c)| c.is_ascii_digit());
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_digit() || (c == '.' && digit_at(i + 1)) {
            let mut j = i;
            while j < bytes.len() && (bytes[j].1.is_ascii_digit() || bytes[j].1 == '.') {
                j += 1;
            }
            // An exponent, only where digits follow it (`90deg` keeps its unit).
            if j < bytes.len() && matches!(bytes[j].1, 'e' | 'E') {
                let sign =
                    usize::from(bytes.get(j + 1).is_some_and(|&(_, c)| c == '+' || c == '-'));
                if digit_at(j + 1 + sign) {
                    j += 1 + sign;
                    while digit_at(j) {
                        j += 1;
                    }
                }
            }
            out.push((
                Token::Number(s[start..end_of(j)].to_string()),
                start..end_of(j),
            ));
            i = j;
        } else if c.is_alphabetic() || c == '_' {
            let mut j = i;
            while j < bytes.len() && (bytes[j].1.is_alphanumeric() || bytes[j].1 == '_') {
                j += 1;
            }
            out.push((
                Token::Word(s[start..end_of(j)].to_string()),
                start..end_of(j),
            ));
            i = j;
        } else {
            out.push((Token::Punct(c), start..end_of(i + 1)));
            i += 1;
        }
    }
    out
}

const FACTORS: [&str; 8] = ["Rx", "Ry", "Rz", "Tx", "Ty", "Tz", "DH", "MDH"];
const PARAMETERS: [(&str, &str); 6] = [
    ("theta", "theta"),
    ("θ", "theta"),
    ("d", "d"),
    ("a", "a"),
    ("alpha", "alpha"),
    ("α", "alpha"),
];

fn closest(word: &str, choices: impl Iterator<Item = &'static str>) -> Option<&'static str> {
    let lower = word.to_lowercase();
    choices
        .map(|c| (edit_distance(&lower, &c.to_lowercase()), c))
        .filter(|(d, c)| *d <= c.chars().count() / 3 + 1)
        .min()
        .map(|(_, c)| c)
}

/// Reads a chain, or says what is wrong and where.
pub(super) fn parse(s: &str) -> Result<Chain, Failure> {
    let tokens = lex(s);
    let mut p = Reader {
        tokens: &tokens,
        next: 0,
        len: s.len(),
        chain: Chain {
            factors: Vec::new(),
            joints: Vec::new(),
            dimensions: Vec::new(),
            links: Vec::new(),
        },
    };
    if tokens.is_empty() {
        return Err((ChainProblem::Empty, s.len()..s.len()));
    }
    let mut first = true;
    while p.peek().is_some() {
        if !first && p.eat('*') && p.peek().is_none() {
            return p.fail(ChainProblem::ExpectedFactor {
                found: "the end".into(),
            });
        }
        first = false;
        p.factor()?;
    }
    if p.chain.joints.is_empty() {
        return Err((ChainProblem::NoJoint, 0..s.len()));
    }
    Ok(p.chain)
}

/// The words Rust reserves, which cannot name a field of the generated type.
const KEYWORDS: [&str; 52] = [
    "Self", "abstract", "as", "async", "await", "become", "box", "break", "const", "continue",
    "crate", "do", "dyn", "else", "enum", "extern", "false", "final", "fn", "for", "gen", "if",
    "impl", "in", "let", "loop", "macro", "match", "mod", "move", "mut", "override", "priv", "pub",
    "ref", "return", "self", "static", "struct", "super", "trait", "true", "try", "type", "typeof",
    "union", "unsafe", "unsized", "use", "virtual", "where", "while",
];

/// Whether `word` can name a dimension: an ASCII identifier, not a keyword
/// (nor `_`, `yield` or `deg`/`rad`, the units).
fn valid_name(word: &str) -> bool {
    let mut chars = word.chars();
    let first = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_');
    first
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
        && word != "_"
        && !KEYWORDS.contains(&word)
        && !["yield", "deg", "rad"].contains(&word)
}

/// The state of one DH row being read: its parameters, as factors.
struct Row {
    theta: Value,
    d: Value,
    a: Value,
    alpha: Value,
    seen: [bool; 4],
    joint: Option<Joint>,
}

struct Reader<'a> {
    tokens: &'a [(Token, Range<usize>)],
    next: usize,
    len: usize,
    chain: Chain,
}

impl Reader<'_> {
    fn peek(&self) -> Option<&Token> {
        self.tokens.get(self.next).map(|(t, _)| t)
    }

    fn range(&self) -> Range<usize> {
        self.tokens
            .get(self.next)
            .map_or(self.len..self.len, |(_, r)| r.clone())
    }

    fn found(&self) -> Option<String> {
        self.peek().map(Token::text)
    }

    fn fail<T>(&self, problem: ChainProblem) -> Result<T, Failure> {
        Err((problem, self.range()))
    }

    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(&Token::Punct(c)) {
            self.next += 1;
            true
        } else {
            false
        }
    }

    fn factor(&mut self) -> Result<(), Failure> {
        let word = match self.peek() {
            Some(Token::Word(w)) => w.clone(),
            Some(t) => {
                return self.fail(ChainProblem::ExpectedFactor { found: t.text() });
            }
            None => return self.fail(ChainProblem::Empty),
        };
        let Some(&name) = FACTORS.iter().find(|f| **f == word) else {
            return self.fail(ChainProblem::UnknownFactor {
                suggestion: closest(&word, FACTORS.into_iter()),
                word,
            });
        };
        self.next += 1;
        if !self.eat('(') {
            return self.fail(ChainProblem::ExpectedOpen {
                factor: name.to_string(),
            });
        }
        match name {
            "DH" | "MDH" => self.row(name == "MDH"),
            _ => {
                let motion = if name.starts_with('R') {
                    Motion::Rotation
                } else {
                    Motion::Translation
                };
                let axis = usize::from(name.as_bytes()[1] - b'x');
                let value = self.value(motion)?;
                self.close()?;
                let joint = value.joint.is_some();
                self.chain.factors.push(Factor {
                    motion,
                    axis,
                    value,
                });
                if joint {
                    self.chain.links.push(self.chain.factors.len());
                }
                Ok(())
            }
        }
    }

    fn close(&mut self) -> Result<(), Failure> {
        if self.eat(')') {
            Ok(())
        } else {
            self.fail(ChainProblem::ExpectedClose {
                found: self.found(),
            })
        }
    }

    /// One DH row, after its `(`: named parameters, then the four factors in
    /// the row's convention, leaving out those that are identically zero.
    fn row(&mut self, modified: bool) -> Result<(), Failure> {
        let mut row = Row {
            theta: Value::default(),
            d: Value::default(),
            a: Value::default(),
            alpha: Value::default(),
            seen: [false; 4],
            joint: None,
        };
        loop {
            if self.eat(')') {
                break;
            }
            let word = match self.peek() {
                Some(Token::Word(w)) => w.clone(),
                _ => return self.fail(ChainProblem::UnnamedParameter),
            };
            let Some(&(_, name)) = PARAMETERS.iter().find(|(w, _)| *w == word) else {
                if self.tokens.get(self.next + 1).map(|(t, _)| t) != Some(&Token::Punct('=')) {
                    return self.fail(ChainProblem::UnnamedParameter);
                }
                return self.fail(ChainProblem::UnknownParameter {
                    suggestion: closest(&word, ["theta", "alpha"].into_iter()),
                    word,
                });
            };
            let slot = ["theta", "d", "a", "alpha"]
                .iter()
                .position(|n| *n == name)
                .expect("a parameter's canonical name");
            if row.seen[slot] {
                return self.fail(ChainProblem::RepeatedParameter { name });
            }
            row.seen[slot] = true;
            self.next += 1;
            if !self.eat('=') {
                return self.fail(ChainProblem::UnnamedParameter);
            }
            let motion = if slot == 0 || slot == 3 {
                Motion::Rotation
            } else {
                Motion::Translation
            };
            let start = self.next;
            let value = self.value(motion)?;
            if let Some(j) = value.joint {
                let at = self.joint_token(start, j.index);
                if slot >= 2 {
                    return Err((ChainProblem::JointInDhLength { parameter: name }, at));
                }
                if row.joint.is_some() {
                    return Err((ChainProblem::TwoJointsInRow, at));
                }
                row.joint = Some(self.chain.joints[j.index]);
            }
            *[&mut row.theta, &mut row.d, &mut row.a, &mut row.alpha][slot] = value;
            if !self.eat(',') {
                self.close()?;
                break;
            }
        }
        let f = |motion, axis, value| Factor {
            motion,
            axis,
            value,
        };
        let (r, t) = (Motion::Rotation, Motion::Translation);
        let factors = if modified {
            [
                f(r, 0, row.alpha),
                f(t, 0, row.a),
                f(r, 2, row.theta),
                f(t, 2, row.d),
            ]
        } else {
            [
                f(r, 2, row.theta),
                f(t, 2, row.d),
                f(t, 0, row.a),
                f(r, 0, row.alpha),
            ]
        };
        self.chain
            .factors
            .extend(factors.into_iter().filter(|f| !f.value.is_zero()));
        if row.joint.is_some() {
            self.chain.links.push(self.chain.factors.len());
        }
        Ok(())
    }

    /// The range of the token that wrote joint `index` in the value that
    /// started at token `start`.
    fn joint_token(&self, start: usize, index: usize) -> Range<usize> {
        let word = alloc::format!("q{}", index + 1);
        self.tokens[start..self.next]
            .iter()
            .find(|(t, _)| *t == Token::Word(word.clone()))
            .map_or(self.range(), |(_, r)| r.clone())
    }

    /// `["-"] term (("+" | "-") term)*`, checked for a `motion`.
    fn value(&mut self, motion: Motion) -> Result<Value, Failure> {
        let mut value = Value::default();
        let mut negated = self.eat('-');
        if !negated {
            self.eat('+');
        }
        loop {
            self.term(&mut value, negated, motion)?;
            if self.eat('+') {
                negated = false;
            } else if self.eat('-') {
                negated = true;
            } else {
                return Ok(value);
            }
        }
    }

    fn term(&mut self, value: &mut Value, negated: bool, motion: Motion) -> Result<(), Failure> {
        let sign = if negated { -1.0 } else { 1.0 };
        match self.peek().cloned() {
            Some(Token::Number(text)) => {
                let Ok(x) = text.parse::<f64>() else {
                    return self.fail(ChainProblem::BadNumber { word: text });
                };
                if !x.is_finite() {
                    return self.fail(ChainProblem::NotFinite { word: text });
                }
                self.next += 1;
                let unit = match self.peek() {
                    Some(Token::Punct('°')) => Some(true),
                    Some(Token::Word(w)) if w == "deg" => Some(true),
                    Some(Token::Word(w)) if w == "rad" => Some(false),
                    _ => None,
                };
                match (unit, motion) {
                    (Some(_), Motion::Translation) => {
                        return self.fail(ChainProblem::UnitOnLength);
                    }
                    (Some(true), Motion::Rotation) => {
                        self.next += 1;
                        value.constant.degrees += sign * x;
                    }
                    (Some(false), Motion::Rotation) => {
                        self.next += 1;
                        value.constant.plain += sign * x;
                    }
                    (None, _) => value.constant.plain += sign * x,
                }
                Ok(())
            }
            Some(Token::Word(word)) => {
                if let Some(number) = joint_number(&word) {
                    let Some(k) = number.filter(|k| *k >= 1) else {
                        return self.fail(ChainProblem::BadJoint { word });
                    };
                    if value.joint.is_some() {
                        return self.fail(ChainProblem::TwoJoints);
                    }
                    let expected = self.chain.joints.len() + 1;
                    if k < expected {
                        return self.fail(ChainProblem::RepeatedJoint { joint: k });
                    }
                    if k > expected {
                        return self.fail(ChainProblem::JointOrder { expected, found: k });
                    }
                    self.chain.joints.push(match motion {
                        Motion::Rotation => Joint::Revolute,
                        Motion::Translation => Joint::Prismatic,
                    });
                    value.joint = Some(JointRef {
                        index: k - 1,
                        negated,
                    });
                } else {
                    if !valid_name(&word) {
                        return self.fail(ChainProblem::BadName { word });
                    }
                    if motion == Motion::Rotation {
                        return self.fail(ChainProblem::DimensionInRotation { name: word });
                    }
                    let d = match self.chain.dimensions.iter().position(|n| *n == word) {
                        Some(d) => d,
                        None => {
                            self.chain.dimensions.push(word);
                            self.chain.dimensions.len() - 1
                        }
                    };
                    value.dimensions.push((d, negated));
                }
                self.next += 1;
                if matches!(self.peek(), Some(Token::Punct('°')))
                    || matches!(self.peek(), Some(Token::Word(w)) if w == "deg" || w == "rad")
                {
                    let name = self.tokens[self.next - 1].0.text();
                    return self.fail(ChainProblem::UnitOnName { name });
                }
                Ok(())
            }
            found => self.fail(ChainProblem::ExpectedTerm {
                found: found.map(|t| t.text()),
            }),
        }
    }
}

/// For a word `q…`: `Some(Some(k))` for `qK` with K a plain number, `Some(None)`
/// for `q` followed by digits that are no joint number (`q0`, `q01`), and
/// `None` for any other word (a named dimension).
fn joint_number(word: &str) -> Option<Option<usize>> {
    let digits = word.strip_prefix('q')?;
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    if digits.starts_with('0') {
        return Some(None);
    }
    Some(digits.parse().ok())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn error(s: &str) -> (String, Range<usize>) {
        let (p, r) = parse(s).unwrap_err();
        (p.to_string(), r)
    }

    #[test]
    fn lexing_keeps_numbers_units_and_ranges() {
        let t: Vec<_> = lex("Tz(1.5e-3) Rx(90deg) Rz(-q1+30°)")
            .into_iter()
            .map(|(t, r)| (t.text(), r))
            .collect();
        assert_eq!(t[2], ("1.5e-3".into(), 3..9));
        assert_eq!(t[6], ("90".into(), 14..16));
        assert_eq!(t[7], ("deg".into(), 16..19));
        assert_eq!(t.last().unwrap().0, ")");
        assert_eq!(t[t.len() - 2], ("°".into(), 30..32));
        // An exponent with either sign or none, a number that starts with its
        // point, a number that ends the input.
        let t = lex("1e+2 2E3 .5 7");
        let number = |s: &str| Token::Number(s.into());
        assert_eq!(
            t,
            [
                (number("1e+2"), 0..4),
                (number("2E3"), 5..8),
                (number(".5"), 9..11),
                (number("7"), 12..13)
            ]
        );
        // A lone point is punctuation, and a dangling exponent is a word.
        assert_eq!(
            lex(". 1e").into_iter().map(|(t, _)| t).collect::<Vec<_>>(),
            [Token::Punct('.'), number("1"), Token::Word("e".into())]
        );
    }

    #[test]
    fn every_rule_fails_on_its_token() {
        let cases: &[(&str, &str, Range<usize>)] = &[
            ("", "expected a chain", 0..0),
            ("rz(q1)", "did you mean `Rz`?", 0..2),
            ("Rw(q1)", "unknown factor `Rw`", 0..2),
            ("Rz q1", "expected `(` after `Rz`", 3..5),
            (
                "Rz(q1",
                "expected `)` to close the factor, found the end",
                5..5,
            ),
            ("Rz(q1 q2)", "found `q2`", 6..8),
            ("Rz()", "expected a number", 3..4),
            ("Tz(1.2.3)", "`1.2.3` is not a number", 3..8),
            ("Tz(1e999)", "not a finite number", 3..8),
            ("Rz(q0)", "`q0` is no joint variable", 3..5),
            ("Rz(q2)", "expected q1, found q2", 3..5),
            ("Rz(q1) Rz(q1)", "q1 is used twice", 10..12),
            ("Rz(q1 + q2)", "one joint variable at most", 8..10),
            ("Tz(0.3°)", "a unit of angle on a length", 6..8),
            (
                "Tz(a2 deg)",
                "not after `a2`: a named dimension is a length",
                6..9,
            ),
            ("Rz(a2)", "`a2` cannot be an angle", 3..5),
            ("DH(q1)", "name each DH parameter", 3..5),
            ("DH(theta=q1, alfa=0)", "did you mean `alpha`?", 13..17),
            ("DH(theta=q1, theta=0)", "`theta` is given twice", 13..18),
            ("DH(a=q1)", "not `a`", 5..7),
            ("DH(theta=q1, d=q2)", "one joint variable at most", 15..17),
            ("DH(theta=q1 d=0)", "expected `)`", 12..13),
            ("Rz(q1) * * Rz(q2)", "expected a factor", 9..10),
            ("Rz(q1) *", "expected a factor", 8..8),
            ("Tz(1) Rx(90°)", "has no joint variable", 0..14),
            ("Rz(q1°)", "go after numbers, not after `q1`", 5..7),
            ("Rz(q1) Tx(type)", "`type` cannot name a length", 10..14),
            ("Rz(q1) Tx(_)", "`_` cannot name a length", 10..11),
            ("Rz(q1) Tx(a²)", "`a²` cannot name a length", 10..13),
            ("Rz(q1) Tx(é1)", "`é1` cannot name a length", 10..13),
            (
                "Rz(q1) Rx(1 b)",
                "expected `)` to close the factor, found `b`",
                12..13,
            ),
        ];
        for (s, message, range) in cases {
            let (m, r) = error(s);
            assert!(m.contains(message), "{s}: {m}");
            assert_eq!(&r, range, "{s}: {m}");
        }
        // A suggestion only within a third of the name's length, plus one:
        // `Rot` is two edits from `Rz`, one too many for a two-letter name.
        assert!(!error("Rot(q1)").0.contains("did you mean"));
        assert!(error("RRz(q1)").0.contains("did you mean `Rz`?"));
        // `q` and `qa` are names, not joints; a leading `+` is read once.
        let named: Chain = parse("Rz(+q1 + 1) Tx(_a + b_2 - q + qa)").unwrap();
        assert_eq!(named.dimensions(), ["_a", "b_2", "q", "qa"]);
        assert_eq!(named.to_string(), "Rz(q1 + 1) Tx(_a + b_2 - q + qa)");
        assert!(error("Rz(-+q1)").0.contains("expected a number"));
        // A zero value is written `0`, not `-0`.
        assert_eq!(parse("Rz(q1) Tz(0)").unwrap().to_string(), "Rz(q1) Tz(0)");
    }

    #[test]
    fn dh_rows_expand_to_their_factors() {
        let dh: Chain = parse("DH(θ=q1 + 90°, d=0.1, a=a1, α=-90°) DH(d=q2)").unwrap();
        assert_eq!(
            dh.to_string(),
            "Rz(q1 + 90°) Tz(0.1) Tx(a1) Rx(-90°) Tz(q2)"
        );
        assert_eq!(dh.joints(), [Joint::Revolute, Joint::Prismatic]);
        assert_eq!(dh.links(), [4, 5]);
        let mdh: Chain = parse("MDH(alpha=-90°, a=a1, theta=q1, d=0.1) MDH(d=-q2 + 1)").unwrap();
        assert_eq!(
            mdh.to_string(),
            "Rx(-90°) Tx(a1) Rz(q1) Tz(0.1) Tz(-q2 + 1)"
        );
        assert_eq!(mdh.links(), [4, 5]);
        let ets: Chain = parse("Rz(q1) * Tx(1) Ry(-q2 - 1.5 rad) Tx(-a - b)").unwrap();
        assert_eq!(ets.to_string(), "Rz(q1) Tx(1) Ry(-q2 - 1.5) Tx(-a - b)");
        assert_eq!(ets.links(), [1, 3]);
        assert_eq!(ets.joint_factor(1), 2);
        let again: Chain = parse(&ets.to_string()).unwrap();
        assert_eq!(again, ets);
    }
}
