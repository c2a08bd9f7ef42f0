//! Snapshots of the formula table of every sequence, the text `seq!` puts in
//! each type's `FORMULAS` and docs. Each was read against the references
//! before it was committed; `textbook.rs` pins the printed tables
//! independently, and `numeric.rs` checks every formula numerically.

use kinematics_gen::{Frame, Poly, Quantity, Spec, emit::text};

fn suffix(s: &Spec) -> String {
    let [a, b, c] = s.axes();
    let frame = match s.frame() {
        Frame::Body => "body",
        Frame::Space => "space",
    };
    format!("{frame}_{a}{b}{c}")
}

#[test]
fn formula_tables() {
    for s in Spec::all() {
        let mut settings = insta::Settings::clone_current();
        settings.set_snapshot_suffix(suffix(&s));
        settings.set_description(format!("{s}: {}", text::description(&s)));
        settings.set_omit_expression(true);
        settings.bind(|| insta::assert_snapshot!("table", kinematics_gen::derive(&s).table()));
    }
}

/// The supplementary tables: the recipes that read the angles back, Euler
/// parameters, the matrix rate and Jacobians, and the second-order inverse.
#[test]
fn supplementary_tables() {
    for s in Spec::all() {
        let mut settings = insta::Settings::clone_current();
        settings.set_snapshot_suffix(suffix(&s));
        settings.set_description(format!("{s}: {}", text::description(&s)));
        settings.set_omit_expression(true);
        settings.bind(|| {
            insta::assert_snapshot!(
                "supplementary",
                text::supplementary(&kinematics_gen::derive(&s))
            )
        });
    }
}

/// Every formula printed in a table reads back as exactly the polynomial the
/// engine derived (and the numeric tests check): the snapshot text cannot
/// drift from the code it documents.
#[test]
fn printed_tables_read_back_as_the_derived_formulas() {
    for s in Spec::all() {
        let k = kinematics_gen::derive(&s);
        let table = k.table();
        let mut expected: Vec<Poly> = k.base_to_body.iter().flatten().cloned().collect();
        for v in [
            &k.omega_body,
            &k.omega_base,
            &k.rates_from_omega_body,
            &k.rates_from_omega_base,
            &k.omega_dot_body,
            &k.omega_dot_base,
        ] {
            expected.extend(v.iter().cloned());
        }
        let mut printed: Vec<Poly> = Vec::new();
        for line in table.lines() {
            let line = line.trim();
            if let Some(row) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
                printed.extend(
                    row.split("   ")
                        .filter(|c| !c.trim().is_empty())
                        .map(|c| c.trim().parse::<Poly>().unwrap()),
                );
            } else if let Some((_, rhs)) = line
                .split_once(" = ")
                .filter(|(lhs, _)| !lhs.contains(' ') && *lhs != "Sk")
            {
                printed.push(rhs.parse().unwrap_or_else(|e| panic!("{s}: `{rhs}`: {e}")));
            }
        }
        assert_eq!(printed, expected, "{s}");
    }
}

/// The supplementary tables read back the same way: the Euler parameters
/// (whose heading says Sk, Ck are of half angles, so they read back through
/// `Poly::halved`), the matrix rate, the Jacobians and the second-order
/// inverses, every entry exactly the derived polynomial.
#[test]
fn supplementary_tables_read_back_as_the_derived_formulas() {
    for s in Spec::all() {
        let k = kinematics_gen::derive(&s);
        let table = text::supplementary(&k);
        let mut expected: Vec<Poly> = Vec::new();
        for &q in Quantity::SUPPLEMENTARY {
            expected.extend(k.outputs(q));
        }
        let mut printed: Vec<Poly> = Vec::new();
        for line in table.lines() {
            let line = line.trim();
            let parse = |text: &str| -> Poly {
                text.parse()
                    .unwrap_or_else(|e| panic!("{s}: `{text}`: {e}"))
            };
            if let Some(row) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
                printed.extend(
                    row.split("   ")
                        .filter(|c| !c.trim().is_empty())
                        .map(|c| parse(c.trim())),
                );
            } else if let Some((lhs, rhs)) = line.split_once(" = ") {
                if ["q0", "q1", "q2", "q3"].contains(&lhs) {
                    printed.push(parse(rhs).halved());
                } else if lhs.starts_with("θ\u{308}") {
                    printed.push(parse(rhs));
                }
            }
        }
        assert_eq!(printed.len(), 4 + 9 + 27 + 6, "{s}");
        assert_eq!(printed, expected, "{s}");
    }
}

#[test]
fn the_runtime_constants_are_the_engine_tables() {
    for s in kinematics::Sequence::ALL {
        let engine: Spec = s.name().parse().unwrap();
        assert_eq!(s.formulas(), kinematics_gen::derive(&engine).table(), "{s}");
    }
}
