//! Transcription: a model and a scenario to the Radau-collocated NLP, evaluated
//! by the model's per-point kernels.
//!
//! Variables: the initial state `x_0`, then per element `e` the states at its
//! collocation points `x_{e,1..K}` (the last is the element's end and the next
//! element's start, so states are continuous), the algebraics at its points
//! `z_{e,1..K}` and its controls (`u_e`, held over the element, or `u_{e,1..K}`
//! with `controls = points`, see [`ControlHold`]), then the elastic slacks
//! of soft constraints, soft bounds and soft terminal conditions, in the
//! order of their rows. Rows: `x_0 = p` (the initial state, a parameter), the
//! DAE residual at every collocation point with `xdot` from the collocation
//! polynomial, path constraints at collocation points, soft bounds at element
//! ends (thesis eq. 3.2 at the sampling instants 1..N-1, and at N without a
//! terminal condition), then the terminal condition ([`TerminalCondition`]):
//! an endpoint, hard or softened, or the QIH region's row. `build.rs` makes
//! them in this order.
//!
//! Invariant: a kernel column maps to NLP variables through a short linear
//! combination per point ([`ColMap`]), so Jacobians and Hessians of the NLP are
//! scatters of the kernels' — computed once per horizon as plans, never with
//! symbolic work, so the horizon can change without recompiling.

// Layouts are indexed by (element, point, state) as the method is written.
#![allow(clippy::needless_range_loop)]

mod build;
mod horizon;
mod kernel_nlp;
pub mod nl;
pub mod radau;
pub mod scenario;
pub mod static_nlp;
pub use static_nlp::StaticNlp;
pub mod steady;

use crate::expr::kernel::{KernelId, KernelSet};
use crate::jit::evaluator::{Evaluator, Part};
pub use crate::model::Guess;
use crate::model::{
    ControlHold, CostSampling, Model, OnSetpointChange, RowSlack, RowsAt, VarId, VarKind,
};
use crate::solve::{self, ParamDerivatives, Problem};
use radau::Radau;
use std::sync::Arc;

pub use crate::jit::ModelCode;
pub use crate::model::substitute::controller_model;

/// What the transcription needs from a scenario, resolved to numbers.
#[derive(Debug, Clone)]
pub struct OcpSpec {
    pub horizon: usize,
    pub step: f64,
    pub collocation: usize,
    /// Objective: weight and cost kernel.
    pub objective: Vec<(f64, KernelId)>,
    pub sampling: CostSampling,
    /// Control values per element: one, or one per collocation point.
    pub controls: ControlHold,
    /// Where soft bounds and path constraints hold in each element.
    pub soft_at: RowsAt,
    pub constraints_at: RowsAt,
    /// What holds at the horizon's end.
    pub terminal: TerminalCondition,
    /// Penalty rho of soft-bound and soft-constraint slacks.
    pub penalty: f64,
    /// Setpoint value of every model variable (for `ss()` and the endpoint).
    pub setpoint: Vec<f64>,
    /// The initial state, per model state in order.
    pub x0: Vec<f64>,
    /// The controls of the initial point, per model control in order and
    /// projected onto their bounds: what the plant runs with before the
    /// controller has a plan (its fallback when the first NLP fails; at a
    /// steady initial point this holds the plant where it is).
    pub u0: Vec<f64>,
    /// The control in force before the horizon's first element, per model
    /// control: what `delta()` of the first element moves from (the move
    /// applied at the last sampling instant; `u0` before the first).
    pub previous: Vec<f64>,
    /// Value of every model variable used as a fixed input (disturbances).
    pub fixed: Vec<f64>,
    /// Disturbances given in time, read at each point's time from `t0`
    /// (instead of their value in `fixed`).
    pub profiles: Vec<(VarId, crate::model::Series)>,
    /// The time of the horizon's start (the measurement's), for `profiles`.
    pub t0: f64,
    /// How the first solve is initialized.
    pub guess: Guess,
    /// eNMPC-sc's stabilizing constraint (5.6g): Σ_{i<N} L_tr(z_i, v_i) <=
    /// Δ_k + ξ^S, Δ_k set between solves ([`CollocatedNlp::set_stabilizing_bound`]).
    pub stabilizing: Option<StabilizingSpec>,
}

impl OcpSpec {
    /// The costs the QIH terminal conditions (P, K and the region) are built
    /// from: the stabilizing constraint's where there is one, the objective's
    /// otherwise, unless `qih(cost = ...)` names one. eNMPC's terminal conditions are the tracking controller's
    /// (thesis 5.35, 5.6.1 with Table 4.7); an economic objective, linear in
    /// the controls, has no curvature to build an LQR from.
    pub fn terminal_costs(&self) -> Vec<(f64, KernelId)> {
        if let TerminalCondition::Qih { cost: Some(k), .. } = self.terminal {
            return vec![(1.0, k)];
        }
        match self.stabilizing {
            Some(st) => vec![(1.0, st.kernel)],
            None => self.objective.clone(),
        }
    }
}

/// A solution's slacks by kind: soft bounds and constraints (Σξ^x), the
/// endpoint or terminal region (ξ^ss, ξ^N), the stabilizing row (ξ^S).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct SlackSums {
    pub constraints: f64,
    pub terminal: f64,
    pub stabilizing: f64,
}

/// The stabilizing constraint of eNMPC-sc (thesis 5.4f, 5.6g).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StabilizingSpec {
    /// The cost L_tr summed over the horizon (at element starts, as 5.5).
    pub kernel: KernelId,
    /// δ of Δ_k = V_{k-1} - δ L_tr(x_{k-1}, u_{k-1}).
    pub delta: f64,
    /// With QIH terminal conditions, ψ(z_N) in the row and in V_k (5.35f).
    pub terminal_cost: bool,
    /// What Δ_k is after a setpoint change or state reset.
    pub on_change: OnSetpointChange,
    /// With ξ^S (penalized) or without.
    pub slack: RowSlack,
}

