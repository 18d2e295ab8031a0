"""Two processes on one path never corrupt it (issue 10, items 1-2): one waits or fails, naming the path."""

import os
import signal
import subprocess
import sys
import time

import pyarrow.parquet as pq
import pytest

from dfx.config import PROJECT_DIR
from dfx.data.demos import DatasetCorruptError, check_dataset_files
from tests.conftest import run_cli, run_main


def _popen(*args):
    env = {**os.environ, "PYTHONUNBUFFERED": "1", "OMP_NUM_THREADS": "1"}
    return subprocess.Popen([sys.executable, "-m", *args], cwd=PROJECT_DIR, env=env, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT)


def test_two_generations_into_one_root_give_one_readable_dataset(tmp_path):
    root = tmp_path / "ds"
    args = ("dfx.generate", "task=synthetic", "episodes_per_task=30", f"root={root}")
    first, second = _popen(*args), _popen(*args)
    outs = [p.communicate(timeout=300)[0] for p in (first, second)]
    assert first.returncode == 0 and second.returncode == 0, outs
    assert "reusing dataset" in "".join(outs)  # the later one waited and reused the first one's dataset
    assert not (tmp_path / "ds.partial").exists()
    check_dataset_files(root)
    table = pq.read_table(next((root / "data").rglob("*.parquet")))
    assert table.num_rows == 2 * 30 * 40


def test_a_damaged_dataset_is_refused_before_reuse_naming_the_file(synthetic_root, tmp_path):
    import shutil

    root = tmp_path / "copy"
    shutil.copytree(synthetic_root, root)
    parquet = next((root / "data").rglob("*.parquet"))
    parquet.write_bytes(parquet.read_bytes()[: parquet.stat().st_size // 2])  # truncated
    with pytest.raises(DatasetCorruptError, match=r"file-000\.parquet cannot be read"):
        check_dataset_files(root)
    proc = run_main("dfx.generate", "task=synthetic", f"root={root}", check=False)
    assert proc.returncode == 1 and "is damaged" in proc.stderr and "Traceback" not in proc.stderr
    proc = run_cli("dfx.train", "task=synthetic", f"data.root={root}", f"paths.output_dir={tmp_path / 'out'}",
                   check=False)
    assert proc.returncode == 1 and "is damaged" in proc.stderr and "Traceback" not in proc.stderr


def test_a_second_training_in_one_run_directory_fails_naming_it(synthetic_root, tmp_path):
    args = ("dfx.train", "task=synthetic", "model=df_tiny", f"data.root={synthetic_root}",
            f"paths.output_dir={tmp_path}", "trainer.max_steps=100000", "trainer.enable_progress_bar=false",
            "trainer.log_every_n_steps=10")
    first = _popen(*args)
    try:
        deadline = time.time() + 120
        while not list(tmp_path.glob("runs/*/seed=0/tensorboard")) and time.time() < deadline:
            assert first.poll() is None
            time.sleep(0.2)
        second = run_cli(*args, check=False, timeout=120, env={"OMP_NUM_THREADS": "1"})  # beside the first
        assert second.returncode == 1
        assert "is in use by another process" in second.stderr and f"pid {first.pid}" in second.stderr
        assert "Traceback" not in second.stderr
        assert first.poll() is None  # the first run goes on
    finally:
        first.send_signal(signal.SIGKILL)
        first.wait()
    (run_dir,) = tmp_path.glob("runs/*/seed=0")
    assert not list((run_dir / "checkpoints").glob("last-v*.ckpt")) if (run_dir / "checkpoints").exists() else True
    assert len(list((run_dir / "tensorboard").glob("events.out.tfevents.*"))) == 1
