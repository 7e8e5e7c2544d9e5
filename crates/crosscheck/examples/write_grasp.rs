//! Writes the benchmark grasp of size k (`cases::benchmark_grasp(k)`, the grasps of
//! `benches/scale.rs`) as a polybound input file with μ = 1/2, so the CLI can be timed on
//! the same data the benchmarks use (docs/scale.md):
//! `cargo run --release -p polybound-crosscheck --example write_grasp -- 200 > b200.json`.
use polybound_crosscheck::cases::benchmark_grasp;
use serde_json::json;

fn main() {
    let k: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .expect("usage: write_grasp K");
    let case = benchmark_grasp(k);
    let s = |q: &polybound_crosscheck::exact::Quadratic| q.to_string();
    let contacts: Vec<_> = case
        .contacts
        .iter()
        .map(|c| {
            json!({
                "position": [s(&c.position[0]), s(&c.position[1])],
                "normal": [s(&c.normal[0]), s(&c.normal[1])],
            })
        })
        .collect();
    let file = json!({
        "name": format!("benchmark grasp k={k} ({})", case.id),
        "contacts": contacts,
        "wrench": [s(&case.wrench[0]), s(&case.wrench[1]), s(&case.wrench[2])],
        "friction": "1/2",
    });
    println!("{}", serde_json::to_string_pretty(&file).unwrap());
}
