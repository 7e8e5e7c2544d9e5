//! `polybound bound`: the polyhedral bound P̄ for one wrench, as the report of docs/format.md
//! ("bound report").

use crate::{grasp_matrix, CoreError, Engine};
use polybound_exact::{approx_decimal, OrderedField, Quadratic, Rational};
use polybound_geometry::{bound, bound_over_set, Algorithm, Bound};
use polybound_model::report::{BoundReport, PieceReport};
use polybound_model::{coordinate_labels, Grasp, Wrench, WrenchSet};

#[derive(Clone, Debug, Default)]
pub struct BoundOptions {
    pub engine: Engine,
    pub algorithm: Algorithm,
    /// 1-based vertex of a wrench set to compute P̄ for.
    pub wrench_vertex: Option<usize>,
    /// For a wrench set: P̄(W) over the whole set instead of the nominal wrench.
    pub whole_set: bool,
}

/// An exact report and decimal renderings of its vertices (for people).
#[derive(Clone, Debug)]
pub struct ExactBound {
    pub report: BoundReport<String>,
    pub vertex_decimals: Vec<Vec<String>>,
    /// The wrench or wrench set, for people.
    pub wrench: String,
}

#[derive(Clone, Debug)]
pub enum BoundOutput {
    Exact(ExactBound),
    Float(BoundReport<f64>),
}

/// The wrenches `bound` computes for, and how they were chosen: the file's single wrench;
/// the chosen vertex of its set; every vertex (`whole_set`: P̄(W) over the set, whose
/// pieces may have dimension up to m + dim W); or, for a set with no choice made, the set's
/// nominal wrench (a box's centre, the centroid of a hull's vertices), so that the report
/// is the single-wrench bound of docs/format.md ("bound report").
pub fn chosen_wrenches(
    g: &Grasp<Quadratic>,
    vertex: Option<usize>,
    whole_set: bool,
) -> Result<(Vec<Wrench<Quadratic>>, String), CoreError> {
    let vs = g.wrench.vertices();
    if whole_set && vertex.is_some() {
        return Err(CoreError::at(
            "wrench",
            "--whole-set and --wrench-vertex exclude each other",
        ));
    }
    match (vertex, &g.wrench) {
        (Some(i), _) if i >= 1 && i <= vs.len() => {
            Ok((vec![vs[i - 1].clone()], format!("vertex {i} of {} of the wrench set", vs.len())))
        }
        (Some(i), _) => Err(CoreError::at(
            "wrench",
            format!("--wrench-vertex {i} is out of range: the wrench set has {} vertices", vs.len()),
        )),
        (None, WrenchSet::Single(w)) => Ok((vec![w.clone()], "the file's wrench".into())),
        (None, _) if whole_set => Ok((vs, "the whole wrench set: P̄(W), the union over W (Prop. 3.2)".into())),
        (None, WrenchSet::Box { center, .. }) => Ok((
            vec![center.clone()],
            "the centre of the wrench box (pass --whole-set for P̄ over the box, or --wrench-vertex I)".into(),
        )),
        (None, WrenchSet::Hull(_)) => {
            let n = Quadratic::from_i64(vs.len() as i64);
            let c: Wrench<Quadratic> = std::array::from_fn(|a| {
                vs.iter().fold(Quadratic::zero(), |s, w| s + w[a].clone()) / &n
            });
            Ok((
                vec![c],
                format!(
                    "the centroid of the wrench set's {} vertices (pass --whole-set for P̄ over the set, or --wrench-vertex I)",
                    vs.len()
                ),
            ))
        }
    }
}

pub fn bound_report(g: &Grasp<Quadratic>, opts: &BoundOptions) -> Result<BoundOutput, CoreError> {
    let (ws, choice) = chosen_wrenches(g, opts.wrench_vertex, opts.whole_set)?;
    if opts.engine == Engine::Float {
        crate::stiffness::refuse_float(g, "bound")?;
    }
    match opts.engine {
        Engine::Exact => match g.radicand {
            None => exact_in::<Rational>(g, &ws, &choice, opts.algorithm),
            Some(_) => exact_in::<Quadratic>(g, &ws, &choice, opts.algorithm),
        }
        .map(BoundOutput::Exact),
        Engine::Float => match ws.as_slice() {
            [w] => float_report(g, w, &choice).map(BoundOutput::Float),
            _ => Err(CoreError::at(
                "wrench",
                format!(
                    "the float engine computes P for one wrench; this set has {} vertices: pass --wrench-vertex I, or use --engine exact for the whole set",
                    ws.len()
                ),
            )),
        },
    }
}

