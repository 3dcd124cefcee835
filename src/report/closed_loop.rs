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

/// The CSV's header line (one row per sampling step follows), apart from the
/// rows so that a long run can be written as it goes.
pub fn csv_header(state_names: &[String], control_names: &[String]) -> String {
    let mut out = String::from("step,time");
    for n in state_names.iter().chain(control_names) {
        let _ = write!(out, ",{}", csv_field(n));
    }
    for n in state_names.iter().chain(control_names) {
        let _ = write!(out, ",{}", csv_field(&format!("ss({n})")));
    }
    out.push_str(
        ",tracking_cost,economic_cost,economic_cost_running,economic_stage,economic_setpoint,distance,solve_seconds,check_seconds,iterations,horizon,status,fallback,rejected,start,slack_constraints,slack_terminal,sc_bound,sc_value,sc_stage_cost,sc_slack,sc_multiplier,nlp_variables,nlp_constraints,horizon_reason,entry,predicted_end_distance,region_radius,in_region,sensitivity_seconds,prediction_error,retried_after,switch_seconds,mode,stage,periods,predicted_seconds,clock_seconds,delay_seconds,correction_seconds,state_error,correction,clipped,rejected_correction,late,bound_exceeded,background\n",
    );
    out
}

/// [`csv_header`] with the names of `model`'s states and controls.
pub fn csv_header_of(model: &crate::model::Model) -> String {
    use crate::model::VarKind;
    let names = |kind| {
        model
            .vars_of(kind)
            .map(|(_, v)| v.name.clone())
            .collect::<Vec<_>>()
    };
    csv_header(&names(VarKind::State), &names(VarKind::Control))
}

/// One step's CSV line.
pub fn csv_row(r: &StepRecord) -> String {
    let mut out = format!("{},{}", r.step, r.time);
    for v in
        r.x.iter()
            .chain(&r.u)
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
                ",{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                t.mode,
                t.stage,
                t.periods,
                opt(t.predicted_seconds),
                t.clock_seconds,
                t.delay_seconds,
                t.correction_seconds,
                opt(t.state_error),
                opt(t.correction),
                t.clipped,
                t.rejected_correction,
                t.late,
                t.bound_exceeded,
                t.background
            );
        }
        None => out.push_str(",,,,,,,,,,,,,,"),
    }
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

/// Curves (solid) with their setpoints (dashed), in one panel.
fn curves_panel(
    area: &Area<'_>,
    title: &str,
    times: &[f64],
    values: &[Vec<f64>],
    setpoints: &[Vec<f64>],
    names: &[String],
) -> Result<(), String> {
    let shown = busiest(values, setpoints, MAX_CURVES);
    let all = shown
        .iter()
        .flat_map(|&i| values.iter().map(move |v| v[i]))
        .chain(
            shown
                .iter()
                .flat_map(|&i| setpoints.iter().map(move |v| v[i])),
        );
    let (lo, hi) = range(all);
    let t_end = times.last().copied().unwrap_or(1.0).max(1e-9);
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(8)
        .x_label_area_size(30)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..t_end, lo..hi)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc("time")
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(|e| e.to_string())?;
    for (c, &i) in shown.iter().enumerate() {
        let color = Palette99::pick(c).to_rgba();
        chart
            .draw_series(LineSeries::new(
                times.iter().zip(values).map(|(t, v)| (*t, v[i])),
                color.stroke_width(2),
            ))
            .map_err(|e| e.to_string())?
            .label(names[i].clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color));
        chart
            .draw_series(DashedLineSeries::new(
                times.iter().zip(setpoints).map(|(t, v)| (*t, v[i])),
                4,
                3,
                color.stroke_width(1),
            ))
            .map_err(|e| e.to_string())?;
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
        .y_label_area_size(60)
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
    let t_end = times.last().copied().unwrap_or(1.0).max(1e-9);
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

/// The figure: states, controls, distance to the setpoint, solve times.
pub fn plot(run: &LoopRun, path: &str) -> Result<(), String> {
    // eNMPC-sc runs get two more panels: V_k against Δ_k, and ω_k.
    let stabilized = run.records.iter().any(|r| r.stabilizing.is_some());
    // Realtime runs get one more: the delay from measurement to move, under
    // a ribbon of the mode each step used.
    let realtime = run.records.iter().any(|r| r.realtime.is_some());
    let rows = 4 + 2 * usize::from(stabilized) + usize::from(realtime);
    let root = SVGBackend::new(path, (1100, 325 * rows as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let root = root
        .titled(
            &format!("nmpcc simulate: scenario {}", run.scenario),
            ("sans-serif", 22),
        )
        .map_err(|e| e.to_string())?;
    let panels = root.split_evenly((rows, 1));
    let times: Vec<f64> = run.records.iter().map(|r| r.time).collect();
    let xs: Vec<Vec<f64>> = run.records.iter().map(|r| r.x.clone()).collect();
    let xss: Vec<Vec<f64>> = run.records.iter().map(|r| r.setpoint_x.clone()).collect();
    let us: Vec<Vec<f64>> = run.records.iter().map(|r| r.u.clone()).collect();
    let uss: Vec<Vec<f64>> = run.records.iter().map(|r| r.setpoint_u.clone()).collect();
    let failed: Vec<bool> = run.records.iter().map(|r| r.fallback).collect();
    let state_title = if run.state_names.len() > MAX_CURVES {
        format!(
            "states (the {MAX_CURVES} of {} that move most; dashed: setpoint)",
            run.state_names.len()
        )
    } else {
        "states (dashed: setpoint)".to_string()
    };
    curves_panel(
        &panels[0],
        &state_title,
        &times,
        &xs,
        &xss,
        &run.state_names,
    )?;
    curves_panel(
        &panels[1],
        "controls (dashed: setpoint)",
        &times,
        &us,
        &uss,
        &run.control_names,
    )?;
    let dist: Vec<f64> = run.records.iter().map(|r| r.distance).collect();
    log_panel(
        &panels[2],
        "|x - x_ss|^2 (red: NLP failed or plan rejected, shifted plan applied)",
        &times,
        &dist,
        &failed,
    )?;
    let secs: Vec<f64> = run.records.iter().map(|r| r.solve_seconds).collect();
    log_panel(&panels[3], "solve time [s]", &times, &secs, &failed)?;
    if stabilized {
        stabilizing_panels(&panels[4], &panels[5], run, &times, &failed)?;
    }
    if realtime {
        realtime_panel(&panels[rows - 1], run, &times)?;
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
    curves_panel(
        values_area,
        "stabilizing row: V_k (dashed: its bound Δ_k where the row is in force)",
        times,
        &v,
        &bound,
        &["V_k".to_string()],
    )?;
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
