//! The segments after the header (`C`, `O`, `V`, `J`, `G`, `b`, `r`, `x`,
//! `d`, `k`, `S`, and the refused `F` and `L`), and the flat model they make.

use super::expr::{self, balanced_sum, Def};
use super::input::{Fail, Input, R};
use super::{Names, NlProblem, Reader, Scaling, INFINITE_BOUND};
use crate::model::{BinOp, Constraint, Expr, Model, Objective, Var, VarId};
use crate::model::{Sense, VarKind};
use crate::source::{FileId, Sources, Span};

/// A number from the file as a bound: NaN is refused, huge is none.
fn bound_value(inp: &Input, v: f64) -> R<f64> {
    if v.is_nan() {
        return inp.fail("a bound is NaN");
    }
    Ok(if v >= INFINITE_BOUND {
        f64::INFINITY
    } else if v <= -INFINITE_BOUND {
        f64::NEG_INFINITY
    } else {
        v
    })
}

/// `c * x_j`, as the linear terms of bodies are written into trees.
fn term(j: u32, c: f64) -> (Expr, u32) {
    let x = Expr::Var(VarId(j));
    if c == 1.0 {
        (x, 1)
    } else if c == -1.0 {
        (Expr::Neg(Box::new(x)), 2)
    } else {
        (
            Expr::Binary(BinOp::Mul, Box::new(Expr::Const(c)), Box::new(x)),
            2,
        )
    }
}

/// A nonlinear body plus its linear terms (zero coefficients are only the
/// sparsity pattern and are left out).
fn body(nl: Option<Expr>, lin: &[(u32, f64)]) -> Expr {
    let mut parts: Vec<(Expr, u32)> = Vec::with_capacity(lin.len() + 1);
    if let Some(e) = nl {
        if e != Expr::Const(0.0) {
            parts.push((e, 1));
        }
    }
    parts.extend(lin.iter().filter(|t| t.1 != 0.0).map(|&(j, c)| term(j, c)));
    balanced_sum(parts).0
}

impl Reader {
    /// One segment, from its letter.
    pub(super) fn segment(&mut self, inp: &mut Input) -> R<()> {
        let at = inp.pos();
        let c = inp.char()?;
        let (n, m, o) = (self.h.n_vars, self.h.n_cons, self.h.n_objs);
        match c {
            b'C' => {
                let i = inp.index(m, "constraint")?;
                inp.end_line()?;
                if self.con_body[i].is_some() {
                    return inp.fail(format!("a second C segment for constraint {i}"));
                }
                let (e, _) = expr::parse(inp, n, &self.defs)?;
                self.con_body[i] = Some(e);
                self.con_at[i] = at;
            }
            b'O' => {
                let i = inp.index(o, "objective")?;
                let sense = inp.uint()?;
                inp.end_line()?;
                if self.obj_body[i].is_some() {
                    return inp.fail(format!("a second O segment for objective {i}"));
                }
                let (e, _) = expr::parse(inp, n, &self.defs)?;
                self.obj_body[i] = Some(e);
                self.obj_max[i] = sense != 0;
                self.obj_at[i] = at;
            }
            b'V' => self.defined(inp)?,
            b'J' | b'G' => {
                let (count, what) = if c == b'J' {
                    (m, "constraint")
                } else {
                    (o, "objective")
                };
                let i = inp.index(count, what)?;
                let k = inp.uint()?;
                inp.end_line()?;
                let seen = if c == b'J' {
                    &mut self.seen_j[i]
                } else {
                    &mut self.seen_g[i]
                };
                if std::mem::replace(seen, true) {
                    return inp.fail(format!("a second {} segment for {what} {i}", c as char));
                }
                let terms = linear_terms(inp, k, n)?;
                if c == b'J' {
                    self.con_lin[i] = terms;
                } else {
                    self.obj_lin[i] = terms;
                }
            }
            b'b' => {
                inp.end_line()?;
                if std::mem::replace(&mut self.seen_b, true) {
                    return inp.fail("a second b segment (variable bounds)");
                }
                for j in 0..n {
                    self.var_at[j] = inp.pos();
                    let (lo, hi) = bounds(inp, false)?;
                    self.var_lo[j] = lo;
                    self.var_hi[j] = hi;
                }
            }
            b'r' => {
                inp.end_line()?;
                if std::mem::replace(&mut self.seen_r, true) {
                    return inp.fail("a second r segment (constraint ranges)");
                }
                for i in 0..m {
                    if self.con_at[i] == usize::MAX {
                        self.con_at[i] = inp.pos();
                    }
                    let (lo, hi) = bounds(inp, true)?;
                    self.con_lo[i] = lo;
                    self.con_hi[i] = hi;
                }
            }
            b'x' => {
                for (j, v) in values(inp, n, "variable")? {
                    self.x0[j] = Some(v);
                }
            }
            b'd' => {
                let mut d = vec![0.0; m];
                for (i, v) in values(inp, m, "constraint")? {
                    d[i] = v;
                }
                self.duals = Some(d);
            }
            b'k' | b'K' => {
                // Jacobian column counts: the J segments say the same again.
                let k = inp.uint()?;
                if k > n || k > inp.remaining() {
                    return inp.fail(format!("{k} Jacobian column counts for {n} variables"));
                }
                inp.end_line()?;
                for _ in 0..k {
                    inp.uint()?;
                    inp.end_line()?;
                }
            }
            b'S' => self.suffix(inp)?,
            b'F' => {
                let _index = inp.uint()?;
                let _kind = inp.uint()?;
                let _args = inp.int()?;
                let name = inp.name()?;
                return Err(Fail {
                    offset: at,
                    message: format!(
                        "the problem imports the function `{name}` (F segment): nmpcc cannot \
                         load AMPL function libraries"
                    ),
                });
            }
            b'L' => {
                return inp.fail("a logical constraint (L segment): nmpcc solves smooth NLPs only")
            }
            other => {
                return inp.fail(format!(
                    "unknown segment `{}` (expected one of C O V J G b r x d k S)",
                    super::input::show(&[other])
                ))
            }
        }
        Ok(())
    }

