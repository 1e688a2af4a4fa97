"""Writing a checkpoint folder all at once: it is built in a hidden folder beside its destination and moved into
place only when complete (a crash leaves no half-written checkpoint), with the permissions a plain `mkdir` would
give it (a temporary folder is created private, mode 0700)."""

import os
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextmanager
def staged_folder(destination: Path) -> Iterator[Path]:
    """Yields the folder to write into; on a clean exit it gets mode 0o777 & ~umask and replaces `destination`
    (an existing one is removed first), on an error it is removed and `destination` is left as it was."""
    destination = Path(destination)
    destination.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{destination.name}.", dir=destination.parent))
    try:
        yield staging
        staging.chmod(0o777 & ~_umask())
        if destination.exists():
            shutil.rmtree(destination)
        os.replace(staging, destination)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
