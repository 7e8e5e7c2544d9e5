//! The three-dimensional grasp file (docs/spatial.md): the planar file of docs/format.md
//! with 3-vectors, `"dimension": 3` (or inferred from the vectors; mixing is an error), an
//! optional tangent frame per contact and a wrench (f, τ) ∈ R⁶.
//!
//! [`parse_any`] picks the reader (`"dimension"`, else the length of `contacts[0].position`);
//! [`parse_grasp3`] reads and validates a 3-D file's text exactly, with the planar reader's
//! number, key and error machinery (`input::Reader`), so shared checks give the planar
//! words; errors name their field (`contacts[2].tangents[1]: message`). Reading is linear
//! in the file's size; the preload's equilibrium check ([`preload_wrench`]) is O(k).
//!
//! Why one file: not yet split; it follows `input.rs` section for section (types, then
//! `Reader` methods), so the same seams apply: the 3-D types (`WrenchSet6` …
//! `Grasp3::convert`), the 3-D reader (`Reader::grasp3` … `Reader::preload3`,
//! `pyramid_sides`) and the choice of reader (`AnyGrasp`, `parse_any`).

use crate::input::{
    array, check_keys, declared_dimension, join, kind, object, parse_grasp_value, parse_value,
    InputError, Reader, MAX_CONTACTS, MAX_WRENCH_VERTICES,
};
use crate::json::{number_text, quoted};
use polybound_exact::{OrderedField, Quadratic};
use serde_json::{Map, Value};

/// A wrench (f_x, f_y, f_z, τ_x, τ_y, τ_z), τ = p × f about the object-frame origin.
pub type Wrench6<F> = [F; 6];

/// The external wrench: one wrench or a convex set given by its vertices.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum WrenchSet6<F> {
    Single(Wrench6<F>),
    Hull(Vec<Wrench6<F>>),
    Box {
        center: Wrench6<F>,
        half_width: Wrench6<F>,
    },
}

impl<F: OrderedField> WrenchSet6<F> {
    /// The distinct vertices of the set (a box has up to 64).
    pub fn vertices(&self) -> Vec<Wrench6<F>> {
        let mut out: Vec<Wrench6<F>> = Vec::new();
        let mut push = |w: Wrench6<F>| {
            if !out.contains(&w) {
                out.push(w)
            }
        };
        match self {
            WrenchSet6::Single(w) => push(w.clone()),
            WrenchSet6::Hull(ws) => ws.iter().cloned().for_each(push),
            WrenchSet6::Box { center, half_width } => {
                for corner in 0..64 {
                    push(std::array::from_fn(|a| {
                        if corner >> a & 1 == 1 {
                            center[a].clone() + &half_width[a]
                        } else {
                            center[a].clone() - &half_width[a]
                        }
                    }));
                }
            }
        }
        out
    }
}

/// One point contact in three dimensions.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Contact3<F> {
    pub position: [F; 3],
    /// Points into the object; need not be unit.
    pub normal: [F; 3],
    /// (t1, t2): orthogonal to the normal and to each other, nonzero, with t1 × t2 a positive
    /// multiple of n. Given in the file (`"tangents"`) or the default frame
    /// [`default_tangents`].
    pub tangents: [[F; 3]; 2],
    /// Whether the file gave the tangent frame (reports say which frame was used).
    pub tangents_given: bool,
    /// Per-contact μ, overriding the file's.
    pub friction: Option<F>,
    /// A frictionless contact transmits only a normal force: its two tangential
    /// coordinates are identically 0 (tangential stiffness 0) and its tangential
    /// hyperplanes are not part of the arrangement.
    pub frictionless: bool,
}

/// The default tangent frame of a normal n, exact and without normalising: a = the
/// coordinate axis on which |n_i| is smallest (the last such: ties go toward e_z), t1 =
/// n × a, t2 = n × t1. Then t1 ⊥ n, t2 ⊥ n, t1 ⊥ t2 and t1 × t2 = |t1|² n (right-handed).
/// For a normal in the xy-plane, n_z = 0 is a smallest |n_i|, so a = e_z and t1 =
/// (n_y, −n_x, 0): the planar tangent of docs/format.md ("Conventions") — also for
/// (0, 1, 0) or (1, 0, 0), which is why ties go to the last axis, not the first.
pub fn default_tangents<F: OrderedField>(n: &[F; 3]) -> [[F; 3]; 2] {
    let mut axis = 0;
    for i in 1..3 {
        if n[i].abs() <= n[axis].abs() {
            axis = i;
        }
    }
    let mut a = [F::zero(), F::zero(), F::zero()];
    a[axis] = F::one();
    let t1 = cross(n, &a);
    let t2 = cross(n, &t1);
    [t1, t2]
}

