//! Unit tests of the spatial views (crates/plot/src/spatial/views.rs).

use super::*;

#[test]
fn isometric_axes() {
    // z straight up, x down-left, y down-right, equal lengths √(2/3)
    let [x, y, z] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]].map(iso);
    assert!(z[0].abs() < 1e-12 && z[1] > 0.0);
    assert!(x[0] < 0.0 && x[1] < 0.0 && y[0] > 0.0 && y[1] < 0.0);
    for p in [x, y, z] {
        assert!(((p[0] * p[0] + p[1] * p[1]) - 2.0 / 3.0).abs() < 1e-12);
    }
    // the view direction (1,1,1) projects to a point
    let d = iso([1.0, 1.0, 1.0]);
    assert!(d[0].abs() < 1e-12 && d[1].abs() < 1e-12);
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn unit_vector(a: Axis) -> [f64; 3] {
    let mut e = [0.0; 3];
    e[a.0] = a.1;
    e
}

#[test]
fn orthographic_projections_are_right_handed_and_drop_the_view_axis() {
    let names = ["x-y", "x-z", "y-z"];
    let along = ["z", "y", "x"];
    for (n, proj) in Projection::AXES.into_iter().enumerate() {
        let [r, u, e] = proj.frame().unwrap();
        // right × up points at the viewer: not a mirror image
        assert_eq!(cross(unit_vector(r), unit_vector(u)), unit_vector(e));
        assert_eq!(proj.plane(), names[n]);
        assert!(proj
            .directions()
            .starts_with(&format!("seen along −{}", along[n])));
        // the view axis projects to the origin, and points toward the viewer
        assert_eq!(proj.apply(unit_vector(e)), [0.0, 0.0]);
        assert_eq!(proj.depth(unit_vector(e)), 1.0);
        // the right and up axes map to (1, 0) and (0, 1)
        assert_eq!(proj.apply(unit_vector(r)), [1.0, 0.0]);
        assert_eq!(proj.apply(unit_vector(u)), [0.0, 1.0]);
    }
    assert_eq!(Projection::Top.apply([1.0, 2.0, 3.0]), [1.0, 2.0]);
    assert_eq!(Projection::Front.apply([1.0, 2.0, 3.0]), [-1.0, 3.0]);
    assert_eq!(Projection::Side.apply([1.0, 2.0, 3.0]), [2.0, 3.0]);
    assert_eq!(Projection::Front.directions(), "seen along −y · x ←, z ↑");
    // the isometric eye is at (1, 1, 1): right × up is its direction
    let r = [-1.0 / 2f64.sqrt(), 1.0 / 2f64.sqrt(), 0.0];
    let u = [-1.0 / 6f64.sqrt(), -1.0 / 6f64.sqrt(), 2.0 / 6f64.sqrt()];
    let e = cross(r, u);
    for x in e {
        assert!((x - 1.0 / 3f64.sqrt()).abs() < 1e-12);
    }
    assert!((Projection::Isometric.depth([1.0, 1.0, 1.0]) - 3f64.sqrt()).abs() < 1e-12);
}

#[test]
fn labels_move_clear_of_each_other() {
    let mut labels = Labels::default();
    assert_eq!(labels.place(10.0, 10.0, "u1", 6.5, 7.5), [10.0, 10.0]);
    // far enough: stays
    assert_eq!(labels.place(40.0, 10.0, "u2", 6.5, 7.5), [40.0, 10.0]);
    // on top of the first: one step down, then two
    assert_eq!(labels.place(11.0, 10.0, "v1", 6.5, 7.5), [11.0, 17.5]);
    assert_eq!(labels.place(10.0, 10.0, "v2", 6.5, 7.5), [10.0, 25.0]);
    // a fixed right-anchored label ending at x = 60 pushes one starting at 58 down
    labels.fixed(60.0, 40.0, "3", 8.0, Anchor::End);
    assert_eq!(labels.place(58.0, 40.0, "x", 7.0, 8.0), [58.0, 48.0]);
    assert_eq!(labels.place(62.5, 40.0, "y", 7.0, 7.0), [62.5, 40.0]);
    assert_eq!(hidden_text(&[vec![1, 0], vec![3, 2, 4]]), "2, 1; 4, 3, 5");
}
