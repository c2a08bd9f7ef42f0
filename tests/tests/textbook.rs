//! Pins the generated formulas to the tables printed in the references
//! (`../shared/references/`), transcribed by hand in `textbook/tables.rs`,
//! each entry citing its file and line.
//!
//! Two independent comparisons per entry:
//! - symbolic: the engine's exact form and the book's are equal modulo
//!   sin² + cos² = 1 (`kinematics_gen::equivalent`), never compared
//!   as strings;
//! - numeric: the book's formula, evaluated in floating point at random
//!   points, matches what the runtime crate's generated code computes.

#[path = "textbook/tables.rs"]
mod tables;

use kinematics::nalgebra::{Matrix3, Vector3};
use kinematics_gen::{Poly, Var, equivalent};
use tables::{TABLES, Table};

/// One point: angles, rates, accelerations and ω components.
#[derive(Clone, Copy)]
struct Point {
    a: Vector3<f64>,
    d: Vector3<f64>,
    dd: Vector3<f64>,
    w: Vector3<f64>,
}

impl Point {
    fn value(&self, v: Var) -> f64 {
        let k = v.index().get();
        match v {
            Var::Sin(_) => self.a[k].sin(),
            Var::Cos(_) => self.a[k].cos(),
            Var::HalfSin(_) | Var::HalfCos(_) => {
                unreachable!("no textbook table is of half angles")
            }
            Var::Rate(_) => self.d[k],
            Var::Accel(_) => self.dd[k],
            Var::Omega(..) => self.w[k],
            Var::OmegaDot(..) => unreachable!("no textbook table reads ω̇"),
        }
    }
}

/// Deterministic pseudo-random points (a fixed LCG, so failures reproduce).
fn points() -> Vec<Point> {
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    (0..50)
        .map(|_| {
            let mut v = |scale: f64| Vector3::new(next() * scale, next() * scale, next() * scale);
            Point {
                a: v(3.1),
                d: v(2.0),
                dd: v(2.0),
                w: v(2.0),
            }
        })
        .collect()
}

fn book(s: &str, table: &Table) -> Poly {
    s.parse()
        .unwrap_or_else(|e| panic!("{}: cannot read `{s}`: {e}", table.source))
}

/// Compares one field of a table with the engine and the runtime crate.
fn pin(
    table: &Table,
    field: &str,
    theirs: &[&str],
    ours: &[Poly],
    runtime: &dyn Fn(&Point) -> Vec<f64>,
) -> usize {
    assert_eq!(theirs.len(), ours.len());
    for (i, (t, o)) in theirs.iter().zip(ours).enumerate() {
        let t = book(t, table);
        assert!(
            equivalent(&t, o),
            "{} {field}[{i}]: the book has {t}, the engine derives {o} ({})",
            table.spec,
            table.source
        );
    }
    for p in points() {
        let got = runtime(&p);
        for (i, t) in theirs.iter().enumerate() {
            let expected = book(t, table).eval(|v| p.value(v));
            assert!(
                (got[i] - expected).abs() < 1e-12 * (1.0 + expected.abs()),
                "{} {field}[{i}] at θ = {:?}: runtime {} vs book {expected} ({})",
                table.spec,
                p.a,
                got[i],
                table.source
            );
        }
    }
    theirs.len()
}

