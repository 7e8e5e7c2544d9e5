//! The JSON reports of SPEC.md as serde types. Values are generic: exact values print as
//! strings in the input grammar, the float engine's as JSON numbers.

use serde::Serialize;

/// `polybound bound --json`. Field order is SPEC's; fields after `vertices` are additions.
#[derive(Serialize, Debug, Clone, PartialEq)]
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
}

#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct PieceReport<V> {
    pub signs: String,
    pub dimension: usize,
    pub facets: Vec<String>,
    pub vertices: Vec<Vec<V>>,
}
