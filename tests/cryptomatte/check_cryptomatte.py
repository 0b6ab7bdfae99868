#!/usr/bin/python3
# Decodes passforge's Cryptomatte layers from the specification alone (its own
# MurmurHash3_x86_32, its own uint32_to_float32) and checks them; then checks Blender's
# matte against a coverage rendered independently.
# Channels are read bit-exact from uncompressed EXRs oiiotool writes.
#   check_cryptomatte.py decode CRYPTO.exr DEPTH
#   check_cryptomatte.py cases CRYPTO.exr OUT_DIR TYPE:NAME...
#     for each case, decoded coverage == OUT_DIR/matte-TYPE-NAME.exr's R (float tolerance)
#     and Blender's OUT_DIR/blender-TYPE-NAME.exr within 1/255 of it
import json
import os
import re
import struct
import subprocess
import sys
import tempfile

import numpy as np


def murmur3_32(data, seed=0):
    c1, c2 = 0xCC9E2D51, 0x1B873593
    mask = 0xFFFFFFFF

    def rotl(x, r):
        return ((x << r) | (x >> (32 - r))) & mask

    h = seed
    blocks = len(data) // 4
    for i in range(blocks):
        k = int.from_bytes(data[4 * i:4 * i + 4], "little")
        k = rotl((k * c1) & mask, 15) * c2 & mask
        h = (rotl(h ^ k, 13) * 5 + 0xE6546B64) & mask
    tail = data[4 * blocks:]
    k = 0
    for j, byte in enumerate(tail):
        k |= byte << (8 * j)
    if tail:
        h ^= rotl((k * c1) & mask, 15) * c2 & mask
    h ^= len(data)
    h ^= h >> 16
    h = (h * 0x85EBCA6B) & mask
    h ^= h >> 13
    h = (h * 0xC2B2AE35) & mask
    return h ^ (h >> 16)


def id_bits(name):
    """The spec's uint32_to_float32, as the float's bits."""
    h = murmur3_32(name.encode("utf-8"))
    exponent = (h >> 23) & 0xFF
    if exponent in (0, 255):
        h ^= 1 << 23
    return h


def bits_to_float(bits):
    return struct.unpack("<f", struct.pack("<I", bits))[0]


def read_channels(exr, channels, tmp):
    """The named channels as float32 arrays, bit-exact: oiiotool copies them into one
    uncompressed scanline EXR (one oiiotool start per file: each costs ~0.5 s of loading
    OpenImageIO), whose few header fields and scanlines are read here."""
    path = os.path.join(tmp, f"channels{len(os.listdir(tmp))}.exr")
    subprocess.run(["oiiotool", exr, "--ch", ",".join(channels), "-d", "float",
                    "--compression", "none", "-o", path], check=True)
    data = open(path, "rb").read()
    if data[:4] != b"\x76\x2f\x31\x01":
        raise SystemExit(f"{path}: not an EXR")
    pos, attrs = 8, {}
    while data[pos] != 0:
        name_end = data.index(b"\0", pos)
        type_end = data.index(b"\0", name_end + 1)
        size = struct.unpack_from("<i", data, type_end + 1)[0]
        attrs[data[pos:name_end].decode()] = data[type_end + 5:type_end + 5 + size]
        pos = type_end + 5 + size
    pos += 1
    if attrs["compression"] != b"\0":
        raise SystemExit(f"{path}: compressed")
    # chlist: name NUL, pixel type (2 = float), pLinear + 3 reserved bytes, x and y sampling;
    # a NUL ends it. Each scanline holds the channels in this order, one after the other.
    chlist, order = attrs["channels"], []
    at = 0
    while chlist[at] != 0:
        name_end = chlist.index(b"\0", at)
        pixel_type, _, xs, ys = struct.unpack_from("<iiii", chlist, name_end + 1)
        if pixel_type != 2 or xs != 1 or ys != 1:
            raise SystemExit(f"{path}: channel {chlist[at:name_end]} is not plain float")
        order.append(chlist[at:name_end].decode())
        at = name_end + 17
    if sorted(order) != sorted(channels):
        raise SystemExit(f"{path}: channels {order}, asked for {channels}")
    x0, y0, x1, y1 = struct.unpack("<4i", attrs["dataWindow"])
    width, height = x1 - x0 + 1, y1 - y0 + 1
    offsets = struct.unpack_from(f"<{height}Q", data, pos)
    rows = {c: [] for c in order}
    for offset in offsets:
        y, size = struct.unpack_from("<ii", data, offset)
        if size != 4 * width * len(order):
            raise SystemExit(f"{path}: line {y} is {size} bytes, not {4 * width * len(order)}")
        for k, c in enumerate(order):
            rows[c].append((y, np.frombuffer(data, dtype="<f4", count=width,
                                             offset=offset + 8 + 4 * width * k)))
    out = {}
    for c, r in rows.items():
        r.sort(key=lambda row: row[0])
        out[c] = np.stack([row[1] for row in r]).astype(np.float32)
    return out


def read_channel(exr, channel, tmp):
    return read_channels(exr, [channel], tmp)[channel]


