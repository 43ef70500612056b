"""What the grid-convergence studies under docs/ share: running one level
through the CLI, and the apparent order, the Richardson value and the
fine-grid convergence index of Celik et al. (J. Fluids Eng. 130, 078001,
2008), as the NASA Turbulence Modeling Resource reports its own."""
import csv
import json
import math
import subprocess
import time


def run_level(cli, threads, work, level, case):
    """Writes `case` as work/level<N>.json, runs it with `dynderiv run
    --quiet` into work/level<N>/, and returns (the result JSON, that
    directory, the wall seconds)."""
    out = work / f"level{level}"
    out.mkdir(parents=True, exist_ok=True)
    path = work / f"level{level}.json"
    path.write_text(json.dumps(case))
    start = time.time()
    text = subprocess.run([cli, "run", str(path), "--quiet", "--threads",
                           threads, "--out", str(out)], check=True,
                          capture_output=True, text=True).stdout
    return json.loads(text), out, time.time() - start


def celik(fine, medium, coarse, ratio=2.0):
    """Apparent order, extrapolated value and GCI_fine (Fs = 1.25) of
    three levels refined by `ratio`."""
    e21, e32 = medium - fine, coarse - medium
    if e21 == 0 or e32 == 0 or e32 / e21 <= 0:
        return {"order": None, "note": "oscillatory or exact: no estimate"}
    if abs(e32 / e21) < 1:
        # Celik's |ln|e32/e21|| would give a positive order to values that
        # move apart as the grid is refined.
        return {"order": None, "e32_over_e21": e32 / e21,
                "note": "the finer change is the larger: not in the "
                        "asymptotic range, no estimate"}
    p = abs(math.log(abs(e32 / e21))) / math.log(ratio)
    extrapolated = (ratio ** p * fine - medium) / (ratio ** p - 1)
    ea = abs((fine - medium) / fine)
    return {"order": p, "extrapolated": extrapolated,
            "ea21_pct": 100 * ea,
            "gci_fine_pct": 100 * 1.25 * ea / (ratio ** p - 1)}


def last_cycle(history_csv, steps_per_cycle, amplitude_deg, k):
    """The derivatives of a pitch run's last cycle alone, from its first
    Fourier coefficients (the rectangle rule is exact for them on a whole
    cycle of equal steps): the periodic state's values. The CLI's
    identification window also holds the earlier cycles (on the ANSR RANS
    case the first one's damping is 0.3 % (Cm) and 0.9 % (CN) off the
    later ones); its standard error covers that, but it is not the grid's
    error."""
    rows = list(csv.DictReader(
        line for line in open(history_csv) if not line.startswith("#")))
    last = rows[-steps_per_cycle:]
    t = [float(r["t"]) for r in last]
    omega = 2 * math.pi / (steps_per_cycle * (t[1] - t[0]))
    a = math.radians(amplitude_deg)
    out = {}
    for load in ("Cm", "CN"):
        c = [float(r[load]) for r in last]
        sin = sum(v * math.sin(omega * x) for v, x in zip(c, t))
        cos = sum(v * math.cos(omega * x) for v, x in zip(c, t))
        out[f"{load}_alpha"] = 2 * sin / steps_per_cycle / a
        out[f"{load}_q_plus_alphadot"] = 2 * cos / steps_per_cycle / (a * k)
    return out