pub fn cross<F: OrderedField>(a: &[F; 3], b: &[F; 3]) -> [F; 3] {
    [
        a[1].clone() * &b[2] - a[2].clone() * &b[1],
        a[2].clone() * &b[0] - a[0].clone() * &b[2],
        a[0].clone() * &b[1] - a[1].clone() * &b[0],
    ]
}

pub fn dot<F: OrderedField>(a: &[F; 3], b: &[F; 3]) -> F {
    a[0].clone() * &b[0] + a[1].clone() * &b[1] + a[2].clone() * &b[2]
}

/// A validated three-dimensional grasp file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Grasp3<F> {
    pub name: Option<String>,
    pub contacts: Vec<Contact3<F>>,
    pub wrench: WrenchSet6<F>,
    /// The file's μ (per-contact values override it).
    pub friction: Option<F>,
    /// Per contact the preload in α coordinates (t1, t2, n) of the contact's frame; in
    /// equilibrium (Ḡ f0 = 0) — checked by the reader.
    pub preload: Option<Vec<[F; 3]>>,
    /// `"friction_pyramid": N`: check with an inscribed pyramid of N ≥ 3 sides instead of
    /// the circular cone (docs/spatial.md says which pyramid).
    pub friction_pyramid: Option<u32>,
    /// The square-free radicand d when the file uses √d.
    pub radicand: Option<u64>,
}

impl<F: OrderedField> Grasp3<F> {
    /// `"Q"` or `"Q(sqrt(d))"`.
    pub fn field_name(&self) -> String {
        match self.radicand {
            None => "Q".to_string(),
            Some(d) => format!("Q(sqrt({d}))"),
        }
    }

    /// μ of contact i (0-based): its own, else the file's; `None` if neither is given.
    pub fn mu(&self, i: usize) -> Option<&F> {
        self.contacts[i]
            .friction
            .as_ref()
            .or(self.friction.as_ref())
    }
}

impl Grasp3<Quadratic> {
    /// The grasp in field `G`; `None` if some value does not belong to `G`.
    pub fn convert<G: OrderedField>(&self) -> Option<Grasp3<G>> {
        let f = |x: &Quadratic| G::from_quadratic(x);
        let v3 = |v: &[Quadratic; 3]| -> Option<[G; 3]> { Some([f(&v[0])?, f(&v[1])?, f(&v[2])?]) };
        let v6 = |v: &[Quadratic; 6]| -> Option<[G; 6]> {
            let xs: Option<Vec<G>> = v.iter().map(f).collect();
            xs?.try_into().ok()
        };
        let contacts = self
            .contacts
            .iter()
            .map(|c| {
                Some(Contact3 {
                    position: v3(&c.position)?,
                    normal: v3(&c.normal)?,
                    tangents: [v3(&c.tangents[0])?, v3(&c.tangents[1])?],
                    tangents_given: c.tangents_given,
                    friction: match &c.friction {
                        Some(m) => Some(f(m)?),
                        None => None,
                    },
                    frictionless: c.frictionless,
                })
            })
            .collect::<Option<Vec<_>>>()?;
        let wrench = match &self.wrench {
            WrenchSet6::Single(w) => WrenchSet6::Single(v6(w)?),
            WrenchSet6::Hull(ws) => {
                WrenchSet6::Hull(ws.iter().map(v6).collect::<Option<Vec<_>>>()?)
            }
            WrenchSet6::Box { center, half_width } => WrenchSet6::Box {
                center: v6(center)?,
                half_width: v6(half_width)?,
            },
        };
        let preload = match &self.preload {
            Some(p) => Some(p.iter().map(v3).collect::<Option<Vec<_>>>()?),
            None => None,
        };
        let friction = match &self.friction {
            Some(m) => Some(f(m)?),
            None => None,
        };
        Some(Grasp3 {
            name: self.name.clone(),
            contacts,
            wrench,
            friction,
            preload,
            friction_pyramid: self.friction_pyramid,
            radicand: self.radicand,
        })
    }
}

