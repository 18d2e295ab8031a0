"""Generated datasets: reused when complete, rebuilt when half-written, never mixed up across settings."""

import json

import numpy as np
import pytest

from dfx.data.demos import DatasetSettingsError, default_root, demo_settings, ensure_demos
from dfx.data.writer import MANIFEST, partial_path, read_manifest
from tests.conftest import make_cfg


def small_task(**overrides):
    args = ["task=synthetic", "task.episodes_per_task=2"] + [f"task.{k}={v}" for k, v in overrides.items()]
    return make_cfg(*args).task


def test_a_generated_dataset_is_reused_not_rewritten(tmp_path):
    root = ensure_demos(small_task(), tmp_path)
    assert root == default_root(tmp_path, demo_settings(small_task()))
    manifest = read_manifest(root)
    assert manifest["episodes"] == 4 and manifest["frames"] == 4 * 40
    stamp = (root / MANIFEST).stat().st_mtime_ns
    assert ensure_demos(small_task(), tmp_path) == root
    assert (root / MANIFEST).stat().st_mtime_ns == stamp


def test_changed_settings_get_another_default_name(tmp_path):
    a = default_root(tmp_path, demo_settings(small_task()))
    b = default_root(tmp_path, demo_settings(small_task(max_episode_steps=30)))
    c = default_root(tmp_path, demo_settings(small_task(), episodes_per_task=3))
    assert len({a, b, c}) == 3 and "synthetic-clean-3ep-" in c.name


def test_changed_settings_at_an_explicit_root_fail_and_keep_the_data(tmp_path):
    root = ensure_demos(small_task(), tmp_path, root=tmp_path / "mine")
    before = (root / MANIFEST).read_text()
    with pytest.raises(DatasetSettingsError, match="differs in: max_episode_steps"):
        ensure_demos(small_task(max_episode_steps=30), tmp_path, root=root)
    assert (root / MANIFEST).read_text() == before


def test_a_folder_not_written_by_dfx_is_not_overwritten(tmp_path):
    (tmp_path / "other").mkdir()
    (tmp_path / "other" / "keep.txt").write_text("x")
    with pytest.raises(DatasetSettingsError, match="not written by dfx.generate"):
        ensure_demos(small_task(), tmp_path, root=tmp_path / "other")
    assert (tmp_path / "other" / "keep.txt").read_text() == "x"


def test_a_half_written_dataset_is_rebuilt(tmp_path):
    root = tmp_path / "ds"
    partial = partial_path(root)
    partial.mkdir()
    (partial / "junk").write_text("left by a killed run")
    ensure_demos(small_task(), tmp_path, root=root)
    assert not partial.exists() and json.loads((root / MANIFEST).read_text())["episodes"] == 4


def test_the_generate_command_writes_a_dataset_and_prints_its_size(tmp_path):
    from tests.conftest import run_main

    proc = run_main("dfx.generate", "task=synthetic", "episodes_per_task=1", f"root={tmp_path / 'g'}")
    assert "2 episodes, 80 frames" in proc.stdout


def test_a_tiny_meta_world_generation_is_a_lerobot_dataset(tmp_path):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from dfx.envs.metaworld_tasks import INSTRUCTIONS

    tasks = ["reach-v3", "drawer-close-v3"]
    task = make_cfg("task=mt10", f"task.tasks=[{','.join(tasks)}]", "task.episodes_per_task=2").task
    root = ensure_demos(task, tmp_path, root=tmp_path / "mw")
    ds = LeRobotDataset("local/mw", root=root)
    assert ds.meta.total_episodes == 4 and ds.fps == 80
    assert ds.meta.features["observation.state"]["shape"] == (39,) and ds.meta.features["action"]["shape"] == (4,)
    assert sorted(ds.meta.tasks.index) == sorted(INSTRUCTIONS[t] for t in tasks)
    assert ds[0]["task"] == INSTRUCTIONS["reach-v3"] and ds[0]["observation.state"].shape == (39,)

    # Generation is deterministic: the same settings into another root give the same frames, bit for
    # bit, so a regenerated dataset (a fresh clone, a lost data/) trains the same runs.
    again = LeRobotDataset("local/mw2", root=ensure_demos(task, tmp_path, root=tmp_path / "mw2"))
    for key in ("observation.state", "action", "episode_index", "frame_index"):
        first, second = (np.stack(d.hf_dataset.with_format("numpy")[key]) for d in (ds, again))
        assert first.shape == second.shape and (first == second).all(), key


def test_a_killed_generation_is_detected_and_rebuilt(tmp_path):
    import signal
    import subprocess
    import sys
    import time

    from dfx.config import PROJECT_DIR
    from tests.conftest import run_main

    root = tmp_path / "killed"
    args = ["dfx.generate", "task=reach-v3", "episodes_per_task=40", f"root={root}"]
    proc = subprocess.Popen([sys.executable, "-m", *args], cwd=PROJECT_DIR, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while not list(partial_path(root).glob("data/**/*.parquet")) and time.time() < deadline:
        assert proc.poll() is None
        time.sleep(0.1)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert partial_path(root).exists() and not root.exists()  # never under the final name half-written
    rerun = run_main(*args)
    assert "left incomplete by a killed run" in rerun.stderr + rerun.stdout
    assert read_manifest(root)["episodes"] == 40 and not partial_path(root).exists()
