//! The controller side: the plant simulator (and the plant alone under a
//! schedule of inputs), LQR and terminal regions, the closed loop, and a
//! scenario's solver settings. A scenario reaches the closed loop prepared
//! by `pipeline`.

pub mod closed_loop;
pub mod iss;
pub mod lp;
pub mod open_loop;
pub mod plant;
pub mod regularize;
pub mod sampling;
pub mod terminal;

/// A standard normal draw (Box-Muller; 1 - u keeps the logarithm finite). The
/// closed loop's noise and the terminal region's sampling both use it, so a
/// seed means the same stream everywhere.
pub(crate) fn standard_normal(rng: &mut rand_chacha::ChaCha8Rng) -> f64 {
    use rand::Rng;
    let u1: f64 = 1.0 - rng.gen::<f64>();
    let u2: f64 = rng.gen::<f64>();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// A scenario's `solver = {...}` settings over `opts`, in order. The first
/// that the solver does not take is an error with its place in the model; a
/// value the solver maps onto one of its own comes back as a note.
pub fn apply_solver_settings(
    sc: &crate::model::Scenario,
    opts: &mut crate::solve::Options,
) -> Result<Vec<(crate::source::Span, String)>, (crate::source::Span, String)> {
    let mut notes = Vec::new();
    for s in &sc.solver {
        match opts.set(&s.name, &s.value) {
            Ok(Some(note)) => notes.push((s.span, note)),
            Ok(None) => {}
            Err(e) => return Err((s.span, e)),
        }
    }
    Ok(notes)
}
