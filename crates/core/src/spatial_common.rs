//! What every three-dimensional report shares: the engine's view of a
//! [`Grasp3`], coordinate labels, the balance test with its error.

use crate::CoreError;
use polybound_exact::{OrderedField, Quadratic};
use polybound_geometry::{GraspMatrix, SpatialContact};
use polybound_model::spatial::{Grasp3, Wrench6};

/// The engine's view of the contacts.
pub fn engine_contacts<F: OrderedField>(g: &Grasp3<F>) -> Vec<SpatialContact<F>> {
    g.contacts
        .iter()
        .map(|c| SpatialContact {
            position: c.position.clone(),
            normal: c.normal.clone(),
            tangents: c.tangents.clone(),
            frictionless: c.frictionless,
        })
        .collect()
}

/// Ḡ (6 × 3k) of the file.
pub fn grasp_matrix3<F: OrderedField>(g: &Grasp3<F>) -> GraspMatrix<F, 6> {
    GraspMatrix::spatial(&engine_contacts(g))
}

/// Coordinate labels of docs/spatial.md: `u1, v1, n1, u2, …`.
pub fn labels3(k: usize) -> Vec<String> {
    (1..=k)
        .flat_map(|i| [format!("u{i}"), format!("v{i}"), format!("n{i}")])
        .collect()
}

/// Every wrench vertex must be balanced by the contacts; the error names the first that
/// is not (`field` is the file's wrench key, e.g. `wrench` or `wrenches[2]`).
pub fn require_balanced<F: OrderedField>(
    g: &GraspMatrix<F, 6>,
    w: &[F; 6],
    field: &str,
) -> Result<(), CoreError> {
    if g.balances(w) {
        Ok(())
    } else {
        Err(CoreError::at(
            field,
            format!(
                "the contacts cannot balance this wrench (rank of the grasp matrix is {}, and \
                 the wrench is not in its range)",
                g.rank()
            ),
        ))
    }
}

/// Ḡ and the wrench `w` in the field F (the file's field, chosen by the caller), `w`
/// balanced (else the error names `field`): what every exact 3-D `bound` computation starts
/// from.
pub fn balanced_in<F: OrderedField>(
    g: &Grasp3<Quadratic>,
    w: &Wrench6<Quadratic>,
    field: &str,
) -> Result<(GraspMatrix<F, 6>, [F; 6]), CoreError> {
    let gf: Grasp3<F> = g
        .convert()
        .ok_or_else(|| CoreError::at("", "internal: value outside the file's field"))?;
    let wf: [F; 6] = std::array::from_fn(|i| F::from_quadratic(&w[i]).expect("same field"));
    let gm = grasp_matrix3(&gf);
    require_balanced(&gm, &wf, field)?;
    Ok((gm, wf))
}
