//! The straight-line programs of the chain engine, run without a compiler:
//! the run-time [`Chain`](crate::Chain) derives its programs with the same
//! engine as `chain!` and evaluates them here.
//!
//! A program (`kinematics_gen::chain::program::Program`) is compiled once
//! into register code: every constant, symbol and temporary gets a register,
//! and each statement becomes one instruction on registers. Evaluation then
//! runs the sines and cosines of the joints in `sin_cos::packed` calls of up
//! to four angles, exactly as the generated code does, and the instructions
//! in the program's order, so a row's results are the `chain!` type's to the
//! bit. Over many rows the instructions run on [`LANES`] rows at once, each
//! register an array of lanes, so the cost of decoding an instruction is
//! shared and the arithmetic vectorises.

use alloc::vec;
use alloc::vec::Vec;
use kinematics_gen::chain::derive::ChainKinematics;
use kinematics_gen::chain::expr::{Id, Sym};
use kinematics_gen::chain::program::{Op, Operand, Program, Target};

/// Rows evaluated together by [`Code::run_lanes`].
pub(crate) const LANES: usize = 16;

/// Where an input register is read from.
#[derive(Clone, Copy, Debug)]
enum Source {
    Q(usize),
    Rate(usize),
    Accel(usize),
    Dimension(usize),
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    Add,
    Sub,
    Mul,
    Neg,
    /// A product and the sum or difference that reads it next, fused into
    /// one instruction (both values stored, each rounded as when apart):
    /// `mid = a·b`, then `to = mid + c`, `mid − c` or `c − mid`.
    MulAdd,
    MulSub,
    MulSubFrom,
}

#[derive(Clone, Copy, Debug)]
struct Instruction {
    kind: Kind,
    a: u32,
    b: u32,
    c: u32,
    mid: u32,
    to: u32,
}

/// Fuses each product with the sum or difference right after it that reads
/// it, so that one decoded instruction does both.
fn fuse(instructions: Vec<Instruction>) -> Vec<Instruction> {
    let mut out: Vec<Instruction> = Vec::with_capacity(instructions.len());
    for i in instructions {
        if let Some(last) = out.last_mut()
            && last.kind == Kind::Mul
            && matches!(i.kind, Kind::Add | Kind::Sub)
            && (i.a == last.to) != (i.b == last.to)
        {
            let (kind, c) = match (i.kind, i.a == last.to) {
                (Kind::Add, true) => (Kind::MulAdd, i.b),
                (Kind::Add, false) => (Kind::MulAdd, i.a),
                (_, true) => (Kind::MulSub, i.b),
                (_, false) => (Kind::MulSubFrom, i.a),
            };
            *last = Instruction {
                kind,
                c,
                mid: last.to,
                to: i.to,
                ..*last
            };
            continue;
        }
        out.push(i);
    }
    out
}

/// One joint's sine and cosine registers, either unused.
type Trig = (usize, Option<u32>, Option<u32>);

/// A compiled program.
#[derive(Clone, Debug)]
pub(crate) struct Code {
    registers: usize,
    constants: Vec<(u32, f64)>,
    trig: Vec<Vec<Trig>>,
    inputs: Vec<(u32, Source)>,
    instructions: Vec<Instruction>,
    outputs: Vec<u32>,
}

/// The registers handed out while compiling.
#[derive(Default)]
struct Allocation {
    next: u32,
    symbols: Vec<(Sym, u32)>,
    temporaries: Vec<u32>,
    constants: Vec<(u32, f64)>,
}

impl Allocation {
    fn fresh(&mut self) -> u32 {
        self.next += 1;
        self.next - 1
    }

    fn symbol(&mut self, s: Sym) -> u32 {
        if let Some(&(_, r)) = self.symbols.iter().find(|(t, _)| *t == s) {
            return r;
        }
        let r = self.fresh();
        self.symbols.push((s, r));
        r
    }

    fn operand(&mut self, o: Operand) -> u32 {
        match o {
            Operand::Const(x) => {
                if let Some(&(r, _)) = self
                    .constants
                    .iter()
                    .find(|(_, c)| c.to_bits() == x.to_bits())
                {
                    return r;
                }
                let r = self.fresh();
                self.constants.push((r, x));
                r
            }
            Operand::Sym(s) => self.symbol(s),
            Operand::Temp(n) => self.temporaries[n - 1],
        }
    }
}

/// The rows a program reads: joint values, rates, accelerations (each `dof`
/// long, unused ones empty) and the named dimensions' values.
#[derive(Clone, Copy)]
pub(crate) struct Row<'a> {
    pub q: &'a [f64],
    pub qd: &'a [f64],
    pub qdd: &'a [f64],
    pub dimensions: &'a [f64],
}

