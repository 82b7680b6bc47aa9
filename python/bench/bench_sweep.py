"""Benchmarks of the Python package (run by hand, never as a timed test; figures in the
README): the GIL released by two threads, the runner's throughput against the seatsim CLI, and
a sweep on a Dask LocalCluster against local threads.

usage: python bench_sweep.py SEATSIM [CASES]
"""
import os
import subprocess
import sys
import threading
import time

import seat_vibration_fmu as svf


def best(f, repeat=3):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def main():
    seatsim = sys.argv[1]
    n_cases = int(sys.argv[2]) if len(sys.argv) > 2 else 200
    cores = os.cpu_count()
    case = svf.Case(kind="semi-active", duration=60.0)

    one = best(lambda: svf.run(case))
    def two_threads():
        ts = [threading.Thread(target=svf.run, args=(case,)) for _ in range(2)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()
    both = best(two_threads)
    print(f"GIL: one 60 s semi-active run {one:.3f} s; two in two threads {both:.3f} s "
          f"({both / one:.2f} x one run, on {cores} cores)")

    long = svf.Case(kind="semi-active", duration=240.0)
    py = best(lambda: svf.run(long))
    # The same work in the CLI: one case, its criteria and ISO 2631-1 figures (and a process).
    cli = best(lambda: subprocess.run(
        [seatsim, "iso7096", "--fmu-dir", svf.data_dir(), "--kind", "semi-active",
         "--duration", "240"], check=True, capture_output=True))
    print(f"throughput, one thread, semi-active 240 s: Python run {240 / py:.0f} simulated s per s, "
          f"the CLI (`seatsim iso7096`, its process start included) {240 / cli:.0f}: "
          f"Python / CLI {cli / py:.2f}")

    cases = [svf.Case(kind=svf.KINDS[i % 3], spectral_class=3 + i % 4, body_mass=55.0 + i % 44,
                      duration=20.0) for i in range(n_cases)]
    local = best(lambda: svf.sweep(cases), repeat=2)
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        svf.sweep(cases[:4], client=client)  # workers import the package once
        dask = best(lambda: svf.sweep(cases, client=client), repeat=2)
        tasks = len(cases) / max(1, len(cases) // (4 * 2))
        # Per worker against the CLI per thread: Table 1's 18 cases, 62 s each, both on 2.
        table = [svf.Case(kind=k, spectral_class=c, body_mass=m, duration=62.0)
                 for k in svf.KINDS for c in (3, 5, 6) for m in (55.0, 98.0)]
        dask_table = best(lambda: svf.sweep(table, client=client), repeat=2)
    print(f"sweep of {n_cases} cases of 20 s: local threads {local:.2f} s, LocalCluster (2 "
          f"workers) {dask:.2f} s: {dask / local:.2f} x; {n_cases / dask:.1f} cases per s, "
          f"about {tasks:.0f} cases per task")
    cli_table = best(lambda: subprocess.run(
        [seatsim, "table1", "--fmu-dir", svf.data_dir(), "--duration", "62", "--threads", "2",
         "--out", os.path.join(os.environ.get("TMPDIR", "/tmp"), "bench-table1")],
        check=True, capture_output=True), repeat=2)
    print(f"Table 1 at 62 s (18 cases) on 2: LocalCluster {dask_table:.2f} s, `seatsim table1 "
          f"--threads 2` {cli_table:.2f} s: per worker {cli_table / dask_table:.2f} x the CLI's per "
          f"thread ({18 * 62 / dask_table / 2:.0f} and {18 * 62 / cli_table / 2:.0f} simulated s "
          f"per s each)")


if __name__ == "__main__":
    main()
