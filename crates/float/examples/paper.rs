//! Prints the float bound of the paper's Examples 1 and 3: `cargo run -p polybound-float --example paper`.
use polybound_float::{bound, FloatGrasp, Tolerances};

fn main() {
    let h = 3f64.sqrt() / 2.0;
    let normals = vec![[0.0, 1.0], [-h, -0.5], [h, -0.5]];
    let triangle = FloatGrasp {
        positions: normals.iter().map(|n| [-n[0], -n[1]]).collect(),
        normals,
    };
    let two_fingers = FloatGrasp {
        positions: vec![[1.0, -1.0], [1.0, 1.0]],
        normals: vec![[-1.0, 1.0], [-1.0, -1.0]],
    };
    for (name, g, w) in [
        ("Example 3", triangle, [0.0, 0.0, 1.0]),
        ("Example 1", two_fingers, [1.0, 0.0, 0.0]),
    ] {
        match bound(&g, w, &Tolerances::default()) {
            Ok(b) => {
                println!("{name}: rank {}, kernel {}, {} topes, {} interior quadrants, {} vertices, {} pieces",
                    b.rank, b.kernel_dimension, b.topes.len(), b.interior_quadrants, b.vertices.len(), b.pieces.len());
                for p in &b.pieces {
                    println!(
                        "  {} dim {} facets {:?} ({} vertices)",
                        p.signs,
                        p.dimension,
                        p.facets,
                        p.vertices.len()
                    );
                }
                for v in &b.vertices {
                    println!("  vertex {v:?}");
                }
            }
            Err(e) => println!("{name}: error {e}"),
        }
        if let Ok(list) = polybound_float::basic_solutions(&g, w, &Tolerances::default()) {
            println!("  {} accepted bases", list.len());
            for (b, y) in &list {
                println!("  basis {b:?} -> {y:?}");
            }
        }
    }
}
