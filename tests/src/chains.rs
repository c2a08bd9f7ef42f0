//! An independent reference for chains: the pose as the numeric product of
//! the elementary transforms (nalgebra's own rotations and translations),
//! the Jacobian by the column construction over those numeric frames and by
//! central differences, J̇ by central differences of a Jacobian. Only the
//! parsed chain (the language's definition) is shared with the engine.

use kinematics::spec::chain::{Chain, Joint, Motion};
/// A pose with each joint's axis and a point on it, in base components.
pub type Composed = (Isometry3<f64>, Vec<(Vector3<f64>, Vector3<f64>)>);

use nalgebra::{DMatrix, DVector, Isometry3, Matrix3, Rotation3, Translation3, Vector3};

/// The pose of the tool, and each joint's axis and a point on it, by numeric
/// composition; `dims` gives the named dimensions in the chain's order.
pub fn compose(chain: &Chain, dims: &[f64], q: &[f64]) -> Composed {
    compose_first(chain, dims, q, chain.factors().len())
}

/// [`compose`] of the first `count` factors only: the frame that stands
/// after them.
pub fn compose_first(chain: &Chain, dims: &[f64], q: &[f64], count: usize) -> Composed {
    let mut pose = Isometry3::identity();
    let mut axes = Vec::new();
    for f in &chain.factors()[..count] {
        let v = &f.value;
        let mut x = v.constant.radians();
        for &(d, neg) in &v.dimensions {
            x += if neg { -dims[d] } else { dims[d] };
        }
        if let Some(j) = v.joint {
            let z = pose.rotation * Vector3::ith(f.axis, 1.0);
            axes.push((z, pose.translation.vector));
            x += if j.negated { -q[j.index] } else { q[j.index] };
        }
        let step = match f.motion {
            Motion::Rotation => Isometry3::from_parts(
                Translation3::identity(),
                nalgebra::UnitQuaternion::from_axis_angle(&Vector3::ith_axis(f.axis), x),
            ),
            Motion::Translation => Isometry3::from_parts(
                Translation3::from(Vector3::ith(f.axis, x)),
                nalgebra::UnitQuaternion::identity(),
            ),
        };
        pose *= step;
    }
    (pose, axes)
}

/// The geometric Jacobian in base components, rows (v, ω), by the column
/// construction over the numerically composed frames.
pub fn columns(chain: &Chain, dims: &[f64], q: &[f64]) -> DMatrix<f64> {
    let (pose, axes) = compose(chain, dims, q);
    let p = pose.translation.vector;
    let mut j = DMatrix::zeros(6, chain.dof());
    for (k, (z, o)) in axes.iter().enumerate() {
        let f = &chain.factors()[chain.joint_factor(k)];
        let s = if f.value.joint.unwrap().negated {
            -1.0
        } else {
            1.0
        };
        let (v, w) = match chain.joints()[k] {
            Joint::Revolute => (z.cross(&(p - o)), *z),
            Joint::Prismatic => (*z, Vector3::zeros()),
        };
        for i in 0..3 {
            j[(i, k)] = s * v[i];
            j[(i + 3, k)] = s * w[i];
        }
    }
    j
}

/// The Jacobian by central differences of the composed pose: the linear rows
/// from the tool origin, the angular rows from `vee(Ṙ Rᵀ)`.
pub fn differences(chain: &Chain, dims: &[f64], q: &[f64], h: f64) -> DMatrix<f64> {
    let mut j = DMatrix::zeros(6, chain.dof());
    let (pose, _) = compose(chain, dims, q);
    let r: Matrix3<f64> = *pose.rotation.to_rotation_matrix().matrix();
    for k in 0..chain.dof() {
        let at = |d: f64| {
            let mut x = q.to_vec();
            x[k] += d;
            compose(chain, dims, &x).0
        };
        let (plus, minus) = (at(h), at(-h));
        let v = (plus.translation.vector - minus.translation.vector) / (2.0 * h);
        let rd = (plus.rotation.to_rotation_matrix().matrix()
            - minus.rotation.to_rotation_matrix().matrix())
            / (2.0 * h);
        let s = rd * r.transpose();
        let w = Vector3::new(
            s[(2, 1)] - s[(1, 2)],
            s[(0, 2)] - s[(2, 0)],
            s[(1, 0)] - s[(0, 1)],
        ) / 2.0;
        for i in 0..3 {
            j[(i, k)] = v[i];
            j[(i + 3, k)] = w[i];
        }
    }
    j
}

/// J̇ by central differences of `jacobian` along the joint rates `qd`.
pub fn jacobian_rate(
    jacobian: &dyn Fn(&[f64]) -> DMatrix<f64>,
    q: &[f64],
    qd: &[f64],
    h: f64,
) -> DMatrix<f64> {
    let shift = |d: f64| -> Vec<f64> { q.iter().zip(qd).map(|(a, b)| a + d * b).collect() };
    (jacobian(&shift(h)) - jacobian(&shift(-h))) / (2.0 * h)
}

/// The rotation part as a matrix.
pub fn rotation(pose: &Isometry3<f64>) -> Rotation3<f64> {
    pose.rotation.to_rotation_matrix()
}

/// The largest absolute difference of two matrices.
pub fn max_diff(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).abs().max()
}

/// A vector as a slice-friendly `DVector`.
pub fn dvec(x: &[f64]) -> DVector<f64> {
    DVector::from_column_slice(x)
}
