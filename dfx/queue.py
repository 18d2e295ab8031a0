"""``python -m dfx.queue <sweep> [key=value ...] > QUEUE``: a sweep's runs as one command per line.

``scripts/streams.sh QUEUE`` then runs them as two single-thread streams (the machine's cores, the way the
recorded tables were computed). The lines are the sweep's grid (``hydra.sweeper.params`` of
``sweeps/<sweep>.yaml``, a command-line ``key=value`` replacing that key's values, e.g. ``seed=0`` for a
pilot), seed-major so that a pilot seed of every row finishes before the next seed starts; runs already
finished under ``outputs/sweeps/<sweep>``, or recorded under ``results/<sweep>`` as the sweep trains them now
(a fresh machine has no outputs/, but its tables still have those runs), are left out, and every line's config
is composed first, so a typo fails here rather than in a stream an hour later.
"""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

import yaml

from dfx.config import PROJECT_DIR
from dfx.errors import ConfigError, report_errors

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
    """The finished runs under ``sweep_dir`` by their overrides (the ``done`` marker training skips a run by)."""
    from dfx.rundir import RunDir

    runs = [RunDir(h.parent) for h in sweep_dir.rglob(".hydra")]
    return {frozenset(r.overrides() or []): r for r in runs if r.done}


def queue_lines(name: str, overrides: list[str], sweeps_dir: Path,
                results_dir: Path | None = None) -> tuple[list[str], int]:
    """One ``dfx.train`` command per run of the grid neither finished in ``sweeps_dir/<name>`` nor recorded,
    trained as the sweep trains it now, in ``results_dir/<name>``; and the grid's size."""
    from dfx.config import compose_sweep
    from dfx.identity import trained_otherwise

    finished = finished_runs(sweeps_dir / name)
    recorded = finished_runs(results_dir / name) if results_dir is not None else {}
    lines, combos = [], grid(name, overrides)
    for combo in combos:
        cfg = compose_sweep(name, combo)  # a bad key or value fails now, naming it
        key = frozenset(combo)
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
        lines.append(f"{PYTHON} -m dfx.train --config-dir sweeps --config-name {name} "
                     + " ".join(shlex.quote(o) for o in combo))
    return lines, len(combos)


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
    lines, total = queue_lines(args.sweep, args.overrides, args.sweeps_dir, args.results_dir)
    if lines:
        print("\n".join(lines))
    print(f"{len(lines)} of the grid's {total} runs to train ({total - len(lines)} finished under "
          f"{args.sweeps_dir / args.sweep} or recorded under {args.results_dir / args.sweep})", file=sys.stderr)


if __name__ == "__main__":
    main()
