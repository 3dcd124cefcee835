//! `nmpcc lqr FILE --scenario S`: the LQR at a scenario's first setpoint.

use super::{compiled_model, pretty, Explain, ModelArgs};
use nmpcc::report;

#[derive(clap::Args)]
pub struct Args {
    file: String,
    #[arg(long)]
    scenario: String,
    /// Print JSON (the matrices as lists of rows)
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    model: ModelArgs,
}

pub fn run(args: Args) -> Result<bool, String> {
    let Some(compiled) = compiled_model(&args.file, &args.model, true)? else {
        return Ok(false);
    };
    let sc = compiled.scenario(&args.scenario).explain(&compiled)?;
    let spec = nmpcc::transcribe::scenario::ocp_spec(&compiled.code, sc).explain(&compiled)?;
    let lq = nmpcc::control::terminal::lqr_for_scenario(&compiled.code, &spec)?;
    let m = compiled.model();
    if args.json {
        let v = report::terminal::lqr_json(m, &spec.setpoint, spec.step, &lq);
        println!("{}", pretty(&v)?);
    } else {
        print!("{}", report::terminal::lqr_text(m, &lq));
    }
    Ok(true)
}
