//! f32 accuracy of every quantity of every sequence, in units in the last
//! place (ULP), against an f64 evaluation of the same f32 inputs, so the only
//! error measured is the f32 arithmetic.
//!
//! The error of an output is normwise: the largest component error divided by
//! the f32 ULP of its scale, the larger of the output's largest component and
//! the natural magnitude of the inputs it is built from (1 for the matrices,
//! |θ̇| for ω, |ω| for the rates, |θ̈| + |θ̇|² for ω̇). Component-wise ULPs are
//! unbounded where terms cancel to near zero, and so is a measure relative to
//! the output alone when all components cancel. Rate maps are measured
//! where |singular factor| ≥ 0.1, since their conditioning grows as its
//! inverse. `KINEMATICS_PRECISION_POINTS` sets the number of points per
//! sequence (2000 by default; TESTING.md records a 100 000-point run), and
//! `--nocapture` prints the table of worst cases.

use kinematics::nalgebra::{Matrix3, Vector3};
use kinematics::{Sequence, singularity_threshold};

fn ulp(x: f32) -> f64 {
    let x = x.abs();
    f64::from(f32::from_bits(x.to_bits() + 1) - x)
}

/// Normwise error of `got` in ULPs of the larger of the largest exact
/// component and `natural`.
fn ulps(got: &[f32], exact: &[f64], natural: f64) -> f64 {
    let scale = exact.iter().fold(natural, |m, e| m.max(e.abs()));
    let worst = got
        .iter()
        .zip(exact)
        .fold(0.0f64, |m, (g, e)| m.max((f64::from(*g) - e).abs()));
    worst / ulp(scale as f32)
}

fn m32(m: Matrix3<f32>) -> Vec<f32> {
    m.iter().copied().collect()
}
fn m64(m: Matrix3<f64>) -> Vec<f64> {
    m.iter().copied().collect()
}
fn v32(v: Vector3<f32>) -> Vec<f32> {
    v.iter().copied().collect()
}
fn v64(v: Vector3<f64>) -> Vec<f64> {
    v.iter().copied().collect()
}

struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0
    }
    fn vec(&mut self, scale: f32) -> Vector3<f32> {
        Vector3::new(
            self.unit() * scale,
            self.unit() * scale,
            self.unit() * scale,
        )
    }
}

const NAMES: [&str; 15] = [
    "base_to_body",
    "body_to_base",
    "omega_map_body",
    "omega_map_base",
    "omega_body",
    "omega_base",
    "rates_from_omega_body",
    "rates_from_omega_base",
    "omega_dot_body",
    "omega_dot_base",
    "quaternion",
    "body_to_base_dot",
    "body_to_base_partials",
    "accels_from_omega_dot_body",
    "accels_from_omega_dot_base",
];

