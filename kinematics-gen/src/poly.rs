//! The term representation: exact polynomials with integer coefficients in the
//! sines and cosines of the three angles, their rates and accelerations, and the
//! components of ω.
//!
//! Every quantity of a rotation sequence is such a polynomial, except that the
//! inverse rate maps divide by cos θ2 or sin θ2; exponents may therefore be
//! negative, which makes a [`Poly`] a Laurent polynomial. Terms live in a
//! `BTreeMap`, so iteration order, and with it every printed or emitted form,
//! is deterministic.

use kinematics_spec::SingularFactor;
use std::collections::BTreeMap;
use std::ops::{Add, Mul, Neg, Sub};

/// One symbol of the term language. The index `k` is 0-based (`Sin(0)` is S1)
/// and at most 2: a function given a symbol with a larger index panics (there
/// is no θ4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Var {
    /// sin θk+1, written `Sk+1`.
    Sin(u8),
    /// cos θk+1, written `Ck+1`.
    Cos(u8),
    /// The angle rate θ̇k+1.
    Rate(u8),
    /// The angle acceleration θ̈k+1.
    Accel(u8),
    /// The body component ωk+1 of the angular velocity (along body axis
    /// k+1), an input of `rates_from_omega_body`.
    Omega(u8),
    /// The body component ω̇k+1 of the angular acceleration, an input of
    /// `accels_from_omega_dot_body`.
    OmegaDot(u8),
    /// The base component Ωk+1 of the angular velocity (along base axis
    /// k+1), an input of `rates_from_omega_base`.
    OmegaBase(u8),
    /// The base component Ω̇k+1 of the angular acceleration, an input of
    /// `accels_from_omega_dot_base`.
    OmegaDotBase(u8),
}

const VARS: usize = 24;

const EXPONENT_OVERFLOW: &str = "an exponent left the i8 range";
const COEFFICIENT_OVERFLOW: &str = "a coefficient left the i64 range";

impl Var {
    fn slot(self) -> usize {
        let kind = match self {
            Var::Sin(_) => 0,
            Var::Cos(_) => 1,
            Var::Rate(_) => 2,
            Var::Accel(_) => 3,
            Var::Omega(_) => 4,
            Var::OmegaDot(_) => 5,
            Var::OmegaBase(_) => 6,
            Var::OmegaDotBase(_) => 7,
        };
        let k = self.index();
        assert!(k < 3, "{self:?}: a symbol's index is 0, 1 or 2");
        3 * kind + k as usize
    }

    fn from_slot(slot: usize) -> Var {
        let k = (slot % 3) as u8;
        match slot / 3 {
            0 => Var::Sin(k),
            1 => Var::Cos(k),
            2 => Var::Rate(k),
            3 => Var::Accel(k),
            4 => Var::Omega(k),
            5 => Var::OmegaDot(k),
            6 => Var::OmegaBase(k),
            _ => Var::OmegaDotBase(k),
        }
    }

    /// All symbols, in slot order.
    pub fn all() -> impl Iterator<Item = Var> {
        (0..VARS).map(Var::from_slot)
    }

    /// The symbol of a singular factor: `C2` for cos θ2, `S2` for sin θ2.
    pub fn factor(f: SingularFactor) -> Var {
        if f.is_sine() {
            Var::Sin(1)
        } else {
            Var::Cos(1)
        }
    }

    /// The other trigonometric function of θ2 than the singular factor: the
    /// entry of `[R]` that θ2 is read from, against the factor.
    pub fn cofactor(f: SingularFactor) -> Var {
        if f.is_sine() {
            Var::Cos(1)
        } else {
            Var::Sin(1)
        }
    }

    /// The 0-based index of the angle (or component) this symbol belongs to.
    pub fn index(self) -> u8 {
        match self {
            Var::Sin(k)
            | Var::Cos(k)
            | Var::Rate(k)
            | Var::Accel(k)
            | Var::Omega(k)
            | Var::OmegaDot(k)
            | Var::OmegaBase(k)
            | Var::OmegaDotBase(k) => k,
        }
    }
}

