//! Independent re-check of a three-dimensional sign-off certificate (docs/spatial.md,
//! "Certificates"). Like the planar verifier it shares no code with the engine
//! (`polybound-geometry`, `polybound-signoff`,
//! `polybound-simplex`): it reads the certificate's embedded grasp with its own small reader
//! (numbers through `polybound-exact`'s grammar), and does everything else itself:
//!
//! 1. checks every contact frame (nonzero, pairwise orthogonal, right-handed) and builds Ḡ
//!    (6 × 3k; columns (v, p × v) for v = u_i, v_i, n_i; a frictionless contact's tangential
//!    columns are zero and no basis may use them);
//! 2. its rank, by its own fraction-free (Bareiss) elimination;
//! 3. μ, the preload (and Ḡ f0 = 0) and the wrench set's vertices;
//! 4. re-solves every listed vertex from its basis by Bareiss elimination of the 6 × r
//!    system Ḡ_B y_B = −w (the rows left over must vanish) and compares it value for value;
//! 5. completeness: every r-subset of the active columns at every wrench vertex is solved
//!    and its solution must be listed;
//! 6. its own cone test on f0 + y at every listed vertex: circular cones
//!    |u|²α_u² + |v|²α_v² ≤ μ²|n|²α_n², α_n ≥ 0 (exact: the frame is orthogonal), inscribed
//!    pyramids face by face, frictionless contacts α_n ≥ 0; the extremes, the verdict and the
//!    witness are recomputed and compared.
//!
//! Cost: O(r · C(a, rank)) eliminations of 6 × 7 matrices (a active columns, r wrench
//! vertices), plus O(#vertices · k · N) for the cone tests (N pyramid sides).
//!
//! Why one file: not yet split; candidates: the certificate reader (`header` … `read_grasp`,
//! `read_directions`), the exact linear algebra (`columns`, `bareiss`, `rank`, `basic`,
//! `apply`, `each_subset`), the cone signs (`sign_root`, `sign_two_roots`, `slacks`) and the
//! re-check itself (`in_field`, steps 1–6 above).

use crate::check::Summary;
use crate::{Unreadable, Verdict};
use polybound_exact::{parse_value, OrderedField, Quadratic, Rational};
use serde_json::Value;
use std::cmp::Ordering;
use std::collections::BTreeMap;

/// `true` when the certificate's text is a three-dimensional certificate (its top-level
/// `dimension` is 3). Unreadable text is not: the planar reader then reports why.
pub fn is_spatial(text: &str) -> bool {
    #[derive(serde::Deserialize)]
    struct Probe {
        dimension: Option<Value>,
    }
    matches!(
        serde_json::from_str::<Probe>(text),
        Ok(Probe { dimension: Some(d) }) if d.as_u64() == Some(3)
    )
}

/// Verifies the text of a three-dimensional certificate.
pub fn verify3(text: &str) -> Result<Verdict, Unreadable> {
    let value = polybound_model::json::parse_json(text).map_err(|e| {
        Unreadable(format!(
            "line {}, column {}: {}",
            e.line, e.column, e.message
        ))
    })?;
    verify3_value(&value)
}

/// Verifies a parsed three-dimensional certificate.
pub fn verify3_value(c: &Value) -> Result<Verdict, Unreadable> {
    let result = header(c).and_then(|field| match field {
        None => in_field::<Rational>(c, None),
        Some(d) => in_field::<Quadratic>(c, Some(d)),
    });
    match result {
        Ok(s) => Ok(Verdict::Valid(s)),
        Err(Problem::Invalid(m)) => Ok(Verdict::Invalid(m)),
        Err(Problem::Unreadable(m)) => Err(Unreadable(m)),
    }
}

enum Problem {
    Unreadable(String),
    Invalid(String),
}

fn invalid<T>(msg: impl Into<String>) -> Result<T, Problem> {
    Err(Problem::Invalid(msg.into()))
}

fn unreadable<T>(msg: impl Into<String>) -> Result<T, Problem> {
    Err(Problem::Unreadable(msg.into()))
}

