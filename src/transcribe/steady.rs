//! The steady-state problem (thesis 5.1): `min cost(x, z, u) s.t. F(0, x, z, u,
//! d) = 0` and the bounds, with some variables fixed at given values — an NLP
//! over the model's states, algebraics and controls for the interior-point
//! solver. With no cost it finds the equilibrium at the fixed values.

use super::kernel_nlp::{delegate_to_kernels, KernelNlp};
use crate::expr::kernel::{KernelId, KernelKind, KernelSet, Slot};
use crate::jit::ModelCode;
use crate::model::{Model, VarId, VarKind};
use crate::solve::Problem;
use std::sync::Arc;

pub struct SteadyNlp {
    model: Arc<Model>,
    set: Arc<KernelSet>,
    kernels: KernelNlp,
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
}

impl SteadyNlp {
    /// `cost`: the kernel to minimize (none: the equilibrium); `fixed`:
    /// values that stay fixed (controls, states, disturbances); `guess`:
    /// every variable's value (the start, and the inputs not solved for).
    pub fn new(
        code: &ModelCode,
        cost: Option<KernelId>,
        fixed: &[(VarId, f64)],
        guess: &[f64],
    ) -> Option<SteadyNlp> {
        let cost = cost.map(KernelId::index);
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
                // Every move is zero at steady state: previous(u) is u.
                Slot::Var(v) | Slot::Previous(v) => vars.iter().position(|w| *w == v),
                _ => None,
            })
            .collect();
        let aliases: Vec<(u32, u32)> = model
            .vars_of(VarKind::Control)
            .map(|(v, _)| (set.layout.previous(v), set.layout.var(v)))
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
        let slots: Vec<u32> = vars.iter().map(|v| set.layout.var(*v)).collect();
        // Derivatives are zero at steady state.
        let zero_slots: Vec<u32> = kernel
            .columns
            .iter()
            .zip(&col_var)
            .filter(|(_, j)| j.is_none())
            .map(|(s, _)| *s)
            .collect();
        let rows = std::iter::once(dae).chain(cons).collect();
        Some(SteadyNlp {
            model: code.model.clone(),
            set: code.set.clone(),
            kernels: KernelNlp::new(code, slots, cost, rows, inputs, zero_slots, &aliases),
            dae,
            cons,
            cost,
            vars,
            col_var,
            xl,
            xu,
            x0,
        })
    }

    /// Model variable values of an NLP point (others at their given values).
    pub fn values(&self, x: &[f64]) -> Vec<f64> {
        let mut out: Vec<f64> = (0..self.model.vars.len())
            .map(|i| self.kernels.inputs[self.set.layout.var(VarId(i as u32)) as usize])
            .collect();
        for (j, v) in self.vars.iter().enumerate() {
            out[v.index()] = x[j];
        }
        out
    }
}

impl Problem for SteadyNlp {
    fn n(&self) -> usize {
        self.vars.len()
    }

    fn m(&self) -> usize {
        self.kernels.m()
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

    delegate_to_kernels!();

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
        let mut inputs: Vec<InputValue> = self
            .kernels
            .inputs
            .iter()
            .map(|x| InputValue::Number(*x))
            .collect();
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
