"""The README's "Add a method" and "Add a simulator", followed to the letter: a toy constant-chunk method
and a toy 1-D point-mass simulator (tests/fixtures/plugins: one module each + one YAML each) train and
evaluate through dfx.train and dfx.evaluate with ``debug=smoke``, touching no file of dfx."""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import pytest

from tests.conftest import run_cli

PLUGINS = Path(__file__).parent / "fixtures" / "plugins"
ENV = {"DFX_PLUGINS": "toy_plugins.constant,toy_plugins.point_mass",
       "PYTHONPATH": os.pathsep.join(filter(None, [str(PLUGINS), os.environ.get("PYTHONPATH")]))}
SEARCHPATH = f"hydra.searchpath=[file://{PLUGINS / 'conf'}]"


def train(tmp: Path, *overrides: str) -> Path:
    run = tmp / "run"
    run_cli("dfx.train", SEARCHPATH, "debug=smoke", "eval.episodes_per_task=3", f"paths.data_dir={tmp / 'data'}",
            f"hydra.run.dir={run}", *overrides, env=ENV)
    return run


@pytest.mark.slow  # two training subprocesses
def test_a_new_method_and_a_new_simulator_train_and_evaluate(tmp_path):
    run = train(tmp_path, "model=constant", "task=point_mass")
    results = json.loads((run / "results.json").read_text())
    task = results["by_nfe"]["1"]["tasks"]["reach-target"]
    assert task["episodes"] == 3 and all(0 < e["steps"] <= 60 for e in task["episodes_detail"])
    # the simulator's expert wrote the data; its control rate is what a latency is converted at
    ckpt = next(run.rglob("*.ckpt"))
    out = tmp_path / "latency.json"
    run_cli("dfx.evaluate", f"ckpt={ckpt}", "episodes_per_task=2", "latency=200", f"out={out}", env=ENV)
    again = json.loads(out.read_text())["by_nfe"]["1"]
    assert again["control_hz"] == 10.0 and again["latency_steps_mean"] == 2.0
    # a built-in method on the new simulator: nothing in dfx names it either
    df = train(tmp_path / "df", "model=df_tiny", "task=point_mass")
    assert json.loads((df / "results.json").read_text())["by_nfe"]["2"]["tasks"]["reach-target"]["episodes"] == 3


def test_the_registries_find_plugins_and_refuse_unknown_names(monkeypatch):
    from dfx.envs.adapter import adapter
    from dfx.errors import ConfigError
    from dfx.methods import method

    monkeypatch.syspath_prepend(str(PLUGINS))
    monkeypatch.setenv("DFX_PLUGINS", ENV["DFX_PLUGINS"])
    assert method("constant").fixed_nfes == (1,) and adapter("point_mass").fps == 10.0
    with pytest.raises(ConfigError, match="must be one of .*'df'.*'constant'"):
        method("nope")
    with pytest.raises(ConfigError, match="no simulator adapter"):
        adapter("nope")
    monkeypatch.setenv("DFX_PLUGINS", "no_such_module")
    with pytest.raises(ConfigError, match="DFX_PLUGINS names 'no_such_module'"):
        method("nope2")
    sys.modules.pop("no_such_module", None)


def test_a_method_module_is_found_by_its_name(monkeypatch):
    """In dfx's tree ``model.method=<name>`` imports ``dfx/policies/<name>.py``; the same lookup, pointed at
    the fixtures' package, finds the toy method without DFX_PLUGINS."""
    from dfx import methods

    monkeypatch.syspath_prepend(str(PLUGINS))
    monkeypatch.delenv("DFX_PLUGINS", raising=False)
    monkeypatch.setattr(methods, "METHODS", {k: v for k, v in methods.METHODS.items() if k != "constant"})
    sys.modules.pop("toy_plugins.constant", None)
    methods.discover("constant", "toy_plugins")
    assert methods.METHODS["constant"].label == "constant chunk"


def test_every_cli_imports_the_plugins_at_start_and_a_bad_one_is_one_line(monkeypatch, tmp_path):
    """A missing module, a module that raises and one that registers ``df`` again each stop a CLI whose own
    method is built in (``model=df_small``) with one error line naming the module, before any work."""
    from tests.conftest import run_main

    (tmp_path / "raising_plugin.py").write_text("raise RuntimeError('half-written plugin')\n")
    (tmp_path / "df_again.py").write_text(
        "from dfx.methods import Method, register\n"
        "register(Method('df', 'another DF', print, 'any'))\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    for plugin, message in (("no_such_plugin", "which cannot be imported"),
                            ("raising_plugin", "whose import raised RuntimeError: half-written plugin"),
                            ("df_again", "model.method='df' is registered twice")):
        monkeypatch.setenv("DFX_PLUGINS", plugin)
        proc = run_main("dfx.params", "model=df_small", check=False)
        assert proc.returncode == 1 and "Traceback" not in proc.stderr, proc.stderr
        assert f"error: DFX_PLUGINS names {plugin!r}" in proc.stderr and message in proc.stderr, proc.stderr
        sys.modules.pop(plugin, None)


def test_a_plugin_that_breaks_the_method_contract_fails_in_one_line_before_any_work(monkeypatch, tmp_path):
    """A preset missing a key its builder reads, and a policy that cannot report its parameters: each one
    ``error:`` line naming the missing piece, before data generation, leaving no data and no run directory."""
    from dfx.errors import ConfigError
    from dfx.policies.contract import check_method_contract
    from tests.conftest import make_cfg

    monkeypatch.syspath_prepend(str(PLUGINS))
    monkeypatch.setenv("DFX_PLUGINS", "toy_plugins.broken")
    with pytest.raises(ConfigError, match=r"policy of method 'uncounted' \(Uncounted\) cannot report its param"):
        check_method_contract(make_cfg(SEARCHPATH, "model=uncounted", "task=reach-v3"))
    assert check_method_contract(make_cfg("model=df_tiny", "task=reach-v3")).method == "df"
    env = {**ENV, "DFX_PLUGINS": "toy_plugins.broken"}
    proc = run_cli("dfx.train", SEARCHPATH, "model=encoded", "debug=smoke", "task=reach-v3",
                   f"paths.data_dir={tmp_path / 'data'}", f"hydra.run.dir={tmp_path / 'runs' / 'run'}", env=env,
                   check=False)
    assert proc.returncode == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert "error: model=encoded: the builder of method 'encoded' reads model.encoder" in proc.stderr, proc.stderr
    assert "conf/model/encoded.yaml" in proc.stderr and not list(tmp_path.iterdir())


def test_an_unknown_method_lists_every_registered_one_and_how_to_add_one():
    from dfx.errors import ConfigError
    from dfx.methods import method

    with pytest.raises(ConfigError) as err:
        method("nope")
    for name in ("df", "fm", "regression", "mip", "shortcut", "meanflow", "act", "diffusion"):
        assert repr(name) in str(err.value)
    assert "DFX_PLUGINS" in str(err.value) and "dfx.methods.register" in str(err.value)


def test_a_simulator_missing_part_of_its_contract_is_named_at_its_first_lookup(monkeypatch):
    from dfx.envs import adapter as adapters
    from dfx.errors import ConfigError

    class HalfDone(adapters.Simulator):
        name = "half_done"

        def known_tasks(self):
            return ("reach",)

    monkeypatch.setitem(adapters.ADAPTERS, "half_done", HalfDone)
    with pytest.raises(ConfigError, match=r"HalfDone does not implement instruction, make, reset, fps \(README"):
        adapters.adapter("half_done")
