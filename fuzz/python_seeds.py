#!/usr/bin/env python3
"""Writes fuzz/corpus/python/seed-*: inputs of fuzz_python (fuzz/python_fuzz.cpp) spelled in
its byte language, one or two per function and kind of object, the issue's cases (#31)
among them. Run from anywhere: python3 fuzz/python_seeds.py (seed_corpora.py runs it)."""
import glob, os, struct

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
d = os.path.join(root, "fuzz", "corpus", "python")
os.makedirs(d, exist_ok=True)
for f in glob.glob(os.path.join(d, "seed-*")):
    os.remove(f)

# python_fuzz.cpp's ObjectMaker: a kind byte (mod 24), then that kind's bytes.
WORDS = ["", "64x48", "0x10", "1.5x2", "options.samples", "options.width", "diffuse", "key",
         "beauty", "=", "a=b", "/nonexistent", "/dev/zero", "sRGB", "ACES", "nan", "-1", "1e999",
         "\u00e9", "diffuse (right)"]
none = bytes([0])
true = bytes([0x81])
def small(v): return bytes([2, v & 0xFF])
def int64(v): return bytes([3]) + struct.pack(">q", v)
def big(shift60, add): return bytes([4, shift60, add & 0xFF])
def double(v): return bytes([5]) + struct.pack(">d", v)
def special(i): return bytes([6, i])  # nan, inf, -inf, -0.0, 1e308, 5e-324, 2.5, 0.5
def text(raw, mode=0): return bytes([7 + 24 * mode, len(raw)]) + raw  # 0 surrogateescape, 1 replace, 2 surrogatepass, 3 latin-1
def raw_bytes(raw): return bytes([8, len(raw)]) + raw
def tuple_(*items): return bytes([9, len(items)]) + b"".join(items)
def list_(*items): return bytes([10, len(items)]) + b"".join(items)
def dict_words(*pairs): return bytes([11, len(pairs)]) + b"".join(bytes([w]) + v for w, v in pairs)
def dict_odd(*pairs):  # keys: 0 a word, 1 an int8, 2 None, 3 (word, 1), 4 nan
    return bytes([12, len(pairs)]) + b"".join(
        bytes([k] + ([w] if k in (0, 1, 3) else [])) + v for k, w, v in pairs)
def array(kind, shape, fill=b""): return bytes([13, len(shape)]) + bytes(shape) + bytes([kind, len(fill)]) + fill
def scalar(kind, value): return bytes([14, kind, value])
def path(w): return bytes([15, 0, w])
def path_of(obj): return bytes([15, 2]) + obj
raises = bytes([16])
def recursive(k): return bytes([17, k])
def deep(levels40, as_dict): return bytes([18, levels40, as_dict])
def a_set(w): return bytes([19, 0, w])
def index(obj): return bytes([20]) + obj
callable_ = bytes([21])
def word(i): return bytes([23, i])

DEFAULT, MAKE = b"\x00", b"\x01"
def call(function, *args):
    """`function` (0 render, 1 read, 2 info, 3 comp, 4 diff, 5 progress) with each argument
    made (bytes) or left at its default (None)."""
    return bytes([function]) + b"".join(DEFAULT if a is None else MAKE + a for a in args)

def render(**kw):
    order = ["scene", "output", "preview", "samples", "resolution", "threads", "frame", "region",
             "set", "base_dir"]
    return call(0, *[kw.get(k) for k in order])

def comp(**kw):
    order = ["input", "output", "recipe", "gains", "display", "view", "ocio", "bits", "threads",
             "force"]
    return call(3, *[kw.get(k) for k in order])

seeds = {
    "render-threads-100000": render(threads=int64(100000)),
    "render-resolution-floats": render(resolution=tuple_(double(1.5), double(2.5))),
    "render-resolution-2-64": render(resolution=tuple_(big(1, 0), small(2))),  # 2**60
    "render-resolution-text": render(resolution=word(1)),
    "render-resolution-array": render(resolution=array(6, [2], b"\x08")),
    "render-samples-bool": render(samples=true),
    "render-samples-huge": render(samples=big(255, 1)),
    "render-frame-numpy": render(frame=scalar(2, 7)),
    "render-region-nan": render(region=list_(special(0), small(0), small(4), small(4))),
    "render-region-index": render(region=list_(index(small(1)), index(raises), small(4), small(4))),
    "render-set-word-keys": render(set=dict_words((4, small(2)), (9, none), (10, special(1)))),
    "render-set-odd-keys": render(set=dict_odd((1, 3, small(1)), (3, 0, none), (4, 0, true))),
    "render-set-recursive": render(set=dict_words((4, recursive(1)))),
    "render-set-deep": render(set=dict_words((4, deep(250, 0)))),
    "render-scene-dict": render(scene=dict_words((4, array(11, [2, 2])))),
    "render-scene-deep-dict": render(scene=deep(100, 1)),
    "render-scene-surrogates": render(scene=text(b"\xed\xa0\x80/x.json", 0)),
    "render-scene-latin1": render(scene=text(b"caf\xe9.json", 3)),
    "render-scene-nul": render(scene=raw_bytes(b"a\x00b")),
    "render-scene-pathlike-int": render(scene=path_of(small(3))),
    "render-scene-pathlike-raises": render(scene=path_of(raises)),
    "render-output-path": render(output=path(11), preview=a_set(3)),
    "render-base-dir-bytearray": render(base_dir=bytes([22, 3]) + b"abc"),
    "read-layers-text": call(1, word(6), word(6)),
    "read-layers-list": call(1, None, list_(word(6), text(b"\xff", 2), small(1))),
    "read-path-array": call(1, array(13, [3])),
    "info-callable": call(2, callable_),
    "info-big": call(2, big(80, 0)),
    "comp-gains-x": comp(gains=dict_words((6, word(0)))),
    "comp-gains-triple": comp(gains=dict_words((6, tuple_(double(1), double(0.9), double(0.8))))),
    "comp-gains-array": comp(gains=dict_words((6, array(0, [3], b"\x02")), (7, array(9, [3])))),
    "comp-gains-scalars": comp(gains=dict_words((6, scalar(0, 3)), (7, scalar(5, 1)), (8, scalar(4, 1)))),
    "comp-gains-0d": comp(gains=dict_words((6, array(1, []),), (7, array(11, [])))),
    "comp-gains-raises": comp(gains=dict_words((6, raises), (7, list_(raises, raises, raises)))),
    "comp-display-surrogate": comp(display=text(b"\xed\xb2\x80", 2), view=word(18)),
    "comp-bits-float": comp(bits=double(8.0), threads=scalar(3, 4), force=scalar(4, 1)),
    "comp-recipe-dict": comp(recipe=dict_words((4, list_(special(4), special(5))))),
    "diff-thresholds-dict": call(4, None, None, dict_words((15, special(0))), true),
    "diff-thresholds-set": call(4, path(11), path(12), a_set(1), small(1)),
    "progress-callable": call(5, callable_),
    "progress-int": call(5, small(5)),
}
for name, data in seeds.items():
    with open(os.path.join(d, "seed-" + name), "wb") as f:
        f.write(data)
print("python", len(seeds))
