"""A straightforward NumPy re-implementation of SpringPathOptimizer.optimize
(src/spring_path_optimizer.cpp, docs/method.md): the same springs (Eq. 6, squared),
safeguarded Newton step with the Levenberg term and clamped transverse stiffness
(Eq. 7), 1-D Newton / bounded gradient step for theta (Eq. 9), backtracking on the
local spring energy, the hyperelliptic push (Eqs. 1-5, scaled overflow-free form)
split by the lever rule, the compression-spring baseline, and the three
normalisations. Vectorised over the obstacle points in each update; no spatial
index (every point is evaluated, those beyond the cut-off contribute nothing).

It is written from the method, not translated for speed: it is the peer that
benchmarks/bench_python.py times the C++ core against, and an independent check
of it (tests/test_numpy_reference.py). SI units: metres, radians.

Also here: the doorway problem of benchmarks/bench_scene.hpp (two 1000-beam scans
cast analytically against axis-aligned boxes), so Python and C++ time the same input.
"""
from __future__ import annotations

import math

import numpy as np

TINY_LENGTH = 1e-12


class Reference:
    """Parameters as in PotentialParams and OptimizerSettings (defaults: the paper's)."""

    def __init__(self, length, width, s1, s2, *, n=10.0, B=0.020, d_max=1.0, d_min=1.25,
                 normalization="active", k=3.0, iterations=30, order="sweep_major",
                 model="hyperelliptic", levenberg=1e-3, max_step=0.05, max_dtheta=0.1,
                 tolerance=1e-6, baseline_radius=0.6, baseline_k=0.05):
        self.L, self.H, self.s1, self.s2 = float(length), float(width), float(s1), float(s2)
        self.C = self.s2 - self.s1
        self.n, self.B, self.d_max, self.d_min = float(n), float(B), float(d_max), float(d_min)
        self.normalization = normalization
        self.k, self.iterations, self.order, self.model = float(k), int(iterations), order, model
        self.lam = levenberg * self.k
        self.max_step, self.max_dtheta, self.tolerance = max_step, max_dtheta, tolerance
        self.r0, self.kc = baseline_radius, baseline_k
        two_n = 2.0 * self.n
        bulge = 2.0 ** (1.0 / two_n)  # Eq. 2
        self.a, self.b, self.two_n = 0.5 * self.L * bulge, 0.5 * self.H * bulge, two_n

    # ---- Eqs. 1-5 on many points --------------------------------------------
    def push(self, P, theta, obstacles):
        """Normalised push on the object of robot 1 at P with heading theta.
        Returns (force world (2,), support forces world (2, 2), active, min d over points within the bound)."""
        e = np.array([math.cos(theta), math.sin(theta)])
        c = P - self.s1 * e
        rel = obstacles - c
        x = e[0] * rel[:, 0] + e[1] * rel[:, 1]
        y = -e[1] * rel[:, 0] + e[0] * rel[:, 1]
        u, v = x / self.a, y / self.b
        au, av = np.abs(u), np.abs(v)
        m = np.maximum(au, av)
        within = m <= 1.0 + self.d_min          # beyond: d >= m - 1 > d_min
        x, u, v, au, av, m = x[within], u[within], v[within], au[within], av[within], m[within]
        centre = m == 0.0
        ms = np.where(centre, 1.0, m)
        r = np.minimum(au, av) / ms
        d = np.where(centre, -1.0, ms * (1.0 + r ** self.two_n) ** (1.0 / self.two_n) - 1.0)  # Eq. 3, scaled
        # Unit gradient (Eq. 5) in the scaled form: the larger ratio is 1, the other r^(2n-1).
        pr = r ** (self.two_n - 1.0)
        umax = au >= av
        gx = np.copysign(np.where(umax, 1.0, pr), u) / self.a
        gy = np.copysign(np.where(umax, pr, 1.0), v) / self.b
        gx, gy = np.where(centre, 0.0, gx), np.where(centre, 1.0, gy)
        gn = np.sqrt(gx * gx + gy * gy)
        gx, gy = gx / gn, gy / gn
        # Eq. 4
        mag = np.where(d < self.d_max, self.B / self.d_max ** 3, np.where(d <= self.d_min, self.B / d ** 3, 0.0))
        active = d <= self.d_min
        px, py = -mag * gx * active, -mag * gy * active
        half = 0.5 * self.L
        w = (np.clip(x, -half, half) - self.s1) / self.C   # lever rule: robot 2's share
        total = np.array([px.sum(), py.sum()])
        share1 = np.array([((1.0 - w) * px).sum(), ((1.0 - w) * py).sum()])
        share2 = np.array([(w * px).sum(), (w * py).sum()])
        n_active = int(active.sum())
        denom = self._denominator(n_active, len(obstacles))
        R = np.array([[e[0], -e[1]], [e[1], e[0]]])
        min_d = float(d.min()) if d.size else math.inf
        return R @ (total / denom), np.vstack([R @ (share1 / denom), R @ (share2 / denom)]), n_active, min_d

    def spring_push(self, X, obstacles):
        """The baseline: compression springs k_c (r0 - r) from points within r0 of X, normalised."""
        diff = X - obstacles
        r = np.sqrt((diff * diff).sum(axis=1))
        near = r <= self.r0
        diff, r = diff[near], r[near]
        tiny = r <= TINY_LENGTH
        rs = np.where(tiny, 1.0, r)
        dirs = np.where(tiny[:, None], np.array([0.0, 1.0]), diff / rs[:, None])
        total = (self.kc * (self.r0 - r))[:, None] * dirs
        return total.sum(axis=0) / self._denominator(int(near.sum()), len(obstacles))

    def diagnostics(self, X, theta, obstacles):
        """(push, active, min distance) at a final pose, as the model defines them (src/method/models/)."""
        if self.model == "hyperelliptic":
            force, _, active, min_d = self.push(X, theta, obstacles)
            return force, active, min_d
        if self.model == "compression_spring":  # both robots' springs: summed push, count, closest r
            ends = [X, X + self.C * np.array([math.cos(theta), math.sin(theta)])]
            r = [np.sqrt(((Y - obstacles) ** 2).sum(axis=1)) for Y in ends]
            near = np.concatenate([ri[ri <= self.r0] for ri in r])
            force = self.spring_push(ends[0], obstacles) + self.spring_push(ends[1], obstacles)
            return force, int(near.size), float(near.min()) if near.size else math.inf
        return np.zeros(2), 0, math.inf

    def _denominator(self, active, total):
        if self.normalization == "active":
            return float(active) if active > 0 else 1.0
        if self.normalization == "all_points":
            return float(total) if total > 0 else 1.0
        return 1.0

    # ---- Eqs. 6-9 -------------------------------------------------------------
    def optimize(self, P, theta, obstacles=None, rest_lengths_p=None, rest_lengths_q=None):
        P = np.array(P, dtype=float)
        th = np.array(theta, dtype=float)
        obs = np.zeros((0, 2)) if obstacles is None else np.asarray(obstacles, dtype=float).reshape(-1, 2)
        N, k, C, lam = len(P), self.k, self.C, self.lam
        heading = lambda t: np.array([math.cos(t), math.sin(t)])  # noqa: E731
        Q = lambda i: P[i] + C * heading(th[i])                     # noqa: E731  Eq. 8
        l0p = np.linalg.norm(np.diff(P, axis=0), axis=1) if rest_lengths_p is None else np.asarray(rest_lengths_p, float)
        l0q = (np.array([np.linalg.norm(Q(j + 1) - Q(j)) for j in range(N - 1)])
               if rest_lengths_q is None else np.asarray(rest_lengths_q, float))

        def energy(X, R, l0):
            e = math.hypot(*(X - R)) - l0
            return 0.5 * k * e * e

        def local_energy(i, Pi, ti):
            Qi = Pi + C * heading(ti)
            return (energy(Pi, P[i - 1], l0p[i - 1]) + energy(Pi, P[i + 1], l0p[i])
                    + energy(Qi, Q(i - 1), l0q[i - 1]) + energy(Qi, Q(i + 1), l0q[i]))

        def add_spring(X, R, l0, g, H):
            diff = X - R
            l = math.hypot(*diff)
            if l < TINY_LENGTH:
                H += k * np.eye(2)
                return
            u = diff / l
            g += k * (l - l0) * u
            uu = np.outer(u, u)
            H += k * (uu + max(0.0, 1.0 - l0 / l) * (np.eye(2) - uu))

        def angular(Pi, e, R, l0):
            dQ = np.array([-C * e[1], C * e[0]])
            diff = Pi + C * e - R
            l = math.hypot(*diff)
            if l < TINY_LENGTH:
                return 0.0, k * C * C
            u = diff / l
            ldot = u @ dQ
            lddot = (C * C - ldot * ldot) / l - C * (u @ e)
            return k * (l - l0) * ldot, k * (ldot * ldot + (l - l0) * lddot)

        def clip(x, lim):
            return min(max(x, -lim), lim)

        def update(i):
            P0, th0 = P[i].copy(), th[i]
            g, H = np.zeros(2), lam * np.eye(2)
            add_spring(P0, P[i - 1], l0p[i - 1], g, H)
            add_spring(P0, P[i + 1], l0p[i], g, H)
            det = H[0, 0] * H[1, 1] - H[0, 1] * H[1, 0]
            dP = np.array([-(H[1, 1] * g[0] - H[0, 1] * g[1]) / det, -(H[0, 0] * g[1] - H[1, 0] * g[0]) / det])
            if np.linalg.norm(dP) > self.max_step:
                dP *= self.max_step / np.linalg.norm(dP)
            e0 = heading(th0)
            a1, a2 = angular(P0 + dP, e0, Q(i - 1), l0q[i - 1])
            b1, b2 = angular(P0 + dP, e0, Q(i + 1), l0q[i])
            d1, d2 = a1 + b1, a2 + b2
            dth = clip(-d1 / d2 if d2 > lam * C * C else -d1 / (k * C * C), self.max_dtheta)
            u0 = local_energy(i, P0, th0)
            alpha, halvings = 1.0, 0
            while local_energy(i, P0 + alpha * dP, th0 + alpha * dth) > u0:
                halvings += 1
                if halvings > 30:
                    alpha = 0.0
                    break
                alpha *= 0.5
            P1, th1 = P0 + alpha * dP, th0 + alpha * dth
            if self.model in ("hyperelliptic", "compression_spring"):
                if self.model == "hyperelliptic":
                    _, shares, _, _ = self.push(P1, th1, obs)
                    f1, f2 = shares[0], shares[1]
                else:
                    f1 = self.spring_push(P1, obs)
                    f2 = self.spring_push(P1 + C * heading(th1), obs)
                if np.linalg.norm(f1) > self.max_step:
                    f1 = f1 * (self.max_step / np.linalg.norm(f1))
                t = np.array([-math.sin(th1), math.cos(th1)])
                P1 = P1 + f1
                th1 = th1 + clip((f2 @ t) / C, self.max_dtheta)
            P[i], th[i] = P1, th1
            return max(np.linalg.norm(P1 - P0), C * abs(th1 - th0))

        updates = sweeps = 0
        last = 0.0
        if N > 2:
            if self.order == "sweep_major":
                for _ in range(self.iterations):
                    move = 0.0
                    for i in range(1, N - 1):
                        move = max(move, update(i))
                        updates += 1
                    sweeps += 1
                    last = move
                    if move <= self.tolerance:
                        break
            else:
                for i in range(1, N - 1):
                    move = 0.0
                    for _ in range(self.iterations):
                        move = update(i)
                        updates += 1
                        if move <= self.tolerance:
                            break
                    last = max(last, move)
                sweeps = self.iterations
        Qs = np.array([Q(i) for i in range(N)])
        pushes = [self.diagnostics(P[i], th[i], obs) for i in range(N)]
        energy_total = sum(energy(P[j + 1], P[j], l0p[j]) + energy(Qs[j + 1], Qs[j], l0q[j]) for j in range(N - 1))
        min_d = np.array([p[2] for p in pushes])
        return {
            "P": P, "theta": th, "Q": Qs,
            "repulsion": np.array([p[0] for p in pushes]),
            "min_distance": min_d, "active_points": max(p[1] for p in pushes),
            "updates": updates, "sweeps": sweeps, "spring_energy": energy_total,
            "max_move_last_sweep": last, "converged": last <= self.tolerance,
            "smallest_distance": float(min_d.min()),
        }


