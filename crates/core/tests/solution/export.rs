//! Exported OBJ and GLB read back with the same vertices, triangles and groups.

use crate::solution_support;

use std::collections::BTreeSet;

use cornerfold::{build, write_glb, write_obj, Mesh, Params};
use glam::DVec3;

fn capped() -> Mesh {
    let (k, log) = solution_support::partial_cube(2.0, 0.3, [0.5, 0.8, 1.1]);
    build(&k, &log, &Params::default()).unwrap()
}

/// A small independent OBJ reader: v, vn, g, f with `v//vn`.
fn read_obj(text: &str) -> (Vec<DVec3>, Vec<[u32; 3]>, Vec<String>, usize) {
    let (mut v, mut f, mut groups, mut normals) = (vec![], vec![], vec![], 0);
    for line in text.lines() {
        let mut it = line.split_whitespace();
        match it.next() {
            Some("v") => {
                let c: Vec<f64> = it.map(|x| x.parse().unwrap()).collect();
                v.push(DVec3::new(c[0], c[1], c[2]));
            }
            Some("vn") => normals += 1,
            Some("g") => groups.push(it.next().unwrap().to_string()),
            Some("f") => {
                let c: Vec<u32> = it
                    .map(|x| x.split('/').next().unwrap().parse::<u32>().unwrap() - 1)
                    .collect();
                assert_eq!(c.len(), 3);
                f.push([c[0], c[1], c[2]]);
            }
            _ => {}
        }
    }
    (v, f, groups, normals)
}

#[test]
fn obj_round_trip_keeps_every_vertex_and_triangle() {
    let mesh = capped();
    let (v, f, groups, normals) = read_obj(&write_obj(&mesh));
    assert_eq!(
        v, mesh.positions,
        "positions are bit-identical after the round trip"
    );
    assert_eq!(f.len(), mesh.triangles.len());
    assert_eq!(normals, mesh.triangles.len());
    let written: BTreeSet<[u32; 3]> = f.into_iter().collect();
    let original: BTreeSet<[u32; 3]> = mesh.triangles.iter().copied().collect();
    assert_eq!(written, original);
    assert_eq!(groups, vec!["edge_0", "edge_1", "edge_2", "cap"]);
}

fn u32_at(b: &[u8], at: usize) -> u32 {
    u32::from_le_bytes([b[at], b[at + 1], b[at + 2], b[at + 3]])
}

#[test]
fn glb_structure_is_valid() {
    let mesh = capped();
    let glb = write_glb(&mesh);
    assert_eq!(&glb[0..4], b"glTF");
    assert_eq!(u32_at(&glb, 4), 2);
    assert_eq!(u32_at(&glb, 8) as usize, glb.len());
    let json_len = u32_at(&glb, 12) as usize;
    assert_eq!(&glb[16..20], b"JSON");
    assert_eq!(json_len % 4, 0);
    let doc: serde_json::Value = serde_json::from_slice(&glb[20..20 + json_len]).unwrap();
    let bin_at = 20 + json_len;
    let bin_len = u32_at(&glb, bin_at) as usize;
    assert_eq!(&glb[bin_at + 4..bin_at + 8], b"BIN\0");
    assert_eq!(bin_len % 4, 0);
    assert_eq!(bin_at + 8 + bin_len, glb.len());
    let bin = &glb[bin_at + 8..];
    assert_eq!(doc["asset"]["version"], "2.0");
    assert_eq!(
        doc["buffers"][0]["byteLength"].as_u64().unwrap() as usize,
        bin_len
    );
    let meshes = doc["meshes"].as_array().unwrap();
    let names: Vec<&str> = meshes.iter().map(|m| m["name"].as_str().unwrap()).collect();
    assert_eq!(names, vec!["edge_0", "edge_1", "edge_2", "cap"]);
    let (accessors, views) = (
        doc["accessors"].as_array().unwrap(),
        doc["bufferViews"].as_array().unwrap(),
    );
    let mut triangles = 0;
    for m in meshes {
        let prim = &m["primitives"][0];
        let pos = &accessors[prim["attributes"]["POSITION"].as_u64().unwrap() as usize];
        let idx = &accessors[prim["indices"].as_u64().unwrap() as usize];
        assert_eq!(pos["componentType"], 5126);
        assert_eq!(idx["componentType"], 5125);
        let (count, icount) = (
            pos["count"].as_u64().unwrap() as usize,
            idx["count"].as_u64().unwrap() as usize,
        );
        assert_eq!(icount % 3, 0);
        triangles += icount / 3;
        let view = &views[pos["bufferView"].as_u64().unwrap() as usize];
        let (off, len) = (
            view["byteOffset"].as_u64().unwrap() as usize,
            view["byteLength"].as_u64().unwrap() as usize,
        );
        assert_eq!(off % 4, 0);
        assert_eq!(len, 12 * count);
        assert!(off + len <= bin_len);
        // min/max agree with the stored positions
        let (min, max) = (
            pos["min"].as_array().unwrap(),
            pos["max"].as_array().unwrap(),
        );
        for k in 0..3 {
            let values: Vec<f32> = (0..count)
                .map(|i| {
                    f32::from_le_bytes(
                        bin[off + 12 * i + 4 * k..off + 12 * i + 4 * k + 4]
                            .try_into()
                            .unwrap(),
                    )
                })
                .collect();
            let lo = values.iter().copied().fold(f32::INFINITY, f32::min);
            let hi = values.iter().copied().fold(f32::NEG_INFINITY, f32::max);
            assert_eq!(min[k].as_f64().unwrap() as f32, lo);
            assert_eq!(max[k].as_f64().unwrap() as f32, hi);
        }
        let iview = &views[idx["bufferView"].as_u64().unwrap() as usize];
        let ioff = iview["byteOffset"].as_u64().unwrap() as usize;
        for i in 0..icount {
            assert!((u32_at(bin, ioff + 4 * i) as usize) < count);
        }
    }
    assert_eq!(triangles, mesh.triangles.len());
    assert_eq!(
        doc["nodes"][0]["children"].as_array().unwrap().len(),
        meshes.len()
    );
}
