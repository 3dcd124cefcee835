//! The collocated NLP as an AMPL `.nl` file (text format), so that IPOPT or any
//! AMPL solver solves exactly the NLP nmpcc solves.
//!
//! Each constraint body and the objective are written whole as expression trees
//! in the `C` and `O` segments (all variables declared nonlinear), with the
//! Jacobian and gradient patterns in `J` and `G` segments at coefficient 0, as the
//! format allows. Kernel inputs become the point's linear combinations of NLP
//! variables; parameters, disturbances and setpoints become numbers.

use super::CollocatedNlp;
use crate::expr::{Graph, Node, NodeId};
use crate::model::Func;
use crate::solve::Problem;
use std::collections::BTreeSet;
use std::fmt::Write;

fn opcode(f: Func) -> u32 {
    match f {
        Func::Exp => 44,
        Func::Log => 43,
        Func::Log10 => 42,
        Func::Sqrt => 39,
        Func::Sin => 41,
        Func::Cos => 46,
        Func::Tan => 38,
        Func::Tanh => 37,
        Func::Sinh => 40,
        Func::Cosh => 45,
        Func::Atan => 49,
        Func::Asin => 51,
        Func::Acos => 53,
        Func::Asinh => 50,
        Func::Acosh => 52,
        Func::Atanh => 47,
    }
}

fn num(out: &mut String, v: f64) {
    let _ = writeln!(out, "n{v:e}");
}

/// A linear combination of variables plus a constant, in prefix form (the
/// slacks' penalty term has thousands of terms, so it goes through `sum`).
fn linear(out: &mut String, terms: &[(usize, f64)], constant: f64) {
    let mut parts: Vec<String> = terms
        .iter()
        .map(|&(v, a)| {
            let mut s = String::new();
            if a != 1.0 {
                s.push_str("o2\n");
                num(&mut s, a);
            }
            let _ = writeln!(s, "v{v}");
            s
        })
        .collect();
    if constant != 0.0 {
        let mut s = String::new();
        num(&mut s, constant);
        parts.push(s);
    }
    sum(out, parts);
}

/// How a kernel input appears in a row: a linear combination of NLP variables,
/// or a number.
#[derive(Debug, Clone)]
pub enum InputValue {
    Linear(Vec<(usize, f64)>),
    Number(f64),
}

/// One constraint body or objective term: a kernel value at a point (inputs by
/// slot), plus linear terms and a constant, plus a quadratic form.
pub struct Term<'a> {
    pub node: Option<NodeId>,
    pub inputs: &'a [InputValue],
    pub weight: f64,
    pub linear: Vec<(usize, f64)>,
    pub constant: f64,
    pub quadratic: Option<Quadratic>,
}

/// `d'Md` with `d_i = x[vars[i]] - center[i]`; `entries` (i, j, M_ij) with
/// i <= j, off-diagonal ones standing for both triangles.
pub struct Quadratic {
    pub vars: Vec<usize>,
    pub center: Vec<f64>,
    pub entries: Vec<(usize, usize, f64)>,
}

const NO_INPUTS: &[InputValue] = &[];

impl<'a> Term<'a> {
    /// `weight` times a kernel value at a point.
    pub fn kernel(node: NodeId, inputs: &'a [InputValue], weight: f64) -> Term<'a> {
        Term {
            node: Some(node),
            inputs,
            weight,
            linear: Vec::new(),
            constant: 0.0,
            quadratic: None,
        }
    }

    pub fn linear(terms: Vec<(usize, f64)>, constant: f64) -> Term<'a> {
        Term {
            node: None,
            inputs: NO_INPUTS,
            weight: 1.0,
            linear: terms,
            constant,
            quadratic: None,
        }
    }

    pub fn quadratic(q: Quadratic) -> Term<'a> {
        Term {
            quadratic: Some(q),
            ..Term::linear(Vec::new(), 0.0)
        }
    }
}

/// Operands summed: `o0` for two, the n-ary `o54` (sumlist) for more, so
/// that long sums do not nest thousands deep.
fn sum(out: &mut String, parts: Vec<String>) {
    match parts.len() {
        0 => out.push_str("n0\n"),
        1 | 2 => {
            if parts.len() == 2 {
                out.push_str("o0\n");
            }
            for p in parts {
                out.push_str(&p);
            }
        }
        k => {
            let _ = writeln!(out, "o54\n{k}");
            for p in parts {
                out.push_str(&p);
            }
        }
    }
}

