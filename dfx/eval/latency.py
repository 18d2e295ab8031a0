"""Latency in the loop: how many control steps the world moves on while the policy computes a chunk.

``eval.latency`` (and ``dfx.evaluate latency=``):

- ``none`` — the world waits for the policy (the default; results identical to an evaluation
  without latency).
- ``measured`` — each call's own wall time on this machine (a batched call charges every episode in
  it the time of that call).
- a number — that many milliseconds per call, e.g. ``25``.
- ``{method: {nfe: ms}}`` — a latency model per method and NFE, e.g. measured at paper scale by
  ``make bench-gpu``; ``paper`` is the paper's own (Table 5: DF@2 24.91 ms, StarVLA@10/4/2
  145.46 / 58.05 / 29.20 ms).

A delay of ``round(latency / control period)`` steps is charged per call: during it the robot
executes what is left of the previous chunk, then holds its last action; the new chunk starts at the
index matching the elapsed time (real-time chunking's inference delay), so its first ``k`` actions
are skipped.
"""

from __future__ import annotations

from collections.abc import Mapping

from dfx.errors import ConfigError

PAPER = {"df": {2: 24.91}, "fm": {10: 145.46, 4: 58.05, 2: 29.20}}  # Table 5, action latency P50 (ms)


class Latency:
    """``delay_steps(call_seconds)``: control steps charged to one policy call at the current NFE."""

    def __init__(self, setting, method: str, nfe: int, fps: float):
        self.kind, self.ms = parse(setting, method, nfe)
        self.period_ms = 1000.0 / fps

    def delay_steps(self, call_seconds: float) -> int:
        if self.kind == "none":
            return 0
        ms = 1000.0 * call_seconds if self.kind == "measured" else self.ms
        return int(round(ms / self.period_ms))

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
    allowed = "none, measured, a number of milliseconds, paper, or a mapping {method: {nfe: ms}}"
    if setting is None or setting == "none":
        return "none", None
    if setting == "measured":
        return "measured", None
    if setting == "paper":
        setting = PAPER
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
