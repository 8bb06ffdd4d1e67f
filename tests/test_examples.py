"""examples/paper_axles.py runs and says what `shaftfem check --no-fe` says of the paper's shafts."""

import runpy

from conftest import LOADCASES
from helpers import check_json


def test_paper_axles_example(tmp_path, capsys):
    main = runpy.run_path(str(LOADCASES.parent / "examples" / "paper_axles.py"))["main"]
    results = main(tmp_path)
    out = capsys.readouterr().out
    assert (tmp_path / "cvt_rear_axle_moments.png").stat().st_size > 10_000
    for stem, r in results.items():
        _, cli = check_json(LOADCASES / f"{stem}.yaml", tmp_path / stem)
        assert r.verdict == cli["verdict"] and f"{r.model.name}" in out
        assert f"fatigue FOS {cli['fatigue']['fos']:5.3f}" in out.split(r.model.name)[1].splitlines()[0]
