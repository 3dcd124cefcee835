//! A problem seen through its user scale factors (the `scale` of a model's
//! variables, equations and constraints; AMPL's `scaling_factor` suffix):
//! the solver works with x̃ = D_x x and g̃ = D_g g, and its answer is turned
//! back into the problem's own units.
//!
//! Invariant: every quantity crosses the boundary once, transformed by the
//! chain rule — gradients and Jacobian columns divided by D_x, rows and their
//! multipliers' duals by D_g, Hessian entries by D_x on both sides, bound
//! multipliers by D_x (∇_x̃ f = D_x⁻¹ ∇_x f = z̃, so z = D_x z̃).

use super::ipm::{Sensitivity, Solution, WarmStart};
use super::problem::{ParamDerivatives, Problem};

pub(crate) struct UserScaled<'p, P: Problem + ?Sized> {
    inner: &'p mut P,
    dx: Vec<f64>,
    dg: Vec<f64>,
    jac_struct: Vec<(usize, usize)>,
    hess_struct: Vec<(usize, usize)>,
    x: Vec<f64>,
    lambda: Vec<f64>,
}

impl<'p, P: Problem + ?Sized> UserScaled<'p, P> {
    pub fn new(inner: &'p mut P, dx: Vec<f64>, dg: Vec<f64>) -> UserScaled<'p, P> {
        let jac_struct = inner.jacobian_structure();
        let hess_struct = inner.hessian_structure();
        UserScaled {
            inner,
            dx,
            dg,
            jac_struct,
            hess_struct,
            x: Vec::new(),
            lambda: Vec::new(),
        }
    }

    /// x = x̃ / D_x, into the buffer.
    fn unscale(&mut self, xs: &[f64]) {
        self.x.clear();
        self.x.extend(xs.iter().zip(&self.dx).map(|(v, d)| v / d));
    }

    pub(crate) fn scale_start(&self, ws: &WarmStart) -> WarmStart {
        WarmStart {
            x: ws.x.iter().zip(&self.dx).map(|(v, d)| v * d).collect(),
            lambda: ws.lambda.iter().zip(&self.dg).map(|(v, d)| v / d).collect(),
            z_lower: ws
                .z_lower
                .iter()
                .zip(&self.dx)
                .map(|(v, d)| v / d)
                .collect(),
            z_upper: ws
                .z_upper
                .iter()
                .zip(&self.dx)
                .map(|(v, d)| v / d)
                .collect(),
        }
    }

    /// The solution in the problem's own units, its violation measured there.
    pub(crate) fn unscale_solution(&mut self, mut sol: Solution) -> Solution {
        for (v, d) in sol.x.iter_mut().zip(&self.dx) {
            *v /= d;
        }
        for (v, d) in sol.lambda.iter_mut().zip(&self.dg) {
            *v *= d;
        }
        for z in [&mut sol.z_lower, &mut sol.z_upper] {
            for (v, d) in z.iter_mut().zip(&self.dx) {
                *v *= d;
            }
        }
        if let Some(Sensitivity { dx_dp, dlambda_dp }) = &mut sol.sensitivity {
            for row in dx_dp.iter_mut() {
                for (v, d) in row.iter_mut().zip(&self.dx) {
                    *v /= d;
                }
            }
            for row in dlambda_dp.iter_mut() {
                for (v, d) in row.iter_mut().zip(&self.dg) {
                    *v *= d;
                }
            }
        }
        if let Some(step) = &sol.parametric {
            if let Ok(mut step) = step.lock() {
                step.set_user_scaling(self.dx.clone(), self.dg.clone());
            }
        }
        let (xl, xu, gl, gu) = self.inner.bounds();
        let mut g = vec![0.0; self.inner.m()];
        self.inner.constraints(&sol.x, &mut g);
        let rows = (0..g.len()).map(|i| (gl[i] - g[i]).max(g[i] - gu[i]).max(0.0));
        let vars = (0..sol.x.len()).map(|j| (xl[j] - sol.x[j]).max(sol.x[j] - xu[j]).max(0.0));
        sol.constraint_violation = rows.chain(vars).fold(0.0, f64::max);
        sol
    }
}

impl<P: Problem + ?Sized> Problem for UserScaled<'_, P> {
    fn n(&self) -> usize {
        self.inner.n()
    }
    fn m(&self) -> usize {
        self.inner.m()
    }
    fn bounds(&self) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
        let (xl, xu, gl, gu) = self.inner.bounds();
        let times = |v: Vec<f64>, d: &[f64]| v.iter().zip(d).map(|(a, b)| a * b).collect();
        (
            times(xl, &self.dx),
            times(xu, &self.dx),
            times(gl, &self.dg),
            times(gu, &self.dg),
        )
    }
    fn initial_point(&self) -> Vec<f64> {
        let x = self.inner.initial_point();
        x.iter().zip(&self.dx).map(|(v, d)| v * d).collect()
    }
    fn objective(&mut self, xs: &[f64]) -> f64 {
        self.unscale(xs);
        let x = std::mem::take(&mut self.x);
        let f = self.inner.objective(&x);
        self.x = x;
        f
    }
    fn gradient(&mut self, xs: &[f64], g: &mut [f64]) {
        self.unscale(xs);
        let x = std::mem::take(&mut self.x);
        self.inner.gradient(&x, g);
        self.x = x;
        for (v, d) in g.iter_mut().zip(&self.dx) {
            *v /= d;
        }
    }
    fn constraints(&mut self, xs: &[f64], c: &mut [f64]) {
        self.unscale(xs);
        let x = std::mem::take(&mut self.x);
        self.inner.constraints(&x, c);
        self.x = x;
        for (v, d) in c.iter_mut().zip(&self.dg) {
            *v *= d;
        }
    }
    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        self.jac_struct.clone()
    }
    fn jacobian(&mut self, xs: &[f64], values: &mut [f64]) {
        self.unscale(xs);
        let x = std::mem::take(&mut self.x);
        self.inner.jacobian(&x, values);
        self.x = x;
        for (v, &(i, j)) in values.iter_mut().zip(&self.jac_struct) {
            *v *= self.dg[i] / self.dx[j];
        }
    }
    fn hessian_structure(&self) -> Vec<(usize, usize)> {
        self.hess_struct.clone()
    }
    fn hessian(&mut self, xs: &[f64], sigma: f64, lambda: &[f64], values: &mut [f64]) {
        self.unscale(xs);
        self.lambda.clear();
        self.lambda
            .extend(lambda.iter().zip(&self.dg).map(|(l, d)| l * d));
        let (x, lam) = (
            std::mem::take(&mut self.x),
            std::mem::take(&mut self.lambda),
        );
        self.inner.hessian(&x, sigma, &lam, values);
        (self.x, self.lambda) = (x, lam);
        for (v, &(i, j)) in values.iter_mut().zip(&self.hess_struct) {
            *v /= self.dx[i] * self.dx[j];
        }
    }
    fn n_params(&self) -> usize {
        self.inner.n_params()
    }
    fn parameter_derivatives(
        &mut self,
        xs: &[f64],
        sigma: f64,
        lambda: &[f64],
    ) -> ParamDerivatives {
        self.unscale(xs);
        let lam: Vec<f64> = lambda.iter().zip(&self.dg).map(|(l, d)| l * d).collect();
        let x = std::mem::take(&mut self.x);
        let mut pd = self.inner.parameter_derivatives(&x, sigma, &lam);
        self.x = x;
        for (j, _, v) in pd.mixed.iter_mut() {
            *v /= self.dx[*j];
        }
        for (i, _, v) in pd.jacobian.iter_mut() {
            *v *= self.dg[*i];
        }
        pd
    }
    fn param_name(&self, k: usize) -> String {
        self.inner.param_name(k)
    }
    fn variable_name(&self, j: usize) -> String {
        self.inner.variable_name(j)
    }
    fn constraint_name(&self, i: usize) -> String {
        self.inner.constraint_name(i)
    }
    fn exact_bound(&self, j: usize) -> bool {
        self.inner.exact_bound(j)
    }
    fn exact_row(&self, i: usize) -> bool {
        self.inner.exact_row(i)
    }
    fn kkt_cache(&mut self) -> Option<&mut super::ipm::KktCache> {
        self.inner.kkt_cache()
    }

    fn stop_at(&mut self, xs: &[f64]) -> bool {
        self.unscale(xs);
        let x = std::mem::take(&mut self.x);
        let stop = self.inner.stop_at(&x);
        self.x = x;
        stop
    }
}
