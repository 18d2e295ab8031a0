"""A sweep's runs as a queue of commands for scripts/streams.sh (dfx.queue)."""

import pytest
import yaml

from dfx.cli.queue import main, queue_lines
from dfx.errors import ConfigError

TRAIN = ".venv/bin/python -m dfx.train --config-dir sweeps --config-name latency_chunk"


def finish(sweeps, name, overrides, suite="mt10"):
    run = sweeps / name / "_".join(overrides)
    (run / ".hydra").mkdir(parents=True)
    (run / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump(overrides))
    (run / "config.yaml").write_text(yaml.safe_dump({"task": {"name": suite}}))
    (run / "done").write_text("")


def test_the_grid_comes_seed_major_and_finished_runs_are_left_out(tmp_path):
    lines, total = queue_lines("latency_chunk", [], tmp_path)
    assert lines[:3] == [f"{TRAIN} seed=0 data.horizon=16 model=df_small",
                         f"{TRAIN} seed=0 data.horizon=16 model=fm_small",
                         f"{TRAIN} seed=1 data.horizon=16 model=df_small"]
    assert len(lines) == total == 6
    finish(tmp_path, "latency_chunk", ["seed=0", "data.horizon=16", "model=fm_small"], suite="moving")
    assert f"{TRAIN} seed=0 data.horizon=16 model=fm_small" not in queue_lines("latency_chunk", [], tmp_path)[0]
    assert len(queue_lines("latency_chunk", [], tmp_path)[0]) == 5


def test_a_command_line_value_replaces_the_grids_values_of_that_key(tmp_path, capsys):
    main(["latency_chunk", "seed=3,4", "model=fm_small", "--sweeps-dir", str(tmp_path)])
    out = capsys.readouterr()
    assert out.out.splitlines() == [f"{TRAIN} seed=3 data.horizon=16 model=fm_small",
                                    f"{TRAIN} seed=4 data.horizon=16 model=fm_small"]
    assert "2 of the grid's 2 runs to train" in out.err


@pytest.mark.parametrize("args, message", [(["nope"], "no sweep 'nope'"), (["main", "seed"], "not key=value"),
                                           (["main", "model=df_smal"], "df_smal")])
def test_a_bad_sweep_or_override_fails_before_any_line_is_written(tmp_path, args, message):
    with pytest.raises((ConfigError, Exception), match=message):
        queue_lines(args[0], args[1:], tmp_path)


def test_a_run_recorded_in_results_is_left_out_unless_it_was_trained_otherwise(tmp_path, capsys):
    """A fresh machine has no outputs/, but results/ still holds the runs its tables read: queueing them
    again would spend their hours twice. A record the sweep now trains otherwise (a tuned lr) is queued."""
    from omegaconf import OmegaConf

    from dfx.config import compose_sweep

    overrides = ["seed=0", "data.horizon=16", "model=fm_small"]
    finish(tmp_path / "results", "latency_chunk", overrides)
    config = tmp_path / "results" / "latency_chunk" / "_".join(overrides) / "config.yaml"
    OmegaConf.save(compose_sweep("latency_chunk", overrides), config, resolve=True)
    lines, total = queue_lines("latency_chunk", [], tmp_path / "outputs", tmp_path / "results")
    assert f"{TRAIN} seed=0 data.horizon=16 model=fm_small" not in lines and len(lines) == total - 1 == 5

    config.write_text(config.read_text().replace("lr: 0.0005", "lr: 0.001", 1))
    lines, _ = queue_lines("latency_chunk", [], tmp_path / "outputs", tmp_path / "results")
    assert f"{TRAIN} seed=0 data.horizon=16 model=fm_small" in lines and len(lines) == 6
    assert "recorded but trained otherwise than sweeps/latency_chunk.yaml trains it now (model.lr: 0.001 there, " \
           "0.0005 here): queued" in capsys.readouterr().err


