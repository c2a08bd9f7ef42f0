//! The grammar of the [crate docs](crate), on lexemes: each reader of a spec
//! turns its input (a string, or the macro's tokens) into [`Lexeme`]s, and
//! [`parse`] does the rest, so every reader gives the same verdict.

use crate::{Frame, Problem, Spec};
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use alloc::{format, vec};
use core::ops::Range;

/// One unit of a written spec.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Lexeme {
    /// A run of letters, digits and underscores: `3`, `zyx`, `body`, `3u8`.
    Word(String),
    /// `-`.
    Dash,
    /// `,`.
    Comma,
    /// Any other single character, as written: `.`, `"`, `(`.
    Other(String),
}

impl Lexeme {
    /// The lexeme as written.
    pub fn text(&self) -> &str {
        match self {
            Lexeme::Word(t) | Lexeme::Other(t) => t,
            Lexeme::Dash => "-",
            Lexeme::Comma => ",",
        }
    }
}

/// Where a [`Problem`] is: at one lexeme (its index), or at the end of the
/// input, when something is missing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum At {
    /// The lexeme at this index.
    Lexeme(usize),
    /// After the last lexeme.
    End,
}

/// A [`Problem`] and where it is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    /// Where.
    pub at: At,
    /// What.
    pub problem: Problem,
}

/// Splits a string into lexemes with their byte ranges. Whitespace separates
/// words and is dropped.
///
/// ```
/// use kinematics_spec::{Lexeme, lex};
/// let words: Vec<Lexeme> = lex("3-2-1 body").into_iter().map(|(l, _)| l).collect();
/// assert_eq!(words[..2], [Lexeme::Word("3".into()), Lexeme::Dash]);
/// assert_eq!(lex("zyx, space")[2].1, 5..10);
/// ```
pub fn lex(s: &str) -> Vec<(Lexeme, Range<usize>)> {
    let word = |c: char| c.is_alphanumeric() || c == '_';
    let mut out = Vec::new();
    let mut chars = s.char_indices().peekable();
    while let Some((start, c)) = chars.next() {
        let mut end = start + c.len_utf8();
        let lexeme = match c {
            c if c.is_whitespace() => continue,
            '-' => Lexeme::Dash,
            ',' => Lexeme::Comma,
            c if word(c) => {
                while let Some(&(i, d)) = chars.peek() {
                    if !word(d) {
                        break;
                    }
                    end = i + d.len_utf8();
                    chars.next();
                }
                Lexeme::Word(s[start..end].to_string())
            }
            _ => Lexeme::Other(s[start..end].to_string()),
        };
        out.push((lexeme, start..end));
    }
    out
}

/// Parses a spec, or says what is wrong and where; a spec written as SciPy
/// or transforms3d write theirs gets a message naming the right spelling.
pub fn parse(lexemes: &[Lexeme]) -> Result<Spec, Error> {
    parse_spec(lexemes).map_err(|e| peer_spelling(lexemes, e))
}

/// A bare `ZYX` or `xyz` (SciPy's case rule) missing its frame, or a
/// transforms3d `rzyx` read as four axes: the message that says so.
fn peer_spelling(lexemes: &[Lexeme], e: Error) -> Error {
    let xyz = |w: &str| w.len() == 3 && w.chars().all(|c| "xyzXYZ".contains(c));
    match (&e.problem, lexemes) {
        (Problem::MissingFrame, [Lexeme::Word(w)]) if xyz(w) => {
            let upper = w.chars().all(|c| c.is_ascii_uppercase());
            let lower = w.chars().all(|c| c.is_ascii_lowercase());
            if upper || lower {
                return Error {
                    at: e.at,
                    problem: Problem::ScipyAxes {
                        axes: w.clone(),
                        intrinsic: upper,
                    },
                };
            }
            e
        }
        (Problem::AxisCount { word, count: 4 }, _)
            if word.starts_with(['r', 's']) && xyz(&word[1..]) =>
        {
            Error {
                at: e.at,
                problem: Problem::Transforms3dAxes {
                    word: word.clone(),
                    rotating: word.starts_with('r'),
                },
            }
        }
        _ => e,
    }
}

