import torch

from dfx.policies.schedules import sample_beta, sample_flow_time, sample_mask


def test_beta_law():
    torch.manual_seed(0)
    u = sample_beta(200_000)
    assert 0 <= u.min() and u.max() <= 1
    assert abs(u.mean().item() - 0.6) < 0.005  # E[Beta(1.5, 1)] = 1.5 / 2.5
    assert abs((u < 0.25).float().mean().item() - 0.25**1.5) < 0.005  # CDF x^1.5


def test_flow_time_range_and_mean():
    torch.manual_seed(0)
    g = sample_flow_time(200_000, s=0.999)
    assert g.min() >= 0.001 - 1e-7 and g.max() <= 1.0
    assert abs(g.mean().item() - (0.999 * 0.6 + 0.001)) < 0.005


def test_mask_counts_follow_the_level_and_never_zero():
    torch.manual_seed(0)
    m = sample_mask(50_000, 32)
    counts = m.sum(1)
    assert counts.min() >= 1 and counts.max() <= 32
    assert abs(counts.float().mean().item() / 32 - 0.6) < 0.01
    # one token: at least one masked always, so every row is fully masked
    assert sample_mask(1000, 1).all()


def test_mask_positions_are_uniform():
    torch.manual_seed(0)
    freq = sample_mask(50_000, 16).float().mean(0)
    assert (freq - freq.mean()).abs().max() < 0.02
