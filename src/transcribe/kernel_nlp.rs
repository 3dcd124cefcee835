//! What the static NLP and the steady-state problem share: an NLP whose
//! variables are input slots of the model's kernels, whose objective is one
//! kernel's value (or none), and whose constraints are kernels' rows
//! stacked. Each kernel column maps to an NLP variable or to none (a fixed
//! input: a parameter, a disturbance, a derivative held at 0).
//!
//! Invariant: the Hessian's pattern is the sorted union of every kernel's
//! entries mapped to NLP variables (lower triangle), and each kernel entry
//! knows its position in it, so an evaluation is a scatter without search.

use crate::expr::kernel::KernelSet;
use crate::jit::evaluator::{Evaluator, Part};
use crate::jit::ModelCode;
use std::sync::Arc;

/// A kernel Hessian entry over NLP variables (row >= column), or None where
/// it involves a fixed input.
type HessianEntry = Option<(usize, usize)>;

/// The `Problem` methods a wrapper of a [`KernelNlp`] in its field `kernels`
/// passes on as they are: the evaluations and the sparsity patterns.
macro_rules! delegate_to_kernels {
    () => {
        fn objective(&mut self, x: &[f64]) -> f64 {
            self.kernels.objective(x)
        }

        fn gradient(&mut self, x: &[f64], g: &mut [f64]) {
            self.kernels.gradient(x, g)
        }

        fn constraints(&mut self, x: &[f64], c: &mut [f64]) {
            self.kernels.constraints(x, c)
        }

        fn jacobian_structure(&self) -> Vec<(usize, usize)> {
            self.kernels.jacobian_structure()
        }

        fn jacobian(&mut self, x: &[f64], values: &mut [f64]) {
            self.kernels.jacobian(x, values)
        }

        fn hessian_structure(&self) -> Vec<(usize, usize)> {
            self.kernels.hessian_structure()
        }

        fn hessian(&mut self, x: &[f64], sigma: f64, lambda: &[f64], values: &mut [f64]) {
            self.kernels.hessian(x, sigma, lambda, values)
        }
    };
}
pub(crate) use delegate_to_kernels;

pub(crate) struct KernelNlp {
    pub set: Arc<KernelSet>,
    pub ev: Arc<Evaluator>,
    /// Input slot of each NLP variable.
    slots: Vec<u32>,
    objective: Option<usize>,
    /// The kernels whose rows are the constraints, in order.
    rows: Vec<usize>,
    /// Per kernel: the NLP variable of each column (None: a fixed input).
    col_var: Vec<Vec<Option<usize>>>,
    /// Slots set to 0 at every evaluation (derivatives at steady state).
    zero_slots: Vec<u32>,
    pub inputs: Vec<f64>,
    buf: Vec<f64>,
    pub scratch: Vec<f64>,
    hess_struct: Vec<(usize, usize)>,
    /// Per kernel: the Hessian position of each of its entries.
    hess_pos: Vec<Vec<Option<usize>>>,
}

impl KernelNlp {
    /// `slots`: the input slot of each NLP variable; `inputs`: every input's
    /// value (the fixed ones stay as given); `zero_slots`: inputs held at 0.
    pub fn new(
        code: &ModelCode,
        slots: Vec<u32>,
        objective: Option<usize>,
        rows: Vec<usize>,
        inputs: Vec<f64>,
        zero_slots: Vec<u32>,
    ) -> KernelNlp {
        let set = &code.set;
        // Slot -> NLP variable, so that mapping every kernel column is one
        // lookup (a search per column is quadratic on an .nl file of 20,000
        // variables).
        let mut var_of_slot = vec![None; set.layout.n_slots()];
        for (j, &slot) in slots.iter().enumerate() {
            var_of_slot[slot as usize] = Some(j);
        }
        let col_var: Vec<Vec<Option<usize>>> = set
            .kernels
            .iter()
            .map(|k| k.columns.iter().map(|&s| var_of_slot[s as usize]).collect())
            .collect();
        let used: Vec<usize> = objective.into_iter().chain(rows.iter().copied()).collect();
        let mapped = |k: usize| -> Vec<HessianEntry> {
            set.kernels[k]
                .hess
                .entries
                .iter()
                .map(
                    |&(r, c)| match (col_var[k][r as usize], col_var[k][c as usize]) {
                        (Some(a), Some(b)) => Some((a.max(b), a.min(b))),
                        _ => None,
                    },
                )
                .collect()
        };
        let maps: Vec<(usize, Vec<HessianEntry>)> = used.iter().map(|&k| (k, mapped(k))).collect();
        let mut entries: Vec<(usize, usize)> = maps
            .iter()
            .flat_map(|(_, m)| m.iter().flatten().copied())
            .collect();
        entries.sort_unstable();
        entries.dedup();
        let mut hess_pos = vec![Vec::new(); set.kernels.len()];
        for (k, m) in &maps {
            hess_pos[*k] = m
                .iter()
                .map(|e| e.and_then(|e| entries.binary_search(&e).ok()))
                .collect();
        }
        KernelNlp {
            set: code.set.clone(),
            ev: code.ev.clone(),
            slots,
            objective,
            rows,
            col_var,
            zero_slots,
            inputs,
            buf: Vec::new(),
            scratch: Vec::new(),
            hess_struct: entries,
            hess_pos,
        }
    }

