//! Comparison tables (thesis Tables 5.2–5.4): cases (scenarios of one model)
//! run as they are, and with an uncertainty again under its noise, every
//! case seeing the same noise realization; the closed-loop sum per case
//! and column, with an average row for each group of cases.
//!
//! The same realization: the uncertain runs all take the uncertainty
//! scenario's seed, and the plant's noise is the only consumer of the
//! loop's random stream (one draw per noisy quantity per step, whatever the
//! controller does), so case A's step k sees case B's noise at step k.

use crate::control::closed_loop::{LoopRun, LoopSettings, StepRecord, Summary};
use crate::model::{Scenario, Terminal};
use crate::pipeline::{CompiledModel, Prepare, ScenarioProblem};
use crate::transcribe::scenario::ocp_spec;
use crate::Error;
use serde::Serialize;

/// `a; b, c, d; e`: groups separated by `;`, cases within by `,`.
pub fn parse_cases(text: &str) -> Result<Vec<Vec<String>>, String> {
    let groups: Vec<Vec<String>> = text
        .split(';')
        .map(|g| {
            g.split(',')
                .map(|c| c.trim().to_string())
                .filter(|c| !c.is_empty())
                .collect::<Vec<_>>()
        })
        .filter(|g| !g.is_empty())
        .collect();
    if groups.is_empty() {
        return Err(format!(
            "no cases in `{text}`: give scenario names, `,` between cases and `;` between groups (a group of several gets an average row), e.g. `tracking; reg_100, reg_075; economic`"
        ));
    }
    Ok(groups)
}

/// `case` under the uncertainty of `u`: its state noise, disturbance noise
/// and seed; a hard endpoint softened (5.6f), as the thesis softens every
/// inequality "in each formulation with uncertainty" (5.5.1), so that noise
/// cannot make an NLP infeasible.
pub fn with_uncertainty(case: &Scenario, u: &Scenario) -> Scenario {
    let mut s = case.clone();
    s.name = format!("{}+{}", case.name, u.name);
    s.noise = u.noise;
    s.disturbance_noise = u.disturbance_noise.clone();
    s.seed = u.seed;
    if s.terminal == Some(Terminal::Endpoint) {
        s.terminal = Some(Terminal::SoftEndpoint);
    }
    s
}

/// One closed loop of the table: a case in a column.
pub struct Job {
    /// The case's scenario name (as in the table) and the scenario run.
    pub case: String,
    pub scenario: Scenario,
    pub uncertain: bool,
    pub settings: LoopSettings,
}

/// The runs of a table, in the order of the jobs. `threads` loops at a time
/// (one core each); `on_step(job, record)` is called as they go. The
/// controller's code is compiled once for all.
pub fn run_jobs(
    compiled: &CompiledModel,
    jobs: &[Job],
    how: &Prepare,
    threads: usize,
    on_step: &(dyn Fn(usize, &StepRecord) + Sync),
) -> Result<Vec<Result<LoopRun, Error>>, Error> {
    let controller = compiled
        .code
        .controller(how.keep_algebraics)
        .map_err(|e| Error::new(e.to_string()))?;
    let problem = |job: &Job| -> Result<ScenarioProblem, Error> {
        let spec = ocp_spec(&compiled.code, &job.scenario)?;
        ScenarioProblem::with_controller(
            &compiled.code,
            controller.clone(),
            job.scenario.clone(),
            spec,
            how,
        )?
        .with_plant_of(compiled)
    };
    let problems: Vec<Result<ScenarioProblem, Error>> = jobs.iter().map(problem).collect();
    let next = std::sync::atomic::AtomicUsize::new(0);
    let mut out: Vec<Option<Result<LoopRun, Error>>> = (0..jobs.len()).map(|_| None).collect();
    let results = std::sync::Mutex::new(&mut out);
    std::thread::scope(|scope| {
        for _ in 0..threads.clamp(1, jobs.len().max(1)) {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some(problem) = problems.get(i) else {
                    break;
                };
                let run = match problem {
                    Ok(p) => p.closed_loop(&jobs[i].settings, &mut |r| on_step(i, r)),
                    Err(e) => Err(e.clone()),
                };
                if let Ok(mut slots) = results.lock() {
                    slots[i] = Some(run);
                }
            });
        }
    });
    Ok(out
        .into_iter()
        .map(|r| r.unwrap_or_else(|| Err(Error::new("the run's thread stopped"))))
        .collect())
}

/// A case's row: its summaries, nominal and with uncertainty.
#[derive(Debug, Clone, Serialize)]
pub struct CaseRow {
    pub scenario: String,
    pub description: Option<String>,
    pub nominal: Option<Summary>,
    pub uncertain: Option<Summary>,
    /// Why a run did not finish, per column.
    pub errors: Vec<String>,
}

/// The table: groups of case rows and the quantity compared.
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    /// `economic_cost_sum` where the model has an `economic` cost, else
    /// `tracking_cost_sum`.
    pub metric: &'static str,
    pub uncertainty: Option<String>,
    pub groups: Vec<Vec<CaseRow>>,
}

impl Comparison {
    /// The compared value of one run.
    pub fn value(&self, s: &Summary) -> Option<f64> {
        match self.metric {
            "economic_cost_sum" => s.economic_cost_sum,
            _ => Some(s.tracking_cost_sum),
        }
    }
}

/// The table of `groups` (scenario names) from the runs of `jobs`.
pub fn table(
    model: &crate::model::Model,
    groups: &[Vec<String>],
    jobs: &[Job],
    runs: &[Result<LoopRun, Error>],
    uncertainty: Option<&str>,
) -> Comparison {
    let metric = if model.cost_by_name("economic").is_some() {
        "economic_cost_sum"
    } else {
        "tracking_cost_sum"
    };
    let row = |name: &String| {
        let mut row = CaseRow {
            scenario: name.clone(),
            description: model
                .scenario_by_name(name)
                .and_then(|s| s.description.clone()),
            nominal: None,
            uncertain: None,
            errors: Vec::new(),
        };
        for (job, run) in jobs.iter().zip(runs).filter(|(j, _)| &j.case == name) {
            match run {
                Ok(r) if job.uncertain => row.uncertain = Some(r.summary()),
                Ok(r) => row.nominal = Some(r.summary()),
                Err(e) => row
                    .errors
                    .push(format!("{}: {}", job.scenario.name, e.message)),
            }
        }
        row
    };
    Comparison {
        metric,
        uncertainty: uncertainty.map(str::to_string),
        groups: groups.iter().map(|g| g.iter().map(row).collect()).collect(),
    }
}

/// The runs of one case (nominal, uncertain), for figures.
pub fn runs_of<'r>(
    jobs: &'r [Job],
    runs: &'r [Result<LoopRun, Error>],
    uncertain: bool,
) -> Vec<(&'r str, &'r LoopRun)> {
    jobs.iter()
        .zip(runs)
        .filter(|(j, _)| j.uncertain == uncertain)
        .filter_map(|(j, r)| r.as_ref().ok().map(|r| (j.case.as_str(), r)))
        .collect()
}
