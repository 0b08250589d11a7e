#!/usr/bin/python3
"""The hunting sweep done with numpy/scipy, timed against `dynalist hunt` as whole processes.

Same work per speed as `dynalist hunt` (docs/hunting.md, METHOD.md): build the truck at V from
Table 1, segment 1 (its 12 complex modes, scipy.linalg.eig = LAPACK dggev on the 12 x 12 state
pencil, sorted by modulus), segment 2 (keep all 12), segment 3 (T^T A T per instance in the
real basis (Re psi, Im psi), G elimination, the 28 x 28 pencil solved by dggev with right
eigenvectors, infinite roots dropped, eigenvectors rebuilt from the velocity half on the 18
spatial coordinates and normalised, roots sorted by descending modulus), one thread.

Usage:
  tools/bench-hunt-numpy.py [--speeds FROM:TO:STEP]
      the numpy sweep once (default 100:1099:1, the 1000 speeds of docs/performance.md), its
      time and first unstable grid speed;
  tools/bench-hunt-numpy.py --versus build/dynalist [OTHER/dynalist ...] [--rounds R]
      R rounds (default 7), each timing, as whole processes one after the other, this script's
      numpy sweep and `DYNALIST hunt legacy/tvs14-vehicle.json --speeds FROM:TO:STEP --json OUT`
      for every DYNALIST given; prints each side's minimum, median and maximum wall time (and
      CPU time, user + system) and the ratios of the medians. On a shared machine whose speed drifts within minutes only
      interleaved rounds compare.
"""
import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import scipy.linalg

# Table 1
MW, IW, MT, IT, MB, IB = 60.0, 290.0, 250.0, 2800.0, 1700.0, 1.85e6
C1, K1, C2, K2, C3, K3, C4, K4 = 0.0, 5e5, 0.0, 3e7, 1550.0, 17500.0, 0.0, 5e6
L, A, B2, LAM, R0, F = 41.5, 2.5, 8.0, 0.025, 1.33, 3e6
B = B2 / 2


def suspension(m, lat, yaw, sec_lat, sec_yaw):
    for yw, pw, sign in ((0, 1, 1.0), (4, 5, -1.0)):
        m[yw, yw] += lat; m[yw, 2] -= lat; m[2, yw] -= lat
        m[yw, 3] -= sign * lat * B; m[3, yw] -= sign * lat * B
        m[pw, pw] += yaw; m[pw, 3] -= yaw; m[3, pw] -= yaw
    m[2, 2] += 2 * lat + sec_lat
    m[3, 3] += 2 * yaw + 2 * lat * B * B + sec_yaw
    m[2, 6] -= sec_lat; m[6, 2] -= sec_lat; m[6, 6] += sec_lat
    m[3, 7] -= sec_yaw; m[7, 3] -= sec_yaw; m[7, 7] += sec_yaw


def truck(v):
    m = np.diag([MW, IW, MT, IT, MW, IW, 0.0, 0.0])
    c = np.zeros((8, 8)); k = np.zeros((8, 8))
    suspension(c, C1, C2, C3, C4)
    suspension(k, K1, K2, K3, K4)
    for w in (0, 4):
        c[w, w] += 2 * F / v
        c[w + 1, w + 1] += 2 * F * A * A / v
        k[w, w + 1] += -2 * F
        k[w + 1, w] += 2 * F * A * LAM / R0
    phi = np.zeros((8, 8))
    phi[6, 0] = phi[7, 1] = 1.0
    for j in range(6):
        phi[j, j + 2] = 1.0
    return m, c, k, phi


def state(m, c, k):
    n = m.shape[0]
    z = np.zeros((n, n))
    return np.block([[c, m], [m, z]]), np.block([[k, z], [z, -m]])


