"""Long work off Blender's main thread: a function run in a worker thread that reports progress
and checks for cancellation, polled by a modal operator's timer. No `bpy`: the work given to it
must not touch Blender data (export first, on the main thread; then render and compare here).
"""
from __future__ import annotations

import threading
from dataclasses import dataclass
from typing import Any, Callable, Optional


@dataclass(frozen=True)
class Progress:
    done: int      # steps finished
    total: int     # steps planned
    text: str      # the step running now

    @property
    def fraction(self) -> float:
        return self.done / self.total if self.total else 0.0


ProgressFn = Callable[[Progress], None]
Work = Callable[[ProgressFn, Callable[[], bool]], Any]


class BackgroundJob:
    """Runs `work(progress, cancelled)` in a daemon thread. The main thread reads `progress`,
    `finished`, `result` and `error`; `cancel()` makes `cancelled()` true for the work."""

    def __init__(self, work: Work) -> None:
        self._work = work
        self._cancel = threading.Event()
        self._lock = threading.Lock()
        self._progress = Progress(0, 0, "starting")
        self.result: Any = None
        self.error: Optional[BaseException] = None
        self._thread = threading.Thread(target=self._main, name="light-tree-ab", daemon=True)

    def start(self) -> "BackgroundJob":
        self._thread.start()
        return self

    def _report(self, progress: Progress) -> None:
        with self._lock:
            self._progress = progress

    def _main(self) -> None:
        try:
            self.result = self._work(self._report, self._cancel.is_set)
        except BaseException as e:  # handed to the main thread, which reports it
            self.error = e

    @property
    def progress(self) -> Progress:
        with self._lock:
            return self._progress

    @property
    def finished(self) -> bool:
        return self._thread.ident is not None and not self._thread.is_alive()

    @property
    def cancelling(self) -> bool:
        return self._cancel.is_set()

    def cancel(self) -> None:
        self._cancel.set()

    def join(self, timeout: Optional[float] = None) -> None:
        self._thread.join(timeout)
