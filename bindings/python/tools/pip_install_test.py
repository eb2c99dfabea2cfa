"""ctest python_pip_install: pip-installs the avsim package from a copy of bindings/python into a
fresh virtual environment made with Debian's venv (--system-site-packages for numpy), with
--no-build-isolation --no-index (no PyPI), then imports avsim from the venv (not from the build
tree) and flies the default scenario for a few seconds, checking the numbers.

By default the extension already built by CMake is reused (--prebuilt, read by setup.py as
AVSIM_PREBUILT_CORE) so the test does not recompile the project; --reuse-build DIR lets setup.py
bring the module's target up to date in an existing CMake build of the repository (its cache must
stay as it was, and the install must take seconds: --max-seconds); --full builds it through
setup.py's CMake path in a folder of its own (slow: minutes)."""
import argparse
import os
import pathlib
import shutil
import subprocess
import sys
import textwrap
import time


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--source-dir", required=True, type=pathlib.Path)
    ap.add_argument("--prebuilt", type=pathlib.Path)
    ap.add_argument("--work-dir", required=True, type=pathlib.Path)
    ap.add_argument("--full", action="store_true", help="let setup.py build with CMake")
    ap.add_argument("--reuse-build", type=pathlib.Path, help="an existing CMake build of the repository")
    ap.add_argument("--max-seconds", type=float, default=0.0, help="fail if pip install takes longer")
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
    cache_before = None
    if a.reuse_build:
        cache_file = a.reuse_build.resolve() / "CMakeCache.txt"
        if not cache_file.is_file():
            sys.exit(f"pip_install_test: --reuse-build {a.reuse_build} is not a configured CMake build")
        cache_before = cache_file.read_text()
        modules = sorted((a.reuse_build.resolve() / "bindings" / "python" / "package" / "avsim").glob("_core*.so"))
        modules_before = {m: m.stat().st_mtime_ns for m in modules}
        env["AVSIM_CMAKE_BUILD_DIR"] = str(a.reuse_build.resolve())
    elif not a.full:
        if a.prebuilt is None or not a.prebuilt.is_file():
            sys.exit(f"pip_install_test: --prebuilt {a.prebuilt} is not a file")
        env["AVSIM_PREBUILT_CORE"] = str(a.prebuilt.resolve())
    else:
        env["AVSIM_CMAKE_BUILD_DIR"] = str(work / "cmake-build")
    started = time.monotonic()
    subprocess.run([str(py), "-m", "pip", "install", "--no-build-isolation", "--no-index",
                    "--disable-pip-version-check", "-q", str(src)], check=True, env=env, cwd=work)
    took_s = time.monotonic() - started
    how = "reusing " + str(a.reuse_build) if a.reuse_build else "full CMake build" if a.full else "prebuilt module"
    print(f"pip_install_test: pip install ({how}) took {took_s:.1f} s")
    if cache_before is not None and cache_file.read_text() != cache_before:
        sys.exit(f"pip_install_test: pip install changed {cache_file} (the build's options must stay)")
    if cache_before is not None:
        # an up-to-date build is reused as it is: nothing compiled or linked again
        relinked = [str(m) for m, t in modules_before.items() if m.stat().st_mtime_ns != t]
        if not modules_before or relinked:
            sys.exit(f"pip_install_test: the module was {'relinked: ' + str(relinked) if relinked else 'not built'} "
                     "(build the avsim_python_core target first)")
    if a.max_seconds and took_s > a.max_seconds:
        sys.exit(f"pip_install_test: pip install took {took_s:.1f} s, more than --max-seconds {a.max_seconds:g}")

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
