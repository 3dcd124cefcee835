//! Sparse symmetric indefinite systems: the KKT matrices of the interior-point
//! method. Symmetric Ruiz equilibration, a multifrontal LDLᵀ with threshold
//! 1×1/2×2 pivoting and delayed pivots (`multifrontal`, its dense kernel in
//! `front`), inertia read from D, and iterative refinement of every solve
//! against the matrix as given.
//!
//! Invariants: the pattern is the upper triangle in compressed columns with sorted
//! rows and every diagonal entry present; `factor` reports the inertia of the
//! matrix it factored (pivots of round-off size count as zero); the symbolic
//! analysis runs once per pattern.

// The algorithm works on parallel arrays (w, bounds, multipliers) by index, as the
// paper writes it.
#![allow(clippy::needless_range_loop)]

mod front;
mod multifrontal;
mod ordering;
mod unpivoted;

use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use multifrontal::Multifrontal;
pub use unpivoted::FactorLayout;
use unpivoted::Unpivoted;

/// Passes of the symmetric equilibration (each halves the log-spread of the
/// row norms).
const RUIZ_PASSES: usize = 5;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
pub struct Inertia {
    pub positive: usize,
    pub negative: usize,
    pub zero: usize,
}

/// Which factorization solves the KKT systems.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LinearSolver {
    /// Multifrontal LDLᵀ with threshold pivoting: exact inertia.
    #[default]
    Multifrontal,
    /// faer's LDLᵀ without pivoting (the earlier solver, kept to compare):
    /// fast, but its inertia can be wrong on ill-conditioned matrices.
    Unpivoted(FactorLayout),
}

/// Counts of the dense inertia check (`check_inertia`): every factorization
/// compared with the eigenvalues of the matrix it factored.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
pub struct InertiaChecks {
    pub checked: usize,
    /// Factorizations whose inertia disagrees with the eigenvalues beyond the
    /// eigenvalues within round-off of zero.
    pub disagreed: usize,
    /// Eigenvalues within round-off of zero (n·ε of the largest), over all
    /// checks: their sign is not defined by the matrix, so they are excepted.
    pub near_zero: usize,
}

/// The ordering and assembly tree of one KKT pattern, shared by every
/// factorization of it (cheap to clone).
#[derive(Clone)]
pub(crate) struct SymbolicAnalysis(std::sync::Arc<multifrontal::Tree>);

impl SymbolicAnalysis {
    pub(crate) fn same(&self, other: &SymbolicAnalysis) -> bool {
        std::sync::Arc::ptr_eq(&self.0, &other.0)
    }
}

enum Backend {
    Multifrontal(Box<Multifrontal>),
    Unpivoted(Box<Unpivoted>),
}

pub(crate) struct Ldlt {
    n: usize,
    pattern: SymbolicSparseColMat<usize>,
    backend: Backend,
    factored: bool,
    /// The matrix values of the last factorization (for refinement).
    values: Vec<f64>,
    /// Symmetric equilibration D (the factored matrix is D A D) and its values.
    scale: Vec<f64>,
    scaled: Vec<f64>,
    norm: Vec<f64>,
    /// Buffers of `solve`.
    rhs: Vec<f64>,
    residual: Vec<f64>,
    /// Compare every inertia with a dense eigendecomposition (a debugging
    /// aid, and the test of the factorization on real KKT matrices).
    check_inertia: bool,
    checks: InertiaChecks,
    /// Write every factored matrix here as Matrix Market (a debugging aid:
    /// test matrices are taken from real solves this way).
    dump: Option<std::path::PathBuf>,
    dumped: usize,
    /// The pivot threshold u of the multifrontal factorization, and how far
    /// `increase_quality` may raise it.
    threshold: f64,
    max_threshold: f64,
    min_refinement_steps: usize,
}

/// The largest pivot threshold (IPOPT's `mumps_pivtolmax`).
pub(crate) fn front_max_threshold() -> f64 {
    front::MAX_THRESHOLD
}

/// The pivot threshold a solve starts with.
pub(crate) const DEFAULT_THRESHOLD: f64 = 1e-6;

/// IPOPT's `min_refinement_steps` (the default of the option) and
/// `residual_ratio_max`.
pub(crate) const MIN_REFINEMENT_STEPS: usize = 1;
const RESIDUAL_RATIO_MAX: f64 = 1e-10;

/// Matrices up to this dimension are checked by `check_inertia`.
const CHECK_INERTIA_MAX_N: usize = 3000;

