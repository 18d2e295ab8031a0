"""Does a gap narrow with a knob? ``table.gap_across`` (the scaling table: DF@2 − FM@10 at each scale).

Each named gap is a paired Δ between two cells of one setting (same seed, same evaluation episodes); a
difference between two settings' gaps is then, seed by seed, the one gap minus the other (a paired Δ of the
Δ, over the seeds all four cells share), with the Student-t interval over seeds the tables use:

    table:
      gap_across: {tiny: [model=df_tiny@2, model=fm_tiny@10], small: [model=df_small@2, model=fm_small@10]}

reads "small's gap minus tiny's" per suite, in the order the settings are named.
"""

from __future__ import annotations

import math

import numpy as np

from dfx.eval.paired import per_seed_deltas, t_interval
from dfx.report.cells import row_key


def gap_lines(spec: dict, cells: dict, frame, suites: list[str]) -> list[str]:
    """One bullet per suite and pair of consecutive settings of ``table.gap_across``."""
    gaps = {}
    for name, (row, ref) in spec.items():
        a, b = row_key(row, frame), row_key(ref, frame)
        for suite in suites:
            x, y = cells.get((*a, suite)) if a else None, cells.get((*b, suite)) if b else None
            if x is not None and y is not None and x.episodes and y.episodes:
                gaps[(name, suite)] = per_seed_deltas(x.episodes, y.episodes)
    lines, names = [], list(spec)
    for suite in suites:
        for first, second in zip(names, names[1:]):
            g1, g2 = gaps.get((first, suite)), gaps.get((second, suite))
            if not g1 or not g2:
                continue
            seeds = sorted(set(g1) & set(g2), key=str)
            diff = [g2[s] - g1[s] for s in seeds]
            mean, (lo, hi), *_ = t_interval(diff)
            g1m, g2m = np.mean([g1[s] for s in seeds]), np.mean([g2[s] for s in seeds])
            if math.isnan(lo):
                verdict = "no interval before a second seed"
            elif lo == hi:  # zero spread: a t interval of zero width would claim a certainty 50 episodes lack
                verdict, lo = "the seeds agree exactly, so no t interval: not separated", math.nan
            else:
                verdict = "wider" if lo > 0 else "narrower" if hi < 0 else "not separated"
            interval = "" if math.isnan(lo) else f" [{100 * lo:+.1f}, {100 * hi:+.1f}]"
            n = f"{len(seeds)} seed{'s' * (len(seeds) != 1)}"
            lines.append(f"- {suite}: the gap at {second} ({100 * g2m:+.1f}) minus the gap at {first} "
                         f"({100 * g1m:+.1f}): {100 * mean:+.1f}{interval} over {n}, {verdict}.")
    return lines


GAP_TEXT = ("Each gap is the first row's paired Δ against the second (`table.gap_across`); a difference of gaps is "
            "taken seed by seed over the seeds all four cells share, with the Student-t interval over those "
            "seeds: wider / narrower where it excludes 0 (a signed gap: wider means more positive).")
