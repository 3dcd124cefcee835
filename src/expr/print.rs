//! Expressions of the graph in the language's own syntax, with shared
//! subexpressions named once as temporaries (`t1 = ...`), for `nmpcc inspect`.

use super::{Graph, Node, NodeId};
use crate::model::display::fmt_num;
use std::collections::HashMap;
use std::fmt::Write;

/// Print `outputs` (label, node): first every temporary (a node used twice or
/// more), then each output.
pub fn print(g: &Graph, outputs: &[(String, NodeId)], slot_name: &dyn Fn(u32) -> String) -> String {
    let roots: Vec<NodeId> = outputs.iter().map(|(_, n)| *n).collect();
    let order = g.reachable(&roots);
    let mut uses: HashMap<NodeId, usize> = HashMap::new();
    for &id in &order {
        let (a, b) = g.node(id).args();
        for c in a.into_iter().chain(b) {
            *uses.entry(c).or_default() += 1;
        }
    }
    for r in &roots {
        *uses.entry(*r).or_default() += 1;
    }
    let mut temps: HashMap<NodeId, String> = HashMap::new();
    let mut out = String::new();
    let p = Printer { g, slot_name };
    for &id in &order {
        let leaf = matches!(
            g.node(id),
            Node::Const(_) | Node::Input(_) | Node::Lambda(_)
        );
        if !leaf && uses.get(&id).copied().unwrap_or(0) >= 2 {
            let text = p.expr(id, &temps, true);
            let name = format!("t{}", temps.len() + 1);
            let _ = writeln!(out, "{name} = {text}");
            temps.insert(id, name);
        }
    }
    for (label, n) in outputs {
        let _ = writeln!(out, "{label} = {}", p.expr(*n, &temps, false));
    }
    out
}

struct Printer<'a> {
    g: &'a Graph,
    slot_name: &'a dyn Fn(u32) -> String,
}

fn prec(n: &Node) -> u8 {
    match n {
        Node::Add(..) | Node::Sub(..) => 1,
        Node::Mul(..) | Node::Div(..) => 2,
        Node::Neg(_) => 3,
        Node::Pow(..) => 4,
        Node::Const(b) if f64::from_bits(*b) < 0.0 => 3,
        _ => 5,
    }
}

impl Printer<'_> {
    /// `top`: print the node itself even if it is a temporary.
    fn expr(&self, id: NodeId, temps: &HashMap<NodeId, String>, top: bool) -> String {
        if !top {
            if let Some(t) = temps.get(&id) {
                return t.clone();
            }
        }
        let node = self.g.node(id);
        let child = |c: NodeId, paren: bool| {
            let s = self.expr(c, temps, false);
            let cp = if temps.contains_key(&c) {
                5
            } else {
                prec(&self.g.node(c))
            };
            let negative = cp == 3;
            if paren || negative {
                format!("({s})")
            } else {
                s
            }
        };
        let cprec = |c: NodeId| {
            if temps.contains_key(&c) {
                5
            } else {
                prec(&self.g.node(c))
            }
        };
        let p = prec(&node);
        match node {
            Node::Const(b) => fmt_num(f64::from_bits(b)),
            Node::Input(s) => (self.slot_name)(s),
            Node::Lambda(i) => format!("lambda[{i}]"),
            Node::Neg(a) => {
                let s = self.expr(a, temps, false);
                if cprec(a) < 3 {
                    format!("-({s})")
                } else {
                    format!("-{s}")
                }
            }
            Node::Add(a, b) => format!("{} + {}", child(a, cprec(a) < p), child(b, cprec(b) < p)),
            Node::Sub(a, b) => format!("{} - {}", child(a, cprec(a) < p), child(b, cprec(b) <= p)),
            Node::Mul(a, b) => format!("{}*{}", child(a, cprec(a) < p), child(b, cprec(b) < p)),
            Node::Div(a, b) => format!("{}/{}", child(a, cprec(a) < p), child(b, cprec(b) <= p)),
            Node::Pow(a, b) => format!("{}^{}", child(a, cprec(a) <= p), child(b, cprec(b) < p)),
            Node::Call(f, a) => format!("{}({})", f.name(), self.expr(a, temps, false)),
            Node::Abs(a) => format!("abs({})", self.expr(a, temps, false)),
            Node::Sign(a) => format!("sign({})", self.expr(a, temps, false)),
        }
    }
}
