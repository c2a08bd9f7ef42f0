//! `chain!` against independent checks: the pose against the numeric product
//! of the elementary transforms and against published closed forms (Craig's
//! PUMA 560, Spong's Stanford arm and SCARA), the Jacobians against the
//! column construction over numeric frames and against central differences,
//! J̇ against central differences of J, for the robots of the chains issue.

use kinematics::nalgebra::{DMatrix, Isometry3, SMatrix, SVector, Vector3};
use kinematics::spec::chain::Chain;
use kinematics_tests::Rng;
use kinematics_tests::chains::{
    columns, compose, compose_first, differences, jacobian_rate, max_diff,
};

// Craig's PUMA 560 (Introduction to Robotics, 3rd ed., Fig. 3.21): modified
// DH, lengths as named dimensions.
kinematics::chain!(pub Puma560 =
    MDH(theta = q1)
    MDH(alpha = -90 deg, theta = q2)
    MDH(a = a2, theta = q3, d = d3)
    MDH(alpha = -90 deg, a = a3, theta = q4, d = d4)
    MDH(alpha = 90 deg, theta = q5)
    MDH(alpha = -90 deg, theta = q6)
);
const PUMA_DIMS: [f64; 4] = [0.4318, 0.1501, 0.0203, 0.4318];
const PUMA: Puma560 = Puma560 {
    a2: 0.4318,
    d3: 0.1501,
    a3: 0.0203,
    d4: 0.4318,
};

// Spong, Hutchinson & Vidyasagar, Robot Modeling and Control, Table 3.4: the
// Stanford arm, standard DH, joint 3 prismatic.
kinematics::chain!(pub Stanford =
    DH(theta = q1, alpha = -90 deg)
    DH(theta = q2, d = d2, alpha = 90 deg)
    DH(d = q3)
    DH(theta = q4, alpha = -90 deg)
    DH(theta = q5, alpha = 90 deg)
    DH(theta = q6, d = d6)
);
const STANFORD_DIMS: [f64; 2] = [0.154, 0.263];
const STANFORD: Stanford = Stanford {
    d2: 0.154,
    d6: 0.263,
};

// Spong Table 3.3: the SCARA, standard DH, joint 3 prismatic.
kinematics::chain!(pub Scara =
    DH(theta = q1, a = a1)
    DH(theta = q2, a = a2, alpha = 180 deg)
    DH(d = q3)
    DH(theta = q4, d = d4)
);
const SCARA_DIMS: [f64; 3] = [0.4, 0.3, 0.05];
const SCARA: Scara = Scara {
    a1: 0.4,
    a2: 0.3,
    d4: 0.05,
};

// The Franka Emika Panda as the Robotics Toolbox models it (models.DH.Panda):
// modified DH, the flange 0.107 past joint 7, the hand rotated by -45° and
// 0.1034 further out.
kinematics::chain!(pub Panda =
    "MDH(theta=q1, d=0.333) MDH(alpha=-90°, theta=q2) MDH(alpha=90°, theta=q3, d=0.316) \
     MDH(alpha=90°, a=0.0825, theta=q4) MDH(alpha=-90°, a=-0.0825, theta=q5, d=0.384) \
     MDH(alpha=90°, theta=q6) MDH(alpha=90°, a=0.088, theta=q7) Tz(0.107) Rz(-45°) Tz(0.1034)"
);

// A three-gimbal mount: azimuth, elevation, roll.
kinematics::chain!(pub Gimbal = Rz(q1) Rx(q2) Ry(q3));

// Ten joints, parallel and perpendicular axes, two prismatic and a negated one.
kinematics::chain!(pub Ten =
    Rz(q1) Tz(0.3) Ry(q2) Tx(0.25) Ry(q3) Tx(0.2) Tz(q4) Rx(-q5 + 30 deg) Ty(0.1)
    Rz(q6) Ry(q7) Tx(0.05) Ty(q8) Rx(q9) Rz(q10 - 0.2) Tz(0.07)
);

fn chain_of(s: &str) -> Chain {
    s.parse().unwrap()
}

fn dyn6<const N: usize>(m: &SMatrix<f64, 6, N>) -> DMatrix<f64> {
    DMatrix::from_column_slice(6, N, m.as_slice())
}

fn pose_diff(a: &Isometry3<f64>, b: &Isometry3<f64>) -> f64 {
    let r = (a.rotation.to_rotation_matrix().matrix() - b.rotation.to_rotation_matrix().matrix())
        .abs()
        .max();
    r.max((a.translation.vector - b.translation.vector).abs().max())
}

