//! Building the collocated NLP, step by step: the kernel points (where each
//! kernel is evaluated and how its columns map to NLP variables), the
//! variables with their bounds, names and first guess, the rows (initial
//! state, collocation equations and path constraints, soft bounds, endpoint,
//! terminal region) with their elastic slacks, the objective's blocks, and
//! the scatter plans from kernel derivatives to the NLP's.
//!
//! Invariant: variables and rows are created in one fixed order (the
//! element variables first, slacks in the order of their rows), which
//! [`super::CollocatedNlp`]'s shift maps and warm starts rely on.

// Layouts are indexed by (element, point, state) as the method is written.
#![allow(clippy::needless_range_loop)]

use super::radau::Radau;
use super::{
    guessed_state, scenario, Block, ColMap, Layout, LinearRow, OcpSpec, PointWhere,
    TerminalCondition, TranscribeError,
};
use crate::expr::kernel::{Kernel, KernelKind, KernelSet};
use crate::model::{ControlHold, CostSampling, Guess, Model, RowSlack, RowsAt, VarId, VarKind};
use std::collections::HashMap;

/// What every step reads: the model, its kernels, the spec and the layout.
pub(super) struct Context<'a> {
    pub model: &'a Model,
    pub set: &'a KernelSet,
    pub spec: &'a OcpSpec,
    pub dae: usize,
    pub states: Vec<VarId>,
    pub algebraics: Vec<VarId>,
    pub controls: Vec<VarId>,
    pub layout: Layout,
    pub radau: Radau,
    /// Whether a cost or constraint moves a control (`delta()`): the NLP
    /// then has variables for the previous controls, fixed by rows.
    pub moves: bool,
}

impl<'a> Context<'a> {
    pub fn new(
        model: &'a Model,
        set: &'a KernelSet,
        spec: &'a OcpSpec,
    ) -> Result<Context<'a>, TranscribeError> {
        let dae = set
            .kernels
            .iter()
            .position(|k| k.kind == KernelKind::Dae)
            .ok_or_else(|| TranscribeError("the model has no DAE equations to collocate".into()))?;
        let states: Vec<VarId> = model.vars_of(VarKind::State).map(|(v, _)| v).collect();
        let algebraics: Vec<VarId> = model.vars_of(VarKind::Algebraic).map(|(v, _)| v).collect();
        let controls: Vec<VarId> = model.vars_of(VarKind::Control).map(|(v, _)| v).collect();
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
        let layout = Layout {
            nx: states.len(),
            nz: algebraics.len(),
            nu: controls.len(),
            kk,
            ku: match spec.controls {
                ControlHold::Element => 1,
                ControlHold::Points => kk,
            },
        };
        Ok(Context {
            model,
            set,
            spec,
            dae,
            states,
            algebraics,
            controls,
            layout,
            radau: Radau::new(kk),
            moves: model.uses_moves(),
        })
    }

    pub(crate) fn dae_kernel(&self) -> &'a Kernel {
        &self.set.kernels[self.dae]
    }

    fn elements(&self) -> usize {
        self.spec.horizon
    }

    /// The NLP variable of control c applied at the last sampling instant
    /// (after the element variables; only with `moves`).
    pub fn applied_control(&self, c: usize) -> usize {
        self.layout.base(self.elements()) + c
    }

    /// Where `previous(u_c)` at control piece k of element e comes from:
    /// the piece before it in time, across the element boundary, and at
    /// the horizon's first piece the applied control. Empty without
    /// `moves` (no kernel reads it then).
    fn previous_control(&self, e: usize, k: usize, c: usize) -> Vec<(usize, f64)> {
        if !self.moves {
            return Vec::new();
        }
        let l = self.layout;
        let piece = if l.ku == 1 { 0 } else { k };
        let j = match (e, piece) {
            (0, 0) => self.applied_control(c),
            (_, 0) => l.uv(e - 1, l.kk - 1, c),
            _ => l.uv(e, piece - 1, c),
        };
        vec![(j, 1.0)]
    }

    /// Time of collocation point k of element e, in elements.
    fn point_time(&self, e: usize, k: usize) -> f64 {
        e as f64 + self.radau.tau[k]
    }
}

