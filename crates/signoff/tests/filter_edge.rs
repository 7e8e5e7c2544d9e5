//! The streaming sign-off at the edge of its f64 filter (docs/kernel.md, "The filter's
//! bound"): exactly degenerate layouts (collinear, mirror-symmetric, repeated contacts,
//! ties between extremes), magnitudes from 1e−12 to 1e12 in the decimals, and
//! perturbations of relative size 1e−8 … 1e−24 — near-ties the filter must either decide
//! correctly or leave to the exact solver. Every verdict, extreme, named vertex, violation
//! and preload scale must equal the materialised route's (exact BigRational elimination,
//! no filter). The deterministic tests show that the edge is reached: the exact solver runs
//! on the cases built for it. The same in Q(√3): exact 30° ties, and normals cut from √3
//! to 8 … 40 decimals beside the exact ray.

use crate::support;

use polybound_exact::{OrderedField, Rational};
use polybound_geometry::{GraspMatrix, PointContact};
use polybound_signoff::Setup;
use proptest::prelude::*;
use support::{compare, num};

/// A small-integer base layout, each contact (x, y, n_x, n_y).
#[derive(Clone, Debug)]
struct Layout {
    contacts: Vec<(i64, i64, i64, i64)>,
}

/// Layouts with exact structure: collinear positions, mirror pairs, repeated contacts.
fn layout() -> impl Strategy<Value = Layout> {
    let contact = (-3i64..=3, -3i64..=3, -3i64..=3, -3i64..=3)
        .prop_filter("a nonzero normal", |c| (c.2, c.3) != (0, 0));
    (prop::collection::vec(contact, 2..=4), 0u8..4).prop_map(|(mut cs, kind)| {
        match kind {
            // every position on the x-axis
            0 => cs.iter_mut().for_each(|c| c.1 = 0),
            // mirror image of the first contact about the y-axis
            1 => {
                let (x, y, nx, ny) = cs[0];
                cs.push((-x, y, -nx, ny));
            }
            // the first contact repeated
            2 => cs.push(cs[0]),
            _ => {}
        }
        Layout { contacts: cs }
    })
}

/// The number `v · 10^e`, plus `10^(e − q)` when `q` is given (a perturbation of relative
/// size about 10^−q), as exact decimal text.
fn scaled(v: i64, e: i32, q: Option<i32>) -> String {
    match q {
        None => format!("{v}e{e}"),
        Some(q) => {
            // v·10^e + 10^(e−q) = (v·10^q + 1)·10^(e−q)
            let m = v as i128 * 10i128.pow(q as u32) + 1;
            format!("{m}e{}", e - q)
        }
    }
}

fn setup(
    l: &Layout,
    e_pos: i32,
    e_norm: i32,
    perturb: Option<(usize, i32)>,
    mu: &str,
    w: [i64; 3],
) -> Option<Setup<Rational>> {
    let pcs: Vec<PointContact<Rational>> = l
        .contacts
        .iter()
        .enumerate()
        .map(|(i, &(x, y, nx, ny))| {
            let q = perturb.and_then(|(j, q)| (j == i).then_some(q));
            PointContact {
                position: [num(&scaled(x, e_pos, q)), num(&scaled(y, e_pos, None))],
                normal: [num(&scaled(nx, e_norm, None)), num(&scaled(ny, e_norm, q))],
            }
        })
        .collect();
    // The wrench in the grasp's units: forces scale with the normals, the moment with both.
    let w = [
        num(&scaled(w[0], e_norm, None)),
        num(&scaled(w[1], e_norm, None)),
        num(&scaled(w[2], e_pos + e_norm, None)),
    ];
    balanced(&pcs, w, mu)
}

