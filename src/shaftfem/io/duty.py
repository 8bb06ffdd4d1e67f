"""``duty:``: a repeated block of operation, as events or as a measured time series (CSV).

Events: ``events: [{case, revolutions}, ...]`` in order. Time series: ``series: FILE.csv``
(relative to the load-case file) with a header row: ``time_s``, ``rpm`` and one ``w:<case>``
column per case it uses. Each row is a load state: every load of case c multiplied by w:c, the
products summed per load (superposition: Fy, Fz, Fx and torque add, load by load); the state is
held from that row's time to the next one's, for rpm·Δt/60 revolutions (the last row only ends
the series). Rows with the same weights are the same state. docs/DUTY.md has an example.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

from shaftfem.io.reader import Reader, describe, join, named_file
from shaftfem.io.units import shown
from shaftfem.model import Case, Duty, DutyEvent, Load
from shaftfem.strength.sn import MINER_RULES

DUTY_KEYS = {"block", "distance_km", "duration_h", "miner", "events", "series"}
MAX_SERIES_BYTES = 64 * 2**20  # a logged series at 1 kHz for over an hour; rainflow needs far fewer rows


def _weighted_state(name: str, weights: dict, cases: dict) -> Case:
    """Σ w·case, load by load (the loads of a name share x and width in every case)."""
    acc: dict = {}
    for cname, w in weights.items():
        for ld in cases[cname].loads:
            a = acc.setdefault(ld.name, [ld, 0.0, 0.0, 0.0, 0.0])
            a[1] += w * ld.Fy
            a[2] += w * ld.Fz
            a[3] += w * ld.Fx
            a[4] += w * ld.torque
    loads = tuple(Load(ld.name, ld.x, ld.width, Fy=fy, Fz=fz, Fx=fx, torque=t) for ld, fy, fz, fx, t in acc.values())
    return Case(name, loads, "time-series state: " + " + ".join(f"{w:g}·{c}" for c, w in weights.items()))


def _read_series(path: Path, r: Reader, p: str, cases: dict):
    """(events, states) of a CSV time series, or None (problems recorded)."""
    if not path.is_file():
        r.bad(p, f"file not found: {path}")
        return None
    if path.stat().st_size > MAX_SERIES_BYTES:
        r.bad(
            p,
            f"{path.name}: larger than {MAX_SERIES_BYTES // 2**20} MB, the most a duty series may be "
            f"(resample it: rainflow counting needs the turning points, not every sample)",
        )
        return None
    try:
        with path.open(newline="", encoding="utf-8-sig") as fh:
            rows = list(csv.reader(fh))
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        r.bad(p, f"{path.name}: cannot read it as CSV text ({str(e).splitlines()[0][:100]})")
        return None
    if len(rows) < 3:
        r.bad(p, f"{path.name}: needs a header and at least two rows")
        return None
    head = [h.strip() for h in rows[0]]
    wcols = {h[2:].strip(): i for i, h in enumerate(head) if h.startswith("w:")}
    missing = [c for c in ("time_s", "rpm") if c not in head]
    unknown = [c for c in wcols if c not in cases]
    bad_cols = [h for h in head if h not in ("time_s", "rpm") and not h.startswith("w:")]
    for what, items in (("missing column", missing), ("no case named", unknown), ("unknown column", bad_cols)):
        if items:
            r.bad(
                p, f"{path.name}: {what} {', '.join(items)} (columns: time_s, rpm, w:<case>; cases: {', '.join(cases)})"
            )
    if not wcols:
        r.bad(p, f"{path.name}: no w:<case> column")
    if missing or unknown or bad_cols or not wcols:
        return None
    it, ir = head.index("time_s"), head.index("rpm")
    vals = []
    for k, row in enumerate(rows[1:], start=2):
        try:
            v = [float(c) for c in row]
        except ValueError:
            r.bad(p, f"{path.name} line {k}: expected numbers, got {row}")
            return None
        if len(v) != len(head) or not all(math.isfinite(x) for x in v):
            r.bad(p, f"{path.name} line {k}: {len(v)} finite values expected {len(head)}")
            return None
        vals.append(v)
    events, states, names = [], {}, {}
    for k in range(len(vals) - 1):
        dt = vals[k + 1][it] - vals[k][it]
        if dt <= 0:
            r.bad(p, f"{path.name} line {k + 3}: time_s must increase")
            return None
        if vals[k][ir] < 0:
            r.bad(p, f"{path.name} line {k + 2}: rpm must not be negative")
            return None
        w = tuple((c, vals[k][i]) for c, i in wcols.items() if vals[k][i] != 0.0)
        if w not in names:
            names[w] = f"series state {len(names) + 1}"
            states[names[w]] = _weighted_state(names[w], dict(w), cases)
        revs = vals[k][ir] * dt / 60.0
        if revs > 0:
            events.append(DutyEvent(names[w], revs))
    if not events:
        r.bad(p, f"{path.name}: no revolutions (rpm x time) in the series")
        return None
    return tuple(events), states


def read_duty(node, r: Reader, cases: dict | None, base: Path) -> Duty | None:
    """The ``duty:`` section (see the module doc); None with problems recorded."""
    m = r.mapping(node, "duty", DUTY_KEYS, {"block"})
    if m is None or cases is None:
        return None
    block = r.text(m, "block", "duty")
    miner = r.text(m, "miner", "duty", default="haibach", choices=MINER_RULES)
    km = r.num(m, "distance_km", "dimensionless", "duty", positive=True)
    hours = r.num(m, "duration_h", "dimensionless", "duty", positive=True)
    if ("events" in m) == ("series" in m):
        r.bad("duty", "give either events: [...] or series: FILE.csv")
        return None
    states, events, source = {}, None, "events"
    if "events" in m:
        raw = r.seq(m["events"], "duty.events", 1)
        if raw is None:
            return None
        out, ok = [], True
        for i, e in enumerate(raw):
            p = join("duty.events", i)
            em = r.mapping(e, p, {"case", "revolutions"}, {"case", "revolutions"})
            if em is None or "case" not in em or "revolutions" not in em:
                ok = False
                continue
            c = em["case"]
            if not isinstance(c, str) or c not in cases:
                r.bad(join(p, "case"), f"no case named {describe(c)} (cases: {', '.join(cases)})")
                ok = False
            n = r.num(em, "revolutions", "dimensionless", p, positive=True)
            if n is None:
                ok = False
            if ok:
                out.append(DutyEvent(c, n))
        events = tuple(out) if ok else None
    else:
        if not isinstance(m["series"], str):
            r.bad("duty.series", f"expected a file name, got {describe(m['series'])}")
            return None
        found = named_file(base, m["series"])
        got = None
        if found is None:
            r.bad("duty.series", f"file not found: {shown(m['series'])} (in {base.resolve()})")
        else:
            got = _read_series(found, r, "duty.series", cases)
        if got is not None:
            events, states = got
            source = f"time series {m['series']}"
    if (
        events is None
        or None in (block, miner)
        or ("distance_km" in m and km is None)
        or ("duration_h" in m and hours is None)
    ):
        return None
    return Duty(
        block=block,
        events=events,
        miner=miner,
        distance=None if km is None else km * 1e3,
        duration=None if hours is None else hours * 3600.0,
        states=states,
        source=source,
    )
