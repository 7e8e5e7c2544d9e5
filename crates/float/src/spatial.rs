//! The f64 mirror of the three-dimensional engine (`polybound_geometry` with W = 6,
//! `polybound_signoff::spatial`): the
//! grasp matrix Ḡ (6 × 3k), its rank, the basic solutions and distinct vertices of P̄, the
//! topes of the arrangement {q ∈ R⁶ : ḡ_j · q = 0}, the pieces of P̄ with their dimensions and
//! facets, −Ḡ†w, and the sign-off with circular
//! friction cones. Same questions and conventions as the exact engine (docs/spatial.md),
//! answered in f64; nothing here is certified.
//!
//! # Conventions (docs/spatial.md)
//! Contact i has position p_i, inward normal n_i and tangent frame (u_i, v_i) (orthogonal,
//! right-handed, any nonzero lengths). Coordinates are interleaved per contact
//! (u_i, v_i, n_i): index 3i, 3i + 1, 3i + 2. The column of a direction v at p is
//! (v, p × v). A frictionless contact's u and v columns are zero and *inactive*: its u, v
//! coordinates are identically 0, no basis uses them and their sign in every tope is `0`.
//!
//! # Engine units
//! As in the planar mirror (`prepare`), the data are first brought to O(1) size by exact
//! changes of units that change no answer: torques about the contact centroid c with
//! lengths in units of the spread L = max |p_i − c| (Ḡ ↦ TḠ, w ↦ Tw with T invertible);
//! every active column divided by its length c_j (ŷ_j = c_j y_j); the wrench divided by
//! its length s_w. On output y_j = ŷ_j · s_w / c_j.
//!
//! # Tolerances (the one place for the 3-D mirror), all from ε = [`Tolerances::rel`]
//! Every test compares an O(1) quantity in engine units with ε, as the planar mirror does
//! (and for the same reason: ε = 1e-9 is ~10⁷ unit roundoffs, room for the condition
//! numbers of the small solves, yet far below any feature of data given to a few digits):
//! - **rank**: the number of singular values of the unit-column matrix Ĝ (faer's SVD) that
//!   exceed ε. The planar mirror's rule "r columns are independent iff their r-volume
//!   (|a × b|, |det|) exceeds ε" cannot be checked over all subsets cheaply in R⁶; the
//!   singular values are its matrix form (σ_min of a set of unit columns is ≤ its volume,
//!   σ_r of Ĝ is below ε iff Ĝ is within ε of rank r − 1 in the spectral norm).
//! - **balance**: for r < 6, U is empty iff ŵ is farther than ε from the span of the r left
//!   singular vectors ([`FloatError::Unbalanced`]).
//! - **bases**: a set B of r active columns is a basis iff its r-volume |det R| (Householder
//!   QR of the 6 × r matrix Ĝ_B) exceeds ε — for r = 2, 3 in the plane this is exactly the
//!   planar |a × b| > ε, |det| > ε rule. Its solution (least squares, R y = −Qᵀŵ) is kept
//!   iff |Ĝ_B ŷ_B + ŵ| ≤ ε · max(1, |ŷ_B|₁), the planar residual rule.
//! - **zeros and vertices**: per solution ζ(ŷ) = ε · max(1, |ŷ|∞); entries |ŷ_j| ≤ ζ are set
//!   to 0; two solutions are one vertex iff they differ by ≤ ε · max(1, |a|∞, |b|∞) in every
//!   coordinate (the planar `distinct_points`, reused).
//! - **topes**: a sign vector X is a tope iff the cell has margin > ε: the ℓ1 margin
//!   t*(X) = max { min_j X_j ĝ_j · q : |q|₁ ≤ 1 } exceeds ε (the planar rule "ĝ_j is nonzero on
//!   a unit direction x iff |ĝ_j · x| > ε", with the ℓ1 ball so that the test is one LP).
//!   Found incrementally ([`topes3`]); two unit columns with |ĝ_a ∓ ĝ_b|∞ ≤ ε are the same
//!   hyperplane (its sign is copied, no LP).
//! - **pieces**: computed from the snapped vertices as the planar `pieces` module does
//!   (every sign decision exact on snapped values); dimensions and facets use the rank rule
//!   above on the support's unit columns; a tope is an interior quadrant when its
//!   conforming vertices' support covers every active coordinate.
//! - **sign-off** ([`sign_off3`]): physical force scale F = max(F_y, F_0), the largest
//!   |n_i| |Δα_n|, |u_i| |Δα_u|, |v_i| |Δα_v| over the vertices (F_y) and the same over the preload
//!   (F_0). Contact i passes at force f = α_u u + α_v v + α_n n iff
//!   |n_i| α_n ≥ −τ_n and α_u²|u|² + α_v²|v|² ≤ μ²α_n²|n|² + τ_q, with
//!   τ_n = ε(1 + μ_i)F and τ_q = 2ε(1 + μ_i)²F² (a force computed to ≈ εF, squared, moves
//!   by ≈ 2εF²). Cones are closed, so a slack within its tolerance of 0 passes: the exact
//!   verdict of a boundary case is reproduced.
//! - **least preload scale**: per (vertex, contact) the λ ≥ 0 with λf0 + y in the cone are
//!   an interval, from the roots of Aλ² + Bλ + C (closed form, the cancellation-free
//!   variant); coefficients with |A| ≤ ε(1+μ)²F_0², |B| ≤ 2ε(1+μ)²F_0F_y, |C| ≤ ε(1+μ)²F_y²
//!   count as 0, the linear ones as in the planar mirror.
//!
//! # Cost
//! n = 3k columns (n_a active), r = rank ≤ 6. Rank: one SVD, O(n). Bases: C(n_a, r) QR
//! solves of O(36 r) each. Vertices: as the planar `distinct_points`. Topes: incremental,
//! one LP per (tope of the first m hyperplanes, m) whose witness point does not already
//! decide the new sign's other side, each LP m rows × (12 + m) columns: O(Σ_m T_m · LP)
//! with T_m ≤ 2 Σ_{i<6} C(m − 1, i) topes of m hyperplanes (18 804 at k = 6, 89 104 at k = 8).
//! Pieces: O(T · V · n) for the relative interiors, per maximal piece O(n) small SVDs.
//! Measured (test profile, one run, shared machine): k = 4 topes 0.03 s, bases 0.004 s;
//! k = 8 topes 9.7 s (87 392), bases 0.2 s (133 656).
//!
//! Why one file: not yet split; candidates: the engine stages — preparation and rank
//! (`Prepared3`, `prepare`, `rank_and_balance`, `rank3`), the bases (`solve_basis` …
//! `basic_solutions3`), the topes (`Cell`, `cell_witness`, `topes_prepared`, `topes3`), the
//! pieces and the bound (`pieces_prepared`, `min_norm_prepared`, `bound3`) and the sign-off
//! (`FloatSetup3` … `sign_off3`, `preload_scale3` and its interval helpers). The tolerances
//! above, which every stage uses, would stay here.

