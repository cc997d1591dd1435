# SPDX-License-Identifier: Apache-2.0
"""The Debian package: cpack from the existing build tree (nothing is
recompiled), then its metadata (dpkg-deb -I), its file list, permissions and
owners (dpkg-deb -c), lintian (no error, no warning, and exactly the
remaining tags that docs/installing.md lists), an install into a scratch
dpkg root, and the programs unpacked into a temporary root (dpkg-deb -x),
which must run there with their own data, man pages and completion."""
import gzip
import json
import os
import re
import shutil
import subprocess

import pytest

from packaging_env import BUILD_DIR, PAPER_POINT_ARGS, SOURCE_DIR, project_version, run

VERSION = project_version()
ARCH = subprocess.run(["dpkg", "--print-architecture"], capture_output=True, text=True, check=True).stdout.strip()
MULTIARCH = subprocess.run(["dpkg-architecture", "-qDEB_HOST_MULTIARCH"], capture_output=True, text=True,
                           check=True).stdout.strip()
PY = "usr/lib/python3/dist-packages/aerolpv"


def debian_release():
    """CPACK_DEBIAN_PACKAGE_RELEASE of cmake/AerolpvPackaging.cmake (the Debian revision)."""
    m = re.search(r"^set\(CPACK_DEBIAN_PACKAGE_RELEASE (\d+)\)",
                  (SOURCE_DIR / "cmake" / "AerolpvPackaging.cmake").read_text(), re.MULTILINE)
    assert m, "no CPACK_DEBIAN_PACKAGE_RELEASE in cmake/AerolpvPackaging.cmake"
    return m.group(1)


DEB_VERSION = f"{VERSION}-{debian_release()}"


def need(program):
    """The path of `program`; a failure under CI (a missing tool is an error
    there), a skip elsewhere."""
    path = shutil.which(program)
    if path is None:
        if os.environ.get("CI"):
            pytest.fail(f"{program} is not installed (CI): scripts/setup.sh installs it")
        pytest.skip(f"{program} is not installed")
    return path


def subcommands():
    """The subcommands the built CLI lists in its --help ('Subcommands:' section)."""
    text = run([BUILD_DIR / "aerolpv", "--help"]).stdout
    names, section = [], False
    for line in text.splitlines():
        if re.match(r"^\S.*:$", line):
            section = line == "Subcommands:"
        elif section and line.startswith("  "):
            names.append(line.split()[0])
    assert len(names) >= 8, text
    return names


@pytest.fixture(scope="module")
def deb(tmp_path_factory):
    out = tmp_path_factory.mktemp("deb")
    # cpack packs the existing build: its 'preinstall' step finds nothing to
    # rebuild (the build's outputs keep their time stamps).
    built = sorted(BUILD_DIR.glob("aerolpv")) + sorted(BUILD_DIR.glob("libaerolpv.a"))
    stamps = [p.stat().st_mtime_ns for p in built]
    run(["cpack", "--config", BUILD_DIR / "CPackConfig.cmake", "-B", out])
    assert len(built) == 2 and [p.stat().st_mtime_ns for p in built] == stamps
    debs = sorted(out.glob("*.deb"))
    assert [d.name for d in debs] == [f"aerolpv_{DEB_VERSION}_{ARCH}.deb"]
    return debs[0]


@pytest.fixture(scope="module")
def root(deb, tmp_path_factory):
    r = tmp_path_factory.mktemp("root")
    run(["dpkg-deb", "-x", deb, r])
    return r


def field(deb, name):
    return run(["dpkg-deb", "-f", deb, name]).stdout.strip()


