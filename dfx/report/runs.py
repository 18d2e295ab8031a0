"""Which runs a sweep holds and expected: run discovery, the table spec, and missing runs.

One record per run (``metrics.json``, trusted only with its ``done`` marker); a run's row key is its
overrides minus the seed (and minus the suite, which becomes a column). Runs that the sweep's
launches asked for but that are missing, unfinished or broken are listed, never averaged.
"""

from __future__ import annotations

import functools
import json
from dataclasses import dataclass
from pathlib import Path

import yaml

from dfx import run_environment
from dfx.config import PROJECT_DIR, compose_config, compose_sweep
from dfx.errors import ConfigError
from dfx.run_identity import NOT_IDENTITY, default_suite, differences, training_of, with_added_keys
from dfx.rundir import MULTIRUN, RunDir, has_json, multirun_config, read_json, read_launches, staged
from dfx.sweep import expand_overrides, sweep_overrides


@dataclass
class Run:
    path: Path
    overrides: list[str]
    done: bool
    metrics: dict | None = None
    ignore: tuple[str, ...] = ()  # keys that do not change a run's identity (Hydra's exclude_keys)
    broken: str | None = None  # why a finished run's records cannot be used
    stale: str | None = None  # how the sweep's config now trains this finished run's row otherwise
    alias: str | None = None  # the row it stands for in another sweep's table (table.include_rows mapping)

    @property
    def seed(self) -> str:
        return dict(o.split("=", 1) for o in self.overrides).get("seed", "0")

    @property
    def suite(self) -> str:
        if self.metrics and self.metrics.get("suite"):
            return self.metrics["suite"]
        return dict(o.split("=", 1) for o in self.overrides).get("task", default_suite())

    @property
    def row(self) -> str:
        if self.alias:
            return self.alias
        keep = [o for o in self.overrides if o.split("=", 1)[0] not in (*NOT_IDENTITY, *self.ignore)]
        return ",".join(sorted(keep)) or "default"


def identity_free_keys(sweep_dir: Path) -> tuple[str, ...]:
    """The sweep's ``override_dirname.exclude_keys`` (progress bars, paths...), minus the seed."""
    hydra = multirun_config(sweep_dir).get("hydra", {})
    keys = ((hydra.get("job") or {}).get("config") or {}).get("override_dirname", {}).get("exclude_keys", [])
    return tuple(k for k in keys if k != "seed")


REQUIRED_METRICS = ("model", "method", "params")  # and "eval", unless the suite has no simulator


def read_metrics(path: Path) -> tuple[dict | None, str | None]:
    """(metrics, None), or (None, why it cannot be used): unreadable, truncated, or missing keys."""
    try:
        metrics = json.loads(path.read_text())
    except (OSError, ValueError) as err:
        return None, f"{path} cannot be read ({type(err).__name__}: {err})"
    required = list(REQUIRED_METRICS)
    if isinstance(metrics, dict) and not without_closed_loop(path.parent):
        required.append("eval")
    missing = [k for k in required if not isinstance(metrics, dict) or k not in metrics]
    if missing:
        return None, f"{path} lacks {', '.join(missing)}"
    return metrics, None


def without_closed_loop(run_dir: Path) -> bool:
    """A run whose suite has no simulator (``task.env: null``, e.g. synthetic) or that was trained with
    ``eval.episodes_per_task=0``: its record has losses and validation metrics, no success rates."""
    path = RunDir(run_dir).config_path
    if not path.is_file():
        return False
    cfg = yaml.safe_load(path.read_text()) or {}
    return (cfg.get("task") or {}).get("env") is None or (cfg.get("eval") or {}).get("episodes_per_task") == 0


