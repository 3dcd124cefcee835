//! `nmpcc iss FILE --scenario S`: ISS bounds of a scenario's NMPC (thesis
//! 3.4): sample initial states, solve the open-loop NLP at each (on every
//! core, in shards, resumable), fit α1, α2, α3 and l_V, and compute γ, b, β
//! and k_0 for each ε1 and σ form; or the bounds alone from given fits.

use super::samples::{merged, read_set, Out, Reader};
use super::{compiled_model, progress_bar, scenario_solver, ModelArgs};
use nmpcc::control::closed_loop::distance;
use nmpcc::control::iss::{self, BetaForm, BoundRow, Fits, IssSample, PowerLaw, SampleFits};
use nmpcc::control::sampling::{self, SampleSet, Shard};
use nmpcc::model::{Distribution, VarKind};
use nmpcc::pipeline::{CompiledModel, ScenarioProblem};
use nmpcc::report::iss as out;
use nmpcc::report::samples::SampleMeta;

#[derive(clap::Args)]
pub struct Args {
    file: String,
    /// The tracking scenario whose NMPC is analysed (its NLP, noise, initial state)
    #[arg(long)]
    scenario: String,
    /// Initial states to sample (thesis 3.5.2: 100,000)
    #[arg(long, default_value_t = 100_000)]
    samples: usize,
    /// Seed of the sample set (default: the scenario's `seed`, else 0)
    #[arg(long)]
    seed: Option<u64>,
    /// The sampled box: x_ss ± REGION·|x_ss| per state (0.5: the thesis's 0.5 to 1.5 C_ss)
    #[arg(long, default_value_t = 0.5)]
    region: f64,
    /// Threads (default: every core)
    #[arg(long)]
    threads: Option<usize>,
    /// Solve only the K-th of N parts of the sample set (`--shard 3/100`); merge the files with --fit
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    /// Write the samples here as they are solved; a file of the same sample set is resumed (its samples are not solved again)
    #[arg(long, value_name = "FILE.csv")]
    out: Option<String>,
    /// Fit and bound from saved samples (one file or the shards of one set) instead of sampling
    #[arg(long, value_name = "FILE.csv", num_args = 1..)]
    fit: Vec<String>,
    /// No sampling: the fits given, `N1,mu1,N2,mu2` (thesis 3.5.2: 1.4,2.2,2.9,1.85)
    #[arg(long = "params", value_name = "N1,mu1,N2,mu2")]
    given: Option<String>,
    /// The slope bound l_V(r) = c r + t, given (guaranteed σ with --params)
    #[arg(long, value_name = "c,t")]
    slope: Option<String>,
    /// With --params: the radius the fits hold to (default: the sampled box's corner)
    #[arg(long)]
    r_max: Option<f64>,
    /// α3: `N3,mu3`, or `fit` (to the first stage costs); default λ_min(Q) s²
    #[arg(long)]
    alpha3: Option<String>,
    /// ε1 values, in (0, 1)
    #[arg(long, value_delimiter = ',', default_value = "0.6,0.8,0.999999")]
    eps1: Vec<f64>,
    /// ε2 of α̂4, in (0, 1)
    #[arg(long, default_value_t = 0.99)]
    eps2: f64,
    /// σ: approximate, guaranteed or both
    #[arg(long, default_value = "both")]
    sigma: String,
    /// The noise bound ||w|| (default: from the scenario's uniform noise)
    #[arg(long)]
    w_bar: Option<f64>,
    /// Lipschitz constant of the dynamics in w (1: additive noise)
    #[arg(long, default_value_t = 1.0)]
    lw: f64,
    /// β's iteration: value-space (the derivation's) or printed (3.16d as printed)
    #[arg(long, default_value = "value-space")]
    beta: String,
    /// |x_0 - x_ss| of the β curve (default: the scenario's initial state's)
    #[arg(long)]
    x0: Option<f64>,
    /// Steps of the β curve (default: the scenario's `steps`)
    #[arg(long)]
    steps: Option<usize>,
    /// Also run the scenario's closed loop and check it against β and γ
    #[arg(long)]
    closed_loop: bool,
    /// Print JSON: the fits, θ, B, every ε1's r*, b, γ, k_0 and β, counts and timings
    #[arg(long)]
    json: bool,
    /// Write the figures PREFIX_values.svg (Fig. 3.3), PREFIX_slopes.svg (3.4), PREFIX_bounds_SIGMA.svg (3.1, 3.2, 3.5); PREFIX.png for PNG files
    #[arg(long, value_name = "PREFIX")]
    plot: Option<String>,
    #[arg(short, long)]
    quiet: bool,
    #[command(flatten)]
    model: ModelArgs,
}

