"""The acting maths of `policies/videoglue/acting.py` without a model: the argmax candidate per row, uniform temporal
ensembling against its closed form and against LeRobot's ACT ensembler (an independent implementation; with its
coefficient at 0 its weights exp(-0 * i) are uniform, the same weighting as ours), per-row resets, and open-loop
chunk queues."""

import re

import pytest
import torch
from lerobot.policies.act.modeling_act import ACTTemporalEnsembler

from lerobot_videoglue.policies.videoglue.acting import ChunkEnsembler, ChunkQueue, select_candidates

CPU = torch.device("cpu")
META = torch.device("meta")  # a device other than the CPU's (shapes and devices only), standing in for a GPU


def ensembled_closed_form(chunks: list[torch.Tensor], resets: dict[int, torch.Tensor]) -> list[torch.Tensor]:
    """Uniform temporal ensembling written out: the action of row b at step t is the plain mean of chunk_s[b, t - s]
    over every step s in max(t - C + 1, last reset of row b) .. t. chunks: T tensors (B, C, A); resets: step ->
    (B,) bool rows reset just before that step. Returns T tensors (B, A)."""
    b, c, _ = chunks[0].shape
    start = [0] * b
    actions = []
    for t, chunk in enumerate(chunks):
        for row in range(b):
            if t in resets and resets[t][row]:
                start[row] = t
        actions.append(torch.stack([
            torch.stack([chunks[s][row, t - s] for s in range(max(t - c + 1, start[row]), t + 1)]).mean(0)
            for row in range(b)
        ]))
    return actions


def random_chunks(steps: int, b: int = 3, c: int = 4, a: int = 3, dtype: torch.dtype = torch.float64) -> list:
    generator = torch.Generator().manual_seed(0)
    return [torch.randn(b, c, a, generator=generator, dtype=dtype) for _ in range(steps)]


def test_select_candidates_takes_each_rows_argmax_for_more_rows_than_candidates():
    candidates = torch.arange(4 * 3 * 2, dtype=torch.float64).view(4, 3, 2)  # B=4 rows, K=3 candidates
    scores = torch.tensor([[0.1, 0.9, -1.0], [2.0, 0.0, 1.0], [0.0, 0.0, 3.0], [-5.0, -1.0, -2.0]])
    chosen, index = select_candidates(candidates, scores)
    assert index.dtype == torch.long and index.tolist() == [1, 0, 2, 1]
    assert torch.equal(chosen, torch.stack([candidates[i, k] for i, k in enumerate([1, 0, 2, 1])]))


def test_select_candidates_without_scores_takes_the_first_of_every_row():
    candidates = torch.randn(5, 2, 3, 4)
    chosen, index = select_candidates(candidates, None)
    assert index.dtype == torch.long and index.tolist() == [0] * 5
    assert torch.equal(chosen, candidates[:, 0])


def test_select_candidates_refuses_scores_of_another_shape_and_names_both():
    candidates = torch.zeros(2, 3, 5)
    with pytest.raises(ValueError, match="^" + re.escape("scores (2, 4) must be (B, K) = (2, 3)") + "$"):
        select_candidates(candidates, torch.zeros(2, 4))
    with pytest.raises(ValueError, match="^" + re.escape("scores (2, 3, 5) must be (B, K) = (2, 3)") + "$"):
        select_candidates(candidates, torch.zeros(2, 3, 5))


def test_ensembled_action_is_the_mean_of_every_overlapping_chunks_prediction():
    chunks = random_chunks(9)
    ensembler = ChunkEnsembler()
    actions = [ensembler.step(chunk) for chunk in chunks]
    for got, expected in zip(actions, ensembled_closed_form(chunks, {}), strict=True):
        assert got.shape == (3, 3) and got.dtype == torch.float64
        torch.testing.assert_close(got, expected, rtol=0, atol=1e-12)


def test_ensembling_matches_lerobots_act_ensembler_with_uniform_weights():
    chunks = random_chunks(11, b=2, c=5, a=4)
    ours, act = ChunkEnsembler(), ACTTemporalEnsembler(temporal_ensemble_coeff=0.0, chunk_size=5)
    for chunk in chunks:
        torch.testing.assert_close(ours.step(chunk), act.update(chunk.clone()), rtol=0, atol=1e-12)


def test_a_row_reset_forgets_only_that_rows_predictions():
    chunks = random_chunks(10)
    resets = {3: torch.tensor([False, True, False]), 6: torch.tensor([True, False, True])}
    ensembler = ChunkEnsembler()
    actions = []
    for t, chunk in enumerate(chunks):
        if t in resets:
            ensembler.reset(resets[t])
        actions.append(ensembler.step(chunk))
    for got, expected in zip(actions, ensembled_closed_form(chunks, resets), strict=True):
        torch.testing.assert_close(got, expected, rtol=0, atol=1e-12)


