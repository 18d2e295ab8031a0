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

from dfx.config import CONF_DIR, compose_config, to_plain
from dfx.rundir import RunDir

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

    def leaves(prefix, node):
        if isinstance(node, dict):
            return {k: v for key, sub in node.items() for k, v in leaves(f"{prefix}.{key}", sub).items()}
        return {} if prefix in NOT_TRAINING else {prefix: node}

    absent = object()  # a key the config does not have (one added since it was written) is left out, not None
    flat = {}
    for key in TRAINING_KEYS:
        if (node := OmegaConf.select(cfg, key, default=absent)) is not absent:
            flat |= leaves(key, to_plain(node))
    return flat


def differences(theirs: dict, ours: dict) -> list[str]:
    """``key: value there, value here`` for each training key where two ``training_of`` dicts disagree."""
    return [f"{k}: {theirs.get(k, '(absent)')!r} there, {ours.get(k, '(absent)')!r} here"
            for k in sorted(ours.keys() | theirs.keys()) if ours.get(k) != theirs.get(k)]


def with_added_keys(theirs: dict, ours: dict, defaults) -> dict:
    """A finished run's training (``theirs``) with each key added to dfx since it trained (``ours`` has it,
    ``theirs`` not) at its default, ``defaults()`` (called only then): keys are added at the value that
    keeps older runs' numbers, so that is what the run's code did."""
    missing = ours.keys() - theirs.keys()
    if not missing:
        return theirs
    filled = defaults()
    return {**{k: filled[k] for k in missing if k in filled}, **theirs}


def run_defaults(config: Path) -> dict:
    """``training_of`` plain ``conf/train.yaml`` composed with the finished run's own overrides (its
    ``.hydra/overrides.yaml``) on its suite: what a key no sweep had set yet did when that run trained."""
    from omegaconf import OmegaConf

    overrides = RunDir(Path(config).parent).overrides() or []
    suite = OmegaConf.select(OmegaConf.load(config), "task.name")
    if suite and not any(o.startswith("task=") for o in overrides):
        overrides = [*overrides, f"task={suite}"]  # a sweep that sets its suite in its defaults list
    return training_of(compose_config("train", overrides))


def trained_otherwise(cfg, config: Path, skip: tuple[str, ...] = ()) -> list[str]:
    """How the finished run whose resolved config is ``config`` was trained otherwise than ``cfg`` (a launch's
    config) trains it, minus keys under ``skip``; nothing where ``config`` is missing. The same comparison the
    tables make (``dfx.report.runs.training_differences``): a key added since counts at its default."""
    from omegaconf import OmegaConf

    if not Path(config).is_file():
        return []
    ours = training_of(cfg)
    theirs = with_added_keys(training_of(OmegaConf.load(config)), ours, lambda: run_defaults(config))
    kept = tuple(f"{p}." for p in skip)
    return differences({k: v for k, v in theirs.items() if not k.startswith(kept)},
                       {k: v for k, v in ours.items() if not k.startswith(kept)})
