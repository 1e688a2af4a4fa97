"""The camera view a policy trained on, and the refusal to act on another one.

A policy that learnt from one camera pose fails quietly from another: LeRobot 0.6.1's own Meta-World env
(`--env.type=metaworld`) moves the corner2 camera (`cam_pos[2] = [0.75, 0.075, 0.7]`), while our env and demos keep
Meta-World's own corner2, so a checkpoint trained on our demos scores 0 % there with no warning. Datasets made by this
plugin record each camera's projection (`observation.camera_matrix.<cam>`, (3, 4), world -> pixels); at training the
policies keep it (read from the dataset, when it is the same in every frame) as `config.camera_view`, and when
acting they compare it with the env's `observation.camera_matrix.<cam>`. A view that differs, or an env that gives
no camera matrix, stops the evaluation at its first step with a message; `--policy.check_view=false` acts anyway.

Views are compared resolution-free: the projection of the same camera for a 1 x 1 image
(`camera.resize_camera_matrix`), with its depth row scaled to a unit viewing direction.
"""

from pathlib import Path
from typing import Any

import numpy as np
import pyarrow.parquet as pq

from lerobot_videoglue.camera import resize_camera_matrix
from lerobot_videoglue.keys import camera_keys

VIEW_TOLERANCE = 1e-3  # largest difference of two normalised views (a fraction of the image width or height)
LEROBOT_METAWORLD_NOTE = (
    "LeRobot's own `metaworld` env moves the corner2 camera (cam_pos [0.75, 0.075, 0.7]) and gives no camera matrix"
)


def normalized_view(matrix: np.ndarray, height: int, width: int) -> np.ndarray:
    """(3, 4) projection of a height x width image's camera -> the same camera's projection for a 1 x 1 image, its
    last row scaled so that its rotation part has unit norm (float64)."""
    unit = resize_camera_matrix(np.asarray(matrix, dtype=np.float64).reshape(3, 4), (height, width), (1, 1))
    return unit / np.linalg.norm(unit[2, :3])


def training_view(dataset_meta: Any, camera: str, height: int, width: int) -> list[list[float]] | None:
    """The normalised view of `camera` in a LeRobotDataset of height x width frames, read from the
    `observation.camera_matrix.<camera>` column of its data files (LeRobot's stats of a (3, 4) feature average over
    its rows, so they cannot give it); None when the dataset has no such column or the camera moves in it (two
    frames' views differ by more than `VIEW_TOLERANCE`)."""
    key = camera_keys(camera).camera_matrix
    if dataset_meta is None or key not in (getattr(dataset_meta, "features", None) or {}):
        return None
    views = []
    for path in sorted((Path(dataset_meta.root) / "data").rglob("*.parquet")):
        matrices = np.asarray(pq.read_table(path, columns=[key]).column(0).to_pylist(), np.float64).reshape(-1, 3, 4)
        views += [normalized_view(m, height, width) for m in np.unique(matrices, axis=0)]
    if not views or max(float(np.abs(v - views[0]).max()) for v in views) > VIEW_TOLERANCE:
        return None
    return views[0].round(9).tolist()


def check_view(expected: list[list[float]] | None, enabled: bool, batch: dict[str, Any], camera: str) -> None:
    """Refuse to act when the env's view of `camera` is not the training view `expected` (nothing to check when
    `expected` is None or `enabled` is False).

    Raises:
        ValueError: the batch has no `observation.camera_matrix.<camera>`, or one of its rows differs from `expected`
            by more than `VIEW_TOLERANCE`; the message says what to do.
    """
    if expected is None or not enabled:
        return
    keys = camera_keys(camera)
    if keys.camera_matrix not in batch:
        raise ValueError(
            f"this policy trained on one view of camera {camera!r} (its dataset recorded {keys.camera_matrix}), but "
            f"the env gives no {keys.camera_matrix}, so its view cannot be checked. {LEROBOT_METAWORLD_NOTE}. "
            f"Evaluate on --env.type=metaworld_rgbd --env.camera={camera}, or pass --policy.check_view=false to act "
            "without the check."
        )
    height, width = batch[keys.image].shape[-2:]
    matrices = batch[keys.camera_matrix].detach().cpu().double().numpy().reshape(-1, 3, 4)
    wanted = np.asarray(expected, dtype=np.float64)
    worst = max(float(np.abs(normalized_view(m, height, width) - wanted).max()) for m in matrices)
    if worst > VIEW_TOLERANCE:
        raise ValueError(
            f"the env's camera {camera!r} is not the one this policy trained on: its normalised projection differs "
            f"by {worst:.4f} (tolerance {VIEW_TOLERANCE}), so the policy would see a view it never saw. Evaluate on "
            f"the env the training data came from, or pass --policy.check_view=false to act anyway."
        )
