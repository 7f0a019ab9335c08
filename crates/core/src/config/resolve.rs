//! Resolution of a configuration's `details`, `assign` and `params` (docs/formats.md
//! "Corner configuration"). Every error names the file and the place (`details[1]`,
//! `assign[2]`, `params.T`).

use super::{AssignRef, ConfigError, CornerConfig, DetailKey, DetailSource, Params, ResolveError};
use crate::detail::{self, Detail, DetailError};

/// Prefix of a built-in library reference.
pub const LIBRARY_PREFIX: &str = "library:";

/// Which detail an edge gets, as an index into the resolved details.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ResolvedAssign {
    pub detail: usize,
    pub mirror: bool,
}

fn invalid(file: &str, place: impl Into<String>, message: impl Into<String>) -> ConfigError {
    ConfigError::Invalid {
        file: file.to_string(),
        place: place.into(),
        message: message.into(),
    }
}

/// T > 0, 0 < α < 180°, d > 0 when given; all finite.
pub fn validate_params(params: &Params, file: &str) -> Result<(), ConfigError> {
    if !(params.t.is_finite() && params.t > 0.0) {
        return Err(invalid(
            file,
            "params.T",
            format!("must be a positive length in metres, found {}", params.t),
        ));
    }
    if !(params.alpha_deg.is_finite() && params.alpha_deg > 0.0 && params.alpha_deg < 90.0) {
        return Err(invalid(
            file,
            "params.alpha_deg",
            format!(
                "must be an angle between 0 and 90 degrees, found {}",
                params.alpha_deg
            ),
        ));
    }
    if let Some(d) = params.d {
        if !(d.is_finite() && d > 0.0) {
            return Err(invalid(
                file,
                "params.d",
                format!("must be a positive distance in metres, found {d}"),
            ));
        }
    }
    Ok(())
}

/// A library detail by its reference `library:NAME`, errors at `place`.
fn library(reference: &str, file: &str, place: &str) -> Result<Detail, ResolveError> {
    let name = reference.strip_prefix(LIBRARY_PREFIX).ok_or_else(|| {
        invalid(file, place, format!("\"{reference}\" is neither an embedded detail nor a \"{LIBRARY_PREFIX}NAME\" reference"))
    })?;
    detail::library_detail(name).map_err(|e| match e {
        DetailError::Invalid { .. } => ResolveError::Config(invalid(file, place, e.to_string())),
        other => ResolveError::Detail(other),
    })
}

/// Every entry of `details`, in order.
pub fn resolve_details(config: &CornerConfig, file: &str) -> Result<Vec<Detail>, ResolveError> {
    config
        .details
        .iter()
        .enumerate()
        .map(|(k, source)| match source {
            DetailSource::Library(reference) => library(reference, file, &format!("details[{k}]")),
            DetailSource::Embedded(value) => Ok(detail::detail_from_json_value(
                value,
                &format!("{file}: details[{k}]"),
            )?),
        })
        .collect()
}

