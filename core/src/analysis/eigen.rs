//! Eigenvalues and right eigenvectors of a general real square matrix.
//!
//! Method: faer's real eigen-decomposition (Hessenberg reduction, multishift QR with aggressive
//! early deflation and exceptional shifts, eigenvectors by back-substitution on the real Schur
//! form, as LAPACK's `dgeev`). Cost O(n³). Backward stable: the eigenvalues are exact for a
//! matrix within a few ε‖A‖ of `A`.
//!
//! Before, nalgebra's Parlett–Reinsch balancing and Schur iteration were used. On the Floquet
//! monodromy matrices of the seed helicopter (30×30 and 38×38, nearly decoupled rows) the
//! balancing scaled one coordinate by 7e66, and the Schur iteration did not converge, which left
//! the page's stability scans empty (the tests keep those matrices). The balancing is not
//! needed for accuracy relative to ‖A‖, which is what the tests hold the solver to.
//!
//! | symbol | meaning |
//! |---|---|
//! | λ_k | eigenvalue k (1/s for a state matrix) |
//! | v_k | right eigenvector, unit 2-norm, largest component real and positive |

use super::AnalysisError;
use faer::Par;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{self, ComputeEigenvectors};
use nalgebra::{Complex, DMatrix};

/// A complex number in f64.
pub type C64 = Complex<f64>;

/// Eigenvalues and right eigenvectors of a real matrix.
#[derive(Clone, Debug)]
pub struct EigenDecomposition {
    /// Eigenvalues λ_k, complex pairs adjacent (positive imaginary part first).
    pub values: Vec<C64>,
    /// Right eigenvectors as columns (column k belongs to `values[k]`), unit 2-norm.
    pub vectors: DMatrix<C64>,
}

/// Checks that every entry of `m` is finite.
pub(crate) fn check_finite(name: &'static str, m: &DMatrix<f64>) -> Result<(), AnalysisError> {
    for c in 0..m.ncols() {
        for r in 0..m.nrows() {
            if !m[(r, c)].is_finite() {
                return Err(AnalysisError::NonFiniteMatrix {
                    name,
                    row: r,
                    col: c,
                });
            }
        }
    }
    Ok(())
}

/// Eigenvalues only (no eigenvectors) of a real square matrix, complex pairs adjacent (positive
/// imaginary part first).
pub fn eigenvalues(a: &DMatrix<f64>) -> Result<Vec<C64>, AnalysisError> {
    check_square_finite(a)?;
    let n = a.nrows();
    let mut values = faer::MatRef::from_column_major_slice(a.as_slice(), n, n)
        .eigenvalues()
        .map_err(|_| AnalysisError::EigenNotConverged { dim: n })?;
    check_values(&values)?;
    order_pairs(&mut values, |_, _| {});
    Ok(values)
}

