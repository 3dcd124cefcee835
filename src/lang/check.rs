//! Structural checks of a flat model: what a solver would otherwise find late.
//!
//! - A static NLP (`var`) has an objective and no dynamics; a dynamic model has no
//!   `minimize` (its objectives are scenario settings over costs).
//! - As many equations as states plus algebraics; every state has a derivative.
//! - Structural DAE index at most 1: the equations can be matched one-to-one to the
//!   unknowns `der(x)` and `z` they contain (Jacobian w.r.t. `(xdot, z)` structurally
//!   nonsingular).
//! - Controls without bounds are allowed but warned about, and so is an `init`
//!   outside its variable's bounds.
//! - Scenarios: a terminal cost no objective names, an objective of terminal
//!   costs only, an initial state or setpoint value outside hard bounds are
//!   warned about (whether a given setpoint is an equilibrium needs the
//!   model's functions: `transcribe::scenario::setpoint_warnings`).

use crate::lang::diag::Diagnostic;
use crate::model::{Expr, Model, VarId, VarKind};

pub fn check(model: &Model) -> Vec<Diagnostic> {
    let mut diags = Vec::new();
    let dynamic = model.vars.iter().any(|v| {
        matches!(
            v.kind,
            VarKind::State | VarKind::Algebraic | VarKind::Control
        )
    });
    check_inits(model, &mut diags);
    if model.is_static_nlp() {
        check_static(model, &mut diags);
        if dynamic {
            if let Some(v) = model.vars.iter().find(|v| {
                matches!(
                    v.kind,
                    VarKind::State | VarKind::Algebraic | VarKind::Control
                )
            }) {
                diags.push(
                    Diagnostic::error(v.span, format!("`{}` is a {} in a model with `var` decision variables", v.name, v.kind.keyword()))
                        .with_label("dynamic variable in a static NLP")
                        .with_hint("a model is either a static NLP (`var`, `minimize`, `subject to`) or a DAE (`state`, `control`, ...)"),
                );
            }
        }
        return diags;
    }
    if let Some(o) = &model.objective {
        diags.push(
            Diagnostic::error(
                o.span,
                "`minimize`/`maximize` is for static NLPs with `var` variables",
            )
            .with_label("objective in a dynamic model")
            .with_hint(
                "declare `cost NAME = ...` and choose it in a scenario with `objective = NAME`",
            ),
        );
    }
    check_equations(model, &mut diags);
    check_moves(model, &mut diags);
    check_scenarios(model, &mut diags);
    for v in model.vars.iter().filter(|v| v.kind == VarKind::Control) {
        if v.lo == f64::NEG_INFINITY && v.hi == f64::INFINITY {
            diags.push(
                Diagnostic::warning(v.span, format!("control `{}` has no bounds", v.name))
                    .with_label("unbounded control")
                    .with_hint("real actuators saturate: give `in [lo, hi]`"),
            );
        }
    }
    diags
}

/// A scenario's given point: what it is, where it is written, its values.
type GivenValues<'m> = (&'static str, crate::lang::source::Span, &'m [(VarId, f64)]);

/// What a scenario says that a run would silently use: a terminal cost no
/// objective names, an objective with no stage cost, an initial state or a
/// given setpoint outside hard bounds.
fn check_scenarios(model: &Model, diags: &mut Vec<Diagnostic>) {
    if !model.scenarios.is_empty() {
        for (i, c) in model.costs.iter().enumerate() {
            let named = model
                .scenarios
                .iter()
                .any(|sc| sc.objective.iter().any(|(_, id)| id.index() == i));
            if c.terminal && !named {
                diags.push(
                    Diagnostic::warning(c.span, format!("terminal cost `{}` is in no scenario's objective", c.name))
                        .with_label("never weighed")
                        .with_hint(format!("a cost counts only where an objective names it: `objective = tracking + {}`", c.name)),
                );
            }
        }
    }
    for sc in &model.scenarios {
        if !sc.objective.is_empty()
            && sc
                .objective
                .iter()
                .all(|(_, id)| model.costs[id.index()].terminal)
        {
            diags.push(
                Diagnostic::warning(sc.span, format!("scenario `{}`'s objective has only terminal costs", sc.name))
                    .with_label("no stage cost")
                    .with_hint("only the final state is weighed: the path between, and the controls, are free; add a stage cost"),
            );
        }
        let mut given: Vec<GivenValues> = Vec::new();
        if let Some(crate::model::SetpointSpec::Values(v)) = &sc.initial {
            given.push(("initial state", sc.initial_span.unwrap_or(sc.span), v));
        }
        for sp in &sc.setpoints {
            if let crate::model::SetpointSpec::Values(v) = &sp.value {
                given.push(("setpoint", sp.span, v));
            }
        }
        for (what, span, values) in given {
            for &(id, x) in values {
                let v = model.var(id);
                if v.soft.is_some() || (x >= v.lo && x <= v.hi) {
                    continue;
                }
                diags.push(
                    Diagnostic::warning(
                        span,
                        format!(
                            "scenario `{}`'s {what} puts `{}` at {x}, outside its hard bounds [{}, {}]",
                            sc.name, v.name, v.lo, v.hi
                        ),
                    )
                    .with_label("outside the bounds")
                    .with_hint(if what == "setpoint" {
                        "the controller cannot reach it and its NLPs may be infeasible: move it inside, or make the bound `soft`"
                    } else {
                        "the first NLPs start infeasible and may fail: start inside the bounds, or make the bound `soft`"
                    }),
                );
            }
        }
    }
}

