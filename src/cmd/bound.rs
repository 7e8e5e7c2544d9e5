//! `polybound bound FILE`: the polyhedral bound P̄ for the file's wrench (docs/format.md, "bound report").

use super::{core_err, Common};
use crate::render;
use clap::ValueEnum;
use polybound_core::BoundOptions;
use polybound_geometry::Algorithm;

#[derive(Clone, Copy, Debug, ValueEnum, Default)]
pub enum AlgorithmArg {
    /// Vertices as basic solutions (docs/math.md fact 3): fast.
    #[default]
    Basis,
    /// The paper's Appendix C: an exact LP per orthant and per face (alias: `paper`).
    #[value(alias = "paper")]
    Simplex,
}

/// The polyhedral bound P on the contact-force changes for the file's wrench.
#[derive(clap::Args, Debug)]
pub struct BoundArgs {
    #[command(flatten)]
    pub common: Common,
    /// Route for the pieces (both give identical results).
    #[arg(long, value_enum, default_value_t = AlgorithmArg::Basis)]
    pub algorithm: AlgorithmArg,
    /// For a file with a wrench set: the 1-based vertex to compute P for.
    #[arg(long, value_name = "I")]
    pub wrench_vertex: Option<usize>,
    /// For a file with a wrench set: P̄(W) over the whole set (its pieces may have
    /// dimension up to m + dim W). Without it, a set's nominal wrench (box centre,
    /// centroid of the vertices) is used.
    #[arg(long, conflicts_with = "wrench_vertex")]
    pub whole_set: bool,
    /// Counts and extremes only (topes, vertices, least and greatest value of every
    /// coordinate over P̄): no pieces or vertex list, so it runs in O(k) memory. Without
    /// it, `--json` is written piece by piece (the vertices held once), and a report that
    /// would not fit in half of the available memory exits 2 before any work
    /// (POLYBOUND_AVAILABLE_MEMORY=BYTES overrides /proc/meminfo's MemAvailable).
    #[arg(long, conflicts_with = "whole_set")]
    pub summary: bool,
}

pub fn run(a: BoundArgs) -> Result<u8, String> {
    // Three-dimensional files go to their own module (docs/spatial.md); a planar file reads
    // exactly as `load` reads it and takes the path below unchanged.
    let g = match super::load_any(&a.common.file)? {
        polybound_model::spatial::AnyGrasp::Planar(g) => g,
        polybound_model::spatial::AnyGrasp::Spatial(g3) => return super::bound3::run(&a, &g3),
    };
    if a.summary {
        return summary::run(&a, &g);
    }
    let opts = BoundOptions {
        engine: a.common.engine.engine(),
        algorithm: match a.algorithm {
            AlgorithmArg::Basis => Algorithm::Basis,
            AlgorithmArg::Simplex => Algorithm::Simplex,
        },
        wrench_vertex: a.wrench_vertex,
        whole_set: a.whole_set,
    };
    if a.common.json && polybound_core::bound_stream::streams(&g, &opts) {
        summary::size_guard(&a, &g, summary::Held::VerticesOnce)?;
        return stream_json(&a, &g, &opts);
    }
    if a.common.engine.engine() == polybound_core::Engine::Exact && !a.whole_set {
        summary::size_guard(&a, &g, summary::Held::EveryPiece)?;
    }
    let out = polybound_core::bound_report(&g, &opts).map_err(core_err(&a.common.file))?;
    let text = if a.common.json {
        polybound_core::stiffness::annotate_json(render::bound_json(&out), &g)
    } else {
        let mut t = render::bound_text(&g, &out);
        if let Some(l) = polybound_core::stiffness::knowledge_line(&g) {
            t.push_str(&l);
            t.push('\n');
        }
        t
    };
    crate::cmd::emit(&text);
    Ok(0)
}

/// The exact JSON report written piece by piece (`polybound_core::bound_stream`): memory
/// holds P̄'s distinct vertices once, not every piece's list. Same bytes as the in-memory
/// report. A closed pipe ends the output quietly, as [`crate::cmd::emit`] does.
fn stream_json(
    a: &BoundArgs,
    g: &polybound_model::Grasp<polybound_exact::Quadratic>,
    opts: &BoundOptions,
) -> Result<u8, String> {
    use polybound_core::bound_stream::{write_json, StreamError};
    use std::io::Write;
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::with_capacity(1 << 16, stdout.lock());
    let written = write_json(g, opts, &mut out).and_then(|()| out.flush().map_err(StreamError::Io));
    match written {
        Ok(()) => Ok(0),
        Err(StreamError::Core(e)) => Err(core_err(&a.common.file)(e)),
        Err(StreamError::Io(e)) if e.kind() == std::io::ErrorKind::BrokenPipe => {
            std::process::exit(0)
        }
        Err(StreamError::Io(e)) => Err(format!("polybound: cannot write the report: {e}")),
    }
}

