//! The batch API against the scalar kernel looped over the same slice, for
//! body 3-2-1 matrices over 2^20 random orientations, in f64 and f32: the
//! plain-slice entry point (`generated`, gathering into lanes and scattering
//! back), the column entry point (`columns`, one slice per component in and
//! out), the lane layout used directly (`lanes`), glam's `from_euler` (f32),
//! and the memory floor (only storing the outputs). One quantity of every
//! other output shape (`rates_from_omega_body`, `omega_body`, `quaternion`,
//! `body_to_base_partials`) and the extraction from matrices compare their
//! slice form with their lanes form. Build with and without
//! `RUSTFLAGS="-C target-cpu=native"` to compare targets;
//! `python3 kinematics/benches/ratios.py` prints the ratios.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::{EulerRot, Mat3};
use kinematics::batch::{Lanes, WideF32x8, WideF64x4};
use kinematics::nalgebra::{
    Matrix3, Rotation3, SimdComplexField, SimdValue, UnitQuaternion, Vector3,
};
use kinematics::{RotationSequence, sequences::Body321};
use std::hint::black_box;

const N: usize = 1 << 20;

fn angles<T: Lanes>() -> Vec<Vector3<T>> {
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    (0..N)
        .map(|_| {
            Vector3::new(next() * 3.1, next() * 1.5, next() * 3.1)
                .map(kinematics::nalgebra::convert)
        })
        .collect()
}

fn lanes<T: Lanes>(a: &[Vector3<T>]) -> Vec<Vector3<T::Simd>> {
    let n = <T as Lanes>::LANES;
    a.chunks_exact(n)
        .map(|c| {
            Vector3::new(
                T::gather(|l| c[l][0]),
                T::gather(|l| c[l][1]),
                T::gather(|l| c[l][2]),
            )
        })
        .collect()
}

/// One quantity's slice form (`generated`) and its lanes form, side by side.
macro_rules! slices_and_lanes {
    ($g:expr, $case:expr, $slices:expr, $lanes:expr) => {
        $g.bench_function(BenchmarkId::new("generated", $case), |b| b.iter(|| $slices));
        $g.bench_function(BenchmarkId::new("lanes", $case), |b| b.iter(|| $lanes));
    };
}

