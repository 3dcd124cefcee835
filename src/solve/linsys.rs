//! Sparse symmetric indefinite systems: faer's LDLᵀ with AMD ordering, symbolic
//! analysis once per pattern, numeric factorization per iteration, inertia read
//! from D, and iterative refinement of every solve.
//!
//! Invariants: the pattern is the upper triangle in compressed columns with sorted
//! rows and every diagonal entry present; `factor` reports the inertia of the
//! matrix it factored. faer's LDLᵀ does not pivot: pivots within 1e-14 of zero
//! are replaced by 1e-9 of their sign, which keeps a nonsingular
//! matrix's inertia; iterative refinement in `solve` runs against the matrix as
//! given.

// The algorithm works on parallel arrays (w, bounds, multipliers) by index, as the
// paper writes it.
#![allow(clippy::needless_range_loop)]
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::ldlt::factor::LdltRegularization;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, LdltRef, SymbolicCholesky,
    SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par, Side};

/// Passes of the symmetric equilibration (each halves the log-spread of the
/// row norms).
const RUIZ_PASSES: usize = 5;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Inertia {
    pub positive: usize,
    pub negative: usize,
    pub zero: usize,
}

/// How the factor is stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FactorLayout {
    Auto,
    Simplicial,
    Supernodal,
}

pub struct Ldlt {
    n: usize,
    pattern: SymbolicSparseColMat<usize>,
    symbolic: SymbolicCholesky<usize>,
    l_values: Vec<f64>,
    diag: Vec<usize>,
    mem: MemBuffer,
    factored: bool,
    /// The matrix values of the last factorization (for refinement).
    values: Vec<f64>,
    /// Symmetric equilibration D (the factored matrix is D A D) and its values.
    scale: Vec<f64>,
    scaled: Vec<f64>,
    /// Buffers of `solve`.
    rhs: Vec<f64>,
    residual: Vec<f64>,
    /// `NMPCC_CHECK_INERTIA` is set: compare every inertia with a dense
    /// eigendecomposition. Read once here, not on every factorization.
    check_inertia: bool,
}

impl Ldlt {
    /// Analyze the pattern (upper triangle, compressed columns). faer picks
    /// the simplicial or the supernodal layout by the flop count; the train's
    /// KKT matrices go supernodal (dense blocks: 2.1x faster on `bench_n5`).
    /// `NMPCC_SIMPLICIAL=1` forces simplicial, to compare.
    pub fn new(n: usize, col_ptr: Vec<usize>, row_idx: Vec<usize>) -> Result<Ldlt, String> {
        let layout = if std::env::var_os("NMPCC_SIMPLICIAL").is_some() {
            FactorLayout::Simplicial
        } else {
            FactorLayout::Auto
        };
        Ldlt::with_layout(n, col_ptr, row_idx, layout)
    }

