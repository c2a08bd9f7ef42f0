//! The term representation: exact polynomials with integer coefficients in the
//! sines and cosines of the angles (and of their halves), their rates and
//! accelerations, and the components of ω and ω̇, for any number of angles.
//!
//! Every quantity of a rotation sequence is such a polynomial, except that the
//! inverse rate maps divide by cos θ2 or sin θ2; exponents may therefore be
//! negative, which makes a [`Poly`] a Laurent polynomial. Terms live in a
//! `BTreeMap`, so iteration order, and with it every printed or emitted form,
//! is deterministic.

use kinematics_spec::{Along, Component, SingularFactor};
use std::cmp::Ordering;
use std::collections::BTreeMap;
use std::collections::btree_map::Entry;
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

/// The 0-based position of an angle (or of a vector's component) in its
/// array: `Index::new(0)` is θ1. Any number of angles fits, so a chain of n
/// joints is written with the same symbols as a rotation sequence.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Index(u16);

impl Index {
    /// The index `k` (0-based); panics past 65 535, a size no kinematic
    /// chain has.
    pub fn new(k: usize) -> Index {
        Index(u16::try_from(k).expect("an index fits in 16 bits"))
    }

    /// The 0-based position.
    pub fn get(self) -> usize {
        usize::from(self.0)
    }
}

/// The 1-based label the tables print: `Index::new(0)` is `1`.
impl fmt::Display for Index {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.get() + 1)
    }
}

/// One symbol of the term language, naming what it is. Each kind is ordered
/// before the next, and within a kind by index, which gives the canonical
/// term order of every printed form.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Var {
    /// sin θk, written `Sk`.
    Sin(Index),
    /// cos θk, written `Ck`.
    Cos(Index),
    /// sin(θk/2), the half-angle sine of the Euler parameters, written `Sk`
    /// under a heading that says so.
    HalfSin(Index),
    /// cos(θk/2), written `Ck` likewise.
    HalfCos(Index),
    /// The angle rate θ̇k.
    Rate(Index),
    /// The angle acceleration θ̈k.
    Accel(Index),
    /// Component k of the angular velocity along body axes (ωk) or base
    /// axes (Ωk), an input of the rate maps.
    Omega(Along, Index),
    /// Component k of the angular acceleration along body axes (ω̇k) or base
    /// axes (Ω̇k), an input of the second-order inverse maps.
    OmegaDot(Along, Index),
}

const EXPONENT_OVERFLOW: &str = "an exponent left the i8 range";
const COEFFICIENT_OVERFLOW: &str = "a coefficient left the i64 range";

impl Var {
    /// sin θk (0-based `k`).
    pub fn sin(k: usize) -> Var {
        Var::Sin(Index::new(k))
    }

    /// cos θk (0-based `k`).
    pub fn cos(k: usize) -> Var {
        Var::Cos(Index::new(k))
    }

    /// The symbol of entry `k` of a vector quantity, the one the engine
    /// writes for the same quantity when it is an input (Ω2 for the base
    /// components of ω).
    pub fn component(c: Component, k: Index) -> Var {
        match c {
            Component::Omega(along) => Var::Omega(along, k),
            Component::Rate => Var::Rate(k),
            Component::OmegaDot(along) => Var::OmegaDot(along, k),
            Component::Accel => Var::Accel(k),
        }
    }

    /// The symbol of a singular factor: `C2` for cos θ2, `S2` for sin θ2.
    pub fn factor(f: SingularFactor) -> Var {
        if f.is_sine() {
            Var::sin(1)
        } else {
            Var::cos(1)
        }
    }

    /// The other trigonometric function of θ2 than the singular factor: the
    /// entry of `[R]` that θ2 is read from, against the factor.
    pub(crate) fn cofactor(f: SingularFactor) -> Var {
        if f.is_sine() {
            Var::cos(1)
        } else {
            Var::sin(1)
        }
    }

    /// The 0-based index of the angle (or component) this symbol belongs to.
    pub fn index(self) -> Index {
        match self {
            Var::Sin(k)
            | Var::Cos(k)
            | Var::HalfSin(k)
            | Var::HalfCos(k)
            | Var::Rate(k)
            | Var::Accel(k)
            | Var::Omega(_, k)
            | Var::OmegaDot(_, k) => k,
        }
    }

