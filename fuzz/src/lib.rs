//! The bodies of polybound's fuzz targets, one function per target.
//!
//! `fuzz_targets/*.rs` hand libFuzzer's bytes to these functions; `tests/fuzz_corpus.rs`
//! includes this file as a module and feeds them every committed corpus file on stable, so
//! CI replays the corpus without nightly or cargo-fuzz. This file therefore uses only crates
//! the root package depends on (no `libfuzzer_sys`).
//!
//! Each function panics exactly when polybound misbehaves: a panic inside polybound, or a
//! broken oracle —
//! - `parse_number`: what polybound prints for a value reads back to the same value;
//! - `parse_grasp`: every error names a field or a position and is one line;
//! - `bound`: the two routes (`basis`, `simplex`) give identical reports, the float mirror
//!   does not panic;
//! - `check`: the certificate of every sign-off verifies, with the same verdict (files without
//!   stiffness knowledge, as `check --certificate` requires); `preload`'s optimal preload
//!   passes;
//! - `verify`: any text, in particular a mutated certificate, gives a verdict or an error.
//!
//! Inputs larger than the caps below are valid but slow to run thousands of times a second;
//! the limits themselves are tested in `tests/errors.rs`.

use polybound_core::{
    bound_report, check_report, preload_report, BoundOptions, BoundOutput, CheckOptions, Engine,
    PreloadOptions,
};
use polybound_exact::{approx_decimal, parse_number as parse};
use polybound_geometry::Algorithm;
use polybound_model::{parse_grasp as parse_file, Grasp};

/// Most contacts a fuzzed grasp may have (C(2k, 3) bases per wrench).
pub const MAX_FUZZ_CONTACTS: usize = 5;
/// Most wrench vertices a fuzzed grasp may have.
pub const MAX_FUZZ_WRENCH_VERTICES: usize = 4;

fn text(data: &[u8]) -> Option<&str> {
    std::str::from_utf8(data).ok()
}

/// The number grammar: no panic, and the printed value reads back exactly.
pub fn parse_number(data: &[u8]) {
    let Some(t) = text(data) else { return };
    let Ok(p) = parse(t) else { return };
    let printed = p.value.to_string();
    match polybound_exact::parse_value(&printed) {
        Ok(back) => assert_eq!(
            back.value, p.value,
            "{t:?} prints as {printed:?}, which reads back differently"
        ),
        Err(e) => panic!("{t:?} prints as {printed:?}, which does not read back: {e}"),
    }
    let _ = approx_decimal(&p.value, 6);
}

/// A grasp file: no panic; errors are one line and say where.
pub fn parse_grasp(data: &[u8]) {
    let Some(t) = text(data) else { return };
    if let Err(e) = parse_file(t) {
        let m = e.to_string();
        assert!(!m.is_empty() && !m.contains('\n'), "error message {m:?}");
    }
}

/// A grasp small enough to compute with thousands of times a second.
fn small_grasp(data: &[u8]) -> Option<(Grasp<polybound_exact::Quadratic>, &str)> {
    let t = text(data)?;
    let g = parse_file(t).ok()?;
    (g.contacts.len() <= MAX_FUZZ_CONTACTS && g.wrench.vertices().len() <= MAX_FUZZ_WRENCH_VERTICES)
        .then_some((g, t))
}

fn exact_json(o: &BoundOutput) -> String {
    match o {
        BoundOutput::Exact(e) => serde_json::to_string(&e.report).expect("reports serialize"),
        BoundOutput::Float(r) => serde_json::to_string(r).expect("reports serialize"),
    }
}

/// `bound` at every wrench vertex by both routes, and by the float mirror.
pub fn bound(data: &[u8]) {
    let Some((g, _)) = small_grasp(data) else {
        return;
    };
    let n = g.wrench.vertices().len();
    // each vertex of the wrench set, then (for a set) the whole set
    let choices = (1..=n)
        .map(|v| (Some(v), false))
        .chain((n > 1).then_some((None, true)));
    for (wrench_vertex, whole_set) in choices {
        let opts = |engine, algorithm| BoundOptions {
            engine,
            algorithm,
            wrench_vertex,
            whole_set,
        };
        let basis = bound_report(&g, &opts(Engine::Exact, Algorithm::Basis));
        let simplex = bound_report(&g, &opts(Engine::Exact, Algorithm::Simplex));
        let at = format!("wrench vertex {wrench_vertex:?}, whole set {whole_set}");
        match (&basis, &simplex) {
            (Ok(a), Ok(b)) => {
                assert_eq!(exact_json(a), exact_json(b), "the routes disagree at {at}")
            }
            (Err(a), Err(b)) => assert_eq!(a, b, "the routes fail differently at {at}"),
            _ => panic!("one route fails, the other not, at {at}: {basis:?} / {simplex:?}"),
        }
        if let Ok(f) = bound_report(&g, &opts(Engine::Float, Algorithm::Basis)) {
            let _ = exact_json(&f);
        }
    }
}

/// `check`, its certificate through `verify`, and `preload`.
pub fn check(data: &[u8]) {
    let Some((g, t)) = small_grasp(data) else {
        return;
    };
    let report = check_report(&g, &CheckOptions::default());
    // A certificate lists basic solutions of the unrestricted bound; with the file's stiffness
    // knowledge the sign-off is over the sharpened bound, and `check --certificate` refuses.
    let certified = !polybound_core::stiffness::is_known(&g);
    if let (Ok(out), true) = (report, certified) {
        let mut cert = out.certificate.clone();
        cert.input = polybound_model::json::parse_json(t).expect("the file parsed once");
        let cert_text = serde_json::to_string_pretty(&cert).expect("certificates serialize");
        match polybound_verify::verify(&cert_text) {
            Ok(polybound_verify::Verdict::Valid(s)) => {
                assert_eq!(
                    s.verdict, out.report.verdict,
                    "verify re-derives another verdict"
                )
            }
            other => {
                panic!("the certificate of a sign-off does not verify: {other:?}\n{cert_text}")
            }
        }
    }
    if let Ok(p) = preload_report(&g, &PreloadOptions::default()) {
        assert_ne!(
            p.optimal_passes,
            Some(false),
            "the synthesised preload fails the sign-off"
        );
    }
}

/// `verify` on any text: a verdict or an error, never a panic.
pub fn verify(data: &[u8]) {
    let Some(t) = text(data) else { return };
    // The embedded grasp decides the work (every basis is re-solved): keep it small.
    if let Ok(v) = serde_json::from_str::<serde_json::Value>(t) {
        let k = v["input"]["contacts"].as_array().map_or(0, Vec::len);
        let r = v["input"]["wrenches"].as_array().map_or(0, Vec::len);
        if k > MAX_FUZZ_CONTACTS || r > MAX_FUZZ_WRENCH_VERTICES {
            return;
        }
    }
    let _ = polybound_verify::verify(t);
}
