//! The three-dimensional cross-check: the exact 3-D engine (`polybound-geometry`
//! topes and basic solutions, the exact circular-cone verdict of
//! `polybound_signoff::spatial`) against the f64 mirror (`polybound_float::spatial`, reached
//! through `polybound_core::spatial_float` exactly as `--engine float` reaches it), on the
//! 3-D fixtures and on seeded generated grasps.
//!
//! Per case: same rank, the same tope set (hence count), at the first wrench vertex the same
//! interior-quadrant count and maximal pieces (signs, dimension, facets, vertex count), per
//! wrench vertex the same vertex
//! set (one-to-one bottleneck [`crate::matching`], worst relative error ≤ the vertex
//! tolerance), and, when every frictional contact has μ, the same verdict — except where the
//! exact *margin* (the least cone slack over vertices and contacts, relative to the force
//! scale: α_n|n|/F and (μ²α_n²|n|² − |f_t|²)/F², computed exactly and rounded) is within
//! [`NEAR_BOUNDARY`] of 0: such cases are reported as **near-boundary**, not as failures.
//! Per contact the least normal change and the largest squared tangential change are
//! compared too, and the float least preload scale λ is checked *exactly*: λ(1 + 10⁻⁶) must
//! pass every vertex, λ(1 − 10⁻⁶) must fail one (when λ > 10⁻⁶).
//!
//! A case is *expected to agree* unless it belongs to the near-parallel family below
//! δ = 10⁻² (measured: at δ = 10⁻⁶ the exact vertices reach ~10¹⁶ ≈ δ^−2.7 while the float
//! engine's bases of volume ~δ³ < ε are rejected, so float misses topes and vertices); an
//! expected case that disagrees is a bug in one engine. Files with `friction_pyramid` have
//! their bound compared but not their sign-off (the float mirror has circular cones only).
//!
//! Cost: the exact topes dominate (incremental, one exact LP per new cell: O(n · T_n) LPs,
//! T_n ≤ 2 Σ_{i<6} C(n − 1, i) for n = 3k hyperplanes), so the reduced sweep keeps k ≤ 5.
//!
//! Why one file: not yet split; candidates: the seams of the planar cross-check's modules —
//! the cases (`Family3` … `sweep_cases3`; cf. `cases`), the comparison (`ExactView3` …
//! `run_all3`; cf. `compare`) and the report (`unexpected_disagreements`, `markdown3`; cf.
//! `report`).

use crate::matching::match_vertices;
use crate::rng::{seed_of, SplitMix64};
use crate::Verdict;
use num_bigint::BigInt;
use num_rational::BigRational;
use polybound_core::floats::to_f64;
use polybound_core::spatial_common::grasp_matrix3;
use polybound_core::spatial_float::{float_bound3, float_check3};
use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_geometry::basic::distinct_points;
use polybound_geometry::basic_solutions;
use polybound_geometry::topes::topes;
use polybound_model::spatial::{default_tangents, parse_grasp3, Contact3, Grasp3, WrenchSet6};
use polybound_signoff::spatial::{set_vertices, Cone, Frame, Prepared};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Exact margins within this of 0 make a verdict difference "near-boundary": the float
/// slack tolerances are 2ε(1 + μ)²F² ≈ 10⁻⁸ F² at ε = 10⁻⁹, μ ≤ 1, and vertices carry their
/// own relative errors (up to the vertex tolerance 10⁻⁶).
pub const NEAR_BOUNDARY: f64 = 1e-6;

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
    /// Expected to agree (module doc).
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

