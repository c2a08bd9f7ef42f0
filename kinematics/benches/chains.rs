//! The generated chain kernels, scalar f64, on 4096 random configurations:
//! the Panda (7 joints, modified DH with its hand) and the PUMA 560, each
//! method alone, and the batch forms against the scalar loop; then the
//! run-time `Chain` of the same text (one call, the batch, and building it). Pinocchio's
//! C++ on the same robots is timed by `bench/pinocchio/run.sh` in the same
//! session (it needs the `pin` wheel, which the crates never depend on).

use criterion::{Criterion, criterion_group, criterion_main};
use kinematics::nalgebra::{Matrix4, SMatrix, SVector};
use std::hint::black_box;

kinematics::chain!(pub Panda =
    "MDH(theta=q1, d=0.333) MDH(alpha=-90°, theta=q2) MDH(alpha=90°, theta=q3, d=0.316) \
     MDH(alpha=90°, a=0.0825, theta=q4) MDH(alpha=-90°, a=-0.0825, theta=q5, d=0.384) \
     MDH(alpha=90°, theta=q6) MDH(alpha=90°, a=0.088, theta=q7) Tz(0.107) Rz(-45°) Tz(0.1034)"
);

kinematics::chain!(pub Puma560 =
    MDH(theta = q1)
    MDH(alpha = -90 deg, theta = q2)
    MDH(a = 0.4318, theta = q3, d = 0.15005)
    MDH(alpha = -90 deg, a = 0.0203, theta = q4, d = 0.4318)
    MDH(alpha = 90 deg, theta = q5)
    MDH(alpha = -90 deg, theta = q6)
);

const TABLE: usize = 4096;

fn table<const N: usize>(seed: u64) -> Vec<SVector<f64, N>> {
    let mut state = seed;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 * 6.0 - 3.0
    };
    (0..TABLE)
        .map(|_| SVector::from_fn(|_, _| next()))
        .collect()
}

/// One call per iteration, cycling through the table.
fn over<T>(b: &mut criterion::Bencher, mut f: impl FnMut(usize) -> T) {
    let mut i = 0;
    b.iter(|| {
        i = (i + 1) & (TABLE - 1);
        black_box(f(black_box(i)))
    });
}

