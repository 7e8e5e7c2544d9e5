//! Facts the paper states about its examples, checked exactly. Expected values are derived
//! by hand in the comments (and in docs/examples.md).

use crate::common;
use common::*;
use polybound_exact::{OrderedField, Quadratic};
use polybound_geometry::{bound, Algorithm, SignVector};

fn both<F: OrderedField>(
    g: &polybound_geometry::GraspMatrix<F>,
    w: &[F; 3],
) -> polybound_geometry::Bound<F> {
    let a = bound(g, w, Algorithm::Basis).unwrap();
    let b = bound(g, w, Algorithm::Simplex).unwrap();
    assert_eq!(a, b, "the two routes disagree");
    a
}

/// Example 1: kernel ν(1,1,−1,1), −Ḡ†w = (f/2√2)(−1,1,1,1) and P̄ is the segment
/// −f/2√2 ≤ ν ≤ f/2√2. With f = 1 its ends are (f/√2)(−1,0,1,0) and (f/√2)(0,1,0,1).
#[test]
fn example1_bounded_segment() {
    let g = grasp_q(&[
        (["1", "-1"], ["-sqrt(2)/2", "sqrt(2)/2"]),
        (["1", "1"], ["-sqrt(2)/2", "-sqrt(2)/2"]),
    ]);
    let w = [q("1"), q("0"), q("0")];
    let b = both(&g, &w);
    assert_eq!(b.kernel_dimension, 1);
    assert_eq!(
        b.min_norm_solution,
        vq(&["-sqrt(2)/4", "sqrt(2)/4", "sqrt(2)/4", "sqrt(2)/4"])
    );
    assert_eq!(
        b.vertices,
        vec![
            vq(&["-sqrt(2)/2", "0", "sqrt(2)/2", "0"]),
            vq(&["0", "sqrt(2)/2", "0", "sqrt(2)/2"])
        ]
    );
    assert_eq!(b.pieces.len(), 1);
    assert_eq!(b.pieces[0].signs.to_string(), "-+++");
    assert_eq!(b.pieces[0].dimension, 1);
    // The kernel direction is (1,1,−1,1) up to scale.
    let e = &g.kernel_basis()[0];
    let s = e[0].clone();
    assert_eq!(
        e.iter().map(|x| x.clone() / &s).collect::<Vec<_>>(),
        vq(&["1", "1", "-1", "1"])
    );
}

/// Example 2, vertical force: −Ḡ†w = (f/2)(0,1,0,−1); P̄'s ends are (Δf1n, Δf2n) = (0, −f)
/// and (f, 0), tangential components 0.
#[test]
fn example2_vertical_segment() {
    let g = grasp_q(&[(["0", "-1"], ["0", "1"]), (["0", "1"], ["0", "-1"])]);
    let b = both(&g, &[q("0"), q("-1"), q("0")]);
    assert_eq!(b.min_norm_solution, vq(&["0", "1/2", "0", "-1/2"]));
    assert_eq!(
        b.vertices,
        vec![vq(&["0", "0", "0", "-1"]), vq(&["0", "1", "0", "0"])]
    );
    assert_eq!(
        b.pieces
            .iter()
            .map(|p| p.signs.to_string())
            .collect::<Vec<_>>(),
        vec!["0+0-"]
    );
}

/// Example 2, horizontal force: U touches V only on its boundary; P̄ is the single point
/// −Ḡ†w = (f/2)(−1,0,1,0).
#[test]
fn example2_horizontal_single_point() {
    let g = grasp_q(&[(["0", "-1"], ["0", "1"]), (["0", "1"], ["0", "-1"])]);
    let b = both(&g, &[q("1"), q("0"), q("0")]);
    assert_eq!(b.vertices, vec![vq(&["-1/2", "0", "1/2", "0"])]);
    assert_eq!(b.interior_quadrants, 0);
    assert_eq!(b.pieces.len(), 1);
    assert_eq!(b.pieces[0].dimension, 0);
}

