//! The feasibility restoration phase (Wächter & Biegler 2006, section 3.3):
//! when the filter line search finds no acceptable step, minimize the
//! constraint violation with a proximity term,
//!
//!   min  ρ Σ (p + n) + ζ/2 ‖D_R (x − x_R)‖²   s.t.  C(w) − p + n = 0,  p, n ≥ 0,
//!
//! with w inside its bounds, solved by the same interior-point method (its own
//! barrier, filter and inertia correction), and stopped at the first iterate
//! that the regular phase's filter accepts with a violation reduced below
//! κ_resto θ(x_R).
//!
//! Why a whole NLP rather than the Gauss-Newton step on ‖C‖² this replaced: the
//! elastic variables p, n keep the restoration KKT system nonsingular for
//! rank-deficient or locally inconsistent constraints, the proximity term keeps
//! the point near where the regular phase stalled, and the regular phase's
//! filter decides when to return. The recursion ends at one level: the inner
//! solve runs with `restoration: false`.
//!
//! The restoration problem lives in the regular phase's scaled variables w
//! (x and the slacks of inequality rows), so its iterates are the regular
//! phase's iterates and the filter test needs no conversion.

use super::{norm_1, norm_inf, Ipm, Options, Status, WarmStart};
use crate::solve::problem::Problem;

/// Elastic penalty ρ (IPOPT's default).
const RHO: f64 = 1000.0;
/// Required reduction of the violation (IPOPT `required_infeasibility_reduction`).
const KAPPA_RESTO: f64 = 0.9;

pub(super) enum Outcome {
    /// An iterate acceptable to the filter: the regular phase goes on from it.
    Accepted(Vec<f64>),
    /// The restoration problem converged with the violation still large.
    Infeasible,
    Failed(String),
}

/// What the regular phase hands over.
pub(super) struct Start<'a> {
    pub w: &'a [f64],
    pub zl: &'a [f64],
    pub zu: &'a [f64],
    pub mu: f64,
    pub filter: &'a [(f64, f64)],
    pub theta_max: f64,
    pub iterations_left: usize,
}

struct RestorationNlp<'a, 'p, P: Problem + ?Sized> {
    ipm: &'a mut Ipm<'p, P>,
    /// The reference point x_R and its weights D_R² (x part of w only).
    x_ref: Vec<f64>,
    d2: Vec<f64>,
    zeta: f64,
    mu: f64,
    theta_ref: f64,
    filter: &'a [(f64, f64)],
    theta_max: f64,
    accepted: Option<Vec<f64>>,
    cbuf: Vec<f64>,
}

impl<P: Problem + ?Sized> RestorationNlp<'_, '_, P> {
    fn nw(&self) -> usize {
        self.ipm.nw
    }
}

impl<P: Problem + ?Sized> Problem for RestorationNlp<'_, '_, P> {
    fn n(&self) -> usize {
        self.ipm.nw + 2 * self.ipm.m
    }

    fn m(&self) -> usize {
        self.ipm.m
    }