def crypto_channels(type_name, depth):
    return [f"{type_name}{layer:02d}.{c}" for layer in range((depth + 1) // 2)
            for c in ("R", "G", "B", "A")]


def metadata(exr):
    text = subprocess.run(["oiiotool", "--info", "-v", exr], check=True, capture_output=True,
                          text=True).stdout
    out = {}
    for line in text.splitlines():
        m = re.match(r'\s*(cryptomatte/[0-9a-f]+/\w+): "(.*)"$', line)
        if m:
            out[m.group(1)] = m.group(2).replace('\\"', '"')
    return out


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def decode(exr, depth, tmp):
    md = metadata(exr)
    if not md:
        fail(f"{exr}: no cryptomatte/ metadata")
    types = ("CryptoObject", "CryptoMaterial", "CryptoAsset")
    channels = read_channels(exr, ["A"] + [c for t in types for c in crypto_channels(t, depth)],
                             tmp)
    alpha = channels["A"]
    layers = (depth + 1) // 2
    for type_name in types:
        key = f"{murmur3_32(type_name.encode()):08x}"[:7]
        base = f"cryptomatte/{key}/"
        if md.get(base + "name") != type_name:
            fail(f"{base}name is {md.get(base + 'name')!r}, not {type_name}")
        if md.get(base + "hash") != "MurmurHash3_32":
            fail(f"{base}hash is {md.get(base + 'hash')!r}")
        if md.get(base + "conversion") != "uint32_to_float32":
            fail(f"{base}conversion is {md.get(base + 'conversion')!r}")
        manifest = json.loads(md[base + "manifest"])
        for name, hexid in manifest.items():
            if hexid != f"{id_bits(name):08x}":
                fail(f"{type_name} manifest: {name} -> {hexid}, the spec gives {id_bits(name):08x}")
        known = {id_bits(n) for n in manifest}
        ids, covs = [], []
        for layer in range(layers):
            for c in ("R", "G", "B", "A"):
                v = channels[f"{type_name}{layer:02d}.{c}"]
                (ids if c in "RB" else covs).append(v)
        ids = np.stack(ids[:depth])
        covs = np.stack(covs[:depth])
        bits = ids.view(np.uint32)
        named = covs > 0
        unknown = set(np.unique(bits[named]).tolist()) - known
        if unknown:
            fail(f"{type_name}: ids not in the manifest: {sorted(hex(u) for u in unknown)}")
        if np.any(bits[~named] != 0):
            fail(f"{type_name}: an empty rank has a nonzero id")
        if np.any(covs < 0) or np.any(np.diff(covs, axis=0) > 0):
            fail(f"{type_name}: coverages are negative or not ranked descending")
        total = covs.sum(axis=0, dtype=np.float64)
        if np.any(total > 1 + 1e-6):
            fail(f"{type_name}: coverages sum to {total.max()} > 1")
        complete = covs[-1] == 0  # fewer ids than ranks: nothing was dropped
        err = np.abs(total - alpha)[complete]
        if err.size and err.max() > 1e-6:
            fail(f"{type_name}: coverage sum differs from alpha by {err.max()} where the depth suffices")
        fractional = np.count_nonzero((total > 0) & (total < 1))
        ids_per_pixel = named.sum(axis=0)
        print(f"{type_name}: {len(manifest)} names, {np.count_nonzero(named[0])} pixels named, "
              f"{np.count_nonzero(ids_per_pixel > 1)} with 2+ ids, {fractional} partly covered, "
              f"max |sum - alpha| {err.max() if err.size else 0:.3g} over {np.count_nonzero(complete)} px")


def decoded_coverage(channels, type_name, name, depth=6):
    """channels: read_channels of the Cryptomatte file, crypto_channels(type_name, depth)."""
    target = id_bits(name)
    cov = None
    for layer in range((depth + 1) // 2):
        for idc, cc in (("R", "G"), ("B", "A")):
            i = channels[f"{type_name}{layer:02d}.{idc}"].view(np.uint32)
            c = channels[f"{type_name}{layer:02d}.{cc}"]
            part = np.where(i == target, c, 0).astype(np.float64)
            cov = part if cov is None else cov + part
    return cov


def check_coverage(channels, type_name, name, truth):
    ours = decoded_coverage(channels, type_name, name)
    err = np.abs(ours - truth).max()
    print(f"{type_name} {name}: decoded coverage vs its own matte render: max error "
          f"{err:.3g}, {np.count_nonzero((truth > 0) & (truth < 1))} edge pixels, "
          f"sum {truth.sum():.4f} px")
    if truth.sum() == 0:
        fail(f"{name}: the matte render is empty")
    if err > 1e-6:
        fail(f"{name}: decoded coverage differs from the matte render by {err}")


def check_blender(theirs, truth):
    err = np.abs(theirs - truth)
    worst = np.unravel_index(np.argmax(err), err.shape)
    print(f"Blender matte vs the matte render: max error {err.max():.3g} at row,col "
          f"{tuple(int(v) for v in worst)} (Blender {theirs[worst]:.6f}, render "
          f"{truth[worst]:.6f}); matte sum {theirs.sum():.4f}, render sum {truth.sum():.4f}")
    if truth.sum() == 0:
        fail("the matte render is empty")
    if err.max() > 1 / 255:
        fail(f"Blender's matte differs from the coverage by {err.max()} > 1/255")


def main():
    mode = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        if mode == "decode":
            decode(sys.argv[2], int(sys.argv[3]), tmp)
        elif mode == "cases":
            exr, out = sys.argv[2:4]
            cases = [c.split(":", 1) for c in sys.argv[4:]]
            types = sorted({type_name for type_name, _ in cases})
            channels = read_channels(exr, [c for t in types for c in crypto_channels(t, 6)], tmp)
            for type_name, name in cases:
                truth = read_channel(os.path.join(out, f"matte-{type_name}-{name}.exr"), "R",
                                     tmp).astype(np.float64)
                check_coverage(channels, type_name, name, truth)
                theirs = read_channel(os.path.join(out, f"blender-{type_name}-{name}.exr"), "R",
                                      tmp).astype(np.float64)
                check_blender(theirs, truth)
        else:
            fail(f"unknown mode {mode}")


main()
