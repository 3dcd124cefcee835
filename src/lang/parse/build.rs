//! The syntax tree from pest's pairs: items, declarations and expressions
//! (operators by the Pratt parser), with the limits the grammar cannot express.

use super::*;

/// Builds AST nodes from pest pairs of one parsed part of a file.
pub(super) struct Builder<'t> {
    pub file: FileId,
    pub offset: usize,
    /// The whole file, for trimming spans.
    pub text: &'t str,
    /// Current nesting of expressions.
    pub depth: Cell<usize>,
    /// Limits exceeded while building (the grammar cannot express them).
    pub errors: RefCell<Vec<Diagnostic>>,
}

fn is_keyword(rule: Rule) -> bool {
    matches!(
        rule,
        Rule::kw_and
            | Rule::kw_at
            | Rule::kw_block
            | Rule::kw_constraint
            | Rule::kw_cost
            | Rule::kw_der
            | Rule::kw_else
            | Rule::kw_for
            | Rule::kw_function
            | Rule::kw_if
            | Rule::kw_in
            | Rule::kw_inf
            | Rule::kw_input
            | Rule::kw_instance
            | Rule::kw_model
            | Rule::kw_not
            | Rule::kw_or
            | Rule::kw_param
            | Rule::kw_scenario
            | Rule::kw_set
            | Rule::kw_setpoint
            | Rule::kw_scale
            | Rule::kw_soft
            | Rule::kw_subject
            | Rule::kw_sum
            | Rule::kw_terminal
            | Rule::kw_then
            | Rule::kw_to
            | Rule::kw_unit
            | Rule::kw_use
            | Rule::kw_init
            | Rule::kw_point
            | Rule::kw_extends
    )
}

