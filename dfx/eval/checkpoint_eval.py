"""Evaluate a checkpoint: closed-loop rollouts → a results file, TensorBoard scalars and a chunk figure.

The library behind ``python -m dfx.evaluate`` (and the end-of-training evaluation of ``dfx.train``,
and ``dfx.reevaluate``). The training run's own record is ``<run dir>/results.json``; a re-evaluation
writes ``<run dir>/evals/<suite>-nfe<...>-<N>ep[-latency_<setting>].json`` beside it.
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

import numpy as np
import torch

from dfx.config import to_plain
from dfx.rundir import RunDir

log = logging.getLogger("dfx.evaluate")


def demo_chunks(cfg, n: int = 6, seed: int = 0):
    """A few demonstration chunks (states, actions, instructions) of the checkpoint's dataset, or None."""
    from dfx.data.datamodule import open_dataset
    from dfx.data.demos import default_root, demo_settings

    root = Path(cfg.data.root) if cfg.data.root else default_root(cfg.paths.data_dir, demo_settings(cfg.task))
    try:
        meta = open_dataset(root).meta
    except FileNotFoundError:
        log.info("no dataset at %s: skipping the chunk figure", root)
        return None
    ds = open_dataset(root, {"action": [i / meta.fps for i in range(cfg.data.horizon)]})
    items = []
    for i in np.random.default_rng(seed).permutation(len(ds)):  # whole chunks only (no padding)
        item = ds[int(i)]
        if not item["action_is_pad"].any():
            items.append(item)
        if len(items) == n:
            break
    return (
        torch.stack([it["observation.state"] for it in items]),
        torch.stack([it["action"] for it in items]),
        [it["task"] for it in items],
    )


def chunk_figure(policy, cfg, nfes: list[int]):
    from dfx.eval.plots import chunk_paths_figure

    chunks = demo_chunks(cfg)
    if chunks is None:
        return None
    state, actions, tasks = chunks
    preds = {}
    for n in nfes:
        g = torch.Generator().manual_seed(0)
        preds[f"{policy.method}@{n}"] = policy.predict_chunk(state, tasks, nfe=n, generator=g).numpy()
    return chunk_paths_figure(actions.numpy(), preds, titles=[t[:40] for t in tasks])


def log_to_tensorboard(log_dir: Path, results: dict, step: int, figure=None) -> None:
    from torch.utils.tensorboard import SummaryWriter

    writer = SummaryWriter(log_dir=str(log_dir))
    for nfe, r in results["by_nfe"].items():
        writer.add_scalar(f"eval/success_nfe{nfe}", r["success"], step)
        writer.add_scalar(f"eval/policy_call_ms_nfe{nfe}", r["policy_call_ms"], step)
        for task, t in r["tasks"].items():
            writer.add_scalar(f"eval_task_nfe{nfe}/{task}", t["success"], step)
    if figure is not None:
        writer.add_figure("eval/chunk_paths", figure, step)
    writer.close()


def reevaluation_path(run_dir: Path, suite: str, nfes: list[int], episodes_per_task: int, latency=None) -> Path:
    """Where ``dfx.evaluate`` writes by default: beside the training record, named by its settings."""
    tag = "" if latency in (None, "none") else f"-latency_{latency_tag(latency)}"
    return RunDir(run_dir).eval_path(f"{suite}-nfe{'_'.join(map(str, nfes))}-{episodes_per_task}ep{tag}")


def latency_tag(latency) -> str:
    """``measured``, ``25ms``, ``paper``, or a short hash of a latency mapping (file names)."""
    if isinstance(latency, dict):
        import hashlib

        return "model" + hashlib.sha1(json.dumps(latency, sort_keys=True).encode()).hexdigest()[:6]
    return str(latency) if latency in ("measured", "paper") else f"{float(latency):g}ms"


def evaluate_checkpoint(
    ckpt,
    task_cfg=None,
    nfe=None,
    episodes_per_task: int = 50,
    batch_size: int = 50,
    max_steps: int = 500,
    out=None,
    tensorboard: bool = True,
    overwrite: bool = True,
    reevaluation: bool = False,
    latency=None,
) -> dict:
    """Roll out ``ckpt`` and write the results to ``out``; without ``out``, to the run's ``results.json``
    (the training record) or, with ``reevaluation``, to :func:`reevaluation_path` beside it.

    Every argument is checked before any rollout; with ``overwrite=False`` an existing ``out`` is an error.
    """
    from dfx.config import ConfigError, checked_nfes
    from dfx.eval.closed_loop import PROTOCOL, evaluate_policy, nfe_list
    from dfx.policies.checkpoint import check_compatible, load_policy

    for key, value in (("episodes_per_task", episodes_per_task), ("batch_size", batch_size), ("max_steps", max_steps)):
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise ConfigError(f"{key}={value!r} must be an integer >= 1")
    policy, cfg = load_policy(ckpt)
    task_cfg = task_cfg if task_cfg is not None else cfg.task
    check_compatible(cfg, task_cfg)
    nfes = nfe_list(checked_nfes(nfe, cfg.model.method, key="nfe"), policy.default_nfe)
    from dfx.eval.latency import parse

    for n in nfes:  # a latency setting that cannot be charged fails before any rollout
        parse(latency, cfg.model.method, n)
    if out:
        out = Path(out)
    elif reevaluation:
        out = reevaluation_path(RunDir.of_checkpoint(ckpt).path, task_cfg.name, nfes, episodes_per_task, latency)
    else:
        out = RunDir.of_checkpoint(ckpt).results_path
    if out.exists() and not overwrite:
        raise ConfigError(f"{out} exists: pass overwrite=true to replace it, or out=<another file>")
    results = {
        "protocol": PROTOCOL,
        "checkpoint": str(ckpt),
        "model": cfg.model.name,
        "method": cfg.model.method,
        "suite": task_cfg.name,
        "episodes_per_task": episodes_per_task,
        "max_steps": max_steps,
        "latency": latency if latency is not None else "none",
        "by_nfe": {},
    }
    for n in nfes:
        log.info(
            "evaluating %s at NFE=%d on %s (%d episodes per task)", cfg.model.name, n, task_cfg.name, episodes_per_task
        )
        results["by_nfe"][str(n)] = evaluate_policy(
            policy, list(task_cfg.tasks), episodes_per_task, n, batch_size, max_steps, latency,
            to_plain(task_cfg.get("env_options")),
        )
    run_dir = RunDir.of_checkpoint(ckpt).path
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(results, indent=2))
    log.info("wrote %s", out)
    if tensorboard and Path(ckpt).is_file():  # a LeRobot checkpoint folder has no dfx TensorBoard run
        step = int(torch.load(ckpt, map_location="cpu", weights_only=False).get("global_step", 0))
        log_to_tensorboard(run_dir / "tensorboard", results, step, chunk_figure(policy, cfg, nfes))
    return results
