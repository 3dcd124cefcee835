//! The steady-state problem (thesis 5.1): `min cost(x, z, u) s.t. F(0, x, z, u,
//! d) = 0` and the bounds, with some variables fixed at given values — an NLP
//! over the model's states, algebraics and controls for the interior-point
//! solver. With no cost it finds the equilibrium at the fixed values.

use crate::expr::kernel::{KernelKind, KernelSet};
use crate::jit::evaluator::{Evaluator, Part};
use crate::jit::ModelCode;
use crate::model::{Model, VarId, VarKind};
use crate::solve::Problem;
use std::sync::Arc;

pub struct SteadyNlp {
    model: Arc<Model>,
    set: Arc<KernelSet>,
    ev: Arc<Evaluator>,
    dae: usize,
    /// The path constraints (purities, ...), hard at steady state.
    cons: Option<usize>,
    cost: Option<usize>,
    /// NLP variable -> model variable.
    vars: Vec<VarId>,
    /// Kernel column -> NLP variable (None for derivatives, which are 0).
    col_var: Vec<Option<usize>>,
    xl: Vec<f64>,
    xu: Vec<f64>,
    x0: Vec<f64>,
    inputs: Vec<f64>,
    buf: Vec<f64>,
    scratch: Vec<f64>,
    hess_struct: Vec<(usize, usize)>,
    hess_dae: Vec<Option<usize>>,
    hess_cost: Vec<Option<usize>>,
    hess_cons: Vec<Option<usize>>,
}

impl SteadyNlp {
    /// `fixed`: values that stay fixed (controls, states, disturbances);
    /// `inputs_at`: values of everything else (disturbances, setpoints) and the guess.
    pub fn new(
        code: &ModelCode,
        cost: Option<usize>,
        fixed: &[(VarId, f64)],
        guess: &[f64],
    ) -> Option<SteadyNlp> {
        let (model, set): (&Model, &KernelSet) = (&code.model, &code.set);
        let dae = set.kernels.iter().position(|k| k.kind == KernelKind::Dae)?;
        let cons = set
            .kernels
            .iter()
            .position(|k| k.kind == KernelKind::Constraints);
        let kernel = &set.kernels[dae];
        let vars: Vec<VarId> = [VarKind::State, VarKind::Algebraic, VarKind::Control]
            .iter()
            .flat_map(|k| model.vars_of(*k).map(|(v, _)| v))
            .collect();
        let col_var: Vec<Option<usize>> = kernel
            .columns
            .iter()
            .map(|&s| match set.layout.slot(s) {
                crate::expr::kernel::Slot::Var(v) => vars.iter().position(|w| *w == v),
                _ => None,
            })
            .collect();
        let mut xl: Vec<f64> = vars.iter().map(|v| model.var(*v).lo).collect();
        let mut xu: Vec<f64> = vars.iter().map(|v| model.var(*v).hi).collect();
        let mut x0: Vec<f64> = vars.iter().map(|v| guess[v.index()]).collect();
        let mut inputs = set.layout.default_inputs(model);
        for (i, g) in guess.iter().enumerate() {
            inputs[set.layout.var(VarId(i as u32)) as usize] = *g;
        }
        for &(v, val) in fixed {
            match vars.iter().position(|w| *w == v) {
                Some(j) => {
                    xl[j] = val;
                    xu[j] = val;
                    x0[j] = val;
                }
                None => inputs[set.layout.var(v) as usize] = val,
            }
        }
        // Hessian: union of the DAE's and the cost's patterns over NLP variables.
        let mut entries: Vec<(usize, usize)> = Vec::new();
        let map = |k: usize| -> Vec<Option<(usize, usize)>> {
            set.kernels[k]
                .hess
                .entries
                .iter()
                .map(|&(r, c)| match (col_var[r as usize], col_var[c as usize]) {
                    (Some(a), Some(b)) => Some((a.max(b), a.min(b))),
                    _ => None,
                })
                .collect()
        };
        let dae_map = map(dae);
        let cost_map = cost.map(map).unwrap_or_default();
        let cons_map = cons.map(map).unwrap_or_default();
        entries.extend(dae_map.iter().flatten());
        entries.extend(cost_map.iter().flatten());
        entries.extend(cons_map.iter().flatten());
        entries.sort_unstable();
        entries.dedup();
        let find = |e: &Option<(usize, usize)>| e.and_then(|e| entries.binary_search(&e).ok());
        let hess_dae = dae_map.iter().map(find).collect();
        let hess_cost = cost_map.iter().map(find).collect();
        let hess_cons = cons_map.iter().map(find).collect();
        Some(SteadyNlp {
            model: code.model.clone(),
            set: code.set.clone(),
            ev: code.ev.clone(),
            dae,
            cons,
            cost,
            vars,
            col_var,
            xl,
            xu,
            x0,
            inputs,
            buf: Vec::new(),
            scratch: Vec::new(),
            hess_struct: entries,
            hess_dae,
            hess_cost,
            hess_cons,
        })
    }