def test_a_full_reset_starts_over_and_a_row_reset_before_any_step_is_harmless():
    chunks = random_chunks(6)
    ensembler = ChunkEnsembler()
    assert ensembler.sums is None and ensembler.counts is None
    ensembler.reset(torch.tensor([True, False, True]))  # nothing predicted yet
    for chunk in chunks[:4]:
        ensembler.step(chunk)
    ensembler.reset()
    assert ensembler.sums is None and ensembler.counts is None
    fresh = ChunkEnsembler()
    for chunk in chunks[4:]:
        torch.testing.assert_close(ensembler.step(chunk), fresh.step(chunk), rtol=0, atol=0)


def test_a_new_batch_size_starts_the_ensemble_over():
    ensembler = ChunkEnsembler()
    for chunk in random_chunks(3, b=3):
        ensembler.step(chunk)
    chunks = random_chunks(4, b=2)
    for got, expected in zip([ensembler.step(c) for c in chunks], ensembled_closed_form(chunks, {}), strict=True):
        torch.testing.assert_close(got, expected, rtol=0, atol=1e-12)


def test_the_ensembled_action_keeps_the_chunks_dtype():
    chunks = random_chunks(3, dtype=torch.bfloat16)
    ensembler = ChunkEnsembler()
    assert all(ensembler.step(chunk).dtype == torch.bfloat16 for chunk in chunks)
    assert ensembler.counts.dtype == torch.bfloat16


def run_queue(queue: ChunkQueue, steps: int, chunk_size: int, batch: int, resets: dict[int, torch.Tensor]) -> tuple:
    """Drives a queue as the policy does; chunk n (N, C, A=2) holds 100 n + 10 * (its row among the new ones) + i at
    entry i. Returns the (B, A) actions and the (B,) rows asked for a chunk, per step."""
    actions, asked, made = [], [], 0
    for t in range(steps):
        if t in resets:
            queue.reset(resets[t])
        rows = queue.rows_needing_chunk(batch, chunk_size, CPU)
        new = None
        if rows.any():
            n = int(rows.sum())
            new = (100.0 * made + 10.0 * torch.arange(n).view(n, 1, 1) + torch.arange(chunk_size).view(1, -1, 1)
                   ).expand(n, chunk_size, 2).to(torch.float64)
            made += 1
        actions.append(queue.step(new, rows))
        asked.append(rows.tolist())
    return actions, asked


def test_open_loop_queue_runs_each_rows_chunk_to_the_end_then_asks_again():
    actions, asked = run_queue(ChunkQueue(), steps=7, chunk_size=3, batch=2, resets={})
    assert asked == [[True, True], [False, False], [False, False]] * 2 + [[True, True]]
    assert [a[:, 0].tolist() for a in actions] == [[0, 10], [1, 11], [2, 12], [100, 110], [101, 111], [102, 112],
                                                   [200, 210]]
    assert all(a.shape == (2, 2) and a.dtype == torch.float64 for a in actions)


def test_a_reset_row_gets_a_fresh_chunk_while_the_others_run_on():
    resets = {1: torch.tensor([False, True, False])}
    actions, asked = run_queue(ChunkQueue(), steps=5, chunk_size=4, batch=3, resets=resets)
    assert asked == [[True, True, True], [False, True, False], [False, False, False], [False, False, False],
                     [True, False, True]]
    # row 1 restarts at step 1 with chunk 1 (its only new row: 100 + i); rows 0 and 2 run chunk 0 to its end
    assert [a[:, 0].tolist() for a in actions] == [[0, 10, 20], [1, 100, 21], [2, 101, 22], [3, 102, 23],
                                                   [200, 103, 210]]


def test_a_full_reset_or_a_new_batch_size_asks_every_row_for_a_chunk():
    queue = ChunkQueue()
    assert queue.chunks is None and queue.position is None
    queue.reset(torch.tensor([True, False]))  # before any chunk: harmless
    run_queue(queue, steps=2, chunk_size=3, batch=2, resets={})
    queue.reset()
    assert queue.chunks is None and queue.position is None
    assert queue.rows_needing_chunk(2, 3, CPU).tolist() == [True, True]
    run_queue(queue, steps=2, chunk_size=3, batch=2, resets={})
    actions, asked = run_queue(queue, steps=2, chunk_size=3, batch=3, resets={})
    assert asked[0] == [True, True, True] and actions[0][:, 0].tolist() == [0, 10, 20]


def test_the_queued_action_keeps_the_chunks_dtype():
    queue = ChunkQueue()
    rows = queue.rows_needing_chunk(2, 3, CPU)
    assert queue.step(torch.zeros(2, 3, 4, dtype=torch.bfloat16), rows).dtype == torch.bfloat16


def test_choices_ensembles_and_queues_stay_on_the_inputs_device():
    candidates = torch.empty(2, 3, 4, device=META)
    for scores in (None, torch.empty(2, 3, device=META)):
        chosen, index = select_candidates(candidates, scores)
        assert chosen.device == index.device == META and chosen.shape == (2, 4)
    ensembler = ChunkEnsembler()
    assert ensembler.step(torch.empty(2, 3, 4, device=META)).device == META and ensembler.counts.device == META
    queue = ChunkQueue()
    rows = queue.rows_needing_chunk(2, 3, META)
    assert rows.device == META
    action = queue.step(torch.empty(2, 3, 4, device=META), rows)
    assert action.device == queue.chunks.device == queue.position.device == META and action.shape == (2, 4)
