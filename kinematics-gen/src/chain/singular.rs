//! The singular configurations of a six-joint chain as factors of det J.
//!
//! An arm with a spherical wrist (the last three axes revolute and through
//! one point, the wrist centre) decouples there: with the wrist centre as
//! the reference point, J is block-triangular, `[[A, 0], [B, C]]`, and moving
//! the reference point to the tool multiplies J by a matrix of determinant 1,
//! so `det J = det A · det C`. `det C = z4 · (z5 × z6)` is the wrist factor;
//! `A`'s columns are `z × (w − o)` (revolute) or `z` (prismatic) for the
//! first three joints, `w` the wrist centre. Where axes 2 and 3 are parallel
//! (the PUMA, most anthropomorphic arms), `(z × a) × (z × b) = z (z · (a × b))`
//! splits `det A` again, into the shoulder factor `(z1 × r1) · z2` and the
//! elbow factor `z2 · (l23 × r3)`, `l23` the link from axis 2 to axis 3.
//!
//! A determinant does not change when its vectors are written in another
//! frame, so each factor is written in the frame right after the first
//! joint it involves (after joint 4 for the wrist, 1 for the shoulder, 2 for
//! the elbow): that joint's angle drops out, and the factors come out as the
//! textbooks print them (`S5`, `a2C2 + a3C23 − d4S23`).
//!
//! The wrist is recognised numerically (one of the last three joints'
//! points lies on all three axes, within 1e-9 of the chain's size, at three
//! pseudorandom configurations, SplitMix64's streams 0, 1 and 2), the
//! factorisation is then exact. A six-joint chain without a spherical wrist
//! is reported as not factoring, rather than given as an unreadable
//! polynomial; so is a wrist whose axes meet at none of its three joints'
//! points (each frame moved along its own axis, away from the centre),
//! which this search does not find.

use super::expr::{Graph, Id, Sym};
use super::walk::{Vec3, Walk, cross, walk};
use kinematics_spec::chain::{Chain, Joint};

/// One factor of det J.
#[derive(Clone, Debug)]
pub struct SingularFactor {
    /// `wrist`, `shoulder`, `elbow` or `arm` (det A where it does not split).
    pub name: &'static str,
    /// Its value.
    pub value: Id,
    /// How many lengths it is the product of: the threshold of
    /// `is_singular` scales with the chain's size to this power.
    pub degree: i32,
}