/// Every method of a generated chain against the references, at `points`
/// random configurations.
macro_rules! check {
    ($robot:expr, $ty:ty, $dims:expr, $n:literal, $seed:literal) => {{
        let robot = $robot;
        let chain = chain_of(<$ty>::CHAIN);
        let mut rng = Rng($seed);
        for _ in 0..50 {
            let q: [f64; $n] = std::array::from_fn(|i| match chain.joints()[i] {
                kinematics::Joint::Revolute => rng.uniform(-3.1, 3.1),
                kinematics::Joint::Prismatic => rng.uniform(-0.5, 0.5),
            });
            let qd: [f64; $n] = std::array::from_fn(|_| rng.uniform(-2.0, 2.0));
            let qdd: [f64; $n] = std::array::from_fn(|_| rng.uniform(-2.0, 2.0));
            let (qv, qdv, qddv) = (SVector::from(q), SVector::from(qd), SVector::from(qdd));
            let (pose, _) = compose(&chain, &$dims, &q);
            let ours = robot.tool_to_base(&qv);
            assert!(
                pose_diff(&ours, &pose) < 1e-12,
                "{}: pose at {q:?}",
                <$ty>::CHAIN
            );
            let m = robot.tool_to_base_matrix(&qv);
            assert!((m - pose.to_homogeneous()).abs().max() < 1e-12);
            assert!(pose_diff(&robot.base_to_tool(&qv), &pose.inverse()) < 1e-12);
            let j = dyn6(&robot.jacobian_base(&qv));
            assert!(
                max_diff(&j, &columns(&chain, &$dims, &q)) < 1e-12,
                "J at {q:?}"
            );
            assert!(
                max_diff(&j, &differences(&chain, &$dims, &q, 1e-6)) < 1e-8,
                "J (differences) at {q:?}"
            );
            let r = pose.rotation.to_rotation_matrix().matrix().transpose();
            let mut jt = j.clone();
            for c in 0..$n {
                let v = r * Vector3::new(j[(0, c)], j[(1, c)], j[(2, c)]);
                let w = r * Vector3::new(j[(3, c)], j[(4, c)], j[(5, c)]);
                for i in 0..3 {
                    jt[(i, c)] = v[i];
                    jt[(i + 3, c)] = w[i];
                }
            }
            assert!(max_diff(&dyn6(&robot.jacobian_tool(&qv)), &jt) < 1e-12);
            let jd = dyn6(&robot.jacobian_base_dot(&qv, &qdv));
            let fd = jacobian_rate(&|x: &[f64]| columns(&chain, &$dims, x), &q, &qd, 1e-6);
            assert!(
                max_diff(&jd, &fd) < 1e-7,
                "J̇ at {q:?}: {}",
                max_diff(&jd, &fd)
            );
            let v = robot.tool_velocity(&qv, &qdv).to_vector();
            assert!((v - robot.jacobian_base(&qv) * qdv).abs().max() < 1e-12);
            let a = robot.tool_acceleration(&qv, &qdv, &qddv).to_vector();
            let expected =
                robot.jacobian_base(&qv) * qddv + robot.jacobian_base_dot(&qv, &qdv) * qdv;
            assert!((a - expected).abs().max() < 1e-12);
            let links = robot.link_to_base(&qv);
            for (k, link) in links.iter().enumerate() {
                // The link frame is the pose of the chain cut after its factors.
                let partial = compose_first(&chain, &$dims, &q, <$ty>::LINKS[k]).0;
                assert!(pose_diff(link, &partial) < 1e-12, "link {k}");
            }
        }
    }};
}

#[test]
fn puma_560() {
    check!(PUMA, Puma560, PUMA_DIMS, 6, 0x9e37);
}

#[test]
fn stanford_arm() {
    check!(STANFORD, Stanford, STANFORD_DIMS, 6, 0x51a7);
}

#[test]
fn scara() {
    check!(SCARA, Scara, SCARA_DIMS, 4, 0x5ca4);
}

#[test]
fn panda() {
    check!(Panda, Panda, [0.0; 0], 7, 0xfa4d);
}

#[test]
fn gimbal() {
    check!(Gimbal, Gimbal, [0.0; 0], 3, 0x619b);
}

#[test]
fn ten_joints() {
    check!(Ten, Ten, [0.0; 0], 10, 0x7e4);
}

/// Trigonometric shorthands of the textbooks: `s[k]`, `c[k]` for joint k
/// (1-based, index 0 unused).
fn sc(q: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let mut s = vec![0.0];
    let mut c = vec![1.0];
    for x in q {
        s.push(x.sin());
        c.push(x.cos());
    }
    (s, c)
}

fn assert_pose(ours: &kinematics::nalgebra::Matrix4<f64>, book: [[f64; 4]; 3], what: &str) {
    for i in 0..3 {
        for j in 0..4 {
            assert!(
                (ours[(i, j)] - book[i][j]).abs() < 1e-12,
                "{what}: entry ({i}, {j}): {} against the book's {}",
                ours[(i, j)],
                book[i][j]
            );
        }
    }
}

/// Craig, *Introduction to Robotics*, 3rd ed., §3.7, equations (3.14): ⁰T₆
/// of the PUMA 560, as printed, with c23 = cos(θ2 + θ3).
#[test]
fn puma_560_as_craig_prints_it() {
    let mut rng = Rng(31);
    let Puma560 { a2, d3, a3, d4 } = PUMA;
    for _ in 0..100 {
        let q: [f64; 6] = std::array::from_fn(|_| rng.uniform(-3.1, 3.1));
        let (s, c) = sc(&q);
        let (s23, c23) = ((q[1] + q[2]).sin(), (q[1] + q[2]).cos());
        let r11 = c[1] * (c23 * (c[4] * c[5] * c[6] - s[4] * s[6]) - s23 * s[5] * c[6])
            + s[1] * (s[4] * c[5] * c[6] + c[4] * s[6]);
        let r21 = s[1] * (c23 * (c[4] * c[5] * c[6] - s[4] * s[6]) - s23 * s[5] * c[6])
            - c[1] * (s[4] * c[5] * c[6] + c[4] * s[6]);
        let r31 = -s23 * (c[4] * c[5] * c[6] - s[4] * s[6]) - c23 * s[5] * c[6];
        let r12 = c[1] * (c23 * (-c[4] * c[5] * s[6] - s[4] * c[6]) + s23 * s[5] * s[6])
            + s[1] * (c[4] * c[6] - s[4] * c[5] * s[6]);
        let r22 = s[1] * (c23 * (-c[4] * c[5] * s[6] - s[4] * c[6]) + s23 * s[5] * s[6])
            - c[1] * (c[4] * c[6] - s[4] * c[5] * s[6]);
        let r32 = -s23 * (-c[4] * c[5] * s[6] - s[4] * c[6]) + c23 * s[5] * s[6];
        let r13 = -c[1] * (c23 * c[4] * s[5] + s23 * c[5]) - s[1] * s[4] * s[5];
        let r23 = -s[1] * (c23 * c[4] * s[5] + s23 * c[5]) + c[1] * s[4] * s[5];
        let r33 = s23 * c[4] * s[5] - c23 * c[5];
        let px = c[1] * (a2 * c[2] + a3 * c23 - d4 * s23) - d3 * s[1];
        let py = s[1] * (a2 * c[2] + a3 * c23 - d4 * s23) + d3 * c[1];
        let pz = -a3 * s23 - a2 * s[2] - d4 * c23;
        let book = [
            [r11, r12, r13, px],
            [r21, r22, r23, py],
            [r31, r32, r33, pz],
        ];
        assert_pose(
            &PUMA.tool_to_base_matrix(&SVector::from(q)),
            book,
            "PUMA 560",
        );
    }
    // The table writes the sums as the book does.
    assert!(Puma560::FORMULAS.contains("S23 = sin(q2 + q3), C23 = cos(q2 + q3)"));
    assert!(Puma560::FORMULAS.contains("pz = −(a2S2 + a3S23 + d4C23)"));
}

