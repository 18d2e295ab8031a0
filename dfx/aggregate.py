"""``python -m dfx.aggregate outputs/sweeps/<sweep>``: run directories → paper-shaped tables.

One record per run (``metrics.json``, trusted only with its ``done`` marker); the row key is the
run's overrides minus the seed (and minus the suite, which becomes the column). Every cell is the
mean over seeds with a 95% Student-t interval across seeds (a one-seed cell has no interval and
says n=1). Where the sweep names a reference row (``table.delta_vs``), every row also gets its
paired Δ against it per suite, with a paired-bootstrap 95% interval and rliable's probability of
improvement (``dfx.eval.paired``), from the per-episode records in each run's ``results.json``.
Runs that the sweep expects but that are missing, unfinished or broken are listed, never averaged.
Writes ``<tables>/<sweep>.{md,tex,csv}`` (and ``.png`` for ``plot: scaling``/``nfe``): ``outputs/tables``
for the project's own ``outputs/sweeps/<name>``, else a ``tables/`` folder inside the sweep folder.
"""

from __future__ import annotations

import argparse
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from dfx.config import PROJECT_DIR
from dfx.errors import report_errors

NOT_IDENTITY = ("seed", "task")  # the seed is averaged over; the task (suite) is a column


@dataclass
class Run:
    path: Path
    overrides: list[str]
    done: bool
    metrics: dict | None = None
    ignore: tuple[str, ...] = ()  # keys that do not change a run's identity (Hydra's exclude_keys)
    broken: str | None = None  # why a finished run's records cannot be used

    @property
    def seed(self) -> str:
        return dict(o.split("=", 1) for o in self.overrides).get("seed", "0")

    @property
    def suite(self) -> str:
        if self.metrics and self.metrics.get("suite"):
            return self.metrics["suite"]
        return dict(o.split("=", 1) for o in self.overrides).get("task", "mt10")

    @property
    def row(self) -> str:
        keep = [o for o in self.overrides if o.split("=", 1)[0] not in (*NOT_IDENTITY, *self.ignore)]
        return ",".join(sorted(keep)) or "default"


@dataclass
class Cell:
    values: list[float] = field(default_factory=list)
    episodes: dict = field(default_factory=dict)  # seed → task → evaluation seed → success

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


def job_overrides(run_dir: Path) -> list[str] | None:
    path = run_dir / ".hydra" / "overrides.yaml"
    if not path.is_file():
        return None
    return [o for o in yaml.safe_load(path.read_text()) or [] if not o.startswith("hydra")]


def identity_free_keys(sweep_dir: Path) -> tuple[str, ...]:
    """The sweep's ``override_dirname.exclude_keys`` (progress bars, paths...), minus the seed."""
    path = sweep_dir / "multirun.yaml"
    if not path.is_file():
        return ()
    hydra = (yaml.safe_load(path.read_text()) or {}).get("hydra", {})
    keys = ((hydra.get("job") or {}).get("config") or {}).get("override_dirname", {}).get("exclude_keys", [])
    return tuple(k for k in keys if k != "seed")


REQUIRED_METRICS = ("model", "method", "params", "eval")


def read_metrics(path: Path) -> tuple[dict | None, str | None]:
    """(metrics, None), or (None, why it cannot be used): unreadable, truncated, or missing keys."""
    try:
        metrics = json.loads(path.read_text())
    except (OSError, ValueError) as err:
        return None, f"{path} cannot be read ({type(err).__name__}: {err})"
    missing = [k for k in REQUIRED_METRICS if not isinstance(metrics, dict) or k not in metrics]
    if missing:
        return None, f"{path} lacks {', '.join(missing)}"
    return metrics, None


def find_runs(sweep_dir: Path) -> list[Run]:
    ignore = identity_free_keys(sweep_dir)
    runs = []
    for hydra_dir in sorted(sweep_dir.rglob(".hydra")):
        run_dir = hydra_dir.parent
        overrides = job_overrides(run_dir)
        if overrides is None:
            continue
        finished = (run_dir / "done").is_file()
        metrics, broken = read_metrics(run_dir / "metrics.json") if finished else (None, None)
        runs.append(Run(run_dir, overrides, finished and broken is None, metrics, ignore, broken))
    return runs


