//! The three-dimensional grasp types: the wrench set in R⁶, the contacts with their tangent
//! frames (and the default frame), the validated [`Grasp3`] with [`Grasp3::convert`], and
//! the exact vector algebra they use.

use polybound_exact::{OrderedField, Quadratic};

/// A wrench (f_x, f_y, f_z, τ_x, τ_y, τ_z), τ = p × f about the object-frame origin.
pub type Wrench6<F> = [F; 6];

/// The external wrench: one wrench or a convex set given by its vertices (the planar type at
/// W = 6: a box has up to 64 vertices).
pub type WrenchSet6<F> = crate::input::WrenchSet<F, 6>;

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
        let wrench = self.wrench.try_map(f)?;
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
