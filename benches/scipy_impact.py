#!/usr/bin/env python3
"""scipy's solve_ivp (DOP853, terminal events) on the Hertz impact of the benchmark.

Same scene as benches/impact.rs: gamma-Al2O3 granule, d = 1.8 mm, rho = 1040 kg/m3,
E = 14.5 GPa, nu = 0.25, rigid wall, v = 2 m/s. Two events (maximum overlap, then
separation). Prints the loosest rtol of a scan that reaches |de| <= 1e-8 and
|dt_c|/t_c <= 1e-8, and the median time per impact over repeats.

    python3 benches/scipy_impact.py        (installs scipy with pip if missing)
"""
import math
import statistics
import subprocess
import sys
import time

try:
    import numpy as np
    from scipy.integrate import solve_ivp
except ImportError:
    subprocess.check_call([sys.executable, "-m", "pip", "install", "-q", "scipy"])
    import numpy as np
    from scipy.integrate import solve_ivp

R = 0.9e-3
E_STAR = 2.0 * 14.5e9 / (1.0 - 0.25**2)
M = math.pi / 6.0 * (1.8e-3) ** 3 * 1040.0
V0 = 2.0
C = 2.0 / 3.0 * E_STAR * math.sqrt(R)
S_MAX = (15.0 * M * V0**2 / (8.0 * E_STAR * math.sqrt(R))) ** 0.4
T_C = 3.784699280286786 * (M**2 / (V0 * R * E_STAR**2)) ** 0.2


def rhs(_t, y):
    s = y[0]
    return [y[1], -C * (s if s > 0.0 else 0.0) ** 1.5 / M]


def max_overlap(_t, y):
    return y[1]


max_overlap.terminal = True
max_overlap.direction = -1


def separation(_t, y):
    return y[0]


separation.terminal = True
separation.direction = -1


def impact(rtol):
    """Loading to the maximum, then unloading to separation (restart at the event)."""
    atol = [rtol * S_MAX, rtol * V0]
    a = solve_ivp(rhs, (0.0, 2.0 * T_C), [0.0, V0], method="DOP853", rtol=rtol, atol=atol, events=max_overlap)
    t1 = a.t_events[0][0]
    y1 = a.y_events[0][0]
    b = solve_ivp(rhs, (t1, 3.0 * T_C), y1, method="DOP853", rtol=rtol, atol=atol, events=separation)
    t2 = b.t_events[0][0]
    v2 = b.y_events[0][0][1]
    return -v2 / V0, t2, a.nfev + b.nfev


def impact_curve(rtol, n=200):
    """The same impact with dense output, and the 200-point curve (t, s, F) of the
    response at equal times from contact to separation."""
    atol = [rtol * S_MAX, rtol * V0]
    a = solve_ivp(rhs, (0.0, 2.0 * T_C), [0.0, V0], method="DOP853", rtol=rtol, atol=atol,
                  events=max_overlap, dense_output=True)
    t1 = a.t_events[0][0]
    b = solve_ivp(rhs, (t1, 3.0 * T_C), a.y_events[0][0], method="DOP853", rtol=rtol, atol=atol,
                  events=separation, dense_output=True)
    t2 = b.t_events[0][0]
    t = np.linspace(0.0, t2, n)
    load = t <= t1
    s = np.concatenate([a.sol(t[load])[0], b.sol(t[~load])[0]])
    force = C * np.clip(s, 0.0, None) ** 1.5
    return -b.y_events[0][0][1] / V0, t2, t, s, force


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 200
    for rtol in [1e-7, 3e-8, 1e-8, 3e-9, 1e-9, 3e-10, 1e-10, 1e-11]:
        e, tc, nfev = impact(rtol)
        de, dtc = abs(e - 1.0), abs(tc / T_C - 1.0)
        if de <= 1e-8 and dtc <= 1e-8:
            break
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        impact(rtol)
        times.append(time.perf_counter() - t0)
    med = statistics.median(times)
    print(f"scipy {__import__('scipy').__version__} solve_ivp DOP853 rtol {rtol:.0e}: |de| {de:.2e}, |dtc| {dtc:.2e}, "
          f"{nfev} RHS evaluations, median {med * 1e3:.3f} ms per impact over {repeats} runs")
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        impact_curve(rtol)
        times.append(time.perf_counter() - t0)
    med = statistics.median(times)
    print(f"scipy solve_ivp DOP853 rtol {rtol:.0e} with dense output and the 200-point curve (t, s, F): "
          f"median {med * 1e3:.3f} ms per impact over {repeats} runs")


if __name__ == "__main__":
    main()
