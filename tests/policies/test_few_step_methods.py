"""Regression, MIP, shortcut models and MeanFlow (the few-step field): losses against hand computations on
a tiny batch with a stand-in network, each sampler's number of evaluations, per-path parameters against
the baseline's, and a smoke training + evaluation of each."""

from __future__ import annotations

import pytest
import torch

from dfx.eval.spec import EvalSpec, Output
from dfx.models.context import LayerwiseContext
from tests.conftest import make_cfg


class Affine(torch.nn.Module):
    """A stand-in network ``g(x, τ, s) = 2x + 0.5τ + 0.25s`` (s: a second time, 0 if absent) that counts its
    evaluations and records its time inputs."""

    def __init__(self):
        super().__init__()
        self.calls, self.inputs = 0, []

    def precompute_context(self, context):
        return None

    def forward(self, context, x, tau, second=None, kv_cache=None):
        self.calls += 1
        second = torch.zeros_like(tau) if second is None else second
        self.inputs.append((tau, second))
        return 2 * x + 0.5 * tau[:, None, None] + 0.25 * second[:, None, None]


def policy_with_affine(model: str, *overrides: str):
    from dfx.policies.factory import build_policy

    policy = build_policy(make_cfg(f"model={model}", "task=synthetic", "data.horizon=3", *overrides))
    policy.model = Affine()
    return policy


CONTEXT = LayerwiseContext([torch.zeros(2, 1, 4)])


def test_regression_loss_and_its_one_evaluation():
    policy = policy_with_affine("regression")
    actions = torch.tensor([[[1.0, 0.0]] * 3, [[0.5, 0.5]] * 3])
    valid = torch.tensor([[True, True, False], [True, True, True]])
    loss, _ = policy.compute_loss(CONTEXT, actions, valid)
    # g(0, 1) = 0.5 everywhere: squared errors 0.25, 0.25 (row 1, 2 valid steps) and 0, 0 (row 2, 3 steps)
    assert loss.item() == pytest.approx((2 * 2 * 0.25 + 3 * 2 * 0.0) / (2 * 2 + 3 * 2))
    policy.model.calls = 0
    out = policy.sample(CONTEXT)
    assert policy.model.calls == 1 and out["nfe"] == 1 and torch.allclose(out["actions"], torch.full((2, 3, 2), 0.5))


def test_mip_loss_is_its_two_weighted_terms_and_it_samples_in_two_evaluations():
    policy = policy_with_affine("mip", "model.repeats=1", "model.t_star=0.9")
    actions = torch.zeros(2, 3, 2)
    valid = torch.ones(2, 3, dtype=torch.bool)
    torch.manual_seed(0)
    loss, logs = policy.compute_loss(CONTEXT, actions, valid)
    torch.manual_seed(0)
    eps = torch.randn_like(actions)  # the one draw the loss makes
    first = 0.5 ** 2 / 0.9 ** 2  # g(0, τ=1) = 0.5 against A = 0
    second = ((2 * (0.1 * eps) + 0.5 * 0.1) ** 2).mean().item() / 0.1 ** 2  # g(A + 0.1ε, τ=0.1)
    assert logs["loss_first"].item() == pytest.approx(first)
    assert logs["loss_second"].item() == pytest.approx(second, rel=1e-5)
    assert loss.item() == pytest.approx(first + second, rel=1e-5)
    policy.model.calls = 0
    out = policy.sample(CONTEXT)
    # a = g(g(0, 1), 0.1) = 2·0.5 + 0.05
    assert policy.model.calls == 2 and out["nfe"] == 2
    assert torch.allclose(out["actions"], torch.full((2, 3, 2), 1.05))


@pytest.mark.parametrize("model,nfe", [("regression", 2), ("mip", 1)])
def test_an_nfe_the_method_does_not_have_is_refused(model, nfe):
    from dfx.config import checked_nfes
    from dfx.errors import ConfigError

    with pytest.raises(ConfigError, match=f"method {model} allows"):
        checked_nfes([nfe], model)


def test_per_path_parameters_equal_the_baselines():
    """Regression and MIP run fm_small's network; shortcut and MeanFlow add one time MLP (2·(d² + d))."""
    from dfx.policies.parameters import meta_policy, parameter_report

    fm = parameter_report(meta_policy(make_cfg("model=fm_small")))
    d = make_cfg("model=fm_small").model.dim
    for model, extra in (("regression", 0), ("mip", 0), ("shortcut", 2 * (d * d + d)), ("meanflow", 2 * (d * d + d))):
        report = parameter_report(meta_policy(make_cfg(f"model={model}")))
        assert (report["path"], report["encoder"]) == (fm["path"] + extra, fm["encoder"]), model


def test_the_shortcut_bootstrap_target_is_two_half_steps():
    policy = policy_with_affine("shortcut")
    ones = torch.ones(2, 3, 2)
    tau, d = torch.tensor([1.0, 1.0]), torch.tensor([1.0, 2 / 128])
    target = policy.bootstrap_target(CONTEXT, ones, torch.zeros_like(ones), tau, d)
    # row 1 (d = 1, half 0.5): s(1, 1, .5) = 2.625; x' = 1 - .5·2.625 = -.3125; s(x', .5, .5) = -.25 → 1.1875
    # row 2 (half = 1/128, the flow itself: s = 0): s(1, 1, 0) = 2.5; x' = 1 - 2.5/128; s(x', 1 - 1/128, 0)
    x_mid = 1 - 2.5 / 128
    second = 2 * x_mid + 0.5 * (1 - 1 / 128)
    assert torch.allclose(target[0], torch.full((3, 2), 1.1875))
    assert torch.allclose(target[1], torch.full((3, 2), (2.5 + second) / 2))


