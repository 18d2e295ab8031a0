"""Whether a candidate suite poses the question it is built for (``table.qualify`` of a sweep).

Issue 33's rule for the suite where the conditional mean fails: every listed row (regression, FM@1) scores
at least ``below`` points under the table's reference row (FM@10), with a paired 95% interval that excludes
0, at ``FULL_SEEDS`` training seeds. Fewer seeds give "meets it so far" (a pilot picks what to run at 3),
never "qualifies".

    table:
      delta_vs: model=fm_small@10
      qualify: {below: 15, rows: [model=regression@1, model=fm_small@1]}
"""

from __future__ import annotations

import math

from dfx.errors import ConfigError
from dfx.report.protocol import FULL_SEEDS
from dfx.report.render import markdown_table


def check_spec(spec: dict) -> tuple[float, list[str]]:
    if not isinstance(spec, dict) or not isinstance(spec.get("rows"), list) or not spec["rows"] or "below" not in spec:
        raise ConfigError(f"table.qualify must be {{below: <points>, rows: [<row>@<nfe>, ...]}}, got {spec!r}")
    below = float(spec["below"])
    if below <= 0:
        raise ConfigError(f"table.qualify.below is the gap in points under the reference row (> 0), got {below:g}")
    return below, [str(r) for r in spec["rows"]]


def shortfall(name: str, paired, below: float) -> str | None:
    """Why one row misses the rule (None: it meets it)."""
    if paired is None or math.isnan(paired.delta):
        return f"{name} not measured"
    delta, hi = 100 * paired.delta, 100 * paired.ci[1]
    if delta > -below:
        return f"{name} only {delta:+.1f} (needs ≤ {-below:+.0f})"
    if not hi < 0:
        return f"{name}'s interval reaches {hi:+.1f} (needs to exclude 0)"
    return None


def qualify_lines(spec: dict, paired: dict, suites: list[str], key_of) -> list[str]:
    """Markdown table: suite | Δ of each listed row [95% CI] | seeds | verdict.

    ``key_of(row_name) -> (row, nfe) | None`` resolves a listed row; ``paired`` maps (row, nfe, suite) → Paired."""
    below, names = check_spec(spec)
    head = ["suite", *[f"Δ {n} [95% CI]" for n in names], "seeds", "verdict"]
    rows = []
    for suite in suites:
        found = {n: paired.get((*key, suite)) if (key := key_of(n)) else None for n in names}
        cells = [suite]
        for p in found.values():
            cells.append("—" if p is None or math.isnan(p.delta)
                         else f"{100 * p.delta:+.1f} [{100 * p.ci[0]:+.1f}, {100 * p.ci[1]:+.1f}]")
        seeds = min((p.seeds for p in found.values() if p is not None), default=0)
        misses = [m for n, p in found.items() if (m := shortfall(n, p, below))]
        if misses:
            word = "does not qualify" if seeds >= FULL_SEEDS else f"does not meet it ({seeds} seed{'s' * (seeds != 1)})"
            cells += [str(seeds), f"{word}: " + "; ".join(misses)]
        else:
            cells += [str(seeds), "qualifies" if seeds >= FULL_SEEDS
                      else f"meets it so far ({seeds} seed{'s' * (seeds != 1)}; qualifies at {FULL_SEEDS})"]
        rows.append(cells)
    return markdown_table(head, rows).splitlines()


def rule_text(spec: dict, reference: str) -> str:
    below, names = check_spec(spec)
    return (f"Qualifies: {', '.join(names)} each at least {below:g} points below {reference} with a paired 95% "
            f"interval that excludes 0, at {FULL_SEEDS} seeds.")
