//! The run-time `Chain` against the `chain!` types of the same chains: built
//! from the chain language, from DH rows and from a URDF file, it gives the
//! macro's results to the bit (the same programs in the same order), its
//! batches give its single calls' bits, its Jacobian is the central
//! difference of its pose, and every bad input is an error that says what.

use kinematics::nalgebra::{DMatrix, Isometry3, Matrix4, SMatrix, SVector, Vector3};
use kinematics::{Chain, ChainError, ChainQuantity, DhRow, Joint};
use kinematics_tests::Rng;
use std::f64::consts::FRAC_PI_2;

kinematics::chain!(pub Puma560 =
    MDH(theta = q1)
    MDH(alpha = -90 deg, theta = q2)
    MDH(a = a2, theta = q3, d = d3)
    MDH(alpha = -90 deg, a = a3, theta = q4, d = d4)
    MDH(alpha = 90 deg, theta = q5)
    MDH(alpha = -90 deg, theta = q6)
);
const PUMA: Puma560 = Puma560 {
    a2: 0.4318,
    d3: 0.1501,
    a3: 0.0203,
    d4: 0.4318,
};
const PUMA_TEXT: &str = "MDH(theta=q1) MDH(alpha=-90°, theta=q2) MDH(a=a2, theta=q3, d=d3) \
    MDH(alpha=-90°, a=a3, theta=q4, d=d4) MDH(alpha=90°, theta=q5) MDH(alpha=-90°, theta=q6)";

// The Robotics Toolbox's `models.DH.Puma560`: standard DH, in metres.
kinematics::chain!(pub PumaDh =
    DH(theta = q1, alpha = 90 deg)
    DH(theta = q2, a = 0.4318)
    DH(theta = q3, d = 0.15005, a = 0.0203, alpha = -90 deg)
    DH(theta = q4, d = 0.4318, alpha = 90 deg)
    DH(theta = q5, alpha = -90 deg)
    DH(theta = q6)
);

kinematics::chain!(pub Stanford =
    DH(theta = q1, d = 0.412, alpha = -90 deg)
    DH(theta = q2, d = 0.154, alpha = 90 deg)
    DH(theta = -90 deg, d = q3 + 0.05)
    DH(theta = q4, alpha = -90 deg)
    DH(theta = q5, alpha = 90 deg)
    DH(theta = q6, d = 0.263)
);

// PUMA 560 again with a2 a constant, so that its size (the sum of its
// lengths) has a constant and a named part.
kinematics::chain!(pub PumaMixed =
    MDH(theta = q1)
    MDH(alpha = -90 deg, theta = q2)
    MDH(a = 0.4318, theta = q3, d = d3)
    MDH(alpha = -90 deg, a = a3, theta = q4, d = d4)
    MDH(alpha = 90 deg, theta = q5)
    MDH(alpha = -90 deg, theta = q6)
);
const MIXED: PumaMixed = PumaMixed {
    d3: 0.1501,
    a3: 0.0203,
    d4: 0.4318,
};

kinematics::chain!(pub PandaUrdf = urdf("urdf/panda.urdf", base = "panda_link0", tip = "panda_hand_tcp"));

fn urdf_text() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/panda.urdf")).unwrap()
}

fn dyn6<const N: usize>(m: &SMatrix<f64, 6, N>) -> DMatrix<f64> {
    DMatrix::from_column_slice(6, N, m.as_slice())
}

fn dynamic(m: &kinematics::nalgebra::Matrix6xX<f64>) -> DMatrix<f64> {
    DMatrix::from_column_slice(6, m.ncols(), m.as_slice())
}

