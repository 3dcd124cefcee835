//! Scenario settings: from `key [at K] = value` to a typed [`Scenario`].
//!
//! Invariant: every setting is checked against [`KEYS`]; an unknown key, a value of
//! the wrong shape or out of range is an error at that setting, never ignored.

use crate::lang::ast::{
    self, CallArg, CallValue, ExprKind, Ident, SValue, ScenarioDecl, Setting, VarKind,
};
use crate::lang::diag::{closest, Diagnostic};
use crate::lang::resolve::{Reported, ScenarioCx};
use crate::model::{
    Adaptive, ControlHold, CostSampling, Distribution, Guess, HorizonEntry, HorizonTest, MultiStep,
    MultiStepVariant, Noise, OnDisturbance, OnSetpointChange, PlantModel, Realtime, RealtimeMode,
    RowSlack, RowsAt, Scenario, Scheduled, Series, SetpointSpec, SigmaRule, SolveClock,
    SolverSetting, Stabilizing, Terminal, VarId,
};
use std::collections::HashMap;

type R<T> = Result<T, Reported>;

/// Every scenario key, with the shape of its value, for messages and docs.
pub(crate) const KEYS: &[(&str, &str)] = &[
    ("horizon", "number of sampling steps in the prediction horizon, e.g. `horizon = 25`"),
    ("step", "sampling time (length of a finite element), e.g. `step = 1`"),
    ("collocation", "Radau collocation points per element, 1 to 5, e.g. `collocation = 3`"),
    ("steps", "closed-loop steps to simulate, e.g. `steps = 150`"),
    ("seed", "seed of the random generator, e.g. `seed = 1`"),
    ("objective", "a weighted sum of costs, e.g. `objective = economic + 0.5*tracking`"),
    ("terminal", "`none`, `endpoint`, `soft_endpoint` or `qih(rho_x = 50, rho_u = 35, samples = 10000, sample_radius = 0.1, radius = 1)`"),
    ("penalty", "penalty rho on soft-constraint slacks, e.g. `penalty = 1e4`"),
    ("stabilizing", "eNMPC stabilizing constraint, e.g. `stabilizing = sc(tracking, delta = 0.99, terminal_cost = include, on_change = drop)`"),
    ("setpoint", "`steady(COST)` (optimum of COST at steady state), `steady(COST, {d = value})` (with values fixed), `steady({u = value})` (the equilibrium at fixed values) or `{x = value, ...}`; may be scheduled: `setpoint at 50 = ...`"),
    ("initial", "initial plant state: `{x = value, ...}` or `steady(COST, {d = value})`"),
    ("reset", "scheduled state reset: `reset at 50 = {x1 = 40, x2 = 0}`"),
    ("previous", "controls in force before the first step, what `delta()` of the first move is measured from (default: the initial point's): `{F = 0, Q_dot = 0}`"),
    ("noise", "additive state noise: `normal(mean, sd)` or `uniform(lo, hi)`, optionally `relative = 1`"),
    ("disturbance", "scheduled disturbance values: `disturbance at 20 = {F = 1.5}`"),
    ("disturbance_noise", "random additive disturbance at every step: `{F = normal(0, 0.1)}`"),
    ("adaptive", "adaptive horizon (Algorithm 48): `horizon(n_max = 25, n_safety = 5, test = endpoint|any, entry = first|last)`"),
    ("realtime", "when moves reach the plant: `ideal` (no computational delay; the default), `delayed`, `asnmpc`, `amsnmpc(variant = serial|parallel, max_background = 2)` or `fast(threshold = 0.05, max_delay = 0.05, max_background = 2, variant = serial|parallel)`"),
    ("clock", "what a solve's time is taken to be: `wall` (measured; the default), `fixed(seconds = 2)` or `iterations(per_iter = 0.1, per_element = 0.01)` (deterministic)"),
    ("period", "wall seconds of one sampling step for `realtime` (default: the step length read as seconds), e.g. `period = 60`"),
    ("stage_cost", "`quadrature` or `element_start` (as the thesis's AMPL models)"),
    ("soft_at", "where soft bounds of states and algebraics hold: `ends` (each element's end, the sampling instants; the default) or `points` (every collocation point)"),
    ("constraints_at", "where path constraints hold: `points` (every collocation point; the default) or `ends` (each element's end: one row per element, e.g. for a rate limit on a held control)"),
    ("controls", "`element` (one value per element, held; the default) or `points` (one value per collocation point)"),
    ("guess", "cold initial guess: `constant` (states at the initial state; the default) or `linear` (states linear in time to the setpoint, thesis 3.5.2)"),
    ("starts", "the starting points of each step's NLP, the best successful solution kept: `[shifted, economic, linear]` (default `[shifted, economic]` with a stabilizing constraint, else `[shifted]`)"),
    ("on_disturbance", "the setpoint after a scheduled disturbance step: `keep` (the default; a `steady()` setpoint of the old conditions stays) or `recompute` (computed again at the new disturbance values, terminal conditions following)"),
    ("profile", "disturbances in time: `{price = [[0, 1], [30, 2], [60, 1]], F = \"feed.csv\"}` (time, value) points, linear between them and constant outside; a CSV file of two columns, time and value, beside the model"),
    ("plant_model", "another model file as the plant: `plant_model = \"plant.nmpc\"` (beside this one; it must have the same variables in the same order; `plant_params` apply to it)"),
    ("plant_params", "the plant's parameter values where they differ from the controller's model (plant–model mismatch): `{alpha = 1.05}`; the plant is the model compiled again with them"),
    ("plant", "the closed loop's plant: `integrator` (Radau with error control to 1e-10; the default) or `collocation` (one element of the controller's collocation per step, as the thesis's AMPL)"),
    ("solver", "solver options by IPOPT's names for this scenario's NLPs: `{tol = 1e-10, acceptable_tol = 1e-6, max_iter = 200}` (`--option` on the command line overrides them)"),
];

const SCHEDULED: &[&str] = &["setpoint", "reset", "disturbance"];

