//! Multifrontal LDLᵀ with threshold pivoting and delayed pivots (Duff & Reid
//! 1983; the scheme of MA57 and MUMPS) over faer's supernodal symbolic analysis.
//!
//! The assembly tree is faer's supernodal elimination tree of the matrix under
//! the paired AMD order ([`ordering`]). Each supernode is a front: its own
//! columns (and the columns its children could not eliminate) are fully
//! summed, its row pattern follows. A front is assembled from the matrix
//! entries of its columns and the Schur complements of its children
//! (extend-add), partially factored with 1×1/2×2 pivots that pass the
//! threshold test against their whole column ([`front`]), and what it could not
//! eliminate travels to its parent with its Schur complement. A root
//! eliminates everything, with Bunch–Kaufman's choice.
//!
//! Independent subtrees are factored on separate threads (rayon's work
//! stealing balances them); each node's numbers sit behind their own lock,
//! taken by the node's task and, once, by its parent's.
//!
//! Invariants: the inertia is that of the matrix factored, up to pivots of
//! round-off size counted as zero; the symbolic work is done once per pattern,
//! and a factorization only reuses buffers sized by the previous one (delays
//! change the fronts' sizes from one matrix to the next).

use super::front::{self, Block};
use super::{ordering, Inertia};
use faer::linalg::matmul::matmul;
use faer::linalg::triangular_solve::{
    solve_unit_lower_triangular_in_place, solve_unit_upper_triangular_in_place,
};
use faer::perm::PermRef;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SymbolicSparseColMat, SymbolicSparseColMatRef};
use faer::{Accum, MatMut, MatRef, Par, Side};
use rayon::prelude::*;
use std::sync::{Arc, Mutex, MutexGuard};

const UNSET: usize = usize::MAX;

/// Subtrees of fewer estimated flops are factored on the thread that reached
/// them: below this a task costs more than it saves.
const PARALLEL_GRAIN: f64 = 2e6;

/// Columns whose diagonal is below this fraction of their largest entry are
/// paired before the ordering (at least the pivot threshold in force).
const PAIRING_THRESHOLD: f64 = 1e-2;

/// A supernode of the assembly tree: its columns and rows in the permuted order.
struct Node {
    begin: usize,
    end: usize,
    /// Rows below the diagonal block, increasing.
    pattern: Vec<usize>,
    children: Vec<usize>,
    is_root: bool,
    /// The matrix entries of this node's columns, lower triangle in the
    /// permuted order: (position in the values, row, column).
    entries: Vec<(usize, usize, usize)>,
}

/// The symbolic analysis: the order and the assembly tree. Shared (`Arc`)
/// by every factorization of matrices with one pattern, so that a closed
/// loop analyses its NLP's KKT pattern once.
pub(crate) struct Tree {
    /// `fwd[new] = old`.
    fwd: Vec<usize>,
    nodes: Vec<Node>,
    /// Children before parents; a subtree is the contiguous range
    /// `first[s]..=position[s]` of it.
    postorder: Vec<usize>,
    first: Vec<usize>,
    position: Vec<usize>,
    /// Estimated flops of each node's subtree (without delays).
    work: Vec<f64>,
    /// The roots in postorder, and their subtrees' flops summed.
    roots: Vec<usize>,
    total_work: f64,
    /// The pairs of the ordering (from the values it was analysed with).
    pairs: Vec<[usize; 2]>,
}

/// One front's share of the factor.
#[derive(Default)]
struct NodeFactor {
    /// The front's rows (permuted indices) in pivot order: the first `npiv`
    /// were eliminated here.
    rows: Vec<usize>,
    npiv: usize,
    /// m × npiv, column-major: L below the diagonal (unit lower triangular in
    /// the pivot block; D's entries are in `blocks`).
    l: Vec<f64>,
    blocks: Vec<Block>,
    /// Fully summed columns passed on to the parent.
    delayed: usize,
}

/// What a front could not eliminate, for its parent.
#[derive(Default)]
struct Contribution {
    rows: Vec<usize>,
    /// The lower triangle, packed by columns: column j holds rows j.. .
    vals: Vec<f64>,
}

#[derive(Default)]
struct NodeState {
    factor: NodeFactor,
    contrib: Contribution,
}

/// What a thread needs to factor one front.
struct Scratch {
    front: Vec<f64>,
    /// Global (permuted) index → row of the current front.
    loc: Vec<usize>,
    order: Vec<usize>,
    /// A child's rows in the current front.
    map: Vec<usize>,
    ws: front::Workspace,
}

