# The `actsee` Python module against the command line: the same
# numbers for the same arguments and seeds, the same one-line messages for
# bad input, and a robot's loop through Planner.
import json
import os

import numpy
import pytest

import actsee

CASES = range(1, 9)


def cli_error(result):
    """The message the command line printed, without its 'actsee: ' prefix."""
    line = result.stderr.strip()
    assert line.startswith("actsee: ") and "\n" not in line, line
    return line[len("actsee: "):]


# --- plan: the same dict as `actsee plan --json`, to the last digit ---------

def without_timing(d):
    return {k: v for k, v in d.items() if k not in ("mean_planning_ms_per_step", "planning_ms")}


@pytest.mark.parametrize("case", CASES)
def test_plan_equals_cli_despot(cli, scenario, case):
    args = dict(runs=3, seed=7, trials=30)
    expected = cli.json("plan", "--table", "builtin:synthetic", "--scenario", scenario(case), "--planner",
                        "despot", "--runs", 3, "--seed", 7, "--trials", 30, "--json")
    got = actsee.plan("builtin:synthetic", scenario(case), "despot", **args)
    assert list(got) == list(expected)  # same keys, same order
    assert without_timing(got) == without_timing(expected)


@pytest.mark.parametrize("name", ["greedy", "out-only"])
def test_plan_equals_cli_baselines(cli, scenario, name):
    expected = cli.json("plan", "--table", "builtin:synthetic", "--scenario", scenario(4), "--planner", name,
                        "--runs", 5, "--seed", 2, "--json")
    got = actsee.plan("builtin:synthetic", scenario(4), name, runs=5, seed=2)
    assert without_timing(got) == without_timing(expected)


def test_plan_counts_how_the_runs_ended(scenario):
    # Case 7: greedy moves to and fro until the step cap, every run.
    assert actsee.plan("builtin:synthetic", scenario(7), "greedy", runs=3, seed=1)["ends"] == {"step_cap": 3}
    got = actsee.plan("builtin:synthetic", scenario(4), "despot", runs=3, seed=7, trials=30)
    assert sum(got["ends"].values()) == 3
    assert got["ends"].get("found", 0) + got["ends"].get("none_right", 0) == round(got["success_rate"] * 3)


def test_plan_episode_seed_equals_cli_and_replays_the_run(cli, scenario):
    # The same one run as `actsee plan --episode-seed` (which the C++ replay tests hold to the
    # table1_runs.csv row of that seed).
    expected = cli.json("plan", "--table", "builtin:synthetic", "--scenario", scenario(4), "--planner",
                        "despot", "--episode-seed", 12345, "--trials", 30, "--json")
    got = actsee.plan("builtin:synthetic", scenario(4), "despot", trials=30, episode_seed=12345)
    assert got["episode_seed"] == 12345 and got["runs"] == 1
    assert without_timing(got) == without_timing(expected)
    with pytest.raises(actsee.Error, match="episode_seed"):
        actsee.plan("builtin:synthetic", scenario(4), "despot", seed=7, episode_seed=12345)
    with pytest.raises(actsee.Error, match="runs"):
        actsee.plan("builtin:synthetic", scenario(4), "despot", runs=3, episode_seed=12345)


def test_plan_target_prior_equals_cli(cli, scenario):
    expected = cli.json("plan", "--table", "builtin:synthetic", "--scenario", scenario(4), "--planner",
                        "despot", "--runs", 3, "--seed", 7, "--trials", 30, "--target-prior", 0.8, "--json")
    got = actsee.plan("builtin:synthetic", scenario(4), "despot", runs=3, seed=7, trials=30, target_prior=0.8)
    assert got["target_prior"] == 0.8
    assert without_timing(got) == without_timing(expected)
    planner = actsee.Planner("builtin:synthetic", scenario(4), trials=30, target_prior=0.8)
    assert planner.new_belief().target_probabilities[0] == pytest.approx(0.8)
    with pytest.raises(actsee.Error, match="target_prior"):
        actsee.Planner("builtin:synthetic", scenario(4), target_prior=1.0)


