//! The grasp file of docs/format.md ("Input file"), read exactly and validated at the edge.
//!
//! [`parse_grasp`] turns file text into a [`Grasp`] over [`Quadratic`] (every number of the
//! file lives in Q or in one Q(√d)); [`Grasp::convert`] moves it into the field the engine
//! runs in. Every error is an [`InputError`] naming the field (`contacts[2].normal`) or, for
//! JSON syntax, the line and column.
//!
//! Why one file: not yet split; candidates: the grasp types (`WrenchSet` … `Grasp::convert`),
//! the reading machinery the 3-D reader shares (`Reader`'s number methods, `check_keys`,
//! `closest`, `object`, `array`, `kind`, `join`, `declared_dimension`) and the planar reader
//! proper (`Reader::grasp` … `Reader::stiffness`, `check_equilibrium`).

use crate::json::{number_text, parse_json, quoted, SyntaxError};
use polybound_exact::{parse_number, OrderedField, Quadratic};
use serde_json::{Map, Value};
use std::fmt;

/// Most contacts a file may have. The limit bounds what a file can ask for, not the work:
/// grasps with hundreds of contacts are a use case (topes to k = 400, `check` at
/// k = 200), while the exact work of `check` and `bound` grows much faster than k. That work
/// is bounded by the global `--timeout` (exit 2 with a message), and the size of `bound`'s
/// report by its own guard (`guard::bound` in `src/cmd/guard.rs`: `--summary` past half the
/// available memory), not by refusing files here.
pub const MAX_CONTACTS: usize = 1000;
/// Most vertices a wrench set may have (a `wrench_box` has 8).
pub const MAX_WRENCH_VERTICES: usize = 4096;
/// Largest input file, in bytes.
pub const MAX_FILE_BYTES: usize = 64 * 1024 * 1024;

/// What is wrong with an input, and where.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InputError {
    /// The field path (`contacts[1].normal[0]`), empty for the whole file.
    pub field: String,
    /// Line and column, for JSON syntax errors.
    pub position: Option<(usize, usize)>,
    pub message: String,
}

impl InputError {
    pub fn at(field: impl Into<String>, message: impl Into<String>) -> Self {
        InputError {
            field: field.into(),
            position: None,
            message: message.into(),
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (&self.position, self.field.is_empty()) {
            (Some((l, c)), _) => write!(f, "line {l}, column {c}: {}", self.message),
            (None, true) => write!(f, "{}", self.message),
            (None, false) => write!(f, "{}: {}", self.field, self.message),
        }
    }
}
impl std::error::Error for InputError {}

impl From<SyntaxError> for InputError {
    fn from(e: SyntaxError) -> Self {
        InputError {
            field: String::new(),
            position: Some((e.line, e.column)),
            message: format!("invalid JSON: {}", e.message),
        }
    }
}

/// An external wrench (f_x, f_y, τ).
pub type Wrench<F> = [F; 3];

/// The external wrench of the file: one wrench or a convex set given by its vertices.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum WrenchSet<F> {
    /// `"wrench"` or `"force"` + `"at"`.
    Single(Wrench<F>),
    /// `"wrenches"`: the convex hull of these.
    Hull(Vec<Wrench<F>>),
    /// `"wrench_box"`: center ± half widths.
    Box {
        center: Wrench<F>,
        half_width: Wrench<F>,
    },
}

impl<F: OrderedField> WrenchSet<F> {
    /// The vertices of the set (distinct; a box with zero half widths collapses).
    pub fn vertices(&self) -> Vec<Wrench<F>> {
        let mut out: Vec<Wrench<F>> = Vec::new();
        let mut push = |w: Wrench<F>| {
            if !out.contains(&w) {
                out.push(w)
            }
        };
        match self {
            WrenchSet::Single(w) => push(w.clone()),
            WrenchSet::Hull(ws) => ws.iter().cloned().for_each(push),
            WrenchSet::Box { center, half_width } => {
                for corner in 0..8 {
                    let w = std::array::from_fn(|a| {
                        let h = half_width[a].clone();
                        if corner >> a & 1 == 1 {
                            center[a].clone() + h
                        } else {
                            center[a].clone() - h
                        }
                    });
                    push(w);
                }
            }
        }
        out
    }

