//! A scenario to the numbers the transcription needs: horizon, step, objective
//! kernels, the setpoint (solving the steady-state problem where the scenario
//! asks for `steady(...)`), the initial state and the disturbance values.

use super::steady::SteadyNlp;
use super::{OcpSpec, StabilizingSpec, TerminalCondition};
use crate::expr::kernel::{KernelId, KernelSet};
use crate::jit::ModelCode;
use crate::model::{CostId, CostSampling, Model, Scenario, SetpointSpec, Terminal, VarId, VarKind};
use crate::solve;
use crate::Error;

/// Default penalty of soft constraints when a scenario gives none.
pub(crate) const DEFAULT_PENALTY: f64 = 1e4;

/// The kernel of a model's cost.
pub fn cost_kernel(model: &Model, set: &KernelSet, cost: CostId) -> Option<KernelId> {
    let name = format!("cost {}", model.costs[cost.index()].name);
    set.kernels
        .iter()
        .position(|k| k.name == name)
        .map(|i| KernelId(i as u32))
}

/// Whether kernel `k` is a `terminal cost` (weighed at the horizon's end, not
/// along it).
pub(crate) fn is_terminal_cost(model: &Model, set: &KernelSet, k: KernelId) -> bool {
    let name = &set.get(k).name;
    model
        .costs
        .iter()
        .any(|c| c.terminal && name.strip_prefix("cost ") == Some(c.name.as_str()))
}

/// The objective's stage costs: its terms without the terminal costs. What
/// the closed loop's `tracking_cost` sums and what the LQR weights of a
/// terminal region come from (a terminal cost is not part of L(x, u)).
pub(crate) fn stage_costs(
    model: &Model,
    set: &KernelSet,
    objective: &[(f64, KernelId)],
) -> Vec<(f64, KernelId)> {
    objective
        .iter()
        .copied()
        .filter(|&(_, k)| !is_terminal_cost(model, set, k))
        .collect()
}

/// Every variable at its initial value (0 without one), disturbances as the
/// scenario sets them at step 0.
pub(crate) fn base_values(model: &Model, scenario: &Scenario) -> Vec<f64> {
    let mut v: Vec<f64> = model.vars.iter().map(|v| v.init.unwrap_or(0.0)).collect();
    if let Some(d) = scenario.disturbance_steps.iter().find(|d| d.at == 0) {
        for &(var, x) in &d.value {
            v[var.index()] = x;
        }
    }
    for (var, series) in &scenario.profiles {
        v[var.index()] = series.at(0.0);
    }
    v
}

/// Given setpoints (`{x = ..., u = ...}`, the model's and the scenarios')
/// that are not steady states of the model: the closed loop cannot settle at
/// them and settles elsewhere. Each is checked by solving the steady-state
/// equations with its values fixed; where that has no solution, the warning
/// says how far the closest point is from satisfying them.
pub(crate) fn setpoint_warnings(code: &ModelCode) -> Vec<(crate::source::Span, String)> {
    let ModelCode { model, .. } = code;
    let mut given: Vec<(crate::source::Span, &[(VarId, f64)])> = Vec::new();
    if let (Some(SetpointSpec::Values(v)), Some(span)) = (&model.setpoint, model.setpoint_span) {
        given.push((span, v));
    }
    for sc in &model.scenarios {
        for sp in &sc.setpoints {
            if let SetpointSpec::Values(v) = &sp.value {
                given.push((sp.span, v));
            }
        }
    }
    given.sort_by_key(|(span, _)| (span.file.0, span.lo));
    given.dedup_by_key(|(span, _)| (span.file.0, span.lo));
    let base: Vec<f64> = model.vars.iter().map(|v| v.init.unwrap_or(0.0)).collect();
    let opts = solve::Options {
        max_iter: 200,
        ..Default::default()
    };
    let mut out = Vec::new();
    for (span, values) in given {
        let Some(mut nlp) = SteadyNlp::new(code, None, values, &base) else {
            continue;
        };
        let sol = solve::solve(&mut nlp, &opts, None);
        if !sol.status.is_success() {
            out.push((
                span,
                format!(
                    "this setpoint is not a steady state of the model: with its values fixed the steady-state equations are violated by {:.3e} at best ({}); the closed loop settles elsewhere. Give `steady({{u = ...}})` or `steady(COST)` to compute one",
                    sol.constraint_violation,
                    sol.status.name()
                ),
            ));
        }
    }
    out
}

/// The values of every variable at a point spec.
pub(crate) fn point_values(
    code: &ModelCode,
    spec: &SetpointSpec,
    base: &[f64],
) -> Result<Vec<f64>, Error> {
    let ModelCode { model, set, .. } = code;
    match spec {
        SetpointSpec::Values(vals) => {
            let mut out = base.to_vec();
            for &(v, x) in vals {
                out[v.index()] = x;
            }
            Ok(out)
        }
        SetpointSpec::Steady { cost, fixed } => {
            let k = match cost {
                Some(c) => Some(cost_kernel(model, set, *c).ok_or("unknown cost")?),
                None => None,
            };
            let mut nlp = SteadyNlp::new(code, k, fixed, base).ok_or("the model has no DAE")?;
            let sol = solve::solve(&mut nlp, &solve::Options::default(), None);
            if !sol.status.is_success() {
                return Err(Error::new(format!(
                    "the steady-state problem failed: {:?} ({})",
                    sol.status, sol.message
                )));
            }
            Ok(nlp.values(&sol.x))
        }
    }
}

