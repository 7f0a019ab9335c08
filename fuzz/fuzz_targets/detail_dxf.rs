//! The detail DXF reader, then the §5 instance at a few θ.
#![no_main]
use cornerfold::{instance, parse_detail_dxf, Buildability};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(d) = parse_detail_dxf(data, "fuzz.dxf") {
        for theta in [90.0, 45.0, 135.0] {
            let _ = instance(
                &d,
                theta,
                &Buildability {
                    t: 0.01,
                    alpha_deg: 20.0,
                },
            );
        }
    }
});
