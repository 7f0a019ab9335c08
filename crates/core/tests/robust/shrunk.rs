//! Literal corners found by `robust_random_corners` (seed 0x7c0a2ee25), kept as named
//! cases. Each must end typed (never a panic, never an invalid mesh as Ok); those named for
//! a fixed cause must solve to a validated mesh (or end in a BadInput/Unsolvable/
//! NotImplemented error, not Internal).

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

/// Five edges, parapet only: the solution's triangulation met a non-simple polygon (face 0's
/// partial contraction before a hole closing crossed itself), then a fan from an opening
/// vertex left a hole where one of its runs could not be triangulated.
const NON_SIMPLE_PIECE_5: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[9.30601025044841,5.9230108674773945,1.404744188642649],"edges":[[-0.5339863633486776,-0.6114297216437645,-0.5839625495254664],[0.021597881625101213,-0.17005578641808797,-0.9851977268624983],[0.12305029901298488,-0.036630686739458046,-0.9917241636169861],[0.17275900372028274,0.981647625943118,-0.08076054181229558],[-0.8043799016668174,0.002119237408197858,-0.5941115068968861]]},"details":["library:parapet"],"assign":[0,0,"library:parapet","library:parapet",0],"params":{"T":0.02623914322658248,"alpha_deg":37.878929483163866,"score_field":"x","cap":"extend"}}"#;

/// Random case 2: eave on edge 1 cut by its joint into a 0.157 m part in face 0 and a 0.025 m
/// part in face 1 (T = 0.087): one detail segment, one plane in 3d (jC, §6.3). Since a
/// corner millimetres off the bisector is moved onto it (`compose::edge::shift_corner`) the
/// segment goes whole to face 0 and face 1 starts with the fascia.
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

/// Random case 1302: three edges, plinth + insulated wall corner, fan cap. No fan closes the
/// 18-vertex opening cleanly, and cutting the best ear first ended on a last ear through face
/// 1's strips; the best clean triangulation (`solution::cap_ears`, by interval recursion)
/// exists and is taken.
const CAP_LAST_EAR_CROSSES_3: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[7.03497415784318,-8.815850064918171,1.9890057101005318],"edges":[[-0.8917359203362193,-0.21969991281278406,-0.39565009375984106],[0.20949859295700232,-0.15490650309607293,-0.9654606749358478],[0.7140215840529212,0.6255747044106079,-0.3143715424591382]]},"details":["library:ridge","library:insulated-wall-corner","library:plinth"],"assign":["library:plinth",1,1],"params":{"T":0.025751458676793904,"alpha_deg":21.594551262859962,"score_field":"x","cap":"fan"}}"#;

/// Random case 299: three edges, eave, extend cap, the faces stopped beyond zero at different
/// s: neither the extension point nor any fan nor the greedy ears clear face 0's strips.
const CAP_EXTEND_AROUND_STRIPS_3: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[-9.763674654997246,-5.305157478282327,2.6332539923096725],"edges":[[0.31491340068790385,0.24590045353068937,-0.9167128869065717],[-0.05533603203358115,0.3199494923922102,-0.9458172370372331],[-0.5186735866967045,-0.1780962025658067,-0.11100200310294414]]},"details":["library:eave"],"assign":["library:eave","library:eave",0],"params":{"T":0.06526055392968881,"alpha_deg":43.26738146451967,"score_field":"xy2","cap":"extend"}}"#;

/// Random case 174: four edges, ridge + eave + parapet, fan cap. Face 3's feature 25 was
/// contracted to T before a hole closing with feature 24, which leans over the notch: on the
/// way feature 26 swept past 24's lower end, so the logged collection crossed itself and the
/// hole-closing polygon cut from it was not simple (no ear). The partial step is now judged
/// as a polyline of its own (`select::simple_before_follow_up`).
const PARTIAL_CROSSES_BEFORE_HOLE_CLOSE_4: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[3.7446674784295126,-1.0318657895321408,5.835316807898799],"edges":[[0.0007666429120275955,-0.2942881352883907,-0.9557164358151048],[0.4431348724850807,0.03428879383620443,-0.895798952558491],[-0.32598413805729365,0.9376761990399297,-0.12040634322606696],[-0.8883867859760403,0.40975220189837047,-0.20705567256802737]]},"details":["library:ridge","library:eave","library:parapet"],"assign":[{"detail":2,"mirror":false},{"detail":0,"mirror":false},{"detail":1,"mirror":true},{"detail":1,"mirror":true}],"params":{"T":0.03910205760682476,"alpha_deg":23.586051748366486,"score_field":"x","cap":"fan"}}"#;

