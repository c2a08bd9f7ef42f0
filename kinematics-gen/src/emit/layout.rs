//! The layout every human notation shares, after SymPy's printers: which
//! order factors and terms come in, how terms over a common denominator are
//! grouped with their common factor in front, and where signs go. A
//! [`Notation`] says only how to write a symbol, a product and a quotient;
//! [`super::text`], [`super::latex`] and [`super::mathml`] are the three
//! notations.

use crate::poly::{Index, Mono, Poly, Var};
use kinematics_spec::Along;

/// How one notation writes the pieces of a formula.
pub trait Notation {
    /// One factor `v^e`, `e > 0`.
    fn factor(&self, v: Var, e: i8) -> String;
    /// What stands between two factors of a product.
    fn separator(&self) -> &'static str;
    /// `front · (numerator) / denominator`; `grouped` says the numerator is a
    /// sum, `product` that the denominator has more than one factor, and
    /// `front` may be empty.
    fn quotient(
        &self,
        front: &str,
        numerator: &str,
        grouped: bool,
        denominator: &str,
        product: bool,
    ) -> String;
    /// A whole number: a coefficient, or the zero polynomial.
    fn number(&self, k: u64) -> String {
        k.to_string()
    }
    /// The sign before a term: the first term carries only a minus.
    fn sign(&self, first: bool, negative: bool) -> &'static str {
        match (first, negative) {
            (true, true) => "-",
            (true, false) => "",
            (false, true) => " - ",
            (false, false) => " + ",
        }
    }
}

/// The order factors are written in within a term.
fn written_order(m: &Mono) -> Vec<(Var, i8)> {
    let mut f: Vec<_> = m.factors().collect();
    f.sort_by_key(|(v, _)| {
        let group = match v {
            Var::Sin(_) | Var::Cos(_) | Var::HalfSin(_) | Var::HalfCos(_) => 0,
            Var::Rate(_) => 1,
            Var::Accel(_) => 2,
            Var::Omega(..) => 3,
            Var::OmegaDot(..) => 4,
        };
        (group, v.index(), matches!(v, Var::Cos(_) | Var::HalfCos(_)))
    });
    f
}

/// The order terms are written in: by ω̇, ω, θ̈, θ̇ (lowest index first), then
/// by the trigonometric factors in angle order; `n` is the number of angles
/// (or components) of the polynomial the term belongs to, so that every term
/// of one polynomial has a key of the same length. An angle's sine and its
/// half angle's share a place: no polynomial holds both.
fn term_key(m: &Mono, n: usize) -> Vec<i8> {
    let families: [fn(Index) -> Var; 6] = [
        |k| Var::OmegaDot(Along::Body, k),
        |k| Var::OmegaDot(Along::Base, k),
        |k| Var::Omega(Along::Body, k),
        |k| Var::Omega(Along::Base, k),
        Var::Accel,
        Var::Rate,
    ];
    let mut key = Vec::new();
    for family in families {
        key.extend((0..n).map(|k| -m.exp(family(Index::new(k)))));
    }
    for k in (0..n).map(Index::new) {
        key.push(-m.exp(Var::Sin(k)) - m.exp(Var::HalfSin(k)));
        key.push(-m.exp(Var::Cos(k)) - m.exp(Var::HalfCos(k)));
    }
    key
}

/// A product of symbols, each with a positive exponent.
pub fn factors(m: &Mono, n: &impl Notation) -> String {
    written_order(m)
        .into_iter()
        .map(|(v, e)| n.factor(v, e))
        .collect::<Vec<_>>()
        .join(n.separator())
}

/// One term without its sign: `2S1C2`, `θ̇3`, `1`.
fn magnitude(m: &Mono, c: i64, n: &impl Notation) -> String {
    let body = factors(m, n);
    match (c.unsigned_abs(), body.is_empty()) {
        (k, true) => n.number(k),
        (1, false) => body,
        (k, false) => format!("{}{}{body}", n.number(k), n.separator()),
    }
}

/// How the terms of one formula are ordered.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Order {
    /// An equation of a vector: terms in index order of ω, θ̈, θ̇, then angle
    /// order, so the rows of a block line up (a leading minus is allowed).
    Equation,
    /// A matrix entry: a positive term first (`C1C3 − S1C2S3`), otherwise the
    /// longer or the shorter product first, as the whole matrix decides (see
    /// [`matrix`]).
    Entry {
        /// Whether products with more factors come first.
        longer_first: bool,
    },
}

/// Joins signed parts in order, with the signs of notation `n`.
pub(crate) fn join(parts: &[(bool, String)], n: &impl Notation) -> String {
    let mut s = String::new();
    for (i, (neg, text)) in parts.iter().enumerate() {
        s.push_str(n.sign(i == 0, *neg));
        s.push_str(text);
    }
    s
}

/// Lays out a polynomial as an equation's right-hand side in notation `n`.
/// Terms sharing a denominator are grouped over it, with their common factor
/// in front and the sign outside, so a group that recurs in another row reads
/// the same there (in text, `θ̇1 = (C3ω1 − S3ω2)/C2`, `θ̇3 = ω3 − S2(C3ω1 − S3ω2)/C2`).
pub fn layout(p: &Poly, n: &impl Notation) -> String {
    layout_in(p, n, Order::Equation)
}

/// One signed part of a written formula: a term, or the terms over one
/// denominator (numerators written positive, the denominator's exponents
/// positive).
enum Part {
    Term(Mono, i64),
    Over(Mono, Vec<(Mono, i64)>),
}

