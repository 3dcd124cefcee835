//! ISS bounds of an NMPC closed loop (thesis 3.4): from power-law bounds of
//! the value function, α1(|x|) ≤ V_N(x) ≤ α2(|x|), of the first stage cost,
//! α3(|x|) ≤ l(x, u_0), and of V_N's local slope, l_V(r) = c r + t, the class-K
//! bound γ(w̄) of the noise's effect and the class-KL bound β(|x_0|, k) of the
//! approach, with k_0 where β enters the ball of radius γ (3.11).
//!
//! The thesis reduces its auxiliary problem (3.13) to one scalar inequality
//! (3.23d), h(r) = ε1·α̂4(α1(r)) − σ(r, w̄) ≥ 0 for all r ≥ r*, solved here as
//! the thesis's 3.4.5 says: the largest root of h on (0, r_max] (checked on a
//! grid from there to r_max). β iterates g(v) = v − (1 − ε1)·α̂4(v) in the
//! value-function space (`BetaForm::ValueSpace`, what the derivation
//! supports); the printed (3.16d) iterates α1⁻¹∘g∘α2 on |x| instead
//! (`BetaForm::Printed`), which grows on the CSTR of 3.5.2 (a spec finding).
//!
//! Everything here is arithmetic on the fitted parameters: the fits come from
//! `fit_power_laws` and `fit_slope_bound` (LPs, as the terminal region's
//! bound) or from the caller, so that the formulas can be checked apart from
//! the sampling.

use serde::Serialize;

mod samples;
pub use samples::{quadratic_alpha3, IssSample, Sampler, StateBox};

/// α(s) = n·s^mu.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PowerLaw {
    #[serde(rename = "N")]
    pub n: f64,
    pub mu: f64,
}

impl PowerLaw {
    pub fn at(&self, s: f64) -> f64 {
        self.n * s.max(0.0).powf(self.mu)
    }

    /// α⁻¹(v).
    pub fn inverse(&self, v: f64) -> f64 {
        (v.max(0.0) / self.n).powf(1.0 / self.mu)
    }
}

/// The local slope bound l_V(r) = c·r + t of |dV_N/d|x|| (guaranteed σ).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SlopeBound {
    pub c: f64,
    pub t: f64,
}

impl SlopeBound {
    pub fn at(&self, r: f64) -> f64 {
        self.c * r + self.t
    }
}

/// The fitted (or given) comparison functions of one NMPC.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Fits {
    pub alpha1: PowerLaw,
    pub alpha2: PowerLaw,
    pub alpha3: PowerLaw,
    /// Needed for the guaranteed σ only.
    pub slope: Option<SlopeBound>,
}

/// The two forms of the uncertain term σ (thesis 3.4.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Sigma {
    /// σ(r, w̄) = l_V(r)·l_w·w̄: a bound.
    Guaranteed,
    /// σ(w̄) = α2(l_w·w̄) (3.21e): assumes the deviation after control is
    /// mostly noise; not a strict bound.
    Approximate,
}

/// How β iterates (see the module's note).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BetaForm {
    ValueSpace,
    Printed,
}

/// α̂4, the K∞ minorant of α4 = α3∘α2⁻¹ = θ s^B with id − α̂4 ∈ K∞
/// ((3.17)–(3.19)), for ε2 ∈ (0, 1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Alpha4Hat {
    pub theta: f64,
    #[serde(rename = "B")]
    pub b: f64,
    pub eps2: f64,
}

impl Alpha4Hat {
    pub fn new(fits: &Fits, eps2: f64) -> Alpha4Hat {
        let (a2, a3) = (fits.alpha2, fits.alpha3);
        Alpha4Hat {
            theta: a3.n * a2.n.powf(-a3.mu / a2.mu),
            b: a3.mu / a2.mu,
            eps2,
        }
    }

    /// Where the pieces of α̂4 meet (none for B = 1).
    pub fn switch(&self) -> Option<f64> {
        let (theta, b, eps2) = (self.theta, self.b, self.eps2);
        if b < 1.0 {
            Some((eps2 / theta).powf(1.0 / (b - 1.0)))
        } else if b > 1.0 {
            Some((1.0 / (b * theta)).powf(1.0 / (b - 1.0)))
        } else {
            None
        }
    }

