//! faer's sparse LDLᵀ without pivoting: the factorization nmpcc used before it
//! had its own pivoting one, kept to measure against ([`super::LinearSolver`]).
//!
//! It cannot pivot: pivots within 1e-14 of zero are replaced by 1e-9 of their
//! sign, which keeps a nonsingular matrix's inertia only when no pivot is
//! small for want of pivoting. On ill-conditioned KKT matrices (the do-mpc
//! CSTR's) it reports wrong inertias; [`super::multifrontal`] does not.

use super::Inertia;
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::ldlt::factor::LdltRegularization;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, LdltRef, SymbolicCholesky,
    SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};

/// The value a tiny pivot is replaced by (with its sign).
const REPLACEMENT: f64 = 1e-9;

/// How the factor is stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FactorLayout {
    /// faer decides by the flop count (the train's KKT matrices go supernodal).
    Auto,
    Simplicial,
    Supernodal,
}

pub(crate) struct Unpivoted {
    symbolic: SymbolicCholesky<usize>,
    l_values: Vec<f64>,
    diag: Vec<usize>,
    /// Each column's entries of L below its diagonal, as a range of `l_values`
    /// (read by the tests, which show why this factor cannot be a fast path).
    #[cfg_attr(not(test), allow(dead_code))]
    below: Vec<(usize, usize)>,
    mem: MemBuffer,
}

impl Unpivoted {
    pub fn new(
        pattern: SymbolicSparseColMatRef<'_, usize>,
        layout: FactorLayout,
    ) -> Result<Unpivoted, String> {
        let n = pattern.nrows();
        let params = CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: match layout {
                FactorLayout::Auto => SupernodalThreshold::AUTO,
                FactorLayout::Simplicial => SupernodalThreshold::FORCE_SIMPLICIAL,
                FactorLayout::Supernodal => SupernodalThreshold::FORCE_SUPERNODAL,
            },
            ..Default::default()
        };
        let symbolic =
            factorize_symbolic_cholesky(pattern, Side::Upper, SymmetricOrdering::Amd, params)
                .map_err(|e| format!("symbolic factorization failed: {e:?}"))?;
        // Where D's entries sit among the factor's values.
        let mut diag = Vec::with_capacity(n);
        let mut below = Vec::with_capacity(n);
        match symbolic.raw() {
            SymbolicCholeskyRaw::Simplicial(s) => {
                for j in 0..n {
                    let p = s.col_ptr()[j];
                    if s.row_idx().get(p) != Some(&j) {
                        return Err("unexpected layout of the LDLT factor".into());
                    }
                    diag.push(p);
                    below.push((p + 1, s.col_ptr()[j + 1]));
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
                        below.push((val_ptr[k] + c * nrows + c + 1, val_ptr[k] + (c + 1) * nrows));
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
        Ok(Unpivoted {
            symbolic,
            l_values: vec![0.0; len],
            diag,
            below,
            mem,
        })
    }

    /// The largest |L_ij| of the last factor: at most 1/u, it is a factor
    /// that threshold pivoting with u could have chosen (the a posteriori test
    /// of Hogg, Duff & Lopez 2020).
    #[cfg_attr(not(test), allow(dead_code))]
    pub(crate) fn max_l(&self) -> f64 {
        let mut big = 0.0f64;
        for &(a, b) in &self.below {
            for v in &self.l_values[a..b] {
                big = big.max(v.abs());
            }
        }
        big
    }

    /// Factor the (equilibrated) matrix; None if faer gave up.
    pub fn factor(&mut self, a: SparseColMatRef<'_, usize, f64>) -> Option<Inertia> {
        // Without pivoting, an exact (or round-off) zero pivot of a nonsingular
        // matrix stops the factorization. Such pivots are replaced by a tiny value
        // of their own sign; refinement against the unperturbed matrix removes
        // the perturbation from the solution. Absolute thresholds: the matrix
        // is equilibrated, its entries at most 1.
        let regularization = LdltRegularization {
            dynamic_regularization_signs: None,
            dynamic_regularization_delta: REPLACEMENT,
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
        result.ok()?;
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
        Some(inertia)
    }

    pub fn solve(&mut self, rhs: &mut [f64]) {
        let n = rhs.len();
        let ldlt = LdltRef::new(&self.symbolic, &self.l_values);
        ldlt.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(rhs, n, 1),
            Par::Seq,
            MemStack::new(&mut self.mem),
        );
    }
}
