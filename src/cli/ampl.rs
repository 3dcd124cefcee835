//! `nmpcc STUB -AMPL [key=value ...]`: nmpcc as an AMPL solver. AMPL and
//! Pyomo write STUB.nl, run the solver, and read STUB.sol; options come from
//! the environment variable `nmpcc_options` and the `key=value` arguments
//! (Pyomo passes both). The exit code is 0 whenever a `.sol` file was
//! written, whatever the solve's outcome (the `.sol` file says it); 1 when
//! the problem could not be read or the options are wrong.

use nmpcc::lang::ast::Sense;
use nmpcc::nl::sol;
use nmpcc::report;

fn show(line: &nmpcc::solve::IterLog) {
    println!("{}", report::iter_line(line));
}

/// The `.nl` file of a stub, and the stub (`/tmp/x.nl` and `/tmp/x` both
/// name `/tmp/x.nl`; the solution goes to `/tmp/x.sol`).
fn stub_paths(stub: &str) -> (String, String) {
    match stub.strip_suffix(".nl") {
        Some(base) => (stub.to_string(), base.to_string()),
        None if std::path::Path::new(&format!("{stub}.nl")).exists() => {
            (format!("{stub}.nl"), stub.to_string())
        }
        None => (stub.to_string(), stub.to_string()),
    }
}

pub fn run(args: &[String]) -> Result<bool, String> {
    let mut stub: Option<&str> = None;
    let mut words: Vec<String> = std::env::var("nmpcc_options")
        .unwrap_or_default()
        .split_whitespace()
        .map(str::to_string)
        .collect();
    for a in args {
        if a == "-AMPL" || a == "-s" {
            continue;
        }
        if a.contains('=') || stub.is_some() {
            words.push(a.clone());
        } else {
            stub = Some(a);
        }
    }
    let stub =
        stub.ok_or("usage: nmpcc STUB -AMPL [key=value ...] (solves STUB.nl, writes STUB.sol)")?;
    let opts = sol::parse_options(words.iter().map(String::as_str))?;
    for w in &opts.warnings {
        eprintln!("nmpcc: warning: {w}");
    }
    let (nl_path, base) = stub_paths(stub);
    let problem = nmpcc::nl::read(&nl_path)?;
    for w in &problem.warnings {
        eprintln!("nmpcc: warning: {nl_path}: {w}");
    }
    let m = &problem.model;
    let version = env!("CARGO_PKG_VERSION");
    if opts.solve.print_level >= 1 {
        println!(
            "nmpcc {version}: {} variables, {} constraints",
            m.vars.len(),
            m.constraints.len()
        );
    }
    let code = nmpcc::jit::ModelCode::new(m.clone(), opts.jit).map_err(|e| e.to_string())?;
    let mut nlp = nmpcc::transcribe::StaticNlp::new(&code)
        .with_exact(problem.exact_vars.clone(), problem.exact_rows.clone());
    let mut sopts = opts.solve.clone();
    if let Some(f) = problem.scaling.as_ref().and_then(|s| s.objective) {
        sopts.obj_scaling_factor *= f;
    }
    if opts.solve.print_level >= 5 {
        println!("{}", report::ITER_HEADER);
        sopts.on_iteration = Some(nmpcc::solve::OnIteration::new(show));
    }
    let solution = nmpcc::solve::solve(&mut nlp, &sopts, None);
    let sense = m.objective.as_ref().map_or(Sense::Minimize, |o| o.sense);
    let objective = if sense == Sense::Maximize {
        -solution.objective
    } else {
        solution.objective
    };
    let message = format!(
        "nmpcc {version}: {}\n{} iterations, objective {objective:.10e}",
        sol::status_message(solution.status),
        solution.iterations
    );
    let sol_path = format!("{base}.sol");
    std::fs::write(
        &sol_path,
        sol::write(&problem.header, sense, &message, &solution),
    )
    .map_err(|e| format!("cannot write `{sol_path}`: {e}"))?;
    println!("{message}");
    Ok(true)
}
