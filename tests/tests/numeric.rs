//! The generated code against independent numerics, for all 24 sequences, in
//! f64 and f32: nalgebra's axis-angle compositions, central differences, and
//! the algebraic identities between the maps. `PROPTEST_CASES` raises the
//! number of random cases (see TESTING.md for the release-mode run).

use approx::assert_relative_eq;
use kinematics::nalgebra::{Matrix3, Vector3};
use kinematics::{RotationSequence, Sequence, sequences::*};
use kinematics_tests::{composed_body_to_base, derivative, singular_factor, vee};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

fn vec3(range: std::ops::Range<f64>) -> impl Strategy<Value = Vector3<f64>> {
    [range.clone(), range.clone(), range].prop_map(Vector3::from)
}

fn angles() -> impl Strategy<Value = Vector3<f64>> {
    vec3(-PI..PI)
}

fn rates() -> impl Strategy<Value = Vector3<f64>> {
    vec3(-2.0..2.0)
}

/// Away from the singularity by a margin, so rates stay well conditioned.
fn regular(s: Sequence, a: &Vector3<f64>) -> bool {
    singular_factor(s, a[1]).abs() > 0.1
}

fn reversed(v: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(v[2], v[1], v[0])
}

proptest! {
    #![proptest_config(kinematics_tests::proptest_config())]

    #[test]
    fn matrix_is_a_rotation_composed_of_simple_rotations(a in angles()) {
        for s in Sequence::ALL {
            let r = s.base_to_body(&a);
            assert_relative_eq!(r * r.transpose(), Matrix3::identity(), epsilon = 1e-14);
            assert_relative_eq!(r.determinant(), 1.0, epsilon = 1e-14);
            let composed = composed_body_to_base(s, &a);
            assert_relative_eq!(r.transpose(), *composed.matrix(), epsilon = 1e-14);
            assert_eq!(*s.body_to_base(&a).matrix(), r.transpose(), "{s}");
        }
    }

    #[test]
    fn omega_body_is_the_vee_of_r_transpose_r_dot(a in angles(), d in rates()) {
        for s in Sequence::ALL {
            // Q(t) = body_to_base(θ + t θ̇); Q̇ = Q [ω_body×].
            let q_dot = derivative(1e-5, |t| *composed_body_to_base(s, &(a + d * t)).matrix());
            let q = composed_body_to_base(s, &a);
            let expected = vee(&(q.matrix().transpose() * q_dot));
            assert_relative_eq!(s.omega_body(&a, &d), expected, epsilon = 1e-8);
            assert_relative_eq!(s.omega_map_body(&a) * d, s.omega_body(&a, &d), epsilon = 1e-14);
        }
    }

    #[test]
    fn omega_base_is_the_body_vector_rotated(a in angles(), d in rates()) {
        for s in Sequence::ALL {
            let rotated = s.body_to_base(&a) * s.omega_body(&a, &d);
            assert_relative_eq!(s.omega_base(&a, &d), rotated, epsilon = 1e-13);
            assert_relative_eq!(s.omega_map_base(&a) * d, s.omega_base(&a, &d), epsilon = 1e-14);
            // Q̇ Qᵀ = [ω_base×], independently.
            let q_dot = derivative(1e-5, |t| *composed_body_to_base(s, &(a + d * t)).matrix());
            let q = composed_body_to_base(s, &a);
            assert_relative_eq!(vee(&(q_dot * q.matrix().transpose())), rotated, epsilon = 1e-8);
        }
    }

    #[test]
    fn rates_invert_omega(a in angles(), d in rates()) {
        for s in Sequence::ALL.into_iter().filter(|s| regular(*s, &a)) {
            let body = s.rates_from_omega_body(&a, &s.omega_body(&a, &d)).unwrap();
            let base = s.rates_from_omega_base(&a, &s.omega_base(&a, &d)).unwrap();
            assert_relative_eq!(body, d, epsilon = 1e-12);
            assert_relative_eq!(base, d, epsilon = 1e-12);
        }
    }

    #[test]
    fn omega_dot_is_the_derivative_of_omega(a in angles(), d in rates(), dd in rates()) {
        for s in Sequence::ALL {
            // θ(t) = θ + θ̇ t + θ̈ t²/2, θ̇(t) = θ̇ + θ̈ t.
            let at = |t: f64| (a + d * t + dd * (t * t / 2.0), d + dd * t);
            let body = derivative(1e-5, |t| { let (x, y) = at(t); s.omega_body(&x, &y) });
            let base = derivative(1e-5, |t| { let (x, y) = at(t); s.omega_base(&x, &y) });
            assert_relative_eq!(s.omega_dot_body(&a, &d, &dd), body, epsilon = 1e-8);
            assert_relative_eq!(s.omega_dot_base(&a, &d, &dd), base, epsilon = 1e-8);
        }
    }

    #[test]
    fn space_abc_is_body_cba_reversed(a in angles(), d in rates(), dd in rates()) {
        for s in Sequence::ALL {
            let m = s.mirror();
            let (ra, rd, rdd) = (reversed(&a), reversed(&d), reversed(&dd));
            assert_relative_eq!(m.base_to_body(&ra), s.base_to_body(&a), epsilon = 1e-14);
            assert_relative_eq!(m.omega_body(&ra, &rd), s.omega_body(&a, &d), epsilon = 1e-14);
            assert_relative_eq!(m.omega_base(&ra, &rd), s.omega_base(&a, &d), epsilon = 1e-14);
            assert_relative_eq!(m.omega_dot_body(&ra, &rd, &rdd), s.omega_dot_body(&a, &d, &dd), epsilon = 1e-13);
            assert_relative_eq!(m.omega_dot_base(&ra, &rd, &rdd), s.omega_dot_base(&a, &d, &dd), epsilon = 1e-13);
            if regular(s, &a) {
                let w = s.omega_body(&a, &d);
                let mine = s.rates_from_omega_body(&a, &w).unwrap();
                let theirs = m.rates_from_omega_body(&ra, &w).unwrap();
                assert_relative_eq!(reversed(&theirs), mine, epsilon = 1e-12);
            }
        }
    }

    #[test]
    fn f32_agrees_with_f64(a in angles(), d in rates(), dd in rates()) {
        let (a32, d32, dd32) = (a.cast::<f32>(), d.cast::<f32>(), dd.cast::<f32>());
        let close = |x: Vector3<f32>, y: Vector3<f64>| {
            assert_relative_eq!(x.cast::<f64>(), y, epsilon = 2e-5 * (1.0 + y.amax()));
        };
        for s in Sequence::ALL {
            let r32 = s.base_to_body(&a32);
            assert_relative_eq!(r32 * r32.transpose(), Matrix3::identity(), epsilon = 1e-6);
            assert_relative_eq!(r32.cast::<f64>(), s.base_to_body(&a), epsilon = 1e-6);
            close(s.omega_body(&a32, &d32), s.omega_body(&a, &d));
            close(s.omega_base(&a32, &d32), s.omega_base(&a, &d));
            close(s.omega_dot_body(&a32, &d32, &dd32), s.omega_dot_body(&a, &d, &dd));
            close(s.omega_dot_base(&a32, &d32, &dd32), s.omega_dot_base(&a, &d, &dd));
            if regular(s, &a) {
                let w = s.omega_body(&a, &d);
                close(s.rates_from_omega_body(&a32, &w.cast()).unwrap(), d);
                let w = s.omega_base(&a, &d);
                close(s.rates_from_omega_base(&a32, &w.cast()).unwrap(), d);
            }
        }
    }
}

