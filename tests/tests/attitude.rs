//! The quaternion, matrix rate, Jacobians, θ̈ maps, conversions, point kinematics and propagation against independent numerics, for all 24
//! sequences, in f64 and f32: the closed-form quaternion against nalgebra's
//! axis-angle quaternions, the matrix rate and Jacobians against central
//! differences, the second-order inverse against `omega_dot`, sequence
//! conversion, quaternion kinematics against finite differences, and the
//! reference examples for frames, points and propagation.

use approx::assert_relative_eq;
use kinematics::motion::{MovingFrame, add_angular_velocities};
use kinematics::nalgebra::{
    Matrix3, Point3, Quaternion, Rotation3, Translation3, UnitQuaternion, Vector3,
};
use kinematics::propagate::{self, Along};
use kinematics::quaternion::{
    omega_base_from_rate, omega_body_from_rate, rate_from_omega_base, rate_from_omega_body,
};
use kinematics::{Frame, Sequence, sequences::*};
use kinematics_tests::{axis, composed_body_to_base, derivative, singular_factor, vee};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

fn vec3(range: std::ops::Range<f64>) -> impl Strategy<Value = Vector3<f64>> {
    [range.clone(), range.clone(), range].prop_map(Vector3::from)
}

/// nalgebra's quaternion of the same composition as `composed_body_to_base`.
fn composed_quaternion(s: Sequence, a: &Vector3<f64>) -> UnitQuaternion<f64> {
    let [x, y, z] = s.axes();
    let q = |ax: u8, t: f64| UnitQuaternion::from_axis_angle(&axis(ax), t);
    let (q1, q2, q3) = (q(x, a[0]), q(y, a[1]), q(z, a[2]));
    match s.frame() {
        Frame::Body => q1 * q2 * q3,
        Frame::Space => q3 * q2 * q1,
    }
}

fn regular(s: Sequence, a: &Vector3<f64>) -> bool {
    singular_factor(s, a[1]).abs() > 0.1
}

