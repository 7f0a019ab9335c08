//! Thin wasm-bindgen layer over the cornerfold core: JSON in, JSON (or typed arrays for
//! meshes) out. Every core error becomes a JS exception whose message is the core's
//! message prefixed by its kind (`bad_input: …`, `unsolvable: …`, `not_implemented: …`,
//! `internal: …`); `web/src/core/` turns that prefix back into a typed error.
//!
//! The TypeScript contract of the JSON strings is generated from the Rust types by ts-rs
//! into `web/src/generated/` (`contract.rs`, `npm run types`); `web/src/core/core.ts`
//! pairs each binding with its type.

mod building;
mod city;
#[cfg(all(test, feature = "ts"))]
mod contract;
mod corner;
mod corpus;
mod editor;
mod error;
mod export;
mod library;
mod model;
mod panic;

use wasm_bindgen::prelude::*;

pub use building::{
    export_building_glb, export_building_obj, parse_building, plan_building, BuildingSession,
    BuiltBuilding,
};
pub use city::city_model;
pub use corner::{compose_corner, parse_corner_config, solve_corner, SolvedCorner};
pub use corpus::corpus_case;
pub use editor::{check_detail, detail_attributes, detail_instance, read_detail_drawing};
pub use export::{export_glb, export_ifc, export_obj};
pub use library::{library_detail, library_names, parse_detail, write_detail};
pub use model::extract_skeleton;
pub use panic::{panic_for_test, take_panic_message};

/// Runs when the module is instantiated: installs the panic hook (see `panic.rs`).
#[wasm_bindgen(start)]
pub fn start() {
    panic::install_hook();
}

/// Version of the core.
#[wasm_bindgen]
pub fn version() -> String {
    cornerfold::VERSION.to_string()
}