    pub fn with_layout(
        n: usize,
        col_ptr: Vec<usize>,
        row_idx: Vec<usize>,
        layout: FactorLayout,
    ) -> Result<Ldlt, String> {
        let pattern = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
        let params = CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: match layout {
                FactorLayout::Auto => SupernodalThreshold::AUTO,
                FactorLayout::Simplicial => SupernodalThreshold::FORCE_SIMPLICIAL,
                FactorLayout::Supernodal => SupernodalThreshold::FORCE_SUPERNODAL,
            },
            ..Default::default()
        };
        let symbolic = factorize_symbolic_cholesky(
            pattern.as_ref(),
            Side::Upper,
            SymmetricOrdering::Amd,
            params,
        )
        .map_err(|e| format!("symbolic factorization failed: {e:?}"))?;
        // Where D's entries sit among the factor's values.
        let mut diag = Vec::with_capacity(n);
        match symbolic.raw() {
            SymbolicCholeskyRaw::Simplicial(s) => {
                for j in 0..n {
                    let p = s.col_ptr()[j];
                    if s.row_idx().get(p) != Some(&j) {
                        return Err("unexpected layout of the LDLT factor".into());
                    }
                    diag.push(p);
                }
            }
            SymbolicCholeskyRaw::Supernodal(s) => {
                // Supernode k holds columns begin..end as a column-major block
                // of (its off-diagonal rows + its columns) rows.
                let (begin, end) = (s.supernode_begin(), s.supernode_end());
                let (rows_ptr, val_ptr) = (s.col_ptr_for_row_idx(), s.col_ptr_for_val());
                for k in 0..s.n_supernodes() {
                    let ncols = end[k] - begin[k];
                    let nrows = (rows_ptr[k + 1] - rows_ptr[k]) + ncols;
                    for c in 0..ncols {
                        diag.push(val_ptr[k] + c * nrows + c);
                    }
                }
                if diag.len() != n {
                    return Err("unexpected layout of the supernodal LDLT factor".into());
                }
            }
        }
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_ldlt_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
        ]);
        let mem = MemBuffer::try_new(req)
            .map_err(|_| "out of memory for the factorization".to_string())?;
        let len = symbolic.len_val();
        Ok(Ldlt {
            n,
            pattern,
            symbolic,
            l_values: vec![0.0; len],
            diag,
            mem,
            factored: false,
            values: Vec::new(),
            scale: vec![1.0; n],
            scaled: Vec::new(),
            rhs: vec![0.0; n],
            residual: vec![0.0; n],
            check_inertia: std::env::var_os("NMPCC_CHECK_INERTIA").is_some(),
        })
    }

    pub fn dim(&self) -> usize {
        self.n
    }

    /// Nonzeros of L.
    pub fn factor_nnz(&self) -> usize {
        self.l_values.len()
    }

    /// Symmetric Ruiz equilibration: D with every row and column of D A D of
    /// infinity norm near 1. Barrier terms put entries of 1e12 beside entries
    /// of 1 on the diagonal; without pivoting, an elimination order that meets
    /// such a column late loses all accuracy (measured: refinement diverging to
    /// a residual of 3e0 on the noisy CSTR). Scaling keeps the inertia (Sylvester).
    fn equilibrate(&mut self) {
        let cp = self.pattern.col_ptr();
        let ri = self.pattern.row_idx();
        self.scale.iter_mut().for_each(|d| *d = 1.0);
        let mut norm = vec![0.0f64; self.n];
        for _ in 0..RUIZ_PASSES {
            norm.iter_mut().for_each(|v| *v = 0.0);
            for j in 0..self.n {
                for p in cp[j]..cp[j + 1] {
                    let i = ri[p];
                    let a = (self.scale[i] * self.values[p] * self.scale[j]).abs();
                    norm[i] = norm[i].max(a);
                    norm[j] = norm[j].max(a);
                }
            }
            for (d, &r) in self.scale.iter_mut().zip(&norm) {
                if r > 0.0 && r.is_finite() {
                    *d /= r.sqrt();
                }
            }
        }
        self.scaled.clear();
        for j in 0..self.n {
            for p in cp[j]..cp[j + 1] {
                let i = ri[p];
                self.scaled
                    .push(self.scale[i] * self.values[p] * self.scale[j]);
            }
        }
    }

    /// Factor the matrix with these values (in the pattern's order).
    pub fn factor(&mut self, values: &[f64]) -> Inertia {
        self.values.clear();
        self.values.extend_from_slice(values);
        self.equilibrate();
        let a = SparseColMatRef::new(self.pattern.as_ref(), &self.scaled);
        // Without pivoting, an exact (or round-off) zero pivot of a nonsingular
        // matrix stops the factorization. Such pivots are replaced by a tiny value
        // of their own sign; the inertia of the matrix is kept (a tiny perturbation
        // of a nonsingular matrix) and refinement against the unperturbed matrix
        // in `solve` removes it from the solution.
        // Absolute thresholds: barrier terms make the largest entries 1e10 and
        // more, so thresholds relative to them would replace genuine pivots.
        let regularization = LdltRegularization {
            dynamic_regularization_signs: None,
            dynamic_regularization_delta: 1e-9,
            dynamic_regularization_epsilon: 1e-14,
        };
        let result = self.symbolic.factorize_numeric_ldlt(
            &mut self.l_values,
            a,
            Side::Upper,
            regularization,
            Par::Seq,
            MemStack::new(&mut self.mem),
            Default::default(),
        );
        self.factored = result.is_ok();
        if result.is_err() {
            return Inertia {
                zero: 1,
                ..Inertia::default()
            };
        }
        let mut inertia = Inertia::default();
        for &p in &self.diag {
            let d = self.l_values[p];
            if !d.is_finite() || d == 0.0 {
                inertia.zero += 1;
            } else if d > 0.0 {
                inertia.positive += 1;
            } else {
                inertia.negative += 1;
            }
        }
        if inertia.zero > 0 {
            self.factored = false;
        }
        if self.check_inertia && self.n <= 3000 {
            let dense = self.dense_inertia();
            if dense != inertia {
                eprintln!("inertia check: LDLT says {inertia:?}, eigenvalues say {dense:?}");
            }
        }
        inertia
    }

    /// The inertia from a dense symmetric eigendecomposition (a debugging aid:
    /// `NMPCC_CHECK_INERTIA=1` compares it with the factorization's), of the
    /// equilibrated matrix: the same inertia (Sylvester), and entries of at
    /// most 1 where the barrier terms make the raw ones 1e10 and more, so that
    /// the zero threshold does not swallow the spectrum.
    fn dense_inertia(&self) -> Inertia {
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
        let mut out = Inertia::default();
        for &v in eig.eigenvalues.iter() {
            if v.abs() <= f64::EPSILON * scale * (self.n as f64) {
                out.zero += 1;
            } else if v > 0.0 {
                out.positive += 1;
            } else {
                out.negative += 1;
            }
        }
        out
    }

    fn solve_raw(&mut self, rhs: &mut [f64]) {
        for (v, d) in rhs.iter_mut().zip(&self.scale) {
            *v *= d;
        }
        let ldlt = LdltRef::new(&self.symbolic, &self.l_values);
        ldlt.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(rhs, self.n, 1),
            Par::Seq,
            MemStack::new(&mut self.mem),
        );
        for (v, d) in rhs.iter_mut().zip(&self.scale) {
            *v *= d;
        }
    }

    /// y = A x for the factored matrix (symmetric, from its upper triangle).
    pub fn multiply(&self, x: &[f64], y: &mut [f64]) {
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

    /// Solve A x = rhs in place, with up to `refine` steps of iterative
    /// refinement. Returns the relative residual ||A x - b|| / ||b||.
    pub fn solve(&mut self, rhs: &mut [f64], refine: usize) -> f64 {
        let mut b = std::mem::take(&mut self.rhs);
        let mut r = std::mem::take(&mut self.residual);
        b.copy_from_slice(rhs);
        self.solve_raw(rhs);
        let bnorm = b.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-300);
        let mut res = f64::INFINITY;
        for step in 0..=refine {
            self.multiply(rhs, &mut r);
            for i in 0..self.n {
                r[i] = b[i] - r[i];
            }
            res = r.iter().fold(0.0f64, |m, v| m.max(v.abs())) / bnorm;
            if step == refine || res < 1e-14 || !res.is_finite() {
                break;
            }
            self.solve_raw(&mut r);
            for i in 0..self.n {
                rhs[i] += r[i];
            }
        }
        self.rhs = b;
        self.residual = r;
        res
    }
}

