//! Kernels: the per-point functions of a model with their exact sparse first and
//! second derivatives.
//!
//! Per point, not per NLP: a DAE model gets one kernel for the residual
//! `F(xdot, x, z, u, d, p)` with its Jacobian with respect to `w = (xdot, x, z,
//! u)`, its Jacobian with respect to `(d, p)` and the lower triangle of the Hessian
//! of `lambda' F` with respect to `w`; each cost and the path constraints get the
//! same. A static NLP gets its objective and its constraints over its `var`s. The
//! collocation stage evaluates these at every collocation point, so compile time
//! does not depend on the horizon.
//!
//! Invariants: sparsity patterns are structural and exact (an entry exists iff the
//! output depends on the column and its symbolic derivative is not identically
//! zero); entries are sorted by (row, column); Hessian entries have row >= column.

use super::{Deps, Differentiator, Graph, NodeId};
use crate::model::{Expr, Model, VarId, VarKind};
use crate::source::Span;
use std::collections::{BTreeMap, HashMap};

/// Where each quantity sits in a kernel's input vector.
#[derive(Debug, Clone)]
pub struct Layout {
    pub n_vars: usize,
    pub n_states: usize,
    pub n_params: usize,
    /// State number of each variable (for `der` slots).
    state_of: Vec<Option<u32>>,
    /// Variable of each state number.
    states: Vec<VarId>,
}

/// What an input slot holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    Var(VarId),
    Der(VarId),
    Param(usize),
    Setpoint(VarId),
    /// A control's previous value (`delta()`, [`crate::model::Expr::Previous`]).
    Previous(VarId),
}

impl Layout {
    pub fn new(model: &Model) -> Layout {
        let mut state_of = vec![None; model.vars.len()];
        let mut states = Vec::new();
        for (id, _) in model.vars_of(VarKind::State) {
            state_of[id.index()] = Some(states.len() as u32);
            states.push(id);
        }
        Layout {
            n_vars: model.vars.len(),
            n_states: states.len(),
            n_params: model.params.len(),
            state_of,
            states,
        }
    }

    pub fn n_slots(&self) -> usize {
        3 * self.n_vars + self.n_states + self.n_params
    }

    pub fn var(&self, v: VarId) -> u32 {
        v.0
    }

    pub fn der(&self, v: VarId) -> Option<u32> {
        self.state_of[v.index()].map(|k| (self.n_vars as u32) + k)
    }

    pub fn param(&self, p: usize) -> u32 {
        (self.n_vars + self.n_states + p) as u32
    }

    pub fn setpoint(&self, v: VarId) -> u32 {
        (self.n_vars + self.n_states + self.n_params + v.index()) as u32
    }

    /// The slot of a control's previous value; every variable has one, so
    /// that slots follow from variable ids alone.
    pub fn previous(&self, v: VarId) -> u32 {
        (2 * self.n_vars + self.n_states + self.n_params + v.index()) as u32
    }

    pub fn slot(&self, s: u32) -> Slot {
        let s = s as usize;
        if s >= 2 * self.n_vars + self.n_states + self.n_params {
            return Slot::Previous(VarId(
                (s - 2 * self.n_vars - self.n_states - self.n_params) as u32,
            ));
        }
        if s < self.n_vars {
            Slot::Var(VarId(s as u32))
        } else if s < self.n_vars + self.n_states {
            Slot::Der(self.states[s - self.n_vars])
        } else if s < self.n_vars + self.n_states + self.n_params {
            Slot::Param(s - self.n_vars - self.n_states)
        } else {
            Slot::Setpoint(VarId(
                (s - self.n_vars - self.n_states - self.n_params) as u32,
            ))
        }
    }

    /// The slot's name as the source writes it: `x[3]`, `der(x[3])`, `Kbf`, `ss(x[3])`.
    pub fn name(&self, model: &Model, s: u32) -> String {
        match self.slot(s) {
            Slot::Var(v) => model.var(v).name.clone(),
            Slot::Der(v) => format!("der({})", model.var(v).name),
            Slot::Param(p) => model.params[p].name.clone(),
            Slot::Setpoint(v) => format!("ss({})", model.var(v).name),
            Slot::Previous(v) => format!("previous({})", model.var(v).name),
        }
    }