/// Where kernels are evaluated: collocation points, element starts and the
/// horizon's end, each with its column map.
pub(super) struct KernelPoints {
    pub points: Vec<ColMap>,
    pub point_where: Vec<PointWhere>,
    /// Point index of (element, collocation point).
    pub colloc: Vec<Vec<usize>>,
    /// Point index of each element's start.
    pub starts: Vec<usize>,
    /// Point index of the horizon's end (terminal costs).
    pub end: usize,
}

/// Column maps: the kernel columns are [der(states), states, algebraics,
/// controls, previous controls].
pub(super) fn kernel_points(cx: &Context) -> KernelPoints {
    let l = cx.layout;
    let (nx, nz, nu, kk) = (l.nx, l.nz, l.nu, l.kk);
    let ne = cx.elements();
    let h = cx.spec.step;
    let radau = &cx.radau;
    let ncols = cx.dae_kernel().columns.len();
    debug_assert_eq!(ncols, 2 * nx + nz + 2 * nu);
    let prev = 2 * nx + nz + nu;
    let mut points: Vec<ColMap> = Vec::new();
    let mut point_where: Vec<PointWhere> = Vec::new();
    let mut colloc = vec![vec![0usize; kk]; ne];
    for (e, row) in colloc.iter_mut().enumerate() {
        for (k, slot) in row.iter_mut().enumerate() {
            let mut cm: ColMap = vec![Vec::new(); ncols];
            for s in 0..nx {
                cm[s] = (0..=kk)
                    .map(|j| (l.xv(e, j, s), radau.d[k][j] / h))
                    .collect();
                cm[nx + s] = vec![(l.xv(e, k + 1, s), 1.0)];
            }
            for a in 0..nz {
                cm[2 * nx + a] = vec![(l.zv(e, k, a), 1.0)];
            }
            for c in 0..nu {
                cm[2 * nx + nz + c] = vec![(l.uv(e, k, c), 1.0)];
                cm[prev + c] = cx.previous_control(e, k, c);
            }
            *slot = points.len();
            points.push(cm);
            point_where.push(PointWhere {
                element: e,
                point: Some(k),
                time: cx.point_time(e, k) * h,
            });
        }
    }
    let mut starts = vec![0usize; ne];
    for (e, slot) in starts.iter_mut().enumerate() {
        let mut cm: ColMap = vec![Vec::new(); ncols];
        for s in 0..nx {
            cm[nx + s] = vec![(l.xv(e, 0, s), 1.0)];
        }
        // The element's first control value is in force at its start.
        for c in 0..nu {
            cm[2 * nx + nz + c] = vec![(l.uv(e, 0, c), 1.0)];
            cm[prev + c] = cx.previous_control(e, 0, c);
        }
        *slot = points.len();
        points.push(cm);
        point_where.push(PointWhere {
            element: e,
            point: None,
            time: e as f64 * h,
        });
    }
    let mut cm: ColMap = vec![Vec::new(); ncols];
    for s in 0..nx {
        cm[nx + s] = vec![(l.xv(ne - 1, kk, s), 1.0)];
    }
    for a in 0..nz {
        cm[2 * nx + a] = vec![(l.zv(ne - 1, kk - 1, a), 1.0)];
    }
    // No move at the horizon's end (terminal costs have no `delta()`).
    for c in 0..nu {
        cm[2 * nx + nz + c] = vec![(l.uv(ne - 1, kk - 1, c), 1.0)];
        cm[prev + c] = cm[2 * nx + nz + c].clone();
    }
    points.push(cm);
    point_where.push(PointWhere {
        element: ne - 1,
        point: Some(kk - 1),
        time: ne as f64 * h,
    });
    let end = points.len() - 1;
    KernelPoints {
        points,
        point_where,
        colloc,
        starts,
        end,
    }
}

