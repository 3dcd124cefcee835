//! Resolution and flattening: parsed files to one flat [`Model`].
//!
//! Invariants:
//! - Every name is looked up lexically: index names, then the declarations of the
//!   current scope, then (from inside a block) the sets, parameters, functions and
//!   blocks of the file scope. Variables of an enclosing scope are never visible
//!   inside a block: a block sees the outside only through its `input`s.
//! - Sets and parameters are evaluated on demand, once, with cycle detection.
//! - Expansion is bounded: sets over [`MAX_SET`] elements, domains over
//!   [`MAX_DOMAIN`] tuples and models over [`MAX_WORK`] expanded nodes are errors,
//!   never an out-of-memory or a hang.
//! - Every error is pushed to `diags` before `Err(Reported)` is returned.

use crate::lang::ast::{self, *};
use crate::lang::diag::{closest, Diagnostic};
use crate::lang::source::{Sources, Span};
use crate::model::{self, Expr as FExpr, Func, Model, ParamId, VarId};
use std::collections::{HashMap, HashSet};
use std::fmt;
use std::rc::Rc;

mod domains;
mod driver;
mod eval;
mod lower;
mod params;
mod references;
mod scenarios;
mod sets;
mod variables;
pub(crate) use scenarios::ScenarioCx;

/// Largest set that may be expanded.
pub(crate) const MAX_SET: usize = 1_000_000;
/// Largest index domain (product of sets) that may be expanded.
pub(crate) const MAX_DOMAIN: usize = 2_000_000;
/// Budget of expansion work (expression nodes and domain tuples) for one model.
pub(crate) const MAX_WORK: u64 = 50_000_000;
/// Deepest nesting of user-function calls, cost references and block instances.
const MAX_DEPTH: usize = 64;

/// An error was reported in `diags`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Reported;
type R<T> = Result<T, Reported>;

/// An element of a set: an integer or a symbol.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) enum Elem {
    Int(i64),
    Sym(Rc<str>),
}

impl fmt::Display for Elem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Elem::Int(i) => write!(f, "{i}"),
            Elem::Sym(s) => write!(f, "{s}"),
        }
    }
}

/// A compile-time value.
#[derive(Debug, Clone)]
enum CVal {
    Num(f64),
    Sym(Rc<str>),
}

type SetVal = Rc<Vec<Elem>>;

/// An expanded domain: the set of each index position, and every index tuple that
/// passed the conditions with the environment that binds its names.
type Expansion = (Vec<SetVal>, Vec<(Vec<Elem>, Env)>);

#[derive(Clone)]
enum Local {
    Val(CVal),
    Expr(Rc<FExpr>),
}

/// Names bound by domains and function parameters, innermost last.
#[derive(Clone, Default)]
struct Env {
    binds: Vec<(Rc<str>, Local)>,
}

impl Env {
    fn get(&self, name: &str) -> Option<&Local> {
        self.binds
            .iter()
            .rev()
            .find(|(n, _)| &**n == name)
            .map(|(_, l)| l)
    }

    fn with(&self, name: &str, value: Local) -> Env {
        let mut e = self.clone();
        e.binds.push((Rc::from(name), value));
        e
    }
}

