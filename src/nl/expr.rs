//! `.nl` expression graphs (prefix notation: `o2`, then its two operands) to
//! flat [`Expr`] trees.
//!
//! The parser keeps its own stack of open operators instead of recursing, so
//! deep input cannot overflow the stack; the trees it builds are bounded in
//! depth by [`MAX_DEPTH`] (dropping or comparing a tree recurses). Long sums
//! (`o54`) become balanced trees.

use super::input::{Input, R};
use crate::model::{BinOp, Expr, Func, VarId};
use std::sync::Arc;

/// Deepest expression accepted, counting through defined variables: far
/// beyond what AMPL or Pyomo write (sums are n-ary there), small enough that
/// recursive drops and comparisons of the trees stay within a thread's stack.
pub(crate) const MAX_DEPTH: u32 = 4000;

/// A defined variable (`V` segment): its expression, stored once and shared by
/// every use, and its depth.
#[derive(Debug, Clone)]
pub struct Def {
    pub expr: Expr,
    pub depth: u32,
}

impl Def {
    pub fn new(e: Expr, depth: u32) -> Def {
        Def {
            expr: Expr::Shared(Arc::new(e)),
            depth,
        }
    }
}

#[derive(Debug, Clone, Copy)]
enum Op {
    Bin(BinOp),
    Neg,
    Abs,
    Call(Func),
    Sum,
    /// `x^2` (ASL's `OP2POW`).
    Square,
    /// `1/(1 + exp(-x))` (ASL's `OP_logistic`).
    Logistic,
}

struct Frame {
    op: Op,
    need: usize,
    args: Vec<(Expr, u32)>,
    at: usize,
}

/// Operators of opcodes nmpcc cannot differentiate or does not have, by name.
fn unsupported(code: usize) -> Option<&'static str> {
    Some(match code {
        4 => "rem (remainder)",
        6 => "less (positive part of a difference)",
        11 => "min",
        12 => "max",
        13 => "floor",
        14 => "ceil",
        20 => "or",
        21 => "and",
        22..=30 => "a comparison",
        34 => "not",
        35 => "if-then-else",
        48 => "atan2",
        55 => "div (integer division)",
        56 => "precision",
        57 => "round",
        58 => "trunc",
        59 => "count",
        60 | 61 => "numberof",
        62 | 63 | 66..=69 => "atleast/atmost/exactly",
        64 => "a piecewise-linear term",
        65 => "a symbolic if",
        70 => "forall (and-list)",
        71 => "exists (or-list)",
        72 => "implies",
        73 => "iff",
        74 => "alldiff",
        75 => "somesame",
        80 | 84..=86 => "signpow",
        _ => return None,
    })
}

fn opcode(code: usize) -> Option<Op> {
    Some(match code {
        0 => Op::Bin(BinOp::Add),
        1 => Op::Bin(BinOp::Sub),
        2 => Op::Bin(BinOp::Mul),
        3 => Op::Bin(BinOp::Div),
        5 => Op::Bin(BinOp::Pow),
        15 => Op::Abs,
        16 => Op::Neg,
        37 => Op::Call(Func::Tanh),
        38 => Op::Call(Func::Tan),
        39 => Op::Call(Func::Sqrt),
        40 => Op::Call(Func::Sinh),
        41 => Op::Call(Func::Sin),
        42 => Op::Call(Func::Log10),
        43 => Op::Call(Func::Log),
        44 => Op::Call(Func::Exp),
        45 => Op::Call(Func::Cosh),
        46 => Op::Call(Func::Cos),
        47 => Op::Call(Func::Atanh),
        49 => Op::Call(Func::Atan),
        50 => Op::Call(Func::Asinh),
        51 => Op::Call(Func::Asin),
        52 => Op::Call(Func::Acosh),
        53 => Op::Call(Func::Acos),
        54 => Op::Sum,
        // ASL's own codes for powers with a constant exponent or base, which
        // its readers make of o5 (writers normally turn them back into o5).
        81 | 83 => Op::Bin(BinOp::Pow),
        82 => Op::Square,
        79 => Op::Logistic,
        _ => return None,
    })
}

/// A balanced sum of terms (0 for none), with its depth.
pub(crate) fn balanced_sum(mut terms: Vec<(Expr, u32)>) -> (Expr, u32) {
    if terms.is_empty() {
        return (Expr::Const(0.0), 1);
    }
    while terms.len() > 1 {
        let mut next = Vec::with_capacity(terms.len().div_ceil(2));
        let mut it = terms.into_iter();
        while let Some((a, da)) = it.next() {
            match it.next() {
                Some((b, db)) => next.push((
                    Expr::Binary(BinOp::Add, Box::new(a), Box::new(b)),
                    da.max(db) + 1,
                )),
                None => next.push((a, da)),
            }
        }
        terms = next;
    }
    terms.pop().unwrap_or((Expr::Const(0.0), 1))
}

