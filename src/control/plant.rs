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
use crate::jit::evaluator::{Evaluator, Part};
use crate::jit::ModelCode;
use crate::model::{Model, VarId, VarKind};
use crate::transcribe::radau::Radau;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{SparseColMat, Triplet};
use faer::MatMut;
use nalgebra::{DMatrix, DVector};
use std::sync::Arc;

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

pub struct Plant {
    set: Arc<KernelSet>,
    ev: Arc<Evaluator>,
    dae: usize,
    radau: Radau,
    states: Vec<VarId>,
    algebraics: Vec<VarId>,
    controls: Vec<VarId>,
    /// The controls' bounds, which a control profile is kept within.
    control_bounds: Vec<(f64, f64)>,
    /// Controls that vary over the interval (`controls = points`), else the
    /// values set with [`Plant::set_input`] hold.
    profile: Option<ControlProfile>,
    /// Inputs that follow a series in time over the next integration:
    /// (slot, series, offset added), and the integration's start time.
    series: Vec<(u32, crate::model::Series, f64)>,
    series_start: f64,
    /// Kernel column -> what it is: der(state s), state s, algebraic a, other.
    cols: Vec<Col>,
    inputs: Vec<f64>,
    scratch: Vec<f64>,
    names: Vec<String>,
    /// The Newton matrix's pattern and its symbolic LU (the column order):
    /// the same at every Newton iteration and step, so computed once (faer's
    /// numeric LU pivots by value on its own, so reusing it changes no bit).
    newton_symbolic: Option<(Vec<usize>, Vec<usize>, SymbolicLu<usize>)>,
}

/// Controls over an interval as the collocated NLP sees them with
/// `controls = points`: the polynomial through the values at the collocation
/// points (Lagrange interpolation in t / length, extrapolated before the
/// first point), which the NLP's collocation equations are the discretization
/// of. Kept within the controls' bounds, which the NLP enforces only at the
/// points.
#[derive(Debug, Clone)]
pub struct ControlProfile {
    /// The points, as fractions of the interval.
    pub tau: Vec<f64>,
    /// Per point, a value per control (model order).
    pub values: Vec<Vec<f64>>,
    /// The interval's length.
    pub length: f64,
}

impl ControlProfile {
    /// Control c at time t from the interval's start (unclipped).
    pub fn value(&self, c: usize, t: f64) -> f64 {
        let s = t / self.length;
        (0..self.tau.len())
            .map(|j| {
                let basis: f64 = (0..self.tau.len())
                    .filter(|&m| m != j)
                    .map(|m| (s - self.tau[m]) / (self.tau[j] - self.tau[m]))
                    .product();
                basis * self.values[j][c]
            })
            .sum()
    }
}

#[derive(Debug, Clone, Copy)]
enum Col {
    Der(usize),
    State(usize),
    Alg(usize),
    Control(usize),
    Other,
}

/// (d x_end / d x0, d x_end / d u) of a step or an interval.
type Sensitivity = (DMatrix<f64>, DMatrix<f64>);

/// Stage states, stage algebraics, and their end's sensitivity.
type StageValues = (Vec<f64>, Vec<f64>, Option<Sensitivity>);

struct Assembled {
    r: DVector<f64>,
    /// The Newton matrix as (row, column, value) entries; repeats add up.
    j: Vec<Triplet<usize, usize, f64>>,
    j_x0: DMatrix<f64>,
    j_u: DMatrix<f64>,
}

/// The sparse LU of a Newton matrix: the train's step has 1,698 unknowns, whose
/// dense LU took most of a second per Newton iteration.
struct NewtonLu {
    n: usize,
    lu: Lu<usize, f64>,
}

