//! Spans and source files live below every layer (`crate::source`); the
//! front end's paths keep working through this re-export.

pub use crate::source::*;
