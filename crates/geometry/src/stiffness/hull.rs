//! Vertices of a finite point set (the double-description method, exact) and the piece of a
//! tope that such a vertex set spans.

use crate::bound::Piece;
use crate::linalg::{affine_dimension, rank, row_reduce};
use crate::signs::SignVector;
use polybound_exact::OrderedField;
use polybound_simplex::feasible_point;

/// The points of `pts` that are not convex combinations of the others (distinct, sorted
/// input; sorted output).
///
/// Works in the affine hull (coordinates: the pivot columns of the differences, an injective
/// affine chart onto R^d) and computes the facets of the hull by the double-description
/// method ([`hull_flags`]); a point is a vertex iff the facets through it have normals of
/// rank d. Exact, no LP.
pub(super) fn extreme_points<F: OrderedField>(pts: &[&Vec<F>]) -> Vec<Vec<F>> {
    let count = pts.len();
    if count <= 2 {
        return pts.iter().map(|p| (*p).clone()).collect();
    }
    let base = pts[0];
    let mut diffs: Vec<Vec<F>> = pts[1..]
        .iter()
        .map(|p| p.iter().zip(base).map(|(a, b)| a.clone() - b).collect())
        .collect();
    let chart = row_reduce(&mut diffs);
    let proj: Vec<Vec<F>> = pts
        .iter()
        .map(|p| chart.iter().map(|&j| p[j].clone() - &base[j]).collect())
        .collect();
    let flags = hull_flags(&proj);
    (0..count)
        .filter(|&i| flags[i])
        .map(|i| pts[i].clone())
        .collect()
}

/// Which of the distinct points `x` (in R^d, affinely spanning it, d ≥ 1) are vertices of
/// their convex hull, by the double-description method.
///
/// The valid inequalities a₀ + a·x ≥ 0 form the cone C = {â : â·(1, x_i) ≥ 0 ∀i} in R^(d+1),
/// pointed because the (1, x_i) span R^(d+1); its extreme rays are the facets. Start from
/// the simplicial cone of d + 1 affinely independent points (rays: the columns of the
/// inverse), add the other points one at a time: rays with â·ĥ < 0 are dropped, and each
/// adjacent pair (â⁺, â⁻) across the new hyperplane gives the ray (â⁺·ĥ)â⁻ − (â⁻·ĥ)â⁺.
/// Adjacency is combinatorial: the two rays' common zero set is contained in no other ray's
/// zero set, and holds at least d − 1 constraints. Finally x_i is a vertex iff the facets it
/// lies on have rank d (as vectors â, orthogonal to (1, x_i)).
///
/// Cost: per added point, O(#rays⁺ · #rays⁻ · #rays) word operations for adjacency and
/// O(d) field operations per new ray; exact.
pub(crate) fn hull_flags<F: OrderedField>(x: &[Vec<F>]) -> Vec<bool> {
    let count = x.len();
    let d = x[0].len();
    let hom: Vec<Vec<F>> = x
        .iter()
        .map(|p| std::iter::once(F::one()).chain(p.iter().cloned()).collect())
        .collect();
    let dot = |a: &[F], b: &[F]| {
        a.iter()
            .zip(b)
            .fold(F::zero(), |s, (u, v)| s + u.clone() * v)
    };
    // d + 1 independent homogenised points, greedily.
    let mut start: Vec<usize> = Vec::new();
    let mut echelon: Vec<Vec<F>> = Vec::new();
    for i in 0..count {
        let mut trial = echelon.clone();
        trial.push(hom[i].clone());
        if rank(&trial) > echelon.len() {
            echelon = trial;
            start.push(i);
            if start.len() == d + 1 {
                break;
            }
        }
    }
    assert_eq!(
        start.len(),
        d + 1,
        "hull_flags: the points must affinely span R^d"
    );
    // Rays: â_k with â_k·ĥ_{start_l} = δ_kl, i.e. the columns of the inverse of H (rows ĥ).
    let mut rays: Vec<Vec<F>> = (0..=d)
        .map(|k| {
            let mut m: Vec<Vec<F>> = start
                .iter()
                .enumerate()
                .map(|(l, &i)| {
                    let mut row = hom[i].clone();
                    row.push(if l == k { F::one() } else { F::zero() });
                    row
                })
                .collect();
            row_reduce(&mut m);
            m.iter().map(|r| r[d + 1].clone()).collect()
        })
        .collect();
    let words = count.div_ceil(64);
    let set = |z: &mut Vec<u64>, i: usize| z[i / 64] |= 1 << (i % 64);
    // Zero sets over the processed points.
    let mut zeros: Vec<Vec<u64>> = (0..=d)
        .map(|k| {
            let mut z = vec![0u64; words];
            for (l, &i) in start.iter().enumerate() {
                if l != k {
                    set(&mut z, i);
                }
            }
            z
        })
        .collect();
    let in_start: Vec<bool> = (0..count).map(|i| start.contains(&i)).collect();
    for i in (0..count).filter(|&i| !in_start[i]) {
        let vals: Vec<F> = rays.iter().map(|r| dot(r, &hom[i])).collect();
        let pos: Vec<usize> = (0..rays.len()).filter(|&r| vals[r].is_positive()).collect();
        let neg: Vec<usize> = (0..rays.len()).filter(|&r| vals[r].is_negative()).collect();
        if neg.is_empty() {
            for (r, v) in vals.iter().enumerate() {
                if v.is_zero() {
                    set(&mut zeros[r], i);
                }
            }
            continue;
        }
        let mut new_rays = Vec::new();
        let mut new_zeros = Vec::new();
        for &a in &pos {
            for &b in &neg {
                let common: Vec<u64> = zeros[a].iter().zip(&zeros[b]).map(|(u, v)| u & v).collect();
                if common
                    .iter()
                    .map(|w| w.count_ones() as usize)
                    .sum::<usize>()
                    + 1
                    < d
                {
                    continue;
                }
                let blocked = (0..rays.len()).any(|c| {
                    c != a && c != b && zeros[c].iter().zip(&common).all(|(z, m)| z & m == *m)
                });
                if blocked {
                    continue;
                }
                // (â⁺·ĥ) â⁻ − (â⁻·ĥ) â⁺, scaled so its first nonzero entry has magnitude 1.
                let mut ray: Vec<F> = rays[b]
                    .iter()
                    .zip(&rays[a])
                    .map(|(u, v)| vals[a].clone() * u - vals[b].clone() * v)
                    .collect();
                if let Some(f) = ray.iter().find(|v| !v.is_zero()).map(|v| v.abs()) {
                    for v in ray.iter_mut() {
                        *v = v.clone() / &f;
                    }
                }
                let mut z = common;
                set(&mut z, i);
                new_rays.push(ray);
                new_zeros.push(z);
            }
        }
        let keep: Vec<usize> = (0..rays.len())
            .filter(|&r| !vals[r].is_negative())
            .collect();
        let mut next_rays: Vec<Vec<F>> = Vec::with_capacity(keep.len() + new_rays.len());
        let mut next_zeros: Vec<Vec<u64>> = Vec::with_capacity(keep.len() + new_rays.len());
        for r in keep {
            let mut z = std::mem::take(&mut zeros[r]);
            if vals[r].is_zero() {
                set(&mut z, i);
            }
            next_rays.push(std::mem::take(&mut rays[r]));
            next_zeros.push(z);
        }
        next_rays.extend(new_rays);
        next_zeros.extend(new_zeros);
        rays = next_rays;
        zeros = next_zeros;
    }
    (0..count)
        .map(|i| {
            let tight: Vec<Vec<F>> = (0..rays.len())
                .filter(|&r| zeros[r][i / 64] >> (i % 64) & 1 == 1)
                .map(|r| rays[r].clone())
                .collect();
            tight.len() >= d && rank(&tight) == d
        })
        .collect()
}