impl Ldlt {
    /// Analyze the pattern (upper triangle, compressed columns) for the default
    /// solver.
    #[cfg(test)]
    pub fn new(n: usize, col_ptr: Vec<usize>, row_idx: Vec<usize>) -> Result<Ldlt, String> {
        Ldlt::with_solver(n, col_ptr, row_idx, LinearSolver::default())
    }

    #[cfg(test)]
    pub(crate) fn with_solver(
        n: usize,
        col_ptr: Vec<usize>,
        row_idx: Vec<usize>,
        solver: LinearSolver,
    ) -> Result<Ldlt, String> {
        Ldlt::with_analysis(n, col_ptr, row_idx, solver, None)
    }

    /// As `with_solver`, reusing the symbolic analysis of an earlier
    /// factorization of the same pattern where one is given.
    pub(crate) fn with_analysis(
        n: usize,
        col_ptr: Vec<usize>,
        row_idx: Vec<usize>,
        solver: LinearSolver,
        analysis: Option<SymbolicAnalysis>,
    ) -> Result<Ldlt, String> {
        let pattern = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
        let backend = match solver {
            LinearSolver::Multifrontal => Backend::Multifrontal(Box::new(match analysis {
                Some(SymbolicAnalysis(tree)) => Multifrontal::with_tree(pattern.as_ref(), tree)?,
                None => Multifrontal::new(pattern.as_ref())?,
            })),
            LinearSolver::Unpivoted(layout) => {
                Backend::Unpivoted(Box::new(Unpivoted::new(pattern.as_ref(), layout)?))
            }
        };
        Ok(Ldlt {
            n,
            pattern,
            backend,
            factored: false,
            values: Vec::new(),
            scale: vec![1.0; n],
            scaled: Vec::new(),
            norm: vec![0.0; n],
            rhs: vec![0.0; n],
            residual: vec![0.0; n],
            check_inertia: false,
            checks: InertiaChecks::default(),
            dump: None,
            dumped: 0,
            threshold: DEFAULT_THRESHOLD,
            max_threshold: front::MAX_THRESHOLD,
            min_refinement_steps: MIN_REFINEMENT_STEPS,
        })
    }

    /// The symbolic analysis of the factorizations so far (None before the
    /// first, and for the unpivoted solver, which keeps its own).
    pub(crate) fn analysis(&self) -> Option<SymbolicAnalysis> {
        match &self.backend {
            Backend::Multifrontal(f) => f.tree().map(SymbolicAnalysis),
            Backend::Unpivoted(_) => None,
        }
    }

    /// Seconds of the symbolic analysis if it ran since the last `restart`.
    pub(crate) fn analysis_seconds(&self) -> Option<f64> {
        match &self.backend {
            Backend::Multifrontal(f) => f.analysis_seconds,
            Backend::Unpivoted(_) => None,
        }
    }

    /// Ready for another solve of a matrix with this pattern: the pivot
    /// threshold back to `u`, the inertia checks counted afresh.
    pub(crate) fn restart(&mut self, u: f64, max: f64) {
        self.factored = false;
        self.checks = InertiaChecks::default();
        self.set_pivot_threshold(u, max);
        if let Backend::Multifrontal(f) = &mut self.backend {
            f.analysis_seconds = None;
            f.check_pairs = true;
        }
    }

    /// Check every factorization's inertia against the eigenvalues (dense,
    /// O(n³): for matrices up to 3000 rows).
    pub(crate) fn set_check_inertia(&mut self, on: bool) {
        self.check_inertia = on;
    }

    /// Write every matrix factored from now on into `dir` as
    /// `kkt-NNNN.mtx` (Matrix Market, symmetric, the values as given).
    pub(crate) fn set_dump(&mut self, dir: Option<std::path::PathBuf>) {
        self.dump = dir;
    }

    fn write_dump(&mut self) {
        let Some(dir) = &self.dump else { return };
        let cp = self.pattern.col_ptr();
        let ri = self.pattern.row_idx();
        let mut text = format!(
            "%%MatrixMarket matrix coordinate real symmetric\n{} {} {}\n",
            self.n,
            self.n,
            ri.len()
        );
        for j in 0..self.n {
            for p in cp[j]..cp[j + 1] {
                // The lower triangle, 1-based: (column, row) of the upper.
                text.push_str(&format!("{} {} {:e}\n", j + 1, ri[p] + 1, self.values[p]));
            }
        }
        let path = dir.join(format!("kkt-{:04}.mtx", self.dumped));
        self.dumped += 1;
        if let Err(e) = std::fs::write(&path, text) {
            eprintln!("cannot write {}: {e}", path.display());
        }
    }

