//! Transcription: a model and a scenario to the Radau-collocated NLP, evaluated
//! by the model's per-point kernels.
//!
//! Variables: the initial state `x_0`, then per element `e` the states at its
//! collocation points `x_{e,1..K}` (the last is the element's end and the next
//! element's start, so states are continuous), the algebraics at its points
//! `z_{e,1..K}` and its controls (`u_e`, held over the element, or `u_{e,1..K}`
//! with `controls = points`, see [`ControlHold`]), then slacks of soft
//! bounds and soft constraints. Rows: `x_0 = p` (the initial state, a parameter),
//! the DAE residual at every collocation point with `xdot` from the collocation
//! polynomial, path constraints at collocation points, soft bounds at element
//! starts (thesis eq. 3.2 at i = 0..N-1) and an endpoint constraint if asked.
//!
//! Invariant: a kernel column maps to NLP variables through a short linear
//! combination per point ([`ColMap`]), so Jacobians and Hessians of the NLP are
//! scatters of the kernels' — computed once per horizon as plans, never with
//! symbolic work, so the horizon can change without recompiling.

// Layouts are indexed by (element, point, state) as the method is written.
#![allow(clippy::needless_range_loop)]

pub mod nl;
pub mod radau;
pub mod scenario;
pub mod static_nlp;
pub use static_nlp::StaticNlp;
pub mod steady;

use crate::expr::kernel::{Kernel, KernelKind, KernelSet};
use crate::jit::evaluator::{Evaluator, Part};
pub use crate::model::Guess;
use crate::model::{ControlHold, CostSampling, Model, VarId, VarKind};
use crate::solve::Problem;
use radau::Radau;
use std::collections::HashMap;
use std::sync::Arc;

pub use crate::jit::ModelCode;
pub use crate::model::substitute::controller_model;

/// What the transcription needs from a scenario, resolved to numbers.
#[derive(Debug, Clone)]
pub struct OcpSpec {
    pub horizon: usize,
    pub step: f64,
    pub collocation: usize,
    /// Objective: weight and cost kernel index.
    pub objective: Vec<(f64, usize)>,
    pub sampling: CostSampling,
    /// Control values per element: one, or one per collocation point.
    pub controls: ControlHold,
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
    /// Value of every model variable used as a fixed input (disturbances).
    pub fixed: Vec<f64>,
    /// How the first solve is initialized.
    pub guess: Guess,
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
    },
}

/// A scenario's `terminal = qih(...)` settings (thesis 4.2.1, 6.2.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QihSettings {
    /// rho_x, rho_u: the LQR weights are (1 + rho) times the stage cost's.
    pub rho: (f64, f64),
    /// One-step simulations for the nonlinearity bound.
    pub samples: usize,
    /// Radius of the ball around the setpoint in which states are sampled.
    pub sample_radius: Option<f64>,
    /// A given terminal radius, replacing the computed one.
    pub radius: Option<f64>,
    /// Which norm of A_K enters eq. 4.16.
    pub sigma: crate::model::SigmaRule,
}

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
    /// Objective weight (objective blocks).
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
    /// NLP rows from a kernel block: (block, kernel row, nlp row).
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
    /// z_N, per state; the terminal region's row; Jacobian entries of that row
    /// per state; Hessian entries (index, i, j) of the terminal terms.
    end_vars: Vec<usize>,
    terminal_row: Option<usize>,
    terminal_jac: Vec<usize>,
    terminal_hess: Vec<(usize, usize, usize)>,
}