/// Eigenvalues and right eigenvectors of a real square matrix `a`.
///
/// Returns [`AnalysisError::NonFiniteMatrix`] for a NaN or infinite entry and
/// [`AnalysisError::EigenNotConverged`] if the QR iteration stalls.
pub fn eigen_decomposition(a: &DMatrix<f64>) -> Result<EigenDecomposition, AnalysisError> {
    check_square_finite(a)?;
    let n = a.nrows();
    // faer's real decomposition on a view of `a` (column-major, like nalgebra's storage), one
    // thread: the values as real and imaginary parts, a complex pair's vectors as the real and
    // imaginary parts of the first (LAPACK's layout), turned into complex columns here.
    let a_view = faer::MatRef::from_column_major_slice(a.as_slice(), n, n);
    let (mut s_re, mut s_im) = (faer::diag::Diag::zeros(n), faer::diag::Diag::zeros(n));
    let mut u_real = faer::Mat::<f64>::zeros(n, n);
    let params = Default::default();
    let mut scratch = MemBuffer::new(evd::evd_scratch::<f64>(
        n,
        ComputeEigenvectors::No,
        ComputeEigenvectors::Yes,
        Par::Seq,
        params,
    ));
    evd::evd_real(
        a_view,
        s_re.as_mut(),
        s_im.as_mut(),
        None,
        Some(u_real.as_mut()),
        Par::Seq,
        MemStack::new(&mut scratch),
        params,
    )
    .map_err(|_| AnalysisError::EigenNotConverged { dim: n })?;
    let mut values = Vec::with_capacity(n);
    let mut vectors = DMatrix::<C64>::zeros(n, n);
    let mut k = 0;
    while k < n {
        let (re, im) = (s_re[k], s_im[k]);
        if im != 0.0 && k + 1 == n {
            // A complex value needs its conjugate next: not a real Schur form's output.
            return Err(AnalysisError::EigenNotConverged { dim: n });
        }
        if im == 0.0 {
            values.push(C64::new(re, im));
            for (r, out) in vectors.column_mut(k).iter_mut().enumerate() {
                *out = C64::new(u_real[(r, k)], 0.0);
            }
            k += 1;
        } else {
            values.push(C64::new(re, im));
            values.push(C64::new(re, -im));
            for r in 0..n {
                let (x, y) = (u_real[(r, k)], u_real[(r, k + 1)]);
                vectors[(r, k)] = C64::new(x, y);
                vectors[(r, k + 1)] = C64::new(x, -y);
            }
            k += 2;
        }
    }
    check_values(&values)?;
    order_pairs(&mut values, |i, j| vectors.swap_columns(i, j));
    for k in 0..n {
        normalize_phase(&mut vectors.column_mut(k));
    }
    // The second of a complex pair is exactly the conjugate of the first.
    for k in 1..n {
        if values[k].im < 0.0 && values[k] == values[k - 1].conj() {
            for r in 0..n {
                vectors[(r, k)] = vectors[(r, k - 1)].conj();
            }
        }
    }
    if vectors
        .iter()
        .any(|c| !c.re.is_finite() || !c.im.is_finite())
    {
        return Err(AnalysisError::EigenNotConverged { dim: n });
    }
    Ok(EigenDecomposition { values, vectors })
}

/// Checks that `a` is square and finite.
fn check_square_finite(a: &DMatrix<f64>) -> Result<(), AnalysisError> {
    let n = a.nrows();
    if a.ncols() != n {
        return Err(AnalysisError::DimensionMismatch {
            what: "eigen-decomposition of a non-square matrix (columns)".into(),
            expected: n,
            got: a.ncols(),
        });
    }
    check_finite("A", a)
}

fn check_values(values: &[C64]) -> Result<(), AnalysisError> {
    if values
        .iter()
        .any(|v| !v.re.is_finite() || !v.im.is_finite())
    {
        return Err(AnalysisError::EigenNotConverged { dim: values.len() });
    }
    Ok(())
}

/// Puts each complex-conjugate pair next to each other with the positive imaginary part first,
/// calling `swap(i, j)` for every exchange of entries `i` and `j` (to reorder eigenvectors too).
fn order_pairs(values: &mut [C64], mut swap: impl FnMut(usize, usize)) {
    let n = values.len();
    let mut k = 0;
    while k < n {
        let v = values[k];
        if v.im == 0.0 {
            k += 1;
            continue;
        }
        // Find the partner (exact conjugate from a real 2×2 block, else the nearest one).
        let partner = (k + 1..n)
            .filter(|&j| values[j].im.signum() == -v.im.signum())
            .min_by(|&i, &j| {
                (values[i] - v.conj())
                    .norm()
                    .total_cmp(&(values[j] - v.conj()).norm())
            });
        let Some(j) = partner else {
            k += 1;
            continue;
        };
        if j != k + 1 {
            values.swap(k + 1, j);
            swap(k + 1, j);
        }
        if values[k].im < 0.0 {
            values.swap(k, k + 1);
            swap(k, k + 1);
        }
        k += 2;
    }
}

