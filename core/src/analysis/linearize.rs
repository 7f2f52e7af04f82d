//! Linearization by central differences in the tangent space of the state, and the operating
//! points it is taken about (the given state, a simulated state, a Newton equilibrium).
//!
//! | symbol | meaning | unit |
//! |---|---|---|
//! | x₀ | operating state (manifold, quaternions included) | SI |
//! | δx | tangent perturbation, x = x₀ ⊕ δx | SI |
//! | h_j | step for tangent column j: `rel_step · max(1, scale_j)` | unit of component j |
//! | A_{·j} | (f(x₀ ⊕ h_j e_j) − f(x₀ ⊕ −h_j e_j)) / 2h_j, f the tangent derivative | 1/s |

use super::{AnalysisError, LinearModel};
use crate::integrate::{Rk4, System};
pub use crate::models::Linearizable;
use nalgebra::{DMatrix, DVector};

/// Options of [`linearize`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearizeOptions {
    /// Relative central-difference step; h_j = rel_step · max(1, scale_j). Default 1e-6 (about
    /// ε^(1/3) times a unit scale, balancing truncation and round-off errors).
    pub rel_step: f64,
}

impl Default for LinearizeOptions {
    fn default() -> Self {
        Self { rel_step: 1e-6 }
    }
}

/// Scratch for repeated linearizations of one model (no allocation per column).
struct Scratch {
    xp: Vec<f64>,
    xm: Vec<f64>,
    dx: Vec<f64>,
    fp: Vec<f64>,
    fm: Vec<f64>,
    yp: Vec<f64>,
    ym: Vec<f64>,
    u: Vec<f64>,
}

/// Checks that every component of x is finite, naming the first bad one.
pub fn check_state<S: System + ?Sized>(sys: &S, x: &[f64]) -> Result<(), AnalysisError> {
    if x.len() != sys.state_len() {
        return Err(AnalysisError::DimensionMismatch {
            what: "operating state".into(),
            expected: sys.state_len(),
            got: x.len(),
        });
    }
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Err(AnalysisError::NonFiniteOperatingPoint {
            component: sys.state_name(i),
            value: x[i],
        });
    }
    Ok(())
}

/// Linearizes `sys` about (t, x₀) at its current inputs: A, B, C, D by central differences.
///
/// The inputs are restored afterwards. Errors: a non-finite operating point, a failing
/// derivative, or a non-finite difference quotient (each names the component).
pub fn linearize<S: Linearizable + ?Sized>(
    sys: &mut S,
    t: f64,
    x0: &[f64],
    opts: &LinearizeOptions,
) -> Result<LinearModel, AnalysisError> {
    check_state(sys, x0)?;
    if !(opts.rel_step.is_finite() && opts.rel_step > 0.0 && opts.rel_step < 0.1) {
        return Err(AnalysisError::OutOfRange {
            name: "rel_step".into(),
            value: opts.rel_step,
            range: "(0, 0.1)".into(),
        });
    }
    if !t.is_finite() {
        return Err(AnalysisError::NonFiniteOperatingPoint {
            component: "time".into(),
            value: t,
        });
    }
    let ns = sys.state_len();
    let n = sys.tangent_len();
    let m = sys.input_len();
    let p = sys.output_len();
    let mut u0 = vec![0.0; m];
    sys.inputs(&mut u0);
    if let Some(i) = u0.iter().position(|v| !v.is_finite()) {
        return Err(AnalysisError::NonFiniteOperatingPoint {
            component: sys.input_name(i),
            value: u0[i],
        });
    }
    let mut s = Scratch {
        xp: vec![0.0; ns],
        xm: vec![0.0; ns],
        dx: vec![0.0; n],
        fp: vec![0.0; n],
        fm: vec![0.0; n],
        yp: vec![0.0; p],
        ym: vec![0.0; p],
        u: u0.clone(),
    };
    let mut a = DMatrix::zeros(n, n);
    let mut b = DMatrix::zeros(n, m);
    let mut c = DMatrix::zeros(p, n);
    let mut d = DMatrix::zeros(p, m);
    for j in 0..n {
        let h = opts.rel_step * sys.tangent_scale(x0, j).max(1.0);
        s.dx.fill(0.0);
        s.dx[j] = h;
        sys.retract(x0, &s.dx, &mut s.xp);
        s.dx[j] = -h;
        sys.retract(x0, &s.dx, &mut s.xm);
        sys.tangent_derivative_reusing(t, &s.xp, &mut s.fp)?;
        sys.tangent_derivative_reusing(t, &s.xm, &mut s.fm)?;
        sys.outputs(t, &s.xp, &mut s.yp)?;
        sys.outputs(t, &s.xm, &mut s.ym)?;
        let col_name = || sys.tangent_name(j);
        fill_column(
            &mut a,
            j,
            &s.fp,
            &s.fm,
            h,
            |r| sys.tangent_name(r),
            col_name,
        )?;
        fill_column(&mut c, j, &s.yp, &s.ym, h, |r| sys.output_name(r), col_name)?;
    }
    let result = (|| {
        for i in 0..m {
            let h = opts.rel_step * u0[i].abs().max(1.0);
            s.u.copy_from_slice(&u0);
            s.u[i] = u0[i] + h;
            sys.set_inputs(&s.u)?;
            sys.tangent_derivative_reusing(t, x0, &mut s.fp)?;
            sys.outputs(t, x0, &mut s.yp)?;
            s.u[i] = u0[i] - h;
            sys.set_inputs(&s.u)?;
            sys.tangent_derivative_reusing(t, x0, &mut s.fm)?;
            sys.outputs(t, x0, &mut s.ym)?;
            let col_name = || sys.input_name(i);
            fill_column(
                &mut b,
                i,
                &s.fp,
                &s.fm,
                h,
                |r| sys.tangent_name(r),
                col_name,
            )?;
            fill_column(&mut d, i, &s.yp, &s.ym, h, |r| sys.output_name(r), col_name)?;
        }
        Ok::<(), AnalysisError>(())
    })();
    let restored = sys.set_inputs(&u0);
    result?;
    restored?;
    Ok(LinearModel {
        time: t,
        operating_state: x0.to_vec(),
        operating_inputs: u0,
        state_names: (0..n).map(|j| sys.tangent_name(j)).collect(),
        input_names: (0..m).map(|i| sys.input_name(i)).collect(),
        output_names: (0..p).map(|i| sys.output_name(i)).collect(),
        a,
        b,
        c,
        d,
        equilibrium_residual: None,
    })
}