impl Scratch {
    fn new(n: usize) -> Scratch {
        Scratch {
            front: Vec::new(),
            loc: vec![UNSET; n],
            order: Vec::new(),
            map: Vec::new(),
            ws: front::Workspace::default(),
        }
    }
}

pub(crate) struct Multifrontal {
    n: usize,
    pattern: SymbolicSparseColMat<usize>,
    /// Analysed at the first factorization, whose values choose the pairs of
    /// the ordering ([`ordering::paired_amd`]) unless given; kept for every
    /// later one.
    tree: Option<Arc<Tree>>,
    states: Vec<Mutex<NodeState>>,
    /// One per thread of the pool.
    scratch: Vec<Mutex<Scratch>>,
    work: Vec<f64>,
    gather: Vec<f64>,
    /// Fully summed columns passed to a parent, over the last factorization.
    pub delayed: usize,
    /// Seconds of the symbolic analysis, when this factorization ran it.
    pub analysis_seconds: Option<f64>,
    /// A kept analysis to be checked against the next matrix's pairs.
    pub check_pairs: bool,
    /// Analyses of this pattern under other pairs, most recent first, each
    /// with its fronts' buffers: the solves of a closed loop alternate
    /// among a few pairings, and each comes back to its own analysis.
    others: Vec<(Arc<Tree>, Vec<Mutex<NodeState>>)>,
    /// The last checked matrix's weak columns, found once for it and
    /// checked against the analysis in use and each one kept aside.
    weak: ordering::WeakColumns,
}

/// How many analyses with other pairs a factorization keeps beside its own
/// (each holds its factor's buffers: a few times the factor's memory).
const KEPT_PAIRINGS: usize = 3;

/// A poisoned lock means a panic elsewhere in the factorization: the data are
/// plain numbers, rewritten by the next factorization, so go on with them.
fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

impl Tree {
    /// The order, faer's supernodal symbolic factorization under it, and the
    /// assembly tree with each node's matrix entries.
    fn analyze(
        pattern: SymbolicSparseColMatRef<'_, usize>,
        values: &[f64],
        threshold: f64,
    ) -> Result<Tree, String> {
        let n = pattern.nrows();
        let (fwd, inv, pairs) = ordering::paired_amd(pattern, values, threshold)?;
        let params = CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
            ..Default::default()
        };
        let perm = PermRef::new_checked(&fwd, &inv, n);
        let symbolic = factorize_symbolic_cholesky(
            pattern,
            Side::Upper,
            SymmetricOrdering::Custom(perm),
            params,
        )
        .map_err(|e| format!("symbolic factorization failed: {e:?}"))?;
        let (mut nodes, col_node) = supernodes(symbolic.raw(), n);
        for k in 0..nodes.len() {
            if let Some(&first) = nodes[k].pattern.first() {
                let parent = col_node[first];
                nodes[parent].children.push(k);
                nodes[k].is_root = false;
            }
        }
        let (cp, ri) = (pattern.col_ptr(), pattern.row_idx());
        for c in 0..n {
            for p in cp[c]..cp[c + 1] {
                let (a, b) = (inv[ri[p]], inv[c]);
                let (i, j) = (a.max(b), a.min(b));
                nodes[col_node[j]].entries.push((p, i, j));
            }
        }
        let postorder = postorder(&nodes);
        let mut position = vec![0; nodes.len()];
        for (k, &s) in postorder.iter().enumerate() {
            position[s] = k;
        }
        let mut first = position.clone();
        let mut work = vec![0.0f64; nodes.len()];
        for &s in &postorder {
            let node = &nodes[s];
            let cols = node.end - node.begin;
            work[s] += (0..cols)
                .map(|t| ((cols - t - 1 + node.pattern.len()) as f64).powi(2))
                .sum::<f64>();
            for &c in &node.children {
                first[s] = first[s].min(first[c]);
                work[s] += work[c];
            }
        }
        let roots: Vec<usize> = postorder
            .iter()
            .copied()
            .filter(|&s| nodes[s].is_root)
            .collect();
        let total_work = roots.iter().map(|&r| work[r]).sum();
        Ok(Tree {
            fwd,
            nodes,
            postorder,
            first,
            position,
            work,
            roots,
            total_work,
            pairs,
        })
    }
}

