"""Docs that run, the commands: every fenced block of README.md and docs/*.md is typed, and every
```sh block of docs/*.md runs (README.md's sh lines and every ```python block: test_docs_run.py).

How a document's blocks run (the placeholders and their real values):
- The blocks of one document run in order, each in `bash -e`, in one scratch folder per document
  (so a later block reads what an earlier one wrote, e.g. a recording). The scratch folder holds
  `data/` (a folder of links to the repository's data/ entries, so files written relative to
  `--root=data` stay in the scratch folder), and links `tools`, `bench`, `scripts`, `build` to
  the repository's; the apps (avsim-vsm, avsim-cucs, avsim-replay, avsim-fdm, avsim-run) are
  first on PATH, from the build folder (as if installed).
- A ```xml file=NAME block is written to NAME in the scratch folder (a file a later command
  reads, e.g. a --logdirectivefile).
- Ports: every port number of a block (`--port=N`, `HOST:N`) is replaced by a free one (the same
  number by the same free port throughout the document); an `avsim-vsm` with no `--port` gets
  the free port that stands for its default 4586, an `avsim-cucs` with no `--vsm` the same. A
  bare `avsim-vsm` (no arguments: the demo) runs as `avsim-vsm --demo --port=FREE`, which is
  what no arguments means.
- Standard input is the line `help` (an interactive avsim-cucs prints its help and ends at the
  end of input); background jobs (`&`) still running when a block ends are killed.
- A file a command writes (`--csv=F`, `--record=F`, `-o F`) must exist and not be empty after
  its block.
- A block that cannot run here (it needs FlightGear, a GUI, JSBSim's corpus checkout, minutes of
  benchmark) is marked on the line before its fence with `<!-- not run: REASON -->`; the marked
  blocks are listed in NOT_RUN below, which the test compares with the documents, so a block is
  never left out silently. A block that needs a tool absent here (tshark) reports SKIPPED, and
  fails when CI=true.
"""
import os
import pathlib
import re
import shutil
import socket
import subprocess

import pytest

from conftest import SOURCE_DIR

DOCS = [SOURCE_DIR / "README.md"] + sorted((SOURCE_DIR / "docs").glob("*.md"))
BUILD = pathlib.Path(os.environ.get("AVSIM_BUILD_DIR", SOURCE_DIR / "build"))
APPS = ["avsim-vsm", "avsim-cucs", "avsim-replay", "avsim-fdm", "avsim-run"]

# Block languages that are not commands: data, output, synopses, and code run by other tests.
NOT_COMMANDS = {
    "text": "output, a synopsis or a layout",
    "xml": "a file's contents (written out with file=NAME)",
    "json": "a file's contents",
    "cmake": "README: ctest install_consumers (tests/install) builds this consumer",
    "python": "test_docs_run.py runs every python block",
}
# The blocks marked <!-- not run: REASON -->: (document, first words of the block).
NOT_RUN = {
    ("docs/avsim-fdm.md", "fgfs --fdm=external --native-fdm=socket,in,60"),
    ("docs/avsim-fdm.md", "bench/fdm_speed/run_fdm_speed.sh"),
    ("docs/avsim-vsm.md", "avsim-vsm --port=4600 &"),
    ("docs/avsim-vsm.md", "wireshark -X lua_script"),
    ("docs/avsim-vsm.md", "fgfs --fdm=external --native-fdm=socket,in,30"),
    ("docs/corpus.md", "tools/jsbsim_corpus.py --root ROOT --avsim-arg"),
    ("docs/python.md", "/usr/bin/python3 -m venv --system-site-packages"),
}
MARKER = re.compile(r"<!--\s*not run:\s*(.*?)\s*-->")


class Block:
    def __init__(self, doc, line, info, text, not_run):
        self.doc, self.line, self.text, self.not_run = doc, line, text, not_run
        words = info.split()
        self.lang = words[0] if words else ""
        self.options = dict(w.split("=", 1) for w in words[1:] if "=" in w)

    def where(self):
        return f"{self.doc}:{self.line}"


def all_blocks(doc):
    lines = (SOURCE_DIR / doc).read_text().splitlines()
    out = []
    i = 0
    while i < len(lines):
        if lines[i].startswith("```"):
            info = lines[i][3:].strip()
            j = i + 1
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            before = next((lines[k] for k in range(i - 1, -1, -1) if lines[k].strip()), "")
            m = MARKER.search(before)
            out.append(Block(doc, i + 2, info, "\n".join(lines[i + 1:j]) + "\n", m.group(1) if m else None))
            i = j
        i += 1
    return out


BLOCKS = [b for d in DOCS for b in all_blocks(str(d.relative_to(SOURCE_DIR)))]


def test_every_block_is_typed_and_has_a_runner():
    bad = []
    for b in BLOCKS:
        if b.lang == "sh" or b.lang in NOT_COMMANDS:
            continue
        bad.append(f"{b.where()}: ```{b.lang or '(no language)'}: type it (sh for commands, text for output "
                   "or a synopsis); C/C++ have no runner yet: add one or mark the block")
    assert not bad, "\n".join(bad)
    assert sum(b.lang == "sh" for b in BLOCKS if not b.doc.startswith("README")) >= 6