def test_plan_discount_equals_cli(cli, scenario):
    expected = cli.json("plan", "--table", "builtin:synthetic", "--scenario", scenario(4), "--planner",
                        "despot", "--runs", 3, "--seed", 7, "--trials", 30, "--discount", 0.5, "--json")
    got = actsee.plan("builtin:synthetic", scenario(4), "despot", runs=3, seed=7, trials=30, discount=0.5)
    assert got["discount"] == 0.5
    assert without_timing(got) == without_timing(expected)
    # None is the paper's 0.95, as the command line without --discount.
    default = actsee.plan("builtin:synthetic", scenario(4), "despot", runs=3, seed=7, trials=30)
    paper = actsee.plan("builtin:synthetic", scenario(4), "despot", runs=3, seed=7, trials=30, discount=0.95)
    assert default["discount"] == 0.95
    assert without_timing(default) == without_timing(paper)
    assert default["clairvoyant_value"] != got["clairvoyant_value"]
    # The Planner's search is discounted by it: other bounds at the root.
    far = actsee.Planner("builtin:synthetic", scenario(4), trials=30, discount=0.99)
    near = actsee.Planner("builtin:synthetic", scenario(4), trials=30)
    assert far.act(far.new_belief()).root_upper != near.act(near.new_belief()).root_upper
    for bad in (0.0, 1.0, 1.5, float("nan"), "0.9", True):
        with pytest.raises(actsee.Error, match="discount"):
            actsee.Planner("builtin:synthetic", scenario(4), discount=bad)
        with pytest.raises(actsee.Error, match="discount"):
            actsee.plan("builtin:synthetic", scenario(4), "greedy", runs=1, discount=bad)


def test_plan_rewards_equals_cli(cli, scenario, tmp_path):
    rewards = tmp_path / "rewards.yaml"
    rewards.write_text("none_wrong: -1000\nmove_inside_per_cell: -2\n")
    expected = cli.json("plan", "--table", "builtin:synthetic", "--scenario", scenario(4), "--planner",
                        "despot", "--runs", 3, "--seed", 7, "--trials", 30, "--rewards", rewards, "--json")
    got = actsee.plan("builtin:synthetic", scenario(4), "despot", runs=3, seed=7, trials=30,
                      rewards={"none_wrong": -1000, "move_inside_per_cell": -2.0})
    assert got["rewards"]["none_wrong"] == -1000 and got["rewards"]["move_inside_per_cell"] == -2
    assert got["rewards"]["find_correct"] == 10
    assert without_timing(got) == without_timing(expected)
    # None, {} and the paper's values are the paper's rewards: no "rewards" key, as the
    # command line without --rewards.
    default = actsee.plan("builtin:synthetic", scenario(4), "despot", runs=3, seed=7, trials=30)
    assert "rewards" not in default
    assert without_timing(default) == without_timing(
        actsee.plan("builtin:synthetic", scenario(4), "despot", runs=3, seed=7, trials=30, rewards={}))
    assert default["clairvoyant_value"] != got["clairvoyant_value"]
    cheap = actsee.Planner("builtin:synthetic", scenario(4), trials=30, rewards={"move_inside_per_cell": -2})
    paper = actsee.Planner("builtin:synthetic", scenario(4), trials=30)
    assert cheap.act(cheap.new_belief()).root_upper != paper.act(paper.new_belief()).root_upper
    for bad, key in (({"bogus": 1}, "bogus"), ({"none_wrong": "x"}, "none_wrong"),
                     ({"none_wrong": True}, "none_wrong"), ({"none_wrong": 50}, "none_wrong"),
                     ([1], "rewards")):
        with pytest.raises(actsee.Error, match=key):
            actsee.Planner("builtin:synthetic", scenario(4), rewards=bad)
        with pytest.raises(actsee.Error, match=key):
            actsee.plan("builtin:synthetic", scenario(4), "greedy", runs=1, rewards=bad)


def test_plan_trace_equals_the_cli_trace(cli, scenario, tmp_path):
    path = tmp_path / "trace.jsonl"
    cli("plan", "--table", "builtin:synthetic", "--scenario", scenario(2), "--planner", "despot", "--runs", 2,
        "--seed", 1, "--trials", 20, "--trace", path)
    got = actsee.plan("builtin:synthetic", scenario(2), "despot", runs=2, seed=1, trials=20, trace=True)
    expected = [json.loads(line) for line in path.read_text().splitlines()]
    # Per run, its first line (step None: the prior and the first look), then one per step.
    assert [line["step"] for line in got["trace"]].count(None) == 2
    assert len(got["trace"]) == 2 + round(got["mean_steps"] * 2)
    assert got["trace"][-1]["action"].startswith("DECLARE")
    assert [without_timing(line) for line in got["trace"]] == [without_timing(line) for line in expected]
    assert [list(line) for line in got["trace"]] == [list(line) for line in expected]