/// Check the settings of a scenario (its own and those inherited with `extends`).
pub(crate) fn scenario<'a>(
    cx: &mut ScenarioCx<'_, 'a>,
    sc: &'a ScenarioDecl,
    settings: &[&'a Setting],
) -> R<Scenario> {
    let mut out = Scenario {
        name: sc.name.name.clone(),
        description: sc.description.clone(),
        span: sc.span,
        horizon: None,
        step: None,
        collocation: None,
        steps: None,
        seed: None,
        objective: Vec::new(),
        terminal: None,
        penalty: None,
        stabilizing: None,
        setpoints: Vec::new(),
        initial: None,
        initial_span: None,
        resets: Vec::new(),
        previous: Vec::new(),
        plant_params: Vec::new(),
        plant_model: None,
        profiles: Vec::new(),
        noise: None,
        disturbance_noise: Vec::new(),
        disturbance_steps: Vec::new(),
        adaptive: None,
        realtime: None,
        stage_cost: None,
        controls: None,
        guess: None,
        plant: None,
        on_disturbance: None,
        soft_at: None,
        constraints_at: None,
        starts: None,
        solver: Vec::new(),
    };
    let mut seen: HashMap<&str, &'a Setting> = HashMap::new();
    let mut failed = false;
    for &s in settings {
        let key = s.key.name.as_str();
        if !KEYS.iter().any(|(k, _)| *k == key) {
            let mut d = Diagnostic::error(s.key.span, format!("unknown scenario setting `{key}`"))
                .with_label("unknown key");
            d = match closest(key, KEYS.iter().map(|(k, _)| *k)) {
                Some(c) => d.with_hint(format!("did you mean `{c}`?")),
                None => d.with_hint(format!(
                    "the settings are: {}",
                    KEYS.iter().map(|(k, _)| *k).collect::<Vec<_>>().join(", ")
                )),
            };
            cx.error(d);
            failed = true;
            continue;
        }
        let scheduled = SCHEDULED.contains(&key);
        if s.at.is_some() && !scheduled {
            cx.error(
                Diagnostic::error(s.key.span, format!("`{key}` cannot be scheduled with `at`"))
                    .with_hint(format!("only {} take `at STEP`", SCHEDULED.join(", "))),
            );
            failed = true;
            continue;
        }
        if !scheduled {
            if let Some(prev) = seen.get(key) {
                cx.error(
                    Diagnostic::error(s.key.span, format!("`{key}` is set twice"))
                        .with_note(prev.key.span, "first set here")
                        .with_hint("keep one"),
                );
                failed = true;
                continue;
            }
            seen.insert(key, s);
        }
        if setting(cx, s, &mut out).is_err() {
            failed = true;
        }
    }
    if failed {
        return Err(Reported);
    }
    Ok(out)
}

fn setting<'a>(cx: &mut ScenarioCx<'_, 'a>, s: &'a Setting, out: &mut Scenario) -> R<()> {
    let key = s.key.name.as_str();
    match key {
        "horizon" => out.horizon = Some(integer(cx, s, 1, 100_000)?),
        "steps" => out.steps = Some(integer(cx, s, 1, 10_000_000)?),
        "collocation" => out.collocation = Some(integer(cx, s, 1, 5)?),
        "seed" => out.seed = Some(integer(cx, s, 0, usize::MAX)? as u64),
        "step" => out.step = Some(positive(cx, s)?),
        "penalty" => out.penalty = Some(positive(cx, s)?),
        "objective" => {
            let e = expr(cx, s)?;
            out.objective = objective(cx, e)?;
        }
        "terminal" => {
            let e = expr(cx, s)?;
            out.terminal = Some(terminal(cx, e)?);
        }
        "stabilizing" => {
            let e = expr(cx, s)?;
            out.stabilizing = Some(stabilizing(cx, e)?);
        }
        "setpoint" => {
            let at = match &s.at {
                Some(e) => step_index(cx, e)?,
                None => 0,
            };
            let value = point_spec(cx, &s.value, key)?;
            if out.setpoints.iter().any(|p| p.at == at) {
                return Err(twice_at(cx, s, at));
            }
            out.setpoints.push(Scheduled {
                at,
                value,
                span: s.span,
            });
            out.setpoints.sort_by_key(|p| p.at);
        }
        "initial" => {
            out.initial = Some(point_spec(cx, &s.value, key)?);
            out.initial_span = Some(s.span);
        }
        "profile" => out.profiles = profiles(cx, &s.value, key)?,
        "plant_model" => {
            let SValue::Text(path, span) = &s.value else {
                return Err(shape(cx, s.value.span(), key, "a file name in quotes"));
            };
            out.plant_model = Some(cx.beside_model(path, *span));
        }
        "plant_params" => {
            out.plant_params = param_values(cx, &s.value, key)?;
        }
        "previous" => {
            out.previous = values_map(cx, &s.value, Some(VarKind::Control), "previous")?;
        }
        "reset" => {
            let Some(at) = &s.at else {
                return Err(cx.error(
                    Diagnostic::error(
                        s.key.span,
                        "a reset needs a step: `reset at STEP = {x = value}`",
                    )
                    .with_label("missing `at`"),
                ));
            };
            let at = step_index(cx, at)?;
            let values = values_map(cx, &s.value, Some(VarKind::State), "reset")?;
            if out.resets.iter().any(|p| p.at == at) {
                return Err(twice_at(cx, s, at));
            }
            out.resets.push(Scheduled {
                at,
                value: values,
                span: s.span,
            });
            out.resets.sort_by_key(|p| p.at);
        }
        "noise" => {
            let e = expr(cx, s)?;
            out.noise = Some(noise(cx, e)?);
        }
        "disturbance" => {
            let Some(at) = &s.at else {
                return Err(cx.error(
                    Diagnostic::error(s.key.span, "scheduled disturbance values need a step: `disturbance at STEP = {d = value}`")
                        .with_label("missing `at`")
                        .with_hint("random disturbances are `disturbance_noise = {d = normal(mean, sd)}`"),
                ));
            };
            let at = step_index(cx, at)?;
            let values = values_map(cx, &s.value, Some(VarKind::Disturbance), "disturbance")?;
            if out.disturbance_steps.iter().any(|p| p.at == at) {
                return Err(twice_at(cx, s, at));
            }
            out.disturbance_steps.push(Scheduled {
                at,
                value: values,
                span: s.span,
            });
            out.disturbance_steps.sort_by_key(|p| p.at);
        }
        "disturbance_noise" => {
            let SValue::Map(entries, span) = &s.value else {
                return Err(shape(
                    cx,
                    s.value.span(),
                    key,
                    "a map `{F = normal(0, 0.1)}`",
                ));
            };
            if entries.is_empty() {
                return Err(shape(cx, *span, key, "a non-empty map"));
            }
            for (k, v) in entries {
                let var = disturbance_var(cx, k)?;
                let SValue::Expr(e) = v else {
                    return Err(shape(
                        cx,
                        v.span(),
                        key,
                        "a distribution `normal(mean, sd)` or `uniform(lo, hi)`",
                    ));
                };
                let (dist, _) = distribution(cx, e)?;
                out.disturbance_noise.push((var, dist));
            }
        }
        "adaptive" => {
            let e = expr(cx, s)?;
            out.adaptive = Some(adaptive(cx, e)?);
        }
        "realtime" => {
            let e = expr(cx, s)?;
            realtime_of(out).mode = realtime_mode(cx, e)?;
        }
        "clock" => {
            let e = expr(cx, s)?;
            realtime_of(out).clock = solve_clock(cx, e)?;
        }
        "period" => realtime_of(out).period = Some(positive(cx, s)?),
        "stage_cost" => {
            out.stage_cost = Some(word(
                cx,
                s,
                &[
                    ("quadrature", CostSampling::Quadrature),
                    ("element_start", CostSampling::ElementStart),
                ],
            )?)
        }
        "guess" => {
            out.guess = Some(word(
                cx,
                s,
                &[("constant", Guess::Constant), ("linear", Guess::Linear)],
            )?)
        }
        "solver" => out.solver = solver_settings(cx, s)?,
        "starts" => out.starts = Some(starts(cx, s)?),
        "on_disturbance" => {
            out.on_disturbance = Some(word(
                cx,
                s,
                &[
                    ("keep", OnDisturbance::Keep),
                    ("recompute", OnDisturbance::Recompute),
                ],
            )?)
        }
        "plant" => {
            out.plant = Some(word(
                cx,
                s,
                &[
                    ("integrator", PlantModel::Integrator),
                    ("collocation", PlantModel::Collocation),
                ],
            )?)
        }
        "soft_at" | "constraints_at" => {
            let at = Some(word(
                cx,
                s,
                &[("ends", RowsAt::Ends), ("points", RowsAt::Points)],
            )?);
            if key == "soft_at" {
                out.soft_at = at;
            } else {
                out.constraints_at = at;
            }
        }
        "controls" => {
            out.controls = Some(word(
                cx,
                s,
                &[
                    ("element", ControlHold::Element),
                    ("points", ControlHold::Points),
                ],
            )?)
        }
        _ => unreachable!("KEYS lists {key}"),
    }
    Ok(())
}

