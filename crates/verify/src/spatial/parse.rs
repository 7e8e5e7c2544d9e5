//! Reading a three-dimensional certificate: its header, the embedded grasp (a canonical
//! three-dimensional grasp file: contacts with checked frames, cones, wrench vertices,
//! preload) and the pyramid's directions, with the small readers of JSON values and exact
//! numbers (`polybound-exact`'s grammar) the checks share.

use super::linalg::{cross, dot};
use crate::shared::{invalid, unreadable, Problem};
use polybound_exact::{parse_value, OrderedField};
use serde_json::Value;

/// `format`, `version`, `dimension`, and the field's radicand from `field`.
pub(super) fn header(c: &Value) -> Result<Option<u64>, Problem> {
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

pub(super) fn get<'a>(v: &'a Value, key: &str, at: &str) -> Result<&'a Value, Problem> {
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

pub(super) fn text<'a>(v: &'a Value, key: &str) -> Result<&'a str, Problem> {
    get(v, key, "")?
        .as_str()
        .ok_or_else(|| Problem::Unreadable(format!("{key}: expected a string")))
}

pub(super) fn array<'a>(v: &'a Value, at: &str) -> Result<&'a Vec<Value>, Problem> {
    v.as_array()
        .ok_or_else(|| Problem::Unreadable(format!("{at}: expected an array")))
}

pub(super) fn index(v: &Value, at: &str) -> Result<usize, Problem> {
    v.as_u64()
        .map(|x| x as usize)
        .ok_or_else(|| Problem::Unreadable(format!("{at}: expected a non-negative integer")))
}

/// An exact value in the field of radicand `d`; the grammar of printed values.
pub(super) fn num<F: OrderedField>(v: &Value, d: Option<u64>, at: &str) -> Result<F, Problem> {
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

pub(super) fn nums<F: OrderedField>(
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

pub(super) fn vec6<F: OrderedField>(
    v: &Value,
    d: Option<u64>,
    at: &str,
) -> Result<[F; 6], Problem> {
    let x = nums::<F>(v, 6, d, at)?;
    Ok(std::array::from_fn(|i| x[i].clone()))
}

/// The friction model of one contact, as the verifier reads it.
#[derive(Clone, Debug)]
pub(super) enum Cone<F> {
    Frictionless,
    Circular(F),
    /// The inscribed pyramid of `sides` faces (docs/spatial.md, `friction_pyramid`).
    Pyramid(F, u32),
}

/// One contact of the embedded grasp: position, frame (u, v, n), cone.
pub(super) struct Contact<F> {
    pub(super) position: [F; 3],
    pub(super) frame: [[F; 3]; 3],
    pub(super) cone: Cone<F>,
}

/// The embedded grasp (`grasp`): a three-dimensional grasp file in the canonical form
/// `write_certificate3` writes (every frame, μ and wrench key explicit).
pub(super) struct Grasp<F> {
    pub(super) contacts: Vec<Contact<F>>,
    pub(super) wrench_vertices: Vec<[F; 6]>,
    pub(super) preload: Vec<[F; 3]>,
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

pub(super) fn read_grasp<F: OrderedField>(g: &Value, d: Option<u64>) -> Result<Grasp<F>, Problem> {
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

/// The pyramid's directions (c_j, s_j) as the certificate lists them, checked to be an
/// inscribed convex polygon: N of them, the first (1, 0), each on the unit circle, angles
/// strictly increasing in [0, 2π) with every step (the closing one included) less than a
/// half turn. Then the pyramid over μ(c_j, s_j, 1) is convex, contains its axis and lies
/// in the circular cone of μ: passing it proves passing the circle.
pub(super) fn read_directions<F: OrderedField>(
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
