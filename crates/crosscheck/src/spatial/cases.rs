//! The 3-D cases: the tripod of docs/spatial.md, generated grasps (generic, frictionless,
//! grid, near-parallel) and the files under `fixtures3d/`, as exact [`Case3`]s.

use crate::files::read_fixtures;
use crate::rng::{seed_of, SplitMix64};
use num_bigint::BigInt;
use num_rational::BigRational;
use polybound_exact::Quadratic;
use polybound_model::spatial::{default_tangents, parse_grasp3, Contact3, Grasp3, WrenchSet6};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Which population a 3-D case belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Family3 {
    /// A file under `fixtures3d/` (the whole file: every wrench vertex, the sign-off).
    Fixture,
    /// The tripod of docs/spatial.md built in code (μ = 1/2, weight at the centroid).
    Tripod,
    /// Random integer positions in [−5, 5]³ and normals in [−3, 3]³, default frames,
    /// μ ∈ {1/4, 1/2, 1}, an integer wrench, a squeezing preload on odd seeds.
    Generic,
    /// As generic with the last contact frictionless.
    Frictionless,
    /// Positions in [−2, 2]³ and axis normals: many exact degeneracies.
    Grid,
    /// Three contacts on opposite faces of a box, normals tilted by δ = 10⁻ᵐ (δ = 0: exactly
    /// parallel and antiparallel).
    NearParallel,
    /// The benchmarks' contacts spread over a sphere, integer coordinates, μ = 1/2
    /// ([`crate::families`], `sphere-int`).
    SphereInt,
    /// The same with 4-decimal coordinates and μ = 0.3 (`sphere-cad`).
    SphereCad,
}

impl Family3 {
    pub fn name(self) -> &'static str {
        match self {
            Family3::Fixture => "fixture",
            Family3::Tripod => "tripod",
            Family3::Generic => "generic",
            Family3::Frictionless => "frictionless",
            Family3::Grid => "grid",
            Family3::NearParallel => "near-parallel",
            Family3::SphereInt => "sphere-int",
            Family3::SphereCad => "sphere-cad",
        }
    }
}

/// One 3-D grasp file's content, exactly.
#[derive(Clone, Debug)]
pub struct Case3 {
    pub id: String,
    pub family: Family3,
    /// δ = 10⁻ᵐ for the near-parallel family.
    pub param_exp: Option<u32>,
    pub grasp: Grasp3<Quadratic>,
    /// Compare the topes (the exact ones dominate the cost); `false` for the sign-off
    /// fixtures under `fixtures3d/signoff/`, whose bound is compared by its vertices.
    pub compare_topes: bool,
}

impl Case3 {
    /// Expected to agree (the `spatial` module doc).
    pub fn expected_to_agree(&self) -> bool {
        !(self.family == Family3::NearParallel && self.param_exp.is_some_and(|m| m > 2))
    }
}

fn ratio(p: i64, q: i64) -> Quadratic {
    Quadratic::from_rational(BigRational::new(BigInt::from(p), BigInt::from(q)))
}

fn int(v: i64) -> Quadratic {
    ratio(v, 1)
}

fn contact(p: [Quadratic; 3], n: [Quadratic; 3], frictionless: bool) -> Contact3<Quadratic> {
    Contact3 {
        tangents: default_tangents(&n),
        position: p,
        normal: n,
        tangents_given: false,
        friction: None,
        frictionless,
    }
}

fn grasp(
    name: &str,
    contacts: Vec<Contact3<Quadratic>>,
    wrench: [Quadratic; 6],
    mu: Quadratic,
) -> Grasp3<Quadratic> {
    Grasp3 {
        name: Some(name.to_string()),
        contacts,
        wrench: WrenchSet6::Single(wrench),
        friction: Some(mu),
        preload: None,
        friction_pyramid: None,
        radicand: None,
    }
}

/// The tripod of docs/spatial.md: contacts (2,0,0), (−1,1,0), (−1,−1,0) (centroid 0),
/// normals (0,0,1), μ = 1/2, the unit weight (0,0,−1) at (0,0,1): τ = (0,0,1) × (0,0,−1) = 0.
pub fn tripod() -> Case3 {
    let z = || int(0);
    let contacts = [(2, 0), (-1, 1), (-1, -1)]
        .iter()
        .map(|&(x, y)| contact([int(x), int(y), z()], [z(), z(), int(1)], false))
        .collect();
    let w = [z(), z(), int(-1), z(), z(), z()];
    Case3 {
        id: "tripod (in code)".into(),
        family: Family3::Tripod,
        param_exp: None,
        grasp: grasp("tripod", contacts, w, ratio(1, 2)),
        compare_topes: true,
    }
}

