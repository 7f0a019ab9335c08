//! The building configuration `cornerfold-building/1` (docs/formats.md, "Building
//! configuration"): the model it was made from, the detail per building edge (default by
//! edge type, `assign::default_assignment`), per-edge overrides and the parameters.

use serde::{Deserialize, Serialize};

use crate::config::{DetailSource, Params};

pub const BUILDING_FORMAT: &str = "cornerfold-building/1";

/// The conceptual model the building skeleton is extracted from (the core never reads
/// files: the CLI and the page extract it, `skeleton::extract`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelRef {
    pub model: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
}

/// The detail of one building edge. `detail: None` means "no detail here": the edge is
/// not solved (a re-entrant edge by default) and its corners are reported as failed.
/// `mirror` puts the detail's axis 1 on `axis1_face` — kept explicit so an edited
/// configuration means the same placement whatever the default rule becomes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EdgeAssign {
    /// Building edge index (the skeleton's deterministic order).
    pub edge: u32,
    pub detail: Option<DetailSource>,
    /// The building face (index) in which the detail's axis 1 lies; one of the edge's
    /// two faces. Each corner mirrors the detail when its face after the edge is the
    /// other one (docs/ALGORITHM.md, "The building").
    pub axis1_face: u32,
    /// Why the default chose this (informative; ignored when read).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BuildingConfig {
    pub format: String,
    pub skeleton: ModelRef,
    /// One entry per building edge, in edge order (the default assignment when written
    /// by `cornerfold building --config`). Empty = all defaults.
    #[serde(default)]
    pub assign: Vec<EdgeAssign>,
    /// Edits on top of `assign` (the UI writes these): later entries win.
    #[serde(default)]
    pub overrides: Vec<EdgeAssign>,
    #[serde(default)]
    pub params: Params,
    /// d of each corner as a share of its shortest edge at most (default 0.45: two
    /// neighbouring corners' pieces on one edge never meet).
    #[serde(default = "default_d_share")]
    pub d_share: f64,
}

pub fn default_d_share() -> f64 {
    0.45
}

impl BuildingConfig {
    pub fn new(model: ModelRef) -> Self {
        BuildingConfig {
            format: BUILDING_FORMAT.into(),
            skeleton: model,
            assign: Vec::new(),
            overrides: Vec::new(),
            params: Params::default(),
            d_share: default_d_share(),
        }
    }
}

/// Parse a building configuration; `file` names it in errors.
pub fn parse_building_config(
    bytes: &[u8],
    file: &str,
) -> Result<BuildingConfig, crate::config::ConfigError> {
    let invalid = |place: &str, message: String| crate::config::ConfigError::Invalid {
        file: file.into(),
        place: place.into(),
        message,
    };
    if bytes.len() > crate::limits::MAX_CONFIG_BYTES {
        return Err(invalid(
            "(document)",
            format!(
                "{} bytes exceeds the limit of {} bytes",
                bytes.len(),
                crate::limits::MAX_CONFIG_BYTES
            ),
        ));
    }
    let value: serde_json::Value = serde_json::from_slice(bytes)
        .map_err(|e| invalid(&format!("line {}", e.line()), e.to_string()))?;
    match value.get("format") {
        Some(serde_json::Value::String(f)) if f == BUILDING_FORMAT => {}
        other => {
            return Err(invalid(
                "format",
                format!("expected \"{BUILDING_FORMAT}\", found {other:?}"),
            ))
        }
    }
    let config: BuildingConfig =
        serde_json::from_value(value).map_err(|e| invalid("(document)", e.to_string()))?;
    if !(config.d_share.is_finite() && config.d_share > 0.0 && config.d_share < 0.5) {
        return Err(invalid(
            "d_share",
            format!(
                "{} is not in (0, 0.5): neighbouring corners would overlap",
                config.d_share
            ),
        ));
    }
    Ok(config)
}
