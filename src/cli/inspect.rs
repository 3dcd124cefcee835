//! `nmpcc inspect FILE`: the derivative code of a model (expressions,
//! sparsity, Cranelift IR).

use super::{compile_and_report, ModelArgs};
use clap::ValueEnum;
use nmpcc::jit::evaluator::Evaluator;
use nmpcc::jit::JitOptions;
use nmpcc::report;

#[derive(clap::Args)]
pub struct Args {
    file: String,
    #[arg(long, value_enum, default_value_t = What::Derivatives)]
    what: What,
    /// Only this kernel (`dae`, `constraints`, a cost name) or row (an equation,
    /// cost or constraint name; `vle` selects `vle[...]`)
    #[arg(long)]
    select: Option<String>,
    #[command(flatten)]
    model: ModelArgs,
}

#[derive(Clone, Copy, ValueEnum)]
enum What {
    /// Derivative expressions in the language's syntax, with shared temporaries
    Derivatives,
    /// Sparsity counts, and pictures for small kernels
    Sparsity,
    /// The Cranelift IR of every kernel function
    Ir,
}

pub fn run(args: Args) -> Result<bool, String> {
    let compiled = compile_and_report(&args.file, &args.model)?;
    let Some(m) = &compiled.model else {
        return Ok(false);
    };
    let set = nmpcc::expr::kernel::build(m);
    let select = args.select.as_deref();
    if let Some(s) = select {
        if !report::selects_something(&set, s) {
            let names = report::selectable(&set);
            let hint = nmpcc::text::closest(s, names.iter().map(String::as_str))
                .map(|c| format!("; did you mean `{c}`?"))
                .unwrap_or_default();
            return Err(format!(
                "--select {s}: no kernel, equation, cost or constraint has this name{hint}"
            ));
        }
    }
    let text = match args.what {
        What::Derivatives => report::derivatives(m, &set, select),
        What::Sparsity => report::sparsity(m, &set, select),
        What::Ir => {
            let jit = JitOptions {
                keep_ir: true,
                ..JitOptions::default()
            };
            let ev = Evaluator::new(&set, true, &jit).map_err(|e| e.to_string())?;
            report::ir(&set, &ev, select)
        }
    };
    print!("{text}");
    Ok(true)
}
