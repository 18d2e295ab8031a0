"""Scripted Meta-World experts in four styles, and the demonstration episodes they produce.

- ``clean``: Meta-World's own scripted policy.
- ``noisy``: plus Gaussian action noise; the executed (noisy, clipped) action is the label.
- ``multimodal``: per episode a random controller gain and a random via-point near the start,
  so the same state can be followed by different actions.
- ``mixed``: in the spirit of robomimic's "mixed human" data, per episode one of several
  operators (``operators``: a via-point offset from the start and a speed gain each), so the
  demonstrations hold discrete modes of route and speed rather than one smooth style.
- ``bimodal``: wall tasks: the expert goes to a point in front of the wall's centre, then
  passes the wall on the left or on the right at low height; the twin-goal task: it goes straight to
  one of the two goals. Every layout is demonstrated with both routes, so nothing in the state
  predicts the route, and the average of the two stands still, runs into the wall, or stops between
  the goals.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
from tqdm import tqdm

from dfx.envs.metaworld_env import close_renderers, make_env, render, reset
from dfx.envs.metaworld_tasks import INSTRUCTIONS, check_tasks, episode_seed
from dfx.envs.moving_goal import MOVING_TASKS, tracking_target
from dfx.envs.twin_goal import TWIN_SLOTS, TWIN_TASKS
from dfx.episode import Episode

STYLES = ("clean", "noisy", "multimodal", "mixed", "bimodal")
WALL_X = 0.1  # wall centre of the Meta-World wall scenes (x ∈ [-0.02, 0.22])
BIMODAL_TASKS = {"reach-wall-v3": 0.08, "pick-place-wall-v3": 0.10}  # task → height of the detour
DEFAULTS = {
    "noise_std": 0.1,
    "gain_range": [0.5, 1.5],
    "via_radius": 0.1,
    "via_steps": 25,
    "detour_dx": 0.25,
    "truncate_after_success": 10,
    "max_attempts_factor": 3,
    "lead_s": 0.1,  # moving goal: the tracking expert aims this far ahead along the goal's velocity
    # mixed: operator k leaves towards start + via (metres) for up to via_steps, then follows the
    # scripted policy at gain × its speed. Direct / over the left / over the right and faster.
    # (A slower operator, gain 0.6, failed every stick-push and shelf-place episode: too weak to push.)
    "operators": [
        {"via": [0.0, 0.0, 0.0], "gain": 1.0},
        {"via": [-0.08, 0.0, 0.05], "gain": 1.0},
        {"via": [0.08, 0.0, 0.05], "gain": 1.4},
    ],
}


def _move(hand: np.ndarray, target: np.ndarray, gain: float = 10.0) -> np.ndarray:
    return np.clip(gain * (target - hand), -1.0, 1.0)


class Expert:
    """One episode's expert: ``act(obs) -> executed action``; ``rng`` draws its per-episode choices."""

    def __init__(self, task: str, style: str, rng: np.random.Generator, options: dict, side: float | None = None):
        from metaworld.policies import ENV_POLICY_MAP

        if style not in STYLES:
            raise ValueError(f"expert style {style!r} is not one of {STYLES}")

        if style == "bimodal" and task not in BIMODAL_TASKS and task not in TWIN_TASKS:
            raise ValueError(f"the bimodal expert needs a wall or twin-goal task "
                             f"({sorted([*BIMODAL_TASKS, *TWIN_TASKS])}), got {task}")
        if task in TWIN_TASKS and style != "bimodal":
            raise ValueError(f"{task} has the bimodal (one goal of two) expert only, got expert={style}")

        if task in MOVING_TASKS and style != "clean":
            raise ValueError(f"{task} has the clean (tracking) expert only, got expert={style}")
        self.policy = ENV_POLICY_MAP[MOVING_TASKS.get(task, TWIN_TASKS.get(task, task))]()
        self.tracking = task in MOVING_TASKS
        self.task, self.style, self.rng, self.o = task, style, rng, options
        self.t = 0
        if style == "multimodal":
            self.gain = rng.uniform(*options["gain_range"])
            self.via_offset = rng.uniform(-1, 1, 3) * options["via_radius"]
            self.via = None
        if style == "mixed":
            operators = options["operators"]
            self.operator = int(rng.integers(len(operators)))
            self.gain = float(operators[self.operator]["gain"])
            self.via_offset = np.asarray(operators[self.operator]["via"], dtype=np.float64)
            self.via = None
        self.twin = task in TWIN_TASKS
        if style == "bimodal" and self.twin:  # one of the two goals: reach-v3's (-1) or its twin (+1)
            self.side = side if side is not None else rng.choice([-1.0, 1.0])
        elif style == "bimodal":
            # Every episode first reaches the same point in front of the wall's centre, then goes
            # around the left (side -1) or the right (+1) end: at that point the two demonstrated
            # actions are opposite, and their average (standing still, or pushing into the wall) fails.
            self.side = side if side is not None else rng.choice([-1.0, 1.0])
            x = WALL_X + self.side * options["detour_dx"]
            z = BIMODAL_TASKS[task]
            self.waypoints = [np.array([WALL_X, 0.66, z]), np.array([x, 0.66, z]), np.array([x, 0.84, z])]
            self.carrying = task == "reach-wall-v3"  # reach has nothing to grasp first

    def act(self, obs: np.ndarray) -> np.ndarray:
        seen = obs.astype(np.float64)
        if self.tracking:  # a moving goal: aim where it will be a moment ahead
            seen[-3:] = tracking_target(seen, self.o["lead_s"])
        action = np.clip(self.policy.get_action(seen), -1.0, 1.0)
        if self.style == "noisy":
            action = np.clip(action + self.rng.normal(0, self.o["noise_std"], 4), -1.0, 1.0)
        elif self.style in ("multimodal", "mixed"):
            action = self._multimodal(obs, action)
        elif self.style == "bimodal" and self.twin:
            target = obs[-3:] if self.side < 0 else obs[TWIN_SLOTS]
            action[:3], action[3] = _move(obs[:3], target), -1.0
        elif self.style == "bimodal":
            action = self._detour(obs, action)
        self.t += 1
        return action.astype(np.float32)

    def _multimodal(self, obs, action):
        hand = obs[:3]
        if self.via is None:
            self.via = hand + self.via_offset
        if self.t < self.o["via_steps"] and np.linalg.norm(hand - self.via) > 0.02:
            action[:3] = _move(hand, self.via)
        else:
            action[:3] = np.clip(self.gain * action[:3], -1.0, 1.0)
        return action

    def _detour(self, obs, action):
        hand, puck, goal = obs[:3], obs[4:7], obs[-3:]
        if not self.carrying:  # pick-place-wall: Meta-World's expert grasps, then we carry
            self.carrying = puck[2] > 0.03 and np.linalg.norm(hand - puck) < 0.05
            if not self.carrying:
                return action
        if self.waypoints and np.linalg.norm(hand - self.waypoints[0]) < 0.03:
            self.waypoints.pop(0)
        action[:3] = _move(hand, self.waypoints[0] if self.waypoints else goal)
        action[3] = 1.0 if self.task == "pick-place-wall-v3" else -1.0
        return action