/// The receding-horizon shift as an index map: the r-th item of element e
/// takes the r-th item of element e + 1; items of the last element and items
/// of no element keep their own. Elements may differ in their trailing items
/// only (the last element has no soft-bound slacks under a terminal
/// condition, and those are created last), so the common prefix is what
/// corresponds.
fn shift_map(elem_of: &[Option<usize>], ne: usize) -> Vec<usize> {
    let mut members: Vec<Vec<usize>> = vec![Vec::new(); ne];
    for (i, e) in elem_of.iter().enumerate() {
        if let Some(e) = e {
            members[*e].push(i);
        }
    }
    let mut map: Vec<usize> = (0..elem_of.len()).collect();
    for e in 0..ne.saturating_sub(1) {
        for (&to, &from) in members[e].iter().zip(&members[e + 1]) {
            map[to] = from;
        }
    }
    map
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
    /// The sizes of the NLP of `spec`, its QIH region not computed yet.
    pub fn shape(code: &ModelCode, mut spec: OcpSpec) -> Result<NlpSizes, TranscribeError> {
        if spec.qih().is_some() && spec.region().is_none() {
            let nx = spec.x0.len();
            spec.set_region(TerminalSpec::placeholder(nx));
        }
        Ok(CollocatedNlp::new(code, spec)?.sizes())
    }

    pub fn new(code: &ModelCode, spec: OcpSpec) -> Result<Self, TranscribeError> {
        let (model, set): (&Model, &KernelSet) = (&code.model, &code.set);
        let dae = set
            .kernels
            .iter()
            .position(|k| k.kind == KernelKind::Dae)
            .ok_or_else(|| TranscribeError("the model has no DAE equations to collocate".into()))?;
        let states: Vec<VarId> = model.vars_of(VarKind::State).map(|(v, _)| v).collect();
        let algebraics: Vec<VarId> = model.vars_of(VarKind::Algebraic).map(|(v, _)| v).collect();
        let controls: Vec<VarId> = model.vars_of(VarKind::Control).map(|(v, _)| v).collect();
        let (nx, nz, nu) = (states.len(), algebraics.len(), controls.len());
        let (ne, kk) = (spec.horizon, spec.collocation);
        if ne == 0 || !(1..=5).contains(&kk) || spec.step.is_nan() || spec.step <= 0.0 {
            return Err(TranscribeError(
                "horizon >= 1, collocation 1..5 and step > 0 are needed".into(),
            ));
        }
        if spec.qih().is_some() && spec.region().is_none() {
            return Err(TranscribeError(
                "the scenario asks for QIH terminal conditions: compute them first (control::terminal::for_scenario)".into(),
            ));
        }
        let radau = Radau::new(kk);
        let h = spec.step;
        let layout = Layout {
            nx,
            nz,
            nu,
            kk,
            ku: match spec.controls {
                ControlHold::Element => 1,
                ControlHold::Points => kk,
            },
        };
        let x0_at = |s: usize| s;
        let xv = |e, j, s| layout.xv(e, j, s);
        let zv = |e, k, a| layout.zv(e, k, a);
        let uv = |e, k, c| layout.uv(e, k, c);
        let mut n = layout.base(ne);
        let first_slack = n;
        // The element each variable and row belongs to (None: x_0, endpoint and
        // terminal parts), for the receding-horizon shift.
        let mut var_elem: Vec<Option<usize>> = (0..n).map(|j| layout.element_of(j)).collect();
        let mut row_elem: Vec<Option<usize>> = Vec::new();

        // Column maps: the kernel columns are [der(states), states, algebraics, controls].
        let kernel0: &Kernel = &set.kernels[dae];
        let ncols = kernel0.columns.len();
        debug_assert_eq!(ncols, 2 * nx + nz + nu);
        let mut points: Vec<ColMap> = Vec::new();
        let mut point_where: Vec<PointWhere> = Vec::new();
        let mut colloc_point = vec![vec![0usize; kk]; ne];
        for (e, row) in colloc_point.iter_mut().enumerate() {
            for (k, slot) in row.iter_mut().enumerate() {
                let mut cm: ColMap = vec![Vec::new(); ncols];
                for s in 0..nx {
                    cm[s] = (0..=kk).map(|j| (xv(e, j, s), radau.d[k][j] / h)).collect();
                    cm[nx + s] = vec![(xv(e, k + 1, s), 1.0)];
                }
                for a in 0..nz {
                    cm[2 * nx + a] = vec![(zv(e, k, a), 1.0)];
                }
                for c in 0..nu {
                    cm[2 * nx + nz + c] = vec![(uv(e, k, c), 1.0)];
                }
                *slot = points.len();
                points.push(cm);
                point_where.push(PointWhere {
                    element: e,
                    point: Some(k),
                    time: (e as f64 + radau.tau[k]) * h,
                });
            }
        }
        let mut start_point = vec![0usize; ne];
        for (e, slot) in start_point.iter_mut().enumerate() {
            let mut cm: ColMap = vec![Vec::new(); ncols];
            for s in 0..nx {
                cm[nx + s] = vec![(xv(e, 0, s), 1.0)];
            }
            // The element's first control value is in force at its start.
            for c in 0..nu {
                cm[2 * nx + nz + c] = vec![(uv(e, 0, c), 1.0)];
            }
            *slot = points.len();
            points.push(cm);
            point_where.push(PointWhere {
                element: e,
                point: None,
                time: e as f64 * h,
            });
        }
        let end_point = {
            let mut cm: ColMap = vec![Vec::new(); ncols];
            for s in 0..nx {
                cm[nx + s] = vec![(xv(ne - 1, kk, s), 1.0)];
            }
            for a in 0..nz {
                cm[2 * nx + a] = vec![(zv(ne - 1, kk - 1, a), 1.0)];
            }
            for c in 0..nu {
                cm[2 * nx + nz + c] = vec![(uv(ne - 1, kk - 1, c), 1.0)];
            }
            points.push(cm);
            point_where.push(PointWhere {
                element: ne - 1,
                point: Some(kk - 1),
                time: ne as f64 * h,
            });
            points.len() - 1
        };

        // Variable bounds and names.
        let mut xl = vec![f64::NEG_INFINITY; n];
        let mut xu = vec![f64::INFINITY; n];
        let mut var_names = vec![String::new(); n];
        // The model's `scale` of each NLP variable and row (1 where none).
        let mut var_scale = vec![1.0; n];
        let scale_of = |v: VarId| model.var(v).scale.unwrap_or(1.0);
        let name = |v: VarId| model.var(v).name.clone();
        for s in 0..nx {
            var_names[x0_at(s)] = format!("{}@0", name(states[s]));
            var_scale[x0_at(s)] = scale_of(states[s]);
        }
        for e in 0..ne {
            for k in 0..kk {
                for s in 0..nx {
                    let v = model.var(states[s]);
                    let j = xv(e, k + 1, s);
                    if v.soft.is_none() {
                        xl[j] = v.lo;
                        xu[j] = v.hi;
                    }
                    var_names[j] = format!("{}@{}", v.name, e as f64 + radau.tau[k]);
                    var_scale[j] = scale_of(states[s]);
                }
                for a in 0..nz {
                    let v = model.var(algebraics[a]);
                    let j = zv(e, k, a);
                    if v.soft.is_none() {
                        xl[j] = v.lo;
                        xu[j] = v.hi;
                    }
                    var_names[j] = format!("{}@{}", v.name, e as f64 + radau.tau[k]);
                    var_scale[j] = scale_of(algebraics[a]);
                }
            }
            for piece in 0..layout.ku {
                for c in 0..nu {
                    let v = model.var(controls[c]);
                    let j = uv(e, piece, c);
                    xl[j] = v.lo;
                    xu[j] = v.hi;
                    var_scale[j] = scale_of(controls[c]);
                    var_names[j] = if layout.ku == 1 {
                        format!("{}@{e}", v.name)
                    } else {
                        format!("{}@{}", v.name, e as f64 + radau.tau[piece])
                    };
                }
            }
        }
        // Initial guess (see `Guess`).
        let mut x_init = vec![0.0; n];
        let horizon_time = ne as f64 * h;
        let state_at = |s: usize, t: f64| {
            let target = spec.setpoint[states[s].index()];
            guessed_state(spec.guess, spec.x0[s], target, t / horizon_time)
        };
        for s in 0..nx {
            x_init[x0_at(s)] = spec.x0[s];
            for e in 0..ne {
                for j in 1..=kk {
                    x_init[xv(e, j, s)] = state_at(s, (e as f64 + radau.tau[j - 1]) * h);
                }
            }
        }
        let other = |v: VarId| match spec.guess {
            Guess::Constant => model.var(v).init.unwrap_or(0.0),
            Guess::Linear => spec.setpoint[v.index()],
        };
        for e in 0..ne {
            for k in 0..kk {
                for a in 0..nz {
                    x_init[zv(e, k, a)] = other(algebraics[a]);
                }
            }
            for piece in 0..layout.ku {
                for c in 0..nu {
                    x_init[uv(e, piece, c)] = other(controls[c]);
                }
            }
        }

        // Rows.
        let mut gl = Vec::new();
        let mut gu = Vec::new();
        let mut row_names = Vec::new();
        let mut row_scale = Vec::new();
        let mut linear: Vec<LinearRow> = Vec::new();
        let mut blocks: Vec<Block> = Vec::new();
        let mut linear_obj: Vec<(usize, f64)> = Vec::new();
        for s in 0..nx {
            linear.push((gl.len(), vec![(x0_at(s), 1.0)], 0.0));
            gl.push(spec.x0[s]);
            gu.push(spec.x0[s]);
            row_names.push(format!("initial {}", name(states[s])));
            row_scale.push(scale_of(states[s]));
            row_elem.push(None);
        }
        let constraints = set
            .kernels
            .iter()
            .position(|k| k.kind == KernelKind::Constraints);
        for e in 0..ne {
            for k in 0..kk {
                let p = colloc_point[e][k];
                blocks.push(Block {
                    point: p,
                    kernel: dae,
                    row0: Some(gl.len()),
                    weight: 0.0,
                });
                for (i, r) in kernel0.rows.iter().enumerate() {
                    gl.push(0.0);
                    gu.push(0.0);
                    row_names.push(format!("{r}@{}", e as f64 + radau.tau[k]));
                    row_scale.push(model.equations.get(i).and_then(|q| q.scale).unwrap_or(1.0));
                    row_elem.push(Some(e));
                }
                if let Some(ck) = constraints {
                    let row0 = gl.len();
                    blocks.push(Block {
                        point: p,
                        kernel: ck,
                        row0: Some(row0),
                        weight: 0.0,
                    });
                    for (i, c) in model.constraints.iter().enumerate() {
                        match c.soft {
                            None => {
                                gl.push(c.lo);
                                gu.push(c.hi);
                            }
                            // `soft 0`: held at steady state only.
                            Some(Some(0.0)) => {
                                gl.push(f64::NEG_INFINITY);
                                gu.push(f64::INFINITY);
                            }
                            Some(pen) => {
                                // g + eps_lo - eps_hi within [lo, hi], eps >= 0.
                                gl.push(c.lo);
                                gu.push(c.hi);
                                let rho = pen.unwrap_or(spec.penalty);
                                let mut terms = Vec::new();
                                if c.lo.is_finite() {
                                    terms.push((n, 1.0));
                                    linear_obj.push((n, rho));
                                    xl.push(0.0);
                                    xu.push(f64::INFINITY);
                                    x_init.push(0.0);
                                    var_names.push(format!("slack lo {}@{e}", c.name));
                                    var_scale.push(c.scale.unwrap_or(1.0));
                                    var_elem.push(Some(e));
                                    n += 1;
                                }
                                if c.hi.is_finite() {
                                    terms.push((n, -1.0));
                                    linear_obj.push((n, rho));
                                    xl.push(0.0);
                                    xu.push(f64::INFINITY);
                                    x_init.push(0.0);
                                    var_names.push(format!("slack hi {}@{e}", c.name));
                                    var_scale.push(c.scale.unwrap_or(1.0));
                                    var_elem.push(Some(e));
                                    n += 1;
                                }
                                linear.push((row0 + i, terms, 0.0));
                            }
                        }
                        row_names.push(format!("{}@{}", c.name, e as f64 + radau.tau[k]));
                        row_scale.push(c.scale.unwrap_or(1.0));
                        row_elem.push(Some(e));
                    }
                }
            }
        }
        // Soft bounds at element ends, the sampling instants t = 1..N-1, and
        // t = N where no terminal condition holds z_N (thesis 3.2c-d with
        // 3.2g, and 2.17 whose sums run to N; x_0 is fixed, so bounds there
        // would only add a constant): x + eps_lo >= lo, x - eps_hi <= hi, for
        // states and for algebraics (defined at the end point, which Radau
        // collocates). At element starts z_N would be free, and an optimum
        // may then run its last element out of the model's domain, which the
        // next warm start inherits (docs/performance.md, tuning decisions).
        // With an endpoint or a terminal region, that holds z_N instead, as
        // in 3.2.
        let bounded_ends = if !matches!(spec.terminal, TerminalCondition::Free) {
            ne - 1
        } else {
            ne
        };
        // Entry k: state k, or algebraic k - nx; its value at element e's end.
        let at_end = |e: usize, k: usize| {
            if k < nx {
                xv(e, kk, k)
            } else {
                zv(e, kk - 1, k - nx)
            }
        };
        let soft_at_end: Vec<(usize, VarId)> = states
            .iter()
            .chain(&algebraics)
            .copied()
            .enumerate()
            .filter(|(_, v)| matches!(model.var(*v).soft, Some(p) if p != Some(0.0)))
            .collect();
        for e in 0..bounded_ends {
            for &(k, sv) in &soft_at_end {
                let v = model.var(sv);
                let rho = v.soft.flatten().unwrap_or(spec.penalty);
                for (bound, sign, is_lo) in [(v.lo, 1.0, true), (v.hi, -1.0, false)] {
                    if !bound.is_finite() {
                        continue;
                    }
                    linear.push((gl.len(), vec![(at_end(e, k), 1.0), (n, sign)], 0.0));
                    if is_lo {
                        gl.push(bound);
                        gu.push(f64::INFINITY);
                    } else {
                        gl.push(f64::NEG_INFINITY);
                        gu.push(bound);
                    }
                    let side = if is_lo { "lower" } else { "upper" };
                    row_names.push(format!("soft {side} {}@{}", v.name, e + 1));
                    row_scale.push(v.scale.unwrap_or(1.0));
                    row_elem.push(Some(e));
                    linear_obj.push((n, rho));
                    xl.push(0.0);
                    xu.push(f64::INFINITY);
                    x_init.push(0.0);
                    var_names.push(format!("slack {side} {}@{}", v.name, e + 1));
                    var_scale.push(v.scale.unwrap_or(1.0));
                    var_elem.push(Some(e));
                    n += 1;
                }
            }
        }
        let mut endpoint_rows = Vec::new();
        if let TerminalCondition::Endpoint { soft } = spec.terminal {
            for (s, &sv) in states.iter().enumerate() {
                let target = spec.setpoint[sv.index()];
                endpoint_rows.push((gl.len(), s));
                let mut terms = vec![(xv(ne - 1, kk, s), 1.0)];
                if soft {
                    // z_N - eps_hi + eps_lo = x_ss, penalty rho (eps_hi + eps_lo).
                    for (sign, side) in [(-1.0, "hi"), (1.0, "lo")] {
                        terms.push((n, sign));
                        linear_obj.push((n, spec.penalty));
                        xl.push(0.0);
                        xu.push(f64::INFINITY);
                        x_init.push(0.0);
                        var_names.push(format!("slack endpoint {side} {}", name(sv)));
                        var_scale.push(scale_of(sv));
                        var_elem.push(None);
                        n += 1;
                    }
                }
                linear.push((gl.len(), terms, 0.0));
                gl.push(target);
                gu.push(target);
                row_names.push(format!("endpoint {}", name(sv)));
                row_scale.push(scale_of(sv));
                row_elem.push(None);
            }
        }
        // QIH terminal region (3.2g): |z_N - x_ss|^2 - eps_f <= c_f^2, eps_f >= 0
        // with the scenario's penalty; the quadratic part is evaluated in
        // `terminal_terms`, the slack is a linear term.
        let end_vars: Vec<usize> = (0..nx).map(|s| xv(ne - 1, kk, s)).collect();
        let mut terminal_row = None;
        if let Some(ts) = spec.region() {
            let row = gl.len();
            linear.push((row, vec![(n, -1.0)], 0.0));
            linear_obj.push((n, spec.penalty));
            xl.push(0.0);
            xu.push(f64::INFINITY);
            x_init.push(0.0);
            var_names.push("slack terminal region".into());
            var_scale.push(1.0);
            var_elem.push(None);
            n += 1;
            gl.push(f64::NEG_INFINITY);
            gu.push(ts.radius * ts.radius);
            row_names.push("terminal region".into());
            row_scale.push(1.0);
            row_elem.push(None);
            terminal_row = Some(row);
        }
        let m = gl.len();
        debug_assert_eq!((var_elem.len(), row_elem.len()), (n, m));
        debug_assert_eq!((var_scale.len(), row_scale.len()), (n, m));
        debug_assert_eq!(kernel0.rows.len(), model.equations.len());
        let shift_var = shift_map(&var_elem, ne);
        let shift_row = shift_map(&row_elem, ne);
        let mut elastic_rows = vec![false; m];
        for (row, terms, _) in &linear {
            if terms.iter().any(|&(j, _)| j >= first_slack) {
                elastic_rows[*row] = true;
            }
        }

        // Objective blocks.
        for &(w, k) in &spec.objective {
            let cost = &set.kernels[k];
            if scenario::is_terminal_cost(model, set, k) {
                blocks.push(Block {
                    point: end_point,
                    kernel: k,
                    row0: None,
                    weight: w,
                });
                continue;
            }
            match spec.sampling {
                CostSampling::ElementStart => {
                    if layout.ku > 1 {
                        return Err(TranscribeError(format!(
                            "{} is sampled at element starts, where only the first of an element's control values is in force: with `controls = points` use `stage_cost = quadrature`, so that every value is weighed",
                            cost.name
                        )));
                    }
                    let uses_z = cost
                        .jac
                        .entries
                        .iter()
                        .any(|&(_, c)| (2 * nx..2 * nx + nz).contains(&(c as usize)));
                    if uses_z {
                        return Err(TranscribeError(format!(
                            "{} uses algebraic variables, which are not defined at element starts: use `stage_cost = quadrature`",
                            cost.name
                        )));
                    }
                    // The thesis's discrete sum over i = 0..N-1 (no factor h).
                    for &p in &start_point {
                        blocks.push(Block {
                            point: p,
                            kernel: k,
                            row0: None,
                            weight: w,
                        });
                    }
                }
                CostSampling::Quadrature => {
                    for e in 0..ne {
                        for kq in 0..kk {
                            blocks.push(Block {
                                point: colloc_point[e][kq],
                                kernel: k,
                                row0: None,
                                weight: w * h * radau.b[kq],
                            });
                        }
                    }
                }
            }
        }

        // Plans: scatter the kernels' sparse derivatives into the NLP's.
        let mut jac_index: HashMap<(usize, usize), usize> = HashMap::new();
        let mut jac_struct = Vec::new();
        let mut jac_plan = Vec::new();
        let mut grad_plan = Vec::new();
        let mut hess_index: HashMap<(usize, usize), usize> = HashMap::new();
        let mut hess_struct = Vec::new();
        let mut hess_plan = Vec::new();
        let entry = |index: &mut HashMap<(usize, usize), usize>,
                     st: &mut Vec<(usize, usize)>,
                     key: (usize, usize)|
         -> usize {
            *index.entry(key).or_insert_with(|| {
                st.push(key);
                st.len() - 1
            })
        };
        for (b, blk) in blocks.iter().enumerate() {
            let kernel = &set.kernels[blk.kernel];
            let cm = &points[blk.point];
            for (p, &(i, c)) in kernel.jac.entries.iter().enumerate() {
                for &(v, a) in &cm[c as usize] {
                    match blk.row0 {
                        Some(r0) => {
                            let idx = entry(&mut jac_index, &mut jac_struct, (r0 + i as usize, v));
                            jac_plan.push((b, p, idx, a));
                        }
                        None => grad_plan.push((b, p, v, a)),
                    }
                }
            }
            for (p, &(r, c)) in kernel.hess.entries.iter().enumerate() {
                let (lr, lc) = (&cm[r as usize], &cm[c as usize]);
                for (i, &(v1, a1)) in lr.iter().enumerate() {
                    for (j, &(v2, a2)) in lc.iter().enumerate() {
                        // G = T' H T over NLP variables, stored as its lower triangle:
                        // a diagonal kernel entry gives each unordered pair once, an
                        // off-diagonal one gives both orders (twice on G's diagonal).
                        let _ = (i, j);
                        let coef = if r == c {
                            if v1 < v2 {
                                continue;
                            }
                            a1 * a2
                        } else if v1 == v2 {
                            2.0 * a1 * a2
                        } else {
                            a1 * a2
                        };
                        let key = if v1 >= v2 { (v1, v2) } else { (v2, v1) };
                        let idx = entry(&mut hess_index, &mut hess_struct, key);
                        hess_plan.push((b, p, idx, coef));
                    }
                }
            }
        }
        // Terminal terms: Jacobian entries of the region row, Hessian entries of
        // the cost's P and of the region's 2 I.
        let mut terminal_jac = Vec::new();
        let mut terminal_hess = Vec::new();
        if spec.region().is_some() {
            for i in 0..nx {
                if let Some(row) = terminal_row {
                    terminal_jac.push(entry(&mut jac_index, &mut jac_struct, (row, end_vars[i])));
                }
                for j in 0..=i {
                    let idx = entry(
                        &mut hess_index,
                        &mut hess_struct,
                        (end_vars[i], end_vars[j]),
                    );
                    terminal_hess.push((idx, i, j));
                }
            }
        }
        let mut jac_const = Vec::new();
        for (row, terms, _) in &linear {
            for &(v, a) in terms {
                let idx = entry(&mut jac_index, &mut jac_struct, (*row, v));
                jac_const.push((idx, a));
            }
        }
        // Group plans by block for locality.
        jac_plan.sort_by_key(|t| t.0);
        hess_plan.sort_by_key(|t| t.0);
        grad_plan.sort_by_key(|t| t.0);
        let inputs = set.layout.default_inputs(model);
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
            points,
            point_where,
            blocks,
            xl,
            xu,
            gl,
            gu,
            x_init,
            linear,
            linear_obj,
            jac_struct,
            jac_plan,
            jac_const,
            hess_struct,
            hess_plan,
            grad_plan,
            inputs,
            buf: Vec::new(),
            scratch: Vec::new(),
            var_names,
            scaling: (var_scale.iter().chain(&row_scale).any(|&f| f != 1.0))
                .then(|| (var_scale.clone(), row_scale.clone())),
            row_names,
            endpoint_rows,
            first_slack,
            elastic_rows,
            shift_var,
            shift_row,
            end_vars,
            terminal_row,
            terminal_jac,
            terminal_hess,
        })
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

    /// A new setpoint (every model variable): the tracking costs' `ss()` values
    /// and the endpoint constraint follow it.
    pub fn set_setpoint(&mut self, setpoint: Vec<f64>) {
        for &(row, s) in &self.endpoint_rows {
            let target = setpoint[self.states[s].index()];
            self.gl[row] = target;
            self.gu[row] = target;
        }
        self.spec.setpoint = setpoint;
    }

    /// New QIH terminal conditions (recomputed at a new setpoint, 4.28).
    pub fn set_terminal(&mut self, terminal: TerminalSpec) {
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

    /// The terminal cost d'Pd (0 without QIH terms).
    fn terminal_cost(&self, x: &[f64]) -> f64 {
        let Some(ts) = self.spec.region() else {
            return 0.0;
        };
        let d = self.terminal_deviation(x);
        let nx = d.len();
        (0..nx)
            .map(|i| d[i] * (0..nx).map(|j| ts.p[i * nx + j] * d[j]).sum::<f64>())
            .sum()
    }

    /// New values of the fixed inputs (disturbances the controller knows).
    pub fn set_fixed(&mut self, fixed: Vec<f64>) {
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

    /// A previous solution shifted by one element (the receding-horizon warm
    /// start): element e takes element e + 1's values (its states, algebraics,
    /// controls and the slacks of its soft constraints), the last element
    /// repeats, and `x_0` takes the new initial state.
    pub fn shifted(&self, prev: &[f64], x0: &[f64]) -> Vec<f64> {
        let mut out = self.shifted_vars(prev);
        out[..x0.len()].copy_from_slice(x0);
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

    /// Fill the kernel inputs for a point from NLP variables.
    fn load(&mut self, point: usize, x: &[f64]) {
        let cm = &self.points[point];
        let cols = &self.set.kernels[0].columns;
        for (c, terms) in cm.iter().enumerate() {
            let v: f64 = terms.iter().map(|&(j, a)| a * x[j]).sum();
            self.inputs[cols[c] as usize] = v;
        }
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
        f += self.terminal_cost(x);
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
        if let Some(ts) = self.spec.region() {
            let d = self.terminal_deviation(x);
            let nx = d.len();
            for i in 0..nx {
                let pd: f64 = (0..nx).map(|j| ts.p[i * nx + j] * d[j]).sum();
                g[self.end_vars[i]] += 2.0 * pd;
            }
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
                self.run_block(b, Part::Values, x, &[]);
                for (i, v) in self.buf.iter().enumerate() {
                    c[r0 + i] += v;
                }
            }
        }
        for (row, terms, k) in &self.linear {
            c[*row] += terms.iter().map(|&(v, a)| a * x[v]).sum::<f64>() + k;
        }
        if let Some(row) = self.terminal_row {
            c[row] += self
                .terminal_deviation(x)
                .iter()
                .map(|d| d * d)
                .sum::<f64>();
        }
    }

    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        self.jac_struct.clone()
    }

    fn jacobian(&mut self, x: &[f64], values: &mut [f64]) {
        self.fixed_inputs();
        values.iter_mut().for_each(|v| *v = 0.0);
        let plan = std::mem::take(&mut self.jac_plan);
        let mut current = usize::MAX;
        for &(b, p, idx, a) in &plan {
            if b != current {
                self.run_block(b, Part::Jac, x, &[]);
                current = b;
            }
            values[idx] += a * self.buf[p];
        }
        self.jac_plan = plan;
        for &(idx, a) in &self.jac_const {
            values[idx] += a;
        }
        if self.terminal_row.is_some() {
            let d = self.terminal_deviation(x);
            for (s, &idx) in self.terminal_jac.iter().enumerate() {
                values[idx] += 2.0 * d[s];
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
        let mut current = usize::MAX;
        let mut lam: Vec<f64> = Vec::new();
        for &(b, p, idx, a) in &plan {
            if b != current {
                let blk = &self.blocks[b];
                let rows = self.set.kernels[blk.kernel].rows.len();
                lam.clear();
                match blk.row0 {
                    Some(r0) => lam.extend_from_slice(&lambda[r0..r0 + rows]),
                    None => lam.push(sigma * blk.weight),
                }
                self.run_block(b, Part::Hess, x, &lam);
                current = b;
            }
            values[idx] += a * self.buf[p];
        }
        self.hess_plan = plan;
        if let Some(ts) = self.spec.region() {
            let nx = self.states.len();
            let lam = self.terminal_row.map_or(0.0, |r| lambda[r]);
            for &(idx, i, j) in &self.terminal_hess {
                values[idx] += 2.0 * sigma * ts.p[i * nx + j];
                if i == j {
                    values[idx] += 2.0 * lam;
                }
            }
        }
    }

    fn variable_name(&self, j: usize) -> String {
        self.var_names[j].clone()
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
