//! The controller side: the plant simulator now; steady states, LQR and terminal
//! regions, formulations and the closed loop are the next issues.

pub mod closed_loop;
pub mod plant;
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
