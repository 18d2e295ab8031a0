"""Figures a researcher looks at: predicted vs demonstrated end-effector paths of action chunks, on a few
demonstrated chunks of the checkpoint's own dataset."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")  # headless: figures go to files and TensorBoard
import logging  # noqa: E402
from pathlib import Path  # noqa: E402

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import torch  # noqa: E402

from dfx.data.datasets import joined_state, open_dataset  # noqa: E402
from dfx.data.demos import default_root, demo_settings  # noqa: E402
from dfx.data.root import hub_dataset  # noqa: E402
from dfx.errors import ConfigError  # noqa: E402

log = logging.getLogger("dfx.evaluate")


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


def demo_chunks(cfg, n: int = 6, seed: int = 0):
    """A few demonstration chunks (states, actions, instructions) of the checkpoint's dataset, or None."""
    if cfg.data.get("repo_id"):  # the hub dataset it trained on, in LeRobot's cache since then
        try:
            root = hub_dataset(str(cfg.data.repo_id))
        except ConfigError as err:  # the figure is an extra: never a reason to fail an evaluation
            log.info("skipping the chunk figure: %s", err)
            return None
    else:
        root = Path(cfg.data.root) if cfg.data.root else default_root(cfg.paths.data_dir, demo_settings(cfg.task))
    try:
        meta = open_dataset(root).meta
    except FileNotFoundError:
        log.info("no dataset at %s: skipping the chunk figure", root)
        return None
    ds = open_dataset(root, {"action": [i / meta.fps for i in range(cfg.data.horizon)]})
    items = []
    for i in np.random.default_rng(seed).permutation(len(ds)):  # whole chunks only (no padding)
        item = joined_state(ds[int(i)])
        if not item["action_is_pad"].any():
            items.append(item)
        if len(items) == n:
            break
    return (  # (n, S) and (n, H, D) even for 1-dim features (LeRobot returns those flat)
        torch.stack([it["observation.state"] for it in items]).reshape(len(items), -1),
        torch.stack([it["action"] for it in items]).reshape(len(items), cfg.data.horizon, -1),
        [it["task"] for it in items],
    )


def chunk_figure(policy, cfg, nfes: list[int]):
    """The checkpoint's chunks at each NFE against a few demonstrated ones (TensorBoard's eval/chunk_paths)."""
    if policy.image_keys:  # its chunks need their frames; the figure shows state-only policies
        return None
    chunks = demo_chunks(cfg)
    if chunks is None:
        return None
    state, actions, tasks = chunks
    preds = {}
    for n in nfes:
        g = torch.Generator().manual_seed(0)
        preds[f"{policy.method}@{n}"] = policy.predict_chunk(state, tasks, nfe=n, generator=g).numpy()
    return chunk_paths_figure(actions.numpy(), preds, titles=[t[:40] for t in tasks])
