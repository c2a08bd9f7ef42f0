//! Some outputs of a chain as straight-line code, the shape every code
//! printer (Rust, C, Python) spells in its own syntax: the revolute joints
//! whose sine and cosine are needed, the inputs to read (prismatic joint
//! variables, rates, accelerations, named dimensions), then one statement per
//! operation of the shared graph, the angle sums (`S23`) bound to their names
//! on the way, and the outputs.

use super::derive::ChainKinematics;
use super::expr::{Id, Node, Sym};
use crate::poly::Index;
use std::collections::{BTreeSet, HashMap};

/// A value a statement reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Operand {
    /// A number.
    Const(f64),
    /// A symbol bound in the set-up or by a [`Target::Sym`] statement.
    Sym(Sym),
    /// The temporary `tN` (1-based).
    Temp(usize),
}

/// What a statement computes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Op {
    Add(Operand, Operand),
    Sub(Operand, Operand),
    Mul(Operand, Operand),
    Neg(Operand),
    /// The operand itself (an angle sum bound to its name).
    Copy(Operand),
}

/// Where a statement's value goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// The temporary `tN`.
    Temp(usize),
    /// An angle sum's symbol, `S23` or `C23`.
    Sym(Sym),
}

/// The straight-line program of some outputs.
pub struct Program {
    /// The revolute joints (0-based) whose sine or cosine is read, with
    /// whether each of the two is.
    pub trig: Vec<(Index, bool, bool)>,
    /// The other symbols read from the inputs: `Q`, `Rate`, `Accel`, `Dim`.
    pub inputs: Vec<Sym>,
    /// The statements, in order.
    pub statements: Vec<(Target, Op)>,
    /// One operand per output.
    pub outputs: Vec<Operand>,
}

impl Program {
    /// The program of `roots`.
    pub fn new(k: &ChainKinematics, roots: &[Id]) -> Program {
        let g = &k.graph;
        let syms_of = |live: &[bool]| -> BTreeSet<Sym> {
            (0..g.node_count())
                .filter(|&i| live[i])
                .filter_map(|i| match g.node(Id(i as u32)) {
                    Node::Sym(s) => Some(s),
                    _ => None,
                })
                .collect()
        };
        let main = g.live(roots);
        let mut syms = syms_of(&main);
        // The symbols needed, through the angle sums' definitions.
        loop {
            let before = syms.len();
            for (n, (s, c)) in k.sum_definitions.iter().enumerate() {
                let n = n as u16;
                if syms.contains(&Sym::SinSum(n)) || syms.contains(&Sym::CosSum(n)) {
                    syms.extend(syms_of(&g.live(&[*s, *c])));
                }
            }
            if syms.len() == before {
                break;
            }
        }
        let trig = (0..k.chain.dof())
            .map(Index::new)
            .map(|j| (j, syms.contains(&Sym::Sin(j)), syms.contains(&Sym::Cos(j))))
            .filter(|(_, s, c)| *s || *c)
            .collect();
        let inputs = syms
            .iter()
            .copied()
            .filter(|s| matches!(s, Sym::Q(_) | Sym::Rate(_) | Sym::Accel(_) | Sym::Dim(_)))
            .collect();
        let mut p = Program {
            trig,
            inputs,
            statements: Vec::new(),
            outputs: Vec::new(),
        };
        let mut temporaries: HashMap<Id, usize> = HashMap::new();
        // Angle sums first, shorter ones first: each is built on its prefix.
        let mut sums: Vec<u16> = (0..g.sums().len() as u16)
            .filter(|&n| syms.contains(&Sym::SinSum(n)) || syms.contains(&Sym::CosSum(n)))
            .collect();
        sums.sort_by_key(|&n| g.sums()[usize::from(n)].len());
        for n in sums {
            let (s, c) = k.sum_definitions[usize::from(n)];
            p.emit(k, &g.live(&[s, c]), &mut temporaries);
            for (sym, def) in [(Sym::SinSum(n), s), (Sym::CosSum(n), c)] {
                let value = operand(k, &temporaries, def);
                p.statements.push((Target::Sym(sym), Op::Copy(value)));
            }
        }
        p.emit(k, &main, &mut temporaries);
        p.outputs = roots.iter().map(|&r| operand(k, &temporaries, r)).collect();
        p
    }

    /// Appends a statement for each live operation not yet bound, in id
    /// order (children first).
    fn emit(&mut self, k: &ChainKinematics, live: &[bool], temporaries: &mut HashMap<Id, usize>) {
        let g = &k.graph;
        for i in (0..g.node_count()).filter(|&i| live[i]) {
            let id = Id(i as u32);
            if temporaries.contains_key(&id) {
                continue;
            }
            let o = |x: Id| operand(k, temporaries, x);
            let op = match g.node(id) {
                Node::Const(_) | Node::Sym(_) => continue,
                Node::Add(a, b) => Op::Add(o(a), o(b)),
                Node::Sub(a, b) => Op::Sub(o(a), o(b)),
                Node::Mul(a, b) => Op::Mul(o(a), o(b)),
                Node::Neg(a) => Op::Neg(o(a)),
            };
            let n = temporaries.len() + 1;
            temporaries.insert(id, n);
            self.statements.push((Target::Temp(n), op));
        }
    }
}

fn operand(k: &ChainKinematics, temporaries: &HashMap<Id, usize>, id: Id) -> Operand {
    match k.graph.node(id) {
        Node::Const(bits) => Operand::Const(f64::from_bits(bits)),
        Node::Sym(s) => Operand::Sym(s),
        _ => Operand::Temp(temporaries[&id]),
    }
}

/// The identifier of a symbol in generated code: `s1`, `c1`, `s2_3` (the
/// sum q2 + q3; `m3` for a subtracted joint), `q3`, `qd1`, `qdd1`, and
/// `d_<name>` for a named dimension.
pub fn identifier(k: &ChainKinematics, s: Sym) -> String {
    let g = &k.graph;
    let sum = |n: u16| -> String {
        g.sums()[usize::from(n)]
            .iter()
            .map(|(j, neg)| {
                if *neg {
                    format!("m{j}")
                } else {
                    format!("{j}")
                }
            })
            .collect::<Vec<_>>()
            .join("_")
    };
    match s {
        Sym::Sin(j) => format!("s{j}"),
        Sym::Cos(j) => format!("c{j}"),
        Sym::SinSum(n) => format!("s{}", sum(n)),
        Sym::CosSum(n) => format!("c{}", sum(n)),
        Sym::Q(j) => format!("q{j}"),
        Sym::Rate(j) => format!("qd{j}"),
        Sym::Accel(j) => format!("qdd{j}"),
        Sym::Dim(d) => format!("d_{}", k.chain.dimensions()[usize::from(d)]),
    }
}

/// Where an input symbol is read from: the array (`q`, `qd`, `qdd`) and
/// the 0-based index, or for a dimension its field name.
pub fn source(k: &ChainKinematics, s: Sym) -> (&str, String) {
    match s {
        Sym::Q(j) => ("q", j.get().to_string()),
        Sym::Rate(j) => ("qd", j.get().to_string()),
        Sym::Accel(j) => ("qdd", j.get().to_string()),
        Sym::Dim(d) => ("", k.chain.dimensions()[usize::from(d)].clone()),
        _ => unreachable!("sines and cosines are computed, not read"),
    }
}
