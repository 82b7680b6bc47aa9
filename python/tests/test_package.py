"""The Python package, installed from its wheel (tests/tests/integration/python_package.rs builds
it, installs it into a fresh venv and runs these with SEATSIM naming the seatsim binary)."""

import csv
import dataclasses
import json
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np
import pytest

import seat_vibration_fmu as svf

SEATSIM = os.environ["SEATSIM"]


def test_the_package_is_installed_with_its_data():
    here = os.path.dirname(os.path.abspath(svf.__file__))
    assert "site-packages" in here, here
    for model in svf.FMUS:
        assert os.path.getsize(svf.fmu_path(model)) > 10_000, model
    for system in svf.SYSTEMS:
        assert os.path.getsize(svf.ssp_path(system)) > 10_000, system
    with pytest.raises(ValueError, match="model 'Seat': expected one of"):
        svf.fmu_path("Seat")
    with pytest.raises(ValueError, match="system 'semiactive'"):
        svf.ssp_path("semiactive")


def test_the_packaged_fmus_run_in_fmpy():
    # A user without Rust: the floor alone, then the seat FMU on it, in fmpy.
    from fmpy import simulate_fmu
    from fmpy.validation import validate_fmu

    for model in svf.FMUS:
        assert validate_fmu(svf.fmu_path(model)) == [], model
    floor = simulate_fmu(svf.fmu_path("SeatExcitation"), stop_time=5, output_interval=1e-3,
                         output=["q_s", "v_s", "a_s"])
    seat = simulate_fmu(svf.fmu_path("SemiActiveSeat"), stop_time=5, output_interval=1e-3,
                        input=floor, output=["a_1", "r"])
    assert len(seat) == 5001
    assert np.all(np.isfinite(seat["a_1"])) and np.abs(seat["a_1"]).max() > 0.1


def cli_run(case, out):
    """`seatsim run` of `case` on the package's own FMUs: its recording as arrays."""
    subprocess.run(
        [SEATSIM, "run", "--fmu-dir", svf.data_dir(), "--kind", case.kind,
         "--class", str(case.spectral_class), "--mass", repr(case.body_mass),
         "--duration", repr(case.duration), "--seed", str(case.seed), "--out", out]
        + [a for k, v in case.overrides.items() for a in ("--set", f"{k}={v!r}")],
        check=True, capture_output=True)
    with open(out) as f:
        rows = list(csv.reader(f))
    names = rows[0]
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    return {n: data[:, i] for i, n in enumerate(names)}


CASES = [
    svf.Case(kind="passive", spectral_class=3, body_mass=55.0, duration=12.0),
    svf.Case(kind="semi-active", spectral_class=5, body_mass=98.0, duration=12.0, seed=2),
    svf.Case(kind="active", spectral_class=6, body_mass=75.0, duration=12.0,
             overrides={"seat.F_c": 12.5}),
]


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.kind)
def test_run_equals_the_cli_to_the_bit(case, tmp_path):
    ours = svf.run(case)
    cli = cli_run(case, str(tmp_path / "cli.csv"))
    assert np.array_equal(ours.time, cli["time"])
    for name in ("floor.a_s", "seat.a_1", "seat.r"):
        assert np.array_equal(ours.signals[name], cli[name]), name
    # The same records, the same figures: criteria() on the CLI's arrays is the run's.
    again = svf.criteria(cli["time"], cli["floor.a_s"], cli["seat.a_1"], cli["seat.r"])
    assert again == ours.criteria
    assert 0.1 < ours["tfe_z"] < 1.5 and 0.0 < ours["s_tz"] < 0.2


def test_record_gives_more_signals_and_the_figures_are_complete():
    r = svf.run(svf.Case(kind="active", duration=5.0), record=["seat.p_as", "control.u_I"])
    assert list(r.signals) == ["floor.a_s", "seat.a_1", "seat.r", "seat.p_as", "control.u_I"]
    assert r.time.shape == (5001,) and r.signals["seat.p_as"].min() > 1e5
    for key in ("tfe_z", "s_tz", "seat", "vdv_seat", "a_wk_seat", "mtvv", "crest_factor", "a8", "vdv8"):
        assert np.isfinite(r[key]), key