/// Reads and validates a three-dimensional grasp file's text (docs/spatial.md "Input
/// file"). A file that says `"dimension": 2` is refused; without the key the file is read
/// as three-dimensional. Work is linear in the file's size plus O(k) for the equilibrium
/// check of a preload.
pub fn parse_grasp3(text: &str) -> Result<Grasp3<Quadratic>, InputError> {
    let v = parse_value(text)?;
    let top = object(&v, "")?;
    if declared_dimension(top)? == Some(2) {
        return Err(InputError::at(
            "dimension",
            "a planar file (docs/format.md); this reads three-dimensional files only",
        ));
    }
    Reader::new().grasp3(top, dimension_source(top))
}

/// Keys of a 3-D file (stiffness keys are refused by name before these are checked).
const TOP_KEYS3: &[&str] = &[
    "name",
    "dimension",
    "contacts",
    "wrench",
    "force",
    "at",
    "wrenches",
    "wrench_box",
    "friction",
    "friction_pyramid",
    "preload",
];
const CONTACT_KEYS3: &[&str] = &["position", "normal", "tangents", "friction", "frictionless"];
/// The sides an inscribed friction pyramid may have.
pub const PYRAMID_SIDES: std::ops::RangeInclusive<u32> = 3..=64;

/// Why a file is three-dimensional, for the error of a vector of the other dimension.
fn dimension_source(top: &Map<String, Value>) -> &'static str {
    if top.contains_key("dimension") {
        "`dimension` is 3"
    } else {
        "contacts[0].position has 3 numbers"
    }
}

/// 3 when the file says so, or says nothing and its first contact's position has three
/// numbers; else 2 (the planar reader then gives today's errors, unchanged).
fn dimension_of(v: &Value) -> Result<u8, InputError> {
    let Some(top) = v.as_object() else {
        return Ok(2);
    };
    if let Some(d) = declared_dimension(top)? {
        return Ok(d);
    }
    let first_position = top
        .get("contacts")
        .and_then(Value::as_array)
        .and_then(|cs| cs.first())
        .and_then(Value::as_object)
        .and_then(|c| c.get("position"))
        .and_then(Value::as_array);
    Ok(match first_position {
        Some(p) if p.len() == 3 => 3,
        _ => 2,
    })
}

/// The wrench of α along v at p: α (v, p × v).
fn wrench_of(p: &[Quadratic; 3], v: &[Quadratic; 3], alpha: &Quadratic) -> Wrench6<Quadratic> {
    let t = cross(p, v);
    [
        v[0].clone() * alpha,
        v[1].clone() * alpha,
        v[2].clone() * alpha,
        t[0].clone() * alpha,
        t[1].clone() * alpha,
        t[2].clone() * alpha,
    ]
}

/// Ḡ f0 — the net wrench of a preload in α coordinates (u, v, n per contact); O(k).
pub fn preload_wrench(
    contacts: &[Contact3<Quadratic>],
    preload: &[[Quadratic; 3]],
) -> Wrench6<Quadratic> {
    let mut r: Wrench6<Quadratic> = std::array::from_fn(|_| Quadratic::zero());
    for (c, alpha) in contacts.iter().zip(preload) {
        let dirs = [&c.tangents[0], &c.tangents[1], &c.normal];
        for (d, a) in dirs.into_iter().zip(alpha) {
            if !a.is_zero() {
                let w = wrench_of(&c.position, d, a);
                for (ri, wi) in r.iter_mut().zip(w) {
                    *ri = ri.clone() + wi;
                }
            }
        }
    }
    r
}

impl Reader {
    /// An N-vector of a 3-D file; a vector of the planar length is the mixed-dimension error.
    fn vector3d<const N: usize>(
        &mut self,
        v: &Value,
        path: &str,
        source: &str,
    ) -> Result<[Quadratic; N], InputError> {
        if let Some(a) = v.as_array() {
            let planar = if N == 6 { 3 } else { 2 };
            if a.len() == planar && a.len() != N {
                return Err(InputError::at(
                    path,
                    format!(
                        "expected {N} numbers, found {planar}: planar and spatial vectors mixed \
                         in one file (it is three-dimensional: {source})"
                    ),
                ));
            }
        }
        self.vector::<N>(v, path)
    }

