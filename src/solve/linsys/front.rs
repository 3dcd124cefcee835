//! Partial LDLᵀ of one dense symmetric front with threshold 1×1/2×2 pivoting
//! (Duff & Reid's test, as MA57 and MUMPS apply it), the kernel of the
//! multifrontal factorization.
//!
//! A front is an m×m symmetric matrix, column-major, of which only the lower
//! triangle is read and written. Its first k columns are *fully summed*: every
//! contribution to them has been added, so they may be eliminated. A pivot is
//! taken from them only if it is stable against its whole column, rows of the
//! rest of the front included; the fully summed columns that never pass are left
//! uneliminated (delayed) for the parent front, where more of their column is
//! known. At a root (`must_finish`) nothing can be delayed: there the
//! Bunch–Kaufman choice is taken whatever the threshold says, which is stable on
//! its own, and a column of round-off only is a zero pivot.
//!
//! Invariants: after `factor` returns p, columns 0..p hold L below their pivot
//! blocks (unit diagonal implied; inside a 2×2 block the subdiagonal entry is
//! D's), D on the diagonal, and the trailing (m−p)×(m−p) lower triangle is the
//! Schur complement of the eliminated pivots; `order` says which original row
//! each position now holds.
//!
//! Blocked as LAPACK's `dsytrf` is: within a panel of up to `PANEL` pivots, a
//! candidate column is brought up to date from the panel's pivots before it is
//! tested (left-looking); after the panel, one lower-triangular matrix product
//! updates the whole trailing matrix (right-looking), where the flops are.

use faer::linalg::matmul::triangular::{self, BlockStructure};
use faer::{Accum, MatMut, MatRef, Par};

/// Pivots eliminated between two trailing updates.
const PANEL: usize = 16;
/// Trailing updates of at most this many multiply-adds (rows² × pivots) run
/// as plain loops.
const SMALL_UPDATE: usize = 4096;
/// The largest Duff–Reid threshold u the solver may ask for (IPOPT's
/// `mumps_pivtolmax`): a pivot's entries of L are bounded by 1/u.
pub(crate) const MAX_THRESHOLD: f64 = 0.1;
/// Entries at most this large (of a matrix whose rows are equilibrated to norm
/// one) are round-off: a column of nothing larger is a zero pivot.
pub(crate) const ZERO_PIVOT: f64 = 1e-13;

/// One block of D.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Block {
    /// A 1×1 pivot (0 for a zero pivot).
    One(f64),
    /// A 2×2 pivot [[a, b], [b, c]] with ac − b² ≠ 0.
    Two(f64, f64, f64),
}

/// Buffers reused from front to front.
#[derive(Default)]
pub(crate) struct Workspace {
    /// m × (PANEL + 1): the panel's updated columns, W = L D.
    w: Vec<f64>,
    v1: Vec<f64>,
    v2: Vec<f64>,
}

/// How a candidate was accepted.
enum Choice {
    One(usize),
    /// A 1×1 pivot at the second candidate r (its column is in `v2`).
    OneSecond(usize),
    Two(usize, usize),
}

struct Panel<'a> {
    a: &'a mut [f64],
    m: usize,
    /// First pivot of the panel.
    p0: usize,
    /// Next position to eliminate.
    cur: usize,
    /// Columns of W in use (pivots of this panel, 2×2 counting two).
    w_cols: usize,
    /// The pivot threshold u.
    threshold: f64,
}