    /// Refinement steps every solve takes even when its first residual is
    /// small enough (IPOPT's `min_refinement_steps`).
    pub(crate) fn set_min_refinement_steps(&mut self, steps: usize) {
        self.min_refinement_steps = steps;
    }

    /// The pivot threshold u (IPOPT's `mumps_pivtol`): small pivots for
    /// sparsity, large for stability.
    pub(crate) fn set_pivot_threshold(&mut self, u: f64, max: f64) {
        self.max_threshold = max.clamp(0.0, front::MAX_THRESHOLD);
        self.threshold = u.clamp(0.0, self.max_threshold);
    }

    /// Ask for a more accurate factorization (IPOPT's `IncreaseQuality`): a
    /// larger pivot threshold, u ← min(u_max, u^¾) as IPOPT's MUMPS interface
    /// raises it. False when it is at its largest already (or the solver does
    /// not pivot); the caller refactors after true.
    pub(crate) fn increase_quality(&mut self) -> bool {
        let max = self.max_threshold;
        if !matches!(self.backend, Backend::Multifrontal(_)) || self.threshold >= max {
            return false;
        }
        let raised = self.threshold.max(1e-16).powf(0.75);
        // Within a tenth of the top it is the top: a sequence that only
        // approached it would never end.
        self.threshold = if raised >= 0.9 * max { max } else { raised };
        true
    }

    pub fn inertia_checks(&self) -> InertiaChecks {
        self.checks
    }

    /// Columns the last factorization passed from a front to its parent.
    pub(crate) fn delayed_pivots(&self) -> usize {
        match &self.backend {
            Backend::Multifrontal(f) => f.delayed,
            Backend::Unpivoted(_) => 0,
        }
    }

    /// Symmetric Ruiz equilibration: D with every row and column of D A D of
    /// infinity norm near 1. Barrier terms put entries of 1e12 beside entries
    /// of 1 on the diagonal; equilibrated, the pivot threshold and the zero
    /// pivot tolerance are relative to one scale. Scaling keeps the inertia
    /// (Sylvester).
    fn equilibrate(&mut self) {
        let cp = self.pattern.col_ptr();
        let ri = self.pattern.row_idx();
        // |a_ij| once; each pass scales them by the running D (|d a d| is
        // d |a| d exactly: D is positive).
        self.scaled.clear();
        self.scaled.extend(self.values.iter().map(|v| v.abs()));
        self.scale.iter_mut().for_each(|d| *d = 1.0);
        for _ in 0..RUIZ_PASSES {
            self.norm.iter_mut().for_each(|v| *v = 0.0);
            for j in 0..self.n {
                let dj = self.scale[j];
                let (from, to) = (cp[j], cp[j + 1]);
                let mut col = 0.0f64;
                for (&i, &a) in ri[from..to].iter().zip(&self.scaled[from..to]) {
                    let a = self.scale[i] * a * dj;
                    // Plain comparisons (the values are finite): f64::max's NaN
                    // rule keeps this loop from being compiled tight.
                    let r = &mut self.norm[i];
                    if a > *r {
                        *r = a;
                    }
                    if a > col {
                        col = a;
                    }
                }
                if col > self.norm[j] {
                    self.norm[j] = col;
                }
            }
            for (d, &r) in self.scale.iter_mut().zip(&self.norm) {
                if r > 0.0 && r.is_finite() {
                    *d /= r.sqrt();
                }
            }
        }
        for j in 0..self.n {
            let dj = self.scale[j];
            for p in cp[j]..cp[j + 1] {
                self.scaled[p] = self.scale[ri[p]] * self.values[p] * dj;
            }
        }
    }

    /// Factor the matrix with these values (in the pattern's order).
    pub fn factor(&mut self, values: &[f64]) -> Inertia {
        self.values.clear();
        self.values.extend_from_slice(values);
        self.write_dump();
        let singular = Inertia {
            zero: 1,
            ..Inertia::default()
        };
        if !values.iter().all(|v| v.is_finite()) {
            self.factored = false;
            return singular;
        }
        self.equilibrate();
        let result = match &mut self.backend {
            Backend::Multifrontal(f) => f.factor(&self.scaled, self.threshold).ok(),
            Backend::Unpivoted(f) => {
                f.factor(SparseColMatRef::new(self.pattern.as_ref(), &self.scaled))
            }
        };
        let Some(inertia) = result else {
            self.factored = false;
            return singular;
        };
        self.factored = inertia.zero == 0;
        if self.check_inertia && self.n <= CHECK_INERTIA_MAX_N {
            self.record_check(inertia);
        }
        inertia
    }