/// The setup of the contacts under wrench w with one μ and no preload, or `None` when the
/// contacts cannot balance w.
fn balanced<F: OrderedField>(pcs: &[PointContact<F>], w: [F; 3], mu: &str) -> Option<Setup<F>> {
    let grasp = GraspMatrix::new(pcs);
    if !grasp.balances(&w) {
        return None;
    }
    Some(Setup {
        grasp,
        friction: vec![num(mu); pcs.len()],
        preload: None,
        wrench_vertices: vec![w],
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 160, .. ProptestConfig::default() })]

    #[test]
    fn the_stream_agrees_with_the_exact_route_at_the_filter_edge(
        l in layout(),
        e_pos in -12i32..=12,
        e_norm in -12i32..=12,
        perturb in prop::option::of((0usize..4, prop::sample::select(vec![8, 16, 24]))),
        mu in prop::sample::select(vec!["0", "3/10", "1/2", "1"]),
        w in (-3i64..=3, -3i64..=3, -3i64..=3),
    ) {
        let perturb = perturb.filter(|(j, _)| *j < l.contacts.len());
        if let Some(s) = setup(&l, e_pos, e_norm, perturb, mu, [w.0, w.1, w.2]) {
            compare(&s, &format!("{l:?} e = ({e_pos}, {e_norm}) perturb {perturb:?} mu {mu} w {w:?}"));
        }
    }
}

/// Four contacts on one line at 1e12 with a perturbation of relative size 1e−20 on one:
/// the 3 × 3 minors of the three exactly collinear columns vanish exactly, those with the
/// perturbed one are ~1e−20 of their scale. The f64 filter cannot decide them; the exact
/// solver must, and the results must match.
#[test]
fn near_collinear_contacts_at_large_magnitude_reach_the_exact_solver() {
    let l = Layout {
        contacts: vec![(-2, 0, 1, 1), (0, 0, 0, 1), (1, 0, -1, 2), (3, 0, -1, 1)],
    };
    let mut undecided = 0;
    for (e_pos, q) in [(12, 20), (-12, 20), (0, 24), (6, 16)] {
        let s = setup(&l, e_pos, 0, Some((2, q)), "1/2", [0, -1, 0]).expect("balanced");
        let (_, _, _, exact) = compare(&s, &format!("e_pos = {e_pos}, q = {q}"));
        undecided += exact;
    }
    assert!(undecided > 0, "the exact solver never ran");
}

/// A mirror-symmetric grasp: ties between extremes (the same |Δf_t| at mirrored vertices)
/// and exactly degenerate bases, at 1e−12 and 1e12. The first vertex attaining each
/// extreme must be the materialised route's.
#[test]
fn mirror_symmetric_ties_agree_at_both_ends_of_the_magnitudes() {
    let l = Layout {
        contacts: vec![
            (-2, 1, 1, -1),
            (2, 1, -1, -1),
            (-1, -2, 1, 1),
            (1, -2, -1, 1),
        ],
    };
    for e in [-12, -6, 0, 6, 12] {
        let s = setup(&l, e, -e, None, "3/10", [0, -1, 0]).expect("balanced");
        compare(&s, &format!("mirror, e = {e}"));
        // The mirror about the y-axis swaps contacts 0 ↔ 1 and 2 ↔ 3 and fixes the wrench,
        // so P̄ is symmetric: mirrored contacts have the same extremes.
        let r = polybound_signoff::sign_off(&s).expect("balanced");
        for (a, b) in [(0, 1), (2, 3)] {
            let (x, y) = (&r.extremes[a], &r.extremes[b]);
            assert_eq!(x.min_normal, y.min_normal, "e = {e}: m_{a} = m_{b}");
            assert_eq!(x.max_tangential, y.max_tangential, "e = {e}: M_{a} = M_{b}");
        }
    }
}

/// √3 to 60 decimals (truncated): its prefixes are rational normals that nearly coincide
/// with the exact (1, √3) direction.
const SQRT3: &str = "1.732050807568877293527446341505872366942805253810380628055806";

/// How a contact's normal is written in the Q(√3) layouts.
#[derive(Clone, Copy, Debug)]
enum Normal {
    /// The layout's integers.
    Integer,
    /// ±(1, √3) or ±(√3, 1): rays at multiples of 30°, exact ties between contacts.
    Surd { sixty: bool },
    /// (1, √3) with √3 cut to `digits` decimals: a near-tie with the exact ray, of relative
    /// size 10^−digits, which the f64 filter cannot decide past ~16 digits.
    Cut { digits: usize },
}

