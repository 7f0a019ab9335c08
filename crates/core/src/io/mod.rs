//! Readers and writers of bytes the caller hands in: OBJ, DXF, glTF binary.
//! No file system access: paths only appear in error messages.
pub mod obj;

pub mod glb;
pub mod groups;
pub mod ifc;
pub mod ifc_faces;
pub mod ifc_groups;
pub mod obj_write;
