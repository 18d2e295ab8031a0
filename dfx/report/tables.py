"""The sweep table's text: which columns, how a cell reads, and the footnotes (Markdown and LaTeX)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from dfx.eval.paired import lopsided
from dfx.report.cells import LATENCY_COLUMNS
from dfx.report.protocol import EQUIVALENCE_MARGIN, FULL_SEEDS, NO_EFFECT  # noqa: F401 - FULL_SEEDS re-exported
from dfx.report.render import latex_table, markdown_table


def fmt_cell(cell) -> str:
    if cell is None:
        return "—"
    mean, lo, hi, n = cell
    half = (hi - lo) / 2 * 100 if not math.isnan(lo) else math.nan
    text = f"{100 * mean:.1f}" + (f" ± {half:.1f}" if not math.isnan(half) else "")
    return text + ("" if n == FULL_SEEDS else f" (n={int(n)})")  # 5 seeds where a verdict hinges: marked too


def best_index(table: pd.DataFrame, column: str) -> int | None:
    values = [c[0] if isinstance(c, tuple) else c for c in table[column]]
    values = [v if v is not None and not (isinstance(v, float) and math.isnan(v)) else -1 for v in values]
    return int(np.argmax(values)) if values and max(values) >= 0 else None


def columns(suites, table) -> list[tuple[str, str]]:
    cols = [
        ("row", "run"),
        ("method", "method"),
        ("params_total", "params"),
        ("params_per_path", "per path"),
        ("nfe", "NFE"),
    ]
    for s in suites:
        cols.append((s, s))
        if f"delta:{s}" in table:
            cols += [(f"delta:{s}", f"Δ {s} [95% CI]"), (f"p_imp:{s}", f"P(>ref) {s}")]
    cols.append(("average", "avg"))

    # under latency: what each call cost in control steps against the chunk it had, and how long the robot held
    charged = [(key, label) for key, label in LATENCY_COLUMNS if key in table]
    bench = [("batch1_ms", "batch-1 call ms")] if "batch1_ms" in table else []
    return cols + [("policy_call_ms", "policy call ms")] + bench + charged


def render(value, key) -> str:
    if isinstance(value, str):
        return value
    if key.startswith("delta:"):
        if value is None or math.isnan(value.delta):
            return "—"
        lo, hi = value.ci

        mark = " ‡" if lopsided(value.per_seed) else ""  # one seed apart from the rest (dfx.coverage)
        return f"{100 * value.delta:+.1f} [{100 * lo:+.1f}, {100 * hi:+.1f}]{mark}"
    if key.startswith("p_imp:"):
        return "—" if value is None or math.isnan(value) else f"{value:.2f}"
    if key == "average":
        return "—" if value is None or math.isnan(value) else f"{100 * value:.1f}"
    if key in ("params_total", "params_per_path"):
        return f"{value / 1e6:.2f}M"
    if key in ("policy_call_ms", "latency_steps_mean", "chunk_steps_mean", "batch1_ms"):
        return "—" if value is None or math.isnan(value) else f"{value:.1f}"
    if key == "horizon":
        return "—" if value is None or math.isnan(value) else f"{value:.0f}"
    if key == "held_share":
        return "—" if value is None or math.isnan(value) else f"{100 * value:.1f}"
    if isinstance(value, tuple) or value is None:
        return fmt_cell(value)
    return str(value)


def count_range(counts) -> str:
    """"3", or "2-3" when the table's rows were measured on different counts (a row still short of seeds)."""
    counts = set(counts)
    return str(max(counts)) if len(counts) == 1 else f"{min(counts)}-{max(counts)}"