/// The NLP's variables: bounds, names, the model's `scale`, the element
/// each belongs to (None: x_0 and horizon-wide slacks), first guess, and the
/// penalties of elastic slacks.
#[derive(Default)]
pub(super) struct Vars {
    pub xl: Vec<f64>,
    pub xu: Vec<f64>,
    pub names: Vec<String>,
    pub scale: Vec<f64>,
    pub elem: Vec<Option<usize>>,
    pub init: Vec<f64>,
    /// Linear objective terms (slack penalties).
    pub penalties: Vec<(usize, f64)>,
    /// The slacks of the endpoint or terminal region (ξ^ss, ξ^N), apart
    /// from those of soft bounds and constraints (ξ^x), for the records.
    pub terminal_slacks: Vec<usize>,
}

impl Vars {
    pub fn len(&self) -> usize {
        self.xl.len()
    }

    /// A new elastic slack >= 0, starting at 0, penalized by `rho`.
    fn slack(&mut self, name: String, scale: f64, elem: Option<usize>, rho: f64) -> usize {
        let j = self.len();
        self.penalties.push((j, rho));
        self.xl.push(0.0);
        self.xu.push(f64::INFINITY);
        self.init.push(0.0);
        self.names.push(name);
        self.scale.push(scale);
        self.elem.push(elem);
        j
    }
}

/// The element variables (states, algebraics, controls) with their bounds
/// (hard ones; soft bounds become rows), names and first guess.
pub(super) fn element_vars(cx: &Context) -> Vars {
    let l = cx.layout;
    let (nx, nz, nu, kk) = (l.nx, l.nz, l.nu, l.kk);
    let ne = cx.elements();
    let n = l.base(ne);
    let model = cx.model;
    let mut v = Vars {
        xl: vec![f64::NEG_INFINITY; n],
        xu: vec![f64::INFINITY; n],
        names: vec![String::new(); n],
        scale: vec![1.0; n],
        elem: (0..n).map(|j| l.element_of(j)).collect(),
        init: vec![0.0; n],
        penalties: Vec::new(),
        terminal_slacks: Vec::new(),
    };
    let scale_of = |v: VarId| model.var(v).scale.unwrap_or(1.0);
    for s in 0..nx {
        v.names[s] = format!("{}@0", model.var(cx.states[s]).name);
        v.scale[s] = scale_of(cx.states[s]);
    }
    for e in 0..ne {
        for k in 0..kk {
            let t = cx.point_time(e, k);
            for (id, j) in (0..nx)
                .map(|s| (cx.states[s], l.xv(e, k + 1, s)))
                .chain((0..nz).map(|a| (cx.algebraics[a], l.zv(e, k, a))))
            {
                let var = model.var(id);
                if var.soft.is_none() {
                    v.xl[j] = var.lo;
                    v.xu[j] = var.hi;
                }
                v.names[j] = format!("{}@{t}", var.name);
                v.scale[j] = scale_of(id);
            }
        }
        for piece in 0..l.ku {
            for c in 0..nu {
                let var = model.var(cx.controls[c]);
                let j = l.uv(e, piece, c);
                v.xl[j] = var.lo;
                v.xu[j] = var.hi;
                v.scale[j] = scale_of(cx.controls[c]);
                v.names[j] = if l.ku == 1 {
                    format!("{}@{e}", var.name)
                } else {
                    format!("{}@{}", var.name, cx.point_time(e, piece))
                };
            }
        }
    }
    first_guess(cx, &mut v.init);
    if cx.moves {
        for c in 0..nu {
            let var = model.var(cx.controls[c]);
            v.xl.push(f64::NEG_INFINITY);
            v.xu.push(f64::INFINITY);
            v.names.push(format!("applied {}", var.name));
            v.scale.push(scale_of(cx.controls[c]));
            v.elem.push(None);
            v.init.push(cx.spec.previous[c]);
        }
    }
    v
}