/// Random case 1716: three edges, roof valley + eave, fan cap. The centroid's fan crosses a
/// strip; the fan from an opening vertex crossed nothing but left part of the opening open
/// (a run with no triangulation): three boundary loops. A cap candidate must close its
/// opening (`cap::closes`); the guided triangulation does.
const FAN_LEFT_OPEN_3: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[9.96025098058642,-5.666243921152024,-2.8080177207973005],"edges":[[-0.1712543404796251,0.02403579739987645,-0.9849336177175804],[0.5134209908106057,-0.8055179462632659,-0.29587112809949256],[0.08755925981718758,0.054686478323785835,-0.9946571093139627]]},"details":["library:roof-valley","library:eave"],"assign":[{"detail":1,"mirror":true},{"detail":1,"mirror":false},"library:eave"],"params":{"T":0.004162523653801453,"alpha_deg":9.91269116885675,"score_field":"xy2","cap":"fan"}}"#;

/// Random case 1007: three edges, parapet, fan cap, d = 1.12. Beyond zero face 2's full
/// contraction of feature 15 clipped its first vertex onto the right joint line, on which its
/// last vertex lies too, and past it: the section turned over (first vertex right of the
/// last) with only one end clipped, and its two end strips crossed in 3d.
const TURNED_OVER_ONE_END_3: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[-4.716769669928125,1.2614105071390256,5.420850311459926],"edges":[[0.8573137195086064,-0.4201248992848277,-0.29750337030566865],[0.11771392339800041,0.08999117109011709,-0.9889615874057389],[-0.48488696687326804,-0.780043842896535,-0.395494920973264]]},"details":["library:parapet"],"assign":[0,{"detail":0,"mirror":false},0],"params":{"T":0.04358737318726323,"alpha_deg":11.720194708915631,"score_field":"x+y2","d":1.1163716615384913,"cap":"fan"}}"#;

/// Random case 1264: three edges, parapet, extend cap. Face 1's last feature (0.059 m,
/// T = 0.099) is the part of edge 2's detail segment that the joint cut off; it is buildable
/// with its continuation in face 2 (jC). Face 2 then collapsed to its joints' intersection
/// point, taking the continuation with it, and face 1's part was left a strip thinner than T.
/// Such a step is refused now (`check::keeps_joint_continuations`).
const JC_CONTINUATION_CONTRACTED_AWAY_3: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[1.5562853395112697,-3.981099175885716,-5.575247956950706],"edges":[[0.7256757627737558,0.6039898575482646,-0.3295313934992456],[-0.6196296146757059,0.7775810992987622,-0.10689609267959534],[0.2607976676024628,-0.32163540756413556,-0.9102391120876798]]},"details":["library:parapet"],"assign":[{"detail":0,"mirror":true},{"detail":0,"mirror":true},{"detail":0,"mirror":false}],"params":{"T":0.09890290472923592,"alpha_deg":11.887327742307667,"score_field":"x+y2","cap":"extend"}}"#;

/// Random case 1293: four edges, plinth + eave, extend cap. The opening passed twice through
/// one vertex (two openings touching at a point); capped as one polygon its triangles used an
/// edge there four times. Split at the pinch, each loop is capped on its own
/// (`cap::split_at_pinches`).
const PINCHED_OPENING_4: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[-2.4422058120194645,-7.34120306958348,-3.8787302021601233],"edges":[[0.22840195523621937,-0.7984159560255099,-0.5571036779703966],[0.8283063236722216,0.09067856075605334,-0.5528888068896128],[-0.17004536701187573,0.09549760480105181,-0.9807980325403689],[-0.23573843820929474,-0.3908982269686011,-0.8897336482922553]]},"details":["library:plinth","library:eave","library:eave"],"assign":[0,"library:eave",0,{"detail":0,"mirror":true}],"params":{"T":0.01192454353774891,"alpha_deg":34.71927744585109,"score_field":"xy2","cap":"extend"}}"#;

/// Random case 93: three edges, roof valley, extend cap. A chamfer of exactly T split by the
/// joint into two halves of T/2: one detail segment, one plane in 3d (jC, §6.3), named by
/// the validator with its continuation.
const JC_HALVES_OF_T_3: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[-5.567314326193027,2.5304937312153513,-5.61967086548689],"edges":[[-0.050620844318450486,-0.10970983194056858,-0.9926738048805657],[0.38879624767920257,-0.4136731934308845,-0.8232326322657929],[-0.2647080429761069,0.20610971578485582,-0.9420448168971822]]},"details":["library:roof-valley","library:roof-valley"],"assign":["library:roof-valley",{"detail":1,"mirror":false},"library:roof-valley"],"params":{"T":0.05965464156114712,"alpha_deg":34.34834998254511,"score_field":"x","cap":"extend"}}"#;