    /// `V` segment: a defined variable, its linear terms, then its expression.
    fn defined(&mut self, inp: &mut Input) -> R<()> {
        let n = self.h.n_vars;
        let i = inp.uint()?;
        if i < n || i - n >= self.defs.len() {
            return inp.fail(format!(
                "V{i}: not a defined variable's index (the header declares {n} variables \
                 and {} defined variables, numbered {n} to {})",
                self.defs.len(),
                (n + self.defs.len()).saturating_sub(1)
            ));
        }
        let k = inp.uint()?;
        let _position = inp.uint()?;
        inp.end_line()?;
        if self.defs[i - n].is_some() {
            return inp.fail(format!("a second V segment for defined variable {i}"));
        }
        let lin = linear_terms(inp, k, n)?;
        let (e, depth) = expr::parse(inp, n, &self.defs)?;
        let mut parts: Vec<(Expr, u32)> = Vec::with_capacity(lin.len() + 1);
        parts.push((e, depth));
        parts.extend(lin.iter().filter(|t| t.1 != 0.0).map(|&(j, c)| term(j, c)));
        let (e, d) = balanced_sum(parts);
        self.defs[i - n] = Some(Def::new(e, d));
        Ok(())
    }

    /// `S` segment: suffix values; `scaling_factor` is kept, others skipped.
    fn suffix(&mut self, inp: &mut Input) -> R<()> {
        let kind = inp.uint()?;
        if kind > 7 {
            return inp.fail(format!("suffix kind {kind}: expected 0 to 7"));
        }
        let k = inp.uint()?;
        let name = inp.name()?;
        inp.end_line()?;
        let items = match kind & 3 {
            0 => self.h.n_vars,
            1 => self.h.n_cons,
            2 => self.h.n_objs,
            _ => 1,
        };
        if k > items || k > inp.remaining() {
            return inp.fail(format!("suffix `{name}` has {k} values for {items} items"));
        }
        let real = kind & 4 != 0;
        let keep = name == "scaling_factor" && kind & 3 < 3;
        if keep && self.scaling.is_none() {
            self.scaling = Some(Scaling {
                vars: vec![1.0; self.h.n_vars],
                cons: vec![1.0; self.h.n_cons],
                objective: None,
            });
        }
        for _ in 0..k {
            let i = inp.index(items, "suffix item")?;
            let v = if real {
                inp.double()?
            } else {
                inp.int()? as f64
            };
            inp.end_line()?;
            if name == "nmpcc_exact" && v != 0.0 {
                match kind & 3 {
                    0 => self.exact_vars[i] = true,
                    1 => self.exact_rows[i] = true,
                    _ => {}
                }
            }
            if let (true, Some(s)) = (keep, self.scaling.as_mut()) {
                match kind & 3 {
                    0 => s.vars[i] = v,
                    1 => s.cons[i] = v,
                    _ => s.objective = Some(v),
                }
            }
        }
        Ok(())
    }

