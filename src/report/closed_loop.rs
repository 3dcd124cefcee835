//! Closed-loop results as people read them: a CSV row per step, JSON (the
//! summary, and the whole run for a file),
//! and an SVG figure (states, controls, distance to the setpoint, solve times).

use super::csv_field;
use crate::control::closed_loop::{LoopRun, StepRecord, Summary};
use plotters::prelude::*;
use std::fmt::Write;

/// What `simulate --json FILE` writes: the summary's fields (as printed on
/// standard output), the names of the states and controls, and every step's
/// record (the trajectory, costs, times and statuses; `x` and `u` in the
/// order of the names).
pub fn run_json(run: &LoopRun) -> Result<String, String> {
    let mut v = serde_json::to_value(run.summary()).map_err(|e| e.to_string())?;
    if let serde_json::Value::Object(map) = &mut v {
        map.insert("step_length".into(), run.step.into());
        map.insert("state_names".into(), run.state_names.clone().into());
        map.insert("control_names".into(), run.control_names.clone().into());
        map.insert(
            "disturbance_names".into(),
            run.disturbance_names.clone().into(),
        );
        map.insert(
            "units".into(),
            serde_json::to_value(&run.units).map_err(|e| e.to_string())?,
        );
        map.insert("final_state".into(), run.final_state.clone().into());
        map.insert(
            "records".into(),
            serde_json::to_value(&run.records).map_err(|e| e.to_string())?,
        );
        if !run.sweep.is_empty() {
            map.insert(
                "sweep".into(),
                serde_json::to_value(&run.sweep).map_err(|e| e.to_string())?,
            );
        }
    }
    serde_json::to_string_pretty(&v).map_err(|e| e.to_string())
}

/// A column's name with its unit where one is declared: `C_b [mol/l]`.
fn with_unit(name: &str, unit: Option<&String>) -> String {
    match unit {
        Some(u) => format!("{name} [{u}]"),
        None => name.to_string(),
    }
}

/// The CSV's header line (one row per sampling step follows), apart from the
/// rows so that a long run can be written as it goes: step, time, states,
/// controls, disturbances, the setpoints of states and controls, then the
/// controller's columns. Declared units follow the names in brackets.
pub fn csv_header(
    states: &[(String, Option<String>)],
    controls: &[(String, Option<String>)],
    disturbances: &[(String, Option<String>)],
    time_unit: Option<&String>,
) -> String {
    let mut out = format!("step,{}", csv_field(&with_unit("time", time_unit)));
    for (n, u) in states.iter().chain(controls).chain(disturbances) {
        let _ = write!(out, ",{}", csv_field(&with_unit(n, u.as_ref())));
    }
    for (n, u) in states.iter().chain(controls) {
        let _ = write!(
            out,
            ",{}",
            csv_field(&with_unit(&format!("ss({n})"), u.as_ref()))
        );
    }
    out.push_str(
        ",tracking_cost,economic_cost,economic_cost_running,economic_stage,economic_setpoint,distance,solve_seconds,check_seconds,iterations,horizon,status,fallback,rejected,start,slack_constraints,slack_terminal,sc_bound,sc_value,sc_stage_cost,sc_slack,sc_multiplier,nlp_variables,nlp_constraints,horizon_reason,entry,predicted_end_distance,region_radius,in_region,sensitivity_seconds,prediction_error,retried_after,switch_seconds,mode,stage,periods,predicted_seconds,clock_seconds,first_move_sensitivity_seconds,delay_seconds,correction_seconds,correction_check_seconds,state_error,correction,clipped,rejected_correction,late,bound_exceeded,background,scaled_distance\n",
    );
    out
}

/// [`csv_header`] with the names and units of `model`'s variables.
pub fn csv_header_of(model: &crate::model::Model) -> String {
    use crate::model::VarKind;
    let columns = |kind| {
        model
            .vars_of(kind)
            .map(|(_, v)| (v.name.clone(), v.unit.clone()))
            .collect::<Vec<_>>()
    };
    csv_header(
        &columns(VarKind::State),
        &columns(VarKind::Control),
        &columns(VarKind::Disturbance),
        model.time_unit.as_ref(),
    )
}

