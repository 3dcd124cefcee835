//! The `nmpcc` command line. All IO lives here; the library only returns data.

use clap::{Parser, Subcommand, ValueEnum};
use nmpcc::jit::evaluator::Evaluator;
use nmpcc::jit::JitOptions;
use nmpcc::lang::{self, diag, Compiled, Options};
use nmpcc::report;
use nmpcc::solve::Problem;
use nmpcc::transcribe::{ControllerCode, ModelCode};
use std::io::{IsTerminal, Write};
use std::process::ExitCode;

#[path = "cli/ampl.rs"]
mod ampl;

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

#[derive(clap::Args, Clone, Copy)]
struct NlpArgs {
    /// Keep every algebraic variable in the NLP (default: explicit, unbounded
    /// ones such as `V[i] = VB` are substituted where they are used)
    #[arg(long)]
    keep_algebraics: bool,
}

/// How `solve`, `simulate` and `compile --emit nl` get a scenario's QIH
/// terminal region.
#[derive(clap::Args, Clone, Default)]
struct QihArgs {
    /// One-step simulations for a QIH terminal region (default: the scenario's `samples`)
    #[arg(long)]
    samples: Option<usize>,
    /// A QIH nonlinearity bound |phi| <= M |x|^q to use instead of sampling
    #[arg(long, value_name = "M,q")]
    bound: Option<String>,
}

impl QihArgs {
    fn region(&self, seed: Option<u64>, quiet: bool) -> Result<RegionArgs, String> {
        Ok(RegionArgs {
            seed: seed.unwrap_or(0),
            samples: self.samples,
            bound: self.bound.as_deref().map(parse_bound).transpose()?,
            quiet,
        })
    }
}

/// IPOPT's options by IPOPT's names, for every command that solves NLPs.
#[derive(clap::Args, Clone, Default)]
struct SolverArgs {
    /// Set a solver option by its IPOPT name (repeatable): `--option tol=1e-10`,
    /// `--option bound_relax_factor=0`, `--option acceptable_tol=1e-6`
    #[arg(long = "option", value_name = "NAME=VALUE")]
    options: Vec<String>,
    /// Read solver options from a file: one `name value` a line, `#` comments,
    /// as IPOPT's ipopt.opt (applied before any --option)
    #[arg(long, value_name = "FILE")]
    options_file: Option<String>,
}

impl SolverArgs {
    /// The options file, then each --option, over `opts`; notes go to stderr.
    fn apply(&self, opts: &mut nmpcc::solve::Options) -> Result<(), String> {
        let mut notes = Vec::new();
        if let Some(path) = &self.options_file {
            let text =
                std::fs::read_to_string(path).map_err(|e| format!("cannot read `{path}`: {e}"))?;
            notes.extend(opts.read_file(path, &text)?);
        }
        for pair in &self.options {
            notes.extend(opts.set_pair(pair)?);
        }
        for note in notes {
            eprintln!("note: {note}");
        }
        Ok(())
    }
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
        /// The scenario whose NLP to build (for --emit nlp)
        #[arg(long)]
        scenario: Option<String>,
        /// JSON instead of text (for --emit nlp)
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        qih: QihArgs,
        #[command(flatten)]
        nlp: NlpArgs,
        #[command(flatten)]
        model: ModelArgs,
    },
    /// Show the derivative code of a model: expressions, sparsity, Cranelift IR
    Inspect {
        file: String,
        #[arg(long, value_enum, default_value_t = WhatArg::Derivatives)]
        what: WhatArg,
        /// Only this kernel (`dae`, `constraints`, a cost name) or row (an equation,
        /// cost or constraint name; `vle` selects `vle[...]`)
        #[arg(long)]
        select: Option<String>,
        #[command(flatten)]
        model: ModelArgs,
    },
    /// Solve a static NLP (a model with `var`s), or with --scenario the first
    /// open-loop optimal-control problem of a scenario
    Solve {
        file: String,
        /// Solve this scenario's first NLP (from its initial state)
        #[arg(long)]
        scenario: Option<String>,
        /// Write the solution as CSV: a scenario's predicted trajectory (element ends, controls), or a static NLP's variables (name, value, bound multipliers)
        #[arg(long, value_name = "FILE")]
        csv: Option<String>,
        /// Print the result as JSON: status, objective, iterations, solve_seconds, variables
        #[arg(long)]
        json: bool,
        /// Print the iteration log
        #[arg(short, long)]
        verbose: bool,
        /// Use the interpreter instead of native code
        #[arg(long)]
        no_jit: bool,
        /// Convergence tolerance (scaled, as IPOPT's `tol`)
        #[arg(long, default_value_t = 1e-8)]
        tol: f64,
        #[arg(long, default_value_t = 3000)]
        max_iter: usize,
        /// Wall-time limit of the solve, seconds
        #[arg(long)]
        max_seconds: Option<f64>,
        /// Relax every bound by this relative amount (IPOPT's
        /// bound_relax_factor; 0 solves the NLP exactly as written, which
        /// makes an `.nl` export and its model solve alike: the collocated
        /// NLP never relaxes its elastic slacks)
        #[arg(long, value_name = "F")]
        bound_relax_factor: Option<f64>,
        /// Start a scenario's NLP from this point: JSON with `x` (one value
        /// per NLP variable) and optionally `lambda`, `z_lower`, `z_upper`, as
        /// `benches/ipopt_nl.py --solution` writes them; the barrier starts at
        /// 1e-6. Shows whether another solver's optimum is one of ours too.
        #[arg(long, value_name = "FILE")]
        start: Option<String>,
        /// Write the solution and its multipliers as JSON in `--start`'s
        /// format, which `benches/ipopt_nl.py --start` reads: shows whether
        /// our optimum is one of another solver's too
        #[arg(long, value_name = "FILE")]
        write_point: Option<String>,
        #[command(flatten)]
        solver: SolverArgs,
        #[command(flatten)]
        qih: QihArgs,
        #[command(flatten)]
        nlp: NlpArgs,
        #[command(flatten)]
        model: ModelArgs,
    },
    /// Run a scenario's closed loop: NMPC against the plant simulator. With
    /// --open-loop --controls FILE.csv, apply the controls of the CSV file
    /// (`time,CONTROL...`, each row holding until the next) to the plant alone
    Simulate {
        file: String,
        /// The scenario to run (with --open-loop: only its initial state is used)
        #[arg(long)]
        scenario: Option<String>,
        /// Simulate the plant alone under the controls of --controls FILE.csv
        /// (no controller)
        #[arg(long)]
        open_loop: bool,
        /// Controls: a header `time,NAME,...` and one row per interval (--open-loop)
        #[arg(long, value_name = "CSV")]
        controls: Option<String>,
        /// Write one row per step (closed loop: states, controls, setpoint, costs,
        /// solve and plan-check times, iterations, status; open loop: the states)
        #[arg(long, value_name = "FILE")]
        csv: Option<String>,
        /// Write the run as JSON (closed loop): the summary, the state and control names, and every step's record (x, u, setpoints, costs, iterations, status)
        #[arg(long, value_name = "FILE")]
        json: Option<String>,
        /// Write a figure: states, controls, distance to setpoint, solve times (SVG)
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<String>,
        /// Sampling steps to run (default: the scenario's `steps`)
        #[arg(long)]
        steps: Option<usize>,
        /// Seed of the noise generator (default: the scenario's `seed`)
        #[arg(long)]
        seed: Option<u64>,
        /// Give the NLP of step K no iterations, to drill the fallback (repeatable)
        #[arg(long, value_name = "K")]
        inject_failure: Vec<usize>,
        /// Apply solved plans without first simulating their first move on the
        /// model (to measure what the check costs)
        #[arg(long)]
        no_plan_check: bool,
        #[command(flatten)]
        qih: QihArgs,
        /// Write every step's solver iteration log to FILE (as it runs)
        #[arg(long, value_name = "FILE")]
        solver_log: Option<String>,
        /// No progress bar
        #[arg(short, long)]
        quiet: bool,
        #[command(flatten)]
        solver: SolverArgs,
        #[command(flatten)]
        nlp: NlpArgs,
        #[command(flatten)]
        model: ModelArgs,
    },
    /// Compute a scenario's QIH terminal region (thesis 4.2.1, 6.2.1): LQR at the
    /// setpoint, one-step simulations from sampled states, the fitted bound
    /// |phi| <= M |x|^q, c_f (eq. 4.16 or 6.2), c_u and the radius
    Terminal {
        file: String,
        #[arg(long)]
        scenario: String,
        /// Print JSON: M, q, c_f, c_u, radius, sigma_max_AK (the largest singular
        /// value of A - BK), spectral_radius_AK, lambda_max_W, lambda_min_W, K, P
        #[arg(long)]
        json: bool,
        /// Write the log-log scatter with the fitted bound (SVG)
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<String>,
        /// Samples (default: the scenario's `samples`)
        #[arg(long)]
        samples: Option<usize>,
        /// Seed of the sampling (default: the scenario's `seed`)
        #[arg(long)]
        seed: Option<u64>,
        /// Use this nonlinearity bound |phi| <= M |x|^q instead of sampling
        #[arg(long, value_name = "M,q")]
        bound: Option<String>,
        /// Replace the scenario's rho_x (for tuning sweeps, Tables 4.3-4.4)
        #[arg(long)]
        rho_x: Option<f64>,
        /// Replace the scenario's rho_u
        #[arg(long)]
        rho_u: Option<f64>,
        /// Write the plant's one-step map linearized at the first setpoint as
        /// JSON: `step`, `states`, `controls`, `x_ss`, `u_ss`, `A` = dx+/dx and
        /// `B` = dx+/du (row-major lists of rows), for analyses of one's own
        #[arg(long, value_name = "FILE.json")]
        linearization: Option<String>,
        #[arg(short, long)]
        quiet: bool,
        #[command(flatten)]
        model: ModelArgs,
    },
    /// The LQR of a scenario at its first setpoint, without sampling: A, B,
    /// K, P, A - BK, its spectral radius and largest singular value
    Lqr {
        file: String,
        #[arg(long)]
        scenario: String,
        /// Print JSON (the matrices as lists of rows)
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        model: ModelArgs,
    },
    /// Solve the steady-state problem: the optimum of a cost at steady state
    Steady {
        file: String,
        /// The cost to minimize (none: the equilibrium at the fixed values)
        #[arg(long)]
        objective: Option<String>,
        /// Fix a variable: `--fix zF[A]=0.4` (disturbances, controls, states)
        #[arg(long = "fix", visible_alias = "disturbance", value_name = "NAME=VALUE")]
        fix: Vec<String>,
        #[arg(long)]
        json: bool,
        #[arg(short, long)]
        verbose: bool,
        /// Also write the steady-state NLP as an AMPL .nl file (for IPOPT)
        #[arg(long, value_name = "FILE")]
        nl: Option<String>,
        #[command(flatten)]
        model: ModelArgs,
    },
    /// Evaluate residuals, Jacobians and Hessians at a point given by name (JSON)
    Eval {
        file: String,
        /// JSON object: {"x": 1, "der(x)": 0, "ss(x)": 0.5, "lambda": {"row": 1}}
        #[arg(long, value_name = "POINT.json")]
        at: String,
        #[arg(long)]
        json: bool,
        /// Use the interpreter instead of native code
        #[arg(long)]
        no_jit: bool,
        #[command(flatten)]
        model: ModelArgs,
    },
}

