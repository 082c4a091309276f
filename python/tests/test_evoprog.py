"""pytest for the Python module evoprog (python/src/module.cpp): scenarios,
plan, errors, a cost model written in Python, evolve, genomes. Run by ctest
python.pytest with PYTHONPATH at the built module (build/python)."""
import csv
import json
import os
import pathlib
import platform
import subprocess
import sys

import numpy as np
import pytest

import evoprog

DATA = pathlib.Path(os.environ.get("EVOPROG_DATA_DIR", pathlib.Path(__file__).resolve().parents[2] / "data"))
CLI = os.environ.get("EVOPROG_CLI")
GA_GENOME = 0x0620850534000000  # a genome the CLI test uses too


def bowl(rows=41, cols=61, spacing=2.5):
    """A terrain array: a bowl with a ridge, heights[j, i] at (i*spacing, j*spacing)."""
    y, x = np.mgrid[0:rows, 0:cols] * spacing
    return 5 + 0.002 * ((x - 75) ** 2 + (y - 50) ** 2) + 8 * np.exp(-((x - 70) ** 2) / 50)


def bowl_scenario(**kw):
    args = dict(spacing=2.5, start=(10, 10), goal=(140, 90), radars=[(60, 40, 12)], missiles=[(100, 70, 10)],
                no_fly_zones=[(40, 50, 55, 80)], safe_height=2.0)
    args.update(kw)
    return evoprog.Scenario(bowl(), **args)


# ---------------------------------------------------------------- scenarios


def test_default_and_presets():
    s = evoprog.default_scenario()
    assert s.name == "default-1"
    assert len(s.radars) == 3 and len(s.missiles) == 3 and len(s.no_fly_zones) == 2
    assert s.heights.shape == (round((s.bounds[3] - s.bounds[2]) / s.spacing) + 1,
                               round((s.bounds[1] - s.bounds[0]) / s.spacing) + 1) or s.heights.ndim == 2
    names = [n for n, _ in evoprog.presets()]
    assert "dense" in names and "case1" in names
    a, b = evoprog.preset("dense", 4), evoprog.preset("dense", 4)
    assert a.to_json() == b.to_json()
    assert evoprog.preset("dense", 5).to_json() != a.to_json()


def test_scenario_from_array_keeps_the_grid():
    h = bowl()
    s = bowl_scenario()
    assert s.bounds == (0.0, 150.0, 0.0, 100.0)  # the grid's extent
    np.testing.assert_array_equal(s.heights, h)
    # heights[j, i] is the ground at (i*spacing, j*spacing)
    assert s.height(5 * 2.5, 3 * 2.5) == pytest.approx(h[3, 5])
    assert s.start[2] == pytest.approx(s.height(10, 10))
    assert s.radars == [(60.0, 40.0, 12.0)] and s.no_fly_zones == [(40.0, 50.0, 55.0, 80.0)]


def test_scenario_round_trip_through_a_file(tmp_path):
    s = bowl_scenario(name="bowl")
    f = tmp_path / "bowl.json"
    s.save(f)
    t = evoprog.load_scenario(f)
    assert t.name == "bowl"
    np.testing.assert_allclose(t.heights, s.heights)
    assert evoprog.plan(f, seed=3).waypoints.tolist() == evoprog.plan(s, seed=3).waypoints.tolist()


def test_data_cases_load():
    for f in sorted((DATA / "cases").glob("*.json")) + sorted((DATA / "paper").glob("*.json")):
        assert evoprog.load_scenario(str(f)).name


# ---------------------------------------------------------------- errors


def test_bad_file_raises_input_error_naming_file_and_field():
    bad = DATA / "cases" / "bad" / "radius-negative.json"
    with pytest.raises(evoprog.InputError) as e:
        evoprog.load_scenario(bad)
    msg = str(e.value)
    assert "radius-negative.json" in msg and "missiles[0].radius" in msg
    assert isinstance(e.value, ValueError) and isinstance(e.value, evoprog.Error)
    with pytest.raises(evoprog.InputError, match="missing-bounds.json: bounds: missing"):
        evoprog.plan(DATA / "cases" / "bad" / "missing-bounds.json")
    with pytest.raises(evoprog.InputError, match="none.json"):
        evoprog.load_scenario("/nonexistent/none.json")