    pub fn at(&self, s: f64) -> f64 {
        let (theta, b, eps2) = (self.theta, self.b, self.eps2);
        let s = s.max(0.0);
        match self.switch() {
            None => eps2 * theta * s,
            Some(s0) if b < 1.0 => {
                if s < s0 {
                    eps2 * s
                } else {
                    theta * s.powf(b)
                }
            }
            Some(s1) => {
                if s < s1 {
                    theta * s.powf(b)
                } else {
                    eps2 * s + theta * s1.powf(b) - eps2 * s1
                }
            }
        }
    }
}

/// What the bound needs besides the fits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundSettings {
    pub eps1: f64,
    pub eps2: f64,
    /// The noise bound ||w|| and the Lipschitz constant of f in w.
    pub w_bar: f64,
    pub l_w: f64,
    pub sigma: Sigma,
    /// The largest |x − x_ss| the fits hold on (the sampled region's).
    pub r_max: f64,
}

/// γ and the set D = {V ≤ b} it comes from, for one ε1 and σ.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Gamma {
    pub eps1: f64,
    pub sigma: Sigma,
    /// The smallest r from which h(r) ≥ 0 up to r_max.
    pub r_star: f64,
    pub b: f64,
    pub gamma: f64,
}

/// The uncertain term at |x| = r.
pub fn sigma(fits: &Fits, s: &BoundSettings, r: f64) -> Result<f64, String> {
    let noise = s.l_w * s.w_bar;
    match s.sigma {
        Sigma::Approximate => Ok(fits.alpha2.at(noise)),
        Sigma::Guaranteed => {
            let slope = fits.slope.ok_or(
                "the guaranteed σ needs the slope bound l_V(r) = c r + t (fitted from samples, or given)",
            )?;
            Ok(slope.at(r) * noise)
        }
    }
}

/// h(r) of (3.23d).
fn h(fits: &Fits, a4: &Alpha4Hat, s: &BoundSettings, r: f64) -> Result<f64, String> {
    Ok(s.eps1 * a4.at(fits.alpha1.at(r)) - sigma(fits, s, r)?)
}

/// Points of the grid that checks h: log-spaced from r_max·1e-12 to r_max.
const GRID: usize = 20_000;

/// γ(w̄) for one ε1 and σ form: r* (the largest root of h on (0, r_max],
/// checked on a grid above it), b = α2(r*), γ = α1⁻¹(b). An error if h < 0
/// at r_max: no ISS bound on this region.
pub fn gamma(fits: &Fits, s: &BoundSettings) -> Result<Gamma, String> {
    if !(s.eps1 > 0.0 && s.eps1 < 1.0) {
        return Err(format!("ε1 must lie in (0, 1), not {}", s.eps1));
    }
    if !(s.eps2 > 0.0 && s.eps2 < 1.0) {
        return Err(format!("ε2 must lie in (0, 1), not {}", s.eps2));
    }
    if !(s.r_max > 0.0 && s.r_max.is_finite()) {
        return Err(format!("the region's radius must be > 0, not {}", s.r_max));
    }
    let a4 = Alpha4Hat::new(fits, s.eps2);
    let at = |r: f64| h(fits, &a4, s, r);
    if at(s.r_max)? < 0.0 {
        return Err(format!(
            "no ISS bound on this region: h(r) = ε1·α̂4(α1(r)) − σ(r, w̄) is negative at the region's radius {:.4e} (ε1 = {}, σ {:?}); the noise is too large for the decrease V_N guarantees there, or the region too small",
            s.r_max, s.eps1, s.sigma
        ));
    }
    // The grid from the top down: the first point with h < 0 brackets the root.
    let lo = s.r_max * 1e-12;
    let ratio = (s.r_max / lo).powf(1.0 / (GRID - 1) as f64);
    let mut above = s.r_max;
    let mut below = None;
    for i in (0..GRID - 1).rev() {
        let r = lo * ratio.powi(i as i32);
        if at(r)? < 0.0 {
            below = Some(r);
            break;
        }
        above = r;
    }
    let r_star = match below {
        None => 0.0,
        Some(mut a) => {
            let mut b = above;
            for _ in 0..200 {
                let mid = 0.5 * (a + b);
                if at(mid)? < 0.0 {
                    a = mid;
                } else {
                    b = mid;
                }
                if b - a <= 1e-15 * b {
                    break;
                }
            }
            b
        }
    };
    let b = fits.alpha2.at(r_star);
    Ok(Gamma {
        eps1: s.eps1,
        sigma: s.sigma,
        r_star,
        b,
        gamma: fits.alpha1.inverse(b),
    })
}

