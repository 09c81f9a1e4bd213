"""optimize_batch and run_batch from Python: bit-identical to the serial calls
for any thread count, errors name the problem, the GIL is released."""
import threading
import time

import numpy as np
import pytest

import hyperspring as hs


def problems(count, seed=3):
    rng = np.random.default_rng(seed)
    out = []
    for c in range(count):
        n = 5 + c % 20
        P = np.cumsum(rng.uniform(0.1, 0.4, (n, 2)), axis=0)
        th = np.full(n, np.arctan2(*(P[-1] - P[0])[::-1]))
        obs = P[rng.integers(0, n, 50)] + rng.uniform(-1, 1, (50, 2))
        out.append((P, th, obs))
    return out


def opt():
    return hs.SpringPathOptimizer(hs.HyperellipticPotential(2.0, 0.4, robot_distance=1.5))


@pytest.mark.parametrize("threads", [0, 1, 2, 5])
def test_optimize_batch_matches_serial_bitwise(threads):
    o, ps = opt(), problems(23)
    batch = hs.method.optimize_batch(o, ps, threads=threads)
    assert len(batch) == len(ps)
    for r, (P, th, obs) in zip(batch, ps):
        s = o.optimize(P, th, obs)
        assert r.P.tobytes() == s.P.tobytes() and r.theta.tobytes() == s.theta.tobytes()
        assert r.repulsion.tobytes() == s.repulsion.tobytes() and r.spring_energy == s.spring_energy


def test_optimize_batch_accepts_short_and_long_tuples():
    o = opt()
    P, th, obs = problems(1)[0]
    rest = np.linalg.norm(np.diff(P, axis=0), axis=1)
    a, b, c = hs.method.optimize_batch(o, [(P, th), (P, th, None), (P, th, obs, rest, None)])
    assert a.P.tobytes() == o.optimize(P, th).P.tobytes() == b.P.tobytes()
    assert c.P.tobytes() == o.optimize(P, th, obs, rest_lengths_p=rest).P.tobytes()


def test_optimize_batch_bad_input():
    o = opt()
    P, th, obs = problems(1)[0]
    with pytest.raises(ValueError, match=r"problems\[1\]: theta must have one entry per pathway point"):
        hs.method.optimize_batch(o, [(P, th), (P, th[:2])])
    with pytest.raises(ValueError, match=r"problems\[0\]\.P must have shape \(N, 2\)"):
        hs.method.optimize_batch(o, [(np.zeros((3, 3)), th)])
    with pytest.raises(ValueError, match="must be .P, theta."):
        hs.method.optimize_batch(o, [(P,)])
    with pytest.raises(TypeError, match=r"problems\[0\] must be a tuple"):
        hs.method.optimize_batch(o, [3.0])
    with pytest.raises(ValueError, match="threads must be >= 0"):
        hs.method.optimize_batch(o, [(P, th)], threads=-1)


def test_optimize_batch_releases_the_gil():
    o = opt()
    big = problems(40, seed=5)
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=ticker)
    t.start()
    try:
        t0 = time.perf_counter()
        for _ in range(3):
            hs.method.optimize_batch(o, big, threads=1)
        t1 = time.perf_counter()
    finally:
        stop.set()
        t.join()
    assert sum(t0 <= x <= t1 for x in ticks) >= 3  # the ticker ran while the batch did


def test_run_batch_matches_simulate():
    import pathlib

    from hyperspring.scenario import load_scenario

    root = pathlib.Path(__file__).resolve().parent.parent
    scene = load_scenario(root / "scenarios" / "doorway.yaml").with_overrides(quick=True).scene()
    scene.simulation.timeout = 3.0
    single = hs.sim.simulate(scene)
    batch = hs.sim.run_batch([scene, scene, scene], threads=2)
    assert [r.hash() for r in batch] == [single.hash()] * 3
    with pytest.raises(ValueError, match="threads must be >= 0"):
        hs.sim.run_batch([scene], threads=-1)
