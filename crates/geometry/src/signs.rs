//! Sign vectors over the 2k coordinates, written as docs/format.md ("Conventions") does: a
//! string over `+ - 0`.

use polybound_exact::OrderedField;
use std::cmp::Ordering;
use std::fmt;

/// One sign per coordinate: −1, 0 or +1.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct SignVector(pub Vec<i8>);

impl SignVector {
    pub fn of<F: OrderedField>(y: &[F]) -> Self {
        SignVector(y.iter().map(sign_of).collect())
    }

    pub fn len(&self) -> usize {
        self.0.len()
    }
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// Every nonzero entry of `self` equals that of `other` (`self` ≤ `other` in the face
    /// order): a point with signs `self` lies in the closed orthant of `other`.
    pub fn conforms_to(&self, other: &SignVector) -> bool {
        self.0.iter().zip(&other.0).all(|(a, b)| *a == 0 || a == b)
    }

    pub fn has_zero(&self) -> bool {
        self.0.contains(&0)
    }

    pub fn negated(&self) -> SignVector {
        SignVector(self.0.iter().map(|s| -s).collect())
    }

    /// Parses `+-0` text (for tests and certificates).
    pub fn parse(s: &str) -> Option<SignVector> {
        s.chars()
            .map(|c| match c {
                '+' => Some(1),
                '-' => Some(-1),
                '0' => Some(0),
                _ => None,
            })
            .collect::<Option<Vec<i8>>>()
            .map(SignVector)
    }
}

pub fn sign_of<F: OrderedField>(x: &F) -> i8 {
    match x.sign() {
        Ordering::Greater => 1,
        Ordering::Less => -1,
        Ordering::Equal => 0,
    }
}

impl fmt::Display for SignVector {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for s in &self.0 {
            f.write_str(match s {
                1 => "+",
                -1 => "-",
                _ => "0",
            })?;
        }
        Ok(())
    }
}
