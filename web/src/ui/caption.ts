// The line of text that says what a step did and why (from the step log, §8, §9.3).

import type { Procedure, Step, StepLog } from "../state/types";
import { figure } from "../views/collection";

const PROCEDURE_WORDS: Record<Procedure, string> = {
  full_horizontal: "full contraction of a horizontal feature",
  full_slanted: "full contraction of a slanted feature",
  side_effect: "elimination as a side effect",
  partial_to_t: "partial contraction to T",
  reach_limited: "partial contraction until the feature in its reach is T (then hole closing)",
  hole_closing: "hole closing",
  hbp_contraction: "contraction of a hole building potential (HBP)",
  ilp_shape_extraction: "shape extraction at an integrity loss potential (ILP)",
  ofp_limited: "contraction limited by an overflow potential (OFP)",
  joint_limited: "contraction limited beyond the top where an end feature clipped by the other joint is T",
  overflow_limited: "contraction limited where a vertex would cross a joint (no OFP at it)",
  overlap_limited: "contraction limited by partial overlapping beyond the top (§7.3)",
  seam_stop_limited:
    "contraction limited where the joint point meets the neighbour's stop on the seam (no arris shorter than T)",
  parent_child: "parent–child procedure",
  merge: "merge of collinear features",
  beyond_zero: "contraction beyond base line length zero",
  final_partial: "final partial contraction",
  cap: "the cap closes the corner",
};

export function procedureWords(p: Procedure | string): string {
  return PROCEDURE_WORDS[p as Procedure] ?? String(p);
}

/** Caption for position k of the log (k steps applied). */
export function stepCaption(log: StepLog, k: number): string {
  const n = log.steps.length;
  if (n === 0) return "No contraction steps: the feature collections are shown as composed.";
  if (k === 0) {
    const next = log.steps[0]!;
    return `Start: the feature collections as composed (${n} steps follow). Next: face F${next.face}, ${procedureWords(next.procedure)}.`;
  }
  const s: Step = log.steps[k - 1]!;
  const ids = s.chosen.length
    ? ` of feature${s.chosen.length > 1 ? "s" : ""} ${s.chosen.map((i) => `#${i}`).join(", ")}`
    : "";
  const numbers = `δa = ${figure(s.delta_a)}, score ${figure(s.score)}, contraction length ${figure(s.contraction_length)}, limit ${figure(s.limit, true)}`;
  const why = s.reason ? ` — ${s.reason}` : "";
  const allowed = s.allowances?.length ? ` Allowed by: ${s.allowances.join("; ")}.` : "";
  const following = log.steps[k];
  const next = following
    ? ` Next: face F${following.face}, ${procedureWords(following.procedure)}${following.chosen.length ? ` of ${following.chosen.map((i) => `#${i}`).join(", ")}` : ""} (framed orange in the 2d view).`
    : "";
  return `Step ${k}/${n}, face F${s.face}: ${procedureWords(s.procedure)}${ids}${why} (${numbers}).${allowed}${next}`;
}
