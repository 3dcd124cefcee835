//! Adaptive horizons as the thesis shows them (Figures 6.4–6.7, 6.12–6.15):
//! four panels per column (nominal, with uncertainty), every run overlaid —
//! the distance to the setpoint with the terminal region's radius, the
//! controls' distance to theirs, the horizon N_k and the solve time.

use super::compare::{cases_panel, series_of, Series};
use crate::control::closed_loop::{distance, LoopRun, StepRecord};
use plotters::prelude::*;

/// Whether any run chose its horizons (then the figure is this one).
pub fn any_adaptive<'a>(mut runs: impl Iterator<Item = &'a LoopRun>) -> bool {
    runs.any(|r| r.records.iter().any(|s| s.adaptive.is_some()))
}

/// The figure, a column per entry of `columns` (its title and its runs by
/// case name).
pub fn plot(columns: &[(&str, Vec<(&str, &LoopRun)>)], path: &str) -> Result<(), String> {
    if columns.iter().all(|(_, runs)| runs.is_empty()) {
        return Err("no finished run to plot".into());
    }
    // Realtime runs: a fifth row, the delay and each step's mode.
    fn realtime<'r>(runs: &[(&str, &'r LoopRun)]) -> Option<&'r LoopRun> {
        runs.iter()
            .find(|(_, r)| r.records.iter().any(|s| s.realtime.is_some()))
            .map(|(_, r)| *r)
    }
    let rows = if columns.iter().any(|(_, runs)| realtime(runs).is_some()) {
        5
    } else {
        4
    };
    let root = SVGBackend::new(path, (700 * columns.len() as u32, rows * 300)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let panels = root.split_evenly((rows as usize, columns.len()));
    for (c, (title, runs)) in columns.iter().enumerate() {
        let at = |r: usize| &panels[r * columns.len() + c];
        let series = |value: &dyn Fn(&StepRecord) -> f64| series_of(runs, value);
        // The record's distance is |x − x_ss|².
        let mut states = series(&|r| r.distance.sqrt().max(1e-12));
        // The radius of X_f in force (from the first adaptive run, or the
        // terminal region of none: then no line).
        if let Some((_, run)) = runs
            .iter()
            .find(|(_, r)| r.records.iter().any(|s| s.adaptive.is_some()))
        {
            states.push(Series {
                name: "X_f radius",
                points: run
                    .records
                    .iter()
                    .filter_map(|r| Some((r.time, r.adaptive.as_ref()?.region_radius.max(1e-12))))
                    .collect(),
            });
        }
        cases_panel(at(0), &format!("{title}: |x - x_ss|"), &states, true)?;
        let controls = series(&|r| distance(&r.u, &r.setpoint_u));
        cases_panel(at(1), &format!("{title}: |u - u_ss|"), &controls, false)?;
        let horizons = series(&|r| r.horizon as f64);
        cases_panel(at(2), &format!("{title}: horizon N_k"), &horizons, false)?;
        let seconds = series(&|r| r.solve_seconds.max(1e-9));
        cases_panel(at(3), &format!("{title}: solve time [s]"), &seconds, true)?;
        if let Some(run) = realtime(runs) {
            let times: Vec<f64> = run.records.iter().map(|r| r.time).collect();
            super::closed_loop::realtime_panel(at(4), run, &times)?;
        }
    }
    root.present().map_err(|e| e.to_string())?;
    Ok(())
}
