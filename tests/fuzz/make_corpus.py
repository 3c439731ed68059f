#!/usr/bin/python3
"""Seed corpora of the fuzz harnesses (tests/fuzz/README.md), generated, never committed.

  make_corpus.py --source SRC --plugin LIB.so --out DIR

writes DIR/<harness>/<name> for the harnesses config, urdf, csv, set and plugin, and
DIR/stamp last. Sources: configs/ and hulls/ (YAML, URDF), the CSV files of configs/ and
plugins/*/data/, --set arguments made from every value of one scenario, and cut-down copies
of a built plugin library plus small hand-made ELF headers.
"""
import argparse
import pathlib
import shutil
import struct

import yaml

# The scenario whose values become --set seeds (fuzz_set.cpp loads the same one).
SET_SCENARIO = "configs/uhrin1976/program05_approach.yaml"

# A few hostile YAML shapes of issue 10 (each must end in a configuration error).
YAML_EXTRA = {
    "alias_cycle.yaml": "scenario: a\ntype: &a {x: *a}\n",
    "alias_bomb.yaml": "a: &a [x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a]\n"
                       "c: &c [*b, *b, *b, *b, *b, *b, *b, *b]\nd: [*c, *c, *c, *c, *c, *c, *c, *c]\n",
    "two_documents.yaml": "scenario: a\n---\nscenario: b\n",
    "deep.yaml": "scenario: " + "[" * 70 + "]" * 70 + "\n",
    "empty.yaml": "",
}


def write(d: pathlib.Path, name: str, data: bytes) -> None:
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data)


def flat_name(src: pathlib.Path, path: pathlib.Path) -> str:
    return str(path.relative_to(src)).replace("/", "__")


def config_seeds(src: pathlib.Path, out: pathlib.Path) -> None:
    d = out / "config"
    for f in sorted((src / "configs").rglob("*.yaml")):
        if f.parent.name == "sweeps":  # loaded by `helmsman sweep`, not by these loaders
            continue
        text = f.read_bytes()
        try:
            is_opt = "optimization" in (yaml.safe_load(text) or {})
        except yaml.YAMLError:
            is_opt = False
        prefix = b"# fuzz: optimization\n" if is_opt else b""
        write(d, flat_name(src, f), prefix + text)
    for f in sorted((src / "hulls").glob("*/*.yaml")):
        write(d, flat_name(src, f), b"# fuzz: hull\n" + f.read_bytes())
    for name, text in YAML_EXTRA.items():
        write(d, name, text.encode())
        write(d, "hull_" + name, b"# fuzz: hull\n" + text.encode())


def urdf_seeds(src: pathlib.Path, out: pathlib.Path) -> None:
    for f in sorted((src / "hulls").glob("*/*.urdf")):
        write(out / "urdf", flat_name(src, f), f.read_bytes())


# The readers of fuzz_csv.cpp that read each CSV file of the tree (its first-line tag
# "# fuzz: <reader>" chooses one); every file is also a seed of the plain CsvTable reader.
CSV_READERS = {
    "slopes_Y_force.csv": ["slopes_y", "fit_slopes"],
    "slopes_N_moment.csv": ["slopes_n", "fit_slopes"],
    "slopes_uncertain_cells.csv": ["uncertain"],
    "famic_coefficients.csv": ["famic", "fit_famic"],
    "table_III_4_switching_points.csv": ["fit_switching"],
    "validation-targets.csv": ["targets"],
}


def csv_seeds(src: pathlib.Path, out: pathlib.Path) -> None:
    files = sorted((src / "configs").rglob("*.csv")) + sorted((src / "plugins").glob("*/data/*.csv"))
    for f in files:
        text = f.read_bytes()
        write(out / "csv", flat_name(src, f), text)
        for reader in CSV_READERS.get(f.name, []):
            write(out / "csv", f"{reader}__{flat_name(src, f)}", f"# fuzz: {reader}\n".encode() + text)


def leaves(node, path=""):
    """(key.path, value) of every value of a YAML tree, in ConfigNode's path syntax."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield from leaves(v, f"{path}.{k}" if path else str(k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from leaves(v, f"{path}[{i}]")
    if path:
        yield path, node


def set_seeds(src: pathlib.Path, out: pathlib.Path) -> None:
    tree = yaml.safe_load((src / SET_SCENARIO).read_text())
    args = []
    for path, value in leaves(tree):
        text = yaml.safe_dump(value, default_flow_style=True, width=1 << 20).strip()
        if text.endswith("\n..."):
            text = text[: -len("\n...")]
        args.append(f"{path}={text}")
    d = out / "set"
    for i, a in enumerate(args):
        write(d, f"set_{i:03d}", a.encode())
    # Several arguments at once (NUL-separated, as fuzz_set.cpp splits them).
    for i in range(0, len(args) - 2, 7):
        write(d, f"sets_{i:03d}", "\0".join(args[i:i + 3]).encode())


def elf_header(e_type=3, cls=2, data=1, phnum=1, phentsize=56, phoff=64, shoff=0, shnum=0, shentsize=64):
    ident = b"\x7fELF" + bytes([cls, data, 1, 0]) + bytes(8)
    return ident + struct.pack("<HHIQQQIHHHHHH", e_type, 62, 1, 0, phoff, shoff, 0, 64, phentsize, phnum,
                               shentsize, shnum, 0)


def program_header(offset=0, filesz=120):
    return struct.pack("<IIQQQQQQ", 1, 5, offset, 0, 0, filesz, filesz, 0x1000)


def plugin_seeds(plugin: pathlib.Path, out: pathlib.Path) -> None:
    d = out / "plugin"
    lib = plugin.read_bytes()
    for n in (0, 1, 4, 16, 63, 64, 65, 120, 200, 1024, 4096, 16384):
        write(d, f"prefix_{n:05d}", lib[:n])
    good = elf_header() + program_header()
    write(d, "minimal_complete", good)  # passes the check
    write(d, "segment_past_end", elf_header() + program_header(filesz=4096))
    write(d, "sections_past_end", elf_header(shoff=4096, shnum=3) + program_header())
    write(d, "executable", elf_header(e_type=2) + program_header())
    write(d, "class32", elf_header(cls=1) + program_header())
    write(d, "big_endian", elf_header(data=2) + program_header())
    write(d, "bad_phentsize", elf_header(phentsize=32) + program_header())
    write(d, "no_magic", b"\x7fELG" + good[4:])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source", required=True, type=pathlib.Path)
    ap.add_argument("--plugin", required=True, type=pathlib.Path)
    ap.add_argument("--out", required=True, type=pathlib.Path)
    a = ap.parse_args()
    if a.out.exists():
        shutil.rmtree(a.out)
    config_seeds(a.source, a.out)
    urdf_seeds(a.source, a.out)
    csv_seeds(a.source, a.out)
    set_seeds(a.source, a.out)
    plugin_seeds(a.plugin, a.out)
    counts = {d.name: len(list(d.iterdir())) for d in sorted(a.out.iterdir()) if d.is_dir()}
    (a.out / "stamp").write_text("".join(f"{k} {v}\n" for k, v in counts.items()))
    print("fuzz seeds:", ", ".join(f"{k} {v}" for k, v in counts.items()))


if __name__ == "__main__":
    main()