use crate::basis::{distinct_points, lexicographic, BasicSolution};
use crate::simplex::{minimize, LpOutcome, StandardLp};
use crate::{FloatError, Tolerances};
use faer::Mat;

/// A 6-vector: a wrench (f, τ) or a column of Ḡ.
pub type V6 = [f64; 6];

/// One contact in three dimensions (values as the exact engine has them, rounded).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatContact3 {
    pub position: [f64; 3],
    /// Into the object, any nonzero length.
    pub normal: [f64; 3],
    /// (u, v): orthogonal to the normal and to each other, right-handed.
    pub tangents: [[f64; 3]; 2],
    pub frictionless: bool,
}

/// k contacts in three dimensions.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatGrasp3 {
    pub contacts: Vec<FloatContact3>,
}

/// A basis (active column indices, ascending) and its basic solution y (length 3k).
pub type BasisSolution3 = (Vec<usize>, Vec<f64>);

/// The float bound for one wrench: rank, topes, vertices.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatBound3 {
    pub contacts: usize,
    pub rank: usize,
    /// Active coordinates (3k minus two per frictionless contact) minus the rank.
    pub kernel_dimension: usize,
    /// Sign strings over `+-0` (`0` exactly at inactive coordinates), sorted.
    pub topes: Vec<String>,
    /// Every accepted basis and its solution, in lexicographic order of the basis.
    pub basic_solutions: Vec<BasisSolution3>,
    /// The distinct vertices of P̄, sorted lexicographically by value.
    pub vertices: Vec<Vec<f64>>,
    /// Topes whose open orthant (over the active coordinates) U meets.
    pub interior_quadrants: usize,
    /// Maximal pieces U ∩ K̄_X, sorted by `signs` (byte order `+` < `-` < `0`).
    pub pieces: Vec<FloatPiece3>,
    /// −Ḡ†w, the minimum-norm point of U (faer's SVD of TḠ restricted to the rank).
    pub min_norm_solution: Vec<f64>,
}

/// One maximal piece of P̄ (as the planar `FloatPiece`).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatPiece3 {
    /// Relative-interior signs over `+-0`.
    pub signs: String,
    /// Affine dimension: |support| − rank(Ĝ_support).
    pub dimension: usize,
    /// Coordinates j whose face {y_j = 0} is nonempty and of dimension one less.
    pub facets: Vec<usize>,
    /// Vertices, sorted lexicographically by value.
    pub vertices: Vec<Vec<f64>>,
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot6(a: &V6, b: &V6) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Euclidean length without intermediate overflow (scaled by the largest entry).
fn norm(a: &[f64]) -> f64 {
    let m = a.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * a.iter().map(|x| (x / m) * (x / m)).sum::<f64>().sqrt()
}

fn norm3(a: [f64; 3]) -> f64 {
    norm(&a)
}

/// The column (v, p × v) of a direction v at p.
fn column(p: [f64; 3], v: [f64; 3]) -> V6 {
    let t = cross(p, v);
    [v[0], v[1], v[2], t[0], t[1], t[2]]
}

/// The data in engine units (see the module doc).
struct Prepared3 {
    k: usize,
    /// Unit columns ĝ_j (zero for inactive ones), 3k of them.
    cols: Vec<V6>,
    active: Vec<bool>,
    /// c_j = |Tḡ_j| (1 for inactive columns).
    col_norm: Vec<f64>,
    /// ŵ = Tw / s_w, or zero.
    wrench: V6,
    wrench_norm: f64,
}

impl Prepared3 {
    fn to_user_units(&self, y_hat: &[f64]) -> Vec<f64> {
        y_hat
            .iter()
            .zip(&self.col_norm)
            .map(|(&y, &c)| y * (self.wrench_norm / c) + 0.0)
            .collect()
    }

    fn active_indices(&self) -> Vec<usize> {
        (0..self.cols.len()).filter(|&j| self.active[j]).collect()
    }
}

fn check_tolerance(tol: &Tolerances) -> Result<f64, FloatError> {
    if tol.rel.is_finite() && (0.0..1.0).contains(&tol.rel) {
        Ok(tol.rel)
    } else {
        Err(FloatError::InvalidTolerance(format!("rel = {}", tol.rel)))
    }
}

/// Validates the grasp: k ≥ 1, finite data, nonzero normals and (frictional) tangents.
fn check_grasp(g: &FloatGrasp3) -> Result<(), FloatError> {
    if g.contacts.is_empty() {
        return Err(FloatError::TooFewContacts(0));
    }
    for (i, c) in g.contacts.iter().enumerate() {
        let all = c
            .position
            .iter()
            .chain(&c.normal)
            .chain(c.tangents.iter().flatten());
        if !all.into_iter().all(|x| x.is_finite()) {
            return Err(FloatError::NonFinite(format!("contact {}", i + 1)));
        }
        if c.normal.iter().all(|&x| x == 0.0) {
            return Err(FloatError::ZeroNormal(i));
        }
        if !c.frictionless && c.tangents.iter().any(|t| t.iter().all(|&x| x == 0.0)) {
            return Err(FloatError::InvalidInput(format!(
                "contact {}: a zero tangent",
                i + 1
            )));
        }
    }
    Ok(())
}

/// The 3k columns of Ḡ in the caller's frame (zero for inactive ones) and the active flags.
pub fn grasp_matrix3(g: &FloatGrasp3) -> (Vec<V6>, Vec<bool>) {
    let mut cols = Vec::with_capacity(3 * g.contacts.len());
    let mut active = Vec::with_capacity(3 * g.contacts.len());
    for c in &g.contacts {
        for t in c.tangents {
            cols.push(if c.frictionless {
                [0.0; 6]
            } else {
                column(c.position, t)
            });
            active.push(!c.frictionless);
        }
        cols.push(column(c.position, c.normal));
        active.push(true);
    }
    (cols, active)
}

