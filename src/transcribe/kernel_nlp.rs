//! What the static NLP and the steady-state problem share: an NLP whose
//! variables are input slots of the model's kernels, whose objective is one
//! kernel's value (or none), and whose constraints are kernels' rows
//! stacked. Each kernel column maps to an NLP variable or to none (a fixed
//! input: a parameter, a disturbance, a derivative held at 0).
//!
//! A slot may also be an alias of another's variable (a control's previous
//! value at steady state, where every move is zero): two kernel columns
//! then map to one variable, their Jacobian entries summed and an
//! off-diagonal Hessian entry folded onto the diagonal twice.
//!
//! Invariant: the Jacobian's and the Hessian's patterns are the sorted
//! unions of every kernel's entries mapped to NLP variables (the Hessian's
//! lower triangle), and each kernel entry knows its position in them, so an
//! evaluation is a scatter without search.

use crate::expr::kernel::KernelSet;
use crate::jit::evaluator::{Evaluator, Part};
use crate::jit::ModelCode;
use std::sync::Arc;

/// A kernel Hessian entry over NLP variables (row >= column) with its
/// factor (2 where two columns of one variable meet off the diagonal), or
/// None where it involves a fixed input.
type HessianEntry = Option<((usize, usize), f64)>;

/// Per kernel, the position in an NLP pattern of each of its entries (None:
/// an entry of a fixed input).
type Positions = Vec<Vec<Option<usize>>>;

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
    /// (slot, NLP variable): slots that take another slot's variable.
    aliases: Vec<(u32, usize)>,
    jac_struct: Vec<(usize, usize)>,
    /// Per constraint kernel (in `rows` order): the Jacobian position of
    /// each of its entries.
    jac_pos: Positions,
    pub inputs: Vec<f64>,
    buf: Vec<f64>,
    pub scratch: Vec<f64>,
    hess_struct: Vec<(usize, usize)>,
    /// Per kernel: the Hessian position and factor of each of its entries.
    hess_pos: Vec<Vec<Option<(usize, f64)>>>,
}

impl KernelNlp {
    /// `slots`: the input slot of each NLP variable; `inputs`: every input's
    /// value (the fixed ones stay as given); `zero_slots`: inputs held at 0;
    /// `aliases`: (slot, slot of the variable it takes).
    pub fn new(
        code: &ModelCode,
        slots: Vec<u32>,
        objective: Option<usize>,
        rows: Vec<usize>,
        inputs: Vec<f64>,
        zero_slots: Vec<u32>,
        aliases: &[(u32, u32)],
    ) -> KernelNlp {
        let set = &code.set;
        // Slot -> NLP variable, so that mapping every kernel column is one
        // lookup (a search per column is quadratic on an .nl file of 20,000
        // variables).
        let mut var_of_slot = vec![None; set.layout.n_slots()];
        for (j, &slot) in slots.iter().enumerate() {
            var_of_slot[slot as usize] = Some(j);
        }
        let aliases: Vec<(u32, usize)> = aliases
            .iter()
            .filter_map(|&(alias, of)| var_of_slot[of as usize].map(|j| (alias, j)))
            .collect();
        for &(alias, j) in &aliases {
            var_of_slot[alias as usize] = Some(j);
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
                        (Some(a), Some(b)) => {
                            let folded = r != c && a == b;
                            Some(((a.max(b), a.min(b)), if folded { 2.0 } else { 1.0 }))
                        }
                        _ => None,
                    },
                )
                .collect()
        };
        let maps: Vec<(usize, Vec<HessianEntry>)> = used.iter().map(|&k| (k, mapped(k))).collect();
        let mut entries: Vec<(usize, usize)> = maps
            .iter()
            .flat_map(|(_, m)| m.iter().flatten().map(|(e, _)| *e))
            .collect();
        entries.sort_unstable();
        entries.dedup();
        let mut hess_pos = vec![Vec::new(); set.kernels.len()];
        for (k, m) in &maps {
            hess_pos[*k] = m
                .iter()
                .map(|e| e.and_then(|(e, f)| entries.binary_search(&e).ok().map(|p| (p, f))))
                .collect();
        }
        let (jac_struct, jac_pos) = jacobian_pattern(set, &rows, &col_var);
        KernelNlp {
            set: code.set.clone(),
            ev: code.ev.clone(),
            slots,
            objective,
            rows,
            col_var,
            zero_slots,
            aliases,
            jac_struct,
            jac_pos,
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
        for &(s, j) in &self.aliases {
            self.inputs[s as usize] = x[j];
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
        self.jac_struct.clone()
    }

    pub fn jacobian(&mut self, x: &[f64], values: &mut [f64]) {
        self.load(x);
        values.iter_mut().for_each(|v| *v = 0.0);
        let set = self.set.clone();
        for i in 0..self.rows.len() {
            let k = self.rows[i];
            let jac = &set.kernels[k].jac;
            self.run(k, Part::Jac, &[], jac.nnz());
            for (p, pos) in self.jac_pos[i].iter().enumerate() {
                if let Some(pos) = pos {
                    values[*pos] += self.buf[p];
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
            if let Some((pos, factor)) = pos {
                values[*pos] += factor * self.buf[p];
            }
        }
    }
}

/// The stacked constraint kernels' Jacobian over NLP variables, in kernel
/// order (entries of one row and variable, from aliased columns, once),
/// and each kernel entry's position in it.
fn jacobian_pattern(
    set: &KernelSet,
    rows: &[usize],
    col_var: &[Vec<Option<usize>>],
) -> (Vec<(usize, usize)>, Positions) {
    let mut pattern = Vec::new();
    let mut positions = Vec::with_capacity(rows.len());
    let mut off = 0;
    for &k in rows {
        let kernel = &set.kernels[k];
        let mut at: std::collections::HashMap<(usize, usize), usize> = Default::default();
        let pos = kernel
            .jac
            .entries
            .iter()
            .map(|&(r, c)| {
                col_var[k][c as usize].map(|j| {
                    *at.entry((off + r as usize, j)).or_insert_with(|| {
                        pattern.push((off + r as usize, j));
                        pattern.len() - 1
                    })
                })
            })
            .collect();
        positions.push(pos);
        off += kernel.rows.len();
    }
    (pattern, positions)
}
