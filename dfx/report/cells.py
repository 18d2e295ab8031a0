"""Cells of a table: per-seed successes → mean and 95% interval; paired Δ against a reference row.

Every cell is the mean over seeds with a Student-t interval across seeds (one seed: no interval).
Where the sweep names a reference (``table.delta_vs``), every row also gets its paired Δ against it
per suite (``dfx.eval.paired``), from the per-episode records in each run's ``results.json``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from dfx.eval.paired import paired_delta
from dfx.report.runs import Run, episode_records, evaluations, extra_eval_file
from dfx.rundir import RunDir


@dataclass
class Cell:
    values: list[float] = field(default_factory=list)
    episodes: dict = field(default_factory=dict)  # seed → task → evaluation seed → success
    tasks: dict = field(default_factory=dict)  # task → per-seed success (the per-task table)

    def mean(self) -> float:
        return float(np.mean(self.values)) if self.values else math.nan

    def ci(self) -> tuple[float, float]:
        """Student-t 95% interval across seeds; none for one seed (one kind of interval per column)."""
        n = len(self.values)
        if n < 2:
            return (math.nan, math.nan)
        from scipy import stats

        half = stats.t.ppf(0.975, n - 1) * np.std(self.values, ddof=1) / math.sqrt(n)
        return (self.mean() - half, self.mean() + half)


def collect(runs: list[Run], eval_file: str | None = None, extra_evals: dict | None = None,
            ) -> tuple[pd.DataFrame, list[str], dict]:
    """Tidy frame: one line per (row, nfe, suite) with the per-seed successes aggregated. ``extra_evals``:
    ``table.extra_eval``, more NFE settings for some rows' training evaluations."""
    cells: dict[tuple, Cell] = {}
    info: dict[tuple, dict] = {}
    call_ms: dict[tuple, list[float]] = {}
    charged: dict[tuple, dict[str, list[float]]] = {}  # latency charged: delay, held share, steps run per chunk
    for run in runs:
        if not run.done:
            continue
        m = run.metrics
        extra = extra_eval_file(extra_evals, run)
        details = episode_records(run, eval_file, extra)
        horizon = None  # read from the run's config once, if an evaluation charged latency
        for nfe, ev in evaluations(run, eval_file, extra).items():
            key = (run.row, int(nfe), run.suite)
            cell = cells.setdefault(key, Cell())
            cell.values.append(ev["success"])
            for task, result in (ev.get("tasks") or {}).items():
                cell.tasks.setdefault(task, []).append(result["success"])
            if details.get(str(nfe)) and all(details[str(nfe)].values()):
                cell.episodes[run.seed] = details[str(nfe)]
            params = m["params"]
            info[(run.row, int(nfe))] = {
                "method": m["method"],
                "model": m["model"],
                "params_total": params["total"],
                "params_per_path": params.get("continuous_path", params.get("path")),
            }
            call_ms.setdefault((run.row, int(nfe)), []).append(ev["policy_call_ms"])
            if "latency" in ev:  # an evaluation with latency charged (dfx.eval.records)
                got = charged.setdefault((run.row, int(nfe)), {})
                for key in ("latency_steps_mean", "held_share", "chunk_steps_mean"):
                    got.setdefault(key, []).append(float(ev.get(key, math.nan)))
                horizon = chunk_length(run) if horizon is None else horizon
                got.setdefault("horizon", []).append(float(horizon))
    records = []
    for (row, nfe, suite), cell in sorted(cells.items(), key=lambda kv: (kv[0][0], -kv[0][1], kv[0][2])):
        lo, hi = cell.ci()
        records.append(
            {
                "row": row,
                "nfe": nfe,
                "suite": suite,
                **info[(row, nfe)],
                # median over the row's runs (every seed and suite): the machine's load varies between runs
                "policy_call_ms": float(np.median(call_ms[(row, nfe)])),
                **{key: float(np.mean(v)) for key, v in charged.get((row, nfe), {}).items()},
                "success": cell.mean(),
                "ci_low": lo,
                "ci_high": hi,
                "seeds": len(cell.values),
            }
        )
    suites = sorted({r["suite"] for r in records})
    return pd.DataFrame.from_records(records), suites, cells


def chunk_length(run: Run) -> int:
    """The run's H (``data.horizon`` of its config.yaml; 8, the default, for records without one)."""
    import yaml

    path = RunDir(run.path).config_path
    config = yaml.safe_load(path.read_text()) if path.is_file() else {}
    return int(((config or {}).get("data") or {}).get("horizon", 8))


LATENCY_COLUMNS = (("latency_steps_mean", "delay (steps)"), ("horizon", "H"), ("regime", "k vs H"),
                   ("held_share", "held %"), ("chunk_steps_mean", "steps run per chunk"))


def row_key(name: str, frame: pd.DataFrame) -> tuple[str, int] | None:
    """``"row"`` or ``"row@nfe"`` → (row, nfe) of the table; without @nfe the row's largest NFE."""
    row, _, nfe = str(name).partition("@")
    hit = frame[frame["row"] == row]
    if not len(hit):
        return None
    return row, int(nfe) if nfe else int(hit["nfe"].max())


