//! The rotation model: the base-to-body matrix built from simple rotations,
//! the angular velocity read off its time derivative, and the Euler
//! parameters built from half-angle quaternions.
//!
//! Conventions (Kamman, reference 000): `[R]` maps base components to body
//! components, `{v}_body = [R] {v}_base`. A simple rotation by θ about axis 1
//! is `X(θ) = [[1,0,0],[0,c,s],[0,−s,c]]`, and cyclically for axes 2 and 3.
//! For body A-B-C, `[R] = R_C(θ3) R_B(θ2) R_A(θ1)`; for space A-B-C,
//! `[R] = R_A(θ1) R_B(θ2) R_C(θ3)`.

use crate::diff::{angle_partial, time_derivative};
use crate::poly::{Index, Poly, PolyMatrix, PolyVector, Var, matmul, matvec, symbols, transpose};
use crate::simplify::simplify;
use kinematics_spec::{Along, Frame, Spec};

/// The passive simple rotation by angle number `k` (0-based) about `axis`
/// (1-based): it maps components in the frame before the rotation to the
/// frame after it.
pub fn simple_rotation(axis: u8, k: Index) -> PolyMatrix {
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
pub fn base_to_body(seq: &Spec) -> PolyMatrix {
    let [a, b, c] = seq.axes();
    let (ra, rb, rc) = (
        simple_rotation(a, Index::new(0)),
        simple_rotation(b, Index::new(1)),
        simple_rotation(c, Index::new(2)),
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
        std::array::from_fn(|j| omega[i].linear_coefficient(Var::Rate(Index::new(j))))
    })
}

/// A quaternion `(w, x, y, z)` with polynomial components.
pub type PolyQuaternion = [Poly; 4];

/// The Hamilton product `p q`.
pub fn quaternion_product(p: &PolyQuaternion, q: &PolyQuaternion) -> PolyQuaternion {
    let [w1, x1, y1, z1] = p;
    let [w2, x2, y2, z2] = q;
    let sum = |terms: [(&Poly, &Poly, i64); 4]| {
        terms.iter().fold(Poly::zero(), |acc, (a, b, sign)| {
            let t = &(*a * *b) * &Poly::constant(*sign);
            &acc + &t
        })
    };
    [
        sum([(w1, w2, 1), (x1, x2, -1), (y1, y2, -1), (z1, z2, -1)]),
        sum([(w1, x2, 1), (x1, w2, 1), (y1, z2, 1), (z1, y2, -1)]),
        sum([(w1, y2, 1), (y1, w2, 1), (z1, x2, 1), (x1, z2, -1)]),
        sum([(w1, z2, 1), (z1, w2, 1), (x1, y2, 1), (y1, x2, -1)]),
    ]
}

/// The Euler parameters of the active rotation by angle number `k` about
/// `axis`, in the half-angle symbols sin(θk/2) and cos(θk/2).
pub fn half_angle_rotation(axis: u8, k: Index) -> PolyQuaternion {
    let mut q: PolyQuaternion = Default::default();
    q[0] = Poly::var(Var::HalfCos(k));
    q[usize::from(axis)] = Poly::var(Var::HalfSin(k));
    q
}

/// The Euler parameters `(q0, q1, q2, q3)` of the body-to-base rotation
/// `[R]ᵀ`, in the half-angle symbols ([`Var::HalfSin`], [`Var::HalfCos`]).
///
/// `[R]ᵀ` is the product of the active simple rotations: for body A-B-C it
/// is `Rot_A(θ1) Rot_B(θ2) Rot_C(θ3)`, for space A-B-C `Rot_C(θ3) Rot_B(θ2)
/// Rot_A(θ1)`; the quaternions multiply in the same order.
pub fn euler_parameters(seq: &Spec) -> PolyQuaternion {
    let [a, b, c] = seq.axes();
    let (qa, qb, qc) = (
        half_angle_rotation(a, Index::new(0)),
        half_angle_rotation(b, Index::new(1)),
        half_angle_rotation(c, Index::new(2)),
    );
    let q = match seq.frame() {
        Frame::Body => quaternion_product(&quaternion_product(&qa, &qb), &qc),
        Frame::Space => quaternion_product(&quaternion_product(&qc, &qb), &qa),
    };
    q.map(|e| simplify(&e))
}