/// One step's CSV line.
pub fn csv_row(r: &StepRecord) -> String {
    let mut out = format!("{},{}", r.step, r.time);
    for v in
        r.x.iter()
            .chain(&r.u)
            .chain(&r.d)
            .chain(&r.setpoint_x)
            .chain(&r.setpoint_u)
    {
        let _ = write!(out, ",{v}");
    }
    let opt = |v: Option<f64>| v.map(|v| v.to_string()).unwrap_or_default();
    let econ = opt(r.economic_cost);
    let running = opt(r.economic_cost_running);
    let (stage, l_ss) = (opt(r.economic_stage), opt(r.economic_setpoint));
    let status = serde_json::to_value(r.status)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default();
    let _ = write!(
        out,
        ",{},{econ},{running},{stage},{l_ss},{},{},{},{},{},{status},{},{},{},{},{}",
        r.tracking_cost,
        r.distance,
        r.solve_seconds,
        r.check_seconds,
        r.iterations,
        r.horizon,
        r.fallback,
        r.rejected.is_some(),
        r.start,
        r.slacks.constraints,
        r.slacks.terminal
    );
    // eNMPC-sc: Δ_k (empty while left out), V_k, L_tr(x_k, u_k), ξ^S, ω_k.
    let sc = r.stabilizing.map_or([None; 5], |s| {
        [
            s.bound,
            Some(s.value),
            Some(s.stage_cost),
            Some(s.slack),
            Some(s.multiplier),
        ]
    });
    for v in sc {
        let _ = write!(out, ",{}", opt(v));
    }
    let _ = write!(out, ",{},{}", r.nlp_variables, r.nlp_constraints);
    // Adaptive horizons: how N_k was chosen (empty for a fixed horizon).
    match &r.adaptive {
        Some(a) => {
            let _ = write!(
                out,
                ",{},{},{},{},{},{},{},{},{}",
                a.reason,
                a.entry.map(|e| e.to_string()).unwrap_or_default(),
                opt(a.predicted_end_distance),
                a.region_radius,
                a.in_region,
                a.sensitivity_seconds,
                opt(a.prediction_error),
                a.retried_after.map(|s| s.name()).unwrap_or_default(),
                a.switch_seconds
            );
        }
        None => out.push_str(",,,,,,,,,"),
    }
    // Realtime modes: where the move came from and when it arrived.
    match &r.realtime {
        Some(t) => {
            let _ = write!(
                out,
                ",{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                t.mode,
                t.stage,
                t.periods,
                opt(t.predicted_seconds),
                t.clock_seconds,
                t.first_move_sensitivity_seconds,
                t.delay_seconds,
                t.correction_seconds,
                t.correction_check_seconds,
                opt(t.state_error),
                opt(t.correction),
                t.clipped,
                t.rejected_correction,
                t.late,
                t.bound_exceeded,
                t.background
            );
        }
        None => out.push_str(",,,,,,,,,,,,,,,,"),
    }
    let _ = write!(out, ",{}", r.scaled_distance);
    out.push('\n');
    out
}

/// How many state curves fit in one panel before it stops being readable.
const MAX_CURVES: usize = 8;

/// Indices of the curves to draw: all if few, else the ones that move most
/// relative to their setpoint (a 246-state column is unreadable in full).
fn busiest(values: &[Vec<f64>], setpoints: &[Vec<f64>], count: usize) -> Vec<usize> {
    let width = values.first().map_or(0, Vec::len);
    if width <= MAX_CURVES {
        return (0..width).collect();
    }
    let mut spread: Vec<(usize, f64)> = (0..width)
        .map(|i| {
            let d = values
                .iter()
                .zip(setpoints)
                .map(|(v, s)| (v[i] - s[i]).abs())
                .fold(0.0, f64::max);
            (i, d)
        })
        .collect();
    spread.sort_by(|a, b| b.1.total_cmp(&a.1));
    let mut idx: Vec<usize> = spread.iter().take(count).map(|p| p.0).collect();
    idx.sort_unstable();
    idx
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-9 * (1.0 + hi.abs()));
    (lo - pad, hi + pad)
}

pub(crate) type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

/// What one panel of curves shows: some variables of one kind over the
/// run, their setpoints dashed, on one axis labelled with their unit.
struct Curves<'a> {
    title: String,
    unit: Option<String>,
    /// The sample times; `t_end` is where the x axis ends.
    times: &'a [f64],
    t_end: f64,
    time_label: &'a str,
    /// Per time, the panel's variables (columns as `names`).
    values: Vec<Vec<f64>>,
    setpoints: Option<Vec<Vec<f64>>>,
    names: Vec<String>,
    /// Controls and disturbances: each value held until the next sample
    /// (and the last one to `t_end`).
    held: bool,
}

