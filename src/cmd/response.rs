//! `polybound response FILE --sigma …`: the unique force change for a known stiffness
//! (eq. 25), exact, checked against the bound P̄ (and, when the file gives stiffness
//! intervals, against the sharpened bound P̄_S) by LPs that do not use eq. (25).

use super::load;
use polybound_core::response::{file_sigma, response_report};
use polybound_exact::{parse_number, OrderedField, Quadratic};
use std::path::PathBuf;

/// Arguments of `polybound response` (the help text is on the subcommand in main.rs).
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples:\n  polybound response fixtures/paper/example1.json --sigma 1,1,1,1\n  polybound response fixtures/paper/example1.json --sigma 1,10,1,10 --json\n  polybound response fixtures/stiffness/example1-known-stiffness.json\n  polybound response fixtures/stiffness/milling-ratio-10-clamp-1kN-fails.json --sigma 1,2,1,2,1,2,1,2 --wrench-vertex 3"
)]
pub struct ResponseArgs {
    /// The grasp file (JSON, see docs/format.md).
    pub file: PathBuf,
    /// Physical stiffnesses, comma-separated, 2k values t1,n1,t2,n2,… (exact numbers:
    /// `2`, `1/3`, `1e4`); each > 0.
    #[arg(long, value_name = "S1,S2,…", allow_hyphen_values = true)]
    pub sigma: Option<String>,
    /// For a file with a wrench set: the 1-based vertex to respond to (default: the set's
    /// nominal wrench, as `bound` uses).
    #[arg(long, value_name = "I")]
    pub wrench_vertex: Option<usize>,
    /// Print the machine report (JSON) on stdout instead of the readable one.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: ResponseArgs) -> Result<u8, String> {
    let file = &a.file;
    let g = load(file)?;
    let n = 2 * g.contacts.len();
    let (sigma, source): (Vec<Quadratic>, &str) = match &a.sigma {
        Some(text) => (
            parse_sigma(text, n, g.radicand)
                .map_err(|m| format!("{}: --sigma: {m}", file.display()))?,
            "--sigma",
        ),
        None => (
            file_sigma(&g).map_err(super::core_err(file))?,
            "the file's stiffness",
        ),
    };
    let report =
        response_report(&g, &sigma, a.wrench_vertex, source).map_err(super::core_err(file))?;
    let text = if a.json {
        let mut s = serde_json::to_string_pretty(&report).expect("reports serialize");
        s.push('\n');
        s
    } else {
        crate::render::response::text(&g, &report)
    };
    crate::cmd::emit(&text);
    Ok(0)
}

/// 2k positive exact numbers in the file's field.
fn parse_sigma(text: &str, n: usize, radicand: Option<u64>) -> Result<Vec<Quadratic>, String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != n {
        return Err(format!(
            "expected {n} values (t1,n1,… for {} contacts), found {}",
            n / 2,
            parts.len()
        ));
    }
    parts
        .iter()
        .enumerate()
        .map(|(j, p)| {
            // quoted on one line (a value may hold a newline or run long)
            let q = polybound_model::json::quoted(p);
            let v = parse_number(p)
                .map_err(|e| format!("value {} `{q}` is not an exact number: {e}", j + 1))?;
            if v.radicand.is_some() && v.radicand != radicand {
                return Err(format!(
                    "value {} `{q}` has a square root outside the file's field {}",
                    j + 1,
                    radicand.map_or("Q".to_string(), |d| format!("Q(sqrt({d}))"))
                ));
            }
            if !v.value.is_positive() {
                return Err(format!(
                    "value {} is {}: every stiffness must be > 0",
                    j + 1,
                    v.value
                ));
            }
            Ok(v.value)
        })
        .collect()
}
