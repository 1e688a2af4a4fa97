"""The session's tiny VideoGlue dataset (see videoglue_fixtures.py)."""

from pathlib import Path

import pytest
from videoglue_fixtures import write_toy_dataset


@pytest.fixture(scope="session")
def toy_dataset(tmp_path_factory) -> tuple[str, Path]:
    return write_toy_dataset(tmp_path_factory.mktemp("videoglue_data") / "toy")