/// Random case 960: four edges, roof valley + eave, extend cap. The bisector of edge 0
/// (eave mirrored, θ = 57.5°) cut the roof 3 mm past its corner with the fascia, which runs
/// almost normal to the bisector (no chamfer keeps it ≥ T); face 3's join merged the roof's
/// rest into edge 3's, so face 0's 3 mm part had no continuation the validator could name:
/// Internal. The fascia is moved onto the crossing now (`compose::edge::shift_corner`).
const CORNER_OFF_THE_BISECTOR_4: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[-3.624154531804475,-6.384199242912647,-8.629815792614473],"edges":[[-0.20906935893097817,-0.6615461810002063,-0.7201712668249353],[0.21973373175861075,-0.23268008688361358,-0.9474054381811775],[0.2941132456570751,0.9003386788174639,-0.32076106707997587],[-0.35179090708794847,0.4372761624326745,-0.8276670317575732]]},"details":["library:roof-valley","library:eave"],"assign":[{"detail":1,"mirror":true},1,{"detail":0,"mirror":false},{"detail":1,"mirror":false}],"params":{"T":0.036488483243782184,"alpha_deg":46.20510845401605,"score_field":"x+y2","cap":"extend"}}"#;

/// Random case 1989: four edges, eave + plinth + uniform layer, fan cap: the same as 960 at
/// edge 3 (eave mirrored, θ = 57.8°, a 6 mm part of the roof in face 3, T = 0.054).
const CORNER_OFF_THE_BISECTOR_FAN_4: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[-1.9508286969897508,-0.7779274071899742,-2.6014481061338106],"edges":[[0.2629973693379508,-0.04110595608641912,-0.9639204760225497],[0.085569078925211,0.2962414162918437,-0.9512722827904183],[-0.36645356359151204,0.3601662185677145,-0.8578998080974928],[-0.527066303851703,-0.421788016043604,-0.7377641770010961]]},"details":["library:eave","library:plinth","library:uniform-layer"],"assign":[{"detail":2,"mirror":false},{"detail":1,"mirror":true},{"detail":0,"mirror":false},{"detail":0,"mirror":true}],"params":{"T":0.05417402789910226,"alpha_deg":33.362674453383356,"score_field":"x","cap":"fan"}}"#;

/// Random case 1110: four edges, plinth, fan cap, α = 59.3°. The projection onto face 3
/// sharpened edge 0's 62.8° corner to 58.1°, next to its 0.024 m joint-adjacent part
/// (T = 0.015): too short for rule 2's cut, so no §5.3 rule fired: Internal. It is cut off
/// whole from its joint point now (`compose::repair`, `chamfer_from_joint`).
const SHARP_NEXT_TO_SHORT_JOINT_PART_4: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[8.831417684052955,-9.003093970902933,1.2963972795115275],"edges":[[-0.3126295321962351,-0.43568808106717705,-0.8440608222247755],[0.49416764616793085,0.05424729221101072,-0.8676725008715096],[0.18156518514434627,0.7379254410852895,-0.6500000976481313],[-0.19286950155003244,0.6816129515248766,-0.7058364822573203]]},"details":["library:plinth"],"assign":[0,0,0,"library:plinth"],"params":{"T":0.01524719185429579,"alpha_deg":59.30298765759033,"score_field":"x","cap":"fan"}}"#;

/// Random case 1574: five edges, parapet + ridge, extend cap. Face 0 ran beyond zero to the
/// seam floor (§7.3) while face 1 stopped early (s = 1.35): the opening has a long tongue
/// down face 1's wedge, beside face 0's strip. No fan clears that strip; the best clean
/// triangulation (`solution::cap_ears`) did, but one of its triangles, from the tongue's
/// foot up to the top, crossed its sibling closing face 0's section end, and cutting ears
/// found none: Internal. The search bans one triangle of a fold and asks again.
const CAP_FOLDS_ON_ITSELF_5: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[-5.684065566575967,5.101146184452476,-4.551440956277466],"edges":[[-0.8433569657853468,-0.025749061946280072,-0.5367364474956213],[-0.044767804000439365,-0.16879030565177114,-0.9846347934350888],[0.28982459256878834,-0.1043051780305562,-0.9513790702860505],[0.9184290695665459,0.3056702875104481,-0.2511049969801648],[-0.21885814881593935,0.7069175766924121,-0.6725835639236123]]},"details":["library:parapet","library:ridge"],"assign":[{"detail":0,"mirror":false},{"detail":1,"mirror":true},0,{"detail":0,"mirror":true},1],"params":{"T":0.05887969157610922,"alpha_deg":41.99683985796723,"score_field":"x2+y2","cap":"extend"}}"#;

