"""One training run in one run directory: data → policy → Lightning fit → checkpoint → metrics.

The run directory is named by the run's overrides (not a timestamp), so relaunching the same
command finds the same directory and resumes from ``checkpoints/last.ckpt``; a ``done`` marker,
written last, says the run finished.
"""

from __future__ import annotations

import json
import logging
import time
from pathlib import Path

import lightning as L
import torch
from omegaconf import DictConfig, OmegaConf

from dfx.data.datamodule import ChunkDataModule, require_dataset
from dfx.data.demos import ensure_demos
from dfx.params import parameter_report
from dfx.training.callbacks import RankConsistency, RngState, StepTimer
from dfx.training.module import PolicyModule

log = logging.getLogger(__name__)
DONE = "done"


def dataset_root(cfg: DictConfig) -> Path:
    """``data.root`` if given (must exist), else the task's generated dataset (created if missing)."""
    if cfg.data.root is not None:
        return require_dataset(cfg.data.root, cfg.task.name)
    return ensure_demos(cfg.task, cfg.paths.data_dir)


def resume_path(cfg: DictConfig, run_dir: Path) -> str | None:
    if cfg.ckpt_path in (None, "null"):
        return None
    if cfg.ckpt_path == "last":
        last = run_dir / "checkpoints" / "last.ckpt"
        return str(last) if last.is_file() else None
    if not Path(cfg.ckpt_path).is_file():
        raise FileNotFoundError(f"ckpt_path={cfg.ckpt_path} does not exist (use ckpt_path=last or null)")
    return str(cfg.ckpt_path)


def checked_checkpoint_step(path: str) -> int:
    """Global step stored in a checkpoint; a clear error (nothing deleted) if it cannot be read."""
    try:
        ckpt = torch.load(path, map_location="cpu", weights_only=False)
        return int(ckpt["global_step"])
    except Exception as err:  # noqa: BLE001 - any failure to read means the same thing to the user
        raise RuntimeError(
            f"cannot resume from {path}: the checkpoint is unreadable or corrupted ({type(err).__name__}: {err}). "
            "Nothing was deleted: move it away to start this run afresh, or pass ckpt_path=<another checkpoint>."
        ) from err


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


def make_logger(cfg: DictConfig, run_dir: Path):
    from lightning.pytorch.loggers import CSVLogger, TensorBoardLogger

    if cfg.logger.name == "tensorboard":
        return TensorBoardLogger(save_dir=str(run_dir), name="tensorboard", version="", default_hp_metric=False)
    if cfg.logger.name == "csv":
        return CSVLogger(save_dir=str(run_dir), name="csv", version="")
    raise ValueError(f"logger={cfg.logger.name!r} is not one of ('tensorboard', 'csv')")


def make_strategy(cfg: DictConfig):
    """DDP needs find_unused_parameters only when a branch is idle (orders d2d and c2c train one branch)."""
    strategy = cfg.trainer.strategy
    if strategy == "ddp" and cfg.model.method == "df" and cfg.order.name != "d2c":
        from lightning.pytorch.strategies import DDPStrategy

        log.info("order=%s trains one branch only: DDP with find_unused_parameters=True", cfg.order.name)
        return DDPStrategy(find_unused_parameters=True)
    return strategy


def make_plugins() -> list:
    """Under SLURM (launcher=slurm) Lightning reads the job's environment; submitit owns the requeue."""
    from lightning.fabric.plugins.environments import SLURMEnvironment

    return [SLURMEnvironment(auto_requeue=False)] if SLURMEnvironment.detect() else []


def make_trainer(cfg: DictConfig, run_dir: Path, callbacks: list) -> L.Trainer:
    from lightning.pytorch.callbacks import ModelCheckpoint

    t = cfg.trainer
    checkpoint = ModelCheckpoint(
        dirpath=str(run_dir / "checkpoints"),
        save_last=True,
        save_top_k=0,
        every_n_train_steps=t.checkpoint_every_n_steps,
    )
    return L.Trainer(
        accelerator=t.accelerator,
        devices=t.devices,
        strategy=t.strategy,
        precision=t.precision,
        max_steps=t.max_steps,
        gradient_clip_val=t.gradient_clip_val,
        log_every_n_steps=t.log_every_n_steps,
        val_check_interval=t.val_every_n_steps,
        check_val_every_n_epoch=None,
        num_sanity_val_steps=0,
        limit_val_batches=t.limit_val_batches,
        logger=make_logger(cfg, run_dir),
        callbacks=[checkpoint, *callbacks],
        enable_progress_bar=t.enable_progress_bar,
        enable_model_summary=False,
        default_root_dir=str(run_dir),
    )


def train(cfg: DictConfig, run_dir: Path) -> dict:
    """Train (or resume) the run in ``run_dir`` and return its metrics (also written to metrics.json)."""
    from lightning.pytorch.utilities import rank_zero_only

    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    if rank_zero_only.rank == 0:
        (run_dir / "config.yaml").write_text(OmegaConf.to_yaml(cfg, resolve=True))
    start = time.time()
    L.seed_everything(cfg.seed, workers=True, verbose=False)
    root = dataset_root(cfg)
    data = ChunkDataModule(
        root,
        horizon=cfg.data.horizon,
        batch_size=cfg.data.batch_size,
        val_fraction=cfg.data.val_fraction,
        state_dim=cfg.task.state_dim,
        action_dim=cfg.task.action_dim,
        num_workers=cfg.data.num_workers,
    )
    data.setup("fit")
    module = PolicyModule(OmegaConf.to_container(cfg, resolve=True))
    states, actions = data.train_states_and_actions()
    module.policy.state_normalizer.fit(states)
    module.policy.action_normalizer.fit(actions)
    ckpt = resume_path(cfg, run_dir)
    resumed_from = checked_checkpoint_step(ckpt) if ckpt else None
    if resumed_from is not None:
        log.info("resuming %s from step %d", ckpt, resumed_from)
    timer, ranks = StepTimer(), RankConsistency()
    quiet_lightning()
    trainer = make_trainer(cfg, run_dir, [timer, ranks, RngState()])
    trainer.fit(module, datamodule=data, ckpt_path=ckpt)
    last = run_dir / "checkpoints" / "last.ckpt"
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
        "train_step_ms_median": timer.median_ms(),
        "train_wall_s": time.time() - start,
        "params": parameter_report(module.policy),
        "final": final,
        "checkpoint": str(last),
        "world_size": trainer.world_size,
        "is_global_zero": trainer.is_global_zero,
    }
    if ranks.report:
        metrics["ranks"] = ranks.report
    return metrics


def write_metrics(run_dir: Path, metrics: dict) -> None:
    (Path(run_dir) / "metrics.json").write_text(json.dumps(metrics, indent=2, default=str))


def mark_done(run_dir: Path) -> None:
    (Path(run_dir) / DONE).write_text(time.strftime("%Y-%m-%dT%H:%M:%S\n"))


def is_done(run_dir: Path) -> bool:
    return (Path(run_dir) / DONE).is_file()
