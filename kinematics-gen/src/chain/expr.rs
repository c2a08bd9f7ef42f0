//! The term representation of chains: a hash-consed expression graph in the
//! manner of egg, with constants folded as nodes are built.
//!
//! A chain's pose is a product of up to dozens of factors, and its Jacobians
//! and J̇ are built from the pose's columns. Expanded into polynomials (the
//! representation of rotation sequences) a 7-joint pose has hundreds of terms
//! an entry; built as a graph, each product of two factors is a handful of
//! nodes, equal subexpressions across all methods are one node, and the
//! folding (`0 · x = 0`, `1 · x = x`, `x + 0 = x`, constants multiplied out)
//! removes what the exact zeros and ones of the factors (cos 90° = 0) leave.
//! Negations are pushed outward (`(−x) · y = −(x · y)`), so `x · y` and
//! `−x · y` share their product.

use crate::poly::Index;
use std::collections::HashMap;
use std::fmt;

/// Index of a node in a [`Graph`]; children always have smaller ids.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Id(pub u32);

/// A symbol of a chain's formulas.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Sym {
    /// sin qk of a revolute joint, written `Sk`.
    Sin(Index),
    /// cos qk, written `Ck`.
    Cos(Index),
    /// The sine of angle sum k of the chain's table ([`Graph::sums`]), such
    /// as `S23 = sin(q2 + q3)`.
    SinSum(u16),
    /// Its cosine, `C23`.
    CosSum(u16),
    /// The variable qk of a prismatic joint, a length.
    Q(Index),
    /// The joint rate q̇k.
    Rate(Index),
    /// The joint acceleration q̈k.
    Accel(Index),
    /// Named dimension k of the chain (a field of the generated type).
    Dim(u16),
}

/// One node.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant, as the bits of an `f64` (never `-0.0`).
    Const(u64),
    /// A symbol.
    Sym(Sym),
    /// `x + y`, children in id order.
    Add(Id, Id),
    /// `x − y`.
    Sub(Id, Id),
    /// `x · y`, children in id order.
    Mul(Id, Id),
    /// `−x`.
    Neg(Id),
}

/// An angle sum: joints (0-based) with whether each is subtracted, in joint
/// order.
pub type Sum = Vec<(Index, bool)>;

/// The arena. Building the same node twice returns the same [`Id`].
#[derive(Default)]
pub struct Graph {
    nodes: Vec<Node>,
    index: HashMap<Node, Id>,
    sums: Vec<Sum>,
}

impl Graph {
    /// The node `id` stands for.
    pub fn node(&self, id: Id) -> Node {
        self.nodes[id.0 as usize]
    }

    /// The number of nodes.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// The angle sums, in the order their symbols number them.
    pub fn sums(&self) -> &[Sum] {
        &self.sums
    }

    fn add_node(&mut self, n: Node) -> Id {
        if let Some(&id) = self.index.get(&n) {
            return id;
        }
        let id = Id(u32::try_from(self.nodes.len()).expect("fewer than 2^32 nodes"));
        self.nodes.push(n);
        self.index.insert(n, id);
        id
    }

    /// The constant `x`.
    pub fn constant(&mut self, x: f64) -> Id {
        let x = if x == 0.0 { 0.0 } else { x };
        self.add_node(Node::Const(x.to_bits()))
    }

    /// The symbol `s`.
    pub fn sym(&mut self, s: Sym) -> Id {
        self.add_node(Node::Sym(s))
    }

    /// The node of constant `x`, which the graph must already hold (the
    /// printers ask for 0 and 1, which every derivation builds).
    pub fn value_id(&self, x: f64) -> Id {
        self.index[&Node::Const(x.to_bits())]
    }

