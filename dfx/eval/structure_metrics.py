"""Trajectory-structure metrics of action chunks (SPEC §7, paper appendix "Structural Action Analysis").

Inputs are translational increments ``Δp`` of shape ``(N, H, 3)`` (Meta-World: action dims 0-2).
"""

from __future__ import annotations

import numpy as np

EPS = 1e-8


def direction_similarity(pred: np.ndarray, gt: np.ndarray, eps: float = EPS) -> np.ndarray:
    """``S_dir = d_pred·d_gt / (‖d_pred‖‖d_gt‖ + ε)`` with ``d = Σ_h Δp_h``, one value per chunk."""
    d_pred, d_gt = pred.sum(axis=1), gt.sum(axis=1)
    return (d_pred * d_gt).sum(-1) / (np.linalg.norm(d_pred, axis=-1) * np.linalg.norm(d_gt, axis=-1) + eps)


def normalized_path(steps: np.ndarray, eps: float = EPS) -> np.ndarray:
    """``p̄_h = p_h / (L + ε)`` with ``p_h = Σ_{k≤h} Δp_k`` and path length ``L = Σ_h ‖Δp_h‖``."""
    length = np.linalg.norm(steps, axis=-1).sum(axis=-1)
    return np.cumsum(steps, axis=1) / (length[:, None, None] + eps)


def shape_error(pred: np.ndarray, gt: np.ndarray, eps: float = EPS) -> np.ndarray:
    """``E_shape = mean_h ‖p̄_h^pred − p̄_h^gt‖``, one value per chunk."""
    return np.linalg.norm(normalized_path(pred, eps) - normalized_path(gt, eps), axis=-1).mean(axis=1)
