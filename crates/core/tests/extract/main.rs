//! Integration tests of skeleton extraction from polygon soups (§9.1).
//! One test binary for the area, each file a module: one link instead of one per file.

mod defects;
mod fuzz;
mod models;
mod no_corner;
mod planes;
mod soups;
