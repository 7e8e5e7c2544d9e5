//! Resource guards: a report that would not fit in half of the available memory is refused
//! (exit 2) from a lower bound on what it holds, before any of it is built. Input errors come
//! first: each command validates the file before it calls its guard (docs/errors.md).

use super::available_memory as available;
use polybound_core::bound_summary::{piece_vertex_entries, summary_wrench, vertex_count};
use polybound_core::Engine;
use polybound_exact::{Quadratic, Rational};
use polybound_model::Grasp;
use polybound_signoff::planar::{fast_sign_off_with, FastOptions};
use polybound_signoff::Setup;
use std::path::Path;

// ---------------------------------------------------------------------------------------
// `bound`

/// Bytes the full report holds per vertex coordinate, at the least: the exact value
/// (`Rational`: two `BigInt`s) in the bound, and three `String`s (the vertex list, its
/// piece's list, the decimal rendering) in the report, each with at least one byte of
/// text on the heap.
pub const BYTES_PER_COORDINATE: u64 =
    (std::mem::size_of::<Rational>() + 3 * (std::mem::size_of::<String>() + 1)) as u64;
/// The streamed JSON report holds each distinct vertex once, as exact values only.
pub const BYTES_PER_COORDINATE_STREAMED: u64 = std::mem::size_of::<Rational>() as u64;
/// The streamed readable report holds each distinct vertex once, as exact values and as two
/// `String`s (its exact text and its decimals), each with at least one byte on the heap.
pub const BYTES_PER_COORDINATE_STREAMED_TEXT: u64 =
    (std::mem::size_of::<Rational>() + 2 * (std::mem::size_of::<String>() + 1)) as u64;

/// What a report keeps in memory while it is written.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Held {
    /// The streamed JSON report: the distinct vertices, once.
    VerticesOnce,
    /// The streamed readable report: the distinct vertices once, with their texts.
    VerticesWithDecimals,
    /// The in-memory report (`--algorithm simplex`): every piece with its vertex list —
    /// counted here, at the least, as the vertices once.
    EveryPiece,
}

impl Held {
    /// Bytes held per vertex coordinate, at the least.
    fn bytes_per_coordinate(self) -> u64 {
        match self {
            Held::VerticesOnce => BYTES_PER_COORDINATE_STREAMED,
            Held::VerticesWithDecimals => BYTES_PER_COORDINATE_STREAMED_TEXT,
            Held::EveryPiece => BYTES_PER_COORDINATE,
        }
    }
}

/// The in-memory report (`--algorithm simplex`) holds every piece's
/// vertex list: Σ_pieces |vertices| entries of 2k values. Bounded by #topes × #bases
/// (2 + 2k(2k − 1) topes, C(2k, 3) bases); where that bound does not fit, the entries
/// are counted exactly by the lean route (`geometry::lean`, which holds the vertices
/// once) before the report is built, so a report beyond memory exits 2 instead of being
/// killed by the system (k = 30: > 24 GB).
fn every_piece_guard(
    file: &Path,
    g: &Grasp<Quadratic>,
    wrench_vertex: Option<usize>,
    limit: u64,
) -> Result<(), String> {
    let k = g.contacts.len() as u64;
    let n = 2 * k;
    let bases = n * n.saturating_sub(1) * n.saturating_sub(2) / 6;
    let topes = 2 + n * n.saturating_sub(1);
    let need = |entries: u64| {
        entries
            .saturating_mul(n)
            .saturating_mul(BYTES_PER_COORDINATE)
    };
    if need(topes.saturating_mul(bases)) <= limit {
        return Ok(());
    }
    let Ok((w, _)) = summary_wrench(g, Engine::Exact, wrench_vertex) else {
        return Ok(()); // the full route reports the error itself
    };
    let Some(count) = piece_vertex_entries(g, &w) else {
        return Ok(()); // unbalanced: the full route reports it
    };
    if need(count) <= limit {
        return Ok(());
    }
    let mib = |b: u64| b >> 20;
    crate::io::note_limit();
    Err(format!(
        "{}: contacts: the in-memory report (--algorithm simplex) would hold {count} vertex entries (every piece lists its vertices) with {n} coordinates each, at least {} MiB in memory ({count} × {n} × {BYTES_PER_COORDINATE} bytes), more than half of the {} MiB available; drop --algorithm simplex (the basis route writes the report piece by piece, the same pieces) or pass --summary for counts and extremes",
        file.display(),
        mib(need(count)),
        mib(available()),
    ))
}

