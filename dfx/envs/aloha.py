"""LeRobot's ALOHA simulation (``gym-aloha``: two ViperX arms in MuJoCo through dm_control) behind the
simulator interface, timed by LeRobot's own env config (``lerobot.envs.configs.AlohaEnv``: 50 Hz, 400 steps).

Tasks ``transfer_cube`` and ``insertion`` (LeRobot's ``AlohaTransferCube-v0`` / ``AlohaInsertion-v0``, the
same scenes, object layouts drawn from the episode's seed as gym-aloha draws them). The state is
``observation.state``, the 14 joint positions gym-aloha reports (per arm 6 joints and the gripper opening,
normalized: 0 closed, 1 open), then ``observation.environment_state``, the objects' poses (xyz + quaternion:
the cube; or the peg, then the socket), which dfx's data loader joins: a state policy has to see the objects
(LeRobot's hub ALOHA datasets hold camera frames instead). An action is the 14 joint targets in the same
layout. Success is the task's top reward (4): the cube held by the left gripper off the table; the peg
touching the socket's pin. Camera frames are rendered only when asked (``render``): gym-aloha's own env
renders three 480 × 640 cameras every step, this one only the physics (``dfx.bench mode=aloha_step``:
0.80 against 254 ms a step here).
"""

from __future__ import annotations

import os

import numpy as np

from dfx.envs.adapter import Simulator, register_adapter
from dfx.envs.aloha_expert import EPISODES
from dfx.episode import Episode

# task → (scene file, gym-aloha task class, LeRobot's gym id, instruction)
TASKS = {
    "transfer_cube": ("bimanual_viperx_transfer_cube.xml", "TransferCubeTask", "AlohaTransferCube-v0",
                      "Pick up the cube with the right arm and transfer it to the left arm."),
    "insertion": ("bimanual_viperx_insertion.xml", "InsertionTask", "AlohaInsertion-v0",
                  "Insert the peg into the socket."),
}
JOINTS = 14  # per arm: 6 joints + the gripper
# Offscreen rendering without a display (read when MuJoCo is first imported); a user's own MUJOCO_GL wins.
os.environ.setdefault("MUJOCO_GL", "egl")


def lerobot_config(task: str):
    from lerobot.envs.configs import AlohaEnv

    return AlohaEnv(task=TASKS[task][2])


def _state_only(task_class):
    """gym-aloha's task with an observation of joint positions and object poses only (no camera frames)."""

    class StateOnly(task_class):
        def get_observation(self, physics):
            return {"qpos": self.get_qpos(physics), "env_state": self.get_env_state(physics)}

    return StateOnly


class Aloha:
    """One ALOHA scene: ``reset(seed)`` → state, ``step(action)`` → (state, reward, terminated, truncated, info)."""

    def __init__(self, task: str):
        from dm_control import mujoco
        from dm_control.rl import control
        from gym_aloha import constants
        from gym_aloha.tasks import sim

        scene, task_class, _, _ = TASKS[task]
        self.task_name = task
        physics = mujoco.Physics.from_xml_path(str(constants.ASSETS_DIR / scene))
        self.task = _state_only(getattr(sim, task_class))()
        self.env = control.Environment(physics, self.task, float("inf"), control_timestep=constants.DT,
                                       n_sub_steps=None, flat_observation=False)

    @staticmethod
    def state(observation) -> np.ndarray:
        return np.concatenate([observation["qpos"], observation["env_state"]]).astype(np.float32)

    def reset(self, seed: int) -> np.ndarray:
        from gym_aloha import utils
        from gym_aloha.tasks import sim

        # gym-aloha's scenes read the layout from this module-level slot at reset, drawn as its AlohaEnv draws it
        sim.BOX_POSE[0] = (utils.sample_box_pose(seed) if self.task_name == "transfer_cube"
                           else np.concatenate(utils.sample_insertion_pose(seed)))
        return self.state(self.env.reset().observation)

    def step(self, action):
        step = self.env.step(np.asarray(action, dtype=np.float64))
        success = step.reward == self.task.max_reward
        return self.state(step.observation), float(step.reward), bool(success), False, {"success": bool(success)}

    def render(self, size: int, camera: str) -> np.ndarray:
        return self.env.physics.render(height=size, width=size, camera_id=camera)

    def close(self) -> None:
        pass


class AlohaAdapter(Simulator):
    name = "aloha"
    reward_stages = 4  # gym-aloha's staged reward (cube transfer: touched, lifted, handed over, held = success)
    stores_environment_state = True  # datasets keep the object poses apart: observation.environment_state

    @property
    def fps(self) -> float:
        return float(lerobot_config("transfer_cube").fps)

    def known_tasks(self) -> tuple[str, ...]:
        return tuple(TASKS)

    def instruction(self, task: str) -> str:
        return TASKS[task][3]

    def make(self, task: str, options: dict | None = None) -> Aloha:
        self.check_tasks([task])
        self.refuse_options(options)
        return Aloha(task)

    def reset(self, env: Aloha, seed: int) -> np.ndarray:
        return env.reset(seed)

    def render(self, env: Aloha, size: int, camera: str) -> np.ndarray:
        return env.render(size, camera)

    def hold_action(self, last: np.ndarray | None, dim: int, obs: np.ndarray | None = None) -> np.ndarray:
        """Hold the joints where they are (actions are absolute joint targets); the grippers keep their last
        command, so a held object is not let go (their measured opening, before the first command)."""
        hold = np.asarray(obs[:JOINTS], dtype=np.float32).copy()
        if last is not None:
            hold[[6, 13]] = np.asarray(last, dtype=np.float32)[[6, 13]]
        return hold

    def expert_episodes(self, settings: dict, summary: dict):
        """The scripted cube transfer or insertion (``dfx.envs.aloha_expert``) on demonstration seeds until
        ``episodes_per_task`` succeed per task (at most 3× as many tries)."""
        wanted, success = settings["episodes_per_task"], {}
        for task in self.check_tasks(settings["tasks"]):
            env, kept, attempts = self.make(task), 0, 0
            while kept < wanted and attempts < 3 * wanted:
                states, actions, ok = EPISODES[task](env, self.episode_seed(task, "demo", attempts))
                attempts += 1
                if ok:
                    kept += 1
                    yield Episode(states, actions, self.instruction(task))
            success[task] = {"success": kept / max(attempts, 1), "kept": kept, "attempts": attempts}
        summary["expert_success"] = success


register_adapter("aloha", AlohaAdapter)
