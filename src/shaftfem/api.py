"""The Python API: load a load-case file, check it, write its report.

>>> import shaftfem
>>> model = shaftfem.load("loadcases/jackshaft.yaml")
>>> result = shaftfem.check(model, fe=False)
>>> result.verdict in ("pass", "fail")
True
"""
from __future__ import annotations

from pathlib import Path

import shaftfem.assess.pipeline as pipeline
import shaftfem.io.results as results
from shaftfem.io.loadcase import load_model
from shaftfem.io.results import Result
from shaftfem.model import Model


def load(path) -> Model:
    """Read and validate a load-case file.

    Parameters
    ----------
    path : str or path-like
        The load-case YAML (its shaft may be a separate geometry file).

    Returns
    -------
    Model
        The validated model, SI units.

    Raises
    ------
    InputError
        With one ``file: key.path: message`` line per problem, as the command line prints them.

    Examples
    --------
    >>> load("loadcases/cvt_rear_axle.yaml").shaft.segments[0].od
    0.032
    """
    return load_model(path)


def check(model, fe: bool = True, mesh: str = "default", progress=None, on_stage=None) -> Result:
    """Run every check of a model: statics, closed form, keys, (3D FE), fatigue, verdict.

    Parameters
    ----------
    model : Model or str or path-like
        A validated model, or the path of a load-case file (then :func:`load` first).
    fe : bool
        Run the 3D finite-element stage (as ``shaftfem check`` does; False = ``--no-fe``).
    mesh : {"coarse", "default", "fine", "converged"}
        Mesh density preset of the 3D stage. "converged" solves the default mesh and two meshes
        refined at the fillets and reports each keyseat's peak and the fatigue FOS extrapolated
        with an error bar (``mesh.convergence`` in the results); the finest level's results are
        the check's.
    progress : callable, optional
        Called with one-line progress messages.
    on_stage : callable, optional
        ``on_stage(name, result)``, called with the Result so far when a stage is done:
        "fe" once the FE field and its cross-check are final (before fatigue); e.g. to start
        :func:`start_figures`. It must not modify the result.

    Returns
    -------
    Result
        ``verdict`` ('pass' | 'fail'), ``checks``, the typed stage outputs, ``to_dict()``.

    Examples
    --------
    >>> r = check("loadcases/manual_rear_axle.yaml", fe=False)
    >>> [c.name for c in r.checks][:2]
    ['static', 'key sprocket keys']
    """
    if not isinstance(model, Model):
        model = load(model)
    if mesh not in ("coarse", "default", "fine", "converged"):
        raise ValueError(f"mesh: {mesh!r} is not one of coarse, default, fine, converged")
    hook = None if on_stage is None else (lambda name, a: on_stage(name, Result.of(a)))
    return Result.of(pipeline.run(model, fe=fe, mesh=mesh, progress=progress, on_stage=hook))


def start_figures(result: Result, *, png: bool = False):
    """Start drawing, beside this process, the report figures that ``result`` already fixes:
    the shaft, the closed-form stress plots and, with FE, the FE contours (not the ones that
    show fatigue or duty results). Give the returned job to :func:`report` (``early=``); it is
    meant for ``check``'s ``on_stage`` "fe", so that the figures are drawn while the fatigue
    stage runs (as ``shaftfem check`` does).

    Parameters
    ----------
    result : Result
        A Result at the "fe" stage of :func:`check` or later.
    png : bool
        Also the 300 dpi PNGs (must match :func:`report`'s ``png`` for the job to be used).

    Returns
    -------
    reporting.early.EarlyFigures
        The job; :func:`report` waits for it and moves its figures into ``plots/``.

    Examples
    --------
    >>> import tempfile
    >>> r = check("loadcases/jackshaft.yaml", fe=False)
    >>> job = start_figures(r)
    >>> files = report(r, tempfile.mkdtemp(), early=job)
    >>> (files["report"].parent / "plots" / "shaft.pdf").is_file()
    True
    """
    from shaftfem.reporting.early import EarlyFigures   # not matplotlib: the job imports it

    return EarlyFigures(result, png=png)


def report(result: Result, out_dir, *, pdf: bool = True, plots: bool = True, fields: bool = True,
           png: bool = False, stl: bool = True, early=None) -> dict:
    """Write a result's files into ``out_dir``.

    Parameters
    ----------
    result : Result
        From :func:`check`.
    out_dir : str or path-like
        Created if missing.
    pdf, plots : bool
        The PDF report, and every figure as a PDF under ``plots/``.
    png : bool
        Every figure also as a 300 dpi PNG under ``plots/`` (off by default: the PNGs take as
        long as the PDFs and the report pages together).
    fields : bool
        With FE: ``stress.vtu`` (ParaView) and ``shaft.stl``.
    stl : bool
        With ``fields``: also ``shaft.stl`` (False: the caller writes it, as ``shaftfem check``
        does while the FE runs).
    early : reporting.early.EarlyFigures, optional
        From :func:`start_figures` on this result: its figures are taken instead of drawn again
        (waited for; without ``pdf`` it is waited for and its figures dropped).

    Returns
    -------
    dict
        kind -> path of every file written (also kept in ``result.files``).

    Examples
    --------
    >>> import tempfile
    >>> r = check("loadcases/jackshaft.yaml", fe=False)
    >>> sorted(report(r, tempfile.mkdtemp(), pdf=False))
    ['results']
    """
    # the writers (matplotlib, meshio, trimesh: 0.8 s of imports) only when files are written
    from shaftfem.io.stl import write_stl
    from shaftfem.io.vtu import write_vtu
    from shaftfem.reporting.pdf import write_report

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    side, local = [], []
    if fields and result.fe_field is not None:
        extra = getattr(result.fatigue, "node_fields", None) or None
        side.append(lambda: write_vtu(out / "stress.vtu", result.model, result.fe_field, extra_point_data=extra))
        result.files["vtu"] = out / "stress.vtu"
        if stl:
            local.append(lambda: write_stl(result.model, out / "shaft.stl"))   # gmsh: not in a forked child
            result.files["stl"] = out / "shaft.stl"
    result.files["results"] = out / "results.json"
    if pdf:
        result.files["report"] = out / "report.pdf"
    results.write(result.to_dict(), out / "results.json")
    if pdf:
        # the VTU in the report's worker process, the STL here, both beside the report's figures
        write_report(result, out, plot_files=plots, png=png, side_jobs=side, local_jobs=local, early=early)
    else:
        for job in side + local:
            job()
        if early is not None:
            early.collect(out / "plots", [])
    return dict(result.files)