def test_plan_with_a_table_file_equals_cli(cli, scenario, tmp_path):
    table = tmp_path / "demo.ptab"
    cli("tables", "synthetic", "--out", table)
    expected = cli.json("plan", "--table", table, "--scenario", scenario(1), "--runs", 2, "--trials", 20, "--json")
    got = actsee.plan(str(table), scenario(1), runs=2, trials=20)
    assert without_timing(got) == without_timing(expected)
    # A Table object in place of the path gives the same numbers.
    again = actsee.plan(actsee.load_table(table), scenario(1), runs=2, trials=20)
    assert without_timing(again) == without_timing(got)


# --- tables and scenes --------------------------------------------------------

def test_load_table_arrays(cli, tmp_path):
    path = tmp_path / "demo.ptab"
    cli("tables", "synthetic", "--out", path)
    t = actsee.load_table(path)
    assert t.axes == ("theta", "cell", "observed")
    assert t.observed_names == t.type_names + ["not_seen"]
    shown = cli.json("tables", "show", path, "--json")
    assert shown["type_names"] == t.type_names
    n = len(t.type_names)
    from_memory = actsee.table_from_bytes(path.read_bytes(), "demo")
    for a, name in enumerate(t.type_names):
        p = t.probabilities(name)
        assert p.dtype == numpy.float32
        assert p.shape == (t.theta_levels, t.cells(name), n + 1)
        assert numpy.allclose(p.sum(axis=2), 1.0, atol=1e-4)
        assert numpy.array_equal(p, t.probabilities(a))  # by name or by index
        assert t.counts(name).shape == p.shape[:2]
        # The synthetic table's look concentrations are all 0 (today's rule), as shown.
        a_rows = t.concentrations(name)
        assert a_rows.dtype == numpy.float32 and a_rows.shape == p.shape[:2]
        assert numpy.array_equal(a_rows, numpy.array(shown["concentrations"][a], dtype=numpy.float32))
        assert not a_rows.any()
        assert len(t.cell_labels(name)) == t.cells(name)
        # `tables show --json` prints the readings of each row (not "not seen").
        assert numpy.array_equal(numpy.array(shown["probabilities"][a], dtype=numpy.float32), p[:, :, :n])
        assert numpy.array_equal(from_memory.probabilities(name), p)
        assert numpy.array_equal(from_memory.counts(name), t.counts(name))
    # No confusion groups and every eps 0 (the synthetic table), as shown.
    assert t.confusion_groups == shown["confusion_groups"] == [0] * n
    eps = t.confusable_weights
    assert eps.dtype == numpy.float32 and eps.shape == (n, t.theta_levels)
    assert numpy.array_equal(eps, numpy.array(shown["confusable_weights"], dtype=numpy.float32))
    assert not eps.any()
    with pytest.raises(actsee.Error, match="type 'purple' is not in the table"):
        t.probabilities("purple")


@pytest.mark.parametrize("case", CASES)
def test_check_scene_equals_cli(cli, scenario, case):
    expected = cli.json("scene", "check", scenario(case), "--json")
    assert actsee.check_scene(scenario(case)) == expected


def test_scene_from_dict_equals_file(scenario):
    from_file = actsee.load_scene(scenario(4))
    from_dict = actsee.load_scene(from_file.to_dict())
    assert from_dict.to_dict() == from_file.to_dict()
    a = actsee.check_scene(from_dict)
    b = actsee.check_scene(from_file)
    assert a["objects"] == b["objects"] and a["scene"] == "scene dict"


# --- bad input: actsee.Error with the command line's message --------------

def test_truncated_table_raises_the_cli_message(cli, scenario, tmp_path):
    good = tmp_path / "demo.ptab"
    cli("tables", "synthetic", "--out", good)
    bad = tmp_path / "cut.ptab"
    bad.write_bytes(good.read_bytes()[:100])
    message = cli_error(cli("tables", "show", bad, expect=1))
    with pytest.raises(actsee.Error) as e:
        actsee.load_table(bad)
    assert str(e.value) == message
    with pytest.raises(actsee.Error) as e:
        actsee.plan(str(bad), scenario(1), runs=1, trials=5)
    assert str(e.value) == cli_error(cli("plan", "--table", bad, "--scenario", scenario(1), "--runs", 1,
                                         "--trials", 5, expect=1))


