//! Domains: index tuples over sets with conditions, bounded.

use super::*;

impl<'a> Resolver<'a> {
    /// Expand a domain: every combination of its bindings that passes its
    /// conditions, as environments extending `env`, with the index tuple of each.
    pub(super) fn expand(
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

    pub(super) fn expand_opt(&mut self, scope: usize, domain: &'a Option<Domain>) -> R<Expansion> {
        match domain {
            Some(d) => self.expand(scope, &Env::default(), &d.items, d.span),
            None => Ok((Vec::new(), vec![(Vec::new(), Env::default())])),
        }
    }
}