fn exact_in<F: OrderedField>(
    g: &Grasp<Quadratic>,
    ws: &[Wrench<Quadratic>],
    choice: &str,
    algorithm: Algorithm,
) -> Result<ExactBound, CoreError> {
    let gf: Grasp<F> = g
        .convert()
        .ok_or_else(|| CoreError::at("", "internal: value outside the file's field"))?;
    let wf: Vec<[F; 3]> = ws
        .iter()
        .map(|w| std::array::from_fn(|i| F::from_quadratic(&w[i]).expect("same field")))
        .collect();
    let gm = grasp_matrix(&gf);
    let b = match (crate::stiffness::intervals(&gf), wf.as_slice()) {
        (None, [w]) => bound(&gm, w, algorithm),
        // P̄(W) over the set (Prop. 3.2); its pieces come from one route only.
        (None, _) => bound_over_set(&gm, &wf),
        // The sharpened bound (Corollary 3.2, docs/math.md fact 6): one route (vertices of the
        // projections of the lifted pieces), whatever `algorithm` asks for.
        (Some(iv), [w]) => {
            return sharpened(g, &gm, w, &iv).map(|b| finish(g, &gf, ws, choice, b));
        }
        (Some(_), _) => {
            return Err(CoreError::at(
                if g.stiffness_ratio.is_some() { "stiffness_ratio" } else { "stiffness" },
                "the pieces of the sharpened bound over a whole wrench set are not available: drop --whole-set (bound for one wrench: --wrench-vertex I or the nominal wrench), or use `check`, which honours the stiffness over the whole set",
            ))
        }
    }
    .map_err(|e| CoreError::at("wrench", e.to_string()))?;
    Ok(finish(g, &gf, ws, choice, b))
}

/// P̄_S for one wrench, as a [`Bound`].
fn sharpened<F: OrderedField>(
    g: &Grasp<Quadratic>,
    gm: &polybound_geometry::GraspMatrix<F>,
    w: &[F; 3],
    iv: &polybound_geometry::stiffness::Intervals<F>,
) -> Result<Bound<F>, CoreError> {
    polybound_geometry::stiffness::sharpened_bound(gm, w, iv)
        .map(|s| s.bound)
        .map_err(|e| crate::stiffness::error(g, &e))
}

fn finish<F: OrderedField>(
    g: &Grasp<Quadratic>,
    gf: &Grasp<F>,
    ws: &[Wrench<Quadratic>],
    choice: &str,
    b: Bound<F>,
) -> ExactBound {
    ExactBound {
        report: BoundReport {
            wrenches: ws.iter().map(|w| crate::strings(w)).collect(),
            wrench_choice: choice.to_string(),
            ..exact_report(&b, gf.contacts.len(), &g.field_name())
        },
        vertex_decimals: vertex_decimals(&b.vertices),
        wrench: wrench_for_people(ws),
    }
}

/// Each vertex to six decimals, for people.
pub(crate) fn vertex_decimals<F: OrderedField>(vertices: &[Vec<F>]) -> Vec<Vec<String>> {
    vertices
        .iter()
        .map(|v| v.iter().map(|x| approx_decimal(x, 6)).collect())
        .collect()
}

/// `wrench (a, b, c)`, or `wrench set conv{(…), …}` for several.
pub(crate) fn wrench_for_people(ws: &[Wrench<Quadratic>]) -> String {
    let show = |w: &Wrench<Quadratic>| {
        format!(
            "({})",
            w.iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        )
    };
    match ws {
        [w] => format!("wrench {}", show(w)),
        _ => format!(
            "wrench set conv{{{}}}",
            ws.iter().map(show).collect::<Vec<_>>().join(", ")
        ),
    }
}

