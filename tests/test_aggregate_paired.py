"""The aggregator's paired Δ columns and its handling of broken records (issues 10 and 11)."""

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from dfx.cli.aggregate import aggregate
from dfx.errors import ConfigError


def write_run(sweep: Path, row: str, seed: int, successes: dict[str, list[int]], method="fm", nfe=10, suite="toy"):
    run = sweep / row / f"seed={seed}"
    (run / ".hydra").mkdir(parents=True)
    (run / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump([row, f"seed={seed}", "task=toy"]))
    tasks = {
        t: {"success": float(np.mean(v)), "successes": int(sum(v)), "episodes": len(v),
            "episodes_detail": [{"seed": 1000 + i, "success": bool(x), "steps": 10} for i, x in enumerate(v)]}
        for t, v in successes.items()
    }
    ev = {"nfe": nfe, "success": float(np.mean([t["success"] for t in tasks.values()])), "success_ci95": [0, 1],
          "episodes": sum(len(v) for v in successes.values()), "policy_call_ms": 1.0, "tasks": tasks}
    (run / "results.json").write_text(json.dumps({"by_nfe": {str(nfe): ev}}))
    summary = {**ev, "tasks": {t: {k: v for k, v in d.items() if k != "episodes_detail"} for t, d in tasks.items()}}
    metrics = {"model": "fm_small", "method": method, "suite": suite, "params": {"total": 1, "path": 1},
               "eval": {str(nfe): summary}}
    (run / "metrics.json").write_text(json.dumps(metrics))
    (run / "done").write_text("")
    return run


def write_multirun(sweep: Path, config_name: str, table: dict | None = None) -> None:
    """A sweep folder's multirun.yaml: the config it was launched from (and a table block)."""
    sweep.mkdir()
    hydra = {"job": {"config_name": config_name}, "sweeper": {"params": {}}, "overrides": {"task": []}}
    (sweep / "multirun.yaml").write_text(yaml.safe_dump({"hydra": hydra, **({"table": table} if table else {})}))


def write_sweep(tmp_path, name="toy"):
    sweep = tmp_path / name
    write_multirun(sweep, name, {"delta_vs": "variant=ref", "title": "toy table"})
    rng = np.random.default_rng(0)
    for seed, rate in enumerate((0.60, 0.75, 0.90)):
        base = (rng.random(100) < rate).astype(int)
        better = base.copy()
        better[np.flatnonzero(base == 0)[:4]] = 1
        write_run(sweep, "variant=ref", seed, {"a": base[:50].tolist(), "b": base[50:].tolist()})
        write_run(sweep, "variant=new", seed, {"a": better[:50].tolist(), "b": better[50:].tolist()})
    return sweep


def test_paired_delta_column_excludes_zero_where_the_success_intervals_overlap(tmp_path):
    sweep = write_sweep(tmp_path)
    md = aggregate(sweep)["md"].read_text()
    assert md.count("|") and "Δ toy [95% CI]" in md and "P(>ref) toy" in md
    lines = {line.split(" | ")[0].strip("| "): line.split(" | ") for line in md.splitlines() if "variant=" in line}
    header = next(line for line in md.splitlines() if line.startswith("| run")).split(" | ")
    new, ref = lines["variant=new"], lines["variant=ref"]
    col = header.index("Δ toy [95% CI]")
    lo, hi = (float(x) for x in new[col].split("[")[1].rstrip("]").split(","))
    assert new[col].startswith("+4.0") and lo > 0
    assert ref[col] == "ref"
    # the unpaired success intervals of the two rows overlap
    mean_new, half_new = (float(x) for x in new[header.index("toy")].strip("*").split(" ± "))
    mean_ref, half_ref = (float(x) for x in ref[header.index("toy")].strip("*").split(" ± "))
    assert mean_new - half_new < mean_ref + half_ref
    assert "80% power" in md and "- toy:" in md
    # tables of a folder outside outputs/sweeps stay inside it
    assert (sweep / "tables" / "toy.md").is_file()
    csv = (sweep / "tables" / "toy.csv").read_text().splitlines()
    assert "delta_low" in csv[0] and "p_improvement" in csv[0]


def test_broken_metrics_are_listed_not_averaged_and_not_raised(tmp_path):
    sweep = write_sweep(tmp_path)
    (sweep / "variant=new" / "seed=1" / "metrics.json").write_text('{"model": "fm_sm')  # truncated
    (sweep / "variant=new" / "seed=2" / "metrics.json").write_text("{}")
    md = aggregate(sweep)["md"].read_text()
    assert "- broken: " in md and "seed=1/metrics.json cannot be read" in md
    assert "seed=2/metrics.json lacks model, method, params, eval" in md
    assert "(n=1)" in md  # variant=new keeps its one readable seed, and says so


