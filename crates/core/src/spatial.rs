//! `polybound bound` for three-dimensional files: the exact bound P̄ of a
//! [`Grasp3`] as the report of docs/spatial.md "bound" — the planar bound report with
//! labels u/v/n, `"dimension": 3` and the tangent frame of every contact.
//!
//! The field is chosen as for planar files (Q without a square root, else Q(√d)) and the
//! engine `polybound_geometry::bound` runs generic over it. Cost: the engine's (topes,
//! C(n, r) basic solutions); the report adds O(V·k) strings.

use crate::bound::piece_reports;
use crate::spatial_common::{balanced_in, labels3};
use crate::CoreError;
use polybound_exact::{approx_decimal, OrderedField, Quadratic, Rational};
use polybound_geometry::{bound, Algorithm, Bound};
use polybound_model::report::PieceReport;
use polybound_model::spatial::{Grasp3, Wrench6, WrenchSet6};
use serde::Serialize;

/// `polybound bound --json` for a 3-D file. Keys: `dimension` (3), then the planar
/// bound report in its order (coordinates `u1 v1 n1 …`), then `tangent_frames`.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct BoundReport3<V = String> {
    pub dimension: usize,
    pub contacts: usize,
    pub field: String,
    pub coordinates: Vec<String>,
    /// Active coordinates − rank (a frictionless contact has one active coordinate).
    pub kernel_dimension: usize,
    pub topes: usize,
    pub interior_quadrants: usize,
    pub pieces: Vec<PieceReport<V>>,
    pub vertices: Vec<Vec<V>>,
    pub engine: String,
    pub rank: usize,
    pub min_norm_solution: Vec<V>,
    pub wrenches: Vec<Vec<V>>,
    pub wrench_choice: String,
    /// Per contact [u, v], the frame the coordinates u_i, v_i are measured in.
    pub tangent_frames: Vec<[[V; 3]; 2]>,
    /// For people (text report): decimal renderings of `vertices`.
    #[serde(skip)]
    pub vertex_decimals: Vec<Vec<String>>,
    /// For people: whether each contact's frame was given in the file (else the default).
    #[serde(skip)]
    pub tangents_given: Vec<bool>,
    /// For people: each contact's normal, exact strings.
    #[serde(skip)]
    pub normals: Vec<[String; 3]>,
}

/// Choices of `bound` for a 3-D file.
#[derive(Clone, Debug, Default)]
pub struct BoundOptions3 {
    pub algorithm: Algorithm,
    /// 1-based vertex of a wrench set to compute P̄ for (default: the set's nominal wrench).
    pub wrench_vertex: Option<usize>,
}

/// The exact bound report of a 3-D file for its wrench (a set's nominal wrench), by the
/// basis route.
pub fn bound_report3(g: &Grasp3<Quadratic>) -> Result<BoundReport3, CoreError> {
    bound_report3_with(g, &BoundOptions3::default())
}

/// [`bound_report3`] with options.
pub fn bound_report3_with(
    g: &Grasp3<Quadratic>,
    opts: &BoundOptions3,
) -> Result<BoundReport3, CoreError> {
    let (w, field, choice) = chosen_wrench3(g, opts.wrench_vertex)?;
    match g.radicand {
        None => exact_in::<Rational>(g, &w, &field, &choice, opts.algorithm),
        Some(_) => exact_in::<Quadratic>(g, &w, &field, &choice, opts.algorithm),
    }
}

/// The one wrench `bound` computes for, the file field it comes from, and how it was
/// chosen: the file's wrench; a chosen vertex of its set; else the set's nominal wrench (a
/// box's centre, the centroid of a hull's vertices), as the planar `bound` does.
pub fn chosen_wrench3(
    g: &Grasp3<Quadratic>,
    vertex: Option<usize>,
) -> Result<(Wrench6<Quadratic>, String, String), CoreError> {
    let vs = g.wrench.vertices();
    match (vertex, &g.wrench) {
        (Some(i), w) if i >= 1 && i <= vs.len() => {
            let field = match w {
                WrenchSet6::Single(_) => "wrench".to_string(),
                WrenchSet6::Hull(list) => format!(
                    "wrenches[{}]",
                    list.iter().position(|x| *x == vs[i - 1]).unwrap_or(i - 1)
                ),
                WrenchSet6::Box { .. } => "wrench_box".to_string(),
            };
            Ok((
                vs[i - 1].clone(),
                field,
                format!("vertex {i} of {} of the wrench set", vs.len()),
            ))
        }
        (Some(i), _) => Err(CoreError::at(
            "wrench",
            format!(
                "--wrench-vertex {i} is out of range: the wrench set has {} vertices",
                vs.len()
            ),
        )),
        (None, WrenchSet6::Single(w)) => {
            Ok((w.clone(), "wrench".into(), "the file's wrench".into()))
        }
        (None, WrenchSet6::Box { center, .. }) => Ok((
            center.clone(),
            "wrench_box".into(),
            "the centre of the wrench box (pass --wrench-vertex I for a vertex)".into(),
        )),
        (None, WrenchSet6::Hull(_)) => {
            let n = Quadratic::from_i64(vs.len() as i64);
            let c: Wrench6<Quadratic> = std::array::from_fn(|a| {
                vs.iter().fold(Quadratic::zero(), |s, w| s + w[a].clone()) / &n
            });
            Ok((
                c,
                "wrenches".into(),
                format!(
                    "the centroid of the wrench set's {} vertices (pass --wrench-vertex I for a vertex)",
                    vs.len()
                ),
            ))
        }
    }
}

