//! Programs: the nodes that a list of outputs needs, in evaluation order, and
//! the interpreter that runs them. The JIT compiles the same programs, so both
//! compute the same numbers from the same instructions.
//!
//! Invariant: an instruction refers only to earlier instructions.

use super::{small_int, Graph, Node, NodeId};
use crate::model::Func;
use std::collections::HashMap;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Instr {
    Const(f64),
    Input(u32),
    Lambda(u32),
    Neg(u32),
    Add(u32, u32),
    Sub(u32, u32),
    Mul(u32, u32),
    Div(u32, u32),
    /// `a^n` for a small integer `n`, by multiplication.
    PowI(u32, i64),
    /// `a^(n + 1/2)` as `powi(a, n)*sqrt(a)` (and its reciprocal for negative
    /// exponents): the weir's `^1.5` without a call to `pow`.
    PowHalf(u32, i64),
    /// `a^b` by `pow`.
    Pow(u32, u32),
    Call(Func, u32),
    Abs(u32),
    Sign(u32),
}

impl Instr {
    pub fn args(&self) -> (Option<u32>, Option<u32>) {
        match *self {
            Instr::Const(_) | Instr::Input(_) | Instr::Lambda(_) => (None, None),
            Instr::Neg(a)
            | Instr::PowI(a, _)
            | Instr::PowHalf(a, _)
            | Instr::Call(_, a)
            | Instr::Abs(a)
            | Instr::Sign(a) => (Some(a), None),
            Instr::Add(a, b)
            | Instr::Sub(a, b)
            | Instr::Mul(a, b)
            | Instr::Div(a, b)
            | Instr::Pow(a, b) => (Some(a), Some(b)),
        }
    }
}

#[derive(Debug, Clone, Default)]
pub struct Program {
    pub instrs: Vec<Instr>,
    /// The instruction whose value is each output.
    pub outputs: Vec<u32>,
    /// The graph node of each instruction (for printing).
    pub nodes: Vec<NodeId>,
}

impl Program {
    pub fn new(g: &Graph, outputs: &[NodeId]) -> Program {
        let order = g.reachable(outputs);
        let mut pos: HashMap<NodeId, u32> = HashMap::with_capacity(order.len());
        let mut instrs = Vec::with_capacity(order.len());
        let mut nodes = Vec::with_capacity(order.len());
        for id in order {
            let p = |n: NodeId| pos[&n];
            let instr = match g.node(id) {
                Node::Const(b) => Instr::Const(f64::from_bits(b)),
                Node::Input(s) => Instr::Input(s),
                Node::Lambda(i) => Instr::Lambda(i),
                Node::Neg(a) => Instr::Neg(p(a)),
                Node::Add(a, b) => Instr::Add(p(a), p(b)),
                Node::Sub(a, b) => Instr::Sub(p(a), p(b)),
                Node::Mul(a, b) => Instr::Mul(p(a), p(b)),
                Node::Div(a, b) => Instr::Div(p(a), p(b)),
                Node::Pow(a, b) => match g.const_value(b) {
                    Some(c) if small_int(c).is_some() => Instr::PowI(p(a), c as i64),
                    Some(c) if small_int(c - 0.5).is_some() => {
                        Instr::PowHalf(p(a), (c - 0.5) as i64)
                    }
                    _ => Instr::Pow(p(a), p(b)),
                },
                Node::Call(f, a) => Instr::Call(f, p(a)),
                Node::Abs(a) => Instr::Abs(p(a)),
                Node::Sign(a) => Instr::Sign(p(a)),
            };
            pos.insert(id, instrs.len() as u32);
            instrs.push(instr);
            nodes.push(id);
        }
        let outputs = outputs.iter().map(|o| pos[o]).collect();
        Program {
            instrs,
            outputs,
            nodes,
        }
    }

    pub fn len(&self) -> usize {
        self.instrs.len()
    }

    pub fn is_empty(&self) -> bool {
        self.instrs.is_empty()
    }

    /// Evaluate: `out[k]` is output `k`. `scratch` is resized as needed (reuse it
    /// across calls to avoid allocating).
    pub(crate) fn eval_with(
        &self,
        inputs: &[f64],
        lambda: &[f64],
        out: &mut [f64],
        scratch: &mut Vec<f64>,
    ) {
        scratch.clear();
        scratch.reserve(self.instrs.len());
        for instr in &self.instrs {
            let v = &*scratch;
            let x = match *instr {
                Instr::Const(c) => c,
                Instr::Input(s) => inputs[s as usize],
                Instr::Lambda(i) => lambda[i as usize],
                Instr::Neg(a) => -v[a as usize],
                Instr::Add(a, b) => v[a as usize] + v[b as usize],
                Instr::Sub(a, b) => v[a as usize] - v[b as usize],
                Instr::Mul(a, b) => v[a as usize] * v[b as usize],
                Instr::Div(a, b) => v[a as usize] / v[b as usize],
                Instr::PowI(a, n) => super::powi(v[a as usize], n),
                Instr::PowHalf(a, n) => super::pow_half(v[a as usize], n),
                Instr::Pow(a, b) => v[a as usize].powf(v[b as usize]),
                Instr::Call(f, a) => f.eval(v[a as usize]),
                Instr::Abs(a) => v[a as usize].abs(),
                Instr::Sign(a) => super::sign(v[a as usize]),
            };
            scratch.push(x);
        }
        for (o, &p) in out.iter_mut().zip(&self.outputs) {
            *o = scratch[p as usize];
        }
    }

    pub fn eval(&self, inputs: &[f64], lambda: &[f64], out: &mut [f64]) {
        let mut scratch = Vec::new();
        self.eval_with(inputs, lambda, out, &mut scratch);
    }
}
