//! The fill-reducing order of the multifrontal factorization: AMD on a
//! compressed graph in which each column that cannot be a pivot on its own is
//! paired with a neighbour (Duff & Pralet 2005; MUMPS orders symmetric
//! indefinite matrices so).
//!
//! A KKT matrix's constraint rows have zero (or tiny, regularized) diagonals.
//! Plain AMD sees them as cheap to eliminate and orders many of them before
//! any of their variables; each then fails the pivot test in its front and is
//! delayed to the parent, which grows. Paired with the variable of its largest
//! entry, and that variable ordered first, a constraint row meets it in one
//! front: either the variable is a 1×1 pivot and leaves the row a Schur
//! complement of −a²/h, or the two form a 2×2 pivot.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::amd;
use faer::sparse::SymbolicSparseColMatRef;

const NONE: usize = usize::MAX;
/// A partner's entry is at least this fraction of the column's largest.
const PARTNER_FRACTION: f64 = 0.1;

/// The supervertices of the ordering: each column alone or paired with a
/// partner, a pair led by its stronger column (ordered first); by column,
/// its supervertex.
type Pairing = (Vec<usize>, Vec<[usize; 2]>);

fn pair_columns(adjacency: &Adjacency, n: usize, threshold: f64) -> Pairing {
    let mut mate = Vec::new();
    match_weak_columns(adjacency, threshold, &mut mate);
    let mut rep = vec![NONE; n];
    let mut members: Vec<[usize; 2]> = Vec::new();
    for j in 0..n {
        if rep[j] != NONE {
            continue;
        }
        let k = mate[j];
        rep[j] = members.len();
        if k == NONE {
            members.push([j, NONE]);
        } else {
            rep[k] = members.len();
            let lead_first = adjacency.diag_ratio(j) >= adjacency.diag_ratio(k);
            members.push(if lead_first { [j, k] } else { [k, j] });
        }
    }
    (rep, members)
}

/// A matrix's weak columns and the partners its values would pair them
/// with, found once for the matrix and checked against each kept analysis
/// ([`WeakColumns::served_by`]), in buffers kept from matrix to matrix.
#[derive(Default)]
pub(crate) struct WeakColumns {
    adjacency: Adjacency,
    chosen: Vec<usize>,
    mate: Vec<usize>,
    threshold: f64,
}

impl WeakColumns {
    /// For the matrix of the pattern with these values.
    pub(crate) fn update(
        &mut self,
        pattern: SymbolicSparseColMatRef<'_, usize>,
        values: &[f64],
        threshold: f64,
    ) {
        self.adjacency.fill(pattern, values);
        match_weak_columns(&self.adjacency, threshold, &mut self.chosen);
        self.threshold = threshold;
    }

    /// Whether an ordering by `kept` pairs serves the matrix as well as its
    /// own pairs would: every column that fails the threshold and that its
    /// values would pair has a kept partner whose entry is within
    /// [`PARTNER_FRACTION`] of the partner these values choose. Other
    /// differences (pairs of two strong columns, another partner as good)
    /// move fill, not stability; demanding the very same pairs analysed most
    /// warm solves of a closed loop again.
    pub(crate) fn served_by(&mut self, kept: &[[usize; 2]]) -> bool {
        let n = self.chosen.len();
        refill(&mut self.mate, n, NONE);
        for &[a, b] in kept {
            if b != NONE {
                self.mate[a] = b;
                self.mate[b] = a;
            }
        }
        let adjacency = &self.adjacency;
        let entry = |j: usize, k: usize| {
            adjacency
                .of(j)
                .iter()
                .find(|&&(r, _)| r == k)
                .map_or(0.0, |&(_, a)| a)
        };
        (0..n).all(|j| {
            let (f, k) = (self.chosen[j], self.mate[j]);
            f == NONE
                || k == f
                || adjacency.diag_ratio(j) >= self.threshold
                || (k != NONE && entry(j, k) >= PARTNER_FRACTION * entry(j, f))
        })
    }
}