/// α of a world force f in a contact's frame: α_x = f·x / |x|² (exact).
fn alpha_of(c: &Contact3<Quadratic>, f: &[Quadratic; 3]) -> [Quadratic; 3] {
    let d = |a: &[Quadratic; 3]| {
        polybound_model::spatial::dot(a, f) / polybound_model::spatial::dot(a, a)
    };
    if c.frictionless {
        [int(0), int(0), d(&c.normal)]
    } else {
        [d(&c.tangents[0]), d(&c.tangents[1]), d(&c.normal)]
    }
}

/// A squeezing preload: for each consecutive pair (i, i + 1) of frictional contacts, equal
/// and opposite forces along the line through them (zero net force and torque, so in
/// equilibrium exactly), pointing from i to i + 1 at i. Frictionless contacts get 0.
fn squeeze(contacts: &[Contact3<Quadratic>]) -> Vec<[Quadratic; 3]> {
    let k = contacts.len();
    let mut f: Vec<[Quadratic; 3]> = vec![[int(0), int(0), int(0)]; k];
    let fr: Vec<usize> = (0..k).filter(|&i| !contacts[i].frictionless).collect();
    for w in fr.windows(2) {
        let (i, j) = (w[0], w[1]);
        let d: [Quadratic; 3] =
            std::array::from_fn(|a| contacts[j].position[a].clone() - &contacts[i].position[a]);
        for a in 0..3 {
            f[i][a] = f[i][a].clone() + &d[a];
            f[j][a] = f[j][a].clone() - &d[a];
        }
    }
    contacts
        .iter()
        .zip(&f)
        .map(|(c, f)| alpha_of(c, f))
        .collect()
}

/// Random integer data (the `spatial` module doc, [`Family3::Generic`]); `frictionless`: the last
/// contact is frictionless.
pub fn generic3(k: usize, seed: u64, frictionless: bool) -> Case3 {
    let mut rng = SplitMix64::new(seed);
    let mut contacts = Vec::with_capacity(k);
    for i in 0..k {
        let p = [0; 3].map(|_| int(rng.range(-5, 5)));
        let n = loop {
            let n = [rng.range(-3, 3), rng.range(-3, 3), rng.range(-3, 3)];
            if n != [0, 0, 0] {
                break n.map(int);
            }
        };
        contacts.push(contact(p, n, frictionless && i + 1 == k));
    }
    let w = loop {
        let w: [i64; 6] = std::array::from_fn(|_| rng.range(-3, 3));
        if w != [0; 6] {
            break w.map(int);
        }
    };
    let mu = [ratio(1, 4), ratio(1, 2), int(1)][rng.range(0, 2) as usize].clone();
    let family = if frictionless {
        Family3::Frictionless
    } else {
        Family3::Generic
    };
    let mut g = grasp("generic", contacts, w, mu);
    if seed % 2 == 1 {
        g.preload = Some(squeeze(&g.contacts));
    }
    Case3 {
        id: format!("{} k={k} seed={seed:#x}", family.name()),
        family,
        param_exp: None,
        grasp: g,
        compare_topes: true,
    }
}

/// Integer positions in [−2, 2]³, normals among ±e_x, ±e_y, ±e_z, μ = 1/2.
pub fn grid3(k: usize, index: u64) -> Case3 {
    let mut rng = SplitMix64::new(seed_of("grid3", k as u64, index));
    let contacts = (0..k)
        .map(|_| {
            let p = [0; 3].map(|_| int(rng.range(-2, 2)));
            let axis = rng.range(0, 2) as usize;
            let sign = if rng.range(0, 1) == 0 { 1 } else { -1 };
            let n: [Quadratic; 3] = std::array::from_fn(|a| int(if a == axis { sign } else { 0 }));
            contact(p, n, false)
        })
        .collect();
    let w = loop {
        let w: [i64; 6] = std::array::from_fn(|_| rng.range(-2, 2));
        if w != [0; 6] {
            break w.map(int);
        }
    };
    Case3 {
        id: format!("grid k={k} #{index}"),
        family: Family3::Grid,
        param_exp: None,
        grasp: grasp("grid", contacts, w, ratio(1, 2)),
        compare_topes: true,
    }
}

