//! Detail descriptions (§5): directed contours in the plane of the two structural axes.
//!
//! Frame (see docs/formats.md): origin `v0` where the axes cross; axis 1 along +x (it lies
//! in the face *after* the edge, F_i); axis 2 at angle θ measured *clockwise* from axis 1,
//! direction (cos θ, −sin θ) (it lies in the face *before* the edge, F_{i−1}). The building
//! occupies the wedge between the axes; +y is the outward normal of axis 1's face, so the
//! construction layers of a roof edge are drawn above y = 0, as on a section drawing.
//!
//! Rooms: `model` (the data), `attributes` (Table 5.1), `classify` (default classes and
//! regularisation, §5.2), `check` (what the later stages rely on), `json`, `obj`, `dxf`
//! (readers), `template` (Fig. 5.5 rotation, Fig. 5.8 interpolation), `repair` (Fig. 5.6),
//! `library` (Fig. 5.7, compiled in).

mod attributes;
mod check;
mod classify;
mod dxf;
mod json;
mod library;
mod model;
mod obj;
mod repair;
mod review;
mod template;

pub use attributes::{contour_attributes, SegmentAttributes};
pub use check::{bisector_crossings, BisectorCrossing};
pub use dxf::parse_detail_dxf;
pub use json::write_detail_json;
pub use library::{library_names, LIBRARY_NAMES};
pub use model::{
    axis2_direction, distance_to_axis1, distance_to_axis2, outward_bisector, Contour, Detail,
    Orientation, SegmentDescriptor, StoredInstance,
};
pub use obj::parse_detail_obj;
pub use review::{
    instance_with_repairs, read_detail_drawing, rule_failures, MarkedInstance, RepairKind,
    RepairMark, Rule, RuleFailure,
};
pub use template::{interpolate_stored, rotate, InterpolationVariable};

use crate::error::ErrorKind;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DetailError {
    #[error("{file}: {place}: {message}")]
    Invalid {
        file: String,
        place: String,
        message: String,
    },
    /// A valid detail for which the template rules (Fig. 5.5, 5.6) find no instance.
    #[error("detail {detail} at θ = {theta_deg}°: {place}: {message}")]
    Unbuildable {
        detail: String,
        theta_deg: f64,
        place: String,
        message: String,
    },
    #[error("internal error in detail template (please file an issue): {0}")]
    Internal(String),
}

impl DetailError {
    pub fn kind(&self) -> ErrorKind {
        match self {
            DetailError::Invalid { .. } => ErrorKind::BadInput,
            DetailError::Unbuildable { .. } => ErrorKind::Unsolvable,
            DetailError::Internal(_) => ErrorKind::Internal,
        }
    }
}

/// Buildability thresholds of §5.3 (Fig. 5.6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Buildability {
    /// Minimal segment length T (metres).
    pub t: f64,
    /// Minimal angle α (degrees).
    pub alpha_deg: f64,
}

/// The default minimal segment length T (metres), also `config::Params`'.
pub fn default_t() -> f64 {
    0.01
}
/// The default minimal angle α (degrees), also `config::Params`'.
pub fn default_alpha() -> f64 {
    20.0
}

impl Default for Buildability {
    /// The defaults of `config::Params`: T = 0.01 m, α = 20°.
    fn default() -> Self {
        Buildability {
            t: default_t(),
            alpha_deg: default_alpha(),
        }
    }
}

/// A detail file's size, checked first by every detail reader.
pub fn check_detail_bytes(bytes: &[u8], file: &str) -> Result<(), DetailError> {
    if bytes.len() > crate::limits::MAX_DETAIL_BYTES {
        return Err(DetailError::Invalid {
            file: file.into(),
            place: "file".into(),
            message: crate::limits::too_large(
                "file size in bytes",
                bytes.len(),
                crate::limits::MAX_DETAIL_BYTES,
            ),
        });
    }
    Ok(())
}

/// A detail's contour and point counts, checked before it is made regular.
pub fn check_detail_size(detail: &Detail, file: &str) -> Result<(), DetailError> {
    if detail.contours.len() > crate::limits::MAX_DETAIL_CONTOURS {
        return Err(DetailError::Invalid {
            file: file.into(),
            place: "contours".into(),
            message: crate::limits::too_large(
                "number of contours",
                detail.contours.len(),
                crate::limits::MAX_DETAIL_CONTOURS,
            ),
        });
    }
    let points: usize = detail.contours.iter().map(|c| c.points.len()).sum();
    if points > crate::limits::MAX_DETAIL_POINTS {
        return Err(DetailError::Invalid {
            file: file.into(),
            place: "contours".into(),
            message: crate::limits::too_large(
                "number of points in all contours",
                points,
                crate::limits::MAX_DETAIL_POINTS,
            ),
        });
    }
    Ok(())
}

