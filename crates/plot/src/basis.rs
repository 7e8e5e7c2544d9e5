//! The kernel basis E of the ν coordinates, and ν = E⁺(y − y₀), exactly.

use crate::{pretty, BasisChoice, BasisReport, PlotError};
use polybound_exact::OrderedField;
use polybound_geometry::linalg::{rank, solve_square};
use polybound_geometry::GraspMatrix;
use polybound_model::Grasp;

pub struct KernelBasis<F> {
    /// Columns of E (each of length 2k).
    pub columns: Vec<Vec<F>>,
    pub report: BasisReport,
}

pub fn choose<F: OrderedField>(
    g: &Grasp<F>,
    gm: &GraspMatrix<F>,
    choice: BasisChoice,
) -> Result<KernelBasis<F>, PlotError> {
    let kernel = gm.kernel_basis();
    let m = kernel.len();
    let (columns, description) = match choice {
        BasisChoice::Kernel => (
            kernel,
            "kernel: reduced-echelon basis of ker Ḡ (one column per free coordinate)".to_string(),
        ),
        BasisChoice::Squeeze => {
            let cols = squeeze(g, m)?;
            (
                cols,
                "squeeze: pairwise squeeze forces along p_j − p_i (the paper's basis: Examples 1, 3 with eq. 15, 4)"
                    .to_string(),
            )
        }
    };
    for c in &columns {
        // Internal invariant: every column is in ker Ḡ (checked exactly).
        if gm.apply(c).iter().any(|x| !x.is_zero()) {
            return Err(PlotError::at(
                "",
                "internal: a basis column is not in the kernel of the grasp matrix",
            ));
        }
    }
    let report = BasisReport {
        name: choice.name().to_string(),
        description,
        columns: columns
            .iter()
            .map(|c| c.iter().map(|x| x.exact_string()).collect())
            .collect(),
    };
    Ok(KernelBasis { columns, report })
}

/// Pairwise squeeze forces: for a pair (i, j), f_i = p_j − p_i at contact i and f_j = −f_i
/// at contact j, in α components (α_t = f·t/|n|², α_n = f·n/|n|²), scaled so that the
/// first nonzero entry is ±1. Independent pairs are kept until there are `m`.
fn squeeze<F: OrderedField>(g: &Grasp<F>, m: usize) -> Result<Vec<Vec<F>>, PlotError> {
    let k = g.contacts.len();
    let pairs: Vec<(usize, usize)> = if k == 3 {
        vec![(1, 2), (2, 0), (0, 1)]
    } else {
        (0..k)
            .flat_map(|i| (i + 1..k).map(move |j| (i, j)))
            .collect()
    };
    let mut out: Vec<Vec<F>> = Vec::new();
    for (i, j) in pairs {
        if out.len() == m {
            break;
        }
        let pi = &g.contacts[i].position;
        let pj = &g.contacts[j].position;
        let d = [pj[0].clone() - &pi[0], pj[1].clone() - &pi[1]];
        let mut col = vec![F::zero(); 2 * k];
        for (c, sign) in [(i, F::one()), (j, -F::one())] {
            let contact = &g.contacts[c];
            let f = [d[0].clone() * &sign, d[1].clone() * &sign];
            let n = &contact.normal;
            let t = contact.tangent();
            let nn = contact.normal_norm2();
            col[2 * c] = (f[0].clone() * &t[0] + f[1].clone() * &t[1]) / &nn;
            col[2 * c + 1] = (f[0].clone() * &n[0] + f[1].clone() * &n[1]) / &nn;
        }
        let Some(first) = col.iter().find(|x| !x.is_zero()).cloned() else {
            continue; // two contacts at one point
        };
        let scale = first.abs();
        let col: Vec<F> = col.into_iter().map(|x| x / &scale).collect();
        let mut trial = out.clone();
        trial.push(col.clone());
        if rank(&trial) == trial.len() {
            out.push(col);
        }
    }
    if out.len() < m {
        return Err(PlotError::at(
            "basis",
            format!(
                "the pairwise squeeze forces span only {} of the {m} dimensions of the kernel (the contacts are collinear or coincide); use --basis kernel",
                out.len()
            ),
        ));
    }
    Ok(out)
}