/// The points of one curve: as sampled, or held (a step per sample).
fn curve_points(times: &[f64], values: &[f64], held: bool, t_end: f64) -> Vec<(f64, f64)> {
    if !held {
        return times.iter().copied().zip(values.iter().copied()).collect();
    }
    let mut pts = Vec::with_capacity(2 * times.len());
    for (k, (&t, &v)) in times.iter().zip(values).enumerate() {
        let next = times.get(k + 1).copied().unwrap_or(t_end);
        pts.push((t, v));
        pts.push((next, v));
    }
    pts
}

/// Curves (solid) with their setpoints (dashed), in one panel.
fn curves_panel(area: &Area<'_>, c: &Curves<'_>) -> Result<(), String> {
    let shown = match &c.setpoints {
        Some(sp) => busiest(&c.values, sp, MAX_CURVES),
        None => (0..c.names.len().min(MAX_CURVES)).collect(),
    };
    let setpoint_values = c.setpoints.iter().flat_map(|sp| {
        shown
            .iter()
            .flat_map(move |&i| sp.iter().map(move |v| v[i]))
    });
    let all = shown
        .iter()
        .flat_map(|&i| c.values.iter().map(move |v| v[i]))
        .chain(setpoint_values);
    let (lo, hi) = range(all);
    let t_end = c.t_end.max(1e-9);
    let mut chart = ChartBuilder::on(area)
        .caption(&c.title, ("sans-serif", 18))
        .margin(8)
        .x_label_area_size(30)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..t_end, lo..hi)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc(c.time_label)
        .y_desc(c.unit.as_deref().unwrap_or(""))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(|e| e.to_string())?;
    for (n, &i) in shown.iter().enumerate() {
        let color = Palette99::pick(n).to_rgba();
        let column: Vec<f64> = c.values.iter().map(|v| v[i]).collect();
        chart
            .draw_series(LineSeries::new(
                curve_points(c.times, &column, c.held, t_end),
                color.stroke_width(2),
            ))
            .map_err(|e| e.to_string())?
            .label(c.names[i].clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color));
        if let Some(sp) = &c.setpoints {
            let column: Vec<f64> = sp.iter().map(|v| v[i]).collect();
            chart
                .draw_series(DashedLineSeries::new(
                    curve_points(c.times, &column, c.held, t_end),
                    4,
                    3,
                    color.stroke_width(1),
                ))
                .map_err(|e| e.to_string())?;
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK.mix(0.3))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(|e| e.to_string())?;
    Ok(())
}

/// How far apart the magnitudes of variables without a unit may be in one
/// panel (beyond it the smaller ones show as flat lines).
const MAGNITUDE_SPREAD: f64 = 100.0;

/// At most this many panels per kind of variable; a model with more
/// groups gets one panel of the busiest curves instead.
const MAX_GROUPS: usize = 4;

/// The variables of one kind grouped into panels: by declared unit (in the
/// order the units first appear), and those without one by magnitude,
/// each group spanning at most [`MAGNITUDE_SPREAD`].
fn groups(units: &[Option<String>], values: &[Vec<f64>]) -> Vec<(Option<String>, Vec<usize>)> {
    let mut out: Vec<(Option<String>, Vec<usize>)> = Vec::new();
    for (i, u) in units.iter().enumerate() {
        let Some(u) = u else { continue };
        match out.iter_mut().find(|(k, _)| k.as_ref() == Some(u)) {
            Some((_, members)) => members.push(i),
            None => out.push((Some(u.clone()), vec![i])),
        }
    }
    let scale = |i: usize| {
        values
            .iter()
            .map(|v| v[i].abs())
            .filter(|a| a.is_finite())
            .fold(1e-300, f64::max)
    };
    let mut bare: Vec<(usize, f64)> = (0..units.len())
        .filter(|&i| units[i].is_none())
        .map(|i| (i, scale(i)))
        .collect();
    bare.sort_by(|a, b| a.1.total_cmp(&b.1));
    let mut smallest = f64::NAN;
    for (i, s) in bare {
        if smallest.is_nan() || s > MAGNITUDE_SPREAD * smallest {
            out.push((None, Vec::new()));
            smallest = s;
        }
        if let Some((_, members)) = out.last_mut() {
            members.push(i);
        }
    }
    if out.len() > MAX_GROUPS {
        return vec![(None, (0..units.len()).collect())];
    }
    for (_, members) in &mut out {
        members.sort_unstable();
    }
    out
}

