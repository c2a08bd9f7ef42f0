//! Simplification modulo sin²θk + cos²θk = 1, in two flavours.
//!
//! * [`canonical`] is a normal form: it rewrites every `Ck²` as `1 − Sk²`, so
//!   two polynomials (without denominators) agree at every angle exactly when
//!   their canonical forms are equal. [`equivalent`] builds on it; tests use it
//!   to compare generated formulas with the references' tables.
//! * [`simplify`] gives the form a person would print: it tries each choice of
//!   which square to eliminate per angle, then applies the term-reducing rules
//!   below to a fixed point and keeps the shortest result. The rules are named
//!   as in egg, and each only ever lowers the number of terms:
//!   - `pythagorean`: `a·m·Sk² + a·m·Ck² → a·m`;
//!   - `one-minus-sin-sq`: `a·m − a·m·Sk² → a·m·Ck²`;
//!   - `one-minus-cos-sq`: `a·m − a·m·Ck² → a·m·Sk²`.

use crate::poly::{Mono, Poly, Var};

/// Which function's square survives a [`reduce`] for one angle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Keep {
    /// Rewrite `Ck²` as `1 − Sk²`.
    Sin,
    /// Rewrite `Sk²` as `1 − Ck²`.
    Cos,
}

/// Rewrites, for each angle k, every square of the function that `keep[k]`
/// eliminates. Negative exponents are left alone.
pub fn reduce(p: &Poly, keep: [Keep; 3]) -> Poly {
    let mut out = Poly::zero();
    let mut work: Vec<(Mono, i64)> = p.terms().map(|(m, c)| (*m, c)).collect();
    while let Some((m, c)) = work.pop() {
        let square = (0..3u8).find_map(|k| {
            let (gone, kept) = match keep[k as usize] {
                Keep::Sin => (Var::Cos(k), Var::Sin(k)),
                Keep::Cos => (Var::Sin(k), Var::Cos(k)),
            };
            (m.exp(gone) >= 2).then_some((gone, kept))
        });
        match square {
            Some((gone, kept)) => {
                let base = m.shift(gone, -2);
                work.push((base, c));
                work.push((base.shift(kept, 2), -c));
            }
            None => out.add_term(m, c),
        }
    }
    out
}

/// The canonical normal form: no cosine appears squared.
pub fn canonical(p: &Poly) -> Poly {
    reduce(p, [Keep::Sin; 3])
}

/// Multiplies by the smallest monomial that leaves no negative exponent.
pub fn clear_denominators(p: &Poly) -> Poly {
    let mut d = Mono::ONE;
    for v in Var::all() {
        let e = p.min_exp(v);
        if e < 0 {
            d = d.shift(v, -e);
        }
    }
    p.times_mono(&d)
}

/// Whether `a` and `b` are equal as functions of the angles (and of every other
/// symbol), deciding it exactly with the canonical form.
pub fn equivalent(a: &Poly, b: &Poly) -> bool {
    canonical(&clear_denominators(&(a - b))).is_zero()
}

/// The name of a term-reducing rule, as listed in the module docs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    /// `a·m·Sk² + a·m·Ck² → a·m`.
    Pythagorean,
    /// `a·m − a·m·Sk² → a·m·Ck²`.
    OneMinusSinSq,
    /// `a·m − a·m·Ck² → a·m·Sk²`.
    OneMinusCosSq,
}

impl Rule {
    /// All rules, in the order they are tried.
    pub const ALL: [Rule; 3] = [Rule::Pythagorean, Rule::OneMinusSinSq, Rule::OneMinusCosSq];

    /// Applies the rule once, at the first place it matches, or returns `None`.
    pub fn apply(self, p: &Poly) -> Option<Poly> {
        for (m, a) in p.terms() {
            for k in 0..3u8 {
                let (s, c) = (Var::Sin(k), Var::Cos(k));
                let (square, other) = match self {
                    Rule::Pythagorean | Rule::OneMinusSinSq => (s, c),
                    Rule::OneMinusCosSq => (c, s),
                };
                if m.exp(square) < 2 {
                    continue;
                }
                let base = m.shift(square, -2);
                let (partner, partner_coef, result, result_coef) = match self {
                    Rule::Pythagorean => (base.shift(other, 2), a, base, a),
                    Rule::OneMinusSinSq | Rule::OneMinusCosSq => {
                        (base, -a, base.shift(other, 2), -a)
                    }
                };
                if p.coef(&partner) == partner_coef {
                    let mut q = p.clone();
                    q.add_term(*m, -a);
                    q.add_term(partner, -partner_coef);
                    q.add_term(result, result_coef);
                    return Some(q);
                }
            }
        }
        None
    }
}

