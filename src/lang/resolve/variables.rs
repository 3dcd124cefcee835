//! Variables: declarations expanded over their domains, with bounds, initial values and scales.

use super::*;

impl<'a> Resolver<'a> {
    pub(super) fn declare_vars(&mut self, scope: usize) {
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

    pub(super) fn declare_var(&mut self, scope: usize, v: &'a VarDecl) -> R<Family<VarId>> {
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
}
