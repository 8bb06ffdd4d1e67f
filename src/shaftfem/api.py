"""The Python API: load a load-case file, check it, write its report; size a section, compare
designs, sweep varied inputs (what the commands of the same names do; the ``*_and_report``
functions also write their files, as the commands do).

>>> import shaftfem
>>> model = shaftfem.load("loadcases/jackshaft.yaml")
>>> result = shaftfem.check(model, fe=False)
>>> result.verdict in ("pass", "fail")
True
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import shaftfem.assess.pipeline as pipeline
import shaftfem.output.results as results
import shaftfem.studies.compare as compare_study
import shaftfem.studies.sizing as sizing
import shaftfem.studies.sweep as sweep_study
from shaftfem._version import __version__
from shaftfem.io.atomic import OutputSet
from shaftfem.io.loadcase import load_model
from shaftfem.io.sweepdoc import SWEEP_FILES, designs, parse_vary
from shaftfem.io.sweepdoc import write_outputs as write_sweep_outputs
from shaftfem.model import Model
from shaftfem.output.results import Result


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


def check(
    model, fe: bool = True, mesh: str = "default", progress=None, on_stage=None, remedies: bool = False
) -> Result:
    """Run every check of a model: statics, closed form, keys, (3D FE), fatigue, verdict.

    Parameters
    ----------
    model : Model or str or path-like
        A validated model, or the path of a load-case file (then :func:`load` first).
    fe : bool
        Run the 3D finite-element stage (as ``shaftfem check`` does; False = ``--no-fe``).
    mesh : {"coarse", "default", "fine", "converged"}
        Mesh density preset of the 3D stage. "converged" solves the shaft on the coarse mesh and a
        submodel around each keyed hub and shoulder (fe.submodel) on the default mesh and two
        meshes refined at its fillets, and reports each keyseat's peak and the fatigue FOS
        extrapolated with an error bar (``mesh.convergence``, ``mesh.submodels`` in the results);
        the finest level's results are the check's.
    progress : callable, optional
        Called with one-line progress messages.
    on_stage : callable, optional
        ``on_stage(name, result)``, called with the Result so far when a stage is done:
        "fe" once the FE field and its cross-check are final (before fatigue); e.g. to start
        :func:`start_figures`. It must not modify the result.
    remedies : bool
        Also compute, for every failing check, the smallest change that passes it and the lightest
        change that passes every check (``result.remedies``, :mod:`shaftfem.studies.remedy`; each
        re-runs the closed-form checks, the all-checks one confirmed with FE on the coarse mesh
        when ``fe``). ``shaftfem check`` does, unless ``--no-remedy``.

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
    result = Result.of(pipeline.run(model, fe=fe, mesh=mesh, progress=progress, on_stage=hook))
    if remedies:
        import shaftfem.studies.remedy as remedy  # scipy's optimizers only when asked

        result.remedies = remedy.remedies(result, progress=progress)
        result.remedies_status = "computed" if result.verdict == "fail" else "not needed"
    return result


