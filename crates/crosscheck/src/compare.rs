//! Runs both engines on one case and compares what they say.
//!
//! Compared, in this order: the outcome (a bound, or the same refusal), rank and kernel
//! dimension, the tope sets, the number of interior quadrants, the pieces (matched by
//! sign vector: dimension, facets, vertex count), and the vertex sets (counts, then a
//! one-to-one bottleneck matching and its worst relative error, see [`crate::matching`]).
//! The verdict is *agree* iff nothing differs and the worst error is at most
//! [`Options::vertex_tolerance`].

use crate::cases::Case;
use crate::conditioning::{conditioning, label, Conditioning};
use crate::matching::match_vertices;
use polybound_core::floats::to_f64;
use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_float::{FloatBound, FloatError, Tolerances};
use polybound_geometry::{bound, Algorithm, Bound, BoundError};
use serde::Serialize;
use std::collections::{BTreeMap, BTreeSet};
use std::time::Instant;

/// What the harness runs and what it accepts.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// The float engine's tolerances (default: its own default, ε = 10⁻⁹).
    pub tolerances: Tolerances,
    /// The exact engine's route.
    pub algorithm: Algorithm,
    /// Largest accepted relative vertex error (default 10⁻⁶).
    pub vertex_tolerance: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            tolerances: Tolerances::default(),
            algorithm: Algorithm::Basis,
            vertex_tolerance: 1e-6,
        }
    }
}

/// One engine's answer, reduced to what is compared.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    pub rank: usize,
    pub kernel_dimension: usize,
    pub topes: usize,
    pub interior_quadrants: usize,
    pub pieces: usize,
    pub vertices: usize,
}

/// A piece as compared: dimension, facets (labels), number of vertices.
#[derive(Clone, Debug, PartialEq, Eq)]
struct PieceView {
    dimension: usize,
    facets: Vec<usize>,
    vertices: usize,
}

/// Either engine's result in common terms (f64 vertices in the caller's units).
#[derive(Clone, Debug)]
struct View {
    rank: usize,
    kernel_dimension: usize,
    topes: Vec<String>,
    interior_quadrants: usize,
    pieces: BTreeMap<String, PieceView>,
    vertices: Vec<Vec<f64>>,
}

impl View {
    fn summary(&self) -> Summary {
        Summary {
            rank: self.rank,
            kernel_dimension: self.kernel_dimension,
            topes: self.topes.len(),
            interior_quadrants: self.interior_quadrants,
            pieces: self.pieces.len(),
            vertices: self.vertices.len(),
        }
    }
}

fn exact_view<F: OrderedField>(b: &Bound<F>) -> View {
    let v = |y: &Vec<F>| -> Vec<f64> { y.iter().map(|x| to_f64(&x.to_quadratic())).collect() };
    View {
        rank: b.rank,
        kernel_dimension: b.kernel_dimension,
        topes: b.topes.iter().map(|t| t.to_string()).collect(),
        interior_quadrants: b.interior_quadrants,
        pieces: b
            .pieces
            .iter()
            .map(|p| {
                (
                    p.signs.to_string(),
                    PieceView {
                        dimension: p.dimension,
                        facets: p.facets.clone(),
                        vertices: p.vertices.len(),
                    },
                )
            })
            .collect(),
        vertices: b.vertices.iter().map(v).collect(),
    }
}

fn float_view(b: &FloatBound) -> View {
    View {
        rank: b.rank,
        kernel_dimension: b.kernel_dimension,
        topes: b.topes.clone(),
        interior_quadrants: b.interior_quadrants,
        pieces: b
            .pieces
            .iter()
            .map(|p| {
                (
                    p.signs.clone(),
                    PieceView {
                        dimension: p.dimension,
                        facets: p.facets.clone(),
                        vertices: p.vertices.len(),
                    },
                )
            })
            .collect(),
        vertices: b.vertices.clone(),
    }
}

/// agree / disagree.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    Agree,
    Disagree,
}

/// Everything the harness says about one case.
#[derive(Clone, Debug, Serialize)]
pub struct CaseReport {
    pub id: String,
    pub family: &'static str,
    /// ε or δ of a parametrised family (`1e-8`; `0` for its exact limit), else empty.
    pub parameter: String,
    pub contacts: usize,
    pub field: String,
    pub conditioning: Conditioning,
    /// Well-conditioned for `float_tolerance` (see [`crate::conditioning::limits`]): a
    /// disagreement here is a bug in one of the engines.
    pub well_conditioned: bool,
    /// The float engine's tolerance ε this case ran with.
    pub float_tolerance: f64,
    /// The exact engine's counts, or its refusal.
    pub exact: Result<Summary, String>,
    pub float: Result<Summary, String>,
    pub verdict: Verdict,
    /// What differs, one item per finding (empty when they agree).
    pub differences: Vec<String>,
    /// Largest relative vertex error of the one-to-one matching (`None` when the vertex
    /// sets could not be matched: different counts, or a refusal).
    pub worst_error: Option<f64>,
    /// The exact vertex attaining it, as f64.
    pub worst_vertex: Option<Vec<f64>>,
    pub exact_seconds: f64,
    pub float_seconds: f64,
    /// For a perturbed case (ε, δ > 0): what differs between this case's *float* answer
    /// and the *exact* answer of the unperturbed limit (ε, δ = 0), compared the same way.
    /// Empty: float computed the degenerate limit instead of the case. `None` for cases
    /// without a limit, or when either side refused.
    pub float_vs_exact_limit: Option<Vec<String>>,
}

