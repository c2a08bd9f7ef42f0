//! What a rotation sequence is, independent of how it was written: three axes
//! and a frame, checked. Every later stage of the engine takes this form.

use crate::{At, Frame, Problem, SingularFactor, grammar};
use alloc::string::String;
use core::fmt;
use core::ops::Range;
use core::str::FromStr;

/// A validated rotation sequence: the axes are 1, 2, 3 (x, y, z) and no two
/// consecutive axes are equal.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Spec {
    axes: [u8; 3],
    frame: Frame,
}

impl Spec {
    /// The 12 axis patterns: 6 asymmetric (Tait–Bryan), then 6 symmetric
    /// (proper Euler).
    pub const PATTERNS: [[u8; 3]; 12] = [
        [1, 2, 3],
        [1, 3, 2],
        [2, 1, 3],
        [2, 3, 1],
        [3, 1, 2],
        [3, 2, 1],
        [1, 2, 1],
        [1, 3, 1],
        [2, 1, 2],
        [2, 3, 2],
        [3, 1, 3],
        [3, 2, 3],
    ];

    /// Checks the axes and builds the sequence. The error is
    /// [`Problem::AxisOutOfRange`] or [`Problem::RepeatedAxis`], with the
    /// 0-based position of the offending axis.
    ///
    /// ```
    /// use kinematics_spec::{Frame, Problem, Spec};
    /// let s = Spec::new([3, 2, 1], Frame::Body).unwrap();
    /// assert_eq!(s.to_string(), "body 3-2-1");
    /// assert_eq!(
    ///     Spec::new([3, 3, 1], Frame::Body),
    ///     Err(Problem::RepeatedAxis { position: 1, axis: 3 })
    /// );
    /// ```
    pub const fn new(axes: [u8; 3], frame: Frame) -> Result<Spec, Problem> {
        let mut position = 0;
        while position < 3 {
            let axis = axes[position];
            if axis < 1 || axis > 3 {
                return Err(Problem::AxisOutOfRange { position, axis });
            }
            if position > 0 && axes[position - 1] == axis {
                return Err(Problem::RepeatedAxis { position, axis });
            }
            position += 1;
        }
        Ok(Spec { axes, frame })
    }

    /// All 24 sequences, the one list of them: the 12 patterns body-fixed,
    /// then space-fixed. The runtime's `Sequence` has one variant per entry,
    /// in this order.
    pub const ALL: [Spec; 24] = {
        let mut all = [Spec {
            axes: [1, 2, 3],
            frame: Frame::Body,
        }; 24];
        let mut i = 0;
        while i < 24 {
            all[i] = Spec {
                axes: Spec::PATTERNS[i % 12],
                frame: if i < 12 { Frame::Body } else { Frame::Space },
            };
            i += 1;
        }
        all
    };

    /// All 24 sequences, in the order of [`Spec::ALL`].
    pub fn all() -> impl Iterator<Item = Spec> {
        Spec::ALL.into_iter()
    }

    /// The position in [`Spec::ALL`].
    pub const fn index(&self) -> usize {
        let mut pattern = 0;
        // Every validated spec's axes are one of the patterns.
        while pattern < 11 && !same(Spec::PATTERNS[pattern], self.axes) {
            pattern += 1;
        }
        match self.frame {
            Frame::Body => pattern,
            Frame::Space => 12 + pattern,
        }
    }

