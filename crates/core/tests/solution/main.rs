//! Integration tests of corner solutions (§7.3) and their exports (OBJ, glTF, IFC).
//! One test binary for the area, each file a module: one link instead of one per file.

#[path = "../solution_support/mod.rs"]
mod solution_support;

mod cap;
mod export;
mod io_ifc;
mod pipeline;
mod plinth_corner;
mod worked_example;
