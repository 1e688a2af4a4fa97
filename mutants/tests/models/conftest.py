"""The model tests run tiny tensors: one intra-op thread is faster for them, and it keeps them fast when other
processes share the CPU (OpenMP threads of tiny ops spin-wait badly under contention)."""

from collections.abc import Iterator

import pytest
import torch


@pytest.fixture(autouse=True, scope="module")
def single_thread() -> Iterator[None]:
    previous = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(previous)
