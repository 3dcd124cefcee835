//! `nmpcc terminal FILE --scenario S`: a scenario's QIH terminal region, and
//! along its setpoint schedule.

use super::samples::{merged, read_set, Out, Reader};
use super::{compiled_model, pretty, region_source, sampling_bar, write, Explain, ModelArgs};
use nmpcc::control::sampling::{self, Shard};
use nmpcc::control::terminal::{self, RegionSample, TerminalRegion};
use nmpcc::pipeline::{self, RegionSource};
use nmpcc::report;
use nmpcc::report::samples::SampleMeta;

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
    /// Threads of the sampling (default: every core)
    #[arg(long)]
    threads: Option<usize>,
    /// Simulate only the K-th of N parts of the sample set (`--shard 3/100`); merge the files with --fit
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    /// Write the samples here as they are simulated; a file of the same sample set is resumed
    #[arg(long, value_name = "FILE.csv")]
    out: Option<String>,
    /// The region from saved samples (one file or the shards of one set) instead of sampling
    #[arg(long, value_name = "FILE.csv", num_args = 1..)]
    fit: Vec<String>,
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
    let region = match source {
        RegionSource::Bound { .. } => {
            let region = pipeline::terminal_region(&compiled.code, sc, &spec, &source, &|| {});
            region
                .explain(&compiled)?
                .ok_or("no QIH terminal conditions")?
        }
        RegionSource::Sample { .. } => match sampled_region(&args, &compiled, sc, &spec)? {
            Some(region) => region,
            None => return Ok(true),
        },
    };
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

/// The region from one-step simulations: sampled here (every core, or
/// --threads; resuming --out), or merged from shard files (--fit). None
/// when only a shard of the set was simulated.
fn sampled_region(
    args: &Args,
    compiled: &nmpcc::pipeline::CompiledModel,
    sc: &nmpcc::model::Scenario,
    spec: &nmpcc::transcribe::OcpSpec,
) -> Result<Option<TerminalRegion>, String> {
    let code = &compiled.code;
    let seed = args.seed.or(sc.seed).unwrap_or(0);
    let threads = args.threads.unwrap_or_else(sampling::all_cores);
    let plan = terminal::scenario_sampling(code, spec, seed, args.samples, threads)?;
    let qih = spec.qih().ok_or("no QIH terminal conditions")?;
    let meta = SampleMeta::new(
        "terminal",
        &[
            ("model", compiled.model().name.clone()),
            ("scenario", sc.name.clone()),
            ("seed", seed.to_string()),
            ("count", plan.count.to_string()),
            ("radius", plan.radius.to_string()),
            ("rho_x", qih.rho_x.to_string()),
            ("rho_u", qih.rho_u.to_string()),
        ],
    );
    let reader: Reader<'_, RegionSample> = &report::terminal::read_samples;
    if !args.fit.is_empty() {
        let samples = merged(&args.fit, &meta, reader, |s| s.index)?;
        return terminal::scenario_region_from(code, spec, &samples).map(Some);
    }
    let shard = args
        .shard
        .as_deref()
        .map(Shard::parse)
        .transpose()?
        .unwrap_or_default();
    let mut have = match &args.out {
        Some(p) if std::path::Path::new(p).exists() => read_set(p, &meta, reader)?,
        _ => Vec::new(),
    };
    let done: std::collections::HashSet<usize> = have.iter().map(|s| s.index).collect();
    let todo: Vec<usize> = shard
        .range(plan.count)
        .filter(|i| !done.contains(i))
        .collect();
    let writer = match args.out.as_deref() {
        Some(p) => {
            let kept = have.iter().map(report::terminal::sample_row);
            Some(Out::create(
                p,
                &report::terminal::samples_header(&meta),
                kept,
            )?)
        }
        None => None,
    };
    let bar = sampling_bar(todo.len(), args.quiet)?;
    let new = terminal::scenario_samples(code, spec, &plan, &todo, &|s| {
        if let Some(w) = &writer {
            w.row(&report::terminal::sample_row(s));
        }
        bar.inc(1);
    });
    bar.finish_and_clear();
    have.extend(new?);
    have.sort_by_key(|s| s.index);
    if !shard.is_whole() {
        let r = shard.range(plan.count);
        eprintln!(
            "shard {}/{}: samples {}..{} simulated{}; the region from the merged shards: --fit FILE...",
            shard.k + 1,
            shard.n,
            r.start,
            r.end,
            args.out.as_deref().map(|p| format!(" into {p}")).unwrap_or_default()
        );
        return Ok(None);
    }
    terminal::scenario_region_from(code, spec, &have).map(Some)
}
