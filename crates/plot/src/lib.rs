//! Pictures for polybound: the grasp, the per-contact force envelopes, and the polyhedral
//! bound P̄ in the kernel coordinates ν of the paper (Rimon, Burdick & Omata 2005, §IV).
//!
//! Everything that decides something is exact: the bound, its pieces and vertices, the
//! kernel basis and the ν coordinates of the vertices, and which forces f₀ + Δf leave
//! their friction cones (the *witness*). Values are converted to `f64` only to be drawn
//! ([`scene`] is that edge). Drawing ([`draw`]) writes SVG with the `svg` crate; numbers in
//! the SVG are rounded to 2 decimals, elements come in a fixed order and attributes are
//! sorted, so the same input gives byte-identical output. [`svg_to_png`] renders with
//! resvg, using a DejaVu Sans embedded in the binary (the `dejavu` crate), never the
//! system's fonts, so PNGs are the same on every machine.

mod basis;
mod draw;
mod png;
mod pretty;
mod scene;
pub mod spatial;

pub use png::{decode_png, svg_to_png, DecodedPng, DEFAULT_DPI};

use polybound_exact::{Quadratic, Rational};
use polybound_model::Grasp;
use std::fmt;

/// One picture of the sheet.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum View {
    /// The contacts, normals, tangents, friction cones, preload and external wrench.
    Grasp,
    /// Per contact, in its (t, n) plane: cone, preload, and f₀ + Δf over P̄.
    Envelopes,
    /// P̄ in kernel coordinates ν (m = 1, 2 or 3).
    Nu,
    /// Three-dimensional files only: the grasp in three orthographic projections, seen along
    /// −z (the x-y plane), −y (x-z) and −x (y-z), side by side at one scale.
    Axes,
}

impl View {
    /// The views of a planar file, in sheet order (its default sheet tries each).
    pub const ALL: [View; 3] = [View::Grasp, View::Envelopes, View::Nu];
    /// The views of a 3-D file, in sheet order (its default sheet).
    pub const SPATIAL: [View; 3] = [View::Grasp, View::Axes, View::Envelopes];

    pub fn name(self) -> &'static str {
        match self {
            View::Grasp => "grasp",
            View::Envelopes => "envelopes",
            View::Nu => "nu",
            View::Axes => "axes",
        }
    }
}

/// Which basis E of ker Ḡ gives the ν coordinates (y = E ν − Ḡ†w).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum BasisChoice {
    /// The engine's basis: reduced row echelon form of Ḡ, one column per free coordinate
    /// (that coordinate 1, the other free coordinates 0).
    #[default]
    Kernel,
    /// Pairwise squeeze forces (the paper's basis in Examples 1, 3 and 4): for a contact
    /// pair (i, j), f_i along p_j − p_i and f_j = −f_i, scaled so that the first nonzero
    /// component is ±1. For k = 3 the pairs are (2,3), (3,1), (1,2), the columns of the
    /// paper's eq. (15); otherwise pairs are taken in lexicographic order, skipping
    /// dependent ones.
    Squeeze,
}

impl BasisChoice {
    pub fn name(self) -> &'static str {
        match self {
            BasisChoice::Kernel => "kernel",
            BasisChoice::Squeeze => "squeeze",
        }
    }
}

/// A candidate contact site that is not in the grasp (layout design): drawn in the grasp
/// views as a grey ring with a short normal and its label. Position and normal have 2
/// entries (planar) or 3 (spatial).
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    pub position: Vec<Quadratic>,
    pub normal: Vec<Quadratic>,
    pub label: String,
}

/// A candidate as drawn: position, unit normal, label.
#[derive(Clone, Debug)]
pub(crate) struct Ghost<const D: usize> {
    pub p: [f64; D],
    pub n_hat: [f64; D],
    pub label: String,
}

pub(crate) fn ghosts<const D: usize>(cs: &[Candidate]) -> Vec<Ghost<D>> {
    cs.iter()
        .filter(|c| c.position.len() == D && c.normal.len() == D)
        .map(|c| {
            let p: [f64; D] = std::array::from_fn(|a| scene::to_f64(&c.position[a]));
            let n: [f64; D] = std::array::from_fn(|a| scene::to_f64(&c.normal[a]));
            let len = n.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-300);
            Ghost {
                p,
                n_hat: n.map(|x| x / len),
                label: c.label.clone(),
            }
        })
        .collect()
}

