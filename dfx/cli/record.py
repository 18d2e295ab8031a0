"""``python -m dfx.record outputs/sweeps/<sweep> [--to results]``: a finished sweep's compact records into git.

Checkpoints and datasets stay behind; what every table is computed from comes along, per finished
run, under ``results/<sweep>/<run>/seed=<s>/`` (the same layout, so ``dfx.aggregate results/<sweep>``
reads it as it reads ``outputs/``):

    .hydra/overrides.yaml   the run's identity       config.yaml      the resolved config
    metrics.json            training + evaluation    environment.txt  every package's version
    results.json.gz         every evaluation episode (task, evaluation seed, success, steps, NFE, latency)
    evals/<name>.json.gz    later re-evaluations     commit.txt       the dfx commit it trained at
    done

plus the sweep's ``multirun.yaml`` and ``launches.yaml``. A run's record is assembled beside its folder and
renamed into place, ``done`` last, so a record killed at any point leaves the old record or the whole new
one; records into one results folder run one after the other (a lock), so each merges the other's launches.
Copying again replaces a run's record only
when its source changed, and wholly when the run was trained again (another ``done`` time), so that no
evaluation of the old training stays beside the new one; runs that are not finished are listed and left
out. ``launches.yaml`` is merged, not replaced: a sweep resumed on a fresh machine (its outputs/ gone) must
not make the record forget the launches that trained the runs already in results/.
"""

from __future__ import annotations

import argparse
import gzip
import shutil
from pathlib import Path

from dfx.atomic import check_writable, write_bytes, write_text
from dfx.config import PROJECT_DIR
from dfx.errors import ConfigError, report_errors
from dfx.locks import path_lock
from dfx.run_environment import git_commit
from dfx.rundir import (
    COMMIT,
    CONFIG,
    DONE,
    ENVIRONMENT,
    LAUNCHES,
    METRICS,
    MULTIRUN,
    OVERRIDES,
    RESULTS,
    RunDir,
    read_launches,
)

PLAIN = (OVERRIDES, CONFIG, METRICS, ENVIRONMENT, DONE)


def commit_of(run: RunDir) -> str | None:
    """The run's commit.txt, else the commit its project folder is at now (runs trained before commit.txt)."""
    import yaml

    if (run.path / COMMIT).is_file():
        return (run.path / COMMIT).read_text().strip()
    if not run.config_path.is_file():
        return None
    project = ((yaml.safe_load(run.config_path.read_text()) or {}).get("paths") or {}).get("project_dir")
    commit = git_commit(project) if project and Path(project).is_dir() else None
    return f"{commit} (the project folder's commit when recorded; the run predates commit.txt)" if commit else None


def write_gz(source: Path, target: Path) -> None:
    # mtime=0: the same source gives the same bytes, so an unchanged record is no change in git
    write_bytes(target, gzip.compress(source.read_bytes(), mtime=0))


