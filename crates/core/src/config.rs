//! The corner configuration `cornerfold-corner/1` (docs/formats.md): what a shared link
//! carries. Key names are fixed: outside checks generate configurations with them.

use serde::{Deserialize, Serialize};

use crate::detail::DetailError;
pub use crate::detail::{default_alpha, default_t};
use crate::error::ErrorKind;

mod resolve;

pub use resolve::{resolve_assign, resolve_details, validate_params, LIBRARY_PREFIX};

pub const CORNER_FORMAT: &str = "cornerfold-corner/1";

/// Score fields of §7.1.2 (x from the face's medial axis, y from the base line).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub enum ScoreField {
    #[serde(rename = "x2+y2")]
    SumOfSquares,
    #[serde(rename = "xy2")]
    XTimesYSquared,
    /// The thesis' default (§9.3).
    #[serde(rename = "x+y2")]
    #[default]
    XPlusYSquared,
    #[serde(rename = "x")]
    X,
}

/// Which join of a face's free ends wins (§6.3, Fig. 6.7; docs/ALGORITHM.md, "Composition").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "kebab-case")]
pub enum JoinRule {
    /// The first valid candidate in Fig. 6.7's order, even one whose step cuts a detail
    /// before its free end (overlapping details trimmed as deep as needed).
    #[default]
    FirstValid,
    /// The first valid candidate that keeps both details' sections whole (a step in the
    /// gap between them if need be); a cutting one only when none does. The building
    /// solves its corners so: an edge's sweep joins the same section at both corners.
    WholeSections,
}

impl JoinRule {
    pub fn is_first_valid(&self) -> bool {
        *self == JoinRule::FirstValid
    }
}

/// How the corner is closed after the last contraction (Fig. 9.28).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum CapStyle {
    /// The higher joint-adjacent feature is extended to close the corner (thesis).
    #[default]
    Extend,
    /// A fan of planar triangles from the centroid of the remaining opening.
    Fan,
}

/// Parameters; every key optional (defaults in docs/formats.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct Params {
    /// Minimal buildable segment length T in metres.
    #[serde(rename = "T", default = "default_t")]
    pub t: f64,
    /// Minimal buildable angle α in degrees.
    #[serde(default = "default_alpha")]
    pub alpha_deg: f64,
    #[serde(default)]
    pub score_field: ScoreField,
    /// Distance of the edge composition from the top; `None` = the diameter of the
    /// largest circle enclosing all details used (§4).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub d: Option<f64>,
    #[serde(default)]
    pub cap: CapStyle,
    /// Which join of the free ends wins (`first-valid`, the default, or `whole-sections`).
    #[serde(default, skip_serializing_if = "JoinRule::is_first_valid")]
    #[cfg_attr(feature = "ts", ts(as = "Option<JoinRule>", optional))]
    pub join: JoinRule,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            t: default_t(),
            alpha_deg: default_alpha(),
            score_field: ScoreField::default(),
            d: None,
            cap: CapStyle::default(),
            join: JoinRule::default(),
        }
    }
}

/// The corner skeleton as written in a configuration: either explicit
/// (`{"top": [x,y,z], "edges": [[..], ..]}`, unchanged JSON), or a corner of a conceptual
/// model (`{"model": "house.obj", "corner": 3}`, optional `"scale"` and `"tolerance"`)
/// that the caller resolves (the core never reads files): the CLI and the page extract
/// the building skeleton (`skeleton::extract`) and replace it by its explicit form.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(untagged)]
pub enum SkeletonSpec {
    Explicit(ExplicitSkeleton),
    Model(ModelCorner),
}

/// A corner skeleton given by its top and its edge directions (cyclic order, §6.1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct ExplicitSkeleton {
    pub top: [f64; 3],
    pub edges: Vec<[f64; 3]>,
    /// Faces (face k lies between edges k and k+1, as written) whose angle at the top is
    /// more than 180° — e.g. the roof at the inner corner of an L-shaped building. With
    /// reflex faces the written order decides the outside and is not reversed
    /// (docs/ALGORITHM.md, "Re-entrant edges").
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub reflex_faces: Vec<u32>,
    /// Per edge as written, the factor k ∈ (0, 1] of d along it (a *per-edge d*: the
    /// corner's segment planes pass through top + k·d·e on each edge). Empty: one d on
    /// every edge, the thesis' corner. The building writes it for a corner whose edge to
    /// another corner is too short for one d (docs/ALGORITHM.md, "Compound corners").
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub scales: Vec<f64>,
    /// The written order is the outside's counter-clockwise order and is kept, not
    /// normalised (as with reflex faces): the corner whose every edge is re-entrant (a
    /// lower roof meeting two walls of a taller part), where the air, not the material,
    /// fills the cone of the edges and the normalisation would read the complement
    /// (docs/ALGORITHM.md, "Corners whose edges are all re-entrant").
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub keep_order: bool,
    /// Split a reflex face wider than 240° along its two edges' lines through the top
    /// (three parts of λ − 180°, 360° − λ, λ − 180°) instead of at its bisector (two
    /// halves of λ/2): the split whose widest part is narrower. The building writes it for
    /// every corner (docs/ALGORITHM.md, "Re-entrant edges", "Three parts"); the corner
    /// tool's default, and the corpus, keep the bisector.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub reflex_along_edges: bool,
}

