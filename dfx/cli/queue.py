"""``python -m dfx.queue <sweep> [key=value ...] > QUEUE``: a sweep's runs as one command per line.

``scripts/streams.sh QUEUE`` then runs them as two single-thread streams (the machine's cores, the way the
recorded tables were computed). The lines are the sweep's grid (``hydra.sweeper.params`` of
``sweeps/<sweep>.yaml``, a command-line ``key=value`` replacing that key's values, e.g. ``seed=0`` for a
pilot), seed-major so that a pilot seed of every row finishes before the next seed starts; runs already
finished under ``outputs/sweeps/<sweep>``, or recorded under ``results/<sweep>`` as the sweep trains them now
(a fresh machine has no outputs/, but its tables still have those runs), are left out, and every line's config
is composed first, so a typo fails here rather than in a stream an hour later. It ends by estimating the
hours the lines cost: per line, the median time of the records (any sweep's, under ``results/``) of the same
model, suite, chunk length and step budget, which ran as the streams do: training, and the evaluation after
it where a record timed it (``eval_wall_s``, recorded since 2026-12-20).
"""

from __future__ import annotations

import argparse
import shlex
import statistics
import sys
from collections import defaultdict
from pathlib import Path

import yaml

from dfx.config import PROJECT_DIR, compose_sweep, validate_train_config
from dfx.errors import ConfigError, report_errors
from dfx.run_identity import trained_otherwise
from dfx.rundir import RunDir, staged

PYTHON = ".venv/bin/python"


def grid(name: str, overrides: list[str]) -> list[list[str]]:
    """The sweep's runs (override lists), seed-major, ``overrides`` replacing the grid's values of their keys."""
    from dfx.sweep import expand_overrides

    path = Path(PROJECT_DIR) / "sweeps" / f"{name}.yaml"
    if not path.is_file():
        known = sorted(p.stem for p in path.parent.glob("*.yaml"))
        raise ConfigError(f"no sweep {name!r}: sweeps/{name}.yaml does not exist (sweeps: {', '.join(known)})")
    params = (((yaml.safe_load(path.read_text()) or {}).get("hydra") or {}).get("sweeper") or {}).get("params") or {}
    axes = {str(k): str(v) for k, v in params.items()}
    for o in overrides:
        if "=" not in o:
            raise ConfigError(f"{o!r} is not key=value (e.g. seed=0 or model=df_small,fm_small)")
        key, value = o.split("=", 1)
        axes[key] = value
    seed_first = sorted(axes, key=lambda k: k != "seed")  # stable: the grid's own order after the seed
    return expand_overrides([f"{k}={axes[k]}" for k in seed_first])


def finished_runs(sweep_dir: Path) -> dict:
    """The finished runs under ``sweep_dir`` by ``run_key`` (the ``done`` marker training skips a run by)."""
    runs = [RunDir(h.parent) for h in sweep_dir.rglob(".hydra") if not staged(h)]
    finished = {}
    for run in runs:
        if run.done and run.config_path.is_file():
            suite = ((yaml.safe_load(run.config_path.read_text()) or {}).get("task") or {}).get("name")
            finished[run_key(run.overrides() or [], suite)] = run
    return finished


def run_key(overrides: list[str], suite: str | None) -> tuple:
    """A run's identity for the queue: its overrides without ``task=``, and the suite it trained on. A sweep
    that later lists ``task`` in its grid (``task: twin,hard_mixed``) thus finds the runs it trained on its
    default suite before, whose overrides name no task."""
    return frozenset(o for o in overrides if not o.startswith("task=")), suite


def shape(cfg) -> tuple:
    """What a run's training time depends on, as far as the records can tell: model, suite, H, steps."""
    return cfg["model"]["name"], cfg["task"]["name"], cfg["data"]["horizon"], cfg["trainer"]["max_steps"]


def recorded_hours(results_dir: Path) -> dict[tuple, list[float]]:
    """:func:`shape` → the hours of each record under ``results_dir`` (metrics.json's ``train_wall_s`` and,
    where recorded, ``eval_wall_s``; resumed runs left out, their clock started at the resume)."""
    hours = defaultdict(list)
    for metrics in sorted(Path(results_dir).glob("*/**/metrics.json")):
        run = RunDir(metrics.parent)
        m = run.read_metrics()
        if m.get("train_wall_s") and m.get("resumed_from_step") is None and run.config_path.is_file():
            try:
                key = shape(yaml.safe_load(run.config_path.read_text()))
            except (KeyError, TypeError):  # not a dfx.train config: nothing to go by
                continue
            hours[key].append((m["train_wall_s"] + m.get("eval_wall_s", 0.0)) / 3600)
    return hours


