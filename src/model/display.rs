//! The flat model as readable text (`nmpcc compile --emit dae`), in the
//! language's own syntax so that a user can read it like the source.

use super::*;
use std::fmt::{self, Write};

/// A number as a user would write it: `0.1`, `1e-08` rather than `0.00000001`.
pub fn fmt_num(x: f64) -> String {
    if x == f64::INFINITY {
        return "inf".into();
    }
    if x == f64::NEG_INFINITY {
        return "-inf".into();
    }
    let a = x.abs();
    if a != 0.0 && !(1e-4..1e6).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

fn prec(e: &Expr) -> u8 {
    match e {
        Expr::Shared(a) => prec(a),
        Expr::Binary(BinOp::Add | BinOp::Sub, ..) => 1,
        Expr::Binary(BinOp::Mul | BinOp::Div, ..) => 2,
        Expr::Neg(_) => 3,
        Expr::Const(c) if *c < 0.0 => 3,
        Expr::Binary(BinOp::Pow, ..) => 4,
        _ => 5,
    }
}

fn is_negative(e: &Expr) -> bool {
    if let Expr::Shared(a) = e {
        return is_negative(a);
    }
    matches!(e, Expr::Neg(_)) || matches!(e, Expr::Const(c) if *c < 0.0)
}

impl Model {
    /// Write an expression with the fewest parentheses that keep its meaning.
    pub fn write_expr(&self, out: &mut String, e: &Expr) {
        match e {
            Expr::Const(c) => out.push_str(&fmt_num(*c)),
            Expr::Var(v) => out.push_str(&self.vars[v.index()].name),
            Expr::Der(v) => {
                let _ = write!(out, "der({})", self.vars[v.index()].name);
            }
            Expr::Param(p) => out.push_str(&self.params[p.index()].name),
            Expr::Setpoint(v) => {
                let _ = write!(out, "ss({})", self.vars[v.index()].name);
            }
            Expr::Neg(a) => {
                out.push('-');
                self.write_child(out, a, prec(a) < 3);
            }
            Expr::Shared(a) => self.write_expr(out, a),
            Expr::Call(f, a) => {
                out.push_str(f.name());
                out.push('(');
                self.write_expr(out, a);
                out.push(')');
            }
            Expr::Binary(op, a, b) => {
                let p = prec(e);
                let (sym, left_paren, right_paren) = match op {
                    BinOp::Add => (" + ", prec(a) < p, prec(b) < p),
                    BinOp::Sub => (" - ", prec(a) < p, prec(b) <= p),
                    BinOp::Mul => (
                        "*",
                        prec(a) < p,
                        prec(b) <= p && !matches!(**b, Expr::Binary(BinOp::Mul, ..)),
                    ),
                    BinOp::Div => ("/", prec(a) < p, prec(b) <= p),
                    BinOp::Pow => ("^", prec(a) <= p, prec(b) < p),
                };
                // A negative right operand always gets parentheses: `a*(-b)`.
                let right_paren = right_paren || is_negative(b);
                let left_paren = left_paren || (*op == BinOp::Pow && is_negative(a));
                self.write_child(out, a, left_paren);
                out.push_str(sym);
                self.write_child(out, b, right_paren);
            }
        }
    }

    fn write_child(&self, out: &mut String, e: &Expr, paren: bool) {
        if paren {
            out.push('(');
        }
        self.write_expr(out, e);
        if paren {
            out.push(')');
        }
    }

    pub fn expr_to_string(&self, e: &Expr) -> String {
        let mut s = String::new();
        self.write_expr(&mut s, e);
        s
    }

    fn write_point(&self, out: &mut String, p: &SetpointSpec) {
        match p {
            SetpointSpec::Values(vals) => self.write_values(out, vals),
            SetpointSpec::Steady { cost, fixed } => {
                out.push_str("steady(");
                if let Some(c) = cost {
                    out.push_str(&self.costs[c.index()].name);
                }
                if !fixed.is_empty() {
                    if cost.is_some() {
                        out.push_str(", ");
                    }
                    self.write_values(out, fixed);
                }
                out.push(')');
            }
        }
    }

    fn write_values(&self, out: &mut String, vals: &[(VarId, f64)]) {
        out.push('{');
        for (k, (v, x)) in vals.iter().enumerate() {
            if k > 0 {
                out.push_str(", ");
            }
            let _ = write!(out, "{} = {}", self.vars[v.index()].name, fmt_num(*x));
        }
        out.push('}');
    }

    fn write_scenario(&self, out: &mut String, s: &Scenario) {
        let mut parts: Vec<String> = Vec::new();
        let mut push = |k: &str, v: String| parts.push(format!("{k} = {v}"));
        if let Some(h) = s.horizon {
            push("horizon", h.to_string());
        }
        if let Some(h) = s.step {
            push("step", fmt_num(h));
        }
        if let Some(c) = s.collocation {
            push("collocation", c.to_string());
        }
        if let Some(n) = s.steps {
            push("steps", n.to_string());
        }
        if let Some(n) = s.seed {
            push("seed", n.to_string());
        }
        if !s.objective.is_empty() {
            let terms: Vec<String> = s
                .objective
                .iter()
                .map(|(w, c)| {
                    let name = &self.costs[c.index()].name;
                    if *w == 1.0 {
                        name.clone()
                    } else {
                        format!("{}*{name}", fmt_num(*w))
                    }
                })
                .collect();
            push("objective", terms.join(" + "));
        }
        if let Some(t) = &s.terminal {
            push(
                "terminal",
                match t {
                    Terminal::None => "none".into(),
                    Terminal::Endpoint => "endpoint".into(),
                    Terminal::SoftEndpoint => "soft_endpoint".into(),
                    Terminal::Qih {
                        rho_x,
                        rho_u,
                        samples,
                        sample_radius,
                        radius,
                        sigma,
                    } => {
                        let mut a = format!(
                            "qih(rho_x = {}, rho_u = {}, samples = {samples}",
                            fmt_num(*rho_x),
                            fmt_num(*rho_u)
                        );
                        if let Some(r) = sample_radius {
                            let _ = write!(a, ", sample_radius = {}", fmt_num(*r));
                        }
                        if let Some(r) = radius {
                            let _ = write!(a, ", radius = {}", fmt_num(*r));
                        }
                        if *sigma != SigmaRule::SingularValue {
                            let _ = write!(a, ", sigma = {}", sigma.keyword());
                        }
                        a.push(')');
                        a
                    }
                },
            );
        }
        if let Some(p) = s.penalty {
            push("penalty", fmt_num(p));
        }
        if let Some(st) = &s.stabilizing {
            push(
                "stabilizing",
                format!(
                    "sc({}, delta = {})",
                    self.costs[st.cost.index()].name,
                    fmt_num(st.delta)
                ),
            );
        }
        for sp in &s.setpoints {
            let mut v = String::new();
            self.write_point(&mut v, &sp.value);
            parts.push(format!("setpoint at {} = {v}", sp.at));
        }
        if let Some(p) = &s.initial {
            let mut v = String::new();
            self.write_point(&mut v, p);
            parts.push(format!("initial = {v}"));
        }
        for r in &s.resets {
            let mut v = String::new();
            self.write_values(&mut v, &r.value);
            parts.push(format!("reset at {} = {v}", r.at));
        }
        if let Some(n) = &s.noise {
            let mut v = fmt_dist(&n.dist);
            if n.relative {
                v.insert_str(v.len() - 1, ", relative = 1");
            }
            parts.push(format!("noise = {v}"));
        }
        if !s.disturbance_noise.is_empty() {
            let items: Vec<String> = s
                .disturbance_noise
                .iter()
                .map(|(v, d)| format!("{} = {}", self.vars[v.index()].name, fmt_dist(d)))
                .collect();
            parts.push(format!("disturbance_noise = {{{}}}", items.join(", ")));
        }
        for d in &s.disturbance_steps {
            let mut v = String::new();
            self.write_values(&mut v, &d.value);
            parts.push(format!("disturbance at {} = {v}", d.at));
        }
        if let Some(a) = &s.adaptive {
            parts.push(format!(
                "adaptive = horizon(n_max = {}, n_safety = {})",
                a.n_max, a.n_safety
            ));
        }
        if let Some(c) = &s.stage_cost {
            parts.push(format!(
                "stage_cost = {}",
                match c {
                    CostSampling::Quadrature => "quadrature",
                    CostSampling::ElementStart => "element_start",
                }
            ));
        }
        if let Some(g) = &s.guess {
            parts.push(format!(
                "guess = {}",
                match g {
                    Guess::Constant => "constant",
                    Guess::Linear => "linear",
                }
            ));
        }
        if let Some(c) = &s.controls {
            parts.push(format!(
                "controls = {}",
                match c {
                    ControlHold::Element => "element",
                    ControlHold::Points => "points",
                }
            ));
        }
        let _ = writeln!(out, "  {} {{", s.name);
        for p in parts {
            let _ = writeln!(out, "    {p}");
        }
        out.push_str("  }\n");
    }
}

fn fmt_dist(d: &Distribution) -> String {
    match d {
        Distribution::Normal { mean, sd } => {
            format!("normal({}, {})", fmt_num(*mean), fmt_num(*sd))
        }
        Distribution::Uniform { lo, hi } => format!("uniform({}, {})", fmt_num(*lo), fmt_num(*hi)),
    }
}

fn fmt_var(v: &Var) -> String {
    let mut s = v.name.clone();
    if v.lo != f64::NEG_INFINITY || v.hi != f64::INFINITY {
        let _ = write!(s, " in [{}, {}]", fmt_num(v.lo), fmt_num(v.hi));
    }
    match v.soft {
        Some(Some(p)) => {
            let _ = write!(s, " soft {}", fmt_num(p));
        }
        Some(None) => s.push_str(" soft"),
        None => {}
    }
    if let Some(x) = v.init {
        let _ = write!(s, " init {}", fmt_num(x));
    }
    if let Some(u) = &v.unit {
        let _ = write!(s, " unit \"{u}\"");
    }
    if let Some(f) = v.scale {
        let _ = write!(s, " scale {}", fmt_num(f));
    }
    s
}

/// ` scale F`, or nothing.
fn fmt_scale(scale: Option<f64>) -> String {
    scale.map_or(String::new(), |f| format!(" scale {}", fmt_num(f)))
}

impl fmt::Display for Model {
    /// The flat DAE (or NLP) in readable text.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut out = String::new();
        let _ = write!(out, "model {}", self.name);
        if let Some(d) = &self.description {
            let _ = write!(out, " \"{d}\"");
        }
        out.push('\n');
        let sm = self.summary();
        let n = |k: usize, one: &str| format!("{k} {one}{}", if k == 1 { "" } else { "s" });
        let _ = writeln!(
            out,
            "# {}, {}, {}, {}, {}; {}; {}; {}",
            n(sm.states, "state"),
            n(sm.algebraics, "algebraic"),
            n(sm.controls, "control"),
            n(sm.disturbances, "disturbance"),
            n(sm.variables, "variable"),
            n(sm.parameters, "parameter"),
            n(sm.equations, "equation"),
            n(sm.constraints, "constraint")
        );
        if !self.params.is_empty() {
            out.push_str("\nparameters\n");
            for p in &self.params {
                let _ = writeln!(out, "  {} = {}", p.name, fmt_num(p.value));
            }
        }
        for kind in [
            VarKind::State,
            VarKind::Algebraic,
            VarKind::Control,
            VarKind::Disturbance,
            VarKind::Decision,
            VarKind::Substituted,
        ] {
            let vars: Vec<&Var> = self.vars.iter().filter(|v| v.kind == kind).collect();
            if vars.is_empty() {
                continue;
            }
            let title = match kind {
                VarKind::State => "states",
                VarKind::Algebraic => "algebraics",
                VarKind::Control => "controls",
                VarKind::Disturbance => "disturbances",
                VarKind::Decision => "variables",
                VarKind::Substituted => "substituted algebraics (inlined where used)",
            };
            let _ = writeln!(out, "\n{title}");
            for v in vars {
                let _ = writeln!(out, "  {}", fmt_var(v));
            }
        }
        if !self.equations.is_empty() {
            out.push_str("\nequations\n");
            for eq in &self.equations {
                let lhs = self.expr_to_string(&eq.lhs);
                let rhs = self.expr_to_string(&eq.rhs);
                let scale = fmt_scale(eq.scale);
                if eq.name == lhs {
                    let _ = writeln!(out, "  {lhs} = {rhs}{scale}");
                } else {
                    let _ = writeln!(out, "  {}: {lhs} = {rhs}{scale}", eq.name);
                }
            }
        }
        if let Some(o) = &self.objective {
            let sense = match o.sense {
                Sense::Minimize => "minimize",
                Sense::Maximize => "maximize",
            };
            let _ = writeln!(
                out,
                "\n{sense} {} = {}",
                o.name,
                self.expr_to_string(&o.expr)
            );
        }
        if !self.costs.is_empty() {
            out.push_str("\ncosts\n");
            for c in &self.costs {
                let t = if c.terminal { "terminal " } else { "" };
                let _ = writeln!(out, "  {t}{} = {}", c.name, self.expr_to_string(&c.expr));
            }
        }
        if !self.constraints.is_empty() {
            out.push_str("\nconstraints\n");
            for c in &self.constraints {
                let e = self.expr_to_string(&c.expr);
                let body = if c.lo == c.hi {
                    format!("{e} = {}", fmt_num(c.lo))
                } else if c.lo == f64::NEG_INFINITY {
                    format!("{e} <= {}", fmt_num(c.hi))
                } else if c.hi == f64::INFINITY {
                    format!("{e} >= {}", fmt_num(c.lo))
                } else {
                    format!("{} <= {e} <= {}", fmt_num(c.lo), fmt_num(c.hi))
                };
                let soft = match c.soft {
                    Some(Some(p)) => format!(" soft {}", fmt_num(p)),
                    Some(None) => " soft".into(),
                    None => String::new(),
                };
                let _ = writeln!(out, "  {}: {body}{soft}{}", c.name, fmt_scale(c.scale));
            }
        }
        if let Some(sp) = &self.setpoint {
            out.push_str("\nsetpoint = ");
            self.write_point(&mut out, sp);
            out.push('\n');
        }
        if !self.scenarios.is_empty() {
            out.push_str("\nscenarios\n");
            for s in &self.scenarios {
                self.write_scenario(&mut out, s);
            }
        }
        f.write_str(&out)
    }
}
