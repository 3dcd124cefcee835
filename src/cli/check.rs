//! `nmpcc check FILE...`: parse and check models (and `.nl` files); one
//! summary line or JSON object per file.

use super::{compile, is_nl_file, parse_overrides, print_diags, ModelArgs};
use nmpcc::lang::diag;
use nmpcc::report;

#[derive(clap::Args)]
pub struct Args {
    #[arg(required = true)]
    files: Vec<String>,
    /// Print one JSON object per file instead
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    model: ModelArgs,
}

pub fn run(args: Args) -> Result<bool, String> {
    let opts = parse_overrides(&args.model)?;
    let mut ok = true;
    for path in &args.files {
        ok &= if is_nl_file(path) {
            check_nl(path, args.json)?
        } else {
            check_model(path, &opts, args.json)?
        };
    }
    Ok(ok)
}

fn check_model(path: &str, opts: &nmpcc::lang::Options, json: bool) -> Result<bool, String> {
    let mut compiled = match compile(path, opts) {
        Ok(c) => c,
        Err(msg) => return Ok(unreadable(path, &msg, json)),
    };
    if let Some(m) = &compiled.model {
        let extra = nmpcc::pipeline::solver_setting_diagnostics(m);
        if !extra.is_empty() {
            compiled.diags.extend(extra);
            compiled.model = None;
        }
    }
    if let Some(m) = &compiled.model {
        compiled
            .diags
            .extend(nmpcc::pipeline::setpoint_diagnostics(m).map_err(|e| e.to_string())?);
        compiled
            .diags
            .extend(nmpcc::pipeline::stabilizing_diagnostics(m));
        compiled
            .diags
            .extend(nmpcc::pipeline::scaling_diagnostics(m));
        compiled
            .diags
            .extend(nmpcc::pipeline::row_scaling_diagnostics(m).map_err(|e| e.to_string())?);
    }
    print_diags(&compiled);
    let errors = compiled.diags.iter().filter(|d| d.is_error()).count();
    let warnings = compiled.diags.len() - errors;
    let diags_json = || -> Vec<diag::DiagnosticJson> {
        compiled
            .diags
            .iter()
            .map(|d| diag::to_json(&compiled.sources, d))
            .collect()
    };
    match &compiled.model {
        Some(m) => {
            let s = m.summary();
            if json {
                let mut v = serde_json::to_value(&s).map_err(|e| e.to_string())?;
                v["file"] = serde_json::json!(path);
                v["ok"] = serde_json::json!(true);
                v["warnings"] = serde_json::json!(diags_json());
                println!("{v}");
            } else {
                println!("{}", report::check_line(path, m, &s, warnings));
            }
            Ok(true)
        }
        None => {
            if json {
                println!(
                    "{}",
                    serde_json::json!({"file": path, "ok": false, "diagnostics": diags_json()})
                );
            } else {
                println!("failed {path}: {errors} error(s)");
            }
            Ok(false)
        }
    }
}

/// `nmpcc check FILE.nl`: read the file, print its sizes (or the error).
fn check_nl(path: &str, json: bool) -> Result<bool, String> {
    match nmpcc::nl::read(path) {
        Ok(p) => {
            let s = p.model.summary();
            if json {
                let mut v = serde_json::to_value(&s).map_err(|e| e.to_string())?;
                v["file"] = serde_json::json!(path);
                v["ok"] = serde_json::json!(true);
                v["warnings"] = serde_json::json!(p.warnings);
                println!("{v}");
            } else {
                for w in &p.warnings {
                    eprintln!("warning: {path}: {w}");
                }
                println!(
                    "ok {path}: .nl problem: {} variables, {} constraints",
                    s.variables, s.constraints
                );
            }
            Ok(true)
        }
        Err(msg) => Ok(unreadable(path, &msg, json)),
    }
}

/// A file that could not be read: its error as JSON or on stderr; `false`.
fn unreadable(path: &str, msg: &str, json: bool) -> bool {
    if json {
        println!(
            "{}",
            serde_json::json!({"file": path, "ok": false, "error": msg})
        );
    } else {
        eprintln!("error: {msg}");
    }
    false
}
