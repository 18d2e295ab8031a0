"""The structure metrics against values computed by hand."""

import numpy as np
import pytest

from dfx.eval.structure_metrics import direction_similarity, normalized_path, shape_error

LINE = np.tile([1.0, 0.0, 0.0], (1, 4, 1))  # four unit steps along x: p = 1, 2, 3, 4; L = 4


def test_a_straight_line_against_itself():
    assert direction_similarity(LINE, LINE)[0] == pytest.approx(1.0)
    assert shape_error(LINE, LINE)[0] == pytest.approx(0.0)
    assert np.allclose(normalized_path(LINE)[0, :, 0], [0.25, 0.5, 0.75, 1.0])


def test_a_reversed_path():
    assert direction_similarity(-LINE, LINE)[0] == pytest.approx(-1.0)
    # p̄_pred = -p̄_gt, so E = mean_h 2·h/4 = (2/4)·2.5
    assert shape_error(-LINE, LINE)[0] == pytest.approx(1.25)


def test_a_zero_path_is_handled_by_epsilon():
    zero = np.zeros_like(LINE)
    assert direction_similarity(zero, LINE)[0] == 0.0
    assert shape_error(zero, LINE)[0] == pytest.approx(0.625)  # mean_h h/4
    assert shape_error(zero, zero)[0] == 0.0


def test_scale_does_not_change_the_shape_and_orthogonal_direction_is_zero():
    assert shape_error(3.0 * LINE, LINE)[0] == pytest.approx(0.0, abs=1e-7)
    side = np.tile([0.0, 1.0, 0.0], (1, 4, 1))
    assert direction_similarity(side, LINE)[0] == pytest.approx(0.0)
