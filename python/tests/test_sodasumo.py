"""The Python module against the engine's own promises: the CLI's results bit for
bit, editable models, located load errors, batches with the GIL released."""
import json
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import sodasumo


def cli_bout(cli, a, b, *args):
    out = subprocess.run([cli, "bout", str(a), str(b), "--json", *args], check=True,
                         capture_output=True, text=True).stdout
    j = json.loads(out)
    return {k: j[k] for k in ("ruleset", "frames", "score", "winner", "first_contact", "tunnelled",
                              "trajectory_hash")}


@pytest.mark.parametrize("settings", [
    dict(ruleset="classic", seconds=20, left="auto", right="auto"),
    dict(ruleset="arena", seconds=20, left="auto", right="auto"),
    dict(ruleset="arena", seconds=7, left="mirrored", right="as-saved"),
    dict(ruleset="classic", seconds=5, left="inverted", right="mirrored"),
])
def test_bout_matches_the_cli_bit_for_bit(cli, project_models, settings):
    a, b = project_models / "caterpillar.xml", project_models / "bulldozer.xml"
    args = []
    for k, v in settings.items():
        args += [f"--{k}", str(v)]
    r = sodasumo.bout(sodasumo.load(a), sodasumo.load(b), **settings)
    assert r.to_dict() == cli_bout(cli, a, b, *args)
    assert r.trajectory_hash_hex == format(r.trajectory_hash, "016x")


def test_daintywalker_carefulslug_matches_the_cli(cli, shared_models):
    a, b = shared_models / "daintywalker.xml", shared_models / "carefulslug.xml"
    for rules in ("classic", "arena"):
        r = sodasumo.bout(sodasumo.load(a), sodasumo.load(b), ruleset=rules)
        assert r.to_dict() == cli_bout(cli, a, b, "--ruleset", rules)


def test_the_kernels_follow_sodasumo_vector_kernels_with_the_same_bits(project_models):
    # As in the CLI and soda_bench, so one machine can run (and time) the path
    # that CPUs without AVX-512F or AVX2 take.
    assert sodasumo.vector_kernels() in ("avx512f", "avx2", "sse2", "scalar")
    a, b = project_models / "caterpillar.xml", project_models / "inchworm.xml"
    code = ("import sodasumo, sys; "
            "r = sodasumo.bout(sodasumo.load(sys.argv[1]), sodasumo.load(sys.argv[2]), seconds=10); "
            "print(sodasumo.vector_kernels(), r.trajectory_hash)")

    def run(word):
        return subprocess.run([sys.executable, "-c", code, str(a), str(b)], capture_output=True, text=True,
                              env={**os.environ, "SODASUMO_VECTOR_KERNELS": word})

    baseline = run("baseline")
    assert baseline.returncode == 0, baseline.stderr
    kernels, trajectory_hash = baseline.stdout.split()
    assert kernels in ("sse2", "scalar")
    assert int(trajectory_hash) == sodasumo.bout(sodasumo.load(a), sodasumo.load(b), seconds=10).trajectory_hash
    bad = run("fastest")
    assert bad.returncode != 0
    assert "SODASUMO_VECTOR_KERNELS must be 'widest' or 'baseline', not 'fastest'" in bad.stderr


def test_load_errors_carry_the_loaders_message(cli, tmp_path, project_models):
    m = sodasumo.load(project_models / "inchworm.xml")
    m.friction = 7  # outside [0, 1]: export writes it, the loader refuses it
    bad = tmp_path / "bad.xml"
    bad.write_text(m.to_xml())
    with pytest.raises(sodasumo.LoadError) as e:
        sodasumo.load(bad)
    cli_err = subprocess.run([cli, "validate", str(bad)], capture_output=True, text=True).stdout
    assert e.value.where.startswith("Model (line") and "friction" in e.value.message
    assert f"{e.value.where}: {e.value.message}" in cli_err
    assert isinstance(e.value, ValueError)
    with pytest.raises(sodasumo.LoadError, match="not a SodaConstructor model"):
        sodasumo.load("<x/>")
    with pytest.raises(OSError):
        sodasumo.load(tmp_path / "missing.xml")


def test_a_model_loads_from_text_bytes_or_path_and_round_trips(project_models):
    path = project_models / "inchworm.xml"
    m = sodasumo.load(path)
    assert m.name == "inchworm"
    assert sodasumo.load(path.read_text()).canonical_hash == m.canonical_hash
    assert sodasumo.load(path.read_bytes()).canonical_hash == m.canonical_hash
    back = sodasumo.load(m.to_xml())
    back.name = m.name
    assert back == m


