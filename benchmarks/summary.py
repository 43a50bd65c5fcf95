"""The rows a benchmark reports to `python -m benchmarks`: each script takes
`--summary-json PATH` and writes its headline numbers there with `write_rows`."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from typing import Optional


@dataclass
class Row:
    """One headline number: what was measured, its value and unit, and the target."""

    benchmark: str
    metric: str
    value: float
    unit: str
    target: str            # e.g. "<= 1.5", ">= 1000"
    note: str = ""

    @property
    def met(self) -> Optional[bool]:
        """Whether the value meets the target (None without a target)."""
        if not self.target:
            return None
        op, _, bound = self.target.partition(" ")
        limit = float(bound)
        return self.value <= limit if op == "<=" else self.value >= limit


def write_rows(path: Optional[str], rows: list[Row]) -> None:
    """Write the rows for the runner (nothing without a path)."""
    if path:
        with open(path, "w", encoding="utf-8") as fh:
            json.dump([asdict(r) for r in rows], fh)


def read_rows(path: str) -> list[Row]:
    """The rows a benchmark wrote."""
    with open(path, encoding="utf-8") as fh:
        return [Row(**r) for r in json.load(fh)]
