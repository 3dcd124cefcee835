//! The integration tests, one module per pipeline stage, in one crate (one
//! binary to build and link), sharing the helpers of `common`.

mod common;

mod adaptive;
mod cli;
mod closed_loop;
mod compare;
mod derivatives;
mod diagnostics;
mod external;
mod inspect;
mod iss;
mod models;
mod moves;
mod mutation;
mod nl;
mod nl_mutation;
mod plant;
mod pyomo;
mod realtime;
mod solver;
mod terminal;
mod transcribe;
mod tutorial;
mod user_loop;