impl Panel<'_> {
    /// Column j (rows cur..m) brought up to date with this panel's pivots:
    /// v[i] = A[i, j] − Σ_t L[i, p0 + t] W[j, t].
    fn updated_column(&self, j: usize, w: &[f64], v: &mut [f64]) {
        let (m, cur) = (self.m, self.cur);
        // Rows cur..j from row j (left of the diagonal), rows j..m from column j.
        for i in cur..j {
            v[i] = self.a[j + i * m];
        }
        v[j..m].copy_from_slice(&self.a[j + j * m..(j + 1) * m]);
        // Four columns a pass: v is read and written a quarter as often.
        let mut t = 0;
        while t + 4 <= self.w_cols {
            let c = |k: usize| &self.a[(self.p0 + t + k) * m + cur..(self.p0 + t + k + 1) * m];
            let (c0, c1, c2, c3) = (c(0), c(1), c(2), c(3));
            let wj = |k: usize| w[j + (t + k) * m];
            let (w0, w1, w2, w3) = (wj(0), wj(1), wj(2), wj(3));
            for (i, vi) in v[cur..m].iter_mut().enumerate() {
                *vi -= (c0[i] * w0 + c1[i] * w1) + (c2[i] * w2 + c3[i] * w3);
            }
            t += 4;
        }
        for t in t..self.w_cols {
            let wjt = w[j + t * m];
            if wjt == 0.0 {
                continue;
            }
            let col = &self.a[(self.p0 + t) * m + cur..(self.p0 + t + 1) * m];
            for (vi, ci) in v[cur..m].iter_mut().zip(col) {
                *vi -= ci * wjt;
            }
        }
    }

    /// Exchange positions x < y of the front's trailing symmetric matrix, the
    /// rows of the L columns before `cur`, W's rows and `order`.
    fn swap(&mut self, x: usize, y: usize, w: &mut [f64], order: &mut [usize]) {
        if x == y {
            return;
        }
        let (x, y) = (x.min(y), x.max(y));
        let m = self.m;
        let a = &mut *self.a;
        // Columns before x: rows x and y both lie below the diagonal.
        for t in 0..x {
            a.swap(x + t * m, y + t * m);
        }
        for t in 0..self.w_cols {
            w.swap(x + t * m, y + t * m);
        }
        // The trailing part, rows and columns >= cur (x >= cur).
        for i in y + 1..m {
            a.swap(i + x * m, i + y * m);
        }
        for i in x + 1..y {
            a.swap(i + x * m, y + i * m);
        }
        a.swap(x + x * m, y + y * m);
        order.swap(x, y);
    }
}

/// Largest |x| of a slice, in four lanes (a fold over `f64::max` neither
/// vectorizes nor skips its NaN handling; a NaN here comes out as 0 or not at
/// all, and the matrix was checked finite before the factorization).
fn max_abs(v: &[f64]) -> f64 {
    let mut acc = [0.0f64; 4];
    let chunks = v.chunks_exact(4);
    let rest = chunks.remainder();
    for c in chunks {
        for k in 0..4 {
            let a = c[k].abs();
            acc[k] = if a > acc[k] { a } else { acc[k] };
        }
    }
    let mut g = acc[0].max(acc[1]).max(acc[2].max(acc[3]));
    for x in rest {
        let a = x.abs();
        g = if a > g { a } else { g };
    }
    g
}

/// Largest |v[i]| over rows from..m other than the listed ones.
fn max_abs_except(v: &[f64], from: usize, skip: [usize; 2]) -> f64 {
    let (a, b) = (skip[0].min(skip[1]), skip[0].max(skip[1]));
    let mut g = 0.0f64;
    let mut lo = from;
    for s in [a, b] {
        if s >= lo && s < v.len() {
            g = g.max(max_abs(&v[lo..s]));
            lo = s + 1;
        }
    }
    g.max(max_abs(&v[lo.min(v.len())..]))
}

/// Eliminate up to k pivots of the front `a` (m × m, lower, column-major) from
/// its first k columns; returns how many were eliminated and appends D's blocks
/// to `blocks`. `order` (length m, the caller's row labels) is permuted along.
#[allow(clippy::too_many_arguments)]
pub fn factor(
    a: &mut [f64],
    m: usize,
    k: usize,
    must_finish: bool,
    threshold: f64,
    order: &mut [usize],
    blocks: &mut Vec<Block>,
    ws: &mut Workspace,
) -> usize {
    debug_assert!(a.len() >= m * m && k <= m && order.len() == m);
    ws.w.resize(m * (PANEL + 1), 0.0);
    ws.v1.resize(m, 0.0);
    ws.v2.resize(m, 0.0);
    let Workspace { w, v1, v2 } = ws;
    let mut panel = Panel {
        a,
        m,
        p0: 0,
        cur: 0,
        w_cols: 0,
        threshold,
    };
    let mut scan = Scan {
        from: 0,
        progress: false,
    };
    while panel.cur < k {
        panel.p0 = panel.cur;
        panel.w_cols = 0;
        let mut stalled = false;
        while panel.w_cols < PANEL && panel.cur < k {
            let Some(choice) = choose(&panel, &mut scan, k, must_finish, w, v1, v2) else {
                stalled = true;
                break;
            };
            apply(&mut panel, choice, w, v1, v2, order, blocks);
        }
        trailing_update(&mut panel, w);
        if stalled {
            break;
        }
    }
    panel.cur
}

/// Where the search for the next pivot goes on. Candidates are tested in
/// passes over the fully summed columns: one that fails stays where it is
/// and the pass moves on; a new pass over the ones that failed starts only if
/// the last one eliminated something (a pivot changes the columns it is
/// joined to). Restarting every search at the first column instead retests
/// the same failing columns for every pivot: quadratic in the front's fully
/// summed columns (a 5,000-variable pyomo.dae model spent minutes so).
struct Scan {
    from: usize,
    /// A pivot was taken in this pass.
    progress: bool,
}