    /// The value of a constant node.
    pub fn value(&self, id: Id) -> Option<f64> {
        match self.node(id) {
            Node::Const(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    fn is(&self, id: Id, x: f64) -> bool {
        self.value(id) == Some(x)
    }

    /// `−a`.
    pub fn neg(&mut self, a: Id) -> Id {
        match self.node(a) {
            Node::Const(bits) => self.constant(-f64::from_bits(bits)),
            Node::Neg(x) => x,
            Node::Sub(x, y) => self.sub(y, x),
            _ => self.add_node(Node::Neg(a)),
        }
    }

    /// The factors of a product, flattened and sorted (a non-product is its
    /// own one factor).
    fn factors(&self, id: Id) -> Vec<Id> {
        let mut out = Vec::new();
        let mut stack = vec![id];
        while let Some(x) = stack.pop() {
            match self.node(x) {
                Node::Mul(p, q) => stack.extend([p, q]),
                _ => out.push(x),
            }
        }
        out.sort();
        out
    }

    /// `x·Sk² + x·Ck²` is `x`: where `a` and `b` are products that differ
    /// only in `Sk·Sk` against `Ck·Ck`, the common factor `x`.
    fn pythagoras(&mut self, a: Id, b: Id) -> Option<Id> {
        let (fa, fb) = (self.factors(a), self.factors(b));
        if fa.len() != fb.len() || fa.len() < 2 {
            return None;
        }
        let squared = |f: &[Id], g: &Graph| -> Vec<(Sym, Vec<Id>)> {
            let mut out = Vec::new();
            for w in 0..f.len().saturating_sub(1) {
                if f[w] == f[w + 1]
                    && let Node::Sym(
                        s @ (Sym::Sin(_) | Sym::Cos(_) | Sym::SinSum(_) | Sym::CosSum(_)),
                    ) = g.node(f[w])
                {
                    let mut rest = f.to_vec();
                    rest.drain(w..w + 2);
                    out.push((s, rest));
                }
            }
            out
        };
        let partner = |s: Sym| match s {
            Sym::Sin(k) => Sym::Cos(k),
            Sym::Cos(k) => Sym::Sin(k),
            Sym::SinSum(k) => Sym::CosSum(k),
            Sym::CosSum(k) => Sym::SinSum(k),
            other => other,
        };
        let (sa, sb) = (squared(&fa, self), squared(&fb, self));
        let rest = sa.into_iter().find_map(|(s, rest)| {
            sb.iter()
                .any(|(t, other)| *t == partner(s) && *other == rest)
                .then_some(rest)
        })?;
        let mut acc = self.constant(1.0);
        for x in rest {
            acc = self.mul(acc, x);
        }
        Some(acc)
    }

    /// `a + b`.
    pub fn add(&mut self, a: Id, b: Id) -> Id {
        if let (Node::Mul(..), Node::Mul(..)) = (self.node(a), self.node(b))
            && let Some(x) = self.pythagoras(a, b)
        {
            return x;
        }
        match (self.node(a), self.node(b)) {
            (Node::Const(x), Node::Const(y)) => {
                self.constant(f64::from_bits(x) + f64::from_bits(y))
            }
            _ if self.is(a, 0.0) => b,
            _ if self.is(b, 0.0) => a,
            (_, Node::Neg(y)) => self.sub(a, y),
            (Node::Neg(x), _) => self.sub(b, x),
            // `x + (−c)` is `x − c`, as the tables print it.
            (_, Node::Const(y)) if f64::from_bits(y) < 0.0 => {
                let c = self.constant(-f64::from_bits(y));
                self.sub(a, c)
            }
            (Node::Const(x), _) if f64::from_bits(x) < 0.0 => {
                let c = self.constant(-f64::from_bits(x));
                self.sub(b, c)
            }
            _ => self.add_node(Node::Add(a.min(b), a.max(b))),
        }
    }

    /// `a − b`.
    pub fn sub(&mut self, a: Id, b: Id) -> Id {
        match (self.node(a), self.node(b)) {
            (Node::Const(x), Node::Const(y)) => {
                self.constant(f64::from_bits(x) - f64::from_bits(y))
            }
            _ if a == b => self.constant(0.0),
            _ if self.is(b, 0.0) => a,
            _ if self.is(a, 0.0) => self.neg(b),
            (_, Node::Neg(y)) => self.add(a, y),
            (Node::Neg(x), _) => {
                let s = self.add(x, b);
                self.neg(s)
            }
            // `x − (−c)` is `x + c`.
            (_, Node::Const(y)) if f64::from_bits(y) < 0.0 => {
                let c = self.constant(-f64::from_bits(y));
                self.add(a, c)
            }
            _ => self.add_node(Node::Sub(a, b)),
        }
    }

    /// `a · b`.
    pub fn mul(&mut self, a: Id, b: Id) -> Id {
        match (self.node(a), self.node(b)) {
            (Node::Const(x), Node::Const(y)) => {
                self.constant(f64::from_bits(x) * f64::from_bits(y))
            }
            _ if self.is(a, 0.0) || self.is(b, 0.0) => self.constant(0.0),
            _ if self.is(a, 1.0) => b,
            _ if self.is(b, 1.0) => a,
            _ if self.is(a, -1.0) => self.neg(b),
            _ if self.is(b, -1.0) => self.neg(a),
            (Node::Neg(x), _) => {
                let p = self.mul(x, b);
                self.neg(p)
            }
            (_, Node::Neg(y)) => {
                let p = self.mul(a, y);
                self.neg(p)
            }
            (Node::Const(x), _) if f64::from_bits(x) < 0.0 => {
                let c = self.constant(-f64::from_bits(x));
                let p = self.mul(c, b);
                self.neg(p)
            }
            (_, Node::Const(y)) if f64::from_bits(y) < 0.0 => {
                let c = self.constant(-f64::from_bits(y));
                let p = self.mul(a, c);
                self.neg(p)
            }
            _ => self.add_node(Node::Mul(a.min(b), a.max(b))),
        }
    }

    /// The symbols of angle sum `joints` (two or more joints): its sine and
    /// cosine, numbered in the sum table on first use.
    pub fn sum(&mut self, joints: &[(Index, bool)]) -> (Id, Id) {
        let k = match self.sums.iter().position(|s| s == joints) {
            Some(k) => k,
            None => {
                self.sums.push(joints.to_vec());
                self.sums.len() - 1
            }
        };
        let k = u16::try_from(k).expect("fewer than 65 536 angle sums");
        (self.sym(Sym::SinSum(k)), self.sym(Sym::CosSum(k)))
    }

    /// Every node that `roots` depend on, in id order (children first),
    /// including the symbols the angle sums among them are built from.
    pub fn live(&self, roots: &[Id]) -> Vec<bool> {
        let mut live = vec![false; self.nodes.len()];
        let mut stack: Vec<Id> = roots.to_vec();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut live[id.0 as usize], true) {
                continue;
            }
            match self.node(id) {
                Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) => {
                    stack.extend([a, b]);
                }
                Node::Neg(a) => stack.push(a),
                Node::Const(_) | Node::Sym(_) => {}
            }
        }
        live
    }