/// `format`, `version`, `dimension`, and the field's radicand from `field`.
fn header(c: &Value) -> Result<Option<u64>, Problem> {
    let format = c.get("format").and_then(Value::as_str);
    if format != Some("polybound-certificate") {
        return unreadable(format!(
            "format: expected \"polybound-certificate\", found {}",
            c.get("format").map_or("nothing".into(), |v| v.to_string())
        ));
    }
    if c.get("version").and_then(Value::as_u64) != Some(1) {
        return unreadable(format!(
            "version: this polybound reads certificate version 1, found {}",
            c.get("version").map_or("nothing".into(), |v| v.to_string())
        ));
    }
    if c.get("dimension").and_then(Value::as_u64) != Some(3) {
        return unreadable("dimension: expected 3 for a three-dimensional certificate");
    }
    let field = text(c, "field")?;
    if field == "Q" {
        return Ok(None);
    }
    let d = field
        .strip_prefix("Q(sqrt(")
        .and_then(|s| s.strip_suffix("))"))
        .and_then(|s| s.parse::<u64>().ok());
    match d {
        Some(d) if d >= 2 => Ok(Some(d)),
        _ => unreadable(format!("field: `{field}` is not Q or Q(sqrt(d))")),
    }
}

fn get<'a>(v: &'a Value, key: &str, at: &str) -> Result<&'a Value, Problem> {
    v.get(key).ok_or_else(|| {
        Problem::Unreadable(format!(
            "{}: missing",
            if at.is_empty() {
                key.to_string()
            } else {
                format!("{at}.{key}")
            }
        ))
    })
}

fn text<'a>(v: &'a Value, key: &str) -> Result<&'a str, Problem> {
    get(v, key, "")?
        .as_str()
        .ok_or_else(|| Problem::Unreadable(format!("{key}: expected a string")))
}

fn array<'a>(v: &'a Value, at: &str) -> Result<&'a Vec<Value>, Problem> {
    v.as_array()
        .ok_or_else(|| Problem::Unreadable(format!("{at}: expected an array")))
}

fn index(v: &Value, at: &str) -> Result<usize, Problem> {
    v.as_u64()
        .map(|x| x as usize)
        .ok_or_else(|| Problem::Unreadable(format!("{at}: expected a non-negative integer")))
}

/// An exact value in the field of radicand `d`; the grammar of printed values.
fn num<F: OrderedField>(v: &Value, d: Option<u64>, at: &str) -> Result<F, Problem> {
    let Some(s) = v.as_str() else {
        return unreadable(format!("{at}: expected an exact number as a string"));
    };
    let shown = polybound_model::json::quoted(s);
    let p = parse_value(s.trim())
        .map_err(|e| Problem::Unreadable(format!("{at}: `{shown}` is not an exact number: {e}")))?;
    if p.value.radicand().is_some() && p.value.radicand() != d {
        return invalid(format!("{at}: `{shown}` is not in the certificate's field"));
    }
    F::from_quadratic(&p.value).ok_or_else(|| {
        Problem::Invalid(format!("{at}: `{shown}` is not in the certificate's field"))
    })
}

fn nums<F: OrderedField>(
    v: &Value,
    len: usize,
    d: Option<u64>,
    at: &str,
) -> Result<Vec<F>, Problem> {
    let a = array(v, at)?;
    if a.len() != len {
        return unreadable(format!("{at}: expected {len} values, found {}", a.len()));
    }
    a.iter()
        .enumerate()
        .map(|(i, x)| num(x, d, &format!("{at}[{i}]")))
        .collect()
}

fn vec3<F: OrderedField>(v: &Value, d: Option<u64>, at: &str) -> Result<[F; 3], Problem> {
    let x = nums::<F>(v, 3, d, at)?;
    Ok([x[0].clone(), x[1].clone(), x[2].clone()])
}

fn vec6<F: OrderedField>(v: &Value, d: Option<u64>, at: &str) -> Result<[F; 6], Problem> {
    let x = nums::<F>(v, 6, d, at)?;
    Ok(std::array::from_fn(|i| x[i].clone()))
}

fn show<F: OrderedField>(v: &[F]) -> String {
    format!(
        "({})",
        v.iter()
            .map(|x| x.exact_string())
            .collect::<Vec<_>>()
            .join(", ")
    )
}