/// The columns `idx` of every row.
fn columns(rows: &[Vec<f64>], idx: &[usize]) -> Vec<Vec<f64>> {
    rows.iter()
        .map(|r| idx.iter().map(|&i| r[i]).collect())
        .collect()
}

/// One variable kind's panels: each group's curves with their setpoints.
struct Kind<'a> {
    label: &'a str,
    names: &'a [String],
    units: &'a [Option<String>],
    values: Vec<Vec<f64>>,
    setpoints: Option<Vec<Vec<f64>>>,
    held: bool,
}

impl Kind<'_> {
    /// The panels of this kind, titled with their unit and how many curves
    /// of how many they show.
    fn panels<'t>(&'t self, times: &'t [f64], t_end: f64, time_label: &'t str) -> Vec<Curves<'t>> {
        groups(self.units, &self.values)
            .into_iter()
            .map(|(unit, idx)| {
                let count = if idx.len() > MAX_CURVES {
                    format!(" (the {MAX_CURVES} of {} that move most)", idx.len())
                } else {
                    String::new()
                };
                let dashed = if self.setpoints.is_some() {
                    "; dashed: setpoint"
                } else {
                    ""
                };
                let unit_text = unit
                    .as_deref()
                    .map(|u| format!(" [{u}]"))
                    .unwrap_or_default();
                let title = format!("{}{unit_text}{count}{dashed}", self.label);
                Curves {
                    title,
                    unit,
                    times,
                    t_end,
                    time_label,
                    values: columns(&self.values, &idx),
                    setpoints: self.setpoints.as_ref().map(|sp| columns(sp, &idx)),
                    names: idx.iter().map(|&i| self.names[i].clone()).collect(),
                    held: self.held,
                }
            })
            .collect()
    }
}

type LogChart<'a, 'b> = ChartContext<
    'a,
    SVGBackend<'b>,
    Cartesian2d<
        plotters::coord::types::RangedCoordf64,
        plotters::coord::combinators::LogCoord<f64>,
    >,
>;

/// A panel with time on x and a log axis [lo, hi] on y.
fn log_chart<'a, 'b>(
    area: &'a Area<'b>,
    title: &str,
    t_end: f64,
    (lo, hi): (f64, f64),
) -> Result<LogChart<'a, 'b>, String> {
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(8)
        .x_label_area_size(30)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..t_end, (lo..hi).log_scale())
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc("time")
        .light_line_style(WHITE.mix(0.0))
        .y_labels(6)
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .draw()
        .map_err(|e| e.to_string())?;
    Ok(chart)
}

/// One series on a log axis (distance to setpoint, solve time), with the steps
/// whose NLP failed marked in red.
fn log_panel(
    area: &Area<'_>,
    title: &str,
    times: &[f64],
    values: &[f64],
    failed: &[bool],
) -> Result<(), String> {
    let floor = 1e-14;
    let clamped: Vec<f64> = values.iter().map(|v| v.max(floor)).collect();
    let (lo, hi) = clamped
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let (lo, hi) = if lo.is_finite() && hi > lo {
        (lo / 2.0, hi * 2.0)
    } else {
        (floor, 1.0)
    };
    // To the end of the last step, as the panels of variables above.
    let step = match times {
        [a, b, ..] => b - a,
        _ => 1.0,
    };
    let t_end = times.last().map_or(1.0, |t| t + step).max(1e-9);
    let mut chart = log_chart(area, title, t_end, (lo, hi))?;
    chart
        .draw_series(LineSeries::new(
            times.iter().zip(&clamped).map(|(t, v)| (*t, *v)),
            BLUE.stroke_width(2),
        ))
        .map_err(|e| e.to_string())?;
    chart
        .draw_series(
            times
                .iter()
                .zip(&clamped)
                .zip(failed)
                .filter(|(_, f)| **f)
                .map(|((t, v), _)| Circle::new((*t, *v), 4, RED.filled())),
        )
        .map_err(|e| e.to_string())?;
    Ok(())
}