/// rank of a set of unit columns by the mirror's rule (#σ > ε). O(m) for m columns.
fn subset_rank(cols: &[&V6], eps: f64) -> usize {
    if cols.is_empty() {
        return 0;
    }
    let m = Mat::from_fn(6, cols.len(), |i, j| cols[j][i]);
    match m.singular_values() {
        Ok(s) => s.iter().filter(|&&x| x > eps).count(),
        Err(_) => cols.len().min(6),
    }
}

/// A piece before its vertices are materialised: signs, dimension, facets, vertex indices.
type RawPiece = (String, usize, Vec<usize>, Vec<usize>);

/// The pieces from the snapped engine-unit vertices (the planar `pieces::build` in R⁶;
/// every sign decision is exact on the snapped values). O(T · V · n) for the relative
/// interiors, O(c² · n) for maximality (c candidates), per piece O(n · (V_X · n + SVD)).
fn pieces_prepared(
    prep: &Prepared3,
    vertices: &[Vec<f64>],
    topes: &[String],
    eps: f64,
) -> (usize, Vec<RawPiece>) {
    let n = prep.cols.len();
    let conforms = |y: &[f64], s: &[u8]| {
        y.iter().zip(s).all(|(&v, &c)| match c {
            b'+' => v >= 0.0,
            b'-' => v <= 0.0,
            _ => v == 0.0,
        })
    };
    let support_signs = |s: &[u8], ids: &[usize]| -> String {
        (0..n)
            .map(|j| {
                if ids.iter().any(|&i| vertices[i][j] != 0.0) {
                    s[j] as char
                } else {
                    '0'
                }
            })
            .collect()
    };
    let dimension = |s: &[u8]| -> usize {
        let cols: Vec<&V6> = (0..n)
            .filter(|&j| s[j] != b'0')
            .map(|j| &prep.cols[j])
            .collect();
        cols.len() - subset_rank(&cols, eps)
    };
    let mut interior = 0;
    let mut candidates = std::collections::BTreeSet::new();
    for tope in topes {
        let x = tope.as_bytes();
        let ids: Vec<usize> = (0..vertices.len())
            .filter(|&i| conforms(&vertices[i], x))
            .collect();
        if ids.is_empty() {
            continue;
        }
        let s = support_signs(x, &ids);
        if (0..n).all(|j| !prep.active[j] || s.as_bytes()[j] != b'0') {
            interior += 1;
        }
        candidates.insert(s);
    }
    let face_of = |s: &[u8], t: &[u8]| s.iter().zip(t).all(|(&a, &b)| a == b'0' || a == b);
    let pieces = candidates
        .iter()
        .filter(|s| {
            !candidates
                .iter()
                .any(|t| t != *s && face_of(s.as_bytes(), t.as_bytes()))
        })
        .map(|s| {
            let sb = s.as_bytes();
            let ids: Vec<usize> = (0..vertices.len())
                .filter(|&i| conforms(&vertices[i], sb))
                .collect();
            let dim = dimension(sb);
            let facets = (0..n)
                .filter(|&j| sb[j] != b'0')
                .filter(|&j| {
                    let face: Vec<usize> = ids
                        .iter()
                        .copied()
                        .filter(|&i| vertices[i][j] == 0.0)
                        .collect();
                    !face.is_empty() && dimension(support_signs(sb, &face).as_bytes()) + 1 == dim
                })
                .collect();
            (s.clone(), dim, facets, ids)
        })
        .collect();
    (interior, pieces)
}

/// −Ḡ†w = −V_r S_r⁻¹ U_rᵀ (Tw) on TḠ (un-normalised columns: the minimum-norm point in the
/// caller's α coordinates), keeping the r largest singular values.
fn min_norm_prepared(prep: &Prepared3, rank: usize) -> Result<Vec<f64>, FloatError> {
    let act = prep.active_indices();
    let n = prep.cols.len();
    let mut y = vec![0.0; n];
    if act.is_empty() || rank == 0 {
        return Ok(y);
    }
    let m = Mat::from_fn(6, act.len(), |i, j| {
        prep.cols[act[j]][i] * prep.col_norm[act[j]]
    });
    let svd = m.thin_svd().map_err(|_| FloatError::NoConvergence)?;
    let (u, s, v) = (svd.U(), svd.S().column_vector(), svd.V());
    let w: V6 = prep.wrench.map(|x| x * prep.wrench_norm);
    for i in 0..rank.min(s.nrows()) {
        let sigma = s[i];
        if sigma.is_nan() || sigma <= 0.0 {
            return Err(FloatError::NoConvergence);
        }
        let coef = -(0..6).map(|r| u[(r, i)] * w[r]).sum::<f64>() / sigma;
        for (jj, &j) in act.iter().enumerate() {
            y[j] += coef * v[(jj, i)];
        }
    }
    Ok(y.into_iter().map(|x| x + 0.0).collect())
}