#[derive(Clone, Copy, ValueEnum)]
enum WhatArg {
    /// Derivative expressions in the language's syntax, with shared temporaries
    Derivatives,
    /// Sparsity counts, and pictures for small kernels
    Sparsity,
    /// The Cranelift IR of every kernel function
    Ir,
}

#[derive(Clone, Copy, ValueEnum)]
enum Emit {
    /// The flat DAE (or NLP) as readable text
    Dae,
    /// The collocated NLP of a scenario: its sizes (with --scenario)
    Nlp,
    /// The collocated NLP of a scenario as an AMPL .nl file (with --scenario)
    Nl,
}

/// Compilation recurses over expressions; give it room (the parser bounds depth).
const STACK_BYTES: usize = 256 << 20;

/// Rust ignores SIGPIPE, so printing to a closed pipe (`nmpcc solve ... | head`)
/// panics in `println!`. A command-line tool should just stop, as `cat` does.
fn restore_default_sigpipe() {
    #[cfg(unix)]
    // SAFETY: called first thing in main, before any thread exists; SIG_DFL
    // is a valid disposition for SIGPIPE.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

fn main() -> ExitCode {
    restore_default_sigpipe();
    let args: Vec<String> = std::env::args().collect();
    // AMPL's and Pyomo's ways of calling a solver, which clap would refuse:
    // `nmpcc -v` for the version, `nmpcc STUB -AMPL [key=value ...]` to solve.
    if args.len() == 2 && args[1] == "-v" {
        println!(
            "nmpcc {} (AMPL solver interface: nmpcc STUB -AMPL)",
            env!("CARGO_PKG_VERSION")
        );
        return ExitCode::SUCCESS;
    }
    if args.iter().skip(1).any(|a| a == "-AMPL") {
        return on_worker(move || ampl::run(&args[1..]));
    }
    // Usage errors exit with 1, as every other bad input does (clap's own
    // convention is 2); --help and --version still exit with 0.
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(1)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    on_worker(move || run(cli))
}

/// Run a command on a thread with a large stack; its result to an exit code.
fn on_worker(f: impl FnOnce() -> Result<bool, String> + Send + 'static) -> ExitCode {
    let worker = std::thread::Builder::new()
        .name("nmpcc".into())
        .stack_size(STACK_BYTES)
        .spawn(f);
    let result = match worker {
        Ok(handle) => handle
            .join()
            .unwrap_or_else(|_| Err("internal error (a panic): please report it".into())),
        Err(e) => Err(format!("cannot start a thread: {e}")),
    };
    match result {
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

/// A model's kernels and their evaluator (native code if `jit`).
fn kernels(
    m: &nmpcc::model::Model,
    jit: bool,
) -> Result<(nmpcc::expr::kernel::KernelSet, Evaluator), String> {
    let set = nmpcc::expr::kernel::build(m);
    let ev = Evaluator::new(&set, jit, &JitOptions::default()).map_err(|e| e.to_string())?;
    Ok((set, ev))
}

/// The controller's code for the command line's `--keep-algebraics`.
fn controller_code<'a>(
    model: &'a nmpcc::model::Model,
    set: &'a nmpcc::expr::kernel::KernelSet,
    ev: &'a Evaluator,
    args: NlpArgs,
    jit: bool,
) -> Result<ControllerCode<'a>, String> {
    ControllerCode::new(ModelCode { model, set, ev }, args.keep_algebraics, jit)
        .map_err(|e| e.to_string())
}

/// A scenario of a compiled model, the model's kernels, and the scenario's
/// first NLP as numbers (setpoints and initial point solved).
fn scenario_spec<'m>(
    m: &'m nmpcc::model::Model,
    name: &str,
    jit: bool,
) -> Result<
    (
        &'m nmpcc::model::Scenario,
        nmpcc::expr::kernel::KernelSet,
        Evaluator,
        nmpcc::transcribe::OcpSpec,
    ),
    String,