/// `d/dt [R]ᵀ`, the body-to-base matrix rate, each entry simplified.
pub fn body_to_base_dot(r: &PolyMatrix) -> PolyMatrix {
    transpose(r).map(|row| row.map(|e| simplify(&time_derivative(&e))))
}

/// `∂[R]ᵀ/∂θk` for k = 1, 2, 3, each entry simplified.
pub fn body_to_base_partials(r: &PolyMatrix) -> [PolyMatrix; 3] {
    let q = transpose(r);
    std::array::from_fn(|k| {
        q.clone()
            .map(|row| row.map(|e| simplify(&angle_partial(&e, Index::new(k)))))
    })
}

/// The second-order inverse `θ̈ = W⁻¹ (ω̇ − Ẇ θ̇)`, where `ω̇` is the input
/// (symbols ω̇k or Ω̇k, as `along` says) and `Ẇ θ̇` is the part of
/// `omega_dot` free of θ̈.
pub fn accels_from_omega_dot(
    rates_map: &PolyMatrix,
    omega_dot: &PolyVector,
    along: Along,
) -> PolyVector {
    let centripetal: PolyVector = omega_dot.clone().map(|e| {
        let mut free = Poly::zero();
        for (m, c) in e.terms() {
            if m.factors().all(|(v, _)| !matches!(v, Var::Accel(_))) {
                free.add_term(m.clone(), c);
            }
        }
        free
    });
    let inputs = symbols(|k| Var::OmegaDot(along, k));
    let rhs: PolyVector = std::array::from_fn(|i| &inputs[i] - &centripetal[i]);
    matvec(rates_map, &rhs).map(|e| simplify(&e))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simplify::equivalent;

    fn p(s: &str) -> Poly {
        s.parse().unwrap()
    }

    #[test]
    fn simple_rotations_match_kamman() {
        let x = simple_rotation(1, Index::new(0));
        assert_eq!(x[1], [p("0"), p("C1"), p("S1")]);
        assert_eq!(x[2], [p("0"), p("-S1"), p("C1")]);
        let y = simple_rotation(2, Index::new(1));
        assert_eq!(y[0], [p("C2"), p("0"), p("-S2")]);
        assert_eq!(y[2], [p("S2"), p("0"), p("C2")]);
        let z = simple_rotation(3, Index::new(2));
        assert_eq!(z[0], [p("C3"), p("S3"), p("0")]);
        assert_eq!(z[1], [p("-S3"), p("C3"), p("0")]);
    }

    /// Kamman's summation rule for body sequences: ω is θ̇1 about base axis A,
    /// plus θ̇2 about the once-rotated axis B, plus θ̇3 about body axis C; each
    /// axis carried into body components by the rotations that follow it.
    #[test]
    fn vee_of_r_dot_agrees_with_the_summation_rule() {
        for seq in Spec::all().filter(|s| s.frame() == Frame::Body) {
            let [a, b, c] = seq.axes();
            let unit = |axis: u8| -> PolyVector {
                std::array::from_fn(|i| Poly::constant(i64::from(i + 1 == usize::from(axis))))
            };
            let (rb, rc) = (
                simple_rotation(b, Index::new(1)),
                simple_rotation(c, Index::new(2)),
            );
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
        for seq in Spec::all().filter(|s| s.frame() == Frame::Space) {
            let [a, b, c] = seq.axes();
            let unit = |axis: u8| -> PolyVector {
                std::array::from_fn(|i| Poly::constant(i64::from(i + 1 == usize::from(axis))))
            };
            let q2 = transpose(&simple_rotation(b, Index::new(1)));
            let q3 = transpose(&simple_rotation(c, Index::new(2)));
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
        let r = base_to_body(&Spec::new([3, 2, 1], Frame::Body).unwrap());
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

    /// `Sk → 2 sk ck`, `Ck → ck² − sk²`: a full-angle polynomial in the
    /// half-angle symbols.
    fn in_half_angles(p: &Poly) -> Poly {
        let mut out = Poly::zero();
        for (m, c) in p.terms() {
            let mut term = Poly::constant(c);
            for (v, e) in m.factors() {
                let k = v.index();
                let (s, cc) = (Poly::var(Var::HalfSin(k)), Poly::var(Var::HalfCos(k)));
                let f = match v {
                    Var::Sin(_) => &(&s * &cc) * &Poly::constant(2),
                    Var::Cos(_) => &(&cc * &cc) - &(&s * &s),
                    _ => unreachable!("the matrix has only sines and cosines"),
                };
                for _ in 0..e {
                    term = &term * &f;
                }
            }
            out = &out + &term;
        }
        out
    }

    /// The rotation matrix of the Euler parameters, `(q0² − q·q) I + 2 q qᵀ
    /// + 2 q0 [q×]`, is `[R]ᵀ` rewritten in half angles, for all 24.
    #[test]
    fn euler_parameters_rotate_like_the_matrix() {
        for seq in Spec::all() {
            let [q0, q1, q2, q3] = euler_parameters(&seq);
            let q = [q1, q2, q3];
            let two = Poly::constant(2);
            let dot = q.iter().fold(Poly::zero(), |acc, x| &acc + &(x * x));
            let diagonal = &(&q0 * &q0) - &dot;
            let cross = |i: usize, j: usize| -> Poly {
                // [q×] has −q3 at (0,1), q2 at (0,2), q1 at (2,1) and so on.
                match (i, j) {
                    (0, 1) => -&q[2],
                    (1, 0) => q[2].clone(),
                    (0, 2) => q[1].clone(),
                    (2, 0) => -&q[1],
                    (1, 2) => -&q[0],
                    (2, 1) => q[0].clone(),
                    _ => Poly::zero(),
                }
            };
            let r = transpose(&base_to_body(&seq));
            for i in 0..3 {
                for j in 0..3 {
                    let mut e = &(&q[i] * &q[j]) * &two;
                    e = &e + &(&(&q0 * &cross(i, j)) * &two);
                    if i == j {
                        e = &e + &diagonal;
                    }
                    assert!(equivalent(&e, &in_half_angles(&r[i][j])), "{seq} ({i},{j})");
                }
            }
        }
    }

    /// The chain rule: `Σ ∂[R]ᵀ/∂θk θ̇k = d[R]ᵀ/dt`, and `d[R]ᵀ/dt [R] =
    /// S(ω_base)`, for all 24.
    #[test]
    fn partials_and_rate_agree() {
        for seq in Spec::all() {
            let r = base_to_body(&seq);
            let partials = body_to_base_partials(&r);
            let dot = body_to_base_dot(&r);
            let rates = symbols(Var::Rate);
            for i in 0..3 {
                for j in 0..3 {
                    let chain = (0..3).fold(Poly::zero(), |acc, k| {
                        &acc + &(&partials[k][i][j] * &rates[k])
                    });
                    assert!(equivalent(&chain, &dot[i][j]), "{seq} ({i},{j})");
                }
            }
            let skew = matmul(&dot, &r);
            let w = omega_base(&r, &omega_body(&r));
            assert!(equivalent(&skew[2][1], &w[0]), "{seq}");
            assert!(equivalent(&skew[0][2], &w[1]), "{seq}");
            assert!(equivalent(&skew[1][0], &w[2]), "{seq}");
        }
    }

    /// Putting θ̈ back into ω̇ gives the ω̇ it came from, at a point, for all 24.
    #[test]
    fn accels_invert_omega_dot() {
        for seq in Spec::all() {
            let r = base_to_body(&seq);
            let w = omega_body(&r);
            let (rates_map, _) = crate::inverse::invert(&omega_map(&w)).unwrap();
            let omega_dot: PolyVector = w.clone().map(|e| time_derivative(&e));
            let accels = accels_from_omega_dot(&rates_map, &omega_dot, Along::Body);
            let base = |v: Var| {
                let k = v.index().get() as f64;
                match v {
                    Var::Sin(_) => (0.4 + k).sin(),
                    Var::Cos(_) => (0.4 + k).cos(),
                    Var::Rate(_) => 0.3 - 0.2 * k,
                    Var::OmegaDot(Along::Body, _) => 1.0 + 0.5 * k,
                    _ => f64::NAN,
                }
            };
            let theta_dd: Vec<f64> = accels.iter().map(|e| e.eval(base)).collect();
            for (i, e) in omega_dot.iter().enumerate() {
                let value = e.eval(|v| match v {
                    Var::Accel(k) => theta_dd[k.get()],
                    other => base(other),
                });
                let want = base(Var::OmegaDot(Along::Body, Index::new(i)));
                assert!(
                    (value - want).abs() < 1e-12,
                    "{seq} ω̇{}: {value} vs {want}",
                    i + 1
                );
            }
        }
    }

    /// The term language is not limited to three angles: a four-angle product
    /// of simple rotations, `[R] = R_3(θ4) R_1(θ3) R_2(θ2) R_3(θ1)`, prints
    /// with S4 and C4 and agrees with the same product of numeric rotations.
    #[test]
    fn four_angles_compose_like_numeric_rotations() {
        let axes = [3u8, 2, 1, 3];
        let r = (0..4).fold(simple_rotation(axes[0], Index::new(0)), |acc, k| {
            if k == 0 {
                acc
            } else {
                matmul(&simple_rotation(axes[k], Index::new(k)), &acc)
            }
        });
        let printed = r[0][0].to_string();
        assert!(
            printed.contains("C4") || printed.contains("S4"),
            "{printed}"
        );
        let angles = [0.3, -0.7, 1.1, 2.5f64];
        let numeric = |axis: u8, a: f64| -> [[f64; 3]; 3] {
            let (s, c) = a.sin_cos();
            let i = usize::from(axis - 1);
            let (j, l) = ((i + 1) % 3, (i + 2) % 3);
            let mut m = [[0.0; 3]; 3];
            m[i][i] = 1.0;
            m[j][j] = c;
            m[l][l] = c;
            m[j][l] = s;
            m[l][j] = -s;
            m
        };
        let times = |a: [[f64; 3]; 3], b: [[f64; 3]; 3]| -> [[f64; 3]; 3] {
            std::array::from_fn(|i| {
                std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum())
            })
        };
        let want = (1..4).fold(numeric(axes[0], angles[0]), |acc, k| {
            times(numeric(axes[k], angles[k]), acc)
        });
        let value = |v: Var| match v {
            Var::Sin(k) => angles[k.get()].sin(),
            Var::Cos(k) => angles[k.get()].cos(),
            other => panic!("{other:?} in a rotation matrix"),
        };
        for i in 0..3 {
            for j in 0..3 {
                let got = r[i][j].eval(value);
                assert!(
                    (got - want[i][j]).abs() < 1e-15,
                    "({i},{j}): {got} vs {}",
                    want[i][j]
                );
            }
        }
        // Orthogonal: [R][R]ᵀ = I exactly, after simplification.
        let identity = matmul(&r, &transpose(&r));
        for (i, row) in identity.iter().enumerate() {
            for (j, e) in row.iter().enumerate() {
                assert!(
                    equivalent(e, &Poly::constant(i64::from(i == j))),
                    "({i},{j}): {e}"
                );
            }
        }
    }
}
