//! `polybound`: a thin command line over the polybound libraries. Parsing of arguments and
//! files, and rendering of reports, happen here; everything else is in `crates/`.

mod render;

use clap::{Parser, Subcommand, ValueEnum};
use polybound_core::{BoundOptions, CoreError, Engine};
use polybound_geometry::Algorithm;
use polybound_model::{parse_grasp, Grasp};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Exact polyhedral bounds on the contact forces of planar quasi-rigid grasps and fixtures
/// (Rimon, Burdick & Omata, IEEE T-RO 2005), and fixture sign-off.
///
/// Every number in a file is exact: JSON numbers are read from their text, strings may hold
/// fractions ("1/3"), decimals, scientific notation and one square root ("sqrt(3)/2").
/// Exit codes: 0 success (or pass), 1 fail (check, verify), 2 bad input.
#[derive(Parser, Debug)]
#[command(name = "polybound", version, about, long_about = None, after_help = "Example:\n  polybound bound fixtures/paper/example3.json\n  polybound bound fixtures/paper/example3.json --json")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, Debug, ValueEnum, Default)]
enum EngineArg {
    /// Exact arithmetic in Q or Q(sqrt d): certified.
    #[default]
    Exact,
    /// f64 mirror on faer: fast, not certified.
    Float,
}

#[derive(Clone, Copy, Debug, ValueEnum, Default)]
enum AlgorithmArg {
    /// Vertices as basic solutions (MATH.md fact 3): fast.
    #[default]
    Basis,
    /// The paper's Appendix C: an exact LP per orthant and per face.
    Simplex,
}

#[derive(clap::Args, Debug)]
struct Common {
    /// The grasp file (JSON, see SPEC.md).
    file: PathBuf,
    /// Print the machine report (JSON) on stdout instead of the readable one.
    #[arg(long)]
    json: bool,
    /// Which engine computes the report.
    #[arg(long, value_enum, default_value_t = EngineArg::Exact)]
    engine: EngineArg,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// The polyhedral bound P on the contact-force changes for the file's wrench.
    ///
    /// Prints the topes (orthants occupied by V), the pieces U ∩ K̄_X with their sign
    /// vectors, dimensions, facets and vertices, and the vertices of P̄.
    Bound {
        #[command(flatten)]
        common: Common,
        /// Route for the pieces (both give identical results).
        #[arg(long, value_enum, default_value_t = AlgorithmArg::Basis)]
        algorithm: AlgorithmArg,
        /// For a file with a wrench set: the 1-based vertex to compute P for.
        #[arg(long, value_name = "I")]
        wrench_vertex: Option<usize>,
    },
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match run(cli) {
        Ok(code) => ExitCode::from(code),
        Err(msg) => {
            eprintln!("polybound: {msg}");
            ExitCode::from(2)
        }
    }
}

/// Reads and validates a grasp file; the error names the file.
fn load(path: &Path) -> Result<Grasp<polybound_exact::Quadratic>, String> {
    let meta =
        std::fs::metadata(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    if meta.len() > polybound_model::MAX_FILE_BYTES as u64 {
        return Err(format!(
            "{}: file is {} bytes; the limit is {}",
            path.display(),
            meta.len(),
            polybound_model::MAX_FILE_BYTES
        ));
    }
    let bytes = std::fs::read(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        format!(
            "{}: not UTF-8 text (byte {})",
            path.display(),
            e.utf8_error().valid_up_to()
        )
    })?;
    parse_grasp(&text).map_err(|e| format!("{}: {e}", path.display()))
}

fn core_err(path: &Path) -> impl Fn(CoreError) -> String + '_ {
    move |e| format!("{}: {e}", path.display())
}

fn run(cli: Cli) -> Result<u8, String> {
    match cli.command {
        Command::Bound {
            common,
            algorithm,
            wrench_vertex,
        } => {
            let g = load(&common.file)?;
            let opts = BoundOptions {
                engine: match common.engine {
                    EngineArg::Exact => Engine::Exact,
                    EngineArg::Float => Engine::Float,
                },
                algorithm: match algorithm {
                    AlgorithmArg::Basis => Algorithm::Basis,
                    AlgorithmArg::Simplex => Algorithm::Simplex,
                },
                wrench_vertex,
            };
            let out = polybound_core::bound_report(&g, &opts).map_err(core_err(&common.file))?;
            let text = if common.json {
                render::bound_json(&out)
            } else {
                render::bound_text(&g, &out)
            };
            print!("{text}");
            Ok(0)
        }
    }
}