fn write_quadratic(q: &Quadratic, out: &mut String) {
    let dev = |s: &mut String, i: usize| {
        s.push_str("o1\n");
        let _ = writeln!(s, "v{}", q.vars[i]);
        num(s, q.center[i]);
    };
    let parts = q
        .entries
        .iter()
        .filter(|e| e.2 != 0.0)
        .map(|&(i, j, c)| {
            let mut s = String::new();
            s.push_str("o2\n");
            num(&mut s, if i == j { c } else { 2.0 * c });
            if i == j {
                s.push_str("o5\n");
                dev(&mut s, i);
                num(&mut s, 2.0);
            } else {
                s.push_str("o2\n");
                dev(&mut s, i);
                dev(&mut s, j);
            }
            s
        })
        .collect();
    sum(out, parts);
}

/// Everything a `.nl` file says.
pub struct NlProblem<'a> {
    pub graph: &'a Graph,
    pub xl: Vec<f64>,
    pub xu: Vec<f64>,
    pub gl: Vec<f64>,
    pub gu: Vec<f64>,
    pub x0: Vec<f64>,
    /// Each constraint's body, as a sum of terms.
    pub rows: Vec<Vec<Term<'a>>>,
    pub objective: Vec<Term<'a>>,
    pub jacobian: Vec<(usize, usize)>,
    pub gradient: BTreeSet<usize>,
    /// Variables and rows whose bounds the solver must not relax (elastic
    /// slacks and the rows they absorb, `Problem::exact_bound`/`exact_row`),
    /// written as the integer suffix `nmpcc_exact` so that nmpcc reading the
    /// file back solves exactly the NLP it wrote; other solvers ignore it.
    pub exact_vars: Vec<usize>,
    pub exact_rows: Vec<usize>,
    /// The problem's own scale factors (`Problem::user_scaling`), written as
    /// AMPL's real suffix `scaling_factor`, which IPOPT applies with
    /// `nlp_scaling_method user-scaling` and nmpcc always.
    pub scaling: Option<(Vec<f64>, Vec<f64>)>,
}

fn write_node(g: &Graph, inputs: &[InputValue], id: NodeId, out: &mut String) {
    match g.node(id) {
        Node::Const(b) => num(out, f64::from_bits(b)),
        Node::Input(s) => match &inputs[s as usize] {
            InputValue::Linear(t) if !t.is_empty() => linear(out, t, 0.0),
            InputValue::Linear(_) => num(out, 0.0),
            InputValue::Number(v) => num(out, *v),
        },
        Node::Lambda(_) => num(out, 0.0),
        Node::Neg(a) => {
            out.push_str("o16\n");
            write_node(g, inputs, a, out);
        }
        Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) | Node::Pow(a, b) => {
            let op = match g.node(id) {
                Node::Add(..) => 0,
                Node::Sub(..) => 1,
                Node::Mul(..) => 2,
                Node::Div(..) => 3,
                _ => 5,
            };
            let _ = writeln!(out, "o{op}");
            write_node(g, inputs, a, out);
            write_node(g, inputs, b, out);
        }
        Node::Call(f, a) => {
            let _ = writeln!(out, "o{}", opcode(f));
            write_node(g, inputs, a, out);
        }
        Node::Abs(a) => {
            out.push_str("o15\n");
            write_node(g, inputs, a, out);
        }
        // Sign appears only in derivatives, never in the functions written here.
        Node::Sign(_) => num(out, 0.0),
    }
}

fn write_terms(g: &Graph, terms: &[Term], out: &mut String) {
    let mut parts: Vec<String> = Vec::new();
    for t in terms {
        if let Some(node) = t.node {
            let mut s = String::new();
            if t.weight != 1.0 {
                s.push_str("o2\n");
                num(&mut s, t.weight);
            }
            write_node(g, t.inputs, node, &mut s);
            parts.push(s);
        }
        if !t.linear.is_empty() || t.constant != 0.0 {
            let mut s = String::new();
            linear(&mut s, &t.linear, t.constant);
            parts.push(s);
        }
        if let Some(q) = &t.quadratic {
            let mut s = String::new();
            write_quadratic(q, &mut s);
            parts.push(s);
        }
    }
    sum(out, parts);
}

