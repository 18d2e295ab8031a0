"""One training run in one run directory: data → policy → Lightning fit → checkpoint → metrics.

Relaunching the same command finds the same run directory (``dfx.rundir``: its files) and resumes
from its last checkpoint.
"""

from __future__ import annotations

import logging
import os
import sys
import time
from pathlib import Path

import lightning as L
from lightning.pytorch.utilities.exceptions import SIGTERMException
from omegaconf import DictConfig, OmegaConf

from dfx.config import PROJECT_DIR
from dfx.data.datamodule import ChunkDataModule, make_datamodule  # noqa: F401 - make_datamodule re-exported
from dfx.data.root import dataset_root  # noqa: F401 - re-exported (tests, older callers)
from dfx.errors import CheckpointError, ConfigError
from dfx.methods import method
from dfx.policies.checkpoint import read_checkpoint
from dfx.policies.parameters import parameter_report
from dfx.run_environment import record_commit, record_environment
from dfx.run_identity import ARCHITECTURE_KEYS
from dfx.rundir import COMMIT, RunDir
from dfx.threads import choose_threads
from dfx.training.module import PolicyModule

log = logging.getLogger(__name__)


def launcher_rank() -> int:
    """This process's rank as its launcher (torchrun, SLURM, Lightning's DDP) set it; 0 when alone."""
    for key in ("RANK", "SLURM_PROCID", "NODE_RANK", "LOCAL_RANK"):
        if int(os.environ.get(key) or 0) != 0:
            return int(os.environ[key])
    return 0


def resume_path(cfg: DictConfig, run_dir: Path) -> str | None:
    if cfg.ckpt_path in (None, "null"):
        return None
    if cfg.ckpt_path == "last":
        last = RunDir(run_dir).last_checkpoint
        return str(last) if last.is_file() else None
    if not Path(cfg.ckpt_path).is_file():
        raise ConfigError(f"ckpt_path={cfg.ckpt_path} does not exist (use ckpt_path=last or null, or an existing file)")
    return str(cfg.ckpt_path)




def checked_checkpoint_step(path: str, cfg: DictConfig | None = None) -> int:
    """Global step stored in a checkpoint; a clear error (nothing deleted) if it cannot be read or
    holds another model than ``cfg`` builds."""
    fix = "Nothing was deleted: move it away to start this run afresh, or pass ckpt_path=<another checkpoint>."
    try:
        ckpt = read_checkpoint(path)
    except CheckpointError as err:
        raise CheckpointError(f"cannot resume from {path}: {err}. {fix}") from err
    if not isinstance(ckpt.get("global_step"), int):
        raise CheckpointError(f"cannot resume from {path}: the checkpoint records no global step. {fix}")
    step = int(ckpt["global_step"])
    held = (ckpt.get("hyper_parameters") or {}).get("cfg")
    if cfg is not None and held is not None:
        held = OmegaConf.create(held)
        differ = [k for k in ARCHITECTURE_KEYS if OmegaConf.select(held, k) != OmegaConf.select(cfg, k)]
        if differ:
            have = ", ".join(f"{k}={OmegaConf.select(held, k)}" for k in ARCHITECTURE_KEYS)
            want = ", ".join(f"{k}={OmegaConf.select(cfg, k)}" for k in differ)
            raise CheckpointError(
                f"cannot resume from {path}: it holds {have}; this run asks for {want}. "
                "Pass the checkpoint's own settings, or another ckpt_path=."
            )
    return step


class _DropNoise(logging.Filter):
    """Lightning's advertising tip and similar lines say nothing about the run."""

    NOISE = ("litlogger", "LitLogger")

    def filter(self, record: logging.LogRecord) -> bool:
        return not any(n in record.getMessage() for n in self.NOISE)


def quiet_lightning() -> None:
    """One copy of each Lightning message (through the root/Hydra handlers), minus the noise."""
    import warnings

    for name in ("lightning", "lightning.pytorch", "lightning.fabric"):
        logger = logging.getLogger(name)
        for handler in list(logger.handlers):
            logger.removeHandler(handler)
        logger.propagate = True
        logger.addFilter(_DropNoise())
    for name in ("lightning.pytorch.utilities.rank_zero", "lightning.fabric.utilities.rank_zero"):
        logging.getLogger(name).addFilter(_DropNoise())
    warnings.filterwarnings("ignore", message=".*isinstance\\(treespec, LeafSpec\\).*")
    warnings.filterwarnings("ignore", message=".*smaller than the logging interval.*")


def make_strategy(cfg: DictConfig):
    """DDP needs find_unused_parameters only when a branch is idle (orders d2d and c2c train one branch)."""
    strategy = cfg.trainer.strategy

    if strategy == "ddp" and method(cfg.model.method).df_knobs and cfg.order.name != "d2c":
        from lightning.pytorch.strategies import DDPStrategy

        log.info("order=%s trains one branch only: DDP with find_unused_parameters=True", cfg.order.name)
        return DDPStrategy(find_unused_parameters=True)
    return strategy