def test_bad_array_scenario_names_the_field():
    with pytest.raises(evoprog.InputError, match=r"evoprog.Scenario: goal: \(400, 70\) is outside bounds"):
        bowl_scenario(goal=(400, 70))
    with pytest.raises(evoprog.InputError, match=r"radars\[0\]\.radius"):
        bowl_scenario(radars=[(60, 40, -1)])
    with pytest.raises(evoprog.InputError, match="heights"):
        evoprog.Scenario(np.zeros(10), start=(0, 0), goal=(5, 0))
    with pytest.raises(ValueError, match="weights"):
        bowl_scenario(weights=[0.5, 0.5, 0.5, 0, 0])


def test_bad_planner_raises_config_error(tmp_path):
    with pytest.raises(evoprog.ConfigError, match="unknown planner 'nope'"):
        evoprog.plan(planner="nope")
    with pytest.raises(evoprog.ConfigError, match="not a hex digit"):
        evoprog.plan(planner="0xZZ")
    with pytest.raises(evoprog.ConfigError, match="64-bit"):
        evoprog.plan(planner=-1)
    with pytest.raises(ValueError, match="max_generations"):
        evoprog.plan(max_generations=-2)
    p = tmp_path / "broken.json"
    p.write_text('{"format": 1, "kind": "evoprog-planner"}')
    with pytest.raises(evoprog.InputError, match="broken.json: genome: missing"):
        evoprog.plan(planner=p)
    with pytest.raises(evoprog.InputError, match="broken.json: genome: missing"):
        evoprog.plan(planner=str(p))


# ---------------------------------------------------------------- plan


def test_plan_default_scenario():
    r = evoprog.plan()
    assert r.waypoints.ndim == 2 and r.waypoints.shape[1] == 3 and r.waypoints.shape[0] >= 10
    assert r.control_points.shape[1] == 3
    s = evoprog.default_scenario()
    np.testing.assert_allclose(r.waypoints[0], s.start)
    np.testing.assert_allclose(r.waypoints[-1], s.goal)
    assert set(r.objectives) == {"length", "altitude", "radar", "missile", "turning"}
    assert set(r.constraints) == {"climb", "glide", "min_height", "no_fly", "range"}
    w = s.weights
    assert r.fitness == pytest.approx(sum(wi * r.objectives[k] for wi, k in
                                          zip(w, ["length", "altitude", "radar", "missile", "turning"])))
    assert r.evaluations > 0 and r.time_s > 0 and r.planner == "ga" and r.seed == 0
    assert isinstance(r.success, bool)


def test_plan_is_deterministic_and_seeded():
    a, b, c = evoprog.plan(seed=5), evoprog.plan(seed=5), evoprog.plan(seed=6)
    np.testing.assert_array_equal(a.waypoints, b.waypoints)
    assert a.fitness == b.fitness
    assert not np.array_equal(a.waypoints, c.waypoints)


def test_planner_by_name_genome_and_text():
    by_int = evoprog.plan(planner=GA_GENOME, seed=2)
    by_hex = evoprog.plan(planner=evoprog.genome_hex(GA_GENOME), seed=2)
    assert by_int.planner == "genome" and by_int.fitness == by_hex.fitness
    names = [n for n, _, _ in evoprog.planners()]
    assert "ga" in names
    assert evoprog.plan(planner=names[1], seed=2).planner == names[1]


def test_plan_budget_limits_the_run():
    r = evoprog.plan(max_generations=3)
    assert r.generations <= 3 and r.status == "generations"


def test_plan_stop_callback_ends_the_run():
    seen = []

    def stop(p):
        seen.append(p["generation"])
        assert p["evaluations"] > 0 and p["best_fitness"] < float("inf")
        return p["generation"] >= 3

    r = evoprog.plan(planner="ga", seed=2, stop=stop)
    assert r.status == "stopped" and r.generations == 3
    assert seen == [0, 1, 2, 3]
    with pytest.raises(evoprog.ConfigError, match="stop"):
        evoprog.plan(planner="ga", stop=5)

    def broken(p):
        raise RuntimeError("from the stop test")

    with pytest.raises(RuntimeError, match="from the stop test"):
        evoprog.plan(planner="ga", stop=broken)


