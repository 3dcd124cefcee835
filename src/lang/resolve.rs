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

/// Largest set that may be expanded.
pub const MAX_SET: usize = 1_000_000;
/// Largest index domain (product of sets) that may be expanded.
pub const MAX_DOMAIN: usize = 2_000_000;
/// Budget of expansion work (expression nodes and domain tuples) for one model.
pub const MAX_WORK: u64 = 50_000_000;
/// Deepest nesting of user-function calls, cost references and block instances.
const MAX_DEPTH: usize = 64;

/// An error was reported in `diags`.
#[derive(Debug, Clone, Copy)]
pub struct Reported;
type R<T> = Result<T, Reported>;

/// An element of a set: an integer or a symbol.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Elem {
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
            Decl::Cost(d) => d.name.span,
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
    Cost(usize, &'a CostDecl),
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

    // ------------------------------------------------------------ driver

    fn run(&mut self, main: &'a ast::File, libraries: &[&'a ast::File]) {
        self.scopes.push(Scope::new(String::new(), None, None));
        let mut model_decl: Option<&'a ModelDecl> = None;
        for lib in libraries {
            for item in &lib.items {
                match item {
                    Item::Set(_) | Item::Param(_) | Item::Function(_) | Item::Block(_) => {
                        self.scopes[0].items.push(item);
                    }
                    Item::Use(_) => {}
                    other => {
                        self.diags.push(
                            Diagnostic::error(other.span(), "a library file may only declare blocks, functions, sets and parameters")
                                .with_hint("move this declaration into the model file that uses the library"),
                        );
                    }
                }
            }
        }
        for item in &main.items {
            match item {
                Item::Model(m) => {
                    if let Some(prev) = model_decl {
                        self.diags.push(
                            Diagnostic::error(m.span, "a file declares one model")
                                .with_note(prev.span, "the model is declared here"),
                        );
                    } else {
                        model_decl = Some(m);
                    }
                }
                Item::Use(_) => {}
                _ => self.scopes[0].items.push(item),
            }
        }
        match model_decl {
            Some(m) => {
                self.model.name = m.name.name.clone();
                self.model.description = m.description.clone();
                self.model.span = m.span;
            }
            None => {
                self.diags.push(
                    Diagnostic::error(self.model.span, "the file declares no model")
                        .with_label("expected `model NAME \"description\"`")
                        .with_hint(
                            "start the file with a line like `model my_reactor \"what it is\"`",
                        ),
                );
            }
        }
        self.collect_decls(0);
        self.collect_symbols();
        // Instances first (so member references resolve), then variables, then the
        // rest; each pass walks scopes in source order, instances where they stand.
        let mut stack = Vec::new();
        self.build_instances(0, &mut stack);
        self.declare_vars(0);
        self.lower_items(0);
        self.finish_global();
        for (name, (_, used)) in &self.overrides {
            if !used {
                let span = self.model.span;
                let candidates: Vec<String> =
                    self.model.params.iter().map(|p| p.name.clone()).collect();
                let mut d = Diagnostic::error(
                    span,
                    format!("--param {name}: the model has no parameter `{name}`"),
                )
                .with_label("in this model");
                if let Some(c) = closest(name, candidates.iter().map(String::as_str)) {
                    d = d.with_hint(format!("did you mean `{c}`?"));
                }
                self.diags.push(d);
            }
        }
    }

    fn collect_decls(&mut self, scope: usize) {
        let items = self.scopes[scope].items.clone();
        for item in items {
            let (name, decl) = match item {
                Item::Set(d) => (&d.name, Decl::Set(d)),
                Item::Param(d) => (&d.name, Decl::Param(d)),
                Item::Var(d) => (&d.name, Decl::Var(d)),
                Item::Input(d) => (&d.name, Decl::Input(d)),
                Item::Function(d) => (&d.name, Decl::Function(d)),
                Item::Block(d) => (&d.name, Decl::Block(d)),
                Item::Instance(d) => (&d.name, Decl::Instance(d)),
                Item::Cost(d) => (&d.name, Decl::Cost(d)),
                Item::Constraint(ConstraintDecl { label: Some(l), .. }) => {
                    let Item::Constraint(c) = item else { continue };
                    (l, Decl::Constraint(c))
                }
                Item::Equation(EquationDecl { label: Some(l), .. }) => (l, Decl::Equation(l)),
                _ => continue,
            };
            if let Some(prev) = self.scopes[scope].decls.get(&name.name) {
                let prev_span = prev.span();
                let what = prev.what();
                self.diags.push(
                    Diagnostic::error(name.span, format!("`{}` is declared twice", name.name))
                        .with_label("second declaration")
                        .with_note(prev_span, format!("first declared here, as {what}"))
                        .with_hint("rename one of them"),
                );
                continue;
            }
            if scope == 0 && Func::from_name(&name.name).is_some() || name.name == "ss" {
                self.diags.push(
                    Diagnostic::error(name.span, format!("`{}` is a built-in function", name.name))
                        .with_hint("choose another name"),
                );
                continue;
            }
            self.scopes[scope].decls.insert(name.name.clone(), decl);
        }
    }

    fn collect_symbols(&mut self) {
        fn walk(items: &[Item], out: &mut HashSet<Rc<str>>) {
            for item in items {
                match item {
                    Item::Set(s) => walk_set(&s.value, out),
                    Item::Block(b) => walk(&b.items, out),
                    _ => {}
                }
            }
        }
        fn walk_set(s: &SetExpr, out: &mut HashSet<Rc<str>>) {
            match s {
                SetExpr::List(elems, _) => {
                    for e in elems {
                        if let SetElemLit::Sym(i) = e {
                            out.insert(Rc::from(i.name.as_str()));
                        }
                    }
                }
                SetExpr::Op(a, _, b, _) => {
                    walk_set(a, out);
                    walk_set(b, out);
                }
                _ => {}
            }
        }
        let mut out = HashSet::new();
        for item in &self.scopes[0].items {
            match item {
                Item::Set(s) => walk_set(&s.value, &mut out),
                Item::Block(b) => walk(&b.items, &mut out),
                _ => {}
            }
        }
        self.symbols = out;
    }

    fn build_instances(&mut self, scope: usize, stack: &mut Vec<&'a str>) {
        let items = self.scopes[scope].items.clone();
        for item in items {
            let Item::Instance(inst) = item else { continue };
            let Some(block) = self.find_block(scope, &inst.block) else {
                continue;
            };
            if stack.contains(&block.name.name.as_str()) || stack.len() >= MAX_DEPTH {
                self.diags.push(
                    Diagnostic::error(
                        inst.span,
                        format!("block `{}` instantiates itself", block.name.name),
                    )
                    .with_label("recursive instance")
                    .with_hint("a block may contain instances of other blocks, not of itself"),
                );
                continue;
            }
            let prefix = format!("{}{}.", self.scopes[scope].prefix, inst.name.name);
            let child = self.scopes.len();
            let mut sc = Scope::new(prefix, Some(0), Some(scope));
            sc.items = block.items.iter().collect();
            self.scopes.push(sc);
            self.scopes[scope]
                .instances
                .insert(inst.name.name.clone(), child);
            self.collect_decls(child);
            self.bind_args(child, inst, block);
            stack.push(&block.name.name);
            self.build_instances(child, stack);
            stack.pop();
        }
    }

    fn find_block(&mut self, scope: usize, name: &Ident) -> Option<&'a BlockDecl> {
        match self.lookup(scope, &name.name) {
            Some((_, Decl::Block(b))) => Some(b),
            Some((_, other)) => {
                let what = other.what();
                self.diags.push(
                    Diagnostic::error(name.span, format!("`{}` is {what}, not a block", name.name))
                        .with_note(other.span(), "declared here"),
                );
                None
            }
            None => {
                let blocks: Vec<String> = self.scopes[0]
                    .decls
                    .iter()
                    .filter(|(_, d)| matches!(d, Decl::Block(_)))
                    .map(|(n, _)| n.clone())
                    .collect();
                let mut d = Diagnostic::error(name.span, format!("no block named `{}`", name.name))
                    .with_label("not declared");
                if let Some(c) = closest(&name.name, blocks.iter().map(String::as_str)) {
                    d = d.with_hint(format!("did you mean `{c}`?"));
                } else {
                    d = d.with_hint(
                        "declare it with `block NAME { ... }`, or `use` the file that does",
                    );
                }
                self.diags.push(d);
                None
            }
        }
    }

    fn bind_args(&mut self, child: usize, inst: &'a InstanceDecl, block: &'a BlockDecl) {
        for arg in &inst.args {
            let target = self.scopes[child].decls.get(&arg.name.name).copied();
            match target {
                Some(Decl::Input(input)) => {
                    let dims = input.domain.as_ref().map_or(0, |d| d.items.len());
                    if arg.indices.len() != dims {
                        self.diags.push(
                            Diagnostic::error(
                                arg.span,
                                format!(
                                    "input `{}` has {dims} index(es), the argument names {}",
                                    arg.name.name,
                                    arg.indices.len()
                                ),
                            )
                            .with_note(input.span, "input declared here")
                            .with_hint(if dims == 0 {
                                format!("write `{} = ...`", arg.name.name)
                            } else {
                                format!(
                                    "write `{}[{}] = ...`",
                                    arg.name.name,
                                    vec!["j"; dims].join(", ")
                                )
                            }),
                        );
                        continue;
                    }
                }
                Some(Decl::Param(p)) => {
                    if !arg.indices.is_empty() && p.domain.is_none() {
                        self.diags.push(
                            Diagnostic::error(
                                arg.span,
                                format!("parameter `{}` is not indexed", arg.name.name),
                            )
                            .with_note(p.span, "declared here"),
                        );
                        continue;
                    }
                }
                Some(other) => {
                    let what = other.what();
                    self.diags.push(
                        Diagnostic::error(
                            arg.name.span,
                            format!(
                            "`{}` is {what} of block `{}`; only inputs and parameters can be given",
                            arg.name.name, block.name.name
                        ),
                        )
                        .with_note(other.span(), "declared here"),
                    );
                    continue;
                }
                None => {
                    let names: Vec<String> = self.scopes[child]
                        .decls
                        .iter()
                        .filter(|(_, d)| matches!(d, Decl::Input(_) | Decl::Param(_)))
                        .map(|(n, _)| n.clone())
                        .collect();
                    let mut d = Diagnostic::error(
                        arg.name.span,
                        format!(
                            "block `{}` has no input or parameter `{}`",
                            block.name.name, arg.name.name
                        ),
                    )
                    .with_note(block.name.span, "block declared here");
                    if let Some(c) = closest(&arg.name.name, names.iter().map(String::as_str)) {
                        d = d.with_hint(format!("did you mean `{c}`?"));
                    }
                    self.diags.push(d);
                    continue;
                }
            }
            if self.scopes[child]
                .args
                .insert(arg.name.name.clone(), arg)
                .is_some()
            {
                self.diags.push(
                    Diagnostic::error(arg.span, format!("`{}` is given twice", arg.name.name))
                        .with_hint("give each input once"),
                );
            }
        }
        let missing: Vec<&'a InputDecl> = block
            .items
            .iter()
            .filter_map(|i| match i {
                Item::Input(d) if !self.scopes[child].args.contains_key(&d.name.name) => Some(d),
                _ => None,
            })
            .collect();
        for input in missing {
            self.diags.push(
                Diagnostic::error(
                    inst.span,
                    format!(
                        "instance `{}` does not give input `{}` of block `{}`",
                        inst.name.name, input.name.name, block.name.name
                    ),
                )
                .with_note(input.span, "input declared here")
                .with_hint(format!(
                    "add `{} = ...` to the argument list",
                    input.name.name
                )),
            );
        }
    }

    /// Own declarations first, then those of the file scope that are visible.
    fn lookup(&self, scope: usize, name: &str) -> Option<(usize, Decl<'a>)> {
        if let Some(d) = self.scopes[scope].decls.get(name) {
            return Some((scope, *d));
        }
        let parent = self.scopes[scope].parent?;
        match self.scopes[parent].decls.get(name) {
            Some(d) if d.visible_in_blocks() => Some((parent, *d)),
            _ => None,
        }
    }

    fn undefined(&mut self, scope: usize, env: &Env, name: &Ident) -> Reported {
        let mut candidates: Vec<String> = self.scopes[scope].decls.keys().cloned().collect();
        if let Some(p) = self.scopes[scope].parent {
            candidates.extend(
                self.scopes[p]
                    .decls
                    .iter()
                    .filter(|(_, d)| d.visible_in_blocks())
                    .map(|(n, _)| n.clone()),
            );
        }
        candidates.extend(env.binds.iter().map(|(n, _)| n.to_string()));
        let mut d = Diagnostic::error(name.span, format!("`{}` is not declared", name.name))
            .with_label("undefined name");
        if let Some(p) = self.scopes[scope].parent {
            if let Some(outer) = self.scopes[p].decls.get(&name.name) {
                d = d
                    .with_note(
                        outer.span(),
                        format!(
                            "{} of the enclosing model, not visible inside a block",
                            outer.what()
                        ),
                    )
                    .with_hint(format!(
                        "declare `input {}` in the block and pass it in the instance's arguments",
                        name.name
                    ));
                return self.err(d);
            }
        }
        if let Some(c) = closest(&name.name, candidates.iter().map(String::as_str)) {
            d = d.with_hint(format!("did you mean `{c}`?"));
        }
        self.err(d)
    }

    // ------------------------------------------------------------ sets

    fn set_by_name(&mut self, scope: usize, env: &Env, name: &Ident) -> R<SetVal> {
        match self.lookup(scope, &name.name) {
            Some((s, Decl::Set(decl))) => self.set_value(s, decl),
            Some((_, other)) => {
                let what = other.what();
                Err(self.err(
                    Diagnostic::error(name.span, format!("`{}` is {what}, not a set", name.name))
                        .with_note(other.span(), "declared here"),
                ))
            }
            None => Err(self.undefined(scope, env, name)),
        }
    }

    fn set_value(&mut self, scope: usize, decl: &'a SetDecl) -> R<SetVal> {
        match self.scopes[scope].sets.get(&decl.name.name) {
            Some(Cache::Done(v)) => return Ok(v.clone()),
            Some(Cache::Failed) => return Err(Reported),
            Some(Cache::InProgress) => {
                return Err(self.err(
                    Diagnostic::error(
                        decl.name.span,
                        format!("set `{}` is defined in terms of itself", decl.name.name),
                    )
                    .with_hint("break the cycle"),
                ))
            }
            None => {}
        }
        self.scopes[scope]
            .sets
            .insert(decl.name.name.clone(), Cache::InProgress);
        let result = self.eval_set(scope, &Env::default(), &decl.value);
        let entry = match &result {
            Ok(v) => Cache::Done(v.clone()),
            Err(_) => Cache::Failed,
        };
        self.scopes[scope]
            .sets
            .insert(decl.name.name.clone(), entry);
        result
    }

    fn eval_set(&mut self, scope: usize, env: &Env, s: &'a SetExpr) -> R<SetVal> {
        match s {
            SetExpr::Range(lo, hi, span) => {
                let a = self.eval_int(scope, env, lo)?;
                let b = self.eval_int(scope, env, hi)?;
                let len = if b >= a {
                    (b as i128 - a as i128 + 1) as u128
                } else {
                    0
                };
                if len > MAX_SET as u128 {
                    return Err(self.err(
                        Diagnostic::error(
                            *span,
                            format!("the set {a}..{b} has {len} elements, too many to expand"),
                        )
                        .with_label("too large")
                        .with_hint(format!("sets may have at most {MAX_SET} elements")),
                    ));
                }
                self.charge(len as u64, *span)?;
                Ok(Rc::new((a..=b).map(Elem::Int).collect()))
            }
            SetExpr::List(elems, _) => {
                let mut out: Vec<Elem> = Vec::new();
                for e in elems {
                    let el = match e {
                        SetElemLit::Int(i, _) => Elem::Int(*i),
                        SetElemLit::Sym(id) => {
                            if id.name.chars().all(|c| c.is_ascii_digit()) {
                                return Err(self.err(
                                    Diagnostic::error(id.span, "integer set element too large")
                                        .with_hint("set elements are 64-bit integers or names"),
                                ));
                            }
                            Elem::Sym(Rc::from(id.name.as_str()))
                        }
                    };
                    if out.contains(&el) {
                        return Err(self.err(
                            Diagnostic::error(e.span(), format!("`{el}` appears twice in the set"))
                                .with_hint("list each element once"),
                        ));
                    }
                    out.push(el);
                }
                Ok(Rc::new(out))
            }
            SetExpr::Name(id) => self.set_by_name(scope, env, id),
            SetExpr::Op(a, op, b, _) => {
                let a = self.eval_set(scope, env, a)?;
                let b = self.eval_set(scope, env, b)?;
                let bset: HashSet<&Elem> = b.iter().collect();
                let out: Vec<Elem> = match op {
                    SetOp::Diff => a.iter().filter(|e| !bset.contains(e)).cloned().collect(),
                    SetOp::Inter => a.iter().filter(|e| bset.contains(e)).cloned().collect(),
                    SetOp::Union => {
                        let aset: HashSet<&Elem> = a.iter().collect();
                        a.iter()
                            .cloned()
                            .chain(b.iter().filter(|e| !aset.contains(e)).cloned())
                            .collect()
                    }
                };
                Ok(Rc::new(out))
            }
        }
    }

    // ------------------------------------------------------------ domains

    /// Expand a domain: every combination of its bindings that passes its
    /// conditions, as environments extending `env`, with the index tuple of each.
    fn expand(
        &mut self,
        scope: usize,
        env: &Env,
        items: &'a [DomainItem],
        span: Span,
    ) -> R<Expansion> {
        let mut dims = Vec::new();
        let mut rows: Vec<(Vec<Elem>, Env)> = vec![(Vec::new(), env.clone())];
        for item in items {
            match item {
                DomainItem::Bind { name, set } => {
                    let first_env = rows
                        .first()
                        .map(|(_, e)| e.clone())
                        .unwrap_or_else(|| env.clone());
                    // Sets that depend on earlier indices are evaluated per row.
                    let depends = set_depends_on_locals(set, &first_env, env);
                    let fixed = if depends {
                        None
                    } else {
                        Some(self.eval_set(scope, env, set)?)
                    };
                    if let Some(f) = &fixed {
                        let total = rows.len().saturating_mul(f.len());
                        if total > MAX_DOMAIN {
                            return Err(self.err(
                                Diagnostic::error(span, format!("this index domain has {total} combinations, too many to expand"))
                                    .with_label("too large")
                                    .with_hint(format!("a domain may have at most {MAX_DOMAIN} combinations")),
                            ));
                        }
                        dims.push(f.clone());
                    } else {
                        dims.push(Rc::new(Vec::new()));
                    }
                    if let Some(n) = name {
                        if env.get(&n.name).is_some()
                            || rows.first().is_some_and(|(_, e)| {
                                e.get(&n.name).is_some() && e.binds.len() > env.binds.len()
                            })
                        {
                            return Err(self.err(
                                Diagnostic::error(
                                    n.span,
                                    format!("index `{}` is already bound", n.name),
                                )
                                .with_hint("use a different index name"),
                            ));
                        }
                    }
                    let mut next = Vec::new();
                    for (tuple, e) in &rows {
                        let values = match &fixed {
                            Some(f) => f.clone(),
                            None => self.eval_set(scope, e, set)?,
                        };
                        self.charge(values.len() as u64, span)?;
                        for v in values.iter() {
                            let mut t = tuple.clone();
                            t.push(v.clone());
                            let e2 = match name {
                                Some(n) => e.with(&n.name, Local::Val(elem_to_cval(v))),
                                None => e.clone(),
                            };
                            next.push((t, e2));
                        }
                        if next.len() > MAX_DOMAIN {
                            return Err(self.err(
                                Diagnostic::error(
                                    span,
                                    "this index domain has too many combinations to expand",
                                )
                                .with_label("too large")
                                .with_hint(format!(
                                    "a domain may have at most {MAX_DOMAIN} combinations"
                                )),
                            ));
                        }
                    }
                    rows = next;
                }
                DomainItem::Cond(c) => {
                    let mut kept = Vec::with_capacity(rows.len());
                    for (t, e) in rows {
                        if self.eval_cond(scope, &e, c)? {
                            kept.push((t, e));
                        }
                    }
                    rows = kept;
                }
            }
        }
        Ok((dims, rows))
    }

    fn expand_opt(&mut self, scope: usize, domain: &'a Option<Domain>) -> R<Expansion> {
        match domain {
            Some(d) => self.expand(scope, &Env::default(), &d.items, d.span),
            None => Ok((Vec::new(), vec![(Vec::new(), Env::default())])),
        }
    }

    // ------------------------------------------------------------ compile-time evaluation

    fn eval_int(&mut self, scope: usize, env: &Env, e: &'a ast::Expr) -> R<i64> {
        let v = self.eval_num(scope, env, e)?;
        if v.fract() != 0.0 || !v.is_finite() || v.abs() > 9.0e15 {
            return Err(self.err(
                Diagnostic::error(e.span, format!("expected an integer, this is {v}"))
                    .with_label("not an integer")
                    .with_hint("set bounds and indices must be whole numbers"),
            ));
        }
        Ok(v as i64)
    }

    /// A `soft` clause's penalty: None without `soft`, Some(None) for the
    /// scenario's penalty. Zero is allowed and means "no bound in the dynamic
    /// NLP" (the steady-state problem still holds it); a negative penalty
    /// would pay for violations and make the NLP unbounded.
    fn soft_penalty(
        &mut self,
        scope: usize,
        env: &Env,
        soft: Option<&'a ast::Soft>,
    ) -> R<Option<Option<f64>>> {
        let Some(s) = soft else { return Ok(None) };
        let Some(p) = &s.penalty else {
            return Ok(Some(None));
        };
        let pen = self.eval_num(scope, env, p)?;
        if !(pen >= 0.0 && pen.is_finite()) {
            return Err(self.err(
                Diagnostic::error(
                    p.span,
                    format!("a soft penalty must be zero or positive and finite, this is {pen}"),
                )
                .with_label("bad penalty")
                .with_hint("write `soft RHO` with RHO > 0, or `soft 0` to hold the bound at steady state only"),
            ));
        }
        Ok(Some(Some(pen)))
    }

    /// A `scale FACTOR`: a positive, finite number.
    fn scale_factor(
        &mut self,
        scope: usize,
        env: &Env,
        e: Option<&'a ast::Expr>,
    ) -> R<Option<f64>> {
        let Some(e) = e else { return Ok(None) };
        let s = self.eval_num(scope, env, e)?;
        if !(s > 0.0 && s.is_finite()) {
            return Err(self.err(
                Diagnostic::error(
                    e.span,
                    format!("a scale factor must be positive and finite, this is {s}"),
                )
                .with_label("bad scale")
                .with_hint("`scale 1e-3` makes the solver see the quantity in thousands"),
            ));
        }
        Ok(Some(s))
    }

    fn eval_num(&mut self, scope: usize, env: &Env, e: &'a ast::Expr) -> R<f64> {
        match self.eval_const(scope, env, e)? {
            CVal::Num(v) => Ok(v),
            CVal::Sym(s) => Err(self.err(
                Diagnostic::error(e.span, format!("expected a number, found the symbol `{s}`"))
                    .with_label("a set element, not a number"),
            )),
        }
    }

    /// Evaluate an expression that must be known at compile time.
    fn eval_const(&mut self, scope: usize, env: &Env, e: &'a ast::Expr) -> R<CVal> {
        self.charge(1, e.span)?;
        match &e.kind {
            ExprKind::Number(v) => Ok(CVal::Num(*v)),
            ExprKind::Inf => Ok(CVal::Num(f64::INFINITY)),
            ExprKind::Neg(a) => Ok(CVal::Num(-self.eval_num(scope, env, a)?)),
            ExprKind::Binary(op, a, b) => {
                let x = self.eval_num(scope, env, a)?;
                let y = self.eval_num(scope, env, b)?;
                Ok(CVal::Num(to_fop(*op).eval(x, y)))
            }
            ExprKind::If { cond, then, otherwise } => {
                if self.eval_cond(scope, env, cond)? {
                    self.eval_const(scope, env, then)
                } else {
                    self.eval_const(scope, env, otherwise)
                }
            }
            ExprKind::Sum { domain, body } => {
                let (_, rows) = self.expand(scope, env, &domain.items, domain.span)?;
                let mut total = 0.0;
                for (_, e2) in rows {
                    total += self.eval_num(scope, &e2, body)?;
                }
                Ok(CVal::Num(total))
            }
            ExprKind::Der(_) => Err(self.err(
                Diagnostic::error(e.span, "a derivative is used where a value known at compile time is required")
                    .with_label("not a constant")
                    .with_hint("bounds, set sizes, indices, conditions and parameter values may use only numbers, parameters and index names"),
            )),
            ExprKind::Call { name, args } => self.eval_call_const(scope, env, e, name, args),
            ExprKind::Ref(r) => {
                if let Some(n) = r.bare_name() {
                    if let Some(l) = env.get(&n.name) {
                        return match l {
                            Local::Val(v) => Ok(v.clone()),
                            Local::Expr(fe) => match self.const_value(fe) {
                                Some(v) => Ok(CVal::Num(v)),
                                None => Err(self.not_constant(e.span, "this argument depends on variables")),
                            },
                        };
                    }
                    // In compile-time contexts a symbol wins over a variable of the
                    // same name (`j == B` compares with component B, not a flow B).
                    let is_param = matches!(self.lookup(scope, &n.name), Some((_, Decl::Param(_))));
                    if !is_param && self.symbols.contains(n.name.as_str()) {
                        return Ok(CVal::Sym(Rc::from(n.name.as_str())));
                    }
                }
                match self.resolve_ref(scope, env, r)? {
                    Target::Local(Local::Val(v)) => Ok(v),
                    Target::Local(Local::Expr(fe)) => match self.const_value(&fe) {
                        Some(v) => Ok(CVal::Num(v)),
                        None => Err(self.not_constant(e.span, "this depends on variables")),
                    },
                    Target::Param(p) => Ok(CVal::Num(self.model.params[p.index()].value)),
                    Target::Input(child, arg, aenv) => {
                        let caller = self.scopes[child].caller.unwrap_or(0);
                        self.eval_const(caller, &aenv, &arg.value)
                    }
                    Target::Var(v) => {
                        let var = &self.model.vars[v.index()];
                        let (name, kind, vspan) = (var.name.clone(), var.kind, var.span);
                        Err(self.err(
                            Diagnostic::error(e.span, format!(
                                "{} `{name}` is used where a value known at compile time is required",
                                article_kind(kind)
                            ))
                            .with_label("a variable, not a parameter")
                            .with_note(vspan, "declared here")
                            .with_hint("bounds, set sizes, indices, conditions and parameter values may use only numbers, parameters and index names"),
                        ))
                    }
                    Target::Cost(_, c) => Err(self.err(
                        Diagnostic::error(e.span, format!("cost `{}` is used where a value known at compile time is required", c.name.name))
                            .with_label("not a constant"),
                    )),
                }
            }
        }
    }

    fn not_constant(&mut self, span: Span, why: &str) -> Reported {
        self.err(
            Diagnostic::error(span, "a value known at compile time is required here")
                .with_label(why.to_string())
                .with_hint("bounds, set sizes, indices, conditions and parameter values may use only numbers, parameters and index names"),
        )
    }

    fn eval_call_const(
        &mut self,
        scope: usize,
        env: &Env,
        e: &'a ast::Expr,
        name: &'a Ident,
        args: &'a [CallArg],
    ) -> R<CVal> {
        let values = self.positional_args(scope, env, name, args)?;
        if let Some(f) = Func::from_name(&name.name) {
            self.check_arity(name, 1, values.len())?;
            let x = self.eval_num(scope, env, values[0])?;
            return Ok(CVal::Num(f.eval(x)));
        }
        if name.name == "ss" {
            return Err(self.not_constant(e.span, "a setpoint is known only to the controller"));
        }
        let func = self.user_function(scope, env, name)?;
        self.check_arity(name, func.params.len(), values.len())?;
        let mut fenv = Env::default();
        for (p, a) in func.params.iter().zip(values) {
            let v = self.eval_const(scope, env, a)?;
            fenv = fenv.with(&p.name, Local::Val(v));
        }
        self.enter(name.span)?;
        let r = self.eval_const(0, &fenv, &func.body);
        self.depth -= 1;
        r
    }

    fn enter(&mut self, span: Span) -> R<()> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            self.depth -= 1;
            return Err(self.err(
                Diagnostic::error(
                    span,
                    "functions or costs nest too deeply (do they call themselves?)",
                )
                .with_label("here")
                .with_hint(format!(
                    "nesting is limited to {MAX_DEPTH} levels; recursion is not supported"
                )),
            ));
        }
        Ok(())
    }

    fn positional_args(
        &mut self,
        _scope: usize,
        _env: &Env,
        name: &'a Ident,
        args: &'a [CallArg],
    ) -> R<Vec<&'a ast::Expr>> {
        let mut out = Vec::new();
        for a in args {
            if let Some(n) = &a.name {
                return Err(self.err(
                    Diagnostic::error(
                        n.span,
                        format!(
                            "named arguments are for scenario settings, not for `{}`",
                            name.name
                        ),
                    )
                    .with_hint("pass the arguments by position"),
                ));
            }
            match &a.value {
                CallValue::Expr(e) => out.push(e),
                CallValue::Map(_, span) => {
                    return Err(self.err(
                        Diagnostic::error(*span, "a `{...}` map is not an expression")
                            .with_hint("maps are for scenario settings"),
                    ))
                }
            }
        }
        Ok(out)
    }

    fn check_arity(&mut self, name: &Ident, want: usize, got: usize) -> R<()> {
        if want != got {
            return Err(self.err(
                Diagnostic::error(
                    name.span,
                    format!("`{}` takes {want} argument(s), {got} given", name.name),
                )
                .with_label("wrong number of arguments"),
            ));
        }
        Ok(())
    }

    fn user_function(&mut self, scope: usize, env: &Env, name: &'a Ident) -> R<&'a FunctionDecl> {
        match self.lookup(scope, &name.name) {
            Some((_, Decl::Function(f))) => Ok(f),
            Some((_, other)) => {
                let what = other.what();
                Err(self.err(
                    Diagnostic::error(
                        name.span,
                        format!("`{}` is {what}, not a function", name.name),
                    )
                    .with_note(other.span(), "declared here"),
                ))
            }
            None => {
                let mut candidates: Vec<String> =
                    Func::ALL.iter().map(|f| f.name().to_string()).collect();
                candidates.extend(
                    self.scopes[0]
                        .decls
                        .iter()
                        .filter(|(_, d)| matches!(d, Decl::Function(_)))
                        .map(|(n, _)| n.clone()),
                );
                let _ = env;
                let mut d =
                    Diagnostic::error(name.span, format!("no function named `{}`", name.name))
                        .with_label("unknown function");
                if let Some(c) = closest(&name.name, candidates.iter().map(String::as_str)) {
                    d = d.with_hint(format!("did you mean `{c}`?"));
                } else {
                    d = d.with_hint(format!(
                        "built-in functions: {}, ss; declare others with `function NAME(args) = expr`",
                        Func::ALL.iter().map(|f| f.name()).collect::<Vec<_>>().join(", ")
                    ));
                }
                Err(self.err(d))
            }
        }
    }

    fn eval_cond(&mut self, scope: usize, env: &Env, c: &'a Cond) -> R<bool> {
        match c {
            Cond::Or(parts) => {
                for p in parts {
                    if self.eval_cond(scope, env, p)? {
                        return Ok(true);
                    }
                }
                Ok(false)
            }
            Cond::And(parts) => {
                for p in parts {
                    if !self.eval_cond(scope, env, p)? {
                        return Ok(false);
                    }
                }
                Ok(true)
            }
            Cond::Not(p) => Ok(!self.eval_cond(scope, env, p)?),
            Cond::Cmp(a, op, b, span) => {
                let x = self.eval_const(scope, env, a)?;
                let y = self.eval_const(scope, env, b)?;
                match (x, y) {
                    (CVal::Num(x), CVal::Num(y)) => Ok(match op {
                        RelOp::Eq => x == y,
                        RelOp::Ne => x != y,
                        RelOp::Le => x <= y,
                        RelOp::Ge => x >= y,
                        RelOp::Lt => x < y,
                        RelOp::Gt => x > y,
                    }),
                    (CVal::Sym(x), CVal::Sym(y)) => match op {
                        RelOp::Eq => Ok(x == y),
                        RelOp::Ne => Ok(x != y),
                        _ => Err(self.err(
                            Diagnostic::error(
                                *span,
                                "symbols can only be compared with `==` and `!=`",
                            )
                            .with_label("ordering of symbols is undefined"),
                        )),
                    },
                    (CVal::Sym(_), CVal::Num(_)) | (CVal::Num(_), CVal::Sym(_)) => match op {
                        RelOp::Eq => Ok(false),
                        RelOp::Ne => Ok(true),
                        _ => Err(self.err(
                            Diagnostic::error(*span, "a symbol cannot be ordered against a number")
                                .with_label("symbol vs number"),
                        )),
                    },
                }
            }
        }
    }

    /// The value of a lowered expression that contains no variables.
    fn const_value(&self, e: &FExpr) -> Option<f64> {
        Some(match e {
            FExpr::Const(c) => *c,
            FExpr::Param(p) => self.model.params[p.index()].value,
            FExpr::Var(_) | FExpr::Der(_) | FExpr::Setpoint(_) => return None,
            FExpr::Neg(a) => -self.const_value(a)?,
            FExpr::Binary(op, a, b) => op.eval(self.const_value(a)?, self.const_value(b)?),
            FExpr::Call(f, a) => f.eval(self.const_value(a)?),
            FExpr::Shared(a) => self.const_value(a)?,
        })
    }

    // ------------------------------------------------------------ references

    fn resolve_ref(&mut self, scope: usize, env: &Env, r: &'a Reference) -> R<Target<'a>> {
        let segs = &r.segments;
        let first = &segs[0];
        if segs.len() == 1 {
            if let Some(l) = env.get(&first.name.name) {
                if let Some(idx) = &first.index {
                    return Err(self.err(
                        Diagnostic::error(
                            idx[0].span,
                            format!("index `{}` cannot be indexed", first.name.name),
                        )
                        .with_label("not an array"),
                    ));
                }
                return Ok(Target::Local(l.clone()));
            }
        }
        let mut target_scope = scope;
        for (k, seg) in segs.iter().enumerate() {
            let last = k + 1 == segs.len();
            let decl = if k == 0 {
                self.lookup(target_scope, &seg.name.name)
            } else {
                self.scopes[target_scope]
                    .decls
                    .get(&seg.name.name)
                    .map(|d| (target_scope, *d))
            };
            let Some((dscope, decl)) = decl else {
                if k == 0 {
                    return Err(self.undefined(scope, env, &seg.name));
                }
                let owner = segs[..k]
                    .iter()
                    .map(|s| s.name.name.as_str())
                    .collect::<Vec<_>>()
                    .join(".");
                let names: Vec<String> = self.scopes[target_scope].decls.keys().cloned().collect();
                let mut d = Diagnostic::error(
                    seg.name.span,
                    format!("instance `{owner}` has no member `{}`", seg.name.name),
                )
                .with_label("unknown member");
                if let Some(c) = closest(&seg.name.name, names.iter().map(String::as_str)) {
                    d = d.with_hint(format!("did you mean `{owner}.{c}`?"));
                }
                return Err(self.err(d));
            };
            if !last {
                match decl {
                    Decl::Instance(_) => {
                        if let Some(idx) = &seg.index {
                            return Err(self.err(
                                Diagnostic::error(
                                    idx[0].span,
                                    format!("instance `{}` is not indexed", seg.name.name),
                                )
                                .with_label("unexpected index"),
                            ));
                        }
                        match self.scopes[dscope].instances.get(&seg.name.name) {
                            Some(&child) => target_scope = child,
                            None => return Err(Reported),
                        }
                        continue;
                    }
                    other => {
                        let what = other.what();
                        return Err(self.err(
                            Diagnostic::error(
                                seg.name.span,
                                format!(
                                    "`{}` is {what}; only instances have members",
                                    seg.name.name
                                ),
                            )
                            .with_note(other.span(), "declared here"),
                        ));
                    }
                }
            }
            let index = seg.index.as_deref().unwrap_or(&[]);
            return match decl {
                Decl::Param(p) => {
                    let fam = self.param_family(dscope, p)?;
                    let key = self.eval_index(scope, env, &seg.name, index, &fam.dims, fam.span)?;
                    match fam.elems.get(&key) {
                        Some(id) => Ok(Target::Param(*id)),
                        None => Err(self.out_of_range(&seg.name, &key, index, fam.span)),
                    }
                }
                Decl::Var(_) => {
                    let Some(fam) = self.scopes[dscope].vars.get(&seg.name.name).cloned() else {
                        return Err(Reported);
                    };
                    let key = self.eval_index(scope, env, &seg.name, index, &fam.dims, fam.span)?;
                    match fam.elems.get(&key) {
                        Some(id) => Ok(Target::Var(*id)),
                        None => Err(self.out_of_range(&seg.name, &key, index, fam.span)),
                    }
                }
                Decl::Input(input) => {
                    let fam = self.input_family(dscope, input)?;
                    let key = self.eval_index(scope, env, &seg.name, index, &fam.dims, fam.span)?;
                    if !fam.elems.contains_key(&key) {
                        return Err(self.out_of_range(&seg.name, &key, index, fam.span));
                    }
                    let Some(arg) = self.scopes[dscope].args.get(&input.name.name).copied() else {
                        return Err(Reported);
                    };
                    let mut aenv = Env::default();
                    for (name, v) in arg.indices.iter().zip(&key) {
                        aenv = aenv.with(&name.name, Local::Val(elem_to_cval(v)));
                    }
                    Ok(Target::Input(dscope, arg, aenv))
                }
                Decl::Cost(c) => {
                    if let Some(idx) = &seg.index {
                        return Err(self.err(
                            Diagnostic::error(
                                idx[0].span,
                                format!("cost `{}` is not indexed", c.name.name),
                            )
                            .with_label("unexpected index"),
                        ));
                    }
                    Ok(Target::Cost(dscope, c))
                }
                other => {
                    let what = other.what();
                    Err(self.err(
                        Diagnostic::error(
                            seg.name.span,
                            format!("`{}` is {what} and has no value", seg.name.name),
                        )
                        .with_label("not a value")
                        .with_note(other.span(), "declared here"),
                    ))
                }
            };
        }
        Err(Reported)
    }

    fn out_of_range(
        &mut self,
        name: &Ident,
        key: &[Elem],
        index: &[ast::Expr],
        decl: Span,
    ) -> Reported {
        let span = index
            .first()
            .map(|f| f.span.to(index.last().map_or(f.span, |l| l.span)))
            .unwrap_or(name.span);
        self.err(
            Diagnostic::error(
                span,
                format!(
                    "index out of range: `{}{}` does not exist",
                    name.name,
                    fmt_index(key)
                ),
            )
            .with_label("out of range")
            .with_note(decl, "declared here")
            .with_hint("check the index against the declared sets and conditions"),
        )
    }

    fn eval_index(
        &mut self,
        scope: usize,
        env: &Env,
        name: &Ident,
        index: &'a [ast::Expr],
        dims: &[SetVal],
        decl: Span,
    ) -> R<Vec<Elem>> {
        if index.len() != dims.len() {
            let span = index.first().map_or(name.span, |f| {
                f.span.to(index.last().map_or(f.span, |l| l.span))
            });
            let msg = if dims.is_empty() {
                format!(
                    "`{}` is not indexed, but {} index(es) are given",
                    name.name,
                    index.len()
                )
            } else {
                format!(
                    "`{}` has {} index(es), {} given",
                    name.name,
                    dims.len(),
                    index.len()
                )
            };
            return Err(self.err(
                Diagnostic::error(name.span.to(span), msg)
                    .with_label("wrong number of indices")
                    .with_note(decl, "declared here"),
            ));
        }
        let mut key = Vec::with_capacity(index.len());
        for (e, dim) in index.iter().zip(dims) {
            if let ExprKind::Ref(r) = &e.kind {
                if let Some(n) = r.bare_name() {
                    if env.get(&n.name).is_none()
                        && dim
                            .iter()
                            .any(|el| matches!(el, Elem::Sym(s) if **s == *n.name))
                    {
                        key.push(Elem::Sym(Rc::from(n.name.as_str())));
                        continue;
                    }
                }
            }
            match self.eval_const(scope, env, e)? {
                CVal::Sym(s) => key.push(Elem::Sym(s)),
                CVal::Num(v) => {
                    if v.fract() != 0.0 || !v.is_finite() || v.abs() > 9.0e15 {
                        return Err(self.err(
                            Diagnostic::error(
                                e.span,
                                format!("an index must be a whole number, this is {v}"),
                            )
                            .with_label("not an integer"),
                        ));
                    }
                    key.push(Elem::Int(v as i64));
                }
            }
        }
        Ok(key)
    }

    // ------------------------------------------------------------ parameters and inputs

    fn param_family(&mut self, scope: usize, decl: &'a ParamDecl) -> R<Rc<Family<ParamId>>> {
        let name = &decl.name.name;
        match self.scopes[scope].params.get(name) {
            Some(Cache::Done(f)) => return Ok(f.clone()),
            Some(Cache::Failed) => return Err(Reported),
            Some(Cache::InProgress) => {
                return Err(self.err(
                    Diagnostic::error(
                        decl.name.span,
                        format!("parameter `{name}` is defined in terms of itself"),
                    )
                    .with_label("cycle")
                    .with_hint("break the cycle"),
                ))
            }
            None => {}
        }
        self.scopes[scope]
            .params
            .insert(name.clone(), Cache::InProgress);
        let result = self.eval_param(scope, decl);
        let entry = match &result {
            Ok(f) => Cache::Done(f.clone()),
            Err(_) => Cache::Failed,
        };
        self.scopes[scope].params.insert(name.clone(), entry);
        result
    }

    fn eval_param(&mut self, scope: usize, decl: &'a ParamDecl) -> R<Rc<Family<ParamId>>> {
        let (dims, rows) = self.expand_opt(scope, &decl.domain)?;
        let arg = self.scopes[scope].args.get(&decl.name.name).copied();
        let values = match arg {
            Some(arg) => {
                let caller = self.scopes[scope].caller.unwrap_or(0);
                let mut out = Vec::with_capacity(rows.len());
                for (key, _) in &rows {
                    let mut aenv = Env::default();
                    for (n, v) in arg.indices.iter().zip(key) {
                        aenv = aenv.with(&n.name, Local::Val(elem_to_cval(v)));
                    }
                    out.push(self.eval_num(caller, &aenv, &arg.value)?);
                }
                out
            }
            None => self.eval_value(scope, &decl.value, &rows, &decl.name)?,
        };
        let prefix = self.scopes[scope].prefix.clone();
        let mut elems = HashMap::with_capacity(rows.len());
        for ((key, _), mut value) in rows.into_iter().zip(values) {
            let flat = format!("{prefix}{}{}", decl.name.name, fmt_index(&key));
            if let Some((v, used)) = self.overrides.get_mut(&flat) {
                value = *v;
                *used = true;
            }
            let id = ParamId(self.model.params.len() as u32);
            self.model.params.push(model::Param {
                name: flat,
                value,
                span: decl.span,
            });
            elems.insert(key, id);
        }
        Ok(Rc::new(Family {
            dims,
            elems,
            span: decl.span,
        }))
    }

    /// Values of an indexed declaration, one per row of its domain.
    fn eval_value(
        &mut self,
        scope: usize,
        value: &'a Value,
        rows: &[(Vec<Elem>, Env)],
        name: &Ident,
    ) -> R<Vec<f64>> {
        match value {
            Value::Expr(e) => {
                let mut out = Vec::with_capacity(rows.len());
                for (_, env) in rows {
                    out.push(self.eval_num(scope, env, e)?);
                }
                Ok(out)
            }
            Value::Table(entries, span) => {
                let keys: Vec<&[Elem]> = rows.iter().map(|(k, _)| k.as_slice()).collect();
                let dims = keys.first().map_or(1, |k| k.len());
                let mut by_key: HashMap<Vec<Elem>, &'a ast::Expr> = HashMap::new();
                let shape = TableShape {
                    keys: &keys,
                    dims,
                    name,
                };
                self.table_level(entries, *span, &[], &shape, &mut by_key)?;
                let mut out = Vec::with_capacity(rows.len());
                for (key, env) in rows {
                    match by_key.get(key) {
                        Some(e) => out.push(self.eval_num(scope, env, e)?),
                        None => {
                            return Err(self.err(
                                Diagnostic::error(
                                    *span,
                                    format!(
                                        "the table gives no value for `{}{}`",
                                        name.name,
                                        fmt_index(key)
                                    ),
                                )
                                .with_label("incomplete table"),
                            ))
                        }
                    }
                }
                Ok(out)
            }
        }
    }

    /// The entries of one level of a table, under the indices `prefix` fixed
    /// by the levels above: all in order (one per element of the next index)
    /// or all keyed; numbers where every index is fixed, nested tables where
    /// not.
    fn table_level(
        &mut self,
        entries: &'a [ast::TableEntry],
        span: Span,
        prefix: &[Elem],
        shape: &TableShape<'_, '_>,
        out: &mut HashMap<Vec<Elem>, &'a ast::Expr>,
    ) -> R<()> {
        let keyed = entries.iter().filter(|e| !e.key.is_empty()).count();
        if keyed != 0 && keyed != entries.len() {
            return Err(self.err(
                Diagnostic::error(
                    span,
                    "a table is either all `key: value` or all values in order",
                )
                .with_label("mixed table"),
            ));
        }
        let depth = prefix.len();
        // A flat list of every value of a several-index declaration, in the
        // order of its domain (row-major).
        let flat = depth == 0
            && shape.dims > 1
            && entries.len() == shape.keys.len()
            && entries
                .iter()
                .all(|e| matches!(e.value, ast::TableValue::Expr(_)));
        if keyed == 0 && flat {
            for (entry, key) in entries.iter().zip(shape.keys) {
                self.table_value(&entry.value, key.to_vec(), shape, out)?;
            }
            return Ok(());
        }
        if keyed == 0 {
            // The next index's elements under this prefix, in domain order.
            let mut next: Vec<&Elem> = Vec::new();
            for k in shape.keys.iter().filter(|k| k.starts_with(prefix)) {
                if !next.contains(&&k[depth]) {
                    next.push(&k[depth]);
                }
            }
            if entries.len() != next.len() {
                let what = if depth == 0 && shape.dims == 1 {
                    format!("`{}` has {} element(s)", shape.name.name, next.len())
                } else if depth == 0 {
                    format!(
                        "`{}`'s first index has {} element(s)",
                        shape.name.name,
                        next.len()
                    )
                } else {
                    format!(
                        "`{}{}` has {} element(s) in index {}",
                        shape.name.name,
                        fmt_index(prefix),
                        next.len(),
                        depth + 1
                    )
                };
                return Err(self.err(
                    Diagnostic::error(span, format!("{what}, the table gives {}", entries.len()))
                        .with_label("wrong number of values")
                        .with_hint("give one value per element, in the order of the index sets"),
                ));
            }
            let next: Vec<Elem> = next.into_iter().cloned().collect();
            for (entry, el) in entries.iter().zip(next) {
                let mut key = prefix.to_vec();
                key.push(el);
                self.table_value(&entry.value, key, shape, out)?;
            }
            return Ok(());
        }
        for entry in entries {
            let mut key = prefix.to_vec();
            for k in &entry.key {
                key.push(match k {
                    SetElemLit::Int(i, _) => Elem::Int(*i),
                    SetElemLit::Sym(s) => Elem::Sym(Rc::from(s.name.as_str())),
                });
            }
            let key_span = entry.key[0]
                .span()
                .to(entry.key[entry.key.len() - 1].span());
            if key.len() > shape.dims || !shape.keys.iter().any(|k| k.starts_with(&key)) {
                return Err(self.err(
                    Diagnostic::error(
                        key_span,
                        format!(
                            "`{}` is not an index of `{}`",
                            fmt_key(&key[depth..]),
                            shape.name.name
                        ),
                    )
                    .with_label("not in the domain"),
                ));
            }
            self.table_value(&entry.value, key, shape, out)?;
        }
        Ok(())
    }

    fn table_value(
        &mut self,
        value: &'a ast::TableValue,
        key: Vec<Elem>,
        shape: &TableShape<'_, '_>,
        out: &mut HashMap<Vec<Elem>, &'a ast::Expr>,
    ) -> R<()> {
        match value {
            ast::TableValue::Expr(e) if key.len() == shape.dims => {
                if out.contains_key(&key) {
                    return Err(self.err(
                        Diagnostic::error(
                            e.span,
                            format!("`{}{}` is given twice", shape.name.name, fmt_index(&key)),
                        )
                        .with_label("duplicate entry"),
                    ));
                }
                out.insert(key, e);
                Ok(())
            }
            ast::TableValue::Expr(e) => Err(self.err(
                Diagnostic::error(
                    e.span,
                    format!(
                        "a number for `{}{}`, which has {} more index(es)",
                        shape.name.name,
                        fmt_index(&key),
                        shape.dims - key.len()
                    ),
                )
                .with_label("needs a nested table")
                .with_hint("nest the rows, `[[1, 2], [3, 4]]`, or key every value, `[(1, 1): 1, (1, 2): 2]`"),
            )),
            ast::TableValue::Table(entries, span) if key.len() < shape.dims => {
                self.table_level(entries, *span, &key, shape, out)
            }
            ast::TableValue::Table(_, span) => Err(self.err(
                Diagnostic::error(
                    *span,
                    format!(
                        "a nested table for `{}{}`, whose indices are all given",
                        shape.name.name,
                        fmt_index(&key)
                    ),
                )
                .with_label("one level too deep"),
            )),
        }
    }

    fn input_family(&mut self, scope: usize, decl: &'a InputDecl) -> R<Rc<Family<()>>> {
        let name = &decl.name.name;
        match self.scopes[scope].inputs.get(name) {
            Some(Cache::Done(f)) => return Ok(f.clone()),
            Some(_) => return Err(Reported),
            None => {}
        }
        self.scopes[scope]
            .inputs
            .insert(name.clone(), Cache::InProgress);
        let result = self.expand_opt(scope, &decl.domain).map(|(dims, rows)| {
            Rc::new(Family {
                dims,
                elems: rows.into_iter().map(|(k, _)| (k, ())).collect(),
                span: decl.span,
            })
        });
        let entry = match &result {
            Ok(f) => Cache::Done(f.clone()),
            Err(_) => Cache::Failed,
        };
        self.scopes[scope].inputs.insert(name.clone(), entry);
        result
    }

    // ------------------------------------------------------------ variables

    fn declare_vars(&mut self, scope: usize) {
        let items = self.scopes[scope].items.clone();
        for item in items {
            match item {
                Item::Var(v) => {
                    if let Ok(fam) = self.declare_var(scope, v) {
                        self.scopes[scope]
                            .vars
                            .insert(v.name.name.clone(), Rc::new(fam));
                    }
                }
                Item::Instance(inst) => {
                    if let Some(&child) = self.scopes[scope].instances.get(&inst.name.name) {
                        self.declare_vars(child);
                    }
                }
                _ => {}
            }
        }
    }

    fn declare_var(&mut self, scope: usize, v: &'a VarDecl) -> R<Family<VarId>> {
        let (dims, rows) = self.expand_opt(scope, &v.domain)?;
        let prefix = self.scopes[scope].prefix.clone();
        let inits = match &v.init {
            Some(val) => Some(self.eval_value(scope, val, &rows, &v.name)?),
            None => None,
        };
        let mut elems = HashMap::with_capacity(rows.len());
        for (k, (key, env)) in rows.into_iter().enumerate() {
            let (lo, hi) = match &v.bounds {
                Some(b) => {
                    let lo = self.eval_num(scope, &env, &b.lo)?;
                    let hi = self.eval_num(scope, &env, &b.hi)?;
                    if lo > hi || lo.is_nan() || hi.is_nan() {
                        return Err(self.err(
                            Diagnostic::error(
                                b.span,
                                format!("empty bounds: lower bound {lo} is above upper bound {hi}"),
                            )
                            .with_label("lo > hi")
                            .with_hint("write `in [lo, hi]` with lo <= hi"),
                        ));
                    }
                    (lo, hi)
                }
                None => (f64::NEG_INFINITY, f64::INFINITY),
            };
            let soft = self.soft_penalty(scope, &env, v.soft.as_ref())?;
            let scale = self.scale_factor(scope, &env, v.scale.as_ref())?;
            // The dynamic NLP softens the bounds of states and algebraics at
            // element ends (thesis 3.2); the steady-state problem holds them.
            // A control's or a `var`'s bounds are always hard, so a `soft` on
            // them would be silently ignored.
            if soft.is_some() && !matches!(v.kind, VarKind::State | VarKind::Algebraic) {
                let span = v.soft.as_ref().map_or(v.span, |s| s.span);
                return Err(self.err(
                    Diagnostic::error(
                        span,
                        format!(
                            "only states and algebraic variables can have soft bounds; `{}` is a {}",
                            v.name.name,
                            v.kind.keyword()
                        ),
                    )
                    .with_label("bounds here are hard")
                    .with_hint("drop `soft`; to let the controller violate a limit at a cost, put it on a state"),
                ));
            }
            if soft.is_some() && v.bounds.is_none() {
                let span = v.soft.as_ref().map_or(v.span, |s| s.span);
                return Err(self.err(
                    Diagnostic::error(
                        span,
                        format!("`{}` is soft but has no bounds to soften", v.name.name),
                    )
                    .with_label("nothing to soften")
                    .with_hint("give bounds `in [lo, hi]`"),
                ));
            }
            let init = inits.as_ref().map(|vals| vals[k]);
            if let Some(x) = init {
                if !x.is_finite() {
                    let span = v.init.as_ref().map_or(v.span, |i| i.span());
                    return Err(self.err(
                        Diagnostic::error(
                            span,
                            format!(
                                "the initial value of `{}{}` is {x}",
                                v.name.name,
                                fmt_index(&key)
                            ),
                        )
                        .with_label("not a finite number"),
                    ));
                }
            }
            let id = VarId(self.model.vars.len() as u32);
            self.charge(1, v.span)?;
            self.model.vars.push(model::Var {
                name: format!("{prefix}{}{}", v.name.name, fmt_index(&key)),
                kind: v.kind,
                lo,
                hi,
                init,
                soft,
                unit: v.unit.clone(),
                scale,
                span: v.span,
            });
            elems.insert(key, id);
        }
        Ok(Family {
            dims,
            elems,
            span: v.span,
        })
    }

    // ------------------------------------------------------------ lowering

    fn lower_items(&mut self, scope: usize) {
        let items = self.scopes[scope].items.clone();
        for item in items {
            match item {
                Item::Equation(eq) => {
                    let _ = self.lower_equation(scope, eq);
                }
                Item::Cost(c) => {
                    if let Ok(expr) = self.lower_cost(scope, c) {
                        let name = format!("{}{}", self.scopes[scope].prefix, c.name.name);
                        self.model.costs.push(model::Cost {
                            name,
                            terminal: c.terminal,
                            expr,
                            span: c.span,
                        });
                    }
                }
                Item::Constraint(c) => {
                    let _ = self.lower_constraint(scope, c);
                }
                Item::Objective(o) => {
                    if let Ok(expr) = self.lower(scope, &Env::default(), &o.expr, false) {
                        if self.model.objective.is_some() {
                            self.diags.push(
                                Diagnostic::error(o.span, "a model has one objective")
                                    .with_hint("combine the terms into one `minimize` expression"),
                            );
                        } else {
                            self.model.objective = Some(model::Objective {
                                name: o
                                    .name
                                    .as_ref()
                                    .map_or("objective".to_string(), |n| n.name.clone()),
                                sense: o.sense,
                                expr,
                                span: o.span,
                            });
                        }
                    }
                }
                Item::Set(s) => {
                    let _ = self.set_value(scope, s);
                }
                Item::Param(p) => {
                    let _ = self.param_family(scope, p);
                }
                Item::Input(i) => {
                    let _ = self.input_family(scope, i);
                }
                Item::Instance(inst) => {
                    if let Some(&child) = self.scopes[scope].instances.get(&inst.name.name) {
                        self.lower_items(child);
                    }
                }
                Item::Function(f) => self.check_function(f),
                _ => {}
            }
        }
    }

    /// Function bodies may use only their parameters, file-scope parameters and
    /// other functions: report other names at the definition, not at each call.
    fn check_function(&mut self, f: &'a FunctionDecl) {
        let mut seen = HashSet::new();
        for p in &f.params {
            if !seen.insert(p.name.as_str()) {
                self.diags.push(
                    Diagnostic::error(p.span, format!("parameter `{}` is listed twice", p.name))
                        .with_label("duplicate parameter"),
                );
            }
        }
        let mut env = Env::default();
        for p in &f.params {
            env = env.with(&p.name, Local::Val(CVal::Num(1.0)));
        }
        let mut names = Vec::new();
        collect_free_names(&f.body, &mut names);
        for n in names {
            if env.get(&n.name).is_some() {
                continue;
            }
            match self.lookup(0, &n.name) {
                Some((_, Decl::Param(_) | Decl::Set(_))) => {}
                Some((_, other)) => {
                    let what = other.what();
                    self.diags.push(
                        Diagnostic::error(
                            n.span,
                            format!("function `{}` uses {what} `{}`", f.name.name, n.name),
                        )
                        .with_label("not a parameter of the function")
                        .with_note(other.span(), "declared here")
                        .with_hint("pass it as an argument"),
                    );
                }
                None => {
                    let _ = self.undefined(0, &env, n);
                }
            }
        }
    }

    fn lower_cost(&mut self, scope: usize, c: &'a CostDecl) -> R<FExpr> {
        let key = (scope, c.name.name.clone());
        if self.cost_stack.contains(&key) {
            return Err(self.err(
                Diagnostic::error(
                    c.name.span,
                    format!("cost `{}` is defined in terms of itself", c.name.name),
                )
                .with_hint("break the cycle"),
            ));
        }
        self.cost_stack.push(key);
        let r = self.lower(scope, &Env::default(), &c.expr, false);
        self.cost_stack.pop();
        r
    }

    fn lower_equation(&mut self, scope: usize, eq: &'a EquationDecl) -> R<()> {
        let rows = match &eq.domain {
            Some(d) => self.expand(scope, &Env::default(), &d.items, d.span)?.1,
            None => vec![(Vec::new(), Env::default())],
        };
        if let Some(d) = &eq.domain {
            for item in &d.items {
                if let DomainItem::Bind { name: None, set } = item {
                    return Err(self.err(
                        Diagnostic::error(set.span(), "a `for` clause needs index names")
                            .with_hint("write `for i in SET`"),
                    ));
                }
            }
        }
        let prefix = self.scopes[scope].prefix.clone();
        for (key, env) in rows {
            let lhs = self.lower(scope, &env, &eq.lhs, true);
            let rhs = self.lower(scope, &env, &eq.rhs, true);
            let (Ok(lhs), Ok(rhs)) = (lhs, rhs) else {
                // One error per equation, not one per index.
                return Err(Reported);
            };
            let name = match &eq.label {
                Some(l) => format!("{prefix}{}{}", l.name, fmt_index(&key)),
                None => self.equation_name(&prefix, &lhs, eq.span, &key),
            };
            let name = self.unique_name(name);
            let scale = self.scale_factor(scope, &env, eq.scale.as_ref())?;
            self.model.equations.push(model::Equation {
                name,
                lhs,
                rhs,
                scale,
                span: eq.span,
            });
        }
        Ok(())
    }

    /// A name for an unlabeled equation: the variable it defines when its left side
    /// is one variable, else `der(x)` for the first derivative on its left, else
    /// `eqLINE[index]`.
    fn equation_name(&self, prefix: &str, lhs: &FExpr, span: Span, key: &[Elem]) -> String {
        if let FExpr::Var(v) = lhs {
            return self.model.vars[v.index()].name.clone();
        }
        let mut der = None;
        lhs.visit(&mut |e| {
            if let (FExpr::Der(v), None) = (e, der) {
                der = Some(*v);
            }
        });
        match der {
            Some(v) => format!("der({})", self.model.vars[v.index()].name),
            None => format!("{prefix}eq{}{}", self.line(span), fmt_index(key)),
        }
    }

    fn line(&self, span: Span) -> usize {
        self.sources.file(span.file).line_col(span.lo as usize).0
    }

    fn unique_name(&mut self, name: String) -> String {
        if self.equation_names.insert(name.clone()) {
            return name;
        }
        let mut k = 2;
        loop {
            let n = format!("{name}#{k}");
            if self.equation_names.insert(n.clone()) {
                return n;
            }
            k += 1;
        }
    }

    fn lower_constraint(&mut self, scope: usize, c: &'a ConstraintDecl) -> R<()> {
        let rows = match &c.domain {
            Some(d) => self.expand(scope, &Env::default(), &d.items, d.span)?.1,
            None => vec![(Vec::new(), Env::default())],
        };
        for (op, span) in &c.ops {
            match op {
                RelOp::Ne => {
                    return Err(self.err(
                        Diagnostic::error(*span, "`!=` is not a constraint")
                            .with_hint("use `<=`, `>=` or `==`"),
                    ))
                }
                RelOp::Lt | RelOp::Gt => {
                    return Err(self.err(
                        Diagnostic::error(
                            *span,
                            "strict inequalities are not supported in constraints",
                        )
                        .with_label("strict")
                        .with_hint("use `<=` or `>=`; an optimizer cannot tell them apart"),
                    ))
                }
                _ => {}
            }
        }
        if c.ops.len() == 2 && (c.ops[0].0 != c.ops[1].0 || c.ops[0].0 == RelOp::Eq) {
            return Err(self.err(
                Diagnostic::error(
                    c.ops[1].1,
                    "a double inequality is written `lo <= expr <= hi` or `hi >= expr >= lo`",
                )
                .with_label("mixed directions"),
            ));
        }
        let soft = self.soft_penalty(scope, &Env::default(), c.soft.as_ref())?;
        let prefix = self.scopes[scope].prefix.clone();
        let base = match &c.label {
            Some(l) => format!("{prefix}{}", l.name),
            None => format!("{prefix}c{}", self.line(c.span)),
        };
        for (key, env) in rows {
            let mut parts = Vec::with_capacity(c.parts.len());
            for p in &c.parts {
                parts.push(self.lower(scope, &env, p, false)?);
            }
            let (expr, lo, hi) = self.normalize_constraint(c, parts)?;
            let scale = self.scale_factor(scope, &env, c.scale.as_ref())?;
            self.model.constraints.push(model::Constraint {
                name: format!("{base}{}", fmt_index(&key)),
                expr,
                lo,
                hi,
                soft,
                scale,
                span: c.span,
            });
        }
        Ok(())
    }

    /// Bring a constraint to `lo <= expr <= hi` with constant bounds.
    fn normalize_constraint(
        &mut self,
        c: &'a ConstraintDecl,
        mut parts: Vec<FExpr>,
    ) -> R<(FExpr, f64, f64)> {
        let op = c.ops[0].0;
        if parts.len() == 3 {
            let (Some(a), Some(b)) = (self.const_value(&parts[0]), self.const_value(&parts[2]))
            else {
                return Err(self.err(
                    Diagnostic::error(
                        c.span,
                        "the outer terms of `lo <= expr <= hi` must be constants",
                    )
                    .with_hint("write two constraints instead"),
                ));
            };
            let (lo, hi) = if op == RelOp::Le { (a, b) } else { (b, a) };
            return Ok((parts.swap_remove(1), lo, hi));
        }
        let b = parts.pop().unwrap_or(FExpr::Const(0.0));
        let a = parts.pop().unwrap_or(FExpr::Const(0.0));
        // Only plain numbers become bounds: a side with parameters stays in the
        // expression, so that derivatives (and sensitivities) with respect to
        // those parameters see it.
        let (expr, bound, flipped) = match (a.as_const(), b.as_const()) {
            (_, Some(v)) => (a, v, false),
            (Some(v), None) => (b, v, true),
            (None, None) => (
                FExpr::Binary(model::BinOp::Sub, Box::new(a), Box::new(b)),
                0.0,
                false,
            ),
        };
        let (lo, hi) = match (op, flipped) {
            (RelOp::Eq, _) => (bound, bound),
            (RelOp::Le, false) | (RelOp::Ge, true) => (f64::NEG_INFINITY, bound),
            _ => (bound, f64::INFINITY),
        };
        Ok((expr, lo, hi))
    }

    /// Lower an expression to a flat one. `allow_der` is true in equations only.
    fn lower(&mut self, scope: usize, env: &Env, e: &'a ast::Expr, allow_der: bool) -> R<FExpr> {
        self.charge(1, e.span)?;
        Ok(match &e.kind {
            ExprKind::Number(v) => FExpr::Const(*v),
            ExprKind::Inf => {
                return Err(self.err(
                    Diagnostic::error(e.span, "`inf` is only allowed in bounds")
                        .with_label("infinite value"),
                ))
            }
            ExprKind::Neg(a) => match self.lower(scope, env, a, allow_der)? {
                FExpr::Const(c) => FExpr::Const(-c),
                x => FExpr::Neg(Box::new(x)),
            },
            ExprKind::Binary(op, a, b) => {
                let x = self.lower(scope, env, a, allow_der)?;
                let y = self.lower(scope, env, b, allow_der)?;
                let op = to_fop(*op);
                match (&x, &y) {
                    (FExpr::Const(p), FExpr::Const(q)) => FExpr::Const(op.eval(*p, *q)),
                    _ => FExpr::Binary(op, Box::new(x), Box::new(y)),
                }
            }
            ExprKind::If {
                cond,
                then,
                otherwise,
            } => {
                if self.eval_cond(scope, env, cond)? {
                    self.lower(scope, env, then, allow_der)?
                } else {
                    self.lower(scope, env, otherwise, allow_der)?
                }
            }
            ExprKind::Sum { domain, body } => {
                let (_, rows) = self.expand(scope, env, &domain.items, domain.span)?;
                let mut terms = Vec::with_capacity(rows.len());
                for (_, e2) in rows {
                    terms.push(self.lower(scope, &e2, body, allow_der)?);
                }
                balanced_sum(terms)
            }
            ExprKind::Der(r) => {
                if !allow_der {
                    return Err(self.err(
                        Diagnostic::error(e.span, "`der()` may appear only in model equations")
                            .with_label("derivative outside an equation")
                            .with_hint("costs and constraints are functions of states, algebraics and controls"),
                    ));
                }
                match self.resolve_ref(scope, env, r)? {
                    Target::Var(v) if self.model.vars[v.index()].kind == VarKind::State => {
                        FExpr::Der(v)
                    }
                    Target::Var(v) => {
                        let var = &self.model.vars[v.index()];
                        let (name, kind, vspan) = (var.name.clone(), var.kind, var.span);
                        return Err(self.err(
                            Diagnostic::error(
                                e.span,
                                format!(
                                    "`der({name})`: {} has no time derivative",
                                    article_kind(kind)
                                ),
                            )
                            .with_label("not a state")
                            .with_note(vspan, "declared here")
                            .with_hint(
                                "only a `state` may appear in `der()`; declare it as a state",
                            ),
                        ));
                    }
                    _ => {
                        return Err(self.err(
                            Diagnostic::error(e.span, "`der()` takes a state")
                                .with_label("not a state"),
                        ))
                    }
                }
            }
            ExprKind::Call { name, args } => {
                self.lower_call(scope, env, e, name, args, allow_der)?
            }
            ExprKind::Ref(r) => {
                if let Some(n) = r.bare_name() {
                    let local = env.get(&n.name).is_some();
                    let declared = self.lookup(scope, &n.name).is_some();
                    if !local && !declared && self.symbols.contains(n.name.as_str()) {
                        return Err(self.err(
                            Diagnostic::error(e.span, format!("the symbol `{}` has no numeric value", n.name))
                                .with_label("a set element")
                                .with_hint("symbols can be indices or compared in conditions, not computed with"),
                        ));
                    }
                }
                match self.resolve_ref(scope, env, r)? {
                    Target::Local(Local::Val(CVal::Num(v))) => FExpr::Const(v),
                    Target::Local(Local::Val(CVal::Sym(s))) => {
                        return Err(self.err(
                            Diagnostic::error(
                                e.span,
                                format!("the index value `{s}` is a symbol, not a number"),
                            )
                            .with_label("symbolic index used as a number"),
                        ))
                    }
                    Target::Local(Local::Expr(fe)) => (*fe).clone(),
                    Target::Param(p) => FExpr::Param(p),
                    Target::Var(v) => FExpr::Var(v),
                    Target::Input(child, arg, aenv) => {
                        let caller = self.scopes[child].caller.unwrap_or(0);
                        self.enter(e.span)?;
                        let r = self.lower(caller, &aenv, &arg.value, allow_der);
                        self.depth -= 1;
                        r?
                    }
                    Target::Cost(cscope, c) => {
                        self.enter(e.span)?;
                        let r = self.lower_cost(cscope, c);
                        self.depth -= 1;
                        r?
                    }
                }
            }
        })
    }

    fn lower_call(
        &mut self,
        scope: usize,
        env: &Env,
        e: &'a ast::Expr,
        name: &'a Ident,
        args: &'a [CallArg],
        allow_der: bool,
    ) -> R<FExpr> {
        let values = self.positional_args(scope, env, name, args)?;
        if let Some(f) = Func::from_name(&name.name) {
            self.check_arity(name, 1, values.len())?;
            let x = self.lower(scope, env, values[0], allow_der)?;
            return Ok(match x {
                FExpr::Const(c) => FExpr::Const(f.eval(c)),
                x => FExpr::Call(f, Box::new(x)),
            });
        }
        if name.name == "ss" {
            self.check_arity(name, 1, values.len())?;
            self.setpoint_used.get_or_insert(e.span);
            let arg = values[0];
            let ExprKind::Ref(r) = &arg.kind else {
                return Err(self.err(
                    Diagnostic::error(arg.span, "`ss()` takes a variable")
                        .with_label("not a variable"),
                ));
            };
            return match self.resolve_ref(scope, env, r)? {
                Target::Var(v) => Ok(FExpr::Setpoint(v)),
                Target::Input(child, a, aenv) => {
                    let caller = self.scopes[child].caller.unwrap_or(0);
                    match self.lower(caller, &aenv, &a.value, false)? {
                        FExpr::Var(v) => Ok(FExpr::Setpoint(v)),
                        _ => Err(self.err(
                            Diagnostic::error(
                                arg.span,
                                "`ss()` takes a variable; this input is an expression",
                            )
                            .with_note(a.span, "the input is given here"),
                        )),
                    }
                }
                _ => Err(self.err(
                    Diagnostic::error(arg.span, "`ss()` takes a variable")
                        .with_label("not a variable"),
                )),
            };
        }
        let func = self.user_function(scope, env, name)?;
        self.check_arity(name, func.params.len(), values.len())?;
        let mut fenv = Env::default();
        for (p, a) in func.params.iter().zip(values) {
            let v = self.lower(scope, env, a, allow_der)?;
            fenv = fenv.with(&p.name, Local::Expr(Rc::new(v)));
        }
        self.enter(name.span)?;
        let r = self.lower(0, &fenv, &func.body, allow_der);
        self.depth -= 1;
        r
    }

    // ------------------------------------------------------------ scenarios and setpoint

    fn finish_global(&mut self) {
        let items = self.scopes[0].items.clone();
        let mut scenarios: HashMap<String, &'a ScenarioDecl> = HashMap::new();
        for item in &items {
            match item {
                Item::Point(p) => {
                    if let Some(prev) = self.points.get(&p.name.name) {
                        let prev = prev.name.span;
                        self.diags.push(
                            Diagnostic::error(
                                p.name.span,
                                format!("point `{}` is declared twice", p.name.name),
                            )
                            .with_note(prev, "first declared here"),
                        );
                    } else {
                        self.points.insert(p.name.name.clone(), p);
                    }
                }
                Item::Scenario(sc) => {
                    if let Some(prev) = scenarios.get(&sc.name.name) {
                        let prev = prev.name.span;
                        self.diags.push(
                            Diagnostic::error(
                                sc.name.span,
                                format!("scenario `{}` is declared twice", sc.name.name),
                            )
                            .with_note(prev, "first declared here"),
                        );
                    } else {
                        scenarios.insert(sc.name.name.clone(), sc);
                    }
                }
                _ => {}
            }
        }
        for item in items {
            match item {
                Item::Setpoint(sp) => {
                    if self.model.setpoint.is_some() {
                        self.diags.push(
                            Diagnostic::error(sp.span, "the model's setpoint is given twice")
                                .with_hint("scenarios can give their own setpoints"),
                        );
                        continue;
                    }
                    let mut cx = ScenarioCx { r: self };
                    if let Ok(v) = crate::lang::scenario::point_spec(&mut cx, &sp.value, "setpoint")
                    {
                        self.model.setpoint = Some(v);
                        self.model.setpoint_span = Some(sp.span);
                    }
                }
                Item::Point(p) => {
                    // Check every point once, even if no scenario uses it.
                    let mut cx = ScenarioCx { r: self };
                    let _ = crate::lang::scenario::point_spec(&mut cx, &p.value, "point");
                }
                Item::Scenario(sc) => {
                    if !scenarios
                        .get(&sc.name.name)
                        .is_some_and(|s| std::ptr::eq(*s, sc))
                    {
                        continue;
                    }
                    let Ok(settings) = self.effective_settings(sc, &scenarios, 0) else {
                        continue;
                    };
                    let mut cx = ScenarioCx { r: self };
                    if let Ok(s) = crate::lang::scenario::scenario(&mut cx, sc, &settings) {
                        self.model.scenarios.push(s);
                    }
                }
                _ => {}
            }
        }
        if let Some(span) = self.setpoint_used {
            let scenario_sets = self.model.scenarios.iter().all(|s| !s.setpoints.is_empty());
            if self.model.setpoint.is_none() && (self.model.scenarios.is_empty() || !scenario_sets)
            {
                self.diags.push(
                    Diagnostic::warning(span, "`ss()` is used but no setpoint is given")
                        .with_label("setpoint value needed here")
                        .with_hint("add `setpoint = steady(COST)` or `setpoint = {x = value, ...}` to the model or to each scenario"),
                );
            }
        }
    }
}

impl<'a> Resolver<'a> {
    /// The settings of a scenario: its base's (recursively), except for the keys the
    /// scenario sets itself, then its own.
    fn effective_settings(
        &mut self,
        sc: &'a ScenarioDecl,
        all: &HashMap<String, &'a ScenarioDecl>,
        depth: usize,
    ) -> R<Vec<&'a Setting>> {
        let own: Vec<&'a Setting> = sc.settings.iter().collect();
        let Some(base_name) = &sc.extends else {
            return Ok(own);
        };
        let Some(base) = all.get(&base_name.name).copied() else {
            let names: Vec<&str> = all.keys().map(String::as_str).collect();
            let mut d = Diagnostic::error(
                base_name.span,
                format!("no scenario named `{}` to extend", base_name.name),
            )
            .with_label("unknown scenario");
            if let Some(c) = closest(&base_name.name, names) {
                d = d.with_hint(format!("did you mean `{c}`?"));
            }
            return Err(self.err(d));
        };
        if depth > MAX_DEPTH || std::ptr::eq(base, sc) {
            return Err(self.err(
                Diagnostic::error(base_name.span, "scenarios extend each other in a cycle")
                    .with_label("cycle")
                    .with_hint("a scenario may extend another, not itself"),
            ));
        }
        let inherited = self.effective_settings(base, all, depth + 1)?;
        let mut out: Vec<&'a Setting> = inherited
            .into_iter()
            .filter(|s| !own.iter().any(|o| o.key.name == s.key.name))
            .collect();
        out.extend(own);
        Ok(out)
    }
}

