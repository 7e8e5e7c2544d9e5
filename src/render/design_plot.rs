//! The picture of a design's best layout (`design --plot`): the winner's grasp with its
//! optimal preload, drawn by `polybound-plot` as `plot` draws a grasp (grasp view and force
//! envelopes; 3-D adds the three axis projections), with every candidate site not chosen
//! in grey with its label (docs/design.md, "The picture").

use polybound_core::design_report::Winner;
use polybound_exact::Quadratic;
use polybound_model::design::Design;
use polybound_model::spatial::{parse_any, AnyGrasp};
use polybound_plot::spatial::{figure3, PlotOptions3};
use polybound_plot::{figure, Candidate, PlotOptions, View};

/// The SVG of the winner `layout` of `d`; `source` goes in the title.
pub fn svg(d: &Design, layout: &[usize], w: &Winner, source: &str) -> Result<String, String> {
    let sites: Vec<(Vec<Quadratic>, Vec<Quadratic>)> = match &d.grasp {
        AnyGrasp::Planar(all) => all
            .contacts
            .iter()
            .map(|c| (c.position.to_vec(), c.normal.to_vec()))
            .collect(),
        AnyGrasp::Spatial(all) => all
            .contacts
            .iter()
            .map(|c| (c.position.to_vec(), c.normal.to_vec()))
            .collect(),
    };
    let candidates: Vec<Candidate> = sites
        .into_iter()
        .enumerate()
        .filter(|(i, _)| !layout.contains(i))
        .map(|(i, (position, normal))| Candidate {
            position,
            normal,
            label: d.label(i),
        })
        .collect();
    let fail = |e: polybound_plot::PlotError| format!("--plot: {e}");
    match parse_any(&w.document).map_err(|e| format!("internal: the layout file: {e}"))? {
        AnyGrasp::Planar(g) => {
            let opts = PlotOptions {
                views: vec![View::Grasp, View::Envelopes],
                source: source.to_string(),
                candidates,
                ..PlotOptions::default()
            };
            Ok(figure(&g, &opts).map_err(fail)?.svg)
        }
        AnyGrasp::Spatial(g) => {
            let opts = PlotOptions3 {
                views: View::SPATIAL.to_vec(),
                source: source.to_string(),
                application_point: None,
                wrench_vertex: None,
                candidates,
            };
            Ok(figure3(&g, &opts).map_err(fail)?.svg)
        }
    }
}
