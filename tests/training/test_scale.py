"""The scale path on CPU: DDP with two gloo processes, the submitit launcher's local executor."""

import json

import pytest

from tests.conftest import run_cli


@pytest.mark.slow  # starts training subprocesses
@pytest.mark.parametrize("order", ["d2c", "d2d"])
def test_ddp_on_cpu_ends_with_identical_weights_on_both_ranks(synthetic_root, tmp_path, order):
    # d2d trains one branch only: DDP then needs find_unused_parameters (make_strategy), or step 2 fails.
    run_cli(
        "dfx.train",
        "trainer=ddp",
        f"order={order}",
        "trainer.accelerator=cpu",
        "trainer.devices=2",
        "trainer.precision=32-true",
        "model=df_tiny",
        "task=synthetic",
        f"data.root={synthetic_root}",
        "trainer.max_steps=6",
        "trainer.enable_progress_bar=false",
        f"hydra.run.dir={tmp_path}",
        timeout=300,
        env={"OMP_NUM_THREADS": "1"},  # two ranks on two cores: two threads each would oversubscribe them
    )
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert metrics["world_size"] == 2 and metrics["global_step"] == 6
    assert metrics["ranks"]["ranks_identical"] and len(metrics["ranks"]["checksums"]) == 2
    assert len(set(metrics["ranks"]["torch_seeds"])) == 2  # each rank draws its own noise


def test_trainer_gets_num_nodes_strategy_and_slurm_plugin(monkeypatch, tmp_path):
    from lightning.fabric.plugins.environments import SLURMEnvironment
    from lightning.pytorch.strategies import DDPStrategy

    from dfx.training.run import make_plugins, make_strategy, make_trainer
    from tests.conftest import make_cfg

    cfg = make_cfg("trainer=ddp", "trainer.accelerator=cpu", "trainer.devices=1", "trainer.num_nodes=2",
                   "trainer.precision=32-true", "model=df_tiny", "order=d2d", "task=synthetic")
    strategy = make_strategy(cfg)
    assert isinstance(strategy, DDPStrategy) and strategy._ddp_kwargs.get("find_unused_parameters") is True
    trainer = make_trainer(cfg, tmp_path, [])
    assert trainer.num_nodes == 2 and isinstance(trainer.strategy, DDPStrategy)
    for key, value in {"SLURM_NTASKS": "2", "SLURM_JOB_NAME": "dfx", "SLURM_NODELIST": "n1", "SLURM_PROCID": "0",
                       "SLURM_LOCALID": "0", "SLURM_NODEID": "0", "SLURM_NTASKS_PER_NODE": "1"}.items():
        monkeypatch.setenv(key, value)
    (plugin,) = make_plugins()
    assert isinstance(plugin, SLURMEnvironment) and plugin.auto_requeue is False


@pytest.mark.slow  # starts training subprocesses
def test_two_job_sweep_through_the_submitit_local_executor(synthetic_root, tmp_path):
    run_cli(
        "dfx.train",
        "-m",
        "launcher=local",
        "model=df_tiny,fm_tiny",
        "task=synthetic",
        f"data.root={synthetic_root}",
        "trainer.max_steps=3",
        "trainer.enable_progress_bar=false",
        f"hydra.sweep.dir={tmp_path}",
        timeout=600,
        env={"OMP_NUM_THREADS": "1"},  # the jobs may run side by side
    )
    runs = sorted(tmp_path.glob("*/seed=0/metrics.json"))
    assert len(runs) == 2
    assert {json.loads(p.read_text())["model"] for p in runs} == {"df_tiny", "fm_tiny"}
    assert all((p.parent / "done").exists() for p in runs)


def test_slurm_launcher_composes_one_task_per_device():
    from hydra import compose, initialize_config_dir

    from dfx.config import CONF_DIR

    with initialize_config_dir(config_dir=CONF_DIR, version_base="1.3"):
        cfg = compose("train", overrides=["launcher=slurm", "trainer=ddp", "model=df_5b"], return_hydra_config=True)
    assert cfg.trainer.strategy == "ddp" and cfg.trainer.precision == "bf16-mixed"
    launcher = cfg.hydra.launcher
    assert "SlurmLauncher" in launcher._target_
    assert launcher.tasks_per_node == cfg.trainer.devices == launcher.gpus_per_node == 4
    assert launcher.max_num_timeout > 0  # submitit requeues
