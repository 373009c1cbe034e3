"""The plot tools say what they show. Oracles: the figures' own artists (axis labels, legend
entries, titles) and cases.csv's values read as numbers: a fixed value written as 8 and as
7.9999999999999991 (the shortest forms of two doubles one ulp apart) is not a dispersion."""
import csv
import importlib.util
import json
import sys

import matplotlib

matplotlib.use("Agg")
import pytest  # noqa: E402

from conftest import SOURCE, cli  # noqa: E402


def tool(name):
    if str(SOURCE / "tools") not in sys.path:  # the tools import plot_common from their folder
        sys.path.insert(0, str(SOURCE / "tools"))
    spec = importlib.util.spec_from_file_location(name, SOURCE / "tools" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def captured(module, monkeypatch):
    figures = {}
    monkeypatch.setattr(module, "save", lambda fig, out: figures.__setitem__(out.rsplit("/", 1)[-1], fig))
    return figures


def test_run_plots_use_one_angle_unit_and_label_every_line(tmp_path, monkeypatch):
    assert cli("run", "--out", str(tmp_path), "--quiet").returncode == 0
    plot_run = tool("plot_run")
    figures = captured(plot_run, monkeypatch)
    data, summary = plot_run.load(str(tmp_path))
    for name, fn in (("attitude.png", plot_run.plot_attitude), ("elements.png", plot_run.plot_elements),
                     ("a_e_contours.png", plot_run.plot_ae)):
        fn(data, summary, str(tmp_path / name))
    attitude = figures["attitude.png"]
    assert [ax.get_ylabel() for ax in attitude.axes] == ["alpha [deg]", "beta [deg]"]
    elements = figures["elements.png"]
    legend = [t.get_text() for t in elements.axes[0].get_legend().get_texts()]
    assert any(text.startswith("convergence window start") for text in legend), legend  # the green line is named
    colourbar = figures["a_e_contours.png"].axes[-1]
    assert "s^2" in colourbar.get_ylabel(), colourbar.get_ylabel()  # the colour bar's unit


def test_campaign_plots_compare_numbers_and_have_titles(tmp_path, monkeypatch):
    plot_campaign = tool("plot_campaign")
    assert not plot_campaign.varies([8.0, float("7.9999999999999991")])
    assert plot_campaign.varies([8.0, 8.1])
    assert not plot_campaign.varies([float("nan"), 3.0])
    campaign = SOURCE / "scenarios/campaigns/capture_8mmps.yaml"
    assert cli("campaign", str(campaign), "--cases", "6", "--out", str(tmp_path), "--quiet").returncode == 0
    rows = list(csv.DictReader(open(tmp_path / "cases.csv", encoding="utf-8")))
    assert "dv_mmps" in rows[0]
    figures = captured(plot_campaign, monkeypatch)
    monkeypatch.setattr("sys.argv", ["plot_campaign.py", str(tmp_path)])
    assert plot_campaign.main() == 0
    title = figures["convergence_time.png"]._suptitle
    assert title is not None and "convergence time" in title.get_text()
    # The only candidate of this campaign, the 8 mm/s magnitude, is fixed: no outcome plot.
    assert "outcome_vs_parameters.png" not in figures, "a fixed value plotted as a dispersion"
    json.loads((tmp_path / "campaign.json").read_text())


@pytest.mark.parametrize("name", ["plot_run", "plot_campaign"])
def test_a_failed_write_leaves_no_picture(tmp_path, name):
    module = tool(name)
    import matplotlib.pyplot as plt

    fig = plt.figure()
    target = tmp_path / "missing_folder" / "x.png"
    with pytest.raises(OSError):
        module.save(fig, str(target))
    assert not target.exists() and not (tmp_path / "missing_folder").exists()
