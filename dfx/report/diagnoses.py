"""How each row fails (``python -m dfx.diagnose``'s ``evals/diagnose.json`` of a table's runs): per row, NFE
and suite, over the seeds that have the file, so a reader sees *how* a variant fails next to how often."""

from __future__ import annotations

import statistics

from dfx.report.render import markdown_table
from dfx.rundir import has_json, read_json

DIAGNOSE = "evals/diagnose.json"
TEXT = ("Replayed: the run's own evaluation again (`python -m dfx.diagnose`), episodes that end otherwise than "
        "the record counted. Goal picked: share of episodes whose hand commits to one goal (|f| > 0.5 along the "
        "goals' axis), at the median (over seeds) of each run's median step; between: failures that end with "
        "|f| < 0.5, where the demonstrations' mean heads. Chunks: on the validation episodes, in normalized "
        "units, against the demonstrated chunk: MSE, within-chunk jitter as a multiple of the demonstrations', "
        "DF's pass-1 tokens in the exact bin (of 255). Means over seeds.")


def mean(figures: list[dict], key: str) -> float | None:
    """The mean of ``key`` over seeds, None where a seed lacks it (e.g. pass-1 tokens of a non-DF row)."""
    if not figures or any(f.get(key) is None for f in figures):
        return None
    return statistics.fmean(f[key] for f in figures)


def cell(value: float | None, fmt: str) -> str:
    return "—" if value is None else format(value, fmt)


def diagnosis_lines(runs) -> list[str]:
    """A Markdown table of the figures, or nothing when no run of the table has been diagnosed."""
    cells: dict[tuple, list[dict]] = {}
    for run in runs:
        if run.done and has_json(run.path / DIAGNOSE):
            for nfe, figures in read_json(run.path / DIAGNOSE)["by_nfe"].items():
                cells.setdefault((run.row, int(nfe), run.suite), []).append(figures)
    if not cells:
        return []
    rows = []
    for (row, nfe, suite), found in sorted(cells.items()):
        r = [f["rollouts"] for f in found if f.get("rollouts")]
        c = [f["chunks"] for f in found if f.get("chunks")]
        episodes = sum(x["episodes"] for x in r)
        twin = [x for x in r if "picks_a_goal" in x]
        medians = [x["median_pick_step"] for x in twin if x["median_pick_step"] is not None]
        rows.append([
            row, str(nfe), suite, str(len(found)),
            f"{sum(x['successes'] for x in r)}/{episodes}" if r else "—",
            str(sum(x["differs_from_record"] or 0 for x in r)) if r else "—",
            f"{100 * sum(x['picks_a_goal'] for x in twin) / sum(x['episodes'] for x in twin):.0f}%" if twin else "—",
            cell(statistics.median(medians) if medians else None, ".0f"),
            f"{sum(x['failures_between_goals'] for x in twin)}/{sum(x['failures'] for x in twin)}" if twin else "—",
            cell(mean(c, "mse"), ".4f"), cell(mean(c, "jitter_vs_demos"), ".1f"), cell(mean(c, "token_exact"), ".3f"),
        ])
    head = ["row", "NFE", "suite", "seeds", "replayed successes", "differ from record", "goal picked",
            "median pick step", "failures between goals", "chunk MSE", "jitter ×", "pass-1 tokens exact"]
    return ["#### How each row fails (`dfx.diagnose`)", "", *markdown_table(head, rows).splitlines(), "", TEXT]
