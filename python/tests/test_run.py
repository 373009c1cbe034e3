"""srpgnc.run and srpgnc.campaign against the srpgnc executable (its trajectory.csv, summary.json
and cases.csv, written by its own process and writers), dict scenarios against the same YAML
file, and bad input against the command line's message."""
import csv
import json

import numpy as np
import pytest
import yaml

import srpgnc
from conftest import CLI, S2, SOURCE, cli


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [r[k] for r in rows] for k in rows[0]}


def s2_doc():
    """S2 as a dict, its file paths made absolute (so that a copy can live anywhere)."""
    doc = yaml.safe_load(S2.read_text())
    doc["body"] = str(S2.parent / doc["body"])
    doc["gravity"]["file"] = str(S2.parent / doc["gravity"]["file"])
    return doc


def test_run_matches_the_command_line_bit_for_bit(scratch):
    result = srpgnc.run(S2)
    done = cli("run", str(S2), "--out", str(scratch), "--quiet")
    assert done.returncode == 0, done.stderr
    table = read_csv(scratch / "trajectory.csv")
    assert set(table) == set(result.trajectory)
    for name, column in table.items():
        if name in ("elements_status", "control_mode"):
            assert list(result.trajectory[name]) == column
        else:  # the CSV holds the shortest round-trip form: parsing it gives the same doubles
            np.testing.assert_array_equal(result.trajectory[name], np.array(column, dtype=float), err_msg=name)
    summary = json.loads((scratch / "summary.json").read_text())
    for key in ("wall_s", "scenario_file"):
        summary.pop(key), result.summary.pop(key)
    assert result.summary == summary
    assert result.converged and result.events == []


def test_dict_scenario_is_the_yaml_file(scratch):
    doc = yaml.safe_load(S2.read_text())  # relative paths: against base_dir
    doc["duration_day"] = 4
    doc["initial_state"]["dv_ach_mps"] = [0.0, 0.004, 0.001]
    from_dict = srpgnc.run(doc, base_dir=S2.parent)
    edited = scratch / "edited.yaml"
    text = S2.read_text().replace("duration_day: 35", "duration_day: 4").replace(
        "dv_ach_mps: [0.0, 0.005, 0.0]", "dv_ach_mps: [0.0, 0.004, 0.001]")
    (scratch / "paper").mkdir()
    edited = scratch / "paper/edited.yaml"  # the same relative paths from a copy of the folder layout
    edited.write_text(text.replace("../bodies/", str(S2.parent.parent / "bodies") + "/").replace(
        "../../data/", str(SOURCE / "data") + "/"))
    from_file = srpgnc.run(edited)
    assert from_dict.trajectory["t_day"][-1] == 4.0
    for name in ("x_ACH_m", "vz_ACH_mps", "alpha_rad", "V"):
        np.testing.assert_array_equal(from_dict.trajectory[name], from_file.trajectory[name])


@pytest.mark.parametrize("change, key", [
    (lambda d: d["spacecraft"].update(sigma_m2_per_kg=-1.0), "spacecraft.sigma_m2_per_kg"),
    (lambda d: d.pop("epoch"), "epoch"),
    (lambda d: d["controller"].update(type="magic"), "controller.type"),
])
def test_bad_input_raises_value_error_with_the_cli_message(scratch, change, key):
    doc = s2_doc()
    change(doc)
    bad = scratch / "bad.yaml"
    bad.write_text(yaml.safe_dump(doc))
    with pytest.raises(ValueError) as error:
        srpgnc.run(bad, base_dir=S2.parent)
    done = cli("validate", str(bad))
    assert done.returncode == 2
    assert key in str(error.value)
    assert done.stderr.strip() == "srpgnc: error: " + str(error.value)


def test_missing_file_and_wrong_type():
    with pytest.raises(ValueError, match="/nonexistent.yaml: cannot open file"):
        srpgnc.run("/nonexistent.yaml")
    with pytest.raises(TypeError):
        srpgnc.run(42)


def test_campaign_matches_the_command_line(scratch):
    file = SOURCE / "scenarios/campaigns/capture_8mmps.yaml"
    result = srpgnc.campaign(file, cases=4, jobs=2)
    done = cli("campaign", str(file), "--cases", "4", "--jobs", "2", "--out", str(scratch), "--quiet")
    assert done.returncode == 0, done.stderr
    table = read_csv(scratch / "cases.csv")
    assert set(table) == set(result.cases)
    for name, column in table.items():
        if name in ("outcome", "message"):
            assert list(result.cases[name]) == column, name
        elif name != "wall_s":
            expected = np.array([float(v) if v else np.nan for v in column])
            np.testing.assert_array_equal(result.cases[name], expected, err_msg=name)
    assert result.summary["outcomes"] == json.loads((scratch / "campaign.json").read_text())["outcomes"]
    with pytest.raises(ValueError, match="jobs"):
        srpgnc.campaign(file, jobs=0)
