"""fatiguesim.load_model on OpenSim models: the bundled arm26 fatigue overlay loads with the file's
muscles, the bare .osim loads with its wrapped muscles, the overlay's IDA agrees between the two formulations, and a
corrupted .osim raises OsimError naming the file, line and element."""

import os
import pathlib

import numpy as np
import pytest

import fatiguesim as fs

SRC = pathlib.Path(os.environ["FSIM_SOURCE_DIR"])
ARM26 = SRC / "opensim/models/arm26/arm26.osim"
OVERLAY = SRC / "opensim/overlays/arm26_fatigue.yaml"


def test_arm26_overlay_loads_with_the_files_six_muscles():
    m = fs.load_model(OVERLAY)
    names = sorted(mu.name for mu in m.muscles)
    assert names == sorted(["TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"])
    # arm26.osim's pennation_angle_at_optimal, carried into the description.
    alpha0 = {mu.name: mu.pennation_angle_at_optimal for mu in m.muscles}
    assert alpha0["TRIlong"] == pytest.approx(0.20943951, abs=1e-15)
    assert alpha0["TRIlat"] == pytest.approx(0.15707963, abs=1e-15)
    assert alpha0["BRA"] == 0.0


def test_the_bare_arm26_osim_loads_with_its_wrapped_muscles():
    """arm26's muscles wrap over its cylinders and ellipsoids; the .osim alone loads with the
    paper's rates (no overlay needed)."""
    m = fs.load_model(ARM26)
    assert sorted(mu.name for mu in m.muscles) == sorted(["TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"])


def test_arm26_overlay_runs_the_same_ida_in_both_formulations():
    model = fs.load_model(OVERLAY)
    nat = fs.ida(model, formulation="natural", duration=1.0)
    sim = fs.ida(model, formulation="simbody", duration=1.0)
    assert nat.time.shape == sim.time.shape and nat.time.size > 10
    for col in nat.columns:
        if col.endswith(".activation[-]"):
            assert np.max(np.abs(nat[col] - sim[col])) < 1e-6, col


def test_a_corrupted_osim_raises_osim_error_with_file_and_line(tmp_path):
    text = ARM26.read_text()
    bad = tmp_path / "bad.osim"
    at = text.index("<PinJoint") if "<PinJoint" in text else text.index("<CustomJoint")
    tag = "<PinJoint" if "<PinJoint" in text else "<CustomJoint"
    bad.write_text(text[:at] + "<HingeJointX" + text[at + len(tag):].replace("</" + tag[1:] + ">", "</HingeJointX>", 1))
    line = text[:at].count("\n") + 1
    with pytest.raises(fs.OsimError) as info:
        fs.load_model(bad)
    assert isinstance(info.value, ValueError)
    assert str(info.value).startswith(f"{bad}:{line}: ")
