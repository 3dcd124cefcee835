//! The expression DAG: hash-consed nodes, simplification on construction, and
//! symbolic differentiation.
//!
//! Invariants:
//! - A node's children have smaller ids than the node: ids are a topological
//!   order, so every pass over a graph is a loop, never a recursion (graphs can be
//!   deep; stacks are not).
//! - Structurally equal nodes are one node (common subexpressions are shared by
//!   construction); commutative operands are ordered.
//! - Every simplification is an identity on finite values (`x*1 = x`, `x + 0 = x`,
//!   `x - x = 0`, folding of constants). `x*0 = 0` is applied too, as in every
//!   AD tool: it drops the NaN of `inf*0`, which only arises at singular points.
//! - `sqrt(u^2)` becomes `abs(u)`, whose derivative is `sign(u)` (0 at 0): the
//!   thesis's weir `((a + sqrt(a^2))/2)^1.5` thus has a finite first derivative at
//!   `a = 0` instead of 0/0.

// Guards like `if x == 0.0` read better than float patterns in the simplifier.
#![allow(clippy::redundant_guards)]

pub mod kernel;
pub mod print;
pub mod tape;

use crate::model::Func;
use std::collections::HashMap;
use std::rc::Rc;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(pub u32);

impl NodeId {
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant, by its bits (so that nodes hash).
    Const(u64),
    /// An input slot (variables, derivatives, parameters, setpoints).
    Input(u32),
    /// The multiplier of output `i` (in Hessian programs).
    Lambda(u32),
    Neg(NodeId),
    Add(NodeId, NodeId),
    Sub(NodeId, NodeId),
    Mul(NodeId, NodeId),
    Div(NodeId, NodeId),
    Pow(NodeId, NodeId),
    Call(Func, NodeId),
    Abs(NodeId),
    /// -1, 0 or 1.
    Sign(NodeId),
}

impl Node {
    /// Children, in order.
    pub fn args(&self) -> (Option<NodeId>, Option<NodeId>) {
        match *self {
            Node::Const(_) | Node::Input(_) | Node::Lambda(_) => (None, None),
            Node::Neg(a) | Node::Call(_, a) | Node::Abs(a) | Node::Sign(a) => (Some(a), None),
            Node::Add(a, b)
            | Node::Sub(a, b)
            | Node::Mul(a, b)
            | Node::Div(a, b)
            | Node::Pow(a, b) => (Some(a), Some(b)),
        }
    }
}

/// Integer exponents up to this size are computed by multiplication (exactly the
/// same sequence in the interpreter and the JIT).
pub(crate) const MAX_POWI: i64 = 64;

/// `x^n` for an integer `n` by binary exponentiation.
pub fn powi(x: f64, n: i64) -> f64 {
    let mut e = n.unsigned_abs();
    let mut base = x;
    let mut acc = 1.0;
    while e > 0 {
        if e & 1 == 1 {
            acc *= base;
        }
        e >>= 1;
        if e > 0 {
            base *= base;
        }
    }
    if n < 0 {
        1.0 / acc
    } else {
        acc
    }
}

/// `x^(n + 1/2)` with square roots and multiplications: `powi(x, n)*sqrt(x)`
/// for n >= 0, `1/(powi(x, -n - 1)*sqrt(x))` below (so `0^-0.5` is `inf`).
pub(crate) fn pow_half(x: f64, n: i64) -> f64 {
    if n >= 0 {
        powi(x, n) * x.sqrt()
    } else {
        1.0 / (powi(x, -n - 1) * x.sqrt())
    }
}

/// The exponent as a small integer, if it is one.
pub(crate) fn small_int(c: f64) -> Option<i64> {
    (c.fract() == 0.0 && c.abs() <= MAX_POWI as f64).then_some(c as i64)
}

pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

#[derive(Debug, Default, Clone)]
pub struct Graph {
    nodes: Vec<Node>,
    map: HashMap<Node, NodeId>,
}