/// Example 3: "V occupies 24 of the 6-D quadrants, while U intersects six" and the six listed
/// sign vectors K1..K6 hold exactly. The paper's "P has 18 vertices" does not: of the
/// C(6,3) = 20 column triples, four are dependent — (t1,t2,n3), (t1,n2,t3), (n1,t2,t3),
/// (n1,n2,n3), the four triple lines of the arrangement — and the other 16 give 16 distinct
/// basic solutions, which are the vertices (docs/math.md fact 3). The simplex route, which
/// never looks at bases, finds the same 16; docs/examples.md records the difference.
#[test]
fn example3_counts_and_sign_vectors() {
    let g = triangle();
    let b = both(&g, &[q("0"), q("0"), q("1")]);
    assert_eq!(b.topes.len(), 24);
    assert_eq!(b.interior_quadrants, 6);
    let mut interior: Vec<String> = b
        .pieces
        .iter()
        .filter(|p| !p.signs.has_zero())
        .map(|p| p.signs.to_string())
        .collect();
    interior.sort();
    // K1 = (−1,1,−1,−1,−1,−1), K2 = (−1,−1,−1,1,−1,−1), K3 = (−1,−1,−1,−1,−1,1),
    // K4 = (−1,−1,−1,1,−1,1), K5 = (−1,1,−1,−1,−1,1), K6 = (−1,1,−1,1,−1,−1)
    let mut paper = vec!["-+----", "---+--", "-----+", "---+-+", "-+---+", "-+-+--"];
    paper.sort();
    assert_eq!(interior, paper);
    assert_eq!(b.vertices.len(), 16);
    let singular: Vec<[usize; 3]> = (0..6)
        .flat_map(|a| (a + 1..6).flat_map(move |b| (b + 1..6).map(move |c| [a, b, c])))
        .filter(|&[a, b, c]| {
            polybound_geometry::linalg::det3(&g.columns[a], &g.columns[b], &g.columns[c]).is_zero()
        })
        .collect();
    assert_eq!(singular, vec![[0, 2, 5], [0, 3, 4], [1, 2, 4], [1, 3, 5]]);
    // −Ḡ†w = −(τ/3ρ)(1,0,1,0,1,0)
    assert_eq!(
        b.min_norm_solution,
        vq(&["-1/3", "0", "-1/3", "0", "-1/3", "0"])
    );
    // The paper's kernel basis (eq. 15, pairwise squeeze forces) lies in ker Ḡ for our ordering.
    for col in [
        ["0", "0", "1", "sqrt(3)", "-1", "sqrt(3)"],
        ["-1", "sqrt(3)", "0", "0", "1", "sqrt(3)"],
        ["1", "sqrt(3)", "-1", "sqrt(3)", "0", "0"],
    ] {
        assert!(g.apply(&vq(&col)).iter().all(|x| x.is_zero()));
    }
}

/// Example 4 (downward force at the ellipse centre, origin where the normals meet; ρ0 = 1,
/// ρ1 = √2): candidate ends ν = ±(1/2)(ρ0/ρ1) = ±√2/4 and ±(1/√2 + ρ0/2ρ1) = ±3√2/4; P̄ is
/// I1 ∪ I2 ∪ I3 = [−3√2/4, 3√2/4] in ν, with I1, I3 in quadrants (−1,1,1,−1), (1,1,−1,−1).
#[test]
fn example4_three_intervals() {
    let g = grasp_q(&[
        (["1", "-1"], ["-sqrt(2)/2", "sqrt(2)/2"]),
        (["1", "1"], ["-sqrt(2)/2", "-sqrt(2)/2"]),
    ]);
    let b = both(&g, &[q("0"), q("-1"), q("1")]);
    let y0 = &b.min_norm_solution;
    assert_eq!(
        y0,
        &vq(&["-sqrt(2)/4", "3*sqrt(2)/4", "-sqrt(2)/4", "-3*sqrt(2)/4"])
    );
    // ν of a point y = (1,1,−1,1)ν + y0 is y_t1 − y0_t1.
    let nus: Vec<Quadratic> = b.vertices.iter().map(|v| v[0].clone() - &y0[0]).collect();
    assert_eq!(
        nus,
        vq(&["-3*sqrt(2)/4", "-sqrt(2)/4", "sqrt(2)/4", "3*sqrt(2)/4"])
    );
    let signs: Vec<String> = b.pieces.iter().map(|p| p.signs.to_string()).collect();
    assert_eq!(signs, vec!["++--", "-++-", "-+--"]);
    // Δf2n ≤ 0 on all of P̄, least −2(1/√2 + ρ0/2ρ1) = −3√2/2.
    assert!(b.vertices.iter().all(|v| !v[3].is_positive()));
    assert_eq!(
        b.vertices.iter().map(|v| v[3].clone()).min().unwrap(),
        q("-3*sqrt(2)/2")
    );
}

/// Lemma 3.3: −Ḡ†w ∈ P̄ — it conforms to some tope, and lies in a piece's hull.
#[test]
fn lemma_3_3_min_norm_solution_in_bound() {
    let g = triangle();
    let b = bound(&g, &[q("1/2"), q("-2"), q("1")], Algorithm::Basis).unwrap();
    let s = SignVector::of(&b.min_norm_solution);
    assert!(b.topes.iter().any(|x| s.conforms_to(x)));
    assert!(b
        .pieces
        .iter()
        .any(|p| in_hull(&b.min_norm_solution, &p.vertices)));
}

/// A grasp whose contacts all sit at one point has rank 2: it balances forces through that
/// point but no torque about it.
#[test]
fn rank_two_grasp_balances_only_its_range() {
    let g = grasp_int(&[(0, 0, 0, 1), (0, 0, 1, 1), (0, 0, -1, 1)]);
    assert_eq!(g.rank(), 2);
    let b = bound(&g, &[r(1), r(-2), r(0)], Algorithm::Basis).unwrap();
    assert_eq!(b.kernel_dimension, 4);
    assert_eq!(
        b,
        bound(&g, &[r(1), r(-2), r(0)], Algorithm::Simplex).unwrap()
    );
    let err = bound(&g, &[r(0), r(0), r(1)], Algorithm::Basis).unwrap_err();
    assert!(err.to_string().contains("rank 2"), "{err}");
}