/// Validates and brings the data to engine units. O(k).
fn prepare(g: &FloatGrasp3, wrench: Option<V6>) -> Result<Prepared3, FloatError> {
    check_grasp(g)?;
    let w = wrench.unwrap_or([0.0; 6]);
    if !w.iter().all(|x| x.is_finite()) {
        return Err(FloatError::NonFinite("wrench".into()));
    }
    let k = g.contacts.len();
    let kf = k as f64;
    let c = g.contacts.iter().fold([0.0; 3], |acc, ct| {
        [
            acc[0] + ct.position[0] / kf,
            acc[1] + ct.position[1] / kf,
            acc[2] + ct.position[2] / kf,
        ]
    });
    let spread = g
        .contacts
        .iter()
        .map(|ct| norm3(std::array::from_fn(|a| ct.position[a] - c[a])))
        .fold(0.0, f64::max);
    if !spread.is_finite() {
        return Err(FloatError::NonFinite(
            "contact positions overflow f64".into(),
        ));
    }
    let spread = if spread > 0.0 { spread } else { 1.0 };
    let local = |p: [f64; 3]| -> [f64; 3] { std::array::from_fn(|a| (p[a] - c[a]) / spread) };
    let moved = FloatGrasp3 {
        contacts: g
            .contacts
            .iter()
            .map(|ct| FloatContact3 {
                position: local(ct.position),
                ..ct.clone()
            })
            .collect(),
    };
    let (raw, active) = grasp_matrix3(&moved);
    let mut cols = Vec::with_capacity(raw.len());
    let mut col_norm = Vec::with_capacity(raw.len());
    for (g, &a) in raw.iter().zip(&active) {
        if !a {
            cols.push([0.0; 6]);
            col_norm.push(1.0);
            continue;
        }
        let n = norm(g);
        if !(n.is_finite() && n > 0.0) {
            return Err(FloatError::NonFinite(
                "a column of the grasp matrix overflows f64".into(),
            ));
        }
        cols.push(g.map(|x| x / n));
        col_norm.push(n);
    }
    // τ about c, in units of L: (τ − c × f) / L.
    let f = [w[0], w[1], w[2]];
    let shift = cross(c, f);
    let raw_wrench: V6 = [
        w[0],
        w[1],
        w[2],
        (w[3] - shift[0]) / spread,
        (w[4] - shift[1]) / spread,
        (w[5] - shift[2]) / spread,
    ];
    let wrench_norm = norm(&raw_wrench);
    if !wrench_norm.is_finite() {
        return Err(FloatError::NonFinite(
            "the wrench overflows f64 when moved to the centroid".into(),
        ));
    }
    let wrench = if wrench_norm > 0.0 {
        raw_wrench.map(|x| x / wrench_norm)
    } else {
        [0.0; 6]
    };
    Ok(Prepared3 {
        k,
        cols,
        active,
        col_norm,
        wrench,
        wrench_norm,
    })
}

/// Ĝ (active unit columns) as a 6 × n_a faer matrix.
fn matrix(prep: &Prepared3) -> Mat<f64> {
    let act = prep.active_indices();
    Mat::from_fn(6, act.len(), |i, j| prep.cols[act[j]][i])
}

/// rank(Ĝ) = #{σ > ε} (module doc) and, when a wrench is given and r < 6, the balance
/// test. O(n) for the thin SVD of a 6 × n matrix.
fn rank_and_balance(prep: &Prepared3, eps: f64, check_wrench: bool) -> Result<usize, FloatError> {
    let m = matrix(prep);
    if m.ncols() == 0 {
        return Ok(0);
    }
    let svd = m.thin_svd().map_err(|_| FloatError::NoConvergence)?;
    let s = svd.S().column_vector();
    let rank = (0..s.nrows()).filter(|&i| s[i] > eps).count();
    if s.iter().any(|x| x.is_nan()) {
        return Err(FloatError::NoConvergence);
    }
    if check_wrench && rank < 6 {
        // The residual of ŵ after projection on the span of the first r left singular
        // vectors (faer orders singular values non-increasingly).
        let u = svd.U();
        let mut r = prep.wrench;
        for c in 0..rank {
            let coef: f64 = (0..6).map(|i| u[(i, c)] * prep.wrench[i]).sum();
            for (i, ri) in r.iter_mut().enumerate() {
                *ri -= coef * u[(i, c)];
            }
        }
        if norm(&r) > eps {
            return Err(FloatError::Unbalanced);
        }
    }
    Ok(rank)
}

/// rank(Ḡ) by the mirror's rule (module doc).
pub fn rank3(g: &FloatGrasp3, tol: &Tolerances) -> Result<usize, FloatError> {
    let eps = check_tolerance(tol)?;
    rank_and_balance(&prepare(g, None)?, eps, false)
}

/// Householder QR of the 6 × r matrix with columns `a`; solves min |A y + w| and returns
/// (y, |det R|) — the r-volume of the columns — or `None` if it is ≤ ε. O(36 r).
fn solve_basis(a: &[&V6], w: &V6, eps: f64) -> Option<Vec<f64>> {
    let r = a.len();
    // Column-major copy, and the right-hand side −ŵ.
    let mut m: Vec<V6> = a.iter().map(|c| **c).collect();
    let mut b: V6 = w.map(|x| -x);
    let mut volume = 1.0;
    for c in 0..r {
        // Reflect rows c..6 of column c onto e_c.
        let tail: Vec<f64> = (c..6).map(|i| m[c][i]).collect();
        let alpha = norm(&tail);
        volume *= alpha;
        if alpha == 0.0 {
            return None;
        }
        let sign = if m[c][c] >= 0.0 { 1.0 } else { -1.0 };
        let mut v: Vec<f64> = tail;
        v[0] += sign * alpha;
        let vv: f64 = v.iter().map(|x| x * x).sum();
        if vv > 0.0 {
            for col in m.iter_mut().skip(c) {
                let d: f64 = (c..6).map(|i| v[i - c] * col[i]).sum::<f64>() * 2.0 / vv;
                for i in c..6 {
                    col[i] -= d * v[i - c];
                }
            }
            let d: f64 = (c..6).map(|i| v[i - c] * b[i]).sum::<f64>() * 2.0 / vv;
            for i in c..6 {
                b[i] -= d * v[i - c];
            }
        }
    }
    if volume <= eps {
        return None;
    }
    // Back substitution R y = (Qᵀ(−ŵ))_{0..r}.
    let mut y = vec![0.0; r];
    for i in (0..r).rev() {
        let s: f64 = (i + 1..r).map(|j| m[j][i] * y[j]).sum();
        y[i] = (b[i] - s) / m[i][i];
    }
    Some(y)
}

/// |Ĝ_B ŷ_B + ŵ| ≤ ε · max(1, Σ|ŷ_j|), as in the planar mirror.
fn residual_ok(a: &[&V6], w: &V6, y: &[f64], eps: f64) -> bool {
    let mut r = *w;
    for (c, &yj) in a.iter().zip(y) {
        for (ri, gi) in r.iter_mut().zip(c.iter()) {
            *ri += yj * gi;
        }
    }
    let size: f64 = y.iter().map(|v| v.abs()).sum();
    y.iter().all(|v| v.is_finite()) && norm(&r) <= eps * size.max(1.0)
}

