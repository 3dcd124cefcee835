//! Lowering: expressions to the flat model's, sums and functions expanded.

use super::*;

impl<'a> Resolver<'a> {
    pub(super) fn lower_items(&mut self, scope: usize) {
        let items = self.scopes[scope].items.clone();
        for item in items {
            match item {
                Item::Equation(eq) => {
                    let _ = self.lower_equation(scope, eq);
                }
                Item::Cost(c) => {
                    if let Ok(expr) = self.lower_named(scope, &c.name, &c.expr) {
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
    pub(super) fn check_function(&mut self, f: &'a FunctionDecl) {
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

    /// A cost's, defined expression's or objective's expression, lowered in
    /// its own scope wherever it is used (inlined); a cycle is an error.
    pub(super) fn lower_named(
        &mut self,
        scope: usize,
        name: &'a Ident,
        expr: &'a ast::Expr,
    ) -> R<FExpr> {
        let key = (scope, name.name.clone());
        if self.cost_stack.contains(&key) {
            return Err(self.err(
                Diagnostic::error(
                    name.span,
                    format!("`{}` is defined in terms of itself", name.name),
                )
                .with_hint("break the cycle"),
            ));
        }
        self.cost_stack.push(key);
        let r = self.lower(scope, &Env::default(), expr, false);
        self.cost_stack.pop();
        r
    }

    pub(super) fn lower_equation(&mut self, scope: usize, eq: &'a EquationDecl) -> R<()> {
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
    pub(super) fn equation_name(
        &self,
        prefix: &str,
        lhs: &FExpr,
        span: Span,
        key: &[Elem],
    ) -> String {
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

    pub(super) fn line(&self, span: Span) -> usize {
        self.sources.file(span.file).line_col(span.lo as usize).0
    }

    pub(super) fn unique_name(&mut self, name: String) -> String {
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

    pub(super) fn lower_constraint(&mut self, scope: usize, c: &'a ConstraintDecl) -> R<()> {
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
    pub(super) fn normalize_constraint(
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
    pub(super) fn lower(
        &mut self,
        scope: usize,
        env: &Env,
        e: &'a ast::Expr,
        allow_der: bool,
    ) -> R<FExpr> {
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
                    Target::Named(nscope, name, expr) => {
                        self.enter(e.span)?;
                        let r = self.lower_named(nscope, name, expr);
                        self.depth -= 1;
                        r?
                    }
                }
            }
        })
    }

    pub(super) fn lower_call(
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
            return Ok(FExpr::Setpoint(
                self.variable_argument(scope, env, "ss", values[0])?,
            ));
        }
        if name.name == "delta" {
            self.check_arity(name, 1, values.len())?;
            let arg = values[0];
            let u = self.variable_argument(scope, env, "delta", arg)?;
            let var = &self.model.vars[u.index()];
            if var.kind != model::VarKind::Control {
                return Err(self.err(
                    Diagnostic::error(
                        arg.span,
                        format!("`delta()` takes a control; `{}` is not one", var.name),
                    )
                    .with_label("not a control")
                    .with_hint(
                        "delta(u) is u minus its value in the previous element: a move of a control",
                    ),
                ));
            }
            return Ok(FExpr::Binary(
                model::BinOp::Sub,
                Box::new(FExpr::Var(u)),
                Box::new(FExpr::Previous(u)),
            ));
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

    /// The variable a built-in such as `ss()` or `delta()` is applied to:
    /// a reference to a variable, or a block input bound to one.
    fn variable_argument(
        &mut self,
        scope: usize,
        env: &Env,
        func: &str,
        arg: &'a ast::Expr,
    ) -> R<VarId> {
        let ExprKind::Ref(r) = &arg.kind else {
            return Err(self.err(
                Diagnostic::error(arg.span, format!("`{func}()` takes a variable"))
                    .with_label("not a variable"),
            ));
        };
        match self.resolve_ref(scope, env, r)? {
            Target::Var(v) => Ok(v),
            Target::Input(child, a, aenv) => {
                let caller = self.scopes[child].caller.unwrap_or(0);
                match self.lower(caller, &aenv, &a.value, false)? {
                    FExpr::Var(v) => Ok(v),
                    _ => Err(self.err(
                        Diagnostic::error(
                            arg.span,
                            format!("`{func}()` takes a variable; this input is an expression"),
                        )
                        .with_note(a.span, "the input is given here"),
                    )),
                }
            }
            _ => Err(self.err(
                Diagnostic::error(arg.span, format!("`{func}()` takes a variable"))
                    .with_label("not a variable"),
            )),
        }
    }
}
