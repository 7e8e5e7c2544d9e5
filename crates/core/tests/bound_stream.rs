//! The streamed `bound --json` report is byte for byte the in-memory one, on every planar
//! fixture and on random grasps (rational and in Q(√2)), including wrench sets (nominal
//! wrench and chosen vertices) and unbalanced wrenches (the same error), for the exact engine
//! and for the float engine (whose in-memory text is the CLI's: `float_json` and a newline).

use polybound_core::bound_stream::{streams, write_json, StreamError};
use polybound_core::floats::float_json;
use polybound_core::stiffness::with_knowledge;
use polybound_core::{bound_report, BoundOptions, BoundOutput, Engine};
use polybound_exact::Quadratic;
use polybound_model::{parse_grasp, Grasp};
use proptest::prelude::*;
use std::path::Path;

fn in_memory(g: &Grasp<Quadratic>, opts: &BoundOptions) -> Result<String, String> {
    match bound_report(g, opts).map_err(|e| e.to_string())? {
        BoundOutput::Exact(e) => {
            let mut s = serde_json::to_string_pretty(&e.report).unwrap();
            s.push('\n');
            Ok(s)
        }
        BoundOutput::Float(r) => {
            let mut s = float_json(&with_knowledge(&r, g));
            s.push('\n');
            Ok(s)
        }
    }
}

fn streamed(g: &Grasp<Quadratic>, opts: &BoundOptions) -> Result<String, String> {
    let mut out = Vec::new();
    match write_json(g, opts, &mut out) {
        Ok(()) => Ok(String::from_utf8(out).unwrap()),
        Err(StreamError::Core(e)) => Err(e.to_string()),
        Err(StreamError::Io(e)) => panic!("writing to memory failed: {e}"),
    }
}

fn fixtures(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            fixtures(&p, out);
        } else if p.extension().is_some_and(|x| x == "json") {
            out.push(p);
        }
    }
}

#[test]
fn streamed_report_equals_the_in_memory_one_on_every_fixture() {
    let mut files = Vec::new();
    fixtures(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures"),
        &mut files,
    );
    let mut compared = 0;
    for f in &files {
        let g = parse_grasp(&std::fs::read_to_string(f).unwrap()).unwrap();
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
                assert_eq!(
                    streamed(&g, &opts),
                    in_memory(&g, &opts),
                    "{} {engine:?}",
                    f.display()
                );
                compared += 1;
            }
        }
    }
    // every fixture without stiffness knowledge takes the streamed path, on both engines
    assert!(compared >= 24, "only {compared} reports compared");
}

#[allow(clippy::type_complexity)] // (position, normal) pairs
fn grasp_text(cs: &[((i64, i64), (i64, i64))], w: (i64, i64, i64), sqrt2: bool) -> String {
    let contacts: Vec<String> = cs
        .iter()
        .map(|((x, y), (nx, ny))| {
            let (nx, ny) = if *nx == 0 && *ny == 0 {
                (1, 0)
            } else {
                (*nx, *ny)
            };
            let nx = if sqrt2 {
                format!("\"{nx}*sqrt(2)\"")
            } else {
                format!("\"{nx}\"")
            };
            format!(r#"{{"position": ["{x}", "{y}"], "normal": [{nx}, "{ny}"]}}"#)
        })
        .collect();
    format!(
        r#"{{"contacts": [{}], "wrench": ["{}", "{}", "{}"]}}"#,
        contacts.join(", "),
        w.0,
        w.1,
        w.2
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(60))]
    #[test]
    fn streamed_report_equals_the_in_memory_one_on_random_grasps(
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