/// `solver = {name = value, ...}`: names and values as written (a word or a
/// number); the solver checks them, since only it knows its options.
fn solver_settings<'a>(cx: &mut ScenarioCx<'_, 'a>, s: &'a Setting) -> R<Vec<SolverSetting>> {
    let want = "a map of solver options `{tol = 1e-10, max_iter = 200}`";
    let SValue::Map(entries, _) = &s.value else {
        return Err(shape(cx, s.value.span(), "solver", want));
    };
    let mut out = Vec::new();
    for (k, v) in entries {
        let Some(name) = bare(k) else {
            return Err(shape(cx, k.span, "solver", "option names such as `tol`"));
        };
        let value = match v {
            SValue::Text(text, _) => text.clone(),
            SValue::Expr(e) => match bare(e) {
                Some(word) => word.to_string(),
                None => format!("{:?}", cx.number(e)?),
            },
            _ => {
                return Err(shape(
                    cx,
                    v.span(),
                    "solver",
                    "a number, a word or a quoted text as each option's value",
                ))
            }
        };
        out.push(SolverSetting {
            name: name.to_string(),
            value,
            span: k.span.to(v.span()),
        });
    }
    Ok(out)
}

fn twice_at(cx: &mut ScenarioCx<'_, '_>, s: &Setting, at: usize) -> Reported {
    cx.error(
        Diagnostic::error(
            s.span,
            format!("`{}` is given twice for step {at}", s.key.name),
        )
        .with_label("second value for this step")
        .with_hint("keep one"),
    )
}

fn shape(
    cx: &mut ScenarioCx<'_, '_>,
    span: crate::lang::source::Span,
    key: &str,
    want: &str,
) -> Reported {
    let doc = KEYS.iter().find(|(k, _)| *k == key).map_or("", |(_, d)| *d);
    cx.error(
        Diagnostic::error(span, format!("`{key}` expects {want}"))
            .with_label("unexpected value")
            .with_hint(format!("{key}: {doc}")),
    )
}

fn expr<'a>(cx: &mut ScenarioCx<'_, 'a>, s: &'a Setting) -> R<&'a ast::Expr> {
    match &s.value {
        SValue::Expr(e) => Ok(e),
        other => Err(shape(
            cx,
            other.span(),
            &s.key.name,
            "a single value, not a map, list or quoted text",
        )),
    }
}

/// A setting whose value is one of a few bare words, each naming a choice.
fn word<'a, T: Copy>(cx: &mut ScenarioCx<'_, 'a>, s: &'a Setting, choices: &[(&str, T)]) -> R<T> {
    let e = expr(cx, s)?;
    if let Some(&(_, value)) = bare(e).and_then(|w| choices.iter().find(|(c, _)| *c == w)) {
        return Ok(value);
    }
    let want: Vec<String> = choices.iter().map(|(c, _)| format!("`{c}`")).collect();
    Err(shape(cx, e.span, &s.key.name, &want.join(" or ")))
}

/// A named argument of a call whose value is one of a few bare words (as
/// [`word`] for a setting), `default` where it is not given; `at` is the
/// setting and the argument's name.
fn arg_word<'a, T: Copy>(
    cx: &mut ScenarioCx<'_, 'a>,
    args: &HashMap<&'a str, &'a ast::Expr>,
    at: (&str, &str),
    default: T,
    choices: &[(&str, T)],
    want: &str,
) -> R<T> {
    let Some(e) = args.get(at.1) else {
        return Ok(default);
    };
    match bare(e).and_then(|w| choices.iter().find(|(c, _)| *c == w)) {
        Some(&(_, value)) => Ok(value),
        None => Err(shape(cx, e.span, at.0, want)),
    }
}

fn bare(e: &ast::Expr) -> Option<&str> {
    bare_ident(e).map(|n| n.name.as_str())
}

/// A name without indices or instance (`tracking`), as written.
fn bare_ident(e: &ast::Expr) -> Option<&ast::Ident> {
    match &e.kind {
        ExprKind::Ref(r) => r.bare_name(),
        _ => None,
    }
}

