#!/usr/bin/env python3
"""Checks that the LAMMPS scene is the baseline's (experiments/lammps/*.in).

  python3 experiments/lammps/analyze.py dump runs/lammps/settled.dump
      particle count, diameters, mass = rho*pi*d^3/6, settled bed height H/d above the floor at
      rest (y = -a): the native runner's settled_surface_height (median over 2d-wide columns of the
      top disc's top), the 95th percentile of disc tops (as the bed_state observer), and the COM.
  python3 experiments/lammps/analyze.py log runs/lammps/verify.log
      per cycle from verify.in's thermo (every 10 steps): take-off and landing phase of the bed
      (no disc touching the floor), in the paper's phase (floor at a sin(phi)), flight fraction,
      COM excursion. Theory (fully inelastic bed): take-off at sin(phi) = 1/Gamma = 0.621, phi = 38.4 deg.
"""
import math
import sys

RHO, A, DMEAN, SPC = 2500.0, 1.0e-3, 1.0e-3, 14270
GAMMA = A * (2 * math.pi * 20) ** 2 / 9.81


def dump(path):
    lines = open(path).read().splitlines()
    i = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS")))
    cols = lines[i].split()[2:]
    rows = [dict(zip(cols, map(float, l.split()))) for l in lines[i + 1:] if l.strip()]
    n = len(rows)
    d = [2 * r["radius"] for r in rows]
    merr = max(abs(r["mass"] / (RHO * math.pi * (2 * r["radius"]) ** 3 / 6) - 1) for r in rows)
    tops = sorted(r["y"] + r["radius"] + A for r in rows)  # floor at rest at y = -a
    h95 = tops[math.ceil(0.95 * n) - 1]
    # the native runner's settled_surface_height: median over 2d-wide columns of the top disc's top
    W = 50 * DMEAN
    nb = max(1, int(W / (2 * DMEAN)))
    top = [-math.inf] * nb
    for r in rows:
        b = min(max(int(r["x"] / W * nb), 0), nb - 1)
        top[b] = max(top[b], r["y"] + r["radius"] + A)
    top = sorted(t for t in top if math.isfinite(t))
    hsurf = top[len(top) // 2]
    m = sum(r["mass"] for r in rows)
    com = sum(r["mass"] * (r["y"] + A) for r in rows) / m
    print(f"particles {n}; d in [{min(d)*1e3:.4f}, {max(d)*1e3:.4f}] mm, mean {sum(d)/n*1e3:.4f} mm")
    print(f"mass vs rho*pi*d^3/6: max relative error {merr:.2e}; total {m:.6e} kg")
    print(f"settled surface height (median of 2d-column tops, as the native runner) H/d = {hsurf/DMEAN:.2f}")
    print(f"95th percentile of disc tops above the floor {h95/DMEAN:.2f} d; "
          f"max top {tops[-1]/DMEAN:.2f} d; COM {com/DMEAN:.2f} d (2*COM = {2*com/DMEAN:.2f} d)")
    return n, merr, hsurf / DMEAN


def log(path):
    head, rows = None, []
    for l in open(path):
        w = l.split()
        if w[:1] == ["Step"]:
            head = w
            continue
        if head and len(w) == len(head):
            try:
                rows.append(dict(zip(head, map(float, w))))
            except ValueError:
                head = None
    # only the shaking part (rows with the phase column); a run's first row repeats the last one
    seen, shake = set(), []
    for r in rows:
        if "v_phase" in r and r["Step"] not in seen:
            seen.add(r["Step"])
            shake.append(r)
    rows = shake
    if not rows:
        sys.exit("no thermo rows with v_phase (shaking) in " + path)
    s0 = rows[0]["Step"] - round(rows[0]["v_phase"] / 360 * SPC)
    ncyc = int((rows[-1]["Step"] - s0) // SPC)
    theory = math.degrees(math.asin(1 / GAMMA))
    print(f"Gamma = {GAMMA:.3f}; inelastic take-off theory phi = {theory:.1f} deg")
    out = []
    for c in range(ncyc):
        cyc = [r for r in rows if s0 + c * SPC <= r["Step"] < s0 + (c + 1) * SPC]
        if len(cyc) < 2:
            continue
        # paper phase: floor y = -a cos(theta) = a sin(theta - 90 deg)
        ph = [((r["Step"] - s0 - c * SPC) / SPC * 360 - 90) % 360 for r in cyc]
        air = [r["c_nfloor"] == 0 for r in cyc]
        frac = sum(air) / len(air)
        # longest run of samples with no floor contact (cyclic)
        best, start, k = 0, None, 0
        seq = air + air
        for i, a in enumerate(seq):
            k = k + 1 if a else 0
            if k > best and k <= len(air):
                best, start = k, i - k + 1
        t_off = ph[start % len(ph)] if best else float("nan")
        t_land = ph[(start + best) % len(ph)] if best else float("nan")
        com = [r["v_com_over_d"] for r in cyc]
        pp = [r["v_pairs_per_particle"] for r in cyc if "v_pairs_per_particle" in r]
        cont = f", pair contacts per particle {sum(pp)/len(pp):.3f} (cycle mean)" if pp else ""
        print(f"cycle {c}: take-off {t_off:6.1f} deg, landing {t_land:6.1f} deg, in flight {100*frac:5.1f} % "
              f"of the cycle, COM above floor {min(com):.2f}..{max(com):.2f} d, "
              f"max floor contacts {max(r['c_nfloor'] for r in cyc):.0f}{cont}, atoms {cyc[-1]['Atoms']:.0f}")
        out.append((t_off, frac))
    return out


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("dump", "log"):
        sys.exit(__doc__)
    (dump if sys.argv[1] == "dump" else log)(sys.argv[2])
