import pytest
from small_demos import write_small_demos


@pytest.fixture(scope="session")
def small_demos_root(tmp_path_factory):
    """`small_demos.write_small_demos`'s dataset, written once."""
    return write_small_demos(tmp_path_factory.mktemp("fit") / "demos")
