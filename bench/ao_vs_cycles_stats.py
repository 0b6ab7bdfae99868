#!/usr/bin/python3
"""Noise and agreement figures for bench/ao_vs_cycles.sh (numpy; EXR channels through oiiotool).

  ao_vs_cycles_stats.py noise A.exr B.exr CHANNEL
      Cycles' noise from two seeds: rms(a - b) / sqrt(2), over every pixel, and over the
      pixels either seed covers.
  ao_vs_cycles_stats.py rmse TEST.exr REF.exr CHANNEL
      passforge's noise: rms(test - ref) against the converged render, over every pixel.
  ao_vs_cycles_stats.py compare CYC1.exr CYC2.exr CYC_CHANNEL PF.exr PF_CHANNEL PF_CHECK_CHANNEL
      Whether the two renderers compute the same image: the means of the whole frame and of
      its four quadrants (top-left, top-right, bottom-left, bottom-right, as seen), for the
      mean of the two Cycles seeds and for passforge's converged render; the per-pixel RMS of
      their difference and the part of it the Cycles noise does not explain; the largest
      |PF_CHANNEL - PF_CHECK_CHANNEL| of passforge (occlusion.A against occlusion.R).

Each prints `key value` lines. Exit 1 on an unreadable file or mismatched sizes.
"""
import os
import subprocess
import sys
import tempfile

import numpy as np


def read_channel(path, channel):
    """One channel of an EXR as a float64 array, row 0 at the top of the image."""
    with tempfile.TemporaryDirectory() as tmp:
        fits = os.path.join(tmp, "channel.fits")
        result = subprocess.run(["oiiotool", path, "--ch", channel, "-d", "float", "-o", fits],
                                capture_output=True, text=True)
        if result.returncode != 0:
            sys.exit("ao_vs_cycles_stats: cannot read channel %s of %s: %s" %
                     (channel, path, result.stderr.strip()))
        data = open(fits, "rb").read()
    cards, offset = {}, 0
    while True:  # FITS header: 80-character cards up to END, padded to 2880 bytes
        card = data[offset:offset + 80].decode("ascii")
        offset += 80
        if card[:8].strip() == "END":
            break
        if card[8:10] == "= ":
            cards[card[:8].strip()] = card[10:].split("/")[0].strip()
        if offset >= len(data):
            sys.exit("ao_vs_cycles_stats: %s: no END card in oiiotool's FITS" % path)
    if cards.get("BITPIX") != "-32" or cards.get("NAXIS") != "2":
        sys.exit("ao_vs_cycles_stats: %s: expected a 2-D float FITS, got %s" % (path, cards))
    width, height = int(cards["NAXIS1"]), int(cards["NAXIS2"])
    offset = (offset + 2879) // 2880 * 2880
    pixels = np.frombuffer(data, dtype=">f4", count=width * height, offset=offset)
    # FITS stores the bottom row first.
    return pixels.reshape(height, width)[::-1].astype(np.float64)


def rms(a):
    return float(np.sqrt(np.mean(np.square(a))))


def same_size(a, b, what):
    if a.shape != b.shape:
        sys.exit("ao_vs_cycles_stats: %s: sizes differ, %s vs %s" % (what, a.shape, b.shape))


def quadrant_means(img):
    h, w = img.shape
    return [float(q.mean()) for q in (img[:h // 2, :w // 2], img[:h // 2, w // 2:],
                                      img[h // 2:, :w // 2], img[h // 2:, w // 2:])]


def main(argv):
    if len(argv) >= 1 and argv[0] == "noise" and len(argv) == 4:
        a, b = read_channel(argv[1], argv[3]), read_channel(argv[2], argv[3])
        same_size(a, b, "noise")
        print("noise %.6f" % (rms(a - b) / np.sqrt(2.0)))
        # The same over the pixels some surface covers (background is 0 in every render, so
        # this is the whole-frame figure / sqrt(covered); it ranks settings identically).
        covered = (a > 0) | (b > 0)
        print("covered_fraction %.6f" % float(np.mean(covered)))
        print("noise_covered %.6f" % (rms((a - b)[covered]) / np.sqrt(2.0)))
        print("mean_a %.6f" % a.mean())
        print("mean_b %.6f" % b.mean())
    elif len(argv) >= 1 and argv[0] == "rmse" and len(argv) == 4:
        test, ref = read_channel(argv[1], argv[3]), read_channel(argv[2], argv[3])
        same_size(test, ref, "rmse")
        print("rmse %.6f" % rms(test - ref))
        print("mean %.6f" % test.mean())
    elif len(argv) >= 1 and argv[0] == "compare" and len(argv) == 7:
        c1, c2 = read_channel(argv[1], argv[3]), read_channel(argv[2], argv[3])
        pf, check = read_channel(argv[4], argv[5]), read_channel(argv[4], argv[6])
        same_size(c1, c2, "compare")
        same_size(c1, pf, "compare")
        cycles = 0.5 * (c1 + c2)
        noise_of_mean_sq = np.mean(np.square(c1 - c2)) / 4.0  # variance of the seeds' mean
        diff_sq = np.mean(np.square(cycles - pf))
        print("cycles_mean %.6f" % cycles.mean())
        print("passforge_mean %.6f" % pf.mean())
        print("cycles_quadrants %s" % " ".join("%.4f" % q for q in quadrant_means(cycles)))
        print("passforge_quadrants %s" % " ".join("%.4f" % q for q in quadrant_means(pf)))
        print("max_quadrant_delta %.6f" % max(
            abs(x - y) for x, y in zip(quadrant_means(cycles), quadrant_means(pf))))
        print("rms_difference %.6f" % np.sqrt(diff_sq))
        print("rms_unexplained %.6f" % np.sqrt(max(0.0, diff_sq - noise_of_mean_sq)))
        print("passforge_check_max %.6g" % float(np.max(np.abs(pf - check))))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