    fn grasp3(
        &mut self,
        top: &Map<String, Value>,
        source: &str,
    ) -> Result<Grasp3<Quadratic>, InputError> {
        for key in ["stiffness", "stiffness_ratio"] {
            if top.contains_key(key) {
                return Err(InputError::at(
                    key,
                    "stiffness knowledge is not supported for three-dimensional grasps: the \
                     3-D commands bound over all stiffnesses (docs/spatial.md, \"Input file\")",
                ));
            }
        }
        check_keys(top, TOP_KEYS3, "")?;
        let name = match top.get("name") {
            None => None,
            Some(Value::String(s)) => Some(s.clone()),
            Some(other) => {
                return Err(InputError::at(
                    "name",
                    format!("expected a string, found {}", kind(other)),
                ))
            }
        };
        let friction = match top.get("friction") {
            None => None,
            Some(x) => Some(self.nonnegative(x, "friction", "the friction coefficient")?),
        };
        let contacts = self.contacts3(top, source)?;
        let wrench = self.wrench3(top, source)?;
        let preload = match top.get("preload") {
            None => None,
            Some(p) => Some(self.preload3(p, &contacts, source)?),
        };
        let friction_pyramid = match top.get("friction_pyramid") {
            None => None,
            Some(v) => Some(pyramid_sides(v)?),
        };
        if let Some(p) = &preload {
            let r = preload_wrench(&contacts, p);
            if !r.iter().all(|x| x.is_zero()) {
                return Err(InputError::at(
                    "preload",
                    format!(
                        "the preload is not in equilibrium: its net wrench is ({}, {}, {}, {}, {}, {}), not 0",
                        r[0], r[1], r[2], r[3], r[4], r[5]
                    ),
                ));
            }
        }
        Ok(Grasp3 {
            name,
            contacts,
            wrench,
            friction,
            preload,
            friction_pyramid,
            radicand: self.radicand.as_ref().map(|(d, _)| *d),
        })
    }

    fn contacts3(
        &mut self,
        top: &Map<String, Value>,
        source: &str,
    ) -> Result<Vec<Contact3<Quadratic>>, InputError> {
        let list = array(
            top.get("contacts").ok_or_else(|| {
                InputError::at("contacts", "missing field: the file must list its contacts")
            })?,
            "contacts",
        )?;
        if list.len() < 2 {
            return Err(InputError::at(
                "contacts",
                format!("a grasp needs at least 2 contacts, found {}", list.len()),
            ));
        }
        if list.len() > MAX_CONTACTS {
            return Err(InputError::at(
                "contacts",
                format!("{} contacts; the limit is {MAX_CONTACTS}", list.len()),
            ));
        }
        let mut out = Vec::with_capacity(list.len());
        for (i, c) in list.iter().enumerate() {
            let path = format!("contacts[{i}]");
            let m = object(c, &path)?;
            check_keys(m, CONTACT_KEYS3, &path)?;
            let get = |key: &str| {
                m.get(key)
                    .ok_or_else(|| InputError::at(join(&path, key), "missing field"))
            };
            let position =
                self.vector3d::<3>(get("position")?, &join(&path, "position"), source)?;
            let normal = self.vector3d::<3>(get("normal")?, &join(&path, "normal"), source)?;
            if normal.iter().all(|x| x.is_zero()) {
                return Err(InputError::at(
                    join(&path, "normal"),
                    "the normal is the zero vector; it must point into the object",
                ));
            }
            let frictionless = match m.get("frictionless") {
                None => false,
                Some(Value::Bool(b)) => *b,
                Some(other) => {
                    return Err(InputError::at(
                        join(&path, "frictionless"),
                        format!("expected true or false, found {}", kind(other)),
                    ))
                }
            };
            let friction = match m.get("friction") {
                Some(_) if frictionless => {
                    return Err(InputError::at(
                        join(&path, "friction"),
                        "a frictionless contact has no friction coefficient: give `friction` \
                         or `\"frictionless\": true`, not both",
                    ))
                }
                Some(x) => Some(self.nonnegative(
                    x,
                    &join(&path, "friction"),
                    "the friction coefficient",
                )?),
                None => None,
            };
            let (tangents, tangents_given) = match m.get("tangents") {
                None => (default_tangents(&normal), false),
                Some(t) => (
                    self.tangents(t, &normal, &join(&path, "tangents"), source)?,
                    true,
                ),
            };
            out.push(Contact3 {
                position,
                normal,
                tangents,
                tangents_given,
                friction,
                frictionless,
            });
        }
        Ok(out)
    }

