//! Times the 3-D stream on a grasp file (temporary measurement tool).
use polybound_core::spatial_check::setup3;
use polybound_exact::Rational;
use polybound_model::spatial::{parse_any, AnyGrasp};
use std::time::Instant;

fn main() {
    let path = std::env::args().nth(1).unwrap();
    let materialised = std::env::args().nth(2).is_some();
    let text = std::fs::read_to_string(&path).unwrap();
    let AnyGrasp::Spatial(g) = parse_any(&text).unwrap() else {
        panic!("planar")
    };
    let gq = g.convert::<Rational>().unwrap();
    let s = setup3(&gq).unwrap();
    let t = Instant::now();
    let r = polybound_signoff::spatial::stream::stream_sign_off3(&s, false)
        .unwrap()
        .unwrap();
    let el = t.elapsed();
    println!(
        "{path}: stream {el:?}: {} vertices, pass {}, stats {:?}",
        r.vertex_count,
        r.signoff.passes(),
        r.stats
    );
    if materialised {
        let t = Instant::now();
        let m = polybound_signoff::spatial::evaluate::sign_off3(&s).unwrap();
        println!(
            "  materialised {:?}: {} vertices",
            t.elapsed(),
            m.vertices.len()
        );
    }
}