/// The middle angles at which each kind of sequence locks.
fn singular_middles(s: Sequence) -> [f64; 2] {
    if s.singular_factor().is_sine() {
        [0.0, PI]
    } else {
        [FRAC_PI_2, -FRAC_PI_2]
    }
}

#[test]
fn singular_configurations_are_errors_that_name_the_condition() {
    let w = Vector3::new(0.3, -0.2, 0.5);
    for s in Sequence::ALL {
        for t2 in singular_middles(s) {
            let a = Vector3::new(0.7, t2, -1.1);
            for result in [
                s.rates_from_omega_body(&a, &w),
                s.rates_from_omega_base(&a, &w),
            ] {
                let e = result.expect_err(s.name());
                assert_eq!(e.condition(), s.singularity());
                assert_eq!(e.sequence(), s.name());
                assert!(e.value().abs() < 1e-15, "{s}: {}", e.value());
                assert!(e.to_string().contains(s.singularity()));
            }
            let a32 = a.cast::<f32>();
            let e = s
                .rates_from_omega_body(&a32, &w.cast())
                .expect_err(s.name());
            assert_eq!(e.condition(), s.singularity());
        }
    }
}

#[test]
fn near_singular_rates_are_finite_and_consistent() {
    for s in Sequence::ALL {
        for margin in [1e-7f64, 1e-5, 1e-3] {
            // θ2 chosen so that the singular factor equals `margin` in magnitude.
            let t2 = if s.singular_factor().is_sine() {
                margin.asin()
            } else {
                margin.acos()
            };
            assert_relative_eq!(singular_factor(s, t2).abs(), margin, max_relative = 1e-6);
            let a = Vector3::new(0.4, t2, -0.9);
            let d = Vector3::new(0.2, -0.1, 0.3);
            let cases = [
                (
                    s.omega_map_body(&a),
                    s.rates_from_omega_body(&a, &s.omega_body(&a, &d)),
                ),
                (
                    s.omega_map_base(&a),
                    s.rates_from_omega_base(&a, &s.omega_base(&a, &d)),
                ),
            ];
            for (map, rates) in cases {
                let rates = rates.unwrap_or_else(|e| panic!("{s} at {margin}: {e}"));
                assert!(rates.iter().all(|r| r.is_finite()));
                // Forward error within the conditioning ε/margin, and the
                // rates reproduce ω to working precision.
                let forward = (rates - d).amax();
                assert!(forward < 1e-14 / margin, "{s} at {margin}: {forward}");
                let backward = (map * rates - map * d).amax();
                assert!(backward < 1e-14, "{s} at {margin}: {backward}");
            }
        }
    }
}

