"""Latency in the loop: how many control steps the world moves on while the policy computes a chunk.

``eval.latency`` (and ``dfx.evaluate latency=``) names what a call is charged:

- ``none`` — the world waits for the policy (the default; results identical to an evaluation
  without latency).
- ``measured`` — each call's own wall time on this machine (a batched call charges every episode in
  it the time of that call; batch 1 is one robot's).
- a number — that many milliseconds per call, e.g. ``25``.
- ``paper_action`` (alias ``paper``) — the paper's action latency (Table 5, expert only, P50: DF@2
  24.91 ms, StarVLA@10/4/2 145.46 / 58.05 / 29.20 ms); ``paper_e2e`` — its end-to-end latency (VLM +
  expert: 78.95 and 200.43 / 119.86 / 93.29 ms). Both were measured for a 1.5B model on LIBERO's GPU.
- ``{ms_per_nfe: a, fixed_ms: b}`` — a per-NFE model, ``b + a · NFE`` ms (e.g. fitted to
  ``dfx.bench`` at batch 1).
- ``{method: {nfe: ms}}`` — a table per method and NFE, e.g. from ``make bench-gpu``.

A call costs ``ceil(latency / control period)`` steps at ``eval.control_hz`` (default: the task's own
rate, Meta-World's 80 Hz; a slower robot makes the same latency cheaper in steps): a chunk that arrives
after the period's start misses that step, as real-time chunking charges it (``LATENCY_RULE``; records
before 2026-12-22 rounded). What the robot does meanwhile is ``eval.latency_mode``
(``dfx.eval.rollout.rollout_batch``): ``sync`` holds still and then runs the new chunk from its start;
``async`` keeps running its queue and asks for the next chunk early, by a rule never worse than waiting
(:func:`dfx.eval.executors.async_keep`); ``lerobot_async`` is LeRobot's async client (asks when its
queue is down to half a chunk, blends overlapping actions 0.3 old + 0.7 new).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from dfx.errors import ConfigError
from dfx.eval.executors import EXECUTORS
from dfx.methods import paper_latency

MODES = tuple(EXECUTORS)  # sync, async, lerobot_async: one executor each (dfx.eval.executors)
DEFAULT_MODE = MODES[0]  # eval.latency_mode's default, the one place it is written in Python (conf/*.yaml: sync)
LATENCY_RULE = "ceil"  # how a call's time becomes steps (results files record it; before 2026-12-22: round)


def check_mode(mode, control_hz) -> None:
    """``eval.latency_mode`` and ``eval.control_hz``, or a ConfigError naming the key and what is allowed."""
    if mode not in MODES:
        raise ConfigError(f"eval.latency_mode={mode!r} must be one of {', '.join(MODES)}")
    if control_hz is not None and (isinstance(control_hz, bool) or not isinstance(control_hz, (int, float))
                                   or control_hz <= 0):
        raise ConfigError(f"eval.control_hz={control_hz!r} must be a rate in Hz > 0 (null: the task's own)")


class Latency:
    """``delay_steps(call_seconds)``: control steps charged to one policy call at the current NFE."""

    def __init__(self, setting, method: str, nfe: int, fps: float):
        self.kind, self.ms = parse(setting, method, nfe)
        self.period_ms = 1000.0 / fps

    def delay_steps(self, call_seconds: float) -> int:
        if self.kind == "none":
            return 0
        ms = 1000.0 * call_seconds if self.kind == "measured" else self.ms
        return math.ceil(ms / self.period_ms - 1e-9)  # 1e-9: 37.5 ms at 12.5 ms a step is 3 steps, not 4

    @property
    def fixed_steps(self) -> int | None:
        """The steps every call costs under a fixed latency (None: none or measured)."""
        return self.delay_steps(0.0) if self.kind == "fixed" else None

    def describe(self) -> str:
        if self.kind == "none":
            return "none"
        if self.kind == "measured":
            return "measured"
        return f"{self.ms:g} ms ({self.fixed_steps} steps)"


def parse(setting, method: str, nfe: int) -> tuple[str, float | None]:
    """("none" | "measured" | "fixed", ms), or a ConfigError that says what is allowed."""
    allowed = ("none, measured, a number of milliseconds, paper_action (paper), paper_e2e, "
               "{ms_per_nfe: a, fixed_ms: b} or a mapping {method: {nfe: ms}}")
    if setting is None or setting == "none":
        return "none", None
    if setting == "measured":
        return "measured", None
    if setting in ("paper", "paper_action", "paper_e2e"):  # the paper's Table 5, P50 ms (dfx.methods)
        setting = paper_latency("e2e" if setting == "paper_e2e" else "action")
    if isinstance(setting, Mapping) and "ms_per_nfe" in setting:
        unknown = set(setting) - {"ms_per_nfe", "fixed_ms"}
        if unknown:
            raise ConfigError(
                f"eval.latency per-NFE model has unknown keys {sorted(unknown)}: give ms_per_nfe, fixed_ms"
            )
        try:
            per_nfe, fixed = float(setting["ms_per_nfe"]), float(setting.get("fixed_ms", 0.0))
        except (TypeError, ValueError):
            raise ConfigError(f"eval.latency={dict(setting)!r}: ms_per_nfe and fixed_ms must be numbers") from None
        if per_nfe < 0 or fixed < 0:  # a negative part would let a call give time back at some NFE
            raise ConfigError(f"eval.latency={dict(setting)!r}: ms_per_nfe and fixed_ms must each be >= 0")
        setting = fixed + per_nfe * int(nfe)
    if isinstance(setting, Mapping):
        by_nfe = setting.get(method)
        ms = None if by_nfe is None else {int(k): v for k, v in by_nfe.items()}.get(int(nfe))
        if ms is None:
            raise ConfigError(f"eval.latency has no entry for {method} at NFE {nfe}: give {{{method}: {{{nfe}: ms}}}}")
        setting = ms
    if isinstance(setting, bool):
        raise ConfigError(f"eval.latency={setting!r} is not one of {allowed}")
    try:
        ms = float(setting)
    except (TypeError, ValueError):
        raise ConfigError(f"eval.latency={setting!r} is not one of {allowed}") from None
    if ms < 0:
        raise ConfigError(f"eval.latency={setting!r} must be >= 0 ms")
    return "fixed", ms