/// Spong, Hutchinson & Vidyasagar, *Robot Modeling and Control* (2006),
/// §3.3.5: T⁰₆ of the Stanford arm, joint 3 prismatic (d3 = q3).
#[test]
fn stanford_arm_as_spong_prints_it() {
    let mut rng = Rng(32);
    let Stanford { d2, d6 } = STANFORD;
    for _ in 0..100 {
        let mut q: [f64; 6] = std::array::from_fn(|_| rng.uniform(-3.1, 3.1));
        q[2] = rng.uniform(0.1, 0.8);
        let (s, c) = sc(&q);
        let d3 = q[2];
        let r11 = c[1] * (c[2] * (c[4] * c[5] * c[6] - s[4] * s[6]) - s[2] * s[5] * c[6])
            - s[1] * (s[4] * c[5] * c[6] + c[4] * s[6]);
        let r21 = s[1] * (c[2] * (c[4] * c[5] * c[6] - s[4] * s[6]) - s[2] * s[5] * c[6])
            + c[1] * (s[4] * c[5] * c[6] + c[4] * s[6]);
        let r31 = -s[2] * (c[4] * c[5] * c[6] - s[4] * s[6]) - c[2] * s[5] * c[6];
        let r12 = c[1] * (-c[2] * (c[4] * c[5] * s[6] + s[4] * c[6]) + s[2] * s[5] * s[6])
            - s[1] * (-s[4] * c[5] * s[6] + c[4] * c[6]);
        let r22 = s[1] * (-c[2] * (c[4] * c[5] * s[6] + s[4] * c[6]) + s[2] * s[5] * s[6])
            + c[1] * (-s[4] * c[5] * s[6] + c[4] * c[6]);
        let r32 = s[2] * (c[4] * c[5] * s[6] + s[4] * c[6]) + c[2] * s[5] * s[6];
        let r13 = c[1] * (c[2] * c[4] * s[5] + s[2] * c[5]) - s[1] * s[4] * s[5];
        let r23 = s[1] * (c[2] * c[4] * s[5] + s[2] * c[5]) + c[1] * s[4] * s[5];
        let r33 = -s[2] * c[4] * s[5] + c[2] * c[5];
        let dx = c[1] * s[2] * d3 - s[1] * d2
            + d6 * (c[1] * c[2] * c[4] * s[5] + c[1] * c[5] * s[2] - s[1] * s[4] * s[5]);
        let dy = s[1] * s[2] * d3
            + c[1] * d2
            + d6 * (c[1] * s[4] * s[5] + c[2] * c[4] * s[1] * s[5] + c[5] * s[1] * s[2]);
        let dz = c[2] * d3 + d6 * (c[2] * c[5] - c[4] * s[2] * s[5]);
        let book = [
            [r11, r12, r13, dx],
            [r21, r22, r23, dy],
            [r31, r32, r33, dz],
        ];
        assert_pose(
            &STANFORD.tool_to_base_matrix(&SVector::from(q)),
            book,
            "Stanford arm",
        );
    }
}

/// Spong et al. §3.3.6: T⁰₄ of the SCARA, with c12 = cos(θ1 + θ2), joint 3
/// prismatic.
#[test]
fn scara_as_spong_prints_it() {
    let mut rng = Rng(33);
    let Scara { a1, a2, d4 } = SCARA;
    for _ in 0..100 {
        let q = [
            rng.uniform(-3.1, 3.1),
            rng.uniform(-3.1, 3.1),
            rng.uniform(0.0, 0.3),
            rng.uniform(-3.1, 3.1),
        ];
        let (s, c) = sc(&q);
        let (s12, c12) = ((q[0] + q[1]).sin(), (q[0] + q[1]).cos());
        let book = [
            [
                c12 * c[4] + s12 * s[4],
                -c12 * s[4] + s12 * c[4],
                0.0,
                a1 * c[1] + a2 * c12,
            ],
            [
                s12 * c[4] - c12 * s[4],
                -s12 * s[4] - c12 * c[4],
                0.0,
                a1 * s[1] + a2 * s12,
            ],
            [0.0, 0.0, -1.0, -q[2] - d4],
        ];
        assert_pose(&SCARA.tool_to_base_matrix(&SVector::from(q)), book, "SCARA");
    }
    assert!(Scara::FORMULAS.contains("S12 = sin(q1 + q2), C12 = cos(q1 + q2)"));
    // 180° is exact: the third column is (0, 0, −1) with no 1e-16 terms.
    assert!(
        Scara::FORMULAS.contains("  r13 = 0\n"),
        "{}",
        Scara::FORMULAS
    );
    assert!(
        Scara::FORMULAS.contains("  r33 = −1\n"),
        "{}",
        Scara::FORMULAS
    );
}

