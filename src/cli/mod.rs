//! The `nmpcc` command line: one module per command, each parsing its
//! arguments, making one call into the library (mostly `nmpcc::pipeline`) and
//! printing through `nmpcc::report`. All IO lives here; the library only
//! returns data.

pub mod ampl;
mod check;
mod compare;
mod compile;
mod eval;
mod inspect;
mod iss;
mod lqr;
mod realtime;
mod regularize;
mod samples;
mod simulate;
mod solve;
mod steady;
mod terminal;

use clap::{Parser, Subcommand};
use nmpcc::lang::{self, diag, Compiled, Options};
use nmpcc::pipeline::{CompiledModel, RegionSource};
use nmpcc::report;
use std::io::IsTerminal;

#[derive(Parser)]
#[command(name = "nmpcc", version, about = "Nonlinear model predictive control compiler", long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Parse and check model files; one summary line per model
    Check(check::Args),
    /// Compile a model and emit an intermediate form
    Compile(compile::Args),
    /// Show the derivative code of a model: expressions, sparsity, Cranelift IR
    Inspect(inspect::Args),
    /// Solve a static NLP (a model with `var`s), or with --scenario the first
    /// open-loop optimal-control problem of a scenario
    Solve(solve::Args),
    /// Run a scenario's closed loop: NMPC against the plant simulator. With
    /// --open-loop --controls FILE.csv, apply the controls of the CSV file
    /// (`time,CONTROL...`, each row holding until the next) to the plant alone
    Simulate(Box<simulate::Args>),
    /// Compute a scenario's QIH terminal region (thesis 4.2.1, 6.2.1): LQR at the
    /// setpoint, one-step simulations from sampled states, the fitted bound
    /// |phi| <= M |x|^q, c_f (eq. 4.16 or 6.2), c_u and the radius
    Terminal(terminal::Args),
    /// The LQR of a scenario at its first setpoint, without sampling: A, B,
    /// K, P, A - BK, its spectral radius and largest singular value
    Lqr(lqr::Args),
    /// Solve the steady-state problem: the optimum of a cost at steady state
    Steady(steady::Args),
    /// Sufficient regularization weights for eNMPC-reg (thesis 5.3): the
    /// Gershgorin bounds of the rotated stage cost's Hessian at the economic
    /// steady state, and a `cost` line to paste
    Regularize(regularize::Args),
    /// Run several scenarios' closed loops, nominal and (with --uncertainty)
    /// under one noise realization, and print the comparison table of their
    /// sums (thesis Tables 5.2-5.4), with a figure of all trajectories
    Compare(compare::Args),
    /// Evaluate residuals, Jacobians and Hessians at a point given by name (JSON)
    Eval(eval::Args),
    /// ISS bounds of a scenario's NMPC (thesis 3.4): sample initial states,
    /// solve the open-loop NLP at each (every core; --shard K/N, resumable
    /// --out), fit alpha1, alpha2, alpha3 and l_V, and print gamma, b, beta
    /// and k_0 for each eps1; or the bounds of given fits (--params)
    Iss(Box<iss::Args>),
}

/// Run a parsed command line: `Ok(false)` when the command ran and failed
/// (errors in the model, a solver that stopped), `Err` for bad input.
pub fn run(cli: Cli) -> Result<bool, String> {
    match cli.command {
        Command::Check(a) => check::run(a),
        Command::Compile(a) => compile::run(a),
        Command::Inspect(a) => inspect::run(a),
        Command::Solve(a) => solve::run(a),
        Command::Simulate(a) => simulate::run(*a),
        Command::Terminal(a) => terminal::run(a),
        Command::Lqr(a) => lqr::run(a),
        Command::Steady(a) => steady::run(a),
        Command::Regularize(a) => regularize::run(a),
        Command::Compare(a) => compare::run(a),
        Command::Eval(a) => eval::run(a),
        Command::Iss(a) => iss::run(*a),
    }
}

#[derive(clap::Args, Clone)]
struct ModelArgs {
    /// Override a parameter: `--param NT=20`, `--param col1.NF=15`, `--param alpha[A]=2.1`
    #[arg(long = "param", value_name = "NAME=VALUE")]
    params: Vec<String>,
}

#[derive(clap::Args, Clone, Copy, Default)]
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
    /// The region as these flags ask for it (`seed`: the command's --seed).
    fn source(&self, seed: Option<u64>) -> Result<RegionSource, String> {
        region_source(seed, self.samples, self.bound.as_deref())
    }
}

