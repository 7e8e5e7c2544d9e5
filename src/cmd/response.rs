//! `polybound response FILE --sigma …`: the unique force change for a known stiffness
//! (eq. 25), exact, checked against the bound P̄ (and, when the file gives stiffness
//! intervals, against the sharpened bound P̄_S) by LPs that do not use eq. (25).

use super::load;
use polybound_core::bound::chosen_wrenches;
use polybound_core::grasp_matrix;
use polybound_exact::{approx_decimal, parse_number, OrderedField, Quadratic, Rational};
use polybound_geometry::stiffness::{response_with_motion, Intervals, LiftedPieces};
use polybound_geometry::SignVector;
use polybound_model::summary::ResponseReport;
use polybound_model::{coordinate_labels, Grasp};
use std::fmt::Write;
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
    let at = |field: &str, m: String| format!("{}: {field}: {m}", file.display());
    let n = 2 * g.contacts.len();
    let (sigma, source): (Vec<Quadratic>, &str) = match &a.sigma {
        Some(text) => (
            parse_sigma(text, n, g.radicand)
                .map_err(|m| format!("{}: --sigma: {m}", file.display()))?,
            "--sigma",
        ),
        None => (
            single_values(&g).map_err(|(f, m)| at(f, m))?,
            "the file's stiffness",
        ),
    };
    let (ws, choice) =
        chosen_wrenches(&g, a.wrench_vertex, false).map_err(super::core_err(file))?;
    let report = match g.radicand {
        None => compute::<Rational>(&g, &sigma, &ws[0], choice, source),
        Some(_) => compute::<Quadratic>(&g, &sigma, &ws[0], choice, source),
    }
    .map_err(|(f, m)| at(f, m))?;
    let text = if a.json {
        let mut s = serde_json::to_string_pretty(&report).expect("reports serialize");
        s.push('\n');
        s
    } else {
        readable(&g, &report)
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

/// The file's stiffness when it pins every value (up to the scale that cancels).
fn single_values(g: &Grasp<Quadratic>) -> Result<Vec<Quadratic>, (&'static str, String)> {
    if let Some(r) = &g.stiffness_ratio {
        if *r == Quadratic::one() {
            return Ok(vec![Quadratic::one(); 2 * g.contacts.len()]);
        }
        return Err(("stiffness_ratio", format!("a ratio of {r} leaves a range of stiffnesses, not one: give --sigma (or use `bound`/`check` for the whole range)")));
    }
    let Some(list) = &g.stiffness else {
        return Err(("stiffness", "no stiffness is known: give --sigma S1,…,S2k, or `stiffness` with single values [s, s] in the file".into()));
    };
    let mut out = Vec::new();
    for (i, s) in list.iter().enumerate() {
        for (key, (lo, hi)) in [("tangential", &s.tangential), ("normal", &s.normal)] {
            match hi {
                Some(h) if h == lo && lo.is_positive() => out.push(lo.clone()),
                _ => {
                    return Err(("stiffness", format!(
                        "stiffness[{i}].{key} is an interval, not one value: give --sigma (or single values [s, s])"
                    )));
                }
            }
        }
    }
    Ok(out)
}

fn strings<F: OrderedField>(v: &[F]) -> Vec<String> {
    v.iter().map(|x| x.exact_string()).collect()
}

fn compute<F: OrderedField>(
    g: &Grasp<Quadratic>,
    sigma_phys: &[Quadratic],
    w: &[Quadratic; 3],
    choice: String,
    source: &str,
) -> Result<ResponseReport, (&'static str, String)> {
    let internal = || ("", "internal: value outside the file's field".to_string());
    let gf: Grasp<F> = g.convert().ok_or_else(internal)?;
    let to_f = |q: &Quadratic| F::from_quadratic(q).ok_or_else(internal);
    let wf: [F; 3] = [to_f(&w[0])?, to_f(&w[1])?, to_f(&w[2])?];
    let gm = grasp_matrix(&gf);
    let sigma: Vec<F> = sigma_phys
        .iter()
        .enumerate()
        .map(|(j, s)| Ok(to_f(s)? / &gf.contacts[j / 2].normal_norm2()))
        .collect::<Result<_, _>>()?;
    let (y, q) = response_with_motion(&gm, &sigma, &wf).ok_or_else(|| {
        ("wrench", format!("the contacts cannot balance the wrench: the grasp matrix has rank {} and the wrench is outside its range", gm.rank()))
    })?;
    let lp_error = |e: polybound_geometry::stiffness::StiffnessError| ("stiffness", e.to_string());
    let unrestricted = LiftedPieces::new(
        &gm,
        &Intervals::unrestricted(gm.dim()),
        std::slice::from_ref(&wf),
    )
    .map_err(lp_error)?;
    let held = unrestricted.contains(&y);
    let (within, sharpened) = match polybound_core::stiffness::intervals(&gf) {
        None => (None, None),
        Some(iv) => {
            let lp = LiftedPieces::new(&gm, &iv, std::slice::from_ref(&wf)).map_err(lp_error)?;
            // Σ inside the intervals up to the scale that cancels: for a ratio bound the
            // encoded box is [s_j, R·s_j]; test the ratio directly.
            let inside = match &gf.stiffness_ratio {
                Some(r) => {
                    let min = sigma_phys
                        .iter()
                        .min()
                        .cloned()
                        .unwrap_or_else(Quadratic::one);
                    let max = sigma_phys
                        .iter()
                        .max()
                        .cloned()
                        .unwrap_or_else(Quadratic::one);
                    max <= min * &r.to_quadratic()
                }
                None => iv.contains(&sigma),
            };
            (Some(inside), Some(lp.contains(&y).is_some()))
        }
    };
    let k = gf.contacts.len();
    let contact_forces = gf.preload.as_ref().map(|p| {
        (0..k)
            .flat_map(|i| [p[i][0].clone() + &y[2 * i], p[i][1].clone() + &y[2 * i + 1]])
            .collect::<Vec<F>>()
            .chunks(2)
            .map(strings)
            .collect()
    });
    Ok(ResponseReport {
        contacts: k,
        field: g.field_name(),
        coordinates: coordinate_labels(k),
        wrench: strings(&wf),
        wrench_choice: choice,
        sigma_source: source.to_string(),
        sigma: sigma_phys.iter().map(|s| s.exact_string()).collect(),
        sigma_alpha: strings(&sigma),
        motion: strings(&q),
        force_change_decimal: y.iter().map(|x| approx_decimal(x, 6)).collect(),
        signs: SignVector::of(&y).to_string(),
        in_bound: held.is_some(),
        tope: held.map(|p| p.tope.to_string()),
        force_change: strings(&y),
        sigma_within_stiffness: within,
        in_sharpened_bound: sharpened,
        contact_forces,
    })
}

fn readable(g: &Grasp<Quadratic>, r: &ResponseReport) -> String {
    let mut s = String::new();
    if let Some(n) = &g.name {
        let _ = writeln!(s, "{n}");
    }
    let _ = writeln!(
        s,
        "response to a known stiffness (eq. 25, exact, in {}), wrench ({})",
        r.field,
        r.wrench.join(", ")
    );
    if r.wrench_choice != "the file's wrench" {
        let _ = writeln!(s, "  computed for {}", r.wrench_choice);
    }
    let _ = writeln!(
        s,
        "  stiffness ({}), physical: {}",
        r.sigma_source,
        r.sigma.join(" ")
    );
    let _ = writeln!(
        s,
        "  in α coordinates (σ/|n|²):  {}",
        r.sigma_alpha.join(" ")
    );
    let _ = writeln!(s, "  motion q̇ (Ḡ Σ Ḡᵀ q̇ = w): ({})", r.motion.join(", "));
    let _ = writeln!(s, "\nforce change y = −Σ Ḡᵀ q̇:");
    for (j, label) in r.coordinates.iter().enumerate() {
        let _ = writeln!(
            s,
            "  {label:>4}  {}  (≈ {})",
            r.force_change[j], r.force_change_decimal[j]
        );
    }
    let _ = writeln!(s, "  signs {}", r.signs);
    let _ = writeln!(
        s,
        "\nin the bound P̄ (exact LP, independent of eq. 25): {}",
        match &r.tope {
            Some(t) => format!("yes, in the piece of tope {t}"),
            None => "NO — please report this file".to_string(),
        }
    );
    if let (Some(inside), Some(sharp)) = (r.sigma_within_stiffness, r.in_sharpened_bound) {
        let _ = writeln!(
            s,
            "the stiffness is {} the file's stiffness knowledge; y is {} the sharpened bound P̄_S",
            if inside { "inside" } else { "outside" },
            if sharp { "in" } else { "not in" }
        );
    }
    if let Some(f) = &r.contact_forces {
        let _ = writeln!(s, "\npreload + y per contact (α_t, α_n):");
        for (i, c) in f.iter().enumerate() {
            let _ = writeln!(s, "  contact {}: ({})", i + 1, c.join(", "));
        }
    }
    s
}
