"""Reads a fieldkit CSV (leading '# ' comment lines, a header, numeric rows) into columns."""
import numpy as np


def load_csv(path):
    lines = [l for l in open(path) if not l.startswith("#")]
    names = lines[0].strip().split(",")
    data = np.loadtxt(lines[1:], delimiter=",", ndmin=2)
    return {name: data[:, n] for n, name in enumerate(names)}