/// A product of symbols with integer (possibly negative) exponents.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Mono([i8; VARS]);

impl Mono {
    /// The empty product, 1.
    pub const ONE: Mono = Mono([0; VARS]);

    /// The single symbol `v`.
    pub fn var(v: Var) -> Mono {
        let mut m = Mono::ONE;
        m.0[v.slot()] = 1;
        m
    }

    /// The exponent of `v` in this product.
    pub fn exp(&self, v: Var) -> i8 {
        self.0[v.slot()]
    }

    /// This product with the exponent of `v` changed by `by`; panics if the
    /// exponent leaves the `i8` range.
    pub fn shift(mut self, v: Var, by: i8) -> Mono {
        let e = &mut self.0[v.slot()];
        *e = e.checked_add(by).expect(EXPONENT_OVERFLOW);
        self
    }

    /// The symbols with a non-zero exponent, in slot order.
    pub fn factors(&self) -> impl Iterator<Item = (Var, i8)> + '_ {
        self.0
            .iter()
            .enumerate()
            .filter(|(_, e)| **e != 0)
            .map(|(s, e)| (Var::from_slot(s), *e))
    }

    /// The product of two monomials; panics if an exponent leaves the `i8`
    /// range ([`Mono::checked_times`] returns `None` instead).
    pub fn times(&self, other: &Mono) -> Mono {
        self.checked_times(other).expect(EXPONENT_OVERFLOW)
    }

    /// The product, or `None` if an exponent leaves the `i8` range.
    pub fn checked_times(&self, other: &Mono) -> Option<Mono> {
        let mut m = *self;
        for (a, b) in m.0.iter_mut().zip(other.0) {
            *a = a.checked_add(b)?;
        }
        Some(m)
    }

    /// The quotient, or `None` if an exponent leaves the `i8` range.
    pub fn checked_over(&self, other: &Mono) -> Option<Mono> {
        let mut m = *self;
        for (a, b) in m.0.iter_mut().zip(other.0) {
            *a = a.checked_sub(b)?;
        }
        Some(m)
    }

    /// The quotient of two monomials; panics if an exponent leaves the `i8`
    /// range ([`Mono::checked_over`] returns `None` instead).
    pub fn over(&self, other: &Mono) -> Mono {
        self.checked_over(other).expect(EXPONENT_OVERFLOW)
    }

    /// Sum of the absolute exponents: the number of factors when written out.
    pub fn degree(&self) -> u32 {
        self.0.iter().map(|e| e.unsigned_abs() as u32).sum()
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
        let c = self.terms.entry(mono).or_insert(0);
        *c = c.checked_add(coef).expect(COEFFICIENT_OVERFLOW);
        if *c == 0 {
            self.terms.remove(&mono);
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
                p.add_term(m.shift(v, -1), c);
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

    /// `self · rhs`, or `None` if a coefficient or an exponent overflows: for
    /// readers of untrusted text; the engine's own formulas stay far inside.
    pub fn checked_mul(&self, rhs: &Poly) -> Option<Poly> {
        let mut p = Poly::zero();
        for (a, x) in self.terms() {
            for (b, y) in rhs.terms() {
                let c = x.checked_mul(y)?;
                let m = a.checked_times(b)?;
                let sum = p.coef(&m).checked_add(c)?;
                p.add_term(m, sum - p.coef(&m));
            }
        }
        Some(p)
    }

    /// `self + sign · rhs` (`sign` is ±1), or `None` if a coefficient overflows.
    pub fn checked_add(&self, rhs: &Poly, sign: i64) -> Option<Poly> {
        let mut p = self.clone();
        for (m, c) in rhs.terms() {
            let c = c.checked_mul(sign)?;
            let sum = p.coef(m).checked_add(c)?;
            p.add_term(*m, sum - p.coef(m));
        }
        Some(p)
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
            p.add_term(*m, c);
        }
        p
    }
}

