"""A scripted pick-and-place expert for LIBERO-Object ("pick up the X and place it in the basket") and
LIBERO-Spatial ("pick up the black bowl ... and place it on the plate"), from the simulator's poses, acting
through LIBERO's own controller with its 7-dim relative action at 20 Hz.

Each phase steers the end effector towards a waypoint, the action being ``GAIN`` × the position error
clipped to ±1 (LIBERO's OSC moves at most 5 cm per unit; orientation is never commanded): above the grasp
point (``APPROACH`` over it), down to it with the gripper open, close for ``CLOSE_STEPS``, lift by ``LIFT``,
over the destination at that height, down to its ``RELEASE`` height, open. A phase ends when its waypoint
is within ``TOL`` (``GRASP_TOL`` for the descent) or after ``PHASE_STEPS``. The item is the first of the
task's objects of interest, the destination the last (LIBERO's ``obj_of_interest``: :func:`item_and_destination`).

The grasp point comes from the object's collision geometry at the episode's start (:func:`grasp_offset`):
``GRASP_DZ`` under its centre, except for the kinds of ``GRASP_FROM_TOP``, grasped that far under their
top (the salad dressing's wide cap and the bowl's rim stop the hand 3.3 cm over the grasp site; the
ketchup, as tall, has a narrow cap), and on an object longer than ``LONG`` shifted by a quarter of its
length along that side, away from its nearest neighbour (a flat box beside a tall bottle: the hand hits the
bottle). Over a plate (``CENTRE_HELD``) the held object, not the hand, is centred.

Measured 2026-12-24 by ``python -m dfx.generate task=libero_object_state`` / ``task=libero_spatial_state``
(its per-task lines; demonstration states 25-49, one try each, without cameras, beside two training runs):
LIBERO-Object 25/25 on each of its 10 tasks; LIBERO-Spatial 23, 25, 25, 25, 1, 24, 9, 17, 20, 12 of 25
(docs/suites.md says where it falls short). Before the grasp point moved, on states 0-4, the cream cheese
was 2/5 (the hand hit the tomato sauce beside it) and the salad dressing 0/5 (the hand hit its cap).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

GAIN, TOL, GRASP_TOL, PHASE_STEPS = 12.0, 0.01, 0.008, 80
APPROACH, GRASP_DZ, LIFT = 0.12, -0.005, 0.20
# per destination kind: the release height over it (a basket's walls are high; a bowl dropped from there
# bounces off a plate), and whether the held object, not the hand, is centred over it (a plate is flat)
RELEASE = {"basket": 0.22, "plate": 0.08}
CENTRE_HELD = {"plate"}
# object kind (its name less the _<n>) → grasp depth under its top: the hand would stop there anyway
GRASP_FROM_TOP = {"salad_dressing": 0.03, "akita_black_bowl": 0.035}
LONG = 0.07  # a side longer than this (the gripper opens ~8 cm) is grasped off-centre where that leaves room
CLOSE_STEPS, OPEN_STEPS = 15, 30
OPEN, CLOSED = -1.0, 1.0


def kind(name: str) -> str:
    """An object's kind, the keys above: its LIBERO name less the instance number (``plate_1`` → ``plate``)."""
    return name.rsplit("_", 1)[0]


class PickAndPlace:
    """``act(raw)``: the next action from the poses :func:`poses` reads (``robot0_eef_pos``, ``<object>_pos``,
    as LIBERO's raw observation names them); ``done`` once the gripper has opened over the destination for
    ``OPEN_STEPS``."""

    PHASES = ("approach", "descend", "close", "lift", "carry", "lower", "open")

    def __init__(self, target: str, place: str, offset=(0.0, 0.0, GRASP_DZ)):
        self.target, self.place, self.offset = target, place, np.asarray(offset, dtype=float)
        self.phase, self.steps, self.goal, self.over = 0, 0, None, None
        self.done = False

    def _enter(self, raw: dict) -> None:
        """The waypoint of the phase just entered, from the poses at its start."""
        eef, obj, place = raw["robot0_eef_pos"], raw[f"{self.target}_pos"], raw[f"{self.place}_pos"]
        name, self.steps, self.goal = self.PHASES[self.phase], 0, None
        if name == "approach":
            self.goal = obj + self.offset + [0, 0, APPROACH]
        elif name == "descend":
            self.goal = obj + self.offset
        elif name == "lift":
            self.goal = eef + [0, 0, LIFT]
        elif name == "carry":  # where the hand goes so that what it holds ends over the destination
            self.over = place[:2] - (obj - eef)[:2] if kind(self.place) in CENTRE_HELD else place[:2]
            self.goal = np.r_[self.over, eef[2]]
        elif name == "lower":
            self.goal = np.r_[self.over, place[2] + RELEASE[kind(self.place)]]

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