/// Runs both engines on the case and compares them (and, for a perturbed case, its float
/// answer with the exact answer of its unperturbed limit).
pub fn run_case(case: &Case, opts: &Options) -> CaseReport {
    let mut report = match case.radicand {
        None => run_in::<Rational>(case, opts),
        Some(_) => run_in::<Quadratic>(case, opts),
    };
    if let Some(limit) = case.exact_limit() {
        report.float_vs_exact_limit = float_vs_exact(case, &limit, opts);
    }
    report
}

/// The float engine on `case` against the exact engine on `other` (same k).
fn float_vs_exact(case: &Case, other: &Case, opts: &Options) -> Option<Vec<String>> {
    let exact = match other.radicand {
        None => exact_view_of::<Rational>(other, opts)?,
        Some(_) => exact_view_of::<Quadratic>(other, opts)?,
    };
    let (fg, fw) = case.float();
    let float = float_view(&polybound_float::bound(&fg, fw, &opts.tolerances).ok()?);
    let mut out = Vec::new();
    compare_views(&exact, &float, 2 * case.k(), &mut out);
    match match_vertices(&exact.vertices, &float.vertices) {
        Some(m) if m.worst > opts.vertex_tolerance => out.push(format!(
            "vertices: worst relative error {:.1e} exceeds {:.0e}",
            m.worst, opts.vertex_tolerance
        )),
        Some(_) => {}
        None => out.push(format!(
            "vertices: float found {} vertices, exact limit {}",
            float.vertices.len(),
            exact.vertices.len()
        )),
    }
    Some(out)
}

fn exact_view_of<F: OrderedField>(case: &Case, opts: &Options) -> Option<View> {
    let (gm, w) = case.exact::<F>()?;
    bound(&gm, &w, opts.algorithm).ok().map(|b| exact_view(&b))
}

fn run_in<F: OrderedField>(case: &Case, opts: &Options) -> CaseReport {
    let (fg, fw) = case.float();
    let Some((gm, w)) = case.exact::<F>() else {
        // Cannot happen: `run_case` picks the field from the radicand.
        return refusal_report(case, opts, "internal: a value is outside the case's field");
    };
    let cond = conditioning(&gm.columns, &w, &fg, fw);

    let t0 = Instant::now();
    let exact: Result<Bound<F>, BoundError> = bound(&gm, &w, opts.algorithm);
    let exact_seconds = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let float: Result<FloatBound, FloatError> = polybound_float::bound(&fg, fw, &opts.tolerances);
    let float_seconds = t1.elapsed().as_secs_f64();

    let exact = exact.map(|b| exact_view(&b)).map_err(|e| e.to_string());
    let float_err_kind = float.as_ref().err().cloned();
    let float = float.map(|b| float_view(&b)).map_err(|e| e.to_string());

    let mut differences = Vec::new();
    let mut worst_error = None;
    let mut worst_vertex = None;
    match (&exact, &float) {
        (Ok(e), Ok(f)) => {
            compare_views(e, f, 2 * case.k(), &mut differences);
            match match_vertices(&e.vertices, &f.vertices) {
                Some(m) => {
                    worst_error = Some(m.worst);
                    worst_vertex = m.worst_index.map(|i| e.vertices[i].clone());
                    if m.worst > opts.vertex_tolerance {
                        differences.push(format!(
                            "vertices: worst relative error {:.1e} exceeds {:.0e}",
                            m.worst, opts.vertex_tolerance
                        ));
                    }
                }
                None => differences.push(format!(
                    "vertices: float found {} vertices, exact {}",
                    f.vertices.len(),
                    e.vertices.len()
                )),
            }
        }
        (Err(_), Err(_)) if matches!(float_err_kind, Some(FloatError::Unbalanced)) => {}
        (Err(e), Err(f)) => {
            differences.push(format!("both refuse, differently: exact: {e}; float: {f}"))
        }
        (Ok(_), Err(f)) => differences.push(format!("float refuses, exact computes a bound: {f}")),
        (Err(e), Ok(_)) => differences.push(format!("exact refuses ({e}), float computes a bound")),
    }
    CaseReport {
        id: case.id.clone(),
        family: case.family.name(),
        parameter: case.parameter(),
        contacts: case.k(),
        field: case.field(),
        well_conditioned: cond.well_conditioned_at(opts.tolerances.rel),
        float_tolerance: opts.tolerances.rel,
        conditioning: cond,
        exact: exact.as_ref().map(View::summary).map_err(Clone::clone),
        float: float.as_ref().map(View::summary).map_err(Clone::clone),
        verdict: if differences.is_empty() {
            Verdict::Agree
        } else {
            Verdict::Disagree
        },
        differences,
        worst_error,
        worst_vertex,
        exact_seconds,
        float_seconds,
        float_vs_exact_limit: None,
    }
}

