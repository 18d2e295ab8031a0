"""``python -m dfx.evaluate ckpt=PATH [nfe=...] [episodes_per_task=N] [task=NAME] [latency=...] [out=FILE]``.

Closed-loop Meta-World rollouts of a checkpoint on the evaluation seeds (the same for every
checkpoint) → a results file, plus TensorBoard scalars and a figure of predicted vs demonstrated
chunks (``dfx.eval.checkpoint_eval``). The training run's own record is ``<run dir>/results.json``; a
re-evaluation writes ``<run dir>/evals/<suite>-nfe<...>-<N>ep.json`` next to it and never overwrites an
existing file unless ``overwrite=true``.
"""

from __future__ import annotations

import logging

from dfx.cli.compose import compose_cli
from dfx.config import to_plain
from dfx.errors import report_errors
from dfx.eval.checkpoint_eval import evaluate_checkpoint
from dfx.eval.spec import EvalSpec, Output


def print_results(results: dict) -> None:
    for nfe, r in results["by_nfe"].items():
        lo, hi = r["success_ci95"]
        print(
            f"{results['model']} NFE={nfe}: success {r['success']:.3f} [{lo:.3f}, {hi:.3f}], "
            f"{r['episodes']} episodes, {r['policy_call_ms']:.1f} ms per policy call"
        )
        for task, t in r["tasks"].items():
            faults = f", {len(t['faults'])} simulator faults" if t["faults"] else ""
            print(f"  {task:<28} {t['success']:.2f} ({t['successes']}/{t['episodes']}){faults}")


@report_errors
def main(argv: list[str] | None = None) -> None:
    logging.basicConfig(level=logging.INFO, format="[%(name)s] %(message)s")
    cfg = compose_cli("evaluate", argv)
    spec = EvalSpec(nfe=to_plain(cfg.nfe), episodes_per_task=cfg.episodes_per_task, batch_size=cfg.batch_size,
                    max_steps=cfg.max_steps, latency=to_plain(cfg.get("latency")), latency_mode=cfg.latency_mode,
                    control_hz=cfg.control_hz)
    # reevaluation: never onto the training run's own results.json unless out= says so
    output = Output(cfg.out, reevaluation=True, overwrite=bool(cfg.overwrite), unfinished=bool(cfg.unfinished))
    results = evaluate_checkpoint(cfg.ckpt, spec, cfg.get("task"), output)
    print_results(results)

