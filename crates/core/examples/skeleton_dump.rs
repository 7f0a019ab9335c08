//! Prints one city object's building skeleton (corners, edges, faces in the local frame)
//! as JSON, to read a real building's extraction beside its report.
//! `cargo run -p cornerfold --example skeleton_dump -- FILE.city.json OBJECT_ID` (or
//! `MODEL.obj -`).
//! A diagnostic, not a test.

use cornerfold::{object_skeleton, read_cityjson, ExtractOptions, ReadOptions};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [path, id] = args.as_slice() else {
        eprintln!("usage: skeleton_dump FILE.city.json OBJECT_ID");
        std::process::exit(2);
    };
    let bytes = std::fs::read(path).expect("read the file");
    // An OBJ model (OBJECT_ID ignored) or a city object of a CityJSON file.
    let b = if path.ends_with(".obj") {
        let soup = cornerfold::read_obj(&bytes, path, cornerfold::Unit::M).expect("read OBJ");
        cornerfold::extract(&soup, &ExtractOptions::default()).expect("skeleton")
    } else {
        let model = read_cityjson(&bytes, path, &ReadOptions::default()).expect("read CityJSON");
        let object = model
            .objects
            .iter()
            .find(|o| &o.id == id)
            .expect("the object is in the file");
        object_skeleton(object, &ExtractOptions::default()).expect("skeleton")
    };
    println!("{}", serde_json::to_string_pretty(&b).expect("serialise"));
}
