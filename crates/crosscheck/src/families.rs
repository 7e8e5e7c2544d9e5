//! Generated grasp files of the kinds a designer has, for the benchmarks and the CLI's
//! timings (docs/performance.md, "Data"); each is deterministic in K and the seed.
//!
//! | family | dimension | numbers |
//! |---|---|---|
//! | `bench` | 2 | [`crate::cases::benchmark_grasp`] with μ = 1/2 (small integers) |
//! | `ring-int` | 2 | integer positions on a ring of radius 60, integer normals, load (12, −40, 310), μ = 3/10 |
//! | `ring-cad` | 2 | positions in mm with 4 decimals on a ring of radius 60, unit normals with 6 decimals, load (12.5, −40.25, 310.75), μ = 0.3 |
//! | `ring-sqrt3` | 2 | positions on rays at multiples of 30° (radii 10…), normals at ±30° off the inward ray: Q(√3), μ = 1/2 |
//! | `sphere-int` | 3 | integer points near a sphere of radius 20, integer normals tilted off the inward radius, a force (0, 0, −10) at (1, −1, 2), μ = 1/2 |
//! | `sphere-cad` | 3 | points on a sphere of radius 50 mm with 4 decimals, normals with 4 decimals tilted off the inward radius, a force (1.25, −2.5, −98.1) at (0.5, −0.25, 1), μ = 0.3 |

use crate::cases::benchmark_grasp;
use crate::rng::{seed_of, SplitMix64};
use serde_json::{json, Value};
use std::f64::consts::PI;

/// The family names [`family`] knows, in the order of the table above.
pub const FAMILIES: [&str; 6] = [
    "bench",
    "ring-int",
    "ring-cad",
    "ring-sqrt3",
    "sphere-int",
    "sphere-cad",
];

/// The grasp file of `name` with `k` contacts (the seed is ignored by `bench` and
/// `ring-sqrt3`), or `None` for an unknown family.
pub fn family(name: &str, k: usize, seed: u64) -> Option<Value> {
    Some(match name {
        "bench" => bench(k),
        "ring-int" => ring(k, seed, false),
        "ring-cad" => ring(k, seed, true),
        "ring-sqrt3" => ring_sqrt3(k),
        "sphere-int" => sphere(k, seed, false),
        "sphere-cad" => sphere(k, seed, true),
        _ => return None,
    })
}