fn parse_spec(lexemes: &[Lexeme]) -> Result<Spec, Error> {
    if lexemes.is_empty() {
        return Err(Error {
            at: At::End,
            problem: Problem::Empty,
        });
    }
    let mut p = Cursor { lexemes, next: 0 };
    let frame_first = matches!(&lexemes[0], Lexeme::Word(w) if reads_as_frame(w));
    let (axes, frame) = if frame_first {
        let frame = p.frame()?;
        p.comma();
        (p.axes()?, frame)
    } else {
        let axes = p.axes()?;
        p.comma();
        (axes, p.frame()?)
    };
    p.comma();
    if let Some(found) = p.peek() {
        return Err(p.error(Problem::Trailing {
            found: found.text().to_string(),
        }));
    }
    Ok(Spec::new(axes, frame).expect("Cursor::axes checked the axes"))
}

/// Reads lexemes left to right.
struct Cursor<'a> {
    lexemes: &'a [Lexeme],
    next: usize,
}

impl<'a> Cursor<'a> {
    fn peek(&self) -> Option<&Lexeme> {
        self.lexemes.get(self.next)
    }

    fn here(&self) -> At {
        if self.next < self.lexemes.len() {
            At::Lexeme(self.next)
        } else {
            At::End
        }
    }

    fn error(&self, problem: Problem) -> Error {
        Error {
            at: self.here(),
            problem,
        }
    }

    fn found(&self) -> Option<String> {
        self.peek().map(|l| l.text().to_string())
    }

    fn eat(&mut self, lexeme: &Lexeme) -> bool {
        let hit = self.peek() == Some(lexeme);
        self.next += usize::from(hit);
        hit
    }

    fn comma(&mut self) {
        self.eat(&Lexeme::Comma);
    }

    /// One word, or `None` (not consumed) if something else is next.
    fn word(&mut self) -> Option<(&'a str, usize)> {
        let at = self.next;
        match self.lexemes.get(at) {
            Some(Lexeme::Word(w)) => {
                self.next += 1;
                Some((w, at))
            }
            _ => None,
        }
    }

    /// `A-B-C` or `ABC`, each axis checked, consecutive axes different.
    fn axes(&mut self) -> Result<[u8; 3], Error> {
        let Some((first, start)) = self.word() else {
            return Err(self.error(Problem::ExpectedAxes {
                found: self.found(),
            }));
        };
        let suffixed = |w: &str| {
            w.starts_with(|c: char| c.is_ascii_digit()) && w.contains(char::is_alphabetic)
        };
        if suffixed(first) {
            return Err(Error {
                at: At::Lexeme(start),
                problem: Problem::Suffixed {
                    word: first.to_string(),
                },
            });
        }
        let count = first.chars().count();
        let (chars, at, dashed): (Vec<char>, Vec<usize>, bool) = match count {
            3 => (first.chars().collect(), vec![start; 3], false),
            1 => {
                let (mut chars, mut at) = (vec![first.chars().next().unwrap_or('?')], vec![start]);
                while chars.len() < 3 {
                    if !self.eat(&Lexeme::Dash) {
                        return Err(self.error(Problem::MissingDash { found: chars.len() }));
                    }
                    let Some((w, i)) = self.word() else {
                        return Err(self.error(Problem::ExpectedAxis {
                            found: self.found(),
                        }));
                    };
                    let problem = match w.chars().count() {
                        _ if suffixed(w) => Some(Problem::Suffixed {
                            word: w.to_string(),
                        }),
                        1 => None,
                        2 if chars.len() == 1 => Some(Problem::MixedSeparators),
                        _ => Some(Problem::NotOneAxis {
                            word: w.to_string(),
                        }),
                    };
                    if let Some(problem) = problem {
                        return Err(Error {
                            at: At::Lexeme(i),
                            problem,
                        });
                    }
                    chars.extend(w.chars());
                    at.push(i);
                }
                (chars, at, true)
            }
            _ => {
                let problem = if count == 2 && self.peek() == Some(&Lexeme::Dash) {
                    Problem::MixedSeparators
                } else {
                    Problem::AxisCount {
                        word: first.to_string(),
                        count,
                    }
                };
                return Err(Error {
                    at: At::Lexeme(start),
                    problem,
                });
            }
        };
        let error = |position: usize, problem| Error {
            at: At::Lexeme(at[position]),
            problem,
        };
        let mut values = [0u8; 3];
        for (position, &c) in chars.iter().enumerate() {
            values[position] = axis_value(c).ok_or_else(|| {
                let suggestion = suggest_axes(&chars, position, dashed);
                error(
                    position,
                    Problem::BadAxis {
                        letter: c.is_alphabetic(),
                        suggestion,
                    },
                )
            })?;
        }
        if let Some(position) = chars
            .iter()
            .position(|c| c.is_ascii_digit() != chars[0].is_ascii_digit())
        {
            return Err(error(position, Problem::MixedAxes));
        }
        if self.peek() == Some(&Lexeme::Dash) {
            return Err(self.error(Problem::TooManyAxes));
        }
        match Spec::new(values, Frame::Body) {
            Ok(_) => Ok(values),
            Err(
                problem @ (Problem::RepeatedAxis { position, .. }
                | Problem::AxisOutOfRange { position, .. }),
            ) => Err(error(position, problem)),
            Err(problem) => Err(error(0, problem)),
        }
    }