def power_lines(paired: dict) -> list[str]:
    """The smallest Δ this table detects with 80% power, per suite (from the measured variance)."""
    lines = []
    for suite in sorted({k[2] for k in paired}):
        # only rows with a measured interval: a row with no common seed has none and counts 0 seeds
        measured = [p for (row, nfe, s), p in paired.items() if s == suite and not math.isnan(p.mde80)]
        if measured:
            mdes = [p.mde80 for p in measured]
            seeds = count_range(p.seeds for p in measured)
            pairs = count_range(p.episodes for p in measured)
            span = f"{100 * min(mdes):.1f}" + (f"-{100 * max(mdes):.1f}" if max(mdes) - min(mdes) >= 5e-4 else "")
            plural = "s" if seeds != "1" else ""
            lines.append(f"- {suite}: {span} points ({seeds} seed{plural} × {pairs} paired episodes)")
    return lines


def per_seed_lines(paired: dict) -> list[str]:
    """Each row's per-seed paired Δ (what its interval is made of), per suite, seeds in order."""
    lines = []
    for (row, nfe, suite), p in sorted(paired.items(), key=lambda kv: (kv[0][2], kv[0][0], -kv[0][1])):
        if len(p.per_seed) > 1:
            values = " / ".join(f"{100 * d:+.1f}" for d in p.per_seed)
            lines.append(f"- {suite}, {row}@{nfe}: {values}")
    return lines


def reference_text(refs: dict) -> str:
    """"the reference row (X at NFE n)", or each row's own reference when they differ."""
    named = lambda key: f"{key[0]} at NFE {key[1]}"  # noqa: E731
    targets = sorted(set(refs.values()))
    if len(targets) == 1:
        return f"the reference row ({named(targets[0])})"
    rows_of = {ref: sorted({row for (row, _), r in refs.items() if r == ref}) for ref in targets}
    return "each row's reference (" + "; ".join(f"{named(ref)} for {', '.join(rows)}"
                                              for ref, rows in rows_of.items()) + ")"


def text_rows(table, suites) -> tuple[list[str], list[list[str]], set[tuple[int, int]]]:
    """Header, cell texts and the bold cells (each success column's best) of the pivoted table."""
    cols = columns(suites, table)
    best = {k: best_index(table, k) for k, _ in cols if k in [*suites, "average"]}
    rows, bold = [], set()
    for i, (_, line) in enumerate(table.iterrows()):
        rows.append([render(line[k], k) for k, _ in cols])
        bold |= {(i, j) for j, (k, _) in enumerate(cols) if best.get(k) == i}
    return [h for _, h in cols], rows, bold


def to_markdown(table, suites, title, problems, paired=None, refs=None, verdicts=None, reference=None,
                notes=None, family=None, qualified=None, standing=None) -> str:
    """``reference``: what Δ is taken against, when it is not a reference row (``refs``); ``notes``: lines
    about the runs in the table (e.g. trained in different package environments); ``qualified``: the lines
    of a candidate suite's rule (``dfx.report.qualify``); ``standing``: where the reference row stands
    against each row (``dfx.report.standing``)."""
    lines = [f"### {title}", "", markdown_table(*text_rows(table, suites))]
    lines += [
        "",
        "Success rate in %, mean over seeds ± half-width of the 95% Student-t interval across seeds; "
        f"(n=k) marks cells with other than {FULL_SEEDS} seeds (one seed: no interval). Policy call: ms per batched "
        "call during evaluation (median over the row's runs of each run's mean)."
        + (" Batch-1 call: the median whole-chunk call (encoder + expert) at batch 1, every row timed interleaved "
           "in one process by `python -m dfx.bench mode=calls`." if "batch1_ms" in table else ""),
    ]
    if paired:
        lines += [
            "",
            f"Δ: paired difference to {reference or reference_text(refs)} of the same suite, in points (same seed "
            "index, same evaluation seeds, episode by episode), with the 95% Student-t interval over the per-seed "
            "paired Δ (its coverage measured by `python -m dfx.coverage`; one seed: the episode bootstrap of that "
            "seed, provisional). P(>ref): rliable's probability of improvement over per-seed task success rates, "
            "on the seeds and episodes the Δ pairs. ‡: one seed's Δ lies apart from the others (the rule and what "
            "it means for the interval's coverage: RESULTS.md, Statistics). "
            "Smallest Δ detectable with 80% power ((t₀.₉₇₅ + t₀.₈) × the standard error of the per-seed Δ):",
            *power_lines(paired),
        ]
        seeds = per_seed_lines(paired)
        if seeds:
            lines += ["", "Per-seed paired Δ (points; the seeds both rows share, in order):", *seeds]
    if verdicts:
        lines += ["", "#### Paper vs dfx", "", *verdicts, "",
                  "Verdict: agrees / disagrees where dfx's 95% interval excludes 0 on the paper's side / the other "
                  "side, not separated where it contains 0; then whether the paper's number lies inside the interval "
                  "(same size) or outside it (larger / smaller here, or for not separated: paper's value excluded). "
                  f"A paper Δ under {NO_EFFECT:g} points is a claim of no effect: it agrees only when the whole "
                  f"interval lies within ±{EQUIVALENCE_MARGIN:g} points, and is inconclusive when the interval is "
                  "wider and contains 0."]
    if qualified:
        lines += ["", "#### Does the suite qualify?", "", *qualified]
    if standing:
        lines += ["", "#### Readings", "",
                  *standing]
    if family:
        lines += ["", family]
    if problems:
        lines += ["", "**Not in the table** (missing or unfinished runs):", *[f"- {p}" for p in problems]]
    if notes:
        lines += ["", "**Note:**", *[f"- {n}" for n in notes]]
    return "\n".join(lines) + "\n"