> {
    let sc = find_scenario(m, name)?;
    let (set, ev) = kernels(m, jit)?;
    let spec = nmpcc::transcribe::scenario::ocp_spec(m, &set, &ev, sc)?;
    Ok((sc, set, ev, spec))
}

/// Compile a file with the command line's overrides and print its diagnostics.
fn compile_and_report(file: &str, model: &ModelArgs) -> Result<Compiled, String> {
    let opts = parse_overrides(model)?;
    let compiled = compile(file, &opts)?;
    print_diags(&compiled);
    Ok(compiled)
}

fn find_scenario<'m>(
    m: &'m nmpcc::model::Model,
    name: &str,
) -> Result<&'m nmpcc::model::Scenario, String> {
    m.scenario_by_name(name).ok_or_else(|| {
        let names: Vec<&str> = m.scenarios.iter().map(|s| s.name.as_str()).collect();
        let hint = diag::closest(name, names.iter().copied())
            .map(|c| format!("; did you mean `{c}`?"))
            .unwrap_or_else(|| format!("; the scenarios are: {}", names.join(", ")));
        format!("model `{}` has no scenario `{name}`{hint}", m.name)
    })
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
                if is_nl_file(path) {
                    ok &= check_nl(path, json)?;
                    continue;
                }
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
                let mut compiled = compiled;
                if let Some(m) = &compiled.model {
                    let extra = solver_setting_diagnostics(m);
                    if !extra.is_empty() {
                        compiled.diags.extend(extra);
                        compiled.model = None;
                    }
                }
                if let Some(m) = &compiled.model {
                    compiled.diags.extend(setpoint_diagnostics(m)?);
                }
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
                                format!(
                                    "{}, {}",
                                    report::count(s.variables, "variable", "variables"),
                                    report::count(s.constraints, "constraint", "constraints")
                                )
                            } else {
                                [
                                    report::count(s.states, "state", "states"),
                                    report::count(s.algebraics, "algebraic", "algebraics"),
                                    report::count(s.controls, "control", "controls"),
                                    report::count(s.disturbances, "disturbance", "disturbances"),
                                    report::count(s.equations, "equation", "equations"),
                                ]
                                .join(", ")
                            };
                            let warn = if warnings > 0 {
                                format!(", {warnings} warning(s)")
                            } else {
                                String::new()
                            };
                            println!(
                                "ok {path}: model {}: {what}; {}, {}{warn}",
                                s.model,
                                report::count(s.parameters, "parameter", "parameters"),
                                report::count(s.scenarios.len(), "scenario", "scenarios")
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
        Command::Inspect {
            file,
            what,
            select,
            model,
        } => {
            let compiled = compile_and_report(&file, &model)?;
            let Some(m) = &compiled.model else {
                return Ok(false);
            };
            let set = nmpcc::expr::kernel::build(m);
            if let Some(s) = &select {
                if !report::selects_something(&set, s) {
                    let names = report::selectable(&set);
                    let hint = nmpcc::lang::diag::closest(s, names.iter().map(String::as_str))
                        .map(|c| format!("; did you mean `{c}`?"))
                        .unwrap_or_default();
                    return Err(format!(
                        "--select {s}: no kernel, equation, cost or constraint has this name{hint}"
                    ));
                }
            }
            let text = match what {
                WhatArg::Derivatives => report::derivatives(m, &set, select.as_deref()),
                WhatArg::Sparsity => report::sparsity(m, &set, select.as_deref()),
                WhatArg::Ir => {
                    let jit = JitOptions {
                        keep_ir: true,
                        ..JitOptions::default()
                    };
                    let ev = Evaluator::new(&set, true, &jit).map_err(|e| e.to_string())?;
                    report::ir(&set, &ev, select.as_deref())
                }
            };
            print!("{text}");
            Ok(true)
        }
        Command::Solve {
            file,
            scenario: Some(scenario),
            csv,
            json,
            verbose,
            no_jit,
            tol,
            max_iter,
            max_seconds,
            bound_relax_factor,
            start,
            write_point,
            solver,
            qih,
            nlp: nlp_args,
            model,
        } => {
            if is_nl_file(&file) {
                return Err(format!(
                    "`{file}` is an .nl file: it has no scenarios; solve it without --scenario"
                ));
            }
            let compiled = compile_and_report(&file, &model)?;
            let Some(m) = &compiled.model else {
                return Ok(false);
            };
            let build = ScenarioNlp {
                scenario: &scenario,
                qih: &qih,
                nlp: nlp_args,
                jit: !no_jit,
            };
            let sc = find_scenario(m, &scenario)?;
            with_scenario_nlp(m, &build, |nlp| {
                let limits = SolveLimits {
                    tol,
                    max_iter,
                    max_seconds,
                    bound_relax_factor,
                };
                // The flags, the scenario's `solver`, then --options-file and --option.
                let mut sopts = base_solver_options(&limits, verbose)?;
                scenario_solver(&compiled, sc, &mut sopts)?;
                solver.apply(&mut sopts)?;
                let mut sopts = with_iteration_log(sopts);
                let warm = match &start {
                    Some(path) => {
                        sopts.mu_init = 1e-6;
                        sopts.warm_start_bound_push = 1e-6;
                        Some(read_start(path, Problem::n(nlp), Problem::m(nlp))?)
                    }
                    None => None,
                };
                let sol = nmpcc::solve::solve(nlp, &sopts, warm.as_ref());
                if let Some(path) = &write_point {
                    let point = serde_json::json!({
                        "x": sol.x,
                        "lambda": sol.lambda,
                        "z_lower": sol.z_lower,
                        "z_upper": sol.z_upper,
                    });
                    std::fs::write(path, point.to_string())
                        .map_err(|e| format!("cannot write `{path}`: {e}"))?;
                }
                let (states, controls) = nlp.trajectory(&sol.x);
                if let Some(path) = csv {
                    std::fs::write(
                        &path,
                        report::trajectory_csv(
                            &nlp.state_names(),
                            &nlp.control_names(),
                            &states,
                            &controls,
                        ),
                    )
                    .map_err(|e| format!("cannot write `{path}`: {e}"))?;
                }
                if json {
                    let mut v = report::solver_json(&sol, sol.objective);
                    v["nlp"] = serde_json::json!(nlp.sizes());
                    v["trajectory"] = report::trajectory_json(
                        &nlp.state_names(),
                        &nlp.control_names(),
                        &states,
                        &controls,
                    );
                    println!(
                        "{}",
                        serde_json::to_string_pretty(&v).map_err(|e| e.to_string())?
                    );
                } else {
                    println!("status: {}", report::status_text(&sol));
                    println!("objective: {}", report::number(sol.objective));
                    println!(
                    "iterations: {}, solve time: {:.4} s ({:.4} s in functions and derivatives, {:.4} s in the linear solver)",
                    sol.iterations, sol.seconds, sol.eval_seconds, sol.linear_solver_seconds
                );
                    let s = nlp.sizes();
                    println!(
                        "NLP: {} variables, {} equality and {} inequality constraints",
                        s.variables, s.equality_constraints, s.inequality_constraints
                    );
                }
                if sol.status == nmpcc::solve::Status::EvaluationError {
                    let problems = nlp.non_finite(&sol.x, 1000);
                    let code = nlp.code();
                    eprint!(
                        "{}",
                        report::non_finite(
                            code.model,
                            &compiled.sources,
                            code.set,
                            code.ev,
                            &problems
                        )
                    );
                }
                if !sol.status.is_success() {
                    eprintln!("error: the solver stopped: {}", report::status_text(&sol));
                }
                Ok(sol.status.is_success())
            })
        }
        Command::Solve {
            file,
            scenario: None,
            csv,
            json,
            verbose,
            no_jit,
            tol,
            max_iter,
            max_seconds,
            bound_relax_factor,
            start,
            write_point,
            solver,
            qih: _,
            nlp: _,
            model,
        } => {
            if start.is_some() || write_point.is_some() {
                return Err(
                    "--start and --write-point apply to a scenario's NLP: give --scenario NAME"
                        .into(),
                );
            }
            let limits = SolveLimits {
                tol,
                max_iter,
                max_seconds,
                bound_relax_factor,
            };
            let sopts = solver_options(&limits, verbose, &solver)?;
            if is_nl_file(&file) {
                if !model.params.is_empty() {
                    return Err("--param applies to .nmpc models, not to .nl files".into());
                }
                let p = nmpcc::nl::read(&file)?;
                for w in &p.warnings {
                    eprintln!("warning: {file}: {w}");
                }
                let exact = (p.exact_vars.clone(), p.exact_rows.clone());
                let mut sopts = sopts;
                if let Some(f) = p.scaling.as_ref().and_then(|s| s.objective) {
                    sopts.obj_scaling_factor *= f;
                }
                return solve_static(&p.model, &p.sources, !no_jit, &sopts, (json, csv), exact);
            }
            let compiled = compile_and_report(&file, &model)?;
            let Some(m) = &compiled.model else {
                return Ok(false);
            };
            if !m.is_static_nlp() {
                let names: Vec<&str> = m.scenarios.iter().map(|s| s.name.as_str()).collect();
                return Err(format!(
                    "`{file}` is a dynamic model: pick one of its scenarios with `--scenario NAME` (it has: {})",
                    if names.is_empty() { "none".to_string() } else { names.join(", ") }
                ));
            }
            solve_static(
                m,
                &compiled.sources,
                !no_jit,
                &sopts,
                (json, csv),
                Default::default(),
            )
        }
        Command::Simulate {
            file,
            scenario,
            open_loop,
            controls,
            csv,
            json,
            plot,
            steps,
            seed,
            inject_failure,
            no_plan_check,
            qih,
            solver_log,
            quiet,
            solver,
            nlp,
            model,
        } => {
            if open_loop {
                let path = controls.ok_or("--open-loop needs --controls FILE.csv")?;
                let closed_loop_only = [
                    ("--json", json.is_some()),
                    ("--plot", plot.is_some()),
                    ("--steps", steps.is_some()),
                    ("--seed", seed.is_some()),
                    ("--inject-failure", !inject_failure.is_empty()),
                    ("--solver-log", solver_log.is_some()),
                ];
                if let Some((flag, _)) = closed_loop_only.iter().find(|(_, given)| *given) {
                    return Err(format!(
                        "{flag} applies to closed-loop runs; --open-loop writes its states with --csv FILE"
                    ));
                }
                return simulate_open_loop(&file, &path, scenario.as_deref(), csv, &model);
            }
            if controls.is_some() {
                return Err("--controls is for --open-loop runs".into());
            }
            let scenario = scenario
                .ok_or("simulate needs --scenario NAME (or --open-loop --controls FILE.csv)")?;
            let mut settings = nmpcc::control::closed_loop::LoopSettings {
                steps,
                seed,
                inject_failures: inject_failure,
                check_plan: !no_plan_check,
                ..Default::default()
            };
            let _ = &mut settings;
            let out = LoopArgs {
                csv,
                json,
                plot,
                qih,
                solver_log,
            };
            simulate_closed_loop(
                &file, &scenario, &settings, &solver, &out, quiet, nlp, &model,
            )
        }
        Command::Steady {
            file,
            objective,
            fix,
            json,
            verbose,
            nl,
            model,
        } => {
            let compiled = compile_and_report(&file, &model)?;
            let Some(m) = &compiled.model else {
                return Ok(false);
            };
            let (set, ev) = kernels(m, true)?;
            let cost = match &objective {
                Some(name) => {
                    let id = m
                        .cost_by_name(name)
                        .ok_or_else(|| format!("the model has no cost `{name}`"))?;
                    Some(
                        nmpcc::transcribe::scenario::cost_kernel(m, &set, id)
                            .ok_or("cost kernel missing")?,
                    )
                }
                None => None,
            };
            let mut fixed = Vec::new();
            for f in &fix {
                let (name, value) = f
                    .split_once('=')
                    .ok_or_else(|| format!("--fix {f}: expected NAME=VALUE"))?;
                let v = m
                    .var_by_name(name.trim())
                    .ok_or_else(|| format!("--fix {f}: the model has no variable `{name}`"))?;
                let x: f64 = value
                    .trim()
                    .parse()
                    .map_err(|_| format!("--fix {f}: `{value}` is not a number"))?;
                fixed.push((v, x));
            }
            let guess: Vec<f64> = m.vars.iter().map(|v| v.init.unwrap_or(0.0)).collect();
            let mut nlp =
                nmpcc::transcribe::steady::SteadyNlp::new(m, &set, &ev, cost, &fixed, &guess)
                    .ok_or("the model has no DAE equations")?;
            if cost.is_none() {
                steady_degrees_of_freedom(m, &set, &nlp, &fixed)?;
            }
            if let Some(path) = &nl {
                std::fs::write(path, nlp.to_nl())
                    .map_err(|e| format!("cannot write `{path}`: {e}"))?;
            }
            let sopts = solver_options(&SolveLimits::default(), verbose, &SolverArgs::default())?;
            let sol = nmpcc::solve::solve(&mut nlp, &sopts, None);
            let values = nlp.values(&sol.x);
            if json {
                let vals: serde_json::Map<String, serde_json::Value> = m
                    .vars
                    .iter()
                    .zip(&values)
                    .map(|(v, x)| (v.name.clone(), serde_json::json!(x)))
                    .collect();
                println!(
                    "{}",
                    serde_json::json!({"status": sol.status, "objective": sol.objective, "iterations": sol.iterations, "values": vals})
                );
            } else {
                println!("status: {}", report::status_text(&sol));
                println!("objective: {}", report::number(sol.objective));
                for (v, x) in m.vars.iter().zip(&values) {
                    println!("  {} = {}", v.name, report::number(*x));
                }
            }
            if !sol.status.is_success() {
                eprintln!("error: the solver stopped: {}", report::status_text(&sol));
                eprint!("{}", report::blocking_rows(&mut nlp, &sol.x, 8));
                if m.vars.iter().any(|v| v.soft.is_some())
                    || m.constraints.iter().any(|c| c.soft.is_some())
                {
                    eprintln!("note: the steady-state problem holds soft bounds and constraints as hard ones");
                }
            }
            Ok(sol.status.is_success())
        }
        Command::Lqr {
            file,
            scenario,
            json,
            model,
        } => {
            let compiled = compile_and_report(&file, &model)?;
            let Some(m) = &compiled.model else {
                return Ok(false);
            };
            let (_, set, ev, spec) = scenario_spec(m, &scenario, true)?;
            let lq = nmpcc::control::terminal::lqr_for_scenario(m, &set, &ev, &spec)?;
            if json {
                let v = report::terminal::lqr_json(m, &spec.setpoint, spec.step, &lq);
                println!(
                    "{}",
                    serde_json::to_string_pretty(&v).map_err(|e| e.to_string())?
                );
            } else {
                print!("{}", report::terminal::lqr_text(m, &lq));
            }
            Ok(true)
        }
        Command::Terminal {
            file,
            scenario,
            json,
            plot,
            samples,
            seed,
            bound,
            rho_x,
            rho_u,
            linearization,
            quiet,
            model,
        } => {
            let compiled = compile_and_report(&file, &model)?;
            let Some(m) = &compiled.model else {
                return Ok(false);
            };
            let (sc, set, ev, mut spec) = scenario_spec(m, &scenario, true)?;
            if let Some(nmpcc::model::Terminal::Qih {
                rho_x: rx,
                rho_u: ru,
                ..
            }) = &mut spec.qih
            {
                for (given, flag, slot) in [(rho_x, "--rho-x", rx), (rho_u, "--rho-u", ru)] {
                    if let Some(v) = given {
                        if !(v >= 0.0 && v.is_finite()) {
                            return Err(format!("{flag} must be a finite number >= 0, not {v}"));
                        }
                        *slot = v;
                    }
                }
            }
            let seed = seed.or(sc.seed).unwrap_or(0);
            if spec.qih.is_none() {
                return Err(format!(
                    "scenario `{scenario}` has no `terminal = qih(...)`: nothing to compute"
                ));
            }
            if bound.is_some() && plot.is_some() {
                return Err("--plot draws the sampled points, and --bound skips the sampling: give one of them".into());
            }
            let how = RegionArgs {
                seed,
                samples,
                bound: bound.as_deref().map(parse_bound).transpose()?,
                quiet,
            };
            let region =
                terminal_region(m, &set, &ev, &spec, &how)?.ok_or("no QIH terminal conditions")?;
            if let Some(path) = &linearization {
                let v = report::terminal::linearization_json(
                    m,
                    &spec.setpoint,
                    spec.step,
                    &region.a,
                    &region.b,
                );
                std::fs::write(path, v.to_string())
                    .map_err(|e| format!("cannot write `{path}`: {e}"))?;
            }
            if let Some(p) = &plot {
                report::terminal::bound_plot(
                    &region,
                    &format!("{}: nonlinearity bound, scenario {scenario}", m.name),
                    p,
                )
                .map_err(|e| format!("cannot plot to `{p}`: {e}"))?;
            }
            let later = nmpcc::control::terminal::along_schedule(m, &set, &ev, sc, &spec, &region)?;
            if json {
                let mut v = serde_json::to_value(&region).map_err(|e| e.to_string())?;
                v["K"] = report::terminal::rows(&region.k).into();
                v["P"] = report::terminal::rows(&region.p).into();
                if !later.is_empty() {
                    let mut rows = vec![serde_json::json!({"at": 0, "region": &region})];
                    rows.extend(
                        later
                            .iter()
                            .map(|(at, r)| serde_json::json!({"at": at, "region": r})),
                    );
                    v["schedule"] = serde_json::Value::Array(rows);
                }
                println!(
                    "{}",
                    serde_json::to_string_pretty(&v).map_err(|e| e.to_string())?
                );
            } else {
                let source = if region.samples == 0 {
                    "given (--bound)".to_string()
                } else {
                    format!(
                        "from {} samples ({} failed)",
                        region.samples, region.failed_samples
                    )
                };
                println!(
                    "nonlinearity bound: M = {:.6e} (ln M = {:.4}), q = {:.4} {source}",
                    region.m,
                    region.m.ln(),
                    region.q,
                );
                println!(
                    "{:>5}  {:>12}  {:>12}  {:>12}  {:>12}  {:>12}  {:>12}  {:>12}  c_u set by",
                    "step",
                    "sigma_max_AK",
                    "spectral_AK",
                    "lambda_max_W",
                    "lambda_min_W",
                    "c_f",
                    "c_u",
                    "radius"
                );
                for (at, r) in
                    std::iter::once((0, &region)).chain(later.iter().map(|(a, r)| (*a, r)))
                {
                    println!(
                        "{at:>5}  {:>12.6}  {:>12.6}  {:>12.6}  {:>12.6}  {:>12.6e}  {:>12.6e}  {:>12.6e}  {}",
                        r.sigma_max_ak, r.spectral_radius_ak, r.lambda_max_w, r.lambda_min_w, r.c_f, r.c_u, r.radius,
                        r.c_u_control.as_deref().unwrap_or("-")
                    );
                }
                println!(
                    "(c_f from eq. 4.16 with the {} of A_K)",
                    region.sigma_rule.replace('_', " ")
                );
            }
            Ok(true)
        }
        Command::Eval {
            file,
            at,
            json,
            no_jit,
            model,
        } => {
            let compiled = compile_and_report(&file, &model)?;
            let Some(m) = &compiled.model else {
                return Ok(false);
            };
            let text =
                std::fs::read_to_string(&at).map_err(|e| format!("cannot read `{at}`: {e}"))?;
            let point: serde_json::Value =
                serde_json::from_str(&text).map_err(|e| format!("{at}: not valid JSON: {e}"))?;
            let (set, ev) = kernels(m, !no_jit)?;
            let (inputs, lambda) = report::eval::parse_point(m, &set, &ev, &point)
                .map_err(|e| format!("{at}: {e}"))?;
            let rep = report::eval::evaluate(m, &set, &ev, &inputs, &lambda);
            if json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&rep).map_err(|e| e.to_string())?
                );
            } else {
                print!("{}", report::eval::render(&rep));
            }
            Ok(true)
        }
        Command::Compile {
            file,
            emit,
            output,
            scenario,
            json,
            qih,
            nlp: nlp_args,
            model,
        } => {
            let compiled = compile_and_report(&file, &model)?;
            let Some(m) = &compiled.model else {
                return Ok(false);
            };
            let text = match emit {
                Emit::Dae => m.to_string(),
                Emit::Nl => {
                    let name = scenario.ok_or("--emit nl needs --scenario NAME")?;
                    // The region nmpcc would solve with (same seed), so the file
                    // is the NLP of `solve --scenario`.
                    let build = ScenarioNlp {
                        scenario: &name,
                        qih: &qih,
                        nlp: nlp_args,
                        jit: true,
                    };
                    with_scenario_nlp(m, &build, |nlp| Ok(nlp.to_nl()))?
                }
                Emit::Nlp => {
                    let name = scenario.ok_or("--emit nlp needs --scenario NAME")?;
                    let (_, set, ev, mut spec) = scenario_spec(m, &name, true)?;
                    if spec.qih.is_some() {
                        spec.terminal =
                            Some(nmpcc::transcribe::TerminalSpec::placeholder(spec.x0.len()));
                    }
                    let reduced = controller_code(m, &set, &ev, nlp_args, true)?;
                    let c = reduced.code();
                    let nlp = nmpcc::transcribe::CollocatedNlp::new(c.model, c.set, c.ev, spec)
                        .map_err(|e| e.to_string())?;
                    let s = nlp.sizes();
                    if json {
                        serde_json::to_string_pretty(&s).map_err(|e| e.to_string())? + "\n"
                    } else {
                        format!(
                            "scenario {name}: horizon {}, {} collocation points\n  variables: {}\n  equality constraints: {}\n  inequality constraints: {}\n  jacobian nonzeros: {}\n  hessian nonzeros (lower): {}\n",
                            s.horizon, s.collocation, s.variables, s.equality_constraints, s.inequality_constraints, s.jacobian_nonzeros, s.hessian_nonzeros
                        )
                    }
                }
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

/// `simulate --open-loop`: the plant alone under the controls of a CSV file.
fn simulate_open_loop(
    file: &str,
    path: &str,
    scenario: Option<&str>,
    csv: Option<String>,
    model: &ModelArgs,
) -> Result<bool, String> {
    let compiled = compile_and_report(file, model)?;
    let Some(m) = &compiled.model else {
        return Ok(false);
    };
    let (set, ev) = kernels(m, true)?;
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read `{path}`: {e}"))?;
    let table = report::read_controls_csv(&text).map_err(|e| format!("{path}: {e}"))?;
    let mut plant = nmpcc::control::plant::Plant::new(m, &set, &ev).map_err(|e| e.to_string())?;
    let mut ids = Vec::new();
    for name in &table.names {
        let v = m
            .var_by_name(name)
            .filter(|v| {
                matches!(
                    m.var(*v).kind,
                    nmpcc::model::VarKind::Control | nmpcc::model::VarKind::Disturbance
                )
            })
            .ok_or_else(|| {
                format!("{path}: `{name}` is not a control or disturbance of the model")
            })?;
        ids.push(v);
    }
    let start = match scenario {
        Some(name) => {
            let sc = find_scenario(m, name)?;
            let spec = nmpcc::transcribe::scenario::ocp_spec(m, &set, &ev, sc)?;
            spec.x0
        }
        None => m
            .vars_of(nmpcc::model::VarKind::State)
            .map(|(_, v)| v.init.unwrap_or(0.0))
            .collect(),
    };
    for (v, var) in m.vars.iter().enumerate() {
        if var.kind == nmpcc::model::VarKind::Control
            || var.kind == nmpcc::model::VarKind::Disturbance
        {
            plant.set_input(nmpcc::model::VarId(v as u32), var.init.unwrap_or(0.0));
        }
    }
    let mut z: Vec<f64> = m
        .vars_of(nmpcc::model::VarKind::Algebraic)
        .map(|(_, v)| v.init.unwrap_or(0.0))
        .collect();
    let mut x = start;
    let names: Vec<String> = m
        .vars_of(nmpcc::model::VarKind::State)
        .map(|(_, v)| v.name.clone())
        .collect();
    let header: Vec<String> = names.iter().map(|n| report::csv_field(n)).collect();
    let mut out = format!("time,{}\n", header.join(","));
    let row = |t: f64, x: &[f64]| {
        format!(
            "{t},{}\n",
            x.iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(",")
        )
    };
    out.push_str(&row(table.times[0], &x));
    for k in 0..table.times.len() {
        let h = match table.times.get(k + 1) {
            Some(t1) => t1 - table.times[k],
            None if k > 0 => table.times[k] - table.times[k - 1],
            None => {
                return Err(format!(
                    "{path}: one row gives no interval length; add a second row"
                ))
            }
        };
        if h.is_nan() || h <= 0.0 {
            return Err(format!("{path}: times must increase (row {})", k + 2));
        }
        for (v, val) in ids.iter().zip(&table.values[k]) {
            plant.set_input(*v, *val);
        }
        let step = plant
            .integrate(&x, &z, h, &nmpcc::control::plant::PlantOptions::default())
            .map_err(|e| format!("at t = {}: {e}", table.times[k]))?;
        x = step.x;
        z = step.z;
        out.push_str(&row(table.times[k] + h, &x));
    }
    match csv {
        Some(p) => std::fs::write(&p, out).map_err(|e| format!("cannot write `{p}`: {e}"))?,
        None => print!("{out}"),
    }
    Ok(true)
}

/// Where `simulate` writes its results.
/// The closed loop's command-line extras: its outputs and how to get the
/// terminal region.
struct LoopArgs {
    csv: Option<String>,
    json: Option<String>,
    plot: Option<String>,
    qih: QihArgs,
    solver_log: Option<String>,
}

/// How a QIH region is obtained: sampled (with a seed and a sample count) or
/// from a given bound (`--bound M,q`).
struct RegionArgs {
    seed: u64,
    samples: Option<usize>,
    bound: Option<(f64, f64)>,
    quiet: bool,
}

/// What `solve --scenario` and `compile --emit nl` build: a scenario's first
/// NLP, with its QIH region computed as asked.
struct ScenarioNlp<'a> {
    scenario: &'a str,
    qih: &'a QihArgs,
    nlp: NlpArgs,
    jit: bool,
}

/// A starting point for `solve --start`: `x`, and multipliers where given
/// (zeros where not), each checked against the NLP's size.
fn read_start(path: &str, n: usize, m: usize) -> Result<nmpcc::solve::WarmStart, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read `{path}`: {e}"))?;
    let v: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| format!("{path}:{}:{}: not JSON: {e}", e.line(), e.column()))?;
    let field = |key: &str, len: usize, required: bool| -> Result<Vec<f64>, String> {
        let Some(a) = v.get(key) else {
            return if required {
                Err(format!(
                    "{path}: no `{key}` array (one number per NLP variable)"
                ))
            } else {
                Ok(vec![0.0; len])
            };
        };
        let values: Option<Vec<f64>> = a
            .as_array()
            .map(|a| a.iter().map(serde_json::Value::as_f64).collect())
            .unwrap_or(None);
        match values {
            Some(x) if x.len() == len => Ok(x),
            Some(x) => Err(format!(
                "{path}: `{key}` has {} values, the NLP needs {len}: was it written for this scenario and these flags?",
                x.len()
            )),
            None => Err(format!("{path}: `{key}` must be an array of numbers")),
        }
    };
    Ok(nmpcc::solve::WarmStart {
        x: field("x", n, true)?,
        lambda: field("lambda", m, false)?,
        z_lower: field("z_lower", n, false)?,
        z_upper: field("z_upper", n, false)?,
    })
}

