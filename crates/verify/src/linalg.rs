//! The verifier's own small exact linear algebra: a rank by elimination and Cramer's rule.
//! Written independently of the engine's `polybound-geometry::linalg` on purpose.

use polybound_exact::OrderedField;

/// The rank of a matrix given by rows, by Gaussian elimination.
#[allow(clippy::needless_range_loop)] // two rows of `m` are indexed together
pub fn rank<F: OrderedField>(rows: &[Vec<F>]) -> usize {
    let mut m: Vec<Vec<F>> = rows.to_vec();
    let cols = m.first().map_or(0, |r| r.len());
    let mut r = 0;
    for c in 0..cols {
        let Some(p) = (r..m.len()).find(|&i| !m[i][c].is_zero()) else {
            continue;
        };
        m.swap(r, p);
        for i in r + 1..m.len() {
            if m[i][c].is_zero() {
                continue;
            }
            let f = m[i][c].clone() / &m[r][c];
            for j in c..cols {
                let d = f.clone() * &m[r][j];
                m[i][j] = m[i][j].clone() - d;
            }
        }
        r += 1;
        if r == m.len() {
            break;
        }
    }
    r
}

pub fn det2<F: OrderedField>(a: &F, b: &F, c: &F, d: &F) -> F {
    a.clone() * d - b.clone() * c
}

/// det [c0 c1 c2] for three column vectors.
pub fn det3<F: OrderedField>(c0: &[F; 3], c1: &[F; 3], c2: &[F; 3]) -> F {
    c0[0].clone() * &det2(&c1[1], &c2[1], &c1[2], &c2[2])
        - c1[0].clone() * &det2(&c0[1], &c2[1], &c0[2], &c2[2])
        + c2[0].clone() * &det2(&c0[1], &c1[1], &c0[2], &c1[2])
}

/// Solves [c0 c1 c2] x = b by Cramer's rule; `None` when the columns are dependent.
pub fn cramer3<F: OrderedField>(cols: [&[F; 3]; 3], b: &[F; 3]) -> Option<[F; 3]> {
    let d = det3(cols[0], cols[1], cols[2]);
    if d.is_zero() {
        return None;
    }
    Some([
        det3(b, cols[1], cols[2]) / &d,
        det3(cols[0], b, cols[2]) / &d,
        det3(cols[0], cols[1], b) / &d,
    ])
}

/// Solves the rows `r0, r1` of [c0 c1] x = b by Cramer's rule; `None` when that 2×2 minor
/// vanishes.
pub fn cramer2<F: OrderedField>(
    c0: &[F; 3],
    c1: &[F; 3],
    b: &[F; 3],
    (r0, r1): (usize, usize),
) -> Option<[F; 2]> {
    let d = det2(&c0[r0], &c1[r0], &c0[r1], &c1[r1]);
    if d.is_zero() {
        return None;
    }
    Some([
        det2(&b[r0], &c1[r0], &b[r1], &c1[r1]) / &d,
        det2(&c0[r0], &b[r0], &c0[r1], &b[r1]) / &d,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use polybound_exact::Rational;

    fn r(v: i64) -> Rational {
        Rational::from_i64(v)
    }

    #[test]
    fn cramer_and_rank_by_hand() {
        // [[2,0,1],[1,1,0],[0,3,1]] x = (3, 2, 4)  →  x = (1, 1, 1)
        let c0 = [r(2), r(1), r(0)];
        let c1 = [r(0), r(1), r(3)];
        let c2 = [r(1), r(0), r(1)];
        assert_eq!(det3(&c0, &c1, &c2), r(5));
        let x = cramer3([&c0, &c1, &c2], &[r(3), r(2), r(4)]).unwrap();
        assert_eq!(x, [r(1), r(1), r(1)]);
        assert!(cramer3([&c0, &c0, &c2], &[r(1), r(1), r(1)]).is_none());
        let y = cramer2(&c0, &c1, &[r(2), r(2), r(3)], (0, 1)).unwrap();
        assert_eq!(y, [r(1), r(1)]);
        assert_eq!(
            rank(&[vec![r(1), r(2)], vec![r(2), r(4)], vec![r(0), r(0)]]),
            1
        );
        assert_eq!(rank(&[vec![r(0), r(1)], vec![r(1), r(0)]]), 2);
    }
}