def test_no_indented_code_blocks():
    """Indented (4-space) code blocks have no language to run them by: fence them."""
    bad = []
    for doc in DOCS:
        fenced, previous = False, ""
        for n, line in enumerate(doc.read_text().splitlines(), 1):
            if line.startswith("```"):
                fenced = not fenced
            elif not fenced and line.startswith("    ") and line.strip() and not previous.strip():
                bad.append(f"{doc.relative_to(SOURCE_DIR)}:{n}: {line.strip()[:60]}")
            previous = line
    assert not bad, "indented code blocks (fence them with a language):\n" + "\n".join(bad)


def test_not_run_blocks_are_the_listed_ones(capsys):
    found = [b for b in BLOCKS if b.not_run is not None]
    listed = set()
    for b in found:
        assert b.not_run, f"{b.where()}: a not-run marker needs a reason"
        assert b.lang == "sh", f"{b.where()}: only sh blocks are marked not run"
        keys = [k for d, k in NOT_RUN if d == b.doc and b.text.strip().startswith(k)]
        assert keys, f"{b.where()}: marked not run ({b.not_run}) but not listed in NOT_RUN"
        listed.add((b.doc, keys[0]))
    assert listed == NOT_RUN, f"listed in NOT_RUN but not marked in the docs: {sorted(NOT_RUN - listed)}"
    with capsys.disabled():
        print(f"\ndocs blocks not run ({len(found)}):")
        for b in found:
            print(f"  {b.where()}: {b.text.splitlines()[0][:60]} -- {b.not_run}")


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Ports:
    """Free ports for the port numbers of one document."""

    def __init__(self):
        self.map = {}

    def __call__(self, number):
        if number not in self.map:
            self.map[number] = str(free_port())
        return self.map[number]


def prepared(text, ports):
    """The block's commands with their ports replaced (see the module's doc)."""
    text = re.sub(r"(--port=|127\.0\.0\.1:|localhost:)([0-9]{4,5})\b", lambda m: m.group(1) + ports(m.group(2)), text)
    out = []
    command = r"(^|[;&|(]\s*)"  # where a command word starts
    for line in text.splitlines():
        if line.split() == ["avsim-vsm"]:  # no arguments: the demo, on its default port
            line = line.replace("avsim-vsm", f"avsim-vsm --demo --port={ports('4586')}", 1)
        elif "--port=" not in line:
            line = re.sub(command + r"avsim-vsm\b", lambda m: m.group(1) + f"avsim-vsm --port={ports('4586')}", line)
        if "--vsm=" not in line:
            line = re.sub(command + r"avsim-cucs\b",
                          lambda m: m.group(1) + f"avsim-cucs --vsm=127.0.0.1:{ports('4586')}", line)
        out.append(line)
    return "\n".join(out) + "\n"


def written_files(text):
    return re.findall(r"(?:--csv=|--record=|\s-o\s+)([^\s'\"]+)", text)


def scratch(tmp_path):
    data = tmp_path / "data"
    data.mkdir()
    for entry in (SOURCE_DIR / "data").iterdir():
        (data / entry.name).symlink_to(entry)
    for name in ("tools", "bench", "scripts"):
        (tmp_path / name).symlink_to(SOURCE_DIR / name)
    (tmp_path / "build").symlink_to(BUILD.resolve())
    return tmp_path


def child_env():
    env = dict(os.environ)
    missing = [a for a in APPS if not (BUILD / "apps" / a / a).exists()]
    if missing:
        if env.get("CI") == "true":
            pytest.fail(f"not built: {missing}")
        pytest.skip(f"skipping: not built: {missing}")
    env["PATH"] = os.pathsep.join([str(BUILD / "apps" / a) for a in APPS] + [env.get("PATH", "")])
    env.pop("AVSIM_DATA_DIR", None)
    return env


def needs_tool(text):
    """A tool the block calls that is not here (the apps and the shell's own aside)."""
    for line in text.splitlines():
        words = line.split()
        if words and words[0] in ("tshark",) and shutil.which(words[0]) is None:
            return words[0]
    return None


DOCS_WITH_COMMANDS = sorted({b.doc for b in BLOCKS
                             if b.lang == "sh" and b.not_run is None and not b.doc.startswith("README")})


@pytest.mark.parametrize("doc", DOCS_WITH_COMMANDS)
def test_doc_commands_run(doc, tmp_path):
    env = child_env()
    folder = scratch(tmp_path)
    ports = Ports()
    ran = 0
    for b in all_blocks(doc):
        if b.lang == "xml" and "file" in b.options:
            (folder / b.options["file"]).write_text(b.text)
            continue
        if b.lang != "sh" or b.not_run is not None:
            continue
        tool = needs_tool(b.text)
        if tool:
            if env.get("CI") == "true":
                pytest.fail(f"{b.where()}: {tool} is not installed (scripts/install-deps installs it)")
            pytest.skip(f"skipping the rest of {doc} from {b.where()}: {tool} is not installed")
        script = "trap 'set +e; kill $(jobs -p) 2>/dev/null; wait' EXIT\nset -e\n" + prepared(b.text, ports)
        r = subprocess.run(["bash", "-c", script], cwd=folder, env=env, input="help\n", capture_output=True,
                           text=True, timeout=150)
        assert r.returncode == 0, (f"{b.where()} failed (status {r.returncode}):\n{script}\n--- stdout\n"
                                   f"{r.stdout[-3000:]}\n--- stderr\n{r.stderr[-3000:]}")
        for f in written_files(b.text):
            p = folder / f
            assert p.is_file() and p.stat().st_size > 0, f"{b.where()}: {f} was not written\n{r.stdout[-2000:]}"
        ran += 1
    assert ran >= 1