fn integer<'a>(cx: &mut ScenarioCx<'_, 'a>, s: &'a Setting, lo: usize, hi: usize) -> R<usize> {
    let e = expr(cx, s)?;
    let v = cx.number(e)?;
    if v.fract() != 0.0 || v < lo as f64 || v > hi as f64 {
        let range = if hi == usize::MAX {
            format!("a whole number >= {lo}")
        } else {
            format!("a whole number from {lo} to {hi}")
        };
        return Err(shape(cx, e.span, &s.key.name, &range));
    }
    Ok(v as usize)
}

fn positive<'a>(cx: &mut ScenarioCx<'_, 'a>, s: &'a Setting) -> R<f64> {
    let e = expr(cx, s)?;
    let v = cx.number(e)?;
    if !(v > 0.0 && v.is_finite()) {
        return Err(shape(cx, e.span, &s.key.name, "a positive finite number"));
    }
    Ok(v)
}

fn step_index<'a>(cx: &mut ScenarioCx<'_, 'a>, e: &'a ast::Expr) -> R<usize> {
    let v = cx.number(e)?;
    if v.fract() != 0.0 || !(0.0..=1e9).contains(&v) {
        return Err(cx.error(
            Diagnostic::error(
                e.span,
                format!("`at` takes a step number (0, 1, 2, ...), this is {v}"),
            )
            .with_label("not a step"),
        ));
    }
    Ok(v as usize)
}

/// `economic`, `economic + 0.5*tracking`, `2*tracking - economic`.
fn objective<'a>(
    cx: &mut ScenarioCx<'_, 'a>,
    e: &'a ast::Expr,
) -> R<Vec<(f64, crate::model::CostId)>> {
    let mut terms = Vec::new();
    objective_terms(cx, e, 1.0, &mut terms)?;
    Ok(terms)
}

fn objective_terms<'a>(
    cx: &mut ScenarioCx<'_, 'a>,
    e: &'a ast::Expr,
    weight: f64,
    out: &mut Vec<(f64, crate::model::CostId)>,
) -> R<()> {
    use ast::BinOp;
    match &e.kind {
        ExprKind::Ref(r) if r.bare_name().is_some() => {
            let name = r.bare_name().expect("checked");
            let id = cx.cost(name)?;
            out.push((weight, id));
            Ok(())
        }
        ExprKind::Binary(BinOp::Add, a, b) => {
            objective_terms(cx, a, weight, out)?;
            objective_terms(cx, b, weight, out)
        }
        ExprKind::Binary(BinOp::Sub, a, b) => {
            objective_terms(cx, a, weight, out)?;
            objective_terms(cx, b, -weight, out)
        }
        ExprKind::Neg(a) => objective_terms(cx, a, -weight, out),
        ExprKind::Binary(BinOp::Mul, a, b) => {
            let (w, c) =
                if matches!(a.kind, ExprKind::Ref(_)) && !matches!(b.kind, ExprKind::Ref(_)) {
                    (b, a)
                } else {
                    (a, b)
                };
            let w = cx.number(w)?;
            objective_terms(cx, c, weight * w, out)
        }
        _ => Err(shape(
            cx,
            e.span,
            "objective",
            "a weighted sum of cost names",
        )),
    }
}

/// Named arguments of a scenario call, each checked against `allowed`.
fn named_args<'a>(
    cx: &mut ScenarioCx<'_, 'a>,
    fname: &Ident,
    args: &'a [CallArg],
    allowed: &[&str],
) -> R<HashMap<&'a str, &'a ast::Expr>> {
    let mut out = HashMap::new();
    for a in args {
        let Some(n) = &a.name else {
            return Err(cx.error(
                Diagnostic::error(
                    fname.span,
                    format!(
                        "`{}` takes named arguments: {}",
                        fname.name,
                        allowed.join(", ")
                    ),
                )
                .with_label("positional argument"),
            ));
        };
        if !allowed.contains(&n.name.as_str()) {
            let mut d = Diagnostic::error(
                n.span,
                format!("`{}` has no argument `{}`", fname.name, n.name),
            )
            .with_label("unknown argument");
            d = match closest(&n.name, allowed.iter().copied()) {
                Some(c) => d.with_hint(format!("did you mean `{c}`?")),
                None => d.with_hint(format!("its arguments are: {}", allowed.join(", "))),
            };
            return Err(cx.error(d));
        }
        let CallValue::Expr(e) = &a.value else {
            return Err(
                cx.error(Diagnostic::error(n.span, "expected a number").with_label("not a number"))
            );
        };
        if out.insert(n.name.as_str(), e).is_some() {
            return Err(cx.error(Diagnostic::error(
                n.span,
                format!("`{}` is given twice", n.name),
            )));
        }
    }
    Ok(out)
}

fn nonneg<'a>(cx: &mut ScenarioCx<'_, 'a>, e: &'a ast::Expr, what: &str) -> R<f64> {
    let v = cx.number(e)?;
    if !(v >= 0.0 && v.is_finite()) {
        return Err(cx.error(
            Diagnostic::error(
                e.span,
                format!("`{what}` must be a finite number >= 0, this is {v}"),
            )
            .with_label("out of range"),
        ));
    }
    Ok(v)
}

