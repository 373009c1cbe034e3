"""Shared fixtures: the source tree, the srpgnc executable (an independent path to the same
numbers: its own process, its own writers) and a scratch folder."""
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("SRPGNC_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("SRPGNC_CLI", str(SOURCE / "build/bin/srpgnc"))
S2 = SOURCE / "scenarios/paper/s2_stationkeeping_qlaw.yaml"
FIELD = SOURCE / "data/bennu/bennu_radar_16x16.csv"
SHAPE = SOURCE / "data/bennu/101955bennu_nolan2013.tab"


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([CLI, *args], capture_output=True, text=True)


@pytest.fixture
def scratch(tmp_path):
    return tmp_path
