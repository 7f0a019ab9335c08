//! A share link's payload: deflate-raw bytes inflated under the page's cap
//! (`MAX_CONFIG_BYTES` of web/src/io/share.ts, 1 MiB), then the configuration reader and
//! the whole solve (the worker does the same with what a link carries).
#![no_main]
use cornerfold::{parse_corner_config, solve_config};
use libfuzzer_sys::fuzz_target;
use miniz_oxide::inflate::decompress_to_vec_with_limit;

const MAX_CONFIG_BYTES: usize = 1024 * 1024;

fuzz_target!(|data: &[u8]| {
    // Raw bytes are tried as JSON too, so the fuzzer finds the parser's corners quickly.
    let inflated = decompress_to_vec_with_limit(data, MAX_CONFIG_BYTES).ok();
    for json in [inflated.as_deref(), Some(data)].into_iter().flatten() {
        if let Ok(c) = parse_corner_config(json, "link") {
            let _ = solve_config(&c, "link");
        }
    }
});
