//! "Sufficient" regularization weights for eNMPC-reg (thesis 5.3): diagonal
//! weights W that make the rotated stage cost's Hessian ∇²(L_ec + νᵀF) + W
//! positive definite at the economic steady state, by the Gershgorin circle
//! theorem: w_i = Σ_{j≠i} |H_ij| − H_ii + margin where that is positive, the
//! margin otherwise. ν are the multipliers of the steady-state problem (5.1).
//!
//! The thesis takes its weights from the literature ([84], [87]); at the
//! periodic CSTR's steady state this construction gives them exactly (1.01,
//! 0.01, 1.01 for c_A, c_B, q).

use crate::expr::kernel::KernelId;
use crate::jit::ModelCode;
use crate::solve::{self, Problem};
use crate::transcribe::steady::SteadyNlp;
use crate::Error;
use serde::Serialize;

/// The weights, per steady-state variable (states, algebraics, controls).
#[derive(Debug, Clone, Serialize)]
pub struct Regularization {
    pub names: Vec<String>,
    /// The economic steady state.
    pub values: Vec<f64>,
    /// Gershgorin weights w_i.
    pub weights: Vec<f64>,
    /// The rotated stage cost's Hessian at the steady state (dense, rows).
    pub hessian: Vec<Vec<f64>>,
    pub margin: f64,
}

/// The weights at the optimum of `cost` at steady state (with the model's
/// `init` values as the guess).
pub fn sufficient_weights(
    code: &ModelCode,
    cost: KernelId,
    margin: f64,
) -> Result<Regularization, Error> {
    let model = &code.model;
    let guess: Vec<f64> = model.vars.iter().map(|v| v.init.unwrap_or(0.0)).collect();
    let mut nlp = SteadyNlp::new(code, Some(cost), &[], &guess)
        .ok_or_else(|| Error::new("the model has no DAE equations"))?;
    let sol = solve::solve(&mut nlp, &solve::Options::default(), None);
    if !sol.status.is_success() {
        return Err(Error::new(format!(
            "the economic steady-state problem failed: {} ({})",
            sol.status.name(),
            sol.message
        )));
    }
    let n = nlp.n();
    let pattern = nlp.hessian_structure();
    let mut values = vec![0.0; pattern.len()];
    nlp.hessian(&sol.x, 1.0, &sol.lambda, &mut values);
    let mut h = vec![vec![0.0; n]; n];
    for (&(r, c), v) in pattern.iter().zip(&values) {
        h[r][c] += v;
        if r != c {
            h[c][r] += v;
        }
    }
    let weights = (0..n)
        .map(|i| {
            let off: f64 = (0..n).filter(|&j| j != i).map(|j| h[i][j].abs()).sum();
            (off - h[i][i]).max(0.0) + margin
        })
        .collect();
    Ok(Regularization {
        names: (0..n).map(|j| nlp.variable_name(j)).collect(),
        values: sol.x.clone(),
        weights,
        hessian: h,
        margin,
    })
}