def test_metadata(deb):
    info = run(["dpkg-deb", "-I", deb]).stdout
    assert "Package: aerolpv" in info
    assert field(deb, "Version") == DEB_VERSION
    assert field(deb, "Architecture") == ARCH
    assert field(deb, "Maintainer") == "aerolpv developers <aerolpv@lists.aerolpv.org>"
    assert field(deb, "Section") == "science" and field(deb, "Priority") == "optional"
    description = field(deb, "Description").splitlines()
    # A synopsis (no package name first, at most 80 characters), then a long
    # description of indented lines of at most 80 characters.
    assert 10 < len(description[0]) <= 80 and not description[0].lower().startswith("aerolpv"), description
    assert len(description) > 5 and all(line.startswith(" ") and len(line) <= 80 for line in description[1:]), \
        description
    depends = [d.strip().split()[0] for d in field(deb, "Depends").split(",")]
    # dpkg-shlibdeps: the C and C++ runtimes, OpenMP, CLP, matio, fmt ...
    for lib in ("libc6", "libstdc++6", "libgomp1", "libfmt9"):
        assert lib in depends, (lib, depends)
    assert any(d.startswith("coinor-libclp") for d in depends), depends
    assert any(d.startswith("libmatio") for d in depends), depends
    # ... and the Python modules.
    for mod in ("python3", "python3-numpy", "python3-matplotlib"):
        assert mod in depends, (mod, depends)
    recommends = [r.strip() for r in field(deb, "Recommends").split(",")]
    assert "libeigen3-dev" in recommends and "libdsdp-dev" in recommends, recommends


def listing(deb):
    """{path: (mode string, owner)} of the data archive (dpkg-deb -c)."""
    entries = {}
    for line in run(["dpkg-deb", "-c", deb]).stdout.splitlines():
        fields = line.split()
        mode, owner, path = fields[0], fields[1], fields[5]
        entries[path.lstrip(".").rstrip("/") or "/"] = (mode, owner)
    return entries


def test_file_list(deb):
    entries = listing(deb)
    paths = {p for p, (mode, _) in entries.items() if not mode.startswith("d")}
    lib = f"/usr/lib/{MULTIARCH}"
    for p in ("/usr/bin/aerolpv", f"{lib}/libaerolpv.a", "/usr/include/aerolpv/version.h",
              "/usr/include/aerolpv/linear/modes.h", f"{lib}/cmake/aerolpv/aerolpvConfig.cmake",
              f"{lib}/cmake/aerolpv/aerolpvConfigVersion.cmake", f"{lib}/cmake/aerolpv/aerolpvTargets.cmake",
              "/usr/share/aerolpv/data/b747/aircraft.json", "/usr/share/aerolpv/data/b747/PROVENANCE.md",
              f"/{PY}/__init__.py", f"/{PY}/plot/__init__.py",
              f"/{PY}/plot/__main__.py", f"/{PY}/plot/_common.py", f"/{PY}/plot/report.py",
              "/usr/share/doc/aerolpv/copyright", "/usr/share/doc/aerolpv/changelog.Debian.gz",
              "/usr/share/doc/aerolpv/changelog.gz", "/usr/share/bash-completion/completions/aerolpv",
              "/usr/share/man/man1/aerolpv.1.gz", "/usr/share/lintian/overrides/aerolpv"):
        assert p in paths, p
    # One man page per subcommand, and no other.
    pages = sorted(p for p in paths if p.startswith("/usr/share/man/"))
    assert pages == sorted(["/usr/share/man/man1/aerolpv.1.gz"] +
                           [f"/usr/share/man/man1/aerolpv-{s}.1.gz" for s in subcommands()]), pages
    # The library only in the multiarch directory; no shared library at all.
    assert [p for p in paths if p.startswith("/usr/lib/") and p.endswith((".a", ".so")) and
            not p.startswith(f"/{PY}/")] == [f"{lib}/libaerolpv.a"]
    # Third-party JSBSim files are never shipped, nor the plain install's LICENSE/NOTICE (the copyright file has them).
    assert not [p for p in paths if "/jsbsim/" in p]
    assert not [p for p in paths if p.startswith("/usr/share/doc/aerolpv/") and
                p.rsplit("/", 1)[1] in ("LICENSE", "NOTICE")]
    # The figures come from aerolpv.plot (`python3 -m aerolpv.plot`); no plotting scripts are shipped.
    assert not [p for p in paths if p.startswith("/usr/share/aerolpv/scripts/")]
    assert any(p.startswith(f"/{PY}/_core.") and p.endswith(".so") for p in paths), sorted(paths)
    assert not [p for p in paths if "__pycache__" in p or p.endswith(".pyc")]
    assert all(p.startswith("/usr/") for p in paths), sorted(p for p in paths if not p.startswith("/usr/"))