def test_keep_freed_memory_runs():
    # True on glibc (it returned False there until 2026-12-22, doing nothing).
    assert evoprog.keep_freed_memory() is (platform.libc_ver()[0] == "glibc")
    assert evoprog.plan(planner="ga", seed=1, max_generations=2).generations == 2


@pytest.mark.skipif(not CLI or not os.path.exists(CLI), reason="no CLI path (EVOPROG_CLI)")
def test_same_plan_as_the_cli(tmp_path):
    out = tmp_path / "p.json"
    subprocess.run([CLI, "plan", "--seed", "4", "-q", "--output", str(out)], check=True)
    cli = json.loads(out.read_text())
    py = evoprog.plan(seed=4)
    np.testing.assert_allclose(py.waypoints, np.array(cli["waypoints"]), rtol=0, atol=1e-9)
    py.save(tmp_path / "q.json")
    q = json.loads((tmp_path / "q.json").read_text())
    assert q["waypoints"] == cli["waypoints"] and q["seed"] == 4


# ---------------------------------------------------------------- cost model in Python


class AvoidBox(evoprog.CostModel):
    """The paper's model plus a penalty for every waypoint inside a box."""

    def __init__(self, scenario, box):
        super().__init__(scenario)
        self.box = box
        self.calls = 0

    def evaluate(self, control, waypoints):
        self.calls += 1
        base = super().evaluate(control, waypoints)
        x0, x1, y0, y1 = self.box
        inside = np.sum((waypoints[:, 0] > x0) & (waypoints[:, 0] < x1) & (waypoints[:, 1] > y0) & (waypoints[:, 1] < y1))
        f = base.objectives
        f["length"] += 10.0 * float(inside)
        return (f, base.constraints)


def test_base_cost_model_is_the_papers():
    s = evoprog.default_scenario()
    r = evoprog.plan(s, seed=1)
    e = evoprog.CostModel(s).evaluate(r.control_points, r.waypoints)
    assert e.fitness == pytest.approx(r.fitness, rel=1e-12)
    assert evoprog.plan(cost_model=evoprog.CostModel(s), seed=1).fitness == r.fitness


def test_python_cost_model_is_optimised():
    s = bowl_scenario()
    plain = evoprog.plan(s, seed=1, max_generations=15)
    box = (60, 90, 0, 100)  # across the straight line: the path must go around or pay
    model = AvoidBox(s, box)
    r = evoprog.plan(cost_model=model, seed=1, max_generations=15)
    assert model.calls == r.evaluations > 0
    inside = lambda w: np.sum((w[:, 0] > 60) & (w[:, 0] < 90))
    assert inside(plain.waypoints) > 0
    # The planner saw the Python penalty: the fitness it reports includes it.
    penalty = 10.0 * inside(r.waypoints) * s.weights[0]
    paper = evoprog.CostModel(s).evaluate(r.control_points, r.waypoints)
    assert r.fitness == pytest.approx(paper.fitness + penalty, rel=1e-9)


def test_cost_model_errors_reach_python():
    class Broken(evoprog.CostModel):
        def evaluate(self, control, waypoints):
            raise ZeroDivisionError("from the cost model")

    with pytest.raises(ZeroDivisionError, match="from the cost model"):
        evoprog.plan(cost_model=Broken(), max_generations=2)

    class Wrong(evoprog.CostModel):
        def evaluate(self, control, waypoints):
            return 3.0

    with pytest.raises(evoprog.ConfigError, match="CostModel.evaluate"):
        evoprog.plan(cost_model=Wrong(), max_generations=2)
    with pytest.raises(evoprog.ConfigError, match="give the scenario to the cost model"):
        evoprog.plan(evoprog.default_scenario(), cost_model=evoprog.CostModel())


# ---------------------------------------------------------------- evolve and genomes


