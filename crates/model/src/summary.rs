//! The smaller JSON reports as serde types: the `--summary` reports of `bound` and `check`,
//! the lines of `check --batch`, `verify --json`, `plot --json`, and the stiffness knowledge
//! a report carries when the file restricts the stiffness. docs/format.md describes each;
//! the field order here is the order in which they print.

use schemars::JsonSchema;
use serde::Serialize;

use crate::report::Statistics;

/// `polybound bound --summary --json` of a planar file: counts and per-coordinate extremes
/// of P̄, without pieces or the vertex list.
#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct BoundSummary<V> {
    /// Always `true`: this is the summary, not the full report.
    pub summary: bool,
    pub contacts: usize,
    pub field: String,
    pub coordinates: Vec<String>,
    pub kernel_dimension: usize,
    pub topes: usize,
    /// Distinct vertices of P̄.
    pub vertex_count: usize,
    /// Per coordinate, the least value over the vertices of P̄.
    pub min: Vec<V>,
    /// Per coordinate, the greatest value over the vertices of P̄.
    pub max: Vec<V>,
    pub engine: String,
    pub rank: usize,
    pub min_norm_solution: Vec<V>,
    pub wrenches: Vec<Vec<V>>,
    pub wrench_choice: String,
}

/// `polybound check --summary --json`: the verdict, counts and per-contact extremes,
/// without vertices or witness. Planar and three-dimensional files share it; the fields
/// marked 3-D appear only for `"dimension": 3`.
#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct CheckSummary<V> {
    /// 3-D only: 3.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dimension: Option<u32>,
    pub verdict: String,
    pub field: String,
    /// 3-D only: the cone model `check` tests (`circular`, `pyramid N`, …).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cone: Option<String>,
    pub contacts: usize,
    pub wrench_vertices: usize,
    pub vertex_count: usize,
    pub violations: usize,
    pub min_preload_scale: Option<V>,
    pub max_preload_scale: Option<V>,
    pub extremes: Vec<ContactExtremes<V>>,
    /// The exact route's filter statistics, when the stream computed the report.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub statistics: Option<Statistics>,
}

/// One contact of a check summary.
#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct ContactExtremes<V> {
    pub contact: usize,
    pub verdict: String,
    pub min_normal_change: V,
    /// Planar: max |Δα_t| over P̄.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_tangential_change: Option<V>,
    /// 3-D: max |Δα_u u + Δα_v v|² over P̄ (docs/spatial.md).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_tangential_change_squared: Option<V>,
}

/// One line of `polybound check --batch` (JSON Lines, one per input grasp, in input order).
#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[serde(untagged)]
pub enum BatchLine {
    /// The grasp was checked.
    Checked(BatchChecked),
    /// The grasp could not be checked (bad input or a refused size).
    Error(BatchError),
}

#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct BatchChecked {
    /// The grasp file's path, or `FILE:LINE` for a line of a JSON Lines file.
    pub name: String,
    /// `pass` or `fail`.
    pub verdict: String,
    /// As in `check --json`; `null` where no scaling passes.
    pub min_preload_scale: Option<String>,
    pub vertex_count: usize,
    /// Wall-clock time of this grasp (not reproducible; tests mask it).
    pub seconds: f64,
}

#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct BatchError {
    pub name: String,
    /// `error`.
    pub verdict: String,
    /// The message `check` gives for this grasp on its own.
    pub error: String,
    pub seconds: f64,
}

/// `polybound verify --json`.
#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct VerifyReport {
    /// Whether everything in the certificate re-derives exactly.
    pub valid: bool,
    /// For an invalid certificate: the first mismatch; `null` when valid.
    pub reason: Option<String>,
    /// For a valid certificate: what was re-derived.
    #[serde(flatten)]
    pub derived: Option<VerifyDerived>,
}

/// What `verify` re-derived from a valid certificate.
#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
pub struct VerifyDerived {
    pub verdict: String,
    /// `null` for three-dimensional certificates and where no scaling passes.
    pub min_preload_scale: Option<String>,
    pub contacts: usize,
    pub wrench_vertices: usize,
    pub vertices: usize,
    /// Nonsingular bases solved to prove the vertex list complete.
    pub bases_solved: usize,
}

/// `polybound plot --json` of a planar file: what was drawn.
#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct PlotReport {
    /// The file written.
    pub output: String,
    /// `svg` or `png`.
    pub format: String,
    pub views: Vec<String>,
    /// Views not drawn by default, and why.
    pub skipped: Vec<SkippedView>,
    pub engine: String,
    pub kernel_dimension: usize,
    /// The basis of the ν view.
    pub basis: PlotBasis,
    /// 1-based wrench vertex of the ν view.
    pub wrench_vertex: usize,
    pub wrench_vertices: usize,
    /// Whether every force f0 + Δf over P̄ and the wrench set stays in its closed cone.
    pub stays_in_cones: bool,
    pub witness: Option<PlotWitness>,
}

#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct SkippedView {
    pub view: String,
    pub reason: String,
}

#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct PlotBasis {
    /// `kernel` or `squeeze`.
    pub name: String,
    pub description: String,
    /// The columns of the basis, exact, in coordinate order.
    pub columns: Vec<Vec<String>>,
}

/// A force f0 + Δf of the bound that leaves its cone, as the picture marks it.
#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct PlotWitness {
    pub contact: usize,
    pub wrench_vertex: usize,
    pub force_change: Vec<String>,
    pub force: [String; 2],
    pub violated: String,
}

