"""Docs that run: every ```python block of README.md and docs/*.md runs (from a scratch folder, so
from any folder), with its placeholders replaced by real values (the data folder's path, the
address of an avsim-vsm started for it, numbers for `...`); every command line of the README's
```sh blocks either runs here or names the ctest test that runs it. A block that stops working, or
a new block this test cannot place, fails it."""
import os
import pathlib
import re
import shlex
import socket
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

DOCS = [SOURCE_DIR / "README.md"] + sorted((SOURCE_DIR / "docs").glob("*.md"))
BUILD = pathlib.Path(os.environ.get("AVSIM_BUILD_DIR", SOURCE_DIR / "build"))

# README command lines run by other tests (they install, build or pip-install: minutes each).
COVERED_ELSEWHERE = {
    "./scripts/run": "scripts/run is what ./scripts/test and the CI call first (it builds)",
    "./scripts/test": "the whole ctest suite",
    "/usr/bin/python3 -m venv": "ctest python_pip_install",
    "~/avsim-venv/bin/pip install": "ctest python_pip_install",
    "~/avsim-venv/bin/python -c": "ctest python_pip_install",
    "cmake --install": "ctest install_consumers (tests/install)",
    "export PKG_CONFIG_PATH": "ctest install_consumers (tests/install)",
    "cc -std=c99 host.c": "ctest install_consumers (tests/install)",
    "LD_LIBRARY_PATH=": "ctest install_consumers (tests/install)",
    "c++ -std=c++20 app.cpp": "ctest install_consumers (tests/install)",
}


def blocks(lang):
    """(file, first line number, text) of every fenced block of language `lang`."""
    out = []
    for doc in DOCS:
        lines = doc.read_text().splitlines()
        i = 0
        while i < len(lines):
            if lines[i].strip() == "```" + lang:
                start = i + 1
                j = start
                while j < len(lines) and not lines[j].startswith("```"):
                    j += 1
                out.append((doc.relative_to(SOURCE_DIR), start + 1, "\n".join(lines[start:j]) + "\n"))
                i = j
            i += 1
    return out


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def child_env():
    """The environment with PYTHONPATH made absolute (the blocks run in another folder)."""
    env = dict(os.environ)
    paths = [str(pathlib.Path(p).resolve()) for p in env.get("PYTHONPATH", "").split(os.pathsep) if p]
    env["PYTHONPATH"] = os.pathsep.join(paths)
    return env


def app(name):
    exe = BUILD / "apps" / name / name
    if not exe.exists():
        if os.environ.get("CI") == "true":
            pytest.fail(f"{exe} is not built")
        pytest.skip(f"skipping: {exe} is not built")
    return exe


class Vsm:
    """avsim-vsm on loopback for a block that talks to one (killed at the end)."""

    def __init__(self, *extra):
        self.p = subprocess.Popen([str(app("avsim-vsm")), str(SOURCE_DIR / "data/scenarios/default.json"),
                                   "--port=0", "--listen=127.0.0.1", "--quiet", "--wall-limit=60", *extra],
                                  stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        self.udp = self.control = None
        for _ in range(3):
            line = self.p.stdout.readline()
            if m := re.search(r"listening on (\S+),", line):
                self.udp = m.group(1)
            if m := re.search(r"control channel on (\S+)", line):
                self.control = m.group(1)
            if self.udp and (self.control or not extra):
                break

    def close(self):
        if self.p.poll() is None:
            self.p.terminate()
        self.p.wait(timeout=10)


def prepared(text):
    """The block with its placeholders replaced; returns (text, servers to stop)."""
    data = str(SOURCE_DIR / "data")
    text = text.replace('"data/', f'"{data}/').replace('"data"', f'"{data}"')
    text = re.sub(r"(latitude_rad|longitude_rad)=\.\.\.", lambda m: f"{m.group(1)}=0.82", text)
    servers = []
    if "127.0.0.1:4586" in text:
        v = Vsm()
        servers.append(v)
        text = text.replace("127.0.0.1:4586", v.udp)
    if "127.0.0.1:4587" in text:
        v = Vsm(f"--control=127.0.0.1:{free_port()}")
        servers.append(v)
        text = text.replace("127.0.0.1:4587", v.control)
    return text, servers


PYTHON_BLOCKS = blocks("python")


def test_every_doc_has_its_python_blocks_found():
    assert len(PYTHON_BLOCKS) >= 5
    assert {str(f) for f, _, _ in PYTHON_BLOCKS} >= {"docs/python.md", "docs/avsim-vsm.md"}


@pytest.mark.parametrize("where,line,text", PYTHON_BLOCKS, ids=[f"{f}:{n}" for f, n, _ in PYTHON_BLOCKS])
def test_python_block_runs(where, line, text, tmp_path):
    code, servers = prepared(text)
    env = child_env()
    try:
        r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
                           timeout=240)
    finally:
        for s in servers:
            s.close()
    assert r.returncode == 0, f"{where}:{line} failed:\n{r.stderr[-3000:]}"


