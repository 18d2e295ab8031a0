"""Camera frames at the policy's size: one resize for training and evaluation, so a policy trained on a
dataset's frames (LeRobot's LIBERO datasets store 256 × 256) sees rendered frames resized the same way."""

from __future__ import annotations

import numpy as np
import torch

IMAGE = "observation.image"  # the camera feature dfx's image encoders read


def resize_frame(frame: np.ndarray, size: int) -> np.ndarray:
    """``(h, w, 3)`` uint8 → ``(size, size, 3)`` uint8 (area averaging: no aliasing when shrinking)."""
    import cv2

    if frame.shape[:2] == (size, size):
        return frame
    return cv2.resize(np.ascontiguousarray(frame), (size, size), interpolation=cv2.INTER_AREA)


def resize_item_frame(frame: torch.Tensor, size: int) -> torch.Tensor:
    """A LeRobotDataset item's frame, float ``(3, h, w)`` in [0, 1] (decoded from uint8), at ``size``."""
    if tuple(frame.shape[-2:]) == (size, size):
        return frame
    pixels = (frame.permute(1, 2, 0).numpy() * 255.0).round().astype(np.uint8)
    return torch.from_numpy(resize_frame(pixels, size)).permute(2, 0, 1).float() / 255.0