/// Jacobian of the tangent derivative only (the A matrix), reusing the caller's buffers; used
/// by sweeps and Newton iterations. `a` must be n×n.
pub fn state_jacobian<S: System + ?Sized>(
    sys: &mut S,
    t: f64,
    x0: &[f64],
    rel_step: f64,
    scale: impl Fn(&S, usize) -> f64,
    a: &mut DMatrix<f64>,
) -> Result<(), AnalysisError> {
    let ns = sys.state_len();
    let n = sys.tangent_len();
    let mut xp = vec![0.0; ns];
    let mut xm = vec![0.0; ns];
    let mut dx = vec![0.0; n];
    let mut fp = vec![0.0; n];
    let mut fm = vec![0.0; n];
    for j in 0..n {
        let h = rel_step * scale(sys, j).max(1.0);
        dx.fill(0.0);
        dx[j] = h;
        sys.retract(x0, &dx, &mut xp);
        dx[j] = -h;
        sys.retract(x0, &dx, &mut xm);
        sys.tangent_derivative_reusing(t, &xp, &mut fp)?;
        sys.tangent_derivative_reusing(t, &xm, &mut fm)?;
        fill_column(
            a,
            j,
            &fp,
            &fm,
            h,
            |r| sys.tangent_name(r),
            || sys.tangent_name(j),
        )?;
    }
    Ok(())
}

fn fill_column(
    m: &mut DMatrix<f64>,
    j: usize,
    fp: &[f64],
    fm: &[f64],
    h: f64,
    row_name: impl Fn(usize) -> String,
    col_name: impl Fn() -> String,
) -> Result<(), AnalysisError> {
    let inv = 0.5 / h;
    for r in 0..fp.len() {
        let v = (fp[r] - fm[r]) * inv;
        if !v.is_finite() {
            return Err(AnalysisError::NonFiniteJacobian {
                column: col_name(),
                row: row_name(r),
            });
        }
        m[(r, j)] = v;
    }
    Ok(())
}

