//! Error-controlled attitude propagation, against exact solutions: a
//! constant ω along body axes turns the body-to-base quaternion as
//! `q(t) = q0 ⊗ exp(ω t / 2)`, and along base axes as `exp(ω t / 2) ⊗ q0`.
//! The near-lock case of the report (body 3-2-1 passing within |cos θ2| =
//! 0.052 of lock, where fixed steps returned `Ok` 8.4e-3 rad off), a path
//! that runs into the singularity, and the quaternion path read as
//! continuous angles.

use kinematics::nalgebra::{UnitQuaternion, Vector3};
use kinematics::propagate::{self, Along, Reason, Tolerance};
use kinematics::{RotationSequence, Sequence, sequences::Body321};

fn exact(
    q0: &UnitQuaternion<f64>,
    omega: &Vector3<f64>,
    along: Along,
    t: f64,
) -> UnitQuaternion<f64> {
    let turn = UnitQuaternion::from_scaled_axis(omega * t);
    match along {
        Along::Body => q0 * turn,
        Along::Base => turn * q0,
    }
}

/// The report's case: from (0, 0, −3°) with ω_body = (0, 1, 0) rad/s for 2 s.
#[test]
fn near_lock_the_adaptive_angles_meet_their_tolerance() {
    let start = Vector3::new(0.0, 0.0, -3f64.to_radians());
    let omega = Vector3::new(0.0, 1.0, 0.0);
    let q0 = Body321.quaternion(&start);
    let tolerance = Tolerance::new(1e-10, 1e-10);
    // The angle path at 2001 samples, each propagated from the one before,
    // against the exact quaternion path read with the continuous extraction.
    let samples = 2000;
    let mut angles = start;
    let mut previous = start;
    let mut closest: f64 = 1.0;
    for k in 1..=samples {
        let (a, b) = (
            (k - 1) as f64 * 2.0 / samples as f64,
            k as f64 * 2.0 / samples as f64,
        );
        angles = propagate::angles_adaptive(
            &Body321,
            &angles,
            |_t| omega,
            Along::Body,
            a,
            b,
            &tolerance,
        )
        .unwrap_or_else(|e| panic!("{e}"));
        let from_quaternion =
            Body321.angles_from_quaternion_near(&exact(&q0, &omega, Along::Body, b), &previous);
        assert!(
            (from_quaternion - angles).norm() < 1e-8,
            "t = {b}: {from_quaternion:?} vs {angles:?}"
        );
        assert!(
            (from_quaternion - previous).norm() < 0.05,
            "t = {b}: a jump"
        );
        previous = from_quaternion;
        closest = closest.min(angles[1].cos().abs());
    }
    assert!(
        (0.05..0.055).contains(&closest),
        "passes within {closest} of lock"
    );
    // In one call, and against the adaptive quaternion propagation.
    let end = propagate::angles_adaptive(
        &Body321,
        &start,
        |_t| omega,
        Along::Body,
        0.0,
        2.0,
        &tolerance,
    )
    .unwrap();
    let q = propagate::quaternion_adaptive(
        &q0,
        |_t| omega,
        Along::Body,
        0.0,
        2.0,
        &Tolerance::new(1e-12, 1e-12),
    )
    .unwrap();
    assert!(q.angle_to(&exact(&q0, &omega, Along::Body, 2.0)) < 1e-11);
    assert!(
        (Body321.angles_from_quaternion_near(&q, &end) - end).norm() < 1e-8,
        "{end:?}"
    );
    // The fixed-step form with 20 steps is the silent error the report found.
    let coarse =
        propagate::angles(&Body321, &start, |_t| omega, Along::Body, 0.0, 2.0, 20).unwrap();
    assert!((coarse - end).norm() > 1e-3);
}

