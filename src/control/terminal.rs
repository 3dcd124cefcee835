//! Quasi-infinite-horizon terminal conditions by the thesis's sampling method
//! (sections 4.2.1 and 6.2.1): linearize the one-step map at the setpoint, solve
//! the discrete Riccati equation with Q~ = (1 + rho_x) Q and R~ = (1 + rho_u) R,
//! simulate one step under the LQR law from sampled initial states, fit the
//! nonlinearity bound |phi(x)| <= M |x|^q as a valid upper bound in log-log
//! space (an LP), and take the terminal radius min(c_f, c_u) from eq. 4.16 (6.2
//! when rho_x = rho_u = 0).
//!
//! Invariants: the fitted bound holds at every sample that was simulated (the
//! LP's constraints); samples the plant cannot simulate are counted, never
//! silently used; a sigma_max(A_K) >= 1, for which the bound (4.12) is void, is
//! an error, not a radius.

use super::plant::{Plant, PlantOptions};
use crate::expr::kernel::{KernelId, Slot};
use crate::jit::evaluator::Part;
use crate::jit::ModelCode;
use crate::model::{Model, Scenario, Scheduled, SetpointSpec, SigmaRule, VarId, VarKind};
use crate::transcribe::scenario::{base_values, point_values, stage_costs};
use crate::transcribe::{OcpSpec, QihSettings, TerminalSpec};
use nalgebra::{DMatrix, DVector};
use rand::Rng;
use serde::Serialize;

/// The quadratic stage cost around the setpoint: L = dx'Q dx + du'R du.
#[derive(Debug, Clone)]
pub struct Weights {
    pub q: DMatrix<f64>,
    pub r: DMatrix<f64>,
}

