//! `nmpcc eval`: every kernel's values and derivatives at a point given by name.
//!
//! The point is a JSON object: variable names (`cA`, `col1.x[3,A]`), `der(NAME)`
//! for state derivatives, `ss(NAME)` for setpoints, optional parameter names (to
//! override their values) and an optional `"lambda": {ROW: multiplier}` for the
//! Hessians (1 for every row not given). Every variable, derivative and setpoint
//! that a kernel uses must be given; unknown names are errors.

use crate::expr::kernel::Slot;
use crate::expr::tape::Instr;
use crate::jit::evaluator::{Evaluator, Part};
use crate::jit::ModelCode;
use crate::lang::diag::closest;
use serde::Serialize;
use std::collections::{BTreeSet, HashMap};
use std::fmt::Write;

#[derive(Debug, Clone, Serialize)]
pub struct Entry {
    pub row: String,
    pub column: String,
    pub value: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct KernelReport {
    pub name: String,
    pub values: Vec<(String, f64)>,
    pub jacobian: Vec<Entry>,
    pub jacobian_p: Vec<Entry>,
    /// Lower triangle of the Hessian of `sum lambda_i row_i`.
    pub hessian: Vec<Entry>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub jit: bool,
    pub kernels: Vec<KernelReport>,
}

/// The input slots any kernel reads.
fn used_slots(ev: &Evaluator) -> BTreeSet<u32> {
    ev.programs
        .iter()
        .flat_map(|p| p.iter())
        .flat_map(|p| p.instrs.iter())
        .filter_map(|i| match i {
            Instr::Input(s) => Some(*s),
            _ => None,
        })
        .collect()
}

/// Read a point: the input vector and the multiplier of each row by name.
pub fn parse_point(
    code: &ModelCode,
    point: &serde_json::Value,
) -> Result<(Vec<f64>, HashMap<String, f64>), String> {
    let ModelCode { model, set, ev } = code;
    let obj = point
        .as_object()
        .ok_or("the point must be a JSON object of names to numbers")?;
    let layout = &set.layout;
    let mut by_name: HashMap<String, u32> = HashMap::new();
    for s in 0..layout.n_slots() as u32 {
        by_name.insert(layout.name(model, s), s);
    }
    let mut inputs = layout.default_inputs(model);
    let mut given: BTreeSet<u32> = BTreeSet::new();
    let mut lambda = HashMap::new();
    let rows: BTreeSet<&str> = set
        .kernels
        .iter()
        .flat_map(|k| k.rows.iter().map(String::as_str))
        .collect();
    for (key, value) in obj {
        if key == "lambda" {
            let l = value
                .as_object()
                .ok_or("`lambda` must be an object of row names to numbers")?;
            for (row, v) in l {
                if !rows.contains(row.as_str()) {
                    let mut msg =
                        format!("`lambda`: no equation, cost or constraint is named `{row}`");
                    if let Some(c) = closest(row, rows.iter().copied()) {
                        let _ = write!(msg, "; did you mean `{c}`?");
                    }
                    return Err(msg);
                }
                let x = v
                    .as_f64()
                    .ok_or_else(|| format!("`lambda`.`{row}` must be a number"))?;
                lambda.insert(row.clone(), x);
            }
            continue;
        }
        let Some(&slot) = by_name.get(key.as_str()) else {
            let mut msg = format!("the point names `{key}`, which is not a variable, derivative, setpoint or parameter of the model");
            if let Some(c) = closest(key, by_name.keys().map(String::as_str)) {
                let _ = write!(msg, "; did you mean `{c}`?");
            }
            return Err(msg);
        };
        let x = value
            .as_f64()
            .ok_or_else(|| format!("the value of `{key}` must be a number"))?;
        inputs[slot as usize] = x;
        given.insert(slot);
    }
    let missing: Vec<String> = used_slots(ev)
        .into_iter()
        .filter(|s| !given.contains(s) && !matches!(layout.slot(*s), Slot::Param(_)))
        .map(|s| layout.name(model, s))
        .collect();
    if !missing.is_empty() {
        let shown: Vec<&str> = missing.iter().take(10).map(String::as_str).collect();
        let more = if missing.len() > 10 {
            format!(" and {} more", missing.len() - 10)
        } else {
            String::new()
        };
        return Err(format!(
            "the point does not give {} value(s) the model needs: {}{more}",
            missing.len(),
            shown.join(", ")
        ));
    }
    Ok((inputs, lambda))
}

pub fn evaluate(code: &ModelCode, inputs: &[f64], lambda: &HashMap<String, f64>) -> Report {
    let ModelCode { model, set, ev } = code;
    let name = |s: u32| set.layout.name(model, s);
    let mut scratch = Vec::new();
    let mut kernels = Vec::new();
    for (k, kernel) in set.kernels.iter().enumerate() {
        let lam: Vec<f64> = kernel
            .rows
            .iter()
            .map(|r| lambda.get(r).copied().unwrap_or(1.0))
            .collect();
        let run = |part: Part, n: usize, scratch: &mut Vec<f64>| {
            let mut out = vec![0.0; n];
            ev.eval(k, part, inputs, &lam, &mut out, scratch);
            out
        };
        let values = run(Part::Values, kernel.rows.len(), &mut scratch);
        let jac = run(Part::Jac, kernel.jac.nnz(), &mut scratch);
        let jac_p = run(Part::JacP, kernel.jac_p.nnz(), &mut scratch);
        let hess = run(Part::Hess, kernel.hess.nnz(), &mut scratch);
        let col = |c: u32| name(kernel.columns[c as usize]);
        kernels.push(KernelReport {
            name: kernel.name.clone(),
            values: kernel.rows.iter().cloned().zip(values).collect(),
            jacobian: kernel
                .jac
                .entries
                .iter()
                .zip(jac)
                .map(|(&(r, c), value)| Entry {
                    row: kernel.rows[r as usize].clone(),
                    column: col(c),
                    value,
                })
                .collect(),
            jacobian_p: kernel
                .jac_p
                .entries
                .iter()
                .zip(jac_p)
                .map(|(&(r, c), value)| Entry {
                    row: kernel.rows[r as usize].clone(),
                    column: name(kernel.param_columns[c as usize]),
                    value,
                })
                .collect(),
            hessian: kernel
                .hess
                .entries
                .iter()
                .zip(hess)
                .map(|(&(r, c), value)| Entry {
                    row: col(r),
                    column: col(c),
                    value,
                })
                .collect(),
        });
    }
    Report {
        jit: ev.is_jit(),
        kernels,
    }
}

pub fn render(report: &Report) -> String {
    let mut out = String::new();
    for k in &report.kernels {
        let _ = writeln!(out, "kernel {}", k.name);
        let _ = writeln!(out, "  values");
        for (r, v) in &k.values {
            let _ = writeln!(out, "    {r} = {v:e}");
        }
        for (title, entries) in [
            ("jacobian (d row / d column)", &k.jacobian),
            ("jacobian w.r.t. disturbances and parameters", &k.jacobian_p),
            ("hessian of lambda' rows (lower triangle)", &k.hessian),
        ] {
            if entries.is_empty() {
                continue;
            }
            let _ = writeln!(out, "  {title}");
            for e in entries {
                let _ = writeln!(out, "    [{}, {}] = {:e}", e.row, e.column, e.value);
            }
        }
    }
    out
}
