//! Literal corners found by `robust_random_corners` (seed 0x7c0a2ee25), kept as named
//! cases. Each must end typed (never a panic, never an invalid mesh as Ok); the stricter
//! bar — a validated mesh or a BadInput/Unsolvable/NotImplemented error, not Internal — is
//! `#[ignore]`d until the contraction engine meets it (listed in docs/ROBUSTNESS.md).

use cornerfold::{parse_corner_config, solve_config, ErrorKind, Procedure};

fn solve_kind(json: &str) -> Option<ErrorKind> {
    let config = parse_corner_config(json.as_bytes(), "shrunk.json").expect("the literal parses");
    match solve_config(&config, "shrunk.json") {
        Ok(solved) => {
            assert!(solved.report.ok(), "an Ok mesh passes the validator");
            assert!(
                solved.mesh.positions.iter().all(|p| p.is_finite()),
                "finite coordinates"
            );
            None
        }
        Err(e) => Some(e.kind()),
    }
}

/// Three edges, eave + insulated wall corner, fan cap: the validator finds crossing triangles.
const SELF_INTERSECTION_3: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[-3.065163575856462,-3.4729977454643635,7.421351107189018],"edges":[[0.35008081974100597,0.21190083472378482,-0.9124370969512521],[-0.4367587859746832,0.24977554164199728,-0.8642071173459334],[0.07327927719254472,-0.32018206369168745,-0.9445176513037067]]},"details":["library:eave","library:insulated-wall-corner"],"assign":[1,{"detail":0,"mirror":false},0],"params":{"T":0.012092055690273436,"alpha_deg":47.48092605006493,"score_field":"xy2","cap":"fan"}}"#;

/// Three edges, eave + insulated wall corner: features below T/α that no §8 rule allows remain.
const UNBUILDABLE_LEFT_3: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[-4.108329041005334,4.342288632166525,-4.019769190264104],"edges":[[-0.06845951830737182,0.7868099806909487,-0.613386785509952],[-0.9133359869381679,0.2300958005705876,-0.3359662148542072],[-0.1430415982982079,-0.8444130756212199,-0.5162418608328909]]},"details":["library:insulated-wall-corner","library:eave"],"assign":[{"detail":1,"mirror":false},0,{"detail":1,"mirror":false}],"params":{"T":0.09209538746910102,"alpha_deg":32.291960816446554,"score_field":"x","cap":"extend"}}"#;

/// Five edges, parapet only: the solution's triangulation meets a non-simple polygon.
const NON_SIMPLE_PIECE_5: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[9.30601025044841,5.9230108674773945,1.404744188642649],"edges":[[-0.5339863633486776,-0.6114297216437645,-0.5839625495254664],[0.021597881625101213,-0.17005578641808797,-0.9851977268624983],[0.12305029901298488,-0.036630686739458046,-0.9917241636169861],[0.17275900372028274,0.981647625943118,-0.08076054181229558],[-0.8043799016668174,0.002119237408197858,-0.5941115068968861]]},"details":["library:parapet"],"assign":[0,0,"library:parapet","library:parapet",0],"params":{"T":0.02623914322658248,"alpha_deg":37.878929483163866,"score_field":"x","cap":"extend"}}"#;

/// Random case 2: eave on edge 1 cut by its joint into a 0.157 m part in face 0 and a 0.025 m
/// part in face 1 (T = 0.087): one detail segment, one plane in 3d (jC, §6.3).
const JC_SPLIT_AT_JOINT_3: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[-3.3384476617169305,8.981273826658942,8.957150130176036],"edges":[[0.03120301435607479,-0.1569123493614797,-0.9871194894808609],[0.1249935234468702,0.2339793725191604,-0.952875858934241],[-0.6538726350220373,-0.7017695808932597,-0.2827897319604022]]},"details":["library:plinth","library:eave"],"assign":[{"detail":1,"mirror":true},{"detail":1,"mirror":true},1],"params":{"T":0.08662982738050407,"alpha_deg":38.37624089990572,"score_field":"xy2","cap":"extend"}}"#;

/// Random case 950: face 1's feature 7 is contracted until feature 9 in its reach is T, and
/// is then 0.070 m < T = 0.081 until the hole closing eliminates it (§8.1, Fig. 8.3).
const PARTIAL_THEN_HOLE_CLOSE_5: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[-7.6569910766490175,-9.927088993557252,4.543572859088659],"edges":[[0.44569577884749473,-0.042742347796814385,-0.8941634998267046],[0.34373621517685393,0.542834278063676,-0.7662743379071096],[-0.9128786524817154,0.27521764296447093,-0.3015092284561926],[-0.6202556314215297,-0.61394826256423,-0.4882115141864668],[0.2595426319740092,-0.3259697176847111,-0.9090552047816204]]},"details":["library:parapet","library:ridge"],"assign":[0,{"detail":0,"mirror":true},{"detail":0,"mirror":false},"library:parapet",{"detail":0,"mirror":false}],"params":{"T":0.08102229160678054,"alpha_deg":27.546499698907652,"score_field":"x2+y2","d":2.7908680976637967,"cap":"extend"}}"#;

