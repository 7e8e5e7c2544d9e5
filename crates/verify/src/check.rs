//! The re-derivation itself. Every mismatch is reported with the certificate field it is
//! about (`vertices[4].force_change[2]`, 0-based like JSON paths; the indices *inside* a
//! certificate — `wrench_vertex`, `contact`, `…_at`, `witness.vertex` — are 1-based).

use crate::linalg::{cramer2, cramer3, rank};
use crate::shared::{complete, invalid, same_wrench_vertices, show, verdict, Problem};
use crate::{Unreadable, Verdict};
use polybound_exact::{parse_value, OrderedField, Quadratic, Rational};
use polybound_model::report::Certificate;
use polybound_model::{coordinate_labels, parse_grasp, Grasp, WrenchSet};
use std::collections::{BTreeMap, BTreeSet};

/// What a valid certificate was found to contain.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Summary {
    pub contacts: usize,
    pub wrench_vertices: usize,
    pub vertices: usize,
    /// Bases solved while proving completeness.
    pub bases: usize,
    pub verdict: String,
    pub min_preload_scale: Option<String>,
}

pub fn certificate(c: &Certificate) -> Result<Verdict, Unreadable> {
    let text = serde_json::to_string(&c.input).expect("a JSON value serializes");
    let grasp = match parse_grasp(&text) {
        Ok(g) => g,
        Err(e) => {
            return Ok(Verdict::Invalid(format!(
                "input: the embedded grasp file is not valid: {e}"
            )))
        }
    };
    let result = match grasp.radicand {
        None => in_field::<Rational>(c, &grasp),
        Some(_) => in_field::<Quadratic>(c, &grasp),
    };
    verdict(result)
}

/// A value of the certificate, in the field `F`. Computed values may be longer than any
/// input number, so they are read with the limits of printed values (`parse_value`); the
/// text is quoted on one line (`polybound_model::json::quoted`).
fn num<F: OrderedField>(s: &str, field: &str) -> Result<F, Problem> {
    let shown = polybound_model::json::quoted(s);
    let p = parse_value(s.trim()).map_err(|e| {
        Problem::Unreadable(format!("{field}: `{shown}` is not an exact number: {e}"))
    })?;
    F::from_quadratic(&p.value).ok_or_else(|| {
        Problem::Invalid(format!(
            "{field}: `{shown}` is not in the certificate's field"
        ))
    })
}

fn nums<F: OrderedField>(v: &[String], len: usize, field: &str) -> Result<Vec<F>, Problem> {
    if v.len() != len {
        return Err(Problem::Unreadable(format!(
            "{field}: expected {len} values, found {}",
            v.len()
        )));
    }
    v.iter()
        .enumerate()
        .map(|(i, s)| num(s, &format!("{field}[{i}]")))
        .collect()
}

/// Ḡ by columns: t_i = (n_y, −n_x) then n_i; column of v at p is (v_x, v_y, p_x v_y − p_y v_x).
fn columns<F: OrderedField>(g: &Grasp<F>) -> Vec<[F; 3]> {
    let mut out = Vec::new();
    for c in &g.contacts {
        let n = &c.normal;
        let t = [n[1].clone(), -n[0].clone()];
        for v in [t, n.clone()] {
            let tau = c.position[0].clone() * &v[1] - c.position[1].clone() * &v[0];
            out.push([v[0].clone(), v[1].clone(), tau]);
        }
    }
    out
}

/// The vertices of the file's wrench set, distinct.
fn wrench_vertices<F: OrderedField>(w: &WrenchSet<F>) -> Vec<[F; 3]> {
    let mut all: Vec<[F; 3]> = match w {
        WrenchSet::Single(x) => vec![x.clone()],
        WrenchSet::Hull(xs) => xs.clone(),
        WrenchSet::Box { center, half_width } => {
            let mut v = Vec::new();
            for sx in [-1i64, 1] {
                for sy in [-1i64, 1] {
                    for st in [-1i64, 1] {
                        let s = [sx, sy, st];
                        v.push(std::array::from_fn(|a| {
                            center[a].clone() + F::from_i64(s[a]) * &half_width[a]
                        }));
                    }
                }
            }
            v
        }
    };
    let mut seen = BTreeSet::new();
    all.retain(|x| seen.insert(x.clone()));
    all
}

