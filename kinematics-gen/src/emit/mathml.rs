//! MathML, for the rendered documentation of the generated types.
//!
//! rustdoc shows a formula written in the text notation in its code font,
//! where the combining dot of `θ̇1` lands on the digit after the θ and the
//! rate reads as an angle. MathML Core is typeset by every current browser
//! with no script and no network, so the same tables render on docs.rs and
//! offline: rates are `θ` with a dot over it, products sit side by
//! side, quotients are fractions and matrices are tables in brackets.
//! Symbols are Kamman's (`S1`, `C2`, `θ̇3`, `ω1`, and `Ω1` for base
//! components), as in the text table.

use super::layout::{self, Notation, layout};
use super::text;
use crate::derivation::Kinematics;
use crate::poly::{Index, Poly, Var};
use kinematics_spec::{Along, Matrix, Quantity, Shape};

/// MathML Core presentation markup.
pub(crate) struct MathMl;

/// The dot over a rate (`˙`), or the two over an acceleration (`¨`), as an
/// over-script rather than an accent: without a math font an accent is
/// drawn into the top of the letter, an over-script always clears it.
fn dotted(base: &str, accent: char) -> String {
    format!("<mover><mi>{base}</mi><mo>{accent}</mo></mover>")
}

/// A symbol without its index: `S`, `C`, `θ̇`, `θ̈`, `ω`, `ω̇`, `Ω`, `Ω̇`.
fn base(v: Var) -> String {
    match v {
        Var::Sin(_) | Var::HalfSin(_) => "<mi>S</mi>".into(),
        Var::Cos(_) | Var::HalfCos(_) => "<mi>C</mi>".into(),
        Var::Rate(_) => dotted("θ", '\u{2d9}'),
        Var::Accel(_) => dotted("θ", '\u{a8}'),
        Var::Omega(Along::Body, _) => "<mi>ω</mi>".into(),
        Var::OmegaDot(Along::Body, _) => dotted("ω", '\u{2d9}'),
        Var::Omega(Along::Base, _) => "<mi mathvariant=\"normal\">Ω</mi>".into(),
        Var::OmegaDot(Along::Base, _) => {
            "<mover><mi mathvariant=\"normal\">Ω</mi><mo>\u{2d9}</mo></mover>".into()
        }
    }
}

impl Notation for MathMl {
    fn factor(&self, v: Var, e: i8) -> String {
        let k = v.index();
        if e == 1 {
            format!("<msub>{}<mn>{k}</mn></msub>", base(v))
        } else {
            format!("<msubsup>{}<mn>{k}</mn><mn>{e}</mn></msubsup>", base(v))
        }
    }

    fn separator(&self) -> &'static str {
        // U+2062 INVISIBLE TIMES: a product, typeset as juxtaposition.
        "<mo>\u{2062}</mo>"
    }

    fn quotient(
        &self,
        front: &str,
        numerator: &str,
        _grouped: bool,
        denominator: &str,
        _product: bool,
    ) -> String {
        let times = if front.is_empty() {
            ""
        } else {
            self.separator()
        };
        format!("{front}{times}<mfrac><mrow>{numerator}</mrow><mrow>{denominator}</mrow></mfrac>")
    }

    fn number(&self, k: u64) -> String {
        format!("<mn>{k}</mn>")
    }

    fn sign(&self, first: bool, negative: bool) -> &'static str {
        match (first, negative) {
            (_, true) => "<mo>\u{2212}</mo>",
            (true, false) => "",
            (false, false) => "<mo>+</mo>",
        }
    }
}

/// A polynomial as the content of an `<mrow>`.
///
/// ```
/// use kinematics_gen::{Poly, emit::mathml};
/// let p: Poly = "-S2θ̇1".parse().unwrap();
/// assert_eq!(
///     mathml::poly(&p),
///     "<mo>\u{2212}</mo><msub><mi>S</mi><mn>2</mn></msub><mo>\u{2062}</mo>\
///      <msub><mover><mi>θ</mi><mo>\u{2d9}</mo></mover><mn>1</mn></msub>"
/// );
/// ```
pub fn poly(p: &Poly) -> String {
    layout(p, &MathMl)
}

/// `[R]`, in brackets as Kamman writes it.
const R: &str = "<mrow><mo>[</mo><mi>R</mi><mo>]</mo></mrow>";

/// `[R]ᵀ`.
fn r_transposed() -> String {
    format!("<msup>{R}<mi mathvariant=\"normal\">T</mi></msup>")
}

