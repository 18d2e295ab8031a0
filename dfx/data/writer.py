"""Write episodes to a LeRobotDataset v3 with LeRobot's own writer, atomically.

The dataset is built in ``<root>.partial`` and renamed to ``root`` only after ``finalize()`` and
the manifest (``dfx_manifest.json``: the settings that produced it, counts, expert summary)
are written, so a killed run never leaves a half-written dataset under the final name.
"""

from __future__ import annotations

import json
import logging
import shutil
from collections.abc import Iterable
from pathlib import Path

import numpy as np

from dfx.episode import Episode

# dfx writes no videos and decodes any it reads with PyAV. Naming the backend keeps LeRobot from
# probing torchcodec, which prints a long warning traceback where FFmpeg's shared libraries are missing.
VIDEO_BACKEND = "pyav"

log = logging.getLogger(__name__)
MANIFEST = "dfx_manifest.json"
ENV_STATE = "observation.environment_state"


def partial_path(root: Path) -> Path:
    return root.with_name(root.name + ".partial")


def features(
    state_dim: int, action_dim: int, image_size: int | None = None, agent_state_dim: int | None = None
) -> dict:
    """The dataset's features; with ``agent_state_dim`` the state is stored as LeRobot splits it: the robot's
    first ``agent_state_dim`` entries as observation.state, the rest as observation.environment_state."""
    robot = agent_state_dim if agent_state_dim is not None else state_dim
    feats = {
        "observation.state": {"dtype": "float32", "shape": (robot,), "names": None},
        "action": {"dtype": "float32", "shape": (action_dim,), "names": None},
    }
    if robot < state_dim:
        feats[ENV_STATE] = {"dtype": "float32", "shape": (state_dim - robot,), "names": None}
    if image_size:
        feats["observation.image"] = {
            "dtype": "image",
            "shape": (image_size, image_size, 3),
            "names": ["height", "width", "channels"],
        }
    return feats


def write_dataset(root: Path, episodes: Iterable[Episode], *, fps: int, feats: dict, manifest: dict) -> Path:
    """Write ``episodes`` to ``root`` (which must not exist); ``manifest`` is completed and saved with it."""
    from datasets.utils.logging import disable_progress_bar
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    disable_progress_bar()  # `datasets` would print a "Map" bar per saved episode
    root = Path(root)
    tmp = partial_path(root)
    if tmp.exists():
        log.warning("removing %s, left incomplete by an interrupted run", tmp)
        shutil.rmtree(tmp)
    tmp.parent.mkdir(parents=True, exist_ok=True)
    ds = LeRobotDataset.create(f"local/{root.name}", fps=fps, features=feats, root=tmp, use_videos=False,
                               video_backend=VIDEO_BACKEND)
    n_episodes = n_frames = 0
    robot = feats["observation.state"]["shape"][0]
    for ep in episodes:
        for t in range(len(ep.actions)):
            state = np.asarray(ep.states[t], dtype=np.float32)
            frame = {
                "observation.state": state[:robot],
                "action": np.asarray(ep.actions[t], dtype=np.float32),
                "task": ep.instruction,
            }
            if ENV_STATE in feats:
                frame[ENV_STATE] = state[robot:]
            for key, frames in (ep.images or {}).items():
                frame[key] = frames[t]
            ds.add_frame(frame)
        ds.save_episode()
        n_episodes, n_frames = n_episodes + 1, n_frames + len(ep.actions)
    if n_episodes == 0:
        raise RuntimeError(f"no episode to write to {root}: every expert episode failed")
    ds.finalize()
    manifest = {**manifest, "episodes": n_episodes, "frames": n_frames}
    (tmp / MANIFEST).write_text(json.dumps(manifest, indent=2))
    tmp.rename(root)  # the dataset exists under its final name only when complete
    return root


def read_manifest(root: Path) -> dict | None:
    """The manifest of a dataset written by dfx, or None (missing folder, or not written by dfx)."""
    path = Path(root) / MANIFEST
    return json.loads(path.read_text()) if path.is_file() else None
