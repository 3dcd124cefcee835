//! References: names looked up lexically, indexed, to variables, parameters and inputs.

use super::*;

impl<'a> Resolver<'a> {
    /// A reference to a named expression (cost, `let`, objective), which
    /// takes no index.
    fn named(
        &mut self,
        scope: usize,
        name: &'a Ident,
        expr: &'a ast::Expr,
        seg: &'a Segment,
    ) -> R<Target<'a>> {
        if let Some(idx) = &seg.index {
            return Err(self.err(
                Diagnostic::error(idx[0].span, format!("`{}` is not indexed", name.name))
                    .with_label("unexpected index"),
            ));
        }
        Ok(Target::Named(scope, name, expr))
    }

    pub(super) fn resolve_ref(
        &mut self,
        scope: usize,
        env: &Env,
        r: &'a Reference,
    ) -> R<Target<'a>> {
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
                Decl::Cost(c) | Decl::Let(c) => self.named(dscope, &c.name, &c.expr, seg),
                Decl::Objective(name, o) => self.named(dscope, name, &o.expr, seg),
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

    pub(super) fn out_of_range(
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

    pub(super) fn eval_index(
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
}
