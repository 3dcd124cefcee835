//! The embedded NLP solver: IPOPT's interior-point method (`ipm`) on sparse
//! LDLᵀ factorizations (`linsys`), for any NLP behind the `Problem` trait.

pub mod ipm;
pub mod linsys;
pub mod problem;
mod scaled;

pub use ipm::{
    solve, IterLog, KktCache, OnIteration, Options, ParametricChange, ParametricStep,
    RowSensitivity, ScalingMethod, Sensitivity, Solution, SolveTimes, Status, WarmStart,
    OPTION_NAMES,
};
pub use problem::{ParamDerivatives, Problem};