/// ν with E ν = y − y₀, exactly (E has full column rank and y − y₀ ∈ range E).
pub fn nu_of<F: OrderedField>(e: &[Vec<F>], y: &[F], y0: &[F]) -> Option<Vec<F>> {
    let m = e.len();
    let d: Vec<F> = y.iter().zip(y0).map(|(a, b)| a.clone() - b).collect();
    let dot = |a: &[F], b: &[F]| {
        a.iter()
            .zip(b)
            .fold(F::zero(), |s, (x, y)| s + x.clone() * y)
    };
    let gram: Vec<Vec<F>> = (0..m)
        .map(|a| (0..m).map(|b| dot(&e[a], &e[b])).collect())
        .collect();
    let rhs: Vec<F> = (0..m).map(|a| dot(&e[a], &d)).collect();
    let nu = solve_square(&gram, &rhs)?;
    // Exactly on U: E ν must reproduce y − y₀.
    let back_ok = (0..d.len()).all(|r| {
        let s = (0..m).fold(F::zero(), |s, c| s + e[c][r].clone() * &nu[c]);
        s == d[r]
    });
    back_ok.then_some(nu)
}

/// `(0, 0, 1, √3, −1, √3)`
pub fn column_label<F: OrderedField>(c: &[F]) -> String {
    let parts: Vec<String> = c.iter().map(pretty::label).collect();
    format!("({})", parts.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;
    use polybound_exact::{parse_number, Quadratic};
    use polybound_model::parse_grasp;

    fn q(t: &str) -> Quadratic {
        parse_number(t).unwrap().value
    }

    fn example3() -> Grasp<Quadratic> {
        parse_grasp(include_str!("../../../fixtures/paper/example3.json")).unwrap()
    }

    #[test]
    fn squeeze_basis_of_the_triangle_is_the_papers_eq_15() {
        let g = example3();
        let gm = GraspMatrix::new(&polybound_core::point_contacts(&g));
        let b = choose(&g, &gm, BasisChoice::Squeeze).unwrap();
        let r3 = "sqrt(3)";
        let paper = [
            ["0", "0", "1", r3, "-1", r3],
            ["-1", r3, "0", "0", "1", r3],
            ["1", r3, "-1", r3, "0", "0"],
        ];
        for (col, want) in b.columns.iter().zip(paper) {
            let want: Vec<Quadratic> = want.iter().map(|t| q(t)).collect();
            assert_eq!(col, &want);
        }
    }

    #[test]
    fn squeeze_basis_of_example_4_is_the_papers() {
        let g = parse_grasp(include_str!("../../../fixtures/paper/example4.json")).unwrap();
        let gm = GraspMatrix::new(&polybound_core::point_contacts(&g));
        let b = choose(&g, &gm, BasisChoice::Squeeze).unwrap();
        let want: Vec<Quadratic> = ["1", "1", "-1", "1"].iter().map(|t| q(t)).collect();
        assert_eq!(b.columns, vec![want]);
    }

    #[test]
    fn nu_inverts_the_parametrisation() {
        let g = example3();
        let gm = GraspMatrix::new(&polybound_core::point_contacts(&g));
        let b = choose(&g, &gm, BasisChoice::Kernel).unwrap();
        let nu = [q("1/2"), q("-sqrt(3)"), q("2")];
        let y0 = vec![q("-1/3"), q("0"), q("-1/3"), q("0"), q("-1/3"), q("0")];
        let y: Vec<Quadratic> = (0..6)
            .map(|r| (0..3).fold(y0[r].clone(), |s, c| s + b.columns[c][r].clone() * &nu[c]))
            .collect();
        assert_eq!(nu_of(&b.columns, &y, &y0).unwrap(), nu.to_vec());
    }

    #[test]
    fn collinear_contacts_have_no_squeeze_basis() {
        let g = parse_grasp(
            r#"{"contacts": [
                {"position": [0, 0], "normal": [0, 1]},
                {"position": [1, 0], "normal": [0, 1]},
                {"position": [2, 0], "normal": [0, 1]}],
                "wrench": [0, -1, 0]}"#,
        )
        .unwrap();
        let g: Grasp<polybound_exact::Rational> = g.convert().unwrap();
        let gm = GraspMatrix::new(&polybound_core::point_contacts(&g));
        let e = choose(&g, &gm, BasisChoice::Squeeze).err().unwrap();
        assert_eq!(e.field, "basis");
        assert!(e.message.contains("span only 2 of the 3"), "{}", e.message);
    }
}