def test_a_folder_named_like_a_project_sweep_takes_neither_its_title_nor_its_tables(tmp_path):
    from dfx.config import PROJECT_DIR

    sweep = write_sweep(tmp_path, name="main")
    spec = yaml.safe_load((sweep / "multirun.yaml").read_text())
    spec["hydra"]["job"]["config_name"] = "toy"  # launched from another config than the folder's name
    (sweep / "multirun.yaml").write_text(yaml.safe_dump(spec))
    before = Path(PROJECT_DIR, "outputs", "tables", "main.md")
    stamp = before.stat().st_mtime if before.exists() else None
    md = aggregate(sweep)["md"]
    assert md == sweep / "tables" / "main.md" and "### toy table" in md.read_text()
    assert (before.stat().st_mtime if before.exists() else None) == stamp


def test_per_row_references_and_the_paper_verdict_table(tmp_path):
    """Scaling-style table: each DF row against the baseline of its own scale; claims get verdicts."""
    sweep = tmp_path / "scale"
    sweep.mkdir()
    (sweep / "multirun.yaml").write_text(yaml.safe_dump({
        "table": {"title": "toy scaling", "plot": "scaling",
                  "delta_vs": {"model=df_a": "model=fm_a@10", "model=df_b": "model=fm_b@10"},
                  "paper": {"model=df_a@2": "+", "model=df_b@2": -1.0, "model=df_c@2": "+"}},
        "hydra": {"job": {"config_name": "scale"}, "sweeper": {"params": {}}, "overrides": {"task": []}},
    }))
    rng = np.random.default_rng(1)
    for seed in range(3):
        base = (rng.random(100) < 0.7).astype(int)
        better = base.copy()
        better[np.flatnonzero(base == 0)[:6]] = 1  # df_a: +6 points on every seed
        write_run(sweep, "model=fm_a", seed, {"a": base.tolist()})
        write_run(sweep, "model=df_a", seed, {"a": better.tolist()}, method="df", nfe=2)
        write_run(sweep, "model=fm_b", seed, {"a": base.tolist()})
        write_run(sweep, "model=df_b", seed, {"a": base.tolist()}, method="df", nfe=2)  # identical to its baseline
    paths = aggregate(sweep)
    assert paths["png"].stat().st_size > 0  # success vs total and per-path parameters
    md = paths["md"].read_text()
    lines = [line for line in md.splitlines() if line.startswith("| model=")]
    rows = {line.split(" | ")[0].strip("| "): line.split(" | ") for line in lines}
    assert rows["model=fm_a"][6] == "ref" and rows["model=fm_b"][6] == "ref"
    assert rows["model=df_a"][6].startswith("+6.0") and rows["model=df_b"][6].startswith("+0.0")
    assert "model=fm_a at NFE 10 for model=df_a; model=fm_b at NFE 10 for model=df_b" in md
    verdicts = md.split("#### Paper vs dfx")[1]
    assert "| model=df_a@2 | better | +6.0 [" in verdicts and "| agrees |" in verdicts
    assert "| model=df_b@2 | -1.0 | +0.0 [+0.0, +0.0] | not separated; paper's value excluded |" in verdicts
    assert "| model=df_c@2 | better | — | not measured |" in verdicts


def test_a_table_includes_rows_another_sweep_trained(tmp_path):
    """peers.yaml-style: the peer sweep's rows next to the main sweep's DF row, Δ against it."""
    main = write_sweep(tmp_path, "main")  # variant=ref and variant=new, 3 seeds
    peers = tmp_path / "peers"
    peers.mkdir()
    (peers / "multirun.yaml").write_text(yaml.safe_dump({
        "table": {"title": "peers", "include": ["main"], "include_rows": ["variant=ref"],
                  "delta_vs": {"variant=peer": "variant=ref"}},
        "hydra": {"job": {"config_name": "toy_peers"}, "sweeper": {"params": {}}, "overrides": {"task": []}},
    }))
    for seed in range(3):
        ref = json.loads((main / "variant=ref" / f"seed={seed}" / "results.json").read_text())
        tasks = {t: [int(e["success"]) for e in d["episodes_detail"]] for t, d in ref["by_nfe"]["10"]["tasks"].items()}
        write_run(peers, "variant=peer", seed, tasks)  # the same episodes as the reference: Δ = 0
    md = aggregate(peers)["md"].read_text()
    rows = {line.split(" | ")[0].strip("| ") for line in md.splitlines() if line.startswith("| variant=")}
    assert rows == {"variant=ref", "variant=peer"}  # variant=new of the main sweep is not included
    assert "| variant=peer | fm | 0.00M | 0.00M | 10 |" in md and "+0.0 [+0.0, +0.0]" in md
    # a table over fewer seeds than the sweep it includes keeps every row on its own seeds
    spec = yaml.safe_load((peers / "multirun.yaml").read_text())
    spec["hydra"]["sweeper"]["params"] = {"seed": "0,1"}
    (peers / "multirun.yaml").write_text(yaml.safe_dump(spec))
    two = aggregate(peers)["md"].read_text()
    assert "| variant=ref |" in two and "(n=2)" in two.split("| variant=ref |")[1].split("\n")[0]
    spec["hydra"]["sweeper"]["params"] = {}
    (peers / "multirun.yaml").write_text(yaml.safe_dump(spec))
    (tmp_path / "main").rename(tmp_path / "gone")

    alone = aggregate(peers)["md"].read_text()  # without the reference row: the peer's cells, no Δ
    assert "| variant=peer |" in alone and "not included: main" in alone
    (tmp_path / "gone").rename(tmp_path / "main")
    spec = yaml.safe_load((peers / "multirun.yaml").read_text())
    spec["table"]["include_rows"] = {"variant=ref": "variant=peer_ref"}  # toy_peers has no sweeps/ file
    (peers / "multirun.yaml").write_text(yaml.safe_dump(spec))
    with pytest.raises(ConfigError, match="needs sweeps/toy_peers.yaml to check them against"):
        aggregate(peers)