/// The name a matrix is written with.
fn matrix_name(m: Matrix) -> String {
    let d = "<mi mathvariant=\"normal\">d</mi>";
    match m {
        Matrix::BaseToBody => R.into(),
        Matrix::BodyToBase => r_transposed(),
        Matrix::OmegaMap(Along::Body) => "<msub><mi>W</mi><mtext>body</mtext></msub>".into(),
        Matrix::OmegaMap(Along::Base) => "<msub><mi>W</mi><mtext>base</mtext></msub>".into(),
        Matrix::BodyToBaseDot => format!(
            "<mfrac><mrow>{d}{}</mrow><mrow>{d}<mi>t</mi></mrow></mfrac>",
            r_transposed()
        ),
    }
}

/// A display block: rustdoc passes an HTML block through as it is when its
/// first line is the opening tag alone and it holds no blank line.
fn display(content: &str) -> String {
    format!("<math display=\"block\">\n{content}\n</math>\n")
}

/// Square brackets around a matrix, drawn as borders: a bracket character
/// stretches to the matrix's height only in a font with a MATH table, which
/// many systems lack, while borders render the same in every browser.
const BRACKETS: &str = "border: 1px solid; border-image: linear-gradient(to right, \
     currentColor 0 0.3em, transparent 0.3em calc(100% - 0.3em), currentColor calc(100% - 0.3em)) 1; \
     padding: 0.1em 0.3em";

/// `name = [matrix]`, the matrix of nine row-major entries.
fn matrix(name: &str, entries: &[Poly]) -> String {
    let m: [[Poly; 3]; 3] =
        std::array::from_fn(|i| std::array::from_fn(|j| entries[3 * i + j].clone()));
    let rows: String = layout::matrix(&m, &MathMl)
        .iter()
        .map(|row| {
            let cells: String = row
                .iter()
                .map(|c| format!("<mtd displaystyle=\"true\"><mrow>{c}</mrow></mtd>"))
                .collect();
            format!("<mtr>{cells}</mtr>")
        })
        .collect();
    format!("<mrow>{name}<mo>=</mo><mtable style=\"{BRACKETS}\">{rows}</mtable></mrow>")
}

/// Aligned equations `lhs = rhs`, one row each.
fn equations(rows: impl Iterator<Item = (String, String)>) -> String {
    let rows: String = rows
        .map(|(lhs, rhs)| {
            format!(
                "<mtr><mtd style=\"text-align: right\">{lhs}</mtd><mtd><mo>=</mo></mtd>\
                 <mtd style=\"text-align: left\" displaystyle=\"true\"><mrow>{rhs}</mrow></mtd></mtr>"
            )
        })
        .collect();
    format!("<mtable>{rows}</mtable>")
}

/// The formulas of one quantity as display math: a matrix, three matrices
/// (the Jacobians, one per angle) or component equations.
pub fn block(q: Quantity, k: &Kinematics) -> String {
    let outputs = k.outputs(q);
    match q.shape() {
        Shape::Matrix(m) => display(&matrix(&matrix_name(m), &outputs)),
        Shape::Partials(m) => (0..3)
            .map(|i| {
                let name = format!(
                    "<mfrac><mrow><mo>∂</mo>{}</mrow><mrow><mo>∂</mo><msub><mi>θ</mi><mn>{}</mn></msub></mrow></mfrac>",
                    matrix_name(m),
                    i + 1
                );
                display(&matrix(&name, &outputs[9 * i..9 * i + 9]))
            })
            .collect(),
        Shape::Vector(c) => display(&equations(
            (0..3).map(|i| (MathMl.factor(Var::component(c, Index::new(i)), 1), poly(&outputs[i]))),
        )),
        Shape::Quaternion => display(&equations(
            (0..4).map(|i| (format!("<msub><mi>q</mi><mn>{i}</mn></msub>"), poly(&outputs[i]))),
        )),
    }
}

/// Inline math.
fn inline(content: &str) -> String {
    format!("<math>{content}</math>")
}

/// Prose for rustdoc with every dotted symbol (`θ̇`, `ω̇`, `θ̈`, a letter
/// followed by U+0307 or U+0308, and its index digits) as inline math, so
/// the dot stands over its letter in any font; code spans are left alone.
pub(crate) fn prose(s: &str) -> String {
    let mut out = String::new();
    let mut code = false;
    let mut chars = s.chars().peekable();
    while let Some(c) = chars.next() {
        let accent = match chars.peek() {
            Some('\u{307}') if !code => '\u{2d9}',
            Some('\u{308}') if !code => '\u{a8}',
            _ => {
                code ^= c == '`';
                out.push(c);
                continue;
            }
        };
        chars.next();
        let mut index = String::new();
        while let Some(d) = chars.next_if(char::is_ascii_digit) {
            index.push(d);
        }
        let symbol = dotted(&c.to_string(), accent);
        out.push_str(&if index.is_empty() {
            inline(&symbol)
        } else {
            inline(&format!("<msub>{symbol}<mn>{index}</mn></msub>"))
        });
    }
    out
}

