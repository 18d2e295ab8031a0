"""LeRobot's LIBERO (``hf-libero``: LIBERO's scenes in robosuite) behind the simulator interface, through
LeRobot's own env (``lerobot.envs.libero.LiberoEnv``) and config (``lerobot.envs.configs.LiberoEnv``: 20 Hz,
relative end-effector control, each suite's episode length).

Suites ``libero_spatial``, ``libero_object``, ``libero_goal``, ``libero_10`` and ``libero_90``; a suite's
task ``i`` is ``<suite>_<i>`` in LIBERO's task order, its instruction LIBERO's language for it. The state is
the layout LeRobot's LIBERO datasets and ``lerobot-eval`` give a policy (``LiberoProcessorStep``): the
end effector's position (3) and orientation as an axis-angle (3), and the gripper's two finger positions
(2). Camera frames are the agent-view (``camera: agentview``) or wrist camera (``eye_in_hand``), turned
180° as those datasets store them. An action is LIBERO's 7: the end effector's relative motion (6) and the
gripper (−1 open, +1 closed); holding still is no motion with the gripper as last commanded. Episodes start
from LIBERO's fixed initial states (50 per task): evaluation episode ``i`` from state ``i``, as LIBERO's and
LeRobot's evaluations do. LIBERO has no scripted expert: train on LeRobot's LIBERO datasets
(``data.repo_id=...``) or your own.

hf-libero ships the tasks and initial states but not the scene assets: LIBERO fetches those from the
Hugging Face Hub (``lerobot/libero-assets``) at the first reset. ``make`` checks for them first and says
how to get them, rather than letting LIBERO try the hub offline.
"""

from __future__ import annotations

import functools
import os
from pathlib import Path

import numpy as np

from dfx.envs.adapter import Simulator, register_adapter
from dfx.envs.frames import resize_frame
from dfx.errors import ConfigError

SUITES = {"libero_spatial": 10, "libero_object": 10, "libero_goal": 10, "libero_10": 10, "libero_90": 90}
INIT_STATES = 50  # LIBERO's fixed initial states per task
FRAME = 256       # rendered frame (LeRobot's LIBERO datasets store 256 × 256), resized to task.image_size
CAMERAS = {"agentview": ("agentview_image", "image"), "eye_in_hand": ("robot0_eye_in_hand_image", "image2")}
ASSETS_REPO = "lerobot/libero-assets"
ASSET_DIRS = ("articulated_objects", "stable_scanned_objects", "turbosquid_objects", "stable_hope_objects", "scenes")
# Offscreen rendering without a display (read when MuJoCo is first imported); a user's own MUJOCO_GL wins.
os.environ.setdefault("MUJOCO_GL", "egl")


def lerobot_config(suite: str = "libero_10"):
    from lerobot.envs.configs import LiberoEnv

    return LiberoEnv(task=suite)


def split_task(task: str) -> tuple[str, int]:
    """``libero_goal_3`` → (``libero_goal``, 3)."""
    suite, _, index = task.rpartition("_")
    if suite not in SUITES or not index.isdigit() or int(index) >= SUITES[suite]:
        raise ConfigError(f"unknown LIBERO task {task!r}: tasks are <suite>_<i>, suite one of {', '.join(SUITES)}")
    return suite, int(index)


@functools.cache
def suite(name: str):
    from libero.libero import benchmark

    return benchmark.get_benchmark_dict()[name]()


def assets_dir() -> Path:
    """Where LIBERO will read its scene assets: the package's own ``assets`` folder if it exists, else the
    folder it downloads them to (``libero.libero.get_assets_path``'s order)."""
    import libero.libero

    local = Path(libero.libero.__file__).parent / "assets"
    return local if local.exists() else Path.home() / ".cache" / "libero" / "assets"


def require_assets() -> Path:
    path = assets_dir()
    missing = [d for d in ASSET_DIRS if not (path / d).is_dir()]
    if missing:
        raise ConfigError(
            f"LIBERO's scene assets are not on this machine ({path} lacks {', '.join(missing)}): hf-libero ships "
            f"tasks and initial states only. Fetch them once from the Hugging Face Hub: `hf download {ASSETS_REPO} "
            f"--repo-type dataset --local-dir {path}` (or copy that folder from a machine that has it)")
    return path


