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

/// Stack for the front end's thread: parsing and resolution recurse over
/// expressions, whose depth the parser bounds (see [`parse::MAX_EXPR_NESTING`]).
const STACK_BYTES: usize = 256 << 20;

/// Compile model text: parse, load libraries, resolve, check. Runs on a thread
/// with a large stack so that deeply nested input is an error, never a crash.
pub fn compile_text(path: &str, text: String, opts: &Options) -> Compiled {
    let (p, o) = (path.to_string(), opts.clone());
    let worker = std::thread::Builder::new()
        .name("nmpcc-front-end".into())
        .stack_size(STACK_BYTES)
        .spawn(move || compile_text_here(&p, text, &o));
    match worker {
        Ok(handle) => match handle.join() {
            Ok(c) => c,
            Err(panic) => std::panic::resume_unwind(panic),
        },
        Err(_) => unreachable_without_threads(),
    }
}

#[cold]
fn unreachable_without_threads() -> Compiled {
    // Spawning fails only when the OS refuses a thread; there is no text left to
    // compile here, so report that plainly.
    let mut sources = Sources::new();
    let id = sources.add("<nmpcc>", "");
    Compiled {
        sources,
        model: None,
        diags: vec![Diagnostic::error(
            Span::new(id, 0, 0),
            "cannot start the compiler thread (out of memory?)",
        )],
    }
}

/// [`compile_text`] on the current thread (whose stack must be large enough).
pub fn compile_text_here(path: &str, text: String, opts: &Options) -> Compiled {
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