/// The parts of `p` in the order they are written, with term order `order`:
/// terms by [`term_key`] (then by degree for a matrix entry), grouped by
/// denominator with the undivided terms first; for a matrix entry a positive
/// part is moved to the front.
fn parts(p: &Poly, order: Order) -> Vec<Part> {
    let mut terms: Vec<(Mono, i64)> = p.terms().map(|(m, c)| (m.clone(), c)).collect();
    let n = p
        .vars()
        .iter()
        .map(|v| v.index().get() + 1)
        .max()
        .unwrap_or(0)
        .max(3);
    terms.sort_by_key(|(m, _)| term_key(m, n));
    if let Order::Entry { longer_first } = order {
        terms.sort_by_key(|(m, _)| {
            if longer_first {
                -(m.degree() as i64)
            } else {
                m.degree() as i64
            }
        });
    }
    // Group by denominator: the monomial of negative powers, written positive.
    let mut groups: Vec<(Mono, Vec<(Mono, i64)>)> = Vec::new();
    for (m, c) in terms {
        let mut denominator = Mono::ONE;
        for (v, e) in m.factors() {
            if e < 0 {
                denominator = denominator.shift(v, -e);
            }
        }
        let numerator = m.times(&denominator);
        match groups.iter_mut().find(|(d, _)| *d == denominator) {
            Some((_, g)) => g.push((numerator, c)),
            None => groups.push((denominator, vec![(numerator, c)])),
        }
    }
    groups.sort_by_key(|(d, _)| *d != Mono::ONE);
    let mut parts: Vec<Part> = Vec::new();
    for (d, g) in groups {
        if d == Mono::ONE {
            parts.extend(g.into_iter().map(|(m, c)| Part::Term(m, c)));
        } else {
            parts.push(Part::Over(d, g));
        }
    }
    let negative = |part: &Part| match part {
        Part::Term(_, c) => *c < 0,
        Part::Over(_, g) => g[0].1 < 0,
    };
    if let Order::Entry { .. } = order
        && parts.first().is_some_and(negative)
        && let Some(i) = parts.iter().position(|part| !negative(part))
    {
        let first = parts.remove(i);
        parts.insert(0, first);
    }
    parts
}

/// The terms of `p` in the order [`layout_in`] writes them, each as stored
/// (exponents of a denominator negative): what the JSON printer lists, so
/// that its term lists read in the order of the text beside them.
#[cfg(feature = "cli")]
pub(crate) fn written_terms(p: &Poly, order: Order) -> Vec<(Mono, i64)> {
    parts(p, order)
        .into_iter()
        .flat_map(|part| match part {
            Part::Term(m, c) => vec![(m, c)],
            Part::Over(d, g) => g.into_iter().map(|(m, c)| (m.over(&d), c)).collect(),
        })
        .collect()
}

/// Lays out a polynomial with the term order `order`.
pub fn layout_in(p: &Poly, n: &impl Notation, order: Order) -> String {
    if p.is_zero() {
        return n.number(0);
    }
    let mut written = Vec::new();
    for part in parts(p, order) {
        let (d, g) = match part {
            Part::Term(m, c) => {
                written.push((c < 0, magnitude(&m, c, n)));
                continue;
            }
            Part::Over(d, g) => (d, g),
        };
        if let [(m, c)] = &g[..] {
            let (m, c) = (m, *c);
            let num = magnitude(m, c, n);
            written.push((
                c < 0,
                n.quotient("", &num, false, &factors(&d, n), d.degree() > 1),
            ));
            continue;
        }
        let vars: std::collections::BTreeSet<Var> = g
            .iter()
            .flat_map(|(m, _)| m.factors().map(|(v, _)| v))
            .collect();
        let common = vars.into_iter().fold(Mono::ONE, |acc, v| {
            let e = g.iter().map(|(m, _)| m.exp(v)).min().unwrap_or(0);
            acc.shift(v, e.max(0))
        });
        // The sign of the group's first term goes outside: `− S2(C3ω1 − S3ω2)/C2`.
        let neg = g[0].1 < 0;
        let inner: Vec<(bool, String)> = g
            .iter()
            .map(|(m, c)| {
                let c = if neg { -c } else { *c };
                (c < 0, magnitude(&m.over(&common), c, n))
            })
            .collect();
        let front = factors(&common, n);
        written.push((
            neg,
            n.quotient(
                &front,
                &join(&inner, n),
                true,
                &factors(&d, n),
                d.degree() > 1,
            ),
        ));
    }
    join(&written, n)
}

/// Lays out the entries of a matrix with one term order for all of them: the
/// entries that mix signs put their positive term first, and the longer or
/// shorter product they then start with decides for the entries whose terms
/// share a sign, so every entry of the matrix has the same shape (Kamman's
/// body 3-2-1 `C1S2S3 − S1C3` beside `S1S2S3 + C1C3`).
pub fn matrix(m: &[[Poly; 3]; 3], n: &impl Notation) -> [[String; 3]; 3] {
    let order = matrix_order(m.iter().flatten());
    std::array::from_fn(|i| std::array::from_fn(|j| layout_in(&m[i][j], n, order)))
}

/// The term order of a matrix's entries: see [`matrix`].
pub(crate) fn matrix_order<'a>(entries: impl Iterator<Item = &'a Poly>) -> Order {
    let mut votes = 0i32;
    for p in entries {
        let terms: Vec<(&Mono, i64)> = p.terms().collect();
        if let [(a, x), (b, y)] = terms[..]
            && (x < 0) != (y < 0)
            && a.degree() != b.degree()
        {
            let positive_is_longer = if x > 0 {
                a.degree() > b.degree()
            } else {
                b.degree() > a.degree()
            };
            votes += if positive_is_longer { 1 } else { -1 };
        }
    }
    Order::Entry {
        longer_first: votes >= 0,
    }
}
