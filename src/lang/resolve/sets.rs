//! Sets: literal, ranges and set expressions, evaluated once and bounded.

use super::*;

impl<'a> Resolver<'a> {
    pub(super) fn set_by_name(&mut self, scope: usize, env: &Env, name: &Ident) -> R<SetVal> {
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

    pub(super) fn set_value(&mut self, scope: usize, decl: &'a SetDecl) -> R<SetVal> {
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

    pub(super) fn eval_set(&mut self, scope: usize, env: &Env, s: &'a SetExpr) -> R<SetVal> {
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
}
