"""``python -m dfx.reevaluate sweep=outputs/sweeps/<name> latency=measured``: re-evaluate a whole sweep.

Every finished run of the sweep, and of the sweeps its table includes (``table.include``), is rolled
out again on its own suite and evaluation seeds, e.g. under an ``eval.latency`` setting, into
``<run>/evals/<name>.json`` (never the training record). A run whose file already holds this request's
settings is skipped, so an interrupted re-evaluation resumes; one made with other settings is refused
before any rollout (``overwrite=true`` redoes it).
Then: ``python -m dfx.aggregate <sweep> --eval-file evals/<name>.json``.
"""

from __future__ import annotations

import logging
from pathlib import Path

from omegaconf import OmegaConf

from dfx.cli.compose import compose_cli
from dfx.config import checked_nfes, to_plain
from dfx.errors import ConfigError, report_errors
from dfx.eval.latency import DEFAULT_MODE, check_mode
from dfx.eval.spec import EvalSpec, Output, latency_tag
from dfx.methods import method as entry
from dfx.rundir import RunDir

log = logging.getLogger("dfx.reevaluate")


def results_name(latency, name: str | None, latency_mode: str = DEFAULT_MODE, control_hz=None) -> str:
    if name:
        return name
    return "latency_none" if latency in (None, "none") else f"latency_{latency_tag(latency, latency_mode, control_hz)}"


def sweep_runs(sweep: Path, where: dict | None = None, rows: list[str] | None = None) -> list:
    """Finished runs of ``sweep`` and of the sweeps its table includes; with ``where`` (override key →
    value, e.g. ``{task: mt10}``), only the runs launched with all of those overrides; with ``rows``, only
    those rows' runs."""
    from dfx.report.runs import check_sweep_folder, missing_includes, sweep_table_spec
    from dfx.report.runs import sweep_runs as all_runs

    check_sweep_folder(sweep, "dfx.reevaluate")
    spec = sweep_table_spec(sweep)
    for line in missing_includes(sweep, spec):  # those runs are not re-evaluated; the table names them too
        log.warning(line)
    runs = [r for r in all_runs(sweep, spec) if r.done]
    if where is not None and not isinstance(where, dict):
        raise ConfigError(f"where={where!r} must map override keys to values, e.g. where={{task:mt10,seed:0}}")
    for key, value in (where or {}).items():
        have = sorted({o for r in runs for o in r.overrides if o.split("=", 1)[0] == key})
        if not have:
            keys = sorted({o.split("=", 1)[0] for r in runs for o in r.overrides})
            raise ConfigError(f"where={{{key}: {value}}}: no finished run of {sweep} was launched with {key}= "
                              f"(their keys: {', '.join(keys) or 'none'})")
        if f"{key}={value}" not in have:
            raise ConfigError(f"where={{{key}: {value}}}: no finished run of {sweep} has {key}={value} "
                              f"(they have {', '.join(have)})")
        runs = [r for r in runs if f"{key}={value}" in r.overrides]
    return [r for r in runs if rows is None or r.row in rows]


def own_nfes(nfe, method: str) -> list[int] | None:
    """The NFE settings to evaluate a run at: ``nfe`` where the method has them (a baseline list such as
    [10, 4, 2] leaves DF and ACT at their own), None = the run's own ``eval.nfe``."""
    if nfe is None:
        return None
    wanted = [nfe] if isinstance(nfe, int) else list(nfe)

    fixed = entry(method).own_nfes or entry(method).fixed_nfes
    if fixed:
        wanted = [n for n in wanted if n in fixed]
    return checked_nfes(wanted, method, key="nfe") if wanted else None


