//! Angles straight from a quaternion, without forming the matrix: the
//! half-angle sums and differences of Bernardes & Viollet (2022), derived
//! here for this crate's conventions and shared by all 24 sequences (the
//! generated methods pass their axes and frame).
//!
//! Write the body-to-base quaternion as `q = q_i(α) q_j(β) q_k(γ)`: for body
//! A-B-C `(i, j, k) = (A, B, C)` and `(α, γ) = (θ1, θ3)`; for space A-B-C
//! `(i, j, k) = (C, B, A)` and `(α, γ) = (θ3, θ1)`. With half angles
//! `a, b, g` and ε the sign of the permutation:
//!
//! - symmetric (`k = i`, `l` the third axis, ε of `(i, j, l)`):
//!   `(w, q_i) = cos b (cos, sin)((α+γ)/2)` and
//!   `(q_j, ε q_l) = sin b (cos, sin)((α−γ)/2)`;
//! - asymmetric (ε of `(i, j, k)`):
//!   `(w + q_j, q_i + ε q_k) = (cos b + sin b)(cos, sin)((α+εγ)/2)` and
//!   `(w − q_j, ε q_k − q_i) = (cos b − sin b)(cos, sin)((εγ−α)/2)`.
//!
//! Each pair gives a half-angle combination by `atan2` and its magnitude;
//! the magnitudes give β. At gimbal lock one magnitude vanishes, only one
//! combination is defined, and θ3 = 0 puts all of it into θ1.

use crate::batch::Lanes;
use crate::{Frame, gimbal_lock_threshold};
use kinematics_spec::Spec;
use nalgebra::{RealField, SimdComplexField, SimdPartialOrd, SimdValue, UnitQuaternion, Vector3};

/// `atan2(y, x)` in (−π, π]. atan2 returns −π, the same direction as π,
/// for `y = −0` and for a negative `y` too small to move the result off −π
/// (sin(−π) = −1.2e-16 against `x < 0`); this returns π there.
#[doc(hidden)]
pub fn atan2_half_open<T: RealField + Copy>(y: T, x: T) -> T {
    let a = y.atan2(x);
    if a <= -T::pi() { T::pi() } else { a }
}

#[doc(hidden)]
/// `atan2(y, x)` of each lane in (−π, π]: `Lanes::lanes_atan2` with −π turned
/// into π, as [`atan2_half_open`] does for one scalar: the generated
/// extraction's lanes form.
#[inline]
pub fn lanes_atan2_half_open<T: Lanes>(y: T::Simd, x: T::Simd) -> T::Simd {
    let a = T::lanes_atan2(y, x);
    let pi = T::Simd::splat(T::pi());
    a.select(a.simd_gt(-pi), pi)
}

/// `x` moved into (−π, π] by a multiple of 2π, for `x` in (−3π, 3π]: exact
/// (Sterbenz) for `x` within 2π of the range, so it never lands on −π.
fn wrap<T: RealField + Copy>(x: T) -> T {
    let (pi, two_pi) = (T::pi(), T::two_pi());
    if x > pi {
        x - two_pi
    } else if x <= -pi {
        x + two_pi
    } else {
        x
    }
}

/// The angles of sequence `spec` whose body-to-base rotation is `q`.
///
/// A space sequence is read as its mirror (the body sequence of the axes
/// reversed), whose symmetry and parity the formulas take from the spec.
#[doc(hidden)]
pub fn angles_from_quaternion<T: RealField + Copy>(
    spec: Spec,
    q: &UnitQuaternion<T>,
) -> Vector3<T> {
    let frame = spec.frame();
    let order = match frame {
        Frame::Body => spec,
        Frame::Space => spec.mirror(),
    };
    let [i, j, k] = order.axes().map(usize::from);
    // q and −q are one rotation: read the one with w > 0 (or, for w = ±0,
    // whose first non-zero component is positive), so both give the same
    // angles to the bit.
    let raw = q.quaternion().coords;
    let leading = [raw[3], raw[0], raw[1], raw[2]]
        .into_iter()
        .find(|c| *c != T::zero())
        .unwrap_or(T::one());
    let coords = if leading < T::zero() { -raw } else { raw };
    let w = coords[3];
    let comp = |axis: usize| coords[axis - 1];
    let two = T::one() + T::one();
    let eps = if order.parity() > 0 {
        T::one()
    } else {
        -T::one()
    };
    // (first pair, second pair, whether β is measured from the first pair)
    let (sum, diff, symmetric, eps) = if order.is_symmetric() {
        let l = 6 - i - j;
        ((w, comp(i)), (comp(j), eps * comp(l)), true, eps)
    } else {
        (
            (w + comp(j), comp(i) + eps * comp(k)),
            (w - comp(j), eps * comp(k) - comp(i)),
            false,
            eps,
        )
    };
    let zero = T::zero();
    let (m_sum, m_diff) = (sum.0.hypot(sum.1), diff.0.hypot(diff.1));
    let h_sum = atan2_half_open(sum.1, sum.0);
    let h_diff = atan2_half_open(diff.1, diff.0);
    let beta = if symmetric {
        two * m_diff.atan2(m_sum)
    } else {
        T::frac_pi_2() - two * m_diff.atan2(m_sum)
    };
    // F = sin β (symmetric) or cos β (asymmetric), from the two magnitudes.
    let f = two * m_sum * m_diff / (m_sum * m_sum + m_diff * m_diff);
    let (alpha, gamma) = if f > gimbal_lock_threshold::<T>() {
        if symmetric {
            (h_sum + h_diff, h_sum - h_diff)
        } else {
            (h_sum - h_diff, eps * (h_sum + h_diff))
        }
    } else {
        // Only the combination with the larger magnitude is defined; θ3 = 0.
        let sum_known = m_sum >= m_diff;
        match (frame, symmetric, sum_known) {
            (Frame::Body, _, true) => (two * h_sum, zero),
            (Frame::Body, true, false) => (two * h_diff, zero),
            (Frame::Body, false, false) => (-two * h_diff, zero),
            (Frame::Space, true, true) => (zero, two * h_sum),
            (Frame::Space, true, false) => (zero, -two * h_diff),
            (Frame::Space, false, true) => (zero, two * eps * h_sum),
            (Frame::Space, false, false) => (zero, two * eps * h_diff),
        }
    };
    let (theta1, theta3) = match frame {
        Frame::Body => (alpha, gamma),
        Frame::Space => (gamma, alpha),
    };
    Vector3::new(wrap(theta1), beta, wrap(theta3))
}

