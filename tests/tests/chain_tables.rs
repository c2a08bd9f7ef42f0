//! The chain tables, pinned: each snapshot was read entry by entry against
//! the closed form its textbook prints (the pose and Jacobian of the planar
//! two-link arm, reference 002 §7.3–7.4 and Spong §3.3.1; Craig's PUMA 560,
//! eqs. (3.14); Spong's Stanford arm and SCARA, §3.3.5–3.3.6), and
//! `chains.rs` checks the same entries numerically against those books.
//! A changed table fails here, never silently.

fn table(spec: &str) -> String {
    let chain = spec.parse().expect("a valid chain");
    kinematics_gen::emit::chain_table::table(&kinematics_gen::chain::derive::derive(&chain))
}

#[test]
fn planar_two_link() {
    insta::assert_snapshot!(table("Rz(q1) Tx(l1) Rz(q2) Tx(l2)"));
}

#[test]
fn puma_560() {
    insta::assert_snapshot!(table(
        "MDH(theta=q1) MDH(alpha=-90°, theta=q2) MDH(a=a2, theta=q3, d=d3) \
         MDH(alpha=-90°, a=a3, theta=q4, d=d4) MDH(alpha=90°, theta=q5) MDH(alpha=-90°, theta=q6)"
    ));
}

#[test]
fn stanford_arm() {
    insta::assert_snapshot!(table(
        "DH(theta=q1, alpha=-90°) DH(theta=q2, d=d2, alpha=90°) DH(d=q3) \
         DH(theta=q4, alpha=-90°) DH(theta=q5, alpha=90°) DH(theta=q6, d=d6)"
    ));
}

#[test]
fn scara() {
    insta::assert_snapshot!(table(
        "DH(theta=q1, a=a1) DH(theta=q2, a=a2, alpha=180°) DH(d=q3) DH(theta=q4, d=d4)"
    ));
}
