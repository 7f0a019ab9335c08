//! The built-in detail library (§5.3, Fig. 5.7): `public/library/NAME.detail.json`,
//! compiled in so that the CLI and the WASM need no file path.

use super::model::Detail;
use super::DetailError;

/// Every built-in detail: (name, JSON text).
const LIBRARY: &[(&str, &str)] = &[
    (
        "parapet",
        include_str!("../../../../public/library/parapet.detail.json"),
    ),
    (
        "eave",
        include_str!("../../../../public/library/eave.detail.json"),
    ),
    (
        "insulated-wall-corner",
        include_str!("../../../../public/library/insulated-wall-corner.detail.json"),
    ),
    (
        "plinth",
        include_str!("../../../../public/library/plinth.detail.json"),
    ),
    (
        "ridge",
        include_str!("../../../../public/library/ridge.detail.json"),
    ),
    (
        "uniform-layer",
        include_str!("../../../../public/library/uniform-layer.detail.json"),
    ),
    (
        "inner-wall-corner",
        include_str!("../../../../public/library/inner-wall-corner.detail.json"),
    ),
    (
        "roof-valley",
        include_str!("../../../../public/library/roof-valley.detail.json"),
    ),
];

/// The names of the built-in details, in library order.
pub const LIBRARY_NAMES: &[&str] = &[
    "parapet",
    "eave",
    "insulated-wall-corner",
    "plinth",
    "ridge",
    "uniform-layer",
    "inner-wall-corner",
    "roof-valley",
];

/// The names of the built-in details, in library order.
pub fn library_names() -> Vec<&'static str> {
    LIBRARY.iter().map(|(name, _)| *name).collect()
}

/// A built-in detail by `NAME` or `library:NAME`.
/// The library's details parsed once per process: the building composes each corner a
/// dozen times while it measures its need (docs/ALGORITHM.md §13), and reading the JSON
/// text again each time was a sixth of a real building's time. A pure function of
/// constant text, so the memo changes no result; an entry that does not parse is read
/// again where it is asked for, so its error names the place.
fn parsed() -> &'static [Option<Detail>] {
    static PARSED: std::sync::OnceLock<Vec<Option<Detail>>> = std::sync::OnceLock::new();
    PARSED.get_or_init(|| {
        LIBRARY
            .iter()
            .map(|(n, text)| {
                super::parse_detail_json(text.as_bytes(), &format!("library:{n}")).ok()
            })
            .collect()
    })
}

pub fn library_detail(name: &str) -> Result<Detail, DetailError> {
    let bare = name.strip_prefix("library:").unwrap_or(name);
    let file = format!("library:{bare}");
    match LIBRARY.iter().position(|(n, _)| *n == bare) {
        Some(i) => match &parsed()[i] {
            Some(detail) => Ok(detail.clone()),
            None => super::parse_detail_json(LIBRARY[i].1.as_bytes(), &file),
        },
        None => Err(DetailError::Invalid {
            file,
            place: "name".into(),
            message: format!(
                "unknown library detail \"{bare}\"; known: {}",
                library_names().join(", ")
            ),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_match_the_table() {
        assert_eq!(library_names(), LIBRARY_NAMES.to_vec());
    }
}