/// [`angles_from_quaternion`] on SIMD lanes: `q` is the components
/// `(x, y, z, w)` of [`Lanes::LANES`] body-to-base quaternions, each lane
/// read by the same formulas, the sign, gimbal-lock and wrapping branches
/// chosen lane by lane. Within a few ULPs of the scalar function (`wide`'s
/// `atan2` and a square root for the magnitudes, where the scalar function
/// calls libm's `atan2` and `hypot`), with the same ranges.
#[doc(hidden)]
pub fn lanes_angles_from_quaternion<T: Lanes>(
    spec: Spec,
    q: &nalgebra::Vector4<T::Simd>,
) -> Vector3<T::Simd> {
    let splat = <T::Simd as SimdValue>::splat;
    let (zero, two) = (splat(T::zero()), splat(T::one() + T::one()));
    let frame = spec.frame();
    let order = match frame {
        Frame::Body => spec,
        Frame::Space => spec.mirror(),
    };
    let [i, j, k] = order.axes().map(usize::from);
    // The sign of the first non-zero of (w, x, y, z), as the scalar form.
    let (x, y, z, w) = (q[0], q[1], q[2], q[3]);
    let leading = w.select(
        w.simd_ne(zero),
        x.select(x.simd_ne(zero), y.select(y.simd_ne(zero), z)),
    );
    let negative = leading.simd_lt(zero);
    let coords = q.map(|c| (-c).select(negative, c));
    let w = coords[3];
    let comp = |axis: usize| coords[axis - 1];
    let eps = splat(if order.parity() > 0 {
        T::one()
    } else {
        -T::one()
    });
    let symmetric = order.is_symmetric();
    let (sum, diff) = if symmetric {
        let l = 6 - i - j;
        ((w, comp(i)), (comp(j), eps * comp(l)))
    } else {
        (
            (w + comp(j), comp(i) + eps * comp(k)),
            (w - comp(j), eps * comp(k) - comp(i)),
        )
    };
    let magnitude = |(a, b): (T::Simd, T::Simd)| (a * a + b * b).simd_sqrt();
    let (m_sum, m_diff) = (magnitude(sum), magnitude(diff));
    let h_sum = lanes_atan2_half_open::<T>(sum.1, sum.0);
    let h_diff = lanes_atan2_half_open::<T>(diff.1, diff.0);
    let half_beta = two * T::lanes_atan2(m_diff, m_sum);
    let beta = if symmetric {
        half_beta
    } else {
        splat(T::frac_pi_2()) - half_beta
    };
    let f = two * m_sum * m_diff / (m_sum * m_sum + m_diff * m_diff);
    let free = f.simd_gt(splat(gimbal_lock_threshold::<T>()));
    let (alpha, gamma) = if symmetric {
        (h_sum + h_diff, h_sum - h_diff)
    } else {
        (h_sum - h_diff, eps * (h_sum + h_diff))
    };
    // At lock only the combination with the larger magnitude is defined.
    let sum_known = m_sum.simd_ge(m_diff);
    let (locked_alpha, locked_gamma) = match (frame, symmetric) {
        (Frame::Body, true) => ((two * h_sum).select(sum_known, two * h_diff), zero),
        (Frame::Body, false) => ((two * h_sum).select(sum_known, -two * h_diff), zero),
        (Frame::Space, true) => (zero, (two * h_sum).select(sum_known, -two * h_diff)),
        (Frame::Space, false) => (
            zero,
            (two * eps * h_sum).select(sum_known, two * eps * h_diff),
        ),
    };
    let alpha = alpha.select(free, locked_alpha);
    let gamma = gamma.select(free, locked_gamma);
    let (theta1, theta3) = match frame {
        Frame::Body => (alpha, gamma),
        Frame::Space => (gamma, alpha),
    };
    let (pi, two_pi) = (splat(T::pi()), splat(T::two_pi()));
    let wrap = |x: T::Simd| {
        let high = x - two_pi;
        let low = x + two_pi;
        high.select(x.simd_gt(pi), low.select(x.simd_le(-pi), x))
    };
    Vector3::new(wrap(theta1), beta, wrap(theta3))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_lands_in_the_half_open_range() {
        let pi = core::f64::consts::PI;
        assert_eq!(wrap(pi), pi);
        assert_eq!(wrap(-pi), pi);
        assert!((wrap(1.5 * pi) + 0.5 * pi).abs() < 1e-15);
        assert!((wrap(-1.5 * pi) - 0.5 * pi).abs() < 1e-15);
        assert_eq!(wrap(0.25), 0.25);
    }
}