def test_evolve_small_with_progress(tmp_path):
    seen = []
    e = evoprog.evolve(bowl_scenario(), generations=2, cluster=4, repeats=1, final_repeats=2, final_candidates=2,
                       final_race_repeats=3, resample_top=0, seed=3, threads=1, progress=seen.append)
    assert [r["generation"] for r in seen] == [0, 1, 2]
    assert 0 <= e.genome < 2**64 and e.genome_hex.startswith("0x")
    # Its fresh score: 2 runs of the re-scoring and 3 of the race of the two finalists.
    assert e.score["runs"] == 5 and e.generations == 2
    r = e.plan(bowl_scenario(), seed=1)
    assert r.planner == "evolved" and r.waypoints.shape[1] == 3
    assert evoprog.plan(bowl_scenario(), planner=e, seed=1).fitness == r.fitness
    f = tmp_path / "planner.json"
    e.save(f)
    assert json.loads(f.read_text())["genome_hex"] == e.genome_hex
    assert evoprog.plan(bowl_scenario(), planner=f, seed=1).fitness == r.fitness
    # The same seed evolves the same genome, whatever the threads.
    e2 = evoprog.evolve(bowl_scenario(), generations=2, cluster=4, repeats=1, final_repeats=2, final_candidates=2,
                        final_race_repeats=3, resample_top=0, seed=3, threads=2)
    assert e2.genome == e.genome


def test_evolve_calibrate_records_this_machines_rates(tmp_path):
    # As `evoprog evolve --calibrate`: the rates measured on the missions go into planner.json;
    # without it they are the reference's, 1 and 1 (and the evaluations' fixed part at theirs).
    def rates(calibrate):
        e = evoprog.evolve(bowl_scenario(), generations=1, cluster=3, repeats=1, final_repeats=1,
                           final_candidates=1, final_race=0, resample_top=0, threads=1, calibrate=calibrate)
        f = tmp_path / f"planner-{calibrate}.json"
        e.save(f)
        return json.loads(f.read_text())["options"]["model_rates"]

    reference = {"evaluation_scale": 1.0, "operator_scale": 1.0, "call_scale": 1.0}
    assert rates(False) == reference
    measured = rates(True)
    assert measured["evaluation_scale"] > 0 and measured["operator_scale"] >= 0.1 and measured["call_scale"] > 0
    assert measured != reference


def test_calibrate_writes_rates_that_evolve_reads(tmp_path):
    # As `evoprog calibrate -o rates.json` and `evoprog evolve --model-rates rates.json`.
    measured = evoprog.calibrate(bowl_scenario(), output=tmp_path / "rates.json")
    assert all(measured[k] > 0 for k in ("evaluation_scale", "operator_scale", "call_scale"))
    written = json.loads((tmp_path / "rates.json").read_text())
    assert written["format"] == "evoprog-model-rates-1"
    assert written["evaluation_scale"] == measured["evaluation_scale"]
    fixed = tmp_path / "fixed.json"
    fixed.write_text(json.dumps({"format": "evoprog-model-rates-1", "evaluation_scale": 2.0, "operator_scale": 3.0,
                                 "call_scale": 5.0}))
    small = dict(generations=1, cluster=3, repeats=1, final_repeats=1, final_candidates=1, final_race=0,
                 resample_top=0, threads=1)
    e = evoprog.evolve(bowl_scenario(), model_rates=fixed, **small)
    e.save(tmp_path / "p.json")
    rates = json.loads((tmp_path / "p.json").read_text())["options"]["model_rates"]
    assert rates == {"evaluation_scale": 2.0, "operator_scale": 3.0, "call_scale": 5.0}
    with pytest.raises(evoprog.ConfigError, match="calibrate, model_rates"):
        evoprog.evolve(bowl_scenario(), model_rates=fixed, calibrate=True, **small)
    with pytest.raises(evoprog.InputError, match="none.json"):
        evoprog.evolve(bowl_scenario(), model_rates=tmp_path / "none.json", **small)


def test_evolve_stops_when_progress_says_so():
    e = evoprog.evolve(generations=50, cluster=3, repeats=1, final_repeats=1, final_candidates=1, resample_top=0,
                       threads=1, progress=lambda r: r["generation"] < 1)
    assert e.generations == 1


def test_evolve_progress_errors_reach_python():
    def progress(record):
        raise KeyError("from progress")

    with pytest.raises(KeyError, match="from progress"):
        evoprog.evolve(generations=5, cluster=2, repeats=1, final_repeats=1, final_candidates=1, resample_top=0,
                       threads=1, progress=progress)