/// A symmetric matrix pattern built from (row, col) entries, upper triangle.
pub struct Pattern {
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

    pub fn diagonal(&self, j: usize) -> usize {
        self.col_ptr[j + 1] - 1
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

    #[test]
    fn simplicial_and_supernodal_factors_agree_with_the_eigenvalues() {
        let (p, vals) = kkt(400, 150);
        let n = p.n;
        let mut results = Vec::new();
        for layout in [FactorLayout::Simplicial, FactorLayout::Supernodal] {
            let mut l = Ldlt::with_layout(n, p.col_ptr.clone(), p.row_idx.clone(), layout).unwrap();
            let inertia = l.factor(&vals);
            assert_eq!(inertia, l.dense_inertia(), "{layout:?}");
            let mut x: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
            let b = x.clone();
            let res = l.solve(&mut x, 3);
            assert!(res < 1e-10, "{layout:?}: residual {res}");
            let mut back = vec![0.0; n];
            l.multiply(&x, &mut back);
            let err = back
                .iter()
                .zip(&b)
                .map(|(a, c)| (a - c).abs())
                .fold(0.0, f64::max);
            assert!(err < 1e-9, "{layout:?}: {err}");
            results.push((inertia, x));
        }
        assert_eq!(results[0].0, results[1].0);
        let diff = results[0]
            .1
            .iter()
            .zip(&results[1].1)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(diff < 1e-8, "the two layouts' solutions differ by {diff}");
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
