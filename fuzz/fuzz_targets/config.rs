//! The configuration reader (`cornerfold-corner/1`) and compose (§6).
#![no_main]
use cornerfold::{compose_config, parse_corner_config};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(c) = parse_corner_config(data, "fuzz.json") {
        let _ = compose_config(&c, "fuzz.json");
    }
});