/// The conditions on the horizon's last state z_N.
#[derive(Debug, Clone)]
pub enum TerminalCondition {
    /// None (thesis 2.17).
    Free,
    /// z_N = x_ss (2.21); `soft`: with l1-penalized slacks (3.2g with c_f = 0),
    /// so that noise can never make the NLP infeasible.
    Endpoint { soft: bool },
    /// Quasi-infinite-horizon terminal cost and region (3.1, 4.28): the
    /// scenario's settings, and the region computed from them
    /// (`control::terminal`, `pipeline::ScenarioProblem::prepare`). The NLP
    /// is not built while `region` is `None`.
    Qih {
        settings: QihSettings,
        region: Option<TerminalSpec>,
        /// The kernel of `settings.cost`, where the scenario names one.
        cost: Option<KernelId>,
    },
}

pub use crate::model::QihSettings;

impl OcpSpec {
    /// The QIH settings, if the terminal conditions are QIH.
    pub fn qih(&self) -> Option<&QihSettings> {
        match &self.terminal {
            TerminalCondition::Qih { settings, .. } => Some(settings),
            _ => None,
        }
    }

    pub fn qih_mut(&mut self) -> Option<&mut QihSettings> {
        match &mut self.terminal {
            TerminalCondition::Qih { settings, .. } => Some(settings),
            _ => None,
        }
    }

    /// The computed QIH terminal cost and region (thesis 3.2g, softened with
    /// the scenario's penalty), if any.
    pub fn region(&self) -> Option<&TerminalSpec> {
        match &self.terminal {
            TerminalCondition::Qih { region, .. } => region.as_ref(),
            _ => None,
        }
    }

    /// Give QIH terminal conditions their region (no effect on others).
    pub fn set_region(&mut self, spec: TerminalSpec) {
        if let TerminalCondition::Qih { region, .. } = &mut self.terminal {
            *region = Some(spec);
        }
    }
}

/// A computed QIH terminal cost and region.
#[derive(Debug, Clone)]
pub struct TerminalSpec {
    /// P, states in model order (row-major, nx * nx).
    pub p: Vec<f64>,
    pub radius: f64,
}

impl TerminalSpec {
    /// Stands in for a region not computed yet where only the NLP's shape
    /// matters ([`CollocatedNlp::shape`]): sizes do not depend on P or the radius.
    fn placeholder(nx: usize) -> TerminalSpec {
        TerminalSpec {
            p: vec![1.0; nx * nx],
            radius: 1.0,
        }
    }
}

/// A state's guess at the fraction `t` of the horizon.
fn guessed_state(guess: Guess, x0: f64, target: f64, t: f64) -> f64 {
    match guess {
        Guess::Constant => x0,
        Guess::Linear => x0 + (target - x0) * t,
    }
}

/// Where each kernel column's value comes from at one point: a linear
/// combination of NLP variables.
type ColMap = Vec<Vec<(usize, f64)>>;

/// States at element ends: (time, value of each state).
pub type StatePath = Vec<(f64, Vec<f64>)>;

/// Where the per-element variables sit: `x_0`, then per element its states at
/// the K collocation points, its algebraics there and its control values.
#[derive(Debug, Clone, Copy)]
struct Layout {
    nx: usize,
    nz: usize,
    nu: usize,
    kk: usize,
    /// Control values per element: 1, or K with `controls = points`.
    ku: usize,
}

impl Layout {
    fn per_elem(&self) -> usize {
        self.kk * self.nx + self.kk * self.nz + self.ku * self.nu
    }

    fn base(&self, e: usize) -> usize {
        self.nx + e * self.per_elem()
    }

    /// The element of a state, algebraic or control variable (None: x_0).
    fn element_of(&self, j: usize) -> Option<usize> {
        (j >= self.nx).then(|| (j - self.nx) / self.per_elem())
    }

    /// State s of element e at j = 0 (its start, the previous element's end,
    /// or x_0) or at collocation point j = 1..K.
    fn xv(&self, e: usize, j: usize, s: usize) -> usize {
        match (j, e) {
            (0, 0) => s,
            (0, _) => self.base(e - 1) + (self.kk - 1) * self.nx + s,
            _ => self.base(e) + (j - 1) * self.nx + s,
        }
    }

    /// Algebraic a at collocation point k = 0..K-1 of element e.
    fn zv(&self, e: usize, k: usize, a: usize) -> usize {
        self.base(e) + self.kk * self.nx + k * self.nz + a
    }

    /// Control c in force at collocation point k = 0..K-1 of element e.
    fn uv(&self, e: usize, k: usize, c: usize) -> usize {
        let piece = if self.ku == 1 { 0 } else { k };
        self.base(e) + self.kk * (self.nx + self.nz) + piece * self.nu + c
    }

    /// Element e's control values, pieces in time order.
    fn controls(&self, e: usize) -> std::ops::Range<usize> {
        let start = self.uv(e, 0, 0);
        start..start + self.ku * self.nu
    }
}

/// A linear row: its index, its terms (variable, coefficient) and a constant.
type LinearRow = (usize, Vec<(usize, f64)>, f64);

/// A kernel evaluated at a point, contributing rows or objective terms.
#[derive(Debug, Clone)]
struct Block {
    point: usize,
    kernel: usize,
    /// First NLP row (constraint blocks) or None (objective blocks).
    row0: Option<usize>,
    /// The block's factor: its objective weight, or 1 for the rows of the
    /// DAE and path constraints (the stabilizing row's terms sum several
    /// blocks into one row).
    weight: f64,
}

/// Where a kernel point sits in the horizon.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointWhere {
    pub element: usize,
    /// The collocation point (0-based), None for an element's start.
    pub point: Option<usize>,
    /// Time from the horizon's start, in the scenario's time unit.
    pub time: f64,
}

