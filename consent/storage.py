"""Files that must survive crashes: appended lines are flushed and fsync'ed before the
call returns; whole-file rewrites go to a temporary file that replaces the old one
atomically (``os.replace``), so a reader sees the old or the new file, never half."""
from __future__ import annotations

import json
import os
from pathlib import Path


def append_line(path, line: str) -> None:
    """Append one line and make it durable (flush + fsync) before returning."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "a", encoding="utf-8", newline="\n") as fh:
        fh.write(line.rstrip("\n") + "\n")
        fh.flush()
        os.fsync(fh.fileno())


def replace_file(path, data: bytes | str, *, mode: int | None = None) -> None:
    """Write ``data`` to ``path`` through a fsync'ed temporary file and an atomic rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    raw = data.encode("utf-8") if isinstance(data, str) else data
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600 if mode is None else mode)
    try:
        os.write(fd, raw)
        os.fsync(fd)
    finally:
        os.close(fd)
    os.replace(tmp, path)


def complete_lines(text: str) -> str:
    """``text`` without a torn (unterminated) last line: a crash mid-write leaves at most
    that, and it was never a confirmed record."""
    return text if text.endswith("\n") or not text else text[: text.rfind("\n") + 1]


def read_jsonl(path) -> list[dict]:
    """Records of a JSON-lines file; a torn last line (a crash mid-write) is skipped."""
    path = Path(path)
    if not path.exists():
        return []
    out = []
    lines = path.read_text(encoding="utf-8").split("\n")
    for k, line in enumerate(lines):
        if not line.strip():
            continue
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError:
            if k == len(lines) - 1:  # only the unterminated last line may be torn
                continue
            raise
    return out
