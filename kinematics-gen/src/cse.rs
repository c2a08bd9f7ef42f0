//! Common-subexpression sharing. Polynomials are factored Horner-style
//! (common factors first, then the most frequent symbol) into a hash-consed
//! arena in the manner of egg: a node is stored once, children always precede
//! their parents, so equal subexpressions across all outputs of a function are
//! one node and the temporaries come out in a deterministic topological order.
//!
//! The products the factoring leaves are then planned together ([`Dag::shared`]):
//! a product is built on a product that is needed anyway where one divides it
//! (`S1S2S3 = S2 · S1S3` when `S1S3` is itself an entry), and otherwise on the
//! pair of factors most of the remaining products share (`C2θ̇1` in both
//! `C2S3θ̇1` and `C2C3θ̇1`), so each product costs one multiplication.

use crate::poly::{Mono, Poly, Var};
use std::collections::{BTreeMap, BTreeSet, HashMap};

/// Index of a node in a [`Dag`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Id(pub usize);

/// One operation. Commutative operations store their children in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Node {
    /// A symbol.
    Var(Var),
    /// A non-negative integer constant.
    Int(i64),
    /// `1 / x`.
    Recip(Id),
    /// `−x`.
    Neg(Id),
    /// `x + y`.
    Add(Id, Id),
    /// `x − y`.
    Sub(Id, Id),
    /// `x · y`.
    Mul(Id, Id),
}

/// Arithmetic cost of evaluating some outputs of a shared expression graph, every shared node
/// counted once.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCount {
    /// Multiplications.
    pub mul: usize,
    /// Additions and subtractions.
    pub add: usize,
    /// Negations.
    pub neg: usize,
    /// Divisions (reciprocals).
    pub div: usize,
    /// Angles whose sine or cosine is needed: one `sin_cos` each.
    pub sin_cos: usize,
}

impl OpCount {
    /// Multiplications + additions + negations.
    pub fn arithmetic(&self) -> usize {
        self.mul + self.add + self.neg
    }
}

/// A hash-consed expression arena.
#[derive(Clone, Debug, Default)]
pub struct Dag {
    nodes: Vec<Node>,
    index: HashMap<Node, Id>,
    /// How to split a product of positive powers into two products.
    plan: BTreeMap<Mono, (Mono, Mono)>,
    /// The products of positive powers asked for, when recording.
    wanted: Option<BTreeSet<Mono>>,
    /// Whether a negated output stays a negation rather than being rewritten
    /// without one (`−(a − b) = b − a`).
    keep_negations: bool,
}

/// A node that stands for `−node` when `neg` is set.
#[derive(Clone, Copy)]
struct Signed {
    neg: bool,
    id: Id,
}

impl Dag {
    /// The nodes, children before parents.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// The node with this id.
    pub fn node(&self, id: Id) -> Node {
        self.nodes[id.0]
    }

    /// Interns a node, returning the existing id for an equal one.
    pub fn add(&mut self, node: Node) -> Id {
        let node = match node {
            Node::Add(a, b) if b < a => Node::Add(b, a),
            Node::Mul(a, b) if b < a => Node::Mul(b, a),
            n => n,
        };
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        let id = Id(self.nodes.len());
        self.nodes.push(node);
        self.index.insert(node, id);
        id
    }

    /// The outputs `ps` as one DAG with their roots: factored, then built
    /// again with the products planned over everything the factoring asked
    /// for. Which outputs are built first, and whether a negated output is
    /// rewritten (`−(a − b) = b − a`) or negated, decide what later outputs
    /// can reuse, so four combinations (outputs in order or shortest first,
    /// each way with negations) are built and the cheapest is kept, ties to
    /// the first. Over the 24 sequences these four reach the best of the six
    /// orders tried (longest first never did better).
    pub fn shared(ps: &[Poly]) -> (Dag, Vec<Id>) {
        let mut dry = Dag {
            wanted: Some(BTreeSet::new()),
            ..Dag::default()
        };
        for p in ps {
            dry.poly(p);
        }
        let plan = plan(&dry.wanted.unwrap_or_default());
        let in_order: Vec<usize> = (0..ps.len()).collect();
        let mut shortest_first = in_order.clone();
        shortest_first.sort_by_key(|&i| (ps[i].len(), i));
        let mut best: Option<(usize, Dag, Vec<Id>)> = None;
        for order in [&in_order, &shortest_first] {
            for keep_negations in [false, true] {
                let mut dag = Dag {
                    plan: plan.clone(),
                    keep_negations,
                    ..Dag::default()
                };
                let mut roots = vec![Id(0); ps.len()];
                for &i in order {
                    roots[i] = dag.poly(&ps[i]);
                }
                let n = dag.count(&roots);
                let cost = n.arithmetic() + n.div;
                if best.as_ref().is_none_or(|(b, _, _)| cost < *b) {
                    best = Some((cost, dag, roots));
                }
            }
        }
        let (_, dag, roots) = best.expect("at least one candidate");
        (dag, roots)
    }