pub fn run(args: Args) -> Result<bool, String> {
    let Some(compiled) = compiled_model(&args.file, &args.model, true)? else {
        return Ok(false);
    };
    let problem = super::prepare(
        &compiled,
        &args.scenario,
        &Default::default(),
        args.seed,
        Default::default(),
        args.quiet,
    )?;
    let settings = Settings::of(&args, &problem)?;
    if let Some(p) = &args.given {
        let fits = given_fits(p, args.slope.as_deref(), settings.alpha3(&problem)?)?;
        let r_max = args.r_max.unwrap_or(settings.region.radius());
        let rows = iss::bounds(&fits, &settings.bounds, r_max);
        return report(&args, &settings, &problem, &fits, None, &rows);
    }
    let Some((samples, timing)) = samples(&args, &compiled, &problem, &settings)? else {
        return Ok(true);
    };
    let alpha3 = settings.alpha3(&problem)?;
    let guaranteed = settings.bounds.sigmas.contains(&iss::Sigma::Guaranteed);
    let sf = iss::fit_samples(&samples, &settings.region.center, alpha3, guaranteed)?;
    let rows = iss::bounds(&sf.fits, &settings.bounds, sf.r_max);
    let sampled = Sampled {
        fits: &sf,
        samples: &samples,
        timing: &timing,
    };
    report(&args, &settings, &problem, &sf.fits, Some(sampled), &rows)
}

/// Everything the run needs besides the model.
struct Settings {
    set: SampleSet,
    region: iss::StateBox,
    shard: Shard,
    threads: usize,
    bounds: iss::Settings,
    alpha3: Option<String>,
    /// The box's half-width relative to |x_ss| (--region).
    relative: f64,
}

impl Settings {
    fn of(args: &Args, problem: &ScenarioProblem) -> Result<Settings, String> {
        if !(args.region > 0.0 && args.region.is_finite()) {
            return Err(format!("--region must be > 0, not {}", args.region));
        }
        let center = state_values(problem, &problem.spec.setpoint);
        let region = iss::StateBox::relative(&center, args.region);
        let sigmas = match args.sigma.as_str() {
            "approximate" => vec![iss::Sigma::Approximate],
            "guaranteed" => vec![iss::Sigma::Guaranteed],
            "both" => vec![iss::Sigma::Approximate, iss::Sigma::Guaranteed],
            s => {
                return Err(format!(
                    "--sigma takes approximate, guaranteed or both, not `{s}`"
                ))
            }
        };
        let beta = match args.beta.as_str() {
            "value-space" => BetaForm::ValueSpace,
            "printed" => BetaForm::Printed,
            b => return Err(format!("--beta takes value-space or printed, not `{b}`")),
        };
        let x0 = match args.x0 {
            Some(r) => r,
            None => distance(&problem.spec.x0, &center),
        };
        let w_bar = match args.w_bar {
            Some(w) => w,
            None => noise_bound(problem, &center)?,
        };
        Ok(Settings {
            set: SampleSet {
                seed: args.seed.or(problem.scenario.seed).unwrap_or(0),
                count: args.samples,
            },
            region,
            shard: args
                .shard
                .as_deref()
                .map(Shard::parse)
                .transpose()?
                .unwrap_or_default(),
            threads: args.threads.unwrap_or_else(sampling::all_cores),
            bounds: iss::Settings {
                eps1: args.eps1.clone(),
                eps2: args.eps2,
                w_bar,
                l_w: args.lw,
                sigmas,
                beta,
                x0,
                steps: args.steps.or(problem.scenario.steps).unwrap_or(50),
            },
            alpha3: args.alpha3.clone(),
            relative: args.region,
        })
    }

