//! The Dormand–Prince 5(4) pair (Dormand & Prince 1980; Hairer, Nørsett &
//! Wanner, *Solving ODEs I*, II.5): seven stages, the fifth-order solution
//! propagated, the fourth-order one embedded for the error estimate, the last
//! stage reused as the next step's first (FSAL).
//!
//! A step is accepted when the error norm
//! `√(mean((e_i / (atol + rtol · max(|y_i|, |y_new_i|)))²))` is at most 1;
//! the next step is `h · clamp(0.9 · err^(−1/5), 0.2, 5)`. A stage at which
//! the right-hand side fails (the rate map is singular there) counts as a
//! rejected step of error 10⁵, so the step shrinks toward the point where
//! the path meets the singularity; the propagation then ends with an error
//! once the step falls below the floor.

use super::{PropagationError, Reason, Tolerance};
use crate::Singularity;
use nalgebra::{RealField, SVector};

const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];

const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];

/// The fifth-order weights minus the embedded fourth-order ones.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Integrates `y' = f(t, y)` from `(t0, y0)` to `t1` within `tolerance`,
/// calling `project` on every accepted state (the quaternion propagator
/// renormalises there).
pub(super) fn integrate<T, const N: usize>(
    mut f: impl FnMut(T, &SVector<T, N>) -> Result<SVector<T, N>, Singularity>,
    project: impl Fn(SVector<T, N>) -> SVector<T, N>,
    y0: SVector<T, N>,
    t0: T,
    t1: T,
    tolerance: &Tolerance<T>,
) -> Result<SVector<T, N>, PropagationError<T>>
where
    T: RealField + Copy,
{
    let c = |x: f64| nalgebra::convert::<f64, T>(x);
    let span = t1 - t0;
    if span == T::zero() {
        return Ok(y0);
    }
    let direction = if span < T::zero() {
        -T::one()
    } else {
        T::one()
    };
    let fail = |t: T, reason: Reason<T>| Err(PropagationError::new(t, reason));
    let (mut t, mut y) = (t0, y0);
    let mut k0 = match f(t, &y) {
        Ok(k) => k,
        Err(s) => return fail(t, Reason::Singular(s)),
    };
    let mut h = span.abs().min(tolerance.initial_step) * direction;
    let mut last_singularity: Option<Singularity> = None;
    for _ in 0..tolerance.max_steps {
        if (t1 - t) * direction <= T::zero() {
            return Ok(y);
        }
        if (t + h - t1) * direction > T::zero() {
            h = t1 - t;
        }
        let mut k = [k0; 7];
        let mut singular = None;
        for s in 1..7 {
            let mut stage = y;
            for (j, kj) in k.iter().enumerate().take(s) {
                stage += kj * (h * c(A[s][j]));
            }
            match f(t + h * c(C[s]), &stage) {
                Ok(ks) => k[s] = ks,
                Err(e) => {
                    singular = Some(e);
                    break;
                }
            }
        }
        let (error, y_new) = if let Some(e) = singular {
            last_singularity = Some(e);
            (c(1e5), y)
        } else {
            let mut y_new = y;
            for (kj, a) in k.iter().zip(A[6]) {
                y_new += kj * (h * c(a));
            }
            let mut sum = T::zero();
            for i in 0..N {
                let mut e = T::zero();
                for (kj, w) in k.iter().zip(E) {
                    e += kj[i] * c(w);
                }
                let scale =
                    tolerance.absolute + tolerance.relative * y[i].abs().max(y_new[i].abs());
                let r = e * h / scale;
                sum += r * r;
            }
            ((sum / c(N as f64)).sqrt(), y_new)
        };
        if !error.is_finite() {
            return fail(t, Reason::NotFinite);
        }
        let factor = if error == T::zero() {
            c(5.0)
        } else {
            (c(0.9) * error.powf(c(-0.2))).max(c(0.2)).min(c(5.0))
        };
        if error <= T::one() {
            t += h;
            y = project(y_new);
            k0 = match f(t, &y) {
                Ok(k) => k,
                Err(s) => return fail(t, Reason::Singular(s)),
            };
            last_singularity = None;
        }
        h *= factor;
        if h.abs() < tolerance.min_step && (t1 - t) * direction > tolerance.min_step {
            let reason = match last_singularity {
                Some(s) => Reason::Singular(s),
                None => Reason::StepTooSmall { step: h.abs() },
            };
            return fail(t, reason);
        }
    }
    if (t1 - t) * direction <= T::zero() {
        Ok(y)
    } else {
        fail(t, Reason::TooManySteps)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector1;

    fn tolerance(tol: f64) -> Tolerance<f64> {
        Tolerance::new(tol, tol)
    }

    #[test]
    fn the_tableau_is_consistent() {
        for (s, row) in A.iter().enumerate() {
            let sum: f64 = row.iter().sum();
            assert!((sum - C[s]).abs() < 1e-15, "row {s}");
        }
        // Both weight sets sum to one, so their difference to zero.
        assert!(E.iter().sum::<f64>().abs() < 1e-16);
    }

    #[test]
    fn exponential_growth_to_the_tolerance() {
        let y = integrate(
            |_t, y: &Vector1<f64>| Ok(*y),
            |y| y,
            Vector1::new(1.0),
            0.0,
            3.0,
            &tolerance(1e-12),
        )
        .unwrap();
        assert!((y[0] - 3f64.exp()).abs() < 1e-10 * 3f64.exp(), "{}", y[0]);
        let back = integrate(
            |_t, y: &Vector1<f64>| Ok(*y),
            |y| y,
            y,
            3.0,
            0.0,
            &tolerance(1e-12),
        )
        .unwrap();
        assert!((back[0] - 1.0).abs() < 1e-10);
    }

    #[test]
    fn blow_up_ends_with_the_time() {
        // y' = y², y(0) = 1: y = 1/(1 − t) blows up at t = 1.
        let err = integrate(
            |_t, y: &Vector1<f64>| Ok(y * y[0]),
            |y| y,
            Vector1::new(1.0),
            0.0,
            2.0,
            &tolerance(1e-10),
        )
        .unwrap_err();
        assert!((err.time() - 1.0).abs() < 1e-3, "{err}");
    }
}
