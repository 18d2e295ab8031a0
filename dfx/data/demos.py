"""Demonstration datasets named by their settings: generated once, reused, never half-written.

``ensure_demos(task_cfg, data_dir)`` returns the dataset for a task config, generating it if it
is missing. The default root is ``<data_dir>/<suite>-<expert>-<N>ep-<hash of the settings>``, so
changed settings get another dataset; an explicit ``root`` holding other settings fails clearly.
"""

from __future__ import annotations

import hashlib
import json
import logging
import time
from pathlib import Path

from omegaconf import DictConfig, OmegaConf

from dfx.data.synthetic import synthetic_episodes
from dfx.data.writer import features, partial_path, read_manifest, write_dataset
from dfx.envs.adapter import adapter
from dfx.errors import ConfigError, DfxError
from dfx.locks import path_lock

log = logging.getLogger(__name__)
# Bump when a generator changes what it writes for the same settings (old datasets are then not reused).
SYNTHETIC_VERSION = 1  # a simulator's own version is its adapter's generator_version
STYLE_VERSION = {"mixed": 2}  # bump when an expert style's defaults change (only its datasets are renamed)


class DatasetSettingsError(DfxError, ValueError):
    """A dataset root that holds data generated with other settings (or not by dfx)."""


def _checked_count(n) -> int:
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ConfigError(f"episodes_per_task={n!r} must be an integer >= 1 (demonstrations generated per task)")
    return n


def demo_settings(task_cfg: DictConfig, episodes_per_task: int | None = None, expert: str | None = None) -> dict:
    """Everything that determines the generated data (and so the dataset's name)."""
    t = OmegaConf.to_container(task_cfg, resolve=True) if isinstance(task_cfg, DictConfig) else dict(task_cfg)
    env = t.get("env") or "synthetic"
    settings = {
        "suite": t["name"],
        "env": env,
        "generator_version": SYNTHETIC_VERSION if env == "synthetic" else adapter(env).generator_version,
        "tasks": list(t["tasks"]),
        "expert": expert or t["expert"],
        "episodes_per_task": _checked_count(t["episodes_per_task"] if episodes_per_task is None else episodes_per_task),
        "max_episode_steps": t["max_episode_steps"],
        "fps": t["fps"],
        "state_dim": t["state_dim"],
        "action_dim": t["action_dim"],
    }
    if env != "synthetic" and adapter(env).stores_environment_state:
        settings["agent_state_dim"] = t["agent_state_dim"]  # stored apart: observation.environment_state
    if settings["expert"] in STYLE_VERSION:
        settings["style_version"] = STYLE_VERSION[settings["expert"]]
    for optional in ("image_size", "camera", "expert_options", "env_options"):
        if t.get(optional) is not None:
            settings[optional] = t[optional]
    if env != "synthetic" and settings.get("image_size") is not None:  # frames drawn otherwise: another dataset
        settings["render_version"] = adapter(env).render_version
    return settings


def settings_hash(settings: dict) -> str:
    return hashlib.sha1(json.dumps(settings, sort_keys=True).encode()).hexdigest()[:8]


def default_root(data_dir: str | Path, settings: dict) -> Path:
    name = f"{settings['suite']}-{settings['expert']}-{settings['episodes_per_task']}ep-{settings_hash(settings)}"
    return Path(data_dir) / name


class DatasetCorruptError(DfxError):
    """A dataset whose files cannot be read (truncated parquet, missing metadata)."""


def check_dataset_files(root: str | Path) -> None:
    """Every parquet file of ``root`` opens and the row count matches its metadata, or a clear error.

    Reads only the files' footers (cheap): a truncated or half-copied file fails here, naming it,
    instead of deep inside training.
    """
    import pyarrow.parquet as pq

    root = Path(root)
    how = (
        "Nothing was deleted: delete that folder and generate it again "
        f"(`python -m dfx.generate ... root={root}`, or leave data.root unset), or copy it again."
    )
    info_path = root / "meta" / "info.json"
    try:
        info = json.loads(info_path.read_text())
    except (OSError, ValueError) as err:
        raise DatasetCorruptError(f"dataset {root} is damaged: {info_path} cannot be read ({err}). {how}") from err
    files = sorted((root / "data").rglob("*.parquet"))
    if not files:
        raise DatasetCorruptError(f"dataset {root} is damaged: no parquet files under {root / 'data'}. {how}")
    rows = 0
    for path in files:
        try:
            rows += pq.ParquetFile(path).metadata.num_rows
        except Exception as err:  # noqa: BLE001 - any failure to open means the same thing here
            raise DatasetCorruptError(
                f"dataset {root} is damaged: {path.relative_to(root)} cannot be read "
                f"({type(err).__name__}: {err}). {how}"
            ) from err
    if info.get("total_frames") is not None and rows != info["total_frames"]:
        raise DatasetCorruptError(
            f"dataset {root} is damaged: its parquet files hold {rows} frames, meta/info.json says "
            f"{info['total_frames']}. {how}"
        )


def _episodes(settings: dict, summary: dict):
    if settings["env"] != "synthetic":
        return adapter(settings["env"]).expert_episodes(settings, summary)

    return synthetic_episodes(settings, summary)


def _check_existing(root: Path, settings: dict) -> None:
    manifest = read_manifest(root)
    if manifest is None:
        raise DatasetSettingsError(
            f"{root} exists but was not written by dfx.generate (no dfx_manifest.json): "
            "pass another root=, or train on it directly with data.root=<dir>"
        )
    if manifest["settings"] != settings:
        diff = sorted(k for k in settings.keys() | manifest["settings"].keys()
                      if settings.get(k) != manifest["settings"].get(k))
        raise DatasetSettingsError(
            f"{root} holds a dataset generated with other settings (differs in: {', '.join(diff)}). "
            "Nothing was changed: leave root= unset (the default name follows the settings), "
            "pass another root=, or delete that folder to regenerate it."
        )


def ensure_demos(
    task_cfg: DictConfig,
    data_dir: str | Path,
    root: str | Path | None = None,
    episodes_per_task: int | None = None,
    expert: str | None = None,
) -> Path:
    """The dataset for these settings: reused if complete, (re)generated if missing or half-written.

    The root is locked while this runs: a second process asking for the same dataset waits for the
    first and then reuses what it wrote (it never deletes the first one's ``.partial`` folder).
    """
    settings = demo_settings(task_cfg, episodes_per_task, expert)
    root = Path(root) if root is not None else default_root(data_dir, settings)
    with path_lock(root.with_name(root.name + ".lock"), f"dataset {root}", wait=True):
        return _ensure_locked(root, settings)


def _ensure_locked(root: Path, settings: dict) -> Path:
    if root.exists():
        _check_existing(root, settings)
        check_dataset_files(root)
        log.info("reusing dataset %s", root)
        return root
    if partial_path(root).exists():
        log.warning("%s was left incomplete by a killed run: rebuilding it", partial_path(root))
    log.info("generating %s (%d episodes per task, expert=%s)", root, settings["episodes_per_task"], settings["expert"])
    start, summary = time.time(), {}
    feats = features(settings["state_dim"], settings["action_dim"], settings.get("image_size"),
                     settings.get("agent_state_dim"))
    manifest = {"settings": settings, "summary": summary}
    write_dataset(root, _episodes(settings, summary), fps=settings["fps"], feats=feats, manifest=manifest)
    log.info("wrote %s in %.0f s", root, time.time() - start)
    return root
