"""What a run trained with besides its config: Python, platform and every installed package's version.

A rerun that does not match an earlier one to the last digit is first a question of versions (a fresh
install resolves a dependency range again), so each run records them in ``<run>/environment.txt``;
``python -m dfx.provenance RUN_A RUN_B`` prints what differs between two runs: their environments, then
their outcomes (final losses, and per NFE the success rate and how many paired episodes, same task and
evaluation seed, ended otherwise), so a run trained again on a fresh machine is checked against its record.
"""

from __future__ import annotations

import sys
from pathlib import Path

from dfx.run_environment import (  # noqa: F401 - the library half, re-exported for callers of this module
    TOOLING,
    differences,
    environment_lines,
    git_commit,
    parse,
    record_commit,
    record_environment,
)
from dfx.rundir import RunDir, has_json, read_json


def outcome_lines(a, b) -> list[str]:
    """How two runs' outcomes compare: each final loss both record, and per NFE both evaluated the success
    rates and the paired episodes (task, evaluation seed) whose success differs."""
    lines = []
    finals = [(r.read_metrics() if r.metrics_path.is_file() else {}).get("final") or {} for r in (a, b)]
    for key in sorted(finals[0].keys() & finals[1].keys()):
        x, y = finals[0][key], finals[1][key]
        lines.append(f"final {key}: {x:.6g} and {y:.6g}" + (" (identical)" if x == y else ""))
    if not (has_json(a.results_path) and has_json(b.results_path)):
        return lines + ["results: not both evaluated"]
    by_nfe = [read_json(r.results_path)["by_nfe"] for r in (a, b)]
    for nfe in sorted(by_nfe[0].keys() & by_nfe[1].keys(), key=int):
        episodes = [{(task, e["seed"]): bool(e["success"]) for task, t in side[nfe]["tasks"].items()
                     for e in t["episodes_detail"]} for side in (by_nfe[0], by_nfe[1])]
        common = episodes[0].keys() & episodes[1].keys()
        differ = sum(episodes[0][k] != episodes[1][k] for k in common)
        rates = [100 * side[nfe]["success"] for side in by_nfe]
        lines.append(f"NFE {nfe}: success {rates[0]:.1f} and {rates[1]:.1f}; {differ} of {len(common)} paired "
                     "episodes ended otherwise")
    return lines


def main(argv: list[str] | None = None) -> None:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 2:
        raise SystemExit("usage: python -m dfx.provenance RUN_A RUN_B  (two run directories)")
    runs = [RunDir(Path(run)) for run in args]
    texts = []
    for run in runs:
        if not run.environment_path.is_file():
            raise SystemExit(f"error: {run.environment_path} not found: runs record their environment from this "
                             "version of dfx on")
        texts.append(parse(run.environment_path.read_text()))
    changed = differences(*texts)
    print("\n".join(changed) if changed else "same environment")
    print("\n".join(outcome_lines(*runs)))

