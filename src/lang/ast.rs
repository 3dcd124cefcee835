//! The syntax tree of one `.nmpc` file, as written: nothing is resolved here.
//!
//! Invariant: every node carries the [`Span`] of the text it came from, so that any
//! later stage can point a user at the line that caused a problem.

use crate::lang::source::Span;
pub use crate::model::{Sense, VarKind};

#[derive(Debug, Clone)]
pub struct Ident {
    pub name: String,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct File {
    pub items: Vec<Item>,
}

// Items are built once per file and walked a few times; their size is irrelevant.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum Item {
    Model(ModelDecl),
    Use(UseDecl),
    Set(SetDecl),
    Param(ParamDecl),
    Var(VarDecl),
    Input(InputDecl),
    Function(FunctionDecl),
    Block(BlockDecl),
    Instance(InstanceDecl),
    Equation(EquationDecl),
    Cost(CostDecl),
    /// `let NAME = expr`: a defined expression (terminal is false).
    Let(CostDecl),
    Constraint(ConstraintDecl),
    Objective(ObjectiveDecl),
    Setpoint(SetpointDecl),
    Point(PointDecl),
    Scenario(ScenarioDecl),
    /// `time_unit = "h"`.
    TimeUnit(String, Span),
}

impl Item {
    pub fn span(&self) -> Span {
        match self {
            Item::Model(d) => d.span,
            Item::Use(d) => d.span,
            Item::Set(d) => d.span,
            Item::Param(d) => d.span,
            Item::Var(d) => d.span,
            Item::Input(d) => d.span,
            Item::Function(d) => d.span,
            Item::Block(d) => d.span,
            Item::Instance(d) => d.span,
            Item::Equation(d) => d.span,
            Item::Cost(d) | Item::Let(d) => d.span,
            Item::Constraint(d) => d.span,
            Item::Objective(d) => d.span,
            Item::Setpoint(d) => d.span,
            Item::Point(d) => d.span,
            Item::Scenario(d) => d.span,
            Item::TimeUnit(_, span) => *span,
        }
    }
}