def check_sweep_folder(folder: Path, command: str) -> None:
    """Refuse a folder that holds no sweep (``multirun.yaml``) and no run (``.hydra/overrides.yaml``)."""
    folder = Path(folder)
    if not folder.is_dir():
        raise ConfigError(f"{folder} is not a folder: run the sweep first (e.g. `make table-{folder.name}`)")
    if not (folder / MULTIRUN).is_file() and not any(folder.rglob(".hydra/overrides.yaml")):
        raise ConfigError(
            f"{folder} holds no sweep or run (no multirun.yaml, no run directory with .hydra/overrides.yaml): "
            f"{command} reads a sweep folder such as outputs/sweeps/main or results/main"
        )


def find_runs(sweep_dir: Path) -> list[Run]:
    ignore = identity_free_keys(sweep_dir)
    runs = []
    for hydra_dir in sorted(sweep_dir.rglob(".hydra")):
        if staged(hydra_dir):
            continue
        run_dir = RunDir(hydra_dir.parent)
        overrides = run_dir.overrides()
        if overrides is None:
            continue
        finished = run_dir.done
        metrics, broken = read_metrics(run_dir.metrics_path) if finished else (None, None)
        runs.append(Run(run_dir.path, overrides, finished and broken is None, metrics, ignore, broken))
    return runs


def sweep_runs(sweep_dir: Path, spec: dict) -> list[Run]:
    """The sweep's runs, plus the finished runs of the rows ``table.include`` takes from sibling sweeps
    (``include_rows``; all of them if not given; only suites in ``include_suites`` if given), e.g. the
    peers' table next to the main sweep's DF.

    ``include_rows`` may map a row of the other sweep to a row of this one (``{variant=df:
    shared_layers=1}``): those runs then stand for that row. Every included run is checked to be the
    run this sweep would train for its row (``check_same_training``), where the sweep's config is
    in ``sweeps/``. Only the seeds this sweep's grid asks for are included (main has 5 seeds, a table of
    3 keeps its cells over the same 3 seeds in every row)."""
    runs = find_runs(sweep_dir)
    name = launched_config_name(sweep_dir) or sweep_dir.name
    checkable = (Path(PROJECT_DIR) / "sweeps" / f"{name}.yaml").is_file()  # not for test fixtures
    if checkable:
        for run in runs:
            mark_stale(run, name)
    own = {(r.row, r.suite, r.seed) for r in runs if r.done}
    seeds = grid_seeds(sweep_dir)
    rows, suites = spec.get("include_rows"), spec.get("include_suites")
    if isinstance(rows, dict) and not checkable:
        raise ConfigError(f"table.include_rows maps rows, which needs sweeps/{name}.yaml to check them against")
    for other in spec.get("include") or []:
        folder = sweep_dir.parent / other
        if not folder.is_dir():  # listed by missing_includes: the table is written without those rows
            continue
        for run in find_runs(folder):
            if not run.done or (rows is not None and run.row not in rows) or (suites and run.suite not in suites):
                continue
            if seeds is not None and run.seed not in seeds:
                continue
            if isinstance(rows, dict):
                run.alias = rows[run.row]
            if (run.row, run.suite, run.seed) in own:  # this sweep trained that run itself
                continue
            if checkable:
                check_same_training(run, other, name)
            runs.append(run)
    return runs


def grid_seeds(sweep_dir: Path) -> set[str] | None:
    """The seeds the sweep's grid asks for (``hydra.sweeper.params.seed`` of ``sweeps/<name>.yaml``, else of its
    ``multirun.yaml``), None where it names none."""
    name = launched_config_name(sweep_dir)
    for path in ([Path(PROJECT_DIR) / "sweeps" / f"{name}.yaml"] if name else []) + [sweep_dir / MULTIRUN]:
        if path.is_file():
            params = ((yaml.safe_load(path.read_text()) or {}).get("hydra") or {}).get("sweeper", {}).get("params")
            if params and "seed" in params:
                return {combo[0].split("=", 1)[1] for combo in expand_overrides([f"seed={params['seed']}"])}
    return None


