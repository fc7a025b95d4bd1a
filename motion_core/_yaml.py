"""Reading YAML files with errors that name the file and line."""
from __future__ import annotations

from pathlib import Path

from .errors import MotionFormatError


def read_yaml(path, what: str):
    """Parsed YAML of ``path``; ``what`` names the file's role in error messages."""
    import yaml

    path = Path(path)
    try:
        return yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise MotionFormatError(f"cannot read {what}: {exc.strerror}", path) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        raise MotionFormatError(f"not valid YAML: {getattr(exc, 'problem', exc)}", path,
                                None if mark is None else mark.line + 1) from None
