//! `polybound verify CERT`: re-checks a certificate written by `check --certificate`, with
//! the independent code path of `polybound-verify`. Exit 0 valid, 1 invalid, 2 unreadable.

use super::EngineArg;
use polybound_verify::{verify, Verdict};
use std::path::PathBuf;

/// The arguments of every command (`Common`), with the file being a certificate.
#[derive(clap::Args, Debug)]
pub struct VerifyArgs {
    #[command(flatten)]
    pub common: CertificateArgs,
}

#[derive(clap::Args, Debug)]
pub struct CertificateArgs {
    /// The certificate written by `check --certificate` (JSON, see docs/certificate.md).
    pub file: PathBuf,
    /// Print the machine report (JSON) on stdout instead of the readable one.
    #[arg(long)]
    pub json: bool,
    /// Which engine computes the report.
    #[arg(long, value_enum, default_value_t = EngineArg::Exact)]
    pub engine: EngineArg,
}

pub fn run(a: VerifyArgs) -> Result<u8, String> {
    let path = &a.common.file;
    if matches!(a.common.engine, EngineArg::Float) {
        return Err(format!(
            "{}: verify re-checks certificates exactly; --engine float does not apply",
            path.display()
        ));
    }
    super::refuse_beyond(path, super::MAX_CERTIFICATE_BYTES, "a certificate")?;
    let text = crate::io::read_to_string(path)
        .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    // A three-dimensional certificate (`"dimension": 3`, docs/spatial.md) goes to the
    // verifier's own 3-D re-check; every other text takes the planar path unchanged.
    let spatial = polybound_verify::spatial::is_spatial(&text);
    let verdict = if spatial {
        polybound_verify::spatial::verify3(&text)
    } else {
        verify(&text)
    }
    .map_err(|e| format!("{}: {e}", path.display()))?;
    let (valid, reason) = match &verdict {
        Verdict::Valid(_) => (true, None),
        Verdict::Invalid(r) => (false, Some(r.clone())),
    };
    if a.common.json {
        let v = polybound_model::summary::VerifyReport {
            valid,
            reason,
            derived: match &verdict {
                Verdict::Valid(s) => Some(polybound_model::summary::VerifyDerived {
                    verdict: s.verdict.clone(),
                    min_preload_scale: s.min_preload_scale.clone(),
                    contacts: s.contacts,
                    wrench_vertices: s.wrench_vertices,
                    vertices: s.vertices,
                    bases_solved: s.bases,
                }),
                Verdict::Invalid(_) => None,
            },
        };
        let mut out = serde_json::to_string_pretty(&v).expect("serializes");
        out.push('\n');
        crate::cmd::emit(&out);
    } else {
        match &verdict {
            Verdict::Valid(s) => crate::cmd::emitln(&format!(
                "{}: valid certificate: verdict {}, {} vertices at {} wrench vertex(es) re-solved from their bases, completeness proved by solving all {} nonsingular bases; {}",
                path.display(),
                s.verdict,
                s.vertices,
                s.wrench_vertices,
                s.bases,
                if spatial {
                    // A 3-D certificate carries no least preload scale (docs/spatial.md).
                    "extremes and verdict re-derived (three-dimensional)".to_string()
                } else {
                    format!(
                        "extremes, verdict and min_preload_scale ({}) re-derived",
                        s.min_preload_scale.as_deref().unwrap_or("null")
                    )
                }
            )),
            Verdict::Invalid(r) => crate::cmd::emitln(&format!("{}: INVALID certificate: {r}", path.display())),
        }
    }
    Ok(if valid { 0 } else { 1 })
}