/// Refuses (exit 2) a full report that would not fit in memory, before building it:
/// V vertices × 2k coordinates × [`BYTES_PER_COORDINATE`] is a lower bound on what the
/// report holds, with V counted exactly by the streaming path (or bounded by C(2k, 3),
/// the number of bases, where that path does not apply). The guard fires above half
/// of the available memory.
pub fn bound(
    file: &Path,
    g: &Grasp<Quadratic>,
    wrench_vertex: Option<usize>,
    held: Held,
) -> Result<(), String> {
    vertices_guard(file, g, wrench_vertex, held)?;
    if held == Held::EveryPiece && !polybound_core::stiffness::is_known(g) {
        every_piece_guard(file, g, wrench_vertex, available() / 2)?;
    }
    Ok(())
}

/// The distinct vertices alone, at `held`'s bytes per value, must fit.
fn vertices_guard(
    file: &Path,
    g: &Grasp<Quadratic>,
    wrench_vertex: Option<usize>,
    held: Held,
) -> Result<(), String> {
    let n = 2 * g.contacts.len() as u64;
    let bases = n * n.saturating_sub(1) * n.saturating_sub(2) / 6;
    let per = held.bytes_per_coordinate();
    let need = |v: u64| v.saturating_mul(n).saturating_mul(per);
    if need(bases) <= available() / 2 || polybound_core::stiffness::is_known(g) {
        return Ok(());
    }
    let Ok((w, _)) = summary_wrench(g, Engine::Exact, wrench_vertex) else {
        return Ok(()); // the full route reports the error itself
    };
    let counted = vertex_count(g, &w);
    let (count, exact) = match counted {
        Some(c) => (c as u64, true),
        None => (bases, false),
    };
    vertices_refusal(file, count, exact, n, per)
}

/// The refusal of a report whose `count` distinct vertices of `n` coordinates at `per`
/// bytes each exceed half of the available memory (`exact`: counted, else an upper bound),
/// or `Ok` when they fit. Both dimensions.
fn vertices_refusal(file: &Path, count: u64, exact: bool, n: u64, per: u64) -> Result<(), String> {
    let need = count.saturating_mul(n).saturating_mul(per);
    if need <= available() / 2 {
        return Ok(());
    }
    let mib = |b: u64| b >> 20;
    crate::io::note_limit();
    Err(format!(
        "{}: contacts: the full report would list {}{count} vertices of P̄ with {n} coordinates each, at least {} MiB in memory ({count} × {n} × {per} bytes), more than half of the {} MiB available; pass --summary for counts and extremes",
        file.display(),
        if exact { "" } else { "up to " },
        mib(need),
        mib(available()),
    ))
}

/// [`bound`] for a three-dimensional file: the distinct vertices (3k coordinates each, at
/// `held`'s bytes per value) must fit, with V bounded by the C(a, r) bases (a active
/// coordinates, r ≤ 6) and, where that bound does not fit, counted by the stream
/// (`core::spatial::bound_summary3`). Input errors are left to the report.
pub fn bound3(
    file: &Path,
    g: &polybound_model::spatial::Grasp3<Quadratic>,
    wrench_vertex: Option<usize>,
    held: Held,
) -> Result<(), String> {
    let n = 3 * g.contacts.len() as u64;
    let active: u64 = g
        .contacts
        .iter()
        .map(|c| if c.frictionless { 1 } else { 3 })
        .sum();
    let bases = (0..active.min(6)).fold(1u64, |b, i| b.saturating_mul(active - i) / (i + 1));
    let per = held.bytes_per_coordinate();
    if bases.saturating_mul(n).saturating_mul(per) <= available() / 2 {
        return Ok(());
    }
    let Ok(s) = polybound_core::spatial::bound_summary3(g, wrench_vertex) else {
        return Ok(()); // the report names the input error itself
    };
    vertices_refusal(file, s.vertex_count as u64, true, n, per)
}