    /// Evaluates node `id` with `env` giving each symbol's value.
    pub fn eval(&self, id: Id, env: &dyn Fn(Sym) -> f64) -> f64 {
        let mut memo: HashMap<Id, f64> = HashMap::new();
        self.eval_memo(id, env, &mut memo)
    }

    fn eval_memo(&self, id: Id, env: &dyn Fn(Sym) -> f64, memo: &mut HashMap<Id, f64>) -> f64 {
        if let Some(&x) = memo.get(&id) {
            return x;
        }
        let x = match self.node(id) {
            Node::Const(bits) => f64::from_bits(bits),
            Node::Sym(s) => env(s),
            Node::Add(a, b) => self.eval_memo(a, env, memo) + self.eval_memo(b, env, memo),
            Node::Sub(a, b) => self.eval_memo(a, env, memo) - self.eval_memo(b, env, memo),
            Node::Mul(a, b) => self.eval_memo(a, env, memo) * self.eval_memo(b, env, memo),
            Node::Neg(a) => -self.eval_memo(a, env, memo),
        };
        memo.insert(id, x);
        x
    }
}

/// The joints of angle sum `k` as a subscript: `23` as the books write a sum
/// of one-digit joints (the flag says so), else with their signs, `1−2` and
/// `10+11`, where juxtaposed digits would be ambiguous (`minus` is the
/// target's minus sign).
fn sum_joints(g: &Graph, k: u16, minus: &str) -> (String, bool) {
    let sum = &g.sums()[usize::from(k)];
    if sum.iter().all(|(j, neg)| !neg && j.get() < 9) {
        return (sum.iter().map(|(j, _)| j.to_string()).collect(), true);
    }
    let terms = sum
        .iter()
        .enumerate()
        .map(|(i, (j, neg))| match (i, neg) {
            (_, true) => format!("{minus}{j}"),
            (0, false) => format!("{j}"),
            (_, false) => format!("+{j}"),
        })
        .collect();
    (terms, false)
}

