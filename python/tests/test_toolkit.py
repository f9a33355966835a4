# The toolkit's jobs through the `actsee` Python module, against the command
# line on the same files and seeds: a dataset read into numpy
# arrays, classifier confusion by occlusion, and the planner with perception
# in the loop; bad files raise actsee.Error with the command line's message.
import filecmp
import json
import os

import numpy
import pytest

import actsee

from test_bindings import cli_error, without_timing


@pytest.fixture(scope="session")
def toolkit(cli, source_dir, tmp_path_factory):
    """A small training set, a held-out test set and the models trained on the first (actsee's CLI)."""
    d = tmp_path_factory.mktemp("toolkit")
    files = {"train": d / "train.h5", "test": d / "test.h5", "models": d / "models", "table": d / "demo.ptab"}
    config = os.path.join(source_dir, "configs", "datagen.yaml")
    cli("datagen", "--config", config, "--scenes", 60, "--seed", 11, "--threads", 2, "--out", files["train"])
    cli("datagen", "--config", config, "--scenes", 12, "--seed", 12, "--threads", 2, "--out", files["test"])
    cli("train", "svm", "--data", files["train"], "--out", files["models"], "--folds", 2, "--threads", 2)
    cli("train", "position", "--data", files["train"], "--out", files["models"], "--folds", 2, "--threads", 2)
    cli("tables", "synthetic", "--out", files["table"])
    return files


# --- load_dataset --------------------------------------------------------------

def test_load_dataset_columns_agree_with_the_cli_coverage(cli, toolkit):
    path = toolkit["test"]
    data = actsee.load_dataset(path)
    coverage = cli.json("datagen", "coverage", path, "--json")
    c = data["clusters"]
    rows = len(c["type"])
    assert rows > 0
    spec = data["feature_spec"]
    assert c["histogram"].shape == (rows, spec["hue_bins"] * spec["saturation_bins"] * spec["value_bins"])
    assert c["occupancy"].shape == (rows, spec["occupancy_nx"] * spec["occupancy_ny"] * spec["occupancy_nz"])
    assert c["geometry"].shape == (rows, spec["geometry_dims"])
    assert c["type"].dtype == numpy.int32 and c["scene_id"].dtype == numpy.int64 and c["merged"].dtype == numpy.uint8
    for name in ("type", "theta_level", "occlusion_level", "occlusion_ratio", "cell", "x_cm", "y_cm",
                 "visib_fract", "px_count_all", "px_count_visib", "scene_id", "merged"):
        assert c[name].shape == (rows,), name
    assert c["region_ratio"].shape == (rows, 2)
    m = data["missed"]
    for name in ("scene_id", "type", "theta_level", "cell", "occlusion_ratio", "visib_fract", "px_count_visib"):
        assert m[name].shape == (len(m["type"]),), name
    assert m["region_ratio"].shape == (len(m["type"]), 2)
    assert len(m["type"]) == coverage["missed_objects"]
    assert int(data["scenes"]["missed_count"].sum()) == len(m["type"])
    # The coverage the command line counts per (type, theta, observation
    # cell) from the same file, here from the arrays: the labels are the file's.
    keep = c["merged"] == 0
    assert int((~keep).sum()) == coverage["merged_rows"]
    names = data["type_names"]
    for cell in coverage["cells"]:
        t = names.index(cell["type"])
        n = ((c["type"] == t) & (c["theta_level"] == cell["theta_level"]) & (c["cell"] == cell["cell"]) & keep).sum()
        assert int(n) == cell["count"], cell
        missed = ((m["type"] == t) & (m["theta_level"] == cell["theta_level"]) & (m["cell"] == cell["cell"])).sum()
        assert int(missed) == cell["missed"], cell
    assert len(data["scenes"]["scene_id"]) == coverage["scenes"]
    assert int(data["scenes"]["cluster_count"].sum()) == rows
    sums = c["histogram"].sum(axis=1)
    assert numpy.all((numpy.abs(sums - 1) < 1e-3) | (sums == 0))
    assert data["seed"] == 12 and data["total_scenes"] == 12 and data["shard_count"] == 1
    assert len(data["content_hash"]) == 16


