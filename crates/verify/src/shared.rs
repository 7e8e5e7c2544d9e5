//! What the planar and the spatial verifier do alike, written once: the two ways a
//! certificate fails, how a vector is shown in a message, the enumeration of candidate
//! bases, and the two checks that do not depend on the dimension (the listed wrench vertices
//! are the input's, each once; every basis at every wrench vertex gives a listed vertex).

use crate::{Summary, Unreadable, Verdict};
use polybound_exact::OrderedField;
use std::collections::BTreeMap;

/// Why a certificate is not accepted: its text cannot be read (an error, exit 2), or it is
/// read and something in it is wrong (the verdict `invalid`).
pub(crate) enum Problem {
    Unreadable(String),
    Invalid(String),
}

pub(crate) fn invalid<T>(msg: impl Into<String>) -> Result<T, Problem> {
    Err(Problem::Invalid(msg.into()))
}

pub(crate) fn unreadable<T>(msg: impl Into<String>) -> Result<T, Problem> {
    Err(Problem::Unreadable(msg.into()))
}

/// The outcome of a re-check as the crate's entry points return it.
pub(crate) fn verdict(result: Result<Summary, Problem>) -> Result<Verdict, Unreadable> {
    match result {
        Ok(s) => Ok(Verdict::Valid(s)),
        Err(Problem::Invalid(m)) => Ok(Verdict::Invalid(m)),
        Err(Problem::Unreadable(m)) => Err(Unreadable(m)),
    }
}

/// `(x, y, …)` with every value exact.
pub(crate) fn show<F: OrderedField>(v: &[F]) -> String {
    format!(
        "({})",
        v.iter()
            .map(|x| x.exact_string())
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// Calls `f` on every r-subset of `items` in lexicographic order; stops at the first `Err`.
pub(crate) fn each_subset<E>(
    items: &[usize],
    r: usize,
    mut f: impl FnMut(&[usize]) -> Result<(), E>,
) -> Result<(), E> {
    let n = items.len();
    if r > n {
        return Ok(());
    }
    let mut pick: Vec<usize> = (0..r).collect();
    let mut chosen = vec![0; r];
    loop {
        for (c, &p) in chosen.iter_mut().zip(&pick) {
            *c = items[p];
        }
        f(&chosen)?;
        let mut i = r;
        while i > 0 && pick[i - 1] == n - r + i - 1 {
            i -= 1;
        }
        if i == 0 {
            return Ok(());
        }
        pick[i - 1] += 1;
        for j in i..r {
            pick[j] = pick[j - 1] + 1;
        }
    }
}

/// The listed wrench vertices, checked to be the vertices `truth` of the `input`'s wrench
/// set, each listed once.
pub(crate) fn same_wrench_vertices<F: OrderedField, const W: usize>(
    listed: impl IntoIterator<Item = Result<[F; W], Problem>>,
    truth: &[[F; W]],
    input: &str,
) -> Result<Vec<[F; W]>, Problem> {
    let mut ws: Vec<[F; W]> = Vec::new();
    for (i, v) in listed.into_iter().enumerate() {
        let v = v?;
        if !truth.contains(&v) {
            return invalid(format!(
                "wrench_vertices[{i}]: {} is not a vertex of the {input}'s wrench set",
                show(&v)
            ));
        }
        if ws.contains(&v) {
            return invalid(format!("wrench_vertices[{i}]: listed twice"));
        }
        ws.push(v);
    }
    if let Some(w) = truth.iter().find(|w| !ws.contains(w)) {
        return invalid(format!(
            "wrench_vertices: the wrench set's vertex {} is missing",
            show(w)
        ));
    }
    Ok(ws)
}

/// Completeness: every `rank`-subset of `usable` at every wrench vertex whose columns are
/// independent gives (by `basic`) a vertex listed in `by_wrench` for that wrench vertex.
/// Returns the number of such bases.
pub(crate) fn complete<F: OrderedField, const W: usize>(
    ws: &[[F; W]],
    usable: &[usize],
    rank: usize,
    labels: &[String],
    by_wrench: &[BTreeMap<Vec<F>, usize>],
    basic: impl Fn(&[usize], &[F; W]) -> Option<Result<Vec<F>, ()>>,
) -> Result<usize, Problem> {
    let mut bases = 0usize;
    for (r, w) in ws.iter().enumerate() {
        each_subset(usable, rank, |b| match basic(b, w) {
            None => Ok(()),
            Some(Err(())) => invalid(format!(
                "wrench_vertices[{r}]: {} cannot be balanced by the contacts",
                show(w)
            )),
            Some(Ok(y)) => {
                bases += 1;
                if by_wrench[r].contains_key(&y) {
                    Ok(())
                } else {
                    invalid(format!(
                        "vertices: missing the vertex {} (basis {} at wrench vertex {})",
                        show(&y),
                        b.iter()
                            .map(|&j| labels[j].as_str())
                            .collect::<Vec<_>>()
                            .join(", "),
                        r + 1
                    ))
                }
            }
        })?;
        if by_wrench[r].is_empty() {
            return invalid(format!("vertices: none listed for wrench vertex {}", r + 1));
        }
    }
    Ok(bases)
}
