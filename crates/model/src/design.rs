//! The design file of `polybound design` (docs/design.md): candidate contact sites, how many
//! to choose, which must be used, and everything a grasp file says besides its contacts.
//!
//! A design file is read as the grasp file whose contacts are all the candidates: the same
//! reader validates it, and its errors name `candidates[i]` where the reader says
//! `contacts[i]`. A layout is a set of candidates; its grasp is that grasp restricted to
//! the layout's contacts (`Grasp::select`), and its file (`Design::layout_document`) the
//! grasp file a user could run every other command on.

use crate::input::{Grasp, InputError, MAX_FILE_BYTES};
use crate::json::parse_json;
use crate::spatial::{parse_any_value, AnyGrasp, Grasp3};
use polybound_exact::Quadratic;
use serde_json::{Map, Value};

/// Largest layout space `design` searches exhaustively; beyond it `--heuristic` is needed.
pub const MAX_EXHAUSTIVE_LAYOUTS: u128 = 2_000_000;

/// A validated design file.
#[derive(Debug, Clone)]
pub struct Design {
    pub name: Option<String>,
    /// The grasp of every candidate, in file order (no preload).
    pub grasp: AnyGrasp,
    /// `candidates[i].label`, or `None`.
    pub labels: Vec<Option<String>>,
    /// Layout sizes from `min` to `max` (`"choose": n` is n to n).
    pub choose: (usize, usize),
    /// Candidate indices (0-based, ascending) every layout contains.
    pub fixed: Vec<usize>,
    /// The file with `candidates`, `choose` and `fixed` taken out: the grasp file of a
    /// layout is this with its `contacts`.
    rest: Map<String, Value>,
    /// The candidates as grasp-file contacts (labels taken out).
    contacts: Vec<Value>,
}

fn at(field: &str, message: impl Into<String>) -> InputError {
    InputError::at(field, message)
}

/// `C(n, k)`, saturating.
pub fn binomial(n: usize, k: usize) -> u128 {
    if k > n {
        return 0;
    }
    let k = k.min(n - k);
    let mut r: u128 = 1;
    for i in 0..k {
        r = r.saturating_mul((n - i) as u128) / (i as u128 + 1);
    }
    r
}

/// The next k-subset of 0..n in lexicographic order (`idx` ascending); false after the last.
fn next_combination(idx: &mut [usize], n: usize) -> bool {
    let k = idx.len();
    for i in (0..k).rev() {
        if idx[i] < n - k + i {
            idx[i] += 1;
            for j in i + 1..k {
                idx[j] = idx[j - 1] + 1;
            }
            return true;
        }
    }
    false
}

fn count(v: &Value, field: &str) -> Result<usize, InputError> {
    let n = match v {
        Value::Number(n) => n.as_u64(),
        Value::String(s) => s.trim().parse::<u64>().ok(),
        _ => None,
    };
    n.map(|n| n as usize)
        .ok_or_else(|| at(field, format!("expected a whole number ≥ 0, got {v}")))
}