    /// The sequence in words, `"body 3-2-1"`, as [`Display`](fmt::Display)
    /// writes it, as a `&'static str`.
    pub const fn name(&self) -> &'static str {
        let bytes = &NAMES[self.index()];
        let len = match self.frame {
            Frame::Body => 10,
            Frame::Space => 11,
        };
        match core::str::from_utf8(bytes.split_at(len).0) {
            Ok(name) => name,
            Err(_) => "",
        }
    }

    /// The sign ε of the permutation (first axis, second axis, the axis
    /// neither of them is): +1 when the second axis follows the first
    /// cyclically (1→2, 2→3, 3→1), −1 otherwise. For an asymmetric sequence
    /// it is the sign of the permutation of its axes; the extraction
    /// formulas and the gimbal-lock rule carry it.
    pub const fn parity(&self) -> i8 {
        let [a, b, _] = self.axes;
        if (b + 3 - a) % 3 == 1 { 1 } else { -1 }
    }

    /// The axes, 1-based, in order of application.
    pub const fn axes(&self) -> [u8; 3] {
        self.axes
    }

    /// Body- or space-fixed.
    pub const fn frame(&self) -> Frame {
        self.frame
    }

    /// Whether the first and last axes coincide (proper Euler angles, such as
    /// 3-1-3).
    pub const fn is_symmetric(&self) -> bool {
        self.axes[0] == self.axes[2]
    }

    /// The factor the rate maps divide by: `sin θ2` for symmetric sequences,
    /// `cos θ2` for the others. This is the one place that rule is written;
    /// the runtime reads it through `SINGULAR_FACTOR` and
    /// `Sequence::singular_factor`.
    pub const fn singular_factor(&self) -> SingularFactor {
        if self.is_symmetric() {
            SingularFactor::SinTheta2
        } else {
            SingularFactor::CosTheta2
        }
    }

    /// The type name the runtime crate gives this sequence, e.g. `Body321`.
    pub fn type_name(&self) -> String {
        let [a, b, c] = self.axes;
        let frame = match self.frame {
            Frame::Body => "Body",
            Frame::Space => "Space",
        };
        alloc::format!("{frame}{a}{b}{c}")
    }

    /// The same rotation as the other kind of sequence: space A-B-C is body
    /// C-B-A with the angles reversed, and the other way round.
    pub const fn mirror(&self) -> Spec {
        let [a, b, c] = self.axes;
        Spec {
            axes: [c, b, a],
            frame: self.frame.other(),
        }
    }
}

/// Whether two axis triples are equal, in a `const fn`.
const fn same(x: [u8; 3], y: [u8; 3]) -> bool {
    x[0] == y[0] && x[1] == y[1] && x[2] == y[2]
}

/// The names of [`Spec::ALL`] as bytes, `"body 3-2-1"` padded to the length
/// of `"space 3-2-1"`: what [`Spec::name`] reads.
const NAMES: [[u8; 11]; 24] = {
    let mut names = [[b' '; 11]; 24];
    let mut i = 0;
    while i < 24 {
        let spec = Spec::ALL[i];
        let (word, at): (&[u8], usize) = match spec.frame {
            Frame::Body => (b"body ", 5),
            Frame::Space => (b"space ", 6),
        };
        let mut j = 0;
        while j < at {
            names[i][j] = word[j];
            j += 1;
        }
        let mut k = 0;
        while k < 3 {
            names[i][at + 2 * k] = b'0' + spec.axes[k];
            if k < 2 {
                names[i][at + 2 * k + 1] = b'-';
            }
            k += 1;
        }
        i += 1;
    }
    names
};

/// `"body 3-2-1"`, which [`Spec::from_str`] reads back.
impl fmt::Display for Spec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [a, b, c] = self.axes;
        write!(f, "{} {a}-{b}-{c}", self.frame.name())
    }
}

/// Why a string is not a spec: the [`Problem`] and the bytes of the input it
/// concerns (empty at the end of the input, when something is missing).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseSpecError {
    problem: Problem,
    range: Range<usize>,
}

impl ParseSpecError {
    /// What is wrong.
    pub fn problem(&self) -> &Problem {
        &self.problem
    }

    /// The byte range of the offending word in the input; `len..len` when
    /// the input ended too soon.
    pub fn range(&self) -> Range<usize> {
        self.range.clone()
    }
}

impl fmt::Display for ParseSpecError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.problem.fmt(f)
    }
}

impl core::error::Error for ParseSpecError {}

impl Spec {
    /// The sequence of a SciPy `Rotation.from_euler` string: three axis
    /// letters, uppercase intrinsic (body), lowercase extrinsic (space), mixed
    /// case refused, as SciPy does.
    ///
    /// ```
    /// use kinematics_spec::Spec;
    /// assert_eq!(Spec::from_scipy("ZYX").unwrap().to_string(), "body 3-2-1");
    /// assert_eq!(Spec::from_scipy("xyz").unwrap().to_string(), "space 1-2-3");
    /// assert!(Spec::from_scipy("Zyx").is_err());
    /// ```
    ///
    /// # Errors
    /// A string that is not three letters of one case, or that repeats an
    /// axis twice in a row.
    pub fn from_scipy(s: &str) -> Result<Spec, ParseSpecError> {
        let frame = if s.len() == 3 && s.chars().all(|c| "XYZ".contains(c)) {
            Frame::Body
        } else if s.len() == 3 && s.chars().all(|c| "xyz".contains(c)) {
            Frame::Space
        } else {
            return Err(whole(s, Problem::NotScipy { word: s.into() }));
        };
        letters(s, frame)
    }

