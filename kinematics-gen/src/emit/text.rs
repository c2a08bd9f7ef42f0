//! The human printer: textbook notation as in Kamman's tables (`C1S2C3 + S1S3`,
//! `θ̇1`, `θ̈2`, `ω3`, `Sk = sin θk`, `Ck = cos θk`), with the base
//! components of ω and ω̇ written `Ω3`, `Ω̇3`. Factors are written side by
//! side, trigonometric factors first in angle order, then rates,
//! accelerations and ω components; terms with a denominator are grouped over
//! it. `Poly::from_str` reads this notation back.

use super::layout::{Notation, layout};
use crate::derivation::Kinematics;
use crate::poly::{Index, Poly, Var};
use crate::recipe::{Entry, Term};
use kinematics_spec::{Along, Frame, Quantity, Shape, Spec};

/// Kamman's notation, in plain Unicode text.
pub(crate) struct Text;

impl Notation for Text {
    fn factor(&self, v: Var, e: i8) -> String {
        if e == 1 {
            symbol(v)
        } else {
            format!("{}^{e}", symbol(v))
        }
    }

    fn separator(&self) -> &'static str {
        ""
    }

    fn quotient(
        &self,
        front: &str,
        numerator: &str,
        grouped: bool,
        denominator: &str,
        product: bool,
    ) -> String {
        let denominator = if product {
            format!("({denominator})")
        } else {
            denominator.to_owned()
        };
        if grouped {
            format!("{front}({numerator})/{denominator}")
        } else {
            format!("{front}{numerator}/{denominator}")
        }
    }
}

/// Prints a polynomial in textbook notation.
///
/// ```
/// use kinematics_gen::{Poly, emit::text};
/// let p: Poly = "ω1 + (S2S3ω2 + S2C3ω3)/C2".parse().unwrap();
/// assert_eq!(text::poly(&p), "ω1 + S2(S3ω2 + C3ω3)/C2");
/// ```
pub fn poly(p: &Poly) -> String {
    layout(p, &Text)
}

/// [`poly`] with the term order `order` (a matrix's, see [`matrix`]).
#[cfg(feature = "cli")]
pub(crate) fn poly_in(p: &Poly, order: super::layout::Order) -> String {
    super::layout::layout_in(p, &Text, order)
}

/// The textbook tables are this printer's.
impl Kinematics {
    /// The textbook table of every quantity.
    pub fn table(&self) -> String {
        table(self)
    }
}

/// A polynomial in this notation, which [`Poly::from_str`](std::str::FromStr)
/// reads back.
impl std::fmt::Display for Poly {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&poly(self))
    }
}

/// The symbol's name: `S1`, `C2`, `θ̇3`, `θ̈1`, `ω2`, `Ω2`. The half angles
/// are written `Sk`, `Ck` too, under a heading that says so, as the
/// references write the Euler parameters.
pub(crate) fn symbol(v: Var) -> String {
    let k = v.index();
    match v {
        Var::Sin(_) | Var::HalfSin(_) => format!("S{k}"),
        Var::Cos(_) | Var::HalfCos(_) => format!("C{k}"),
        Var::Rate(_) => format!("θ\u{307}{k}"),
        Var::Accel(_) => format!("θ\u{308}{k}"),
        Var::Omega(Along::Body, _) => format!("ω{k}"),
        Var::OmegaDot(Along::Body, _) => format!("ω\u{307}{k}"),
        Var::Omega(Along::Base, _) => format!("Ω{k}"),
        Var::OmegaDot(Along::Base, _) => format!("Ω\u{307}{k}"),
    }
}