/// The report's case with the roll offset φ shrunk: the nose then passes
/// within about sin φ of the vertical, where θ1 and θ3 swing by π at a rate
/// near 1/sin φ. Down to φ = 1e-6 the adaptive angles follow the exact path.
/// A path that ends on lock, or starts there, reaches the rate maps'
/// singularity threshold and the propagation ends with the time. At
/// φ = 1e-10 the swing lasts about 1e-10 s and the steps pass over it: the
/// angles come out on the other branch, which rebuilds the attitude within
/// the tolerance (the exact path through lock, φ = 0, does the same).
#[test]
fn a_path_into_the_singularity_ends_with_its_time() {
    let omega = Vector3::new(0.0, 1.0, 0.0);
    let tolerance = Tolerance::new(1e-10, 1e-10);
    let run = |start: &Vector3<f64>, t0: f64, t1: f64| {
        propagate::angles_adaptive(&Body321, start, |_t| omega, Along::Body, t0, t1, &tolerance)
    };
    for phi in [1e-3, 1e-6, 1e-10, 0.0] {
        let start = Vector3::new(0.0, 0.0, -phi);
        let end = run(&start, 0.0, 2.0).unwrap_or_else(|e| panic!("φ = {phi}: {e}"));
        let q = exact(&Body321.quaternion(&start), &omega, Along::Body, 2.0);
        assert!(
            Body321.quaternion(&end).angle_to(&q) < 1e-9,
            "φ = {phi}: {end:?}"
        );
        let back = Body321.angles_from_quaternion_near(&q, &end);
        assert!((back - end).norm() < 1e-7, "φ = {phi}: {end:?} vs {back:?}");
    }
    let half_pi = std::f64::consts::FRAC_PI_2;
    for (start, t1, at) in [
        (Vector3::zeros(), half_pi, half_pi),
        (Vector3::new(0.3, half_pi, 0.2), 1.0, 0.0),
    ] {
        let err = run(&start, 0.0, t1).unwrap_err();
        assert!((err.time() - at).abs() < 1e-6, "{err}");
        let Reason::Singular(singularity) = err.reason() else {
            panic!("{err}")
        };
        assert_eq!(singularity.condition(), "cos θ2 = 0");
        assert!(
            err.to_string().starts_with("propagation stopped at t = "),
            "{err}"
        );
    }
}

/// Every sequence, both frames of ω, a time-varying ω: the adaptive angles
/// agree with the adaptive quaternion to the tolerance's order, away from lock.
#[test]
fn adaptive_angles_and_quaternions_agree_for_every_sequence() {
    let omega = |t: f64| Vector3::new(0.3 * (2.0 * t).sin(), 0.2, -0.25 * t.cos());
    for s in Sequence::ALL {
        let middle = if s.axes()[0] == s.axes()[2] { 1.2 } else { 0.3 };
        let start = Vector3::new(0.5, middle, -0.7);
        for along in [Along::Body, Along::Base] {
            let tolerance = Tolerance::new(1e-11, 1e-11);
            let angles =
                propagate::angles_adaptive(&s, &start, omega, along, 0.0, 1.5, &tolerance).unwrap();
            let q = propagate::quaternion_adaptive(
                &s.quaternion(&start),
                omega,
                along,
                0.0,
                1.5,
                &tolerance,
            )
            .unwrap();
            let back = s.angles_from_quaternion_near(&q, &angles);
            assert!(
                (back - angles).norm() < 1e-8,
                "{s} {along:?}: {angles:?} vs {back:?}"
            );
        }
    }
}

/// Fixed and adaptive steps over an interval that does not start at 0, with
/// a rate that varies in time: a yaw rate t² about body z from level flight,
/// so that body 3-2-1's yaw is ∫₁³ t² dt = 26/3 and the others stay 0. RK4
/// integrates a cubic in t exactly, so the fixed-step angles meet it to
/// rounding; an interval read from 0, or times counted backwards from t0,
/// would integrate another part of t².
#[test]
fn steps_start_at_t0_and_follow_a_rate_that_varies_in_time() {
    let omega = |t: f64| Vector3::new(0.0, 0.0, t * t);
    let want = Vector3::new(26.0 / 3.0, 0.0, 0.0);
    let zero = Vector3::zeros();
    let a = propagate::angles(&Body321, &zero, omega, Along::Body, 1.0, 3.0, 10).unwrap();
    assert!((a - want).norm() < 1e-13, "{a:?}");
    let yaw = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), want[0]);
    let one = UnitQuaternion::identity();
    let q = propagate::quaternion(&one, omega, Along::Body, 1.0, 3.0, 2000);
    assert!(q.angle_to(&yaw) < 1e-10, "{}", q.angle_to(&yaw));
    let tolerance = Tolerance::new(1e-12, 1e-12);
    let a = propagate::angles_adaptive(&Body321, &zero, omega, Along::Body, 1.0, 3.0, &tolerance)
        .unwrap();
    assert!((a - want).norm() < 1e-10, "{a:?}");
    let q = propagate::quaternion_adaptive(&one, omega, Along::Base, 1.0, 3.0, &tolerance).unwrap();
    assert!(q.angle_to(&yaw) < 1e-10, "{}", q.angle_to(&yaw));
}

