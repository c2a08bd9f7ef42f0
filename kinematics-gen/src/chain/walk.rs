//! One pass over a chain's factors, in the components of the frame they
//! start from, and the vector algebra on graph nodes it is built of: what
//! the derivation and the singular factors both walk.
//!
//! Consecutive rotations about one axis are kept pending and added as
//! angles, whatever translations stand between them: `Rz(q2) Tx(a2) Rz(q3)`
//! rotates by `q2 + q3`, whose sine and cosine are the symbols `S23`, `C23`
//! of the textbooks, and the translation is carried through the pending
//! rotation alone (`p += M · Rz(q2) · (a2, 0, 0)`).

use super::expr::{Graph, Id, Sym};
use crate::poly::Index;
use kinematics_spec::chain::{Constant, Factor, Joint, Motion, Value};

/// A 3×3 matrix of nodes, row-major.
pub type Mat = [[Id; 3]; 3];
/// A 3-vector of nodes.
pub type Vec3 = [Id; 3];

/// A pose: rotation (body components to base components) and origin.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Pose {
    pub rotation: Mat,
    pub origin: Vec3,
}

impl Pose {
    /// Its twelve values, in the order every printer reads them: the
    /// rotation row by row, then the origin.
    pub fn roots(&self) -> Vec<Id> {
        let mut v: Vec<Id> = self.rotation.iter().flatten().copied().collect();
        v.extend(self.origin);
        v
    }
}

/// A rotation waiting to be multiplied in: about `axis`, by the sum of
/// `joints` and `constant`.
pub(crate) struct Pending {
    axis: usize,
    joints: Vec<(Index, bool)>,
    constant: Constant,
}

/// One joint's axis and a point on it, in base components, as the column
/// construction needs them.
pub(crate) struct Axis {
    pub joint: Joint,
    pub negated: bool,
    pub z: Vec3,
    /// The number of translations before the joint: its point `o` is the sum
    /// of those, and `p − o` the sum of the rest, so the two never cancel
    /// as `x − (x + y)`.
    pub at: usize,
}