def sweep_runs(sweep_dir: Path, spec: dict) -> list[Run]:
    """The sweep's runs, plus the finished runs of the rows ``table.include`` takes from sibling sweeps
    (``include_rows``; all of them if not given), e.g. the peers' table next to the main sweep's DF."""
    runs = find_runs(sweep_dir)
    for other in spec.get("include") or []:
        folder = sweep_dir.parent / other
        if not folder.is_dir():
            raise SystemExit(f"table.include names {other}, but {folder} does not exist: run that sweep first")
        rows = spec.get("include_rows")
        runs += [r for r in find_runs(folder) if r.done and (rows is None or r.row in rows)]
    return runs


def expected_runs(sweep_dir: Path) -> list[list[str]]:
    """Override combinations any launch of the sweep asked for, without hydra.* keys: every launch
    recorded in ``launches.yaml``, else (older sweeps, fixtures) the last launch's ``multirun.yaml``."""
    from omegaconf import OmegaConf

    from dfx.sweep import LAUNCHES, expand_overrides, sweep_overrides

    launches, path = sweep_dir / LAUNCHES, sweep_dir / "multirun.yaml"
    if launches.is_file():
        combos = [combo for launch in yaml.safe_load(launches.read_text()) or [] for combo in launch["runs"]]
    elif path.is_file():
        combos = expand_overrides(sweep_overrides(OmegaConf.load(path)))
    else:
        return []
    unique = {tuple(o for o in combo if not o.startswith("hydra.")): None for combo in combos if combo}
    return [list(combo) for combo in unique]


def launched_config_name(sweep_dir: Path) -> str | None:
    path = sweep_dir / "multirun.yaml"
    if not path.is_file():
        return None
    hydra = (yaml.safe_load(path.read_text()) or {}).get("hydra") or {}
    return (hydra.get("job") or {}).get("config_name")


def sweep_table_spec(sweep_dir: Path) -> dict:
    """How to present the sweep: the ``table`` block of the sweep config it was launched from
    (``sweeps/<config name>.yaml``, the current source), else of the ``multirun.yaml`` it wrote. A
    folder is never taken for a sweep because of its name alone."""
    name = launched_config_name(sweep_dir)
    candidates = [sweep_dir / "multirun.yaml"]
    if name:
        candidates.insert(0, Path(PROJECT_DIR) / "sweeps" / f"{name}.yaml")
    for path in candidates:
        if path.is_file():
            spec = (yaml.safe_load(path.read_text()) or {}).get("table")
            if spec:
                return spec
    return {"rows": [], "title": f"sweep {sweep_dir.name}"}


def evaluations(run: Run, eval_file: str | None) -> dict:
    """NFE → evaluation: metrics.json's (the end-of-training evaluation) or ``<run>/<eval_file>``'s."""
    if eval_file is None:
        return run.metrics.get("eval") or {}
    path = run.path / eval_file
    return json.loads(path.read_text())["by_nfe"] if path.is_file() else {}


def episode_records(run: Run, eval_file: str | None) -> dict[str, dict[str, dict[int, float]]]:
    """NFE → task → evaluation seed → success, from the run's results file (empty if it has none)."""
    path = run.path / (eval_file or "results.json")
    if not path.is_file():
        return {}
    try:
        by_nfe = json.loads(path.read_text())["by_nfe"]
    except (OSError, ValueError, KeyError):
        return {}
    return {
        str(nfe): {
            task: {int(e["seed"]): float(e["success"]) for e in t.get("episodes_detail") or []}
            for task, t in ev["tasks"].items()
        }
        for nfe, ev in by_nfe.items()
    }


def collect(runs: list[Run], eval_file: str | None = None) -> tuple[pd.DataFrame, list[str], dict]:
    """Tidy frame: one line per (row, nfe, suite) with the per-seed successes aggregated."""
    cells: dict[tuple, Cell] = {}
    info: dict[tuple, dict] = {}
    call_ms: dict[tuple, list[float]] = {}
    for run in runs:
        if not run.done:
            continue
        m = run.metrics
        details = episode_records(run, eval_file)
        for nfe, ev in evaluations(run, eval_file).items():
            key = (run.row, int(nfe), run.suite)
            cell = cells.setdefault(key, Cell())
            cell.values.append(ev["success"])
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
                "success": cell.mean(),
                "ci_low": lo,
                "ci_high": hi,
                "seeds": len(cell.values),
            }
        )
    suites = sorted({r["suite"] for r in records})
    return pd.DataFrame.from_records(records), suites, cells


