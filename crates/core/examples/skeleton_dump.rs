//! Prints one city object's building skeleton (corners, edges, faces in the local frame)
//! as JSON, to read a real building's extraction beside its report.
//! `cargo run -p cornerfold --example skeleton_dump -- FILE.city.json OBJECT_ID`.
//! A diagnostic, not a test.

use cornerfold::{object_skeleton, read_cityjson, ExtractOptions, ReadOptions};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [path, id] = args.as_slice() else {
        eprintln!("usage: skeleton_dump FILE.city.json OBJECT_ID");
        std::process::exit(2);
    };
    let bytes = std::fs::read(path).expect("read the file");
    let model = read_cityjson(&bytes, path, &ReadOptions::default()).expect("read CityJSON");
    let object = model
        .objects
        .iter()
        .find(|o| &o.id == id)
        .expect("the object is in the file");
    let b = object_skeleton(object, &ExtractOptions::default()).expect("skeleton");
    println!("{}", serde_json::to_string_pretty(&b).expect("serialise"));
}
