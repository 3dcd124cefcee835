//! What users read: derivative code, sparsity pictures, evaluations at a point.
//! Functions here return text or serializable data; the CLI prints them.

pub mod closed_loop;
pub mod compare;
pub mod eval;
pub mod figure;
pub mod horizon;
pub mod iss;
pub mod samples;
pub mod terminal;

use crate::expr::kernel::{Kernel, KernelSet};
use crate::expr::print::print;
use crate::jit::evaluator::{Evaluator, Part};
use crate::jit::ModelCode;
use crate::model::Model;
use std::fmt::Write;

/// What `nmpcc inspect` shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum What {
    Derivatives,
    Sparsity,
    Ir,
}

/// Rows of `k` that `select` names: all for `None` or the kernel's name (or its
/// cost name), else rows equal to it or starting with it followed by `[`.
fn selected_rows(k: &Kernel, select: Option<&str>) -> Vec<usize> {
    match select {
        None => (0..k.rows.len()).collect(),
        Some(s) if k.name == s || k.name.strip_prefix("cost ") == Some(s) => {
            (0..k.rows.len()).collect()
        }
        Some(s) => (0..k.rows.len())
            .filter(|&i| {
                let r = &k.rows[i];
                r == s || r.strip_prefix(s).is_some_and(|rest| rest.starts_with('['))
            })
            .collect(),
    }
}

/// The names `--select` accepts, for error messages.
pub fn selectable(set: &KernelSet) -> Vec<String> {
    let mut out: Vec<String> = set.kernels.iter().map(|k| k.name.clone()).collect();
    for k in &set.kernels {
        out.extend(k.rows.iter().cloned());
    }
    out
}

/// Whether `select` names anything.
pub fn selects_something(set: &KernelSet, select: &str) -> bool {
    set.kernels
        .iter()
        .any(|k| !selected_rows(k, Some(select)).is_empty())
}

/// Derivative expressions in the language's syntax, shared temporaries first.
pub fn derivatives(model: &Model, set: &KernelSet, select: Option<&str>) -> String {
    let name = |s: u32| set.layout.name(model, s);
    let mut out = String::new();
    for k in &set.kernels {
        let rows = selected_rows(k, select);
        if rows.is_empty() {
            continue;
        }
        let all = rows.len() == k.rows.len();
        let col = |c: u32| name(k.columns[c as usize]);
        let pcol = |c: u32| name(k.param_columns[c as usize]);
        // A residual is named apart from the variable its equation is named
        // after: F[der(cA)] = der(cA) - (...), g[band] for a constraint.
        let row = |i: usize| match k.kind {
            crate::expr::kernel::KernelKind::Dae => format!("F[{}]", k.rows[i]),
            crate::expr::kernel::KernelKind::Constraints => format!("g[{}]", k.rows[i]),
            _ => k.rows[i].clone(),
        };
        let mut items: Vec<(String, crate::expr::NodeId)> = Vec::new();
        for &i in &rows {
            items.push((row(i), k.values[i]));
        }
        for (p, &(i, c)) in k.jac.entries.iter().enumerate() {
            if rows.contains(&(i as usize)) {
                items.push((
                    format!("d[{}]/d[{}]", row(i as usize), col(c)),
                    k.jac.nodes[p],
                ));
            }
        }
        for (p, &(i, c)) in k.jac_p.entries.iter().enumerate() {
            if rows.contains(&(i as usize)) {
                items.push((
                    format!("d[{}]/d[{}]", row(i as usize), pcol(c)),
                    k.jac_p.nodes[p],
                ));
            }
        }
        if all {
            for (p, &(r, c)) in k.hess.entries.iter().enumerate() {
                items.push((format!("H[{}, {}]", col(r), col(c)), k.hess.nodes[p]));
            }
        } else {
            for &(i, r, c, node) in &k.hess_terms {
                if rows.contains(&(i as usize)) {
                    items.push((
                        format!("d2[{}]/d[{}]d[{}]", row(i as usize), col(r), col(c)),
                        node,
                    ));
                }
            }
        }
        let _ = writeln!(
            out,
            "# kernel {}: {} of {} rows; {} columns, {} parameter columns",
            k.name,
            rows.len(),
            k.rows.len(),
            k.columns.len(),
            k.param_columns.len()
        );
        match k.kind {
            crate::expr::kernel::KernelKind::Dae => {
                let _ = writeln!(out, "# F[eq] is equation eq's residual, lhs - rhs");
            }
            crate::expr::kernel::KernelKind::Constraints => {
                let _ = writeln!(out, "# g[c] is constraint c's body");
            }
            _ => {}
        }
        if all && !k.hess.entries.is_empty() {
            let _ = writeln!(
                out,
                "# H[r, c] is the Hessian of sum_i lambda[i]*row_i (lower triangle)"
            );
        }
        out.push_str(&print(&set.graph, &items, &name));
        out.push('\n');
    }
    out
}

