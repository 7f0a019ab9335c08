//! The corner corpus (docs/corpus.md): every case under `tests/cases/` is a
//! configuration `NAME.corner.json` with an expectation `NAME.expect.json` beside it;
//! `golden.json` pins what only a regression can (a hash of the mesh and a summary).
//!
//! `run_case` solves one case, runs the validator, and checks the expectation and the
//! golden entry. It is pure (bytes in, verdict out) so that the CLI (`cornerfold
//! corpus`), `cargo test` and the browser (WASM) run the very same checks.

mod expect;
mod facts;
mod golden;
#[cfg(test)]
mod tests;

use serde::Serialize;

pub use expect::{parse_expectation, CountRange, Expectation, MeshExpect, Outcome, ProcedureRule};
pub use facts::{
    boundary_vertex_count, cap_share, faces_contracted, procedure_name, procedures_used, total_area,
};
pub use golden::{golden_diff, parse_golden, Golden, GoldenEntry};

use crate::error::ErrorKind;
use crate::solution::Mesh;
use crate::steplog::StepLog;

/// Everything a solved case is pinned by, plus what the corpus summary reports.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    pub hash: String,
    pub vertices: usize,
    pub triangles: usize,
    pub steps: usize,
    pub procedures: Vec<String>,
    /// Area share of cap and hole-closing pieces.
    pub cap_share: f64,
    /// The validator's surface check (`validate::measure_surface`): arrises shorter
    /// than T, interior mesh edges between planar faces shorter than T, face corners
    /// below α (not excused), the cap pieces' own area share.
    pub short_arrises: usize,
    pub short_arris_edges: usize,
    pub sharp_corners: usize,
    pub min_arris: Option<f64>,
    pub cap_only_share: f64,
}

/// The surface figures over a corpus run (printed by `cornerfold corpus`, asserted by
/// `cargo test --test corpus`).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct SurfaceTally {
    /// Solved cases.
    pub solved: usize,
    /// Solved cases with at least one arris shorter than T.
    pub with_short_arris: usize,
    /// Solved cases with at least one interior mesh edge between planar faces < T.
    pub with_short_arris_edge: usize,
    /// Solved cases with at least one face corner below α.
    pub with_sharp_corner: usize,
    pub short_arrises: usize,
    pub sharp_corners: usize,
    /// Largest cap-only area share, and its case.
    pub cap_share_max: f64,
    pub cap_share_max_case: String,
    /// Solved cases whose cap closes more than 2 % of the area.
    pub cap_above_2pct: usize,
    /// Solved cases per procedure of the step log (snake_case name).
    pub procedure_cases: std::collections::BTreeMap<String, usize>,
}

impl SurfaceTally {
    pub fn add(&mut self, case: &str, s: &Summary) {
        self.solved += 1;
        self.with_short_arris += usize::from(s.short_arrises > 0);
        self.with_short_arris_edge += usize::from(s.short_arris_edges > 0);
        self.with_sharp_corner += usize::from(s.sharp_corners > 0);
        self.short_arrises += s.short_arrises;
        self.sharp_corners += s.sharp_corners;
        self.cap_above_2pct += usize::from(s.cap_only_share > 0.02);
        for p in &s.procedures {
            *self.procedure_cases.entry(p.clone()).or_default() += 1;
        }
        if s.cap_only_share > self.cap_share_max || self.cap_share_max_case.is_empty() {
            self.cap_share_max = s.cap_only_share;
            self.cap_share_max_case = case.to_string();
        }
    }

    /// One line: `surface: …` (the corpus command's summary).
    /// One line: `procedures: NAME N, …` (solved cases whose step log shows each).
    pub fn procedures_line(&self) -> String {
        let list: Vec<String> = self
            .procedure_cases
            .iter()
            .map(|(p, n)| format!("{p} {n}"))
            .collect();
        format!("procedures (cases): {}", list.join(", "))
    }