/// Every method of `chain` at `q`, `qd`, `qdd` against the `chain!` type's
/// (`ours`), to the bit.
macro_rules! same_bits {
    ($chain:expr, $ours:expr, $n:literal, $rng:expr) => {{
        let chain: &Chain = &$chain;
        for _ in 0..25 {
            let q: [f64; $n] = std::array::from_fn(|_| $rng.uniform(-3.0, 3.0));
            let qd: [f64; $n] = std::array::from_fn(|_| $rng.uniform(-2.0, 2.0));
            let qdd: [f64; $n] = std::array::from_fn(|_| $rng.uniform(-2.0, 2.0));
            let (sq, sqd, sqdd) = (SVector::from(q), SVector::from(qd), SVector::from(qdd));
            assert_eq!(chain.tool_to_base(&q).unwrap(), $ours.tool_to_base(&sq));
            assert_eq!(
                chain.tool_to_base_matrix(&q).unwrap(),
                $ours.tool_to_base_matrix(&sq)
            );
            assert_eq!(chain.base_to_tool(&q).unwrap(), $ours.base_to_tool(&sq));
            assert_eq!(
                chain.link_to_base(&q).unwrap(),
                $ours.link_to_base(&sq).to_vec()
            );
            assert_eq!(
                dynamic(&chain.jacobian_base(&q).unwrap()),
                dyn6(&$ours.jacobian_base(&sq))
            );
            assert_eq!(
                dynamic(&chain.jacobian_tool(&q).unwrap()),
                dyn6(&$ours.jacobian_tool(&sq))
            );
            assert_eq!(
                dynamic(&chain.jacobian_base_dot(&q, &qd).unwrap()),
                dyn6(&$ours.jacobian_base_dot(&sq, &sqd))
            );
            assert_eq!(
                chain.tool_velocity(&q, &qd).unwrap(),
                $ours.tool_velocity(&sq, &sqd)
            );
            assert_eq!(
                chain.tool_acceleration(&q, &qd, &qdd).unwrap(),
                $ours.tool_acceleration(&sq, &sqd, &sqdd)
            );
        }
    }};
}

#[test]
fn from_the_chain_language_it_is_the_macros_chain() {
    let mut rng = Rng(2401);
    let puma = Chain::new(
        PUMA_TEXT,
        &[
            ("a2", 0.4318),
            ("d3", 0.1501),
            ("a3", 0.0203),
            ("d4", 0.4318),
        ],
    )
    .unwrap();
    same_bits!(puma, PUMA, 6, rng);
    assert_eq!(puma.formulas(), Puma560::FORMULAS);
    assert_eq!(puma.singular_conditions(), Puma560::SINGULAR_FACTORS);
    for _ in 0..25 {
        let q: [f64; 6] = std::array::from_fn(|_| rng.uniform(-3.0, 3.0));
        let sq = SVector::from(q);
        assert_eq!(
            puma.singular_factors(&q).unwrap(),
            PUMA.singular_factors(&sq).to_vec()
        );
        assert_eq!(puma.is_singular(&q).unwrap(), PUMA.is_singular(&sq));
    }
    let lock = [0.3, 0.2, -0.4, 0.5, 0.0, 0.1]; // q5 = 0: the wrist
    assert_eq!(
        puma.is_singular(&lock).unwrap(),
        PUMA.is_singular(&SVector::from(lock))
    );
    assert!(
        puma.is_singular(&lock)
            .unwrap()
            .unwrap()
            .starts_with("wrist")
    );
    let stanford: Chain = "DH(theta=q1, d=0.412, alpha=-90°) DH(theta=q2, d=0.154, alpha=90°) \
        DH(theta=-90°, d=q3 + 0.05) DH(theta=q4, alpha=-90°) DH(theta=q5, alpha=90°) \
        DH(theta=q6, d=0.263)"
        .parse()
        .unwrap();
    same_bits!(stanford, Stanford, 6, rng);
    assert_eq!(stanford.formulas(), Stanford::FORMULAS);
    assert_eq!(stanford.joints(), Stanford::JOINTS);
}

