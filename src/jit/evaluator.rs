//! A model's kernels ready to evaluate: one program per kernel part, compiled to
//! native code unless JIT is off (`--no-jit`), in which case the interpreter runs
//! the same programs.

use super::{compile, JitCode, JitError, JitOptions};
use crate::expr::kernel::{Kernel, KernelSet};
use crate::expr::tape::Program;
use std::time::Instant;

/// Programs per kernel.
pub(crate) const PARTS: usize = 5;

/// The parts of a kernel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    Values,
    /// d values / d columns, in `Kernel::jac` order.
    Jac,
    /// d values / d parameter columns, in `Kernel::jac_p` order.
    JacP,
    /// Lower Hessian of lambda' values, in `Kernel::hess` order.
    Hess,
    /// Mixed second derivatives (columns x parameter columns), `Kernel::hess_p` order.
    HessP,
}

impl Part {
    pub const ALL: [Part; PARTS] = [Part::Values, Part::Jac, Part::JacP, Part::Hess, Part::HessP];

    fn index(self) -> usize {
        self as usize
    }

    pub fn name(self) -> &'static str {
        match self {
            Part::Values => "values",
            Part::Jac => "jacobian",
            Part::JacP => "jacobian_p",
            Part::Hess => "hessian",
            Part::HessP => "hessian_p",
        }
    }
}

/// The program of each part of each kernel.
pub fn programs(set: &KernelSet) -> Vec<[Program; PARTS]> {
    set.kernels
        .iter()
        .map(|k| kernel_programs(set, k))
        .collect()
}

fn kernel_programs(set: &KernelSet, k: &Kernel) -> [Program; PARTS] {
    let g = &set.graph;
    [
        Program::new(g, &k.values),
        Program::new(g, &k.jac.nodes),
        Program::new(g, &k.jac_p.nodes),
        Program::new(g, &k.hess.nodes),
        Program::new(g, &k.hess_p.nodes),
    ]
}

pub struct Evaluator {
    pub programs: Vec<[Program; PARTS]>,
    code: Option<JitCode>,
    /// Wall time of native code generation (0 without JIT).
    pub jit_seconds: f64,
}

impl Evaluator {
    /// Programs for every kernel; native code too if `jit`.
    pub fn new(set: &KernelSet, jit: bool, opts: &JitOptions) -> Result<Evaluator, JitError> {
        let programs = programs(set);
        let start = Instant::now();
        let code = if jit {
            let flat: Vec<&Program> = programs.iter().flat_map(|p| p.iter()).collect();
            Some(compile(&flat, opts)?)
        } else {
            None
        };
        Ok(Evaluator {
            programs,
            code,
            jit_seconds: start.elapsed().as_secs_f64(),
        })
    }

    pub(crate) fn is_jit(&self) -> bool {
        self.code.is_some()
    }

    pub fn code(&self) -> Option<&JitCode> {
        self.code.as_ref()
    }

    /// Evaluate one part of kernel `k` (native code if compiled).
    pub fn eval(
        &self,
        k: usize,
        part: Part,
        inputs: &[f64],
        lambda: &[f64],
        out: &mut [f64],
        scratch: &mut Vec<f64>,
    ) {
        match &self.code {
            Some(code) => code.eval(PARTS * k + part.index(), inputs, lambda, out, scratch),
            None => self.interpret(k, part, inputs, lambda, out, scratch),
        }
    }

    /// Evaluate with the interpreter, whatever was compiled.
    pub fn interpret(
        &self,
        k: usize,
        part: Part,
        inputs: &[f64],
        lambda: &[f64],
        out: &mut [f64],
        scratch: &mut Vec<f64>,
    ) {
        self.programs[k][part.index()].eval_with(inputs, lambda, out, scratch);
    }
}