/// The figure: states, controls and disturbances (a panel per unit, or
/// per magnitude where none is declared; the states to the plant's state
/// after the last step, the inputs held over their steps), distance to the
/// setpoint, solve times, and what eNMPC-sc and realtime runs add.
pub fn plot(run: &LoopRun, path: &str) -> Result<(), String> {
    let step = run.step.max(1e-9);
    let times: Vec<f64> = run.records.iter().map(|r| r.time).collect();
    let t_end = times.last().map_or(step, |t| t + step);
    let time_label = match &run.units.time {
        Some(u) => format!("time [{u}]"),
        None => "time".to_string(),
    };
    let mut state_times = times.clone();
    let mut xs: Vec<Vec<f64>> = run.records.iter().map(|r| r.x.clone()).collect();
    let mut xss: Vec<Vec<f64>> = run.records.iter().map(|r| r.setpoint_x.clone()).collect();
    if let (false, Some(last)) = (run.final_state.is_empty(), xss.last().cloned()) {
        state_times.push(t_end);
        xs.push(run.final_state.clone());
        xss.push(last);
    }
    let states = Kind {
        label: "states",
        names: &run.state_names,
        units: &run.units.states,
        values: xs,
        setpoints: Some(xss),
        held: false,
    };
    let controls = Kind {
        label: "controls",
        names: &run.control_names,
        units: &run.units.controls,
        values: run.records.iter().map(|r| r.u.clone()).collect(),
        setpoints: Some(run.records.iter().map(|r| r.setpoint_u.clone()).collect()),
        held: true,
    };
    let disturbances = Kind {
        label: "disturbances",
        names: &run.disturbance_names,
        units: &run.units.disturbances,
        values: run.records.iter().map(|r| r.d.clone()).collect(),
        setpoints: None,
        held: true,
    };
    let mut curves = states.panels(&state_times, t_end, &time_label);
    curves.extend(controls.panels(&times, t_end, &time_label));
    let has_disturbances = !run.disturbance_names.is_empty()
        && run
            .records
            .iter()
            .all(|r| r.d.len() == run.disturbance_names.len());
    if has_disturbances {
        curves.extend(disturbances.panels(&times, t_end, &time_label));
    }
    // eNMPC-sc runs get two more panels: V_k against Δ_k, and ω_k.
    let stabilized = run.records.iter().any(|r| r.stabilizing.is_some());
    // Realtime runs get one more: the delay from measurement to move, under
    // a ribbon of the mode each step used.
    let realtime = run.records.iter().any(|r| r.realtime.is_some());
    let rows = curves.len() + 2 + 2 * usize::from(stabilized) + usize::from(realtime);
    let root = figure_root(
        path,
        rows,
        &format!("nmpcc simulate: scenario {}", run.scenario),
    )?;
    let panels = root.split_evenly((rows, 1));
    for (area, c) in panels.iter().zip(&curves) {
        curves_panel(area, c)?;
    }
    let mut next = curves.len();
    let failed: Vec<bool> = run.records.iter().map(|r| r.fallback).collect();
    let dist: Vec<f64> = run.records.iter().map(|r| r.scaled_distance).collect();
    log_panel(
        &panels[next],
        "Σ((x - x_ss)/s)², s = max(1, |x_ss|) or 1/scale (red: NLP failed or plan rejected, shifted plan applied)",
        &times,
        &dist,
        &failed,
    )?;
    let secs: Vec<f64> = run.records.iter().map(|r| r.solve_seconds).collect();
    log_panel(&panels[next + 1], "solve time [s]", &times, &secs, &failed)?;
    next += 2;
    if stabilized {
        stabilizing_panels(&panels[next], &panels[next + 1], run, &times, &failed)?;
    }
    if realtime {
        realtime_panel(&panels[rows - 1], run, &times)?;
    }
    root.present().map_err(|e| e.to_string())?;
    Ok(())
}

/// A white figure of `rows` panels' height under its title.
fn figure_root<'a>(path: &'a str, rows: usize, title: &str) -> Result<Area<'a>, String> {
    let root = SVGBackend::new(path, (1100, 325 * rows as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    root.titled(title, ("sans-serif", 22))
        .map_err(|e| e.to_string())
}

/// What an open-loop simulation draws: the states over time and the
/// inputs it was given, with the model's names and units.
pub struct OpenLoopFigure<'a> {
    pub model: &'a crate::model::Model,
    /// (time, every state in model order).
    pub states: &'a [(f64, Vec<f64>)],
    /// The inputs (controls and disturbances), their times and values.
    pub inputs: &'a [crate::model::VarId],
    pub input_times: &'a [f64],
    pub input_values: &'a [Vec<f64>],
}