/// Find a stable pivot among the fully summed columns cur..k: each candidate
/// j in turn, as a 1×1 pivot, a 2×2 with the row r of its largest fully
/// summed entry, or r alone. None if every candidate of a pass fails after a
/// pass that took none (not at a root, which takes Bunch–Kaufman's choice).
fn choose(
    panel: &Panel,
    scan: &mut Scan,
    k: usize,
    must_finish: bool,
    w: &[f64],
    v1: &mut [f64],
    v2: &mut [f64],
) -> Option<Choice> {
    loop {
        let start = scan.from.max(panel.cur);
        if let Some((choice, next)) = first_acceptable(panel, start, k, must_finish, w, v1, v2) {
            scan.from = next;
            scan.progress = true;
            return Some(choice);
        }
        if !scan.progress {
            return None;
        }
        scan.from = panel.cur;
        scan.progress = false;
    }
}

/// The first acceptable pivot with a candidate in start..k, and where the
/// pass goes on after it.
fn first_acceptable(
    panel: &Panel,
    start: usize,
    k: usize,
    must_finish: bool,
    w: &[f64],
    v1: &mut [f64],
    v2: &mut [f64],
) -> Option<(Choice, usize)> {
    let cur = panel.cur;
    // At a root, Bunch–Kaufman's constant: its choice is stable without a test.
    let alpha = (1.0 + 17f64.sqrt()) / 8.0;
    for j in start..k {
        panel.updated_column(j, w, v1);
        let ajj = v1[j];
        let gamma_j = max_abs_except(v1, cur, [j, j]);
        if gamma_j.max(ajj.abs()) <= ZERO_PIVOT {
            // Nothing but round-off in the column: it stays so in every later
            // front (its entries are final), a zero eigenvalue.
            return Some((Choice::One(j), j + 1));
        }
        let u = if must_finish { alpha } else { panel.threshold };
        if ajj.abs() > ZERO_PIVOT && ajj.abs() >= u * gamma_j {
            return Some((Choice::One(j), j + 1));
        }
        // r: the largest entry of column j among the fully summed rows.
        let mut r = usize::MAX;
        let mut arj = 0.0f64;
        for i in cur..k {
            if i != j && v1[i].abs() > arj.abs() {
                r = i;
                arj = v1[i];
            }
        }
        if r == usize::MAX {
            if must_finish {
                // Only non-fully-summed rows: cannot happen at a root, where
                // every row is fully summed; take the pivot as it is.
                return Some((Choice::One(j), j + 1));
            }
            continue;
        }
        panel.updated_column(r, w, v2);
        let arr = v2[r];
        let det = ajj * arr - arj * arj;
        let gj = max_abs_except(v1, cur, [j, r]);
        let gr = max_abs_except(v2, cur, [j, r]);
        let two_ok = if must_finish {
            det.abs() > ZERO_PIVOT * arj * arj
        } else {
            // Duff & Reid: |P⁻¹| (gj, gr)ᵀ <= (1/u, 1/u)ᵀ.
            det.abs() > ZERO_PIVOT * arj * arj
                && (arr.abs() * gj + arj.abs() * gr) * u <= det.abs()
                && (arj.abs() * gj + ajj.abs() * gr) * u <= det.abs()
        };
        let gamma_r = max_abs_except(v2, cur, [r, r]);
        if must_finish {
            // Bunch–Kaufman's cases 2 to 4.
            if ajj.abs() * gamma_r >= alpha * arj * arj && ajj.abs() > ZERO_PIVOT {
                return Some((Choice::One(j), j + 1));
            }
            if arr.abs() >= alpha * gamma_r && arr.abs() > ZERO_PIVOT {
                return Some((Choice::OneSecond(r), j.max(r) + 1));
            }
            if two_ok {
                return Some((Choice::Two(j, r), j.max(r) + 1));
            }
            return Some((Choice::One(j), j + 1));
        }
        if two_ok {
            return Some((Choice::Two(j, r), j.max(r) + 1));
        }
        if arr.abs() > ZERO_PIVOT && arr.abs() >= u * gamma_r {
            return Some((Choice::OneSecond(r), j.max(r) + 1));
        }
    }
    None
}