    fn record_check(&mut self, inertia: Inertia) {
        let (dense, near_zero) = self.dense_inertia();
        self.checks.checked += 1;
        self.checks.near_zero += near_zero;
        if !inertia_agrees(inertia, dense, near_zero) {
            self.checks.disagreed += 1;
            eprintln!(
                "inertia check: the factorization says {inertia:?}, the eigenvalues \
                 {dense:?} with {near_zero} within round-off of zero"
            );
        }
    }

    /// The inertia from a dense symmetric eigendecomposition of the
    /// equilibrated matrix (the same inertia, by Sylvester, and entries of at
    /// most 1 where the barrier terms make the raw ones 1e10 and more, so that
    /// the zero threshold does not swallow the spectrum), and how many of the
    /// nonzero ones are within round-off of zero.
    fn dense_inertia(&self) -> (Inertia, usize) {
        let mut a = nalgebra::DMatrix::<f64>::zeros(self.n, self.n);
        let cp = self.pattern.col_ptr();
        let ri = self.pattern.row_idx();
        for j in 0..self.n {
            for p in cp[j]..cp[j + 1] {
                let i = ri[p];
                a[(i, j)] = self.scaled[p];
                a[(j, i)] = self.scaled[p];
            }
        }
        let eig = nalgebra::SymmetricEigen::new(a);
        let scale = eig.eigenvalues.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let tiny = f64::EPSILON * scale * (self.n as f64);
        let mut out = Inertia::default();
        let mut near_zero = 0;
        for &v in eig.eigenvalues.iter() {
            if v == 0.0 {
                out.zero += 1;
            } else if v > 0.0 {
                out.positive += 1;
            } else {
                out.negative += 1;
            }
            if v != 0.0 && v.abs() <= tiny {
                near_zero += 1;
            }
        }
        (out, near_zero)
    }

    fn solve_raw(&mut self, rhs: &mut [f64]) {
        for (v, d) in rhs.iter_mut().zip(&self.scale) {
            *v *= d;
        }
        match &mut self.backend {
            Backend::Multifrontal(f) => f.solve(rhs),
            Backend::Unpivoted(f) => f.solve(rhs),
        }
        for (v, d) in rhs.iter_mut().zip(&self.scale) {
            *v *= d;
        }
    }

    /// y = A x for the factored matrix (symmetric, from its upper triangle).
    pub(crate) fn multiply(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        let cp = self.pattern.col_ptr();
        let ri = self.pattern.row_idx();
        for j in 0..self.n {
            for p in cp[j]..cp[j + 1] {
                let i = ri[p];
                let a = self.values[p];
                y[i] += a * x[j];
                if i != j {
                    y[j] += a * x[i];
                }
            }
        }
    }

    /// Solve A x = rhs in place with iterative refinement against the matrix
    /// as given, IPOPT's way: at least `min_refinement_steps` (one unless
    /// set), at most `refine`, until the
    /// residual ratio ‖A x − b‖ / (min(‖x‖, 10⁶‖b‖) + ‖b‖) (max norms) is below
    /// 1e-10. Returns that ratio.
    pub fn solve(&mut self, rhs: &mut [f64], refine: usize) -> f64 {
        let mut b = std::mem::take(&mut self.rhs);
        let mut r = std::mem::take(&mut self.residual);
        b.copy_from_slice(rhs);
        self.solve_raw(rhs);
        let bnorm = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut ratio = f64::INFINITY;
        for step in 0..=refine {
            self.multiply(rhs, &mut r);
            for i in 0..self.n {
                r[i] = b[i] - r[i];
            }
            let xnorm = rhs.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let rnorm = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let denominator = xnorm.min(1e6 * bnorm) + bnorm;
            ratio = if denominator > 0.0 {
                rnorm / denominator
            } else if rnorm == 0.0 {
                0.0
            } else {
                f64::INFINITY
            };
            let enough = step >= self.min_refinement_steps && ratio < RESIDUAL_RATIO_MAX;
            if step == refine || enough || !ratio.is_finite() {
                break;
            }
            self.solve_raw(&mut r);
            for i in 0..self.n {
                rhs[i] += r[i];
            }
        }
        self.rhs = b;
        self.residual = r;
        ratio
    }
}

