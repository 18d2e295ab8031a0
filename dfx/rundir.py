"""The run directory and the sweep directory: every file name dfx writes there, and what each means.

A run directory (``outputs/runs/<overrides>/seed=<s>``, or a sweep's ``<overrides>/seed=<s>``) is
named by the run's overrides, not a timestamp, so relaunching the same command finds it again::

    .hydra/overrides.yaml     the run's identity (Hydra writes it)
    config.yaml               the resolved config the run trained with
    environment.txt           Python, platform and every package's version at its first start (dfx.run_environment)
    commit.txt                the dfx commit it first trained at
    checkpoints/last.ckpt     where a relaunch resumes (ckpt_path=last)
    metrics.json              training record + the end-of-training evaluation (no per-episode detail)
    results.json              that evaluation with every episode (paired Δ reads it)
    evals/<name>.json         later re-evaluations (dfx.evaluate, dfx.reevaluate); never results.json
    done                      written last: the run finished and its records can be trusted
    .lock                     held (flock) by the process training the run

A sweep directory holds run directories plus ``multirun.yaml`` (Hydra: the last launch) and
``launches.yaml`` (dfx: every launch's runs, so a sweep launched in parts knows what it expected).
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

import yaml

from dfx.atomic import write_json, write_text
from dfx.errors import ConfigError

DONE = "done"
METRICS = "metrics.json"
RESULTS = "results.json"
CONFIG = "config.yaml"
ENVIRONMENT = "environment.txt"
EVALS = "evals"
OVERRIDES = ".hydra/overrides.yaml"
LAST_CHECKPOINT = "checkpoints/last.ckpt"
LAUNCHES = "launches.yaml"
MULTIRUN = "multirun.yaml"
LOCK = ".lock"
COMMIT = "commit.txt"


@dataclass(frozen=True)
class RunDir:
    path: Path

    def __post_init__(self) -> None:
        object.__setattr__(self, "path", Path(self.path))

    @classmethod
    def of_checkpoint(cls, ckpt) -> RunDir:
        """The run a checkpoint belongs to (``<run>/checkpoints/x.ckpt``, or a file directly in a folder)."""
        ckpt = Path(ckpt)
        return cls(ckpt.parent.parent if ckpt.parent.name == "checkpoints" else ckpt.parent)

    @property
    def done(self) -> bool:
        return (self.path / DONE).is_file()

    def mark_done(self) -> None:
        write_text(self.path / DONE, time.strftime("%Y-%m-%dT%H:%M:%S\n"))

    def state(self) -> str | None:
        """``finished``, ``training`` (another process holds its lock), ``stopped`` (unfinished, nobody
        training it), or None for a folder that is not a dfx run directory (no config.yaml)."""
        if self.done:
            return "finished"
        if not self.config_path.is_file():
            return None
        import fcntl

        lock = self.lock_path
        if not lock.is_file():
            return "stopped"
        with open(lock) as handle:
            try:
                fcntl.flock(handle, fcntl.LOCK_SH | fcntl.LOCK_NB)
            except BlockingIOError:
                return "training"
            fcntl.flock(handle, fcntl.LOCK_UN)
        return "stopped"

    @property
    def lock_path(self) -> Path:
        return self.path / LOCK

    @property
    def metrics_path(self) -> Path:
        return self.path / METRICS

    def read_metrics(self) -> dict:
        return json.loads(self.metrics_path.read_text())

    def write_metrics(self, metrics: dict) -> None:
        write_json(self.metrics_path, metrics, default=str)

    @property
    def results_path(self) -> Path:
        return self.path / RESULTS

    @property
    def config_path(self) -> Path:
        return self.path / CONFIG

    @property
    def environment_path(self) -> Path:
        return self.path / ENVIRONMENT

    @property
    def checkpoints_dir(self) -> Path:
        return self.last_checkpoint.parent

    @property
    def last_checkpoint(self) -> Path:
        return self.path / LAST_CHECKPOINT

    def eval_path(self, name: str) -> Path:
        """A re-evaluation's file (``evals/<name>.json``)."""
        return self.path / EVALS / f"{name}.json"

    def overrides(self) -> list[str] | None:
        """The run's overrides without hydra.* keys, None when Hydra wrote none (not a run directory)."""
        path = self.path / OVERRIDES
        if not path.is_file():
            return None
        return [o for o in yaml.safe_load(path.read_text()) or [] if not o.startswith("hydra")]


STAGING = (".partial-", ".old-")  # dfx.record's folders beside a record: never a run of their own


def staged(path: Path) -> bool:
    """Whether ``path`` lies in a record being assembled or replaced (``dfx.record``)."""
    return any(part.startswith(STAGING) for part in Path(path).parts)


def read_json(path: Path):
    """A JSON record, or its gzipped copy (``<path>.gz``, as ``results/`` keeps per-episode files)."""
    import gzip

    path = Path(path)
    source = path if path.is_file() else path.with_name(path.name + ".gz")
    try:
        return json.loads(source.read_text() if source == path else gzip.decompress(source.read_bytes()))
    except FileNotFoundError:
        raise
    except (EOFError, OSError, ValueError) as err:  # a truncated gzip, a half-written or garbled file
        raise ConfigError(f"{source} is damaged ({type(err).__name__}: {err}): record the run again "
                          "(`python -m dfx.record <its sweep folder>`) or restore the file from git") from err


def has_json(path: Path) -> bool:
    path = Path(path)
    return path.is_file() or path.with_name(path.name + ".gz").is_file()


def multirun_config(sweep_dir: Path) -> dict:
    """The sweep's ``multirun.yaml`` (the last launch's composed config), {} if it has none."""
    path = Path(sweep_dir) / MULTIRUN
    return (yaml.safe_load(path.read_text()) or {}) if path.is_file() else {}


def read_launches(sweep_dir: Path) -> list[dict] | None:
    """Every launch recorded in ``launches.yaml`` (time, runs), None for sweeps without the file."""
    path = Path(sweep_dir) / LAUNCHES
    return (yaml.safe_load(path.read_text()) or []) if path.is_file() else None


def record_launch(sweep_dir: Path, combos: list[list[str]]) -> None:
    """Append this launch's runs to ``launches.yaml``: Hydra rewrites ``multirun.yaml`` at every launch,
    so a sweep launched in parts (one seed now, the others later) would forget its earlier launches."""
    path = Path(sweep_dir) / LAUNCHES
    path.parent.mkdir(parents=True, exist_ok=True)
    launches = read_launches(sweep_dir) or []
    launches.append({"time": time.strftime("%Y-%m-%dT%H:%M:%S"), "runs": combos})
    path.write_text(yaml.safe_dump(launches, sort_keys=False))
