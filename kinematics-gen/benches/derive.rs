//! What the engine costs: deriving every quantity of all 24 sequences, and
//! expanding `seq!` (derive, share, emit tokens) once and for all 24, and
//! expanding `chain!` for a 7-joint arm.
//!
//! `cargo bench -p kinematics-gen --bench derive` runs it in release mode;
//! the proc macro itself runs unoptimised in a dev build, which `--stats`
//! of the dev-built CLI shows.

use criterion::{Criterion, criterion_group, criterion_main};
use kinematics_gen::{Quantity, Spec};
use proc_macro2::TokenStream;
use std::hint::black_box;

fn item(s: &Spec) -> TokenStream {
    let [a, b, c] = s.axes();
    let spec = format!("pub {} = {a}-{b}-{c}, {}", s.type_name(), s.frame().name());
    spec.parse().expect("a valid item")
}

fn derivation(c: &mut Criterion) {
    let all: Vec<Spec> = Spec::all().collect();
    let items: Vec<TokenStream> = all.iter().map(item).collect();
    let mut g = c.benchmark_group("derive");
    g.bench_function("derive all 24", |b| {
        b.iter(|| {
            for s in &all {
                black_box(kinematics_gen::derive(s));
            }
        })
    });
    g.bench_function("derive and share all 24", |b| {
        b.iter(|| {
            for s in &all {
                let k = kinematics_gen::derive(s);
                for q in Quantity::ALL {
                    black_box(k.op_count(q));
                }
            }
        })
    });
    g.bench_function("expand seq! body 3-2-1", |b| {
        let body_321 = item(&"3-2-1 body".parse().unwrap());
        b.iter(|| black_box(kinematics_gen::seq(body_321.clone())))
    });
    g.bench_function("expand seq! all 24", |b| {
        b.iter(|| {
            for t in &items {
                black_box(kinematics_gen::seq(t.clone()));
            }
        })
    });
    g.bench_function("expand chain! Panda (7 joints)", |b| {
        let panda: TokenStream = "pub Panda = \"MDH(theta=q1, d=0.333) MDH(alpha=-90°, theta=q2) \
             MDH(alpha=90°, theta=q3, d=0.316) MDH(alpha=90°, a=0.0825, theta=q4) \
             MDH(alpha=-90°, a=-0.0825, theta=q5, d=0.384) MDH(alpha=90°, theta=q6) \
             MDH(alpha=90°, a=0.088, theta=q7) Tz(0.107) Rz(-45°) Tz(0.1034)\""
            .parse()
            .expect("a valid item");
        b.iter(|| black_box(kinematics_gen::chain_macro(panda.clone())))
    });
    g.finish();
}

criterion_group!(benches, derivation);
criterion_main!(benches);
