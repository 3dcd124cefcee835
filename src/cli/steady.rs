//! `nmpcc steady FILE`: the steady-state problem, the optimum of a cost at
//! steady state or the equilibrium at fixed values.

use super::{compiled_model, solver_options, write, ModelArgs, SolveLimits, SolverArgs};
use nmpcc::model::{Model, SetpointSpec, VarId, VarKind};
use nmpcc::report;
use nmpcc::solve::Problem;
use nmpcc::transcribe::steady::SteadyNlp;

#[derive(clap::Args)]
pub struct Args {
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
}

pub fn run(args: Args) -> Result<bool, String> {
    let Some(compiled) = compiled_model(&args.file, &args.model, true)? else {
        return Ok(false);
    };
    let code = &compiled.code;
    let m = compiled.model();
    let cost = match &args.objective {
        Some(name) => {
            let id = m
                .cost_by_name(name)
                .ok_or_else(|| format!("the model has no cost `{name}`"))?;
            Some(
                nmpcc::transcribe::scenario::cost_kernel(m, &code.set, id)
                    .ok_or("cost kernel missing")?,
            )
        }
        None => None,
    };
    let fixed = parse_fixed(m, &args.fix)?;
    let guess: Vec<f64> = m.vars.iter().map(|v| v.init.unwrap_or(0.0)).collect();
    let mut nlp =
        SteadyNlp::new(code, cost, &fixed, &guess).ok_or("the model has no DAE equations")?;
    if cost.is_none() {
        degrees_of_freedom(m, &nlp, &fixed)?;
    }
    if let Some(path) = &args.nl {
        write(path, nlp.to_nl())?;
    }
    let sopts = solver_options(
        &SolveLimits::default(),
        args.verbose,
        &SolverArgs::default(),
    )?;
    let sol = nmpcc::solve::solve(&mut nlp, &sopts, None);
    let values = nlp.values(&sol.x);
    if args.json {
        let vals: serde_json::Map<String, serde_json::Value> = m
            .vars
            .iter()
            .zip(&values)
            .map(|(v, x)| (v.name.clone(), serde_json::json!(x)))
            .collect();
        let units: serde_json::Map<String, serde_json::Value> = m
            .vars
            .iter()
            .filter_map(|v| {
                v.unit
                    .as_ref()
                    .map(|u| (v.name.clone(), serde_json::json!(u)))
            })
            .collect();
        println!(
            "{}",
            serde_json::json!({"status": sol.status, "objective": sol.objective, "iterations": sol.iterations, "values": vals, "units": units})
        );
    } else {
        println!("status: {}", report::status_text(&sol));
        println!("objective: {}", report::number(sol.objective));
        for (v, x) in m.vars.iter().zip(&values) {
            let unit = v.unit.as_ref().map(|u| format!(" {u}")).unwrap_or_default();
            println!("  {} = {}{unit}", v.name, report::number(*x));
        }
    }
    if !sol.status.is_success() {
        eprintln!("error: the solver stopped: {}", report::status_text(&sol));
        eprint!("{}", report::blocking_rows(&mut nlp, &sol.x, 8));
        if m.vars.iter().any(|v| v.soft.is_some()) || m.constraints.iter().any(|c| c.soft.is_some())
        {
            eprintln!(
                "note: the steady-state problem holds soft bounds and constraints as hard ones"
            );
        }
    }
    Ok(sol.status.is_success())
}

/// `--fix NAME=VALUE`s as (variable, value).
fn parse_fixed(m: &Model, fix: &[String]) -> Result<Vec<(VarId, f64)>, String> {
    fix.iter()
        .map(|f| {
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
            Ok((v, x))
        })
        .collect()
}

/// An equilibrium without an objective must leave no degrees of freedom:
/// otherwise the solver returns an arbitrary one of many. Refuses, naming
/// the controls left free.
fn degrees_of_freedom(m: &Model, nlp: &SteadyNlp, fixed: &[(VarId, f64)]) -> Result<(), String> {
    let equations = nlp.equations();
    let (xl, xu, _, _) = nlp.bounds();
    let unknowns = (0..nlp.n()).filter(|&j| xl[j] < xu[j]).count();
    let free = unknowns.saturating_sub(equations);
    if free == 0 {
        return Ok(());
    }
    let controls: Vec<String> = m
        .vars_of(VarKind::Control)
        .filter(|(v, _)| !fixed.iter().any(|(f, _)| f == v))
        .map(|(_, var)| var.name.clone())
        .collect();
    let setpoint = match &m.setpoint {
        Some(SetpointSpec::Steady { .. }) => {
            " (the model's own `setpoint = steady(...)` says how its setpoint is found: `nmpcc compile FILE` prints it)"
        }
        _ => "",
    };
    Err(format!(
        "the steady state has {free} degree(s) of freedom left ({unknowns} unknowns, {equations} equations; free controls: {}): fix them with --fix NAME=VALUE, or choose the best with --objective COST{setpoint}",
        if controls.is_empty() { "none".to_string() } else { controls.join(", ") }
    ))
}