/// Scales a complex vector to unit 2-norm with its largest-magnitude component real positive.
pub(crate) fn normalize_phase<S>(v: &mut nalgebra::Matrix<C64, nalgebra::Dyn, nalgebra::U1, S>)
where
    S: nalgebra::StorageMut<C64, nalgebra::Dyn, nalgebra::U1>,
{
    let mut imax = 0;
    let mut vmax = 0.0;
    let mut norm2 = 0.0;
    for (i, c) in v.iter().enumerate() {
        let m = c.norm_sqr();
        norm2 += m;
        if m > vmax {
            vmax = m;
            imax = i;
        }
    }
    if norm2 == 0.0 {
        return;
    }
    let phase = v[imax].conj() / v[imax].norm();
    let scale = phase / norm2.sqrt();
    for c in v.iter_mut() {
        *c *= scale;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn residual(a: &DMatrix<f64>, e: &EigenDecomposition) -> f64 {
        let ac = a.map(|x| C64::new(x, 0.0));
        let mut worst = 0.0_f64;
        for k in 0..e.values.len() {
            let v = e.vectors.column(k);
            let r = &ac * v - v * e.values[k];
            worst = worst.max(r.norm());
        }
        worst
    }

    fn sorted(mut v: Vec<C64>) -> Vec<C64> {
        v.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
        v
    }

    /// Damped oscillator x'' + 2ζω x' + ω² x = 0: λ = −ζω ± iω√(1−ζ²).
    #[test]
    fn damped_oscillator_eigenpairs() {
        let (w, z) = (3.0_f64, 0.1_f64);
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, -2.0 * z * w]);
        let e = eigen_decomposition(&a).unwrap();
        let got = sorted(e.values.clone());
        let wd = w * (1.0 - z * z).sqrt();
        assert!((got[0] - C64::new(-z * w, -wd)).norm() < 1e-12);
        assert!((got[1] - C64::new(-z * w, wd)).norm() < 1e-12);
        assert!(residual(&a, &e) < 1e-12);
    }

    /// Chain wall–k–m–k–m, undamped: ω² = (k/m)(3 ∓ √5)/2.
    #[test]
    fn two_mass_chain_frequencies() {
        let (k, m) = (40.0, 2.0);
        #[rustfmt::skip]
        let a = DMatrix::from_row_slice(4, 4, &[
            0.0, 0.0, 1.0, 0.0,
            0.0, 0.0, 0.0, 1.0,
            -2.0 * k / m, k / m, 0.0, 0.0,
            k / m, -k / m, 0.0, 0.0,
        ]);
        let e = eigen_decomposition(&a).unwrap();
        let mut im: Vec<f64> = e
            .values
            .iter()
            .filter(|v| v.im > 0.0)
            .map(|v| v.im)
            .collect();
        im.sort_by(f64::total_cmp);
        let w1 = ((k / m) * (3.0 - 5.0_f64.sqrt()) / 2.0).sqrt();
        let w2 = ((k / m) * (3.0 + 5.0_f64.sqrt()) / 2.0).sqrt();
        assert_eq!(im.len(), 2);
        assert!((im[0] - w1).abs() < 1e-10 * w2);
        assert!((im[1] - w2).abs() < 1e-10 * w2);
        for v in &e.values {
            assert!(v.re.abs() < 1e-10 * w2);
        }
        assert!(residual(&a, &e) < 1e-10);
    }

    /// A non-normal, badly scaled random-like matrix: A v = λ v holds to round-off.
    #[test]
    fn eigenvectors_satisfy_definition_on_a_general_matrix() {
        let n = 12;
        let mut a = DMatrix::<f64>::zeros(n, n);
        let mut s = 12345u64;
        for c in 0..n {
            for r in 0..n {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let u = (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                a[(r, c)] = u * 10f64.powi((r as i32 % 4) - (c as i32 % 3));
            }
        }
        let e = eigen_decomposition(&a).unwrap();
        let scale = a.norm();
        assert!(
            residual(&a, &e) < 1e-10 * scale,
            "residual {}",
            residual(&a, &e)
        );
        let tr: f64 = a.trace();
        let sum: C64 = e.values.iter().sum();
        assert!((sum.re - tr).abs() < 1e-10 * scale && sum.im.abs() < 1e-10 * scale);
    }

    /// A Jordan block (defective): the eigenvalues are still found; NaN input is a named error.
    #[test]
    fn defective_and_non_finite_matrices() {
        let a = DMatrix::from_row_slice(3, 3, &[0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
        let e = eigen_decomposition(&a).unwrap();
        for v in &e.values {
            assert!(v.norm() < 1e-12);
        }
        assert!(
            e.vectors
                .iter()
                .all(|c| c.re.is_finite() && c.im.is_finite())
        );
        let mut b = a.clone();
        b[(1, 2)] = f64::NAN;
        assert_eq!(
            eigen_decomposition(&b).unwrap_err(),
            AnalysisError::NonFiniteMatrix {
                name: "A",
                row: 1,
                col: 2
            }
        );
    }
}
