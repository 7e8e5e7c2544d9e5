//! `polybound-crosscheck`: runs the exact and the float engine on the fixtures and on
//! generated grasps and reports, per case, whether they agree, what differs and the worst
//! vertex error (markdown, or `--json`).
//!
//! Exit status: 0 when every well-conditioned case agrees (disagreements on
//! near-degenerate cases are reported, flagged, and expected), 1 when a well-conditioned
//! case disagrees (a bug in one engine), 2 on bad arguments or unreadable fixtures.

use clap::{Parser, ValueEnum};
use polybound_crosscheck::cases::{default_fixtures_dir, sweep_cases};
use polybound_crosscheck::report::{json, markdown, summarise};
use polybound_crosscheck::{run_all, Options, Sweep};
use polybound_float::Tolerances;
use polybound_geometry::Algorithm;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Clone, Copy, Debug, ValueEnum)]
enum SweepArg {
    Reduced,
    Full,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum AlgorithmArg {
    Basis,
    Simplex,
}

#[derive(Parser, Debug)]
#[command(
    name = "polybound-crosscheck",
    about = "Compare the exact engine with the f64 mirror on fixtures and generated (near-)degenerate grasps"
)]
struct Args {
    /// Which sweep: `reduced` (CI's) or `full` (every power of ten, more seeds).
    #[arg(long, value_enum, default_value = "full")]
    sweep: SweepArg,
    /// Machine report (summary and per-case details) instead of markdown.
    #[arg(long)]
    json: bool,
    /// Fixture directory (default: this repository's `fixtures/`).
    #[arg(long)]
    fixtures: Option<PathBuf>,
    /// Skip the fixture files.
    #[arg(long)]
    no_fixtures: bool,
    /// Only cases whose id contains this text (e.g. `triangle`, `generic k=6`).
    #[arg(long)]
    filter: Option<String>,
    /// The float engine's relative tolerance ε.
    #[arg(long, default_value_t = Tolerances::default().rel)]
    tolerance: f64,
    /// Largest accepted relative vertex error.
    #[arg(long, default_value_t = 1e-6)]
    vertex_tolerance: f64,
    /// The exact engine's route.
    #[arg(long, value_enum, default_value = "basis")]
    algorithm: AlgorithmArg,
    /// Run the three-dimensional sweep instead (fixtures3d/ and generated 3-D grasps;
    /// markdown only; `--fixtures` then names the 3-D fixture directory).
    #[arg(long)]
    spatial: bool,
}

fn main() -> ExitCode {
    let args = Args::parse();
    let sweep = match args.sweep {
        SweepArg::Reduced => Sweep::Reduced,
        SweepArg::Full => Sweep::Full,
    };
    if !(args.tolerance.is_finite() && (0.0..1.0).contains(&args.tolerance)) {
        eprintln!(
            "polybound-crosscheck: --tolerance must be in [0, 1), got {}",
            args.tolerance
        );
        return ExitCode::from(2);
    }
    if args.spatial {
        return spatial_main(&args, matches!(sweep, Sweep::Full));
    }
    let dir = args.fixtures.clone().unwrap_or_else(default_fixtures_dir);
    let fixtures = (!args.no_fixtures).then_some(dir.as_path());
    let mut cases = match sweep_cases(sweep, fixtures) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("polybound-crosscheck: {e}");
            return ExitCode::from(2);
        }
    };
    if let Some(f) = &args.filter {
        cases.retain(|c| c.id.contains(f.as_str()));
    }
    let opts = Options {
        tolerances: Tolerances {
            rel: args.tolerance,
        },
        algorithm: match args.algorithm {
            AlgorithmArg::Basis => Algorithm::Basis,
            AlgorithmArg::Simplex => Algorithm::Simplex,
        },
        vertex_tolerance: args.vertex_tolerance,
    };
    let reports = run_all(&cases, &opts);
    if args.json {
        match serde_json::to_string_pretty(&json(&reports)) {
            Ok(s) => println!("{s}"),
            Err(e) => {
                eprintln!("polybound-crosscheck: {e}");
                return ExitCode::from(2);
            }
        }
    } else {
        print!("{}", markdown(&reports));
    }
    if summarise(&reports)
        .well_conditioned_disagreements
        .is_empty()
    {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// `--spatial`: the 3-D sweep (`polybound_crosscheck::spatial`), same exit codes.
fn spatial_main(args: &Args, full: bool) -> ExitCode {
    use polybound_crosscheck::spatial::{
        default_fixtures3d_dir, markdown3, run_all3, sweep_cases3, unexpected_disagreements,
        Options3,
    };
    let dir = args.fixtures.clone().unwrap_or_else(default_fixtures3d_dir);
    let fixtures = (!args.no_fixtures).then_some(dir.as_path());
    let mut cases = match sweep_cases3(full, fixtures) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("polybound-crosscheck: {e}");
            return ExitCode::from(2);
        }
    };
    if let Some(f) = &args.filter {
        cases.retain(|c| c.id.contains(f.as_str()));
    }
    let reports = run_all3(
        &cases,
        &Options3 {
            vertex_tolerance: args.vertex_tolerance,
        },
    );
    print!("{}", markdown3(&reports));
    if unexpected_disagreements(&reports).is_empty() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}