    /// Adds `p`, factored, and returns the node computing it.
    pub fn poly(&mut self, p: &Poly) -> Id {
        let s = self.signed(p);
        if !s.neg {
            return s.id;
        }
        let rewritten = if self.keep_negations {
            None
        } else {
            self.negated(s.id)
        };
        rewritten.unwrap_or_else(|| self.add(Node::Neg(s.id)))
    }

    /// A node equal to `−id` built without a negation, where one exists:
    /// `−(a − b) = b − a`, and a product with such a factor.
    fn negated(&mut self, id: Id) -> Option<Id> {
        match self.node(id) {
            Node::Sub(a, b) => Some(self.add(Node::Sub(b, a))),
            Node::Mul(a, b) => match self.negated(b) {
                Some(nb) => Some(self.add(Node::Mul(a, nb))),
                None => self.negated(a).map(|na| self.add(Node::Mul(na, b))),
            },
            _ => None,
        }
    }

    fn signed(&mut self, p: &Poly) -> Signed {
        let Some((_, lead)) = p.terms().next() else {
            return self.plain(Node::Int(0));
        };
        if lead < 0 {
            let s = self.signed(&-p);
            return Signed { neg: !s.neg, ..s };
        }
        let g = p.terms().fold(0, |g, (_, c)| gcd(g, c.abs()));
        if g > 1 {
            let inner = scale_down(p, g);
            let k = self.plain(Node::Int(g));
            let rest = self.signed(&inner);
            return self.times(k, rest);
        }
        if p.len() == 1 {
            let (m, _) = p.terms().next().expect("one term");
            return self.mono(m);
        }
        let common = common_factor(p);
        if common != Mono::ONE {
            let factor = self.mono(&common);
            let rest = self.signed(&p.times_mono(&Mono::ONE.over(&common)));
            return self.times(factor, rest);
        }
        match most_frequent_factor(p) {
            Some(f) => {
                let (with, without) = split(p, &f);
                let factor = self.mono(&f);
                let inner = self.signed(&with.times_mono(&Mono::ONE.over(&f)));
                let product = self.times(factor, inner);
                let rest = self.signed(&without);
                self.plus(product, rest)
            }
            None => {
                let mut terms = p
                    .terms()
                    .map(|(m, c)| Poly::term(m.clone(), c))
                    .collect::<Vec<_>>()
                    .into_iter();
                let first = self.signed(&terms.next().expect("two terms"));
                terms.fold(first, |acc, t| {
                    let t = self.signed(&t);
                    self.plus(acc, t)
                })
            }
        }
    }

    fn plain(&mut self, node: Node) -> Signed {
        Signed {
            neg: false,
            id: self.add(node),
        }
    }

    fn times(&mut self, a: Signed, b: Signed) -> Signed {
        Signed {
            neg: a.neg != b.neg,
            id: self.product_of(a.id, b.id),
        }
    }

    /// `a · b`, reassociated onto an existing product where one of the
    /// factors of `b` (or `a`) already multiplies the other side:
    /// `a · (c · d) = c · (a · d)` when `a · d` is a node.
    fn product_of(&mut self, a: Id, b: Id) -> Id {
        for (x, y) in [(a, b), (b, a)] {
            if let Node::Mul(c, d) = self.node(y) {
                for (keep, other) in [(c, d), (d, c)] {
                    let pair = if other < x {
                        Node::Mul(other, x)
                    } else {
                        Node::Mul(x, other)
                    };
                    if let Some(&e) = self.index.get(&pair) {
                        return self.add(Node::Mul(keep, e));
                    }
                }
            }
        }
        self.add(Node::Mul(a, b))
    }