/// Every accepted basis of r active columns with its snapped solution (engine units), in
/// lexicographic order of the basis. O(C(n_a, r)) solves.
fn basic_solutions_prepared(prep: &Prepared3, rank: usize, eps: f64) -> Vec<BasicSolution> {
    let act = prep.active_indices();
    let n = prep.cols.len();
    let mut out = Vec::new();
    if rank == 0 || act.len() < rank {
        return out;
    }
    let mut pick: Vec<usize> = (0..rank).collect();
    loop {
        let basis: Vec<usize> = pick.iter().map(|&p| act[p]).collect();
        let a: Vec<&V6> = basis.iter().map(|&j| &prep.cols[j]).collect();
        if let Some(y_b) = solve_basis(&a, &prep.wrench, eps) {
            if residual_ok(&a, &prep.wrench, &y_b, eps) {
                let mut y = vec![0.0; n];
                for (&j, &v) in basis.iter().zip(&y_b) {
                    y[j] = v;
                }
                let zeta = eps * y.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
                for v in &mut y {
                    if v.abs() <= zeta {
                        *v = 0.0;
                    }
                }
                out.push(BasicSolution { basis, y });
            }
        }
        // Next r-subset of 0..act.len() in lexicographic order.
        let na = act.len();
        let mut i = rank;
        while i > 0 && pick[i - 1] == na - rank + i - 1 {
            i -= 1;
        }
        if i == 0 {
            break;
        }
        pick[i - 1] += 1;
        for j in i..rank {
            pick[j] = pick[j - 1] + 1;
        }
    }
    out
}

/// Every accepted basis and its solution y (caller's units, length 3k), in lexicographic
/// order of the basis; not deduplicated. `Unbalanced` when U is empty.
pub fn basic_solutions3(
    g: &FloatGrasp3,
    wrench: V6,
    tol: &Tolerances,
) -> Result<Vec<BasisSolution3>, FloatError> {
    let eps = check_tolerance(tol)?;
    let prep = prepare(g, Some(wrench))?;
    let rank = rank_and_balance(&prep, eps, true)?;
    let out: Vec<BasisSolution3> = basic_solutions_prepared(&prep, rank, eps)
        .into_iter()
        .map(|s| {
            let y = prep.to_user_units(&s.y);
            (s.basis, y)
        })
        .collect();
    ensure_finite(out.iter().flat_map(|(_, y)| y.iter()))?;
    Ok(out)
}

/// One cell of the arrangement being built: its signs over the hyperplanes so far (±1)
/// and a point of it with unit ℓ1 norm and margin > ε.
#[derive(Clone)]
struct Cell {
    signs: Vec<f64>,
    witness: V6,
}

/// The ℓ1 margin LP of the module doc for the hyperplanes `planes` with signs `signs`:
/// min |q|₁ s.t. X_j ĝ_j · q ≥ 1 (q = x⁺ − x⁻). Returns the witness q/|q|₁ when the
/// margin 1/|q|₁ exceeds ε. O(pivots · m · (12 + m)).
fn cell_witness(planes: &[&V6], signs: &[f64], eps: f64) -> Option<V6> {
    let m = planes.len();
    let width = 12 + m;
    let mut a = Vec::with_capacity(m);
    for (j, (g, &s)) in planes.iter().zip(signs).enumerate() {
        let mut row = vec![0.0; width];
        for i in 0..6 {
            row[i] = s * g[i];
            row[6 + i] = -s * g[i];
        }
        row[12 + j] = -1.0;
        a.push(row);
    }
    let mut c = vec![0.0; width];
    c[..12].iter_mut().for_each(|x| *x = 1.0);
    let lp = StandardLp {
        a,
        b: vec![1.0; m],
        c,
    };
    match minimize(&lp, &Tolerances { rel: eps }) {
        Ok(LpOutcome::Optimal { x, value }) => {
            if !(value.is_finite() && value > 0.0) || 1.0 / value <= eps {
                return None;
            }
            let q: V6 = std::array::from_fn(|i| (x[i] - x[6 + i]) / value);
            // The optimum is feasible up to the simplex's tolerances; insist on the
            // margin at the point itself, so that a witness really lies in its cell.
            let ok = planes
                .iter()
                .zip(signs)
                .all(|(g, &s)| s * dot6(g, &q) > eps);
            ok.then_some(q)
        }
        _ => None,
    }
}

/// Topes of the active unit columns, incrementally: the cells of the first m hyperplanes,
/// each split by hyperplane m + 1 iff both sides have margin > ε. Parallel copies of an
/// earlier hyperplane take its sign without an LP.
fn topes_prepared(prep: &Prepared3, eps: f64) -> Vec<String> {
    let act = prep.active_indices();
    let n = prep.cols.len();
    let mut planes: Vec<&V6> = Vec::new();
    // For each active column: Some((earlier position, ±1)) if it repeats a hyperplane.
    let mut copy_of: Vec<Option<(usize, f64)>> = Vec::new();
    let mut cells: Vec<Cell> = Vec::new();
    for &j in &act {
        let g = &prep.cols[j];
        let same = planes.iter().enumerate().find_map(|(p, h)| {
            let d_plus = g
                .iter()
                .zip(h.iter())
                .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
            let d_minus = g
                .iter()
                .zip(h.iter())
                .fold(0.0_f64, |m, (a, b)| m.max((a + b).abs()));
            if d_plus <= eps {
                Some((p, 1.0))
            } else if d_minus <= eps {
                Some((p, -1.0))
            } else {
                None
            }
        });
        let m = planes.len();
        planes.push(g);
        copy_of.push(same);
        if m == 0 {
            let l1: f64 = g.iter().map(|x| x.abs()).sum();
            let q = g.map(|x| x / l1);
            cells.push(Cell {
                signs: vec![1.0],
                witness: q,
            });
            cells.push(Cell {
                signs: vec![-1.0],
                witness: q.map(|x| -x),
            });
            continue;
        }
        let mut next = Vec::with_capacity(cells.len() * 2);
        for cell in cells {
            if let Some((p, s)) = same {
                let mut signs = cell.signs;
                signs.push(s * signs[p]);
                next.push(Cell {
                    signs,
                    witness: cell.witness,
                });
                continue;
            }
            let d = dot6(g, &cell.witness);
            let sides: Vec<f64> = if d > eps {
                next.push(extend(&cell, 1.0));
                vec![-1.0]
            } else if d < -eps {
                next.push(extend(&cell, -1.0));
                vec![1.0]
            } else {
                vec![1.0, -1.0]
            };
            let mut kept = sides.len() == 1;
            for s in sides {
                let mut signs = cell.signs.clone();
                signs.push(s);
                if let Some(witness) = cell_witness(&planes, &signs, eps) {
                    next.push(Cell { signs, witness });
                    kept = true;
                }
            }
            // The new hyperplane passes within ε of the witness and neither side has
            // margin > ε (a thin cell cut lengthwise): the cell is not lost, its witness
            // decides the sign, as a sign within tolerance of 0 is decided elsewhere.
            if !kept {
                next.push(extend(&cell, if d >= 0.0 { 1.0 } else { -1.0 }));
            }
        }
        cells = next;
    }
    let mut out: Vec<String> = cells
        .iter()
        .map(|cell| {
            let mut s = vec!['0'; n];
            for (&j, &x) in act.iter().zip(&cell.signs) {
                s[j] = if x > 0.0 { '+' } else { '-' };
            }
            s.into_iter().collect()
        })
        .collect();
    out.sort();
    out.dedup();
    out
}

