//! The model's semantics in the default assignment: a box on a sloping site, its ground a
//! tilted GroundSurface. By slope alone the ground edges on the high side are not "at the
//! ground" (their ends lie above the model's lowest point) and get no plinth; labelled by
//! the model (`object_skeleton`), every edge of the ground surface takes the plinth and the
//! reason says the model decided it.

use cornerfold::building::cityjson::object_skeleton;
use cornerfold::building::default_assignment;
use cornerfold::config::DetailSource;
use cornerfold::io::cityjson::{read_cityjson, ReadOptions};
use cornerfold::skeleton::extract::{extract, ExtractOptions};

/// A 4 × 3 m box, 3 m to its flat roof; its ground rises 0.5 m from x = 0 to x = 4.
fn sloped_box() -> String {
    r#"{"type":"CityJSON","version":"2.0","transform":{"scale":[0.001,0.001,0.001],"translate":[0.0,0.0,0.0]},
"CityObjects":{"b":{"type":"Building","geometry":[{"type":"Solid","lod":"2","boundaries":[[
[[0,3,2,1]],[[4,5,6,7]],[[0,1,5,4]],[[1,2,6,5]],[[2,3,7,6]],[[3,0,4,7]]]],
"semantics":{"surfaces":[{"type":"GroundSurface"},{"type":"RoofSurface"},{"type":"WallSurface"}],"values":[[0,1,2,2,2,2]]}}]}},
"vertices":[[0,0,0],[4000,0,500],[4000,3000,500],[0,3000,0],[0,0,3000],[4000,0,3000],[4000,3000,3000],[0,3000,3000]]}"#
        .to_string()
}

fn detail(a: &cornerfold::building::EdgeAssign) -> Option<&str> {
    match &a.detail {
        Some(DetailSource::Library(n)) => Some(n.as_str()),
        _ => None,
    }
}

#[test]
fn a_tilted_ground_surface_takes_the_plinth_by_the_models_word() {
    let text = sloped_box();
    let model = read_cityjson(text.as_bytes(), "sloped.city.json", &ReadOptions::default())
        .expect("the sloped box reads");
    let object = &model.objects[0];
    let labelled = object_skeleton(object, &ExtractOptions::default()).expect("extracts");
    let plain = extract(&object.soup, &ExtractOptions::default()).expect("extracts");
    // every face labelled, each by its own surface: the one facing down is the ground
    for f in &labelled.faces {
        let want = if f.normal.z < -0.5 {
            "GroundSurface"
        } else if f.normal.z > 0.5 {
            "RoofSurface"
        } else {
            "WallSurface"
        };
        assert_eq!(f.semantic.as_deref(), Some(want), "face {f:?}");
    }
    assert!(plain.faces.iter().all(|f| f.semantic.is_none()));
    let ground = labelled
        .faces
        .iter()
        .position(|f| f.semantic.as_deref() == Some("GroundSurface"))
        .unwrap() as u32;
    let by_model = default_assignment(&labelled);
    let by_slope = default_assignment(&plain);
    let on_ground: Vec<usize> = labelled
        .edges
        .iter()
        .enumerate()
        .filter(|(_, e)| e.faces.contains(&ground))
        .map(|(k, _)| k)
        .collect();
    assert_eq!(on_ground.len(), 4);
    for &k in &on_ground {
        assert_eq!(detail(&by_model[k]), Some("library:plinth"), "edge {k}");
        assert_eq!(
            by_model[k].axis1_face, ground,
            "edge {k}: axis 1 on the slab"
        );
        assert!(
            by_model[k]
                .reason
                .as_deref()
                .unwrap_or("")
                .contains("in the model"),
            "{:?}",
            by_model[k].reason
        );
    }
    // by slope alone the high side's ground edges miss the plinth: what the semantics fix
    let missed = on_ground
        .iter()
        .filter(|&&k| detail(&by_slope[k]) != Some("library:plinth"))
        .count();
    assert!(
        missed >= 1,
        "the slope rule already gave every ground edge its plinth"
    );
    // the walls' corners and the roof's edges are what the slope says too
    for (k, e) in labelled.edges.iter().enumerate() {
        if !e.faces.contains(&ground) {
            assert_eq!(detail(&by_model[k]), detail(&by_slope[k]), "edge {k}");
        }
    }
}