    pub fn line(&self) -> String {
        format!(
            "surface: {} of {} corners with an arris < T ({} arrises; {} with a mesh edge between planar faces < T), {} with a face corner < α ({} corners), cap share max {:.3} ({}), {} corners with cap > 2 %",
            self.with_short_arris,
            self.solved,
            self.short_arrises,
            self.with_short_arris_edge,
            self.with_sharp_corner,
            self.sharp_corners,
            self.cap_share_max,
            self.cap_share_max_case,
            self.cap_above_2pct
        )
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "status", content = "reasons", rename_all = "snake_case")]
pub enum Status {
    Pass,
    Fail(Vec<String>),
    /// A stage answered "not implemented" where the case expects a result.
    Pending(String),
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseOutcome {
    pub case: String,
    #[serde(flatten)]
    pub status: Status,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub summary: Option<Summary>,
    /// The typed error of the solve, `(kind, message)`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<(String, String)>,
}

impl CaseOutcome {
    /// The golden entry this outcome would write (`None` while pending).
    pub fn golden_entry(&self) -> Option<GoldenEntry> {
        if matches!(self.status, Status::Pending(_)) {
            return None;
        }
        if let Some(s) = &self.summary {
            return Some(GoldenEntry::solved(s));
        }
        self.error
            .as_ref()
            .map(|(kind, _)| GoldenEntry::error(kind))
    }
}

fn kind_name(kind: ErrorKind) -> String {
    serde_json::to_value(kind)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_else(|| format!("{kind:?}"))
}

/// Solve and check one case. `case` names it (its path relative to the corpus root).
pub fn run_case(
    case: &str,
    config_bytes: &[u8],
    expect: &Expectation,
    golden: Option<&GoldenEntry>,
) -> CaseOutcome {
    let mut outcome = CaseOutcome {
        case: case.to_string(),
        status: Status::Pass,
        summary: None,
        error: None,
    };
    let config = match crate::config::parse_corner_config(config_bytes, case) {
        Ok(c) => c,
        Err(e) => {
            outcome.status = Status::Fail(vec![format!("configuration does not parse: {e}")]);
            return outcome;
        }
    };
    // Unchecked: a mesh that fails an invariant is still summarised, and every failed
    // check is named (the validator's report is part of `Solved`) — except at a corner
    // with a re-entrant edge, whose failure is "not implemented" (`solve_config_classified`).
    let solved = crate::pipeline::solve_config_classified(&config, case);
    let mut reasons = Vec::new();
    match solved {
        Err(e) => {
            let kind = kind_name(e.kind());
            let message = e.to_string();
            outcome.error = Some((kind.clone(), message.clone()));
            let mentioned = expect.error_mentions.is_empty()
                || expect
                    .error_mentions
                    .iter()
                    .any(|m| message.to_lowercase().contains(&m.to_lowercase()));
            let admissible =
                expect.outcome == Outcome::Error && expect.error_kinds.contains(&kind) && mentioned;
            if e.kind() == ErrorKind::NotImplemented && !admissible {
                outcome.status = Status::Pending(message);
                return outcome;
            }
            match expect.outcome {
                Outcome::Valid => reasons.push(format!(
                    "expected a valid corner solution, got a {kind} error: {message}"
                )),
                Outcome::Error if !expect.error_kinds.contains(&kind) => reasons.push(format!(
                    "expected an error of kind {:?}, got {kind}: {message}",
                    expect.error_kinds
                )),
                Outcome::Error if !mentioned => reasons.push(format!(
                    "the error does not name its rule (one of {:?}): {message}",
                    expect.error_mentions
                )),
                Outcome::Error => {}
            }
        }
        Ok(solved) => {
            let summary = summarise(&solved.log, &solved.mesh, &solved.report.surface);
            match expect.outcome {
                Outcome::Error => reasons.push(format!(
                    "expected a typed error {:?}, got a corner solution",
                    expect.error_kinds
                )),
                Outcome::Valid => {
                    reasons.extend(
                        solved
                            .report
                            .failures
                            .iter()
                            .map(|f| format!("validator: {} ({f})", f.check())),
                    );
                    reasons.extend(check_solved(expect, &solved.log, &solved.mesh, &summary));
                }
            }
            outcome.summary = Some(summary);
        }
    }
    if let Some(g) = golden {
        if let Some(new) = outcome.golden_entry() {
            if &new != g {
                reasons.push(format!(
                    "golden differs: expected {}, got {} (if intended: cornerfold corpus tests/cases --update-golden)",
                    g.describe(),
                    new.describe()
                ));
            }
        }
    }
    if !reasons.is_empty() {
        outcome.status = Status::Fail(reasons);
    }
    outcome
}

fn summarise(log: &StepLog, mesh: &Mesh, surface: &crate::validate::SurfaceReport) -> Summary {
    Summary {
        hash: mesh.hash(),
        vertices: mesh.positions.len(),
        triangles: mesh.triangles.len(),
        steps: log.steps.len(),
        procedures: procedures_used(log)
            .into_iter()
            .map(procedure_name)
            .collect(),
        cap_share: cap_share(mesh),
        short_arrises: surface.short_arrises.len(),
        short_arris_edges: surface.short_arris_edges,
        sharp_corners: surface.sharp_corners.len(),
        min_arris: surface.min_arris,
        cap_only_share: surface.cap_share,
    }
}

/// The expectation's checks on a solved case; each failure in words.
fn check_solved(
    expect: &Expectation,
    log: &StepLog,
    mesh: &Mesh,
    summary: &Summary,
) -> Vec<String> {
    let mut r = Vec::new();
    let tol = expect.tolerance();
    if let Some(range) = &expect.steps {
        if !range.contains(summary.steps) {
            r.push(format!(
                "steps: {} not in {:?}..={:?}",
                summary.steps, range.min, range.max
            ));
        }
    }
    if let Some(range) = &expect.contraction_steps {
        let n = log
            .steps
            .iter()
            .filter(|s| s.procedure != crate::steplog::Procedure::Cap)
            .count();
        if !range.contains(n) {
            r.push(format!(
                "contraction steps: {n} not in {:?}..={:?}",
                range.min, range.max
            ));
        }
    }
    if let Some(max) = expect.cap_pieces_max {
        let n = mesh
            .pieces
            .iter()
            .filter(|p| p.kind == crate::steplog::PieceKind::Cap)
            .count();
        if n > max {
            r.push(format!("cap pieces: {n}, at most {max}"));
        }
    }
    if let Some(rule) = &expect.procedures {
        let used = procedures_used(log);
        for p in &rule.required {
            if !used.contains(p) {
                r.push(format!(
                    "procedure {} required but not in the step log",
                    procedure_name(*p)
                ));
            }
        }
        for p in &used {
            if rule.forbidden.contains(p) || rule.allowed.as_ref().is_some_and(|a| !a.contains(p)) {
                r.push(format!("procedure {} must not appear", procedure_name(*p)));
            }
        }
    }
    if let Some(n) = expect.faces_contracted {
        let found = faces_contracted(log);
        if found != n {
            r.push(format!("faces contracted: {found}, expected {n}"));
        }
    }
    if let Some(max) = expect.cap_share_max {
        if summary.cap_share > max + 1e-12 {
            r.push(format!(
                "cap and hole-closing share {:.6} above {max}",
                summary.cap_share
            ));
        }
    }
    if let Some(m) = &expect.mesh {
        let count = |what: &str, found: usize, want: Option<usize>, r: &mut Vec<String>| {
            if let Some(w) = want {
                if w != found {
                    r.push(format!("{what}: {found}, expected {w}"));
                }
            }
        };
        count("vertices", summary.vertices, m.vertices, &mut r);
        count("triangles", summary.triangles, m.triangles, &mut r);
        count(
            "boundary vertices",
            boundary_vertex_count(mesh),
            m.boundary_vertices,
            &mut r,
        );
        if let Some(a) = m.area {
            let found = total_area(mesh);
            if (found - a).abs() > tol * a.abs().max(1.0) {
                r.push(format!("area: {found}, expected {a}"));
            }
        }
        for p in &m.vertices_include {
            if !facts::has_vertex_near(mesh, *p, tol) {
                r.push(format!("no vertex at {p}"));
            }
        }
        if !m.planes.is_empty() {
            let off = facts::triangles_off_planes(mesh, &m.planes, tol);
            if let Some(first) = off.first() {
                r.push(format!(
                    "{} triangles off the expected planes (first {first})",
                    off.len()
                ));
            }
        }
    }
    r
}
