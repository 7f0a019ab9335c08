//! The validator (SPEC "Invariants"): manifold with boundary, one disc whose boundary is
//! the segment composition at s = d, no self-intersection, buildability, faithfulness.
//! One check per type, gathered in one report; every test runs it.