@functools.cache
def row_training(name: str, row: str, seed: str, suite: str) -> dict:
    """``training_of`` the run ``sweeps/<name>.yaml`` trains for that row, seed and suite; cached: a results
    page asks for each run several times."""
    return training_of(with_seed(composed_row(name, row, suite), seed))


@functools.cache
def default_training(row: str, seed: str, suite: str) -> dict:
    """``training_of`` the plain ``conf/train.yaml`` for that row: what a key did before a sweep set it."""
    return training_of(with_seed(composed_row(None, row, suite), seed))


@functools.cache
def composed_row(name: str | None, row: str, suite: str):
    """The row's config from ``sweeps/<name>.yaml`` (``conf/train.yaml`` for None), composed once for all its
    seeds (a Hydra compose is most of a results page's time), unresolved."""
    overrides = row_overrides(row, "0", suite)
    return compose_sweep(name, overrides) if name else compose_config("train", overrides)


def with_seed(cfg, seed: str):
    """``cfg`` with the value Hydra parses from ``seed=<seed>``: what composing with that override gives, since
    it sets one plain value and a defaults list can only interpolate group choices; anything that reads
    the seed does so by interpolation, resolved afterwards."""
    import copy

    from hydra.core.override_parser.overrides_parser import OverridesParser

    cfg = copy.deepcopy(cfg)
    cfg.seed = OverridesParser.create().parse_override(f"seed={seed}").value()
    return cfg


def row_overrides(row: str, seed: str, suite: str) -> list[str]:
    return [*([] if row == "default" else row.split(",")), f"seed={seed}", f"task={suite}"]


def training_differences(run: Run, name: str) -> list[str]:
    """How the finished ``run`` trained otherwise than ``sweeps/<name>.yaml`` trains its row now, one
    ``key: value there, value here`` line each (nothing where they agree)."""
    from omegaconf import OmegaConf

    ours = row_training(name, run.row, run.seed, run.suite)
    theirs = with_added_keys(training_of(OmegaConf.load(RunDir(run.path).config_path)), ours,
                             lambda: default_training(run.row, run.seed, run.suite))
    return differences(theirs, ours)


def check_same_training(run: Run, other: str, name: str) -> None:
    """Refuse an included run that is not the run ``sweeps/<name>.yaml`` would train for its row."""
    config = RunDir(run.path).config_path
    if not config.is_file():
        raise ConfigError(f"table.include: {run.path} has no {config.name}, so it cannot stand for {run.row} of {name}")
    # which NFE settings a run was evaluated at decides which of its cells exist, not what it trained: another
    # sweep's FM stands for FM beside DF@k although this sweep's config evaluates at more NFE (df_steps)
    differ = [d for d in training_differences(run, name) if not d.startswith("eval.nfe:")]
    if differ:
        raise ConfigError(
            f"table.include lets {other}'s run {run.path} stand for "
            f"{run.row} of sweeps/{name}.yaml, but they train differently:\n  " + "\n  ".join(differ)
            + f"\nRun that row in {name} instead, or take it out of include_rows."
        )


def mark_stale(run: Run, name: str) -> None:
    """A sweep's own finished run that ``sweeps/<name>.yaml`` now trains otherwise (a preset's lr changed
    since) is no longer one of its cells: it is listed, with what changed, until it is trained again."""
    if not run.done or not RunDir(run.path).config_path.is_file():
        return
    differ = training_differences(run, name)
    if differ:
        run.done = False
        run.stale = (f"{run.path} was trained otherwise than sweeps/{name}.yaml trains {run.row} now ("
                     + "; ".join(differ) + "): train it again")


