"""Per-env acting state of the VideoGlue policies: subgoal timers, chunk ensembling and the choice among
candidates. Every tensor has one row per env of the batch; LeRobot steps all envs together and calls `reset()`
once per batch, so the rows decide on their own counters (a row can also be reset alone).
"""

from __future__ import annotations

import torch
from torch import Tensor


def select_candidates(candidates: Tensor, scores: Tensor | None) -> tuple[Tensor, Tensor]:
    """The best of K candidates per row: candidates (B, K, ...), scores (B, K) (None = take the first) ->
    (B, ...) chosen candidates and (B,) long indices (the argmax of each row's scores)."""
    b = candidates.shape[0]
    if scores is None:
        index = torch.zeros(b, dtype=torch.long, device=candidates.device)
    else:
        if scores.shape != candidates.shape[:2]:
            raise ValueError(f"scores {tuple(scores.shape)} must be (B, K) = {tuple(candidates.shape[:2])}")
        index = scores.argmax(dim=1)
    return candidates[torch.arange(b, device=candidates.device), index], index


class ChunkEnsembler:
    """Uniform temporal ensembling (SuSIE): a chunk (B, C, A) is predicted at every step; the action executed at
    step t is the plain mean of the predictions for t made at steps t - C + 1 .. t (fewer right after a reset).

    State: `sums` (B, C, A), the running sum of the predictions for steps t .. t + C - 1, and `counts` (B, C).
    """

    def __init__(self) -> None:
        self.sums: Tensor | None = None
        self.counts: Tensor | None = None

    def reset(self, rows: Tensor | None = None) -> None:
        """Forget the predictions of all rows, or of the rows where the (B,) bool mask `rows` is True."""
        if rows is None or self.sums is None:
            self.sums = self.counts = None
            return
        self.sums[rows] = 0
        self.counts[rows] = 0

    def step(self, chunk: Tensor) -> Tensor:
        """Add the chunk predicted now, (B, C, A), and return the (B, A) action for this step."""
        if self.sums is None or self.sums.shape != chunk.shape:
            self.sums = torch.zeros_like(chunk)
            self.counts = torch.zeros(chunk.shape[:2], dtype=chunk.dtype, device=chunk.device)
        self.sums = self.sums + chunk
        self.counts = self.counts + 1
        action = self.sums[:, 0] / self.counts[:, :1]
        self.sums = torch.cat([self.sums[:, 1:], torch.zeros_like(self.sums[:, :1])], dim=1)
        self.counts = torch.cat([self.counts[:, 1:], torch.zeros_like(self.counts[:, :1])], dim=1)
        return action


class ChunkQueue:
    """Open-loop execution of chunks: each row runs its chunk (B, C, A) to the end before asking for a new one."""

    def __init__(self) -> None:
        self.chunks: Tensor | None = None
        self.position: Tensor | None = None

    def reset(self, rows: Tensor | None = None) -> None:
        if rows is None or self.position is None:
            self.chunks = self.position = None
            return
        self.position[rows] = 0

    def rows_needing_chunk(self, batch_size: int, chunk_size: int, device: torch.device) -> Tensor:
        """(B,) bool: the rows whose chunk is used up (all rows after a reset)."""
        if self.position is None or self.position.shape[0] != batch_size:
            self.position = torch.zeros(batch_size, dtype=torch.long, device=device)
            self.chunks = None
        return self.position % chunk_size == 0

    def step(self, new_chunks: Tensor | None, rows: Tensor) -> Tensor:
        """Store new_chunks (N, C, A) for the N rows where `rows` is True, then pop one (B, A) action per row."""
        if new_chunks is not None:
            if self.chunks is None:
                self.chunks = torch.zeros(rows.shape[0], *new_chunks.shape[1:], dtype=new_chunks.dtype,
                                          device=new_chunks.device)
            self.chunks[rows] = new_chunks
            self.position[rows] = 0
        b = rows.shape[0]
        action = self.chunks[torch.arange(b, device=rows.device), self.position % self.chunks.shape[1]]
        self.position = self.position + 1
        return action
