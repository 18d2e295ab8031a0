"""What one closed-loop evaluation runs (:class:`EvalSpec`) and where its file goes (:class:`Output`).

Built once at the edge (``dfx.evaluate``'s options, ``dfx.train``'s ``eval`` group, ``dfx.reevaluate``),
validated when built, and passed whole to the evaluator; it names its own file and writes its own header,
so a re-evaluation compares like with like.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path

from dfx.config import to_plain
from dfx.errors import ConfigError
from dfx.eval.latency import DEFAULT_MODE, LATENCY_RULE, check_mode
from dfx.rundir import RunDir

# The evaluation protocol's version, recorded in every results file; tables never mix two.
# 1: one noise generator per task, shared by the batch (before 2026-12-18).
# 2: one generator per episode and policy call (episode_generator).
PROTOCOL = 2


@dataclass(frozen=True)
class EvalSpec:
    nfe: int | list[int] | None = None  # None: the run's own NFE settings (its policy's default)
    episodes_per_task: int = 50
    batch_size: int = 50                # episodes of a task stepped together in one policy call
    max_steps: int = 500
    latency: object = None              # an eval.latency setting (dfx.eval.latency); None: the world waits
    latency_mode: str = DEFAULT_MODE    # what the robot does during a call (dfx.eval.rollout)
    control_hz: float | None = None     # the rate latency is charged at; None: the simulator's own

    def __post_init__(self):
        for key in ("episodes_per_task", "batch_size", "max_steps"):
            value = getattr(self, key)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise ConfigError(f"{key}={value!r} must be an integer >= 1")
        check_mode(self.latency_mode, self.control_hz)

    @classmethod
    def of_run(cls, cfg) -> EvalSpec:
        """A training run's own evaluation: its ``eval`` group at its suite's episode length."""
        e = cfg.eval
        return cls(nfe=to_plain(e.nfe), episodes_per_task=e.episodes_per_task, batch_size=e.batch_size,
                   max_steps=cfg.task.max_episode_steps, latency=to_plain(e.get("latency")),
                   latency_mode=e.get("latency_mode", DEFAULT_MODE), control_hz=e.get("control_hz"))

    @property
    def charged(self) -> bool:
        return self.latency not in (None, "none")

    def latency_tag(self) -> str:
        """``measured``, ``25ms``, ``paper``, or a short hash of a latency mapping (file names); ``-async`` and
        ``-<hz>hz`` when not the defaults (sync at the task's own rate)."""
        return latency_tag(self.latency, self.latency_mode, self.control_hz)

    def path(self, run_dir: Path, suite: str, nfes: list[int]) -> Path:
        """Where ``dfx.evaluate`` writes by default: beside the training record, named by these settings."""
        tag = f"-latency_{self.latency_tag()}" if self.charged else ""
        return RunDir(run_dir).eval_path(f"{suite}-nfe{'_'.join(map(str, nfes))}-{self.episodes_per_task}ep{tag}")

    def header(self, suite: str) -> dict:
        """The settings part of a results file (what a re-evaluation compares)."""
        return {
            "protocol": PROTOCOL,
            "suite": suite,
            "episodes_per_task": self.episodes_per_task,
            "max_steps": self.max_steps,
            "batch_size": self.batch_size,
            "latency": self.latency if self.charged else "none",
            **({"latency_mode": self.latency_mode, "control_hz": self.control_hz, "latency_rule": LATENCY_RULE}
               if self.charged else {}),
        }


def latency_tag(latency, latency_mode: str = DEFAULT_MODE, control_hz=None) -> str:
    """:meth:`EvalSpec.latency_tag` of a latency setting (also names ``dfx.reevaluate``'s files)."""
    if isinstance(latency, dict):
        tag = "model" + hashlib.sha1(json.dumps(latency, sort_keys=True).encode()).hexdigest()[:6]
    elif latency in ("measured", "paper", "paper_action", "paper_e2e"):
        tag = str(latency)
    else:
        tag = f"{float(latency):g}ms"
    return tag + (f"-{latency_mode}" if latency_mode != "sync" else "") + (f"-{control_hz:g}hz" if control_hz else "")


@dataclass(frozen=True)
class Output:
    out: str | Path | None = None  # None: the run's results.json or, with reevaluation, EvalSpec.path beside it
    reevaluation: bool = False     # a re-evaluation (its own file), not the training record
    overwrite: bool = True         # False: an existing file is an error
    unfinished: bool = False       # evaluate the checkpoint of a run still training (a file named by its step)
    tensorboard: bool = True       # log the scalars and the chunk figure into the run's TensorBoard
    run_state: str | None = None   # the run's state when the caller knows it (dfx.train's own evaluation)


def camera_of(task_cfg) -> tuple[int, str]:
    """(size, camera) of a suite's frames: ``task.image_size`` and ``task.camera`` (Meta-World's corner)."""
    if not task_cfg.get("image_size"):
        raise ConfigError(f"the policy reads camera frames, but task={task_cfg.name} has no task.image_size: "
                          "evaluate it on the pixel suite it was trained on")
    return int(task_cfg.image_size), str(task_cfg.get("camera") or "corner")
