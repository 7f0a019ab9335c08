//! The expectation of a corpus case (`NAME.expect.json`, format `cornerfold-expect/1`,
//! docs/corpus.md): what the construction of the case forces, written by whoever made
//! the case (scripts/gen-corpus.mjs or by hand), never copied from the output.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::steplog::Procedure;

pub const EXPECT_FORMAT: &str = "cornerfold-expect/1";

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// Solves, and the validator accepts the corner solution.
    Valid,
    /// Returns a typed error of one of `error_kinds`.
    Error,
}

#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CountRange {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max: Option<usize>,
}

impl CountRange {
    pub fn contains(&self, n: usize) -> bool {
        self.min.is_none_or(|m| n >= m) && self.max.is_none_or(|m| n <= m)
    }
}

/// Which procedures of §8 the step log must, may and must not show.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProcedureRule {
    #[serde(default)]
    pub required: Vec<Procedure>,
    /// When present, no other procedure may appear.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub allowed: Option<Vec<Procedure>>,
    #[serde(default)]
    pub forbidden: Vec<Procedure>,
}

/// Facts of the mesh that a closed-form construction gives.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshExpect {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertices: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub triangles: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub boundary_vertices: Option<usize>,
    /// Total surface area (m²), relative tolerance `tolerance`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub area: Option<f64>,
    /// Points that must be mesh vertices (within `tolerance`).
    #[serde(default)]
    pub vertices_include: Vec<DVec3>,
    /// When present, every triangle lies in one of these planes `[nx, ny, nz, offset]`.
    #[serde(default)]
    pub planes: Vec<[f64; 4]>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Expectation {
    pub format: String,
    /// What the case demonstrates (one line).
    #[serde(default)]
    pub shows: String,
    /// Where the expected values come from (equation, construction, hand calculation).
    #[serde(default)]
    pub derivation: String,
    pub outcome: Outcome,
    /// For `outcome: error`: the admissible `ErrorKind`s (snake_case).
    #[serde(default)]
    pub error_kinds: Vec<String>,
    /// For `outcome: error`: the message must contain one of these (case-insensitive),
    /// so that a typed error names its rule rather than some unrelated stage.
    #[serde(default)]
    pub error_mentions: Vec<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steps: Option<CountRange>,
    /// Steps other than the terminal cap marker (the engine records the cap as a last step
    /// even when it adds nothing; `cap_pieces_max` says whether it may add geometry).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contraction_steps: Option<CountRange>,
    /// Upper bound of the number of mesh pieces of kind `cap`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cap_pieces_max: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub procedures: Option<ProcedureRule>,
    /// Number of distinct faces that the step log contracts (steps other than the cap).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub faces_contracted: Option<usize>,
    /// Upper bound of the area share of cap and hole-closing pieces.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cap_share_max: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mesh: Option<MeshExpect>,
    /// Cases (paths under the corpus root) whose mesh this case must change: a parameter
    /// case names the case it varies, so a parameter that changes nothing is a failure.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub differs_from: Vec<String>,
    /// Cases whose mesh this case must equal: an invariance the case claims (a parameter
    /// that cannot matter there, a default written out).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub same_as: Vec<String>,
    /// Absolute length tolerance (metres) of the mesh checks; relative for the area.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
}

impl Expectation {
    pub const DEFAULT_TOLERANCE: f64 = 1e-7;

    pub fn tolerance(&self) -> f64 {
        self.tolerance.unwrap_or(Self::DEFAULT_TOLERANCE)
    }
}

/// Parse an expectation; `file` names it in errors.
pub fn parse_expectation(bytes: &[u8], file: &str) -> Result<Expectation, String> {
    let e: Expectation = serde_json::from_slice(bytes)
        .map_err(|e| format!("{file}: line {}, column {}: {e}", e.line(), e.column()))?;
    if e.format != EXPECT_FORMAT {
        return Err(format!(
            "{file}: format: expected \"{EXPECT_FORMAT}\", found \"{}\"",
            e.format
        ));
    }
    if e.outcome == Outcome::Error && e.error_kinds.is_empty() {
        return Err(format!(
            "{file}: error_kinds: an expected error must name its admissible kinds"
        ));
    }
    Ok(e)
}