/// Sizes of every kernel, and a picture of the patterns of small ones.
pub fn sparsity(model: &Model, set: &KernelSet, select: Option<&str>) -> String {
    let mut out = String::new();
    for k in &set.kernels {
        if selected_rows(k, select).is_empty() {
            continue;
        }
        let _ = writeln!(
            out,
            "kernel {}: {} rows, {} columns, {} parameter columns; jacobian {} nonzeros, parameter jacobian {} nonzeros, hessian {} nonzeros (lower triangle)",
            k.name,
            k.rows.len(),
            k.columns.len(),
            k.param_columns.len(),
            k.jac.nnz(),
            k.jac_p.nnz(),
            k.hess.nnz()
        );
        if k.rows.len() <= 40 && k.columns.len() <= 60 {
            let _ = writeln!(out, "  columns:");
            for (c, s) in k.columns.iter().enumerate() {
                let _ = writeln!(out, "    {c:>3} {}", set.layout.name(model, *s));
            }
            let width = k.rows.iter().map(|r| r.len()).max().unwrap_or(0).max(8);
            let _ = writeln!(out, "  jacobian:");
            picture(
                &mut out,
                width,
                k.rows.iter().map(String::as_str),
                k.columns.len(),
                &k.jac.entries,
            );
            if !k.hess.entries.is_empty() {
                let _ = writeln!(out, "  hessian:");
                let labels: Vec<String> = (0..k.columns.len()).map(|c| c.to_string()).collect();
                picture(
                    &mut out,
                    width,
                    labels.iter().map(String::as_str),
                    k.columns.len(),
                    &k.hess.entries,
                );
            }
        }
    }
    out
}

fn picture<'a>(
    out: &mut String,
    width: usize,
    rows: impl Iterator<Item = &'a str>,
    ncols: usize,
    entries: &[(u32, u32)],
) {
    let mut header = format!("    {:width$} ", "");
    for c in 0..ncols {
        header.push(char::from_digit((c % 10) as u32, 10).unwrap_or('?'));
    }
    let _ = writeln!(out, "{}", header.trim_end());
    for (i, label) in rows.enumerate() {
        let mut line = format!("    {label:width$} ");
        for c in 0..ncols {
            line.push(if entries.contains(&(i as u32, c as u32)) {
                '*'
            } else {
                '.'
            });
        }
        let _ = writeln!(out, "{line}");
    }
}

/// The Cranelift IR of each kernel part's functions.
pub fn ir(set: &KernelSet, ev: &Evaluator, select: Option<&str>) -> String {
    let mut out = String::new();
    let Some(code) = ev.code() else {
        return "no native code: JIT is off\n".to_string();
    };
    for (k, kernel) in set.kernels.iter().enumerate() {
        if selected_rows(kernel, select).is_empty() {
            continue;
        }
        for part in Part::ALL {
            let idx = crate::jit::evaluator::PARTS * k + part as usize;
            let prog = &ev.programs[k][part as usize];
            let _ = writeln!(
                out,
                "; kernel {} {}: {} instructions",
                kernel.name,
                part.name(),
                prog.len()
            );
            for f in code.ir.get(idx).map(Vec::as_slice).unwrap_or(&[]) {
                out.push_str(f);
                out.push('\n');
            }
        }
    }
    out
}

/// The header of the iteration log, IPOPT's columns.
pub const ITER_HEADER: &str =
    "iter    objective    inf_pr   inf_du lg(mu)  ||d||  lg(rg) alpha_du alpha_pr  ls";