/// A corner of a conceptual model file: `corner` indexes the building skeleton's corners
/// (their deterministic order, docs/formats.md). `scale` is the model's unit ("m", "cm",
/// "mm"; metres by default); `tolerance` overrides the weld tolerance in metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct ModelCorner {
    pub model: String,
    pub corner: u32,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
}

impl SkeletonSpec {
    /// The explicit form; the model form is an error: its model must be resolved first
    /// by the caller (the core never reads files). `file` names the configuration.
    pub fn explicit(&self, file: &str) -> Result<&ExplicitSkeleton, ConfigError> {
        match self {
            SkeletonSpec::Explicit(e) => Ok(e),
            SkeletonSpec::Model(m) => Err(ConfigError::Invalid {
                file: file.to_string(),
                place: "skeleton".into(),
                message: format!(
                    "the skeleton names the model \"{}\" (corner {}): resolve the model first \
                     (the CLI and the page extract its building skeleton)",
                    m.model, m.corner
                ),
            }),
        }
    }
}

/// A detail: embedded `cornerfold-detail/1` object, or `"library:NAME"`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(untagged)]
pub enum DetailSource {
    Library(String),
    Embedded(
        // a `cornerfold-detail/1` document, validated by the core when resolved
        #[cfg_attr(feature = "ts", ts(type = "{ [key: string]: unknown }"))] serde_json::Value,
    ),
}

