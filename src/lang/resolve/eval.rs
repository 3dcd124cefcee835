//! Compile-time evaluation: parameter and index expressions to numbers and elements.

use super::*;

impl<'a> Resolver<'a> {
    pub(super) fn eval_int(&mut self, scope: usize, env: &Env, e: &'a ast::Expr) -> R<i64> {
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
    pub(super) fn soft_penalty(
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
    pub(super) fn scale_factor(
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

    pub(super) fn eval_num(&mut self, scope: usize, env: &Env, e: &'a ast::Expr) -> R<f64> {
        match self.eval_const(scope, env, e)? {
            CVal::Num(v) => Ok(v),
            CVal::Sym(s) => Err(self.err(
                Diagnostic::error(e.span, format!("expected a number, found the symbol `{s}`"))
                    .with_label("a set element, not a number"),
            )),
        }
    }

    /// Evaluate an expression that must be known at compile time.
    pub(super) fn eval_const(&mut self, scope: usize, env: &Env, e: &'a ast::Expr) -> R<CVal> {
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
                    Target::Named(_, name, _) => Err(self.err(
                        Diagnostic::error(e.span, format!("`{}` is an expression of the model's variables, used where a value known at compile time is required", name.name))
                            .with_label("not a constant"),
                    )),
                }
            }
        }
    }

    pub(super) fn not_constant(&mut self, span: Span, why: &str) -> Reported {
        self.err(
            Diagnostic::error(span, "a value known at compile time is required here")
                .with_label(why.to_string())
                .with_hint("bounds, set sizes, indices, conditions and parameter values may use only numbers, parameters and index names"),
        )
    }

    pub(super) fn eval_call_const(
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

    pub(super) fn enter(&mut self, span: Span) -> R<()> {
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

    pub(super) fn positional_args(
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

    pub(super) fn check_arity(&mut self, name: &Ident, want: usize, got: usize) -> R<()> {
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

    pub(super) fn user_function(
        &mut self,
        scope: usize,
        env: &Env,
        name: &'a Ident,
    ) -> R<&'a FunctionDecl> {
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

    pub(super) fn eval_cond(&mut self, scope: usize, env: &Env, c: &'a Cond) -> R<bool> {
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
    pub(super) fn const_value(&self, e: &FExpr) -> Option<f64> {
        Some(match e {
            FExpr::Const(c) => *c,
            FExpr::Param(p) => self.model.params[p.index()].value,
            FExpr::Var(_) | FExpr::Der(_) | FExpr::Setpoint(_) | FExpr::Previous(_) => return None,
            FExpr::Neg(a) => -self.const_value(a)?,
            FExpr::Binary(op, a, b) => op.eval(self.const_value(a)?, self.const_value(b)?),
            FExpr::Call(f, a) => f.eval(self.const_value(a)?),
            FExpr::Shared(a) => self.const_value(a)?,
        })
    }
}
