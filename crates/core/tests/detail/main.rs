//! Integration tests of details (§5): input formats, the library, templates, random details.
//! One test binary for the area, each file a module: one link instead of one per file.

mod input;
mod library;
mod random;
mod template;
