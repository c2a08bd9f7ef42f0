//! The generated kernels against their floor (the `sin_cos` calls they need)
//! and against nalgebra and glam, in one run, on 65 536 random inputs (a
//! smaller table lets the branch predictor learn glibc's range reduction)
//! and on a smooth trajectory. The matrix is also built by the half-angle
//! route (the closed-form quaternion, then nalgebra's quaternion-to-matrix). `python3 kinematics/benches/ratios.py` prints
//! the ratios from criterion's results.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use glam::{DMat3, EulerRot};
use kinematics::Sequence;
use kinematics::nalgebra::{Rotation3, Vector3};
use std::f64::consts::PI;
use std::hint::black_box;

const TABLE: usize = 1 << 16;

struct Inputs {
    angles: Vec<Vector3<f64>>,
    vectors: Vec<Vector3<f64>>,
}

fn inputs(smooth: bool) -> Inputs {
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let angles = (0..TABLE)
        .map(|i| {
            if smooth {
                let t = i as f64 * 1e-3;
                Vector3::new(
                    0.3 * t.sin() + 0.1,
                    0.5 * (0.7 * t).cos(),
                    1.3 * (0.2 * t).sin(),
                )
            } else {
                Vector3::new(next() * PI, next() * 1.4, next() * PI)
            }
        })
        .collect();
    let vectors = (0..TABLE)
        .map(|_| Vector3::new(next(), next(), next()))
        .collect();
    Inputs { angles, vectors }
}

/// Runs `f` over the table, one entry per iteration.
fn over<T>(b: &mut criterion::Bencher, n: usize, mut f: impl FnMut(usize) -> T) {
    let mut i = 0;
    b.iter(|| {
        i = (i + 1) & (n - 1);
        black_box(f(black_box(i)))
    });
}

fn sin_cos(a: f64) -> (f64, f64) {
    a.sin_cos()
}

fn matrices(c: &mut Criterion) {
    for (label, smooth) in [("random", false), ("smooth", true)] {
        let x = inputs(smooth);
        let mut g = c.benchmark_group(format!("matrix/{label}"));
        for s in [Sequence::Body321, Sequence::Body313, Sequence::Space123] {
            let name = s.name().replace(' ', "_");
            g.bench_function(BenchmarkId::new("generated", &name), |b| {
                over(b, TABLE, |i| s.body_to_base(&x.angles[i]))
            });
            g.bench_function(BenchmarkId::new("floor", &name), |b| {
                over(b, TABLE, |i| {
                    let a = &x.angles[i];
                    (sin_cos(a[0]), sin_cos(a[1]), sin_cos(a[2]))
                })
            });
            g.bench_function(BenchmarkId::new("packed_floor", &name), |b| {
                over(b, TABLE, |i| {
                    let a = &x.angles[i];
                    kinematics::sin_cos::packed([a[0], a[1], a[2]])
                })
            });
            g.bench_function(BenchmarkId::new("half_angle_route", &name), |b| {
                over(b, TABLE, |i| {
                    s.quaternion(&x.angles[i]).to_rotation_matrix()
                })
            });
            g.bench_function(BenchmarkId::new("half_angle_floor", &name), |b| {
                over(b, TABLE, |i| {
                    let a = &x.angles[i] * 0.5;
                    (sin_cos(a[0]), sin_cos(a[1]), sin_cos(a[2]))
                })
            });
            let [p, q, r] = s.axes().map(|k| match k {
                1 => Vector3::x_axis(),
                2 => Vector3::y_axis(),
                _ => Vector3::z_axis(),
            });
            let body = s.frame() == kinematics::Frame::Body;
            g.bench_function(BenchmarkId::new("nalgebra_composition", &name), |b| {
                over(b, TABLE, |i| {
                    let a = &x.angles[i];
                    let (r1, r2, r3) = (
                        Rotation3::from_axis_angle(&p, a[0]),
                        Rotation3::from_axis_angle(&q, a[1]),
                        Rotation3::from_axis_angle(&r, a[2]),
                    );
                    if body { r1 * r2 * r3 } else { r3 * r2 * r1 }
                })
            });
            let euler = match s {
                Sequence::Body321 => Some((2, 1, 0)),
                Sequence::Space123 => Some((0, 1, 2)),
                _ => None,
            };
            if let Some((roll, pitch, yaw)) = euler {
                g.bench_function(BenchmarkId::new("nalgebra_from_euler_angles", &name), |b| {
                    over(b, TABLE, |i| {
                        let a = &x.angles[i];
                        Rotation3::from_euler_angles(a[roll], a[pitch], a[yaw])
                    })
                });
                g.bench_function(BenchmarkId::new("nalgebra_quaternion", &name), |b| {
                    over(b, TABLE, |i| {
                        let a = &x.angles[i];
                        kinematics::nalgebra::UnitQuaternion::from_euler_angles(
                            a[roll], a[pitch], a[yaw],
                        )
                        .to_rotation_matrix()
                    })
                });
            }
            let rot = match s {
                Sequence::Body321 => EulerRot::ZYX,
                Sequence::Body313 => EulerRot::ZXZ,
                _ => EulerRot::XYZEx,
            };
            g.bench_function(BenchmarkId::new("glam_from_euler", &name), |b| {
                over(b, TABLE, |i| {
                    let a = &x.angles[i];
                    DMat3::from_euler(rot, a[0], a[1], a[2])
                })
            });
        }
        g.finish();
    }
}