/// Is y a convex combination of `pts`? (one exact phase-1 LP)
#[cfg(test)]
pub(super) fn hull_lp<F: OrderedField>(y: &[F], pts: &[&Vec<F>]) -> bool {
    if pts.is_empty() {
        return false;
    }
    let mut a: Vec<Vec<F>> = (0..y.len())
        .map(|j| pts.iter().map(|p| p[j].clone()).collect())
        .collect();
    a.push(vec![F::one(); pts.len()]);
    let mut b = y.to_vec();
    b.push(F::one());
    feasible_point(&a, &b).is_some()
}

/// Is y in conv(pts)?
pub(super) fn in_hull<F: OrderedField>(y: &[F], pts: &[Vec<F>]) -> bool {
    if pts.contains(&y.to_vec()) {
        return true;
    }
    let mut a: Vec<Vec<F>> = (0..y.len())
        .map(|j| pts.iter().map(|p| p[j].clone()).collect())
        .collect();
    a.push(vec![F::one(); pts.len()]);
    let mut b = y.to_vec();
    b.push(F::one());
    feasible_point(&a, &b).is_some()
}

/// Signs, dimension and coordinate facets of the polytope with these vertices inside tope x.
pub(super) fn piece_of<F: OrderedField>(x: &SignVector, vertices: Vec<Vec<F>>) -> Piece<F> {
    let n = x.len();
    let relint = SignVector(
        (0..n)
            .map(|j| {
                if vertices.iter().any(|v| !v[j].is_zero()) {
                    x.0[j]
                } else {
                    0
                }
            })
            .collect(),
    );
    let refs: Vec<&Vec<F>> = vertices.iter().collect();
    let dimension = affine_dimension(&refs).unwrap_or(0);
    let facets = (0..n)
        .filter(|&j| relint.0[j] != 0 && dimension > 0)
        .filter(|&j| {
            let face: Vec<&Vec<F>> = refs.iter().copied().filter(|v| v[j].is_zero()).collect();
            !face.is_empty() && affine_dimension(&face).unwrap_or(0) + 1 == dimension
        })
        .collect();
    Piece {
        signs: relint,
        dimension,
        facets,
        vertices,
    }
}
