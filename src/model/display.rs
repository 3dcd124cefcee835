//! The flat model as text in the language itself (`nmpcc compile --emit
//! dae`): it reads back as the same flat model. Flat names that are not plain
//! identifiers (`col1.x[3,A]`, `alpha[A]`) are written quoted,
//! `'col1.x[3,A]'`, which the language reads as one name.

use super::*;
use std::fmt::{self, Write};

/// A number as a user would write it: `0.1`, `1e-08` rather than `0.00000001`.
pub(crate) fn fmt_num(x: f64) -> String {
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

/// The grammar's keywords (`grammar/nmpc.pest`), which a name must not be
/// unquoted.
const KEYWORDS: &[&str] = &[
    "disturbance",
    "constraint",
    "extends",
    "point",
    "algebraic",
    "function",
    "instance",
    "maximize",
    "minimize",
    "scenario",
    "setpoint",
    "terminal",
    "control",
    "subject",
    "block",
    "guess",
    "input",
    "inter",
    "model",
    "param",
    "state",
    "union",
    "scale",
    "cost",
    "diff",
    "else",
    "init",
    "soft",
    "then",
    "unit",
    "and",
    "der",
    "for",
    "inf",
    "let",
    "not",
    "set",
    "sum",
    "use",
    "var",
    "at",
    "if",
    "in",
    "or",
];

/// A flat name as the language reads it back: as it is where it is a plain
/// identifier, quoted where not (indices, instance paths, keywords).
pub(crate) fn fmt_name(name: &str) -> String {
    let plain = name
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !KEYWORDS.contains(&name);
    if plain {
        name.to_string()
    } else {
        format!("'{name}'")
    }
}

/// The control of `u − Previous(u)`, which the language writes `delta(u)`.
fn delta_of(e: &Expr) -> Option<VarId> {
    match e {
        Expr::Binary(BinOp::Sub, a, b) => match (&**a, &**b) {
            (Expr::Var(u), Expr::Previous(p)) if u == p => Some(*u),
            _ => None,
        },
        _ => None,
    }
}

fn prec(e: &Expr) -> u8 {
    if delta_of(e).is_some() {
        return 5;
    }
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
    pub(crate) fn write_expr(&self, out: &mut String, e: &Expr) {
        if let Some(u) = delta_of(e) {
            let _ = write!(out, "delta({})", fmt_name(&self.vars[u.index()].name));
            return;
        }
        match e {
            Expr::Const(c) => out.push_str(&fmt_num(*c)),
            Expr::Var(v) => out.push_str(&fmt_name(&self.vars[v.index()].name)),
            Expr::Der(v) => {
                let _ = write!(out, "der({})", fmt_name(&self.vars[v.index()].name));
            }
            Expr::Param(p) => out.push_str(&fmt_name(&self.params[p.index()].name)),
            Expr::Setpoint(v) => {
                let _ = write!(out, "ss({})", fmt_name(&self.vars[v.index()].name));
            }
            // Alone only where an expression was rearranged; the language
            // has `delta()`, so it reads back as u − delta(u).
            Expr::Previous(v) => {
                let name = fmt_name(&self.vars[v.index()].name);
                let _ = write!(out, "({name} - delta({name}))");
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

    /// Whether an equation has the name the language gives an unlabeled one
    /// (its variable, or `der(x)` of the first derivative on its left), so
    /// that it needs no label to read back.
    fn default_equation_name(&self, eq: &Equation) -> bool {
        if let Expr::Var(v) = &eq.lhs {
            return eq.name == self.vars[v.index()].name;
        }
        let mut der = None;
        eq.lhs.visit(&mut |e| {
            if let (Expr::Der(v), None) = (e, der) {
                der = Some(*v);
            }
        });
        der.is_some_and(|v| eq.name == format!("der({})", self.vars[v.index()].name))
    }

    fn write_point(&self, out: &mut String, p: &SetpointSpec) {
        match p {
            SetpointSpec::Values(vals) => self.write_values(out, vals),
            SetpointSpec::Steady { cost, fixed } => {
                out.push_str("steady(");
                if let Some(c) = cost {
                    out.push_str(&fmt_name(&self.costs[c.index()].name));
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
            let _ = write!(
                out,
                "{} = {}",
                fmt_name(&self.vars[v.index()].name),
                fmt_num(*x)
            );
        }
        out.push('}');
    }

    /// A scenario as the language writes it. Long on purpose: one line per
    /// setting, in the order of `lang::scenario::KEYS`.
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
                    let name = fmt_name(&self.costs[c.index()].name);
                    if *w == 1.0 {
                        name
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
                    Terminal::Qih(QihSettings {
                        rho_x,
                        rho_u,
                        samples,
                        sample_radius,
                        radius,
                        sigma,
                        cost,
                    }) => {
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
                        if let Some(c) = cost {
                            let _ = write!(a, ", cost = {}", fmt_name(&self.costs[c.index()].name));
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
                    "sc({}, delta = {}{}{}{})",
                    fmt_name(&self.costs[st.cost.index()].name),
                    fmt_num(st.delta),
                    if st.terminal_cost {
                        ""
                    } else {
                        ", terminal_cost = drop"
                    },
                    match st.on_change {
                        OnSetpointChange::Drop => "",
                        OnSetpointChange::Recompute => ", on_change = recompute",
                    },
                    match st.slack {
                        RowSlack::Soft => "",
                        RowSlack::Hard => ", slack = hard",
                    }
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
        if let Some(p) = &s.plant_model {
            let file = std::path::Path::new(p)
                .file_name()
                .map_or(p.clone(), |f| f.to_string_lossy().to_string());
            parts.push(format!("plant_model = \"{file}\""));
        }
        if !s.plant_params.is_empty() {
            let items: Vec<String> = s
                .plant_params
                .iter()
                .map(|(n, x)| format!("{} = {}", fmt_name(n), fmt_num(*x)))
                .collect();
            parts.push(format!("plant_params = {{{}}}", items.join(", ")));
        }
        if !s.profiles.is_empty() {
            let items: Vec<String> = s
                .profiles
                .iter()
                .map(|(v, series)| {
                    let pts: Vec<String> = series
                        .points
                        .iter()
                        .map(|(t, x)| format!("[{}, {}]", fmt_num(*t), fmt_num(*x)))
                        .collect();
                    format!(
                        "{} = [{}]",
                        fmt_name(&self.vars[v.index()].name),
                        pts.join(", ")
                    )
                })
                .collect();
            parts.push(format!("profile = {{{}}}", items.join(", ")));
        }
        if !s.previous.is_empty() {
            let mut v = String::new();
            self.write_values(&mut v, &s.previous);
            parts.push(format!("previous = {v}"));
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
                .map(|(v, d)| format!("{} = {}", fmt_name(&self.vars[v.index()].name), fmt_dist(d)))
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
        if let Some(st) = &s.starts {
            let words: Vec<&str> = st.iter().map(|x| x.keyword()).collect();
            parts.push(format!("starts = [{}]", words.join(", ")));
        }
        if let Some(OnDisturbance::Recompute) = &s.on_disturbance {
            parts.push("on_disturbance = recompute".into());
        }
        if let Some(p) = &s.plant {
            parts.push(format!(
                "plant = {}",
                match p {
                    PlantModel::Integrator => "integrator",
                    PlantModel::Collocation => "collocation",
                }
            ));
        }
        let rows_at = |r: &RowsAt| match r {
            RowsAt::Ends => "ends",
            RowsAt::Points => "points",
        };
        if let Some(r) = &s.soft_at {
            parts.push(format!("soft_at = {}", rows_at(r)));
        }
        if let Some(r) = &s.constraints_at {
            parts.push(format!("constraints_at = {}", rows_at(r)));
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
        if !s.solver.is_empty() {
            let items: Vec<String> = s
                .solver
                .iter()
                .map(|o| {
                    let plain = o.value.parse::<f64>().is_ok()
                        || o.value
                            .chars()
                            .all(|c| c.is_ascii_alphanumeric() || c == '_');
                    if plain {
                        format!("{} = {}", o.name, o.value)
                    } else {
                        format!("{} = \"{}\"", o.name, o.value)
                    }
                })
                .collect();
            parts.push(format!("solver = {{{}}}", items.join(", ")));
        }
        let _ = write!(out, "scenario {}", fmt_name(&s.name));
        if let Some(d) = &s.description {
            let _ = write!(out, " \"{d}\"");
        }
        out.push_str(" {\n");
        for p in parts {
            let _ = writeln!(out, "  {p}");
        }
        out.push_str("}\n");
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
    let mut s = fmt_name(&v.name);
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
        if let Some(t) = &self.time_unit {
            let _ = writeln!(out, "time_unit = \"{t}\"");
        }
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
            out.push('\n');
            for p in &self.params {
                let _ = writeln!(out, "param {} = {}", fmt_name(&p.name), fmt_num(p.value));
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
            let keyword = match kind {
                VarKind::State => "state",
                VarKind::Algebraic => "algebraic",
                VarKind::Control => "control",
                VarKind::Disturbance => "disturbance",
                VarKind::Decision => "var",
                // The controller's model only: its inlined algebraics are
                // no variables of the language.
                VarKind::Substituted => "# substituted (inlined where used):",
            };
            out.push('\n');
            for v in vars {
                let _ = writeln!(out, "{keyword} {}", fmt_var(v));
            }
        }
        if !self.equations.is_empty() {
            out.push('\n');
            for eq in &self.equations {
                let lhs = self.expr_to_string(&eq.lhs);
                let rhs = self.expr_to_string(&eq.rhs);
                let scale = fmt_scale(eq.scale);
                if self.default_equation_name(eq) {
                    let _ = writeln!(out, "{lhs} = {rhs}{scale}");
                } else {
                    let _ = writeln!(out, "{}: {lhs} = {rhs}{scale}", fmt_name(&eq.name));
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
                fmt_name(&o.name),
                self.expr_to_string(&o.expr)
            );
        }
        if !self.costs.is_empty() {
            out.push('\n');
            for c in &self.costs {
                let t = if c.terminal { "terminal " } else { "" };
                let _ = writeln!(
                    out,
                    "{t}cost {} = {}",
                    fmt_name(&c.name),
                    self.expr_to_string(&c.expr)
                );
            }
        }
        if !self.constraints.is_empty() {
            out.push('\n');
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
                let _ = writeln!(
                    out,
                    "constraint {}: {body}{soft}{}",
                    fmt_name(&c.name),
                    fmt_scale(c.scale)
                );
            }
        }
        if let Some(sp) = &self.setpoint {
            out.push_str("\nsetpoint = ");
            self.write_point(&mut out, sp);
            out.push('\n');
        }
        for s in &self.scenarios {
            out.push('\n');
            self.write_scenario(&mut out, s);
        }
        f.write_str(&out)
    }
}