/// The first guess (see `Guess`): states from x_0 towards the setpoint,
/// algebraics and controls at their `init` or setpoint values.
fn first_guess(cx: &Context, init: &mut [f64]) {
    let l = cx.layout;
    let (nx, nz, nu, kk) = (l.nx, l.nz, l.nu, l.kk);
    let (spec, ne, h) = (cx.spec, cx.elements(), cx.spec.step);
    let horizon_time = ne as f64 * h;
    let state_at = |s: usize, t: f64| {
        let target = spec.setpoint[cx.states[s].index()];
        guessed_state(spec.guess, spec.x0[s], target, t / horizon_time)
    };
    for s in 0..nx {
        init[s] = spec.x0[s];
        for e in 0..ne {
            for j in 1..=kk {
                init[l.xv(e, j, s)] = state_at(s, cx.point_time(e, j - 1) * h);
            }
        }
    }
    let other = |v: VarId| match spec.guess {
        Guess::Constant => cx.model.var(v).init.unwrap_or(0.0),
        Guess::Linear => spec.setpoint[v.index()],
    };
    for e in 0..ne {
        for k in 0..kk {
            for a in 0..nz {
                init[l.zv(e, k, a)] = other(cx.algebraics[a]);
            }
        }
        for piece in 0..l.ku {
            for c in 0..nu {
                init[l.uv(e, piece, c)] = other(cx.controls[c]);
            }
        }
    }
}

/// The NLP's rows: bounds, names, the model's `scale`, the element each
/// belongs to, and the linear ones' terms.
#[derive(Default)]
pub(super) struct Rows {
    pub gl: Vec<f64>,
    pub gu: Vec<f64>,
    pub names: Vec<String>,
    pub scale: Vec<f64>,
    pub elem: Vec<Option<usize>>,
    /// Linear rows: nlp row -> [(var, coefficient)] and a constant.
    pub linear: Vec<LinearRow>,
}

impl Rows {
    pub fn len(&self) -> usize {
        self.gl.len()
    }

    fn push(&mut self, lo: f64, hi: f64, name: String, scale: f64, elem: Option<usize>) -> usize {
        let i = self.len();
        self.gl.push(lo);
        self.gu.push(hi);
        self.names.push(name);
        self.scale.push(scale);
        self.elem.push(elem);
        i
    }
}

/// `x_0 = p`: the initial state, a parameter of the NLP.
pub(super) fn initial_rows(cx: &Context, rows: &mut Rows) {
    for s in 0..cx.layout.nx {
        let var = cx.model.var(cx.states[s]);
        let x0 = cx.spec.x0[s];
        let i = rows.push(
            x0,
            x0,
            format!("initial {}", var.name),
            var.scale.unwrap_or(1.0),
            None,
        );
        rows.linear.push((i, vec![(s, 1.0)], 0.0));
    }
}

/// `u_applied = u_prev`: the control in force before the horizon, a
/// parameter of the NLP as x_0 is (only where `delta()` is used). After
/// every other row, so that rows keep their indices with and without.
pub(super) fn applied_control_rows(cx: &Context, rows: &mut Rows) -> Option<usize> {
    if !cx.moves {
        return None;
    }
    let first = rows.len();
    for c in 0..cx.layout.nu {
        let var = cx.model.var(cx.controls[c]);
        let u = cx.spec.previous[c];
        let i = rows.push(
            u,
            u,
            format!("applied {}", var.name),
            var.scale.unwrap_or(1.0),
            None,
        );
        rows.linear
            .push((i, vec![(cx.applied_control(c), 1.0)], 0.0));
    }
    Some(first)
}