impl NlProblem<'_> {
    /// The problem in AMPL's text `.nl` format.
    pub fn write(&self) -> String {
        let (n, m) = (self.xl.len(), self.gl.len());
        let g = self.graph;
        let mut by_row: Vec<BTreeSet<usize>> = vec![BTreeSet::new(); m];
        for &(i, j) in &self.jacobian {
            by_row[i].insert(j);
        }
        let (gl, gu) = (&self.gl, &self.gu);
        let eqns = (0..m).filter(|&i| gl[i] == gu[i]).count();
        let ranges = (0..m)
            .filter(|&i| gl[i] != gu[i] && gl[i].is_finite() && gu[i].is_finite())
            .count();
        let nnz: usize = by_row.iter().map(|r| r.len()).sum();
        let mut out = String::new();
        let _ = writeln!(out, "g3 1 1 0\t# written by nmpcc");
        let _ = writeln!(
            out,
            " {n} {m} 1 {ranges} {eqns} 0\t# vars, constraints, objectives, ranges, eqns, lcons"
        );
        let _ = writeln!(out, " {m} 1\t# nonlinear constraints, objectives");
        let _ = writeln!(out, " 0 0\t# network constraints: nonlinear, linear");
        let _ = writeln!(
            out,
            " {n} {n} {n}\t# nonlinear vars in constraints, objectives, both"
        );
        let _ = writeln!(
            out,
            " 0 0 0 1\t# linear network variables; functions; arith, flags"
        );
        let _ = writeln!(
            out,
            " 0 0 0 0 0\t# discrete variables: binary, integer, nonlinear (b,c,o)"
        );
        let _ = writeln!(
            out,
            " {nnz} {}\t# nonzeros in Jacobian, gradients",
            self.gradient.len()
        );
        let _ = writeln!(out, " 0 0\t# max name lengths: constraints, variables");
        let _ = writeln!(out, " 0 0 0 0 0\t# common exprs: b,c,o,c1,o1");
        for (kind, items) in [(0, &self.exact_vars), (1, &self.exact_rows)] {
            if !items.is_empty() {
                let _ = writeln!(out, "S{kind} {} nmpcc_exact", items.len());
                for i in items {
                    let _ = writeln!(out, "{i} 1");
                }
            }
        }
        if let Some((dx, dg)) = &self.scaling {
            // Kinds 4 and 5: real-valued suffixes of variables and rows.
            for (kind, factors) in [(4, dx), (5, dg)] {
                let given: Vec<(usize, f64)> = factors
                    .iter()
                    .copied()
                    .enumerate()
                    .filter(|&(_, f)| f != 1.0)
                    .collect();
                if !given.is_empty() {
                    let _ = writeln!(out, "S{kind} {} scaling_factor", given.len());
                    for (i, f) in given {
                        let _ = writeln!(out, "{i} {f:e}");
                    }
                }
            }
        }
        for (i, terms) in self.rows.iter().enumerate() {
            let _ = writeln!(out, "C{i}");
            write_terms(g, terms, &mut out);
        }
        let _ = writeln!(out, "O0 0");
        write_terms(g, &self.objective, &mut out);
        let _ = writeln!(out, "x{n}");
        for (j, v) in self.x0.iter().enumerate() {
            let _ = writeln!(out, "{j} {v:e}");
        }
        let bound = |out: &mut String, lo: f64, hi: f64| {
            let _ = match (lo.is_finite(), hi.is_finite()) {
                _ if lo == hi => writeln!(out, "4 {lo:e}"),
                (true, true) => writeln!(out, "0 {lo:e} {hi:e}"),
                (false, true) => writeln!(out, "1 {hi:e}"),
                (true, false) => writeln!(out, "2 {lo:e}"),
                (false, false) => writeln!(out, "3"),
            };
        };
        out.push_str("r\n");
        for i in 0..m {
            bound(&mut out, gl[i], gu[i]);
        }
        out.push_str("b\n");
        for j in 0..n {
            bound(&mut out, self.xl[j], self.xu[j]);
        }
        let mut col_count = vec![0usize; n];
        for row in &by_row {
            for &j in row {
                col_count[j] += 1;
            }
        }
        let _ = writeln!(out, "k{}", n.saturating_sub(1));
        let mut acc = 0;
        for c in col_count.iter().take(n.saturating_sub(1)) {
            acc += c;
            let _ = writeln!(out, "{acc}");
        }
        for (i, cols) in by_row.iter().enumerate() {
            let _ = writeln!(out, "J{i} {}", cols.len());
            for j in cols {
                let _ = writeln!(out, "{j} 0");
            }
        }
        let _ = writeln!(out, "G0 {}", self.gradient.len());
        for j in &self.gradient {
            let _ = writeln!(out, "{j} 0");
        }
        out
    }
}