def eef_state(robot_state: dict) -> np.ndarray:
    """LeRobot's 8-dim LIBERO state from the env's ``robot_state``: eef position, its quaternion (x, y, z, w)
    as an axis-angle, the two gripper finger positions."""
    from robosuite.utils.transform_utils import quat2axisangle

    eef, gripper = robot_state["eef"], robot_state["gripper"]
    return np.concatenate([eef["pos"], quat2axisangle(np.asarray(eef["quat"], dtype=np.float64)),
                           gripper["qpos"]]).astype(np.float32)


class Libero:
    """One LIBERO task through LeRobot's env: ``reset(seed)`` starts from initial state ``seed``."""

    def __init__(self, suite_name: str, task_id: int):
        from lerobot.envs.libero import LiberoEnv

        config = lerobot_config(suite_name)
        self.env = LiberoEnv(suite(suite_name), task_id, suite_name, obs_type="pixels_agent_pos",
                             camera_name=",".join(c for c, _ in CAMERAS.values()), observation_width=FRAME,
                             observation_height=FRAME, control_freq=config.fps, control_mode=config.control_mode)
        self.obs: dict | None = None

    def reset(self, seed: int) -> np.ndarray:
        self.env.init_state_id = seed  # LeRobot's env takes initial state init_state_id (mod 50) at reset
        self.obs, _ = self.env.reset(seed=seed)
        return eef_state(self.obs["robot_state"])

    def step(self, action):
        self.obs, reward, terminated, truncated, info = self.env.step(np.asarray(action, dtype=np.float64))
        info = {**info, "success": bool(info["is_success"])}
        return eef_state(self.obs["robot_state"]), reward, terminated, truncated, info

    def render(self, size: int, camera: str) -> np.ndarray:
        if camera not in CAMERAS:
            raise ConfigError(f"task.camera={camera!r}: LIBERO's cameras are {', '.join(CAMERAS)}")
        return resize_frame(self.obs["pixels"][CAMERAS[camera][1]][::-1, ::-1], size)  # turned as the datasets store it

    def close(self) -> None:
        self.env.close()


class LiberoAdapter(Simulator):
    name = "libero"

    @property
    def fps(self) -> float:
        return float(lerobot_config().fps)

    def known_tasks(self) -> tuple[str, ...]:
        return tuple(f"{name}_{i}" for name, n in SUITES.items() for i in range(n))

    def check_tasks(self, tasks) -> list[str]:
        for task in tasks:  # one line per unknown task, not the 130 known ones
            split_task(task)
        return list(tasks)

    def instruction(self, task: str) -> str:
        name, index = split_task(task)
        return suite(name).get_task(index).language

    def episode_seed(self, task: str, split: str, index: int) -> int:
        if split != "eval":
            raise ConfigError("task.env=libero has no scripted expert: train on LeRobot's LIBERO datasets "
                              "(data.repo_id=...) or your own LeRobotDataset (data.root=...)")
        if index >= INIT_STATES:
            raise ConfigError(f"LIBERO has {INIT_STATES} initial states per task: set eval.episodes_per_task "
                              f"to at most {INIT_STATES}")
        return index

    def make(self, task: str, options: dict | None = None) -> Libero:
        self.check_tasks([task])
        self.refuse_options(options)
        require_assets()
        return Libero(*split_task(task))

    def reset(self, env: Libero, seed: int) -> np.ndarray:
        return env.reset(seed)

    def render(self, env: Libero, size: int, camera: str) -> np.ndarray:
        return env.render(size, camera)

    def hold_action(self, last: np.ndarray | None, dim: int, obs: np.ndarray | None = None) -> np.ndarray:
        """No end-effector motion; the gripper keeps its last command (open before the first)."""
        hold = np.zeros(dim, dtype=np.float32)
        hold[-1] = float(last[-1]) if last is not None else -1.0
        return hold

    def expert_episodes(self, settings: dict, summary: dict):
        raise ConfigError("task.env=libero has no scripted expert in dfx: train on LeRobot's LIBERO datasets "
                          "(data.repo_id=..., fetched once with the hub) or your own LeRobotDataset (data.root=...) "
                          "with observation.state (8), an observation.image camera and action (7)")


register_adapter("libero", LiberoAdapter)