fn terminal<'a>(cx: &mut ScenarioCx<'_, 'a>, e: &'a ast::Expr) -> R<Terminal> {
    match (&e.kind, bare(e)) {
        (_, Some("none")) => Ok(Terminal::None),
        (_, Some("endpoint")) => Ok(Terminal::Endpoint),
        (_, Some("soft_endpoint")) => Ok(Terminal::SoftEndpoint),
        (ExprKind::Call { name, args }, _) if name.name == "qih" => {
            let a = named_args(
                cx,
                name,
                args,
                &[
                    "rho_x",
                    "rho_u",
                    "samples",
                    "sample_radius",
                    "radius",
                    "sigma",
                    "cost",
                ],
            )?;
            let rho_x = match a.get("rho_x") {
                Some(e) => nonneg(cx, e, "rho_x")?,
                None => 0.0,
            };
            let rho_u = match a.get("rho_u") {
                Some(e) => nonneg(cx, e, "rho_u")?,
                None => 0.0,
            };
            let samples = match a.get("samples") {
                Some(e) => {
                    let v = nonneg(cx, e, "samples")?;
                    if v.fract() != 0.0 || v < 1.0 {
                        return Err(cx.error(
                            Diagnostic::error(e.span, "`samples` is a whole number >= 1")
                                .with_label("out of range"),
                        ));
                    }
                    v as usize
                }
                None => 10_000,
            };
            let sample_radius = a
                .get("sample_radius")
                .map(|e| nonneg(cx, e, "sample_radius"))
                .transpose()?;
            let radius = a
                .get("radius")
                .map(|e| nonneg(cx, e, "radius"))
                .transpose()?;
            let cost = match a.get("cost") {
                None => None,
                Some(e) => match bare_ident(e) {
                    Some(name) => Some(cx.cost(name)?),
                    None => {
                        return Err(shape(
                            cx,
                            e.span,
                            "terminal",
                            "`qih(..., cost = NAME)` with a cost's name",
                        ))
                    }
                },
            };
            let sigma = match a.get("sigma") {
                None => SigmaRule::SingularValue,
                Some(e) => match bare(e) {
                    Some("singular_value") => SigmaRule::SingularValue,
                    Some("spectral_radius") => SigmaRule::SpectralRadius,
                    _ => {
                        return Err(cx.error(
                            Diagnostic::error(
                                e.span,
                                "`sigma` is `singular_value` or `spectral_radius`",
                            )
                            .with_label("unexpected value")
                            .with_hint(
                                "the norm of A_K in eq. 4.16: the largest singular value (eq. 4.12, the default) or the spectral radius (as the thesis's Tables 4.7 and 6.4; a heuristic)",
                            ),
                        ))
                    }
                },
            };
            Ok(Terminal::Qih(crate::model::QihSettings {
                rho_x,
                rho_u,
                samples,
                sample_radius,
                radius,
                sigma,
                cost,
            }))
        }
        _ => Err(shape(
            cx,
            e.span,
            "terminal",
            "`none`, `endpoint`, `soft_endpoint` or `qih(...)`",
        )),
    }
}

fn stabilizing<'a>(cx: &mut ScenarioCx<'_, 'a>, e: &'a ast::Expr) -> R<Stabilizing> {
    let ExprKind::Call { name, args } = &e.kind else {
        return Err(shape(
            cx,
            e.span,
            "stabilizing",
            "`sc(COST, delta = value)`",
        ));
    };
    if name.name != "sc" || args.is_empty() || args[0].name.is_some() {
        return Err(shape(
            cx,
            e.span,
            "stabilizing",
            "`sc(COST, delta = value)`",
        ));
    }
    let CallValue::Expr(cost_e) = &args[0].value else {
        return Err(shape(
            cx,
            e.span,
            "stabilizing",
            "`sc(COST, delta = value)`",
        ));
    };
    let Some(cost_name) = bare_ident(cost_e) else {
        return Err(shape(
            cx,
            cost_e.span,
            "stabilizing",
            "a cost name as first argument",
        ));
    };
    let cost = cx.cost(cost_name)?;
    let a = named_args(
        cx,
        name,
        &args[1..],
        &["delta", "terminal_cost", "on_change", "slack"],
    )?;
    let Some(d) = a.get("delta") else {
        return Err(cx.error(
            Diagnostic::error(e.span, "`sc` needs `delta = value` (thesis eq. 5.6g)")
                .with_label("missing delta"),
        ));
    };
    let delta = cx.number(d)?;
    if !(delta > 0.0 && delta.is_finite()) {
        return Err(cx.error(
            Diagnostic::error(d.span, format!("`delta` must be positive, this is {delta}"))
                .with_label("out of range")
                .with_hint(
                    "the thesis uses delta in (0, 1]; values above 1 lose recursive feasibility",
                ),
        ));
    }
    let terminal_cost = arg_word(
        cx,
        &a,
        ("stabilizing", "terminal_cost"),
        true,
        &[("include", true), ("drop", false)],
        "`terminal_cost = include` (psi(z_N) in the row, 5.35f) or `drop` (5.37g as printed)",
    )?;
    let on_change = arg_word(
        cx,
        &a,
        ("stabilizing", "on_change"),
        OnSetpointChange::Drop,
        &[("drop", OnSetpointChange::Drop), ("recompute", OnSetpointChange::Recompute)],
        "`on_change = drop` (the row left out once) or `recompute` (Delta from the shifted plan against the new setpoint)",
    )?;
    let slack = arg_word(
        cx,
        &a,
        ("stabilizing", "slack"),
        RowSlack::Soft,
        &[("penalized", RowSlack::Soft), ("hard", RowSlack::Hard)],
        "`slack = penalized` (the row's slack penalized, 5.6g; the default) or `hard` (no slack, 5.4f)",
    )?;
    Ok(Stabilizing {
        cost,
        delta,
        delta_span: d.span,
        terminal_cost,
        on_change,
        slack,
    })
}

fn adaptive<'a>(cx: &mut ScenarioCx<'_, 'a>, e: &'a ast::Expr) -> R<Adaptive> {
    let ExprKind::Call { name, args } = &e.kind else {
        return Err(shape(
            cx,
            e.span,
            "adaptive",
            "`horizon(n_max = N, n_safety = N)`",
        ));
    };
    if name.name != "horizon" {
        return Err(shape(
            cx,
            e.span,
            "adaptive",
            "`horizon(n_max = N, n_safety = N)`",
        ));
    }
    let a = named_args(cx, name, args, &["n_max", "n_safety", "test", "entry"])?;
    let (Some(nm), Some(ns)) = (a.get("n_max"), a.get("n_safety")) else {
        return Err(cx.error(
            Diagnostic::error(e.span, "`horizon` needs both `n_max` and `n_safety`")
                .with_label("missing argument"),
        ));
    };
    let n_max = nonneg(cx, nm, "n_max")?;
    let n_safety = nonneg(cx, ns, "n_safety")?;
    if n_max.fract() != 0.0
        || n_safety.fract() != 0.0
        || n_max < 1.0
        || n_safety < 1.0
        || n_safety > n_max
    {
        return Err(cx.error(
            Diagnostic::error(
                e.span,
                "`n_max` and `n_safety` are whole numbers with 1 <= n_safety <= n_max",
            )
            .with_label("out of range"),
        ));
    }
    let test = match a.get("test").map(|e| (e, bare(e))) {
        None => HorizonTest::Endpoint,
        Some((_, Some("endpoint"))) => HorizonTest::Endpoint,
        Some((_, Some("any"))) => HorizonTest::Any,
        Some((e, _)) => {
            return Err(shape(
                cx,
                e.span,
                "adaptive",
                "`test = endpoint` (the predicted z_N in X_f, Algorithm 48) or `any` (any predicted state in X_f)",
            ))
        }
    };
    let entry = match a.get("entry").map(|e| (e, bare(e))) {
        None => HorizonEntry::First,
        Some((_, Some("first"))) => HorizonEntry::First,
        Some((_, Some("last"))) => HorizonEntry::Last,
        Some((e, _)) => {
            return Err(shape(
                cx,
                e.span,
                "adaptive",
                "`entry = first` (the first predicted state in X_f) or `last` (from where the prediction stays in X_f)",
            ))
        }
    };
    Ok(Adaptive {
        n_max: n_max as usize,
        n_safety: n_safety as usize,
        test,
        entry,
    })
}

