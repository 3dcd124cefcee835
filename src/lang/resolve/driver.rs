//! The driver: a file's items in order, models and blocks instantiated, equations, costs and constraints flattened.

use super::*;

impl<'a> Resolver<'a> {
    pub(super) fn run(&mut self, main: &'a ast::File, libraries: &[&'a ast::File]) {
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
                Item::TimeUnit(unit, span) => {
                    if self.model.time_unit.is_some() {
                        self.diags.push(
                            Diagnostic::error(*span, "`time_unit` is given twice")
                                .with_label("a model has one unit of time"),
                        );
                    }
                    self.model.time_unit = Some(unit.clone());
                }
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

    pub(super) fn collect_decls(&mut self, scope: usize) {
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
                Item::Let(d) => (&d.name, Decl::Let(d)),
                Item::Objective(o) => match &o.name {
                    Some(name) => (name, Decl::Objective(name, o)),
                    None => continue,
                },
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

    pub(super) fn collect_symbols(&mut self) {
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

    pub(super) fn build_instances(&mut self, scope: usize, stack: &mut Vec<&'a str>) {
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

    pub(super) fn find_block(&mut self, scope: usize, name: &Ident) -> Option<&'a BlockDecl> {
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

    pub(super) fn bind_args(&mut self, child: usize, inst: &'a InstanceDecl, block: &'a BlockDecl) {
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
    pub(super) fn lookup(&self, scope: usize, name: &str) -> Option<(usize, Decl<'a>)> {
        if let Some(d) = self.scopes[scope].decls.get(name) {
            return Some((scope, *d));
        }
        let parent = self.scopes[scope].parent?;
        match self.scopes[parent].decls.get(name) {
            Some(d) if d.visible_in_blocks() => Some((parent, *d)),
            _ => None,
        }
    }

    pub(super) fn undefined(&mut self, scope: usize, env: &Env, name: &Ident) -> Reported {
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
}
