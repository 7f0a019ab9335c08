//! The CityJSON reader's and writer's one error type: bad input (the message names the
//! file, the object and the place) apart from a bug of ours.

use crate::ErrorKind;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CityJsonError {
    /// Malformed JSON, a value of the wrong type, an index out of range.
    #[error("{file}: {place}: {message}")]
    Invalid {
        file: String,
        place: String,
        message: String,
    },
    /// A limit of docs/formats.md "Limits" exceeded.
    #[error("{file}: {place}: {message}")]
    Limit {
        file: String,
        place: String,
        message: String,
    },
    /// Valid JSON but not a CityJSON we read (another version, another type).
    #[error("{file}: {place}: {message}")]
    Unsupported {
        file: String,
        place: String,
        message: String,
    },
    #[error("{file}: internal error in the CityJSON writer (please file an issue): {message}")]
    Internal { file: String, message: String },
}

impl CityJsonError {
    pub fn kind(&self) -> ErrorKind {
        match self {
            CityJsonError::Invalid { .. }
            | CityJsonError::Limit { .. }
            | CityJsonError::Unsupported { .. } => ErrorKind::BadInput,
            CityJsonError::Internal { .. } => ErrorKind::Internal,
        }
    }
}

/// Where in the input an error is: built up as the reader descends.
#[derive(Debug, Clone)]
pub(crate) struct Place<'a> {
    pub file: &'a str,
    /// "line 7: " in a CityJSONSeq, "" in a file.
    pub line: String,
}

impl<'a> Place<'a> {
    pub fn file(file: &'a str) -> Self {
        Place {
            file,
            line: String::new(),
        }
    }

    pub fn seq_line(file: &'a str, line: usize) -> Self {
        Place {
            file,
            line: format!("line {line}: "),
        }
    }

    pub fn invalid(
        &self,
        place: impl std::fmt::Display,
        message: impl Into<String>,
    ) -> CityJsonError {
        CityJsonError::Invalid {
            file: self.file.into(),
            place: format!("{}{place}", self.line),
            message: message.into(),
        }
    }

    pub fn limit(
        &self,
        place: impl std::fmt::Display,
        message: impl Into<String>,
    ) -> CityJsonError {
        CityJsonError::Limit {
            file: self.file.into(),
            place: format!("{}{place}", self.line),
            message: message.into(),
        }
    }

    pub fn unsupported(
        &self,
        place: impl std::fmt::Display,
        message: impl Into<String>,
    ) -> CityJsonError {
        CityJsonError::Unsupported {
            file: self.file.into(),
            place: format!("{}{place}", self.line),
            message: message.into(),
        }
    }

    /// A serde_json error: its line and column, and what it means for a CityJSON file.
    pub fn json(&self, e: &serde_json::Error) -> CityJsonError {
        let at = if self.line.is_empty() {
            format!("line {}, column {}", e.line(), e.column())
        } else {
            format!("{}column {}", self.line, e.column())
        };
        let text = e.to_string();
        let message = if text.starts_with("recursion limit exceeded") {
            return CityJsonError::Limit {
                file: self.file.into(),
                place: at,
                message: format!(
                    "JSON nested deeper than {} levels (CityJSON needs 8)",
                    super::MAX_JSON_NESTING
                ),
            };
        } else if e.is_eof() {
            "the JSON ends early (a truncated file?)".to_string()
        } else {
            // serde_json appends " at line L column C": the place says it already
            text.rsplit_once(" at line ")
                .map_or(text.clone(), |(m, _)| m.to_string())
        };
        CityJsonError::Invalid {
            file: self.file.into(),
            place: at,
            message,
        }
    }
}