/// A kernel row that is NaN or infinite at a point of the horizon, with the
/// kernel's inputs there (for [`crate::report::non_finite`]).
#[derive(Debug, Clone)]
pub struct NonFinite {
    pub kernel: usize,
    /// The row in the kernel (its span is the model line).
    pub row: usize,
    pub value: f64,
    pub at: PointWhere,
    pub inputs: Vec<f64>,
}

/// Sizes of the collocated NLP, as `compile --emit nlp --json` prints them.
#[derive(Debug, Clone, serde::Serialize)]
pub struct NlpSizes {
    pub variables: usize,
    pub equality_constraints: usize,
    pub inequality_constraints: usize,
    pub jacobian_nonzeros: usize,
    pub hessian_nonzeros: usize,
    pub horizon: usize,
    pub collocation: usize,
}

/// Clone: a copy shares the code and has its own buffers, so that copies
/// solve from several starts at once on separate threads.
#[derive(Clone)]
pub struct CollocatedNlp {
    model: Arc<Model>,
    set: Arc<KernelSet>,
    ev: Arc<Evaluator>,
    pub spec: OcpSpec,
    radau: Radau,
    states: Vec<VarId>,
    controls: Vec<VarId>,
    /// Sizes and where each element's variables sit (algebraics included).
    layout: Layout,
    n: usize,
    m: usize,
    points: Vec<ColMap>,
    /// The element, collocation point and time of each point.
    point_where: Vec<PointWhere>,
    blocks: Vec<Block>,
    xl: Vec<f64>,
    xu: Vec<f64>,
    gl: Vec<f64>,
    gu: Vec<f64>,
    x_init: Vec<f64>,
    /// Linear rows: nlp row -> [(var, coefficient)] and a constant.
    linear: Vec<LinearRow>,
    /// Linear objective terms (slack penalties).
    linear_obj: Vec<(usize, f64)>,
    jac_struct: Vec<(usize, usize)>,
    /// (block, kernel entry, nlp entry, coefficient)
    jac_plan: Vec<(usize, usize, usize, f64)>,
    /// Constant Jacobian entries (linear rows): (nlp entry, value).
    jac_const: Vec<(usize, f64)>,
    hess_struct: Vec<(usize, usize)>,
    hess_plan: Vec<(usize, usize, usize, f64)>,
    grad_plan: Vec<(usize, usize, usize, f64)>,
    inputs: Vec<f64>,
    buf: Vec<f64>,
    scratch: Vec<f64>,
    var_names: Vec<String>,
    row_names: Vec<String>,
    /// The model's `scale` of each variable and row, if any differs from 1.
    scaling: Option<(Vec<f64>, Vec<f64>)>,
    /// Endpoint rows: (nlp row, state index), whose bounds follow the setpoint.
    endpoint_rows: Vec<(usize, usize)>,
    /// Variables from here on are elastic slacks (penalized, bounds kept exact).
    first_slack: usize,
    /// Rows with an elastic slack in them (bounds kept exact too).
    elastic_rows: Vec<bool>,
    /// The receding-horizon shift: variable (row) i of a warm start takes the
    /// previous solution's variable (multiplier) `shift_var[i]` (`shift_row[i]`),
    /// the same quantity one element later.
    shift_var: Vec<usize>,
    shift_row: Vec<usize>,
    /// The element of each variable and row (None: x_0, the initial rows
    /// and the terminal parts), for warm starts across horizons.
    var_elem: Vec<Option<usize>>,
    row_elem: Vec<Option<usize>>,
    /// z_N, per state; the terminal region's row; Jacobian entries of that row
    /// per state; Hessian entries (index, i, j) of the terminal terms.
    end_vars: Vec<usize>,
    terminal_row: Option<usize>,
    /// The stabilizing constraint's row and its slack ξ^S.
    stabilizing_row: Option<(usize, Option<usize>)>,
    /// The endpoint's or terminal region's slacks.
    terminal_slacks: Vec<usize>,
    terminal_jac: Vec<usize>,
    /// Jacobian entries of ψ(z_N) in the stabilizing row, per state (empty
    /// unless the row holds the QIH terminal cost, 5.35f).
    stabilizing_jac: Vec<usize>,
    terminal_hess: Vec<(usize, usize, usize)>,
    /// With `delta()`: the first variable and the first row of the applied
    /// controls (one each per control), fixed to `spec.previous`.
    applied: Option<(usize, usize)>,
    /// Per point, the profiled disturbances' (slot, value) at its time,
    /// set with the time ([`Self::set_time`]) rather than per evaluation.
    profile_inputs: Vec<Vec<(u32, f64)>>,
    /// The KKT pattern's analysis and buffers, kept from solve to solve.
    kkt_cache: solve::KktCache,
    /// A block's multipliers, for the Hessian's evaluation.
    lambda_buf: Vec<f64>,
    /// d = z_N − x_ss and Pd at the last point evaluated ([`Self::load_terminal`]).
    term_d: Vec<f64>,
    term_pd: Vec<f64>,
}

/// The receding-horizon shift as an index map: the r-th item of element e
/// takes the r-th item of element e + 1; items of the last element and items
/// of no element keep their own. Elements may differ in their trailing items
/// only (the last element has no soft-bound slacks under a terminal
/// condition, and those are created last), so the common prefix is what
/// corresponds.
fn shift_map(elem_of: &[Option<usize>], ne: usize) -> Vec<usize> {
    horizon::transfer_map(elem_of, ne, elem_of, ne)
        .into_iter()
        .enumerate()
        .map(|(i, from)| from.unwrap_or(i))
        .collect()
}

/// Errors building the NLP (a scenario that asks for what the model cannot do).
#[derive(Debug)]
pub struct TranscribeError(pub String);

impl std::fmt::Display for TranscribeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl CollocatedNlp {
    /// Symbolic analyses of the KKT pattern run by this NLP's solves (one,
    /// however many times it is solved; a clone counts its original's).
    pub fn kkt_analyses(&self) -> usize {
        self.kkt_cache.analyses()
    }
}

