import pytest
import torch

from dfx.models.context import LayerwiseContext
from dfx.models.dit import DualBranchDiT, FlowMatchingDiT
from dfx.models.observation import StateInstructionEncoder
from dfx.policies import discrete_forcing as df_module
from dfx.policies.configuration import DiscreteForcingConfig, FlowMatchingConfig
from dfx.policies.discrete_forcing import DiscreteForcingPolicy
from dfx.policies.flow_matching import FlowMatchingPolicy

H, D, S, DEPTH = 3, 2, 5, 4


def encoder():
    return StateInstructionEncoder(state_dim=S, dim=16, layers=1, heads=2, dit_depth=DEPTH)


def df_policy(**kw):
    kw.setdefault("repeats", 2)
    config = DiscreteForcingConfig(dim=32, depth=DEPTH, heads=4, shared_layers=1, **kw)
    model = DualBranchDiT(**config.network(), shared_layers=1, context_dim=16, horizon=H, action_dim=D,
                          branch_comm=config.branch_comm)
    return DiscreteForcingPolicy(encoder(), model, state_dim=S, action_dim=D, horizon=H, config=config)


def fm_policy():
    config = FlowMatchingConfig(dim=32, depth=DEPTH, heads=4, repeats=2)
    model = FlowMatchingDiT(**config.network(), context_dim=16, horizon=H, action_dim=D)
    return FlowMatchingPolicy(encoder(), model, state_dim=S, action_dim=D, horizon=H, config=config)


def ctx(b=4):
    g = torch.Generator().manual_seed(1)
    return LayerwiseContext([torch.randn(b, 3, 16, generator=g) for _ in range(DEPTH)], None)


def actions(b=4):
    return torch.rand(b, H, D, generator=torch.Generator().manual_seed(2)) * 2 - 1


def count_calls(model):
    calls = []
    model.register_forward_pre_hook(lambda m, a, k: calls.append(1), with_kwargs=True)
    return calls


def test_one_step_loss_equals_fm_loss_at_gamma_one(monkeypatch):
    torch.manual_seed(0)
    policy = df_policy(p_1step=1.0)
    monkeypatch.setattr(df_module, "sample_flow_time", lambda n, s, device=None: torch.ones(n))
    a = actions()
    valid = torch.ones(4, H, dtype=torch.bool)
    _, logs = policy.continuous_loss(ctx(), a, valid)
    assert logs["loss_1step"].item() == pytest.approx(logs["loss_fm"].item(), rel=1e-6, abs=1e-7)


def test_one_step_loss_is_the_reconstruction_error(monkeypatch):
    """L_1step = ||(S - f_c(S, 1)) - A||^2, computed here by an explicit separate call."""
    torch.manual_seed(0)
    policy = df_policy(p_1step=1.0)
    a, c = actions(), ctx()
    src = torch.randn(4, H, D)
    monkeypatch.setattr(policy, "build_source", lambda actions, eps, context: src)
    _, logs = policy.continuous_loss(c, a, torch.ones(4, H, dtype=torch.bool))
    _, v = policy.model(c, x=src, gamma=torch.ones(4))
    expected = ((src - v) - a).pow(2).mean()
    assert logs["loss_1step"].item() == pytest.approx(expected.item(), rel=1e-5)


def test_source_mixes_noise_and_dequantized_ground_truth():
    policy = df_policy(alpha=0.3)
    a, eps = actions(), torch.randn(4, H, D)
    q = policy.quantizer
    expected = 0.7 * eps + 0.3 * q.decode(q.encode(a))
    assert torch.allclose(policy.build_source(a, eps, ctx()), expected)
    assert torch.equal(df_policy(source="gaussian").build_source(a, eps, ctx()), eps)


def test_padded_steps_carry_no_loss():
    """Steps marked action_is_pad contribute nothing: a chunk of padding only has zero loss."""
    from dfx.policies.base import masked_mean

    a = actions()
    for policy in (df_policy(), df_policy(w_vis=0.1), fm_policy()):
        loss, _ = policy.compute_loss(ctx(), a, torch.zeros(4, H, dtype=torch.bool))
        assert loss.item() == 0.0
        loss, _ = policy.compute_loss(ctx(), a, torch.ones(4, H, dtype=torch.bool))
        assert loss.item() > 0.0
    values = torch.tensor([[1.0, 2.0, 100.0]])
    assert masked_mean(values, torch.tensor([[True, True, False]])).item() == pytest.approx(1.5)


def test_loss_terms_are_returned_separately():
    loss, logs = df_policy().compute_loss(ctx(), actions(), torch.ones(4, H, dtype=torch.bool))
    assert {"loss", "loss_disc", "ce_masked", "loss_cont", "loss_fm", "loss_1step"} <= set(logs)
    expected = 0.1 * logs["loss_disc"] + logs["loss_fm"] + 0.5 * logs["loss_1step"]
    assert loss.item() == pytest.approx(expected.item(), rel=1e-5)
    loss.backward()


def test_without_one_step_loss_no_one_step_rows():
    _, logs = df_policy(lambda_1step=0.0).compute_loss(ctx(), actions(), torch.ones(4, H, dtype=torch.bool))
    assert logs["loss_1step"].item() == 0.0


@pytest.mark.parametrize("order", ["d2c", "d2d", "c2c"])
def test_df_samplers_call_the_network_twice(order):
    policy = df_policy(order=order)
    calls = count_calls(policy.model)
    out = policy.sample(ctx(), generator=torch.Generator().manual_seed(0))
    assert len(calls) == 2 and out["nfe"] == 2
    assert out["actions"].shape == (4, H, D) and out["coarse"].shape == (4, H, D)