def row_key(name: str, frame: pd.DataFrame) -> tuple[str, int] | None:
    """``"row"`` or ``"row@nfe"`` → (row, nfe) of the table; without @nfe the row's largest NFE."""
    row, _, nfe = str(name).partition("@")
    hit = frame[frame["row"] == row]
    if not len(hit):
        return None
    return row, int(nfe) if nfe else int(hit["nfe"].max())


def reference_keys(delta_vs, frame: pd.DataFrame) -> dict[tuple[str, int], tuple[str, int]]:
    """(row, nfe) → the (row, nfe) its Δ is taken against. ``delta_vs`` is one reference for every row
    (``"model=fm_small@10"``) or one per row (``{model=df_tiny: model=fm_tiny@10, ...}``: DF of each
    scale against the baseline of that scale); rows without a reference get no Δ."""
    if not delta_vs:
        return {}
    pairs = delta_vs.items() if isinstance(delta_vs, dict) else [(None, delta_vs)]
    keys = [tuple(k) for k in frame[["row", "nfe"]].drop_duplicates().itertuples(index=False)]
    out = {}
    for row, ref_name in pairs:
        ref = row_key(ref_name, frame)
        if ref is None:
            continue
        for key in keys:
            if key != ref and (row is None or key[0] == row):
                out[key] = ref
    return out


def paired_columns(cells: dict, refs: dict) -> dict:
    """(row, nfe, suite) → Paired against the row's reference in the same suite (same seeds, same episodes)."""
    from dfx.eval.paired import paired_delta

    out = {}
    for (row, nfe, suite), cell in cells.items():
        ref = refs.get((row, nfe))
        base = cells.get((*ref, suite)) if ref else None
        if base is not None and cell.episodes and base.episodes:
            out[(row, nfe, suite)] = paired_delta(cell.episodes, base.episodes)
    return out


def pivot(frame: pd.DataFrame, suites: list[str], paired: dict, refs: dict | None = None) -> pd.DataFrame:
    """Rows (row, nfe) × suites (+ each suite's paired Δ and P(improvement)), and the average over suites."""
    rows = []
    for (row, nfe), group in frame.groupby(["row", "nfe"], sort=False):
        first = group.iloc[0]
        line = {
            "row": row,
            "method": first["method"],
            "params_total": first["params_total"],
            "params_per_path": first["params_per_path"],
            "nfe": nfe,
            "policy_call_ms": first["policy_call_ms"],
        }
        for s in suites:
            hit = group[group["suite"] == s]
            line[s] = tuple(hit[["success", "ci_low", "ci_high", "seeds"]].iloc[0]) if len(hit) else None
            if paired:
                p = paired.get((row, nfe, s))
                is_ref = (row, nfe) in set((refs or {}).values())
                line[f"delta:{s}"] = "ref" if is_ref else p
                line[f"p_imp:{s}"] = "ref" if is_ref else p.p_improvement if p is not None else math.nan
        present = [line[s][0] for s in suites if line[s] is not None]
        line["average"] = float(np.mean(present)) if len(present) == len(suites) else math.nan
        rows.append(line)
    return pd.DataFrame(rows)


def fmt_cell(cell) -> str:
    if cell is None:
        return "—"
    mean, lo, hi, n = cell
    half = (hi - lo) / 2 * 100 if not math.isnan(lo) else math.nan
    text = f"{100 * mean:.1f}" + (f" ± {half:.1f}" if not math.isnan(half) else "")
    return text + ("" if n >= 3 else f" (n={int(n)})")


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
    return cols + [("policy_call_ms", "policy call ms")]