def make_plugins() -> list:
    """Under SLURM (launcher=slurm) Lightning reads the job's environment; submitit owns the requeue."""
    from lightning.fabric.plugins.environments import SLURMEnvironment

    return [SLURMEnvironment(auto_requeue=False)] if SLURMEnvironment.detect() else []


def make_callbacks(cfg: DictConfig, run_dir: Path) -> dict[str, L.Callback]:
    """``conf/callbacks``, instantiated in order; the checkpoint callback writes into the run directory."""
    from hydra.utils import instantiate

    here = {"checkpoint": {"dirpath": str(RunDir(run_dir).checkpoints_dir)}}
    return {name: instantiate(spec, **here.get(name, {})) for name, spec in cfg.callbacks.items()}


def make_trainer(cfg: DictConfig, run_dir: Path, callbacks: list) -> L.Trainer:
    """``conf/trainer`` (Lightning's arguments) instantiated with what only the run knows: its logger and
    callbacks, its directory, the DDP strategy of one-branch orders and the SLURM plugin."""
    from hydra.utils import instantiate

    return instantiate(
        cfg.trainer,
        strategy=make_strategy(cfg),
        plugins=make_plugins(),
        logger=instantiate(cfg.logger, save_dir=str(run_dir)),
        callbacks=callbacks,
        enable_progress_bar=True,  # the progress callback draws a bar or, with enable_progress_bar=false, a log line
        default_root_dir=str(run_dir),
    )


def make_module(cfg: DictConfig, data: ChunkDataModule) -> PolicyModule:
    """The policy inside its LightningModule, normalizers fitted on the training episodes."""
    module = PolicyModule(OmegaConf.to_container(cfg, resolve=True))
    module.policy.fit_normalizers(*data.train_states_and_actions())
    return module


def train(cfg: DictConfig, run_dir: Path) -> dict:
    """Train (or resume) the run in ``run_dir`` and return its metrics (also written to metrics.json)."""
    from lightning.pytorch.utilities import rank_zero_only

    run_dir = Path(run_dir)
    start = time.time()
    _, note = choose_threads(apply=False)  # training keeps its thread count (reproducibility); warns
    (log.warning if "oversubscribe" in note else log.info)("training with %s", note)
    L.seed_everything(cfg.seed, workers=True, verbose=False)
    root = dataset_root(cfg)
    ckpt = resume_path(cfg, run_dir)
    resumed_from = checked_checkpoint_step(ckpt, cfg) if ckpt else None
    run_dir.mkdir(parents=True, exist_ok=True)
    if rank_zero_only.rank == 0:
        RunDir(run_dir).config_path.write_text(OmegaConf.to_yaml(cfg, resolve=True))
        record_environment(RunDir(run_dir).environment_path)
        record_commit(RunDir(run_dir).path / COMMIT, PROJECT_DIR)
    data = make_datamodule(cfg, root)
    module = make_module(cfg, data)
    if resumed_from is not None:
        log.info("resuming %s from step %d", ckpt, resumed_from)
    callbacks = make_callbacks(cfg, run_dir)
    quiet_lightning()
    trainer = make_trainer(cfg, run_dir, list(callbacks.values()))
    try:
        trainer.fit(module, datamodule=data, ckpt_path=ckpt)
    except SIGTERMException:
        # Lightning ends a fit that got SIGTERM (`kill`, a cluster's preemption) with SystemExit() (status 0):
        # a queue or scheduler would take the unfinished run for a finished one
        print("terminated (SIGTERM): the run is not finished and was not evaluated; run the same "
              "command again to resume it from its last checkpoint", file=sys.stderr, flush=True)
        raise SystemExit(143) from None
    last = RunDir(run_dir).last_checkpoint
    trainer.save_checkpoint(str(last), weights_only=False)
    final = {k: float(v) for k, v in trainer.callback_metrics.items()}
    metrics = {
        "run_dir": str(run_dir),
        "model": cfg.model.name,
        "method": cfg.model.method,
        "suite": cfg.task.name,
        "seed": cfg.seed,
        "dataset": str(root),
        "global_step": trainer.global_step,
        "resumed_from_step": resumed_from,
        "train_step_ms_median": callbacks["step_timer"].median_ms(),
        "train_wall_s": time.time() - start,
        "params": parameter_report(module.policy),
        "final": final,
        "checkpoint": str(last),
        "world_size": trainer.world_size,
        "is_global_zero": trainer.is_global_zero,
    }
    if callbacks["rank_consistency"].report:
        metrics["ranks"] = callbacks["rank_consistency"].report
    return metrics

