"""``python -m dfx.evaluate ckpt=PATH [nfe=...] [episodes_per_task=N] [task=NAME] [latency=...] [out=FILE]``.

Closed-loop Meta-World rollouts of a checkpoint on the evaluation seeds (the same for every
checkpoint) → a results file, plus TensorBoard scalars and a figure of predicted vs demonstrated
chunks (``dfx.eval.checkpoint_eval``). The training run's own record is ``<run dir>/results.json``; a
re-evaluation writes ``<run dir>/evals/<suite>-nfe<...>-<N>ep.json`` next to it and never overwrites an
existing file unless ``overwrite=true``.
"""

from __future__ import annotations

import logging

from dfx.cli import compose_cli
from dfx.config import to_plain
from dfx.errors import report_errors
from dfx.eval.checkpoint_eval import evaluate_checkpoint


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
    results = evaluate_checkpoint(
        cfg.ckpt, cfg.get("task"), cfg.nfe, cfg.episodes_per_task, cfg.batch_size, cfg.max_steps, cfg.out,
        overwrite=bool(cfg.overwrite),
        reevaluation=True,  # never onto the training run's own results.json unless out= says so
        latency=to_plain(cfg.get("latency")),
        unfinished=bool(cfg.unfinished),
        latency_mode=cfg.latency_mode,
        control_hz=cfg.control_hz,
    )
    print_results(results)


if __name__ == "__main__":
    main()
