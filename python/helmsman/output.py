"""Reading the recorded output of `helmsman run`: timeseries.csv or timeseries.h5.

    import helmsman
    cols = helmsman.read_output("out/reference_turn/timeseries.h5")   # or .csv, or the run directory
    cols["A.psi_deg"]        # numpy float64 array, as Scenario.run()["A.psi_deg"]

The HDF5 file (`helmsman run --format hdf5`, tools/plot_lib/README.md) holds one float64
dataset per column at its root, named like the CSV column, with a "units" attribute where the
column has a unit; the root attribute "columns" gives the CSV's column order. h5py
(Debian: python3-h5py) reads it; the CSV needs only numpy.
"""
import csv
import os

import numpy as np

__all__ = ["read_output"]


def _read_csv(path):
    with open(path, newline="") as fh:
        reader = csv.reader(fh)
        try:
            header = next(reader)
        except StopIteration:
            raise ValueError(f"{path}: empty file (no header row)") from None
        rows = [r for r in reader if r]
    for i, r in enumerate(rows):
        if len(r) != len(header):
            raise ValueError(f"{path}: line {i + 2}: {len(r)} fields, the header has {len(header)}")
    data = np.array(rows, dtype=np.float64).reshape(len(rows), len(header))
    return {name: data[:, j].copy() for j, name in enumerate(header)}


def _read_h5(path):
    try:
        import h5py
    except ImportError as e:
        raise ImportError("reading .h5 output needs h5py (Debian: apt-get install python3-h5py)") from e
    with h5py.File(path, "r") as f:
        if "columns" not in f.attrs:
            raise ValueError(f"{path}: not a helmsman output file (no 'columns' attribute)")
        names = [n.decode() if isinstance(n, bytes) else str(n) for n in f.attrs["columns"]]
        return {name: np.asarray(f[name][...], dtype=np.float64) for name in names}


def read_output(path):
    """The columns of a run's output file as {column name: numpy float64 array}, in the CSV's
    column order (the mapping Scenario.run().to_dict() returns).

    path -- timeseries.h5 (HDF5), timeseries.csv, or a run directory holding one of them
            (timeseries.h5 is read when both are there).
    """
    path = os.fspath(path)
    if os.path.isdir(path):
        for name in ("timeseries.h5", "timeseries.csv"):
            if os.path.isfile(os.path.join(path, name)):
                path = os.path.join(path, name)
                break
        else:
            raise FileNotFoundError(f"{path}: no timeseries.h5 or timeseries.csv in this directory")
    if path.endswith((".h5", ".hdf5")):
        return _read_h5(path)
    return _read_csv(path)
