//! A quantity as straight-line code, the shape every code printer (Rust, C,
//! Python) writes out in its own syntax: which sines and cosines to compute,
//! which inputs to read, the singularity guard, then one temporary per shared
//! node of the [`Dag`] in topological order, and the outputs.

use crate::cse::{Dag, Id, Node};
use crate::{Kinematics, Quantity, Var};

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
    live: Vec<bool>,
}

impl Program {
    /// Builds the program of `q` for the sequence of `k`.
    pub fn new(q: Quantity, k: &Kinematics) -> Program {
        let (dag, roots) = q.dag(k);
        let live = dag.live(&roots);
        let guard = q.is_fallible().then(|| {
            if k.sequence.is_symmetric() {
                Var::Sin(1)
            } else {
                Var::Cos(1)
            }
        });
        Program {
            quantity: q,
            dag,
            roots,
            guard,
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
        ]
        .into_iter()
        .flat_map(|f| (0..3).map(f))
        .filter(|v| self.uses(*v))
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
/// (rate), `a1` (acceleration), `w2` (ω component).
pub fn name(v: Var) -> String {
    let k = v.index() + 1;
    match v {
        Var::Sin(_) => format!("s{k}"),
        Var::Cos(_) => format!("c{k}"),
        Var::Rate(_) => format!("r{k}"),
        Var::Accel(_) => format!("a{k}"),
        Var::Omega(_) => format!("w{k}"),
        Var::OmegaDot(_) => format!("wd{k}"),
    }
}

/// The name of the input array a symbol is read from, and its index.
pub fn source(v: Var) -> (&'static str, usize) {
    let array = match v {
        Var::Sin(_) | Var::Cos(_) => "angles",
        Var::Rate(_) => "rates",
        Var::Accel(_) => "accels",
        Var::Omega(_) => "omega",
        Var::OmegaDot(_) => "omega_dot",
    };
    (array, usize::from(v.index()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Frame, Sequence};

    #[test]
    fn body_321_omega_body_needs_no_theta1() {
        let k = Sequence::new([3, 2, 1], Frame::Body).unwrap().derive();
        let p = Program::new(Quantity::OmegaBody, &k);
        assert!(!p.uses(Var::Sin(0)) && !p.uses(Var::Cos(0)));
        assert!(p.uses(Var::Sin(1)) && p.uses(Var::Cos(2)));
        assert_eq!(p.inputs(), vec![Var::Rate(0), Var::Rate(1), Var::Rate(2)]);
        assert_eq!(p.guard, None);
        let r = Program::new(Quantity::RatesFromOmegaBody, &k);
        assert_eq!(r.guard, Some(Var::Cos(1)));
        assert_eq!(
            r.steps()
                .iter()
                .filter(|(_, n)| matches!(n, Node::Recip(_)))
                .count(),
            1
        );
    }
}
