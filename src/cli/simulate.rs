//! `nmpcc simulate FILE --scenario S`: the closed loop, with a progress bar
//! and its outputs; with `--open-loop --controls FILE.csv`, the plant alone.

use super::{
    compiled_model, progress_bar, read, scenario_solver, write, Explain, ModelArgs, NlpArgs,
    QihArgs, SolverArgs,
};
use nmpcc::control::closed_loop::{LoopSettings, StepRecord};
use nmpcc::control::open_loop::{self, OpenLoopError};
use nmpcc::model::VarKind;
use nmpcc::report;
use std::io::Write;

#[derive(clap::Args)]
pub struct Args {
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
    /// Write a figure: states, controls, distance to setpoint, solve times (SVG, or PNG for FILE.png)
    #[arg(long, value_name = "FILE.svg|FILE.png")]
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
    /// Realtime modes: apply a correction the control bounds clipped without
    /// first simulating it on the model (the delay stays one backsolve)
    #[arg(long)]
    no_correction_check: bool,
    /// eNMPC-sc (thesis Table 5.1): at step K, also solve the NLP for each δ
    /// with the run's V and L_tr, and print the predicted Σ (L_ec - L_ss) and
    /// first move of each: `--sweep-delta 5:0.99,0.9,0.7,0.5,0.3,0.1,0.01`
    #[arg(long, value_name = "K:D1,D2,...")]
    sweep_delta: Option<String>,
    #[command(flatten)]
    qih: QihArgs,
    #[command(flatten)]
    realtime: super::realtime::RealtimeArgs,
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
}

pub fn run(args: Args) -> Result<bool, String> {
    if args.open_loop {
        return run_open_loop(&args);
    }
    if args.controls.is_some() {
        return Err("--controls is for --open-loop runs".into());
    }
    let scenario = args
        .scenario
        .as_deref()
        .ok_or("simulate needs --scenario NAME (or --open-loop --controls FILE.csv)")?;
    run_closed_loop(&args, scenario)
}

/// `--open-loop`: the plant alone under the controls of a CSV file.
fn run_open_loop(args: &Args) -> Result<bool, String> {
    let path = args
        .controls
        .as_deref()
        .ok_or("--open-loop needs --controls FILE.csv")?;
    let closed_loop_only = [
        ("--json", args.json.is_some()),
        ("--steps", args.steps.is_some()),
        ("--seed", args.seed.is_some()),
        ("--inject-failure", !args.inject_failure.is_empty()),
        ("--solver-log", args.solver_log.is_some()),
        ("--sweep-delta", args.sweep_delta.is_some()),
    ];
    if let Some((flag, _)) = closed_loop_only.iter().find(|(_, given)| *given) {
        return Err(format!(
            "{flag} applies to closed-loop runs; --open-loop writes its states with --csv FILE"
        ));
    }
    let Some(compiled) = compiled_model(&args.file, &args.model, true)? else {
        return Ok(false);
    };
    let table = report::read_controls_csv(&read(path)?).map_err(|e| format!("{path}: {e}"))?;
    let in_file = |e: OpenLoopError| match e {
        OpenLoopError::Plant { .. } => e.to_string(),
        _ => format!("{path}: {e}"),
    };
    let ids = open_loop::input_ids(&compiled.code, &table.names).map_err(in_file)?;
    let m = compiled.model();
    let start = match &args.scenario {
        Some(name) => {
            let sc = compiled.scenario(name).explain(&compiled)?;
            nmpcc::transcribe::scenario::ocp_spec(&compiled.code, sc)
                .explain(&compiled)?
                .x0
        }
        None => m
            .vars_of(VarKind::State)
            .map(|(_, v)| v.init.unwrap_or(0.0))
            .collect(),
    };
    let path_of_states =
        open_loop::simulate(&compiled.code, start, &ids, &table.times, &table.values)
            .map_err(in_file)?;
    let names: Vec<String> = m
        .vars_of(VarKind::State)
        .map(|(_, v)| v.name.clone())
        .collect();
    let out = report::trajectory_csv(&names, &[], &path_of_states, &[]);
    match &args.csv {
        Some(p) => write(p, out)?,
        None => print!("{out}"),
    }
    if let Some(p) = &args.plot {
        let figure = report::closed_loop::OpenLoopFigure {
            model: m,
            states: &path_of_states,
            inputs: &ids,
            input_times: &table.times,
            input_values: &table.values,
        };
        report::figure::save(p, |to| report::closed_loop::plot_open_loop(&figure, to))
            .map_err(|e| format!("cannot plot to `{p}`: {e}"))?;
    }
    Ok(true)
}

