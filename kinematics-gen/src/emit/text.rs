//! The human printer: textbook notation as in Kamman's tables (`C1S2C3 + S1S3`,
//! `θ̇1`, `θ̈2`, `ω3`, `Sk = sin θk`, `Ck = cos θk`). Factors are written side
//! by side, trigonometric factors first in angle order, then rates,
//! accelerations and ω components; terms with a denominator are grouped over
//! it. [`crate::parse`] reads this notation back.

use crate::poly::{Mono, Poly, Var};
use crate::{Kinematics, Sequence};
use std::fmt::Write;

/// The symbol's name: `S1`, `C2`, `θ̇3`, `θ̈1`, `ω2`.
pub fn symbol(v: Var) -> String {
    let k = v.index() + 1;
    match v {
        Var::Sin(_) => format!("S{k}"),
        Var::Cos(_) => format!("C{k}"),
        Var::Rate(_) => format!("θ\u{307}{k}"),
        Var::Accel(_) => format!("θ\u{308}{k}"),
        Var::Omega(_) => format!("ω{k}"),
    }
}

/// The order factors are written in within a term.
fn written_order(m: &Mono) -> Vec<(Var, i8)> {
    let mut f: Vec<_> = m.factors().collect();
    f.sort_by_key(|(v, _)| {
        let group = match v {
            Var::Sin(_) | Var::Cos(_) => 0,
            Var::Rate(_) => 1,
            Var::Accel(_) => 2,
            Var::Omega(_) => 3,
        };
        (group, v.index(), matches!(v, Var::Cos(_)))
    });
    f
}

/// The order terms are written in: by ω, θ̈, θ̇ (lowest index first), then by
/// the trigonometric factors in angle order.
fn term_key(m: &Mono) -> Vec<i8> {
    let mut key = Vec::new();
    for family in [Var::Omega, Var::Accel, Var::Rate] {
        key.extend((0..3).map(|k| -m.exp(family(k))));
    }
    for k in 0..3 {
        key.push(-m.exp(Var::Sin(k)));
        key.push(-m.exp(Var::Cos(k)));
    }
    key
}

fn factors(m: &Mono) -> String {
    let mut s = String::new();
    for (v, e) in written_order(m) {
        s.push_str(&symbol(v));
        if e != 1 {
            write!(s, "^{e}").expect("writing to a String");
        }
    }
    s
}

/// One term without its sign: `2S1C2`, `θ̇3`, `1`.
fn magnitude(m: &Mono, c: i64) -> String {
    let body = factors(m);
    match (c.abs(), body.is_empty()) {
        (k, true) => k.to_string(),
        (1, false) => body,
        (k, false) => format!("{k}{body}"),
    }
}

/// Joins signed parts, starting with a positive one where there is one (as
/// the references print `C1C3 − S1C2S3`, not `−S1C2S3 + C1C3`).
fn join(mut parts: Vec<(bool, String)>) -> String {
    if parts.first().is_some_and(|(neg, _)| *neg)
        && let Some(i) = parts.iter().position(|(neg, _)| !neg)
    {
        let first = parts.remove(i);
        parts.insert(0, first);
    }
    let mut s = String::new();
    for (i, (neg, text)) in parts.iter().enumerate() {
        s.push_str(match (i, neg) {
            (0, true) => "-",
            (0, false) => "",
            (_, true) => " - ",
            (_, false) => " + ",
        });
        s.push_str(text);
    }
    s
}

/// Prints a polynomial. Terms sharing a denominator are grouped over it, with
/// their common factor in front: `ω3 − C2(S3ω1 + C3ω2)/S2`.
///
/// ```
/// use kinematics_gen::{Poly, emit::text};
/// let p: Poly = "ω1 + (S2S3ω2 + S2C3ω3)/C2".parse().unwrap();
/// assert_eq!(text::poly(&p), "ω1 + S2(S3ω2 + C3ω3)/C2");
/// ```
pub fn poly(p: &Poly) -> String {
    if p.is_zero() {
        return "0".into();
    }
    // Group by denominator: the monomial of negative powers, written positive.
    let mut groups: Vec<(Mono, Vec<(Mono, i64)>)> = Vec::new();
    let mut terms: Vec<(Mono, i64)> = p.terms().map(|(m, c)| (*m, c)).collect();
    terms.sort_by_key(|(m, _)| term_key(m));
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
    let mut parts = Vec::new();
    for (d, g) in groups {
        if d == Mono::ONE {
            parts.extend(g.iter().map(|(m, c)| (*c < 0, magnitude(m, *c))));
            continue;
        }
        if let [(m, c)] = g[..] {
            parts.push((c < 0, format!("{}/{}", magnitude(&m, c), factors(&d))));
            continue;
        }
        let common = Var::all().fold(Mono::ONE, |acc, v| {
            let e = g.iter().map(|(m, _)| m.exp(v)).min().unwrap_or(0);
            acc.shift(v, e.max(0))
        });
        // A quotient whose terms are all negative reads better as `− (…)/D`.
        let neg = g.iter().all(|(_, c)| *c < 0);
        let inner = join(
            g.iter()
                .map(|(m, c)| {
                    let c = if neg { -c } else { *c };
                    (c < 0, magnitude(&m.over(&common), c))
                })
                .collect(),
        );
        let front = if common == Mono::ONE {
            String::new()
        } else {
            factors(&common)
        };
        parts.push((neg, format!("{front}({inner})/{}", factors(&d))));
    }
    join(parts)
}