/// The nodes of faer's symbolic factorization and the node of each column.
/// faer goes simplicial where the factor has no flops to speak of (a diagonal
/// matrix, say), whatever the threshold: then every column is a node of its own.
fn supernodes(raw: &SymbolicCholeskyRaw<usize>, n: usize) -> (Vec<Node>, Vec<usize>) {
    let mut col_node = vec![0usize; n];
    let mut nodes = Vec::new();
    let mut push = |begin: usize, end: usize, pattern: &[usize]| {
        col_node[begin..end]
            .iter_mut()
            .for_each(|c| *c = nodes.len());
        nodes.push(Node {
            begin,
            end,
            pattern: pattern.to_vec(),
            children: Vec::new(),
            is_root: true,
            entries: Vec::new(),
        });
    };
    match raw {
        SymbolicCholeskyRaw::Supernodal(s) => {
            for k in 0..s.n_supernodes() {
                push(
                    s.supernode_begin()[k],
                    s.supernode_end()[k],
                    s.supernode(k).pattern(),
                );
            }
        }
        SymbolicCholeskyRaw::Simplicial(s) => {
            let (cp, ri) = (s.col_ptr(), s.row_idx());
            for j in 0..n {
                let rows = &ri[cp[j]..cp[j + 1]];
                let below: &[usize] = match rows.first() {
                    Some(&d) if d == j => &rows[1..],
                    _ => rows,
                };
                push(j, j + 1, below);
            }
        }
    }
    (nodes, col_node)
}

impl Multifrontal {
    /// Keep the upper triangle `pattern` (compressed columns, sorted rows,
    /// every diagonal entry present) for the analysis at the first
    /// factorization.
    pub fn new(pattern: SymbolicSparseColMatRef<'_, usize>) -> Result<Multifrontal, String> {
        let n = pattern.nrows();
        Ok(Multifrontal {
            n,
            pattern: pattern.to_owned().map_err(|e| format!("{e:?}"))?,
            tree: None,
            states: Vec::new(),
            scratch: Vec::new(),
            work: vec![0.0; n],
            gather: Vec::new(),
            delayed: 0,
            analysis_seconds: None,
            check_pairs: false,
            others: Vec::new(),
            weak: ordering::WeakColumns::default(),
        })
    }

    /// The symbolic analysis of an earlier factorization of this pattern:
    /// its ordering, pairs included, serves every matrix of the pattern
    /// (MA57's and MUMPS's analysis phase is once per pattern too; values
    /// that would pair differently cost delayed pivots, not accuracy).
    pub fn with_tree(
        pattern: SymbolicSparseColMatRef<'_, usize>,
        tree: Arc<Tree>,
    ) -> Result<Multifrontal, String> {
        let mut f = Multifrontal::new(pattern)?;
        if tree.fwd.len() != f.n {
            return Err("internal error: a symbolic analysis of another pattern".into());
        }
        f.adopt(tree);
        f.check_pairs = true;
        Ok(f)
    }

    /// The symbolic analysis in use (None before the first factorization).
    pub fn tree(&self) -> Option<Arc<Tree>> {
        self.tree.clone()
    }

    /// Set the analysis in use aside and take the kept one `other`, if
    /// given (else none: the next factorization analyses).
    fn switch_to(&mut self, other: Option<usize>) {
        let taken = other.map(|k| self.others.remove(k));
        if let Some(tree) = self.tree.take() {
            let states = std::mem::take(&mut self.states);
            self.others.insert(0, (tree, states));
        }
        if let Some((tree, states)) = taken {
            self.tree = Some(tree);
            self.states = states;
        }
        self.others.truncate(KEPT_PAIRINGS);
    }

    fn adopt(&mut self, tree: Arc<Tree>) {
        self.states = (0..tree.nodes.len())
            .map(|_| Mutex::new(NodeState::default()))
            .collect();
        let threads = rayon::current_num_threads().max(1);
        self.scratch = (0..threads)
            .map(|_| Mutex::new(Scratch::new(self.n)))
            .collect();
        self.tree = Some(tree);
    }

