//! The CityJSON reader (`io::cityjson`): a file, the same bytes as a CityJSONSeq, and,
//! when a file reads, the writer on it (nothing built) and skeleton extraction of every
//! object's soup.
#![no_main]
use cornerfold::{
    extract, read_cityjson, read_cityjson_seq, write_cityjson, ExtractOptions, ReadOptions,
};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let options = ReadOptions::default();
    if let Ok(model) = read_cityjson(data, "fuzz.city.json", &options) {
        for o in &model.objects {
            if !o.soup.triangles.is_empty() {
                let _ = extract(&o.soup, &ExtractOptions::default());
            }
        }
        let _ = write_cityjson(data, "fuzz.city.json", &[]);
    }
    let _ = read_cityjson_seq(data, "fuzz.city.jsonl", &options);
});