/// `realtime`, `clock` and `period` fill one [`Realtime`], in any order.
fn realtime_of(out: &mut Scenario) -> &mut Realtime {
    out.realtime.get_or_insert(Realtime {
        mode: RealtimeMode::Ideal,
        clock: SolveClock::Wall,
        period: None,
    })
}

const REALTIME_SHAPE: &str = "`ideal`, `delayed`, `asnmpc`, `amsnmpc(variant = serial, max_background = 2)` or `fast(threshold = 0.05, max_delay = 0.05, max_background = 2)`";

fn realtime_mode<'a>(cx: &mut ScenarioCx<'_, 'a>, e: &'a ast::Expr) -> R<RealtimeMode> {
    let default_multi = MultiStep {
        variant: MultiStepVariant::Serial,
        max_background: 2,
    };
    match (bare(e), &e.kind) {
        (Some("ideal"), _) => Ok(RealtimeMode::Ideal),
        (Some("delayed"), _) => Ok(RealtimeMode::Delayed),
        (Some("asnmpc"), _) => Ok(RealtimeMode::Advanced),
        (Some("amsnmpc"), _) => Ok(RealtimeMode::MultiStep(default_multi)),
        (_, ExprKind::Call { name, args }) if name.name == "amsnmpc" => {
            let a = named_args(cx, name, args, &["variant", "max_background"])?;
            Ok(RealtimeMode::MultiStep(multi_step(cx, &a, default_multi)?))
        }
        (_, ExprKind::Call { name, args }) if name.name == "fast" => {
            let a = named_args(
                cx,
                name,
                args,
                &["threshold", "max_delay", "max_background", "variant"],
            )?;
            let threshold = match a.get("threshold") {
                Some(t) => nonneg(cx, t, "threshold")?,
                None => 0.0,
            };
            let max_delay = match a.get("max_delay") {
                Some(d) => nonneg(cx, d, "max_delay")?,
                None => threshold,
            };
            if threshold > max_delay {
                return Err(cx.error(
                    Diagnostic::error(
                        e.span,
                        format!("`threshold` ({threshold}) is above `max_delay` ({max_delay})"),
                    )
                    .with_label("out of range")
                    .with_hint("a solve that may take `threshold` seconds delays its move that long: keep threshold <= max_delay"),
                ));
            }
            Ok(RealtimeMode::Fast {
                threshold,
                max_delay,
                multi: multi_step(cx, &a, default_multi)?,
            })
        }
        _ => Err(shape(cx, e.span, "realtime", REALTIME_SHAPE)),
    }
}

fn multi_step<'a>(
    cx: &mut ScenarioCx<'_, 'a>,
    a: &HashMap<&'a str, &'a ast::Expr>,
    default: MultiStep,
) -> R<MultiStep> {
    let variant = match a.get("variant").map(|e| (e, bare(e))) {
        None => default.variant,
        Some((_, Some("serial"))) => MultiStepVariant::Serial,
        Some((_, Some("parallel"))) => MultiStepVariant::Parallel,
        Some((e, _)) => {
            return Err(shape(
                cx,
                e.span,
                "realtime",
                "`variant = serial` (one background solve at a time) or `parallel` (one started every period)",
            ))
        }
    };
    let max_background = match a.get("max_background") {
        None => default.max_background,
        Some(m) => {
            let v = nonneg(cx, m, "max_background")?;
            if v.fract() != 0.0 || v < 1.0 {
                return Err(cx.error(
                    Diagnostic::error(m.span, "`max_background` is a whole number >= 1")
                        .with_label("out of range"),
                ));
            }
            v as usize
        }
    };
    Ok(MultiStep {
        variant,
        max_background,
    })
}

const CLOCK_SHAPE: &str =
    "`wall`, `fixed(seconds = 2)` or `iterations(per_iter = 0.1, per_element = 0.01)`";

fn solve_clock<'a>(cx: &mut ScenarioCx<'_, 'a>, e: &'a ast::Expr) -> R<SolveClock> {
    if bare(e) == Some("wall") {
        return Ok(SolveClock::Wall);
    }
    let ExprKind::Call { name, args } = &e.kind else {
        return Err(shape(cx, e.span, "clock", CLOCK_SHAPE));
    };
    match name.name.as_str() {
        "fixed" => {
            let a = named_args(cx, name, args, &["seconds"])?;
            let Some(seconds) = a.get("seconds") else {
                return Err(cx.error(
                    Diagnostic::error(e.span, "`fixed` needs `seconds`: `fixed(seconds = 2)`")
                        .with_label("missing argument"),
                ));
            };
            Ok(SolveClock::Fixed {
                seconds: nonneg(cx, seconds, "seconds")?,
            })
        }
        "iterations" => {
            let a = named_args(cx, name, args, &["per_iter", "per_element"])?;
            let Some(per_iter) = a.get("per_iter") else {
                return Err(cx.error(
                    Diagnostic::error(
                        e.span,
                        "`iterations` needs `per_iter`: `iterations(per_iter = 0.1)`",
                    )
                    .with_label("missing argument"),
                ));
            };
            let per_iter = nonneg(cx, per_iter, "per_iter")?;
            let per_element = match a.get("per_element") {
                Some(p) => nonneg(cx, p, "per_element")?,
                None => 0.0,
            };
            Ok(SolveClock::Iterations {
                per_iter,
                per_element,
            })
        }
        _ => Err(shape(cx, e.span, "clock", CLOCK_SHAPE)),
    }
}

