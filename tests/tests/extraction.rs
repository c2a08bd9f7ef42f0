//! Angle extraction from matrices and quaternions, for all 24 sequences, in
//! f64 and f32, measured the way SciPy's own tests measure `as_euler`: 1000
//! random triples per sequence, the mean and RMS of the signed angle errors
//! away from the singularity, and the rebuilt matrix everywhere, including
//! at and next to gimbal lock. The rebuilt matrix comes from nalgebra's
//! axis-angle composition, not from the code under test.

use kinematics::nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use kinematics::{NotARotation, Sequence, gimbal_lock_threshold};
use kinematics_tests::{Rng, composed_body_to_base};
use std::f64::consts::{FRAC_PI_2, PI};

fn symmetric(s: Sequence) -> bool {
    s.axes()[0] == s.axes()[2]
}

/// The documented range of θ2 and the two values at gimbal lock.
fn middle_range(s: Sequence) -> (f64, f64) {
    if symmetric(s) {
        (0.0, PI)
    } else {
        (-FRAC_PI_2, FRAC_PI_2)
    }
}

/// The factor F of the extraction: cos θ2, or sin θ2 for symmetric sequences.
fn factor(s: Sequence, theta2: f64) -> f64 {
    if symmetric(s) {
        theta2.sin()
    } else {
        theta2.cos()
    }
}

fn random_angles(s: Sequence, rng: &mut Rng) -> Vector3<f64> {
    let (lo, hi) = middle_range(s);
    Vector3::new(
        rng.uniform(-PI, PI),
        rng.uniform(lo, hi),
        rng.uniform(-PI, PI),
    )
}

fn max_abs(m: &Matrix3<f64>) -> f64 {
    m.iter().fold(0.0, |a: f64, b| a.max(b.abs()))
}

/// How far the angles' independently composed `[R]` is from `r`.
fn rebuild_error(s: Sequence, angles: &Vector3<f64>, r: &Matrix3<f64>) -> f64 {
    max_abs(&(composed_body_to_base(s, angles).matrix().transpose() - r))
}

fn in_range(s: Sequence, a: &Vector3<f64>) -> bool {
    let (lo, hi) = middle_range(s);
    a[0] > -PI && a[0] <= PI && a[2] > -PI && a[2] <= PI && a[1] >= lo && a[1] <= hi
}

