//! The kernel's tope count (NBC sets of the normals' matroid, Zaslavsky–Björner) against
//! the enumerations: the planar great-circle sweep and lexicographic perturbation, and the
//! spatial incremental LPs and brute force over all sign vectors — on random, grid-like
//! (parallel and repeated columns), rank-deficient and frictionless grasps, in Q and Q(√3).

use polybound_exact::{parse_number, OrderedField, Quadratic, Rational};
use polybound_geometry::incremental::{topes, topes_brute_force};
use polybound_geometry::topes::{tope_count, topes_generic};
use polybound_geometry::{GraspMatrix as Planar, PointContact};
use polybound_geometry::{GraspMatrix, SpatialContact};
use polybound_kernel::{Prepared, Stream};

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn int(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next() % (hi - lo + 1) as u64) as i64
    }
}

fn count<F: OrderedField, const W: usize>(columns: &[[F; W]], active: &[bool]) -> u64 {
    match Prepared::<W>::new(columns, active, &[]) {
        Ok(p) => Stream::new(p).tope_count(),
        Err(_) => 1, // no hyperplane: the whole space is one cell
    }
}

#[test]
fn planar_counts_equal_the_sweep_and_the_perturbation() {
    let mut g = Rng(17);
    for trial in 0..150 {
        let k = g.int(1, 7) as usize;
        let spread = if trial % 3 == 0 { 1 } else { 4 };
        let pcs: Vec<PointContact<Rational>> = (0..k)
            .map(|_| {
                let n = loop {
                    let n = (g.int(-2, 2), g.int(-2, 2));
                    if n != (0, 0) {
                        break n;
                    }
                };
                PointContact {
                    position: [
                        Rational::from_i64(g.int(-spread, spread)),
                        Rational::from_i64(g.int(-spread, spread)),
                    ],
                    normal: [Rational::from_i64(n.0), Rational::from_i64(n.1)],
                }
            })
            .collect();
        let gm = Planar::new(&pcs);
        let c = count(&gm.columns, &vec![true; gm.dim()]);
        assert_eq!(c as usize, tope_count(&gm), "trial {trial}: sweep");
        assert_eq!(
            c as usize,
            topes_generic(&gm).len(),
            "trial {trial}: perturbation"
        );
    }
    // Q(√3): 30° normals.
    let q = |s: &str| parse_number(s).unwrap().value;
    let dirs = [
        ("sqrt(3)/2", "1/2"),
        ("1/2", "sqrt(3)/2"),
        ("0", "1"),
        ("-sqrt(3)/2", "1/2"),
    ];
    for k in 2..6 {
        let pcs: Vec<PointContact<Quadratic>> = (0..k)
            .map(|i| PointContact {
                position: [
                    q(&format!("{}", i as i64 - 2)),
                    q(&format!("{}*sqrt(3)", (i % 3) as i64 - 1)),
                ],
                normal: [q(dirs[i % 4].0), q(dirs[i % 4].1)],
            })
            .collect();
        let gm = Planar::new(&pcs);
        assert_eq!(
            count(&gm.columns, &vec![true; gm.dim()]) as usize,
            tope_count(&gm),
            "k = {k}"
        );
    }
}

#[test]
fn spatial_counts_equal_the_incremental_and_brute_force_enumerations() {
    let mut g = Rng(29);
    let r = Rational::from_i64;
    for trial in 0..40 {
        let k = g.int(1, 3) as usize;
        let contacts: Vec<SpatialContact<Rational>> = (0..k)
            .map(|_| {
                // Axis-aligned frames (grid-like, many dependencies) or random normals with
                // the default frame of the model.
                let axis = g.int(0, 2) as usize;
                let mut n = [r(0), r(0), r(0)];
                n[axis] = r(if g.int(0, 1) == 0 { 1 } else { -1 });
                let (u, v) = match axis {
                    0 => ([r(0), r(1), r(0)], [r(0), r(0), r(1)]),
                    1 => ([r(0), r(0), r(1)], [r(1), r(0), r(0)]),
                    _ => ([r(1), r(0), r(0)], [r(0), r(1), r(0)]),
                };
                SpatialContact {
                    position: [r(g.int(-2, 2)), r(g.int(-2, 2)), r(g.int(-2, 2))],
                    normal: n,
                    tangents: [u, v],
                    frictionless: trial % 4 == 0 && g.int(0, 1) == 0,
                }
            })
            .collect();
        let gm = GraspMatrix::spatial(&contacts);
        let c = count(&gm.columns, &gm.active);
        let listed = topes(&gm).len() as u64;
        assert_eq!(c, listed, "trial {trial}: incremental");
        if let Some(b) = topes_brute_force(&gm) {
            assert_eq!(c, b.len() as u64, "trial {trial}: brute force");
        }
    }
}