def test_permissions_and_owners(deb):
    entries = listing(deb)
    assert len(entries) > 100
    wrong_owner = sorted(p for p, (_, owner) in entries.items() if owner != "root/root")
    assert wrong_owner == []
    executables = {"/usr/bin/aerolpv"}
    wrong_mode = []
    for p, (mode, _) in entries.items():
        if mode.startswith("d"):
            want = "drwxr-xr-x"
        elif p in executables:
            want = "-rwxr-xr-x"
        else:
            want = "-rw-r--r--"
        if mode != want:
            wrong_mode.append(f"{p} {mode} (want {want})")
    assert wrong_mode == []


def test_control_archive(deb, tmp_path):
    run(["dpkg-deb", "-e", deb, tmp_path / "control"])
    modes = {f.name: oct(f.stat().st_mode & 0o777) for f in (tmp_path / "control").iterdir()}
    assert modes == {"control": "0o644", "md5sums": "0o644"}, modes


def test_lintian_reports_no_error_or_warning(deb, root):
    lintian = need("lintian")
    # The package overrides one tag only (docs/installing.md says why); no
    # warning is hidden that way.
    overrides = [line.split() for line in (root / "usr/share/lintian/overrides/aerolpv").read_text().splitlines()
                 if line.strip() and not line.startswith("#")]
    assert overrides == [["aerolpv:", "initial-upload-closes-no-bugs"]], overrides
    # --no-cfg: no user or site configuration; every tag shown (info, pedantic, experimental).
    out = subprocess.run([lintian, "--no-cfg", "--display-info", "--pedantic", "--display-experimental",
                          "--tag-display-limit", "0", str(deb)], capture_output=True, text=True)
    tags = []
    for line in out.stdout.splitlines():
        m = re.match(r"^([EWIPXO]): aerolpv( \w+)?: (\S+)", line)
        assert m or line.startswith("N:") or not line.strip(), line
        if m:
            tags.append((m.group(1), m.group(3), line))
    # (As root, lintian says so on stderr; nothing else may be there.)
    stderr = [line for line in out.stderr.splitlines()
              if line.strip() and line.strip() != "running with root privileges is not recommended!"]
    assert out.returncode in (0, 1) and stderr == [], out.stderr
    bad = [line for level, _, line in tags if level in ("E", "W")]
    assert bad == [], "lintian errors/warnings:\n" + "\n".join(bad)
    # What remains is exactly what docs/installing.md lists and explains.
    documented = set(re.findall(r"^\| `([a-z0-9-]+)` \| (?:info|pedantic|experimental|classification) \|",
                                (SOURCE_DIR / "docs" / "installing.md").read_text(), re.MULTILINE))
    assert {tag for _, tag, _ in tags} == documented, "\n".join(line for _, _, line in tags)


def test_installs_into_a_scratch_root(deb, tmp_path):
    # dpkg's own install into an empty root with its own database: every
    # file lands (dpkg -L), and the package removes cleanly.
    root = tmp_path / "root"
    for d in ("var/lib/dpkg/info", "var/lib/dpkg/updates", "var/lib/dpkg/triggers"):
        (root / d).mkdir(parents=True)
    (root / "var" / "lib" / "dpkg" / "status").write_text("")
    dpkg = ["dpkg", f"--root={root}", "--log=/dev/null", "--force-not-root", "--force-depends",
            "--force-script-chrootless"]
    run([*dpkg, "--install", deb])
    status = run(["dpkg-query", f"--admindir={root}/var/lib/dpkg", "-W", "-f", "${Status} ${Version}", "aerolpv"])
    assert status.stdout == f"install ok installed {DEB_VERSION}"
    files = set(run(["dpkg-query", f"--admindir={root}/var/lib/dpkg", "-L", "aerolpv"]).stdout.split())
    for p in (f"/usr/lib/{MULTIARCH}/libaerolpv.a", "/usr/share/man/man1/aerolpv.1.gz",
              "/usr/share/bash-completion/completions/aerolpv", "/usr/share/doc/aerolpv/copyright"):
        assert p in files and (root / p.lstrip("/")).is_file(), p
    assert os.access(root / "usr" / "bin" / "aerolpv", os.X_OK)
    run([*dpkg, "--remove", "aerolpv"])
    assert not (root / "usr" / "bin" / "aerolpv").exists()


