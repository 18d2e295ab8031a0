"""Evaluate a checkpoint: closed-loop rollouts → a results file, TensorBoard scalars and a chunk figure
(``dfx.eval.chunk_paths``).

The library behind ``python -m dfx.evaluate`` (and the end-of-training evaluation of ``dfx.train``,
and ``dfx.reevaluate``). The training run's own record is ``<run dir>/results.json``; a re-evaluation
writes ``<run dir>/evals/<suite>-nfe<...>-<N>ep[-latency_<setting>].json`` beside it.
"""

from __future__ import annotations

import logging
from pathlib import Path

from omegaconf import OmegaConf

from dfx.atomic import check_writable, write_json
from dfx.config import checked_nfes, to_plain
from dfx.errors import CheckpointError, ConfigError
from dfx.eval.closed_loop import evaluate_policy, nfe_list
from dfx.eval.latency import parse
from dfx.eval.spec import EvalSpec, Output, camera_of
from dfx.locks import path_lock
from dfx.policies.checkpoint import check_compatible, load_policy
from dfx.rundir import RunDir

log = logging.getLogger("dfx.evaluate")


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


def is_final(state: str | None, step: int | None, max_steps: int | None) -> bool:
    """Whether a checkpoint's evaluation is its run's: not while it trains, nor of a run stopped before its
    last step (a run whose training ended but whose evaluation did not, or a run outside dfx.train's
    folders, is)."""
    if state == "training":
        return False
    if state == "stopped" and step is not None and max_steps is not None:
        return step >= max_steps
    return True


def evaluation_settings(results: dict) -> dict:
    """What decides a results file's numbers: two files with equal settings answer the same request."""
    keys = ("protocol", "suite", "episodes_per_task", "max_steps", "latency", "latency_mode", "control_hz",
            "global_step")
    settings = {k: results.get(k) for k in keys}
    if results.get("latency", "none") != "none":  # files from before the rule was recorded rounded
        settings["latency_rule"] = results.get("latency_rule", "round")
    settings["nfe"] = sorted(int(n) for n in results.get("by_nfe", {}))
    if results.get("latency") == "measured":  # the charge depends on the batch's call time
        settings["batch_size"] = results.get("batch_size")
    return settings


def describe_settings(settings: dict) -> str:
    return ", ".join(f"{k}={v}" for k, v in settings.items() if v is not None)


def check_model_matches_run(cfg, ckpt, record: RunDir) -> None:
    """A checkpoint in a run directory must be that run's: its model settings equal the run's config.yaml."""
    from omegaconf import OmegaConf

    if not record.config_path.is_file():
        return
    run_model = to_plain(OmegaConf.load(record.config_path).get("model")) or {}
    ckpt_model = to_plain(cfg.get("model")) or {}
    differ = sorted(k for k in set(run_model) | set(ckpt_model) if run_model.get(k) != ckpt_model.get(k))
    if differ:
        shown = "; ".join(f"model.{k}: checkpoint {ckpt_model.get(k)!r}, run {run_model.get(k)!r}" for k in differ[:4])
        raise CheckpointError(
            f"{ckpt} is not a checkpoint of the run it lies in ({record.config_path} differs: {shown}): "
            "evaluate it where it was trained, or pass out=<file> outside that run directory"
        )


def evaluate_checkpoint(ckpt, spec: EvalSpec | None = None, task_cfg=None, output: Output | None = None) -> dict:
    """Roll out ``ckpt`` as ``spec`` says (on ``task_cfg``, by default the run's suite) and write the results
    to ``output.out``; without it, to the run's ``results.json`` (the training record) or, with
    ``output.reevaluation``, to ``spec.path`` beside it.

    ``spec`` was checked when built; the rest is checked before any rollout. With ``output.overwrite=False``
    an existing file is an error. The file is written whole or not at all (temporary name, then rename)
    under a lock that refuses a second evaluation into the same file. A checkpoint of a run that is still
    training is evaluated only with ``output.unfinished``; the file records the checkpoint's global step and
    the run's state (``output.run_state`` when the caller knows it, e.g. dfx.train's own evaluation).
    """
    spec, output = spec or EvalSpec(), output or Output()
    policy, cfg = load_policy(ckpt)
    task_cfg = task_cfg if task_cfg is not None else cfg.task
    check_compatible(cfg, task_cfg)
    record = RunDir.of_checkpoint(ckpt)  # the one place the run is found from its checkpoint's path
    check_model_matches_run(cfg, ckpt, record)
    nfes = nfe_list(checked_nfes(spec.nfe, cfg.model.method, key="nfe", cfg=cfg), policy.default_nfe)
    for n in nfes:  # a latency setting that cannot be charged fails before any rollout
        parse(spec.latency, cfg.model.method, n)
    state = output.run_state or record.state()
    step = getattr(policy, "global_step", None)
    final = is_final(state, step, OmegaConf.select(cfg, "trainer.max_steps", default=None))
    if not final and not output.unfinished:
        why = "is still training" if state == "training" else "was stopped before its last step"
        raise ConfigError(
            f"{ckpt} belongs to a run that {why} (checkpoint at step {step}): its numbers would not be the "
            "run's. Wait for the run to finish (a stopped run resumes when relaunched), or pass unfinished=true "
            "to evaluate this mid-training checkpoint (its file is then named by its step and says so)"
        )
    if output.out:
        out = Path(output.out)
    elif output.reevaluation or not final:  # a mid-training evaluation never takes the final one's name
        out = spec.path(record.path, task_cfg.name, nfes)
        out = out if final else out.with_name(f"{out.stem}-step{step}{out.suffix}")
    else:
        out = record.results_path
    check_writable(out.parent, f"out={out}")
    with path_lock(out.parent / f".{out.name}.lock", f"results file {out}", wait=False):
        if out.exists() and not output.overwrite:
            raise ConfigError(f"{out} exists: pass overwrite=true to replace it, or out=<another file>")
        results = {
            "checkpoint": str(ckpt),
            "global_step": step,
            "run_state": state,
            "final": final,  # False: a mid-training checkpoint's numbers, which no table reads as the run's
            "model": cfg.model.name,
            "method": cfg.model.method,
            **spec.header(task_cfg.name),
            "by_nfe": {},
        }
        for n in nfes:
            log.info(
                "evaluating %s at NFE=%d on %s (%d episodes per task)", cfg.model.name, n, task_cfg.name,
                spec.episodes_per_task,
            )
            results["by_nfe"][str(n)] = evaluate_policy(
                policy, list(task_cfg.tasks), spec, n, env=task_cfg.env,
                env_options=to_plain(task_cfg.get("env_options")),
                image=camera_of(task_cfg) if policy.image_keys else None,
            )
        write_json(out, results)
    log.info("wrote %s", out)
    if output.tensorboard and Path(ckpt).is_file():  # a LeRobot checkpoint folder has no dfx TensorBoard run
        from dfx.eval.chunk_paths import chunk_figure  # matplotlib: only the figure draws

        log_to_tensorboard(record.path / "tensorboard", results, step or 0, chunk_figure(policy, cfg, nfes))
    return results