fn build(op: Op, mut args: Vec<(Expr, u32)>) -> (Expr, u32) {
    let depth = args.iter().map(|a| a.1).max().unwrap_or(0) + 1;
    match op {
        Op::Sum => return balanced_sum(args),
        Op::Bin(b) => {
            let (rhs, _) = args.pop().unwrap_or((Expr::Const(0.0), 1));
            let (lhs, _) = args.pop().unwrap_or((Expr::Const(0.0), 1));
            return (Expr::Binary(b, Box::new(lhs), Box::new(rhs)), depth);
        }
        _ => {}
    }
    let (a, _) = args.pop().unwrap_or((Expr::Const(0.0), 1));
    match op {
        Op::Neg => (Expr::Neg(Box::new(a)), depth),
        Op::Call(f) => (Expr::Call(f, Box::new(a)), depth),
        Op::Square => (
            Expr::Binary(BinOp::Pow, Box::new(a), Box::new(Expr::Const(2.0))),
            depth,
        ),
        Op::Logistic => {
            let e = Expr::Call(Func::Exp, Box::new(Expr::Neg(Box::new(a))));
            let den = Expr::Binary(BinOp::Add, Box::new(Expr::Const(1.0)), Box::new(e));
            (
                Expr::Binary(BinOp::Div, Box::new(Expr::Const(1.0)), Box::new(den)),
                depth + 3,
            )
        }
        // |a| = sqrt(a^2), which the derivative graph turns into its `abs`
        // node (derivative sign(a), 0 at 0).
        _ => (
            Expr::Call(
                Func::Sqrt,
                Box::new(Expr::Binary(
                    BinOp::Pow,
                    Box::new(a),
                    Box::new(Expr::Const(2.0)),
                )),
            ),
            depth + 1,
        ),
    }
}

/// One leaf or operator: `Ok(Some(leaf))`, or `Ok(None)` after pushing an
/// operator frame.
fn token(
    inp: &mut Input,
    n_vars: usize,
    defs: &[Option<Def>],
    stack: &mut Vec<Frame>,
) -> R<Option<(Expr, u32)>> {
    let at = inp.pos();
    let c = inp.char()?;
    let leaf = match c {
        b'n' => Expr::Const(inp.double()?),
        b's' => Expr::Const(inp.short()?),
        b'l' => Expr::Const(inp.long()?),
        b'v' => {
            let i = inp.uint()?;
            if i < n_vars {
                inp.end_line()?;
                return Ok(Some((Expr::Var(VarId(i as u32)), 1)));
            }
            match defs.get(i - n_vars) {
                Some(Some(d)) => {
                    inp.end_line()?;
                    return Ok(Some((d.expr.clone(), d.depth)));
                }
                Some(None) => {
                    return inp.fail(format!(
                        "v{i}: defined variable {} is used before its V segment",
                        i - n_vars
                    ))
                }
                None => {
                    return inp.fail(format!(
                        "v{i}: variable index out of range (the header declares {n_vars} \
                         variables and {} defined variables)",
                        defs.len()
                    ))
                }
            }
        }
        b'o' => {
            let code = inp.uint()?;
            let Some(op) = opcode(code) else {
                return match unsupported(code) {
                    Some(name) => inp.fail(format!(
                        "opcode o{code} ({name}) is not supported by nmpcc: it solves smooth \
                         NLPs; reformulate the model without it"
                    )),
                    None => inp.fail(format!("unknown opcode o{code}")),
                };
            };
            inp.end_line()?;
            let need = match op {
                Op::Bin(_) => 2,
                Op::Sum => {
                    let k = inp.uint()?;
                    if k == 0 || k > inp.remaining() {
                        return inp.fail(format!("o54 (sum) of {k} terms: impossible here"));
                    }
                    inp.end_line()?;
                    k
                }
                _ => 1,
            };
            if stack.len() as u32 >= MAX_DEPTH {
                return inp.fail(format!(
                    "expression nested deeper than {MAX_DEPTH} operators"
                ));
            }
            stack.push(Frame {
                op,
                need,
                args: Vec::with_capacity(need.min(1024)),
                at,
            });
            return Ok(None);
        }
        b'f' => {
            return inp.fail(
                "a call of an imported function (f): nmpcc cannot load AMPL function libraries",
            )
        }
        b'h' => return inp.fail("a string operand (h): nmpcc solves numeric problems only"),
        other => {
            return inp.fail(format!(
                "expected an expression (n, v or o), found `{}`",
                super::input::show(&[other])
            ))
        }
    };
    inp.end_line()?;
    Ok(Some((leaf, 1)))
}

/// One expression at the input's position. `defs` are the defined variables
/// read so far (index `i` is variable `n_vars + i`).
pub fn parse(inp: &mut Input, n_vars: usize, defs: &[Option<Def>]) -> R<(Expr, u32)> {
    let mut stack: Vec<Frame> = Vec::new();
    loop {
        let Some(mut val) = token(inp, n_vars, defs, &mut stack)? else {
            continue;
        };
        loop {
            match stack.last_mut() {
                Some(top) if top.args.len() + 1 < top.need => {
                    top.args.push(val);
                    break;
                }
                _ => {}
            }
            let Some(mut frame) = stack.pop() else {
                return Ok(val);
            };
            frame.args.push(val);
            val = build(frame.op, frame.args);
            if val.1 > MAX_DEPTH {
                return Err(super::input::Fail {
                    offset: frame.at,
                    message: format!(
                        "expression nested deeper than {MAX_DEPTH} operators (counting \
                         through defined variables)"
                    ),
                });
            }
        }
    }
}