/// `polybound plot --json` of a three-dimensional file.
#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct PlotReport3 {
    pub output: String,
    pub format: String,
    /// 3.
    pub dimension: u32,
    pub views: Vec<String>,
    pub engine: String,
    pub contacts: usize,
    /// 1-based contacts that got a force envelope.
    pub envelopes: Vec<usize>,
    /// 1-based frictionless contacts (normal force only).
    pub frictionless: Vec<usize>,
    pub rank: usize,
    pub wrench_vertices: usize,
    pub vertices: usize,
}

/// A planar `bound`, `check` or `preload` report, with `stiffness_knowledge` at its end when
/// the file restricts the stiffness (absent otherwise).
#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct WithStiffness<R> {
    #[serde(flatten)]
    pub report: R,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stiffness_knowledge: Option<StiffnessKnowledge>,
}

/// `stiffness_knowledge`: added to the `bound`, `check` and `preload` reports of a file
/// that restricts the stiffness (docs/stiffness.md); absent otherwise.
#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct StiffnessKnowledge {
    /// `ratio` or `intervals`.
    pub kind: String,
    pub meaning: String,
    /// Per coordinate, [lo, hi] of σ in α coordinates; `hi` may be `inf`.
    pub alpha_intervals: Vec<[String; 2]>,
    /// For `kind` = `ratio`: the file's `stiffness_ratio`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ratio: Option<String>,
}

/// The `response --json` report.
#[derive(Serialize, JsonSchema, Debug)]
#[schemars(deny_unknown_fields)]
pub struct ResponseReport {
    pub contacts: usize,
    pub field: String,
    pub coordinates: Vec<String>,
    pub wrench: Vec<String>,
    pub wrench_choice: String,
    /// `--sigma` or `the file's stiffness`.
    pub sigma_source: String,
    /// Physical stiffness per coordinate.
    pub sigma: Vec<String>,
    /// The same in α coordinates: σ/|n_i|².
    pub sigma_alpha: Vec<String>,
    /// q̇ = (d_x, d_y, θ) solving Ḡ Σ Ḡᵀ q̇ = w (least-norm when rank Ḡ = 2).
    pub motion: Vec<String>,
    /// y = −Σ Ḡᵀ q̇, interleaved α components.
    pub force_change: Vec<String>,
    pub force_change_decimal: Vec<String>,
    /// Sign vector of y.
    pub signs: String,
    /// y ∈ P̄, decided by an exact LP over the lifted pieces (not by eq. 25).
    pub in_bound: bool,
    /// The tope X whose piece holds y (that LP's witness).
    pub tope: Option<String>,
    /// When the file gives stiffness knowledge: whether Σ is inside it.
    pub sigma_within_stiffness: Option<bool>,
    /// When the file gives stiffness knowledge: y ∈ P̄_S (exact LP).
    pub in_sharpened_bound: Option<bool>,
    /// Preload + y per contact (α_t, α_n), when the file has a preload.
    pub contact_forces: Option<Vec<Vec<String>>>,
}

/// `polybound design --json` (docs/design.md): the layout of least objective.
#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct DesignReport {
    pub name: Option<String>,
    /// 2 or 3.
    pub dimension: u32,
    pub engine: String,
    pub field: String,
    pub candidates: usize,
    /// What the objective is: `max` (the largest normal preload) or `sum` (their total).
    pub minimises: String,
    /// Whether `chosen` is the exact optimum over every layout (an exhaustive search);
    /// `false` for `--heuristic`, whose `objective` is then a proven upper bound.
    pub optimal: bool,
    /// The best layout: candidate indices (0-based, ascending); `null` when none passes.
    pub chosen: Option<Vec<usize>>,
    /// Their labels (`#i` for a candidate without one).
    pub labels: Option<Vec<String>>,
    /// The best layout's objective, exact, as `preload`'s `optimal.value`.
    pub objective: Option<String>,
    /// The best layout's optimal preload, per contact of the layout.
    pub preload: Option<Vec<DesignPreload>>,
    pub layouts_total: u128,
    /// Layouts whose exact optimal preload was computed.
    pub layouts_evaluated: usize,
    /// The best layouts, best first (ties in layout order).
    pub top: Vec<DesignRanked>,
    /// When no layout passes: the most promising layouts and why each fails.
    pub failures: Vec<DesignFailure>,
    pub statistics: DesignStatistics,
}

#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct DesignPreload {
    /// 1-based, in the layout's order.
    pub contact: usize,
    /// 0-based candidate index.
    pub candidate: usize,
    pub label: String,
    /// α_t (planar) or (α_u, α_v) (3-D).
    pub tangential: Vec<String>,
    pub normal: String,
    /// The world force.
    pub force: Vec<String>,
}

#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct DesignRanked {
    pub chosen: Vec<usize>,
    pub labels: Vec<String>,
    pub objective: String,
}

#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct DesignFailure {
    pub chosen: Vec<usize>,
    pub labels: Vec<String>,
    pub reason: String,
}

#[derive(Serialize, JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct DesignStatistics {
    /// Wall-clock time (not reproducible; tests mask it).
    pub seconds: f64,
    pub threads: usize,
    /// Layouts whose requirements and lower bound were computed (planar).
    pub layouts_bounded: usize,
    /// Layouts never evaluated: their lower bound proved them worse than the best found.
    pub pruned: u128,
}