/// Uniform in [−1, 1).
fn unit(rng: &mut SplitMix64) -> f64 {
    (rng.next_u64() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

/// x with `d` decimals, as exact text ("-0" is written "0").
fn dec(x: f64, d: usize) -> String {
    let s = format!("{x:.d$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0".to_string()
    } else {
        s
    }
}

pub fn bench(k: usize) -> Value {
    let case = benchmark_grasp(k);
    let s = |q: &crate::exact::Quadratic| q.to_string();
    let contacts: Vec<_> = case
        .contacts
        .iter()
        .map(|c| {
            json!({
                "position": [s(&c.position[0]), s(&c.position[1])],
                "normal": [s(&c.normal[0]), s(&c.normal[1])],
            })
        })
        .collect();
    json!({
        "name": format!("benchmark grasp k={k} ({})", case.id),
        "contacts": contacts,
        "wrench": [s(&case.wrench[0]), s(&case.wrench[1]), s(&case.wrench[2])],
        "friction": "1/2",
    })
}

/// The ring's angles and normal tilts (the same for `ring-int` and `ring-cad`).
fn ring_angles(k: usize, seed: u64) -> Vec<(f64, f64)> {
    let mut rng = SplitMix64::new(seed_of("ring", k as u64, seed));
    (0..k)
        .map(|i| {
            let theta = 2.0 * PI * (i as f64 + 0.4 * unit(&mut rng)) / k as f64;
            let tilt = 0.25 * unit(&mut rng);
            (theta, theta + PI + tilt)
        })
        .collect()
}

pub fn ring(k: usize, seed: u64, cad: bool) -> Value {
    let contacts: Vec<_> = ring_angles(k, seed)
        .into_iter()
        .map(|(theta, phi)| {
            let (p, n) = ([60.0 * theta.cos(), 60.0 * theta.sin()], [phi.cos(), phi.sin()]);
            if cad {
                json!({"position": [dec(p[0], 4), dec(p[1], 4)], "normal": [dec(n[0], 6), dec(n[1], 6)]})
            } else {
                let n = [(10.0 * n[0]).round(), (10.0 * n[1]).round()];
                json!({"position": [dec(p[0].round(), 0), dec(p[1].round(), 0)], "normal": [dec(n[0], 0), dec(n[1], 0)]})
            }
        })
        .collect();
    let (kind, wrench, mu) = if cad {
        ("4-decimal CAD", json!(["12.5", "-40.25", "310.75"]), "0.3")
    } else {
        ("small-integer", json!(["12", "-40", "310"]), "3/10")
    };
    json!({
        "name": format!("ring-{} k={k} seed={seed}: {kind} ring of radius 60", if cad { "cad" } else { "int" }),
        "contacts": contacts,
        "wrench": wrench,
        "friction": mu,
    })
}

/// cos and sin of 30°·m as exact text.
fn trig30(m: i64) -> (&'static str, &'static str) {
    const T: [(&str, &str); 12] = [
        ("1", "0"),
        ("sqrt(3)/2", "1/2"),
        ("1/2", "sqrt(3)/2"),
        ("0", "1"),
        ("-1/2", "sqrt(3)/2"),
        ("-sqrt(3)/2", "1/2"),
        ("-1", "0"),
        ("-sqrt(3)/2", "-1/2"),
        ("-1/2", "-sqrt(3)/2"),
        ("0", "-1"),
        ("1/2", "-sqrt(3)/2"),
        ("sqrt(3)/2", "-1/2"),
    ];
    T[m.rem_euclid(12) as usize]
}

pub fn ring_sqrt3(k: usize) -> Value {
    let contacts: Vec<_> = (0..k as i64)
        .map(|i| {
            let ray = (5 * i) % 12; // 5 is prime to 12: the rays cycle through all twelve
            let radius = 10 + i;
            let (c, s) = trig30(ray);
            let scale = |t: &str| match t {
                "0" => "0".to_string(),
                "1" => radius.to_string(),
                "-1" => (-radius).to_string(),
                t => format!("{radius}*{t}"),
            };
            let (nc, ns) = trig30(ray + 6 + if i % 2 == 0 { 1 } else { -1 });
            json!({"position": [scale(c), scale(s)], "normal": [nc, ns]})
        })
        .collect();
    json!({
        "name": format!("ring-sqrt3 k={k}: rays at multiples of 30 degrees, normals 30 degrees off the inward ray, in Q(sqrt(3))"),
        "contacts": contacts,
        "wrench": ["3", "-10", "25"],
        "friction": "1/2",
    })
}

/// A direction spread over the sphere (a Fibonacci lattice point, jittered).
fn sphere_point(i: usize, k: usize, rng: &mut SplitMix64) -> [f64; 3] {
    let z = 1.0 - (2.0 * i as f64 + 1.0 + 0.5 * unit(rng)) / k as f64;
    let r = (1.0 - z * z).max(0.0).sqrt();
    let phi = i as f64 * PI * (3.0 - 5f64.sqrt()) + 0.3 * unit(rng);
    [r * phi.cos(), r * phi.sin(), z]
}

pub fn sphere(k: usize, seed: u64, cad: bool) -> Value {
    let mut rng = SplitMix64::new(seed_of("sphere", k as u64, seed));
    let contacts: Vec<_> = (0..k)
        .map(|i| {
            let d = sphere_point(i, k, &mut rng);
            let tilt: [f64; 3] = std::array::from_fn(|_| 0.3 * unit(&mut rng));
            let n: [f64; 3] = std::array::from_fn(|a| -d[a] + tilt[a]);
            if cad {
                let len = n.iter().map(|x| x * x).sum::<f64>().sqrt();
                let p: Vec<_> = d.iter().map(|x| dec(50.0 * x, 4)).collect();
                let n: Vec<_> = n.iter().map(|x| dec(x / len, 4)).collect();
                json!({"position": p, "normal": n})
            } else {
                let p: Vec<_> = d.iter().map(|x| dec((20.0 * x).round(), 0)).collect();
                let mut nn: Vec<f64> = n.iter().map(|x| (5.0 * x).round()).collect();
                if nn.iter().all(|x| *x == 0.0) {
                    nn = d.iter().map(|x| -(5.0 * x).round()).collect();
                }
                let n: Vec<_> = nn.iter().map(|x| dec(*x, 0)).collect();
                json!({"position": p, "normal": n})
            }
        })
        .collect();
    let (kind, force, at, mu) = if cad {
        (
            "4-decimal CAD sphere of radius 50",
            json!(["1.25", "-2.5", "-98.1"]),
            json!(["0.5", "-0.25", "1"]),
            "0.3",
        )
    } else {
        (
            "small-integer sphere of radius 20",
            json!(["0", "0", "-10"]),
            json!(["1", "-1", "2"]),
            "1/2",
        )
    };
    json!({
        "name": format!("sphere-{} k={k} seed={seed}: {kind}", if cad { "cad" } else { "int" }),
        "dimension": 3,
        "contacts": contacts,
        "force": force,
        "at": at,
        "friction": mu,
    })
}
