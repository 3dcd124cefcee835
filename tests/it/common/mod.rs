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

/// [`compile_at`] with no options, to native code through the front door;
/// a model that does not compile fails the test with its diagnostics.
pub fn compiled_at(path: &str, text: String) -> nmpcc::pipeline::CompiledModel {
    let c = compile_at(path, text, &Options::default());
    let Some(model) = c.model.clone() else {
        panic!("{path}: {}", rendered(&c));
    };
    nmpcc::pipeline::CompiledModel::new(model, c.sources, true).expect("native code")
}

/// do-mpc's CSTR (models/external/dompc_cstr.nmpc) with scale factors on
/// its heat duty and temperatures, so that the solver works in scaled units
/// and its steps are turned back into the model's; `extra` is appended.
pub fn dompc_cstr_with_scale_factors(extra: &str) -> nmpcc::pipeline::CompiledModel {
    let rel = "models/external/dompc_cstr.nmpc";
    let text = std::fs::read_to_string(root().join(rel))
        .expect("repository file")
        .replace("init -4495.7 unit", "init -4495.7 scale 1e-3 unit")
        .replace("init 134.14 unit", "init 134.14 scale 0.01 unit")
        .replace("init 130.0 unit", "init 130.0 scale 0.01 unit")
        + extra;
    assert_eq!(
        text.matches(" scale ").count(),
        3,
        "the three declarations changed"
    );
    compiled_at(rel, text)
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
pub fn code(model: &nmpcc::model::Model) -> nmpcc::jit::ModelCode {
    nmpcc::jit::ModelCode::new(model.clone(), true).expect("native code")
}
/// A repository model compiled to native code through the front door, as
/// the command line compiles it.
pub fn compiled(rel: &str) -> nmpcc::pipeline::CompiledModel {
    let c = compile_repo_file(rel, &Options::default());
    let Some(model) = c.model.clone() else {
        panic!("{rel}: {}", rendered(&c));
    };
    nmpcc::pipeline::CompiledModel::new(model, c.sources, true).expect("native code")
}

#[allow(dead_code)]
pub mod nlbin;

/// Run the `nmpcc` binary from the repository root: exit code, stdout, stderr.
pub fn nmpcc(args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_nmpcc"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run nmpcc");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// `nmpcc ARGS --json`'s JSON, the run required to succeed.
pub fn nmpcc_json(args: &[&str]) -> serde_json::Value {
    let mut all = args.to_vec();
    all.push("--json");
    let (code, out, err) = nmpcc(&all);
    assert_eq!(code, 0, "nmpcc {args:?}: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("nmpcc {args:?}: {e}: {out}"))
}

/// IPOPT (benches/ipopt_nl.py, CasADi) on an .nl file with exact bounds: its
/// JSON line.
pub fn ipopt_nl(nl: &std::path::Path) -> serde_json::Value {
    ipopt(nl, &[])
}

/// IPOPT on an .nl file with exact bounds (as nmpcc keeps its elastic
/// slacks') and the script's further options `extra`: its JSON line.
pub fn ipopt(nl: &std::path::Path, extra: &[&str]) -> serde_json::Value {
    let out = std::process::Command::new("python3")
        .arg("benches/ipopt_nl.py")
        .arg(nl)
        .args(["--bound-relax-factor", "0"])
        .args(extra)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("python3 (pip install casadi)");
    let stdout = String::from_utf8_lossy(&out.stdout);
    serde_json::from_str(stdout.lines().last().unwrap_or_default()).unwrap_or_else(|_| {
        panic!(
            "ipopt_nl.py: {stdout}\n{}",
            String::from_utf8_lossy(&out.stderr)
        )
    })
}

/// A repository model, required to compile.
pub fn model(rel: &str) -> nmpcc::model::Model {
    let c = compile_repo_file(rel, &Options::default());
    match c.model {
        Some(m) => m,
        None => panic!("{rel}: {}", rendered(&c)),
    }
}