/// The closed loop, with a progress bar; the CSV and the solver log are
/// written as the run goes.
fn run_closed_loop(args: &Args, scenario: &str) -> Result<bool, String> {
    let Some(compiled) = compiled_model(&args.file, &args.model, true)? else {
        return Ok(false);
    };
    let problem = super::prepare(
        &compiled, scenario, &args.qih, args.seed, args.nlp, args.quiet,
    )?;
    let sc = &problem.scenario;
    if let Some(st) = sc.stabilizing.as_ref().filter(|st| st.delta > 1.0) {
        eprintln!("note: {}", nmpcc::pipeline::delta_note(st.delta));
    }
    let mut settings = LoopSettings {
        steps: args.steps,
        seed: args.seed,
        inject_failures: args.inject_failure.clone(),
        check_plan: !args.no_plan_check,
        delta_sweep: args.sweep_delta.as_deref().map(parse_sweep).transpose()?,
        realtime: args.realtime.apply(sc.realtime)?,
        check_clipped_corrections: !args.no_correction_check,
        ..Default::default()
    };
    if settings.delta_sweep.is_some() && sc.stabilizing.is_none() {
        return Err(format!(
            "--sweep-delta needs an eNMPC-sc scenario (`stabilizing = sc(...)`); `{scenario}` has none"
        ));
    }
    // The closed loop's defaults, then the scenario's, then the command line's.
    scenario_solver(&compiled.sources, sc, &mut settings.solver)?;
    args.solver.apply(&mut settings.solver)?;
    let total = settings.steps.or(sc.steps).unwrap_or(0) as u64;
    let bar = progress_bar(
        total,
        args.quiet,
        "{bar:40} {pos}/{len} steps  {per_sec}  eta {eta}  {msg}",
    )?;
    // A long run (minutes a step on the train) leaves its steps so far if stopped.
    let create = |p: &str| {
        std::fs::File::create(p)
            .map(std::io::BufWriter::new)
            .map_err(|e| format!("cannot write `{p}`: {e}"))
    };
    let mut log = args.solver_log.as_deref().map(create).transpose()?;
    let mut rows = args.csv.as_deref().map(create).transpose()?;
    if let Some(f) = &mut rows {
        let header = report::closed_loop::csv_header_of(compiled.model());
        f.write_all(header.as_bytes())
            .map_err(|e| format!("cannot write the CSV: {e}"))?;
    }
    let mut failures = 0usize;
    let mut on_step = |r: &StepRecord| {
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
            bar.println(report::closed_loop::fallback_line(r));
        }
        bar.set_message(format!(
            "{} it, {:.3} s, |x-x_ss|^2 {:.2e}, {failures} failed",
            r.iterations, r.solve_seconds, r.distance
        ));
        bar.inc(1);
    };
    let run = problem.closed_loop(&settings, &mut on_step);
    bar.finish_and_clear();
    let run = run.explain(&compiled)?;
    let summary = run.summary();
    if let Some(p) = &args.json {
        write(p, report::closed_loop::run_json(&run)?)?;
    }
    if let Some(p) = &args.plot {
        // Adaptive horizons: the thesis's four panels (Figures 6.4-6.7).
        let drawn = report::figure::save(p, |to| {
            if report::horizon::any_adaptive(std::iter::once(&run)) {
                let name = run.scenario.as_str();
                report::horizon::plot(&[(name, vec![(name, &run)])], to)
            } else {
                report::closed_loop::plot(&run, to)
            }
        });
        drawn.map_err(|e| format!("cannot plot to `{p}`: {e}"))?;
    }
    println!("{}", super::pretty(&summary)?);
    if let Some(ds) = &settings.delta_sweep {
        if run.sweep.is_empty() {
            eprintln!(
                "note: no δ sweep at step {}: the stabilizing row was left out there (k = 0, or just after a setpoint change or reset)",
                ds.at
            );
        } else {
            eprint!("{}", report::closed_loop::sweep_table(&run, ds.at));
        }
    }
    for line in report::closed_loop::summary_notes(&summary) {
        eprintln!("{line}");
    }
    Ok(true)
}

/// `--sweep-delta K:D1,D2,...`.
fn parse_sweep(text: &str) -> Result<nmpcc::control::closed_loop::DeltaSweep, String> {
    let bad = || {
        format!("--sweep-delta takes `K:D1,D2,...` (a step and δ values > 0), e.g. `5:0.99,0.5,0.01`, not `{text}`")
    };
    let (at, list) = text.split_once(':').ok_or_else(bad)?;
    let at: usize = at.trim().parse().map_err(|_| bad())?;
    let deltas = list
        .split(',')
        .map(|d| {
            d.trim()
                .parse::<f64>()
                .ok()
                .filter(|d| *d > 0.0 && d.is_finite())
        })
        .collect::<Option<Vec<f64>>>()
        .ok_or_else(bad)?;
    Ok(nmpcc::control::closed_loop::DeltaSweep { at, deltas })
}