def test_two_threads_run_two_cases_and_get_what_one_thread_gets():
    # The runs release the GIL (the benchmark measures the overlap; this checks the results).
    cases = [svf.Case(kind="semi-active", duration=30.0), svf.Case(kind="active", duration=30.0)]
    serial = [svf.run(c).criteria for c in cases]
    results = [None, None]

    def work(i):
        results[i] = svf.run(cases[i]).criteria

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=120)
    assert results == serial


def test_criteria_of_own_records_and_their_checks():
    t = np.arange(0, 10.0005, 1e-3)
    a_s = np.sin(2 * np.pi * 3 * t)
    c = svf.criteria(t, a_s, 0.5 * a_s, 0.01 * np.cos(2 * np.pi * 3 * t), settle=0.0)
    assert c["tfe_z"] == pytest.approx(0.5, rel=1e-12)
    assert c["s_tz"] == pytest.approx(0.02, rel=1e-6)
    with pytest.raises(ValueError, match="one length"):
        svf.criteria(t, a_s[:-1], a_s, a_s)
    with pytest.raises(ValueError, match="finite"):
        svf.criteria(t, np.where(t > 5, np.nan, a_s), a_s, a_s)
    with pytest.raises(ValueError, match="uniform"):
        svf.criteria(t ** 2, a_s, a_s, a_s)


def test_bad_input_is_a_clear_exception_naming_the_argument():
    with pytest.raises(ValueError, match="kind 'hydraulic'"):
        svf.Case(kind="hydraulic")
    with pytest.raises(ValueError, match="spectral_class 10"):
        svf.Case(spectral_class=10)
    with pytest.raises(ValueError, match="coupling 'fast'"):
        svf.Case(coupling="fast")
    with pytest.raises(ValueError, match="body_mass nan"):
        svf.Case(body_mass=float("nan"))
    with pytest.raises(ValueError, match="overrides: 'F_c' is not component.variable"):
        svf.Case(overrides={"F_c": 1.0})
    with pytest.raises(RuntimeError, match="no variable named nonsense"):
        svf.run(svf.Case(duration=3.0, overrides={"seat.nonsense": 1.0}))
    with pytest.raises(RuntimeError, match="bodyMass"):
        svf.run(svf.Case(duration=3.0, overrides={"seat.bodyMass": 1e6}))
    with pytest.raises(ValueError, match="cases: an empty list"):
        svf.sweep([])
    with pytest.raises(TypeError, match=r"cases\[1\]"):
        svf.sweep([svf.Case(duration=3.0), "passive"])


def study():
    return [svf.Case(kind=k, spectral_class=c, body_mass=m, duration=6.0)
            for k in svf.KINDS for c in (3, 5) for m in (55.0, 98.0)]


def test_a_sweep_on_local_threads_is_the_serial_result():
    cases = study()
    df = svf.sweep(cases)
    assert len(df) == 12 and list(df["kind"]) == [c.kind for c in cases]
    assert list(df["tfe_z"]) == [svf.run(c)["tfe_z"] for c in cases]


def test_a_local_sweep_shows_its_progress(capsys):
    cases = study()[:4]
    df = svf.sweep(cases, progress=True)
    err = capsys.readouterr().err
    assert err.endswith("sweep: 4/4 cases\n") and "sweep: 1/4 cases" in err, err
    assert list(df["tfe_z"]) == [svf.run(c)["tfe_z"] for c in cases]


