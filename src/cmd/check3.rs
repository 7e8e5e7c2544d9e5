//! `polybound check FILE` for a three-dimensional file: the exact sign-off
//! (`polybound_core::spatial_check`) as JSON or text, `--summary`, `--certificate`
//! (`polybound_core::spatial_certificate`). Exit 0 pass, 1 fail, 2 for what cannot be
//! answered (docs/spatial.md, "`check`").

use super::check::CheckArgs;
use super::core_err;
use crate::render::check3::{summary_json, summary_text, text};
use polybound_core::route::Route;
use polybound_core::spatial_check::check_report3_streamed;
use polybound_exact::Quadratic;
use polybound_model::spatial::Grasp3;

pub fn run(a: &CheckArgs, g: &Grasp3<Quadratic>, route: Route) -> Result<u8, String> {
    let file = &a.common.file;
    // The float mirror (polybound_float::spatial) fills the same report, its values the
    // doubles' exact p/q text and `"engine": "float"`; not certified.
    let (r, stats) = match route {
        Route::Float => polybound_core::spatial_float::check_report3_float(g).map(|r| (r, None)),
        Route::Listed => polybound_core::spatial_check::check_report3_listed(g).map(|r| (r, None)),
        Route::Stream => check_report3_streamed(g, !a.summary),
    }
    .map_err(core_err(file))?;
    if let Some(path) = &a.certificate {
        let text =
            polybound_core::spatial_certificate::write_certificate3(g).map_err(core_err(file))?;
        crate::io::write_file(path, text.as_bytes())
            .map_err(|e| format!("{}: cannot write the certificate: {e}", path.display()))?;
    }
    match (a.summary, a.common.json) {
        (false, true) => crate::cmd::emit(&crate::cmd::report_json(&r)),
        (false, false) => crate::cmd::emit(&text(g, &r)),
        (true, true) => crate::cmd::emit(&crate::cmd::report_json(&summary_json(&r, stats))),
        (true, false) => crate::cmd::emit(&summary_text(g, &r)),
    }
    Ok(if r.verdict == "pass" { 0 } else { 1 })
}