    /// Factor the matrix with these values (in the pattern's order) and return
    /// its inertia.
    /// `threshold` is the pivot threshold u (at most [`front::MAX_THRESHOLD`]).
    pub fn factor(&mut self, values: &[f64], threshold: f64) -> Result<Inertia, String> {
        let pairing = threshold.max(PAIRING_THRESHOLD);
        if std::mem::take(&mut self.check_pairs) {
            // A kept analysis whose pairs do not serve these values (a cold
            // start's for a warm one's) is set aside for one that does, or
            // analysed again: such pairs cost the warm solves iterations.
            let weak = &mut self.weak;
            weak.update(self.pattern.as_ref(), values, pairing);
            if !self
                .tree
                .as_deref()
                .is_some_and(|t| weak.served_by(&t.pairs))
            {
                let other = self
                    .others
                    .iter()
                    .position(|(t, _)| weak.served_by(&t.pairs));
                self.switch_to(other);
            }
        }
        if self.tree.is_none() {
            let clock = std::time::Instant::now();
            let tree = Tree::analyze(self.pattern.as_ref(), values, pairing)?;
            self.adopt(Arc::new(tree));
            self.analysis_seconds = Some(clock.elapsed().as_secs_f64());
        }
        let Some(tree) = &self.tree else {
            return Err("internal error: no symbolic analysis".into());
        };
        let job = Factorization {
            tree,
            values,
            threshold,
            states: &self.states,
            scratch: &self.scratch,
        };
        if self.scratch.len() > 1 && tree.total_work > 2.0 * PARALLEL_GRAIN {
            tree.roots.par_iter().try_for_each(|&r| job.subtree(r))?;
        } else {
            tree.roots.iter().try_for_each(|&r| job.subtree(r))?;
        }
        let mut inertia = Inertia::default();
        self.delayed = 0;
        for state in &mut self.states {
            let state = state.get_mut().unwrap_or_else(|e| e.into_inner());
            let (pos, neg, zero) = front::inertia(&state.factor.blocks);
            inertia.positive += pos;
            inertia.negative += neg;
            inertia.zero += zero;
            self.delayed += state.factor.delayed;
        }
        Ok(inertia)
    }

    /// Solve A x = b in place with the last factor (original order).
    pub fn solve(&mut self, b: &mut [f64]) {
        let Some(tree) = &self.tree else {
            b.iter_mut().for_each(|v| *v = 0.0);
            return;
        };
        let y = &mut self.work;
        for i in 0..self.n {
            y[i] = b[tree.fwd[i]];
        }
        let t = &mut self.gather;
        // L y = b and D, front by front, children first.
        for &s in &tree.postorder {
            let state = self.states[s].get_mut().unwrap_or_else(|e| e.into_inner());
            let f = &state.factor;
            t.clear();
            t.extend(f.rows.iter().map(|&g| y[g]));
            forward(f, t);
            let mut c = 0;
            for blk in &f.blocks {
                let width = block_width(blk);
                front::solve_diagonal(std::slice::from_ref(blk), &mut t[c..c + width]);
                c += width;
            }
            for (&g, &v) in f.rows.iter().zip(t.iter()) {
                y[g] = v;
            }
        }
        // Lᵀ x = y, parents first.
        for &s in tree.postorder.iter().rev() {
            let state = self.states[s].get_mut().unwrap_or_else(|e| e.into_inner());
            let f = &state.factor;
            t.clear();
            t.extend(f.rows.iter().map(|&g| y[g]));
            backward(f, t);
            for (&g, &v) in f.rows[..f.npiv].iter().zip(t.iter()) {
                y[g] = v;
            }
        }
        for i in 0..self.n {
            b[tree.fwd[i]] = y[i];
        }
    }
}

/// One numeric factorization over the tree, shared by the threads.
struct Factorization<'a> {
    tree: &'a Tree,
    values: &'a [f64],
    threshold: f64,
    states: &'a [Mutex<NodeState>],
    scratch: &'a [Mutex<Scratch>],
}

impl Factorization<'_> {
    /// Factor the subtree of `s`: its children's subtrees in parallel where
    /// they are large, in postorder on this thread where not.
    fn subtree(&self, s: usize) -> Result<(), String> {
        let tree = self.tree;
        if tree.work[s] < PARALLEL_GRAIN || self.scratch.len() == 1 {
            for &t in &tree.postorder[tree.first[s]..=tree.position[s]] {
                self.node(t)?;
            }
            return Ok(());
        }
        tree.nodes[s]
            .children
            .par_iter()
            .try_for_each(|&c| self.subtree(c))?;
        self.node(s)
    }

    fn node(&self, s: usize) -> Result<(), String> {
        let index = rayon::current_thread_index().unwrap_or(0) % self.scratch.len();
        let mut scratch = lock(&self.scratch[index]);
        let mut state = lock(&self.states[s]);
        factor_node(
            &self.tree.nodes[s],
            &mut state,
            self.states,
            self.values,
            self.threshold,
            &mut scratch,
        )
    }
}

