//! `tests/cases/golden.json`: per case the hash of the mesh (`Mesh::hash`, bit-exact
//! positions and indices) and a small summary, or the kind of its typed error. A
//! regression file: `cornerfold corpus tests/cases --update-golden` rewrites it and
//! prints the diff for review.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::Summary;

pub const GOLDEN_FORMAT: &str = "cornerfold-golden/1";

#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoldenEntry {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hash: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertices: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub triangles: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steps: Option<usize>,
    /// Kind of the typed error (snake_case) when the case does not solve.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

impl GoldenEntry {
    pub fn solved(s: &Summary) -> Self {
        GoldenEntry {
            hash: Some(s.hash.clone()),
            vertices: Some(s.vertices),
            triangles: Some(s.triangles),
            steps: Some(s.steps),
            error: None,
        }
    }

    pub fn error(kind: &str) -> Self {
        GoldenEntry {
            hash: None,
            vertices: None,
            triangles: None,
            steps: None,
            error: Some(kind.to_string()),
        }
    }

    pub fn describe(&self) -> String {
        match (&self.hash, &self.error) {
            (Some(h), _) => format!(
                "hash {h} V {} T {} steps {}",
                self.vertices.unwrap_or(0),
                self.triangles.unwrap_or(0),
                self.steps.unwrap_or(0)
            ),
            (None, Some(e)) => format!("error {e}"),
            (None, None) => "nothing".into(),
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Golden {
    pub format: String,
    /// How to regenerate this file.
    pub command: String,
    /// Case path relative to the corpus root → entry (sorted: a stable diff).
    pub cases: BTreeMap<String, GoldenEntry>,
}

impl Golden {
    pub fn empty() -> Self {
        Golden {
            format: GOLDEN_FORMAT.into(),
            command: "cornerfold corpus tests/cases --update-golden".into(),
            cases: BTreeMap::new(),
        }
    }
}

pub fn parse_golden(bytes: &[u8], file: &str) -> Result<Golden, String> {
    let g: Golden = serde_json::from_slice(bytes)
        .map_err(|e| format!("{file}: line {}, column {}: {e}", e.line(), e.column()))?;
    if g.format != GOLDEN_FORMAT {
        return Err(format!(
            "{file}: format: expected \"{GOLDEN_FORMAT}\", found \"{}\"",
            g.format
        ));
    }
    Ok(g)
}

/// Lines `+ case: entry`, `- case: entry`, `~ case: old → new` between two goldens.
pub fn golden_diff(old: &Golden, new: &Golden) -> Vec<String> {
    let mut lines = Vec::new();
    for (case, entry) in &old.cases {
        match new.cases.get(case) {
            None => lines.push(format!("- {case}: {}", entry.describe())),
            Some(e) if e != entry => {
                lines.push(format!("~ {case}: {} → {}", entry.describe(), e.describe()))
            }
            Some(_) => {}
        }
    }
    for (case, entry) in &new.cases {
        if !old.cases.contains_key(case) {
            lines.push(format!("+ {case}: {}", entry.describe()));
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diff_names_added_removed_and_changed_cases() {
        let mut old = Golden::empty();
        old.cases
            .insert("a".into(), GoldenEntry::error("unsolvable"));
        old.cases
            .insert("b".into(), GoldenEntry::error("unsolvable"));
        let mut new = Golden::empty();
        new.cases
            .insert("b".into(), GoldenEntry::error("not_implemented"));
        new.cases
            .insert("c".into(), GoldenEntry::error("unsolvable"));
        let d = golden_diff(&old, &new);
        assert_eq!(
            d,
            vec![
                "- a: error unsolvable",
                "~ b: error unsolvable → error not_implemented",
                "+ c: error unsolvable"
            ]
        );
    }
}