def object_box(scene, name: str) -> tuple[np.ndarray, np.ndarray]:
    """World-frame bounds (low, high corners) of an object's collision geoms, its body and the bodies under it."""
    model, data = scene.sim.model._model, scene.sim.data._data
    bodies = {scene.obj_body_id[name]}
    for body in range(model.nbody):  # MuJoCo numbers a child after its parent
        if model.body_parentid[body] in bodies:
            bodies.add(body)
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
    points = []
    for geom in range(model.ngeom):
        if model.geom_bodyid[geom] in bodies and (model.geom_contype[geom] or model.geom_conaffinity[geom]):
            centre, half = model.geom_aabb[geom, :3], model.geom_aabb[geom, 3:]
            points.append((corners * half + centre) @ data.geom_xmat[geom].reshape(3, 3).T + data.geom_xpos[geom])
    points = np.concatenate(points)
    return points.min(0), points.max(0)


def grasp_offset(scene, target: str) -> np.ndarray:
    """The grasp point relative to the target's position (module docstring): its height, and along a long side
    the quarter-length shift that leaves the most room to the nearest other object."""
    position = np.asarray(scene.sim.data.body_xpos[scene.obj_body_id[target]], dtype=float)
    low, high = object_box(scene, target)
    depth = GRASP_FROM_TOP.get(kind(target))
    dz = high[2] - depth - position[2] if depth is not None else GRASP_DZ
    others = [np.asarray(scene.sim.data.body_xpos[scene.obj_body_id[o]][:2]) for o in scene.objects_dict
              if o != target]
    side = int(np.argmax((high - low)[:2]))
    length = (high - low)[side]
    shifts = [0.0] + ([-length / 4, length / 4] if length > LONG and others else [])

    def room(shift: float) -> float:
        point = position[:2] + shift * np.eye(2)[side]
        return min(np.linalg.norm(o - point) for o in others) if others else 0.0

    shift = max(shifts, key=room)
    return np.r_[shift * np.eye(2)[side], dz]


def poses(scene, objects) -> dict:
    """The end effector's and ``objects``' positions, read off the simulation as LIBERO's observation computes
    them (within 0.01 mm), so the expert runs the same with or without cameras (LeRobot's env keeps no raw one)."""
    data = scene.sim.data
    out = {"robot0_eef_pos": np.array(data.site_xpos[scene.robots[0].eef_site_id])}
    for name in objects:
        out[f"{name}_pos"] = np.array(data.body_xpos[scene.obj_body_id[name]])
    return out


def item_and_destination(scene) -> tuple[str, str]:
    """The object a LIBERO-Object / -Spatial task moves and where it goes: the first and last of its objects
    of interest (what the expert reads and a state suite's state holds)."""
    objects = scene.obj_of_interest
    return objects[0], objects[-1]


def expert_for(env) -> PickAndPlace:
    """The expert of a :class:`dfx.envs.libero.Libero` or ``LiberoWithoutCameras`` task, its grasp point read
    off the scene as it is now (call after the reset)."""
    item, destination = item_and_destination(env.scene)
    return PickAndPlace(item, destination, grasp_offset(env.scene, item))


@dataclass
class ExpertRun:
    """One expert episode: the state before each action, the actions, the frames (when rendered)."""

    success: bool
    states: np.ndarray
    actions: np.ndarray
    frames: list = field(default_factory=list)

    @property
    def steps(self) -> int:
        return len(self.actions)


def run_expert(env, seed: int, max_steps: int, render=None) -> ExpertRun:
    """One episode from initial state ``seed``, ending at LIBERO's success, when the expert is done or after
    ``max_steps``; ``render(env)`` (a frame) is called on each state recorded."""
    state = env.reset(seed)
    expert = expert_for(env)
    names = (expert.target, expert.place)
    run = ExpertRun(False, [], [])
    for _ in range(max_steps):
        action = expert.act(poses(env.scene, names))
        run.states.append(state)
        run.actions.append(action)
        if render is not None:
            run.frames.append(render(env))
        state, _, _, _, info = env.step(action)
        if info["success"] or expert.done:
            run.success = bool(info["success"])
            break
    run.states, run.actions = np.array(run.states, dtype=np.float32), np.array(run.actions, dtype=np.float32)
    return run