    fn frame(&mut self) -> Result<Frame, Error> {
        let Some((word, at)) = self.word() else {
            return Err(self.error(match self.found() {
                None => Problem::MissingFrame,
                Some(found) => Problem::ExpectedFrame { found },
            }));
        };
        frame_word(word).ok_or_else(|| Error {
            at: At::Lexeme(at),
            problem: Problem::UnknownFrame {
                word: word.to_string(),
                suggestion: suggest_frame(word),
            },
        })
    }
}

/// The frame words, in the order suggestions prefer them.
/// Every frame word with its frame, from [`Frame::words`].
fn frame_words() -> impl Iterator<Item = (&'static str, Frame)> {
    Frame::ALL
        .into_iter()
        .flat_map(|frame| frame.words().iter().map(move |w| (*w, frame)))
}

fn frame_word(word: &str) -> Option<Frame> {
    frame_words()
        .find(|(name, _)| name.eq_ignore_ascii_case(word))
        .map(|(_, frame)| frame)
}

/// Whether a first word is meant as the frame: a frame word, or a plausible
/// misspelling of one. No axes are such a misspelling: a word of one or three
/// of `123xyz` is at least three edits from `body` and five from the others,
/// past [`suggest_frame`]'s bound.
fn reads_as_frame(word: &str) -> bool {
    frame_word(word).is_some() || suggest_frame(word).is_some()
}

fn axis_value(c: char) -> Option<u8> {
    match c.to_ascii_lowercase() {
        '1' | 'x' => Some(1),
        '2' | 'y' => Some(2),
        '3' | 'z' => Some(3),
        _ => None,
    }
}

/// The valid specs that differ from `chars` only at position `bad`, written
/// as the user wrote the others (case, digits or letters, dashes); `None`
/// unless the other two are valid axes of one kind.
fn suggest_axes(chars: &[char], bad: usize, dashed: bool) -> Option<String> {
    let others: Vec<char> = (0..3).filter(|i| *i != bad).map(|i| chars[i]).collect();
    let letters = others.iter().all(|c| c.is_ascii_alphabetic());
    let digits = others.iter().all(|c| c.is_ascii_digit());
    if !(letters || digits) || others.iter().any(|c| axis_value(*c).is_none()) {
        return None;
    }
    let upper = others.iter().all(|c| c.is_ascii_uppercase());
    let write = |v: u8| match (letters, upper) {
        (false, _) => char::from(b'0' + v),
        (true, false) => char::from(b'w' + v),
        (true, true) => char::from(b'W' + v),
    };
    let value = |i: usize| chars.get(i).copied().and_then(axis_value);
    let (left, right) = (bad.checked_sub(1).and_then(value), value(bad + 1));
    let candidates: Vec<String> = (1..=3u8)
        .filter(|v| left != Some(*v) && right != Some(*v))
        .map(|v| {
            let spec: Vec<String> = (0..3)
                .map(|i| if i == bad { write(v) } else { chars[i] }.to_string())
                .collect();
            format!("`{}`", spec.join(if dashed { "-" } else { "" }))
        })
        .collect();
    // Three axes less at most two distinct neighbours leave at least one.
    Some(candidates.join(" or "))
}

/// The frame word closest to `word`, if it is a plausible misspelling.
fn suggest_frame(word: &str) -> Option<&'static str> {
    let word = word.to_lowercase();
    frame_words()
        .map(|(name, _)| (edit_distance(&word, name), name))
        .filter(|(d, name)| *d <= name.len() / 3 + 1)
        .min()
        .map(|(_, name)| name)
}

