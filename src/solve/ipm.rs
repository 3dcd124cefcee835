//! The primal-dual interior-point method of Wächter & Biegler (2006), "On the
//! implementation of an interior-point filter line-search algorithm for
//! large-scale nonlinear programming", Math. Prog. 106: the IPOPT algorithm.
//!
//! The NLP `min f(x) s.t. g_L <= g(x) <= g_U, x_L <= x <= x_U` is solved as
//! `min f(x) s.t. c(x) = 0, d(x) - s = 0` over `w = (x, s)` with bounds on `w`:
//! equality rows where `g_L = g_U`, slacks for the others. Greek letters and
//! constants follow the paper (its section numbers are cited).
//!
//! Invariants: `w` stays strictly inside its (relaxed) bounds and the bound
//! multipliers stay positive; every returned solution carries a status, the best
//! point reached and the iteration log; nothing here panics on bad function
//! values (they shorten the step or end the solve with `EvaluationError`).

// The algorithm works on parallel arrays (w, bounds, multipliers) by index, as the
// paper writes it.
#![allow(clippy::needless_range_loop)]
use super::linsys::{Inertia, InertiaChecks};
use super::problem::{ParamDerivatives, Problem};
use kkt::Kkt;
pub use kkt::KktCache;

mod kkt;
mod line_search;
mod newton;
mod options;
mod parametric;
mod restoration;
mod start;
mod termination;
pub use options::{OnIteration, OptionNote, Options, ScalingMethod, NAMES as OPTION_NAMES};
pub use parametric::{ParametricChange, ParametricStep, RowSensitivity};
use serde::Serialize;
use std::time::Instant;

/// How a solve ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// The scaled optimality error is below `tol`.
    Optimal,
    /// Below `acceptable_tol` for `acceptable_iter` iterations in a row.
    Acceptable,
    /// Converged to a stationary point of the constraint violation that is not
    /// feasible: the constraints are (locally) inconsistent.
    LocallyInfeasible,
    MaxIterations,
    MaxTime,
    /// The restoration phase could not find a point acceptable to the filter.
    RestorationFailed,
    /// The line search found no acceptable step and the restoration phase was
    /// not entered: it is switched off, or the point is already feasible (see
    /// the solve loop).
    LineSearchFailed,
    /// A function gave NaN or infinity where the method cannot step around it.
    EvaluationError,
    /// The KKT system could not be made to have the right inertia.
    SingularKkt,
    /// The problem asked to stop at an iterate ([`Problem::stop_at`]).
    Stopped,
}

impl Status {
    /// The status as JSON and the CSV write it.
    pub fn name(self) -> &'static str {
        match self {
            Status::Optimal => "optimal",
            Status::Acceptable => "acceptable",
            Status::LocallyInfeasible => "locally_infeasible",
            Status::MaxIterations => "max_iterations",
            Status::MaxTime => "max_time",
            Status::RestorationFailed => "restoration_failed",
            Status::LineSearchFailed => "line_search_failed",
            Status::EvaluationError => "evaluation_error",
            Status::SingularKkt => "singular_kkt",
            Status::Stopped => "stopped",
        }
    }

    /// The status of a [`name`](Self::name) (files read back).
    pub fn from_name(name: &str) -> Option<Status> {
        const ALL: [Status; 10] = [
            Status::Optimal,
            Status::Acceptable,
            Status::LocallyInfeasible,
            Status::MaxIterations,
            Status::MaxTime,
            Status::RestorationFailed,
            Status::LineSearchFailed,
            Status::EvaluationError,
            Status::SingularKkt,
            Status::Stopped,
        ];
        ALL.into_iter().find(|s| s.name() == name)
    }

    pub fn is_success(self) -> bool {
        matches!(self, Status::Optimal | Status::Acceptable)
    }
}

/// One line of the iteration log (IPOPT's columns).
#[derive(Debug, Clone, Serialize)]
pub struct IterLog {
    pub iter: usize,
    pub objective: f64,
    pub inf_pr: f64,
    pub inf_du: f64,
    pub lg_mu: f64,
    pub d_norm: f64,
    pub lg_rg: Option<f64>,
    pub alpha_du: f64,
    pub alpha_pr: f64,
    pub ls: usize,
    /// `f`/`h` step type, `s` second-order correction, `r` restoration.
    pub tag: char,
}

#[derive(Debug, Clone)]
pub struct Solution {
    pub status: Status,
    pub x: Vec<f64>,
    /// Multipliers of g (Lagrangian f + lambda' g).
    pub lambda: Vec<f64>,
    pub z_lower: Vec<f64>,
    pub z_upper: Vec<f64>,
    pub objective: f64,
    pub iterations: usize,
    /// Unscaled constraint violation and dual infeasibility at the end.
    pub constraint_violation: f64,
    pub dual_infeasibility: f64,
    pub seconds: f64,
    /// Of `seconds`: in the problem's functions and derivatives.
    pub eval_seconds: f64,
    /// Of `seconds`: factoring and solving KKT systems.
    pub linear_solver_seconds: f64,
    pub log: Vec<IterLog>,
    pub message: String,
    /// First-order sensitivity of the solution, when asked for and successful.
    pub sensitivity: Option<Sensitivity>,
    /// With `Options::keep_factorization` and a successful solve: the KKT
    /// matrix at the solution, factored, for sensitivity steps later (shared,
    /// so that a solution stays cheap to clone).
    pub parametric: Option<std::sync::Arc<std::sync::Mutex<ParametricStep>>>,
    /// With `Options::check_inertia`: every factorization's inertia against
    /// the eigenvalues.
    pub inertia_checks: Option<InertiaChecks>,
    /// Columns passed from a front to its parent, summed over the solve's
    /// factorizations (pivoting at work).
    pub delayed_pivots: usize,
    /// The factor the objective was scaled by (gradient-based scaling times
    /// `obj_scaling_factor`), as IPOPT's scaled/unscaled objective shows it.
    pub objective_scaling: f64,
    /// Each constraint row's gradient-based factor (IPOPT's `c` and `d`
    /// scaling vectors, equalities and inequalities interleaved in row
    /// order); empty before the solve starts.
    pub row_scaling: Vec<f64>,
    /// Where `seconds` went.
    pub times: SolveTimes,
}

impl Solution {
    /// The barrier parameter of the solve's last iteration (the log keeps
    /// log10 μ, which round-trips to within an ulp); `None` without one.
    pub fn final_barrier(&self) -> Option<f64> {
        self.log.last().map(|line| 10f64.powf(line.lg_mu))
    }
}

/// Where a solve's time went, in seconds, and how often the costly steps
/// ran. `other` is the rest of `seconds`: the iterate's updates, the
/// termination tests, the multipliers' start, the restoration phase's own
/// bookkeeping.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct SolveTimes {
    /// The problem's functions and derivatives (the line search's included).
    pub evaluations: f64,
    /// Writing the KKT matrix's values.
    pub kkt_assembly: f64,
    /// Numeric factorizations (with the equilibration and, where it ran,
    /// the symbolic analysis).
    pub factorization: f64,
    /// The ordering and assembly tree, where this solve computed them (0
    /// when an earlier solve of the same NLP had).
    pub symbolic_analysis: f64,
    /// Triangular solves with iterative refinement.
    pub backsolves: f64,
    /// The line search without its evaluations.
    pub line_search: f64,
    pub other: f64,
    pub factorizations: usize,
    pub solves: usize,
    pub symbolic_analyses: usize,
}