impl CollocatedNlp {
    /// The sizes of the NLP of `spec`, its QIH region not computed yet.
    pub fn shape(code: &ModelCode, mut spec: OcpSpec) -> Result<NlpSizes, TranscribeError> {
        if spec.qih().is_some() && spec.region().is_none() {
            let nx = spec.x0.len();
            spec.set_region(TerminalSpec::placeholder(nx));
        }
        Ok(CollocatedNlp::new(code, spec)?.sizes())
    }

    /// The NLP of `spec` on `code`'s model (see [`build`] for the steps).
    pub fn new(code: &ModelCode, spec: OcpSpec) -> Result<Self, TranscribeError> {
        let (model, set): (&Model, &KernelSet) = (&code.model, &code.set);
        let cx = build::Context::new(model, set, &spec)?;
        let pts = build::kernel_points(&cx);
        let mut vars = build::element_vars(&cx);
        let first_slack = vars.len();
        let mut rows = build::Rows::default();
        let mut blocks = Vec::new();
        build::initial_rows(&cx, &mut rows);
        build::collocation_rows(&cx, &pts, &mut vars, &mut rows, &mut blocks);
        build::soft_bound_rows(&cx, &mut vars, &mut rows);
        let endpoint_rows = build::endpoint_rows(&cx, &mut vars, &mut rows);
        let terminal_row = build::terminal_region_row(&cx, &mut vars, &mut rows);
        let stabilizing_row = build::stabilizing_row(&cx, &pts, &mut vars, &mut rows, &mut blocks);
        let applied_rows = build::applied_control_rows(&cx, &mut rows);
        let applied_vars = cx.moves.then(|| cx.applied_control(0));
        build::objective_blocks(&cx, &pts, &mut blocks)?;
        let (n, m) = (vars.len(), rows.len());
        debug_assert_eq!((vars.elem.len(), rows.elem.len()), (n, m));
        debug_assert_eq!((vars.scale.len(), rows.scale.len()), (n, m));
        debug_assert_eq!(cx.dae_kernel().rows.len(), model.equations.len());
        let ne = spec.horizon;
        let shift_var = shift_map(&vars.elem, ne);
        let shift_row = shift_map(&rows.elem, ne);
        let mut elastic_rows = vec![false; m];
        for (row, terms, _) in &rows.linear {
            if terms.iter().any(|&(j, _)| j >= first_slack) {
                elastic_rows[*row] = true;
            }
        }
        let l = cx.layout;
        let end_vars: Vec<usize> = (0..l.nx).map(|s| l.xv(ne - 1, l.kk, s)).collect();
        let psi_row = stabilizing_row
            .filter(|_| spec.stabilizing.is_some_and(|st| st.terminal_cost))
            .map(|(row, _)| row);
        let terminal = spec.region().is_some().then_some(build::TerminalRows {
            end_vars: &end_vars,
            region: terminal_row,
            stabilizing: psi_row,
        });
        let plans = build::scatter_plans(set, &pts.points, &blocks, &rows.linear, terminal);
        let scaling = (vars.scale.iter().chain(&rows.scale).any(|&f| f != 1.0))
            .then(|| (vars.scale.clone(), rows.scale.clone()));
        let build::Context {
            states,
            controls,
            layout,
            radau,
            ..
        } = cx;
        Ok(CollocatedNlp {
            model: code.model.clone(),
            set: code.set.clone(),
            ev: code.ev.clone(),
            spec,
            radau,
            states,
            controls,
            layout,
            n,
            m,
            points: pts.points,
            point_where: pts.point_where,
            blocks,
            xl: vars.xl,
            xu: vars.xu,
            gl: rows.gl,
            gu: rows.gu,
            x_init: vars.init,
            linear: rows.linear,
            linear_obj: vars.penalties,
            jac_struct: plans.jac_struct,
            jac_plan: plans.jac_plan,
            jac_const: plans.jac_const,
            hess_struct: plans.hess_struct,
            hess_plan: plans.hess_plan,
            grad_plan: plans.grad_plan,
            inputs: set.layout.default_inputs(model),
            buf: Vec::new(),
            scratch: Vec::new(),
            var_names: vars.names,
            scaling,
            row_names: rows.names,
            endpoint_rows,
            first_slack,
            elastic_rows,
            shift_var,
            shift_row,
            var_elem: vars.elem,
            row_elem: rows.elem,
            end_vars,
            terminal_row,
            stabilizing_row,
            terminal_slacks: vars.terminal_slacks,
            terminal_jac: plans.terminal_jac,
            stabilizing_jac: plans.stabilizing_jac,
            terminal_hess: plans.terminal_hess,
            applied: applied_vars.zip(applied_rows),
            profile_inputs: Vec::new(),
            kkt_cache: solve::KktCache::default(),
            lambda_buf: Vec::new(),
            term_d: Vec::new(),
            term_pd: Vec::new(),
        }
        .with_profiles())
    }

    /// Its profiled disturbances' values at the points, from `spec.t0`.
    fn with_profiles(mut self) -> Self {
        self.profile_inputs = self.profile_values();
        self
    }

    /// A new initial state (the plant's measurement): the rows `x_0 = p`.
    ///
    /// The cold initial guess follows: states as [`Guess`] says from the new
    /// initial state (controls and algebraics keep theirs).
    pub fn set_initial_state(&mut self, x0: &[f64]) {
        let (nx, kk) = (self.states.len(), self.radau.k);
        for (s, &v) in x0.iter().enumerate().take(nx) {
            self.gl[s] = v;
            self.gu[s] = v;
        }
        self.spec.x0 = x0.to_vec();
        let ne = self.spec.horizon;
        for s in 0..nx {
            let target = self.spec.setpoint[self.states[s].index()];
            self.x_init[s] = x0[s];
            for e in 0..ne {
                for j in 1..=kk {
                    let t = (e as f64 + self.radau.tau[j - 1]) / ne as f64;
                    self.x_init[self.layout.xv(e, j, s)] =
                        guessed_state(self.spec.guess, x0[s], target, t);
                }
            }
        }
    }