    fn bounds(&self) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
        let (nw, m) = (self.nw(), self.ipm.m);
        let mut lo: Vec<f64> = (0..nw)
            .map(|j| {
                if self.ipm.has_l[j] {
                    self.ipm.wl[j]
                } else {
                    f64::NEG_INFINITY
                }
            })
            .collect();
        let mut hi: Vec<f64> = (0..nw)
            .map(|j| {
                if self.ipm.has_u[j] {
                    self.ipm.wu[j]
                } else {
                    f64::INFINITY
                }
            })
            .collect();
        lo.extend(std::iter::repeat_n(0.0, 2 * m));
        hi.extend(std::iter::repeat_n(f64::INFINITY, 2 * m));
        (lo, hi, vec![0.0; m], vec![0.0; m])
    }

    fn initial_point(&self) -> Vec<f64> {
        let mut v = self.x_ref.clone();
        v.resize(self.n(), 0.0);
        v
    }

    fn objective(&mut self, v: &[f64]) -> f64 {
        let nw = self.nw();
        let elastic: f64 = v[nw..].iter().sum();
        let prox: f64 = (0..self.ipm.n)
            .map(|j| self.d2[j] * (v[j] - self.x_ref[j]).powi(2))
            .sum();
        RHO * elastic + 0.5 * self.zeta * prox
    }

    fn gradient(&mut self, v: &[f64], g: &mut [f64]) {
        let (n, nw) = (self.ipm.n, self.nw());
        for j in 0..nw {
            g[j] = if j < n {
                self.zeta * self.d2[j] * (v[j] - self.x_ref[j])
            } else {
                0.0
            };
        }
        for gj in &mut g[nw..] {
            *gj = RHO;
        }
    }

    fn constraints(&mut self, v: &[f64], c: &mut [f64]) {
        let (nw, m) = (self.nw(), self.ipm.m);
        self.ipm.c(&v[..nw], c);
        for i in 0..m {
            c[i] += -v[nw + i] + v[nw + m + i];
        }
    }

    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        let (n, nw, m) = (self.ipm.n, self.nw(), self.ipm.m);
        let mut s = self.ipm.jac_struct.clone();
        for i in 0..m {
            if let Some(k) = self.ipm.slack[i] {
                s.push((i, n + k));
            }
        }
        s.extend((0..m).map(|i| (i, nw + i)));
        s.extend((0..m).map(|i| (i, nw + m + i)));
        s
    }

    fn jacobian(&mut self, v: &[f64], values: &mut [f64]) {
        let (nw, m) = (self.nw(), self.ipm.m);
        self.ipm.jac(&v[..nw]);
        let nj = self.ipm.jac_vals.len();
        values[..nj].copy_from_slice(&self.ipm.jac_vals);
        let slacks = self.ipm.slack.iter().filter(|s| s.is_some()).count();
        let mut k = nj;
        for _ in 0..slacks {
            values[k] = -1.0;
            k += 1;
        }
        for _ in 0..m {
            values[k] = -1.0;
            k += 1;
        }
        for _ in 0..m {
            values[k] = 1.0;
            k += 1;
        }
    }

    fn hessian_structure(&self) -> Vec<(usize, usize)> {
        let mut s = self.ipm.p.hessian_structure();
        s.extend((0..self.ipm.n).map(|j| (j, j)));
        s
    }

    fn hessian(&mut self, v: &[f64], sigma: f64, lambda: &[f64], values: &mut [f64]) {
        let nw = self.nw();
        // Only the constraints' curvature: the regular objective is not in here.
        self.ipm.hess(&v[..nw], 0.0, lambda);
        let nh = self.ipm.hess_vals.len();
        values[..nh].copy_from_slice(&self.ipm.hess_vals);
        for j in 0..self.ipm.n {
            values[nh + j] = sigma * self.zeta * self.d2[j];
        }
    }

    /// Stop at the first iterate the regular phase's filter accepts.
    fn stop_at(&mut self, v: &[f64]) -> bool {
        let nw = self.nw();
        let w = &v[..nw];
        let mut c = std::mem::take(&mut self.cbuf);
        c.resize(self.ipm.m, 0.0);
        self.ipm.c(w, &mut c);
        let theta = norm_1(&c);
        self.cbuf = c;
        if !(theta <= KAPPA_RESTO * self.theta_ref && theta <= self.theta_max) {
            return false;
        }
        let f = self.ipm.f(w);
        let phi = self.ipm.phi(f, w, self.mu);
        let ok = phi.is_finite() && self.filter.iter().all(|&(ft, fp)| theta < ft || phi < fp);
        if ok {
            self.accepted = Some(w.to_vec());
        }
        ok
    }

    fn variable_name(&self, j: usize) -> String {
        let (n, nw, m) = (self.ipm.n, self.nw(), self.ipm.m);
        if j < n {
            self.ipm.p.variable_name(j)
        } else if j < nw {
            format!("slack {}", j - n)
        } else if j < nw + m {
            format!("p {}", self.ipm.p.constraint_name(j - nw))
        } else {
            format!("n {}", self.ipm.p.constraint_name(j - nw - m))
        }
    }

    fn constraint_name(&self, i: usize) -> String {
        self.ipm.p.constraint_name(i)
    }
}