def test_a_sweep_that_fixes_its_suite_in_its_config_lists_no_finished_run_as_missing(tmp_path):
    """ablation.yaml sets `override task: hard_mixed`: its launches name no task=, its runs' suite is not mt10."""
    sweep = write_sweep(tmp_path, "fixed_suite")
    for run in sweep.glob("variant=*/seed=*"):
        (run / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump([run.parent.name, run.name]))
    combos = [[f"seed={s}", f"variant={v}"] for s in range(4) for v in ("ref", "new")]
    (sweep / "launches.yaml").write_text(yaml.safe_dump([{"time": "t", "runs": combos}]))
    md = aggregate(sweep)["md"].read_text()
    missing = [line for line in md.splitlines() if line.startswith("- missing")]
    assert missing == ["- missing: seed=3 variant=ref", "- missing: seed=3 variant=new"]


def test_a_row_may_stand_in_for_another_sweeps_identical_runs_and_is_refused_when_they_differ(tmp_path):
    """sweeps/shared_layers.yaml: its L_s=1 row is the main sweep's df_small on hard_mixed, checked config by config."""
    from omegaconf import OmegaConf

    from dfx.cli.compose import compose_sweep

    main, shared = tmp_path / "main", tmp_path / "shared_layers"
    for sweep, config_name in ((main, "main"), (shared, "shared_layers")):
        write_multirun(sweep, config_name)
    rng = np.random.default_rng(1)
    for seed in range(3):
        base = (rng.random(100) < 0.7).astype(int)
        worse = base.copy()
        worse[np.flatnonzero(base == 1)[:5]] = 0
        for sweep, overrides, successes in (
            (main, ["task=hard_mixed", "model=df_small"], base),
            (main, ["task=mt10", "model=df_small"], worse),  # another suite: not taken
            (shared, ["shared_layers=0"], worse),
        ):
            halves = {"a": successes[:50].tolist(), "b": successes[50:].tolist()}
            suite = "mt10" if "task=mt10" in overrides else "hard_mixed"
            run = write_run(sweep / suite, overrides[-1], seed, halves, "df", 2, suite)
            (run / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump([f"seed={seed}", *overrides]))
            if sweep is main:
                OmegaConf.save(compose_sweep("main", [f"seed={seed}", *overrides]), run / "config.yaml", resolve=True)
    md = aggregate(shared)["md"].read_text()
    table = [line for line in md.splitlines() if line.startswith("| shared_layers=") and " | df | " in line]
    rows = {line.split(" | ")[0].strip("| "): line for line in table}
    assert set(rows) == {"shared_layers=0", "shared_layers=1"}
    assert "| ref |" in rows["shared_layers=1"] and "-5.0 [" in rows["shared_layers=0"]
    assert "missing:" not in md  # (field_twin, twin's reference, is not in this fixture: named as not included)

    # a run trained before a key existed (its config lacks eval.latency_mode) did what the default does
    older = main / "hard_mixed" / "model=df_small" / "seed=0" / "config.yaml"
    cfg = OmegaConf.load(older)
    del cfg.eval["latency_mode"]
    OmegaConf.save(cfg, older)
    assert "| ref |" in aggregate(shared)["md"].read_text()

    changed = main / "hard_mixed" / "model=df_small" / "seed=1" / "config.yaml"
    changed.write_text(changed.read_text().replace("lr: 0.0005", "lr: 0.001", 1))

    with pytest.raises(ConfigError, match=r"train differently:\n  model.lr: 0.001 there, 0.0005 here"):
        aggregate(shared)


@pytest.mark.parametrize("name, row", [("ablation", "variant=df"), ("alpha", "alpha=0.3"),
                                       ("shared_layers", "shared_layers=1"), ("scaling", "model=df_small")])