def reference_pairs(delta_vs) -> list[tuple[str | None, str]]:
    """``table.delta_vs`` (or ``standing_vs``, ``across``) as (row or None for every row, reference name) pairs."""
    if not delta_vs:
        return []
    return list(delta_vs.items()) if isinstance(delta_vs, dict) else [(None, delta_vs)]


def reference_keys(delta_vs, frame: pd.DataFrame) -> dict[tuple[str, int], tuple[str, int]]:
    """(row, nfe) → the (row, nfe) its Δ is taken against. ``delta_vs`` is one reference for every row
    (``"model=fm_small@10"``) or one per row (``{model=df_tiny: model=fm_tiny@10, ...}``: DF of each
    scale against the baseline of that scale); rows without a reference get no Δ."""
    keys = [tuple(k) for k in frame[["row", "nfe"]].drop_duplicates().itertuples(index=False)]
    out = {}
    for row, ref_name in reference_pairs(delta_vs):
        ref = row_key(ref_name, frame)
        if ref is None:
            continue
        name, _, nfe = str(row).partition("@") if row is not None else (None, "", "")
        for key in keys:  # a row named with @nfe (``alpha=0.7@2``) is that NFE's only
            if key != ref and (row is None or (key[0] == name and (not nfe or key[1] == int(nfe)))):
                out[key] = ref
    return out


def unmatched_references(setting: str, delta_vs, frame: pd.DataFrame) -> list[str]:
    """Problem lines for names in ``table.<setting>`` that match no (row, NFE) of the finished runs: a
    reference row not trained yet, or a misspelt one, would otherwise drop its Δ or reading silently."""
    rows = sorted(frame["row"].unique())
    out = []
    for name in [n for pair in reference_pairs(delta_vs) for n in pair if n is not None]:
        row, _, nfe = str(name).partition("@")
        if row not in rows:
            out.append(f"table.{setting} names {name}, but no finished run has the row {row} "
                       f"(rows so far: {', '.join(rows)})")
        elif nfe and int(nfe) not in (have := sorted(frame[frame["row"] == row]["nfe"].unique())):
            out.append(f"table.{setting} names {name}, but {row} is evaluated at NFE "
                       f"{', '.join(map(str, have))} only")
    return out


def paired_columns(cells: dict, refs: dict) -> dict:
    """(row, nfe, suite) → Paired against the row's reference in the same suite (same seeds, same episodes)."""
    out = {}
    for (row, nfe, suite), cell in cells.items():
        ref = refs.get((row, nfe))
        base = cells.get((*ref, suite)) if ref else None
        if base is not None and cell.episodes and base.episodes:
            out[(row, nfe, suite)] = paired_delta(cell.episodes, base.episodes)
    return out


def same_row_columns(cells: dict, base: dict) -> dict:
    """(row, nfe, suite) → Paired of each cell against the same cell of another evaluation of the same
    runs (``base``, e.g. without latency): what the change of evaluation costs each row."""
    return {key: paired_delta(cell.episodes, base[key].episodes) for key, cell in cells.items()
            if key in base and cell.episodes and base[key].episodes}


def pivot(frame: pd.DataFrame, suites: list[str], paired: dict, refs: dict | None = None) -> pd.DataFrame:
    """Rows (row, nfe) × suites (+ each suite's paired Δ and P(improvement)), and the average over suites."""
    rows, references = [], set((refs or {}).values())
    for (row, nfe), group in frame.groupby(["row", "nfe"], sort=False):
        first = group.iloc[0]
        line = {
            "row": row,
            "method": first["method"],
            "params_total": first["params_total"],
            "params_per_path": first["params_per_path"],
            "nfe": nfe,
            "policy_call_ms": first["policy_call_ms"],
            **{key: first[key] for key, _ in LATENCY_COLUMNS if key in first},
        }
        if "latency_steps_mean" in first and "horizon" in first and not math.isnan(first["horizon"]):
            # k ≥ H: a chunk cannot cover its own call (async then waits, as sync does)
            line["regime"] = "k ≥ H" if first["latency_steps_mean"] >= first["horizon"] else "k < H"
        for s in suites:
            hit = group[group["suite"] == s]
            line[s] = tuple(hit[["success", "ci_low", "ci_high", "seeds"]].iloc[0]) if len(hit) else None
            if paired:
                p = paired.get((row, nfe, s))
                is_ref = (row, nfe) in references and len(hit) > 0  # a suite it has no cell in: —
                line[f"delta:{s}"] = "ref" if is_ref else p
                line[f"p_imp:{s}"] = "ref" if is_ref else p.p_improvement if p is not None else math.nan
        present = [line[s][0] for s in suites if line[s] is not None]
        line["average"] = float(np.mean(present)) if len(present) == len(suites) else math.nan
        rows.append(line)
    return pd.DataFrame(rows)


def paired_csv(frame: pd.DataFrame, paired: dict) -> pd.DataFrame:
    """The tidy frame plus the paired columns (in fractions, like ``success``)."""
    frame = frame.copy()
    for col in ("delta", "delta_low", "delta_high", "p_improvement", "mde80"):
        frame[col] = math.nan
    for i, r in frame.iterrows():
        p = paired.get((r["row"], r["nfe"], r["suite"]))
        if p is not None:
            frame.loc[i, ["delta", "delta_low", "delta_high", "p_improvement", "mde80"]] = [
                p.delta, p.ci[0], p.ci[1], p.p_improvement, p.mde80
            ]
    return frame