/// Iteration log lines under [`ITER_HEADER`].
pub fn iter_log(log: &[crate::solve::IterLog]) -> String {
    let mut out = format!("{ITER_HEADER}\n");
    for l in log {
        out.push_str(&iter_line(l));
        out.push('\n');
    }
    out
}

/// One iteration's log line.
pub fn iter_line(l: &crate::solve::IterLog) -> String {
    let rg = l.lg_rg.map_or("   -  ".to_string(), |r| format!("{r:6.1}"));
    format!(
        "{:4}{} {:13.7e} {:8.2e} {:8.2e} {:5.1} {:8.2e} {} {:8.2e} {:8.2e} {:3}",
        l.iter,
        if l.iter == 0 { ' ' } else { l.tag },
        l.objective,
        l.inf_pr,
        l.inf_du,
        l.lg_mu,
        l.d_norm,
        rg,
        l.alpha_du,
        l.alpha_pr,
        l.ls
    )
}

/// A summary of a static solve for people.
/// The objective as the model states it: the solver minimizes the negated
/// objective of a `maximize` model.
pub(crate) fn model_objective(model: &Model, sol: &crate::solve::Solution) -> f64 {
    match &model.objective {
        Some(o) if o.sense == crate::model::Sense::Maximize => -sol.objective,
        _ => sol.objective,
    }
}

/// A solver's status as people read it: `optimal`, or `max_iterations
/// (iteration limit reached)` where the message says more than the name.
pub fn status_text(sol: &crate::solve::Solution) -> String {
    let name = sol.status.name();
    if sol.message.is_empty() || sol.message == name {
        name.to_string()
    } else {
        format!("{name} ({})", sol.message)
    }
}

/// A result's number with 10 significant digits, positional where that is
/// short (349.61903252, 0.0012), in exponent form where not (1.5e-07).
pub fn number(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let exp = x.abs().log10().floor() as i32;
    if (-4..10).contains(&exp) {
        let decimals = (9 - exp).max(0) as usize;
        let text = format!("{x:.decimals$}");
        if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            text
        }
    } else {
        let text = format!("{x:.9e}");
        match text.split_once('e') {
            Some((m, e)) if m.contains('.') => {
                format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.'))
            }
            _ => text,
        }
    }
}

/// `1 state`, `2 states`.
pub fn count(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

pub fn solve_summary(model: &Model, sol: &crate::solve::Solution) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "status: {}", status_text(sol));
    let _ = writeln!(out, "objective: {}", number(model_objective(model, sol)));
    let _ = writeln!(
        out,
        "iterations: {}, solve time: {:.4} s",
        sol.iterations, sol.seconds
    );
    let _ = writeln!(
        out,
        "constraint violation: {:.2e}, dual infeasibility: {:.2e}",
        sol.constraint_violation, sol.dual_infeasibility
    );
    for ((_, v), x) in model.vars_of(crate::model::VarKind::Decision).zip(&sol.x) {
        let _ = writeln!(out, "  {} = {}", v.name, number(*x));
    }
    out
}

/// `nmpcc solve --json`.
/// What every `solve --json` reports of the solver, static or collocated:
/// status, counts, times, and the factorization's figures.
pub fn solver_json(sol: &crate::solve::Solution, objective: f64) -> serde_json::Value {
    let mut v = serde_json::json!({
        "status": sol.status,
        "message": sol.message,
        "objective": objective,
        "iterations": sol.iterations,
        "solve_seconds": sol.seconds,
        "eval_seconds": sol.eval_seconds,
        "linear_solver_seconds": sol.linear_solver_seconds,
        "constraint_violation": sol.constraint_violation,
        "dual_infeasibility": sol.dual_infeasibility,
        "delayed_pivots": sol.delayed_pivots,
        "objective_scaling": sol.objective_scaling,
        "seconds_by_part": sol.times,
    });
    if let Some(checks) = &sol.inertia_checks {
        v["inertia_checks"] = serde_json::json!(checks);
    }
    v
}

