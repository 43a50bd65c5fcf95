"""What both HMI servers share: an asyncio server in a thread of its own, off the scan
loop, started and stopped from the run's thread."""

from __future__ import annotations

import asyncio
import threading
import time
from typing import Optional

from .exchange import Exchange


class ThreadedServer:
    """Runs the subclass's `_serve()` coroutine in its own thread and event loop.
    `_serve` calls `_listening()` once clients can connect, then serves until
    `self._stop` is set. `start()` returns once it listens (or raises its start-up
    error, e.g. a port in use); `stop()` ends it and waits for the thread."""

    thread_name = "hmi-server"

    def __init__(self, exchange: Exchange, host: str, port: int):
        self.exchange = exchange
        self.host, self.port = host, port
        self.error: Optional[BaseException] = None
        self.cpu_ns = 0          # CPU time of the server's thread, known once it stopped
        self._thread: Optional[threading.Thread] = None
        self._loop: Optional[asyncio.AbstractEventLoop] = None
        self._stop: Optional[asyncio.Event] = None
        self._ready = threading.Event()

    def start(self) -> None:
        """Start serving."""
        self._thread = threading.Thread(target=self._run, name=self.thread_name, daemon=True)
        self._thread.start()
        self._ready.wait(timeout=30)
        if self.error is not None:
            raise self.error

    def stop(self) -> None:
        """Stop serving and wait for the thread."""
        if self._loop is not None and self._stop is not None:
            self._loop.call_soon_threadsafe(self._stop.set)
        if self._thread is not None:
            self._thread.join(timeout=10)

    def _listening(self) -> None:
        self._ready.set()

    def _run(self) -> None:
        try:
            asyncio.run(self._main())
            self.cpu_ns = time.thread_time_ns()     # what serving cost, for the summary
        except BaseException as exc:     # reported to start(), or ends the thread quietly
            self.error = exc
            self._ready.set()

    async def _main(self) -> None:
        self._loop = asyncio.get_running_loop()
        self._stop = asyncio.Event()
        await self._serve()

    async def _serve(self) -> None:
        raise NotImplementedError
