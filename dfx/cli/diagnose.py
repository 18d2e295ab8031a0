"""``python -m dfx.diagnose run=RUN_DIR [nfe=...]``: how a run fails, per NFE (``dfx.eval.diagnostics``).

Replays the run's closed-loop evaluation with each step watched (reproducing its record's successes on the
machine it was evaluated on; on ``twin``, how soon a goal is picked and where failures end) and measures
its chunks against the demonstrations on the validation episodes (MSE, within-chunk jitter; DF's pass-1
token accuracy and its step from oracle tokens). Prints a paragraph per NFE and writes
``<run>/evals/diagnose.json``, which ``dfx.record`` carries into ``results/`` and the results page reads.
"""

from __future__ import annotations

import logging
from pathlib import Path

from dfx.atomic import write_json
from dfx.cli.compose import compose_cli
from dfx.config import ConfigError, checked_nfes, to_plain
from dfx.errors import report_errors
from dfx.methods import method
from dfx.rundir import RunDir, has_json, read_json

log = logging.getLogger("dfx.diagnose")

DIAGNOSE = "diagnose.json"


def diagnose(run: Path, nfe=None, episodes_per_task: int | None = None, batch_size: int | None = None,
             rollouts: bool = True, chunks: bool = True, val_batches: int = 8, root: Path | None = None,
             out: Path | None = None, overwrite: bool = False) -> dict:
    """The figures of ``dfx.eval.diagnostics`` for ``run`` at each NFE, written to ``out``."""
    from dfx.eval.diagnostics import chunk_figures, validation_batches
    from dfx.eval.diagnostics import rollouts as replay
    from dfx.policies.checkpoint import load_policy

    record = RunDir(Path(run))
    if not record.last_checkpoint.is_file():
        raise ConfigError(f"run={run} has no {record.last_checkpoint.relative_to(record.path)}: give a run directory "
                          "of dfx.train that holds its checkpoint (results/ keeps records, not checkpoints)")
    out = Path(out) if out else record.eval_path(DIAGNOSE.removesuffix(".json"))
    if out.exists() and not overwrite:
        raise ConfigError(f"{out} exists: pass overwrite=true to redo it, or out=<another file>")
    if not rollouts and not chunks:
        raise ConfigError("rollouts=false and chunks=false leave nothing to measure: keep one of them")
    results = read_json(record.results_path) if has_json(record.results_path) else {"by_nfe": {}}
    policy, cfg = load_policy(record.last_checkpoint)
    nfes = checked_nfes(nfe, cfg.model.method, "nfe", cfg) if nfe is not None else \
        [int(n) for n in results["by_nfe"]] or [policy.default_nfe]
    episodes = episodes_per_task or next((v["tasks"][t]["episodes"] for v in results["by_nfe"].values()
                                          for t in v["tasks"]), cfg.eval.episodes_per_task)
    for key, value in (("episodes_per_task", episodes), ("batch_size", batch_size), ("val_batches", val_batches)):
        if value is not None and (isinstance(value, bool) or not isinstance(value, int) or value < 1):
            raise ConfigError(f"{key}={value!r} must be an integer >= 1")
    by_nfe = {str(n): {} for n in nfes}
    if rollouts and cfg.task.get("env") is not None:
        for n in nfes:
            by_nfe[str(n)]["rollouts"] = replay(policy, cfg, n, episodes, batch_size or cfg.eval.batch_size,
                                                results["by_nfe"].get(str(n)))
    if chunks and method(cfg.model.method).peer:  # a LeRobot policy samples inside LeRobot: no context to sample from
        log.info("chunk figures skipped: model.method=%s is a LeRobot peer (they need dfx's encoder and sampler)",
                 cfg.model.method)
        chunks = False
    if chunks:
        figures = chunk_figures(policy, validation_batches(cfg, root, val_batches), nfes)
        for n in nfes:
            by_nfe[str(n)]["chunks"] = figures[n]
    diagnosis = {"run": str(record.path), "method": cfg.model.method, "suite": cfg.task.name,
                 "global_step": getattr(policy, "global_step", None), "by_nfe": by_nfe}
    write_json(out, diagnosis)
    return diagnosis


def undiagnosed_runs(sweep: Path, suites: list[str] | None) -> list[Path]:
    """The finished runs of ``sweep`` that hold their checkpoint and no ``evals/diagnose.json`` (on ``suites``)."""
    from dfx.report.runs import check_sweep_folder, find_runs

    check_sweep_folder(sweep, "dfx.diagnose sweep=")
    runs = [r for r in find_runs(sweep) if r.done and (suites is None or r.suite in suites)]
    return [r.path for r in runs if RunDir(r.path).last_checkpoint.is_file()
            and not RunDir(r.path).eval_path(DIAGNOSE.removesuffix(".json")).exists()]


@report_errors
def main(argv: list[str] | None = None) -> None:
    from dfx.eval.diagnostics import describe

    logging.basicConfig(level=logging.INFO, format="[%(name)s] %(message)s")
    cfg = compose_cli("diagnose", argv)
    if (cfg.run is None) == (cfg.sweep is None):
        raise ConfigError("give run=RUN_DIR (one run) or sweep=SWEEP_DIR (its finished runs not diagnosed yet)")
    runs = [Path(cfg.run)] if cfg.run else undiagnosed_runs(Path(cfg.sweep), to_plain(cfg.suites))
    for run in runs:
        d = diagnose(run, to_plain(cfg.nfe), cfg.episodes_per_task, cfg.batch_size, bool(cfg.rollouts),
                     bool(cfg.chunks), cfg.val_batches, Path(cfg.root) if cfg.root else None,
                     Path(cfg.out) if cfg.out and cfg.run else None, bool(cfg.overwrite))
        print(f"{d['run']} (step {d['global_step']}, {d['suite']})")
        for nfe, figures in d["by_nfe"].items():
            print(describe(int(nfe), d["method"], figures))
    if cfg.sweep:
        print(f"diagnosed {len(runs)} runs of {cfg.sweep}; "
              f"`python -m dfx.aggregate {cfg.sweep}` shows how each row fails")

