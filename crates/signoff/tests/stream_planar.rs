//! The streaming planar sign-off against the materialised route (`sign_off`: every
//! distinct vertex in a list), on random grasps with integer, 4-decimal and Q(√3) data,
//! wrench sets, every μ kind, with and without equilibrium preloads, and degenerate
//! layouts: the same vertex count, extremes and the vertices first attaining them (by
//! their positions in the full list), per-contact and overall worst violations, violation
//! count, preload scales, rule (18) and stiffness witness.

use crate::support;

use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_geometry::{GraspMatrix, PointContact};
use polybound_signoff::Setup;
use support::{compare, num, Rng};

#[derive(Clone, Copy, Debug)]
enum Data {
    Small,
    Decimal,
    Grid,
    Surd,
}

fn contact<F: OrderedField>(g: &mut Rng, data: Data) -> PointContact<F> {
    let (p, n): ([String; 2], [String; 2]) = match data {
        Data::Small => {
            let n = loop {
                let n = (g.int(-3, 3), g.int(-3, 3));
                if n != (0, 0) {
                    break n;
                }
            };
            (
                [g.int(-4, 4).to_string(), g.int(-4, 4).to_string()],
                [n.0.to_string(), n.1.to_string()],
            )
        }
        Data::Grid => {
            const D: [(i64, i64); 4] = [(1, 0), (0, 1), (-1, 0), (0, -1)];
            let d = D[g.int(0, 3) as usize];
            (
                [g.int(-2, 2).to_string(), g.int(-2, 2).to_string()],
                [d.0.to_string(), d.1.to_string()],
            )
        }
        Data::Decimal => {
            let d = |g: &mut Rng| format!("{}.{:04}", g.int(-60, 60), g.int(0, 9999));
            let n = |g: &mut Rng| {
                format!(
                    "{}0.{:06}",
                    if g.int(0, 1) == 0 { "-" } else { "" },
                    g.int(1, 999999)
                )
            };
            ([d(g), d(g)], [n(g), n(g)])
        }
        Data::Surd => {
            const D: [(&str, &str); 6] = [
                ("sqrt(3)/2", "1/2"),
                ("-1/2", "sqrt(3)/2"),
                ("0", "-1"),
                ("1", "0"),
                ("-sqrt(3)/2", "-1/2"),
                ("1/2", "-sqrt(3)/2"),
            ];
            let d = D[g.int(0, 5) as usize];
            (
                [
                    g.int(-3, 3).to_string(),
                    format!("{}*sqrt(3)", g.int(-2, 2)),
                ],
                [d.0.to_string(), d.1.to_string()],
            )
        }
    };
    PointContact {
        position: [num(&p[0]), num(&p[1])],
        normal: [num(&n[0]), num(&n[1])],
    }
}

/// A random setup, or `None` when its wrench vertices are not balanced.
fn setup<F: OrderedField>(g: &mut Rng, data: Data, k: usize) -> Option<Setup<F>> {
    let mut pcs: Vec<PointContact<F>> = (0..k).map(|_| contact(g, data)).collect();
    // Half the grasps are antipodal pairs (p, −p) squeezing along their line: their kernel
    // holds preloads strictly inside every cone, so least scales are positive.
    if g.int(0, 1) == 0 && k >= 2 {
        for i in 0..k / 2 {
            let p = pcs[2 * i].position.clone();
            if p.iter().all(|x| x.is_zero()) {
                continue;
            }
            let minus = [-p[0].clone(), -p[1].clone()];
            pcs[2 * i].normal = minus.clone();
            pcs[2 * i + 1] = PointContact {
                position: minus,
                normal: p,
            };
        }
    }
    let grasp = GraspMatrix::new(&pcs);
    let nw = g.int(1, 3) as usize;
    let ws: Vec<[F; 3]> = (0..nw)
        .map(|_| [0, 1, 2].map(|_| F::from_i64(g.int(-3, 3))))
        .collect();
    if ws.iter().any(|w| !grasp.balances(w)) {
        return None;
    }
    let mut distinct: Vec<[F; 3]> = Vec::new();
    for w in ws {
        if !distinct.contains(&w) {
            distinct.push(w);
        }
    }
    const MU: [&str; 5] = ["0", "3/10", "1/2", "1", "2"];
    let friction: Vec<F> = (0..k).map(|_| num(MU[g.int(0, 4) as usize])).collect();
    let kernel = grasp.kernel_basis();
    // An equilibrium preload: a random combination of the kernel, preferring one inside
    // every cone (so that a least scale exists) when a few tries find one.
    let preload = if kernel.is_empty() || g.int(0, 2) == 0 {
        None
    } else {
        let mut pick: Option<Vec<F>> = None;
        for _ in 0..30 {
            let mut f0 = vec![F::zero(); 2 * k];
            for b in &kernel {
                let c = F::from_i64(g.int(-3, 3));
                for (x, y) in f0.iter_mut().zip(b) {
                    *x = x.clone() + c.clone() * y;
                }
            }
            let inside = (0..k).all(|i| {
                let (t, n) = (&f0[2 * i], &f0[2 * i + 1]);
                !n.is_negative() && t.abs() <= friction[i].clone() * n
            });
            let nonzero = f0.iter().any(|x| !x.is_zero());
            if pick.is_none() || (inside && nonzero) {
                pick = Some(f0);
                if inside && nonzero {
                    break;
                }
            }
        }
        let f0 = pick.expect("a try");
        Some(
            (0..k)
                .map(|i| [f0[2 * i].clone(), f0[2 * i + 1].clone()])
                .collect(),
        )
    };
    Some(Setup {
        grasp,
        friction,
        preload,
        wrench_vertices: distinct,
    })
}