def test_load_dataset_bad_files_raise_the_cli_message(cli, toolkit, tmp_path):
    whole = toolkit["test"].read_bytes()
    truncated = tmp_path / "truncated.h5"
    truncated.write_bytes(whole[: len(whole) // 2])
    not_hdf5 = tmp_path / "not.h5"
    not_hdf5.write_text("not an HDF5 file\n")
    for bad in (truncated, not_hdf5, tmp_path / "missing.h5"):
        message = cli_error(cli("datagen", "coverage", bad, expect=1))
        assert str(bad) in message
        with pytest.raises(actsee.Error) as e:
            actsee.load_dataset(bad)
        assert str(e.value) == message
    with pytest.raises(actsee.Error, match="^dataset: expected a path"):
        actsee.load_dataset(3)


# --- confusion -----------------------------------------------------------------

def test_confusion_writes_the_cli_report_byte_for_byte(cli, toolkit, tmp_path):
    by_cli, by_python = tmp_path / "cli", tmp_path / "python"
    printed = cli("evaluate", "confusion", "--data", toolkit["test"], "--models", toolkit["models"], "--out",
                  by_cli, "--bootstrap", 50, "--seed", 3).stdout
    got = actsee.confusion(toolkit["test"], toolkit["models"], by_python, bootstrap=50, seed=3)
    files = sorted(os.listdir(by_cli))
    assert "confusion.json" in files and sorted(os.listdir(by_python)) == files
    _, mismatch, errors = filecmp.cmpfiles(by_cli, by_python, files, shallow=False)
    assert mismatch == [] and errors == []
    assert got["report"] == json.loads((by_cli / "confusion.json").read_text())
    assert f"confusion: {got['clusters']} clusters" in printed and got["headline"] in printed
    # Another bootstrap seed moves the macro-F1 interval, not the counts.
    other = actsee.confusion(toolkit["test"], toolkit["models"], tmp_path / "other", bootstrap=50, seed=4)
    assert other["report"]["overall"]["samples"] == got["report"]["overall"]["samples"]


def test_confusion_bad_input(cli, toolkit, tmp_path):
    missing = tmp_path / "no_models"
    message = cli_error(cli("evaluate", "confusion", "--data", toolkit["test"], "--models", missing, "--out",
                            tmp_path / "r1", expect=1))
    with pytest.raises(actsee.Error) as e:
        actsee.confusion(toolkit["test"], missing, tmp_path / "r2")
    assert str(e.value) == message
    assert not (tmp_path / "r2").exists()
    with pytest.raises(actsee.Error, match="^look_pair_scenes: must be >= 0, got -1$"):
        actsee.fit_table(toolkit["test"], toolkit["models"], tmp_path / "c.ptab", look_pair_scenes=-1)
    with pytest.raises(actsee.Error, match="^confusable: 'maybe', expected 'fit' or 'off'$"):
        actsee.fit_table(toolkit["test"], toolkit["models"], tmp_path / "c.ptab", confusable="maybe")
    with pytest.raises(actsee.Error, match="^confusable tau: 1, expected in \\(0, 1\\)$"):
        actsee.fit_table(toolkit["test"], toolkit["models"], tmp_path / "c.ptab", confusable_tau=1.0)
    with pytest.raises(actsee.Error, match="out is the same file as the input"):
        actsee.confusion(toolkit["test"], toolkit["models"], toolkit["test"])
    with pytest.raises(actsee.Error, match="^bootstrap: must be between 1 and 100000, got 0$"):
        actsee.confusion(toolkit["test"], toolkit["models"], tmp_path / "r3", bootstrap=0)


# --- plan with perception in the loop ----------------------------------------

@pytest.mark.parametrize("name,extra", [("greedy", ()), ("despot", ("--trials", 15))])
def test_plan_with_perception_equals_the_cli(cli, scenario, toolkit, name, extra):
    expected = cli.json("plan", "--table", toolkit["table"], "--scenario", scenario(2), "--planner", name,
                        "--runs", 2, "--seed", 5, "--perception", toolkit["models"], *extra, "--json")
    budget = {"trials": 15} if extra else {}
    got = actsee.plan(str(toolkit["table"]), scenario(2), name, runs=2, seed=5, perception=str(toolkit["models"]),
                      **budget)
    assert "perception" in got and got["perception"]["models"] == str(toolkit["models"])
    assert without_timing(got) == without_timing(expected)
    assert list(got) == list(expected)


def test_plan_perception_bad_input(cli, scenario, toolkit, tmp_path):
    args = ("plan", "--table", toolkit["table"], "--scenario", scenario(2), "--runs", 1)
    message = cli_error(cli(*args, "--perception", tmp_path / "none", expect=1))
    with pytest.raises(actsee.Error) as e:
        actsee.plan(toolkit["table"], scenario(2), runs=1, perception=tmp_path / "none")
    assert str(e.value) == message
    with pytest.raises(actsee.Error, match="^on_segmentation_failure: expected recover or fail, got 'retry'$"):
        actsee.plan(toolkit["table"], scenario(2), runs=1, perception=toolkit["models"],
                    on_segmentation_failure="retry")
    with pytest.raises(actsee.Error, match="^pictures: needs perception=models/$"):
        actsee.plan(toolkit["table"], scenario(2), runs=1, pictures=tmp_path / "p")


# --- fit_table -----------------------------------------------------------------

def test_fit_table_writes_the_cli_table_byte_for_byte(cli, toolkit, tmp_path):
    # The held-out set stands in for a calibration set: it is not the SVM's training set.
    by_cli, by_python = tmp_path / "cli.ptab", tmp_path / "python.ptab"
    printed = cli("tables", "fit", "--data", toolkit["test"], "--models", toolkit["models"], "--out", by_cli,
                  "--folds", 2, "--seed", 3, "--tie-cylinder-theta").stdout
    got = actsee.fit_table(toolkit["test"], toolkit["models"], by_python, folds=2, seed=3, tie_cylinder_theta=True)
    assert by_python.read_bytes() == by_cli.read_bytes()
    assert got["out"] == str(by_python)
    assert (f"{toolkit['test']}: {got['clusters']} clusters and {got['missed_objects']} missed objects, "
            f"{got['clusters_used']} used, {got['merged_left_out']} merged left out") in printed
    cv = got["cross_validation"]
    assert cv["folds"] == 2 and cv["fits"] > 0
    assert f"priors by 2-fold cross-validation over scenes ({cv['fits']} fits)" in printed
    assert f"Ceres: {got['termination']} ({got['iterations']} iterations)" in printed
    table = actsee.load_table(by_cli)
    assert got["table"].provenance == table.provenance
    assert table.provenance["calibration.path"] == str(toolkit["test"])
    assert table.provenance["fit.cv_folds"] == "2"
    # The look concentration from two fresh renders of each of the set's 12 scenes (the default).
    assert table.provenance["fit.concentration_method"] == "look_pairs"
    assert table.provenance["fit.concentration_look_pair_scenes"] == "12"
    for name in table.type_names:
        assert numpy.array_equal(got["table"].probabilities(name), table.probabilities(name))
        assert numpy.array_equal(got["table"].concentrations(name), table.concentrations(name))
    # The two-tone boxes are one confusion group; their eps fitted as the command line's.
    assert table.confusion_groups == [1, 1, 0, 0, 0, 0]
    assert table.provenance["fit.confusable_method"] == "fit"
    assert numpy.array_equal(got["table"].confusable_weights, table.confusable_weights)
    # Without cross-validation, in memory only: the command line's --no-cross-validation.
    plain_cli = tmp_path / "plain.ptab"
    cli("tables", "fit", "--data", toolkit["test"], "--models", toolkit["models"], "--out", plain_cli,
        "--no-cross-validation")
    plain = actsee.fit_table(toolkit["test"], toolkit["models"], None, cross_validation=False)
    assert plain["out"] is None and plain["cross_validation"] is None
    expected = actsee.load_table(plain_cli)
    assert plain["table"].provenance == expected.provenance
    for name in expected.type_names:
        assert numpy.array_equal(plain["table"].probabilities(name), expected.probabilities(name))
        assert numpy.array_equal(plain["table"].counts(name), expected.counts(name))
    # look_pair_scenes=0 and threads are the command line's --look-pair-scenes 0 and --threads.
    across_cli = tmp_path / "across.ptab"
    cli("tables", "fit", "--data", toolkit["test"], "--models", toolkit["models"], "--out", across_cli,
        "--no-cross-validation", "--look-pair-scenes", 0)
    across = actsee.fit_table(toolkit["test"], toolkit["models"], None, cross_validation=False,
                              look_pair_scenes=0, threads=2)
    assert across["table"].provenance == actsee.load_table(across_cli).provenance
    assert across["table"].provenance["fit.concentration_method"] == "across_views"
    # confusable="off" and the confusable_* numbers are --confusable off and --confusable-*.
    off_cli, tuned_cli = tmp_path / "off.ptab", tmp_path / "tuned.ptab"
    cli("tables", "fit", "--data", toolkit["test"], "--models", toolkit["models"], "--out", off_cli,
        "--no-cross-validation", "--confusable", "off")
    off = actsee.fit_table(toolkit["test"], toolkit["models"], None, cross_validation=False, confusable="off")
    assert off["table"].provenance == actsee.load_table(off_cli).provenance
    assert not numpy.any(off["table"].confusable_weights)
    cli("tables", "fit", "--data", toolkit["test"], "--models", toolkit["models"], "--out", tuned_cli,
        "--no-cross-validation", "--confusable-tau", 0.4, "--confusable-clear-max", 0.2, "--confusable-prior", 5,
        "--confusable-alpha", 0.5)
    tuned = actsee.fit_table(toolkit["test"], toolkit["models"], None, cross_validation=False, confusable_tau=0.4,
                             confusable_clear_max=0.2, confusable_prior=5, confusable_alpha=0.5)
    assert tuned["table"].provenance == actsee.load_table(tuned_cli).provenance
    assert tuned["table"].provenance["fit.confusable_prior"] == "5"
    assert numpy.array_equal(tuned["table"].confusable_weights, actsee.load_table(tuned_cli).confusable_weights)


def test_fit_table_bad_input(cli, toolkit, tmp_path):
    for data, models in ((toolkit["train"], toolkit["models"]), (toolkit["test"], tmp_path / "no_models")):
        message = cli_error(cli("tables", "fit", "--data", data, "--models", models, "--out", tmp_path / "a.ptab",
                                expect=1))
        with pytest.raises(actsee.Error) as e:
            actsee.fit_table(data, models, tmp_path / "b.ptab")
        assert str(e.value) == message
    assert not (tmp_path / "b.ptab").exists()
    with pytest.raises(actsee.Error, match="^folds: must be between 2 and 100, got 1$"):
        actsee.fit_table(toolkit["test"], toolkit["models"], tmp_path / "c.ptab", folds=1)
    with pytest.raises(actsee.Error, match="^look_pair_scenes: must be >= 0, got -1$"):
        actsee.fit_table(toolkit["test"], toolkit["models"], tmp_path / "c.ptab", look_pair_scenes=-1)
    with pytest.raises(actsee.Error, match="out is the same file as the input"):
        actsee.fit_table(toolkit["test"], toolkit["models"], toolkit["test"])
    with pytest.raises(actsee.Error, match="^data: expected a path"):
        actsee.fit_table(3, toolkit["models"], tmp_path / "d.ptab")


# --- position and table calibration -----------------------------------------

def assert_same_directory(a, b):
    files = sorted(os.listdir(a))
    assert files and sorted(os.listdir(b)) == files
    _, mismatch, errors = filecmp.cmpfiles(a, b, files, shallow=False)
    assert mismatch == [] and errors == []


def test_position_writes_the_cli_report_byte_for_byte(cli, toolkit, tmp_path):
    by_cli, by_python = tmp_path / "cli", tmp_path / "python"
    printed = cli("evaluate", "position", "--data", toolkit["test"], "--models", toolkit["models"], "--out",
                  by_cli).stdout
    got = actsee.position(toolkit["test"], toolkit["models"], by_python, threads=1)
    assert_same_directory(by_cli, by_python)
    assert got["report"] == json.loads((by_cli / "position.json").read_text())
    assert f"position: {got['clusters']} clusters" in printed and got["headline"] in printed
    assert got["out"] == str(by_python)


@pytest.fixture(scope="session")
def calibration(cli, source_dir, toolkit):
    """A calibration set apart from the training and the test set."""
    path = toolkit["test"].parent / "calibration.h5"
    cli("datagen", "--config", os.path.join(source_dir, "configs", "datagen.yaml"), "--scenes", 12,
        "--seed", 13, "--threads", 2, "--out", path)
    return path


@pytest.fixture(scope="session")
def fitted_table(cli, toolkit, calibration):
    """A table fitted (by the CLI) on `calibration` over the catalog's cells; the synthetic one has
    whole-object cells only."""
    path = toolkit["test"].parent / "fitted.ptab"
    cli("tables", "fit", "--data", calibration, "--models", toolkit["models"], "--out", path,
        "--no-cross-validation")
    return path


def test_table_calibration_writes_the_cli_report_byte_for_byte(cli, toolkit, calibration, fitted_table,
                                                               tmp_path):
    common = ("--data", toolkit["test"], "--models", toolkit["models"], "--table", fitted_table)
    runs = ((("--folds", 3), dict(folds=3)), (("--calib", calibration), dict(calib=calibration)))
    for k, (extra, kwargs) in enumerate(runs):
        by_cli, by_python = tmp_path / f"cli{k}", tmp_path / f"python{k}"
        printed = cli("evaluate", "tables", *common, "--out", by_cli, *extra).stdout
        got = actsee.table_calibration(toolkit["test"], toolkit["models"], fitted_table, by_python, **kwargs)
        assert_same_directory(by_cli, by_python)
        assert got["report"] == json.loads((by_cli / "tables.json").read_text())
        assert f"tables: {got['clusters']} clusters" in printed and got["headline"] in printed


def test_position_and_table_calibration_bad_input(cli, toolkit, fitted_table, tmp_path):
    missing = tmp_path / "no_models"
    message = cli_error(cli("evaluate", "position", "--data", toolkit["test"], "--models", missing, "--out",
                            tmp_path / "r1", expect=1))
    with pytest.raises(actsee.Error) as e:
        actsee.position(toolkit["test"], missing, tmp_path / "r2")
    assert str(e.value) == message and not (tmp_path / "r2").exists()
    no_table = tmp_path / "none.ptab"
    message = cli_error(cli("evaluate", "tables", "--data", toolkit["test"], "--models", toolkit["models"],
                            "--table", no_table, "--out", tmp_path / "r3", expect=1))
    with pytest.raises(actsee.Error) as e:
        actsee.table_calibration(toolkit["test"], toolkit["models"], no_table, tmp_path / "r4")
    assert str(e.value) == message and not (tmp_path / "r4").exists()
    with pytest.raises(actsee.Error, match="^look_pair_scenes: must be >= 0, got -1$"):
        actsee.fit_table(toolkit["test"], toolkit["models"], tmp_path / "c.ptab", look_pair_scenes=-1)
    with pytest.raises(actsee.Error, match="out is the same file as the input"):
        actsee.table_calibration(toolkit["test"], toolkit["models"], fitted_table, fitted_table)
    with pytest.raises(actsee.Error, match="^folds: must be between 2 and 100, got 1$"):
        actsee.table_calibration(toolkit["test"], toolkit["models"], fitted_table, tmp_path / "r5", folds=1)
    with pytest.raises(actsee.Error, match="^threads: must be between 0 and 1024, got -1$"):
        actsee.position(toolkit["test"], toolkit["models"], tmp_path / "r6", threads=-1)


def test_reports_refuse_the_models_training_set_unless_allowed(cli, toolkit, fitted_table, tmp_path):
    # The models were trained on toolkit["train"]: figures on it are not held out.
    train, models = toolkit["train"], toolkit["models"]
    runs = (("confusion", actsee.confusion, (), dict(bootstrap=20), ("--bootstrap", 20), "SVM"),
            ("position", actsee.position, (), {}, (), "position regressor"),
            ("tables", actsee.table_calibration, (fitted_table,), dict(folds=2),
             ("--table", fitted_table, "--folds", 2), "SVM"))
    for command, function, table, kwargs, flags, model in runs:
        args = ("evaluate", command, "--data", train, "--models", models, *flags)
        message = cli_error(cli(*args, "--out", tmp_path / f"{command}_refused_cli", expect=1))
        assert message.startswith(f"{train}: this is the file the {model} was trained on"), message
        assert "allow_training_data=True" in message
        with pytest.raises(actsee.Error) as e:
            function(train, models, *table, tmp_path / f"{command}_refused", **kwargs)
        assert str(e.value) == message and not (tmp_path / f"{command}_refused").exists()
        by_cli, by_python = tmp_path / f"{command}_cli", tmp_path / f"{command}_python"
        cli(*args, "--allow-training-data", "--out", by_cli)
        got = function(train, models, *table, by_python, allow_training_data=True, **kwargs)
        assert got["report"]["provenance"]["on_training_data"] is True
        assert_same_directory(by_cli, by_python)
        # On held-out data the keyword is no mark and changes no byte.
        held_out = [function(toolkit["test"], models, *table, tmp_path / f"{command}_held_out{k}",
                             allow_training_data=allow, **kwargs) for k, allow in enumerate((False, True))]
        assert "on_training_data" not in held_out[1]["report"]["provenance"]
        assert_same_directory(tmp_path / f"{command}_held_out0", tmp_path / f"{command}_held_out1")


def test_table_calibration_refuses_sets_that_are_not_held_out_unless_allowed(cli, toolkit, calibration,
                                                                            fitted_table, tmp_path):
    # The table was fitted on `calibration`, the SVM trained on toolkit["train"]: scoring the table
    # on its own calibration set, or fitting the add-one baseline on the SVM's training set, is refused
    # unless allow_training_data=True (the command line's --allow-training-data), and marked.
    models = toolkit["models"]
    # Both were given to the command line by absolute paths, which tables fit and train record.
    cases = ((calibration, None, f"{calibration}: this is the file table {fitted_table} was fit on "
              f"(calibration.path {calibration}); evaluate the table on a held-out test set", "on_calibration_data"),
             (toolkit["test"], toolkit["train"], f"{toolkit['train']}: this is the file the SVM was trained on "
              f"(training_data.path {toolkit['train']}); fit the add-one baseline (--calib) on a set",
              "calibration_on_training_data"))
    for k, (data, calib, starts, mark) in enumerate(cases):
        flags = ("--calib", calib) if calib else ("--folds", 2)
        kwargs = dict(calib=calib) if calib else dict(folds=2)
        args = ("evaluate", "tables", "--data", data, "--models", models, "--table", fitted_table, *flags)
        message = cli_error(cli(*args, "--out", tmp_path / f"refused_cli{k}", expect=1))
        assert message.startswith(starts) and "allow_training_data=True" in message, message
        with pytest.raises(actsee.Error) as e:
            actsee.table_calibration(data, models, fitted_table, tmp_path / f"refused{k}", **kwargs)
        assert str(e.value) == message and not (tmp_path / f"refused{k}").exists()
        by_cli, by_python = tmp_path / f"allowed_cli{k}", tmp_path / f"allowed{k}"
        cli(*args, "--allow-training-data", "--out", by_cli)
        got = actsee.table_calibration(data, models, fitted_table, by_python, allow_training_data=True, **kwargs)
        provenance = got["report"]["provenance"]
        assert provenance[mark] is True
        assert {"on_training_data", "on_calibration_data", "calibration_on_training_data"} & set(provenance) == {mark}
        assert_same_directory(by_cli, by_python)
