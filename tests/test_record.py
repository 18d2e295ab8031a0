"""A sweep's compact records in results/: what tables are made of, nothing else, and the same tables."""

import gzip
import json

from dfx.cli.aggregate import aggregate
from dfx.cli.record import record_sweep
from tests.test_aggregate_paired import write_sweep


def test_recorded_sweep_gives_the_same_table_and_holds_no_checkpoint(tmp_path):
    (tmp_path / "outputs").mkdir()
    sweep = write_sweep(tmp_path / "outputs")  # 2 rows × 3 seeds, per-episode results.json
    run = next(sweep.glob("variant=new/seed=0"))
    (run / "checkpoints").mkdir()
    (run / "checkpoints" / "last.ckpt").write_bytes(b"weights" * 1000)
    (run / "evals").mkdir()
    (run / "evals" / "latency_none.json").write_text((run / "results.json").read_text())
    (run / "config.yaml").write_text("paths:\n  project_dir: /nonexistent\n")
    unfinished = sweep / "variant=new" / "seed=7"
    (unfinished / ".hydra").mkdir(parents=True)
    (unfinished / ".hydra" / "overrides.yaml").write_text("- variant=new\n- seed=7\n")

    recorded, left = record_sweep(sweep, tmp_path / "results")
    assert len(recorded) == 6 and left == [unfinished]
    copy = tmp_path / "results" / "toy"
    files = {p.relative_to(copy).as_posix() for p in copy.rglob("*") if p.is_file()}
    assert "variant=new/seed=0/results.json.gz" in files and "variant=new/seed=0/evals/latency_none.json.gz" in files
    assert not any("ckpt" in f or f.endswith("results.json") for f in files) and "multirun.yaml" in files
    episodes = json.loads(gzip.decompress((copy / "variant=new/seed=0/results.json.gz").read_bytes()))
    assert episodes == json.loads((run / "results.json").read_text())
    before = {f: (copy / f).read_bytes() for f in files}
    record_sweep(sweep, tmp_path / "results")  # again: byte for byte the same (no spurious git change)
    assert {f: (copy / f).read_bytes() for f in files} == before

    ours = aggregate(sweep, tmp_path / "t1")["md"].read_text()
    theirs = aggregate(copy, tmp_path / "t2")["md"].read_text()
    rows = lambda md: [line for line in md.splitlines() if line.startswith("|")]  # noqa: E731
    assert rows(ours) == rows(theirs) and "variant=new" in theirs and "unfinished" in ours
    assert aggregate(copy, tmp_path / "t3", eval_file="evals/latency_none.json")["md"].read_text().count("variant=new")


def test_a_run_without_commit_txt_keeps_the_commit_its_first_record_found(tmp_path, monkeypatch):
    """Runs from before commit.txt are recorded with their project folder's commit at the time; recording
    them again later (the folder at another commit) must not rewrite that guess."""
    from dfx.cli import record

    (tmp_path / "outputs").mkdir()
    sweep = write_sweep(tmp_path / "outputs")
    monkeypatch.setattr(record, "commit_of", lambda run: "aaaa (the project folder's commit when recorded)")
    record_sweep(sweep, tmp_path / "results")
    target = tmp_path / "results" / "toy" / "variant=new" / "seed=0" / "commit.txt"
    assert target.read_text().startswith("aaaa")
    monkeypatch.setattr(record, "commit_of", lambda run: "bbbb (the project folder's commit when recorded)")
    record_sweep(sweep, tmp_path / "results")
    assert target.read_text().startswith("aaaa")
    monkeypatch.undo()
    (sweep / "variant=new" / "seed=0" / "commit.txt").write_text("cccc\n")  # a run that knows its commit wins
    record_sweep(sweep, tmp_path / "results")
    assert target.read_text().startswith("cccc")


def test_recording_a_sweep_resumed_on_a_fresh_machine_keeps_the_earlier_launches(tmp_path):
    """The sweep folder of a fresh machine knows only its own launches; the record keeps both machines'."""
    import yaml

    from dfx.rundir import record_launch

    (tmp_path / "first").mkdir()
    (tmp_path / "second").mkdir()
    first, second = write_sweep(tmp_path / "first"), write_sweep(tmp_path / "second")
    (first / "launches.yaml").write_text(yaml.safe_dump([{"time": "2026-12-18T21:01:39", "runs": [["seed=0"]]}]))
    record_sweep(first, tmp_path / "results")
    record_launch(second, [["seed=1"], ["seed=2"]])
    record_sweep(second, tmp_path / "results")
    record_sweep(second, tmp_path / "results")  # again: nothing repeated
    launches = yaml.safe_load((tmp_path / "results" / "toy" / "launches.yaml").read_text())
    assert [launch["runs"] for launch in launches] == [[["seed=0"]], [["seed=1"], ["seed=2"]]]