fn surd_normal(kind: Normal, nx: i64, ny: i64) -> [String; 2] {
    let sign = |v: i64| if v < 0 { "-" } else { "" };
    let (a, b) = match kind {
        Normal::Integer => return [nx.to_string(), ny.to_string()],
        Normal::Surd { sixty: false } => ("1".to_string(), "sqrt(3)".to_string()),
        Normal::Surd { sixty: true } => ("sqrt(3)".to_string(), "1".to_string()),
        Normal::Cut { digits } => ("1".to_string(), SQRT3[..2 + digits].to_string()),
    };
    [format!("{}{a}", sign(nx)), format!("{}{b}", sign(ny))]
}

fn surd_setup(
    l: &Layout,
    kinds: &[Normal],
    e_pos: i32,
    mu: &str,
    w: [i64; 3],
) -> Option<Setup<polybound_exact::Quadratic>> {
    let pcs: Vec<PointContact<polybound_exact::Quadratic>> = l
        .contacts
        .iter()
        .zip(kinds.iter().cycle())
        .map(|(&(x, y, nx, ny), &kind)| {
            let [a, b] = surd_normal(kind, nx, ny);
            PointContact {
                position: [num(&scaled(x, e_pos, None)), num(&scaled(y, e_pos, None))],
                normal: [num(&a), num(&b)],
            }
        })
        .collect();
    let w = [
        num(&w[0].to_string()),
        num(&w[1].to_string()),
        num(&scaled(w[2], e_pos, None)),
    ];
    balanced(&pcs, w, mu)
}

fn normal_kind() -> impl Strategy<Value = Normal> {
    prop_oneof![
        Just(Normal::Integer),
        any::<bool>().prop_map(|sixty| Normal::Surd { sixty }),
        prop::sample::select(vec![8usize, 15, 16, 17, 24, 40])
            .prop_map(|digits| Normal::Cut { digits }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, .. ProptestConfig::default() })]

    /// Q(√3): exact 30° ties and rational cuts of √3 beside the exact ray, at magnitudes
    /// 1e−9 … 1e9: the signs of a + b√3 the filter cannot decide go to Z[√3].
    #[test]
    fn the_stream_agrees_with_the_exact_route_in_q_sqrt3(
        l in layout(),
        kinds in prop::collection::vec(normal_kind(), 1..=4),
        e_pos in -9i32..=9,
        mu in prop::sample::select(vec!["0", "3/10", "1/2", "sqrt(3)/3"]),
        w in (-3i64..=3, -3i64..=3, -3i64..=3),
    ) {
        if let Some(s) = surd_setup(&l, &kinds, e_pos, mu, [w.0, w.1, w.2]) {
            compare(&s, &format!("{l:?} normals {kinds:?} e = {e_pos} mu {mu} w {w:?}"));
        }
    }
}

/// Two contacts on the exact 60° ray and one on its cut to 24 decimals: the bases with
/// the cut and the exact ray have determinants of relative size ~1e−24, which f64 cannot
/// resolve; the exact solver must run, and the results must match.
#[test]
fn cuts_of_sqrt3_beside_the_exact_ray_reach_the_exact_solver() {
    let l = Layout {
        contacts: vec![(-2, 0, 1, 1), (2, 0, -1, 1), (0, 3, 1, -1), (0, -3, 1, 1)],
    };
    let kinds = [
        Normal::Surd { sixty: false },
        Normal::Cut { digits: 24 },
        Normal::Surd { sixty: false },
        Normal::Integer,
    ];
    let mut undecided = 0;
    for e in [-6, 0, 6] {
        let s = surd_setup(&l, &kinds, e, "1/2", [0, -1, 0]).expect("balanced");
        let (_, _, _, exact) = compare(&s, &format!("cut beside the ray, e = {e}"));
        undecided += exact;
    }
    assert!(undecided > 0, "the exact solver never ran");
}
