//! The flat model: every index expanded, every block instantiated, every name
//! resolved. This is what the front end hands to every later stage.
//!
//! Invariants: ids index the vectors of [`Model`]; expressions contain only
//! built-in functions (user functions are inlined); every variable, parameter,
//! equation, cost and constraint keeps the span of the source that produced it.

pub mod display;
pub mod scenario;
pub mod substitute;

use crate::source::Span;
pub use scenario::*;
use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum VarKind {
    State,
    Algebraic,
    Control,
    Disturbance,
    /// `var`: a decision variable of a static NLP.
    Decision,
    /// An algebraic variable the compiler replaced by its explicit definition
    /// (`model::substitute`); the parser never makes one.
    Substituted,
}

impl VarKind {
    pub(crate) fn keyword(self) -> &'static str {
        match self {
            VarKind::State => "state",
            VarKind::Algebraic => "algebraic",
            VarKind::Control => "control",
            VarKind::Disturbance => "disturbance",
            VarKind::Decision => "var",
            VarKind::Substituted => "algebraic",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Sense {
    Minimize,
    Maximize,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub struct VarId(pub u32);

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub struct ParamId(pub u32);

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub struct CostId(pub u32);

impl VarId {
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

impl ParamId {
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

impl CostId {
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

#[derive(Debug, Clone)]
pub struct Var {
    /// Flat name, e.g. `col2.x[41,A]`.
    pub name: String,
    pub kind: VarKind,
    pub lo: f64,
    pub hi: f64,
    /// Initial value (states, controls), nominal value (disturbances) or guess.
    pub init: Option<f64>,
    /// `Some(penalty)` for soft bounds; `Some(None)` means the scenario's penalty.
    pub soft: Option<Option<f64>>,
    pub unit: Option<String>,
    /// The solver works with the variable times this (`scale`; AMPL's
    /// `scaling_factor`).
    pub scale: Option<f64>,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct Param {
    pub name: String,
    pub value: f64,
    pub span: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
pub enum Func {
    Exp,
    Log,
    Log10,
    Sqrt,
    Sin,
    Cos,
    Tan,
    Tanh,
    Sinh,
    Cosh,
    Atan,
    Asin,
    Acos,
    Asinh,
    Acosh,
    Atanh,
}

impl Func {
    pub const ALL: [Func; 16] = [
        Func::Exp,
        Func::Log,
        Func::Log10,
        Func::Sqrt,
        Func::Sin,
        Func::Cos,
        Func::Tan,
        Func::Tanh,
        Func::Sinh,
        Func::Cosh,
        Func::Atan,
        Func::Asin,
        Func::Acos,
        Func::Asinh,
        Func::Acosh,
        Func::Atanh,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Func::Exp => "exp",
            Func::Log => "log",
            Func::Log10 => "log10",
            Func::Sqrt => "sqrt",
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Tan => "tan",
            Func::Tanh => "tanh",
            Func::Sinh => "sinh",
            Func::Cosh => "cosh",
            Func::Atan => "atan",
            Func::Asin => "asin",
            Func::Acos => "acos",
            Func::Asinh => "asinh",
            Func::Acosh => "acosh",
            Func::Atanh => "atanh",
        }
    }

    pub(crate) fn from_name(name: &str) -> Option<Func> {
        Func::ALL.into_iter().find(|f| f.name() == name)
    }

    pub fn eval(self, x: f64) -> f64 {
        match self {
            Func::Exp => x.exp(),
            Func::Log => x.ln(),
            Func::Log10 => x.log10(),
            Func::Sqrt => x.sqrt(),
            Func::Sin => x.sin(),
            Func::Cos => x.cos(),
            Func::Tan => x.tan(),
            Func::Tanh => x.tanh(),
            Func::Sinh => x.sinh(),
            Func::Cosh => x.cosh(),
            Func::Atan => x.atan(),
            Func::Asin => x.asin(),
            Func::Acos => x.acos(),
            Func::Asinh => x.asinh(),
            Func::Acosh => x.acosh(),
            Func::Atanh => x.atanh(),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
}

impl BinOp {
    pub fn eval(self, a: f64, b: f64) -> f64 {
        match self {
            BinOp::Add => a + b,
            BinOp::Sub => a - b,
            BinOp::Mul => a * b,
            BinOp::Div => a / b,
            BinOp::Pow => a.powf(b),
        }
    }
}

/// A flat expression tree. The derivative stage turns these into a shared DAG.
#[derive(Debug, Clone, PartialEq)]
pub enum Expr {
    Const(f64),
    Var(VarId),
    /// The time derivative of a state.
    Der(VarId),
    Param(ParamId),
    /// The setpoint value of a variable, `ss(x)`, supplied by the controller.
    Setpoint(VarId),
    /// A control's value before the current one: in the previous element
    /// (point) of a horizon, and at the first element the control applied
    /// at the last sampling instant, a parameter of the NLP. `delta(u)` is
    /// `u − Previous(u)`: move suppression and rate limits.
    Previous(VarId),
    Neg(Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
    Call(Func, Box<Expr>),
    /// An expression used in several places, stored once: the `.nl` reader's
    /// defined variables (AMPL's common expressions), which may nest, so
    /// inlining them as copies could grow a model exponentially. Lowering
    /// into the DAG visits each shared expression once.
    Shared(std::sync::Arc<Expr>),
}

impl Expr {
    /// Calls `f` on every node, parents before children.
    pub fn visit(&self, f: &mut impl FnMut(&Expr)) {
        f(self);
        match self {
            Expr::Neg(a) | Expr::Call(_, a) => a.visit(f),
            Expr::Shared(a) => a.visit(f),
            Expr::Binary(_, a, b) => {
                a.visit(f);
                b.visit(f);
            }
            _ => {}
        }
    }

    /// Whether `delta()` appears anywhere in the expression.
    pub fn uses_previous(&self) -> bool {
        let mut found = false;
        self.visit(&mut |e| found |= matches!(e, Expr::Previous(_)));
        found
    }

    pub(crate) fn as_const(&self) -> Option<f64> {
        match self {
            Expr::Const(c) => Some(*c),
            _ => None,
        }
    }
}

#[derive(Debug, Clone)]
pub struct Equation {
    pub name: String,
    pub lhs: Expr,
    pub rhs: Expr,
    /// The solver works with the residual lhs − rhs times this.
    pub scale: Option<f64>,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct Cost {
    /// Flat name: `tracking`, or `col1.tracking` for a block's cost.
    pub name: String,
    pub terminal: bool,
    pub expr: Expr,
    pub span: Span,
}

/// `lo <= expr <= hi`; one of the bounds may be infinite.
#[derive(Debug, Clone)]
pub struct Constraint {
    pub name: String,
    pub expr: Expr,
    pub lo: f64,
    pub hi: f64,
    /// As for [`Var::soft`].
    pub soft: Option<Option<f64>>,
    /// The solver works with the constraint's expression times this.
    pub scale: Option<f64>,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct Objective {
    pub name: String,
    pub sense: Sense,
    pub expr: Expr,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct Model {
    pub name: String,
    pub description: Option<String>,
    /// The `model` line (or the file start), where model-wide problems are reported.
    pub span: Span,
    pub vars: Vec<Var>,
    pub params: Vec<Param>,
    pub equations: Vec<Equation>,
    pub costs: Vec<Cost>,
    pub constraints: Vec<Constraint>,
    pub objective: Option<Objective>,
    /// The model's default setpoint; scenarios may override it.
    pub setpoint: Option<SetpointSpec>,
    /// Where the model's setpoint is written (for messages about it).
    pub setpoint_span: Option<Span>,
    pub scenarios: Vec<Scenario>,
    /// The unit of time (`time_unit = "h"`), for plots and outputs.
    pub time_unit: Option<String>,
    /// The `--param` overrides it was compiled with, by flat name: a plant
    /// with other parameter values (`plant_params`) is compiled again with
    /// these and its own.
    pub overrides: Vec<(String, f64)>,
}

impl Model {
    pub fn var(&self, id: VarId) -> &Var {
        &self.vars[id.index()]
    }

    pub fn param(&self, id: ParamId) -> &Param {
        &self.params[id.index()]
    }

    pub fn count(&self, kind: VarKind) -> usize {
        self.vars.iter().filter(|v| v.kind == kind).count()
    }

    pub fn vars_of(&self, kind: VarKind) -> impl Iterator<Item = (VarId, &Var)> {
        self.vars
            .iter()
            .enumerate()
            .filter(move |(_, v)| v.kind == kind)
            .map(|(i, v)| (VarId(i as u32), v))
    }

    pub fn var_by_name(&self, name: &str) -> Option<VarId> {
        self.vars
            .iter()
            .position(|v| v.name == name)
            .map(|i| VarId(i as u32))
    }

    pub fn scenario_by_name(&self, name: &str) -> Option<&Scenario> {
        self.scenarios.iter().find(|s| s.name == name)
    }

    pub fn cost_by_name(&self, name: &str) -> Option<CostId> {
        self.costs
            .iter()
            .position(|c| c.name == name)
            .map(|i| CostId(i as u32))
    }

    /// Whether a cost or constraint uses `delta()`: its NLPs then carry the
    /// control applied at the last sampling instant.
    pub fn uses_moves(&self) -> bool {
        self.costs.iter().any(|c| c.expr.uses_previous())
            || self.constraints.iter().any(|c| c.expr.uses_previous())
    }

    /// A model with decision variables (`var`) and no dynamics is a plain NLP.
    pub fn is_static_nlp(&self) -> bool {
        self.count(VarKind::Decision) > 0
    }

    pub fn summary(&self) -> Summary {
        Summary {
            model: self.name.clone(),
            states: self.count(VarKind::State),
            algebraics: self.count(VarKind::Algebraic),
            controls: self.count(VarKind::Control),
            disturbances: self.count(VarKind::Disturbance),
            variables: self.count(VarKind::Decision),
            parameters: self.params.len(),
            equations: self.equations.len(),
            constraints: self.constraints.len(),
            costs: self.costs.iter().map(|c| c.name.clone()).collect(),
            scenarios: self.scenarios.iter().map(|s| s.name.clone()).collect(),
        }
    }
}

/// Sizes of a model, as `nmpcc check --json` prints them.
#[derive(Debug, Clone, Serialize, PartialEq, Eq)]
pub struct Summary {
    pub model: String,
    pub states: usize,
    pub algebraics: usize,
    pub controls: usize,
    pub disturbances: usize,
    /// Decision variables of a static NLP.
    pub variables: usize,
    pub parameters: usize,
    pub equations: usize,
    pub constraints: usize,
    pub costs: Vec<String>,
    pub scenarios: Vec<String>,
}
