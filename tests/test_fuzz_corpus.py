"""The seeded fuzz corpus (issue 27): 10 000 generated documents through ``shaftfem.load`` and
``shaftfem.check(fe=False)`` in this process, and 300 through the command line.

Document i is tests/fuzz.py's :func:`~fuzz.document` of ``random.Random(SEED * 1_000_003 + i)``
(one to four mutations of a seed; one in ten also broken as YAML text), so a failure is
reproduced from its seed and index alone, whatever the order or the workers. The property of
every document (fuzz.outcome): a valid result (a verdict, results that are valid JSON), or
InputError whose every problem is one line naming the file and a key path (or a file-level
problem); no other exception. The seed and the counts (valid, and rejected by the key path of
their first problem) are printed on the terminal (past pytest's capture).
"""

from __future__ import annotations

import collections
import json
import multiprocessing
import os
import random
import tempfile
import traceback
from pathlib import Path

import fuzz
import pytest
from helpers import run_cli

SEED = int(os.environ.get("SHAFTFEM_CORPUS_SEED", 27_2026))
N_DOCS = int(os.environ.get("SHAFTFEM_CORPUS_N", 10_000))
N_CLI = int(os.environ.get("SHAFTFEM_CORPUS_CLI", 300))
TEXT_SHARE = 0.1


def generated(i: int):
    """(document, files beside it, text mutation or None) of corpus document ``i``."""
    r = random.Random(SEED * 1_000_003 + i)
    doc, files = fuzz.document(r, min_mutations=1)
    text = (lambda t: fuzz.yaml_text_mutation(t, r)) if r.random() < TEXT_SHARE else None
    return doc, files, text


def _run_chunk(indices) -> tuple[collections.Counter, list]:
    from threadpoolctl import threadpool_limits

    tally, failures = collections.Counter(), []
    with tempfile.TemporaryDirectory(prefix="shaftfem-corpus-") as tmp, threadpool_limits(1):
        for i in indices:
            try:
                doc, files, text = generated(i)
                kind, key = fuzz.outcome(fuzz.write(Path(tmp) / str(i), doc, files, text))
                tally[("valid", key) if kind == "valid" else ("rejected", key)] += 1
            except Exception as e:  # noqa: BLE001 - every failure is collected and reported with its index
                failures.append((i, f"{type(e).__name__}: {e}", traceback.format_exc(limit=-3)))
    return tally, failures


@pytest.mark.slow
def test_a_seeded_corpus_of_10000_documents_gives_results_or_key_paths(capsys):
    """Two processes (the host's cores), each its share of the indices; 0 unexpected exceptions."""
    chunks = [range(k, N_DOCS, 2) for k in range(2)]
    with multiprocessing.get_context("fork").Pool(2) as pool:
        parts = pool.map(_run_chunk, chunks)
    tally = sum((t for t, _ in parts), collections.Counter())
    failures = [f for _, fs in parts for f in fs]
    valid = sum(v for (k, _), v in tally.items() if k == "valid")
    rejected = collections.Counter({key: v for (k, key), v in tally.items() if k == "rejected"})
    with capsys.disabled():
        print(
            f"\nfuzz corpus: seed {SEED}, {N_DOCS} documents: {valid} valid "
            f"({', '.join(f'{v} {k}' for (kk, k), v in sorted(tally.items()) if kk == 'valid')}), "
            f"{sum(rejected.values())} rejected, {len(failures)} unexpected exceptions; rejected by key path:"
        )
        top = rejected.most_common(30)
        rest = sum(rejected.values()) - sum(v for _, v in top)
        print(
            "  "
            + ", ".join(f"{key} {v}" for key, v in top)
            + (f", and {rest} at {len(rejected) - len(top)} other key paths" if rest else "")
        )
    assert sum(tally.values()) + len(failures) == N_DOCS
    assert not failures, "\n".join(f"document {i} (seed {SEED}): {msg}\n{tb}" for i, msg, tb in failures[:5])
    assert valid > 0.03 * N_DOCS and len(rejected) > 20  # the corpus reaches both outcomes, widely


@pytest.mark.slow
def test_300_corpus_documents_through_the_command_line(tmp_path, capsys):
    """The first N_CLI corpus documents through ``shaftfem check --no-fe --no-report``: exit 0 or
    1 with a results.json that lists its files, or exit 2 with one line per problem naming the
    file and nothing written; never a traceback or another exit status."""
    codes = collections.Counter()
    for i in range(N_CLI):
        doc, files, text = generated(i)
        case = fuzz.write(tmp_path / str(i), doc, files, text)
        out = tmp_path / str(i) / "out"
        try:
            rc = run_cli(["check", case, "--no-fe", "--no-report", "--quiet", "--out", out])
        except Exception as e:  # noqa: BLE001
            pytest.fail(f"document {i} (seed {SEED}): {type(e).__name__}: {e}")
        err = capsys.readouterr().err
        codes[rc] += 1
        assert rc in (0, 1, 2), (i, rc, err)
        assert "Traceback" not in err, (i, err)
        if rc == 2:
            lines = [ln for ln in err.splitlines() if ln.strip()]
            assert lines and all(
                ln.startswith(str(case.parent)) or "case.yaml" in ln or "geom.yaml" in ln for ln in lines
            ), (i, err)
            assert not (out / "results.json").exists()
        else:
            res = json.loads((out / "results.json").read_text())
            assert res["verdict"] == ("pass" if rc == 0 else "fail") and "run" in res
    with capsys.disabled():
        print(
            f"\nfuzz corpus through the CLI: seed {SEED}, {N_CLI} documents: exit codes {dict(sorted(codes.items()))}"
        )
    assert codes[2] and (codes[0] + codes[1])
