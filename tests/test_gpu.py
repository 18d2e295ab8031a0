"""The CUDA path (``make test-gpu`` on a machine with a GPU; never part of ``make test``)."""

import pytest
import torch

from dfx.policies.factory import build_policy
from tests.conftest import make_cfg

pytestmark = pytest.mark.gpu


@pytest.fixture(autouse=True)
def _needs_cuda():
    if not torch.cuda.is_available():
        pytest.skip("no CUDA device")


def _policy(model: str):
    cfg = make_cfg(f"model={model}", "task=synthetic")
    torch.manual_seed(0)
    policy = build_policy(cfg)
    policy.fit_normalizers(-torch.ones(2, cfg.task.state_dim), torch.ones(2, cfg.task.action_dim))
    return cfg, policy


def _batch(cfg, device, b: int = 8):
    g = torch.Generator().manual_seed(1)
    return {
        "observation.state": torch.rand(b, cfg.task.state_dim, generator=g).to(device) * 2 - 1,
        "action": (torch.rand(b, cfg.data.horizon, cfg.task.action_dim, generator=g) * 2 - 1).to(device),
        "action_is_pad": torch.zeros(b, cfg.data.horizon, dtype=torch.bool, device=device),
        "task": ["reach the target"] * b,
    }


@pytest.mark.parametrize("model", ["df_tiny", "fm_tiny"])
def test_cuda_loss_and_sampling_match_cpu(model):
    cfg, cpu = _policy(model)
    gpu = _policy(model)[1].cuda()
    batch = _batch(cfg, "cpu")
    torch.manual_seed(3)
    loss_cpu, _ = cpu(batch)
    torch.manual_seed(3)
    loss_gpu, _ = gpu(_batch(cfg, "cuda"))
    assert loss_gpu.device.type == "cuda" and torch.isfinite(loss_gpu)
    # the training noise is drawn on each device, so the losses agree in size, not to the bit
    assert abs(loss_gpu.item() - loss_cpu.item()) < 0.5 * loss_cpu.item() + 1e-3
    state = batch["observation.state"][:2]
    nfe = cpu.default_nfe
    a_cpu = cpu.predict_chunk(state, ["reach the target"] * 2, nfe, torch.Generator().manual_seed(0))
    a_gpu = gpu.predict_chunk(state.cuda(), ["reach the target"] * 2, nfe, torch.Generator().manual_seed(0))
    # same weights, same (CPU-drawn) noise: the same chunk up to float error
    assert torch.allclose(a_gpu.cpu(), a_cpu, atol=1e-3), (a_gpu.cpu() - a_cpu).abs().max()


def test_a_few_cuda_training_steps_lower_the_loss():
    cfg, policy = _policy("df_tiny")
    policy = policy.cuda()
    opt = torch.optim.AdamW(policy.parameters(), lr=3e-3, fused=True)
    batch = _batch(cfg, "cuda", b=32)
    losses = []
    for _ in range(30):
        loss, _ = policy(batch)
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(loss.item())
    assert sum(losses[-5:]) < sum(losses[:5])