def test_a_key_added_since_a_record_was_trained_counts_at_its_default_as_the_tables_count_it(tmp_path, capsys):
    """A record from before a key existed did what the key's default does: where the sweep sets it otherwise
    (field_tuning evaluates only a method's first NFE), the queue trains it again, as the tables list it stale."""
    from omegaconf import OmegaConf

    from dfx.config import compose_sweep
    from dfx.report.runs import Run, training_differences

    line = ".venv/bin/python -m dfx.train --config-dir sweeps --config-name field_tuning model=shortcut model.lr=0.001"
    overrides = ["model=shortcut", "model.lr=0.001"]
    finish(tmp_path / "results", "field_tuning", overrides)
    config = tmp_path / "results" / "field_tuning" / "_".join(overrides) / "config.yaml"
    full = OmegaConf.to_container(compose_sweep("field_tuning", overrides), resolve=True)
    del full["trainer"]["gradient_clip_val"]  # added since, and this sweep leaves it at its default
    OmegaConf.save(full, config)
    assert line not in queue_lines("field_tuning", [], tmp_path / "outputs", tmp_path / "results")[0]
    del full["eval"]["nfe"]  # added since, and this sweep sets it away from its default
    OmegaConf.save(full, config)
    assert line in queue_lines("field_tuning", [], tmp_path / "outputs", tmp_path / "results")[0]
    assert "(eval.nfe: [4, 2, 1] there, 4 here): queued" in capsys.readouterr().err
    run = Run(config.parent, ["model.lr=0.001", "model=shortcut", "seed=0"], done=True)
    assert training_differences(run, "field_tuning") == ["eval.nfe: [4, 2, 1] there, 4 here"]  # the tables agree


def test_the_queue_ends_with_its_training_hours_by_the_records_of_the_same_shape(tmp_path, capsys):
    """Per queued line, the median training time of the records of its model, suite, H and steps; a line with
    no record of its H takes a shorter H's (a lower bound, and said so); a resumed run's clock is left out."""
    import json

    from omegaconf import OmegaConf

    from dfx.config import compose_sweep

    def record(sweep, overrides, hours, resumed=None):
        finish(tmp_path / "results", sweep, overrides)
        run = tmp_path / "results" / sweep / "_".join(overrides)
        OmegaConf.save(compose_sweep("latency_chunk", overrides), run / "config.yaml", resolve=True)
        (run / "metrics.json").write_text(json.dumps({"train_wall_s": hours * 2400, "eval_wall_s": hours * 1200,
                                                      "resumed_from_step": resumed}))  # 2/3 training, 1/3 eval

    record("latency_chunk", ["seed=0", "data.horizon=16", "model=fm_small"], 0.5)
    record("latency_chunk", ["seed=1", "data.horizon=16", "model=fm_small"], 1.5)
    record("other", ["seed=2", "data.horizon=16", "model=fm_small"], 100.0, resumed=1000)  # not a whole run
    record("other", ["seed=0", "data.horizon=8", "model=df_small"], 0.25)
    main(["latency_chunk", "--sweeps-dir", str(tmp_path / "outputs"), "--results-dir", str(tmp_path / "results")])
    err = capsys.readouterr().err
    # fm_small seed 2: median(0.5, 1.5) = 1.0; df_small seeds 0-2 at H = 16 from H = 8's 0.25 each
    assert "4 of the grid's 6 runs to train" in err
    assert "about 1.8 run-hours (0.9 h on two streams) of training" in err
    assert "(3 of them from a shorter chunk length's records, so the figure is a lower bound)" in err

    (tmp_path / "results" / "other" / "seed=0_data.horizon=8_model=df_small" / "metrics.json").unlink()
    main(["latency_chunk", "--sweeps-dir", str(tmp_path / "outputs"), "--results-dir", str(tmp_path / "results")])
    assert "about 1.0 run-hours" in (err := capsys.readouterr().err) and "3 of the 4 lines have no record" in err
    assert "are not counted, so the figure is a lower bound" in err

    for metrics in (tmp_path / "results").glob("*/*/metrics.json"):
        metrics.unlink()
    main(["latency_chunk", "--sweeps-dir", str(tmp_path / "outputs"), "--results-dir", str(tmp_path / "results")])
    err = capsys.readouterr().err
    assert "run-hours" not in err and "no estimate of the hours: none of the 4 lines has records" in err


def test_a_record_of_the_default_suite_is_found_when_the_grid_later_lists_the_suite(tmp_path):
    """alpha.yaml trained on its default suite (hard_mixed, no task= override) before its grid listed
    ``task: twin,hard_mixed``: those records are the grid's task=hard_mixed runs, not runs to train again,
    and a record of another suite stands for nothing."""
    from omegaconf import OmegaConf

    from dfx.config import compose_sweep

    overrides = ["seed=0", "alpha=0.5"]
    finish(tmp_path / "results", "alpha", overrides)
    config = tmp_path / "results" / "alpha" / "_".join(overrides) / "config.yaml"
    OmegaConf.save(compose_sweep("alpha", overrides), config, resolve=True)
    lines, _ = queue_lines("alpha", ["seed=0", "alpha=0.5"], tmp_path / "outputs", tmp_path / "results")
    train = ".venv/bin/python -m dfx.train --config-dir sweeps --config-name alpha seed=0"
    assert lines == [f"{train} task=twin alpha=0.5"]
