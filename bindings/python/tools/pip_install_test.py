"""ctest python_pip_install: pip-installs the avsim package from a copy of bindings/python into a
fresh virtual environment made with Debian's venv (--system-site-packages for numpy), with
--no-build-isolation --no-index (no PyPI), then imports avsim from the venv (not from the build
tree) and flies the default scenario for a few seconds, checking the numbers.

By default the extension already built by CMake is reused (--prebuilt, read by setup.py as
AVSIM_PREBUILT_CORE) so the test does not recompile the project; --full builds it through
setup.py's CMake path instead (slow)."""
import argparse
import os
import pathlib
import shutil
import subprocess
import sys
import textwrap


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--source-dir", required=True, type=pathlib.Path)
    ap.add_argument("--prebuilt", type=pathlib.Path)
    ap.add_argument("--work-dir", required=True, type=pathlib.Path)
    ap.add_argument("--full", action="store_true", help="let setup.py build with CMake")
    a = ap.parse_args()

    work = a.work_dir.resolve()
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    src = work / "src"
    # A copy, so that pip's in-tree build leaves no build/ or egg-info in the repository.
    shutil.copytree(a.source_dir / "bindings" / "python", src,
                    ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"))
    venv = work / "venv"
    subprocess.run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", str(venv)],
                   check=True)
    py = venv / "bin" / "python"
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env["AVSIM_SOURCE_DIR"] = str(a.source_dir.resolve())
    if not a.full:
        if a.prebuilt is None or not a.prebuilt.is_file():
            sys.exit(f"pip_install_test: --prebuilt {a.prebuilt} is not a file")
        env["AVSIM_PREBUILT_CORE"] = str(a.prebuilt.resolve())
    else:
        env["AVSIM_CMAKE_BUILD_DIR"] = str(work / "cmake-build")
    subprocess.run([str(py), "-m", "pip", "install", "--no-build-isolation", "--no-index",
                    "--disable-pip-version-check", "-q", str(src)], check=True, env=env, cwd=work)

    check = textwrap.dedent(f"""
        import math, pathlib, sys
        import avsim
        from avsim import sim
        here = pathlib.Path(avsim.__file__).resolve()
        venv = pathlib.Path({str(venv)!r}).resolve()
        assert venv in here.parents, f"avsim imported from {{here}}, not from the venv {{venv}}"
        assert avsim.__version__.count(".") == 2, avsim.__version__
        data = pathlib.Path({str(a.source_dir.resolve() / "data")!r})
        w = sim.World.from_scenario_file(data / "scenarios" / "default.json", data)
        (traj,) = w.record(5.0, every_s=1.0)
        assert traj.shape == (6, len(sim.TRAJECTORY_COLUMNS)), traj.shape
        assert abs(w.time_s - 5.0) < 0.021, w.time_s
        alt = traj[:, sim.TRAJECTORY_COLUMNS.index("altitude_msl_m")]
        assert 950.0 < alt.min() and alt.max() < 1100.0, alt
        lat = traj[:, 1]
        north_m = (lat[-1] - lat[0]) * 6371000.0
        # 5 s at about 42 m/s heading north: 150..260 m
        assert 150.0 < north_m < 260.0, north_m
        print(f"pip_install_test: avsim {{avsim.__version__}} from {{here.parent}}: flew 5 s, "
              f"{{north_m:.1f}} m north, altitude {{alt[-1]:.1f}} m")
    """)
    subprocess.run([str(py), "-c", check], check=True, env=env, cwd=work)
    # the avsim-campaign entry point is installed with the package and checks a campaign file
    campaign = venv / "bin" / "avsim-campaign"
    out = subprocess.run([str(campaign), "check", str(a.source_dir.resolve() / "data" / "campaigns" /
                                                     "engine_failure.json"), "--show", "1"],
                         check=True, env=env, cwd=work, capture_output=True, text=True).stdout
    assert "200 runs of" in out and '"run": 0' in out, out
    print(f"pip_install_test: {campaign.name} check: {out.splitlines()[0]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
