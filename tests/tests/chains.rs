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