impl Graph {
    pub fn new() -> Graph {
        Graph::default()
    }

    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    pub(crate) fn node(&self, id: NodeId) -> Node {
        self.nodes[id.index()]
    }

    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    fn intern(&mut self, n: Node) -> NodeId {
        if let Some(&id) = self.map.get(&n) {
            return id;
        }
        let id = NodeId(self.nodes.len() as u32);
        self.nodes.push(n);
        self.map.insert(n, id);
        id
    }

    pub fn constant(&mut self, v: f64) -> NodeId {
        // One zero and one NaN.
        let v = if v == 0.0 { 0.0 } else { v };
        let bits = if v.is_nan() {
            f64::NAN.to_bits()
        } else {
            v.to_bits()
        };
        self.intern(Node::Const(bits))
    }

    pub(crate) fn const_value(&self, id: NodeId) -> Option<f64> {
        match self.node(id) {
            Node::Const(b) => Some(f64::from_bits(b)),
            _ => None,
        }
    }

    fn is_const(&self, id: NodeId, v: f64) -> bool {
        self.const_value(id) == Some(v)
    }

    pub fn input(&mut self, slot: u32) -> NodeId {
        self.intern(Node::Input(slot))
    }

    pub fn lambda(&mut self, i: u32) -> NodeId {
        self.intern(Node::Lambda(i))
    }

    pub(crate) fn neg(&mut self, a: NodeId) -> NodeId {
        if let Some(c) = self.const_value(a) {
            return self.constant(-c);
        }
        match self.node(a) {
            Node::Neg(x) => x,
            Node::Sub(x, y) => self.sub(y, x),
            _ => self.intern(Node::Neg(a)),
        }
    }

