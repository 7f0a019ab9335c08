//! Prints one city object's building skeleton (corners, edges, faces in the local frame)
//! as JSON, to read a real building's extraction beside its report.
//! `cargo run -p cornerfold --example skeleton_dump -- FILE.city.json OBJECT_ID` (or
//! `MODEL.obj -`).
//! A diagnostic, not a test.

mod common;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [path, id] = args.as_slice() else {
        eprintln!("usage: skeleton_dump FILE.city.json OBJECT_ID");
        std::process::exit(2);
    };
    let b = common::skeleton(path, id);
    println!("{}", serde_json::to_string_pretty(&b).expect("serialise"));
}