fn cross<F: OrderedField>(a: &[F; 3], b: &[F; 3]) -> [F; 3] {
    [
        a[1].clone() * &b[2] - a[2].clone() * &b[1],
        a[2].clone() * &b[0] - a[0].clone() * &b[2],
        a[0].clone() * &b[1] - a[1].clone() * &b[0],
    ]
}

fn dot<F: OrderedField>(a: &[F; 3], b: &[F; 3]) -> F {
    a[0].clone() * &b[0] + a[1].clone() * &b[1] + a[2].clone() * &b[2]
}

/// The friction model of one contact, as the verifier reads it.
#[derive(Clone, Debug)]
enum Cone<F> {
    Frictionless,
    Circular(F),
    /// The inscribed pyramid of `sides` faces (docs/spatial.md, `friction_pyramid`).
    Pyramid(F, u32),
}

/// One contact of the embedded grasp: position, frame (u, v, n), cone.
struct Contact<F> {
    position: [F; 3],
    frame: [[F; 3]; 3],
    cone: Cone<F>,
}

/// The embedded grasp (`grasp`): a three-dimensional grasp file in the canonical form
/// `write_certificate3` writes (every frame, μ and wrench key explicit).
struct Grasp<F> {
    contacts: Vec<Contact<F>>,
    wrench_vertices: Vec<[F; 6]>,
    preload: Vec<[F; 3]>,
}

const GRASP_KEYS: [&str; 8] = [
    "dimension",
    "name",
    "contacts",
    "wrench",
    "wrenches",
    "wrench_box",
    "preload",
    "friction_pyramid",
];
const CONTACT_KEYS: [&str; 5] = ["position", "normal", "tangents", "friction", "frictionless"];

