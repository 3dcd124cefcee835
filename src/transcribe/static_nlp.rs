//! The static NLPs of the language (`var`, `minimize`, `subject to`) as a
//! [`Problem`], evaluated by their kernels.

use super::kernel_nlp::{delegate_to_kernels, KernelNlp};
use crate::expr::kernel::{KernelKind, KernelSet};
use crate::jit::evaluator::Part;
use crate::jit::ModelCode;
use crate::model::{Model, VarKind};
use crate::solve::{ParamDerivatives, Problem};
use std::sync::Arc;

/// A static NLP of a model, evaluated by its kernels.
pub struct StaticNlp {
    model: Arc<Model>,
    kernels: KernelNlp,
    objective: Option<usize>,
    constraints: Option<usize>,
    /// [`Problem::exact_bound`] and [`Problem::exact_row`] by index (empty:
    /// none), from an `.nl` file's `nmpcc_exact` suffix.
    exact_vars: Vec<bool>,
    exact_rows: Vec<bool>,
}

impl StaticNlp {
    pub fn new(code: &ModelCode) -> StaticNlp {
        let (model, set): (&Model, &KernelSet) = (&code.model, &code.set);
        let find = |kind| set.kernels.iter().position(|k| k.kind == kind);
        let (objective, constraints) = (find(KernelKind::Objective), find(KernelKind::Constraints));
        let slots: Vec<u32> = model
            .vars_of(VarKind::Decision)
            .map(|(v, _)| set.layout.var(v))
            .collect();
        let inputs = set.layout.default_inputs(model);
        let rows = constraints.into_iter().collect();
        StaticNlp {
            model: code.model.clone(),
            kernels: KernelNlp::new(code, slots, objective, rows, inputs, Vec::new(), &[]),
            objective,
            constraints,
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
}

impl Problem for StaticNlp {
    fn n(&self) -> usize {
        self.kernels.n()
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

    delegate_to_kernels!();

    fn n_params(&self) -> usize {
        self.model.params.len()
    }

    fn parameter_derivatives(&mut self, x: &[f64], sigma: f64, lambda: &[f64]) -> ParamDerivatives {
        self.kernels.load(x);
        let set = self.kernels.set.clone();
        let k_nlp = &mut self.kernels;
        let mut out = ParamDerivatives::default();
        // For a static NLP the parameter columns are exactly the parameters.
        let param_of = |k: &crate::expr::kernel::Kernel, c: u32| match set
            .layout
            .slot(k.param_columns[c as usize])
        {
            crate::expr::kernel::Slot::Param(p) => Some(p),
            _ => None,
        };
        for (k, scale) in [(self.objective, sigma), (self.constraints, 1.0)] {
            let Some(k) = k else { continue };
            let kernel = &set.kernels[k];
            let lam: Vec<f64> = if Some(k) == self.objective {
                vec![scale]
            } else {
                lambda.to_vec()
            };
            let mut buf = vec![0.0; kernel.hess_p.nnz()];
            k_nlp.ev.eval(
                k,
                Part::HessP,
                &k_nlp.inputs,
                &lam,
                &mut buf,
                &mut k_nlp.scratch,
            );
            for (e, &(r, c)) in kernel.hess_p.entries.iter().enumerate() {
                if let Some(p) = param_of(kernel, c) {
                    out.mixed.push((r as usize, p, buf[e]));
                }
            }
            if Some(k) == self.constraints {
                let mut jb = vec![0.0; kernel.jac_p.nnz()];
                k_nlp.ev.eval(
                    k,
                    Part::JacP,
                    &k_nlp.inputs,
                    &[],
                    &mut jb,
                    &mut k_nlp.scratch,
                );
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
        let slot = self.kernels.slot(j);
        self.kernels.set.layout.name(&self.model, slot)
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
