//! Readers and writers of bytes the caller hands in: OBJ, DXF, glTF binary.
//! No file system access: paths only appear in error messages.
pub mod obj;

/// CityJSON 1.x/2.0 and CityJSONSeq in, CityJSON 2.0 with the detailed surface out.
pub mod cityjson;
pub mod glb;
pub mod groups;
pub mod ifc;
pub mod ifc_faces;
pub mod ifc_groups;
pub mod obj_write;