def expected_runs(sweep_dir: Path) -> list[list[str]]:
    """Override combinations any launch of the sweep asked for, without hydra.* keys: every launch
    recorded in ``launches.yaml``, else (older sweeps, fixtures) the last launch's ``multirun.yaml``."""
    from omegaconf import OmegaConf

    launches, path = read_launches(sweep_dir), sweep_dir / MULTIRUN
    if launches is not None:
        combos = [combo for launch in launches for combo in launch["runs"]]
    elif path.is_file():
        combos = expand_overrides(sweep_overrides(OmegaConf.load(path)))
    else:
        return []
    unique = {tuple(o for o in combo if not o.startswith("hydra.")): None for combo in combos if combo}
    return [list(combo) for combo in unique]


def launched_config_name(sweep_dir: Path) -> str | None:
    hydra = multirun_config(sweep_dir).get("hydra") or {}
    return (hydra.get("job") or {}).get("config_name")


# what a sweep's ``table`` block may say (dfx.aggregate, dfx.report.*, dfx.results read them)
TABLE_KEYS = ("title", "include", "include_rows", "include_suites", "delta_vs", "standing", "standing_vs", "across",
              "gap_across",
              "qualify", "paper", "paper_source", "extra_eval", "bench", "plot", "evaluations")


def sweep_table_spec(sweep_dir: Path) -> dict:
    """How to present the sweep: the ``table`` block of the sweep config it was launched from
    (``sweeps/<config name>.yaml``, the current source), else of the ``multirun.yaml`` it wrote. A
    folder is never taken for a sweep because of its name alone. A key no table reads is refused, so a
    misspelt one does not silently drop a column or a reading."""
    name = launched_config_name(sweep_dir)
    candidates = [sweep_dir / MULTIRUN]
    if name:
        candidates.insert(0, Path(PROJECT_DIR) / "sweeps" / f"{name}.yaml")
    for path in candidates:
        if path.is_file():
            spec = (yaml.safe_load(path.read_text()) or {}).get("table")
            if spec:
                check_table_keys(spec, path)
                return spec
    return {"title": f"sweep {sweep_dir.name}"}


def check_table_keys(spec: dict, path: Path) -> None:
    import difflib

    if not isinstance(spec, dict):
        raise ConfigError(f"{path}: table is {spec!r}; it must be a mapping of settings, e.g. `table: {{title: ...}}`")
    for key in spec:
        if key not in TABLE_KEYS:
            close = difflib.get_close_matches(str(key), TABLE_KEYS, n=1)
            hint = f"did you mean table.{close[0]}? " if close else ""
            raise ConfigError(f"{path}: table.{key} is not a table setting; {hint}"
                              f"the settings are {', '.join(TABLE_KEYS)}")


def evaluations(run: Run, eval_file: str | None, extra_file: str | None = None) -> dict:
    """NFE → evaluation: metrics.json's (the end-of-training evaluation) or ``<run>/<eval_file>``'s.
    ``extra_file`` (``table.extra_eval``): a later evaluation of the run at more NFE settings, added to the
    training evaluation's (which wins where both hold one)."""
    if eval_file is None:
        extra = read_json(run.path / extra_file)["by_nfe"] if extra_file and has_json(run.path / extra_file) else {}
        return extra | (run.metrics.get("eval") or {})
    path = run.path / eval_file
    return read_json(path)["by_nfe"] if has_json(path) and final_evaluation(read_json(path)) else {}


def final_evaluation(results: dict) -> bool:
    """Whether a results file holds the run's numbers: not an evaluation of a mid-training checkpoint
    (``final: false``; files from before that key: ``run_state: training``), which no table reads as the run's."""
    return results.get("final", results.get("run_state") != "training") is not False


def episode_records(run: Run, eval_file: str | None, extra_file: str | None = None) -> dict[str, dict[str, dict]]:
    """NFE → task → evaluation seed → success, from the run's results file (empty if it has none), with
    ``extra_file``'s NFE settings added as in :func:`evaluations`."""
    path = run.path / eval_file if eval_file else RunDir(run.path).results_path
    extra = episode_records(run, extra_file) if extra_file and eval_file is None else {}
    if not has_json(path):
        return extra
    results = read_json(path)  # a damaged file is a ConfigError naming it, never a silently empty cell
    if "by_nfe" not in results:
        return extra
    by_nfe = results["by_nfe"] if final_evaluation(results) else {}
    return extra | {
        str(nfe): {
            task: {int(e["seed"]): float(e["success"]) for e in t.get("episodes_detail") or []}
            for task, t in ev["tasks"].items()
        }
        for nfe, ev in by_nfe.items()
    }


