//! What the diagnostic examples share: a model's building skeleton, read from an OBJ model
//! or from one city object of a CityJSON file.

use cornerfold::{object_skeleton, read_cityjson, BuildingSkeleton, ExtractOptions, ReadOptions};

/// The skeleton of `path`: an OBJ model (`id` ignored) or the city object `id` of a
/// CityJSON file, extracted with the default options.
pub fn skeleton(path: &str, id: &str) -> BuildingSkeleton {
    let bytes = std::fs::read(path).expect("read the file");
    if path.ends_with(".obj") {
        let soup = cornerfold::read_obj(&bytes, path, cornerfold::Unit::M).expect("read OBJ");
        return cornerfold::extract(&soup, &ExtractOptions::default()).expect("skeleton");
    }
    let model = read_cityjson(&bytes, path, &ReadOptions::default()).expect("read CityJSON");
    let object = model
        .objects
        .iter()
        .find(|o| o.id == id)
        .expect("the object is in the file");
    object_skeleton(object, &ExtractOptions::default()).expect("skeleton")
}