/// Solve the discrete algebraic Riccati equation
/// A'PA - P - A'PB (B'PB + R)^-1 B'PA + Q = 0 by the structured doubling
/// algorithm (quadratic convergence; Chu, Fan, Lin 2005).
pub fn dare(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<DMatrix<f64>, String> {
    let n = a.nrows();
    let r_inv = r
        .clone()
        .try_inverse()
        .ok_or("R is singular: the LQR needs a positive definite control weight")?;
    let mut ak = a.clone();
    let mut g = b * r_inv * b.transpose();
    let mut h = q.clone();
    let eye = DMatrix::<f64>::identity(n, n);
    for _ in 0..100 {
        let w = &eye + &g * &h;
        let lu = w.lu();
        let w_inv_a = lu
            .solve(&ak)
            .ok_or("the Riccati iteration met a singular matrix")?;
        let w_inv_g = lu
            .solve(&g)
            .ok_or("the Riccati iteration met a singular matrix")?;
        let a_next = &ak * &w_inv_a;
        let g_next = &g + &ak * &w_inv_g * ak.transpose();
        let h_next = &h + ak.transpose() * &h * &w_inv_a;
        let change = (&h_next - &h).norm() / h_next.norm().max(1e-300);
        ak = a_next;
        g = g_next;
        h = h_next;
        if !change.is_finite() {
            return Err("the Riccati iteration diverged: is (A, B) stabilizable?".into());
        }
        if change < 1e-14 {
            let p = (&h + h.transpose()) * 0.5;
            return Ok(p);
        }
    }
    Err("the Riccati iteration did not converge in 100 doublings".into())
}

/// The LQR gain K = (R + B'PB)^-1 B'PA of the law u = -K x.
pub fn lqr_gain(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    r: &DMatrix<f64>,
    p: &DMatrix<f64>,
) -> Result<DMatrix<f64>, String> {
    let lhs = r + b.transpose() * p * b;
    lhs.lu()
        .solve(&(b.transpose() * p * a))
        .ok_or_else(|| "R + B'PB is singular".to_string())
}

/// c_f of eq. 4.16: the radius within which the LQR law decreases psi(x) =
/// x'Px (by x'Wx with rho > 0) despite the nonlinearity bound M|x|^q.
pub fn c_f(sigma: f64, lambda_max: f64, lambda_min: f64, m: f64, q: f64) -> f64 {
    let lp = lambda_max / (1.0 - sigma * sigma);
    let root = ((sigma * lp).powi(2) + lambda_min * lp).sqrt();
    ((-sigma * lp + root) / (lp * m)).powf(1.0 / (q - 1.0))
}

/// The nonlinearity bound's fit: ln|phi| <= ln M + q ln|x| at every sample,
/// with the least total slack (an LP solved by clarabel). q >= Q_MIN keeps
/// eq. 4.16's exponent 1/(q - 1) finite.
pub fn fit_bound(points: &[(f64, f64)]) -> Result<(f64, f64), String> {
    use super::lp::{minimize, Row};
    if points.len() < 2 {
        return Err("the bound needs at least two simulated samples".into());
    }
    let n = points.len() as f64;
    let mean_l = points.iter().map(|p| p.0).sum::<f64>() / n;
    // Variables (ln M, q). Rows: -lnM - q l_i <= -y_i, and -q <= -Q_MIN.
    let mut rows: Vec<Row> = points
        .iter()
        .map(|&(l, y)| Row {
            a: vec![(0, -1.0), (1, -l)],
            b: -y,
        })
        .collect();
    rows.push(Row {
        a: vec![(1, -1.0)],
        b: -Q_MIN,
    });
    let x = minimize(&[1.0, mean_l], &rows).map_err(|e| format!("the bound's {e}"))?;
    let (ln_m, q) = (x[0], x[1]);
    // The LP is solved to a tolerance: lift ln M so that every sample is covered.
    let lift = points
        .iter()
        .map(|&(l, y)| y - (ln_m + q * l))
        .fold(0.0f64, f64::max);
    Ok((ln_m + lift, q))
}

/// Smallest exponent of the bound (4.16 needs q > 1).
pub const Q_MIN: f64 = 1.001;

/// What `nmpcc terminal` reports.
#[derive(Debug, Clone, Serialize)]
pub struct TerminalRegion {
    #[serde(rename = "M")]
    pub m: f64,
    pub q: f64,
    pub c_f: f64,
    pub c_u: f64,
    /// The control whose bound sets c_u.
    pub c_u_control: Option<String>,
    /// min(c_f, c_u), or the scenario's given radius.
    pub radius: f64,
    #[serde(rename = "sigma_max_AK")]
    pub sigma_max_ak: f64,
    #[serde(rename = "spectral_radius_AK")]
    pub spectral_radius_ak: f64,
    /// Which of the two entered c_f: `singular_value` or `spectral_radius`.
    pub sigma_rule: &'static str,
    /// lambda_max of W~ = Q~ + K'R~K (of W = Q + K'RK when rho = 0).
    #[serde(rename = "lambda_max_W")]
    pub lambda_max_w: f64,
    /// lambda_min of Delta W = rho_x Q + K' rho_u R K (of W when rho = 0).
    #[serde(rename = "lambda_min_W")]
    pub lambda_min_w: f64,
    pub samples: usize,
    pub failed_samples: usize,
    /// (ln|x - x_ss|, ln|phi|) per simulated sample, for the plot.
    #[serde(skip)]
    pub points: Vec<(f64, f64)>,
    #[serde(skip)]
    pub p: DMatrix<f64>,
    #[serde(skip)]
    pub k: DMatrix<f64>,
    /// The one-step map's A and B at the setpoint (`terminal --linearization`).
    #[serde(skip)]
    pub a: DMatrix<f64>,
    #[serde(skip)]
    pub b: DMatrix<f64>,
}

/// The linear-quadratic data at a setpoint.
#[derive(Debug, Clone)]
pub struct Linearization {
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub weights: Weights,
}

/// Q and R from the Hessian of the objective's stage costs at the setpoint
/// (L = dx'Q dx + du'R du, so the Hessian is 2Q, 2R); terminal costs are not
/// part of L and are left out. A move `delta(u)` is zero at steady state
/// and along the LQR's constant-gain tail it is not: the weights take it as
/// zero (previous(u) = u), so a move penalty does not enter P or the region.
pub fn weights(
    code: &ModelCode,
    objective: &[(f64, KernelId)],
    setpoint: &[f64],
) -> Result<Weights, String> {
    let ModelCode { model, set, ev } = code;
    let states: Vec<VarId> = model.vars_of(VarKind::State).map(|(v, _)| v).collect();
    let controls: Vec<VarId> = model.vars_of(VarKind::Control).map(|(v, _)| v).collect();
    let (nx, nu) = (states.len(), controls.len());
    let mut q = DMatrix::zeros(nx, nx);
    let mut r = DMatrix::zeros(nu, nu);
    let mut inputs = set.layout.default_inputs(model);
    for (i, &value) in setpoint.iter().enumerate().take(model.vars.len()) {
        let v = VarId(i as u32);
        inputs[set.layout.var(v) as usize] = value;
        inputs[set.layout.setpoint(v) as usize] = value;
        inputs[set.layout.previous(v) as usize] = value;
    }
    let mut scratch = Vec::new();
    for (w, kern) in stage_costs(model, set, objective) {
        let kernel = set.get(kern);
        let mut h = vec![0.0; kernel.hess.nnz()];
        ev.eval(
            kern.index(),
            Part::Hess,
            &inputs,
            &[w],
            &mut h,
            &mut scratch,
        );
        let place = |c: u32| -> Option<(bool, usize)> {
            match set.layout.slot(kernel.columns[c as usize]) {
                Slot::Var(v) | Slot::Previous(v) => {
                    if let Some(i) = states.iter().position(|s| *s == v) {
                        Some((true, i))
                    } else {
                        controls.iter().position(|s| *s == v).map(|i| (false, i))
                    }
                }
                _ => None,
            }
        };
        for (e, &(rr, cc)) in kernel.hess.entries.iter().enumerate() {
            match (place(rr), place(cc)) {
                (Some((true, i)), Some((true, j))) => {
                    q[(i, j)] += 0.5 * h[e];
                    if i != j {
                        q[(j, i)] += 0.5 * h[e];
                    }
                }
                (Some((false, i)), Some((false, j))) => {
                    // An entry of u and previous(u) folds onto the diagonal twice.
                    let times = if rr != cc && i == j { 2.0 } else { 1.0 };
                    r[(i, j)] += times * 0.5 * h[e];
                    if i != j {
                        r[(j, i)] += 0.5 * h[e];
                    }
                }
                (Some(_), Some(_)) if h[e] != 0.0 => {
                    return Err(format!(
                        "{} couples states and controls; the LQR here takes L = x'Qx + u'Ru",
                        kernel.name
                    ))
                }
                (None, _) | (_, None) if h[e] != 0.0 => {
                    return Err(format!(
                        "{} depends on algebraic variables; the LQR weights need a cost of states and controls",
                        kernel.name
                    ))
                }
                _ => {}
            }
        }
    }
    Ok(Weights { q, r })
}

/// A, B of the one-step map at the setpoint, with the plant.
pub fn linearize(
    model: &Model,
    plant: &mut Plant,
    setpoint: &[f64],
    step: f64,
    opts: &PlantOptions,
) -> Result<(DMatrix<f64>, DMatrix<f64>), String> {
    set_inputs(model, plant, setpoint);
    let xs = values_of(model, setpoint, VarKind::State);
    let zs = values_of(model, setpoint, VarKind::Algebraic);
    let (_, a, b) = plant
        .linearize(&xs, &zs, step, opts)
        .map_err(|e| format!("linearizing at the setpoint: {e}"))?;
    Ok((a, b))
}

fn values_of(model: &Model, all: &[f64], kind: VarKind) -> Vec<f64> {
    model.vars_of(kind).map(|(v, _)| all[v.index()]).collect()
}

/// Controls and disturbances of the plant at their values in `point`.
fn set_inputs(model: &Model, plant: &mut Plant, point: &[f64]) {
    for (i, var) in model.vars.iter().enumerate() {
        if matches!(var.kind, VarKind::Control | VarKind::Disturbance) {
            plant.set_input(VarId(i as u32), point[i]);
        }
    }
}

/// How to sample the initial states.
#[derive(Debug, Clone)]
pub struct Sampling {
    pub count: usize,
    /// Largest |x - x_ss| sampled.
    pub radius: f64,
    pub seed: u64,
    /// Worker threads (each with its own native code).
    pub threads: usize,
}

/// LQR data at a setpoint: P, K and the eigen/singular values of eq. 4.16.
#[derive(Debug, Clone)]
pub struct Lqr {
    /// The linearization it was computed from.
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub p: DMatrix<f64>,
    pub k: DMatrix<f64>,
    /// A_K = A - BK, the closed loop's linear part.
    pub a_k: DMatrix<f64>,
    pub sigma_max_ak: f64,
    /// The spectral radius of A_K (<= sigma_max; < 1 for a stabilizing K).
    pub spectral_radius_ak: f64,
    pub lambda_max_w: f64,
    pub lambda_min_w: f64,
}

pub fn lqr(lin: &Linearization, rho_x: f64, rho_u: f64) -> Result<Lqr, String> {
    let (q, r) = (&lin.weights.q, &lin.weights.r);
    let q_t = q * (1.0 + rho_x);
    let r_t = r * (1.0 + rho_u);
    let p = dare(&lin.a, &lin.b, &q_t, &r_t)?;
    let k = lqr_gain(&lin.a, &lin.b, &r_t, &p)?;
    let a_k = &lin.a - &lin.b * &k;
    let sigma_max_ak = a_k.singular_values().iter().fold(0.0f64, |m, v| m.max(*v));
    let spectral_radius_ak = a_k
        .complex_eigenvalues()
        .iter()
        .fold(0.0f64, |m, e| m.max(e.norm()));
    let sym_eig =
        |m: DMatrix<f64>| nalgebra::SymmetricEigen::new((&m + m.transpose()) * 0.5).eigenvalues;
    let w_tilde = &q_t + k.transpose() * &r_t * &k;
    let (lambda_max_w, lambda_min_w) = if rho_x == 0.0 && rho_u == 0.0 {
        let e = sym_eig(w_tilde);
        (e.max(), e.min())
    } else {
        let dw = q * rho_x + k.transpose() * (r * rho_u) * &k;
        (sym_eig(w_tilde).max(), sym_eig(dw).min())
    };
    Ok(Lqr {
        a: lin.a.clone(),
        b: lin.b.clone(),
        p,
        k,
        a_k,
        sigma_max_ak,
        spectral_radius_ak,
        lambda_max_w,
        lambda_min_w,
    })
}

/// c_u: the largest |x| for which u_ss - K x stays within the control bounds,
/// with the control whose bound sets it (None if no bound does).
pub fn c_u(model: &Model, k: &DMatrix<f64>, setpoint: &[f64]) -> (f64, Option<String>) {
    model
        .vars_of(VarKind::Control)
        .enumerate()
        .map(|(i, (v, var))| {
            let us = setpoint[v.index()];
            let room = (var.hi - us).min(us - var.lo);
            let gain = k.row(i).norm();
            let c = if gain == 0.0 {
                f64::INFINITY
            } else {
                room.max(0.0) / gain
            };
            (c, var.name.as_str())
        })
        .fold((f64::INFINITY, None), |best, (c, name)| {
            if c < best.0 {
                (c, Some(name.to_string()))
            } else {
                best
            }
        })
}

/// One-step simulations under the LQR law from the sampled states
/// `indices` of the set, in index order. Runs on `threads` threads;
/// `done` sees each sample as it finishes.
#[allow(clippy::too_many_arguments)]
pub(crate) fn sample_nonlinearity(
    code: &ModelCode,
    setpoint: &[f64],
    step: f64,
    lqr: &Lqr,
    sampling: &Sampling,
    indices: &[usize],
    done: &(dyn Fn(&RegionSample) + Sync),
) -> Result<Vec<RegionSample>, String> {
    let model: &Model = &code.model;
    let xs = values_of(model, setpoint, VarKind::State);
    let us = values_of(model, setpoint, VarKind::Control);
    let zs = values_of(model, setpoint, VarKind::Algebraic);
    let controls: Vec<VarId> = model.vars_of(VarKind::Control).map(|(v, _)| v).collect();
    let nx = xs.len();
    let set = super::sampling::SampleSet {
        seed: sampling.seed,
        count: sampling.count,
    };
    let init = || -> Result<Plant, String> {
        let mut plant = Plant::new(code).map_err(|e| e.0)?;
        set_inputs(model, &mut plant, setpoint);
        Ok(plant)
    };
    let opts = PlantOptions::default();
    // One sample: (ln|x - x_ss|, ln|phi|), or None where the plant failed.
    let job = |plant: &mut Plant, i: usize| -> Option<(f64, f64)> {
        let mut rng = set.rng(i);
        let dir = DVector::from_fn(nx, |_, _| super::standard_normal(&mut rng));
        let norm = dir.norm().max(1e-300);
        // |x| log-uniform over three decades: the fit needs every scale.
        let radius = sampling.radius * 10f64.powf(-3.0 * rng.gen::<f64>());
        let d = dir * (radius / norm);
        let du = &lqr.k * &d;
        for (c, v) in controls.iter().enumerate() {
            plant.set_input(*v, us[c] - du[c]);
        }
        let x0: Vec<f64> = (0..nx).map(|s| xs[s] + d[s]).collect();
        let next = plant.integrate(&x0, &zs, step, &opts).ok()?;
        let lin = &lqr.a_k * &d;
        let phi = (0..nx)
            .map(|s| (next.x[s] - xs[s] - lin[s]).powi(2))
            .sum::<f64>()
            .sqrt();
        (phi > 0.0 && phi.is_finite()).then(|| (d.norm().ln(), phi.ln()))
    };
    let job = |plant: &mut Plant, index: usize| RegionSample {
        index,
        point: job(plant, index),
    };
    let finished = |_: usize, s: &RegionSample| done(s);
    let results = super::sampling::run(indices, sampling.threads, &init, &job, &finished)?;
    Ok(results.into_iter().map(|(_, s)| s).collect())
}

/// One one-step simulation of a region's sample set: (ln|x − x_ss|,
/// ln|phi|), or None where the plant could not simulate it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegionSample {
    pub index: usize,
    pub point: Option<(f64, f64)>,
}