fn rows(m: &[[&'static str; 3]; 3]) -> Vec<&'static str> {
    m.iter().flatten().copied().collect()
}

fn flat(m: &Matrix3<f64>) -> Vec<f64> {
    (0..3)
        .flat_map(|i| (0..3).map(move |j| m[(i, j)]))
        .collect()
}

fn polys(m: &[[Poly; 3]; 3]) -> Vec<Poly> {
    m.iter().flatten().cloned().collect()
}

#[test]
fn generated_formulas_match_every_printed_table() {
    let mut pinned = 0;
    for table in TABLES {
        let engine: kinematics_gen::Spec = table.spec.parse().expect(table.spec);
        let k = kinematics_gen::derive(&engine);
        let s: kinematics::Sequence = table.spec.parse().expect(table.spec);
        let before = pinned;
        if let Some(m) = &table.base_to_body {
            pinned += pin(
                table,
                "base_to_body",
                &rows(m),
                &polys(&k.base_to_body),
                &|p| flat(&s.base_to_body(&p.a)),
            );
        }
        if let Some(m) = &table.body_to_base {
            pinned += pin(
                table,
                "body_to_base",
                &rows(m),
                &polys(&k.body_to_base()),
                &|p| flat(s.body_to_base(&p.a).matrix()),
            );
        }
        let vector = |v: Vector3<f64>| v.iter().copied().collect::<Vec<_>>();
        if let Some(v) = &table.omega_body {
            pinned += pin(table, "omega_body", v, &k.omega_body, &|p| {
                vector(s.omega_body(&p.a, &p.d))
            });
        }
        if let Some(v) = &table.omega_base {
            pinned += pin(table, "omega_base", v, &k.omega_base, &|p| {
                vector(s.omega_base(&p.a, &p.d))
            });
        }
        if let Some(v) = &table.rates_from_omega_body {
            pinned += pin(
                table,
                "rates_from_omega_body",
                v,
                &k.rates_from_omega_body,
                &|p| vector(s.rates_from_omega_body(&p.a, &p.w).unwrap()),
            );
        }
        if let Some(v) = &table.rates_from_omega_base {
            pinned += pin(
                table,
                "rates_from_omega_base",
                v,
                &k.rates_from_omega_base,
                &|p| vector(s.rates_from_omega_base(&p.a, &p.w).unwrap()),
            );
        }
        if let Some(v) = &table.omega_dot_body {
            pinned += pin(table, "omega_dot_body", v, &k.omega_dot_body, &|p| {
                vector(s.omega_dot_body(&p.a, &p.d, &p.dd))
            });
        }
        if let Some(v) = &table.omega_dot_base {
            pinned += pin(table, "omega_dot_base", v, &k.omega_dot_base, &|p| {
                vector(s.omega_dot_base(&p.a, &p.d, &p.dd))
            });
        }
        assert!(pinned > before, "{} pins nothing", table.source);
    }
    // 9 tables: 8 matrices, 6 ω, 3 inverses, 5 ω̇ (see tables.rs).
    assert_eq!(TABLES.len(), 9);
    assert_eq!(pinned, 8 * 9 + (6 + 3 + 5) * 3);
}

/// The engine's forms have no more terms than the book's: simplification
/// leaves nothing removable.
#[test]
fn generated_forms_are_no_longer_than_the_books() {
    for table in TABLES {
        let k = kinematics_gen::derive(&table.spec.parse::<kinematics_gen::Spec>().unwrap());
        let mut pairs: Vec<(&str, &Poly)> = Vec::new();
        if let Some(m) = &table.base_to_body {
            pairs.extend(rows(m).into_iter().zip(k.base_to_body.iter().flatten()));
        }
        for (theirs, ours) in [
            (&table.omega_body, &k.omega_body),
            (&table.omega_base, &k.omega_base),
            (&table.omega_dot_body, &k.omega_dot_body),
            (&table.omega_dot_base, &k.omega_dot_base),
        ] {
            if let Some(v) = theirs {
                pairs.extend(v.iter().copied().zip(ours.iter()));
            }
        }
        for (theirs, ours) in pairs {
            let expanded = book(theirs, table);
            assert!(
                ours.len() <= expanded.len(),
                "{}: {ours} is longer than {theirs}",
                table.spec
            );
        }
    }
}

/// Gimbal lock as each book states it, against the generated constants.
#[test]
fn singularities_are_the_books() {
    // Kamman (000), "Singularities": cos θ2 = 0 for 1-2-3 and sin θ2 = 0 for
    // 3-1-3; reference 002 ("representational singularity"): θ = 0 for Z-Y-Z.
    for (spec, condition) in [
        ("1-2-3 body", "cos θ2 = 0"),
        ("3-1-3 body", "sin θ2 = 0"),
        ("3-2-3 body", "sin θ2 = 0"),
    ] {
        let s: kinematics::Sequence = spec.parse().unwrap();
        assert_eq!(s.singularity(), condition, "{spec}");
    }
}
