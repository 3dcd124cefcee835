//! `nmpcc terminal FILE --scenario S`: a scenario's QIH terminal region, and
//! along its setpoint schedule.

use super::{
    compiled_model, pretty, region_source, samples_of, sampling_bar, write, Explain, ModelArgs,
};
use nmpcc::pipeline::{self, RegionSource};
use nmpcc::report;

#[derive(clap::Args)]
pub struct Args {
    file: String,
    #[arg(long)]
    scenario: String,
    /// Print JSON: M, q, c_f, c_u, radius, sigma_max_AK (the largest singular
    /// value of A - BK), spectral_radius_AK, lambda_max_W, lambda_min_W, K, P
    #[arg(long)]
    json: bool,
    /// Write the log-log scatter with the fitted bound (SVG)
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<String>,
    /// Samples (default: the scenario's `samples`)
    #[arg(long)]
    samples: Option<usize>,
    /// Seed of the sampling (default: the scenario's `seed`)
    #[arg(long)]
    seed: Option<u64>,
    /// Use this nonlinearity bound |phi| <= M |x|^q instead of sampling
    #[arg(long, value_name = "M,q")]
    bound: Option<String>,
    /// Replace the scenario's rho_x (for tuning sweeps, Tables 4.3-4.4)
    #[arg(long)]
    rho_x: Option<f64>,
    /// Replace the scenario's rho_u
    #[arg(long)]
    rho_u: Option<f64>,
    /// Write the plant's one-step map linearized at the first setpoint as
    /// JSON: `step`, `states`, `controls`, `x_ss`, `u_ss`, `A` = dx+/dx and
    /// `B` = dx+/du (row-major lists of rows), for analyses of one's own
    #[arg(long, value_name = "FILE.json")]
    linearization: Option<String>,
    #[arg(short, long)]
    quiet: bool,
    #[command(flatten)]
    model: ModelArgs,
}

pub fn run(args: Args) -> Result<bool, String> {
    let Some(compiled) = compiled_model(&args.file, &args.model, true)? else {
        return Ok(false);
    };
    let scenario = &args.scenario;
    let sc = compiled.scenario(scenario).explain(&compiled)?;
    let mut spec = nmpcc::transcribe::scenario::ocp_spec(&compiled.code, sc).explain(&compiled)?;
    let Some(qih) = spec.qih_mut() else {
        return Err(format!(
            "scenario `{scenario}` has no `terminal = qih(...)`: nothing to compute"
        ));
    };
    let (rho_x, rho_u) = (&mut qih.rho_x, &mut qih.rho_u);
    for (given, flag, slot) in [
        (args.rho_x, "--rho-x", rho_x),
        (args.rho_u, "--rho-u", rho_u),
    ] {
        if let Some(v) = given {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(format!("{flag} must be a finite number >= 0, not {v}"));
            }
            *slot = v;
        }
    }
    if args.bound.is_some() && args.plot.is_some() {
        return Err(
            "--plot draws the sampled points, and --bound skips the sampling: give one of them"
                .into(),
        );
    }
    let source = region_source(args.seed, args.samples, args.bound.as_deref())?;
    let bar = sampling_bar(samples_of(&spec, &source), args.quiet)?;
    let region = pipeline::terminal_region(&compiled.code, sc, &spec, &source, &|| bar.inc(1));
    bar.finish_and_clear();
    let region = region
        .explain(&compiled)?
        .ok_or("no QIH terminal conditions")?;
    let m = compiled.model();
    if let Some(path) = &args.linearization {
        let v = report::terminal::linearization_json(
            m,
            &spec.setpoint,
            spec.step,
            &region.a,
            &region.b,
        );
        write(path, v.to_string())?;
    }
    if let Some(p) = &args.plot {
        let title = format!("{}: nonlinearity bound, scenario {scenario}", m.name);
        report::figure::save(p, |to| report::terminal::bound_plot(&region, &title, to))
            .map_err(|e| format!("cannot plot to `{p}`: {e}"))?;
    }
    let later = nmpcc::control::terminal::along_schedule(&compiled.code, sc, &spec, &region)?;
    if args.json {
        let v = report::terminal::region_json(&region, &later)?;
        println!("{}", pretty(&v)?);
    } else {
        let origin = match source {
            RegionSource::Bound { .. } => "given (--bound)".to_string(),
            RegionSource::Sample { .. } => format!(
                "from {} samples ({} failed)",
                region.samples, region.failed_samples
            ),
        };
        print!(
            "{}",
            report::terminal::region_text(&region, &later, &origin)
        );
    }
    Ok(true)
}