/// The LQR data at a setpoint: the plant's one-step map linearized there, Q
/// and R from the objective's Hessian, weighted by (1 + rho).
pub(crate) fn lqr_at(
    code: &ModelCode,
    objective: &[(f64, KernelId)],
    setpoint: &[f64],
    step: f64,
    rho: (f64, f64),
) -> Result<Lqr, String> {
    let ModelCode { model, .. } = code;
    let mut plant = Plant::new(code).map_err(|e| e.0)?;
    let (a, b) = linearize(model, &mut plant, setpoint, step, &PlantOptions::default())?;
    let weights = weights(code, objective, setpoint)?;
    lqr(&Linearization { a, b, weights }, rho.0, rho.1)
}

/// The LQR of a scenario at its first setpoint, without sampling: the
/// scenario's rho_x, rho_u where it has QIH terminal conditions, none
/// otherwise (`nmpcc lqr`).
pub fn lqr_for_scenario(code: &ModelCode, spec: &OcpSpec) -> Result<Lqr, String> {
    let rho = qih_settings(spec).map_or((0.0, 0.0), |q| (q.rho_x, q.rho_u));
    lqr_at(code, &spec.terminal_costs(), &spec.setpoint, spec.step, rho)
}

/// The whole construction at one setpoint.
#[allow(clippy::too_many_arguments)]
pub(crate) fn construct(
    code: &ModelCode,
    objective: &[(f64, KernelId)],
    setpoint: &[f64],
    step: f64,
    rho: (f64, f64),
    sigma_rule: SigmaRule,
    sampling: &Sampling,
    given_radius: Option<f64>,
    progress: &(dyn Fn() + Sync),
) -> Result<TerminalRegion, String> {
    let ModelCode { model, .. } = code;
    let lq = lqr_at(code, objective, setpoint, step, rho)?;
    let all: Vec<usize> = (0..sampling.count).collect();
    let samples = sample_nonlinearity(code, setpoint, step, &lq, sampling, &all, &|_| progress())?;
    fitted_region(model, setpoint, &lq, sigma_rule, given_radius, &samples)
}