const ALL: [(&str, &str); 22] = [
    ("cap_folds_on_itself_5", CAP_FOLDS_ON_ITSELF_5),
    ("jc_halves_of_t_3", JC_HALVES_OF_T_3),
    ("corner_off_the_bisector_4", CORNER_OFF_THE_BISECTOR_4),
    (
        "corner_off_the_bisector_fan_4",
        CORNER_OFF_THE_BISECTOR_FAN_4,
    ),
    (
        "sharp_next_to_short_joint_part_4",
        SHARP_NEXT_TO_SHORT_JOINT_PART_4,
    ),
    ("pinched_opening_4", PINCHED_OPENING_4),
    (
        "jc_continuation_contracted_away_3",
        JC_CONTINUATION_CONTRACTED_AWAY_3,
    ),
    ("turned_over_one_end_3", TURNED_OVER_ONE_END_3),
    (
        "partial_crosses_before_hole_close_4",
        PARTIAL_CROSSES_BEFORE_HOLE_CLOSE_4,
    ),
    ("fan_left_open_3", FAN_LEFT_OPEN_3),
    ("cap_last_ear_crosses_3", CAP_LAST_EAR_CROSSES_3),
    ("cap_extend_around_strips_3", CAP_EXTEND_AROUND_STRIPS_3),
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
fn non_simple_piece_5_solves() {
    assert_eq!(solve_kind(NON_SIMPLE_PIECE_5), None, "a validated mesh");
}

#[test]
fn partial_crosses_before_hole_close_4_solves() {
    assert_eq!(
        solve_kind(PARTIAL_CROSSES_BEFORE_HOLE_CLOSE_4),
        None,
        "a validated mesh"
    );
}

#[test]
fn fan_left_open_3_solves() {
    assert_eq!(solve_kind(FAN_LEFT_OPEN_3), None, "a validated mesh");
}

#[test]
fn jc_split_at_joint_3_leaves_no_part_below_t() {
    let config = parse_corner_config(JC_SPLIT_AT_JOINT_3.as_bytes(), "shrunk.json")
        .expect("the literal parses");
    let solved = match solve_config(&config, "shrunk.json") {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    };
    let b = solved.report.buildability.as_ref().expect("a report");
    // no feature of the initial collections is shorter than T any more
    let short: Vec<_> = b
        .violations
        .iter()
        .filter(|v| v.step.is_none() && v.what == "length")
        .collect();
    assert!(short.is_empty(), "{short:?}");
}

#[test]
fn corners_off_the_bisector_and_sharp_next_to_a_short_joint_part_solve() {
    for (name, json) in [
        ("corner_off_the_bisector_4", CORNER_OFF_THE_BISECTOR_4),
        (
            "corner_off_the_bisector_fan_4",
            CORNER_OFF_THE_BISECTOR_FAN_4,
        ),
        (
            "sharp_next_to_short_joint_part_4",
            SHARP_NEXT_TO_SHORT_JOINT_PART_4,
        ),
    ] {
        assert_eq!(solve_kind(json), None, "{name}: a validated mesh");
    }
}

#[test]
fn jc_halves_of_t_3_names_the_continuation() {
    let config = parse_corner_config(JC_HALVES_OF_T_3.as_bytes(), "shrunk.json")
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
    // the T/2 half of face 0 (feature 2) is listed, allowed by jC with face 1's feature 3
    let v = b
        .violations
        .iter()
        .find(|v| v.step.is_none() && v.face == 0 && v.feature == 2)
        .expect("listed");
    assert!(v.value < solved.report.buildability.as_ref().unwrap().t);
    assert!(
        v.allowed_by
            .iter()
            .any(|a| a.starts_with("jC") && a.contains("feature 3 of face 1")),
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
fn caps_triangulated_clear_of_the_strips_solve() {
    for (name, json) in [
        ("cap_last_ear_crosses_3", CAP_LAST_EAR_CROSSES_3),
        ("cap_extend_around_strips_3", CAP_EXTEND_AROUND_STRIPS_3),
    ] {
        assert_eq!(solve_kind(json), None, "{name}: a validated mesh");
    }
}

#[test]
fn cap_folds_on_itself_5_solves() {
    // main before the fold search: Internal, 4 pairs of cap × face 0's strip crossing
    assert_eq!(solve_kind(CAP_FOLDS_ON_ITSELF_5), None, "a validated mesh");
}

#[test]
fn turned_over_one_end_3_solves() {
    assert_eq!(solve_kind(TURNED_OVER_ONE_END_3), None, "a validated mesh");
}

#[test]
fn jc_continuation_contracted_away_3_solves() {
    assert_eq!(
        solve_kind(JC_CONTINUATION_CONTRACTED_AWAY_3),
        None,
        "a validated mesh"
    );
}

#[test]
fn pinched_opening_4_solves() {
    assert_eq!(solve_kind(PINCHED_OPENING_4), None, "a validated mesh");
}

#[test]
fn turned_over_section_3_solves() {
    assert_eq!(solve_kind(TURNED_OVER_SECTION_3), None, "a validated mesh");
}
