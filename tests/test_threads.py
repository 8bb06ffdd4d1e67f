"""fe.threads: chunks of numpy work on threads, results in the items' order (so sums over
them do not depend on the threads' timing)."""

from __future__ import annotations

import numpy as np

from shaftfem.fe.threads import in_order, run_all, workers


def test_results_come_back_in_order_and_equal_the_serial_run():
    rng = np.random.default_rng(0)
    A = rng.normal(size=(2000, 30, 30))
    chunks = range(0, 2000, 137)
    serial = [np.matmul(A[s : s + 137], A[s : s + 137]).sum() for s in chunks]
    assert run_all(lambda s: np.matmul(A[s : s + 137], A[s : s + 137]).sum(), chunks) == serial
    assert list(in_order(lambda s: s, chunks)) == list(chunks)
    assert 1 <= workers() <= 4


def test_disjoint_slices_written_by_threads_are_all_written():
    out = np.full(1000, -1.0)

    def fill(s):
        out[s : s + 64] = np.arange(s, min(s + 64, 1000))

    run_all(fill, range(0, 1000, 64))
    assert np.array_equal(out, np.arange(1000))