fn exact_in<F: OrderedField>(
    g: &Grasp3<Quadratic>,
    w: &Wrench6<Quadratic>,
    field: &str,
    choice: &str,
    algorithm: Algorithm,
) -> Result<BoundReport3, CoreError> {
    let (gm, wf) = balanced_in::<F>(g, w, field)?;
    let b = bound(&gm, &wf, algorithm).map_err(|e| CoreError::at(field, e.to_string()))?;
    Ok(exact_report3(&b, g, w, choice))
}

/// The report of an exact bound (values printed as the planar exact report prints them:
/// `exact_string`, vertices and pieces in the engine's sorted order).
pub fn exact_report3<F: OrderedField>(
    b: &Bound<F>,
    g: &Grasp3<Quadratic>,
    w: &Wrench6<Quadratic>,
    choice: &str,
) -> BoundReport3 {
    let k = g.contacts.len();
    let labels = labels3(k);
    let s = |v: &Vec<F>| v.iter().map(|x| x.exact_string()).collect::<Vec<String>>();
    let s3 = |v: &[Quadratic; 3]| -> [String; 3] { std::array::from_fn(|i| v[i].exact_string()) };
    BoundReport3 {
        dimension: 3,
        contacts: k,
        field: g.field_name(),
        coordinates: labels.clone(),
        kernel_dimension: b.kernel_dimension,
        topes: b.topes.len(),
        interior_quadrants: b.interior_quadrants,
        pieces: piece_reports(b, &labels),
        vertices: b.vertices.iter().map(s).collect(),
        engine: "exact".into(),
        rank: b.rank,
        min_norm_solution: s(&b.min_norm_solution),
        wrenches: vec![crate::strings(w)],
        wrench_choice: choice.to_string(),
        tangent_frames: g
            .contacts
            .iter()
            .map(|c| [s3(&c.tangents[0]), s3(&c.tangents[1])])
            .collect(),
        vertex_decimals: b
            .vertices
            .iter()
            .map(|v| v.iter().map(|x| approx_decimal(x, 6)).collect())
            .collect(),
        tangents_given: g.contacts.iter().map(|c| c.tangents_given).collect(),
        normals: g.contacts.iter().map(|c| s3(&c.normal)).collect(),
    }
}

/// `bound --summary` of a 3-D file: counts only (no pieces, no vertex list).
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct BoundSummary3 {
    pub summary: bool,
    pub dimension: usize,
    pub contacts: usize,
    pub field: String,
    pub coordinates: Vec<String>,
    pub kernel_dimension: usize,
    pub topes: usize,
    pub vertex_count: usize,
    pub engine: String,
    pub rank: usize,
    pub wrenches: Vec<Vec<String>>,
    pub wrench_choice: String,
}

/// Counts of P̄ for a 3-D file: topes (counted, not listed) and distinct basic solutions
/// (streamed); pieces are not built.
pub fn bound_summary3(
    g: &Grasp3<Quadratic>,
    wrench_vertex: Option<usize>,
) -> Result<BoundSummary3, CoreError> {
    let (w, field, choice) = chosen_wrench3(g, wrench_vertex)?;
    fn counts<F: OrderedField>(
        g: &Grasp3<Quadratic>,
        w: &Wrench6<Quadratic>,
        field: &str,
    ) -> Result<(usize, usize, usize, usize), CoreError> {
        let (gm, wf) = balanced_in::<F>(g, w, field)?;
        let rank = gm.rank();
        // Topes counted as NBC sets (docs/kernel.md, "Counting topes without listing
        // them"), vertices by the stream: nothing is listed.
        let topes = match polybound_kernel::Prepared::<6>::new(&gm.columns, &gm.active, &[]) {
            Ok(p) => polybound_kernel::Stream::new(p).tope_count() as usize,
            Err(_) => 1,
        };
        let vertices = match polybound_signoff::stream::summary(&gm.columns, &gm.active, &wf) {
            Ok(s) => s.vertex_count,
            Err(_) => polybound_geometry::basic::distinct_points(
                &polybound_geometry::basic_solutions(&gm, &wf),
            )
            .len(),
        };
        Ok((rank, gm.active_dim() - rank, topes, vertices))
    }
    let (rank, kernel_dimension, topes, vertex_count) = match g.radicand {
        None => counts::<Rational>(g, &w, &field)?,
        Some(_) => counts::<Quadratic>(g, &w, &field)?,
    };
    Ok(BoundSummary3 {
        summary: true,
        dimension: 3,
        contacts: g.contacts.len(),
        field: g.field_name(),
        coordinates: labels3(g.contacts.len()),
        kernel_dimension,
        topes,
        vertex_count,
        engine: "exact".into(),
        rank,
        wrenches: vec![crate::strings(&w)],
        wrench_choice: choice,
    })
}

/// The paper's diagonal-Σ conjecture in 3-D and what the tangent frame changes (the text
/// report's closing paragraph; docs/spatial.md says the same).
pub const CONJECTURE: &str = "\
The diagonal-Sigma conjecture (Rimon, Burdick & Omata 2005, Sec. VI): in three dimensions
the paper assumes that the contact stiffness Sigma is diagonal and nonnegative; then
P = U ∩ V is again a bounded polyhedral set, and this report is its closure. Diagonal is a
statement about a frame: Sigma is taken diagonal in the tangent frames (u_i, v_i, n_i)
listed above, i.e. each contact's force along u_i, v_i or n_i responds only to the
displacement along that same direction. A stiffness diagonal in another tangent frame is
not diagonal in this one, and the bound in a different tangent frame is in general a
different set of contact forces, not this one in other coordinates: give \"tangents\" per
contact in the frame where the stiffness is believed diagonal.";