/// The name a symbol is printed with in tables: `S1`, `C23`, `q3`, `q̇2`,
/// `q̈2`, or the dimension's own name from `dims`.
pub fn symbol_name(g: &Graph, s: Sym, dims: &[String]) -> String {
    let sum = |k: u16| match sum_joints(g, k, "−") {
        (joints, true) => joints,
        (joints, false) => format!("({joints})"),
    };
    match s {
        Sym::Sin(k) => format!("S{k}"),
        Sym::Cos(k) => format!("C{k}"),
        Sym::SinSum(k) => format!("S{}", sum(k)),
        Sym::CosSum(k) => format!("C{}", sum(k)),
        Sym::Q(k) => format!("q{k}"),
        Sym::Rate(k) => format!("q̇{k}"),
        Sym::Accel(k) => format!("q̈{k}"),
        Sym::Dim(k) => dims[usize::from(k)].clone(),
    }
}

/// An expression of the graph written out in full, with the operator
/// precedence of ordinary algebra: what the tables print.
pub struct Infix<'a> {
    pub graph: &'a Graph,
    pub id: Id,
    pub dims: &'a [String],
    /// LaTeX (`s_{1} c_{23}`, `\dot{q}_{1}`) rather than the tables' text.
    pub latex: bool,
}

/// A symbol in LaTeX: `s_{1}`, `c_{23}`, `q_{3}`, `\dot{q}_{2}`, `\ddot{q}_{2}`;
/// a dimension `a_{2}` where its name is letters then digits, else upright.
pub fn latex_name(g: &Graph, s: Sym, dims: &[String]) -> String {
    let sum = |k: u16| sum_joints(g, k, "-").0;
    match s {
        Sym::Sin(k) => format!("s_{{{k}}}"),
        Sym::Cos(k) => format!("c_{{{k}}}"),
        Sym::SinSum(k) => format!("s_{{{}}}", sum(k)),
        Sym::CosSum(k) => format!("c_{{{}}}", sum(k)),
        Sym::Q(k) => format!("q_{{{k}}}"),
        Sym::Rate(k) => format!("\\dot{{q}}_{{{k}}}"),
        Sym::Accel(k) => format!("\\ddot{{q}}_{{{k}}}"),
        Sym::Dim(k) => {
            let name = &dims[usize::from(k)];
            let split = name
                .find(|c: char| c.is_ascii_digit())
                .unwrap_or(name.len());
            let (letters, digits) = name.split_at(split);
            let plain = letters.chars().all(|c| c.is_ascii_alphabetic())
                && digits.chars().all(|c| c.is_ascii_digit());
            match (plain, letters.chars().count(), digits.is_empty()) {
                (true, 1, true) => letters.to_owned(),
                (true, 1, false) => format!("{letters}_{{{digits}}}"),
                _ => format!("\\mathrm{{{}}}", name.replace('_', "\\_")),
            }
        }
    }
}

