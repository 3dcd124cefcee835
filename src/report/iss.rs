//! ISS bounds as people read them: the samples as CSV (written as they are
//! solved, read back to resume, merge shards or fit again), the analysis as
//! JSON and text, and the thesis's figures: V_N against |x| with α1 and α2
//! (Figure 3.3), the local slopes with l_V (Figure 3.4), and |x_k − x_ss|
//! with β and γ per ε1 (Figures 3.1, 3.2, 3.5).

use super::samples::SampleMeta;
use crate::control::iss::{BoundRow, Fits, IssSample, PowerLaw, SampleFits};
use crate::solve::Status;
use plotters::prelude::*;
use std::fmt::Write;

/// The CSV's first two lines: the set, then the columns.
pub fn samples_header(meta: &SampleMeta, states: &[String]) -> String {
    let mut columns = "index,status,iterations,V_N,l_0".to_string();
    for s in states {
        let _ = write!(columns, ",{}", super::csv_field(s));
    }
    format!("{}\n{columns}\n", meta.line())
}

/// One sample's line (numbers as their shortest round-trip decimals, so
/// that a file read back gives the same doubles).
pub fn sample_row(s: &IssSample) -> String {
    let mut out = format!(
        "{},{},{},{},{}",
        s.index,
        s.status.name(),
        s.iterations,
        s.value,
        s.first_stage
    );
    for x in &s.x {
        let _ = write!(out, ",{x}");
    }
    out.push('\n');
    out
}

/// A samples file of `nmpcc iss`: its set and its complete sample lines.
pub fn read_samples(text: &str, path: &str) -> Result<(SampleMeta, Vec<IssSample>), String> {
    super::samples::read(text, path, "iss", parse_row)
}

fn parse_row(line: &str) -> Option<IssSample> {
    let f: Vec<&str> = line.split(',').collect();
    if f.len() < 5 {
        return None;
    }
    Some(IssSample {
        index: f[0].parse().ok()?,
        status: Status::from_name(f[1])?,
        iterations: f[2].parse().ok()?,
        value: f[3].parse().ok()?,
        first_stage: f[4].parse().ok()?,
        x: f[5..]
            .iter()
            .map(|v| v.parse().ok())
            .collect::<Option<Vec<f64>>>()?,
    })
}

/// The text `nmpcc iss` prints.
pub fn text(fits: &Fits, sample_fits: Option<&SampleFits>, rows: &[BoundRow]) -> String {
    let mut out = String::new();
    if let Some(sf) = sample_fits {
        let _ = writeln!(
            out,
            "samples: {} solved ({} used), {} failed; |x - x_ss| up to {:.4}",
            sf.solved, sf.used, sf.failed, sf.r_max
        );
    }
    let law = |name: &str, a: &PowerLaw| format!("{name}(s) = {:.4} s^{:.4}", a.n, a.mu);
    let _ = writeln!(out, "{}", law("alpha1", &fits.alpha1));
    let _ = writeln!(out, "{}", law("alpha2", &fits.alpha2));
    let _ = writeln!(out, "{}", law("alpha3", &fits.alpha3));
    if let Some(l) = fits.slope {
        let _ = writeln!(out, "l_V(r) = {:.4} r + {:.4}", l.c, l.t);
    }
    for r in rows {
        let sigma = format!("{:?}", r.sigma).to_lowercase();
        match (r.gamma, &r.error) {
            (Some(g), _) => {
                let k0 =
                    r.k0.map_or("beyond the curve".to_string(), |k| k.to_string());
                let _ = writeln!(
                    out,
                    "eps1 = {}, sigma {sigma}: gamma = {:.4} (r* = {:.4}, b = {:.4}), beta(|x0|, 0) = {:.4}, k_0 = {k0}",
                    r.eps1,
                    g,
                    r.r_star.unwrap_or(f64::NAN),
                    r.b.unwrap_or(f64::NAN),
                    r.beta.first().copied().unwrap_or(f64::NAN),
                );
            }
            (None, Some(e)) => {
                let _ = writeln!(out, "eps1 = {}, sigma {sigma}: {e}", r.eps1);
            }
            (None, None) => {}
        }
    }
    out
}

/// Figure 3.3: V_N against |x − x_ss| for every used sample, with α1 and α2
/// (log–log axes).
pub fn plot_values(
    points: &[(f64, f64)],
    fits: &Fits,
    title: &str,
    path: &str,
) -> Result<(), String> {
    let lines = [
        ("alpha1", fits.alpha1, RED),
        ("alpha2", fits.alpha2, RGBColor(0, 150, 0)),
    ];
    log_scatter(
        points,
        title,
        ("|x - x_ss|", "V_N(x)"),
        path,
        |chart, (x0, x1)| {
            for (name, law, color) in lines {
                let curve: Vec<(f64, f64)> = (0..=100)
                    .map(|i| x0 * (x1 / x0).powf(i as f64 / 100.0))
                    .map(|r| (r, law.at(r)))
                    .collect();
                chart
                    .draw_series(LineSeries::new(curve, color.stroke_width(2)))
                    .map_err(|e| e.to_string())?
                    .label(format!("{name}(s) = {:.3} s^{:.3}", law.n, law.mu))
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color));
            }
            Ok(())
        },
    )
}