/// The region from simulated samples (in index order): the bound fitted to
/// them, then c_f, c_u and the radius.
fn fitted_region(
    model: &Model,
    setpoint: &[f64],
    lq: &Lqr,
    sigma_rule: SigmaRule,
    given_radius: Option<f64>,
    samples: &[RegionSample],
) -> Result<TerminalRegion, String> {
    let points: Vec<(f64, f64)> = samples.iter().filter_map(|s| s.point).collect();
    let failed = samples.len() - points.len();
    let (ln_m, q) = fit_bound(&points)?;
    region(
        model,
        setpoint,
        lq,
        sigma_rule,
        ln_m.exp(),
        q,
        given_radius,
        points,
        failed,
    )
}

/// c_f, c_u and the radius from the LQR data and a nonlinearity bound.
#[allow(clippy::too_many_arguments)]
pub fn region(
    model: &Model,
    setpoint: &[f64],
    lq: &Lqr,
    sigma_rule: SigmaRule,
    m: f64,
    q: f64,
    given_radius: Option<f64>,
    points: Vec<(f64, f64)>,
    failed: usize,
) -> Result<TerminalRegion, String> {
    let sigma = match sigma_rule {
        SigmaRule::SingularValue => lq.sigma_max_ak,
        SigmaRule::SpectralRadius => lq.spectral_radius_ak,
    };
    // A given radius needs no c_f: with sigma >= 1 eq. 4.16 has none to give
    // (reported as null), and the region is the one given.
    if sigma >= 1.0 && given_radius.is_none() {
        let hint = match sigma_rule {
            SigmaRule::SingularValue if lq.spectral_radius_ak < 1.0 => {
                "; `qih(..., sigma = spectral_radius)` uses the spectral radius instead, as the thesis's tables do (a heuristic: the region is then not proven invariant), or give `radius`. The largest singular value depends on the states' units where the spectral radius does not: on a model whose states differ by orders of magnitude, see `nmpcc lqr` for A - BK"
            }
            _ => "; give `radius` in the scenario (`nmpcc lqr` shows A - BK)",
        };
        return Err(format!(
            "sigma_max(A - BK) = {:.6} >= 1 (spectral radius {:.6}, lambda_max_W = {:.6}, lambda_min_W = {:.6}): the bound (4.12) on P does not hold, so eq. 4.16 gives no region{hint}",
            lq.sigma_max_ak, lq.spectral_radius_ak, lq.lambda_max_w, lq.lambda_min_w
        ));
    }
    let c_f = if sigma < 1.0 {
        c_f(sigma, lq.lambda_max_w, lq.lambda_min_w, m, q)
    } else {
        f64::NAN
    };
    let (c_u, c_u_control) = c_u(model, &lq.k, setpoint);
    Ok(TerminalRegion {
        m,
        q,
        c_f,
        c_u,
        c_u_control,
        radius: given_radius.unwrap_or(c_f.min(c_u)),
        sigma_max_ak: lq.sigma_max_ak,
        spectral_radius_ak: lq.spectral_radius_ak,
        sigma_rule: sigma_rule.keyword(),
        lambda_max_w: lq.lambda_max_w,
        lambda_min_w: lq.lambda_min_w,
        samples: points.len() + failed,
        failed_samples: failed,
        points,
        p: lq.p.clone(),
        k: lq.k.clone(),
        a: lq.a.clone(),
        b: lq.b.clone(),
    })
}