/// `normal(mean, sd)` or `uniform(lo, hi)`, with an optional `relative = 0|1`.
fn distribution<'a>(cx: &mut ScenarioCx<'_, 'a>, e: &'a ast::Expr) -> R<(Distribution, bool)> {
    let ExprKind::Call { name, args } = &e.kind else {
        return Err(shape(
            cx,
            e.span,
            "noise",
            "`normal(mean, sd)` or `uniform(lo, hi)`",
        ));
    };
    let mut pos = Vec::new();
    let mut relative = false;
    for a in args {
        match (&a.name, &a.value) {
            (None, CallValue::Expr(x)) => pos.push(cx.number(x)?),
            (Some(n), CallValue::Expr(x)) if n.name == "relative" => {
                relative = cx.number(x)? != 0.0
            }
            (Some(n), _) => {
                return Err(cx.error(
                    Diagnostic::error(
                        n.span,
                        format!("`{}` has no argument `{}`", name.name, n.name),
                    )
                    .with_hint("the only named argument is `relative`"),
                ))
            }
            (None, CallValue::Map(_, span)) => {
                return Err(cx.error(
                    Diagnostic::error(*span, "expected a number").with_label("not a number"),
                ))
            }
        }
    }
    let dist = match (name.name.as_str(), pos.as_slice()) {
        ("normal", [mean, sd]) if *sd >= 0.0 && sd.is_finite() && mean.is_finite() => {
            Distribution::Normal {
                mean: *mean,
                sd: *sd,
            }
        }
        ("uniform", [lo, hi]) if lo <= hi && lo.is_finite() && hi.is_finite() => {
            Distribution::Uniform { lo: *lo, hi: *hi }
        }
        ("normal", _) => {
            return Err(shape(
                cx,
                e.span,
                "noise",
                "`normal(mean, sd)` with sd >= 0",
            ))
        }
        ("uniform", _) => {
            return Err(shape(
                cx,
                e.span,
                "noise",
                "`uniform(lo, hi)` with lo <= hi",
            ))
        }
        _ => {
            return Err(shape(
                cx,
                e.span,
                "noise",
                "`normal(mean, sd)` or `uniform(lo, hi)`",
            ))
        }
    };
    Ok((dist, relative))
}

fn noise<'a>(cx: &mut ScenarioCx<'_, 'a>, e: &'a ast::Expr) -> R<Noise> {
    let (dist, relative) = distribution(cx, e)?;
    Ok(Noise { dist, relative })
}

fn disturbance_var<'a>(cx: &mut ScenarioCx<'_, 'a>, k: &'a ast::Expr) -> R<VarId> {
    let var = cx.var(k)?;
    if cx.var_kind(var) != VarKind::Disturbance {
        let name = cx.var_name(var);
        return Err(cx.error(
            Diagnostic::error(k.span, format!("`{name}` is not a disturbance"))
                .with_label("not a disturbance")
                .with_hint("declare it with `disturbance NAME init VALUE`"),
        ));
    }
    Ok(var)
}

/// `{x1 = 40, x2 = 0}`: variables (of `kind`, if given) to numbers.
fn values_map<'a>(
    cx: &mut ScenarioCx<'_, 'a>,
    v: &'a SValue,
    kind: Option<VarKind>,
    key: &str,
) -> R<Vec<(VarId, f64)>> {
    let SValue::Map(entries, _) = v else {
        return Err(shape(cx, v.span(), key, "a map `{name = value, ...}`"));
    };
    values_entries(cx, entries, kind, key)
}

/// `{d = [[t, v], ...] or "file.csv", ...}`: disturbances in time.
fn profiles<'a>(cx: &mut ScenarioCx<'_, 'a>, v: &'a SValue, key: &str) -> R<Vec<(VarId, Series)>> {
    let SValue::Map(entries, _) = v else {
        return Err(shape(
            cx,
            v.span(),
            key,
            "a map `{disturbance = [[t, value], ...]}`",
        ));
    };
    let mut out: Vec<(VarId, Series)> = Vec::with_capacity(entries.len());
    for (k, val) in entries {
        let var = cx.var(k)?;
        if cx.var_kind(var) != VarKind::Disturbance {
            let name = cx.var_name(var);
            return Err(cx.error(
                Diagnostic::error(k.span, format!("`{name}` is not a disturbance"))
                    .with_label("a profile is of a disturbance")
                    .with_hint("declare what varies in time as a disturbance: `disturbance NAME init VALUE`"),
            ));
        }
        let points = match val {
            SValue::Text(path, span) => cx.series_file(path, *span)?,
            SValue::List(items, span) => series_points(cx, items, *span, key)?,
            other => {
                return Err(shape(
                    cx,
                    other.span(),
                    key,
                    "a list of [time, value] pairs or a CSV file name",
                ))
            }
        };
        if let Some(w) = points.windows(2).find(|w| w[1].0 <= w[0].0) {
            return Err(cx.error(
                Diagnostic::error(
                    val.span(),
                    format!(
                        "the times of a profile must increase: {} after {}",
                        w[1].0, w[0].0
                    ),
                )
                .with_label("times not increasing"),
            ));
        }
        out.push((var, Series { points }));
    }
    Ok(out)
}

/// `[[t, v], ...]`: at least one pair of finite numbers.
fn series_points<'a>(
    cx: &mut ScenarioCx<'_, 'a>,
    items: &'a [SValue],
    span: crate::lang::source::Span,
    key: &str,
) -> R<Vec<(f64, f64)>> {
    let mut points = Vec::with_capacity(items.len());
    for item in items {
        let SValue::List(pair, span) = item else {
            return Err(shape(cx, item.span(), key, "[time, value] pairs"));
        };
        let [t, v] = pair.as_slice() else {
            return Err(shape(cx, *span, key, "[time, value] pairs"));
        };
        points.push((entry_number(cx, t, key)?, entry_number(cx, v, key)?));
    }
    if points.is_empty() {
        return Err(shape(cx, span, key, "at least one [time, value] pair"));
    }
    Ok(points)
}

/// `{name = value, ...}` of the model's parameters (flat names).
fn param_values<'a>(
    cx: &mut ScenarioCx<'_, 'a>,
    v: &'a SValue,
    key: &str,
) -> R<Vec<(String, f64)>> {
    let SValue::Map(entries, _) = v else {
        return Err(shape(cx, v.span(), key, "a map `{parameter = value, ...}`"));
    };
    let mut out: Vec<(String, f64)> = Vec::with_capacity(entries.len());
    for (k, val) in entries {
        let name = cx.param(k)?;
        let x = entry_number(cx, val, key)?;
        if out.iter().any(|(n, _)| *n == name) {
            return Err(cx.error(Diagnostic::error(
                k.span,
                format!("`{name}` is given twice"),
            )));
        }
        out.push((name, x));
    }
    Ok(out)
}

