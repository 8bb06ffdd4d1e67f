"""The memory a 3D check needs, against the memory it may use: checked before meshing and again
before assembly, so that a mesh that cannot fit stops with one line instead of the machine
swapping or the out-of-memory killer ending the run.

Peak resident memory of a whole ``shaftfem check`` (FE, fatigue, report) against the mesh's
DOFs n, measured on twelve meshes of five shafts (the three paper shafts, a solid stepped
shaft, a one-keyseat tube; coarse to fine, 0.16-1.12 M DOFs, 0.72-5.19 GB;
``benchmarks/memory_model.py``, table in benchmarks/README.md):

    peak ≈ A · (n / 10⁶)^P · exp(S · (1 − K))    GB,   A = 4.515, P = 1.129, S = 0.533

with K the bore ratio (√ of bore over outer volume: id/od of a uniform tube, 0 solid): the
direct solver's fill grows faster than n, and faster in a solid section than in a tube's wall.
Measured / predicted lies within :data:`BAND` (0.906-1.226). Above :data:`MEASURED_UNIT_LOADS`
unit loads every further one adds its right-hand side, solution and stress field (4 doubles per
DOF).

Before meshing only the mesh budget is known: the tets are estimated from the fillet-zone
estimate of the chosen ladder rung (mesh.fillet_elements) and the surface at the plain size,
tets ≈ 0.831 · fillet estimate + 4.41 · area / h², and DOFs ≈ 3 · 1.8 · tets. Fitted to 19
meshes (0.75-1.49 × the estimate; nodes 1.56-1.97 per tet), so the check before meshing
stops only what cannot fit even at the favourable end of that spread (:data:`BEFORE_MESH_LOW`);
the check before assembly has the exact DOFs and stops what exceeds the memory at the low end
of :data:`BAND`. A preset is named as fitting when its prediction fits at the high end.

The memory a check may use (:func:`ceiling`): what the process holds now plus the least of the
free memory (MemAvailable), the headroom of the container's memory limit (cgroup v2 or v1, its
reclaimable page cache not counted as used) and of an address-space limit (``ulimit -v``); and
at most ``SHAFTFEM_MAX_MEMORY_GB`` when that is set (a user's cap on a shared machine; the
tests use it to make the memory small). ``SHAFTFEM_MEMORY_GUARD=0`` switches the guard off.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path

from shaftfem.model import InsufficientMemory, Model

GB = 1e9
PEAK_A, PEAK_P, PEAK_S = 4.515, 1.129, 0.533  # the fit of the module doc (GB, DOFs in millions)
BAND = (0.906, 1.226)  # measured / predicted over the twelve runs
MEASURED_UNIT_LOADS = 18  # the most unit loads of those runs (the CVT axle's)
BYTES_PER_DOF_PER_LOAD = 32  # one more unit load: RHS, solution, stress (2 per DOF)
TETS_PER_FILLET_ESTIMATE, TETS_PER_AREA = 0.831, 4.41
NODES_PER_TET = 1.8
BEFORE_MESH_LOW = 0.55  # 0.75 (tets) x 0.87 (nodes/tet) ^ P x BAND[0]
PRESETS = ("coarse", "default", "fine")  # fe.mesh.PRESETS, coarsest first


@dataclass(frozen=True)
class Ceiling:
    """The most resident memory the check may reach (bytes), and what sets it."""

    bytes: float
    why: str

    def __str__(self) -> str:
        return f"{self.bytes / GB:.1f} GB ({self.why})"


def bore_ratio(model_or_shaft) -> float:
    """K of the module doc: √(bore volume / outer volume) (id/od of a uniform tube, 0 solid).

    >>> from shaftfem.model import Segment, Shaft
    >>> round(bore_ratio(Shaft("t", (Segment(0.0, 1.0, 0.032, 0.025),))), 6)
    0.78125
    """
    shaft = getattr(model_or_shaft, "shaft", model_or_shaft)
    outer = sum(s.od**2 * s.length for s in shaft.segments)
    bore = sum(s.id**2 * s.length for s in shaft.segments)
    return math.sqrt(bore / outer) if outer > 0 else 0.0


def peak_bytes(dofs: float, unit_loads: int = MEASURED_UNIT_LOADS, K: float = 0.78) -> float:
    """Predicted peak resident memory (bytes) of a check whose mesh has ``dofs`` DOFs (module doc).

    >>> round(peak_bytes(532101, 18, 0.78125) / GB, 2)    # the CVT axle, default mesh (measured 2.39)
    2.49
    """
    n = max(float(dofs), 1.0) / 1e6
    extra = max(0, unit_loads - MEASURED_UNIT_LOADS) * BYTES_PER_DOF_PER_LOAD * dofs
    return PEAK_A * n**PEAK_P * math.exp(PEAK_S * (1.0 - K)) * GB + extra


def surface_area(shaft) -> float:
    """Outer, bore and end surfaces of the stepped tube (m²), keyseats not counted."""
    segs = shaft.segments
    area = sum(math.pi * (s.od + s.id) * s.length for s in segs)
    area += math.pi / 4 * ((segs[0].od ** 2 - segs[0].id ** 2) + (segs[-1].od ** 2 - segs[-1].id ** 2))
    for a, b in zip(segs, segs[1:]):
        area += math.pi / 4 * (abs(a.od**2 - b.od**2) + abs(a.id**2 - b.id**2))
    return area


def tets_estimate(fillet_elements: float, area: float, h_plain: float) -> float:
    """Tets of a mesh from its budget (module doc): fillet-zone estimate and surface at h."""
    return TETS_PER_FILLET_ESTIMATE * fillet_elements + TETS_PER_AREA * area / h_plain**2


def unit_loads(model: Model) -> int:
    """Unit loads of the FE solve: four components per load name, and the second torque sense of
    a hub keyed by a key group (fe.system; the CVT axle: 4 · 4 + 2 = 18).

    >>> from shaftfem import load
    >>> unit_loads(load("loadcases/cvt_rear_axle.yaml"))
    18
    """
    names = {ld.name for c in model.cases.values() for ld in c.loads}
    return 4 * len(names) + min(len(model.keys), len(names))


# ------------------------------------------------------------------------ the memory there is
def ceiling() -> Ceiling:
    """The most resident memory this process may reach now (module doc)."""
    import psutil

    me = psutil.Process()
    info = me.memory_info()
    limits = [(psutil.virtual_memory().available, "free memory")]
    cg = cgroup_headroom()
    if cg is not None:
        limits.append((cg, "the container's memory limit"))
    if os.name == "posix":
        import resource

        soft, _ = resource.getrlimit(resource.RLIMIT_AS)
        if soft not in (resource.RLIM_INFINITY, -1) and soft > 0:
            limits.append((max(soft - info.vms, 0), "the address-space limit, ulimit -v"))
    head, why = min(limits, key=lambda t: t[0])
    out = Ceiling(info.rss + head, why)
    cap = os.environ.get("SHAFTFEM_MAX_MEMORY_GB")
    if cap:
        try:
            c = float(cap) * GB
        except ValueError:
            c = math.inf
        if c < out.bytes:
            out = Ceiling(c, "SHAFTFEM_MAX_MEMORY_GB")
    return out


def _read_int(path: Path) -> int | None:
    try:
        text = path.read_text().strip()
    except OSError:
        return None
    return int(text) if text.isdigit() else None


def _stat(path: Path, key: str) -> int:
    try:
        for line in path.read_text().splitlines():
            k, _, v = line.partition(" ")
            if k == key and v.strip().isdigit():
                return int(v)
    except OSError:
        pass
    return 0


def cgroup_headroom(root: Path = Path("/sys/fs/cgroup"), proc_cgroup: Path = Path("/proc/self/cgroup")) -> float | None:
    """Bytes the process's cgroup may still take (its limit less its use without the inactive
    page cache, the kernel reclaims that), the tightest over the group and its parents; None
    without a limit. cgroup v2 (``memory.max``) or v1 (``memory/memory.limit_in_bytes``).

    >>> import tempfile
    >>> r = Path(tempfile.mkdtemp())
    >>> _ = (r / "memory.max").write_text("4000000000\\n"); _ = (r / "memory.current").write_text("1000000000\\n")
    >>> _ = (r / "memory.stat").write_text("anon 1\\ninactive_file 500000000\\n")
    >>> p = r / "cgroup"; _ = p.write_text("0::/\\n")
    >>> cgroup_headroom(r, p)
    3500000000
    """
    try:
        lines = proc_cgroup.read_text().splitlines()
    except OSError:
        return None
    best = None
    for line in lines:
        _, ctrl, rel = (line.split(":", 2) + ["", ""])[:3]
        if ctrl == "":  # v2
            base, files = root, ("memory.max", "memory.current", "inactive_file")
        elif "memory" in ctrl.split(","):  # v1
            base, files = root / "memory", ("memory.limit_in_bytes", "memory.usage_in_bytes", "total_inactive_file")
        else:
            continue
        d = base / rel.lstrip("/")
        seen = set()
        for folder in [d, *d.parents]:
            if folder in seen or not str(folder).startswith(str(base)):
                break
            seen.add(folder)
            limit, used = _read_int(folder / files[0]), _read_int(folder / files[1])
            if limit is None or used is None or limit >= 2**60:
                continue
            used -= _stat(folder / "memory.stat", files[2])
            room = max(limit - max(used, 0), 0)
            best = room if best is None else min(best, room)
    return best


# ------------------------------------------------------------------------ the guard
def enabled() -> bool:
    return os.environ.get("SHAFTFEM_MEMORY_GUARD", "1") != "0"


@dataclass(frozen=True)
class Plan:
    """The FE meshes a check still solves: ``label`` (how the message names them: "fine",
    "converged") and ``meshes``, keys of fe.mesh.dof_estimates, the one meshed now first (a
    preset's name; "default", "refine 1.414", "refine 2" for the levels of a converged check)."""

    label: str
    meshes: tuple

    @classmethod
    def of(cls, preset: str) -> "Plan":
        return cls(preset, (preset,))

    def refines(self) -> list[float]:
        """The refinement factors of its convergence-study meshes."""
        return [float(m.split()[1]) for m in self.meshes if m.startswith("refine ")]


def refine_key(r: float) -> str:
    """The key of a convergence-study mesh refined by ``r`` in fe.mesh.dof_estimates.

    >>> refine_key(2 ** 0.5), refine_key(2.0000000000000004)
    ('refine 1.414', 'refine 2')
    """
    return f"refine {r:.4g}"


def refusal(what: str, need: float, room: Ceiling, others: dict) -> str:
    """The one line of :class:`InsufficientMemory`: what needs how much, what may be used, and
    the finest preset whose prediction fits at the high end of :data:`BAND` (``others``: name ->
    predicted peak bytes), else --no-fe."""
    fit = [n for n in PRESETS if n in others and others[n] * BAND[1] <= room.bytes]
    tail = (
        f"--mesh {fit[-1]} fits (about {others[fit[-1]] / GB:.1f} GB)"
        if fit
        else "no mesh preset fits: run --no-fe (closed form only)"
    )
    return f"{what} needs about {need / GB:.1f} GB, {room} can be used: {tail}"


def _what(plan: Plan, dofs: float, estimated: bool) -> str:
    how = ", estimated before meshing" if estimated else ""
    if len(plan.meshes) > 1:
        return f"the largest of the {plan.label} check's {len(plan.meshes)} meshes ({dofs / 1e3:.0f}k DOFs{how})"
    return f"the {plan.label} mesh ({dofs / 1e3:.0f}k DOFs{how})"


def check_before_mesh(model: Model, plan: Plan, estimates: dict, room: Ceiling | None = None) -> None:
    """Raise :class:`InsufficientMemory` before meshing when the plan's largest mesh cannot fit
    even at the favourable end of the budget's estimate (:data:`BEFORE_MESH_LOW`).
    ``estimates``: fe.mesh.dof_estimates."""
    if not enabled():
        return
    room = room or ceiling()
    k, K = unit_loads(model), bore_ratio(model)
    dofs = max(estimates[m] for m in plan.meshes)
    need = peak_bytes(dofs, k, K)
    if need * BEFORE_MESH_LOW > room.bytes:
        others = {n: peak_bytes(estimates[n], k, K) for n in PRESETS if n in estimates}
        raise InsufficientMemory(refusal(_what(plan, dofs, True), need, room, others))


def check_before_assembly(model: Model, plan: Plan, dofs: int, estimates: dict, room: Ceiling | None = None) -> None:
    """Raise :class:`InsufficientMemory` after meshing, before assembly, when the mesh's exact
    DOFs (and the plan's later meshes, their estimates scaled by this mesh's actual over
    estimated DOFs) predict more than may be used at the low end of :data:`BAND`."""
    if not enabled():
        return
    room = room or ceiling()
    k, K = unit_loads(model), bore_ratio(model)
    own = estimates.get(plan.meshes[0])
    scale = dofs / own if own else 1.0
    sizes = [float(dofs)] + [estimates[m] * scale for m in plan.meshes[1:]]
    need = max(peak_bytes(d, k, K) for d in sizes)
    if need * BAND[0] > room.bytes:
        others = {n: peak_bytes(estimates[n] * scale, k, K) for n in PRESETS if n in estimates}
        raise InsufficientMemory(refusal(_what(plan, max(sizes), False), need, room, others))