proptest! {
    #![proptest_config(kinematics_tests::proptest_config())]

    #[test]
    fn quaternion_is_the_composed_rotation(a in vec3(-PI..PI)) {
        for s in Sequence::ALL {
            let q = s.quaternion(&a);
            assert_relative_eq!(q.norm(), 1.0, epsilon = 1e-15);
            let want = composed_quaternion(s, &a);
            // The same rotation, and the product's own sign.
            assert!((q.coords - want.coords).norm() < 1e-15, "{s}: {q:?} vs {want:?}");
            assert_relative_eq!(
                *q.to_rotation_matrix().matrix(),
                *s.body_to_base(&a).matrix(),
                epsilon = 1e-15
            );
            let q32 = s.quaternion(&a.cast::<f32>());
            assert!((q32.coords.cast::<f64>() - q.coords).norm() < 1e-6, "{s} f32");
        }
    }

    #[test]
    fn body_to_base_dot_is_s_of_omega_times_r(a in vec3(-PI..PI), d in vec3(-2.0..2.0)) {
        for s in Sequence::ALL {
            let r_dot = s.body_to_base_dot(&a, &d);
            let numeric: Matrix3<f64> =
                derivative(1e-6, |h| *s.body_to_base(&(a + d * h)).matrix());
            assert_relative_eq!(r_dot, numeric, epsilon = 1e-8);
            let r = *s.body_to_base(&a).matrix();
            assert_relative_eq!(vee(&(r_dot * r.transpose())), s.omega_base(&a, &d), epsilon = 1e-14);
            assert_relative_eq!(vee(&(r.transpose() * r_dot)), s.omega_body(&a, &d), epsilon = 1e-14);
        }
    }

    #[test]
    fn partials_are_finite_differences(a in vec3(-PI..PI)) {
        for s in Sequence::ALL {
            let partials = s.body_to_base_partials(&a);
            for (k, p) in partials.iter().enumerate() {
                let numeric: Matrix3<f64> =
                    derivative(1e-6, |h| *s.body_to_base(&(a + Vector3::ith(k, h))).matrix());
                assert_relative_eq!(*p, numeric, epsilon = 1e-8);
            }
            // The chain rule ties them to the matrix rate.
            let d = Vector3::new(0.3, -0.7, 1.1);
            let chain = partials[0] * d[0] + partials[1] * d[1] + partials[2] * d[2];
            assert_relative_eq!(chain, s.body_to_base_dot(&a, &d), epsilon = 1e-14);
        }
    }

    #[test]
    fn accels_invert_omega_dot(
        a in vec3(-PI..PI),
        d in vec3(-2.0..2.0),
        dd in vec3(-2.0..2.0),
    ) {
        for s in Sequence::ALL.into_iter().filter(|s| regular(*s, &a)) {
            let wd_body = s.omega_dot_body(&a, &d, &dd);
            let wd_base = s.omega_dot_base(&a, &d, &dd);
            assert_relative_eq!(s.accels_from_omega_dot_body(&a, &d, &wd_body).unwrap(), dd, epsilon = 1e-11);
            assert_relative_eq!(s.accels_from_omega_dot_base(&a, &d, &wd_base).unwrap(), dd, epsilon = 1e-11);
            // And against differentiating the rates along a trajectory.
            let w = s.omega_body(&a, &d);
            let numeric: Vector3<f64> = derivative(1e-5, |h| {
                let t = a + d * h + dd * (h * h / 2.0);
                let w_t = w + wd_body * h;
                s.rates_from_omega_body(&t, &w_t).unwrap()
            });
            assert_relative_eq!(numeric, dd, epsilon = 1e-6 * (1.0 + dd.norm()));
        }
    }

    #[test]
    fn convert_keeps_the_orientation(a in vec3(-PI..PI)) {
        for from in Sequence::ALL {
            for to in Sequence::ALL {
                let b = Sequence::convert(from, &a, to);
                assert_relative_eq!(
                    *to.body_to_base(&b).matrix(),
                    *from.body_to_base(&a).matrix(),
                    epsilon = 1e-13
                );
            }
            // Space A-B-C is body C-B-A with the angles reversed.
            let canonical = Sequence::convert(from, &a, from);
            if !from.is_singular(&canonical) {
                let mirrored = Sequence::convert(from, &a, from.mirror());
                assert_relative_eq!(mirrored, Vector3::new(canonical[2], canonical[1], canonical[0]), epsilon = 1e-9);
            }
        }
    }

    #[test]
    fn quaternion_rates_are_finite_differences(a in vec3(-PI..PI), d in vec3(-2.0..2.0)) {
        for s in [Sequence::Body321, Sequence::Body313, Sequence::Space123] {
            let q = s.quaternion(&a);
            let numeric: Quaternion<f64> =
                derivative(1e-6, |h| s.quaternion(&(a + d * h)).into_inner());
            let (wb, wn) = (s.omega_body(&a, &d), s.omega_base(&a, &d));
            let from_body = rate_from_omega_body(&q, &wb);
            let from_base = rate_from_omega_base(&q, &wn);
            assert!((from_body - numeric).norm() < 1e-8, "{s}");
            assert!((from_base - numeric).norm() < 1e-8, "{s}");
            assert_relative_eq!(omega_body_from_rate(&q, &numeric), wb, epsilon = 1e-8);
            assert_relative_eq!(omega_base_from_rate(&q, &numeric), wn, epsilon = 1e-8);
        }
    }

    #[test]
    fn transform_maps_points_and_free_vectors(a in vec3(-PI..PI), o in vec3(-5.0..5.0), p in vec3(-5.0..5.0)) {
        for s in Sequence::ALL {
            let iso = s.transform(&a, &o);
            let r = s.body_to_base(&a);
            assert_relative_eq!((iso * Point3::from(p)).coords, r * p + o, epsilon = 1e-13);
            assert_relative_eq!(iso * p, r * p, epsilon = 1e-13);
            assert_relative_eq!((iso.inverse() * (iso * Point3::from(p))).coords, p, epsilon = 1e-12);
        }
    }
}

/// At the singularity the accelerations fail as the rate maps do.
#[test]
fn accels_stop_at_the_singularity() {
    for s in Sequence::ALL {
        let theta2 = if s.singular_factor().is_sine() {
            0.0
        } else {
            FRAC_PI_2
        };
        let a = Vector3::new(0.2, theta2, -0.4);
        let v = Vector3::new(0.1, 0.2, 0.3);
        assert!(s.is_singular(&a), "{s}");
        let err = s.accels_from_omega_dot_body(&a, &v, &v).unwrap_err();
        assert_eq!(err.condition(), s.singularity());
        assert!(s.accels_from_omega_dot_base(&a, &v, &v).is_err());
        assert!(
            !s.is_singular(&Vector3::new(0.2, theta2 + 1e-7, -0.4)),
            "{s}"
        );
    }
}

