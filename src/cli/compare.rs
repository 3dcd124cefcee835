//! `nmpcc compare FILE --cases "a; b, c; d" [--uncertainty U]`: closed loops
//! of several scenarios, nominal and under one noise realization, as the
//! thesis's comparison tables (5.2–5.4) and one figure.

use super::{
    compiled_model, progress_bar, scenario_solver, write, Explain, ModelArgs, NlpArgs, QihArgs,
    SolverArgs,
};
use nmpcc::compare::{self, Job};
use nmpcc::control::closed_loop::LoopSettings;
use nmpcc::report;
use std::io::Write;

#[derive(clap::Args)]
pub struct Args {
    file: String,
    /// The cases: scenario names, `,` between cases and `;` between groups
    /// (a group of several gets an average row), e.g.
    /// `tracking; reg_100, reg_075; esc, esc_090; economic`
    #[arg(long)]
    cases: String,
    /// A scenario whose noise (`noise`, `disturbance_noise`, `seed`) every
    /// case is run again with, for the table's second column: every case
    /// sees the same realization; a hard endpoint is softened (thesis 5.5.1)
    #[arg(long, value_name = "SCENARIO")]
    uncertainty: Option<String>,
    /// Sampling steps of every run (default: each scenario's `steps`)
    #[arg(long)]
    steps: Option<usize>,
    /// Closed loops run at a time (default: the machine's cores); each uses
    /// one core, so solve times are measured with the others busy
    #[arg(long)]
    jobs: Option<usize>,
    /// Write the table as JSON: per case its summaries (nominal, uncertain)
    #[arg(long, value_name = "FILE")]
    json: Option<String>,
    /// Write the figure: every case's distance to the setpoint (and, for small
    /// models, each state and control), nominal and uncertain side by side
    /// (SVG, or PNG for FILE.png); with adaptive horizons among the cases, the thesis's four panels
    /// (Figures 6.4-6.7: distance with the terminal region's radius,
    /// controls, horizon, solve time)
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<String>,
    /// Write each run's steps as CSV into this folder (`SCENARIO.csv`), as
    /// the runs go
    #[arg(long, value_name = "DIR")]
    csv_dir: Option<String>,
    #[command(flatten)]
    qih: QihArgs,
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
    let groups = compare::parse_cases(&args.cases)?;
    let Some(compiled) = compiled_model(&args.file, &args.model, true)? else {
        return Ok(false);
    };
    let uncertainty = match &args.uncertainty {
        Some(u) => Some(compiled.scenario(u).explain(&compiled)?.clone()),
        None => None,
    };
    let threads = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let mut jobs = Vec::new();
    for name in groups.iter().flatten() {
        let sc = compiled.scenario(name).explain(&compiled)?;
        if let Some(st) = sc.stabilizing.as_ref().filter(|st| st.delta > 1.0) {
            eprintln!("note: `{name}`: {}", nmpcc::pipeline::delta_note(st.delta));
        }
        let variants = std::iter::once((sc.clone(), false)).chain(
            uncertainty
                .iter()
                .map(|u| (compare::with_uncertainty(sc, u), true)),
        );
        for (scenario, uncertain) in variants {
            let mut settings = LoopSettings {
                steps: args.steps,
                ..Default::default()
            };
            // Several loops at a time already use the cores.
            settings.parallel_starts &= threads == 1;
            scenario_solver(&compiled.sources, &scenario, &mut settings.solver)?;
            args.solver.apply(&mut settings.solver)?;
            jobs.push(Job {
                case: name.clone(),
                scenario,
                uncertain,
                settings,
            });
        }
    }
    let total: usize = jobs
        .iter()
        .map(|j| j.settings.steps.or(j.scenario.steps).unwrap_or(0))
        .sum();
    let bar = progress_bar(
        total as u64,
        args.quiet,
        "{bar:40} {pos}/{len} steps of all runs  {per_sec}  eta {eta}  {msg}",
    )?;
    let how = nmpcc::pipeline::Prepare {
        keep_algebraics: args.nlp.keep_algebraics,
        region: args.qih.source(None)?,
        on_sample: &|| {},
    };
    // A table of the train's runs takes hours: each run's CSV is written as
    // it goes, so that a stopped table leaves its steps so far.
    let csv_files = match &args.csv_dir {
        Some(dir) => run_csv_files(&compiled, dir, &jobs)?,
        None => Vec::new(),
    };
    let csv_files: Vec<std::sync::Mutex<std::io::BufWriter<std::fs::File>>> =
        csv_files.into_iter().map(std::sync::Mutex::new).collect();
    let on_step = |job: usize, r: &nmpcc::control::closed_loop::StepRecord| {
        if let Some(Ok(mut f)) = csv_files.get(job).map(|f| f.lock()) {
            // A full disk loses the file's rest, not the table.
            let row = report::closed_loop::csv_row(r);
            let _ = f.write_all(row.as_bytes()).and_then(|_| f.flush());
        }
        bar.set_message(format!("{} step {}", jobs[job].scenario.name, r.step));
        bar.inc(1);
    };
    let runs = compare::run_jobs(&compiled, &jobs, &how, threads, &on_step).explain(&compiled)?;
    bar.finish_and_clear();
    let table = compare::table(
        compiled.model(),
        &groups,
        &jobs,
        &runs,
        args.uncertainty.as_deref(),
    );
    if let Some(p) = &args.json {
        write(p, super::pretty(&table)?)?;
    }
    if let Some(p) = &args.plot {
        let mut columns = vec![("nominal", compare::runs_of(&jobs, &runs, false))];
        if uncertainty.is_some() {
            columns.push(("with uncertainty", compare::runs_of(&jobs, &runs, true)));
        }
        let all = columns
            .iter()
            .flat_map(|(_, runs)| runs.iter().map(|r| r.1));
        let adaptive = report::horizon::any_adaptive(all);
        let drawn = report::figure::save(p, |to| {
            if adaptive {
                report::horizon::plot(&columns, to)
            } else {
                report::compare::plot(&columns, to)
            }
        });
        drawn.map_err(|e| format!("cannot plot to `{p}`: {e}"))?;
    }
    println!("{}", report::compare::markdown(&table));
    println!("{}", report::compare::details(&table));
    if let Some(lines) = report::compare::solve_time_savings(&table) {
        println!("{lines}");
    }
    Ok(runs.iter().all(Result::is_ok))
}

/// `DIR/SCENARIO.csv` for every job, each with its header.
fn run_csv_files(
    compiled: &nmpcc::pipeline::CompiledModel,
    dir: &str,
    jobs: &[Job],
) -> Result<Vec<std::io::BufWriter<std::fs::File>>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create `{dir}`: {e}"))?;
    let header = report::closed_loop::csv_header_of(compiled.model());
    jobs.iter()
        .map(|job| {
            let path = format!("{dir}/{}.csv", job.scenario.name);
            let mut f = std::fs::File::create(&path)
                .map(std::io::BufWriter::new)
                .map_err(|e| format!("cannot write `{path}`: {e}"))?;
            f.write_all(header.as_bytes())
                .map_err(|e| format!("cannot write `{path}`: {e}"))?;
            Ok(f)
        })
        .collect()
}