/// The cell with the new sign `s`, keeping its witness (which is on that side by > ε).
fn extend(cell: &Cell, s: f64) -> Cell {
    let mut signs = cell.signs.clone();
    signs.push(s);
    Cell {
        signs,
        witness: cell.witness,
    }
}

/// The topes of the arrangement {q ∈ R⁶ : ḡ_j · q = 0} over the active columns: strings over
/// `+-0` (`0` at inactive coordinates), sorted. Independent of the wrench.
pub fn topes3(g: &FloatGrasp3, tol: &Tolerances) -> Result<Vec<String>, FloatError> {
    let eps = check_tolerance(tol)?;
    Ok(topes_prepared(&prepare(g, None)?, eps))
}

/// Rank, topes, basic solutions and distinct vertices of P̄ for one wrench.
pub fn bound3(g: &FloatGrasp3, wrench: V6, tol: &Tolerances) -> Result<FloatBound3, FloatError> {
    let eps = check_tolerance(tol)?;
    let prep = prepare(g, Some(wrench))?;
    let rank = rank_and_balance(&prep, eps, true)?;
    let topes = topes_prepared(&prep, eps);
    let solutions = basic_solutions_prepared(&prep, rank, eps);
    let engine_vertices = distinct_points(&solutions, eps);
    let user: Vec<Vec<f64>> = engine_vertices
        .iter()
        .map(|v| prep.to_user_units(v))
        .collect();
    let (interior_quadrants, raw_pieces) = pieces_prepared(&prep, &engine_vertices, &topes, eps);
    let pieces = raw_pieces
        .into_iter()
        .map(|(signs, dimension, facets, ids)| {
            let mut vertices: Vec<Vec<f64>> = ids.iter().map(|&i| user[i].clone()).collect();
            vertices.sort_by(|a, b| lexicographic(a, b));
            FloatPiece3 {
                signs,
                dimension,
                facets,
                vertices,
            }
        })
        .collect();
    let mut vertices = user;
    vertices.sort_by(|a, b| lexicographic(a, b));
    let min_norm_solution = min_norm_prepared(&prep, rank)?;
    ensure_finite(min_norm_solution.iter())?;
    let basic_solutions: Vec<BasisSolution3> = solutions
        .into_iter()
        .map(|s| {
            let y = prep.to_user_units(&s.y);
            (s.basis, y)
        })
        .collect();
    ensure_finite(vertices.iter().flatten())?;
    ensure_finite(basic_solutions.iter().flat_map(|(_, y)| y.iter()))?;
    Ok(FloatBound3 {
        contacts: prep.k,
        rank,
        kernel_dimension: prep.active.iter().filter(|a| **a).count() - rank,
        topes,
        basic_solutions,
        vertices,
        interior_quadrants,
        pieces,
        min_norm_solution,
    })
}

fn ensure_finite<'a>(mut values: impl Iterator<Item = &'a f64>) -> Result<(), FloatError> {
    if values.all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(FloatError::NonFinite(
            "a vertex overflows f64 in the caller's units".into(),
        ))
    }
}

// ───────────────────────────── sign-off ─────────────────────────────

/// Everything the 3-D sign-off needs, in f64.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatSetup3 {
    pub grasp: FloatGrasp3,
    /// μ_i per contact (finite, ≥ 0; ignored for frictionless contacts).
    pub friction: Vec<f64>,
    /// (α_u, α_v, α_n) per contact, in equilibrium (checked exactly by the caller); `None`:
    /// f0 = 0.
    pub preload: Option<Vec<[f64; 3]>>,
    /// The vertices of the wrench set.
    pub wrench_vertices: Vec<V6>,
}

/// A distinct basic solution over the wrench set.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatVertex3 {
    /// 0-based wrench vertex.
    pub wrench_vertex: usize,
    /// The first basis (in enumeration order) that produced `y`.
    pub basis: Vec<usize>,
    /// The force change (u1, v1, n1, …).
    pub y: Vec<f64>,
}

/// Per contact: the least normal change and the largest squared tangential change, with
/// the first vertex (index into the vertex list) attaining each.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatExtremes3 {
    /// min Δα_n (α units).
    pub min_normal: f64,
    pub min_normal_at: usize,
    /// max |Δα_u u + Δα_v v|² = Δα_u²|u|² + Δα_v²|v|² (physical force²).
    pub max_tangential_sq: f64,
    pub max_tangential_at: usize,
}

/// The two conditions of a closed circular cone.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Cone3Inequality {
    /// α_n ≥ 0: the contact does not separate.
    Normal,
    /// |α_u u + α_v v| ≤ μ α_n |n|: the contact does not slip.
    Friction,
}

/// A violated condition at one vertex and contact, with its slack (|n| α_n for `Normal`,
/// μ²α_n²|n|² − α_u²|u|² − α_v²|v|² for `Friction`, both physical).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatViolation3 {
    pub vertex: usize,
    pub contact: usize,
    pub inequality: Cone3Inequality,
    pub slack: f64,
}

/// The λ ≥ 0 with which λ·f0 passes: [least, greatest] (`greatest: None`: unbounded).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatPreloadScale3 {
    pub least: f64,
    pub greatest: Option<f64>,
}

/// The 3-D float sign-off.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatSignoff3 {
    pub vertices: Vec<FloatVertex3>,
    pub extremes: Vec<FloatExtremes3>,
    /// Every vertex, every contact passes (within the tolerances).
    pub pass: bool,
    /// The worst violation: a separation before any slip, then the smallest slack relative
    /// to its tolerance scale (F or F²), earlier vertex and contact on ties.
    pub worst: Option<FloatViolation3>,
    /// `None` when no λ ≥ 0 makes λ·f0 pass (f0 = 0 without a preload: then [0, ∞) or
    /// `None`, by the verdict).
    pub preload_scale: Option<FloatPreloadScale3>,
    /// The physical force scale F of the module doc.
    pub force_scale: f64,
    /// Per contact: no violation at any vertex.
    pub per_contact_pass: Vec<bool>,
    /// How many (vertex, contact, inequality) triples fail.
    pub violations: usize,
}