/// The meaningful children of a pair (keyword tokens dropped).
fn kids(pair: Pair<'_, Rule>) -> Vec<Pair<'_, Rule>> {
    pair.into_inner()
        .filter(|p| !is_keyword(p.as_rule()))
        .collect()
}

impl Builder<'_> {
    /// The span of a pair without the whitespace and comments that pest's implicit
    /// skipping leaves at its end.
    fn span(&self, pair: &Pair<'_, Rule>) -> Span {
        let s = pair.as_span();
        let lo = self.offset + s.start();
        let hi = trim_end(self.text, lo, self.offset + s.end());
        Span::new(self.file, lo, hi)
    }

    fn ident(&self, pair: Pair<'_, Rule>) -> Ident {
        let text = pair.as_str();
        let name = text
            .strip_prefix('\'')
            .and_then(|t| t.strip_suffix('\''))
            .unwrap_or(text);
        Ident {
            name: name.to_string(),
            span: self.span(&pair),
        }
    }

    fn string(&self, pair: Pair<'_, Rule>) -> String {
        pair.into_inner()
            .next()
            .map(|p| p.as_str().to_string())
            .unwrap_or_default()
    }

    /// One item of a file. Long on purpose: one short match arm per item
    /// kind of the grammar, read side by side with `grammar/nmpc.pest`.
    pub(super) fn item(&self, pair: Pair<'_, Rule>) -> Item {
        let span = self.span(&pair);
        match pair.as_rule() {
            Rule::model_decl => {
                let mut k = kids(pair).into_iter();
                let name = self.ident(k.next().expect("grammar: model name"));
                let description = k.next().map(|p| self.string(p));
                Item::Model(ModelDecl {
                    name,
                    description,
                    span,
                })
            }
            Rule::use_decl => {
                let path = kids(pair)
                    .into_iter()
                    .next()
                    .map(|p| self.string(p))
                    .unwrap_or_default();
                Item::Use(UseDecl { path, span })
            }
            Rule::set_decl => {
                let mut k = kids(pair).into_iter();
                let name = self.ident(k.next().expect("grammar: set name"));
                let value = self.set_expr(k.next().expect("grammar: set value"));
                Item::Set(SetDecl { name, value, span })
            }
            Rule::param_decl => {
                let mut name = None;
                let mut domain = None;
                let mut value = None;
                for p in kids(pair) {
                    match p.as_rule() {
                        Rule::ident => name = Some(self.ident(p)),
                        Rule::domain => domain = Some(self.domain(p)),
                        Rule::value => value = Some(self.value(p)),
                        _ => {}
                    }
                }
                Item::Param(ParamDecl {
                    name: name.expect("grammar: param name"),
                    domain,
                    value: value.expect("grammar: param value"),
                    span,
                })
            }
            Rule::var_decl => Item::Var(self.var_decl(pair, span)),
            Rule::input_decl => {
                let mut k = kids(pair).into_iter();
                let name = self.ident(k.next().expect("grammar: input name"));
                let domain = k.next().map(|p| self.domain(p));
                Item::Input(InputDecl { name, domain, span })
            }
            Rule::function_decl => {
                let mut k = kids(pair);
                let body = self.expr(k.pop().expect("grammar: function body"));
                let mut names = k.into_iter().map(|p| self.ident(p));
                let name = names.next().expect("grammar: function name");
                Item::Function(FunctionDecl {
                    name,
                    params: names.collect(),
                    body,
                    span,
                })
            }
            Rule::block_decl => {
                let mut k = kids(pair).into_iter();
                let name = self.ident(k.next().expect("grammar: block name"));
                let items = k.map(|p| self.item(p)).collect();
                Item::Block(BlockDecl { name, items, span })
            }
            Rule::instance_decl => {
                let mut k = kids(pair).into_iter();
                let name = self.ident(k.next().expect("grammar: instance name"));
                let block = self.ident(k.next().expect("grammar: block name"));
                let args = k.map(|p| self.inst_arg(p)).collect();
                Item::Instance(InstanceDecl {
                    name,
                    block,
                    args,
                    span,
                })
            }
            Rule::equation => {
                let mut label = None;
                let mut exprs = Vec::new();
                let mut scale = None;
                let mut domain = None;
                for p in kids(pair) {
                    match p.as_rule() {
                        Rule::label => label = Some(self.label(p)),
                        Rule::expr => exprs.push(self.expr(p)),
                        Rule::scale_attr => scale = Some(self.scale(p)),
                        Rule::for_clause => domain = Some(self.for_clause(p)),
                        _ => {}
                    }
                }
                let rhs = exprs.pop().expect("grammar: equation rhs");
                let lhs = exprs.pop().expect("grammar: equation lhs");
                Item::Equation(EquationDecl {
                    label,
                    lhs,
                    rhs,
                    scale,
                    domain,
                    span,
                })
            }
            Rule::cost_decl => {
                let mut terminal = false;
                let mut name = None;
                let mut expr = None;
                for p in kids(pair) {
                    match p.as_rule() {
                        Rule::terminal_kw => terminal = true,
                        Rule::ident => name = Some(self.ident(p)),
                        Rule::expr => expr = Some(self.expr(p)),
                        _ => {}
                    }
                }
                Item::Cost(CostDecl {
                    name: name.expect("grammar: cost name"),
                    terminal,
                    expr: expr.expect("grammar: cost expression"),
                    span,
                })
            }
            Rule::let_decl => {
                let mut k = kids(pair)
                    .into_iter()
                    .filter(|p| p.as_rule() != Rule::kw_let);
                let name = self.ident(k.next().expect("grammar: let name"));
                let expr = self.expr(k.next().expect("grammar: let expression"));
                Item::Let(CostDecl {
                    name,
                    terminal: false,
                    expr,
                    span,
                })
            }
            Rule::constraint_decl => {
                let mut label = None;
                let mut parts = Vec::new();
                let mut ops = Vec::new();
                let mut soft = None;
                let mut scale = None;
                let mut domain = None;
                for p in kids(pair) {
                    match p.as_rule() {
                        Rule::label => label = Some(self.label(p)),
                        Rule::expr => parts.push(self.expr(p)),
                        Rule::rel_op => ops.push((rel_op(p.as_str()), self.span(&p))),
                        Rule::soft_attr => soft = Some(self.soft(p)),
                        Rule::scale_attr => scale = Some(self.scale(p)),
                        Rule::for_clause => domain = Some(self.for_clause(p)),
                        _ => {}
                    }
                }
                Item::Constraint(ConstraintDecl {
                    label,
                    parts,
                    ops,
                    soft,
                    scale,
                    domain,
                    span,
                })
            }
            Rule::objective_decl => {
                let mut sense = Sense::Minimize;
                let mut name = None;
                let mut expr = None;
                for p in kids(pair) {
                    match p.as_rule() {
                        Rule::objective_sense if p.as_str().starts_with("max") => {
                            sense = Sense::Maximize
                        }
                        Rule::ident => name = Some(self.ident(p)),
                        Rule::expr => expr = Some(self.expr(p)),
                        _ => {}
                    }
                }
                Item::Objective(ObjectiveDecl {
                    sense,
                    name,
                    expr: expr.expect("grammar: objective expression"),
                    span,
                })
            }
            Rule::time_unit_decl => {
                let unit = kids(pair)
                    .into_iter()
                    .find(|p| p.as_rule() == Rule::string)
                    .map(|p| self.string(p))
                    .unwrap_or_default();
                Item::TimeUnit(unit, span)
            }
            Rule::setpoint_decl => {
                let value = self.svalue(kids(pair).into_iter().next().expect("grammar: setpoint"));
                Item::Setpoint(SetpointDecl { value, span })
            }
            Rule::point_decl => {
                let mut k = kids(pair).into_iter();
                let name = self.ident(k.next().expect("grammar: point name"));
                let value = self.svalue(k.next().expect("grammar: point value"));
                Item::Point(PointDecl { name, value, span })
            }
            Rule::scenario_decl => {
                let mut name = None;
                let mut extends = None;
                let mut description = None;
                let mut settings = Vec::new();
                for p in kids(pair) {
                    match p.as_rule() {
                        Rule::ident if name.is_none() => name = Some(self.ident(p)),
                        Rule::ident => extends = Some(self.ident(p)),
                        Rule::string => description = Some(self.string(p)),
                        Rule::setting => settings.push(self.setting(p)),
                        _ => {}
                    }
                }
                Item::Scenario(ScenarioDecl {
                    name: name.expect("grammar: scenario name"),
                    extends,
                    description,
                    settings,
                    span,
                })
            }
            r => unreachable!("grammar: unexpected item {r:?}"),
        }
    }

    fn label(&self, pair: Pair<'_, Rule>) -> Ident {
        self.ident(kids(pair).into_iter().next().expect("grammar: label name"))
    }

    fn var_decl(&self, pair: Pair<'_, Rule>, span: Span) -> VarDecl {
        let mut kind = VarKind::State;
        let mut name = None;
        let mut domain = None;
        let mut bounds = None;
        let mut init = None;
        let mut soft = None;
        let mut unit = None;
        let mut scale = None;
        for p in kids(pair) {
            match p.as_rule() {
                Rule::var_kind => {
                    kind = match p.as_str().trim() {
                        "state" => VarKind::State,
                        "algebraic" => VarKind::Algebraic,
                        "control" => VarKind::Control,
                        "disturbance" => VarKind::Disturbance,
                        _ => VarKind::Decision,
                    }
                }
                Rule::ident => name = Some(self.ident(p)),
                Rule::domain => domain = Some(self.domain(p)),
                Rule::bounds => {
                    let bspan = self.span(&p);
                    let mut k = kids(p).into_iter();
                    let lo = self.expr(k.next().expect("grammar: lower bound"));
                    let hi = self.expr(k.next().expect("grammar: upper bound"));
                    bounds = Some(Bounds {
                        lo,
                        hi,
                        span: bspan,
                    });
                }
                Rule::init_attr => {
                    init = kids(p).into_iter().next().map(|v| self.value(v));
                }
                Rule::soft_attr => soft = Some(self.soft(p)),
                Rule::unit_attr => {
                    unit = kids(p).into_iter().next().map(|s| self.string(s));
                }
                Rule::scale_attr => scale = Some(self.scale(p)),
                _ => {}
            }
        }
        VarDecl {
            kind,
            name: name.expect("grammar: variable name"),
            domain,
            bounds,
            init,
            soft,
            unit,
            scale,
            span,
        }
    }

    fn scale(&self, pair: Pair<'_, Rule>) -> Expr {
        let inner = kids(pair)
            .into_iter()
            .next()
            .expect("grammar: scale factor");
        self.expr(inner)
    }

    fn soft(&self, pair: Pair<'_, Rule>) -> Soft {
        let span = self.span(&pair);
        let penalty = kids(pair).into_iter().next().map(|p| self.expr(p));
        Soft { penalty, span }
    }

    fn inst_arg(&self, pair: Pair<'_, Rule>) -> InstArg {
        let span = self.span(&pair);
        let mut k = kids(pair);
        let value = self.expr(k.pop().expect("grammar: argument value"));
        let mut names = k.into_iter().map(|p| self.ident(p));
        let name = names.next().expect("grammar: argument name");
        InstArg {
            name,
            indices: names.collect(),
            value,
            span,
        }
    }

    fn setting(&self, pair: Pair<'_, Rule>) -> Setting {
        let span = self.span(&pair);
        let mut key = None;
        let mut at = None;
        let mut value = None;
        for p in kids(pair) {
            match p.as_rule() {
                Rule::word => key = Some(self.ident(p)),
                Rule::expr => at = Some(self.expr(p)),
                Rule::svalue => value = Some(self.svalue(p)),
                _ => {}
            }
        }
        Setting {
            key: key.expect("grammar: setting key"),
            at,
            value: value.expect("grammar: setting value"),
            span,
        }
    }

    fn svalue(&self, pair: Pair<'_, Rule>) -> SValue {
        let inner = kids(pair).into_iter().next().expect("grammar: value");
        let span = self.span(&inner);
        match inner.as_rule() {
            Rule::smap => SValue::Map(self.smap_entries(inner), span),
            Rule::slist => SValue::List(
                kids(inner).into_iter().map(|p| self.svalue(p)).collect(),
                span,
            ),
            Rule::string => SValue::Text(self.string(inner), span),
            _ => SValue::Expr(self.expr(inner)),
        }
    }

    fn smap_entries(&self, pair: Pair<'_, Rule>) -> Vec<(Expr, SValue)> {
        kids(pair)
            .into_iter()
            .map(|entry| {
                let mut k = kids(entry).into_iter();
                let key = self.expr(k.next().expect("grammar: map key"));
                let value = self.svalue(k.next().expect("grammar: map value"));
                (key, value)
            })
            .collect()
    }

    fn value(&self, pair: Pair<'_, Rule>) -> Value {
        let inner = kids(pair).into_iter().next().expect("grammar: value");
        let span = self.span(&inner);
        match inner.as_rule() {
            Rule::table => Value::Table(self.table_entries(inner), span),
            _ => Value::Expr(self.expr(inner)),
        }
    }

    fn table_entries(&self, table: Pair<'_, Rule>) -> Vec<TableEntry> {
        kids(table)
            .into_iter()
            .map(|entry| {
                let mut key = Vec::new();
                let mut value = None;
                for p in kids(entry) {
                    match p.as_rule() {
                        Rule::table_key => {
                            let first = kids(p.clone()).into_iter().next();
                            match first {
                                Some(t) if t.as_rule() == Rule::key_tuple => {
                                    key = kids(t).into_iter().map(|a| self.set_elem(a)).collect();
                                }
                                _ => key = vec![self.set_elem(p)],
                            }
                        }
                        Rule::table => {
                            let span = self.span(&p);
                            value = Some(TableValue::Table(self.table_entries(p), span));
                        }
                        _ => value = Some(TableValue::Expr(self.expr(p))),
                    }
                }
                TableEntry {
                    key,
                    value: value.expect("grammar: table value"),
                }
            })
            .collect()
    }

    fn set_elem(&self, pair: Pair<'_, Rule>) -> SetElemLit {
        let inner = kids(pair).into_iter().next().expect("grammar: set element");
        let span = self.span(&inner);
        match inner.as_rule() {
            Rule::integer => match inner.as_str().parse::<i64>() {
                Ok(v) => SetElemLit::Int(v, span),
                // Too long for i64: keep it as a symbol so resolution reports it.
                Err(_) => SetElemLit::Sym(self.ident(inner)),
            },
            _ => SetElemLit::Sym(self.ident(inner)),
        }
    }

    fn set_expr(&self, pair: Pair<'_, Rule>) -> SetExpr {
        let span = self.span(&pair);
        let mut k = kids(pair).into_iter();
        let mut acc = self.set_term(k.next().expect("grammar: set term"));
        while let Some(op) = k.next() {
            let op = match op.as_str().trim() {
                "diff" => SetOp::Diff,
                "union" => SetOp::Union,
                _ => SetOp::Inter,
            };
            let rhs = self.set_term(k.next().expect("grammar: set operand"));
            acc = SetExpr::Op(Box::new(acc), op, Box::new(rhs), span);
        }
        acc
    }

    fn set_term(&self, pair: Pair<'_, Rule>) -> SetExpr {
        let span = self.span(&pair);
        match pair.as_rule() {
            Rule::set_range => {
                let mut k = kids(pair).into_iter();
                let lo = self.expr(k.next().expect("grammar: range start"));
                let hi = self.expr(k.next().expect("grammar: range end"));
                SetExpr::Range(Box::new(lo), Box::new(hi), span)
            }
            Rule::set_list => SetExpr::List(
                kids(pair).into_iter().map(|p| self.set_elem(p)).collect(),
                span,
            ),
            Rule::set_name => {
                SetExpr::Name(self.ident(kids(pair).into_iter().next().expect("grammar: set name")))
            }
            Rule::set_expr => self.set_expr(pair),
            r => unreachable!("grammar: unexpected set term {r:?}"),
        }
    }

    fn domain(&self, pair: Pair<'_, Rule>) -> Domain {
        let span = self.span(&pair);
        Domain {
            items: kids(pair)
                .into_iter()
                .map(|p| self.domain_item(p))
                .collect(),
            span,
        }
    }

    fn for_clause(&self, pair: Pair<'_, Rule>) -> Domain {
        self.domain(pair)
    }

    fn domain_item(&self, pair: Pair<'_, Rule>) -> DomainItem {
        match pair.as_rule() {
            Rule::binding => {
                let inner = kids(pair);
                match inner.as_slice() {
                    [only] if only.as_rule() == Rule::anon_set => {
                        let set_pair = kids(only.clone())
                            .into_iter()
                            .next()
                            .expect("grammar: anonymous set");
                        DomainItem::Bind {
                            name: None,
                            set: self.set_expr(set_pair),
                        }
                    }
                    _ => {
                        let mut k = inner.into_iter();
                        let name = self.ident(k.next().expect("grammar: index name"));
                        let set = self.set_expr(k.next().expect("grammar: index set"));
                        DomainItem::Bind {
                            name: Some(name),
                            set,
                        }
                    }
                }
            }
            _ => DomainItem::Cond(self.cond(pair)),
        }
    }

    fn cond(&self, pair: Pair<'_, Rule>) -> Cond {
        let span = self.span(&pair);
        match pair.as_rule() {
            Rule::cond => {
                let mut parts: Vec<Cond> = kids(pair).into_iter().map(|p| self.cond(p)).collect();
                if parts.len() == 1 {
                    parts.remove(0)
                } else {
                    Cond::Or(parts)
                }
            }
            Rule::cond_and => {
                let mut parts: Vec<Cond> = kids(pair).into_iter().map(|p| self.cond(p)).collect();
                if parts.len() == 1 {
                    parts.remove(0)
                } else {
                    Cond::And(parts)
                }
            }
            Rule::cond_not => {
                let k = kids(pair);
                let nots = k.iter().filter(|p| p.as_rule() == Rule::not_kw).count();
                let atom = k
                    .into_iter()
                    .find(|p| p.as_rule() != Rule::not_kw)
                    .expect("grammar: condition");
                let mut c = self.cond(atom);
                for _ in 0..nots {
                    c = Cond::Not(Box::new(c));
                }
                c
            }
            Rule::comparison => {
                let mut k = kids(pair).into_iter();
                let a = self.expr(k.next().expect("grammar: comparison lhs"));
                let op = rel_op(k.next().expect("grammar: comparison op").as_str());
                let b = self.expr(k.next().expect("grammar: comparison rhs"));
                Cond::Cmp(Box::new(a), op, Box::new(b), span)
            }
            r => unreachable!("grammar: unexpected condition {r:?}"),
        }
    }

    fn expr(&self, pair: Pair<'_, Rule>) -> Expr {
        let span = self.span(&pair);
        let inner: Pairs<'_, Rule> = pair.into_inner();
        let operators = inner
            .clone()
            .filter(|p| {
                matches!(
                    p.as_rule(),
                    Rule::add | Rule::sub | Rule::mul | Rule::div | Rule::pow | Rule::neg
                )
            })
            .count();
        let depth = self.depth.get() + 1;
        if operators > MAX_EXPR_OPERATORS || depth > MAX_EXPR_NESTING {
            if self.errors.borrow().is_empty() {
                let what = if operators > MAX_EXPR_OPERATORS {
                    format!("this expression has {operators} operators, more than the {MAX_EXPR_OPERATORS} allowed")
                } else {
                    format!("expressions nest more than {MAX_EXPR_NESTING} levels deep here")
                };
                self.errors.borrow_mut().push(
                    Diagnostic::error(span, what)
                        .with_label("too large")
                        .with_hint("write long sums with `sum{i in SET} ...` and split deep nesting with parameters or functions"),
                );
            }
            return Expr {
                kind: ExprKind::Number(0.0),
                span,
            };
        }
        self.depth.set(depth);
        let e = self.pratt_expr(inner);
        self.depth.set(depth - 1);
        e
    }

    fn pratt_expr(&self, inner: Pairs<'_, Rule>) -> Expr {
        pratt()
            .map_primary(|p| self.primary(p))
            .map_prefix(|op, rhs| {
                let span = self.span(&op).to(rhs.span);
                Expr {
                    kind: ExprKind::Neg(Box::new(rhs)),
                    span,
                }
            })
            .map_infix(|lhs, op, rhs| {
                let bop = match op.as_rule() {
                    Rule::add => BinOp::Add,
                    Rule::sub => BinOp::Sub,
                    Rule::mul => BinOp::Mul,
                    Rule::div => BinOp::Div,
                    _ => BinOp::Pow,
                };
                let span = lhs.span.to(rhs.span);
                Expr {
                    kind: ExprKind::Binary(bop, Box::new(lhs), Box::new(rhs)),
                    span,
                }
            })
            .parse(inner.filter(|p| !is_keyword(p.as_rule())))
    }

    fn primary(&self, pair: Pair<'_, Rule>) -> Expr {
        let span = self.span(&pair);
        let kind = match pair.as_rule() {
            Rule::number => ExprKind::Number(pair.as_str().parse::<f64>().unwrap_or(f64::NAN)),
            Rule::inf => ExprKind::Inf,
            Rule::expr | Rule::term => return self.expr(pair),
            Rule::reference => ExprKind::Ref(self.reference(pair)),
            Rule::der_call => ExprKind::Der(
                self.reference(
                    kids(pair)
                        .into_iter()
                        .next()
                        .expect("grammar: der argument"),
                ),
            ),
            Rule::call => {
                let mut k = kids(pair).into_iter();
                let name = self.ident(k.next().expect("grammar: function name"));
                let args = k.map(|a| self.call_arg(a)).collect();
                ExprKind::Call { name, args }
            }
            Rule::if_expr => {
                let mut k = kids(pair).into_iter();
                let cond = self.cond(k.next().expect("grammar: if condition"));
                let then = self.expr(k.next().expect("grammar: then branch"));
                let otherwise = self.expr(k.next().expect("grammar: else branch"));
                ExprKind::If {
                    cond: Box::new(cond),
                    then: Box::new(then),
                    otherwise: Box::new(otherwise),
                }
            }
            Rule::sum_expr => {
                let dspan = span;
                let mut k = kids(pair);
                let body = self.expr(k.pop().expect("grammar: sum body"));
                let items = k.into_iter().map(|p| self.domain_item(p)).collect();
                ExprKind::Sum {
                    domain: Domain { items, span: dspan },
                    body: Box::new(body),
                }
            }
            r => unreachable!("grammar: unexpected primary {r:?}"),
        };
        Expr { kind, span }
    }

    fn call_arg(&self, pair: Pair<'_, Rule>) -> CallArg {
        let mut name = None;
        let mut value = None;
        for p in kids(pair) {
            match p.as_rule() {
                Rule::word => name = Some(self.ident(p)),
                Rule::smap => {
                    let span = self.span(&p);
                    value = Some(CallValue::Map(self.smap_entries(p), span));
                }
                _ => value = Some(CallValue::Expr(self.expr(p))),
            }
        }
        CallArg {
            name,
            value: value.expect("grammar: argument value"),
        }
    }

    fn reference(&self, pair: Pair<'_, Rule>) -> Reference {
        let mut segments: Vec<Segment> = Vec::new();
        for p in kids(pair) {
            match p.as_rule() {
                Rule::ident => segments.push(Segment {
                    name: self.ident(p),
                    index: None,
                }),
                Rule::index => {
                    let idx = kids(p).into_iter().map(|e| self.expr(e)).collect();
                    if let Some(last) = segments.last_mut() {
                        last.index = Some(idx);
                    }
                }
                _ => {}
            }
        }
        Reference { segments }
    }
}