    /// Model variable values of an NLP point (others at their given values).
    pub fn values(&self, x: &[f64]) -> Vec<f64> {
        let mut out: Vec<f64> = (0..self.model.vars.len())
            .map(|i| self.inputs[self.set.layout.var(VarId(i as u32)) as usize])
            .collect();
        for (j, v) in self.vars.iter().enumerate() {
            out[v.index()] = x[j];
        }
        out
    }

    fn load(&mut self, x: &[f64]) {
        for (j, v) in self.vars.iter().enumerate() {
            self.inputs[self.set.layout.var(*v) as usize] = x[j];
        }
        // Derivatives are zero at steady state.
        for (c, s) in self.set.kernels[self.dae].columns.iter().enumerate() {
            if self.col_var[c].is_none() {
                self.inputs[*s as usize] = 0.0;
            }
        }
    }

    fn run(&mut self, k: usize, part: Part, lambda: &[f64], len: usize) {
        self.buf.resize(len, 0.0);
        let mut buf = std::mem::take(&mut self.buf);
        self.ev
            .eval(k, part, &self.inputs, lambda, &mut buf, &mut self.scratch);
        self.buf = buf;
    }
}

impl Problem for SteadyNlp {
    fn n(&self) -> usize {
        self.vars.len()
    }

    fn m(&self) -> usize {
        self.set.kernels[self.dae].rows.len() + self.model.constraints.len()
    }

