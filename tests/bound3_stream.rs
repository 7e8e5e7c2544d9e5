//! The streamed `bound` report of a three-dimensional file (`core::spatial_stream`: JSON by
//! `write_json3`, readable text by `render::bound3::write_text3`) is byte for byte the
//! in-memory one (`core::spatial::bound_report3_with`, `core::spatial_float::
//! bound_report3_float`, rendered as the command rendered them), on every 3-D fixture (each
//! wrench choice, both engines), on the generated sphere grasps of the benchmarks (integer
//! and 4-decimal CAD coordinates) and on random small grasps with frictionless contacts;
//! input errors are the same on both.

use crate::support;
use polybound::render::bound3::{as_text, text_report, write_text3};
use polybound::render::report_json;
use polybound_core::spatial::{bound_report3_with, BoundOptions3};
use polybound_core::spatial_float::bound_report3_float;
use polybound_core::spatial_stream::{lean_report3, write_json3};
use polybound_core::Engine;
use polybound_exact::Quadratic;
use polybound_model::spatial::{parse_grasp3, Grasp3};
use proptest::prelude::*;

/// (JSON, text) of the in-memory report, or its error.
fn in_memory(
    g: &Grasp3<Quadratic>,
    vertex: Option<usize>,
    engine: Engine,
) -> Result<(String, String), String> {
    match engine {
        Engine::Exact => {
            let opts = BoundOptions3 {
                wrench_vertex: vertex,
                ..BoundOptions3::default()
            };
            let r = bound_report3_with(g, &opts).map_err(|e| e.to_string())?;
            Ok((report_json(&r), text_report(g, &r)))
        }
        Engine::Float => {
            let r = bound_report3_float(g, vertex).map_err(|e| e.to_string())?;
            Ok((report_json(&r), text_report(g, &as_text(r))))
        }
    }
}

/// (JSON, text) of the streamed report, or its error (the same from both writers).
fn streamed(
    g: &Grasp3<Quadratic>,
    vertex: Option<usize>,
    engine: Engine,
) -> Result<(String, String), String> {
    let mut json = Vec::new();
    let written = write_json3(g, vertex, engine, &mut json);
    let lean = lean_report3(g, vertex, engine, true).map_err(|e| e.to_string());
    let lean = match (written, lean) {
        (Ok(()), Ok(lean)) => lean,
        (Err(polybound_core::bound_stream::StreamError::Core(a)), Err(b)) => {
            assert_eq!(a.to_string(), b, "the two writers fail alike");
            return Err(b);
        }
        (a, b) => panic!("one writer failed: {:?} / {:?}", a.is_ok(), b.is_ok()),
    };
    let mut text = Vec::new();
    write_text3(g, &lean, &mut text).expect("writing to memory");
    let utf8 = |b: Vec<u8>| String::from_utf8(b).expect("UTF-8");
    Ok((utf8(json), utf8(text)))
}

fn same_both_ways(g: &Grasp3<Quadratic>, vertex: Option<usize>, what: &str) -> usize {
    let mut compared = 0;
    for engine in [Engine::Exact, Engine::Float] {
        let (s, m) = (streamed(g, vertex, engine), in_memory(g, vertex, engine));
        assert_eq!(s, m, "{what} {engine:?} {vertex:?}");
        compared += usize::from(s.is_ok());
    }
    compared
}

#[test]
fn streamed_reports_equal_the_in_memory_ones_on_every_3d_fixture() {
    let mut compared = 0;
    for f in &support::json_files(&support::root().join("fixtures3d")) {
        let g = parse_grasp3(&std::fs::read_to_string(f).unwrap()).unwrap();
        let n = g.wrench.vertices().len();
        let vertices = (1..=n.min(3)).map(Some).filter(|_| n > 1);
        for vertex in std::iter::once(None).chain(vertices) {
            compared += same_both_ways(&g, vertex, &f.display().to_string());
        }
    }
    // four fixtures and four sign-off fixtures (one with a wrench box), both engines
    assert!(compared >= 16, "only {compared} reports compared");
}

#[test]
fn streamed_reports_equal_the_in_memory_ones_on_generated_spheres() {
    for cad in [false, true] {
        for k in [4, 5] {
            let v = polybound_crosscheck::families::sphere(k, 1, cad);
            let g = parse_grasp3(&v.to_string()).unwrap();
            assert_eq!(
                same_both_ways(&g, None, &format!("sphere k = {k} cad {cad}")),
                2
            );
        }
    }
}

/// A contact as (position, normal, frictionless); a zero normal becomes (0, 0, 1).
type Contact = ([i64; 3], [i64; 3], bool);

fn grasp_text(cs: &[Contact], f: [i64; 3]) -> String {
    let list = |v: &[i64; 3]| format!("[\"{}\", \"{}\", \"{}\"]", v[0], v[1], v[2]);
    let contact = |(p, n, frictionless): &Contact| {
        let n = if n.iter().all(|&x| x == 0) {
            [0, 0, 1]
        } else {
            *n
        };
        let friction = if *frictionless {
            ", \"frictionless\": true"
        } else {
            ""
        };
        format!(
            "{{\"position\": {}, \"normal\": {}{friction}}}",
            list(p),
            list(&n)
        )
    };
    let contacts: Vec<String> = cs.iter().map(contact).collect();
    format!(
        "{{\"dimension\": 3, \"contacts\": [{}], \"force\": {}, \"at\": [\"0\", \"0\", \"0\"], \"friction\": \"1/2\"}}",
        contacts.join(", "),
        list(&f)
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    #[test]
    fn streamed_reports_equal_the_in_memory_ones_on_random_grasps(
        cs in prop::collection::vec(
            (prop::array::uniform3(-2i64..=2), prop::array::uniform3(-1i64..=1), prop::bool::weighted(0.2)),
            2..=4,
        ),
        f in prop::array::uniform3(-1i64..=1),
    ) {
        // Files the reader refuses (a repeated contact, say) are not this test's business;
        // unbalanced loads and rank deficits are, and must fail alike.
        let Ok(g) = parse_grasp3(&grasp_text(&cs, f)) else {
            return Ok(());
        };
        same_both_ways(&g, None, "random");
    }
}