/// The end of `text[lo..hi]` without trailing whitespace and `#` comments.
fn trim_end(text: &str, lo: usize, hi: usize) -> usize {
    let mut hi = hi.min(text.len());
    loop {
        let trimmed = lo + text[lo..hi].trim_end().len();
        let line_start = text[lo..trimmed].rfind('\n').map_or(lo, |i| lo + i + 1);
        match comment_start(&text[line_start..trimmed]) {
            Some(c) if line_start + c > lo => hi = line_start + c,
            _ => return trimmed,
        }
    }
}

/// Where a `#` comment starts in one line, outside strings.
fn comment_start(line: &str) -> Option<usize> {
    let mut in_string = false;
    for (i, c) in line.char_indices() {
        match c {
            '"' => in_string = !in_string,
            '#' if !in_string => return Some(i),
            _ => {}
        }
    }
    None
}

fn rel_op(s: &str) -> RelOp {
    match s {
        "==" | "=" => RelOp::Eq,
        "!=" => RelOp::Ne,
        "<=" => RelOp::Le,
        ">=" => RelOp::Ge,
        "<" => RelOp::Lt,
        _ => RelOp::Gt,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_ok(text: &str) -> File {
        let (file, diags) = parse_file(FileId(0), text);
        assert!(diags.is_empty(), "unexpected errors: {diags:?}");
        file
    }

    #[test]
    fn precedence_of_power_and_negation() {
        let f = parse_ok("x = -a^2*b + c");
        let Item::Equation(eq) = &f.items[0] else {
            panic!("not an equation")
        };
        // -(a^2)*b + c
        let ExprKind::Binary(BinOp::Add, lhs, _) = &eq.rhs.kind else {
            panic!("top is not +: {:?}", eq.rhs.kind)
        };
        let ExprKind::Binary(BinOp::Mul, neg, _) = &lhs.kind else {
            panic!("not *")
        };
        let ExprKind::Neg(inner) = &neg.kind else {
            panic!("not -")
        };
        assert!(matches!(inner.kind, ExprKind::Binary(BinOp::Pow, _, _)));
    }

    #[test]
    fn statements_need_no_terminator() {
        let f = parse_ok("param a = 1\nparam b = a + 2\nstate x init 1\nder(x) = -a*x\n");
        assert_eq!(f.items.len(), 4);
    }

    #[test]
    fn keyword_prefixes_are_names() {
        let f = parse_ok("param settle = 1\nparam models = settle");
        assert_eq!(f.items.len(), 2);
    }

    #[test]
    fn ranges_are_not_decimals() {
        let f = parse_ok("set S = 1..10");
        assert!(matches!(
            &f.items[0],
            Item::Set(SetDecl {
                value: SetExpr::Range(..),
                ..
            })
        ));
    }

    #[test]
    fn several_errors_are_reported() {
        let (_, diags) = parse_file(
            FileId(0),
            "param a = \nparam b = 2\nparam c = * 3\nparam d = 4\n",
        );
        assert_eq!(diags.len(), 2, "{diags:?}");
        assert!(
            diags[0].message.contains("expected an expression"),
            "{}",
            diags[0].message
        );
    }
}
