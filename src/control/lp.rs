//! Small linear programs, min c'x s.t. A x ≤ b, solved with clarabel: the
//! tightest valid bounds fitted to samples (the terminal region's
//! nonlinearity bound, the ISS power laws and slope bound).

use clarabel::algebra::CscMatrix;
use clarabel::solver::SupportedConeT::NonnegativeConeT;
use clarabel::solver::{DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus};

/// One row a'x ≤ b, a as (column, value) pairs.
pub struct Row {
    pub a: Vec<(usize, f64)>,
    pub b: f64,
}

/// The minimizer of c'x over the rows (x has c.len() entries), or why not.
pub fn minimize(c: &[f64], rows: &[Row]) -> Result<Vec<f64>, String> {
    let (mut r, mut k, mut v) = (Vec::new(), Vec::new(), Vec::new());
    for (i, row) in rows.iter().enumerate() {
        for &(col, val) in &row.a {
            r.push(i);
            k.push(col);
            v.push(val);
        }
    }
    let n = c.len();
    let a = CscMatrix::new_from_triplets(rows.len(), n, r, k, v);
    let b: Vec<f64> = rows.iter().map(|row| row.b).collect();
    let p = CscMatrix::zeros((n, n));
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .build()
        .map_err(|e| format!("clarabel settings: {e:?}"))?;
    let mut solver = DefaultSolver::new(&p, c, &a, &b, &[NonnegativeConeT(rows.len())], settings)
        .map_err(|e| format!("clarabel: {e:?}"))?;
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => Ok(solver.solution.x.clone()),
        s => Err(format!("the LP ended {s:?}")),
    }
}
