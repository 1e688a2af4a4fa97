"""What a `--policy.<part>.path` or `--<part>.path` names, said before LeRobot tries it as a Hub repo id (which
answers a missing local folder with "Repo id must use alphanumeric chars")."""

import re
from pathlib import Path

HUB_REPO_ID = re.compile(r"[A-Za-z0-9][\w.-]*/[\w.-]*[A-Za-z0-9_]")


def checkpoint_path_problem(path: str) -> str | None:
    """Why `path` is no checkpoint, in words ("no such folder", "a file, not a checkpoint folder", "a folder
    without config.json"); None for a folder with config.json, or a name shaped like a Hub repo id (`user/name`)
    that is not a local path."""
    local = Path(path).expanduser()
    if local.is_dir():
        return None if (local / "config.json").is_file() else "a folder without config.json, not a LeRobot checkpoint"
    if local.exists():
        return "a file, not a checkpoint folder"
    if HUB_REPO_ID.fullmatch(path) and not path.startswith((".", "~")):
        return None
    return "no such folder (and not a Hub repo id, user/name)"