impl CollocatedNlp {
    /// The inputs of every point: linear combinations for the kernel columns,
    /// numbers for the rest.
    fn point_inputs(&self) -> Vec<Vec<InputValue>> {
        let cols = &self.set.kernels[0].columns;
        self.points
            .iter()
            .map(|cm| {
                let mut v: Vec<InputValue> =
                    self.inputs.iter().map(|x| InputValue::Number(*x)).collect();
                for (c, terms) in cm.iter().enumerate() {
                    v[cols[c] as usize] = InputValue::Linear(terms.clone());
                }
                v
            })
            .enumerate()
            .map(|(point, mut v)| {
                for &(slot, value) in self.profile_inputs.get(point).into_iter().flatten() {
                    v[slot as usize] = InputValue::Number(value);
                }
                v
            })
            .collect()
    }

    /// The NLP in AMPL's text `.nl` format.
    pub fn to_nl(&mut self) -> String {
        self.fixed_inputs();
        let inputs = self.point_inputs();
        let (xl, xu, gl, gu) = self.bounds();
        let mut rows: Vec<Vec<Term>> = (0..self.m).map(|_| Vec::new()).collect();
        for blk in &self.blocks {
            let Some(r0) = blk.row0 else { continue };
            for (i, &node) in self.set.kernels[blk.kernel].values.iter().enumerate() {
                rows[r0 + i].push(Term::kernel(node, &inputs[blk.point], blk.weight));
            }
        }
        for (row, terms, k) in &self.linear {
            rows[*row].push(Term::linear(terms.clone(), *k));
        }
        let mut objective: Vec<Term> = self
            .blocks
            .iter()
            .filter(|b| b.row0.is_none())
            .map(|b| {
                Term::kernel(
                    self.set.kernels[b.kernel].values[0],
                    &inputs[b.point],
                    b.weight,
                )
            })
            .collect();
        if !self.linear_obj.is_empty() {
            objective.push(Term::linear(self.linear_obj.clone(), 0.0));
        }
        // QIH terminal cost d'Pd and the region row's |d|^2 (3.1, 3.2g).
        if let Some(ts) = self.spec.region() {
            let nx = self.end_vars.len();
            let center: Vec<f64> = self
                .states
                .iter()
                .map(|v| self.spec.setpoint[v.index()])
                .collect();
            let form = |entries| Quadratic {
                vars: self.end_vars.clone(),
                center: center.clone(),
                entries,
            };
            let p_upper = (0..nx)
                .flat_map(|i| (i..nx).map(move |j| (i, j)))
                .map(|(i, j)| (i, j, 0.5 * (ts.p[i * nx + j] + ts.p[j * nx + i])))
                .collect();
            objective.push(Term::quadratic(form(p_upper)));
            if let Some(row) = self.terminal_row {
                rows[row].push(Term::quadratic(form(
                    (0..nx).map(|i| (i, i, 1.0)).collect(),
                )));
            }
        }
        let mut gradient: BTreeSet<usize> = self.grad_plan.iter().map(|t| t.2).collect();
        gradient.extend(self.linear_obj.iter().map(|t| t.0));
        if self.spec.region().is_some() {
            gradient.extend(&self.end_vars);
        }
        NlProblem {
            graph: &self.set.graph,
            xl,
            xu,
            gl,
            gu,
            x0: self.initial_point(),
            rows,
            objective,
            jacobian: self.jac_struct.clone(),
            gradient,
            exact_vars: (self.first_slack..self.n).collect(),
            exact_rows: (0..self.m).filter(|&i| self.elastic_rows[i]).collect(),
            scaling: self.user_scaling(),
        }
        .write()
    }
}
