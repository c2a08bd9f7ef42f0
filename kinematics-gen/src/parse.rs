//! Reads polynomials written in the textbook notation that [`crate::emit::text`]
//! prints, so tests and tools can state formulas as the references print them
//! (`C1S2C3 + S1S3`, `(S3ω2 + C3ω3)/C2`) and compare them canonically.
//!
//! Grammar: sums and differences of products; a product is factors written
//! side by side or joined by `*` and `/`; a factor is an integer, a symbol, or a
//! parenthesised sum, optionally raised to `^n`. Symbols are `Sk` and `Ck`
//! for any angle k from 1 (either case), `θ̇1` or `d1` (rates), `θ̈1` or `dd1`
//! (accelerations), `ω1` or `w1` and `ω̇1` or `wd1` (body components of ω
//! and ω̇), `Ω1` or `W1` and `Ω̇1` or `Wd1` (base components), the index
//! written in decimal (`S12` is sin θ12). Half-angle symbols have no spelling
//! of their own: a table of half angles says so in its heading, and its
//! reader applies [`Poly::halved`]. Division is by products of symbols only.

use crate::poly::{Index, Mono, Poly, Var};
use kinematics_spec::Along;
use std::str::FromStr;

/// Why a formula could not be read: the message and the byte offset.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParsePolyError {
    /// What was expected.
    pub message: String,
    /// Byte offset into the input where reading stopped.
    pub offset: usize,
}

impl std::fmt::Display for ParsePolyError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} at byte {}", self.message, self.offset)
    }
}

impl std::error::Error for ParsePolyError {}

impl FromStr for Poly {
    type Err = ParsePolyError;

    fn from_str(s: &str) -> Result<Poly, ParsePolyError> {
        let mut r = Reader { src: s, pos: 0 };
        let p = r.sum()?;
        r.skip_ws();
        if r.pos < s.len() {
            return Err(r.error("expected `+`, `-`, `*`, `/` or the end"));
        }
        Ok(p)
    }
}

struct Reader<'a> {
    src: &'a str,
    pos: usize,
}

