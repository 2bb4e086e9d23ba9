#!/usr/bin/python3
"""Independent oracle for the planning tests: scikit-fmm's travel time (Debian
python3-scikit-fmm, installed by tools/setup.sh, for /usr/bin/python3).

Usage: skfmm_oracle.py IN OUT
IN:  "rows cols dx order" on the first line, then rows*cols values of phi (the zero contour is
     the source), then rows*cols speeds (<= 0 = obstacle, masked), row-major.
OUT: rows*cols travel times, row-major ("nan" where masked or not reached).
Exits non-zero (so the calling test fails) if scikit-fmm cannot be imported.
"""
import sys

import numpy as np
import skfmm


def main():
    src, dst = sys.argv[1], sys.argv[2]
    with open(src) as f:
        rows, cols, dx, order = f.readline().split()
        rows, cols, dx, order = int(rows), int(cols), float(dx), int(order)
        vals = np.array(f.read().split(), dtype=float)
    phi = vals[: rows * cols].reshape(rows, cols)
    speed = vals[rows * cols:].reshape(rows, cols)
    mask = speed <= 0
    phi = np.ma.MaskedArray(phi, mask)
    t = skfmm.travel_time(phi, np.where(mask, 1.0, speed), dx=dx, order=order)
    out = np.ma.filled(t.astype(float), np.nan)
    np.savetxt(dst, out.reshape(-1), fmt="%.12g")


if __name__ == "__main__":
    main()