impl Sub for &Poly {
    type Output = Poly;
    fn sub(self, rhs: &Poly) -> Poly {
        let mut p = self.clone();
        for (m, c) in rhs.terms() {
            p.add_term(*m, c.checked_neg().expect(COEFFICIENT_OVERFLOW));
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
                .map(|(m, c)| (*m, c.checked_neg().expect(COEFFICIENT_OVERFLOW)))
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
pub fn symbols(v: fn(u8) -> Var) -> PolyVector {
    std::array::from_fn(|k| Poly::var(v(k as u8)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[should_panic(expected = "Sin(3): a symbol's index is 0, 1 or 2")]
    fn a_fourth_angle_is_refused_not_read_as_another_symbol() {
        let _ = Poly::var(Var::Sin(3));
    }

    #[test]
    #[should_panic(expected = "a coefficient left the i64 range")]
    fn coefficient_overflow_panics_in_every_build() {
        let _ = &Poly::constant(i64::MAX) + &Poly::constant(1);
    }

    #[test]
    #[should_panic(expected = "an exponent left the i8 range")]
    fn exponent_overflow_panics_in_every_build() {
        let m = Mono::ONE.shift(Var::Cos(1), 100);
        let _ = m.times(&m);
    }

    #[test]
    fn arithmetic_cancels_terms() {
        let s = Poly::var(Var::Sin(0));
        let c = Poly::var(Var::Cos(0));
        let sum = &(&s * &c) - &(&c * &s);
        assert!(sum.is_zero());
        let square = &(&s + &c) * &(&s + &c);
        assert_eq!(square.len(), 3);
        assert_eq!(
            square.coef(&Mono::var(Var::Sin(0)).times(&Mono::var(Var::Cos(0)))),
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
        let high = Poly::term(Mono::var(Var::Sin(0)).shift(Var::Sin(0), 126), 1);
        assert_eq!(high.checked_mul(&s), None);
        assert_eq!(s.checked_mul(&s), Some(&s * &s));
    }

    #[test]
    fn degrees_and_lowest_powers() {
        let p: Poly = "S1^2/C2 + C2^2S3".parse().unwrap();
        let degrees: Vec<u32> = p.terms().map(|(m, _)| m.degree()).collect();
        assert_eq!(degrees.iter().sum::<u32>(), 6);
        assert_eq!(p.min_exp(Var::Cos(1)), -1);
        assert_eq!(p.min_exp(Var::Sin(2)), 0);
        assert_eq!(p.min_exp(Var::Sin(0)), 0);
        assert_eq!("S1 + S1^3".parse::<Poly>().unwrap().min_exp(Var::Sin(0)), 1);
    }

    #[test]
    fn negative_exponents_cancel() {
        let c = Mono::var(Var::Cos(1));
        let m = c.over(&c);
        assert_eq!(m, Mono::ONE);
        assert_eq!(m.degree(), 0);
        assert_eq!(c.shift(Var::Cos(1), -2).exp(Var::Cos(1)), -1);
    }

    #[test]
    fn linear_coefficient_extracts_rate_columns() {
        let p: Poly = "S2θ̇1 + C2θ̇2θ̇3 - θ̇3".parse().unwrap();
        assert_eq!(p.linear_coefficient(Var::Rate(0)), "S2".parse().unwrap());
        assert_eq!(
            p.linear_coefficient(Var::Rate(2)),
            "C2θ̇2 - 1".parse().unwrap()
        );
    }

    #[test]
    fn eval_uses_exponents() {
        let p: Poly = "2S1^2/C2 - ω3".parse().unwrap();
        let v = p.eval(|v| match v {
            Var::Sin(0) => 3.0,
            Var::Cos(1) => 2.0,
            Var::Omega(2) => 1.0,
            _ => 0.0,
        });
        assert_eq!(v, 8.0);
    }
}
