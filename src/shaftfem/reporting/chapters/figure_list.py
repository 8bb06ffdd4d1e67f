"""Chapter 4, the figures: which the report draws for a Result, their captions, heights and file
names (``plots/<stem>.pdf``)."""

from __future__ import annotations

import shaftfem.reporting.figures as plots
from shaftfem.output.results import Result
from shaftfem.reporting.layout import FigItem

SHAFT_CAPTION = "Shaft drawn to scale with its keyseats, bearings and loads."


def figure_items(result: Result, surf) -> list[FigItem]:
    """The report's figures of ``result`` in their order, each with its file stem, caption, height
    (in) and drawing function; ``surf`` the FE surface
    (:func:`~shaftfem.reporting.figures.surface_of`), None without one."""
    slugs = case_slugs(result.model.cases)  # the file-name part of each case's figures
    items = [FigItem("shaft", SHAFT_CAPTION, shaft_height(result), lambda fig: plots.fig_shaft(result, fig))]
    fe = plots.fe_ran(result)
    for cname in result.model.cases:
        items.append(
            FigItem(
                f"diagrams_{slugs[cname]}",
                f"Shear force, bending moment (both planes and resultant), "
                f"torque and deflection, case '{cname}'; dashed lines: critical sections.",
                6.2,
                lambda fig, c=cname: plots.fig_diagrams(result, c, fig),
            )
        )
        items.append(
            FigItem(
                f"stress_{slugs[cname]}",
                f"Closed-form stresses along the shaft, case '{cname}'"
                + ("; markers: FE surface maxima." if fe else f" ({plots.fe_absent_text(result)})."),
                3.3,
                lambda fig, c=cname: plots.fig_stress(result, c, fig),
            )
        )
    fe_case = _peak_case(result)
    if fe_case is not None and surf is None:
        items.append(
            FigItem(
                "fe_surface",
                "FE von Mises contour: the FE field has no surface to draw.",
                0.9,
                lambda fig: plots.fig_fe_3d(result, None, fe_case, fig),
            )
        )
    elif fe_case is not None:
        items.append(
            FigItem(
                f"fe_surface_{slugs[fe_case]}",
                f"FE von Mises stress on the shaft surface, case '{fe_case}' (the case of the largest FE stress).",
                5.2,
                lambda fig: plots.fig_fe_3d(result, surf, fe_case, fig),
            )
        )
        nk = len(result.model.shaft.keyseats)
        if nk:
            items.append(
                FigItem(
                    f"fe_keyseats_{slugs[fe_case]}",
                    f"FE von Mises around each keyseat, unrolled, case '{fe_case}'.",
                    plots.unrolled_height(nk),
                    lambda fig: plots.fig_fe_unrolled(result, surf, fe_case, None, fig),
                )
            )
        if nk and plots.FOS_FIELD in surf.data and result.fatigue is not None and result.fatigue.fe is not None:
            items.append(
                FigItem(
                    "fe_fatigue_keyseats",
                    "FE fatigue safety factor on the surface around each keyseat, "
                    "unrolled (the fatigue stage's node field).",
                    plots.unrolled_height(nk),
                    lambda fig: plots.fig_fe_unrolled(result, surf, fe_case, None, fig, quantity="fatigue_fos"),
                )
            )
    else:
        items.append(
            FigItem(
                "fe_surface",
                f"FE von Mises contour: {plots.fe_absent_text(result)}.",
                0.9,
                lambda fig: plots.fig_fe_3d(result, surf, next(iter(result.model.cases)), fig),
            )
        )
    if plots.linearized_governing(result) is not None:
        items.append(
            FigItem(
                "linearized",
                "Stress linearization through the ligament (ASME VIII-2 Annex 5-A): the "
                "governing stress classification line on the keyseat's section, and the FE stress "
                "through the wall along it, total, membrane and membrane + bending (the 'linearized "
                "ligament' check's line, case and shaft angle).",
                3.0,
                lambda fig: plots.fig_linearized(result, fig),
            )
        )
    if result.convergence is not None:
        items.append(
            FigItem(
                "convergence",
                "Mesh convergence (--mesh converged): each keyseat's FE peak in its "
                "largest case and the FE fatigue FOS per level of fillet refinement; at zero size the "
                "Richardson estimate with its error band (mesh.convergence in results.json).",
                3.2,
                lambda fig: plots.fig_convergence(result, fig),
            )
        )
    if result.duty is not None:
        items.append(
            FigItem(
                "duty",
                "Duty block: each event's share of the damage per block, and the cycles counted "
                "per block at the governing location.",
                3.4,
                lambda fig: plots.fig_duty(result, fig),
            )
        )
    if result.fatigue is not None:
        items.append(
            FigItem(
                "haigh",
                "Haigh diagram: the chosen criterion, the others faint, and the worst point of every feature.",
                4.4,
                lambda fig: plots.fig_haigh(result, fig),
            )
        )
        items.append(
            FigItem(
                "sn",
                "Stress-life curve with the endurance limit, the design life and the life point.",
                3.6,
                lambda fig: plots.fig_sn(result, fig),
            )
        )
        if result.fatigue.local_strain is not None:
            items.append(
                FigItem(
                    "local_strain",
                    "Life past yield (local strain): the stabilised loop at the location "
                    "of the shortest life on the stable cyclic curve, the elastic notch stress it "
                    "replaces, the loop's point on the life curve"
                    + (
                        ", and the duty block's local path (HCM)"
                        if result.duty is not None and result.duty.local_path is not None
                        else ""
                    )
                    + ".",
                    3.5,
                    lambda fig: plots.fig_local_strain(result, fig),
                )
            )
    return items


def _peak_case(result: Result):
    """The case of the largest FE von Mises stress (the first of equals), None without FE."""
    best, val = None, -1.0
    for cname in result.model.cases:
        c = plots.fe_case(result, cname)
        if c is not None and c.max_von_mises / 1e6 > val:
            best, val = cname, c.max_von_mises / 1e6
    return best


def shaft_height(result: Result) -> float:
    L, D = plots.shaft_extent(result)
    u = max(D, L / 26.0)
    return min(4.2, max(2.4, plots.WIDTH * 7.2 * u / (L + 2 * u)))


SLUG_MAX = 40  # characters of a case name in a figure's file name (file systems allow 255 bytes)


def case_slugs(names) -> dict:
    """The file-name part of each case's figures: its name with every character but letters and
    digits made "-", unless that is empty, longer than SLUG_MAX or the same as another case's
    ("a/b" and "a b"): then cut and followed by 8 hex digits of the name's SHA-1, so that every
    case has figures of its own.

    >>> case_slugs(["top-speed", "a/b", "a b", "", "x" * 50])["top-speed"]
    'top-speed'
    >>> len(set(case_slugs(["a/b", "a b", ""]).values()))
    3
    """
    import hashlib

    names = [str(n) for n in names]
    base = {n: "".join(ch if ch.isalnum() else "-" for ch in n).strip("-") for n in names}
    count: dict = {}
    for b in base.values():
        count[b] = count.get(b, 0) + 1
    out = {}
    for n, b in base.items():
        if not b or len(b) > SLUG_MAX or count[b] > 1:
            b = (b[:SLUG_MAX] + "-" if b else "") + hashlib.sha1(n.encode("utf-8", "surrogatepass")).hexdigest()[:8]
        out[n] = b
    return out