def test_the_reference_rows_taken_from_main_compose_to_mains_training(name, row):
    """Every sweep that takes main's df_small on hard_mixed for one of its rows would train exactly that run."""
    from dfx.cli.compose import compose_sweep
    from dfx.run_identity import training_of

    for seed in (0, 2):
        main = training_of(compose_sweep("main", ["model=df_small", f"seed={seed}", "task=hard_mixed"]))
        assert training_of(compose_sweep(name, [row, f"seed={seed}", "task=hard_mixed"])) == main


def test_included_runs_are_filtered_by_suite_and_checked_against_the_sweep_that_takes_them(tmp_path):
    """sweeps/scaling.yaml takes main's df_small/fm_small on hard_mixed only, each checked."""
    from omegaconf import OmegaConf

    from dfx.cli.compose import compose_sweep
    from dfx.report.runs import sweep_runs, sweep_table_spec

    main, scaling = tmp_path / "main", tmp_path / "scaling"
    for sweep, config_name in ((main, "main"), (scaling, "scaling")):
        write_multirun(sweep, config_name)
    for task in ("mt10", "hard_mixed"):
        for model in ("df_small", "df_tiny"):
            run = write_run(main / task, f"model={model}", 0, {"a": [1, 0]}, "df", 2, task)
            overrides = ["seed=0", f"task={task}", f"model={model}"]
            (run / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump(overrides))
            OmegaConf.save(compose_sweep("main", overrides), run / "config.yaml", resolve=True)
    spec = sweep_table_spec(scaling)
    assert spec["include_suites"] == ["hard_mixed", "twin"]
    taken = [(r.row, r.suite) for r in sweep_runs(scaling, spec)]
    assert taken == [("model=df_small", "hard_mixed")]  # not mt10's, not a row scaling does not take

    config = main / "hard_mixed" / "model=df_small" / "seed=0" / "config.yaml"
    config.write_text(config.read_text().replace("max_steps: 3000", "max_steps: 300"))

    with pytest.raises(ConfigError, match="trainer.max_steps: 300 there, 3000 here"):
        sweep_runs(scaling, spec)


def test_a_rows_config_composed_once_gives_each_seed_what_composing_with_its_seed_gives():
    """The results page composes a row once and sets each seed: the whole resolved config (the callbacks'
    ${seed} interpolation included) must equal a compose with seed=<s>, for the sweep and for conf/train.yaml."""
    from omegaconf import OmegaConf

    from dfx.config import compose_config, compose_sweep
    from dfx.report.runs import composed_row, row_overrides, with_seed

    def plain(cfg):
        return OmegaConf.to_container(cfg, resolve=True)

    for name in ("main", None):
        once = composed_row(name, "model=df_small", "hard_mixed")
        for seed in ("0", "3"):
            overrides = row_overrides("model=df_small", seed, "hard_mixed")
            direct = compose_sweep(name, overrides) if name else compose_config("train", overrides)
            assert plain(with_seed(once, seed)) == plain(direct)
        assert plain(with_seed(once, "3"))["callbacks"]["rank_seed"]["seed"] == 3
        assert once.seed == 0  # the cached config itself is not changed


def test_a_run_its_own_sweep_now_trains_otherwise_is_listed_as_stale_not_averaged(tmp_path):
    """A preset changed after a sweep's run finished (e.g. a tuned lr): the table must not average the old
    training into the row it now names; it lists the run with what changed, and dfx.queue says to retrain it."""
    from omegaconf import OmegaConf

    from dfx.cli.compose import compose_sweep
    from dfx.cli.queue import queue_lines

    main = tmp_path / "main"
    write_multirun(main, "main")
    for seed in (0, 1, 2):
        run = write_run(main / "mt10", "model=df_small", seed, {"a": [1, 0, 1]}, "df", 2, "mt10")
        overrides = [f"seed={seed}", "task=mt10", "model=df_small"]
        (run / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump(overrides))
        OmegaConf.save(compose_sweep("main", overrides), run / "config.yaml", resolve=True)
    assert "stale" not in aggregate(main)["md"].read_text()
    old = main / "mt10" / "model=df_small" / "seed=1" / "config.yaml"
    old.write_text(old.read_text().replace("lr: 0.0005", "lr: 0.001", 1))

    md = aggregate(main)["md"].read_text()
    assert (f"- stale: {old.parent} was trained otherwise than sweeps/main.yaml trains model=df_small now "
            "(model.lr: 0.001 there, 0.0005 here): train it again") in md
    assert "(n=2)" in md  # the row's cell is over the two seeds trained as the sweep trains them now

    import contextlib
    import io

    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        lines, _ = queue_lines("main", ["seed=1", "task=mt10", "model=df_small"], tmp_path)
    assert lines == []  # training skips a finished run, so it is not queued: the message says what to do
    assert f"model.lr: 0.001 there, 0.0005 here): delete {old.parent} to queue it again" in err.getvalue()