def clean_env(**extra):
    env = {k: v for k, v in os.environ.items() if k not in ("AEROLPV_DATA_DIR", "PYTHONPATH")}
    env.update(extra)
    return env


def test_unpacked_cli_runs_with_its_own_data(root):
    aerolpv = root / "usr" / "bin" / "aerolpv"
    assert run([aerolpv, "--version"], env=clean_env()).stdout.strip() == f"aerolpv {VERSION}"
    # Mark the unpacked data with a lighter aircraft: only a trim on this copy
    # of the data needs the stabilizer setting it gives.
    data_dir = root / "usr" / "share" / "aerolpv" / "data"
    aircraft = data_dir / "b747" / "aircraft.json"
    original = aircraft.read_text()
    data = json.loads(original)
    data["mass"]["weight_lb"] = 600000.0
    aircraft.write_text(json.dumps(data))

    def stabilizer_deg(*args):
        trim = json.loads(run([aerolpv, "trim", *PAPER_POINT_ARGS, "--json", *args], env=clean_env()).stdout)
        assert trim["converged"] is True, trim
        return trim["stabilizer_deg"]

    try:
        found = stabilizer_deg()
        assert found == stabilizer_deg("--data-dir", data_dir)
        assert abs(found - stabilizer_deg("--data-dir", SOURCE_DIR / "data")) > 0.1
    finally:
        aircraft.write_text(original)


def test_unpacked_python_package(root):
    code = ("import aerolpv, json; tr = aerolpv.trim_level_flight(aerolpv.load_b747(), 2.29, 203, 7000); "
            "print(json.dumps([aerolpv.__version__, aerolpv.__file__, tr.acceptable]))")
    env = clean_env(PYTHONPATH=str(root / PY.rsplit("/", 1)[0]),
                    AEROLPV_DATA_DIR=str(root / "usr" / "share" / "aerolpv" / "data"), MPLBACKEND="Agg")
    version, path, acceptable = json.loads(run(["/usr/bin/python3", "-c", code], env=env, cwd=root).stdout)
    assert version == VERSION and path.startswith(str(root / PY)) and acceptable is True


