"""A whole sweep re-evaluated under a latency setting, then aggregated from those files."""

import json

from tests.conftest import run_cli, run_main


def test_reevaluate_a_sweep_with_latency_and_aggregate_it(tmp_path):
    sweep = tmp_path / "sweep"
    run_cli(
        "dfx.train", "-m", "model=df_tiny", "task=reach-v3", "task.episodes_per_task=2", "debug=smoke", "seed=0,1",
        "task.max_episode_steps=60",
        f"paths.data_dir={tmp_path / 'data'}", f"hydra.sweep.dir={sweep}",
    )
    out = run_main("dfx.reevaluate", f"sweep={sweep}", "latency=25", "episodes_per_task=1", "nfe=[10,2]").stdout
    files = sorted(sweep.rglob("evals/latency_25ms.json"))
    assert len(files) == 2 and "wrote 2 results files" in out
    result = json.loads(files[0].read_text())
    assert result["latency"] == 25 and set(result["by_nfe"]) == {"2"}  # DF keeps its own NFE
    assert result["by_nfe"]["2"]["latency"] == "25 ms (2 steps)"
    again = run_main("dfx.reevaluate", f"sweep={sweep}", "latency=25", "episodes_per_task=1").stdout
    assert "wrote 0 results files" in again  # resumable: finished files are kept
    # with no latency a re-evaluation is the training evaluation again, episode by episode: a run's own
    # results.json is the no-latency reference of its latency files (no `latency=none` pass needed)
    run_main("dfx.reevaluate", f"sweep={sweep}", "latency=none", "episodes_per_task=1", "where={seed:0}")
    run0 = next(p.parents[1] for p in sweep.rglob("evals/latency_none.json"))
    names = ("evals/latency_none.json", "results.json")
    again_none, trained = (json.loads((run0 / f).read_text())["by_nfe"] for f in names)
    assert {n: e["episodes"] for n, e in again_none.items()} == {n: trained[n]["episodes"] for n in again_none}
    # part of a sweep: only the runs launched with every override in where=
    one = run_main("dfx.reevaluate", f"sweep={sweep}", "latency=50", "episodes_per_task=1", "where={seed:1}").stdout
    assert "wrote 1 results files" in one
    assert [p.parts[-3] for p in sweep.rglob("evals/latency_50ms.json")] == ["seed=1"]
    bad = run_main("dfx.reevaluate", f"sweep={sweep}", "latency=50", "where=seed", check=False)
    assert bad.returncode == 1 and "where='seed' must map override keys to values" in bad.stderr
    table = run_main("dfx.aggregate", str(sweep), "--eval-file", "evals/latency_25ms.json").stdout
    assert "reach-v3" in table and "(n=2)" in table
    # a request with other settings never passes for the old file: refused before any rollout, naming both
    other = run_main("dfx.reevaluate", f"sweep={sweep}", "latency=25", "episodes_per_task=2", check=False)
    assert other.returncode == 1 and "episodes_per_task=1" in other.stderr and "episodes_per_task=2" in other.stderr
    assert json.loads(files[0].read_text())["episodes_per_task"] == 1
    redo = run_main("dfx.reevaluate", f"sweep={sweep}", "latency=25", "episodes_per_task=2", "overwrite=true").stdout
    assert "wrote 2 results files" in redo and json.loads(files[0].read_text())["episodes_per_task"] == 2
    # and the records say which checkpoint step, run state and protocol made them
    result = json.loads(files[0].read_text())
    assert result["run_state"] == "finished" and result["global_step"] > 0 and result["protocol"] == 2


def test_a_tables_extra_evaluation_adds_nfe_settings_to_the_training_evaluation(tmp_path):
    """``table.extra_eval`` (DF@1 in the field tables): ``extra_eval=true`` evaluates those rows' runs at the
    extra NFE settings with their own protocol, and the table shows them next to the training evaluation."""
    import yaml

    from dfx.report.runs import find_runs

    sweep = tmp_path / "sweep"
    run_cli(
        "dfx.train", "-m", "model=df_tiny", "task=reach-v3", "task.episodes_per_task=2", "debug=smoke", "seed=0,1",
        "task.max_episode_steps=60", f"paths.data_dir={tmp_path / 'data'}", f"hydra.sweep.dir={sweep}",
    )
    row = find_runs(sweep)[0].row
    multirun = sweep / "multirun.yaml"
    config = yaml.safe_load(multirun.read_text())
    config["table"] = {"title": "extra", "extra_eval": {"rows": [row], "nfe": [1], "name": "df_nfe_1"}}
    multirun.write_text(yaml.safe_dump(config))
    before = run_main("dfx.aggregate", str(sweep)).stdout
    assert "no evals/df_nfe_1.json (NFE [1])" in before and "extra_eval=true` adds it" in before
    clash = run_main("dfx.reevaluate", f"sweep={sweep}", "extra_eval=true", "latency=25", check=False)
    assert clash.returncode == 1 and "drop latency" in clash.stderr
    out = run_main("dfx.reevaluate", f"sweep={sweep}", "extra_eval=true").stdout
    assert "wrote 2 results files" in out
    run0 = find_runs(sweep)[0].path
    trained, extra = (json.loads((run0 / f).read_text()) for f in ("results.json", "evals/df_nfe_1.json"))
    assert set(extra["by_nfe"]) == {"1"} and extra["episodes_per_task"] == trained["episodes_per_task"]
    after = run_main("dfx.aggregate", str(sweep)).stdout
    assert "df_nfe_1" not in after  # nothing missing any more
    lines = [line for line in after.splitlines() if line.startswith(f"| {row}")]
    assert [line.split("|")[5].strip() for line in lines] == ["2", "1"], after  # DF@2 from training, DF@1 added
    assert "wrote 0 results files" in run_main("dfx.reevaluate", f"sweep={sweep}", "extra_eval=true").stdout
    config["table"]["extra_eval"] = {"nfe": [1]}  # a table spec without its rows and file name
    multirun.write_text(yaml.safe_dump(config))
    for command in (("dfx.aggregate", str(sweep)), ("dfx.reevaluate", f"sweep={sweep}", "extra_eval=true")):
        bad = run_main(*command, check=False)
        assert bad.returncode == 1 and "table.extra_eval=" in bad.stderr and "lacks ['name', 'rows']" in bad.stderr