    /// The sequence of a transforms3d axes string (`euler2mat(ai, aj, ak,
    /// axes)`): `s` static axes (space), `r` rotating axes (body), then three
    /// of `x`, `y`, `z` in order of application: `"sxyz"` is space 1-2-3,
    /// `"rzyx"` body 3-2-1.
    ///
    /// ```
    /// use kinematics_spec::Spec;
    /// assert_eq!(Spec::from_transforms3d("rzyx").unwrap().to_string(), "body 3-2-1");
    /// assert_eq!(Spec::from_transforms3d("sxyz").unwrap().to_string(), "space 1-2-3");
    /// ```
    ///
    /// # Errors
    /// A string that is not `s` or `r` and three axis letters, or that
    /// repeats an axis twice in a row.
    pub fn from_transforms3d(s: &str) -> Result<Spec, ParseSpecError> {
        let frame = match s.as_bytes().first() {
            Some(b's') => Frame::Space,
            Some(b'r') => Frame::Body,
            _ => return Err(whole(s, Problem::NotTransforms3d { word: s.into() })),
        };
        let axes = &s[1..];
        if axes.len() != 3 || !axes.chars().all(|c| "xyz".contains(c)) {
            return Err(whole(s, Problem::NotTransforms3d { word: s.into() }));
        }
        letters(axes, frame)
    }
}

/// A problem with the whole of `s`.
fn whole(s: &str, problem: Problem) -> ParseSpecError {
    ParseSpecError {
        problem,
        range: 0..s.len(),
    }
}

/// The spec of three axis letters (any case) in `frame`.
fn letters(s: &str, frame: Frame) -> Result<Spec, ParseSpecError> {
    let mut axes = [0u8; 3];
    for (a, c) in axes.iter_mut().zip(s.chars()) {
        *a = match c.to_ascii_lowercase() {
            'x' => 1,
            'y' => 2,
            _ => 3,
        };
    }
    Spec::new(axes, frame).map_err(|problem| whole(s, problem))
}

/// Reads the language of the [crate docs](crate): `"3-2-1 body"`,
/// `"zyx, intrinsic"`, `"space 1-2-3"`, `"313 Body"`.
impl FromStr for Spec {
    type Err = ParseSpecError;