#[derive(Debug, Clone)]
pub struct ModelDecl {
    pub name: Ident,
    pub description: Option<String>,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct UseDecl {
    pub path: String,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct SetDecl {
    pub name: Ident,
    pub value: SetExpr,
    pub span: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SetOp {
    Diff,
    Union,
    Inter,
}

#[derive(Debug, Clone)]
pub enum SetExpr {
    Range(Box<Expr>, Box<Expr>, Span),
    List(Vec<SetElemLit>, Span),
    Name(Ident),
    Op(Box<SetExpr>, SetOp, Box<SetExpr>, Span),
}

impl SetExpr {
    pub fn span(&self) -> Span {
        match self {
            SetExpr::Range(_, _, s) | SetExpr::List(_, s) | SetExpr::Op(_, _, _, s) => *s,
            SetExpr::Name(i) => i.span,
        }
    }
}

#[derive(Debug, Clone)]
pub enum SetElemLit {
    Int(i64, Span),
    Sym(Ident),
}

impl SetElemLit {
    pub fn span(&self) -> Span {
        match self {
            SetElemLit::Int(_, s) => *s,
            SetElemLit::Sym(i) => i.span,
        }
    }
}

/// `[i in TRAY, j in COMP, i != NF]`, a `for` clause, or the braces of a `sum`.
#[derive(Debug, Clone)]
pub struct Domain {
    pub items: Vec<DomainItem>,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub enum DomainItem {
    /// `i in SET`, or an anonymous `SET` (name `None`) in a declaration.
    Bind {
        name: Option<Ident>,
        set: SetExpr,
    },
    Cond(Cond),
}

#[derive(Debug, Clone)]
pub struct ParamDecl {
    pub name: Ident,
    pub domain: Option<Domain>,
    pub value: Value,
    pub span: Span,
}

/// The value of a (possibly indexed) declaration.
#[derive(Debug, Clone)]
pub enum Value {
    Expr(Expr),
    Table(Vec<TableEntry>, Span),
}

impl Value {
    pub fn span(&self) -> Span {
        match self {
            Value::Expr(e) => e.span,
            Value::Table(_, s) => *s,
        }
    }
}

#[derive(Debug, Clone)]
pub struct TableEntry {
    /// The indices this entry fixes (none: the next index, in order; one or
    /// more: `A:` or `(1, 2):`).
    pub key: Vec<SetElemLit>,
    pub value: TableValue,
}

/// A table entry's value: a number, or a nested table for the remaining
/// indices (`[[1, 2], [3, 4]]`, `[A: [1, 2], B: [3, 4]]`).
#[derive(Debug, Clone)]
pub enum TableValue {
    Expr(Expr),
    Table(Vec<TableEntry>, Span),
}

impl TableValue {
    pub fn span(&self) -> Span {
        match self {
            TableValue::Expr(e) => e.span,
            TableValue::Table(_, s) => *s,
        }
    }
}

#[derive(Debug, Clone)]
pub struct Bounds {
    pub lo: Expr,
    pub hi: Expr,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct Soft {
    pub penalty: Option<Expr>,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct VarDecl {
    pub kind: VarKind,
    pub name: Ident,
    pub domain: Option<Domain>,
    pub bounds: Option<Bounds>,
    pub init: Option<Value>,
    pub soft: Option<Soft>,
    pub unit: Option<String>,
    /// `scale FACTOR`: the solver works with the variable times it.
    pub scale: Option<Expr>,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct InputDecl {
    pub name: Ident,
    pub domain: Option<Domain>,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct FunctionDecl {
    pub name: Ident,
    pub params: Vec<Ident>,
    pub body: Expr,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct BlockDecl {
    pub name: Ident,
    pub items: Vec<Item>,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct InstanceDecl {
    pub name: Ident,
    pub block: Ident,
    pub args: Vec<InstArg>,
    pub span: Span,
}

/// `F = col1.B` or `zF[j] = col1.x[1, j]` in an instance's argument list.
#[derive(Debug, Clone)]
pub struct InstArg {
    pub name: Ident,
    pub indices: Vec<Ident>,
    pub value: Expr,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct EquationDecl {
    pub label: Option<Ident>,
    pub lhs: Expr,
    pub rhs: Expr,
    pub scale: Option<Expr>,
    pub domain: Option<Domain>,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct CostDecl {
    pub name: Ident,
    pub terminal: bool,
    pub expr: Expr,
    pub span: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RelOp {
    Eq,
    Ne,
    Le,
    Ge,
    Lt,
    Gt,
}

impl RelOp {
    pub fn symbol(self) -> &'static str {
        match self {
            RelOp::Eq => "==",
            RelOp::Ne => "!=",
            RelOp::Le => "<=",
            RelOp::Ge => ">=",
            RelOp::Lt => "<",
            RelOp::Gt => ">",
        }
    }
}

#[derive(Debug, Clone)]
pub struct ConstraintDecl {
    pub label: Option<Ident>,
    /// Two or three expressions joined by `ops`: `a >= b` or `lo <= e <= hi`.
    pub parts: Vec<Expr>,
    pub ops: Vec<(RelOp, Span)>,
    pub soft: Option<Soft>,
    pub scale: Option<Expr>,
    pub domain: Option<Domain>,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct ObjectiveDecl {
    pub sense: Sense,
    pub name: Option<Ident>,
    pub expr: Expr,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct SetpointDecl {
    pub value: SValue,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct PointDecl {
    pub name: Ident,
    pub value: SValue,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct ScenarioDecl {
    pub name: Ident,
    pub extends: Option<Ident>,
    pub description: Option<String>,
    pub settings: Vec<Setting>,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct Setting {
    pub key: Ident,
    pub at: Option<Expr>,
    pub value: SValue,
    pub span: Span,
}

/// A scenario value: an expression (numbers, names, calls with named arguments),
/// a map `{x1 = 40, x2 = 0}` or a list `[...]`.
#[derive(Debug, Clone)]
pub enum SValue {
    Expr(Expr),
    Map(Vec<(Expr, SValue)>, Span),
    List(Vec<SValue>, Span),
    /// A quoted text (solver options' word values such as "gradient-based").
    Text(String, Span),
}

impl SValue {
    pub fn span(&self) -> Span {
        match self {
            SValue::Expr(e) => e.span,
            SValue::Map(_, s) | SValue::List(_, s) | SValue::Text(_, s) => *s,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
}

#[derive(Debug, Clone)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub enum ExprKind {
    Number(f64),
    Inf,
    Ref(Reference),
    Der(Reference),
    Call {
        name: Ident,
        args: Vec<CallArg>,
    },
    Neg(Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
    Sum {
        domain: Domain,
        body: Box<Expr>,
    },
    If {
        cond: Box<Cond>,
        then: Box<Expr>,
        otherwise: Box<Expr>,
    },
}

/// `col1.x[1, j]`: segments separated by dots, each with an optional index list.
#[derive(Debug, Clone)]
pub struct Reference {
    pub segments: Vec<Segment>,
}

impl Reference {
    /// The single name of a one-segment reference without an index, if it is one.
    pub(crate) fn bare_name(&self) -> Option<&Ident> {
        match self.segments.as_slice() {
            [seg] if seg.index.is_none() => Some(&seg.name),
            _ => None,
        }
    }
}

#[derive(Debug, Clone)]
pub struct Segment {
    pub name: Ident,
    pub index: Option<Vec<Expr>>,
}

#[derive(Debug, Clone)]
pub struct CallArg {
    pub name: Option<Ident>,
    pub value: CallValue,
}

#[derive(Debug, Clone)]
pub enum CallValue {
    Expr(Expr),
    Map(Vec<(Expr, SValue)>, Span),
}

#[derive(Debug, Clone)]
pub enum Cond {
    Or(Vec<Cond>),
    And(Vec<Cond>),
    Not(Box<Cond>),
    Cmp(Box<Expr>, RelOp, Box<Expr>, Span),
}
