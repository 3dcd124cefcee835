//! The KKT matrix at a solution, factored and kept after the solve: the
//! sensitivity step of sIPOPT (thesis 6.6-6.9) for a parameter change known
//! only later. Adaptive horizons need it so: the direction Δp = x_{k+1} − x_k
//! is the plant's next state, measured after the control is applied, while
//! the factorization is the solve's.
//!
//! Invariant: the factorization, the scaling and the parameter derivatives
//! are those of one solution; nothing here evaluates the problem again.

use super::kkt::Kkt;
use crate::solve::problem::ParamDerivatives;
use std::time::Instant;

/// The factored KKT system at a solution and the parameter derivatives there.
pub struct ParametricStep {
    pub(super) kkt: Kkt,
    pub(super) n: usize,
    pub(super) nw: usize,
    pub(super) m: usize,
    pub(super) n_params: usize,
    pub(super) con_scale: Vec<f64>,
    pub(super) obj_scale: f64,
    /// d(∇L)/dp and dg/dp at the solution, in the solver's units (user
    /// scale factors applied).
    pub(super) derivatives: ParamDerivatives,
    /// The user scale factors D_x, D_g, when the solver saw the problem
    /// through them: steps are turned back into the problem's units.
    pub(super) user_scaling: Option<(Vec<f64>, Vec<f64>)>,
    /// The factorization at the solution (it is not the last iteration's,
    /// whose matrix was at the previous iterate).
    pub factor_seconds: f64,
}

/// The first-order change of a solution for a change of its parameters.
#[derive(Debug, Clone)]
pub struct ParametricChange {
    pub dx: Vec<f64>,
    pub dlambda: Vec<f64>,
    /// The backsolve (and its refinement).
    pub seconds: f64,
}

/// d x_r / d p for a few primal variables r and every parameter, in the
/// problem's units: what a correction known to need only those variables
/// (a controller's first move) computes before its parameter change is
/// known, so that applying it is a product, not a backsolve.
#[derive(Debug, Clone)]
pub struct RowSensitivity {
    /// rows × n_params, row-major.
    matrix: Vec<f64>,
    rows: usize,
    n_params: usize,
    /// The backsolves that built it.
    pub seconds: f64,
}

impl RowSensitivity {
    /// The rows' first-order change for `dp`; None when its length is wrong.
    pub fn apply(&self, dp: &[f64]) -> Option<Vec<f64>> {
        if dp.len() != self.n_params {
            return None;
        }
        if self.n_params == 0 {
            return Some(vec![0.0; self.rows]);
        }
        let change = self.matrix.chunks_exact(self.n_params);
        Some(
            change
                .map(|row| row.iter().zip(dp).map(|(s, d)| s * d).sum())
                .collect(),
        )
    }
}

impl std::fmt::Debug for ParametricStep {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ParametricStep")
            .field("n", &self.n)
            .field("m", &self.m)
            .field("n_params", &self.n_params)
            .field("factor_seconds", &self.factor_seconds)
            .finish()
    }
}

impl ParametricStep {
    pub fn n_params(&self) -> usize {
        self.n_params
    }

    pub(crate) fn set_user_scaling(&mut self, dx: Vec<f64>, dg: Vec<f64>) {
        self.user_scaling = Some((dx, dg));
    }

    /// K ds = −(∂φ/∂p) dp, one backsolve: the solution's first-order change
    /// (primal variables and constraint multipliers) for the parameter
    /// change `dp`. Bound multipliers enter through Σ, which at convergence
    /// holds active bounds fixed to first order (no active-set change, as
    /// sIPOPT). None when `dp` has the wrong length.
    pub fn step(&mut self, dp: &[f64]) -> Option<ParametricChange> {
        self.step_refined(dp, 3)
    }

    /// [`step`](Self::step) with at most `refine` steps of iterative
    /// refinement after the backsolve (0: one backsolve and one residual).
    /// A first-order correction applied within the sampling instant needs no
    /// more accuracy than its own O(|dp|²) error, and on a large KKT matrix
    /// each refinement step costs another backsolve.
    pub fn step_refined(&mut self, dp: &[f64], refine: usize) -> Option<ParametricChange> {
        if dp.len() != self.n_params {
            return None;
        }
        let clock = Instant::now();
        let (n, nw, m) = (self.n, self.nw, self.m);
        let mut rhs = vec![0.0; nw + m];
        for &(j, k, v) in &self.derivatives.mixed {
            rhs[j] -= v * dp[k];
        }
        for &(i, k, v) in &self.derivatives.jacobian {
            rhs[nw + i] -= self.con_scale[i] * v * dp[k];
        }
        self.kkt.ldlt.solve(&mut rhs, refine);
        let mut dx = rhs[..n].to_vec();
        let mut dlambda: Vec<f64> = (0..m)
            .map(|i| rhs[nw + i] * self.con_scale[i] / self.obj_scale)
            .collect();
        if let Some((sx, sg)) = &self.user_scaling {
            for (v, d) in dx.iter_mut().zip(sx) {
                *v /= d;
            }
            for (v, d) in dlambda.iter_mut().zip(sg) {
                *v *= d;
            }
        }
        Some(ParametricChange {
            dx,
            dlambda,
            seconds: clock.elapsed().as_secs_f64(),
        })
    }

    /// The sensitivity of the primal variables `rows` to every parameter,
    /// by one backsolve per row rather than one per parameter: K is
    /// symmetric, so row r of K⁻¹B is (K⁻¹e_r)ᵀB. A controller's first move
    /// has a few controls and hundreds of state parameters. Each backsolve
    /// is refined as [`step`](Self::step)'s: the matrix is built before the
    /// measurement, when time is not short. None when a row is out of range.
    pub fn primal_rows(&mut self, rows: &[usize]) -> Option<RowSensitivity> {
        if rows.iter().any(|&r| r >= self.n) {
            return None;
        }
        let clock = Instant::now();
        let (nw, m, np) = (self.nw, self.m, self.n_params);
        let mut matrix = vec![0.0; rows.len() * np];
        let mut w = vec![0.0; nw + m];
        for (row, &r) in matrix.chunks_exact_mut(np.max(1)).zip(rows) {
            // (np = 0: no chunks, nothing to solve.)
            w.fill(0.0);
            w[r] = 1.0;
            self.kkt.ldlt.solve(&mut w, 3);
            for &(j, k, v) in &self.derivatives.mixed {
                row[k] -= w[j] * v;
            }
            for &(i, k, v) in &self.derivatives.jacobian {
                row[k] -= w[nw + i] * self.con_scale[i] * v;
            }
            if let Some((sx, _)) = &self.user_scaling {
                for value in row.iter_mut() {
                    *value /= sx[r];
                }
            }
        }
        Some(RowSensitivity {
            matrix,
            rows: rows.len(),
            n_params: np,
            seconds: clock.elapsed().as_secs_f64(),
        })
    }
}
