"""scripts/df_passes.py's error accounting against hand computations: MSE over valid steps per dimension, the
dimension holding most of it, and jitter (squared second differences within a chunk) relative to the
demonstrations'. The script itself runs on a trained ALOHA run in tests/envs/test_aloha.py."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest
import torch

from dfx.config import PROJECT_DIR


def df_passes():
    spec = importlib.util.spec_from_file_location("df_passes", Path(PROJECT_DIR) / "scripts" / "df_passes.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_errors_count_valid_steps_only_and_name_the_worst_dimension_and_the_jitter():
    t = torch.arange(4.0)
    target = (0.1 * t**2)[None, :, None].expand(2, 4, 3).clone()  # second difference 0.2 everywhere
    pred = target.clone()
    pred[..., 0] += 0.05 * (-1) ** t  # dim 0 off by 0.05, alternating in sign
    valid = torch.ones(2, 4, 1)
    valid[1, 3] = 0  # a padded step: what is there must not count
    pred[1, 3] += 100.0
    errors = df_passes().Errors()
    errors.add("DF@2", pred, target, valid)
    errors.batch(target, valid)
    # 7 valid steps × 0.05² on dim 0, over 7 steps × 3 dims
    assert errors.mse("DF@2") == pytest.approx(7 * 0.0025 / 21)
    # jitter: the demonstrations' 0.2² per dim at centres t = 1, 2 (chunk 1: t = 1 only, t = 2 reaches the pad)
    # = 0.04 × 3 centres; the prediction's dim 0 adds ∓0.2 to the second difference: (0.4² + 2·0.04) / 3 = 0.08
    # at t = 1, (0 + 2·0.04) / 3 at t = 2, so (0.08 + 0.08/3 + 0.08) / 0.12
    assert errors.rough["demonstrated"] == pytest.approx(0.12)
    line = errors.line("DF@2")
    assert "MSE 0.00083 (dimension 0: 100%)" in line
    assert f"jitter {(0.16 + 0.08 / 3) / 0.12:.1f}× the demonstrations'" in line
