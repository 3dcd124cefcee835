//! Scenarios and setpoints: inheritance, settings checked by `lang::scenario`, the setpoint.

use super::*;

impl<'a> Resolver<'a> {
    pub(super) fn finish_global(&mut self) {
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
    pub(super) fn effective_settings(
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
    /// A path given in the model file, as seen from the working directory
    /// (relative to the model file's folder).
    pub(crate) fn beside_model(&self, path: &str, span: Span) -> String {
        let model_path = &self.r.sources.file(span.file).path;
        let dir = std::path::Path::new(model_path)
            .parent()
            .unwrap_or(std::path::Path::new(""));
        dir.join(path).to_string_lossy().to_string()
    }

    /// A file beside the model, read whole; a failure points at the file name
    /// in the model (`label` says what the file is for).
    fn read_beside_model(
        &mut self,
        path: &str,
        span: Span,
        label: &str,
    ) -> R<(std::path::PathBuf, String)> {
        let full = std::path::PathBuf::from(self.beside_model(path, span));
        match std::fs::read_to_string(&full) {
            Ok(text) => Ok((full, text)),
            Err(e) => Err(self.r.err(
                Diagnostic::error(span, format!("cannot read `{}`: {e}", full.display()))
                    .with_label(label.to_string())
                    .with_hint("the path is relative to the model file's folder"),
            )),
        }
    }

    /// A profile's (time, value) points from a CSV file beside the model
    /// (two columns; a first line that is not numbers is a header).
    pub(crate) fn series_file(&mut self, path: &str, span: Span) -> R<Vec<(f64, f64)>> {
        let (full, text) = self.read_beside_model(path, span, "profile file")?;
        let mut points = Vec::new();
        for (n, line) in text.lines().enumerate() {
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            if line.trim().is_empty() {
                continue;
            }
            let numbers: Option<Vec<f64>> = fields.iter().map(|f| f.parse().ok()).collect();
            match numbers.as_deref() {
                Some([t, v]) if t.is_finite() && v.is_finite() => points.push((*t, *v)),
                None if n == 0 => {}
                _ => {
                    return Err(self.r.err(
                        Diagnostic::error(
                            span,
                            format!(
                                "{}:{}: expected two numbers `time, value`, found `{line}`",
                                full.display(),
                                n + 1
                            ),
                        )
                        .with_label("in this profile file"),
                    ))
                }
            }
        }
        if points.is_empty() {
            return Err(self.r.err(
                Diagnostic::error(
                    span,
                    format!("`{}` has no `time, value` lines", full.display()),
                )
                .with_label("empty profile"),
            ));
        }
        Ok(points)
    }

    /// A point's values from a CSV file beside the model: one `name, value`
    /// line per variable, the variable's own name (`col1.x[1,A]`, the run
    /// CSVs' column without its unit, so the value is what follows the last
    /// comma); `#`
    /// lines are comments and a first line whose value is not a number is a
    /// header. For operating points that come as data (a historian's
    /// snapshot, another tool's initial state) rather than as equations.
    pub(crate) fn point_file(&mut self, path: &str, span: Span) -> R<Vec<(VarId, f64)>> {
        let key = self.beside_model(path, span);
        if let Some(done) = self.r.point_files.get(&key) {
            return done.clone();
        }
        let read = self.read_point_file(path, span);
        self.r.point_files.insert(key, read.clone());
        read
    }

    fn read_point_file(&mut self, path: &str, span: Span) -> R<Vec<(VarId, f64)>> {
        let (full, text) = self.read_beside_model(path, span, "point file")?;
        let index: HashMap<&str, usize> = (self.r.model.vars.iter().enumerate())
            .map(|(i, v)| (v.name.as_str(), i))
            .collect();
        let mut out: Vec<(VarId, f64)> = Vec::new();
        let mut missing_indices: Vec<String> = Vec::new();
        let mut header_possible = true;
        for (n, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let first_line = std::mem::replace(&mut header_possible, false);
            let at = |what: String| format!("{}:{}: {what}", full.display(), n + 1);
            let Some((name, value)) = line.rsplit_once(',') else {
                return Err(self.r.err(
                    Diagnostic::error(span, at(format!("expected `name, value`, found `{line}`")))
                        .with_label("in this point file"),
                ));
            };
            let name = name.trim().trim_matches('"').trim();
            let Ok(x) = value.trim().parse::<f64>() else {
                if first_line {
                    continue; // a header
                }
                return Err(self.r.err(
                    Diagnostic::error(
                        span,
                        at(format!(
                            "`{}` is not a number (the value of `{name}`)",
                            value.trim()
                        )),
                    )
                    .with_label("in this point file"),
                ));
            };
            if !x.is_finite() {
                return Err(self.r.err(
                    Diagnostic::error(span, at(format!("the value of `{name}` is not finite")))
                        .with_label("in this point file"),
                ));
            }
            let vars = &self.r.model.vars;
            let Some(&v) = index.get(name) else {
                if name.contains('[') && vars.iter().any(|v| same_family(&v.name, name)) {
                    // An index this model does not have at these parameter
                    // values (a file written for NT = 41 read with NT = 11).
                    missing_indices.push(name.to_string());
                    continue;
                }
                let mut d =
                    Diagnostic::error(span, at(format!("the model has no variable `{name}`")))
                        .with_label("in this point file");
                if let Some(c) = closest(name, vars.iter().map(|v| v.name.as_str())) {
                    d = d.with_hint(format!("did you mean `{c}`?"));
                }
                return Err(self.r.err(d));
            };
            let v = VarId(v as u32);
            if out.iter().any(|(w, _)| *w == v) {
                return Err(self.r.err(
                    Diagnostic::error(span, at(format!("`{name}` is given twice")))
                        .with_label("in this point file"),
                ));
            }
            out.push((v, x));
        }
        if let Some(first) = missing_indices.first() {
            self.warn(
                Diagnostic::warning(
                    span,
                    format!(
                        "`{}`: {} of its names are of indices the model does not have at these parameter values (the first: `{first}`); they are left out",
                        full.display(),
                        missing_indices.len()
                    ),
                )
                .with_label("in this point file")
                .with_hint("the file was written for other parameter values (a `--param` override?)"),
            );
        }
        if out.is_empty() {
            return Err(self.r.err(
                Diagnostic::error(
                    span,
                    format!("`{}` has no `name, value` lines", full.display()),
                )
                .with_label("empty point file"),
            ));
        }
        Ok(out)
    }

    /// A parameter named by a reference in the file scope: its flat name.
    pub(crate) fn param(&mut self, e: &'a ast::Expr) -> R<String> {
        let ExprKind::Ref(r) = &e.kind else {
            return Err(self.r.err(
                Diagnostic::error(e.span, "expected a parameter name").with_label("not a name"),
            ));
        };
        match self.r.resolve_ref(0, &Env::default(), r)? {
            Target::Param(p) => Ok(self.r.model.params[p.index()].name.clone()),
            _ => Err(self.r.err(
                Diagnostic::error(e.span, "expected a parameter of the model")
                    .with_label("not a parameter")
                    .with_hint(
                        "plant_params gives the plant other parameter values: `{alpha = 1.05}`",
                    ),
            )),
        }
    }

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

    /// A cost of the model, by its flat name; a file-scope `let` named in
    /// an objective becomes a stage cost of that name.
    pub(crate) fn cost(&mut self, name: &Ident) -> R<model::CostId> {
        if let Some(id) = self.r.model.cost_by_name(&name.name) {
            return Ok(id);
        }
        if let Some((scope, Decl::Let(d))) = self.r.lookup(0, &name.name) {
            let expr = self.r.lower_named(scope, &d.name, &d.expr)?;
            self.r.model.costs.push(model::Cost {
                name: d.name.name.clone(),
                terminal: false,
                expr,
                span: d.span,
            });
            return Ok(model::CostId(self.r.model.costs.len() as u32 - 1));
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

/// Whether two indexed names are of one family (`col1.x[12,A]` and
/// `col1.x[1,A]`): the same name before the brackets.
fn same_family(a: &str, b: &str) -> bool {
    match (a.split_once('['), b.split_once('[')) {
        (Some((fa, _)), Some((fb, _))) => fa == fb,
        _ => false,
    }
}