/// Reference 002, Example 7.4 and (7.62): one link turning in the x0, y0
/// plane; the point's acceleration is the transverse term θ̈1 z0 × p1 plus
/// the centripetal term −θ̇1² p1.
#[test]
fn example_7_4_transverse_and_centripetal() {
    kinematics::chain!(pub Link = Rz(q1) Tx(l));
    let link = Link { l: 0.7 };
    let mut rng = Rng(74);
    for _ in 0..20 {
        let (q, qd, qdd) = (
            rng.uniform(-3.0, 3.0),
            rng.uniform(-2.0, 2.0),
            rng.uniform(-2.0, 2.0),
        );
        let p = link.tool_to_base(&SVector::from([q])).translation.vector;
        let a = link.tool_acceleration(
            &SVector::from([q]),
            &SVector::from([qd]),
            &SVector::from([qdd]),
        );
        let expected = qdd * Vector3::z().cross(&p) - qd * qd * p;
        assert!((a.linear - expected).norm() < 1e-14);
        assert!((a.angular - Vector3::new(0.0, 0.0, qdd)).norm() < 1e-15);
    }
}

/// Reference 002, (7.60)–(7.61): a point fixed in frame 2, frame 2 moving
/// relative to frame 1 by a translation d12 and a turn, frame 1 relative to
/// frame 0 by a turn; the point's velocity is the sum of (7.61)'s terms.
#[test]
fn equation_7_61_two_moving_frames() {
    kinematics::chain!(pub TwoFrames = Rz(q1) Tx(1.2) Ty(q2) Ry(q3) Tx(0.4) Tz(0.3));
    let mut rng = Rng(761);
    for _ in 0..20 {
        let q: [f64; 3] = std::array::from_fn(|_| rng.uniform(-2.0, 2.0));
        let qd: [f64; 3] = std::array::from_fn(|_| rng.uniform(-2.0, 2.0));
        let ours = TwoFrames.tool_velocity(&SVector::from(q), &SVector::from(qd));
        // Frame 1 after Rz(q1); d12 = (1.2, q2, 0) in frame 1; frame 2 after Ry(q3).
        let r1 = kinematics::nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), q[0]);
        let w01 = Vector3::new(0.0, 0.0, qd[0]);
        let d12 = r1 * Vector3::new(1.2, q[1], 0.0);
        let r2 = r1 * kinematics::nalgebra::Rotation3::from_axis_angle(&Vector3::y_axis(), q[2]);
        let w02 = w01 + r1 * Vector3::new(0.0, qd[2], 0.0);
        let p2 = r2 * Vector3::new(0.4, 0.0, 0.3);
        let velocity = w01.cross(&d12) + r1 * Vector3::new(0.0, qd[1], 0.0) + w02.cross(&p2);
        assert!((ours.linear - velocity).norm() < 1e-14);
        assert!((ours.angular - w02).norm() < 1e-15);
    }
}

/// The three-gimbal mount's rotation is the body 3-1-2 sequence's
/// body-to-base matrix, from the rotation engine.
#[test]
fn the_gimbal_is_a_rotation_sequence() {
    let mut rng = Rng(312);
    for _ in 0..50 {
        let q = Vector3::new(
            rng.uniform(-3.0, 3.0),
            rng.uniform(-1.5, 1.5),
            rng.uniform(-3.0, 3.0),
        );
        let pose = Gimbal.tool_to_base_matrix(&q);
        let r = kinematics::seq!(3 - 1 - 2, body).body_to_base(&q);
        assert!((pose.fixed_view::<3, 3>(0, 0) - r.matrix()).abs().max() < 1e-15);
    }
}

/// f32 runs the same code: poses and Jacobians to f32 accuracy.
#[test]
fn single_precision() {
    let mut rng = Rng(3232);
    for _ in 0..50 {
        let q: [f64; 7] = std::array::from_fn(|_| rng.uniform(-3.0, 3.0));
        let q32 = SVector::<f32, 7>::from(q.map(|x| x as f32));
        let back: [f64; 7] = q32.map(f64::from).into();
        let j64 = Panda.jacobian_base(&SVector::from(back));
        let j32 = Panda.jacobian_base(&q32).map(f64::from);
        assert!((j64 - j32).abs().max() < 2e-6);
        let p64 = Panda.tool_to_base_matrix(&SVector::from(back));
        let p32 = Panda.tool_to_base_matrix(&q32).map(f64::from);
        assert!((p64 - p32).abs().max() < 2e-6);
    }
}

/// The batch forms give the scalar method's results bit for bit, on lanes
/// and on the remainder.
#[test]
fn batches_are_the_scalar_kernels() {
    let mut rng = Rng(4);
    let q: Vec<SVector<f64, 7>> = (0..11)
        .map(|_| SVector::from_fn(|_, _| rng.uniform(-3.0, 3.0)))
        .collect();
    let qd: Vec<SVector<f64, 7>> = (0..11)
        .map(|_| SVector::from_fn(|_, _| rng.uniform(-2.0, 2.0)))
        .collect();
    let mut poses = vec![kinematics::nalgebra::Matrix4::zeros(); 11];
    Panda.tool_to_base_matrix_batch(&q, &mut poses);
    let mut j = vec![SMatrix::<f64, 6, 7>::zeros(); 11];
    Panda.jacobian_base_batch(&q, &mut j);
    let mut jt = j.clone();
    Panda.jacobian_tool_batch(&q, &mut jt);
    let mut jd = j.clone();
    Panda.jacobian_base_dot_batch(&q, &qd, &mut jd);
    for i in 0..11 {
        assert_eq!(poses[i], Panda.tool_to_base_matrix(&q[i]));
        assert_eq!(j[i], Panda.jacobian_base(&q[i]));
        assert_eq!(jt[i], Panda.jacobian_tool(&q[i]));
        assert_eq!(jd[i], Panda.jacobian_base_dot(&q[i], &qd[i]));
    }
    let q32: Vec<SVector<f32, 6>> = (0..19)
        .map(|_| SVector::from_fn(|_, _| rng.uniform(-3.0, 3.0) as f32))
        .collect();
    let mut j32 = vec![SMatrix::<f32, 6, 6>::zeros(); 19];
    PUMA.jacobian_base_batch(&q32, &mut j32);
    for i in 0..19 {
        assert_eq!(j32[i], PUMA.jacobian_base(&q32[i]));
    }
}

