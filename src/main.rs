//! The `nmpcc` command line. All IO lives here; the library only returns data.

use clap::{Parser, Subcommand, ValueEnum};
use nmpcc::lang::{self, diag, Compiled, Options};
use std::io::IsTerminal;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "nmpcc", version, about = "Nonlinear model predictive control compiler", long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(clap::Args, Clone)]
struct ModelArgs {
    /// Override a parameter: `--param NT=20`, `--param col1.NF=15`, `--param alpha[A]=2.1`
    #[arg(long = "param", value_name = "NAME=VALUE")]
    params: Vec<String>,
}

#[derive(Subcommand)]
enum Command {
    /// Parse and check model files; one summary line per model
    Check {
        #[arg(required = true)]
        files: Vec<String>,
        /// Print one JSON object per file instead
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        model: ModelArgs,
    },
    /// Compile a model and emit an intermediate form
    Compile {
        file: String,
        /// What to emit
        #[arg(long, value_enum, default_value_t = Emit::Dae)]
        emit: Emit,
        /// Write to this file instead of standard output
        #[arg(short, long)]
        output: Option<String>,
        #[command(flatten)]
        model: ModelArgs,
    },
}

#[derive(Clone, Copy, ValueEnum)]
enum Emit {
    /// The flat DAE (or NLP) as readable text
    Dae,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(msg) => {
            eprintln!("error: {msg}");
            ExitCode::from(1)
        }
    }
}

fn parse_overrides(args: &ModelArgs) -> Result<Options, String> {
    let mut overrides = Vec::new();
    for p in &args.params {
        let Some((name, value)) = p.split_once('=') else {
            return Err(format!(
                "--param {p}: expected NAME=VALUE, e.g. --param NT=20"
            ));
        };
        let value: f64 = value
            .trim()
            .parse()
            .map_err(|_| format!("--param {p}: `{value}` is not a number"))?;
        overrides.push((name.trim().replace(' ', ""), value));
    }
    Ok(Options { overrides })
}

fn compile(path: &str, opts: &Options) -> Result<Compiled, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read `{path}`: {e}"))?;
    Ok(lang::compile_text(path, text, opts))
}

fn print_diags(c: &Compiled) {
    if c.diags.is_empty() {
        return;
    }
    let color = std::io::stderr().is_terminal();
    eprint!("{}", diag::render(&c.sources, &c.diags, color));
}

fn run(cli: Cli) -> Result<bool, String> {
    match cli.command {
        Command::Check { files, json, model } => {
            let opts = parse_overrides(&model)?;
            let mut ok = true;
            for path in &files {
                let compiled = match compile(path, &opts) {
                    Ok(c) => c,
                    Err(msg) => {
                        ok = false;
                        if json {
                            println!(
                                "{}",
                                serde_json::json!({"file": path, "ok": false, "error": msg})
                            );
                        } else {
                            eprintln!("error: {msg}");
                        }
                        continue;
                    }
                };
                print_diags(&compiled);
                let errors = compiled.diags.iter().filter(|d| d.is_error()).count();
                let warnings = compiled.diags.len() - errors;
                match &compiled.model {
                    Some(m) => {
                        let s = m.summary();
                        if json {
                            let mut v = serde_json::to_value(&s).map_err(|e| e.to_string())?;
                            v["file"] = serde_json::json!(path);
                            v["ok"] = serde_json::json!(true);
                            v["warnings"] = serde_json::json!(compiled
                                .diags
                                .iter()
                                .map(|d| diag::to_json(&compiled.sources, d))
                                .collect::<Vec<_>>());
                            println!("{v}");
                        } else {
                            let what = if m.is_static_nlp() {
                                format!("{} variables, {} constraints", s.variables, s.constraints)
                            } else {
                                format!(
                                    "{} states, {} algebraics, {} controls, {} disturbances, {} equations",
                                    s.states, s.algebraics, s.controls, s.disturbances, s.equations
                                )
                            };
                            let warn = if warnings > 0 {
                                format!(", {warnings} warning(s)")
                            } else {
                                String::new()
                            };
                            println!(
                                "ok {path}: model {}: {what}; {} parameters, {} scenarios{warn}",
                                s.model,
                                s.parameters,
                                s.scenarios.len()
                            );
                        }
                    }
                    None => {
                        ok = false;
                        if json {
                            let diags: Vec<_> = compiled
                                .diags
                                .iter()
                                .map(|d| diag::to_json(&compiled.sources, d))
                                .collect();
                            println!(
                                "{}",
                                serde_json::json!({"file": path, "ok": false, "diagnostics": diags})
                            );
                        } else {
                            println!("failed {path}: {errors} error(s)");
                        }
                    }
                }
            }
            Ok(ok)
        }
        Command::Compile {
            file,
            emit,
            output,
            model,
        } => {
            let opts = parse_overrides(&model)?;
            let compiled = compile(&file, &opts)?;
            print_diags(&compiled);
            let Some(m) = &compiled.model else {
                return Ok(false);
            };
            let text = match emit {
                Emit::Dae => m.to_string(),
            };
            match output {
                Some(path) => std::fs::write(&path, text)
                    .map_err(|e| format!("cannot write `{path}`: {e}"))?,
                None => print!("{text}"),
            }
            Ok(true)
        }
    }
}
