"""What the study drivers (validation/*/run) share: a shell command in the
project's environment, a fresh copy of a tutorial as committed for one run,
the options of where runs and results go, and the machine's name for the
README they write."""
import os
import shutil
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def shell(cmd, cwd, log):
    """Run cmd with bash after etc/bashrc in cwd, its output to log; the exit status."""
    with open(log, "w") as f:
        return subprocess.run(["bash", "-c", ". '%s/etc/bashrc' > /dev/null && %s" % (ROOT, cmd)], cwd=cwd,
                              stdout=f, stderr=subprocess.STDOUT).returncode


def copy_tutorial(tutorial, top):
    """A fresh folder top holding tutorials/<tutorial> as committed
    (rockIceCopyCase: nothing a user's run left there); stops the study
    when the copy fails. Returns top/<tutorial>."""
    shutil.rmtree(top, ignore_errors=True)
    os.makedirs(top)
    dst = os.path.join(top, tutorial)
    if shell("rockIceCopyCase '%s/tutorials/%s' '%s'" % (ROOT, tutorial, dst), top, os.path.join(top, "log.copy")):
        sys.exit("run: cannot copy tutorials/%s (see %s/log.copy)" % (tutorial, top))
    return dst


def add_run_options(ap, here):
    """--work (the run folders, reused), --out (README, results, plots) and --rerun."""
    ap.add_argument("--work", default=os.path.join(here, "work"), help="folder of the runs (reused unless --rerun)")
    ap.add_argument("--out", default=here, help="folder of the README, results.json and plots (default: here)")
    ap.add_argument("--rerun", action="store_true")


def cpu_model():
    """The processor's model name, for the README of a study."""
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def machine():
    """CPU model and core count (lscpu), the load at the time of the call."""
    model = "unknown"
    try:
        for line in subprocess.run(["lscpu"], capture_output=True, text=True).stdout.splitlines():
            if line.startswith("Model name"):
                model = line.split(":", 1)[1].strip()
    except OSError:
        pass
    return {"cpu": model, "cores": os.cpu_count(), "loadavg": os.getloadavg()[0]}


def import_script(path):
    """The script at path (relative to the repository) imported as a module,
    for the tests that check a study script's own functions."""
    import importlib.util
    name = os.path.splitext(os.path.basename(path))[0]
    spec = importlib.util.spec_from_file_location(name, os.path.join(ROOT, path))
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module