    /// Whether this is the sine or cosine of an angle or of a half angle.
    pub fn is_trigonometric(self) -> bool {
        matches!(
            self,
            Var::Sin(_) | Var::Cos(_) | Var::HalfSin(_) | Var::HalfCos(_)
        )
    }
}

/// A product of symbols with integer (possibly negative) exponents, stored
/// sparsely: the symbols with a non-zero exponent, in symbol order, so that
/// any number of symbols fits.
///
/// Its order is that of the dense exponent vectors over all symbols, in
/// symbol order: the first symbol where two products differ decides, by the
/// larger exponent. (Sorting by that rule is what gives every table its term
/// order; see `emit::layout` for the order a printer shows.)
#[derive(Clone, Debug, PartialEq, Eq, Hash, Default)]
pub struct Mono(Vec<(Var, i8)>);

impl Ord for Mono {
    fn cmp(&self, other: &Mono) -> Ordering {
        let (mut a, mut b) = (self.0.iter().peekable(), other.0.iter().peekable());
        loop {
            let (x, y) = match (a.peek(), b.peek()) {
                (None, None) => return Ordering::Equal,
                (Some(&&(_, e)), None) => (e, 0),
                (None, Some(&&(_, e))) => (0, e),
                (Some(&&(v, e)), Some(&&(w, f))) => match v.cmp(&w) {
                    Ordering::Equal => {
                        a.next();
                        b.next();
                        if e == f {
                            continue;
                        }
                        (e, f)
                    }
                    Ordering::Less => (e, 0),
                    Ordering::Greater => (0, f),
                },
            };
            return x.cmp(&y);
        }
    }
}

impl PartialOrd for Mono {
    fn partial_cmp(&self, other: &Mono) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Mono {
    /// The empty product, 1.
    pub const ONE: Mono = Mono(Vec::new());

    /// The single symbol `v`.
    pub fn var(v: Var) -> Mono {
        Mono(vec![(v, 1)])
    }

    /// The exponent of `v` in this product.
    pub fn exp(&self, v: Var) -> i8 {
        match self.0.binary_search_by(|(w, _)| w.cmp(&v)) {
            Ok(i) => self.0[i].1,
            Err(_) => 0,
        }
    }

    /// This product with the exponent of `v` changed by `by`; panics if the
    /// exponent leaves the `i8` range.
    pub fn shift(mut self, v: Var, by: i8) -> Mono {
        match self.0.binary_search_by(|(w, _)| w.cmp(&v)) {
            Ok(i) => {
                let e = self.0[i].1.checked_add(by).expect(EXPONENT_OVERFLOW);
                if e == 0 {
                    self.0.remove(i);
                } else {
                    self.0[i].1 = e;
                }
            }
            Err(i) if by != 0 => self.0.insert(i, (v, by)),
            Err(_) => {}
        }
        self
    }

    /// The symbols with a non-zero exponent, in symbol order.
    pub fn factors(&self) -> impl Iterator<Item = (Var, i8)> + '_ {
        self.0.iter().copied()
    }

    /// The product of two monomials; panics if an exponent leaves the `i8`
    /// range ([`Mono::checked_times`] returns `None` instead).
    pub fn times(&self, other: &Mono) -> Mono {
        self.checked_times(other).expect(EXPONENT_OVERFLOW)
    }

    /// The product, or `None` if an exponent leaves the `i8` range.
    pub fn checked_times(&self, other: &Mono) -> Option<Mono> {
        self.merge(other, i8::checked_add)
    }

    /// The quotient, or `None` if an exponent leaves the `i8` range.
    pub fn checked_over(&self, other: &Mono) -> Option<Mono> {
        self.merge(other, i8::checked_sub)
    }