    /// The flat model, once every segment is read. Long on purpose: each
    /// part of the model (variables, rows, objective, suffixes) is read off
    /// the segments in the order AMPL's format defines them.
    pub(super) fn finish(
        mut self,
        path: &str,
        file: FileId,
        names: &Names,
        sources: Sources,
    ) -> R<NlProblem> {
        let (n, m) = (self.h.n_vars, self.h.n_cons);
        let span = |at: usize, fallback: usize| {
            let at = if at == usize::MAX { fallback } else { at };
            Span::new(file, at, at + 1)
        };
        if n == 0 {
            return Err(Fail {
                offset: 0,
                message: "the problem has no variables".into(),
            });
        }
        if !self.seen_b {
            return Err(Fail {
                offset: self.header_end,
                message: "the file has no b segment (variable bounds)".into(),
            });
        }
        if m > 0 && !self.seen_r {
            return Err(Fail {
                offset: self.header_end,
                message: "the file has no r segment (constraint ranges)".into(),
            });
        }
        let mut vars = Vec::with_capacity(n);
        for j in 0..n {
            let (lo, hi) = (self.var_lo[j], self.var_hi[j]);
            if lo > hi {
                return Err(Fail {
                    offset: self.var_at[j],
                    message: format!("variable {j}: lower bound {lo} is above upper bound {hi}"),
                });
            }
            vars.push(Var {
                name: names
                    .cols
                    .get(j)
                    .cloned()
                    .unwrap_or_else(|| format!("x[{j}]")),
                kind: VarKind::Decision,
                lo,
                hi,
                init: self.x0[j],
                soft: None,
                unit: None,
                scale: None,
                span: span(self.var_at[j], self.header_end),
            });
        }
        let mut constraints = Vec::with_capacity(m);
        for i in 0..m {
            let (lo, hi) = (self.con_lo[i], self.con_hi[i]);
            if lo > hi {
                return Err(Fail {
                    offset: self.con_at[i],
                    message: format!("constraint {i}: lower bound {lo} is above upper bound {hi}"),
                });
            }
            let lin = std::mem::take(&mut self.con_lin[i]);
            constraints.push(Constraint {
                name: names
                    .rows
                    .get(i)
                    .cloned()
                    .unwrap_or_else(|| format!("c[{i}]")),
                expr: body(self.con_body[i].take(), &lin),
                lo,
                hi,
                soft: None,
                scale: None,
                span: span(self.con_at[i], self.header_end),
            });
        }
        let objective = (self.h.n_objs > 0).then(|| {
            let lin = std::mem::take(&mut self.obj_lin[0]);
            Objective {
                name: names
                    .rows
                    .get(m)
                    .cloned()
                    .unwrap_or_else(|| "objective".to_string()),
                sense: if self.obj_max[0] {
                    Sense::Maximize
                } else {
                    Sense::Minimize
                },
                expr: body(self.obj_body[0].take(), &lin),
                span: span(self.obj_at[0], 0),
            }
        });
        let mut warnings = Vec::new();
        if self.h.n_objs > 1 {
            warnings.push(format!(
                "the problem has {} objectives: nmpcc optimizes the first",
                self.h.n_objs
            ));
        }
        if self.h.n_integer > 0 {
            warnings.push(format!(
                "{} variables are integer or binary: nmpcc solves the continuous relaxation",
                self.h.n_integer
            ));
        }
        let stem = std::path::Path::new(path)
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| path.to_string());
        // The scaling_factor suffix is the model's `scale` (a factor of 1
        // where the suffix gives none). A non-positive or non-finite factor
        // is dropped with a warning: IPOPT rejects such a file.
        if let Some(sc) = &self.scaling {
            let mut dropped = 0;
            let mut factor = |v: Option<&f64>| match v.copied() {
                Some(f) if f > 0.0 && f.is_finite() => (f != 1.0).then_some(f),
                Some(_) => {
                    dropped += 1;
                    None
                }
                None => None,
            };
            for (j, v) in vars.iter_mut().enumerate() {
                v.scale = factor(sc.vars.get(j));
            }
            for (i, c) in constraints.iter_mut().enumerate() {
                c.scale = factor(sc.cons.get(i));
            }
            if dropped > 0 {
                warnings.push(format!(
                    "{dropped} scaling_factor values are not positive and finite; \
                     those variables and constraints are not scaled"
                ));
            }
        }
        let model = Model {
            name: stem,
            description: self.h.title.clone(),
            span: Span::new(file, 0, 1),
            vars,
            params: Vec::new(),
            equations: Vec::new(),
            costs: Vec::new(),
            constraints,
            objective,
            setpoint: None,
            setpoint_span: None,
            scenarios: Vec::new(),
            overrides: Vec::new(),
            time_unit: None,
        };
        Ok(NlProblem {
            model,
            sources,
            header: self.h,
            duals: self.duals,
            scaling: self.scaling,
            exact_vars: self.exact_vars,
            exact_rows: self.exact_rows,
            warnings,
        })
    }
}

