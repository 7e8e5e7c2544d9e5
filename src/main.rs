//! `polybound`: a thin command line over the polybound libraries. Parsing of arguments and
//! files, and rendering of reports, happen here; everything else is in `crates/`.

use polybound::cmd;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Exact polyhedral bounds on the contact forces of planar quasi-rigid grasps and fixtures
/// (Rimon, Burdick & Omata, IEEE T-RO 2005), and fixture sign-off.
///
/// Every number in a file is exact: JSON numbers are read from their text, strings may hold
/// fractions ("1/3"), decimals, scientific notation and one square root ("sqrt(3)/2").
/// Exit codes: 0 success (or pass), 1 fail (check, verify), 2 bad input.
#[derive(Parser, Debug)]
#[command(
    name = "polybound",
    version,
    after_help = "Example:\n  polybound bound fixtures/paper/example3.json\n  polybound bound fixtures/paper/example3.json --json"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Time budget in seconds: past it, polybound stops with exit 2 and says so.
    #[arg(long, global = true, value_name = "SECONDS")]
    timeout: Option<f64>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// The polyhedral bound P on the contact-force changes for the file's wrench.
    ///
    /// Prints the topes (orthants occupied by V), the pieces U ∩ K̄_X with their sign
    /// vectors, dimensions, facets and vertices, and the vertices of P̄.
    Bound(cmd::bound::BoundArgs),
    /// Sign-off: does every contact stay in its friction cone for every wrench of the set,
    /// whatever the stiffnesses? Exit 0 pass, 1 fail.
    Check(cmd::check::CheckArgs),
    /// Preload synthesis: the least scale of the given preload, and an optimal equilibrium preload.
    Preload(cmd::preload::PreloadArgs),
    /// Re-checks a certificate written by `check --certificate`. Exit 0 valid, 1 invalid.
    Verify(cmd::verify::VerifyArgs),
    /// Pictures: the grasp, the per-contact force envelopes, and P in kernel coordinates.
    Plot(cmd::plot::PlotArgs),
    /// The unique force change for a known stiffness Σ (eq. 25), exact, checked against P̄.
    ///
    /// A quasi-rigid body held by k contacts with a known diagonal stiffness Σ has one
    /// answer: the wrench w moves it by q̇ with Ḡ Σ Ḡᵀ q̇ = w, and the contact forces change
    /// by y = −Σ Ḡᵀ q̇ (paper, eq. 25). Without Σ the change can be anywhere in the
    /// polyhedral bound P̄ (`polybound bound`); this command shows where one particular Σ
    /// puts it, and checks by an independent exact LP that the point lies in P̄ — and in the
    /// sharpened bound P̄_S when the file gives stiffness knowledge (docs/stiffness.md).
    ///
    /// Stiffness is physical (force per unit displacement along the unit tangent and
    /// normal), one value per coordinate in the order t1 n1 t2 n2 …; only ratios matter
    /// (Σ's overall scale cancels). Without --sigma the file's `stiffness` must give single
    /// values ([s, s] everywhere) or `"stiffness_ratio": 1`.
    Response(cmd::response::ResponseArgs),
    /// The JSON Schema (draft 2020-12) of a report: `polybound schema check`; without a
    /// name, the list of reports.
    Schema(cmd::schema::SchemaArgs),
    /// Layout synthesis: of the candidate contact sites, the layout whose optimal preload
    /// is least, exact and certified. Exit 0 found, 1 no layout passes.
    ///
    /// Every layout of `choose` candidates containing `fixed` is signed off with its
    /// optimal equilibrium preload (as `polybound preload` computes it); a proven lower
    /// bound from each layout's requirements prunes the exact evaluations without losing
    /// the optimum (docs/design.md).
    Design(cmd::design::DesignArgs),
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
    let result = match cli.timeout {
        None => run(cli),
        Some(t) => with_budget(cli, t),
    };
    match result {
        Ok(code) => ExitCode::from(code),
        Err(msg) => {
            eprintln!("polybound: {msg}");
            ExitCode::from(2)
        }
    }
}

/// Runs the command on a worker thread and gives up after `seconds`. Exact work cannot be
/// interrupted midway, so the process exits (nothing is half-written: reports are printed
/// only when complete).
fn with_budget(cli: Cli, seconds: f64) -> Result<u8, String> {
    if !(seconds.is_finite() && seconds > 0.0) {
        return Err(format!(
            "--timeout must be a positive number of seconds, got {seconds}"
        ));
    }
    let what = cli.command.input_name();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(run(cli));
    });
    match rx.recv_timeout(std::time::Duration::from_secs_f64(seconds.min(1e9))) {
        Ok(r) => r,
        Err(_) => Err(format!("{what}: time budget of {seconds} s exceeded")),
    }
}

impl Command {
    /// The file a command works on, for messages.
    fn input_name(&self) -> String {
        let path = match self {
            Command::Bound(a) => &a.common.file,
            Command::Check(a) => &a.common.file,
            Command::Preload(a) => &a.common.file,
            Command::Verify(a) => &a.common.file,
            Command::Plot(a) => &a.common.file,
            Command::Response(a) => &a.file,
            Command::Design(a) => &a.file,
            Command::Schema(_) => return "schema".to_string(),
        };
        path.display().to_string()
    }
}

fn run(cli: Cli) -> Result<u8, String> {
    match cli.command {
        Command::Bound(a) => cmd::bound::run(a),
        Command::Check(a) => cmd::check::run(a),
        Command::Preload(a) => cmd::preload::run(a),
        Command::Verify(a) => cmd::verify::run(a),
        Command::Plot(a) => cmd::plot::run(a),
        Command::Response(a) => cmd::response::run(a),
        Command::Design(a) => cmd::design::run(a),
        Command::Schema(a) => cmd::schema::run(a),
    }
}