    /// An input vector with every variable at its initial value (0 without one),
    /// derivatives 0, parameters at their values, setpoints and previous
    /// values at the initial values.
    pub fn default_inputs(&self, model: &Model) -> Vec<f64> {
        let mut x = vec![0.0; self.n_slots()];
        for (i, v) in model.vars.iter().enumerate() {
            let init = v.init.unwrap_or(0.0);
            x[i] = init;
            x[self.setpoint(VarId(i as u32)) as usize] = init;
            x[self.previous(VarId(i as u32)) as usize] = init;
        }
        for (p, param) in model.params.iter().enumerate() {
            x[self.param(p) as usize] = param.value;
        }
        x
    }
}

/// A sparse matrix of expressions: `entries[k] = (row, column)` holds `nodes[k]`.
#[derive(Debug, Clone, Default)]
pub struct Sparse {
    pub entries: Vec<(u32, u32)>,
    pub nodes: Vec<NodeId>,
}

impl Sparse {
    pub fn nnz(&self) -> usize {
        self.entries.len()
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KernelKind {
    /// The DAE residual, one row per equation.
    Dae,
    /// A stage or terminal cost, one row.
    Cost,
    /// Path constraints (or an NLP's constraints), one row each.
    Constraints,
    /// A static NLP's objective, one row.
    Objective,
}

#[derive(Debug, Clone)]
pub struct Kernel {
    pub name: String,
    pub kind: KernelKind,
    /// Name and source span of each output row.
    pub rows: Vec<String>,
    pub row_spans: Vec<Span>,
    pub values: Vec<NodeId>,
    /// Input slot of each differentiation column.
    pub columns: Vec<u32>,
    /// d values / d columns.
    pub jac: Sparse,
    /// Input slot of each parameter column (disturbances and parameters).
    pub param_columns: Vec<u32>,
    /// d values / d parameter columns.
    pub jac_p: Sparse,
    /// Lower triangle of the Hessian of `sum_i lambda_i values_i` over the columns.
    pub hess: Sparse,
    /// The second derivatives of each row: `(row, r, c, d2 row / d r d c)`, r >= c
    /// (what `hess` sums, kept for inspecting one row).
    pub hess_terms: Vec<(u32, u32, u32, NodeId)>,
    /// Mixed second derivatives of `sum_i lambda_i values_i`: (column, parameter
    /// column) entries, for NLP sensitivities.
    pub hess_p: Sparse,
}

/// All kernels of a model, sharing one graph.
#[derive(Debug, Clone)]
pub struct KernelSet {
    pub graph: Graph,
    pub layout: Layout,
    pub kernels: Vec<Kernel>,
}

/// A kernel of a [`KernelSet`], by its position: the DAE, the costs, the
/// constraints and the objective come in that order, the same in the user's
/// model and in the controller's (algebraics substituted).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct KernelId(pub u32);

impl KernelId {
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

impl KernelSet {
    pub fn kernel(&self, name: &str) -> Option<&Kernel> {
        self.kernels.iter().find(|k| k.name == name)
    }

    pub fn get(&self, id: KernelId) -> &Kernel {
        &self.kernels[id.index()]
    }
}

/// Lower a flat expression into the graph (iteratively: expressions may be deep).
pub fn lower(g: &mut Graph, layout: &Layout, e: &Expr) -> NodeId {
    lower_shared(g, layout, e, &mut HashMap::new())
}

/// The nodes of shared expressions ([`Expr::Shared`]) already lowered, by
/// address: one map for a whole model, so that a defined variable used in a
/// thousand constraints is lowered once. Valid while the model lives.
pub(crate) type SharedNodes = HashMap<*const Expr, NodeId>;

/// [`lower`], reusing and extending `shared`.
pub(crate) fn lower_shared(
    g: &mut Graph,
    layout: &Layout,
    e: &Expr,
    shared: &mut SharedNodes,
) -> NodeId {
    enum Work<'e> {
        Visit(&'e Expr),
        Build(&'e Expr),
    }
    let mut work = vec![Work::Visit(e)];
    let mut values: Vec<NodeId> = Vec::new();
    while let Some(w) = work.pop() {
        match w {
            Work::Visit(e) => {
                if let Expr::Shared(a) = e {
                    if let Some(&id) = shared.get(&std::sync::Arc::as_ptr(a)) {
                        values.push(id);
                        continue;
                    }
                }
                work.push(Work::Build(e));
                match e {
                    Expr::Shared(a) => work.push(Work::Visit(a)),
                    Expr::Neg(a) | Expr::Call(_, a) => work.push(Work::Visit(a)),
                    Expr::Binary(_, a, b) => {
                        work.push(Work::Visit(b));
                        work.push(Work::Visit(a));
                    }
                    _ => {}
                }
            }
            Work::Build(e) => {
                let id = match e {
                    Expr::Const(c) => g.constant(*c),
                    Expr::Var(v) => g.input(layout.var(*v)),
                    // The front end admits der() of states only.
                    Expr::Der(v) => match layout.der(*v) {
                        Some(s) => g.input(s),
                        None => g.constant(f64::NAN),
                    },
                    Expr::Param(p) => g.input(layout.param(p.index())),
                    Expr::Setpoint(v) => g.input(layout.setpoint(*v)),
                    Expr::Previous(v) => g.input(layout.previous(*v)),
                    Expr::Shared(a) => {
                        let id = *values.last().expect("operand");
                        shared.insert(std::sync::Arc::as_ptr(a), id);
                        continue;
                    }
                    Expr::Neg(_) => {
                        let a = values.pop().expect("operand");
                        g.neg(a)
                    }
                    Expr::Call(f, _) => {
                        let a = values.pop().expect("operand");
                        g.call(*f, a)
                    }
                    Expr::Binary(op, _, _) => {
                        let b = values.pop().expect("operand");
                        let a = values.pop().expect("operand");
                        match op {
                            crate::model::BinOp::Add => g.add(a, b),
                            crate::model::BinOp::Sub => g.sub(a, b),
                            crate::model::BinOp::Mul => g.mul(a, b),
                            crate::model::BinOp::Div => g.div(a, b),
                            crate::model::BinOp::Pow => g.pow(a, b),
                        }
                    }
                };
                values.push(id);
            }
        }
    }
    values.pop().expect("one value")
}

/// A kernel before differentiation: name, kind, row names, row spans, values.
type Spec = (String, KernelKind, Vec<String>, Vec<Span>, Vec<NodeId>);

/// Build every kernel of a model with its derivatives.
///
/// Long on purpose: the kernels share one expression graph and one cache of
/// shared nodes, built in a fixed order (DAE, costs, constraints, objective)
/// that the kernels' indices and the transcription rely on.
pub fn build(model: &Model) -> KernelSet {
    let layout = Layout::new(model);
    let mut g = Graph::new();
    let mut shared = SharedNodes::new();
    let mut lower = |g: &mut Graph, e: &Expr| lower_shared(g, &layout, e, &mut shared);
    let mut specs: Vec<Spec> = Vec::new();
    if model.is_static_nlp() {
        if let Some(o) = &model.objective {
            let mut v = lower(&mut g, &o.expr);
            if o.sense == crate::model::Sense::Maximize {
                v = g.neg(v);
            }
            specs.push((
                "objective".into(),
                KernelKind::Objective,
                vec![o.name.clone()],
                vec![o.span],
                vec![v],
            ));
        }
    } else if !model.equations.is_empty() {
        let mut values = Vec::with_capacity(model.equations.len());
        for eq in &model.equations {
            let l = lower(&mut g, &eq.lhs);
            let r = lower(&mut g, &eq.rhs);
            values.push(g.sub(l, r));
        }
        specs.push((
            "dae".into(),
            KernelKind::Dae,
            model.equations.iter().map(|e| e.name.clone()).collect(),
            model.equations.iter().map(|e| e.span).collect(),
            values,
        ));
    }
    for c in &model.costs {
        let v = lower(&mut g, &c.expr);
        specs.push((
            format!("cost {}", c.name),
            KernelKind::Cost,
            vec![c.name.clone()],
            vec![c.span],
            vec![v],
        ));
    }
    if !model.constraints.is_empty() {
        let values = model
            .constraints
            .iter()
            .map(|c| lower(&mut g, &c.expr))
            .collect();
        specs.push((
            "constraints".into(),
            KernelKind::Constraints,
            model.constraints.iter().map(|c| c.name.clone()).collect(),
            model.constraints.iter().map(|c| c.span).collect(),
            values,
        ));
    }

    let (columns, param_columns) = columns(model, &layout);
    let mut tracked = columns.clone();
    tracked.extend(&param_columns);
    let mut d = Differentiator::new(Deps::new(&tracked, layout.n_slots()));
    let col_of: HashMap<u32, u32> = columns
        .iter()
        .enumerate()
        .map(|(i, s)| (*s, i as u32))
        .collect();
    let pcol_of: HashMap<u32, u32> = param_columns
        .iter()
        .enumerate()
        .map(|(i, s)| (*s, i as u32))
        .collect();

    let mut kernels = Vec::with_capacity(specs.len());
    for (name, kind, rows, row_spans, values) in specs {
        d.deps.update(&g);
        let mut jac = Sparse::default();
        let mut jac_p = Sparse::default();
        for (i, &f) in values.iter().enumerate() {
            let deps: Vec<u32> = d.deps.of(f).to_vec();
            let mut row: Vec<(u32, NodeId)> = Vec::new();
            let mut prow: Vec<(u32, NodeId)> = Vec::new();
            for s in deps {
                let df = d.diff(&mut g, f, s);
                if g.const_value(df) == Some(0.0) {
                    continue;
                }
                if let Some(&c) = col_of.get(&s) {
                    row.push((c, df));
                } else if let Some(&c) = pcol_of.get(&s) {
                    prow.push((c, df));
                }
            }
            row.sort_by_key(|(c, _)| *c);
            prow.sort_by_key(|(c, _)| *c);
            for (c, n) in row {
                jac.entries.push((i as u32, c));
                jac.nodes.push(n);
            }
            for (c, n) in prow {
                jac_p.entries.push((i as u32, c));
                jac_p.nodes.push(n);
            }
        }
        // Hessian of lambda' f: second derivatives of each first derivative.
        let mut terms: BTreeMap<(u32, u32), Vec<NodeId>> = BTreeMap::new();
        let mut mixed: BTreeMap<(u32, u32), Vec<NodeId>> = BTreeMap::new();
        let mut hess_terms = Vec::new();
        for (k, &(i, r)) in jac.entries.clone().iter().enumerate() {
            let gir = jac.nodes[k];
            d.deps.update(&g);
            let deps: Vec<u32> = d.deps.of(gir).to_vec();
            for s in deps {
                let Some(&c) = col_of.get(&s) else {
                    if let Some(&pc) = pcol_of.get(&s) {
                        let h = d.diff(&mut g, gir, s);
                        if g.const_value(h) != Some(0.0) {
                            let lam = g.lambda(i);
                            let t = g.mul(lam, h);
                            mixed.entry((r, pc)).or_default().push(t);
                        }
                    }
                    continue;
                };
                if c > r {
                    continue;
                }
                let h = d.diff(&mut g, gir, s);
                if g.const_value(h) == Some(0.0) {
                    continue;
                }
                hess_terms.push((i, r, c, h));
                let lam = g.lambda(i);
                let t = g.mul(lam, h);
                terms.entry((r, c)).or_default().push(t);
            }
        }
        let mut hess = Sparse::default();
        for ((r, c), ts) in terms {
            let n = g.sum(ts);
            if g.const_value(n) == Some(0.0) {
                continue;
            }
            hess.entries.push((r, c));
            hess.nodes.push(n);
        }
        let mut hess_p = Sparse::default();
        for ((r, c), ts) in mixed {
            let n = g.sum(ts);
            if g.const_value(n) == Some(0.0) {
                continue;
            }
            hess_p.entries.push((r, c));
            hess_p.nodes.push(n);
        }
        kernels.push(Kernel {
            name,
            kind,
            rows,
            row_spans,
            values,
            columns: columns.clone(),
            jac,
            param_columns: param_columns.clone(),
            jac_p,
            hess,
            hess_terms,
            hess_p,
        });
    }
    KernelSet {
        graph: g,
        layout,
        kernels,
    }
}

/// Differentiation columns: `(xdot, x, z, u, previous(u))` for a DAE (the
/// previous controls are the NLP's variables too: the last element's, or
/// the row-fixed applied move), the `var`s of an NLP; parameter columns:
/// disturbances and parameters.
fn columns(model: &Model, layout: &Layout) -> (Vec<u32>, Vec<u32>) {
    let mut cols = Vec::new();
    if model.is_static_nlp() {
        cols.extend(model.vars_of(VarKind::Decision).map(|(v, _)| layout.var(v)));
    } else {
        cols.extend(
            model
                .vars_of(VarKind::State)
                .filter_map(|(v, _)| layout.der(v)),
        );
        for kind in [VarKind::State, VarKind::Algebraic, VarKind::Control] {
            cols.extend(model.vars_of(kind).map(|(v, _)| layout.var(v)));
        }
        cols.extend(
            model
                .vars_of(VarKind::Control)
                .map(|(v, _)| layout.previous(v)),
        );
    }
    let mut pcols: Vec<u32> = model
        .vars_of(VarKind::Disturbance)
        .map(|(v, _)| layout.var(v))
        .collect();
    pcols.extend((0..model.params.len()).map(|p| layout.param(p)));
    (cols, pcols)
}