def test_d2c_returns_dequantized_coarse_tokens_and_one_nfe_stops_there():
    policy = df_policy()
    out = policy.sample(ctx(), generator=torch.Generator().manual_seed(0))
    q = policy.quantizer
    assert torch.allclose(q.decode(q.encode(out["coarse"])), out["coarse"])
    calls = count_calls(policy.model)
    one = policy.sample(ctx(), nfe=1, generator=torch.Generator().manual_seed(0))
    assert len(calls) == 1 and torch.equal(one["actions"], out["coarse"])


@pytest.mark.parametrize("k", [10, 4, 2, 1])
def test_baseline_calls_the_network_k_times(k):
    policy = fm_policy()
    calls = count_calls(policy.model)
    out = policy.sample(ctx(), nfe=k, generator=torch.Generator().manual_seed(0))
    assert len(calls) == k and out["nfe"] == k and len(out["estimates"]) == k
    assert torch.allclose(out["estimates"][-1], out["actions"], atol=1e-6)  # last estimate = Euler end


def test_seeded_generator_makes_sampling_deterministic():
    policy = df_policy()
    a = policy.sample(ctx(), generator=torch.Generator().manual_seed(3))["actions"]
    b = policy.sample(ctx(), generator=torch.Generator().manual_seed(3))["actions"]
    c = policy.sample(ctx(), generator=torch.Generator().manual_seed(4))["actions"]
    assert torch.equal(a, b) and not torch.equal(a, c)


def test_cached_and_uncached_sampling_agree():
    for policy in (df_policy(), fm_policy()):
        a = policy.sample(ctx(), generator=torch.Generator().manual_seed(0), use_cache=True)["actions"]
        b = policy.sample(ctx(), generator=torch.Generator().manual_seed(0), use_cache=False)["actions"]
        assert torch.allclose(a, b, atol=1e-5)


def test_branch_communication_trains_and_samples():
    policy = df_policy(branch_comm=True)
    loss, _ = policy.compute_loss(ctx(), actions(), torch.ones(4, H, dtype=torch.bool))
    loss.backward()
    calls = count_calls(policy.model)
    policy.sample(ctx())
    assert len(calls) == 2


def test_predicted_train_source_uses_one_extra_forward():
    policy = df_policy(train_source="predicted")
    calls = count_calls(policy.model)
    policy.compute_loss(ctx(), actions(), torch.ones(4, H, dtype=torch.bool))
    assert len(calls) == 3  # discrete phase, argmax pass (no grad), continuous phase


def test_phase_split_per_order():
    assert df_policy().phase_copies() == (1, 1)
    assert df_policy(order="d2d").phase_copies() == (2, 0)
    assert df_policy(order="c2c").phase_copies() == (0, 2)


@pytest.mark.parametrize(
    "kw,match",
    [
        ({"alpha": 1.5}, "alpha"),
        ({"repeats": 3}, "even"),
        ({"order": "x2y"}, "order"),
        ({"source": "uniform"}, "source"),
    ],
)
def test_invalid_arguments_fail_clearly(kw, match):
    with pytest.raises(ValueError, match=match):
        df_policy(**kw)


@pytest.mark.parametrize("k", [3, 5])
def test_df_at_k_is_the_discrete_pass_then_k_minus_1_euler_steps_from_the_source(k):
    """DF@k [dfx]: one discrete pass, then k − 1 uniform Euler steps of the continuous branch from
    S = (1 − α)ε + α·Q⁻¹(Ẑ) along γ = 1 → 0, recomputed here by hand from the network's own velocities."""
    torch.manual_seed(0)
    policy = df_policy()
    calls, gammas = count_calls(policy.model), []
    policy.model.register_forward_pre_hook(
        lambda m, a, kw: gammas.append(kw["gamma"][0].item()) if kw.get("gamma") is not None else None,
        with_kwargs=True)
    out = policy.sample(ctx(), nfe=k, generator=torch.Generator().manual_seed(0), use_cache=False)
    assert len(calls) == k and out["nfe"] == k
    assert gammas == pytest.approx([1 - i / (k - 1) for i in range(k - 1)])

    two = policy.sample(ctx(), nfe=1, generator=torch.Generator().manual_seed(0), use_cache=False)
    eps = policy.noise(4, "cpu", torch.Generator().manual_seed(0))
    x = (1 - policy.config.alpha) * eps + policy.config.alpha * two["coarse"]
    for i in range(k - 1):
        _, v = policy.model(ctx(), x=x, gamma=torch.full((4,), 1 - i / (k - 1)))
        x = x - v / (k - 1)
    assert torch.allclose(out["actions"], x, atol=1e-6) and torch.equal(out["coarse"], two["coarse"])


def test_one_euler_step_of_df_at_k_is_df_at_2_bit_for_bit():
    """k = 2 is today's DF@2: the Euler path with one step of Δγ = 1 gives the same bits."""
    policy = df_policy()
    out = policy.sample(ctx(), nfe=2, generator=torch.Generator().manual_seed(0), use_cache=False)
    eps = policy.noise(4, "cpu", torch.Generator().manual_seed(0))
    src = (1 - policy.config.alpha) * eps + policy.config.alpha * out["coarse"]
    tokens = policy.quantizer.encode(out["coarse"]).view(4, -1)
    assert torch.equal(policy._euler_from_source(ctx(), src, tokens, None, 1), out["actions"])


@pytest.mark.parametrize("order", ["d2d", "c2c"])
def test_df_at_k_beyond_2_is_refused_for_orders_without_a_continuous_path(order):
    with pytest.raises(ValueError, match="order " + order):
        df_policy(order=order).sample(ctx(), nfe=3)
