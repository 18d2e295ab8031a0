"""Figures a researcher looks at: predicted vs demonstrated end-effector paths of action chunks."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")  # headless: figures go to files and TensorBoard
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def end_effector_path(actions: np.ndarray) -> np.ndarray:
    """Relative path ``p_h = Σ_{k≤h} Δp_k`` from translational actions (Meta-World dims 0-2), from 0.

    A 1-dim action space gets (step, Σ Δp): its path drawn against time."""
    steps = np.asarray(actions)[..., :3]
    path = np.concatenate([np.zeros_like(steps[..., :1, :]), np.cumsum(steps, axis=-2)], axis=-2)
    if path.shape[-1] == 1:
        time = np.broadcast_to(np.arange(path.shape[-2], dtype=path.dtype)[:, None], path.shape)
        path = np.concatenate([time, path], axis=-1)
    return path


def chunk_paths_figure(
    demo: np.ndarray, predictions: dict[str, np.ndarray], titles: list[str] | None = None, max_chunks: int = 6
):
    """Top-down (x-y) paths of ``demo`` chunks ``(N, H, D)`` and each prediction, one panel per chunk."""
    n = min(max_chunks, len(demo))
    cols = min(3, n)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 3.0 * rows), squeeze=False)
    for k in range(rows * cols):
        ax = axes[k // cols][k % cols]
        if k >= n:
            ax.axis("off")
            continue
        p = end_effector_path(demo[k])
        ax.plot(p[:, 0], p[:, 1], "k-o", ms=3, lw=2, label="demonstration")
        for label, pred in predictions.items():
            q = end_effector_path(pred[k])
            ax.plot(q[:, 0], q[:, 1], "-o", ms=2, lw=1.2, label=label)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(titles[k] if titles else f"chunk {k}", fontsize=8)
        ax.tick_params(labelsize=6)
    axes[0][0].legend(fontsize=6)
    fig.suptitle("end-effector path of an action chunk (x-y, action units)", fontsize=9)
    fig.tight_layout()
    return fig
