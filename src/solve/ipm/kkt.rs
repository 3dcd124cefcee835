//! The KKT system of the barrier problem: its pattern (the Lagrangian's
//! Hessian, the w diagonal, the Jacobian as A', the slacks' -1s, the y
//! diagonal) and its factorization.
//!
//! Invariant: entry ranges name the blocks' positions in the pattern's
//! values, so assembling a matrix is a write into known slots.

use crate::solve::ipm::Options;
use crate::solve::linsys::{Inertia, Ldlt, LinearSolver, Pattern, SymbolicAnalysis};
use std::sync::Arc;
use std::time::Instant;

pub(super) struct Kkt {
    pub pattern: Arc<Pattern>,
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
    /// Of `seconds`: numeric factorizations (the symbolic analysis, at the
    /// first one, included) and solves with refinement; and their counts.
    pub factor_seconds: f64,
    pub solve_seconds: f64,
    pub factorizations: usize,
    pub backsolves: usize,
}

impl Kkt {
    /// Factor the assembled values (no allocation after the first call).
    pub fn factor(&mut self) -> Inertia {
        let t = Instant::now();
        let inertia = self.ldlt.factor(&self.values);
        self.delayed_pivots += self.ldlt.delayed_pivots();
        let dt = t.elapsed().as_secs_f64();
        self.seconds += dt;
        self.factor_seconds += dt;
        self.factorizations += 1;
        inertia
    }

    /// Solve with the last factorization and up to `refine` refinement
    /// steps; the residual ratio.
    pub fn solve(&mut self, rhs: &mut [f64], refine: usize) -> f64 {
        let t = Instant::now();
        let r = self.ldlt.solve(rhs, refine);
        let dt = t.elapsed().as_secs_f64();
        self.seconds += dt;
        self.solve_seconds += dt;
        self.backsolves += 1;
        r
    }

    /// Ready for a new solve: counters and regularization from zero.
    fn restart(&mut self, opts: &Options) {
        self.ldlt
            .restart(opts.pivot_threshold, opts.pivot_threshold_max);
        set_solve_options(&mut self.ldlt, opts);
        self.delta_w_last = 0.0;
        self.seconds = 0.0;
        self.delayed_pivots = 0;
        self.factor_seconds = 0.0;
        self.solve_seconds = 0.0;
        self.factorizations = 0;
        self.backsolves = 0;
    }
}

/// What the solves of one NLP keep from one to the next (a closed loop
/// solves the same NLP at every step): the KKT pattern and its symbolic
/// analysis, and the last solve's KKT system with its buffers when that was
/// not kept for sensitivity steps. An NLP owns one
/// ([`crate::solve::Problem::kkt_cache`]); a clone shares the analysis and
/// has its own buffers.
#[derive(Default)]
pub struct KktCache {
    /// The entries the pattern was built from, and its solver.
    key: Vec<(usize, usize)>,
    solver: Option<LinearSolver>,
    pattern: Option<Arc<Pattern>>,
    analysis: Option<SymbolicAnalysis>,
    spare: Option<Kkt>,
    analyses: usize,
}

impl Clone for KktCache {
    fn clone(&self) -> KktCache {
        KktCache {
            key: self.key.clone(),
            solver: self.solver,
            pattern: self.pattern.clone(),
            analysis: self.analysis.clone(),
            spare: None,
            analyses: self.analyses,
        }
    }
}

impl KktCache {
    /// Symbolic analyses this cache has seen run: one per pattern and
    /// pairing of its weak columns, however many solves.
    pub fn analyses(&self) -> usize {
        self.analyses
    }

    /// The KKT system of these entries from the cache, if it has one.
    fn reuse(&mut self, entries: &[(usize, usize)], opts: &Options) -> Option<Kkt> {
        if self.solver != Some(opts.linear_solver) || self.key != entries {
            return None;
        }
        if let Some(mut kkt) = self.spare.take() {
            kkt.restart(opts);
            return Some(kkt);
        }
        let pattern = self.pattern.clone()?;
        assemble_kkt(opts, pattern, self.analysis.clone()).ok()
    }