/// Applies the rules until none matches.
pub fn rewrite(p: &Poly) -> Poly {
    let mut p = p.clone();
    while let Some(q) = Rule::ALL.iter().find_map(|r| r.apply(&p)) {
        p = q;
    }
    p
}

/// The printed form: the fewest terms, then the fewest factors, over every
/// choice of eliminated square per angle. Deterministic: ties keep the first
/// candidate in a fixed order.
pub fn simplify(p: &Poly) -> Poly {
    let keeps = (0..8).map(|bits| {
        std::array::from_fn(|k| {
            if bits >> k & 1 == 0 {
                Keep::Sin
            } else {
                Keep::Cos
            }
        })
    });
    std::iter::once(rewrite(p))
        .chain(keeps.map(|keep| rewrite(&reduce(p, keep))))
        .min_by_key(|q| (q.len(), q.terms().map(|(m, _)| m.degree()).sum::<u32>()))
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> Poly {
        s.parse().unwrap()
    }

    #[test]
    fn pythagorean() {
        assert_eq!(
            Rule::Pythagorean.apply(&p("S1^2C3 + C1^2C3")),
            Some(p("C3"))
        );
        assert_eq!(Rule::Pythagorean.apply(&p("S1^2 + 2C1^2")), None);
    }

    #[test]
    fn rules_match_higher_powers() {
        assert_eq!(Rule::Pythagorean.apply(&p("S1^3 + S1C1^2")), Some(p("S1")));
        assert_eq!(
            Rule::OneMinusCosSq.apply(&p("C2 - C2^3")),
            Some(p("C2S2^2"))
        );
    }

    #[test]
    fn simplify_tries_every_choice_of_square() {
        // Each shortest form needs a particular choice per angle: C to be
        // eliminated for angles 1 and 2, S for angle 3.
        assert_eq!(
            simplify(&p("(C1^4 - 2C1^2 + 1)(C2^4 - 2C2^2 + 1)")),
            p("S1^4S2^4")
        );
        assert_eq!(simplify(&p("S3^4 - 2S3^2 + 1")), p("C3^4"));
        assert_eq!(simplify(&p("C1^4 - 2C1^2 + 1")), p("S1^4"));
    }

    #[test]
    fn one_minus_sin_sq() {
        assert_eq!(
            Rule::OneMinusSinSq.apply(&p("θ̇1 - S2^2θ̇1")),
            Some(p("C2^2θ̇1"))
        );
        assert_eq!(Rule::OneMinusSinSq.apply(&p("θ̇1 + S2^2θ̇1")), None);
    }

    #[test]
    fn one_minus_cos_sq() {
        assert_eq!(
            Rule::OneMinusCosSq.apply(&p("-S1 + S1C3^2")),
            Some(p("-S1S3^2"))
        );
        assert_eq!(Rule::OneMinusCosSq.apply(&p("S1 + S1C3^2")), None);
    }

    #[test]
    fn rules_apply_under_denominators() {
        assert_eq!(rewrite(&p("S2^2/C2 + C2")), p("1/C2"));
    }

    #[test]
    fn canonical_forms_decide_equality() {
        assert_eq!(canonical(&p("C1^2")), p("1 - S1^2"));
        assert!(equivalent(&p("S1^2 + C1^2"), &p("1")));
        assert!(equivalent(&p("S2/C2 + C2/S2"), &p("1/(S2C2)")));
        assert!(!equivalent(&p("S1^2"), &p("C1^2")));
    }

    #[test]
    fn simplify_removes_every_removable_square() {
        let messy = p("C1^2C2 + S1^2C2 - S3^2θ̇1 + θ̇1 + S2^4 + 2S2^2C2^2 + C2^4");
        assert_eq!(simplify(&messy), p("C2 + C3^2θ̇1 + 1"));
        assert_eq!(simplify(&p("S1C2 - C1S3")), p("S1C2 - C1S3"));
        assert_eq!(simplify(&Poly::zero()), Poly::zero());
    }

    #[test]
    fn reduce_keeps_the_chosen_square() {
        let q = reduce(&p("S2^3"), [Keep::Sin, Keep::Cos, Keep::Sin]);
        assert_eq!(q, p("S2 - S2C2^2"));
        assert!(equivalent(&q, &p("S2^3")));
    }
}