/// The tool positions Pinocchio 3 computes for the same two robots (built
/// joint by joint in `bench/pinocchio/bench.cpp`, which prints them) at
/// q = (0.1, 0.2, …): an independent library's numbers, to 1e-14.
#[test]
fn the_tool_is_where_pinocchio_puts_it() {
    let q7 = SVector::<f64, 7>::from_fn(|i, _| 0.1 * (i + 1) as f64);
    let p = Panda.tool_to_base(&q7).translation.vector;
    let pin = Vector3::new(0.135303243420999, 0.119508653772542, 0.904071236562439);
    assert!((p - pin).abs().max() < 1e-14, "{p}");
    let puma = Puma560 {
        a2: 0.4318,
        d3: 0.15005,
        a3: 0.0203,
        d4: 0.4318,
    };
    let q6 = SVector::<f64, 6>::from_fn(|i, _| 0.1 * (i + 1) as f64);
    let p = puma.tool_to_base(&q6).translation.vector;
    let pin = Vector3::new(0.217842738587924, 0.172660568548404, -0.474457905695236);
    assert!((p - pin).abs().max() < 1e-14, "{p}");
}

/// The analytic Jacobian and the angle rates and accelerations of the tool,
/// for body 3-2-1 angles of the Panda's hand, against central differences of
/// the angles extracted from the numerically composed pose; and the
/// sequence's singularity where the hand's pitch is ±90°.
#[test]
fn analytic_jacobian_through_a_rotation_sequence() {
    use kinematics::sequences::Body321;
    let chain = chain_of(Panda::CHAIN);
    let angles = |q: &[f64]| -> Vector3<f64> {
        Body321.angles_from_body_to_base(&compose(&chain, &[], q).0.rotation.to_rotation_matrix())
    };
    let mut rng = Rng(321);
    let mut checked = 0;
    while checked < 30 {
        let q: [f64; 7] = std::array::from_fn(|_| rng.uniform(-3.0, 3.0));
        let qd: [f64; 7] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        let qdd: [f64; 7] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        let a = angles(&q);
        if a[1].cos().abs() < 0.2 || a[0].abs() > 3.0 || a[2].abs() > 3.0 {
            continue; // near the singularity or the ±π cut of the angles
        }
        checked += 1;
        let (qv, qdv, qddv) = (SVector::from(q), SVector::from(qd), SVector::from(qdd));
        assert!((Panda.tool_angles(&Body321, &qv) - a).abs().max() < 1e-12);
        let ja = Panda.analytic_jacobian(&Body321, &qv).unwrap();
        let j = Panda.jacobian_base(&qv);
        let h = 1e-6;
        for c in 0..7 {
            let mut plus = q;
            let mut minus = q;
            plus[c] += h;
            minus[c] -= h;
            let d = (angles(&plus) - angles(&minus)) / (2.0 * h);
            for i in 0..3 {
                assert!((ja[(3 + i, c)] - d[i]).abs() < 1e-7, "column {c}");
                assert_eq!(ja[(i, c)], j[(i, c)]);
            }
        }
        // Along the path q + t q̇ + t² q̈ / 2: the angles' first and second derivatives.
        let at = |t: f64| -> [f64; 7] {
            std::array::from_fn(|i| q[i] + t * qd[i] + 0.5 * t * t * qdd[i])
        };
        let h = 1e-4;
        let (ap, a0, am) = (angles(&at(h)), angles(&at(0.0)), angles(&at(-h)));
        let rates = Panda.tool_angle_rates(&Body321, &qv, &qdv).unwrap();
        assert!((rates - (ap - am) / (2.0 * h)).abs().max() < 1e-6);
        assert!((rates - ja.fixed_rows::<3>(3) * qdv).abs().max() < 1e-12);
        let accels = Panda.tool_angle_accels(&Body321, &qv, &qdv, &qddv).unwrap();
        assert!((accels - (ap - 2.0 * a0 + am) / (h * h)).abs().max() < 1e-4);
    }
    // Pitch +90°: the gimbal Rz(q1) Ry(q2) Rx(q3) is body 3-2-1 itself.
    let q = Vector3::new(0.3, std::f64::consts::FRAC_PI_2, -0.2);
    let e = Gimbal321.analytic_jacobian(&Body321, &q).unwrap_err();
    assert!(e.to_string().contains("cos θ2"), "{e}");
    assert!(
        Gimbal321
            .tool_angle_rates(&Body321, &q, &Vector3::new(0.1, 0.2, 0.3))
            .is_err()
    );
}

kinematics::chain!(pub Gimbal321 = Rz(q1) Ry(q2) Rx(q3));

// The Panda again, from its URDF (franka_description's joint origins).
kinematics::chain!(pub PandaUrdf = urdf("urdf/panda.urdf", base = "panda_link0", tip = "panda_hand_tcp"));