/// `bound --summary` (counts and extremes, O(k) memory) and the size guard of the full
/// report.
mod summary {
    use super::BoundArgs;
    use crate::cmd::available_memory as available;
    use crate::cmd::core_err;
    use polybound_core::bound::chosen_wrenches;
    use polybound_core::{grasp_matrix, Engine};
    use polybound_exact::{OrderedField, Quadratic, Rational};
    use polybound_geometry::topes::tope_count;
    use polybound_geometry::{basic_solutions, GraspMatrix};
    use polybound_model::{coordinate_labels, Grasp};
    use std::collections::BTreeSet;

    /// Counts and per-coordinate extremes of P̄(w), exact strings.
    struct Summary {
        field: String,
        contacts: usize,
        rank: usize,
        kernel_dimension: usize,
        topes: usize,
        vertex_count: usize,
        min: Vec<String>,
        max: Vec<String>,
        min_norm_solution: Vec<String>,
        wrench: Vec<String>,
        wrench_choice: String,
    }

    /// The one wrench the summary is for, in the file's field; errors name their field.
    fn wrench(a: &BoundArgs, g: &Grasp<Quadratic>) -> Result<([Quadratic; 3], String), String> {
        let file = &a.common.file;
        if a.common.engine.engine() == Engine::Float {
            return Err(format!(
                "{}: --summary is exact: drop --engine float",
                file.display()
            ));
        }
        if polybound_core::stiffness::is_known(g) {
            return Err(format!(
                "{}: stiffness: --summary covers the unrestricted bound P̄; drop --summary for the stiffness-sharpened bound, or drop the file's stiffness knowledge",
                file.display()
            ));
        }
        let (ws, choice) = chosen_wrenches(g, a.wrench_vertex, false).map_err(core_err(file))?;
        Ok((ws[0].clone(), choice))
    }

    fn in_field<F: OrderedField>(
        g: &Grasp<Quadratic>,
        w: &[Quadratic; 3],
    ) -> (GraspMatrix<F>, [F; 3]) {
        let gf: Grasp<F> = g.convert().expect("values lie in the file's field");
        let wf = std::array::from_fn(|i| F::from_quadratic(&w[i]).expect("same field"));
        (grasp_matrix(&gf), wf)
    }

    /// The summary in any field from the basic solutions themselves: the route for files
    /// the integer path does not take (√d, rank 2, large entries), and the cross-check of it.
    fn generic<F: OrderedField>(gm: &GraspMatrix<F>, w: &[F; 3]) -> (usize, Vec<F>, Vec<F>) {
        let distinct: BTreeSet<Vec<F>> = basic_solutions(gm, w).into_iter().map(|b| b.y).collect();
        let n = gm.dim();
        let mut min = vec![None::<F>; n];
        let mut max = vec![None::<F>; n];
        for v in &distinct {
            for j in 0..n {
                if min[j].as_ref().is_none_or(|m| v[j] < *m) {
                    min[j] = Some(v[j].clone());
                }
                if max[j].as_ref().is_none_or(|m| v[j] > *m) {
                    max[j] = Some(v[j].clone());
                }
            }
        }
        let un = |v: Vec<Option<F>>| v.into_iter().map(|x| x.unwrap_or_else(F::zero)).collect();
        (distinct.len(), un(min), un(max))
    }

    fn build<F: OrderedField>(
        g: &Grasp<Quadratic>,
        w: &[Quadratic; 3],
        choice: String,
        fast: impl Fn(&GraspMatrix<F>, &[F; 3]) -> Option<(usize, Vec<F>, Vec<F>)>,
    ) -> Result<Summary, String> {
        let (gm, wf) = in_field::<F>(g, w);
        let Some(mn) = gm.min_norm_solution(&wf) else {
            return Err(
                "wrench: the contacts cannot balance this wrench (it is not in the range of Ḡ)"
                    .into(),
            );
        };
        let (vertex_count, min, max) = fast(&gm, &wf).unwrap_or_else(|| generic(&gm, &wf));
        let s = |v: &[F]| v.iter().map(|x| x.exact_string()).collect::<Vec<_>>();
        Ok(Summary {
            field: g.field_name(),
            contacts: g.contacts.len(),
            rank: gm.rank(),
            kernel_dimension: gm.dim() - gm.rank(),
            topes: tope_count(&gm),
            vertex_count,
            min: s(&min),
            max: s(&max),
            min_norm_solution: s(&mn),
            wrench: w.iter().map(|x| x.exact_string()).collect(),
            wrench_choice: choice,
        })
    }

