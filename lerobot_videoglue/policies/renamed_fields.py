"""Config fields that were renamed, and the message that names the new spelling (both policies).

LeRobot's parser answers an unknown `--policy.<field>` with "unrecognized arguments", and a checkpoint's or train
config's JSON with an old key with a draccus decoding error. `renamed_flags_message` (called by
`lerobot_videoglue.plugin` before LeRobot parses its command line) looks at the flags, the `--config_path` JSON and
the `--policy.path` checkpoint's `config.json` of a command line whose policy is one of ours, and names every old
spelling with its new one. Each policy's configuration module declares its own `RENAMED_FIELDS` (old -> new).
"""

import json
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path


def renamed_fields_message(names: Iterable[str], renamed: Mapping[str, str], prefix: str = "--policy.") -> str | None:
    """A message naming the new spelling of every renamed field among `names` (None if there is none)."""
    old = [name for name in names if name in renamed]
    if not old:
        return None
    renames = ", ".join(f"{prefix}{name} -> {prefix}{renamed[name]}" for name in old)
    return f"renamed config fields: {renames}"


def _json_policy(path: Path, nested: bool) -> dict:
    """The policy dict of a train config (`nested`: under "policy") or of a checkpoint's config.json; {} if none."""
    try:
        content = json.loads(path.read_text())
    except (OSError, ValueError):
        return {}
    policy = content.get("policy", {}) if nested and isinstance(content, dict) else content
    return policy if isinstance(policy, dict) else {}


def renamed_flags_message(argv: Sequence[str], renamed_by_type: Mapping[str, Mapping[str, str]]) -> str | None:
    """For a `lerobot-train`/`lerobot-eval` command line whose policy type starts with a key of `renamed_by_type`
    (from `--policy.type`, the `--config_path` JSON or the `--policy.path` checkpoint's config.json): the message
    naming every renamed field it uses, as flags or JSON keys (None if none)."""
    flags = dict(arg.removeprefix("--").split("=", 1) for arg in argv if arg.startswith("--") and "=" in arg)
    sources: list[tuple[str, list[str]]] = [("", [key.removeprefix("policy.") for key in flags
                                                  if key.startswith("policy.")])]
    policy_type = flags.get("policy.type", "")
    for flag, relative, nested in (("config_path", "", True), ("policy.path", "config.json", False)):
        path = Path(flags.get(flag, "")) / relative
        if flag in flags and path.is_file():
            policy = _json_policy(path, nested)
            policy_type = policy_type or str(policy.get("type", ""))
            sources.append((f" (in {path}: edit its keys)", list(policy)))
    for prefix, renamed in renamed_by_type.items():
        if policy_type.startswith(prefix):
            message = renamed_fields_message(dict.fromkeys(n for _, names in sources for n in names), renamed)
            files = "".join(where for where, names in sources if where and any(n in renamed for n in names))
            return None if message is None else message + files
    return None
