//! The rotation model: the base-to-body matrix built from simple rotations and
//! the angular velocity read off its time derivative.
//!
//! Conventions (Kamman, reference 000): `[R]` maps base components to body
//! components, `{v}_body = [R] {v}_base`. A simple rotation by θ about axis 1
//! is `X(θ) = [[1,0,0],[0,c,s],[0,−s,c]]`, and cyclically for axes 2 and 3.
//! For body A-B-C, `[R] = R_C(θ3) R_B(θ2) R_A(θ1)`; for space A-B-C,
//! `[R] = R_A(θ1) R_B(θ2) R_C(θ3)`.

use crate::diff::time_derivative;
use crate::poly::{Poly, PolyMatrix, PolyVector, Var, matmul, matvec, transpose};
use crate::sequence::{Frame, Sequence};
use crate::simplify::simplify;

/// The passive simple rotation by angle number `k` (0-based) about `axis`
/// (1-based): it maps components in the frame before the rotation to the
/// frame after it.
pub fn simple_rotation(axis: u8, k: u8) -> PolyMatrix {
    let (s, c) = (Poly::var(Var::Sin(k)), Poly::var(Var::Cos(k)));
    let i = usize::from(axis - 1);
    let (j, l) = ((i + 1) % 3, (i + 2) % 3);
    let mut m: PolyMatrix = Default::default();
    m[i][i] = Poly::constant(1);
    m[j][j] = c.clone();
    m[l][l] = c;
    m[j][l] = s.clone();
    m[l][j] = -&s;
    m
}

/// `[R]`, the base-to-body matrix, as the product of simple rotations.
pub fn base_to_body(seq: &Sequence) -> PolyMatrix {
    let [a, b, c] = seq.axes();
    let (ra, rb, rc) = (
        simple_rotation(a, 0),
        simple_rotation(b, 1),
        simple_rotation(c, 2),
    );
    match seq.frame() {
        Frame::Body => matmul(&matmul(&rc, &rb), &ra),
        Frame::Space => matmul(&matmul(&ra, &rb), &rc),
    }
}

/// Body components of ω, from the definition `[ω×] = −Ṙ Rᵀ` that holds for the
/// passive `[R]`; each component is simplified.
pub fn omega_body(r: &PolyMatrix) -> PolyVector {
    let r_dot: PolyMatrix = r.clone().map(|row| row.map(|e| time_derivative(&e)));
    let skew = matmul(&r_dot, &transpose(r));
    [-&skew[2][1], -&skew[0][2], -&skew[1][0]].map(|e| simplify(&e))
}

/// Base components of ω: `Rᵀ ω_body`, simplified.
pub fn omega_base(r: &PolyMatrix, omega_body: &PolyVector) -> PolyVector {
    matvec(&transpose(r), omega_body).map(|e| simplify(&e))
}

/// The map `W` with `ω = W θ̇`: column `j` holds the coefficient of θ̇j.
pub fn omega_map(omega: &PolyVector) -> PolyMatrix {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| omega[i].linear_coefficient(Var::Rate(j as u8)))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::symbols;
    use crate::simplify::equivalent;

    fn p(s: &str) -> Poly {
        s.parse().unwrap()
    }

    #[test]
    fn simple_rotations_match_kamman() {
        let x = simple_rotation(1, 0);
        assert_eq!(x[1], [p("0"), p("C1"), p("S1")]);
        assert_eq!(x[2], [p("0"), p("-S1"), p("C1")]);
        let y = simple_rotation(2, 1);
        assert_eq!(y[0], [p("C2"), p("0"), p("-S2")]);
        assert_eq!(y[2], [p("S2"), p("0"), p("C2")]);
        let z = simple_rotation(3, 2);
        assert_eq!(z[0], [p("C3"), p("S3"), p("0")]);
        assert_eq!(z[1], [p("-S3"), p("C3"), p("0")]);
    }

    /// Kamman's summation rule for body sequences: ω is θ̇1 about base axis A,
    /// plus θ̇2 about the once-rotated axis B, plus θ̇3 about body axis C; each
    /// axis carried into body components by the rotations that follow it.
    #[test]
    fn vee_of_r_dot_agrees_with_the_summation_rule() {
        for seq in Sequence::all().filter(|s| s.frame() == Frame::Body) {
            let [a, b, c] = seq.axes();
            let unit = |axis: u8| -> PolyVector {
                std::array::from_fn(|i| Poly::constant(i64::from(i + 1 == usize::from(axis))))
            };
            let (rb, rc) = (simple_rotation(b, 1), simple_rotation(c, 2));
            let rates = symbols(Var::Rate);
            let u1 = matvec(&matmul(&rc, &rb), &unit(a));
            let u2 = matvec(&rc, &unit(b));
            let u3 = unit(c);
            let w = omega_body(&base_to_body(&seq));
            for i in 0..3 {
                let sum = &(&(&u1[i] * &rates[0]) + &(&u2[i] * &rates[1])) + &(&u3[i] * &rates[2]);
                assert!(
                    equivalent(&w[i], &sum),
                    "{seq} ω{}: {} vs {}",
                    i + 1,
                    w[i],
                    sum
                );
            }
        }
    }

    /// The space-fixed angular velocity, from the active composition
    /// `Q = Q3 Q2 Q1`: `ω_base = θ̇3 e_C + Q3 e_B θ̇2 + Q3 Q2 e_A θ̇1`.
    #[test]
    fn space_sequences_compose_about_fixed_axes() {
        for seq in Sequence::all().filter(|s| s.frame() == Frame::Space) {
            let [a, b, c] = seq.axes();
            let unit = |axis: u8| -> PolyVector {
                std::array::from_fn(|i| Poly::constant(i64::from(i + 1 == usize::from(axis))))
            };
            let q2 = transpose(&simple_rotation(b, 1));
            let q3 = transpose(&simple_rotation(c, 2));
            let rates = symbols(Var::Rate);
            let u1 = matvec(&matmul(&q3, &q2), &unit(a));
            let u2 = matvec(&q3, &unit(b));
            let u3 = unit(c);
            let r = base_to_body(&seq);
            let w = omega_base(&r, &omega_body(&r));
            for i in 0..3 {
                let sum = &(&(&u1[i] * &rates[0]) + &(&u2[i] * &rates[1])) + &(&u3[i] * &rates[2]);
                assert!(
                    equivalent(&w[i], &sum),
                    "{seq} ω{}: {} vs {}",
                    i + 1,
                    w[i],
                    sum
                );
            }
        }
    }

    #[test]
    fn body_321_matrix_is_kammans() {
        let r = base_to_body(&Sequence::new([3, 2, 1], Frame::Body).unwrap());
        let expected = [
            ["C1C2", "S1C2", "-S2"],
            ["C1S2S3 - S1C3", "S1S2S3 + C1C3", "C2S3"],
            ["C1S2C3 + S1S3", "S1S2C3 - C1S3", "C2C3"],
        ];
        for i in 0..3 {
            for j in 0..3 {
                assert!(
                    equivalent(&r[i][j], &p(expected[i][j])),
                    "R{}{}",
                    i + 1,
                    j + 1
                );
            }
        }
    }
}