    /// The exponents of both, combined symbol by symbol with `op` (an
    /// absent symbol has exponent 0), dropping those that come out 0.
    fn merge(&self, other: &Mono, op: fn(i8, i8) -> Option<i8>) -> Option<Mono> {
        let mut out = Vec::with_capacity(self.0.len() + other.0.len());
        let (mut a, mut b) = (self.0.iter().peekable(), other.0.iter().peekable());
        loop {
            let (v, e) = match (a.peek(), b.peek()) {
                (None, None) => break,
                (Some(&&(v, e)), None) => {
                    a.next();
                    (v, op(e, 0)?)
                }
                (None, Some(&&(w, f))) => {
                    b.next();
                    (w, op(0, f)?)
                }
                (Some(&&(v, e)), Some(&&(w, f))) => match v.cmp(&w) {
                    Ordering::Equal => {
                        a.next();
                        b.next();
                        (v, op(e, f)?)
                    }
                    Ordering::Less => {
                        a.next();
                        (v, op(e, 0)?)
                    }
                    Ordering::Greater => {
                        b.next();
                        (w, op(0, f)?)
                    }
                },
            };
            if e != 0 {
                out.push((v, e));
            }
        }
        Some(Mono(out))
    }

    /// The quotient of two monomials; panics if an exponent leaves the `i8`
    /// range ([`Mono::checked_over`] returns `None` instead).
    pub fn over(&self, other: &Mono) -> Mono {
        self.checked_over(other).expect(EXPONENT_OVERFLOW)
    }

    /// Sum of the absolute exponents: the number of factors when written out.
    pub fn degree(&self) -> u32 {
        self.0.iter().map(|(_, e)| e.unsigned_abs() as u32).sum()
    }
}

/// A Laurent polynomial with integer coefficients over [`Var`]; zero terms are
/// never stored, so structural equality is equality of expanded forms.
///
/// The operators (`+`, `-`, `*`, negation) and [`Poly::add_term`] panic, in
/// every build, if a coefficient leaves the `i64` range or an exponent the
/// `i8` range, rather than wrap into a wrong formula; [`Poly::checked_mul`]
/// and [`Poly::checked_add`] return `None` instead. The engine's own
/// formulas stay far inside both (coefficients below 100, exponents below 8).
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Poly {
    terms: BTreeMap<Mono, i64>,
}

impl Poly {
    /// The zero polynomial.
    pub fn zero() -> Poly {
        Poly::default()
    }

    /// The constant `k`.
    pub fn constant(k: i64) -> Poly {
        Poly::term(Mono::ONE, k)
    }

    /// The single symbol `v`.
    pub fn var(v: Var) -> Poly {
        Poly::term(Mono::var(v), 1)
    }

    /// `coef · mono`.
    pub fn term(mono: Mono, coef: i64) -> Poly {
        let mut p = Poly::zero();
        p.add_term(mono, coef);
        p
    }

    /// Adds `coef · mono` in place, dropping the term if it cancels.
    pub fn add_term(&mut self, mono: Mono, coef: i64) {
        if coef == 0 {
            return;
        }
        match self.terms.entry(mono) {
            Entry::Vacant(v) => {
                v.insert(coef);
            }
            Entry::Occupied(mut o) => {
                let c = o.get().checked_add(coef).expect(COEFFICIENT_OVERFLOW);
                if c == 0 {
                    o.remove();
                } else {
                    *o.get_mut() = c;
                }
            }
        }
    }

    /// Whether this is the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// The terms in canonical order.
    pub fn terms(&self) -> impl Iterator<Item = (&Mono, i64)> {
        self.terms.iter().map(|(m, c)| (m, *c))
    }

    /// The number of terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// Whether the polynomial has no terms (is zero).
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    /// The coefficient of `mono` (0 if absent).
    pub fn coef(&self, mono: &Mono) -> i64 {
        self.terms.get(mono).copied().unwrap_or(0)
    }

    /// Multiplies every term by `mono`.
    pub fn times_mono(&self, mono: &Mono) -> Poly {
        Poly {
            terms: self
                .terms
                .iter()
                .map(|(m, c)| (m.times(mono), *c))
                .collect(),
        }
    }

    /// The part of a polynomial linear in `v`, divided by `v`: the coefficient
    /// of `v` when the polynomial is read as `a·v + b` with `b` free of `v`.
    pub fn linear_coefficient(&self, v: Var) -> Poly {
        let mut p = Poly::zero();
        for (m, c) in self.terms() {
            if m.exp(v) == 1 {
                p.add_term(m.clone().shift(v, -1), c);
            }
        }
        p
    }