/// What a section is headed with in the rendered documentation: the method
/// and what it gives ([`Quantity::meaning`]), through [`prose`], with the
/// brackets of `[R]` escaped so that rustdoc does not read a link.
pub(crate) fn caption(q: Quantity) -> String {
    let meaning = q.meaning().replace('[', "\\[").replace(']', "\\]");
    prose(&format!("`{}`: {meaning}", q.name()))
}

/// The formula table of a sequence for rustdoc: the [`text::TABLE`]
/// quantities, each a caption and its display math.
pub fn table(k: &Kinematics) -> String {
    let mut s =
        String::from("Sk = sin θk, Ck = cos θk; ω along body axes ωk, along base axes Ωk.\n");
    for q in text::TABLE {
        s.push_str(&format!("\n{}\n\n{}", caption(q), block(q, k)));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn math(s: &str) -> String {
        poly(&s.parse().unwrap())
    }

    #[test]
    fn prose_sets_dotted_symbols_as_math_outside_code() {
        assert_eq!(
            prose("rates θ\u{307}2, `θ\u{307}`"),
            "rates <math><msub><mover><mi>θ</mi><mo>\u{2d9}</mo></mover>\
             <mn>2</mn></msub></math>, `θ\u{307}`"
        );
        assert_eq!(
            prose("θ\u{308}3, `θ\u{308}3`"),
            "<math><msub><mover><mi>θ</mi><mo>\u{a8}</mo></mover>\
             <mn>3</mn></msub></math>, `θ\u{308}3`"
        );
    }

    #[test]
    fn symbols_numbers_and_signs() {
        assert_eq!(math("0"), "<mn>0</mn>");
        assert_eq!(
            math("C2^2"),
            "<msubsup><mi>C</mi><mn>2</mn><mn>2</mn></msubsup>"
        );
        assert_eq!(
            math("θ̈3"),
            "<msub><mover><mi>θ</mi><mo>\u{a8}</mo></mover><mn>3</mn></msub>"
        );
        assert_eq!(
            math("ω̇1 - 2ω2"),
            "<msub><mover><mi>ω</mi><mo>\u{2d9}</mo></mover><mn>1</mn></msub>\
             <mo>\u{2212}</mo><mn>2</mn><mo>\u{2062}</mo><msub><mi>ω</mi><mn>2</mn></msub>"
        );
        assert_eq!(
            math("ω1 + S2S3ω2/C2"),
            "<msub><mi>ω</mi><mn>1</mn></msub><mo>+</mo><mfrac><mrow>\
             <msub><mi>S</mi><mn>2</mn></msub><mo>\u{2062}</mo>\
             <msub><mi>S</mi><mn>3</mn></msub><mo>\u{2062}</mo>\
             <msub><mi>ω</mi><mn>2</mn></msub></mrow><mrow>\
             <msub><mi>C</mi><mn>2</mn></msub></mrow></mfrac>"
        );
    }

    #[test]
    fn a_common_factor_multiplies_its_fraction() {
        let m = math("ω1 + S2(S3ω2 + C3ω3)/C2");
        assert!(
            m.contains("<msub><mi>S</mi><mn>2</mn></msub><mo>\u{2062}</mo><mfrac><mrow>"),
            "{m}"
        );
    }

    #[test]
    fn blocks_name_their_matrix_or_components() {
        let k =
            crate::derivation::derive(&crate::Spec::new([3, 2, 1], crate::Frame::Body).unwrap());
        let b = block(Quantity::BaseToBody, &k);
        assert!(b.starts_with("<math display=\"block\">\n<mrow><mrow><mo>[</mo><mi>R</mi><mo>]</mo></mrow><mo>=</mo><mtable style=\"border: 1px solid;"));
        assert_eq!(b.matches("<mtr>").count(), 3);
        assert_eq!(b.matches("<mtd displaystyle=\"true\">").count(), 9);
        assert_eq!(
            block(Quantity::BodyToBasePartials, &k)
                .matches("<math display=\"block\">")
                .count(),
            3
        );
        let w = block(Quantity::RatesFromOmegaBody, &k);
        assert_eq!(w.matches("<mtr>").count(), 3);
        assert!(w.contains("<mtd style=\"text-align: right\"><msub><mover><mi>θ</mi>"));
        assert_eq!(
            block(Quantity::Quaternion, &k)
                .matches("<mi>q</mi>")
                .count(),
            4
        );
    }
}