/// Random case 736: an HBP contraction leaves a feature a hair under T until the vector
/// becomes g in the next step (§8.2, Fig. 8.4).
const HBP_THEN_CHORD_3: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[-9.347887908287083,3.8229563338539823,0.07720843453068404],"edges":[[-0.04592327847506792,-0.19069944399074826,-0.9805736966468767],[0.2104256875342,-0.08244888203139808,-0.9741268972149018],[-0.016008700295417115,0.3049259649822354,-0.9522415016131696],[-0.529555403164921,0.03708753625205128,-0.8474642114175623]]},"details":["library:eave"],"assign":[{"detail":0,"mirror":true},"library:eave",0,"library:eave"],"params":{"T":0.07821334268214632,"alpha_deg":22.91780002300986,"score_field":"x2+y2","cap":"fan"}}"#;

/// Random case 760 (seed 0x7c0a2ee25, generator with the inner wall corner): face 0's
/// plateau is contracted to the seam floor next to a collinear neighbour and is 0.020 m < T
/// until the Merge step that follows joins the two — until the split of a chamfer at the
/// bisector gave each face T of it (docs/ALGORITHM.md §5); kept as an input that must end
/// typed.
const SHORT_THEN_MERGED_5: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[8.699444273123554,-6.069740582517936,-4.134928407122538],"edges":[[-0.046094435043400696,-0.07283940644772088,-0.9962779350795506],[0.4218318639488735,-0.5308503850970795,-0.7350209161647724],[0.3235731235439717,0.4644500978838403,-0.8243703902346862],[-0.8707616984772361,0.16439246808618266,-0.4634103806579786],[-0.1989087914991176,-0.08615344595713675,-0.9762237839829919]]},"details":["library:ridge"],"assign":["library:ridge","library:ridge",{"detail":0,"mirror":true},{"detail":0,"mirror":false},"library:ridge"],"params":{"T":0.08075159241818576,"alpha_deg":50.29941608228364,"score_field":"x+y2","cap":"extend"}}"#;

/// Random case 13,539 of `CORNERFOLD_SOAK=40000` (seed 0x7c0a2ee25): a face's feature is
/// contracted next to a collinear neighbour and is shorter than T until the Merge step
/// that follows joins the two.
const SHORT_THEN_MERGED_3: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[8.18342320366503,-5.356071880651094,6.220754162493943],"edges":[[-0.46315171912952635,0.25749664038882963,-0.5781332633261274],[0.574077666260496,-0.5966914392155742,-0.25177798076640096],[0.810793185410083,-0.13278271676137868,-0.5700729432467728]]},"details":["library:eave","library:parapet"],"assign":["library:parapet",{"detail":1,"mirror":true},{"detail":1,"mirror":true}],"params":{"T":0.03669145970314672,"alpha_deg":41.094263182940125,"score_field":"x+y2","cap":"fan"}}"#;

/// Random case 173 (generator with the inner wall corner): three convex edges, plinth +
/// insulated wall corner + uniform layer, extend cap; no fan and no projection closes the
/// long opening left by a narrow face without crossing a strip: the guided 3d ear clipping
/// (`solution::cap_ears`) does.
const CAP_BY_EARS_3: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[6.446427087341732,7.088318353286354,9.744783721064955],"edges":[[-0.3803367076696728,-0.1399649474327831,-0.9141957133399456],[-0.16582665301692243,-0.4288843473707412,-0.8880088612900091],[0.5950273072041345,0.7780978716257035,-0.20126153594998394]]},"details":["library:plinth","library:insulated-wall-corner","library:uniform-layer"],"assign":[2,{"detail":0,"mirror":true},0],"params":{"T":0.0037766421507391696,"alpha_deg":52.29915857181541,"score_field":"x2+y2","d":0.342397667414407,"cap":"extend"}}"#;

/// Random case 98: three convex edges, eave, fan cap. Beyond zero a full contraction of
/// face 1 clipped *both* end features onto the other joint line: the section turned over
/// (first vertex right of the last) and the two end strips crossed; `check::judge` refuses it.
const TURNED_OVER_SECTION_3: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[-8.646303534795344,-2.6652002912647044,4.8593907122219715],"edges":[[-0.5991233717787655,0.674409801774371,-0.43153517198381014],[0.28729195896884396,-0.7098317878937476,-0.6431190894441012],[0.20908807281900693,0.8596906874067547,0.17784375018588722]]},"details":["library:eave"],"assign":[0,{"detail":0,"mirror":true},{"detail":0,"mirror":false}],"params":{"T":0.05385858380337902,"alpha_deg":15.907097293799048,"score_field":"x","cap":"fan"}}"#;

const ALL: [(&str, &str); 10] = [
    ("turned_over_section_3", TURNED_OVER_SECTION_3),
    ("cap_by_ears_3", CAP_BY_EARS_3),
    ("short_then_merged_5", SHORT_THEN_MERGED_5),
    ("short_then_merged_3", SHORT_THEN_MERGED_3),
    ("partial_then_hole_close_5", PARTIAL_THEN_HOLE_CLOSE_5),
    ("hbp_then_chord_3", HBP_THEN_CHORD_3),
    ("self_intersection_3", SELF_INTERSECTION_3),
    ("unbuildable_left_3", UNBUILDABLE_LEFT_3),
    ("non_simple_piece_5", NON_SIMPLE_PIECE_5),
    ("jc_split_at_joint_3", JC_SPLIT_AT_JOINT_3),
];