fn apply<F: OrderedField>(cols: &[[F; 3]], y: &[F]) -> [F; 3] {
    let mut out = [F::zero(), F::zero(), F::zero()];
    for (c, v) in cols.iter().zip(y) {
        for r in 0..3 {
            out[r] = out[r].clone() + c[r].clone() * v;
        }
    }
    out
}

fn neg3<F: OrderedField>(w: &[F; 3]) -> [F; 3] {
    [-w[0].clone(), -w[1].clone(), -w[2].clone()]
}

/// The basic solution of Ḡ_B y_B = −w for basis `b`, or `None` if its columns are
/// dependent. For rank 2 the two rows of the first nonzero 2×2 minor are solved and the
/// third is then checked (a wrench outside the range gives `Err`).
fn basic<F: OrderedField>(cols: &[[F; 3]], b: &[usize], w: &[F; 3]) -> Option<Result<Vec<F>, ()>> {
    let mw = neg3(w);
    let mut y = vec![F::zero(); cols.len()];
    match b {
        [a, bb, c] => {
            let x = cramer3([&cols[*a], &cols[*bb], &cols[*c]], &mw)?;
            let [xa, xb, xc] = x;
            y[*a] = xa;
            y[*bb] = xb;
            y[*c] = xc;
        }
        [a, bb] => {
            let x = [(0, 1), (0, 2), (1, 2)]
                .into_iter()
                .find_map(|rows| cramer2(&cols[*a], &cols[*bb], &mw, rows))?;
            let [xa, xb] = x;
            y[*a] = xa;
            y[*bb] = xb;
        }
        _ => return None,
    }
    let back = apply(cols, &y);
    Some(if back == mw { Ok(y) } else { Err(()) })
}

