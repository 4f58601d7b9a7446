"""Reading the project's YAML files with errors that name the file."""

from __future__ import annotations

from pathlib import Path

import yaml

from .errors import InputError


def read_yaml(path: str | Path, error: type[InputError], what: str):
    """The parsed document of a YAML file; ``error`` if missing, not YAML, or empty."""
    path = Path(path)
    if not path.is_file():
        raise error(f"{what} file not found", file=path)
    try:
        doc = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise error(f"not valid YAML: {exc}", file=path) from exc
    if doc is None:
        raise error(f"{what} file is empty", file=path)
    return doc
