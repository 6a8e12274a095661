"""Writes a sweep folder of three synthetic runs with known critical times for the
`vesicle critical-times` tests: DIR/a (stopped at K0 = -20; min K passes -5, -10, -20 at
t = 2, 3, 4), DIR/b (equilibrium, min K never below -3: T = inf), DIR/c (still running: open),
DIR/d (reached t_max: end_time with t_end = 0, T = inf), DIR/e (end_time of t_end = 4: open).
With --check FILE instead: FILE must be the CSV `vesicle critical-times DIR --K0 -5,-10,-20`
writes for them."""
import json
import os
import sys

EXPECTED_CSV = """Re,kappa,T,level,K0
3,0.02,2,3,-5
3,0.02,3,3,-10
3,0.02,4,3,-20
0.1,0.5,inf,3,-5
0.1,0.5,inf,3,-10
0.1,0.5,inf,3,-20
1,0.1,inf,3,-5
1,0.1,inf,3,-10
1,0.1,inf,3,-20
"""
if sys.argv[1] == "--check":
    with open(sys.argv[2], encoding="utf-8") as f:
        got = f.read()
    sys.exit(0 if got == EXPECTED_CSV else f"{sys.argv[2]}: expected\n{EXPECTED_CSV}got\n{got}")

root = sys.argv[1]
runs = {
    "a": (3, 0.02, 0.02, "critical_time", [-1, -4, -6, -12, -25]),
    "b": (0.1, 0.5, 0.5, "equilibrium", [-1, -2, -3, -3, -3]),
    "c": (1, 0.02, 0.5, None, [-1, -2]),
    "d": (1, 0.1, 0.1, "end_time", [-1, -2, -3, -3, -3]),
    "e": (3, 0.1, 0.1, "end_time", [-1, -2, -3, -3, -3]),
}
for name, (re_, k1, k2, reason, K_min) in runs.items():
    t_end = 4.0 if name == "e" else 0.0
    folder = os.path.join(root, name)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "config.toml"), "w") as f:
        f.write(f"Re = {re_}\nk1 = {k1}\nk2 = {k2}\nlevel = 3\nK0 = -20.0\nt_end = {t_end}\n")
    with open(os.path.join(folder, "diagnostics.csv"), "w") as f:
        f.write("step,t,K_min\n")
        for step, K in enumerate(K_min):
            f.write(f"{step},{float(step)},{K}\n")
    if reason:
        with open(os.path.join(folder, "summary.json"), "w") as f:
            json.dump({"stop_reason": reason, "steps": len(K_min) - 1, "wall_s": 1.0}, f)