def test_a_retrained_run_replaces_its_whole_record(tmp_path):
    """A run trained again (e.g. at a new lr) must not keep the old training's later evaluations beside its
    own; the same training recorded again keeps what its record already holds."""
    (tmp_path / "outputs").mkdir()
    sweep = write_sweep(tmp_path / "outputs")
    run = sweep / "variant=new" / "seed=0"
    (run / "evals").mkdir()
    (run / "evals" / "df_nfe_1.json").write_text((run / "results.json").read_text())
    record_sweep(sweep, tmp_path / "results")
    target = tmp_path / "results" / "toy" / "variant=new" / "seed=0"
    (run / "evals" / "df_nfe_1.json").unlink()
    record_sweep(sweep, tmp_path / "results")  # the same training: its recorded evaluation stays
    assert (target / "evals" / "df_nfe_1.json.gz").is_file()
    (run / "done").write_text("2026-12-20T10:00:00\n")  # trained again
    (run / "results.json").write_text(json.dumps([]))
    record_sweep(sweep, tmp_path / "results")
    assert not (target / "evals").exists()
    assert json.loads(gzip.decompress((target / "results.json.gz").read_bytes())) == []
    assert (target / "done").read_text() == "2026-12-20T10:00:00\n"


def test_a_record_killed_at_any_point_leaves_the_old_record_or_the_whole_new_one(tmp_path, monkeypatch):
    """A kill while the results are gzipped (the new record half assembled) leaves the old record as it was;
    one between the two renames leaves the old one aside, put back by the next record; no folder is read as a
    run meanwhile; a run retrained since is recorded whole, ``done`` and all."""
    from dfx.cli import record
    from dfx.report.runs import find_runs

    (tmp_path / "outputs").mkdir()
    sweep = write_sweep(tmp_path / "outputs")
    record_sweep(sweep, tmp_path / "results")
    target = tmp_path / "results" / "toy" / "variant=new" / "seed=0"
    before = {p.relative_to(target): p.read_bytes() for p in target.rglob("*") if p.is_file()}
    (sweep / "variant=new" / "seed=0" / "done").write_text("retrained\n")

    def killed(*args):
        raise KeyboardInterrupt  # stands for SIGKILL: nothing after this line runs
    monkeypatch.setattr(record, "write_gz", killed)
    try:
        record_sweep(sweep, tmp_path / "results")
    except KeyboardInterrupt:
        pass
    assert {p.relative_to(target): p.read_bytes() for p in target.rglob("*") if p.is_file()} == before
    assert len([r for r in find_runs(tmp_path / "results" / "toy") if r.done]) == 6  # the partial is no run
    monkeypatch.undo()

    target.rename(target.with_name(".old-seed=0"))  # killed between the renames: the old record aside
    assert len([r for r in find_runs(tmp_path / "results" / "toy") if r.done]) == 5
    record_sweep(sweep, tmp_path / "results")
    assert (target / "done").read_text() == "retrained\n" and (target / "results.json.gz").is_file()
    assert not list(target.parent.glob(".*")) and len([r for r in find_runs(tmp_path / "results" / "toy")]) == 6


def test_records_into_one_folder_at_once_keep_every_launch(tmp_path):
    """Two records of two launches of one sweep (say two machines' outputs) into one results folder, racing:
    the lock makes them merge one after the other, so launches.yaml keeps both."""
    import multiprocessing

    import yaml

    sources = []
    for machine in ("a", "b"):
        (tmp_path / machine).mkdir()
        sweep = write_sweep(tmp_path / machine)
        launch = {"time": f"2026-12-22 {machine}", "runs": [[f"seed={machine}"]]}
        (sweep / "launches.yaml").write_text(yaml.safe_dump([launch]))
        sources.append(sweep)
    for _ in range(3):
        results = tmp_path / f"results{_}"
        ctx = multiprocessing.get_context("spawn")
        procs = [ctx.Process(target=record_sweep, args=(s, results)) for s in sources]
        for p in procs:
            p.start()
        for p in procs:
            p.join()
        assert all(p.exitcode == 0 for p in procs)
        launches = yaml.safe_load((results / "toy" / "launches.yaml").read_text())
        assert sorted(launch["time"] for launch in launches) == ["2026-12-22 a", "2026-12-22 b"]


def test_a_damaged_record_is_named_not_read_as_an_empty_cell(tmp_path):
    import pytest

    from dfx.errors import ConfigError

    (tmp_path / "outputs").mkdir()
    record_sweep(write_sweep(tmp_path / "outputs"), tmp_path / "results")
    damaged = tmp_path / "results" / "toy" / "variant=new" / "seed=1" / "results.json.gz"
    damaged.write_bytes(damaged.read_bytes()[:40])  # a record cut short (a full disk, a killed copy)
    with pytest.raises(ConfigError, match=r"variant=new/seed=1/results.json.gz is damaged \(EOFError"):
        aggregate(tmp_path / "results" / "toy", tmp_path / "t")


def test_recording_into_a_folder_of_another_sweeps_records_is_refused(tmp_path):
    import pytest
    import yaml

    from dfx.errors import ConfigError

    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    record_sweep(write_sweep(tmp_path / "a"), tmp_path / "results")  # launched from sweeps/toy.yaml
    other = write_sweep(tmp_path / "b")
    multirun = yaml.safe_load((other / "multirun.yaml").read_text())
    multirun["hydra"]["job"]["config_name"] = "other"
    (other / "multirun.yaml").write_text(yaml.safe_dump(multirun))
    with pytest.raises(ConfigError, match=r"holds the records of sweeps/toy.yaml, and .* from sweeps/other.yaml"):
        record_sweep(other, tmp_path / "results")
