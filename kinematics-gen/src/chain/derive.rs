//! The derivation of a chain: its pose, the pose of every link, both
//! Jacobians, J̇ and the tool's velocity and acceleration, as nodes of one
//! [`Graph`], so that every method shares what it can with the others.
//!
//! The pose is built factor by factor, left to right. Consecutive rotations
//! about one axis are kept pending and added as angles, whatever translations
//! stand between them: `Rz(q2) Tx(a2) Rz(q3)` rotates by `q2 + q3`, whose sine
//! and cosine are the symbols `S23`, `C23` of the textbooks, and the
//! translation is carried through the pending rotation alone
//! (`p += M · Rz(q2) · (a2, 0, 0)`).
//!
//! The Jacobian is the column construction: for a revolute joint with unit
//! axis `z` through the point `o` (base components), `(z × (p − o), z)`; for
//! a prismatic one `(z, 0)`; rows `(v, ω)`, `p` the tool's origin. J̇ is its
//! time derivative column by column: `ż = ω⁻ × z`, where `ω⁻` is the angular
//! velocity of the link the axis is fixed in, and `ȯ` the velocity of the
//! point `o` of that link, both from a forward pass over the joints.

use super::expr::{Graph, Id, Sym};
use crate::poly::Index;
use kinematics_spec::chain::{Chain, Constant, Factor, Joint, Motion, Value};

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

/// Everything a chain provides, as nodes of [`ChainKinematics::graph`].
pub struct ChainKinematics {
    /// The chain.
    pub chain: Chain,
    /// The shared graph.
    pub graph: Graph,
    /// The tool's pose in base components: `tool_to_base`.
    pub tool: Pose,
    /// The pose of each link's frame ([`Chain::links`]).
    pub links: Vec<Pose>,
    /// `jacobian_base`, one column per joint, rows `(v, ω)`.
    pub jacobian_base: Vec<[Id; 6]>,
    /// `jacobian_tool`: the same in tool components.
    pub jacobian_tool: Vec<[Id; 6]>,
    /// `jacobian_base_dot`: the time derivative of `jacobian_base`.
    pub jacobian_base_dot: Vec<[Id; 6]>,
    /// The tool's velocity `(v, ω)` in base components: `J q̇`.
    pub velocity: [Id; 6],
    /// The tool's acceleration `(a, α)` in base components: `J q̈ + J̇ q̇`.
    pub acceleration: [Id; 6],
    /// The tool origin's acceleration term by term (reference 002, 7.64),
    /// relative to the link before the last joint: the acceleration of that
    /// link's point on the last axis, transverse, centripetal, Coriolis and
    /// relative terms, each in base components.
    pub point_acceleration: [Vec3; 5],
    /// Each angle sum's sine and cosine from the sines and cosines of
    /// smaller sums (`S23 = S2C3 + C2S3`), in the order of [`Graph::sums`].
    pub sum_definitions: Vec<(Id, Id)>,
    /// The singular configurations as factors of det J, where the chain has
    /// six joints.
    pub singular: super::singular::Singular,
}