# ---- the doorway problem of benchmarks/bench_scene.hpp ---------------------------

DOORWAY_BOXES = [  # (x0, y0, x1, y1) [m]
    (-1.7, -1.7, 7.7, -1.5), (-1.7, 7.5, 7.7, 7.7), (-1.7, -1.5, -1.5, 7.5), (7.5, -1.5, 7.7, 7.5),  # walls
    (2.9, -1.5, 3.1, 2.3), (2.9, 3.7, 3.1, 7.5),                                                    # door
    (-1.5, 3.8, 2.9, 4.0),                                                                          # room's top wall
]


def scan(origin, beams=1000, range_max=4.0, boxes=DOORWAY_BOXES):
    """Returns of a 360-degree scan (beam k at -pi + 2 pi k / beams) against axis-aligned boxes (slab method)."""
    ang = -math.pi + 2.0 * math.pi * np.arange(beams) / beams
    d = np.c_[np.cos(ang), np.sin(ang)]
    o = np.asarray(origin, float)
    best = np.full(beams, np.inf)
    with np.errstate(divide="ignore", invalid="ignore"):
        for x0, y0, x1, y1 in boxes:
            t0, t1 = np.zeros(beams), np.full(beams, range_max)
            hit = np.ones(beams, bool)
            for ax, lo, hi in ((0, x0, x1), (1, y0, y1)):
                par = np.abs(d[:, ax]) < 1e-15
                hit &= ~(par & ((o[ax] < lo) | (o[ax] > hi)))
                ta, tb = (lo - o[ax]) / d[:, ax], (hi - o[ax]) / d[:, ax]
                lo_t, hi_t = np.where(par, -np.inf, np.minimum(ta, tb)), np.where(par, np.inf, np.maximum(ta, tb))
                t0, t1 = np.maximum(t0, lo_t), np.minimum(t1, hi_t)
            hit &= t0 <= t1
            best = np.where(hit, np.minimum(best, t0), best)
    ok = np.isfinite(best)
    return o + best[ok, None] * d[ok]


def doorway_problem(N=30, beams=1000):
    """(P (N, 2), theta (N,), obstacles (M, 2), params) as bench::doorway_problem: L = 2, H = 0.4, s = +-0.75."""
    e = np.array([math.cos(math.pi / 4), math.sin(math.pi / 4)])
    s1, s2 = -0.75, 0.75
    centres = (6.0 * np.arange(N) / (N - 1))[:, None] * np.array([1.0, 1.0])
    P = centres + s1 * e
    theta = np.full(N, math.pi / 4)
    sc = np.array([1.8, 1.8])
    obstacles = np.vstack([scan(sc + s1 * e, beams), scan(sc + s2 * e, beams)])
    return P, theta, obstacles, dict(length=2.0, width=0.4, s1=s1, s2=s2)
