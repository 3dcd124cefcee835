//! The plant alone under a schedule of inputs (`nmpcc simulate --open-loop`):
//! each row of controls and disturbances holds until the next row's time.

use super::plant::{Plant, PlantOptions};
use crate::jit::ModelCode;
use crate::model::{VarId, VarKind};

/// Why an open-loop run stopped.
#[derive(Debug, Clone, PartialEq)]
pub enum OpenLoopError {
    /// A name that is not a control or disturbance of the model.
    NotAnInput(String),
    /// One row gives no interval length.
    SingleRow,
    /// Row `row` (0-based) does not come after the one before.
    TimesNotIncreasing { row: usize },
    /// The plant simulator failed on the interval starting at `time`.
    Plant { time: f64, message: String },
}

impl std::fmt::Display for OpenLoopError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            OpenLoopError::NotAnInput(name) => {
                write!(f, "`{name}` is not a control or disturbance of the model")
            }
            OpenLoopError::SingleRow => {
                f.write_str("one row gives no interval length; add a second row")
            }
            OpenLoopError::TimesNotIncreasing { row } => {
                write!(f, "times must increase (row {})", row + 1)
            }
            OpenLoopError::Plant { time, message } => write!(f, "at t = {time}: {message}"),
        }
    }
}

/// The model's controls and disturbances named in `names`, in that order.
pub fn input_ids(code: &ModelCode, names: &[String]) -> Result<Vec<VarId>, OpenLoopError> {
    let m = &code.model;
    names
        .iter()
        .map(|name| {
            m.var_by_name(name)
                .filter(|v| matches!(m.var(*v).kind, VarKind::Control | VarKind::Disturbance))
                .ok_or_else(|| OpenLoopError::NotAnInput(name.clone()))
        })
        .collect()
}

/// Simulate from the states `x0` under `values[k]` of `inputs` from
/// `times[k]` on; the last row lasts as long as the one before. Inputs not
/// named hold their `init` values. Returns the states at every row's time
/// and at the end.
pub fn simulate(
    code: &ModelCode,
    x0: Vec<f64>,
    inputs: &[VarId],
    times: &[f64],
    values: &[Vec<f64>],
) -> Result<Vec<(f64, Vec<f64>)>, OpenLoopError> {
    let m = &code.model;
    let mut plant = Plant::new(code).map_err(|e| OpenLoopError::Plant {
        time: times.first().copied().unwrap_or(0.0),
        message: e.0,
    })?;
    for (v, var) in m.vars.iter().enumerate() {
        if matches!(var.kind, VarKind::Control | VarKind::Disturbance) {
            plant.set_input(VarId(v as u32), var.init.unwrap_or(0.0));
        }
    }
    let mut z: Vec<f64> = m
        .vars_of(VarKind::Algebraic)
        .map(|(_, v)| v.init.unwrap_or(0.0))
        .collect();
    let mut x = x0;
    let mut out = Vec::with_capacity(times.len() + 1);
    if let Some(t0) = times.first() {
        out.push((*t0, x.clone()));
    }
    for k in 0..times.len() {
        let h = match times.get(k + 1) {
            Some(t1) => t1 - times[k],
            None if k > 0 => times[k] - times[k - 1],
            None => return Err(OpenLoopError::SingleRow),
        };
        if h.is_nan() || h <= 0.0 {
            return Err(OpenLoopError::TimesNotIncreasing { row: k + 1 });
        }
        for (v, val) in inputs.iter().zip(&values[k]) {
            plant.set_input(*v, *val);
        }
        let step = plant
            .integrate(&x, &z, h, &PlantOptions::default())
            .map_err(|e| OpenLoopError::Plant {
                time: times[k],
                message: e.to_string(),
            })?;
        x = step.x;
        z = step.z;
        out.push((times[k] + h, x.clone()));
    }
    Ok(out)
}