/// An `init` outside its variable's bounds: the solver starts from the
/// projection, the plant (for a control) runs with it, so the value written
/// is not the one used.
fn check_inits(model: &Model, diags: &mut Vec<Diagnostic>) {
    for v in &model.vars {
        let Some(init) = v.init else { continue };
        if init >= v.lo && init <= v.hi {
            continue;
        }
        let what = match v.kind {
            VarKind::Control => "the plant is run with the nearest bound until the first plan",
            VarKind::Disturbance => "a disturbance outside its bounds makes the problem infeasible",
            VarKind::State if v.soft.is_some() => {
                "it is the initial state of scenarios without `initial`: the first plans pay the soft bounds' penalty"
            }
            VarKind::State => {
                "it is the initial state of scenarios without `initial`: the first NLPs may be infeasible"
            }
            _ => "the solver starts from a point pushed inside the bounds instead",
        };
        diags.push(
            Diagnostic::warning(
                v.span,
                format!(
                    "`{}` starts at {init}, outside its bounds [{}, {}]",
                    v.name, v.lo, v.hi
                ),
            )
            .with_label("init outside the bounds")
            .with_hint(format!(
                "{what}; give an `init` within [{}, {}]",
                v.lo, v.hi
            )),
        );
    }
}

fn check_static(model: &Model, diags: &mut Vec<Diagnostic>) {
    if model.objective.is_none() {
        diags.push(
            Diagnostic::error(model.span, "this NLP has no objective")
                .with_label("model declared here")
                .with_hint(
                    "add `minimize NAME = expression` (a constant for a feasibility problem)",
                ),
        );
    }
    if let Some(eq) = model.equations.first() {
        diags.push(
            Diagnostic::error(
                eq.span,
                "an NLP with `var` variables states its equalities as constraints",
            )
            .with_label("bare equation")
            .with_hint("write it as a constraint: `subject to NAME: lhs = rhs`"),
        );
    }
}

/// `delta(u)` is a move between elements of a horizon: stage costs and
/// path constraints have one, the model's equations (which the plant
/// integrates too) and terminal costs (at the horizon's end) do not.
fn check_moves(model: &Model, diags: &mut Vec<Diagnostic>) {
    for eq in model
        .equations
        .iter()
        .filter(|eq| eq.lhs.uses_previous() || eq.rhs.uses_previous())
    {
        diags.push(
            Diagnostic::error(eq.span, "`delta()` in a model equation")
                .with_label("move of a control in the dynamics")
                .with_hint("delta(u) belongs in a stage cost or a path constraint (`-r <= delta(u) <= r`); to model a rate-limited actuator, make the actuator a state"),
        );
    }
    for c in model
        .costs
        .iter()
        .filter(|c| c.terminal && c.expr.uses_previous())
    {
        diags.push(
            Diagnostic::error(
                c.span,
                format!("`delta()` in the terminal cost `{}`", c.name),
            )
            .with_label("a terminal cost has no move")
            .with_hint("penalize moves in a stage cost: `cost moves = r*delta(u)^2`"),
        );
    }
}