pub fn solve_json(model: &Model, sol: &crate::solve::Solution) -> serde_json::Value {
    let vars: serde_json::Map<String, serde_json::Value> = model
        .vars_of(crate::model::VarKind::Decision)
        .zip(&sol.x)
        .map(|((_, v), x)| (v.name.clone(), serde_json::json!(x)))
        .collect();
    let multipliers: serde_json::Map<String, serde_json::Value> = model
        .constraints
        .iter()
        .zip(&sol.lambda)
        .map(|(c, l)| (c.name.clone(), serde_json::json!(l)))
        .collect();
    let mut v = solver_json(sol, model_objective(model, sol));
    v["variables"] = serde_json::json!(vars);
    v["multipliers"] = serde_json::json!(multipliers);
    v
}

/// The first operation of kernel `k` whose result is NaN or infinite while its
/// operands are finite, at these inputs: `log(cA) with operand(s) -1.2e-3`.
fn first_non_finite_operation(code: &ModelCode, k: usize, inputs: &[f64]) -> Option<String> {
    let ModelCode { model, set, ev } = code;
    let prog = &ev.programs[k][Part::Values as usize];
    let mut values = Vec::new();
    prog.eval_with(
        inputs,
        &[],
        &mut vec![0.0; set.kernels[k].rows.len()],
        &mut values,
    );
    let (i, ins) = prog.instrs.iter().enumerate().find(|(i, ins)| {
        let (a, b) = ins.args();
        !values[*i].is_finite()
            && a.is_none_or(|a| values[a as usize].is_finite())
            && b.is_none_or(|b| values[b as usize].is_finite())
    })?;
    let name = |s: u32| set.layout.name(model, s);
    let text = crate::expr::print::print(
        &set.graph,
        &[("operation".to_string(), prog.nodes[i])],
        &name,
    );
    let (a, b) = ins.args();
    let args: Vec<String> = [a, b]
        .into_iter()
        .flatten()
        .map(|a| format!("{:e}", values[a as usize]))
        .collect();
    Some(format!(
        "{} with operand(s) {}",
        text.lines()
            .last()
            .unwrap_or("")
            .trim_start_matches("operation = "),
        args.join(", ")
    ))
}

/// Where a collocated NLP's functions are not finite, in the model's terms:
/// the model line of each row, the element, collocation point and time, the
/// first operation that went non-finite, and the values of the variables the
/// row uses there.
pub fn non_finite(
    code: &ModelCode,
    sources: &crate::source::Sources,
    problems: &[crate::transcribe::NonFinite],
) -> String {
    let ModelCode { model, set, .. } = code;
    let mut out = String::new();
    // One report per model row: its first point in full, the others counted.
    let mut rows: Vec<(usize, usize)> = problems.iter().map(|p| (p.kernel, p.row)).collect();
    rows.dedup();
    rows.sort_unstable();
    rows.dedup();
    for (kernel_index, row) in rows {
        let at: Vec<&crate::transcribe::NonFinite> = problems
            .iter()
            .filter(|p| p.kernel == kernel_index && p.row == row)
            .collect();
        let p = at[0];
        let kernel = &set.kernels[kernel_index];
        let _ = writeln!(
            out,
            "{}: `{}` is {} at {}",
            sources.location(kernel.row_spans[row]),
            kernel.rows[row],
            p.value,
            place(&p.at)
        );
        if let Some(op) = first_non_finite_operation(code, kernel_index, &p.inputs) {
            let _ = writeln!(out, "  the first non-finite operation: {op}");
        }
        let mut used: Vec<u32> = kernel
            .jac
            .entries
            .iter()
            .filter(|&&(r, _)| r as usize == row)
            .map(|&(_, c)| kernel.columns[c as usize])
            .collect();
        used.dedup();
        let values: Vec<String> = used
            .iter()
            .map(|&s| {
                format!(
                    "{} = {}",
                    set.layout.name(model, s),
                    significant(p.inputs[s as usize])
                )
            })
            .collect();
        if !values.is_empty() {
            let _ = writeln!(out, "  where {}", values.join(", "));
        }
        if at.len() > 1 {
            let _ = writeln!(
                out,
                "  and at {} more point(s), from t = {} to t = {}",
                at.len() - 1,
                significant(at[1].at.time),
                significant(at[at.len() - 1].at.time)
            );
        }
    }
    out
}