    /// α3 as asked: given, None (fit it), or λ_min(Q) s².
    fn alpha3(&self, problem: &ScenarioProblem) -> Result<Option<PowerLaw>, String> {
        match self.alpha3.as_deref() {
            Some("fit") => Ok(None),
            Some(text) => {
                let v = numbers(text, 2, "--alpha3 takes N3,mu3 or fit")?;
                Ok(Some(PowerLaw { n: v[0], mu: v[1] }))
            }
            None => iss::quadratic_alpha3(&problem.model, &problem.spec).map(Some),
        }
    }

    fn meta(&self, compiled: &CompiledModel, scenario: &str) -> SampleMeta {
        SampleMeta::new(
            "iss",
            &[
                ("model", compiled.model().name.clone()),
                ("scenario", scenario.to_string()),
                ("seed", self.set.seed.to_string()),
                ("count", self.set.count.to_string()),
                ("region", self.relative.to_string()),
            ],
        )
    }
}

fn state_values(problem: &ScenarioProblem, all: &[f64]) -> Vec<f64> {
    problem
        .model
        .model
        .vars_of(VarKind::State)
        .map(|(v, _)| all[v.index()])
        .collect()
}

/// ||w|| of the scenario's uniform state noise: the Euclidean norm of the
/// noise box's half-widths (relative ones scaled by each state's setpoint).
fn noise_bound(problem: &ScenarioProblem, center: &[f64]) -> Result<f64, String> {
    let Some(noise) = problem.scenario.noise else {
        return Err(format!(
            "scenario `{}` has no `noise`: give the noise bound with --w-bar W",
            problem.scenario.name
        ));
    };
    let Distribution::Uniform { lo, hi } = noise.dist else {
        return Err(
            "the scenario's noise is normal, which has no bound: give one with --w-bar W".into(),
        );
    };
    let half = lo.abs().max(hi.abs());
    Ok(center
        .iter()
        .map(|c| if noise.relative { half * c.abs() } else { half })
        .map(|h| h * h)
        .sum::<f64>()
        .sqrt())
}

fn numbers(text: &str, count: usize, what: &str) -> Result<Vec<f64>, String> {
    let v: Option<Vec<f64>> = text.split(',').map(|t| t.trim().parse().ok()).collect();
    match v {
        Some(v) if v.len() == count && v.iter().all(|x| x.is_finite()) => Ok(v),
        _ => Err(format!("{what}, not `{text}`")),
    }
}

fn given_fits(params: &str, slope: Option<&str>, alpha3: Option<PowerLaw>) -> Result<Fits, String> {
    let p = numbers(
        params,
        4,
        "--params takes N1,mu1,N2,mu2 (e.g. 1.4,2.2,2.9,1.85)",
    )?;
    let slope = slope
        .map(|s| numbers(s, 2, "--slope takes c,t (e.g. 5.4,0.24)"))
        .transpose()?
        .map(|v| iss::SlopeBound { c: v[0], t: v[1] });
    Ok(Fits {
        alpha1: PowerLaw { n: p[0], mu: p[1] },
        alpha2: PowerLaw { n: p[2], mu: p[3] },
        alpha3: alpha3.ok_or("--alpha3 fit needs samples: with --params give N3,mu3")?,
        slope,
    })
}

