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
import time
from pathlib import Path

import hydra
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig

from dfx.atomic import write_text
from dfx.config import CONF_DIR, check_overrides, to_plain, validate_train_config
from dfx.errors import BusyError, report_errors
from dfx.eval.spec import EvalSpec, Output
from dfx.locks import path_lock
from dfx.run_identity import trained_otherwise
from dfx.rundir import LOCK, RunDir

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
    if run_dir.is_dir() and {p.name for p in run_dir.iterdir()} <= {".hydra", "train.log", LOCK}:
        shutil.rmtree(run_dir, ignore_errors=True)
        parent = run_dir.parent  # the <overrides> level above seed=<s>, if nothing else is in it
        if parent.is_dir() and not any(parent.iterdir()):
            parent.rmdir()


def write_hydra_files(cfg: DictConfig, run_dir: Path) -> None:
    """``.hydra/{config,hydra,overrides}.yaml``, as Hydra would write them (conf/train.yaml sets
    ``hydra.output_subdir: null`` so that Hydra writes nothing before the run's lock is held)."""
    from omegaconf import OmegaConf

    hydra_cfg = HydraConfig.get()
    folder = run_dir / ".hydra"
    write_text(folder / "config.yaml", OmegaConf.to_yaml(cfg))
    write_text(folder / "hydra.yaml", OmegaConf.to_yaml(OmegaConf.create({"hydra": hydra_cfg})))
    write_text(folder / "overrides.yaml", OmegaConf.to_yaml(hydra_cfg.overrides.task))


def unapplied_eval_settings(cfg: DictConfig, record: RunDir) -> list[str]:
    """Lines naming the ``eval.*`` settings of this launch that the finished run's evaluation did not use,
    and the command that evaluates with them (a relaunch never re-evaluates)."""
    from omegaconf import OmegaConf

    if not record.config_path.is_file():
        return []
    used = to_plain(OmegaConf.load(record.config_path).get("eval")) or {}
    asked = to_plain(cfg.get("eval")) or {}
    differ = [k for k in sorted(asked) if asked.get(k) != used.get(k)]
    if not differ:
        return []
    shown = ", ".join(f"eval.{k}={asked[k]} (run used {used.get(k)})" for k in differ)
    cli = " ".join(f"{k}={str(asked[k]).replace(' ', '')}" for k in differ)  # dfx.evaluate takes eval's names
    return [
        f"warning: not applied to this finished run: {shown}",
        f"  to evaluate with them: python -m dfx.evaluate ckpt='{record.last_checkpoint}' {cli}",
    ]


def run(cfg: DictConfig, run_dir: Path) -> None:
    from dfx.training.run import train

    record = RunDir(run_dir)
    if record.done:
        metrics = record.read_metrics()
        print(f"already finished (delete {run_dir} to run it again):\n{summary_table(metrics)}")

        differ = trained_otherwise(cfg, record.config_path, skip=("eval",))  # eval: unapplied_eval_settings
        if differ:  # e.g. a preset's lr changed since: tables list the run as stale until it is trained again
            print(f"warning: this finished run was trained otherwise than this launch trains it ({'; '.join(differ)}):"
                  f" delete {run_dir} to train it again")
        for line in unapplied_eval_settings(cfg, record):
            print(line)
        return
    write_hydra_files(cfg, run_dir)  # only now, under the run's lock: a refused launch never rewrites them
    metrics = train(cfg, run_dir)
    if not metrics["is_global_zero"]:
        return  # under DDP only rank 0 evaluates and writes the run's records
    if cfg.task.env is not None and cfg.eval.episodes_per_task > 0:
        from dfx.eval.checkpoint_eval import evaluate_checkpoint
        from dfx.eval.records import without_episode_details

        started = time.time()
        # run_state: training has just ended in this process, which holds the run's lock
        results = evaluate_checkpoint(metrics["checkpoint"], EvalSpec.of_run(cfg), cfg.task,
                                      Output(run_state="finished"))
        metrics["eval"] = {nfe: without_episode_details(r) for nfe, r in results["by_nfe"].items()}
        metrics["eval_wall_s"] = time.time() - started  # with train_wall_s: what the run cost (dfx.queue)
    record.write_metrics(metrics)
    record.mark_done()
    print(summary_table(metrics))


@hydra.main(config_path=CONF_DIR, config_name="train", version_base="1.3")
@report_errors
def main(cfg: DictConfig) -> None:
    from dfx.training.run import launcher_rank

    run_dir = Path(HydraConfig.get().runtime.output_dir)
    try:
        validate_train_config(cfg)
        check_overrides(cfg, list(HydraConfig.get().overrides.task))
        from dfx.policies.contract import check_method_contract
        from dfx.training.memory import check_fits

        # before any data: a preset missing a key, a policy that cannot count itself, a run that cannot fit
        check_fits(cfg, check_method_contract(cfg))
        if launcher_rank() != 0:  # a DDP worker: rank 0 holds the run directory's lock
            return run(cfg, run_dir)
        with path_lock(RunDir(run_dir).lock_path, f"run directory {run_dir}", wait=False):
            run(cfg, run_dir)
    except BusyError:
        raise  # the directory is another process's: leave it alone
    except Exception:
        remove_if_nothing_written(run_dir)
        raise

