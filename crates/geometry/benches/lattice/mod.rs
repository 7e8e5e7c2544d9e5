//! The generated grasps of the basis-route benchmarks (`benches/bound.rs` at the workspace
//! root, `appendix_c.rs` here, `examples/appendix_c_once.rs`): k contacts at distinct lattice
//! points with small integer normals roughly toward the origin (never zero), and the fixed
//! wrench they balance.

use polybound_exact::{OrderedField, Rational};
use polybound_geometry::{GraspMatrix, PointContact};

/// k contacts at distinct lattice points, normals roughly toward the origin.
pub fn grasp(k: usize) -> GraspMatrix<Rational> {
    let r = |v: i64| Rational::from_i64(v);
    let contacts: Vec<PointContact<Rational>> = (0..k as i64)
        .map(|i| {
            let (x, y) = ((i * 7) % 11 - 5, (i * 3) % 13 - 6);
            let (nx, ny) = (
                -x.signum() * (1 + i % 3),
                -y.signum() * (1 + i % 2) + i64::from(x == 0 && y == 0),
            );
            let (nx, ny) = if nx == 0 && ny == 0 { (1, 1) } else { (nx, ny) };
            PointContact {
                position: [r(x), r(y)],
                normal: [r(nx), r(ny)],
            }
        })
        .collect();
    GraspMatrix::new(&contacts)
}

/// The wrench (1, −2, 3).
pub fn wrench() -> [Rational; 3] {
    [
        Rational::from_i64(1),
        Rational::from_i64(-2),
        Rational::from_i64(3),
    ]
}
