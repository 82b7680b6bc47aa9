"""Benchmarks of the Python package (run by hand, never as a timed test; figures in the
README and docs/python.md): the GIL released by two threads, the runner against the seatsim
CLI, a sweep on a Dask LocalCluster against local threads, and a Dask worker's throughput
against the CLI's thread.

Each comparison is paired: its two sides run alternately, REPEATS times, and the ratio
printed is the median of the pairs' ratios (a shared VM's speed drifts by 20 % from one
second to the next; pairing cancels most of it). Times are the pairs' medians.

usage: python bench_sweep.py SEATSIM [CASES] [REPEATS]
"""
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time

import seat_vibration_fmu as svf


def timed(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


def paired(a, b, repeats):
    """Median time of `a`, of `b`, and the median of the ratios b / a over alternate runs."""
    ta, tb = [], []
    for _ in range(repeats):
        ta.append(timed(a))
        tb.append(timed(b))
    ratio = statistics.median(y / x for x, y in zip(ta, tb))
    return statistics.median(ta), statistics.median(tb), ratio


def cli(seatsim, *args):
    return lambda: subprocess.run([seatsim, *args, "--fmu-dir", svf.data_dir()], check=True,
                                  capture_output=True)


def main():
    seatsim = sys.argv[1]
    n_cases = int(sys.argv[2]) if len(sys.argv) > 2 else 200
    repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    out = tempfile.mkdtemp(prefix="bench-table1-")
    cores = os.cpu_count()
    print(f"{cores} cores, {repeats} pairs per comparison")

    case = svf.Case(kind="semi-active", duration=60.0)
    svf.run(case)  # the system unpacked once

    def two_threads():
        ts = [threading.Thread(target=svf.run, args=(case,)) for _ in range(2)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()

    one, both, r = paired(lambda: svf.run(case), two_threads, repeats)
    print(f"GIL: one 60 s semi-active run {one:.3f} s; two in two threads {both:.3f} s: "
          f"{r:.2f} x one run")

    long = svf.Case(kind="semi-active", duration=240.0)
    # The same work in the CLI: one case, its criteria and ISO 2631-1 figures (and a process).
    py, cl, r = paired(lambda: svf.run(long),
                       cli(seatsim, "iso7096", "--kind", "semi-active", "--duration", "240"),
                       repeats)
    print(f"one thread, semi-active 240 s: Python run {240 / py:.0f} simulated s per s, the CLI "
          f"(`seatsim iso7096`, its process start included) {240 / cl:.0f}: Python {r:.2f} x "
          f"the CLI's speed")

    cases = [svf.Case(kind=svf.KINDS[i % 3], spectral_class=3 + i % 4, body_mass=55.0 + i % 44,
                      duration=20.0) for i in range(n_cases)]
    # Table 1's 18 cases at 182 s: long enough that the CLI's start is a small part.
    table = [svf.Case(kind=k, spectral_class=c, body_mass=m, duration=182.0)
             for k in svf.KINDS for c in (3, 5, 6) for m in (55.0, 98.0)]
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        svf.sweep(table, client=client)  # each worker imports the package, unpacks the systems
        local, dask, r = paired(lambda: svf.sweep(cases),
                                lambda: svf.sweep(cases, client=client), repeats)
        tasks = len(svf.batches_of(cases, 2))
        print(f"sweep of {n_cases} cases of 20 s: local threads {local:.2f} s, LocalCluster (2 "
              f"workers) {dask:.2f} s: {r:.2f} x; {n_cases / dask:.1f} cases per s, "
              f"{tasks} tasks")
        study, table1, r = paired(
            lambda: svf.sweep(table, client=client),
            cli(seatsim, "table1", "--duration", "182", "--threads", "2", "--out", out),
            repeats)
    print(f"Table 1 at 182 s (18 cases) on 2: LocalCluster {study:.2f} s, `seatsim table1 "
          f"--threads 2` {table1:.2f} s: per worker {r:.2f} x the CLI's per thread "
          f"({18 * 182 / study / 2:.0f} and {18 * 182 / table1 / 2:.0f} simulated s per s each), "
          f"{len(svf.batches_of(table, 2))} tasks")


if __name__ == "__main__":
    main()