    /// The cold guess from the current initial state and setpoint as `guess`
    /// says (see [`Guess`]), the NLP's own guess left as it is.
    pub(crate) fn cold_point(&self, guess: Guess) -> Vec<f64> {
        let mut x = self.x_init.clone();
        let (nx, kk, ne) = (self.states.len(), self.radau.k, self.spec.horizon);
        for s in 0..nx {
            let target = self.spec.setpoint[self.states[s].index()];
            for e in 0..ne {
                for j in 1..=kk {
                    let t = (e as f64 + self.radau.tau[j - 1]) / ne as f64;
                    x[self.layout.xv(e, j, s)] = guessed_state(guess, self.spec.x0[s], target, t);
                }
            }
        }
        if guess == Guess::Linear {
            let algebraics: Vec<VarId> = self
                .model
                .vars_of(VarKind::Algebraic)
                .map(|(v, _)| v)
                .collect();
            for e in 0..ne {
                for k in 0..kk {
                    for (a, v) in algebraics.iter().enumerate() {
                        x[self.layout.zv(e, k, a)] = self.spec.setpoint[v.index()];
                    }
                }
                for piece in 0..self.layout.ku {
                    for (c, v) in self.controls.iter().enumerate() {
                        x[self.layout.uv(e, piece, c)] = self.spec.setpoint[v.index()];
                    }
                }
            }
        }
        x
    }

    /// A new setpoint (every model variable): the tracking costs' `ss()` values
    /// and the endpoint constraint follow it.
    pub(crate) fn set_setpoint(&mut self, setpoint: Vec<f64>) {
        for &(row, s) in &self.endpoint_rows {
            let target = setpoint[self.states[s].index()];
            self.gl[row] = target;
            self.gu[row] = target;
        }
        self.spec.setpoint = setpoint;
    }

    /// New QIH terminal conditions (recomputed at a new setpoint, 4.28).
    pub(crate) fn set_terminal(&mut self, terminal: TerminalSpec) {
        if let Some(row) = self.terminal_row {
            self.gu[row] = terminal.radius * terminal.radius;
        }
        self.spec.set_region(terminal);
    }

    /// z_N - x_ss per state.
    fn terminal_deviation(&self, x: &[f64]) -> Vec<f64> {
        self.end_vars
            .iter()
            .zip(&self.states)
            .map(|(&j, v)| x[j] - self.spec.setpoint[v.index()])
            .collect()
    }

    /// The terminal cost ψ = d'Pd (0 without QIH terms).
    fn terminal_cost(&self, x: &[f64]) -> f64 {
        let d = self.terminal_deviation(x);
        self.terminal_gradient_half(&d)
            .iter()
            .zip(&d)
            .map(|(pd, d)| pd * d)
            .sum()
    }

    /// d = z_N − x_ss into `term_d` and Pd into `term_pd` (empty without
    /// QIH terms), into buffers: the solver's evaluations allocate nothing.
    fn load_terminal(&mut self, x: &[f64]) {
        let mut d = std::mem::take(&mut self.term_d);
        d.clear();
        d.extend(
            self.end_vars
                .iter()
                .zip(&self.states)
                .map(|(&j, v)| x[j] - self.spec.setpoint[v.index()]),
        );
        let mut pd = std::mem::take(&mut self.term_pd);
        pd.clear();
        if let Some(ts) = self.spec.region() {
            let nx = d.len();
            pd.extend((0..nx).map(|i| (0..nx).map(|j| ts.p[i * nx + j] * d[j]).sum::<f64>()));
        }
        self.term_d = d;
        self.term_pd = pd;
    }

    /// ψ = d'Pd from the loaded terminal terms.
    fn loaded_terminal_cost(&self) -> f64 {
        self.term_pd
            .iter()
            .zip(&self.term_d)
            .map(|(pd, d)| pd * d)
            .sum()
    }

    /// Pd at d = z_N - x_ss (half of ψ's gradient; empty without QIH terms).
    fn terminal_gradient_half(&self, d: &[f64]) -> Vec<f64> {
        let Some(ts) = self.spec.region() else {
            return Vec::new();
        };
        let nx = d.len();
        (0..nx)
            .map(|i| (0..nx).map(|j| ts.p[i * nx + j] * d[j]).sum())
            .collect()
    }

    /// ψ(z_N) is a term of the stabilizing row, and the row is in force.
    fn psi_in_stabilizing_row(&self) -> Option<usize> {
        let (row, _) = self.stabilizing_row?;
        (!self.stabilizing_jac.is_empty() && self.gu[row] < f64::INFINITY).then_some(row)
    }

    /// New values of the fixed inputs (disturbances the controller knows).
    /// Δ_k of the stabilizing row (5.6g), or `None` to leave the row out
    /// (an infinite bound: at k = 0 and after a setpoint change). A bound,
    /// not a rebuilt NLP: nothing is recompiled between solves.
    pub fn set_stabilizing_bound(&mut self, delta: Option<f64>) {
        if let Some((row, _)) = self.stabilizing_row {
            self.gu[row] = delta.unwrap_or(f64::INFINITY);
        }
    }

    /// The stabilizing row's bound Δ_k in force (`None`: left out).
    pub fn stabilizing_bound(&self) -> Option<f64> {
        let (row, _) = self.stabilizing_row?;
        self.gu[row].is_finite().then_some(self.gu[row])
    }

    /// V = Σ_{i<N} L_tr(z_i, v_i) at the point `x` (5.5), plus ψ(z_N) when
    /// the row holds it (5.36), the slack left out.
    pub fn stabilizing_value(&mut self, x: &[f64]) -> Option<f64> {
        let (row, _) = self.stabilizing_row?;
        self.fixed_inputs();
        let mut v = if self.stabilizing_jac.is_empty() {
            0.0
        } else {
            self.terminal_cost(x)
        };
        for b in 0..self.blocks.len() {
            if self.blocks[b].row0 == Some(row) {
                self.run_block(b, Part::Values, x, &[]);
                v += self.blocks[b].weight * self.buf[0];
            }
        }
        Some(v)
    }

