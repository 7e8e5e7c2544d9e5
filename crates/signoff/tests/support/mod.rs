//! Shared helpers for the sign-off tests: a seeded generator, numbers from text, and the
//! comparison of the streaming planar sign-off with the materialised route (every result,
//! and the preload synthesis' requirements).
#![allow(dead_code)]

use polybound_exact::{parse_number, OrderedField};
use polybound_signoff::planar::{fast_sign_off_with, FastOptions};
use polybound_signoff::synthesis::requirements;
use polybound_signoff::{sign_off, Setup};

pub struct Rng(pub u64);
impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    pub fn int(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next() % (hi - lo + 1) as u64) as i64
    }
}

pub fn num<F: OrderedField>(s: &str) -> F {
    F::from_quadratic(&parse_number(s).unwrap().value).unwrap()
}

/// Asserts that the stream and the materialised route agree on `s` in every result; returns
/// (fails, preloaded with a finite least scale, degenerate vertices present, bases the
/// stream's filter could not decide).
pub fn compare<F: OrderedField>(s: &Setup<F>, what: &str) -> (bool, bool, bool, u64) {
    let full = sign_off(s).expect("balanced");
    let opts = FastOptions {
        requirements: true,
        ..FastOptions::default()
    };
    let fast = fast_sign_off_with(s, opts)
        .expect("balanced")
        .expect("the stream applies");
    // What preload synthesis needs of the vertices, from the stream's least slacks
    // (measured from the force change alone, whatever the preload).
    assert_eq!(
        fast.requirements.as_deref(),
        Some(&requirements(&full.vertices, &s.friction)[..]),
        "{what}: synthesis requirements"
    );
    let f = &fast.signoff;
    assert_eq!(
        fast.vertex_count,
        full.vertices.len(),
        "{what}: vertex count"
    );
    // Named vertices are where the positions say.
    for (v, &ix) in f.vertices.iter().zip(&fast.index) {
        assert_eq!(v.y, full.vertices[ix].y, "{what}: named vertex at {ix}");
        assert_eq!(v.wrench_vertex, full.vertices[ix].wrench_vertex, "{what}");
    }
    let at = |i: usize| fast.index[i];
    for (c, (a, b)) in f.extremes.iter().zip(&full.extremes).enumerate() {
        assert_eq!(a.min_normal, b.min_normal, "{what}: contact {c} m");
        assert_eq!(
            at(a.min_normal_at),
            b.min_normal_at,
            "{what}: contact {c} m at"
        );
        assert_eq!(a.max_tangential, b.max_tangential, "{what}: contact {c} M");
        assert_eq!(
            at(a.max_tangential_at),
            b.max_tangential_at,
            "{what}: contact {c} M at"
        );
    }
    let same = |a: &Option<polybound_signoff::Violation<F>>,
                b: &Option<polybound_signoff::Violation<F>>| match (a, b) {
        (None, None) => true,
        (Some(a), Some(b)) => {
            at(a.vertex) == b.vertex
                && a.contact == b.contact
                && a.inequality == b.inequality
                && a.slack == b.slack
                && a.force == b.force
        }
        _ => false,
    };
    for (c, (a, b)) in f
        .evaluation
        .per_contact
        .iter()
        .zip(&full.evaluation.per_contact)
        .enumerate()
    {
        assert!(same(a, b), "{what}: contact {c} worst {a:?} vs {b:?}");
    }
    assert!(
        same(&f.evaluation.worst, &full.evaluation.worst),
        "{what}: worst"
    );
    assert_eq!(
        f.evaluation.violations, full.evaluation.violations,
        "{what}: violations"
    );
    assert_eq!(f.preload_scale, full.preload_scale, "{what}: preload scale");
    assert_eq!(f.lemma_5_1, full.lemma_5_1, "{what}: rule (18)");
    assert_eq!(
        f.stiffness_witness, full.stiffness_witness,
        "{what}: witness"
    );
    let degenerate = full
        .vertices
        .iter()
        .any(|v| v.y.iter().filter(|x| !x.is_zero()).count() < 3);
    (
        full.evaluation.worst.is_some(),
        s.preload.is_some()
            && full
                .preload_scale
                .as_ref()
                .is_some_and(|p| !p.least.is_zero()),
        degenerate,
        fast.stats.exact_solves,
    )
}
