//! The JSON reports of docs/format.md as serde types. Values are generic: exact values print as
//! strings in the input grammar; the float engine fills the same types with `f64`, which the
//! binary prints as strings too (`polybound_core::floats::float_values_as_text`), so both
//! keep the contract.

use serde::Serialize;

/// An exact value as it prints in a report: text in the input grammar (`"-3/2"`,
/// `"1/2*sqrt(3)"`; float-engine reports print each double's exact value the same way).
/// Only the report schemas use this type: they describe `BoundReport<ExactValue>` and so on.
pub struct ExactValue;

impl schemars::JsonSchema for ExactValue {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "ExactValue".into()
    }

    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({
            "type": "string",
            "description": concat!(
                "An exact value in the input grammar of docs/format.md (\"Numbers\"): ",
                "an integer, a fraction p/q, or a + b*sqrt(d)."
            )
        })
    }
}

/// `polybound bound --json`. Field order is the contract's (docs/format.md); fields after
/// `vertices` are additions.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct BoundReport<V> {
    pub contacts: usize,
    pub field: String,
    pub coordinates: Vec<String>,
    pub kernel_dimension: usize,
    pub topes: usize,
    pub interior_quadrants: usize,
    pub pieces: Vec<PieceReport<V>>,
    pub vertices: Vec<Vec<V>>,
    /// Added: which engine computed this (`exact` or `float`).
    pub engine: String,
    /// Added: rank of Ḡ (3 unless the contacts cannot resist some wrench).
    pub rank: usize,
    /// Added: −Ḡ†w, the particular solution of eq. (10); it lies in P̄ (Lemma 3.3).
    pub min_norm_solution: Vec<V>,
    /// Added: the wrench(es) P̄ is computed for (several with `--whole-set`).
    pub wrenches: Vec<Vec<V>>,
    /// Added: how they were chosen from the file (its wrench, a vertex, the set's centre…).
    pub wrench_choice: String,
}

#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct PieceReport<V> {
    pub signs: String,
    pub dimension: usize,
    pub facets: Vec<String>,
    pub vertices: Vec<Vec<V>>,
}

// ---------------------------------------------------------------------------------------
// Sign-off (`check`, `preload`) and certificates (`check --certificate`, `verify`).
// Indices in these reports are 1-based, like the contract's `contact`.

/// `polybound check --json`. Field order is the contract's; fields after `witness` are additions.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct CheckReport<V> {
    /// `pass` or `fail`: every contact stays in its closed friction cone at every vertex of
    /// P̄ over the whole wrench set, with the file's preload (0 when none is given).
    pub verdict: String,
    pub contacts: Vec<ContactCheck<V>>,
    /// The least λ ≥ 0 with which λ·preload passes; `null` where no scaling can pass.
    pub min_preload_scale: Option<V>,
    /// For `fail`: the worst violation; `null` for `pass`.
    pub witness: Option<CheckWitness<V>>,
    /// Added: which engine computed this.
    pub engine: String,
    /// Added: `Q` or `Q(sqrt(d))`.
    pub field: String,
    pub coordinates: Vec<String>,
    /// Added: whether the file gives a preload (without one, f0 = 0).
    pub preload_given: bool,
    /// Added: the greatest λ with which λ·preload passes when `min_preload_scale` exists
    /// (every λ in between passes); `null` when every larger λ passes too.
    pub max_preload_scale: Option<V>,
    /// Added: the wrench set's vertices, in the order `wrench_vertex` indices refer to.
    pub wrench_vertices: Vec<Vec<V>>,
    /// Added: how many distinct vertices y_B(w_r) were checked (their hull is conv P̄).
    pub vertex_count: usize,
    /// Added: how many (vertex, contact, inequality) triples fail.
    pub violations: usize,
}

/// How the exact route's f64 filter fared (`check --summary --json`, docs/kernel.md): the
/// bases the stream visited and how many of them the filter could not decide, so that their
/// signs were computed in exact integer arithmetic. Both counts are independent of the
/// thread schedule.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, Copy, PartialEq, Eq, Default)]
#[schemars(deny_unknown_fields)]
pub struct Statistics {
    pub bases: u64,
    pub filter_failures: u64,
}

