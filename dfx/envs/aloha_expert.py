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

Insertion, in the same two steps: both grippers turn down, the left pinches the socket (a square tube) at its
middle, the right the peg a little towards its +x end; both lift to a meeting point, where a controller
moves the right gripper until the peg lies on the socket's axis outside its opening and turns it so the two
axes agree (the objects' poses are known in the scene, as the cube's are), then pushes the peg along the
axis onto the pin. Objects pivot between the fingertips, so the closed loop matters more here than for the
cube: without it the peg jams on the rim.

Timings, offsets and gains are ours, tuned on demonstration seeds (docs/suites.md, "LeRobot's simulators").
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
DOWN_LEFT = quat_about_y(90)  # the left gripper pointing down (it faces +x where the right faces -x)

# Insertion (the peg rests with its centre at z 0.01, the socket at 0.022; both are 0.12 long along x)
PEG_GRASP = np.array([0.03, 0.0, 0.035])  # right fingers from the peg's resting centre: towards its +x end
SOCKET_GRASP = np.array([0.0, 0.0, 0.035])  # left fingers from the socket's resting centre: its middle
SOCKET_HELD = np.array([-0.08, 0.5, 0.15])  # where the socket's centre is held
OUTSIDE, PUSHED = 0.17, 0.08  # peg centre from the socket's centre along its axis: tip 5 cm out; on the pin
HOVER_UNTIL, ALIGN_FROM, PUSH_FROM, PUSH_STEPS = 90, 190, 240, 80  # steps
POSITION_GAIN, TURN_GAIN = 0.03, 0.02  # per step, on the peg's position and axis errors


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


def end_effector_scene(scene: str, task_class, objects: np.ndarray):
    """gym-aloha's end-effector scene ``scene`` (grippers welded to mocap targets) with the objects' free
    joints (qpos after the 16 robot joints) set to ``objects``, reset."""
    from dm_control import mujoco
    from dm_control.rl import control
    from gym_aloha import constants

    class Scene(task_class):
        def initialize_episode(self, physics):
            self.initialize_robots(physics)
            physics.data.qpos[16 : 16 + len(objects)] = objects
            super(task_class, self).initialize_episode(physics)

        def get_observation(self, physics):
            return {"qpos": self.get_qpos(physics)}

    physics = mujoco.Physics.from_xml_path(str(constants.ASSETS_DIR / scene))
    env = control.Environment(physics, Scene(), float("inf"), control_timestep=constants.DT, n_sub_steps=None,
                              flat_observation=False)
    env.reset()
    return env


def fingers(physics, side: str) -> np.ndarray:
    """The midpoint of a gripper's two fingers."""
    names = (f"vx300s_{side}/10_left_gripper_finger", f"vx300s_{side}/10_right_gripper_finger")
    return (physics.named.data.geom_xpos[names[0]] + physics.named.data.geom_xpos[names[1]]) / 2


