//! The Newton step on the barrier problem's KKT system (Wächter & Biegler
//! section 3.2): factor with inertia correction, solve, and on an inaccurate
//! solve first a more stable factorization, then regularization as if the
//! matrix were singular; the bound multipliers' steps from the primal one.

use super::{
    finite, Ipm, Status, DELTA_C_BAR, DELTA_W_0, KAPPA_C, KAPPA_W_PLUS, MAX_ACCURACY_RETRIES,
    RESIDUAL_RATIO_MAX, RESIDUAL_RATIO_SINGULAR,
};
use crate::solve::problem::Problem;

/// A Newton step and what the line search needs with it.
pub(super) struct Step {
    pub dw: Vec<f64>,
    pub dy: Vec<f64>,
    pub dzl: Vec<f64>,
    pub dzu: Vec<f64>,
    /// ∇φ_mu, the barrier objective's gradient.
    pub grad_phi: Vec<f64>,
    /// The largest primal and bound-multiplier step lengths
    /// (fraction to the boundary).
    pub alpha_max: f64,
    pub alpha_z: f64,
    /// The Hessian regularization used (0: none).
    pub delta_w: f64,
}

/// The iterate a step is taken from.
pub(super) struct At<'a> {
    pub w: &'a [f64],
    pub y: &'a [f64],
    pub zl: &'a [f64],
    pub zu: &'a [f64],
    pub c: &'a [f64],
    pub grad: &'a [f64],
    /// J'y.
    pub atb: &'a [f64],
    pub sl: &'a [f64],
    pub su: &'a [f64],
}

/// The step at `at` for barrier `mu` and fraction-to-boundary `tau`, or why
/// there is none.
pub(super) fn step<P: Problem + ?Sized>(
    ipm: &mut Ipm<'_, P>,
    at: &At,
    mu: f64,
    tau: f64,
) -> Result<Step, (Status, &'static str)> {
    let (m, nw) = (ipm.m, ipm.nw);
    let (sl, su, zl, zu) = (at.sl, at.su, at.zl, at.zu);
    ipm.hess(at.w, 1.0, at.y);
    let sigma = ipm.sigma(sl, su, zl, zu);
    let min_dc = ipm.opts.always_delta_c * mu.powf(KAPPA_C);
    let Some((mut delta_w, _)) = ipm.factor(&sigma, mu, min_dc) else {
        return Err((
            Status::SingularKkt,
            "no regularization gives the KKT matrix the right inertia",
        ));
    };
    let grad_phi: Vec<f64> = (0..nw)
        .map(|j| {
            let mut g = at.grad[j];
            if ipm.has_l[j] {
                g -= mu / sl[j];
            }
            if ipm.has_u[j] {
                g += mu / su[j];
            }
            g
        })
        .collect();
    let mut rhs = vec![0.0; nw + m];
    for j in 0..nw {
        rhs[j] = -(grad_phi[j] + at.atb[j]);
    }
    for i in 0..m {
        rhs[nw + i] = -at.c[i];
    }
    let original = rhs.clone();
    let mut res = ipm.solve_kkt(&mut rhs);
    // An inaccurate solve first asks for a more stable factorization (a
    // larger pivot threshold), as IPOPT asks MUMPS; only if that does
    // not help is the matrix treated as singular below.
    while res > RESIDUAL_RATIO_MAX && ipm.kkt.ldlt.increase_quality() {
        if ipm.kkt.factor() != ipm.wanted_inertia() {
            break;
        }
        rhs.copy_from_slice(&original);
        res = ipm.solve_kkt(&mut rhs);
    }
    let mut retries = 0;
    while (res > RESIDUAL_RATIO_SINGULAR || res.is_nan()) && retries < MAX_ACCURACY_RETRIES {
        let from = if delta_w == 0.0 {
            DELTA_W_0
        } else {
            KAPPA_W_PLUS * delta_w
        };
        // Treated as singular: δc on, δw from `from` up.
        let delta_c = (DELTA_C_BAR * mu.powf(KAPPA_C)).max(min_dc);
        let Some((dw, _)) = ipm.regularize(&sigma, mu, from, delta_c, KAPPA_W_PLUS) else {
            break;
        };
        delta_w = dw;
        rhs.copy_from_slice(&original);
        res = ipm.solve_kkt(&mut rhs);
        retries += 1;
    }
    let dw = rhs[..nw].to_vec();
    let dy = rhs[nw..].to_vec();
    if !finite(&dw) || !finite(&dy) {
        return Err((Status::SingularKkt, "the step is not finite"));
    }
    let dzl: Vec<f64> = (0..nw)
        .map(|j| {
            if ipm.has_l[j] {
                (mu - zl[j] * sl[j]) / sl[j] - zl[j] / sl[j] * dw[j]
            } else {
                0.0
            }
        })
        .collect();
    let dzu: Vec<f64> = (0..nw)
        .map(|j| {
            if ipm.has_u[j] {
                (mu - zu[j] * su[j]) / su[j] + zu[j] / su[j] * dw[j]
            } else {
                0.0
            }
        })
        .collect();
    let alpha_max = ipm.alpha_primal(at.w, &dw, tau);
    let alpha_z = Ipm::<P>::fraction_to_boundary(zl, &dzl, tau)
        .min(Ipm::<P>::fraction_to_boundary(zu, &dzu, tau));
    Ok(Step {
        dw,
        dy,
        dzl,
        dzu,
        grad_phi,
        alpha_max,
        alpha_z,
        delta_w,
    })
}
