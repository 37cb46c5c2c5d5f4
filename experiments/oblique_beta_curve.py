#!/usr/bin/env python3
"""Tangential restitution beta = -u_t'/u_t0 of a solid sphere hitting the floor, against u_t0/v_n,
for k_t = k_n (the paper's choice) and k_t = 2/7 k_n, native backend at dt = t_c/200, mu = 1.
Prints a Markdown table (used in docs/native.md). Usage: experiments/oblique_beta_curve.py [./build/shaker]"""
import json, os, subprocess, sys, tempfile

exe = sys.argv[1] if len(sys.argv) > 1 else "./build/shaker"
R, vn = 0.5e-3, 0.1
ratios = [0.1, 0.25, 0.5, 1, 1.5, 2, 3, 4, 6, 10, 20]
rows = {}
with tempfile.TemporaryDirectory() as tmp:
    for kt in (1.0, 2.0 / 7.0):
        for q in ratios:
            ut0 = q * vn
            spec = {"particles": {"density": 2500, "list": [{"x": 0.005, "y": R + 1e-6, "d": 2 * R, "vx": ut0, "vy": -vn}]},
                    "container": {"width": 0.01, "walls": ["floor"]},
                    "materials": {"particle_particle": {"k_n": 5289, "nu_n": 8.337e-3, "k_t": 5289, "mu": 1.0},
                                  "particle_wall": {"k_n": 10580, "nu_n": 1.667e-2, "k_t": kt * 10580, "mu": 1.0}},
                    "gravity": 0, "time_step": {"fraction_of_contact_time": 0.005},
                    "run": {"settle": False, "duration": 1e-4}}
            f = os.path.join(tmp, "s.json")
            json.dump(spec, open(f, "w"))
            subprocess.run([exe, "run", f, "--quiet", "--out", tmp], check=True, stdout=subprocess.DEVNULL)
            st = json.load(open(os.path.join(tmp, "result.json")))["final_state"]
            ut1 = st["vx"][0] + st["omega"][0] * R
            rows.setdefault(q, []).append(-ut1 / ut0)
print("| u_t0/v_n | beta, k_t = k_n | beta, k_t = 2/7 k_n | gross-sliding closed form -1 + 3.5 mu (1+e_c) v_n/u_t0 |")
print("|---|---|---|---|")
for q in ratios:
    print(f"| {q:g} | {rows[q][0]:+.3f} | {rows[q][1]:+.3f} | {-1 + 3.5 * 1.808 / q:+.3f} |")