// ---------------------------------------------------------------------------------------
// `check`

/// Bytes the generic route holds per vertex coordinate, at the least: the exact value in
/// the vertex list (`Rational`: two `BigInt`s).
const CHECK_BYTES_PER_COORDINATE: u64 = std::mem::size_of::<Rational>() as u64;
/// With `--certificate`, also the certificate's string for the value (a `String` with at
/// least one byte of text on the heap) and at least two bytes of its JSON text (`"0"` is 3).
const CHECK_BYTES_PER_CERTIFIED_COORDINATE: u64 =
    CHECK_BYTES_PER_COORDINATE + std::mem::size_of::<String>() as u64 + 1 + 2;

/// Refuses (exit 2), before it is built, a generic-route sign-off whose vertex list would
/// not fit in memory: the streaming fast path holds no list, but `--certificate` (which
/// lists every vertex), Q(√d) files and grasps outside the fast path's bit bounds do.
/// V vertices × 2k coordinates × bytes per coordinate is a lower bound on what the route
/// holds, with V counted exactly by the fast path's summary where it applies, else bounded
/// by C(2k, 3) bases per wrench vertex. Fires above half of [`super::available_memory`].
pub fn check(file: &Path, g: &Grasp<Quadratic>, certificate: bool) -> Result<(), String> {
    let n = 2 * g.contacts.len() as u64;
    let bases = n * n.saturating_sub(1) * n.saturating_sub(2) / 6;
    let wrench_vertices = g.wrench.vertices().len() as u64;
    let per = if certificate {
        CHECK_BYTES_PER_CERTIFIED_COORDINATE
    } else {
        CHECK_BYTES_PER_COORDINATE
    };
    let need = |v: u64| v.saturating_mul(n).saturating_mul(per);
    let limit = available() / 2;
    if need(bases.saturating_mul(wrench_vertices)) <= limit {
        return Ok(());
    }
    let count_in = |s: Setup<Rational>| {
        let opts = FastOptions {
            witness: false,
            positions: false,
            requirements: false,
        };
        fast_sign_off_with(&s, opts)
            .ok()
            .flatten()
            .map(|f| f.vertex_count as u64)
    };
    let counted = (g.radicand.is_none() && !polybound_core::stiffness::is_known(g))
        .then(|| polybound_core::check::setup::<Rational>(g, "check").ok())
        .flatten()
        .and_then(count_in);
    let (count, exact) = match counted {
        Some(c) => (c, true),
        None => (bases.saturating_mul(wrench_vertices), false),
    };
    if need(count) <= limit {
        return Ok(());
    }
    let size = |b: u64| match b >> 20 {
        0 => format!("{b} bytes"),
        m => format!("{m} MiB"),
    };
    let what = if certificate {
        "the certificate lists every vertex"
    } else {
        "this file takes the generic route, which lists every vertex (the stream covers every file without stiffness knowledge)"
    };
    let advice = if certificate {
        "drop --certificate (the report alone is computed streaming), or certify a smaller grasp"
    } else {
        "check a smaller grasp, or give the file's data as rationals"
    };
    crate::io::note_limit();
    Err(format!(
        "{}: contacts: {what}: {}{count} vertices of P̄ with {n} coordinates each, at least {} in memory ({count} × {n} × {per} bytes), more than half of the {} available; {advice}",
        file.display(),
        if exact { "" } else { "up to " },
        size(need(count)),
        size(limit * 2),
    ))
}
