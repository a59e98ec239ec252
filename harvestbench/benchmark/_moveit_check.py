"""How a robot model reads a folder of MoveIt problems: imported and refused problems, start and goal
validity on the reference (python-fcl) and on the fast backend, and the two backends' agreement
around each goal (misses must be 0; the false-positive rate is the price of conservative spheres)."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

from .._moveit import moveit_folder
from .._robot import Robot
from ..collision._throughput import compare_backends


def check_moveit_folder(folder: str | Path, robot: Robot, samples: int = 100, seed: int = 0,
                        padding_m: float = 0.0) -> dict:
    """One folder of sceneNNNN.yaml / requestNNNN.yaml against `robot`.

    Returns folder, problems, imported, refused ({reason: count}), postures (starts and goals of the
    imported problems), valid_reference, valid_fast, rejected_fast (names of problems with a start
    or goal the fast backend rejects and the reference accepts), samples (per problem, normal
    around the goal), misses, false_positives, reference_valid_samples.
    """
    problems = moveit_folder(folder, robot, padding_m)
    out = {"folder": Path(folder).name, "problems": len(problems), "imported": 0, "refused": Counter(),
           "postures": 0, "valid_reference": 0, "valid_fast": 0, "rejected_fast": [], "samples": 0,
           "misses": 0, "false_positives": 0, "reference_valid_samples": 0}
    for p in problems:
        if p.scenario is None:
            out["refused"][p.refused.split(": ", 1)[-1]] += 1
            continue
        out["imported"] += 1
        fast = p.scenario.checker(backend="fast")
        reference = fast.variant(backend="fcl")
        for q in (p.scenario.start, p.scenario.goal):
            ok_ref, ok_fast = reference.is_valid(q), fast.is_valid(q)
            out["postures"] += 1
            out["valid_reference"] += ok_ref
            out["valid_fast"] += ok_fast
            if ok_ref and not ok_fast and p.name not in out["rejected_fast"]:
                out["rejected_fast"].append(p.name)
        agreement = compare_backends(fast, samples=samples, seed=seed, around=p.scenario.goal)
        out["samples"] += samples
        out["misses"] += agreement["misses"]
        out["false_positives"] += agreement["false_positives"]
        out["reference_valid_samples"] += agreement["reference_valid"]
    out["refused"] = dict(out["refused"])
    return out


def format_moveit_checks(rows: list[dict]) -> str:
    """The rows of `check_moveit_folder` as a Markdown table, with a total line."""
    lines = ["| folder | problems | imported | refused (why) | starts and goals valid, reference | valid, fast "
             "(rate) | fast rejects | samples near goals: misses | false positives (of reference-valid) |",
             "|---|---|---|---|---|---|---|---|---|"]
    total = Counter()
    for r in rows:
        refused = ", ".join(f"{n} ({why})" for why, n in r["refused"].items()) or "0"
        rate = r["valid_fast"] / r["valid_reference"] if r["valid_reference"] else float("nan")
        fp = r["false_positives"] / r["reference_valid_samples"] if r["reference_valid_samples"] else float("nan")
        lines.append(f"| {r['folder']} | {r['problems']} | {r['imported']} | {refused} | {r['valid_reference']}/"
                     f"{r['postures']} | {r['valid_fast']}/{r['valid_reference']} ({100 * rate:.1f} %) | "
                     f"{', '.join(r['rejected_fast']) or '-'} | {r['misses']} | {r['false_positives']}/"
                     f"{r['reference_valid_samples']} ({100 * fp:.1f} %) |")
        total.update({k: r[k] for k in ("problems", "imported", "postures", "valid_reference", "valid_fast",
                                        "misses", "false_positives", "reference_valid_samples")})
    if len(rows) > 1:
        rate = total["valid_fast"] / max(total["valid_reference"], 1)
        fp = total["false_positives"] / max(total["reference_valid_samples"], 1)
        lines.append(f"| all | {total['problems']} | {total['imported']} | | {total['valid_reference']}/"
                     f"{total['postures']} | {total['valid_fast']}/{total['valid_reference']} ({100 * rate:.1f} %) | | "
                     f"{total['misses']} | {total['false_positives']}/{total['reference_valid_samples']} "
                     f"({100 * fp:.1f} %) |")
    return "\n".join(lines)
