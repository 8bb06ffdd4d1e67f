"""The validated model: plain, typed, SI-unit objects that every later stage reads.

Produced by :mod:`shaftfem.io.loadcase` from the YAML files; nothing downstream reads YAML.
Lengths in m, forces in N, moments and torques in N·m, stresses in Pa, masses in kg,
angles in rad, densities in kg/m³.
Axes (contract): x along the shaft from its left end, y vertical up, z = x × y.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from shaftfem.model.vehicle import Drivetrain, Vehicle


@dataclass(frozen=True)
class Segment:
    """One constant-section length of the shaft.

    x0, length, od, id in m; id = 0 for a solid segment. ``fillet`` (m) is the shoulder
    radius at the step *into* this segment from the previous one (0 = sharp or no step).
    """

    x0: float
    length: float
    od: float
    id: float = 0.0
    fillet: float = 0.0

    @property
    def x1(self) -> float:
        return self.x0 + self.length

    @property
    def K(self) -> float:
        """Bore ratio id/od (the paper's K)."""
        return self.id / self.od

    @property
    def area(self) -> float:
        """Cross-section area, m²."""
        return math.pi / 4 * (self.od**2 - self.id**2)

    @property
    def I(self) -> float:  # noqa: E743 - engineers' name
        """Second moment of area about a diameter, m⁴."""
        return math.pi / 64 * (self.od**4 - self.id**4)

    @property
    def J(self) -> float:
        """Polar second moment of area, m⁴."""
        return 2 * self.I


@dataclass(frozen=True)
class Keyseat:
    """A keyseat cut into the shaft surface.

    x is the centre along the axis, length/width/depth in m (depth measured radially
    from the outer surface), angle (rad) about +x from +y to the keyseat's centre line,
    fillet (m) the floor-corner radius. kt, kts override the built-in stress-concentration
    factors in bending and torsion (None = built-in).
    """

    name: str
    x: float
    length: float
    width: float
    depth: float
    angle: float = 0.0
    profile: str = "end-milled"  # end-milled | sled-runner
    fillet: float = 0.0
    kt: float | None = None
    kts: float | None = None

    @property
    def x0(self) -> float:
        return self.x - self.length / 2

    @property
    def x1(self) -> float:
        return self.x + self.length / 2

    @property
    def zone_margin(self) -> float:
        """How far (m) the keyseat's stress raiser reaches past its ends and sides along the surface:
        one width or two depths, the larger (its fatigue zone and its FE peak search both use it)."""
        return max(self.width, 2 * self.depth)


@dataclass(frozen=True)
class Shaft:
    """Stepped, possibly hollow shaft with keyseats; ``source`` is the file it came from."""

    name: str
    segments: tuple[Segment, ...]
    keyseats: tuple[Keyseat, ...] = ()
    source: str = ""

    @property
    def length(self) -> float:
        return self.segments[-1].x1

    def segment_at(self, x: float, side: int = +1) -> Segment:
        """Segment containing x; at a step, the one to the right (side=+1) or left (-1)."""
        segs = self.segments
        if side > 0:
            for s in segs:
                if s.x0 <= x < s.x1:
                    return s
            return segs[-1]
        for s in reversed(segs):
            if s.x0 < x <= s.x1:
                return s
        return segs[0]

    def keyseat(self, name: str) -> Keyseat:
        for k in self.keyseats:
            if k.name == name:
                return k
        raise KeyError(name)

    @property
    def steps(self) -> list[tuple[float, Segment, Segment]]:
        """(x, left segment, right segment) at every change of od."""
        out = []
        for a, b in zip(self.segments, self.segments[1:]):
            if not math.isclose(a.od, b.od):
                out.append((b.x0, a, b))
        return out

    def volume(self) -> float:
        """Closed-form volume in m³ (segments minus keyseat prisms, ends ignored)."""
        v = sum(s.area * s.length for s in self.segments)
        return v - sum(k.length * k.width * k.depth for k in self.keyseats)


@dataclass(frozen=True)
class SNCurve:
    """A user S-N table: cycles and alternating stress amplitude (Pa) at zero mean."""

    cycles: tuple[float, ...]
    amplitude: tuple[float, ...]
    source: str = ""


@dataclass(frozen=True)
class CyclicProperties:
    """Stable cyclic curve and strain-life constants of a material (Pa; the rest dimensionless).

    Ramberg-Osgood ε = σ/E + (σ/K′)^(1/n′) (K_prime, n_prime); Coffin-Manson-Basquin
    ε_a = σ′f/E·(2N)^b + ε′f·(2N)^c (sigma_f, b, eps_f, c). ``source``: where they come from.
    """

    K_prime: float
    n_prime: float
    sigma_f: float
    b: float
    eps_f: float
    c: float
    source: str = ""


@dataclass(frozen=True)
class Din743Material:
    """DIN 743-3 data of a steel: its class (strength.din743.CLASSES), the tensile and yield
    strengths σ_B, σ_S (Pa) at the reference diameter d_B (m), and where they come from."""

    cls: str
    sigma_B: float
    sigma_S: float
    d_B: float = 0.016
    source: str = ""


@dataclass(frozen=True)
class Material:
    """Isotropic linear-elastic material with static strengths (Pa) and density (kg/m³).

    ``sources`` maps a property name to where its value comes from. ``cyclic``: the stable
    cyclic curve and strain-life constants (None: estimated from Sut where the local strain
    approach needs them). ``basis``: what Sut and Sy are, "minimum" (a specified minimum: ASTM,
    EN), "typical" (a handbook's or a supplier's typical value, not guaranteed) or "unstated" (an
    inline material that does not say); ``minimum``: the specified minimum (Sut, Sy) of a material
    whose values are typical, with ``minimum_source``.
    """

    name: str
    E: float
    nu: float
    Sut: float
    Sy: float
    density: float
    sources: dict = field(default_factory=dict, compare=False, hash=False)
    sn_curve: SNCurve | None = None
    group: str = "steel"  # FKM material group (strength.support.FKM_GROUPS): notch support
    cyclic: CyclicProperties | None = None
    din743: Din743Material | None = None  # DIN 743-3 class and strengths (None: not given)
    basis: str = "unstated"  # minimum | typical | unstated: what Sut, Sy are
    minimum: tuple[float, float] | None = None  # (Sut, Sy) specified minimum, Pa, where the values are typical
    minimum_source: str = ""

    def on_minimum(self) -> "Material":
        """This material with its specified minimum Sut and Sy (itself when it has none)."""
        if self.minimum is None:
            return self
        return replace(
            self,
            name=f"{self.name} (specified minimum)",
            Sut=self.minimum[0],
            Sy=self.minimum[1],
            basis="minimum",
            minimum=None,
        )

    @property
    def G(self) -> float:
        return self.E / (2 * (1 + self.nu))


@dataclass(frozen=True)
class Support:
    """A bearing: radial support at x (m) over a seat of ``width`` (m); ``axial`` carries the thrust.

    ``type`` (a Shigley Table 7-2 bearing type, None = not given) and ``slope_limit`` (rad, None =
    the type's) set the largest slope the bearing accepts.
    """

    name: str
    x: float
    width: float = 0.02
    axial: bool = False
    type: str | None = None
    slope_limit: float | None = None


@dataclass(frozen=True)
class Hub:
    """The hub on a load's seat (m): outer diameter ``od``, bore length ``length`` (centred on the
    load's x), and the Coulomb friction coefficient ``friction`` between key, keyseat and hub bore
    (0: frictionless). With it a keyed hub's torque enters the 3D model as the contact of key,
    keyseat and hub bore (fe.keycontact)."""

    od: float
    length: float
    friction: float = 0.0


@dataclass(frozen=True)
class Load:
    """Forces (N) and torque (N·m) applied through a hub seat centred at x (m), ``width`` wide.

    Fy, Fz transverse components, Fx axial, torque about +x; ``hub``: the hub's geometry, if given.
    """

    name: str
    x: float
    width: float
    Fy: float = 0.0
    Fz: float = 0.0
    Fx: float = 0.0
    torque: float = 0.0
    hub: Hub | None = None


@dataclass(frozen=True)
class Case:
    name: str
    loads: tuple[Load, ...]
    description: str = ""


@dataclass(frozen=True)
class Key:
    """A group of identical parallel keys in the named keyseats.

    height (m) is the key height h; the key width b and length L come from its keyseats, t1 (the
    key's depth in the shaft) from the keyseat's depth unless given.
    ``sharing``: how many of the keys carry the hub torque together, as DIN 6892 counts them
    (n keys carry n·φ times one key's torque, φ = 0.75 for more than one); None = every key of the
    group (the default); 1 = one key carries it all, as the paper's hand calculation assumes.
    """

    name: str
    keyseats: tuple[str, ...]
    height: float
    material: Material
    sharing: int | None = None
    hub_depth: float | None = None  # t2, m (default h - shaft keyseat depth)
    standard: str | None = None  # "DIN 6885 A" | "DIN 6885 B" | "DIN 6885 C" (None: not declared)
    form: str | None = None  # A | B | C: the ends, which set the bearing length (None: from the keyseat)
    hub_material: Material | None = None  # None: the shaft's material
    t1: float | None = None  # m, the key's depth in the shaft (None: the keyseat's depth)
    fe_torque: str = "auto"  # 3D model: how the hub torque enters (fe.flank): "contact" (key, keyseat and
    #                                 hub bore in contact), "flank" (uniform flank pressure), "seat" (traction on the
    #                                 seat); "auto": contact where the hub's geometry is given, else flank

    @property
    def n_sharing(self) -> int:
        """The keys that share the torque: ``sharing``, or every key of the group."""
        return len(self.keyseats) if self.sharing is None else self.sharing


@dataclass(frozen=True)
class FatigueSettings:
    """How the loads cycle and how fatigue is judged.

    cycle: the states (case names) the worst-cycle search uses; None = every case. Each state
    alone (steady) and every pair of states is tried, per section and per FE node.
    rotating: bending fully reversed once per revolution (True) or held (False, as the paper).
    criterion: goodman | soderberg | gerber | asme-elliptic.
    design_life: cycles. sn: 'shigley' (Marin-corrected Basquin line) or 'material' (the
    material's S-N table) or a preset name. notch: how the FE check credits notch support:
    'gradient' (FKM n(G, Rm) from the FE field's relative stress gradient; the closed form keeps
    Neuber's q, its charts have no field), 'neuber' (Neuber's q on the excess over the net
    section, FE and closed form) or 'full' (no support, q = 1 everywhere).
    kd, kf_misc: Marin temperature and miscellaneous factors.
    life: how lives are computed: 'auto' (local strain wherever the elastic notch stress exceeds
    the cyclic yield strength or the stress-life life is below 1e4 cycles), 'stress-life' or
    'local-strain' everywhere. damage_parameter: 'swt' | 'morrow' (local strain).
    notch_rule: 'neuber' | 'glinka' | 'extended-neuber' (local strain: elastic to local stress).
    """

    cycle: tuple[str, ...] | None = None  # the states to search (None: every case)
    rotating: bool = True
    criterion: str = "goodman"
    design_life: float = 1.0e6
    sn: str = "shigley"
    notch: str = "gradient"
    kd: float = 1.0
    kf_misc: float = 1.0
    temperature: float | None = None  # °C, for kd when given
    sn_curve: SNCurve | None = None  # the table of a preset ``sn`` (set by the input stage)
    life: str = "auto"
    damage_parameter: str = "swt"
    notch_rule: str = "neuber"


@dataclass(frozen=True)
class DutyEvent:
    """One event of a duty block: a load state held for a number of shaft revolutions."""

    state: str  # a case name, or a state of the block's own (a time-series row)
    revolutions: float


@dataclass(frozen=True)
class Duty:
    """A repeated block of operation (one lap, say): its events in order and how damage sums.

    distance (m) and duration (s) per block give the life in km and hours; miner: haibach |
    elementary (strength.sn.miner_life). ``states``: load states of the block's own (name ->
    Case, e.g. the rows of a measured time series as weighted sums of cases); events name a
    case of the model or one of these. ``source``: where the events come from (text).
    """

    block: str
    events: tuple[DutyEvent, ...]
    miner: str = "haibach"
    distance: float | None = None
    duration: float | None = None
    states: dict = field(default_factory=dict, compare=False, hash=False)
    source: str = "events"


@dataclass(frozen=True)
class Finish:
    """The surface finish (Marin ka) of each kind of surface: outer turned diameter, bore, keyseats."""

    outer: str = "machined"
    bore: str = "machined"
    keyseat: str = "machined"
    Rz_outer: float | None = None  # mean roughness depth Rz (m) where given; None: the finish's default
    Rz_bore: float | None = None
    Rz_keyseat: float | None = None

    @classmethod
    def everywhere(cls, name: str, Rz: float | None = None) -> Finish:
        """One finish (and Rz, m) on every surface: what ``surface: <name>`` means.

        >>> Finish.everywhere("ground").of("bore")
        'ground'
        """
        return cls(name, name, name, Rz, Rz, Rz)

    @property
    def uniform(self) -> bool:
        """Whether every surface has the same finish (and Rz)."""
        return (
            len({self.outer, self.bore, self.keyseat}) == 1 and len({self.Rz_outer, self.Rz_bore, self.Rz_keyseat}) == 1
        )

    def of(self, where: str) -> str:
        """The finish of a kind of surface: "outer", "bore" or "keyseat"."""
        return getattr(self, where)

    def rz(self, where: str) -> float | None:
        """The Rz given for a kind of surface (m), or None (the finish's stated default applies)."""
        return getattr(self, f"Rz_{where}")


@dataclass(frozen=True)
class Din743Settings:
    """How the DIN 743 assessment runs (``din743:`` block): mean-stress case 1 or 2 (DIN 743-1
    section 4.3), the heat-treatment diameter d_eff (m; None: the shaft's largest outer diameter),
    a surface treatment's factor K_V (DIN 743-2 section 8) and whether it leaves a hard surface
    layer, and the hubs (load names) whose seats are press fits."""

    case: int = 2
    d_eff: float | None = None
    K_V: float = 1.0
    hard_surface: bool = False
    press_fits: tuple[str, ...] = ()


@dataclass(frozen=True)
class RequiredFos:
    static: float = 1.5
    fatigue: float = 1.5
    key: float = 1.5


@dataclass(frozen=True)
class Model:
    """Everything one load-case file says, validated and in SI units."""

    name: str
    source: Path
    shaft: Shaft
    material: Material
    finish: Finish  # per surface (Finish.everywhere: one finish on all)
    reliability: float
    supports: tuple[Support, ...]
    cases: dict  # name -> Case, in file order
    keys: tuple[Key, ...] = ()
    fatigue: FatigueSettings | None = None
    required_fos: RequiredFos = RequiredFos()
    notes: tuple[str, ...] = ()
    vehicle: Vehicle | None = None  # when the file has a vehicle: section
    drivetrain: Drivetrain | None = None  # when it has a drivetrain: section
    duty: Duty | None = None  # a repeated block of operation (damage, life in blocks/km/hours)
    standards: tuple[str, ...] = ("shigley",)  # fatigue assessments reported; the first governs the verdict
    din743: Din743Settings | None = None  # the din743: block (None: its defaults)
