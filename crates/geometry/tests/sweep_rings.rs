//! The great-circle sweep on columns scaled into a ring — `BigInt` for rationals too large
//! for `i128` (4-decimal CAD data), Z[√3] for Q(√3) grasps — gives the topes of the field's
//! columns: the same sorted list as the lexicographic-sign construction in the field
//! (`topes_generic`), the same count, and the same first tope conforming to a sign vector
//! as a scan of that list. Random grasps, including exactly degenerate ones (repeated and
//! opposite contacts, normals through one point).

use crate::common;
use common::q;
use polybound_exact::{OrderedField, Quadratic};
use polybound_geometry::topes::{first_conforming_tope, tope_count, topes, topes_generic};
use polybound_geometry::{GraspMatrix, PointContact, SignVector};

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn int(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next() % (hi - lo + 1) as u64) as i64
    }
}

/// A 4-decimal number in [−60, 60] (entries scale past 2^30 together).
fn decimal(rng: &mut Rng) -> String {
    let v = rng.int(-600_000, 600_000);
    format!(
        "{}{}.{:04}",
        if v < 0 { "-" } else { "" },
        v.abs() / 10_000,
        v.abs() % 10_000
    )
}

/// An element of Q(√3): a + b√3 with small rational a, b.
fn surd(rng: &mut Rng) -> String {
    let (a, b, c) = (rng.int(-6, 6), rng.int(-4, 4), rng.int(1, 3));
    format!(
        "{a}/{c}{}{}*sqrt(3)",
        if b < 0 { "-" } else { "+" },
        b.abs()
    )
}

fn grasp(rng: &mut Rng, k: usize, number: fn(&mut Rng) -> String) -> GraspMatrix<Quadratic> {
    let mut contacts: Vec<PointContact<Quadratic>> = Vec::new();
    while contacts.len() < k {
        let c = match (contacts.len(), rng.int(0, 5)) {
            // exact degeneracies: a repeated contact, an opposite one
            (n, 0) if n > 0 => contacts[rng.int(0, n as i64 - 1) as usize].clone(),
            (n, 1) if n > 0 => {
                let c = &contacts[rng.int(0, n as i64 - 1) as usize];
                PointContact {
                    position: c.position.clone(),
                    normal: [-c.normal[0].clone(), -c.normal[1].clone()],
                }
            }
            _ => PointContact {
                position: [q(&number(rng)), q(&number(rng))],
                normal: [q(&number(rng)), q(&number(rng))],
            },
        };
        if c.normal.iter().all(|x| x.is_zero()) {
            continue;
        }
        contacts.push(c);
    }
    GraspMatrix::new(&contacts)
}

fn check(g: &GraspMatrix<Quadratic>, rng: &mut Rng, what: &str) {
    let reference = topes_generic(g);
    let swept = topes(g);
    assert_eq!(swept, reference, "{what}: topes");
    assert_eq!(tope_count(g), reference.len(), "{what}: count");
    for _ in 0..6 {
        let signs = SignVector((0..g.dim()).map(|_| rng.int(-1, 1) as i8).collect());
        let scan = reference
            .iter()
            .find(|t| t.0.iter().zip(&signs.0).all(|(a, b)| *b == 0 || a == b));
        assert_eq!(
            first_conforming_tope(g, &signs).as_ref(),
            scan,
            "{what}: first conforming to {signs:?}"
        );
    }
}

#[test]
fn decimal_grasps_sweep_in_big_integers_as_in_the_field() {
    let mut rng = Rng(41);
    for case in 0..40 {
        let k = 2 + case % 5;
        let g = grasp(&mut rng, k, decimal);
        check(&g, &mut rng, &format!("decimal case {case}, k = {k}"));
    }
}

#[test]
fn surd_grasps_sweep_in_z_sqrt3_as_in_the_field() {
    let mut rng = Rng(43);
    for case in 0..40 {
        let k = 2 + case % 5;
        let g = grasp(&mut rng, k, surd);
        if g.columns.iter().flatten().all(|x| x.radicand().is_none()) {
            continue; // every √3 coefficient came out zero
        }
        check(&g, &mut rng, &format!("Q(√3) case {case}, k = {k}"));
    }
}