impl Infix<'_> {
    fn open(&self) -> &'static str {
        if self.latex { "\\left(" } else { "(" }
    }

    fn close(&self) -> &'static str {
        if self.latex { "\\right)" } else { ")" }
    }

    fn minus(&self) -> &'static str {
        if self.latex { "-" } else { "−" }
    }

    fn write(&self, f: &mut fmt::Formatter<'_>, id: Id, level: u8) -> fmt::Result {
        // Levels: 0 a sum's operand, 1 a product's operand, 2 a negation's.
        let g = self.graph;
        match g.node(id) {
            Node::Const(bits) => {
                let x = f64::from_bits(bits);
                let (open, close, minus) = (self.open(), self.close(), self.minus());
                if x < 0.0 && level > 0 {
                    write!(f, "{open}{minus}{}{close}", -x)
                } else if x < 0.0 {
                    write!(f, "{minus}{}", -x)
                } else {
                    write!(f, "{x}")
                }
            }
            Node::Sym(s) if self.latex => f.write_str(&latex_name(g, s, self.dims)),
            Node::Sym(s) => f.write_str(&symbol_name(g, s, self.dims)),
            Node::Add(a, b) | Node::Sub(a, b) => {
                let difference = matches!(g.node(id), Node::Sub(..));
                let op = match (difference, self.latex) {
                    (false, _) => " + ",
                    (true, false) => " − ",
                    (true, true) => " - ",
                };
                if level > 0 {
                    f.write_str(self.open())?;
                }
                self.write(f, a, 0)?;
                f.write_str(op)?;
                // The right operand of a difference keeps its own sums apart.
                if difference && matches!(g.node(b), Node::Add(..) | Node::Sub(..)) {
                    f.write_str(self.open())?;
                    self.write(f, b, 0)?;
                    f.write_str(self.close())?;
                } else {
                    self.write(f, b, 0)?;
                }
                if level > 0 {
                    f.write_str(self.close())?;
                }
                Ok(())
            }
            Node::Mul(..) => {
                // The whole product flattened, its factors in the order the
                // books write them: numbers, lengths, sines and cosines,
                // rates, then sums in parentheses (`2·a2C2q̇1`).
                let mut factors = Vec::new();
                let mut stack = vec![id];
                while let Some(x) = stack.pop() {
                    match g.node(x) {
                        Node::Mul(a, b) => stack.extend([b, a]),
                        _ => factors.push(x),
                    }
                }
                let rank = |id: &Id| match g.node(*id) {
                    Node::Const(_) => 0,
                    Node::Sym(Sym::Dim(_) | Sym::Q(_)) => 1,
                    Node::Sym(Sym::Rate(_) | Sym::Accel(_)) => 3,
                    Node::Sym(_) => 2,
                    _ => 4,
                };
                factors.sort_by_key(rank);
                if level > 1 {
                    f.write_str(self.open())?;
                }
                let mut previous_is_number = false;
                // Equal factors side by side as one power: `q3²S2`.
                let mut runs: Vec<(Id, usize)> = Vec::new();
                for &x in &factors {
                    match runs.last_mut() {
                        Some((y, n)) if *y == x => *n += 1,
                        _ => runs.push((x, 1)),
                    }
                }
                for (i, &(x, power)) in runs.iter().enumerate() {
                    let mut written = String::new();
                    {
                        use std::fmt::Write as _;
                        let shown = Infix {
                            graph: g,
                            id: x,
                            dims: self.dims,
                            latex: self.latex,
                        };
                        let _ = write!(written, "{}", Shown(&shown, 1));
                    }
                    // A dot after a number and before one: `2·S1`, `q̇2·0.5`.
                    if i > 0
                        && (previous_is_number || written.starts_with(|c: char| c.is_ascii_digit()))
                    {
                        f.write_str(if self.latex { " \\cdot " } else { "·" })?;
                    }
                    previous_is_number = matches!(g.node(x), Node::Const(_));
                    f.write_str(&written)?;
                    if power > 1 && self.latex {
                        write!(f, "^{{{power}}}")?;
                    } else if power > 1 {
                        const DIGITS: [char; 10] =
                            ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
                        let superscript: String = power
                            .to_string()
                            .bytes()
                            .map(|b| DIGITS[usize::from(b - b'0')])
                            .collect();
                        f.write_str(&superscript)?;
                    }
                }
                if level > 1 {
                    f.write_str(self.close())?;
                }
                Ok(())
            }
            Node::Neg(a) => {
                // `−ab` needs no parentheses; `−(a + b)` does.
                let sum = matches!(g.node(a), Node::Add(..) | Node::Sub(..));
                if level > 0 {
                    f.write_str(self.open())?;
                }
                f.write_str(self.minus())?;
                self.write(f, a, if sum { 2 } else { 1 })?;
                if level > 0 {
                    f.write_str(self.close())?;
                }
                Ok(())
            }
        }
    }
}

/// An [`Infix`] written at a precedence level.
struct Shown<'a, 'b>(&'a Infix<'b>, u8);

impl fmt::Display for Shown<'_, '_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.write(f, self.0.id, self.1)
    }
}