/// d(solution)/d(parameter) from the KKT system at the solution (thesis eqs.
/// 6.6-6.8): `dx_dp[k][j]` is d x_j / d p_k, `dlambda_dp[k][i]` d lambda_i / d p_k.
#[derive(Debug, Clone)]
pub struct Sensitivity {
    pub dx_dp: Vec<Vec<f64>>,
    pub dlambda_dp: Vec<Vec<f64>>,
}

// Constants of the paper.
const KAPPA_EPS: f64 = 10.0;
/// IPOPT's `barrier_tol_factor` (κ_ε in the paper), in the barrier's floor.
const BARRIER_TOL_FACTOR: f64 = 10.0;
const KAPPA_MU: f64 = 0.2;
const THETA_MU: f64 = 1.5;
const TAU_MIN: f64 = 0.99;
const KAPPA_SIGMA: f64 = 1e10;
const GAMMA_THETA: f64 = 1e-5;
const GAMMA_PHI: f64 = 1e-8;
const DELTA: f64 = 1.0;
const S_THETA: f64 = 1.1;
const S_PHI: f64 = 2.3;
const ETA_PHI: f64 = 1e-8;
const GAMMA_ALPHA: f64 = 0.05;
const KAPPA_SOC: f64 = 0.99;
const P_MAX: usize = 4;
/// s_max of the scaled termination test (section 2.1).
const S_MAX: f64 = 100.0;
const KAPPA_1: f64 = 1e-2;
const KAPPA_2: f64 = 1e-2;
// Inertia correction (section 3.1).
const DELTA_W_0: f64 = 1e-4;
const DELTA_W_MIN: f64 = 1e-20;
const DELTA_W_MAX: f64 = 1e40;
const KAPPA_W_MINUS: f64 = 1.0 / 3.0;
const KAPPA_W_PLUS: f64 = 8.0;
const KAPPA_W_PLUS_BAR: f64 = 100.0;
/// A Newton step whose refined KKT residual stays above this (relative) is
/// treated as coming from a singular matrix, as IPOPT's
/// `residual_ratio_singular`: the matrix is perturbed more and the step
/// recomputed. Without pivoting, an ill-conditioned KKT matrix can factor with
/// the right inertia and still give a step of no use (the train's N = 25
/// restoration phase: residuals 1e-4 to 4e-2).
const RESIDUAL_RATIO_SINGULAR: f64 = 1e-5;
/// A solve whose residual ratio stays above this after refinement asks for
/// a more accurate factorization (IPOPT's `residual_ratio_max`).
const RESIDUAL_RATIO_MAX: f64 = 1e-10;
/// How many times a step is recomputed with more perturbation.
const MAX_ACCURACY_RETRIES: usize = 4;
const DELTA_C_BAR: f64 = 1e-8;
const KAPPA_C: f64 = 0.25;
const MAX_RESTORATION_ITER: usize = 200;
/// IPOPT's `filter_reset_trigger` and `max_filter_resets`.
const FILTER_RESET_TRIGGER: usize = 5;
const MAX_FILTER_RESETS: usize = 5;

/// lhs <= rhs up to the round-off of `base` (IPOPT's `Compare_le`): once the
/// barrier function's changes are below its own precision, a decrease test
/// that insists on them backtracks to steps of 1e-10 and never ends (CUTE's
/// PALMER1 ran into the iteration limit so).
fn le(lhs: f64, rhs: f64, base: f64) -> bool {
    lhs - rhs <= 10.0 * f64::EPSILON * base.abs()
}

fn norm_inf(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

fn norm_1(v: &[f64]) -> f64 {
    v.iter().map(|x| x.abs()).sum()
}

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// The solver's state and the scaled problem around a [`Problem`].
struct Ipm<'p, P: Problem + ?Sized> {
    p: &'p mut P,
    opts: Options,
    n: usize,
    m: usize,
    nw: usize,
    /// Slack index of each constraint (None for equalities).
    slack: Vec<Option<usize>>,
    /// Right-hand side of equality rows (scaled).
    g_eq: Vec<f64>,
    wl: Vec<f64>,
    wu: Vec<f64>,
    has_l: Vec<bool>,
    has_u: Vec<bool>,
    obj_scale: f64,
    con_scale: Vec<f64>,
    jac_struct: Vec<(usize, usize)>,
    kkt: Kkt,
    // buffers
    jac_vals: Vec<f64>,
    hess_vals: Vec<f64>,
    gbuf: Vec<f64>,
    /// x out of w, and the scaled multipliers, for the problem's functions.
    xbuf: Vec<f64>,
    lbuf: Vec<f64>,
    start: Instant,
    /// Time spent in the problem's functions (and, for the restoration phase's
    /// inner solve, its factorizations are added to `kkt.seconds`).
    eval_seconds: f64,
    assembly_seconds: f64,
    line_search_seconds: f64,
    /// Set by `finish` when `kkt` holds the factorization at the solution
    /// (`Options::keep_factorization`): the parameter derivatives there and
    /// the factorization's seconds.
    kept: Option<(ParamDerivatives, f64)>,
}

impl<'p, P: Problem + ?Sized> Ipm<'p, P> {
    fn time_left(&self) -> bool {
        self.start.elapsed().as_secs_f64() < self.opts.max_seconds
    }

