"""Pixels in the embedded benchmark: Meta-World frames rendered offscreen (EGL), stored by the generator,
rendered again by the evaluator, read by a small convolutional encoder."""

import numpy as np
import pytest
import torch

from dfx.eval.spec import EvalSpec, Output
from tests.conftest import make_cfg


def test_a_frame_renders_upright_and_the_same_layout_renders_the_same():
    from dfx.envs.metaworld_env import close_renderers, make_env, render, reset

    env = make_env("reach-v3")
    frames = []
    for seed in (0, 0, 1):
        reset(env, seed)
        frames.append(render(env, 64, "corner"))
    close_renderers(env)
    env.close()
    assert frames[0].shape == (64, 64, 3) and frames[0].dtype == np.uint8 and frames[0].std() > 10
    assert np.array_equal(frames[0], frames[1]) and not np.array_equal(frames[0], frames[2])


def test_frames_are_drawn_without_shadows_and_their_render_version_names_the_dataset():
    import mujoco

    from dfx.data.demos import demo_settings
    from dfx.envs.metaworld_env import RENDER_VERSION, close_renderers, make_env, render, reset

    env = make_env("reach-v3")
    reset(env, 0)
    frame = render(env, 64, "corner")
    plain = mujoco.Renderer(env.model, 64, 64)
    drawn = {}
    for shadows in (1, 0):
        plain.update_scene(env.data, camera="corner")
        plain.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = shadows
        drawn[shadows] = plain.render()[::-1]
    plain.close()
    close_renderers(env)
    env.close()
    assert np.array_equal(frame, drawn[0]) and not np.array_equal(frame, drawn[1])
    # a dataset with frames is named by how they were drawn; a state dataset keeps its name
    assert demo_settings(make_cfg("task=reach_pixels").task)["render_version"] == RENDER_VERSION == 2
    assert "render_version" not in demo_settings(make_cfg("task=mt10").task)


def test_the_camera_encoder_turns_each_frame_into_tokens_and_needs_them():
    from dfx.policies.factory import build_policy

    policy = build_policy(make_cfg("model=df_tiny", "task=reach_pixels", "++model.encoder.type=state_image"))
    policy.fit_normalizers(-torch.ones(2, 39), torch.ones(2, 4))
    images = {"observation.image": torch.rand(2, 3, 64, 64)}
    context = policy.encode(torch.zeros(2, 39), ["reach"] * 2, images)
    assert context.layers[0].shape[1] == 2 + 64 + 1  # state tokens, 8×8 frame tokens, one word
    assert policy.predict_chunk(torch.zeros(2, 39), ["reach"] * 2, images=images).shape == (2, 8, 4)
    with pytest.raises(ValueError, match="reads camera frames"):
        policy.encode(torch.zeros(2, 39), ["reach"] * 2)


def test_a_pixel_policy_is_timed_on_random_frames_by_sweep_planning_and_the_bench(tmp_path):
    from omegaconf import open_dict

    from dfx.cli.bench import calls_bench
    from dfx.config import compose_config
    from dfx.sweep import measure_step_ms

    pixels = ["task=reach_pixels", "++model.encoder.type=state_image"]
    cfg = make_cfg("model=df_tiny", *pixels, "data.batch_size=2")
    assert measure_step_ms(cfg, steps=2) > 0  # a frame-less batch would raise "reads camera frames"
    bench = compose_config("bench", [*pixels, "calls=1", "warmup=0", f"out={tmp_path}"])
    with open_dict(bench):
        bench.bench_overrides = pixels
    medians = calls_bench(bench, torch.device("cpu"), ["df_tiny"], "pixels")
    assert set(medians["df_tiny"]) == {"2"} and medians["df_tiny"]["2"] > 0


def test_a_camera_encoder_on_a_suite_without_frames_is_refused():
    from dfx.errors import ConfigError
    from dfx.policies.factory import build_policy

    with pytest.raises(ConfigError, match="reads camera frames, but task=mt10 has none"):
        build_policy(make_cfg("model=df_tiny", "++model.encoder.type=state_image"))


@pytest.mark.slow  # renders every demonstration and evaluation frame
def test_a_pixel_suite_generates_trains_and_evaluates(tmp_path):
    from dfx.data.datasets import open_dataset
    from dfx.eval.checkpoint_eval import evaluate_checkpoint
    from dfx.training.run import train

    cfg = make_cfg("model=df_tiny", "task=reach_pixels", "++model.encoder.type=state_image", "task.episodes_per_task=2",
                   "task.max_episode_steps=60", "debug=smoke", f"paths.data_dir={tmp_path / 'data'}")
    metrics = train(cfg, tmp_path / "run")
    root = next(p for p in (tmp_path / "data").iterdir() if p.is_dir() and not p.name.endswith(".lock"))
    assert open_dataset(root).meta.camera_keys == ["observation.image"]
    results = evaluate_checkpoint(
        metrics["checkpoint"],
        EvalSpec(episodes_per_task=2, max_steps=16),
        output=Output(out=tmp_path / "r.json", tensorboard=False),
    )
    episodes = results["by_nfe"]["2"]["tasks"]["reach-v3"]["episodes_detail"]
    assert len(episodes) == 2 and all(e["steps"] == 16 or e["success"] for e in episodes)


def test_a_frame_size_the_camera_stem_cannot_take_is_refused():
    from dfx.errors import ConfigError
    from dfx.policies.factory import build_policy

    with pytest.raises(ConfigError, match="task.image_size=50 must be a multiple of 8"):
        build_policy(make_cfg("model=df_small_pixels", "task=reach_pixels", "task.image_size=50"))


@pytest.mark.parametrize("suite, task", [("reach_pixels_proprio", "reach-v3"), ("push_pixels_proprio", "push-v3")])
def test_a_proprioceptive_camera_suites_policy_never_reads_the_goal_or_the_objects(suite, task):
    """reach_pixels_proprio, push_pixels_proprio (the puck is not the goal): the policy's output moves with the
    hand's entries of the state and not at all with the goal's (36-38) or the objects' (4-17): only the frame
    can tell it where the goal (and the puck) are."""
    import torch

    from dfx.policies.factory import build_policy
    from tests.conftest import make_cfg

    cfg = make_cfg(f"task={suite}", "model=df_small_pixels")
    assert list(cfg.task.policy_state) == [0, 1, 2, 3, 18, 19, 20, 21] and cfg.task.image_size == 64
    assert list(cfg.task.tasks) == [task]
    torch.manual_seed(0)
    policy = build_policy(cfg).eval()
    policy.fit_normalizers(-torch.ones(2, 39), torch.ones(2, 4))
    state = torch.rand(1, 39, generator=torch.Generator().manual_seed(1)) * 2 - 1
    frames = {"observation.image": torch.rand(1, 3, 64, 64, generator=torch.Generator().manual_seed(2))}

    def chunk(s):
        return policy.predict_chunk(s, ["reach"], 2, torch.Generator().manual_seed(3), frames)

    moved_goal, moved_hand = state.clone(), state.clone()
    moved_goal[0, 4:18], moved_goal[0, 36:39] = 0.9, -0.9
    moved_hand[0, 0:3] += 0.5
    assert torch.equal(chunk(state), chunk(moved_goal)) and not torch.equal(chunk(state), chunk(moved_hand))
