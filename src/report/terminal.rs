//! The nonlinearity bound as a figure: ln|phi| against ln|x - x_ss| for every
//! sampled state, with the fitted line ln M + q ln|x| (thesis Figures 4.1, 4.10).
//! And the linearization behind it, as JSON (`terminal --linearization`).

use crate::control::terminal::TerminalRegion;
use crate::model::{Model, VarKind};
use nalgebra::DMatrix;
use plotters::prelude::*;

pub fn bound_plot(region: &TerminalRegion, title: &str, path: &str) -> Result<(), String> {
    let root = SVGBackend::new(path, (900, 650)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let pts = &region.points;
    let fold = |f: fn(&(f64, f64)) -> f64| {
        pts.iter()
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            })
    };
    let (x0, x1) = fold(|p| p.0);
    let (y0, y1) = fold(|p| p.1);
    if !(x0.is_finite() && y0.is_finite()) {
        return Err("no samples to plot".into());
    }
    let ln_m = region.m.ln();
    let line_y = |x: f64| ln_m + region.q * x;
    let (y0, y1) = (y0.min(line_y(x0)), y1.max(line_y(x1)));
    let pad = |a: f64, b: f64| 0.05 * (b - a).max(1e-9);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(
            (x0 - pad(x0, x1))..(x1 + pad(x0, x1)),
            (y0 - pad(y0, y1))..(y1 + pad(y0, y1)),
        )
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc("ln |x - x_ss|")
        .y_desc("ln |phi(x)|")
        .draw()
        .map_err(|e| e.to_string())?;
    chart
        .draw_series(
            pts.iter()
                .map(|&(x, y)| Circle::new((x, y), 1, BLUE.mix(0.4).filled())),
        )
        .map_err(|e| e.to_string())?
        .label(format!(
            "{} one-step simulations under the LQR law",
            pts.len()
        ))
        .legend(|(x, y)| Circle::new((x + 8, y), 3, BLUE.filled()));
    chart
        .draw_series(LineSeries::new(
            [(x0, line_y(x0)), (x1, line_y(x1))],
            RED.stroke_width(2),
        ))
        .map_err(|e| e.to_string())?
        .label(format!(
            "bound: ln M = {:.3}, q = {:.3} (M = {:.4})",
            ln_m, region.q, region.m
        ))
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], RED));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK.mix(0.3))
        .position(SeriesLabelPosition::UpperLeft)
        .draw()
        .map_err(|e| e.to_string())?;
    root.present().map_err(|e| e.to_string())?;
    Ok(())
}

/// The one-step map's Jacobians at a setpoint as JSON, rows as lists, with
/// the names that index them: for users who analyse the linear model
/// elsewhere (controllability, observers, their own LQR).
pub fn linearization_json(
    model: &Model,
    setpoint: &[f64],
    step: f64,
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
) -> serde_json::Value {
    let of_kind = |kind: VarKind| -> (Vec<String>, Vec<f64>) {
        model
            .vars_of(kind)
            .map(|(v, var)| (var.name.clone(), setpoint[v.index()]))
            .unzip()
    };
    let rows = |m: &DMatrix<f64>| -> Vec<Vec<f64>> {
        (0..m.nrows())
            .map(|i| m.row(i).iter().copied().collect())
            .collect()
    };
    let (states, x_ss) = of_kind(VarKind::State);
    let (controls, u_ss) = of_kind(VarKind::Control);
    serde_json::json!({
        "step": step,
        "states": states,
        "controls": controls,
        "x_ss": x_ss,
        "u_ss": u_ss,
        "A": rows(a),
        "B": rows(b),
    })
}
