//! glTF 2.0 binary (.glb) of the corner solution, grouped like the OBJ (`io::groups`):
//! a root node `corner` with one child node per group (`edge_0`, …, `cap`), each with its
//! own mesh of one indexed triangle primitive (f32 POSITION with min/max, u32 indices)
//! and its own material of the same name. No normals: viewers shade flat (three.js's
//! GLTFLoader sets `flatShading` when NORMAL is absent). Layout per glTF 2.0 §4.4: a
//! 12-byte header, a JSON chunk padded with spaces and a BIN chunk padded with zeros to
//! 4 bytes; every bufferView starts at a multiple of 4.

use serde_json::json;

use super::groups::grouped_triangles;
use crate::solution::Mesh;

const GLB_MAGIC: u32 = 0x4654_6C67; // "glTF"
const CHUNK_JSON: u32 = 0x4E4F_534A;
const CHUNK_BIN: u32 = 0x004E_4942;
const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;
const FLOAT: u32 = 5126;
const UNSIGNED_INT: u32 = 5125;

/// Distinct colours per group (linear RGB), cycled.
const PALETTE: [[f64; 3]; 6] = [
    [0.85, 0.33, 0.10],
    [0.00, 0.45, 0.74],
    [0.47, 0.67, 0.19],
    [0.49, 0.18, 0.56],
    [0.93, 0.69, 0.13],
    [0.30, 0.75, 0.93],
];

/// The mesh as a .glb file.
pub fn write_glb(mesh: &Mesh) -> Vec<u8> {
    let mut bin: Vec<u8> = Vec::new();
    let (mut views, mut accessors, mut meshes, mut nodes, mut materials) =
        (vec![], vec![], vec![], vec![], vec![]);
    let mut children = vec![];
    for (g, (group, tris)) in grouped_triangles(mesh).into_iter().enumerate() {
        // the group's own vertices, in order of first use
        let mut local = vec![u32::MAX; mesh.positions.len()];
        let mut positions: Vec<[f32; 3]> = Vec::new();
        let mut indices: Vec<u32> = Vec::with_capacity(3 * tris.len());
        for &t in &tris {
            for &i in &mesh.triangles[t] {
                if local[i as usize] == u32::MAX {
                    local[i as usize] = positions.len() as u32;
                    let p = mesh.positions[i as usize];
                    positions.push([p.x as f32, p.y as f32, p.z as f32]);
                }
                indices.push(local[i as usize]);
            }
        }
        let mut lo = [f32::INFINITY; 3];
        let mut hi = [f32::NEG_INFINITY; 3];
        for p in &positions {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let pos_offset = bin.len();
        for p in &positions {
            for c in p {
                bin.extend_from_slice(&c.to_le_bytes());
            }
        }
        let idx_offset = bin.len();
        for i in &indices {
            bin.extend_from_slice(&i.to_le_bytes());
        }
        views.push(json!({"buffer": 0, "byteOffset": pos_offset, "byteLength": 12 * positions.len(), "target": ARRAY_BUFFER}));
        views.push(json!({"buffer": 0, "byteOffset": idx_offset, "byteLength": 4 * indices.len(), "target": ELEMENT_ARRAY_BUFFER}));
        accessors.push(json!({"bufferView": 2 * g, "componentType": FLOAT, "count": positions.len(), "type": "VEC3", "min": lo, "max": hi}));
        accessors.push(json!({"bufferView": 2 * g + 1, "componentType": UNSIGNED_INT, "count": indices.len(), "type": "SCALAR"}));
        let name = group.name();
        let c = PALETTE[g % PALETTE.len()];
        materials.push(json!({"name": name, "doubleSided": true, "pbrMetallicRoughness": {"baseColorFactor": [c[0], c[1], c[2], 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.8}}));
        meshes.push(json!({"name": name, "primitives": [{"attributes": {"POSITION": 2 * g}, "indices": 2 * g + 1, "material": g, "mode": 4}]}));
        children.push(g + 1);
        nodes.push(json!({"name": name, "mesh": g}));
    }
    let mut all_nodes = vec![json!({"name": "corner", "children": children})];
    all_nodes.extend(nodes);
    let mut doc = json!({
        "asset": {"version": "2.0", "generator": format!("cornerfold {}", crate::VERSION)},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": all_nodes,
    });
    if !meshes.is_empty() {
        doc["meshes"] = json!(meshes);
        doc["materials"] = json!(materials);
        doc["accessors"] = json!(accessors);
        doc["bufferViews"] = json!(views);
        doc["buffers"] = json!([{"byteLength": bin.len()}]);
    }
    let mut json_bytes = doc.to_string().into_bytes();
    while !json_bytes.len().is_multiple_of(4) {
        json_bytes.push(b' ');
    }
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let bin_chunk = if bin.is_empty() { 0 } else { 8 + bin.len() };
    let total = 12 + 8 + json_bytes.len() + bin_chunk;
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(&GLB_MAGIC.to_le_bytes());
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json_bytes.len() as u32).to_le_bytes());
    out.extend_from_slice(&CHUNK_JSON.to_le_bytes());
    out.extend_from_slice(&json_bytes);
    if !bin.is_empty() {
        out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
        out.extend_from_slice(&CHUNK_BIN.to_le_bytes());
        out.extend_from_slice(&bin);
    }
    out
}