/// The step control at the end of the interval: a step that lands within
/// the step floor of t1 leaves a last step shorter than the floor, which is
/// not a failure; a budget of exactly the steps needed is enough, and one
/// of none is not. A constant yaw rate from level flight turns body 3-2-1's
/// yaw at that rate.
#[test]
fn the_last_step_may_be_below_the_floor_and_the_budget_exact() {
    let omega = |_t: f64| Vector3::new(0.0, 0.0, 0.2);
    let zero = Vector3::zeros();
    let want = Vector3::new(0.2, 0.0, 0.0);
    let run = |tolerance: &Tolerance<f64>| {
        propagate::angles_adaptive(&Body321, &zero, omega, Along::Body, 0.0, 1.0, tolerance)
    };
    let floor = Tolerance::new(1e-10, 1e-10).with_min_step(1e-6);
    let a = run(&floor.with_initial_step(1.0 - 1e-9)).unwrap();
    assert!((a - want).norm() < 1e-14, "{a:?}");
    let one = floor.with_initial_step(1.0).with_max_steps(1);
    let a = run(&one).unwrap();
    assert!((a - want).norm() < 1e-14, "{a:?}");
    let err = run(&one.with_max_steps(0)).unwrap_err();
    assert_eq!(err.reason(), &Reason::TooManySteps);
    assert_eq!(err.time(), 0.0);
}

#[test]
fn bad_omega_is_an_error_not_a_hang() {
    let tolerance = Tolerance::new(1e-10, 1e-10);
    let nan = |_t: f64| Vector3::new(f64::NAN, 0.0, 0.0);
    let err = propagate::angles_adaptive(
        &Body321,
        &Vector3::zeros(),
        nan,
        Along::Body,
        0.0,
        1.0,
        &tolerance,
    )
    .unwrap_err();
    assert_eq!(err.reason(), &Reason::NotFinite);
    let err = propagate::quaternion_adaptive(
        &UnitQuaternion::identity(),
        nan,
        Along::Body,
        0.0,
        1.0,
        &tolerance,
    )
    .unwrap_err();
    assert_eq!(err.reason(), &Reason::NotFinite);
    let mut few = tolerance;
    few.max_steps = 3;
    let fast = |_t: f64| Vector3::new(50.0, 0.0, 0.0);
    let err = propagate::quaternion_adaptive(
        &UnitQuaternion::identity(),
        fast,
        Along::Body,
        0.0,
        10.0,
        &few,
    )
    .unwrap_err();
    assert_eq!(err.reason(), &Reason::TooManySteps);
    assert!(err.time() < 10.0);
    // An empty interval returns the start.
    let q = UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3);
    assert_eq!(
        propagate::quaternion_adaptive(&q, fast, Along::Body, 1.0, 1.0, &tolerance).unwrap(),
        q
    );
}

/// An `f32` propagation reports its time and step in `f32`, and the named
/// constructors build what `new` builds, with the errors where their names
/// say.
#[test]
fn f32_propagation_reports_f32_times_and_tolerances_are_named() {
    let fast = |_t: f32| Vector3::new(50.0f32, 0.0, 0.0);
    let few = Tolerance::absolute(1e-5f32)
        .with_relative(1e-5)
        .with_max_steps(3);
    assert_eq!((few.absolute, few.relative, few.max_steps), (1e-5, 1e-5, 3));
    let err = propagate::quaternion_adaptive(
        &UnitQuaternion::identity(),
        fast,
        Along::Body,
        0.0f32,
        10.0,
        &few,
    )
    .unwrap_err();
    let time: f32 = err.time();
    assert!(time > 0.0 && time < 10.0, "{err}");
    assert_eq!(err.reason(), &Reason::TooManySteps);
    // A floor above the step the tolerance needs: the step is reported in f32.
    let floored = Tolerance::absolute(1e-7f32).with_min_step(0.5);
    let err = propagate::quaternion_adaptive(
        &UnitQuaternion::identity(),
        fast,
        Along::Body,
        0.0f32,
        10.0,
        &floored,
    )
    .unwrap_err();
    match err.reason() {
        Reason::StepTooSmall { step } => {
            let step: f32 = *step;
            assert!(step > 0.0 && step < 0.5, "{err}");
        }
        other => panic!("{other:?}"),
    }
    assert!(err.to_string().contains("below the floor"), "{err}");
    // The names put each number where it belongs.
    let t = Tolerance::absolute(1e-12)
        .with_relative(1e-9)
        .with_absolute(1e-11)
        .with_initial_step(0.5)
        .with_min_step(1e-6);
    assert_eq!((t.absolute, t.relative), (1e-11, 1e-9));
    assert_eq!((t.initial_step, t.min_step), (0.5, 1e-6));
    assert_eq!(
        Tolerance::absolute(1e-9).with_relative(1e-6),
        Tolerance::new(1e-9, 1e-6)
    );
    // Absolute control alone propagates: the exact turn about x.
    let omega = Vector3::new(0.3, 0.0, 0.0);
    let q = propagate::quaternion_adaptive(
        &UnitQuaternion::identity(),
        |_t| omega,
        Along::Body,
        0.0,
        2.0,
        &Tolerance::absolute(1e-12),
    )
    .unwrap();
    assert!(q.angle_to(&UnitQuaternion::from_scaled_axis(omega * 2.0)) < 1e-10);
}