def test_unpacked_cli_plots_with_the_unpacked_package(root, tmp_path):
    # `trim-map --plot` runs `python3 -m aerolpv.plot trim-map`, which imports the package it finds.
    env = clean_env(PYTHONPATH=str(root / PY.rsplit("/", 1)[0]), MPLBACKEND="Agg")
    assert "trim-map" in run(["/usr/bin/python3", "-m", "aerolpv.plot", "--help"], env=env, cwd=tmp_path).stdout
    run([root / "usr" / "bin" / "aerolpv", "trim-map", "--alpha", "2:3:1", "--speed", "200:210:10",
         "--altitude", "7000", "--out", "map.csv", "--plot", "map.png", "--no-progress"], env=env, cwd=tmp_path)
    assert (tmp_path / "map.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_unpacked_docs(root):
    doc = root / "usr" / "share" / "doc" / "aerolpv"
    # The Debian changelog parses and its top entry is this package's version.
    parsed = run(["dpkg-parsechangelog", "-l", doc / "changelog.Debian.gz", "-S", "Version"]).stdout.strip()
    assert parsed == DEB_VERSION
    assert gzip.decompress((doc / "changelog.gz").read_bytes()).decode() == (SOURCE_DIR / "CHANGELOG.md").read_text()
    for name in ("changelog.Debian.gz", "changelog.gz"):
        header = (doc / name).read_bytes()[:10]
        # gzip -9n: no time stamp (bytes 4-7), maximum compression (byte 8 = 2), no file name (flag bit 3).
        assert header[4:8] == b"\0\0\0\0" and header[8] == 2 and not header[3] & 0x08, (name, header)
    copyright_text = (doc / "copyright").read_text()
    assert copyright_text.startswith("Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/\n")
    assert "\nFiles: *\n" in copyright_text and "\nLicense: Apache-2.0\n" in copyright_text
    assert "/usr/share/common-licenses/Apache-2.0" in copyright_text


def test_unpacked_man_pages(root):
    man = need("man")
    page = root / "usr" / "share" / "man" / "man1" / "aerolpv.1.gz"
    text = gzip.decompress(page.read_bytes()).decode()
    assert text.startswith(".\\\"") or text.startswith(".TH"), text[:80]
    assert re.search(r'^\.TH AEROLPV "1" ', text, re.MULTILINE), text[:300]
    for s in subcommands():
        assert f"aerolpv-{s}" in text, s  # SEE ALSO
    rendered = run([man, "-l", "-Tutf8", page], env={**os.environ, "MANWIDTH": "80", "LC_ALL": "C.UTF-8"}).stdout
    rendered = re.sub(r".\x08", "", rendered)  # overstrike bold and underline
    assert "SYNOPSIS" in rendered and "trim-map" in rendered
    # A subcommand's page: its own flags, from `aerolpv trim --help`.
    trim = gzip.decompress((page.parent / "aerolpv-trim.1.gz").read_bytes()).decode()
    assert re.search(r'^\.TH AEROLPV-TRIM "1" ', trim, re.MULTILINE), trim[:300]
    assert re.search(r"^aerolpv\\-trim \\- Trim the aircraft", trim, re.MULTILINE), trim[:300]
    assert "\\fB\\-\\-alpha\\fR FLOAT" in trim


def complete(root, line, tmp_path):
    """COMPREPLY for the command line `line` (cursor at its end), with the
    completion that bash-completion's own loader finds in the unpacked
    usr/share/bash-completion/completions (it searches $XDG_DATA_DIRS)."""
    words = line.split(" ")
    script = ("source /usr/share/bash-completion/bash_completion\n"
              "__load_completion aerolpv || exit 3\n"
              "complete -p aerolpv\n"
              f"COMP_WORDS=({' '.join(repr(w) for w in words)}); COMP_CWORD={len(words) - 1}\n"
              "_aerolpv\necho ${#COMPREPLY[@]}\nprintf '%s\\n' \"${COMPREPLY[@]}\"\n")
    env = {"PATH": f"{root / 'usr' / 'bin'}:/usr/bin:/bin", "HOME": str(tmp_path),
           "XDG_DATA_DIRS": str(root / "usr" / "share")}
    out = run(["bash", "--norc", "--noprofile", "-c", script], env=env, cwd=tmp_path).stdout.splitlines()
    assert out[0] == "complete -F _aerolpv aerolpv", out
    count = int(out[1])
    return out[2:2 + count]


def test_unpacked_bash_completion(root, tmp_path):
    if not os.path.isfile("/usr/share/bash-completion/bash_completion"):
        if os.environ.get("CI"):
            pytest.fail("bash-completion is not installed (CI): scripts/setup.sh installs it")
        pytest.skip("bash-completion is not installed")
    subs = subcommands()
    assert sorted(complete(root, "aerolpv ", tmp_path)) == sorted(subs + ["--help", "--version", "-h"])
    assert sorted(complete(root, "aerolpv trim-", tmp_path)) == ["trim-map"]
    # A subcommand's flags, from its own --help.
    flags = complete(root, "aerolpv trim --alp", tmp_path)
    assert flags == ["--alpha"], flags
    assert complete(root, "aerolpv trim --aero ", tmp_path) == ["reduced", "complete"]
    assert "--json" in complete(root, "aerolpv linearize --", tmp_path)
    # After a flag that takes a number: nothing; after one that takes a path: file names.
    assert complete(root, "aerolpv trim --alpha ", tmp_path) == []
    (tmp_path / "some_aircraft_dir").mkdir()
    assert complete(root, "aerolpv trim --data-dir some_air", tmp_path) == ["some_aircraft_dir"]
    (tmp_path / "with space").mkdir()  # one candidate, not split at the blank
    assert complete(root, "aerolpv trim --data-dir with", tmp_path) == ["with space"]


def test_unpacked_binaries_are_stripped_without_rpath(root):
    readelf = need("readelf")
    so = sorted((root / PY).glob("_core*.so"))
    assert len(so) == 1
    for binary in (root / "usr" / "bin" / "aerolpv", so[0]):
        sections = run([readelf, "-S", "-W", binary]).stdout
        assert ".symtab" not in sections and ".debug_info" not in sections, binary
        dynamic = run([readelf, "-d", "-W", binary]).stdout
        assert "(RPATH)" not in dynamic and "(RUNPATH)" not in dynamic, binary