/// SciPy's `test_stats`: |mean| of the signed errors and their RMS.
fn stats(errors: &[f64]) -> (f64, f64) {
    let n = errors.len() as f64;
    let mean = errors.iter().sum::<f64>() / n;
    let rms = (errors.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
    (mean.abs(), rms)
}

/// One extraction route, from a rotation given by its angles.
type Route = fn(Sequence, &Vector3<f64>) -> Vector3<f64>;

const ROUTES: [(&str, Route); 3] = [
    ("angles_from_base_to_body", |s, a| {
        s.angles_from_base_to_body(&s.base_to_body(a))
    }),
    ("angles_from_body_to_base", |s, a| {
        s.angles_from_body_to_base(&composed_body_to_base(s, a))
    }),
    ("angles_from_quaternion", |s, a| {
        s.angles_from_quaternion(&s.quaternion(a))
    }),
];

#[test]
fn random_triples_come_back_as_scipy_requires() {
    for (route, extract) in ROUTES {
        let mut worst = (0.0f64, 0.0f64, 0.0f64);
        for s in Sequence::ALL {
            let mut rng = Rng(0x9e37_79b9_7f4a_7c15 ^ s as u64);
            let mut errors = [Vec::new(), Vec::new(), Vec::new()];
            for _ in 0..1000 {
                let a = random_angles(s, &mut rng);
                let got = extract(s, &a);
                assert!(in_range(s, &got), "{route} {s}: {got:?} out of range");
                let rebuilt = rebuild_error(s, &got, &s.base_to_body(&a));
                assert!(rebuilt < 1e-12, "{route} {s} {a:?}: rebuilt to {rebuilt:e}");
                worst.2 = worst.2.max(rebuilt);
                let f = factor(s, a[1]).abs();
                if f > 1e-3 {
                    for i in 0..3 {
                        let e = got[i] - a[i];
                        // SciPy's rtol = 1e-12, plus the conditioning ε/F of the
                        // outer angles that grows toward the singularity.
                        let bound = 1e-12 * a[i].abs() + 4.0 * f64::EPSILON / f;
                        assert!(
                            e.abs() <= bound,
                            "{route} {s} {a:?}: θ{} off by {e:e}",
                            i + 1
                        );
                        errors[i].push(e);
                    }
                }
            }
            for (i, e) in errors.iter().enumerate() {
                let (mean, rms) = stats(e);
                assert!(mean < 1e-15, "{route} {s} θ{}: mean error {mean:e}", i + 1);
                assert!(rms < 1e-14, "{route} {s} θ{}: RMS error {rms:e}", i + 1);
                worst.0 = worst.0.max(mean);
                worst.1 = worst.1.max(rms);
            }
        }
        println!(
            "{route}: worst |mean| {:.2e}, worst RMS {:.2e}, worst rebuilt matrix {:.2e}",
            worst.0, worst.1, worst.2
        );
    }
}

#[test]
fn at_and_near_gimbal_lock_the_matrix_is_rebuilt() {
    let offsets = [0.0, 1e-15, 1e-13, 1e-11, 1e-9, 1e-8, 1e-7, 1e-5, 1e-3];
    for (route, extract) in ROUTES {
        let mut worst = 0.0f64;
        for s in Sequence::ALL {
            let mut rng = Rng(0x2545_f491_4f6c_dd1d ^ s as u64);
            let (lo, hi) = middle_range(s);
            for _ in 0..50 {
                for offset in offsets {
                    for theta2 in [lo + offset, hi - offset] {
                        let a = Vector3::new(rng.uniform(-PI, PI), theta2, rng.uniform(-PI, PI));
                        let got = extract(s, &a);
                        assert!(in_range(s, &got), "{route} {s}: {got:?} out of range");
                        let rebuilt = rebuild_error(s, &got, &s.base_to_body(&a));
                        assert!(
                            rebuilt < 1e-12,
                            "{route} {s} {a:?}: {got:?} rebuilds to {rebuilt:e}"
                        );
                        worst = worst.max(rebuilt);
                        if offset == 0.0 {
                            assert_eq!(got[2], 0.0, "{route} {s}: θ3 = 0 at gimbal lock");
                        }
                    }
                }
            }
        }
        println!("{route}: worst rebuilt matrix at and near gimbal lock {worst:.2e}");
    }
}

/// At lock θ1 carries the whole rotation: the sum or difference of the
/// outer angles, as the matrix only depends on that.
#[test]
fn at_gimbal_lock_theta1_carries_the_rotation() {
    let s = Sequence::Body321;
    let a = Vector3::new(0.7, FRAC_PI_2, 0.2);
    let got = s.angles_from_base_to_body(&s.base_to_body(&a));
    assert!(
        (got - Vector3::new(0.5, FRAC_PI_2, 0.0)).norm() < 1e-15,
        "{got:?}"
    );
    let a = Vector3::new(0.7, -FRAC_PI_2, 0.2);
    let got = s.angles_from_base_to_body(&s.base_to_body(&a));
    assert!(
        (got - Vector3::new(0.9, -FRAC_PI_2, 0.0)).norm() < 1e-15,
        "{got:?}"
    );
    let s = Sequence::Body313;
    let a = Vector3::new(0.7, 0.0, 0.2);
    let got = s.angles_from_quaternion(&s.quaternion(&a));
    assert!(
        (got - Vector3::new(0.9, 0.0, 0.0)).norm() < 1e-15,
        "{got:?}"
    );
}

#[test]
fn entries_just_past_one_give_no_nan() {
    for s in Sequence::ALL {
        let (lo, hi) = middle_range(s);
        for theta2 in [lo, hi] {
            let mut r = s.base_to_body(&Vector3::new(0.4, theta2, -1.1));
            for e in r.iter_mut() {
                if e.abs() > 0.999 {
                    *e = e.signum() * (1.0 + f64::EPSILON);
                }
            }
            let got = s.angles_from_base_to_body(&r);
            assert!(got.iter().all(|x| x.is_finite()), "{s}: {got:?}");
            assert!((got[1] - theta2).abs() < 1e-7, "{s}: {got:?}");
        }
    }
}

#[test]
fn quaternion_sign_does_not_matter() {
    let mut rng = Rng(7);
    for s in Sequence::ALL {
        for _ in 0..100 {
            let a = random_angles(s, &mut rng);
            let q = s.quaternion(&a);
            let minus = UnitQuaternion::new_unchecked(-q.into_inner());
            let (p, m) = (
                s.angles_from_quaternion(&q),
                s.angles_from_quaternion(&minus),
            );
            assert!((p - m).norm() < 1e-14, "{s}: {p:?} vs {m:?}");
        }
    }
}

#[test]
fn f32_extraction_meets_the_f32_bounds() {
    let mut worst = 0.0f32;
    for s in Sequence::ALL {
        let mut rng = Rng(0xdead_beef ^ s as u64);
        let (lo, hi) = middle_range(s);
        for n in 0..1000 {
            let mut a = random_angles(s, &mut rng).cast::<f32>();
            if n % 10 == 0 {
                a[1] = if n % 20 == 0 { lo as f32 } else { hi as f32 };
            }
            let r = s.base_to_body(&a);
            for got in [
                s.angles_from_base_to_body(&r),
                s.angles_from_quaternion(&s.quaternion(&a)),
            ] {
                let rebuilt = composed_body_to_base(s, &got).matrix().transpose() - r;
                let e = rebuilt.iter().fold(0.0f32, |m, x| m.max(x.abs()));
                assert!(e < 1e-6, "{s} {a:?}: {got:?} rebuilds to {e:e}");
                worst = worst.max(e);
            }
        }
    }
    println!("f32: worst rebuilt matrix {worst:.2e}");
    assert!(gimbal_lock_threshold::<f32>() < 1e-6);
}

#[test]
fn try_extraction_refuses_what_is_not_a_rotation() {
    let s = Sequence::Space123;
    let a = Vector3::new(0.3, -0.4, 2.0);
    let r = s.base_to_body(&a);
    let got = s.try_angles_from_base_to_body(&r).unwrap();
    assert!((got - a).norm() < 1e-14);
    let scaled = r * 2.0;
    let err: NotARotation = s.try_angles_from_base_to_body(&scaled).unwrap_err();
    assert!(err.orthogonality_error() > 2.9, "{err}");
    // A multiple of a rotation still gives its angles without the check.
    assert!((s.angles_from_base_to_body(&scaled) - a).norm() < 1e-14);
    let mirrored = -r;
    let err = s.try_angles_from_base_to_body(&mirrored).unwrap_err();
    assert!(err.determinant() < 0.0, "{err}");
    let mut nan = r;
    nan[(2, 1)] = f64::NAN;
    assert!(s.try_angles_from_base_to_body(&nan).is_err());
    assert!(s.angles_from_base_to_body(&nan).iter().any(|x| x.is_nan()));
    let nudged = Rotation3::from_matrix_unchecked(r * (1.0 + 1e-12));
    assert!(s.try_angles_from_base_to_body(nudged.matrix()).is_ok());
}

/// A rotation built by glam (another implementation, f32) comes back as the
/// angles it was built from.
#[test]
fn glam_rotations_come_back_as_their_angles() {
    use glam::{EulerRot, Mat3};
    let cases = [
        (Sequence::Body321, EulerRot::ZYX),
        (Sequence::Body123, EulerRot::XYZ),
        (Sequence::Body313, EulerRot::ZXZ),
        (Sequence::Space321, EulerRot::ZYXEx),
    ];
    for (s, rot) in cases {
        let (a, b, c) = (0.4f32, 0.5f32, -0.6f32);
        let m = Mat3::from_euler(rot, a, b, c);
        let body_to_base = Matrix3::from_column_slice(&m.to_cols_array());
        let got = s.angles_from_base_to_body(&body_to_base.transpose());
        let want = Vector3::new(a, b, c);
        assert!((got - want).norm() < 1e-6, "{s}: {got:?} vs {want:?}");
    }
}

/// Every extraction takes every form of a rotation: a `Matrix3`, a 3×3 view
/// of a 4×4 homogeneous transform, a `Rotation3`, a `UnitQuaternion` and a
/// `Quaternion` of another norm, each in either direction. Every result
/// rebuilds the independently composed matrix, the matrix forms agree with
/// each other to the bit, and so do the quaternion forms scaled by a power
/// of two (the formulas read ratios of the components).
#[test]
fn every_extraction_takes_every_form_of_a_rotation() {
    use kinematics::Orientation;
    use kinematics::nalgebra::{Matrix4, Quaternion};

    /// All the extractions of `s` for a rotation given body-to-base
    /// (`to_base`) and base-to-body (`to_body`), both of one form.
    fn all<R: Orientation<Scalar = f64>>(
        s: Sequence,
        to_base: &R,
        to_body: &R,
        near: &Vector3<f64>,
    ) -> Vec<(&'static str, Vector3<f64>)> {
        vec![
            ("base_to_body", s.angles_from_base_to_body(to_body)),
            ("body_to_base", s.angles_from_body_to_base(to_base)),
            ("quaternion", s.angles_from_quaternion(to_base)),
            (
                "try base_to_body",
                s.try_angles_from_base_to_body(to_body).unwrap(),
            ),
            (
                "try body_to_base",
                s.try_angles_from_body_to_base(to_base).unwrap(),
            ),
            (
                "base_to_body_near",
                s.angles_from_base_to_body_near(to_body, near),
            ),
            (
                "body_to_base_near",
                s.angles_from_body_to_base_near(to_base, near),
            ),
            (
                "quaternion_near",
                s.angles_from_quaternion_near(to_base, near),
            ),
            (
                "base_to_body_series",
                s.angles_from_base_to_body_series(std::slice::from_ref(to_body), Some(near))[0],
            ),
            (
                "body_to_base_series",
                s.angles_from_body_to_base_series(std::slice::from_ref(to_base), Some(near))[0],
            ),
            (
                "quaternion_series",
                s.angles_from_quaternion_series(std::slice::from_ref(to_base), Some(near))[0],
            ),
        ]
    }

    let mut rng = Rng(27);
    for s in Sequence::ALL {
        for _ in 0..50 {
            let a = random_angles(s, &mut rng);
            let rotation = s.body_to_base(&a);
            let matrix: Matrix3<f64> = *rotation.matrix();
            let mut pose = Matrix4::identity();
            pose.fixed_view_mut::<3, 3>(0, 0).copy_from(&matrix);
            let mut pose_t = Matrix4::identity();
            pose_t
                .fixed_view_mut::<3, 3>(0, 0)
                .copy_from(&matrix.transpose());
            let q = s.quaternion(&a);
            let scaled = q.into_inner() * 4.0;
            let matrix_forms = [
                all(s, &matrix, &matrix.transpose(), &a),
                all(
                    s,
                    &pose.fixed_view::<3, 3>(0, 0),
                    &pose_t.fixed_view::<3, 3>(0, 0),
                    &a,
                ),
                all(s, &rotation, &rotation.inverse(), &a),
            ];
            let quaternion_forms = [
                all(s, &q, &q.inverse(), &a),
                all(s, &scaled, &scaled.conjugate(), &a),
            ];
            for forms in [&matrix_forms[..], &quaternion_forms[..]] {
                for form in forms {
                    for ((name, got), (_, first)) in form.iter().zip(&forms[0]) {
                        assert_eq!(got, first, "{s} {name}: the forms differ");
                        let e = rebuild_error(s, got, &matrix.transpose());
                        assert!(e < 1e-14, "{s} {name} {a:?}: {got:?} rebuilds to {e:e}");
                    }
                }
            }
        }
    }
    // The checked forms refuse what each form can hold that is no rotation.
    let s = Sequence::Body321;
    let twice = UnitQuaternion::new_unchecked(Quaternion::new(2.0, 0.0, 0.0, 0.0));
    assert!(s.try_angles_from_body_to_base(&twice).is_err());
    assert!(
        s.try_angles_from_base_to_body(&Quaternion::new(0.0, 0.0, 0.0, 0.0))
            .is_err()
    );
    assert!(
        s.try_angles_from_body_to_base(&Quaternion::new(2.0, 0.0, 0.0, 0.0))
            .is_ok()
    );
    let reflection = Rotation3::from_matrix_unchecked(-Matrix3::<f64>::identity());
    let err = s.try_angles_from_body_to_base(&reflection).unwrap_err();
    assert!(err.determinant() < 0.0, "{err}");
}

/// The static types take the same forms through the trait, so code generic
/// over the sequence can pass any of them.
#[test]
fn generic_code_passes_any_form() {
    use kinematics::RotationSequence;
    use kinematics::sequences::Space313;
    fn pitch<S: RotationSequence, R: kinematics::Orientation<Scalar = f64>>(s: S, r: &R) -> f64 {
        s.angles_from_body_to_base(r)[1]
    }
    let a = Vector3::new(0.3, 1.1, -0.4);
    let q = Space313.quaternion(&a);
    let r = Space313.body_to_base(&a);
    assert!((pitch(Space313, &q) - 1.1).abs() < 1e-15);
    assert!((pitch(Space313, &r) - 1.1).abs() < 1e-15);
    assert!((pitch(Space313, r.matrix()) - 1.1).abs() < 1e-15);
}