/// "element 2, collocation point 1 (t = 0.1333)".
fn place(at: &crate::transcribe::PointWhere) -> String {
    match at.point {
        Some(k) => format!(
            "element {}, collocation point {} (t = {})",
            at.element + 1,
            k + 1,
            significant(at.time)
        ),
        None => format!(
            "the start of element {} (t = {})",
            at.element + 1,
            significant(at.time)
        ),
    }
}

/// A number to 6 significant digits, without trailing zeros.
fn significant(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let digits = 5 - x.abs().log10().floor() as i32;
    if (0..=15).contains(&digits) {
        let s = format!("{:.*}", digits as usize, x);
        let s = if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        };
        s
    } else {
        format!("{x:.5e}")
    }
}

/// Why a static solve failed, in the model's own names and source lines: the
/// constraints with the largest violation, the variables at their bounds, and
/// for NaN or infinity the row and the operation that produced it.
/// Where a problem's returned point is blocked: its most violated rows and
/// the variables sitting on a bound, by the problem's own names (for NLPs
/// whose rows are not a model's constraints, as the steady-state problem's).
pub fn blocking_rows(p: &mut dyn crate::solve::Problem, x: &[f64], count: usize) -> String {
    let (xl, xu, gl, gu) = p.bounds();
    let mut g = vec![0.0; p.m()];
    p.constraints(x, &mut g);
    let mut viol: Vec<(f64, usize)> = g
        .iter()
        .enumerate()
        .map(|(i, &v)| ((gl[i] - v).max(v - gu[i]).max(0.0), i))
        .filter(|(v, _)| *v > 1e-8)
        .collect();
    viol.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut out = String::new();
    if !viol.is_empty() {
        out.push_str("rows with the largest violation:\n");
    }
    for &(v, i) in viol.iter().take(count) {
        let _ = writeln!(
            out,
            "  {} = {} (bounds [{}, {}]), violated by {v:.3e}",
            p.constraint_name(i),
            number(g[i]),
            gl[i],
            gu[i]
        );
    }
    let at_bound: Vec<String> = (0..x.len())
        .filter(|&j| {
            let near = |b: f64| b.is_finite() && (x[j] - b).abs() <= 1e-5 * b.abs().max(1.0);
            near(xl[j]) || near(xu[j])
        })
        .map(|j| format!("{} = {}", p.variable_name(j), number(x[j])))
        .collect();
    if !at_bound.is_empty() {
        let shown = at_bound.len().min(count);
        let _ = writeln!(
            out,
            "variables at a bound: {}{}",
            at_bound[..shown].join(", "),
            if at_bound.len() > shown {
                format!(" and {} more", at_bound.len() - shown)
            } else {
                String::new()
            }
        );
    }
    out
}

