"""The progress classifier's batch builder (fractions, derangements, fallbacks) and a classifier that learns
progress on toy episodes and ranks unseen ones."""

import torch

from lerobot_videoglue.models.progress_classifier import (
    POSITIVE,
    REVERSED,
    WRONG_INSTRUCTION,
    NegativeSamplingConfig,
    ProgressClassifier,
    ProgressClassifierConfig,
    assign_kinds,
    build_classifier_batch,
    classifier_loss,
    sample_partners,
)
from lerobot_videoglue.models.resnet import ResNetConfig
from lerobot_videoglue.models.text import HashedWordTextEncoder


def test_kinds_follow_the_paper_fractions_and_the_reference_split():
    kinds = assign_kinds(64, NegativeSamplingConfig(), torch.Generator().manual_seed(0))
    counts = torch.bincount(kinds, minlength=4).tolist()
    # 32 positives; negatives 40/40/20 of 32 = 12.8/12.8/6.4 -> largest remainders 13/13/6.
    assert counts == [32, 13, 13, 6]
    reference = NegativeSamplingConfig(positive_fraction=0.5, negative_fractions=(0.4, 0.4, 0.2))
    assert torch.bincount(assign_kinds(256, reference), minlength=4).tolist() == [128, 51, 51, 26]
    other = NegativeSamplingConfig(positive_fraction=0.25, negative_fractions=(1.0, 0.0, 0.0))
    assert torch.bincount(assign_kinds(8, other), minlength=4).tolist() == [2, 6, 0, 0]


def test_partners_never_share_the_key_and_are_missing_when_impossible():
    keys = torch.tensor([0, 0, 1, 1, 2, 0])
    for seed in range(20):
        partners = sample_partners(keys, torch.Generator().manual_seed(seed))
        assert (keys[partners] != keys).all()
    assert (sample_partners(torch.zeros(4, dtype=torch.long)) == -1).all()


def test_negatives_differ_from_their_positives():
    b = 48
    obs = torch.rand(b, 3, 8, 8)
    goal = torch.rand(b, 3, 8, 8)
    texts = torch.arange(b) % 3
    episodes = torch.arange(b) // 2  # two rows per episode
    generator = torch.Generator().manual_seed(1)
    batch = build_classifier_batch(obs, goal, texts, episodes, NegativeSamplingConfig(), generator)
    kinds = batch.kinds
    assert torch.bincount(kinds, minlength=4).tolist() == [24, 10, 9, 5]
    for i in range(b):
        if kinds[i] == POSITIVE:
            assert torch.equal(batch.obs[i], obs[i]) and torch.equal(batch.goal[i], goal[i])
            assert batch.text_index[i] == i
        elif kinds[i] == WRONG_INSTRUCTION:
            assert torch.equal(batch.goal[i], goal[i]) and texts[batch.text_index[i]] != texts[i]
        elif kinds[i] == REVERSED:
            assert torch.equal(batch.obs[i], goal[i]) and torch.equal(batch.goal[i], obs[i])
        else:
            source = [j for j in range(b) if torch.equal(goal[j], batch.goal[i])]
            assert source and episodes[source[0]] != episodes[i] and torch.equal(batch.obs[i], obs[i])
    assert torch.equal(batch.labels, (kinds == POSITIVE).float())


def test_negatives_without_a_partner_fall_back_to_reversed():
    one_task, one_episode = torch.zeros(16, dtype=torch.long), torch.zeros(16, dtype=torch.long)
    images = torch.rand(16, 3, 4, 4), torch.rand(16, 3, 4, 4)
    batch = build_classifier_batch(*images, one_task, torch.arange(16), NegativeSamplingConfig())
    assert torch.bincount(batch.kinds, minlength=4).tolist() == [8, 0, 6, 2]  # wrong instructions become reversed
    batch = build_classifier_batch(*images, one_task, one_episode, NegativeSamplingConfig())
    assert torch.bincount(batch.kinds, minlength=4).tolist() == [8, 0, 8, 0]


