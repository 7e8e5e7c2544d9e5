//! Counts and extremes of P̄(w) for `bound --summary`, by the stream: the number of
//! vertices (distinct basic solutions) and, per coordinate, its least and greatest value
//! over them — over P̄(w) itself, since a linear function on a bounded union of polytopes
//! whose vertices are basic solutions attains its extremes at one. One pass over the
//! bases, O(n) memory besides the degenerate solutions.

use super::{deg_insert, Declined, DegMap};
use polybound_exact::OrderedField;
use polybound_kernel::{NotPrepared, Prepared, Stream, Sv};
use std::cmp::Ordering;

/// Counts and extremes (module doc).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StreamSummary<F> {
    pub vertex_count: usize,
    pub min: Vec<F>,
    pub max: Vec<F>,
}

#[derive(Clone)]
struct Extent<const W: usize> {
    produced: u64,
    nondegenerate: usize,
    /// Per coordinate: solutions (with repeats) having it in their support.
    with: Vec<u64>,
    min: Vec<Option<(Sv<W>, u8)>>,
    max: Vec<Option<(Sv<W>, u8)>>,
    degenerate: DegMap<W>,
}

impl<const W: usize> Extent<W> {
    fn new(n: usize) -> Self {
        Extent {
            produced: 0,
            nondegenerate: 0,
            with: vec![0; n],
            min: vec![None; n],
            max: vec![None; n],
            degenerate: DegMap::new(),
        }
    }

    fn fold(&mut self, s: &Stream<W>, v: &Sv<W>, t: usize) {
        let j = v.idx[t] as usize;
        if self.min[j].is_none_or(|(m, mt)| s.cmp_value(v, t, &m, mt as usize) == Ordering::Less) {
            self.min[j] = Some((*v, t as u8));
        }
        if self.max[j].is_none_or(|(m, mt)| s.cmp_value(v, t, &m, mt as usize) == Ordering::Greater)
        {
            self.max[j] = Some((*v, t as u8));
        }
    }

    fn add(&mut self, s: &Stream<W>, v: &Sv<W>) {
        self.produced += 1;
        if (v.len as usize) < v.rank as usize {
            deg_insert(s, &mut self.degenerate, *v);
        } else {
            self.nondegenerate += 1;
        }
        for t in 0..v.len as usize {
            self.with[v.idx[t] as usize] += 1;
            self.fold(s, v, t);
        }
    }

    fn merge(mut self, s: &Stream<W>, o: Extent<W>) -> Self {
        self.produced += o.produced;
        self.nondegenerate += o.nondegenerate;
        for j in 0..self.with.len() {
            self.with[j] += o.with[j];
            for (v, t) in [o.min[j], o.max[j]].into_iter().flatten() {
                self.fold(s, &v, t as usize);
            }
        }
        for (_, list) in o.degenerate {
            for v in list {
                deg_insert(s, &mut self.degenerate, v);
            }
        }
        self
    }
}

/// [`StreamSummary`] of Ḡ (columns, active coordinates) and one wrench w.
pub fn summary<F: OrderedField, const W: usize>(
    columns: &[[F; W]],
    active: &[bool],
    w: &[F; W],
) -> Result<StreamSummary<F>, Declined> {
    let prep = match Prepared::<W>::new(columns, active, std::slice::from_ref(w)) {
        Ok(p) => p,
        Err(NotPrepared::Unbalanced(r)) => return Err(Declined::Unbalanced(r)),
        Err(NotPrepared::Empty) => return Err(Declined::NotApplicable),
    };
    let n = prep.n;
    let s = Stream::new(prep);
    let e = s.fold(
        0,
        || Extent::new(n),
        |acc, v| acc.add(&s, v),
        |a, b| a.merge(&s, b),
    );
    let count = e.nondegenerate + e.degenerate.values().map(Vec::len).sum::<usize>();
    if count == 0 {
        return Err(Declined::NotApplicable);
    }
    let value = |x: Option<(Sv<W>, u8)>| -> Option<F> {
        let (v, t) = x?;
        let j = v.idx[t as usize];
        s.exact_values::<F>(&v)
            .into_iter()
            .find(|(i, _)| *i == j)
            .map(|(_, y)| y)
    };
    let (mut min, mut max) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for j in 0..n {
        // Some solution without j in its support has y_j = 0.
        let zero_seen = e.with[j] < e.produced;
        let pick = |v: Option<F>, better: Ordering| match v {
            Some(v) if !zero_seen || v.sign() == better => v,
            _ => F::zero(),
        };
        min.push(pick(value(e.min[j]), Ordering::Less));
        max.push(pick(value(e.max[j]), Ordering::Greater));
    }
    Ok(StreamSummary {
        vertex_count: count,
        min,
        max,
    })
}