/// `fwd[new] = old`, `inv[old] = new`, and the pairs ordered.
pub(crate) type PairedOrder = (Vec<usize>, Vec<usize>, Vec<[usize; 2]>);

/// The order of the upper-triangle pattern with these (equilibrated) values.
pub(crate) fn paired_amd(
    pattern: SymbolicSparseColMatRef<'_, usize>,
    values: &[f64],
    threshold: f64,
) -> Result<PairedOrder, String> {
    let n = pattern.nrows();
    let adjacency = Adjacency::new(pattern, values);
    let (rep, members) = pair_columns(&adjacency, n, threshold);
    let ns = members.len();
    // The compressed graph's symmetric pattern, sorted rows, no diagonal.
    let mut col_ptr = Vec::with_capacity(ns + 1);
    let mut row_idx = Vec::new();
    let mut mark = vec![NONE; ns];
    col_ptr.push(0);
    for (s, pair) in members.iter().enumerate() {
        let start = row_idx.len();
        for &j in pair.iter().filter(|&&j| j != NONE) {
            for &(k, _) in adjacency.of(j) {
                let t = rep[k];
                if t != s && mark[t] != s {
                    mark[t] = s;
                    row_idx.push(t);
                }
            }
        }
        row_idx[start..].sort_unstable();
        col_ptr.push(row_idx.len());
    }
    let nnz = row_idx.len();
    let compressed = SymbolicSparseColMatRef::new_checked(ns, ns, &col_ptr, None, &row_idx);
    let mut sperm = vec![0usize; ns];
    let mut sinv = vec![0usize; ns];
    let mut mem = MemBuffer::try_new(amd::order_scratch::<usize>(ns, nnz))
        .map_err(|_| "out of memory for the ordering".to_string())?;
    amd::order(
        &mut sperm,
        &mut sinv,
        compressed,
        amd::Control::default(),
        MemStack::new(&mut mem),
    )
    .map_err(|e| format!("the ordering failed: {e:?}"))?;
    let mut fwd = Vec::with_capacity(n);
    for &s in &sperm {
        fwd.extend(members[s].iter().copied().filter(|&j| j != NONE));
    }
    let mut inv = vec![0usize; n];
    for (new, &old) in fwd.iter().enumerate() {
        inv[old] = new;
    }
    Ok((fwd, inv, members))
}

/// Every column's off-diagonal entries (row, |value|), both triangles, and
/// its diagonal.
#[derive(Default)]
struct Adjacency {
    ptr: Vec<usize>,
    entries: Vec<(usize, f64)>,
    diag: Vec<f64>,
    col_max: Vec<f64>,
    /// Where each column's next entry goes while filling.
    cursor: Vec<usize>,
}

impl Adjacency {
    fn new(pattern: SymbolicSparseColMatRef<'_, usize>, values: &[f64]) -> Adjacency {
        let mut adjacency = Adjacency::default();
        adjacency.fill(pattern, values);
        adjacency
    }

    /// The pattern's symmetric adjacency with these values' magnitudes, in
    /// the buffers this one has.
    fn fill(&mut self, pattern: SymbolicSparseColMatRef<'_, usize>, values: &[f64]) {
        let n = pattern.nrows();
        let (cp, ri) = (pattern.col_ptr(), pattern.row_idx());
        refill(&mut self.ptr, n + 1, 0);
        refill(&mut self.diag, n, 0.0);
        for c in 0..n {
            for p in cp[c]..cp[c + 1] {
                let r = ri[p];
                if r == c {
                    self.diag[c] = values[p].abs();
                } else {
                    self.ptr[r + 1] += 1;
                    self.ptr[c + 1] += 1;
                }
            }
        }
        for j in 0..n {
            self.ptr[j + 1] += self.ptr[j];
        }
        self.cursor.clear();
        self.cursor.extend_from_slice(&self.ptr[..n]);
        refill(&mut self.entries, self.ptr[n], (0, 0.0));
        refill(&mut self.col_max, n, 0.0);
        for c in 0..n {
            for p in cp[c]..cp[c + 1] {
                let r = ri[p];
                if r != c {
                    let a = values[p].abs();
                    self.entries[self.cursor[r]] = (c, a);
                    self.cursor[r] += 1;
                    self.entries[self.cursor[c]] = (r, a);
                    self.cursor[c] += 1;
                    self.col_max[r] = self.col_max[r].max(a);
                    self.col_max[c] = self.col_max[c].max(a);
                }
            }
        }
    }