    /// Evaluates the polynomial with `value` giving each symbol's value.
    pub fn eval(&self, value: impl Fn(Var) -> f64) -> f64 {
        self.terms()
            .map(|(m, c)| {
                m.factors()
                    .fold(c as f64, |acc, (v, e)| acc * value(v).powi(e as i32))
            })
            .sum()
    }

    /// The same polynomial with every sine and cosine of an angle replaced by
    /// that of its half: how a table of Euler parameters, whose heading says
    /// `Sk = sin(θk/2)`, reads back into the engine's symbols.
    pub fn halved(&self) -> Poly {
        let half = |v: Var| match v {
            Var::Sin(k) => Var::HalfSin(k),
            Var::Cos(k) => Var::HalfCos(k),
            other => other,
        };
        let mut p = Poly::zero();
        for (m, c) in self.terms() {
            let m = m
                .factors()
                .fold(Mono::ONE, |acc, (v, e)| acc.shift(half(v), e));
            p.add_term(m, c);
        }
        p
    }

    /// `self · rhs`, or `None` if a coefficient or an exponent overflows: for
    /// readers of untrusted text; the engine's own formulas stay far inside.
    pub fn checked_mul(&self, rhs: &Poly) -> Option<Poly> {
        let mut p = Poly::zero();
        for (a, x) in self.terms() {
            for (b, y) in rhs.terms() {
                let c = x.checked_mul(y)?;
                let m = a.checked_times(b)?;
                p.coef(&m).checked_add(c)?;
                p.add_term(m, c);
            }
        }
        Some(p)
    }

    /// `self + sign · rhs` (`sign` is ±1), or `None` if a coefficient overflows.
    pub fn checked_add(&self, rhs: &Poly, sign: i64) -> Option<Poly> {
        let mut p = self.clone();
        for (m, c) in rhs.terms() {
            let c = c.checked_mul(sign)?;
            p.coef(m).checked_add(c)?;
            p.add_term(m.clone(), c);
        }
        Some(p)
    }

    /// Whether some term holds a half-angle sine or cosine (the Euler
    /// parameters).
    pub fn has_half_angles(&self) -> bool {
        self.vars()
            .iter()
            .any(|v| matches!(v, Var::HalfSin(_) | Var::HalfCos(_)))
    }

    /// The symbols that occur in some term, in symbol order.
    pub fn vars(&self) -> std::collections::BTreeSet<Var> {
        self.terms
            .keys()
            .flat_map(|m| m.factors().map(|(v, _)| v))
            .collect()
    }

    /// The lowest power of `v` over all terms (0 for the zero polynomial).
    pub fn min_exp(&self, v: Var) -> i8 {
        self.terms.keys().map(|m| m.exp(v)).min().unwrap_or(0)
    }
}

impl Add for &Poly {
    type Output = Poly;
    fn add(self, rhs: &Poly) -> Poly {
        let mut p = self.clone();
        for (m, c) in rhs.terms() {
            p.add_term(m.clone(), c);
        }
        p
    }
}

impl Sub for &Poly {
    type Output = Poly;
    fn sub(self, rhs: &Poly) -> Poly {
        let mut p = self.clone();
        for (m, c) in rhs.terms() {
            p.add_term(m.clone(), c.checked_neg().expect(COEFFICIENT_OVERFLOW));
        }
        p
    }
}

impl Neg for &Poly {
    type Output = Poly;
    fn neg(self) -> Poly {
        Poly {
            terms: self
                .terms
                .iter()
                .map(|(m, c)| (m.clone(), c.checked_neg().expect(COEFFICIENT_OVERFLOW)))
                .collect(),
        }
    }
}

impl Mul for &Poly {
    type Output = Poly;
    fn mul(self, rhs: &Poly) -> Poly {
        let mut p = Poly::zero();
        for (a, x) in self.terms() {
            for (b, y) in rhs.terms() {
                p.add_term(a.times(b), x.checked_mul(y).expect(COEFFICIENT_OVERFLOW));
            }
        }
        p
    }
}