/// Which detail an edge gets: an index into `details`, or a detail's name / `library:NAME`,
/// or an object that also mirrors the detail (its axis 1 then lies in the face *before*
/// the edge; docs/formats.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(untagged)]
pub enum AssignRef {
    Index(u32),
    Name(String),
    Mirrored(MirroredAssign),
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct MirroredAssign {
    pub detail: DetailKey,
    #[serde(default)]
    pub mirror: bool,
}

/// An index into `details` or a name / `library:NAME`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(untagged)]
pub enum DetailKey {
    Index(u32),
    Name(String),
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CornerConfig {
    pub format: String,
    pub skeleton: SkeletonSpec,
    pub details: Vec<DetailSource>,
    /// One entry per edge, in edge order.
    pub assign: Vec<AssignRef>,
    #[serde(default)]
    pub params: Params,
    /// Current step shown in the UI (a shared link restores it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step: Option<u32>,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ConfigError {
    #[error("{file}: {place}: {message}")]
    Invalid {
        file: String,
        place: String,
        message: String,
    },
}

impl ConfigError {
    pub fn kind(&self) -> ErrorKind {
        ErrorKind::BadInput
    }
}

/// What can stop resolving a configuration's details: the configuration itself, or a
/// detail it embeds or names. The solve's error (`SolveError`) wraps either as it is.
#[derive(Debug, thiserror::Error)]
pub enum ResolveError {
    #[error(transparent)]
    Config(#[from] ConfigError),
    #[error(transparent)]
    Detail(#[from] DetailError),
}

impl ResolveError {
    pub fn kind(&self) -> ErrorKind {
        match self {
            ResolveError::Config(e) => e.kind(),
            ResolveError::Detail(e) => e.kind(),
        }
    }
}

/// A configuration's size in bytes, checked before it is parsed.
pub fn check_config_bytes(bytes: &[u8], file: &str) -> Result<(), ConfigError> {
    if bytes.len() > crate::limits::MAX_CONFIG_BYTES {
        return Err(ConfigError::Invalid {
            file: file.into(),
            place: "file".into(),
            message: crate::limits::too_large(
                "configuration size in bytes",
                bytes.len(),
                crate::limits::MAX_CONFIG_BYTES,
            ),
        });
    }
    Ok(())
}

/// A configuration's edge and detail counts (a parsed one, or one built in code).
pub fn check_config_size(config: &CornerConfig, file: &str) -> Result<(), ConfigError> {
    let invalid = |place: &str, message: String| ConfigError::Invalid {
        file: file.into(),
        place: place.into(),
        message,
    };
    if let SkeletonSpec::Explicit(e) = &config.skeleton {
        if e.edges.len() > crate::limits::MAX_CORNER_EDGES {
            return Err(invalid(
                "skeleton.edges",
                crate::limits::too_large(
                    "number of edges",
                    e.edges.len(),
                    crate::limits::MAX_CORNER_EDGES,
                ),
            ));
        }
    }
    if config.details.len() > crate::limits::MAX_CONFIG_DETAILS {
        return Err(invalid(
            "details",
            crate::limits::too_large(
                "number of details",
                config.details.len(),
                crate::limits::MAX_CONFIG_DETAILS,
            ),
        ));
    }
    if config.assign.len() > crate::limits::MAX_CORNER_EDGES {
        return Err(invalid(
            "assign",
            crate::limits::too_large(
                "number of assignments",
                config.assign.len(),
                crate::limits::MAX_CORNER_EDGES,
            ),
        ));
    }
    Ok(())
}

/// Parse a configuration from bytes; `file` names it in errors.
pub fn parse_corner_config(bytes: &[u8], file: &str) -> Result<CornerConfig, ConfigError> {
    check_config_bytes(bytes, file)?;
    // The version first: a document of another version may not even have our shape.
    if let Ok(serde_json::Value::Object(map)) = serde_json::from_slice::<serde_json::Value>(bytes) {
        match map.get("format") {
            Some(serde_json::Value::String(f)) if f == CORNER_FORMAT => {}
            Some(other) => {
                return Err(ConfigError::Invalid {
                    file: file.to_string(),
                    place: "format".into(),
                    message: format!("expected \"{CORNER_FORMAT}\", found {other}"),
                })
            }
            None => {
                return Err(ConfigError::Invalid {
                    file: file.to_string(),
                    place: "format".into(),
                    message: format!(
                    "missing: a corner configuration starts with \"format\": \"{CORNER_FORMAT}\""
                ),
                })
            }
        }
    }
    let config: CornerConfig = serde_json::from_slice(bytes).map_err(|e| ConfigError::Invalid {
        file: file.to_string(),
        place: format!("line {}, column {}", e.line(), e.column()),
        message: e.to_string(),
    })?;
    if config.format != CORNER_FORMAT {
        return Err(ConfigError::Invalid {
            file: file.to_string(),
            place: "format".into(),
            message: format!("expected \"{CORNER_FORMAT}\", found \"{}\"", config.format),
        });
    }
    check_config_size(&config, file)?;
    Ok(config)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn minimal_config_parses_with_defaults() {
        let c = parse_corner_config(
            br#"{"format":"cornerfold-corner/1","skeleton":{"top":[0,0,0],"edges":[[-1,0,0],[0,-1,0],[0,0,-1]]},
                "details":["library:parapet"],"assign":[0,0,0]}"#,
            "c.json",
        )
        .unwrap();
        assert_eq!(c.params.t, 0.01);
        assert_eq!(c.params.score_field, ScoreField::XPlusYSquared);
        assert_eq!(
            c.details[0],
            DetailSource::Library("library:parapet".into())
        );
    }

    #[test]
    fn skeleton_may_name_a_model_corner() {
        let c = parse_corner_config(
            br#"{"format":"cornerfold-corner/1","skeleton":{"model":"box.obj","corner":2},
                "details":["library:parapet"],"assign":[0,0,0]}"#,
            "c.json",
        )
        .unwrap();
        assert_eq!(
            c.skeleton,
            SkeletonSpec::Model(ModelCorner {
                model: "box.obj".into(),
                corner: 2,
                scale: None,
                tolerance: None
            })
        );
        let e = c.skeleton.explicit("c.json").unwrap_err();
        assert!(e.to_string().contains("resolve the model first"), "{e}");
    }

    #[test]
    fn explicit_skeleton_json_is_unchanged() {
        let c = parse_corner_config(
            br#"{"format":"cornerfold-corner/1","skeleton":{"top":[0,0,1],"edges":[[-1,0,0],[0,-1,0],[0,0,-1]]},
                "details":[],"assign":[]}"#,
            "c.json",
        )
        .unwrap();
        let e = c.skeleton.explicit("c.json").unwrap();
        assert_eq!(e.top, [0.0, 0.0, 1.0]);
        let back = serde_json::to_value(&c.skeleton).unwrap();
        assert_eq!(
            back,
            serde_json::json!({"top":[0.0,0.0,1.0],"edges":[[-1.0,0.0,0.0],[0.0,-1.0,0.0],[0.0,0.0,-1.0]]})
        );
        // a typo in either form is not silently accepted
        assert!(parse_corner_config(
            br#"{"format":"cornerfold-corner/1","skeleton":{"top":[0,0,1],"edge":[]},"details":[],"assign":[]}"#,
            "c.json"
        )
        .is_err());
    }

    #[test]
    fn wrong_format_version_is_named() {
        let e = parse_corner_config(
            br#"{"format":"cornerfold-corner/9","skeleton":{"top":[0,0,0],"edges":[]},"details":[],"assign":[]}"#,
            "x.json",
        )
        .unwrap_err();
        assert!(e.to_string().contains("x.json: format"), "{e}");
    }
}
