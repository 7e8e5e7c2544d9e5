//! The verifier's own closed-cone test of one contact force: the normal condition, circular
//! cones, inscribed pyramids face by face (exact signs of sums of square roots) and
//! frictionless contacts, each inequality with the sign and, where it lies in the field, the
//! value of its slack.

use super::linalg::dot;
use super::parse::Cone;
use polybound_exact::OrderedField;
use std::cmp::Ordering;

/// sign(p + q√d), d ≥ 0, by comparing squares.
pub(super) fn sign_root<F: OrderedField>(p: &F, q: &F, d: &F) -> Ordering {
    let sq = if d.is_zero() {
        Ordering::Equal
    } else {
        q.sign()
    };
    match (p.sign(), sq) {
        (x, Ordering::Equal) => x,
        (Ordering::Equal, y) => y,
        (x, y) if x == y => x,
        (x, _) => match (p.clone() * p - q.clone() * q * d).sign() {
            Ordering::Greater => x,
            Ordering::Less => x.reverse(),
            Ordering::Equal => Ordering::Equal,
        },
    }
}

/// sign(a + b√U + c√V), U, V ≥ 0: if the terms a + b√U and c√V have opposite signs,
/// compare (a + b√U)² = a² + b²U + 2ab√U with c²V.
pub(super) fn sign_two_roots<F: OrderedField>(a: &F, b: &F, u: &F, c: &F, v: &F) -> Ordering {
    let first = sign_root(a, b, u);
    let second = if v.is_zero() {
        Ordering::Equal
    } else {
        c.sign()
    };
    match (first, second) {
        (x, Ordering::Equal) => x,
        (Ordering::Equal, y) => y,
        (x, y) if x == y => x,
        (x, _) => {
            let p = a.clone() * a + b.clone() * b * u - c.clone() * c * v;
            let q = F::from_i64(2) * a * b;
            match sign_root(&p, &q, u) {
                Ordering::Greater => x,
                Ordering::Less => x.reverse(),
                Ordering::Equal => Ordering::Equal,
            }
        }
    }
}

/// Every closed-cone inequality of the force α = (α_u, α_v, α_n) in frame (u, v, n): its
/// name, the sign of its slack (inside iff no sign is negative) and the slack's value when
/// it lies in the field (`None` for pyramid faces, whose slack involves |u|/|n|).
pub(super) fn slacks<F: OrderedField>(
    cone: &Cone<F>,
    frame: &[[F; 3]; 3],
    dirs: &[[F; 2]],
    a: &[F; 3],
) -> Vec<(String, Ordering, Option<F>)> {
    let mut out = vec![("f_n >= 0".to_string(), a[2].sign(), Some(a[2].clone()))];
    let [u, v, n] = frame;
    match cone {
        Cone::Frictionless => {
            let zero = a[0].is_zero() && a[1].is_zero();
            out.push((
                "a_u = a_v = 0".to_string(),
                if zero {
                    Ordering::Equal
                } else {
                    Ordering::Less
                },
                None,
            ));
        }
        Cone::Circular(mu) => {
            // |f_t|² = |u|²α_u² + |v|²α_v² (u ⊥ v), f_n = |n| α_n: with α_n ≥ 0,
            // |f_t| ≤ μ f_n iff μ²|n|²α_n² − |f_t|² ≥ 0.
            let ft2 = dot(u, u) * &a[0] * &a[0] + dot(v, v) * &a[1] * &a[1];
            let fn2 = mu.clone() * mu * &dot(n, n) * &a[2] * &a[2];
            let s = fn2 - ft2;
            out.push(("|f_t| <= mu*f_n".to_string(), s.sign(), Some(s)));
        }
        Cone::Pyramid(mu, _) => {
            // In the orthonormal frame, X/|n| = (α_u ρ_u, α_v ρ_v, α_n), ρ = |u|/|n|,
            // |v|/|n|; face j through μ(c_j, s_j, 1) and μ(c_{j+1}, s_{j+1}, 1) has inward
            // normal (s_j − s_{j+1}, c_{j+1} − c_j, μ(c_j s_{j+1} − s_j c_{j+1})).
            let n2 = dot(n, n);
            let (ru, rv) = (dot(u, u) / &n2, dot(v, v) / &n2);
            for j in 0..dirs.len() {
                let [c0, s0] = &dirs[j];
                let [c1, s1] = &dirs[(j + 1) % dirs.len()];
                let h2 = mu.clone() * &(c0.clone() * s1 - s0.clone() * c1);
                let sign = sign_two_roots(
                    &(h2 * &a[2]),
                    &((s0.clone() - s1) * &a[0]),
                    &ru,
                    &((c1.clone() - c0) * &a[1]),
                    &rv,
                );
                out.push((format!("face {}", j + 1), sign, None));
            }
        }
    }
    out
}
