#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_depart (corpus/depart/) in the byte encoding of fuzz_input.h:
the Mars-like departure of docs/departure.md (Earth, 407 km, 28.5 deg, F/W 0.2, Isp 450 s, N = 3,
C3 = 14.0625 km^2/s^2, RLA 40, DLA 20) with and without J2, an equatorial and a retrograde
case, an unreachable DLA, and a case with windows."""
import math
import os
import struct

from make_seeds import raw, integer

HERE = os.path.dirname(os.path.abspath(__file__))
MU, RE, J2 = 3.986004418e14, 6378.137e3, 1.08262668e-3
DEG = math.pi / 180.0


def case(op, law, j2, c3, rla, dla, inc, burns, budget=100000, tol=1e-10, rmax=1000.0, extra=b''):
    r = RE + 407e3
    ve2 = 2.0 * MU / r
    data = bytes([op]) + raw(MU) + raw(r) + raw(0.2) + raw(450.0) + bytes([law])
    if op & 1:
        data += raw(j2)
    data += raw(RE) + raw(tol) + raw(rmax) + integer(budget, 100)
    data += raw(c3 / ve2) + raw(rla * DEG) + raw(dla * DEG) + raw(inc * DEG) + bytes([burns - 1])
    return data + extra


SEEDS = {
    'mars-like-j2': case(1, 0, J2, 14.0625e6, 40, 20, 28.5, 3),
    'mars-like-point-mass': case(0, 0, 0.0, 14.0625e6, 40, 20, 28.5, 3),
    'equatorial-tangent': case(1, 1, J2, 9.0e6, 123, 0, 0, 2),
    'retrograde-inertial': case(1, 2, J2, 20.0e6, 170, 60, 97, 3),
    'unreachable-dla': case(1, 0, J2, 14.0625e6, 40, 30, 28.5, 3),
    'windows': case(3, 0, J2, 14.0625e6, 40, 20, 28.5, 2, extra=raw(30 * 86400.0) + raw(0.0) + raw(1.0) + bytes([9])),
}

if __name__ == '__main__':
    out = os.path.join(HERE, 'corpus', 'depart')
    os.makedirs(out, exist_ok=True)
    for name, data in SEEDS.items():
        with open(os.path.join(out, name), 'wb') as f:
            f.write(data)
