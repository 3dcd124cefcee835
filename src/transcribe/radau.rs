//! Radau IIA collocation coefficients for K = 1..5 points.
//!
//! The points are the roots of `P_K(2t - 1) - P_{K-1}(2t - 1)` on (0, 1], the last
//! one at 1; with the element start `t_0 = 0` they carry the Lagrange basis of the
//! state polynomial. `d[k][j]` is the derivative at `t_{k+1}` of the basis
//! polynomial of `t_j` (so `xdot(t_{k+1}) = sum_j d[k][j] x_j / h`), and `b` the
//! quadrature weights over the element (`a_Kj` of the Butcher table).

#[derive(Debug, Clone)]
pub struct Radau {
    pub k: usize,
    /// Collocation points t_1..t_K in (0, 1].
    pub tau: Vec<f64>,
    /// K x (K + 1) differentiation matrix over the points t_0..t_K.
    pub d: Vec<Vec<f64>>,
    /// Quadrature weights of the points t_1..t_K.
    pub b: Vec<f64>,
}

fn legendre(n: usize, x: f64) -> f64 {
    let (mut p0, mut p1) = (1.0, x);
    if n == 0 {
        return p0;
    }
    for k in 1..n {
        let p2 = ((2 * k + 1) as f64 * x * p1 - k as f64 * p0) / (k + 1) as f64;
        p0 = p1;
        p1 = p2;
    }
    p1
}

/// Roots of f on (lo, hi] by sign changes on a fine grid and bisection.
fn roots(f: impl Fn(f64) -> f64, count: usize) -> Vec<f64> {
    let grid = 4000;
    let mut out = Vec::with_capacity(count);
    let mut prev = f(1e-12);
    for i in 1..=grid {
        let t = i as f64 / grid as f64;
        let v = f(t);
        if i == grid && v.abs() < 1e-9 {
            out.push(1.0);
            break;
        }
        if prev * v < 0.0 {
            let (mut a, mut b) = ((i - 1) as f64 / grid as f64, t);
            for _ in 0..200 {
                let m = 0.5 * (a + b);
                if f(a) * f(m) <= 0.0 {
                    b = m;
                } else {
                    a = m;
                }
            }
            out.push(0.5 * (a + b));
        }
        prev = v;
    }
    out
}

impl Radau {
    pub fn new(k: usize) -> Radau {
        assert!((1..=5).contains(&k), "1 to 5 collocation points");
        let tau = if k == 1 {
            vec![1.0]
        } else {
            roots(
                |t| legendre(k, 2.0 * t - 1.0) - legendre(k - 1, 2.0 * t - 1.0),
                k,
            )
        };
        let mut pts = vec![0.0];
        pts.extend(&tau);
        // Lagrange basis over t_0..t_K: derivatives at t_1..t_K.
        let basis_deriv = |j: usize, t: f64| -> f64 {
            let mut sum = 0.0;
            for m in 0..=k {
                if m == j {
                    continue;
                }
                let mut prod = 1.0 / (pts[j] - pts[m]);
                for l in 0..=k {
                    if l != j && l != m {
                        prod *= (t - pts[l]) / (pts[j] - pts[l]);
                    }
                }
                sum += prod;
            }
            sum
        };
        let d = (1..=k)
            .map(|i| (0..=k).map(|j| basis_deriv(j, pts[i])).collect())
            .collect();
        // Quadrature weights: integrals over [0, 1] of the Lagrange basis on t_1..t_K.
        let b = (0..k)
            .map(|j| {
                // Gauss-Legendre with 8 points integrates these degree K-1 polynomials exactly.
                let (xs, ws) = gauss8();
                xs.iter()
                    .zip(ws.iter())
                    .map(|(x, w)| {
                        let t = 0.5 * (x + 1.0);
                        let mut l = 1.0;
                        for m in 0..k {
                            if m != j {
                                l *= (t - tau[m]) / (tau[j] - tau[m]);
                            }
                        }
                        0.5 * w * l
                    })
                    .sum()
            })
            .collect();
        Radau { k, tau, d, b }
    }
}

fn gauss8() -> ([f64; 8], [f64; 8]) {
    (
        [
            -0.960_289_856_497_536_2,
            -0.796_666_477_413_626_7,
            -0.525_532_409_916_329,
            -0.183_434_642_495_649_8,
            0.183_434_642_495_649_8,
            0.525_532_409_916_329,
            0.796_666_477_413_626_7,
            0.960_289_856_497_536_2,
        ],
        [
            0.101_228_536_290_376_3,
            0.222_381_034_453_374_5,
            0.313_706_645_877_887_3,
            0.362_683_783_378_362,
            0.362_683_783_378_362,
            0.313_706_645_877_887_3,
            0.222_381_034_453_374_5,
            0.101_228_536_290_376_3,
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn three_point_radau_matches_the_textbook_points_and_weights() {
        let r = Radau::new(3);
        let s6 = 6f64.sqrt();
        let want = [(4.0 - s6) / 10.0, (4.0 + s6) / 10.0, 1.0];
        for (a, b) in r.tau.iter().zip(want) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
        let wb = [(16.0 - s6) / 36.0, (16.0 + s6) / 36.0, 1.0 / 9.0];
        for (a, b) in r.b.iter().zip(wb) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
    }

    #[test]
    fn differentiation_is_exact_on_polynomials_of_degree_k() {
        for k in 1..=5 {
            let r = Radau::new(k);
            let mut pts = vec![0.0];
            pts.extend(&r.tau);
            for deg in 0..=k {
                for (i, row) in r.d.iter().enumerate() {
                    let approx: f64 = row
                        .iter()
                        .zip(&pts)
                        .map(|(d, t)| d * t.powi(deg as i32))
                        .sum();
                    let exact = if deg == 0 {
                        0.0
                    } else {
                        deg as f64 * r.tau[i].powi(deg as i32 - 1)
                    };
                    assert!(
                        (approx - exact).abs() < 1e-9,
                        "k {k} deg {deg}: {approx} vs {exact}"
                    );
                }
            }
            assert!((r.b.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
    }
}