def segment1(m, c, k, phi, ncon_rigs):
    mo, co, ko = (phi.T @ x @ phi for x in (m, c, k))
    f = slice(ncon_rigs, None)
    a, b = state(mo[f, f], co[f, f], ko[f, f])
    lam, vec = scipy.linalg.eig(-b, a)
    order = sorted(range(len(lam)), key=lambda j: (round(abs(lam[j]), 10), lam[j].imag >= 0))
    return (mo, co, ko), lam[order], vec[:, order]


def real_basis(lam, vec):
    """Columns (Re phi, Im phi) for each conjugate pair, phi for a real mode."""
    cols, j = [], 0
    while j < len(lam):
        if abs(lam[j].imag) > 0 and j + 1 < len(lam):
            cols += [vec[:, j].real, vec[:, j].imag]
            j += 2
        else:
            cols.append(vec[:, j].real)
            j += 1
    return np.array(cols).T


def synthesize(v, body_ordered):
    m, c, k, phi_t = truck(v)
    (mo, co, ko), lam, vec = segment1(m, c, k, phi_t, 2)
    psi = real_basis(lam, vec)  # 12 x 12, rows [velocity half (6) ; displacement half (6)]
    nfree, nm = 6, psi.shape[1]
    # component pencils in w_c = [v_nf ; x_nf ; eta]
    comps = []
    for (mo_, co_, ko_, nnf, ps) in ((mo, co, ko, 2, psi), body_ordered + (2, None),
                                     (mo, co, ko, 2, psi)):
        n = mo_.shape[0]
        mm = 0 if ps is None else ps.shape[1]
        t = np.zeros((2 * n, 2 * nnf + mm))
        t[:nnf, :nnf] = np.eye(nnf)
        t[n:n + nnf, nnf:2 * nnf] = np.eye(nnf)
        if ps is not None:
            t[nnf:n, 2 * nnf:] = ps[:nfree]
            t[n + nnf:, 2 * nnf:] = ps[nfree:]
        a, b = state(mo_, co_, ko_)
        comps.append((t.T @ a @ t, t.T @ b @ t, nnf, mm))
    # constraints: G_o = G blockdiag(PHI), columns to vector B order, q_d = -G_d^-1 G_i q_i
    g = np.zeros((4, 18))
    g[0, 6], g[0, 8], g[0, 9] = 1, -1, -L
    g[1, 7], g[1, 9] = 1, -1
    g[2, 8], g[2, 9], g[2, 16] = -1, L, 1
    g[3, 9], g[3, 17] = -1, 1
    phis = scipy.linalg.block_diag(phi_t, np.eye(2), phi_t)
    go = g @ phis
    iarang = [1, 2, 7, 8, 9, 10, 11, 12, 5, 6, 3, 4, 13, 14, 15, 16, 17, 18]
    gb = np.zeros_like(go)
    gb[:, np.array(iarang) - 1] = go
    dep = -np.linalg.solve(gb[:, :4], gb[:, 4:])  # q_d in terms of q_i (vector B 5..18)
    # every ordered coordinate (vector A) in terms of the independent ones
    qa = np.zeros((18, 14))
    for j in range(18):
        pos = iarang[j] - 1
        qa[j] = dep[pos] if pos < 4 else np.eye(14)[pos - 4]
    nonfree_a = [0, 1, 8, 9, 10, 11]  # vector A positions of non-free coordinates
    indep_nf = [i for i in range(14) if np.any(qa[nonfree_a, i])]  # columns of q_i
    nin = len(indep_nf)
    total_modes = sum(cm[3] for cm in comps)
    size = 2 * nin + total_modes
    a_s, b_s = np.zeros((size, size)), np.zeros((size, size))
    offsets_a = [0, 8, 10]
    eta0 = 2 * nin
    maps = []
    for (ac, bc, nnf, mm), oa in zip(comps, offsets_a):
        r = qa[oa:oa + nnf][:, indep_nf]  # instance non-free coords from the independent ones
        tc = np.zeros((2 * nnf + mm, size))
        tc[:nnf, :nin] = r
        tc[nnf:2 * nnf, nin:2 * nin] = r
        tc[2 * nnf:, eta0:eta0 + mm] = np.eye(mm)
        maps.append((tc, nnf, mm, eta0))
        eta0 += mm
        a_s += tc.T @ ac @ tc
        b_s += tc.T @ bc @ tc
    lam_s, w = scipy.linalg.eig(-b_s, a_s)
    finite = np.isfinite(lam_s)
    lam_s, w = lam_s[finite], w[:, finite]
    # transformed eigenvectors from the velocity half: u = PHI [v_nf ; Psi_v eta] / lambda
    vel = w[:nin]
    u = []
    for (tc, nnf, mm, e0), ph, ps in zip(maps, (phi_t, np.eye(2), phi_t), (psi, None, psi)):
        r = tc[:nnf, :nin]
        top = r @ vel
        if ps is not None:
            q = np.vstack([top, ps[:nfree] @ w[e0:e0 + mm]])
        else:
            q = top
        u.append(ph @ q / lam_s)
    u = np.vstack(u)
    big = np.argmax(np.abs(u), axis=0)
    u = u / u[big, np.arange(u.shape[1])]
    order = sorted(range(len(lam_s)), key=lambda j: (-round(abs(lam_s[j]), 10), lam_s[j].imag >= 0))
    return lam_s[order], u[:, order]


