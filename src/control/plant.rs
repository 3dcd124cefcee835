//! The plant: the model's DAE integrated accurately over one sampling step with
//! given controls and disturbances — implicit Radau IIA (order 2K - 1) with
//! Newton's method on each step's collocation equations, and step-size control
//! by step doubling to a relative tolerance (1e-10 by default).
//!
//! Invariants: algebraic variables come out consistent (Radau IIA is stiffly
//! accurate: the last stage is the end of the step); a step that Newton cannot
//! solve is halved, and a failure below the smallest step is an error that says
//! where, never a silent wrong state.

use crate::expr::kernel::{KernelKind, KernelSet, Slot};
use crate::jit::kernels::{Evaluator, Part};
use crate::model::{Model, VarId, VarKind};
use crate::transcribe::radau::Radau;
use nalgebra::{DMatrix, DVector};

#[derive(Debug, Clone)]
pub struct PlantOptions {
    /// Relative tolerance of the local error per step.
    pub tol: f64,
    /// Radau points per step (3: the classical Radau5).
    pub collocation: usize,
    pub max_steps: usize,
    /// A fixed step (no error control), for order-of-accuracy tests.
    pub fixed_step: Option<f64>,
}

impl Default for PlantOptions {
    fn default() -> PlantOptions {
        PlantOptions {
            tol: 1e-10,
            collocation: 3,
            max_steps: 100_000,
            fixed_step: None,
        }
    }
}

#[derive(Debug, Clone)]
pub struct PlantStep {
    /// States at the end of the interval.
    pub x: Vec<f64>,
    /// Algebraic variables at the end (consistent with x).
    pub z: Vec<f64>,
    pub steps: usize,
    pub rejected: usize,
}

#[derive(Debug, Clone)]
pub struct PlantError(pub String);

impl std::fmt::Display for PlantError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

pub struct Plant<'a> {
    set: &'a KernelSet,
    ev: &'a Evaluator,
    dae: usize,
    radau: Radau,
    states: Vec<VarId>,
    algebraics: Vec<VarId>,
    /// Kernel column -> what it is: der(state s), state s, algebraic a, other.
    cols: Vec<Col>,
    inputs: Vec<f64>,
    scratch: Vec<f64>,
    names: Vec<String>,
}

#[derive(Debug, Clone, Copy)]
enum Col {
    Der(usize),
    State(usize),
    Alg(usize),
    Other,
}