fn read_grasp<F: OrderedField>(g: &Value, d: Option<u64>) -> Result<Grasp<F>, Problem> {
    let Some(obj) = g.as_object() else {
        return unreadable("grasp: expected an object");
    };
    if let Some(k) = obj.keys().find(|k| !GRASP_KEYS.contains(&k.as_str())) {
        return invalid(format!(
            "grasp.{k}: not a key of a canonical three-dimensional grasp"
        ));
    }
    if g.get("dimension").and_then(Value::as_u64) != Some(3) {
        return invalid("grasp.dimension: expected 3");
    }
    let pyramid = match g.get("friction_pyramid") {
        None | Some(Value::Null) => None,
        Some(v) => match v.as_u64() {
            Some(n) if (3..=64).contains(&n) => Some(n as u32),
            _ => return invalid("grasp.friction_pyramid: expected an integer N, 3 <= N <= 64"),
        },
    };
    let list = array(get(g, "contacts", "grasp")?, "grasp.contacts")?;
    if list.len() < 2 {
        return invalid("grasp.contacts: a grasp has at least 2 contacts");
    }
    let mut contacts = Vec::with_capacity(list.len());
    for (i, c) in list.iter().enumerate() {
        let at = format!("grasp.contacts[{i}]");
        let Some(co) = c.as_object() else {
            return unreadable(format!("{at}: expected an object"));
        };
        if let Some(k) = co.keys().find(|k| !CONTACT_KEYS.contains(&k.as_str())) {
            return invalid(format!("{at}.{k}: not a key of a canonical contact"));
        }
        let position = vec3::<F>(get(c, "position", &at)?, d, &format!("{at}.position"))?;
        let n = vec3::<F>(get(c, "normal", &at)?, d, &format!("{at}.normal"))?;
        let t = array(get(c, "tangents", &at)?, &format!("{at}.tangents"))?;
        if t.len() != 2 {
            return unreadable(format!("{at}.tangents: expected 2 vectors"));
        }
        let u = vec3::<F>(&t[0], d, &format!("{at}.tangents[0]"))?;
        let v = vec3::<F>(&t[1], d, &format!("{at}.tangents[1]"))?;
        let zero = |x: &[F; 3]| x.iter().all(|c| c.is_zero());
        if zero(&n) || zero(&u) || zero(&v) {
            return invalid(format!("{at}: a zero normal or tangent"));
        }
        if !dot(&u, &n).is_zero() || !dot(&v, &n).is_zero() || !dot(&u, &v).is_zero() {
            return invalid(format!(
                "{at}.tangents: not orthogonal to the normal and to each other"
            ));
        }
        if !dot(&cross(&u, &v), &n).is_positive() {
            return invalid(format!("{at}.tangents: left-handed (u × v is not along n)"));
        }
        let frictionless = match c.get("frictionless") {
            None => false,
            Some(Value::Bool(b)) => *b,
            Some(_) => return unreadable(format!("{at}.frictionless: expected a boolean")),
        };
        let cone = match (frictionless, c.get("friction")) {
            (true, None) => Cone::Frictionless,
            (true, Some(_)) => {
                return invalid(format!("{at}: frictionless with a friction coefficient"))
            }
            (false, None) => {
                return invalid(format!(
                    "{at}.friction: missing (a canonical grasp gives μ per contact)"
                ))
            }
            (false, Some(m)) => {
                let mu = num::<F>(m, d, &format!("{at}.friction"))?;
                if mu.is_negative() {
                    return invalid(format!("{at}.friction: negative"));
                }
                match pyramid {
                    None => Cone::Circular(mu),
                    Some(s) => Cone::Pyramid(mu, s),
                }
            }
        };
        contacts.push(Contact {
            position,
            frame: [u, v, n],
            cone,
        });
    }
    let k = contacts.len();
    let keys: Vec<&str> = ["wrench", "wrenches", "wrench_box"]
        .into_iter()
        .filter(|w| g.get(*w).is_some())
        .collect();
    let mut wrench_vertices: Vec<[F; 6]> = match keys[..] {
        ["wrench"] => vec![vec6(&g["wrench"], d, "grasp.wrench")?],
        ["wrenches"] => {
            let a = array(&g["wrenches"], "grasp.wrenches")?;
            if a.is_empty() {
                return invalid("grasp.wrenches: empty");
            }
            a.iter()
                .enumerate()
                .map(|(i, w)| vec6(w, d, &format!("grasp.wrenches[{i}]")))
                .collect::<Result<_, _>>()?
        }
        ["wrench_box"] => {
            let b = &g["wrench_box"];
            let c: [F; 6] = vec6(
                get(b, "center", "grasp.wrench_box")?,
                d,
                "grasp.wrench_box.center",
            )?;
            let h: [F; 6] = vec6(
                get(b, "half_width", "grasp.wrench_box")?,
                d,
                "grasp.wrench_box.half_width",
            )?;
            if h.iter().any(|x| x.is_negative()) {
                return invalid("grasp.wrench_box.half_width: negative");
            }
            // The 2⁶ corners: bit a of the corner index picks the sign of coordinate a.
            (0..64u32)
                .map(|corner| {
                    std::array::from_fn(|a| {
                        if corner >> a & 1 == 1 {
                            c[a].clone() + &h[a]
                        } else {
                            c[a].clone() - &h[a]
                        }
                    })
                })
                .collect()
        }
        _ => return invalid("grasp: exactly one of wrench, wrenches, wrench_box"),
    };
    let mut distinct: Vec<[F; 6]> = Vec::new();
    for w in wrench_vertices.drain(..) {
        if !distinct.contains(&w) {
            distinct.push(w);
        }
    }
    let preload = match g.get("preload") {
        None | Some(Value::Null) => vec![std::array::from_fn(|_| F::zero()); k],
        Some(p) => {
            let a = array(p, "grasp.preload")?;
            if a.len() != k {
                return invalid(format!("grasp.preload: {k} contacts, {} entries", a.len()));
            }
            let mut out = Vec::with_capacity(k);
            for (i, e) in a.iter().enumerate() {
                let at = format!("grasp.preload[{i}]");
                let t = nums::<F>(
                    get(e, "tangential", &at)?,
                    2,
                    d,
                    &format!("{at}.tangential"),
                )?;
                let n = num::<F>(get(e, "normal", &at)?, d, &format!("{at}.normal"))?;
                if e.as_object().is_some_and(|o| o.len() != 2) {
                    return invalid(format!(
                        "{at}: only `tangential` and `normal` in a canonical preload"
                    ));
                }
                if matches!(contacts[i].cone, Cone::Frictionless)
                    && !(t[0].is_zero() && t[1].is_zero())
                {
                    return invalid(format!(
                        "{at}.tangential: a frictionless contact has no tangential force"
                    ));
                }
                out.push([t[0].clone(), t[1].clone(), n]);
            }
            out
        }
    };
    Ok(Grasp {
        contacts,
        wrench_vertices: distinct,
        preload,
    })
}