/// β(|x_0|, k) for k = 0..=steps, and k_0 = the first k with β ≤ γ (None
/// if it never comes within `steps`).
pub fn beta(
    fits: &Fits,
    eps1: f64,
    eps2: f64,
    x0: f64,
    steps: usize,
    form: BetaForm,
    gamma: f64,
) -> (Vec<f64>, Option<usize>) {
    let a4 = Alpha4Hat::new(fits, eps2);
    let g = |v: f64| (v - (1.0 - eps1) * a4.at(v)).max(0.0);
    let mut out = Vec::with_capacity(steps + 1);
    match form {
        BetaForm::ValueSpace => {
            let mut v = fits.alpha2.at(x0);
            for _ in 0..=steps {
                out.push(fits.alpha1.inverse(v));
                v = g(v);
            }
        }
        BetaForm::Printed => {
            let mut s = x0;
            out.push(s);
            for _ in 0..steps {
                s = fits.alpha1.inverse(g(fits.alpha2.at(s)));
                out.push(s);
            }
        }
    }
    let k0 = out.iter().position(|&b| b <= gamma);
    (out, k0)
}

/// α1 and α2 of (3.12a) fitted to samples (ln|x − x_ss|, ln V_N): the
/// tightest valid lower and upper lines in log–log space (least summed gap,
/// every sample on the right side), with μ1 ≥ μ2 so that α1 ≤ α2 near 0.
/// Also the indices of the samples each line touches (the binding ones).
pub fn fit_value_bounds(points: &[(f64, f64)]) -> Result<ValueFit, String> {
    use super::lp::{minimize, Row};
    if points.len() < 2 {
        return Err("the fits need at least two solved samples".into());
    }
    let n = points.len() as f64;
    let mean_l = points.iter().map(|p| p.0).sum::<f64>() / n;
    // Variables: ln N1, μ1, ln N2, μ2. Per sample: the lower line below it,
    // the upper line above it.
    let mut rows = Vec::with_capacity(2 * points.len() + 2);
    for &(l, y) in points {
        rows.push(Row {
            a: vec![(0, 1.0), (1, l)],
            b: y,
        });
        rows.push(Row {
            a: vec![(2, -1.0), (3, -l)],
            b: -y,
        });
    }
    rows.push(Row {
        a: vec![(1, -1.0), (3, 1.0)],
        b: 0.0,
    });
    rows.push(Row {
        a: vec![(3, -1.0)],
        b: -MU_MIN,
    });
    // Σ(upper − y) + Σ(y − lower), per sample.
    let x = minimize(&[-1.0, -mean_l, 1.0, mean_l], &rows)
        .map_err(|e| format!("the fit of α1 and α2: {e}"))?;
    let (mut ln_n1, mu1, mut ln_n2, mu2) = (x[0], x[1], x[2], x[3]);
    // The LP holds to a tolerance: move each line so that every sample is on its side.
    ln_n1 -= points
        .iter()
        .map(|&(l, y)| ln_n1 + mu1 * l - y)
        .fold(0.0f64, f64::max);
    ln_n2 += points
        .iter()
        .map(|&(l, y)| y - ln_n2 - mu2 * l)
        .fold(0.0f64, f64::max);
    let touching = |f: &dyn Fn(f64, f64) -> f64| -> Vec<usize> {
        (0..points.len())
            .filter(|&j| f(points[j].0, points[j].1).abs() <= 1e-6)
            .collect()
    };
    Ok(ValueFit {
        alpha1: PowerLaw {
            n: ln_n1.exp(),
            mu: mu1,
        },
        alpha2: PowerLaw {
            n: ln_n2.exp(),
            mu: mu2,
        },
        binding1: touching(&|l, y| y - ln_n1 - mu1 * l),
        binding2: touching(&|l, y| ln_n2 + mu2 * l - y),
    })
}

/// Smallest exponent a power-law fit may take (K functions need μ > 0).
const MU_MIN: f64 = 1e-3;

/// α1 and α2 and the samples (their positions in the fitted points) on
/// each line.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ValueFit {
    pub alpha1: PowerLaw,
    pub alpha2: PowerLaw,
    pub binding1: Vec<usize>,
    pub binding2: Vec<usize>,
}

