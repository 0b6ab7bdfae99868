"""Render the Cornell box, white-balance its diffuse pass with numpy, write the comp.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/regrade.py [OUT_DIR]

docs/python.md shows this script; the test python_example_regrade runs it.
"""
import sys
from pathlib import Path

import numpy as np

import passforge

examples = Path(__file__).resolve().parent.parent
out = Path(sys.argv[1] if len(sys.argv) > 1 else "regrade-out")
out.mkdir(parents=True, exist_ok=True)

# 1. Render a small Cornell box to an EXR; the passes come back as H x W x C float32 arrays.
render = passforge.render(examples / "cornell.json", output=out / "cornell.exr",
                          resolution=(64, 64), samples=2,
                          progress=lambda done, total: print(f"\rrender {100 * done // total:3d}%", end=""))
print()
passes = render["passes"]

# 2. Regrade the diffuse pass in numpy: per-channel gains that make its mean neutral grey.
mean = passes["diffuse"].reshape(-1, 3).mean(axis=0)
gain = mean.mean() / mean
print("diffuse gain R,G,B:", np.round(gain, 3))

# 3. Write the comp: the file's own recipe (the sum of its lighting passes) with that gain on
#    diffuse, as an EXR and as a PNG through the OCIO view.
report = passforge.comp(out / "cornell.exr", out / "regraded.exr", gains={"diffuse": gain})
passforge.comp(out / "cornell.exr", out / "regraded.png", gains={"diffuse": gain})
print(f"wrote {report['output']} ({report['width']}x{report['height']}, "
      f"{','.join(report['channels'])}) with {report['recipeOrigin']}")

# 4. The comp is the numpy regrade of the lighting sum.
lighting = [layer["name"] for layer in render["layers"] if layer["class"] == "lighting"]
expected = sum(passes[name] * (gain if name == "diffuse" else 1) for name in lighting)
comp = passforge.read(out / "regraded.exr")["passes"]["beauty"][..., :3]
assert np.allclose(comp, expected, rtol=1e-5, atol=1e-6), abs(comp - expected).max()
print("comp == numpy regrade: ok")
