"""A scripted bimanual expert for ALOHA's cube transfer, from the cube's pose (the way the ACT authors made
their simulated demonstrations: plan in end-effector space, then replay the joint trajectory).

1. In gym-aloha's end-effector scene (each gripper welded to a mocap target) the two grippers follow timed
   waypoints computed from the cube's position: the right gripper turns to point down above the cube,
   descends, closes, lifts it to a meeting point; the left gripper waits beside it, then closes on the
   cube's lower half from the -x side (tracking where the cube actually is), the right opens and rises.
   A waypoint names where the fingers should be; the mocap target is offset by the measured mocap-to-fingers
   vector (the weld holds the gripper link 0.13 m behind its target), re-measured while nothing is held.
2. The joint positions that scene reached become the joint targets of the joint-controlled scene (the one
   dfx evaluates in), with the grippers' commands; an episode is kept when that replay succeeds (the scene's
   top reward), cut at its first success as the evaluator ends an episode there.

Timings and offsets are ours, tuned on demonstration seeds (README, "LeRobot's simulators").
"""

from __future__ import annotations

import numpy as np

STEPS = 400  # LeRobot's AlohaEnv episode length
MEET = np.array([0.0, 0.5, 0.25])  # where the cube changes hands
RIGHT_ABOVE = np.array([0.25, 0.5, 0.25])  # where the right gripper turns to point down
GRASP_X, GRASP_Z = 0.01, 0.025  # right fingers: a little towards +x of the cube's centre, above it
LEFT_X, LEFT_Z = -0.03, -0.008  # left fingers: on the cube's -x, lower half
CUBE_REST_Z = 0.02  # the cube's centre resting on the table (sampled at 0.05, it settles)
RIGHT_OFFSET_UNTIL, LEFT_OFFSET_UNTIL, LEFT_TRACKS_UNTIL = 100, 270, 282  # steps


def quat_about_y(degrees: float) -> np.ndarray:
    half = np.radians(degrees) / 2
    return np.array([np.cos(half), 0.0, np.sin(half), 0.0])


LEVEL, DOWN = quat_about_y(0), quat_about_y(-90)  # a gripper as it starts; the right one pointing down


def waypoints_right(cube: np.ndarray, start: np.ndarray) -> list:
    grasp = np.array([cube[0] + GRASP_X, cube[1], CUBE_REST_Z + GRASP_Z])
    lift = MEET + [0, 0, 0.08]
    return [(0, start, LEVEL, 1), (40, RIGHT_ABOVE, DOWN, 1), (80, grasp + [0, 0, 0.1], DOWN, 1),
            (105, grasp, DOWN, 1), (125, grasp, DOWN, 0), (185, MEET, DOWN, 0), (295, MEET, DOWN, 0),
            (310, MEET, DOWN, 1), (340, lift, DOWN, 1), (380, lift + [0.1, 0, 0], DOWN, 1),
            (STEPS, lift + [0.1, 0, 0], DOWN, 1)]


def waypoints_left(start: np.ndarray, cube_now: np.ndarray | None = None) -> list:
    wait = MEET + [-0.15, 0, -0.06]
    plan = [(0, start, LEVEL, 1), (120, wait, LEVEL, 1), (200, wait, LEVEL, 1)]
    if cube_now is None:
        return plan
    hold = cube_now + [LEFT_X, 0, LEFT_Z]
    return plan + [(235, cube_now + [-0.09, 0, LEFT_Z], LEVEL, 1), (265, hold, LEVEL, 1), (285, hold, LEVEL, 0),
                   (340, hold, LEVEL, 0), (STEPS, hold + [-0.05, 0, 0.03], LEVEL, 0)]


def at(waypoints: list, t: int) -> np.ndarray:
    """(xyz, quaternion, gripper) at step t, linear between waypoints (quaternions renormalized)."""
    for (t0, p0, q0, g0), (t1, p1, q1, g1) in zip(waypoints, waypoints[1:]):
        if t0 <= t <= t1:
            f = (t - t0) / (t1 - t0)
            q = (1 - f) * q0 + f * q1
            return np.concatenate([(1 - f) * np.asarray(p0) + f * np.asarray(p1), q / np.linalg.norm(q),
                                   [(1 - f) * g0 + f * g1]])
    _, p, q, g = waypoints[-1]
    return np.concatenate([p, q, [g]])


def end_effector_rollout(cube_pose: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The scripted episode in the end-effector scene: (joint positions after each step (T, 14), gripper
    commands (T, 2))."""
    from dm_control import mujoco
    from dm_control.rl import control
    from gym_aloha import constants
    from gym_aloha.tasks.sim_end_effector import TransferCubeEndEffectorTask

    class Scene(TransferCubeEndEffectorTask):
        def initialize_episode(self, physics):
            self.initialize_robots(physics)
            joint = physics.model.name2id("red_box_joint", "joint")
            physics.data.qpos[joint : joint + 7] = cube_pose
            super(TransferCubeEndEffectorTask, self).initialize_episode(physics)

        def get_observation(self, physics):
            return {"qpos": self.get_qpos(physics)}

    physics = mujoco.Physics.from_xml_path(str(constants.ASSETS_DIR / "bimanual_viperx_end_effector_transfer_cube.xml"))
    env = control.Environment(physics, Scene(), float("inf"), control_timestep=constants.DT, n_sub_steps=None,
                              flat_observation=False)
    env.reset()
    p = env.physics

    def fingers(side: str) -> np.ndarray:
        names = (f"vx300s_{side}/10_left_gripper_finger", f"vx300s_{side}/10_right_gripper_finger")
        return (p.named.data.geom_xpos[names[0]] + p.named.data.geom_xpos[names[1]]) / 2

    start_left, start_right = p.data.mocap_pos[0].copy(), p.data.mocap_pos[1].copy()
    right, left = waypoints_right(cube_pose, start_right), waypoints_left(start_left)
    joints, grippers = [], []
    for t in range(STEPS):
        if 200 <= t <= LEFT_TRACKS_UNTIL:  # the left gripper goes where the cube is now
            left = waypoints_left(start_left, p.data.qpos[16:19].copy())
        if t <= LEFT_OFFSET_UNTIL:
            offset_left = p.data.mocap_pos[0] - fingers("left")
        if t <= RIGHT_OFFSET_UNTIL:
            offset_right = p.data.mocap_pos[1] - fingers("right")
        action = np.concatenate([at(left, t), at(right, t)])
        action[0:3] += offset_left
        action[8:11] += offset_right
        step = env.step(action)
        joints.append(step.observation["qpos"])
        grippers.append(action[[7, 15]])
    return np.array(joints), np.array(grippers)


def transfer_cube_episode(env, seed: int):
    """(states, actions, success) of one demonstration on ``seed`` in the joint scene ``env`` (dfx's Aloha)."""
    from dm_control.rl.control import PhysicsError
    from gym_aloha.utils import sample_box_pose

    try:
        joints, grippers = end_effector_rollout(sample_box_pose(seed))
    except PhysicsError:  # the welded scene can go unstable on a layout: that try fails
        return np.zeros((0, 21), np.float32), np.zeros((0, 14), np.float32), False
    targets = joints.astype(np.float32)
    targets[:, 6], targets[:, 13] = grippers[:, 0], grippers[:, 1]
    state, states, actions = env.reset(seed), [], []
    for action in targets:
        states.append(state)
        actions.append(action)
        try:
            state, _, _, _, info = env.step(action)
        except PhysicsError:
            return np.array(states), np.array(actions), False
        if info["success"]:
            return np.array(states), np.array(actions), True
    return np.array(states), np.array(actions), False