/// Ḡ by columns (u_i, v_i, n_i per contact) and which columns a basis may use.
fn columns<F: OrderedField>(g: &Grasp<F>) -> (Vec<[F; 6]>, Vec<bool>) {
    let mut cols = Vec::with_capacity(3 * g.contacts.len());
    let mut active = Vec::with_capacity(3 * g.contacts.len());
    for c in &g.contacts {
        let frictionless = matches!(c.cone, Cone::Frictionless);
        for (j, v) in c.frame.iter().enumerate() {
            let on = j == 2 || !frictionless;
            let m = cross(&c.position, v);
            cols.push(if on {
                [
                    v[0].clone(),
                    v[1].clone(),
                    v[2].clone(),
                    m[0].clone(),
                    m[1].clone(),
                    m[2].clone(),
                ]
            } else {
                std::array::from_fn(|_| F::zero())
            });
            active.push(on);
        }
    }
    (cols, active)
}

/// Fraction-free (Bareiss) elimination of `m` (rows × cols) with row pivoting, over the
/// first `pivots` columns; returns the number of pivots found. After it, `m` is upper
/// triangular on its pivot columns and each entry is a minor of the input.
fn bareiss<F: OrderedField>(m: &mut [Vec<F>], pivots: usize) -> Vec<usize> {
    let rows = m.len();
    let width = m.first().map_or(0, |r| r.len());
    let mut prev = F::one();
    let mut r = 0;
    let mut pivot_cols = Vec::new();
    for c in 0..pivots {
        let Some(p) = (r..rows).find(|&i| !m[i][c].is_zero()) else {
            continue;
        };
        m.swap(r, p);
        for i in r + 1..rows {
            for j in c + 1..width {
                let v = (m[r][c].clone() * &m[i][j] - m[i][c].clone() * &m[r][j]) / &prev;
                m[i][j] = v;
            }
            m[i][c] = F::zero();
        }
        // Entries of rows below r in columns before c are zero already; so are the ones
        // of the skipped columns (no pivot there), so the update above stays exact.
        prev = m[r][c].clone();
        pivot_cols.push(c);
        r += 1;
        if r == rows {
            break;
        }
    }
    pivot_cols
}

fn rank<F: OrderedField>(cols: &[[F; 6]]) -> usize {
    let mut m: Vec<Vec<F>> = (0..6)
        .map(|r| cols.iter().map(|c| c[r].clone()).collect())
        .collect();
    let n = cols.len();
    bareiss(&mut m, n).len()
}

/// The solution of Ḡ_B y_B = −w (0 off B), `None` if B's columns are dependent,
/// `Some(Err(()))` if w is outside their span.
fn basic<F: OrderedField>(cols: &[[F; 6]], b: &[usize], w: &[F; 6]) -> Option<Result<Vec<F>, ()>> {
    let r = b.len();
    let mut m: Vec<Vec<F>> = (0..6)
        .map(|row| {
            let mut line: Vec<F> = b.iter().map(|&j| cols[j][row].clone()).collect();
            line.push(-w[row].clone());
            line
        })
        .collect();
    if bareiss(&mut m, r).len() < r {
        return None;
    }
    if (r..6).any(|i| !m[i][r].is_zero()) {
        return Some(Err(()));
    }
    let mut x = vec![F::zero(); r];
    for i in (0..r).rev() {
        let mut s = m[i][r].clone();
        for j in i + 1..r {
            s = s - m[i][j].clone() * &x[j];
        }
        x[i] = s / &m[i][i];
    }
    let mut y = vec![F::zero(); cols.len()];
    for (&j, v) in b.iter().zip(x) {
        y[j] = v;
    }
    // The back-substituted values must reproduce −w on all six rows.
    let back = apply(cols, &y);
    Some(if back.iter().zip(w).all(|(a, c)| *a == -c.clone()) {
        Ok(y)
    } else {
        Err(())
    })
}

fn apply<F: OrderedField>(cols: &[[F; 6]], y: &[F]) -> [F; 6] {
    let mut out: [F; 6] = std::array::from_fn(|_| F::zero());
    for (c, v) in cols.iter().zip(y) {
        if v.is_zero() {
            continue;
        }
        for r in 0..6 {
            out[r] = out[r].clone() + c[r].clone() * v;
        }
    }
    out
}

