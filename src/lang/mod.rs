//! The front end: `.nmpc` text to a checked flat [`Model`](crate::model::Model).
//!
//! Stages: [`parse`] (text to AST, with recovery), [`load`] (`use` of libraries),
//! [`resolve`] (names, indices, blocks: the flat model), [`scenario`] (typed
//! scenario settings), [`check`] (structural checks). Nothing here prints.

pub mod ast;
pub mod check;
pub mod diag;
pub mod load;
pub mod parse;
pub mod resolve;
pub mod scenario;
pub mod source;

use crate::model::Model;
use diag::{has_errors, Diagnostic};
use source::{Sources, Span};

pub use resolve::Options;

/// The outcome of compiling one file: the model if there was no error, all
/// diagnostics (warnings too), and the sources they point into.
pub struct Compiled {
    pub sources: Sources,
    pub model: Option<Model>,
    pub diags: Vec<Diagnostic>,
}

/// Compile model text: parse, load libraries, resolve, check.
pub fn compile_text(path: &str, text: String, opts: &Options) -> Compiled {
    let loaded = load::load(path, text);
    if has_errors(&loaded.diags) {
        return Compiled {
            sources: loaded.sources,
            model: None,
            diags: loaded.diags,
        };
    }
    let file_span = Span::new(loaded.main_id, 0, 0);
    let libs: Vec<&ast::File> = loaded.libraries.iter().collect();
    let resolved = resolve::resolve(&loaded.main, &libs, &loaded.sources, file_span, opts);
    let mut diags = loaded.diags;
    diags.extend(resolved.diags);
    let model = match resolved.model {
        Some(m) => {
            let checks = check::check(&m);
            let failed = has_errors(&checks);
            diags.extend(checks);
            (!failed).then_some(m)
        }
        None => None,
    };
    Compiled {
        sources: loaded.sources,
        model,
        diags,
    }
}