/// α3 fitted to samples (ln|x − x_ss|, ln l(x, u_0)): the tightest valid
/// lower line in log–log space.
pub fn fit_lower(points: &[(f64, f64)]) -> Result<PowerLaw, String> {
    use super::lp::{minimize, Row};
    if points.len() < 2 {
        return Err("the fit of α3 needs at least two solved samples".into());
    }
    let mean_l = points.iter().map(|p| p.0).sum::<f64>() / points.len() as f64;
    let mut rows: Vec<Row> = points
        .iter()
        .map(|&(l, y)| Row {
            a: vec![(0, 1.0), (1, l)],
            b: y,
        })
        .collect();
    rows.push(Row {
        a: vec![(1, -1.0)],
        b: -MU_MIN,
    });
    let x = minimize(&[-1.0, -mean_l], &rows).map_err(|e| format!("the fit of α3: {e}"))?;
    let (mut ln_n, mu) = (x[0], x[1]);
    ln_n -= points
        .iter()
        .map(|&(l, y)| ln_n + mu * l - y)
        .fold(0.0f64, f64::max);
    Ok(PowerLaw { n: ln_n.exp(), mu })
}

/// The slope bound l_V(r) = c·r + t ≥ every local slope (r_g, slope_g), c,
/// t ≥ 0, with the least summed gap (thesis 3.5.2, Figure 3.4).
pub fn fit_slope_bound(points: &[(f64, f64)]) -> Result<SlopeBound, String> {
    use super::lp::{minimize, Row};
    if points.is_empty() {
        return Err("the slope bound needs local slopes".into());
    }
    let mean_r = points.iter().map(|p| p.0).sum::<f64>() / points.len() as f64;
    let mut rows: Vec<Row> = points
        .iter()
        .map(|&(r, slope)| Row {
            a: vec![(0, -r), (1, -1.0)],
            b: -slope,
        })
        .collect();
    rows.push(Row {
        a: vec![(0, -1.0)],
        b: 0.0,
    });
    rows.push(Row {
        a: vec![(1, -1.0)],
        b: 0.0,
    });
    let x = minimize(&[mean_r, 1.0], &rows).map_err(|e| format!("the slope bound: {e}"))?;
    let (c, mut t) = (x[0].max(0.0), x[1].max(0.0));
    t += points
        .iter()
        .map(|&(r, slope)| slope - c * r - t)
        .fold(0.0f64, f64::max);
    Ok(SlopeBound { c, t })
}

/// The local slopes of V_N (thesis 3.5.2): at each sample, the largest
/// |V(x_g) − V(x_a)| / |x_g − x_a| over its `k` nearest neighbours x_a
/// (Euclidean, in state space). Returns (|x_g − x_ss|, slope_g) per sample,
/// in the order given.
pub fn local_slopes(
    states: &[Vec<f64>],
    values: &[f64],
    center: &[f64],
    k: usize,
) -> Result<Vec<(f64, f64)>, String> {
    use kdtree::distance::squared_euclidean;
    let dims = center.len();
    let mut tree = kdtree::KdTree::with_capacity(dims.max(1), states.len().max(1));
    for (j, x) in states.iter().enumerate() {
        tree.add(x.as_slice(), j)
            .map_err(|e| format!("the neighbour search: {e:?}"))?;
    }
    let mut out = Vec::with_capacity(states.len());
    for (g, x) in states.iter().enumerate() {
        let near = tree
            .nearest(x, k + 1, &squared_euclidean)
            .map_err(|e| format!("the neighbour search: {e:?}"))?;
        let slope = near
            .iter()
            .filter(|(d2, &j)| j != g && *d2 > 0.0)
            .map(|(d2, &j)| (values[g] - values[j]).abs() / d2.sqrt())
            .fold(0.0f64, f64::max);
        out.push((super::closed_loop::distance(x, center), slope));
    }
    Ok(out)
}

/// What the bounds are computed for, besides the fits.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    pub eps1: Vec<f64>,
    pub eps2: f64,
    pub w_bar: f64,
    pub l_w: f64,
    pub sigmas: Vec<Sigma>,
    pub beta: BetaForm,
    /// |x_0 − x_ss| of the β curve, and its length.
    pub x0: f64,
    pub steps: usize,
}

