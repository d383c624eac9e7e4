"""Running hxtube from Python through its compiled kernel (the module ``hxtube._core``).

The same parser, checks and files as the command line: a config that ``hxtube run`` or
``hxtube sweep`` rejects raises :class:`ConfigError` (a ValueError) with the same message,
naming the offending key. The interpreter's lock is released while the kernel runs, so other
Python threads go on.
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
from collections.abc import Callable
from os import PathLike

from . import _core
from .reading import Run, read_points, read_run

ConfigError = _core.ConfigError


def _config(config) -> tuple[str, bool, str]:
    """(JSON text or file path, is it a file, folder relative paths resolve against)."""
    if isinstance(config, (str, PathLike)):
        path = os.fspath(config)
        return path, True, os.path.dirname(os.path.abspath(path))
    return json.dumps(config), False, os.getcwd()


def _sets(overrides: dict | None) -> list[str]:
    """{"/support/clearance_m": 2e-4} -> the command line's --set arguments."""
    return [f"{pointer}={json.dumps(value)}" for pointer, value in (overrides or {}).items()]


def run(config, out: str | PathLike | None = None, *, overrides: dict | None = None,
        max_steps: float = _core.default_max_steps, force: bool = False) -> Run:
    """Run one tube (a run config: a file path or a dict) as ``hxtube run`` does and return
    the run file read back (:func:`read_run`). Without ``out`` the file is temporary; an
    existing ``out`` is replaced only with ``force`` (as on the command line)."""
    text, is_file, _ = _config(config)
    if out is not None:
        _core.run(text, is_file, _sets(overrides), os.fspath(out), max_steps, force)
        return read_run(out)
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "run.h5")
        _core.run(text, is_file, _sets(overrides), path, max_steps, False)
        return read_run(path)


def _progress_bar(done: int, failed: int, total: int) -> None:
    """A one-line bar on stderr, rewritten in place."""
    width = 30
    filled = width * done // max(total, 1)
    sys.stderr.write(f"\rsweep [{'#' * filled}{'.' * (width - filled)}] {done}/{total} points, {failed} failed")
    if done == total:
        sys.stderr.write("\n")
    sys.stderr.flush()


def sweep(config, out: str | PathLike, *, overrides: dict | None = None, threads: int = 0,
          resume: bool = False, force: bool = False, max_steps: float = _core.default_max_steps,
          progress: bool | Callable[[int, int, int], None] = False):
    """Run a sweep (a sweep config: a file path or a dict) into ``out`` on this process's
    threads (``threads`` 0: OpenMP's default) as ``hxtube sweep`` does, and return its
    ``/points`` table (:func:`read_points`). ``resume`` and ``force`` as on the command line;
    the run summary (points, computed, failed, wall time) is in ``df.attrs["sweep"]``.

    ``progress``: True for a bar on stderr, or a callable ``f(done, failed, total)`` called
    about every 0.1 s and at the end (off by default). Ctrl-C (KeyboardInterrupt) stops the
    sweep within about a step of each point under way and is raised once the points done so far
    are in ``out``; ``resume=True`` then computes the rest. So does an exception from the
    callable."""
    text, is_file, base = _config(config)
    report = _progress_bar if progress is True else (progress or None)
    summary = json.loads(_core.sweep(text, is_file, base, _sets(overrides), os.fspath(out), threads, resume, force,
                                     max_steps, report))
    df = read_points(out)
    df.attrs["sweep"] = summary
    return df
