//! `polybound bound`: the polyhedral bound P̄ for one wrench, as the SPEC report.

use crate::{floats, grasp_matrix, CoreError, Engine};
use polybound_exact::{approx_decimal, OrderedField, Quadratic, Rational};
use polybound_geometry::{bound, Algorithm, Bound};
use polybound_model::report::{BoundReport, PieceReport};
use polybound_model::{coordinate_labels, Grasp, Wrench, WrenchSet};

#[derive(Clone, Debug, Default)]
pub struct BoundOptions {
    pub engine: Engine,
    pub algorithm: Algorithm,
    /// 1-based vertex of a wrench set to compute P̄ for.
    pub wrench_vertex: Option<usize>,
}

/// An exact report and decimal renderings of its vertices (for people).
#[derive(Clone, Debug)]
pub struct ExactBound {
    pub report: BoundReport<String>,
    pub vertex_decimals: Vec<Vec<String>>,
    pub wrench: [String; 3],
}

#[derive(Clone, Debug)]
pub enum BoundOutput {
    Exact(ExactBound),
    Float(BoundReport<f64>),
}

/// The wrench `bound` computes for: the file's single wrench or the chosen vertex of its set.
pub fn chosen_wrench(
    g: &Grasp<Quadratic>,
    vertex: Option<usize>,
) -> Result<Wrench<Quadratic>, CoreError> {
    let vs = g.wrench.vertices();
    match (&g.wrench, vertex) {
        (WrenchSet::Single(w), None | Some(1)) => Ok(w.clone()),
        (_, Some(i)) if i >= 1 && i <= vs.len() => Ok(vs[i - 1].clone()),
        (_, Some(i)) => Err(CoreError::at("wrench", format!("--wrench-vertex {i} is out of range: the wrench set has {} vertices", vs.len()))),
        (_, None) if vs.len() == 1 => Ok(vs[0].clone()),
        (_, None) => Err(CoreError::at(
            "wrench",
            format!(
                "the file gives a wrench set with {} vertices; `bound` computes P for one wrench: pass --wrench-vertex I (1..{}), or run `check` for the whole set",
                vs.len(),
                vs.len()
            ),
        )),
    }
}

pub fn bound_report(g: &Grasp<Quadratic>, opts: &BoundOptions) -> Result<BoundOutput, CoreError> {
    let w = chosen_wrench(g, opts.wrench_vertex)?;
    match opts.engine {
        Engine::Exact => match g.radicand {
            None => exact_in::<Rational>(g, &w, opts.algorithm),
            Some(_) => exact_in::<Quadratic>(g, &w, opts.algorithm),
        }
        .map(BoundOutput::Exact),
        Engine::Float => float_report(g, &w).map(BoundOutput::Float),
    }
}

fn exact_in<F: OrderedField>(
    g: &Grasp<Quadratic>,
    w: &Wrench<Quadratic>,
    algorithm: Algorithm,
) -> Result<ExactBound, CoreError> {
    let gf: Grasp<F> = g
        .convert()
        .ok_or_else(|| CoreError::at("", "internal: value outside the file's field"))?;
    let wf: [F; 3] = std::array::from_fn(|i| F::from_quadratic(&w[i]).expect("same field"));
    let b = bound(&grasp_matrix(&gf), &wf, algorithm)
        .map_err(|e| CoreError::at("wrench", e.to_string()))?;
    let vertex_decimals = b
        .vertices
        .iter()
        .map(|v| v.iter().map(|x| approx_decimal(x, 6)).collect())
        .collect();
    Ok(ExactBound {
        report: exact_report(&b, gf.contacts.len(), &g.field_name()),
        vertex_decimals,
        wrench: std::array::from_fn(|i| w[i].to_string()),
    })
}

/// The SPEC report of an exact bound.
pub fn exact_report<F: OrderedField>(b: &Bound<F>, k: usize, field: &str) -> BoundReport<String> {
    let labels = coordinate_labels(k);
    let s = |v: &Vec<F>| v.iter().map(|x| x.exact_string()).collect::<Vec<String>>();
    BoundReport {
        contacts: k,
        field: field.to_string(),
        coordinates: labels.clone(),
        kernel_dimension: b.kernel_dimension,
        topes: b.topes.len(),
        interior_quadrants: b.interior_quadrants,
        pieces: b
            .pieces
            .iter()
            .map(|p| PieceReport {
                signs: p.signs.to_string(),
                dimension: p.dimension,
                facets: p.facets.iter().map(|&j| labels[j].clone()).collect(),
                vertices: p.vertices.iter().map(s).collect(),
            })
            .collect(),
        vertices: b.vertices.iter().map(s).collect(),
        engine: "exact".into(),
        rank: b.rank,
        min_norm_solution: s(&b.min_norm_solution),
    }
}

fn float_report(
    g: &Grasp<Quadratic>,
    w: &Wrench<Quadratic>,
) -> Result<BoundReport<f64>, CoreError> {
    use polybound_float as pf;
    let fg = pf::FloatGrasp {
        positions: g
            .contacts
            .iter()
            .map(|c| floats::vec_f64(&c.position))
            .collect(),
        normals: g
            .contacts
            .iter()
            .map(|c| floats::vec_f64(&c.normal))
            .collect(),
    };
    let wf = floats::vec_f64(w);
    let tol = pf::Tolerances::default();
    let b = pf::bound(&fg, wf, &tol).map_err(|e| CoreError::at("wrench", e.to_string()))?;
    let mns = pf::min_norm_solution(&fg, wf).map_err(|e| CoreError::at("wrench", e.to_string()))?;
    let labels = coordinate_labels(b.contacts);
    Ok(BoundReport {
        contacts: b.contacts,
        field: "f64".into(),
        coordinates: labels.clone(),
        kernel_dimension: b.kernel_dimension,
        topes: b.topes.len(),
        interior_quadrants: b.interior_quadrants,
        pieces: b
            .pieces
            .iter()
            .map(|p| PieceReport {
                signs: p.signs.clone(),
                dimension: p.dimension,
                facets: p.facets.iter().map(|&j| labels[j].clone()).collect(),
                vertices: p.vertices.clone(),
            })
            .collect(),
        vertices: b.vertices.clone(),
        engine: "float".into(),
        rank: b.rank,
        min_norm_solution: mns,
    })
}
