//! A quantity as straight-line code, the shape every code printer (Rust, C,
//! Python) writes out in its own syntax: its set-up ([`Setup`]: which sines
//! and cosines to compute, which inputs to read, the singularity guard), then
//! one temporary per shared node of the [`Dag`] in topological order, and the
//! outputs. The printers only spell these statements.

use crate::cse::{Dag, Id, Node};
use crate::derivation::Kinematics;
use crate::poly::{Index, Var};
use kinematics_spec::{Quantity, SingularFactor};

/// One statement of a program's set-up, in the order they are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Setup {
    /// The sine and/or cosine of angle `angle` (0-based), or with `half` of
    /// half of it (the Euler parameters), bound to the names of the symbols
    /// ([`Setup::trig_calls`]).
    Trig {
        angle: Index,
        half: bool,
        sin: bool,
        cos: bool,
    },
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
    /// The number of each bound operation, in emission order from 1.
    numbers: Vec<usize>,
}

impl Setup {
    /// For [`Setup::Trig`], the symbols it binds with the function computing
    /// each (`"sin"`, `"cos"`), for printers that call them one by one.
    pub fn trig_calls(self) -> impl Iterator<Item = (Var, &'static str)> {
        let calls = match self {
            Setup::Trig {
                angle,
                half: false,
                sin,
                cos,
            } => [(sin, Var::Sin(angle), "sin"), (cos, Var::Cos(angle), "cos")],
            Setup::Trig {
                angle,
                half: true,
                sin,
                cos,
            } => [
                (sin, Var::HalfSin(angle), "sin"),
                (cos, Var::HalfCos(angle), "cos"),
            ],
            Setup::Input(_) | Setup::Guard { .. } => {
                [(false, Var::sin(0), "sin"), (false, Var::cos(0), "cos")]
            }
        };
        calls
            .into_iter()
            .filter_map(|(on, v, f)| on.then_some((v, f)))
    }
}

impl Program {
    /// Builds the program of `q` for the sequence of `k`.
    pub fn new(q: Quantity, k: &Kinematics) -> Program {
        let (dag, roots) = k.dag(q);
        let live = dag.live(&roots);
        let factor = k.sequence.singular_factor();
        let guard = q.is_fallible().then(|| Var::factor(factor));
        let mut next = 0;
        let numbers = dag
            .nodes()
            .iter()
            .enumerate()
            .map(|(i, n)| {
                if live[i] && !matches!(n, Node::Var(_) | Node::Int(_)) {
                    next += 1;
                }
                next
            })
            .collect();
        Program {
            quantity: q,
            dag,
            roots,
            guard,
            factor,
            live,
            numbers,
        }
    }

    /// The live symbols, in symbol order.
    fn symbols(&self) -> std::collections::BTreeSet<Var> {
        self.dag
            .nodes()
            .iter()
            .enumerate()
            .filter_map(|(i, n)| match n {
                Node::Var(v) if self.live[i] => Some(*v),
                _ => None,
            })
            .chain(self.guard)
            .collect()
    }

