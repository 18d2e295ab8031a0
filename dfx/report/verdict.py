"""The paper's direction next to dfx's measured paired Δ: agrees, disagrees, or not separated.

A sweep's ``table.paper`` maps a row (``"variant=d2d"``, ``"model=df_small@2"``) to what the paper
reports for it against the same reference: a Δ in points (``-1.6``) or only a direction (``"+"``,
``"-"``, e.g. read off a figure). A claimed |Δ| below ``NO_EFFECT`` points is a claim of no effect.
"""

from __future__ import annotations

import math

from dfx.report.render import markdown_table
from dfx.report.tables import FULL_SEEDS

NO_EFFECT = 0.5  # points: the paper's +0.1 for the predicted source is "no difference", not "better"


def claimed_sign(claim) -> int:
    """+1, -1, or 0 (no effect) for a number of points or a "+"/"-" string."""
    if isinstance(claim, str):
        text = claim.strip().replace("−", "-")
        if text in ("+", "-"):
            return 1 if text == "+" else -1
        claim = float(text)
    return 0 if abs(float(claim)) < NO_EFFECT else (1 if claim > 0 else -1)


def verdict(claim, paired) -> str:
    """``paired``: a :class:`dfx.eval.paired.Paired` (fractions); None when dfx has no Δ for the row."""
    if paired is None or math.isnan(paired.delta):
        return "not measured"
    lo, hi = paired.ci
    separated = 1 if lo > 0 else -1 if hi < 0 else 0
    sign = claimed_sign(claim)
    if sign == 0:
        return "agrees (no effect)" if separated == 0 else "disagrees (dfx separates it)"
    if separated == 0:
        return "not separated at this power"
    return "agrees" if separated == sign else "disagrees"


def show_claim(claim) -> str:
    if isinstance(claim, str) and claim.strip() in ("+", "-", "−"):
        return {"+": "better", "-": "worse", "−": "worse"}[claim.strip()]
    return f"{float(claim):+.1f}"


def verdict_lines(claims: dict, paired: dict, suites: list[str], key_of, source: str = "") -> list[str]:
    """Markdown table: row | paper Δ | dfx Δ per suite | verdict per suite.

    ``key_of(claim_key) -> (row, nfe) | None`` resolves a claim's row in the table; ``paired`` maps
    (row, nfe, suite) → Paired.
    """
    head = ["row", f"paper Δ{f' ({source})' if source else ''}"]
    for s in suites:
        head += [f"dfx Δ {s} [95% CI]", f"verdict {s}"]
    rows = []
    for name, claim in claims.items():
        key = key_of(name)
        cells = [name, show_claim(claim)]
        for s in suites:
            p = paired.get((*key, s)) if key else None
            if p is None or math.isnan(p.delta):
                cells += ["—", "not measured"]
                continue
            lo, hi = p.ci
            # one seed: the interval holds episode noise only; two: seed-to-seed variance is barely sampled
            provisional = f" ({p.seeds} seed{'s' if p.seeds > 1 else ''}, provisional)" if p.seeds < FULL_SEEDS else ""
            cells += [f"{100 * p.delta:+.1f} [{100 * lo:+.1f}, {100 * hi:+.1f}]", verdict(claim, p) + provisional]
        rows.append(cells)
    return markdown_table(head, rows).splitlines()
