"""One output discipline for every command: what a command writes never damages what it reads.

- :class:`Outputs` collects a command's inputs and the files and folders it will write, and
  refuses (an :class:`OutputConflict`, exit 2, naming both paths) an output that is, or would
  be written over, one of its inputs, before any work starts. Paths are compared resolved
  (symbolic links followed), so a link or a ``..`` does not hide an input.
- :func:`atomic` and :func:`write_together` write through a temporary file in the same folder
  and a rename, so a killed command leaves the previous result whole; files that belong
  together are renamed one after the other only once all of them are written.
- :class:`FolderLock` is an exclusive lock on an output folder for a command's life (``flock``:
  the kernel releases it when the process dies, however it dies); a second command gets an
  :class:`OutputBusy` naming the holder.
"""

from __future__ import annotations

import contextlib
import datetime as dt
import fcntl
import json
import os
import socket
import sys
import tempfile
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path

from .errors import InputError

LOCK_NAME = ".ehubsim.lock"


class OutputConflict(InputError):
    """An output would be written over one of the command's inputs (or a folder that holds
    them would be replaced)."""


class OutputBusy(InputError):
    """Another ehubsim command holds the output folder."""


def _resolve(path) -> Path:
    return Path(os.path.abspath(str(path))).resolve()


class Outputs:
    """A command's inputs, and the files (``file``) and folders (``tree``: every file below it
    may be replaced) it writes; :meth:`check` refuses any overlap."""

    def __init__(self):
        self.inputs: list[tuple[Path, str]] = []
        self.files: list[tuple[Path, str]] = []
        self.trees: list[tuple[Path, str]] = []

    def input(self, path, what: str = "input") -> Outputs:
        """An input file, or a folder whose files are all inputs (a GBFS feed)."""
        if path is None:
            return self
        p = _resolve(path)
        if p.is_dir():
            with contextlib.suppress(OSError):
                for f in sorted(p.rglob("*")):
                    if f.is_file():
                        self.inputs.append((f.resolve(), what))
        self.inputs.append((p, what))
        return self

    def inputs_from(self, paths: Iterable, what: str = "input") -> Outputs:
        for p in paths:
            self.input(p, what)
        return self

    def file(self, path, field: str) -> Path:
        """An output file; refused at once if it is a folder."""
        p = _resolve(path)
        if p.is_dir():
            raise OutputConflict("is a folder; give a file name", field=field, value=str(path))
        self.files.append((p, field))
        return p

    def tree(self, path, field: str) -> Path:
        """An output folder whose contents the command may replace; refused if it is a file."""
        p = _resolve(path)
        if p.exists() and not p.is_dir():
            raise OutputConflict("is a file; give a folder", field=field, value=str(path))
        self.trees.append((p, field))
        return p

    def check(self) -> None:
        seen: dict[Path, str] = {}
        for out, field in self.files:
            if out in seen and seen[out] != field:
                raise OutputConflict(f"is the same file as {seen[out]}", field=field,
                                     value=str(out))
            seen[out] = field
        for inp, what in self.inputs:
            for out, field in self.files:
                if inp == out:
                    raise OutputConflict(f"would write over the {what} {inp}", field=field,
                                         value=str(out))
            for tree, field in self.trees:
                if inp == tree or tree in inp.parents:
                    raise OutputConflict(f"would replace files in {tree}, which holds the "
                                         f"{what} {inp}", field=field, value=str(tree))


def _mode_bits() -> int:
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


@contextlib.contextmanager
def atomic(path, mode: str = "w", *, newline: str | None = None):
    """A file handle whose contents replace ``path`` only when the block ends without an error
    (a temporary file in the same folder, synced, then renamed over it); the folder is made."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        text = "b" not in mode
        with os.fdopen(fd, mode, encoding="utf-8" if text else None,
                       newline=newline if text else None) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, _mode_bits())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def write_text(path, text: str) -> Path:
    with atomic(path) as fh:
        fh.write(text)
    return Path(path)


def write_together(writers: Mapping[Path, Callable[[Path], object]]) -> list[Path]:
    """Files that belong together: each ``writer(tmp_path)`` writes one to a temporary path;
    only once all are written are they renamed over the old ones (which stay whole if any
    writer fails or the process is killed before then)."""
    temps: dict[Path, str] = {}
    try:
        for path, writer in writers.items():
            path = Path(path)
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.",
                                       suffix=".tmp" + path.suffix)
            os.close(fd)
            temps[path] = tmp
            writer(Path(tmp))
            with open(tmp, "rb") as fh:
                os.fsync(fh.fileno())
            os.chmod(tmp, _mode_bits())
        for path, tmp in temps.items():
            os.replace(tmp, path)
    except BaseException:
        for tmp in temps.values():
            with contextlib.suppress(OSError):
                os.unlink(tmp)
        raise
    return list(temps)


class FolderLock:
    """An exclusive lock on ``folder`` (made if missing) for as long as it is held; the kernel
    drops it when the process ends. A second holder gets :class:`OutputBusy` naming the first
    (its command, process id and start time, kept in the lock file)."""

    def __init__(self, folder, command: str, *, field: str = "output", file=None,
                 error: type[InputError] = InputError):
        self.folder = Path(folder)
        self.command = command
        self.field = field
        self.file = file
        self.error = error
        self.fd: int | None = None

    def acquire(self) -> FolderLock:
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            fd = os.open(self.folder / LOCK_NAME, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        except OSError as exc:
            raise self.error(f"cannot write the output folder: {exc.strerror or exc}",
                             file=self.file, field=self.field, value=str(self.folder)) from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            try:
                holder = json.loads(os.pread(fd, 4096, 0) or b"{}")
            except ValueError:
                holder = {}
            os.close(fd)
            who = (f"{holder.get('command', 'another ehubsim command')} (pid "
                   f"{holder.get('pid', '?')} on {holder.get('host', '?')}, since "
                   f"{holder.get('since', '?')})")
            raise OutputBusy(f"the output folder is in use by {who}", file=self.file,
                             field=self.field, value=str(self.folder)) from None
        info = {"command": self.command, "pid": os.getpid(), "host": socket.gethostname(),
                "since": dt.datetime.now(dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
                "argv": sys.argv}
        with contextlib.suppress(OSError):
            os.ftruncate(fd, 0)
            os.pwrite(fd, (json.dumps(info) + "\n").encode(), 0)
        self.fd = fd
        return self

    def release(self) -> None:
        if self.fd is not None:
            with contextlib.suppress(OSError):
                fcntl.flock(self.fd, fcntl.LOCK_UN)
                os.close(self.fd)
            self.fd = None

    def __enter__(self) -> FolderLock:
        return self.acquire()

    def __exit__(self, *exc) -> None:
        self.release()