pub fn solve_failure(
    code: &ModelCode,
    sources: &crate::source::Sources,
    sol: &crate::solve::Solution,
) -> String {
    let ModelCode { model, set, ev } = code;
    use crate::expr::kernel::KernelKind;
    let mut out = String::new();
    let mut inputs = set.layout.default_inputs(model);
    for ((v, _), x) in model.vars_of(crate::model::VarKind::Decision).zip(&sol.x) {
        inputs[set.layout.var(v) as usize] = *x;
    }
    let mut scratch = Vec::new();
    for (k, kernel) in set.kernels.iter().enumerate() {
        if !matches!(kernel.kind, KernelKind::Constraints | KernelKind::Objective) {
            continue;
        }
        let mut vals = vec![0.0; kernel.rows.len()];
        ev.interpret(k, Part::Values, &inputs, &[], &mut vals, &mut scratch);
        // NaN or infinity: the rows, and the first operation that made one.
        let bad: Vec<usize> = (0..vals.len()).filter(|&i| !vals[i].is_finite()).collect();
        if !bad.is_empty() {
            for &i in bad.iter().take(5) {
                let _ = writeln!(
                    out,
                    "{}: `{}` is {} at the returned point",
                    sources.location(kernel.row_spans[i]),
                    kernel.rows[i],
                    vals[i]
                );
            }
            if let Some(op) = first_non_finite_operation(code, k, &inputs) {
                let _ = writeln!(out, "  the first non-finite operation: {op}");
            }
        }
        if kernel.kind != KernelKind::Constraints {
            continue;
        }
        let mut viol: Vec<(f64, usize)> = model
            .constraints
            .iter()
            .enumerate()
            .map(|(i, c)| ((c.lo - vals[i]).max(vals[i] - c.hi).max(0.0), i))
            .filter(|(v, _)| *v > 1e-6)
            .collect();
        viol.sort_by(|a, b| b.0.total_cmp(&a.0));
        if !viol.is_empty() {
            let _ = writeln!(out, "constraints with the largest violation:");
        }
        for &(v, i) in viol.iter().take(5) {
            let c = &model.constraints[i];
            let _ = writeln!(
                out,
                "  {}: {} = {:.6e}, bounds [{}, {}], violated by {v:.3e}",
                sources.location(c.span),
                c.name,
                vals[i],
                crate::model::display::fmt_num(c.lo),
                crate::model::display::fmt_num(c.hi)
            );
        }
    }
    let at_bounds: Vec<String> = model
        .vars_of(crate::model::VarKind::Decision)
        .zip(&sol.x)
        .filter_map(|((_, v), x)| {
            let tol = |b: f64| 1e-6 * 1f64.max(b.abs());
            let which = if v.lo.is_finite() && (x - v.lo).abs() <= tol(v.lo) {
                Some(("lower", v.lo))
            } else if v.hi.is_finite() && (x - v.hi).abs() <= tol(v.hi) {
                Some(("upper", v.hi))
            } else {
                None
            };
            which.map(|(w, b)| {
                format!(
                    "  {}: {} = {x:.6e} at its {w} bound {b}",
                    sources.location(v.span),
                    v.name
                )
            })
        })
        .collect();
    if !at_bounds.is_empty() {
        let _ = writeln!(out, "variables at their bounds:");
        for line in at_bounds.iter().take(10) {
            let _ = writeln!(out, "{line}");
        }
    }
    out
}

/// A predicted trajectory as CSV: time, states (at element ends), controls (of
/// the element that starts at that time; empty at the horizon's end).
/// A CSV field, quoted (RFC 4180) when it holds a comma, a quote or a line
/// break: indexed names such as `col1.x[4,B]` do.
pub(crate) fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The fields of one CSV line, quotes honored, each trimmed.
pub(crate) fn csv_split(line: &str) -> Vec<String> {
    let mut fields = Vec::new();
    let mut field = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => fields.push(std::mem::take(&mut field).trim().to_string()),
            _ => field.push(c),
        }
    }
    fields.push(field.trim().to_string());
    fields
}

/// A static NLP's solution, one variable a row: its name, value and bound
/// multipliers.
pub fn static_solution_csv(p: &dyn crate::solve::Problem, sol: &crate::solve::Solution) -> String {
    let mut out = String::from("variable,value,z_lower,z_upper\n");
    for (j, x) in sol.x.iter().enumerate() {
        let z = |v: &[f64]| v.get(j).copied().unwrap_or(0.0);
        out.push_str(&format!(
            "{},{x:e},{:e},{:e}\n",
            csv_field(&p.variable_name(j)),
            z(&sol.z_lower),
            z(&sol.z_upper)
        ));
    }
    out
}

pub fn trajectory_csv(
    state_names: &[String],
    control_names: &[String],
    states: &[(f64, Vec<f64>)],
    controls: &[Vec<f64>],
) -> String {
    let mut out = String::from("time");
    for n in state_names.iter().chain(control_names) {
        out.push(',');
        out.push_str(&csv_field(n));
    }
    out.push('\n');
    for (k, (t, x)) in states.iter().enumerate() {
        let _ = write!(out, "{t}");
        for v in x {
            let _ = write!(out, ",{v}");
        }
        for c in 0..control_names.len() {
            match controls.get(k) {
                Some(u) => {
                    let _ = write!(out, ",{}", u[c]);
                }
                None => out.push(','),
            }
        }
        out.push('\n');
    }
    out
}