/// What to draw.
#[derive(Clone, Debug, Default)]
pub struct PlotOptions {
    /// Views to draw, in sheet order. Empty: every view that applies (the ν view applies
    /// when 1 ≤ m ≤ 3).
    pub views: Vec<View>,
    pub basis: BasisChoice,
    /// 1-based vertex of the wrench set whose P̄ the ν view draws (default 1).
    pub wrench_vertex: Option<usize>,
    /// Shown in the title: usually the file name.
    pub source: String,
    /// The file's `"at"` point, when the wrench was given as `"force"` + `"at"`: the force
    /// arrow is drawn there (otherwise on its line of action, nearest the contacts).
    pub application_point: Option<[Quadratic; 2]>,
    /// Candidate sites not in the grasp, drawn in the grasp view (layout design).
    pub candidates: Vec<Candidate>,
}

/// The basis used for ν, as reported.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BasisReport {
    /// `kernel` or `squeeze`.
    pub name: String,
    /// One line for people.
    pub description: String,
    /// The columns of E, exact, in coordinate order t1 n1 t2 n2 …
    pub columns: Vec<Vec<String>>,
}

/// A force f₀ + Δf of the bound that leaves its cone.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WitnessReport {
    /// 1-based.
    pub contact: usize,
    /// 1-based vertex of the wrench set.
    pub wrench_vertex: usize,
    /// The force change y ∈ P̄ (a vertex), exact, all 2k coordinates.
    pub force_change: Vec<String>,
    /// (α_t, α_n) of f₀ + Δf at the contact, exact.
    pub force: [String; 2],
    /// The inequality that fails: `f_n >= 0` or `|f_t| <= mu f_n`.
    pub violated: String,
}

/// A drawn figure and what it shows.
#[derive(Clone, Debug)]
pub struct Figure {
    pub svg: String,
    /// Views drawn, in sheet order.
    pub views: Vec<View>,
    /// Views that were not drawn by default, and why.
    pub skipped: Vec<(View, String)>,
    pub basis: BasisReport,
    pub kernel_dimension: usize,
    /// 1-based wrench vertex of the ν view, and the number of vertices of the wrench set.
    pub wrench_vertex: usize,
    pub wrench_vertices: usize,
    /// Does every force f₀ + Δf, over P̄ and the whole wrench set, stay in its closed cone
    /// (|f_t| ≤ μ f_n where μ is given, and f_n ≥ 0)? Decided exactly.
    pub stays_in_cones: bool,
    pub witness: Option<WitnessReport>,
}

/// A plotting error naming the field it is about (empty for the whole file).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PlotError {
    pub field: String,
    pub message: String,
}

impl PlotError {
    pub fn at(field: impl Into<String>, message: impl Into<String>) -> Self {
        PlotError {
            field: field.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.field.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "{}: {}", self.field, self.message)
        }
    }
}
impl std::error::Error for PlotError {}

/// Computes (exactly) and draws the requested views of a grasp.
pub fn figure(g: &Grasp<Quadratic>, opts: &PlotOptions) -> Result<Figure, PlotError> {
    let scene = match g.radicand {
        None => scene::build::<Rational>(g, opts)?,
        Some(_) => scene::build::<Quadratic>(g, opts)?,
    };
    let m = scene.m;
    let mut views = Vec::new();
    let mut skipped = Vec::new();
    if opts.views.is_empty() {
        for v in View::ALL {
            match applies(&scene, v) {
                Ok(()) => views.push(v),
                Err(why) => skipped.push((v, why)),
            }
        }
    } else {
        for &v in &opts.views {
            if views.contains(&v) {
                continue;
            }
            applies(&scene, v).map_err(|why| PlotError::at("view", why))?;
            views.push(v);
        }
    }
    let svg = draw::sheet(&scene, &views, &skipped);
    Ok(Figure {
        svg,
        views,
        skipped,
        basis: scene.basis.clone(),
        kernel_dimension: m,
        wrench_vertex: scene.nu_vertex + 1,
        wrench_vertices: scene.wrenches.len(),
        stays_in_cones: scene.witness.is_none(),
        witness: scene.witness.as_ref().map(|w| w.report.clone()),
    })
}

fn applies(scene: &scene::Scene, v: View) -> Result<(), String> {
    match v {
        View::Grasp | View::Envelopes => Ok(()),
        View::Axes => Err(
            "the axes view (three orthographic projections) is drawn for 3-D grasps only; a planar file has views grasp, envelopes and nu".to_string(),
        ),
        View::Nu => {
            if scene.nu.is_some() {
                Ok(())
            } else {
                Err(format!(
                    "the kernel of the grasp matrix has dimension m = {}; the ν view draws P̄ for m = 1, 2 or 3 only (views grasp and envelopes draw any grasp)",
                    scene.m
                ))
            }
        }
    }
}