impl NewtonLu {
    /// The LU of the matrix of these entries, with the symbolic LU of
    /// `cached` where its pattern is this matrix's (else computed and kept
    /// there).
    fn new(
        n: usize,
        entries: &[Triplet<usize, usize, f64>],
        cached: &mut Option<(Vec<usize>, Vec<usize>, SymbolicLu<usize>)>,
    ) -> Option<NewtonLu> {
        let a = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, entries).ok()?;
        let pattern = a.symbolic();
        let same = cached.as_ref().is_some_and(|(cp, ri, _)| {
            cp.as_slice() == pattern.col_ptr() && ri.as_slice() == pattern.row_idx()
        });
        if !same {
            let symbolic = SymbolicLu::try_new(pattern).ok()?;
            *cached = Some((
                pattern.col_ptr().to_vec(),
                pattern.row_idx().to_vec(),
                symbolic,
            ));
        }
        let symbolic = cached.as_ref()?.2.clone();
        let lu = Lu::try_new_with_symbolic(symbolic, a.as_ref()).ok()?;
        Some(NewtonLu { n, lu })
    }

    /// Solve for every column of `b` (None if the result is not finite: a
    /// singular matrix).
    fn solve(&self, b: &DMatrix<f64>) -> Option<DMatrix<f64>> {
        let mut x = b.clone();
        let cols = x.ncols();
        let slice = x.as_mut_slice();
        self.lu
            .solve_in_place(MatMut::from_column_major_slice_mut(slice, self.n, cols));
        x.iter().all(|v| v.is_finite()).then_some(x)
    }
}