impl Code {
    /// Compiles the program of `roots`.
    pub(crate) fn new(k: &ChainKinematics, roots: &[Id]) -> Code {
        let p = Program::new(k, roots);
        let mut a = Allocation::default();
        let trig = p
            .trig
            .chunks(4)
            .map(|chunk| {
                chunk
                    .iter()
                    .map(|&(j, sin, cos)| {
                        let s = sin.then(|| a.symbol(Sym::Sin(j)));
                        let c = cos.then(|| a.symbol(Sym::Cos(j)));
                        (j.get(), s, c)
                    })
                    .collect()
            })
            .collect();
        let inputs = p
            .inputs
            .iter()
            .map(|&s| {
                let from = match s {
                    Sym::Q(j) => Source::Q(j.get()),
                    Sym::Rate(j) => Source::Rate(j.get()),
                    Sym::Accel(j) => Source::Accel(j.get()),
                    Sym::Dim(d) => Source::Dimension(usize::from(d)),
                    _ => unreachable!("sines and cosines are computed, not read"),
                };
                (a.symbol(s), from)
            })
            .collect();
        let mut instructions = Vec::with_capacity(p.statements.len());
        for &(target, op) in &p.statements {
            let (kind, x, y) = match op {
                Op::Add(x, y) => (Kind::Add, x, y),
                Op::Sub(x, y) => (Kind::Sub, x, y),
                Op::Mul(x, y) => (Kind::Mul, x, y),
                Op::Neg(x) => (Kind::Neg, x, x),
                // An angle sum bound to its name: the name reads the value's
                // register, no instruction.
                Op::Copy(x) => {
                    let Target::Sym(s) = target else {
                        unreachable!("a copy binds an angle sum")
                    };
                    let r = a.operand(x);
                    debug_assert!(
                        a.symbols.iter().all(|(t, _)| *t != s),
                        "{s:?} read before it is bound"
                    );
                    a.symbols.push((s, r));
                    continue;
                }
            };
            let (x, y) = (a.operand(x), a.operand(y));
            let to = match target {
                Target::Temp(n) => {
                    debug_assert_eq!(n, a.temporaries.len() + 1);
                    let r = a.fresh();
                    a.temporaries.push(r);
                    r
                }
                Target::Sym(s) => a.symbol(s),
            };
            instructions.push(Instruction {
                kind,
                a: x,
                b: y,
                c: x,
                mid: to,
                to,
            });
        }
        let outputs = p.outputs.iter().map(|&o| a.operand(o)).collect();
        Code {
            registers: a.next as usize,
            constants: a.constants,
            trig,
            inputs,
            instructions: fuse(instructions),
            outputs,
        }
    }

    /// How many values [`run`](Self::run) writes.
    pub(crate) fn outputs(&self) -> usize {
        self.outputs.len()
    }

    /// Evaluates one row into `out` (`outputs()` long).
    pub(crate) fn run(&self, row: Row<'_>, out: &mut [f64]) {
        let mut r = vec![0.0; self.registers];
        for &(at, x) in &self.constants {
            r[at as usize] = x;
        }
        for chunk in &self.trig {
            let mut angles = [0.0; 4];
            for (a, &(j, _, _)) in angles.iter_mut().zip(chunk) {
                *a = row.q[j];
            }
            let sc = crate::sin_cos::packed(angles);
            for (&(_, s, c), (sin, cos)) in chunk.iter().zip(sc) {
                if let Some(s) = s {
                    r[s as usize] = sin;
                }
                if let Some(c) = c {
                    r[c as usize] = cos;
                }
            }
        }
        for &(at, from) in &self.inputs {
            r[at as usize] = match from {
                Source::Q(j) => row.q[j],
                Source::Rate(j) => row.qd[j],
                Source::Accel(j) => row.qdd[j],
                Source::Dimension(d) => row.dimensions[d],
            };
        }
        for i in &self.instructions {
            let (a, b) = (r[i.a as usize], r[i.b as usize]);
            r[i.to as usize] = match i.kind {
                Kind::Add => a + b,
                Kind::Sub => a - b,
                Kind::Mul => a * b,
                Kind::Neg => -a,
                Kind::MulAdd | Kind::MulSub | Kind::MulSubFrom => {
                    let (m, c) = (a * b, r[i.c as usize]);
                    r[i.mid as usize] = m;
                    match i.kind {
                        Kind::MulAdd => m + c,
                        Kind::MulSub => m - c,
                        _ => c - m,
                    }
                }
            };
        }
        for (o, &at) in out.iter_mut().zip(&self.outputs) {
            *o = r[at as usize];
        }
    }