def grid(text):
    lo, hi, step = (float(x) for x in text.split(":"))
    return lo + step * np.arange(int(np.floor((hi - lo) / step + 1e-9)) + 1)


def timed(cmd):
    """(wall, CPU) seconds of one process: CPU is user + system time of the child."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def versus(args):
    """numpy and each dynalist as processes, alternated args.rounds times."""
    root = Path(__file__).resolve().parent.parent
    vehicle = str(root / "legacy" / "tvs14-vehicle.json")
    sides = {"numpy/scipy": [sys.executable, __file__, "--speeds", args.speeds]}
    with tempfile.TemporaryDirectory() as tmp:
        for k, exe in enumerate(args.versus):
            sides[exe] = [exe, "hunt", vehicle, "--speeds", args.speeds,
                          "--json", str(Path(tmp) / f"hunt{k}.json")]
        times = {name: [] for name in sides}
        print(f"load before: {os.getloadavg()[0]:.2f}")
        for _ in range(args.rounds):
            for name, cmd in sides.items():
                times[name].append(timed(cmd))
        print(f"load after: {os.getloadavg()[0]:.2f}")
    print(f"{args.rounds} rounds, seconds per process, speeds {args.speeds}:")
    for what, k in (("wall", 0), ("CPU", 1)):
        numpy_med = statistics.median(t[k] for t in times["numpy/scipy"])
        for name, runs in times.items():
            t = [r[k] for r in runs]
            line = (f"{what:4} {name}: min {min(t):.3f}, median {statistics.median(t):.3f}, "
                    f"max {max(t):.3f}")
            if name != "numpy/scipy":
                line += f"; ratio of medians numpy/dynalist {numpy_med / statistics.median(t):.1f}x"
            print(line)
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument("--speeds", default="100:1099:1", help="FROM:TO:STEP in ft/s")
    ap.add_argument("--versus", nargs="+", metavar="DYNALIST",
                    help="dynalist executables to time against the numpy sweep")
    ap.add_argument("--rounds", type=int, default=7)
    args = ap.parse_args()
    if args.versus:
        return versus(args)
    speeds = grid(args.speeds)
    body = tuple(x for x in (np.diag([MB, IB]), np.zeros((2, 2)), np.zeros((2, 2))))
    t0 = time.perf_counter()
    largest = [synthesize(v, body)[0].real.max() for v in speeds]
    numpy_s = time.perf_counter() - t0
    unstable = [v for v, s in zip(speeds, largest) if s > 0]
    print(f"numpy/scipy: {len(speeds)} speeds in {numpy_s * 1e3:.1f} ms "
          f"(numpy {np.__version__}, scipy {scipy.__version__}); first unstable grid speed: "
          f"{unstable[0] if unstable else 'none'} ft/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
