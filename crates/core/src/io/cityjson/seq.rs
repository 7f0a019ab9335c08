//! CityJSONSeq (`.city.jsonl`, CityJSON 1.1/2.0 "CityJSON Text Sequences"): the first line
//! is a CityJSON object with the `transform` and (usually) no city objects, every further
//! line a CityJSONFeature with its own city objects and vertices. Read line by line, so a
//! caller streams a city in the memory of one feature.

use super::error::Place;
use super::raw::Objects;
use super::read::{expect_type, parse_document, read_objects, read_transform, read_version};
use super::{CityJsonError, CityModel, Frame, ReadOptions};

/// The metadata line: version and `transform` for every feature after it.
#[derive(Debug, Clone, PartialEq)]
pub struct SeqHeader {
    pub version: String,
    pub frame: Frame,
    /// Buildings on the metadata line itself (a one-line CityJSON file read as a sequence).
    pub objects: CityModel,
}

/// True when the first line of `bytes` is a whole CityJSON object: a CityJSONSeq (or a
/// CityJSON file written on one line, which reads the same way).
pub fn is_cityjson_seq(bytes: &[u8]) -> bool {
    let first = bytes
        .split(|&b| b == b'\n')
        .find(|l| l.iter().any(|b| !b.is_ascii_whitespace()));
    match first {
        Some(line) => {
            serde_json::from_slice::<serde::de::IgnoredAny>(line).is_ok()
                && line.windows(8).any(|w| w == b"CityJSON")
        }
        None => false,
    }
}

/// Read the metadata line (`line` is its 1-based number, for errors).
pub fn read_seq_header(
    bytes: &[u8],
    file: &str,
    line: usize,
    options: &ReadOptions,
) -> Result<SeqHeader, CityJsonError> {
    let place = Place::seq_line(file, line);
    let doc = parse_document(bytes, &place)?;
    expect_type(&doc, "CityJSON", &place)?;
    let version = read_version(doc.version.as_ref(), &place)?;
    let frame = read_transform(doc.transform.as_ref(), &place)?;
    let vertices = doc.vertices.map(|v| v.0).unwrap_or_default();
    let mut objects = CityModel {
        version: version.clone(),
        frame,
        objects: Vec::new(),
        notes: Vec::new(),
    };
    let city_objects = doc.city_objects.unwrap_or(Objects(Vec::new()));
    read_objects(
        &city_objects,
        &vertices,
        &frame,
        &place,
        line as u32,
        options,
        &mut objects,
    )?;
    Ok(SeqHeader {
        version,
        frame,
        objects,
    })
}

/// Read one CityJSONFeature line with the header's `transform`.
pub fn read_seq_feature(
    header: &SeqHeader,
    bytes: &[u8],
    file: &str,
    line: usize,
    options: &ReadOptions,
) -> Result<CityModel, CityJsonError> {
    let place = Place::seq_line(file, line);
    let doc = parse_document(bytes, &place)?;
    expect_type(&doc, "CityJSONFeature", &place)?;
    let vertices = doc.vertices.map(|v| v.0).unwrap_or_default();
    let mut model = CityModel {
        version: header.version.clone(),
        frame: header.frame,
        objects: Vec::new(),
        notes: Vec::new(),
    };
    let city_objects = doc.city_objects.unwrap_or(Objects(Vec::new()));
    read_objects(
        &city_objects,
        &vertices,
        &header.frame,
        &place,
        line as u32,
        options,
        &mut model,
    )?;
    Ok(model)
}

/// A whole CityJSONSeq in memory (the page, tests): every feature's buildings in order.
pub fn read_cityjson_seq(
    bytes: &[u8],
    file: &str,
    options: &ReadOptions,
) -> Result<CityModel, CityJsonError> {
    let mut lines = bytes
        .split(|&b| b == b'\n')
        .enumerate()
        .filter(|(_, l)| l.iter().any(|b| !b.is_ascii_whitespace()));
    let Some((first, header_line)) = lines.next() else {
        return Err(Place::file(file).invalid(
            "line 1",
            "empty: a CityJSONSeq starts with a CityJSON metadata line",
        ));
    };
    let header = read_seq_header(header_line, file, first + 1, options)?;
    let mut model = header.objects.clone();
    for (k, line) in lines {
        let feature = read_seq_feature(&header, line, file, k + 1, options)?;
        model.objects.extend(feature.objects);
        model.notes.extend(feature.notes);
    }
    if let Some(id) = &options.object {
        if model.objects.is_empty() {
            return Err(Place::file(file).invalid(
                format!("object \"{id}\""),
                "no Building or BuildingPart of this id in the file",
            ));
        }
    }
    Ok(model)
}