    /// The summary by the stream (the kernel's filtered basis enumeration, every field):
    /// `None` only where it has no basis at all, and the generic route answers.
    fn streamed<F: OrderedField>(
        gm: &GraspMatrix<F>,
        w: &[F; 3],
    ) -> Option<(usize, Vec<F>, Vec<F>)> {
        let active = vec![true; gm.dim()];
        polybound_signoff::stream::summary(&gm.columns, &active, w)
            .ok()
            .map(|s| (s.vertex_count, s.min, s.max))
    }

    pub fn run(a: &BoundArgs, g: &Grasp<Quadratic>) -> Result<u8, String> {
        let file = &a.common.file;
        let (w, choice) = wrench(a, g)?;
        let s = match g.radicand {
            None => build::<Rational>(g, &w, choice, streamed::<Rational>),
            Some(_) => build::<Quadratic>(g, &w, choice, streamed::<Quadratic>),
        }
        .map_err(|e| format!("{}: {e}", file.display()))?;
        let labels = coordinate_labels(s.contacts);
        let text = if a.common.json {
            let v = polybound_model::summary::BoundSummary {
                summary: true,
                contacts: s.contacts,
                field: s.field.clone(),
                coordinates: labels,
                kernel_dimension: s.kernel_dimension,
                topes: s.topes,
                vertex_count: s.vertex_count,
                min: s.min.clone(),
                max: s.max.clone(),
                engine: "exact".into(),
                rank: s.rank,
                min_norm_solution: s.min_norm_solution.clone(),
                wrenches: vec![s.wrench.clone()],
                wrench_choice: s.wrench_choice.clone(),
            };
            let mut t = serde_json::to_string_pretty(&v).expect("summaries serialize");
            t.push('\n');
            t
        } else {
            let mut t = String::new();
            if let Some(n) = &g.name {
                t += &format!("{n}\n");
            }
            t += &format!(
                "polyhedral bound P̄ (exact, in {}), summary, wrench ({})\n",
                s.field,
                s.wrench.join(", ")
            );
            if s.wrench_choice != "the file's wrench" {
                t += &format!("  computed for {}\n", s.wrench_choice);
            }
            t += &format!(
                "  contacts {}, rank of Ḡ {}, kernel dimension m = {}\n",
                s.contacts, s.rank, s.kernel_dimension
            );
            t += &format!("  topes (orthants occupied by V): {}\n", s.topes);
            t += &format!("  vertices of P̄: {}\n", s.vertex_count);
            t += &format!("  -Ḡ†w = ({})\n", s.min_norm_solution.join(", "));
            t += "\n  coordinate  least over P̄  greatest over P̄\n";
            for ((l, lo), hi) in labels.iter().zip(&s.min).zip(&s.max) {
                t += &format!("  {l}  {lo}  {hi}\n");
            }
            t
        };
        crate::cmd::emit(&text);
        Ok(0)
    }

    /// Bytes the full report holds per vertex coordinate, at the least: the exact value
    /// (`Rational`: two `BigInt`s) in the bound, and three `String`s (the vertex list, its
    /// piece's list, the decimal rendering) in the report, each with at least one byte of
    /// text on the heap.
    pub const BYTES_PER_COORDINATE: u64 =
        (std::mem::size_of::<Rational>() + 3 * (std::mem::size_of::<String>() + 1)) as u64;
    /// The streamed JSON report holds each distinct vertex once, as exact values only.
    pub const BYTES_PER_COORDINATE_STREAMED: u64 = std::mem::size_of::<Rational>() as u64;

    /// What a report keeps in memory while it is written.
    #[derive(Clone, Copy, PartialEq, Eq)]
    pub enum Held {
        /// The streamed JSON report: the distinct vertices, once.
        VerticesOnce,
        /// The in-memory report (readable text, `--algorithm simplex`): every piece with
        /// its vertex list — counted here, at the least, as the vertices once.
        EveryPiece,
    }