/// The URDF, the modified-DH rows and the elementary transforms of one
/// robot give one pose and one Jacobian; the URDF's quarter turns, written
/// 1.5707963267948966, stay exact (no 6e-17 entries in its table).
#[test]
fn the_panda_from_its_urdf() {
    check!(PandaUrdf, PandaUrdf, [0.0; 0], 7, 0x0dd);
    let mut rng = Rng(8);
    for _ in 0..50 {
        let q = SVector::<f64, 7>::from_fn(|_, _| rng.uniform(-3.0, 3.0));
        let (a, b) = (
            PandaUrdf.tool_to_base_matrix(&q),
            Panda.tool_to_base_matrix(&q),
        );
        assert!((a - b).abs().max() < 1e-15, "{a} {b}");
        assert!(
            (PandaUrdf.jacobian_base(&q) - Panda.jacobian_base(&q))
                .abs()
                .max()
                < 1e-15
        );
    }
    assert!(PandaUrdf::CHAIN.starts_with("Tz(0.333) Rz(q1) Rx(-90°) Rz(q2) Ty(-0.316) Rx(90°)"));
    assert!(!PandaUrdf::FORMULAS.contains("e-17") && !PandaUrdf::FORMULAS.contains("e-16"));
}

/// det J is the product of the printed factors (up to sign) for the PUMA 560
/// and the Stanford arm, and `is_singular` names the factor that vanishes:
/// the wrist at q5 = 0, the elbow where the arm is stretched (d4 cos q3 =
/// −a3 sin q3 in this frame), the shoulder where the wrist centre is over
/// the plane of axis 1.
#[test]
fn singular_configurations_are_the_factors_of_det_j() {
    let mut rng = Rng(66);
    for _ in 0..100 {
        let q: SVector<f64, 6> = SVector::from_fn(|_, _| rng.uniform(-3.0, 3.0));
        let det = PUMA.jacobian_base(&q).determinant();
        let product: f64 = PUMA.singular_factors(&q).iter().product();
        assert!((det.abs() - product.abs()).abs() < 1e-12, "{det} {product}");
        let mut qs = q;
        qs[2] = rng.uniform(0.1, 0.8);
        let det = STANFORD.jacobian_base(&qs).determinant();
        let product: f64 = STANFORD.singular_factors(&qs).iter().product();
        assert!((det.abs() - product.abs()).abs() < 1e-12, "{det} {product}");
    }
    assert_eq!(
        Puma560::SINGULAR_FACTORS,
        [
            "wrist: −S5 = 0",
            "shoulder: a2C2 + a3C23 − d4S23 = 0",
            "elbow: a2(a3S3 + d4C3) = 0"
        ]
    );
    assert_eq!(
        Stanford::SINGULAR_FACTORS,
        ["wrist: −S5 = 0", "arm: −q3²S2 = 0"]
    );
    let q = SVector::<f64, 6>::new(0.3, 0.0, 0.4, 0.5, 0.7, 0.1);
    assert_eq!(STANFORD.is_singular(&q), Some("arm: −q3²S2 = 0"));
    let q = SVector::<f64, 6>::new(0.3, 0.2, -0.4, 0.5, 0.0, 0.1);
    assert_eq!(PUMA.is_singular(&q), Some("wrist: −S5 = 0"));
    // The elbow: a3 sin q3 + d4 cos q3 = 0.
    let q3 = (-PUMA.d4).atan2(PUMA.a3);
    let q = SVector::<f64, 6>::new(0.3, 0.2, q3, 0.5, 0.7, 0.1);
    assert_eq!(PUMA.is_singular(&q), Some("elbow: a2(a3S3 + d4C3) = 0"));
    // The shoulder: q2 so that a2 cos q2 + a3 cos(q2 + q3) − d4 sin(q2 + q3) = 0.
    let (q3, mut q2) = (0.4f64, 0.0f64);
    for _ in 0..60 {
        let f = PUMA.a2 * q2.cos() + PUMA.a3 * (q2 + q3).cos() - PUMA.d4 * (q2 + q3).sin();
        let df = -PUMA.a2 * q2.sin() - PUMA.a3 * (q2 + q3).sin() - PUMA.d4 * (q2 + q3).cos();
        q2 -= f / df;
    }
    let q = SVector::<f64, 6>::new(0.3, q2, q3, 0.5, 0.7, 0.1);
    assert_eq!(
        PUMA.is_singular(&q),
        Some("shoulder: a2C2 + a3C23 − d4S23 = 0")
    );
    assert_eq!(
        PUMA.is_singular(&SVector::<f64, 6>::new(0.3, 0.2, -0.4, 0.5, 0.7, 0.1)),
        None
    );
    // Ten joints: J is not square, and no factors are generated.
    assert!(!Ten::FORMULAS.contains("det J"));
}

/// A chain's (7.64) terms and its tool acceleration at (q, q̇, q̈).
type Terms<const N: usize> = dyn Fn(
    &[f64; N],
    &[f64; N],
    &[f64; N],
) -> (kinematics::motion::PointAcceleration<f64>, Vector3<f64>);