def test_scene_file_errors_raise_the_cli_message(cli, tmp_path):
    bad = tmp_path / "off_shelf.yaml"
    bad.write_text("target: pink_blue\nobjects:\n  - {type: pink_blue, x: 30, y: 8, theta: 0}\n")
    message = cli_error(cli("scene", "check", bad, expect=1))
    with pytest.raises(actsee.Error) as e:
        actsee.check_scene(bad)
    assert str(e.value) == message
    unknown = tmp_path / "unknown_key.yaml"
    unknown.write_text("target: pink_blue\nobjects:\n  - {type: pink_blue, x: 3, y: 8, theta: 0, colour: red}\n")
    with pytest.raises(actsee.Error) as e:
        actsee.load_scene(unknown)
    assert str(e.value) == cli_error(cli("scene", "check", unknown, expect=1))


def test_scene_dict_errors_name_the_field():
    with pytest.raises(actsee.Error, match=r"^scene dict: objects\[0\]\.colour: unknown key"):
        actsee.load_scene({"target": "pink_blue",
                           "objects": [{"type": "pink_blue", "x": 3, "y": 8, "theta": 0, "colour": "red"}]})
    with pytest.raises(actsee.Error, match=r"^scene dict: objects\[0\]\.x: 30 out of range 0\.\.11$"):
        actsee.load_scene({"target": "pink_blue", "objects": [{"type": "pink_blue", "x": 30, "y": 8, "theta": 0}]})
    with pytest.raises(actsee.Error, match=r"^scene dict: target: unknown type 'purple'"):
        actsee.load_scene({"target": "purple", "objects": []})
    with pytest.raises(actsee.Error, match=r"objects\[0\]\.y: expected an integer, got '2.5'"):
        actsee.load_scene({"target": "pink_blue", "objects": [{"type": "pink_blue", "x": 3, "y": 2.5, "theta": 0}]})


def test_budget_errors(cli, scenario):
    # The command line refuses a budget <= 0 as a usage error (exit 2, CLI11's
    # message naming the flag); the module raises actsee.Error naming the keyword.
    for flag, keyword, value in (("--trials", "trials", 0), ("--time-ms", "time_ms", -5)):
        with pytest.raises(actsee.Error, match=rf"^{keyword}: must be between 1 and 100000000, got {value}$"):
            actsee.plan("builtin:synthetic", scenario(1), runs=1, **{keyword: value})
        with pytest.raises(actsee.Error, match=rf"^{keyword}: must be between 1 and 100000000, got {value}$"):
            actsee.Planner("builtin:synthetic", scenario(1), **{keyword: value})
        r = cli("plan", "--table", "builtin:synthetic", "--scenario", scenario(1), flag, value, expect=2)
        assert flag in r.stderr
    with pytest.raises(actsee.Error, match="^trials and time_ms: give one budget, not both$"):
        actsee.Planner("builtin:synthetic", scenario(1), trials=5, time_ms=5)
    with pytest.raises(actsee.Error, match="unknown planner 'random'"):
        actsee.Planner("builtin:synthetic", scenario(1), "random")
    assert "unknown planner 'random'" in cli_error(
        cli("plan", "--table", "builtin:synthetic", "--scenario", scenario(1), "--planner", "random", expect=1))


def test_table_that_does_not_fit_the_scene(cli, scenario, source_dir, tmp_path):
    # A catalog with a seventh type; a scene that uses it; the six-type table.
    catalog = tmp_path / "catalog.yaml"
    text = open(os.path.join(source_dir, "configs", "catalog.yaml")).read()
    catalog.write_text(text.rstrip("\n") + "\n" + SEVENTH_TYPE)
    scene = tmp_path / "scene.yaml"
    scene.write_text("target: pink_blue\nobjects:\n  - {type: red_block, x: 9, y: 8, theta: 0}\n"
                     "  - {type: pink_blue, x: 3, y: 8, theta: 0}\n")
    table = tmp_path / "six.ptab"
    cli("tables", "synthetic", "--out", table)
    message = cli_error(cli("plan", "--catalog", catalog, "--table", table, "--scenario", scene, "--runs", 1,
                            "--trials", 5, expect=1))
    with pytest.raises(actsee.Error) as e:
        actsee.plan(str(table), str(scene), runs=1, trials=5, catalog=catalog)
    assert str(e.value) == message
    with pytest.raises(actsee.Error, match=r"objects\[0\]\.type red_block is not in the table"):
        actsee.Planner(str(table), str(scene), trials=5, catalog=catalog)