/// Move the chosen pivot to `cur`, write its L and D, and its W columns.
fn apply(
    panel: &mut Panel,
    choice: Choice,
    w: &mut [f64],
    v1: &mut [f64],
    v2: &mut [f64],
    order: &mut [usize],
    blocks: &mut Vec<Block>,
) {
    let m = panel.m;
    let cur = panel.cur;
    match choice {
        Choice::One(j) | Choice::OneSecond(j) => {
            let v: &mut [f64] = if matches!(choice, Choice::One(_)) {
                v1
            } else {
                v2
            };
            panel.swap(cur, j, w, order);
            v.swap(cur, j);
            // A pivot of round-off is a zero eigenvalue: its column is dropped
            // (L and W zero), exact to round-off when the column is round-off
            // too, and otherwise a singular matrix that the inertia reports.
            let d = if v[cur].abs() > ZERO_PIVOT {
                v[cur]
            } else {
                0.0
            };
            let wc = panel.w_cols;
            let (inv, keep) = if d != 0.0 { (1.0 / d, 1.0) } else { (0.0, 0.0) };
            let a = &mut *panel.a;
            a[cur + cur * m] = d;
            for i in cur..m {
                w[i + wc * m] = v[i] * keep;
            }
            for i in cur + 1..m {
                a[i + cur * m] = v[i] * inv;
            }
            blocks.push(Block::One(d));
            panel.w_cols += 1;
            panel.cur += 1;
        }
        Choice::Two(j, r) => {
            panel.swap(cur, j, w, order);
            v1.swap(cur, j);
            v2.swap(cur, j);
            let r = if r == cur { j } else { r };
            panel.swap(cur + 1, r, w, order);
            v1.swap(cur + 1, r);
            v2.swap(cur + 1, r);
            let (d11, d21, d22) = (v1[cur], v1[cur + 1], v2[cur + 1]);
            let det = d11 * d22 - d21 * d21;
            let wc = panel.w_cols;
            let a = &mut *panel.a;
            a[cur + cur * m] = d11;
            a[cur + 1 + cur * m] = d21;
            a[cur + 1 + (cur + 1) * m] = d22;
            for i in cur..m {
                w[i + wc * m] = v1[i];
                w[i + (wc + 1) * m] = v2[i];
            }
            // [L_i,cur, L_i,cur+1] = [v1_i, v2_i] D⁻¹.
            for i in cur + 2..m {
                let (x, y) = (v1[i], v2[i]);
                a[i + cur * m] = (x * d22 - y * d21) / det;
                a[i + (cur + 1) * m] = (y * d11 - x * d21) / det;
            }
            blocks.push(Block::Two(d11, d21, d22));
            panel.w_cols += 2;
            panel.cur += 2;
        }
    }
}

/// A[cur.., cur..] −= L[cur.., p0..cur] W[cur.., ..]ᵀ, lower triangle only.
fn trailing_update(panel: &mut Panel, w: &[f64]) {
    let (m, cur, p0, nw) = (panel.m, panel.cur, panel.p0, panel.w_cols);
    let rest = m - cur;
    if nw == 0 || rest == 0 {
        return;
    }
    // Columns p0..cur (L) and cur..m (the trailing matrix) do not overlap.
    let (left, right) = panel.a.split_at_mut(cur * m);
    if rest * rest * nw <= SMALL_UPDATE {
        // Below this a matrix-product call costs more than the loops.
        for c in 0..rest {
            let dst = &mut right[cur + c * m..(c + 1) * m];
            for t in 0..nw {
                let wct = w[cur + c + t * m];
                if wct == 0.0 {
                    continue;
                }
                let l = &left[(p0 + t) * m + cur..(p0 + t + 1) * m];
                for r in c..rest {
                    dst[r] -= l[r] * wct;
                }
            }
        }
        return;
    }
    let l = MatRef::from_column_major_slice_with_stride(&left[cur + p0 * m..], rest, nw, m);
    let wt = MatRef::from_column_major_slice_with_stride(&w[cur..], rest, nw, m);
    let dst = MatMut::from_column_major_slice_with_stride_mut(&mut right[cur..], rest, rest, m);
    triangular::matmul(
        dst,
        BlockStructure::TriangularLower,
        Accum::Add,
        l,
        BlockStructure::Rectangular,
        wt.transpose(),
        BlockStructure::Rectangular,
        -1.0,
        Par::Seq,
    );
}