pub(crate) fn identity(g: &mut Graph) -> Mat {
    let (zero, one) = (g.constant(0.0), g.constant(1.0));
    let mut m = [[zero; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        row[i] = one;
    }
    m
}

pub(crate) fn mat_mul(g: &mut Graph, a: &Mat, b: &Mat) -> Mat {
    let mut out = a.to_owned();
    for i in 0..3 {
        for j in 0..3 {
            let mut acc = g.constant(0.0);
            for k in 0..3 {
                let p = g.mul(a[i][k], b[k][j]);
                acc = g.add(acc, p);
            }
            out[i][j] = acc;
        }
    }
    out
}

pub(crate) fn mat_vec(g: &mut Graph, a: &Mat, v: &Vec3) -> Vec3 {
    let mut out = *v;
    for i in 0..3 {
        let mut acc = g.constant(0.0);
        for k in 0..3 {
            let p = g.mul(a[i][k], v[k]);
            acc = g.add(acc, p);
        }
        out[i] = acc;
    }
    out
}

pub(crate) fn transpose_vec(g: &mut Graph, a: &Mat, v: &Vec3) -> Vec3 {
    let t = [0, 1, 2].map(|i| [0, 1, 2].map(|j| a[j][i]));
    mat_vec(g, &t, v)
}

pub(crate) fn cross(g: &mut Graph, a: &Vec3, b: &Vec3) -> Vec3 {
    let term = |g: &mut Graph, i: usize, j: usize| {
        let x = g.mul(a[i], b[j]);
        let y = g.mul(a[j], b[i]);
        g.sub(x, y)
    };
    [term(g, 1, 2), term(g, 2, 0), term(g, 0, 1)]
}

pub(crate) fn add3(g: &mut Graph, a: &Vec3, b: &Vec3) -> Vec3 {
    [0, 1, 2].map(|i| g.add(a[i], b[i]))
}

pub(crate) fn sub3(g: &mut Graph, a: &Vec3, b: &Vec3) -> Vec3 {
    [0, 1, 2].map(|i| g.sub(a[i], b[i]))
}

pub(crate) fn scale3(g: &mut Graph, s: Id, a: &Vec3) -> Vec3 {
    [0, 1, 2].map(|i| g.mul(s, a[i]))
}

pub(crate) fn zero3(g: &mut Graph) -> Vec3 {
    [g.constant(0.0); 3]
}

/// The matrix of a rotation about coordinate axis `axis` with sine `s` and
/// cosine `c`, active (body components to base components).
pub(crate) fn axis_rotation(g: &mut Graph, axis: usize, s: Id, c: Id) -> Mat {
    let (zero, one) = (g.constant(0.0), g.constant(1.0));
    let ns = g.neg(s);
    match axis {
        0 => [[one, zero, zero], [zero, c, ns], [zero, s, c]],
        1 => [[c, zero, s], [zero, one, zero], [ns, zero, c]],
        _ => [[c, ns, zero], [s, c, zero], [zero, zero, one]],
    }
}

/// The sine and cosine of a constant angle: exact for the multiples of 30°
/// and 45° written in degrees.
pub(crate) fn constant_sin_cos(c: &Constant) -> (f64, f64) {
    c.exact_sin_cos().unwrap_or_else(|| {
        let (s, c) = c.radians().sin_cos();
        (s, c)
    })
}

/// The sine and cosine of a sum of joint angles: `Sk`, `Ck` for one joint
/// (negated for `-qk`), the sum's own symbols for several.
pub(crate) fn joints_sin_cos(g: &mut Graph, joints: &[(Index, bool)]) -> (Id, Id) {
    match joints {
        [] => (g.constant(0.0), g.constant(1.0)),
        [(k, negated)] => {
            let s = g.sym(Sym::Sin(*k));
            let s = if *negated { g.neg(s) } else { s };
            (s, g.sym(Sym::Cos(*k)))
        }
        _ => g.sum(joints),
    }
}

/// sin and cos of `a + b` from those of `a` and `b`.
pub(crate) fn angle_sum(g: &mut Graph, (sa, ca): (Id, Id), (sb, cb): (Id, Id)) -> (Id, Id) {
    let (x, y) = (g.mul(sa, cb), g.mul(ca, sb));
    let s = g.add(x, y);
    let (x, y) = (g.mul(ca, cb), g.mul(sa, sb));
    (s, g.sub(x, y))
}

pub(crate) fn pending_matrix(g: &mut Graph, p: &Pending) -> Mat {
    let joints = joints_sin_cos(g, &p.joints);
    let (s, c) = if p.constant.is_zero() {
        joints
    } else {
        let (cs, cc) = constant_sin_cos(&p.constant);
        let constant = (g.constant(cs), g.constant(cc));
        angle_sum(g, joints, constant)
    };
    axis_rotation(g, p.axis, s, c)
}

/// The node of a translation's value: `±qk + Σ ±dimension + constant`.
pub(crate) fn length(g: &mut Graph, v: &Value) -> Id {
    let mut acc = g.constant(v.constant.plain);
    for &(d, negated) in &v.dimensions {
        let x = g.sym(Sym::Dim(
            u16::try_from(d).expect("fewer than 65 536 dimensions"),
        ));
        acc = if negated {
            g.sub(acc, x)
        } else {
            g.add(acc, x)
        };
    }
    if let Some(j) = v.joint {
        let q = g.sym(Sym::Q(Index::new(j.index)));
        acc = if j.negated {
            g.sub(acc, q)
        } else {
            g.add(q, acc)
        };
    }
    acc
}

/// One pass over factors: each joint's axis, the translations, the link
/// frames and the final pose, in the components of the frame the factors
/// start from.
pub(crate) struct Walk {
    pub axes: Vec<Axis>,
    /// Each translation as a vector, in order.
    pub steps: Vec<Vec3>,
    /// Each translation's unit direction.
    pub directions: Vec<Vec3>,
    pub links: Vec<Pose>,
    pub tool: Pose,
}

impl Walk {
    /// The sum of translations `from..to`: the vector between two points of
    /// the chain, built from the factors between them so that nothing cancels.
    pub fn between(&self, g: &mut Graph, from: usize, to: usize) -> Vec3 {
        let mut acc = zero3(g);
        for step in &self.steps[from..to] {
            acc = add3(g, &acc, step);
        }
        acc
    }
}

/// Walks `factors` from the identity; a link frame is recorded after each
/// count of factors in `link_ends`.
pub(crate) fn walk(g: &mut Graph, factors: &[Factor], link_ends: &[usize]) -> Walk {
    let mut m = identity(g);
    let mut p = zero3(g);
    let mut steps: Vec<Vec3> = Vec::new();
    let mut directions: Vec<Vec3> = Vec::new();
    let mut pending: Option<Pending> = None;
    let mut axes: Vec<Axis> = Vec::new();
    let mut links = Vec::new();
    let current = |g: &mut Graph, m: &Mat, pending: &Option<Pending>| match pending {
        Some(pend) => {
            let r = pending_matrix(g, pend);
            mat_mul(g, m, &r)
        }
        None => *m,
    };
    for (i, f) in factors.iter().enumerate() {
        match f.motion {
            Motion::Rotation => {
                if pending.as_ref().is_some_and(|pend| pend.axis != f.axis) {
                    m = current(g, &m, &pending);
                    pending = None;
                }
                let pend = pending.get_or_insert_with(|| Pending {
                    axis: f.axis,
                    joints: Vec::new(),
                    constant: Constant::default(),
                });
                if let Some(j) = f.value.joint {
                    axes.push(Axis {
                        joint: Joint::Revolute,
                        negated: j.negated,
                        z: [0, 1, 2].map(|r| m[r][f.axis]),
                        at: steps.len(),
                    });
                    pend.joints.push((Index::new(j.index), j.negated));
                }
                pend.constant.plain += f.value.constant.plain;
                pend.constant.degrees += f.value.constant.degrees;
            }
            Motion::Translation => {
                let r = current(g, &m, &pending);
                let z = [0, 1, 2].map(|row| r[row][f.axis]);
                let d = length(g, &f.value);
                let step = scale3(g, d, &z);
                if let Some(j) = f.value.joint {
                    axes.push(Axis {
                        joint: Joint::Prismatic,
                        negated: j.negated,
                        z,
                        at: steps.len(),
                    });
                }
                p = add3(g, &p, &step);
                steps.push(step);
                directions.push(z);
            }
        }
        if link_ends.contains(&(i + 1)) {
            let rotation = current(g, &m, &pending);
            links.push(Pose {
                rotation,
                origin: p,
            });
        }
    }
    let tool = Pose {
        rotation: current(g, &m, &pending),
        origin: p,
    };
    Walk {
        axes,
        steps,
        directions,
        links,
        tool,
    }
}