    pub(crate) fn add(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.const_value(a), self.const_value(b)) {
            (Some(x), Some(y)) => return self.constant(x + y),
            (Some(x), None) if x == 0.0 => return b,
            (None, Some(y)) if y == 0.0 => return a,
            _ => {}
        }
        if let Node::Neg(y) = self.node(b) {
            return self.sub(a, y);
        }
        if let Node::Neg(x) = self.node(a) {
            return self.sub(b, x);
        }
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        self.intern(Node::Add(a, b))
    }

    pub fn sub(&mut self, a: NodeId, b: NodeId) -> NodeId {
        if a == b {
            return self.constant(0.0);
        }
        match (self.const_value(a), self.const_value(b)) {
            (Some(x), Some(y)) => return self.constant(x - y),
            (Some(x), None) if x == 0.0 => return self.neg(b),
            (None, Some(y)) if y == 0.0 => return a,
            _ => {}
        }
        if let Node::Neg(y) = self.node(b) {
            return self.add(a, y);
        }
        self.intern(Node::Sub(a, b))
    }

    pub(crate) fn mul(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.const_value(a), self.const_value(b)) {
            (Some(x), Some(y)) => return self.constant(x * y),
            (Some(x), _) | (_, Some(x)) if x == 0.0 => return self.constant(0.0),
            (Some(x), None) if x == 1.0 => return b,
            (None, Some(y)) if y == 1.0 => return a,
            (Some(x), None) if x == -1.0 => return self.neg(b),
            (None, Some(y)) if y == -1.0 => return self.neg(a),
            _ => {}
        }
        if let (Node::Neg(x), Node::Neg(y)) = (self.node(a), self.node(b)) {
            return self.mul(x, y);
        }
        if let Node::Neg(x) = self.node(a) {
            let p = self.mul(x, b);
            return self.neg(p);
        }
        if let Node::Neg(y) = self.node(b) {
            let p = self.mul(a, y);
            return self.neg(p);
        }
        // Constants first, then by id.
        let (a, b) = match (self.const_value(a), self.const_value(b)) {
            (None, Some(_)) => (b, a),
            (Some(_), None) => (a, b),
            _ if a <= b => (a, b),
            _ => (b, a),
        };
        // c1*(c2*x) = (c1*c2)*x
        if let (Some(c1), Node::Mul(x, y)) = (self.const_value(a), self.node(b)) {
            if let Some(c2) = self.const_value(x) {
                let c = self.constant(c1 * c2);
                return self.mul(c, y);
            }
        }
        self.intern(Node::Mul(a, b))
    }

    pub(crate) fn div(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.const_value(a), self.const_value(b)) {
            (Some(x), Some(y)) => return self.constant(x / y),
            (Some(x), None) if x == 0.0 => return self.constant(0.0),
            (None, Some(y)) if y == 1.0 => return a,
            (None, Some(y)) if y == -1.0 => return self.neg(a),
            _ => {}
        }
        self.intern(Node::Div(a, b))
    }

    pub fn pow(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.const_value(a), self.const_value(b)) {
            (Some(x), Some(y)) => return self.constant(eval_pow(x, y, true)),
            (_, Some(y)) if y == 0.0 => return self.constant(1.0),
            (_, Some(y)) if y == 1.0 => return a,
            _ => {}
        }
        self.intern(Node::Pow(a, b))
    }

    pub fn call(&mut self, f: Func, a: NodeId) -> NodeId {
        if let Some(x) = self.const_value(a) {
            return self.constant(f.eval(x));
        }
        if f == Func::Sqrt {
            match self.node(a) {
                Node::Pow(x, e) if self.is_const(e, 2.0) => return self.abs(x),
                Node::Mul(x, y) if x == y => return self.abs(x),
                _ => {}
            }
        }
        self.intern(Node::Call(f, a))
    }

    pub fn abs(&mut self, a: NodeId) -> NodeId {
        if let Some(x) = self.const_value(a) {
            return self.constant(x.abs());
        }
        self.intern(Node::Abs(a))
    }

    pub fn sign(&mut self, a: NodeId) -> NodeId {
        if let Some(x) = self.const_value(a) {
            return self.constant(sign(x));
        }
        self.intern(Node::Sign(a))
    }

    /// Balanced sum of terms (shallow trees for long sums).
    pub fn sum(&mut self, mut terms: Vec<NodeId>) -> NodeId {
        if terms.is_empty() {
            return self.constant(0.0);
        }
        while terms.len() > 1 {
            let mut next = Vec::with_capacity(terms.len().div_ceil(2));
            for pair in terms.chunks(2) {
                next.push(match pair {
                    [a, b] => self.add(*a, *b),
                    [a] => *a,
                    _ => unreachable!("chunks of two"),
                });
            }
            terms = next;
        }
        terms[0]
    }

    /// Nodes reachable from `roots`, in increasing id order (a topological order).
    pub(crate) fn reachable(&self, roots: &[NodeId]) -> Vec<NodeId> {
        let mut seen = vec![false; self.nodes.len()];
        let mut stack: Vec<NodeId> = roots.to_vec();
        while let Some(id) = stack.pop() {
            if seen[id.index()] {
                continue;
            }
            seen[id.index()] = true;
            let (a, b) = self.node(id).args();
            stack.extend(a);
            stack.extend(b);
        }
        seen.iter()
            .enumerate()
            .filter(|(_, s)| **s)
            .map(|(i, _)| NodeId(i as u32))
            .collect()
    }
}

/// `x^y` as nodes evaluate it: small integer exponents by multiplication.
pub(crate) fn eval_pow(x: f64, y: f64, _folding: bool) -> f64 {
    match (small_int(y), small_int(y - 0.5)) {
        (Some(n), _) => powi(x, n),
        (None, Some(n)) => pow_half(x, n),
        _ => x.powf(y),
    }
}

/// Which input slots each node depends on: sorted, shared between nodes.
#[derive(Default)]
pub(crate) struct Deps {
    sets: Vec<Rc<[u32]>>,
    /// Only these slots count (the differentiation variables).
    tracked: Vec<bool>,
    empty: Rc<[u32]>,
}

impl Deps {
    pub fn new(tracked_slots: &[u32], n_slots: usize) -> Deps {
        let mut tracked = vec![false; n_slots];
        for &s in tracked_slots {
            if let Some(t) = tracked.get_mut(s as usize) {
                *t = true;
            }
        }
        Deps {
            sets: Vec::new(),
            tracked,
            empty: Rc::from(Vec::new()),
        }
    }

