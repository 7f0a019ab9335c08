//! Integration tests of the validator: broken meshes, scale.
//! One test binary for the area, each file a module: one link instead of one per file.

#[path = "../solution_support/mod.rs"]
mod solution_support;

mod broken;
mod scale;
