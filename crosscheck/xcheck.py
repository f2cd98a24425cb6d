"""The FMI Cross-Check layout written by `bubble-cosim crosscheck-layout OUTDIR` (FMI 2.0 under
`fmus/2.0/`, FMI 3.0 under `fmus/3.0/`, whose array variables fill one CSV column each with their
values separated by spaces), checked by fmpy:

(a) fmpy's own validator of a vendor repository (`fmpy.cross_check.validate_vendor_repo`: the
    modelDescription, the FMI version and type of the folder, the `_ref.opt` elements, the CSV
    files' time column and variable names, the file sizes), plus the rules it does not check: the
    folder name is the FMU's file name and modelIdentifier, `_in.csv` has exactly the inputs,
    `_ref.csv` only outputs, quoted names, a ReadMe, the DefaultExperiment equal to `_ref.opt`;
(b) every FMU simulated by fmpy with its `_ref.opt` and `_in.csv`, twice: as fmpy's cross-check
    runner calls simulate_fmu (step_size only: the communication step comes from the
    DefaultExperiment) and with the output interval set to StepSize, each compared with
    `_ref.csv` (the exporting tool's reference): relative deviation, relative to the signal's
    largest magnitude, at most 1e-6; a mismatch names the variable, the first differing time and
    both values.

    python crosscheck/xcheck.py OUTDIR        # prints the validator's output and the deviations
"""
import os
import pathlib
import subprocess
import sys

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.cross_check.validate_vendor_repo import validate_repo
from fmpy.util import read_csv, read_ref_opt_file

TOOL = "bubble-cosim"
REL = 1e-6


VERSIONS = ("2.0", "3.0")


def model_dirs(repo, version=None):
    """The model folders of one FMI version, or of both (2.0 first)."""
    versions = VERSIONS if version is None else (version,)
    out = []
    for v in versions:
        base = pathlib.Path(repo) / "fmus" / v / "cs" / "linux64" / TOOL
        out += sorted(p for p in base.glob("*/*") if p.is_dir())
    return out


