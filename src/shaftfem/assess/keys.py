"""Parallel-key checks: textbook shear and crushing, and DIN 6892 method C surface pressure.

Torque a key group carries in a case: the sum of the applied torques of the loads whose hub
seat overlaps the group's keyseats (the torque that must cross those keys into the hub).
Per key (``sharing`` keys carry it together, as DIN 6892 counts them: n keys carry n·φ times one
key's torque, φ = 0.75 for two; the default is every key of the group; ``sharing: 1`` = one key
takes it all, the paper's assumption):

  shear     τ  = 2T / (d·b·L·n)          against Ssy = 0.577·Sy_key (distortion energy)
  crushing  σc = 4T / (d·h·L·n)          (force T/(d/2) on half the key height)

Crushing allowable: Sy of the weaker of key and shaft (Shigley 9th ed. §7-7 and Ex. 7-6 check
crushing against the yield strength; the key's flank and the keyseat wall carry the same
pressure, so the weaker one governs). The paper's 1.5·Sy (a bearing-pressure allowance) is
reported beside it but not used: it would accept a flank that yields.

DIN 6892 method C (rough, conservative for one key): p = 2T / (d·(h − t1)·l_tr·i·φ) against
p_allow = 0.9·Re of the weakest part, l_tr = L − b for a form-A (round-ended, end-milled)
key, L for a sled-runner keyseat; φ = 1 for one key, 0.75 for two (the load share).
(Transcribed from a secondary source, FATIGUE-NOTES: check against the standard.)
"""

from __future__ import annotations

from dataclasses import dataclass, field

from shaftfem.assess.fatigue import candidate_cycles, cycle_states
from shaftfem.model import FatigueSettings, Key, Model
from shaftfem.strength.keys import bearing_length, key_fatigue, key_form, keys_carrying, signed_key_torque

SSY_FACTOR = 0.577  # Ssy/Sy, distortion energy
PAPER_CRUSH_FACTOR = 1.5  # the paper's crushing allowable 1.5·Sy (DIGEST, shaft 1 keys)
DIN_P_FACTOR = 0.9  # p_allow = 0.9·Re, DIN 6892 method C


@dataclass
class KeyCase:
    torque: float  # N·m carried by the group
    shear: float  # Pa, per loaded key
    crushing: float  # Pa, the textbook 4T/(d·h·L) (half the key in the hub; the paper's)
    din_pressure: float  # Pa
    crushing_shaft: float = 0.0  # Pa, on the shaft side: F/(t1·l_b)
    crushing_hub: float = 0.0  # Pa, on the hub side: F/((h − t1)·l_b)


@dataclass(frozen=True)
class KeyFatigueCheck:
    """Key shear fatigue over the fatigue cycle: τa, τm (Pa), safety factors, criterion, states."""

    tau_a: float
    tau_m: float
    fos: float
    fos_yield: float
    criterion: str
    cycle: tuple


@dataclass
class KeyResult:
    """A key group's checks; stresses Pa, torque N·m, lengths m."""

    name: str
    d: float
    b: float
    h: float
    L: float
    t1: float
    n_keys: int
    sharing: int
    per_case: dict = field(default_factory=dict)  # case -> KeyCase
    shear_allow: float = 0.0
    crush_allow: float = 0.0
    paper_crush_allow: float = 0.0
    din_allow: float = 0.0
    governing_case: str = ""
    fatigue: KeyFatigueCheck | None = None  # where the torque alternates over the fatigue cycle
    bearing_length: float = 0.0  # m, the length that carries load (l − b form A, l B, l − b/2 C)
    form: str = "A"
    n_eff: float = 1.0  # keys carrying the torque (DIN 6892: two keys 2·0.75)
    crush_shaft_allow: float = 0.0  # Pa: min(Sy key, Sy shaft)
    crush_hub_allow: float = 0.0  # Pa: min(Sy key, Sy hub)
    hub_material: str = ""

    @property
    def worst(self) -> KeyCase:
        return self.per_case[self.governing_case]

    @property
    def fos_shear(self) -> float:
        return _ratio(self.shear_allow, self.worst.shear)

    @property
    def fos_crushing_textbook(self) -> float:
        """Sy over the textbook 4T/(d·h·L) (Shigley 9th ed. §7-7; the paper's check)."""
        return _ratio(self.crush_allow, self.worst.crushing)

    @property
    def fos_crushing_shaft(self) -> float:
        return _ratio(self.crush_shaft_allow, self.worst.crushing_shaft)

    @property
    def fos_crushing_hub(self) -> float:
        return _ratio(self.crush_hub_allow, self.worst.crushing_hub)

    @property
    def fos_crushing(self) -> float:
        """The governing crushing: shaft side or hub side, on the bearing length."""
        return min(self.fos_crushing_shaft, self.fos_crushing_hub)

    @property
    def fos_din(self) -> float:
        return _ratio(self.din_allow, self.worst.din_pressure)

    @property
    def fos(self) -> float:
        return min(self.fos_shear, self.fos_crushing)


