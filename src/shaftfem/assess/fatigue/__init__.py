"""Fatigue stage: closed-form notch checks (DE shaft equations) and the FE surface check.

By topic: :mod:`~.cycles` (the load cycle), :mod:`~.curves` (the strength per section),
:mod:`~.closed_form` (per section), :mod:`~.chords` (alternating and mean stress of a stress
history), :mod:`~.surface` (per FE surface node), :mod:`~.result` (:func:`evaluate`). The key's
shear fatigue is :func:`shaftfem.strength.keys.key_fatigue`.

Method (details and sources in docs/FATIGUE.md; equation numbers are Shigley's Mechanical
Engineering Design, 9th ed.):

Load cycle. ``fatigue.cycle`` names the load states (cases) the loads cycle between.
``rotating: true``: the shaft turns under loads fixed in space, so bending is fully
reversed every revolution while torque and axial force follow the cycle of states.
``rotating: false`` (as the paper): loads are fixed to the shaft, every stress follows the
cycle of states (bending held if the states share their transverse loads).

Closed form, per section (every keyseat at its ends and centre, every shoulder, the plain
sections of largest moment and the worst plain section): Ma, Mm, Ta, Tm, Fa, Fm from the
cycle, σ'a and σ'm by the DE (von Mises) shaft equations with Kf, Kfs (eqs. 7-7 to 7-14 in
their stress form, hollow: 32M·Do/(π(Do⁴-Di⁴)), 16T·Do/(π(Do⁴-Di⁴)); axial amplitude
divided by kc = 0.85 as in section 6-14), safety factor by the chosen criterion against the
fatigue strength at the design life, first-cycle yield by eq. 7-15/7-16.

FE, per surface node: the stress history is built by superposition of the unit fields: for
each state c and shaft angle θ, σ(c, θ) = σ_T,Fx(c) + cos θ·σ_F(c, 0) + sin θ·σ_F(c, π/2),
which is exact for a linear model (the transverse part is linear in the force direction).
Alternating and mean equivalent stresses come from that history, not from a proportional
formula: σ'a = half the longest von Mises chord of the history (max over pairs of points of
vM(σ_p - σ_q)/2, found on a 36-angle grid and polished by Newton on the two angles), σ'm =
von Mises of the mean tensor (σ_p + σ_q)/2 of that chord. This reproduces the DE
equations exactly on a plain shaft (rotating bending + cycling torque), so FE and closed
form are comparable. The mean is taken unsigned, like the DE equations (which square it):
signed or hydrostatic-signed variants would give torsional means no effect or credit, and
compressive means get no credit here (conservative).

Notch support on the FE field. FE peaks already contain the local Kt. notch = "gradient" (the
default): at the notch's own surface each load part of each state is divided by FKM's n(G, Rm),
G the relative stress gradient of that part along the inward normal from the field itself
(surface._GradientSupport; FKM Guideline 6th ed. section 4.3.1.3). notch = "neuber": only the
notch's own surface takes a notch sensitivity: a keyseat's floor, flanks and fillets (its FE
groups), a shoulder's outer surface; the bore and the outer surface beside a keyseat are smooth and
count in full (labelled "keyseat <name>, bore" / ", beside it").
There, for each part of each state (bending, torque, axial) the node's FE equivalent stress v_FE
is compared with the nominal stress of that part v_nom: at a keyseat the net section's (bending
on the net section modulus, Bredt's torsion of the ligament: the wall that is left carries it),
at a shoulder the smaller diameter's, the largest value over the notch zone; where K = v_FE/v_nom
> 1 the part's tensor is scaled by (1 + q(K - 1))/K, i.e. only the excess over the net section's
stress is reduced by q (qs for torsion): Neuber's Kf applied to the FE's own peak, never to the
ligament's membrane stress. With notch = "full" the FE stresses are used as they are (q = 1).

Closed form where the charts do not apply (a ligament thinner than the keyseat depth, r/d below
the fit): the thin-wall estimate, the charts' peak referred to the net section and never below the
net section's own stress, max(Kf·σ_full, σ_net) (ClosedFormCheck.thin_wall), the charts on the full
section kept beside it; with FE the FE governs.

Load cycle: every section and every FE surface node takes its worst cycle among the states
``fatigue.cycle`` lists (default every case): each state alone and every pair (candidate_cycles).

fatigue.fos is the smaller of the closed-form and FE minima; ``method`` says which.
Without a fatigue block every case is checked as steady loads on a rotating shaft
(Goodman, 1e6 cycles) and the worst case is reported, with ``assumed`` saying so.
"""

from shaftfem.assess.fatigue.chords import chord_rotating, chord_static, major_angle, sections_at
from shaftfem.assess.fatigue.closed_form import ClosedFormCheck, SectionCheck
from shaftfem.assess.fatigue.curves import SectionStrength
from shaftfem.assess.fatigue.cycles import SectionCycle, candidate_cycles, cycle_states, notch_points, section_cycle
from shaftfem.assess.fatigue.result import FIELD_FOS_CAP, LIFE_LOG10_INFINITE, FatigueResult, evaluate
from shaftfem.assess.fatigue.surface import FEFatigue, FESurfaceCheck, NodeLocalStrain

__all__ = [
    "FIELD_FOS_CAP",
    "LIFE_LOG10_INFINITE",
    "ClosedFormCheck",
    "FEFatigue",
    "FESurfaceCheck",
    "FatigueResult",
    "NodeLocalStrain",
    "SectionCheck",
    "SectionCycle",
    "SectionStrength",
    "candidate_cycles",
    "chord_rotating",
    "chord_static",
    "cycle_states",
    "evaluate",
    "major_angle",
    "notch_points",
    "section_cycle",
    "sections_at",
]
