//! Parameters and block inputs: tables, defaults, overrides, evaluated on demand with cycle detection.

use super::*;

impl<'a> Resolver<'a> {
    pub(super) fn param_family(
        &mut self,
        scope: usize,
        decl: &'a ParamDecl,
    ) -> R<Rc<Family<ParamId>>> {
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

    pub(super) fn eval_param(
        &mut self,
        scope: usize,
        decl: &'a ParamDecl,
    ) -> R<Rc<Family<ParamId>>> {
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
    pub(super) fn eval_value(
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
    pub(super) fn table_level(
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
        if depth >= shape.dims {
            // A table for a name without (more) indices: `state x init [1, 2]`.
            return Err(self.err(
                Diagnostic::error(
                    span,
                    format!(
                        "a table for `{}{}`, which has no index to give values for",
                        shape.name.name,
                        fmt_index(prefix)
                    ),
                )
                .with_label("not indexed")
                .with_hint("give one number, or declare the indices: `x[i in 1..3]`"),
            ));
        }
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

    pub(super) fn table_value(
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

    pub(super) fn input_family(&mut self, scope: usize, decl: &'a InputDecl) -> R<Rc<Family<()>>> {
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
}