    /// Bring the sets up to date with the graph (new nodes only).
    pub(crate) fn update(&mut self, g: &Graph) {
        for id in self.sets.len()..g.len() {
            let node = g.node(NodeId(id as u32));
            let set: Rc<[u32]> = match node {
                Node::Input(s) if self.tracked.get(s as usize).copied().unwrap_or(false) => {
                    Rc::from(vec![s])
                }
                _ => match node.args() {
                    (None, _) => self.empty.clone(),
                    (Some(a), None) => self.sets[a.index()].clone(),
                    (Some(a), Some(b)) => merge(&self.sets[a.index()], &self.sets[b.index()]),
                },
            };
            self.sets.push(set);
        }
    }

    pub fn of(&self, id: NodeId) -> &[u32] {
        &self.sets[id.index()]
    }

    pub fn depends(&self, id: NodeId, slot: u32) -> bool {
        self.sets[id.index()].binary_search(&slot).is_ok()
    }
}

fn merge(a: &Rc<[u32]>, b: &Rc<[u32]>) -> Rc<[u32]> {
    if a.is_empty() || Rc::ptr_eq(a, b) {
        return b.clone();
    }
    if b.is_empty() {
        return a.clone();
    }
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        match a[i].cmp(&b[j]) {
            std::cmp::Ordering::Less => {
                out.push(a[i]);
                i += 1;
            }
            std::cmp::Ordering::Greater => {
                out.push(b[j]);
                j += 1;
            }
            std::cmp::Ordering::Equal => {
                out.push(a[i]);
                i += 1;
                j += 1;
            }
        }
    }
    out.extend_from_slice(&a[i..]);
    out.extend_from_slice(&b[j..]);
    if out.len() == a.len() {
        return a.clone();
    }
    if out.len() == b.len() {
        return b.clone();
    }
    Rc::from(out)
}

/// Symbolic derivatives, memoized per (node, slot).
pub(crate) struct Differentiator {
    pub deps: Deps,
    memo: HashMap<(NodeId, u32), NodeId>,
}

impl Differentiator {
    pub fn new(deps: Deps) -> Differentiator {
        Differentiator {
            deps,
            memo: HashMap::new(),
        }
    }

    /// d f / d input(slot). Iterative over the nodes of `f` that depend on `slot`.
    pub fn diff(&mut self, g: &mut Graph, f: NodeId, slot: u32) -> NodeId {
        self.deps.update(g);
        if !self.deps.depends(f, slot) {
            return g.constant(0.0);
        }
        if let Some(&d) = self.memo.get(&(f, slot)) {
            return d;
        }
        // Nodes of f that depend on slot and have no derivative yet, in id order.
        let mut todo = Vec::new();
        let mut stack = vec![f];
        let mut seen = std::collections::HashSet::new();
        while let Some(id) = stack.pop() {
            if !seen.insert(id)
                || self.memo.contains_key(&(id, slot))
                || !self.deps.depends(id, slot)
            {
                continue;
            }
            todo.push(id);
            let (a, b) = g.node(id).args();
            stack.extend(a);
            stack.extend(b);
        }
        todo.sort_unstable();
        for id in todo {
            let d = self.diff_node(g, id, slot);
            self.memo.insert((id, slot), d);
            self.deps.update(g);
        }
        self.memo[&(f, slot)]
    }

    fn d(&mut self, g: &mut Graph, id: NodeId, slot: u32) -> NodeId {
        if !self.deps.depends(id, slot) {
            return g.constant(0.0);
        }
        // Children have smaller ids and were done first.
        self.memo[&(id, slot)]
    }

