//! A model with its kernels and their evaluator, owned and cheap to clone:
//! what every numeric stage (NLPs, the plant, terminal regions) works on.
//!
//! Invariant: `set` is `expr::kernel::build(&model)` and `ev` was made from
//! `set`; the three travel together so no stage can pair a model with
//! another model's kernels. The `Arc`s let NLPs, plants and a Python object
//! hold the code without borrowing, and let threads share it.

use super::evaluator::Evaluator;
use super::{JitError, JitOptions};
use crate::expr::kernel::{self, KernelSet};
use crate::model::Model;
use std::sync::Arc;

#[derive(Clone)]
pub struct ModelCode {
    pub model: Arc<Model>,
    pub set: Arc<KernelSet>,
    pub ev: Arc<Evaluator>,
}

impl ModelCode {
    /// Build the kernels of `model` and their evaluator (native code if `jit`,
    /// else the interpreter).
    pub fn new(model: Model, jit: bool) -> Result<ModelCode, JitError> {
        Self::with_options(model, jit, &JitOptions::default())
    }

    pub(crate) fn with_options(
        model: Model,
        jit: bool,
        opts: &JitOptions,
    ) -> Result<ModelCode, JitError> {
        let set = kernel::build(&model);
        let ev = Evaluator::new(&set, jit, opts)?;
        Ok(ModelCode {
            model: Arc::new(model),
            set: Arc::new(set),
            ev: Arc::new(ev),
        })
    }

    /// The model the controller's NLP is built from: this one where nothing
    /// is substituted (or `keep_algebraics`), else the model with its
    /// explicit, unbounded algebraics substituted, compiled once more.
    ///
    /// Kernel order is the same in both models (DAE, costs, constraints), and
    /// so are variable ids, so a spec made on one means the same on the other.
    pub fn controller(&self, keep_algebraics: bool) -> Result<ModelCode, JitError> {
        match crate::model::substitute::controller_model(&self.model, keep_algebraics) {
            Some(reduced) => ModelCode::new(reduced, self.ev.is_jit()),
            None => Ok(self.clone()),
        }
    }
}