fn qih_settings(spec: &OcpSpec) -> Option<QihSettings> {
    spec.qih().copied()
}

/// Default radius of the sampled ball: a tenth of the setpoint's size (at
/// least 0.1), when the scenario gives no `sample_radius`.
fn default_sample_radius(model: &Model, setpoint: &[f64]) -> f64 {
    let xs = values_of(model, setpoint, VarKind::State);
    0.1 * xs.iter().map(|v| v * v).sum::<f64>().sqrt().max(1.0)
}

/// The terminal region of a scenario at its first setpoint (`None` if the
/// scenario has no QIH terminal conditions). `samples` and `seed` override the
/// scenario's.
#[allow(clippy::too_many_arguments)]
pub fn for_scenario(
    code: &ModelCode,
    spec: &OcpSpec,
    seed: u64,
    samples: Option<usize>,
    threads: usize,
    progress: &(dyn Fn() + Sync),
) -> Result<Option<TerminalRegion>, String> {
    let Some(qih) = qih_settings(spec) else {
        return Ok(None);
    };
    let sampling = scenario_sampling(code, spec, seed, samples, threads)?;
    construct(
        code,
        &spec.terminal_costs(),
        &spec.setpoint,
        spec.step,
        (qih.rho_x, qih.rho_u),
        qih.sigma,
        &sampling,
        qih.radius,
        progress,
    )
    .map(Some)
}

