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

/// Moves a warm start's bound pairs onto the central path of `mu` where
/// they are below it: a pair (slack `s`, multiplier `z`) with `s z < mu`
/// whose multiplier is large (a bound the last solve held) gets its slack
/// raised to `mu / z`; one whose slack is large (a bound it left) gets its
/// multiplier raised to `mu / s`; and a pair with both below `sqrt(mu)` (a
/// bound weakly active, or degenerate) gets both at `sqrt(mu)`. With a small
/// push and a small `mu` the shifted plan stays where it was; without this,
/// the pairs with both near zero leave the first Newton step no room
/// (docs/performance.md, tuning decisions). Returns whether `w` moved (its
/// evaluations are then stale).
pub(super) fn recentre<P: Problem + ?Sized>(
    ipm: &Ipm<'_, P>,
    w: &mut [f64],
    zl: &mut [f64],
    zu: &mut [f64],
    mu: f64,
) -> bool {
    let root = mu.sqrt();
    let mut moved = false;
    for j in 0..ipm.nw {
        let (lo, hi) = (ipm.wl[j], ipm.wu[j]);
        let (has_l, has_u) = (ipm.has_l[j], ipm.has_u[j]);
        if has_l && has_u && lo == hi {
            continue;
        }
        // A slack may grow at most to a quarter of the gap, so that both
        // sides of a doubly bounded variable stay inside.
        let room = if has_l && has_u {
            0.25 * (hi - lo)
        } else {
            f64::INFINITY
        };
        if has_l {
            let (s, wanted) = centred(w[j] - lo, zl[j], mu, root, room);
            if s != w[j] - lo {
                w[j] = lo + s;
                moved = true;
            }
            zl[j] = wanted;
        }
        if has_u {
            let (s, wanted) = centred(hi - w[j], zu[j], mu, root, room);
            if s != hi - w[j] {
                w[j] = hi - s;
                moved = true;
            }
            zu[j] = wanted;
        }
    }
    moved
}

/// One pair `(s, z)` with `s z >= mu` (see [`recentre`]), the slack at most
/// `room` where it is raised.
fn centred(s: f64, z: f64, mu: f64, root: f64, room: f64) -> (f64, f64) {
    if s * z >= mu {
        return (s, z);
    }
    if z >= root {
        let s_new = (mu / z).min(room).max(s);
        return (s_new, z.max(mu / s_new));
    }
    if s >= root {
        return (s, mu / s);
    }
    let s_new = root.min(room).max(s);
    (s_new, mu / s_new)
}

#[cfg(test)]
mod tests {
    use super::centred;

    const MU: f64 = 1e-6;

    #[test]
    fn a_pair_on_or_above_the_central_path_is_left_alone() {
        assert_eq!(
            centred(1e-3, 1e-2, MU, MU.sqrt(), f64::INFINITY),
            (1e-3, 1e-2)
        );
    }

    #[test]
    fn a_held_bound_keeps_its_multiplier_and_its_slack_grows_to_mu_over_it() {
        let (s, z) = centred(1e-9, 10.0, MU, MU.sqrt(), f64::INFINITY);
        assert_eq!(z, 10.0);
        assert!((s - 1e-7).abs() < 1e-20, "{s}");
    }

    #[test]
    fn a_left_bound_keeps_its_slack_and_its_multiplier_grows_to_mu_over_it() {
        assert_eq!(
            centred(2.0, 1e-9, MU, MU.sqrt(), f64::INFINITY),
            (2.0, 5e-7)
        );
    }

    #[test]
    fn a_pair_with_both_near_zero_goes_to_the_root_of_mu_within_its_room() {
        let (s, z) = centred(1e-9, 1e-9, MU, MU.sqrt(), f64::INFINITY);
        assert!(
            (s - 1e-3).abs() < 1e-15 && (z - 1e-3).abs() < 1e-15,
            "{s} {z}"
        );
        let (s, z) = centred(1e-9, 1e-9, MU, MU.sqrt(), 1e-4);
        assert_eq!(s, 1e-4);
        assert!((s * z - MU).abs() < 1e-18, "{s} {z}");
    }
}
