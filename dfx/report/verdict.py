"""The paper's number next to dfx's measured paired Δ: direction, size, and a family-wise line.

A sweep's ``table.paper`` maps a row (``"variant=d2d"``, ``"model=df_small@2"``) to what the paper
reports for it against the same reference: a Δ in points (``-1.6``) or only a direction (``"+"``,
``"-"``, e.g. read off a figure). A claimed |Δ| below ``NO_EFFECT`` points is a claim of no effect.

The rule (``verdict``), on dfx's 95% interval [lo, hi] of Δ:
- a directional claim **agrees** only when the interval excludes 0 on the paper's side, **disagrees**
  when it excludes 0 on the other side, else it is **not separated**; "agrees" says too whether the
  paper's number lies inside the interval (**same size**), or the whole interval beyond it, away from
  0 (**larger here**), or between it and 0 (**smaller here**); a "not separated" says whether the
  interval excludes the paper's number;
- a claim of no effect **agrees** only when the whole interval lies within ±``EQUIVALENCE_MARGIN``
  points (equivalence, not the mere absence of separation), **disagrees** when the interval excludes 0,
  and is **inconclusive** otherwise;
- per table, Holm's step-down correction over its rows' t-test p-values says which separations hold
  at a family-wise 5% (``holm_line``).
"""

from __future__ import annotations

import math

from dfx.eval.paired import holm
from dfx.report.protocol import EQUIVALENCE_MARGIN, FULL_SEEDS, NO_EFFECT
from dfx.report.render import markdown_table


def claimed_sign(claim) -> int:
    """+1, -1, or 0 (no effect) for a number of points or a "+"/"-" string."""
    value = claimed_value(claim)
    if value is None:
        return 1 if str(claim).strip() == "+" else -1
    return 0 if abs(value) < NO_EFFECT else (1 if value > 0 else -1)


def claimed_value(claim) -> float | None:
    """The paper's Δ in points, None for a direction only ("+" / "-")."""
    if isinstance(claim, str):
        text = claim.strip().replace("−", "-")
        if text in ("+", "-"):
            return None
        return float(text)
    return float(claim)


def size_word(value: float | None, lo: float, hi: float) -> str:
    """Where the paper's number (points) lies against dfx's interval (fractions), read along the paper's
    direction: "larger here" when the whole interval lies beyond the paper's number, away from 0."""
    if value is None:
        return ""
    if 100 * lo <= value <= 100 * hi:
        return "same size"
    beyond = 100 * lo > value if value >= 0 else 100 * hi < value
    return "larger here" if beyond else "smaller here"


def verdict(claim, paired) -> str:
    """``paired``: a :class:`dfx.eval.paired.Paired` (fractions); None when dfx has no Δ for the row."""
    if paired is None or math.isnan(paired.delta) or math.isnan(paired.ci[0]):
        return "not measured"
    lo, hi = paired.ci
    separated = 1 if lo > 0 else -1 if hi < 0 else 0
    sign = claimed_sign(claim)
    if sign == 0:
        if separated:
            return "disagrees (dfx separates it)"
        inside = -EQUIVALENCE_MARGIN <= 100 * lo and 100 * hi <= EQUIVALENCE_MARGIN
        return f"agrees (no effect, within ±{EQUIVALENCE_MARGIN:g})" if inside else (
            f"inconclusive (wider than ±{EQUIVALENCE_MARGIN:g})")
    size = size_word(claimed_value(claim), lo, hi)
    if separated == 0:
        if size and size != "same size":
            return "not separated; paper's value excluded"
        return "not separated" + ("; paper's value inside" if size else "")
    if separated != sign:
        return "disagrees"  # the interval lies on the other side of 0, so the paper's number is outside it
    return f"agrees, {size}" if size else "agrees"


def holm_line(paired: dict, keys: list, family: str = "this table", alpha: float = 0.05) -> str:
    """One line: which of the table's compared rows stay separated under Holm's correction."""
    pvals = {k: paired[k].p_value for k in keys if k in paired and not math.isnan(paired[k].p_value)}
    if not pvals:
        return ""
    adjusted = holm(pvals)
    raw = sorted(k for k, p in pvals.items() if p < alpha)
    kept = sorted(k for k, p in adjusted.items() if p < alpha)
    name = lambda k: f"{k[0]}@{k[1]} {k[2]}"  # noqa: E731
    lost = [name(k) for k in raw if k not in kept]
    return (f"Family-wise (Holm over the {len(pvals)} comparisons of {family}, 5%): {len(kept)} of the "
            f"{len(raw)} separated at 5% each stay separated"
            + (f"; no longer separated: {', '.join(lost)}" if lost else "") + ".")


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
