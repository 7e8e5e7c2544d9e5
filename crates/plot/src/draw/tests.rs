//! Unit tests of the drawing module (crates/plot/src/draw/mod.rs).

use super::*;

#[test]
fn rounding_has_two_decimals_and_no_negative_zero() {
    assert_eq!(r2(1.23456), 1.23);
    assert_eq!(r2(-0.001).to_string(), "0");
    assert_eq!(r2(f64::NAN), 0.0);
    assert_eq!(r2(12.345).to_string().len(), "12.35".len());
}

#[test]
fn nice_ticks() {
    let t = ticks(-1.07, 1.07, 5);
    assert_eq!(t.values, vec![-1.0, -0.5, 0.0, 0.5, 1.0]);
    assert_eq!(t.decimals, 1);
    let labels: Vec<String> = t
        .values
        .iter()
        .map(|&v| tick_label(v, t.decimals))
        .collect();
    assert_eq!(labels, ["−1.0", "−0.5", "0", "0.5", "1.0"]);
    let t = ticks(0.0, 51000.0, 5);
    assert_eq!(t.values, vec![0.0, 20000.0, 40000.0]);
    assert!(ticks(1.0, 1.0, 5).values.is_empty());
}

#[test]
fn hull_drops_inner_and_collinear_points() {
    let h = hull(&[
        [0.0, 0.0],
        [1.0, 0.0],
        [2.0, 0.0],
        [2.0, 2.0],
        [0.0, 2.0],
        [1.0, 1.0],
        [0.0, 0.0],
    ]);
    assert_eq!(h, vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]);
    assert_eq!(
        hull(&[[1.0, 1.0], [0.0, 0.0], [2.0, 2.0]]),
        vec![[0.0, 0.0], [2.0, 2.0]]
    );
}

#[test]
fn wrap_keeps_words_whole() {
    let lines = wrap("aaaa bbbb cccc", 10.0, 60.0);
    assert_eq!(lines, ["aaaa bbbb", "cccc"]);
    assert_eq!(wrap("", 10.0, 50.0), [""]);
}
