//! The route table: which computation answers a request, decided here and nowhere else.
//! The commands ask [`Request::choose`] (sign-off: `check`, `check --batch`, `preload`'s
//! option check) or [`BoundRoute::choose`] (`bound`) and run what they return; the tests
//! below check every row.
//!
//! ## Sign-off
//!
//! | engine | `--route` | certificate | file | route |
//! |---|---|---|---|---|
//! | float | generic | any | any | error: generic is a route of the exact engine |
//! | float | auto | yes | any | error: a certificate needs the exact engine |
//! | exact | any | yes | planar, stiffness knowledge | error: certificates cover the unrestricted bound |
//! | float | auto | no | any | [`Route::Float`] |
//! | exact | generic | any | any | [`Route::Listed`] |
//! | exact | auto | yes | planar | [`Route::Listed`] (a certificate lists every vertex) |
//! | exact | auto | any | planar, stiffness knowledge | [`Route::Listed`] |
//! | exact | auto | any | otherwise | [`Route::Stream`] |
//!
//! A 3-D certificate is written by its own pass (`spatial_certificate`), so the 3-D report
//! itself still streams. [`Route::Stream`] falls back to the listed route inside the engine
//! where the stream has no basis at all (a grasp of rank < 2).
//!
//! ## `bound` (planar: [`BoundRoute::choose`])
//!
//! | request | route |
//! |---|---|
//! | `--summary` | [`BoundRoute::Summary`] (exact only: the float engine is refused there) |
//! | exact with `--algorithm basis` or float, one wrench, no stiffness knowledge | [`BoundRoute::Stream`] (text or `--json`) |
//! | otherwise | [`BoundRoute::InMemory`] (the report built, then rendered) |
//!
//! ## `bound` of a 3-D file ([`BoundRoute::choose3`]; its report is `core::spatial`'s)
//!
//! | request | route |
//! |---|---|
//! | float with `--summary` or `--algorithm simplex` | error: the mirror has the basis route's full report only |
//! | `--summary` | [`BoundRoute::Summary`] (`core::spatial::bound_summary3`) |
//! | `--algorithm basis` (either engine) | [`BoundRoute::Stream`] (`core::spatial_stream`) |
//! | `--algorithm simplex` | [`BoundRoute::InMemory`] (`core::spatial::bound_report3_with`) |
//!
//! (`--whole-set` is refused for 3-D files by the command before any route: the 3-D
//! bound is for one wrench.)

use crate::{BoundOptions, CoreError, Engine};
use polybound_exact::Quadratic;
use polybound_geometry::Algorithm;
use polybound_model::spatial::AnyGrasp;
use polybound_model::Grasp;

/// How `bound` computes a planar report.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BoundRoute {
    /// Counts and extremes in O(k) memory (`core::bound_summary`).
    Summary,
    /// The report (readable or JSON) written piece by piece, the vertices held once
    /// (`core::bound_stream`; either engine).
    Stream,
    /// The whole report in memory (`core::bound_report`): the exact engine's
    /// `--algorithm simplex`, `--whole-set`, stiffness knowledge.
    InMemory,
}

impl BoundRoute {
    pub fn choose(g: &Grasp<Quadratic>, opts: &BoundOptions, summary: bool) -> Self {
        if summary {
            BoundRoute::Summary
        } else if (opts.engine == Engine::Float || opts.algorithm == Algorithm::Basis)
            && !opts.whole_set
            && !crate::stiffness::is_known(g)
        {
            BoundRoute::Stream
        } else {
            BoundRoute::InMemory
        }
    }

    /// The route of `bound` for a three-dimensional file.
    pub fn choose3(engine: Engine, algorithm: Algorithm, summary: bool) -> Result<Self, CoreError> {
        if engine == Engine::Float && (summary || algorithm == Algorithm::Simplex) {
            return Err(CoreError::at(
                "",
                "--engine float: the float mirror gives the full report by basic solutions only: drop --summary / --algorithm simplex, or use --engine exact",
            ));
        }
        Ok(if summary {
            BoundRoute::Summary
        } else if algorithm == Algorithm::Basis {
            BoundRoute::Stream
        } else {
            BoundRoute::InMemory
        })
    }
}

/// How a sign-off report is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Route {
    /// The f64 mirror: fast, not certified (docs/signoff.md, "Float engine").
    Float,
    /// Exact, by the stream: the kernel's filtered basis enumeration, no vertex list
    /// (docs/kernel.md).
    Stream,
    /// Exact, every basic solution listed (the reference route).
    Listed,
}