#[test]
fn the_threshold_separates_ok_from_err() {
    let w = Vector3::new(0.3, -0.2, 0.5);
    let threshold = kinematics::singularity_threshold::<f64>();
    for s in Sequence::ALL {
        let theta = |factor: f64| {
            if s.singular_factor().is_sine() {
                factor.asin()
            } else {
                factor.acos()
            }
        };
        let above = Vector3::new(0.1, theta(threshold * 1.01), 0.2);
        let below = Vector3::new(0.1, theta(threshold * 0.5), 0.2);
        assert!(s.rates_from_omega_body(&above, &w).is_ok(), "{s}");
        assert!(s.rates_from_omega_body(&below, &w).is_err(), "{s}");
        assert!(s.rates_from_omega_base(&below, &w).is_err(), "{s}");
    }
}

macro_rules! each_type {
    ($check:ident: $($name:ident),*) => { $( $check($name, Sequence::$name); )* };
}

fn same<S: RotationSequence + Into<Sequence>>(typed: S, dynamic: Sequence) {
    assert_eq!(typed.into(), dynamic);
    assert_eq!(S::NAME, dynamic.name());
    assert_eq!(S::AXES, dynamic.axes());
    assert_eq!(S::FRAME, dynamic.frame());
    assert_eq!(S::SINGULARITY, dynamic.singularity());
    assert_eq!(S::FORMULAS, dynamic.formulas());
    assert_eq!(dynamic.name().parse::<Sequence>(), Ok(dynamic));
    let (a, d, dd) = (
        Vector3::new(0.3, 0.5, -0.7),
        Vector3::new(1.0, -2.0, 0.5),
        Vector3::new(0.1, 0.2, 0.3),
    );
    assert_eq!(typed.base_to_body(&a), dynamic.base_to_body(&a));
    assert_eq!(typed.body_to_base(&a), dynamic.body_to_base(&a));
    assert_eq!(typed.omega_map_body(&a), dynamic.omega_map_body(&a));
    assert_eq!(typed.omega_map_base(&a), dynamic.omega_map_base(&a));
    assert_eq!(typed.omega_body(&a, &d), dynamic.omega_body(&a, &d));
    assert_eq!(typed.omega_base(&a, &d), dynamic.omega_base(&a, &d));
    assert_eq!(
        typed.rates_from_omega_body(&a, &d),
        dynamic.rates_from_omega_body(&a, &d)
    );
    assert_eq!(
        typed.rates_from_omega_base(&a, &d),
        dynamic.rates_from_omega_base(&a, &d)
    );
    assert_eq!(
        typed.omega_dot_body(&a, &d, &dd),
        dynamic.omega_dot_body(&a, &d, &dd)
    );
    assert_eq!(
        typed.omega_dot_base(&a, &d, &dd),
        dynamic.omega_dot_base(&a, &d, &dd)
    );
}

#[test]
fn dispatch_equals_the_generated_types() {
    each_type!(same: Body123, Body132, Body213, Body231, Body312, Body321, Body121, Body131,
        Body212, Body232, Body313, Body323, Space123, Space132, Space213, Space231, Space312,
        Space321, Space121, Space131, Space212, Space232, Space313, Space323);
}

#[test]
fn the_expression_form_is_the_prebuilt_type() {
    let s: Body321 = kinematics::seq!(3 - 2 - 1, body);
    let t: Space313 = kinematics::seq!(Z - X - Z, extrinsic);
    let u: Body123 = kinematics::seq!(xyz, intrinsic);
    let v: Space321 = kinematics::seq!(321, space);
    assert_eq!((s, t, u, v), (Body321, Space313, Body123, Space321));
}

