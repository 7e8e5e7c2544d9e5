//! The topes of the arrangement {q ∈ R⁶ : ḡ_j · q = 0} over the active columns, built
//! incrementally: each cell keeps a witness point, and a new hyperplane splits a cell iff the
//! ℓ1 margin LP finds a witness of margin > ε on both sides (the `spatial` module doc,
//! "topes").

use super::grasp::{check_tolerance, dot6, prepare, Prepared3};
use super::{FloatGrasp3, V6};
use crate::simplex::{minimize, LpOutcome, StandardLp};
use crate::{FloatError, Tolerances};

/// One cell of the arrangement being built: its signs over the hyperplanes so far (±1)
/// and a point of it with unit ℓ1 norm and margin > ε.
#[derive(Clone)]
struct Cell {
    signs: Vec<f64>,
    witness: V6,
}

/// The ℓ1 margin LP of the `spatial` module doc for the hyperplanes `planes` with signs `signs`:
/// min |q|₁ s.t. X_j ĝ_j · q ≥ 1 (q = x⁺ − x⁻). Returns the witness q/|q|₁ when the
/// margin 1/|q|₁ exceeds ε. O(pivots · m · (12 + m)).
pub(super) fn cell_witness(planes: &[&V6], signs: &[f64], eps: f64) -> Option<V6> {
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
pub(super) fn topes_prepared(prep: &Prepared3, eps: f64) -> Vec<String> {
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