/// Figure 3.4: the local slopes of V_N with the bound l_V(r) = c r + t.
pub fn plot_slopes(
    slopes: &[(f64, f64)],
    fits: &Fits,
    title: &str,
    path: &str,
) -> Result<(), String> {
    let slope = fits.slope.ok_or("no slope bound to plot")?;
    log_scatter(
        slopes,
        title,
        ("|x - x_ss|", "local slope of V_N"),
        path,
        |chart, (x0, x1)| {
            let curve: Vec<(f64, f64)> = (0..=100)
                .map(|i| x0 * (x1 / x0).powf(i as f64 / 100.0))
                .map(|r| (r, slope.at(r)))
                .collect();
            chart
                .draw_series(LineSeries::new(curve, RED.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label(format!("l_V(r) = {:.3} r + {:.3}", slope.c, slope.t))
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], RED));
            Ok(())
        },
    )
}

/// A tick label of a log axis: three significant digits.
fn tick(v: f64) -> String {
    if v != 0.0 && (v.abs() < 1e-3 || v.abs() >= 1e4) {
        format!("{v:.1e}")
    } else {
        let text = format!(
            "{:.*}",
            (2 - v.abs().log10().floor() as i32).max(0) as usize,
            v
        );
        match text.contains('.') {
            true => text.trim_end_matches('0').trim_end_matches('.').to_string(),
            false => text,
        }
    }
}

type LogChart<'a, 'b> = ChartContext<
    'a,
    SVGBackend<'b>,
    Cartesian2d<
        plotters::coord::combinators::LogCoord<f64>,
        plotters::coord::combinators::LogCoord<f64>,
    >,
>;

/// A log–log scatter of `points` (positive ones) and whatever `more` draws
/// over the points' x range.
fn log_scatter(
    points: &[(f64, f64)],
    title: &str,
    (x_desc, y_desc): (&str, &str),
    path: &str,
    more: impl FnOnce(&mut LogChart<'_, '_>, (f64, f64)) -> Result<(), String>,
) -> Result<(), String> {
    let pts: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|(x, y)| *x > 0.0 && *y > 0.0 && x.is_finite() && y.is_finite())
        .collect();
    let range = |f: fn(&(f64, f64)) -> f64| {
        pts.iter()
            .map(f)
            .fold((f64::INFINITY, 0.0f64), |(a, b), v| (a.min(v), b.max(v)))
    };
    let (x0, x1) = range(|p| p.0);
    let (y0, y1) = range(|p| p.1);
    if !x0.is_finite() {
        return Err("no samples to plot".into());
    }
    let root = SVGBackend::new(path, (900, 650)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(
            (x0 * 0.9..x1 * 1.1).log_scale(),
            (y0 * 0.5..y1 * 2.0).log_scale(),
        )
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()
        .map_err(|e| e.to_string())?;
    chart
        .draw_series(
            pts.iter()
                .map(|&p| Circle::new(p, 1, BLUE.mix(0.3).filled())),
        )
        .map_err(|e| e.to_string())?
        .label(format!("{} samples", pts.len()))
        .legend(|(x, y)| Circle::new((x + 8, y), 3, BLUE.filled()));
    more(&mut chart, (x0, x1))?;
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK.mix(0.3))
        .position(SeriesLabelPosition::UpperLeft)
        .draw()
        .map_err(|e| e.to_string())?;
    root.present().map_err(|e| e.to_string())
}

/// Figures 3.1, 3.2, 3.5: β(|x_0|, k) and γ for each ε1 (of one σ form),
/// and a closed loop's |x_k − x_ss| where one was run (log y axis).
pub fn plot_bounds(
    rows: &[BoundRow],
    trajectory: Option<&[f64]>,
    title: &str,
    path: &str,
) -> Result<(), String> {
    let steps = rows
        .iter()
        .map(|r| r.beta.len())
        .chain(trajectory.map(<[f64]>::len))
        .max()
        .unwrap_or(1)
        .max(2);
    let values = rows
        .iter()
        .flat_map(|r| r.beta.iter().copied().chain(r.gamma))
        .chain(trajectory.into_iter().flatten().copied())
        .filter(|v| *v > 0.0 && v.is_finite());
    let (lo, hi) = values.fold((f64::INFINITY, 0.0f64), |(a, b), v| (a.min(v), b.max(v)));
    if !lo.is_finite() {
        return Err("nothing to plot: no bound came out".into());
    }
    let root = SVGBackend::new(path, (900, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0f64..(steps - 1) as f64, (lo * 0.5..hi * 2.0).log_scale())
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc("step k")
        .y_desc("|x_k - x_ss|")
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| tick(*v))
        .draw()
        .map_err(|e| e.to_string())?;
    if let Some(t) = trajectory {
        let line: Vec<(f64, f64)> = t
            .iter()
            .enumerate()
            .filter(|(_, v)| **v > 0.0)
            .map(|(k, v)| (k as f64, *v))
            .collect();
        chart
            .draw_series(LineSeries::new(line, BLACK.stroke_width(2)))
            .map_err(|e| e.to_string())?
            .label("closed loop")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLACK));
    }
    for (i, r) in rows.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        let beta: Vec<(f64, f64)> = r
            .beta
            .iter()
            .enumerate()
            .filter(|(_, v)| **v > 0.0)
            .map(|(k, v)| (k as f64, *v))
            .collect();
        chart
            .draw_series(LineSeries::new(beta, color.stroke_width(2)))
            .map_err(|e| e.to_string())?
            .label(format!("beta, eps1 = {}", r.eps1))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color));
        if let Some(g) = r.gamma.filter(|g| *g > 0.0) {
            let dashed = DashedLineSeries::new(
                [(0.0, g), ((steps - 1) as f64, g)],
                6,
                4,
                color.stroke_width(1),
            );
            chart
                .draw_series(dashed)
                .map_err(|e| e.to_string())?
                .label(format!("gamma = {g:.4}, eps1 = {}", r.eps1))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color));
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK.mix(0.3))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(|e| e.to_string())?;
    root.present().map_err(|e| e.to_string())
}