/// γ, b and β for one ε1 and σ form; `error` where there is no bound.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BoundRow {
    pub eps1: f64,
    pub sigma: Sigma,
    pub r_star: Option<f64>,
    pub b: Option<f64>,
    pub gamma: Option<f64>,
    pub k0: Option<usize>,
    pub beta: Vec<f64>,
    pub error: Option<String>,
}

/// The bounds of every ε1 and σ form from fits holding on |x| ≤ r_max.
pub fn bounds(fits: &Fits, s: &Settings, r_max: f64) -> Vec<BoundRow> {
    let mut rows = Vec::new();
    for &sigma_form in &s.sigmas {
        for &eps1 in &s.eps1 {
            let settings = BoundSettings {
                eps1,
                eps2: s.eps2,
                w_bar: s.w_bar,
                l_w: s.l_w,
                sigma: sigma_form,
                r_max,
            };
            let (beta_curve, _) = beta(fits, eps1, s.eps2, s.x0, s.steps, s.beta, f64::NAN);
            let row = match gamma(fits, &settings) {
                Ok(g) => BoundRow {
                    eps1,
                    sigma: sigma_form,
                    r_star: Some(g.r_star),
                    b: Some(g.b),
                    gamma: Some(g.gamma),
                    k0: beta_curve.iter().position(|&b| b <= g.gamma),
                    beta: beta_curve,
                    error: None,
                },
                Err(e) => BoundRow {
                    eps1,
                    sigma: sigma_form,
                    r_star: None,
                    b: None,
                    gamma: None,
                    k0: None,
                    beta: beta_curve,
                    error: Some(e),
                },
            };
            rows.push(row);
        }
    }
    rows
}

/// Fits from samples: α1, α2 (and the samples on them), α3 (fitted, or the
/// given one), the slope bound where the guaranteed σ needs it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SampleFits {
    pub fits: Fits,
    /// Sample indices (of the set) on α1's and α2's lines.
    pub binding_alpha1: Vec<usize>,
    pub binding_alpha2: Vec<usize>,
    /// Samples solved, used (V_N > 0 off the setpoint), failed.
    pub solved: usize,
    pub used: usize,
    pub failed: usize,
    /// The largest |x − x_ss| of a used sample: where the fits hold.
    pub r_max: f64,
    /// (|x − x_ss|, local slope) per used sample, for the figure.
    #[serde(skip)]
    pub slopes: Vec<(f64, f64)>,
}

/// The fits of (3.12) from solved samples around `center`. `alpha3`: the
/// given α3, or None to fit it to the first stage costs.
pub fn fit_samples(
    samples: &[IssSample],
    center: &[f64],
    alpha3: Option<PowerLaw>,
    with_slope: bool,
) -> Result<SampleFits, String> {
    let solved: Vec<&IssSample> = samples.iter().filter(|s| s.status.is_success()).collect();
    let used: Vec<&IssSample> = solved
        .iter()
        .copied()
        .filter(|s| s.value > 0.0 && super::closed_loop::distance(&s.x, center) > 0.0)
        .collect();
    let log = |s: &IssSample, y: f64| (super::closed_loop::distance(&s.x, center).ln(), y.ln());
    let points: Vec<(f64, f64)> = used.iter().map(|s| log(s, s.value)).collect();
    let value_fit = fit_value_bounds(&points)?;
    let alpha3 = match alpha3 {
        Some(a) => a,
        None => {
            let firsts: Vec<(f64, f64)> = used
                .iter()
                .filter(|s| s.first_stage > 0.0)
                .map(|s| log(s, s.first_stage))
                .collect();
            fit_lower(&firsts)?
        }
    };
    let (slope, slopes) = if with_slope {
        let states: Vec<Vec<f64>> = used.iter().map(|s| s.x.clone()).collect();
        let values: Vec<f64> = used.iter().map(|s| s.value).collect();
        let slopes = local_slopes(&states, &values, center, NEIGHBOURS)?;
        (Some(fit_slope_bound(&slopes)?), slopes)
    } else {
        (None, Vec::new())
    };
    let index_of = |positions: &[usize]| positions.iter().map(|&j| used[j].index).collect();
    Ok(SampleFits {
        fits: Fits {
            alpha1: value_fit.alpha1,
            alpha2: value_fit.alpha2,
            alpha3,
            slope,
        },
        binding_alpha1: index_of(&value_fit.binding1),
        binding_alpha2: index_of(&value_fit.binding2),
        solved: solved.len(),
        used: used.len(),
        failed: samples.len() - solved.len(),
        r_max: points.iter().map(|p| p.0.exp()).fold(0.0, f64::max),
        slopes,
    })
}

