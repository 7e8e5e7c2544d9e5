//! The planar grasp types: the wrench set, the contacts, the stiffness intervals and the
//! validated [`Grasp`], with [`Grasp::convert`] into the field the engine runs in.

use polybound_exact::{OrderedField, Quadratic};

/// An external wrench (f_x, f_y, τ).
pub type Wrench<F> = [F; 3];

/// The external wrench of the file: one wrench or a convex set given by its vertices. W = 3
/// in the plane (`Wrench`), 6 in space (`crate::spatial::Wrench6`; `WrenchSet6` is
/// `WrenchSet<F, 6>`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum WrenchSet<F, const W: usize = 3> {
    /// `"wrench"` or `"force"` + `"at"`.
    Single([F; W]),
    /// `"wrenches"`: the convex hull of these.
    Hull(Vec<[F; W]>),
    /// `"wrench_box"`: center ± half widths.
    Box { center: [F; W], half_width: [F; W] },
}

impl<F: OrderedField, const W: usize> WrenchSet<F, W> {
    /// The vertices of the set, distinct, in the order given (a box: corner c has
    /// center_a + half_width_a where bit a of c is set, else center_a − half_width_a; up to
    /// 2^W corners, fewer when a half width is zero).
    pub fn vertices(&self) -> Vec<[F; W]> {
        let mut out: Vec<[F; W]> = Vec::new();
        let mut push = |w: [F; W]| {
            if !out.contains(&w) {
                out.push(w)
            }
        };
        match self {
            WrenchSet::Single(w) => push(w.clone()),
            WrenchSet::Hull(ws) => ws.iter().cloned().for_each(push),
            WrenchSet::Box { center, half_width } => {
                for corner in 0..1usize << W {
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

impl<F, const W: usize> WrenchSet<F, W> {
    /// The same set with every number mapped by `f`; `None` where `f` gives `None`.
    pub(crate) fn try_map<G>(&self, f: impl Fn(&F) -> Option<G>) -> Option<WrenchSet<G, W>> {
        let m = |w: &[F; W]| -> Option<[G; W]> {
            let v: Vec<G> = w.iter().map(&f).collect::<Option<_>>()?;
            v.try_into().ok()
        };
        Some(match self {
            WrenchSet::Single(w) => WrenchSet::Single(m(w)?),
            WrenchSet::Hull(ws) => WrenchSet::Hull(ws.iter().map(m).collect::<Option<_>>()?),
            WrenchSet::Box { center, half_width } => WrenchSet::Box {
                center: m(center)?,
                half_width: m(half_width)?,
            },
        })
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
            wrench: self.wrench.try_map(|x| Some(f(x)))?,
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