/// At every collocation point: the DAE residual, then the path constraints
/// (soft ones with their elastic slacks: g + eps_lo - eps_hi within
/// [lo, hi]); their kernel blocks go to `blocks`.
pub(super) fn collocation_rows(
    cx: &Context,
    pts: &KernelPoints,
    vars: &mut Vars,
    rows: &mut Rows,
    blocks: &mut Vec<Block>,
) {
    let model = cx.model;
    let constraints = cx
        .set
        .kernels
        .iter()
        .position(|k| k.kind == KernelKind::Constraints);
    for e in 0..cx.elements() {
        for k in 0..cx.layout.kk {
            let p = pts.colloc[e][k];
            let t = cx.point_time(e, k);
            blocks.push(Block {
                point: p,
                kernel: cx.dae,
                row0: Some(rows.len()),
                weight: 1.0,
            });
            for (i, r) in cx.dae_kernel().rows.iter().enumerate() {
                let scale = model.equations.get(i).and_then(|q| q.scale).unwrap_or(1.0);
                rows.push(0.0, 0.0, format!("{r}@{t}"), scale, Some(e));
            }
            let Some(ck) = constraints else {
                continue;
            };
            // `constraints_at = ends`: the element's last point only.
            if cx.spec.constraints_at == RowsAt::Ends && k + 1 < cx.layout.kk {
                continue;
            }
            let row0 = rows.len();
            blocks.push(Block {
                point: p,
                kernel: ck,
                row0: Some(row0),
                weight: 1.0,
            });
            for (i, c) in model.constraints.iter().enumerate() {
                let scale = c.scale.unwrap_or(1.0);
                let (lo, hi) = match c.soft {
                    // `soft 0`: held at steady state only.
                    Some(Some(0.0)) => (f64::NEG_INFINITY, f64::INFINITY),
                    _ => (c.lo, c.hi),
                };
                if let Some(pen) = c.soft.filter(|p| *p != Some(0.0)) {
                    let rho = pen.unwrap_or(cx.spec.penalty);
                    let mut terms = Vec::new();
                    if c.lo.is_finite() {
                        let j = vars.slack(format!("slack lo {}@{e}", c.name), scale, Some(e), rho);
                        terms.push((j, 1.0));
                    }
                    if c.hi.is_finite() {
                        let j = vars.slack(format!("slack hi {}@{e}", c.name), scale, Some(e), rho);
                        terms.push((j, -1.0));
                    }
                    rows.linear.push((row0 + i, terms, 0.0));
                }
                rows.push(lo, hi, format!("{}@{t}", c.name), scale, Some(e));
            }
        }
    }
}

