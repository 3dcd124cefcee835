//! The starting point (Wächter & Biegler section 3.6): `x` pushed inside its
//! bounds, slacks at `d(x0)` pushed likewise, and the first multipliers:
//! least squares, or a warm start's kept positive.

use super::{ls_multipliers, push_into_bounds, Ipm, WarmStart, KAPPA_1};
use crate::solve::problem::Problem;

/// How far inside its bounds the start is pushed: IPOPT's `bound_push`
/// cold, `warm_start_bound_push` from a warm start.
pub(super) fn bound_push<P: Problem + ?Sized>(ipm: &Ipm<'_, P>, warm: bool) -> f64 {
    if warm {
        ipm.opts.warm_start_bound_push
    } else {
        KAPPA_1
    }
}

/// `w = (x, s)` from `x0`: both strictly inside their bounds by `kappa`.
pub(super) fn point<P: Problem + ?Sized>(ipm: &mut Ipm<'_, P>, x0: &[f64], kappa: f64) -> Vec<f64> {
    let (n, m) = (ipm.n, ipm.m);
    let mut w = vec![0.0; ipm.nw];
    for j in 0..n {
        w[j] = push_into_bounds(
            x0[j],
            ipm.wl[j],
            ipm.wu[j],
            ipm.has_l[j],
            ipm.has_u[j],
            kappa,
        );
    }
    let x = w[..n].to_vec();
    ipm.gbuf.resize(m, 0.0);
    let mut g = std::mem::take(&mut ipm.gbuf);
    ipm.p.constraints(&x, &mut g);
    for i in 0..m {
        if let Some(k) = ipm.slack[i] {
            let j = n + k;
            w[j] = push_into_bounds(
                ipm.con_scale[i] * g[i],
                ipm.wl[j],
                ipm.wu[j],
                ipm.has_l[j],
                ipm.has_u[j],
                kappa,
            );
        }
    }
    ipm.gbuf = g;
    w
}

/// The first constraint and bound multipliers `(y, zl, zu)`.
pub(super) fn multipliers<P: Problem + ?Sized>(
    ipm: &mut Ipm<'_, P>,
    warm: Option<&WarmStart>,
    grad: &[f64],
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let (n, m, nw) = (ipm.n, ipm.m, ipm.nw);
    let mut zl: Vec<f64> = (0..nw)
        .map(|j| if ipm.has_l[j] { 1.0 } else { 0.0 })
        .collect();
    let mut zu: Vec<f64> = (0..nw)
        .map(|j| if ipm.has_u[j] { 1.0 } else { 0.0 })
        .collect();
    let Some(ws) = warm else {
        let y = ls_multipliers(ipm, grad, &zl, &zu);
        return (y, zl, zu);
    };
    // Given multipliers, kept positive (IPOPT warm_start_mult_bound_push),
    // and slack multipliers from the constraint multipliers.
    let push = ipm.opts.warm_start_bound_push;
    for j in 0..n {
        if ipm.has_l[j] {
            zl[j] = ws
                .z_lower
                .get(j)
                .map_or(push, |z| (z * ipm.obj_scale).max(push));
        }
        if ipm.has_u[j] {
            zu[j] = ws
                .z_upper
                .get(j)
                .map_or(push, |z| (z * ipm.obj_scale).max(push));
        }
    }
    let y: Vec<f64> = (0..m)
        .map(|i| ws.lambda[i] * ipm.obj_scale / ipm.con_scale[i])
        .collect();
    for i in 0..m {
        if let Some(k) = ipm.slack[i] {
            let j = n + k;
            // Stationarity in s: -y - zl + zu = 0.
            if ipm.has_l[j] {
                zl[j] = (-y[i]).max(push);
            }
            if ipm.has_u[j] {
                zu[j] = y[i].max(push);
            }
        }
    }
    (y, zl, zu)
}
