//! A chain's formulas as a plain-text table: what `kinematics-gen --chain`
//! prints, what the `FORMULAS` const of a `chain!` type holds, and what the
//! chain snapshots pin. Entries are written out in full from the shared
//! graph (`S23`, `C23` for angle sums, as the textbooks write the PUMA); an
//! entry longer than a reader can check is replaced by its length, and the
//! generated code is the place to read it.

use crate::chain::derive::ChainKinematics;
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
        latex: false,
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

/// An entry in LaTeX, or `None` where it is too long to read (twice the
/// text's bound: LaTeX spends more characters on the same formula).
pub fn latex_entry(k: &ChainKinematics, id: Id) -> Option<String> {
    let s = Infix {
        graph: &k.graph,
        id,
        dims: k.chain.dimensions(),
        latex: true,
    }
    .to_string();
    (s.chars().count() <= 2 * LONGEST).then_some(s)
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

/// One entry of a section: its label in text and in LaTeX, and its value.
pub struct Entry {
    pub label: String,
    pub latex: String,
    pub value: Id,
}

/// One quantity of a chain's table, for every human-readable printer.
pub struct Section {
    /// The method's name (`tool_to_base`), or `singular`.
    pub name: &'static str,
    /// What it is, in words.
    pub what: &'static str,
    /// Its operation count, in words (empty for the singular factors).
    pub ops: String,
    /// Its entries; empty where only the count is printed.
    pub entries: Vec<Entry>,
}

/// The sections every printer shows: the pose, `jacobian_base`, the count
/// of `jacobian_tool`, J̇ (its entries for up to two joints, beyond which
/// they are too long to read), and det J's factors where it has them.
pub fn sections(k: &ChainKinematics) -> Vec<Section> {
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
    let rows = ["vx", "vy", "vz", "ωx", "ωy", "ωz"];
    let latex_rows = ["v_x", "v_y", "v_z", "\\omega_x", "\\omega_y", "\\omega_z"];
    let columns = |cols: &[[Id; 6]], text: &str, latex: &str| -> Vec<Entry> {
        cols.iter()
            .enumerate()
            .flat_map(|(j, col)| {
                col.iter().enumerate().map(move |(i, &value)| Entry {
                    label: format!("{text}[{}, q{}]", rows[i], j + 1),
                    latex: format!("{latex}_{{{}, {}}}", latex_rows[i], j + 1),
                    value,
                })
            })
            .collect()
    };
    let mut pose = Vec::new();
    for (i, row) in k.tool.rotation.iter().enumerate() {
        for (j, &value) in row.iter().enumerate() {
            pose.push(Entry {
                label: format!("r{}{}", i + 1, j + 1),
                latex: format!("r_{{{}{}}}", i + 1, j + 1),
                value,
            });
        }
    }
    for (i, &value) in k.tool.origin.iter().enumerate() {
        let axis = ["x", "y", "z"][i];
        pose.push(Entry {
            label: format!("p{axis}"),
            latex: format!("p_{axis}"),
            value,
        });
    }
    let roots = |entries: &[Entry]| -> Vec<Id> { entries.iter().map(|e| e.value).collect() };
    let mut out = vec![Section {
        name: "tool_to_base",
        what: "tool components to base components, [R p; 0 1]",
        ops: count(&roots(&pose)),
        entries: pose,
    }];
    let jacobian = columns(&k.jacobian_base, "J", "J");
    out.push(Section {
        name: "jacobian_base",
        what: "rows (v, ω) in base components, one column per joint",
        ops: count(&roots(&jacobian)),
        entries: jacobian,
    });
    let tool: Vec<Id> = k.jacobian_tool.iter().flatten().copied().collect();
    out.push(Section {
        name: "jacobian_tool",
        what: "Rᵀ times each block of jacobian_base",
        ops: count(&tool),
        entries: Vec::new(),
    });
    let dot = columns(&k.jacobian_base_dot, "J̇", "\\dot{J}");
    out.push(Section {
        name: "jacobian_base_dot",
        what: "column by column, ż = ω⁻ × z, d/dt (z × (p − o)) = ż × (p − o) + z × (ṗ − ȯ)",
        ops: count(&roots(&dot)),
        entries: if k.jacobian_base_dot.len() <= 2 {
            dot
        } else {
            Vec::new()
        },
    });
    if let Singular::Factors(factors) = &k.singular {
        out.push(Section {
            name: "singular",
            what: "where det J = 0: det J = ± the product of (a spherical wrist: J is \
                   block-triangular at the wrist centre)",
            ops: String::new(),
            entries: factors
                .iter()
                .map(|f| Entry {
                    label: f.name.to_owned(),
                    latex: format!("\\text{{{}}}", f.name),
                    value: f.value,
                })
                .collect(),
        });
    }
    out
}

/// The sums' definitions and the chain's description, the table's head.
pub fn head(k: &ChainKinematics) -> Vec<String> {
    let c = &k.chain;
    let kinds: String = c
        .joints()
        .iter()
        .map(|j| match j {
            Joint::Revolute => 'R',
            Joint::Prismatic => 'P',
        })
        .collect();
    let mut out = vec![
        format!("Chain {c}"),
        format!("{} joints ({kinds}), base to tool.", c.dof()),
    ];
    if !c.dimensions().is_empty() {
        out.push(format!("Named dimensions: {}.", c.dimensions().join(", ")));
    }
    out.push("Sk = sin qk, Ck = cos qk for revolute joints; qk itself for prismatic ones.".into());
    out.extend(sum_names(&k.graph, c.dimensions()));
    out
}

/// The whole table.
pub fn table(k: &ChainKinematics) -> String {
    let mut out = head(k).join("\n");
    out.push('\n');
    for section in sections(k) {
        let blank = if section.name == "jacobian_base_dot" {
            ""
        } else {
            "\n"
        };
        if section.name == "singular" {
            let _ = writeln!(out, "\nsingular {}:", section.what);
            for e in &section.entries {
                let always = if k.graph.value(e.value) == Some(0.0) {
                    " (at every configuration)"
                } else {
                    ""
                };
                let _ = writeln!(out, "  {}: {} = 0{always}", e.label, entry(k, e.value));
            }
            continue;
        }
        let _ = writeln!(
            out,
            "{blank}{}: {} ({})",
            section.name, section.what, section.ops
        );
        for e in &section.entries {
            let _ = writeln!(out, "  {} = {}", e.label, entry(k, e.value));
        }
    }
    if let Singular::Unfactored(why) = &k.singular {
        let _ = writeln!(
            out,
            "\ndet J does not factor here ({why}); it is not printed."
        );
    }
    out
}