/// (7.64) for the Panda's and the Stanford arm's tools: the terms sum to the
/// tool's acceleration, and the `origin` term is the second derivative of
/// the last joint's point (central differences of the composed chain along
/// q + t q̇ + t² q̈ / 2).
#[test]
fn the_terms_of_7_64() {
    fn check<const N: usize>(chain: &Chain, dims: &[f64], acc: &Terms<N>) {
        let mut rng = Rng(764);
        for _ in 0..20 {
            let q: [f64; N] = std::array::from_fn(|i| match chain.joints()[i] {
                kinematics::Joint::Revolute => rng.uniform(-3.0, 3.0),
                kinematics::Joint::Prismatic => rng.uniform(0.1, 0.5),
            });
            let qd: [f64; N] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
            let qdd: [f64; N] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
            let (terms, total) = acc(&q, &qd, &qdd);
            assert!((terms.total() - total).abs().max() < 1e-12);
            let last = chain.joint_factor(N - 1);
            let point = |t: f64| {
                let x: Vec<f64> = (0..N)
                    .map(|i| q[i] + t * qd[i] + 0.5 * t * t * qdd[i])
                    .collect();
                compose_first(chain, dims, &x, last).0.translation.vector
            };
            let h = 1e-4;
            let fd = (point(h) - 2.0 * point(0.0) + point(-h)) / (h * h);
            assert!(
                (terms.origin - fd).abs().max() < 1e-5,
                "{} {fd}",
                terms.origin
            );
        }
    }
    check::<7>(&chain_of(Panda::CHAIN), &[], &|q, qd, qdd| {
        let (q, qd, qdd) = (SVector::from(*q), SVector::from(*qd), SVector::from(*qdd));
        (
            Panda.tool_point_acceleration(&q, &qd, &qdd),
            Panda.tool_acceleration(&q, &qd, &qdd).linear,
        )
    });
    check::<6>(&chain_of(Stanford::CHAIN), &STANFORD_DIMS, &|q, qd, qdd| {
        let (q, qd, qdd) = (SVector::from(*q), SVector::from(*qd), SVector::from(*qdd));
        (
            STANFORD.tool_point_acceleration(&q, &qd, &qdd),
            STANFORD.tool_acceleration(&q, &qd, &qdd).linear,
        )
    });
    // One link (Example 7.4): no origin motion, no Coriolis term.
    kinematics::chain!(pub Link = Rz(q1) Tx(0.7));
    let t = Link.tool_point_acceleration(
        &SVector::from([0.3]),
        &SVector::from([1.1]),
        &SVector::from([0.4]),
    );
    assert_eq!(
        t.origin.norm() + t.coriolis.norm() + t.transverse.norm() + t.centripetal.norm(),
        0.0
    );
    let p = Link.tool_to_base(&SVector::from([0.3])).translation.vector;
    let expected: Vector3<f64> = 0.4 * Vector3::z().cross(&p) - 1.1 * 1.1 * p;
    assert!((t.relative - expected).norm() < 1e-15);
}

/// Reference 001's worked example (001:223-252): {B} turned 30° about ẑ_A
/// with its origin at (1, 3, 4); ᴮP = (1, 2, 3) is ᴬP = (0.866, 5.23, 7.00)
/// as the book prints it (to its two decimals), here as a one-joint chain
/// at q1 = 30°, and its compound with a second frame equals the product.
#[test]
fn reference_001_worked_example() {
    kinematics::chain!(pub Frames = Tx(1) Ty(3) Tz(4) Rz(q1));
    let pose = Frames.tool_to_base(&SVector::from([30f64.to_radians()]));
    let p = pose * kinematics::nalgebra::Point3::new(1.0, 2.0, 3.0);
    assert!(
        (p.coords - Vector3::new(0.866, 5.23, 7.00)).abs().max() < 5e-3,
        "{p}"
    );
    assert!(
        (p.coords - Vector3::new(3f64.sqrt() / 2.0, 3.5 + 3f64.sqrt(), 7.0))
            .abs()
            .max()
            < 1e-15
    );
    // ᴬ_C T = ᴬ_B T ᴮ_C T: a second frame 2 along the new x, turned about it.
    kinematics::chain!(pub Compound = Tx(1) Ty(3) Tz(4) Rz(q1) Tx(2) Rx(q2));
    let q = SVector::from([0.4, -0.7]);
    let b_c = kinematics::nalgebra::Isometry3::from_parts(
        kinematics::nalgebra::Translation3::new(2.0, 0.0, 0.0),
        kinematics::nalgebra::UnitQuaternion::from_axis_angle(&Vector3::x_axis(), -0.7),
    );
    let a_b = Frames.tool_to_base(&SVector::from([0.4]));
    assert!(pose_diff(&Compound.tool_to_base(&q), &(a_b * b_c)) < 1e-15);
}

/// The columns forms give the scalar method's entries bit for bit, row-major.
#[test]
fn columns_are_the_scalar_kernels() {
    let mut rng = Rng(5);
    let len = 13;
    let q: Vec<Vec<f64>> = (0..7)
        .map(|_| (0..len).map(|_| rng.uniform(-3.0, 3.0)).collect())
        .collect();
    let qd: Vec<Vec<f64>> = (0..7)
        .map(|_| (0..len).map(|_| rng.uniform(-2.0, 2.0)).collect())
        .collect();
    let qs: [&[f64]; 7] = std::array::from_fn(|j| q[j].as_slice());
    let qds: [&[f64]; 7] = std::array::from_fn(|j| qd[j].as_slice());
    let mut pose = vec![vec![0.0; len]; 16];
    let mut jd = vec![vec![0.0; len]; 42];
    {
        Panda.tool_to_base_matrix_columns(qs, columns_mut(&mut pose));
        Panda.jacobian_base_dot_columns(qs, qds, columns_mut(&mut jd));
    }
    for i in 0..len {
        let x = SVector::<f64, 7>::from_fn(|j, _| q[j][i]);
        let xd = SVector::<f64, 7>::from_fn(|j, _| qd[j][i]);
        let m = Panda.tool_to_base_matrix(&x);
        let d = Panda.jacobian_base_dot(&x, &xd);
        for e in 0..16 {
            assert_eq!(pose[e][i], m[(e / 4, e % 4)]);
        }
        for e in 0..42 {
            assert_eq!(jd[e][i], d[(e / 7, e % 7)]);
        }
    }
}

