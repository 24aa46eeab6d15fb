"""Portability of the FMU binaries (issue 15): they must load on the machines that
system-simulation tools run on, so they are linked against the glibc 2.17 baseline
of manylinux2014 (RHEL 7/8, Ubuntu 18.04 and later) and need no library beyond the C
runtime's. A binary linked against the build machine's glibc needs its version
(GLIBC_2.35 through ``hypot`` here) and fails to load on older ones.

The dynamic section and the version-needs section are read with a small ELF reader
(no objdump needed): DT_NEEDED names the libraries, ``.gnu.version_r`` (SHT_GNU_verneed)
the symbol versions required from each.
"""

from __future__ import annotations

import struct
import zipfile

import pytest

from conftest import fmu_dir

BASELINE = (2, 17)
ALLOWED_LIBRARIES = {"libc.so.6", "libm.so.6", "libgcc_s.so.1", "ld-linux-x86-64.so.2", "libpthread.so.0", "libdl.so.2"}
SHT_DYNAMIC = 6
SHT_GNU_VERNEED = 0x6FFFFFFE
DT_NEEDED = 1


def dynamic_needs(elf: bytes) -> tuple[set[str], dict[str, set[str]]]:
    """The libraries a 64-bit little-endian ELF file needs, and the versions it needs
    from each: ({library}, {library: {version}})."""
    assert elf[:4] == b"\x7fELF" and elf[4] == 2 and elf[5] == 1, "a 64-bit little-endian ELF file"
    (shoff,) = struct.unpack_from("<Q", elf, 0x28)
    shentsize, shnum = struct.unpack_from("<HH", elf, 0x3A)
    sections = [struct.unpack_from("<IIQQQQIIQQ", elf, shoff + i * shentsize) for i in range(shnum)]

    def string(section: int, offset: int) -> str:
        start = sections[section][4] + offset
        return elf[start : elf.index(b"\0", start)].decode()

    libraries: set[str] = set()
    versions: dict[str, set[str]] = {}
    for _name, kind, _flags, _addr, offset, size, link, _info, _align, entsize in sections:
        if kind == SHT_DYNAMIC:
            for at in range(offset, offset + size, entsize):
                tag, value = struct.unpack_from("<qQ", elf, at)
                if tag == DT_NEEDED:
                    libraries.add(string(link, value))
        elif kind == SHT_GNU_VERNEED:
            at = offset
            while True:
                _version, count, file, aux, following = struct.unpack_from("<HHIII", elf, at)
                library = string(link, file)
                entry = at + aux
                for _ in range(count):
                    _hash, _vflags, _other, name, next_aux = struct.unpack_from("<IHHII", elf, entry)
                    versions.setdefault(library, set()).add(string(link, name))
                    entry += next_aux
                if following == 0:
                    break
                at += following
    return libraries, versions


def glibc_version(tag: str) -> tuple[int, ...] | None:
    return tuple(int(p) for p in tag.removeprefix("GLIBC_").split(".")) if tag.startswith("GLIBC_2") else None


FMUS = ["Wheelset", "PantographCatenary", "RailVehicle"]


@pytest.mark.parametrize("model", FMUS)
def test_binary_needs_at_most_glibc_2_17_and_only_the_c_runtime(model):
    with zipfile.ZipFile(fmu_dir() / f"{model}.fmu") as z:
        binaries = [n for n in z.namelist() if n.startswith("binaries/linux64/") and n.endswith(".so")]
        assert binaries, "the FMU has no linux64 binary"
        elf = z.read(binaries[0])
    libraries, versions = dynamic_needs(elf)
    assert libraries - ALLOWED_LIBRARIES == set(), f"libraries beyond the C runtime: {sorted(libraries - ALLOWED_LIBRARIES)}"
    tags = set().union(*versions.values())
    # The reader read something: every x86-64 binary that uses libc needs its base version.
    assert "GLIBC_2.2.5" in tags, sorted(tags)
    newest = max(v for v in map(glibc_version, tags) if v is not None)
    assert newest <= BASELINE, f"{binaries[0]} needs GLIBC_{'.'.join(map(str, newest))}, above the 2.17 baseline: {sorted(t for t in tags if (glibc_version(t) or ()) > BASELINE)}"