def test_a_table_whose_included_sweep_has_not_run_is_written_and_says_so(tmp_path):
    """scaling, peers, ablation... take rows from main: without main the table still comes out, its
    own rows complete, and the missing sweep is named with the command that makes it."""
    sweep = write_sweep(tmp_path)
    spec = yaml.safe_load((sweep / "multirun.yaml").read_text())
    spec["table"]["include"] = ["main"]
    (sweep / "multirun.yaml").write_text(yaml.safe_dump(spec))
    md = aggregate(sweep)["md"].read_text()
    assert "| variant=new |" in md and "| variant=ref |" in md
    assert f"not included: main ({tmp_path / 'main'} does not exist: run `make table-main` first)" in md
    (tmp_path / "main").mkdir()
    assert "not included" not in aggregate(sweep)["md"].read_text()


def test_delta_against_the_same_row_in_another_evaluation_file(tmp_path):
    # What a later evaluation (e.g. under latency) costs each row: each run's evals/slow.json is its
    # results.json with 3 successes of every seed turned into failures; fast.json is unchanged.
    sweep = write_sweep(tmp_path)
    for run in sweep.glob("variant=*/seed=*"):
        results = json.loads((run / "results.json").read_text())
        (run / "evals").mkdir()
        (run / "evals" / "fast.json").write_text(json.dumps(results))
        flipped = 0
        for episode in results["by_nfe"]["10"]["tasks"]["a"]["episodes_detail"]:
            if episode["success"] and flipped < 3:
                episode["success"], flipped = False, flipped + 1
        (run / "evals" / "slow.json").write_text(json.dumps(results))
    (sweep / "variant=ref" / "seed=2" / "evals" / "fast.json").unlink()
    md = aggregate(sweep, eval_file="evals/slow.json", vs_eval_file="evals/fast.json")["md"].read_text()
    header = next(line for line in md.splitlines() if line.startswith("| run")).split(" | ")
    rows = {line.split(" | ")[0].strip("| "): line.split(" | ") for line in md.splitlines() if "variant=" in line}
    col = header.index("Δ toy [95% CI]")
    # 3 of 100 episodes per seed: -3.0 points on both rows, no row is "ref"; ref's seed 2 has no fast.json
    assert rows["variant=new"][col].startswith("-3.0") and rows["variant=ref"][col].startswith("-3.0")
    assert "the same row and seed in evals/fast.json" in md and "no evals/fast.json" in md
    assert (sweep / "tables" / "toy-slow-vs-fast.md").is_file() and "Paper vs dfx" not in md


def test_the_reading_says_where_the_reference_row_stands_against_each_row(tmp_path):
    sweep = tmp_path / "toy"
    write_multirun(sweep, "toy", {"delta_vs": "variant=ref", "title": "toy table", "standing": True})
    for seed, spread in zip(range(3), (0, 1, -1)):  # per seed, against ref's 25 of 50: +4, -6 and 0 episodes ± spread
        ref = [1] * 25 + [0] * 25
        write_run(sweep, "variant=ref", seed, {"a": ref})
        write_run(sweep, "variant=up", seed, {"a": [1] * (29 + spread) + [0] * (21 - spread)})
        write_run(sweep, "variant=down", seed, {"a": [1] * (19 + spread) + [0] * (31 - spread)})
        write_run(sweep, "variant=same", seed, {"a": ref})
        write_run(sweep, "variant=agree", seed, {"a": [1] * 35 + [0] * 15})  # +10 episodes on every seed
    write_run(sweep, "variant=pilot", 0, {"a": [0] + [1] * 24 + [0] * 5 + [1] + [0] * 19})  # one seed: marked
    md = aggregate(sweep)["md"].read_text()
    line = next(x for x in md.split("#### Readings")[1].splitlines() if x.startswith("- toy"))
    # per-seed Δ +8/+10/+6 and -12/-10/-14: mean ± t(2)·sd/√3 = ± 4.303 · 2/√3
    assert line.startswith("- toy: variant=ref@10 is **above** variant=down@10 (-12.0 [-17.0, -7.0]; Holm: holds); "
                           "**not separated from** variant=pilot@10 (+0.0 [-")
    assert ("], n=1), variant=same@10 (+0.0 [+0.0, +0.0]); **below** variant=up@10 (+8.0 [+3.0, +13.0]; "
            "Holm: holds)") in line
    # seeds agreeing exactly (+20 three times): no zero-width t interval, the episode bootstrap, outside Holm
    agree = line.split("variant=agree@10 (")[1]
    assert agree.startswith("+20.0 [+") and agree.endswith("; Holm: untested (seeds agree exactly)).")
    assert not agree.startswith("+20.0 [+20.0, +20.0]")
    spec = yaml.safe_load((sweep / "multirun.yaml").read_text())  # per-row references: one line per reference
    spec["table"]["delta_vs"] = {"variant=up": "variant=ref@10", "variant=down": "variant=same@10",
                                 "variant=pilot": "variant=same@10"}
    (sweep / "multirun.yaml").write_text(yaml.safe_dump(spec, sort_keys=False))  # lines in the order named
    lines = [x for x in aggregate(sweep)["md"].read_text().split("#### Readings")[1]
             .splitlines() if x.startswith("- toy")]
    assert lines[0] == "- toy: variant=ref@10 is **below** variant=up@10 (+8.0 [+3.0, +13.0]; Holm: holds)."
    assert lines[1].startswith("- toy: variant=same@10 is **above** variant=down@10 (-12.0 [-17.0, -7.0]; "
                               "Holm: holds); "
                               "**not separated from** variant=pilot@10 (+0.0 [-")
    assert len(lines) == 2


