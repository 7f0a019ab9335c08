//! Integration tests of contraction (§8, §9.3): procedures, overlap, limits, the cube.
//! One test binary for the area, each file a module: one link instead of one per file.

#[path = "../common/mod.rs"]
mod common;

mod cube;
mod fuzz;
mod overflow_limit;
mod overlap;
mod procedures;
