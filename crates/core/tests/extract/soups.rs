//! Soups as §9.1 describes them: several meshes, each a (part of a) wall, meeting in one
//! point; and a model in an arbitrary position and unit.

use cornerfold::{extract, read_obj, ExtractOptions, Unit};
use glam::{DMat3, DVec3};

#[test]
fn three_wall_meshes_meeting_in_one_point_make_one_corner() {
    // Three 2 m × 2 m walls on the planes x = 0, y = 0, z = 0, each its own object with
    // its own vertices, the shared ones off by up to 50 µm (below the 0.35 mm default).
    let text = "o floor\nv 0 0 0\nv 0 2 0\nv 2 2 0\nv 2 0 0\nf 1 2 3 4\n\
                o wall-x\nv 0.00005 0 0\nv 0 0 2\nv 0 2 2\nv 0 2.00003 0\nf 5 6 7 8\n\
                o wall-y\nv 0 0.00004 0.00002\nv 2 0 0\nv 2 0 2\nv 0 0 2.00005\nf 12 11 10 9\n";
    let soup = read_obj(text.as_bytes(), "walls.obj", Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    assert_eq!(b.corners.len(), 1);
    let c = &b.corners[0];
    assert!(c.skeleton.top.length() < 1e-4, "{}", c.skeleton.top);
    for d in [DVec3::X, DVec3::Y, DVec3::Z] {
        assert!(
            c.skeleton
                .edges
                .iter()
                .any(|e| e.angle_between(d).to_degrees() < 0.5),
            "{d}: {:?}",
            c.skeleton.edges
        );
    }
    // The open piece faces away from the model's centre: the solid is the +x+y+z octant,
    // so e_i × e_{i+1} points away from it (−x, −y or −z).
    for i in 0..3 {
        let n = c.skeleton.edges[i].cross(c.skeleton.edges[(i + 1) % 3]);
        assert!(n.dot(DVec3::ONE) < 0.0, "face {i} normal {n}");
    }
    assert!(b.repair.vertices_welded >= 4);
}

#[test]
fn a_rotated_box_in_millimetres_keeps_its_corners() {
    let r = DMat3::from_axis_angle(DVec3::new(0.2, 0.9, -0.4).normalize(), 0.83);
    let shift = DVec3::new(1234.5, -77.0, 310.0); // metres
    let (w, d, h) = (10.0, 8.0, 6.0);
    let corner = |i: usize| {
        DVec3::new(
            if i & 1 == 1 { w } else { 0.0 },
            if i & 2 == 2 { d } else { 0.0 },
            if i & 4 == 4 { h } else { 0.0 },
        )
    };
    let place = |p: DVec3| r * p + shift;
    let mut text = String::new();
    for i in 0..8 {
        let p = place(corner(i)) * 1000.0; // written in mm
        text += &format!("v {} {} {}\n", p.x, p.y, p.z);
    }
    // faces of the box by corner bits (1-based), outward
    text += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
    let soup = read_obj(text.as_bytes(), "box-mm.obj", Unit::Mm).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    assert_eq!(b.corners.len(), 8);
    for i in 0..8 {
        let p = place(corner(i));
        let c = b
            .corners
            .iter()
            .find(|c| c.skeleton.top.distance(p) < 1e-6 * b.size)
            .unwrap_or_else(|| panic!("corner {i} at {p}"));
        for j in [1usize, 2, 4] {
            let dir = (place(corner(i ^ j)) - p).normalize();
            assert!(c
                .skeleton
                .edges
                .iter()
                .any(|e| e.angle_between(dir).to_degrees() < 0.5));
        }
        // Convex corner: det(e0, e1, e2) < 0 in the skeleton's convention (cube: −x, −y, −z).
        let e = &c.skeleton.edges;
        assert!(e[0].cross(e[1]).dot(e[2]) < 0.0);
        assert!(c.fit.regular);
    }
}
