//! `nmpcc compare`'s outputs: the thesis-shaped table (rows = cases, columns
//! = nominal / with uncertainty, an average row per group) as markdown, the
//! solver's side of each run, and one figure with every case's trajectory.

use crate::compare::{CaseRow, Comparison};
use crate::control::closed_loop::{LoopRun, StepRecord, Summary};
use plotters::prelude::*;
use std::fmt::Write;

/// The markdown table of the compared sums.
pub fn markdown(c: &Comparison) -> String {
    let mut out = String::new();
    let uncertain = c.uncertainty.is_some();
    let head = match &c.uncertainty {
        Some(u) => format!(
            "| case | scenario | nominal | with uncertainty (`{u}`) |\n| --- | --- | --- | --- |\n"
        ),
        None => "| case | scenario | nominal |\n| --- | --- | --- |\n".to_string(),
    };
    let _ = writeln!(out, "{}, per case:\n", c.metric);
    out.push_str(&head);
    for group in &c.groups {
        for row in group {
            let label = row.description.as_deref().unwrap_or(&row.scenario);
            let _ = write!(
                out,
                "| {label} | `{}` | {}",
                row.scenario,
                cell(c, row.nominal.as_ref())
            );
            if uncertain {
                let _ = write!(out, " | {}", cell(c, row.uncertain.as_ref()));
            }
            out.push_str(" |\n");
        }
        if group.len() > 1 {
            let _ = write!(
                out,
                "| average | | {}",
                average(c, group, |r| r.nominal.as_ref())
            );
            if uncertain {
                let _ = write!(out, " | {}", average(c, group, |r| r.uncertain.as_ref()));
            }
            out.push_str(" |\n");
        }
    }
    out
}

/// A run's value, with its failed steps named (a sum over a loop that fell
/// back to shifted plans is not the controller's own).
fn cell(c: &Comparison, s: Option<&Summary>) -> String {
    let Some(s) = s else {
        return "— (not run)".into();
    };
    let value = c.value(s).map_or("—".into(), |v| format!("{v:.4}"));
    match s.failures {
        0 => value,
        n => format!("{value} ({n} failed)"),
    }
}

fn average(
    c: &Comparison,
    group: &[CaseRow],
    column: impl Fn(&CaseRow) -> Option<&Summary>,
) -> String {
    let values: Option<Vec<f64>> = group
        .iter()
        .map(|r| column(r).and_then(|s| c.value(s)))
        .collect();
    match values {
        Some(v) if !v.is_empty() => format!("{:.4}", v.iter().sum::<f64>() / v.len() as f64),
        _ => "—".into(),
    }
}

/// How each run was solved: iterations and seconds per step, failures,
/// statuses, the largest stabilizing slack; and why a run did not finish.
pub fn details(c: &Comparison) -> String {
    let mut out = String::from(
        "| scenario | column | steps | iterations per step (mean / max) | solve s per step (mean / max) | horizon (mean, min–max) | failed | statuses | max ξ^S |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n",
    );
    for row in c.groups.iter().flatten() {
        for (column, s) in [("nominal", &row.nominal), ("uncertain", &row.uncertain)] {
            let Some(s) = s else { continue };
            let statuses: Vec<String> =
                s.statuses.iter().map(|(k, n)| format!("{k} {n}")).collect();
            let _ = writeln!(
                out,
                "| `{}` | {column} | {} | {:.1} / {:.0} | {} / {} | {:.1}, {}–{} | {} | {} | {} |",
                row.scenario,
                s.steps,
                s.iterations.mean,
                s.iterations.max,
                seconds(s.solve_seconds.mean),
                seconds(s.solve_seconds.max),
                s.horizon.mean,
                s.horizon.min,
                s.horizon.max,
                s.failures,
                statuses.join(", "),
                s.stabilizing_slack_max
                    .map_or("—".into(), |v| format!("{v:.2e}")),
            );
        }
        for e in &row.errors {
            let _ = writeln!(out, "\nnot run: {e}");
        }
    }
    out
}

/// Seconds to three digits, however small (a quad tank's NLP takes 1 ms).
fn seconds(v: f64) -> String {
    if v >= 0.1 {
        format!("{v:.2}")
    } else {
        format!("{v:.2e}")
    }
}

/// Where a group compares horizons (any run chose them adaptively): each
/// later case's mean solve time against the group's first, per column, the
/// saving in percent (thesis 6.5: 46 % and 33 %), and the horizons used.
pub fn solve_time_savings(c: &Comparison) -> Option<String> {
    let mut out = String::new();
    for group in &c.groups {
        if !group.iter().any(|r| {
            [&r.nominal, &r.uncertain]
                .iter()
                .any(|s| s.as_ref().is_some_and(|s| s.sensitivity_seconds.is_some()))
        }) {
            continue;
        }
        let Some(base) = group.first() else { continue };
        for row in &group[1..] {
            for (column, ours, theirs) in [
                ("nominal", &row.nominal, &base.nominal),
                ("with uncertainty", &row.uncertain, &base.uncertain),
            ] {
                let (Some(a), Some(b)) = (ours, theirs) else {
                    continue;
                };
                let with_sens = |s: &Summary| {
                    s.solve_seconds.mean + s.sensitivity_seconds.as_ref().map_or(0.0, |x| x.mean)
                };
                let _ = writeln!(
                    out,
                    "{column}: `{}` {:.4} s per NLP (N {:.1} on average, {}-{}) against `{}` {:.4} s (N {:.1}): {:.0} % less; with the sensitivity steps {:.4} s against {:.4} s, {:.0} % less",
                    row.scenario,
                    a.solve_seconds.mean,
                    a.horizon.mean,
                    a.horizon.min,
                    a.horizon.max,
                    base.scenario,
                    b.solve_seconds.mean,
                    b.horizon.mean,
                    100.0 * (1.0 - a.solve_seconds.mean / b.solve_seconds.mean),
                    with_sens(a),
                    with_sens(b),
                    100.0 * (1.0 - with_sens(a) / with_sens(b)),
                );
            }
        }
    }
    (!out.is_empty()).then_some(out)
}

