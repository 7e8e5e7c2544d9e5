//! (issue 8) placeholder, filled by its owner.