/// Neighbours of each sample in its local slope (thesis 3.5.2).
pub const NEIGHBOURS: usize = 8;

#[cfg(test)]
mod tests {
    use super::*;

    /// The scalar LQR of 3.5.1: V = 2x², l ≥ 1.11 x², l_V = 4|x|.
    fn scalar() -> Fits {
        let k = -1.0 / 3.0;
        Fits {
            alpha1: PowerLaw { n: 2.0, mu: 2.0 },
            alpha2: PowerLaw { n: 2.0, mu: 2.0 },
            alpha3: PowerLaw {
                n: 1.0 + k * k,
                mu: 2.0,
            },
            slope: Some(SlopeBound { c: 4.0, t: 0.0 }),
        }
    }

    fn settings(eps1: f64, sigma: Sigma, w_bar: f64) -> BoundSettings {
        BoundSettings {
            eps1,
            eps2: 1.0 - 1e-9,
            w_bar,
            l_w: 1.0,
            sigma,
            r_max: 1e3,
        }
    }

    #[test]
    fn the_scalar_systems_gamma_is_the_specs() {
        for (eps1, want_gamma, want_b) in
            [(0.6, 6.0, 72.0), (0.8, 4.5, 40.5), (0.999999, 3.6, 25.92)]
        {
            let g = gamma(&scalar(), &settings(eps1, Sigma::Guaranteed, 1.0)).unwrap();
            assert!(
                (g.gamma - want_gamma).abs() < 1e-5 * want_gamma,
                "{eps1}: {g:?}"
            );
            assert!((g.b - want_b).abs() < 1e-5 * want_b, "{eps1}: {g:?}");
        }
    }

    #[test]
    fn beta_has_its_closed_form_when_alpha1_equals_alpha2() {
        let fits = scalar();
        let a4 = Alpha4Hat::new(&fits, 0.999);
        assert_eq!(a4.b, 1.0);
        for form in [BetaForm::ValueSpace, BetaForm::Printed] {
            let (b, k0) = beta(&fits, 0.6, 0.999, 10.0, 20, form, 6.0);
            for (k, value) in b.iter().enumerate() {
                let closed = 10.0 * (1.0 - 0.4 * 0.999 * a4.theta).powf(k as f64 / 2.0);
                assert!((value - closed).abs() < 1e-12 * closed, "{form:?} k = {k}");
            }
            // 10·0.8819^k ≤ 6 from k = 4.07 on.
            assert_eq!(k0, Some(5));
        }
    }

    /// The thesis's fitted parameters of the ABCD CSTR (3.5.2).
    fn cstr(slope: SlopeBound) -> Fits {
        Fits {
            alpha1: PowerLaw { n: 1.4, mu: 2.2 },
            alpha2: PowerLaw { n: 2.9, mu: 1.85 },
            alpha3: PowerLaw { n: 1.0, mu: 2.0 },
            slope: Some(slope),
        }
    }

    #[test]
    fn the_cstrs_gammas_from_the_thesiss_fits_are_the_specs() {
        let fits = cstr(SlopeBound { c: 5.4, t: 0.24 });
        let a4 = Alpha4Hat::new(&fits, 0.99);
        assert!((a4.theta - 0.31631).abs() < 1e-5 && (a4.b - 1.08108).abs() < 1e-5);
        let w_bar = 0.1 * 2.00598;
        let s = |eps1, sigma, w| BoundSettings {
            r_max: 1.5 * 2.00598,
            ..settings(eps1, sigma, w)
        };
        for (eps1, want) in [(0.999999, 0.9371), (0.9, 0.9727), (0.7, 1.0631)] {
            let g = gamma(&fits, &s(eps1, Sigma::Approximate, w_bar)).unwrap();
            assert!((g.gamma - want).abs() < 5e-4, "{eps1}: {g:?}");
        }
        // Guaranteed: 2.397 with the noise's w̄, the thesis's 6.326 with 1.
        let g = gamma(&fits, &s(0.999999, Sigma::Guaranteed, w_bar)).unwrap();
        assert!((g.gamma - 2.397).abs() < 1e-3, "{g:?}");
        let wide = BoundSettings {
            r_max: 10.0,
            ..s(0.999999, Sigma::Guaranteed, 1.0)
        };
        let g = gamma(&fits, &wide).unwrap();
        assert!((g.gamma - 6.3256).abs() < 1e-3, "{g:?}");
        // That r* = 6.05 lies outside the sampled region: no bound there.
        let e = gamma(&fits, &s(0.999999, Sigma::Guaranteed, 1.0)).unwrap_err();
        assert!(e.contains("no ISS bound on this region"), "{e}");
    }

