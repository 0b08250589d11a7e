#!/usr/bin/env python3
"""make-golden-tapes.py: writes the golden tape directory beside this script from docs/tape.md
("Byte format, version 1") alone, with Python's own CRC-32 (zlib.crc32), never from dynalist's
output: component-data.tape (two components) and edited-component-data.tape (one), the layout
a tape directory had before tapes.lock and tapes.commit existed.

tests/tape/golden_tape_test.cpp checks that dynalist encodes the same components to the same
bytes, reads these files back field for field, and that every stored CRC equals its CRC-32.
Every value is exact in binary, so the C++ test spells the same numbers.
Standard library only; run it again only if docs/tape.md's format changes (a new version).
"""
import os
import struct
import zlib

MAGIC = b"DYNALIST-TAPE"
VERSION = 1
COMPONENT_DATA, EDITED = 1, 2


def frame(payload):
    n = struct.pack("<Q", len(payload))
    return n + payload + struct.pack("<I", zlib.crc32(payload) & 0xFFFFFFFF) + n


def header(kind, count):
    return MAGIC + struct.pack("<IIQ", VERSION, kind, count)


def matrix(rows, cols, column_major):
    assert len(column_major) == rows * cols
    return struct.pack("<ii", rows, cols) + b"".join(struct.pack("<d", v) for v in column_major)


def complex_matrix(rows, cols, column_major):
    assert len(column_major) == rows * cols
    return struct.pack("<ii", rows, cols) + b"".join(
        struct.pack("<dd", z.real, z.imag) for z in column_major)


def component(name, nj, ncon, nrigs, nfree, dropped, mass, damp, stiff, phi_cols, phi,
              eigenvalues, eigenvectors, original):
    out = struct.pack("<d", name) + struct.pack("<iiiii", nj, ncon, nrigs, nfree, dropped)
    out += matrix(nj, nj, mass) + matrix(nj, nj, damp) + matrix(nj, nj, stiff)
    out += matrix(nj, phi_cols, phi)
    out += struct.pack("<Q", len(eigenvalues))
    out += b"".join(struct.pack("<dd", z.real, z.imag) for z in eigenvalues)
    out += complex_matrix(2 * nfree if eigenvalues else 0, len(eigenvalues), eigenvectors)
    out += struct.pack("<Q", len(original)) + b"".join(struct.pack("<i", m) for m in original)
    return out


# Component 1.00: the two-mass system of legacy/fig1-two-mass.deck (NJ=2, NCON=1, NFREE=1),
# with made-up modes that are exact in binary.
MASS = [10.0, 0.0, 0.0, 0.0]
DAMP = [5.0, -5.0, -5.0, 5.0]
STIFF = [1000.0, -1000.0, -1000.0, 1000.0]
PHI = [0.0, 1.0, 1.0, 0.0]  # PHI(2,1) = 1, PHI(1,2) = 1
LAMBDA = [complex(-0.25, -4.5), complex(-0.25, 4.5)]
PSI = [complex(0.5, -0.25), complex(1.0, 0.0), complex(0.5, 0.25), complex(1.0, 0.0)]

truck = component(1.0, 2, 1, 0, 1, 1, MASS, DAMP, STIFF, 2, PHI, LAMBDA, PSI, [1, 2])
# Component 2.00: a rigid mass (NRIGS=1), no free modes.
body = component(2.0, 1, 0, 1, 0, 0, [50.0], [0.0], [0.0], 1, [1.0], [], [], [])
# The edited tape keeps mode 2 of component 1.00 only.
edited = component(1.0, 2, 1, 0, 1, 1, MASS, DAMP, STIFF, 2, PHI, LAMBDA[1:], PSI[2:], [2])

here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "component-data.tape"), "wb") as f:
    f.write(frame(header(COMPONENT_DATA, 2)) + frame(truck) + frame(body))
with open(os.path.join(here, "edited-component-data.tape"), "wb") as f:
    f.write(frame(header(EDITED, 1)) + frame(edited))
