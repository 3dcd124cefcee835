//! `nmpcc solve FILE`: a static NLP (a `.nmpc` model with `var`s, or an `.nl`
//! file), or with `--scenario` a scenario's first optimal-control NLP.

use super::{
    base_solver_options, compiled_model, is_nl_file, pretty, read, scenario_solver, solver_options,
    with_iteration_log, write, ModelArgs, NlpArgs, QihArgs, SolveLimits, SolverArgs,
};
use nmpcc::jit::ModelCode;
use nmpcc::report;
use nmpcc::solve::{Problem, Solution, Status, WarmStart};
use nmpcc::transcribe::CollocatedNlp;

#[derive(clap::Args)]
pub struct Args {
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
}

impl Args {
    fn limits(&self) -> SolveLimits {
        SolveLimits {
            tol: self.tol,
            max_iter: self.max_iter,
            max_seconds: self.max_seconds,
            bound_relax_factor: self.bound_relax_factor,
        }
    }
}

pub fn run(args: Args) -> Result<bool, String> {
    match &args.scenario {
        Some(name) => solve_scenario(&args, name),
        None => solve_static_file(&args),
    }
}

fn solve_scenario(args: &Args, name: &str) -> Result<bool, String> {
    let file = &args.file;
    if is_nl_file(file) {
        return Err(format!(
            "`{file}` is an .nl file: it has no scenarios; solve it without --scenario"
        ));
    }
    let Some(compiled) = compiled_model(file, &args.model, !args.no_jit)? else {
        return Ok(false);
    };
    let problem = super::prepare(&compiled, name, &args.qih, None, args.nlp, false)?;
    let mut nlp = problem.nlp().map_err(|e| e.to_string())?;
    // The flags, the scenario's `solver`, then --options-file and --option.
    let mut sopts = base_solver_options(&args.limits(), args.verbose)?;
    scenario_solver(&compiled.sources, &problem.scenario, &mut sopts)?;
    args.solver.apply(&mut sopts)?;
    let mut sopts = with_iteration_log(sopts);
    let warm = match &args.start {
        Some(path) => {
            sopts.for_given_start();
            Some(read_start(path, Problem::n(&nlp), Problem::m(&nlp))?)
        }
        None => None,
    };
    let sol = nmpcc::solve::solve(&mut nlp, &sopts, warm.as_ref());
    if let Some(path) = &args.write_point {
        let point = serde_json::json!({
            "x": sol.x,
            "lambda": sol.lambda,
            "z_lower": sol.z_lower,
            "z_upper": sol.z_upper,
        });
        write(path, point.to_string())?;
    }
    print_scenario_solution(args, &nlp, &sol)?;
    if sol.status == Status::EvaluationError {
        let problems = nlp.non_finite(&sol.x, 1000);
        eprint!(
            "{}",
            report::non_finite(&nlp.code(), &compiled.sources, &problems)
        );
    }
    if !sol.status.is_success() {
        eprintln!("error: the solver stopped: {}", report::status_text(&sol));
        scaling_hints(&compiled);
    }
    Ok(sol.status.is_success())
}

/// After a failed solve: `check`'s scaling hints, where it has any (a
/// badly scaled model is a common reason).
fn scaling_hints(compiled: &nmpcc::pipeline::CompiledModel) {
    let m = compiled.model();
    let mut hints = nmpcc::pipeline::scaling_diagnostics(m);
    hints.extend(nmpcc::pipeline::row_scaling_diagnostics(m).unwrap_or_default());
    if hints.is_empty() {
        return;
    }
    eprintln!("note: the model may be badly scaled for the solver:");
    let color = std::io::IsTerminal::is_terminal(&std::io::stderr());
    eprint!(
        "{}",
        nmpcc::lang::diag::render(&compiled.sources, &hints, color)
    );
}