macro_rules! group {
    ($c:expr, $t:ty, $simd:ty, $name:literal, $extra:expr) => {{
        let a = angles::<$t>();
        let a_lanes = lanes(&a);
        let mut out = vec![Matrix3::<$t>::zeros(); N];
        let mut out_lanes = vec![Matrix3::<$simd>::zeros(); a_lanes.len()];
        let mut g = $c.benchmark_group($name);
        g.throughput(Throughput::Elements(N as u64));
        g.sample_size(10);
        let case = "body 3-2-1";
        g.bench_function(BenchmarkId::new("generated", case), |b| {
            b.iter(|| Body321.base_to_body_batch(black_box(&a), &mut out))
        });
        g.bench_function(BenchmarkId::new("scalar_loop", case), |b| {
            b.iter(|| {
                for (o, x) in out.iter_mut().zip(black_box(&a)) {
                    *o = Body321.base_to_body(x);
                }
            })
        });
        let columns: [Vec<$t>; 3] = [0, 1, 2].map(|c| a.iter().map(|x| x[c]).collect());
        let mut out_columns: Vec<Vec<$t>> = vec![vec![0.0; N]; 9];
        g.bench_function(BenchmarkId::new("columns", case), |b| {
            b.iter(|| {
                let mut slots = out_columns.iter_mut().map(|c| c.as_mut_slice());
                let slots: [&mut [$t]; 9] = core::array::from_fn(|_| slots.next().unwrap());
                Body321.base_to_body_columns(
                    black_box([&columns[0][..], &columns[1][..], &columns[2][..]]),
                    slots,
                )
            })
        });
        g.bench_function(BenchmarkId::new("lanes", case), |b| {
            b.iter(|| {
                for (o, x) in out_lanes.iter_mut().zip(black_box(&a_lanes)) {
                    *o = Body321.base_to_body(x);
                }
            })
        });
        g.bench_function(BenchmarkId::new("lanes_sin_cos_floor", case), |b| {
            b.iter(|| {
                for (o, x) in out_lanes.iter_mut().zip(black_box(&a_lanes)) {
                    let (s1, c1) = kinematics::sin_cos::lanes(x[0]);
                    let (s2, c2) = kinematics::sin_cos::lanes(x[1]);
                    let (s3, c3) = kinematics::sin_cos::lanes(x[2]);
                    *o = Matrix3::new(s1, c1, s2, c2, s3, c3, s1, s2, s3);
                }
            })
        });
        g.bench_function(BenchmarkId::new("memory_floor", case), |b| {
            b.iter(|| {
                for (o, x) in out.iter_mut().zip(black_box(&a)) {
                    *o = Matrix3::from_diagonal_element(x[0]);
                }
            })
        });
        let omega = angles::<$t>();
        let mut rates = vec![Vector3::<$t>::zeros(); N];
        let rates_case = "body 3-2-1 rates_from_omega_body";
        g.bench_function(BenchmarkId::new("generated", rates_case), |b| {
            b.iter(|| Body321.rates_from_omega_body_batch(black_box(&a), &omega, &mut rates))
        });
        g.bench_function(BenchmarkId::new("scalar_loop", rates_case), |b| {
            b.iter(|| {
                for ((o, x), w) in rates.iter_mut().zip(black_box(&a)).zip(&omega) {
                    *o = Body321.rates_from_omega_body(x, w).unwrap_or_default();
                }
            })
        });
        // One quantity of each output shape (and the matrix input of the
        // extraction), slices against lanes.
        let w: Vec<Vector3<$t>> = a.iter().rev().copied().collect();
        let w_lanes = lanes(&w);
        let mut v_lanes = vec![Vector3::<$simd>::zeros(); a_lanes.len()];
        g.bench_function(BenchmarkId::new("lanes", rates_case), |b| {
            b.iter(|| {
                for ((o, x), w) in v_lanes.iter_mut().zip(black_box(&a_lanes)).zip(&w_lanes) {
                    *o = Body321.rates_from_omega_body_lanes(x, w).0;
                }
            })
        });
        slices_and_lanes!(
            g,
            "body 3-2-1 omega_body",
            Body321.omega_body_batch(black_box(&a), &w, &mut rates),
            for ((o, x), w) in v_lanes.iter_mut().zip(black_box(&a_lanes)).zip(&w_lanes) {
                *o = Body321.omega_body(x, w);
            }
        );
        let mut q = vec![UnitQuaternion::<$t>::identity(); N];
        let mut q_lanes = vec![UnitQuaternion::<$simd>::identity(); a_lanes.len()];
        slices_and_lanes!(
            g,
            "body 3-2-1 quaternion",
            Body321.quaternion_batch(black_box(&a), &mut q),
            for (o, x) in q_lanes.iter_mut().zip(black_box(&a_lanes)) {
                *o = Body321.quaternion(x);
            }
        );
        let mut p = vec![[Matrix3::<$t>::zeros(); 3]; N];
        let mut p_lanes = vec![[Matrix3::<$simd>::zeros(); 3]; a_lanes.len()];
        slices_and_lanes!(
            g,
            "body 3-2-1 body_to_base_partials",
            Body321.body_to_base_partials_batch(black_box(&a), &mut p),
            for (o, x) in p_lanes.iter_mut().zip(black_box(&a_lanes)) {
                *o = Body321.body_to_base_partials(x);
            }
        );
        let rs: Vec<Matrix3<$t>> = a.iter().map(|x| Body321.base_to_body(x)).collect();
        let rs_lanes: Vec<Matrix3<$simd>> =
            a_lanes.iter().map(|x| Body321.base_to_body(x)).collect();
        slices_and_lanes!(
            g,
            "body 3-2-1 angles_from_base_to_body",
            Body321.angles_from_base_to_body_batch(black_box(&rs), &mut rates),
            for (o, r) in v_lanes.iter_mut().zip(black_box(&rs_lanes)) {
                *o = Body321.angles_from_base_to_body_lanes::<$t>(r);
            }
        );
        let rotations: Vec<Rotation3<$t>> = rs
            .iter()
            .map(|r| Rotation3::from_matrix_unchecked(r.transpose()))
            .collect();
        let rotations_lanes: Vec<Rotation3<$simd>> = rs_lanes
            .iter()
            .map(|r| Rotation3::from_matrix_unchecked(r.transpose()))
            .collect();
        slices_and_lanes!(
            g,
            "body 3-2-1 angles_from_body_to_base",
            Body321.angles_from_body_to_base_batch(black_box(&rotations), &mut rates),
            for (o, r) in v_lanes.iter_mut().zip(black_box(&rotations_lanes)) {
                *o = Body321.angles_from_base_to_body_lanes::<$t>(&r.matrix().transpose());
            }
        );
        $extra(&mut g, &a);
        g.finish();
        black_box((&v_lanes, &q, &q_lanes, &p, &p_lanes));
        black_box((&out, &out_lanes, &out_columns));
    }};
}