fn rate_maps(c: &mut Criterion) {
    let x = inputs(false);
    let mut g = c.benchmark_group("rates_from_omega_body");
    for s in [Sequence::Body321, Sequence::Body313, Sequence::Space123] {
        let name = s.name().replace(' ', "_");
        g.bench_function(BenchmarkId::new("generated", &name), |b| {
            over(b, TABLE, |i| {
                s.rates_from_omega_body(&x.angles[i], &x.vectors[i])
            })
        });
        g.bench_function(BenchmarkId::new("floor", &name), |b| {
            over(b, TABLE, |i| {
                let a = &x.angles[i];
                (sin_cos(a[1]), sin_cos(a[2]))
            })
        });
        g.bench_function(BenchmarkId::new("packed_floor", &name), |b| {
            over(b, TABLE, |i| {
                let a = &x.angles[i];
                kinematics::sin_cos::packed([a[1], a[2]])
            })
        });
        g.bench_function(BenchmarkId::new("nalgebra_try_inverse", &name), |b| {
            over(b, TABLE, |i| {
                s.omega_map_body(&x.angles[i])
                    .try_inverse()
                    .map(|m| m * x.vectors[i])
            })
        });
        g.bench_function(BenchmarkId::new("nalgebra_lu_solve", &name), |b| {
            over(b, TABLE, |i| {
                s.omega_map_body(&x.angles[i]).lu().solve(&x.vectors[i])
            })
        });
    }
    g.finish();
    // θ̈ = W⁻¹ (ω̇ − Ẇ θ̇): nalgebra's inverse of the generated W applied to ω̇
    // less the generated Ẇ θ̇ (ω̇ at θ̈ = 0).
    let mut g = c.benchmark_group("accels_from_omega_dot_body");
    let zero = Vector3::zeros();
    for s in [Sequence::Body321, Sequence::Body313, Sequence::Space123] {
        let name = s.name().replace(' ', "_");
        let w = |i: usize| &x.vectors[(i + 1) & (TABLE - 1)];
        g.bench_function(BenchmarkId::new("generated", &name), |b| {
            over(b, TABLE, |i| {
                s.accels_from_omega_dot_body(&x.angles[i], &x.vectors[i], w(i))
            })
        });
        g.bench_function(BenchmarkId::new("nalgebra_try_inverse", &name), |b| {
            over(b, TABLE, |i| {
                let a = &x.angles[i];
                let coriolis = s.omega_dot_body(a, &x.vectors[i], &zero);
                s.omega_map_body(a)
                    .try_inverse()
                    .map(|m| m * (w(i) - coriolis))
            })
        });
    }
    g.finish();
}

/// Every generated quantity of body 3-2-1 against the `sin_cos` of exactly
/// the angles it uses (half angles for the quaternion).
fn every_quantity(c: &mut Criterion) {
    let x = inputs(false);
    let s = kinematics::sequences::Body321;
    let mut g = c.benchmark_group("quantity/body_3-2-1");
    let v = |i: usize| &x.vectors[i];
    let w = |i: usize| &x.vectors[(i + 1) & (TABLE - 1)];
    macro_rules! quantity {
        ($name:literal, [$($k:literal),*], $half:expr, |$i:ident| $call:expr) => {
            g.bench_function(BenchmarkId::new("generated", $name), |b| {
                over(b, TABLE, |$i| $call)
            });
            g.bench_function(BenchmarkId::new("floor", $name), |b| {
                over(b, TABLE, |i| {
                    let a = &x.angles[i] * $half;
                    ($(sin_cos(a[$k])),*)
                })
            });
        };
    }
    quantity!("base_to_body", [0, 1, 2], 1.0, |i| s
        .base_to_body(&x.angles[i]));
    quantity!("omega_map_body", [1, 2], 1.0, |i| s
        .omega_map_body(&x.angles[i]));
    quantity!("omega_map_base", [0, 1], 1.0, |i| s
        .omega_map_base(&x.angles[i]));
    quantity!("omega_body", [1, 2], 1.0, |i| s
        .omega_body(&x.angles[i], v(i)));
    quantity!("omega_base", [0, 1], 1.0, |i| s
        .omega_base(&x.angles[i], v(i)));
    quantity!("rates_from_omega_body", [1, 2], 1.0, |i| s
        .rates_from_omega_body(&x.angles[i], v(i)));
    quantity!("rates_from_omega_base", [0, 1], 1.0, |i| s
        .rates_from_omega_base(&x.angles[i], v(i)));
    quantity!("omega_dot_body", [1, 2], 1.0, |i| s.omega_dot_body(
        &x.angles[i],
        v(i),
        w(i)
    ));
    quantity!("omega_dot_base", [0, 1], 1.0, |i| s.omega_dot_base(
        &x.angles[i],
        v(i),
        w(i)
    ));
    quantity!("quaternion", [0, 1, 2], 0.5, |i| s.quaternion(&x.angles[i]));
    quantity!("body_to_base_dot", [0, 1, 2], 1.0, |i| s
        .body_to_base_dot(&x.angles[i], v(i)));
    quantity!("body_to_base_partials", [0, 1, 2], 1.0, |i| s
        .body_to_base_partials(&x.angles[i]));
    quantity!("accels_from_omega_dot_body", [1, 2], 1.0, |i| s
        .accels_from_omega_dot_body(&x.angles[i], v(i), w(i)));
    quantity!("accels_from_omega_dot_base", [0, 1], 1.0, |i| s
        .accels_from_omega_dot_base(&x.angles[i], v(i), w(i)));
    g.finish();
}

criterion_group!(benches, matrices, rate_maps, every_quantity);
criterion_main!(benches);