/// The distinct basic solutions at every wrench vertex, deduplicated per wrench vertex as
/// [`bound3`] does, then across wrench vertices by the same rule. O(R · bases).
pub fn vertices3(
    g: &FloatGrasp3,
    wrench_vertices: &[V6],
    tol: &Tolerances,
) -> Result<Vec<FloatVertex3>, FloatError> {
    let eps = check_tolerance(tol)?;
    let mut out: Vec<FloatVertex3> = Vec::new();
    for (r, &w) in wrench_vertices.iter().enumerate() {
        let prep = prepare(g, Some(w))?;
        let rank = rank_and_balance(&prep, eps, true)?;
        let sols = basic_solutions_prepared(&prep, rank, eps);
        for s in &sols {
            let y = prep.to_user_units(&s.y);
            let size = |v: &[f64]| v.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
            let dup = out.iter().any(|o| {
                let zeta = eps * size(&o.y).max(size(&y));
                o.y.iter().zip(&y).all(|(a, b)| (a - b).abs() <= zeta)
            });
            if !dup {
                out.push(FloatVertex3 {
                    wrench_vertex: r,
                    basis: s.basis.clone(),
                    y,
                });
            }
        }
    }
    ensure_finite(out.iter().flat_map(|v| v.y.iter()))?;
    Ok(out)
}

/// (|u|², |v|², |n|²) of contact i.
fn frame_sq(c: &FloatContact3) -> [f64; 3] {
    let sq = |a: [f64; 3]| a.iter().map(|x| x * x).sum::<f64>();
    [sq(c.tangents[0]), sq(c.tangents[1]), sq(c.normal)]
}

/// The normal slack |n| α_n and the friction slack μ²α_n²|n|² − α_u²|u|² − α_v²|v|².
fn slacks(c: &FloatContact3, mu: f64, a: [f64; 3]) -> (f64, f64) {
    let [uu, vv, nn] = frame_sq(c);
    let normal = nn.sqrt() * a[2];
    if c.frictionless {
        return (normal, 0.0);
    }
    (
        normal,
        mu * mu * a[2] * a[2] * nn - a[0] * a[0] * uu - a[1] * a[1] * vv,
    )
}

/// An interval of λ (hi `None` = +∞); `None` for the empty set.
type Interval = Option<(f64, Option<f64>)>;

fn intersect(a: Interval, b: Interval) -> Interval {
    let (lo1, hi1) = a?;
    let (lo2, hi2) = b?;
    let lo = lo1.max(lo2);
    let hi = match (hi1, hi2) {
        (Some(x), Some(y)) => Some(x.min(y)),
        (x, None) => x,
        (None, y) => y,
    };
    match hi {
        Some(h) if h < lo => None,
        _ => Some((lo, hi)),
    }
}

/// {λ : aλ + b ≥ 0}, a and b already snapped.
fn linear_set(a: f64, b: f64) -> Interval {
    if a > 0.0 {
        Some((-b / a, None))
    } else if a < 0.0 {
        Some((f64::NEG_INFINITY, Some(-b / a)))
    } else if b >= 0.0 {
        Some((f64::NEG_INFINITY, None))
    } else {
        None
    }
}

/// Roots r1 ≤ r2 of Aλ² + Bλ + C (A ≠ 0, discriminant clamped at 0), by the
/// cancellation-free formula q = −(B + sign(B)√D)/2, roots q/A and C/q.
fn roots(a: f64, b: f64, c: f64) -> Option<(f64, f64)> {
    let d = b * b - 4.0 * a * c;
    if d < 0.0 {
        return None;
    }
    let sd = d.sqrt();
    let q = -0.5 * (b + if b >= 0.0 { sd } else { -sd });
    let (x, y) = if q == 0.0 { (0.0, 0.0) } else { (q / a, c / q) };
    Some((x.min(y), x.max(y)))
}

/// The λ with λf0 + y in contact i's closed cone, intersected with `linear` (the normal
/// condition), for the snapped quadratic Aλ² + Bλ + C ≥ 0. Convex in exact arithmetic
/// (a line meets a convex cone in an interval); of the two pieces outside the roots the
/// one inside the normal half-line is taken, the upper one on a numerical tie.
fn cone_set(a: f64, b: f64, c: f64, linear: Interval) -> Interval {
    if a == 0.0 {
        return intersect(linear, linear_set(b, c));
    }
    match roots(a, b, c) {
        None if a > 0.0 => linear,
        None => None,
        Some((r1, r2)) if a > 0.0 => {
            let upper = intersect(linear, Some((r2, None)));
            if upper.is_some() {
                upper
            } else {
                intersect(linear, Some((f64::NEG_INFINITY, Some(r1))))
            }
        }
        Some((r1, r2)) => intersect(linear, Some((r1, Some(r2)))),
    }
}

/// Validates the setup and returns ε.
fn validate3(s: &FloatSetup3, tol: &Tolerances) -> Result<f64, FloatError> {
    let eps = check_tolerance(tol)?;
    check_grasp(&s.grasp)?;
    let k = s.grasp.contacts.len();
    if s.friction.len() != k {
        return Err(FloatError::InvalidInput(format!(
            "{} friction coefficients for {k} contacts",
            s.friction.len()
        )));
    }
    if s.friction.iter().any(|m| !m.is_finite() || *m < 0.0) {
        return Err(FloatError::InvalidInput(
            "a friction coefficient is negative or not finite".into(),
        ));
    }
    if let Some(p) = &s.preload {
        if p.len() != k || !p.iter().flatten().all(|x| x.is_finite()) {
            return Err(FloatError::InvalidInput(
                "the preload has the wrong length or non-finite values".into(),
            ));
        }
    }
    if s.wrench_vertices.is_empty() {
        return Err(FloatError::InvalidInput("no wrench vertex".into()));
    }
    Ok(eps)
}

