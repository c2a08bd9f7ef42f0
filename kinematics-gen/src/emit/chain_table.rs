//! A chain's formulas as a plain-text table: what `kinematics-gen --chain`
//! prints, what the `FORMULAS` const of a `chain!` type holds, and what the
//! chain snapshots pin. Entries are written out in full from the shared
//! graph (`S23`, `C23` for angle sums, as the textbooks write the PUMA); an
//! entry longer than a reader can check is replaced by its length, and the
//! generated code is the place to read it.

use crate::chain::derive::{ChainKinematics, Pose};
use crate::chain::expr::{Graph, Id, Infix, Node, Sym, symbol_name};
use crate::chain::singular::Singular;
use kinematics_spec::chain::Joint;
use std::fmt::Write;

/// Entries longer than this many characters are not written out.
const LONGEST: usize = 480;

fn entry(k: &ChainKinematics, id: Id) -> String {
    let s = Infix {
        graph: &k.graph,
        id,
        dims: k.chain.dimensions(),
    }
    .to_string();
    if s.chars().count() > LONGEST {
        format!(
            "({} characters written out; read the generated code)",
            s.chars().count()
        )
    } else {
        s
    }
}

/// The arithmetic of some outputs, every shared node counted once:
/// (multiplications, additions and subtractions, negations).
pub fn op_count(k: &ChainKinematics, roots: &[Id]) -> (usize, usize, usize) {
    let g = &k.graph;
    let mut all: Vec<Id> = roots.to_vec();
    for (s, c) in &k.sum_definitions {
        all.extend([*s, *c]);
    }
    let live = g.live(&all);
    let (mut mul, mut add, mut neg) = (0, 0, 0);
    for i in (0..g.node_count()).filter(|&i| live[i]) {
        match g.node(Id(i as u32)) {
            Node::Mul(..) => mul += 1,
            Node::Add(..) | Node::Sub(..) => add += 1,
            Node::Neg(_) => neg += 1,
            Node::Const(_) | Node::Sym(_) => {}
        }
    }
    (mul, add, neg)
}

fn pose(out: &mut String, k: &ChainKinematics, p: &Pose) {
    for (i, row) in p.rotation.iter().enumerate() {
        for (j, &id) in row.iter().enumerate() {
            let _ = writeln!(out, "  r{}{} = {}", i + 1, j + 1, entry(k, id));
        }
    }
    for (i, &id) in p.origin.iter().enumerate() {
        let _ = writeln!(out, "  p{} = {}", ["x", "y", "z"][i], entry(k, id));
    }
}

fn sum_names(g: &Graph, dims: &[String]) -> Vec<String> {
    (0..g.sums().len())
        .map(|k| {
            let k = k as u16;
            let sum: Vec<String> = g.sums()[usize::from(k)]
                .iter()
                .enumerate()
                .map(|(i, (j, neg))| match (i, neg) {
                    (0, false) => format!("q{j}"),
                    (0, true) => format!("−q{j}"),
                    (_, false) => format!(" + q{j}"),
                    (_, true) => format!(" − q{j}"),
                })
                .collect();
            let sum = sum.concat();
            format!(
                "{} = sin({sum}), {} = cos({sum})",
                symbol_name(g, Sym::SinSum(k), dims),
                symbol_name(g, Sym::CosSum(k), dims)
            )
        })
        .collect()
}

/// The whole table.
pub fn table(k: &ChainKinematics) -> String {
    let mut out = String::new();
    let c = &k.chain;
    let kinds: String = c
        .joints()
        .iter()
        .map(|j| match j {
            Joint::Revolute => 'R',
            Joint::Prismatic => 'P',
        })
        .collect();
    let _ = writeln!(out, "Chain {c}");
    let _ = writeln!(out, "{} joints ({kinds}), base to tool.", c.dof());
    if !c.dimensions().is_empty() {
        let _ = writeln!(out, "Named dimensions: {}.", c.dimensions().join(", "));
    }
    let _ = writeln!(
        out,
        "Sk = sin qk, Ck = cos qk for revolute joints; qk itself for prismatic ones."
    );
    for s in sum_names(&k.graph, c.dimensions()) {
        let _ = writeln!(out, "{s}");
    }
    let tool_roots: Vec<Id> = k
        .tool
        .rotation
        .iter()
        .flatten()
        .copied()
        .chain(k.tool.origin)
        .collect();
    let count = |roots: &[Id]| {
        let (m, a, n) = op_count(k, roots);
        let plural = |k: usize, word: &str| {
            if k == 1 {
                format!("1 {word}")
            } else {
                format!("{k} {word}s")
            }
        };
        format!(
            "{}, {}, {}",
            plural(m, "multiplication"),
            plural(a, "addition"),
            plural(n, "negation")
        )
    };
    let _ = writeln!(
        out,
        "\ntool_to_base: tool components to base components, [R p; 0 1] ({})",
        count(&tool_roots)
    );
    pose(&mut out, k, &k.tool);
    let jacobian: Vec<Id> = k.jacobian_base.iter().flatten().copied().collect();
    let _ = writeln!(
        out,
        "\njacobian_base: rows (v, ω) in base components, one column per joint ({})",
        count(&jacobian)
    );
    for (j, col) in k.jacobian_base.iter().enumerate() {
        for (i, &id) in col.iter().enumerate() {
            let row = ["vx", "vy", "vz", "ωx", "ωy", "ωz"][i];
            let _ = writeln!(out, "  J[{row}, q{}] = {}", j + 1, entry(k, id));
        }
    }
    let tool: Vec<Id> = k.jacobian_tool.iter().flatten().copied().collect();
    let dot: Vec<Id> = k.jacobian_base_dot.iter().flatten().copied().collect();
    let _ = writeln!(
        out,
        "\njacobian_tool: Rᵀ times each block of jacobian_base ({})",
        count(&tool)
    );
    let _ = writeln!(
        out,
        "jacobian_base_dot: column by column, ż = ω⁻ × z, d/dt (z × (p − o)) = ż × (p − o) + z × (ṗ − ȯ) ({})",
        count(&dot)
    );
    match &k.singular {
        Singular::Factors(factors) => {
            let _ = writeln!(
                out,
                "\nsingular where det J = 0, det J = ± the product of (a spherical wrist: J is \
                 block-triangular at the wrist centre):"
            );
            for f in factors {
                let _ = writeln!(out, "  {}: {} = 0", f.name, entry(k, f.value));
            }
        }
        Singular::Unfactored(why) => {
            let _ = writeln!(
                out,
                "\ndet J does not factor here ({why}); it is not printed."
            );
        }
        Singular::NotSquare => {}
    }
    if k.jacobian_base_dot.len() <= 2 {
        for (j, col) in k.jacobian_base_dot.iter().enumerate() {
            for (i, &id) in col.iter().enumerate() {
                let row = ["vx", "vy", "vz", "ωx", "ωy", "ωz"][i];
                let _ = writeln!(out, "  J̇[{row}, q{}] = {}", j + 1, entry(k, id));
            }
        }
    }
    out
}