#[test]
fn f32_supplementary_forms_agree_with_f64() {
    let a = Vector3::new(0.7, -0.3, 2.1);
    let d = Vector3::new(0.4, -1.2, 0.9);
    let (a32, d32) = (a.cast::<f32>(), d.cast::<f32>());
    for s in Sequence::ALL {
        assert!(
            (s.body_to_base_dot(&a32, &d32).cast::<f64>() - s.body_to_base_dot(&a, &d)).norm()
                < 1e-5
        );
        let (p32, p64) = (s.body_to_base_partials(&a32), s.body_to_base_partials(&a));
        for k in 0..3 {
            assert!((p32[k].cast::<f64>() - p64[k]).norm() < 1e-5, "{s}");
        }
        let wd = s.omega_dot_body(&a, &d, &d);
        if regular(s, &a) {
            let back = s
                .accels_from_omega_dot_body(&a32, &d32, &wd.cast::<f32>())
                .unwrap();
            assert!((back.cast::<f64>() - d).norm() < 1e-4, "{s}");
        }
        let b = Sequence::convert(s, &a32, Sequence::Body321);
        assert!(
            (Sequence::Body321.body_to_base(&b).matrix() - s.body_to_base(&a32).matrix()).norm()
                < 1e-5
        );
    }
}

/// Reference 001's worked example: R = 30° about z, origin (1, 3, 4),
/// ᴮP = (1, 2, 3) gives ᴬP = (0.866, 5.23, 7.00); the closed-form transform
/// of any sequence at the same orientation gives the same point.
#[test]
fn the_reference_point_mapping_example() {
    let origin = Vector3::new(1.0, 3.0, 4.0);
    let p = Point3::new(1.0, 2.0, 3.0);
    let want = Point3::new(0.866, 5.232, 7.0);
    let iso = Body321.transform(&Vector3::new(30f64.to_radians(), 0.0, 0.0), &origin);
    assert!((iso * p - want).norm() < 1e-3);
    let frame = MovingFrame::at_rest(
        Rotation3::from_axis_angle(&Vector3::z_axis(), 30f64.to_radians()),
        Point3::from(origin),
    );
    assert!((frame.position_of(&p) - want).norm() < 1e-3);
    assert_eq!(frame.isometry().translation, Translation3::from(origin));
}

/// Velocity and acceleration of points in a moving frame (7.59–7.64),
/// against differentiating the position along the motion numerically.
#[test]
fn point_motion_terms_are_derivatives_of_the_position() {
    let s = Body321;
    let (a0, d0, dd0) = (
        Vector3::new(0.3, -0.4, 0.8),
        Vector3::new(0.5, -0.2, 0.9),
        Vector3::new(-0.3, 0.6, 0.1),
    );
    let (o0, v0, acc0) = (
        Vector3::new(1.0, -2.0, 0.5),
        Vector3::new(0.2, 0.1, -0.3),
        Vector3::new(-0.1, 0.4, 0.2),
    );
    let (p0, pv, pa) = (
        Vector3::new(0.7, 0.2, -1.5),
        Vector3::new(-0.3, 0.8, 0.4),
        Vector3::new(0.2, -0.5, 0.6),
    );
    let angles = |t: f64| a0 + d0 * t + dd0 * (t * t / 2.0);
    let rates = |t: f64| d0 + dd0 * t;
    let position = |t: f64| {
        let o = o0 + v0 * t + acc0 * (t * t / 2.0);
        let p = p0 + pv * t + pa * (t * t / 2.0);
        s.body_to_base(&angles(t)) * p + o
    };
    let frame = |t: f64| MovingFrame {
        orientation: s.body_to_base(&angles(t)),
        origin: Point3::from(o0 + v0 * t + acc0 * (t * t / 2.0)),
        origin_velocity: v0 + acc0 * t,
        origin_acceleration: acc0,
        omega: s.omega_base(&angles(t), &rates(t)),
        omega_dot: s.omega_dot_base(&angles(t), &rates(t), &dd0),
    };
    let f = frame(0.0);
    let velocity = f.velocity_of(&Point3::from(p0), &pv);
    let numeric_v: Vector3<f64> = derivative(1e-5, position);
    assert_relative_eq!(velocity.total(), numeric_v, epsilon = 1e-8);
    let acceleration = f.acceleration_of(&Point3::from(p0), &pv, &pa);
    let numeric_a: Vector3<f64> = derivative(1e-4, |h| {
        frame(h)
            .velocity_of(
                &Point3::from(p0 + pv * h + pa * (h * h / 2.0)),
                &(pv + pa * h),
            )
            .total()
    });
    assert_relative_eq!(acceleration.total(), numeric_a, epsilon = 1e-6);
    // Each named term is the textbook expression.
    let r = f.orientation * p0;
    assert_relative_eq!(velocity.transverse, f.omega.cross(&r));
    assert_relative_eq!(acceleration.centripetal, f.omega.cross(&f.omega.cross(&r)));
    assert_relative_eq!(
        acceleration.coriolis,
        2.0 * f.omega.cross(&(f.orientation * pv))
    );
    assert_relative_eq!(acceleration.transverse, f.omega_dot.cross(&r));
    // A point fixed in the frame (7.59, 7.62) has no relative or Coriolis terms.
    let fixed = f.acceleration_of(&Point3::from(p0), &Vector3::zeros(), &Vector3::zeros());
    assert_eq!(fixed.coriolis, Vector3::zeros());
    assert_eq!(fixed.relative, Vector3::zeros());
}