def test_evolve_bad_options_name_the_option():
    with pytest.raises(evoprog.ConfigError, match="cluster: 1"):
        evoprog.evolve(cluster=1)
    with pytest.raises(evoprog.ConfigError, match="final_race: -1"):
        evoprog.evolve(final_race=-1)
    with pytest.raises(evoprog.ConfigError, match="time"):
        evoprog.evolve(time="wall")
    with pytest.raises(evoprog.ConfigError, match="unknown planner"):
        evoprog.evolve(onboard="nope")


def test_bench_suite_writes_its_report_and_rows(tmp_path):
    # As `evoprog bench terrain --quick`, tiny: the GA and EP on the paper's four terrains.
    seen = []
    out = evoprog.bench("terrain", quick=True, runs=1, anytime_runs=1, budget_s=0.5, planners=["ga"], threads=2,
                        output=tmp_path, progress=seen.append)
    assert [r["suite"] for r in out] == ["terrain"]
    folder = pathlib.Path(out[0]["folder"])
    assert folder == tmp_path / "terrain" and (folder / "report.md").exists() and (folder / "runs.csv").exists()
    assert all((folder / f).exists() for f in out[0]["files"])
    runs = out[0]["runs"]
    # 4 maps x 2 planners x (native, uniform, equal time, 6 anytime limits), one run each.
    assert len(runs) == 4 * 2 * 9
    assert {r["planner"] for r in runs} == {"ga", "EP"}
    assert {r["mode"] for r in runs} == {"native", "uniform", "equal-time", "anytime"}
    with open(folder / "runs.csv") as f:
        assert sum(1 for _ in f) == len(runs) + 1
    assert seen and {"suite", "scenario", "phase", "done", "total"} <= set(seen[-1])


def test_bench_stops_on_a_progress_error_and_refuses_bad_input(tmp_path):
    def progress(p):
        raise KeyError("from progress")

    with pytest.raises(KeyError, match="from progress"):
        evoprog.bench("terrain", quick=True, runs=1, anytime_runs=1, budget_s=0.5, planners=["ga"], threads=2,
                      output=tmp_path / "a", progress=progress)
    with pytest.raises(evoprog.ConfigError, match="unknown suite 'nope'"):
        evoprog.bench("nope", output=tmp_path / "b")
    with pytest.raises(evoprog.ConfigError, match="unknown planner 'no-such'"):
        evoprog.bench("terrain", planners=["no-such"], output=tmp_path / "c")
    with pytest.raises(evoprog.ConfigError, match="runs -1"):
        evoprog.bench("terrain", runs=-1, output=tmp_path / "d")
    assert not (tmp_path / "b").exists() and not (tmp_path / "c").exists() and not (tmp_path / "d").exists()


def test_a_stopped_bench_keeps_the_runs_it_completed(tmp_path):
    # Stopped during the first map's runs: the evolutions and the runs done are
    # kept in runs.csv, and no report claims the part is the whole.
    def progress(p):
        if p["phase"].startswith("runs") and p["done"] >= 2:
            raise KeyError("enough")

    with pytest.raises(KeyError, match="enough"):
        evoprog.bench("terrain", quick=True, runs=8, anytime_runs=1, budget_s=0.5, planners=["ga"], threads=1,
                      output=tmp_path, progress=progress)
    folder = tmp_path / "terrain"
    with open(folder / "runs.csv") as f:
        rows = list(csv.DictReader(f))
    # Whole, the suite has 4 maps x 2 planners x (8 native + 8 uniform + 8 equal time + 6 anytime);
    # it stopped within the first map's first phase (progress comes at most twice a second).
    assert 2 <= len(rows) <= 2 * (8 + 8)
    assert len({r["scenario"] for r in rows}) == 1 and {r["mode"] for r in rows} <= {"native", "uniform"}
    assert all(r["fitness"] for r in rows)
    assert not (folder / "report.md").exists()
    # resume=True takes the kept runs as they are and runs the rest.
    out = evoprog.bench("terrain", quick=True, runs=8, anytime_runs=1, budget_s=0.5, planners=["ga"], threads=1,
                        output=tmp_path, resume=True)
    assert len(out[0]["runs"]) == 4 * 2 * (8 + 8 + 8 + 6) and (folder / "report.md").exists()
    kept = {(r["scenario"], r["planner"], r["mode"], int(r["run"])): float(r["fitness"]) for r in rows}
    whole = {(r["scenario"], r["planner"], r["mode"], r["run"]): r["fitness"] for r in out[0]["runs"]}
    assert all(abs(whole[k] - f) <= 1e-8 * max(1.0, abs(f)) for k, f in kept.items())