pub fn trajectory_json(
    state_names: &[String],
    control_names: &[String],
    states: &[(f64, Vec<f64>)],
    controls: &[Vec<f64>],
) -> serde_json::Value {
    let time: Vec<f64> = states.iter().map(|(t, _)| *t).collect();
    let mut st = serde_json::Map::new();
    for (i, n) in state_names.iter().enumerate() {
        st.insert(
            n.clone(),
            serde_json::json!(states.iter().map(|(_, x)| x[i]).collect::<Vec<_>>()),
        );
    }
    let mut ct = serde_json::Map::new();
    for (i, n) in control_names.iter().enumerate() {
        ct.insert(
            n.clone(),
            serde_json::json!(controls.iter().map(|u| u[i]).collect::<Vec<_>>()),
        );
    }
    serde_json::json!({"time": time, "states": st, "controls": ct})
}

/// A table of inputs over time: `time,NAME,...` rows.
pub struct ControlsTable {
    pub names: Vec<String>,
    pub times: Vec<f64>,
    pub values: Vec<Vec<f64>>,
}

/// Read a controls CSV; errors name the line.
pub fn read_controls_csv(text: &str) -> Result<ControlsTable, String> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().ok_or("the file is empty")?;
    let cols: Vec<String> = csv_split(header);
    if cols.first().map(String::as_str) != Some("time") || cols.len() < 2 {
        return Err("line 1: the header must be `time,NAME,...`".into());
    }
    let mut t = ControlsTable {
        names: cols[1..].to_vec(),
        times: Vec::new(),
        values: Vec::new(),
    };
    for (i, line) in lines {
        let fields = csv_split(line);
        if fields.len() != cols.len() {
            return Err(format!(
                "line {}: {} fields, the header has {}",
                i + 1,
                fields.len(),
                cols.len()
            ));
        }
        let nums: Result<Vec<f64>, _> = fields.iter().map(|f| f.parse::<f64>()).collect();
        let nums = nums.map_err(|_| format!("line {}: not all fields are numbers", i + 1))?;
        t.times.push(nums[0]);
        t.values.push(nums[1..].to_vec());
    }
    if t.times.is_empty() {
        return Err("no rows after the header".into());
    }
    Ok(t)
}

#[cfg(test)]
mod csv_tests {
    use super::{csv_field, csv_split};

    #[test]
    fn indexed_names_survive_a_round_trip() {
        let names = ["time", "col1.x[4,B]", "say \"hi\"", "q"];
        let line: Vec<String> = names.iter().map(|n| csv_field(n)).collect();
        let line = line.join(",");
        assert_eq!(line, "time,\"col1.x[4,B]\",\"say \"\"hi\"\"\",q");
        assert_eq!(csv_split(&line), names);
        assert_eq!(csv_split(" 1, 2 ,3"), ["1", "2", "3"]);
    }
}

#[cfg(test)]
mod tests {
    use super::number;

    #[test]
    fn numbers_have_ten_significant_digits_and_no_exponent_where_short() {
        assert_eq!(number(349.619032524), "349.6190325");
        assert_eq!(number(-1.04356076481), "-1.043560765");
        assert_eq!(number(0.0), "0");
        assert_eq!(number(1.0), "1");
        assert_eq!(number(0.00123), "0.00123");
        assert_eq!(number(1.5e-7), "1.5e-7");
        assert_eq!(number(2.5e12), "2.5e12");
        assert_eq!(number(123456789.0), "123456789");
        assert_eq!(number(f64::NAN), "NaN");
    }
}

/// `nmpcc check`'s line for a model that checked: its sizes and warnings.
pub fn check_line(path: &str, model: &Model, s: &crate::model::Summary, warnings: usize) -> String {
    let what = if model.is_static_nlp() {
        format!(
            "{}, {}",
            count(s.variables, "variable", "variables"),
            count(s.constraints, "constraint", "constraints")
        )
    } else {
        [
            count(s.states, "state", "states"),
            count(s.algebraics, "algebraic", "algebraics"),
            count(s.controls, "control", "controls"),
            count(s.disturbances, "disturbance", "disturbances"),
            count(s.equations, "equation", "equations"),
        ]
        .join(", ")
    };
    let warn = if warnings > 0 {
        format!(", {warnings} warning(s)")
    } else {
        String::new()
    };
    format!(
        "ok {path}: model {}: {what}; {}, {}{warn}",
        s.model,
        count(s.parameters, "parameter", "parameters"),
        count(s.scenarios.len(), "scenario", "scenarios")
    )
}