/// Reads a design file.
pub fn parse_design(text: &str) -> Result<Design, InputError> {
    if text.len() > MAX_FILE_BYTES {
        return Err(at(
            "",
            format!(
                "file is {} bytes; the limit is {MAX_FILE_BYTES}",
                text.len()
            ),
        ));
    }
    let v = parse_json(text)?;
    let Value::Object(mut rest) = v else {
        return Err(at("", "a design file is a JSON object"));
    };
    if rest.contains_key("contacts") {
        return Err(at(
            "contacts",
            "a design file gives `candidates` (the sites to choose from), not `contacts`",
        ));
    }
    if rest.contains_key("preload") {
        return Err(at(
            "preload",
            "a design file has no preload: `design` synthesises the optimal one for each layout",
        ));
    }
    let candidates = match rest.remove("candidates") {
        Some(Value::Array(a)) if !a.is_empty() => a,
        Some(Value::Array(_)) => return Err(at("candidates", "expected at least one candidate")),
        Some(other) => return Err(at("candidates", format!("expected an array, got {other}"))),
        None => {
            return Err(at(
                "candidates",
                "missing: the contact sites to choose from",
            ))
        }
    };
    let mut labels = Vec::with_capacity(candidates.len());
    let mut contacts = Vec::with_capacity(candidates.len());
    for (i, c) in candidates.into_iter().enumerate() {
        let Value::Object(mut c) = c else {
            return Err(at(&format!("candidates[{i}]"), "expected an object"));
        };
        labels.push(match c.remove("label") {
            None | Some(Value::Null) => None,
            Some(Value::String(s)) => Some(s),
            Some(other) => {
                return Err(at(
                    &format!("candidates[{i}].label"),
                    format!("expected a string, got {other}"),
                ))
            }
        });
        contacts.push(Value::Object(c));
    }
    let n = contacts.len();
    let choose = match rest.remove("choose") {
        None => return Err(at("choose", "missing: how many candidates a layout uses")),
        Some(Value::Object(m)) => {
            for k in m.keys() {
                if k != "min" && k != "max" {
                    return Err(at(
                        &format!("choose.{k}"),
                        "unknown key (expected min, max)",
                    ));
                }
            }
            let lo = m.get("min").map(|v| count(v, "choose.min")).transpose()?;
            let hi = m.get("max").map(|v| count(v, "choose.max")).transpose()?;
            (lo.unwrap_or(2), hi.unwrap_or(n))
        }
        Some(v) => {
            let k = count(&v, "choose")?;
            (k, k)
        }
    };
    if choose.0 < 2 {
        return Err(at(
            "choose",
            format!(
                "a layout needs at least 2 contacts, as a grasp does (got {})",
                choose.0
            ),
        ));
    }
    if choose.0 > choose.1 {
        return Err(at(
            "choose",
            format!("min {} is more than max {}", choose.0, choose.1),
        ));
    }
    if choose.1 > n {
        return Err(at(
            "choose",
            format!("{} is more than the {n} candidates", choose.1),
        ));
    }
    let mut fixed = match rest.remove("fixed") {
        None | Some(Value::Null) => Vec::new(),
        Some(Value::Array(a)) => a
            .iter()
            .enumerate()
            .map(|(j, v)| {
                let f = count(v, &format!("fixed[{j}]"))?;
                if f >= n {
                    return Err(at(
                        &format!("fixed[{j}]"),
                        format!("candidate {f} is out of range (0 … {})", n - 1),
                    ));
                }
                Ok(f)
            })
            .collect::<Result<Vec<usize>, InputError>>()?,
        Some(other) => {
            return Err(at(
                "fixed",
                format!("expected an array of candidate indices, got {other}"),
            ))
        }
    };
    let given = fixed.len();
    fixed.sort_unstable();
    fixed.dedup();
    if fixed.len() != given {
        return Err(at("fixed", "a candidate is listed twice"));
    }
    if fixed.len() > choose.1 {
        return Err(at(
            "fixed",
            format!(
                "{} fixed candidates do not fit in layouts of at most {}",
                fixed.len(),
                choose.1
            ),
        ));
    }
    let name = match rest.get("name") {
        Some(Value::String(s)) => Some(s.clone()),
        _ => None,
    };
    let mut doc = rest.clone();
    doc.insert("contacts".into(), Value::Array(contacts.clone()));
    let grasp = parse_any_value(&Value::Object(doc)).map_err(|mut e| {
        if let Some(tail) = e.field.strip_prefix("contacts") {
            e.field = format!("candidates{tail}");
        }
        e
    })?;
    let design = Design {
        name,
        grasp,
        labels,
        choose,
        fixed,
        rest,
        contacts,
    };
    design.refuse_duplicates()?;
    Ok(design)
}

impl Design {
    /// The number of candidates.
    pub fn candidates(&self) -> usize {
        self.contacts.len()
    }

    /// How many layouts the file asks for: Σ over sizes s of C(n − f, s − f).
    pub fn layouts_total(&self) -> u128 {
        let (n, f) = (self.candidates(), self.fixed.len());
        (self.choose.0.max(f)..=self.choose.1)
            .map(|s| binomial(n - f, s - f))
            .fold(0u128, |a, b| a.saturating_add(b))
    }

    /// Every layout, each ascending, by size and then lexicographically.
    pub fn layouts(&self) -> Vec<Vec<usize>> {
        let free: Vec<usize> = (0..self.candidates())
            .filter(|i| !self.fixed.contains(i))
            .collect();
        let mut out = Vec::new();
        for s in self.choose.0.max(self.fixed.len())..=self.choose.1 {
            let k = s - self.fixed.len();
            let mut idx: Vec<usize> = (0..k).collect();
            loop {
                let mut l: Vec<usize> = self.fixed.clone();
                l.extend(idx.iter().map(|&j| free[j]));
                l.sort_unstable();
                out.push(l);
                if !next_combination(&mut idx, free.len()) {
                    break;
                }
            }
        }
        out
    }

    /// The grasp file of a layout: the design's keys with the layout's candidates as
    /// `contacts` (and `preload` when given), as JSON text.
    pub fn layout_document(&self, layout: &[usize], preload: Option<Value>) -> String {
        let mut doc = Map::new();
        for (k, v) in &self.rest {
            doc.insert(k.clone(), v.clone());
        }
        doc.insert(
            "contacts".into(),
            Value::Array(layout.iter().map(|&i| self.contacts[i].clone()).collect()),
        );
        if let Some(p) = preload {
            doc.insert("preload".into(), p);
        }
        let mut s = serde_json::to_string_pretty(&Value::Object(doc)).expect("JSON");
        s.push('\n');
        s
    }

    /// The label of candidate `i`, or `#i` (0-based) without one.
    pub fn label(&self, i: usize) -> String {
        self.labels[i].clone().unwrap_or_else(|| format!("#{i}"))
    }

