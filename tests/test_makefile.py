"""The Makefile's table targets: one per sweep config, each running the sweep and then its aggregation."""

import subprocess
from pathlib import Path

from dfx.config import PROJECT_DIR


def test_every_sweep_config_has_a_table_target():
    sweeps = sorted(p.stem for p in (Path(PROJECT_DIR) / "sweeps").glob("*.yaml"))
    assert {"main", "ablation", "shared_layers", "alpha", "scaling"} <= set(sweeps)
    for sweep in sweeps:
        proc = subprocess.run(
            ["make", "-n", f"table-{sweep}", "ARGS=seed=0"], cwd=PROJECT_DIR, capture_output=True, text=True
        )
        assert proc.returncode == 0, proc.stderr
        lines = proc.stdout.splitlines()
        train = lines.index(f".venv/bin/python -m dfx.train --config-dir sweeps --config-name {sweep} seed=0")
        after = "\n".join(lines[train + 1 :])
        if sweep == "latency":  # re-evaluated under each latency setting, one table per setting
            for setting in ("none", "measured", "paper"):
                assert "dfx.reevaluate sweep=outputs/sweeps/latency latency=$L" in after and setting in after
            assert "dfx.aggregate outputs/sweeps/latency --eval-file evals/latency_$L.json" in after
            continue
        assert lines[train + 1] == f".venv/bin/python -m dfx.aggregate outputs/sweeps/{sweep}"
