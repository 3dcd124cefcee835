//! The nonlinearity bound as a figure: ln|phi| against ln|x - x_ss| for every
//! sampled state, with the fitted line ln M + q ln|x| (thesis Figures 4.1, 4.10).
//! And the linearization behind it, as JSON (`terminal --linearization`).

use super::samples::SampleMeta;
use crate::control::terminal::{RegionSample, TerminalRegion};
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
/// `nmpcc lqr --json`: the linearization (as [`linearization_json`]), the
/// weights' eigenvalue bounds, K, P, A_K = A − BK and its spectral radius and
/// largest singular value.
pub fn lqr_json(
    model: &Model,
    setpoint: &[f64],
    step: f64,
    lq: &crate::control::terminal::Lqr,
) -> serde_json::Value {
    let mut v = linearization_json(model, setpoint, step, &lq.a, &lq.b);
    v["K"] = rows(&lq.k).into();
    v["P"] = rows(&lq.p).into();
    v["A_K"] = rows(&lq.a_k).into();
    v["spectral_radius_AK"] = lq.spectral_radius_ak.into();
    v["sigma_max_AK"] = lq.sigma_max_ak.into();
    v["lambda_max_W"] = lq.lambda_max_w.into();
    v["lambda_min_W"] = lq.lambda_min_w.into();
    v
}

/// `nmpcc lqr` as text: each matrix with its rows and columns named.
pub fn lqr_text(model: &Model, lq: &crate::control::terminal::Lqr) -> String {
    let states: Vec<String> = model
        .vars_of(VarKind::State)
        .map(|(_, v)| v.name.clone())
        .collect();
    let controls: Vec<String> = model
        .vars_of(VarKind::Control)
        .map(|(_, v)| v.name.clone())
        .collect();
    let mut out = String::new();
    for (title, m, row_names, col_names) in [
        ("A = dx+/dx", &lq.a, &states, &states),
        ("B = dx+/du", &lq.b, &states, &controls),
        ("K (u = u_ss - K (x - x_ss))", &lq.k, &controls, &states),
        (
            "P (terminal cost (x - x_ss)'P(x - x_ss))",
            &lq.p,
            &states,
            &states,
        ),
        ("A_K = A - BK", &lq.a_k, &states, &states),
    ] {
        out.push_str(&matrix_text(title, m, row_names, col_names));
    }
    out.push_str(&format!(
        "spectral radius of A_K: {}\nlargest singular value of A_K (sigma of eq. 4.16): {}\nlambda_max(W): {}, lambda_min(W): {}\n",
        super::number(lq.spectral_radius_ak),
        super::number(lq.sigma_max_ak),
        super::number(lq.lambda_max_w),
        super::number(lq.lambda_min_w)
    ));
    out
}

fn matrix_text(title: &str, m: &DMatrix<f64>, rows: &[String], cols: &[String]) -> String {
    let width = rows.iter().map(|r| r.len()).max().unwrap_or(0);
    let mut out = format!("{title}:\n{:width$}", "");
    for c in cols {
        out.push_str(&format!(" {c:>16}"));
    }
    out.push('\n');
    for (i, r) in rows.iter().enumerate() {
        out.push_str(&format!("{r:width$}"));
        for j in 0..m.ncols() {
            out.push_str(&format!(" {:>16}", format!("{:.9e}", m[(i, j)])));
        }
        out.push('\n');
    }
    out.push('\n');
    out
}

/// A matrix as JSON's list of rows.
pub fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect())
        .collect()
}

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

/// `nmpcc terminal --json`: the region with K and P, and the regions along
/// the setpoint schedule if it has more than one setpoint.
pub fn region_json(
    region: &TerminalRegion,
    later: &[(usize, TerminalRegion)],
) -> Result<serde_json::Value, String> {
    let mut v = serde_json::to_value(region).map_err(|e| e.to_string())?;
    v["K"] = rows(&region.k).into();
    v["P"] = rows(&region.p).into();
    if !later.is_empty() {
        let mut all = vec![serde_json::json!({"at": 0, "region": region})];
        all.extend(
            later
                .iter()
                .map(|(at, r)| serde_json::json!({"at": at, "region": r})),
        );
        v["schedule"] = serde_json::Value::Array(all);
    }
    Ok(v)
}

/// `nmpcc terminal`'s table: the bound (`origin` says where it came from),
/// then one row per setpoint of the schedule.
pub fn region_text(
    region: &TerminalRegion,
    later: &[(usize, TerminalRegion)],
    origin: &str,
) -> String {
    use std::fmt::Write;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "nonlinearity bound: M = {:.6e} (ln M = {:.4}), q = {:.4} {origin}",
        region.m,
        region.m.ln(),
        region.q,
    );
    let _ = writeln!(
        out,
        "{:>5}  {:>12}  {:>12}  {:>12}  {:>12}  {:>12}  {:>12}  {:>12}  c_u set by",
        "step",
        "sigma_max_AK",
        "spectral_AK",
        "lambda_max_W",
        "lambda_min_W",
        "c_f",
        "c_u",
        "radius"
    );
    for (at, r) in std::iter::once((0, region)).chain(later.iter().map(|(a, r)| (*a, r))) {
        let _ = writeln!(
            out,
            "{at:>5}  {:>12.6}  {:>12.6}  {:>12.6}  {:>12.6}  {:>12.6e}  {:>12.6e}  {:>12.6e}  {}",
            r.sigma_max_ak,
            r.spectral_radius_ak,
            r.lambda_max_w,
            r.lambda_min_w,
            r.c_f,
            r.c_u,
            r.radius,
            r.c_u_control.as_deref().unwrap_or("-")
        );
    }
    let _ = writeln!(
        out,
        "(c_f from eq. 4.16 with the {} of A_K)",
        region.sigma_rule.replace('_', " ")
    );
    out
}

/// The samples file of `nmpcc terminal --out`: the set, then
/// `index,ln_r,ln_phi` per one-step simulation (empty where it failed).
pub fn samples_header(meta: &SampleMeta) -> String {
    format!("{}\nindex,ln_r,ln_phi\n", meta.line())
}

/// One sample's line (shortest round-trip decimals).
pub fn sample_row(s: &RegionSample) -> String {
    match s.point {
        Some((l, y)) => format!("{},{l},{y}\n", s.index),
        None => format!("{},,\n", s.index),
    }
}

/// A samples file of `nmpcc terminal`: its set and its complete lines.
pub fn read_samples(text: &str, path: &str) -> Result<(SampleMeta, Vec<RegionSample>), String> {
    super::samples::read(text, path, "terminal", |line| {
        let f: Vec<&str> = line.split(',').collect();
        let index = f.first()?.parse().ok()?;
        let point = match (f.get(1)?, f.get(2)?) {
            (&"", &"") => None,
            (l, y) => Some((l.parse().ok()?, y.parse().ok()?)),
        };
        Some(RegionSample { index, point })
    })
}