def record_run(run: RunDir, target: Path) -> None:
    """The run's record assembled beside ``target`` and renamed into place, ``done`` last: a record killed at
    any point leaves the old record (or none) or the whole new one, never a ``done`` without its files."""
    restore_interrupted(target)
    partial, old = target.with_name(f".partial-{target.name}"), target.with_name(f".old-{target.name}")
    if partial.exists():
        shutil.rmtree(partial)
    same_training = (target / DONE).is_file() and (target / DONE).read_bytes() == (run.path / DONE).read_bytes()
    if same_training:  # evaluations recorded before stay (a re-evaluation made elsewhere); the run's own replace theirs
        shutil.copytree(target, partial)
        (partial / DONE).unlink()
    # else another training of this run (retrained, e.g. at a new lr): none of the old record's files belong to it
    for name in PLAIN:
        if name != DONE and (run.path / name).is_file():
            (partial / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(run.path / name, partial / name)
    if run.results_path.is_file():
        write_gz(run.results_path, partial / f"{RESULTS}.gz")
    for ev in sorted((run.path / "evals").glob("*.json")):
        write_gz(ev, partial / "evals" / f"{ev.name}.gz")
    keep_guess = not (run.path / COMMIT).is_file() and (target / COMMIT).is_file() and same_training
    commit = None if keep_guess else commit_of(run)  # a run from before commit.txt keeps its first record's guess
    if commit:
        write_text(partial / COMMIT, commit + "\n")
    shutil.copyfile(run.path / DONE, partial / DONE)
    if target.exists():
        target.rename(old)
    partial.rename(target)
    if old.exists():
        shutil.rmtree(old)


def restore_interrupted(target: Path) -> None:
    """A record killed between its two renames left the old record at ``.old-<name>`` and none in place:
    put it back (the new one is assembled again)."""
    old = target.with_name(f".old-{target.name}")
    if old.exists() and not target.exists():
        old.rename(target)
    elif old.exists():
        shutil.rmtree(old)


def merge_launches(recorded: list[dict], new: list[dict]) -> list[dict]:
    """Every launch of either list once, in time order (a launch recorded before is not repeated)."""
    merged = list(recorded)
    merged += [launch for launch in new if launch not in recorded]
    return sorted(merged, key=lambda launch: str(launch.get("time", "")))


def record_sweep(sweep: Path, to: Path) -> tuple[list[Path], list[Path]]:
    """(recorded run folders, left out: unfinished) for the sweep folder ``sweep``."""
    sweep = Path(sweep)
    if not (sweep / MULTIRUN).is_file():
        raise ConfigError(f"{sweep} is not a sweep folder (no {MULTIRUN}): record e.g. outputs/sweeps/main")
    target_sweep = Path(to) / sweep.name

    check_writable(target_sweep, "dfx.record --to")
    # two records into one folder at once: one after the other, so each merges the other's launches
    with path_lock(Path(to) / f".{sweep.name}.record.lock", f"the record {target_sweep}", wait=True):
        return copy_sweep(sweep, target_sweep)


def copy_sweep(sweep: Path, target_sweep: Path) -> tuple[list[Path], list[Path]]:
    import yaml

    from dfx.report.runs import launched_config_name

    if (target_sweep / MULTIRUN).is_file():  # the folder holds another sweep's records under this name?
        theirs, ours = launched_config_name(target_sweep), launched_config_name(sweep)
        if theirs and ours and theirs != ours:
            raise ConfigError(f"{target_sweep} holds the records of sweeps/{theirs}.yaml, and {sweep} was launched "
                              f"from sweeps/{ours}.yaml: record it into another folder (--to), or rename one")
    if (sweep / MULTIRUN).is_file():
        write_bytes(target_sweep / MULTIRUN, (sweep / MULTIRUN).read_bytes())
    if (sweep / LAUNCHES).is_file():
        launches = merge_launches(read_launches(target_sweep) or [], read_launches(sweep) or [])
        write_text(target_sweep / LAUNCHES, yaml.safe_dump(launches, sort_keys=False))
    recorded, left = [], []
    for overrides in sorted(sweep.rglob(OVERRIDES)):
        run = RunDir(overrides.parent.parent)
        if not run.done:
            left.append(run.path)
            continue
        target = target_sweep / run.path.relative_to(sweep)
        record_run(run, target)
        recorded.append(target)
    return recorded, left


@report_errors
def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("sweep_dir", type=Path, help="a sweep folder, e.g. outputs/sweeps/main")
    parser.add_argument("--to", type=Path, default=Path(PROJECT_DIR) / "results", help="default: results/")
    args = parser.parse_args(argv)
    recorded, left = record_sweep(args.sweep_dir, args.to)
    size = sum(f.stat().st_size for r in recorded for f in r.rglob("*") if f.is_file())
    print(f"recorded {len(recorded)} finished runs of {args.sweep_dir} into {args.to / args.sweep_dir.name} "
          f"({size / 1e6:.2f} MB)")
    for path in left:
        print(f"  not finished, left out: {path}")