def write_ref_up_down(sweep: Path, seeds: int, same: bool = False) -> None:
    """Successes of 50 episodes per seed: ref 25, up 29 (30 at seed 1, 28 at seed 2, so the seeds' Δ spread),
    down 19 (and same 25)."""
    rows = {"variant=ref": 25, "variant=up": 29, "variant=down": 19} | ({"variant=same": 25} if same else {})
    for seed in range(seeds):
        for row, successes in rows.items():
            successes += (0, 1, -1)[seed] if row == "variant=up" else 0
            write_run(sweep, row, seed, {"a": [1] * successes + [0] * (50 - successes)})


def test_standing_vs_adds_readings_against_rows_the_cells_delta_is_not_taken_against(tmp_path):
    # The cells' Δ stay against ref; the reading adds where `up` stands against down and same (per seed, up
    # has 10 ± 1 and 4 ± 1 more successes of 50: +20 and +8 points ± 2), with its own Holm line over those two.
    sweep = tmp_path / "toy"
    write_multirun(sweep, "toy", {"delta_vs": "variant=ref", "title": "toy table", "standing": True,
                                  "standing_vs": {"variant=down": "variant=up@10", "variant=same": "variant=up@10"}})
    write_ref_up_down(sweep, seeds=3, same=True)
    md = aggregate(sweep)["md"].read_text()
    reading = md.split("#### Readings")[1]
    lines = [x for x in reading.splitlines() if x.startswith("- toy")]
    assert lines[0].startswith("- toy: variant=ref@10 is **above** variant=down@10 (-12.0")
    assert lines[1] == ("- toy: variant=up@10 is **above** variant=down@10 (-20.0 [-25.0, -15.0]; Holm: holds), "
                        "variant=same@10 (-8.0 [-13.0, -3.0]; Holm: holds).")
    assert len(lines) == 2
    assert "Holm over the 2 comparisons of the readings the Δ columns do not show" in reading
    header = next(line for line in md.splitlines() if line.startswith("| run")).split(" | ")
    down = next(line for line in md.splitlines() if line.startswith("| variant=down")).split(" | ")
    assert down[header.index("Δ toy [95% CI]")].startswith("-12.0")  # the column is still against ref


def test_a_reference_no_finished_run_matches_is_listed_not_silently_dropped(tmp_path):
    sweep = tmp_path / "toy"
    write_multirun(sweep, "toy", {"delta_vs": "variant=rf", "title": "toy table", "standing": True,
                                  "standing_vs": {"variant=down": "variant=up@4", "variant=later": "variant=up"}})
    write_ref_up_down(sweep, seeds=2)
    md = aggregate(sweep)["md"].read_text()
    rows = "(rows so far: variant=down, variant=ref, variant=up)"
    assert f"- table.delta_vs names variant=rf, but no finished run has the row variant=rf {rows}" in md
    assert "- table.standing_vs names variant=up@4, but variant=up is evaluated at NFE 10 only" in md
    assert f"- table.standing_vs names variant=later, but no finished run has the row variant=later {rows}" in md
    assert "Δ toy" not in md  # no reference matched: no Δ column, and the table says why


def test_a_misspelt_table_setting_is_refused_with_the_one_meant(tmp_path):
    sweep = write_sweep(tmp_path)
    spec = yaml.safe_load((sweep / "multirun.yaml").read_text())
    spec["table"]["standings"] = True
    (sweep / "multirun.yaml").write_text(yaml.safe_dump(spec))
    with pytest.raises(ConfigError, match=r"table.standings is not a table setting; did you mean table.standing\?"):
        aggregate(sweep)
    assert not (sweep / "tables").exists()  # refused before anything is written
    spec["table"] = ["title", "standing"]  # a list, not a mapping of settings
    (sweep / "multirun.yaml").write_text(yaml.safe_dump(spec))
    with pytest.raises(ConfigError, match="it must be a mapping of settings"):
        aggregate(sweep)