fn check_equations(model: &Model, diags: &mut Vec<Diagnostic>) {
    let states: Vec<VarId> = model.vars_of(VarKind::State).map(|(id, _)| id).collect();
    let algebraics: Vec<VarId> = model
        .vars_of(VarKind::Algebraic)
        .map(|(id, _)| id)
        .collect();
    let unknowns = states.len() + algebraics.len();
    // Column of each variable among the unknowns; states count through der(x) only.
    let mut der_col = vec![None; model.vars.len()];
    let mut alg_col = vec![None; model.vars.len()];
    for (k, s) in states.iter().enumerate() {
        der_col[s.index()] = Some(k);
    }
    for (k, a) in algebraics.iter().enumerate() {
        alg_col[a.index()] = Some(states.len() + k);
    }
    let mut has_der = vec![false; model.vars.len()];
    let mut rows: Vec<Vec<usize>> = Vec::with_capacity(model.equations.len());
    for eq in &model.equations {
        let mut cols = Vec::new();
        for side in [&eq.lhs, &eq.rhs] {
            side.visit(&mut |node| {
                let c = match node {
                    Expr::Der(v) => {
                        has_der[v.index()] = true;
                        der_col[v.index()]
                    }
                    Expr::Var(v) => alg_col[v.index()],
                    _ => None,
                };
                if let Some(c) = c {
                    if !cols.contains(&c) {
                        cols.push(c);
                    }
                }
            });
        }
        rows.push(cols);
    }
    let mut missing_der = 0;
    for s in &states {
        if !has_der[s.index()] {
            missing_der += 1;
            if missing_der <= 5 {
                let v = model.var(*s);
                diags.push(
                    Diagnostic::error(
                        v.span,
                        format!("state `{}` has no equation with `der({})`", v.name, v.name),
                    )
                    .with_label("no derivative")
                    .with_hint(
                        "write `der(x) = ...`, or declare it `algebraic` if it has no dynamics",
                    ),
                );
            }
        }
    }
    if model.equations.len() != unknowns {
        let (more, hint) = if model.equations.len() > unknowns {
            (
                "too many equations",
                "remove an equation, or declare the variable it determines",
            )
        } else {
            ("too few equations", "add the missing equations, or turn a variable the model does not determine into a `control`, `disturbance` or `param`")
        };
        diags.push(
            Diagnostic::error(
                model.span,
                format!(
                    "{more}: {} equations for {} unknowns ({} states, {} algebraics)",
                    model.equations.len(),
                    unknowns,
                    states.len(),
                    algebraics.len()
                ),
            )
            .with_label("in this model")
            .with_hint(hint),
        );
        return;
    }
    if missing_der > 0 {
        return;
    }
    let matching = maximum_matching(&rows, unknowns);
    let unmatched: Vec<usize> = (0..rows.len())
        .filter(|r| matching.row_to_col[*r].is_none())
        .collect();
    if unmatched.is_empty() {
        return;
    }
    let unmatched_cols: Vec<String> = (0..unknowns)
        .filter(|c| matching.col_to_row[*c].is_none())
        .take(5)
        .map(|c| {
            if c < states.len() {
                format!("der({})", model.var(states[c]).name)
            } else {
                model.var(algebraics[c - states.len()]).name.clone()
            }
        })
        .collect();
    for &r in unmatched.iter().take(3) {
        let eq = &model.equations[r];
        diags.push(
            Diagnostic::error(
                eq.span,
                format!(
                    "structural index above 1: equation `{}` determines no derivative or algebraic variable that the other equations leave free",
                    eq.name
                ),
            )
            .with_label("cannot be solved for (der(x), z)")
            .with_hint(format!(
                "undetermined unknowns: {}; differentiate the constraint or make a state algebraic (nmpcc handles DAEs of index 1)",
                unmatched_cols.join(", ")
            )),
        );
    }
}

struct Matching {
    row_to_col: Vec<Option<usize>>,
    col_to_row: Vec<Option<usize>>,
}

/// Maximum bipartite matching (augmenting paths, iterative so that large models
/// cannot overflow the stack).
fn maximum_matching(rows: &[Vec<usize>], ncols: usize) -> Matching {
    let mut row_to_col = vec![None; rows.len()];
    let mut col_to_row: Vec<Option<usize>> = vec![None; ncols];
    // Cheap greedy start.
    for (r, cols) in rows.iter().enumerate() {
        if let Some(&c) = cols.iter().find(|c| col_to_row[**c].is_none()) {
            row_to_col[r] = Some(c);
            col_to_row[c] = Some(r);
        }
    }
    let mut visited = vec![usize::MAX; ncols];
    for start in 0..rows.len() {
        if row_to_col[start].is_some() {
            continue;
        }
        // DFS over alternating paths: stack of (row, next edge position).
        let mut stack: Vec<(usize, usize)> = vec![(start, 0)];
        let mut path_cols: Vec<usize> = Vec::new();
        let mut found = false;
        while let Some(&mut (r, ref mut pos)) = stack.last_mut() {
            if *pos >= rows[r].len() {
                stack.pop();
                path_cols.pop();
                continue;
            }
            let c = rows[r][*pos];
            *pos += 1;
            if visited[c] == start {
                continue;
            }
            visited[c] = start;
            path_cols.push(c);
            match col_to_row[c] {
                None => {
                    found = true;
                    break;
                }
                Some(r2) => stack.push((r2, 0)),
            }
        }
        if found {
            // Rows on the stack and columns on the path alternate: flip them.
            for (k, &(r, _)) in stack.iter().enumerate() {
                let c = path_cols[k];
                row_to_col[r] = Some(c);
                col_to_row[c] = Some(r);
            }
        }
    }
    Matching {
        row_to_col,
        col_to_row,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matching_finds_augmenting_paths() {
        // r0: {0,1}, r1: {0}: greedy gives r0-0, r1 unmatched; augment r1-0, r0-1.
        let m = maximum_matching(&[vec![0, 1], vec![0]], 2);
        assert_eq!(m.row_to_col, vec![Some(1), Some(0)]);
    }

    #[test]
    fn matching_reports_deficiency() {
        let m = maximum_matching(&[vec![0], vec![0], vec![1, 2]], 3);
        assert_eq!(m.row_to_col.iter().filter(|c| c.is_none()).count(), 1);
    }
}