/// Calls `f` on every r-subset of `items` in lexicographic order; stops at the first `Err`.
fn each_subset<E>(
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

/// sign(p + q√d), d ≥ 0, by comparing squares.
fn sign_root<F: OrderedField>(p: &F, q: &F, d: &F) -> Ordering {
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
fn sign_two_roots<F: OrderedField>(a: &F, b: &F, u: &F, c: &F, v: &F) -> Ordering {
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

/// The pyramid's directions (c_j, s_j) as the certificate lists them, checked to be an
/// inscribed convex polygon: N of them, the first (1, 0), each on the unit circle, angles
/// strictly increasing in [0, 2π) with every step (the closing one included) less than a
/// half turn. Then the pyramid over μ(c_j, s_j, 1) is convex, contains its axis and lies
/// in the circular cone of μ: passing it proves passing the circle.
fn read_directions<F: OrderedField>(
    v: &Value,
    sides: u32,
    d: Option<u64>,
) -> Result<Vec<[F; 2]>, Problem> {
    let a = array(v, "pyramid_directions")?;
    if a.len() != sides as usize {
        return invalid(format!(
            "pyramid_directions: the grasp's pyramid has {sides} sides, {} directions listed",
            a.len()
        ));
    }
    let dirs: Vec<[F; 2]> = a
        .iter()
        .enumerate()
        .map(|(j, x)| {
            let c = nums::<F>(x, 2, d, &format!("pyramid_directions[{j}]"))?;
            Ok([c[0].clone(), c[1].clone()])
        })
        .collect::<Result<_, Problem>>()?;
    if dirs[0] != [F::one(), F::zero()] {
        return invalid("pyramid_directions[0]: expected (1, 0)");
    }
    // Upper half-plane (angle in [0, π)) first, then the lower one.
    let half =
        |p: &[F; 2]| u8::from(!(p[1].is_positive() || (p[1].is_zero() && p[0].is_positive())));
    for (j, p) in dirs.iter().enumerate() {
        if p[0].clone() * &p[0] + p[1].clone() * &p[1] != F::one() {
            return invalid(format!("pyramid_directions[{j}]: not on the unit circle"));
        }
        let q = &dirs[(j + 1) % dirs.len()];
        let turn = p[0].clone() * &q[1] - p[1].clone() * &q[0];
        if !turn.is_positive() || (j + 1 < dirs.len() && half(q) < half(p)) {
            return invalid(format!(
                "pyramid_directions[{j}]: the next direction is not strictly counterclockwise within a half turn"
            ));
        }
    }
    Ok(dirs)
}

/// Every closed-cone inequality of the force α = (α_u, α_v, α_n) in frame (u, v, n): its
/// name, the sign of its slack (inside iff no sign is negative) and the slack's value when
/// it lies in the field (`None` for pyramid faces, whose slack involves |u|/|n|).
fn slacks<F: OrderedField>(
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

fn in_field<F: OrderedField>(c: &Value, d: Option<u64>) -> Result<Summary, Problem> {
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
    let mut ws: Vec<[F; 6]> = Vec::new();
    for (i, w) in array(get(c, "wrench_vertices", "")?, "wrench_vertices")?
        .iter()
        .enumerate()
    {
        let v: [F; 6] = vec6(w, d, &format!("wrench_vertices[{i}]"))?;
        if !g.wrench_vertices.contains(&v) {
            return invalid(format!(
                "wrench_vertices[{i}]: {} is not a vertex of the grasp's wrench set",
                show(&v)
            ));
        }
        if ws.contains(&v) {
            return invalid(format!("wrench_vertices[{i}]: listed twice"));
        }
        ws.push(v);
    }
    if let Some(w) = g.wrench_vertices.iter().find(|w| !ws.contains(w)) {
        return invalid(format!(
            "wrench_vertices: the wrench set's vertex {} is missing",
            show(w)
        ));
    }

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
    let mut bases = 0usize;
    for (r, w) in ws.iter().enumerate() {
        each_subset(&usable, rk, |b| match basic(&cols, b, w) {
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

#[cfg(test)]
mod tests;