/// What the scenario checker may ask of the resolver.
pub(crate) struct ScenarioCx<'r, 'a> {
    r: &'r mut Resolver<'a>,
}

impl<'r, 'a> ScenarioCx<'r, 'a> {
    pub(crate) fn error(&mut self, d: Diagnostic) -> Reported {
        self.r.err(d)
    }

    pub(crate) fn warn(&mut self, d: Diagnostic) {
        self.r.diags.push(d);
    }

    /// A variable named by a reference in the file scope.
    pub(crate) fn var(&mut self, e: &'a ast::Expr) -> R<VarId> {
        let ExprKind::Ref(r) = &e.kind else {
            return Err(self.r.err(
                Diagnostic::error(e.span, "expected a variable name").with_label("not a name"),
            ));
        };
        match self.r.resolve_ref(0, &Env::default(), r)? {
            Target::Var(v) => Ok(v),
            _ => Err(self.r.err(
                Diagnostic::error(
                    e.span,
                    "expected a variable (state, algebraic, control or disturbance)",
                )
                .with_label("not a variable"),
            )),
        }
    }

    /// A number known at compile time (parameters allowed).
    pub(crate) fn number(&mut self, e: &'a ast::Expr) -> R<f64> {
        self.r.eval_num(0, &Env::default(), e)
    }

