//! The streamed readable `bound` report (`render::write_bound_text` from
//! `core::bound_stream::lean_report`) is byte for byte the in-memory one
//! (`render::bound_text` of `core::bound_report`), on every planar fixture the stream
//! takes (each wrench choice, both engines) and on random grasps in Q and Q(√2); input
//! errors are the same on both.

use crate::support;
use polybound::render::{bound_text, write_bound_text};
use polybound_core::bound_stream::{lean_report, streams};
use polybound_core::{bound_report, BoundOptions, Engine};
use polybound_exact::Quadratic;
use polybound_model::{parse_grasp, Grasp};
use proptest::prelude::*;

fn in_memory(g: &Grasp<Quadratic>, opts: &BoundOptions) -> Result<String, String> {
    let out = bound_report(g, opts).map_err(|e| e.to_string())?;
    Ok(bound_text(g, &out))
}

fn streamed(g: &Grasp<Quadratic>, opts: &BoundOptions) -> Result<String, String> {
    let lean = lean_report(g, opts, true).map_err(|e| e.to_string())?;
    let mut out = Vec::new();
    write_bound_text(g, &lean, &mut out).expect("writing to memory");
    Ok(String::from_utf8(out).expect("UTF-8"))
}

#[test]
fn streamed_text_equals_the_in_memory_text_on_every_fixture() {
    let mut compared = 0;
    for f in &support::json_files(&support::root().join("fixtures")) {
        // 3-D files have their own report; files the planar parser refuses are not ours.
        let Ok(g) = parse_grasp(&std::fs::read_to_string(f).unwrap()) else {
            continue;
        };
        let n = g.wrench.vertices().len();
        let vertices = (1..=n.min(3)).map(Some).filter(|_| n > 1);
        for wrench_vertex in std::iter::once(None).chain(vertices) {
            for engine in [Engine::Exact, Engine::Float] {
                let opts = BoundOptions {
                    engine,
                    wrench_vertex,
                    ..BoundOptions::default()
                };
                if !streams(&g, &opts) {
                    continue;
                }
                let (s, m) = (streamed(&g, &opts), in_memory(&g, &opts));
                assert_eq!(s, m, "{} {engine:?} {wrench_vertex:?}", f.display());
                compared += 1;
            }
        }
    }
    // every fixture without stiffness knowledge takes the streamed path, on both engines
    assert!(compared >= 24, "only {compared} reports compared");
}

/// A contact as ((x, y), (nx, ny)); a zero normal becomes (1, 0).
type Contact = ((i64, i64), (i64, i64));

fn grasp_text(cs: &[Contact], w: (i64, i64, i64), sqrt2: bool) -> String {
    let contact = |&((x, y), (nx, ny)): &Contact| {
        let (nx, ny) = if nx == 0 && ny == 0 { (1, 0) } else { (nx, ny) };
        let nx = match sqrt2 {
            true => format!("\"{nx}*sqrt(2)\""),
            false => format!("\"{nx}\""),
        };
        format!(r#"{{"position": ["{x}", "{y}"], "normal": [{nx}, "{ny}"]}}"#)
    };
    let contacts: Vec<String> = cs.iter().map(contact).collect();
    format!(
        r#"{{"name": "random", "contacts": [{}], "wrench": ["{}", "{}", "{}"]}}"#,
        contacts.join(", "),
        w.0,
        w.1,
        w.2
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]
    #[test]
    fn streamed_text_equals_the_in_memory_text_on_random_grasps(
        cs in prop::collection::vec(((-2i64..=2, -2i64..=2), (-2i64..=2, -2i64..=2)), 2..=4),
        w in (-2i64..=2, -2i64..=2, -2i64..=2),
        sqrt2 in any::<bool>(),
    ) {
        let g = parse_grasp(&grasp_text(&cs, w, sqrt2)).unwrap();
        for engine in [Engine::Exact, Engine::Float] {
            let opts = BoundOptions { engine, ..BoundOptions::default() };
            prop_assert!(streams(&g, &opts));
            prop_assert_eq!(streamed(&g, &opts), in_memory(&g, &opts), "{:?}", engine);
        }
    }
}