    pub fn n(&self) -> usize {
        self.slots.len()
    }

    /// The input slot of NLP variable `j`.
    pub fn slot(&self, j: usize) -> u32 {
        self.slots[j]
    }

    /// Rows of the stacked constraint kernels.
    pub fn m(&self) -> usize {
        self.rows
            .iter()
            .map(|&k| self.set.kernels[k].rows.len())
            .sum()
    }

    /// Put `x` into the inputs.
    pub fn load(&mut self, x: &[f64]) {
        for (j, &s) in self.slots.iter().enumerate() {
            self.inputs[s as usize] = x[j];
        }
        for &s in &self.zero_slots {
            self.inputs[s as usize] = 0.0;
        }
    }

    fn run(&mut self, k: usize, part: Part, lambda: &[f64], len: usize) {
        self.buf.resize(len, 0.0);
        self.ev.eval(
            k,
            part,
            &self.inputs,
            lambda,
            &mut self.buf,
            &mut self.scratch,
        );
    }

    pub fn objective(&mut self, x: &[f64]) -> f64 {
        self.load(x);
        match self.objective {
            Some(k) => {
                self.run(k, Part::Values, &[], 1);
                self.buf[0]
            }
            None => 0.0,
        }
    }

    pub fn gradient(&mut self, x: &[f64], g: &mut [f64]) {
        self.load(x);
        g.iter_mut().for_each(|v| *v = 0.0);
        let Some(k) = self.objective else {
            return;
        };
        let set = self.set.clone();
        let jac = &set.kernels[k].jac;
        self.run(k, Part::Jac, &[], jac.nnz());
        for (p, &(_, c)) in jac.entries.iter().enumerate() {
            if let Some(j) = self.col_var[k][c as usize] {
                g[j] += self.buf[p];
            }
        }
    }

    pub fn constraints(&mut self, x: &[f64], c: &mut [f64]) {
        self.load(x);
        let mut off = 0;
        for i in 0..self.rows.len() {
            let k = self.rows[i];
            let len = self.set.kernels[k].rows.len();
            self.run(k, Part::Values, &[], len);
            c[off..off + len].copy_from_slice(&self.buf[..len]);
            off += len;
        }
    }

    pub fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        let mut off = 0;
        for &k in &self.rows {
            let kernel = &self.set.kernels[k];
            out.extend(
                kernel.jac.entries.iter().filter_map(|&(r, c)| {
                    self.col_var[k][c as usize].map(|j| (off + r as usize, j))
                }),
            );
            off += kernel.rows.len();
        }
        out
    }

    pub fn jacobian(&mut self, x: &[f64], values: &mut [f64]) {
        self.load(x);
        let set = self.set.clone();
        let mut pos = 0;
        for i in 0..self.rows.len() {
            let k = self.rows[i];
            let jac = &set.kernels[k].jac;
            self.run(k, Part::Jac, &[], jac.nnz());
            for (p, &(_, c)) in jac.entries.iter().enumerate() {
                if self.col_var[k][c as usize].is_some() {
                    values[pos] = self.buf[p];
                    pos += 1;
                }
            }
        }
    }

    pub fn hessian_structure(&self) -> Vec<(usize, usize)> {
        self.hess_struct.clone()
    }

    /// The Lagrangian's Hessian: the constraint kernels' (in order, each with
    /// its slice of `lambda`), then the objective's times `sigma`.
    pub fn hessian(&mut self, x: &[f64], sigma: f64, lambda: &[f64], values: &mut [f64]) {
        self.load(x);
        values.iter_mut().for_each(|v| *v = 0.0);
        let mut off = 0;
        for i in 0..self.rows.len() {
            let k = self.rows[i];
            let len = self.set.kernels[k].rows.len();
            self.scatter_hessian(k, &lambda[off..off + len], values);
            off += len;
        }
        if let Some(k) = self.objective {
            self.scatter_hessian(k, &[sigma], values);
        }
    }

    fn scatter_hessian(&mut self, k: usize, lambda: &[f64], values: &mut [f64]) {
        let nnz = self.set.kernels[k].hess.nnz();
        self.run(k, Part::Hess, lambda, nnz);
        for (p, pos) in self.hess_pos[k].iter().enumerate() {
            if let Some(pos) = pos {
                values[*pos] += self.buf[p];
            }
        }
    }
}