    fn of(&self, j: usize) -> &[(usize, f64)] {
        &self.entries[self.ptr[j]..self.ptr[j + 1]]
    }

    /// |a_jj| against the column's largest other entry (infinite for a column
    /// with no other entry).
    fn diag_ratio(&self, j: usize) -> f64 {
        if self.col_max[j] > 0.0 {
            self.diag[j] / self.col_max[j]
        } else {
            f64::INFINITY
        }
    }
}

/// Pair each column whose diagonal fails the pivot threshold with the
/// unpaired neighbour of its largest entry (greedy, in column order).
fn match_weak_columns(adj: &Adjacency, threshold: f64, mate: &mut Vec<usize>) {
    let n = adj.diag.len();
    refill(mate, n, NONE);
    for j in 0..n {
        if mate[j] != NONE || adj.diag_ratio(j) >= threshold {
            continue;
        }
        // Among the unpaired neighbours whose entry is within a factor of
        // the largest (a stable 2×2 or Schur complement), the one of least
        // degree: pairing merges the two columns' neighbourhoods, and a
        // high-degree partner (a control in many rows) costs fill.
        let largest = adj
            .of(j)
            .iter()
            .filter(|&&(k, _)| mate[k] == NONE)
            .fold(0.0f64, |m, &(_, a)| m.max(a));
        let mut best = NONE;
        let mut best_degree = usize::MAX;
        for &(k, a) in adj.of(j) {
            let degree = adj.ptr[k + 1] - adj.ptr[k];
            if k != j
                && mate[k] == NONE
                && a >= PARTNER_FRACTION * largest
                && a > 0.0
                && degree < best_degree
            {
                best = k;
                best_degree = degree;
            }
        }
        if best != NONE {
            mate[j] = best;
            mate[best] = j;
        }
    }
}

/// `v` as `len` copies of `value`, in its allocation where that is large enough.
fn refill<T: Copy>(v: &mut Vec<T>, len: usize, value: T) {
    v.clear();
    v.resize(len, value);
}

#[cfg(test)]
mod tests {
    use super::{WeakColumns, NONE};
    use faer::sparse::SymbolicSparseColMatRef;

    /// Two variables (diagonal 1) and a constraint row with a zero diagonal
    /// and entries `a0`, `a1` in their columns: the upper triangle by
    /// columns, and its values.
    fn kkt(a0: f64, a1: f64) -> (Vec<usize>, Vec<usize>, Vec<f64>) {
        (
            vec![0, 1, 2, 5],
            vec![0, 1, 0, 1, 2],
            vec![1.0, 1.0, a0, a1, 0.0],
        )
    }

    fn check(a0: f64, a1: f64, kept: &[[usize; 2]]) -> bool {
        let (cp, ri, values) = kkt(a0, a1);
        let pattern = SymbolicSparseColMatRef::new_checked(3, 3, &cp, None, &ri);
        let mut weak = WeakColumns::default();
        weak.update(pattern, &values, 0.5);
        weak.served_by(kept)
    }

    #[test]
    fn a_kept_partner_as_good_as_the_chosen_one_serves() {
        assert!(check(1.0, 1.0, &[[0, 2], [1, NONE]]));
        assert!(check(1.0, 1.0, &[[1, 2], [0, NONE]]));
    }

    #[test]
    fn a_weak_column_left_alone_or_with_a_weak_partner_does_not() {
        assert!(!check(1.0, 1.0, &[[0, NONE], [1, NONE], [2, NONE]]));
        assert!(!check(1.0, 1e-3, &[[1, 2], [0, NONE]]));
        assert!(check(1.0, 1e-3, &[[0, 2], [1, NONE]]));
    }
}
