//! Input limits (issue 7, docs/formats.md "Limits"): what the readers accept before any
//! quadratic work starts, so a hostile or broken file is a clear `BadInput` naming the
//! limit, never minutes of work or gigabytes of memory. The checks themselves live with
//! what they check (`detail::check_detail_size`, `config::check_config_size`, …): this
//! room only holds the numbers, below both. The OBJ reader's own limits live
//! in `io::obj` (`MAX_OBJ_BYTES`, …); the share link's in web/src/io/share.ts.

/// Largest detail file (JSON, OBJ polylines or DXF), bytes.
pub const MAX_DETAIL_BYTES: usize = 16 * 1024 * 1024;
/// Most contours in one detail.
pub const MAX_DETAIL_CONTOURS: usize = 256;
/// Most points in one detail, all contours together.
pub const MAX_DETAIL_POINTS: usize = 10_000;
/// Largest configuration, bytes (equal to the page's `MAX_CONFIG_BYTES`, the inflated
/// share-link payload limit of web/src/io/share.ts).
pub const MAX_CONFIG_BYTES: usize = 1024 * 1024;
/// Most edges of one corner skeleton.
pub const MAX_CORNER_EDGES: usize = 64;
/// Most entries in a configuration's `details`.
pub const MAX_CONFIG_DETAILS: usize = 64;

pub(crate) fn too_large(what: &str, got: usize, max: usize) -> String {
    format!("{what}: {got} exceeds the limit of {max} (docs/formats.md \"Limits\")")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::parse_corner_config;
    use crate::detail::{parse_detail_dxf, parse_detail_json, parse_detail_obj};

    fn message(e: impl std::fmt::Display) -> String {
        e.to_string()
    }

    #[test]
    fn a_detail_file_over_the_byte_limit_is_refused_by_every_reader() {
        let big = vec![b' '; MAX_DETAIL_BYTES + 1];
        for e in [
            parse_detail_json(&big, "d.json"),
            parse_detail_obj(&big, "d.obj"),
            parse_detail_dxf(&big, "d.dxf"),
        ] {
            let m = message(e.unwrap_err());
            assert!(
                m.contains("exceeds the limit of 16777216") && m.contains(": file:"),
                "{m}"
            );
        }
    }

    #[test]
    fn too_many_points_or_contours_are_refused() {
        // one contour of MAX + 1 points along axis 1 (a bare layer would be valid otherwise)
        let pts: Vec<String> = (0..=MAX_DETAIL_POINTS)
            .map(|i| format!("[{},0.1]", 1.0 + i as f64 * 0.001))
            .collect();
        let json = format!(
            r#"{{"format":"cornerfold-detail/1","name":"big","contours":[{{"points":[{}]}}]}}"#,
            pts.join(",")
        );
        let m = message(parse_detail_json(json.as_bytes(), "big.json").unwrap_err());
        assert!(
            m.contains("number of points in all contours: 10001 exceeds the limit of 10000"),
            "{m}"
        );
        let contour = r#"{"points":[[1,0.1],[2,0.1]]}"#;
        let many = vec![contour; MAX_DETAIL_CONTOURS + 1].join(",");
        let json =
            format!(r#"{{"format":"cornerfold-detail/1","name":"many","contours":[{many}]}}"#);
        let m = message(parse_detail_json(json.as_bytes(), "many.json").unwrap_err());
        assert!(
            m.contains("number of contours: 257 exceeds the limit of 256"),
            "{m}"
        );
    }

    #[test]
    fn configuration_limits() {
        let big = vec![b' '; MAX_CONFIG_BYTES + 1];
        let m = message(parse_corner_config(&big, "c.json").unwrap_err());
        assert!(
            m.contains("configuration size in bytes: 1048577 exceeds"),
            "{m}"
        );
        let edges = vec!["[-1,0,-1]"; MAX_CORNER_EDGES + 1].join(",");
        let assign = vec!["0"; MAX_CORNER_EDGES + 1].join(",");
        let json = format!(
            r#"{{"format":"cornerfold-corner/1","skeleton":{{"top":[0,0,0],"edges":[{edges}]}},"details":["library:parapet"],"assign":[{assign}]}}"#
        );
        let m = message(parse_corner_config(json.as_bytes(), "c.json").unwrap_err());
        assert!(
            m.contains("c.json: skeleton.edges: number of edges: 65 exceeds the limit of 64"),
            "{m}"
        );
    }
}
