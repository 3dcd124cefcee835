//! The interface between NLPs and the solver (the static NLPs of the language
//! implement it in `transcribe::static_nlp`, as the collocated and steady-state
//! problems do in `transcribe`).
//!
//! An NLP is `min f(x)  s.t.  g_L <= g(x) <= g_U,  x_L <= x <= x_U` with sparse
//! first derivatives and the sparse lower triangle of the Hessian of the
//! Lagrangian `sigma f + lambda' g`. The collocated optimal-control problems
//! implement the same trait.

use super::ipm::KktCache;

/// Sparse derivatives with respect to parameters.
#[derive(Debug, Clone, Default)]
pub struct ParamDerivatives {
    pub mixed: Vec<(usize, usize, f64)>,
    pub jacobian: Vec<(usize, usize, f64)>,
}

pub trait Problem {
    fn n(&self) -> usize;
    fn m(&self) -> usize;
    /// (x_L, x_U, g_L, g_U); infinite entries mean no bound.
    fn bounds(&self) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>);
    fn initial_point(&self) -> Vec<f64>;
    fn objective(&mut self, x: &[f64]) -> f64;
    fn gradient(&mut self, x: &[f64], g: &mut [f64]);
    fn constraints(&mut self, x: &[f64], c: &mut [f64]);
    /// (row, column) of each Jacobian entry.
    fn jacobian_structure(&self) -> Vec<(usize, usize)>;
    fn jacobian(&mut self, x: &[f64], values: &mut [f64]);
    /// (row, column) with row >= column of each entry of the Hessian's lower triangle.
    fn hessian_structure(&self) -> Vec<(usize, usize)>;
    /// Lower Hessian of `sigma f + lambda' g`.
    fn hessian(&mut self, x: &[f64], sigma: f64, lambda: &[f64], values: &mut [f64]);
    /// Parameters the solution's sensitivity can be asked for.
    fn n_params(&self) -> usize {
        0
    }
    /// At x: `(x index, parameter, d2(sigma f + lambda' g)/dx dp)` and
    /// `(row, parameter, dg/dp)` entries (thesis eqs. 6.6-6.8 need both).
    fn parameter_derivatives(
        &mut self,
        _x: &[f64],
        _sigma: f64,
        _lambda: &[f64],
    ) -> ParamDerivatives {
        ParamDerivatives::default()
    }
    fn param_name(&self, _k: usize) -> String {
        String::new()
    }
    /// Names of variables and constraints, for reports.
    fn variable_name(&self, _j: usize) -> String {
        String::new()
    }
    fn constraint_name(&self, _i: usize) -> String {
        String::new()
    }
    /// Variables whose bounds must not be relaxed (IPOPT's bound_relax_factor):
    /// elastic slacks of soft constraints. A slack's bound relaxed by 1e-8 lets
    /// it go negative and gain ρ·1e-8 — with the thesis's ρ = 1e8 a whole unit of
    /// objective per slack, which distorts the problem.
    fn exact_bound(&self, _j: usize) -> bool {
        false
    }
    /// Inequality rows whose bounds must not be relaxed, for the same reason:
    /// rows an elastic slack absorbs (soft constraints, a soft terminal
    /// region), where a relaxed bound is a saving of ρ·1e-8 in the objective.
    fn exact_row(&self, _i: usize) -> bool {
        false
    }
    /// The problem's own scale factors `(x, g)`, as AMPL's `scaling_factor`
    /// suffix means them: the solver works with `x_j * x[j]` and
    /// `g_i(x) * g[i]`. None: no factors given (all 1).
    fn user_scaling(&self) -> Option<(Vec<f64>, Vec<f64>)> {
        None
    }
    /// Called with every accepted iterate; `true` ends the solve there with
    /// status `Stopped` (the restoration phase stops this way once the regular
    /// phase's filter accepts its point).
    fn stop_at(&mut self, _x: &[f64]) -> bool {
        false
    }
    /// Where the solver keeps the KKT pattern's symbolic analysis and
    /// buffers from one solve of this problem to the next (None: every solve
    /// analyses afresh). An NLP solved again and again (a closed loop's)
    /// holds one.
    fn kkt_cache(&mut self) -> Option<&mut KktCache> {
        None
    }
}
