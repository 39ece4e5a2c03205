"""The Python package against the command line (the same core through two
front ends), forward kinematics and numpy conventions."""
import json
import os
import pathlib
import re
import subprocess
import threading
import time

import numpy as np
import pytest

import ortho3r

ROOT = pathlib.Path(__file__).resolve().parents[3]
CLI = os.environ.get("ORTHO3R_CLI", str(ROOT / "target" / "release" / "ortho3r"))


def cli(*args, input=None):
    r = subprocess.run([CLI, *map(str, args)], input=input, capture_output=True, text=True, check=True)
    return r.stdout


def random_manipulators(n, seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(0.05, 5, n), rng.uniform(0.05, 5, n), rng.uniform(0, 4, n)


def test_classify_equals_the_cli_on_random_manipulators():
    d3, d4, r2 = random_manipulators(300, 1)
    py = ortho3r.classify(d3, d4, r2)
    rows = "d3,d4,r2\n" + "".join(f"{a:.17g},{b:.17g},{c:.17g}\n" for a, b, c in zip(d3, d4, r2))
    out = list(csv_rows(cli("classify", "--csv", "-", input=rows)))
    assert len(out) == 300
    for k, row in enumerate(out):
        assert f"WT{py['wt'][k]}" == row["wt"], row
        assert py["domain"][k] == int(row["domain"])
        if row["near_boundary"] == "0":
            # the CLI's counts are the computed geometry's: equal away from a surface
            assert py["cusps"][k] == int(row["cusps"]), row
            assert py["nodes"][k] == int(row["nodes"])
        assert py["nearest_surface"][k] == row["nearest_surface"]
        assert abs(py["surface_distance"][k] - float(row["surface_distance"])) < 1e-9


def csv_rows(text):
    import csv
    import io
    return csv.DictReader(io.StringIO(text))


def test_indices_equal_the_cli():
    d3, d4, r2 = random_manipulators(12, 2)
    py = ortho3r.indices(d3, d4, r2)
    for k in range(12):
        j = json.loads(cli("indices", d3[k], d4[k], r2[k], "--json"))
        flat = {**j.get("kinv", {}), **j.get("proportions", {}), **j}
        for key in ["kinv_mean", "kinv_max", "prop4", "prop2", "prop_reachable", "vol4", "vol2", "vol_reachable"]:
            want = find(j, key)
            assert abs(py[key][k] - want) < 1e-12, (key, py[key][k], want, flat.keys())


def test_kinv_alone_equals_the_full_indices():
    d3, d4, r2 = random_manipulators(50, 4)
    a, b = ortho3r.kinv(d3, d4, r2), ortho3r.indices(d3, d4, r2)
    assert np.array_equal(a["kinv_mean"], b["kinv_mean"]) and np.array_equal(a["kinv_max"], b["kinv_max"])


def find(obj, key):
    """A key anywhere in a nested JSON object."""
    if isinstance(obj, dict):
        if key in obj:
            return obj[key]
        for v in obj.values():
            r = find(v, key)
            if r is not None:
                return r
    return None


def fk(d3, d4, r2, q):
    c1, s1, c2, s2, c3, s3 = np.cos(q[0]), np.sin(q[0]), np.cos(q[1]), np.sin(q[1]), np.cos(q[2]), np.sin(q[2])
    m = d3 + d4 * c3
    X, Y = 1 + c2 * m, r2 + d4 * s3
    return np.array([c1 * X - s1 * Y, s1 * X + c1 * Y, -s2 * m])


def test_ik_equals_the_cli_and_every_solution_reaches_the_point():
    rng = np.random.default_rng(3)
    for _ in range(40):
        d3, d4, r2 = rng.uniform(0.2, 4), rng.uniform(0.2, 4), rng.uniform(0, 3)
        x, y, z = rng.uniform(-4, 4, 3)
        sol, deg = ortho3r.ik(d3, d4, r2, x, y, z)
        j = json.loads(cli("ik", d3, d4, r2, x, y, z, "--json"))
        assert sol.shape == (j["count"], 3)
        assert np.allclose(sol, np.array(j["solutions"]).reshape(-1, 3), atol=1e-12)
        for q in sol:
            assert np.linalg.norm(fk(d3, d4, r2, q) - [x, y, z]) < 1e-8
        assert deg == []


def test_analysis_cusps_and_nodes_equal_the_cli():
    for d3, d4, r2 in [(2, 1.5, 1), (2.491, 4.781, 1), (3, 0.5, 1)]:
        a = ortho3r.analysis(d3, d4, r2)
        g = json.loads(cli("classify", d3, d4, r2, "--json"))["geometry"]
        assert np.allclose(a["cusps"], np.array(g["cusp_points"]).reshape(-1, 2))
        assert np.allclose(a["nodes"], np.array(g["node_points"]).reshape(-1, 2))
        assert a["aspects"] == g["aspects"] and a["cavity"] == g["cavity"]
        assert a["ws1"].shape[1] == 2 and len(a["s1"]) >= 1
        # the section curves are singular: det J = 0 where WS2 comes from
        assert a["rho_max"] > 0


def test_solution_counts_and_the_wt_map_agree_with_point_queries():
    rho, z = np.meshgrid(np.linspace(0.1, 4.5, 20), np.linspace(-4, 4, 30))
    n = ortho3r.solution_count(2, 1.5, 1, rho, z)
    assert n.shape == (30, 20) and set(np.unique(n)) <= {0, 2, 4}
    for k in [(3, 5), (15, 10), (20, 2)]:
        sol, _ = ortho3r.ik(2, 1.5, 1, rho[k], 0.0, z[k])
        assert len(sol) == n[k]
    d3c, d4c, wt = ortho3r.map("wt", 1.0, (0.1, 5), (0.1, 5), (12, 15))
    assert wt.shape == (12, 15)
    for j in [0, 5, 11]:
        for i in [0, 7, 14]:
            assert wt[j, i] == ortho3r.classify(d3c[i], d4c[j], 1.0)["wt"]
    _, _, km = ortho3r.map("kinv_mean", 1.0, (1, 4), (1, 3), (3, 4))
    assert abs(km[1, 2] - ortho3r.indices(d3c[0] * 0 + 1 + 2.5 * 3 / 4, 1 + 1.5 * 2 / 3, 1)["kinv_mean"]) < 2e-3


def test_track_path_equals_the_cli():
    pts = ortho3r.circle(1.3555, -0.5047, 0.4, 120)
    t = ortho3r.track_path(2, 1.5, 1, pts)
    j = json.loads(cli("path", 2, 1.5, 1, "--circle", "1.3555,-0.5047,0.4", "--samples", 120, "--json"))
    assert t["permutation"] == j["permutation"] and t["verdict"] == j["verdict"]
    assert [b["completes"] for b in t["branches"]] == [b["completes"] for b in j["branches"]]
    for b in t["branches"]:
        for i, q in zip(b["i"], b["joints"]):
            assert np.linalg.norm(fk(2, 1.5, 1, q) - pts[i]) < 1e-8


def test_design_equals_the_cli():
    py = ortho3r.design(maximize="kinv_mean", minimize="length", r2="1:1", d3="0.5:3", d4="0.5:3", tolerance="0.02")
    j = json.loads(cli("design", "--maximize", "kinv_mean", "--minimize", "length", "--r2", "1:1",
                       "--d3", "0.5:3", "--d4", "0.5:3", "--tolerance", "0.02", "--json"))
    assert len(py["front"]) == len(j["front"]) and py["evaluated"] == j["evaluated"]
    for a, b in zip(py["front"], j["front"]):
        assert a["wt"] == b["wt"] and abs(a["kinv_mean"] - b["kinv_mean"]) < 1e-12
    with pytest.raises(ValueError, match="no design satisfies"):
        ortho3r.design(maximize="kinv_mean", wt="WT1", min=["kinv_mean=0.9"])
    with pytest.raises(ValueError, match="unknown objective"):
        ortho3r.design(maximize="banana")


def test_design_of_a_twisted_robot_equals_the_cli():
    py = ortho3r.design(maximize="kinv_mean", minimize="length", cuspidal="yes", r2="1:1",
                        d3="1.8:2.4", d4="1.2:1.8", tolerance="0.02", alpha3=87)
    j = json.loads(cli("design", "--maximize", "kinv_mean", "--minimize", "length", "--cuspidal", "yes",
                       "--r2", "1:1", "--d3", "1.8:2.4", "--d4", "1.2:1.8", "--tolerance", "0.02",
                       "--alpha3", "87", "--json"))
    assert j["alpha3"] == 87 and len(py["front"]) == len(j["front"])
    for a, b in zip(py["front"], j["front"]):
        assert a["wt"] is None and b["wt"] is None and a["cuspidal"]
        assert abs(a["kinv_mean"] - b["kinv_mean"]) < 1e-12
    with pytest.raises(ValueError, match="classes of the paper's family"):
        ortho3r.design(maximize="kinv_mean", wt="WT3", alpha3=87)


def test_numpy_conventions_broadcasting_scalars_and_errors():
    r = ortho3r.classify(np.full((3, 1), 2.0), np.linspace(1, 2, 4), 1)
    assert r["wt"].shape == (3, 4) and r["cuspidal"].dtype == bool
    s = ortho3r.classify(2, 1.5, 1)
    assert s["wt"] == 3 and isinstance(s["cusps"], int) and s["nearest_surface"] == "E2"
    with pytest.raises(ValueError, match=r"d3 must be > 0 \(got -1\)$"):
        ortho3r.classify(-1, 1, 1)
    with pytest.raises(ValueError, match=r"d4 must be > 0 \(got 0\) \(at index 2\)"):
        ortho3r.indices([1, 1, 1], [1, 2, 0], 1)
    with pytest.raises(ValueError, match="not a finite number"):
        ortho3r.classify(np.nan, 1, 1)
    with pytest.raises(ValueError):
        ortho3r.map("banana", 1.0)
    with pytest.raises(ValueError, match=r"\(n, 3\)"):
        ortho3r.track_path(2, 1.5, 1, np.zeros((4, 2)))


def test_long_array_calls_release_the_gil():
    d3, d4, r2 = random_manipulators(3000, 5)
    done = threading.Event()
    ticks = [0]

    def count():
        while not done.is_set():
            ticks[0] += 1
            time.sleep(0)

    t = threading.Thread(target=count)
    t.start()
    t0 = time.perf_counter()
    ortho3r.indices(d3, d4, r2)
    elapsed = time.perf_counter() - t0
    done.set()
    t.join()
    # the other Python thread ran all along (it would be frozen with the GIL held)
    assert ticks[0] > 1000, (ticks[0], elapsed)


def test_the_documented_example_runs(tmp_path):
    text = (ROOT / "docs" / "packages.md").read_text()
    block = re.search(r"## Python.*?```python\n(.*?)```", text, re.S).group(1)
    pytest.importorskip("matplotlib")
    os.environ["MPLBACKEND"] = "Agg"
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        exec(compile(block, "docs/packages.md", "exec"), {})
    finally:
        os.chdir(cwd)
    assert (tmp_path / "fig2.png").stat().st_size > 10_000


def test_arguments_as_users_pass_them():
    # a waypoint count beyond the CLI's cap is refused, not allocated
    with pytest.raises(ValueError, match="4 to 100000 waypoints"):
        ortho3r.circle(1, 0, 0.5, samples=10**9)
    with pytest.raises(ValueError, match="whole number"):
        ortho3r.circle(1, 0, 0.5, samples=10.5)
    # the CLI's checks: a circle across the axis, a line through NaN
    with pytest.raises(ValueError, match="ρ >= 0"):
        ortho3r.circle(0.1, 0, 0.5)
    with pytest.raises(ValueError, match="not a finite number"):
        ortho3r.line(float("nan"), 0, 1, 1)
    assert np.allclose(ortho3r.circle(1.3555, -0.5047, 0.4, 9)[[0, -1]], [[1.7555, 0, -0.5047]] * 2)
    # design: one bound as a string, lists of names, a fixed r2 as a number
    d = ortho3r.design(maximize=["kinv_mean"], wt=["WT3"], r2=1, d3=(1, 2), d4="1:2",
                       min="prop4=0.05")
    assert d["front"] and all(r["wt"] == "WT3" and r["r2"] == 1 and r["prop4"] >= 0.05
                              for r in d["front"])
    with pytest.raises(TypeError, match="no_cavity must be True or False"):
        ortho3r.design(no_cavity="no")
    with pytest.raises(ValueError, match="tolerance 1e-07 is below|tolerance 1e-7 is below"):
        ortho3r.design(tolerance=1e-7)
    # topology numbers are 1 to 9
    assert ortho3r.wt_label(3) == "WT3"
    for bad in (0, 10, 2.5):
        with pytest.raises(ValueError, match="1 to 9"):
            ortho3r.wt_label(bad)
    # lengths are numbers: no masked arrays, strings or booleans
    with pytest.raises(TypeError, match="masked"):
        ortho3r.classify(np.ma.masked_array([2.0, 3.0], mask=[0, 1]), 1.5, 1)
    for bad in ("2", True, None):
        with pytest.raises(TypeError, match="must be a number"):
            ortho3r.classify(bad, 1.5, 1)
    # maps: sizes are whole positive numbers, r2 in the domain
    with pytest.raises(ValueError, match="whole number"):
        ortho3r.map("wt", 1, shape=(-3, 4))
    with pytest.raises(ValueError, match="whole number"):
        ortho3r.map("wt", 1, shape=(10.5, 4))
    with pytest.raises(ValueError, match="r2 must be >= 0"):
        ortho3r.map("kinv_mean", -1, shape=(2, 2))
    with pytest.raises(ValueError, match="columns x rows <= 4000000"):
        ortho3r.map("wt", 1, shape=(2001, 2000))


def test_any_3r_robot_through_the_keywords_agrees_with_the_cli():
    # the family's twists are the family, exactly
    assert ortho3r.classify(2, 1.5, 1, alpha2=-90, alpha3=90, r3=0) == ortho3r.classify(2, 1.5, 1)
    # a twist off the family: the general analysis, the CLI's counts
    c = ortho3r.classify(2, 1.5, 1, alpha3=87)
    g = json.loads(cli("classify", "2", "1.5", "1", "--alpha3", "87", "--json"))
    assert (c["cusps"], c["nodes"], c["cuspidal"]) == (g["geometry"]["cusps"], g["geometry"]["nodes"], g["cuspidal"])
    assert c["wt"] == 0 and c["family"] is False and c["nearest_surface"] == ""
    # broadcast: an array of α3 with one of them the family's
    many = ortho3r.classify(2, 1.5, 1, alpha3=np.array([87.0, 90.0]))
    assert list(many["family"]) == [False, True] and many["wt"][1] == 3
    # every inverse solution reaches the point
    sols, _ = ortho3r.ik(2, 1.5, 1, 2.2, 0, 0.3, alpha2=-80, r3=0.1)
    j = json.loads(cli("ik", "2", "1.5", "1", "2.2", "0", "0.3", "--alpha2", "-80", "--r3", "0.1", "--json"))
    assert len(sols) == j["count"]
    assert np.allclose(sols, np.array(j["solutions"]), atol=1e-9)
    i = ortho3r.indices(2, 1.5, 1, alpha3=89.5)
    f = ortho3r.indices(2, 1.5, 1)
    assert abs(i["kinv_mean"] - f["kinv_mean"]) < 0.02
    with pytest.raises(ValueError, match="axes 1 and 2"):
        ortho3r.classify(2, 1.5, 1, alpha2=0.5)
    with pytest.raises(TypeError):
        ortho3r.classify(2, 1.5, 1, alpha3="87")


def test_joint_limits_through_the_keyword_agree_with_the_cli():
    sols, deg = ortho3r.ik(2, 1.5, 1, 2, 0.5, 0.3)
    kept, deg2, outside = ortho3r.ik(2, 1.5, 1, 2, 0.5, 0.3, limits=[None, (-90, 90), None])
    j = json.loads(cli("ik", 2, 1.5, 1, 2, 0.5, 0.3, "--limits=,-90:90,", "--json"))
    assert kept.shape == (j["count"], 3) and outside == j["outside_limits"]
    assert len(kept) + outside == len(sols)
    assert np.all(np.abs(kept[:, 1]) <= np.pi / 2 + 1e-12)
    np.testing.assert_allclose(kept, np.array(j["solutions"]).reshape(-1, 3), atol=1e-12)
    for stops, flag in [([None, (-90, 90), None], ",-90:90,"), ([(-120, 60), (-120, 120), None], "-120:60,-120:120,")]:
        w = ortho3r.cuspidal_within_limits(2, 1.5, 1, stops)
        c = json.loads(cli("classify", 2, 1.5, 1, f"--limits={flag}", "--json"))
        assert w["cuspidal_within_limits"] == c["cuspidal_within_limits"], flag
        assert w["limits"] == c["limits"], flag
    free = ortho3r.cuspidal_within_limits(2, 1.5, 1, None, alpha3=87)
    assert free["cuspidal_within_limits"] == free["cuspidal"] is True
    with pytest.raises(ValueError, match="MIN < MAX"):
        ortho3r.ik(2, 1.5, 1, 2, 0.5, 0.3, limits=[(5, 1), None, None])
    with pytest.raises(ValueError, match="three"):
        ortho3r.cuspidal_within_limits(2, 1.5, 1, [(0, 1)])


def test_indices_within_limits_agree_with_the_cli_and_broadcast():
    stops = [None, (-90, 90), None]
    got = ortho3r.indices([2.0, 2.5], 1.5, 1, limits=stops)
    for k, d3 in enumerate([2.0, 2.5]):
        j = json.loads(cli("indices", d3, 1.5, 1, "--limits=,-90:90,", "--json"))
        for key in ["kinv_mean", "kinv_max", "prop4", "prop3", "prop2", "prop1",
                    "prop_reachable", "vol4", "vol2", "vol_reachable"]:
            assert got[key][k] == pytest.approx(j[key], abs=1e-12), key
    one = ortho3r.indices(2, 1.5, 1, alpha3=87, limits=stops)
    assert isinstance(one["kinv_mean"], float)
    free = ortho3r.indices(2, 1.5, 1)
    # the box keeps less of the workspace than the free joints
    assert one["prop_reachable"] < free["prop_reachable"]
    # stops of a full turn are none: the unlimited answer
    wide = ortho3r.indices(2, 1.5, 1, limits=[(-180, 180), None, (0, 360)])
    assert wide == free
    with pytest.raises(ValueError, match="MIN < MAX"):
        ortho3r.indices(2, 1.5, 1, limits=[(5, 1), None, None])
    for bad in [(-np.inf, 0), (1e308, np.inf)]:
        with pytest.raises(ValueError, match="finite"):
            ortho3r.indices(2, 1.5, 1, limits=[bad, None, None])


def test_paths_and_designs_within_limits_equal_the_cli():
    stops = [None, (-120, 120), (-150, 150)]
    pts = ortho3r.circle(1.3555, -0.5047, 0.4, 120)
    t = ortho3r.track_path(2, 1.5, 1, pts, limits=stops)
    j = json.loads(cli("path", 2, 1.5, 1, "--circle", "1.3555,-0.5047,0.4", "--samples", 120,
                       "--limits=,-120:120,-150:150", "--json"))
    assert t["verdict"] == j["verdict"] and "joint stop" in t["verdict"]
    assert len(t["branches"]) == len(j["branches"])
    for a, b in zip(t["branches"], j["branches"]):
        if b.get("limit_at") is None:
            assert a["limit_at"] is None
        else:
            assert np.allclose(a["limit_at"], b["limit_at"], atol=1e-12)
            assert a["events"][-1] == "limit"
    # no stops: the unlimited tracking, without the key
    free = ortho3r.track_path(2, 1.5, 1, pts)
    assert "limit_at" not in free["branches"][0]
    py = ortho3r.design(maximize="kinv_mean", cuspidal="yes", d3="2:2.6", d4="1.2:1.8", r2="1:1",
                        limits=[None, (0, 180), None])
    jd = json.loads(cli("design", "--maximize", "kinv_mean", "--cuspidal", "yes", "--d3", "2:2.6",
                        "--d4", "1.2:1.8", "--r2", "1:1", "--limits=,0:180,", "--json"))
    assert len(py["front"]) == len(jd["front"]) and py["evaluated"] == jd["evaluated"]
    for a, b in zip(py["front"], jd["front"]):
        assert a["cuspidal_within_limits"] is True is b["cuspidal_within_limits"]
        assert abs(a["prop_reachable"] - b["prop_reachable"]) < 1e-12
