//! Integration tests of the whole building: sample models, messages, the box.
//! One test binary for the area, each file a module: one link instead of one per file.

mod all_reentrant;
mod box_model;
mod compound;
mod local_frame;
mod messages;
mod models;
mod need;
mod notch;
mod open_boundary;
mod real_buildings;
mod reflex_steps;
mod semantics;
mod support;
