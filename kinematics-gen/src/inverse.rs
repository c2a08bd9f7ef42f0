//! Exact inversion of the 3×3 angular-velocity maps: adjugate over
//! determinant. The determinant of every omega map reduces to ±cos θ2
//! (asymmetric sequences) or ±sin θ2 (symmetric ones); each adjugate entry is
//! then divided by it, cancelling the factor wherever it divides the entry.

use crate::poly::{Mono, Poly, PolyMatrix, Var};
use crate::simplify::{Keep, reduce, simplify};
use kinematics_spec::SingularFactor;

/// The determinant, simplified.
pub fn determinant(w: &PolyMatrix) -> Poly {
    let minor = |i: usize, j: usize| {
        let (r0, r1) = ((i + 1) % 3, (i + 2) % 3);
        let (c0, c1) = ((j + 1) % 3, (j + 2) % 3);
        &(&w[r0][c0] * &w[r1][c1]) - &(&w[r0][c1] * &w[r1][c0])
    };
    let det = (0..3).fold(Poly::zero(), |acc, j| &acc + &(&w[0][j] * &minor(0, j)));
    simplify(&det)
}

/// The inverse of an omega map whose determinant is `±sin θ2` or `±cos θ2`,
/// with entries simplified, and the factor the determinant was found to be
/// (the one the inverse divides by); `None` if the determinant is anything
/// else.
pub fn invert(w: &PolyMatrix) -> Option<(PolyMatrix, SingularFactor)> {
    let det = determinant(w);
    let mut terms = det.terms();
    let (mono, sign) = match (terms.next(), terms.next()) {
        (Some((m, c)), None) if c.abs() == 1 => (m.clone(), c),
        _ => return None,
    };
    let (factor, keep) = if mono == Mono::var(Var::cos(1)) {
        (SingularFactor::CosTheta2, Keep::Cos)
    } else if mono == Mono::var(Var::sin(1)) {
        (SingularFactor::SinTheta2, Keep::Sin)
    } else {
        return None;
    };
    // Cofactor C_ij uses the cyclic minor, which carries its sign already.
    let cofactor = |i: usize, j: usize| {
        let (r0, r1) = ((i + 1) % 3, (i + 2) % 3);
        let (c0, c1) = ((j + 1) % 3, (j + 2) % 3);
        &(&w[r0][c0] * &w[r1][c1]) - &(&w[r0][c1] * &w[r1][c0])
    };
    let v = Var::factor(factor);
    let inverse = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            // Keep powers of v, so that dividing each term by v cancels
            // wherever v divides the entry.
            let adj = reduce(&cofactor(j, i), |k| {
                if k == v.index() { keep } else { Keep::Sin }
            });
            let adj = &adj * &Poly::constant(sign);
            simplify(&adj.times_mono(&Mono::ONE.shift(v, -1)))
        })
    });
    Some((inverse, factor))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::matmul;
    use crate::simplify::equivalent;

    fn m(rows: [[&str; 3]; 3]) -> PolyMatrix {
        rows.map(|r| r.map(|e| e.parse().unwrap()))
    }

    #[test]
    fn body_321_inverse_cancels_cos_theta2() {
        // Kamman's body 3-2-1 omega map (reference 000).
        let w = m([["-S2", "0", "1"], ["C2S3", "C3", "0"], ["C2C3", "-S3", "0"]]);
        assert_eq!(determinant(&w), "-C2".parse().unwrap());
        let (inv, factor) = invert(&w).unwrap();
        assert_eq!(factor, SingularFactor::CosTheta2);
        let expected = m([
            ["0", "S3/C2", "C3/C2"],
            ["0", "C3", "-S3"],
            ["1", "S2S3/C2", "S2C3/C2"],
        ]);
        assert_eq!(inv, expected);
        let product = matmul(&inv, &w);
        for (i, row) in product.iter().enumerate() {
            for (j, e) in row.iter().enumerate() {
                assert!(equivalent(e, &Poly::constant(i64::from(i == j))));
            }
        }
    }

    #[test]
    fn other_determinants_are_refused() {
        assert_eq!(
            invert(&m([["2C2", "0", "0"], ["0", "1", "0"], ["0", "0", "1"]])),
            None
        );
        let sine = invert(&m([["S2", "0", "0"], ["0", "1", "0"], ["0", "0", "1"]])).unwrap();
        assert_eq!(sine.1, SingularFactor::SinTheta2);
        assert_eq!(sine.0[0][0], "1/S2".parse().unwrap());
        let cosine = invert(&m([["C2", "0", "0"], ["0", "1", "0"], ["0", "0", "1"]])).unwrap();
        assert_eq!(cosine.1, SingularFactor::CosTheta2);
        assert_eq!(
            invert(&m([["1", "0", "0"], ["0", "1", "0"], ["0", "0", "1"]])),
            None
        );
        assert_eq!(
            invert(&m([["C1", "0", "0"], ["0", "1", "0"], ["0", "0", "1"]])),
            None
        );
    }
}
