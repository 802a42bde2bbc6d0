"""Set-up that ./pil does before anything else: Debian packages, the Python venv, the build.

Standard library only: this runs under the system python3 before the venv exists.
Each step is skipped when already current (a stamp or a quick check), so a second call
neither reinstalls nor rebuilds.
"""
import glob
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
VENV = os.path.join(ROOT, ".venv")
VENV_PY = os.path.join(VENV, "bin", "python")
REQS = os.path.join(ROOT, "tools", "requirements.txt")

# Debian 12 packages the bench needs (build, simulator, harness, vcan VM, DDS truth).
DEBIAN_PACKAGES = [
    "build-essential", "cmake", "ninja-build", "pkg-config",
    "libeigen3-dev", "libgtest-dev", "nlohmann-json3-dev",
    "python3", "python3-venv",
    "can-utils", "iproute2", "kmod",
    "qemu-system-x86", "busybox-static", "cpio",
    # Cyclone DDS 0.10.2: C library + headers + CMake config, idlc; python3-dev builds the cyclonedds sdist
    "cyclonedds-dev", "cyclonedds-tools", "python3-dev",
]

# valijson, the C++ JSON Schema validator of the runners (hil/scenario_schema.cpp): header-only, used through its
# nlohmann adapter. Debian's libvalijson-dev Depends on ~70 packages (Qt, MariaDB, Poco) for adapters we do not use,
# so it is not installed: the package alone is fetched with `apt-get download` and unpacked with `dpkg -x` into
# .cache/valijson (as hil/vm/vm.py fetches the VM kernel); CMake takes its headers from there.
VALIJSON_PACKAGE = "libvalijson-dev"
VALIJSON_VERSION = "1.0+repack-2"   # Debian 12
VALIJSON_DIR = os.path.join(ROOT, ".cache", "valijson")
VALIJSON_INCLUDE = os.path.join(VALIJSON_DIR, "usr", "include")

BUILDS = {
    # -O2 without debug information: the code GCC generates does not depend on -g, and leaving it out saves about a
    # fifth of the compile time (./pil test on a fresh clone builds everything). For a debugger, configure a tree
    # of your own: cmake -S . -B build-dbg -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo (the default build type).
    "release": ("build", ["-DCMAKE_BUILD_TYPE=Release", "-DCMAKE_C_FLAGS_RELEASE=-O2 -DNDEBUG",
                          "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG"], []),
    # ASan + UBSan at -O1 with line tables (-g1): what the sanitizers' own documentation advises, quicker to
    # compile than -O2 -g and fast enough for the sanitizer tier's short scenarios. Only what that tier runs
    # is built (the unit tests and the two runners, without DDS, which the tier does not use).
    "san": ("build-san", ["-DCMAKE_BUILD_TYPE=RelWithDebInfo", "-DPIL_SANITIZE=ON", "-DPIL_DDS=OFF",
                          "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG",
                          "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"],
            ["unit_tests", "pil_hessi", "pil_gro"]),
}


def log(msg):
    print(f"pil: {msg}", file=sys.stderr, flush=True)


def in_vm():
    return os.environ.get("PIL_IN_VM") == "1"


def missing_packages():
    missing = []
    for p in DEBIAN_PACKAGES:
        r = subprocess.run(["dpkg-query", "-W", "-f=${Status}", p], capture_output=True, text=True)
        if r.returncode != 0 or "install ok installed" not in r.stdout:
            missing.append(p)
    return missing


def ensure_packages():
    if shutil.which("dpkg-query") is None:
        log("not a Debian system: install the equivalents of: " + " ".join(DEBIAN_PACKAGES))
        return
    missing = missing_packages()
    if not missing:
        return
    if os.geteuid() != 0:
        sys.exit("pil: missing Debian packages: %s\n     run: sudo apt-get install -y %s"
                 % (" ".join(missing), " ".join(missing)))
    log("installing Debian packages: " + " ".join(missing))
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    subprocess.run(["apt-get", "update", "-qq"], check=True, env=env)
    subprocess.run(["apt-get", "install", "-y", "-qq", "--no-install-recommends"] + missing,
                   check=True, env=env)