/// Columns of different lengths are refused, an input as well as an output.
#[test]
#[should_panic(expected = "every column, in and out, must have the same length")]
fn columns_of_different_lengths_panic() {
    let q: Vec<Vec<f64>> = (0..7)
        .map(|j| vec![0.1; if j == 3 { 4 } else { 5 }])
        .collect();
    let qs: [&[f64]; 7] = std::array::from_fn(|j| q[j].as_slice());
    let mut pose = vec![vec![0.0; 5]; 16];
    Panda.tool_to_base_matrix_columns(qs, columns_mut(&mut pose));
}

/// `M` output columns as the mutable slices the columns forms take.
fn columns_mut<const M: usize>(columns: &mut [Vec<f64>]) -> [&mut [f64]; M] {
    columns
        .iter_mut()
        .map(Vec::as_mut_slice)
        .collect::<Vec<_>>()
        .try_into()
        .expect("M columns")
}

// A 6R arm whose axes 2 and 3 are not parallel (the generic arm factor), and
// an arm with a prismatic first joint (the shoulder factor without a length),
// both with spherical wrists.
kinematics::chain!(pub Skew6 = Rz(q1) Tz(0.4) Ry(q2) Tx(0.3) Rz(q3) Tx(0.25) Rz(q4) Ry(q5) Rz(q6) Tx(0.1));
// Joint 3 rolls about the line to the wrist centre: singular everywhere.
kinematics::chain!(pub Rolling6 = Rz(q1) Tz(0.4) Ry(q2) Tx(0.3) Rx(q3) Tx(0.25) Rz(q4) Ry(q5) Rz(q6));
kinematics::chain!(pub Lift6 = Tz(q1) Rz(q2) Tx(0.3) Rz(q3) Tx(0.2) Rx(q4) Ry(q5) Rx(q6) Tz(0.05));
// A prismatic last joint, for (7.64)'s relative term along an axis.
kinematics::chain!(pub Slide = Rz(q1) Tx(0.5) Ry(q2) Tz(q3));

/// The branches of the factorisation the PUMA and Stanford arm do not take:
/// det J is still the product of the printed factors.
#[test]
fn every_branch_of_the_factorisation() {
    assert_eq!(Skew6::SINGULAR_FACTORS.len(), 2);
    assert!(Skew6::SINGULAR_FACTORS[1].starts_with("arm: "));
    // The shoulder factor of a sliding first joint is a constant: left out.
    assert_eq!(
        Lift6::SINGULAR_FACTORS,
        ["wrist: −S5 = 0", "elbow: 0.3·0.2·S3 = 0"]
    );
    assert!(!Skew6::SINGULAR_FACTORS[1].starts_with("arm: 0 "));
    assert_eq!(Rolling6::SINGULAR_FACTORS[1], "arm: 0 = 0");
    assert!(Rolling6::FORMULAS.contains("arm: 0 = 0 (at every configuration)"));
    let q = SVector::<f64, 6>::new(0.1, 0.2, 0.3, 0.4, 0.5, 0.6);
    assert_eq!(Rolling6.is_singular(&q), Some("arm: 0 = 0"));
    assert!(Rolling6.jacobian_base(&q).determinant().abs() < 1e-15);
    let mut rng = Rng(6);
    for _ in 0..100 {
        let q: SVector<f64, 6> = SVector::from_fn(|_, _| rng.uniform(-3.0, 3.0));
        for (det, product) in [
            (
                Skew6.jacobian_base(&q).determinant(),
                Skew6.singular_factors(&q).iter().product::<f64>(),
            ),
            (
                Lift6.jacobian_base(&q).determinant(),
                Lift6.singular_factors(&q).iter().product::<f64>(),
            ),
        ] {
            assert!((det.abs() - product.abs()).abs() < 1e-12, "{det} {product}");
        }
    }
    check!(Skew6, Skew6, [0.0; 0], 6, 0x5e6);
    check!(Lift6, Lift6, [0.0; 0], 6, 0x11f);
}

/// (7.64) with a prismatic last joint: the relative term is q̈3 along the
/// axis, the Coriolis term 2 ω × q̇3 z.
#[test]
fn the_terms_of_7_64_for_a_sliding_tool() {
    let chain = chain_of(Slide::CHAIN);
    let mut rng = Rng(7);
    for _ in 0..20 {
        let q: [f64; 3] = [
            rng.uniform(-3.0, 3.0),
            rng.uniform(-3.0, 3.0),
            rng.uniform(0.1, 0.5),
        ];
        let qd: [f64; 3] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        let qdd: [f64; 3] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        let (qv, qdv, qddv) = (SVector::from(q), SVector::from(qd), SVector::from(qdd));
        let t = Slide.tool_point_acceleration(&qv, &qdv, &qddv);
        assert!(
            (t.total() - Slide.tool_acceleration(&qv, &qdv, &qddv).linear)
                .abs()
                .max()
                < 1e-12
        );
        let z = Slide.tool_to_base(&qv).rotation * Vector3::z();
        assert!((t.relative - qdd[2] * z).norm() < 1e-14);
        let omega = Slide.tool_velocity(&qv, &qdv).angular;
        assert!((t.coriolis - 2.0 * omega.cross(&(qd[2] * z))).norm() < 1e-14);
        let last = chain.joint_factor(2);
        let point = |s: f64| {
            let x: Vec<f64> = (0..3)
                .map(|i| q[i] + s * qd[i] + 0.5 * s * s * qdd[i])
                .collect();
            compose_first(&chain, &[], &x, last).0.translation.vector
        };
        let h = 1e-4;
        let fd = (point(h) - 2.0 * point(0.0) + point(-h)) / (h * h);
        assert!((t.origin - fd).abs().max() < 1e-5);
    }
}