def test_decode_and_explain():
    d = evoprog.decode(GA_GENOME)
    assert len(d) == 32 and "#CP" in d and "Cv" in d
    assert evoprog.decode(evoprog.genome_hex(GA_GENOME)) == d
    text = evoprog.explain(GA_GENOME)
    assert text.startswith("genome 0x0620850534000000") and text.count("bits") == 32
    if CLI and os.path.exists(CLI):
        cli = subprocess.run([CLI, "genome", "explain", "0x0620850534000000"], check=True, capture_output=True,
                             text=True).stdout
        assert cli == text


def test_stats_as_the_reports_compute_them():
    ep = evoprog
    rate, lo, hi = ep.stats.wilson(87, 100)
    assert rate == pytest.approx(0.87)
    assert 0.79 < lo < 0.80 and 0.92 < hi < 0.93  # Wilson 95 % of 87/100: [0.7924, 0.9221]
    assert ep.stats.quartiles([1.0, 2.0, 3.0, 4.0]) == pytest.approx((1.75, 2.5, 3.25))
    assert ep.stats.fisher_exact_p(100, 100, 87, 100) < 0.001
    assert ep.stats.fisher_exact_p(5, 10, 5, 10) == pytest.approx(1.0)
    assert ep.stats.mann_whitney_p([1, 2, 3, 4, 5], [6, 7, 8, 9, 10]) < 0.02
    with pytest.raises(ValueError, match="k=5 n=3"):
        ep.stats.wilson(5, 3)
    with pytest.raises(ValueError):
        ep.stats.quartiles([])


def test_peers_full_script_runs_resumes_and_reports(tmp_path):
    """scripts/peers-full.py: every run in the runs file once, a second call runs nothing, the table has every row."""
    script = pathlib.Path(__file__).resolve().parents[2] / "scripts" / "peers-full.py"
    planner = pathlib.Path(__file__).resolve().parents[2] / "examples" / "general-planner.json"
    runs = tmp_path / "runs.jsonl"
    cmd = [sys.executable, str(script), "--seeds", "1-3", "--runs-file", str(runs),
           "--map", "default", "preset:default:1", str(planner), "--peer", "ga", "--peer-seconds", "0"]
    env = dict(os.environ)
    first = subprocess.run(cmd, capture_output=True, text=True, env=env, check=True)
    lines = [json.loads(x) for x in runs.read_text().splitlines()]
    assert sorted((r["planner"], r["seed"]) for r in lines) == [("EP", 1), ("EP", 2), ("EP", 3),
                                                                ("ga", 1), ("ga", 2), ("ga", 3)]
    assert "| EP | 3 |" in first.stdout and "| ga | 3 |" in first.stdout
    again = subprocess.run(cmd, capture_output=True, text=True, env=env, check=True)
    assert len(runs.read_text().splitlines()) == 6  # resumed: nothing run twice
    assert again.stdout == first.stdout
    # A run cut off mid-line (the process killed while writing) is dropped and run again.
    kept = runs.read_text().splitlines()
    runs.write_text("\n".join(kept[:-1]) + "\n" + kept[-1][:20])
    cut = subprocess.run(cmd, capture_output=True, text=True, env=env, check=True)
    assert "unfinished last line" in cut.stderr
    assert len(runs.read_text().splitlines()) == 6 and runs.read_text().endswith("\n")
    bad = subprocess.run(cmd[:2] + ["--seeds", "3-1"] + cmd[4:], capture_output=True, text=True, env=env)
    assert bad.returncode != 0 and "--seeds" in bad.stderr