/// The 3-D sign-off with circular cones (module doc, "sign-off"). O(V · k) after the
/// vertices.
pub fn sign_off3(s: &FloatSetup3, tol: &Tolerances) -> Result<FloatSignoff3, FloatError> {
    let eps = validate3(s, tol)?;
    let vs = vertices3(&s.grasp, &s.wrench_vertices, tol)?;
    let contacts = &s.grasp.contacts;
    let k = contacts.len();
    let f0 = s.preload.clone().unwrap_or_else(|| vec![[0.0; 3]; k]);
    let physical = |c: &FloatContact3, a: &[f64]| -> f64 {
        let [uu, vv, nn] = frame_sq(c);
        (a[0].abs() * uu.sqrt())
            .max(a[1].abs() * vv.sqrt())
            .max(a[2].abs() * nn.sqrt())
    };
    let f_y = vs
        .iter()
        .flat_map(|v| (0..k).map(move |i| (i, v)))
        .map(|(i, v)| physical(&contacts[i], &v.y[3 * i..3 * i + 3]))
        .fold(0.0, f64::max);
    let f_0 = (0..k)
        .map(|i| physical(&contacts[i], &f0[i]))
        .fold(0.0, f64::max);
    let force = f_y.max(f_0);
    let mut extremes: Vec<FloatExtremes3> = (0..k)
        .map(|_| FloatExtremes3 {
            min_normal: 0.0,
            min_normal_at: 0,
            max_tangential_sq: 0.0,
            max_tangential_at: 0,
        })
        .collect();
    let mut worst: Option<(FloatViolation3, f64)> = None;
    let mut per_contact_pass = vec![true; k];
    let mut violations = 0;
    for (vi, v) in vs.iter().enumerate() {
        for (i, c) in contacts.iter().enumerate() {
            let y = &v.y[3 * i..3 * i + 3];
            let [uu, vv, _] = frame_sq(c);
            let e = &mut extremes[i];
            let tsq = y[0] * y[0] * uu + y[1] * y[1] * vv;
            if vi == 0 || y[2] < e.min_normal {
                e.min_normal = y[2];
                e.min_normal_at = vi;
            }
            if vi == 0 || tsq > e.max_tangential_sq {
                e.max_tangential_sq = tsq;
                e.max_tangential_at = vi;
            }
            let mu = s.friction[i];
            let f: [f64; 3] = std::array::from_fn(|a| f0[i][a] + y[a]);
            let (sn, sf) = slacks(c, mu, f);
            let tau_n = eps * (1.0 + mu) * force;
            let tau_q = 2.0 * eps * (1.0 + mu) * (1.0 + mu) * force * force;
            let normal_fails = sn < -tau_n;
            let friction_fails = !c.frictionless && sf < -tau_q;
            violations += normal_fails as usize + friction_fails as usize;
            if normal_fails || friction_fails {
                per_contact_pass[i] = false;
            }
            let candidate = if normal_fails {
                Some((
                    Cone3Inequality::Normal,
                    sn,
                    sn / force.max(f64::MIN_POSITIVE),
                ))
            } else if friction_fails {
                let scale = (force * force).max(f64::MIN_POSITIVE);
                Some((Cone3Inequality::Friction, sf, sf / scale))
            } else {
                None
            };
            if let Some((inequality, slack, relative)) = candidate {
                let better = match &worst {
                    None => true,
                    Some((w, r)) => {
                        inequality < w.inequality || inequality == w.inequality && relative < *r
                    }
                };
                if better {
                    worst = Some((
                        FloatViolation3 {
                            vertex: vi,
                            contact: i,
                            inequality,
                            slack,
                        },
                        relative,
                    ));
                }
            }
        }
    }
    // Without a preload f0 = 0: every λ passes iff the loads alone pass (least 0), as the
    // exact engine reports it.
    let preload_scale = preload_scale3(contacts, &s.friction, &f0, &vs, eps, f_y, f_0);
    for e in &mut extremes {
        e.min_normal += 0.0;
    }
    Ok(FloatSignoff3 {
        pass: worst.is_none(),
        worst: worst.map(|(w, _)| w),
        vertices: vs,
        extremes,
        preload_scale,
        force_scale: force,
        per_contact_pass,
        violations,
    })
}

/// The interval of λ ≥ 0 with which λ·f0 passes at every vertex (module doc).
fn preload_scale3(
    contacts: &[FloatContact3],
    friction: &[f64],
    f0: &[[f64; 3]],
    vs: &[FloatVertex3],
    eps: f64,
    f_y: f64,
    f_0: f64,
) -> Option<FloatPreloadScale3> {
    let mut set: Interval = Some((0.0, None));
    for v in vs {
        for (i, c) in contacts.iter().enumerate() {
            let y = &v.y[3 * i..3 * i + 3];
            let a0 = f0[i];
            let mu = friction[i];
            let [uu, vv, nn] = frame_sq(c);
            let grow = 1.0 + mu;
            // Normal: |n|(λ a_n + y_n) ≥ 0, each term snapped at its own scale.
            let snap = |x: f64, t: f64| if x.abs() <= t { 0.0 } else { x };
            let la = snap(nn.sqrt() * a0[2], eps * grow * f_0);
            let lb = snap(nn.sqrt() * y[2], eps * grow * f_y);
            let linear = linear_set(la, lb);
            let piece = if c.frictionless {
                linear
            } else {
                let m2n = mu * mu * nn;
                let qa = m2n * a0[2] * a0[2] - uu * a0[0] * a0[0] - vv * a0[1] * a0[1];
                let qb = 2.0 * (m2n * a0[2] * y[2] - uu * a0[0] * y[0] - vv * a0[1] * y[1]);
                let qc = m2n * y[2] * y[2] - uu * y[0] * y[0] - vv * y[1] * y[1];
                let g2 = grow * grow;
                cone_set(
                    snap(qa, eps * g2 * f_0 * f_0),
                    snap(qb, 2.0 * eps * g2 * f_0 * f_y),
                    snap(qc, eps * g2 * f_y * f_y),
                    linear,
                )
            };
            set = intersect(set, piece);
            set?;
        }
    }
    let (lo, hi) = set?;
    if !lo.is_finite() || hi.is_some_and(|h| !h.is_finite()) {
        return None;
    }
    Some(FloatPreloadScale3 {
        least: lo + 0.0,
        greatest: hi.map(|h| h.max(lo) + 0.0),
    })
}

#[cfg(test)]
mod tests;