/// A sampled region, or one from `--bound M,q`.
fn region_source(
    seed: Option<u64>,
    samples: Option<usize>,
    bound: Option<&str>,
) -> Result<RegionSource, String> {
    Ok(match bound.map(parse_bound).transpose()? {
        Some((m, q)) => RegionSource::Bound { m, q },
        None => RegionSource::Sample {
            seed,
            samples,
            threads: std::thread::available_parallelism().map_or(1, |n| n.get()),
        },
    })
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
            let text = read(path)?;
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

/// The iteration log on stderr from print_level 5 on (`-v`), once every
/// setting that may ask for it is in.
fn with_iteration_log(mut opts: nmpcc::solve::Options) -> nmpcc::solve::Options {
    fn show(line: &nmpcc::solve::IterLog) {
        eprintln!("{}", report::iter_line(line));
    }
    if opts.print_level >= 5 {
        eprintln!("{}", report::ITER_HEADER);
        opts.on_iteration = Some(nmpcc::solve::OnIteration::new(show));
    }
    opts
}

/// A scenario's `solver = {...}` over `opts`; notes go to stderr, an option
/// the solver does not take is an error naming its line.
fn scenario_solver(
    sources: &nmpcc::source::Sources,
    sc: &nmpcc::model::Scenario,
    opts: &mut nmpcc::solve::Options,
) -> Result<(), String> {
    match nmpcc::control::apply_solver_settings(sc, opts) {
        Ok(notes) => {
            for (span, note) in notes {
                eprintln!("note: {}: {note}", sources.location(span));
            }
            Ok(())
        }
        Err((span, e)) => Err(format!("{}: {e}", sources.location(span))),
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
    Ok(lang::compile_text(path, read(path)?, opts))
}

/// Compile a file with the command line's overrides and print its diagnostics.
fn compile_and_report(file: &str, model: &ModelArgs) -> Result<Compiled, String> {
    let opts = parse_overrides(model)?;
    let compiled = compile(file, &opts)?;
    print_diags(&compiled);
    Ok(compiled)
}

/// A file compiled to code (native if `jit`), its diagnostics printed;
/// `None` when it has errors.
fn compiled_model(
    file: &str,
    model: &ModelArgs,
    jit: bool,
) -> Result<Option<CompiledModel>, String> {
    let compiled = compile_and_report(file, model)?;
    let Some(m) = compiled.model else {
        return Ok(None);
    };
    CompiledModel::new(m, compiled.sources, jit)
        .map(Some)
        .map_err(|e| e.to_string())
}

fn print_diags(c: &Compiled) {
    if c.diags.is_empty() {
        return;
    }
    let color = std::io::stderr().is_terminal();
    eprint!("{}", diag::render(&c.sources, &c.diags, color));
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

/// Whether `solve` reads a file as AMPL's `.nl` (by its name or its first
/// bytes) rather than as a model.
fn is_nl_file(path: &str) -> bool {
    let mut head = [0u8; 2];
    let n = std::fs::File::open(path)
        .and_then(|mut f| std::io::Read::read(&mut f, &mut head))
        .unwrap_or(0);
    nmpcc::nl::is_nl(path, &head[..n])
}

/// A library error as the command line prints it: after the model location
/// it points at (`file:line:col: ...`).
trait Explain<T> {
    fn explain(self, compiled: &CompiledModel) -> Result<T, String>;
}

impl<T> Explain<T> for Result<T, nmpcc::Error> {
    fn explain(self, compiled: &CompiledModel) -> Result<T, String> {
        self.map_err(|e| e.render(&compiled.sources))
    }
}

fn read(path: &str) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("cannot read `{path}`: {e}"))
}

fn write(path: &str, text: impl AsRef<[u8]>) -> Result<(), String> {
    std::fs::write(path, text).map_err(|e| format!("cannot write `{path}`: {e}"))
}

fn pretty(v: &impl serde::Serialize) -> Result<String, String> {
    serde_json::to_string_pretty(v).map_err(|e| e.to_string())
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

/// The bar shown while a QIH region is sampled (`samples` one-step simulations).
fn sampling_bar(samples: usize, quiet: bool) -> Result<indicatif::ProgressBar, String> {
    progress_bar(
        samples as u64,
        quiet,
        "terminal region: {bar:40} {pos}/{len} one-step simulations  {per_sec}  eta {eta}",
    )
}

/// How many one-step simulations a scenario's region takes (0: none, or a
/// given bound).
fn samples_of(spec: &nmpcc::transcribe::OcpSpec, source: &RegionSource) -> usize {
    match (spec.qih(), source) {
        (Some(qih), RegionSource::Sample { samples, .. }) => samples.unwrap_or(qih.samples),
        _ => 0,
    }
}

/// A scenario prepared as the command line asks: its QIH region sampled with
/// a progress bar (hidden if `quiet`) or from `--bound`.
fn prepare(
    compiled: &CompiledModel,
    name: &str,
    qih: &QihArgs,
    seed: Option<u64>,
    nlp: NlpArgs,
    quiet: bool,
) -> Result<nmpcc::pipeline::ScenarioProblem, String> {
    let sc = compiled.scenario(name).explain(compiled)?.clone();
    let spec = nmpcc::transcribe::scenario::ocp_spec(&compiled.code, &sc).explain(compiled)?;
    let source = qih.source(seed)?;
    let bar = sampling_bar(samples_of(&spec, &source), quiet)?;
    let how = nmpcc::pipeline::Prepare {
        keep_algebraics: nlp.keep_algebraics,
        region: source,
        on_sample: &|| bar.inc(1),
    };
    let problem = nmpcc::pipeline::ScenarioProblem::from_spec(&compiled.code, sc, spec, &how)
        .and_then(|p| p.with_plant_of(compiled));
    bar.finish_and_clear();
    problem.explain(compiled)
}
