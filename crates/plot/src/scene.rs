//! The exact edge of the pictures: everything is computed in the file's field (Q or Q(√d))
//! — the bound for each wrench vertex, the ν coordinates of its vertices, and which forces
//! leave their cones — and only then turned into `f64` for drawing.

use crate::basis::{self, nu_of};
use crate::{pretty, BasisReport, PlotError, PlotOptions, WitnessReport};
use polybound_exact::{approx_decimal, OrderedField, Quadratic};
use polybound_geometry::{bound, Algorithm, Bound};
use polybound_model::{Grasp, WrenchSet};
use std::collections::BTreeMap;

/// The nearest double, for drawing only.
pub fn to_f64<F: OrderedField>(v: &F) -> f64 {
    approx_decimal(v, 17).parse().unwrap_or(0.0)
}

pub struct Scene {
    pub title: String,
    pub source: String,
    pub field: String,
    pub k: usize,
    pub m: usize,
    /// Every normal has length 1, so α components are Newtons.
    pub unit_normals: bool,
    pub contacts: Vec<ContactS>,
    pub wrenches: Vec<WrenchS>,
    pub wrench_is_set: bool,
    pub application: Option<[f64; 2]>,
    pub preload_given: bool,
    pub envelopes: Vec<EnvelopeS>,
    pub witness: Option<WitnessS>,
    pub basis: BasisReport,
    /// The columns of E, pretty.
    pub basis_labels: Vec<String>,
    /// 0-based wrench vertex the ν view draws.
    pub nu_vertex: usize,
    pub nu: Option<NuS>,
    /// Candidate sites not in the grasp (layout design).
    pub ghosts: Vec<crate::Ghost<2>>,
}

pub struct ContactS {
    pub p: [f64; 2],
    pub n_hat: [f64; 2],
    pub t_hat: [f64; 2],
    pub mu: Option<f64>,
    pub mu_label: Option<String>,
    /// Preload force in the object frame.
    pub preload_world: Option<[f64; 2]>,
}

pub struct WrenchS {
    pub force: [f64; 2],
    pub torque: f64,
    pub label: String,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Violation {
    /// f_n < 0: the contact separates.
    Separates,
    /// |f_t| > μ f_n: the contact slips.
    Slips,
}

impl Violation {
    pub fn inequality(self) -> &'static str {
        match self {
            Violation::Separates => "f_n >= 0",
            Violation::Slips => "|f_t| <= mu f_n",
        }
    }
}

pub struct EnvPoint {
    /// f₀ + Δf in (t̂, n̂) components, Newtons.
    pub at: [f64; 2],
    pub violation: Option<Violation>,
}

pub struct EnvelopeS {
    pub f0: [f64; 2],
    /// One set of points per (wrench vertex, piece of P̄): the piece's vertices as forces
    /// f₀ + Δf; the piece's projection is their convex hull.
    pub shapes: Vec<Vec<[f64; 2]>>,
    /// The distinct vertices f₀ + Δf over all pieces and wrench vertices.
    pub points: Vec<EnvPoint>,
    /// The worst violation at this contact, if any.
    pub worst: Option<Violation>,
}

pub struct WitnessS {
    pub report: WitnessReport,
    /// Where it is drawn in its contact's envelope panel.
    pub at: [f64; 2],
}

pub struct NuS {
    pub wrench_label: String,
    pub y0_label: String,
    pub pieces: Vec<NuPiece>,
}

pub struct NuPiece {
    pub signs: String,
    pub dimension: usize,
    pub vertices: Vec<Vec<f64>>,
    /// Exact ν of each vertex, pretty.
    pub labels: Vec<Vec<String>>,
    /// For m = 3: the vertex indices on each facet (unordered).
    pub faces: Vec<Vec<usize>>,
}

fn wrench_field<F>(w: &WrenchSet<F>, idx: usize) -> String {
    match w {
        WrenchSet::Single(_) => "wrench".into(),
        WrenchSet::Hull(_) => format!("wrenches[{idx}]"),
        WrenchSet::Box { .. } => "wrench_box".into(),
    }
}

