//! Continuous angle extraction: of all the angle triples that give one
//! rotation, the one nearest a previous triple, so that a series of
//! attitudes becomes a series of angles without jumps.
//!
//! The plain extraction returns one representative, wrapped into fixed
//! ranges and on one branch of θ2. The other triples of the same rotation
//! are
//!
//! - every 2π shift of each angle;
//! - the other θ2 branch, `(θ1 + π, π − θ2, θ3 + π)` for three different
//!   axes and `(θ1 + π, −θ2, θ3 + π)` when the first axis is the last;
//! - at gimbal lock (F = |cos θ2|, or |sin θ2|, zero) every split of the one
//!   determined combination `θ1 + σθ3` between θ1 and θ3: σ = ε sign(sin θ2)
//!   for a body sequence of three different axes (ε the sign of the axes'
//!   permutation: −1 for 3-2-1), −ε sign(sin θ2) for a space one, and
//!   sign(cos θ2) when the first axis is the last (the rotations about the
//!   first and the last axis add at θ2 = 0 and cancel at θ2 = π).
//!
//! "Nearest" is the Euclidean distance between angle triples, in radians.
//! Near lock, moving the split by `t` (θ1 + t, θ3 − σt) turns the rotation by
//! about F·|t|; the split is moved toward the previous triple as far as that
//! stays within [`SPLIT_TOLERANCE`] ε: by at most 3.6e-15/F rad in f64, so
//! not measurably where F exceeds about 1e-12, by up to a few radians (any
//! split) from F = 4ε ([`crate::gimbal_lock_threshold`], where plain
//! extraction sets θ3 = 0) down to lock. So the result rebuilds its rotation
//! to rounding, and where the rotation no longer separates θ1 from θ3 the
//! split follows the previous triple instead of jumping.

use crate::{Frame, Sequence};
use alloc::vec::Vec;
use nalgebra::{RealField, Vector3};

/// How far, in multiples of ε, the split near gimbal lock may turn the
/// rotation away from the matrix's own split: 16ε is 3.6e-15 rad in f64.
pub const SPLIT_TOLERANCE: f64 = 16.0;

/// `x` shifted by the multiple of 2π that brings it nearest `target`.
fn nearest_turn<T: RealField + Copy>(x: T, target: T) -> T {
    let two_pi = T::two_pi();
    x + two_pi * ((target - x) / two_pi).round()
}

fn squared_distance<T: RealField + Copy>(a: &Vector3<T>, b: &Vector3<T>) -> T {
    (a - b).norm_squared()
}

/// σ of the combination θ1 + σθ3 that a rotation at (or near) gimbal lock
/// determines, for a triple on the branch of `theta2`.
fn lock_sign<T: RealField + Copy>(sequence: Sequence, theta2: T) -> T {
    let sign = |x: T| if x < T::zero() { -T::one() } else { T::one() };
    let spec = sequence.spec();
    if spec.is_symmetric() {
        return sign(theta2.cos());
    }
    // The sign of the permutation (a, b, c) of (1, 2, 3).
    let epsilon = if spec.parity() > 0 {
        T::one()
    } else {
        -T::one()
    };
    match spec.frame() {
        Frame::Body => epsilon * sign(theta2.sin()),
        Frame::Space => -epsilon * sign(theta2.sin()),
    }
}

/// The triple nearest `previous` among those that give the rotation whose
/// plain extraction is `primary` (see the module docs).
pub(crate) fn nearest<T: RealField + Copy>(
    sequence: Sequence,
    primary: &Vector3<T>,
    previous: &Vector3<T>,
) -> Vector3<T> {
    let pi = T::pi();
    let symmetric = sequence.spec().is_symmetric();
    let other_middle = if symmetric {
        -primary[1]
    } else {
        pi - primary[1]
    };
    let branches = [
        *primary,
        Vector3::new(primary[0] + pi, other_middle, primary[2] + pi),
    ];
    let epsilon = T::default_epsilon();
    let mut best: Option<(Vector3<T>, T)> = None;
    for branch in branches {
        let theta2 = nearest_turn(branch[1], previous[1]);
        let factor = if symmetric {
            theta2.sin().abs()
        } else {
            theta2.cos().abs()
        };
        // How far the split may move: while F·|t| stays within the
        // tolerance (infinite at F = 0).
        let limit = nalgebra::convert::<f64, T>(SPLIT_TOLERANCE) * epsilon / factor;
        let sigma = lock_sign(sequence, theta2);
        let theta1 = nearest_turn(branch[0], previous[0]);
        let theta3 = nearest_turn(branch[2], previous[2]);
        // θ3 one turn either way can bring the nearest line θ1 + σθ3 = const
        // closer when the split moves.
        for turn in [-T::one(), T::zero(), T::one()] {
            let theta3 = theta3 + turn * T::two_pi();
            let free =
                ((previous[0] - theta1) - sigma * (previous[2] - theta3)) / (T::one() + T::one());
            let t = free.max(-limit).min(limit);
            let candidate = Vector3::new(
                nearest_turn(theta1 + t, previous[0]),
                theta2,
                nearest_turn(theta3 - sigma * t, previous[2]),
            );
            let d = squared_distance(&candidate, previous);
            if d.is_finite() && best.is_none_or(|(_, b)| d < b) {
                best = Some((candidate, d));
            }
        }
    }
    // A distance that is not finite (NaN or infinite input) never wins, and
    // leaves the plain extraction.
    best.map_or(*primary, |(b, _)| b)
}

/// The angles of a series of rotations, each nearest the one before: the
/// first nearest `start`, or, without one, the first's plain extraction.
pub(crate) fn series<R, T: RealField + Copy>(
    sequence: Sequence,
    rotations: &[R],
    start: Option<&Vector3<T>>,
    extract: impl Fn(&R) -> Vector3<T>,
) -> Vec<Vector3<T>> {
    let mut out = Vec::with_capacity(rotations.len());
    let mut previous = start.copied();
    for r in rotations {
        let primary = extract(r);
        let angles = match &previous {
            Some(p) => nearest(sequence, &primary, p),
            None => primary,
        };
        out.push(angles);
        previous = Some(angles);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_turn_moves_by_whole_turns_toward_the_target() {
        let pi = core::f64::consts::PI;
        assert_eq!(nearest_turn(0.5, 0.4), 0.5);
        assert!((nearest_turn(pi - 0.1, -pi + 0.05) - (-pi - 0.1)).abs() < 1e-15);
        assert!((nearest_turn(0.1, 20.0) - (0.1 + 6.0 * pi)).abs() < 1e-14);
    }

    #[test]
    fn lock_signs_follow_the_axes_and_the_branch() {
        // Body 3-2-1 at θ2 = π/2: θ1 − θ3 is determined.
        assert_eq!(lock_sign(Sequence::Body321, 1.5), -1.0);
        assert_eq!(lock_sign(Sequence::Body321, -1.5), 1.0);
        assert_eq!(lock_sign(Sequence::Body123, 1.5), 1.0);
        assert_eq!(lock_sign(Sequence::Space321, 1.5), 1.0);
        assert_eq!(lock_sign(Sequence::Body313, 0.0), 1.0);
        assert_eq!(lock_sign(Sequence::Space313, 3.0), -1.0);
    }
}
