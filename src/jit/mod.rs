//! Native code for programs, with Cranelift.
//!
//! Each [`Program`] becomes straight-line code: one function per segment of at
//! most [`JitOptions::segment`] instructions (very large functions compile slowly),
//! with values that later segments need passed through a scratch buffer. `exp`,
//! `log`, `pow` and the other transcendental functions are calls to the C
//! library, registered with the JIT; `sqrt` and `abs` are instructions. The code
//! computes exactly what the interpreter computes: the same instructions, the same
//! library functions, integer powers by the same multiplications.
//!
//! Invariant: the function pointers in a [`JitCode`] are valid while it lives; it
//! frees the code when dropped, and its `eval` checks every slice length.

pub mod code;
pub mod evaluator;
pub use code::ModelCode;

use crate::expr::tape::{Instr, Program};
use crate::model::Func;
use cranelift_codegen::ir::condcodes::FloatCC;
use cranelift_codegen::ir::{types, AbiParam, FuncRef, InstBuilder, MemFlagsData, Value};
use cranelift_codegen::settings::{self, Configurable};
use cranelift_frontend::{FunctionBuilder, FunctionBuilderContext};
use cranelift_jit::{JITBuilder, JITModule};
use cranelift_module::{default_libcall_names, FuncId, Linkage, Module};
use std::collections::HashMap;

extern "C" {
    fn exp(x: f64) -> f64;
    fn log(x: f64) -> f64;
    fn log10(x: f64) -> f64;
    fn sin(x: f64) -> f64;
    fn cos(x: f64) -> f64;
    fn tan(x: f64) -> f64;
    fn tanh(x: f64) -> f64;
    fn sinh(x: f64) -> f64;
    fn cosh(x: f64) -> f64;
    fn atan(x: f64) -> f64;
    fn pow(x: f64, y: f64) -> f64;
}

// The inverse functions the `.nl` reader brought in call Rust's own
// implementations, as the interpreter (`Func::eval`) does, so that native code
// and interpreter agree to the bit.
extern "C" fn nmpcc_asin(x: f64) -> f64 {
    crate::model::Func::Asin.eval(x)
}
extern "C" fn nmpcc_acos(x: f64) -> f64 {
    crate::model::Func::Acos.eval(x)
}
extern "C" fn nmpcc_asinh(x: f64) -> f64 {
    crate::model::Func::Asinh.eval(x)
}
extern "C" fn nmpcc_acosh(x: f64) -> f64 {
    crate::model::Func::Acosh.eval(x)
}
extern "C" fn nmpcc_atanh(x: f64) -> f64 {
    crate::model::Func::Atanh.eval(x)
}

/// The C library functions the code calls, by symbol.
fn libm_symbols() -> [(&'static str, *const u8, usize); 16] {
    [
        ("exp", exp as *const u8, 1),
        ("log", log as *const u8, 1),
        ("log10", log10 as *const u8, 1),
        ("sin", sin as *const u8, 1),
        ("cos", cos as *const u8, 1),
        ("tan", tan as *const u8, 1),
        ("tanh", tanh as *const u8, 1),
        ("sinh", sinh as *const u8, 1),
        ("cosh", cosh as *const u8, 1),
        ("atan", atan as *const u8, 1),
        ("pow", pow as *const u8, 2),
        ("asin", nmpcc_asin as *const u8, 1),
        ("acos", nmpcc_acos as *const u8, 1),
        ("asinh", nmpcc_asinh as *const u8, 1),
        ("acosh", nmpcc_acosh as *const u8, 1),
        ("atanh", nmpcc_atanh as *const u8, 1),
    ]
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RegAlloc {
    /// Fast compilation, more spills.
    SinglePass,
    /// Slower compilation, better code.
    Backtracking,
}

#[derive(Debug, Clone)]
pub struct JitOptions {
    /// Most instructions in one native function.
    pub segment: usize,
    pub regalloc: RegAlloc,
    /// Keep the Cranelift IR text of every function (for `nmpcc inspect`).
    pub keep_ir: bool,
}

impl Default for JitOptions {
    fn default() -> JitOptions {
        JitOptions {
            segment: 30000,
            regalloc: RegAlloc::Backtracking,
            keep_ir: false,
        }
    }
}

type SegmentFn = unsafe extern "C" fn(*const f64, *const f64, *mut f64, *mut f64);

struct CompiledProgram {
    segments: Vec<SegmentFn>,
    n_instrs: usize,
    n_outputs: usize,
    max_input: usize,
    max_lambda: usize,
}

/// Compiled programs and the memory that holds their code.
pub struct JitCode {
    module: Option<FinishedModule>,
    programs: Vec<CompiledProgram>,
    /// IR text per program, one entry per segment function (if kept).
    pub ir: Vec<Vec<String>>,
}

/// The JIT module that owns the finished code's memory, kept only to free it.
struct FinishedModule(JITModule);

// SAFETY: a `FinishedModule` is never used through a shared reference: it is
// written once when the code is finalized and taken out only by `JitCode`'s
// `Drop`, which has exclusive access. The module's interior (its symbol
// table's `RefCell`, its memory provider) is therefore never reached from two
// threads, and the finished code it owns is immutable machine code that
// reads its arguments and writes only the caller's buffers.
unsafe impl Sync for FinishedModule {}

impl Drop for JitCode {
    fn drop(&mut self) {
        if let Some(FinishedModule(m)) = self.module.take() {
            // SAFETY: no function pointer outlives `self`: they are only called
            // through `eval`, which borrows `self`.
            unsafe { m.free_memory() };
        }
    }
}

#[derive(Debug)]
pub struct JitError(pub String);

impl std::fmt::Display for JitError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "JIT compilation failed: {}", self.0)
    }
}