/// Solver settings from the CLI's flags; with `verbose` the iteration log
/// goes to stderr line by line as the solve runs.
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
        Err(msg) => {
            if json {
                println!(
                    "{}",
                    serde_json::json!({"file": path, "ok": false, "error": msg})
                );
            } else {
                eprintln!("error: {msg}");
            }
            Ok(false)
        }
    }
}

/// `--bound-relax-factor`, checked (default: the solver's, IPOPT's 1e-8).
fn bound_relax(given: Option<f64>) -> Result<f64, String> {
    match given {
        None => Ok(nmpcc::solve::Options::default().bound_relax),
        Some(f) if f >= 0.0 && f.is_finite() => Ok(f),
        Some(f) => Err(format!(
            "--bound-relax-factor must be a number >= 0, not {f}"
        )),
    }
}

/// Whether `solve` reads a file as AMPL's `.nl` (by its name or its first
/// bytes) rather than as a model.
fn is_nl_file(path: &str) -> bool {
    let mut head = [0u8; 2];
    let n = std::fs::File::open(path)
        .and_then(|mut f| std::io::Read::read(&mut f, &mut head))
        .unwrap_or(0);
    nmpcc::nl::is_nl(path, &head[..n])
}

/// Solve a static NLP (a `.nmpc` model's or an `.nl` file's) and print the
/// result: the summary or JSON, and on failure the report of why.
fn solve_static(
    m: &nmpcc::model::Model,
    sources: &nmpcc::lang::source::Sources,
    jit: bool,
    sopts: &nmpcc::solve::Options,
    (json, csv): (bool, Option<String>),
    exact: (Vec<bool>, Vec<bool>),
) -> Result<bool, String> {
    let (set, ev) = kernels(m, jit)?;
    let mut nlp = nmpcc::transcribe::StaticNlp::new(m, &set, &ev).with_exact(exact.0, exact.1);
    let sol = nmpcc::solve::solve(&mut nlp, sopts, None);
    if let Some(path) = &csv {
        std::fs::write(path, report::static_solution_csv(&nlp, &sol))
            .map_err(|e| format!("cannot write `{path}`: {e}"))?;
    }
    if !sol.status.is_success() {
        eprintln!("error: the solver stopped: {}", report::status_text(&sol));
        eprint!("{}", report::solve_failure(m, sources, &set, &ev, &sol));
    }
    if json {
        println!(
            "{}",
            serde_json::to_string_pretty(&report::solve_json(m, &sol)).map_err(|e| e.to_string())?
        );
    } else {
        print!("{}", report::solve_summary(m, &sol));
    }
    Ok(sol.status.is_success())
}