    fn x<'a>(&self, w: &'a [f64]) -> &'a [f64] {
        &w[..self.n]
    }

    /// x, the first n entries of w, into `xbuf`.
    fn load_x(&mut self, w: &[f64]) {
        self.xbuf.clear();
        self.xbuf.extend_from_slice(&w[..self.n]);
    }

    /// Scaled objective.
    fn f(&mut self, w: &[f64]) -> f64 {
        self.load_x(w);
        let t = Instant::now();
        let v = self.obj_scale * self.p.objective(&self.xbuf);
        self.eval_seconds += t.elapsed().as_secs_f64();
        v
    }

    /// Scaled gradient of f over w (zero on slacks).
    fn grad_f(&mut self, w: &[f64], out: &mut [f64]) {
        self.load_x(w);
        let t = Instant::now();
        self.p.gradient(&self.xbuf, &mut out[..self.n]);
        self.eval_seconds += t.elapsed().as_secs_f64();
        for v in &mut out[..self.n] {
            *v *= self.obj_scale;
        }
        for v in &mut out[self.n..] {
            *v = 0.0;
        }
    }

    /// Residuals C(w): scaled g - g_eq on equality rows, scaled g - s on the others.
    fn c(&mut self, w: &[f64], out: &mut [f64]) {
        self.load_x(w);
        self.gbuf.resize(self.m, 0.0);
        let t = Instant::now();
        self.p.constraints(&self.xbuf, &mut self.gbuf);
        self.eval_seconds += t.elapsed().as_secs_f64();
        for i in 0..self.m {
            let gi = self.con_scale[i] * self.gbuf[i];
            out[i] = match self.slack[i] {
                Some(k) => gi - w[self.n + k],
                None => gi - self.g_eq[i],
            };
        }
    }

    fn jac(&mut self, w: &[f64]) {
        self.load_x(w);
        let t = Instant::now();
        self.p.jacobian(&self.xbuf, &mut self.jac_vals);
        self.eval_seconds += t.elapsed().as_secs_f64();
        for (v, &(i, _)) in self.jac_vals.iter_mut().zip(&self.jac_struct) {
            *v *= self.con_scale[i];
        }
    }

    /// out = A^T y (over w).
    fn jac_t(&self, y: &[f64], out: &mut [f64]) {
        out.iter_mut().for_each(|v| *v = 0.0);
        for (k, &(i, j)) in self.jac_struct.iter().enumerate() {
            out[j] += self.jac_vals[k] * y[i];
        }
        for i in 0..self.m {
            if let Some(s) = self.slack[i] {
                out[self.n + s] -= y[i];
            }
        }
    }

    fn hess(&mut self, w: &[f64], sigma: f64, y: &[f64]) {
        self.load_x(w);
        self.lbuf.clear();
        self.lbuf
            .extend(y[..self.m].iter().zip(&self.con_scale).map(|(y, s)| y * s));
        let t = Instant::now();
        self.p.hessian(
            &self.xbuf,
            sigma * self.obj_scale,
            &self.lbuf,
            &mut self.hess_vals,
        );
        self.eval_seconds += t.elapsed().as_secs_f64();
    }

    /// Barrier function φ_μ.
    fn phi(&self, f: f64, w: &[f64], mu: f64) -> f64 {
        let mut b = 0.0;
        for j in 0..self.nw {
            if self.has_l[j] {
                b += (w[j] - self.wl[j]).ln();
            }
            if self.has_u[j] {
                b += (self.wu[j] - w[j]).ln();
            }
        }
        f - mu * b
    }

    /// Assemble the KKT matrix: H (if `hess`) + Σ + δw on w, A, -δc on y.
    fn assemble(&mut self, sigma_diag: &[f64], use_hess: bool, delta_w: f64, delta_c: f64) {
        let clock = Instant::now();
        let k = &mut self.kkt;
        k.values.iter_mut().for_each(|v| *v = 0.0);
        let pos = &k.pattern.position;
        if use_hess {
            for (e, idx) in k.hess_range.clone().enumerate() {
                k.values[pos[idx]] += self.hess_vals[e];
            }
        }
        for (j, idx) in k.diag_w_range.clone().enumerate() {
            k.values[pos[idx]] += sigma_diag[j] + delta_w;
        }
        for (e, idx) in k.jac_range.clone().enumerate() {
            k.values[pos[idx]] += self.jac_vals[e];
        }
        for idx in k.slack_range.clone() {
            k.values[pos[idx]] += -1.0;
        }
        for idx in k.diag_y_range.clone() {
            k.values[pos[idx]] += -delta_c;
        }
        self.assembly_seconds += clock.elapsed().as_secs_f64();
    }

    /// Factor with IPOPT's inertia correction (Algorithm IC). Returns δw, or
    /// None if no regularization gives the right inertia.
    ///
    /// `min_delta_c` keeps the constraint regularization above zero (see
    /// `QUASI_DEFINITE_DC`).
    fn factor(&mut self, sigma_diag: &[f64], mu: f64, min_delta_c: f64) -> Option<(f64, f64)> {
        let want = self.wanted_inertia();
        self.assemble(sigma_diag, true, 0.0, min_delta_c);
        let inertia = self.kkt.factor();
        if inertia == want {
            return Some((0.0, min_delta_c));
        }
        // Zero eigenvalues, or too few negative ones (a rank-deficient Jacobian,
        // whose tiny pivots the factorization replaced by positive ones), call
        // for the constraint regularization δc.
        let delta_c = if (inertia.zero > 0 || inertia.negative < self.m) && self.m > 0 {
            (DELTA_C_BAR * mu.powf(KAPPA_C)).max(min_delta_c)
        } else {
            min_delta_c
        };
        // faer's LDLT does not pivot: a zero on the diagonal of the constraint
        // block, met early in the elimination order, reads as a zero eigenvalue of
        // a nonsingular matrix. The small δc of step IC-2 alone removes that
        // artifact; only if it does not is the Hessian regularized.
        if delta_c > 0.0 {
            self.assemble(sigma_diag, true, 0.0, delta_c);
            if self.kkt.factor() == want {
                return Some((0.0, delta_c));
            }
        }
        let (delta_w, growth) = if self.kkt.delta_w_last == 0.0 {
            (DELTA_W_0, KAPPA_W_PLUS_BAR)
        } else {
            (
                (KAPPA_W_MINUS * self.kkt.delta_w_last).max(DELTA_W_MIN),
                KAPPA_W_PLUS,
            )
        };
        self.regularize(sigma_diag, mu, delta_w, delta_c, growth)
    }

    fn wanted_inertia(&self) -> Inertia {
        Inertia {
            positive: self.nw,
            negative: self.m,
            zero: 0,
        }
    }

    /// Steps IC-4 to IC-6: factor with δw, raised by `growth`, until the
    /// inertia is right. Returns (δw, δc), or None past `DELTA_W_MAX`.
    fn regularize(
        &mut self,
        sigma_diag: &[f64],
        mu: f64,
        mut delta_w: f64,
        mut delta_c: f64,
        growth: f64,
    ) -> Option<(f64, f64)> {
        let want = self.wanted_inertia();
        loop {
            self.assemble(sigma_diag, true, delta_w, delta_c);
            let got = self.kkt.factor();
            if got == want {
                self.kkt.delta_w_last = delta_w;
                return Some((delta_w, delta_c));
            }
            // A large δw makes the constraint block's pivots -A A'/δw tiny;
            // without pivoting they must be kept clearly negative by δc.
            if got.negative < self.m && delta_c == 0.0 {
                delta_c = DELTA_C_BAR * mu.powf(KAPPA_C);
                continue;
            }
            delta_w *= growth;
            if delta_w > DELTA_W_MAX {
                return None;
            }
        }
    }

    fn solve_kkt(&mut self, rhs: &mut [f64]) -> f64 {
        self.kkt.solve(rhs, 3)
    }

    /// Largest α in (0, 1] with v + α dv >= (1 - τ) v componentwise on `mask`.
    fn fraction_to_boundary(v: &[f64], dv: &[f64], tau: f64) -> f64 {
        let mut alpha = 1.0f64;
        for (a, d) in v.iter().zip(dv) {
            if *d < 0.0 {
                alpha = alpha.min(-tau * a / d);
            }
        }
        alpha
    }

    /// Σ = Z_L/(w - w_L) + Z_U/(w_U - w): the bound terms of the KKT matrix.
    fn sigma(&self, sl: &[f64], su: &[f64], zl: &[f64], zu: &[f64]) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.nw);
        self.sigma_into(sl, su, zl, zu, &mut out);
        out
    }

    fn sigma_into(&self, sl: &[f64], su: &[f64], zl: &[f64], zu: &[f64], out: &mut Vec<f64>) {
        out.clear();
        out.extend((0..self.nw).map(|j| {
            let mut s = 0.0;
            if self.has_l[j] {
                s += zl[j] / sl[j];
            }
            if self.has_u[j] {
                s += zu[j] / su[j];
            }
            s
        }));
    }

    /// Slacks to the bounds, zero where there is no bound.
    /// IPOPT's slack move: where round-off has left a slack at (or within
    /// ε min(1, μ) of) zero, the bound is moved away by ε^¾ of its magnitude,
    /// so that z/s stays finite. A step to the fraction of the boundary can
    /// round onto the bound itself: HS116's inequality slacks at 1e3 with a
    /// gap of 1e-13 did, and z/s became infinite.
    fn move_bounds(&mut self, w: &[f64], mu: f64) {
        let s_min = f64::EPSILON * mu.min(1.0);
        let slack_move = f64::EPSILON.powf(0.75);
        for j in 0..self.nw {
            if self.has_l[j] && w[j] - self.wl[j] < s_min {
                self.wl[j] -= slack_move * 1f64.max(self.wl[j].abs());
            }
            if self.has_u[j] && self.wu[j] - w[j] < s_min {
                self.wu[j] += slack_move * 1f64.max(self.wu[j].abs());
            }
        }
    }

    fn slacks(&self, w: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let (mut sl, mut su) = (vec![0.0; self.nw], vec![0.0; self.nw]);
        self.slacks_into(w, &mut sl, &mut su);
        (sl, su)
    }

    /// Slacks to the bounds into `sl`, `su` (of length nw), zero where there
    /// is no bound.
    fn slacks_into(&self, w: &[f64], sl: &mut [f64], su: &mut [f64]) {
        for j in 0..self.nw {
            sl[j] = if self.has_l[j] {
                w[j] - self.wl[j]
            } else {
                0.0
            };
            su[j] = if self.has_u[j] {
                self.wu[j] - w[j]
            } else {
                0.0
            };
        }
    }

    fn alpha_primal(&self, w: &[f64], dw: &[f64], tau: f64) -> f64 {
        let mut a = 1.0f64;
        for j in 0..self.nw {
            if self.has_l[j] && dw[j] < 0.0 {
                a = a.min(-tau * (w[j] - self.wl[j]) / dw[j]);
            }
            if self.has_u[j] && dw[j] > 0.0 {
                a = a.min(tau * (self.wu[j] - w[j]) / dw[j]);
            }
        }
        a
    }
}

