//! The static NLPs of the language (`var`, `minimize`, `subject to`) as a
//! [`Problem`], evaluated by their kernels.

use crate::expr::kernel::{KernelKind, KernelSet};
use crate::jit::evaluator::{Evaluator, Part};
use crate::jit::ModelCode;
use crate::model::{Model, VarKind};
use crate::solve::{ParamDerivatives, Problem};
use std::sync::Arc;

/// A static NLP of a model, evaluated by its kernels.
pub struct StaticNlp {
    model: Arc<Model>,
    set: Arc<KernelSet>,
    ev: Arc<Evaluator>,
    objective: Option<usize>,
    constraints: Option<usize>,
    /// Input slot of each NLP variable.
    slots: Vec<u32>,
    inputs: Vec<f64>,
    scratch: Vec<f64>,
    buf: Vec<f64>,
    /// Hessian: union pattern, and where each kernel entry goes in it.
    hess_pattern: Vec<(usize, usize)>,
    hess_obj_pos: Vec<usize>,
    hess_con_pos: Vec<usize>,
    /// [`Problem::exact_bound`] and [`Problem::exact_row`] by index (empty:
    /// none), from an `.nl` file's `nmpcc_exact` suffix.
    exact_vars: Vec<bool>,
    exact_rows: Vec<bool>,
}

impl StaticNlp {
    pub fn new(code: &ModelCode) -> StaticNlp {
        let (model, set): (&Model, &KernelSet) = (&code.model, &code.set);
        let objective = set
            .kernels
            .iter()
            .position(|k| k.kind == KernelKind::Objective);
        let constraints = set
            .kernels
            .iter()
            .position(|k| k.kind == KernelKind::Constraints);
        let slots: Vec<u32> = model
            .vars_of(VarKind::Decision)
            .map(|(v, _)| set.layout.var(v))
            .collect();
        let mut entries: Vec<(usize, usize)> = Vec::new();
        for k in [objective, constraints].into_iter().flatten() {
            entries.extend(
                set.kernels[k]
                    .hess
                    .entries
                    .iter()
                    .map(|&(r, c)| (r as usize, c as usize)),
            );
        }
        entries.sort_unstable();
        entries.dedup();
        let find = |e: &(u32, u32)| {
            entries
                .binary_search(&(e.0 as usize, e.1 as usize))
                .unwrap_or(0)
        };
        let hess_obj_pos = objective.map_or(Vec::new(), |k| {
            set.kernels[k].hess.entries.iter().map(find).collect()
        });
        let hess_con_pos = constraints.map_or(Vec::new(), |k| {
            set.kernels[k].hess.entries.iter().map(find).collect()
        });
        StaticNlp {
            model: code.model.clone(),
            set: code.set.clone(),
            ev: code.ev.clone(),
            objective,
            constraints,
            slots,
            inputs: set.layout.default_inputs(model),
            scratch: Vec::new(),
            buf: Vec::new(),
            hess_pattern: entries,
            hess_obj_pos,
            hess_con_pos,
            exact_vars: Vec::new(),
            exact_rows: Vec::new(),
        }
    }

    /// Variables and rows whose bounds are not to be relaxed (as the
    /// collocated NLP that wrote an `.nl` file marked its elastic slacks).
    pub fn with_exact(mut self, vars: Vec<bool>, rows: Vec<bool>) -> StaticNlp {
        self.exact_vars = vars;
        self.exact_rows = rows;
        self
    }

    fn load(&mut self, x: &[f64]) {
        for (j, &s) in self.slots.iter().enumerate() {
            self.inputs[s as usize] = x[j];
        }
    }

    fn run(&mut self, k: usize, part: Part, lambda: &[f64], n: usize) {
        self.buf.resize(n, 0.0);
        self.ev.eval(
            k,
            part,
            &self.inputs,
            lambda,
            &mut self.buf,
            &mut self.scratch,
        );
    }
}

impl Problem for StaticNlp {
    fn n(&self) -> usize {
        self.slots.len()
    }

    fn m(&self) -> usize {
        self.model.constraints.len()
    }