/// What a command asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Request {
    pub engine: Engine,
    /// `--route generic`.
    pub generic: bool,
    /// `check --certificate`.
    pub certificate: bool,
}

impl Request {
    /// The conflicts of the options alone, before any file is read.
    pub fn validate(&self) -> Result<(), CoreError> {
        if self.engine == Engine::Float && self.generic {
            return Err(CoreError::at(
                "",
                "--route generic is a route of the exact engine: drop --engine float",
            ));
        }
        Ok(())
    }

    /// The route for a file (errors name their field; [`Request::validate`] first).
    pub fn choose(&self, g: &AnyGrasp) -> Result<Route, CoreError> {
        self.validate()?;
        // For a planar file with stiffness knowledge, the field that gives it.
        let (planar, stiffness) = match g {
            AnyGrasp::Planar(g) if g.stiffness_ratio.is_some() => (true, Some("stiffness_ratio")),
            AnyGrasp::Planar(g) if crate::stiffness::is_known(g) => (true, Some("stiffness")),
            AnyGrasp::Planar(_) => (true, None),
            AnyGrasp::Spatial(_) => (false, None),
        };
        if let (true, Some(field)) = (self.certificate, stiffness) {
            return Err(CoreError::at(
                field,
                "--certificate covers the unrestricted bound only (a certificate lists basic solutions, which the stiffness-sharpened bound does not have): drop --certificate, or drop the file's stiffness knowledge",
            ));
        }
        if self.engine == Engine::Float && self.certificate {
            return Err(CoreError::at(
                "",
                "--certificate needs --engine exact: a certificate is an exact proof, and f64 arithmetic certifies nothing (drop --engine float)",
            ));
        }
        Ok(if self.engine == Engine::Float {
            Route::Float
        } else if self.generic || (planar && (self.certificate || stiffness.is_some())) {
            Route::Listed
        } else {
            Route::Stream
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use polybound_model::spatial::parse_any;

    fn planar(text: &str) -> Grasp<Quadratic> {
        match parse_any(text).unwrap() {
            AnyGrasp::Planar(g) => g,
            AnyGrasp::Spatial(_) => unreachable!(),
        }
    }

    fn bound_opts(engine: Engine, algorithm: Algorithm, whole_set: bool) -> BoundOptions {
        BoundOptions {
            engine,
            algorithm,
            wrench_vertex: None,
            whole_set,
        }
    }

    #[test]
    fn bound_summary_is_its_own_route_whatever_else_is_asked() {
        for g in [planar(PLANAR), planar(STIFF)] {
            for engine in [Engine::Exact, Engine::Float] {
                let o = bound_opts(engine, Algorithm::Simplex, false);
                assert_eq!(BoundRoute::choose(&g, &o, true), BoundRoute::Summary);
            }
        }
    }

    #[test]
    fn bound_streams_exact_basis_or_float_single_wrench_unrestricted() {
        let g = planar(PLANAR);
        let streamed = [
            bound_opts(Engine::Exact, Algorithm::Basis, false),
            // The float engine has one route (it ignores --algorithm).
            bound_opts(Engine::Float, Algorithm::Basis, false),
            bound_opts(Engine::Float, Algorithm::Simplex, false),
        ];
        for o in &streamed {
            assert_eq!(BoundRoute::choose(&g, o, false), BoundRoute::Stream);
        }
        // The exact simplex route, the whole set (either engine), stiffness knowledge:
        // each keeps the report in memory.
        for o in [
            bound_opts(Engine::Exact, Algorithm::Simplex, false),
            bound_opts(Engine::Exact, Algorithm::Basis, true),
            bound_opts(Engine::Float, Algorithm::Basis, true),
        ] {
            assert_eq!(BoundRoute::choose(&g, &o, false), BoundRoute::InMemory);
        }
        let stiff = planar(STIFF);
        for o in &streamed {
            assert_eq!(BoundRoute::choose(&stiff, o, false), BoundRoute::InMemory);
        }
    }

    /// Every row of the 3-D `bound` table.
    #[test]
    fn bound_of_a_3d_file_routes_by_its_table() {
        use Algorithm::{Basis, Simplex};
        for summary in [false, true] {
            for algorithm in [Basis, Simplex] {
                let float = BoundRoute::choose3(Engine::Float, algorithm, summary);
                let exact = BoundRoute::choose3(Engine::Exact, algorithm, summary);
                let expect = match (summary, algorithm) {
                    (true, _) => BoundRoute::Summary,
                    (false, Basis) => BoundRoute::Stream,
                    (false, Simplex) => BoundRoute::InMemory,
                };
                assert_eq!(exact.unwrap(), expect);
                match (summary, algorithm) {
                    (false, Basis) => assert_eq!(float.unwrap(), BoundRoute::Stream),
                    _ => assert!(float
                        .unwrap_err()
                        .to_string()
                        .contains("basic solutions only")),
                }
            }
        }
    }

    const PLANAR: &str = r#"{"contacts": [
        {"position": [1, 0], "normal": [-1, 0]}, {"position": [-1, 0], "normal": [1, 0]},
        {"position": [0, 1], "normal": [0, -1]}], "wrench": [0, -1, 0], "friction": "1/2"}"#;
    const STIFF: &str = r#"{"contacts": [
        {"position": [1, 0], "normal": [-1, 0]}, {"position": [-1, 0], "normal": [1, 0]},
        {"position": [0, 1], "normal": [0, -1]}], "wrench": [0, -1, 0], "friction": "1/2",
        "stiffness_ratio": 10}"#;
    const SPATIAL: &str = r#"{"dimension": 3, "contacts": [
        {"position": [1, 0, 0], "normal": [-1, 0, 0]}, {"position": [-1, 0, 0], "normal": [1, 0, 0]},
        {"position": [0, 1, 0], "normal": [0, -1, 0]}, {"position": [0, -1, 0], "normal": [0, 1, 0]},
        {"position": [0, 0, 1], "normal": [0, 0, -1]}, {"position": [0, 0, -1], "normal": [0, 0, 1]}],
        "wrench": [0, 0, -1, 0, 0, 0], "friction": "1/2"}"#;

    fn req(engine: Engine, generic: bool, certificate: bool) -> Request {
        Request {
            engine,
            generic,
            certificate,
        }
    }

    fn route(text: &str, r: Request) -> Result<Route, String> {
        let g = parse_any(text).unwrap();
        r.choose(&g).map_err(|e| e.to_string())
    }

    use Engine::{Exact, Float};

    #[test]
    fn float_with_generic_is_refused_before_any_file() {
        let e = req(Float, true, false).validate().unwrap_err().to_string();
        assert!(
            e.starts_with("--route generic is a route of the exact engine"),
            "{e}"
        );
        for text in [PLANAR, STIFF, SPATIAL] {
            for cert in [false, true] {
                let e = route(text, req(Float, true, cert)).unwrap_err();
                assert!(e.starts_with("--route generic"), "{e}");
            }
        }
    }

    #[test]
    fn float_with_a_certificate_is_refused() {
        for text in [PLANAR, SPATIAL] {
            let e = route(text, req(Float, false, true)).unwrap_err();
            assert!(e.starts_with("--certificate needs --engine exact"), "{e}");
        }
    }

    #[test]
    fn a_certificate_with_stiffness_knowledge_is_refused_naming_the_field() {
        for engine in [Exact, Float] {
            let e = route(STIFF, req(engine, false, true)).unwrap_err();
            assert!(
                e.starts_with("stiffness_ratio: --certificate covers"),
                "{e}"
            );
        }
    }

    #[test]
    fn float_without_a_certificate_is_the_float_route() {
        for text in [PLANAR, STIFF, SPATIAL] {
            assert_eq!(route(text, req(Float, false, false)), Ok(Route::Float));
        }
    }

    #[test]
    fn generic_is_the_listed_route_everywhere() {
        for text in [PLANAR, STIFF, SPATIAL] {
            assert_eq!(route(text, req(Exact, true, false)), Ok(Route::Listed));
        }
        for text in [PLANAR, SPATIAL] {
            assert_eq!(route(text, req(Exact, true, true)), Ok(Route::Listed));
        }
    }

    #[test]
    fn a_planar_certificate_or_stiffness_knowledge_lists_the_vertices() {
        assert_eq!(route(PLANAR, req(Exact, false, true)), Ok(Route::Listed));
        assert_eq!(route(STIFF, req(Exact, false, false)), Ok(Route::Listed));
    }

    #[test]
    fn everything_else_streams() {
        assert_eq!(route(PLANAR, req(Exact, false, false)), Ok(Route::Stream));
        assert_eq!(route(SPATIAL, req(Exact, false, false)), Ok(Route::Stream));
        // A 3-D certificate is written by its own pass; the report streams.
        assert_eq!(route(SPATIAL, req(Exact, false, true)), Ok(Route::Stream));
    }
}
