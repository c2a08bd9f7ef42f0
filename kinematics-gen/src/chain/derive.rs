//! The derivation of a chain: its pose, the pose of every link, both
//! Jacobians, J̇ and the tool's velocity and acceleration, as nodes of one
//! [`Graph`], so that every method shares what it can with the others.
//!
//! The pose is one walk over the factors ([`walk`](mod@super::walk)) (which adds pending rotations
//! about one axis as angle sums: `S23`, `C23`).
//!
//! The Jacobian is the column construction: for a revolute joint with unit
//! axis `z` through the point `o` (base components), `(z × (p − o), z)`; for
//! a prismatic one `(z, 0)`; rows `(v, ω)`, `p` the tool's origin. J̇ is its
//! time derivative column by column: `ż = ω⁻ × z`, where `ω⁻` is the angular
//! velocity of the link the axis is fixed in, and `ȯ` the velocity of the
//! point `o` of that link, both from a forward pass over the joints.

use super::expr::{Graph, Id, Sym};
use super::walk::{
    Axis, Pose, Vec3, Walk, add3, angle_sum, cross, joints_sin_cos, scale3, sub3, transpose_vec,
    walk, zero3,
};
use crate::poly::Index;
use kinematics_spec::chain::{Chain, Joint};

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

/// A Jacobian's columns one after the other, six values each: the order
/// every printer reads them.
pub fn columns(cols: &[[Id; 6]]) -> Vec<Id> {
    cols.iter().flatten().copied().collect()
}

impl ChainKinematics {
    /// Each factor of det J as its condition, `"wrist: −S5 = 0"` (empty
    /// where det J does not factor): the text of `SINGULAR_FACTORS`.
    pub fn singular_conditions(&self) -> Vec<String> {
        let super::singular::Singular::Factors(factors) = &self.singular else {
            return Vec::new();
        };
        factors
            .iter()
            .map(|f| {
                let value = super::expr::Infix {
                    graph: &self.graph,
                    id: f.value,
                    dims: self.chain.dimensions(),
                    latex: false,
                };
                format!("{}: {value} = 0", f.name)
            })
            .collect()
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
        tool: *tool,
        links: links.clone(),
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