def estimate_line(configs: list, results_dir: Path) -> str:
    """One sentence: the queued runs' training hours by the records' medians (a line with no record of its
    chunk length takes the same model's and suite's at the longest shorter H), and how many have neither."""
    hours, total, other_h, unknown = recorded_hours(results_dir), 0.0, 0, 0
    for cfg in configs:
        model, suite, horizon, steps = shape(cfg)
        times = hours.get((model, suite, horizon, steps))
        if not times:  # the longest shorter chunk's: a longer chunk trains no faster
            shorter = [h for (m, s, h, n) in hours if (m, s, n) == (model, suite, steps) and h < horizon]
            times, other_h = (hours[(model, suite, max(shorter), steps)], other_h + 1) if shorter else ([], other_h)
        total += statistics.median(times) if times else 0.0
        unknown += not times
    basis = f"records under {results_dir} with each line's model, suite, chunk length and steps"
    if unknown == len(configs):  # 0.0 hours would read as free
        return f"no estimate of the hours: none of the {len(configs)} lines has {basis} to go by"
    text = (f"about {total:.1f} run-hours ({total / 2:.1f} h on two streams) of training, and of evaluation where "
            f"a record timed it, by the median of the {basis}")
    if other_h:
        text += f" ({other_h} of them from a shorter chunk length's records, so the figure is a lower bound)"
    return text + (f"; {unknown} of the {len(configs)} lines have no record to go by and are not counted, "
                   "so the figure is a lower bound" if unknown else "")


def queued(name: str, overrides: list[str], sweeps_dir: Path,
           results_dir: Path | None = None) -> tuple[list[tuple[str, object]], int]:
    """(``dfx.train`` command, its composed config) per run of the grid neither finished in
    ``sweeps_dir/<name>`` nor recorded, trained as the sweep trains it now, in ``results_dir/<name>``; and
    the grid's size."""
    finished = finished_runs(sweeps_dir / name)
    recorded = finished_runs(results_dir / name) if results_dir is not None else {}
    lines, combos = [], grid(name, overrides)
    for combo in combos:
        cfg = compose_sweep(name, combo)  # a bad key or value fails now, naming it
        validate_train_config(cfg)  # and a value training would refuse (alpha=1.5), before any hour is spent
        key = run_key(combo, cfg.task.name)
        run = finished.get(key) or recorded.get(key)
        differ = trained_otherwise(cfg, run.config_path) if run else []
        if key in finished:  # training skips it (done): not queued; if trained otherwise, the tables list it stale
            if differ:
                print(f"finished but trained otherwise than sweeps/{name}.yaml trains it now ({'; '.join(differ)}):"
                      f" delete {run.path} to queue it again", file=sys.stderr)
            continue
        if run:  # recorded: the tables read its record, so only a record trained otherwise is trained again
            if not differ:
                continue
            print(f"recorded but trained otherwise than sweeps/{name}.yaml trains it now ({'; '.join(differ)}):"
                  f" queued, and dfx.record replaces {run.path} when it finishes", file=sys.stderr)
        lines.append((f"{PYTHON} -m dfx.train --config-dir sweeps --config-name {name} "
                      + " ".join(shlex.quote(o) for o in combo), cfg))
    return lines, len(combos)


def queue_lines(name: str, overrides: list[str], sweeps_dir: Path,
                results_dir: Path | None = None) -> tuple[list[str], int]:
    """The commands of :func:`queued`, and the grid's size."""
    lines, total = queued(name, overrides, sweeps_dir, results_dir)
    return [line for line, _ in lines], total


@report_errors
def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("sweep", help="a sweep config name (sweeps/<sweep>.yaml), e.g. main")
    parser.add_argument("overrides", nargs="*", help="key=value replacing the grid's values, e.g. seed=0")
    parser.add_argument("--sweeps-dir", type=Path, default=Path(PROJECT_DIR) / "outputs" / "sweeps",
                        help="where the sweep's finished runs are looked for (default outputs/sweeps)")
    parser.add_argument("--results-dir", type=Path, default=Path(PROJECT_DIR) / "results",
                        help="where the sweep's recorded runs are looked for (default results)")
    args = parser.parse_args(argv)
    lines, total = queued(args.sweep, args.overrides, args.sweeps_dir, args.results_dir)
    if lines:
        print("\n".join(line for line, _ in lines))
    print(f"{len(lines)} of the grid's {total} runs to train ({total - len(lines)} finished under "
          f"{args.sweeps_dir / args.sweep} or recorded under {args.results_dir / args.sweep})", file=sys.stderr)
    if lines:
        print(estimate_line([cfg for _, cfg in lines], args.results_dir), file=sys.stderr)

