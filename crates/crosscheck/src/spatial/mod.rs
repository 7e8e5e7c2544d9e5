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
//! Layout, along the seams of the planar cross-check's modules: `cases` (the 3-D cases;
//! cf. [`crate::cases`]), `exact` (the exact side, reduced to what is compared), `compare`
//! (both engines on one case; cf. [`crate::compare`]) and `report` (the unexpected
//! disagreements and the markdown table; cf. [`crate::report`]). Everything public is
//! re-exported here.

mod cases;
mod compare;
mod exact;
mod report;

pub use cases::{
    default_fixtures3d_dir, fixtures3, generated3, generic3, grid3, near_parallel3, sweep_cases3,
    tripod, Case3, Family3,
};
pub use compare::{run_all3, run_case3, CaseReport3, Options3};
pub use report::{markdown3, unexpected_disagreements};

/// Exact margins within this of 0 make a verdict difference "near-boundary": the float
/// slack tolerances are 2ε(1 + μ)²F² ≈ 10⁻⁸ F² at ε = 10⁻⁹, μ ≤ 1, and vertices carry their
/// own relative errors (up to the vertex tolerance 10⁻⁶).
pub const NEAR_BOUNDARY: f64 = 1e-6;