    /// The stabilizing row's slack ξ^S and its multiplier (the adaptive
    /// regularization weight, "price of stability") at a solution.
    pub fn stabilizing_slack_and_multiplier(
        &self,
        x: &[f64],
        lambda: &[f64],
    ) -> Option<(f64, f64)> {
        let (row, slack) = self.stabilizing_row?;
        Some((slack.map_or(0.0, |j| x[j]), lambda[row]))
    }

    /// The slacks of a point, summed by kind (thesis 5.6: Σξ^x, ξ^ss or
    /// ξ^N, ξ^S), unscaled as the variables are.
    pub fn slack_sums(&self, x: &[f64]) -> SlackSums {
        let terminal: f64 = self.terminal_slacks.iter().map(|&j| x[j]).sum();
        let stabilizing = self
            .stabilizing_row
            .and_then(|(_, j)| j)
            .map_or(0.0, |j| x[j]);
        let all: f64 = x[self.first_slack..self.n].iter().sum();
        SlackSums {
            constraints: all - terminal - stabilizing,
            terminal,
            stabilizing,
        }
    }

    pub(crate) fn set_fixed(&mut self, fixed: Vec<f64>) {
        self.spec.fixed = fixed;
    }

    pub fn sizes(&self) -> NlpSizes {
        let eq = (0..self.m).filter(|&i| self.gl[i] == self.gu[i]).count();
        NlpSizes {
            variables: self.n,
            equality_constraints: eq,
            inequality_constraints: self.m - eq,
            jacobian_nonzeros: self.jac_struct.len(),
            hessian_nonzeros: self.hess_struct.len(),
            horizon: self.spec.horizon,
            collocation: self.radau.k,
        }
    }

    pub fn radau(&self) -> &Radau {
        &self.radau
    }

    /// The control applied at the last sampling instant, what `delta()` of
    /// the first element moves from: the rows `u_applied = u` (no effect on
    /// a model without `delta()`).
    pub fn set_previous_control(&mut self, u: &[f64]) {
        self.spec.previous = u.to_vec();
        if let Some((var, row)) = self.applied {
            for (c, &v) in u.iter().enumerate().take(self.controls.len()) {
                self.gl[row + c] = v;
                self.gu[row + c] = v;
                self.x_init[var + c] = v;
            }
        }
    }

    /// A point's parameters set to this NLP's: x_0 to `x0`, the applied
    /// controls to `spec.previous`.
    fn with_parameters(&self, x: &mut [f64], x0: &[f64]) {
        x[..x0.len()].copy_from_slice(x0);
        if let Some((var, _)) = self.applied {
            let nu = self.controls.len();
            x[var..var + nu].copy_from_slice(&self.spec.previous[..nu]);
        }
    }

    /// A previous solution shifted by one element (the receding-horizon warm
    /// start): element e takes element e + 1's values (its states, algebraics,
    /// controls and the slacks of its soft constraints), the last element
    /// repeats, `x_0` takes the new initial state and the applied controls
    /// the last move.
    pub fn shifted(&self, prev: &[f64], x0: &[f64]) -> Vec<f64> {
        let mut out = self.shifted_vars(prev);
        self.with_parameters(&mut out, x0);
        out
    }

    /// [`shifted`](Self::shifted) with the last element at the setpoint
    /// (its states, algebraics and controls): the shifted plan of Lemma 36,
    /// which with an endpoint z_N = x_ss is a feasible plan one step later.
    /// Slacks keep their shifted values.
    pub fn shifted_to_setpoint(&self, prev: &[f64], x0: &[f64]) -> Vec<f64> {
        let mut out = self.shifted(prev, x0);
        let (l, e) = (self.layout, self.spec.horizon - 1);
        let sp = &self.spec.setpoint;
        for (s, v) in self.states.iter().enumerate() {
            for j in 1..=l.kk {
                out[l.xv(e, j, s)] = sp[v.index()];
            }
        }
        let algebraics = self.model.vars_of(VarKind::Algebraic).map(|(v, _)| v);
        for (a, v) in algebraics.enumerate().take(l.nz) {
            for k in 0..l.kk {
                out[l.zv(e, k, a)] = sp[v.index()];
            }
        }
        for (c, v) in self.controls.iter().enumerate() {
            for k in 0..l.kk {
                out[l.uv(e, k, c)] = sp[v.index()];
            }
        }
        out
    }

    /// Per-variable values (bound multipliers, say) shifted by one element.
    pub fn shifted_vars(&self, prev: &[f64]) -> Vec<f64> {
        self.shift_var.iter().map(|&j| prev[j]).collect()
    }

    /// Per-row values (constraint multipliers) shifted by one element: a
    /// collocation row's multiplier is the adjoint of its state there, which
    /// moves with the state.
    pub fn shifted_rows(&self, prev: &[f64]) -> Vec<f64> {
        self.shift_row.iter().map(|&i| prev[i]).collect()
    }

    /// The state trajectory at element ends (time, values per state) and the
    /// controls per element, from an NLP solution: a value per control, or
    /// with `controls = points` a value per control at each collocation
    /// point in turn (named as in [`CollocatedNlp::control_names`]).
    pub fn trajectory(&self, x: &[f64]) -> (StatePath, Vec<Vec<f64>>) {
        let (nx, kk) = (self.states.len(), self.radau.k);
        let mut states = vec![(0.0, x[..nx].to_vec())];
        let mut controls = Vec::new();
        for e in 0..self.spec.horizon {
            let end = self.layout.xv(e, kk, 0);
            states.push(((e + 1) as f64 * self.spec.step, x[end..end + nx].to_vec()));
            controls.push(x[self.layout.controls(e)].to_vec());
        }
        (states, controls)
    }

