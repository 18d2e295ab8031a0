"""``python -m dfx.train [overrides]``: train one run (or a ``-m`` sweep), evaluate it, write metrics.json.

Examples::

    python -m dfx.train                                  # default: DF on MT10, CPU preset
    python -m dfx.train model=fm_small                   # the flow-matching baseline
    python -m dfx.train model=df_5b shared_layers=2 --cfg job
    python -m dfx.train -m alpha=0.3,0.5,0.7
"""

from __future__ import annotations

import logging
import shutil
from pathlib import Path

import hydra
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig

from dfx.config import CONF_DIR, to_plain, validate_train_config
from dfx.errors import BusyError, report_errors
from dfx.rundir import RunDir

log = logging.getLogger("dfx.train")


def summary_table(metrics: dict) -> str:
    lines = [
        f"run      {metrics['run_dir']}",
        f"model    {metrics['model']} ({metrics['method']}), "
        f"{metrics['params']['total']:,} parameters, {metrics['global_step']} steps, "
        f"{metrics['train_step_ms_median'] or float('nan'):.1f} ms/step",
    ]
    for nfe, ev in (metrics.get("eval") or {}).items():
        lo, hi = ev["success_ci95"]
        lines.append(
            f"success  NFE={nfe}: {ev['success']:.3f} [{lo:.3f}, {hi:.3f}] over "
            f"{ev['episodes']} episodes ({ev['policy_call_ms']:.1f} ms per policy call)"
        )
        for task, t in ev["tasks"].items():
            lines.append(f"  {task:<28} {t['success']:.2f}  ({t['successes']}/{t['episodes']})")
    return "\n".join(lines)


def remove_if_nothing_written(run_dir: Path) -> None:
    """A run that failed before any work leaves no directory behind (only Hydra's own files were there)."""
    if run_dir.is_dir() and {p.name for p in run_dir.iterdir()} <= {".hydra", "train.log", ".lock"}:
        shutil.rmtree(run_dir, ignore_errors=True)
        parent = run_dir.parent  # the <overrides> level above seed=<s>, if nothing else is in it
        if parent.is_dir() and not any(parent.iterdir()):
            parent.rmdir()


def run(cfg: DictConfig, run_dir: Path) -> None:
    from dfx.training.run import train

    record = RunDir(run_dir)
    if record.done:
        metrics = record.read_metrics()
        print(f"already finished (delete {run_dir} to run it again):\n{summary_table(metrics)}")
        return
    metrics = train(cfg, run_dir)
    if not metrics["is_global_zero"]:
        return  # under DDP only rank 0 evaluates and writes the run's records
    if cfg.task.env is not None and cfg.eval.episodes_per_task > 0:
        from dfx.eval.checkpoint_eval import evaluate_checkpoint
        from dfx.eval.closed_loop import without_episode_details

        results = evaluate_checkpoint(
            metrics["checkpoint"],
            cfg.task,
            cfg.eval.nfe,
            cfg.eval.episodes_per_task,
            cfg.eval.batch_size,
            cfg.task.max_episode_steps,
            latency=to_plain(cfg.eval.get("latency")),
        )
        metrics["eval"] = {nfe: without_episode_details(r) for nfe, r in results["by_nfe"].items()}
    record.write_metrics(metrics)
    record.mark_done()
    print(summary_table(metrics))


@hydra.main(config_path=CONF_DIR, config_name="train", version_base="1.3")
@report_errors
def main(cfg: DictConfig) -> None:
    from dfx.locks import path_lock
    from dfx.training.run import launcher_rank

    run_dir = Path(HydraConfig.get().runtime.output_dir)
    try:
        validate_train_config(cfg)
        if launcher_rank() != 0:  # a DDP worker: rank 0 holds the run directory's lock
            return run(cfg, run_dir)
        with path_lock(run_dir / ".lock", f"run directory {run_dir}", wait=False):
            run(cfg, run_dir)
    except BusyError:
        raise  # the directory is another process's: leave it alone
    except Exception:
        remove_if_nothing_written(run_dir)
        raise


if __name__ == "__main__":
    main()