    fn plus(&mut self, a: Signed, b: Signed) -> Signed {
        match (a.neg, b.neg) {
            (false, false) => self.plain(Node::Add(a.id, b.id)),
            (false, true) => self.plain(Node::Sub(a.id, b.id)),
            (true, false) => self.plain(Node::Sub(b.id, a.id)),
            (true, true) => Signed {
                neg: true,
                id: self.add(Node::Add(a.id, b.id)),
            },
        }
    }

    /// A product of symbols: the positive powers as planned (or in symbol
    /// order), then the reciprocals.
    fn mono(&mut self, m: &Mono) -> Signed {
        let mut positive = Mono::ONE;
        let mut recips = Vec::new();
        for (v, e) in m.factors() {
            if e > 0 {
                positive = positive.shift(v, e);
            } else {
                let leaf = self.add(Node::Var(v));
                let r = self.add(Node::Recip(leaf));
                recips.extend(std::iter::repeat_n(r, e.unsigned_abs() as usize));
            }
        }
        if let Some(w) = &mut self.wanted
            && positive.degree() >= 2
        {
            w.insert(positive.clone());
        }
        let mut it = self.product(&positive).into_iter().chain(recips);
        let Some(first) = it.next() else {
            return self.plain(Node::Int(1));
        };
        let id = it.fold(first, |acc, f| self.add(Node::Mul(acc, f)));
        Signed { neg: false, id }
    }

    /// The node of a product of positive powers, `None` for the empty one.
    fn product(&mut self, m: &Mono) -> Option<Id> {
        if let Some((a, b)) = self.plan.get(m).cloned() {
            let (a, b) = (self.product(&a)?, self.product(&b)?);
            return Some(self.add(Node::Mul(a, b)));
        }
        let mut leaves = Vec::new();
        for (v, e) in m.factors() {
            let leaf = self.add(Node::Var(v));
            leaves.extend(std::iter::repeat_n(leaf, e.unsigned_abs() as usize));
        }
        let mut it = leaves.into_iter();
        let first = it.next()?;
        Some(it.fold(first, |acc, f| self.add(Node::Mul(acc, f))))
    }

    /// The cost of computing `roots`.
    pub fn count(&self, roots: &[Id]) -> OpCount {
        let live = self.live(roots);
        let mut n = OpCount::default();
        let mut angles = std::collections::BTreeSet::new();
        for (i, node) in self.nodes.iter().enumerate() {
            if !live[i] {
                continue;
            }
            match node {
                Node::Mul(..) => n.mul += 1,
                Node::Add(..) | Node::Sub(..) => n.add += 1,
                Node::Neg(_) => n.neg += 1,
                Node::Recip(_) => n.div += 1,
                Node::Var(Var::Sin(k) | Var::Cos(k) | Var::HalfSin(k) | Var::HalfCos(k)) => {
                    angles.insert(*k);
                }
                Node::Var(_) | Node::Int(_) => {}
            }
        }
        n.sin_cos = angles.len();
        n
    }

    /// Which nodes `roots` depend on.
    pub fn live(&self, roots: &[Id]) -> Vec<bool> {
        let mut live = vec![false; self.nodes.len()];
        for r in roots {
            live[r.0] = true;
        }
        for i in (0..self.nodes.len()).rev() {
            if !live[i] {
                continue;
            }
            match self.nodes[i] {
                Node::Recip(a) | Node::Neg(a) => live[a.0] = true,
                Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) => {
                    live[a.0] = true;
                    live[b.0] = true;
                }
                Node::Var(_) | Node::Int(_) => {}
            }
        }
        live
    }

    /// Evaluates node `id` with `value` giving each symbol's value.
    #[cfg(test)]
    pub fn eval(&self, id: Id, value: &impl Fn(Var) -> f64) -> f64 {
        match self.node(id) {
            Node::Var(v) => value(v),
            Node::Int(k) => k as f64,
            Node::Recip(a) => 1.0 / self.eval(a, value),
            Node::Neg(a) => -self.eval(a, value),
            Node::Add(a, b) => self.eval(a, value) + self.eval(b, value),
            Node::Sub(a, b) => self.eval(a, value) - self.eval(b, value),
            Node::Mul(a, b) => self.eval(a, value) * self.eval(b, value),
        }
    }
}