/// The first NLP of a scenario, from its initial state; errors point at the
/// scenario (or its initial state).
pub fn ocp_spec(code: &ModelCode, sc: &Scenario) -> Result<OcpSpec, Error> {
    spec_of(code, sc).map_err(|e| e.at(sc.span))
}

fn spec_of(code: &ModelCode, sc: &Scenario) -> Result<OcpSpec, Error> {
    let ModelCode { model, set, .. } = code;
    let horizon = sc
        .horizon
        .ok_or_else(|| format!("scenario `{}` gives no `horizon`", sc.name))?;
    let step = sc
        .step
        .ok_or_else(|| format!("scenario `{}` gives no `step`", sc.name))?;
    let terminal = match &sc.terminal {
        None | Some(Terminal::None) => TerminalCondition::Free,
        Some(Terminal::Endpoint) => TerminalCondition::Endpoint { soft: false },
        Some(Terminal::SoftEndpoint) => TerminalCondition::Endpoint { soft: true },
        Some(Terminal::Qih(settings)) => TerminalCondition::Qih {
            settings: *settings,
            region: None,
            cost: match settings.cost {
                Some(c) => Some(cost_kernel(model, set, c).ok_or("unknown cost")?),
                None => None,
            },
        },
    };
    let stabilizing = match &sc.stabilizing {
        None => None,
        Some(st) => Some(StabilizingSpec {
            kernel: cost_kernel(model, set, st.cost).ok_or("unknown cost")?,
            delta: st.delta,
            // Only QIH conditions have a terminal cost to put in the row.
            terminal_cost: st.terminal_cost && matches!(terminal, TerminalCondition::Qih { .. }),
            on_change: st.on_change,
            slack: st.slack,
        }),
    };
    // The horizon of the first NLP: N_0 = N_max (Algorithm 48, step 2).
    let mut horizon = horizon;
    if let Some(a) = sc.adaptive {
        if !matches!(terminal, TerminalCondition::Qih { .. }) {
            return Err(format!(
                "scenario `{}` asks for adaptive horizons, which cut the horizon where the prediction enters the terminal region: give it `terminal = qih(...)`",
                sc.name
            )
            .into());
        }
        if stabilizing.is_some() {
            return Err(format!(
                "scenario `{}` combines adaptive horizons with a stabilizing constraint, whose bound V_(k-1) is a sum over a fixed horizon: use one or the other",
                sc.name
            )
            .into());
        }
        horizon = a.n_max;
    }
    if sc.objective.is_empty() {
        return Err(format!("scenario `{}` gives no `objective`", sc.name).into());
    }
    let objective = sc
        .objective
        .iter()
        .map(|&(w, c)| {
            cost_kernel(model, set, c)
                .map(|k| (w, k))
                .ok_or("unknown cost".to_string())
        })
        .collect::<Result<Vec<_>, _>>()?;
    let base = base_values(model, sc);
    let setpoint_spec = sc
        .setpoints
        .iter()
        .find(|s| s.at == 0)
        .map(|s| &s.value)
        .or(model.setpoint.as_ref());
    let setpoint = match setpoint_spec {
        Some(s) => point_values(code, s, &base).map_err(|e| e.context("setpoint"))?,
        None => base.clone(),
    };
    let mut initial = match &sc.initial {
        Some(s) => point_values(code, s, &base).map_err(|e| format!("initial state: {e}"))?,
        None => base.clone(),
    };
    if let Some(r) = sc.resets.iter().find(|r| r.at == 0) {
        for &(v, x) in &r.value {
            initial[v.index()] = x;
        }
    }
    let states: Vec<VarId> = model.vars_of(VarKind::State).map(|(v, _)| v).collect();
    // Projected onto the control bounds: the plant must never be run with a
    // control it cannot have (an `init` outside the bounds, or none: 0).
    let u0: Vec<f64> = model
        .vars_of(VarKind::Control)
        .map(|(v, var)| initial[v.index()].max(var.lo).min(var.hi))
        .collect();
    Ok(OcpSpec {
        horizon,
        step,
        collocation: sc.collocation.unwrap_or(3),
        objective,
        sampling: sc.stage_cost.unwrap_or(CostSampling::ElementStart),
        controls: sc.controls.unwrap_or_default(),
        soft_at: sc.soft_at.unwrap_or(crate::model::RowsAt::Ends),
        constraints_at: sc.constraints_at.unwrap_or(crate::model::RowsAt::Points),
        terminal,
        penalty: sc.penalty.unwrap_or(DEFAULT_PENALTY),
        setpoint,
        x0: states.iter().map(|v| initial[v.index()]).collect(),
        previous: model
            .vars_of(VarKind::Control)
            .zip(&u0)
            .map(|((v, _), &u)| {
                let given = sc.previous.iter().find(|(w, _)| *w == v);
                given.map_or(u, |&(_, value)| value)
            })
            .collect(),
        u0,
        profiles: sc.profiles.clone(),
        t0: 0.0,
        fixed: base,
        // Constant by default: the periodic CSTR with its 1e8 penalties solves
        // better from it than from the linear guess of thesis 3.5.2.
        guess: sc.guess.unwrap_or_default(),
        stabilizing,
    })
}