/// `simulate --open-loop --plot`: a panel per unit of the states and of
/// the inputs (held from each time to the next).
pub fn plot_open_loop(f: &OpenLoopFigure<'_>, path: &str) -> Result<(), String> {
    use crate::model::VarKind;
    let m = f.model;
    let state_vars: Vec<_> = m.vars_of(VarKind::State).map(|(_, v)| v).collect();
    let names: Vec<String> = state_vars.iter().map(|v| v.name.clone()).collect();
    let units: Vec<Option<String>> = state_vars.iter().map(|v| v.unit.clone()).collect();
    let input_names: Vec<String> = f.inputs.iter().map(|v| m.var(*v).name.clone()).collect();
    let input_units: Vec<Option<String>> =
        f.inputs.iter().map(|v| m.var(*v).unit.clone()).collect();
    let times: Vec<f64> = f.states.iter().map(|(t, _)| *t).collect();
    let t_end = times.last().copied().unwrap_or(1.0);
    let time_label = match &m.time_unit {
        Some(u) => format!("time [{u}]"),
        None => "time".to_string(),
    };
    let states = Kind {
        label: "states",
        names: &names,
        units: &units,
        values: f.states.iter().map(|(_, x)| x.clone()).collect(),
        setpoints: None,
        held: false,
    };
    let inputs = Kind {
        label: "inputs",
        names: &input_names,
        units: &input_units,
        values: f.input_values.to_vec(),
        setpoints: None,
        held: true,
    };
    let mut curves = states.panels(&times, t_end, &time_label);
    if !f.inputs.is_empty() && !f.input_times.is_empty() {
        curves.extend(inputs.panels(f.input_times, t_end, &time_label));
    }
    let rows = curves.len().max(1);
    let title = format!("nmpcc simulate --open-loop: model {}", m.name);
    let root = figure_root(path, rows, &title)?;
    for (area, c) in root.split_evenly((rows, 1)).iter().zip(&curves) {
        curves_panel(area, c)?;
    }
    root.present().map_err(|e| e.to_string())?;
    Ok(())
}

/// eNMPC-sc: V_k of the plan in force against its bound Δ_k (dashed; on V_k
/// where the row is left out), and the row's multiplier ω_k, the "price of
/// stability" (thesis 5.4).
fn stabilizing_panels(
    values_area: &Area<'_>,
    price_area: &Area<'_>,
    run: &LoopRun,
    times: &[f64],
    failed: &[bool],
) -> Result<(), String> {
    let (mut v, mut bound, mut price) = (Vec::new(), Vec::new(), Vec::new());
    for r in &run.records {
        let s = r.stabilizing.unwrap_or_default();
        v.push(vec![s.value]);
        bound.push(vec![s.bound.unwrap_or(s.value)]);
        price.push(s.multiplier);
    }
    let t_end = times.last().map_or(run.step, |t| t + run.step);
    let curves = Curves {
        title: "stabilizing row: V_k (dashed: its bound Δ_k where the row is in force)".into(),
        unit: None,
        times,
        t_end,
        time_label: "time",
        values: v,
        setpoints: Some(bound),
        names: vec!["V_k".to_string()],
        held: false,
    };
    curves_panel(values_area, &curves)?;
    log_panel(
        price_area,
        "ω_k, the stabilizing row's multiplier (the price of stability)",
        times,
        &price,
        failed,
    )
}

/// The colour of each realtime mode in the ribbon.
const MODE_COLOURS: [(&str, RGBColor); 5] = [
    ("ideal", RGBColor(150, 150, 150)),
    ("delayed", RGBColor(230, 140, 20)),
    ("asnmpc", RGBColor(40, 160, 60)),
    ("amsnmpc", RGBColor(40, 90, 200)),
    ("none", RGBColor(210, 30, 30)),
];