    pub fn state_names(&self) -> Vec<String> {
        self.states
            .iter()
            .map(|v| self.model.var(*v).name.clone())
            .collect()
    }

    /// Names of an element's control values: the controls, or with
    /// `controls = points` each control at each point (`u@p2`: at point 2).
    pub fn control_names(&self) -> Vec<String> {
        let names: Vec<String> = self
            .controls
            .iter()
            .map(|v| self.model.var(*v).name.clone())
            .collect();
        if self.layout.ku == 1 {
            return names;
        }
        (1..=self.layout.ku)
            .flat_map(|k| names.iter().map(move |n| format!("{n}@p{k}")))
            .collect()
    }

    /// The model, kernels and evaluator the NLP is built on (for reports in
    /// the model's terms).
    pub fn code(&self) -> ModelCode {
        ModelCode {
            model: self.model.clone(),
            set: self.set.clone(),
            ev: self.ev.clone(),
        }
    }

    /// The kernel rows that are NaN or infinite at `x`, at most `limit`, in
    /// horizon order: what a failed evaluation points at in the model.
    pub fn non_finite(&mut self, x: &[f64], limit: usize) -> Vec<NonFinite> {
        self.fixed_inputs();
        let mut out = Vec::new();
        for b in 0..self.blocks.len() {
            if out.len() >= limit {
                break;
            }
            self.run_block(b, Part::Values, x, &[]);
            let blk = &self.blocks[b];
            for (row, &value) in self.buf.iter().enumerate() {
                if !value.is_finite() && out.len() < limit {
                    out.push(NonFinite {
                        kernel: blk.kernel,
                        row,
                        value,
                        at: self.point_where[blk.point],
                        inputs: self.inputs.clone(),
                    });
                }
            }
        }
        out
    }

    /// Fill the kernel inputs for a point from NLP variables (and the
    /// profiled disturbances at its time).
    fn load(&mut self, point: usize, x: &[f64]) {
        let cm = &self.points[point];
        let cols = &self.set.kernels[0].columns;
        for (c, terms) in cm.iter().enumerate() {
            let v: f64 = terms.iter().map(|&(j, a)| a * x[j]).sum();
            self.inputs[cols[c] as usize] = v;
        }
        if let Some(profiled) = self.profile_inputs.get(point) {
            for &(slot, value) in profiled {
                self.inputs[slot as usize] = value;
            }
        }
    }

    /// Per point, the profiled disturbances' (slot, value) at its time from
    /// `spec.t0` (empty without profiles).
    fn profile_values(&self) -> Vec<Vec<(u32, f64)>> {
        if self.spec.profiles.is_empty() {
            return Vec::new();
        }
        let layout = &self.set.layout;
        self.point_where
            .iter()
            .map(|at| {
                let t = self.spec.t0 + at.time;
                self.spec
                    .profiles
                    .iter()
                    .map(|(v, series)| (layout.var(*v), series.at(t)))
                    .collect()
            })
            .collect()
    }

    /// The time of the horizon's start, which profiled disturbances are read
    /// from (the closed loop's time of the measurement).
    pub fn set_time(&mut self, t0: f64) {
        self.spec.t0 = t0;
        self.profile_inputs = self.profile_values();
    }

    fn fixed_inputs(&mut self) {
        let layout = &self.set.layout;
        for (i, var) in self.model.vars.iter().enumerate() {
            let v = VarId(i as u32);
            self.inputs[layout.setpoint(v) as usize] = self.spec.setpoint[i];
            if var.kind == VarKind::Disturbance {
                self.inputs[layout.var(v) as usize] = self.spec.fixed[i];
            }
        }
    }

    /// Block `b` is a term of the stabilizing row while the row is left out
    /// (Δ = ∞): then it is not evaluated, so that the NLP is the one without
    /// the row (values, derivatives and the Lagrangian's Hessian alike).
    fn skipped(&self, b: usize) -> bool {
        match (self.stabilizing_row, self.blocks[b].row0) {
            (Some((row, _)), Some(r0)) => r0 == row && self.gu[row] == f64::INFINITY,
            _ => false,
        }
    }

    fn run_block(&mut self, b: usize, part: Part, x: &[f64], lambda: &[f64]) {
        let blk = self.blocks[b].clone();
        self.load(blk.point, x);
        let kernel = &self.set.kernels[blk.kernel];
        let len = match part {
            Part::Values => kernel.rows.len(),
            Part::Jac => kernel.jac.nnz(),
            Part::Hess => kernel.hess.nnz(),
            Part::JacP => kernel.jac_p.nnz(),
            Part::HessP => kernel.hess_p.nnz(),
        };
        self.buf.resize(len, 0.0);
        let mut buf = std::mem::take(&mut self.buf);
        self.ev.eval(
            blk.kernel,
            part,
            &self.inputs,
            lambda,
            &mut buf,
            &mut self.scratch,
        );
        self.buf = buf;
    }
}

impl Problem for CollocatedNlp {
    fn n(&self) -> usize {
        self.n
    }

    fn m(&self) -> usize {
        self.m
    }