    /// The set-up statements: every sine and cosine used, angle by angle;
    /// the inputs read; then the guard, if the quantity has one.
    pub fn setup(&self) -> Vec<Setup> {
        let symbols = self.symbols();
        let angles: std::collections::BTreeSet<(Index, bool)> = symbols
            .iter()
            .filter_map(|v| match v {
                Var::Sin(k) | Var::Cos(k) => Some((*k, false)),
                Var::HalfSin(k) | Var::HalfCos(k) => Some((*k, true)),
                _ => None,
            })
            .collect();
        let trig = angles.into_iter().map(|(angle, half)| {
            let (sin, cos) = if half {
                (Var::HalfSin(angle), Var::HalfCos(angle))
            } else {
                (Var::Sin(angle), Var::Cos(angle))
            };
            Setup::Trig {
                angle,
                half,
                sin: symbols.contains(&sin),
                cos: symbols.contains(&cos),
            }
        });
        let guard = self.guard.map(|v| Setup::Guard {
            v,
            factor: self.factor,
        });
        trig.chain(inputs(&symbols).into_iter().map(Setup::Input))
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

/// The symbols of `symbols` that are read from an input array (the rates,
/// accelerations, ω and ω̇ components), in symbol order: all but the sines
/// and cosines.
fn inputs(symbols: &std::collections::BTreeSet<Var>) -> Vec<Var> {
    symbols
        .iter()
        .copied()
        .filter(|v| !v.is_trigonometric())
        .collect()
}

impl Program {
    /// The number of the temporary bound to operation `id`: the operations
    /// are numbered 1, 2, 3, … in the order they are emitted, with no gaps.
    pub fn temporary(&self, id: Id) -> usize {
        self.numbers[id.0]
    }

    /// How the C and Python printers name node `id`: a symbol by [`name`], a
    /// constant as a float literal, an operation by its temporary `tN`.
    pub fn operand(&self, id: Id) -> String {
        match self.dag.node(id) {
            Node::Var(v) => name(v),
            Node::Int(k) => format!("{k}.0"),
            _ => format!("t{}", self.temporary(id)),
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
/// reads only one of the two), `wd1` (ω̇). The half angles of the Euler
/// parameters are `s1`, `c1` too: a program of half angles has no others.
pub fn name(v: Var) -> String {
    let k = v.index();
    match v {
        Var::Sin(_) | Var::HalfSin(_) => format!("s{k}"),
        Var::Cos(_) | Var::HalfCos(_) => format!("c{k}"),
        Var::Rate(_) => format!("r{k}"),
        Var::Accel(_) => format!("a{k}"),
        Var::Omega(..) => format!("w{k}"),
        Var::OmegaDot(..) => format!("wd{k}"),
    }
}

/// The name of the input array a symbol is read from, and its index.
pub fn source(v: Var) -> (&'static str, usize) {
    let array = match v {
        Var::Sin(_) | Var::Cos(_) | Var::HalfSin(_) | Var::HalfCos(_) => "angles",
        Var::Rate(_) => "rates",
        Var::Accel(_) => "accels",
        Var::Omega(..) => "omega",
        Var::OmegaDot(..) => "omega_dot",
    };
    (array, v.index().get())
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinematics_spec::{Along, Frame, Spec};

    #[test]
    fn body_321_omega_body_needs_no_theta1() {
        let k = crate::derivation::derive(&Spec::new([3, 2, 1], Frame::Body).unwrap());
        let p = Program::new(Quantity::OmegaBody, &k);
        let used = p.symbols();
        assert!(!used.contains(&Var::sin(0)) && !used.contains(&Var::cos(0)));
        assert!(used.contains(&Var::sin(1)) && used.contains(&Var::cos(2)));
        let k3 = [0, 1, 2].map(Index::new);
        assert_eq!(inputs(&p.symbols()), k3.map(Var::Rate));
        assert_eq!(p.guard, None);
        let r = Program::new(Quantity::RatesFromOmegaBody, &k);
        assert_eq!(r.guard, Some(Var::cos(1)));
        assert_eq!(
            r.setup(),
            [
                Setup::Trig {
                    angle: k3[1],
                    half: false,
                    sin: true,
                    cos: true
                },
                Setup::Trig {
                    angle: k3[2],
                    half: false,
                    sin: true,
                    cos: true
                },
                Setup::Input(Var::Omega(Along::Body, k3[0])),
                Setup::Input(Var::Omega(Along::Body, k3[1])),
                Setup::Input(Var::Omega(Along::Body, k3[2])),
                Setup::Guard {
                    v: Var::cos(1),
                    factor: SingularFactor::CosTheta2
                },
            ]
        );
        let q = Program::new(Quantity::RatesFromOmegaBase, &k);
        assert!(
            inputs(&q.symbols())
                .iter()
                .all(|v| matches!(v, Var::Omega(Along::Base, _)))
        );
        let h = Program::new(Quantity::Quaternion, &k);
        assert!(
            h.setup()
                .iter()
                .all(|s| matches!(s, Setup::Trig { half: true, .. }))
        );
        assert_eq!(h.setup().len(), 3);
        let s = crate::derivation::derive(&Spec::new([3, 1, 3], Frame::Space).unwrap());
        let a = Program::new(Quantity::AccelsFromOmegaDotBase, &s);
        assert_eq!(a.guard, Some(Var::sin(1)));
        assert_eq!(
            r.steps()
                .iter()
                .filter(|(_, n)| matches!(n, Node::Recip(_)))
                .count(),
            1
        );
    }

    /// Every symbol the shared DAG of a quantity holds is read by a live
    /// operation: a program binds no symbol it does not use (a C compiler
    /// warns of one), for every quantity of the 24 sequences.
    #[test]
    fn every_symbol_of_a_program_is_live() {
        for spec in Spec::all() {
            let k = crate::derivation::derive(&spec);
            for q in Quantity::ALL {
                let p = Program::new(q, &k);
                for (i, n) in p.dag.nodes().iter().enumerate() {
                    if let Node::Var(v) = n {
                        assert!(p.live[i], "{spec} {}: {v:?} is dead", q.name());
                    }
                }
            }
        }
    }
}
