//! `nmpcc eval FILE --at POINT.json`: residuals, Jacobians and Hessians at a
//! point given by name.

use super::{compiled_model, pretty, read, ModelArgs};
use nmpcc::report;

#[derive(clap::Args)]
pub struct Args {
    file: String,
    /// JSON object: {"x": 1, "der(x)": 0, "ss(x)": 0.5, "lambda": {"row": 1}}
    #[arg(long, value_name = "POINT.json")]
    at: String,
    #[arg(long)]
    json: bool,
    /// Use the interpreter instead of native code
    #[arg(long)]
    no_jit: bool,
    #[command(flatten)]
    model: ModelArgs,
}

pub fn run(args: Args) -> Result<bool, String> {
    let Some(compiled) = compiled_model(&args.file, &args.model, !args.no_jit)? else {
        return Ok(false);
    };
    let at = &args.at;
    let point: serde_json::Value =
        serde_json::from_str(&read(at)?).map_err(|e| format!("{at}: not valid JSON: {e}"))?;
    let (inputs, lambda) =
        report::eval::parse_point(&compiled.code, &point).map_err(|e| format!("{at}: {e}"))?;
    let rep = report::eval::evaluate(&compiled.code, &inputs, &lambda);
    if args.json {
        println!("{}", pretty(&rep)?);
    } else {
        print!("{}", report::eval::render(&rep));
    }
    Ok(true)
}
