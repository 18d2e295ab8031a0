"""RESULTS.md is generated from results/: regenerating it changes nothing, and its tables are the records'."""

from pathlib import Path

import numpy as np

from dfx.cli.results import render_page
from dfx.config import PROJECT_DIR
from tests.test_aggregate_paired import write_multirun, write_run


def test_results_md_is_what_the_records_give():
    page = render_page(Path(PROJECT_DIR) / "results")
    committed = (Path(PROJECT_DIR) / "RESULTS.md").read_text()
    assert page == committed, "RESULTS.md differs from the records in results/: run `make results` and commit it"


def test_a_recorded_sweep_becomes_a_section_and_its_claims_rows_at_a_glance(tmp_path):
    root = tmp_path / "results"
    root.mkdir()
    sweep = root / "toy"
    write_multirun(sweep, "toy", {"delta_vs": "variant=ref", "title": "toy table", "paper": {"variant=new": 2.0}})
    rng = np.random.default_rng(0)
    for seed in range(3):
        base = (rng.random(100) < 0.7).astype(int)
        better = base.copy()
        better[np.flatnonzero(base == 0)[: 3 + seed]] = 1  # +3, +4, +5 points
        write_run(sweep, "variant=ref", seed, {"a": base.tolist()})
        write_run(sweep, "variant=new", seed, {"a": better.tolist()})
    page = render_page(root)
    assert "## `toy`: toy table" in page and "python -m dfx.aggregate" in page
    glance = page.split("## At a glance")[1].split("## Statistics")[0]
    assert "| toy | variant=new | toy | +2.0 | +4.0 [+1.5, +6.5] | 3 | agrees, same size |" in glance
    assert "## Tables without records yet" in page and "`main`" in page


def test_the_numerics_section_says_when_a_number_moved(tmp_path):
    import json

    from dfx.cli.results import numerics_section

    run = {"losses": [1.0, 0.5], "episodes": {"2": [[1, True, 40], [2, False, 500]]}}
    moved = {**run, "losses": [1.0, 0.5000001]}
    record = {"base_commit": "a" * 40, "head_commit": "b" * 40, "steps": 2, "episodes_per_task": 2, "task": "reach-v3",
              "models": {"df_small": {"base": run, "head": moved, "identical": {"losses": False, "episodes": True}}}}
    (tmp_path / "numerics.json").write_text(json.dumps(record))
    text = numerics_section(tmp_path / "numerics.json")
    assert "| df_small | 2 steps, DIFFER | 2 episodes, identical | 0.500000 |" in text and "aaaaaaaaaa" in text
    assert numerics_section(tmp_path / "absent.json") is None


def test_a_sweeps_reevaluations_get_a_table_each_and_their_cost_against_the_training_evaluation(tmp_path):
    import json

    root = tmp_path / "results"
    root.mkdir()
    sweep = root / "toy"
    write_multirun(sweep, "toy", {"delta_vs": "variant=ref", "title": "toy table",
                                  "evaluations": {"slow world": "evals/slow.json", "not run": "evals/later.json"}})
    for seed in range(3):
        for row, drop in (("variant=ref", 0), ("variant=new", 5 + seed)):
            run = write_run(sweep, row, seed, {"a": [1] * 40 + [0] * 10})
            slow = json.loads((run / "results.json").read_text())
            detail = slow["by_nfe"]["10"]["tasks"]["a"]["episodes_detail"]
            for episode in detail[:drop]:  # the new row loses `drop` episodes under the slow world
                episode["success"] = False
            slow["by_nfe"]["10"]["success"] = slow["by_nfe"]["10"]["tasks"]["a"]["success"] = (40 - drop) / 50
            (run / "evals").mkdir()
            (run / "evals" / "slow.json").write_text(json.dumps(slow))
    page = render_page(root)
    assert "### not run (`evals/later.json`)\n\nNot recorded yet: no run of this table has `evals/later.json`" in page
    slow_tables = page.split("### slow world (`evals/slow.json`)")[1].split("\n## ")[0].split("\n### ")[0]
    new = [line for line in slow_tables.splitlines() if line.startswith("| variant=new")]
    assert len(new) == 2  # Δ vs the reference row, then vs the same row's own evaluation
    assert "-12.0" in new[0] and "-12.0" in new[1]  # ref loses nothing: both Δ are the new row's loss


def test_a_record_of_the_default_suite_counts_as_the_grids_run_of_that_suite(tmp_path):
    """alpha.yaml's hard_mixed seed-0 runs were recorded before its grid listed ``task``: they are its
    ``task=hard_mixed`` runs, not "not yet recorded"; the twin runs are."""
    import yaml

    from dfx.cli.results import not_yet_recorded

    for alpha in ("0.15", "0.5", "0.7"):
        run = tmp_path / "alpha" / f"alpha={alpha}" / "seed=0"
        (run / ".hydra").mkdir(parents=True)
        (run / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump(["seed=0", f"alpha={alpha}"]))
        (run / "config.yaml").write_text(yaml.safe_dump({"task": {"name": "hard_mixed"}}))
        (run / "done").write_text("")
    missing = not_yet_recorded(tmp_path / "alpha")
    assert "- task=hard_mixed alpha=0.5: seed 1, 2" in missing
    assert "- task=twin alpha=0.5: seed 0, 1, 2" in missing
