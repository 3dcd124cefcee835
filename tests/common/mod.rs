//! Helpers shared by the integration tests.
#![allow(dead_code)]

use nmpcc::lang::{self, diag, Compiled, Options};
use std::path::PathBuf;

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Compile a file of the repository, named by its path relative to the root (so
/// diagnostics and snapshots show that path and not the machine's).
pub fn compile_repo_file(rel: &str, opts: &Options) -> Compiled {
    let text = std::fs::read_to_string(root().join(rel)).expect("repository file");
    compile_at(rel, text, opts)
}

/// Compile `text` as if it were the file `rel` of the repository (so `use` finds
/// the files next to it), showing `rel` in diagnostics. Cargo runs integration
/// tests from the package root, so relative paths resolve there.
pub fn compile_at(rel: &str, text: String, opts: &Options) -> Compiled {
    lang::compile_text(rel, text, opts)
}

pub fn rendered(c: &Compiled) -> String {
    diag::render(&c.sources, &c.diags, false)
}

/// Files under a repository folder with the given extension, sorted.
pub fn files_in(rel: &str, ext: &str) -> Vec<String> {
    let mut out: Vec<String> = std::fs::read_dir(root().join(rel))
        .expect("folder")
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == ext))
        .map(|p| {
            format!(
                "{rel}/{}",
                p.file_name().unwrap_or_default().to_string_lossy()
            )
        })
        .collect();
    out.sort();
    out
}

/// A model's kernels and their native code, as every numeric test needs them.
pub fn kernels(
    model: &nmpcc::model::Model,
) -> (
    nmpcc::expr::kernel::KernelSet,
    nmpcc::jit::kernels::Evaluator,
) {
    let set = nmpcc::expr::kernel::build(model);
    let ev = nmpcc::jit::kernels::Evaluator::new(&set, true, &nmpcc::jit::JitOptions::default())
        .expect("native code");
    (set, ev)
}
#[allow(dead_code)]
pub mod nlbin;
