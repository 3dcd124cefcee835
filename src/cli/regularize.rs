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
    /// Print JSON: names, values, weights, hessian, margin, points, space
    #[arg(long)]
    json: bool,
    /// `reduced` (default): the Hessian over states and controls with the
    /// algebraic variables eliminated (Z'HZ), weights a stage cost at element
    /// starts can carry; `full`: over states, algebraics and controls
    #[arg(long, default_value = "reduced")]
    space: String,
    /// Also bound the Hessian at N random points around the steady state
    /// (states and controls scaled by 1 + U(-r, r), algebraics solved); each
    /// weight is the largest over all points
    #[arg(long, default_value_t = 0)]
    samples: usize,
    /// r of --samples
    #[arg(long, default_value_t = 0.1)]
    sample_radius: f64,
    /// Seed of --samples
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// The name of the cost in the printed `cost NAME = ...` line
    #[arg(long, default_value = "tracking")]
    name: String,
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
    use nmpcc::control::regularize::{sufficient_weights, Sampling, Space};
    let space = match args.space.as_str() {
        "reduced" => Space::Reduced,
        "full" => Space::Full,
        other => return Err(format!("--space is `reduced` or `full`, not `{other}`")),
    };
    if !(args.sample_radius > 0.0 && args.sample_radius < 1.0) {
        return Err(format!(
            "--sample-radius must be in (0, 1), not {}",
            args.sample_radius
        ));
    }
    let sampling = Sampling {
        samples: args.samples,
        radius: args.sample_radius,
        seed: args.seed,
    };
    let r = sufficient_weights(&compiled.code, kernel, args.margin, space, sampling)
        .map_err(|e| e.render(&compiled.sources))?;
    if args.json {
        println!("{}", pretty(&r)?);
    } else {
        print!("{}", report::regularization_text(m, &r, &args.name));
    }
    Ok(true)
}