/// How a scenario's region is sampled (its QIH settings; `samples` and
/// `seed` override the scenario's).
pub fn scenario_sampling(
    code: &ModelCode,
    spec: &OcpSpec,
    seed: u64,
    samples: Option<usize>,
    threads: usize,
) -> Result<Sampling, String> {
    let qih = qih_settings(spec).ok_or("the scenario has no QIH terminal conditions")?;
    Ok(Sampling {
        count: samples.unwrap_or(qih.samples),
        radius: qih
            .sample_radius
            .unwrap_or_else(|| default_sample_radius(&code.model, &spec.setpoint)),
        seed,
        threads,
    })
}

/// The one-step simulations `indices` of a scenario's sample set at its
/// first setpoint (one shard of `nmpcc terminal --shard`).
pub fn scenario_samples(
    code: &ModelCode,
    spec: &OcpSpec,
    sampling: &Sampling,
    indices: &[usize],
    done: &(dyn Fn(&RegionSample) + Sync),
) -> Result<Vec<RegionSample>, String> {
    let lq = lqr_for_scenario(code, spec)?;
    sample_nonlinearity(
        code,
        &spec.setpoint,
        spec.step,
        &lq,
        sampling,
        indices,
        done,
    )
}

/// A scenario's region at its first setpoint from samples simulated before
/// (merged shards, in index order): the same region as sampling them here.
pub fn scenario_region_from(
    code: &ModelCode,
    spec: &OcpSpec,
    samples: &[RegionSample],
) -> Result<TerminalRegion, String> {
    let qih = qih_settings(spec).ok_or("the scenario has no QIH terminal conditions")?;
    let lq = lqr_for_scenario(code, spec)?;
    fitted_region(
        &code.model,
        &spec.setpoint,
        &lq,
        qih.sigma,
        qih.radius,
        samples,
    )
}

