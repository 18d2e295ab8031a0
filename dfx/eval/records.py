"""An evaluation's record (``results.json``'s ``by_nfe`` entries): per task the successes with their Wilson
95% interval and every episode, the suite mean with its stratified bootstrap 95% interval, the policy's call
times, and (only when latency was charged) what the robot did while it waited.
"""

from __future__ import annotations

from dataclasses import asdict

import numpy as np

from dfx.eval.rollout import EpisodeResult
from dfx.eval.spec import PROTOCOL
from dfx.eval.stats import stratified_bootstrap_ci, wilson_interval

# without latency nothing is ever held: records stay as they were before latency modes
LATENCY_FIELDS = {"held_steps", "chunk_steps"}


def task_record(episodes: list[EpisodeResult], latency_charged: bool) -> dict:
    """One task's entry of ``tasks``: success, its interval, faults and every episode."""
    hidden = {"done"} | (set() if latency_charged else LATENCY_FIELDS)
    k = sum(e.success for e in episodes)
    return {
        "success": k / len(episodes),
        "successes": k,
        "episodes": len(episodes),
        "ci95": wilson_interval(k, len(episodes)),
        "faults": [e.fault for e in episodes if e.fault],
        "episodes_detail": [{k: v for k, v in asdict(e).items() if k not in hidden} for e in episodes],
    }


def suite_record(per_task: dict, nfe: int, call_times: list[float]) -> dict:
    """The suite's record at one NFE from its tasks' entries (:func:`task_record`)."""
    groups = [[e["success"] for e in t["episodes_detail"]] for t in per_task.values()]
    return {
        "protocol": PROTOCOL,
        "nfe": nfe,
        "success": float(np.mean([t["success"] for t in per_task.values()])),
        "success_ci95": stratified_bootstrap_ci(groups),
        "episodes": sum(t["episodes"] for t in per_task.values()),
        "policy_call_ms": 1000 * float(np.mean(call_times)) if call_times else float("nan"),
        "policy_calls": len(call_times),
        "tasks": per_task,
    }


def latency_record(per_task: dict, delay, latency_mode: str, control_hz: float, call_times: list[float]) -> dict:
    """What a record adds when latency was charged (``delay``: its :class:`dfx.eval.latency.Latency`)."""
    details = [e for t in per_task.values() for e in t["episodes_detail"]]
    return {
        "latency": delay.describe(),
        "latency_mode": latency_mode,
        "control_hz": control_hz,
        "held_steps_mean": float(np.mean([e["held_steps"] for e in details])),
        "held_share": sum(e["held_steps"] for e in details) / max(1, sum(e["steps"] for e in details)),
        "chunk_steps_mean": float(np.mean([c for e in details for c in e["chunk_steps"]] or [0])),
        # control steps charged per call (varies with the machine's load under `measured`)
        "latency_steps_mean": float(np.mean([delay.delay_steps(t) for t in call_times])) if call_times else 0.0,
    }


def without_episode_details(result: dict) -> dict:
    """A result without its per-episode records (for metrics.json; results.json keeps them)."""
    tasks = {t: {k: v for k, v in d.items() if k != "episodes_detail"} for t, d in result["tasks"].items()}
    return {**result, "tasks": tasks}