/// The pieces of an exact bound as the report lists them (facets by coordinate label,
/// vertices as exact strings), planar and 3-D alike.
pub(crate) fn piece_reports<F: OrderedField>(
    b: &Bound<F>,
    labels: &[String],
) -> Vec<PieceReport<String>> {
    let s = |v: &Vec<F>| crate::strings(v);
    b.pieces
        .iter()
        .map(|p| PieceReport {
            signs: p.signs.to_string(),
            dimension: p.dimension,
            facets: p.facets.iter().map(|&j| labels[j].clone()).collect(),
            vertices: p.vertices.iter().map(s).collect(),
        })
        .collect()
}

/// The report of an exact bound (docs/format.md, "bound report").
pub fn exact_report<F: OrderedField>(b: &Bound<F>, k: usize, field: &str) -> BoundReport<String> {
    let labels = coordinate_labels(k);
    let s = |v: &Vec<F>| crate::strings(v);
    BoundReport {
        contacts: k,
        field: field.to_string(),
        coordinates: labels.clone(),
        kernel_dimension: b.kernel_dimension,
        topes: b.topes.len(),
        interior_quadrants: b.interior_quadrants,
        pieces: piece_reports(b, &labels),
        vertices: b.vertices.iter().map(s).collect(),
        engine: "exact".into(),
        rank: b.rank,
        min_norm_solution: s(&b.min_norm_solution),
        wrenches: Vec::new(),
        wrench_choice: String::new(),
    }
}

fn float_report(
    g: &Grasp<Quadratic>,
    w: &Wrench<Quadratic>,
    choice: &str,
) -> Result<BoundReport<f64>, CoreError> {
    let (b, mns, wf) = float_lean(g, w)?;
    let mut report = float_skeleton(&b, mns, wf, choice);
    report.pieces = b
        .pieces
        .iter()
        .map(|p| PieceReport {
            signs: p.signs.clone(),
            dimension: p.dimension,
            facets: p
                .facets
                .iter()
                .map(|&j| report.coordinates[j].clone())
                .collect(),
            vertices: b.piece_vertices(p).cloned().collect(),
        })
        .collect();
    report.vertices = b.vertices;
    Ok(report)
}

/// The float engine's P̄ for `w` (pieces by vertex index), −Ḡ†w, and `w` in f64. Values
/// beyond f64 are refused naming their field (as `check --engine float` does), rather than
/// reaching the float engine as infinities.
pub(crate) fn float_lean(
    g: &Grasp<Quadratic>,
    w: &Wrench<Quadratic>,
) -> Result<(polybound_float::FloatLeanBound, Vec<f64>, [f64; 3]), CoreError> {
    use crate::float_signoff::{convert, convert2, wrench_field};
    use polybound_float as pf;
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    for (i, c) in g.contacts.iter().enumerate() {
        positions.push(convert2(&c.position, || format!("contacts[{i}].position"))?);
        normals.push(convert2(&c.normal, || format!("contacts[{i}].normal"))?);
    }
    let fg = pf::FloatGrasp { positions, normals };
    let field = || wrench_field(g, 0, w);
    let wf = [
        convert(&w[0], field)?,
        convert(&w[1], field)?,
        convert(&w[2], field)?,
    ];
    let tol = pf::Tolerances::default();
    let b = pf::lean_bound(&fg, wf, &tol).map_err(|e| CoreError::at("wrench", e.to_string()))?;
    let mns = pf::min_norm_solution(&fg, wf).map_err(|e| CoreError::at("wrench", e.to_string()))?;
    Ok((b, mns, wf))
}

/// The float report of `b` with its pieces and vertices left empty: the skeleton a streamed
/// report is written around, and which the in-memory report fills.
pub(crate) fn float_skeleton(
    b: &polybound_float::FloatLeanBound,
    min_norm_solution: Vec<f64>,
    wf: [f64; 3],
    choice: &str,
) -> BoundReport<f64> {
    BoundReport {
        contacts: b.contacts,
        field: "f64".into(),
        coordinates: coordinate_labels(b.contacts),
        kernel_dimension: b.kernel_dimension,
        topes: b.topes.len(),
        interior_quadrants: b.interior_quadrants,
        pieces: Vec::new(),
        vertices: Vec::new(),
        engine: "float".into(),
        rank: b.rank,
        min_norm_solution,
        wrenches: vec![wf.to_vec()],
        wrench_choice: choice.to_string(),
    }
}