/// y = D⁻¹ y for the blocks (a zero pivot gives 0: a least-norm choice on a
/// singular matrix, whose inertia has already told the caller).
pub(crate) fn solve_diagonal(blocks: &[Block], y: &mut [f64]) {
    let mut i = 0;
    for b in blocks {
        match *b {
            Block::One(d) => {
                y[i] = if d != 0.0 { y[i] / d } else { 0.0 };
                i += 1;
            }
            Block::Two(a, b, c) => {
                let det = a * c - b * b;
                let (x, z) = (y[i], y[i + 1]);
                y[i] = (c * x - b * z) / det;
                y[i + 1] = (a * z - b * x) / det;
                i += 2;
            }
        }
    }
}

/// Positive, negative and zero eigenvalues of D.
pub fn inertia(blocks: &[Block]) -> (usize, usize, usize) {
    let (mut pos, mut neg, mut zero) = (0, 0, 0);
    for b in blocks {
        match *b {
            Block::One(d) if d > 0.0 => pos += 1,
            Block::One(d) if d < 0.0 => neg += 1,
            Block::One(_) => zero += 1,
            Block::Two(a, b, c) => {
                let det = a * c - b * b;
                if det < 0.0 {
                    pos += 1;
                    neg += 1;
                } else if a + c > 0.0 {
                    pos += 2;
                } else {
                    neg += 2;
                }
            }
        }
    }
    (pos, neg, zero)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    /// Rebuild P A Pᵀ from the factor of a fully factored front and compare.
    fn reconstruct(a: &[f64], m: usize, blocks: &[Block]) -> Vec<f64> {
        let mut l = vec![0.0; m * m];
        let mut d = vec![0.0; m * m];
        let mut i = 0;
        for b in blocks {
            match *b {
                Block::One(x) => {
                    l[i + i * m] = 1.0;
                    d[i + i * m] = x;
                    for r in i + 1..m {
                        l[r + i * m] = a[r + i * m];
                    }
                    i += 1;
                }
                Block::Two(x, y, z) => {
                    for c in [i, i + 1] {
                        l[c + c * m] = 1.0;
                        for r in i + 2..m {
                            l[r + c * m] = a[r + c * m];
                        }
                    }
                    d[i + i * m] = x;
                    d[i + 1 + i * m] = y;
                    d[i + (i + 1) * m] = y;
                    d[i + 1 + (i + 1) * m] = z;
                    i += 2;
                }
            }
        }
        let mut out = vec![0.0; m * m];
        for r in 0..m {
            for c in 0..m {
                let mut s = 0.0;
                for p in 0..m {
                    for q in 0..m {
                        s += l[r + p * m] * d[p + q * m] * l[c + q * m];
                    }
                }
                out[r + c * m] = s;
            }
        }
        out
    }

    #[test]
    fn a_zero_diagonal_kkt_front_factors_with_two_by_two_pivots() {
        let mut seed = 7;
        for m in [2usize, 5, 9, 40, 70] {
            let mut full = vec![0.0; m * m];
            for j in 0..m {
                for i in j..m {
                    // Zero diagonal in the second half, as a constraint block.
                    let v = if i == j && j >= m / 2 {
                        0.0
                    } else {
                        lcg(&mut seed)
                    };
                    full[i + j * m] = v;
                    full[j + i * m] = v;
                }
            }
            let mut a = full.clone();
            let mut order: Vec<usize> = (0..m).collect();
            let mut blocks = Vec::new();
            let p = factor(
                &mut a,
                m,
                m,
                true,
                1e-2,
                &mut order,
                &mut blocks,
                &mut Workspace::default(),
            );
            assert_eq!(p, m);
            let back = reconstruct(&a, m, &blocks);
            for r in 0..m {
                for c in 0..m {
                    let want = full[order[r] + order[c] * m];
                    assert!(
                        (back[r + c * m] - want).abs() < 1e-10,
                        "m {m}: ({r},{c}) {} vs {want}",
                        back[r + c * m]
                    );
                }
            }
        }
    }

    #[test]
    fn an_unstable_pivot_is_delayed_and_the_schur_complement_is_kept() {
        // [[1e-9, 1], [1, 0]] bordered by a non-fully-summed row: the only fully
        // summed column has a tiny diagonal and no fully summed partner, so it
        // is delayed; the front stays as it was.
        let m = 2;
        let full = vec![1e-9, 1.0, 1.0, 3.0];
        let mut a = full.clone();
        let mut order = vec![0, 1];
        let mut blocks = Vec::new();
        let p = factor(
            &mut a,
            m,
            1,
            false,
            1e-2,
            &mut order,
            &mut blocks,
            &mut Workspace::default(),
        );
        assert_eq!(p, 0);
        assert!(blocks.is_empty());
        assert_eq!(a[0], 1e-9);
        assert_eq!(a[3], 3.0);
    }
}
