//! A quantity as straight-line code, the shape every code printer (Rust, C,
//! Python) writes out in its own syntax: its set-up ([`Setup`]: which sines
//! and cosines to compute, which inputs to read, the singularity guard), then
//! one temporary per shared node of the [`Dag`] in topological order, and the
//! outputs. The printers only spell these statements.

use crate::cse::{Dag, Id, Node};
use crate::derivation::Kinematics;
use crate::poly::Var;
use crate::quantity::Quantity;
use kinematics_spec::SingularFactor;

/// One statement of a program's set-up, in the order they are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Setup {
    /// The sine and/or cosine of angle `angle` (0-based), or of half of it
    /// for a half-angle quantity (the Euler parameters), bound to the names of `Var::Sin`
    /// and `Var::Cos` of that angle.
    Trig { angle: u8, sin: bool, cos: bool },
    /// Read symbol `v` from its input array ([`source`]).
    Input(Var),
    /// Stop with the singularity error when `|v|` is below the threshold;
    /// `v` is the symbol of `factor`.
    Guard { v: Var, factor: SingularFactor },
}

/// The straight-line program of one quantity.
pub struct Program {
    /// What it computes.
    pub quantity: Quantity,
    /// The shared expression graph.
    pub dag: Dag,
    /// One node per output, row-major for matrices.
    pub roots: Vec<Id>,
    /// For the rate maps, the singular factor to guard (`C2` or `S2`).
    pub guard: Option<Var>,
    factor: SingularFactor,
    live: Vec<bool>,
}

impl Setup {
    /// For [`Setup::Trig`], the symbols it binds with the function computing
    /// each (`"sin"`, `"cos"`), for printers that call them one by one.
    pub fn trig_calls(self) -> impl Iterator<Item = (Var, &'static str)> {
        let (angle, sin, cos) = match self {
            Setup::Trig { angle, sin, cos } => (angle, sin, cos),
            Setup::Input(_) | Setup::Guard { .. } => (0, false, false),
        };
        [(sin, Var::Sin(angle), "sin"), (cos, Var::Cos(angle), "cos")]
            .into_iter()
            .filter_map(|(on, v, f)| on.then_some((v, f)))
    }
}

impl Program {
    /// Builds the program of `q` for the sequence of `k`.
    pub fn new(q: Quantity, k: &Kinematics) -> Program {
        let (dag, roots) = q.dag(k);
        let live = dag.live(&roots);
        let factor = k.sequence.singular_factor();
        let guard = q.is_fallible().then(|| Var::factor(factor));
        Program {
            quantity: q,
            dag,
            roots,
            guard,
            factor,
            live,
        }
    }

    /// Whether the program reads symbol `v`.
    pub fn uses(&self, v: Var) -> bool {
        self.dag
            .nodes()
            .iter()
            .enumerate()
            .any(|(i, n)| self.live[i] && *n == Node::Var(v))
            || self.guard == Some(v)
    }

    /// The rates, accelerations, ω and ω̇ components read, in order.
    pub fn inputs(&self) -> Vec<Var> {
        [
            Var::Rate as fn(u8) -> Var,
            Var::Accel,
            Var::Omega,
            Var::OmegaDot,
            Var::OmegaBase,
            Var::OmegaDotBase,
        ]
        .into_iter()
        .flat_map(|f| (0..3).map(f))
        .filter(|v| self.uses(*v))
        .collect()
    }

    /// The set-up statements: every sine and cosine used, angle by angle;
    /// the inputs read; then the guard, if the quantity has one.
    pub fn setup(&self) -> Vec<Setup> {
        let trig = (0..3u8).filter_map(|angle| {
            let (sin, cos) = (self.uses(Var::Sin(angle)), self.uses(Var::Cos(angle)));
            (sin || cos).then_some(Setup::Trig { angle, sin, cos })
        });
        let guard = self.guard.map(|v| Setup::Guard {
            v,
            factor: self.factor,
        });
        trig.chain(self.inputs().into_iter().map(Setup::Input))
            .chain(guard)
            .collect()
    }

    /// The operations to bind, children first: every live node that is not a
    /// symbol or a constant.
    pub fn steps(&self) -> Vec<(Id, Node)> {
        self.dag
            .nodes()
            .iter()
            .enumerate()
            .filter(|(i, n)| self.live[*i] && !matches!(n, Node::Var(_) | Node::Int(_)))
            .map(|(i, n)| (Id(i), *n))
            .collect()
    }
}