fn tuple_label<F: OrderedField>(v: &[F]) -> String {
    basis::column_label(v)
}

pub fn build<F: OrderedField>(
    gq: &Grasp<Quadratic>,
    opts: &PlotOptions,
) -> Result<Scene, PlotError> {
    let g: Grasp<F> = gq
        .convert()
        .ok_or_else(|| PlotError::at("", "internal: value outside the file's field"))?;
    let gm = polybound_core::grasp_matrix(&g);
    let k = g.contacts.len();
    let kb = basis::choose(&g, &gm, opts.basis)?;
    let m = kb.columns.len();
    let wverts = g.wrench.vertices();
    let nu_vertex = match opts.wrench_vertex {
        None => 0,
        Some(i) if i >= 1 && i <= wverts.len() => i - 1,
        Some(i) => {
            return Err(PlotError::at(
                "wrench",
                format!(
                    "--wrench-vertex {i} is out of range: the wrench set has {} vertices",
                    wverts.len()
                ),
            ))
        }
    };
    let mut bounds: Vec<Bound<F>> = Vec::with_capacity(wverts.len());
    for (idx, w) in wverts.iter().enumerate() {
        let b = bound(&gm, w, Algorithm::Basis)
            .map_err(|e| PlotError::at(wrench_field(&g.wrench, idx), e.to_string()))?;
        bounds.push(b);
    }

    let norms: Vec<f64> = g
        .contacts
        .iter()
        .map(|c| to_f64(&c.normal_norm2()).sqrt())
        .collect();
    let unit_normals = g.contacts.iter().all(|c| c.normal_norm2() == F::one());
    let zero_preload = || vec![[F::zero(), F::zero()]; k];
    let preload: Vec<[F; 2]> = g.preload.clone().unwrap_or_else(zero_preload);
    let physical =
        |i: usize, a: &[F; 2]| -> [f64; 2] { [to_f64(&a[0]) * norms[i], to_f64(&a[1]) * norms[i]] };

    let contacts: Vec<ContactS> = g
        .contacts
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let n = [to_f64(&c.normal[0]), to_f64(&c.normal[1])];
            let n_hat = [n[0] / norms[i], n[1] / norms[i]];
            let t_hat = [n_hat[1], -n_hat[0]];
            let world = g.preload.as_ref().map(|p| {
                let t = c.tangent();
                let fx = p[i][0].clone() * &t[0] + p[i][1].clone() * &c.normal[0];
                let fy = p[i][0].clone() * &t[1] + p[i][1].clone() * &c.normal[1];
                [to_f64(&fx), to_f64(&fy)]
            });
            ContactS {
                p: [to_f64(&c.position[0]), to_f64(&c.position[1])],
                n_hat,
                t_hat,
                mu: c.friction.as_ref().map(to_f64),
                mu_label: c.friction.as_ref().map(pretty::label),
                preload_world: world,
            }
        })
        .collect();

    let wrenches: Vec<WrenchS> = wverts
        .iter()
        .map(|w| WrenchS {
            force: [to_f64(&w[0]), to_f64(&w[1])],
            torque: to_f64(&w[2]),
            label: tuple_label(w),
        })
        .collect();

    // Envelopes and the witness, decided exactly.
    let violation = |i: usize, f: &[F; 2]| -> Option<Violation> {
        if f[1].is_negative() {
            return Some(Violation::Separates);
        }
        let mu = g.contacts[i].friction.as_ref()?;
        (f[0].abs() > mu.clone() * &f[1]).then_some(Violation::Slips)
    };
    let force_at = |i: usize, y: &[F]| -> [F; 2] {
        [
            preload[i][0].clone() + &y[2 * i],
            preload[i][1].clone() + &y[2 * i + 1],
        ]
    };
    let mut witness: Option<WitnessS> = None;
    for (wi, b) in bounds.iter().enumerate() {
        for i in 0..k {
            for y in &b.vertices {
                let f = force_at(i, y);
                if let (None, Some(v)) = (&witness, violation(i, &f)) {
                    witness = Some(WitnessS {
                        report: WitnessReport {
                            contact: i + 1,
                            wrench_vertex: wi + 1,
                            force_change: y.iter().map(|x| x.exact_string()).collect(),
                            force: [f[0].exact_string(), f[1].exact_string()],
                            violated: v.inequality().to_string(),
                        },
                        at: physical(i, &f),
                    });
                }
            }
        }
    }
    let envelopes: Vec<EnvelopeS> = (0..k)
        .map(|i| {
            let mut shapes: Vec<Vec<[f64; 2]>> = Vec::new();
            for b in &bounds {
                for p in &b.pieces {
                    let mut pts: Vec<[F; 2]> = p.vertices.iter().map(|y| force_at(i, y)).collect();
                    pts.sort();
                    pts.dedup();
                    let shape: Vec<[f64; 2]> = pts.iter().map(|f| physical(i, f)).collect();
                    if !shapes.contains(&shape) {
                        shapes.push(shape);
                    }
                }
            }
            let mut distinct: BTreeMap<[F; 2], Option<Violation>> = BTreeMap::new();
            for b in &bounds {
                for y in &b.vertices {
                    let f = force_at(i, y);
                    let v = violation(i, &f);
                    distinct.insert(f, v);
                }
            }
            let worst = distinct.values().flatten().min().copied();
            EnvelopeS {
                f0: physical(i, &preload[i]),
                shapes,
                points: distinct
                    .iter()
                    .map(|(f, v)| EnvPoint {
                        at: physical(i, f),
                        violation: *v,
                    })
                    .collect(),
                worst,
            }
        })
        .collect();

    // P̄ in ν for the chosen wrench vertex.
    let nu = if (1..=3).contains(&m) {
        let b = &bounds[nu_vertex];
        let y0 = &b.min_norm_solution;
        let mut pieces = Vec::new();
        for p in &b.pieces {
            let mut exact_nu = Vec::new();
            for y in &p.vertices {
                let nu = nu_of(&kb.columns, y, y0).ok_or_else(|| {
                    PlotError::at("", "internal: a vertex of P̄ is not on U = y₀ + ker Ḡ")
                })?;
                exact_nu.push(nu);
            }
            let faces = if m == 3 && p.dimension == 3 {
                p.facets
                    .iter()
                    .map(|&j| {
                        (0..p.vertices.len())
                            .filter(|&v| p.vertices[v][j].is_zero())
                            .collect::<Vec<usize>>()
                    })
                    .filter(|f| f.len() >= 3)
                    .collect()
            } else if m == 3 && p.dimension == 2 {
                vec![(0..p.vertices.len()).collect()]
            } else {
                Vec::new()
            };
            pieces.push(NuPiece {
                signs: p.signs.to_string(),
                dimension: p.dimension,
                vertices: exact_nu
                    .iter()
                    .map(|v| v.iter().map(to_f64).collect())
                    .collect(),
                labels: exact_nu
                    .iter()
                    .map(|v| v.iter().map(pretty::label).collect())
                    .collect(),
                faces,
            });
        }
        Some(NuS {
            wrench_label: tuple_label(&wverts[nu_vertex]),
            y0_label: tuple_label(y0),
            pieces,
        })
    } else {
        None
    };

    let application = match (&g.wrench, &opts.application_point) {
        (WrenchSet::Single(_), Some(p)) => Some([to_f64(&p[0]), to_f64(&p[1])]),
        _ => None,
    };
    Ok(Scene {
        title: g.name.clone().unwrap_or_else(|| opts.source.clone()),
        source: opts.source.clone(),
        field: g.field_name(),
        k,
        m,
        unit_normals,
        contacts,
        wrenches,
        wrench_is_set: !matches!(g.wrench, WrenchSet::Single(_)),
        application,
        preload_given: g.preload.is_some(),
        envelopes,
        witness,
        basis_labels: kb.columns.iter().map(|c| basis::column_label(c)).collect(),
        basis: kb.report,
        nu_vertex,
        nu,
        ghosts: crate::ghosts(&opts.candidates),
    })
}