/// The value of a map entry: a finite number.
fn entry_number<'a>(cx: &mut ScenarioCx<'_, 'a>, val: &'a SValue, key: &str) -> R<f64> {
    let SValue::Expr(e) = val else {
        return Err(shape(cx, val.span(), key, "numbers as values"));
    };
    let x = cx.number(e)?;
    if !x.is_finite() {
        return Err(cx.error(
            Diagnostic::error(e.span, "expected a finite number").with_label("not finite"),
        ));
    }
    Ok(x)
}

fn values_entries<'a>(
    cx: &mut ScenarioCx<'_, 'a>,
    entries: &'a [(ast::Expr, SValue)],
    kind: Option<VarKind>,
    key: &str,
) -> R<Vec<(VarId, f64)>> {
    let mut out: Vec<(VarId, f64)> = Vec::with_capacity(entries.len());
    for (k, val) in entries {
        let var = cx.var(k)?;
        if let Some(want) = kind {
            if cx.var_kind(var) != want {
                let name = cx.var_name(var);
                return Err(cx.error(
                    Diagnostic::error(k.span, format!("`{name}` is not a {}", want.keyword()))
                        .with_label(format!("expected a {}", want.keyword())),
                ));
            }
        }
        let x = entry_number(cx, val, key)?;
        if out.iter().any(|(v, _)| *v == var) {
            let name = cx.var_name(var);
            return Err(cx.error(Diagnostic::error(
                k.span,
                format!("`{name}` is given twice"),
            )));
        }
        out.push((var, x));
    }
    Ok(out)
}

/// A setpoint or initial point: values, or `steady(COST[, {fixed values}])`.
pub(crate) fn point_spec<'a>(
    cx: &mut ScenarioCx<'_, 'a>,
    v: &'a SValue,
    key: &str,
) -> R<SetpointSpec> {
    if let SValue::Expr(e) = v {
        if let Some(name) = match &e.kind {
            ExprKind::Ref(r) => r.bare_name(),
            _ => None,
        } {
            return match cx.point(name)? {
                Some(value) => {
                    let r = point_spec(cx, value, key);
                    cx.leave();
                    r
                }
                None => Err(shape(
                    cx,
                    e.span,
                    key,
                    "a point name, `steady(...)` or `{x = value, ...}`",
                )),
            };
        }
    }
    match v {
        SValue::Map(..) => Ok(SetpointSpec::Values(values_map(cx, v, None, key)?)),
        SValue::Expr(e) => {
            let ExprKind::Call { name, args } = &e.kind else {
                return Err(shape(
                    cx,
                    e.span,
                    key,
                    "`steady(COST)` or `{x = value, ...}`",
                ));
            };
            if name.name != "steady" || args.len() > 2 || args.iter().any(|a| a.name.is_some()) {
                return Err(shape(
                    cx,
                    e.span,
                    key,
                    "`steady(COST)`, `steady(COST, {d = value})` or `steady({u = value})`",
                ));
            }
            let mut cost = None;
            let mut fixed = Vec::new();
            for (k, arg) in args.iter().enumerate() {
                match &arg.value {
                    CallValue::Expr(c) if k == 0 => {
                        let cost_name = match &c.kind {
                            ExprKind::Ref(r) => r.bare_name(),
                            _ => None,
                        };
                        let Some(cost_name) = cost_name else {
                            return Err(shape(
                                cx,
                                c.span,
                                key,
                                "a cost name as the first argument of `steady`",
                            ));
                        };
                        cost = Some(cx.cost(cost_name)?);
                    }
                    CallValue::Map(entries, _) if k + 1 == args.len() => {
                        fixed = values_entries(cx, entries, None, key)?;
                    }
                    CallValue::Expr(x) => {
                        return Err(shape(
                            cx,
                            x.span,
                            key,
                            "a map `{d = value}` as the last argument of `steady`",
                        ))
                    }
                    CallValue::Map(_, span) => {
                        return Err(shape(
                            cx,
                            *span,
                            key,
                            "a cost name before the map of fixed values",
                        ))
                    }
                }
            }
            for (var, _) in &fixed {
                let kind = cx.var_kind(*var);
                if kind == VarKind::Algebraic {
                    let name = cx.var_name(*var);
                    cx.warn(
                        Diagnostic::warning(e.span, format!("`{name}` is an algebraic variable; fixing it at steady state removes a degree of freedom the model determines"))
                            .with_label("fixed algebraic"),
                    );
                }
            }
            Ok(SetpointSpec::Steady { cost, fixed })
        }
        SValue::Text(path, span) => Ok(SetpointSpec::Values(cx.point_file(path, *span)?)),
        SValue::List(_, span) => Err(shape(
            cx,
            *span,
            key,
            "`steady(COST)`, `{x = value, ...}` or a CSV file `\"point.csv\"`",
        )),
    }
}

/// `starts = [shifted, economic, linear]`: a non-empty list of distinct
/// starts, `shifted` first.
fn starts<'a>(cx: &mut ScenarioCx<'_, 'a>, s: &'a Setting) -> R<Vec<crate::model::Start>> {
    use crate::model::Start;
    let want =
        "a list of `shifted`, `economic` and `linear`, `shifted` first, e.g. `[shifted, economic]`";
    let ast::SValue::List(items, span) = &s.value else {
        return Err(shape(cx, s.value.span(), &s.key.name, want));
    };
    let mut out = Vec::new();
    for item in items {
        let word = match item {
            ast::SValue::Expr(e) => bare(e),
            _ => None,
        };
        let start = match word {
            Some("shifted") => Start::Shifted,
            Some("economic") => Start::Economic,
            Some("linear") => Start::Linear,
            _ => return Err(shape(cx, item.span(), &s.key.name, want)),
        };
        if out.contains(&start) {
            return Err(shape(cx, item.span(), &s.key.name, want));
        }
        out.push(start);
    }
    if out.first() != Some(&Start::Shifted) {
        return Err(shape(cx, *span, &s.key.name, want));
    }
    Ok(out)
}
