//! The re-check of a parsed three-dimensional certificate against its embedded grasp, steps
//! 1–6 of the `spatial` module doc: rank, μ and cones, preload, wrench vertices, every listed
//! vertex re-solved from its basis, completeness over all bases, the extremes, the verdict and
//! the witness.

use super::cones::slacks;
use super::linalg::{apply, basic, columns, dot, rank};
use super::parse::{
    array, get, index, num, nums, read_directions, read_grasp, text, vec6, Cone, Grasp,
};
use crate::check::Summary;
use crate::shared::{complete, invalid, same_wrench_vertices, show, Problem};
use polybound_exact::OrderedField;
use serde_json::Value;
use std::cmp::Ordering;
use std::collections::BTreeMap;

pub(super) fn in_field<F: OrderedField>(c: &Value, d: Option<u64>) -> Result<Summary, Problem> {
    let g: Grasp<F> = read_grasp(get(c, "grasp", "")?, d)?;
    let k = g.contacts.len();
    let n = 3 * k;
    let labels: Vec<String> = (1..=k)
        .flat_map(|i| [format!("u{i}"), format!("v{i}"), format!("n{i}")])
        .collect();
    let listed_labels: Vec<&str> = array(get(c, "coordinates", "")?, "coordinates")?
        .iter()
        .map(|v| v.as_str().unwrap_or(""))
        .collect();
    if listed_labels != labels {
        return invalid(format!("coordinates: expected {}", labels.join(" ")));
    }
    let dirs: Vec<[F; 2]> = match g.contacts.iter().find_map(|c| match c.cone {
        Cone::Pyramid(_, s) => Some(s),
        _ => None,
    }) {
        Some(sides) => read_directions(get(c, "pyramid_directions", "")?, sides, d)?,
        None => Vec::new(),
    };
    let (cols, active) = columns(&g);
    let rk = rank(&cols);
    let listed_rank = index(get(c, "rank", "")?, "rank")?;
    if listed_rank != rk {
        return invalid(format!(
            "rank: the grasp matrix has rank {rk}, the certificate says {listed_rank}"
        ));
    }

    // μ (null for a frictionless contact), cone names and the preload.
    let fr = array(get(c, "friction", "")?, "friction")?;
    if fr.len() != k {
        return invalid(format!("friction: {k} contacts, {} values", fr.len()));
    }
    let cones = array(get(c, "cones", "")?, "cones")?;
    if cones.len() != k {
        return invalid(format!("cones: {k} contacts, {} values", cones.len()));
    }
    for (i, ct) in g.contacts.iter().enumerate() {
        let (mu, name) = match &ct.cone {
            Cone::Frictionless => (None, "frictionless".to_string()),
            Cone::Circular(m) => (Some(m), "circular".to_string()),
            Cone::Pyramid(m, s) => (Some(m), format!("pyramid {s}")),
        };
        let listed = match &fr[i] {
            Value::Null => None,
            v => Some(num::<F>(v, d, &format!("friction[{i}]"))?),
        };
        if listed.as_ref() != mu {
            return invalid(format!(
                "friction[{i}]: the grasp gives {}, the certificate says {}",
                mu.map_or("none (frictionless)".into(), |m| m.exact_string()),
                fr[i]
            ));
        }
        if cones[i].as_str() != Some(name.as_str()) {
            return invalid(format!(
                "cones[{i}]: the grasp's cone is `{name}`, the certificate says {}",
                cones[i]
            ));
        }
    }
    let pre = array(get(c, "preload", "")?, "preload")?;
    if pre.len() != k {
        return invalid(format!("preload: {k} contacts, {} entries", pre.len()));
    }
    for (i, (given, v)) in g.preload.iter().zip(pre).enumerate() {
        let listed = nums::<F>(v, 3, d, &format!("preload[{i}]"))?;
        if listed[..] != given[..] {
            return invalid(format!(
                "preload[{i}]: the grasp gives {}, the certificate says {}",
                show(given),
                show(&listed)
            ));
        }
    }
    let flat: Vec<F> = g.preload.iter().flat_map(|p| p.iter().cloned()).collect();
    if apply(&cols, &flat).iter().any(|x| !x.is_zero()) {
        return invalid(
            "grasp.preload: not in equilibrium (the grasp matrix times the preload is not 0)",
        );
    }

    // Wrench vertices: the same set, each once.
    let ws = same_wrench_vertices(
        array(get(c, "wrench_vertices", "")?, "wrench_vertices")?
            .iter()
            .enumerate()
            .map(|(i, w)| vec6(w, d, &format!("wrench_vertices[{i}]"))),
        &g.wrench_vertices,
        "grasp",
    )?;

    // Listed vertices, re-solved from their bases.
    let mut listed: Vec<Vec<F>> = Vec::new();
    let mut by_wrench: Vec<BTreeMap<Vec<F>, usize>> = vec![BTreeMap::new(); ws.len()];
    for (vi, v) in array(get(c, "vertices", "")?, "vertices")?
        .iter()
        .enumerate()
    {
        let at = format!("vertices[{vi}]");
        let wv = index(
            get(v, "wrench_vertex", &at)?,
            &format!("{at}.wrench_vertex"),
        )?;
        if wv == 0 || wv > ws.len() {
            return invalid(format!(
                "{at}.wrench_vertex: {wv} is not in 1..{}",
                ws.len()
            ));
        }
        let y = nums::<F>(
            get(v, "force_change", &at)?,
            n,
            d,
            &format!("{at}.force_change"),
        )?;
        let mut basis = Vec::new();
        let names = array(get(v, "basis", &at)?, &format!("{at}.basis"))?;
        for l in names {
            let l = l.as_str().unwrap_or("");
            match labels.iter().position(|x| x == l) {
                Some(j) if active[j] && !basis.contains(&j) => basis.push(j),
                _ => {
                    return invalid(format!(
                    "{at}.basis: `{l}` is not a coordinate label a basis may use, or is repeated"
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
        let solved = match basic(&cols, &basis, &ws[wv - 1]) {
            None => return invalid(format!("{at}.basis: its columns are linearly dependent")),
            Some(Err(())) => {
                return invalid(format!(
                    "{at}: wrench vertex {wv} is outside the range of the grasp matrix"
                ))
            }
            Some(Ok(s)) => s,
        };
        if let Some(j) = (0..n).find(|&j| solved[j] != y[j]) {
            return invalid(format!(
                "{at}.force_change[{j}]: the certificate says {}, but its basis at wrench vertex {wv} gives {}",
                y[j], solved[j]
            ));
        }
        if by_wrench[wv - 1].insert(y.clone(), vi).is_some() {
            return invalid(format!("{at}: the same vertex is listed twice"));
        }
        listed.push(y);
    }

    // Completeness: every basis at every wrench vertex gives a listed vertex.
    let usable: Vec<usize> = (0..n).filter(|&j| active[j]).collect();
    let bases = complete(&ws, &usable, rk, &labels, &by_wrench, |b, w| {
        basic(&cols, b, w)
    })?;

    // Extremes: min Δα_n and max |Δf_t|² per contact, attained at the stated vertices.
    let ext = array(get(c, "contacts", "")?, "contacts")?;
    if ext.len() != k {
        return invalid(format!("contacts: {k} contacts, {} entries", ext.len()));
    }
    for (i, e) in ext.iter().enumerate() {
        let at = format!("contacts[{i}]");
        if index(get(e, "contact", &at)?, &format!("{at}.contact"))? != i + 1 {
            return invalid(format!("{at}.contact: expected {}", i + 1));
        }
        let [u, v, _] = &g.contacts[i].frame;
        let (uu, vv) = (dot(u, u), dot(v, v));
        let tangential = |y: &Vec<F>| {
            uu.clone() * &y[3 * i] * &y[3 * i] + vv.clone() * &y[3 * i + 1] * &y[3 * i + 1]
        };
        let m = listed
            .iter()
            .map(|y| y[3 * i + 2].clone())
            .min()
            .expect("vertices exist");
        let big = listed.iter().map(tangential).max().expect("vertices exist");
        for (key, want, of) in [
            (
                "min_normal_change",
                &m,
                &(|y: &Vec<F>| y[3 * i + 2].clone()) as &dyn Fn(&Vec<F>) -> F,
            ),
            (
                "max_tangential_change_squared",
                &big,
                &tangential as &dyn Fn(&Vec<F>) -> F,
            ),
        ] {
            let said = num::<F>(get(e, key, &at)?, d, &format!("{at}.{key}"))?;
            if said != *want {
                return invalid(format!(
                    "{at}.{key}: the certificate says {said}, the listed vertices give {want}"
                ));
            }
            let key_at = format!("{key}_at");
            let idx = index(get(e, &key_at, &at)?, &format!("{at}.{key_at}"))?;
            if idx == 0 || idx > listed.len() || of(&listed[idx - 1]) != *want {
                return invalid(format!(
                    "{at}.{key_at}: vertex {idx} does not attain {want}"
                ));
            }
        }
    }

    // The verdict: f0 + y in every closed cone at every listed vertex.
    let mut fails = false;
    for y in &listed {
        for (i, ct) in g.contacts.iter().enumerate() {
            let f: [F; 3] = std::array::from_fn(|a| g.preload[i][a].clone() + &y[3 * i + a]);
            fails |= slacks(&ct.cone, &ct.frame, &dirs, &f)
                .iter()
                .any(|(_, sign, _)| *sign == Ordering::Less);
        }
    }
    let verdict = if fails { "fail" } else { "pass" };
    let said = text(c, "verdict")?;
    if said != verdict {
        return invalid(format!(
            "verdict: the certificate says {said:?}, the listed vertices give {verdict:?}"
        ));
    }
    match (get(c, "witness", "")?, fails) {
        (Value::Null, false) => {}
        (Value::Null, true) => return invalid("witness: a failing certificate needs a witness"),
        (_, false) => return invalid("witness: a passing certificate has no witness"),
        (w, true) => {
            let vx = index(get(w, "vertex", "witness")?, "witness.vertex")?;
            let ci = index(get(w, "contact", "witness")?, "witness.contact")?;
            if vx == 0 || vx > listed.len() || ci == 0 || ci > k {
                return invalid("witness: vertex or contact out of range");
            }
            let (y, i) = (&listed[vx - 1], ci - 1);
            let f: [F; 3] = std::array::from_fn(|a| g.preload[i][a].clone() + &y[3 * i + a]);
            let ineq = get(w, "inequality", "witness")?.as_str().unwrap_or("");
            let ct = &g.contacts[i];
            let Some((_, sign, value)) = slacks(&ct.cone, &ct.frame, &dirs, &f)
                .into_iter()
                .find(|(name, _, _)| name == ineq)
            else {
                return invalid(format!(
                    "witness.inequality: {ineq:?} is not one of contact {ci}'s cone inequalities"
                ));
            };
            if sign != Ordering::Less {
                return invalid(format!(
                    "witness: {ineq} holds at contact {ci} of vertex {vx}: no violation"
                ));
            }
            let said = match get(w, "value", "witness")? {
                Value::Null => None,
                x => Some(num::<F>(x, d, "witness.value")?),
            };
            if said != value {
                let shown =
                    |v: &Option<F>| v.as_ref().map_or("null".to_string(), |x| x.exact_string());
                return invalid(format!(
                    "witness.value: the certificate says {}, the slack of {ineq} at contact {ci} of vertex {vx} is {}",
                    shown(&said),
                    shown(&value)
                ));
            }
        }
    }
    Ok(Summary {
        contacts: k,
        wrench_vertices: ws.len(),
        vertices: listed.len(),
        bases,
        verdict: verdict.to_string(),
        min_preload_scale: None,
    })
}