#[test]
fn from_dh_rows_it_is_the_macros_chain() {
    let mut rng = Rng(2402);
    let r = |d: f64, a: f64, alpha: f64| DhRow {
        theta: 0.0,
        d,
        a,
        alpha,
        offset: 0.0,
        joint: Joint::Revolute,
    };
    // As rtb's Puma560 writes its rows: α in radians.
    let rows = [
        r(0.0, 0.0, FRAC_PI_2),
        r(0.0, 0.4318, 0.0),
        r(0.15005, 0.0203, -FRAC_PI_2),
        r(0.4318, 0.0, FRAC_PI_2),
        r(0.0, 0.0, -FRAC_PI_2),
        r(0.0, 0.0, 0.0),
    ];
    let puma = Chain::from_dh(&rows, false, None, None).unwrap();
    same_bits!(puma, PumaDh, 6, rng);
    assert_eq!(puma.formulas(), PumaDh::FORMULAS);
    // The Stanford arm: a prismatic row with its offset, θ constant.
    let stanford = [
        DhRow {
            d: 0.412,
            alpha: -FRAC_PI_2,
            ..r(0.0, 0.0, 0.0)
        },
        DhRow {
            d: 0.154,
            alpha: FRAC_PI_2,
            ..r(0.0, 0.0, 0.0)
        },
        DhRow {
            theta: -FRAC_PI_2,
            offset: 0.05,
            joint: Joint::Prismatic,
            ..r(0.0, 0.0, 0.0)
        },
        r(0.0, 0.0, -FRAC_PI_2),
        r(0.0, 0.0, FRAC_PI_2),
        r(0.263, 0.0, 0.0),
    ];
    let chain = Chain::from_dh(&stanford, false, None, None).unwrap();
    same_bits!(chain, Stanford, 6, rng);
    // Modified rows are the PUMA of Craig's table.
    let craig = [
        DhRow {
            alpha: 0.0,
            ..r(0.0, 0.0, 0.0)
        },
        r(0.0, 0.0, -FRAC_PI_2),
        r(0.1501, 0.4318, 0.0),
        r(0.4318, 0.0203, -FRAC_PI_2),
        r(0.0, 0.0, FRAC_PI_2),
        r(0.0, 0.0, -FRAC_PI_2),
    ];
    let puma = Chain::from_dh(&craig, true, None, None).unwrap();
    for _ in 0..10 {
        let q: [f64; 6] = std::array::from_fn(|_| rng.uniform(-3.0, 3.0));
        let (a, b) = (
            puma.tool_to_base(&q).unwrap(),
            PUMA.tool_to_base(&SVector::from(q)),
        );
        assert!((a.to_homogeneous() - b.to_homogeneous()).abs().max() < 1e-15);
    }
}

#[test]
fn a_base_and_a_tool_compose_as_rtb_composes_them() {
    let mut rng = Rng(2403);
    let rows: Vec<DhRow> = (0..3)
        .map(|i| DhRow {
            theta: 0.0,
            d: 0.1 * i as f64,
            a: 0.3,
            alpha: 0.4 * i as f64 - 0.2,
            offset: 0.1,
            joint: Joint::Revolute,
        })
        .collect();
    let base = Isometry3::new(Vector3::new(0.1, -0.2, 0.5), Vector3::new(0.3, -0.1, 0.7));
    let tool = Isometry3::new(
        Vector3::new(0.0, 0.0, 0.12),
        Vector3::new(0.0, FRAC_PI_2, 0.0),
    );
    let bare = Chain::from_dh(&rows, false, None, None).unwrap();
    let both = Chain::from_dh(
        &rows,
        false,
        Some(&base.to_homogeneous()),
        Some(&tool.to_homogeneous()),
    )
    .unwrap();
    for _ in 0..10 {
        let q: [f64; 3] = std::array::from_fn(|_| rng.uniform(-3.0, 3.0));
        let want = base * bare.tool_to_base(&q).unwrap() * tool;
        let got = both.tool_to_base(&q).unwrap();
        assert!((want.to_homogeneous() - got.to_homogeneous()).abs().max() < 1e-14);
    }
    let mut sheared = Matrix4::identity();
    sheared[(0, 1)] = 0.5;
    let e = Chain::from_dh(&rows, false, Some(&sheared), None).unwrap_err();
    assert!(matches!(e, ChainError::NotRigid(_)), "{e}");
    let mut projective = Matrix4::identity();
    projective[(3, 0)] = 0.5;
    let e = Chain::from_dh(&rows, false, None, Some(&projective)).unwrap_err();
    assert!(matches!(e, ChainError::NotHomogeneous(_)), "{e}");
    assert!(e.to_string().contains("(0, 0, 0, 1)"), "{e}");
}

