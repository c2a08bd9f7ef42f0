//! LaTeX, as SymPy's mechanics printer writes it: `\sin\theta_1`,
//! `\dot{\theta}_2`, `\ddot{\theta}_3`, `\omega_1`, fractions with `\frac`,
//! matrices as `bmatrix`, each quantity an `align` block that KaTeX and
//! amsmath both render.

use super::layout::{Notation, layout};
use super::text;
use crate::poly::{Poly, Var};
use crate::{Kinematics, Quantity};

/// LaTeX math notation.
pub struct Latex;

impl Notation for Latex {
    fn factor(&self, v: Var, e: i8) -> String {
        let k = v.index() + 1;
        let power = if e == 1 {
            String::new()
        } else {
            format!("^{{{e}}}")
        };
        match v {
            Var::Sin(_) => format!("\\sin{power}\\theta_{k}"),
            Var::Cos(_) => format!("\\cos{power}\\theta_{k}"),
            Var::Rate(_) => format!("\\dot{{\\theta}}_{k}{power}"),
            Var::Accel(_) => format!("\\ddot{{\\theta}}_{k}{power}"),
            Var::Omega(_) => format!("\\omega_{k}{power}"),
            Var::OmegaDot(_) => format!("\\dot{{\\omega}}_{k}{power}"),
        }
    }

    fn separator(&self) -> &'static str {
        " "
    }

    fn quotient(
        &self,
        front: &str,
        numerator: &str,
        _grouped: bool,
        denominator: &str,
        _product: bool,
    ) -> String {
        let space = if front.is_empty() { "" } else { " " };
        format!("{front}{space}\\frac{{{numerator}}}{{{denominator}}}")
    }
}

/// A polynomial in LaTeX.
///
/// ```
/// use kinematics_gen::{Poly, emit::latex};
/// let p: Poly = "(S3ω2 + C3ω3)/C2".parse().unwrap();
/// assert_eq!(latex::poly(&p), r"\frac{\sin\theta_3 \omega_2 + \cos\theta_3 \omega_3}{\cos\theta_2}");
/// ```
pub fn poly(p: &Poly) -> String {
    layout(p, &Latex)
}

/// The entries of a row-major matrix in LaTeX, ordered alike (see
/// [`super::layout::matrix`]).
pub fn matrix_cells(outputs: &[Poly]) -> [[String; 3]; 3] {
    let m: [[Poly; 3]; 3] =
        std::array::from_fn(|i| std::array::from_fn(|j| outputs[3 * i + j].clone()));
    super::layout::matrix(&m, &Latex)
}

/// The left-hand side of component `i` (0-based) of a vector quantity:
/// `\omega_1`, `\dot{\theta}_2`, `\dot{\omega}_3`.
pub fn lhs(q: Quantity, i: usize) -> String {
    let k = i + 1;
    match q {
        Quantity::OmegaBody | Quantity::OmegaBase => format!("\\omega_{k}"),
        Quantity::RatesFromOmegaBody | Quantity::RatesFromOmegaBase => {
            format!("\\dot{{\\theta}}_{k}")
        }
        Quantity::OmegaDotBody | Quantity::OmegaDotBase => format!("\\dot{{\\omega}}_{k}"),
        _ => unreachable!("{q:?} is a matrix"),
    }
}

fn matrix_name(q: Quantity) -> &'static str {
    match q {
        Quantity::BaseToBody => "[R]",
        Quantity::BodyToBase => "[R]^{T}",
        Quantity::OmegaMapBody => "W_{\\mathrm{body}}",
        _ => "W_{\\mathrm{base}}",
    }
}

/// One quantity as an `align` block, preceded by a comment naming it.
pub fn block(q: Quantity, k: &Kinematics) -> String {
    let outputs = q.outputs(k);
    let rows: Vec<String> = if text::lhs(q).is_some() {
        outputs
            .iter()
            .enumerate()
            .map(|(i, p)| format!("{} &= {}", lhs(q, i), poly(p)))
            .collect()
    } else {
        let cells: Vec<String> = matrix_cells(&outputs)
            .iter()
            .map(|row| row.join(" & "))
            .collect();
        vec![format!(
            "{} &= \\begin{{bmatrix}}\n{}\n\\end{{bmatrix}}",
            matrix_name(q),
            cells.join(" \\\\\n")
        )]
    };
    format!(
        "% {}: {}\n\\begin{{align}}\n{}\n\\end{{align}}\n",
        k.sequence,
        text::heading(q),
        rows.join(" \\\\\n")
    )
}

/// The chosen quantities of a sequence, one `align` block each, after a
/// comment stating the sequence and the notation.
pub fn document(k: &Kinematics, quantities: &[Quantity]) -> String {
    let mut s = format!(
        "% {}: {}\n% the rate maps are singular where {}\n",
        k.sequence,
        text::description(&k.sequence),
        k.sequence.singularity()
    );
    for q in quantities {
        s.push_str(&block(*q, k));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tex(s: &str) -> String {
        poly(&s.parse().unwrap())
    }

    #[test]
    fn symbols_and_powers() {
        assert_eq!(tex("S1"), r"\sin\theta_1");
        assert_eq!(tex("C2^2"), r"\cos^{2}\theta_2");
        assert_eq!(tex("θ̇1θ̈2"), r"\dot{\theta}_1 \ddot{\theta}_2");
        assert_eq!(tex("-2S1θ̇3^2"), r"-2 \sin\theta_1 \dot{\theta}_3^{2}");
        assert_eq!(
            tex("ω1 - C2(S3ω2 + C3ω3)/S2"),
            r"\omega_1 - \cos\theta_2 \frac{\sin\theta_3 \omega_2 + \cos\theta_3 \omega_3}{\sin\theta_2}"
        );
    }

    #[test]
    fn matrices_are_bmatrix_in_align() {
        let k = crate::Sequence::new([3, 2, 1], crate::Frame::Body)
            .unwrap()
            .derive();
        let b = block(Quantity::BaseToBody, &k);
        assert!(b.starts_with("% body 3-2-1: base_to_body"));
        assert!(b.contains("[R] &= \\begin{bmatrix}\n\\cos\\theta_1 \\cos\\theta_2 & "));
        assert_eq!(b.matches(" \\\\\n").count(), 2);
        assert!(block(Quantity::BodyToBase, &k).contains("[R]^{T} &= "));
        assert!(block(Quantity::OmegaMapBody, &k).contains("W_{\\mathrm{body}} &= "));
        assert!(block(Quantity::OmegaMapBase, &k).contains("W_{\\mathrm{base}} &= "));
        let w = block(Quantity::OmegaBody, &k);
        assert!(
            w.contains("\\omega_1 &= -\\sin\\theta_2 \\dot{\\theta}_1 + \\dot{\\theta}_3 \\\\\n")
        );
    }
}
