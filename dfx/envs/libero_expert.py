"""A scripted pick-and-place expert for LIBERO-Object ("pick up the X and place it in the basket"), from the
simulator's object poses, acting through LIBERO's own controller with its 7-dim relative action at 20 Hz.

Each phase steers the end effector towards a waypoint, the action being ``GAIN`` × the position error
clipped to ±1 (LIBERO's OSC moves at most 5 cm per unit; orientation is never commanded): above the object
(``APPROACH`` over its centre), down to ``GRASP_DZ`` from its centre with the gripper open, close for
``CLOSE_STEPS``, lift by ``LIFT``, over the basket at that height, down to ``RELEASE`` above the basket, open.
A phase ends when its waypoint is within ``TOL`` (``GRASP_TOL`` for the descent) or after ``PHASE_STEPS``.
The first object of the task's objects of interest is picked, the last is the basket (LIBERO's
``obj_of_interest``). Not yet wired into ``dfx.generate`` (docs/suites.md, LIBERO).

Measured 2026-12-24 (initial states 0-4 of each LIBERO-Object task, without cameras, ~4 s an episode beside
two training runs): 8 of the 10 tasks 5/5; the cream cheese (task 1) 2/5 (the flat box slips out of the
grasp); the salad dressing (task 2) 0/5 (it is lifted, 7 cm, but not released into the basket). 42/50 in all:

    HF_HUB_OFFLINE=1 python -c "from dfx.envs.adapter import adapter; from dfx.envs.libero_expert import run_expert
    sim = adapter('libero'); envs = [sim.make(f'libero_object_{i}', {'cameras': False}) for i in range(10)]
    print([sum(run_expert(e, s, 280)[0] for s in range(5)) for e in envs])"
"""

from __future__ import annotations

import numpy as np

GAIN, TOL, GRASP_TOL, PHASE_STEPS = 12.0, 0.01, 0.008, 80
APPROACH, GRASP_DZ, LIFT, RELEASE = 0.12, -0.005, 0.20, 0.22
CLOSE_STEPS, OPEN_STEPS = 15, 30
OPEN, CLOSED = -1.0, 1.0


class PickAndPlace:
    """``act(raw)``: the next action from LIBERO's raw observation (``robot0_eef_pos``, ``<object>_pos``);
    ``done`` once the gripper has opened over the basket for ``OPEN_STEPS``."""

    PHASES = ("approach", "descend", "close", "lift", "carry", "lower", "open")

    def __init__(self, target: str, place: str):
        self.target, self.place = target, place
        self.phase, self.steps, self.goal = 0, 0, None
        self.done = False

    def _enter(self, raw: dict) -> None:
        """The waypoint of the phase just entered, from the poses at its start."""
        eef, obj, basket = raw["robot0_eef_pos"], raw[f"{self.target}_pos"], raw[f"{self.place}_pos"]
        name = self.PHASES[self.phase]
        self.steps = 0
        self.goal = {"approach": obj + [0, 0, APPROACH], "descend": obj + [0, 0, GRASP_DZ],
                     "lift": eef + [0, 0, LIFT], "carry": np.r_[basket[:2], eef[2]],
                     "lower": np.r_[basket[:2], basket[2] + RELEASE]}.get(name)

    def act(self, raw: dict) -> np.ndarray:
        while True:
            if self.goal is None and self.PHASES[self.phase] not in ("close", "open"):
                self._enter(raw)
            name = self.PHASES[self.phase]
            grip = OPEN if name in ("approach", "descend", "open") else CLOSED
            if name in ("close", "open"):  # hold still, closing or opening the gripper
                if self.steps < (CLOSE_STEPS if name == "close" else OPEN_STEPS):
                    self.steps += 1
                    return np.r_[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, grip].astype(np.float32)
                if name == "open":
                    self.done = True
                    return np.r_[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, grip].astype(np.float32)
            else:
                error = self.goal - raw["robot0_eef_pos"]
                tol = GRASP_TOL if name == "descend" else TOL
                if np.linalg.norm(error) >= tol and self.steps < PHASE_STEPS:
                    self.steps += 1
                    return np.r_[np.clip(GAIN * error, -1.0, 1.0), 0.0, 0.0, 0.0, grip].astype(np.float32)
            self.phase, self.goal, self.steps = self.phase + 1, None, 0


def expert_for(env) -> PickAndPlace:
    """The expert of a :class:`dfx.envs.libero.LiberoWithoutCameras` task (its objects of interest)."""
    objects = env.env.env.obj_of_interest
    return PickAndPlace(objects[0], objects[-1])


def run_expert(env, seed: int, max_steps: int) -> tuple[bool, int]:
    """One episode from initial state ``seed``: (success, steps)."""
    env.reset(seed)
    expert = expert_for(env)
    for step in range(1, max_steps + 1):
        _, _, _, _, info = env.step(expert.act(env.raw))
        if info["success"]:
            return True, step
        if expert.done:
            break
    return False, step
