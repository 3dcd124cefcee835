//! `nmpcc steady FILE`: the steady-state problem, the optimum of a cost at
//! steady state or the equilibrium at fixed values.

use super::{compiled_model, solver_options, write, ModelArgs, SolveLimits, SolverArgs};
use nmpcc::model::{Model, VarId};
use nmpcc::report;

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
    let m = compiled.model();
    let fixed = parse_fixed(m, &args.fix)?;
    let mut nlp = nmpcc::pipeline::steady_nlp(&compiled.code, args.objective.as_deref(), &fixed)?;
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
        println!("{}", report::steady_json(m, &sol, &values));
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
    let named = fix
        .iter()
        .map(|f| {
            let (name, value) = f
                .split_once('=')
                .ok_or_else(|| format!("--fix {f}: expected NAME=VALUE"))?;
            let x: f64 = value
                .trim()
                .parse()
                .map_err(|_| format!("--fix {f}: `{value}` is not a number"))?;
            Ok((name.trim().to_string(), x))
        })
        .collect::<Result<Vec<_>, String>>()?;
    nmpcc::pipeline::fixed_values(m, &named).map_err(|e| format!("--fix: {e}"))
}