/// The least-squares multipliers: min ||∇f - z + A^T y|| (section 3.6).
fn ls_multipliers<P: Problem + ?Sized>(
    ipm: &mut Ipm<'_, P>,
    grad: &[f64],
    zl: &[f64],
    zu: &[f64],
) -> Vec<f64> {
    let (nw, m) = (ipm.nw, ipm.m);
    if m == 0 {
        return Vec::new();
    }
    let ones = vec![1.0; nw];
    ipm.assemble(&ones, false, 0.0, 0.0);
    let inertia = ipm.kkt.factor();
    if inertia.zero > 0 || inertia.negative != m {
        return vec![0.0; m];
    }
    let mut rhs = vec![0.0; nw + m];
    for j in 0..nw {
        rhs[j] = -(grad[j] - zl[j] + zu[j]);
    }
    ipm.solve_kkt(&mut rhs);
    let y = rhs[nw..].to_vec();
    if norm_inf(&y) > 1e3 || !finite(&y) {
        vec![0.0; m]
    } else {
        y
    }
}

/// A primal-dual starting point: what a receding-horizon controller has from its
/// previous solve (shifted).
#[derive(Debug, Clone)]
pub struct WarmStart {
    pub x: Vec<f64>,
    pub lambda: Vec<f64>,
    pub z_lower: Vec<f64>,
    pub z_upper: Vec<f64>,
}

impl WarmStart {
    /// A cold start from the point `x`: no multipliers, so the solve begins
    /// as from the problem's own initial point (bound push, least-squares
    /// multipliers), only elsewhere.
    pub fn cold(x: Vec<f64>) -> WarmStart {
        WarmStart {
            x,
            lambda: Vec::new(),
            z_lower: Vec::new(),
            z_upper: Vec::new(),
        }
    }

    pub fn from_solution(s: &Solution) -> WarmStart {
        WarmStart {
            x: s.x.clone(),
            lambda: s.lambda.clone(),
            z_lower: s.z_lower.clone(),
            z_upper: s.z_upper.clone(),
        }
    }
}

/// IPOPT's gradient-based scaling (section 3.8): the objective and each row
/// whose largest gradient entry at the start exceeds `nlp_scaling_max_gradient`
/// are scaled down to it, never below `nlp_scaling_min_value`; the objective
/// also by `obj_scaling_factor`.
fn gradient_scaling<P: Problem + ?Sized>(
    p: &P,
    opts: &Options,
    grad0: &[f64],
    jac_struct: &[(usize, usize)],
    jac0: &[f64],
) -> (f64, Vec<f64>) {
    let m = p.m();
    let factor = |largest: f64| {
        if opts.scaling == ScalingMethod::GradientBased
            && largest.is_finite()
            && largest > opts.scaling_max_gradient
        {
            (opts.scaling_max_gradient / largest).max(opts.scaling_min_value)
        } else {
            1.0
        }
    };
    // Elastic slacks are left out unless asked for (`scaling_elastic`): their
    // penalty (1e8 in the thesis's CSTR) would scale the objective the model
    // is about down to below the tolerance.
    let gmax = (0..p.n())
        .filter(|&j| opts.scaling_elastic || !p.exact_bound(j))
        .fold(0.0f64, |a, j| a.max(grad0[j].abs()));
    let obj_scale = opts.obj_scaling_factor * factor(gmax);
    let mut row_max = vec![0.0f64; m];
    for (k, &(i, _)) in jac_struct.iter().enumerate() {
        if jac0[k].is_finite() {
            row_max[i] = row_max[i].max(jac0[k].abs());
        }
    }
    (obj_scale, row_max.into_iter().map(factor).collect())
}

/// Solve an NLP from its initial point, or from a warm start: through the
/// problem's own scale factors where it has them (unless `nlp_scaling_method`
/// is `none`), then IPOPT's gradient-based scaling on top.
pub fn solve<P: Problem + ?Sized>(
    p: &mut P,
    opts: &Options,
    start: Option<&WarmStart>,
) -> Solution {
    let factors = match opts.scaling {
        ScalingMethod::None => None,
        _ => p.user_scaling(),
    };
    let Some((dx, dg)) = factors else {
        return solve_unscaled(p, opts, start);
    };
    let bad =
        |d: &[f64], len: usize| d.len() != len || d.iter().any(|v| !(v.is_finite() && *v > 0.0));
    if bad(&dx, p.n()) || bad(&dg, p.m()) {
        let mut sol = solve_unscaled(
            p,
            &Options {
                max_iter: 0,
                ..opts.clone()
            },
            start,
        );
        sol.status = Status::EvaluationError;
        sol.message = "the problem's scale factors are not all positive and finite".into();
        return sol;
    }
    let mut scaled = super::scaled::UserScaled::new(p, dx, dg);
    let start = start.map(|ws| scaled.scale_start(ws));
    let sol = solve_unscaled(&mut scaled, opts, start.as_ref());
    scaled.unscale_solution(sol)
}