/// `nmpcc solve --scenario`'s text: status, objective, iterations and times,
/// and the NLP's sizes.
pub fn scenario_solution_text(
    sol: &crate::solve::Solution,
    s: &crate::transcribe::NlpSizes,
) -> String {
    format!(
        "status: {}\nobjective: {}\niterations: {}, solve time: {:.4} s ({:.4} s in functions and derivatives, {:.4} s in the linear solver)\nNLP: {} variables, {} equality and {} inequality constraints\n",
        status_text(sol),
        number(sol.objective),
        sol.iterations,
        sol.seconds,
        sol.eval_seconds,
        sol.linear_solver_seconds,
        s.variables,
        s.equality_constraints,
        s.inequality_constraints
    )
}

/// `nmpcc regularize`'s text: the weights per variable and a `cost` line to
/// paste into the model (weights of the states and controls; algebraics, if
/// any, are listed but left out of the line).
pub fn regularization_text(
    model: &Model,
    r: &crate::control::regularize::Regularization,
    cost_name: &str,
) -> String {
    use crate::model::display::{fmt_name, fmt_num};
    let space = match r.space {
        crate::control::regularize::Space::Reduced => "states and controls, algebraics eliminated",
        crate::control::regularize::Space::Full => "states, algebraics and controls",
    };
    let mut out = format!(
        "Gershgorin weights at the economic steady state{} ({space}; margin {}):\n",
        if r.points > 1 {
            format!(" and {} more points, the largest", r.points - 1)
        } else {
            String::new()
        },
        fmt_num(r.margin)
    );
    // Six digits: the weights come from a solve at tolerance 1e-8.
    let short = |x: f64| fmt_num(format!("{x:.6}").parse().unwrap_or(x));
    let mut terms = Vec::new();
    let mut algebraic = false;
    for ((name, w), x) in r.names.iter().zip(&r.weights).zip(&r.values) {
        let (w, x) = (short(*w), short(*x));
        let _ = writeln!(out, "  {name:<24} w = {w:<12} (steady state {x})");
        algebraic |= model
            .var_by_name(name)
            .is_some_and(|v| model.var(v).kind == crate::model::VarKind::Algebraic);
        // The flat name is the variable's reference as written
        // (`col1.x[1,A]`: instance, variable, indices), not a quoted name.
        terms.push(format!("{w}*({name} - ss({name}))^2"));
    }
    if algebraic {
        out.push_str("# with algebraic variables: use it with `stage_cost = quadrature`\n");
    }
    // Four terms a line: a train's 254 stay readable when pasted.
    let lines: Vec<String> = terms.chunks(4).map(|c| c.join(" + ")).collect();
    let _ = writeln!(
        out,
        "cost {} = {}",
        fmt_name(cost_name),
        lines.join(" +\n    ")
    );
    out
}

/// `nmpcc steady --json` (and Python's `steady`): status, objective,
/// iterations, every variable's value by name and the declared units.
pub fn steady_json(
    model: &Model,
    sol: &crate::solve::Solution,
    values: &[f64],
) -> serde_json::Value {
    let vals: serde_json::Map<String, serde_json::Value> = model
        .vars
        .iter()
        .zip(values)
        .map(|(v, x)| (v.name.clone(), serde_json::json!(x)))
        .collect();
    let units: serde_json::Map<String, serde_json::Value> = model
        .vars
        .iter()
        .filter_map(|v| {
            v.unit
                .as_ref()
                .map(|u| (v.name.clone(), serde_json::json!(u)))
        })
        .collect();
    serde_json::json!({"status": sol.status, "objective": sol.objective, "iterations": sol.iterations, "values": vals, "units": units})
}

/// `nmpcc solve --scenario S --json` (and Python's `solve`): the solver's
/// result, the NLP's sizes and the predicted trajectory by name.
pub fn scenario_solution_json(
    nlp: &crate::transcribe::CollocatedNlp,
    sol: &crate::solve::Solution,
) -> serde_json::Value {
    let (states, controls) = nlp.trajectory(&sol.x);
    let (state_names, control_names) = (nlp.state_names(), nlp.control_names());
    let mut v = solver_json(sol, sol.objective);
    v["nlp"] = serde_json::json!(nlp.sizes());
    v["trajectory"] = trajectory_json(&state_names, &control_names, &states, &controls);
    v
}