def test_weighted_bce_matches_the_closed_form():
    logits = torch.tensor([2.0, -1.0, 0.5])
    labels = torch.tensor([1.0, 0.0, 0.0])
    per_row = torch.log1p(torch.exp(-logits * (2 * labels - 1)))
    assert torch.allclose(classifier_loss(logits, labels), per_row.mean())
    assert torch.allclose(classifier_loss(logits, labels, torch.tensor([1.0, 0.0, 1.0])), (per_row[0] + per_row[2]) / 2)


SIZE, SQUARE = 32, 6
INSTRUCTIONS = ("push red", "slide green")
COLOURS = ((0.9, 0.2, 0.2), (0.2, 0.9, 0.2))


def toy_frame(xs: list[int], ys: list[int]) -> torch.Tensor:
    """A red and a green square at (xs[i], ys[i]) on a dark (3, 32, 32) background."""
    frame = torch.full((3, SIZE, SIZE), 0.1)
    for x, y, colour in zip(xs, ys, COLOURS, strict=True):
        frame[:, y:y + SQUARE, x:x + SQUARE] = torch.tensor(colour).view(3, 1, 1)
    return frame


def toy_transitions(n: int, starts: list[int], rows: tuple[list[int], list[int]], generator: torch.Generator):
    """n (s_t, s_{t+k}) pairs, k in 4..8, of episodes in which the instructed square slides right 1 px per step
    while the other stays; returns obs, goal, instruction ids and episode ids."""
    def pick(values):
        return values[int(torch.randint(len(values), (1,), generator=generator))]

    obs, goal, targets, episodes = [], [], [], []
    for _ in range(n):
        target = pick([0, 1])
        xs, ys = [pick(starts), pick(starts)], [pick(rows[0]), pick(rows[1])]
        t, k = pick(range(8)), pick(range(4, 9))
        before, after = list(xs), list(xs)
        before[target] += t
        after[target] += t + k
        obs.append(toy_frame(before, ys))
        goal.append(toy_frame(after, ys))
        targets.append(target)
        episodes.append(hash((target, *xs, *ys)))
    return torch.stack(obs), torch.stack(goal), torch.tensor(targets), torch.tensor(episodes)


def test_classifier_separates_progress_from_negatives_on_unseen_episodes():
    torch.manual_seed(0)
    generator = torch.Generator().manual_seed(0)
    encoder = HashedWordTextEncoder(dim=32)
    config = ProgressClassifierConfig(encoder=ResNetConfig(depth=18, base_width=8, norm_groups=4),
                                      mlp_dims=(32, 32), dropout=0.0)
    model = ProgressClassifier(config, encoder.dim)
    optimizer = torch.optim.Adam(model.parameters(), lr=1e-3)

    def tuples(n, starts, rows):
        obs, goal, targets, episodes = toy_transitions(n, starts, rows, generator)
        batch = build_classifier_batch(obs, goal, targets, episodes, NegativeSamplingConfig(), generator)
        return batch, encoder.encode([INSTRUCTIONS[int(targets[i])] for i in batch.text_index]).pooled

    for _ in range(200):
        batch, text = tuples(32, [1, 3, 5, 7], ([2, 4], [18, 20]))
        loss = classifier_loss(model(batch.obs, batch.goal, text), batch.labels)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
    model.eval()
    with torch.no_grad():  # start positions and rows never seen in training
        batch, text = tuples(256, [2, 4, 6, 8], ([3, 5], [19, 21]))
        logits = model(batch.obs, batch.goal, text)
    correct = (logits > 0).float() == batch.labels
    positive, negative = logits[batch.labels == 1], logits[batch.labels == 0]
    auc = (positive[:, None] > negative[None, :]).float().mean()
    assert correct.float().mean() > 0.8 and auc > 0.9, (correct.float().mean(), auc)
    for kind in (POSITIVE, WRONG_INSTRUCTION, REVERSED):  # wrong goals may look like progress in this toy world
        assert correct[batch.kinds == kind].float().mean() > 0.7, kind