def validator_output(repo):
    """Run the validator as the cross-check README says; returns (exit status, output)."""
    r = subprocess.run([sys.executable, "-m", "fmpy.cross_check.validate_vendor_repo",
                        os.path.normpath(str(repo))], capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def validate(repo):
    """Problems found by fmpy's validator and by the rules it leaves out; [] if none."""
    fmu_count, _, problems = validate_repo(os.path.normpath(str(repo)))
    problems = list(problems)
    dirs = model_dirs(repo)
    if fmu_count != len(dirs) or not dirs:
        problems.append(f"the validator saw {fmu_count} FMUs, the layout has {len(dirs)} model folders")
    for d in dirs:
        m = d.name
        fmu = d / f"{m}.fmu"
        if not fmu.is_file():
            problems.append(f"{d}: no {m}.fmu")
            continue
        md = read_model_description(str(fmu))
        version = d.parents[4].name
        if md.fmiVersion != version:
            problems.append(f"{d}: an FMI {md.fmiVersion} FMU in the {version} folder")
        if md.coSimulation.modelIdentifier != m:
            problems.append(f"{d}: folder {m} but modelIdentifier {md.coSimulation.modelIdentifier}")
        inputs = [v.name for v in md.modelVariables if v.causality == "input"]
        outputs = {v.name for v in md.modelVariables if v.causality == "output"}
        inp = d / f"{m}_in.csv"
        if inputs and not inp.is_file():
            problems.append(f"{d}: the FMU has {len(inputs)} inputs but there is no {inp.name}")
        if not inputs and inp.is_file():
            problems.append(f"{d}: {inp.name} but the FMU has no inputs")
        if inp.is_file():
            names = list(read_csv(inp).dtype.names[1:])
            if names != inputs:
                problems.append(f"{inp}: columns {names[:3]}... are not the FMU's inputs {inputs[:3]}...")
        ref = d / f"{m}_ref.csv"
        for f in [ref] + ([inp] if inp.is_file() else []):
            head = f.read_text().splitlines()[0].split(",")
            if not all(h.startswith('"') and h.endswith('"') for h in head):
                problems.append(f"{f}: names not quoted: {head[:3]}")
            if read_csv(f).dtype.names[0] != "time":
                problems.append(f"{f}: first column is not time")
        ref_names = read_csv(ref).dtype.names[1:]
        if not set(ref_names) <= outputs or len(ref_names) > 10:
            problems.append(f"{ref}: {len(ref_names)} variables, non-outputs {set(ref_names) - outputs}")
        if not (d / "ReadMe.md").is_file():
            problems.append(f"{d}: no ReadMe.md")
        opt = read_ref_opt_file(str(d / f"{m}_ref.opt"))
        de = md.defaultExperiment
        if (float(de.startTime), float(de.stopTime), float(de.stepSize)) != \
                (opt["StartTime"], opt["StopTime"], opt["StepSize"]):
            problems.append(f"{d}: DefaultExperiment {de.startTime}, {de.stopTime}, {de.stepSize} "
                            f"differs from the _ref.opt {opt}")
        if len(read_csv(ref)) > 1000:
            problems.append(f"{ref}: more than 1000 rows")
    return problems


def simulate(d, runner_style):
    m = d.name
    opt = read_ref_opt_file(str(d / f"{m}_ref.opt"))
    ref = read_csv(d / f"{m}_ref.csv")
    inp = d / f"{m}_in.csv"
    kw = dict(validate=False, stop_time=opt["StopTime"], output=list(ref.dtype.names[1:]),
              input=read_csv(inp) if inp.is_file() else None)
    if runner_style:  # fmpy/cross_check/__main__.py simulate()
        kw["step_size"] = None if opt["StepSize"] == 0 else opt["StepSize"]
    else:
        kw["output_interval"] = opt["StepSize"]
    return simulate_fmu(str(d / f"{m}.fmu"), **kw), ref


def compare(res, ref, rel=REL):
    """(max relative deviation per variable, first mismatch message or None)."""
    if len(res) != len(ref):
        return {}, f"{len(res)} fmpy rows against {len(ref)} reference rows"
    t, t_ref = res["time"], ref["time"]
    bad = np.flatnonzero(np.abs(t - t_ref) > 1e-12 * np.maximum(np.abs(t_ref), 1.0))
    if bad.size:
        i = bad[0]
        return {}, f"time: row {i}: fmpy {float(t[i])!r} reference {float(t_ref[i])!r}"
    devs, first = {}, None
    for name in ref.dtype.names[1:]:
        # an array variable (FMI 3.0) is a column of rows of values: compared element by element
        y = np.asarray(res[name], dtype=float).reshape(len(res), -1)
        y_ref = np.asarray(ref[name], dtype=float).reshape(len(ref), -1)
        if y.shape != y_ref.shape:
            return {}, f"{name}: fmpy gives {y.shape[1]} values a row, the reference {y_ref.shape[1]}"
        scale = max(np.max(np.abs(y_ref)), 1e-300)
        d = np.abs(y - y_ref) / scale
        devs[name] = float(np.max(d))
        over = np.argwhere(~(d <= rel))
        if over.size and first is None:
            i, k = over[0]
            at = f"[{k + 1}]" if y.shape[1] > 1 else ""
            first = (f"{name}{at}: first differs at t = {float(t_ref[i])!r}: fmpy {float(y[i, k])!r} "
                     f"reference {float(y_ref[i, k])!r} "
                     f"(relative to the peak {scale:.6g}: {d[i, k]:.3e} > {rel:g})")
    return devs, first


def main(repo):
    status, out = validator_output(repo)
    print(out.strip())
    problems = validate(repo)
    for p in problems:
        print("problem:", p)
    failed = bool(status or problems)
    for d in model_dirs(repo):
        for style in (True, False):
            res, ref = simulate(d, style)
            devs, first = compare(res, ref)
            how = "cross-check runner (step from DefaultExperiment)" if style else "output_interval = StepSize"
            worst = max(devs.values()) if devs else float("nan")
            print(f"{d.parents[4].name}/{d.name}: {len(res)} rows, fmpy {how}: max relative deviation {worst:.3e}")
            if first:
                print("  MISMATCH", first)
                failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
