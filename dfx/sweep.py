"""Sweep planning: before a multirun launches, validate every run and say how long it will take.

A Hydra callback (``hydra.callbacks.plan`` in conf/train.yaml). It expands the sweep the way
Hydra's basic sweeper will, composes and validates each run's config (a typo in any key or value
fails here, naming the override, before any run starts), counts finished runs (``done`` markers,
skipped on relaunch) and estimates the time left from training steps it measures on the spot.
"""

from __future__ import annotations

import itertools
import logging
import statistics
import time
from pathlib import Path

from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.experimental.callback import Callback
from omegaconf import DictConfig, OmegaConf

from dfx.atomic import check_creatable
from dfx.config import ConfigError, validate_train_config
from dfx.errors import full_errors
from dfx.policies.factory import build_policy, random_frames, task_instructions
from dfx.rundir import RunDir, record_launch

log = logging.getLogger("dfx.sweep")


def expand_overrides(overrides: list[str]) -> list[list[str]]:
    """Cartesian product of sweep overrides (``a=1,2 b=x`` → ``[[a=1, b=x], [a=2, b=x]]``)."""
    parsed = OverridesParser.create().parse_overrides(overrides)
    axes = []
    for o in parsed:
        key = o.get_key_element()
        values = list(o.sweep_string_iterator()) if o.is_sweep_override() else [o.get_value_element_as_str()]
        axes.append([f"{key}={v}" for v in values])
    return [list(combo) for combo in itertools.product(*axes)]


def sweep_overrides(config: DictConfig) -> list[str]:
    """The overrides Hydra's basic sweeper combines: config ``hydra.sweeper.params``, then the command line."""
    params = config.hydra.sweeper.get("params")
    params = OmegaConf.to_container(params, resolve=False) if params else {}
    cli = list(config.hydra.overrides.task)
    cli_keys = {o.split("=", 1)[0].lstrip("+~") for o in cli}
    return [f"{k}={v}" for k, v in params.items() if k not in cli_keys] + cli


def measure_step_ms(cfg: DictConfig, steps: int = 4) -> float:
    """Median wall time of a few training steps of ``cfg``'s policy on random data of its batch size."""
    import torch

    policy = build_policy(cfg)
    b = cfg.data.batch_size
    policy.fit_normalizers(torch.randn(16, cfg.task.state_dim), torch.rand(16, cfg.task.action_dim) * 2 - 1)
    batch = {
        "observation.state": torch.randn(b, cfg.task.state_dim),
        "action": torch.rand(b, cfg.data.horizon, cfg.task.action_dim) * 2 - 1,
        "action_is_pad": torch.zeros(b, cfg.data.horizon, dtype=torch.bool),
        "task": [task_instructions(cfg.task)[0]] * b,
    }
    batch |= random_frames(policy, cfg.task, b)
    opt = torch.optim.AdamW(policy.parameters(), lr=1e-4)
    times = []
    for _ in range(steps):
        start = time.perf_counter()
        loss, _ = policy(batch)
        opt.zero_grad()
        loss.backward()
        opt.step()
        times.append(time.perf_counter() - start)
    return 1000 * statistics.median(times[1:])


def eval_seconds(cfg: DictConfig) -> float:
    """Rough closed-loop evaluation cost here: ~0.25 s per episode and NFE setting (measured on MT10)."""
    if cfg.task.env is None or cfg.eval.episodes_per_task <= 0:
        return 0.0
    nfe = cfg.eval.nfe
    n_nfe = 1 if nfe is None or isinstance(nfe, (int, float)) else len(nfe)
    return 0.25 * len(cfg.task.tasks) * cfg.eval.episodes_per_task * n_nfe


class SweepPlan(Callback):
    def on_run_start(self, config: DictConfig, **kwargs) -> None:
        """A single run is validated before Hydra creates its directory: a bad value leaves nothing behind."""
        try:
            validate_train_config(config)
            check_creatable(config.hydra.run.dir, "hydra.run.dir")
        except ConfigError as err:
            if full_errors():
                raise
            raise SystemExit(f"error: {err}") from None

    def on_multirun_start(self, config: DictConfig, **kwargs) -> None:
        from hydra import compose

        name = config.hydra.job.config_name
        sweep_dir = Path(config.hydra.sweep.dir)
        try:
            check_creatable(sweep_dir, "hydra.sweep.dir")
        except Exception as err:  # noqa: BLE001
            raise SystemExit(f"error: {err}") from None
        combos = expand_overrides(sweep_overrides(config))
        cfgs = []
        for combo in combos:
            try:
                cfg = compose(config_name=name, overrides=combo, return_hydra_config=True)
                validate_train_config(cfg)
            except Exception as err:  # noqa: BLE001 - report any composition/validation failure the same way
                message = f"error: sweep not launched: the run with overrides {combo} is invalid: {err}"
                raise SystemExit(message) from None
            cfgs.append((combo, cfg))
        record_launch(sweep_dir, combos)
        todo, done, step_ms, seconds = [], 0, {}, 0.0
        for combo, cfg in cfgs:
            if RunDir(sweep_dir / cfg.hydra.sweep.subdir).done:
                done += 1
                continue
            todo.append(combo)
            key = (cfg.model.name, cfg.data.batch_size)
            if key not in step_ms:
                step_ms[key] = measure_step_ms(cfg)
            seconds += cfg.trainer.max_steps * step_ms[key] / 1000 + eval_seconds(cfg) + 15
        measured = ", ".join(f"{m} {ms:.0f} ms/step" for (m, _), ms in step_ms.items())
        print(
            f"[dfx.sweep] {name}: {len(combos)} runs in {sweep_dir}: {done} finished (skipped), "
            f"{len(todo)} to run, about {seconds / 60:.0f} min here" + (f" (measured {measured})" if measured else ""),
            flush=True,
        )