def start_figures(result: Result, *, png: bool = False, folder=None):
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
    folder : path-like, optional
        Where the job draws (a new temporary folder by default; ``shaftfem check`` gives one in
        its output set's staging folder, so that nothing is left elsewhere if it is killed).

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
    from shaftfem.reporting.early import EarlyFigures  # not matplotlib: the job imports it

    return EarlyFigures(result, png=png, folder=folder)


def check_and_report(
    model,
    out_dir,
    *,
    fe: bool = True,
    mesh: str = "default",
    pdf: bool = True,
    png: bool = False,
    progress=None,
    command: str | None = None,
    on_open=None,
    remedies: bool = False,
) -> Result:
    """:func:`check` and :func:`report` arranged as ``shaftfem check`` runs them: the output folder
    is locked from the start, the STL is written in a child beside the FE stage, the report's
    imports warm up beside the meshing, and the figures the FE stage fixes are drawn beside the
    fatigue stage (:func:`start_figures`); every file is published at the end, all or none.

    Parameters
    ----------
    model : Model or str or path-like
        A validated model, or the path of a load-case file.
    out_dir : path-like
        The output folder (results.json, report.pdf, plots/, and with FE the VTU and STL).
    fe, mesh, progress
        As :func:`check`.
    pdf, png
        As :func:`report` (``pdf=False``: results.json and the fields only, as ``--no-report``).
    command : str, optional
        The command line the output set's record names.
    on_open : callable, optional
        ``on_open(output_set)`` once the folder is locked (the CLI registers what a signal leaves).
    remedies : bool
        As :func:`check`: each failing check's remedies and the all-checks remedy.

    Returns
    -------
    Result
        As :func:`check`; ``files`` lists what was written.

    Examples
    --------
    >>> import tempfile
    >>> r = check_and_report("loadcases/jackshaft.yaml", tempfile.mkdtemp(), fe=False, pdf=False)
    >>> r.verdict, sorted(r.files)[:1]
    ('pass', ['results'])
    """
    from shaftfem.output.stl import write_stl
    from shaftfem.reporting.background import Background, stop_all
    from shaftfem.reporting.early import Warmup

    model = model if isinstance(model, Model) else load(model)
    say = progress or (lambda msg: None)
    out = Path(out_dir)
    with output_set(out, command=command or "shaftfem.check_and_report") as outs:
        if on_open is not None:
            on_open(outs)
        outs.on_abort(stop_all)  # the STL's and the figures' children first
        # the STL needs only the model: written beside the FE stage's single-threaded parts
        stl = Background(write_stl, model, outs.path("shaft.stl")) if fe else None
        # after the fork above: the report's imports and matplotlib's first use beside the meshing,
        # once the STL is written
        warm = Warmup(after=stl) if pdf else None
        early = []  # the figures the FE stage fixes, drawn beside the fatigue stage

        def on_stage(name, partial):
            if name == "fe" and warm is not None:
                warm.join()
                early.append(start_figures(partial, png=png, folder=outs.staging / ".early"))

        try:
            result = check(model, fe=fe, mesh=mesh, progress=progress, on_stage=on_stage, remedies=remedies)
        finally:
            # before the report draws here, and when the check raises (bad memory, a failed stage):
            # a daemon thread left inside an import at exit crashed the process (SIGSEGV instead of
            # exit 3, 1 run in 4 under an address-space limit)
            if warm is not None:
                warm.join()
        if pdf:
            say("report: plots and report.pdf")
        if stl is not None:
            result.files["stl"] = out / "shaft.stl"
        report(
            result,
            out,
            pdf=pdf,
            png=png,
            stl=stl is None,
            early=next(iter(early), None),
            outputs=outs,
            wait=[stl] if stl is not None else [],
        )
    return result


def output_set(out_dir, command: str = "shaftfem.report") -> OutputSet:
    """An :class:`~shaftfem.io.atomic.OutputSet` for a check's files in ``out_dir`` (not yet
    opened): :func:`report` makes one itself; ``shaftfem check`` opens it before the FE stage
    (the folder is locked from the start, and its STL child writes into it) and hands it to
    :func:`report`."""
    return OutputSet(out_dir, "results.json", legacy=results.REPORT_FILES, command=command)


def report(
    result: Result,
    out_dir,
    *,
    pdf: bool = True,
    plots: bool = True,
    fields: bool = True,
    png: bool = False,
    stl: bool = True,
    early=None,
    outputs: OutputSet | None = None,
    wait=(),
) -> dict:
    """Write a result's files into ``out_dir``, all of them or none.

    Every file is written into a staging folder and published with results.json last, which
    lists them (size, SHA-256) under ``run`` with the run's id (the report prints it): an
    interrupted or failed report leaves the folder's previous files as they were, and files of
    the previous run that this one does not write (a report.pdf beside a ``pdf=False``
    results.json) are removed (:class:`~shaftfem.io.atomic.OutputSet`).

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
    outputs : io.atomic.OutputSet, optional
        The open set of ``out_dir`` to write into (:func:`output_set`); default a new one,
        opened here.
    wait : sequence, optional
        Jobs writing into ``outputs`` (``finish()``: a reporting.background.Background), waited
        for before the set is published.

    Returns
    -------
    dict
        kind -> path of every file written (also kept in ``result.files``).

    Raises
    ------
    OutputLocked
        Another shaftfem run is writing ``out_dir``.

    Examples
    --------
    >>> import tempfile
    >>> r = check("loadcases/jackshaft.yaml", fe=False)
    >>> sorted(report(r, tempfile.mkdtemp(), pdf=False))
    ['results']
    """
    # the writers (matplotlib, meshio, trimesh: 0.8 s of imports) only when files are written
    import shaftfem.reporting.background as background
    from shaftfem.output.stl import write_stl
    from shaftfem.output.vtu import write_vtu
    from shaftfem.reporting.pdf import write_report

    out = Path(out_dir)
    outs = outputs if outputs is not None else output_set(out).open()
    outs.on_abort(background.stop_all)  # the report's children, before their staging folder goes
    try:
        result.run = {"id": outs.run_id}
        side, local = [], []
        if fields and result.fe_field is not None:
            extra = getattr(result.fatigue, "node_fields", None) or None
            vtu = outs.path("stress.vtu")
            side.append(lambda: write_vtu(vtu, result.model, result.fe_field, extra_point_data=extra))
            result.files["vtu"] = out / "stress.vtu"
            if stl:
                stl_path = outs.path("shaft.stl")
                local.append(lambda: write_stl(result.model, stl_path))  # gmsh: not in a forked child
                result.files["stl"] = out / "shaft.stl"
        result.files["results"] = out / "results.json"
        if pdf:
            # the VTU in the report's worker process, the STL here, both beside the report's figures
            write_report(result, outs.staging, plot_files=plots, png=png, side_jobs=side, local_jobs=local, early=early)
            result.files["report"] = out / "report.pdf"
        else:
            for job in side + local:
                job()
            if early is not None:
                early.collect(outs.path("plots"), [])
        for job in wait:
            job.finish()
        result.run = {"id": outs.run_id, "files": outs.manifest()}
        outs.commit(results.dumps(result.to_dict()))
    finally:
        if outs.state != "committed":
            outs.abort()
    return dict(result.files)


def _model(model) -> Model:
    return model if isinstance(model, Model) else load(model)


def size(model, target_fos=None, **kw) -> sizing.SizingResult:
    """The lightest uniform tube that meets the safety factors (``shaftfem size``).

    Parameters
    ----------
    model : Model or str or path-like
        A validated model, or the path of a load-case file.
    target_fos : float or dict, optional
        One FOS for every check, {check: FOS}, or None (the file's ``required_fos``).
    **kw
        As :func:`shaftfem.studies.sizing.size`: ``vary`` ("od", "id", "both"), ``k`` (id/od),
        ``checks``, ``criterion``, ``catalogue``, ``confirm_fe``, ``mesh`` ...

    Returns
    -------
    SizingResult
        ``od``, ``id`` (m), ``fos`` per check, ``mass`` (kg), what limits it.

    Examples
    --------
    The manual axle's 35 mm tube with the largest bore that keeps a static FOS of 1.5:

    >>> r = size("loadcases/manual_rear_axle.yaml", target_fos=1.5, vary="id", checks=("static",))
    >>> round(r.od * 1e3, 1), 27.5 < r.id * 1e3 < 28.0, r.fos["static"] >= 1.5
    (35.0, True, True)
    """
    return sizing.size(_model(model), target_fos=target_fos, **kw)


def compare(paths, fe: bool = False, mesh: str = "default", progress=None) -> dict:
    """Designs side by side (``shaftfem compare``): each file through :func:`check`.

    Parameters
    ----------
    paths : list of str or path-like
        Two or more load-case files.
    fe, mesh, progress
        As :func:`check` (the closed form alone by default, as the command).

    Returns
    -------
    dict
        The comparison record the command writes as compare.json: ``designs`` (one summary each,
        in order) and ``answer`` (which is lighter, which is stronger, by how much).

    Examples
    --------
    >>> c = compare(["loadcases/manual_rear_axle.yaml", "loadcases/cvt_rear_axle.yaml"])
    >>> [d["verdict"] for d in c["designs"]]
    ['fail', 'fail']
    """
    paths = [Path(p) for p in paths]
    record, _ = compare_study.compare(paths, [load(p) for p in paths], fe=fe, mesh=mesh, progress=progress)
    return record


def compare_and_report(
    paths,
    out_dir,
    *,
    models=None,
    fe: bool = False,
    mesh: str = "default",
    progress=None,
    remedies: bool = False,
    command: str | None = None,
    on_open=None,
) -> dict:
    """:func:`compare` with its files, as ``shaftfem compare`` writes them: compare.json (the
    record, last), compare.pdf (table, answer, chart, moment diagrams), compare.png and
    compare_moments.png, published in ``out_dir`` all or none.

    Parameters
    ----------
    paths : list of str or path-like
        Two or more load-case files.
    out_dir : path-like
        The output folder (locked while the designs run).
    models : list of Model, optional
        The validated model of each path (the command has read them); default :func:`load` each.
    fe, mesh, progress
        As :func:`compare`.
    remedies : bool
        Each failing design's remedies (as :func:`check`).
    command : str, optional
        The command line the output set's record names.
    on_open : callable, optional
        ``on_open(output_set)`` once the folder is locked (the CLI registers what a signal leaves).

    Returns
    -------
    dict
        The record as compare.json holds it: that of :func:`compare`, with ``files`` and ``run``.

    Examples
    --------
    >>> import tempfile
    >>> out = Path(tempfile.mkdtemp())
    >>> c = compare_and_report(["loadcases/manual_rear_axle.yaml", "loadcases/cvt_rear_axle.yaml"], out)
    >>> sorted(p.name for p in out.iterdir() if not p.name.startswith("."))  # not the folder's lock
    ['compare.json', 'compare.pdf', 'compare.png', 'compare_moments.png']
    """
    from shaftfem.reporting.compare import COMPARE_FILES, write_outputs  # matplotlib: only here

    paths = [Path(p) for p in paths]
    models = [load(p) for p in paths] if models is None else list(models)
    command = command or "shaftfem.compare_and_report " + " ".join(map(str, paths))
    with OutputSet(out_dir, "compare.json", legacy=COMPARE_FILES, command=command) as outs:
        if on_open is not None:
            on_open(outs)
        record, _ = compare_study.compare(paths, models, fe=fe, mesh=mesh, progress=progress, remedies=remedies)
        return write_outputs(record, outs)


def sweep(path, vary, fe: bool = False, mesh: str = "default", **kw) -> sweep_study.SweepResult:
    """Every combination of varied inputs (``shaftfem sweep``), one check each.

    Parameters
    ----------
    path : str or path-like
        The load-case file the designs vary.
    vary : list of str
        ``--vary`` specs: ``"od=30:34:2"`` (start:stop:step, mm) or ``"od=30,32"``, a key path of the
        file for any other input.
    fe, mesh
        As :func:`check`.
    **kw
        As :func:`shaftfem.studies.sweep.sweep`: ``workers``, ``out`` (its cache folder) ...

    Returns
    -------
    SweepResult
        ``rows`` (one per design, in the order of the product) and how many came from the cache.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     res = sweep("loadcases/cvt_rear_axle.yaml", ["od=32,34"], workers=1, out=tmp)
    >>> [r["values"] for r in res.rows]
    [{'od': 32.0}, {'od': 34.0}]
    """
    return sweep_study.sweep(Path(path), [parse_vary(v) for v in vary], fe=fe, mesh=mesh, **kw)


def sweep_plan(path, vary) -> list:
    """The parsed ``--vary`` specs of a sweep of ``path``: [(key path, [values])]; every path must
    name a number of the file (what :func:`sweep_and_report` checks before it writes anything).

    Raises
    ------
    ValueError, KeyError
        With a one-line message: a spec that does not parse, a key path the file does not have.

    Examples
    --------
    >>> sweep_plan("loadcases/cvt_rear_axle.yaml", ["od=32:36:2"])
    [('od', [32.0, 34.0, 36.0])]
    """
    varies = [parse_vary(v) for v in vary]
    designs(Path(path), [(p, v[:1]) for p, v in varies])  # every path names a number of the file
    return varies


@dataclass
class SweepReport:
    """What :func:`sweep_and_report` ran and wrote: the designs' rows (``result``), the rows on the
    Pareto front (indices), the lightest design that passes every check (its row, or None) and
    the files (sweep.json, sweep.csv, pareto.pdf)."""

    result: sweep_study.SweepResult
    pareto: list
    lightest: dict | None
    files: dict


def sweep_and_report(
    path,
    vary,
    out_dir,
    *,
    fe: bool = False,
    mesh: str = "default",
    workers: int | None = None,
    scheduler: str | None = None,
    write_designs: bool = False,
    progress=None,
    command: str | None = None,
    on_open=None,
) -> SweepReport:
    """:func:`sweep` with its files, as ``shaftfem sweep`` writes them: sweep.json (the settings,
    the Pareto front, the lightest feasible design and every row; the record, last), sweep.csv
    and the Pareto plot (pareto.pdf, pareto.png), published in ``out_dir`` all or none; the designs' cache
    in ``out_dir``/cache (a second run reuses it), their results.json with ``write_designs``.

    Parameters
    ----------
    path : str or path-like
        The load-case file the designs vary.
    vary : list of str
        ``--vary`` specs (:func:`sweep_plan`, which checks them first: nothing is written if one is bad).
    out_dir : path-like
        The output folder.
    fe, mesh, workers, scheduler, write_designs, progress
        As :func:`shaftfem.studies.sweep.sweep`.
    command, on_open
        As :func:`compare_and_report`.

    Returns
    -------
    SweepReport

    Examples
    --------
    >>> import tempfile
    >>> out = Path(tempfile.mkdtemp())
    >>> rep = sweep_and_report("loadcases/cvt_rear_axle.yaml", ["od=32,34"], out, workers=1)
    >>> sorted(p.name for p in out.iterdir() if p.is_file() and not p.name.startswith("."))
    ['pareto.pdf', 'pareto.png', 'sweep.csv', 'sweep.json']
    """
    from shaftfem.reporting import figures as plots  # matplotlib: only here

    path, out = Path(path), Path(out_dir)
    varies = sweep_plan(path, vary)
    with OutputSet(
        out, "sweep.json", legacy=SWEEP_FILES, command=command or f"shaftfem.sweep_and_report {path}"
    ) as outs:
        if on_open is not None:
            on_open(outs)
        res = sweep_study.sweep(
            path,
            varies,
            fe=fe,
            mesh=mesh,
            workers=workers,
            scheduler=scheduler,
            out=out,
            write_designs=write_designs,
            progress=progress,
        )
        front = sweep_study.pareto_front(res.rows)
        best = sweep_study.lightest_feasible(res.rows)
        meta = {
            "schema": "shaftfem-sweep/1",
            "version": __version__,
            "file": str(path),
            "vary": {p: v for p, v in varies},
            "fe": fe,
            "mesh": mesh if fe else None,
            "workers": res.workers,
            "reused": res.reused,
            "computed": res.computed,
            "pareto": [res.rows[i]["hash"] for i in front],
            "lightest_feasible": None if best is None else best["hash"],
        }
        with plots.style():
            plots.save(plots.fig_pareto(res.rows, front), outs.staging, "pareto")
        js, csv_path = write_sweep_outputs(outs, res.rows, meta)
    return SweepReport(res, front, best, {"json": js, "csv": csv_path, "pareto": out / "pareto.pdf"})