    fn bounds(&self) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
        let vars: Vec<_> = self
            .model
            .vars_of(VarKind::Decision)
            .map(|(_, v)| v)
            .collect();
        (
            vars.iter().map(|v| v.lo).collect(),
            vars.iter().map(|v| v.hi).collect(),
            self.model.constraints.iter().map(|c| c.lo).collect(),
            self.model.constraints.iter().map(|c| c.hi).collect(),
        )
    }

    fn initial_point(&self) -> Vec<f64> {
        self.model
            .vars_of(VarKind::Decision)
            .map(|(_, v)| v.init.unwrap_or(0.0))
            .collect()
    }

    fn objective(&mut self, x: &[f64]) -> f64 {
        self.load(x);
        match self.objective {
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
        if let Some(k) = self.objective {
            let nnz = self.set.kernels[k].jac.nnz();
            self.run(k, Part::Jac, &[], nnz);
            for (p, &(_, c)) in self.set.kernels[k].jac.entries.iter().enumerate() {
                g[c as usize] += self.buf[p];
            }
        }
    }

    fn constraints(&mut self, x: &[f64], c: &mut [f64]) {
        self.load(x);
        if let Some(k) = self.constraints {
            self.run(k, Part::Values, &[], c.len());
            c.copy_from_slice(&self.buf[..c.len()]);
        }
    }

    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        self.constraints.map_or(Vec::new(), |k| {
            self.set.kernels[k]
                .jac
                .entries
                .iter()
                .map(|&(r, c)| (r as usize, c as usize))
                .collect()
        })
    }

    fn jacobian(&mut self, x: &[f64], values: &mut [f64]) {
        self.load(x);
        if let Some(k) = self.constraints {
            self.run(k, Part::Jac, &[], values.len());
            values.copy_from_slice(&self.buf[..values.len()]);
        }
    }

    fn hessian_structure(&self) -> Vec<(usize, usize)> {
        self.hess_pattern.clone()
    }

    fn hessian(&mut self, x: &[f64], sigma: f64, lambda: &[f64], values: &mut [f64]) {
        self.load(x);
        values.iter_mut().for_each(|v| *v = 0.0);
        if let Some(k) = self.objective {
            let nnz = self.set.kernels[k].hess.nnz();
            self.run(k, Part::Hess, &[sigma], nnz);
            for (p, &pos) in self.hess_obj_pos.iter().enumerate() {
                values[pos] += self.buf[p];
            }
        }
        if let Some(k) = self.constraints {
            let nnz = self.set.kernels[k].hess.nnz();
            self.run(k, Part::Hess, lambda, nnz);
            for (p, &pos) in self.hess_con_pos.iter().enumerate() {
                values[pos] += self.buf[p];
            }
        }
    }

    fn n_params(&self) -> usize {
        self.model.params.len()
    }

    fn parameter_derivatives(&mut self, x: &[f64], sigma: f64, lambda: &[f64]) -> ParamDerivatives {
        self.load(x);
        let mut out = ParamDerivatives::default();
        // For a static NLP the parameter columns are exactly the parameters.
        let param_of = |k: &crate::expr::kernel::Kernel, c: u32| match self
            .set
            .layout
            .slot(k.param_columns[c as usize])
        {
            crate::expr::kernel::Slot::Param(p) => Some(p),
            _ => None,
        };
        for (k, scale) in [(self.objective, sigma), (self.constraints, 1.0)] {
            let Some(k) = k else { continue };
            let kernel = &self.set.kernels[k];
            let lam: Vec<f64> = if Some(k) == self.objective {
                vec![scale]
            } else {
                lambda.to_vec()
            };
            let mut buf = vec![0.0; kernel.hess_p.nnz()];
            self.ev.eval(
                k,
                Part::HessP,
                &self.inputs,
                &lam,
                &mut buf,
                &mut self.scratch,
            );
            for (e, &(r, c)) in kernel.hess_p.entries.iter().enumerate() {
                if let Some(p) = param_of(kernel, c) {
                    out.mixed.push((r as usize, p, buf[e]));
                }
            }
            if Some(k) == self.constraints {
                let mut jb = vec![0.0; kernel.jac_p.nnz()];
                self.ev
                    .eval(k, Part::JacP, &self.inputs, &[], &mut jb, &mut self.scratch);
                for (e, &(r, c)) in kernel.jac_p.entries.iter().enumerate() {
                    if let Some(p) = param_of(kernel, c) {
                        out.jacobian.push((r as usize, p, jb[e]));
                    }
                }
            }
        }
        out
    }

    fn param_name(&self, k: usize) -> String {
        self.model.params[k].name.clone()
    }

    fn user_scaling(&self) -> Option<(Vec<f64>, Vec<f64>)> {
        let vars: Vec<_> = self
            .model
            .vars_of(VarKind::Decision)
            .map(|(_, v)| v)
            .collect();
        let given = vars.iter().any(|v| v.scale.is_some())
            || self.model.constraints.iter().any(|c| c.scale.is_some());
        given.then(|| {
            (
                vars.iter().map(|v| v.scale.unwrap_or(1.0)).collect(),
                self.model
                    .constraints
                    .iter()
                    .map(|c| c.scale.unwrap_or(1.0))
                    .collect(),
            )
        })
    }

    fn variable_name(&self, j: usize) -> String {
        self.set.layout.name(&self.model, self.slots[j])
    }

    fn constraint_name(&self, i: usize) -> String {
        self.model.constraints[i].name.clone()
    }

    fn exact_bound(&self, j: usize) -> bool {
        self.exact_vars.get(j).copied().unwrap_or(false)
    }

    fn exact_row(&self, i: usize) -> bool {
        self.exact_rows.get(i).copied().unwrap_or(false)
    }
}