impl fmt::Display for Infix<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write(f, self.id, 0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Node `id` as the tables (or, `latex`, the LaTeX) write it.
    fn written(g: &Graph, id: Id, latex: bool) -> String {
        Infix {
            graph: g,
            id,
            dims: &[],
            latex,
        }
        .to_string()
    }

    #[test]
    fn folding_and_sharing() {
        let mut g = Graph::default();
        let s = g.sym(Sym::Sin(Index::new(0)));
        let c = g.sym(Sym::Cos(Index::new(0)));
        let (zero, one, minus) = (g.constant(0.0), g.constant(1.0), g.constant(-1.0));
        assert_eq!(g.mul(s, zero), zero);
        assert_eq!(g.mul(s, one), s);
        let ns = g.neg(s);
        assert_eq!(g.mul(minus, s), ns);
        assert_eq!(g.neg(ns), s);
        assert_eq!(g.add(s, zero), s);
        assert_eq!(g.sub(zero, s), ns);
        assert_eq!(g.sub(s, s), zero);
        assert_eq!(g.constant(-0.0), zero);
        // Commutative nodes are one node whatever the order.
        assert_eq!(g.mul(s, c), g.mul(c, s));
        assert_eq!(g.add(s, c), g.add(c, s));
        // Negations move outward, so the product is shared.
        let sc = g.mul(s, c);
        let nsc = g.mul(ns, c);
        assert_eq!(g.node(nsc), Node::Neg(sc));
        let a = g.add(c, ns);
        assert_eq!(g.node(a), Node::Sub(c, s));
        let two = g.constant(2.0);
        let three = g.constant(3.0);
        let six = g.mul(two, three);
        assert_eq!(g.value(six), Some(6.0));
        let m = g.constant(-2.0);
        let p = g.mul(m, s);
        let ps = g.mul(two, s);
        assert_eq!(g.node(p), Node::Neg(ps));
        // A negative constant on either side moves out; a positive one stays.
        assert_eq!(g.mul(s, m), p);
        assert_eq!(g.mul(s, two), ps);
        assert_eq!(g.mul(s, minus), ns);
        let env = |v: Sym| match v {
            Sym::Sin(_) => 0.6,
            _ => 0.8,
        };
        assert!((g.eval(p, &env) + 1.2).abs() < 1e-15);
        let id = g.sub(sc, p);
        assert_eq!(written(&g, id, false), "S1C1 + 2·S1");
    }

    #[test]
    fn sine_squared_plus_cosine_squared() {
        let mut g = Graph::default();
        let (s, c) = (
            g.sym(Sym::Sin(Index::new(1))),
            g.sym(Sym::Cos(Index::new(1))),
        );
        let q = g.sym(Sym::Q(Index::new(2)));
        let (ss, cc) = (g.mul(s, s), g.mul(c, c));
        let (a, b) = (g.mul(q, ss), g.mul(cc, q));
        assert_eq!(g.add(a, b), q);
        let one = g.constant(1.0);
        assert_eq!(g.add(ss, cc), one);
        // Not when the other factors differ.
        let (sc, x) = (g.mul(s, c), g.mul(q, cc));
        let y = g.mul(q, sc);
        let sum = g.add(x, y);
        assert!(matches!(g.node(sum), Node::Add(..)));
        let qq = g.mul(q, q);
        let p = g.mul(qq, s);
        assert_eq!(written(&g, p, false), "q3²S2");
        assert_eq!(written(&g, p, true), "q_{3}^{2}s_{2}");
        // Partners with different other factors, or the same square twice,
        // are not a Pythagorean pair.
        let r = g.sym(Sym::Q(Index::new(0)));
        let (qs, rc) = (g.mul(q, ss), g.mul(r, cc));
        let sum = g.add(qs, rc);
        assert!(matches!(g.node(sum), Node::Add(..)));
        let twice = g.add(qs, qs);
        assert_eq!(g.node(twice), Node::Add(qs, qs));
    }

    #[test]
    fn constants_fold_and_a_negative_one_is_subtracted() {
        let mut g = Graph::default();
        let q = g.sym(Sym::Q(Index::new(0)));
        let (a, b) = (g.constant(0.25), g.constant(-0.5));
        let sum = g.add(a, b);
        assert_eq!(g.value(sum), Some(-0.25));
        let difference = g.sub(a, b);
        assert_eq!(g.value(difference), Some(0.75));
        // Two positive constants too (no arm for a negative one applies).
        let half = g.constant(0.5);
        let (sum, difference) = (g.add(a, a), g.sub(a, half));
        assert_eq!(
            (g.value(sum), g.value(difference)),
            (Some(0.5), Some(-0.25))
        );
        // `q + (−0.5)` and `(−0.5) + q` are `q − 0.5`; `q + 0.25` stays a sum.
        let right = g.add(q, b);
        assert_eq!(g.node(right), Node::Sub(q, half));
        let left = g.add(b, q);
        assert_eq!(g.node(left), Node::Sub(q, half));
        let plus = g.add(q, a);
        assert_eq!(g.node(plus), Node::Add(a.min(q), a.max(q)));
        let plus = g.add(a, q);
        assert_eq!(g.node(plus), Node::Add(a.min(q), a.max(q)));
        assert_eq!(written(&g, right, false), "q1 − 0.5");
        // `q − (−0.5)` is `q + 0.5`; `(−0.5) − q` stays a difference.
        let plus = g.sub(q, b);
        assert_eq!(g.node(plus), Node::Add(half.min(q), half.max(q)));
        let minus = g.sub(b, q);
        assert_eq!(g.node(minus), Node::Sub(b, q));
    }

    #[test]
    fn a_product_is_written_numbers_lengths_trigonometry_rates() {
        let mut g = Graph::default();
        // Built in the opposite order, so that id order does not give it.
        let qdd = g.sym(Sym::Accel(Index::new(1)));
        let qd = g.sym(Sym::Rate(Index::new(0)));
        let s = g.sym(Sym::Sin(Index::new(1)));
        let q = g.sym(Sym::Q(Index::new(2)));
        let two = g.constant(2.0);
        let (a, b) = (g.mul(qdd, qd), g.mul(s, q));
        let ab = g.mul(a, b);
        let p = g.mul(ab, two);
        assert_eq!(written(&g, p, false), "2·q3S2q̈2q̇1");
    }

    #[test]
    fn symbols_are_named_without_ambiguity() {
        let mut g = Graph::default();
        let j = Index::new;
        let sums = [
            g.sum(&[(j(1), false), (j(2), false)]),
            g.sum(&[(j(0), false), (j(1), true)]),
            g.sum(&[(j(7), false), (j(8), false)]),
            g.sum(&[(j(8), false), (j(9), false)]),
            g.sum(&[(j(0), true), (j(10), false)]),
        ];
        let dims: Vec<String> = ["a2", "l", "l_2", "a2b", "d10", "L"]
            .map(String::from)
            .to_vec();
        let names = |latex: bool| -> Vec<String> {
            (0..sums.len() as u16)
                .flat_map(|k| [Sym::SinSum(k), Sym::CosSum(k)])
                .chain((0..dims.len() as u16).map(Sym::Dim))
                .chain([Sym::Sin(j(0)), Sym::Cos(j(11)), Sym::Q(j(2))])
                .chain([Sym::Rate(j(3)), Sym::Accel(j(4))])
                .map(|s| {
                    if latex {
                        latex_name(&g, s, &dims)
                    } else {
                        symbol_name(&g, s, &dims)
                    }
                })
                .collect()
        };
        assert_eq!(
            names(false),
            [
                "S23",
                "C23",
                "S(1−2)",
                "C(1−2)",
                "S89",
                "C89",
                "S(9+10)",
                "C(9+10)",
                "S(−1+11)",
                "C(−1+11)",
                "a2",
                "l",
                "l_2",
                "a2b",
                "d10",
                "L",
                "S1",
                "C12",
                "q3",
                "q̇4",
                "q̈5"
            ]
        );
        assert_eq!(
            names(true),
            [
                "s_{23}",
                "c_{23}",
                "s_{1-2}",
                "c_{1-2}",
                "s_{89}",
                "c_{89}",
                "s_{9+10}",
                "c_{9+10}",
                "s_{-1+11}",
                "c_{-1+11}",
                "a_{2}",
                "l",
                "\\mathrm{l\\_2}",
                "\\mathrm{a2b}",
                "d_{10}",
                "L",
                "s_{1}",
                "c_{12}",
                "q_{3}",
                "\\dot{q}_{4}",
                "\\ddot{q}_{5}"
            ]
        );
    }
}