/// Integrates `sys` from (t0, x) to t1 with fixed-step RK4 of step at most `dt`; x holds the
/// state at t1. Used to reach a simulated operating point.
pub fn simulate_to<S: System + ?Sized>(
    sys: &mut S,
    t0: f64,
    x: &mut [f64],
    t1: f64,
    dt: f64,
) -> Result<(), AnalysisError> {
    check_state(sys, x)?;
    if !(dt.is_finite() && dt > 0.0) {
        return Err(AnalysisError::OutOfRange {
            name: "dt".into(),
            value: dt,
            range: "(0, ∞) s".into(),
        });
    }
    if !(t1.is_finite() && t1 >= t0) {
        return Err(AnalysisError::OutOfRange {
            name: "time".into(),
            value: t1,
            range: format!("[{t0}, ∞) s"),
        });
    }
    let steps = ((t1 - t0) / dt).ceil() as usize;
    if steps == 0 {
        return Ok(());
    }
    let h = (t1 - t0) / steps as f64;
    let mut rk = Rk4::new(sys.state_len());
    for k in 0..steps {
        rk.step(sys, t0 + k as f64 * h, x, h)?;
    }
    Ok(())
}

/// Options of [`find_equilibrium`].
#[derive(Clone, Debug, PartialEq)]
pub struct EquilibriumOptions {
    /// Stop when the 2-norm of the (unfrozen) tangent rate is below this, SI units. Default 1e-9.
    pub tolerance: f64,
    /// Maximum Newton iterations. Default 50.
    pub max_iterations: usize,
    /// Tangent components held at their starting value, whose rate equations are also dropped
    /// from the residual (e.g. a rotor azimuth that keeps turning). Default none.
    pub frozen: Vec<usize>,
    /// Relative difference step of the Jacobian. Default 1e-6.
    pub rel_step: f64,
}

impl Default for EquilibriumOptions {
    fn default() -> Self {
        Self {
            tolerance: 1e-9,
            max_iterations: 50,
            frozen: Vec::new(),
            rel_step: 1e-6,
        }
    }
}

/// Result of [`find_equilibrium`].
#[derive(Clone, Debug, PartialEq)]
pub struct Equilibrium {
    /// The equilibrium state (length `state_len`).
    pub state: Vec<f64>,
    /// 2-norm of the unfrozen tangent rate there, SI units.
    pub residual: f64,
    /// Newton iterations used.
    pub iterations: usize,
}

/// The least-squares solution of J x = b through the SVD J = U Σ Vᵀ, the singular values at or
/// below `rel` of the largest dropped (a Newton step along the directions J determines, none
/// along a neutral one). faer's SVD: about twice as fast as nalgebra's at the 58 states of the
/// full helicopter, where it was two fifths of an equilibrium sweep.
fn truncated_svd_solve(
    j: &DMatrix<f64>,
    b: &DVector<f64>,
    rel: f64,
) -> Result<DVector<f64>, AnalysisError> {
    let (m, n) = (j.nrows(), j.ncols());
    let svd = faer::MatRef::from_column_major_slice(j.as_slice(), m, n)
        .svd()
        .map_err(|e| AnalysisError::Unsupported(format!("equilibrium Newton step: {e:?}")))?;
    let (u, s, v) = (svd.U(), svd.S().column_vector(), svd.V());
    let r = m.min(n);
    let smax = (0..r).map(|i| s[i]).fold(0.0, f64::max);
    let mut x = DVector::zeros(n);
    for i in 0..r {
        if s[i] > rel * smax {
            let c = (0..m).map(|k| u[(k, i)] * b[k]).sum::<f64>() / s[i];
            for k in 0..n {
                x[k] += c * v[(k, i)];
            }
        }
    }
    Ok(x)
}