impl std::error::Error for JitError {}

fn err(e: impl std::fmt::Display) -> JitError {
    JitError(e.to_string())
}

impl JitCode {
    pub fn len(&self) -> usize {
        self.programs.len()
    }

    pub fn is_empty(&self) -> bool {
        self.programs.is_empty()
    }

    /// Run program `k`: `out[j]` is its output `j`. `scratch` is reused between
    /// calls. Panics if a slice is too short for the program (a caller's bug).
    pub fn eval(
        &self,
        k: usize,
        inputs: &[f64],
        lambda: &[f64],
        out: &mut [f64],
        scratch: &mut Vec<f64>,
    ) {
        let p = &self.programs[k];
        assert!(inputs.len() >= p.max_input, "input vector too short");
        assert!(lambda.len() >= p.max_lambda, "multiplier vector too short");
        assert!(out.len() >= p.n_outputs, "output vector too short");
        if scratch.len() < p.n_instrs {
            scratch.resize(p.n_instrs, 0.0);
        }
        for f in &p.segments {
            // SAFETY: the code reads inputs[..max_input], lambda[..max_lambda] and
            // scratch[..n_instrs] and writes out[..n_outputs] and scratch, all
            // checked above; the module that holds the code lives in `self`.
            unsafe {
                f(
                    inputs.as_ptr(),
                    lambda.as_ptr(),
                    out.as_mut_ptr(),
                    scratch.as_mut_ptr(),
                )
            };
        }
    }
}