/// Whether `d` divides `m` (both of positive powers).
fn divides(d: &Mono, m: &Mono) -> bool {
    d.factors().all(|(v, e)| m.exp(v) >= e)
}

/// The products of two symbols dividing `m`.
fn pairs(m: &Mono) -> Vec<Mono> {
    let f: Vec<(Var, i8)> = m.factors().collect();
    let mut out = Vec::new();
    for (i, (a, ea)) in f.iter().enumerate() {
        if *ea >= 2 {
            out.push(Mono::var(*a).shift(*a, 1));
        }
        for (b, _) in &f[i + 1..] {
            out.push(Mono::var(*a).times(&Mono::var(*b)));
        }
    }
    out
}

/// Splits every product of three or more factors into two, lowest degree
/// first: on the largest product already needed that divides it, else on the
/// pair of symbols dividing the most products still to split (ties to the
/// first in order), which then is needed too.
fn plan(wanted: &BTreeSet<Mono>) -> BTreeMap<Mono, (Mono, Mono)> {
    let mut have: BTreeSet<Mono> = wanted.clone();
    let mut todo: BTreeSet<(u32, Mono)> = wanted
        .iter()
        .filter(|m| m.degree() >= 3)
        .map(|m| (m.degree(), m.clone()))
        .collect();
    let mut plan = BTreeMap::new();
    while let Some((_, m)) = todo.pop_first() {
        let reuse = have
            .iter()
            .filter(|d| **d != m && d.degree() >= 2 && divides(d, &m))
            .max_by_key(|d| d.degree())
            .cloned();
        let part = reuse.unwrap_or_else(|| {
            pairs(&m)
                .into_iter()
                .max_by_key(|p| {
                    let n = todo.iter().filter(|(_, t)| divides(p, t)).count();
                    (n, std::cmp::Reverse(p.clone()))
                })
                .expect("a product of three factors has a pair")
        });
        let rest = m.over(&part);
        for piece in [&part, &rest] {
            if piece.degree() >= 2 && have.insert(piece.clone()) && piece.degree() >= 3 {
                todo.insert((piece.degree(), piece.clone()));
            }
        }
        plan.insert(m, (part, rest));
    }
    plan
}

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 { a } else { gcd(b, a % b) }
}

fn scale_down(p: &Poly, g: i64) -> Poly {
    let mut q = Poly::zero();
    for (m, c) in p.terms() {
        q.add_term(m.clone(), c / g);
    }
    q
}

/// The largest monomial dividing every term: per symbol, the smallest positive
/// power common to all terms, or the reciprocal power common to all.
fn common_factor(p: &Poly) -> Mono {
    let mut common = Mono::ONE;
    for v in p.vars() {
        let exps: Vec<i8> = p.terms().map(|(m, _)| m.exp(v)).collect();
        let (lo, hi) = (
            exps.iter().copied().min().unwrap_or(0),
            exps.iter().copied().max().unwrap_or(0),
        );
        if lo > 0 {
            common = common.shift(v, lo);
        } else if hi < 0 {
            common = common.shift(v, hi);
        }
    }
    common
}

/// The single symbol (or reciprocal) that occurs in the most terms, if some
/// occurs in at least two; ties go to the first in symbol order.
fn most_frequent_factor(p: &Poly) -> Option<Mono> {
    let mut best: Option<(usize, Mono)> = None;
    for v in p.vars() {
        for sign in [1i8, -1] {
            let n = p.terms().filter(|(m, _)| m.exp(v).signum() == sign).count();
            if n >= 2 && best.as_ref().is_none_or(|(b, _)| n > *b) {
                best = Some((n, Mono::ONE.shift(v, sign)));
            }
        }
    }
    best.map(|(_, m)| m)
}