    #[test]
    fn the_value_space_beta_decays_where_the_printed_one_grows() {
        let fits = cstr(SlopeBound { c: 5.4, t: 0.24 });
        let (v, _) = beta(&fits, 0.7, 0.99, 1.00299, 30, BetaForm::ValueSpace, 0.0);
        assert!((v[0] - 1.396).abs() < 1e-3, "{}", v[0]);
        assert!((v[30] - 0.373).abs() < 2e-3, "{}", v[30]);
        let (p, _) = beta(&fits, 0.7, 0.99, 1.00299, 30, BetaForm::Printed, 0.0);
        assert!(p[30] > 5.0, "{}", p[30]);
    }

    #[test]
    fn alpha4_hat_is_continuous_at_its_switch() {
        for b_exp in [0.8, 1.2] {
            let fits = Fits {
                alpha3: PowerLaw {
                    n: 1.0,
                    mu: 2.0 * b_exp,
                },
                ..scalar()
            };
            let a4 = Alpha4Hat::new(&fits, 0.5);
            let s = a4.switch().unwrap();
            let (left, right) = (a4.at(s * (1.0 - 1e-12)), a4.at(s * (1.0 + 1e-12)));
            assert!((left - right).abs() < 1e-9 * left.abs().max(1.0), "{b_exp}");
        }
    }

    #[test]
    fn the_fits_hold_every_sample_and_find_a_power_law() {
        // V = 3 r^2 with a spread of factor e^{±0.1}: the lines must enclose them.
        let points: Vec<(f64, f64)> = (0..200)
            .map(|j| {
                let l = -3.0 + 4.0 * j as f64 / 199.0;
                (l, 3f64.ln() + 2.0 * l + 0.1 * (j as f64 * 1.7).sin())
            })
            .collect();
        let fit = fit_value_bounds(&points).unwrap();
        for &(l, y) in &points {
            let r = l.exp();
            assert!(fit.alpha1.at(r) <= y.exp() * (1.0 + 1e-12));
            assert!(fit.alpha2.at(r) >= y.exp() * (1.0 - 1e-12));
        }
        assert!(fit.alpha1.mu >= fit.alpha2.mu - 1e-9);
        assert!((fit.alpha2.mu - 2.0).abs() < 0.1 && (fit.alpha1.mu - 2.0).abs() < 0.1);
        assert!(!fit.binding1.is_empty() && !fit.binding2.is_empty());
        let a3 = fit_lower(&points).unwrap();
        assert!(points
            .iter()
            .all(|&(l, y)| a3.at(l.exp()) <= y.exp() * (1.0 + 1e-12)));
        let slopes: Vec<(f64, f64)> = (1..50)
            .map(|j| (j as f64 / 10.0, 5.4 * j as f64 / 10.0 + 0.2))
            .collect();
        let lv = fit_slope_bound(&slopes).unwrap();
        assert!(slopes.iter().all(|&(r, s)| lv.at(r) >= s - 1e-12));
        assert!(
            (lv.c - 5.4).abs() < 1e-4 && (lv.t - 0.2).abs() < 1e-4,
            "{lv:?}"
        );
    }

    #[test]
    fn local_slopes_of_a_linear_function_are_its_gradient() {
        // V = 3 x + 4 y on a grid: every neighbour's difference quotient is at
        // most |∇V| = 5, and along the gradient it is 5.
        let states: Vec<Vec<f64>> = (0..400)
            .map(|j| vec![(j % 20) as f64 * 0.1, (j / 20) as f64 * 0.1])
            .collect();
        let values: Vec<f64> = states.iter().map(|x| 3.0 * x[0] + 4.0 * x[1]).collect();
        let slopes = local_slopes(&states, &values, &[0.0, 0.0], 8).unwrap();
        assert!(slopes
            .iter()
            .all(|&(_, s)| (4.0 - 1e-9..=5.0 + 1e-9).contains(&s)));
    }
}