def render(value, key) -> str:
    if isinstance(value, str):
        return value
    if key.startswith("delta:"):
        if value is None or math.isnan(value.delta):
            return "—"
        lo, hi = value.ci
        return f"{100 * value.delta:+.1f} [{100 * lo:+.1f}, {100 * hi:+.1f}]"
    if key.startswith("p_imp:"):
        return "—" if value is None or math.isnan(value) else f"{value:.2f}"
    if key == "average":
        return "—" if value is None or math.isnan(value) else f"{100 * value:.1f}"
    if key in ("params_total", "params_per_path"):
        return f"{value / 1e6:.2f}M"
    if key == "policy_call_ms":
        return f"{value:.1f}"
    if isinstance(value, tuple) or value is None:
        return fmt_cell(value)
    return str(value)


def power_lines(paired: dict) -> list[str]:
    """The smallest Δ this table detects with 80% power, per suite (from the measured variance)."""
    lines = []
    for suite in sorted({k[2] for k in paired}):
        mdes = [p.mde80 for (row, nfe, s), p in paired.items() if s == suite]
        mdes = [m for m in mdes if not math.isnan(m)]
        if mdes:
            seeds = max(p.seeds for k, p in paired.items() if k[2] == suite)
            pairs = max(p.episodes for k, p in paired.items() if k[2] == suite)
            span = f"{100 * min(mdes):.1f}" + (f"-{100 * max(mdes):.1f}" if max(mdes) - min(mdes) >= 5e-4 else "")
            plural = "s" if seeds != 1 else ""
            lines.append(f"- {suite}: {span} points ({seeds} seed{plural} × {pairs} paired episodes)")
    return lines


def reference_text(refs: dict) -> str:
    """"the reference row (X at NFE n)", or each row's own reference when they differ."""
    named = lambda key: f"{key[0]} at NFE {key[1]}"  # noqa: E731
    targets = sorted(set(refs.values()))
    if len(targets) == 1:
        return f"the reference row ({named(targets[0])})"
    by_row = sorted({(row, ref) for (row, _), ref in refs.items()})
    return "each row's reference (" + "; ".join(f"{row} → {named(ref)}" for row, ref in by_row) + ")"


def to_markdown(table, suites, title, problems, paired=None, refs=None, verdicts=None) -> str:
    cols = columns(suites, table)
    lines = [
        f"### {title}",
        "",
        "| " + " | ".join(h for _, h in cols) + " |",
        "|" + "|".join("---" for _ in cols) + "|",
    ]
    best = {k: best_index(table, k) for k, _ in cols if k in [*suites, "average"]}
    for i, line in table.iterrows():
        cells = []
        for k, _ in cols:
            text = render(line[k], k)
            cells.append(f"**{text}**" if best.get(k) == i else text)
        lines.append("| " + " | ".join(cells) + " |")
    lines += [
        "",
        "Success rate in %, mean over seeds ± half-width of the 95% Student-t interval across seeds; "
        "(n=k) marks cells with fewer than 3 seeds (one seed: no interval). Policy call: ms per batched "
        "call during evaluation (median over the row's runs of each run's mean).",
    ]
    if paired:
        lines += [
            "",
            f"Δ: paired difference to {reference_text(refs)} of the same suite, in points, with the 95% "
            "interval of a paired bootstrap over training seeds and, within each seed, evaluation episodes "
            "(same seed index, same evaluation seeds). P(>ref): rliable's probability of improvement over "
            "per-seed task success rates. Smallest Δ detectable with 80% power (2.80 × the bootstrap "
            "standard error of Δ):",
            *power_lines(paired),
        ]
    if verdicts:
        lines += ["", "#### Paper vs dfx", "", *verdicts, "",
                  "Verdict: agrees / disagrees where dfx's 95% interval excludes 0 on the paper's side / the other "
                  "side; not separated where it contains 0 (the smallest detectable Δ above says how large an "
                  "effect this table could see). A paper Δ under 0.5 points is read as a claim of no effect."]
    if problems:
        lines += ["", "**Not in the table** (missing or unfinished runs):", *[f"- {p}" for p in problems]]
    return "\n".join(lines) + "\n"