/// Soft bounds at element ends, the sampling instants t = 1..N-1, and
/// t = N where no terminal condition holds z_N (thesis 3.2c-d with 3.2g,
/// and 2.17 whose sums run to N; x_0 is fixed, so bounds there would only
/// add a constant): x + eps_lo >= lo, x - eps_hi <= hi, for states and for
/// algebraics (defined at the end point, which Radau collocates). At
/// element starts z_N would be free, and an optimum may then run its last
/// element out of the model's domain, which the next warm start inherits
/// (docs/performance.md, tuning decisions). With an endpoint or a terminal
/// region, that holds z_N instead, as in 3.2. `soft_at = points`: at every
/// collocation point (the last one being the element's end).
pub(super) fn soft_bound_rows(cx: &Context, vars: &mut Vars, rows: &mut Rows) {
    let l = cx.layout;
    let ne = cx.elements();
    let held_by_terminal = !matches!(cx.spec.terminal, TerminalCondition::Free);
    let first_point = match cx.spec.soft_at {
        RowsAt::Ends => l.kk - 1,
        RowsAt::Points => 0,
    };
    // Collocation points (e, j) with soft bounds: the horizon's end only
    // where no terminal condition holds it.
    let points: Vec<(usize, usize)> = (0..ne)
        .flat_map(|e| (first_point..l.kk).map(move |j| (e, j)))
        .filter(|&(e, j)| !(held_by_terminal && e + 1 == ne && j + 1 == l.kk))
        .collect();
    // Entry k: state k, or algebraic k - nx; its value at point j of element e.
    let at_point = |e: usize, j: usize, k: usize| {
        if k < l.nx {
            l.xv(e, j + 1, k)
        } else {
            l.zv(e, j, k - l.nx)
        }
    };
    let soft_at_end: Vec<(usize, VarId)> = cx
        .states
        .iter()
        .chain(&cx.algebraics)
        .copied()
        .enumerate()
        .filter(|(_, v)| matches!(cx.model.var(*v).soft, Some(p) if p != Some(0.0)))
        .collect();
    for &(e, j) in &points {
        // Named by the time in elements: e + 1 at the element's end.
        let at = cx.point_time(e, j);
        for &(k, sv) in &soft_at_end {
            let v = cx.model.var(sv);
            let rho = v.soft.flatten().unwrap_or(cx.spec.penalty);
            let scale = v.scale.unwrap_or(1.0);
            for (bound, sign, is_lo) in [(v.lo, 1.0, true), (v.hi, -1.0, false)] {
                if !bound.is_finite() {
                    continue;
                }
                let side = if is_lo { "lower" } else { "upper" };
                let (lo, hi) = if is_lo {
                    (bound, f64::INFINITY)
                } else {
                    (f64::NEG_INFINITY, bound)
                };
                let name = format!("soft {side} {}@{at}", v.name);
                let i = rows.push(lo, hi, name, scale, Some(e));
                let slack = format!("slack {side} {}@{at}", v.name);
                let s = vars.slack(slack, scale, Some(e), rho);
                rows.linear
                    .push((i, vec![(at_point(e, j, k), 1.0), (s, sign)], 0.0));
            }
        }
    }
}

/// The endpoint z_N = x_ss (2.21), softened as z_N - eps_hi + eps_lo = x_ss
/// with penalty rho (eps_hi + eps_lo) when asked: its rows as (row, state),
/// whose bounds follow the setpoint.
pub(super) fn endpoint_rows(cx: &Context, vars: &mut Vars, rows: &mut Rows) -> Vec<(usize, usize)> {
    let TerminalCondition::Endpoint { soft } = cx.spec.terminal else {
        return Vec::new();
    };
    let l = cx.layout;
    let mut out = Vec::new();
    for (s, &sv) in cx.states.iter().enumerate() {
        let var = cx.model.var(sv);
        let scale = var.scale.unwrap_or(1.0);
        let target = cx.spec.setpoint[sv.index()];
        let mut terms = vec![(l.xv(cx.elements() - 1, l.kk, s), 1.0)];
        if soft {
            for (sign, side) in [(-1.0, "hi"), (1.0, "lo")] {
                let name = format!("slack endpoint {side} {}", var.name);
                let j = vars.slack(name, scale, None, cx.spec.penalty);
                vars.terminal_slacks.push(j);
                terms.push((j, sign));
            }
        }
        let i = rows.push(
            target,
            target,
            format!("endpoint {}", var.name),
            scale,
            None,
        );
        rows.linear.push((i, terms, 0.0));
        out.push((i, s));
    }
    out
}

/// The QIH terminal region (3.2g): |z_N - x_ss|^2 - eps_f <= c_f^2, eps_f >=
/// 0 with the scenario's penalty; the quadratic part is evaluated with the
/// terminal terms, the slack is a linear term. Returns its row.
pub(super) fn terminal_region_row(cx: &Context, vars: &mut Vars, rows: &mut Rows) -> Option<usize> {
    let ts = cx.spec.region()?;
    let row = rows.len();
    let j = vars.slack("slack terminal region".into(), 1.0, None, cx.spec.penalty);
    vars.terminal_slacks.push(j);
    rows.linear.push((row, vec![(j, -1.0)], 0.0));
    rows.push(
        f64::NEG_INFINITY,
        ts.radius * ts.radius,
        "terminal region".into(),
        1.0,
        None,
    );
    Some(row)
}