fn refusal_report(case: &Case, opts: &Options, why: &str) -> CaseReport {
    CaseReport {
        id: case.id.clone(),
        family: case.family.name(),
        parameter: case.parameter(),
        contacts: case.k(),
        field: case.field(),
        conditioning: Conditioning {
            margin: None,
            attained_by: String::new(),
            parallel_pairs: 0,
            dependent_triples: 0,
            wrench_coplanar_pairs: 0,
            resolution: 0.0,
        },
        well_conditioned: false,
        float_tolerance: opts.tolerances.rel,
        exact: Err(why.to_string()),
        float: Err(why.to_string()),
        verdict: Verdict::Disagree,
        differences: vec![why.to_string()],
        worst_error: None,
        worst_vertex: None,
        exact_seconds: 0.0,
        float_seconds: 0.0,
        float_vs_exact_limit: None,
    }
}

/// Up to three examples of a list, and how many more.
fn examples(items: &[String]) -> String {
    let shown: Vec<&str> = items.iter().take(3).map(String::as_str).collect();
    let more = items.len().saturating_sub(3);
    if more > 0 {
        format!("{} …(+{more})", shown.join(" "))
    } else {
        shown.join(" ")
    }
}

fn labels(js: &[usize]) -> String {
    js.iter().map(|&j| label(j)).collect::<Vec<_>>().join(",")
}

fn compare_views(e: &View, f: &View, n: usize, out: &mut Vec<String>) {
    // A central arrangement of n planes in R³ has at most 2 + n(n − 1) cells.
    let most = 2 + n * n.saturating_sub(1);
    if f.topes.len() > most {
        out.push(format!(
            "float reports {} topes, more than any arrangement of {n} planes has ({most}): its sign decisions are inconsistent",
            f.topes.len()
        ));
    }
    if e.rank != f.rank {
        out.push(format!("rank: exact {}, float {}", e.rank, f.rank));
    }
    let (et, ft): (BTreeSet<&String>, BTreeSet<&String>) =
        (e.topes.iter().collect(), f.topes.iter().collect());
    if et != ft {
        let missing: Vec<String> = et.difference(&ft).map(|s| s.to_string()).collect();
        let extra: Vec<String> = ft.difference(&et).map(|s| s.to_string()).collect();
        let mut msg = format!("topes: exact {}, float {}", et.len(), ft.len());
        if !missing.is_empty() {
            msg += &format!("; float misses {} ({})", missing.len(), examples(&missing));
        }
        if !extra.is_empty() {
            msg += &format!("; float adds {} ({})", extra.len(), examples(&extra));
        }
        out.push(msg);
    }
    if e.interior_quadrants != f.interior_quadrants {
        out.push(format!(
            "interior quadrants: exact {}, float {}",
            e.interior_quadrants, f.interior_quadrants
        ));
    }
    let only_exact: Vec<String> = e
        .pieces
        .keys()
        .filter(|s| !f.pieces.contains_key(*s))
        .cloned()
        .collect();
    let only_float: Vec<String> = f
        .pieces
        .keys()
        .filter(|s| !e.pieces.contains_key(*s))
        .cloned()
        .collect();
    if !only_exact.is_empty() || !only_float.is_empty() {
        let mut msg = format!("pieces: exact {}, float {}", e.pieces.len(), f.pieces.len());
        if !only_exact.is_empty() {
            msg += &format!("; only exact: {}", examples(&only_exact));
        }
        if !only_float.is_empty() {
            msg += &format!("; only float: {}", examples(&only_float));
        }
        out.push(msg);
    }
    let mut piece_diffs = Vec::new();
    for (s, pe) in &e.pieces {
        let Some(pf) = f.pieces.get(s) else { continue };
        if pe.dimension != pf.dimension {
            piece_diffs.push(format!(
                "piece {s}: dimension exact {}, float {}",
                pe.dimension, pf.dimension
            ));
        }
        if pe.facets != pf.facets {
            piece_diffs.push(format!(
                "piece {s}: facets exact [{}], float [{}]",
                labels(&pe.facets),
                labels(&pf.facets)
            ));
        }
        if pe.vertices != pf.vertices {
            piece_diffs.push(format!(
                "piece {s}: exact {} vertices, float {}",
                pe.vertices, pf.vertices
            ));
        }
    }
    if piece_diffs.len() > 4 {
        let n = piece_diffs.len();
        piece_diffs.truncate(3);
        piece_diffs.push(format!("… {} more piece differences", n - 3));
    }
    out.extend(piece_diffs);
}

/// Runs every case.
pub fn run_all(cases: &[Case], opts: &Options) -> Vec<CaseReport> {
    cases.iter().map(|c| run_case(c, opts)).collect()
}