def to_latex(table, suites, title) -> str:
    cols = columns(suites, table)
    best = {k: best_index(table, k) for k, _ in cols if k in [*suites, "average"]}
    esc = lambda s: str(s).replace("_", r"\_").replace("%", r"\%").replace("±", r"$\pm$")  # noqa: E731
    out = [
        r"\begin{table}[t]",
        r"\centering",
        f"\\caption{{{esc(title)}}}",
        r"\begin{tabular}{" + "l" * 2 + "r" * (len(cols) - 2) + "}",
        r"\toprule",
        " & ".join(esc(h).replace("Δ", r"$\Delta$") for _, h in cols) + r" \\",
        r"\midrule",
    ]
    for i, line in table.iterrows():
        cells = []
        for k, _ in cols:
            text = esc(render(line[k], k)).replace("Δ", r"$\Delta$")
            cells.append(f"\\textbf{{{text}}}" if best.get(k) == i else text)
        out.append(" & ".join(cells) + r" \\")
    out += [r"\bottomrule", r"\end{tabular}", r"\end{table}"]
    return "\n".join(out) + "\n"


def scaling_plot(table: pd.DataFrame, suites: list[str], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # Two panels: total parameters, and parameters on one execution path (what one pass runs, SPEC §3).
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, key, xlabel in zip(axes, ("params_total", "params_per_path"), ("total parameters", "parameters per path")):
        for method, label, colour in (
            ("df", "Discrete Forcing (2 NFE)", "tab:red"),
            ("fm", "flow matching (max NFE)", "tab:blue"),
        ):
            part = table[table["method"] == method]
            if method == "fm" and len(part):  # the baseline at its largest NFE, as in the paper's figure
                part = part[part["nfe"] == part.groupby("row")["nfe"].transform("max")]
            part = part.sort_values(key)
            if not len(part):
                continue
            x, y = part[key].to_numpy(dtype=float), part["average"].to_numpy() * 100
            ax.plot(x, y, "-", color=colour, alpha=0.5)
            ax.scatter(x, y, s=30 + 200 * x / table[key].max(), color=colour, label=label, zorder=3)
            for xi, yi, ms in zip(x, y, part["policy_call_ms"]):
                ax.annotate(f"{ms:.1f} ms", (xi, yi), textcoords="offset points", xytext=(5, 5), fontsize=7)
        ax.set_xscale("log")
        ax.set_xlabel(xlabel)
        ax.legend(fontsize=8)
    axes[0].set_ylabel(f"success rate (%), mean over {', '.join(suites)}")
    fig.suptitle("scaling: marker size = parameters, label = policy call latency (ms per batched call)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)


def nfe_plot(frame: pd.DataFrame, suites: list[str], path: Path) -> None:
    """Success vs NFE per suite: the baseline as a curve, DF@2 as a point (mean over seeds, 95% CI)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(suites), figsize=(4.2 * len(suites), 3.4), squeeze=False)
    for ax, suite in zip(axes[0], suites):
        part = frame[frame["suite"] == suite]
        for (row, method), group in part.groupby(["row", "method"]):
            group = group.sort_values("nfe")
            # intervals drawn within [0, 1] (a t-interval over few seeds can leave it; the table keeps it)
            mean, low, high = (group[k].to_numpy(dtype=float) for k in ("success", "ci_low", "ci_high"))
            err = [mean - low.clip(0, 1), high.clip(0, 1) - mean]
            style = dict(fmt="-o", capsize=3) if method == "fm" else dict(fmt="*", ms=12, capsize=3)
            label = ("baseline " if method == "fm" else "DF ") + row
            ax.errorbar(group["nfe"].to_numpy(), 100 * mean, yerr=[100 * e for e in err], label=label, **style)
        ax.set_xscale("log", base=2)
        ax.set_xticks([1, 2, 4, 10], ["1", "2", "4", "10"])
        ax.set_xlabel("NFE")
        ax.set_ylabel("success rate (%)")
        ax.set_title(suite, fontsize=10)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)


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


def default_tables_dir(sweep_dir: Path) -> Path:
    """``outputs/tables`` for the project's own sweeps; any other folder keeps its tables inside it,
    so aggregating a copy never overwrites the project's tables."""
    own = Path(PROJECT_DIR) / "outputs" / "sweeps"
    if sweep_dir.resolve().parent == own.resolve():
        return Path(PROJECT_DIR) / "outputs" / "tables"
    return sweep_dir / "tables"


def problems_of(sweep_dir: Path, runs: list[Run]) -> list[str]:
    found = {(r.row, r.suite, r.seed) for r in runs}
    found_any_suite = {(r.row, r.seed) for r in runs}
    problems = [f"broken: {r.broken}" if r.broken else f"unfinished: {r.path}" for r in runs if not r.done]
    ignore = identity_free_keys(sweep_dir)
    for combo in expected_runs(sweep_dir):
        expected = Run(sweep_dir, combo, False, None, ignore)
        # a sweep that fixes its suite in its config (e.g. `override task: hard_mixed`) names no task=
        named_suite = any(o.split("=", 1)[0] == "task" for o in combo)
        if (named_suite and (expected.row, expected.suite, expected.seed) not in found) or (
            not named_suite and (expected.row, expected.seed) not in found_any_suite
        ):
            shown = [o for o in combo if o.split("=", 1)[0] not in ignore]
            problems.append(f"missing: {' '.join(shown)}")
    return problems


def aggregate(
    sweep_dir: Path, out_dir: Path | None = None, eval_file: str | None = None, only: list[str] | None = None
) -> dict[str, Path]:
    """``eval_file``: read each run's evaluation from that file (a later ``dfx.evaluate out=``) instead
    of metrics.json; ``only``: keep runs whose overrides include each ``key=value``."""
    sweep_dir = Path(sweep_dir)
    if not sweep_dir.is_dir():
        raise SystemExit(f"no sweep directory {sweep_dir} (run the sweep first, e.g. `make table-{sweep_dir.name}`)")
    out_dir = Path(out_dir) if out_dir else default_tables_dir(sweep_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    spec = sweep_table_spec(sweep_dir)
    runs = [r for r in sweep_runs(sweep_dir, spec) if all(o in r.overrides for o in only or [])]
    frame, suites, cells = collect(runs, eval_file)
    problems = [p for p in problems_of(sweep_dir, runs) if all(o in p for o in only or [])]
    if eval_file:
        problems += [f"no {eval_file}: {r.path}" for r in runs if r.done and not (r.path / eval_file).is_file()]
    name = sweep_dir.name + "".join(f"-{o}" for o in only or []) + (f"-{Path(eval_file).stem}" if eval_file else "")
    paths = {ext: out_dir / f"{name}.{ext}" for ext in ("md", "tex", "csv")}
    if frame.empty:
        paths["md"].write_text(f"### {spec['title']}\n\nno finished runs yet\n" + "".join(f"- {p}\n" for p in problems))
        return {"md": paths["md"]}
    refs = reference_keys(spec.get("delta_vs"), frame)
    paired = paired_columns(cells, refs)
    table = pivot(frame, suites, paired, refs)
    verdicts = None
    if spec.get("paper") and paired:
        from dfx.eval.verdict import verdict_lines

        verdicts = verdict_lines(spec["paper"], paired, suites, lambda name: row_key(name, frame),
                                 spec.get("paper_source", ""))
    paired_csv(frame, paired).to_csv(paths["csv"], index=False)
    paths["md"].write_text(to_markdown(table, suites, spec["title"], problems, paired, refs, verdicts))
    paths["tex"].write_text(to_latex(table, suites, spec["title"]))
    if spec.get("plot") == "scaling":
        paths["png"] = out_dir / f"{name}.png"
        scaling_plot(table, suites, paths["png"])
    if spec.get("plot") == "nfe":
        paths["png"] = out_dir / f"{name}.png"
        nfe_plot(frame, suites, paths["png"])
    return paths


@report_errors
def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("sweep_dir", type=Path, help="e.g. outputs/sweeps/alpha")
    parser.add_argument("--out", type=Path, default=None, help="folder for the tables (default outputs/tables)")
    parser.add_argument(
        "--eval-file",
        default=None,
        help="read each run's evaluation from this file in its run dir (e.g. a later "
        "`python -m dfx.evaluate ... out=<run>/results_100ep.json`) instead of metrics.json",
    )
    parser.add_argument(
        "--only",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="keep runs with this override (repeatable), e.g. --only task=bimodal",
    )
    args = parser.parse_args(argv)
    paths = aggregate(args.sweep_dir, args.out, args.eval_file, args.only)
    print(paths["md"].read_text())
    print("wrote " + ", ".join(str(p) for p in paths.values()))


if __name__ == "__main__":
    main()