/// Random integer data (module doc, [`Family3::Generic`]); `frictionless`: the last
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
    let mut files = Vec::new();
    collect_json(dir, &mut files)?;
    files.sort();
    let mut out = Vec::new();
    for file in files {
        let text =
            std::fs::read_to_string(&file).map_err(|e| format!("{}: {e}", file.display()))?;
        let grasp = parse_grasp3(&text).map_err(|e| format!("{}: {e}", file.display()))?;
        let name = file
            .strip_prefix(dir)
            .unwrap_or(&file)
            .with_extension("")
            .display()
            .to_string();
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

fn collect_json(dir: &Path, out: &mut Vec<PathBuf>) -> Result<(), String> {
    let entries = std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for entry in entries {
        let path = entry.map_err(|e| format!("{}: {e}", dir.display()))?.path();
        if path.is_dir() {
            collect_json(&path, out)?;
        } else if path.extension().is_some_and(|x| x == "json") {
            out.push(path);
        }
    }
    Ok(())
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

/// A piece as compared: signs, dimension, facets, vertex count.
type PieceKey = (String, usize, Vec<usize>, usize);

/// The exact answers reduced to what is compared (values rounded to f64).
#[derive(Clone, Debug)]
struct ExactView3 {
    rank: usize,
    topes: Vec<String>,
    /// At the first wrench vertex (when topes are compared and it is balanced): interior
    /// quadrants and the pieces as (signs, dimension, facets, vertex count), sorted.
    pieces: Option<(usize, Vec<PieceKey>)>,
    /// Per wrench vertex: the distinct vertices, or the refusal.
    vertices: Vec<Result<Vec<Vec<f64>>, String>>,
    bases: Vec<usize>,
    check: Option<ExactCheck3>,
}

/// The exact sign-off, rounded.
#[derive(Clone, Debug)]
struct ExactCheck3 {
    pass: bool,
    margin: f64,
    min_normal: Vec<f64>,
    /// (α_u²|u|² + α_v²|v|²)/|n|² maxima (the exact engine's units).
    max_tangential_sq_over_n2: Vec<f64>,
}

fn f64_of<F: OrderedField>(x: &F) -> f64 {
    to_f64(&x.to_quadratic())
}

fn cone_of<F: OrderedField>(g: &Grasp3<F>, i: usize) -> Option<Cone<F>> {
    let c = &g.contacts[i];
    if c.frictionless {
        Some(Cone::Frictionless)
    } else {
        Some(Cone::Circular {
            mu: g.mu(i)?.clone(),
        })
    }
}

/// Every force f0 + y passes at λ (f0 scaled by λ), exactly.
fn passes_at<F: OrderedField>(g: &Grasp3<F>, ys: &[Vec<F>], lambda: &F) -> Option<bool> {
    let f0 = g.preload.as_ref()?;
    let prepared: Vec<Prepared<F>> = (0..g.contacts.len())
        .map(|i| {
            let c = &g.contacts[i];
            let frame = Frame {
                u: c.tangents[0].clone(),
                v: c.tangents[1].clone(),
                n: c.normal.clone(),
            };
            Some(Prepared::new(&cone_of(g, i)?, &frame))
        })
        .collect::<Option<_>>()?;
    Some(ys.iter().all(|y| {
        prepared.iter().enumerate().all(|(i, p)| {
            let a: [F; 3] = std::array::from_fn(|c| lambda.clone() * &f0[i][c] + &y[3 * i + c]);
            p.violation(&a).is_none()
        })
    }))
}

fn exact_side<F: OrderedField>(g: &Grasp3<F>, with_topes: bool) -> ExactView3 {
    let gm = grasp_matrix3(g);
    let rank = gm.rank();
    let ws = g.wrench.vertices();
    // The exact bound at the first wrench vertex computes the topes once for both.
    let bound = (with_topes && gm.balances(&ws[0]))
        .then(|| polybound_geometry::bound(&gm, &ws[0], polybound_geometry::Algorithm::Basis).ok())
        .flatten();
    let topes: Vec<String> = match (&bound, with_topes) {
        (Some(b), _) => b.topes.iter().map(|t| t.to_string()).collect(),
        (None, true) => topes(&gm).iter().map(|t| t.to_string()).collect(),
        (None, false) => Vec::new(),
    };
    let pieces = bound.map(|b| {
        let mut ps: Vec<PieceKey> = b
            .pieces
            .iter()
            .map(|p| {
                (
                    p.signs.to_string(),
                    p.dimension,
                    p.facets.clone(),
                    p.vertices.len(),
                )
            })
            .collect();
        ps.sort();
        (b.interior_quadrants, ps)
    });
    let mut bases = Vec::new();
    let vertices = ws
        .iter()
        .map(|w| {
            if !gm.balances(w) {
                return Err(format!("unbalanced (rank {rank})"));
            }
            let sols = basic_solutions(&gm, w);
            bases.push(sols.len());
            Ok(distinct_points(&sols)
                .iter()
                .map(|v| v.iter().map(f64_of).collect())
                .collect())
        })
        .collect();
    let check = if g.friction_pyramid.is_none() {
        exact_check(g, &gm, &ws)
    } else {
        None
    };
    ExactView3 {
        rank,
        topes,
        pieces,
        vertices,
        bases,
        check,
    }
}

fn exact_check<F: OrderedField>(
    g: &Grasp3<F>,
    gm: &polybound_geometry::GraspMatrix<F, 6>,
    ws: &[[F; 6]],
) -> Option<ExactCheck3> {
    let k = g.contacts.len();
    let cones: Vec<Cone<F>> = (0..k).map(|i| cone_of(g, i)).collect::<Option<_>>()?;
    let vs = set_vertices(gm, ws).ok()?;
    let zero = || [F::zero(), F::zero(), F::zero()];
    let f0 = g.preload.clone().unwrap_or_else(|| vec![zero(); k]);
    let norms: Vec<[f64; 3]> = g
        .contacts
        .iter()
        .map(|c| {
            let n2 = |a: &[F; 3]| f64_of(&polybound_model::spatial::dot(a, a)).sqrt();
            [n2(&c.tangents[0]), n2(&c.tangents[1]), n2(&c.normal)]
        })
        .collect();
    // The physical force scale F, as the float engine defines it (module doc there).
    let physical = |i: usize, a: &[F]| -> f64 {
        (0..3)
            .map(|c| f64_of(&a[c]).abs() * norms[i][c])
            .fold(0.0, f64::max)
    };
    let mut force = 0.0_f64;
    for v in &vs {
        for i in 0..k {
            force = force.max(physical(i, &v.y[3 * i..3 * i + 3]));
        }
    }
    for (i, a) in f0.iter().enumerate() {
        force = force.max(physical(i, a));
    }
    let force = force.max(f64::MIN_POSITIVE);
    let mut pass = true;
    let mut margin = f64::INFINITY;
    let mut min_normal = vec![f64::INFINITY; k];
    let mut max_t = vec![0.0_f64; k];
    for v in &vs {
        for i in 0..k {
            let c = &g.contacts[i];
            let frame = Frame {
                u: c.tangents[0].clone(),
                v: c.tangents[1].clone(),
                n: c.normal.clone(),
            };
            let p = Prepared::new(&cones[i], &frame);
            let y: [F; 3] = std::array::from_fn(|a| v.y[3 * i + a].clone());
            min_normal[i] = min_normal[i].min(f64_of(&y[2]));
            max_t[i] = max_t[i].max(f64_of(&p.tangential_squared(&y)));
            let a: [F; 3] = std::array::from_fn(|c| f0[i][c].clone() + &y[c]);
            if p.violation(&a).is_some() {
                pass = false;
            }
            let nn = norms[i][2];
            margin = margin.min(f64_of(&a[2]) * nn / force);
            if let Cone::Circular { mu } = &cones[i] {
                margin = margin.min(f64_of(&p.circular_slack(mu, &a)) * nn * nn / force / force);
            }
        }
    }
    Some(ExactCheck3 {
        pass,
        margin,
        min_normal,
        max_tangential_sq_over_n2: max_t,
    })
}

/// Everything the harness says about one 3-D case.
#[derive(Clone, Debug, Serialize)]
pub struct CaseReport3 {
    pub id: String,
    pub family: &'static str,
    pub contacts: usize,
    pub field: String,
    pub expected_to_agree: bool,
    pub verdict: Verdict,
    /// The sign-off verdicts differ (or could) but the exact margin is within
    /// [`NEAR_BOUNDARY`] of 0.
    pub near_boundary: bool,
    pub differences: Vec<String>,
    pub rank: Option<(usize, usize)>,
    /// (exact, float) tope counts.
    pub topes: Option<(usize, usize)>,
    /// (exact, float) maximal piece counts at the first wrench vertex.
    pub pieces: Option<(usize, usize)>,
    /// (exact, float) vertex counts, summed over the wrench vertices.
    pub vertices: Option<(usize, usize)>,
    /// (exact, float) basic-solution counts (informative: float rejects ill-conditioned
    /// bases the exact engine keeps).
    pub bases: Option<(usize, usize)>,
    /// (exact, float) verdicts, `true` = pass.
    pub check: Option<(bool, bool)>,
    pub exact_margin: Option<f64>,
    pub worst_error: Option<f64>,
    pub exact_seconds: f64,
    pub float_seconds: f64,
}

/// Options of the 3-D comparison.
#[derive(Clone, Copy, Debug)]
pub struct Options3 {
    /// Largest accepted relative vertex (and extreme) error.
    pub vertex_tolerance: f64,
}

impl Default for Options3 {
    fn default() -> Self {
        Options3 {
            vertex_tolerance: 1e-6,
        }
    }
}

fn rel_close(a: f64, b: f64, scale: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(scale).max(f64::MIN_POSITIVE)
}

/// Runs both engines on one case and compares (module doc).
pub fn run_case3(case: &Case3, opts: &Options3) -> CaseReport3 {
    let g = &case.grasp;
    let t = Instant::now();
    let exact = match g.radicand {
        None => g
            .convert::<Rational>()
            .map(|r| exact_side(&r, case.compare_topes)),
        Some(_) => Some(exact_side(g, case.compare_topes)),
    };
    let exact_seconds = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let fb = float_bound3(g);
    let has_mu = g.friction.is_some()
        || g.contacts
            .iter()
            .all(|c| c.frictionless || c.friction.is_some());
    let fc = if has_mu && g.friction_pyramid.is_none() {
        Some(float_check3(g))
    } else {
        None
    };
    let float_seconds = t.elapsed().as_secs_f64();
    let mut differences = Vec::new();
    let mut report = CaseReport3 {
        id: case.id.clone(),
        family: case.family.name(),
        contacts: g.contacts.len(),
        field: g.field_name(),
        expected_to_agree: case.expected_to_agree(),
        verdict: Verdict::Agree,
        near_boundary: false,
        differences: Vec::new(),
        rank: None,
        topes: None,
        pieces: None,
        vertices: None,
        bases: None,
        check: None,
        exact_margin: None,
        worst_error: None,
        exact_seconds,
        float_seconds,
    };
    let Some(e) = exact else {
        report
            .differences
            .push("the data are not in the file's field".into());
        report.verdict = Verdict::Disagree;
        return report;
    };
    let all_balanced = e.vertices.iter().all(|v| v.is_ok());
    match &fb {
        Err(err) => {
            if all_balanced {
                differences.push(format!("float refuses, exact computes: {err}"));
            }
        }
        Ok(f) => {
            if !all_balanced {
                differences.push("exact refuses (unbalanced), float computes a bound".into());
            }
            let frank = f.bounds.first().map_or(0, |b| b.rank);
            report.rank = Some((e.rank, frank));
            if e.rank != frank {
                differences.push(format!("rank: exact {}, float {frank}", e.rank));
            }
            let ft = f
                .bounds
                .first()
                .map(|b| b.topes.clone())
                .unwrap_or_default();
            let mut et = e.topes.clone();
            et.sort();
            if case.compare_topes {
                report.topes = Some((e.topes.len(), ft.len()));
            }
            if case.compare_topes && et != ft {
                let missing = et.iter().filter(|s| ft.binary_search(s).is_err()).count();
                let extra = ft.iter().filter(|s| et.binary_search(s).is_err()).count();
                differences.push(format!(
                    "topes: exact {}, float {} (float misses {missing}, adds {extra})",
                    et.len(),
                    ft.len()
                ));
            }
            if let (Some((eq, ep)), Some(b)) = (&e.pieces, f.bounds.first()) {
                let mut fp: Vec<PieceKey> = b
                    .pieces
                    .iter()
                    .map(|p| {
                        (
                            p.signs.clone(),
                            p.dimension,
                            p.facets.clone(),
                            p.vertices.len(),
                        )
                    })
                    .collect();
                fp.sort();
                report.pieces = Some((ep.len(), fp.len()));
                if *eq != b.interior_quadrants {
                    differences.push(format!(
                        "interior quadrants: exact {eq}, float {}",
                        b.interior_quadrants
                    ));
                }
                if *ep != fp {
                    let first = ep
                        .iter()
                        .zip(&fp)
                        .find(|(a, b)| a != b)
                        .map_or(String::new(), |(a, b)| {
                            format!(": first exact {a:?}, float {b:?}")
                        });
                    differences.push(format!(
                        "pieces: exact {}, float {}{first}",
                        ep.len(),
                        fp.len()
                    ));
                }
            }
            let (mut ne, mut nf, mut worst) = (0, 0, 0.0_f64);
            for (r, (ev, fbr)) in e.vertices.iter().zip(&f.bounds).enumerate() {
                let Ok(ev) = ev else { continue };
                ne += ev.len();
                nf += fbr.vertices.len();
                match match_vertices(ev, &fbr.vertices) {
                    Some(m) => {
                        worst = worst.max(m.worst);
                        if m.worst > opts.vertex_tolerance {
                            differences.push(format!(
                                "wrench vertex {}: worst relative vertex error {:.1e}",
                                r + 1,
                                m.worst
                            ));
                        }
                    }
                    None => differences.push(format!(
                        "wrench vertex {}: exact {} vertices, float {}",
                        r + 1,
                        ev.len(),
                        fbr.vertices.len()
                    )),
                }
            }
            report.vertices = Some((ne, nf));
            report.worst_error = Some(worst);
            report.bases = Some((
                e.bases.iter().sum(),
                f.bounds.iter().map(|b| b.basic_solutions.len()).sum(),
            ));
        }
    }
    if let (Some(ec), Some(Ok(fc))) = (&e.check, &fc) {
        let fpass = fc.signoff.pass;
        report.check = Some((ec.pass, fpass));
        report.exact_margin = Some(ec.margin);
        let near = ec.margin.abs() <= NEAR_BOUNDARY;
        report.near_boundary = near;
        if ec.pass != fpass && !near {
            differences.push(format!(
                "verdict: exact {}, float {} (exact margin {:.1e})",
                if ec.pass { "pass" } else { "fail" },
                if fpass { "pass" } else { "fail" },
                ec.margin
            ));
        }
        let scale_n = ec.min_normal.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        for (i, x) in fc.signoff.extremes.iter().enumerate() {
            if !rel_close(
                ec.min_normal[i],
                x.min_normal,
                scale_n,
                opts.vertex_tolerance,
            ) {
                differences.push(format!(
                    "contact {}: least normal change exact {:e}, float {:e}",
                    i + 1,
                    ec.min_normal[i],
                    x.min_normal
                ));
            }
            let c = &fc.setup.grasp.contacts[i];
            let nn: f64 = c.normal.iter().map(|v| v * v).sum();
            let ft = x.max_tangential_sq / nn;
            let scale_t = ec
                .max_tangential_sq_over_n2
                .iter()
                .fold(0.0_f64, |m, x| m.max(*x));
            if !rel_close(
                ec.max_tangential_sq_over_n2[i],
                ft,
                scale_t,
                2.0 * opts.vertex_tolerance,
            ) {
                differences.push(format!(
                    "contact {}: largest squared tangential change exact {:e}, float {:e}",
                    i + 1,
                    ec.max_tangential_sq_over_n2[i],
                    ft
                ));
            }
        }
        if let Some(s) = &fc.signoff.preload_scale {
            if let Some(d) = check_scale(g, s.least) {
                differences.push(d);
            }
        }
    } else if let (Some(_), Some(Err(err))) = (&e.check, &fc) {
        if all_balanced {
            differences.push(format!("float refuses the sign-off: {err}"));
        }
    }
    report.verdict = if differences.is_empty() {
        Verdict::Agree
    } else {
        Verdict::Disagree
    };
    report.differences = differences;
    report
}

/// The exact test of a float least preload scale λ: λ(1 + 10⁻⁶) + 10⁻⁹ passes every
/// vertex; λ(1 − 10⁻⁶) fails one when λ > 10⁻⁶. `Some(difference)` when not.
fn check_scale(g: &Grasp3<Quadratic>, least: f64) -> Option<String> {
    fn run<F: OrderedField>(g: &Grasp3<F>, least: f64) -> Option<String> {
        let gm = grasp_matrix3(g);
        let ws = g.wrench.vertices();
        let vs = set_vertices(&gm, &ws).ok()?;
        let ys: Vec<Vec<F>> = vs.into_iter().map(|v| v.y).collect();
        let exact = |x: f64| -> Option<F> {
            let r = BigRational::from_float(x)?;
            F::from_quadratic(&Quadratic::from_rational(r))
        };
        let above = exact(least * (1.0 + 1e-6) + 1e-9)?;
        if passes_at(g, &ys, &above) == Some(false) {
            return Some(format!(
                "least preload scale: float {least:e}, but the exact sign-off fails just above it"
            ));
        }
        if least > 1e-6 {
            let below = exact(least * (1.0 - 1e-6))?;
            if passes_at(g, &ys, &below) == Some(true) {
                return Some(format!(
                    "least preload scale: float {least:e}, but the exact sign-off passes just below it"
                ));
            }
        }
        None
    }
    match g.radicand {
        None => run(&g.convert::<Rational>()?, least),
        Some(_) => run(g, least),
    }
}

/// Runs every case.
pub fn run_all3(cases: &[Case3], opts: &Options3) -> Vec<CaseReport3> {
    cases.iter().map(|c| run_case3(c, opts)).collect()
}

/// Expected-to-agree cases that disagree: each is a bug in one engine.
pub fn unexpected_disagreements(reports: &[CaseReport3]) -> Vec<String> {
    reports
        .iter()
        .filter(|r| r.expected_to_agree && r.verdict == Verdict::Disagree)
        .map(|r| format!("{}: {}", r.id, r.differences.join("; ")))
        .collect()
}

fn pair(p: Option<(usize, usize)>) -> String {
    p.map_or("—".into(), |(a, b)| {
        if a == b {
            a.to_string()
        } else {
            format!("{a} vs {b}")
        }
    })
}

/// The markdown report of a 3-D sweep.
pub fn markdown3(reports: &[CaseReport3]) -> String {
    let agree = reports
        .iter()
        .filter(|r| r.verdict == Verdict::Agree)
        .count();
    let near = reports.iter().filter(|r| r.near_boundary).count();
    let bad = unexpected_disagreements(reports);
    let mut out = format!(
        "# Cross-check 3-D: exact vs float\n\n{} cases: {} agree, {} disagree; {} near-boundary \
         sign-offs (exact margin within {:.0e}); unexpected disagreements: {}.\n\n",
        reports.len(),
        agree,
        reports.len() - agree,
        near,
        NEAR_BOUNDARY,
        if bad.is_empty() {
            "none".into()
        } else {
            bad.len().to_string()
        }
    );
    out += "Counts exact vs float (one number when equal). Check: exact/float verdict.\n\n";
    out += "| case | k | field | rank | topes | pieces | vertices | bases | check | margin | verdict | worst error | exact s | float s | what differs |\n";
    out += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for r in reports {
        let check = r.check.map_or("—".into(), |(a, b)| {
            let v = |p: bool| if p { "pass" } else { "fail" };
            format!("{}/{}", v(a), v(b))
        });
        let verdict = match (r.verdict, r.expected_to_agree, r.near_boundary) {
            (Verdict::Agree, _, true) => "agree (near-boundary)",
            (Verdict::Agree, _, false) => "agree",
            (Verdict::Disagree, true, _) => "**DISAGREE (expected to agree: bug)**",
            (Verdict::Disagree, false, _) => "**DISAGREE**",
        };
        out += &format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.3} | {:.3} | {} |\n",
            r.id,
            r.contacts,
            r.field,
            pair(r.rank),
            pair(r.topes),
            pair(r.pieces),
            pair(r.vertices),
            pair(r.bases),
            check,
            r.exact_margin.map_or("—".into(), |m| format!("{m:.1e}")),
            verdict,
            r.worst_error.map_or("—".into(), |e| format!("{e:.1e}")),
            r.exact_seconds,
            r.float_seconds,
            r.differences.join("; ").replace('|', "\\|"),
        );
    }
    out
}