    fn map<G>(&self, f: &impl Fn(&F) -> G) -> WrenchSet<G> {
        let m = |w: &Wrench<F>| -> Wrench<G> { [f(&w[0]), f(&w[1]), f(&w[2])] };
        match self {
            WrenchSet::Single(w) => WrenchSet::Single(m(w)),
            WrenchSet::Hull(ws) => WrenchSet::Hull(ws.iter().map(m).collect()),
            WrenchSet::Box { center, half_width } => WrenchSet::Box {
                center: m(center),
                half_width: m(half_width),
            },
        }
    }
}

/// One frictional point contact.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Contact<F> {
    pub position: [F; 2],
    /// Points into the object; need not be unit.
    pub normal: [F; 2],
    /// μ of this contact (its own or the file's), if given.
    pub friction: Option<F>,
}

impl<F: OrderedField> Contact<F> {
    /// t = (n_y, −n_x), so that (t, n) is right-handed.
    pub fn tangent(&self) -> [F; 2] {
        [self.normal[1].clone(), -self.normal[0].clone()]
    }
    /// |n|², exact.
    pub fn normal_norm2(&self) -> F {
        self.normal[0].clone() * &self.normal[0] + self.normal[1].clone() * &self.normal[1]
    }
}

/// A stiffness interval [lo, hi] per direction; `hi = None` is +∞ (Corollary 3.2).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StiffnessInterval<F> {
    pub tangential: (F, Option<F>),
    pub normal: (F, Option<F>),
}

/// A validated grasp file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Grasp<F> {
    pub name: Option<String>,
    pub contacts: Vec<Contact<F>>,
    pub wrench: WrenchSet<F>,
    /// Per contact (α_t, α_n); checked to be in equilibrium.
    pub preload: Option<Vec<[F; 2]>>,
    pub stiffness: Option<Vec<StiffnessInterval<F>>>,
    pub stiffness_ratio: Option<F>,
    /// d when the file computes in Q(√d).
    pub radicand: Option<u64>,
}

impl<F: OrderedField> Grasp<F> {
    /// The field's name as reports print it: `Q` or `Q(sqrt(d))`.
    pub fn field_name(&self) -> String {
        match self.radicand {
            None => "Q".to_string(),
            Some(d) => format!("Q(sqrt({d}))"),
        }
    }
}

impl Grasp<Quadratic> {
    /// The same grasp over another field. `None` if a value does not belong to `G`
    /// (a √d value asked for in the rationals): choose `G` by [`Grasp::radicand`].
    pub fn convert<G: OrderedField>(&self) -> Option<Grasp<G>> {
        let bad = std::cell::Cell::new(false);
        let f = |q: &Quadratic| -> G {
            G::from_quadratic(q).unwrap_or_else(|| {
                bad.set(true);
                G::zero()
            })
        };
        let pair = |p: &[Quadratic; 2]| [f(&p[0]), f(&p[1])];
        let g = Grasp {
            name: self.name.clone(),
            contacts: self
                .contacts
                .iter()
                .map(|c| Contact {
                    position: pair(&c.position),
                    normal: pair(&c.normal),
                    friction: c.friction.as_ref().map(f),
                })
                .collect(),
            wrench: self.wrench.map(&f),
            preload: self.preload.as_ref().map(|p| p.iter().map(pair).collect()),
            stiffness: self.stiffness.as_ref().map(|s| {
                s.iter()
                    .map(|i| StiffnessInterval {
                        tangential: (f(&i.tangential.0), i.tangential.1.as_ref().map(f)),
                        normal: (f(&i.normal.0), i.normal.1.as_ref().map(f)),
                    })
                    .collect()
            }),
            stiffness_ratio: self.stiffness_ratio.as_ref().map(f),
            radicand: self.radicand,
        };
        (!bad.get()).then_some(g)
    }
}