/// Run the restoration phase from the regular phase's current point.
pub(super) fn restore<P: Problem + ?Sized>(ipm: &mut Ipm<'_, P>, start: Start<'_>) -> Outcome {
    let (n, nw, m) = (ipm.n, ipm.nw, ipm.m);
    if m == 0 {
        return Outcome::Failed("the line search failed on a problem without constraints".into());
    }
    let mut c = vec![0.0; m];
    ipm.c(start.w, &mut c);
    let theta_ref = norm_1(&c);
    let mu_r = start.mu.max(norm_inf(&c)).min(1e3);
    // Elastic variables at the minimizer of the barrier problem in (p, n) for
    // fixed w: ρ - μ/p = λ = -(ρ - μ/n), p - n = C.
    let mut v = start.w.to_vec();
    let (mut p, mut nn) = (vec![0.0; m], vec![0.0; m]);
    for i in 0..m {
        let a = (mu_r - RHO * c[i]) / (2.0 * RHO);
        nn[i] = a + (a * a + mu_r * c[i] / (2.0 * RHO)).sqrt();
        p[i] = c[i] + nn[i];
    }
    v.extend_from_slice(&p);
    v.extend_from_slice(&nn);
    let x_ref = start.w[..n].to_vec();
    let d2 = x_ref
        .iter()
        .map(|x| 1f64.min(1.0 / x.abs()).powi(2))
        .collect();
    // Bound multipliers: the regular phase's, capped at ρ, and μ/p, μ/n.
    let cap = |z: f64| z.min(RHO);
    let mut z_lower: Vec<f64> = start.zl.iter().map(|&z| cap(z)).collect();
    let mut z_upper: Vec<f64> = start.zu.iter().map(|&z| cap(z)).collect();
    z_lower.extend(p.iter().chain(&nn).map(|&s| mu_r / s.max(1e-300)));
    z_upper.extend(std::iter::repeat_n(0.0, 2 * m));
    let opts = Options {
        mu_init: mu_r,
        warm_start_mu_init: mu_r,
        max_iter: start.iterations_left.min(super::MAX_RESTORATION_ITER),
        max_seconds: (ipm.opts.max_seconds - ipm.start.elapsed().as_secs_f64()).max(0.0),
        bound_relax: 0.0,
        warm_start_bound_push: 1e-12,
        // Its start is built on the central path of mu_r already.
        warm_start_recentre: false,
        // Whether the constraints are infeasible is judged from this solve's
        // end point: a caller's loose acceptance (a controller's) must not end
        // it early and call a feasible problem infeasible.
        acceptable_tol: ipm
            .opts
            .acceptable_tol
            .min(Options::default().acceptable_tol),
        restoration: false,
        sensitivity: false,
        keep_factorization: false,
        // Its iterations count from 0 on another objective; the regular
        // phase's log goes on after it.
        on_iteration: None,
        ..ipm.opts.clone()
    };
    let warm = WarmStart {
        x: v,
        lambda: vec![0.0; m],
        z_lower,
        z_upper,
    };
    let mut nlp = RestorationNlp {
        x_ref,
        d2,
        zeta: start.mu.sqrt(),
        mu: start.mu,
        theta_ref,
        filter: start.filter,
        theta_max: start.theta_max,
        accepted: None,
        cbuf: Vec::new(),
        ipm,
    };
    let sol = super::solve(&mut nlp as &mut dyn Problem, &opts, Some(&warm));
    // The inner solve's functions are the regular phase's (timed there); its
    // factorizations are its own.
    nlp.ipm.kkt.seconds += sol.linear_solver_seconds;
    if let Some(w) = nlp.accepted.take() {
        return Outcome::Accepted(w);
    }
    match sol.status {
        Status::Optimal | Status::Acceptable | Status::LocallyInfeasible => {
            let viol = sol.x[nw..].iter().sum::<f64>();
            if viol > nlp.ipm.opts.constr_viol_tol.min(1e-6) {
                Outcome::Infeasible
            } else {
                Outcome::Failed(
                    "the restoration phase reached a feasible point that the filter does not accept"
                        .into(),
                )
            }
        }
        s => Outcome::Failed(format!(
            "the restoration phase stopped: {s:?} ({})",
            sol.message
        )),
    }
}