def test_batches_mix_the_cases_cover_each_once_and_keep_tasks_long_enough():
    def check(cases, workers, batch_size=None):
        got = svf.batches_of(cases, workers, batch_size)
        assert sorted(i for b in got for i in b) == list(range(len(cases)))
        # Taken in turn: task j holds j, j + tasks, ...
        assert all(b == list(range(j, len(cases), len(got))) for j, b in enumerate(got))
        return len(got), max(len(b) for b in got)

    # 200 cases of 20 s on 2 workers: 2 * 10^6 steps a worker, sqrt(10^6 / 2000) = 22 tasks.
    short = [svf.Case(duration=20.0)] * 200
    assert check(short, 2) == (45, 5)
    # Table 1's 18 cases at 182 s: a case a task, the workers take them as they finish.
    long = [svf.Case(kind=k, duration=182.0) for k in svf.KINDS for _ in range(6)]
    assert check(long, 2) == (18, 1)
    # 10^5 Table 1 cases on 100 workers: a hundred tasks a worker at most.
    assert check([svf.Case()] * 100_000, 100) == (10_000, 10)
    # Few short cases: four tasks a worker at least, or a case each.
    assert check(short[:12], 2) == (11, 2)
    assert check([svf.Case(duration=6.0)] * 12, 2) == (8, 2)
    assert check(short[:5], 4) == (5, 1)
    # A finer step costs more steps: more tasks.
    assert check([svf.Case(duration=20.0, step=5e-4)] * 200, 2)[0] == 63
    assert check(short, 2, batch_size=7) == (29, 7)
    for bad in (0, -1, 2.5, True):
        with pytest.raises(ValueError, match="batch_size"):
            svf.batches_of(short, 2, bad)


