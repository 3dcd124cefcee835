//! `nmpcc regularize FILE`: sufficient regularization weights for eNMPC-reg
//! (thesis 5.3) at the economic steady state.

use super::{compiled_model, pretty, ModelArgs};
use nmpcc::report;

#[derive(clap::Args)]
pub struct Args {
    file: String,
    /// The economic cost whose steady-state optimum the weights are for
    #[arg(long, default_value = "economic")]
    cost: String,
    /// Added to every Gershgorin bound (the thesis's weights use 0.01)
    #[arg(long, default_value_t = 0.01)]
    margin: f64,
    /// Print JSON: names, values, weights, hessian, margin
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    model: ModelArgs,
}

pub fn run(args: Args) -> Result<bool, String> {
    if !(args.margin >= 0.0 && args.margin.is_finite()) {
        return Err(format!(
            "--margin must be a finite number >= 0, not {}",
            args.margin
        ));
    }
    let Some(compiled) = compiled_model(&args.file, &args.model, true)? else {
        return Ok(false);
    };
    let m = compiled.model();
    let id = m
        .cost_by_name(&args.cost)
        .ok_or_else(|| format!("the model has no cost `{}`", args.cost))?;
    let kernel = nmpcc::transcribe::scenario::cost_kernel(m, &compiled.code.set, id)
        .ok_or("cost kernel missing")?;
    let r = nmpcc::control::regularize::sufficient_weights(&compiled.code, kernel, args.margin)
        .map_err(|e| e.render(&compiled.sources))?;
    if args.json {
        println!("{}", pretty(&r)?);
    } else {
        print!("{}", report::regularization_text(m, &r));
    }
    Ok(true)
}