    fn refuse_duplicates(&self) -> Result<(), InputError> {
        let n = self.candidates();
        let same = |i: usize, j: usize| match &self.grasp {
            AnyGrasp::Planar(g) => {
                g.contacts[i].position == g.contacts[j].position
                    && g.contacts[i].normal == g.contacts[j].normal
            }
            AnyGrasp::Spatial(g) => {
                g.contacts[i].position == g.contacts[j].position
                    && g.contacts[i].normal == g.contacts[j].normal
            }
        };
        for j in 1..n {
            for i in 0..j {
                if same(i, j) {
                    return Err(at(
                        &format!("candidates[{j}]"),
                        format!("the same site as candidates[{i}] (position and normal)"),
                    ));
                }
            }
        }
        Ok(())
    }
}

impl Grasp<Quadratic> {
    /// The grasp of the contacts `layout` (indices into `contacts`, in that order), with their
    /// stiffness intervals and without a preload.
    pub fn select(&self, layout: &[usize]) -> Grasp<Quadratic> {
        Grasp {
            name: self.name.clone(),
            contacts: layout.iter().map(|&i| self.contacts[i].clone()).collect(),
            wrench: self.wrench.clone(),
            preload: None,
            stiffness: self
                .stiffness
                .as_ref()
                .map(|s| layout.iter().map(|&i| s[i].clone()).collect()),
            stiffness_ratio: self.stiffness_ratio.clone(),
            radicand: self.radicand,
        }
    }
}

impl Grasp3<Quadratic> {
    /// The grasp of the contacts `layout`, without a preload.
    pub fn select(&self, layout: &[usize]) -> Grasp3<Quadratic> {
        Grasp3 {
            name: self.name.clone(),
            contacts: layout.iter().map(|&i| self.contacts[i].clone()).collect(),
            wrench: self.wrench.clone(),
            friction: self.friction.clone(),
            preload: None,
            friction_pyramid: self.friction_pyramid,
            radicand: self.radicand,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(extra: &str) -> String {
        format!(
            r#"{{"name": "d", "candidates": [
              {{"position": ["0", "-1"], "normal": ["0", "1"], "label": "floor"}},
              {{"position": ["0", "1"], "normal": ["0", "-1"]}},
              {{"position": ["-1", "0"], "normal": ["1", "0"]}},
              {{"position": ["1", "0"], "normal": ["-1", "0"]}}],
              "friction": "1/2", "wrench": ["0", "-1", "0"]{extra}}}"#
        )
    }

    #[test]
    fn layouts_are_every_combination_with_the_fixed_candidates() {
        let d = parse_design(&file(r#", "choose": 2, "fixed": [3]"#)).unwrap();
        assert_eq!(d.layouts(), vec![vec![0, 3], vec![1, 3], vec![2, 3]]);
        assert_eq!(d.layouts_total(), 3);
        let d = parse_design(&file(r#", "choose": {"min": 2, "max": 4}"#)).unwrap();
        // C(4,2) + C(4,3) + C(4,4) = 6 + 4 + 1
        assert_eq!(d.layouts().len(), 11);
        assert_eq!(d.layouts_total(), 11);
        let d = parse_design(&file(r#", "choose": 3, "fixed": [0, 2]"#)).unwrap();
        assert_eq!(d.layouts(), vec![vec![0, 1, 2], vec![0, 2, 3]]);
        assert_eq!(d.label(0), "floor");
        assert_eq!(d.label(2), "#2");
    }

    #[test]
    fn bad_designs_name_their_field() {
        let e = |extra: &str| parse_design(&file(extra)).unwrap_err().field;
        assert_eq!(e(r#", "choose": 5"#), "choose");
        assert_eq!(e(r#", "choose": 2, "fixed": [4]"#), "fixed[0]");
        assert_eq!(e(r#", "choose": 2, "fixed": [0, 1, 2]"#), "fixed");
        assert_eq!(e(r#", "choose": 1"#), "choose");
        assert_eq!(e(r#", "choose": 2, "fixed": [1, 1]"#), "fixed");
        assert_eq!(e(r#", "choose": {"min": 3, "max": 2}"#), "choose");
        assert_eq!(e(""), "choose");
        let dup = r#"{"candidates": [{"position": ["0", "0"], "normal": ["0", "1"]},
            {"position": ["0", "0"], "normal": ["0", "1"]}], "choose": 2, "wrench": ["0","0","1"]}"#;
        assert_eq!(parse_design(dup).unwrap_err().field, "candidates[1]");
        let bad = r#"{"candidates": [{"position": ["0", "0"], "normal": ["0", "0"]},
            {"position": ["1", "0"], "normal": ["0", "1"]}], "choose": 2, "wrench": ["0","0","1"]}"#;
        assert_eq!(parse_design(bad).unwrap_err().field, "candidates[0].normal");
    }

    #[test]
    fn a_layout_document_is_a_grasp_file_of_its_candidates() {
        let d = parse_design(&file(r#", "choose": 2"#)).unwrap();
        let text = d.layout_document(&[1, 2], None);
        let g = crate::parse_grasp(&text).unwrap();
        let AnyGrasp::Planar(all) = &d.grasp else {
            panic!()
        };
        assert_eq!(g.contacts, all.select(&[1, 2]).contacts);
        assert!(!text.contains("label") && !text.contains("choose"));
    }
}
