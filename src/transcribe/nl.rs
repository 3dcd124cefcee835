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
    }
}

fn num(out: &mut String, v: f64) {
    let _ = writeln!(out, "n{v:e}");
}

/// A linear combination of variables plus a constant, in prefix form.
fn linear(out: &mut String, terms: &[(usize, f64)], constant: f64) {
    let count = terms.len() + usize::from(constant != 0.0 || terms.is_empty());
    for _ in 1..count {
        out.push_str("o0\n");
    }
    for &(v, a) in terms {
        if a == 1.0 {
            let _ = writeln!(out, "v{v}");
        } else {
            out.push_str("o2\n");
            num(out, a);
            let _ = writeln!(out, "v{v}");
        }
    }
    if constant != 0.0 || terms.is_empty() {
        num(out, constant);
    }
}

impl CollocatedNlp<'_> {
    /// How an input slot appears at a point: a linear combination or a number.
    fn input_expr(&self, point: usize, slot: u32, out: &mut String) {
        let cols = &self.set.kernels[0].columns;
        if let Some(c) = cols.iter().position(|&s| s == slot) {
            let terms = &self.points[point][c];
            if !terms.is_empty() {
                linear(out, terms, 0.0);
                return;
            }
        }
        num(out, self.inputs[slot as usize]);
    }

    fn write_node(&self, g: &Graph, point: usize, id: NodeId, out: &mut String) {
        match g.node(id) {
            Node::Const(b) => num(out, f64::from_bits(b)),
            Node::Input(s) => self.input_expr(point, s, out),
            Node::Lambda(_) => num(out, 0.0),
            Node::Neg(a) => {
                out.push_str("o16\n");
                self.write_node(g, point, a, out);
            }
            Node::Add(a, b)
            | Node::Sub(a, b)
            | Node::Mul(a, b)
            | Node::Div(a, b)
            | Node::Pow(a, b) => {
                let op = match g.node(id) {
                    Node::Add(..) => 0,
                    Node::Sub(..) => 1,
                    Node::Mul(..) => 2,
                    Node::Div(..) => 3,
                    _ => 5,
                };
                let _ = writeln!(out, "o{op}");
                self.write_node(g, point, a, out);
                self.write_node(g, point, b, out);
            }
            Node::Call(f, a) => {
                let _ = writeln!(out, "o{}", opcode(f));
                self.write_node(g, point, a, out);
            }
            Node::Abs(a) => {
                out.push_str("o15\n");
                self.write_node(g, point, a, out);
            }
            // Sign appears only in derivatives, never in the functions written here.
            Node::Sign(_) => num(out, 0.0),
        }
    }

    /// The NLP in AMPL's text `.nl` format.
    pub fn to_nl(&mut self) -> String {
        self.fixed_inputs();
        let (n, m) = (self.n, self.m);
        let g = &self.set.graph;
        let jac = self.jac_struct.clone();
        let mut by_row: Vec<BTreeSet<usize>> = vec![BTreeSet::new(); m];
        for &(i, j) in &jac {
            by_row[i].insert(j);
        }
        let mut grad: BTreeSet<usize> = self.grad_plan.iter().map(|t| t.2).collect();
        grad.extend(self.linear_obj.iter().map(|t| t.0));
        let (xl, xu, gl, gu) = self.bounds();
        let eqns = (0..m).filter(|&i| gl[i] == gu[i]).count();
        let ranges = (0..m)
            .filter(|&i| gl[i] != gu[i] && gl[i].is_finite() && gu[i].is_finite())
            .count();
        let mut out = String::new();
        let _ = writeln!(out, "g3 1 1 0\t# nmpcc collocated NLP");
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
            " {} {}\t# nonzeros in Jacobian, gradients",
            jac.len(),
            grad.len()
        );
        let _ = writeln!(out, " 0 0\t# max name lengths: constraints, variables");
        let _ = writeln!(out, " 0 0 0 0 0\t# common exprs: b,c,o,c1,o1");
        // Constraint bodies.
        let mut body: Vec<Option<String>> = vec![None; m];
        for blk in &self.blocks {
            let Some(r0) = blk.row0 else { continue };
            let kernel = &self.set.kernels[blk.kernel];
            for (i, &node) in kernel.values.iter().enumerate() {
                let mut s = String::new();
                self.write_node(g, blk.point, node, &mut s);
                body[r0 + i] = Some(s);
            }
        }
        for (row, terms, k) in &self.linear {
            let mut s = String::new();
            match body[*row].take() {
                // A soft path constraint: the kernel's row plus its slacks.
                Some(prev) => {
                    s.push_str("o0\n");
                    s.push_str(&prev);
                    linear(&mut s, terms, *k);
                }
                None => linear(&mut s, terms, *k),
            }
            body[*row] = Some(s);
        }
        for (i, b) in body.iter().enumerate() {
            let _ = writeln!(out, "C{i}");
            out.push_str(b.as_deref().unwrap_or("n0\n"));
        }
        // Objective.
        let _ = writeln!(out, "O0 0");
        let mut terms: Vec<String> = Vec::new();
        for blk in &self.blocks {
            if blk.row0.is_some() {
                continue;
            }
            let mut s = String::from("o2\n");
            num(&mut s, blk.weight);
            self.write_node(g, blk.point, self.set.kernels[blk.kernel].values[0], &mut s);
            terms.push(s);
        }
        if !self.linear_obj.is_empty() {
            let mut s = String::new();
            linear(&mut s, &self.linear_obj, 0.0);
            terms.push(s);
        }
        if terms.is_empty() {
            out.push_str("n0\n");
        } else {
            for _ in 1..terms.len() {
                out.push_str("o0\n");
            }
            for t in terms {
                out.push_str(&t);
            }
        }
        // Initial point.
        let x0 = self.initial_point();
        let _ = writeln!(out, "x{n}");
        for (j, v) in x0.iter().enumerate() {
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
            bound(&mut out, xl[j], xu[j]);
        }
        // Column counts (cumulative, n - 1 lines).
        let mut col_count = vec![0usize; n];
        for &(_, j) in &jac {
            col_count[j] += 1;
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
        let _ = writeln!(out, "G0 {}", grad.len());
        for j in &grad {
            let _ = writeln!(out, "{j} 0");
        }
        out
    }
}
