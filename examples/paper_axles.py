"""Check the paper's three go-kart shafts from Python and plot one result.

Run from the repository root:  python examples/paper_axles.py [OUT_DIR]

Kumar, Mathur & Natu (2020): the manual-gearbox rear axle, the CVT jackshaft and the CVT rear
axle (loadcases/*.yaml). Closed form only (fe=False) so it runs in seconds; pass fe=True to
shaftfem.check for the 3D model.
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import shaftfem  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SHAFTS = ("manual_rear_axle", "jackshaft", "cvt_rear_axle")


def main(out_dir: Path) -> dict:
    results = {}
    for stem in SHAFTS:
        result = shaftfem.check(shaftfem.load(ROOT / "loadcases" / f"{stem}.yaml"), fe=False)
        results[stem] = result
        failing = ", ".join(f"{c.name} {c.fos:.3g} < {c.required:g}" for c in result.checks if not c.passed)
        print(
            f"{result.model.name:42s} {result.verdict.upper():4s}  static FOS {result.closed.static_fos:5.2f}  "
            f"fatigue FOS {result.fatigue.fos:5.3f}" + (f"  ({failing})" if failing else "")
        )
    cvt = results["cvt_rear_axle"]
    fig, ax = plt.subplots(figsize=(7, 3.2))
    for name, cs in cvt.statics.cases.items():
        ax.plot(cs.x * 1e3, cs.M, label=name)
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("resultant bending moment |M| (N·m)")
    ax.set_title("CVT rear axle (paper shaft 3): bending moment per load case")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    out_dir.mkdir(parents=True, exist_ok=True)
    png = out_dir / "cvt_rear_axle_moments.png"
    fig.savefig(png, dpi=150)
    plt.close(fig)
    print(f"plot: {png}")
    return results


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "reports" / "examples")