    /// A given frame `[u, v]`, checked exactly: nonzero, u ⟂ n, v ⟂ n, u ⟂ v, (u × v)·n > 0.
    fn tangents(
        &mut self,
        t: &Value,
        normal: &[Quadratic; 3],
        path: &str,
        source: &str,
    ) -> Result<[[Quadratic; 3]; 2], InputError> {
        let list = array(t, path)?;
        if list.len() != 2 {
            return Err(InputError::at(
                path,
                format!("expected two vectors [u, v], found {}", list.len()),
            ));
        }
        let u = self.vector3d::<3>(&list[0], &format!("{path}[0]"), source)?;
        let v = self.vector3d::<3>(&list[1], &format!("{path}[1]"), source)?;
        for (j, (w, name)) in [(&u, "u"), (&v, "v")].into_iter().enumerate() {
            if w.iter().all(|x| x.is_zero()) {
                return Err(InputError::at(
                    format!("{path}[{j}]"),
                    format!("the tangent {name} is the zero vector"),
                ));
            }
            let d = dot(w, normal);
            if !d.is_zero() {
                return Err(InputError::at(
                    format!("{path}[{j}]"),
                    format!("the tangent {name} is not orthogonal to the normal: {name}·n = {d}"),
                ));
            }
        }
        let uv = dot(&u, &v);
        if !uv.is_zero() {
            return Err(InputError::at(
                path,
                format!("the tangents are not orthogonal to each other: u·v = {uv}"),
            ));
        }
        // u, v nonzero, orthogonal and both ⟂ n: u × v is a nonzero multiple of n.
        let handed = dot(&cross(&u, &v), normal);
        if !handed.is_positive() {
            return Err(InputError::at(
                path,
                format!(
                    "the frame is left-handed: (u × v)·n = {handed} < 0; swap u and v \
                     (or negate one)"
                ),
            ));
        }
        Ok([u, v])
    }

    fn wrench3(
        &mut self,
        top: &Map<String, Value>,
        source: &str,
    ) -> Result<WrenchSet6<Quadratic>, InputError> {
        let given: Vec<&str> = ["wrench", "force", "wrenches", "wrench_box"]
            .into_iter()
            .filter(|k| top.contains_key(*k))
            .collect();
        if given.len() > 1 {
            return Err(InputError::at(
                given[1],
                format!(
                    "give one external wrench: `{}` and `{}` both appear",
                    given[0], given[1]
                ),
            ));
        }
        if top.contains_key("at") && !top.contains_key("force") {
            return Err(InputError::at("at", "`at` goes with `force`"));
        }
        match given.first().copied() {
            None => Err(InputError::at(
                "wrench",
                "missing field: give `wrench`, `force` + `at`, `wrenches` or `wrench_box`",
            )),
            Some("wrench") => Ok(WrenchSet6::Single(self.vector3d::<6>(
                &top["wrench"],
                "wrench",
                source,
            )?)),
            Some("force") => {
                let f = self.vector3d::<3>(&top["force"], "force", source)?;
                let at = self.vector3d::<3>(
                    top.get("at").ok_or_else(|| {
                        InputError::at(
                            "at",
                            "missing field: `force` needs `at`, the point it acts at",
                        )
                    })?,
                    "at",
                    source,
                )?;
                let tau = cross(&at, &f);
                let [fx, fy, fz] = f;
                let [tx, ty, tz] = tau;
                Ok(WrenchSet6::Single([fx, fy, fz, tx, ty, tz]))
            }
            Some("wrenches") => {
                let list = array(&top["wrenches"], "wrenches")?;
                if list.is_empty() {
                    return Err(InputError::at(
                        "wrenches",
                        "the wrench set needs at least one vertex",
                    ));
                }
                if list.len() > MAX_WRENCH_VERTICES {
                    return Err(InputError::at(
                        "wrenches",
                        format!(
                            "{} vertices; the limit is {MAX_WRENCH_VERTICES}",
                            list.len()
                        ),
                    ));
                }
                let mut ws = Vec::with_capacity(list.len());
                for (i, w) in list.iter().enumerate() {
                    ws.push(self.vector3d::<6>(w, &format!("wrenches[{i}]"), source)?);
                }
                Ok(WrenchSet6::Hull(ws))
            }
            Some(_) => {
                // 2⁶ = 64 vertices at most: within MAX_WRENCH_VERTICES.
                let m = object(&top["wrench_box"], "wrench_box")?;
                check_keys(m, &["center", "half_width"], "wrench_box")?;
                let center = self.vector3d::<6>(
                    m.get("center")
                        .ok_or_else(|| InputError::at("wrench_box.center", "missing field"))?,
                    "wrench_box.center",
                    source,
                )?;
                let hw = m
                    .get("half_width")
                    .ok_or_else(|| InputError::at("wrench_box.half_width", "missing field"))?;
                let half_width = self.vector3d::<6>(hw, "wrench_box.half_width", source)?;
                for (i, h) in half_width.iter().enumerate() {
                    if h.is_negative() {
                        return Err(InputError::at(
                            format!("wrench_box.half_width[{i}]"),
                            format!("a half width must be ≥ 0, got {h}"),
                        ));
                    }
                }
                Ok(WrenchSet6::Box { center, half_width })
            }
        }
    }