/// One contact of a check report.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct ContactCheck<V> {
    /// 1-based.
    pub contact: usize,
    /// m_i = min Δα_n over P̄ (whole wrench set).
    pub min_normal_change: V,
    /// M_i = max |Δα_t| over P̄ (whole wrench set).
    pub max_tangential_change: V,
    /// The paper's rule (18) as printed: f_i^n(q0) > 2·max(−m_i, M_i)/((1 − s_i) μ_i), a
    /// strict threshold on the normal preload; `null` when μ_i = 0, s_i ≥ 1 or f0_n ≤ 0.
    pub lemma_5_1_preload: Option<V>,
    /// Added: `pass` or `fail` for this contact.
    pub verdict: String,
    /// Added: μ_i.
    pub friction: V,
    /// Added: the preload (α_t, α_n) used.
    pub preload: Vec<V>,
    /// Added: where m_i is attained.
    pub min_normal_change_at: AttainedAt<V>,
    /// Added: where M_i is attained.
    pub max_tangential_change_at: AttainedAt<V>,
    /// Added: s_i = |f0_t|/(μ_i f0_n) of Lemma 5.1 (0 without a preload).
    pub lemma_5_1_s: Option<V>,
    /// Added: the threshold as the proof of Lemma 5.1 derives it,
    /// (2/(1 − s_i))·max(−m_i, M_i/μ_i) (docs/signoff.md: the printed (18) misplaces μ).
    pub lemma_5_1_preload_as_proved: Option<V>,
}

/// A vertex of P̄ where an extreme is attained.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct AttainedAt<V> {
    /// 1-based index into the certificate's `vertices`.
    pub vertex: usize,
    /// 1-based index into `wrench_vertices`.
    pub wrench_vertex: usize,
    pub force_change: Vec<V>,
}

/// Why a check fails: a vertex of P̄ where a contact leaves its cone.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct CheckWitness<V> {
    /// 1-based index into `wrench_vertices`.
    pub wrench_vertex: usize,
    pub wrench: Vec<V>,
    /// The force change y ∈ P̄ (a vertex; 1-based index `vertex` in the certificate).
    pub force_change: Vec<V>,
    pub vertex: usize,
    /// 1-based.
    pub contact: usize,
    /// `f_n >= 0`, `f_t <= mu*f_n` or `-f_t <= mu*f_n`.
    pub inequality: String,
    /// What the violation means (`the contact separates`, `… slips along +t`).
    pub meaning: String,
    /// The inequality's slack (left side minus right side, < 0): f_n, μf_n − f_t or μf_n + f_t.
    pub value: V,
    /// The contact's total force f0 + y as (f_t, f_n).
    pub force: Vec<V>,
    pub friction: V,
    /// A stiffness that produces (within 1 %) this force change.
    pub stiffness: StiffnessReport<V>,
}

/// A diagonal stiffness Σ (α coordinates, eq. 25) whose response is within 1 % of a vertex.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct StiffnessReport<V> {
    pub found: bool,
    /// The tope X whose closed orthant holds the vertex.
    pub tope: Option<String>,
    /// σ_j, exact rationals, coordinate order (α coordinates: physical σ_j·|n_i|²).
    pub sigma: Option<Vec<V>>,
    /// σ off the vertex's support, relative to the smallest σ on it: `1e-N`.
    pub epsilon: Option<String>,
    /// The eq.-(25) response y(Σ).
    pub response: Option<Vec<V>>,
    /// max_j |response_j − y_j|.
    pub distance: Option<V>,
    /// 1 % of max_j |y_j| (1/100 when y = 0).
    pub tolerance: V,
    /// Whether the response itself violates the witness's inequality.
    pub response_violates: Option<bool>,
}

/// `polybound preload --json`.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct PreloadReport<V> {
    pub engine: String,
    pub field: String,
    pub coordinates: Vec<String>,
    pub objective: String,
    /// The file's preload (α_t, α_n) per contact, `null` when none is given.
    pub given_preload: Option<Vec<Vec<V>>>,
    /// The least λ ≥ 0 with which λ·(given preload) passes; `null` without a preload or
    /// where no scaling can pass.
    pub min_preload_scale: Option<V>,
    /// λ·(given preload), when λ exists.
    pub scaled_preload: Option<Vec<Vec<V>>>,
    /// Per contact: what an equilibrium preload must meet.
    pub requirements: Vec<PreloadRequirement<V>>,
    pub optimal: OptimalPreload<V>,
}

/// slack(f0_i) ≥ these, for the three cone inequalities.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct PreloadRequirement<V> {
    pub contact: usize,
    pub friction: V,
    /// f0_n ≥ this.
    pub normal: V,
    /// μ f0_n − f0_t ≥ this.
    pub slip_positive: V,
    /// μ f0_n + f0_t ≥ this.
    pub slip_negative: V,
}

