"""Chunks of numpy work on every core, in threads.

numpy releases the GIL inside its large array operations (batched matmul, einsum, gathers,
elementwise arithmetic), so chunks of such work run in parallel in threads, sharing the
arrays they read and writing disjoint slices. Results come back in submission order, so a
sum over them is the same sum whatever the threads' timing.
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

MAX_THREADS = 4  # the hot loops are memory-bound beyond a few cores


def workers() -> int:
    """Threads to use: the cores, at most MAX_THREADS."""
    return min(MAX_THREADS, os.cpu_count() or 1)


def in_order(fn, items):
    """``fn(item)`` for every item on :func:`workers` threads; yields the results in the items'
    order (a generator: results are consumed as they come, not all held at once)."""
    with ThreadPoolExecutor(max_workers=workers()) as pool:
        yield from pool.map(fn, items)


def run_all(fn, items) -> list:
    """``fn(item)`` for every item on :func:`workers` threads; the results in the items' order."""
    return list(in_order(fn, items))