impl Program {
    /// How the C and Python printers name node `id`: a symbol by [`name`], a
    /// constant as a float literal, an operation by its temporary `tN`.
    pub fn operand(&self, id: Id) -> String {
        match self.dag.node(id) {
            Node::Var(v) => name(v),
            Node::Int(k) => format!("{k}.0"),
            _ => format!("t{}", id.0),
        }
    }

    /// Node `id` in the infix syntax C and Python share: `a * b`, `1.0 / a`.
    pub fn infix(&self, id: Id) -> String {
        let o = |id| self.operand(id);
        match self.dag.node(id) {
            Node::Recip(a) => format!("1.0 / {}", o(a)),
            Node::Neg(a) => format!("-{}", o(a)),
            Node::Add(a, b) => format!("{} + {}", o(a), o(b)),
            Node::Sub(a, b) => format!("{} - {}", o(a), o(b)),
            Node::Mul(a, b) => format!("{} * {}", o(a), o(b)),
            Node::Var(_) | Node::Int(_) => o(id),
        }
    }
}

/// The conventional name of a symbol in generated code: `s1`, `c2`, `r3`
/// (rate), `a1` (acceleration), `w2` (ω component, body or base: a program
/// reads only one of the two).
pub fn name(v: Var) -> String {
    let k = v.index() + 1;
    match v {
        Var::Sin(_) => format!("s{k}"),
        Var::Cos(_) => format!("c{k}"),
        Var::Rate(_) => format!("r{k}"),
        Var::Accel(_) => format!("a{k}"),
        Var::Omega(_) | Var::OmegaBase(_) => format!("w{k}"),
        Var::OmegaDot(_) | Var::OmegaDotBase(_) => format!("wd{k}"),
    }
}

/// The name of the input array a symbol is read from, and its index.
pub fn source(v: Var) -> (&'static str, usize) {
    let array = match v {
        Var::Sin(_) | Var::Cos(_) => "angles",
        Var::Rate(_) => "rates",
        Var::Accel(_) => "accels",
        Var::Omega(_) | Var::OmegaBase(_) => "omega",
        Var::OmegaDot(_) | Var::OmegaDotBase(_) => "omega_dot",
    };
    (array, usize::from(v.index()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinematics_spec::Frame;
    use kinematics_spec::Spec;

    #[test]
    fn body_321_omega_body_needs_no_theta1() {
        let k = crate::derivation::derive(&Spec::new([3, 2, 1], Frame::Body).unwrap());
        let p = Program::new(Quantity::OmegaBody, &k);
        assert!(!p.uses(Var::Sin(0)) && !p.uses(Var::Cos(0)));
        assert!(p.uses(Var::Sin(1)) && p.uses(Var::Cos(2)));
        assert_eq!(p.inputs(), vec![Var::Rate(0), Var::Rate(1), Var::Rate(2)]);
        assert_eq!(p.guard, None);
        let r = Program::new(Quantity::RatesFromOmegaBody, &k);
        assert_eq!(r.guard, Some(Var::Cos(1)));
        assert_eq!(
            r.setup(),
            [
                Setup::Trig {
                    angle: 1,
                    sin: true,
                    cos: true
                },
                Setup::Trig {
                    angle: 2,
                    sin: true,
                    cos: true
                },
                Setup::Input(Var::Omega(0)),
                Setup::Input(Var::Omega(1)),
                Setup::Input(Var::Omega(2)),
                Setup::Guard {
                    v: Var::Cos(1),
                    factor: SingularFactor::CosTheta2
                },
            ]
        );
        let q = Program::new(Quantity::RatesFromOmegaBase, &k);
        assert!(q.inputs().iter().all(|v| matches!(v, Var::OmegaBase(_))));
        let s = crate::derivation::derive(&Spec::new([3, 1, 3], Frame::Space).unwrap());
        let a = Program::new(Quantity::AccelsFromOmegaDotBase, &s);
        assert_eq!(a.guard, Some(Var::Sin(1)));
        assert_eq!(
            r.steps()
                .iter()
                .filter(|(_, n)| matches!(n, Node::Recip(_)))
                .count(),
            1
        );
    }
}