/// The interior-point method on the problem as it is.
fn solve_unscaled<P: Problem + ?Sized>(
    p: &mut P,
    opts: &Options,
    start: Option<&WarmStart>,
) -> Solution {
    let t0 = Instant::now();
    let n = p.n();
    let m = p.m();
    let (mut xl, mut xu, mut gl, mut gu) = p.bounds();
    let x0 = match start {
        Some(ws) if ws.x.len() == n => ws.x.clone(),
        _ => p.initial_point(),
    };
    let fail = |status: Status, message: String, x: Vec<f64>| Solution {
        status,
        lambda: vec![0.0; m],
        z_lower: vec![0.0; x.len()],
        z_upper: vec![0.0; x.len()],
        x,
        objective: f64::NAN,
        iterations: 0,
        constraint_violation: f64::NAN,
        dual_infeasibility: f64::NAN,
        seconds: t0.elapsed().as_secs_f64(),
        eval_seconds: 0.0,
        linear_solver_seconds: 0.0,
        log: Vec::new(),
        message,
        sensitivity: None,
        parametric: None,
        inertia_checks: None,
        delayed_pivots: 0,
        objective_scaling: 1.0,
        row_scaling: Vec::new(),
        times: SolveTimes::default(),
    };
    // Empty bounds are an input error, not a numerical one.
    for j in 0..n {
        if xl[j] > xu[j] {
            return fail(
                Status::LocallyInfeasible,
                format!(
                    "variable {} has lower bound {} above upper bound {}",
                    p.variable_name(j),
                    xl[j],
                    xu[j]
                ),
                x0,
            );
        }
    }
    // Relax bounds (IPOPT bound_relax_factor) so that fixed variables have room.
    let relax = |v: f64, dir: f64| {
        if v.is_finite() {
            v + dir * opts.bound_relax * 1f64.max(v.abs())
        } else {
            v
        }
    };
    for j in 0..n {
        if !p.exact_bound(j) {
            xl[j] = relax(xl[j], -1.0);
            xu[j] = relax(xu[j], 1.0);
        }
    }
    // Constraint scaling needs the Jacobian at the start.
    let jac_struct = p.jacobian_structure();
    let hess_struct = p.hessian_structure();
    let mut grad0 = vec![0.0; n];
    p.gradient(&x0, &mut grad0);
    let mut jac0 = vec![0.0; jac_struct.len()];
    p.jacobian(&x0, &mut jac0);
    let (obj_scale, con_scale) = gradient_scaling(p, opts, &grad0, &jac_struct, &jac0);
    let mut slack = vec![None; m];
    let mut g_eq = vec![0.0; m];
    let mut sl_bounds = Vec::new();
    for i in 0..m {
        let (lo, hi) = (gl[i] * con_scale[i], gu[i] * con_scale[i]);
        if gl[i] == gu[i] {
            g_eq[i] = lo;
        } else {
            slack[i] = Some(sl_bounds.len());
            gl[i] = lo;
            gu[i] = hi;
            // Relaxed as the row is written, then scaled (as IPOPT does): a
            // relaxation of the scaled bound would be 1/s times larger in the
            // row's own units (1e-2 on HS106's rows scaled by 1e-6).
            sl_bounds.push(if p.exact_row(i) {
                (lo, hi)
            } else {
                let s = con_scale[i];
                (relax(lo / s, -1.0) * s, relax(hi / s, 1.0) * s)
            });
        }
    }
    let mi = sl_bounds.len();
    let nw = n + mi;
    let mut wl = xl.clone();
    let mut wu = xu.clone();
    wl.extend(sl_bounds.iter().map(|b| b.0));
    wu.extend(sl_bounds.iter().map(|b| b.1));
    let has_l: Vec<bool> = wl.iter().map(|v| v.is_finite()).collect();
    let has_u: Vec<bool> = wu.iter().map(|v| v.is_finite()).collect();

    let built = kkt::build(
        opts,
        n,
        nw,
        &hess_struct,
        &jac_struct,
        &slack,
        p.kkt_cache(),
    );
    let kkt = match built {
        Ok(kkt) => kkt,
        Err(e) => return fail(Status::SingularKkt, e, x0),
    };
    let mut ipm = Ipm {
        p,
        opts: opts.clone(),
        n,
        m,
        nw,
        slack,
        g_eq,
        wl,
        wu,
        has_l,
        has_u,
        obj_scale,
        con_scale,
        jac_vals: vec![0.0; jac_struct.len()],
        hess_vals: vec![0.0; hess_struct.len()],
        jac_struct,
        kkt,
        gbuf: Vec::new(),
        xbuf: Vec::with_capacity(n),
        lbuf: Vec::with_capacity(m),
        start: t0,
        eval_seconds: 0.0,
        assembly_seconds: 0.0,
        line_search_seconds: 0.0,
        kept: None,
    };
    let mut sol = run(
        &mut ipm,
        x0,
        start.filter(|ws| ws.x.len() == n && ws.lambda.len() == m),
    );
    let analysis = ipm.kkt.ldlt.analysis();
    let Ipm {
        p,
        kkt,
        nw,
        con_scale,
        obj_scale,
        kept,
        ..
    } = ipm;
    let (spare, parametric) = match kept {
        Some((derivatives, factor_seconds)) => {
            let step = ParametricStep {
                n_params: p.n_params(),
                kkt,
                n,
                nw,
                m,
                con_scale,
                obj_scale,
                derivatives,
                user_scaling: None,
                factor_seconds,
            };
            (None, Some(step))
        }
        None => (Some(kkt), None),
    };
    if let Some(cache) = p.kkt_cache() {
        cache.keep(spare, analysis);
    }
    sol.parametric = parametric.map(|step| std::sync::Arc::new(std::sync::Mutex::new(step)));
    sol
}

fn push_into_bounds(v: f64, lo: f64, hi: f64, has_l: bool, has_u: bool, kappa: f64) -> f64 {
    let mut v = v;
    let pl = if has_l && has_u {
        (kappa * 1f64.max(lo.abs())).min(KAPPA_2 * (hi - lo))
    } else {
        kappa * 1f64.max(lo.abs())
    };
    let pu = if has_l && has_u {
        (kappa * 1f64.max(hi.abs())).min(KAPPA_2 * (hi - lo))
    } else {
        kappa * 1f64.max(hi.abs())
    };
    if has_l && has_u && lo == hi {
        return lo;
    }
    if has_l {
        v = v.max(lo + pl);
    }
    if has_u {
        v = v.min(hi - pu);
    }
    if has_l && has_u && (v <= lo || v >= hi) {
        v = 0.5 * (lo + hi);
    }
    v
}