/// The samples to fit: read (--fit), or solved (this shard, resuming
/// --out). None: a shard of a larger set was solved and written, nothing
/// to fit yet.
fn samples(
    args: &Args,
    compiled: &CompiledModel,
    problem: &ScenarioProblem,
    s: &Settings,
) -> Result<Option<(Vec<IssSample>, Timing)>, String> {
    let meta = s.meta(compiled, &problem.scenario.name);
    let reader: Reader<'_, IssSample> = &out::read_samples;
    if !args.fit.is_empty() {
        let merged = merged(&args.fit, &meta, reader, |x| x.index)?;
        return Ok(Some((merged, Timing::default())));
    }
    // A single solve's options (as `solve --scenario`), then the scenario's.
    let mut opts = nmpcc::solve::Options::default();
    scenario_solver(&compiled.sources, &problem.scenario, &mut opts)?;
    let mut have = match &args.out {
        Some(p) if std::path::Path::new(p).exists() => read_set(p, &meta, reader)?,
        _ => Vec::new(),
    };
    let done: std::collections::HashSet<usize> = have.iter().map(|x| x.index).collect();
    let todo: Vec<usize> = s
        .shard
        .range(s.set.count)
        .filter(|i| !done.contains(i))
        .collect();
    let header = out::samples_header(&meta, &state_names(problem));
    let writer = match args.out.as_deref() {
        Some(p) => Some(Out::create(p, &header, have.iter().map(out::sample_row))?),
        None => None,
    };
    let bar = progress_bar(
        todo.len() as u64,
        args.quiet,
        "iss: {bar:40} {pos}/{len} NLPs  {per_sec}  eta {eta}",
    )?;
    let sampler = problem.iss_sampler(&opts);
    let started = std::time::Instant::now();
    let solved = sampler.solve(&s.set, &s.region, &todo, s.threads, &|x| {
        if let Some(w) = &writer {
            w.row(&out::sample_row(x));
        }
        bar.inc(1);
    });
    bar.finish_and_clear();
    let solved = solved?;
    let seconds = started.elapsed().as_secs_f64();
    if !args.quiet && !todo.is_empty() {
        eprintln!(
            "note: {} NLPs in {seconds:.1} s ({:.1} per second on {} threads){}",
            todo.len(),
            todo.len() as f64 / seconds,
            s.threads,
            if done.is_empty() {
                String::new()
            } else {
                format!("; {} resumed from the file", done.len())
            }
        );
    }
    have.extend(solved);
    have.sort_by_key(|x| x.index);
    if !s.shard.is_whole() {
        let r = s.shard.range(s.set.count);
        eprintln!(
            "shard {}/{}: samples {}..{} solved{}; fit the merged shards with --fit FILE...",
            s.shard.k + 1,
            s.shard.n,
            r.start,
            r.end,
            args.out
                .as_deref()
                .map(|p| format!(" into {p}"))
                .unwrap_or_default()
        );
        return Ok(None);
    }
    let timing = Timing {
        solved: todo.len(),
        seconds,
        threads: s.threads,
    };
    Ok(Some((have, timing)))
}

/// The NLPs this run solved, in how long, on how many threads.
#[derive(Default, serde::Serialize)]
struct Timing {
    solved: usize,
    seconds: f64,
    threads: usize,
}

fn state_names(problem: &ScenarioProblem) -> Vec<String> {
    problem
        .model
        .model
        .vars_of(VarKind::State)
        .map(|(_, v)| v.name.clone())
        .collect()
}

/// The closed loop's |x_k − x_ss| (with the scenario's noise).
fn closed_loop_distances(problem: &ScenarioProblem, steps: usize) -> Result<Vec<f64>, String> {
    let settings = nmpcc::control::closed_loop::LoopSettings {
        steps: Some(steps),
        ..Default::default()
    };
    let run = problem
        .closed_loop(&settings, &mut |_| {})
        .map_err(|e| e.to_string())?;
    Ok(run.records.iter().map(|r| r.distance.sqrt()).collect())
}

/// Steps where the trajectory left the bound: |x_k| > β_k before k_0,
/// > γ from k_0 on.
fn violations(row: &BoundRow, distances: &[f64]) -> Option<usize> {
    let gamma = row.gamma?;
    let k0 = row.k0.unwrap_or(usize::MAX);
    Some(
        distances
            .iter()
            .enumerate()
            .filter(|&(k, &d)| {
                let bound = if k < k0 {
                    row.beta.get(k).copied().unwrap_or(gamma)
                } else {
                    gamma
                };
                d > bound * (1.0 + 1e-9)
            })
            .count(),
    )
}

/// What came of the sampling: the fits, the samples, the run's timing.
#[derive(Clone, Copy)]
struct Sampled<'a> {
    fits: &'a SampleFits,
    samples: &'a [IssSample],
    timing: &'a Timing,
}