def readme_commands():
    cmds = []
    for where, line, text in blocks("sh"):
        if str(where) != "README.md":
            continue
        joined = text.replace("\\\n", " ")
        for c in joined.splitlines():
            c = c.split("  #")[0].strip()
            if c:
                cmds.append((line, c))
    return cmds


def run_campaign_command(line, words, tmp_path):
    """The README's campaign command as written (a local Dask cluster), with 4 runs instead of its
    20 and the output files in tmp_path; then the results file it wrote is read back."""
    args = words[4:]
    out = tmp_path / "results.csv"
    for flag, value in (("--runs", "4"), ("-o", str(out)), ("--plots", str(tmp_path / "plots"))):
        if flag in args:
            args[args.index(flag) + 1] = value
    env = child_env()
    env["PYTHONPATH"] = os.pathsep.join([str(BUILD / "bindings" / "python" / "package"), env["PYTHONPATH"]])
    r = subprocess.run([sys.executable, "-m", "avsim.campaign"] + args, cwd=SOURCE_DIR, env=env,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, f"README.md:{line}: {' '.join(words)}\n{r.stdout[-1000:]}{r.stderr[-2000:]}"
    rows = out.read_text().splitlines()
    header = rows[0].split(",")
    assert len(rows) == 5 and "run" in header and "status" in header, rows[:2]
    assert all(row.split(",")[header.index("status")] == "ok" for row in rows[1:]), rows
    assert (tmp_path / "plots").is_dir() and any((tmp_path / "plots").iterdir())


def test_every_readme_command_runs_or_is_covered(tmp_path):
    ran = 0
    for line, cmd in readme_commands():
        covered = [k for k in COVERED_ELSEWHERE if cmd.startswith(k)]
        if covered:
            continue
        words = shlex.split(cmd)
        if words[0].startswith("PYTHONPATH=") and words[1:4] == ["/usr/bin/python3", "-m", "avsim.campaign"]:
            run_campaign_command(line, words, tmp_path)
            ran += 1
            continue
        assert words[0].startswith("build/apps/"), f"README.md:{line}: '{cmd}' is neither run here nor covered"
        exe = app(pathlib.Path(words[0]).name)
        args = [a.replace("--root=data", f"--root={SOURCE_DIR / 'data'}") for a in words[1:]]
        r = subprocess.run([str(exe)] + args, cwd=tmp_path, capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, f"README.md:{line}: {cmd}\n{r.stderr[-2000:]}"
        out = tmp_path / "out.csv"
        assert out.exists() and out.read_text().count("\n") > 10, cmd
        out.unlink()
        ran += 1
    assert ran >= 2


@pytest.mark.parametrize("example", ["mission_engine_failure.py", "cucs_session.py"])
def test_examples_run_from_any_folder(example, tmp_path):
    if example == "cucs_session.py":
        app("avsim-vsm")  # skipped (failed under CI) without it
    env = child_env()
    env.pop("AVSIM_DATA_DIR", None)
    env.setdefault("AVSIM_VSM_EXE", str(BUILD / "apps" / "avsim-vsm" / "avsim-vsm"))
    r = subprocess.run([sys.executable, str(SOURCE_DIR / "examples" / "python" / example)], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=240)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
