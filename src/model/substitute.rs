//! Substitution of explicit algebraic variables: `z = e(x, u, ...)` with `z`
//! unbounded is inlined wherever `z` appears, and `z` and its equation leave
//! the model the controller's NLP is built from.
//!
//! Why: every algebraic variable costs the collocated NLP one variable and one
//! equality per collocation point. The distillation train's flows (`V = VB`,
//! the weir formula for `L`) are half of its 320 algebraics; inlining them
//! takes 12,000 variables and equalities out of the N = 25 NLP, and the KKT
//! system the interior-point method factors shrinks with them.
//!
//! Rules (what "explicit and cheap" means here):
//! - the equation reads `z = e` or `e = z`, with `z` algebraic and not in `e`
//!   once the definitions `e` uses are inlined;
//! - `z` has no finite bound and is not soft (a bound on `z` would come back as
//!   an inequality with a slack, which saves nothing);
//! - the inlined `e` has at most [`MAX_NODES`] nodes, so that chains of
//!   definitions cannot blow up the expressions;
//! - definitions that depend on each other in a cycle are kept.
//!
//! Invariant: variable ids do not change. A substituted variable stays in
//! `vars` with kind [`VarKind::Substituted`], so that every vector indexed by
//! variable id (setpoints, disturbance values, the plant's values) means the
//! same for the full and the reduced model; the plant keeps the full model.

use super::{Expr, Model, VarId, VarKind};
use std::collections::{HashMap, HashSet};

/// Largest inlined definition, in expression nodes.
pub(crate) const MAX_NODES: usize = 64;

/// The reduced model and what was taken out of it.
#[derive(Debug, Clone)]
pub struct Substitution {
    pub model: Model,
    /// The substituted variables with their definitions (in terms of the
    /// variables that remain), in model order.
    pub substituted: Vec<(VarId, Expr)>,
}

/// Inline every explicit, unbounded algebraic variable of `model`.
pub fn substitute_algebraics(model: &Model) -> Substitution {
    let candidates = candidates(model);
    let mut resolver = Resolver {
        candidates: &candidates,
        state: HashMap::new(),
    };
    let mut ids: Vec<VarId> = candidates.keys().copied().collect();
    ids.sort();
    for &v in &ids {
        resolver.resolve(v);
    }
    let accepted: HashMap<VarId, Expr> = resolver
        .state
        .into_iter()
        .filter_map(|(v, s)| match s {
            State::Accepted(e) => Some((v, e)),
            _ => None,
        })
        .collect();

    let mut reduced = model.clone();
    let defining: HashSet<usize> = accepted.keys().map(|v| candidates[v].0).collect();
    reduced.equations = (model.equations.iter().enumerate())
        .filter(|(i, _)| !defining.contains(i))
        .map(|(_, eq)| eq.clone())
        .collect();
    for eq in &mut reduced.equations {
        eq.lhs = inline(&eq.lhs, &accepted);
        eq.rhs = inline(&eq.rhs, &accepted);
    }
    for c in &mut reduced.costs {
        c.expr = inline(&c.expr, &accepted);
    }
    for c in &mut reduced.constraints {
        c.expr = inline(&c.expr, &accepted);
    }
    if let Some(o) = &mut reduced.objective {
        o.expr = inline(&o.expr, &accepted);
    }
    for v in accepted.keys() {
        reduced.vars[v.index()].kind = VarKind::Substituted;
    }
    let mut substituted: Vec<(VarId, Expr)> = accepted.into_iter().collect();
    substituted.sort_by_key(|(v, _)| *v);
    Substitution {
        model: reduced,
        substituted,
    }
}

/// Algebraic variables that one equation defines explicitly: variable to
/// (equation index, definition). The first defining equation wins.
fn candidates(model: &Model) -> HashMap<VarId, (usize, Expr)> {
    let mut out = HashMap::new();
    for (i, eq) in model.equations.iter().enumerate() {
        let pair = match (&eq.lhs, &eq.rhs) {
            (Expr::Var(v), e) if substitutable(model, *v) && !mentions(e, *v) => Some((*v, e)),
            (e, Expr::Var(v)) if substitutable(model, *v) && !mentions(e, *v) => Some((*v, e)),
            _ => None,
        };
        if let Some((v, e)) = pair {
            out.entry(v).or_insert_with(|| (i, e.clone()));
        }
    }
    out
}

fn substitutable(model: &Model, v: VarId) -> bool {
    let var = model.var(v);
    var.kind == VarKind::Algebraic
        && var.lo == f64::NEG_INFINITY
        && var.hi == f64::INFINITY
        && var.soft.is_none()
}

fn mentions(e: &Expr, v: VarId) -> bool {
    let mut found = false;
    e.visit(&mut |n| found |= *n == Expr::Var(v));
    found
}

fn nodes(e: &Expr) -> usize {
    let mut n = 0;
    e.visit(&mut |_| n += 1);
    n
}

enum State {
    InProgress,
    Accepted(Expr),
    Kept,
}

struct Resolver<'c> {
    candidates: &'c HashMap<VarId, (usize, Expr)>,
    state: HashMap<VarId, State>,
}

impl Resolver<'_> {
    /// Decide `v` after every candidate its definition uses; a candidate met
    /// again while it is being decided closes a cycle and is kept.
    fn resolve(&mut self, v: VarId) {
        if self.state.contains_key(&v) {
            if matches!(self.state.get(&v), Some(State::InProgress)) {
                self.state.insert(v, State::Kept);
            }
            return;
        }
        self.state.insert(v, State::InProgress);
        let def = &self.candidates[&v].1;
        let mut used = Vec::new();
        def.visit(&mut |n| {
            if let Expr::Var(w) = n {
                if self.candidates.contains_key(w) && !used.contains(w) {
                    used.push(*w);
                }
            }
        });
        for &w in &used {
            self.resolve(w);
        }
        if matches!(self.state.get(&v), Some(State::Kept)) {
            return;
        }
        let accepted: HashMap<VarId, Expr> = used
            .iter()
            .filter_map(|w| match self.state.get(w) {
                Some(State::Accepted(e)) => Some((*w, e.clone())),
                _ => None,
            })
            .collect();
        let inlined = inline(def, &accepted);
        let state = if nodes(&inlined) <= MAX_NODES && !mentions(&inlined, v) {
            State::Accepted(inlined)
        } else {
            State::Kept
        };
        self.state.insert(v, state);
    }
}

/// `e` with every variable of `defs` replaced by its definition.
fn inline(e: &Expr, defs: &HashMap<VarId, Expr>) -> Expr {
    if defs.is_empty() {
        return e.clone();
    }
    match e {
        Expr::Var(v) => defs.get(v).cloned().unwrap_or_else(|| e.clone()),
        Expr::Neg(a) => Expr::Neg(Box::new(inline(a, defs))),
        Expr::Call(f, a) => Expr::Call(*f, Box::new(inline(a, defs))),
        Expr::Shared(a) => inline(a, defs),
        Expr::Binary(op, a, b) => {
            Expr::Binary(*op, Box::new(inline(a, defs)), Box::new(inline(b, defs)))
        }
        _ => e.clone(),
    }
}

/// The model the controller's NLP is built from: `None` when it is the user's
/// model itself (`keep_algebraics`, or nothing to substitute).
///
/// Kernel order is the same in both models (DAE, costs, constraints), so a
/// spec's cost-kernel indices mean the same kernels in both.
pub fn controller_model(model: &Model, keep_algebraics: bool) -> Option<Model> {
    if keep_algebraics {
        return None;
    }
    let s = substitute_algebraics(model);
    (!s.substituted.is_empty()).then_some(s.model)
}