def _reqs_hash():
    with open(REQS, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def _pinned(name):
    """The `name==version` line of tools/requirements.txt, or None."""
    with open(REQS) as f:
        for line in f:
            line = line.strip()
            if line.lower().startswith(name.lower() + "=="):
                return line
    return None


def _system_libddsc():
    """Debian's libddsc.so (cyclonedds-dev), or None."""
    libs = sorted(glob.glob("/usr/lib/*/libddsc.so"))
    return libs[0] if libs and os.path.isfile("/usr/include/dds/dds.h") else None


def _cyclonedds_home():
    """A CYCLONEDDS_HOME for building the cyclonedds sdist against Debian's library.

    The sdist looks for HOME/include, HOME/bin and HOME/lib/libddsc.so; Debian keeps the library in
    /usr/lib/<multiarch>/. A directory of symlinks inside the venv bridges the two (the built package
    loads libddsc through it). None when Debian's cyclonedds-dev is not installed."""
    lib = _system_libddsc()
    if lib is None:
        return None
    libdir = os.path.dirname(lib)
    home = os.path.join(VENV, "cyclonedds-home")
    os.makedirs(os.path.join(home, "lib"), exist_ok=True)
    links = {os.path.join(home, "include"): "/usr/include", os.path.join(home, "bin"): "/usr/bin",
             os.path.join(home, "lib", "libddsc.so"): os.path.join(libdir, "libddsc.so"),
             os.path.join(home, "lib", "libcycloneddsidl.so"): os.path.join(libdir, "libcycloneddsidl.so")}
    for link, target in links.items():
        if os.path.islink(link) and os.readlink(link) != target:
            os.remove(link)
        if not os.path.lexists(link) and os.path.exists(target):
            os.symlink(target, link)
    return home


def ensure_venv():
    stamp = os.path.join(VENV, ".pil-requirements.sha256")
    # a venv set up without the DDS package is redone once the Cyclone DDS library is there
    want = _reqs_hash() + ("" if _system_libddsc() or not _pinned("cyclonedds") else "+no-dds")
    if os.path.exists(VENV_PY) and os.path.exists(stamp) and open(stamp).read().strip() == want:
        return
    base = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
    if not os.path.exists(VENV_PY):
        log(f"creating Python virtual environment {VENV} ({base})")
        subprocess.run([base, "-m", "venv", VENV], check=True)
    reqs = REQS
    dds_pin = _pinned("cyclonedds")
    if dds_pin:
        home = _cyclonedds_home()
        if home is None:
            log("no Cyclone DDS C library (Debian cyclonedds-dev): the Python DDS tools are not installed")
            reqs = os.path.join(VENV, ".pil-requirements-no-dds.txt")
            with open(REQS) as src, open(reqs, "w") as dst:
                dst.writelines(l for l in src if l.strip() != dds_pin)
        else:
            # Built from source against the system library; --no-cache-dir: a cached wheel would point at
            # another venv's cyclonedds-home.
            log(f"building {dds_pin} against the system Cyclone DDS library")
            subprocess.run([VENV_PY, "-m", "pip", "install", "-q", "--disable-pip-version-check",
                            "--no-cache-dir", "--no-deps", "--no-binary", "cyclonedds", dds_pin],
                           check=True, env=dict(os.environ, CYCLONEDDS_HOME=home))
    log("installing pinned Python packages (tools/requirements.txt)")
    subprocess.run([VENV_PY, "-m", "pip", "install", "-q", "--disable-pip-version-check",
                    "-r", reqs], check=True)
    with open(stamp, "w") as f:
        f.write(want + "\n")


def valijson_ready():
    stamp = os.path.join(VALIJSON_DIR, "stamp.json")
    try:
        with open(stamp) as f:
            ok = json.load(f).get("version") == VALIJSON_VERSION
    except (OSError, ValueError):
        ok = False
    return ok and os.path.isfile(os.path.join(VALIJSON_INCLUDE, "valijson", "validator.hpp"))


def ensure_valijson():
    """.cache/valijson/usr/include/valijson/ from Debian's libvalijson-dev, fetched once (not installed)."""
    if valijson_ready():
        return
    for tool, pkg in (("apt-get", "apt"), ("dpkg", "dpkg")):
        if shutil.which(tool) is None:
            sys.exit(f"pil: '{tool}' not found ({pkg}): cannot fetch {VALIJSON_PACKAGE}; on another system put the "
                     f"valijson {VALIJSON_VERSION.split('+')[0]} headers in {VALIJSON_INCLUDE}/valijson/")
    cache = os.path.dirname(VALIJSON_DIR)
    os.makedirs(cache, exist_ok=True)
    gi = os.path.join(cache, ".gitignore")
    if not os.path.exists(gi):
        with open(gi, "w") as f:
            f.write("*\n")
    log(f"fetching {VALIJSON_PACKAGE} {VALIJSON_VERSION} into {os.path.relpath(VALIJSON_DIR, ROOT)}/ "
        "(apt-get download + dpkg -x; not installed)")
    scratch = tempfile.mkdtemp(prefix="valijson-fetch-", dir=cache)
    try:
        os.chmod(scratch, 0o755)  # lets apt's _apt user write there (avoids a warning)
        want = f"{VALIJSON_PACKAGE}={VALIJSON_VERSION}"
        r = subprocess.run(["apt-get", "download", "-q", want], cwd=scratch, capture_output=True, text=True)
        if r.returncode != 0 and os.geteuid() == 0:
            log("apt-get download failed; updating the package index once")
            subprocess.run(["apt-get", "update", "-qq"], check=False,
                           env=dict(os.environ, DEBIAN_FRONTEND="noninteractive"))
            r = subprocess.run(["apt-get", "download", "-q", want], cwd=scratch, capture_output=True, text=True)
        debs = [f for f in os.listdir(scratch) if f.endswith(".deb")]
        if r.returncode != 0 or not debs:
            sys.exit(f"pil: apt-get download {want} failed:\n{r.stderr.strip()}\n"
                     "(is the package index current? try: apt-get update)")
        deb = os.path.join(scratch, debs[0])
        root = os.path.join(scratch, "root")
        r = subprocess.run(["dpkg", "-x", deb, root], capture_output=True, text=True)
        if r.returncode != 0 or not os.path.isfile(os.path.join(root, "usr", "include", "valijson", "validator.hpp")):
            sys.exit(f"pil: dpkg -x {debs[0]} failed or holds no valijson headers:\n{r.stderr.strip()}")
        with open(deb, "rb") as f:
            digest = hashlib.sha256(f.read()).hexdigest()
        with open(os.path.join(root, "stamp.json"), "w") as f:
            json.dump({"package": VALIJSON_PACKAGE, "version": VALIJSON_VERSION, "deb": debs[0], "sha256": digest},
                      f, indent=1)
            f.write("\n")
        shutil.rmtree(VALIJSON_DIR, ignore_errors=True)
        os.replace(root, VALIJSON_DIR)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def build(kind="release", quiet=True):
    """Configure once, then let ninja decide what is out of date."""
    sub, flags, targets = BUILDS[kind]
    bdir = os.path.join(ROOT, sub)
    args = [f"-DPIL_PYTHON={VENV_PY}"] + flags
    stamp = os.path.join(bdir, ".pil-configure-args")
    current = open(stamp).read() if os.path.exists(stamp) else None
    if not os.path.exists(os.path.join(bdir, "build.ninja")) or current != " ".join(args):
        log(f"configuring {sub}/")
        subprocess.run(["cmake", "-S", ROOT, "-B", bdir, "-G", "Ninja"] + args, check=True,
                       stdout=subprocess.DEVNULL if quiet else None)
        with open(stamp, "w") as f:
            f.write(" ".join(args))
    r = subprocess.run(["cmake", "--build", bdir] + (["--target"] + targets if targets else []),
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.stdout.write(r.stdout[-20000:])
        sys.stderr.write(r.stderr[-20000:])
        sys.exit(f"pil: build of {sub}/ failed")
    if "no work to do" not in r.stdout:
        log(f"built {sub}/")
    return bdir


def ensure_all(kinds=("release",)):
    if in_vm():
        return  # the VM sees the host's tree read-only, already set up
    ensure_packages()
    ensure_venv()
    ensure_valijson()
    for k in kinds:
        build(k)


def reexec_in_venv():
    """Continue in the venv's interpreter (cantools, python-can, numpy, matplotlib)."""
    if os.path.realpath(sys.prefix) == os.path.realpath(VENV):
        return
    if not os.path.exists(VENV_PY):
        sys.exit("pil: no .venv yet: run ./pil demo or ./pil test once (set-up)")
    os.execv(VENV_PY, [VENV_PY] + sys.argv)