/// The optimal equilibrium preload, or why none exists.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct OptimalPreload<V> {
    pub feasible: bool,
    /// The optimal max_i f0_n or Σ_i f0_n.
    pub value: Option<V>,
    pub preload: Option<Vec<PreloadEntry<V>>>,
    /// For an infeasible problem: why.
    pub reason: Option<String>,
    /// A minimal set of contacts (1-based) whose cone constraints conflict.
    pub conflicting_contacts: Option<Vec<usize>>,
    /// The largest s ≤ 1 such that some equilibrium preload has every cone slack ≥ s.
    pub interior_margin: Option<V>,
}

/// One contact's preload, in α components and as a world force.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct PreloadEntry<V> {
    pub contact: usize,
    pub tangential: V,
    pub normal: V,
    pub force: Vec<V>,
}

/// The certificate written by `check --certificate` and read by `verify`
/// (docs/certificate.md). Exact values are strings in the input grammar.
#[derive(Serialize, schemars::JsonSchema, serde::Deserialize, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct Certificate {
    /// `polybound-certificate`.
    pub format: String,
    /// 1.
    pub version: u32,
    /// The grasp file, verbatim as a JSON value.
    pub input: serde_json::Value,
    pub field: String,
    pub coordinates: Vec<String>,
    /// Rank of Ḡ: bases have this many columns.
    pub rank: usize,
    pub wrench_vertices: Vec<Vec<String>>,
    /// μ_i per contact.
    pub friction: Vec<String>,
    /// (α_t, α_n) per contact; zeros when the file gives none.
    pub preload: Vec<Vec<String>>,
    /// Every distinct basic solution at every wrench vertex.
    pub vertices: Vec<CertificateVertex>,
    pub contacts: Vec<CertificateContact>,
    pub verdict: String,
    pub witness: Option<CertificateWitness>,
    pub min_preload_scale: Option<String>,
}

#[derive(Serialize, schemars::JsonSchema, serde::Deserialize, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct CertificateVertex {
    /// 1-based index into `wrench_vertices`.
    pub wrench_vertex: usize,
    /// Coordinate labels of the basis columns (`["t1", "n1", "t2"]`).
    pub basis: Vec<String>,
    pub force_change: Vec<String>,
}

#[derive(Serialize, schemars::JsonSchema, serde::Deserialize, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct CertificateContact {
    pub contact: usize,
    pub min_normal_change: String,
    /// 1-based index into `vertices`.
    pub min_normal_change_at: usize,
    pub max_tangential_change: String,
    pub max_tangential_change_at: usize,
}

#[derive(Serialize, schemars::JsonSchema, serde::Deserialize, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct CertificateWitness {
    /// 1-based index into `vertices`.
    pub vertex: usize,
    pub contact: usize,
    pub inequality: String,
    pub value: String,
}

/// The certificate `check --certificate` writes for a three-dimensional file
/// (docs/spatial.md, "Certificates"). Exact values are strings in the input grammar.
#[derive(Serialize, serde::Deserialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct Certificate3 {
    /// `polybound-certificate`.
    pub format: String,
    /// 1.
    pub version: u32,
    /// 3.
    pub dimension: u32,
    /// The grasp as a canonical 3-D grasp file: every frame, μ and the wrench key explicit,
    /// the preload in α components.
    pub grasp: serde_json::Value,
    pub field: String,
    pub coordinates: Vec<String>,
    pub rank: usize,
    pub wrench_vertices: Vec<Vec<String>>,
    /// μ_i per contact, `null` for a frictionless contact.
    pub friction: Vec<Option<String>>,
    /// The cone `check` tests per contact (`circular`, `pyramid N`, `frictionless`).
    pub cones: Vec<String>,
    /// The pyramid's directions (c_j, s_j) on the unit circle, when the file asks for one.
    pub pyramid_directions: Option<Vec<Vec<String>>>,
    /// (α_u, α_v, α_n) per contact; zeros when the file gives none.
    pub preload: Vec<Vec<String>>,
    /// Every distinct basic solution at every wrench vertex.
    pub vertices: Vec<CertificateVertex>,
    pub contacts: Vec<CertificateContact3>,
    pub verdict: String,
    pub witness: Option<CertificateWitness3>,
}

#[derive(Serialize, serde::Deserialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct CertificateContact3 {
    pub contact: usize,
    pub min_normal_change: String,
    /// 1-based index into `vertices`.
    pub min_normal_change_at: usize,
    /// max |Δα_u u + Δα_v v|² over the vertices.
    pub max_tangential_change_squared: String,
    pub max_tangential_change_squared_at: usize,
}

#[derive(Serialize, serde::Deserialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct CertificateWitness3 {
    /// 1-based index into `vertices`.
    pub vertex: usize,
    pub contact: usize,
    pub inequality: String,
    /// The inequality's slack, `null` where it is not a value of the field (a pyramid face).
    pub value: Option<String>,
}