def test_runs_trained_in_different_package_environments_are_noted(tmp_path):
    sweep = write_sweep(tmp_path)
    same = "python==3.12.1\nplatform==Linux-a\ntorch==2.11.0\nnumpy==2.2.6\n"
    for run in sweep.glob("variant=*/seed=*"):
        # platform is ignored, and so are the test tools (a run without pytest-xdist, one with it)
        tools = "pytest-xdist==3.9.0\n" if run.name == "seed=1" else ""
        (run / "environment.txt").write_text(same.replace("Linux-a", f"Linux-{run.name}") + tools)
    assert "package environments" not in aggregate(sweep)["md"].read_text()
    newer = sweep / "variant=new" / "seed=2"
    (newer / "environment.txt").write_text(same.replace("numpy==2.2.6", "numpy==2.3.0"))
    md = aggregate(sweep)["md"].read_text()
    note = next(line for line in md.splitlines() if "package environments" in line)
    assert "runs trained in 2 package environments (differing: numpy;" in note and "dfx.provenance" in note
    assert str(newer) in note
    assert "variant=new" in md.split("**Note:**")[0]  # the run stays in the table


def test_the_per_task_table_averages_each_task_over_seeds(tmp_path):
    sweep = tmp_path / "toy"
    write_multirun(sweep, "toy", {"title": "toy table"})
    for seed, (a, b) in enumerate(((1, 0), (1, 1), (0, 0))):  # task a: 2 of 3 seeds all succeed
        write_run(sweep, "variant=new", seed, {"a": [a] * 10, "b": [b] * 10})
    write_run(sweep, "variant=ref", 0, {"a": [0] * 10, "b": [1] * 10})
    md = aggregate(sweep)["tasks"].read_text()
    rows = {line.split(" | ")[0].strip("| "): [c.strip("*| ") for c in line.split(" | ")]
            for line in md.splitlines() if line.startswith("| variant=")}
    assert "| run | NFE | seeds | a | b | mean |" in md
    assert rows["variant=new"][2:] == ["3", "66.7", "33.3", "50.0"]
    assert rows["variant=ref"][2:] == ["1", "0.0", "100.0", "50.0"]
    assert "| **66.7** |" in md and "| **100.0** |" in md  # each task's best is bold


def test_an_evaluation_under_latency_shows_each_rows_delay_chunk_and_held_steps(tmp_path):
    """Under latency a row's table line says what each call cost in control steps against the chunk it had
    (H, from the run's config) and how long the robot held still; tables without latency do not."""
    sweep = write_sweep(tmp_path)
    assert "held %" not in aggregate(sweep)["md"].read_text()
    for run in sweep.glob("variant=*/seed=*"):
        results = json.loads((run / "results.json").read_text())
        slow = run.parent.name == "variant=ref"
        results["by_nfe"]["10"] |= {"latency": "145.46 ms (12 steps)" if slow else "24.91 ms (2 steps)",
                                    "latency_steps_mean": 12.0 if slow else 2.0, "held_share": 0.6 if slow else 0.2,
                                    "chunk_steps_mean": 8.0}
        (run / "evals").mkdir()
        (run / "evals" / "paper.json").write_text(json.dumps(results))
        (run / "config.yaml").write_text(yaml.safe_dump({"data": {"horizon": 16 if slow else 8}}))
    md = aggregate(sweep, tmp_path / "t", eval_file="evals/paper.json")["md"].read_text()
    header = next(line for line in md.splitlines() if line.startswith("| run")).split(" | ")
    rows = {line.split(" | ")[0].strip("| "): line.split(" | ") for line in md.splitlines() if "variant=" in line}
    got = {name: [rows[name][header.index(c)].strip(" |") for c in ("delay (steps)", "H", "held %")]
           for name in ("variant=ref", "variant=new")}
    assert got == {"variant=ref": ["12.0", "16", "60.0"], "variant=new": ["2.0", "8", "20.0"]}


def test_a_table_with_a_bench_file_shows_each_rows_batch_1_call(tmp_path, monkeypatch):
    import dfx.cli.aggregate as agg

    sweep = write_sweep(tmp_path)
    spec = yaml.safe_load((sweep / "multirun.yaml").read_text())
    spec["table"]["bench"] = "calls.json"
    (sweep / "multirun.yaml").write_text(yaml.safe_dump(spec))
    monkeypatch.setattr(agg, "PROJECT_DIR", str(tmp_path))
    assert "no calls.json: run `python -m dfx.bench mode=calls" in aggregate(sweep)["md"].read_text()
    models = {json.loads((run / "metrics.json").read_text())["model"] for run in sweep.glob("variant=*/seed=*")}
    (tmp_path / "calls.json").write_text(json.dumps({"p50_ms": {m: {"10": 12.5} for m in models}}))
    md = aggregate(sweep)["md"].read_text()
    header = [c.strip() for c in next(line for line in md.splitlines() if line.startswith("| run")).split("|")]
    row = [c.strip() for c in next(line for line in md.splitlines() if "variant=new" in line).split("|")]
    assert row[header.index("batch-1 call ms")] == "12.5" and "Batch-1 call:" in md