def end_effector_rollout(cube_pose: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The scripted episode in the end-effector scene: (joint positions after each step (T, 14), gripper
    commands (T, 2))."""
    from gym_aloha.tasks.sim_end_effector import TransferCubeEndEffectorTask

    env = end_effector_scene("bimanual_viperx_end_effector_transfer_cube.xml", TransferCubeEndEffectorTask,
                             cube_pose)
    p = env.physics
    start_left, start_right = p.data.mocap_pos[0].copy(), p.data.mocap_pos[1].copy()
    right, left = waypoints_right(cube_pose, start_right), waypoints_left(start_left)
    joints, grippers = [], []
    for t in range(STEPS):
        if 200 <= t <= LEFT_TRACKS_UNTIL:  # the left gripper goes where the cube is now
            left = waypoints_left(start_left, p.data.qpos[16:19].copy())
        if t <= LEFT_OFFSET_UNTIL:
            offset_left = p.data.mocap_pos[0] - fingers(p, "left")
        if t <= RIGHT_OFFSET_UNTIL:
            offset_right = p.data.mocap_pos[1] - fingers(p, "right")
        action = np.concatenate([at(left, t), at(right, t)])
        action[0:3] += offset_left
        action[8:11] += offset_right
        step = env.step(action)
        joints.append(step.observation["qpos"])
        grippers.append(action[[7, 15]])
    return np.array(joints), np.array(grippers)


def insertion_waypoints(peg: np.ndarray, socket: np.ndarray, start_left: np.ndarray, start_right: np.ndarray):
    """(left, right) waypoints up to the meeting point; from there the controller in insertion_rollout steers."""
    peg_grasp = np.array([peg[0], peg[1], 0.01]) + PEG_GRASP
    socket_grasp = np.array([socket[0], socket[1], 0.022]) + SOCKET_GRASP
    peg_out = SOCKET_HELD + [OUTSIDE, 0, 0] + PEG_GRASP
    socket_held = SOCKET_HELD + SOCKET_GRASP
    # hover above each object from 70 to HOVER_UNTIL (the mocap-to-fingers offset is measured there, at rest),
    # then descend, close, lift
    left = [(0, start_left, LEVEL, 1), (40, [-0.25, 0.5, 0.25], DOWN_LEFT, 1),
            (70, socket_grasp + [0, 0, 0.1], DOWN_LEFT, 1), (HOVER_UNTIL, socket_grasp + [0, 0, 0.1], DOWN_LEFT, 1),
            (110, socket_grasp, DOWN_LEFT, 1), (125, socket_grasp, DOWN_LEFT, 0),
            (ALIGN_FROM, socket_held, DOWN_LEFT, 0), (STEPS, socket_held, DOWN_LEFT, 0)]
    right = [(0, start_right, LEVEL, 1), (40, RIGHT_ABOVE, DOWN, 1), (70, peg_grasp + [0, 0, 0.1], DOWN, 1),
             (HOVER_UNTIL, peg_grasp + [0, 0, 0.1], DOWN, 1), (110, peg_grasp, DOWN, 1), (125, peg_grasp, DOWN, 0),
             (ALIGN_FROM, peg_out, DOWN, 0), (STEPS, peg_out, DOWN, 0)]
    return left, right


def x_axis(quaternion: np.ndarray) -> np.ndarray:
    """A body's x axis in the world (the peg's length, the socket's tube) from its (w, x, y, z) quaternion."""
    from dm_control.utils.transformations import quat_rotate

    return quat_rotate(quaternion, np.array([1.0, 0.0, 0.0]))


def insertion_rollout(peg: np.ndarray, socket: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The scripted insertion in the end-effector scene: (joint positions (T, 14), gripper commands (T, 2))."""
    from dm_control.utils.transformations import axisangle_to_quat, quat_mul
    from gym_aloha.tasks.sim_end_effector import InsertionEndEffectorTask

    env = end_effector_scene("bimanual_viperx_end_effector_insertion.xml", InsertionEndEffectorTask,
                             np.concatenate([peg, socket]))
    p = env.physics
    left, right = insertion_waypoints(peg, socket, p.data.mocap_pos[0].copy(), p.data.mocap_pos[1].copy())
    shift, turn = np.zeros(3), np.zeros(3)  # the controller's correction of the right gripper's target
    joints, grippers = [], []
    for t in range(STEPS):
        if t <= HOVER_UNTIL - 2:  # at rest above the objects
            offset_left = p.data.mocap_pos[0] - fingers(p, "left")
            offset_right = p.data.mocap_pos[1] - fingers(p, "right")
        if t >= ALIGN_FROM:
            peg_now, socket_now = p.data.qpos[16:19], p.data.qpos[23:26]
            peg_axis, socket_axis = x_axis(p.data.qpos[19:23]), x_axis(p.data.qpos[26:30])
            along = OUTSIDE + (PUSHED - OUTSIDE) * min(1.0, max(0, t - PUSH_FROM) / PUSH_STEPS)
            shift += POSITION_GAIN * (socket_now + along * socket_axis - peg_now)
            turn += TURN_GAIN * np.cross(peg_axis, socket_axis)
        action = np.concatenate([at(left, t), at(right, t)])
        action[0:3] += offset_left
        action[8:11] += offset_right + shift
        if t >= ALIGN_FROM:  # turn the right gripper by the accumulated correction (world frame)
            action[11:15] = quat_mul(axisangle_to_quat(turn), action[11:15])
        step = env.step(action)
        joints.append(step.observation["qpos"])
        grippers.append(action[[7, 15]])
    return np.array(joints), np.array(grippers)


def replay(env, seed: int, joints: np.ndarray, grippers: np.ndarray):
    """(states, actions, success): the end-effector scene's joint trajectory replayed as joint targets in the
    joint scene ``env`` (dfx's Aloha) on ``seed``'s layout, cut at the first success."""
    from dm_control.rl.control import PhysicsError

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


def failed(state_dim: int):
    return np.zeros((0, state_dim), np.float32), np.zeros((0, 14), np.float32), False


def transfer_cube_episode(env, seed: int):
    """(states, actions, success) of one demonstration on ``seed`` in the joint scene ``env`` (dfx's Aloha)."""
    from dm_control.rl.control import PhysicsError
    from gym_aloha.utils import sample_box_pose

    try:
        joints, grippers = end_effector_rollout(sample_box_pose(seed))
    except PhysicsError:  # the welded scene can go unstable on a layout: that try fails
        return failed(21)
    return replay(env, seed, joints, grippers)


def insertion_episode(env, seed: int):
    """(states, actions, success) of one insertion demonstration on ``seed`` in the joint scene ``env``."""
    from dm_control.rl.control import PhysicsError
    from gym_aloha.utils import sample_insertion_pose

    try:
        joints, grippers = insertion_rollout(*sample_insertion_pose(seed))
    except PhysicsError:
        return failed(28)
    return replay(env, seed, joints, grippers)


EPISODES = {"transfer_cube": transfer_cube_episode, "insertion": insertion_episode}