/// Levenshtein distance.
pub(crate) fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn error(s: &str) -> String {
        s.parse::<Spec>().unwrap_err().to_string()
    }

    #[test]
    fn suggestions_keep_the_writing() {
        let bad_digit = "axis must be 1, 2 or 3 (or x, y, z)";
        let bad_letter = "axis must be x, y or z (or 1, 2, 3)";
        assert_eq!(
            error("3-4-1 body"),
            format!("{bad_digit}; did you mean `3-2-1`?")
        );
        assert_eq!(
            error("x-w-z body"),
            format!("{bad_letter}; did you mean `x-y-z`?")
        );
        assert_eq!(
            error("ZYW body"),
            format!("{bad_letter}; did you mean `ZYX` or `ZYZ`?")
        );
        assert_eq!(
            error("3-0-3 body"),
            format!("{bad_digit}; did you mean `3-1-3` or `3-2-3`?")
        );
        assert_eq!(error("w-w-z body"), bad_letter);
        assert_eq!(error("3-y-w body"), bad_letter);
        assert_eq!(
            error("3u8 body"),
            "an axis is a plain digit 1, 2 or 3, without a suffix: not `3u8`"
        );
        assert_eq!(
            error("3-2-1u8 body"),
            "an axis is a plain digit 1, 2 or 3, without a suffix: not `1u8`"
        );
        assert_eq!(
            error("32 body"),
            "a rotation sequence has three axes, such as `3-2-1` or `zyx`; `32` has 2 characters"
        );
        let mixed =
            "write a dash between every two axes (`3-2-1`) or none (`321`), not between some";
        assert_eq!(error("32-1 body"), mixed);
        assert_eq!(error("3-21 body"), mixed);
        assert_eq!(
            error("3-2-13 body"),
            "each axis between dashes is one digit or letter, not `13`"
        );
        assert_eq!(
            error("3-y-1 body"),
            "write the axes all as digits (`3-2-1`) or all as letters (`z-y-x`), not mixed"
        );
    }

    /// A peer library's spelling gets the message that names it: SciPy's
    /// three letters of one case without a frame, transforms3d's `r` or `s`
    /// before three letters. Mixed case, digits, or `r`/`s` before anything
    /// else get the plain message.
    #[test]
    fn peer_spellings_get_their_own_message() {
        assert!(error("ZYX").contains("SciPy reads uppercase `ZYX` as intrinsic"));
        assert!(error("xyz").contains("SciPy reads lowercase `xyz` as extrinsic"));
        assert!(
            error("rzyx").contains("transforms3d axes string (rotating axes): write `zyx body`")
        );
        assert!(error("sxyz").contains("(static axes): write `xyz space`"));
        for plain in ["Zyx", "321", "r321", "sabc", "qxyz", "rzy"] {
            let e = error(plain);
            assert!(
                !e.contains("SciPy") && !e.contains("transforms3d"),
                "{plain}: {e}"
            );
        }
    }

    #[test]
    fn frame_suggestions() {
        assert_eq!(
            error("3-2-1 bdoy"),
            "unknown frame `bdoy`: expected `body` (or `intrinsic`) or `space` (or `extrinsic`); did you mean `body`?"
        );
        assert!(error("3-2-1 extrinsik").ends_with("did you mean `extrinsic`?"));
        assert!(error("3-2-1 intrnsc").ends_with("did you mean `intrinsic`?"));
        assert!(error("bdy 3-2-1").ends_with("did you mean `body`?"));
        assert!(!error("3-2-1 fixed").contains("did you mean"));
    }

    #[test]
    fn no_axes_read_as_a_misspelt_frame() {
        let axes = ['1', '2', '3', 'x', 'y', 'z', 'X', 'Y', 'Z'];
        for a in axes {
            assert!(!reads_as_frame(&a.to_string()));
            for b in axes {
                for c in axes {
                    assert!(!reads_as_frame(&format!("{a}{b}{c}")), "{a}{b}{c}");
                }
            }
        }
        assert!(reads_as_frame("bdy") && reads_as_frame("Body") && !reads_as_frame("3-2"));
    }

    #[test]
    fn edit_distances() {
        assert_eq!(edit_distance("body", "body"), 0);
        assert_eq!(edit_distance("bdoy", "body"), 2);
        assert_eq!(edit_distance("", "space"), 5);
        assert_eq!(edit_distance("spac", "space"), 1);
        assert_eq!(edit_distance("abc", ""), 3);
    }

    #[test]
    fn lexing_keeps_byte_ranges() {
        let l = lex(" 3 -θ,\"x");
        let texts: Vec<(&str, Range<usize>)> =
            l.iter().map(|(l, r)| (l.text(), r.clone())).collect();
        assert_eq!(
            texts,
            [
                ("3", 1..2),
                ("-", 3..4),
                ("θ", 4..6),
                (",", 6..7),
                ("\"", 7..8),
                ("x", 8..9)
            ]
        );
    }
}