def test_a_difference_between_settings_of_a_knob_is_read_as_their_paired_delta(tmp_path):
    """``table.across``: α = 0.7 against α = 0.5 (not two cells side by side), a row named with @nfe pairing
    that NFE only, with its own Holm line; the cells' Δ stay against the table's reference."""
    sweep = tmp_path / "toy"
    write_multirun(sweep, "toy", {"delta_vs": "variant=ref", "title": "toy table",
                                  "across": {"variant=down@10": "variant=up@10"}})
    write_ref_up_down(sweep, seeds=3)
    md = aggregate(sweep)["md"].read_text()
    reading = md.split("#### Readings")[1]
    assert "Across a knob's settings" in reading
    lines = [x for x in reading.splitlines() if x.startswith("- toy")]
    assert lines == ["- toy: variant=up@10 is **above** variant=down@10 (-20.0 [-25.0, -15.0]; Holm: holds)."]
    assert "Holm over the 1 comparisons of the readings across settings" in reading


def test_a_tables_diagnosed_runs_say_how_each_row_fails(tmp_path):
    """Runs with ``evals/diagnose.json`` (dfx.diagnose) add a block per row and NFE: successes replayed, goal
    choice summed over seeds, chunk figures averaged; rows without the file are left out of it."""
    sweep = tmp_path / "toy"
    write_multirun(sweep, "toy", {"delta_vs": "variant=ref", "title": "toy table"})
    write_ref_up_down(sweep, seeds=2)
    for seed, (picks, median, between, mse) in enumerate([(40, 10.0, 3, 0.01), (30, 14.0, 1, 0.03)]):
        rollouts = {"episodes": 50, "successes": 25, "differs_from_record": seed, "picks_a_goal": picks,
                    "median_pick_step": median, "failures": 25, "failures_between_goals": between}
        chunks = {"mse": mse, "jitter_vs_demos": 2.0 + seed, "token_exact": 0.5}
        (sweep / "variant=ref" / f"seed={seed}" / "evals").mkdir()
        (sweep / "variant=ref" / f"seed={seed}" / "evals" / "diagnose.json").write_text(
            json.dumps({"by_nfe": {"10": {"rollouts": rollouts, "chunks": chunks}}}))
    md = aggregate(sweep)["md"].read_text()
    block = md.split("#### How each row fails")[1]
    rows = [line for line in block.splitlines() if line.startswith("| variant=")]
    assert rows == ["| variant=ref | 10 | toy | 2 | 50/100 | 1 | 70% | 12 | 4/50 | 0.0200 | 2.5 | 0.500 |"]


def test_an_evaluation_file_of_a_mid_training_checkpoint_is_left_out_and_named(tmp_path):
    sweep = write_sweep(tmp_path)
    for run in sorted(sweep.glob("variant=*/seed=*")):
        (run / "evals").mkdir()
        results = json.loads((run / "results.json").read_text())
        results |= {"final": run.name != "seed=0" or run.parent.name != "variant=new", "global_step": 45,
                    "run_state": "training"}
        (run / "evals" / "late.json").write_text(json.dumps(results))
    md = aggregate(sweep, eval_file="evals/late.json")["md"].read_text()
    assert "not final, left out:" in md and "variant=new/seed=0/evals/late.json (step 45, training)" in md
    row = next(line for line in md.splitlines() if line.startswith("| variant=new"))
    assert "(n=2)" in row


def test_a_gap_that_narrows_across_settings_is_read_as_a_paired_delta_of_the_delta(tmp_path):
    """table.gap_across: at setting a the row leads its reference by 4 of 50 episodes (+8 points) every seed,
    at b by 1, 2 and 0 (+2 ± 2): b's gap minus a's is −6, −4, −8: −6 ± t(2)·2/√3 = [−11, −1], narrower. With
    b's gap the same on every seed the seeds agree exactly: no zero-width interval, no separation."""
    gap = {"a": ["variant=da@10", "variant=fa@10"], "b": ["variant=db@10", "variant=fb@10"]}

    def reading(name: str, spread: tuple) -> str:
        sweep = tmp_path / name
        write_multirun(sweep, "toy", {"title": "toy table", "gap_across": gap})
        for seed in range(3):
            for row, successes in {"variant=da": 29, "variant=fa": 25, "variant=db": 26 + spread[seed],
                                   "variant=fb": 25}.items():
                write_run(sweep, row, seed, {"a": [1] * successes + [0] * (50 - successes)})
        text = aggregate(sweep)["md"].read_text().split("Gaps across settings:")[1]
        return next(x for x in text.splitlines() if x.startswith("- toy"))

    assert reading("spread", (0, 1, -1)) == ("- toy: the gap at b (+2.0) minus the gap at a (+8.0): -6.0 [-11.0, -1.0] "
                                             "over 3 seeds, narrower.")
    assert reading("agree", (0, 0, 0)) == ("- toy: the gap at b (+2.0) minus the gap at a (+8.0): -6.0 over 3 seeds, "
                                           "the seeds agree exactly, so no t interval: not separated.")