/// Compile programs to native code.
///
/// One function on purpose: its body is the instruction selection, one match
/// arm per tape instruction, around one Cranelift builder and symbol table
/// that every arm uses; cut up, each piece would take all of them.
pub fn compile(programs: &[&Program], opts: &JitOptions) -> Result<JitCode, JitError> {
    let mut flags = settings::builder();
    flags.set("opt_level", "speed").map_err(err)?;
    flags.set("is_pic", "false").map_err(err)?;
    flags.set("use_colocated_libcalls", "false").map_err(err)?;
    flags
        .set(
            "regalloc_algorithm",
            match opts.regalloc {
                RegAlloc::SinglePass => "single_pass",
                RegAlloc::Backtracking => "backtracking",
            },
        )
        .map_err(err)?;
    let isa = cranelift_native::builder()
        .map_err(err)?
        .finish(settings::Flags::new(flags))
        .map_err(err)?;
    let mut jb = JITBuilder::with_isa(isa, default_libcall_names());
    for (name, ptr, _) in libm_symbols() {
        jb.symbol(name, ptr);
    }
    let mut module = JITModule::new(jb);
    let ptr = module.target_config().pointer_type();

    let mut libm: HashMap<&'static str, FuncId> = HashMap::new();
    for (name, _, arity) in libm_symbols() {
        let mut sig = module.make_signature();
        for _ in 0..arity {
            sig.params.push(AbiParam::new(types::F64));
        }
        sig.returns.push(AbiParam::new(types::F64));
        let id = module
            .declare_function(name, Linkage::Import, &sig)
            .map_err(err)?;
        libm.insert(name, id);
    }

    let mut sig = module.make_signature();
    for _ in 0..4 {
        sig.params.push(AbiParam::new(ptr));
    }
    let mut ctx = module.make_context();
    let mut fctx = FunctionBuilderContext::new();
    let mut ids: Vec<Vec<FuncId>> = Vec::with_capacity(programs.len());
    let mut ir: Vec<Vec<String>> = Vec::with_capacity(programs.len());
    let mut meta = Vec::with_capacity(programs.len());
    for (k, prog) in programs.iter().enumerate() {
        let segment = opts.segment.max(1);
        let n = prog.instrs.len();
        let seg_of = |i: usize| i / segment;
        // Last segment that uses each instruction.
        let mut last_use = vec![0usize; n];
        for (i, instr) in prog.instrs.iter().enumerate() {
            let (a, b) = instr.args();
            for c in a.into_iter().chain(b) {
                last_use[c as usize] = last_use[c as usize].max(seg_of(i));
            }
        }
        let mut outputs_by_seg: HashMap<usize, Vec<(usize, u32)>> = HashMap::new();
        for (j, &o) in prog.outputs.iter().enumerate() {
            outputs_by_seg
                .entry(seg_of(o as usize))
                .or_default()
                .push((j, o));
        }
        let n_segments = n.div_ceil(segment).max(1);
        let mut seg_ids = Vec::with_capacity(n_segments);
        let mut seg_ir = Vec::new();
        for s in 0..n_segments {
            ctx.func.signature = sig.clone();
            let id = module
                .declare_function(&format!("p{k}_s{s}"), Linkage::Local, &sig)
                .map_err(err)?;
            {
                let mut b = FunctionBuilder::new(&mut ctx.func, &mut fctx);
                let block = b.create_block();
                b.append_block_params_for_function_params(block);
                b.switch_to_block(block);
                b.seal_block(block);
                let params = b.block_params(block).to_vec();
                let (inp, lam, out, scr) = (params[0], params[1], params[2], params[3]);
                let mut refs: HashMap<&'static str, FuncRef> = HashMap::new();
                let mut vals: HashMap<u32, Value> = HashMap::new();
                let lo = s * segment;
                let hi = ((s + 1) * segment).min(n);
                let flags = MemFlagsData::trusted();
                for (i, &instr) in prog.instrs.iter().enumerate().take(hi).skip(lo) {
                    let mut get = |b: &mut FunctionBuilder, c: u32| -> Value {
                        *vals
                            .entry(c)
                            .or_insert_with(|| b.ins().load(types::F64, flags, scr, 8 * c as i32))
                    };
                    let v = match instr {
                        Instr::Const(c) => b.ins().f64const(c),
                        Instr::Input(slot) => b.ins().load(types::F64, flags, inp, 8 * slot as i32),
                        Instr::Lambda(l) => b.ins().load(types::F64, flags, lam, 8 * l as i32),
                        Instr::Neg(a) => {
                            let a = get(&mut b, a);
                            b.ins().fneg(a)
                        }
                        Instr::Add(a, c) => {
                            let (a, c) = (get(&mut b, a), get(&mut b, c));
                            b.ins().fadd(a, c)
                        }
                        Instr::Sub(a, c) => {
                            let (a, c) = (get(&mut b, a), get(&mut b, c));
                            b.ins().fsub(a, c)
                        }
                        Instr::Mul(a, c) => {
                            let (a, c) = (get(&mut b, a), get(&mut b, c));
                            b.ins().fmul(a, c)
                        }
                        Instr::Div(a, c) => {
                            let (a, c) = (get(&mut b, a), get(&mut b, c));
                            b.ins().fdiv(a, c)
                        }
                        Instr::PowI(a, e) => {
                            let a = get(&mut b, a);
                            emit_powi(&mut b, a, e)
                        }
                        Instr::PowHalf(a, e) => {
                            let a = get(&mut b, a);
                            let root = b.ins().sqrt(a);
                            if e >= 0 {
                                let p = emit_powi(&mut b, a, e);
                                b.ins().fmul(p, root)
                            } else {
                                let p = emit_powi(&mut b, a, -e - 1);
                                let den = b.ins().fmul(p, root);
                                let one = b.ins().f64const(1.0);
                                b.ins().fdiv(one, den)
                            }
                        }
                        Instr::Pow(a, c) => {
                            let (a, c) = (get(&mut b, a), get(&mut b, c));
                            let f = func_ref(&mut module, &mut b, &mut refs, &libm, "pow");
                            let call = b.ins().call(f, &[a, c]);
                            b.inst_results(call)[0]
                        }
                        Instr::Call(Func::Sqrt, a) => {
                            let a = get(&mut b, a);
                            b.ins().sqrt(a)
                        }
                        Instr::Call(func, a) => {
                            let a = get(&mut b, a);
                            let f = func_ref(&mut module, &mut b, &mut refs, &libm, func.name());
                            let call = b.ins().call(f, &[a]);
                            b.inst_results(call)[0]
                        }
                        Instr::Abs(a) => {
                            let a = get(&mut b, a);
                            b.ins().fabs(a)
                        }
                        Instr::Sign(a) => {
                            let a = get(&mut b, a);
                            let zero = b.ins().f64const(0.0);
                            let one = b.ins().f64const(1.0);
                            let minus = b.ins().f64const(-1.0);
                            let gt = b.ins().fcmp(FloatCC::GreaterThan, a, zero);
                            let lt = b.ins().fcmp(FloatCC::LessThan, a, zero);
                            let neg_or_zero = b.ins().select(lt, minus, zero);
                            b.ins().select(gt, one, neg_or_zero)
                        }
                    };
                    vals.insert(i as u32, v);
                    if last_use[i] > s {
                        b.ins().store(flags, v, scr, 8 * i as i32);
                    }
                }
                for &(j, o) in outputs_by_seg.get(&s).map(Vec::as_slice).unwrap_or(&[]) {
                    let v = vals[&o];
                    b.ins().store(flags, v, out, 8 * j as i32);
                }
                b.ins().return_(&[]);
                b.finalize(module.target_config());
            }
            if opts.keep_ir {
                seg_ir.push(ctx.func.display().to_string());
            }
            module.define_function(id, &mut ctx).map_err(err)?;
            module.clear_context(&mut ctx);
            seg_ids.push(id);
        }
        let max_input = prog
            .instrs
            .iter()
            .filter_map(|i| match i {
                Instr::Input(s) => Some(*s as usize + 1),
                _ => None,
            })
            .max()
            .unwrap_or(0);
        let max_lambda = prog
            .instrs
            .iter()
            .filter_map(|i| match i {
                Instr::Lambda(s) => Some(*s as usize + 1),
                _ => None,
            })
            .max()
            .unwrap_or(0);
        meta.push((n, prog.outputs.len(), max_input, max_lambda));
        ids.push(seg_ids);
        ir.push(seg_ir);
    }
    module.finalize_definitions().map_err(err)?;
    let mut compiled = Vec::with_capacity(ids.len());
    for (seg_ids, (n_instrs, n_outputs, max_input, max_lambda)) in ids.into_iter().zip(meta) {
        let segments = seg_ids
            .into_iter()
            .map(|id| {
                let code = module.get_finalized_function(id);
                // SAFETY: the function was defined with exactly this signature
                // (four pointers, no result) and the C calling convention.
                unsafe { std::mem::transmute::<*const u8, SegmentFn>(code) }
            })
            .collect();
        compiled.push(CompiledProgram {
            segments,
            n_instrs,
            n_outputs,
            max_input,
            max_lambda,
        });
    }
    Ok(JitCode {
        module: Some(FinishedModule(module)),
        programs: compiled,
        ir,
    })
}

fn func_ref(
    module: &mut JITModule,
    b: &mut FunctionBuilder,
    refs: &mut HashMap<&'static str, FuncRef>,
    libm: &HashMap<&'static str, FuncId>,
    name: &'static str,
) -> FuncRef {
    *refs
        .entry(name)
        .or_insert_with(|| module.declare_func_in_func(libm[name], b.func))
}

/// `a^n` by the multiplications of [`crate::expr::powi`].
fn emit_powi(b: &mut FunctionBuilder, a: Value, n: i64) -> Value {
    let mut e = n.unsigned_abs();
    let mut base = a;
    let mut acc = b.ins().f64const(1.0);
    while e > 0 {
        if e & 1 == 1 {
            acc = b.ins().fmul(acc, base);
        }
        e >>= 1;
        if e > 0 {
            base = b.ins().fmul(base, base);
        }
    }
    if n < 0 {
        let one = b.ins().f64const(1.0);
        acc = b.ins().fdiv(one, acc);
    }
    acc
}