/// The figure: per column (nominal, with uncertainty), the distance to the
/// setpoint of every case on one log axis, and for models of at most four
/// states and controls each of them too (thesis Figures 5.1–5.4).
pub fn plot(columns: &[(&str, Vec<(&str, &LoopRun)>)], path: &str) -> Result<(), String> {
    let Some(first) = columns
        .iter()
        .find_map(|(_, runs)| runs.first().map(|r| r.1))
    else {
        return Err("no finished run to plot".into());
    };
    let names: Vec<String> = first
        .state_names
        .iter()
        .chain(&first.control_names)
        .cloned()
        .collect();
    let per_variable = names.len() <= 4;
    let rows = 1 + if per_variable { names.len() } else { 0 };
    let root =
        SVGBackend::new(path, (700 * columns.len() as u32, 300 * rows as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let panels = root.split_evenly((rows, columns.len()));
    for (c, (title, runs)) in columns.iter().enumerate() {
        let at = |r: usize| &panels[r * columns.len() + c];
        let series = |value: &dyn Fn(&StepRecord) -> f64| series_of(runs, value);
        let distance = series(&|r| r.distance.max(1e-14));
        cases_panel(at(0), &format!("{title}: |x - x_ss|^2"), &distance, true)?;
        if per_variable {
            let nx = first.state_names.len();
            for (v, name) in names.iter().enumerate() {
                let series = series(&|r| if v < nx { r.x[v] } else { r.u[v - nx] });
                cases_panel(at(1 + v), &format!("{title}: {name}"), &series, false)?;
            }
        }
    }
    root.present().map_err(|e| e.to_string())?;
    Ok(())
}

/// One curve per run: `value` of each step against time.
pub(super) fn series_of<'a>(
    runs: &[(&'a str, &LoopRun)],
    value: &dyn Fn(&StepRecord) -> f64,
) -> Vec<Series<'a>> {
    runs.iter()
        .map(|(case, run)| Series {
            name: case,
            points: run.records.iter().map(|r| (r.time, value(r))).collect(),
        })
        .collect()
}

pub(super) struct Series<'a> {
    pub name: &'a str,
    pub points: Vec<(f64, f64)>,
}

/// Every case's curve in one panel (a log axis for `log`).
pub(super) fn cases_panel(
    area: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
    title: &str,
    series: &[Series],
    log: bool,
) -> Result<(), String> {
    let (mut lo, mut hi, mut t_end) = (f64::INFINITY, f64::NEG_INFINITY, 1e-9f64);
    for (t, v) in series
        .iter()
        .flat_map(|s| &s.points)
        .filter(|p| p.1.is_finite())
    {
        (lo, hi, t_end) = (lo.min(*v), hi.max(*v), t_end.max(*t));
    }
    if !lo.is_finite() {
        (lo, hi) = (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-9 * (1.0 + hi.abs()));
    let builder = &mut ChartBuilder::on(area);
    builder
        .caption(title, ("sans-serif", 16))
        .margin(8)
        .x_label_area_size(30)
        .y_label_area_size(60);
    macro_rules! draw {
        ($chart:expr, $ticks:expr) => {{
            let mut chart = $chart.map_err(|e| e.to_string())?;
            chart
                .configure_mesh()
                .x_desc("time")
                .light_line_style(WHITE.mix(0.0))
                .y_labels(6)
                .y_label_formatter($ticks)
                .draw()
                .map_err(|e| e.to_string())?;
            for (i, s) in series.iter().enumerate() {
                let color = Palette99::pick(i).to_rgba();
                chart
                    .draw_series(LineSeries::new(
                        s.points.iter().copied(),
                        color.stroke_width(2),
                    ))
                    .map_err(|e| e.to_string())?
                    .label(s.name.to_string())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color));
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK.mix(0.3))
                .position(SeriesLabelPosition::UpperRight)
                .draw()
                .map_err(|e| e.to_string())?;
        }};
    }
    if log {
        draw!(
            builder.build_cartesian_2d(0.0..t_end, ((lo / 2.0)..(hi * 2.0)).log_scale()),
            &|v: &f64| format!("{v:.0e}")
        );
    } else {
        draw!(
            builder.build_cartesian_2d(0.0..t_end, (lo - pad)..(hi + pad)),
            &|v: &f64| format!("{:.4}", v)
                .trim_end_matches('0')
                .trim_end_matches('.')
                .to_string()
        );
    }
    Ok(())
}