/// A scenario's `solver = {...}` over `opts`; notes go to stderr, an option
/// the solver does not take is an error naming its line.
fn scenario_solver(
    compiled: &Compiled,
    sc: &nmpcc::model::Scenario,
    opts: &mut nmpcc::solve::Options,
) -> Result<(), String> {
    match nmpcc::control::apply_solver_settings(sc, opts) {
        Ok(notes) => {
            for (span, note) in notes {
                eprintln!("note: {}: {note}", compiled.sources.location(span));
            }
            Ok(())
        }
        Err((span, e)) => Err(format!("{}: {e}", compiled.sources.location(span))),
    }
}

/// An equilibrium without an objective must leave no degrees of freedom:
/// otherwise the solver returns an arbitrary one of many. Refuses, naming
/// the controls left free.
fn steady_degrees_of_freedom(
    m: &nmpcc::model::Model,
    set: &nmpcc::expr::kernel::KernelSet,
    nlp: &nmpcc::transcribe::steady::SteadyNlp<'_>,
    fixed: &[(nmpcc::model::VarId, f64)],
) -> Result<(), String> {
    use nmpcc::solve::Problem;
    let equations = set
        .kernels
        .iter()
        .find(|k| k.kind == nmpcc::expr::kernel::KernelKind::Dae)
        .map_or(0, |k| k.rows.len());
    let (xl, xu, _, _) = nlp.bounds();
    let unknowns = (0..nlp.n()).filter(|&j| xl[j] < xu[j]).count();
    let free = unknowns.saturating_sub(equations);
    if free == 0 {
        return Ok(());
    }
    let controls: Vec<String> = m
        .vars_of(nmpcc::model::VarKind::Control)
        .filter(|(v, _)| !fixed.iter().any(|(f, _)| f == v))
        .map(|(_, var)| var.name.clone())
        .collect();
    let setpoint = match &m.setpoint {
        Some(nmpcc::model::SetpointSpec::Steady { .. }) => {
            " (the model's own `setpoint = steady(...)` says how its setpoint is found: `nmpcc compile FILE` prints it)"
        }
        _ => "",
    };
    Err(format!(
        "the steady state has {free} degree(s) of freedom left ({unknowns} unknowns, {equations} equations; free controls: {}): fix them with --fix NAME=VALUE, or choose the best with --objective COST{setpoint}",
        if controls.is_empty() { "none".to_string() } else { controls.join(", ") }
    ))
}