/// Reads and validates a grasp file's text.
pub fn parse_grasp(text: &str) -> Result<Grasp<Quadratic>, InputError> {
    let v = parse_value(text)?;
    parse_grasp_value(&v)
}

/// The file's JSON, refused beyond [`MAX_FILE_BYTES`] (shared with the 3-D reader).
pub(crate) fn parse_value(text: &str) -> Result<Value, InputError> {
    if text.len() > MAX_FILE_BYTES {
        return Err(InputError::at(
            "",
            format!(
                "file is {} bytes; the limit is {MAX_FILE_BYTES}",
                text.len()
            ),
        ));
    }
    Ok(parse_json(text)?)
}

/// A planar grasp from the file's parsed JSON.
pub(crate) fn parse_grasp_value(v: &Value) -> Result<Grasp<Quadratic>, InputError> {
    let mut r = Reader::new();
    r.grasp(v)
}

/// Reads numbers and vectors exactly, remembering the file's one radicand (shared with the
/// 3-D reader, so that both give the same errors for the same numbers).
pub(crate) struct Reader {
    /// (d, field where it first appeared)
    pub(crate) radicand: Option<(u64, String)>,
}

/// `"dimension"` of a file: `None` when absent, else 2 or 3 (anything else is an error).
pub(crate) fn declared_dimension(top: &Map<String, Value>) -> Result<Option<u8>, InputError> {
    let Some(v) = top.get("dimension") else {
        return Ok(None);
    };
    let text = match v {
        Value::Number(n) => number_text(n),
        Value::String(s) => s.trim().to_string(),
        other => {
            return Err(InputError::at(
                "dimension",
                format!("expected 2 or 3, found {}", kind(other)),
            ))
        }
    };
    match text.as_str() {
        "2" => Ok(Some(2)),
        "3" => Ok(Some(3)),
        _ => Err(InputError::at(
            "dimension",
            format!("expected 2 or 3, found `{}`", quoted(&text)),
        )),
    }
}

const TOP_KEYS: &[&str] = &[
    "name",
    "dimension",
    "contacts",
    "wrench",
    "force",
    "at",
    "wrenches",
    "wrench_box",
    "friction",
    "preload",
    "stiffness",
    "stiffness_ratio",
];
const CONTACT_KEYS: &[&str] = &["position", "normal", "friction"];

pub(crate) fn object<'a>(v: &'a Value, path: &str) -> Result<&'a Map<String, Value>, InputError> {
    v.as_object()
        .ok_or_else(|| InputError::at(path, format!("expected an object, found {}", kind(v))))
}

pub(crate) fn array<'a>(v: &'a Value, path: &str) -> Result<&'a Vec<Value>, InputError> {
    v.as_array()
        .ok_or_else(|| InputError::at(path, format!("expected an array, found {}", kind(v))))
}

pub(crate) fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

pub(crate) fn check_keys(
    m: &Map<String, Value>,
    allowed: &[&str],
    path: &str,
) -> Result<(), InputError> {
    for k in m.keys() {
        if !allowed.contains(&k.as_str()) {
            let hint = closest(k, allowed)
                .map(|s| format!(" (did you mean `{s}`?)"))
                .unwrap_or_default();
            // the key as the file spells it, but on one line and at most 40 characters
            let k = quoted(k);
            let field = if path.is_empty() {
                k.clone()
            } else {
                format!("{path}.{k}")
            };
            return Err(InputError::at(
                field,
                format!("unknown key `{k}`{hint}; allowed: {}", allowed.join(", ")),
            ));
        }
    }
    Ok(())
}