/// The main loop: measure the iterate and test termination, update the
/// barrier, take the Newton step, search along it with the filter, accept
/// the trial point (or restore feasibility), keep the bound multipliers near
/// mu / slack, repeat.
///
/// Over 150 lines on purpose: the iterate (w, y, zl, zu, f, c, ∇f), the
/// barrier, the filter and the acceptable point are the loop's locals, and
/// each step above is a function that borrows exactly what it reads; what
/// remains is the order of the steps as the paper writes it.
fn run<P: Problem + ?Sized>(
    ipm: &mut Ipm<'_, P>,
    x0: Vec<f64>,
    warm: Option<&WarmStart>,
) -> Solution {
    let (n, m, nw) = (ipm.n, ipm.m, ipm.nw);
    let kappa = start::bound_push(ipm, warm.is_some());
    // Sized for the whole solve, so that no iteration allocates: one line
    // per iteration, at most one filter entry per iteration.
    let mut log: Vec<IterLog> = Vec::with_capacity(ipm.opts.max_iter.min(100_000) + 1);
    let mut w = start::point(ipm, &x0, kappa);
    let mut c = vec![0.0; m];
    let mut f = ipm.f(&w);
    ipm.c(&w, &mut c);
    let mut grad = vec![0.0; nw];
    ipm.grad_f(&w, &mut grad);
    ipm.jac(&w);
    if !f.is_finite() || !finite(&c) || !finite(&grad) || !finite(&ipm.jac_vals) {
        let what = if !f.is_finite() {
            "the objective".to_string()
        } else if let Some(i) = c.iter().position(|v| !v.is_finite()) {
            format!("constraint {}", ipm.p.constraint_name(i))
        } else {
            "a derivative".to_string()
        };
        return finish(
            ipm,
            Status::EvaluationError,
            &w,
            &vec![0.0; m],
            &vec![0.0; nw],
            &vec![0.0; nw],
            0,
            log,
            format!("{what} is not finite at the starting point"),
        );
    }
    let (mut y, mut zl, mut zu) = start::multipliers(ipm, warm, &grad);
    let mut mu = match warm {
        Some(_) => ipm.opts.warm_start_mu_init,
        None => ipm.opts.mu_init,
    };
    if warm.is_some()
        && ipm.opts.warm_start_recentre
        && start::recentre(ipm, &mut w, &mut zl, &mut zu, mu)
    {
        f = ipm.f(&w);
        ipm.c(&w, &mut c);
        ipm.grad_f(&w, &mut grad);
        ipm.jac(&w);
    }
    let mut tau = TAU_MIN.max(1.0 - mu);
    let theta0 = norm_1(&c);
    let theta_max = 1e4 * 1f64.max(theta0);
    let theta_min = 1e-4 * 1f64.max(theta0);
    let mut filter: Vec<(f64, f64)> = Vec::with_capacity(ipm.opts.max_iter.min(100_000) + 2);
    // IPOPT's filter reset heuristic: iterations in a row whose first trial met
    // the sufficient-decrease test but was rejected by the filter, and resets.
    let (mut filter_blocked, mut filter_resets) = (0usize, 0usize);
    let mut acceptable_count = 0;
    // The last iterate within the acceptable tolerance: IPOPT's
    // StoreAcceptablePoint, returned when the restoration phase fails later.
    let mut acceptable_point: Option<Iterate> = None;
    let mut spare_point: Option<Iterate> = Some(Iterate::sized(nw, m));
    let mut last = LastStep::default();
    let mut atb = vec![0.0; nw];
    let mut me = termination::Measures::default();
    me.sl.reserve(nw);
    me.su.reserve(nw);
    let mut step = newton::Step::sized(nw, m);
    let mut trials = line_search::Trials::sized(nw, m);
    // Ends the solve at the current iterate.
    macro_rules! end_here {
        ($status:expr, $iterations:expr, $message:expr) => {
            return finish(
                ipm,
                $status,
                &w,
                &y,
                &zl,
                &zu,
                $iterations,
                log,
                $message.into(),
            )
        };
    }

    for iter in 0..=ipm.opts.max_iter {
        ipm.jac_t(&y, &mut atb);
        termination::measure(ipm, (&w, &y, &zl, &zu), &c, &grad, &atb, &mut me);
        let acceptable = me.acceptable(ipm);
        if acceptable {
            store_acceptable(
                &mut acceptable_point,
                &mut spare_point,
                (&w, &y, &zl, &zu),
                iter,
            );
        }
        log.push(last.log_line(iter, f / ipm.obj_scale, &me, mu));
        if let (Some(show), Some(line)) = (&ipm.opts.on_iteration, log.last()) {
            (show.0)(line);
        }
        if me.optimal(ipm, &zl, &zu) {
            end_here!(Status::Optimal, iter, "optimal");
        }
        if acceptable {
            acceptable_count += 1;
            if acceptable_count >= ipm.opts.acceptable_iter {
                end_here!(Status::Acceptable, iter, "acceptable");
            }
        } else {
            acceptable_count = 0;
        }
        if iter == ipm.opts.max_iter {
            end_here!(Status::MaxIterations, iter, "iteration limit reached");
        }
        if !ipm.time_left() {
            end_here!(Status::MaxTime, iter, "time limit reached");
        }
        termination::update_barrier(ipm, &me, (&zl, &zu), &mut mu, &mut tau, &mut filter);
        let at = newton::At {
            w: &w,
            y: &y,
            zl: &zl,
            zu: &zu,
            c: &c,
            grad: &grad,
            atb: &atb,
            sl: &me.sl,
            su: &me.su,
        };
        if let Err((status, why)) = newton::step(ipm, &at, mu, tau, &mut step) {
            end_here!(status, iter, why);
        }
        let from = line_search::From {
            w: &w,
            f,
            c: &c,
            atb: &atb,
            filter: &filter,
            theta_max,
            theta_min,
        };
        let (clock, evals) = (Instant::now(), ipm.eval_seconds);
        let found = line_search::search(ipm, &from, &step, mu, tau, &mut trials);
        ipm.line_search_seconds += clock.elapsed().as_secs_f64() - (ipm.eval_seconds - evals);
        if found.blocked_by_filter
            && found
                .accepted
                .as_ref()
                .is_some_and(|t| t.alpha < step.alpha_max)
        {
            filter_blocked += 1;
        } else {
            filter_blocked = 0;
        }
        if filter_blocked >= FILTER_RESET_TRIGGER && filter_resets < MAX_FILTER_RESETS {
            filter.clear();
            filter_blocked = 0;
            filter_resets += 1;
        }
        let (theta, phi) = (found.theta, found.phi);
        let d_norm = norm_inf(&step.dw);
        let reg = (step.delta_w > 0.0).then_some(step.delta_w);
        match found.accepted {
            Some(trial) => {
                if !trial.f_type {
                    filter.push(((1.0 - GAMMA_THETA) * theta, phi - GAMMA_PHI * theta));
                }
                std::mem::swap(&mut w, &mut trials.w);
                ipm.move_bounds(&w, mu);
                f = trial.f;
                std::mem::swap(&mut c, &mut trials.c);
                let dy = if trial.soc { &trials.dy_soc } else { &step.dy };
                for i in 0..m {
                    y[i] += trial.alpha * dy[i];
                }
                for j in 0..nw {
                    zl[j] += step.alpha_z * step.dzl[j];
                    zu[j] += step.alpha_z * step.dzu[j];
                }
                last = LastStep {
                    alpha_pr: trial.alpha,
                    d_norm,
                    trials: found.trials,
                    tag: trial.tag,
                    reg,
                    alpha_du: step.alpha_z,
                };
                if ipm.p.stop_at(&w[..n]) {
                    end_here!(
                        Status::Stopped,
                        iter + 1,
                        "stopped at the problem's request"
                    );
                }
            }
            None => {
                // Feasibility restoration (section 3.3): see `restoration`.
                filter.push(((1.0 - GAMMA_THETA) * theta, phi - GAMMA_PHI * theta));
                let stuck = Stuck {
                    it: (&w, &y, &zl, &zu),
                    acceptable: acceptable_point.as_ref(),
                    iter,
                    viol_unscaled: me.viol_unscaled,
                    mu,
                    filter: &filter,
                    theta_max,
                };
                match restore(ipm, &stuck, &mut log) {
                    Ok(wr) => w = wr,
                    Err(solution) => return *solution,
                }
                f = ipm.f(&w);
                ipm.c(&w, &mut c);
                if !f.is_finite() || !finite(&c) {
                    end_here!(
                        Status::EvaluationError,
                        iter,
                        "a function is not finite after restoration"
                    );
                }
                (y, zl, zu) = fresh_multipliers(ipm, &w, mu, &mut grad);
                last = LastStep {
                    alpha_pr: 1.0,
                    d_norm,
                    trials: found.trials,
                    tag: 'r',
                    reg,
                    alpha_du: 1.0,
                };
            }
        }
        keep_multipliers_near_barrier(ipm, &w, mu, &mut zl, &mut zu);
        ipm.grad_f(&w, &mut grad);
        ipm.jac(&w);
        if !finite(&grad) || !finite(&ipm.jac_vals) {
            end_here!(
                Status::EvaluationError,
                iter,
                "a derivative is not finite at the accepted point"
            );
        }
    }
    unreachable!("the loop returns at max_iter")
}