#[test]
fn from_a_urdf_it_is_the_macros_chain() {
    let mut rng = Rng(2404);
    let panda = Chain::from_urdf(&urdf_text(), "panda_link0", "panda_hand_tcp").unwrap();
    same_bits!(panda, PandaUrdf, 7, rng);
    let file = Chain::from_urdf_file(
        concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/panda.urdf"),
        "panda_link0",
        "panda_hand_tcp",
    )
    .unwrap();
    assert_eq!(file.formulas(), PandaUrdf::FORMULAS);
    let e = Chain::from_urdf(&urdf_text(), "panda_link0", "no_such_link").unwrap_err();
    assert!(e.to_string().contains("no_such_link"), "{e}");
    let e = Chain::from_urdf_file("/no/such/file.urdf", "a", "b").unwrap_err();
    assert!(
        e.to_string().contains("cannot read /no/such/file.urdf"),
        "{e}"
    );
}

#[test]
fn batches_give_the_single_calls_bits() {
    let mut rng = Rng(2405);
    let panda = Chain::from_urdf(&urdf_text(), "panda_link0", "panda_hand_tcp").unwrap();
    let n = panda.dof();
    // Past the threading threshold, and not a multiple of the lanes.
    let rows = 16_387;
    let q: Vec<f64> = (0..rows * n).map(|_| rng.uniform(-3.0, 3.0)).collect();
    let qd: Vec<f64> = (0..rows * n).map(|_| rng.uniform(-2.0, 2.0)).collect();
    let qdd: Vec<f64> = (0..rows * n).map(|_| rng.uniform(-2.0, 2.0)).collect();
    for quantity in [
        ChainQuantity::ToolToBase,
        ChainQuantity::JacobianBase,
        ChainQuantity::JacobianTool,
        ChainQuantity::JacobianBaseDot,
        ChainQuantity::ToolVelocity,
        ChainQuantity::ToolAcceleration,
        ChainQuantity::LinkToBase,
    ] {
        let width = panda.width(quantity);
        let mut out = vec![f64::NAN; rows * width];
        panda.batch(quantity, &q, &qd, &qdd, &mut out).unwrap();
        for r in [0, 1, 15, 16, 8193, rows - 3, rows - 1] {
            let (q, qd, qdd) = (&q[r * n..][..n], &qd[r * n..][..n], &qdd[r * n..][..n]);
            let row = &out[r * width..][..width];
            let want: Vec<f64> = match quantity {
                ChainQuantity::ToolToBase => panda
                    .tool_to_base_matrix(q)
                    .unwrap()
                    .transpose()
                    .as_slice()
                    .to_vec(),
                ChainQuantity::JacobianBase => panda
                    .jacobian_base(q)
                    .unwrap()
                    .transpose()
                    .as_slice()
                    .to_vec(),
                ChainQuantity::JacobianTool => panda
                    .jacobian_tool(q)
                    .unwrap()
                    .transpose()
                    .as_slice()
                    .to_vec(),
                ChainQuantity::JacobianBaseDot => panda
                    .jacobian_base_dot(q, qd)
                    .unwrap()
                    .transpose()
                    .as_slice()
                    .to_vec(),
                ChainQuantity::ToolVelocity => panda
                    .tool_velocity(q, qd)
                    .unwrap()
                    .to_vector()
                    .as_slice()
                    .to_vec(),
                ChainQuantity::ToolAcceleration => panda
                    .tool_acceleration(q, qd, qdd)
                    .unwrap()
                    .to_vector()
                    .as_slice()
                    .to_vec(),
                ChainQuantity::LinkToBase => panda
                    .link_to_base(q)
                    .unwrap()
                    .iter()
                    .flat_map(|p| p.to_homogeneous().transpose().as_slice().to_vec())
                    .collect(),
                _ => unreachable!(),
            };
            if quantity == ChainQuantity::LinkToBase {
                // The batch writes the program's matrices, as
                // `tool_to_base_matrix` does; `link_to_base` rounds each
                // through a quaternion for its `Isometry3`.
                let e = row
                    .iter()
                    .zip(&want)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max);
                assert!(e < 1e-15, "{quantity:?} row {r}: {e:e}");
            } else {
                assert_eq!(row, want.as_slice(), "{quantity:?} row {r}");
            }
        }
    }
    // The PUMA's singular factors, batched.
    let puma: Chain = PumaDh::CHAIN.parse().unwrap();
    let q6: Vec<f64> = (0..10 * 6).map(|_| rng.uniform(-3.0, 3.0)).collect();
    let mut out = vec![0.0; 10 * puma.width(ChainQuantity::SingularFactors)];
    puma.batch(ChainQuantity::SingularFactors, &q6, &[], &[], &mut out)
        .unwrap();
    assert_eq!(
        &out[..3],
        puma.singular_factors(&q6[..6]).unwrap().as_slice()
    );
}

