//! The documented ranges of angle extraction hold for every input, on every
//! route: θ1 and θ3 in (−π, π], θ2 in [−π/2, π/2] (three different axes) or
//! [0, π] (first axis = last), from `[R]`, from `[R]ᵀ`, from `q` and from
//! `−q`, for all 24 sequences in f64 and f32. The inputs are the boundary
//! cases: angles of exactly ±π, ±π/2, signed zeros and their neighbours, in
//! every combination, and matrices with entries just past ±1. Each output
//! also rebuilds its rotation (composed independently from nalgebra's
//! axis-angle rotations), and the four routes agree.

use kinematics::Sequence;
use kinematics::nalgebra::{Matrix3, RealField, Rotation3, UnitQuaternion, Vector3};
use kinematics_tests::composed_body_to_base;

fn symmetric(s: Sequence) -> bool {
    s.axes()[0] == s.axes()[2]
}

/// Whether `a` lies in the documented ranges, exactly.
fn in_range<T: RealField + Copy>(s: Sequence, a: &Vector3<T>) -> bool {
    let pi = T::pi();
    let outer = |x: T| x > -pi && x <= pi;
    let middle = if symmetric(s) {
        a[1] >= T::zero() && a[1] <= pi
    } else {
        a[1] >= -T::frac_pi_2() && a[1] <= T::frac_pi_2()
    };
    outer(a[0]) && middle && outer(a[2])
}

/// The boundary values of one angle in precision `T`: ±π, ±π/2, ±0 and the
/// representable neighbours of ±π and ±π/2.
fn boundary<T: RealField + Copy>(next: impl Fn(T, bool) -> T) -> Vec<T> {
    let (pi, half) = (T::pi(), T::frac_pi_2());
    let mut v = vec![-pi, -half, -T::zero(), T::zero(), half, pi];
    for x in [pi, half] {
        for sign in [T::one(), -T::one()] {
            v.push(next(x * sign, true));
            v.push(next(x * sign, false));
        }
    }
    v
}

fn up_down_f64(x: f64, up: bool) -> f64 {
    if up { x.next_up() } else { x.next_down() }
}

fn up_down_f32(x: f32, up: bool) -> f32 {
    if up { x.next_up() } else { x.next_down() }
}

/// Every extraction route's angles for one rotation, by name.
fn routes<T: RealField + Copy>(
    s: Sequence,
    angles: &Vector3<T>,
) -> [(&'static str, Vector3<T>); 4] {
    let r = s.base_to_body(angles);
    let q = s.quaternion(angles);
    let minus = UnitQuaternion::new_unchecked(-q.into_inner());
    [
        ("[R]", s.angles_from_base_to_body(&r)),
        ("[R]ᵀ", s.angles_from_body_to_base(&s.body_to_base(angles))),
        ("q", s.angles_from_quaternion(&q)),
        ("−q", s.angles_from_quaternion(&minus)),
    ]
}

/// How far the rotation of `a` is from that of `b`, entrywise.
fn distance<T: RealField + Copy>(s: Sequence, a: &Vector3<T>, b: &Vector3<T>) -> T {
    let d: Matrix3<T> = composed_body_to_base(s, a).matrix() - composed_body_to_base(s, b).matrix();
    d.iter().fold(T::zero(), |m, x| m.max(x.abs()))
}

fn check_boundaries<T: RealField + Copy>(values: &[T], tolerance: T) -> usize {
    let mut checked = 0;
    for s in Sequence::ALL {
        for &t1 in values {
            for &t2 in values {
                for &t3 in values {
                    let angles = Vector3::new(t1, t2, t3);
                    let outs = routes(s, &angles);
                    for (route, a) in &outs {
                        assert!(in_range(s, a), "{s} {angles:?} via {route}: {a:?}");
                        let d = distance(s, a, &angles);
                        assert!(
                            d <= tolerance,
                            "{s} {angles:?} via {route}: {a:?} off by {d:?}"
                        );
                        checked += 1;
                    }
                    // q and −q are the same rotation and give the same angles, to the bit.
                    assert_eq!(outs[2].1, outs[3].1, "{s} {angles:?}: q and −q differ");
                }
            }
        }
    }
    checked
}

#[test]
fn boundary_angles_come_back_in_range_f64() {
    let values = boundary::<f64>(up_down_f64);
    let checked = check_boundaries(&values, 4e-15);
    assert_eq!(checked, 24 * values.len().pow(3) * 4);
}

#[test]
fn boundary_angles_come_back_in_range_f32() {
    let values = boundary::<f32>(up_down_f32);
    check_boundaries(&values, 2e-6);
}

/// The cases of the report that found the bug: a tiny negative sine such as
/// sin(−π) = −1.2e-16 made atan2 round to −π.
#[test]
fn minus_pi_is_returned_as_pi() {
    use std::f64::consts::PI;
    for (s, angles) in [
        (Sequence::Body321, Vector3::new(-PI, 0.2, 0.1)),
        (Sequence::Body321, Vector3::new(0.3, 0.2, -PI)),
        (Sequence::Body313, Vector3::new(-PI, 1.2, 0.1)),
    ] {
        for (route, a) in routes(s, &angles) {
            assert!(in_range(s, &a), "{s} via {route}: {a:?}");
            let expected = angles.map(|x| if x == -PI { PI } else { x });
            assert!((a - expected).norm() < 1e-14, "{s} via {route}: {a:?}");
        }
    }
}

/// Matrices whose entries are rotations' entries pushed just past ±1 (by one
/// or two ULPs, as rounding does), at and away from gimbal lock.
#[test]
fn entries_just_past_one_stay_in_range() {
    let values = boundary::<f64>(up_down_f64);
    for s in Sequence::ALL {
        for &t1 in &values {
            for &t2 in &values {
                let r = s.base_to_body(&Vector3::new(t1, t2, 0.3));
                for scale in [
                    1.0 + f64::EPSILON,
                    1.0 + 2.0 * f64::EPSILON,
                    1.0 - f64::EPSILON,
                ] {
                    let pushed = r.map(|x| if x.abs() > 0.999 { x * scale } else { x });
                    let a = s.angles_from_base_to_body(&pushed);
                    assert!(in_range(s, &a), "{s} {pushed:?}: {a:?}");
                    let transposed = Rotation3::from_matrix_unchecked(pushed.transpose());
                    assert!(in_range(s, &s.angles_from_body_to_base(&transposed)), "{s}");
                }
            }
        }
    }
}