/// Given setpoints that are not steady states, as warnings for `check`
/// (the model's functions interpreted: no native code for a check).
fn setpoint_diagnostics(m: &nmpcc::model::Model) -> Result<Vec<diag::Diagnostic>, String> {
    let given = m.setpoint_span.is_some()
        || m.scenarios.iter().any(|sc| {
            sc.setpoints
                .iter()
                .any(|sp| matches!(sp.value, nmpcc::model::SetpointSpec::Values(_)))
        });
    if m.is_static_nlp() || !given {
        return Ok(Vec::new());
    }
    let (set, ev) = kernels(m, false)?;
    Ok(nmpcc::transcribe::scenario::setpoint_warnings(m, &set, &ev)
        .into_iter()
        .map(|(span, message)| {
            diag::Diagnostic::warning(span, message).with_label("not an equilibrium")
        })
        .collect())
}

/// Every scenario's `solver` settings checked against the solver's options,
/// as diagnostics for `check`.
fn solver_setting_diagnostics(m: &nmpcc::model::Model) -> Vec<diag::Diagnostic> {
    m.scenarios
        .iter()
        .filter_map(|sc| {
            let mut opts = nmpcc::solve::Options::default();
            nmpcc::control::apply_solver_settings(sc, &mut opts).err()
        })
        .map(|(span, e)| {
            diag::Diagnostic::error(span, e)
                .with_label("solver option")
                .with_hint("solver options go by IPOPT's names: docs/language.md, `solver`")
        })
        .collect()
}

