//! `nmpcc compile FILE`: the flat model in the language, or a scenario's
//! collocated NLP (its sizes, or an AMPL `.nl` file).

use super::{compile_and_report, write, Explain, ModelArgs, NlpArgs, QihArgs};
use clap::ValueEnum;
use nmpcc::pipeline::CompiledModel;

#[derive(clap::Args)]
pub struct Args {
    file: String,
    /// What to emit
    #[arg(long, value_enum, default_value_t = Emit::Dae)]
    emit: Emit,
    /// Write to this file instead of standard output
    #[arg(short, long)]
    output: Option<String>,
    /// The scenario whose NLP to build (for --emit nlp)
    #[arg(long)]
    scenario: Option<String>,
    /// JSON instead of text (for --emit nlp)
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    qih: QihArgs,
    #[command(flatten)]
    nlp: NlpArgs,
    #[command(flatten)]
    model: ModelArgs,
}

#[derive(Clone, Copy, ValueEnum)]
enum Emit {
    /// The flat DAE (or NLP) as readable text
    Dae,
    /// The collocated NLP of a scenario: its sizes (with --scenario)
    Nlp,
    /// The collocated NLP of a scenario as an AMPL .nl file (with --scenario)
    Nl,
}

pub fn run(args: Args) -> Result<bool, String> {
    let compiled = compile_and_report(&args.file, &args.model)?;
    let Some(m) = compiled.model else {
        return Ok(false);
    };
    let text = match args.emit {
        Emit::Dae => m.to_string(),
        Emit::Nl => {
            let name = args
                .scenario
                .as_deref()
                .ok_or("--emit nl needs --scenario NAME")?;
            let compiled =
                CompiledModel::new(m, compiled.sources, true).map_err(|e| e.to_string())?;
            // The region nmpcc would solve with (same seed), so the file
            // is the NLP of `solve --scenario`.
            let problem = super::prepare(&compiled, name, &args.qih, None, args.nlp, false)?;
            problem.nlp().map_err(|e| e.to_string())?.to_nl()
        }
        Emit::Nlp => {
            let name = args
                .scenario
                .as_deref()
                .ok_or("--emit nlp needs --scenario NAME")?;
            let compiled =
                CompiledModel::new(m, compiled.sources, true).map_err(|e| e.to_string())?;
            let s = nmpcc::pipeline::nlp_sizes(&compiled, name, args.nlp.keep_algebraics)
                .explain(&compiled)?;
            if args.json {
                super::pretty(&s)? + "\n"
            } else {
                format!(
                    "scenario {name}: horizon {}, {} collocation points\n  variables: {}\n  equality constraints: {}\n  inequality constraints: {}\n  jacobian nonzeros: {}\n  hessian nonzeros (lower): {}\n",
                    s.horizon, s.collocation, s.variables, s.equality_constraints, s.inequality_constraints, s.jacobian_nonzeros, s.hessian_nonzeros
                )
            }
        }
    };
    match &args.output {
        Some(path) => write(path, text)?,
        None => print!("{text}"),
    }
    Ok(true)
}
