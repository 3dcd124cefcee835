//! The optimality error (Wächter & Biegler section 2.1), IPOPT's unscaled
//! tests, and the barrier update that follows from them (section 3.1).

use super::{
    norm_1, norm_inf, Ipm, BARRIER_TOL_FACTOR, KAPPA_EPS, KAPPA_MU, S_MAX, TAU_MIN, THETA_MU,
};
use crate::solve::problem::Problem;

/// The measures of one iterate that termination and the barrier update read.
#[derive(Default)]
pub(super) struct Measures {
    pub sl: Vec<f64>,
    pub su: Vec<f64>,
    pub inf_du: f64,
    pub inf_pr: f64,
    pub s_d: f64,
    pub s_c: f64,
    /// The scaled optimality error E_0.
    pub e0: f64,
    /// The largest constraint violation, unscaled.
    pub viol_unscaled: f64,
    /// The dual infeasibility, unscaled.
    pub du_unscaled: f64,
}

/// Measure the iterate `(w, y, zl, zu)` with `atb` = J'y and `grad` = ∇f,
/// into `me` (its slack buffers reused).
pub(super) fn measure<P: Problem + ?Sized>(
    ipm: &Ipm<'_, P>,
    it: (&[f64], &[f64], &[f64], &[f64]),
    c: &[f64],
    grad: &[f64],
    atb: &[f64],
    me: &mut Measures,
) {
    let (w, y, zl, zu) = it;
    let (m, nw) = (ipm.m, ipm.nw);
    let inf_du = (0..nw)
        .map(|j| (grad[j] + atb[j] - zl[j] + zu[j]).abs())
        .fold(0.0f64, f64::max);
    me.sl.resize(nw, 0.0);
    me.su.resize(nw, 0.0);
    ipm.slacks_into(w, &mut me.sl, &mut me.su);
    let inf_pr = norm_inf(c);
    let zsum = norm_1(zl) + norm_1(zu);
    me.inf_du = inf_du;
    me.inf_pr = inf_pr;
    me.s_d = S_MAX.max((norm_1(y) + zsum) / ((m + nw).max(1) as f64)) / S_MAX;
    me.s_c = S_MAX.max(zsum / (nw.max(1) as f64)) / S_MAX;
    me.viol_unscaled = (0..m)
        .map(|i| c[i].abs() / ipm.con_scale[i])
        .fold(0.0f64, f64::max);
    me.du_unscaled = inf_du / ipm.obj_scale;
    me.e0 = (inf_du / me.s_d)
        .max(inf_pr)
        .max(me.complementarity(ipm, zl, zu, 0.0) / me.s_c);
}

impl Measures {
    /// max |s z - mu| over the bounded components.
    pub fn complementarity<P: Problem + ?Sized>(
        &self,
        ipm: &Ipm<'_, P>,
        zl: &[f64],
        zu: &[f64],
        mu: f64,
    ) -> f64 {
        let mut e = 0.0f64;
        for j in 0..ipm.nw {
            if ipm.has_l[j] {
                e = e.max((self.sl[j] * zl[j] - mu).abs());
            }
            if ipm.has_u[j] {
                e = e.max((self.su[j] * zu[j] - mu).abs());
            }
        }
        e
    }

    /// Within `acceptable_tol` and `acceptable_constr_viol_tol`.
    pub fn acceptable<P: Problem + ?Sized>(&self, ipm: &Ipm<'_, P>) -> bool {
        self.e0 <= ipm.opts.acceptable_tol
            && self.viol_unscaled <= ipm.opts.acceptable_constr_viol_tol
    }

    /// IPOPT's convergence test: the scaled error within `tol`, and the
    /// unscaled violation, dual infeasibility and complementarity within theirs.
    pub fn optimal<P: Problem + ?Sized>(&self, ipm: &Ipm<'_, P>, zl: &[f64], zu: &[f64]) -> bool {
        self.e0 <= ipm.opts.tol
            && self.viol_unscaled <= ipm.opts.constr_viol_tol
            && self.du_unscaled <= ipm.opts.dual_inf_tol
            && self.complementarity(ipm, zl, zu, 0.0) / ipm.obj_scale <= ipm.opts.compl_inf_tol
    }
}

/// Barrier update (section 3.1, monotone Fiacco-McCormick), down to IPOPT's
/// floor: low enough for the scaled tolerance and for the unscaled
/// complementarity (z/obj_scale times s: HS099's objective scaled by 4e-7
/// needs mu near 4e-12, where tol/10 stops at 1e-9). A smaller mu clears the
/// filter.
pub(super) fn update_barrier<P: Problem + ?Sized>(
    ipm: &Ipm<'_, P>,
    me: &Measures,
    (zl, zu): (&[f64], &[f64]),
    mu: &mut f64,
    tau: &mut f64,
    filter: &mut Vec<(f64, f64)>,
) {
    let mu_floor =
        ipm.opts.tol.min(ipm.opts.compl_inf_tol * ipm.obj_scale) / (BARRIER_TOL_FACTOR + 1.0);
    loop {
        let e_mu = (me.inf_du / me.s_d)
            .max(me.inf_pr)
            .max(me.complementarity(ipm, zl, zu, *mu) / me.s_c);
        if e_mu > KAPPA_EPS * *mu || *mu <= mu_floor {
            break;
        }
        *mu = mu_floor.max((KAPPA_MU * *mu).min(mu.powf(THETA_MU)));
        *tau = TAU_MIN.max(1.0 - *mu);
        filter.clear();
    }
}