/// eNMPC-sc's stabilizing row (5.6g): Σ_{i=0}^{N-1} L_tr(z_i, v_i) - ξ^S,
/// at most Δ_k, the sum over element starts as V_k (5.5) is written; the
/// slack penalized by the scenario's penalty, or none for a hard row. Its
/// upper bound starts infinite (the row left out, as at k = 0). Returns
/// (row, slack).
pub(super) fn stabilizing_row(
    cx: &Context,
    pts: &KernelPoints,
    vars: &mut Vars,
    rows: &mut Rows,
    blocks: &mut Vec<Block>,
) -> Option<(usize, Option<usize>)> {
    let st = cx.spec.stabilizing?;
    let row = rows.push(
        f64::NEG_INFINITY,
        f64::INFINITY,
        "stabilizing constraint".into(),
        1.0,
        None,
    );
    let slack = (st.slack == RowSlack::Soft).then(|| {
        let slack = vars.slack("slack stabilizing".into(), 1.0, None, cx.spec.penalty);
        rows.linear.push((row, vec![(slack, -1.0)], 0.0));
        slack
    });
    blocks.extend(pts.starts.iter().map(|&point| Block {
        point,
        kernel: st.kernel.index(),
        row0: Some(row),
        weight: 1.0,
    }));
    Some((row, slack))
}

/// The objective's kernel blocks: terminal costs at the horizon's end, stage
/// costs at element starts (the thesis's sum over i = 0..N-1, no factor h)
/// or by Radau quadrature.
pub(super) fn objective_blocks(
    cx: &Context,
    pts: &KernelPoints,
    blocks: &mut Vec<Block>,
) -> Result<(), TranscribeError> {
    let l = cx.layout;
    for &(w, k) in &cx.spec.objective {
        let cost = cx.set.get(k);
        let block = |point, weight| Block {
            point,
            kernel: k.index(),
            row0: None,
            weight,
        };
        if scenario::is_terminal_cost(cx.model, cx.set, k) {
            blocks.push(block(pts.end, w));
            continue;
        }
        match cx.spec.sampling {
            CostSampling::ElementStart => {
                if l.ku > 1 {
                    return Err(TranscribeError(format!(
                        "{} is sampled at element starts, where only the first of an element's control values is in force: with `controls = points` use `stage_cost = quadrature`, so that every value is weighed",
                        cost.name
                    )));
                }
                let uses_z = cost
                    .jac
                    .entries
                    .iter()
                    .any(|&(_, c)| (2 * l.nx..2 * l.nx + l.nz).contains(&(c as usize)));
                if uses_z {
                    return Err(TranscribeError(format!(
                        "{} uses algebraic variables, which are not defined at element starts: use `stage_cost = quadrature`",
                        cost.name
                    )));
                }
                blocks.extend(pts.starts.iter().map(|&p| block(p, w)));
            }
            CostSampling::Quadrature => {
                for e in 0..cx.elements() {
                    for kq in 0..l.kk {
                        let weight = w * cx.spec.step * cx.radau.b[kq];
                        blocks.push(block(pts.colloc[e][kq], weight));
                    }
                }
            }
        }
    }
    Ok(())
}

/// How kernel derivatives scatter into the NLP's sparse ones: entries
/// `(block, kernel entry, nlp entry, coefficient)`, the NLP's patterns, and
/// the constant entries of linear rows.
pub(super) struct Plans {
    pub jac_struct: Vec<(usize, usize)>,
    pub jac_plan: Vec<(usize, usize, usize, f64)>,
    pub jac_const: Vec<(usize, f64)>,
    pub grad_plan: Vec<(usize, usize, usize, f64)>,
    pub hess_struct: Vec<(usize, usize)>,
    pub hess_plan: Vec<(usize, usize, usize, f64)>,
    /// Jacobian entries of the terminal region's row, per state.
    pub terminal_jac: Vec<usize>,
    /// Jacobian entries of ψ(z_N) in the stabilizing row, per state.
    pub stabilizing_jac: Vec<usize>,
    /// Hessian entries (index, i, j) of the terminal cost and region.
    pub terminal_hess: Vec<(usize, usize, usize)>,
}