/// An iterate where the line search found no step.
struct Stuck<'a> {
    it: (&'a [f64], &'a [f64], &'a [f64], &'a [f64]),
    /// The last iterate within the acceptable tolerance.
    acceptable: Option<&'a Iterate>,
    iter: usize,
    viol_unscaled: f64,
    mu: f64,
    filter: &'a [(f64, f64)],
    theta_max: f64,
}

/// After a failed line search: the restoration phase's point, or the solve's
/// end. As IPOPT, when the method cannot go on, the last iterate that met the
/// acceptable tolerance is returned as such (it may be this one).
fn restore<P: Problem + ?Sized>(
    ipm: &mut Ipm<'_, P>,
    stuck: &Stuck,
    log: &mut Vec<IterLog>,
) -> Result<Vec<f64>, Box<Solution>> {
    let iter = stuck.iter;
    let mut stalled = |ipm: &mut Ipm<'_, P>, failed: Status, msg: String| {
        let (status, msg, at) = match stuck.acceptable {
            Some(a) => (
                Status::Acceptable,
                format!(
                    "the step stalled; returned iteration {}, within the acceptable tolerance ({msg})",
                    a.iter
                ),
                (&a.w[..], &a.y[..], &a.zl[..], &a.zu[..]),
            ),
            None => (failed, msg, stuck.it),
        };
        let log = std::mem::take(log);
        Box::new(finish(ipm, status, at.0, at.1, at.2, at.3, iter, log, msg))
    };
    if !ipm.opts.restoration {
        return Err(stalled(
            ipm,
            Status::LineSearchFailed,
            "the line search failed".into(),
        ));
    }
    // At a point that is already feasible, the restoration phase has
    // nothing to restore and judges only the violation: from a near-optimal
    // warm start of the train it moved the elastic slacks to a point 1e5
    // times costlier, and the solve ended at a local optimum whose first
    // control drove the plant simulation out of its domain. As IPOPT when
    // "restoration phase is called at almost feasible point", the solve
    // stops there: with its acceptable iterate if it has one, else as a
    // failure (a closed loop then retries cold).
    if stuck.viol_unscaled
        <= ipm
            .opts
            .constr_viol_tol
            .min(ipm.opts.acceptable_constr_viol_tol)
    {
        return Err(stalled(
            ipm,
            Status::LineSearchFailed,
            "the line search failed at a feasible point".into(),
        ));
    }
    let (w, _, zl, zu) = stuck.it;
    let start = restoration::Start {
        w,
        zl,
        zu,
        mu: stuck.mu,
        filter: stuck.filter,
        theta_max: stuck.theta_max,
        iterations_left: ipm.opts.max_iter - iter,
    };
    match restoration::restore(ipm, start) {
        restoration::Outcome::Accepted(wr) => Ok(wr),
        restoration::Outcome::Infeasible => {
            let (w, y, zl, zu) = stuck.it;
            Err(Box::new(finish(
                ipm,
                Status::LocallyInfeasible,
                w,
                y,
                zl,
                zu,
                iter,
                std::mem::take(log),
                "the constraints are locally infeasible: the restoration phase converged to a point of nonzero violation".into(),
            )))
        }
        restoration::Outcome::Failed(msg) => Err(stalled(ipm, Status::RestorationFailed, msg)),
    }
}

/// What the iteration log's next line says about the step that led to it.
#[derive(Default)]
struct LastStep {
    alpha_pr: f64,
    d_norm: f64,
    trials: usize,
    tag: char,
    reg: Option<f64>,
    alpha_du: f64,
}

impl LastStep {
    fn log_line(
        &self,
        iter: usize,
        objective: f64,
        me: &termination::Measures,
        mu: f64,
    ) -> IterLog {
        IterLog {
            iter,
            objective,
            inf_pr: me.viol_unscaled,
            inf_du: me.du_unscaled,
            lg_mu: mu.log10(),
            d_norm: self.d_norm,
            lg_rg: self.reg.map(f64::log10),
            alpha_du: self.alpha_du,
            alpha_pr: self.alpha_pr,
            ls: self.trials,
            tag: self.tag,
        }
    }
}

/// Keep `(w, y, zl, zu)` as the last acceptable iterate (reusing the buffers:
/// late iterations are mostly acceptable).
fn store_acceptable(
    slot: &mut Option<Iterate>,
    spare: &mut Option<Iterate>,
    (w, y, zl, zu): (&[f64], &[f64], &[f64], &[f64]),
    iter: usize,
) {
    let mut a = slot
        .take()
        .or_else(|| spare.take())
        .unwrap_or_else(|| Iterate::sized(0, 0));
    a.w.clear();
    a.w.extend_from_slice(w);
    a.y.clear();
    a.y.extend_from_slice(y);
    a.zl.clear();
    a.zl.extend_from_slice(zl);
    a.zu.clear();
    a.zu.extend_from_slice(zu);
    a.iter = iter;
    *slot = Some(a);
}

/// Multipliers after the restoration phase: bound multipliers mu / slack
/// (at most 1e3), constraint multipliers by least squares; `grad` and the
/// Jacobian are evaluated at `w` on the way.
fn fresh_multipliers<P: Problem + ?Sized>(
    ipm: &mut Ipm<'_, P>,
    w: &[f64],
    mu: f64,
    grad: &mut [f64],
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let nw = ipm.nw;
    let (sl, su) = ipm.slacks(w);
    let (mut zl, mut zu) = (vec![0.0; nw], vec![0.0; nw]);
    for j in 0..nw {
        if ipm.has_l[j] {
            zl[j] = (mu / sl[j]).min(1e3);
        }
        if ipm.has_u[j] {
            zu[j] = (mu / su[j]).min(1e3);
        }
    }
    ipm.grad_f(w, grad);
    ipm.jac(w);
    let y = ls_multipliers(ipm, grad, &zl, &zu);
    (y, zl, zu)
}

/// Keep the bound multipliers near mu / slack (section 3.7, eq. 16).
fn keep_multipliers_near_barrier<P: Problem + ?Sized>(
    ipm: &Ipm<'_, P>,
    w: &[f64],
    mu: f64,
    zl: &mut [f64],
    zu: &mut [f64],
) {
    for j in 0..ipm.nw {
        if ipm.has_l[j] {
            let sl = w[j] - ipm.wl[j];
            zl[j] = zl[j]
                .min(KAPPA_SIGMA * mu / sl)
                .max(mu / (KAPPA_SIGMA * sl));
        }
        if ipm.has_u[j] {
            let su = ipm.wu[j] - w[j];
            zu[j] = zu[j]
                .min(KAPPA_SIGMA * mu / su)
                .max(mu / (KAPPA_SIGMA * su));
        }
    }
}

/// A stored iterate: primal (with slacks), constraint and bound multipliers.
struct Iterate {
    w: Vec<f64>,
    y: Vec<f64>,
    zl: Vec<f64>,
    zu: Vec<f64>,
    iter: usize,
}

impl Iterate {
    /// Empty, with room for an iterate of these sizes.
    fn sized(nw: usize, m: usize) -> Iterate {
        Iterate {
            w: Vec::with_capacity(nw),
            y: Vec::with_capacity(m),
            zl: Vec::with_capacity(nw),
            zu: Vec::with_capacity(nw),
            iter: 0,
        }
    }
}

