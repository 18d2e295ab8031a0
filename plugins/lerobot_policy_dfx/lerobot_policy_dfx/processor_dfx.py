"""Pre/post-processors of dfx's LeRobot policies: LeRobot's defaults (rename, batch, device, normalize)."""

from __future__ import annotations

from lerobot.processor import make_default_pre_post_processors


def make_dfx_df_pre_post_processors(config, dataset_stats=None):
    return make_default_pre_post_processors(config, dataset_stats)


def make_dfx_fm_pre_post_processors(config, dataset_stats=None):
    return make_default_pre_post_processors(config, dataset_stats)
