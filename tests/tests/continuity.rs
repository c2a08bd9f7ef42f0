//! Continuous extraction along trajectories: for each of the 24 sequences,
//! smooth random angle trajectories that pass through gimbal lock, land on
//! it exactly at a sample, or pass within 1e-7 of it, while θ1 and θ3 turn
//! past ±π. The attitude at every sample is given as `[R]`, as `[R]ᵀ` and as
//! a quaternion, and each `_series` form must
//!
//! - rebuild every sample's rotation within 1e-12 (composed independently
//!   from nalgebra's axis-angle rotations),
//! - never jump by more than the true motion between neighbouring samples
//!   allows, and
//! - return the true angles wherever the rotation determines them
//!   (|cos θ2|, or |sin θ2|, above 1e-2), having started from them.

use kinematics::Sequence;
use kinematics::nalgebra::{Matrix3, Vector3};
use kinematics_tests::{Rng, composed_body_to_base};
use std::f64::consts::{FRAC_PI_2, PI};

fn symmetric(s: Sequence) -> bool {
    s.axes()[0] == s.axes()[2]
}

fn factor(s: Sequence, theta2: f64) -> f64 {
    if symmetric(s) {
        theta2.sin().abs()
    } else {
        theta2.cos().abs()
    }
}

const SAMPLES: usize = 2001;
const DURATION: f64 = 4.0;

fn time(k: usize) -> f64 {
    DURATION * k as f64 / (SAMPLES - 1) as f64
}

/// How θ2 meets the singularity at `lock`.
#[derive(Clone, Copy, Debug)]
enum Pass {
    /// Crosses it between samples.
    Through,
    /// Equals it exactly at sample 1000.
    OnASample,
    /// Comes within 1e-7 of it and turns back.
    Near,
}

/// A smooth trajectory: θ1 and θ3 turn by several radians with random
/// wiggles, θ2 meets `lock` as `pass` says.
fn trajectory(rng: &mut Rng, lock: f64, pass: Pass) -> Vec<Vector3<f64>> {
    let [r1, r3] = [rng.uniform(1.0, 2.5), -rng.uniform(1.0, 2.5)];
    let [a1, a3] = [rng.uniform(0.1, 0.5), rng.uniform(0.1, 0.5)];
    let [w1, w3] = [rng.uniform(0.5, 2.0), rng.uniform(0.5, 2.0)];
    let [p1, p3] = [rng.uniform(-PI, PI), rng.uniform(-PI, PI)];
    let slope = rng.uniform(0.2, 0.4)
        * if rng.uniform(0.0, 1.0) < 0.5 {
            -1.0
        } else {
            1.0
        };
    let t_lock = time(1000);
    (0..SAMPLES)
        .map(|k| {
            let t = time(k);
            let theta2 = match pass {
                Pass::Through => lock + slope * (t - t_lock - 0.0007),
                Pass::OnASample => lock + slope * (t - t_lock),
                Pass::Near => lock - slope.signum() * (1e-7 + 0.3 * (t - t_lock).powi(2)),
            };
            Vector3::new(
                p1 + r1 * t + a1 * (w1 * t).sin(),
                theta2,
                p3 + r3 * t + a3 * (w3 * t).cos(),
            )
        })
        .collect()
}

fn rotation_error(s: Sequence, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    let d: Matrix3<f64> =
        composed_body_to_base(s, a).matrix() - composed_body_to_base(s, b).matrix();
    d.iter().fold(0.0, |m: f64, x| m.max(x.abs()))
}

