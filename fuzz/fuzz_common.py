"""What every fuzz target shares: the finding type and a reader of numbers from the fuzzer's bytes."""
from __future__ import annotations

import math

import numpy as np


class FuzzFinding(AssertionError):
    """A result broke the fuzz invariant (a non-finite number, an impossible value)."""


class Reader:
    """Numbers and choices from the fuzzer's bytes (a small FuzzedDataProvider that works without atheris)."""

    def __init__(self, data: bytes):
        self.data, self.pos = data, 0

    def byte(self) -> int:
        if self.pos >= len(self.data):
            return 0
        self.pos += 1
        return self.data[self.pos - 1]

    def real(self, lo: float, hi: float) -> float:
        """A float in [lo, hi] from 2 bytes, or (1 in 16) an extreme value."""
        tag = self.byte()
        if tag % 16 == 0:
            return [0.0, -0.0, 1e-300, -1e-300, 1e300, -1e300, math.inf, math.nan, 5e-324][self.byte() % 9]
        u = (self.byte() * 256 + self.byte()) / 65535.0
        return lo + u * (hi - lo)

    def count(self, hi: int) -> int:
        return self.byte() % (hi + 1)

    def array(self, rows: int, cols: int, lo: float, hi: float) -> np.ndarray:
        return np.array([[self.real(lo, hi) for _ in range(cols)] for _ in range(rows)], dtype=float).reshape(rows, cols)
