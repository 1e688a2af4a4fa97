"""The camera frames of a training batch at the policy's observation offsets.

LeRobot decodes one list of offsets (`observation_delta_indices`) for every camera; a batch holds the camera as
(B, T, 3, H, W) in [0, 1] with `<camera>_is_pad` (B, T), True where the offset fell past the episode's end (the
frame is then a copy of the episode's last frame).
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import Tensor


class FrameWindow:
    """Frames (B, T, 3, H, W) of one camera at `offsets` (T frame offsets from the sampled frame), with
    is_pad (B, T) bool (None = no padding)."""

    def __init__(self, frames: Tensor, is_pad: Tensor | None, offsets: Sequence[int], key: str = "camera"):
        if frames.ndim != 5 or frames.shape[1] != len(offsets):
            raise ValueError(
                f"{key} must be (B, T={len(offsets)}, 3, H, W) with the policy's observation_delta_indices "
                f"{list(offsets)}, got {tuple(frames.shape)}; train through lerobot-train (it decodes those "
                "offsets), or build the batch with the same delta timestamps"
            )
        self.frames = frames
        b, t = frames.shape[:2]
        self.is_pad = torch.zeros(b, t, dtype=torch.bool, device=frames.device) if is_pad is None else is_pad.bool()
        self.offsets = list(offsets)
        self.key = key

    @property
    def batch_size(self) -> int:
        return self.frames.shape[0]

    def column(self, offset: int) -> int:
        if offset not in self.offsets:
            raise ValueError(f"offset {offset} is not among the decoded offsets {self.offsets} of {self.key}")
        return self.offsets.index(offset)

    def at(self, offset: int) -> Tensor:
        """(B, 3, H, W) frame `offset` steps ahead."""
        return self.frames[:, self.column(offset)]

    def span(self, offsets: Sequence[int]) -> Tensor:
        """(B, len(offsets), 3, H, W)."""
        return self.frames[:, [self.column(o) for o in offsets]]

    def padded(self, offset: int) -> Tensor:
        """(B,) bool, True where frame `offset` lies past the episode's end."""
        return self.is_pad[:, self.column(offset)]

    def at_episode_end(self) -> Tensor:
        """(B,) bool, True where every future offset is padding: the sampled frame is the episode's last."""
        future = [i for i, o in enumerate(self.offsets) if o > 0]
        if not future:
            return torch.zeros(self.batch_size, dtype=torch.bool, device=self.frames.device)
        return self.is_pad[:, future].all(dim=1)

    def random_among(self, offsets: Sequence[int], generator: torch.Generator | None = None) -> tuple[Tensor, Tensor]:
        """One frame per row, its offset drawn uniformly from `offsets` (all decoded): (B, 3, H, W) frames and
        (B,) long offsets."""
        columns = torch.tensor([self.column(o) for o in offsets])
        pick = columns[torch.randint(len(offsets), (self.batch_size,), generator=generator)]
        rows = torch.arange(self.batch_size, device=self.frames.device)
        return self.frames[rows, pick.to(self.frames.device)], torch.tensor(self.offsets)[pick]