/// Finds x with f(t, x) = 0 (except the frozen rows) by Newton's method in the tangent space,
/// with minimum-norm (SVD) steps so that neutral directions (rigid-body positions) stay put,
/// and step halving when the residual grows.
pub fn find_equilibrium<S: System + ?Sized>(
    sys: &mut S,
    t: f64,
    x_start: &[f64],
    opts: &EquilibriumOptions,
) -> Result<Equilibrium, AnalysisError> {
    check_state(sys, x_start)?;
    let n = sys.tangent_len();
    if let Some(&bad) = opts.frozen.iter().find(|&&j| j >= n) {
        return Err(AnalysisError::OutOfRange {
            name: "frozen tangent index".into(),
            value: bad as f64,
            range: format!("0..{n}"),
        });
    }
    let active: Vec<usize> = (0..n).filter(|j| !opts.frozen.contains(j)).collect();
    let k = active.len();
    let mut x = x_start.to_vec();
    let mut trial = x.clone();
    let mut f = vec![0.0; n];
    let mut a = DMatrix::zeros(n, n);
    let mut dx = vec![0.0; n];
    let residual = |sys: &mut S, x: &[f64], f: &mut [f64]| -> Result<f64, AnalysisError> {
        sys.tangent_derivative(t, x, f)?;
        let r = active.iter().map(|&j| f[j] * f[j]).sum::<f64>().sqrt();
        if r.is_finite() {
            Ok(r)
        } else {
            Err(AnalysisError::NonFiniteJacobian {
                column: "state".into(),
                row: "rate".into(),
            })
        }
    };
    let mut r = residual(sys, &x, &mut f)?;
    let scale_of = |x: &[f64], s: &S, j: usize| {
        if s.tangent_len() == s.state_len() {
            x[j].abs()
        } else {
            1.0
        }
    };
    for it in 0..opts.max_iterations {
        if r <= opts.tolerance {
            return Ok(Equilibrium {
                state: x,
                residual: r,
                iterations: it,
            });
        }
        let xs = x.clone();
        state_jacobian(
            sys,
            t,
            &xs,
            opts.rel_step,
            |s, j| scale_of(&xs, s, j),
            &mut a,
        )?;
        let j_act = DMatrix::from_fn(k, k, |r, c| a[(active[r], active[c])]);
        let rhs = DVector::from_fn(k, |r, _| -f[active[r]]);
        let step = truncated_svd_solve(&j_act, &rhs, 1e-10)?;
        let mut lambda = 1.0;
        loop {
            dx.fill(0.0);
            for (ii, &j) in active.iter().enumerate() {
                dx[j] = lambda * step[ii];
            }
            sys.retract(&x, &dx, &mut trial);
            sys.project(&mut trial);
            let rt = residual(sys, &trial, &mut f);
            match rt {
                Ok(rt) if rt < r || lambda < 1e-3 => {
                    x.copy_from_slice(&trial);
                    r = rt;
                    break;
                }
                _ if lambda < 1e-3 => {
                    return Err(AnalysisError::EquilibriumNotFound {
                        residual: r,
                        iterations: it + 1,
                        tolerance: opts.tolerance,
                    });
                }
                _ => lambda *= 0.5,
            }
        }
    }
    if r <= opts.tolerance {
        return Ok(Equilibrium {
            state: x,
            residual: r,
            iterations: opts.max_iterations,
        });
    }
    Err(AnalysisError::EquilibriumNotFound {
        residual: r,
        iterations: opts.max_iterations,
        tolerance: opts.tolerance,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A regular system is solved; a singular one gets the least-squares solution of least norm
    /// (nothing along the null direction), as the Newton step needs at a neutral direction.
    #[test]
    fn truncated_svd_solve_regular_and_singular() {
        let j = DMatrix::from_row_slice(3, 3, &[4.0, 1.0, 0.5, 1.0, 3.0, -1.0, 0.5, -1.0, 2.0]);
        let b = DVector::from_row_slice(&[1.0, -2.0, 3.0]);
        let x = truncated_svd_solve(&j, &b, 1e-10).unwrap();
        assert!((&j * &x - &b).amax() < 1e-13, "{x}");
        // Rank 2, rotated: J = R diag(2, 1, 0) Rᵀ with R a rotation about (1, 1, 1)/√3.
        let axis = nalgebra::Unit::new_normalize(nalgebra::Vector3::new(1.0, 1.0, 1.0));
        let r = nalgebra::Rotation3::from_axis_angle(&axis, 0.9).into_inner();
        let d = nalgebra::Matrix3::from_diagonal(&nalgebra::Vector3::new(2.0, 1.0, 0.0));
        let js = r * d * r.transpose();
        let j = DMatrix::from_column_slice(3, 3, js.as_slice());
        // b = J y + (a part along the null direction R e₃, which no x can reach).
        let y = nalgebra::Vector3::new(0.3, -0.7, 1.1);
        let null = r.column(2).into_owned();
        let bv = js * y + null * 0.5;
        let b = DVector::from_column_slice(bv.as_slice());
        let x = truncated_svd_solve(&j, &b, 1e-10).unwrap();
        // The least-norm least-squares solution: R diag(1/2, 1, 0) Rᵀ b.
        let pinv = r
            * nalgebra::Matrix3::from_diagonal(&nalgebra::Vector3::new(0.5, 1.0, 0.0))
            * r.transpose();
        let want = pinv * bv;
        for i in 0..3 {
            assert!((x[i] - want[i]).abs() < 1e-13, "{x} vs {want}");
        }
        assert!(x.dot(&DVector::from_column_slice(null.as_slice())).abs() < 1e-13);
    }
}