class Cluster:
    """A real Dask cluster: `dask scheduler` and worker processes on 127.0.0.1."""

    def __init__(self, workers):
        self.dir = tempfile.mkdtemp()
        file = os.path.join(self.dir, "scheduler.json")
        self.procs = [subprocess.Popen(
            [sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
             "--port", "0", "--no-dashboard", "--scheduler-file", file],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
        deadline = time.time() + 60
        while not os.path.exists(file):
            assert time.time() < deadline, "the scheduler did not start"
            time.sleep(0.1)
        self.workers = [subprocess.Popen(
            [sys.executable, "-m", "distributed.cli.dask_worker", "--scheduler-file", file,
             "--nthreads", "1", "--no-nanny", "--no-dashboard", "--host", "127.0.0.1"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) for _ in range(workers)]
        self.procs += self.workers
        from distributed import Client

        # A Client by address, as on a cluster: the scheduler wrote it to its file.
        while True:
            try:
                with open(file) as f:
                    self.address = json.load(f)["address"]
                break
            except (ValueError, KeyError):  # the file is being written
                assert time.time() < deadline, "the scheduler did not write its address"
                time.sleep(0.1)
        assert self.address.startswith("tcp://127.0.0.1:"), self.address
        self.client = Client(self.address, timeout=60)
        self.client.wait_for_workers(workers, timeout=60)

    def close(self):
        self.client.close()
        for p in self.procs:
            p.kill()
        for p in self.procs:
            p.wait(timeout=30)


def test_a_sweep_on_a_real_dask_cluster_is_the_serial_result(capsys):
    cases = study()
    serial = svf.sweep(cases)
    cluster = Cluster(2)
    try:
        df = svf.sweep(cases, client=cluster.client, progress=True)
        assert df.equals(serial)
        assert "100% Completed" in capsys.readouterr().out
        ran_on = cluster.client.run(lambda: __import__("seat_vibration_fmu").__file__)
        assert len(ran_on) == 2
    finally:
        cluster.close()
    closed = cluster.client
    with pytest.raises(ValueError, match="client: the distributed.Client is closed"):
        svf.sweep(cases, client=closed)


def test_a_worker_killed_in_the_middle_costs_only_its_tasks():
    cases = [svf.Case(kind=svf.KINDS[i % 3], body_mass=55.0 + i, duration=40.0) for i in range(16)]
    serial = svf.sweep(cases)
    cluster = Cluster(2)
    try:
        victim = cluster.workers[0]

        def kill_when_busy():
            # Once the first results are in, the sweep is in the middle.
            deadline = time.time() + 60
            while time.time() < deadline:
                done = sum(1 for f in cluster.client.futures.values() if f.status == "finished")
                if done >= 2:
                    break
                time.sleep(0.02)
            victim.send_signal(signal.SIGKILL)

        killer = threading.Thread(target=kill_when_busy)
        killer.start()
        df = svf.sweep(cases, client=cluster.client, batch_size=1)
        killer.join(timeout=60)
        assert victim.wait(timeout=30) == -signal.SIGKILL
        assert df.equals(serial)
    finally:
        cluster.close()


def test_the_readme_s_snippet_prints_what_it_says():
    # The README's block that imports this package, run as written (its `# prints:` comments).
    import contextlib
    import io
    import re

    readme = os.environ["SEAT_VIBRATION_FMU_README"]
    blocks = re.findall(r"```python\n(.*?)```", open(readme).read(), re.S)
    code = [b for b in blocks if "import seat_vibration_fmu" in b]
    assert len(code) == 1
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code[0], "README.md", "exec"), {"__name__": "__main__"})
    for line in code[0].splitlines():
        if "# prints: " in line:
            expected = line.split("# prints: ", 1)[1].strip()
            assert expected in out.getvalue(), (expected, out.getvalue())


def tiny_pareto(**kw):
    args = dict(kind="semi-active", cases=[svf.Case(kind="semi-active", duration=20.0)],
                population=8, generations=3, seed=7)
    args.update(kw)
    return svf.pareto(**args)


def mean_objectives(kind, cases, values, objectives):
    runs = [svf.run(dataclasses.replace(c, overrides={**c.overrides, **values})) for c in cases]
    return [float(np.mean([r[o] for r in runs])) for o in objectives]


def test_a_tiny_pareto_front_is_non_dominated_reproducible_and_re_evaluates_exactly():
    r = tiny_pareto()
    f = r.front[["tfe_z", "s_tz"]].to_numpy()
    assert 2 <= len(f) <= 8 and r.evaluations == 1 + 8 * 3
    for i in range(len(f)):
        for j in range(len(f)):
            assert not (np.all(f[i] <= f[j]) and np.any(f[i] < f[j])), (i, j)
    cases = [svf.Case(kind="semi-active", duration=20.0)]
    for _, row in r.front.iterrows():
        values = {n: float(row[n]) for n in r.free}
        assert mean_objectives("semi-active", cases, values, r.objectives) == [row["tfe_z"], row["s_tz"]]
    assert tiny_pareto().front.equals(r.front)
    assert not tiny_pareto(seed=8).front.equals(r.front)
    # The calibrated set against the front: its own figures, and whether any point dominates it.
    assert r.calibrated["tfe_z"] == svf.run(cases[0])["tfe_z"]
    dominating = [p for p in f if np.all(p <= list(r.calibrated.values())) and np.any(p < list(r.calibrated.values()))]
    assert r.dominated_by == len(dominating)


def test_a_front_of_one_damper_is_ordered_as_the_damper_is():
    # More hydraulic damping (2000-6000 N s/m, EM5): TFE_z rises and s_tz falls monotonically,
    # so every point is on the front and the front is ordered by c_d.
    r = svf.pareto("passive", free={"seat.c_d": (2000.0, 6000.0)},
                   cases=[svf.Case(kind="passive", duration=20.0)], population=8, generations=3)
    front = r.front.sort_values("seat.c_d")
    assert len(front) >= 5
    assert front["tfe_z"].is_monotonic_increasing and front["s_tz"].is_monotonic_decreasing


def test_the_pareto_front_on_a_dask_cluster_is_the_local_one():
    local = tiny_pareto()
    cluster = Cluster(2)
    try:
        assert tiny_pareto(client=cluster.client).front.equals(local.front)
    finally:
        cluster.close()


def test_a_pareto_study_refuses_bad_input_by_name():
    with pytest.raises(ValueError, match="kind 'hydraulic'"):
        svf.pareto("hydraulic")
    with pytest.raises(ValueError, match=r"free\['control.K_a2'\]: low 0.0 is not below high -100.0"):
        tiny_pareto(free={"control.K_a2": (0.0, -100.0)})
    with pytest.raises(ValueError, match=r"free\['control.K_a2'\]: the bounds .* must be finite"):
        tiny_pareto(free={"control.K_a2": (-float("inf"), 0.0)})
    with pytest.raises(ValueError, match="free: .*no variable named nonsense"):
        tiny_pareto(free={"control.nonsense": (0.0, 1.0)})
    with pytest.raises(ValueError, match="cases: an empty list"):
        tiny_pareto(cases=[])
    with pytest.raises(ValueError, match=r"cases\[0\]: expected a Case of kind 'semi-active'"):
        tiny_pareto(cases=[svf.Case(kind="active")])
    with pytest.raises(ValueError, match="objectives"):
        tiny_pareto(objectives=("tfe_z", "comfort"))
    with pytest.raises(ValueError, match="aggregate 'median'"):
        tiny_pareto(aggregate="median")
    from distributed import Client

    cluster = Cluster(1)
    cluster.close()
    with pytest.raises(ValueError, match="client: the distributed.Client is closed"):
        tiny_pareto(client=cluster.client)


def test_python_m_pareto_writes_the_front_and_its_plot(tmp_path):
    csv_path, png = tmp_path / "front.csv", tmp_path / "front.png"
    out = subprocess.run(
        [sys.executable, "-m", "seat_vibration_fmu", "pareto", "--kind", "active", "--mass", "75",
         "--duration", "20", "--population", "6", "--generations", "2", "--csv", str(csv_path),
         "--png", str(png)], check=True, capture_output=True, text=True).stdout
    assert "points on the front" in out and "calibrated set" in out
    rows = list(csv.reader(open(csv_path)))
    assert rows[0] == ["control.K_a1", "control.K_a2", "tfe_z", "s_tz"] and len(rows) >= 3
    assert open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n"


def test_docs_tuning_md_is_a_fresh_run_s():
    # docs/tuning.md's semi-active EM5 55 kg front, re-run with the command that made it.
    from seat_vibration_fmu.__main__ import front_table, tuning_front

    docs = os.path.join(os.path.dirname(os.environ["SEAT_VIBRATION_FMU_README"]), "docs", "tuning.md")
    text = open(docs).read()
    section = text.split("## semi-active, EM5, 55 kg\n", 1)[1].split("\n## ", 1)[0]
    r = tuning_front("semi-active", 5, 55.0)
    assert front_table(r) in section
    assert f"TFE_z {r.calibrated['tfe_z']:.4f}, s_tz {1e3 * r.calibrated['s_tz']:.2f} mm" in section
    assert f"dominated by {r.dominated_by} front point" in section
    # The README's summary of the eight fronts is the document's.
    import re

    gains = [float(x) for x in re.findall(r"improves both criteria by at least ([0-9.]+) %", text)]
    assert len(gains) == 8 == text.count("The calibrated set: ")
    readme = open(os.environ["SEAT_VIBRATION_FMU_README"]).read()
    assert f"improves both criteria by {min(gains):.1f}-{max(gains):.1f} %" in readme.replace("\n", " ")


def test_transmissibility_of_a_case_and_of_own_records():
    case = svf.Case(kind="passive", duration=62.0)
    h = svf.transmissibility(case)
    r = svf.run(case)
    same = svf.transmissibility(r.time, r.signals["floor.a_s"], r.signals["seat.a_1"])
    assert all(np.array_equal(h[k], same[k]) for k in ("f", "h", "coherence", "error"))
    # The passive seat's resonance: its peak between 0.6 and 2.5 Hz, above 1, well measured.
    low = h["f"] <= 10.0
    peak = int(np.argmax(np.where(low, h["h"], 0.0)))
    assert 0.6 < h["f"][peak] < 2.5 and 1.1 < h["h"][peak] < 2.0 and h["coherence"][peak] > 0.9
    # A seat that halves the floor: |H1| 0.5 and coherence 1 in every bin.
    rng = np.random.default_rng(1)
    t = np.arange(0, 100.0, 1e-3)
    x = rng.standard_normal(len(t))
    g = svf.transmissibility(t, x, 0.5 * x, settle=0.0)
    assert np.allclose(g["h"], 0.5, rtol=1e-9) and np.allclose(g["coherence"], 1.0, rtol=1e-9)
    with pytest.raises(ValueError, match="give all three arrays, or a Case"):
        svf.transmissibility(t, x)