/// What the chain's singularities are.
#[derive(Clone, Debug)]
pub enum Singular {
    /// det J is the product of these (up to sign).
    Factors(Vec<SingularFactor>),
    /// Six joints, but no structure the factorisation uses: why.
    Unfactored(&'static str),
    /// Not six joints: J is not square.
    NotSquare,
}

fn dot(g: &mut Graph, a: &Vec3, b: &Vec3) -> Id {
    let mut acc = g.constant(0.0);
    for i in 0..3 {
        let p = g.mul(a[i], b[i]);
        acc = g.add(acc, p);
    }
    acc
}

fn unit(g: &mut Graph, axis: usize) -> Vec3 {
    let (zero, one) = (g.constant(0.0), g.constant(1.0));
    let mut v = [zero; 3];
    v[axis] = one;
    v
}

/// A point of the chain in the walk's frame: the sum of the first `at`
/// translations.
fn point(g: &mut Graph, w: &Walk, at: usize) -> Vec3 {
    w.between(g, 0, at)
}

/// The `n`-th output (from 1) of SplitMix64 seeded with `seed` (Steele, Lea
/// and Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014;
/// Vigna's `splitmix64.c`): the Weyl sequence `seed + n·γ`, `γ` the golden
/// ratio's 64-bit fraction, through the generator's finaliser. Four lines
/// with published outputs to pin them, where a random-number crate would
/// be a dependency of every build that expands a macro, for a dozen values.
fn splitmix64(seed: u64, n: u64) -> u64 {
    let mut z = seed.wrapping_add(n.wrapping_mul(0x9e37_79b9_7f4a_7c15));
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// A value in [0, 1) for symbol `k` of kind `kind` (1 angle, 2 joint
/// variable, 3 length) at configuration `seed`: output `3k + kind` of its
/// stream, to 53 bits.
fn uniform(seed: u64, kind: u64, k: usize) -> f64 {
    (splitmix64(seed, 3 * k as u64 + kind) >> 11) as f64 / (1u64 << 53) as f64
}

/// Angle `k` at configuration `seed`, in (−3, 3).
fn angle(seed: u64, k: usize) -> f64 {
    uniform(seed, 1, k) * 6.0 - 3.0
}

/// Values of the symbols at a pseudorandom configuration, for the numeric
/// test of the wrist: angles in (−3, 3), lengths and prismatic variables in
/// (0.5, 1.5), rates and accelerations zero.
fn sample(g: &Graph, seed: u64) -> impl Fn(Sym) -> f64 + '_ {
    move |s| match s {
        Sym::Sin(j) => angle(seed, j.get()).sin(),
        Sym::Cos(j) => angle(seed, j.get()).cos(),
        Sym::SinSum(n) | Sym::CosSum(n) => {
            let a: f64 = g.sums()[usize::from(n)]
                .iter()
                .map(|(j, neg)| {
                    if *neg {
                        -angle(seed, j.get())
                    } else {
                        angle(seed, j.get())
                    }
                })
                .sum();
            if matches!(s, Sym::SinSum(_)) {
                a.sin()
            } else {
                a.cos()
            }
        }
        Sym::Q(j) => 0.5 + uniform(seed, 2, j.get()),
        Sym::Dim(d) => 0.5 + uniform(seed, 3, usize::from(d)),
        Sym::Rate(_) | Sym::Accel(_) => 0.0,
    }
}

/// Which of the wrist's three joint points is the wrist centre (on all three
/// axes at every sampled configuration), as an index among `w.axes`.
fn wrist_centre(g: &mut Graph, w: &Walk) -> Option<usize> {
    let n = w.axes.len();
    let wrist = &w.axes[n - 3..];
    let candidates: Vec<(usize, Vec3)> = (n - 3..n)
        .map(|i| {
            let o = point(g, w, w.axes[i].at);
            (i, o)
        })
        .collect();
    let lines: Vec<(Vec3, Vec3)> = wrist
        .iter()
        .map(|a| {
            let o = point(g, w, a.at);
            (o, a.z)
        })
        .collect();
    candidates.into_iter().find_map(|(i, x)| {
        let on_every_line = (0..3u64).all(|seed| {
            let env = sample(g, seed);
            let eval = |v: &Vec3| v.map(|c| g.eval(c, &env));
            let xv = eval(&x);
            let size: f64 = 1.0 + xv.iter().map(|c| c.abs()).sum::<f64>();
            lines.iter().all(|(o, z)| {
                let (ov, zv) = (eval(o), eval(z));
                let d = [xv[0] - ov[0], xv[1] - ov[1], xv[2] - ov[2]];
                let c = [
                    d[1] * zv[2] - d[2] * zv[1],
                    d[2] * zv[0] - d[0] * zv[2],
                    d[0] * zv[1] - d[1] * zv[0],
                ];
                c.iter().map(|x| x.abs()).fold(0.0, f64::max) < 1e-9 * size
            })
        });
        on_every_line.then_some(i)
    })
}

/// The factors of det J for `chain`, whose base-frame walk is `base`, up to
/// sign (a negated joint variable flips a column, not a zero).
pub(crate) fn factors(g: &mut Graph, chain: &Chain, base: &Walk) -> Singular {
    if chain.dof() != 6 {
        return Singular::NotSquare;
    }
    let joints = chain.joints();
    if joints[3..].iter().any(|j| *j != Joint::Revolute) {
        return Singular::Unfactored(
            "the last three joints are not all revolute: no spherical wrist",
        );
    }
    let Some(centre) = wrist_centre(g, base) else {
        return Singular::Unfactored(
            "none of the last three joints' points is on all three of their axes: \
             no spherical wrist found",
        );
    };
    // The walk from just after joint k's factor, and where the wrist centre
    // is among its translations: joint k's own axis is its factor's
    // coordinate axis there, and (revolute) its point the origin.
    let after = |g: &mut Graph, k: usize| -> (Walk, usize) {
        let start = chain.joint_factor(k) + 1;
        let skipped = base.axes[k].at + usize::from(joints[k] == Joint::Prismatic);
        let w = walk(g, &chain.factors()[start..], &[]);
        (w, base.axes[centre].at - skipped)
    };
    let axis_of = |k: usize| chain.factors()[chain.joint_factor(k)].axis;
    // The wrist, in the frame after joint 4: z4 · (z5 × z6).
    let (w4, _) = after(g, 3);
    let z4 = unit(g, axis_of(3));
    let z56 = cross(g, &w4.axes[0].z, &w4.axes[1].z);
    let wrist = SingularFactor {
        name: "wrist",
        value: dot(g, &z4, &z56),
        degree: 0,
    };
    // The arm, in the frame after joint 1: A's columns at the centre.
    let (w1, centre1) = after(g, 0);
    let column = |g: &mut Graph, k: usize, z: Vec3, at: usize| -> Vec3 {
        match joints[k] {
            Joint::Revolute => {
                let r = w1.between(g, at, centre1);
                cross(g, &z, &r)
            }
            Joint::Prismatic => z,
        }
    };
    let z1 = unit(g, axis_of(0));
    let c1 = column(g, 0, z1, 0);
    let (a2, a3) = (&w1.axes[0], &w1.axes[1]);
    let parallel = joints[1] == Joint::Revolute && joints[2] == Joint::Revolute && a2.z == a3.z;
    if parallel {
        // Shoulder (z1 × r1) · z2, in the frame after joint 1; elbow
        // z2 · (l23 × r3), in the frame after joint 2.
        let shoulder = dot(g, &c1, &a2.z);
        let (w2, centre2) = after(g, 1);
        let z2 = unit(g, axis_of(1));
        let at3 = w2.axes[0].at;
        let l23 = w2.between(g, 0, at3);
        let r3 = w2.between(g, at3, centre2);
        let lr = cross(g, &l23, &r3);
        let elbow = dot(g, &z2, &lr);
        return Singular::Factors(vanishing(
            g,
            vec![
                wrist,
                SingularFactor {
                    name: "shoulder",
                    value: shoulder,
                    // (z1 × r1) · z2 is a length; z1 · z2 (prismatic) is not.
                    degree: i32::from(joints[0] == Joint::Revolute),
                },
                SingularFactor {
                    name: "elbow",
                    value: elbow,
                    degree: 2,
                },
            ],
        ));
    }
    let c2 = column(g, 1, a2.z, a2.at);
    let c3 = column(g, 2, a3.z, a3.at);
    let c23 = cross(g, &c2, &c3);
    let degree = joints[..3]
        .iter()
        .filter(|j| **j == Joint::Revolute)
        .count() as i32;
    let arm = dot(g, &c1, &c23);
    Singular::Factors(vanishing(
        g,
        vec![
            wrist,
            SingularFactor {
                name: "arm",
                value: arm,
                degree,
            },
        ],
    ))
}

/// The factors that can vanish: a non-zero constant (the shoulder of an arm
/// whose first joint slides along the second axis) never does and is left
/// out; a zero one (an axis through the wrist centre) stays, singular
/// everywhere.
fn vanishing(g: &Graph, factors: Vec<SingularFactor>) -> Vec<SingularFactor> {
    factors
        .into_iter()
        .filter(|f| g.value(f.value).is_none_or(|x| x == 0.0))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::Index;

    /// SplitMix64's published first outputs for seed 0 (the reference
    /// `splitmix64.c` and Java's `SplittableRandom`), and which symbol
    /// takes which: symbol `k` of kind `c` is output `3k + c`, mapped onto
    /// the documented range.
    #[test]
    fn the_configurations_come_from_splitmix64() {
        let first: [u64; 5] = [
            0xe220_a839_7b1d_cdaf,
            0x6e78_9e6a_a1b9_65f4,
            0x06c4_5d18_8009_454f,
            0xf88b_b8a8_724c_81ec,
            0x1b39_896a_51a8_749b,
        ];
        for (n, x) in (1..).zip(first) {
            assert_eq!(splitmix64(0, n), x, "output {n}");
        }
        let fraction = |x: u64| x as f64 / 2f64.powi(64);
        let g = Graph::default();
        let env = sample(&g, 0);
        let j = Index::new;
        let close = |a: f64, b: f64| assert!((a - b).abs() < 1e-12, "{a} {b}");
        close(env(Sym::Sin(j(0))), (6.0 * fraction(first[0]) - 3.0).sin());
        close(env(Sym::Q(j(0))), 0.5 + fraction(first[1]));
        close(env(Sym::Dim(0)), 0.5 + fraction(first[2]));
        close(env(Sym::Cos(j(1))), (6.0 * fraction(first[3]) - 3.0).cos());
        close(env(Sym::Q(j(1))), 0.5 + fraction(first[4]));
    }

    /// The wrist test's configurations hold what `sample` promises: angles
    /// in (−3, 3) with their sines and cosines, sums of angles, lengths in
    /// (0.5, 1.5), rates zero, and no two values alike across seeds, kinds
    /// and joints (a generator that collapsed them would test one special
    /// configuration three times).
    #[test]
    fn sampled_configurations_are_in_range_and_distinct() {
        let mut g = Graph::default();
        let j = Index::new;
        g.sum(&[(j(1), false), (j(2), true)]);
        let mut seen = Vec::new();
        for seed in 0..3 {
            let env = sample(&g, seed);
            for k in 0..8 {
                let angle = env(Sym::Sin(j(k))).atan2(env(Sym::Cos(j(k))));
                assert!(angle.abs() < 3.0, "{angle}");
                assert!((env(Sym::Sin(j(k))).hypot(env(Sym::Cos(j(k)))) - 1.0).abs() < 1e-12);
                let (q, d) = (env(Sym::Q(j(k))), env(Sym::Dim(k as u16)));
                assert!(
                    (0.5..1.5).contains(&q) && (0.5..1.5).contains(&d),
                    "{q} {d}"
                );
                assert_eq!(env(Sym::Rate(j(k))), 0.0);
                assert_eq!(env(Sym::Accel(j(k))), 0.0);
                seen.extend([angle, q, d]);
            }
            let a = |k| env(Sym::Sin(j(k))).atan2(env(Sym::Cos(j(k))));
            let sum = a(1) - a(2);
            assert!((env(Sym::SinSum(0)) - sum.sin()).abs() < 1e-12);
            assert!((env(Sym::CosSum(0)) - sum.cos()).abs() < 1e-12);
        }
        let n = seen.len();
        seen.sort_by(f64::total_cmp);
        seen.dedup();
        assert_eq!(seen.len(), n);
    }

    fn singular(chain: &str) -> Singular {
        crate::chain::derive::derive(&chain.parse().unwrap()).singular
    }

    /// Each factor's name and degree (the power of the chain's size that
    /// `is_singular`'s threshold scales with).
    fn names(chain: &str) -> Vec<(&'static str, i32)> {
        match singular(chain) {
            Singular::Factors(f) => f.iter().map(|f| (f.name, f.degree)).collect(),
            other => panic!("{chain}: {other:?}"),
        }
    }

    /// The wrist test is relative to the chain's size: it finds the wrist of
    /// a PUMA 560 written in micrometres, and of six axes through the base
    /// origin, where the wrist centre is the zero vector.
    #[test]
    fn the_wrist_is_found_at_any_scale() {
        assert_eq!(
            names(
                "MDH(theta=q1) MDH(alpha=-90°, theta=q2) MDH(a=431800, theta=q3, d=149100) \
                 MDH(alpha=-90°, a=-20300, theta=q4, d=433100) MDH(alpha=90°, theta=q5) \
                 MDH(alpha=-90°, theta=q6)"
            ),
            [("wrist", 0), ("shoulder", 1), ("elbow", 2)]
        );
        assert_eq!(
            names("Rz(q1) Ry(q2) Rx(q3) Rz(q4) Ry(q5) Rz(q6)"),
            [("wrist", 0), ("arm", 3)]
        );
    }

    /// The arm factor det A is a length for each revolute column `z × r`
    /// and none for a prismatic column `z`.
    #[test]
    fn the_arm_factor_is_a_length_per_revolute_joint() {
        assert_eq!(
            names("Rz(q1) Tz(0.4) Ry(q2) Tx(0.3) Rz(q3) Tx(0.25) Rz(q4) Ry(q5) Rz(q6)"),
            [("wrist", 0), ("arm", 3)]
        );
        assert_eq!(
            names("Rz(q1) Tz(0.4) Ry(q2) Tx(q3) Rz(q4) Ry(q5) Rz(q6)"),
            [("wrist", 0), ("arm", 2)]
        );
    }

    /// The centre is looked for among the wrist's own joint points. In the
    /// first chain the three axes meet 0.35 past joint 3 along its x axis,
    /// in the second at joint 3's point, and each wrist frame sits on its
    /// own axis away from the centre: the search finds none (not an earlier
    /// joint's point either), and the reason says so rather than that the
    /// axes do not meet. With joint 5's frame moved back onto the centre, it
    /// is found.
    #[test]
    fn a_wrist_centre_off_all_three_joint_points_is_not_found() {
        for arm in ["Tx(0.35) Tz(0.3)", "Tz(0.3)"] {
            let chain = format!(
                "Rz(q1) Ry(q2) Tx(0.4) Ry(q3) {arm} Rz(q4) Tz(-0.3) Ty(0.2) Ry(q5) Ty(-0.2) \
                 Tx(0.1) Rx(q6)"
            );
            match singular(&chain) {
                Singular::Unfactored(why) => assert_eq!(
                    why,
                    "none of the last three joints' points is on all three of their axes: \
                     no spherical wrist found",
                    "{chain}"
                ),
                other => panic!("{chain}: {other:?}"),
            }
        }
        assert_eq!(
            names("Rz(q1) Ry(q2) Tx(0.4) Ry(q3) Tx(0.35) Tz(0.3) Rz(q4) Tz(-0.3) Ry(q5) Rx(q6)"),
            [("wrist", 0), ("shoulder", 1), ("elbow", 2)]
        );
    }
}
