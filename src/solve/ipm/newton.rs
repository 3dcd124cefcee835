//! The Newton step on the barrier problem's KKT system (Wächter & Biegler
//! section 3.2): factor with inertia correction, solve, and on an inaccurate
//! solve first a more stable factorization, then regularization as if the
//! matrix were singular; the bound multipliers' steps from the primal one.

use super::{
    finite, Ipm, Status, DELTA_C_BAR, DELTA_W_0, KAPPA_C, KAPPA_W_PLUS, MAX_ACCURACY_RETRIES,
    RESIDUAL_RATIO_MAX, RESIDUAL_RATIO_SINGULAR,
};
use crate::solve::problem::Problem;

/// A Newton step and what the line search needs with it; its buffers are
/// reused from one iteration to the next.
#[derive(Default)]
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
    /// Σ, the right-hand side (the solution in place) and its copy.
    sigma: Vec<f64>,
    rhs: Vec<f64>,
    original: Vec<f64>,
}

impl Step {
    /// With room for `nw` variables and `m` rows: no step allocates.
    pub fn sized(nw: usize, m: usize) -> Step {
        let v = |len: usize| Vec::with_capacity(len);
        Step {
            dw: v(nw),
            dy: v(m),
            dzl: v(nw),
            dzu: v(nw),
            grad_phi: v(nw),
            sigma: v(nw),
            rhs: v(nw + m),
            original: v(nw + m),
            ..Default::default()
        }
    }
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

/// The step at `at` for barrier `mu` and fraction-to-boundary `tau` into
/// `s`, or why there is none.
pub(super) fn step<P: Problem + ?Sized>(
    ipm: &mut Ipm<'_, P>,
    at: &At,
    mu: f64,
    tau: f64,
    s: &mut Step,
) -> Result<(), (Status, &'static str)> {
    let (m, nw) = (ipm.m, ipm.nw);
    let (sl, su, zl, zu) = (at.sl, at.su, at.zl, at.zu);
    ipm.hess(at.w, 1.0, at.y);
    ipm.sigma_into(sl, su, zl, zu, &mut s.sigma);
    let min_dc = ipm.opts.always_delta_c * mu.powf(KAPPA_C);
    let Some((mut delta_w, _)) = ipm.factor(&s.sigma, mu, min_dc) else {
        return Err((
            Status::SingularKkt,
            "no regularization gives the KKT matrix the right inertia",
        ));
    };
    s.grad_phi.clear();
    s.grad_phi.extend((0..nw).map(|j| {
        let mut g = at.grad[j];
        if ipm.has_l[j] {
            g -= mu / sl[j];
        }
        if ipm.has_u[j] {
            g += mu / su[j];
        }
        g
    }));
    s.rhs.clear();
    s.rhs.extend((0..nw).map(|j| -(s.grad_phi[j] + at.atb[j])));
    s.rhs.extend(at.c[..m].iter().map(|c| -c));
    s.original.clone_from(&s.rhs);
    let mut res = ipm.solve_kkt(&mut s.rhs);
    // An inaccurate solve first asks for a more stable factorization (a
    // larger pivot threshold), as IPOPT asks MUMPS; only if that does
    // not help is the matrix treated as singular below.
    while res > RESIDUAL_RATIO_MAX && ipm.kkt.ldlt.increase_quality() {
        if ipm.kkt.factor() != ipm.wanted_inertia() {
            break;
        }
        s.rhs.copy_from_slice(&s.original);
        res = ipm.solve_kkt(&mut s.rhs);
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
        let Some((dw, _)) = ipm.regularize(&s.sigma, mu, from, delta_c, KAPPA_W_PLUS) else {
            break;
        };
        delta_w = dw;
        s.rhs.copy_from_slice(&s.original);
        res = ipm.solve_kkt(&mut s.rhs);
        retries += 1;
    }
    s.dw.clear();
    s.dw.extend_from_slice(&s.rhs[..nw]);
    s.dy.clear();
    s.dy.extend_from_slice(&s.rhs[nw..]);
    if !finite(&s.dw) || !finite(&s.dy) {
        return Err((Status::SingularKkt, "the step is not finite"));
    }
    let dw = &s.dw;
    s.dzl.clear();
    s.dzl.extend((0..nw).map(|j| {
        if ipm.has_l[j] {
            (mu - zl[j] * sl[j]) / sl[j] - zl[j] / sl[j] * dw[j]
        } else {
            0.0
        }
    }));
    s.dzu.clear();
    s.dzu.extend((0..nw).map(|j| {
        if ipm.has_u[j] {
            (mu - zu[j] * su[j]) / su[j] + zu[j] / su[j] * dw[j]
        } else {
            0.0
        }
    }));
    s.alpha_max = ipm.alpha_primal(at.w, &s.dw, tau);
    s.alpha_z = Ipm::<P>::fraction_to_boundary(zl, &s.dzl, tau)
        .min(Ipm::<P>::fraction_to_boundary(zu, &s.dzu, tau));
    s.delta_w = delta_w;
    Ok(())
}