impl<'a> Plant<'a> {
    pub fn new(
        model: &'a Model,
        set: &'a KernelSet,
        ev: &'a Evaluator,
        collocation: usize,
    ) -> Result<Plant<'a>, PlantError> {
        let dae = set
            .kernels
            .iter()
            .position(|k| k.kind == KernelKind::Dae)
            .ok_or_else(|| PlantError("the model has no DAE to simulate".into()))?;
        let states: Vec<VarId> = model.vars_of(VarKind::State).map(|(v, _)| v).collect();
        let algebraics: Vec<VarId> = model.vars_of(VarKind::Algebraic).map(|(v, _)| v).collect();
        let cols = set.kernels[dae]
            .columns
            .iter()
            .map(|&s| match set.layout.slot(s) {
                Slot::Der(v) => Col::Der(states.iter().position(|w| *w == v).unwrap_or(0)),
                Slot::Var(v) => match model.var(v).kind {
                    VarKind::State => Col::State(states.iter().position(|w| *w == v).unwrap_or(0)),
                    VarKind::Algebraic => {
                        Col::Alg(algebraics.iter().position(|w| *w == v).unwrap_or(0))
                    }
                    _ => Col::Other,
                },
                _ => Col::Other,
            })
            .collect();
        Ok(Plant {
            set,
            ev,
            dae,
            radau: Radau::new(collocation.clamp(1, 5)),
            names: set.kernels[dae].rows.clone(),
            states,
            algebraics,
            cols,
            inputs: set.layout.default_inputs(model),
            scratch: Vec::new(),
        })
    }

    pub fn n_states(&self) -> usize {
        self.states.len()
    }

    pub fn n_algebraics(&self) -> usize {
        self.algebraics.len()
    }

    /// Set the value of a non-state input (control, disturbance) by variable.
    pub fn set_input(&mut self, v: VarId, value: f64) {
        self.inputs[self.set.layout.var(v) as usize] = value;
    }

    /// One Radau IIA step of length hs from (x0, z guess): Newton on the stage
    /// values. Returns the stage values (X_1..X_K, Z_1..Z_K) or None.
    fn radau_step(&mut self, x0: &[f64], z0: &[f64], hs: f64) -> Option<(Vec<f64>, Vec<f64>)> {
        let (nx, nz, k) = (self.states.len(), self.algebraics.len(), self.radau.k);
        let nv = nx + nz;
        let n = k * nv;
        // Unknowns: per stage, states then algebraics.
        let mut u = vec![0.0; n];
        for s in 0..k {
            u[s * nv..s * nv + nx].copy_from_slice(x0);
            u[s * nv + nx..(s + 1) * nv].copy_from_slice(z0);
        }
        let kernel = &self.set.kernels[self.dae];
        let rows = kernel.rows.len();
        let mut vals = vec![0.0; rows];
        let mut jac = vec![0.0; kernel.jac.nnz()];
        for _iter in 0..25 {
            let mut r = DVector::zeros(n);
            let mut j = DMatrix::zeros(n, n);
            for s in 0..k {
                self.load_stage(s, x0, &u, hs);
                self.ev.eval(
                    self.dae,
                    Part::Values,
                    &self.inputs,
                    &[],
                    &mut vals,
                    &mut self.scratch,
                );
                self.ev.eval(
                    self.dae,
                    Part::Jac,
                    &self.inputs,
                    &[],
                    &mut jac,
                    &mut self.scratch,
                );
                for i in 0..rows {
                    r[s * nv + i] = vals[i];
                }
                for (p, &(i, c)) in kernel.jac.entries.iter().enumerate() {
                    let row = s * nv + i as usize;
                    match self.cols[c as usize] {
                        Col::Der(st) => {
                            for q in 0..k {
                                j[(row, q * nv + st)] += self.radau.d[s][q + 1] / hs * jac[p];
                            }
                        }
                        Col::State(st) => j[(row, s * nv + st)] += jac[p],
                        Col::Alg(a) => j[(row, s * nv + nx + a)] += jac[p],
                        Col::Other => {}
                    }
                }
            }
            if r.iter().any(|v| !v.is_finite()) {
                return None;
            }
            let delta = j.lu().solve(&(-&r))?;
            let mut step_norm = 0.0f64;
            for i in 0..n {
                u[i] += delta[i];
                step_norm = step_norm.max(delta[i].abs() / (1.0 + u[i].abs()));
            }
            if !step_norm.is_finite() {
                return None;
            }
            if step_norm < 1e-13 {
                let x = (0..k)
                    .flat_map(|s| u[s * nv..s * nv + nx].to_vec())
                    .collect();
                let z = (0..k)
                    .flat_map(|s| u[s * nv + nx..(s + 1) * nv].to_vec())
                    .collect();
                return Some((x, z));
            }
        }
        None
    }

    fn load_stage(&mut self, s: usize, x0: &[f64], u: &[f64], hs: f64) {
        let (nx, k) = (self.states.len(), self.radau.k);
        let nv = nx + self.algebraics.len();
        let layout = &self.set.layout;
        for (i, v) in self.states.iter().enumerate() {
            self.inputs[layout.var(*v) as usize] = u[s * nv + i];
            let mut d = self.radau.d[s][0] * x0[i];
            for q in 0..k {
                d += self.radau.d[s][q + 1] * u[q * nv + i];
            }
            if let Some(slot) = layout.der(*v) {
                self.inputs[slot as usize] = d / hs;
            }
        }
        for (a, v) in self.algebraics.iter().enumerate() {
            self.inputs[layout.var(*v) as usize] = u[s * nv + nx + a];
        }
    }

    /// Integrate from (x0, z guess) over a time `h` with the inputs set by
    /// [`Plant::set_input`].
    pub fn integrate(
        &mut self,
        x0: &[f64],
        z0: &[f64],
        h: f64,
        opts: &PlantOptions,
    ) -> Result<PlantStep, PlantError> {
        let (nx, nz, k) = (self.states.len(), self.algebraics.len(), self.radau.k);
        let order = (2 * k - 1) as f64;
        let mut t = 0.0;
        let mut x = x0.to_vec();
        let mut z = z0.to_vec();
        let mut hs = opts.fixed_step.unwrap_or(h);
        let (mut steps, mut rejected) = (0, 0);
        let end_x = |xs: &[f64]| xs[(k - 1) * nx..k * nx].to_vec();
        let end_z = |zs: &[f64]| zs[(k - 1) * nz..k * nz].to_vec();
        while t < h * (1.0 - 1e-14) {
            if steps + rejected > opts.max_steps {
                return Err(PlantError(format!(
                    "the plant simulation needs more than {} steps",
                    opts.max_steps
                )));
            }
            hs = hs.min(h - t);
            if let Some(fixed) = opts.fixed_step {
                hs = fixed.min(h - t);
                let Some((xs, zs)) = self.radau_step(&x, &z, hs) else {
                    return Err(self.failure(t, hs));
                };
                x = end_x(&xs);
                z = end_z(&zs);
                t += hs;
                steps += 1;
                continue;
            }
            // Step doubling: one step of hs against two of hs/2.
            let full = self.radau_step(&x, &z, hs);
            let half1 = self.radau_step(&x, &z, hs / 2.0);
            let half =
                half1.and_then(|(xs, zs)| self.radau_step(&end_x(&xs), &end_z(&zs), hs / 2.0));
            match (full, half) {
                (Some((xf, _)), Some((xh, zh))) => {
                    let x_full = end_x(&xf);
                    let (x_half, z_half) = (end_x(&xh), end_z(&zh));
                    let est = x_full
                        .iter()
                        .zip(&x_half)
                        .map(|(a, b)| (a - b).abs() / (1.0 + b.abs()))
                        .fold(0.0f64, f64::max)
                        / (2f64.powf(order) - 1.0);
                    if est <= opts.tol || hs < 1e-12 * h.max(1.0) {
                        t += hs;
                        x = x_half;
                        z = z_half;
                        steps += 1;
                    } else {
                        rejected += 1;
                    }
                    let factor = if est == 0.0 {
                        4.0
                    } else {
                        (0.9 * (opts.tol / est).powf(1.0 / (order + 1.0))).clamp(0.2, 4.0)
                    };
                    hs *= factor;
                }
                _ => {
                    rejected += 1;
                    hs /= 4.0;
                    if hs < 1e-14 * h.max(1.0) {
                        return Err(self.failure(t, hs));
                    }
                }
            }
        }
        Ok(PlantStep {
            x,
            z,
            steps,
            rejected,
        })
    }

    fn failure(&self, t: f64, hs: f64) -> PlantError {
        let _ = &self.names;
        PlantError(format!(
            "the plant simulation failed at t = {t:.6e} (step {hs:.3e}): Newton's method does not converge on the DAE (is the state outside the model's domain?)"
        ))
    }
}