    fn diff_node(&mut self, g: &mut Graph, id: NodeId, slot: u32) -> NodeId {
        let node = g.node(id);
        match node {
            Node::Const(_) | Node::Lambda(_) => g.constant(0.0),
            Node::Input(s) => g.constant(if s == slot { 1.0 } else { 0.0 }),
            Node::Neg(a) => {
                let da = self.d(g, a, slot);
                g.neg(da)
            }
            Node::Add(a, b) => {
                let (da, db) = (self.d(g, a, slot), self.d(g, b, slot));
                g.add(da, db)
            }
            Node::Sub(a, b) => {
                let (da, db) = (self.d(g, a, slot), self.d(g, b, slot));
                g.sub(da, db)
            }
            Node::Mul(a, b) => {
                let (da, db) = (self.d(g, a, slot), self.d(g, b, slot));
                let t1 = g.mul(da, b);
                let t2 = g.mul(a, db);
                g.add(t1, t2)
            }
            Node::Div(a, b) => {
                // (a/b)' = a'/b - (a/b) b'/b
                let (da, db) = (self.d(g, a, slot), self.d(g, b, slot));
                let t1 = g.div(da, b);
                let q = g.mul(id, db);
                let t2 = g.div(q, b);
                g.sub(t1, t2)
            }
            Node::Pow(a, b) => {
                let (da, db) = (self.d(g, a, slot), self.d(g, b, slot));
                let mut terms = Vec::new();
                if g.const_value(da) != Some(0.0) {
                    // b a^(b-1) a'
                    let one = g.constant(1.0);
                    let bm1 = g.sub(b, one);
                    let p = g.pow(a, bm1);
                    let t = g.mul(b, p);
                    terms.push(g.mul(t, da));
                }
                if g.const_value(db) != Some(0.0) {
                    // a^b ln(a) b'
                    let ln = g.call(Func::Log, a);
                    let t = g.mul(id, ln);
                    terms.push(g.mul(t, db));
                }
                g.sum(terms)
            }
            Node::Call(f, a) => {
                let da = self.d(g, a, slot);
                let inner = match f {
                    Func::Exp => id,
                    Func::Log => {
                        let one = g.constant(1.0);
                        g.div(one, a)
                    }
                    Func::Log10 => {
                        let c = g.constant(std::f64::consts::LN_10);
                        let den = g.mul(c, a);
                        let one = g.constant(1.0);
                        g.div(one, den)
                    }
                    Func::Sqrt => {
                        let two = g.constant(2.0);
                        let den = g.mul(two, id);
                        let one = g.constant(1.0);
                        g.div(one, den)
                    }
                    Func::Sin => g.call(Func::Cos, a),
                    Func::Cos => {
                        let s = g.call(Func::Sin, a);
                        g.neg(s)
                    }
                    Func::Tan => {
                        let one = g.constant(1.0);
                        let sq = g.mul(id, id);
                        g.add(one, sq)
                    }
                    Func::Tanh => {
                        let one = g.constant(1.0);
                        let sq = g.mul(id, id);
                        g.sub(one, sq)
                    }
                    Func::Sinh => g.call(Func::Cosh, a),
                    Func::Cosh => g.call(Func::Sinh, a),
                    Func::Atan => {
                        let one = g.constant(1.0);
                        let sq = g.mul(a, a);
                        let den = g.add(one, sq);
                        g.div(one, den)
                    }
                    // 1/sqrt(1 - a^2), -1/sqrt(1 - a^2), 1/sqrt(a^2 + 1),
                    // 1/sqrt(a^2 - 1), 1/(1 - a^2)
                    Func::Asin | Func::Acos | Func::Asinh | Func::Acosh | Func::Atanh => {
                        let one = g.constant(1.0);
                        let sq = g.mul(a, a);
                        let base = match f {
                            Func::Asin | Func::Acos | Func::Atanh => g.sub(one, sq),
                            Func::Asinh => g.add(sq, one),
                            _ => g.sub(sq, one),
                        };
                        let den = if f == Func::Atanh {
                            base
                        } else {
                            g.call(Func::Sqrt, base)
                        };
                        let d = g.div(one, den);
                        if f == Func::Acos {
                            g.neg(d)
                        } else {
                            d
                        }
                    }
                };
                g.mul(inner, da)
            }
            Node::Abs(a) => {
                let da = self.d(g, a, slot);
                let s = g.sign(a);
                g.mul(s, da)
            }
            Node::Sign(_) => g.constant(0.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn common_subexpressions_are_shared_and_commutative_forms_equal() {
        let mut g = Graph::new();
        let (x, y) = (g.input(0), g.input(1));
        let a = g.add(x, y);
        let b = g.add(y, x);
        assert_eq!(a, b);
        let m1 = g.mul(a, x);
        let m2 = g.mul(x, b);
        assert_eq!(m1, m2);
    }

    #[test]
    fn identities_simplify() {
        let mut g = Graph::new();
        let x = g.input(0);
        let zero = g.constant(0.0);
        let one = g.constant(1.0);
        assert_eq!(g.add(x, zero), x);
        assert_eq!(g.mul(x, one), x);
        assert_eq!(g.sub(x, x), zero);
        assert_eq!(g.mul(x, zero), zero);
        let nx = g.neg(x);
        assert_eq!(g.neg(nx), x);
        let two = g.constant(2.0);
        let three = g.constant(3.0);
        let six = g.mul(two, three);
        assert_eq!(g.const_value(six), Some(6.0));
    }

    #[test]
    fn sqrt_of_square_is_abs_with_a_finite_derivative_at_zero() {
        let mut g = Graph::new();
        let a = g.input(0);
        let two = g.constant(2.0);
        let a2 = g.pow(a, two);
        let s = g.call(Func::Sqrt, a2);
        assert_eq!(g.node(s), Node::Abs(a));
        // ((a + sqrt(a^2))/2)^1.5
        let sum = g.add(a, s);
        let half = g.div(sum, two);
        let e = g.constant(1.5);
        let w = g.pow(half, e);
        let mut d = Differentiator::new(Deps::new(&[0], 1));
        let dw = d.diff(&mut g, w, 0);
        let prog = tape::Program::new(&g, &[dw]);
        let mut out = [f64::NAN];
        prog.eval(&[0.0], &[], &mut out);
        assert_eq!(out[0], 0.0);
    }

    #[test]
    fn inverse_functions_have_the_derivatives_of_finite_differences() {
        // Points inside each domain: asin, acos, atanh on (-1, 1), acosh > 1.
        let cases = [
            (Func::Asin, [-0.7, 0.1, 0.6]),
            (Func::Acos, [-0.7, 0.1, 0.6]),
            (Func::Atanh, [-0.7, 0.1, 0.6]),
            (Func::Asinh, [-3.0, 0.2, 4.0]),
            (Func::Acosh, [1.2, 2.0, 7.5]),
        ];
        for (f, points) in cases {
            let mut g = Graph::new();
            let x = g.input(0);
            let y = g.call(f, x);
            let mut d = Differentiator::new(Deps::new(&[0], 1));
            let dy = d.diff(&mut g, y, 0);
            let d2y = d.diff(&mut g, dy, 0);
            let prog = tape::Program::new(&g, &[y, dy, d2y]);
            for p in points {
                let mut out = [0.0; 3];
                prog.eval(&[p], &[], &mut out);
                let h = 1e-5;
                let fd1 = (f.eval(p + h) - f.eval(p - h)) / (2.0 * h);
                let fd2 = (f.eval(p + h) - 2.0 * f.eval(p) + f.eval(p - h)) / (h * h);
                assert_eq!(out[0], f.eval(p), "{f:?}");
                assert!(
                    (out[1] - fd1).abs() < 1e-8 * fd1.abs().max(1.0),
                    "{f:?}'({p})"
                );
                assert!(
                    (out[2] - fd2).abs() < 1e-4 * fd2.abs().max(1.0),
                    "{f:?}''({p})"
                );
            }
        }
    }

    #[test]
    fn powi_matches_powf_on_integers() {
        for n in -8..=8 {
            let x: f64 = 1.37;
            assert!((powi(x, n) - x.powi(n as i32)).abs() < 1e-12, "{n}");
        }
        assert_eq!(powi(0.0, 0), 1.0);
    }
}
