//! Writes a generated grasp (`polybound_crosscheck::families`) as a polybound input file,
//! so the CLI can be timed on the data the benchmarks use (docs/performance.md, "Data"):
//!
//! ```sh
//! cargo run --release -p polybound-crosscheck --example write_grasp -- 200 > b200.json
//! cargo run --release -p polybound-crosscheck --example write_grasp -- ring-cad 50 > cad50.json
//! ```
//!
//! `write_grasp K` is `write_grasp bench K`; the families are listed in that module.

use polybound_crosscheck::families::{family, FAMILIES};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = format!("usage: write_grasp [{}] K [SEED]", FAMILIES.join("|"));
    let (name, rest) = match args.first().map(|a| a.parse::<usize>()) {
        Some(Ok(_)) => ("bench", &args[..]),
        Some(Err(_)) => (args[0].as_str(), &args[1..]),
        None => panic!("{usage}"),
    };
    let k: usize = rest.first().and_then(|a| a.parse().ok()).expect(&usage);
    let seed: u64 = rest.get(1).map_or(0, |a| a.parse().expect(&usage));
    let file = family(name, k, seed).unwrap_or_else(|| panic!("{usage}"));
    println!("{}", serde_json::to_string_pretty(&file).unwrap());
}
