"""OpenFOAM files read and written by the project's scripts and tests:
ascii fields (internalField), the time folders of a case, a solver log's
steps and execution time, fieldMinMax output, the comma-separated tables of
the project's applications and function objects, and the 'key value;'
entries of case dictionaries (system/releaseGeometry, columnDict, ...)."""
import math
import os
import re
import sys

import numpy as np


def dictionary_entry(path, key, kind=float, default=None, tool=None):
    """The value of the first 'key value;' line of a dictionary file (a
    trailing // comment dropped), converted by kind. A missing key returns
    default, or, without one, stops the calling tool with a message naming
    the key and the file; so does a value kind cannot convert."""
    tool = tool or os.path.basename(sys.argv[0])
    m = re.search(r"^\s*%s\s+([^;]+);" % re.escape(key), open(path).read(), re.M)
    if not m:
        if default is None:
            sys.exit(f"{tool}: no entry '{key}' in {path}")
        return default
    text = m.group(1).split("//")[0].strip()
    try:
        return kind(text)
    except ValueError:
        sys.exit(f"{tool}: entry '{key}' in {path} is not a {kind.__name__}: {text}")


def dictionary_header(obj, written_by, location="system", cls="dictionary"):
    """The banner and FoamFile block of a dictionary a script writes
    (written_by: what wrote it, from what)."""
    return ("/*--------------------------------*- C++ -*----------------------------------*\\\n"
            f"  rockIceFoam: written by {written_by}\n"
            "\\*---------------------------------------------------------------------------*/\n"
            "FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
            f"    class       {cls};\n    location    \"{location}\";\n    object      {obj};\n}}\n"
            "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n")


def set_dictionary_entry(path, key, value):
    """Replace the value of the first 'key value;' line of a dictionary file,
    keeping the rest of the file (comments included); stops with a message
    when the key is absent."""
    text = open(path).read()
    new, n = re.subn(r"^(\s*%s\s+)[^;]*;" % re.escape(key), lambda m: m.group(1) + str(value) + ";", text,
                     count=1, flags=re.M)
    if n != 1:
        sys.exit(f"{os.path.basename(sys.argv[0])}: no entry '{key}' in {path}")
    open(path, "w").write(new)


def internal_field(path):
    """The internalField of an ascii volScalarField/volVectorField as an
    array (N,) or (N, 3); a uniform field is returned as its one value."""
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\((.*?)\n\)\s*;",
                  text, re.S)
    if m:
        kind, n, body = m.group(1), int(m.group(2)), m.group(3)
        if kind == "vector":
            vals = np.array([float(x) for x in body.replace("(", " ").replace(")", " ").split()])
            return vals.reshape(n, 3)
        return np.array([float(x) for x in body.split()])
    m = re.search(r"internalField\s+uniform\s+([^;]+);", text)
    if not m:
        raise ValueError(f"no internalField in {path}")
    v = m.group(1).strip()
    if v.startswith("("):
        return np.array([float(x) for x in v.strip("()").split()])
    return np.array(float(v))


def write_internal_field(path, values):
    """Replace the internalField of an ascii field file by values (N,) or
    (N, 3)."""
    text = open(path).read()
    values = np.asarray(values)
    if values.ndim == 2:
        body = "\n".join(f"({a:.12g} {b:.12g} {c:.12g})" for a, b, c in values)
        kind = "vector"
    else:
        body = "\n".join(f"{a:.12g}" for a in values)
        kind = "scalar"
    new = f"internalField   nonuniform List<{kind}>\n{len(values)}\n(\n{body}\n)\n;"
    text, n = re.subn(r"internalField\s+(nonuniform\s+List<\w+>\s*\d+\s*\(.*?\n\)|uniform\s+[^;]+)\s*;",
                      lambda _: new, text, count=1, flags=re.S)
    if n != 1:
        raise ValueError(f"no internalField in {path}")
    open(path, "w").write(text)


def time_folders(case, field):
    """(time, folder name) of the time folders of a case that hold FIELD,
    in time order."""
    out = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.exists(os.path.join(case, d, field)):
            out.append((t, d))
    return sorted(out)


def log_times(log):
    """(time, ExecutionTime) pairs of a solver log."""
    t, e = [], []
    cur = None
    for line in open(log):
        if line.startswith("Time = "):
            cur = float(line.split()[2])
        elif line.startswith("ExecutionTime = ") and cur is not None:
            t.append(cur)
            e.append(float(line.split()[2]))
    return np.array(t), np.array(e)


def solver_cost(log):
    """(number of time steps, final ExecutionTime [s]) of a solver log;
    (None, None) if there is no log or it has no step."""
    if not os.path.exists(log):
        return None, None
    t, e = log_times(log)
    return (len(t), float(e[-1])) if len(t) else (None, None)


def min_max_history(folder, name):
    """(min, max, number of steps) over every line of the fieldMinMax
    function object NAME of a case (postProcessing/NAME/<time>/*.dat);
    None if it wrote nothing."""
    root = os.path.join(folder, "postProcessing", name)
    lo, hi, n = math.inf, -math.inf, 0
    if not os.path.isdir(root):
        return None
    for t in os.listdir(root):
        for f in os.listdir(os.path.join(root, t)):
            for line in open(os.path.join(root, t, f)):
                if line.startswith("#") or not line.strip():
                    continue
                # Time field min (location) [proc] max (location) [proc]
                p = re.sub(r"\([^)]*\)", " ", line).split()
                lo, hi, n = min(lo, float(p[2])), max(hi, float(p[3] if len(p) == 4 else p[4])), n + 1
    return (lo, hi, n) if n else None


def species_centres_of_mass(case, z):
    """Heights of the centres of mass of ice and rock, alpha C_i and
    alpha (1 - C_i) weighted over the cells (z: the cell centres' height),
    in each time folder of a case that holds Ci: arrays (t, com_ice,
    com_rock)."""
    t, ci, cr = [], [], []
    for tt, d in time_folders(case, "Ci"):
        a = internal_field(os.path.join(case, d, "alpha.granular"))*np.ones(len(z))
        c = internal_field(os.path.join(case, d, "Ci"))*np.ones(len(z))
        i, r = a*c, a*(1 - c)
        t.append(tt)
        ci.append(float((i*z).sum()/i.sum()))
        cr.append(float((r*z).sum()/r.sum()))
    return np.array(t), np.array(ci), np.array(cr)


def read_csv(path):
    """A comma-separated table with a header row (ngfColumn's and
    segregatingColumn's profile.csv and timeseries.csv, the column sets of
    rockIceFoam), '#' lines and blank lines skipped: column name -> array."""
    lines = [l for l in open(path) if not l.startswith("#")]
    names = lines[0].strip().split(",")
    data = np.array([[float(x) for x in l.strip().split(",")] for l in lines[1:] if l.strip()])
    return {n: data[:, k] for k, n in enumerate(names)}
