//! Exact differentiation. Angles depend on time, so `d/dt Sk = Ck θ̇k`,
//! `d/dt Ck = −Sk θ̇k` and `d/dt θ̇k = θ̈k`; the product (and, for negative
//! exponents, quotient) rule does the rest. Partial derivatives with respect
//! to one angle, for the Jacobians, follow the same rules with `∂Sk/∂θk = Ck`.

use crate::poly::{Index, Mono, Poly, Var};

/// The derivative of one symbol, or `None` for the symbols that are not
/// functions of time here (accelerations and ω components are inputs) and
/// for the half angles, whose derivatives carry a factor ½ that integer
/// coefficients cannot hold (no stage asks for them).
fn derivative_of(v: Var) -> Option<Poly> {
    let k = v.index();
    let rate = Mono::var(Var::Rate(k));
    match v {
        Var::Sin(_) => Some(Poly::term(Mono::var(Var::Cos(k)).times(&rate), 1)),
        Var::Cos(_) => Some(Poly::term(Mono::var(Var::Sin(k)).times(&rate), -1)),
        Var::Rate(_) => Some(Poly::var(Var::Accel(k))),
        Var::Accel(_) | Var::Omega(..) | Var::OmegaDot(..) | Var::HalfSin(_) | Var::HalfCos(_) => {
            None
        }
    }
}

/// `c · e`, the coefficient the power rule gives; panics rather than wrap.
fn times_exponent(c: i64, e: i8) -> i64 {
    c.checked_mul(i64::from(e))
        .expect("a coefficient left the i64 range")
}

/// `d/dt p`.
///
/// # Panics
/// If `p` contains accelerations, ω components or half angles: their
/// derivatives are not part of the model, and no stage asks for them; and if
/// a coefficient leaves the `i64` range (the overflow policy of [`Poly`]).
pub fn time_derivative(p: &Poly) -> Poly {
    let mut out = Poly::zero();
    for (m, c) in p.terms() {
        for (v, e) in m.factors() {
            let dv = derivative_of(v)
                .unwrap_or_else(|| panic!("{v:?} is an input, not a function of time"));
            let rest = Poly::term(m.clone().shift(v, -1), times_exponent(c, e));
            out = &out + &(&rest * &dv);
        }
    }
    out
}

/// `∂p/∂θk` (0-based `k`), treating every other symbol as a constant.
///
/// # Panics
/// If `p` contains rates, accelerations, ω components or half angles: a
/// partial derivative with respect to an angle is only asked of functions of
/// the angles; and if a coefficient leaves the `i64` range.
pub fn angle_partial(p: &Poly, k: Index) -> Poly {
    let mut out = Poly::zero();
    for (m, c) in p.terms() {
        for (v, e) in m.factors() {
            let dv = match v {
                Var::Sin(j) if j == k => Poly::var(Var::Cos(k)),
                Var::Cos(j) if j == k => Poly::term(Mono::var(Var::Sin(k)), -1),
                Var::Sin(_) | Var::Cos(_) => continue,
                _ => panic!("{v:?} is not a function of the angles"),
            };
            let rest = Poly::term(m.clone().shift(v, -1), times_exponent(c, e));
            out = &out + &(&rest * &dv);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> Poly {
        s.parse().unwrap()
    }

    #[test]
    fn chain_rule_for_each_symbol() {
        assert_eq!(time_derivative(&p("S1")), p("C1θ̇1"));
        assert_eq!(time_derivative(&p("C2")), p("-S2θ̇2"));
        assert_eq!(time_derivative(&p("θ̇3")), p("θ̈3"));
        assert_eq!(time_derivative(&p("7")), p("0"));
    }

    #[test]
    fn product_and_quotient_rules() {
        assert_eq!(
            time_derivative(&p("S1C2θ̇3")),
            p("C1C2θ̇1θ̇3 - S1S2θ̇2θ̇3 + S1C2θ̈3")
        );
        assert_eq!(time_derivative(&p("S1^2")), p("2S1C1θ̇1"));
        assert_eq!(time_derivative(&p("1/C2")), p("S2θ̇2/C2^2"));
    }

    #[test]
    fn partials_hold_the_other_angles_fixed() {
        let k = Index::new;
        assert_eq!(angle_partial(&p("S1C2"), k(0)), p("C1C2"));
        assert_eq!(angle_partial(&p("S1C2"), k(1)), p("-S1S2"));
        assert_eq!(angle_partial(&p("S1C2"), k(2)), p("0"));
        assert_eq!(angle_partial(&p("C3^2 - 4"), k(2)), p("-2S3C3"));
        assert_eq!(angle_partial(&p("S5C4"), k(4)), p("C5C4"));
    }

    #[test]
    #[should_panic(expected = "not a function of the angles")]
    fn partials_refuse_rates() {
        angle_partial(&p("S1θ̇1"), Index::new(0));
    }

    #[test]
    #[should_panic(expected = "is an input")]
    fn inputs_are_not_differentiated() {
        time_derivative(&p("ω1"));
    }

    #[test]
    #[should_panic(expected = "a coefficient left the i64 range")]
    fn the_power_rule_refuses_to_overflow() {
        let big = Poly::term(Mono::var(Var::sin(0)).shift(Var::sin(0), 99), i64::MAX / 2);
        time_derivative(&big);
    }

    #[test]
    fn a_fifth_angle_differentiates_like_the_first() {
        assert_eq!(time_derivative(&p("S5C7")), p("C5C7θ̇5 - S5S7θ̇7"));
    }
}