/// The three checks of the module docs, for one route's output.
fn check(s: Sequence, route: &str, pass: Pass, truth: &[Vector3<f64>], out: &[Vector3<f64>]) {
    assert_eq!(out.len(), truth.len());
    let step = |v: &[Vector3<f64>], k: usize| (v[k] - v[k - 1]).norm();
    for k in 0..truth.len() {
        let e = rotation_error(s, &out[k], &truth[k]);
        assert!(
            e <= 1e-12,
            "{s} {pass:?} {route} sample {k}: rotation off by {e:e}"
        );
        if factor(s, truth[k][1]) > 1e-2 {
            let d = (out[k] - truth[k]).norm();
            assert!(
                d < 1e-9,
                "{s} {pass:?} {route} sample {k}: {:?} vs true {:?}",
                out[k],
                truth[k]
            );
        }
        if k > 0 {
            let allowed = (k.saturating_sub(1).max(1)..=(k + 1).min(truth.len() - 1))
                .map(|j| step(truth, j))
                .fold(0.0, f64::max);
            let jump = step(out, k);
            assert!(
                jump <= 2.0 * allowed + 1e-9,
                "{s} {pass:?} {route} sample {k}: jumped {jump:e}, true motion {allowed:e}"
            );
        }
    }
}

#[test]
fn series_through_and_near_gimbal_lock_are_continuous() {
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    for s in Sequence::ALL {
        let locks: &[f64] = if symmetric(s) {
            &[0.0, PI]
        } else {
            &[FRAC_PI_2, -FRAC_PI_2]
        };
        for &lock in locks {
            for pass in [Pass::Through, Pass::OnASample, Pass::Near] {
                let truth = trajectory(&mut rng, lock, pass);
                let start = Some(&truth[0]);
                let rs: Vec<_> = truth.iter().map(|a| s.base_to_body(a)).collect();
                let rotations: Vec<_> = truth.iter().map(|a| s.body_to_base(a)).collect();
                let qs: Vec<_> = truth.iter().map(|a| s.quaternion(a)).collect();
                check(
                    s,
                    "[R]",
                    pass,
                    &truth,
                    &s.angles_from_base_to_body_series(&rs, start),
                );
                check(
                    s,
                    "[R]ᵀ",
                    pass,
                    &truth,
                    &s.angles_from_body_to_base_series(&rotations, start),
                );
                check(
                    s,
                    "q",
                    pass,
                    &truth,
                    &s.angles_from_quaternion_series(&qs, start),
                );
            }
        }
    }
}

/// At gimbal lock every split of the determined combination gives the
/// rotation, and `_near` takes the split nearest the previous angles.
#[test]
fn at_lock_the_split_is_the_one_nearest_the_previous_angles() {
    for s in Sequence::ALL {
        let lock = if symmetric(s) { 0.0 } else { FRAC_PI_2 };
        let truth = Vector3::new(0.7, lock, -0.4);
        let r = s.base_to_body(&truth);
        for previous in [
            Vector3::new(0.75, lock, -0.45),
            Vector3::new(0.65, lock + 1e-3, -0.3),
            Vector3::new(0.7 + 2.0 * PI, lock, -0.4 - 4.0 * PI),
        ] {
            let near = s.angles_from_base_to_body_near(&r, &previous);
            assert!(
                rotation_error(s, &near, &truth) < 1e-14,
                "{s} {previous:?}: {near:?}"
            );
            // Nothing on the same family of triples is nearer: moving the
            // split either way, or θ2, only moves away from `previous`.
            let d = (near - previous).norm();
            for t in [-1e-3, 1e-3] {
                for sigma in [-1.0, 1.0] {
                    let other = near + Vector3::new(t, 0.0, -sigma * t);
                    if rotation_error(s, &other, &truth) < 1e-12 {
                        assert!((other - previous).norm() >= d - 1e-15, "{s} {previous:?}");
                    }
                }
            }
        }
    }
}

/// Away from lock the `_near` forms pick the other θ2 branch and whole turns
/// when they are nearer, and agree with each other.
#[test]
fn near_picks_branch_and_turns() {
    for s in Sequence::ALL {
        let middle = if symmetric(s) { -0.8 } else { 2.3 };
        let truth = Vector3::new(PI + 0.2, middle, -3.0 * PI + 0.1);
        let previous = truth + Vector3::new(0.01, -0.02, 0.015);
        let r = s.base_to_body(&truth);
        let q = s.quaternion(&truth);
        for near in [
            s.angles_from_base_to_body_near(&r, &previous),
            s.angles_from_body_to_base_near(&s.body_to_base(&truth), &previous),
            s.angles_from_quaternion_near(&q, &previous),
        ] {
            assert!((near - truth).norm() < 1e-12, "{s}: {near:?}");
        }
    }
}