/// Assemble, partially factor and store one front; leave its Schur
/// complement for the parent.
fn factor_node(
    node: &Node,
    state: &mut NodeState,
    states: &[Mutex<NodeState>],
    values: &[f64],
    threshold: f64,
    sc: &mut Scratch,
) -> Result<(), String> {
    let NodeState { factor, contrib } = state;
    let k = front_rows(node, states, &mut factor.rows, &mut sc.loc);
    let rows = &factor.rows;
    let m = rows.len();
    if sc.front.len() < m * m {
        sc.front.resize(m * m, 0.0);
    }
    let f = &mut sc.front[..m * m];
    assemble(node, states, values, f, m, &sc.loc, &mut sc.map);
    sc.order.clear();
    sc.order.extend(0..m);
    factor.blocks.clear();
    let p = front::factor(
        f,
        m,
        k,
        node.is_root,
        threshold,
        &mut sc.order,
        &mut factor.blocks,
        &mut sc.ws,
    );
    for &g in rows {
        sc.loc[g] = UNSET;
    }
    if p < m && node.is_root {
        return Err(format!(
            "internal error: a root front of {m} rows eliminated only {p}"
        ));
    }
    factor.delayed = k - p;
    // The rows in pivot order (`map` is free again: a buffer for it).
    // Copied back rather than swapped: each buffer keeps its own capacity,
    // so that a factorization of the same pattern allocates nothing.
    sc.map.clear();
    sc.map.extend(sc.order.iter().map(|&t| factor.rows[t]));
    factor.rows.clear();
    factor.rows.extend_from_slice(&sc.map);
    factor.npiv = p;
    store_factor(factor, f, m, p);
    contrib.rows.clear();
    contrib.rows.extend_from_slice(&factor.rows[p..]);
    contrib.vals.clear();
    for jj in p..m {
        contrib
            .vals
            .extend_from_slice(&f[jj + jj * m..(jj + 1) * m]);
    }
    Ok(())
}

/// The front's rows into `rows`, their positions into `loc`; returns how many
/// are fully summed. The delayed columns of the children come first (they are
/// numbered before this node's columns), then the node's own columns, then its
/// pattern.
fn front_rows(
    node: &Node,
    states: &[Mutex<NodeState>],
    rows: &mut Vec<usize>,
    loc: &mut [usize],
) -> usize {
    rows.clear();
    for &c in &node.children {
        let child = lock(&states[c]);
        rows.extend(child.contrib.rows.iter().filter(|&&g| g < node.begin));
    }
    rows.extend(node.begin..node.end);
    let k = rows.len();
    rows.extend_from_slice(&node.pattern);
    for (t, &g) in rows.iter().enumerate() {
        loc[g] = t;
    }
    // A child's row outside this front's structure cannot occur in an exact
    // elimination tree; should it, it is carried on as a row of this front.
    for &c in &node.children {
        let child = lock(&states[c]);
        for &g in &child.contrib.rows {
            if loc[g] == UNSET {
                loc[g] = rows.len();
                rows.push(g);
            }
        }
    }
    k
}

/// The front's lower triangle: zero, plus the matrix entries of the node's
/// columns, plus the children's Schur complements (extend-add), which are
/// then released.
fn assemble(
    node: &Node,
    states: &[Mutex<NodeState>],
    values: &[f64],
    f: &mut [f64],
    m: usize,
    loc: &[usize],
    map: &mut Vec<usize>,
) {
    for c in 0..m {
        f[c * m + c..(c + 1) * m].fill(0.0);
    }
    for &(p, i, j) in &node.entries {
        let (li, lj) = (loc[i], loc[j]);
        let (r, c) = (li.max(lj), li.min(lj));
        f[r + c * m] += values[p];
    }
    for &c in &node.children {
        let mut child = lock(&states[c]);
        let contrib = &mut child.contrib;
        let mc = contrib.rows.len();
        map.clear();
        map.extend(contrib.rows.iter().map(|&g| loc[g]));
        let mut start = 0;
        for jj in 0..mc {
            let lj = map[jj];
            let col = &contrib.vals[start..start + (mc - jj)];
            start += mc - jj;
            for (&li, &v) in map[jj..].iter().zip(col) {
                let (r, cc) = (li.max(lj), li.min(lj));
                f[r + cc * m] += v;
            }
        }
        contrib.rows.clear();
    }
}