def extra_eval_file(extra: dict | None, run: Run) -> str | None:
    """``table.extra_eval: {rows: [...], nfe: [...], name: <name>}``: ``evals/<name>.json``, which adds NFE
    settings to the training evaluation of those rows' runs (e.g. DF@1, which DF's training evaluation does
    not run); ``python -m dfx.reevaluate sweep=<sweep> extra_eval=true`` writes it."""
    return f"evals/{extra['name']}.json" if extra and run.row in extra["rows"] else None


def checked_extra_eval(extra: dict | None) -> dict | None:
    """``table.extra_eval`` (None where the table has none) with its three keys, or a ConfigError naming what
    it lacks; checked once where the spec is read, so :func:`extra_eval_file` can trust it."""
    if extra is None:
        return None
    missing = sorted({"rows", "nfe", "name"} - set(extra))
    if missing:
        raise ConfigError(f"table.extra_eval={extra!r} lacks {missing}: give rows, nfe and name, e.g. "
                          "{rows: [model=df_small], nfe: [1], name: df_nfe_1}")
    return extra


def missing_includes(sweep_dir: Path, spec: dict) -> list[str]:
    """A problem line for each sweep ``table.include`` names that has not been run (no folder)."""
    return [f"not included: {other} ({sweep_dir.parent / other} does not exist: run `make table-{other}` first)"
            for other in spec.get("include") or [] if not (sweep_dir.parent / other).is_dir()]


def problems_of(sweep_dir: Path, runs: list[Run]) -> list[str]:
    found = {(r.row, r.suite, r.seed) for r in runs}
    found_any_suite = {(r.row, r.seed) for r in runs}
    problems = [f"broken: {r.broken}" if r.broken else f"stale: {r.stale}" if r.stale else f"unfinished: {r.path}"
                for r in runs if not r.done]
    ignore = identity_free_keys(sweep_dir)
    for combo in expected_runs(sweep_dir):
        expected = Run(sweep_dir, combo, False, None, ignore)
        # a sweep that fixes its suite in its config (e.g. `override task: hard_mixed`) names no task=
        named_suite = any(o.split("=", 1)[0] == "task" for o in combo)
        if (named_suite and (expected.row, expected.suite, expected.seed) not in found) or (
            not named_suite and (expected.row, expected.seed) not in found_any_suite
        ):
            shown = [o for o in combo if o.split("=", 1)[0] not in ignore]
            problems.append(f"missing: {' '.join(shown)}")
    return problems


def environment_notes(runs: list[Run]) -> list[str]:
    """One line when the table's finished runs were trained with different package versions (their
    ``environment.txt``): such runs may differ for that reason alone. Runs without the file are skipped."""
    envs: dict[tuple, list[Run]] = {}
    for run in runs:
        path = RunDir(run.path).environment_path
        if run.done and path.is_file():
            packages = {k: v for k, v in run_environment.parse(path.read_text()).items()
                        if k not in ("platform", "cpu") and k not in run_environment.TOOLING}
            envs.setdefault(tuple(sorted(packages.items())), []).append(run)
    if len(envs) < 2:
        return []
    (first, first_runs), *others = envs.items()
    changed = sorted({line.split(":")[0] for other, _ in others
                      for line in run_environment.differences(dict(first), dict(other))})
    return [f"runs trained in {len(envs)} package environments (differing: {', '.join(changed)}; "
            f"`python -m dfx.provenance {first_runs[0].path} {others[0][1][0].path}`)"]