/// The worst normwise ULP error of each quantity, over all sequences.
fn measure(points: usize) -> [f64; 15] {
    let mut worst = [0.0f64; 15];
    let mut rng = Rng(0x853c_49e6_748f_ea9b);
    for s in Sequence::ALL {
        for _ in 0..points {
            let (a, d, dd, w) = (
                rng.vec(std::f32::consts::PI),
                rng.vec(2.0),
                rng.vec(2.0),
                rng.vec(2.0),
            );
            let (a6, d6, dd6, w6) = (
                a.cast::<f64>(),
                d.cast::<f64>(),
                dd.cast::<f64>(),
                w.cast::<f64>(),
            );
            let factor = if s.singular_factor().is_sine() {
                a6[1].sin()
            } else {
                a6[1].cos()
            };
            let (rate, accel) = (d6.amax(), dd6.amax() + d6.amax().powi(2));
            let mut errors = vec![
                ulps(&m32(s.base_to_body(&a)), &m64(s.base_to_body(&a6)), 1.0),
                ulps(
                    &m32(*s.body_to_base(&a).matrix()),
                    &m64(*s.body_to_base(&a6).matrix()),
                    1.0,
                ),
                ulps(&m32(s.omega_map_body(&a)), &m64(s.omega_map_body(&a6)), 1.0),
                ulps(&m32(s.omega_map_base(&a)), &m64(s.omega_map_base(&a6)), 1.0),
                ulps(
                    &v32(s.omega_body(&a, &d)),
                    &v64(s.omega_body(&a6, &d6)),
                    rate,
                ),
                ulps(
                    &v32(s.omega_base(&a, &d)),
                    &v64(s.omega_base(&a6, &d6)),
                    rate,
                ),
            ];
            if factor.abs() >= 0.1 {
                errors.push(ulps(
                    &v32(s.rates_from_omega_body(&a, &w).unwrap()),
                    &v64(s.rates_from_omega_body(&a6, &w6).unwrap()),
                    w6.amax(),
                ));
                errors.push(ulps(
                    &v32(s.rates_from_omega_base(&a, &w).unwrap()),
                    &v64(s.rates_from_omega_base(&a6, &w6).unwrap()),
                    w6.amax(),
                ));
            } else {
                errors.extend([0.0, 0.0]);
            }
            errors.push(ulps(
                &v32(s.omega_dot_body(&a, &d, &dd)),
                &v64(s.omega_dot_body(&a6, &d6, &dd6)),
                accel,
            ));
            errors.push(ulps(
                &v32(s.omega_dot_base(&a, &d, &dd)),
                &v64(s.omega_dot_base(&a6, &d6, &dd6)),
                accel,
            ));
            let q = |q: kinematics::nalgebra::UnitQuaternion<f32>| q.coords.as_slice().to_vec();
            let q6 = |q: kinematics::nalgebra::UnitQuaternion<f64>| q.coords.as_slice().to_vec();
            errors.push(ulps(&q(s.quaternion(&a)), &q6(s.quaternion(&a6)), 1.0));
            errors.push(ulps(
                &m32(s.body_to_base_dot(&a, &d)),
                &m64(s.body_to_base_dot(&a6, &d6)),
                rate,
            ));
            let (p, p6) = (s.body_to_base_partials(&a), s.body_to_base_partials(&a6));
            errors.push(
                (0..3)
                    .map(|k| ulps(&m32(p[k]), &m64(p6[k]), 1.0))
                    .fold(0.0, f64::max),
            );
            if factor.abs() >= 0.1 {
                let natural = w6.amax() + d6.amax().powi(2);
                errors.push(ulps(
                    &v32(s.accels_from_omega_dot_body(&a, &d, &w).unwrap()),
                    &v64(s.accels_from_omega_dot_body(&a6, &d6, &w6).unwrap()),
                    natural,
                ));
                errors.push(ulps(
                    &v32(s.accels_from_omega_dot_base(&a, &d, &w).unwrap()),
                    &v64(s.accels_from_omega_dot_base(&a6, &d6, &w6).unwrap()),
                    natural,
                ));
            } else {
                errors.extend([0.0, 0.0]);
            }
            for (w, e) in worst.iter_mut().zip(errors) {
                *w = w.max(e);
            }
        }
    }
    worst
}

#[test]
fn f32_is_accurate_to_a_few_ulps() {
    let points = std::env::var("KINEMATICS_PRECISION_POINTS")
        .ok()
        .and_then(|p| p.parse().ok())
        .unwrap_or(2000);
    let worst = measure(points);
    println!("worst normwise f32 error over 24 sequences x {points} points:");
    for (name, w) in NAMES.iter().zip(worst) {
        println!("  {name:<22} {w:6.2} ulp");
    }
    // The documented bounds (TESTING.md): about 1.5x the worst case of a
    // 100 000-point run (1.4, 0.7, 2.3, 8.9, 3.7; supplementary 1.5, 4.3, 1.3 and
    // 14.6 ulp).
    let bounds = [
        2.0, 2.0, 1.0, 1.0, 4.0, 4.0, 12.0, 12.0, 6.0, 6.0, 2.5, 6.5, 2.0, 22.0, 22.0,
    ];
    for ((name, w), bound) in NAMES.iter().zip(worst).zip(bounds) {
        assert!(w <= bound, "{name}: {w} ulp exceeds {bound}");
        assert!(
            w > 0.0,
            "{name}: no error at all is implausible for f32 over {points} points"
        );
    }
}

#[test]
fn f32_rates_near_the_singularity_are_ok_and_accurate() {
    // 1e-3 rad from gimbal lock the singular factor is about 1e-3, above the
    // f32 threshold √ε ≈ 3.5e-4: the rates are returned, accurate to ε/1e-3.
    assert!(1e-3 > singularity_threshold::<f32>());
    let w = Vector3::new(0.3f32, -0.2, 0.5);
    for s in Sequence::ALL {
        let middle = if s.singular_factor().is_sine() {
            1e-3f32
        } else {
            std::f32::consts::FRAC_PI_2 - 1e-3
        };
        let a = Vector3::new(0.4f32, middle, -0.9);
        let r32 = s
            .rates_from_omega_body(&a, &w)
            .unwrap_or_else(|e| panic!("{s}: {e}"));
        let r64 = s
            .rates_from_omega_body(&a.cast::<f64>(), &w.cast::<f64>())
            .unwrap();
        let relative = (r32.cast::<f64>() - r64).amax() / r64.amax();
        assert!(relative < 1e-3, "{s}: relative error {relative}");
        // Well below the threshold it is an error, in f32 as in f64.
        let locked = if s.singular_factor().is_sine() {
            1e-5f32
        } else {
            std::f32::consts::FRAC_PI_2 - 1e-5
        };
        assert!(
            s.rates_from_omega_body(&Vector3::new(0.4, locked, -0.9), &w)
                .is_err(),
            "{s}"
        );
    }
}