def test_models_are_editable_through_numpy(project_models):
    m = sodasumo.load(project_models / "caterpillar.xml")
    masses = m.masses
    assert masses.shape == (len(masses), 4) and masses.dtype == np.float64
    h = m.canonical_hash
    masses[:, 0] += 100  # a shift in x is the same creature
    m.masses = masses
    assert m.canonical_hash == h
    muscles = m.muscles
    muscles[:, 3] *= 0.5
    m.muscles = muscles
    assert m.canonical_hash != h
    m.wave.speed = 0.02
    m.gravity = 0.5
    edited = sodasumo.load(m.to_xml())
    assert edited.wave.speed == 0.02 and edited.gravity == 0.5
    np.testing.assert_array_equal(edited.muscles, m.muscles)
    m.check()
    springs = m.springs
    springs[0, 1] = len(masses) + 5
    with pytest.raises(ValueError, match="not the index of a mass"):
        m.springs = springs
    m.friction = 7
    with pytest.raises(sodasumo.LoadError, match="friction"):
        m.check()


def test_bouts_on_two_threads_equal_single_bouts_in_order(project_models):
    names = ["caterpillar", "bulldozer", "inchworm", "jelly_blob"]
    models = [sodasumo.load(project_models / f"{n}.xml") for n in names]
    pairs = [(a, b) for a in models for b in models if a is not b]
    one = sodasumo.bouts(pairs, threads=1, ruleset="arena", seconds=3)
    two = sodasumo.bouts(pairs, threads=2, ruleset="arena", seconds=3)
    singles = [sodasumo.bout(a, b, ruleset="arena", seconds=3) for a, b in pairs]
    assert [r.to_dict() for r in one] == [r.to_dict() for r in two] == [r.to_dict() for r in singles]


def test_a_bout_releases_the_gil(project_models):
    # This thread notes the time as it spins while a worker runs a batch. With
    # the GIL held for the batch it could only run in the switch interval after
    # the batch returned; released, its notes span the whole batch.
    a = sodasumo.load(project_models / "caterpillar.xml")
    b = sodasumo.load(project_models / "bulldozer.xml")
    state = {"started": False, "finished": False}

    def work():
        state["started"] = True
        state["begin"] = time.perf_counter()
        sodasumo.bouts([(a, b)] * 8, threads=1, seconds=60)
        state["finished"] = True

    t = threading.Thread(target=work)
    t.start()
    while not state["started"]:
        pass
    notes, spins = [], 0
    while not state["finished"]:
        spins += 1
        if spins % 64 == 0:
            notes.append(time.perf_counter())
    t.join()
    inside = [n for n in notes if n > state["begin"]]
    span = inside[-1] - inside[0] if inside else 0
    whole = time.perf_counter() - state["begin"]
    assert span > max(0.5 * whole, 4 * sys.getswitchinterval()), (span, whole)


def test_trajectory_is_frames_by_masses_by_xy(project_models):
    a = sodasumo.load(project_models / "caterpillar.xml")
    b = sodasumo.load(project_models / "inchworm.xml")
    t = sodasumo.trajectory(a, b, ruleset="arena", seconds=2)
    assert t.shape == (2 * sodasumo.FRAMES_PER_SECOND + 1, len(a.masses) + len(b.masses), 2)
    assert np.isfinite(t).all()
    assert not np.array_equal(t[0], t[-1])


def test_solo_walks_the_way_natural_direction_says(project_models):
    for name in ("caterpillar", "inchworm", "bulldozer"):
        m = sodasumo.load(project_models / f"{name}.xml")
        d = sodasumo.solo(m, 60)
        assert isinstance(d, float)
        assert (1 if d >= 0 else -1) == sodasumo.natural_direction(m)


def test_variation_is_seeded_and_valid(project_models):
    a = sodasumo.load(project_models / "caterpillar.xml")
    b = sodasumo.load(project_models / "bulldozer.xml")
    for seed in range(1, 6):
        v = sodasumo.mutate(a, seed)
        assert v.ok and v.child == sodasumo.mutate(a, seed).child
        v.child.check()
        c = sodasumo.crossover(a, b, seed)
        assert c.op == "crossover" and c.ok
        c.child.check()
    assert len(sodasumo.mutate(a, 1, op="add_mass").child.masses) == len(a.masses) + 1
    with pytest.raises(ValueError):
        sodasumo.mutate(a, 1, op="teleport")


def test_the_example_breeder_drives_evolve(cli, project_models, tmp_path):
    example = os.path.join(os.path.dirname(__file__), "..", "examples", "breeder.py")
    env = dict(os.environ)
    r = subprocess.run([cli, "evolve", str(project_models / "inchworm.xml"), "--opponents", str(project_models),
                        "--population", "4", "--generations", "3", "--seconds", "2", "--seed", "5",
                        "--out", str(tmp_path), "--quiet", "--breeder", f"/usr/bin/python3 {example}"],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    rows = (tmp_path / "fitness.csv").read_text().splitlines()
    assert len(rows) == 4
    assert rows[2].split(",")[8] == "breeder"