/// Three contacts on the faces x = ±1 of a box, at (1, 1/2, 1/2), (1, −1/2, −1/2),
/// (−1, 1/2, −1/2), normals (∓1, s_i δ, t_i δ) (exactly (anti)parallel for δ = 0), μ = 1/2, wrench (1/3, −1/2, 1/5, 1/7, −1/3, 1/4).
pub fn near_parallel3(delta_exp: Option<u32>) -> Case3 {
    let delta = match delta_exp {
        None => int(0),
        Some(m) => {
            Quadratic::from_rational(BigRational::new(BigInt::from(1), BigInt::from(10).pow(m)))
        }
    };
    let spec = [
        ((1, 1, 1), (1, -2)),
        ((1, -1, -1), (-1, 1)),
        ((-1, 1, -1), (2, 1)),
    ];
    let contacts = spec
        .iter()
        .map(|&((x, y, z), (s, t))| {
            let p = [int(x), ratio(y, 2), ratio(z, 2)];
            let n = [int(-x), delta.clone() * int(s), delta.clone() * int(t)];
            contact(p, n, false)
        })
        .collect();
    let w = [
        ratio(1, 3),
        ratio(-1, 2),
        ratio(1, 5),
        ratio(1, 7),
        ratio(-1, 3),
        ratio(1, 4),
    ];
    let label = delta_exp.map_or("0".to_string(), |m| format!("1e-{m}"));
    Case3 {
        id: format!("near-parallel delta={label}"),
        family: Family3::NearParallel,
        param_exp: delta_exp,
        grasp: grasp("near-parallel", contacts, w, ratio(1, 2)),
        compare_topes: true,
    }
}

/// This repository's `fixtures3d/` (compile-time path).
pub fn default_fixtures3d_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures3d")
}

/// The 3-D fixture files under `dir` (recursively, sorted), read by `parse_grasp3`. Files
/// the parser refuses are errors (a fixture must read).
pub fn fixtures3(dir: &Path) -> Result<Vec<Case3>, String> {
    let mut out = Vec::new();
    for (name, grasp) in read_fixtures(dir, parse_grasp3)? {
        out.push(Case3 {
            compare_topes: !name.starts_with("signoff"),
            id: format!("fixture3d {name}"),
            family: Family3::Fixture,
            param_exp: None,
            grasp,
        });
    }
    Ok(out)
}

/// A generated file of the benchmarks' 3-D families (`sphere-int`, `sphere-cad`) with k
/// contacts, read exactly as the CLI reads it (`parse_grasp3`).
pub fn sphere(family: Family3, k: usize) -> Case3 {
    let name = family.name();
    let file = crate::families::family(name, k, 0)
        .filter(|_| name.starts_with("sphere-"))
        .unwrap_or_else(|| panic!("{name} is not a 3-D generated family"));
    let grasp = parse_grasp3(&file.to_string()).unwrap_or_else(|e| panic!("{name} k = {k}: {e}"));
    Case3 {
        id: format!("{name} k={k}"),
        family,
        param_exp: None,
        grasp,
        compare_topes: true,
    }
}

/// The generated 3-D cases of a sweep: reduced (CI) k ≤ 5, full k ≤ 6 with more seeds.
pub fn generated3(full: bool) -> Vec<Case3> {
    let mut out = vec![tripod()];
    // The exact topes cost ~1 s at k = 3 and ~10 s at k = 4 (test profile): the reduced
    // sweep runs k = 3 fully and one k = 4 case per family.
    let (ks, seeds): (&[usize], u64) = if full { (&[3, 4, 5], 4) } else { (&[3, 4], 3) };
    for &k in ks {
        let seeds = if !full && k == 4 { 1 } else { seeds };
        for s in 0..seeds {
            out.push(generic3(k, seed_of("generic3", k as u64, s), false));
        }
        out.push(generic3(k, seed_of("frictionless3", k as u64, 0) | 1, true));
        for i in 0..if full {
            3
        } else if k == 3 {
            2
        } else {
            0
        } {
            out.push(grid3(k, i));
        }
    }
    out.push(near_parallel3(None));
    let exps: Vec<u32> = if full {
        (1..=16).collect()
    } else {
        vec![2, 3, 6]
    };
    for m in exps {
        out.push(near_parallel3(Some(m)));
    }
    // The data a designer has (the benchmarks' spheres).
    let sphere_ks: &[usize] = if full { &[4, 5, 6] } else { &[4] };
    for family in [Family3::SphereInt, Family3::SphereCad] {
        out.extend(sphere_ks.iter().map(|&k| sphere(family, k)));
    }
    out
}

/// Fixtures (when `dir` is given) and the generated cases.
pub fn sweep_cases3(full: bool, dir: Option<&Path>) -> Result<Vec<Case3>, String> {
    let mut out = match dir {
        Some(d) => fixtures3(d)?,
        None => Vec::new(),
    };
    out.extend(generated3(full));
    Ok(out)
}
