"""Where a table's reference row stands against every other row (``table.standing: true`` of a sweep).

Per suite and reference, the rows the reference is above, not separated from, and below, read off each
row's paired Δ and its 95% interval: the table's reading, computed from the records, so it changes when
they do and never says more than the intervals. With per-row references (``table.delta_vs`` a mapping,
e.g. each chunk length's rows against the baseline at NFE 10 with the same chunk length), one line per
reference. Rows on fewer than ``FULL_SEEDS`` seeds are marked (n=k). ``table.standing_vs`` (a mapping like
``delta_vs``) adds readings against other references that the table's Δ columns do not show, e.g. DF@2 of
each chunk length against the other rows of that chunk length, with their own Holm line.

    table:
      delta_vs: model=df_small@2
      standing: true
"""

from __future__ import annotations

import math

from dfx.eval.paired import holm
from dfx.report.protocol import FULL_SEEDS

GROUPS = ("above", "not separated from", "below")


def side(paired) -> str:
    """The reference's side of one row: ``above`` when the row's Δ interval lies wholly under 0."""
    lo, hi = paired.ci
    return "above" if hi < 0 else "below" if lo > 0 else "not separated from"


def survives_holm(paired: dict, alpha: float = 0.05) -> dict:
    """(row, nfe, suite) → whether that Δ stays separated under Holm's correction over every comparison in
    ``paired`` (the family its Holm line counts)."""
    adjusted = holm({k: p.p_value for k, p in paired.items() if not math.isnan(p.p_value)})
    return {k: p < alpha for k, p in adjusted.items()}


def holm_status(paired, held: bool) -> str:
    """What Holm says of one separated Δ: ``holds`` / ``lost`` (``held``: it stays separated under the table's
    correction), or ``untested`` where the Δ has no t-test p-value (one seed; seeds agreeing exactly)."""
    if paired.seeds < 2:
        return "untested (1 seed)"
    if math.isnan(paired.p_value):
        return "untested (seeds agree exactly)"
    return "holds" if held else "lost"


def standing_lines(paired: dict, refs: dict, suites: list[str]) -> list[str]:
    """One Markdown bullet per suite and reference; ``paired`` maps (row, nfe, suite) → Paired (fractions),
    ``refs`` (row, nfe) → the (row, nfe) that row's Δ is taken against. Every row the reference is above or
    below says whether that separation holds under Holm over ``paired``."""
    holds = survives_holm(paired)
    lines = []
    for suite in suites:
        for ref in dict.fromkeys(refs.values()):  # in the order the table names them
            groups = {word: [] for word in GROUPS}
            measured = [(key, p) for key, p in paired.items() if key[2] == suite and refs.get(key[:2]) == ref
                        and not (math.isnan(p.delta) or math.isnan(p.ci[0]))]
            for (row, nfe, _), p in sorted(measured, key=lambda kv: kv[1].delta):
                seeds = "" if p.seeds == FULL_SEEDS else f", n={p.seeds}"
                word = side(p)
                holm = "" if word == GROUPS[1] else "; Holm: " + holm_status(p, holds.get((row, nfe, suite), False))
                groups[word].append(
                    f"{row}@{nfe} ({100 * p.delta:+.1f} [{100 * p.ci[0]:+.1f}, {100 * p.ci[1]:+.1f}]{seeds}{holm})")
            parts = [f"**{word}** {', '.join(items)}" for word, items in groups.items() if items]
            if parts:
                lines.append(f"- {suite}: {ref[0]}@{ref[1]} is " + "; ".join(parts) + ".")
    return lines


STANDING_TEXT = ("Above / below: the row's paired Δ against the reference has a 95% interval wholly under / over "
                 "0; not separated: the interval contains 0. Holm: holds / lost: whether that separation stays "
                 "under Holm's correction over the comparisons its Holm line counts. Rows in order of Δ; (n=k): "
                 "on k seeds, provisional.")
ACROSS_TEXT = ("Across a knob's settings (`table.across`): each row against the same row at another setting of the "
               "knob, paired by training seed and evaluation episode: a difference between settings is this Δ, "
               "never two cells side by side.")
