//! The controller side: the plant simulator now; steady states, LQR and terminal
//! regions, formulations and the closed loop are the next issues.

pub mod closed_loop;
pub mod plant;
pub mod terminal;