impl Reader<'_> {
    fn error(&self, message: &str) -> ParsePolyError {
        ParsePolyError {
            message: message.to_owned(),
            offset: self.pos,
        }
    }

    fn rest(&self) -> &str {
        &self.src[self.pos..]
    }

    fn skip_ws(&mut self) {
        let trimmed = self.rest().trim_start();
        self.pos = self.src.len() - trimmed.len();
    }

    fn eat(&mut self, prefix: &str) -> bool {
        self.skip_ws();
        if self.rest().starts_with(prefix) {
            self.pos += prefix.len();
            true
        } else {
            false
        }
    }

    /// `a op b`, or an error at the current place if a number overflows.
    fn checked(&self, value: Option<Poly>) -> Result<Poly, ParsePolyError> {
        value.ok_or_else(|| self.error("a coefficient or exponent is too large"))
    }

    fn sum(&mut self) -> Result<Poly, ParsePolyError> {
        let mut total = if self.eat("-") {
            let p = self.product()?;
            self.checked(Poly::zero().checked_add(&p, -1))?
        } else {
            self.eat("+");
            self.product()?
        };
        loop {
            let sign = if self.eat("+") {
                1
            } else if self.eat("-") {
                -1
            } else {
                return Ok(total);
            };
            let p = self.product()?;
            total = self.checked(total.checked_add(&p, sign))?;
        }
    }

    fn product(&mut self) -> Result<Poly, ParsePolyError> {
        let mut p = self.power()?;
        loop {
            if self.eat("*") {
                let q = self.power()?;
                p = self.checked(p.checked_mul(&q))?;
            } else if self.eat("/") {
                let at = self.pos;
                let d = self.power()?;
                let mut terms = d.terms();
                let (mono, coef) = match (terms.next(), terms.next()) {
                    (Some((m, c)), None) if c == 1 || c == -1 => (m.clone(), c),
                    _ => {
                        return Err(ParsePolyError {
                            message: "can only divide by a product of symbols".into(),
                            offset: at,
                        });
                    }
                };
                // coef is ±1, its own reciprocal.
                let reciprocal =
                    self.checked(Mono::ONE.checked_over(&mono).map(|m| Poly::term(m, coef)))?;
                p = self.checked(p.checked_mul(&reciprocal))?;
            } else if self.starts_factor() {
                let q = self.power()?;
                p = self.checked(p.checked_mul(&q))?;
            } else {
                return Ok(p);
            }
        }
    }

    fn starts_factor(&mut self) -> bool {
        self.skip_ws();
        self.rest()
            .chars()
            .next()
            .is_some_and(|c| c == '(' || c.is_ascii_digit() || "SCscdwWθωΩ".contains(c))
    }

    fn power(&mut self) -> Result<Poly, ParsePolyError> {
        let base = self.atom()?;
        if !self.eat("^") {
            return Ok(base);
        }
        let n = self.integer()?;
        if n > 64 {
            return Err(self.error("exponents above 64 are not supported"));
        }
        (0..n).try_fold(Poly::constant(1), |acc, _| {
            self.checked(acc.checked_mul(&base))
        })
    }

    fn integer(&mut self) -> Result<i64, ParsePolyError> {
        self.skip_ws();
        let digits = self.rest().len()
            - self
                .rest()
                .trim_start_matches(|c: char| c.is_ascii_digit())
                .len();
        if digits == 0 {
            return Err(self.error("expected a number"));
        }
        let n = self.rest()[..digits]
            .parse()
            .map_err(|_| self.error("number too large"))?;
        self.pos += digits;
        Ok(n)
    }

    fn atom(&mut self) -> Result<Poly, ParsePolyError> {
        if self.eat("(") {
            let p = self.sum()?;
            if !self.eat(")") {
                return Err(self.error("expected `)`"));
            }
            return Ok(p);
        }
        self.skip_ws();
        if self.rest().starts_with(|c: char| c.is_ascii_digit()) {
            return Ok(Poly::constant(self.integer()?));
        }
        type Symbol = (&'static str, fn(Index) -> Var);
        const SYMBOLS: [Symbol; 16] = [
            ("ω\u{307}", |k| Var::OmegaDot(Along::Body, k)),
            ("wd", |k| Var::OmegaDot(Along::Body, k)),
            ("Ω\u{307}", |k| Var::OmegaDot(Along::Base, k)),
            ("Wd", |k| Var::OmegaDot(Along::Base, k)),
            ("Ω", |k| Var::Omega(Along::Base, k)),
            ("W", |k| Var::Omega(Along::Base, k)),
            ("θ\u{308}", Var::Accel),
            ("θ\u{307}", Var::Rate),
            ("dd", Var::Accel),
            ("d", Var::Rate),
            ("ω", |k| Var::Omega(Along::Body, k)),
            ("w", |k| Var::Omega(Along::Body, k)),
            ("S", Var::Sin),
            ("s", Var::Sin),
            ("C", Var::Cos),
            ("c", Var::Cos),
        ];
        for (name, make) in SYMBOLS {
            if self.rest().starts_with(name) {
                self.pos += name.len();
                let digits = self.rest().bytes().take_while(u8::is_ascii_digit).count();
                let label = self.rest()[..digits]
                    .parse::<u16>()
                    .ok()
                    .filter(|&k| k >= 1);
                let Some(label) = label else {
                    return Err(self.error("expected a symbol index from 1 (S1, θ̇12)"));
                };
                self.pos += digits;
                return Ok(Poly::var(make(Index::new(usize::from(label) - 1))));
            }
        }
        Err(self.error("expected a number, a symbol (S1, C2, θ̇3, θ̈1, ω2) or `(`"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> Poly {
        s.parse().unwrap()
    }

    #[test]
    fn juxtaposition_is_multiplication() {
        assert_eq!(p("C1S2C3"), p("C1*S2*C3"));
        assert_eq!(p("c1 s2 c3"), p("C1S2C3"));
    }

    #[test]
    fn ascii_and_unicode_symbols_agree() {
        assert_eq!(p("θ̇1θ̈2ω3"), p("d1 dd2 w3"));
    }

    #[test]
    fn precedence_and_signs() {
        assert_eq!(p("-S1 + C1S2 - 2(S3 - C3)"), p("2C3 - 2S3 + C1S2 - S1"));
        assert_eq!(p("(S1 + C1)^2"), p("S1^2 + 2S1C1 + C1^2"));
    }

    #[test]
    fn division_by_a_product() {
        let q = p("(S3ω2 + C3ω3)/C2");
        assert_eq!(q.min_exp(Var::cos(1)), -1);
        assert_eq!(&q.times_mono(&Mono::var(Var::cos(1))), &p("S3ω2 + C3ω3"));
    }

    #[test]
    fn errors_name_the_place() {
        let e = "S1 + S0".parse::<Poly>().unwrap_err();
        assert_eq!(e.offset, 6);
        assert_eq!(
            e.to_string(),
            "expected a symbol index from 1 (S1, θ̇12) at byte 6"
        );
        assert_eq!("S1 + C".parse::<Poly>().unwrap_err().offset, 6);
        assert_eq!(p("S4C12").to_string(), "S4C12");
        assert_eq!(p("S4"), Poly::var(Var::sin(3)));
        assert!("S1/(2C2)".parse::<Poly>().is_err());
        assert_eq!(p("S1/(-C2)"), p("-S1/C2"));
        let e = "S1/(C1 + C2)".parse::<Poly>().unwrap_err();
        assert_eq!(e.message, "can only divide by a product of symbols");
        assert!("(S1".parse::<Poly>().is_err());
        assert!("S1 +".parse::<Poly>().is_err());
        assert!("S1 ) ".parse::<Poly>().is_err());
        assert!("x".parse::<Poly>().is_err());
        assert!("31^13".parse::<Poly>().is_err());
        assert!("S1^65".parse::<Poly>().is_err());
        // 64 itself is the largest exponent read.
        let high: Poly = "S1^64".parse().unwrap();
        assert_eq!(high, p("S1^32 S1^32"));
        assert!("S1^60 S1^60 S1^60".parse::<Poly>().is_err());
        assert!("-9223372036854775807 - 9".parse::<Poly>().is_err());
        assert!("S1/(1/C2^64 1/C2^64)".parse::<Poly>().is_err());
        let min: Poly = "-9223372036854775807 - 1".parse().unwrap();
        assert_eq!(min.to_string(), "-9223372036854775808");
    }
}