def reevaluate(sweep: Path, latency=None, nfe=None, episodes_per_task: int | None = None, batch_size: int = 50,
               name: str | None = None, overwrite: bool = False, latency_mode: str = DEFAULT_MODE,
               control_hz=None, where: dict | None = None, rows: list[str] | None = None,
               exact_nfe: bool = False) -> list[Path]:
    """Every finished run of ``sweep`` into ``evals/<name>.json``. A run whose file already answers this
    request (same settings) is skipped, so an interrupted re-evaluation resumes; a file made with other
    settings is refused, naming both, before any rollout (``overwrite=True`` redoes it). ``nfe`` is a
    baseline's list that other methods keep their own NFE for (:func:`own_nfes`), or with ``exact_nfe``
    (a table's ``extra_eval``, e.g. DF@1, 3 and 5) the settings every run is evaluated at."""
    from dfx.eval.checkpoint_eval import describe_settings, evaluate_checkpoint, evaluation_settings
    from dfx.eval.closed_loop import nfe_list

    check_mode(latency_mode, control_hz)  # before any file name or rollout is made of them
    plan, conflicts = [], []
    for run in sweep_runs(Path(sweep), where, rows):
        record = RunDir(run.path)
        cfg = OmegaConf.load(record.config_path)
        method = cfg.model.method
        wanted = checked_nfes(nfe, method, "nfe", cfg) if exact_nfe else own_nfes(nfe, method)
        nfes = wanted or nfe_list(to_plain(cfg.eval.nfe), cfg.model.eval_nfe[0])
        episodes = episodes_per_task or cfg.eval.episodes_per_task  # None: the training evaluation's
        out = record.eval_path(results_name(latency, name, latency_mode, control_hz))
        spec = EvalSpec(nfe=nfes, episodes_per_task=episodes, batch_size=batch_size,
                        max_steps=cfg.task.max_episode_steps, latency=latency, latency_mode=latency_mode,
                        control_hz=control_hz)
        if out.is_file() and not overwrite:
            import json

            old = evaluation_settings(json.loads(out.read_text()))
            header = spec.header(cfg.task.name)
            # the checkpoint's step is the run's, not the request's
            wanted = evaluation_settings({**header, "by_nfe": dict.fromkeys(nfes), "global_step": old["global_step"]})
            if wanted == old:
                log.info("%s exists with these settings: skipped", out)
                continue
            differ = {k for k in wanted if wanted[k] != old.get(k)}
            conflicts.append(
                f"{out} holds {describe_settings({k: old.get(k) for k in sorted(differ)})}, this request "
                f"{describe_settings({k: wanted[k] for k in sorted(differ)})}"
            )
            continue
        plan.append((record, cfg, spec, out))
    if conflicts:
        raise ConfigError(
            f"{len(conflicts)} results file(s) were made with other settings than this request:\n  "
            + "\n  ".join(conflicts[:5]) + ("\n  ..." if len(conflicts) > 5 else "")
            + "\npass overwrite=true to redo them, or name=<another file name> to keep both"
        )
    written = []
    for record, cfg, spec, out in plan:
        evaluate_checkpoint(record.last_checkpoint, spec, cfg.task, Output(out, tensorboard=False, overwrite=overwrite))
        written.append(out)
    return written


@report_errors
def main(argv: list[str] | None = None) -> None:
    logging.basicConfig(level=logging.INFO, format="[%(name)s] %(message)s")
    cfg = compose_cli("reevaluate", argv)
    latency = to_plain(cfg.latency)
    nfe, name, rows = to_plain(cfg.nfe), cfg.name, None
    if cfg.get("extra_eval"):  # the table's own extra evaluation (table.extra_eval), e.g. DF@1 in the field tables
        nfe, name, rows = extra_eval_request(Path(cfg.sweep), cfg)
    written = reevaluate(Path(cfg.sweep), latency, nfe, cfg.episodes_per_task, cfg.batch_size, name,
                         bool(cfg.get("overwrite", False)), cfg.latency_mode, cfg.control_hz,
                         to_plain(cfg.get("where")), rows, exact_nfe=rows is not None)
    if rows is not None:
        print(f"wrote {len(written)} results files; `python -m dfx.aggregate {cfg.sweep}` adds them to its table")
        return
    print(f"wrote {len(written)} results files; aggregate with: python -m dfx.aggregate {cfg.sweep} "
          f"--eval-file evals/{results_name(latency, name, cfg.latency_mode, cfg.control_hz)}.json")


def extra_eval_request(sweep: Path, cfg) -> tuple[list[int], str, list[str]]:
    """NFE settings, file name and rows of the sweep's ``table.extra_eval``; refused with anything that
    would make the file something other than what the table reads (a latency, another name or NFE)."""
    from dfx.report.runs import check_sweep_folder, checked_extra_eval, sweep_table_spec

    check_sweep_folder(sweep, "dfx.reevaluate")
    extra = checked_extra_eval(sweep_table_spec(sweep).get("extra_eval"))
    if not extra:
        raise ConfigError(f"extra_eval=true: {sweep}'s table has no extra_eval (rows, nfe, name) to evaluate")
    clashes = [key for key, default in (("latency", "none"), ("nfe", None), ("name", None), ("where", None),
                                        ("episodes_per_task", None))
               if to_plain(cfg.get(key)) != default]
    if clashes or cfg.latency_mode != "sync":
        raise ConfigError(f"extra_eval=true takes its NFE settings, name and rows from the table; "
                          f"drop {', '.join(clashes) or 'latency_mode'}")
    return list(extra["nfe"]), extra["name"], list(extra["rows"])

