"""Rotorflow's Python side: plots of an output folder (rotorflow.plot).

    python3 -m rotorflow.plot OUT_DIR [--reference FILE]
    rotorflow plot OUT_DIR [--reference FILE]      (the same, from the CLI)

Only the standard library and, for the pictures, matplotlib and numpy (Debian
python3-matplotlib) are used.
"""

__all__ = ["plot", "read_csv"]


def read_csv(path):
    """A CSV output (one header line, then data; DESIGN.md §5) as
    {column: list of values}; numbers as floats, other cells as strings."""
    import csv

    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    header, data = rows[0], rows[1:]
    out = {c: [] for c in header}
    for r in data:
        for c, v in zip(header, r):
            try:
                out[c].append(float(v))
            except ValueError:
                out[c].append(v)
    return out