def run_expert_episode(env, task: str, seed: int, style: str, options: dict, max_steps: int, side: float | None = None,
                       frames: list | None = None, image: tuple[int, str] | None = None):
    """(states, actions, first success step or None) for one seeded episode; with ``image`` = (size,
    camera), each state's camera frame is appended to ``frames``."""
    obs = reset(env, seed)
    expert = Expert(task, style, np.random.default_rng(seed), options, side)
    states, actions, first = [], [], None
    keep_after = options["truncate_after_success"]
    for t in range(max_steps):
        action = expert.act(obs)
        states.append(obs)
        if image is not None:
            frames.append(render(env, *image))
        actions.append(action)
        obs, _, _, truncated, info = env.step(action)
        obs = obs.astype(np.float32)
        if info["success"] and first is None:
            first = t
        if first is not None and t >= first + keep_after:
            break
        if truncated:
            break
    return np.array(states), np.array(actions), first


def expert_episodes(settings: dict, summary: dict) -> Iterator[Episode]:
    """Successful expert episodes on demonstration seeds; fills ``summary['expert_success']``."""
    options = {**DEFAULTS, **settings.get("expert_options", {})}
    style, per_task = settings["expert"], settings["episodes_per_task"]
    image = (settings["image_size"], settings.get("camera", "corner")) if settings.get("image_size") else None
    summary["expert_success"] = {}
    for task in check_tasks(settings["tasks"]):
        env = make_env(task, settings.get("env_options"))
        kept = attempts = 0
        bar = tqdm(total=per_task, desc=f"{task:<28}", unit="ep", leave=True)
        while kept < per_task and attempts < options["max_attempts_factor"] * per_task:
            # bimodal: each layout twice, once per route, so that no state feature predicts the route
            # (with one route per layout, a network can memorise the side as a function of the goal).
            index, side = (attempts // 2, (-1.0, 1.0)[attempts % 2]) if style == "bimodal" else (attempts, None)
            frames = []
            states, actions, first = run_expert_episode(
                env, task, episode_seed(task, "demo", index), style, options, settings["max_episode_steps"], side,
                frames, image,
            )
            attempts += 1
            if first is not None:
                kept += 1
                bar.update(1)
                images = {"observation.image": np.stack(frames)} if image else None
                yield Episode(states, actions, INSTRUCTIONS[task], images)
        bar.close()
        summary["expert_success"][task] = {"success": kept / max(attempts, 1), "kept": kept, "attempts": attempts}
        close_renderers(env)
        env.close()
