"""Min-max normalization to [-1, 1] (SPEC §1)."""

import pytest
import torch

from dfx.policies.normalizer import MinMaxNormalizer


def test_maps_the_training_range_to_minus_one_one_and_back():
    x = torch.tensor([[0.0, 10.0], [2.0, 20.0], [1.0, 15.0]])
    norm = MinMaxNormalizer(2).fit(x)
    assert torch.allclose(norm(x), torch.tensor([[-1.0, -1.0], [1.0, 1.0], [0.0, 0.0]]))
    assert torch.allclose(norm.unnormalize(norm(x)), x)


def test_chunks_are_fitted_per_dimension_and_constant_dims_map_to_zero():
    chunks = torch.tensor([[[1.0, 5.0], [3.0, 5.0]]])  # (N, H, D); dim 1 never changes
    norm = MinMaxNormalizer(2).fit(chunks)
    assert torch.allclose(norm(chunks), torch.tensor([[[-1.0, 0.0], [1.0, 0.0]]]))
    assert torch.allclose(norm.unnormalize(torch.zeros(2)), torch.tensor([2.0, 5.0]))


def test_statistics_are_saved_with_the_state_dict():
    norm = MinMaxNormalizer(3).fit(torch.randn(50, 3))
    other = MinMaxNormalizer(3)
    other.load_state_dict(norm.state_dict())
    x = torch.randn(4, 3)
    assert torch.equal(other(x), norm(x))


def test_bad_data_fails_clearly():
    with pytest.raises(ValueError, match="fitted on data with 2"):
        MinMaxNormalizer(3).fit(torch.zeros(4, 2))
    with pytest.raises(ValueError, match="NaN"):
        MinMaxNormalizer(1).fit(torch.tensor([[float("nan")]]))