/// The allowed key within edit distance 2, for typo hints.
pub(crate) fn closest<'a>(k: &str, allowed: &[&'a str]) -> Option<&'a str> {
    allowed
        .iter()
        .map(|a| (edit_distance(k, a), *a))
        .filter(|(d, _)| *d <= 2)
        .min()
        .map(|(_, a)| a)
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1];
        for (j, cb) in b.iter().enumerate() {
            cur.push(
                (prev[j] + usize::from(ca != *cb))
                    .min(prev[j + 1] + 1)
                    .min(cur[j] + 1),
            );
        }
        prev = cur;
    }
    prev[b.len()]
}

pub(crate) fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

impl Reader {
    pub(crate) fn new() -> Self {
        Reader { radicand: None }
    }

    pub(crate) fn number(&mut self, v: &Value, path: &str) -> Result<Quadratic, InputError> {
        let text = match v {
            Value::String(s) => s.clone(),
            Value::Number(n) => number_text(n),
            other => {
                return Err(InputError::at(
                    path,
                    format!("expected a number, found {}", kind(other)),
                ))
            }
        };
        let p = parse_number(text.trim()).map_err(|e| {
            InputError::at(
                path,
                format!("`{}` is not an exact number: {e}", quoted(&text)),
            )
        })?;
        if let Some(d) = p.radicand {
            match &self.radicand {
                Some((d0, first)) if *d0 != d => {
                    return Err(InputError::at(
                        path,
                        format!("sqrt({d}) mixes square-root radicands: {first} uses sqrt({d0}); one file must use one radicand"),
                    ))
                }
                Some(_) => {}
                None => self.radicand = Some((d, path.to_string())),
            }
        }
        Ok(p.value)
    }

    pub(crate) fn vector<const N: usize>(
        &mut self,
        v: &Value,
        path: &str,
    ) -> Result<[Quadratic; N], InputError> {
        let a = array(v, path)?;
        if a.len() != N {
            return Err(InputError::at(
                path,
                format!("expected {N} numbers, found {}", a.len()),
            ));
        }
        let mut out = Vec::with_capacity(N);
        for (i, x) in a.iter().enumerate() {
            out.push(self.number(x, &format!("{path}[{i}]"))?);
        }
        Ok(out.try_into().expect("length checked"))
    }

    pub(crate) fn nonnegative(
        &mut self,
        v: &Value,
        path: &str,
        what: &str,
    ) -> Result<Quadratic, InputError> {
        let x = self.number(v, path)?;
        if x.is_negative() {
            return Err(InputError::at(path, format!("{what} must be ≥ 0, got {x}")));
        }
        Ok(x)
    }

    fn grasp(&mut self, v: &Value) -> Result<Grasp<Quadratic>, InputError> {
        let top = object(v, "")?;
        check_keys(top, TOP_KEYS, "")?;
        // `"dimension": 2` may say what the shape of the vectors already says.
        if declared_dimension(top)? == Some(3) {
            return Err(InputError::at(
                "dimension",
                "a three-dimensional file (docs/spatial.md); this reads planar files only",
            ));
        }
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
        let file_mu = match top.get("friction") {
            None => None,
            Some(x) => Some(self.nonnegative(x, "friction", "the friction coefficient")?),
        };
        let contacts = self.contacts(top, &file_mu)?;
        let wrench = self.wrench(top)?;
        let preload = match top.get("preload") {
            None => None,
            Some(p) => Some(self.preload(p, &contacts)?),
        };
        let stiffness = match top.get("stiffness") {
            None => None,
            Some(s) => Some(self.stiffness(s, contacts.len())?),
        };
        let stiffness_ratio = match top.get("stiffness_ratio") {
            None => None,
            Some(x) => {
                let r = self.number(x, "stiffness_ratio")?;
                if r < Quadratic::one() {
                    return Err(InputError::at(
                        "stiffness_ratio",
                        format!("a stiffness ratio must be ≥ 1, got {r}"),
                    ));
                }
                if stiffness.is_some() {
                    return Err(InputError::at(
                        "stiffness_ratio",
                        "give either `stiffness` or `stiffness_ratio`, not both",
                    ));
                }
                Some(r)
            }
        };
        let grasp = Grasp {
            name,
            contacts,
            wrench,
            preload,
            stiffness,
            stiffness_ratio,
            radicand: self.radicand.as_ref().map(|(d, _)| *d),
        };
        if let Some(p) = &grasp.preload {
            check_equilibrium(&grasp.contacts, p)?;
        }
        Ok(grasp)
    }

