#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets into fuzz/corpus/<target>/seed-*, from
tests/, examples/, config/, docs/ and small EXRs made with oiiotool (and a passforge render
when PASSFORGE names the binary). Reproducers of findings live beside them as crash-* and
are never touched here. Run from the repository root: python3 fuzz/seed_corpora.py"""
import glob, json, os, re, shutil, subprocess, sys, tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
corpus = os.path.join(root, "fuzz", "corpus")


def reset(target):
    d = os.path.join(corpus, target)
    os.makedirs(d, exist_ok=True)
    for f in glob.glob(os.path.join(d, "seed-*")):
        os.remove(f)
    return d


def put(d, name, data):
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(d, "seed-" + name), "wb") as f:
        f.write(data)


def json_blocks(doc):
    text = open(os.path.join(root, doc)).read()
    return re.findall(r"```json\n(.*?)```", text, re.S)


# Scenes: the first line is a --set override ("" = none), the rest the scene.
d = reset("scene")
overrides = ["", "options.width=8", "options.samples=1", "camera.fov=45",
             "options.width=[[[[1]]]]", "shaders.0.params.diffuse=[1,0,0]", "lights=[]",
             "options=null", "x.y.z=1", "=1", "options..width=3"]
scenes = sorted(glob.glob(os.path.join(root, "examples", "*.json"))) + \
    sorted(glob.glob(os.path.join(root, "tests", "bad_scenes", "*.json")))
for i, path in enumerate(scenes):
    text = open(path).read()
    put(d, os.path.basename(path), "\n" + text)
    put(d, "set%d-" % i + os.path.basename(path), overrides[i % len(overrides)] + "\n" + text)
for i, block in enumerate(json_blocks("docs/scene-format.md")):
    put(d, "doc%d.json" % i, "\n" + block)

# OBJ (+ MTL after a "#MTL" line).
d = reset("obj")
for path in sorted(glob.glob(os.path.join(root, "..", "shared", "scenes", "cornell", "*.obj"))):
    mtl = os.path.splitext(path)[0] + ".mtl"
    obj = open(path).read()
    obj = re.sub(r"^mtllib .*$", "mtllib fuzz.mtl", obj, flags=re.M)
    put(d, os.path.basename(path), obj + ("\n#MTL\n" + open(mtl).read() if os.path.exists(mtl) else ""))
tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
small = {
    "triangle.obj": tri + "f 1 2 3\n",
    "quad-uv-normal.obj": tri + "v 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\nvn 0 0 1\nf 1/1/1 2/2/1 4/4/1 3/3/1\n",
    "negative-indices.obj": tri + "f -3 -2 -1\n",
    "groups-materials.obj": "mtllib fuzz.mtl\no a\ng b\nusemtl red\n" + tri + "f 1 2 3\ns 1\n#MTL\nnewmtl red\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 10\nmap_Kd tex.png\n",
    "uv-index-out-of-range.obj": tri + "vt 0 0\nf 1/1 2/1 3/99999999\n",
    "normal-off-by-one.obj": tri + "vn 0 0 1\nf 1//1 2//1 3//2\n",
    "uv-index-int-max.obj": tri + "vt 0 0\nf 1/1 2/1 3/2147483647\n",
    "mtllib-dev-zero.obj": "mtllib /dev/zero\n" + tri + "f 1 2 3\n",
    "lines-points.obj": tri + "l 1 2\np 3\nf 1 2 3\n",
}
for name, text in small.items():
    put(d, name, text)

# Recipes.
d = reset("recipe")
for i, block in enumerate(json_blocks("docs/compositing.md")):
    put(d, "doc%d.json" % i, block)
put(d, "empty-ops.json", '{"operations": []}')
put(d, "number-overflow.json", '{"operations": [{"op": "gain", "in": "diffuse", "gain": 1e999}]}')

# Thresholds.
d = reset("thresholds")
for path in [os.path.join(root, "config", "diff-thresholds.json"),
             os.path.join(root, "tests", "regression", "thresholds.json")]:
    put(d, os.path.basename(path), open(path).read())
for i, block in enumerate(json_blocks("docs/diff.md")):
    put(d, "doc%d.json" % i, block)
put(d, "number-overflow.json", '{"classes": {"lighting": {"fail": 1e999}}}')

# EXRs: every compression, scanline and tiled, mip-mapped, multi-part, half/float/uint.
d = reset("exr")
tmp = tempfile.mkdtemp()
oiiotool = shutil.which("oiiotool")
if oiiotool:
    def tool(name, *args):
        out = os.path.join(tmp, name)
        subprocess.run([oiiotool, *args, "-o", out], check=True)
        put(d, name, open(out, "rb").read())
    base = ["--pattern", "fill:topleft=0,0,0:topright=1,0,0:bottomleft=0,1,0:bottomright=1,1,1", "9x7", "4"]
    for comp in ["none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"]:
        tool("scan-%s-half.exr" % comp, *base, "-d", "half", "--compression", comp)
    tool("scan-zip-float.exr", *base, "-d", "float", "--compression", "zip")
    tool("scan-zips-uint.exr", *base, "-d", "uint32", "--compression", "zips")
    tool("tiled-zip.exr", *base, "-d", "half", "--tile", "4", "4", "--compression", "zip")
    tool("tiled-none-float.exr", *base, "-d", "float", "--tile", "4", "4", "--compression", "none")
    tool("layers.exr", *base, "--chnames", "diffuse.R,diffuse.G,diffuse.B,Z", "-d", "half",
         "--compression", "zip")
    tool("window-negative.exr", *base, "--origin", "-3-2", "-d", "half", "--compression", "zips")
    tool("multipart.exr", "--create", "5x3", "3", "--create", "5x3", "2", "--siappend",
         "-d", "half", "--compression", "zip")
passforge = os.environ.get("PASSFORGE")
if passforge:
    out = os.path.join(tmp, "render.exr")
    subprocess.run([passforge, "render", os.path.join(root, "examples", "cornell.json"),
                    "--resolution", "6x5", "--samples", "1", "--quiet", "--preview", "none",
                    "-o", out], check=True)
    put(d, "passforge-render.exr", open(out, "rb").read())
shutil.rmtree(tmp)
# glTF: small files built here (JSON with a data: URI buffer, and GLB), hostile variants,
# and Blender's export of the Cornell box when tests/gltf has made one.
import base64, struct
d = reset("gltf")
def gltf_doc(positions, indices, extra=None):
    pos = struct.pack("<%df" % len(positions), *positions)
    idx = struct.pack("<%dH" % len(indices), *indices)
    pad = b"\0" * (-len(pos) % 4)
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
           "nodes": [{"name": "root", "translation": [1, 2, 3], "children": [1]},
                     {"name": "child", "mesh": 0, "rotation": [0, 0.7071068, 0, 0.7071068]}],
           "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1,
                                                      "material": 0}]}],
           "materials": [{"name": "m", "pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.25, 1]}}],
           "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos)},
                           {"buffer": 0, "byteOffset": len(pos) + len(pad), "byteLength": len(idx)}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(positions) // 3,
                          "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                         {"bufferView": 1, "componentType": 5123, "count": len(indices),
                          "type": "SCALAR"}]}
    doc.update(extra or {})
    return doc, pos + pad + idx
def as_gltf(doc, data):
    doc = dict(doc, buffers=[{"byteLength": len(data), "uri": "data:application/octet-stream;base64,"
                              + base64.b64encode(data).decode()}])
    return json.dumps(doc)
def as_glb(doc, data):
    data += b"\0" * (-len(data) % 4)
    text = json.dumps(dict(doc, buffers=[{"byteLength": len(data)}])).encode()
    text += b" " * (-len(text) % 4)
    return (b"glTF" + struct.pack("<II", 2, 12 + 8 + len(text) + 8 + len(data)) +
            struct.pack("<I", len(text)) + b"JSON" + text + struct.pack("<I", len(data)) + b"BIN\0" + data)
tri = [0, 0, 0, 1, 0, 0, 0, 1, 0]
doc, data = gltf_doc(tri, [0, 1, 2])
put(d, "triangle.gltf", as_gltf(doc, data))
put(d, "triangle.glb", as_glb(doc, data))
lights = {"extensionsUsed": ["KHR_lights_punctual"],
          "extensions": {"KHR_lights_punctual": {"lights": [{"type": "spot", "intensity": 10}]}},
          "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1}}]}
doc, data = gltf_doc(tri, [0, 1, 2], lights)
doc["nodes"].append({"camera": 0, "extensions": {"KHR_lights_punctual": {"light": 0}}})
doc["scenes"][0]["nodes"].append(2)
put(d, "camera-light.gltf", as_gltf(doc, data))
for name, edit in {
        "cycle": lambda doc: doc["nodes"][1].update(children=[0]),
        "accessor-out-of-range": lambda doc: doc["meshes"][0]["primitives"][0].update(indices=9),
        "view-past-buffer": lambda doc: doc["bufferViews"][0].update(byteLength=1 << 30),
        "index-past-vertices": lambda doc: doc["accessors"][1].update(count=3),
        "light-out-of-range": lambda doc: doc["nodes"][1].update(
            extensions={"KHR_lights_punctual": {"light": 5}}),
}.items():
    doc, data = gltf_doc(tri, [0, 1, 7] if name == "index-past-vertices" else [0, 1, 2])
    edit(doc)
    put(d, name + ".gltf", as_gltf(doc, data))
exported = os.path.join(root, "build", "test-out", "gltf-blender", "cornell.glb")
if os.path.exists(exported):
    put(d, "blender-cornell.glb", open(exported, "rb").read())

# fuzz_python's inputs are its own byte language, not files: python_seeds.py spells them.
subprocess.run([sys.executable, os.path.join(root, "fuzz", "python_seeds.py")], check=True,
               stdout=subprocess.DEVNULL)

for t in sorted(os.listdir(corpus)):
    print(t, len(os.listdir(os.path.join(corpus, t))))
