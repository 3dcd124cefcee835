//! The filter line search (Wächter & Biegler section 2.3) with second-order
//! corrections on the first trial (section 2.4).

use super::newton::Step;
use super::{
    finite, le, norm_1, Ipm, Trial, DELTA, ETA_PHI, GAMMA_ALPHA, GAMMA_PHI, GAMMA_THETA, KAPPA_SOC,
    P_MAX, S_PHI, S_THETA,
};
use crate::solve::problem::Problem;

/// How the search ended.
pub(super) struct Outcome {
    pub accepted: Option<Trial>,
    /// Step halvings tried.
    pub trials: usize,
    /// The first trial met the sufficient-decrease test but the filter
    /// rejected it (IPOPT's filter reset heuristic counts these).
    pub blocked_by_filter: bool,
    /// θ and φ_mu at the current iterate (the filter's new entry if needed).
    pub theta: f64,
    pub phi: f64,
}

/// The current iterate, the filter and its margins.
pub(super) struct From<'a> {
    pub w: &'a [f64],
    pub f: f64,
    pub c: &'a [f64],
    /// J'y.
    pub atb: &'a [f64],
    pub filter: &'a [(f64, f64)],
    pub theta_max: f64,
    pub theta_min: f64,
}

/// Backtrack along `step` from `from` for barrier `mu`.
pub(super) fn search<P: Problem + ?Sized>(
    ipm: &mut Ipm<'_, P>,
    from: &From,
    step: &Step,
    mu: f64,
    tau: f64,
) -> Outcome {
    let (m, nw) = (ipm.m, ipm.nw);
    let (w, c, dw, filter) = (from.w, from.c, &step.dw, from.filter);
    let theta = norm_1(c);
    let phi = ipm.phi(from.f, w, mu);
    let gphi_d: f64 = step.grad_phi.iter().zip(dw).map(|(a, b)| a * b).sum();
    let acceptable_to_filter = |th: f64, ph: f64| {
        th <= from.theta_max && filter.iter().all(|&(ft, fp)| th < ft || ph < fp)
    };
    let switching =
        |alpha: f64| gphi_d < 0.0 && alpha * (-gphi_d).powf(S_PHI) > DELTA * theta.powf(S_THETA);
    // Sufficient decrease: Armijo on φ in the switching (f-type) case, else
    // a decrease of θ or φ; and whether the step was f-type.
    let decreases = |tht: f64, pht: f64, alpha: f64| {
        if theta <= from.theta_min && switching(alpha) {
            (le(pht, phi + ETA_PHI * alpha * gphi_d, phi), true)
        } else {
            (
                tht <= (1.0 - GAMMA_THETA) * theta || le(pht, phi - GAMMA_PHI * theta, phi),
                false,
            )
        }
    };
    let alpha_min = {
        let base = if gphi_d < 0.0 {
            GAMMA_THETA
                .min(-GAMMA_PHI * theta / gphi_d)
                .min(DELTA * theta.powf(S_THETA) / (-gphi_d).powf(S_PHI))
        } else {
            GAMMA_THETA
        };
        GAMMA_ALPHA * base
    };
    let alpha_max = step.alpha_max;
    let mut alpha = alpha_max;
    let mut trials = 0;
    let mut accepted: Option<Trial> = None;
    let mut blocked_by_filter = false;
    let mut ct = vec![0.0; m];
    while alpha >= alpha_min.min(alpha_max) && alpha > 1e-16 {
        let wt: Vec<f64> = (0..nw).map(|j| w[j] + alpha * dw[j]).collect();
        let ft = ipm.f(&wt);
        ipm.c(&wt, &mut ct);
        if ft.is_finite() && finite(&ct) {
            let tht = norm_1(&ct);
            let pht = ipm.phi(ft, &wt, mu);
            let (ok, f_type) = decreases(tht, pht, alpha);
            if trials == 0 && ok && !acceptable_to_filter(tht, pht) {
                blocked_by_filter = true;
            }
            if ok && acceptable_to_filter(tht, pht) {
                accepted = Some(Trial {
                    w: wt,
                    f: ft,
                    c: ct.clone(),
                    f_type,
                    tag: if f_type { 'f' } else { 'h' },
                    alpha,
                    dy: step.dy.clone(),
                });
                break;
            }
            if trials == 0 && tht >= theta && m > 0 {
                accepted = second_order_correction(
                    ipm,
                    from,
                    step,
                    (mu, tau, alpha),
                    &ct,
                    tht,
                    &|th, ph| acceptable_to_filter(th, ph),
                    &|th, ph| decreases(th, ph, alpha),
                );
                if accepted.is_some() {
                    break;
                }
            }
        }
        alpha *= 0.5;
        trials += 1;
    }
    Outcome {
        accepted,
        trials,
        blocked_by_filter,
        theta,
        phi,
    }
}

/// Second-order corrections (section 2.4) after a first trial at `alpha`
/// that increased the violation to `theta_trial` (`c_trial` its constraints).
#[allow(clippy::too_many_arguments)]
fn second_order_correction<P: Problem + ?Sized>(
    ipm: &mut Ipm<'_, P>,
    from: &From,
    step: &Step,
    (mu, tau, alpha): (f64, f64, f64),
    c_trial: &[f64],
    theta_trial: f64,
    acceptable_to_filter: &dyn Fn(f64, f64) -> bool,
    decreases: &dyn Fn(f64, f64) -> (bool, bool),
) -> Option<Trial> {
    let (m, nw) = (ipm.m, ipm.nw);
    let (w, c) = (from.w, from.c);
    let mut c_soc: Vec<f64> = (0..m).map(|i| alpha * c[i] + c_trial[i]).collect();
    let mut theta_soc = theta_trial;
    for _ in 0..P_MAX {
        let mut r = vec![0.0; nw + m];
        for j in 0..nw {
            r[j] = -(step.grad_phi[j] + from.atb[j]);
        }
        for i in 0..m {
            r[nw + i] = -c_soc[i];
        }
        ipm.solve_kkt(&mut r);
        let dws = &r[..nw];
        let a_soc = ipm.alpha_primal(w, dws, tau);
        let ws: Vec<f64> = (0..nw).map(|j| w[j] + a_soc * dws[j]).collect();
        let fs = ipm.f(&ws);
        let mut cs = vec![0.0; m];
        ipm.c(&ws, &mut cs);
        if !fs.is_finite() || !finite(&cs) {
            return None;
        }
        let ths = norm_1(&cs);
        let phs = ipm.phi(fs, &ws, mu);
        let (ok, f_type) = decreases(ths, phs);
        if ok && acceptable_to_filter(ths, phs) {
            return Some(Trial {
                w: ws,
                f: fs,
                c: cs,
                f_type,
                tag: 's',
                alpha: a_soc,
                dy: r[nw..].to_vec(),
            });
        }
        let theta_old = theta_soc;
        theta_soc = ths;
        if theta_soc > KAPPA_SOC * theta_old {
            return None;
        }
        for i in 0..m {
            c_soc[i] = a_soc * c_soc[i] + cs[i];
        }
    }
    None
}