/// A matrix as aligned rows in brackets, one line a row.
pub fn matrix(m: &[[Poly; 3]; 3]) -> String {
    let mut out = String::new();
    let cells: Vec<Vec<String>> = m.iter().map(|r| r.iter().map(poly).collect()).collect();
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

/// Component equations `lhs1 = …`, one line each.
pub fn equations(lhs: &str, v: &[Poly; 3]) -> String {
    let mut out = String::new();
    for (k, e) in v.iter().enumerate() {
        writeln!(out, "  {lhs}{} = {}", k + 1, poly(e)).expect("writing to a String");
    }
    out
}

/// How the sequence applies its angles, in words.
pub fn description(seq: &Sequence) -> String {
    let [a, b, c] = seq.axes();
    match seq.frame() {
        crate::Frame::Body => format!(
            "θ1 about base axis {a}, then θ2 about the once-rotated axis {b}, then θ3 about the body axis {c}"
        ),
        crate::Frame::Space => format!(
            "θ1 about base axis {a}, then θ2 about base axis {b}, then θ3 about base axis {c}"
        ),
    }
}

/// The formula table of a sequence: every quantity, in textbook notation.
pub fn table(k: &Kinematics) -> String {
    let seq = &k.sequence;
    let mut s = String::new();
    writeln!(s, "{seq}: {}", description(seq)).expect("writing to a String");
    writeln!(
        s,
        "Sk = sin θk, Ck = cos θk; the rate maps are singular where {}",
        seq.singularity()
    )
    .expect("writing to a String");
    s.push_str("\nbase_to_body [R], body components = [R] · base components:\n");
    s.push_str(&matrix(&k.base_to_body));
    s.push_str("\nomega_body, ω along body axes:\n");
    s.push_str(&equations("ω", &k.omega_body));
    s.push_str("\nomega_base, ω along base axes:\n");
    s.push_str(&equations("ω", &k.omega_base));
    s.push_str("\nrates_from_omega_body, ωk along body axes:\n");
    s.push_str(&equations("θ\u{307}", &k.rates_body));
    s.push_str("\nrates_from_omega_base, ωk along base axes:\n");
    s.push_str(&equations("θ\u{307}", &k.rates_base));
    s.push_str("\nomega_dot_body, ω̇ along body axes:\n");
    s.push_str(&equations("ω\u{307}", &k.omega_dot_body));
    s.push_str("\nomega_dot_base, ω̇ along base axes:\n");
    s.push_str(&equations("ω\u{307}", &k.omega_dot_base));
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round(s: &str) -> String {
        poly(&s.parse().unwrap())
    }

    #[test]
    fn prints_textbook_notation() {
        assert_eq!(round("C1*S2*C3 + S1*S3"), "S1S3 + C1S2C3");
        assert_eq!(round("θ̇3 - S2θ̇1"), "θ̇3 - S2θ̇1");
        assert_eq!(round("-S1C2S3 + C1C3"), "C1C3 - S1C2S3");
        assert_eq!(round("-S1 - C1"), "-S1 - C1");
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
            "ω3 + C2(C1ω2 - S1ω1)/S2"
        );
        assert_eq!(round("2S1/C2 - S3"), "2S1/C2 - S3");
        assert_eq!(round("-(S3ω1 + C3ω2)/S2"), "-(S3ω1 + C3ω2)/S2");
    }

    #[test]
    fn printing_then_parsing_is_the_identity() {
        for s in [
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
}