/// A matrix as aligned rows in brackets, one line a row.
pub(crate) fn matrix(m: &[[Poly; 3]; 3]) -> String {
    let mut out = String::new();
    let cells = super::layout::matrix(m, &Text);
    let width: Vec<usize> = (0..3)
        .map(|j| {
            cells
                .iter()
                .map(|r| r[j].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    for row in &cells {
        out.push_str("  [ ");
        for (j, cell) in row.iter().enumerate() {
            let pad = width[j] - cell.chars().count();
            out.push_str(cell);
            if j < 2 {
                out.push_str(&" ".repeat(pad + 3));
            } else {
                out.push_str(&" ".repeat(pad));
            }
        }
        out.push_str(" ]\n");
    }
    out
}

/// How the sequence applies its angles, in words.
pub fn description(seq: &Spec) -> String {
    let [a, b, c] = seq.axes();
    match seq.frame() {
        Frame::Body => format!(
            "θ1 about base axis {a}, then θ2 about the once-rotated axis {b}, then θ3 about the body axis {c}"
        ),
        Frame::Space => format!(
            "θ1 about base axis {a}, then θ2 about base axis {b}, then θ3 about base axis {c}"
        ),
    }
}

/// The quantities a table shows by default, in order.
pub const TABLE: [Quantity; 7] = [
    Quantity::BaseToBody,
    Quantity::OmegaBody,
    Quantity::OmegaBase,
    Quantity::RatesFromOmegaBody,
    Quantity::RatesFromOmegaBase,
    Quantity::OmegaDotBody,
    Quantity::OmegaDotBase,
];

/// What a section is headed with: the method, and what it gives
/// ([`Quantity::heading`]).
pub fn heading(q: Quantity) -> String {
    q.heading()
}

/// One quantity: its heading, then its matrix, matrices or numbered
/// components.
pub fn section(q: Quantity, k: &Kinematics) -> String {
    let outputs = k.outputs(q);
    let block = |o: &[Poly]| {
        matrix(&std::array::from_fn(|i| {
            std::array::from_fn(|j| o[3 * i + j].clone())
        }))
    };
    let body = match q.shape() {
        Shape::Matrix(_) => block(&outputs),
        Shape::Partials(_) => (0..3)
            .map(|i| format!("  ∂/∂θ{}:\n{}", i + 1, block(&outputs[9 * i..9 * i + 9])))
            .collect(),
        Shape::Vector(c) => (0..3)
            .map(|i| {
                format!(
                    "  {} = {}\n",
                    symbol(Var::component(c, Index::new(i))),
                    poly(&outputs[i])
                )
            })
            .collect(),
        Shape::Quaternion => (0..4)
            .map(|i| format!("  q{i} = {}\n", poly(&outputs[i])))
            .collect(),
    };
    format!("{}:\n{body}", heading(q))
}

/// The recipe that reads the angles back from `[R]`, in words and formulas, on
/// its entries `Rij`.
pub(crate) fn recipe(k: &Kinematics) -> String {
    let r = &k.angle_recipe;
    let entry = |e: Entry| {
        let name = format!("R{}{}", e.row + 1, e.col + 1);
        if e.sign < 0 { format!("-{name}") } else { name }
    };
    let combination = |terms: &[Term]| {
        let parts: Vec<(bool, String)> = terms
            .iter()
            .map(|t| {
                let (mono, c) = t
                    .coefficient
                    .terms()
                    .next()
                    .expect("a coefficient is a single term");
                let factor = poly(&Poly::term(mono.clone(), 1));
                let factor = if factor == "1" { String::new() } else { factor };
                let e = format!("{factor}{}", entry(Entry { sign: 1, ..t.entry }));
                ((c < 0) != (t.entry.sign < 0), e)
            })
            .collect();
        super::layout::join(&parts, &Text)
    };
    let [y3, x3] = r.last.map(|e| entry(Entry { sign: 1, ..e }));
    let f = format!("√({y3}² + {x3}²)");
    let middle = entry(r.middle);
    let theta2 = if k.sequence.singular_factor().is_sine() {
        format!("atan2(F, {middle})")
    } else {
        format!("atan2({middle}, F)")
    };
    format!(
        "angles_from_base_to_body, from the entries Rij of [R] (at gimbal lock, F ≤ 4ε: θ3 = 0, S3 = 0, C3 = 1):\n  \
         F = {f}\n  θ3 = atan2({}, {})\n  θ2 = {theta2}\n  θ1 = atan2({}, {}), with S3 = {}/F, C3 = {}/F\n",
        entry(r.last[0]),
        entry(r.last[1]),
        combination(&r.first[0]),
        combination(&r.first[1]),
        entry(r.last[0]),
        entry(r.last[1]),
    )
}

/// The supplementary table of a sequence: the angle-recovery recipe, then
/// the [`Quantity::SUPPLEMENTARY`] closed forms.
pub fn supplementary(k: &Kinematics) -> String {
    let mut s = header(&k.sequence);
    s.push('\n');
    s.push_str(&recipe(k));
    for &q in Quantity::SUPPLEMENTARY {
        s.push('\n');
        s.push_str(&section(q, k));
    }
    s
}

/// The symbols, as the tables' second line states them.
pub(crate) const NOTATION: &str =
    "Sk = sin θk, Ck = cos θk; ω along body axes ωk, along base axes Ωk";

/// The two header lines of a table: the sequence in words and the notation.
pub(crate) fn header(seq: &Spec) -> String {
    format!(
        "{seq}: {}\n{NOTATION}; the rate maps are singular where {}\n",
        description(seq),
        seq.singular_factor().condition()
    )
}

/// The formula table of a sequence: the [`TABLE`] quantities, in textbook
/// notation.
pub fn table(k: &Kinematics) -> String {
    sections(k, &TABLE)
}

/// A table of the chosen quantities.
pub fn sections(k: &Kinematics, quantities: &[Quantity]) -> String {
    let mut s = header(&k.sequence);
    for q in quantities {
        s.push('\n');
        s.push_str(&section(*q, k));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round(s: &str) -> String {
        poly(&s.parse().unwrap())
    }

    /// The recipe's `F` is the root of two squares, written without the
    /// entries' signs (which `S3 = ±Rij/F` and `C3 = ±Rij/F` keep), for all
    /// 24; some of the 24 have a negative one, so the signs are there to
    /// drop.
    #[test]
    fn the_recipe_squares_unsigned_entries() {
        let mut signed = 0;
        for spec in Spec::all() {
            let text = recipe(&crate::derivation::derive(&spec));
            let f = text.lines().find(|l| l.trim_start().starts_with("F = "));
            assert!(f.is_some_and(|f| !f.contains('-')), "{spec}: {text}");
            signed += usize::from(text.contains("= -R"));
        }
        assert!(signed > 0);
    }

    #[test]
    fn prints_textbook_notation() {
        assert_eq!(round("C1*S2*C3 + S1*S3"), "S1S3 + C1S2C3");
        assert_eq!(round("θ̇3 - S2θ̇1"), "-S2θ̇1 + θ̇3");
        assert_eq!(round("-S1C2S3 + C1C3"), "-S1C2S3 + C1C3");
        assert_eq!(round("-S1 - C1"), "-S1 - C1");
        assert_eq!(round("1 + C2"), "C2 + 1");
        assert_eq!(round("-2S2^2θ̇1θ̇2"), "-2S2^2θ̇1θ̇2");
        assert_eq!(round("0"), "0");
        assert_eq!(round("-1"), "-1");
        assert_eq!(round("(S3ω2 + C3ω3)/C2"), "(S3ω2 + C3ω3)/C2");
        assert_eq!(round("ω1 - S2S3ω2/C2"), "ω1 - S2S3ω2/C2");
        assert_eq!(round("-S3ω2/S2"), "-S3ω2/S2");
        assert_eq!(
            round("ω3 - (C2S3ω1 + C2C3ω2)/S2"),
            "ω3 - C2(S3ω1 + C3ω2)/S2"
        );
        assert_eq!(
            round("ω3 + (C1C2ω2 - S1C2ω1)/S2"),
            "ω3 - C2(S1ω1 - C1ω2)/S2"
        );
        assert_eq!(round("2S1/C2 - S3"), "-S3 + 2S1/C2");
        assert_eq!(round("-(S3ω1 + C3ω2)/S2"), "-(S3ω1 + C3ω2)/S2");
    }

    #[test]
    fn matrices_share_one_term_order() {
        let m = |rows: [[&str; 3]; 3]| rows.map(|r| r.map(|e| e.parse::<Poly>().unwrap()));
        // Kamman's body 3-2-1: the mixed-sign entries start with the triple
        // product once positive-first, so the same-sign ones do too.
        let body_321 = m([
            ["C1C2", "S1C2", "-S2"],
            ["C1S2S3 - S1C3", "S1S2S3 + C1C3", "C2S3"],
            ["C1S2C3 + S1S3", "S1S2C3 - C1S3", "C2C3"],
        ]);
        let cells = super::super::layout::matrix(&body_321, &Text);
        assert_eq!(
            cells[1],
            ["C1S2S3 - S1C3", "S1S2S3 + C1C3", "C2S3"].map(String::from)
        );
        assert_eq!(cells[2][0], "C1S2C3 + S1S3");
        // Kamman's body 1-2-3: here the double product comes first throughout.
        let body_123 = m([
            ["C2C3", "C1S3 + S1S2C3", "S1S3 - C1S2C3"],
            ["-C2S3", "C1C3 - S1S2S3", "S1C3 + C1S2S3"],
            ["S2", "-S1C2", "C1C2"],
        ]);
        let cells = super::super::layout::matrix(&body_123, &Text);
        assert_eq!(
            cells[0],
            ["C2C3", "C1S3 + S1S2C3", "S1S3 - C1S2C3"].map(String::from)
        );
        // One mixed-sign entry decides, whichever of its terms is stored first.
        for (mixed, same, expected) in [
            ("C1S2S3 - S1C3", "C1C3 + S1S2S3", "S1S2S3 + C1C3"),
            ("S1S2C3 - C1S3", "S1S3 + C1S2C3", "C1S2C3 + S1S3"),
            ("S1S3 - C1S2C3", "S1S2C3 + C1S3", "C1S3 + S1S2C3"),
            ("C1C3 - S1S2S3", "C1S2S3 + S1C3", "S1C3 + C1S2S3"),
        ] {
            let one = m([[mixed, same, "0"], ["0", "0", "0"], ["0", "0", "0"]]);
            assert_eq!(
                super::super::layout::matrix(&one, &Text)[0][1],
                expected,
                "{mixed}"
            );
        }
        assert_eq!(
            cells[1],
            ["-C2S3", "C1C3 - S1S2S3", "S1C3 + C1S2S3"].map(String::from)
        );
    }

    #[test]
    fn printing_then_parsing_is_the_identity() {
        for s in [
            "S122 7 (S32 7 (S3s2C3w3)/C2s2C3w3)/C1",
            "S1/(C1C2) + C3/S2^2",
            "(S1 + C3)/(C1C2) + S2",
            "C1C2 - 3S1",
            "ω1 + (S2S3ω2 + S2C3ω3)/C2",
            "-(S1 + C1)/C2 + ω1",
            "-θ̈1 - C2θ̇1θ̇2",
            "S1^3/C2^2",
        ] {
            let p: Poly = s.parse().unwrap();
            assert_eq!(poly(&p).parse::<Poly>().unwrap(), p, "{s}");
        }
    }

    /// The Euler parameters of body 3-2-1 in the references' term order
    /// (reference 002, 7.57, with θ1 the yaw): the half-angle symbols take
    /// the places of the full-angle ones.
    #[test]
    fn the_euler_parameters_print_in_the_references_order() {
        let k = crate::derivation::derive(&Spec::new([3, 2, 1], Frame::Body).unwrap());
        let q = section(Quantity::Quaternion, &k);
        assert!(
            q.ends_with(
                "  q0 = S1S2S3 + C1C2C3\n  q1 = -S1S2C3 + C1C2S3\n  \
                 q2 = S1C2S3 + C1S2C3\n  q3 = S1C2C3 - C1S2S3\n"
            ),
            "{q}"
        );
    }

    /// Half angles are laid out as their angles are: powers of one angle's
    /// cosine in the same order.
    #[test]
    fn half_angles_are_laid_out_as_angles() {
        for s in ["C1^2 + C1", "S2 - S2^3", "C1C3^2 - C1^2C3"] {
            let p: Poly = s.parse().unwrap();
            assert_eq!(poly(&p.halved()), poly(&p), "{s}");
        }
    }
}