/// The region at a new setpoint with the first one's nonlinearity bound (the
/// thesis's 4.28 with Assumption 29(E): M and q do not depend on the setpoint;
/// the linearization, Riccati solution and eigenvalues are recomputed).
pub(crate) fn at_new_setpoint(
    code: &ModelCode,
    spec: &OcpSpec,
    first: &TerminalRegion,
) -> Result<TerminalRegion, String> {
    from_bound(code, spec, first.m, first.q)
}

/// The region at the spec's setpoint from a given nonlinearity bound
/// |phi| <= M |x|^q, without sampling: a bound fitted once (Assumption 29(E)),
/// or a published one (`nmpcc terminal --bound M,q`).
pub(crate) fn from_bound(
    code: &ModelCode,
    spec: &OcpSpec,
    m: f64,
    q: f64,
) -> Result<TerminalRegion, String> {
    let ModelCode { model, .. } = code;
    let qih = qih_settings(spec).ok_or("the scenario has no QIH terminal conditions")?;
    let lq = lqr_for_scenario(code, spec)?;
    region(
        model,
        &spec.setpoint,
        &lq,
        qih.sigma,
        m,
        q,
        qih.radius,
        Vec::new(),
        0,
    )
}

/// The regions at a scenario's later setpoints (4.28, with the first region's
/// M and q), each with the step it takes effect: the same setpoints the closed
/// loop computes, with the disturbances scheduled up to that step.
pub fn along_schedule(
    code: &ModelCode,
    sc: &Scenario,
    spec: &OcpSpec,
    first: &TerminalRegion,
) -> Result<Vec<(usize, TerminalRegion)>, String> {
    let ModelCode { model, .. } = code;
    let mut later: Vec<&Scheduled<SetpointSpec>> =
        sc.setpoints.iter().filter(|s| s.at > 0).collect();
    later.sort_by_key(|s| s.at);
    let mut out = Vec::with_capacity(later.len());
    for s in later {
        let mut nominal = base_values(model, sc);
        let mut changes: Vec<_> = sc
            .disturbance_steps
            .iter()
            .filter(|d| d.at > 0 && d.at <= s.at)
            .collect();
        changes.sort_by_key(|d| d.at);
        for d in changes {
            for &(v, val) in &d.value {
                nominal[v.index()] = val;
            }
        }
        let mut at = spec.clone();
        at.setpoint = point_values(code, &s.value, &nominal)
            .map_err(|e| format!("setpoint at step {}: {e}", s.at))?;
        let region = at_new_setpoint(code, &at, first)
            .map_err(|e| format!("terminal region at step {}: {e}", s.at))?;
        out.push((s.at, region));
    }
    Ok(out)
}

impl TerminalRegion {
    /// What the transcription needs.
    pub fn spec(&self) -> TerminalSpec {
        TerminalSpec {
            p: self.p.transpose().iter().copied().collect(),
            radius: self.radius,
        }
    }
}