/// Columns 0..p of the factored front as the node's share of L. Inside a 2×2
/// block the subdiagonal entry is D's (kept in `blocks`): zeroed, the pivot
/// block of L is unit lower triangular for the solve.
fn store_factor(factor: &mut NodeFactor, f: &[f64], m: usize, p: usize) {
    factor.l.clear();
    factor.l.extend_from_slice(&f[..m * p]);
    let mut c = 0;
    for blk in &factor.blocks {
        if let Block::Two(..) = blk {
            factor.l[c + 1 + c * m] = 0.0;
        }
        c += block_width(blk);
    }
}

/// Fronts with at least this many factor entries are solved with faer's
/// dense kernels (vectorized for the machine at run time); smaller ones with
/// loops, where a kernel call costs more than it saves.
const DENSE_SOLVE: usize = 512;

/// t = L⁻¹ t on one front's rows (L unit lower triangular in its pivot block).
fn forward(f: &NodeFactor, t: &mut [f64]) {
    let (m, p) = (f.rows.len(), f.npiv);
    if p == 0 {
        return;
    }
    let (head, tail) = t.split_at_mut(p);
    if m * p >= DENSE_SOLVE {
        let l = MatRef::from_column_major_slice(&f.l, m, p);
        let (l11, l21) = l.split_at_row(p);
        solve_unit_lower_triangular_in_place(
            l11,
            MatMut::from_column_major_slice_mut(head, p, 1),
            Par::Seq,
        );
        matmul(
            MatMut::from_column_major_slice_mut(tail, m - p, 1),
            Accum::Add,
            l21,
            MatRef::from_column_major_slice(head, p, 1),
            -1.0,
            Par::Seq,
        );
        return;
    }
    for col in 0..p {
        let tc = head[col];
        if tc == 0.0 {
            continue;
        }
        let l = &f.l[col * m..(col + 1) * m];
        for (ti, li) in head[col + 1..].iter_mut().zip(&l[col + 1..p]) {
            *ti -= li * tc;
        }
        for (ti, li) in tail.iter_mut().zip(&l[p..]) {
            *ti -= li * tc;
        }
    }
}

/// t[..p] = L⁻ᵀ t on one front's rows.
fn backward(f: &NodeFactor, t: &mut [f64]) {
    let (m, p) = (f.rows.len(), f.npiv);
    if p == 0 {
        return;
    }
    let (head, tail) = t.split_at_mut(p);
    if m * p >= DENSE_SOLVE {
        let l = MatRef::from_column_major_slice(&f.l, m, p);
        let (l11, l21) = l.split_at_row(p);
        matmul(
            MatMut::from_column_major_slice_mut(head, p, 1),
            Accum::Add,
            l21.transpose(),
            MatRef::from_column_major_slice(tail, m - p, 1),
            -1.0,
            Par::Seq,
        );
        solve_unit_upper_triangular_in_place(
            l11.transpose(),
            MatMut::from_column_major_slice_mut(head, p, 1),
            Par::Seq,
        );
        return;
    }
    for col in (0..p).rev() {
        let l = &f.l[col * m..(col + 1) * m];
        let acc = dot(&l[p..], tail) + dot(&l[col + 1..p], &head[col + 1..]);
        head[col] -= acc;
    }
}

/// Σ a_i b_i in four lanes (a plain fold does not vectorize: the additions
/// would be reordered).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0f64; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for k in 0..4 {
            acc[k] += x[k] * y[k];
        }
    }
    let mut s = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for (x, y) in ra.iter().zip(rb) {
        s += x * y;
    }
    s
}

fn block_width(b: &Block) -> usize {
    match b {
        Block::One(_) => 1,
        Block::Two(..) => 2,
    }
}

/// Children before parents, by depth-first search from the roots.
fn postorder(nodes: &[Node]) -> Vec<usize> {
    let mut out = Vec::with_capacity(nodes.len());
    let mut stack: Vec<(usize, usize)> = Vec::new();
    for root in (0..nodes.len()).filter(|&k| nodes[k].is_root) {
        stack.push((root, 0));
        while let Some((k, next)) = stack.pop() {
            if next < nodes[k].children.len() {
                stack.push((k, next + 1));
                stack.push((nodes[k].children[next], 0));
            } else {
                out.push(k);
            }
        }
    }
    out
}