    /// Keep what a solve's KKT system can give the next solve.
    pub(super) fn keep(&mut self, kkt: Option<Kkt>, analysis: Option<SymbolicAnalysis>) {
        if let Some(a) = analysis {
            if !self.analysis.as_ref().is_some_and(|b| b.same(&a)) {
                self.analyses += 1;
                self.analysis = Some(a);
            }
        }
        if kkt.is_some() {
            self.spare = kkt;
        }
    }

    fn remember(&mut self, entries: Vec<(usize, usize)>, opts: &Options, pattern: Arc<Pattern>) {
        self.key = entries;
        self.solver = Some(opts.linear_solver);
        self.pattern = Some(pattern);
        self.analysis = None;
        self.spare = None;
    }
}

/// The KKT system for `n` variables (`nw` with slacks), the Hessian and
/// Jacobian patterns, and the slack index of each row; from `cache` where it
/// holds this pattern.
pub(super) fn build(
    opts: &Options,
    n: usize,
    nw: usize,
    hess_struct: &[(usize, usize)],
    jac_struct: &[(usize, usize)],
    slack: &[Option<usize>],
    cache: Option<&mut KktCache>,
) -> Result<Kkt, String> {
    let m = slack.len();
    let mut entries: Vec<(usize, usize)> = Vec::new();
    entries.extend(hess_struct.iter().map(|&(r, c)| (c, r)));
    entries.extend((0..nw).map(|j| (j, j)));
    entries.extend(jac_struct.iter().map(|&(i, j)| (j, nw + i)));
    for (i, k) in slack.iter().enumerate() {
        if let Some(k) = k {
            entries.push((n + k, nw + i));
        }
    }
    entries.extend((0..m).map(|i| (nw + i, nw + i)));
    let ranges = Ranges {
        hess: hess_struct.len(),
        nw,
        jac: jac_struct.len(),
        slacks: slack.iter().flatten().count(),
        m,
    };
    let mut cache = cache;
    if let Some(c) = cache.as_deref_mut() {
        if let Some(kkt) = c.reuse(&entries, opts) {
            return Ok(kkt.with_ranges(&ranges));
        }
    }
    let pattern = Arc::new(Pattern::new(nw + m, &entries));
    if let Some(c) = cache {
        c.remember(entries, opts, pattern.clone());
    }
    Ok(assemble_kkt(opts, pattern, None)?.with_ranges(&ranges))
}

/// The block sizes, in the order `build` lays the entries out.
struct Ranges {
    hess: usize,
    nw: usize,
    jac: usize,
    slacks: usize,
    m: usize,
}

impl Kkt {
    fn with_ranges(mut self, r: &Ranges) -> Kkt {
        let (h0, d0) = (0, r.hess);
        let j0 = d0 + r.nw;
        let s0 = j0 + r.jac;
        let y0 = s0 + r.slacks;
        self.hess_range = h0..d0;
        self.diag_w_range = d0..j0;
        self.jac_range = j0..s0;
        self.slack_range = s0..y0;
        self.diag_y_range = y0..y0 + r.m;
        self
    }
}

/// What a solve's options set in its factorization, on a new KKT system and
/// on one kept from the solve before.
fn set_solve_options(ldlt: &mut Ldlt, opts: &Options) {
    ldlt.set_check_inertia(opts.check_inertia);
    ldlt.set_min_refinement_steps(opts.min_refinement_steps);
    ldlt.set_dump(opts.kkt_dump_dir.clone());
}

fn assemble_kkt(
    opts: &Options,
    pattern: Arc<Pattern>,
    analysis: Option<SymbolicAnalysis>,
) -> Result<Kkt, String> {
    let mut ldlt = Ldlt::with_analysis(
        pattern.n,
        pattern.col_ptr.clone(),
        pattern.row_idx.clone(),
        opts.linear_solver,
        analysis,
    )?;
    ldlt.set_pivot_threshold(opts.pivot_threshold, opts.pivot_threshold_max);
    set_solve_options(&mut ldlt, opts);
    let nnz = pattern.nnz();
    Ok(Kkt {
        pattern,
        ldlt,
        values: vec![0.0; nnz],
        hess_range: 0..0,
        diag_w_range: 0..0,
        jac_range: 0..0,
        slack_range: 0..0,
        diag_y_range: 0..0,
        delta_w_last: 0.0,
        seconds: 0.0,
        delayed_pivots: 0,
        factor_seconds: 0.0,
        solve_seconds: 0.0,
        factorizations: 0,
        backsolves: 0,
    })
}