    /// Evaluates [`LANES`] rows at once: `rows[l]` into `out[l]`, with the
    /// bits of [`run`](Self::run) on each.
    pub(crate) fn run_lanes(&self, rows: [Row<'_>; LANES], out: [&mut [f64]; LANES]) {
        let mut r = vec![[0.0; LANES]; self.registers];
        for &(at, x) in &self.constants {
            r[at as usize] = [x; LANES];
        }
        for chunk in &self.trig {
            for &(j, s, c) in chunk {
                for half in 0..LANES / 4 {
                    let angles: [f64; 4] = core::array::from_fn(|l| rows[half * 4 + l].q[j]);
                    let sc = crate::sin_cos::packed(angles);
                    for (l, (sin, cos)) in sc.into_iter().enumerate() {
                        if let Some(s) = s {
                            r[s as usize][half * 4 + l] = sin;
                        }
                        if let Some(c) = c {
                            r[c as usize][half * 4 + l] = cos;
                        }
                    }
                }
            }
        }
        for &(at, from) in &self.inputs {
            r[at as usize] = core::array::from_fn(|l| match from {
                Source::Q(j) => rows[l].q[j],
                Source::Rate(j) => rows[l].qd[j],
                Source::Accel(j) => rows[l].qdd[j],
                Source::Dimension(d) => rows[l].dimensions[d],
            });
        }
        for i in &self.instructions {
            let (a, b) = (r[i.a as usize], r[i.b as usize]);
            r[i.to as usize] = match i.kind {
                Kind::Add => core::array::from_fn(|l| a[l] + b[l]),
                Kind::Sub => core::array::from_fn(|l| a[l] - b[l]),
                Kind::Mul => core::array::from_fn(|l| a[l] * b[l]),
                Kind::Neg => a.map(|x| -x),
                Kind::MulAdd | Kind::MulSub | Kind::MulSubFrom => {
                    let m: [f64; LANES] = core::array::from_fn(|l| a[l] * b[l]);
                    let c = r[i.c as usize];
                    r[i.mid as usize] = m;
                    match i.kind {
                        Kind::MulAdd => core::array::from_fn(|l| m[l] + c[l]),
                        Kind::MulSub => core::array::from_fn(|l| m[l] - c[l]),
                        _ => core::array::from_fn(|l| c[l] - m[l]),
                    }
                }
            };
        }
        for (l, o) in out.into_iter().enumerate() {
            for (x, &at) in o.iter_mut().zip(&self.outputs) {
                *x = r[at as usize][l];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `to = a ∘ b`, unfused.
    fn op(kind: Kind, a: u32, b: u32, to: u32) -> Instruction {
        Instruction {
            kind,
            a,
            b,
            c: a,
            mid: to,
            to,
        }
    }

    fn shape(i: &Instruction) -> (Kind, u32, u32, u32, u32, u32) {
        (i.kind, i.a, i.b, i.c, i.mid, i.to)
    }

    #[test]
    fn only_a_product_fuses_with_the_one_sum_after_it_that_reads_it_once() {
        // r2 = r0·r1, then r3 = r2 + r1, r2 − r1, r1 − r2 and r1 + r2.
        for (sum, kind) in [
            (op(Kind::Add, 2, 1, 3), Kind::MulAdd),
            (op(Kind::Sub, 2, 1, 3), Kind::MulSub),
            (op(Kind::Sub, 1, 2, 3), Kind::MulSubFrom),
            (op(Kind::Add, 1, 2, 3), Kind::MulAdd),
        ] {
            let fused = fuse(vec![op(Kind::Mul, 0, 1, 2), sum]);
            assert_eq!(fused.len(), 1, "{sum:?}");
            assert_eq!(shape(&fused[0]), (kind, 0, 1, 1, 2, 3), "{sum:?}");
        }
        // A sum, a difference or a negation is not a product: kept apart.
        for first in [Kind::Add, Kind::Sub, Kind::Neg] {
            let kept = fuse(vec![op(first, 0, 1, 2), op(Kind::Add, 2, 1, 3)]);
            assert_eq!(kept.len(), 2, "{first:?}");
            assert_eq!(shape(&kept[0]), (first, 0, 1, 0, 2, 2));
        }
        // A sum that reads the product twice, or not at all, and a product
        // after a product: kept apart.
        for next in [
            op(Kind::Add, 2, 2, 3),
            op(Kind::Add, 0, 1, 3),
            op(Kind::Mul, 2, 1, 3),
        ] {
            assert_eq!(
                fuse(vec![op(Kind::Mul, 0, 1, 2), next]).len(),
                2,
                "{next:?}"
            );
        }
    }
}