def _ratio(a: float, b: float) -> float:
    return float("inf") if b == 0 else a / b


def key_torque(model: Model, key: Key, case) -> float:
    """Torque magnitude the key group carries in a case, N·m."""
    return abs(signed_key_torque(model, key, case))


def _key_fatigue(model: Model, key: Key, res: "KeyResult") -> KeyFatigueCheck | None:
    """Shear fatigue of the key over its worst cycle (None where its torque never alternates).

    τ follows the signed hub torque of the states: for each candidate cycle of the fatigue
    search (every state alone, every pair) τa = (max − min)/2, τm = |max + min|/2, judged by the
    model's criterion on the key material's torsional endurance (:func:`key_fatigue`: cold-drawn
    bar, kc = 0.59, Ssu = 0.67·Sut); the cycle with the smallest safety factor governs.
    """
    fs = model.fatigue or FatigueSettings()
    per_Nm = 2 / (res.d * res.b * res.L * res.n_eff)  # τ per N·m of torque
    tau = {c: per_Nm * signed_key_torque(model, key, model.cases[c]) for c in cycle_states(model, fs)}
    best = None
    for cyc in candidate_cycles(tuple(tau)):
        taus = [tau[c] for c in cyc]
        tau_a, tau_m = (max(taus) - min(taus)) / 2, abs(max(taus) + min(taus)) / 2
        if tau_a == 0:
            continue
        kf = key_fatigue(
            tau_a,
            tau_m,
            key.material,
            fs.criterion,
            reliability=model.reliability,
            kd=fs.kd,
            temperature=fs.temperature,
            kf_misc=fs.kf_misc,
            design_life=fs.design_life,
        )
        if best is None or kf.fos < best.fos:
            best = KeyFatigueCheck(tau_a, tau_m, kf.fos, kf.fos_yield, fs.criterion, cyc)
    return best


def check_key(model: Model, key: Key) -> KeyResult:
    """Shear, crushing on each side and the DIN 6892 pressure of a key group, every case.

    The force on a loaded key is F = 2T/(d·n), n the keys that carry it: 1 (``sharing: 1``, one
    key carries all, the paper's assumption) or, for two (the default for a group of two), DIN
    6892's 2·0.75 (strength.keys.keys_carrying). Shear F/(b·L) on the
    key; crushing F/(t1·l_b) on the shaft side and F/((h − t1)·l_b) on the hub side (t1 the key's
    depth in the shaft, l_b the bearing length of its form), each against the weaker of the key's
    and that part's Sy (Shigley 9th ed. §7-7); the textbook 4T/(d·h·L) beside them.
    """
    seat = model.shaft.keyseat(key.keyseats[0])
    d = model.shaft.segment_at(seat.x).od
    b, L, h = seat.width, seat.length, key.height
    t1 = key.t1 if key.t1 is not None else seat.depth
    form = key_form(key, seat)
    l_b = bearing_length(L, b, form)
    n_eff = keys_carrying(key.n_sharing)
    res = KeyResult(key.name, d, b, h, L, t1, len(key.keyseats), key.n_sharing)
    for cname, case in model.cases.items():
        T = key_torque(model, key, case)
        F = 2 * T / (d * n_eff)
        res.per_case[cname] = KeyCase(
            torque=T,
            shear=F / (b * L),
            crushing=2 * F / (h * L),
            din_pressure=F / ((h - t1) * l_b),
            crushing_shaft=F / (t1 * l_b),
            crushing_hub=F / ((h - t1) * l_b),
        )
    hub = key.hub_material or model.material
    weakest = min(key.material.Sy, model.material.Sy)
    res.shear_allow = SSY_FACTOR * key.material.Sy
    res.crush_allow = weakest
    res.crush_shaft_allow = min(key.material.Sy, model.material.Sy)
    res.crush_hub_allow = min(key.material.Sy, hub.Sy)
    res.paper_crush_allow = PAPER_CRUSH_FACTOR * key.material.Sy
    res.din_allow = DIN_P_FACTOR * min(key.material.Sy, hub.Sy)
    res.bearing_length, res.form, res.n_eff = l_b, form, n_eff
    res.hub_material = hub.name + ("" if key.hub_material else " (the shaft's; no hub_material given)")
    res.governing_case = max(res.per_case, key=lambda c: res.per_case[c].torque)
    res.fatigue = _key_fatigue(model, key, res)
    return res


def check_keys(model: Model) -> dict:
    return {k.name: check_key(model, k) for k in model.keys}