/// `k` lines `index coefficient` (J, G, V segments).
fn linear_terms(inp: &mut Input, k: usize, n: usize) -> R<Vec<(u32, f64)>> {
    if k > n || k > inp.remaining() {
        return inp.fail(format!(
            "{k} linear terms, but the problem has {n} variables"
        ));
    }
    let mut out = Vec::with_capacity(k);
    for _ in 0..k {
        let j = inp.index(n, "variable")?;
        let c = inp.double()?;
        inp.end_line()?;
        if !c.is_finite() {
            return inp.fail(format!("coefficient {c} of variable {j}"));
        }
        out.push((j as u32, c));
    }
    Ok(out)
}

/// One line of a `b` or `r` segment: a type 0-4 and its numbers.
fn bounds(inp: &mut Input, constraint: bool) -> R<(f64, f64)> {
    let t = inp.char()?;
    let (lo, hi) = match t {
        b'0' => {
            let lo = inp.double()?;
            let hi = inp.double()?;
            (bound_value(inp, lo)?, bound_value(inp, hi)?)
        }
        b'1' => {
            let hi = inp.double()?;
            (f64::NEG_INFINITY, bound_value(inp, hi)?)
        }
        b'2' => {
            let lo = inp.double()?;
            (bound_value(inp, lo)?, f64::INFINITY)
        }
        b'3' => (f64::NEG_INFINITY, f64::INFINITY),
        b'4' => {
            let v = inp.double()?;
            let v = bound_value(inp, v)?;
            if v.is_infinite() {
                return inp.fail("an equality to an infinite value");
            }
            (v, v)
        }
        b'5' if constraint => {
            return inp
                .fail("a complementarity condition (range type 5): nmpcc does not solve MPECs")
        }
        other => {
            return inp.fail(format!(
                "expected a bound type 0 to 4, found `{}`",
                super::input::show(&[other])
            ))
        }
    };
    inp.end_line()?;
    Ok((lo, hi))
}

/// `x` and `d` segments: a count, then `index value` lines.
fn values(inp: &mut Input, count: usize, what: &str) -> R<Vec<(usize, f64)>> {
    let k = inp.uint()?;
    if k > count || k > inp.remaining() {
        return inp.fail(format!("{k} initial values for {count} {what}s"));
    }
    inp.end_line()?;
    let mut out = Vec::with_capacity(k);
    for _ in 0..k {
        let i = inp.index(count, what)?;
        let v = inp.double()?;
        inp.end_line()?;
        out.push((i, v));
    }
    Ok(out)
}