/// Print the result (text or JSON) and draw the figures.
fn report(
    args: &Args,
    s: &Settings,
    problem: &ScenarioProblem,
    fits: &Fits,
    sampled: Option<Sampled<'_>>,
    rows: &[BoundRow],
) -> Result<bool, String> {
    let distances = match args.closed_loop {
        true => Some(closed_loop_distances(problem, s.bounds.steps + 1)?),
        false => None,
    };
    let a4 = iss::Alpha4Hat::new(fits, s.bounds.eps2);
    if args.json {
        let checks: Vec<Option<usize>> = distances
            .as_ref()
            .map(|d| rows.iter().map(|r| violations(r, d)).collect())
            .unwrap_or_default();
        let v = serde_json::json!({
            "scenario": problem.scenario.name,
            "x_ss": s.region.center,
            "fits": fits,
            "samples": sampled.map(|x| x.fits),
            "timing": sampled.map(|x| x.timing),
            "seed": s.set.seed,
            "theta": a4.theta,
            "B": a4.b,
            "eps2": s.bounds.eps2,
            "w_bar": s.bounds.w_bar,
            "l_w": s.bounds.l_w,
            "beta_form": s.bounds.beta,
            "x0": s.bounds.x0,
            "bounds": rows,
            "closed_loop": distances.as_ref().map(|d| serde_json::json!({"distance": d, "violations": checks})),
        });
        println!("{}", super::pretty(&v)?);
    } else {
        print!("{}", out::text(fits, sampled.map(|x| x.fits), rows));
        if let Some(d) = &distances {
            for r in rows {
                if let Some(n) = violations(r, d) {
                    println!(
                        "closed loop against eps1 = {}, sigma {:?}: {n} of {} steps outside the bound",
                        r.eps1,
                        r.sigma,
                        d.len()
                    );
                }
            }
        }
    }
    if let Some(prefix) = &args.plot {
        figures(prefix, problem, fits, sampled, rows, distances.as_deref())?;
    }
    Ok(rows.iter().any(|r| r.gamma.is_some()))
}

fn figures(
    prefix: &str,
    problem: &ScenarioProblem,
    fits: &Fits,
    sampled: Option<Sampled<'_>>,
    rows: &[BoundRow],
    distances: Option<&[f64]>,
) -> Result<(), String> {
    let name = &problem.scenario.name;
    // `--plot run.png`: PNG files run_values.png, ...; else SVG.
    let (prefix, ext) = match prefix.rsplit_once('.') {
        Some((p, e)) if e.eq_ignore_ascii_case("png") || e.eq_ignore_ascii_case("svg") => (p, e),
        _ => (prefix, "svg"),
    };
    let save = |suffix: &str, draw: &dyn Fn(&str) -> Result<(), String>| {
        let path = format!("{prefix}_{suffix}.{ext}");
        nmpcc::report::figure::save(&path, draw)
            .map_err(|e| format!("cannot plot to `{path}`: {e}"))
    };
    if let Some(Sampled {
        fits: sf, samples, ..
    }) = sampled
    {
        let center = state_values(problem, &problem.spec.setpoint);
        let points: Vec<(f64, f64)> = samples
            .iter()
            .filter(|x| x.status.is_success())
            .map(|x| (distance(&x.x, &center), x.value))
            .collect();
        save("values", &|p| {
            out::plot_values(
                &points,
                fits,
                &format!("{name}: V_N and its bounds (Fig. 3.3)"),
                p,
            )
        })?;
        if fits.slope.is_some() {
            save("slopes", &|p| {
                out::plot_slopes(
                    &sf.slopes,
                    fits,
                    &format!("{name}: local slopes of V_N (Fig. 3.4)"),
                    p,
                )
            })?;
        }
    }
    for sigma in [iss::Sigma::Approximate, iss::Sigma::Guaranteed] {
        let of: Vec<BoundRow> = rows.iter().filter(|r| r.sigma == sigma).cloned().collect();
        if of.iter().any(|r| r.gamma.is_some()) {
            let label = format!("{sigma:?}").to_lowercase();
            save(&format!("bounds_{label}"), &|p| {
                out::plot_bounds(
                    &of,
                    distances,
                    &format!("{name}: beta and gamma, {label} sigma"),
                    p,
                )
            })?;
        }
    }
    Ok(())
}
