//! Integration tests of composition (§6): hand-made and library corners, errors, properties.
//! One test binary for the area, each file a module: one link instead of one per file.

#[path = "../compose_common/mod.rs"]
mod compose_common;

mod errors;
mod hand;
mod library;
mod plinth_th030;
mod properties;
mod reentrant;