    fn bounds(&self) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
        (
            self.xl.clone(),
            self.xu.clone(),
            self.gl.clone(),
            self.gu.clone(),
        )
    }

    fn initial_point(&self) -> Vec<f64> {
        self.x_init.clone()
    }

    fn objective(&mut self, x: &[f64]) -> f64 {
        self.fixed_inputs();
        let mut f: f64 = self.linear_obj.iter().map(|&(v, rho)| rho * x[v]).sum();
        self.load_terminal(x);
        f += self.loaded_terminal_cost();
        for b in 0..self.blocks.len() {
            if self.blocks[b].row0.is_none() {
                self.run_block(b, Part::Values, x, &[]);
                f += self.blocks[b].weight * self.buf[0];
            }
        }
        f
    }

    fn gradient(&mut self, x: &[f64], g: &mut [f64]) {
        self.fixed_inputs();
        g.iter_mut().for_each(|v| *v = 0.0);
        for &(v, rho) in &self.linear_obj {
            g[v] += rho;
        }
        self.load_terminal(x);
        for (i, pd) in self.term_pd.iter().enumerate() {
            g[self.end_vars[i]] += 2.0 * pd;
        }
        let plan = std::mem::take(&mut self.grad_plan);
        let mut current = usize::MAX;
        for &(b, p, v, a) in &plan {
            if b != current {
                self.run_block(b, Part::Jac, x, &[]);
                current = b;
            }
            g[v] += self.blocks[b].weight * a * self.buf[p];
        }
        self.grad_plan = plan;
    }

    fn constraints(&mut self, x: &[f64], c: &mut [f64]) {
        self.fixed_inputs();
        c.iter_mut().for_each(|v| *v = 0.0);
        for b in 0..self.blocks.len() {
            if let Some(r0) = self.blocks[b].row0 {
                if self.skipped(b) {
                    continue;
                }
                self.run_block(b, Part::Values, x, &[]);
                let w = self.blocks[b].weight;
                for (i, v) in self.buf.iter().enumerate() {
                    c[r0 + i] += w * v;
                }
            }
        }
        for (row, terms, k) in &self.linear {
            c[*row] += terms.iter().map(|&(v, a)| a * x[v]).sum::<f64>() + k;
        }
        self.load_terminal(x);
        if let Some(row) = self.terminal_row {
            c[row] += self.term_d.iter().map(|d| d * d).sum::<f64>();
        }
        if let Some(row) = self.psi_in_stabilizing_row() {
            c[row] += self.loaded_terminal_cost();
        }
    }

    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        self.jac_struct.clone()
    }

    fn jacobian(&mut self, x: &[f64], values: &mut [f64]) {
        self.fixed_inputs();
        values.iter_mut().for_each(|v| *v = 0.0);
        let plan = std::mem::take(&mut self.jac_plan);
        let (mut current, mut skip) = (usize::MAX, false);
        for &(b, p, idx, a) in &plan {
            // Plans are grouped by block: decide and evaluate once per block.
            if b != current {
                current = b;
                skip = self.skipped(b);
                if !skip {
                    self.run_block(b, Part::Jac, x, &[]);
                }
            }
            if !skip {
                values[idx] += a * self.buf[p];
            }
        }
        self.jac_plan = plan;
        for &(idx, a) in &self.jac_const {
            values[idx] += a;
        }
        self.load_terminal(x);
        if self.terminal_row.is_some() {
            for (s, &idx) in self.terminal_jac.iter().enumerate() {
                values[idx] += 2.0 * self.term_d[s];
            }
        }
        if self.psi_in_stabilizing_row().is_some() {
            for (s, &idx) in self.stabilizing_jac.iter().enumerate() {
                values[idx] += 2.0 * self.term_pd[s];
            }
        }
    }

    fn hessian_structure(&self) -> Vec<(usize, usize)> {
        self.hess_struct.clone()
    }

    fn hessian(&mut self, x: &[f64], sigma: f64, lambda: &[f64], values: &mut [f64]) {
        self.fixed_inputs();
        values.iter_mut().for_each(|v| *v = 0.0);
        let plan = std::mem::take(&mut self.hess_plan);
        let (mut current, mut skip) = (usize::MAX, false);
        let mut lam = std::mem::take(&mut self.lambda_buf);
        for &(b, p, idx, a) in &plan {
            if b != current {
                current = b;
                skip = self.skipped(b);
                if !skip {
                    let blk = &self.blocks[b];
                    let rows = self.set.kernels[blk.kernel].rows.len();
                    lam.clear();
                    match blk.row0 {
                        Some(r0) => {
                            lam.extend(lambda[r0..r0 + rows].iter().map(|l| l * blk.weight))
                        }
                        None => lam.push(sigma * blk.weight),
                    }
                    self.run_block(b, Part::Hess, x, &lam);
                }
            }
            if !skip {
                values[idx] += a * self.buf[p];
            }
        }
        self.hess_plan = plan;
        self.lambda_buf = lam;
        if let Some(ts) = self.spec.region() {
            let nx = self.states.len();
            let lam = self.terminal_row.map_or(0.0, |r| lambda[r]);
            // ψ's weight: the objective's σ and, in the stabilizing row, its multiplier.
            let psi = sigma + self.psi_in_stabilizing_row().map_or(0.0, |r| lambda[r]);
            for &(idx, i, j) in &self.terminal_hess {
                values[idx] += 2.0 * psi * ts.p[i * nx + j];
                if i == j {
                    values[idx] += 2.0 * lam;
                }
            }
        }
    }

    fn variable_name(&self, j: usize) -> String {
        self.var_names[j].clone()
    }

    /// The initial state x_0 = p: the parameters of the NLP's sensitivity
    /// (thesis 6.3-6.9), the first rows, each `x_0[s] = p_s`.
    fn n_params(&self) -> usize {
        self.states.len()
    }

    fn parameter_derivatives(
        &mut self,
        _x: &[f64],
        _sigma: f64,
        _lambda: &[f64],
    ) -> ParamDerivatives {
        ParamDerivatives {
            mixed: Vec::new(),
            jacobian: (0..self.states.len()).map(|s| (s, s, -1.0)).collect(),
        }
    }

    fn param_name(&self, k: usize) -> String {
        format!("initial {}", self.model.var(self.states[k]).name)
    }

    fn kkt_cache(&mut self) -> Option<&mut solve::KktCache> {
        Some(&mut self.kkt_cache)
    }

    fn user_scaling(&self) -> Option<(Vec<f64>, Vec<f64>)> {
        self.scaling.clone()
    }

    fn exact_bound(&self, j: usize) -> bool {
        j >= self.first_slack
    }

    fn exact_row(&self, i: usize) -> bool {
        self.elastic_rows.get(i).copied().unwrap_or(false)
    }

    fn constraint_name(&self, i: usize) -> String {
        self.row_names[i].clone()
    }
}
