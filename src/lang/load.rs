//! Reading a model file and the libraries it `use`s.
//!
//! Invariant: `use "NAME"` reads only from the model's own folder or from the
//! standard library embedded in the binary (so `nmpcc` works from any directory);
//! absolute paths and `..` are refused.

use crate::lang::ast;
use crate::lang::diag::Diagnostic;
use crate::lang::parse::parse_file;
use crate::lang::source::{FileId, Sources, Span};
use std::path::{Component, Path, PathBuf};

/// The standard library, compiled into the binary.
pub(crate) const STDLIB: &[(&str, &str)] = &[
    (
        "distillation.nmpc",
        include_str!("../../stdlib/distillation.nmpc"),
    ),
    ("smooth.nmpc", include_str!("../../stdlib/smooth.nmpc")),
];

pub(crate) struct Loaded {
    pub sources: Sources,
    pub main: ast::File,
    pub main_id: FileId,
    pub libraries: Vec<ast::File>,
    pub diags: Vec<Diagnostic>,
}

/// Parse `text` (the contents of `path`) and every library it uses.
pub(crate) fn load(path: &str, text: String) -> Loaded {
    let mut sources = Sources::new();
    let main_id = sources.add(path, text);
    let (main, mut diags) = parse_file(main_id, &sources.file(main_id).text);
    let folder = Path::new(path)
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default();
    let mut libraries = Vec::new();
    let mut loaded: Vec<String> = Vec::new();
    let mut queue: Vec<(ast::UseDecl, bool)> = uses(&main).into_iter().map(|u| (u, true)).collect();
    while let Some((u, from_main)) = queue.pop() {
        let key = u.path.clone();
        if loaded.contains(&key) {
            continue;
        }
        match read_library(&folder, &u.path, u.span) {
            Ok((shown, text)) => {
                loaded.push(key);
                let id = sources.add(shown, text);
                let (lib, lib_diags) = parse_file(id, &sources.file(id).text);
                diags.extend(lib_diags);
                queue.extend(uses(&lib).into_iter().map(|u| (u, false)));
                libraries.push(lib);
            }
            Err(d) => {
                let _ = from_main;
                diags.push(d);
            }
        }
    }
    Loaded {
        sources,
        main,
        main_id,
        libraries,
        diags,
    }
}

fn uses(file: &ast::File) -> Vec<ast::UseDecl> {
    file.items
        .iter()
        .filter_map(|i| match i {
            ast::Item::Use(u) => Some(u.clone()),
            _ => None,
        })
        .collect()
}

fn read_library(folder: &Path, name: &str, span: Span) -> Result<(String, String), Diagnostic> {
    let rel = Path::new(name);
    let plain = !name.is_empty() && rel.components().all(|c| matches!(c, Component::Normal(_)));
    if !plain {
        return Err(Diagnostic::error(span, format!("`use \"{name}\"`: only files in the model's folder or the standard library can be used"))
            .with_label("not a plain relative path")
            .with_hint("write `use \"file.nmpc\"` without `..` or an absolute path"));
    }
    let local: PathBuf = folder.join(rel);
    if local.is_file() {
        return std::fs::read_to_string(&local)
            .map(|t| (local.display().to_string(), t))
            .map_err(|e| {
                Diagnostic::error(span, format!("cannot read `{}`: {e}", local.display()))
                    .with_label("unreadable")
            });
    }
    if let Some((_, text)) = STDLIB.iter().find(|(n, _)| *n == name) {
        return Ok((format!("stdlib/{name}"), text.to_string()));
    }
    let names: Vec<&str> = STDLIB.iter().map(|(n, _)| *n).collect();
    Err(Diagnostic::error(
        span,
        format!("no file `{name}` in the model's folder or the standard library"),
    )
    .with_label("not found")
    .with_hint(format!("the standard library has: {}", names.join(", "))))
}