#[test]
fn its_jacobian_is_the_difference_of_its_pose() {
    let mut rng = Rng(2406);
    let panda = Chain::from_urdf(&urdf_text(), "panda_link0", "panda_hand_tcp").unwrap();
    for _ in 0..10 {
        let q: Vec<f64> = (0..7).map(|_| rng.uniform(-2.5, 2.5)).collect();
        let j = panda.jacobian_base(&q).unwrap();
        for k in 0..7 {
            let h = 1e-6;
            let (mut a, mut b) = (q.clone(), q.clone());
            a[k] += h;
            b[k] -= h;
            let (pa, pb) = (
                panda.tool_to_base(&a).unwrap(),
                panda.tool_to_base(&b).unwrap(),
            );
            let v = (pa.translation.vector - pb.translation.vector) / (2.0 * h);
            let w = (pa.rotation * pb.rotation.inverse()).scaled_axis() / (2.0 * h);
            assert!(
                (j.fixed_view::<3, 1>(0, k) - v).norm() < 1e-8,
                "v column {k}"
            );
            assert!(
                (j.fixed_view::<3, 1>(3, k) - w).norm() < 1e-8,
                "ω column {k}"
            );
        }
    }
}

#[test]
fn bad_input_is_an_error_that_says_what() {
    let e = "Rz(q1) Tx(l1) Rz(q2)".parse::<Chain>().unwrap_err();
    assert_eq!(e, ChainError::MissingDimension("l1".into()));
    assert!(e.to_string().contains("`l1` has no value"), "{e}");
    let e = Chain::new("Rz(q1) Tx(l1)", &[("l1", 1.0), ("l2", 2.0)]).unwrap_err();
    assert!(e.to_string().contains("no length `l2`"), "{e}");
    let e = "Rz(q1) Qx(2)".parse::<Chain>().unwrap_err();
    let ChainError::Parse(p) = &e else {
        panic!("{e:?}")
    };
    assert_eq!(p.range(), 7..9);
    assert!(e.to_string().contains("bytes 7..9"), "{e}");
    let arm: Chain = "Rz(q1) Tx(1) Rz(q2) Tx(0.5)".parse().unwrap();
    let e = arm.jacobian_base(&[0.1, 0.2, 0.3]).unwrap_err();
    assert_eq!(e.to_string(), "q has 3 values; this chain needs 2");
    assert!(arm.tool_velocity(&[0.1, 0.2], &[0.3]).is_err());
    let mut out = vec![0.0; 5];
    let e = arm
        .batch(ChainQuantity::ToolToBase, &[0.1, 0.2], &[], &[], &mut out)
        .unwrap_err();
    assert_eq!(
        e,
        ChainError::Length {
            what: "out",
            expected: 16,
            got: 5
        }
    );
    assert!(
        arm.batch(
            ChainQuantity::ToolVelocity,
            &[0.1, 0.2],
            &[],
            &[],
            &mut [0.0; 6]
        )
        .is_err()
    );
    assert!(
        arm.singular_conditions().is_empty()
            && arm.singular_factors(&[0.0, 0.0]).unwrap().is_empty()
    );
    assert_eq!(arm.is_singular(&[0.0, 0.0]).unwrap(), None);
    // A slice the quantity does not read is ignored, whatever its length.
    let mut two = vec![0.0; 32];
    arm.batch(
        ChainQuantity::ToolToBase,
        &[0.1, 0.2, 0.3, 0.4],
        &[1.0],
        &[],
        &mut two,
    )
    .unwrap();
    assert_eq!(
        two[16..],
        arm.tool_to_base_matrix(&[0.3, 0.4])
            .unwrap()
            .transpose()
            .as_slice()[..]
    );
}

