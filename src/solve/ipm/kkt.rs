//! The KKT system of the barrier problem: its pattern (the Lagrangian's
//! Hessian, the w diagonal, the Jacobian as A', the slacks' -1s, the y
//! diagonal) and its factorization.
//!
//! Invariant: entry ranges name the blocks' positions in the pattern's
//! values, so assembling a matrix is a write into known slots.

use crate::solve::ipm::Options;
use crate::solve::linsys::{Inertia, Ldlt, Pattern};
use std::time::Instant;

pub(super) struct Kkt {
    pub pattern: Pattern,
    pub ldlt: Ldlt,
    pub values: Vec<f64>,
    /// Entry ranges in `pattern.position`.
    pub hess_range: std::ops::Range<usize>,
    pub diag_w_range: std::ops::Range<usize>,
    pub jac_range: std::ops::Range<usize>,
    pub slack_range: std::ops::Range<usize>,
    pub diag_y_range: std::ops::Range<usize>,
    pub delta_w_last: f64,
    /// Time spent factoring and solving.
    pub seconds: f64,
    pub delayed_pivots: usize,
}

impl Kkt {
    /// Factor the assembled values (no allocation after the first call).
    pub fn factor(&mut self) -> Inertia {
        let t = Instant::now();
        let inertia = self.ldlt.factor(&self.values);
        self.delayed_pivots += self.ldlt.delayed_pivots();
        self.seconds += t.elapsed().as_secs_f64();
        inertia
    }
}

/// The KKT system for `n` variables (`nw` with slacks), the Hessian and
/// Jacobian patterns, and the slack index of each row.
pub(super) fn build(
    opts: &Options,
    n: usize,
    nw: usize,
    hess_struct: &[(usize, usize)],
    jac_struct: &[(usize, usize)],
    slack: &[Option<usize>],
) -> Result<Kkt, String> {
    let m = slack.len();
    let mut entries: Vec<(usize, usize)> = Vec::new();
    let h0 = entries.len();
    entries.extend(hess_struct.iter().map(|&(r, c)| (c, r)));
    let d0 = entries.len();
    entries.extend((0..nw).map(|j| (j, j)));
    let j0 = entries.len();
    entries.extend(jac_struct.iter().map(|&(i, j)| (j, nw + i)));
    let s0 = entries.len();
    for (i, k) in slack.iter().enumerate() {
        if let Some(k) = k {
            entries.push((n + k, nw + i));
        }
    }
    let y0 = entries.len();
    entries.extend((0..m).map(|i| (nw + i, nw + i)));
    let pattern = Pattern::new(nw + m, &entries);
    let mut ldlt = Ldlt::with_solver(
        nw + m,
        pattern.col_ptr.clone(),
        pattern.row_idx.clone(),
        opts.linear_solver,
    )?;
    ldlt.set_check_inertia(opts.check_inertia);
    ldlt.set_pivot_threshold(opts.pivot_threshold, opts.pivot_threshold_max);
    ldlt.set_dump(opts.kkt_dump_dir.clone());
    let nnz = pattern.nnz();
    Ok(Kkt {
        pattern,
        ldlt,
        values: vec![0.0; nnz],
        hess_range: h0..d0,
        diag_w_range: d0..j0,
        jac_range: j0..s0,
        slack_range: s0..y0,
        diag_y_range: y0..entries.len(),
        delta_w_last: 0.0,
        seconds: 0.0,
        delayed_pivots: 0,
    })
}