#[test]
fn huge_angles_and_subnormal_rates_stay_finite() {
    let tiny = f64::MIN_POSITIVE / 4.0;
    assert!(tiny > 0.0 && !tiny.is_normal());
    for s in Sequence::ALL {
        for a in [
            Vector3::new(1e6, -1e6, 3e5),
            Vector3::new(-7.5e5, 2.5e5, 1e6),
        ] {
            let d = Vector3::new(tiny, -tiny, 0.5);
            let r = s.base_to_body(&a);
            assert_relative_eq!(r * r.transpose(), Matrix3::identity(), epsilon = 1e-12);
            let all = [
                s.omega_body(&a, &d),
                s.omega_base(&a, &d),
                s.omega_dot_body(&a, &d, &d),
                s.omega_dot_base(&a, &d, &d),
            ];
            assert!(
                all.iter().flat_map(|v| v.iter()).all(|x| x.is_finite()),
                "{s} at {a:?}"
            );
            for rates in [
                s.rates_from_omega_body(&a, &d),
                s.rates_from_omega_base(&a, &d),
            ] {
                match rates {
                    Ok(v) => assert!(v.iter().all(|x| x.is_finite()), "{s}"),
                    Err(e) => assert!(e.value().abs() < e.threshold()),
                }
            }
        }
    }
}

/// Non-finite input gives non-finite output (NaN, or ±inf where an infinite
/// rate is only scaled), never a panic, and never a finite number that hides
/// the bad input; the rate maps return `Ok` with NaN for a NaN angle, since
/// NaN is not below the threshold.
#[test]
fn non_finite_input_propagates() {
    let w = Vector3::new(0.3, -0.2, 0.5);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for s in Sequence::ALL {
            for k in 0..3 {
                let mut a = Vector3::new(0.3, 0.4, 0.5);
                a[k] = bad;
                let uses = |m: Matrix3<f64>| m.iter().any(|x| !x.is_finite());
                assert!(uses(s.base_to_body(&a)), "{s} θ{}", k + 1);
                let mut d = Vector3::new(0.1, 0.2, 0.3);
                d[k] = bad;
                let a = Vector3::new(0.3, 0.4, 0.5);
                assert!(
                    s.omega_body(&a, &d).iter().any(|x| !x.is_finite()),
                    "{s} θ̇{}",
                    k + 1
                );
                assert!(
                    s.omega_dot_base(&a, &d, &d).iter().any(|x| !x.is_finite()),
                    "{s}"
                );
                let mut om = w;
                om[k] = bad;
                let r = s.rates_from_omega_body(&a, &om).expect("not singular");
                assert!(r.iter().any(|x| !x.is_finite()), "{s} ω{}", k + 1);
            }
            let nan_middle = Vector3::new(0.3, f64::NAN, 0.5);
            let r = s
                .rates_from_omega_base(&nan_middle, &w)
                .expect("NaN is not below the threshold");
            assert!(r.iter().any(|x| x.is_nan()));
        }
    }
}

/// glam's `EulerRot` for each sequence: intrinsic orders are ours body-fixed,
/// the `Ex` variants space-fixed, named by the axes in order of application.
fn glam_order(s: Sequence) -> glam::EulerRot {
    use glam::EulerRot::*;
    let body = s.frame() == kinematics::Frame::Body;
    match (s.axes(), body) {
        ([1, 2, 3], true) => XYZ,
        ([1, 3, 2], true) => XZY,
        ([2, 1, 3], true) => YXZ,
        ([2, 3, 1], true) => YZX,
        ([3, 1, 2], true) => ZXY,
        ([3, 2, 1], true) => ZYX,
        ([1, 2, 1], true) => XYX,
        ([1, 3, 1], true) => XZX,
        ([2, 1, 2], true) => YXY,
        ([2, 3, 2], true) => YZY,
        ([3, 1, 3], true) => ZXZ,
        ([3, 2, 3], true) => ZYZ,
        ([1, 2, 3], false) => XYZEx,
        ([1, 3, 2], false) => XZYEx,
        ([2, 1, 3], false) => YXZEx,
        ([2, 3, 1], false) => YZXEx,
        ([3, 1, 2], false) => ZXYEx,
        ([3, 2, 1], false) => ZYXEx,
        ([1, 2, 1], false) => XYXEx,
        ([1, 3, 1], false) => XZXEx,
        ([2, 1, 2], false) => YXYEx,
        ([2, 3, 2], false) => YZYEx,
        ([3, 1, 3], false) => ZXZEx,
        ([3, 2, 3], false) => ZYZEx,
        _ => unreachable!("24 sequences"),
    }
}

proptest! {
    #![proptest_config(kinematics_tests::proptest_config())]

    /// An independent implementation: glam's `from_euler` builds the active
    /// rotation for every one of the 24 orders, which is our `body_to_base`.
    #[test]
    fn body_to_base_is_glams_from_euler(a in angles()) {
        for s in Sequence::ALL {
            let g = glam::DMat3::from_euler(glam_order(s), a[0], a[1], a[2]);
            let r = s.body_to_base(&a);
            for i in 0..3 {
                for j in 0..3 {
                    // glam is column-major: col(j)[i] is row i, column j.
                    assert!((g.col(j)[i] - r[(i, j)]).abs() < 1e-14, "{s} ({i},{j})");
                }
            }
        }
    }
}