def test_shortcut_training_rows_sit_on_their_step_grid():
    policy = policy_with_affine("shortcut", "model.repeats=4", "model.bootstrap_fraction=0.5")
    actions, valid = torch.zeros(2, 3, 2), torch.ones(2, 3, dtype=torch.bool)
    policy.compute_loss(CONTEXT, actions, valid)
    tau, d = policy.model.inputs[-1]  # the trained forward pass: 8 rows, the first 4 bootstrap rows
    assert (d[4:] == 0).all() and (d[:4] > 0).all()
    steps = 1 / d[:4]
    assert torch.allclose(steps, steps.round()) and set(steps.round().tolist()) <= {2.0 ** k for k in range(7)}
    j = tau[:4] / d[:4]
    assert torch.allclose(j, j.round()) and (j >= 1).all() and (tau[:4] <= 1).all()


@pytest.mark.parametrize("k", [1, 2, 4])
def test_shortcut_samples_in_k_steps_of_size_1_over_k(k):
    policy = policy_with_affine("shortcut")
    g = torch.Generator().manual_seed(0)
    out = policy.sample(CONTEXT, nfe=k, generator=g)
    x = policy.noise(2, "cpu", torch.Generator().manual_seed(0))
    for step in range(k):
        x = x - (1 / k) * (2 * x + 0.5 * (1 - step / k) + 0.25 / k)
    assert policy.model.calls == k and out["nfe"] == k and torch.allclose(out["actions"], x)


def test_meanflow_loss_uses_the_meanflow_identity(monkeypatch):
    policy = policy_with_affine("meanflow", "model.repeats=1")
    t, r = torch.tensor([1.0, 0.5]), torch.tensor([0.5, 0.5])
    monkeypatch.setattr(policy, "times", lambda n, device: (t, r))
    actions, valid = torch.zeros(2, 3, 2), torch.ones(2, 3, dtype=torch.bool)
    torch.manual_seed(0)
    loss, logs = policy.compute_loss(CONTEXT, actions, valid)
    torch.manual_seed(0)
    eps = torch.randn_like(actions)
    tt, rr = t[:, None, None], r[:, None, None]
    u = 2 * tt * eps + 0.5 * tt + 0.25 * (tt - rr)  # u(z = t·ε, t, t − r), A = 0
    target = eps - (tt - rr) * (2 * eps + 0.75)  # v − (t − r)·(2v + 0.5 + 0.25): du/dt along (v, 0, 1)
    delta_sq = ((u - target) ** 2).sum(dim=(1, 2))
    expected = (delta_sq / (delta_sq + 1e-3)).mean()
    assert loss.item() == pytest.approx(expected.item(), rel=1e-5)
    assert logs["loss_mse"].item() == pytest.approx(((u - target) ** 2).mean().item(), rel=1e-5)


@pytest.mark.parametrize("k", [1, 2])
def test_meanflow_samples_in_k_average_velocity_steps(k):
    policy = policy_with_affine("meanflow")
    out = policy.sample(CONTEXT, nfe=k, generator=torch.Generator().manual_seed(0))
    z = policy.noise(2, "cpu", torch.Generator().manual_seed(0))
    for step in range(k):
        t = 1 - step / k
        z = z - (1 / k) * (2 * z + 0.5 * t + 0.25 / k)
    assert policy.model.calls == k and torch.allclose(out["actions"], z)


def test_mip_refuses_a_t_star_outside_0_1():
    from dfx.config import validate_train_config
    from dfx.errors import ConfigError

    with pytest.raises(ConfigError, match="model.t_star=1.0 must be in"):
        validate_train_config(make_cfg("model=mip", "model.t_star=1.0"))


@pytest.mark.slow  # two smoke trainings with their evaluation
def test_each_few_step_method_trains_and_evaluates(tmp_path):
    from dfx.eval.checkpoint_eval import evaluate_checkpoint
    from dfx.training.run import train

    for model, nfe in (("regression", "1"), ("mip", "2"), ("shortcut", "1"), ("meanflow", "1")):
        cfg = make_cfg(f"model={model}", "model.dim=32", "model.depth=1", "task=reach-v3", "task.episodes_per_task=2",
                       "debug=smoke", "task.max_episode_steps=60", f"paths.data_dir={tmp_path / 'data'}",
                       f"eval.nfe=[{nfe}]")
        ckpt = train(cfg, tmp_path / model)["checkpoint"]
        results = evaluate_checkpoint(ckpt, EvalSpec(episodes_per_task=2, max_steps=24),
                                      output=Output(out=tmp_path / f"{model}.json", tensorboard=False))
        episodes = results["by_nfe"][nfe]["tasks"]["reach-v3"]["episodes_detail"]
        assert list(results["by_nfe"]) == [nfe] and results["method"] == model and len(episodes) == 2
