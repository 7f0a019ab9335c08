//! The OBJ reader (`io::obj::read_obj`) and, when it reads, skeleton extraction.
#![no_main]
use cornerfold::{extract, read_obj, ExtractOptions, Unit};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(soup) = read_obj(data, "fuzz.obj", Unit::M) {
        let _ = extract(&soup, &ExtractOptions::default());
    }
});
