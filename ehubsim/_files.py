"""Reading the project's input files, with errors that name the file.

Text is UTF-8 (a byte-order mark is accepted, as spreadsheet programs write one); anything
else, a binary file included, is refused with the offending byte's offset. YAML may not use
anchors or aliases (a few lines of them expand to gigabytes) and is read up to a size limit.
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

import yaml

from .errors import InputError

MAX_TEXT_BYTES = 200 * 1024 * 1024  #: O-D and trips files; a layout of 10,000 hubs is ~3 MB
MAX_YAML_BYTES = 20 * 1024 * 1024


def read_text(path: str | Path, error: type[InputError], what: str, *,
              limit: int = MAX_TEXT_BYTES) -> str:
    """The text of a UTF-8 file; ``error`` naming the file if it is missing, too large, not
    text or not UTF-8."""
    path = Path(path)
    if not path.is_file():
        raise error(f"{what} file not found" if not path.exists() else f"{what} is not a file",
                    file=path, field="(path)", value=str(path))
    try:
        size = path.stat().st_size
        if size > limit:
            raise error(f"{what} file is larger than {limit // 2**20} MB", file=path,
                        field="(size)", value=size)
        data = path.read_bytes()
    except OSError as exc:
        raise error(f"cannot read {what} file: {exc.strerror or exc}", file=path,
                    field="(path)", value=str(path)) from None
    if b"\0" in data:
        raise error(f"{what} file is binary, not text", file=path, field="(contents)",
                    value=f"NUL byte at offset {data.index(0)}")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise error(f"{what} file is not UTF-8 text", file=path, field="(contents)",
                    value=f"byte 0x{data[exc.start]:02x} at offset {exc.start}") from None


def read_csv(path: str | Path, error: type[InputError], what: str) -> tuple[list[str], list]:
    """(header, rows as dicts) of a UTF-8 CSV file; column names are stripped."""
    text = read_text(path, error, what)
    try:
        reader = csv.DictReader(io.StringIO(text, newline=""))
        cols = [c.strip() for c in (reader.fieldnames or [])]
        reader.fieldnames = cols
        return cols, list(reader)
    except csv.Error as exc:
        raise error("not a valid CSV file", file=path, field="(contents)",
                    value=str(exc)) from None


def read_yaml(path: str | Path, error: type[InputError], what: str):
    """The parsed document of a YAML file; ``error`` if missing, not UTF-8, not YAML, with
    anchors or aliases, over the size limit, or empty."""
    path = Path(path)
    text = read_text(path, error, what, limit=MAX_YAML_BYTES)
    try:
        for token in yaml.scan(text):
            if isinstance(token, (yaml.AliasToken, yaml.AnchorToken)):
                mark = token.start_mark
                raise error("YAML anchors and aliases are not accepted; write the values out",
                            file=path, field=f"(line {mark.line + 1})",
                            value=("*" if isinstance(token, yaml.AliasToken) else "&")
                            + str(token.value))
        doc = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        raise error(f"not valid YAML: {getattr(exc, 'problem', None) or exc}", file=path,
                    field=f"(line {mark.line + 1})" if mark else "(contents)",
                    value=str(mark.line + 1) if mark else "") from None
    except RecursionError:
        raise error("YAML nested too deeply", file=path, field="(contents)",
                    value="depth") from None
    if doc is None:
        raise error(f"{what} file is empty", file=path, field="(contents)", value="")
    return doc


def input_file(value, base: Path, error: type[InputError], file, field) -> Path:
    """The absolute path of an input file named in ``file`` at ``field`` (relative to
    ``base``); ``error`` if it is no path or no file."""
    if not isinstance(value, str) or not value:
        raise error("must be a file path", file=file, field=field, value=value)
    p = (Path(base) / value).resolve()
    if not p.is_file():
        raise error("file not found", file=file, field=field, value=value)
    return p


def write_csv(path: str | Path, rows, cols=None) -> Path:
    """Rows (dicts) as a CSV with a header (``cols``, default the first row's keys); None is
    written empty; the folder is made; the file is replaced whole or not at all."""
    from .outputs import atomic

    path = Path(path)
    cols = list(cols if cols is not None else (rows[0] if rows else []))
    with atomic(path, newline="") as fh:
        w = csv.DictWriter(fh, cols)
        w.writeheader()
        for row in rows:
            w.writerow({k: ("" if v is None else v) for k, v in row.items()})
    return path