fn sweep<F: OrderedField>(data: Data, seed: u64, cases: usize) {
    let mut g = Rng(seed);
    let mut done = 0;
    let mut tries = 0;
    let cases = std::env::var("POLYBOUND_STREAM_CASES")
        .ok()
        .and_then(|x| x.parse().ok())
        .unwrap_or(cases);
    let (mut fails, mut scaled, mut degenerate) = (0, 0, 0);
    while done < cases && tries < 20 * cases {
        tries += 1;
        let k = g.int(2, 6) as usize;
        if let Some(s) = setup::<F>(&mut g, data, k) {
            let (f, p, d, _) = compare(&s, &format!("{data:?} k={k} try {tries}"));
            (fails, scaled, degenerate) = (
                fails + f as usize,
                scaled + p as usize,
                degenerate + d as usize,
            );
            done += 1;
        }
    }
    assert!(done == cases, "{data:?}: only {done} balanced grasps");
    // The sweep covers what it claims: failures, preloads with a positive least scale, and
    // degenerate vertices.
    let need_degenerate = !matches!(data, Data::Decimal);
    assert!(
        fails > 0 && scaled > 0 && (degenerate > 0 || !need_degenerate),
        "{data:?}: {fails} failing, {scaled} scaled, {degenerate} degenerate"
    );
}

#[test]
fn small_integers() {
    sweep::<Rational>(Data::Small, 1, 60);
}

#[test]
fn grids_with_exact_ties() {
    sweep::<Rational>(Data::Grid, 2, 60);
}

#[test]
fn four_decimal_coordinates() {
    sweep::<Rational>(Data::Decimal, 3, 30);
}

#[test]
fn quadratic_field() {
    sweep::<Quadratic>(Data::Surd, 4, 40);
}

/// Preloads whose exact values lie past f64's range — numerators and denominators of
/// 1 300 bits (a synthesised optimum can carry such fractions), or values of 10^±400 —
/// have enclosures the filter may not use; the stream then decides exactly, never with
/// an invalid enclosure (this panicked on a synthesised preload before) and agrees with
/// the materialised route.
#[test]
fn preloads_past_the_range_of_f64() {
    let ten = num_bigint::BigInt::from(10);
    let scales: Vec<Rational> = vec![
        Rational::new(ten.pow(400) + 7, ten.pow(399) * 3),
        Rational::from_integer(ten.pow(400)),
        Rational::new(1.into(), ten.pow(400)),
    ];
    let mut g = Rng(11);
    let mut done = 0;
    while done < 12 {
        let k = g.int(2, 5) as usize;
        let Some(s) = setup::<Rational>(&mut g, Data::Small, k) else {
            continue;
        };
        let Some(p) = &s.preload else { continue };
        for l in &scales {
            let scaled = Setup {
                preload: Some(
                    p.iter()
                        .map(|[t, n]| [t.clone() * l, n.clone() * l])
                        .collect(),
                ),
                ..s.clone()
            };
            compare(
                &scaled,
                &format!("k={k} case {done} scale of {} bits", l.bit_size()),
            );
        }
        done += 1;
    }
}