#[test]
fn it_keeps_its_source_and_its_lengths_in_order_of_first_use() {
    // Given out of order, a2 twice: the last value counts.
    let given = [
        ("d4", 0.4318),
        ("a2", 0.4),
        ("a3", 0.0203),
        ("d3", 0.1501),
        ("a2", 0.4318),
    ];
    let puma = Chain::new(PUMA_TEXT, &given).unwrap();
    assert_eq!(puma.source(), PUMA_TEXT);
    assert_eq!(
        puma.dimensions(),
        [
            ("a2", 0.4318),
            ("d3", 0.1501),
            ("a3", 0.0203),
            ("d4", 0.4318)
        ]
    );
    // What `new` takes to build it again.
    let again = Chain::new(puma.source(), &puma.dimensions()).unwrap();
    let q = [0.3, -0.2, 0.4, 0.1, 0.6, -0.5];
    assert_eq!(
        again.tool_to_base_matrix(&q).unwrap(),
        PUMA.tool_to_base_matrix(&SVector::from(q))
    );
    // DH rows with negative offsets are written as differences, and read
    // back as θ = q1 − 0.5 and d = q2 − 0.25.
    let rows = [
        DhRow {
            theta: 0.0,
            d: 0.1,
            a: 0.2,
            alpha: 0.0,
            offset: -0.5,
            joint: Joint::Revolute,
        },
        DhRow {
            theta: 0.0,
            d: 0.0,
            a: 0.0,
            alpha: 0.0,
            offset: -0.25,
            joint: Joint::Prismatic,
        },
    ];
    let arm = Chain::from_dh(&rows, false, None, None).unwrap();
    let text = arm.source();
    assert!(
        text.starts_with("DH(theta=q1 - ") && text.contains("d=q2 - 0.25") && !text.contains("+ -"),
        "{text}"
    );
    let (q1, q2) = (0.7, 0.3);
    let p = arm.tool_to_base(&[q1, q2]).unwrap().translation.vector;
    let expected = Vector3::new(
        0.2 * (q1 - 0.5).cos(),
        0.2 * (q1 - 0.5).sin(),
        0.1 + q2 - 0.25,
    );
    assert!((p - expected).norm() < 1e-15, "{p} against {expected}");
}