/// `solve`'s own flags for what IPOPT has options for.
struct SolveLimits {
    tol: f64,
    max_iter: usize,
    max_seconds: Option<f64>,
    bound_relax_factor: Option<f64>,
}

impl Default for SolveLimits {
    fn default() -> SolveLimits {
        let d = nmpcc::solve::Options::default();
        SolveLimits {
            tol: d.tol,
            max_iter: d.max_iter,
            max_seconds: None,
            bound_relax_factor: None,
        }
    }
}

/// The flags, then the options file and each --option over them.
fn solver_options(
    limits: &SolveLimits,
    verbose: bool,
    args: &SolverArgs,
) -> Result<nmpcc::solve::Options, String> {
    let mut opts = base_solver_options(limits, verbose)?;
    args.apply(&mut opts)?;
    Ok(with_iteration_log(opts))
}

/// `solve`'s flags as options (nothing printed yet).
fn base_solver_options(
    limits: &SolveLimits,
    verbose: bool,
) -> Result<nmpcc::solve::Options, String> {
    Ok(nmpcc::solve::Options {
        tol: limits.tol,
        max_iter: limits.max_iter,
        max_seconds: limits.max_seconds.unwrap_or(f64::INFINITY),
        bound_relax: bound_relax(limits.bound_relax_factor)?,
        print_level: if verbose { 5 } else { 0 },
        ..Default::default()
    })
}

/// The iteration log on stderr from print_level 5 on (`-v`), once every
/// setting that may ask for it is in.
fn with_iteration_log(mut opts: nmpcc::solve::Options) -> nmpcc::solve::Options {
    fn show(line: &nmpcc::solve::IterLog) {
        eprintln!("{}", report::iter_line(line));
    }
    if opts.print_level >= 5 {
        eprintln!("{}", report::ITER_HEADER);
        opts.on_iteration = Some(show as fn(&nmpcc::solve::IterLog));
    }
    opts
}

/// Build a scenario's first NLP (the controller's model, terminal region
/// included) and hand it to `f`: the NLP borrows the kernels made here.
fn with_scenario_nlp<T>(
    m: &nmpcc::model::Model,
    how: &ScenarioNlp,
    f: impl FnOnce(&mut nmpcc::transcribe::CollocatedNlp) -> Result<T, String>,
) -> Result<T, String> {
    let (sc, set, ev, mut spec) = scenario_spec(m, how.scenario, how.jit)?;
    let region = terminal_region(m, &set, &ev, &spec, &how.qih.region(sc.seed, false)?)?;
    spec.terminal = region.as_ref().map(|r| r.spec());
    let reduced = controller_code(m, &set, &ev, how.nlp, how.jit)?;
    let c = reduced.code();
    let mut nlp = nmpcc::transcribe::CollocatedNlp::new(c.model, c.set, c.ev, spec)
        .map_err(|e| e.to_string())?;
    f(&mut nlp)
}

