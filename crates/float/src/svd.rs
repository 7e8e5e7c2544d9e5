//! Kernel basis and minimum-norm solution through faer's SVD.
//!
//! Both use TḠ (origin at the contact centroid, unit spread; see `prepare`), never the
//! column-normalized matrix: ker(TḠ) = ker(Ḡ), and the minimum-norm point of
//! U = {y : TḠ y = −Tw} is the same point −Ḡ†w, while TḠ is better conditioned than Ḡ
//! when the contacts sit far from the origin. The numerical rank r comes from the
//! crate's independence tests ([`crate::basis::rank`]), so these agree with `bound`.

use crate::prepare::Prepared;
use crate::FloatError;
use faer::Mat;

/// TḠ as a 3 × 2k faer matrix. O(k).
fn matrix(prep: &Prepared) -> Mat<f64> {
    Mat::from_fn(3, prep.raw.len(), |i, j| prep.raw[j][i])
}

/// The last 2k − r right singular vectors: an orthonormal basis of ker Ḡ, as columns of
/// E (each of length 2k). O(k³) for the full SVD.
pub(crate) fn kernel_basis(prep: &Prepared, rank: usize) -> Result<Vec<Vec<f64>>, FloatError> {
    let svd = matrix(prep).svd().map_err(|_| FloatError::NoConvergence)?;
    let v = svd.V();
    let n = prep.raw.len();
    let columns: Vec<Vec<f64>> = (rank.min(n)..n)
        .map(|c| (0..n).map(|r| v[(r, c)] + 0.0).collect())
        .collect();
    if columns.iter().flatten().all(|x| x.is_finite()) {
        Ok(columns)
    } else {
        Err(FloatError::NonFinite("kernel basis".into()))
    }
}

/// −Ḡ†w = −V_r S_r⁻¹ U_rᵀ (Tw), keeping the r largest singular values. O(k).
pub(crate) fn min_norm_solution(prep: &Prepared, rank: usize) -> Result<Vec<f64>, FloatError> {
    let svd = matrix(prep)
        .thin_svd()
        .map_err(|_| FloatError::NoConvergence)?;
    let (u, s, v) = (svd.U(), svd.S().column_vector(), svd.V());
    let n = prep.raw.len();
    let w = prep.raw_wrench;
    let mut y = vec![0.0; n];
    for i in 0..rank.min(s.nrows()) {
        let sigma = s[i];
        if sigma.is_nan() || sigma <= 0.0 {
            return Err(FloatError::NoConvergence);
        }
        let coefficient = -(u[(0, i)] * w[0] + u[(1, i)] * w[1] + u[(2, i)] * w[2]) / sigma;
        for (j, yj) in y.iter_mut().enumerate() {
            *yj += coefficient * v[(j, i)];
        }
    }
    if y.iter().all(|x| x.is_finite()) {
        Ok(y.into_iter().map(|x| x + 0.0).collect())
    } else {
        Err(FloatError::NonFinite("minimum-norm solution".into()))
    }
}