/// A rotation waiting to be multiplied in: about `axis`, by the sum of
/// `joints` and `constant`.
struct Pending {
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

fn identity(g: &mut Graph) -> Mat {
    let (zero, one) = (g.constant(0.0), g.constant(1.0));
    let mut m = [[zero; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        row[i] = one;
    }
    m
}

fn mat_mul(g: &mut Graph, a: &Mat, b: &Mat) -> Mat {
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

fn mat_vec(g: &mut Graph, a: &Mat, v: &Vec3) -> Vec3 {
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

fn transpose_vec(g: &mut Graph, a: &Mat, v: &Vec3) -> Vec3 {
    let t = [0, 1, 2].map(|i| [0, 1, 2].map(|j| a[j][i]));
    mat_vec(g, &t, v)
}

fn cross(g: &mut Graph, a: &Vec3, b: &Vec3) -> Vec3 {
    let term = |g: &mut Graph, i: usize, j: usize| {
        let x = g.mul(a[i], b[j]);
        let y = g.mul(a[j], b[i]);
        g.sub(x, y)
    };
    [term(g, 1, 2), term(g, 2, 0), term(g, 0, 1)]
}

fn add3(g: &mut Graph, a: &Vec3, b: &Vec3) -> Vec3 {
    [0, 1, 2].map(|i| g.add(a[i], b[i]))
}

fn sub3(g: &mut Graph, a: &Vec3, b: &Vec3) -> Vec3 {
    [0, 1, 2].map(|i| g.sub(a[i], b[i]))
}

fn scale3(g: &mut Graph, s: Id, a: &Vec3) -> Vec3 {
    [0, 1, 2].map(|i| g.mul(s, a[i]))
}

fn zero3(g: &mut Graph) -> Vec3 {
    [g.constant(0.0); 3]
}

/// The matrix of a rotation about coordinate axis `axis` with sine `s` and
/// cosine `c`, active (body components to base components).
fn axis_rotation(g: &mut Graph, axis: usize, s: Id, c: Id) -> Mat {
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
fn constant_sin_cos(c: &Constant) -> (f64, f64) {
    c.exact_sin_cos().unwrap_or_else(|| {
        let (s, c) = c.radians().sin_cos();
        (s, c)
    })
}

/// The sine and cosine of a sum of joint angles: `Sk`, `Ck` for one joint
/// (negated for `-qk`), the sum's own symbols for several.
fn joints_sin_cos(g: &mut Graph, joints: &[(Index, bool)]) -> (Id, Id) {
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
fn angle_sum(g: &mut Graph, (sa, ca): (Id, Id), (sb, cb): (Id, Id)) -> (Id, Id) {
    let (x, y) = (g.mul(sa, cb), g.mul(ca, sb));
    let s = g.add(x, y);
    let (x, y) = (g.mul(ca, cb), g.mul(sa, sb));
    (s, g.sub(x, y))
}

fn pending_matrix(g: &mut Graph, p: &Pending) -> Mat {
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
fn length(g: &mut Graph, v: &Value) -> Id {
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

/// Derives everything `chain!` provides for `chain`.
pub fn derive(chain: &Chain) -> ChainKinematics {
    let mut g = Graph::default();
    let base = walk(&mut g, chain.factors(), chain.links());
    let Walk {
        axes,
        steps,
        directions,
        links,
        tool,
    } = &base;
    let (steps, directions, tool) = (steps.clone(), directions.clone(), *tool);
    let links = links.clone();
    let axes: &[Axis] = axes;
    let zero = g.constant(0.0);
    // From each translation to the tool: `p − o` of a joint after `at` of them.
    let mut to_tool = vec![[zero; 3]; steps.len() + 1];
    for i in (0..steps.len()).rev() {
        to_tool[i] = add3(&mut g, &steps[i], &to_tool[i + 1]);
    }
    let jacobian_base: Vec<[Id; 6]> = axes
        .iter()
        .map(|a| {
            let (v, w) = match a.joint {
                Joint::Revolute => {
                    // Translations along the joint's own axis right after it
                    // (a DH row's `d`) add nothing to `z × (p − o)`.
                    let mut from = a.at;
                    while from < steps.len() && directions[from] == a.z {
                        from += 1;
                    }
                    let r = to_tool[from];
                    (cross(&mut g, &a.z, &r), a.z)
                }
                Joint::Prismatic => (a.z, [zero; 3]),
            };
            signed(&mut g, a.negated, v, w)
        })
        .collect();
    let jacobian_tool = jacobian_base
        .iter()
        .map(|col| {
            let v = transpose_vec(&mut g, &tool.rotation, &[col[0], col[1], col[2]]);
            let w = transpose_vec(&mut g, &tool.rotation, &[col[3], col[4], col[5]]);
            [v[0], v[1], v[2], w[0], w[1], w[2]]
        })
        .collect();
    let rates: Vec<Id> = (0..axes.len())
        .map(|j| g.sym(Sym::Rate(Index::new(j))))
        .collect();
    let accels: Vec<Id> = (0..axes.len())
        .map(|j| g.sym(Sym::Accel(Index::new(j))))
        .collect();
    let velocity = combine(&mut g, &jacobian_base, &rates);
    let tool_v = [velocity[0], velocity[1], velocity[2]];
    // The forward pass: the angular velocity of the link each axis is fixed
    // in, and the velocity of the axis' point in that link.
    let mut omega = zero3(&mut g);
    let mut point_velocity = zero3(&mut g);
    let mut jacobian_base_dot = Vec::new();
    // The angular velocity of the link before the last joint.
    let mut omega_last = zero3(&mut g);
    for (j, a) in axes.iter().enumerate() {
        if j + 1 == axes.len() {
            omega_last = omega;
        }
        if j > 0 {
            let prev = &axes[j - 1];
            let mut lever = zero3(&mut g);
            for step in &steps[prev.at..a.at] {
                lever = add3(&mut g, &lever, step);
            }
            let carried = cross(&mut g, &omega, &lever);
            point_velocity = add3(&mut g, &point_velocity, &carried);
        }
        let z_dot = cross(&mut g, &omega, &a.z);
        let column = match a.joint {
            Joint::Revolute => {
                let r = to_tool[a.at];
                let x = cross(&mut g, &z_dot, &r);
                let rel = sub3(&mut g, &tool_v, &point_velocity);
                let y = cross(&mut g, &a.z, &rel);
                (add3(&mut g, &x, &y), z_dot)
            }
            Joint::Prismatic => (z_dot, [zero; 3]),
        };
        jacobian_base_dot.push(signed(&mut g, a.negated, column.0, column.1));
        // Into the next link: this joint's own motion.
        let col = jacobian_base[j];
        match a.joint {
            Joint::Revolute => {
                let w = scale3(&mut g, rates[j], &[col[3], col[4], col[5]]);
                omega = add3(&mut g, &omega, &w);
            }
            Joint::Prismatic => {
                let v = scale3(&mut g, rates[j], &[col[0], col[1], col[2]]);
                point_velocity = add3(&mut g, &point_velocity, &v);
            }
        }
    }
    let from_accels = combine(&mut g, &jacobian_base, &accels);
    let from_rates = combine(&mut g, &jacobian_base_dot, &rates);
    let acceleration = [0, 1, 2, 3, 4, 5].map(|i| g.add(from_accels[i], from_rates[i]));
    let point_acceleration = point_terms(
        &mut g,
        axes,
        &to_tool,
        &jacobian_base,
        &jacobian_base_dot,
        (&rates, &accels),
        omega_last,
        [acceleration[0], acceleration[1], acceleration[2]],
    );
    // Before the sums are defined: the factors' frames may add sums of their own.
    let singular = super::singular::factors(&mut g, chain, &base);
    let mut sum_definitions = Vec::new();
    let mut k = 0;
    while k < g.sums().len() {
        let sum = g.sums()[k].clone();
        let (last, init) = sum.split_last().expect("a sum has two joints or more");
        let a = joints_sin_cos(&mut g, init);
        let (s, c) = joints_sin_cos(&mut g, &[*last]);
        sum_definitions.push(angle_sum(&mut g, a, (s, c)));
        k += 1;
    }
    ChainKinematics {
        chain: chain.clone(),
        graph: g,
        tool,
        links,
        jacobian_base,
        jacobian_tool,
        jacobian_base_dot,
        velocity,
        acceleration,
        point_acceleration,
        sum_definitions,
        singular,
    }
}

/// (7.64) for the tool origin `p`, frame 1 the link before the last joint
/// `n`, `r = p − o` from that joint's point: the link's angular acceleration
/// `α` (the angular rows of the first n − 1 columns of `J q̈ + J̇ q̇`), the
/// transverse term `α × r`, centripetal `ω × (ω × r)`, Coriolis `2 ω × v`
/// with `v` the velocity joint n gives `p`, the relative term (joint n alone:
/// `q̈n z × r + q̇n² z × (z × r)`, or `q̈n z` when prismatic), and the
/// origin's acceleration, what the total leaves of them.
#[allow(clippy::too_many_arguments)]
fn point_terms(
    g: &mut Graph,
    axes: &[Axis],
    to_tool: &[Vec3],
    jacobian: &[[Id; 6]],
    jacobian_dot: &[[Id; 6]],
    (rates, accels): (&[Id], &[Id]),
    omega: Vec3,
    total: Vec3,
) -> [Vec3; 5] {
    let n = axes.len() - 1;
    let last = &axes[n];
    let lin = |c: &[Id; 6]| [c[0], c[1], c[2]];
    let ang = |c: &[Id; 6]| [c[3], c[4], c[5]];
    let mut alpha = zero3(g);
    for j in 0..n {
        let a = scale3(g, accels[j], &ang(&jacobian[j]));
        let b = scale3(g, rates[j], &ang(&jacobian_dot[j]));
        alpha = add3(g, &alpha, &a);
        alpha = add3(g, &alpha, &b);
    }
    let r = to_tool[last.at];
    let transverse = cross(g, &alpha, &r);
    let wr = cross(g, &omega, &r);
    let centripetal = cross(g, &omega, &wr);
    let v = scale3(g, rates[n], &lin(&jacobian[n]));
    let wv = cross(g, &omega, &v);
    let two = g.constant(2.0);
    let coriolis = scale3(g, two, &wv);
    let z = if last.negated {
        last.z.map(|x| g.neg(x))
    } else {
        last.z
    };
    let relative = match last.joint {
        Joint::Revolute => {
            let zr = cross(g, &z, &r);
            let zzr = cross(g, &z, &zr);
            let a = scale3(g, accels[n], &zr);
            let qd2 = g.mul(rates[n], rates[n]);
            let b = scale3(g, qd2, &zzr);
            add3(g, &a, &b)
        }
        Joint::Prismatic => scale3(g, accels[n], &z),
    };
    let mut origin = total;
    for term in [&transverse, &centripetal, &coriolis, &relative] {
        origin = sub3(g, &origin, term);
    }
    [origin, transverse, centripetal, coriolis, relative]
}

fn signed(g: &mut Graph, negated: bool, v: Vec3, w: Vec3) -> [Id; 6] {
    let col = [v[0], v[1], v[2], w[0], w[1], w[2]];
    if negated { col.map(|x| g.neg(x)) } else { col }
}

/// `Σ_j columns[j] · weights[j]`.
fn combine(g: &mut Graph, columns: &[[Id; 6]], weights: &[Id]) -> [Id; 6] {
    let mut acc = [g.constant(0.0); 6];
    for (col, w) in columns.iter().zip(weights) {
        for i in 0..6 {
            let p = g.mul(col[i], *w);
            acc[i] = g.add(acc[i], p);
        }
    }
    acc
}
