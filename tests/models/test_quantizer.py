import pytest
import torch

from dfx.models.quantizer import Quantizer


def test_edges_and_centre():
    q = Quantizer()
    assert q.encode(torch.tensor(-1.0)).item() == 0
    assert q.encode(torch.tensor(1.0)).item() == 254
    assert q.decode(torch.tensor(127)).item() == pytest.approx(0.0, abs=1e-7)
    assert q.mask_id == 255 and q.vocab_size == 256


def test_round_trip_error_is_at_most_half_a_bin():
    q = Quantizer()
    x = torch.rand(100_000) * 2 - 1
    assert (q.decode(q.encode(x)) - x).abs().max().item() <= 1 / 255 + 1e-6


def test_bin_centres_are_fixed_points_and_out_of_range_clamps():
    q = Quantizer()
    z = torch.arange(255)
    assert torch.equal(q.encode(q.decode(z)), z)
    assert q.encode(torch.tensor([-3.0, 3.0])).tolist() == [0, 254]


def test_decoding_mask_is_an_error():
    with pytest.raises(ValueError, match="MASK"):
        Quantizer().decode(torch.tensor([255]))
