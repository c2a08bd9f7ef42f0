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

use crate::poly::{Index, Mono, Poly, Var};

/// Which function's square survives a [`reduce`] for one angle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Keep {
    /// Rewrite `Ck²` as `1 − Sk²`.
    Sin,
    /// Rewrite `Sk²` as `1 − Ck²`.
    Cos,
}

/// Rewrites, for each angle k, every square of the function that `keep(k)`
/// eliminates, of the angle and of its half alike. Negative exponents are
/// left alone.
pub fn reduce(p: &Poly, keep: impl Fn(Index) -> Keep) -> Poly {
    let mut out = Poly::zero();
    let mut work: Vec<(Mono, i64)> = p.terms().map(|(m, c)| (m.clone(), c)).collect();
    while let Some((m, c)) = work.pop() {
        let square = m.factors().find_map(|(gone, e)| {
            let kept = match (gone, keep(gone.index())) {
                (Var::Cos(k), Keep::Sin) => Var::Sin(k),
                (Var::Sin(k), Keep::Cos) => Var::Cos(k),
                (Var::HalfCos(k), Keep::Sin) => Var::HalfSin(k),
                (Var::HalfSin(k), Keep::Cos) => Var::HalfCos(k),
                _ => return None,
            };
            (e >= 2).then_some((gone, kept))
        });
        match square {
            Some((gone, kept)) => {
                let base = m.shift(gone, -2);
                work.push((base.clone(), c));
                work.push((base.shift(kept, 2), -c));
            }
            None => out.add_term(m, c),
        }
    }
    out
}

/// The canonical normal form: no cosine appears squared.
pub fn canonical(p: &Poly) -> Poly {
    reduce(p, |_| Keep::Sin)
}

/// Multiplies by the smallest monomial that leaves no negative exponent.
pub fn clear_denominators(p: &Poly) -> Poly {
    let mut d = Mono::ONE;
    for v in p.vars() {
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
            // An angle's square and its half angle's obey the same identity;
            // the factors come in angle order.
            for (square, e) in m.factors() {
                let other = match (self, square) {
                    (Rule::Pythagorean | Rule::OneMinusSinSq, Var::Sin(k)) => Var::Cos(k),
                    (Rule::Pythagorean | Rule::OneMinusSinSq, Var::HalfSin(k)) => Var::HalfCos(k),
                    (Rule::OneMinusCosSq, Var::Cos(k)) => Var::Sin(k),
                    (Rule::OneMinusCosSq, Var::HalfCos(k)) => Var::HalfSin(k),
                    _ => continue,
                };
                if e < 2 {
                    continue;
                }
                let base = m.clone().shift(square, -2);
                let (partner, partner_coef, result, result_coef) = match self {
                    Rule::Pythagorean => (base.clone().shift(other, 2), a, base, a),
                    Rule::OneMinusSinSq | Rule::OneMinusCosSq => {
                        (base.clone(), -a, base.shift(other, 2), -a)
                    }
                };
                if p.coef(&partner) == partner_coef {
                    let mut q = p.clone();
                    q.add_term(m.clone(), -a);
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
/// choice of eliminated square per angle that occurs. Deterministic: ties
/// keep the first candidate in a fixed order (bit i of the choice number
/// picks the cosine for the i-th angle that occurs).
pub fn simplify(p: &Poly) -> Poly {
    let angles: Vec<Index> = p
        .vars()
        .into_iter()
        .filter(|v| v.is_trigonometric())
        .map(Var::index)
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect();
    let choices = u32::try_from(angles.len())
        .ok()
        .and_then(|n| 1usize.checked_shl(n))
        .expect("fewer angles than bits in a word");
    let keeps = (0..choices).map(|bits| {
        let angles = &angles;
        move |k: Index| match angles.iter().position(|a| *a == k) {
            Some(i) if bits >> i & 1 == 1 => Keep::Cos,
            _ => Keep::Sin,
        }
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
        // Mixed choices, the sine kept for one angle and the cosine for the
        // other, in both orders.
        assert_eq!(
            simplify(&p("(S1^4 - 2S1^2 + 1)(C2^4 - 2C2^2 + 1)")),
            p("C1^4S2^4")
        );
        assert_eq!(
            simplify(&p("(C1^4 - 2C1^2 + 1)(S3^4 - 2S3^2 + 1)")),
            p("S1^4C3^4")
        );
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
        let q = reduce(&p("S2^3"), |k| {
            if k == Index::new(1) {
                Keep::Cos
            } else {
                Keep::Sin
            }
        });
        assert_eq!(q, p("S2 - S2C2^2"));
        assert!(equivalent(&q, &p("S2^3")));
    }

    /// The half angles of the Euler parameters obey the same identities,
    /// each rule and each choice of square, and never mix with the full
    /// angles (sin²(θ/2) + cos²θ is not 1).
    #[test]
    fn half_angles_obey_the_same_rules() {
        let h = |s: &str| p(s).halved();
        assert_eq!(
            Rule::Pythagorean.apply(&h("S1^2C3 + C1^2C3")),
            Some(h("C3"))
        );
        assert_eq!(Rule::OneMinusSinSq.apply(&h("1 - S2^2")), Some(h("C2^2")));
        assert_eq!(
            Rule::OneMinusCosSq.apply(&h("S1 - S1C3^2")),
            Some(h("S1S3^2"))
        );
        let mixed = &p("S1^2") + &h("C1^2");
        assert_eq!(Rule::Pythagorean.apply(&mixed), None);
        assert_eq!(reduce(&h("S2^3"), |_| Keep::Cos), h("S2 - S2C2^2"));
        assert_eq!(reduce(&h("C2^2"), |_| Keep::Sin), h("1 - S2^2"));
        assert_eq!(simplify(&h("C1^4 - 2C1^2 + 1")), h("S1^4"));
        assert!(equivalent(&h("S1^2 + C1^2"), &Poly::constant(1)));
    }
}