    fn from_str(s: &str) -> Result<Spec, ParseSpecError> {
        let (lexemes, ranges): (alloc::vec::Vec<_>, alloc::vec::Vec<_>) =
            grammar::lex(s).into_iter().unzip();
        grammar::parse(&lexemes).map_err(|e| ParseSpecError {
            range: match e.at {
                At::Lexeme(i) => ranges[i].clone(),
                At::End => s.len()..s.len(),
            },
            problem: e.problem,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::string::ToString;
    use alloc::vec::Vec;

    #[test]
    fn the_list_indexes_names_and_parities() {
        for (i, s) in Spec::all().enumerate() {
            assert_eq!(s.index(), i);
            assert_eq!(s.name(), s.to_string());
            assert_eq!(Spec::ALL[i], s);
            assert_eq!(s.mirror().mirror(), s);
            assert_eq!(s.mirror().index() % 12 == i % 12, s.is_symmetric());
        }
        let p = |axes, frame| Spec::new(axes, frame).unwrap().parity();
        assert_eq!(p([1, 2, 3], Frame::Body), 1);
        assert_eq!(p([3, 1, 2], Frame::Space), 1);
        assert_eq!(p([3, 2, 1], Frame::Body), -1);
        assert_eq!(p([1, 3, 2], Frame::Body), -1);
        assert_eq!(p([3, 1, 3], Frame::Body), 1);
        assert_eq!(p([3, 2, 3], Frame::Body), -1);
        assert_eq!(
            Spec::new([2, 3, 2], Frame::Space).unwrap().name(),
            "space 2-3-2"
        );
    }

    #[test]
    fn all_has_24_distinct_valid_sequences() {
        let all: Vec<_> = Spec::all().collect();
        assert_eq!(all.len(), 24);
        let mut names: Vec<_> = all.iter().map(|s| s.type_name()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), 24);
        assert_eq!(all.iter().filter(|s| s.is_symmetric()).count(), 12);
        for s in all {
            assert_eq!(Spec::new(s.axes(), s.frame()), Ok(s));
            assert_eq!(s.mirror().mirror(), s);
            assert_ne!(s.mirror(), s);
            assert_eq!(s.to_string().parse::<Spec>(), Ok(s));
        }
    }

    /// SciPy's and transforms3d's spellings of all 24, and what each
    /// refuses with its own message rather than as letters read anyway.
    #[test]
    fn peer_spellings_for_all_24() {
        for s in Spec::all() {
            let letters: String = s
                .axes()
                .iter()
                .map(|&a| ['x', 'y', 'z'][usize::from(a) - 1])
                .collect();
            let (scipy, t3d) = match s.frame() {
                Frame::Body => (letters.to_ascii_uppercase(), alloc::format!("r{letters}")),
                Frame::Space => (letters.clone(), alloc::format!("s{letters}")),
            };
            assert_eq!(Spec::from_scipy(&scipy).unwrap(), s, "{scipy}");
            assert_eq!(Spec::from_transforms3d(&t3d).unwrap(), s, "{t3d}");
        }
        let says = |e: ParseSpecError, part: &str| {
            assert!(e.to_string().contains(part), "{e}");
            assert_eq!(e.range.start, 0);
        };
        for bad in ["Zyx", "abc", "ZY", "ZYXZ", ""] {
            says(Spec::from_scipy(bad).unwrap_err(), "a SciPy sequence is");
        }
        for bad in ["zyx", "qxyz", "rzy", "rZYX", "szyxx", ""] {
            says(
                Spec::from_transforms3d(bad).unwrap_err(),
                "a transforms3d axes string is",
            );
        }
        says(
            Spec::from_scipy("ZZY").unwrap_err(),
            "rotates twice about axis 3",
        );
        says(
            Spec::from_transforms3d("rxxy").unwrap_err(),
            "rotates twice about axis 1",
        );
    }

    #[test]
    fn new_locates_the_axis() {
        assert_eq!(
            Spec::new([1, 4, 2], Frame::Space),
            Err(Problem::AxisOutOfRange {
                position: 1,
                axis: 4
            })
        );
        assert_eq!(
            Spec::new([0, 2, 1], Frame::Space),
            Err(Problem::AxisOutOfRange {
                position: 0,
                axis: 0
            })
        );
        assert_eq!(
            Spec::new([1, 2, 2], Frame::Body),
            Err(Problem::RepeatedAxis {
                position: 2,
                axis: 2
            })
        );
        assert_eq!(
            Spec::new([0, 2, 1], Frame::Body).unwrap_err().to_string(),
            "axis must be 1, 2 or 3 (or x, y, z), not 0"
        );
    }

    #[test]
    fn the_singular_factor_follows_symmetry() {
        let body = |axes| Spec::new(axes, Frame::Body).unwrap();
        assert_eq!(body([3, 1, 3]).singular_factor(), SingularFactor::SinTheta2);
        assert_eq!(body([3, 2, 1]).singular_factor(), SingularFactor::CosTheta2);
        assert_eq!(body([1, 2, 1]).singular_factor().condition(), "sin θ2 = 0");
        assert_eq!(body([1, 2, 3]).singular_factor().to_string(), "cos θ2");
        assert_eq!(body([3, 2, 1]).mirror().to_string(), "space 1-2-3");
        assert_eq!(body([3, 2, 1]).type_name(), "Body321");
        assert_eq!(body([3, 2, 1]).mirror().type_name(), "Space123");
    }

    #[test]
    fn errors_point_at_bytes() {
        let at = |s: &str| s.parse::<Spec>().unwrap_err().range();
        assert_eq!(at("3-2-1 bdy"), 6..9);
        assert_eq!(at("3-2-1"), 5..5);
        assert_eq!(at("x-w-z space"), 2..3);
        assert_eq!(at("θ-2-1 body"), 0..2);
        assert_eq!(at("3-2-1 body extra"), 11..16);
        assert_eq!(at("3-2- body"), 5..9);
    }
}