/// A 3×3 matrix of polynomials, row-major.
pub type PolyMatrix = [[Poly; 3]; 3];

/// A 3-vector of polynomials.
pub type PolyVector = [Poly; 3];

/// The matrix product `a · b`.
pub fn matmul(a: &PolyMatrix, b: &PolyMatrix) -> PolyMatrix {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| (0..3).fold(Poly::zero(), |acc, k| &acc + &(&a[i][k] * &b[k][j])))
    })
}

/// The matrix-vector product `a · x`.
pub fn matvec(a: &PolyMatrix, x: &PolyVector) -> PolyVector {
    std::array::from_fn(|i| (0..3).fold(Poly::zero(), |acc, k| &acc + &(&a[i][k] * &x[k])))
}

/// The transpose of `a`.
pub fn transpose(a: &PolyMatrix) -> PolyMatrix {
    std::array::from_fn(|i| std::array::from_fn(|j| a[j][i].clone()))
}

/// The vector `[v(0), v(1), v(2)]` of symbols, e.g. the rates θ̇.
pub fn symbols(v: impl Fn(Index) -> Var) -> PolyVector {
    std::array::from_fn(|k| Poly::var(v(Index::new(k))))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn any_number_of_angles_is_a_symbol_of_its_own() {
        let s4 = Poly::var(Var::sin(3));
        let s1 = Poly::var(Var::sin(0));
        assert_ne!(s4, s1);
        let p = &(&s4 * &s1) + &Poly::var(Var::Rate(Index::new(11)));
        assert_eq!(p.to_string(), "θ̇12 + S1S4");
        assert_eq!(Var::cos(300).index().get(), 300);
        assert_eq!(Index::new(9).to_string(), "10");
    }

    #[test]
    fn products_are_ordered_as_dense_exponent_vectors() {
        let m = |s: &str| -> Mono {
            let p: Poly = s.parse().unwrap();
            p.terms().next().unwrap().0.clone()
        };
        // The first symbol in symbol order decides, by the larger exponent;
        // an absent symbol has exponent 0.
        assert!(m("S1") > m("S2"));
        assert!(m("S1^2") > m("S1S2"));
        assert!(m("S1C1") < m("S1S2"));
        assert!(m("C1") > m("1/C2"));
        assert!(m("1/C1") < Mono::ONE);
        assert!(m("S3") > Mono::ONE);
        assert_eq!(m("S1S2").cmp(&m("S2S1")), Ordering::Equal);
        let mut all = vec![m("S2"), m("S1"), m("C1S2"), Mono::ONE, m("S1C3")];
        all.sort();
        assert_eq!(all, [Mono::ONE, m("S2"), m("C1S2"), m("S1"), m("S1C3")]);
    }

    #[test]
    fn shifting_to_zero_drops_the_symbol() {
        let m = Mono::var(Var::sin(1)).shift(Var::sin(1), -1);
        assert_eq!(m, Mono::ONE);
        assert_eq!(Mono::ONE.shift(Var::sin(0), 0), Mono::ONE);
        let m = Mono::var(Var::cos(2)).times(&Mono::var(Var::cos(2)).shift(Var::cos(2), -2));
        assert_eq!(m, Mono::ONE);
    }

    #[test]
    #[should_panic(expected = "a coefficient left the i64 range")]
    fn coefficient_overflow_panics_in_every_build() {
        let _ = &Poly::constant(i64::MAX) + &Poly::constant(1);
    }

    #[test]
    #[should_panic(expected = "an exponent left the i8 range")]
    fn exponent_overflow_panics_in_every_build() {
        let m = Mono::ONE.shift(Var::cos(1), 100);
        let _ = m.times(&m);
    }

    #[test]
    fn arithmetic_cancels_terms() {
        let s = Poly::var(Var::sin(0));
        let c = Poly::var(Var::cos(0));
        let sum = &(&s * &c) - &(&c * &s);
        assert!(sum.is_zero());
        let square = &(&s + &c) * &(&s + &c);
        assert_eq!(square.len(), 3);
        assert_eq!(
            square.coef(&Mono::var(Var::sin(0)).times(&Mono::var(Var::cos(0)))),
            2
        );
    }

    #[test]
    fn products_multiply_coefficients() {
        let p: Poly = "2S1".parse().unwrap();
        let q: Poly = "-3C1".parse().unwrap();
        assert_eq!(&p * &q, "-6S1C1".parse().unwrap());
        assert!(Poly::zero().is_empty() && Poly::zero().is_zero());
        assert!(!p.is_empty());
        assert_eq!(Poly::zero().len(), 0);
    }

    #[test]
    fn display_is_the_textbook_notation() {
        let p: Poly = "C1S2C3 + S1S3".parse().unwrap();
        assert_eq!(p.to_string(), crate::emit::text::poly(&p));
        assert_eq!(format!("{}", Poly::zero()), "0");
    }

    #[test]
    fn checked_arithmetic_refuses_overflow() {
        let big = Poly::constant(i64::MAX / 2 + 1);
        assert_eq!(big.checked_mul(&Poly::constant(2)), None);
        assert_eq!(big.checked_add(&big, 1), None);
        assert_eq!(big.checked_add(&big, -1), Some(Poly::zero()));
        let s: Poly = "S1".parse().unwrap();
        let high = Poly::term(Mono::var(Var::sin(0)).shift(Var::sin(0), 126), 1);
        assert_eq!(high.checked_mul(&s), None);
        assert_eq!(s.checked_mul(&s), Some(&s * &s));
    }

    #[test]
    fn degrees_and_lowest_powers() {
        let p: Poly = "S1^2/C2 + C2^2S3".parse().unwrap();
        let degrees: Vec<u32> = p.terms().map(|(m, _)| m.degree()).collect();
        assert_eq!(degrees.iter().sum::<u32>(), 6);
        assert_eq!(p.min_exp(Var::cos(1)), -1);
        assert_eq!(p.min_exp(Var::sin(2)), 0);
        assert_eq!(p.min_exp(Var::sin(0)), 0);
        assert_eq!("S1 + S1^3".parse::<Poly>().unwrap().min_exp(Var::sin(0)), 1);
    }

    #[test]
    fn negative_exponents_cancel() {
        let c = Mono::var(Var::cos(1));
        let m = c.over(&c);
        assert_eq!(m, Mono::ONE);
        assert_eq!(m.degree(), 0);
        assert_eq!(c.shift(Var::cos(1), -2).exp(Var::cos(1)), -1);
    }

    #[test]
    fn linear_coefficient_extracts_rate_columns() {
        let p: Poly = "S2θ̇1 + C2θ̇2θ̇3 - θ̇3".parse().unwrap();
        assert_eq!(
            p.linear_coefficient(Var::Rate(Index::new(0))),
            "S2".parse().unwrap()
        );
        assert_eq!(
            p.linear_coefficient(Var::Rate(Index::new(2))),
            "C2θ̇2 - 1".parse().unwrap()
        );
    }

    #[test]
    fn eval_uses_exponents() {
        let p: Poly = "2S1^2/C2 - ω3".parse().unwrap();
        let v = p.eval(|v| {
            if v == Var::sin(0) {
                3.0
            } else if v == Var::cos(1) {
                2.0
            } else if v == Var::Omega(Along::Body, Index::new(2)) {
                1.0
            } else {
                0.0
            }
        });
        assert_eq!(v, 8.0);
    }

    #[test]
    fn halving_turns_angles_into_half_angles_only() {
        let p: Poly = "2S1C3^2θ̇2 - C2/S1".parse().unwrap();
        let h = p.halved();
        let k = Index::new;
        let term = Mono::var(Var::HalfSin(k(0)))
            .times(&Mono::var(Var::HalfCos(k(2))).shift(Var::HalfCos(k(2)), 1))
            .times(&Mono::var(Var::Rate(k(1))));
        assert_eq!(h.coef(&term), 2);
        assert_eq!(h.len(), 2);
        assert!(h.has_half_angles() && !p.has_half_angles());
        assert!(
            h.vars()
                .iter()
                .all(|v| !matches!(v, Var::Sin(_) | Var::Cos(_)))
        );
        assert_eq!(
            h.to_string(),
            p.to_string(),
            "printed alike, under a heading"
        );
        assert_eq!(h.halved(), h);
    }
}