/// The three closed-cone slacks of (f_t, f_n) with friction μ, in the order and with the
/// names the certificate uses.
fn slacks<F: OrderedField>(mu: &F, ft: &F, fnn: &F) -> [(&'static str, F); 3] {
    [
        ("f_n >= 0", fnn.clone()),
        ("f_t <= mu*f_n", mu.clone() * fnn - ft),
        ("-f_t <= mu*f_n", mu.clone() * fnn + ft),
    ]
}

fn in_field<F: OrderedField>(c: &Certificate, g: &Grasp<Quadratic>) -> Result<Summary, Problem> {
    let gf: Grasp<F> = g
        .convert()
        .ok_or_else(|| Problem::Invalid("input: a value outside the file's field".into()))?;
    let k = gf.contacts.len();
    let n = 2 * k;
    if c.field != g.field_name() {
        return invalid(format!(
            "field: the input computes in {}, the certificate says {}",
            g.field_name(),
            c.field
        ));
    }
    let labels = coordinate_labels(k);
    if c.coordinates != labels {
        return invalid(format!("coordinates: expected {}", labels.join(" ")));
    }
    let cols = columns(&gf);
    let rows: Vec<Vec<F>> = (0..3)
        .map(|r| cols.iter().map(|col| col[r].clone()).collect())
        .collect();
    let rk = rank(&rows);
    if c.rank != rk {
        return invalid(format!(
            "rank: the grasp matrix has rank {rk}, the certificate says {}",
            c.rank
        ));
    }

    // μ and the preload.
    if c.friction.len() != k {
        return invalid(format!(
            "friction: {k} contacts, {} values",
            c.friction.len()
        ));
    }
    let mut mu = Vec::with_capacity(k);
    for (i, ct) in gf.contacts.iter().enumerate() {
        let Some(m) = &ct.friction else {
            return invalid(format!(
                "input: contacts[{i}].friction is missing, so the file cannot be signed off"
            ));
        };
        if num::<F>(&c.friction[i], &format!("friction[{i}]"))? != *m {
            return invalid(format!(
                "friction[{i}]: the input gives {m}, the certificate says {}",
                c.friction[i]
            ));
        }
        mu.push(m.clone());
    }
    let f0: Vec<[F; 2]> = gf
        .preload
        .clone()
        .unwrap_or_else(|| vec![[F::zero(), F::zero()]; k]);
    if c.preload.len() != k {
        return invalid(format!(
            "preload: {k} contacts, {} entries",
            c.preload.len()
        ));
    }
    for (i, (given, text)) in f0.iter().zip(&c.preload).enumerate() {
        let listed = nums::<F>(text, 2, &format!("preload[{i}]"))?;
        if listed[..] != given[..] {
            return invalid(format!(
                "preload[{i}]: the input gives {}, the certificate says {}",
                show(given),
                show(&listed)
            ));
        }
    }
    let flat: Vec<F> = f0.iter().flat_map(|p| p.iter().cloned()).collect();
    if apply(&cols, &flat).iter().any(|x| !x.is_zero()) {
        return invalid("input: the preload is not in equilibrium");
    }

    // Wrench vertices: the same set, each listed once.
    let listed_ws = same_wrench_vertices(
        c.wrench_vertices.iter().enumerate().map(|(i, w)| {
            let v = nums::<F>(w, 3, &format!("wrench_vertices[{i}]"))?;
            Ok([v[0].clone(), v[1].clone(), v[2].clone()])
        }),
        &wrench_vertices(&gf.wrench),
        "input",
    )?;

    // Listed vertices re-solved from their bases.
    let mut listed: Vec<Vec<F>> = Vec::with_capacity(c.vertices.len());
    let mut by_wrench: Vec<BTreeMap<Vec<F>, usize>> = vec![BTreeMap::new(); listed_ws.len()];
    for (vi, v) in c.vertices.iter().enumerate() {
        let at = format!("vertices[{vi}]");
        if v.wrench_vertex == 0 || v.wrench_vertex > listed_ws.len() {
            return invalid(format!(
                "{at}.wrench_vertex: {} is not in 1..{}",
                v.wrench_vertex,
                listed_ws.len()
            ));
        }
        let r = v.wrench_vertex - 1;
        let y = nums::<F>(&v.force_change, n, &format!("{at}.force_change"))?;
        let mut basis = Vec::new();
        for l in &v.basis {
            match labels.iter().position(|x| x == l) {
                Some(j) if !basis.contains(&j) => basis.push(j),
                _ => {
                    return invalid(format!(
                        "{at}.basis: `{l}` is not a coordinate label, or is repeated"
                    ))
                }
            }
        }
        if basis.len() != rk {
            return invalid(format!(
                "{at}.basis: a basis has {rk} columns (the rank), found {}",
                basis.len()
            ));
        }
        basis.sort_unstable();
        let solved = match basic(&cols, &basis, &listed_ws[r]) {
            None => {
                return invalid(format!(
                    "{at}.basis: the columns {} are linearly dependent",
                    v.basis.join(", ")
                ))
            }
            Some(Err(())) => {
                return invalid(format!(
                    "{at}: wrench vertex {} is outside the range of the grasp matrix",
                    v.wrench_vertex
                ))
            }
            Some(Ok(s)) => s,
        };
        if let Some(j) = (0..n).find(|&j| solved[j] != y[j]) {
            return invalid(format!(
                "{at}.force_change[{j}]: the certificate says {}, but basis ({}) at wrench vertex {} gives {}",
                v.force_change[j],
                v.basis.join(", "),
                v.wrench_vertex,
                solved[j]
            ));
        }
        if by_wrench[r].insert(y.clone(), vi).is_some() {
            return invalid(format!("{at}: the same vertex is listed twice"));
        }
        listed.push(y);
    }

    // Completeness: every basis at every wrench vertex gives a listed vertex.
    let all: Vec<usize> = (0..n).collect();
    let bases = complete(&listed_ws, &all, rk, &labels, &by_wrench, |b, w| {
        basic(&cols, b, w)
    })?;

    // Extremes.
    if c.contacts.len() != k {
        return invalid(format!(
            "contacts: {k} contacts, {} entries",
            c.contacts.len()
        ));
    }
    for (i, e) in c.contacts.iter().enumerate() {
        let at = format!("contacts[{i}]");
        if e.contact != i + 1 {
            return invalid(format!("{at}.contact: expected {}", i + 1));
        }
        let m = listed
            .iter()
            .map(|y| y[2 * i + 1].clone())
            .min()
            .expect("vertices exist");
        let big = listed
            .iter()
            .map(|y| y[2 * i].abs())
            .max()
            .expect("vertices exist");
        let cm = num::<F>(&e.min_normal_change, &format!("{at}.min_normal_change"))?;
        let cb = num::<F>(
            &e.max_tangential_change,
            &format!("{at}.max_tangential_change"),
        )?;
        if cm != m {
            return invalid(format!(
                "{at}.min_normal_change: the certificate says {}, the listed vertices give {m}",
                e.min_normal_change
            ));
        }
        if cb != big {
            return invalid(format!(
                "{at}.max_tangential_change: the certificate says {}, the listed vertices give {big}",
                e.max_tangential_change
            ));
        }
        let attains = |idx: usize, f: &dyn Fn(&Vec<F>) -> bool| {
            idx >= 1 && idx <= listed.len() && f(&listed[idx - 1])
        };
        if !attains(e.min_normal_change_at, &|y| y[2 * i + 1] == m) {
            return invalid(format!(
                "{at}.min_normal_change_at: vertex {} does not attain {m}",
                e.min_normal_change_at
            ));
        }
        if !attains(e.max_tangential_change_at, &|y| y[2 * i].abs() == big) {
            return invalid(format!(
                "{at}.max_tangential_change_at: vertex {} does not attain {big}",
                e.max_tangential_change_at
            ));
        }
    }

    // Verdict and least scale, with the input's μ and preload.
    let mut fails = false;
    let mut lower = F::zero();
    let mut upper: Option<F> = None;
    let mut scale_exists = true;
    for y in &listed {
        for i in 0..k {
            let ft = f0[i][0].clone() + &y[2 * i];
            let fnn = f0[i][1].clone() + &y[2 * i + 1];
            let at_f = slacks(&mu[i], &ft, &fnn);
            let at_f0 = slacks(&mu[i], &f0[i][0], &f0[i][1]);
            let at_y = slacks(&mu[i], &y[2 * i], &y[2 * i + 1]);
            for q in 0..3 {
                fails |= at_f[q].1.is_negative();
                let (a, b) = (&at_f0[q].1, &at_y[q].1);
                if a.is_zero() {
                    scale_exists &= !b.is_negative();
                } else {
                    let ratio = -b.clone() / a;
                    if a.is_positive() {
                        if ratio > lower {
                            lower = ratio;
                        }
                    } else if !matches!(&upper, Some(u) if *u <= ratio) {
                        upper = Some(ratio);
                    }
                }
            }
        }
    }
    let verdict = if fails { "fail" } else { "pass" };
    if c.verdict != verdict {
        return invalid(format!(
            "verdict: the certificate says {:?}, the listed vertices give {verdict:?}",
            c.verdict
        ));
    }
    match (&c.witness, fails) {
        (Some(_), false) => return invalid("witness: a passing certificate has no witness"),
        (None, true) => return invalid("witness: a failing certificate needs a witness"),
        (Some(w), true) => {
            if w.vertex == 0 || w.vertex > listed.len() || w.contact == 0 || w.contact > k {
                return invalid("witness: vertex or contact out of range");
            }
            let (y, i) = (&listed[w.vertex - 1], w.contact - 1);
            let ft = f0[i][0].clone() + &y[2 * i];
            let fnn = f0[i][1].clone() + &y[2 * i + 1];
            let Some((_, s)) = slacks(&mu[i], &ft, &fnn)
                .into_iter()
                .find(|(name, _)| *name == w.inequality)
            else {
                return invalid(format!(
                    "witness.inequality: {:?} is not one of the cone's inequalities",
                    w.inequality
                ));
            };
            if num::<F>(&w.value, "witness.value")? != s || !s.is_negative() {
                return invalid(format!(
                    "witness.value: the certificate says {}, the slack of {} at contact {} of vertex {} is {s}",
                    w.value, w.inequality, w.contact, w.vertex
                ));
            }
        }
        (None, false) => {}
    }
    let scale = match (&upper, scale_exists) {
        (_, false) => None,
        (Some(u), true) if *u < lower => None,
        _ => Some(lower),
    };
    let listed_scale = match &c.min_preload_scale {
        None => None,
        Some(s) => Some(num::<F>(s, "min_preload_scale")?),
    };
    if listed_scale != scale {
        let show_opt = |v: &Option<F>| v.as_ref().map_or("null".to_string(), |x| x.exact_string());
        return invalid(format!(
            "min_preload_scale: the certificate says {}, the listed vertices give {}",
            show_opt(&listed_scale),
            show_opt(&scale)
        ));
    }
    Ok(Summary {
        contacts: k,
        wrench_vertices: listed_ws.len(),
        vertices: listed.len(),
        bases,
        verdict: verdict.to_string(),
        min_preload_scale: scale.map(|x| x.exact_string()),
    })
}