/// (7.50) along a chain: the angular velocity of a body 3-2-1 gimbal built
/// as three single-axis joints is the sequence's `omega_base`.
#[test]
fn angular_velocities_add_along_a_chain() {
    let a = Vector3::new(0.4, -0.9, 1.3);
    let d = Vector3::new(0.7, -0.2, 0.5);
    let r1 = Rotation3::from_axis_angle(&Vector3::z_axis(), a[0]);
    let r2 = Rotation3::from_axis_angle(&Vector3::y_axis(), a[1]);
    let w01 = Vector3::z() * d[0];
    let w02 = add_angular_velocities(&w01, &r1, &(Vector3::y() * d[1]));
    let w03 = add_angular_velocities(&w02, &(r1 * r2), &(Vector3::x() * d[2]));
    assert_relative_eq!(w03, Body321.omega_base(&a, &d), epsilon = 1e-15);
}

/// Reference 002, Example 7.3: the same ∫ω gives different orientations.
#[test]
fn example_7_3_integrating_omega_depends_on_the_order() {
    let x = Vector3::new(FRAC_PI_2, 0.0, 0.0);
    let y = Vector3::new(0.0, FRAC_PI_2, 0.0);
    let run = |first: Vector3<f64>, second: Vector3<f64>| {
        let q = propagate::quaternion(
            &UnitQuaternion::identity(),
            |_| first,
            Along::Base,
            0.0,
            1.0,
            100,
        );
        propagate::quaternion(&q, |_| second, Along::Base, 1.0, 2.0, 100)
    };
    let z1_case1 = run(x, y) * Vector3::z();
    let z1_case2 = run(y, x) * Vector3::z();
    assert_relative_eq!(z1_case1, -Vector3::y(), epsilon = 1e-10);
    assert_relative_eq!(z1_case2, Vector3::x(), epsilon = 1e-10);
    // The same cases integrated as body 1-2-3 angle rates agree.
    let angles = |first: Vector3<f64>, second: Vector3<f64>| {
        let a = propagate::angles(
            &Body123,
            &Vector3::zeros(),
            |_| first,
            Along::Base,
            0.0,
            1.0,
            200,
        )
        .unwrap();
        let a = propagate::angles(&Body123, &a, |_| second, Along::Base, 1.0, 2.0, 200).unwrap();
        Body123.body_to_base(&a) * Vector3::z()
    };
    assert_relative_eq!(angles(x, y), -Vector3::y(), epsilon = 1e-9);
}