/// The terms containing the factor `f` (a single symbol or reciprocal), and
/// the others.
fn split(p: &Poly, f: &Mono) -> (Poly, Poly) {
    let (v, sign) = f.factors().next().expect("a single factor");
    let (mut with, mut without) = (Poly::zero(), Poly::zero());
    for (m, c) in p.terms() {
        if m.exp(v).signum() == sign {
            with.add_term(m.clone(), c);
        } else {
            without.add_term(m.clone(), c);
        }
    }
    (with, without)
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinematics_spec::Along;

    fn p(s: &str) -> Poly {
        s.parse().unwrap()
    }

    fn value(v: Var) -> f64 {
        let k = v.index().get() as f64 + 1.0;
        match v {
            Var::Sin(_) => 0.3 * k,
            Var::Cos(_) => -0.7 + 0.1 * k,
            Var::HalfSin(_) => 0.2 * k,
            Var::HalfCos(_) => 0.9 - 0.1 * k,
            Var::Rate(_) => 1.5 - k,
            Var::Accel(_) => 0.25 * k,
            Var::Omega(Along::Body, _) => 2.0 - 0.5 * k,
            Var::OmegaDot(Along::Body, _) => 0.5 + 0.125 * k,
            Var::Omega(Along::Base, _) => 1.0 - 0.75 * k,
            Var::OmegaDot(Along::Base, _) => -0.5 + 0.375 * k,
        }
    }

    /// Kamman's body 3-2-1 matrix: each triple product reuses the pair
    /// product that is an entry of its own (`S1S2S3 = S2 · S1S3`), so the
    /// twelve products cost twelve multiplications.
    #[test]
    fn triple_products_reuse_needed_pairs() {
        let entries = [
            "C1C2",
            "S1C2",
            "-S2",
            "C1S2S3 - S1C3",
            "S1S2S3 + C1C3",
            "C2S3",
            "C1S2C3 + S1S3",
            "S1S2C3 - C1S3",
            "C2C3",
        ]
        .map(p);
        let (dag, roots) = Dag::shared(&entries);
        let n = dag.count(&roots);
        assert_eq!((n.mul, n.add, n.neg), (12, 4, 1));
        for (r, e) in roots.iter().zip(&entries) {
            assert!((dag.eval(*r, &value) - e.eval(value)).abs() < 1e-12);
        }
        let plan = plan(&BTreeSet::from(
            ["S1S3", "S1S2S3"].map(|s| p(s).terms().next().unwrap().0.clone()),
        ));
        assert_eq!(
            plan.values().next().map(|(a, _)| text(a)),
            Some("S1S3".to_owned())
        );
    }

    /// Without a needed divisor, the pair most products share: `C2θ̇1`.
    #[test]
    fn shared_pairs_are_the_most_frequent() {
        let omega = ["-S2θ̇1 + θ̇3", "C2S3θ̇1 + C3θ̇2", "C2C3θ̇1 - S3θ̇2"].map(p);
        let (dag, roots) = Dag::shared(&omega);
        let n = dag.count(&roots);
        assert_eq!(n.arithmetic(), 9);
        let (single, single_roots) = {
            let mut d = Dag::default();
            let r: Vec<Id> = omega.iter().map(|e| d.poly(e)).collect();
            (d, r)
        };
        assert_eq!(single.count(&single_roots).arithmetic(), 10);
    }

    fn text(m: &Mono) -> String {
        crate::emit::text::poly(&Poly::term(m.clone(), 1))
    }

    #[test]
    fn dag_evaluates_to_the_polynomial() {
        for s in [
            "C1C2",
            "-S2θ̇1 + θ̇3",
            "ω1 + (S2S3ω2 + S2C3ω3)/C2",
            "-2S1C1 - 2S1^2C2 + 3",
            "-S1 - C1",
            "C1S3 - S1S2C3",
            "-(C1S3 - S1S2C3)/C2",
            "0",
            "1",
        ] {
            let poly = p(s);
            let mut dag = Dag::default();
            let id = dag.poly(&poly);
            let (a, b) = (dag.eval(id, &value), poly.eval(value));
            assert!((a - b).abs() < 1e-12, "{s}: {a} vs {b}");
        }
    }

    #[test]
    fn shared_subexpressions_are_one_node() {
        let mut dag = Dag::default();
        let r1 = dag.poly(&p("(S3ω2 + C3ω3)/C2"));
        let r3 = dag.poly(&p("ω1 + S2(S3ω2 + C3ω3)/C2"));
        let count = dag.count(&[r1, r3]);
        // 1/C2, S3ω2, C3ω3, their sum, its product with 1/C2, that times S2, + ω1.
        assert_eq!(
            count,
            OpCount {
                mul: 4,
                add: 2,
                neg: 0,
                div: 1,
                sin_cos: 2
            }
        );
    }

    #[test]
    fn a_negated_difference_is_the_reversed_difference() {
        let mut dag = Dag::default();
        let id = dag.poly(&p("S1S2C3 - C1S3"));
        assert!(matches!(dag.node(id), Node::Sub(..)));
        assert_eq!(
            dag.count(&[id]),
            OpCount {
                mul: 3,
                add: 1,
                neg: 0,
                div: 0,
                sin_cos: 3
            }
        );
        let id = dag.poly(&p("(C1S3 - S1S2C3)/C2"));
        let neg = dag.poly(&p("(S1S2C3 - C1S3)/C2"));
        assert_eq!(dag.count(&[neg]).neg, 0);
        assert_ne!(id, neg);
    }

    #[test]
    fn a_shared_reciprocal_is_factored_out() {
        let mut dag = Dag::default();
        let id = dag.poly(&p("S1/C2 + S3/C2 + C1"));
        assert_eq!(
            dag.count(&[id]),
            OpCount {
                mul: 1,
                add: 2,
                neg: 0,
                div: 1,
                sin_cos: 3
            }
        );
    }

    #[test]
    fn arithmetic_counts_mul_add_and_neg() {
        let n = OpCount {
            mul: 5,
            add: 3,
            neg: 2,
            div: 7,
            sin_cos: 11,
        };
        assert_eq!(n.arithmetic(), 10);
    }

    #[test]
    fn interning_is_deterministic_and_commutative() {
        let mut dag = Dag::default();
        let a = dag.add(Node::Var(Var::sin(0)));
        let b = dag.add(Node::Var(Var::cos(0)));
        assert_eq!(dag.add(Node::Mul(a, b)), dag.add(Node::Mul(b, a)));
        assert_eq!(dag.add(Node::Add(b, a)), dag.add(Node::Add(a, b)));
        assert_ne!(dag.add(Node::Sub(a, b)), dag.add(Node::Sub(b, a)));
        assert_eq!(dag.nodes().len(), 6);
    }

    /// An output and its negation: rewriting `−C1(S2 − S3)` without a
    /// negation builds `C1(S3 − S2)`, two operations, where keeping it costs
    /// one; the in-order candidate without negations comes first, so only
    /// comparing the candidates' costs keeps the cheaper.
    #[test]
    fn the_cheapest_candidate_is_kept() {
        let outputs = ["C1S2 - C1S3", "C1S3 - C1S2"].map(p);
        let (dag, roots) = Dag::shared(&outputs);
        let n = dag.count(&roots);
        assert_eq!((n.mul, n.add, n.neg, n.div), (1, 1, 1, 0));
        for (r, e) in roots.iter().zip(&outputs) {
            assert!((dag.eval(*r, &value) - e.eval(value)).abs() < 1e-12);
        }
        let mut first = Dag::default();
        let first_roots: Vec<Id> = outputs.iter().map(|e| first.poly(e)).collect();
        assert_eq!(first.count(&first_roots).arithmetic(), 4);
    }

    /// A piece of one split is reused by a later one: `S1S2S3` splits on
    /// `S1S2` (the pair that also divides `S1S2C1C2C3`), which is then the
    /// largest product already needed dividing `S1S2C1C2C3`: five products
    /// in all, where splitting the second on its own pairs would take six.
    #[test]
    fn the_pieces_of_a_split_are_reused() {
        let outputs = ["S1S2S3", "S1S2C1C2C3"].map(p);
        let (dag, roots) = Dag::shared(&outputs);
        assert_eq!(dag.count(&roots).mul, 5);
        for (r, e) in roots.iter().zip(&outputs) {
            assert!((dag.eval(*r, &value) - e.eval(value)).abs() < 1e-12);
        }
    }
}
