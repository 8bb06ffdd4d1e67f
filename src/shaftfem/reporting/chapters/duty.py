"""Section 3.7, the duty cycle: the block's damage and life, and each event's share."""

from __future__ import annotations

from shaftfem.output.fmt import f2, f_g, f_mm, mm
from shaftfem.output.results import Result, duty_json
from shaftfem.reporting.layout import Col, Doc


def duty_section(doc: Doc, result: Result) -> None:
    """3.7: the duty block's damage and life, and each event's share (nothing without a duty block)."""
    d = result.duty
    if d is None:
        return
    dj = duty_json(d)  # the numbers as results.json's fatigue.duty gives them
    doc.heading("3.7 Duty cycle", 2)

    def life(v, unit):
        return "-" if v is None else ("infinite" if v == "infinite" else f"{f_g(v, 4)} {unit}")

    doc.para(
        f"Block '{d.duty.block}' ({d.duty.source}), repeated: damage per block {f_g(dj['damage_per_block'], 4)} "
        f"({dj['miner_rule']}); life {life(dj['life_blocks'], 'blocks')}, {life(dj['life_km'], 'km')}, "
        f"{life(dj['life_hours'], 'h')}; governed by {d.governed_by} at x = {f_mm(mm(d.at_x))} mm "
        f"({d.method}; {d.locations} locations). Counting: {dj['counting']}."
    )
    total = sum(e["damage"] for e in dj["events"]) or 1.0
    doc.table(
        [
            Col("#", "right"),
            Col("event (case)"),
            Col("revolutions", "right"),
            Col("damage", "right"),
            Col("share (%)", "right"),
        ],
        [
            [str(i + 1), e["case"], f_g(e["revolutions"], 6), f_g(e["damage"], 4), f2(100 * e["damage"] / total)]
            for i, e in enumerate(dj["events"])
        ],
        caption="Events of the block and their damage",
    )