impl Plant {
    pub fn new(code: &ModelCode) -> Result<Plant, PlantError> {
        let (model, set): (&Model, &KernelSet) = (&code.model, &code.set);
        let dae = set
            .kernels
            .iter()
            .position(|k| k.kind == KernelKind::Dae)
            .ok_or_else(|| PlantError("the model has no DAE to simulate".into()))?;
        let states: Vec<VarId> = model.vars_of(VarKind::State).map(|(v, _)| v).collect();
        let algebraics: Vec<VarId> = model.vars_of(VarKind::Algebraic).map(|(v, _)| v).collect();
        let controls: Vec<VarId> = model.vars_of(VarKind::Control).map(|(v, _)| v).collect();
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
                    VarKind::Control => {
                        Col::Control(controls.iter().position(|w| *w == v).unwrap_or(0))
                    }
                    _ => Col::Other,
                },
                _ => Col::Other,
            })
            .collect();
        Ok(Plant {
            set: code.set.clone(),
            ev: code.ev.clone(),
            dae,
            // Rebuilt by each integration for its options' `collocation`.
            radau: Radau::new(PlantOptions::default().collocation),
            names: set.kernels[dae].rows.clone(),
            states,
            algebraics,
            control_bounds: controls
                .iter()
                .map(|v| (model.var(*v).lo, model.var(*v).hi))
                .collect(),
            controls,
            profile: None,
            series: Vec::new(),
            series_start: 0.0,
            cols,
            newton_symbolic: None,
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

    /// Disturbances that follow series in time over the next integrations,
    /// each plus an offset (its noise), from time `t_start` at the start of
    /// [`Plant::integrate`]; they override [`Plant::set_input`]'s values.
    pub fn set_input_series(
        &mut self,
        series: Vec<(VarId, crate::model::Series, f64)>,
        t_start: f64,
    ) {
        let layout = &self.set.layout;
        self.series = series
            .into_iter()
            .map(|(v, s, offset)| (layout.var(v), s, offset))
            .collect();
        self.series_start = t_start;
    }

    /// Controls that follow a profile over the next [`Plant::integrate`]
    /// (its time counted from that call's start), or `None` for the values
    /// set with [`Plant::set_input`]. Linearizations need constant controls.
    pub fn set_control_profile(&mut self, profile: Option<ControlProfile>) {
        self.profile = profile;
    }

    /// Residuals of one step's collocation equations at the stage values `u`
    /// (per stage: states then algebraics), their Jacobian, and with `params`
    /// also their derivatives with respect to x0 and the controls.
    fn assemble(&mut self, t: f64, x0: &[f64], u: &[f64], hs: f64, params: bool) -> Assembled {
        let (nx, nz, k) = (self.states.len(), self.algebraics.len(), self.radau.k);
        let nv = nx + nz;
        let n = k * nv;
        let nu = self.controls.len();
        let set = self.set.clone();
        let kernel = &set.kernels[self.dae];
        let rows = kernel.rows.len();
        let mut vals = vec![0.0; rows];
        let mut jac = vec![0.0; kernel.jac.nnz()];
        let mut out = Assembled {
            r: DVector::zeros(n),
            j: Vec::with_capacity(k * k * kernel.jac.nnz()),
            j_x0: DMatrix::zeros(if params { n } else { 0 }, nx),
            j_u: DMatrix::zeros(if params { n } else { 0 }, nu),
        };
        for s in 0..k {
            self.load_stage(t, s, x0, u, hs);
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
            for (i, v) in vals.iter().enumerate() {
                out.r[s * nv + i] = *v;
            }
            for (p, &(i, c)) in kernel.jac.entries.iter().enumerate() {
                let row = s * nv + i as usize;
                match self.cols[c as usize] {
                    Col::Der(st) => {
                        for q in 0..k {
                            let v = self.radau.d[s][q + 1] / hs * jac[p];
                            out.j.push(Triplet::new(row, q * nv + st, v));
                        }
                        if params {
                            out.j_x0[(row, st)] += self.radau.d[s][0] / hs * jac[p];
                        }
                    }
                    Col::State(st) => out.j.push(Triplet::new(row, s * nv + st, jac[p])),
                    Col::Alg(a) => out.j.push(Triplet::new(row, s * nv + nx + a, jac[p])),
                    Col::Control(c) if params => out.j_u[(row, c)] += jac[p],
                    Col::Control(_) | Col::Other => {}
                }
            }
        }
        out
    }

    /// One Radau IIA step of length hs from (x0, z guess): Newton on the stage
    /// values. Returns the stage values (X_1..X_K, Z_1..Z_K), and with `sens`
    /// the derivatives of the step's end state with respect to x0 and the
    /// controls (implicit function theorem at the converged stages), or None.
    fn radau_step(
        &mut self,
        t: f64,
        x0: &[f64],
        z0: &[f64],
        hs: f64,
        sens: bool,
    ) -> Option<StageValues> {
        let (nx, nz, k) = (self.states.len(), self.algebraics.len(), self.radau.k);
        let nv = nx + nz;
        let n = k * nv;
        let mut u = vec![0.0; n];
        for s in 0..k {
            u[s * nv..s * nv + nx].copy_from_slice(x0);
            u[s * nv + nx..(s + 1) * nv].copy_from_slice(z0);
        }
        for _iter in 0..25 {
            let a = self.assemble(t, x0, &u, hs, false);
            if a.r.iter().any(|v| !v.is_finite()) {
                return None;
            }
            let lu = NewtonLu::new(n, &a.j, &mut self.newton_symbolic)?;
            let rhs = DMatrix::from_column_slice(n, 1, (-&a.r).as_slice());
            let delta = lu.solve(&rhs)?;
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
                let sensitivity = if sens {
                    let a = self.assemble(t, x0, &u, hs, true);
                    let lu = NewtonLu::new(n, &a.j, &mut self.newton_symbolic)?;
                    let du_dx0 = lu.solve(&(-&a.j_x0))?;
                    let du_du = lu.solve(&(-&a.j_u))?;
                    let last = (k - 1) * nv;
                    Some((
                        du_dx0.rows(last, nx).into_owned(),
                        du_du.rows(last, nx).into_owned(),
                    ))
                } else {
                    None
                };
                return Some((x, z, sensitivity));
            }
        }
        None
    }

    /// The kernel inputs at stage s of a step that starts at time t.
    fn load_stage(&mut self, t: f64, s: usize, x0: &[f64], u: &[f64], hs: f64) {
        let (nx, k) = (self.states.len(), self.radau.k);
        let nv = nx + self.algebraics.len();
        let layout = &self.set.layout;
        let ts = t + self.radau.tau[s] * hs;
        for (slot, series, offset) in &self.series {
            self.inputs[*slot as usize] = series.at(self.series_start + ts) + offset;
        }
        if let Some(p) = &self.profile {
            for (c, v) in self.controls.iter().enumerate() {
                let (lo, hi) = self.control_bounds[c];
                self.inputs[layout.var(*v) as usize] = p.value(c, ts).clamp(lo, hi);
            }
        }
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
        self.run(x0, z0, h, opts, false).map(|(step, _)| step)
    }

    /// As [`Plant::integrate`], and the one-step map's Jacobians
    /// `A = d x(h) / d x0` and `B = d x(h) / d u` (controls in model order),
    /// exact to the integrator's accuracy: each accepted step's sensitivity comes
    /// from the implicit function theorem on its collocation equations, chained.
    pub fn linearize(
        &mut self,
        x0: &[f64],
        z0: &[f64],
        h: f64,
        opts: &PlantOptions,
    ) -> Result<(PlantStep, DMatrix<f64>, DMatrix<f64>), PlantError> {
        if self.profile.is_some() {
            return Err(PlantError(
                "a linearization needs constant controls: clear the control profile".into(),
            ));
        }
        let (step, ab) = self.run(x0, z0, h, opts, true)?;
        let (a, b) = ab.ok_or_else(|| PlantError("no sensitivity computed".into()))?;
        Ok((step, a, b))
    }

    fn run(
        &mut self,
        x0: &[f64],
        z0: &[f64],
        h: f64,
        opts: &PlantOptions,
        sens: bool,
    ) -> Result<(PlantStep, Option<Sensitivity>), PlantError> {
        let points = opts.collocation.clamp(1, 5);
        if self.radau.k != points {
            self.radau = Radau::new(points);
        }
        let (nx, nz, k) = (self.states.len(), self.algebraics.len(), self.radau.k);
        let nu = self.controls.len();
        let order = (2 * k - 1) as f64;
        let mut t = 0.0;
        let mut x = x0.to_vec();
        let mut z = z0.to_vec();
        let mut hs = opts.fixed_step.unwrap_or(h);
        let (mut steps, mut rejected) = (0, 0);
        let end_x = |xs: &[f64]| xs[(k - 1) * nx..k * nx].to_vec();
        let end_z = |zs: &[f64]| zs[(k - 1) * nz..k * nz].to_vec();
        // Accumulated sensitivities of the current x.
        let mut s_x = DMatrix::<f64>::identity(nx, nx);
        let mut s_u = DMatrix::<f64>::zeros(nx, nu);
        let chain = |s_x: &mut DMatrix<f64>, s_u: &mut DMatrix<f64>, sens: &Option<Sensitivity>| {
            if let Some((phi, psi)) = sens {
                *s_u = phi * &*s_u + psi;
                *s_x = phi * &*s_x;
            }
        };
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
                let Some((xs, zs, ds)) = self.radau_step(t, &x, &z, hs, sens) else {
                    return Err(self.failure(t, hs));
                };
                chain(&mut s_x, &mut s_u, &ds);
                x = end_x(&xs);
                z = end_z(&zs);
                t += hs;
                steps += 1;
                continue;
            }
            // Step doubling: one step of hs against two of hs/2.
            // With sensitivities, the error estimate covers them too: at a
            // steady state the state's own estimate is zero and would accept
            // one step of any length, whose Jacobian is then only that step's.
            let full = self.radau_step(t, &x, &z, hs, sens);
            let half1 = self.radau_step(t, &x, &z, hs / 2.0, sens);
            let half = half1.and_then(|(xs, zs, d1)| {
                self.radau_step(t + hs / 2.0, &end_x(&xs), &end_z(&zs), hs / 2.0, sens)
                    .map(|(x2, z2, d2)| (x2, z2, d1, d2))
            });
            match (full, half) {
                (Some((xf, _, df)), Some((xh, zh, d1, d2))) => {
                    let x_full = end_x(&xf);
                    let (x_half, z_half) = (end_x(&xh), end_z(&zh));
                    let mut diff = x_full
                        .iter()
                        .zip(&x_half)
                        .map(|(a, b)| (a - b).abs() / (1.0 + b.abs()))
                        .fold(0.0f64, f64::max);
                    if let (Some((pf, qf)), Some((p1, q1)), Some((p2, q2))) = (&df, &d1, &d2) {
                        let p_half = p2 * p1;
                        let q_half = p2 * q1 + q2;
                        let rel = |a: &DMatrix<f64>, b: &DMatrix<f64>| {
                            a.iter()
                                .zip(b.iter())
                                .map(|(u, v)| (u - v).abs() / (1.0 + v.abs()))
                                .fold(0.0f64, f64::max)
                        };
                        diff = diff.max(rel(pf, &p_half)).max(rel(qf, &q_half));
                    }
                    let est = diff / (2f64.powf(order) - 1.0);
                    if est <= opts.tol || hs < 1e-12 * h.max(1.0) {
                        t += hs;
                        x = x_half;
                        z = z_half;
                        steps += 1;
                        chain(&mut s_x, &mut s_u, &d1);
                        chain(&mut s_x, &mut s_u, &d2);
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
        let step = PlantStep {
            x,
            z,
            steps,
            rejected,
        };
        Ok((step, sens.then_some((s_x, s_u))))
    }

    fn failure(&self, t: f64, hs: f64) -> PlantError {
        let _ = &self.names;
        PlantError(format!(
            "the plant simulation failed at t = {t:.6e} (step {hs:.3e}): Newton's method does not converge on the DAE (is the state outside the model's domain?)"
        ))
    }
}
