//! Sign-off of three-dimensional grasps (issue 8): exact circular friction cones (or an
//! inscribed pyramid) on the vertices of P̄, extremes, least preload scale, witness.
