"""The scale path on CPU: DDP with two gloo processes, the submitit launcher's local executor."""

import json

from tests.conftest import run_cli


def test_ddp_on_cpu_ends_with_identical_weights_on_both_ranks(synthetic_root, tmp_path):
    run_cli(
        "dfx.train",
        "trainer=ddp",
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
    )
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert metrics["world_size"] == 2 and metrics["global_step"] == 6
    assert metrics["ranks"]["ranks_identical"] and len(metrics["ranks"]["checksums"]) == 2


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