/// Parse a `cornerfold-detail/1` JSON document; `file` names it in errors.
pub fn parse_detail_json(bytes: &[u8], file: &str) -> Result<Detail, DetailError> {
    check_detail_bytes(bytes, file)?;
    let value: serde_json::Value =
        serde_json::from_slice(bytes).map_err(|e| DetailError::Invalid {
            file: file.into(),
            place: format!("line {}, column {}", e.line(), e.column()),
            message: e.to_string(),
        })?;
    detail_from_json_value(&value, file)
}

/// Interpret an already parsed `cornerfold-detail/1` object (embedded in a configuration).
pub fn detail_from_json_value(
    value: &serde_json::Value,
    file: &str,
) -> Result<Detail, DetailError> {
    finish_detail(json::read_raw(value, file)?, file)
}

/// Check a detail as read, make it regular (`classify::regularise`) and check what the
/// later stages rely on. Every reader ends here.
pub fn finish_detail(raw: Detail, file: &str) -> Result<Detail, DetailError> {
    check_detail_size(&raw, file)?;
    check::check_theta(raw.theta_deg, file, "theta_deg")?;
    if raw.contours.is_empty() {
        return Err(DetailError::Invalid {
            file: file.into(),
            place: "contours".into(),
            message: "a detail needs at least one contour".into(),
        });
    }
    let theta = raw.theta_deg.to_radians();
    let mut contours = Vec::with_capacity(raw.contours.len());
    for (c, contour) in raw.contours.iter().enumerate() {
        check::check_contour_shape(contour, c, file)?;
        let regular =
            classify::regularise(contour, theta, c).map_err(|p| DetailError::Invalid {
                file: file.into(),
                place: p.place,
                message: p.message,
            })?;
        contours.push(regular);
    }
    let detail = Detail { contours, ..raw };
    check::check_regular_detail(&detail, file)?;
    for (i, inst) in detail.instances.iter().enumerate() {
        let counts_match = inst.contours.len() == detail.contours.len()
            && inst
                .contours
                .iter()
                .zip(&detail.contours)
                .all(|(a, b)| a.len() == b.points.len());
        if !counts_match {
            return Err(DetailError::Invalid {
                file: file.into(),
                place: format!("instances[{i}]"),
                message: "a stored instance must have the same contours with the same number of points as the detail".into(),
            });
        }
    }
    Ok(detail)
}

/// A built-in library detail by name (`public/library/NAME.detail.json`, compiled in).
/// Accepts `NAME` or `library:NAME`.
pub fn library_detail(name: &str) -> Result<Detail, DetailError> {
    library::library_detail(name)
}

/// How the instance for a requested θ is made.
fn unrepaired_instance(detail: &Detail, theta_deg: f64) -> Result<Detail, DetailError> {
    if template::stored_instances_cover(detail, theta_deg) {
        template::interpolate_stored(detail, theta_deg, InterpolationVariable::default())
    } else {
        template::rotate(detail, theta_deg)
    }
}

/// The template instance of `detail` for the axes angle `theta_deg` (§5.3, Fig. 5.5/5.8),
/// repaired for buildability (Fig. 5.6). Stored instances are interpolated when the
/// detail stores instances on both sides of θ; otherwise the rotation algorithm runs.
/// The result is regular and passes the same checks as a detail read from a file.
pub fn instance(detail: &Detail, theta_deg: f64, b: &Buildability) -> Result<Detail, DetailError> {
    check::check_theta(theta_deg, &detail.name, "θ")?;
    if !(b.t.is_finite()
        && b.t > 0.0
        && b.alpha_deg.is_finite()
        && b.alpha_deg > 0.0
        && b.alpha_deg < 90.0)
    {
        return Err(DetailError::Invalid {
            file: detail.name.clone(),
            place: "buildability".into(),
            message: format!(
                "need T > 0 and 0° < α < 90°, found T = {}, α = {}°",
                b.t, b.alpha_deg
            ),
        });
    }
    let raw = unrepaired_instance(detail, theta_deg)?;
    let repaired = repair::repair_detail(&raw, b)?;
    check::check_regular_detail(&repaired, &repaired.name).map_err(|e| {
        DetailError::Unbuildable {
            detail: detail.name.clone(),
            theta_deg,
            place: "instance".into(),
            message: format!("the instance no longer satisfies the detail rules: {e}"),
        }
    })?;
    Ok(repaired)
}
