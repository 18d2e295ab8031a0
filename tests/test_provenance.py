"""Each run records its environment once; a resume in a changed one warns; two runs compare by name."""

import importlib.metadata
import logging

import pytest

from dfx.cli.provenance import environment_lines, main, parse, record_environment


def test_first_start_writes_every_package_version(tmp_path):
    path = tmp_path / "environment.txt"
    assert record_environment(path) == []
    recorded = parse(path.read_text())
    assert recorded["torch"] == importlib.metadata.version("torch")
    assert recorded["numpy"] == importlib.metadata.version("numpy")
    assert recorded["python"].startswith("3.12")
    import torch

    assert recorded["cpu"].endswith(f"torch {torch.backends.cpu.get_cpu_capability()}")  # the kernels dispatched


def test_resume_keeps_the_first_record_and_names_what_changed(tmp_path, caplog):
    path = tmp_path / "environment.txt"
    older = [line if not line.startswith("torch==") else "torch==2.7.0" for line in environment_lines()]
    path.write_text("\n".join(older + ["gone-package==1.0"]) + "\n")
    with caplog.at_level(logging.WARNING, logger="dfx.provenance"):
        changed = record_environment(path)
    torch_now = importlib.metadata.version("torch")
    assert changed == ["gone-package: 1.0 -> -", f"torch: 2.7.0 -> {torch_now}"]
    assert "torch: 2.7.0" in caplog.text
    assert "torch==2.7.0" in path.read_text()  # the first record is kept
    assert record_environment(tmp_path / "fresh.txt") == [] and record_environment(tmp_path / "fresh.txt") == []


def test_cli_compares_two_runs(tmp_path, capsys):
    a, b = tmp_path / "a", tmp_path / "b"
    a.mkdir(), b.mkdir()
    (a / "environment.txt").write_text("python==3.12.1\ntorch==2.11.0\nnumpy==2.2.6\n")
    (b / "environment.txt").write_text("python==3.12.1\ntorch==2.11.0\nnumpy==2.3.0\n")
    main([str(a), str(a)])
    assert capsys.readouterr().out.splitlines() == ["same environment", "results: not both evaluated"]
    main([str(a), str(b)])
    assert capsys.readouterr().out.splitlines()[0] == "numpy: 2.2.6 -> 2.3.0"
    with pytest.raises(SystemExit, match="nowhere/environment.txt not found"):
        main([str(a), str(tmp_path / "nowhere")])


def test_the_environment_is_the_one_requirements_lock_pins():
    """install.sh installs with requirements.lock as constraints: a package that differs means the lock
    is stale (a dependency changed without `make lock`) or the environment was changed by hand."""
    import warnings
    from pathlib import Path

    with warnings.catch_warnings():  # pygame (gym-pusht) imports it: it appends setuptools' vendored packages
        warnings.simplefilter("ignore")  # (an older importlib_metadata among them) to sys.path
        import pkg_resources  # noqa: F401

    from dfx.config import PROJECT_DIR

    lock = Path(PROJECT_DIR) / "requirements.lock"
    pinned = parse(lock.read_text())
    installed = parse("\n".join(environment_lines()))
    assert {"torch", "lightning", "lerobot", "mujoco", "metaworld"} <= pinned.keys()
    assert [f"{k}: lock {v}, installed {installed.get(k)}" for k, v in pinned.items() if installed.get(k) != v] == []


def test_cli_compares_two_runs_outcomes_episode_by_episode(tmp_path, capsys):
    """A run trained again (a fresh machine) against its record: losses, and per NFE the paired episodes
    (task, evaluation seed) that ended otherwise; the record's results may be gzipped (results/)."""
    import gzip
    import json

    def run(name, loss, outcomes, gz=False):
        path = tmp_path / name
        path.mkdir()
        (path / "environment.txt").write_text("python==3.12.1\n")
        (path / "metrics.json").write_text(json.dumps({"final": {"train/loss": loss}}))
        detail = [{"seed": s, "success": ok} for s, ok in enumerate(outcomes)]
        results = {"by_nfe": {"2": {"success": sum(outcomes) / len(outcomes),
                                    "tasks": {"reach-v3": {"episodes_detail": detail}}}}}
        if gz:
            (path / "results.json.gz").write_bytes(gzip.compress(json.dumps(results).encode()))
        else:
            (path / "results.json").write_text(json.dumps(results))
        return str(path)

    record = run("record", 0.25, [True, True, False, True], gz=True)
    main([record, run("again", 0.25, [True, False, False, True])])
    out = capsys.readouterr().out.splitlines()
    assert out == ["same environment", "final train/loss: 0.25 and 0.25 (identical)",
                   "NFE 2: success 75.0 and 50.0; 1 of 4 paired episodes ended otherwise"]
