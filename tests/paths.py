"""Where tests find data: ``tests/data`` in the repo, ``shared/data`` beside the repo clone."""

from __future__ import annotations

import struct
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[1]
TEST_DATA = REPO_ROOT / "tests" / "data"


def shared_data(*parts: str) -> Path:
    """A path under ``../shared/data`` (CI lays shared/ beside the clone); fails loudly if absent."""
    path = REPO_ROOT.parent.joinpath("shared", "data", *parts)
    if not path.exists():
        raise FileNotFoundError(
            f"{path} is missing: tests expect the project's shared/ folder beside the repo clone"
        )
    return path


def natnet_data(name: str) -> Path:
    return shared_data("natnet", name)


def natnet_frames_udp() -> list[tuple[float, bytes]]:
    """(t_s, payload) of every record in frames.udp, parsed here independently of the code."""
    raw = natnet_data("frames.udp").read_bytes()
    records, pos = [], 0
    while pos < len(raw):
        t_s, n = struct.unpack_from("<dI", raw, pos)
        records.append((t_s, raw[pos + 12 : pos + 12 + n]))
        pos += 12 + n
    return records