/// The factorization's inertia is the eigenvalues' up to the `near_zero` ones,
/// whose sign round-off decides (or which a factorization calls zero).
fn inertia_agrees(factor: Inertia, dense: Inertia, near_zero: usize) -> bool {
    let within = |a: usize, b: usize| a.abs_diff(b) <= near_zero;
    within(factor.positive, dense.positive)
        && within(factor.negative, dense.negative)
        && factor.zero <= dense.zero + near_zero
        && factor.positive + factor.negative + factor.zero
            == dense.positive + dense.negative + dense.zero
}

/// A symmetric matrix pattern built from (row, col) entries, upper triangle.
pub(crate) struct Pattern {
    pub n: usize,
    pub col_ptr: Vec<usize>,
    pub row_idx: Vec<usize>,
    /// Position in the values of each entry given to `new`.
    pub position: Vec<usize>,
}

impl Pattern {
    /// Entries may repeat (values add up) and may be in either triangle.
    pub fn new(n: usize, entries: &[(usize, usize)]) -> Pattern {
        let mut cols: Vec<Vec<usize>> = vec![Vec::new(); n];
        for &(i, j) in entries {
            let (r, c) = if i <= j { (i, j) } else { (j, i) };
            cols[c].push(r);
        }
        for (c, col) in cols.iter_mut().enumerate() {
            col.push(c);
            col.sort_unstable();
            col.dedup();
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        col_ptr.push(0);
        let mut row_idx = Vec::new();
        for col in &cols {
            row_idx.extend_from_slice(col);
            col_ptr.push(row_idx.len());
        }
        let position = entries
            .iter()
            .map(|&(i, j)| {
                let (r, c) = if i <= j { (i, j) } else { (j, i) };
                let start = col_ptr[c];
                start
                    + row_idx[start..col_ptr[c + 1]]
                        .binary_search(&r)
                        .unwrap_or(0)
            })
            .collect();
        Pattern {
            n,
            col_ptr,
            row_idx,
            position,
        }
    }

    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A KKT-shaped matrix [H, A'; A, -δ]: H diagonal with mixed signs, A sparse.
    fn kkt(nw: usize, m: usize) -> (Pattern, Vec<f64>) {
        let mut entries = Vec::new();
        let mut vals = Vec::new();
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        for j in 0..nw {
            entries.push((j, j));
            vals.push(if j % 7 == 3 { -0.5 } else { 2.0 } + next().abs());
            if j + 1 < nw {
                entries.push((j, j + 1));
                vals.push(0.3 * next());
            }
        }
        for i in 0..m {
            for k in 0..3 {
                let j = (i * 5 + k * 17) % nw;
                entries.push((j, nw + i));
                vals.push(1.0 + next());
            }
            entries.push((nw + i, nw + i));
            vals.push(-1e-6);
        }
        let p = Pattern::new(nw + m, &entries);
        let mut v = vec![0.0; p.nnz()];
        for (k, x) in vals.iter().enumerate() {
            v[p.position[k]] += x;
        }
        (p, v)
    }

    /// `min_refinement_steps` 0: a solve whose first residual ratio is below
    /// 1e-10 stops there (x is the unrefined solve's, to the bit); with the
    /// default 1 it takes a step, whose correction changes x by round-off.
    #[test]
    fn a_solve_refines_at_least_min_refinement_steps_times() {
        let (p, vals) = kkt(400, 150);
        let n = p.n;
        let mut l = Ldlt::new(n, p.col_ptr.clone(), p.row_idx.clone()).unwrap();
        l.factor(&vals);
        let b: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
        let solved = |l: &mut Ldlt, refine: usize| {
            let mut x = b.clone();
            let ratio = l.solve(&mut x, refine);
            (x, ratio)
        };
        let (raw, raw_ratio) = solved(&mut l, 0);
        assert!(raw_ratio < 1e-10, "{raw_ratio}");
        let (refined, _) = solved(&mut l, 3);
        assert_ne!(raw, refined, "the default refines once");
        l.set_min_refinement_steps(0);
        let (skipped, ratio) = solved(&mut l, 3);
        assert_eq!(raw, skipped);
        assert_eq!(ratio, raw_ratio);
    }

    #[test]
    fn every_solver_agrees_with_the_eigenvalues_on_a_quasi_definite_kkt_matrix() {
        let (p, vals) = kkt(400, 150);
        let n = p.n;
        let mut results = Vec::new();
        for solver in [
            LinearSolver::Multifrontal,
            LinearSolver::Unpivoted(FactorLayout::Simplicial),
            LinearSolver::Unpivoted(FactorLayout::Supernodal),
        ] {
            let mut l = Ldlt::with_solver(n, p.col_ptr.clone(), p.row_idx.clone(), solver).unwrap();
            let inertia = l.factor(&vals);
            assert_eq!(inertia, l.dense_inertia().0, "{solver:?}");
            let mut x: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
            let b = x.clone();
            let res = l.solve(&mut x, 3);
            assert!(res < 1e-10, "{solver:?}: residual {res}");
            let mut back = vec![0.0; n];
            l.multiply(&x, &mut back);
            let err = back
                .iter()
                .zip(&b)
                .map(|(a, c)| (a - c).abs())
                .fold(0.0, f64::max);
            assert!(err < 1e-9, "{solver:?}: {err}");
            results.push((inertia, x));
        }
        for (inertia, x) in &results[1..] {
            assert_eq!(results[0].0, *inertia);
            let diff = results[0]
                .1
                .iter()
                .zip(x)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(diff < 1e-8, "the solvers' solutions differ by {diff}");
        }
    }

    /// A random KKT matrix [[H, Jᵀ], [J, 0]]: H sparse, symmetric, indefinite,
    /// with zeros on part of its diagonal; J sparse with full row rank (almost
    /// surely); the constraint block exactly zero.
    fn random_kkt(
        nw: usize,
        m: usize,
        seed: &mut u64,
    ) -> (Pattern, Vec<f64>, nalgebra::DMatrix<f64>) {
        let mut next = || {
            *seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (*seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let n = nw + m;
        let mut dense = nalgebra::DMatrix::<f64>::zeros(n, n);
        for j in 0..nw {
            if next() < 0.6 {
                dense[(j, j)] = 4.0 * next() - 2.0;
            }
            for i in j + 1..nw {
                if next() < 0.15 {
                    let v = 2.0 * next() - 1.0;
                    dense[(i, j)] = v;
                    dense[(j, i)] = v;
                }
            }
        }
        for r in 0..m {
            for j in 0..nw {
                if next() < 0.3 || j == r % nw {
                    let v = 2.0 * next() - 1.0;
                    dense[(nw + r, j)] = v;
                    dense[(j, nw + r)] = v;
                }
            }
        }
        let mut entries = Vec::new();
        let mut vals = Vec::new();
        for j in 0..n {
            for i in 0..=j {
                if dense[(i, j)] != 0.0 {
                    entries.push((i, j));
                    vals.push(dense[(i, j)]);
                }
            }
        }
        let p = Pattern::new(n, &entries);
        let mut v = vec![0.0; p.nnz()];
        for (k, x) in vals.iter().enumerate() {
            v[p.position[k]] += x;
        }
        (p, v, dense)
    }

    /// ‖A x − b‖∞.
    fn residual(a: &nalgebra::DMatrix<f64>, x: &[f64], b: &[f64]) -> f64 {
        let ax = a * nalgebra::DVector::from_column_slice(x);
        ax.iter()
            .zip(b)
            .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()))
    }

    /// ‖A x − b‖∞ / (‖A‖∞ ‖x‖∞).
    fn backward_error(a: &nalgebra::DMatrix<f64>, x: &[f64], b: &[f64]) -> f64 {
        let anorm = a.abs().column_sum().max();
        let xnorm = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        residual(a, x, b) / (anorm * xnorm)
    }

    /// Without refinement the factorization must be backward stable (a
    /// residual of round-off relative to |A| |x|, at most `backward_bound`);
    /// with the three steps of refinement the solver does, the residual
    /// relative to b must reach 1e-12, or the floor of computing it at all
    /// (ε |A| |x| / |b|, above 1e-12 on the worst-conditioned trials); and x
    /// must be a dense LU's.
    fn check_solves(
        l: &mut Ldlt,
        dense: &nalgebra::DMatrix<f64>,
        b: &[f64],
        backward_bound: f64,
        what: &str,
    ) {
        let mut x = b.to_vec();
        l.solve(&mut x, 0);
        let backward = backward_error(dense, &x, b);
        assert!(
            backward <= backward_bound,
            "{what}: backward error {backward}"
        );
        let anorm = dense.abs().column_sum().max();
        let xnorm = x.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let bnorm = b.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let mut x = b.to_vec();
        l.solve(&mut x, 3);
        let res = residual(dense, &x, b) / bnorm;
        let floor = 8.0 * f64::EPSILON * anorm * xnorm / bnorm;
        assert!(
            res <= 1e-12f64.max(floor),
            "{what}: residual {res}, floor {floor}"
        );
        let reference = dense
            .clone()
            .lu()
            .solve(&nalgebra::DVector::from_vec(b.to_vec()))
            .unwrap();
        for i in 0..b.len() {
            assert!(
                (x[i] - reference[i]).abs() <= 1e-9 * (1.0 + reference[i].abs()),
                "{what}: x[{i}] = {} vs {}",
                x[i],
                reference[i]
            );
        }
    }

    fn b_of(n: usize, trial: usize) -> Vec<f64> {
        (0..n).map(|i| ((i * 13 + trial) as f64).cos()).collect()
    }

    #[test]
    fn the_pivoting_factorization_solves_random_kkt_matrices_with_zero_diagonals() {
        let mut seed = 2026;
        let mut tested = 0;
        let mut unpivoted_worst = 0.0f64;
        for trial in 0..60 {
            let nw = 4 + trial % 17;
            let m = 1 + (trial * 7) % nw;
            let (p, vals, dense) = random_kkt(nw, m, &mut seed);
            let n = nw + m;
            let eig = nalgebra::SymmetricEigen::new(dense.clone());
            let big = eig.eigenvalues.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let small = eig
                .eigenvalues
                .iter()
                .fold(f64::INFINITY, |a, v| a.min(v.abs()));
            if small < 1e-8 * big {
                continue; // (almost) singular: no exact inertia to check
            }
            tested += 1;
            let want = Inertia {
                positive: eig.eigenvalues.iter().filter(|v| **v > 0.0).count(),
                negative: eig.eigenvalues.iter().filter(|v| **v < 0.0).count(),
                zero: 0,
            };
            let mut unpivoted = Ldlt::with_solver(
                n,
                p.col_ptr.clone(),
                p.row_idx.clone(),
                LinearSolver::Unpivoted(FactorLayout::Simplicial),
            )
            .unwrap();
            unpivoted.factor(&vals);
            let mut xu = b_of(n, trial);
            unpivoted.solve(&mut xu, 0);
            unpivoted_worst = unpivoted_worst.max(backward_error(&dense, &xu, &b_of(n, trial)));
            // At the threshold the solver starts with, and at the stabler
            // one it raises to when a solve is inaccurate.
            for (u, bound) in [(DEFAULT_THRESHOLD, 1e-12), (1e-2, 1e-14)] {
                let mut l = Ldlt::new(n, p.col_ptr.clone(), p.row_idx.clone()).unwrap();
                l.set_pivot_threshold(u, front::MAX_THRESHOLD);
                assert_eq!(l.factor(&vals), want, "trial {trial}, u {u}");
                check_solves(
                    &mut l,
                    &dense,
                    &b_of(n, trial),
                    bound,
                    &format!("trial {trial}, u {u}"),
                );
            }
        }
        assert!(tested >= 40, "only {tested} nonsingular matrices");
        // The matrices are hard ones: without pivoting the factorization loses
        // accuracy on some of them (its replaced tiny pivots).
        assert!(
            unpivoted_worst > 1e-10,
            "the unpivoted LDLT was accurate on all: {unpivoted_worst:e}"
        );
    }

    #[test]
    fn raising_the_pivot_threshold_ends_at_its_largest() {
        let p = Pattern::new(2, &[(0, 0), (0, 1), (1, 1)]);
        for max in [1e-2, 0.1, 1e-6] {
            let mut l = Ldlt::new(2, p.col_ptr.clone(), p.row_idx.clone()).unwrap();
            l.set_pivot_threshold(1e-8, max);
            let mut raises = 0;
            while l.increase_quality() {
                raises += 1;
                assert!(raises < 20, "max {max}: raised {raises} times");
            }
            assert_eq!(l.threshold, max);
        }
    }

    #[test]
    fn solves_an_indefinite_system_and_counts_its_inertia() {
        // [[4, 1, 2], [1, -3, 0], [2, 0, 1]]: eigenvalues of mixed signs.
        let entries = [(0, 0), (0, 1), (1, 1), (0, 2), (2, 2)];
        let p = Pattern::new(3, &entries);
        let mut vals = vec![0.0; p.nnz()];
        for (k, v) in [4.0, 1.0, -3.0, 2.0, 1.0].iter().enumerate() {
            vals[p.position[k]] += v;
        }
        let mut l = Ldlt::new(3, p.col_ptr.clone(), p.row_idx.clone()).unwrap();
        let inertia = l.factor(&vals);
        // Leading minors 4, -13, -1: pivots 4, -13/4, 1/13, so two positive, one negative.
        assert_eq!(
            inertia,
            Inertia {
                positive: 2,
                negative: 1,
                zero: 0
            }
        );
        let mut x = vec![1.0, 2.0, 3.0];
        let res = l.solve(&mut x, 2);
        assert!(res < 1e-12);
        let mut back = vec![0.0; 3];
        l.multiply(&x, &mut back);
        for (a, b) in back.iter().zip([1.0, 2.0, 3.0]) {
            assert!((a - b).abs() < 1e-12);
        }
    }
}

#[cfg(test)]
mod real_matrices {
    //! KKT matrices of real solves (`kkt_dump_dir`), where the unpivoted
    //! factorization's inertia is wrong: the pivoting one must get it right.
    use super::*;

    /// A Matrix Market symmetric matrix (lower triangle, 1-based) as the upper
    /// triangle the factorization takes.
    fn read_mtx(text: &str) -> (Pattern, Vec<f64>) {
        let mut lines = text.lines().filter(|l| !l.starts_with('%'));
        let head: Vec<usize> = lines
            .next()
            .unwrap()
            .split_whitespace()
            .map(|v| v.parse().unwrap())
            .collect();
        let n = head[0];
        let mut entries = Vec::new();
        let mut vals = Vec::new();
        for line in lines {
            let f: Vec<&str> = line.split_whitespace().collect();
            let (i, j): (usize, usize) = (f[0].parse().unwrap(), f[1].parse().unwrap());
            let v: f64 = f[2].parse().unwrap();
            entries.push((j - 1, i - 1));
            vals.push(v);
        }
        let p = Pattern::new(n, &entries);
        let mut v = vec![0.0; p.nnz()];
        for (k, x) in vals.iter().enumerate() {
            v[p.position[k]] += x;
        }
        (p, v)
    }

    fn l_unpivoted(p: &Pattern, v: &[f64]) -> Ldlt {
        let solver = LinearSolver::Unpivoted(FactorLayout::Auto);
        let mut l = Ldlt::with_solver(p.n, p.col_ptr.clone(), p.row_idx.clone(), solver).unwrap();
        l.factor(v);
        l
    }

    fn factor_with(p: &Pattern, v: &[f64], solver: LinearSolver) -> Inertia {
        let mut l = Ldlt::with_solver(p.n, p.col_ptr.clone(), p.row_idx.clone(), solver).unwrap();
        l.factor(v)
    }

    #[test]
    fn the_inertia_of_kkt_matrices_that_defeat_the_unpivoted_ldlt_is_exact() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/kkt");
        let mut files: Vec<_> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "mtx"))
            .collect();
        files.sort();
        assert!(files.len() >= 4);
        for f in files {
            let (p, v) = read_mtx(&std::fs::read_to_string(&f).unwrap());
            let mut l = Ldlt::new(p.n, p.col_ptr.clone(), p.row_idx.clone()).unwrap();
            let pivoted = l.factor(&v);
            let (dense, near_zero) = l.dense_inertia();
            assert_eq!(near_zero, 0, "{}", f.display());
            assert_eq!(pivoted, dense, "{}", f.display());
            let unpivoted = factor_with(&p, &v, LinearSolver::Unpivoted(FactorLayout::Auto));
            assert_ne!(
                unpivoted,
                dense,
                "{}: the unpivoted LDLT is right here",
                f.display()
            );
            // Nor would the unpivoted factor pass an a posteriori threshold
            // test (Hogg, Duff & Lopez 2020), which could have kept it as a
            // fast path: its L grows far past the 1/u that threshold pivoting
            // allows (to 1e11 and more on these).
            if let Backend::Unpivoted(u) = &l_unpivoted(&p, &v).backend {
                assert!(u.max_l() > 1.0 / DEFAULT_THRESHOLD, "{}", f.display());
            }
            // And the solve is accurate to round-off.
            let b: Vec<f64> = (0..p.n).map(|i| (i as f64 * 0.37).sin()).collect();
            let mut x = b.clone();
            let ratio = l.solve(&mut x, 3);
            assert!(ratio < 1e-10, "{}: residual ratio {ratio}", f.display());
        }
    }
}