/// The trajectory as CSV (`--csv`), and the result as JSON or text.
fn print_scenario_solution(args: &Args, nlp: &CollocatedNlp, sol: &Solution) -> Result<(), String> {
    let (states, controls) = nlp.trajectory(&sol.x);
    let (state_names, control_names) = (nlp.state_names(), nlp.control_names());
    if let Some(path) = &args.csv {
        let text = report::trajectory_csv(&state_names, &control_names, &states, &controls);
        write(path, text)?;
    }
    if args.json {
        println!("{}", pretty(&report::scenario_solution_json(nlp, sol))?);
    } else {
        print!("{}", report::scenario_solution_text(sol, &nlp.sizes()));
    }
    Ok(())
}

fn solve_static_file(args: &Args) -> Result<bool, String> {
    let file = &args.file;
    if args.start.is_some() || args.write_point.is_some() {
        return Err(
            "--start and --write-point apply to a scenario's NLP: give --scenario NAME".into(),
        );
    }
    let sopts = solver_options(&args.limits(), args.verbose, &args.solver)?;
    let jit = !args.no_jit;
    if is_nl_file(file) {
        if !args.model.params.is_empty() {
            return Err("--param applies to .nmpc models, not to .nl files".into());
        }
        let p = nmpcc::nl::read(file)?;
        for w in &p.warnings {
            eprintln!("warning: {file}: {w}");
        }
        let exact = (p.exact_vars.clone(), p.exact_rows.clone());
        let mut sopts = sopts;
        if let Some(f) = p.scaling.as_ref().and_then(|s| s.objective) {
            sopts.obj_scaling_factor *= f;
        }
        let code = ModelCode::new(p.model, jit).map_err(|e| e.to_string())?;
        return solve_static(args, &code, &p.sources, &sopts, exact);
    }
    let Some(compiled) = compiled_model(file, &args.model, jit)? else {
        return Ok(false);
    };
    let m = compiled.model();
    if !m.is_static_nlp() {
        let names: Vec<&str> = m.scenarios.iter().map(|s| s.name.as_str()).collect();
        return Err(format!(
            "`{file}` is a dynamic model: pick one of its scenarios with `--scenario NAME` (it has: {})",
            if names.is_empty() { "none".to_string() } else { names.join(", ") }
        ));
    }
    solve_static(
        args,
        &compiled.code,
        &compiled.sources,
        &sopts,
        Default::default(),
    )
}

/// Solve a static NLP (a `.nmpc` model's or an `.nl` file's) and print the
/// result: the summary or JSON, and on failure the report of why.
fn solve_static(
    args: &Args,
    code: &ModelCode,
    sources: &nmpcc::source::Sources,
    sopts: &nmpcc::solve::Options,
    exact: (Vec<bool>, Vec<bool>),
) -> Result<bool, String> {
    let mut nlp = nmpcc::transcribe::StaticNlp::new(code).with_exact(exact.0, exact.1);
    let sol = nmpcc::solve::solve(&mut nlp, sopts, None);
    if let Some(path) = &args.csv {
        write(path, report::static_solution_csv(&nlp, &sol))?;
    }
    if !sol.status.is_success() {
        eprintln!("error: the solver stopped: {}", report::status_text(&sol));
        eprint!("{}", report::solve_failure(code, sources, &sol));
    }
    if args.json {
        println!("{}", pretty(&report::solve_json(&code.model, &sol))?);
    } else {
        print!("{}", report::solve_summary(&code.model, &sol));
    }
    Ok(sol.status.is_success())
}

/// A starting point for `solve --start`: `x`, and multipliers where given
/// (zeros where not), each checked against the NLP's size.
fn read_start(path: &str, n: usize, m: usize) -> Result<WarmStart, String> {
    let text = read(path)?;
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
    Ok(WarmStart {
        x: field("x", n, true)?,
        lambda: field("lambda", m, false)?,
        z_lower: field("z_lower", n, false)?,
        z_upper: field("z_upper", n, false)?,
    })
}