SEVENTH_TYPE = """  - name: red_block
    shape: box
    length_cm: 4.0
    width_cm: 4.0
    height_cm: 8.0
    colours:
      - {region: all, rgb: [200, 30, 30]}
"""


# --- the robot's loop ------------------------------------------------------------

def run_loop(planner, truth_readings, steps=30):
    """Acts until a declaration; the readings are those of the true world (pink_blue is the target)."""
    belief = planner.new_belief(truth_readings(None))
    actions = []
    while not belief.ended and belief.step < steps:
        step = planner.act(belief)
        actions.append(step.action.name)
        done = step.action.kind.startswith("declare")
        planner.update(belief, step.action, None if done else truth_readings(step.action))
    return actions, belief


def test_planner_loop_finds_the_target(scenario):
    p = actsee.Planner("builtin:synthetic", scenario(2), "despot", trials=30, seed=4)
    scene = actsee.load_scene(scenario(2)).to_dict()
    true_types = [o["type"] for o in scene["objects"]]
    actions, belief = run_loop(p, lambda action: true_types)
    assert actions[-1] == "DECLARE_FIND(0)", actions
    assert belief.ended and belief.step == len(actions)
    again, _ = run_loop(actsee.Planner("builtin:synthetic", scenario(2), "despot", trials=30, seed=4),
                        lambda action: true_types)
    assert again == actions  # same seed, same trial budget: same actions


def test_update_moves_and_removes(scenario):
    p = actsee.Planner("builtin:synthetic", scenario(2), "greedy")
    b = p.new_belief()
    assert b.target_probabilities[0] == pytest.approx(0.5)  # pink_blue or yellow_blue, uniform
    p.update(b, actsee.Action.move_outside(1), ["pink_blue", actsee.NO_READING, None])
    assert b.on_shelf == [True, False, True]
    assert b.target_probabilities[1] == 0.0
    assert b.target_probabilities[0] > 0.5  # read as pink_blue
    before = b.poses[2]
    p.update(b, actsee.Action.move_inside(2, 5, 12), [actsee.NO_READING] * 3)
    assert b.poses[2] == (5, 12, before[2])
    p.update(b, actsee.Action.declare_find(0))
    assert b.ended
    with pytest.raises(actsee.Error, match="episode ended"):
        p.act(b)


def test_update_bad_input(scenario):
    p = actsee.Planner("builtin:synthetic", scenario(2), "greedy")
    b = p.new_belief()
    with pytest.raises(actsee.Error, match=r"^readings: 4 readings for 3 objects"):
        p.update(b, actsee.Action.move_outside(2), ["pink_blue"] * 4)
    with pytest.raises(actsee.Error, match=r"type 'purple' is not in the table"):
        p.update(b, actsee.Action.move_outside(2), ["purple", None, None])
    with pytest.raises(actsee.Error, match=r"readings\[1\]: 9 is neither a table type"):
        p.update(b, actsee.Action.move_outside(2), [None, 9, None])
    with pytest.raises(actsee.Error, match="occluded, it cannot be grasped"):
        p.update(b, actsee.Action.move_outside(0), [None] * 3)
    with pytest.raises(actsee.Error, match="object 7 out of range"):
        p.update(b, actsee.Action.move_outside(7), [None] * 3)
    with pytest.raises(actsee.Error, match="collides"):
        p.update(b, actsee.Action.move_inside(2, 9, 8), [None] * 3)  # onto the cylinder
    other = actsee.Planner("builtin:synthetic", scenario(2), "greedy").new_belief()
    with pytest.raises(actsee.Error, match="another planner"):
        p.act(other)
    assert b.step == 0 and b.on_shelf == [True, True, True]  # refused updates changed nothing