    fn preload3(
        &mut self,
        v: &Value,
        contacts: &[Contact3<Quadratic>],
        source: &str,
    ) -> Result<Vec<[Quadratic; 3]>, InputError> {
        let list = array(v, "preload")?;
        if list.len() != contacts.len() {
            return Err(InputError::at(
                "preload",
                format!(
                    "one entry per contact: {} contacts, {} preload entries",
                    contacts.len(),
                    list.len()
                ),
            ));
        }
        let mut out = Vec::with_capacity(list.len());
        for (i, (p, c)) in list.iter().zip(contacts).enumerate() {
            let path = format!("preload[{i}]");
            let m = object(p, &path)?;
            check_keys(m, &["tangential", "normal", "force"], &path)?;
            let alpha = if let Some(f) = m.get("force") {
                if m.contains_key("tangential") || m.contains_key("normal") {
                    return Err(InputError::at(
                        path,
                        "give either `force` or `tangential` + `normal`, not both",
                    ));
                }
                let f = self.vector3d::<3>(f, &join(&path, "force"), source)?;
                // u, v, n are pairwise orthogonal: f = Σ (f·e/|e|²) e over e ∈ {u, v, n}.
                let coord = |e: &[Quadratic; 3]| dot(&f, e) / &dot(e, e);
                [
                    coord(&c.tangents[0]),
                    coord(&c.tangents[1]),
                    coord(&c.normal),
                ]
            } else {
                let get = |key: &str| {
                    m.get(key).ok_or_else(|| {
                        InputError::at(join(&path, key), "missing field (or give `force`)")
                    })
                };
                let [au, av] =
                    self.vector3d::<2>(get("tangential")?, &join(&path, "tangential"), source)?;
                let an = self.number(get("normal")?, &join(&path, "normal"))?;
                [au, av, an]
            };
            if c.frictionless && !(alpha[0].is_zero() && alpha[1].is_zero()) {
                return Err(InputError::at(
                    path,
                    format!(
                        "contacts[{i}] is frictionless: its preload must be normal, but its \
                         tangential part is (α_u, α_v) = ({}, {})",
                        alpha[0], alpha[1]
                    ),
                ));
            }
            out.push(alpha);
        }
        Ok(out)
    }
}

/// `"friction_pyramid"`: an integer N with 3 ≤ N ≤ 64 (a JSON number or its text).
fn pyramid_sides(v: &Value) -> Result<u32, InputError> {
    let text = match v {
        Value::Number(n) => number_text(n),
        Value::String(s) => s.trim().to_string(),
        other => {
            return Err(InputError::at(
                "friction_pyramid",
                format!("expected an integer from 3 to 64, found {}", kind(other)),
            ))
        }
    };
    match text.parse::<u32>() {
        Ok(n) if PYRAMID_SIDES.contains(&n) => Ok(n),
        _ => Err(InputError::at(
            "friction_pyramid",
            format!(
                "expected an integer from 3 to 64 (the pyramid's sides), found `{}`",
                quoted(&text)
            ),
        )),
    }
}

/// A grasp file of either dimension.
#[derive(Debug, Clone, PartialEq, Eq)]
#[allow(clippy::large_enum_variant)] // one per file read; boxing would buy nothing
pub enum AnyGrasp {
    Planar(crate::input::Grasp<Quadratic>),
    Spatial(Grasp3<Quadratic>),
}

/// Reads a grasp file of either dimension: `"dimension": 2 | 3`, or inferred from the
/// length of the vectors. A planar file reads exactly as [`crate::parse_grasp`] reads it
/// (same values, same errors).
pub fn parse_any(text: &str) -> Result<AnyGrasp, InputError> {
    parse_any_value(&parse_value(text)?)
}

/// [`parse_any`] of a JSON document already read (`crate::json::parse_json`).
pub fn parse_any_value(v: &Value) -> Result<AnyGrasp, InputError> {
    if dimension_of(v)? == 3 {
        let top = object(v, "")?;
        Reader::new()
            .grasp3(top, dimension_source(top))
            .map(AnyGrasp::Spatial)
    } else {
        parse_grasp_value(v).map(AnyGrasp::Planar)
    }
}