def to_latex(table, suites, title) -> str:
    header, rows, bold = text_rows(table, suites)
    return latex_table(header, rows, title, bold)


def to_task_markdown(cells: dict, suites: list[str], title: str) -> str:
    """One table per suite: each row's success per task (mean over seeds), to see where rows differ."""
    lines = [f"### {title}: per task", ""]
    for suite in suites:
        keys = sorted((k for k in cells if k[2] == suite), key=lambda k: (k[0], -k[1]))
        tasks = list(dict.fromkeys(t for k in keys for t in cells[k].tasks))
        if not tasks:
            continue
        header = ["run", "NFE", "seeds", *tasks, "mean"]
        means = [[np.mean(cells[k].tasks[t]) if t in cells[k].tasks else math.nan for t in tasks] for k in keys]
        rows = [[k[0], str(k[1]), str(len(cells[k].values)),
                 *("—" if math.isnan(m) else f"{100 * m:.1f}" for m in row), f"{100 * cells[k].mean():.1f}"]
                for k, row in zip(keys, means)]
        bold = {(int(i), j + 3) for j, col in enumerate(np.array(means).T) if not np.isnan(col).all()
                for i in np.flatnonzero(col == np.nanmax(col))}  # every tie: many tasks sit at 100
        lines += [f"#### {suite}", "", markdown_table(header, rows, bold), ""]
    lines.append("Success rate in % per task, mean over the row's seeds (each column's best in bold, ties included).")
    return "\n".join(lines) + "\n"


def training_metrics_markdown(runs: list, title: str) -> str:
    """Runs without closed-loop evaluation (a suite with no simulator): each row's final training and
    validation metrics, mean over seeds."""
    by_row: dict[tuple[str, str], list[dict]] = {}
    for run in runs:
        by_row.setdefault((run.row, run.suite), []).append(run.metrics.get("final") or {})
    keys = sorted({k for finals in by_row.values() for f in finals for k in f})
    header = ["run", "suite", "seeds", *keys]
    rows = [[row, suite, str(len(finals)),
             *[f"{np.mean([f[k] for f in finals if k in f]):.4f}" if any(k in f for f in finals) else "—"
               for k in keys]]
            for (row, suite), finals in sorted(by_row.items())]
    return (f"### {title}\n\nThis suite has no closed-loop evaluation (no simulator): final training and "
            "validation metrics, mean over seeds.\n\n" + markdown_table(header, rows) + "\n")