#[test]
fn shrunk_corners_end_typed_without_panic() {
    for (name, json) in ALL {
        let outcome = std::panic::catch_unwind(|| solve_kind(json));
        assert!(outcome.is_ok(), "{name}: panicked");
    }
}

#[test]
fn self_intersection_3_is_not_internal() {
    // the crossing pairs were strips of two faces coplanar across a seam, judged along their
    // ill-defined intersection line (validate::intersect: tested in their plane now)
    assert_ne!(solve_kind(SELF_INTERSECTION_3), Some(ErrorKind::Internal));
}

#[test]
fn unbuildable_left_3_is_not_internal() {
    // the short features were jC parts of one detail segment split by the joint
    // (validate::buildable: the segment's width across the edge counts)
    assert_ne!(solve_kind(UNBUILDABLE_LEFT_3), Some(ErrorKind::Internal));
}

#[test]
#[ignore = "solution: a piece polygon is not simple (no ear) — owner `solution`"]
fn non_simple_piece_5_is_not_internal() {
    assert_ne!(solve_kind(NON_SIMPLE_PIECE_5), Some(ErrorKind::Internal));
}

#[test]
fn jc_split_at_joint_3_names_the_continuation() {
    let config = parse_corner_config(JC_SPLIT_AT_JOINT_3.as_bytes(), "shrunk.json")
        .expect("the literal parses");
    let solved = match solve_config(&config, "shrunk.json") {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    };
    let b = solved
        .report
        .buildability
        .as_ref()
        .expect("a solve has a buildability report");
    // the 0.025 m part of face 1 (feature 8) is listed, allowed by jC with face 0's feature 7
    let v = b
        .violations
        .iter()
        .find(|v| v.step.is_none() && v.face == 1 && v.feature == 8)
        .expect("listed");
    assert!(v.value < solved.report.buildability.as_ref().unwrap().t);
    assert!(
        v.allowed_by
            .iter()
            .any(|a| a.starts_with("jC") && a.contains("feature 7 of face 0")),
        "{:?}",
        v.allowed_by
    );
}

#[test]
fn short_features_before_a_hole_closing_or_merge_are_named() {
    for (name, json, rule) in [
        (
            "partial_then_hole_close_5",
            PARTIAL_THEN_HOLE_CLOSE_5,
            "§8.1 partial contraction, then hole closing",
        ),
        ("hbp_then_chord_3", HBP_THEN_CHORD_3, "§8.2 HBP contraction"),
        (
            "short_then_merged_3",
            SHORT_THEN_MERGED_3,
            "collinear neighbours: merged",
        ),
    ] {
        let config = parse_corner_config(json.as_bytes(), name).expect("the literal parses");
        let solved = match solve_config(&config, name) {
            Ok(s) => s,
            Err(e) => panic!("{name}: {e}"),
        };
        let b = solved
            .report
            .buildability
            .as_ref()
            .expect("a buildability report");
        let closing = |v: &&cornerfold::Violation| {
            v.step.is_some_and(|i| {
                let next = solved.log.steps.get(i as usize + 1).map(|s| s.procedure);
                matches!(
                    next,
                    Some(
                        Procedure::HoleClosing
                            | Procedure::HbpContraction
                            | Procedure::IlpShapeExtraction
                            | Procedure::Merge
                    )
                )
            })
        };
        let short: Vec<_> = b
            .violations
            .iter()
            .filter(|v| v.what == "length")
            .filter(closing)
            .collect();
        assert!(
            short
                .iter()
                .any(|v| v.allowed_by.iter().any(|a| a.starts_with(rule))),
            "{name}: the intermediate collection has a feature < T named by {rule}"
        );
        // every one is named by its follow-up's rule (a Merge step also removes cancelling
        // neighbours, the other rule it names)
        let merge_rule = |a: &String| rule.starts_with("collinear") && a.starts_with("cancelling");
        for v in short {
            assert!(
                v.allowed_by
                    .iter()
                    .any(|a| a.starts_with(rule) || merge_rule(a)),
                "{name}: {:?}",
                v.allowed_by
            );
            // and the step after it (the generated feature) leaves no feature < T
            let next = &solved.log.steps[v.step.unwrap() as usize + 1];
            assert!(
                matches!(
                    next.procedure,
                    Procedure::HoleClosing
                        | Procedure::HbpContraction
                        | Procedure::IlpShapeExtraction
                        | Procedure::Merge
                ),
                "{name}: {:?}",
                next.procedure
            );
        }
    }
}

#[test]
fn cap_by_ears_3_solves() {
    assert_eq!(solve_kind(CAP_BY_EARS_3), None, "a validated mesh");
}

#[test]
fn turned_over_section_3_solves() {
    assert_eq!(solve_kind(TURNED_OVER_SECTION_3), None, "a validated mesh");
}
