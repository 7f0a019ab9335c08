//! Core errors → JS exceptions: `"<kind>: <core message>"`.

use cornerfold::ErrorKind;
use wasm_bindgen::JsError;

/// The snake_case name of an error kind, as the JS side parses it.
pub fn kind_name(kind: ErrorKind) -> &'static str {
    match kind {
        ErrorKind::BadInput => "bad_input",
        ErrorKind::Unsolvable => "unsolvable",
        ErrorKind::NotImplemented => "not_implemented",
        ErrorKind::Internal => "internal",
    }
}

/// The exception message for a core error of `kind`.
pub fn message(kind: ErrorKind, error: &dyn std::fmt::Display) -> String {
    format!("{}: {error}", kind_name(kind))
}

pub fn to_js(kind: ErrorKind, error: &dyn std::fmt::Display) -> JsError {
    JsError::new(&message(kind, error))
}

/// Serialising our own data cannot fail on valid data: if it does, it is a bug.
pub fn to_json<T: serde::Serialize>(value: &T, what: &str) -> Result<String, JsError> {
    serde_json::to_string(value).map_err(|e| {
        to_js(
            ErrorKind::Internal,
            &format!("serialising {what} (please file an issue): {e}"),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn message_is_prefixed_by_kind() {
        let e = cornerfold::SolveError::NotImplemented("composition");
        assert_eq!(
            message(e.kind(), &e),
            "not_implemented: not implemented yet: composition"
        );
        assert_eq!(kind_name(ErrorKind::BadInput), "bad_input");
    }
}