fn batches(c: &mut Criterion) {
    group!(
        c,
        f64,
        WideF64x4,
        "batch f64",
        |_: &mut criterion::BenchmarkGroup<_>, _: &Vec<Vector3<f64>>| {}
    );
    group!(
        c,
        f32,
        WideF32x8,
        "batch f32",
        |g: &mut criterion::BenchmarkGroup<_>, a: &Vec<Vector3<f32>>| {
            let mut out = vec![Mat3::ZERO; N];
            g.bench_function(BenchmarkId::new("glam_loop", "body 3-2-1"), |b| {
                b.iter(|| {
                    for (o, x) in out.iter_mut().zip(black_box(a)) {
                        *o = Mat3::from_euler(EulerRot::ZYX, x[0], x[1], x[2]);
                    }
                })
            });
            black_box(&out);
        }
    );
}

/// The vectorised `sin_cos` alone, per value, over 2^16 values spread over
/// ±2π (the range kernels see): this crate's (`generated`, for the ratio
/// script) against `wide`'s, and one libm call per value.
fn sin_cos(c: &mut Criterion) {
    const M: usize = 1 << 16;
    let xs: Vec<f64> = angles::<f64>()[..M / 3 + 1]
        .iter()
        .flat_map(|a| [a[0] * 2.0, a[1] * 4.0, a[2] * 2.0])
        .take(M)
        .collect();
    let mut g = c.benchmark_group("sin_cos");
    g.throughput(Throughput::Elements(M as u64));
    macro_rules! lanes_pair {
        ($t:ty, $simd:ident, $wide:ident, $n:literal, $ours:path, $label:literal) => {{
            let v: Vec<kinematics::batch::$simd> = xs
                .chunks_exact($n)
                .map(|c| {
                    kinematics::batch::$simd(wide::$wide::from(core::array::from_fn(|i| {
                        c[i] as $t
                    })))
                })
                .collect();
            g.bench_function(BenchmarkId::new("wide", $label), |b| {
                b.iter(|| {
                    let mut acc = kinematics::batch::$simd::splat(0.0);
                    for x in black_box(&v) {
                        let (s, c) = x.simd_sin_cos();
                        acc += s + c;
                    }
                    acc
                })
            });
            g.bench_function(BenchmarkId::new("generated", $label), |b| {
                b.iter(|| {
                    let mut acc = wide::$wide::splat(0.0);
                    for x in black_box(&v) {
                        let (s, c) = $ours(x.0);
                        acc += s + c;
                    }
                    acc
                })
            });
            g.bench_function(BenchmarkId::new("libm", $label), |b| {
                b.iter(|| {
                    let mut acc: $t = 0.0;
                    for x in black_box(&xs) {
                        let (s, c) = (*x as $t).sin_cos();
                        acc += s + c;
                    }
                    acc
                })
            });
        }};
    }
    lanes_pair!(
        f64,
        WideF64x4,
        f64x4,
        4,
        kinematics::sin_cos::sin_cos_f64x4,
        "f64x4"
    );
    lanes_pair!(
        f32,
        WideF32x8,
        f32x8,
        8,
        kinematics::sin_cos::sin_cos_f32x8,
        "f32x8"
    );
    g.finish();
}

criterion_group!(benches, batches, sin_cos);
criterion_main!(benches);
