//! LaTeX, as SymPy's mechanics printer writes it: `\sin(\theta_1)`,
//! `\dot{\theta}_2`, `\ddot{\theta}_3`, `\omega_1` (body components),
//! `\Omega_1` (base components), fractions with `\frac`, matrices as
//! `bmatrix`, each quantity an `align` block that KaTeX and amsmath both
//! render. Function arguments are parenthesised, so that a product such as
//! `\sin(\theta_2) \dot{\theta}_1` cannot be read as sin(θ2 θ̇1).

use super::layout::{Notation, layout};
use super::text;
use crate::derivation::Kinematics;
use crate::poly::{Index, Poly, Var};
use kinematics_spec::{Along, Matrix, Quantity, Shape};

/// LaTeX math notation: the half angles of the Euler parameters are
/// written `\sin(\tfrac{\theta_1}{2})`.
pub(crate) struct Latex;

impl Notation for Latex {
    fn factor(&self, v: Var, e: i8) -> String {
        let k = v.index();
        let power = if e == 1 {
            String::new()
        } else {
            format!("^{{{e}}}")
        };
        match v {
            Var::Sin(_) => format!("\\sin{power}(\\theta_{k})"),
            Var::Cos(_) => format!("\\cos{power}(\\theta_{k})"),
            Var::HalfSin(_) => format!("\\sin{power}(\\tfrac{{\\theta_{k}}}{{2}})"),
            Var::HalfCos(_) => format!("\\cos{power}(\\tfrac{{\\theta_{k}}}{{2}})"),
            Var::Rate(_) => format!("\\dot{{\\theta}}_{k}{power}"),
            Var::Accel(_) => format!("\\ddot{{\\theta}}_{k}{power}"),
            Var::Omega(Along::Body, _) => format!("\\omega_{k}{power}"),
            Var::OmegaDot(Along::Body, _) => format!("\\dot{{\\omega}}_{k}{power}"),
            Var::Omega(Along::Base, _) => format!("\\Omega_{k}{power}"),
            Var::OmegaDot(Along::Base, _) => format!("\\dot{{\\Omega}}_{k}{power}"),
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
/// assert_eq!(latex::poly(&p), r"\frac{\sin(\theta_3) \omega_2 + \cos(\theta_3) \omega_3}{\cos(\theta_2)}");
/// ```
pub fn poly(p: &Poly) -> String {
    layout(p, &Latex)
}

/// [`poly`] with the term order `order` (a matrix's, see
/// [`super::layout::matrix`]).
#[cfg(feature = "cli")]
pub(crate) fn poly_in(p: &Poly, order: super::layout::Order) -> String {
    super::layout::layout_in(p, &Latex, order)
}

/// The entries of a row-major matrix in LaTeX, ordered alike (see
/// [`super::layout::matrix`]).
pub(crate) fn matrix_cells(entries: &[Poly]) -> [[String; 3]; 3] {
    let m: [[Poly; 3]; 3] =
        std::array::from_fn(|i| std::array::from_fn(|j| entries[3 * i + j].clone()));
    super::layout::matrix(&m, &Latex)
}

/// The name a matrix is written with.
pub(crate) fn matrix_name(m: Matrix) -> &'static str {
    match m {
        Matrix::BaseToBody => "[R]",
        Matrix::BodyToBase => "[R]^{T}",
        Matrix::OmegaMap(Along::Body) => "W_{\\mathrm{body}}",
        Matrix::OmegaMap(Along::Base) => "W_{\\mathrm{base}}",
        Matrix::BodyToBaseDot => "\\frac{\\mathrm{d}[R]^{T}}{\\mathrm{d}t}",
    }
}

/// The labelled entries of a quantity: `(left-hand side, formula)` per
/// component, or per matrix `(name, cells)`; shared with the Markdown printer.
pub(crate) enum Entries {
    /// Component equations.
    Equations(Vec<(String, String)>),
    /// Named matrices.
    Matrices(Vec<(String, [[String; 3]; 3])>),
}

/// The entries of quantity `q` of `k`.
pub(crate) fn entries(q: Quantity, k: &Kinematics) -> Entries {
    let outputs = k.outputs(q);
    match q.shape() {
        Shape::Vector(c) => Entries::Equations(
            (0..3)
                .map(|i| {
                    let lhs = Latex.factor(Var::component(c, Index::new(i)), 1);
                    (lhs, poly(&outputs[i]))
                })
                .collect(),
        ),
        Shape::Quaternion => Entries::Equations(
            (0..4)
                .map(|i| (format!("q_{i}"), poly(&outputs[i])))
                .collect(),
        ),
        Shape::Matrix(m) => {
            Entries::Matrices(vec![(matrix_name(m).to_owned(), matrix_cells(&outputs))])
        }
        Shape::Partials(m) => Entries::Matrices(
            (0..3)
                .map(|i| {
                    let name = format!(
                        "\\frac{{\\partial {}}}{{\\partial \\theta_{}}}",
                        matrix_name(m),
                        i + 1
                    );
                    (name, matrix_cells(&outputs[9 * i..9 * i + 9]))
                })
                .collect(),
        ),
    }
}

/// `\begin{bmatrix} … \end{bmatrix}` of the cells.
pub(crate) fn bmatrix(cells: &[[String; 3]; 3]) -> String {
    let rows: Vec<String> = cells.iter().map(|row| row.join(" & ")).collect();
    format!(
        "\\begin{{bmatrix}}\n{}\n\\end{{bmatrix}}",
        rows.join(" \\\\\n")
    )
}

/// One quantity as an `align` block, preceded by a comment naming it.
pub fn block(q: Quantity, k: &Kinematics) -> String {
    let rows: Vec<String> = match entries(q, k) {
        Entries::Equations(rows) => rows
            .into_iter()
            .map(|(lhs, rhs)| format!("{lhs} &= {rhs}"))
            .collect(),
        Entries::Matrices(ms) => ms
            .into_iter()
            .map(|(name, cells)| format!("{name} &= {}", bmatrix(&cells)))
            .collect(),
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
        k.sequence.singular_factor().condition()
    );
    for q in quantities {
        s.push_str(&block(*q, k));
    }
    s
}

/// A chain's table as LaTeX: the chain and its symbols as comments, then
/// one `align` block per section of [`chain_table::sections`](super::chain_table::sections),
/// `s_{23}` for sin(q2 + q3) as the text's `S23`; an entry too long to read
/// is a comment saying so.
pub fn chain(k: &crate::chain::derive::ChainKinematics) -> String {
    use super::chain_table;
    let mut out = String::new();
    for line in chain_table::head(k) {
        out.push_str(&format!("% {line}\n"));
    }
    for section in chain_table::sections(k) {
        out.push_str(&format!("\n% {}: {}", section.name, section.what));
        if !section.ops.is_empty() {
            out.push_str(&format!(" ({})", section.ops));
        }
        out.push('\n');
        if section.entries.is_empty() {
            continue;
        }
        let mut lines = Vec::new();
        for e in &section.entries {
            match chain_table::latex_entry(k, e.value) {
                None => out.push_str(&format!(
                    "% {}: too long to read; see the generated code\n",
                    e.label
                )),
                Some(value) if section.name == "singular" => {
                    lines.push(format!("{} &: {value} = 0", e.latex));
                }
                Some(value) => lines.push(format!("{} &= {value}", e.latex)),
            }
        }
        if !lines.is_empty() {
            out.push_str("\\begin{align}\n");
            out.push_str(&lines.join(" \\\\\n"));
            out.push_str("\n\\end{align}\n");
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tex(s: &str) -> String {
        poly(&s.parse().unwrap())
    }

    #[test]
    fn symbols_and_powers() {
        assert_eq!(tex("S1"), r"\sin(\theta_1)");
        assert_eq!(tex("C2^2"), r"\cos^{2}(\theta_2)");
        assert_eq!(tex("θ̇1θ̈2"), r"\dot{\theta}_1 \ddot{\theta}_2");
        assert_eq!(tex("-2S1θ̇3^2"), r"-2 \sin(\theta_1) \dot{\theta}_3^{2}");
        assert_eq!(tex("Ω2 - Ω̇3"), r"-\dot{\Omega}_3 + \Omega_2");
        assert_eq!(
            tex("ω1 - C2(S3ω2 + C3ω3)/S2"),
            r"\omega_1 - \cos(\theta_2) \frac{\sin(\theta_3) \omega_2 + \cos(\theta_3) \omega_3}{\sin(\theta_2)}"
        );
    }

    #[test]
    fn matrices_are_bmatrix_in_align() {
        let k =
            crate::derivation::derive(&crate::Spec::new([3, 2, 1], crate::Frame::Body).unwrap());
        let b = block(Quantity::BaseToBody, &k);
        assert!(b.starts_with("% body 3-2-1: base_to_body"));
        assert!(b.contains("[R] &= \\begin{bmatrix}\n\\cos(\\theta_1) \\cos(\\theta_2) & "));
        assert_eq!(b.matches(" \\\\\n").count(), 2);
        assert!(block(Quantity::BodyToBase, &k).contains("[R]^{T} &= "));
        assert!(block(Quantity::OmegaMapBody, &k).contains("W_{\\mathrm{body}} &= "));
        assert!(block(Quantity::OmegaMapBase, &k).contains("W_{\\mathrm{base}} &= "));
        let w = block(Quantity::OmegaBody, &k);
        assert!(
            w.contains("\\omega_1 &= -\\sin(\\theta_2) \\dot{\\theta}_1 + \\dot{\\theta}_3 \\\\\n")
        );
        assert!(block(Quantity::OmegaBase, &k).contains("\\Omega_1 &= "));
        let r = block(Quantity::RatesFromOmegaBase, &k);
        assert!(
            r.contains("\\dot{\\theta}_1 &= ") && r.contains("\\Omega_3"),
            "{r}"
        );
    }

    #[test]
    fn every_shape_has_its_block() {
        let k =
            crate::derivation::derive(&crate::Spec::new([3, 1, 3], crate::Frame::Space).unwrap());
        let q = block(Quantity::Quaternion, &k);
        assert!(q.contains("q_0 &= ") && q.contains("q_3 &= "), "{q}");
        assert!(q.contains(r"\cos(\tfrac{\theta_1}{2})"), "{q}");
        assert!(!q.contains(r"(\theta_1)"), "{q}");
        let j = block(Quantity::BodyToBasePartials, &k);
        assert_eq!(j.matches(r"\begin{bmatrix}").count(), 3);
        assert!(j.contains(r"\frac{\partial [R]^{T}}{\partial \theta_2} &= "));
        let d = block(Quantity::BodyToBaseDot, &k);
        assert!(d.contains(r"\frac{\mathrm{d}[R]^{T}}{\mathrm{d}t} &= "));
        let a = block(Quantity::AccelsFromOmegaDotBase, &k);
        assert!(
            a.contains(r"\ddot{\theta}_2 &= ") && a.contains(r"\dot{\Omega}_1"),
            "{a}"
        );
    }
}
