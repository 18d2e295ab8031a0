"""The Makefile's table targets: one per sweep config, each running the sweep and then its aggregation."""

import subprocess
from pathlib import Path

from dfx.config import PROJECT_DIR


def test_every_sweep_config_has_a_table_target():
    sweeps = sorted(p.stem for p in (Path(PROJECT_DIR) / "sweeps").glob("*.yaml"))
    assert {"main", "ablation", "shared_layers", "alpha", "scaling"} <= set(sweeps)
    for sweep in sweeps:
        proc = subprocess.run(
            # --no-print-directory: under `make test` a nested make would print "Entering directory" lines
            ["make", "-n", "--no-print-directory", f"table-{sweep}", "ARGS=seed=0"],
            cwd=PROJECT_DIR, capture_output=True, text=True,
        )
        assert proc.returncode == 0, proc.stderr
        lines = proc.stdout.splitlines()
        train = lines.index(f".venv/bin/python -m dfx.train --config-dir sweeps --config-name {sweep} seed=0")
        after = "\n".join(lines[train + 1 :])
        if sweep in ("latency", "latency_chunk"):  # re-evaluated under each latency setting and mode, one table each
            assert f"dfx.reevaluate sweep=outputs/sweeps/{sweep} latency=$L latency_mode=$M" in after
            assert "for M in sync async; do for L in paper paper_e2e" in after
            assert f"dfx.aggregate outputs/sweeps/{sweep} --eval-file evals/latency_$T.json" in after
            assert "--vs-eval-file results.json" in after  # the training evaluation is the no-latency row
            continue
        if sweep == "peer_tuning":  # the lr grid, then each peer without the task signal at its chosen lr
            assert_task_signal_runs_use_the_chosen_lr(lines[train + 1 : -1])
            assert lines[-1] == ".venv/bin/python -m dfx.aggregate outputs/sweeps/peer_tuning"
            continue
        if "extra_eval" in table_spec(sweep):  # DF@1 added to DF's evaluation, then the table
            reevaluate = f".venv/bin/python -m dfx.reevaluate sweep=outputs/sweeps/{sweep} extra_eval=true"
            assert lines[train + 1] == reevaluate
            assert lines[train + 2] == f".venv/bin/python -m dfx.aggregate outputs/sweeps/{sweep}"
            if sweep == "field":  # the field on twin (the suite where the mean fails) comes with it
                assert ".venv/bin/python -m dfx.aggregate outputs/sweeps/field_twin" in lines[:train]
            continue
        # its twin runs diagnosed (how each row fails, in its table), then the table
        assert lines[train + 1] == f".venv/bin/python -m dfx.diagnose sweep=outputs/sweeps/{sweep} suites=[twin]"
        assert lines[train + 2] == f".venv/bin/python -m dfx.aggregate outputs/sweeps/{sweep}"


def table_spec(sweep: str) -> dict:
    import yaml

    return yaml.safe_load((Path(PROJECT_DIR) / "sweeps" / f"{sweep}.yaml").read_text()).get("table") or {}


def assert_task_signal_runs_use_the_chosen_lr(lines):
    """Each peer's run without the task signal takes the lr its preset holds (the tuned one), and the
    tuning table pairs it with the grid's run at that lr."""
    import yaml

    table = yaml.safe_load((Path(PROJECT_DIR) / "sweeps" / "peer_tuning.yaml").read_text())["table"]
    peers = {}
    for line in lines:
        overrides = dict(o.split("=", 1) for o in line.split() if "=" in o and not o.startswith("--"))
        assert overrides["model.task_signal"] == "none", line
        peers[overrides["model"]] = float(overrides["model.lr"])
    assert set(peers) == {"lerobot_act", "lerobot_diffusion"}
    for peer, lr in peers.items():
        preset = yaml.safe_load((Path(PROJECT_DIR) / "conf" / "model" / f"{peer}.yaml").read_text())
        assert lr == float(preset["lr"]), f"{peer}: the Makefile runs lr {lr}, the preset holds {preset['lr']}"
        row = f"model.lr={lr!r},model.task_signal=none,model={peer}"
        assert table["delta_vs"][row].startswith(f"model.lr={lr!r},model={peer}@")