/// `--bound M,q`: both finite, M > 0 and q > 1 (eq. 4.16 divides by q - 1).
fn parse_bound(text: &str) -> Result<(f64, f64), String> {
    let parsed = text
        .split_once(',')
        .and_then(|(m, q)| Some((m.trim().parse::<f64>().ok()?, q.trim().parse::<f64>().ok()?)));
    match parsed {
        Some((m, q)) if m > 0.0 && m.is_finite() && q > 1.0 && q.is_finite() => Ok((m, q)),
        _ => Err(format!(
            "--bound takes `M,q` with M > 0 and q > 1 (for example --bound 0.0743,1.8), not `{text}`"
        )),
    }
}

/// `simulate --scenario S`: the closed loop, with a progress bar and its outputs.
#[allow(clippy::too_many_arguments)]
fn simulate_closed_loop(
    file: &str,
    scenario: &str,
    settings: &nmpcc::control::closed_loop::LoopSettings,
    solver: &SolverArgs,
    out: &LoopArgs,
    quiet: bool,
    nlp: NlpArgs,
    model: &ModelArgs,
) -> Result<bool, String> {
    let compiled = compile_and_report(file, model)?;
    let Some(m) = &compiled.model else {
        return Ok(false);
    };
    let (sc, set, ev, spec) = scenario_spec(m, scenario, true)?;
    let seed = settings.seed.or(sc.seed).unwrap_or(0);
    let mut settings = settings.clone();
    // The closed loop's defaults, then the scenario's, then the command line's.
    scenario_solver(&compiled, sc, &mut settings.solver)?;
    solver.apply(&mut settings.solver)?;
    settings.terminal = terminal_region(m, &set, &ev, &spec, &out.qih.region(Some(seed), quiet)?)?;
    let total = settings.steps.or(sc.steps).unwrap_or(0) as u64;
    let bar = progress_bar(
        total,
        quiet,
        "{bar:40} {pos}/{len} steps  {per_sec}  eta {eta}  {msg}",
    )?;
    let mut failures = 0usize;
    let reduced = controller_code(m, &set, &ev, nlp, true)?;
    let plant = ModelCode {
        model: m,
        set: &set,
        ev: &ev,
    };
    // The CSV and the solver log are written as the run goes: a long run
    // (minutes a step on the train) leaves its steps so far if stopped.
    let create = |p: &str| {
        std::fs::File::create(p)
            .map(std::io::BufWriter::new)
            .map_err(|e| format!("cannot write `{p}`: {e}"))
    };
    let mut log = out.solver_log.as_deref().map(create).transpose()?;
    let mut rows = out.csv.as_deref().map(create).transpose()?;
    if let Some(f) = &mut rows {
        let names = |kind| {
            m.vars_of(kind)
                .map(|(_, v)| v.name.clone())
                .collect::<Vec<_>>()
        };
        let header = report::closed_loop::csv_header(
            &names(nmpcc::model::VarKind::State),
            &names(nmpcc::model::VarKind::Control),
        );
        f.write_all(header.as_bytes())
            .map_err(|e| format!("cannot write the CSV: {e}"))?;
    }
    let run = nmpcc::control::closed_loop::run(plant, reduced.code(), sc, &settings, &mut |r| {
        // A full disk loses the file's rest, not the run.
        if let Some(f) = &mut log {
            let text = report::iter_log(&r.log);
            let _ = writeln!(f, "step {} ({:?})\n{text}", r.step, r.status).and_then(|_| f.flush());
        }
        if let Some(f) = &mut rows {
            let row = report::closed_loop::csv_row(r);
            let _ = f.write_all(row.as_bytes()).and_then(|_| f.flush());
        }
        if r.fallback {
            failures += 1;
            let why = match &r.rejected {
                Some(e) => format!("the NLP's plan failed the one-step model check ({e})"),
                None => format!("the NLP failed ({:?})", r.status),
            };
            bar.println(format!(
                "step {}: {why}; applied the shifted previous plan",
                r.step
            ));
        }
        bar.set_message(format!(
            "{} it, {:.3} s, |x-x_ss|^2 {:.2e}, {failures} failed",
            r.iterations, r.solve_seconds, r.distance
        ));
        bar.inc(1);
    });
    bar.finish_and_clear();
    let run = run.map_err(|e| e.to_string())?;
    let summary = run.summary();
    let write = |path: &str, text: String| {
        std::fs::write(path, text).map_err(|e| format!("cannot write `{path}`: {e}"))
    };
    let summary_json = serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?;
    if let Some(p) = &out.json {
        write(p, report::closed_loop::run_json(&run)?)?;
    }
    if let Some(p) = &out.plot {
        report::closed_loop::plot(&run, p).map_err(|e| format!("cannot plot to `{p}`: {e}"))?;
    }
    println!("{summary_json}");
    if summary.failures > 0 {
        eprintln!(
            "warning: {} of {} NLPs failed; the controller applied its shifted previous plan there (the initial controls while it had none)",
            summary.failures, summary.steps
        );
    }
    let not_optimal: usize = summary
        .statuses
        .iter()
        .filter(|(status, _)| status.as_str() != "optimal")
        .map(|(_, n)| *n)
        .sum();
    if not_optimal > summary.failures {
        eprintln!(
            "note: {not_optimal} of {} NLPs did not end optimal (statuses: {}); an `acceptable` plan met only acceptable_tol",
            summary.steps,
            summary
                .statuses
                .iter()
                .map(|(s, n)| format!("{s} {n}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    Ok(true)
}

/// The QIH terminal region of a scenario (None without one), with a progress bar
/// over the samples.
fn terminal_region(
    m: &nmpcc::model::Model,
    set: &nmpcc::expr::kernel::KernelSet,
    ev: &Evaluator,
    spec: &nmpcc::transcribe::OcpSpec,
    how: &RegionArgs,
) -> Result<Option<nmpcc::control::terminal::TerminalRegion>, String> {
    let Some(nmpcc::model::Terminal::Qih { samples: n, .. }) = &spec.qih else {
        return Ok(None);
    };
    if let Some((bm, bq)) = how.bound {
        return nmpcc::control::terminal::from_bound(m, set, ev, spec, bm, bq).map(Some);
    }
    let bar = progress_bar(
        how.samples.unwrap_or(*n) as u64,
        how.quiet,
        "terminal region: {bar:40} {pos}/{len} one-step simulations  {per_sec}  eta {eta}",
    )?;
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let region = nmpcc::control::terminal::for_scenario(
        m,
        set,
        ev,
        spec,
        how.seed,
        how.samples,
        threads,
        &|| bar.inc(1),
    );
    bar.finish_and_clear();
    region
}

/// A progress bar on standard error, hidden with `--quiet` or when standard
/// error is not a terminal (CI logs, pipes).
fn progress_bar(total: u64, quiet: bool, template: &str) -> Result<indicatif::ProgressBar, String> {
    let bar = if quiet || !std::io::stderr().is_terminal() {
        indicatif::ProgressBar::hidden()
    } else {
        indicatif::ProgressBar::new(total)
    };
    bar.set_style(indicatif::ProgressStyle::with_template(template).map_err(|e| e.to_string())?);
    Ok(bar)
}
