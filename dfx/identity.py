"""What makes two runs the same run, in one place.

- A run's directory (and a table's row) is its command-line overrides minus ``exclude_keys``: the one
  list is ``hydra.job.config.override_dirname.exclude_keys`` in ``conf/train.yaml`` (Hydra reads it there;
  :func:`excluded_keys` reads the same list). The seed becomes its own path level.
- A table row averages over seeds and puts the suite in a column (``NOT_IDENTITY``); a run without a
  ``task=`` override trained the default suite (:func:`default_suite`, ``conf/train.yaml``'s defaults).
- Resuming needs the same architecture (``ARCHITECTURE_KEYS``); letting another sweep's run stand for a
  row needs the same training (``TRAINING_KEYS``, minus ``NOT_TRAINING``).
"""

from __future__ import annotations

import functools
from pathlib import Path

NOT_IDENTITY = ("seed", "task")  # the seed is averaged over; the task (suite) is a column
ARCHITECTURE_KEYS = ("model.name", "model.method", "shared_layers", "order.name", "comm.branch_comm")
# What decides a run's numbers: the method, its data, the step budget, the evaluation. Trainer and
# logger plumbing, paths and table presentation are left out (their names changed over time while
# training stayed bit-identical, RESULTS.md "Structure").
TRAINING_KEYS = (
    "model", "order", "comm", "source", "task", "data", "seed", "shared_layers", "alpha",
    "train_source", "eval", "trainer.max_steps", "trainer.precision", "trainer.gradient_clip_val",
)
NOT_TRAINING = ("model.scale",)  # the scale's name, read by dfx.bench to build twins (added later)


@functools.cache
def _train_yaml() -> dict:
    import yaml

    from dfx.config import CONF_DIR

    return yaml.safe_load((Path(CONF_DIR) / "train.yaml").read_text())


def excluded_keys() -> tuple[str, ...]:
    """``conf/train.yaml``'s ``exclude_keys``: overrides that never change which run it is."""
    return tuple(_train_yaml()["hydra"]["job"]["config"]["override_dirname"]["exclude_keys"])


def default_suite() -> str:
    """The suite a run trains without ``task=`` (``conf/train.yaml``'s defaults list)."""
    return next(d["task"] for d in _train_yaml()["defaults"] if isinstance(d, dict) and "task" in d)


def training_of(cfg) -> dict:
    """``TRAINING_KEYS`` of a config, resolved, as flat ``a.b.c: value`` leaves."""
    from omegaconf import OmegaConf

    from dfx.config import to_plain

    def leaves(prefix, node):
        if isinstance(node, dict):
            return {k: v for key, sub in node.items() for k, v in leaves(f"{prefix}.{key}", sub).items()}
        return {} if prefix in NOT_TRAINING else {prefix: node}

    flat = {}
    for key in TRAINING_KEYS:
        flat |= leaves(key, to_plain(OmegaConf.select(cfg, key)))
    return flat


def differences(theirs: dict, ours: dict) -> list[str]:
    """``key: value there, value here`` for each training key where two ``training_of`` dicts disagree."""
    return [f"{k}: {theirs.get(k, '(absent)')!r} there, {ours.get(k, '(absent)')!r} here"
            for k in sorted(ours.keys() | theirs.keys()) if ours.get(k) != theirs.get(k)]


def trained_otherwise(cfg, config: Path, skip: tuple[str, ...] = ()) -> list[str]:
    """How the finished run whose resolved config is ``config`` was trained otherwise than ``cfg`` (a launch's
    config) trains it: keys both know, minus those under ``skip``; nothing where ``config`` is missing."""
    from omegaconf import OmegaConf

    if not Path(config).is_file():
        return []
    ours, theirs = training_of(cfg), training_of(OmegaConf.load(config))
    shared = [k for k in theirs.keys() & ours.keys() if not k.startswith(tuple(f"{p}." for p in skip))]
    return differences({k: theirs[k] for k in shared}, {k: ours[k] for k in shared})
