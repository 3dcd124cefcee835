//! The filter line search (Wächter & Biegler section 2.3) with second-order
//! corrections on the first trial (section 2.4).

use super::newton::Step;
use super::{
    finite, le, norm_1, Ipm, DELTA, ETA_PHI, GAMMA_ALPHA, GAMMA_PHI, GAMMA_THETA, KAPPA_SOC, P_MAX,
    S_PHI, S_THETA,
};
use crate::solve::problem::Problem;

/// The search's buffers, reused from one iteration to the next: the trial
/// point (w and C(w)) the search ends on, and a second-order correction's.
#[derive(Default)]
pub(super) struct Trials {
    pub w: Vec<f64>,
    pub c: Vec<f64>,
    /// The multiplier step of an accepted second-order correction.
    pub dy_soc: Vec<f64>,
    c_soc: Vec<f64>,
    cs: Vec<f64>,
    ws: Vec<f64>,
    /// A correction's right-hand side, solved in place.
    r: Vec<f64>,
}

impl Trials {
    /// With room for `nw` variables and `m` rows: no search allocates.
    pub fn sized(nw: usize, m: usize) -> Trials {
        Trials {
            w: Vec::with_capacity(nw),
            c: Vec::with_capacity(m),
            dy_soc: Vec::with_capacity(m),
            c_soc: Vec::with_capacity(m),
            cs: Vec::with_capacity(m),
            ws: Vec::with_capacity(nw),
            r: Vec::with_capacity(nw + m),
        }
    }
}

/// An accepted trial point (its w and C(w) in [`Trials`]).
pub(super) struct Accepted {
    pub f: f64,
    /// An f-type step (does not augment the filter).
    pub f_type: bool,
    pub tag: char,
    pub alpha: f64,
    /// A second-order correction: its multiplier step is `Trials::dy_soc`,
    /// else the Newton step's.
    pub soc: bool,
}

/// How the search ended.
pub(super) struct Outcome {
    pub accepted: Option<Accepted>,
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
    tr: &mut Trials,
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
    let mut accepted: Option<Accepted> = None;
    let mut blocked_by_filter = false;
    tr.c.resize(m, 0.0);
    while alpha >= alpha_min.min(alpha_max) && alpha > 1e-16 {
        tr.w.clear();
        tr.w.extend((0..nw).map(|j| w[j] + alpha * dw[j]));
        let ft = ipm.f(&tr.w);
        ipm.c(&tr.w, &mut tr.c);
        if ft.is_finite() && finite(&tr.c) {
            let tht = norm_1(&tr.c);
            let pht = ipm.phi(ft, &tr.w, mu);
            let (ok, f_type) = decreases(tht, pht, alpha);
            if trials == 0 && ok && !acceptable_to_filter(tht, pht) {
                blocked_by_filter = true;
            }
            if ok && acceptable_to_filter(tht, pht) {
                accepted = Some(Accepted {
                    f: ft,
                    f_type,
                    tag: if f_type { 'f' } else { 'h' },
                    alpha,
                    soc: false,
                });
                break;
            }
            if trials == 0 && tht >= theta && m > 0 {
                accepted = second_order_correction(
                    ipm,
                    from,
                    step,
                    (mu, tau, alpha),
                    tr,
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
/// that increased the violation to `theta_trial` (its constraints in
/// `tr.c`); an accepted correction's point goes into `tr.w`, `tr.c`.
#[allow(clippy::too_many_arguments)]
fn second_order_correction<P: Problem + ?Sized>(
    ipm: &mut Ipm<'_, P>,
    from: &From,
    step: &Step,
    (mu, tau, alpha): (f64, f64, f64),
    tr: &mut Trials,
    theta_trial: f64,
    acceptable_to_filter: &dyn Fn(f64, f64) -> bool,
    decreases: &dyn Fn(f64, f64) -> (bool, bool),
) -> Option<Accepted> {
    let (m, nw) = (ipm.m, ipm.nw);
    let (w, c) = (from.w, from.c);
    tr.c_soc.clear();
    tr.c_soc.extend((0..m).map(|i| alpha * c[i] + tr.c[i]));
    tr.cs.resize(m, 0.0);
    let mut theta_soc = theta_trial;
    for _ in 0..P_MAX {
        let mut r = std::mem::take(&mut tr.r);
        r.clear();
        r.extend((0..nw).map(|j| -(step.grad_phi[j] + from.atb[j])));
        r.extend(tr.c_soc.iter().map(|v| -v));
        ipm.solve_kkt(&mut r);
        let dws = &r[..nw];
        let a_soc = ipm.alpha_primal(w, dws, tau);
        tr.ws.clear();
        tr.ws.extend((0..nw).map(|j| w[j] + a_soc * dws[j]));
        let fs = ipm.f(&tr.ws);
        ipm.c(&tr.ws, &mut tr.cs);
        if !fs.is_finite() || !finite(&tr.cs) {
            tr.r = r;
            return None;
        }
        let ths = norm_1(&tr.cs);
        let phs = ipm.phi(fs, &tr.ws, mu);
        let (ok, f_type) = decreases(ths, phs);
        if ok && acceptable_to_filter(ths, phs) {
            std::mem::swap(&mut tr.w, &mut tr.ws);
            std::mem::swap(&mut tr.c, &mut tr.cs);
            tr.dy_soc.clear();
            tr.dy_soc.extend_from_slice(&r[nw..]);
            tr.r = r;
            return Some(Accepted {
                f: fs,
                f_type,
                tag: 's',
                alpha: a_soc,
                soc: true,
            });
        }
        tr.r = r;
        let theta_old = theta_soc;
        theta_soc = ths;
        if theta_soc > KAPPA_SOC * theta_old {
            return None;
        }
        for i in 0..m {
            tr.c_soc[i] = a_soc * tr.c_soc[i] + tr.cs[i];
        }
    }
    None
}