/// `is_singular` compares each factor with √ε times the chain's size (the
/// sum of its constant and named lengths) to the factor's power of length,
/// as the macro's does: the elbow factor a2(a3 S3 + d4 C3), of length², at
/// 0.9 and 1.1 times that threshold (size² is 1.07, so a threshold not
/// scaled, or divided by size², is on the wrong side of one of them).
#[test]
fn the_singularity_threshold_scales_with_the_chains_size() {
    let text = "MDH(theta=q1) MDH(alpha=-90°, theta=q2) MDH(a=0.4318, theta=q3, d=d3) \
        MDH(alpha=-90°, a=a3, theta=q4, d=d4) MDH(alpha=90°, theta=q5) MDH(alpha=-90°, theta=q6)";
    let arm = Chain::new(text, &[("d3", 0.1501), ("a3", 0.0203), ("d4", 0.4318)]).unwrap();
    let size = 0.4318 + 0.1501 + 0.0203 + 0.4318;
    let conditions = arm.singular_conditions();
    let elbow = conditions
        .iter()
        .position(|c| c.starts_with("elbow"))
        .unwrap();
    let at = |q3: f64| [0.2, 0.3, q3, 0.4, 1.0, 0.5];
    let factors = |q3: f64| arm.singular_factors(&at(q3)).unwrap();
    // The elbow factor vanishes where a3 S3 + d4 C3 = 0.
    let root = (-0.4318f64).atan2(0.0203);
    for (times, singular) in [(0.9, true), (1.1, false)] {
        let target = times * kinematics::singularity_threshold::<f64>() * size * size;
        let (mut lo, mut hi) = (root - 0.01, root + 0.01);
        let rising = factors(hi)[elbow] > factors(lo)[elbow];
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if (factors(mid)[elbow] < target) == rising {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let f = factors(lo);
        assert!(
            (f[elbow] / target - 1.0).abs() < 1e-3,
            "{f:?} against {target}"
        );
        for (i, v) in f.iter().enumerate() {
            assert!(i == elbow || v.abs() > 1e-3, "{}: {v}", conditions[i]);
        }
        let expected = singular.then(|| conditions[elbow].as_str());
        assert_eq!(arm.is_singular(&at(lo)).unwrap(), expected, "{times}");
        assert_eq!(
            MIXED.is_singular(&SVector::from(at(lo))),
            expected,
            "{times}"
        );
    }
}

/// From 16 384 rows a batch runs on the machine's threads, each on its own
/// range of rows; every row is still the single call's.
#[test]
fn a_batch_over_threads_gives_the_single_calls_bits() {
    let arm: Chain = "Rz(q1) Tx(1) Ry(q2) Tx(0.5) Rx(q3)".parse().unwrap();
    let rows = 16_384 + 37;
    let mut rng = Rng(2403);
    let q: Vec<f64> = (0..3 * rows).map(|_| rng.uniform(-3.0, 3.0)).collect();
    let qd: Vec<f64> = (0..3 * rows).map(|_| rng.uniform(-2.0, 2.0)).collect();
    let mut poses = vec![0.0; 16 * rows];
    arm.batch(ChainQuantity::ToolToBase, &q, &[], &[], &mut poses)
        .unwrap();
    // qdd, which the velocity does not read, may have any length.
    let mut twists = vec![0.0; 6 * rows];
    arm.batch(ChainQuantity::ToolVelocity, &q, &qd, &[1.0], &mut twists)
        .unwrap();
    for r in 0..rows {
        let (qr, qdr) = (&q[3 * r..3 * r + 3], &qd[3 * r..3 * r + 3]);
        let m = arm.tool_to_base_matrix(qr).unwrap().transpose();
        assert_eq!(poses[16 * r..16 * r + 16], m.as_slice()[..], "row {r}");
        let t = arm.tool_velocity(qr, qdr).unwrap();
        let single = [t.linear.as_slice(), t.angular.as_slice()].concat();
        assert_eq!(twists[6 * r..6 * r + 6], single[..], "row {r}");
    }
}