/// The point a solve returns, its objective and its violation (bounds and
/// constraints, unscaled). The iterates live in bounds relaxed by
/// `bound_relax_factor`; projected into the bounds as given (IPOPT's
/// `honor_original_bounds`), a variable at a bound of 1e4 moves by up to 1e-4
/// and the constraints it enters move with it (HS106: a violation of 1e-2
/// where the iterate had 1e-9). The projection is returned only where it is
/// no more violated than the iterate itself, which otherwise is: its bounds
/// are violated by at most the relaxation.
fn returned_point<P: Problem + ?Sized>(ipm: &mut Ipm<'_, P>, w: &[f64]) -> (Vec<f64>, f64, f64) {
    let (xl, xu, gl, gu) = ipm.p.bounds();
    let iterate = ipm.x(w).to_vec();
    let projected: Vec<f64> = iterate
        .iter()
        .enumerate()
        .map(|(j, v)| v.max(xl[j]).min(xu[j]))
        .collect();
    let mut violation = |x: &[f64]| {
        let mut g = vec![0.0; ipm.m];
        ipm.p.constraints(x, &mut g);
        (0..ipm.m)
            .map(|i| (gl[i] - g[i]).max(g[i] - gu[i]).max(0.0))
            .chain((0..x.len()).map(|j| (xl[j] - x[j]).max(x[j] - xu[j]).max(0.0)))
            .fold(0.0f64, |a, v| {
                if v.is_nan() || a.is_nan() {
                    f64::NAN
                } else {
                    a.max(v)
                }
            })
    };
    let v_projected = violation(&projected);
    let (x, viol) = if projected == iterate || v_projected <= ipm.opts.constr_viol_tol.min(1e-8) {
        (projected, v_projected)
    } else {
        let v_iterate = violation(&iterate);
        if v_projected <= v_iterate {
            (projected, v_projected)
        } else {
            (iterate, v_iterate)
        }
    };
    let objective = ipm.p.objective(&x);
    (x, objective, viol)
}

#[allow(clippy::too_many_arguments)]
fn finish<P: Problem + ?Sized>(
    ipm: &mut Ipm<'_, P>,
    status: Status,
    w: &[f64],
    y: &[f64],
    zl: &[f64],
    zu: &[f64],
    iterations: usize,
    log: Vec<IterLog>,
    message: String,
) -> Solution {
    let n = ipm.n;
    let (x, objective, viol) = returned_point(ipm, w);
    let lambda: Vec<f64> = (0..ipm.m)
        .map(|i| y.get(i).copied().unwrap_or(0.0) * ipm.con_scale[i] / ipm.obj_scale)
        .collect();
    let dual = log.last().map_or(f64::NAN, |l| l.inf_du);
    let seconds = ipm.start.elapsed().as_secs_f64();
    let at_solution =
        if (ipm.opts.sensitivity || ipm.opts.keep_factorization) && status.is_success() {
            factor_at_solution(ipm, w, y, zl, zu)
        } else {
            None
        };
    let sensitivity = match &at_solution {
        Some((pd, _)) if ipm.opts.sensitivity => Some(sensitivities(ipm, pd)),
        _ => None,
    };
    if ipm.opts.keep_factorization {
        ipm.kept = at_solution;
    }
    Solution {
        status,
        x,
        lambda,
        z_lower: zl[..n.min(zl.len())]
            .iter()
            .map(|z| z / ipm.obj_scale)
            .collect(),
        z_upper: zu[..n.min(zu.len())]
            .iter()
            .map(|z| z / ipm.obj_scale)
            .collect(),
        objective,
        iterations,
        constraint_violation: viol,
        dual_infeasibility: dual,
        seconds,
        eval_seconds: ipm.eval_seconds,
        linear_solver_seconds: ipm.kkt.seconds,
        log,
        message,
        sensitivity,
        parametric: None,
        inertia_checks: ipm
            .opts
            .check_inertia
            .then(|| ipm.kkt.ldlt.inertia_checks()),
        delayed_pivots: ipm.kkt.delayed_pivots,
        objective_scaling: ipm.obj_scale,
        row_scaling: ipm.con_scale.clone(),
        times: solve_times(ipm, seconds),
    }
}

fn solve_times<P: Problem + ?Sized>(ipm: &Ipm<'_, P>, seconds: f64) -> SolveTimes {
    let k = &ipm.kkt;
    let analysis = k.ldlt.analysis_seconds();
    let mut t = SolveTimes {
        evaluations: ipm.eval_seconds,
        kkt_assembly: ipm.assembly_seconds,
        factorization: k.factor_seconds,
        symbolic_analysis: analysis.unwrap_or(0.0),
        backsolves: k.solve_seconds,
        line_search: ipm.line_search_seconds,
        other: 0.0,
        factorizations: k.factorizations,
        solves: k.backsolves,
        symbolic_analyses: usize::from(analysis.is_some()),
    };
    let parts = t.evaluations + t.kkt_assembly + t.factorization + t.backsolves + t.line_search;
    t.other = (seconds - parts).max(0.0);
    t
}

/// The KKT matrix at the solution, factored (the last iteration's was at the
/// iterate before), and the parameter derivatives there; with the seconds
/// the factorization took. None if no regularization gives the inertia.
fn factor_at_solution<P: Problem + ?Sized>(
    ipm: &mut Ipm<'_, P>,
    w: &[f64],
    y: &[f64],
    zl: &[f64],
    zu: &[f64],
) -> Option<(ParamDerivatives, f64)> {
    let clock = Instant::now();
    let (n, m) = (ipm.n, ipm.m);
    let (sl, su) = ipm.slacks(w);
    let sigma = ipm.sigma(&sl, &su, zl, zu);
    ipm.jac(w);
    ipm.hess(w, 1.0, y);
    ipm.factor(&sigma, ipm.opts.tol, 0.0)?;
    let x = w[..n].to_vec();
    let lam: Vec<f64> = (0..m).map(|i| y[i] * ipm.con_scale[i]).collect();
    let pd = ipm.p.parameter_derivatives(&x, ipm.obj_scale, &lam);
    Some((pd, clock.elapsed().as_secs_f64()))
}

/// Solve the factored KKT system at the solution once per parameter: K ds =
/// -d(KKT)/dp. The bound multipliers enter through Σ (at convergence, z/s is
/// large on active bounds, which fixes those variables to first order).
fn sensitivities<P: Problem + ?Sized>(ipm: &mut Ipm<'_, P>, pd: &ParamDerivatives) -> Sensitivity {
    let (n, m, nw) = (ipm.n, ipm.m, ipm.nw);
    let np = ipm.p.n_params();
    let mut dx_dp = Vec::with_capacity(np);
    let mut dlambda_dp = Vec::with_capacity(np);
    for k in 0..np {
        let mut rhs = vec![0.0; nw + m];
        for &(j, p, v) in &pd.mixed {
            if p == k {
                rhs[j] -= v;
            }
        }
        for &(i, p, v) in &pd.jacobian {
            if p == k {
                rhs[nw + i] -= ipm.con_scale[i] * v;
            }
        }
        ipm.solve_kkt(&mut rhs);
        dx_dp.push(rhs[..n].to_vec());
        dlambda_dp.push(
            (0..m)
                .map(|i| rhs[nw + i] * ipm.con_scale[i] / ipm.obj_scale)
                .collect(),
        );
    }
    Sensitivity { dx_dp, dlambda_dp }
}