/// Constant ω has the exact solution `q(t) = exp(ω t / 2) q0` (base
/// components) or `q0 exp(ω t / 2)` (body components).
#[test]
fn constant_omega_matches_the_exact_solution() {
    let w = Vector3::new(0.3, -0.5, 0.8);
    let q0 = Body321.quaternion(&Vector3::new(0.2, 0.4, -0.1));
    let t = 3.0;
    let exact_base = UnitQuaternion::from_scaled_axis(w * t) * q0;
    let exact_body = q0 * UnitQuaternion::from_scaled_axis(w * t);
    let base = propagate::quaternion(&q0, |_| w, Along::Base, 0.0, t, 300);
    let body = propagate::quaternion(&q0, |_| w, Along::Body, 0.0, t, 300);
    assert!(base.angle_to(&exact_base) < 1e-10);
    assert!(body.angle_to(&exact_body) < 1e-10);
    assert_relative_eq!(base.norm(), 1.0, epsilon = 1e-15);
    let mut checked = 0;
    for s in Sequence::ALL {
        // Only where the exact path keeps clear of the singularity.
        let clear = (0..=300).all(|n| {
            let exact = q0 * UnitQuaternion::from_scaled_axis(w * (t * n as f64 / 300.0));
            singular_factor(s, s.angles_from_quaternion(&exact)[1]).abs() > 0.05
        });
        if !clear {
            continue;
        }
        let a0 = s.angles_from_quaternion(&q0);
        let a = propagate::angles(&s, &a0, |_| w, Along::Body, 0.0, t, 600).unwrap();
        let q = s.quaternion(&a);
        assert!(
            q.angle_to(&exact_body) < 1e-8,
            "{s}: {}",
            q.angle_to(&exact_body)
        );
        checked += 1;
    }
    assert!(checked >= 12, "only {checked} sequences were checked");
}

/// Propagating angles into gimbal lock stops with the error.
#[test]
fn angle_propagation_stops_at_gimbal_lock() {
    // Pitch up at 1 rad/s from level: the last stage lands on θ2 = π/2.
    let err = propagate::angles(
        &Body321,
        &Vector3::zeros(),
        |_| Vector3::new(0.0, 1.0, 0.0),
        Along::Body,
        0.0,
        FRAC_PI_2,
        100,
    )
    .unwrap_err();
    assert_eq!(err.condition(), "cos θ2 = 0");
    assert_eq!(
        propagate::angles(
            &Body321,
            &Vector3::new(0.1, 0.2, 0.3),
            |_| Vector3::zeros(),
            Along::Base,
            0.0,
            1.0,
            0
        ),
        Ok(Vector3::new(0.1, 0.2, 0.3))
    );
}

/// Equivalent angle-axis both ways (reference 001, 2.80–2.82) through
/// nalgebra, no wrapper needed: `Rotation3::from_axis_angle` builds (2.80);
/// to invert, go through `UnitQuaternion::from_rotation_matrix`, whose
/// `angle`, `axis` and `scaled_axis` stay accurate at θ → 0 and θ = π.
/// `Rotation3`'s own `angle`/`axis_angle` use acos of the trace and (2.82)'s
/// skew part, and fall short there (measured with nalgebra 0.35: angle 0 for
/// θ = 1e-9, a wrong axis at θ = π), so the crate's docs point to the
/// quaternion calls.
#[test]
fn angle_axis_through_nalgebras_quaternion_is_accurate_at_the_ends() {
    let k = Vector3::new(1.0, -2.0, 0.5).normalize();
    let unit = kinematics::nalgebra::Unit::new_normalize(k);
    for theta in [0.7, 1e-5, 1e-9, 1e-15, PI - 1e-9, PI] {
        let r = Rotation3::from_axis_angle(&unit, theta);
        let q = UnitQuaternion::from_rotation_matrix(&r);
        assert!(
            (q.angle() - theta).abs() <= 4.0 * f64::EPSILON * theta,
            "θ = {theta}: {}",
            q.angle()
        );
        let axis = q
            .axis()
            .expect("a non-zero rotation has an axis")
            .into_inner();
        assert!((axis - k).norm() < 1e-15, "θ = {theta}: {axis:?}");
        assert_relative_eq!(q.scaled_axis(), k * theta, max_relative = 1e-15);
        // And back: the same matrix.
        let back = UnitQuaternion::from_scaled_axis(q.scaled_axis()).to_rotation_matrix();
        assert_relative_eq!(*back.matrix(), *r.matrix(), epsilon = 1e-15);
    }
    assert!(
        UnitQuaternion::from_rotation_matrix(&Rotation3::<f64>::identity())
            .axis()
            .is_none()
    );
}

#[test]
fn composed_rotation_helper_agrees_with_the_quaternion_helper() {
    let a = Vector3::new(0.1, 0.2, 0.3);
    for s in Sequence::ALL {
        assert_relative_eq!(
            *composed_quaternion(s, &a).to_rotation_matrix().matrix(),
            *composed_body_to_base(s, &a).matrix(),
            epsilon = 1e-15
        );
    }
}
