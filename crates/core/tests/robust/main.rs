//! Integration tests of robustness: random corners, shrunk literal cases.
//! One test binary for the area, each file a module: one link instead of one per file.

mod random_corners;
mod shrunk;