/// At lock, for previous angles anywhere (several turns away), the result
/// is the nearest point of the whole family of triples: the lines
/// θ1 + σθ3 = c + 2πk (σ found here numerically, from which split keeps the
/// rotation), every k, against a brute-force search over k.
#[test]
fn at_lock_the_nearest_of_every_turn_is_found() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for s in Sequence::ALL {
        let lock = if symmetric(s) { 0.0 } else { FRAC_PI_2 };
        let truth = Vector3::new(0.7, lock, -0.4);
        let r = s.base_to_body(&truth);
        let sigma = [-1.0, 1.0]
            .into_iter()
            .find(|sigma| {
                rotation_error(s, &(truth + Vector3::new(0.3, 0.0, -sigma * 0.3)), &truth) < 1e-12
            })
            .expect("one split direction keeps the rotation");
        let c = truth[0] + sigma * truth[2];
        for _ in 0..200 {
            let previous = Vector3::new(rng.uniform(-12.0, 12.0), lock, rng.uniform(-12.0, 12.0));
            let near = s.angles_from_base_to_body_near(&r, &previous);
            assert!(
                rotation_error(s, &near, &truth) < 1e-12,
                "{s} {previous:?}: {near:?}"
            );
            let best = (-8..=8)
                .map(|k| {
                    (previous[0] + sigma * previous[2] - c - 2.0 * PI * k as f64).abs()
                        / 2f64.sqrt()
                })
                .fold(f64::INFINITY, f64::min);
            let got = (near - previous).norm();
            assert!(
                (got - best).abs() < 1e-9,
                "{s} {previous:?}: {got} against {best}"
            );
        }
    }
}

/// Just above lock (F = 1e-14, where the matrix still determines θ1 and θ3
/// but only to about ε/F = 0.02 rad), the split moves from the plain
/// extraction toward the previous angles by at most 16ε/F (a rotation of
/// 16ε), as far as that reaches: the projection of the previous angles onto
/// that segment of the split direction.
#[test]
fn just_above_lock_the_split_moves_within_its_tolerance() {
    for s in Sequence::ALL {
        let lock = if symmetric(s) { 0.0 } else { FRAC_PI_2 };
        let side = if symmetric(s) { 1.0 } else { -1.0 };
        let truth = Vector3::new(0.7, lock + side * 1e-14, -0.4);
        let r = s.base_to_body(&truth);
        let plain = s.angles_from_base_to_body(&r);
        let f = factor(s, plain[1]);
        assert!(f > 4.0 * f64::EPSILON && f < 1e-13, "{s}: F = {f:e}");
        let limit = 16.0 * f64::EPSILON / f;
        let sigma = [-1.0, 1.0]
            .into_iter()
            .find(|sigma| {
                rotation_error(s, &(truth + Vector3::new(0.01, 0.0, -sigma * 0.01)), &truth) < 1e-12
            })
            .expect("one split direction keeps the rotation to first order");
        let direction = Vector3::new(1.0, 0.0, -sigma);
        for offset in [0.05, -0.05, 0.5 * limit, -0.3 * limit] {
            let previous = plain + direction * offset;
            let near = s.angles_from_base_to_body_near(&r, &previous);
            let moved = offset.clamp(-limit, limit);
            let expected = plain + direction * moved;
            assert!(
                (near - expected).norm() < 1e-12,
                "{s} offset {offset}: {near:?}, expected {expected:?}"
            );
            assert!(rotation_error(s, &near, &plain) < 1e-14, "{s}");
        }
    }
}
