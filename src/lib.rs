//! nmpcc: a modelling language, compiler, solver and controller for nonlinear
//! model predictive control of process plants. See `ARCHITECTURE.md`.

pub mod compare;
pub mod control;
pub mod error;
pub use error::Error;
pub mod expr;
pub mod jit;
pub mod lang;
pub mod model;
pub mod nl;
pub mod pipeline;
pub mod report;
pub mod solve;
pub mod source;
pub mod text;
pub mod transcribe;