    pub(crate) fn var_kind(&self, v: VarId) -> VarKind {
        self.r.model.vars[v.index()].kind
    }

    pub(crate) fn var_name(&self, v: VarId) -> String {
        self.r.model.vars[v.index()].name.clone()
    }

    /// The value of a named point, if `name` is one.
    pub(crate) fn point(&mut self, name: &Ident) -> R<Option<&'a SValue>> {
        let Some(p) = self.r.points.get(&name.name).copied() else {
            return Ok(None);
        };
        self.r.enter(name.span)?;
        Ok(Some(&p.value))
    }

    /// Call after finishing with a value returned by [`ScenarioCx::point`].
    pub(crate) fn leave(&mut self) {
        self.r.depth -= 1;
    }

    /// A cost of the model, by its flat name.
    pub(crate) fn cost(&mut self, name: &Ident) -> R<model::CostId> {
        if let Some(id) = self.r.model.cost_by_name(&name.name) {
            return Ok(id);
        }
        let names: Vec<String> = self.r.model.costs.iter().map(|c| c.name.clone()).collect();
        let mut d = Diagnostic::error(name.span, format!("the model has no cost `{}`", name.name))
            .with_label("unknown cost");
        d = match closest(&name.name, names.iter().map(String::as_str)) {
            Some(c) => d.with_hint(format!("did you mean `{c}`?")),
            None if names.is_empty() => d.with_hint("declare one with `cost NAME = expression`"),
            None => d.with_hint(format!("the costs are: {}", names.join(", "))),
        };
        Err(self.r.err(d))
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