/// One assignment per edge as given (`edges` = the number of edges listed). Names refer
/// to a detail's `name`; `library:NAME` to a `details` entry with that reference, else
/// to the library itself (appended to `details`).
pub fn resolve_assign(
    config: &CornerConfig,
    details: &mut Vec<Detail>,
    edges: usize,
    file: &str,
) -> Result<Vec<ResolvedAssign>, ResolveError> {
    if config.assign.len() != edges {
        return Err(invalid(
            file,
            "assign",
            format!(
                "{} assignments for {edges} edges: one detail per edge, in edge order",
                config.assign.len()
            ),
        )
        .into());
    }
    let listed = details.len();
    let mut loaded: Vec<(String, usize)> = Vec::new();
    let mut out = Vec::with_capacity(edges);
    for (g, a) in config.assign.iter().enumerate() {
        let place = format!("assign[{g}]");
        let (key, mirror) = match a {
            AssignRef::Index(i) => (DetailKey::Index(*i), false),
            AssignRef::Name(s) => (DetailKey::Name(s.clone()), false),
            AssignRef::Mirrored(m) => (m.detail.clone(), m.mirror),
        };
        let index = match key {
            DetailKey::Index(i) => {
                let i = i as usize;
                if i >= listed {
                    return Err(invalid(
                        file,
                        place,
                        format!("detail index {i} is out of range: there are {listed} details"),
                    )
                    .into());
                }
                i
            }
            DetailKey::Name(name) if name.starts_with(LIBRARY_PREFIX) => {
                let listed_at = config
                    .details
                    .iter()
                    .position(|s| matches!(s, DetailSource::Library(r) if *r == name));
                match (listed_at, loaded.iter().find(|(r, _)| *r == name)) {
                    (Some(k), _) => k,
                    (None, Some((_, k))) => *k,
                    (None, None) => {
                        details.push(library(&name, file, &place)?);
                        loaded.push((name, details.len() - 1));
                        details.len() - 1
                    }
                }
            }
            DetailKey::Name(name) => {
                let matches: Vec<usize> =
                    (0..listed).filter(|&k| details[k].name == name).collect();
                match matches.as_slice() {
                    [k] => *k,
                    [] => {
                        return Err(
                            invalid(file, place, format!("no detail is named \"{name}\"")).into(),
                        )
                    }
                    _ => {
                        return Err(invalid(
                            file,
                            place,
                            format!("several details are named \"{name}\": use its index"),
                        )
                        .into())
                    }
                }
            }
        };
        out.push(ResolvedAssign {
            detail: index,
            mirror,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::parse_corner_config;

    fn config(details: &str, assign: &str) -> CornerConfig {
        let json = format!(
            r#"{{"format":"cornerfold-corner/1","skeleton":{{"top":[0,0,0],"edges":[[-1,0,0],[0,-1,0],[0,0,-1]]}},"details":{details},"assign":{assign}}}"#
        );
        parse_corner_config(json.as_bytes(), "c.json").unwrap()
    }

    #[test]
    fn names_indices_library_references_and_mirrors_resolve() {
        let c = config(
            r#"["library:parapet","library:eave"]"#,
            r#"["eave",{"detail":0,"mirror":true},"library:plinth"]"#,
        );
        let mut details = resolve_details(&c, "c.json").unwrap();
        let a = resolve_assign(&c, &mut details, 3, "c.json").unwrap();
        assert_eq!(
            a,
            vec![
                ResolvedAssign {
                    detail: 1,
                    mirror: false
                },
                ResolvedAssign {
                    detail: 0,
                    mirror: true
                },
                ResolvedAssign {
                    detail: 2,
                    mirror: false
                }
            ]
        );
        assert_eq!(details.len(), 3);
        assert_eq!(details[2].name, "plinth");
        // a library reference listed in details is that entry, not a second copy
        let c = config(r#"["library:parapet"]"#, r#"["library:parapet",0,0]"#);
        let mut details = resolve_details(&c, "c.json").unwrap();
        assert_eq!(
            resolve_assign(&c, &mut details, 3, "c.json").unwrap()[0].detail,
            0
        );
        assert_eq!(details.len(), 1);
    }

    #[test]
    fn ambiguous_names_and_bad_params_are_named() {
        let c = config(
            r#"["library:parapet","library:parapet"]"#,
            r#"["parapet",0,0]"#,
        );
        let mut details = resolve_details(&c, "c.json").unwrap();
        let e = resolve_assign(&c, &mut details, 3, "c.json")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("c.json: assign[0]") && e.contains("several"),
            "{e}"
        );
        let mut p = Params {
            alpha_deg: 95.0,
            ..Params::default()
        };
        assert!(validate_params(&p, "c.json")
            .unwrap_err()
            .to_string()
            .starts_with("c.json: params.alpha_deg"));
        p.alpha_deg = 20.0;
        p.d = Some(-1.0);
        assert!(validate_params(&p, "c.json")
            .unwrap_err()
            .to_string()
            .starts_with("c.json: params.d"));
    }

    #[test]
    fn a_missing_format_is_named() {
        let e = parse_corner_config(
            br#"{"skeleton":{"top":[0,0,0],"edges":[]},"details":[],"assign":[]}"#,
            "m.json",
        )
        .unwrap_err();
        assert!(e.to_string().starts_with("m.json: format: missing"), "{e}");
    }
}
