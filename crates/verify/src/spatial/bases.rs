//! The enumeration of candidate bases: every r-subset of the active columns, in lexicographic
//! order.

/// Calls `f` on every r-subset of `items` in lexicographic order; stops at the first `Err`.
pub(super) fn each_subset<E>(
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
