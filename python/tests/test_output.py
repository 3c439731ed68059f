"""helmsman.read_output (python/helmsman/output.py): the timeseries.h5 and timeseries.csv of
`helmsman run` read back as the columns Scenario.run() returns, bit for bit. Run by ctest
(test python_package) with the other tests of python/tests."""
import os
import pathlib
import subprocess

import numpy as np
import pytest

import helmsman

SOURCE = pathlib.Path(os.environ.get("HELMSMAN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
TURN = SOURCE / "configs" / "uhrin1976" / "reference_turn.yaml"


def cli():
    exe = os.environ.get("HELMSMAN_CLI")
    if not exe:  # <build>/python/helmsman/__init__.py -> <build>/bin/helmsman
        exe = pathlib.Path(helmsman.__file__).resolve().parents[2] / "bin" / "helmsman"
    return str(exe)


def bits(a):
    return np.asarray(a, dtype=np.float64).view(np.uint64)


@pytest.mark.parametrize("fmt", ["hdf5", "csv"])
def test_read_output_equals_run(tmp_path, fmt):
    """The file's columns are Scenario.run()'s: same names, same order, the same doubles (the
    CSV's shortest round-trip text and the HDF5 float64 both lose nothing)."""
    pytest.importorskip("h5py")
    out = tmp_path / "run"
    subprocess.run([cli(), "run", str(TURN), "--out", str(out), "--format", fmt, "-q",
                    "--set", "time.t_end_T=40"], check=True)
    got = helmsman.read_output(out / ("timeseries.h5" if fmt == "hdf5" else "timeseries.csv"))
    want = helmsman.load(TURN, set={"time.t_end_T": 40}).run().to_dict()
    assert list(got) == list(want)
    assert len(got["t_s"]) == 201  # 1000 steps, every 5th and the last
    for name in want:
        assert np.array_equal(bits(got[name]), bits(want[name])), name


def test_read_output_directory_and_selection(tmp_path):
    """A run directory is read through its timeseries.h5; --columns gives just those columns."""
    pytest.importorskip("h5py")
    out = tmp_path / "sel"
    subprocess.run([cli(), "run", str(TURN), "--out", str(out), "--format", "hdf5", "-q",
                    "--columns", "t_s,A.psi_deg"], check=True)
    got = helmsman.read_output(out)
    want = helmsman.load(TURN).run()
    assert list(got) == ["t_s", "A.psi_deg"]
    assert np.array_equal(bits(got["A.psi_deg"]), bits(want["A.psi_deg"]))


def test_read_output_errors(tmp_path):
    with pytest.raises(FileNotFoundError, match="no timeseries.h5 or timeseries.csv"):
        helmsman.read_output(tmp_path)
    bad = tmp_path / "bad.csv"
    bad.write_text("t_s,T\n0,0\n1\n")
    with pytest.raises(ValueError, match="line 3: 1 fields, the header has 2"):
        helmsman.read_output(bad)