    fn bounds(&self) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
        let ndae = self.set.kernels[self.dae].rows.len();
        let mut gl = vec![0.0; ndae];
        let mut gu = vec![0.0; ndae];
        gl.extend(self.model.constraints.iter().map(|c| c.lo));
        gu.extend(self.model.constraints.iter().map(|c| c.hi));
        (self.xl.clone(), self.xu.clone(), gl, gu)
    }

    fn initial_point(&self) -> Vec<f64> {
        self.x0.clone()
    }

    fn objective(&mut self, x: &[f64]) -> f64 {
        self.load(x);
        match self.cost {
            Some(k) => {
                self.run(k, Part::Values, &[], 1);
                self.buf[0]
            }
            None => 0.0,
        }
    }

    fn gradient(&mut self, x: &[f64], g: &mut [f64]) {
        self.load(x);
        g.iter_mut().for_each(|v| *v = 0.0);
        if let Some(k) = self.cost {
            let nnz = self.set.kernels[k].jac.nnz();
            self.run(k, Part::Jac, &[], nnz);
            for (p, &(_, c)) in self.set.kernels[k].jac.entries.iter().enumerate() {
                if let Some(j) = self.col_var[c as usize] {
                    g[j] += self.buf[p];
                }
            }
        }
    }

    fn constraints(&mut self, x: &[f64], c: &mut [f64]) {
        self.load(x);
        let ndae = self.set.kernels[self.dae].rows.len();
        self.run(self.dae, Part::Values, &[], ndae);
        c[..ndae].copy_from_slice(&self.buf[..ndae]);
        if let Some(k) = self.cons {
            let nc = c.len() - ndae;
            self.run(k, Part::Values, &[], nc);
            c[ndae..].copy_from_slice(&self.buf[..nc]);
        }
    }

    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        let ndae = self.set.kernels[self.dae].rows.len();
        let mut out: Vec<(usize, usize)> = Vec::new();
        for (k, off) in [(Some(self.dae), 0), (self.cons, ndae)] {
            let Some(k) = k else { continue };
            out.extend(
                self.set.kernels[k]
                    .jac
                    .entries
                    .iter()
                    .filter_map(|&(r, c)| self.col_var[c as usize].map(|j| (off + r as usize, j))),
            );
        }
        out
    }

    fn jacobian(&mut self, x: &[f64], values: &mut [f64]) {
        self.load(x);
        let mut pos = 0;
        for k in [Some(self.dae), self.cons].into_iter().flatten() {
            let nnz = self.set.kernels[k].jac.nnz();
            self.run(k, Part::Jac, &[], nnz);
            for (p, &(_, c)) in self.set.kernels[k].jac.entries.iter().enumerate() {
                if self.col_var[c as usize].is_some() {
                    values[pos] = self.buf[p];
                    pos += 1;
                }
            }
        }
    }

    fn hessian_structure(&self) -> Vec<(usize, usize)> {
        self.hess_struct.clone()
    }

    fn hessian(&mut self, x: &[f64], sigma: f64, lambda: &[f64], values: &mut [f64]) {
        self.load(x);
        values.iter_mut().for_each(|v| *v = 0.0);
        let ndae = self.set.kernels[self.dae].rows.len();
        let nnz = self.set.kernels[self.dae].hess.nnz();
        self.run(self.dae, Part::Hess, &lambda[..ndae], nnz);
        for (p, pos) in self.hess_dae.iter().enumerate() {
            if let Some(pos) = pos {
                values[*pos] += self.buf[p];
            }
        }
        if let Some(k) = self.cons {
            let nnz = self.set.kernels[k].hess.nnz();
            self.run(k, Part::Hess, &lambda[ndae..], nnz);
            let map = std::mem::take(&mut self.hess_cons);
            for (p, pos) in map.iter().enumerate() {
                if let Some(pos) = pos {
                    values[*pos] += self.buf[p];
                }
            }
            self.hess_cons = map;
        }
        if let Some(k) = self.cost {
            let nnz = self.set.kernels[k].hess.nnz();
            self.run(k, Part::Hess, &[sigma], nnz);
            for (p, pos) in self.hess_cost.iter().enumerate() {
                if let Some(pos) = pos {
                    values[*pos] += self.buf[p];
                }
            }
        }
    }

    fn variable_name(&self, j: usize) -> String {
        self.model.var(self.vars[j]).name.clone()
    }

    fn constraint_name(&self, i: usize) -> String {
        let rows = &self.set.kernels[self.dae].rows;
        match rows.get(i) {
            Some(r) => r.clone(),
            None => self.model.constraints[i - rows.len()].name.clone(),
        }
    }
}

impl SteadyNlp {
    /// The number of DAE equations (rows at steady state, constraints aside).
    pub fn equations(&self) -> usize {
        self.set.kernels[self.dae].rows.len()
    }

    /// The steady-state problem in AMPL's `.nl` format (for comparisons with IPOPT).
    pub fn to_nl(&self) -> String {
        use super::nl::{InputValue, NlProblem, Term};
        let mut inputs: Vec<InputValue> =
            self.inputs.iter().map(|x| InputValue::Number(*x)).collect();
        for (c, s) in self.set.kernels[self.dae].columns.iter().enumerate() {
            inputs[*s as usize] = match self.col_var[c] {
                Some(j) => InputValue::Linear(vec![(j, 1.0)]),
                None => InputValue::Number(0.0),
            };
        }
        let mut rows = Vec::new();
        for k in [Some(self.dae), self.cons].into_iter().flatten() {
            for &node in &self.set.kernels[k].values {
                rows.push(vec![Term::kernel(node, &inputs, 1.0)]);
            }
        }
        let objective = match self.cost {
            Some(k) => vec![Term::kernel(self.set.kernels[k].values[0], &inputs, 1.0)],
            None => Vec::new(),
        };
        let gradient = self.cost.map_or(Default::default(), |k| {
            self.set.kernels[k]
                .jac
                .entries
                .iter()
                .filter_map(|&(_, c)| self.col_var[c as usize])
                .collect()
        });
        let (xl, xu, gl, gu) = self.bounds();
        NlProblem {
            graph: &self.set.graph,
            xl,
            xu,
            gl,
            gu,
            x0: self.initial_point(),
            rows,
            objective,
            jacobian: self.jacobian_structure(),
            gradient,
            exact_vars: Vec::new(),
            exact_rows: Vec::new(),
            scaling: None,
        }
        .write()
    }
}