    fn contacts(
        &mut self,
        top: &Map<String, Value>,
        file_mu: &Option<Quadratic>,
    ) -> Result<Vec<Contact<Quadratic>>, InputError> {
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
            check_keys(m, CONTACT_KEYS, &path)?;
            let get = |key: &str| {
                m.get(key)
                    .ok_or_else(|| InputError::at(join(&path, key), "missing field"))
            };
            let position = self.vector::<2>(get("position")?, &join(&path, "position"))?;
            let normal = self.vector::<2>(get("normal")?, &join(&path, "normal"))?;
            if normal.iter().all(|x| x.is_zero()) {
                return Err(InputError::at(
                    join(&path, "normal"),
                    "the normal is the zero vector; it must point into the object",
                ));
            }
            let friction = match m.get("friction") {
                Some(x) => Some(self.nonnegative(
                    x,
                    &join(&path, "friction"),
                    "the friction coefficient",
                )?),
                None => file_mu.clone(),
            };
            out.push(Contact {
                position,
                normal,
                friction,
            });
        }
        Ok(out)
    }

    fn wrench(&mut self, top: &Map<String, Value>) -> Result<WrenchSet<Quadratic>, InputError> {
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
            Some("wrench") => Ok(WrenchSet::Single(
                self.vector::<3>(&top["wrench"], "wrench")?,
            )),
            Some("force") => {
                let f = self.vector::<2>(&top["force"], "force")?;
                let at = self.vector::<2>(
                    top.get("at").ok_or_else(|| {
                        InputError::at(
                            "at",
                            "missing field: `force` needs `at`, the point it acts at",
                        )
                    })?,
                    "at",
                )?;
                // τ = at × f
                let tau = at[0].clone() * &f[1] - at[1].clone() * &f[0];
                let [fx, fy] = f;
                Ok(WrenchSet::Single([fx, fy, tau]))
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
                let mut ws = Vec::new();
                for (i, w) in list.iter().enumerate() {
                    ws.push(self.vector::<3>(w, &format!("wrenches[{i}]"))?);
                }
                Ok(WrenchSet::Hull(ws))
            }
            Some(_) => {
                let m = object(&top["wrench_box"], "wrench_box")?;
                check_keys(m, &["center", "half_width"], "wrench_box")?;
                let center = self.vector::<3>(
                    m.get("center")
                        .ok_or_else(|| InputError::at("wrench_box.center", "missing field"))?,
                    "wrench_box.center",
                )?;
                let hw = m
                    .get("half_width")
                    .ok_or_else(|| InputError::at("wrench_box.half_width", "missing field"))?;
                let half_width = self.vector::<3>(hw, "wrench_box.half_width")?;
                for (i, h) in half_width.iter().enumerate() {
                    if h.is_negative() {
                        return Err(InputError::at(
                            format!("wrench_box.half_width[{i}]"),
                            format!("a half width must be ≥ 0, got {h}"),
                        ));
                    }
                }
                Ok(WrenchSet::Box { center, half_width })
            }
        }
    }

    fn preload(
        &mut self,
        v: &Value,
        contacts: &[Contact<Quadratic>],
    ) -> Result<Vec<[Quadratic; 2]>, InputError> {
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
        let mut out = Vec::new();
        for (i, (p, c)) in list.iter().zip(contacts).enumerate() {
            let path = format!("preload[{i}]");
            let m = object(p, &path)?;
            check_keys(m, &["tangential", "normal", "force"], &path)?;
            if let Some(f) = m.get("force") {
                if m.contains_key("tangential") || m.contains_key("normal") {
                    return Err(InputError::at(
                        path,
                        "give either `force` or `tangential` + `normal`, not both",
                    ));
                }
                let f = self.vector::<2>(f, &join(&path, "force"))?;
                // f = α_t t + α_n n with t ⊥ n and |t| = |n|: α = (f·t, f·n)/|n|².
                let n2 = c.normal_norm2();
                let t = c.tangent();
                let at = (f[0].clone() * &t[0] + f[1].clone() * &t[1]) / &n2;
                let an = (f[0].clone() * &c.normal[0] + f[1].clone() * &c.normal[1]) / &n2;
                out.push([at, an]);
            } else {
                let get = |key: &str| {
                    m.get(key).ok_or_else(|| {
                        InputError::at(join(&path, key), "missing field (or give `force`)")
                    })
                };
                let at = self.number(get("tangential")?, &join(&path, "tangential"))?;
                let an = self.number(get("normal")?, &join(&path, "normal"))?;
                out.push([at, an]);
            }
        }
        Ok(out)
    }

    fn stiffness(
        &mut self,
        v: &Value,
        k: usize,
    ) -> Result<Vec<StiffnessInterval<Quadratic>>, InputError> {
        let list = array(v, "stiffness")?;
        if list.len() != k {
            return Err(InputError::at(
                "stiffness",
                format!(
                    "one entry per contact: {k} contacts, {} stiffness entries",
                    list.len()
                ),
            ));
        }
        let mut out = Vec::new();
        for (i, s) in list.iter().enumerate() {
            let path = format!("stiffness[{i}]");
            let m = object(s, &path)?;
            check_keys(m, &["tangential", "normal"], &path)?;
            let mut interval = |key: &str| -> Result<(Quadratic, Option<Quadratic>), InputError> {
                let p = join(&path, key);
                let a = array(
                    m.get(key)
                        .ok_or_else(|| InputError::at(&p, "missing field"))?,
                    &p,
                )?;
                if a.len() != 2 {
                    return Err(InputError::at(
                        &p,
                        format!("expected [lo, hi], found {} values", a.len()),
                    ));
                }
                let lo = self.nonnegative(&a[0], &format!("{p}[0]"), "a stiffness bound")?;
                let hi = match &a[1] {
                    Value::String(s) if s.trim() == "inf" => None,
                    x => Some(self.nonnegative(x, &format!("{p}[1]"), "a stiffness bound")?),
                };
                if let Some(h) = &hi {
                    if h < &lo {
                        return Err(InputError::at(&p, format!("lo = {lo} exceeds hi = {h}")));
                    }
                    if h.is_zero() {
                        return Err(InputError::at(&p, "hi = 0 leaves no positive stiffness"));
                    }
                }
                Ok((lo, hi))
            };
            let tangential = interval("tangential")?;
            let normal = interval("normal")?;
            out.push(StiffnessInterval { tangential, normal });
        }
        Ok(out)
    }
}

/// Ḡ f0 = 0, or an error naming the residual wrench.
fn check_equilibrium(
    contacts: &[Contact<Quadratic>],
    preload: &[[Quadratic; 2]],
) -> Result<(), InputError> {
    let mut r = [Quadratic::zero(), Quadratic::zero(), Quadratic::zero()];
    for (c, [at, an]) in contacts.iter().zip(preload) {
        let t = c.tangent();
        let fx = at.clone() * &t[0] + an.clone() * &c.normal[0];
        let fy = at.clone() * &t[1] + an.clone() * &c.normal[1];
        let tau = c.position[0].clone() * &fy - c.position[1].clone() * &fx;
        r = [r[0].clone() + fx, r[1].clone() + fy, r[2].clone() + tau];
    }
    if r.iter().all(|x| x.is_zero()) {
        Ok(())
    } else {
        Err(InputError::at(
            "preload",
            format!(
                "the preload is not in equilibrium: its net wrench is ({}, {}, {}), not 0",
                r[0], r[1], r[2]
            ),
        ))
    }
}