/// The delay from measurement to move and the solve time by the clock
/// (dashed), on a log axis, under a ribbon with each step's mode.
pub(crate) fn realtime_panel(area: &Area<'_>, run: &LoopRun, times: &[f64]) -> Result<(), String> {
    let floor = 1e-6;
    let records: Vec<_> = run
        .records
        .iter()
        .map(|r| r.realtime.clone().unwrap_or_default())
        .collect();
    let delays: Vec<f64> = records.iter().map(|r| r.delay_seconds.max(floor)).collect();
    let clocks: Vec<f64> = records.iter().map(|r| r.clock_seconds.max(floor)).collect();
    let hi = delays.iter().chain(&clocks).fold(floor, |a, &b| a.max(b)) * 20.0;
    let lo = delays
        .iter()
        .chain(&clocks)
        .fold(f64::INFINITY, |a, &b| a.min(b))
        / 2.0;
    let step = run.step.max(1e-9);
    let t_end = times.last().copied().unwrap_or(0.0) + step;
    let title =
        "delay from measurement to move [s] (dashed: solve time by the clock); ribbon: mode";
    let mut chart = log_chart(area, title, t_end, (lo, hi))?;
    let band = (hi / 4.0, hi);
    for (name, colour) in MODE_COLOURS {
        let steps: Vec<f64> = times
            .iter()
            .zip(&records)
            .filter(|(_, r)| r.mode == name)
            .map(|(t, _)| *t)
            .collect();
        if steps.is_empty() {
            continue;
        }
        chart
            .draw_series(
                steps
                    .iter()
                    .map(|t| Rectangle::new([(*t, band.0), (t + step, band.1)], colour.filled())),
            )
            .map_err(|e| e.to_string())?
            .label(name)
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], colour.filled()));
    }
    chart
        .draw_series(LineSeries::new(
            times.iter().zip(&delays).map(|(t, v)| (*t, *v)),
            BLACK.stroke_width(2),
        ))
        .map_err(|e| e.to_string())?;
    chart
        .draw_series(DashedLineSeries::new(
            times.iter().zip(&clocks).map(|(t, v)| (*t, *v)),
            4,
            3,
            BLUE.stroke_width(1),
        ))
        .map_err(|e| e.to_string())?;
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK.mix(0.3))
        .position(SeriesLabelPosition::LowerRight)
        .draw()
        .map_err(|e| e.to_string())?;
    Ok(())
}

/// The line printed when a step fell back to the shifted previous plan.
pub fn fallback_line(r: &StepRecord) -> String {
    let why = match &r.rejected {
        Some(e) => format!("the NLP's plan failed the one-step model check ({e})"),
        None => format!("the NLP failed ({:?})", r.status),
    };
    format!("step {}: {why}; applied the shifted previous plan", r.step)
}

/// Warnings and notes after a run: failed NLPs, and NLPs that ended other
/// than optimal.
pub fn summary_notes(summary: &Summary) -> Vec<String> {
    let mut out = Vec::new();
    if summary.failures > 0 {
        out.push(format!(
            "warning: {} of {} NLPs failed; the controller applied its shifted previous plan there (the initial controls while it had none)",
            summary.failures, summary.steps
        ));
    }
    let not_optimal: usize = summary
        .statuses
        .iter()
        .filter(|(status, _)| status.as_str() != "optimal")
        .map(|(_, n)| *n)
        .sum();
    if not_optimal > summary.failures {
        out.push(format!(
            "note: {not_optimal} of {} NLPs did not end optimal (statuses: {}); an `acceptable` plan met only acceptable_tol",
            summary.steps,
            summary
                .statuses
                .iter()
                .map(|(s, n)| format!("{s} {n}"))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    out
}

/// A δ sweep (thesis Table 5.1) as a Markdown table.
pub fn sweep_table(run: &LoopRun, at: usize) -> String {
    let mut out = format!(
        "δ sweep at step {at}:\n\n| δ | Σ_i (L_ec − L_ss), predicted | first move | NLP |\n| --- | --- | --- | --- |\n"
    );
    for r in &run.sweep {
        let sum = r
            .predicted_economic
            .map_or("-".to_string(), |v| format!("{v:.4}"));
        let u: Vec<String> = r.first_move.iter().map(|v| format!("{v:.4}")).collect();
        let _ = writeln!(
            out,
            "| {} | {sum} | {} | {} ({} it) |",
            r.delta,
            u.join(", "),
            r.status.name(),
            r.iterations
        );
    }
    out
}