/// A pattern that hands out one index per distinct (row, column).
#[derive(Default)]
struct PatternBuilder {
    index: HashMap<(usize, usize), usize>,
    entries: Vec<(usize, usize)>,
}

impl PatternBuilder {
    fn entry(&mut self, key: (usize, usize)) -> usize {
        let entries = &mut self.entries;
        *self.index.entry(key).or_insert_with(|| {
            entries.push(key);
            entries.len() - 1
        })
    }
}

/// The rows that hold QIH terminal terms of z_N (`end_vars`): the region's
/// |z_N - x_ss|^2 and ψ(z_N) in the stabilizing row (5.35f).
pub(super) struct TerminalRows<'a> {
    pub end_vars: &'a [usize],
    pub region: Option<usize>,
    pub stabilizing: Option<usize>,
}

/// The plans of `blocks` at `points`, then the terminal terms, then the
/// linear rows.
pub(super) fn scatter_plans(
    set: &KernelSet,
    points: &[ColMap],
    blocks: &[Block],
    linear: &[LinearRow],
    terminal: Option<TerminalRows>,
) -> Plans {
    let mut jac = PatternBuilder::default();
    let mut hess = PatternBuilder::default();
    let (mut jac_plan, mut grad_plan, mut hess_plan) = (Vec::new(), Vec::new(), Vec::new());
    for (b, blk) in blocks.iter().enumerate() {
        let kernel = &set.kernels[blk.kernel];
        let cm = &points[blk.point];
        for (p, &(i, c)) in kernel.jac.entries.iter().enumerate() {
            for &(v, a) in &cm[c as usize] {
                match blk.row0 {
                    Some(r0) => {
                        let idx = jac.entry((r0 + i as usize, v));
                        jac_plan.push((b, p, idx, a * blk.weight));
                    }
                    None => grad_plan.push((b, p, v, a)),
                }
            }
        }
        for (p, &(r, c)) in kernel.hess.entries.iter().enumerate() {
            for &(v1, a1) in &cm[r as usize] {
                for &(v2, a2) in &cm[c as usize] {
                    // G = T' H T over NLP variables, stored as its lower triangle:
                    // a diagonal kernel entry gives each unordered pair once, an
                    // off-diagonal one gives both orders (twice on G's diagonal).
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
                    hess_plan.push((b, p, hess.entry(key), coef));
                }
            }
        }
    }
    // Terminal terms: Jacobian entries of the region row, Hessian entries of
    // the cost's P and of the region's 2 I.
    let (mut terminal_jac, mut stabilizing_jac, mut terminal_hess) =
        (Vec::new(), Vec::new(), Vec::new());
    if let Some(TerminalRows {
        end_vars,
        region,
        stabilizing,
    }) = terminal
    {
        for i in 0..end_vars.len() {
            if let Some(row) = region {
                terminal_jac.push(jac.entry((row, end_vars[i])));
            }
            if let Some(row) = stabilizing {
                stabilizing_jac.push(jac.entry((row, end_vars[i])));
            }
            for j in 0..=i {
                terminal_hess.push((hess.entry((end_vars[i], end_vars[j])), i, j));
            }
        }
    }
    let mut jac_const = Vec::new();
    for (row, terms, _) in linear {
        for &(v, a) in terms {
            jac_const.push((jac.entry((*row, v)), a));
        }
    }
    // Grouped by block for locality.
    jac_plan.sort_by_key(|t| t.0);
    hess_plan.sort_by_key(|t| t.0);
    grad_plan.sort_by_key(|t| t.0);
    Plans {
        jac_struct: jac.entries,
        jac_plan,
        jac_const,
        grad_plan,
        hess_struct: hess.entries,
        hess_plan,
        terminal_jac,
        stabilizing_jac,
        terminal_hess,
    }
}
