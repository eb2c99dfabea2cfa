"""Build of the avsim Python package: the native module avsim._core is built by CMake from the
avsim repository this folder sits in (bindings/python -> ../..), then installed with the pure
Python files of avsim/.

Environment variables:
  AVSIM_SOURCE_DIR     the avsim repository (default: two folders up from this file).
  AVSIM_PREBUILT_CORE  path of an already built _core*.so (e.g. build/bindings/python/package/
                       avsim/_core.cpython-311-x86_64-linux-gnu.so): copied instead of building.
  AVSIM_CMAKE_BUILD_DIR  CMake build folder to (re)use. Default: the repository's build/ when
                       it is a CMake build of this source tree configured with the Python
                       module (then only the module's target is brought up to date there, in
                       seconds when it is current; its cache is not changed), else a folder of
                       its own under setuptools' build_temp (configured with only the libraries
                       the module needs: no apps, tests, examples, benchmarks or C ABI).
  AVSIM_BUILD_JOBS     parallel build jobs (default 2).
  CMAKE                the cmake executable (default: cmake on PATH).

Only the target avsim_python_core (the module and the libraries it links) is built. The build
prints one progress line ("avsim: building the native module [ 42%] ...") on the terminal pip
runs in (/dev/tty; pip itself shows the backend's output only with -v), and the whole CMake log
on standard output.
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import sysconfig
import time

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = pathlib.Path(__file__).resolve().parent
SOURCE_DIR = pathlib.Path(os.environ.get("AVSIM_SOURCE_DIR", HERE.parent.parent)).resolve()


def project_version():
    cmake_lists = SOURCE_DIR / "CMakeLists.txt"
    try:
        text = cmake_lists.read_text()
    except OSError as e:
        raise SystemExit(f"avsim setup.py: cannot read {cmake_lists} ({e}); set AVSIM_SOURCE_DIR "
                         "to the avsim repository")
    m = re.search(r"project\(\s*Avsim\s+VERSION\s+([0-9]+\.[0-9]+\.[0-9]+)", text)
    if not m:
        raise SystemExit(f"avsim setup.py: no 'project(Avsim VERSION x.y.z)' in {cmake_lists}")
    return m.group(1)


class CMakeBuild(build_ext):
    """Builds (or copies) avsim._core and puts it where setuptools packs extensions."""

    def build_extension(self, ext):
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        prebuilt = os.environ.get("AVSIM_PREBUILT_CORE")
        if prebuilt:
            built = pathlib.Path(prebuilt)
            if not built.is_file():
                raise SystemExit(f"avsim setup.py: AVSIM_PREBUILT_CORE={prebuilt} is not a file")
        else:
            built = self.build_with_cmake()
        suffix = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
        if not built.name.endswith(suffix):
            raise SystemExit(f"avsim setup.py: {built} was not built for this Python (its name "
                             f"does not end in {suffix})")
        print(f"avsim setup.py: installing {built} as {target}")
        shutil.copyfile(built, target)

    def build_with_cmake(self):
        cmake = os.environ.get("CMAKE", "cmake")
        if shutil.which(cmake) is None:
            raise SystemExit("avsim setup.py: cmake not found (apt-get install cmake)")
        build_dir, reuse = self.cmake_build_dir()
        build_dir.mkdir(parents=True, exist_ok=True)
        cache = cmake_cache(build_dir)
        configure = None
        if reuse:
            # An existing build of this tree: leave its options alone (its tests, apps ... stay);
            # only switch the module on if it is off, or point it at this Python if it is another.
            extra = []
            if cache.get("AVSIM_BUILD_PYTHON", "ON").upper() in ("OFF", "0", "FALSE", "NO"):
                extra.append("-DAVSIM_BUILD_PYTHON=ON")
            if not same_python(cache.get("Python3_EXECUTABLE")):
                extra.append(f"-DPython3_EXECUTABLE={sys.executable}")
            if extra:
                configure = [cmake, "-S", str(SOURCE_DIR), "-B", str(build_dir)] + extra
        elif not cache or not same_python(cache.get("Python3_EXECUTABLE")):
            configure = [
                cmake, "-S", str(SOURCE_DIR), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
                f"-DPython3_EXECUTABLE={sys.executable}",
                "-DAVSIM_BUILD_PYTHON=ON", "-DAVSIM_BUILD_TESTS=OFF", "-DAVSIM_BUILD_EXAMPLES=OFF",
                "-DAVSIM_BUILD_BENCH=OFF", "-DAVSIM_BUILD_APPS=OFF", "-DAVSIM_BUILD_C_API=OFF",
            ]
            if shutil.which("ccache"):
                configure += ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache", "-DCMAKE_C_COMPILER_LAUNCHER=ccache"]
        jobs = os.environ.get("AVSIM_BUILD_JOBS", "2")
        build = [cmake, "--build", str(build_dir), "--target", "avsim_python_core", "-j", jobs]
        print(f"avsim setup.py: {'reusing' if reuse else 'building in'} {build_dir}", flush=True)
        progress = Progress()
        started = time.monotonic()
        try:
            for cmd in ([configure] if configure else []) + [build]:
                print("avsim setup.py:", " ".join(cmd), flush=True)
                run_with_progress(cmd, progress)
        finally:
            progress.done(time.monotonic() - started)
        suffix = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
        found = sorted((build_dir / "bindings" / "python" / "package" / "avsim").glob("_core*" + suffix))
        if not found:
            raise SystemExit(f"avsim setup.py: the CMake build in {build_dir} produced no _core{suffix}")
        return found[0]

    def cmake_build_dir(self):
        """(folder, True when it is an existing build of the repository whose options are kept)."""
        chosen = os.environ.get("AVSIM_CMAKE_BUILD_DIR")
        if chosen:
            folder = pathlib.Path(chosen).resolve()
            return folder, is_build_of_this_tree(folder)
        repo_build = SOURCE_DIR / "build"
        if is_build_of_this_tree(repo_build):
            return repo_build.resolve(), True
        return (pathlib.Path(self.build_temp) / "cmake").resolve(), False


def cmake_cache(build_dir):
    """The entries NAME -> value of build_dir/CMakeCache.txt ({} when there is none)."""
    out = {}
    try:
        text = (build_dir / "CMakeCache.txt").read_text(errors="replace")
    except OSError:
        return out
    for line in text.splitlines():
        m = re.match(r"([A-Za-z0-9_.+-]+):[A-Z]+=(.*)$", line)
        if m:
            out[m.group(1)] = m.group(2)
    return out


def is_build_of_this_tree(folder):
    home = cmake_cache(folder).get("CMAKE_HOME_DIRECTORY")
    if not home:
        return False
    try:
        return pathlib.Path(home).resolve() == SOURCE_DIR
    except OSError:
        return False


def same_python(cached):
    """True when the cache's Python is this interpreter (a venv's python links to it)."""
    if not cached:
        return False
    try:
        return os.path.realpath(cached) == os.path.realpath(sys.executable)
    except OSError:
        return False


class Progress:
    """One line, rewritten in place, on the terminal pip runs in (nothing without one)."""

    def __init__(self):
        try:
            self.tty = open("/dev/tty", "w")  # noqa: SIM115 (kept open for the build)
        except OSError:
            self.tty = None
        self.shown = False

    def update(self, percent, what):
        if self.tty is None:
            return
        text = f"avsim: building the native module [{percent:3d}%] {what}"[:100]
        self.tty.write("\r\033[K" + text)
        self.tty.flush()
        self.shown = True

    def done(self, seconds):
        if self.tty is None:
            return
        if self.shown:
            self.tty.write(f"\r\033[Kavsim: native module built in {seconds:.0f} s\n")
        self.tty.close()
        self.tty = None


def run_with_progress(cmd, progress):
    """Runs cmd with its output on stdout, feeding CMake's "[ NN%] Building ..." lines to progress."""
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1)
    for line in p.stdout:
        sys.stdout.write(line)
        m = re.match(r"\[\s*(\d+)%\]\s+(.*)", line)
        if m:
            what = re.sub(r"/CMakeFiles/[^ ]*\.dir/", "/", m.group(2).strip())
            progress.update(int(m.group(1)), what)
    if p.wait() != 0:
        raise SystemExit(f"avsim setup.py: {' '.join(cmd)} failed with status {p.returncode} (its output is above; "
                         "pip shows it with -v)")


setup(
    version=project_version(),
    ext_modules=[Extension("avsim._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
)