    /// The in-memory report (readable text, `--algorithm simplex`) holds every piece's
    /// vertex list: Σ_pieces |vertices| entries of 2k values. Bounded by #topes × #bases
    /// (2 + 2k(2k − 1) topes, C(2k, 3) bases); where that bound does not fit, the entries
    /// are counted exactly by the lean route (`geometry::lean`, which holds the vertices
    /// once) before the report is built, so a report beyond memory exits 2 instead of being
    /// killed by the system (k = 30: > 24 GB).
    fn every_piece_guard(a: &BoundArgs, g: &Grasp<Quadratic>, limit: u64) -> Result<(), String> {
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
        let Ok((w, _)) = wrench(a, g) else {
            return Ok(()); // the full route reports the error itself
        };
        fn entries<F: OrderedField>(g: &Grasp<Quadratic>, w: &[Quadratic; 3]) -> Option<u64> {
            let (gm, wf) = in_field::<F>(g, w);
            polybound_geometry::lean::lean_bound(&gm, &wf)
                .ok()
                .map(|b| b.entry_count() as u64)
        }
        let count = match g.radicand {
            None => entries::<Rational>(g, &w),
            Some(_) => entries::<Quadratic>(g, &w),
        };
        let Some(count) = count else {
            return Ok(()); // unbalanced: the full route reports it
        };
        if need(count) <= limit {
            return Ok(());
        }
        let mib = |b: u64| b >> 20;
        Err(format!(
            "{}: contacts: the readable report would hold {count} vertex entries (every piece lists its vertices) with {n} coordinates each, at least {} MiB in memory ({count} × {n} × {BYTES_PER_COORDINATE} bytes), more than half of the {} MiB available; pass --json (written piece by piece) or --summary for counts and extremes",
            a.common.file.display(),
            mib(need(count)),
            mib(available()),
        ))
    }

    /// Refuses (exit 2) a full report that would not fit in memory, before building it:
    /// V vertices × 2k coordinates × [`BYTES_PER_COORDINATE`] is a lower bound on what the
    /// report holds, with V counted exactly by the streaming path (or bounded by C(2k, 3),
    /// the number of bases, where that path does not apply). The guard fires above half
    /// of the available memory.
    pub fn size_guard(a: &BoundArgs, g: &Grasp<Quadratic>, held: Held) -> Result<(), String> {
        vertices_guard(a, g, held)?;
        if held == Held::EveryPiece && !polybound_core::stiffness::is_known(g) {
            every_piece_guard(a, g, available() / 2)?;
        }
        Ok(())
    }

    /// The distinct vertices alone, at `held`'s bytes per value, must fit.
    fn vertices_guard(a: &BoundArgs, g: &Grasp<Quadratic>, held: Held) -> Result<(), String> {
        let n = 2 * g.contacts.len() as u64;
        let bases = n * n.saturating_sub(1) * n.saturating_sub(2) / 6;
        let limit = available() / 2;
        let per = match held {
            Held::VerticesOnce => BYTES_PER_COORDINATE_STREAMED,
            Held::EveryPiece => BYTES_PER_COORDINATE,
        };
        let need = |v: u64| v.saturating_mul(n).saturating_mul(per);
        if need(bases) <= limit || polybound_core::stiffness::is_known(g) {
            return Ok(());
        }
        let Ok((w, _)) = wrench(a, g) else {
            return Ok(()); // the full route reports the error itself
        };
        let counted = match g.radicand {
            None => {
                let (gm, wf) = in_field::<Rational>(g, &w);
                streamed(&gm, &wf).map(|s| s.0)
            }
            Some(_) => {
                let (gm, wf) = in_field::<Quadratic>(g, &w);
                streamed(&gm, &wf).map(|s| s.0)
            }
        };
        let (count, exact) = match counted {
            Some(c) => (c as u64, true),
            None => (bases, false),
        };
        if need(count) <= limit {
            return Ok(());
        }
        let mib = |b: u64| b >> 20;
        Err(format!(
            "{}: contacts: the full report would list {}{count} vertices of P̄ with {n} coordinates each, at least {} MiB in memory ({count} × {n} × {per} bytes), more than half of the {} MiB available; pass --summary for counts and extremes",
            a.common.file.display(),
            if exact { "" } else { "up to " },
            mib(need(count)),
            mib(available()),
        ))
    }
}