macro_rules! robot {
    ($c:ident, $name:literal, $robot:expr, $name_text:expr, $n:literal) => {{
        let robot = $robot;
        let q = table::<$n>(0x2545_f491_4f6c_dd1d);
        let qd = table::<$n>(0x9e37_79b9_7f4a_7c15);
        let mut g = $c.benchmark_group(concat!("chain/", $name));
        g.bench_function("tool_to_base", |b| over(b, |i| robot.tool_to_base(&q[i])));
        g.bench_function("tool_to_base_matrix", |b| {
            over(b, |i| robot.tool_to_base_matrix(&q[i]))
        });
        g.bench_function("jacobian_base", |b| over(b, |i| robot.jacobian_base(&q[i])));
        g.bench_function("jacobian_tool", |b| over(b, |i| robot.jacobian_tool(&q[i])));
        g.bench_function("jacobian_base_dot", |b| {
            over(b, |i| robot.jacobian_base_dot(&q[i], &qd[i]))
        });
        g.bench_function("link_to_base", |b| over(b, |i| robot.link_to_base(&q[i])));
        let mut poses = vec![Matrix4::zeros(); TABLE];
        g.bench_function("tool_to_base_matrix loop 4096", |b| {
            b.iter(|| {
                for (p, q) in poses.iter_mut().zip(&q) {
                    *p = robot.tool_to_base_matrix(black_box(q));
                }
                black_box(&poses);
            })
        });
        g.bench_function("tool_to_base_matrix_batch 4096", |b| {
            b.iter(|| {
                robot.tool_to_base_matrix_batch(black_box(&q), &mut poses);
                black_box(&poses);
            })
        });
        let mut j = vec![SMatrix::<f64, 6, $n>::zeros(); TABLE];
        g.bench_function("jacobian_base loop 4096", |b| {
            b.iter(|| {
                for (j, q) in j.iter_mut().zip(&q) {
                    *j = robot.jacobian_base(black_box(q));
                }
                black_box(&j);
            })
        });
        g.bench_function("jacobian_base_batch 4096", |b| {
            b.iter(|| {
                robot.jacobian_base_batch(black_box(&q), &mut j);
                black_box(&j);
            })
        });
        let cols: Vec<Vec<f64>> = (0..$n).map(|j| q.iter().map(|x| x[j]).collect()).collect();
        let inputs: [&[f64]; $n] = std::array::from_fn(|j| cols[j].as_slice());
        let mut pose_cols = vec![vec![0.0; TABLE]; 16];
        g.bench_function("tool_to_base_matrix_columns 4096", |b| {
            b.iter(|| {
                let out: [&mut [f64]; 16] = pose_cols
                    .iter_mut()
                    .map(Vec::as_mut_slice)
                    .collect::<Vec<_>>()
                    .try_into()
                    .unwrap();
                robot.tool_to_base_matrix_columns(black_box(inputs), out);
            })
        });
        let mut j_cols = vec![vec![0.0; TABLE]; 6 * $n];
        g.bench_function("jacobian_base_columns 4096", |b| {
            b.iter(|| {
                let out: [&mut [f64]; 6 * $n] = j_cols
                    .iter_mut()
                    .map(Vec::as_mut_slice)
                    .collect::<Vec<_>>()
                    .try_into()
                    .unwrap();
                robot.jacobian_base_columns(black_box(inputs), out);
            })
        });
        // The run-time `Chain` of the same text, side by side.
        let dynamic: kinematics::Chain = $name_text.parse().unwrap();
        let flat: Vec<f64> = q.iter().flat_map(|x| x.iter().copied()).collect();
        g.bench_function("runtime tool_to_base", |b| {
            over(b, |i| dynamic.tool_to_base(&flat[i * $n..(i + 1) * $n]))
        });
        g.bench_function("runtime jacobian_base", |b| {
            over(b, |i| dynamic.jacobian_base(&flat[i * $n..(i + 1) * $n]))
        });
        for (label, quantity) in [
            ("tool_to_base", kinematics::ChainQuantity::ToolToBase),
            ("jacobian_base", kinematics::ChainQuantity::JacobianBase),
        ] {
            let mut out = vec![0.0; TABLE * dynamic.width(quantity)];
            g.bench_function(format!("runtime {label} batch 4096"), |b| {
                b.iter(|| {
                    dynamic
                        .batch(quantity, black_box(&flat), &[], &[], &mut out)
                        .unwrap()
                })
            });
            // Below the threading threshold: one thread, as the `chain!` batch runs.
            let (q1, out1) = (
                &flat[..4095 * $n],
                &mut out[..4095 * dynamic.width(quantity)],
            );
            g.bench_function(format!("runtime {label} batch 4095, one thread"), |b| {
                b.iter(|| {
                    dynamic
                        .batch(quantity, black_box(q1), &[], &[], out1)
                        .unwrap()
                })
            });
        }
        g.bench_function("runtime Chain build", |b| {
            b.iter(|| black_box($name_text).parse::<kinematics::Chain>().unwrap())
        });
        g.finish();
    }};
}

const PANDA: &str = "MDH(theta=q1, d=0.333) MDH(alpha=-90°, theta=q2) MDH(alpha=90°, theta=q3, d=0.316) \
     MDH(alpha=90°, a=0.0825, theta=q4) MDH(alpha=-90°, a=-0.0825, theta=q5, d=0.384) \
     MDH(alpha=90°, theta=q6) MDH(alpha=90°, a=0.088, theta=q7) Tz(0.107) Rz(-45°) Tz(0.1034)";
const PUMA: &str = "MDH(theta=q1) MDH(alpha=-90°, theta=q2) MDH(a=0.4318, theta=q3, d=0.15005) \
     MDH(alpha=-90°, a=0.0203, theta=q4, d=0.4318) MDH(alpha=90°, theta=q5) MDH(alpha=-90°, theta=q6)";

fn chains(c: &mut Criterion) {
    robot!(c, "panda", Panda, PANDA, 7);
    robot!(c, "puma560", Puma560, PUMA, 6);
}

criterion_group!(benches, chains);
criterion_main!(benches);