#[derive(Clone, Copy)]
enum Decl<'a> {
    Set(&'a SetDecl),
    Param(&'a ParamDecl),
    Var(&'a VarDecl),
    Input(&'a InputDecl),
    Function(&'a FunctionDecl),
    Block(&'a BlockDecl),
    Instance(&'a InstanceDecl),
    Cost(&'a CostDecl),
    Let(&'a CostDecl),
    /// A named objective (`minimize f = ...`), usable in constraints.
    Objective(&'a Ident, &'a ObjectiveDecl),
    Constraint(&'a ConstraintDecl),
    Equation(&'a Ident),
}

impl<'a> Decl<'a> {
    fn span(&self) -> Span {
        match self {
            Decl::Set(d) => d.name.span,
            Decl::Param(d) => d.name.span,
            Decl::Var(d) => d.name.span,
            Decl::Input(d) => d.name.span,
            Decl::Function(d) => d.name.span,
            Decl::Block(d) => d.name.span,
            Decl::Instance(d) => d.name.span,
            Decl::Cost(d) | Decl::Let(d) => d.name.span,
            Decl::Objective(name, _) => name.span,
            Decl::Constraint(d) => d.label.as_ref().map_or(d.span, |l| l.span),
            Decl::Equation(l) => l.span,
        }
    }

    fn what(&self) -> &'static str {
        match self {
            Decl::Set(_) => "a set",
            Decl::Param(_) => "a parameter",
            Decl::Var(v) => match v.kind {
                VarKind::State => "a state",
                VarKind::Algebraic | VarKind::Substituted => "an algebraic variable",
                VarKind::Control => "a control",
                VarKind::Disturbance => "a disturbance",
                VarKind::Decision => "a variable",
            },
            Decl::Input(_) => "an input",
            Decl::Function(_) => "a function",
            Decl::Block(_) => "a block",
            Decl::Instance(_) => "an instance",
            Decl::Cost(_) => "a cost",
            Decl::Let(_) => "a defined expression",
            Decl::Objective(..) => "an objective",
            Decl::Constraint(_) => "a constraint",
            Decl::Equation(_) => "an equation",
        }
    }

    /// Declarations of the file scope that a block body may use.
    fn visible_in_blocks(&self) -> bool {
        matches!(
            self,
            Decl::Set(_) | Decl::Param(_) | Decl::Function(_) | Decl::Block(_)
        )
    }
}

enum Cache<T> {
    InProgress,
    Done(T),
    Failed,
}

struct Family<T> {
    /// The set of each index position (for resolving symbols in indices).
    dims: Vec<SetVal>,
    elems: HashMap<Vec<Elem>, T>,
    span: Span,
}

struct Scope<'a> {
    /// `""` for the file scope, `"col1."` for an instance.
    prefix: String,
    /// The file scope, for instance scopes.
    parent: Option<usize>,
    /// Where this instance's arguments are evaluated.
    caller: Option<usize>,
    items: Vec<&'a Item>,
    decls: HashMap<String, Decl<'a>>,
    args: HashMap<String, &'a InstArg>,
    sets: HashMap<String, Cache<SetVal>>,
    params: HashMap<String, Cache<Rc<Family<ParamId>>>>,
    inputs: HashMap<String, Cache<Rc<Family<()>>>>,
    vars: HashMap<String, Rc<Family<VarId>>>,
    instances: HashMap<String, usize>,
}

impl<'a> Scope<'a> {
    fn new(prefix: String, parent: Option<usize>, caller: Option<usize>) -> Scope<'a> {
        Scope {
            prefix,
            parent,
            caller,
            items: Vec::new(),
            decls: HashMap::new(),
            args: HashMap::new(),
            sets: HashMap::new(),
            params: HashMap::new(),
            inputs: HashMap::new(),
            vars: HashMap::new(),
            instances: HashMap::new(),
        }
    }
}

/// How a reference resolved.
enum Target<'a> {
    Local(Local),
    Param(ParamId),
    Var(VarId),
    /// A cost, defined expression or objective of scope `.0`: its name and
    /// expression, inlined where used.
    Named(usize, &'a Ident, &'a ast::Expr),
    /// An input of instance scope `.0`: evaluate `arg.value` in the caller with `env`.
    Input(usize, &'a InstArg, Env),
}

/// What the resolver needs to know besides the files.
#[derive(Debug, Clone, Default)]
pub struct Options {
    /// `--param NAME=VALUE` overrides, by flat name (`NT`, `col1.NT`, `alpha[A]`).
    pub overrides: Vec<(String, f64)>,
}

/// The result of resolution: the model (when there was no error) and every
/// diagnostic, warnings included.
pub struct Resolved {
    pub model: Option<Model>,
    pub diags: Vec<Diagnostic>,
}

/// Flatten the items of a main file and its libraries (already loaded and parsed).
pub fn resolve(
    main: &ast::File,
    libraries: &[&ast::File],
    sources: &Sources,
    file_span: Span,
    opts: &Options,
) -> Resolved {
    let mut r = Resolver::new(file_span, opts, sources);
    r.run(main, libraries);
    let model = if crate::lang::diag::has_errors(&r.diags) {
        None
    } else {
        Some(r.model)
    };
    Resolved {
        model,
        diags: r.diags,
    }
}

struct Resolver<'a> {
    sources: &'a Sources,
    diags: Vec<Diagnostic>,
    scopes: Vec<Scope<'a>>,
    model: Model,
    work: u64,
    work_exceeded: bool,
    depth: usize,
    overrides: HashMap<String, (f64, bool)>,
    /// Every symbol of every literal set, for conditions like `j == A`.
    symbols: HashSet<Rc<str>>,
    /// Costs being inlined, for cycle detection.
    cost_stack: Vec<(usize, String)>,
    /// Unlabeled equations seen per scope and line, for unique names.
    equation_names: HashSet<String>,
    setpoint_used: Option<Span>,
    /// Named operating points (`point NAME = ...`).
    points: HashMap<String, &'a PointDecl>,
    /// Points read from files, by path: each file is read and checked once,
    /// however many scenarios name its point (so its warnings come once).
    point_files: HashMap<String, R<Vec<(VarId, f64)>>>,
}

/// A key as a table writes it: `A`, `(1, 2)`.
fn fmt_key(key: &[Elem]) -> String {
    match key {
        [one] => one.to_string(),
        _ => format!(
            "({})",
            key.iter()
                .map(|e| e.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// What a table is checked against: the keys of its declaration's domain.
struct TableShape<'k, 'n> {
    keys: &'k [&'k [Elem]],
    dims: usize,
    name: &'n Ident,
}

fn fmt_index(idx: &[Elem]) -> String {
    if idx.is_empty() {
        String::new()
    } else {
        let parts: Vec<String> = idx.iter().map(|e| e.to_string()).collect();
        format!("[{}]", parts.join(","))
    }
}

impl<'a> Resolver<'a> {
    fn new(file_span: Span, opts: &Options, sources: &'a Sources) -> Resolver<'a> {
        Resolver {
            sources,
            diags: Vec::new(),
            scopes: Vec::new(),
            model: Model {
                name: String::new(),
                description: None,
                span: file_span,
                vars: Vec::new(),
                params: Vec::new(),
                equations: Vec::new(),
                costs: Vec::new(),
                constraints: Vec::new(),
                objective: None,
                setpoint: None,
                setpoint_span: None,
                scenarios: Vec::new(),
                overrides: opts.overrides.clone(),
                time_unit: None,
            },
            work: 0,
            work_exceeded: false,
            depth: 0,
            overrides: opts
                .overrides
                .iter()
                .map(|(k, v)| (k.clone(), (*v, false)))
                .collect(),
            symbols: HashSet::new(),
            cost_stack: Vec::new(),
            equation_names: HashSet::new(),
            setpoint_used: None,
            points: HashMap::new(),
            point_files: HashMap::new(),
        }
    }

    fn err(&mut self, d: Diagnostic) -> Reported {
        self.diags.push(d);
        Reported
    }

    fn charge(&mut self, n: u64, span: Span) -> R<()> {
        self.work += n;
        if self.work > MAX_WORK {
            if !self.work_exceeded {
                self.work_exceeded = true;
                self.diags.push(
                    Diagnostic::error(span, "the model is too large to expand")
                        .with_label("expansion budget exceeded here")
                        .with_hint(format!(
                            "nmpcc expands at most {MAX_WORK} expression nodes and index tuples; check set sizes and nested sums"
                        )),
                );
            }
            return Err(Reported);
        }
        Ok(())
    }
}

/// The sum of terms as a balanced tree, so that sums over large sets stay shallow
/// for every later stage that recurses over expressions.
fn balanced_sum(mut terms: Vec<FExpr>) -> FExpr {
    if terms.is_empty() {
        return FExpr::Const(0.0);
    }
    while terms.len() > 1 {
        let mut next = Vec::with_capacity(terms.len().div_ceil(2));
        let mut it = terms.into_iter();
        while let Some(a) = it.next() {
            next.push(match it.next() {
                Some(b) => FExpr::Binary(model::BinOp::Add, Box::new(a), Box::new(b)),
                None => a,
            });
        }
        terms = next;
    }
    terms.pop().unwrap_or(FExpr::Const(0.0))
}

fn elem_to_cval(e: &Elem) -> CVal {
    match e {
        Elem::Int(i) => CVal::Num(*i as f64),
        Elem::Sym(s) => CVal::Sym(s.clone()),
    }
}

fn to_fop(op: BinOp) -> model::BinOp {
    match op {
        BinOp::Add => model::BinOp::Add,
        BinOp::Sub => model::BinOp::Sub,
        BinOp::Mul => model::BinOp::Mul,
        BinOp::Div => model::BinOp::Div,
        BinOp::Pow => model::BinOp::Pow,
    }
}

fn article_kind(kind: VarKind) -> &'static str {
    match kind {
        VarKind::State => "the state",
        VarKind::Algebraic | VarKind::Substituted => "the algebraic variable",
        VarKind::Control => "the control",
        VarKind::Disturbance => "the disturbance",
        VarKind::Decision => "the variable",
    }
}

/// Whether a set expression mentions an index name bound after `outer`.
fn set_depends_on_locals(s: &SetExpr, inner: &Env, outer: &Env) -> bool {
    let mut names = Vec::new();
    collect_set_names(s, &mut names);
    names
        .iter()
        .any(|n| inner.get(&n.name).is_some() && outer.get(&n.name).is_none())
}

fn collect_set_names<'e>(s: &'e SetExpr, out: &mut Vec<&'e Ident>) {
    match s {
        SetExpr::Range(a, b, _) => {
            collect_free_names(a, out);
            collect_free_names(b, out);
        }
        SetExpr::Op(a, _, b, _) => {
            collect_set_names(a, out);
            collect_set_names(b, out);
        }
        SetExpr::Name(_) | SetExpr::List(..) => {}
    }
}

/// Names an expression refers to by their first segment (over-approximate: index
/// names bound inside sums are included too).
fn collect_free_names<'e>(e: &'e ast::Expr, out: &mut Vec<&'e Ident>) {
    match &e.kind {
        ExprKind::Number(_) | ExprKind::Inf => {}
        ExprKind::Ref(r) | ExprKind::Der(r) => {
            out.push(&r.segments[0].name);
            for s in &r.segments {
                for i in s.index.iter().flatten() {
                    collect_free_names(i, out);
                }
            }
        }
        ExprKind::Call { args, .. } => {
            for a in args {
                if let CallValue::Expr(x) = &a.value {
                    collect_free_names(x, out);
                }
            }
        }
        ExprKind::Neg(a) => collect_free_names(a, out),
        ExprKind::Binary(_, a, b) => {
            collect_free_names(a, out);
            collect_free_names(b, out);
        }
        ExprKind::Sum { body, domain } => {
            let bound: Vec<&str> = domain
                .items
                .iter()
                .filter_map(|i| match i {
                    DomainItem::Bind { name: Some(n), .. } => Some(n.name.as_str()),
                    _ => None,
                })
                .collect();
            let mut inner = Vec::new();
            collect_free_names(body, &mut inner);
            out.extend(
                inner
                    .into_iter()
                    .filter(|n| !bound.contains(&n.name.as_str())),
            );
        }
        ExprKind::If {
            then, otherwise, ..
        } => {
            collect_free_names(then, out);
            collect_free_names(otherwise, out);
        }
    }
}
