//! Check of faer 0.24.4 sparse `SymbolicCholesky::factorize_numeric_intranode_lblt`
//! on small random KKT matrices K = [[H, J^T], [J, 0]] (n = 12 primal, m = 8 dual).
//!
//! Why nmpcc has its own pivoting factorization (docs/performance.md): faer's
//! sparse intranode LBLT against faer's dense LBLT and the eigenvalues.
//!
//! Run: cargo bench --bench faer_intranode_lblt          (summary table)
//!      cargo bench --bench faer_intranode_lblt -- -v    (also supernodes and pivots)
#![allow(non_snake_case)]

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::lblt::factor::{LbltParams, PivotingStrategy};
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, SymbolicCholesky, SymbolicCholeskyRaw,
    SymmetricOrdering,
};
use faer::sparse::linalg::{SupernodalThreshold, SymbolicSupernodalParams};
use faer::sparse::{SparseColMat, Triplet};
use faer::Auto;
use faer::{Mat, Par, Side};

const NP: usize = 12;
const ND: usize = 8;
const N: usize = NP + ND;

struct Rng(u64);
impl Rng {
    fn next_u64(&mut self) -> u64 {
        // splitmix64
        self.0 = self.0.wrapping_add(0x9E3779B97F4A7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
        z ^ (z >> 31)
    }
    fn unif(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn sym(&mut self) -> f64 {
        2.0 * self.unif() - 1.0
    }
}

#[derive(Clone, Copy, Debug)]
enum DiagKind {
    /// zero on a random half of H's diagonal
    SomeZero,
    /// H's diagonal identically zero
    AllZero,
    /// H's diagonal fully nonzero (random sign, H indefinite)
    FullNonzero,
    /// H symmetric positive definite (diagonally dominant) -- control
    Spd,
}

/// Dense K plus a flag per diagonal entry telling whether it is stored (even if zero).
fn make_kkt(seed: u64, kind: DiagKind) -> Mat<f64> {
    let mut rng = Rng(seed);
    let mut K = Mat::<f64>::zeros(N, N);
    // H: symmetric random sparse, density ~ 0.3 off the diagonal
    for j in 0..NP {
        for i in (j + 1)..NP {
            if rng.unif() < 0.3 {
                let v = rng.sym();
                K[(i, j)] = v;
                K[(j, i)] = v;
            }
        }
    }
    for i in 0..NP {
        let d = match kind {
            DiagKind::AllZero => 0.0,
            DiagKind::SomeZero => {
                if rng.unif() < 0.5 {
                    0.0
                } else {
                    rng.sym()
                }
            }
            DiagKind::FullNonzero => {
                let v = 0.2 + rng.unif();
                if rng.unif() < 0.5 {
                    -v
                } else {
                    v
                }
            }
            DiagKind::Spd => 0.0, // set below
        };
        K[(i, i)] = d;
    }
    if let DiagKind::Spd = kind {
        for i in 0..NP {
            let s: f64 = (0..NP).filter(|&k| k != i).map(|k| K[(i, k)].abs()).sum();
            K[(i, i)] = s + 1.0;
        }
    }
    // J: 8 x 12, J[r, r + shift] = 1 + u guarantees full row rank; plus ~25% random fill
    let shift = (rng.next_u64() % 5) as usize;
    for r in 0..ND {
        for c in 0..NP {
            if c == r + shift {
                K[(NP + r, c)] = 1.0 + rng.unif();
            } else if rng.unif() < 0.25 {
                K[(NP + r, c)] = rng.sym();
            }
            K[(c, NP + r)] = K[(NP + r, c)];
        }
    }
    K
}

/// Sparse triangle of K. `store_diag`: keep the (possibly zero) diagonal entries in the pattern.
fn to_sparse(K: &Mat<f64>, side: Side, store_diag: bool) -> SparseColMat<usize, f64> {
    let mut t = Vec::new();
    for j in 0..N {
        for i in 0..N {
            let keep_tri = match side {
                Side::Upper => i <= j,
                Side::Lower => i >= j,
            };
            if !keep_tri {
                continue;
            }
            if K[(i, j)] != 0.0 || (i == j && store_diag) {
                t.push(Triplet::new(i, j, K[(i, j)]));
            }
        }
    }
    SparseColMat::try_new_from_triplets(N, N, &t).unwrap()
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Layout {
    Simplicial,
    /// FORCE_SUPERNODAL, default relaxation
    SupDefault,
    /// FORCE_SUPERNODAL, relax = None (fundamental supernodes only)
    SupNoRelax,
    /// FORCE_SUPERNODAL, relax = [(usize::MAX, 1.0)] (amalgamate everything)
    SupFullRelax,
    /// FORCE_SUPERNODAL, default relaxation, LbltParams { pivoting: Full }
    SupDefaultFullPiv,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Ord_ {
    Amd,
    Identity,
}

type Inertia = (usize, usize, usize); // (+, -, zero-or-nonfinite)

fn inertia_from_blocks(d: &[f64], sub: &[f64]) -> Inertia {
    let (mut p, mut m, mut z) = (0, 0, 0);
    let mut j = 0;
    while j < d.len() {
        if j + 1 < d.len() && sub[j] != 0.0 {
            let (a, b, c) = (d[j], sub[j], d[j + 1]);
            let det = a * c - b * b;
            if !det.is_finite() {
                z += 2;
            } else if det < 0.0 {
                p += 1;
                m += 1;
            } else if det > 0.0 {
                if a + c > 0.0 {
                    p += 2
                } else {
                    m += 2
                }
            } else {
                z += 1;
                if a + c > 0.0 {
                    p += 1
                } else if a + c < 0.0 {
                    m += 1
                } else {
                    z += 1
                }
            }
            j += 2;
        } else {
            let x = d[j];
            if !x.is_finite() || x == 0.0 {
                z += 1
            } else if x > 0.0 {
                p += 1
            } else {
                m += 1
            }
            j += 1;
        }
    }
    (p, m, z)
}

struct SparseResult {
    layout_str: String,
    resid: f64,
    nan_factor: bool,
    nan_sol: bool,
    inertia: Inertia,
    ldlt_err: String,
    detail: String,
}

fn sparse_lblt(
    K: &Mat<f64>,
    side: Side,
    store_diag: bool,
    layout: Layout,
    ord: Ord_,
    b: &Mat<f64>,
) -> SparseResult {
    let A = to_sparse(K, side, store_diag);
    let full_relax: &[(usize, f64)] = &[(usize::MAX, 1.0)];
    let mut lblt_params: LbltParams = Auto::<f64>::auto();
    if layout == Layout::SupDefaultFullPiv {
        lblt_params.pivoting = PivotingStrategy::Full;
    }
    let params = CholeskySymbolicParams {
        supernodal_flop_ratio_threshold: match layout {
            Layout::Simplicial => SupernodalThreshold::FORCE_SIMPLICIAL,
            _ => SupernodalThreshold::FORCE_SUPERNODAL,
        },
        supernodal_params: match layout {
            Layout::SupNoRelax => SymbolicSupernodalParams { relax: None },
            Layout::SupFullRelax => SymbolicSupernodalParams {
                relax: Some(full_relax),
            },
            _ => SymbolicSupernodalParams::default(),
        },
        ..Default::default()
    };
    let ordering = match ord {
        Ord_::Amd => SymmetricOrdering::Amd,
        Ord_::Identity => SymmetricOrdering::Identity,
    };
    let symbolic: SymbolicCholesky<usize> =
        factorize_symbolic_cholesky(A.symbolic(), side, ordering, params).unwrap();

    let n = N;
    let mut L_values = vec![0.0f64; symbolic.len_val()];
    let mut subdiag = vec![0.0f64; n];
    let mut fwd = vec![0usize; n];
    let mut inv = vec![0usize; n];
    let par = Par::Seq;
    let mut mem = MemBuffer::new(StackReq::any_of(&[
        symbolic.factorize_numeric_intranode_lblt_scratch::<f64>(par, lblt_params.into()),
        symbolic.factorize_numeric_ldlt_scratch::<f64>(par, Default::default()),
        symbolic.solve_in_place_scratch::<f64>(1, par),
    ]));

    // ---- the call under test ----
    let lblt = symbolic.factorize_numeric_intranode_lblt(
        &mut L_values,
        &mut subdiag,
        &mut fwd,
        &mut inv,
        A.as_ref(),
        side,
        par,
        MemStack::new(&mut mem),
        lblt_params.into(),
    );
    let mut x = b.clone();
    lblt.solve_in_place_with_conj(faer::Conj::No, x.as_mut(), par, MemStack::new(&mut mem));
    // ------------------------------

    let nan_sol = x.col(0).iter().any(|v| !v.is_finite());
    let r = K * &x - b;
    let resid = r.norm_l2() / b.norm_l2();

    // Extract B (block diagonal) for the inertia and describe the layout
    let (d, sub, layout_str, detail) = match symbolic.raw() {
        SymbolicCholeskyRaw::Simplicial(s) => {
            let d: Vec<f64> = (0..n).map(|j| L_values[s.col_ptr()[j]]).collect();
            let dmin = d.iter().fold(f64::INFINITY, |a, v| a.min(v.abs()));
            let lmax = (0..n)
                .flat_map(|j| (s.col_ptr()[j] + 1..s.col_ptr()[j + 1]).map(|p| L_values[p].abs()))
                .fold(0.0f64, f64::max);
            (
                d,
                vec![0.0; n],
                "simplicial".to_string(),
                format!("min|d| {dmin:.2e}, max|L| {lmax:.2e}"),
            )
        }
        SymbolicCholeskyRaw::Supernodal(s) => {
            let (bg, en) = (s.supernode_begin(), s.supernode_end());
            let (rp, vp) = (s.col_ptr_for_row_idx(), s.col_ptr_for_val());
            let mut d = vec![0.0; n];
            let mut sizes = Vec::new();
            for k in 0..s.n_supernodes() {
                let nc = en[k] - bg[k];
                let nr = (rp[k + 1] - rp[k]) + nc;
                sizes.push(nc);
                for c in 0..nc {
                    d[bg[k] + c] = L_values[vp[k] + c * nr + c];
                }
            }
            let n2 = (0..n).filter(|&j| subdiag[j] != 0.0).count();
            // first supernode holding a zero / non-finite 1x1 pivot
            let mut first_bad = None;
            for k in 0..s.n_supernodes() {
                if (bg[k]..en[k]).any(|j| {
                    let in_2x2 = subdiag[j] != 0.0 || (j > bg[k] && subdiag[j - 1] != 0.0);
                    !d[j].is_finite() || (!in_2x2 && d[j] == 0.0)
                }) {
                    first_bad = Some((k, en[k] - bg[k]));
                    break;
                }
            }
            let detail = format!(
                "supernode sizes {:?}, 2x2 pivots {}, first bad (supernode, size) {:?}",
                sizes, n2, first_bad
            );
            (
                d,
                subdiag.clone(),
                format!("supernodal({})", s.n_supernodes()),
                detail,
            )
        }
    };
    let nan_factor =
        L_values.iter().any(|v| !v.is_finite()) || subdiag.iter().any(|v| !v.is_finite());
    let inertia = inertia_from_blocks(&d, &sub);

    // For comparison: faer's plain LDLT on the same symbolic (reports the zero pivot
    // that factorize_numeric_intranode_lblt silently discards in the simplicial branch).
    let mut Lv2 = vec![0.0f64; symbolic.len_val()];
    let ldlt_err = match symbolic.factorize_numeric_ldlt(
        &mut Lv2,
        A.as_ref(),
        side,
        Default::default(),
        par,
        MemStack::new(&mut mem),
        Default::default(),
    ) {
        Ok(_) => "ok".to_string(),
        Err(e) => format!("{e:?}"),
    };

    SparseResult {
        layout_str,
        resid,
        nan_factor,
        nan_sol,
        inertia,
        ldlt_err,
        detail,
    }
}

fn main() {
    let verbose = std::env::args().any(|a| a == "-v");
    let mut cases: Vec<(String, u64, DiagKind)> = Vec::new();
    for s in 1..=6u64 {
        cases.push((
            format!("claim#{s} (H diag half zero)"),
            1000 + s,
            DiagKind::SomeZero,
        ));
    }
    cases.push(("H diag all zero #1".into(), 2001, DiagKind::AllZero));
    cases.push(("H diag all zero #2".into(), 2002, DiagKind::AllZero));
    cases.push((
        "H diag nonzero, indefinite".into(),
        3001,
        DiagKind::FullNonzero,
    ));
    cases.push(("H SPD (control)".into(), 4001, DiagKind::Spd));

    let mut summary: Vec<String> = Vec::new();
    let layouts = [
        Layout::Simplicial,
        Layout::SupDefault,
        Layout::SupNoRelax,
        Layout::SupFullRelax,
        Layout::SupDefaultFullPiv,
    ];
    let ords = [Ord_::Amd, Ord_::Identity];

    for (name, seed, kind) in &cases {
        let K = make_kkt(*seed, *kind);
        let mut rng = Rng(seed ^ 0xABCDEF);
        let b = Mat::<f64>::from_fn(N, 1, |_, _| rng.sym());

        // exact inertia from dense eigenvalues
        let ev = K.self_adjoint_eigenvalues(Side::Lower).unwrap();
        let emax = ev.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let tol = 1e-10 * emax;
        let ein = (
            ev.iter().filter(|&&v| v > tol).count(),
            ev.iter().filter(|&&v| v < -tol).count(),
            ev.iter().filter(|&&v| v.abs() <= tol).count(),
        );
        let emin = ev.iter().fold(f64::INFINITY, |a, v| a.min(v.abs()));

        // dense LBLT
        let dl = K.lblt(Side::Lower);
        let xd = dl.solve(&b);
        let rd = (&K * &xd - &b).norm_l2() / b.norm_l2();
        let dd: Vec<f64> = (0..N).map(|i| dl.B_diag()[i]).collect();
        let ds: Vec<f64> = (0..N).map(|i| dl.B_subdiag()[i]).collect();
        let din = inertia_from_blocks(&dd, &ds);
        let dnan = xd.col(0).iter().any(|v| !v.is_finite()) || dd.iter().any(|v| !v.is_finite());

        let hz = (0..NP).filter(|&i| K[(i, i)] == 0.0).count();
        println!(
            "\n=== {name}: seed {seed}, {hz}/12 zeros on diag(H); eig inertia (+,-,0) = {:?}, min|eig| = {:.2e}",
            ein, emin
        );
        println!(
            "  dense Mat::lblt            : resid {:9.2e}  NaN {:5}  inertia {:?}",
            rd, dnan, din
        );
        for &store_diag in &[true, false] {
            for &ord in &ords {
                for &layout in &layouts {
                    let r = sparse_lblt(&K, Side::Upper, store_diag, layout, ord, &b);
                    let ok = r.resid < 1e-10;
                    println!(
                        "  sparse {:<12} {:<8} {:<13} diag {:<6}: resid {:9.2e}  NaN(factor {:5}, x {:5})  inertia {:?}{}  ldlt: {}{}",
                        format!("{:?}", layout).replace("SupDefaultFullPiv", "SupDefFullPiv"),
                        format!("{:?}", ord),
                        r.layout_str,
                        if store_diag { "stored" } else { "absent" },
                        r.resid,
                        r.nan_factor,
                        r.nan_sol,
                        r.inertia,
                        if ok { "" } else { "  <-- FAIL" },
                        r.ldlt_err,
                        if verbose && !r.detail.is_empty() { format!("  [{}]", r.detail) } else { String::new() }
                    );
                }
            }
        }
        {
            let f = |l: Layout, o: Ord_| {
                let r = sparse_lblt(&K, Side::Upper, true, l, o, &b);
                format!(
                    "{:>8.1e} {:<3} {:<11}",
                    r.resid,
                    match (r.nan_factor, r.nan_sol) {
                        (true, _) => "F",
                        (false, true) => "x",
                        _ => "-",
                    },
                    format!("{:?}", r.inertia).replace(' ', "")
                )
            };
            summary.push(format!(
                "{:<27} {:<11} {:>8.1e} {:<11} | {} | {} | {} | {}",
                name,
                format!("{:?}", ein).replace(' ', ""),
                rd,
                format!("{:?}", din).replace(' ', ""),
                f(Layout::Simplicial, Ord_::Amd),
                f(Layout::SupDefault, Ord_::Amd),
                f(Layout::Simplicial, Ord_::Identity),
                f(Layout::SupDefault, Ord_::Identity),
            ));
        }
        // side check: Lower triangle / Side::Lower must give the same as Upper
        let a = sparse_lblt(&K, Side::Upper, true, Layout::SupDefault, Ord_::Amd, &b);
        let c = sparse_lblt(&K, Side::Lower, true, Layout::SupDefault, Ord_::Amd, &b);
        println!(
            "  side check (SupDefault/Amd): Upper resid {:.2e}, Lower resid {:.2e}",
            a.resid, c.resid
        );
    }
    println!("\nSUMMARY (Side::Upper, diagonal stored; NaN: F = factor has NaN/Inf, x = only solution, - = none)");
    println!(
        "{:<27} {:<11} {:>8} {:<11} | {:<24} | {:<24} | {:<24} | {:<24}",
        "matrix",
        "eig(+,-,0)",
        "dense-r",
        "dense-in",
        "simplicial/AMD r,NaN,in",
        "supernodal/AMD",
        "simplicial/Identity",
        "supernodal/Identity"
    );
    for l in &summary {
        println!("{l}");
    }
}
