"""The Python module passforge (docs/python.md) against the CLI and the pass invariants.

Run by CTest (python_api) under /usr/bin/python3 with PYTHONPATH at the built module and
PASSFORGE_BIN at the passforge binary.
"""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import unittest
from pathlib import Path

import numpy as np

import passforge

ROOT = Path(__file__).resolve().parents[2]
BIN = os.environ.get("PASSFORGE_BIN", str(ROOT / "build/src/cmd/passforge"))
OUT = Path(os.environ.get("PASSFORGE_TEST_OUT") or tempfile.mkdtemp(prefix="pf-python-"))
CORNELL = str(ROOT / "examples/cornell.json")
SMALL = dict(resolution=(32, 24), samples=1)


def cli(*args):
    return subprocess.run([BIN, *map(str, args)], capture_output=True, text=True)


def cli_error(*args):
    """The message the CLI prints after 'passforge: error: ', and its exit code."""
    run = cli(*args)
    lines = [l for l in run.stderr.splitlines() if l.startswith("passforge: error: ")]
    assert len(lines) == 1, run.stderr
    return lines[0][len("passforge: error: "):], run.returncode


def scene_dict(path):
    """A scene file as a dict (the examples start with // comment lines)."""
    text = "\n".join(l for l in Path(path).read_text().splitlines() if not l.lstrip().startswith("//"))
    return json.loads(text)


class RenderTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        OUT.mkdir(parents=True, exist_ok=True)
        cls.exr = str(OUT / "cornell.exr")
        cls.result = passforge.render(CORNELL, output=cls.exr, **SMALL)
        # Twice the light: every lighting pass differs.
        cls.brighter_exr = str(OUT / "cornell-brighter.exr")
        passforge.render(CORNELL, output=cls.brighter_exr, set={"lights.ceiling.intensity": 2.0},
                         **SMALL)

    def test_passes_are_height_width_channels_float32(self):
        passes, layers = self.result["passes"], self.result["layers"]
        self.assertEqual([l["name"] for l in layers], list(passes))
        self.assertEqual(layers[0]["name"], "beauty")
        self.assertEqual(layers[0]["channels"], ["R", "G", "B", "A"])
        for layer in layers:
            array = passes[layer["name"]]
            self.assertEqual(array.dtype, np.float32)
            self.assertEqual(array.shape, (24, 32, len(layer["channels"])), layer["name"])
            self.assertEqual(len(layer["types"]), len(layer["channels"]))
        for name in ("diffuse", "indirect", "depth", "N", "P"):
            self.assertIn(name, passes)
        # As the CLI does for a still: black lighting passes asked for through "lighting".
        self.assertIn("specular", self.result["droppedBlackPasses"])
        self.assertFalse(set(self.result["droppedBlackPasses"]) & set(passes))
        self.assertEqual(self.result["dataWindow"], {"x": 0, "y": 0, "width": 32, "height": 24})
        self.assertEqual(self.result["metadata"]["passforge/samples"], 1)
        self.assertEqual(self.result["stats"]["width"], 32)
        self.assertEqual(self.result["output"], self.exr)
        self.assertIsNone(self.result["preview"])
        self.assertFalse(Path(self.exr).with_suffix(".png").exists())

    def test_lighting_passes_sum_to_beauty(self):
        passes = self.result["passes"]
        lighting = [l["name"] for l in self.result["layers"] if l["class"] == "lighting"]
        self.assertGreaterEqual(len(lighting), 2)
        total = np.zeros_like(passes["beauty"][..., :3])
        for name in lighting:  # in the registry's order, as the film adds them
            total += passes[name]
        beauty = passes["beauty"][..., :3]
        self.assertGreater(beauty.mean(), 0.01)
        np.testing.assert_allclose(total, beauty, rtol=1e-6, atol=1e-6)
        # The diffuse pass holds light: it is not all zero.
        self.assertGreater(passes["diffuse"].max(), 0.0)

    def test_read_of_the_written_exr_equals_the_render(self):
        read = passforge.read(self.exr)
        self.assertEqual(list(read["passes"]), list(self.result["passes"]))
        for layer in read["layers"]:
            name = layer["name"]
            rendered = self.result["passes"][name]
            if all(t == "half" for t in layer["types"]):
                rendered = rendered.astype(np.float16).astype(np.float32)
            self.assertEqual(read["passes"][name].shape, rendered.shape)
            np.testing.assert_array_equal(read["passes"][name], rendered, err_msg=name)
        for key, value in self.result["metadata"].items():
            self.assertEqual(read["metadata"][key], value, key)
        only = passforge.read(self.exr, layers=["diffuse"])
        self.assertEqual(list(only["passes"]), ["diffuse"])

    def test_a_dict_scene_renders_like_its_file(self):
        scene = scene_dict(CORNELL)
        result = passforge.render(scene, base_dir=ROOT / "examples", **SMALL)
        self.assertIsNone(result["output"])
        for name, array in self.result["passes"].items():
            np.testing.assert_array_equal(result["passes"][name], array, err_msg=name)

    def test_info_equals_the_cli_json(self):
        run = cli("info", "--json", self.exr)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertEqual(passforge.info(self.exr), json.loads(run.stdout))

    def test_diff_of_a_file_with_itself_passes(self):
        report = passforge.diff(self.exr, self.exr)
        self.assertEqual(report["schema"], "passforge-diff/1")
        self.assertEqual(report["status"], "pass")
        self.assertEqual(report["exitCode"], 0)
        self.assertEqual(report["summary"]["failed"], 0)
        self.assertEqual(report["summary"]["identical"], report["summary"]["layers"])

    def test_diff_of_two_renders_fails_with_the_cli_report(self):
        report = passforge.diff(self.exr, self.brighter_exr)
        self.assertEqual(report["status"], "fail")
        self.assertEqual(report["exitCode"], 2)
        failed = {l["name"] for l in report["layers"] if l["status"] == "fail"}
        self.assertIn("beauty", failed)
        self.assertIn("diffuse", failed)
        json_path = OUT / "diff.json"
        run = cli("diff", self.exr, self.brighter_exr, "--json", json_path, "--quiet")
        self.assertEqual(run.returncode, 2, run.stderr)
        self.assertEqual(report, json.loads(json_path.read_text()))

    def test_diff_thresholds_as_a_dict(self):
        report = passforge.diff(self.exr, self.brighter_exr,
                                {"layers": {"*": {"skip": True}}, "recombination": {"enabled": False}})
        self.assertEqual(report["thresholds"], "<thresholds dict>")
        self.assertEqual(report["status"], "pass")
        with self.assertRaises(passforge.InputError) as caught:
            passforge.diff(self.exr, self.exr, {"clases": {}})
        self.assertTrue(str(caught.exception).startswith("<thresholds dict>:"), caught.exception)

    def test_comp_with_the_files_recipe_rebuilds_beauty(self):
        out = str(OUT / "comp.exr")
        report = passforge.comp(self.exr, out)
        self.assertEqual((report["width"], report["height"]), (32, 24))
        self.assertEqual(report["channels"], ["R", "G", "B", "A"])
        np.testing.assert_array_equal(passforge.read(out)["passes"]["beauty"],
                                      passforge.read(self.exr)["passes"]["beauty"])
        # The CLI's report line says the same.
        cli_out = str(OUT / "comp-cli.exr")
        run = cli("comp", self.exr, "-o", cli_out)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertEqual(run.stdout.strip(),
                         f"wrote {cli_out} ({report['width']}x{report['height']}, "
                         f"{','.join(report['channels'])}) with {report['recipeOrigin']}; "
                         f"read {', '.join(report['layersRead'])}")

    def test_comp_gains(self):
        out = str(OUT / "comp-gain.exr")
        passforge.comp(self.exr, out, gains={"diffuse": 1})
        src = passforge.read(self.exr)["passes"]
        lighting = [l["name"] for l in self.result["layers"] if l["class"] == "lighting"]
        expected = sum((src[n] * (2 if n == "diffuse" else 1) for n in lighting[1:]),
                       src[lighting[0]] * (2 if lighting[0] == "diffuse" else 1))
        np.testing.assert_allclose(passforge.read(out)["passes"]["beauty"][..., :3], expected,
                                   rtol=1e-6, atol=1e-6)


class ErrorTest(unittest.TestCase):
    def assert_same_error(self, error, cli_args, kind, code):
        message, exit_code = cli_error(*cli_args)
        self.assertIsInstance(error, kind)
        self.assertIsInstance(error, passforge.Error)
        self.assertEqual(str(error), message)
        self.assertEqual(exit_code, code)

    def test_a_bad_scene_key_raises_input_error_with_its_location(self):
        bad = str(ROOT / "tests/bad_scenes/08-unknown-option.json")
        with self.assertRaises(passforge.InputError) as caught:
            passforge.render(bad)
        error = caught.exception
        self.assertIsInstance(error, ValueError)
        self.assertIn(f"{bad}:4:42", str(error))
        self.assertEqual((error.file, error.line, error.column), (bad, 4, 42))
        self.assertIn('did you mean "samples"?', error.message)
        self.assert_same_error(error, ["render", bad, "-o", OUT / "never.exr"],
                               passforge.InputError, 2)

    def test_a_bad_override_raises_like_the_cli(self):
        with self.assertRaises(passforge.InputError) as caught:
            passforge.render(CORNELL, set={"options.smaples": 2})
        self.assert_same_error(caught.exception,
                               ["render", CORNELL, "--set", "options.smaples=2", "-o",
                                OUT / "never.exr"], passforge.InputError, 2)
        with self.assertRaises(passforge.InputError) as caught:
            passforge.render(CORNELL, resolution="0x10")
        self.assert_same_error(caught.exception,
                               ["render", CORNELL, "--resolution", "0x10", "-o", OUT / "never.exr"],
                               passforge.InputError, 2)

    def test_missing_files_raise_input_error(self):
        missing = str(OUT / "no-such-scene.json")
        with self.assertRaises(passforge.InputError) as caught:
            passforge.render(missing)
        self.assertEqual(caught.exception.file, missing)
        self.assert_same_error(caught.exception, ["render", missing], passforge.InputError, 2)
        missing_exr = str(OUT / "no-such.exr")
        with self.assertRaises(passforge.InputError) as caught:
            passforge.info(missing_exr)
        self.assert_same_error(caught.exception, ["info", missing_exr], passforge.InputError, 2)
        with self.assertRaises(passforge.InputError) as caught:
            passforge.read(missing_exr)
        self.assertEqual(str(caught.exception), cli_error("info", missing_exr)[0])

    def test_an_output_folder_that_cannot_be_created_raises_input_error(self):
        # As on the command line: an output that cannot be written as asked is exit 2.
        with self.assertRaises(passforge.InputError) as caught:
            passforge.render(CORNELL, output="/etc/hostname/x.exr", resolution="8x8", samples=1)
        self.assertIn("cannot create its folder '/etc/hostname'", str(caught.exception))
        self.assert_same_error(caught.exception,
                               ["render", CORNELL, "--resolution", "8x8", "--samples", "1", "-q",
                                "-o", "/etc/hostname/x.exr"], passforge.InputError, 2)

    def test_an_unreadable_diff_input_raises_render_error(self):
        with self.assertRaises(passforge.RenderError):
            passforge.diff(str(OUT / "no-such.exr"), str(OUT / "no-such-either.exr"))


class ProgressAndGilTest(unittest.TestCase):
    def test_progress_is_called_with_increasing_values(self):
        calls = []
        passforge.render(CORNELL, progress=lambda done, total: calls.append((done, total)), **SMALL)
        self.assertGreater(len(calls), 1)
        done = [d for d, _ in calls]
        self.assertEqual(done, sorted(set(done)))
        self.assertTrue(all(total == 32 * 24 for _, total in calls))
        self.assertEqual(done[-1], 32 * 24)

    def test_an_exception_in_the_callback_is_raised_after_the_render(self):
        def fail(done, total):
            raise KeyError("stop")

        with self.assertRaises(KeyError):
            passforge.render(CORNELL, progress=fail, **SMALL)

    def test_the_gil_is_released_while_rendering(self):
        count = 0
        stop = False

        def counter():
            nonlocal count
            while not stop:
                count += 1

        thread = threading.Thread(target=counter)
        thread.start()
        try:
            time.sleep(0.02)
            t0, c0 = time.perf_counter(), count
            time.sleep(0.1)
            rate = (count - c0) / (time.perf_counter() - t0)  # counts per second, GIL free
            t0, c0 = time.perf_counter(), count
            # Long enough (> 0.1 s) to measure on a fast machine.
            passforge.render(CORNELL, resolution=(160, 120), samples=4, threads=1)
            seconds, during = time.perf_counter() - t0, count - c0
        finally:
            stop = True
            thread.join()
        # No Python runs in the calling thread while it renders, so with the GIL held the
        # counter would get at most one switch interval (5 ms) of the whole render.
        self.assertGreater(seconds, 0.1)
        self.assertGreater(during, 0.1 * rate * seconds, (during, rate, seconds))


class ArgumentTest(unittest.TestCase):
    """Every argument of every function is converted with checks (python/convert.h): a bad
    one raises passforge.InputError naming it and the form it accepts (issue #31)."""

    @classmethod
    def setUpClass(cls):
        OUT.mkdir(parents=True, exist_ok=True)
        cls.exr = str(OUT / "arguments.exr")
        passforge.render(CORNELL, output=cls.exr, resolution=(8, 6), samples=1)

    def assert_argument_error(self, call, *needles):
        with self.assertRaises(passforge.InputError) as caught:
            call()
        message = str(caught.exception)
        self.assertNotIn("Unable to cast", message)
        self.assertNotIn("PYBIND11", message)
        for needle in needles:
            self.assertIn(needle, message)
        return message

    def test_threads_past_the_cli_cap_raise_naming_the_argument(self):
        out = OUT / "threads-100000.exr"
        message = self.assert_argument_error(
            lambda: passforge.render(CORNELL, output=out, threads=100000, **SMALL), "threads")
        self.assertEqual(message, "threads must be from 0 (every core) to 1024, not 100000")
        self.assertFalse(out.exists())
        # The same rule as `passforge render --threads` (src/core/thread_count.h).
        run = cli("render", CORNELL, "--threads", "1025", "-o", OUT / "never.exr")
        self.assertEqual(run.returncode, 2, run.stderr)
        self.assertIn("1025", run.stderr)
        self.assert_argument_error(lambda: passforge.render(CORNELL, threads=-1), "threads")
        self.assert_argument_error(lambda: passforge.render(CORNELL, threads=2**64), "threads",
                                   "from 0 (every core) to 1024")
        self.assert_argument_error(
            lambda: passforge.comp(self.exr, OUT / "c.exr", threads=100000), "threads", "1024")
        self.assertFalse((OUT / "c.exr").exists())
        self.assertEqual(passforge.render(CORNELL, threads=np.int64(1), resolution=(4, 4),
                                          samples=1)["stats"]["threads"], 1)

    def test_the_issues_values_raise_with_the_accepted_form(self):
        self.assert_argument_error(lambda: passforge.render(CORNELL, resolution=(1.5, 2.5)),
                                   "resolution: expected \"WxH\" or (width, height)",
                                   "(1.5, 2.5) (tuple)")
        self.assert_argument_error(lambda: passforge.render(CORNELL, resolution=(2**64, 2)),
                                   "resolution: expected", "18446744073709551616")
        self.assert_argument_error(
            lambda: passforge.comp(self.exr, OUT / "g.exr", gains={"diffuse": "x"}),
            "gains['diffuse']: expected stops (a finite number) or linear (r, g, b) factors",
            "'x' (str)")
        self.assertFalse((OUT / "g.exr").exists())

    def test_every_argument_of_every_function_is_checked(self):
        exr, out = self.exr, OUT / "never.exr"
        cases = [
            # (call, the name in the message)
            (lambda: passforge.render(object()), "scene"),
            (lambda: passforge.render(CORNELL, output=3), "output"),
            (lambda: passforge.render(CORNELL, output=out, preview=[]), "preview"),
            (lambda: passforge.render(CORNELL, samples=1.0), "samples"),
            (lambda: passforge.render(CORNELL, samples=True), "samples"),
            (lambda: passforge.render(CORNELL, resolution=(1, 2, 3)), "resolution"),
            (lambda: passforge.render(CORNELL, resolution="\ud800"), "resolution"),
            (lambda: passforge.render(CORNELL, threads="2"), "threads"),
            (lambda: passforge.render(CORNELL, frame=2**40), "frame"),
            (lambda: passforge.render(CORNELL, region=(0, 0, 4)), "region"),
            (lambda: passforge.render(CORNELL, region=(0, 0, 4, "x")), "region"),
            (lambda: passforge.render(CORNELL, set=[("options.samples", 1)]), "set"),
            (lambda: passforge.render(CORNELL, set={1: 2}), "set key"),
            (lambda: passforge.render(CORNELL, set={"a=b": 2}), "set key"),
            (lambda: passforge.render(CORNELL, set={"options.samples": object()}),
             "set['options.samples']: cannot be written as JSON"),
            (lambda: passforge.render(CORNELL, set={"options.samples": float("nan")}),
             "set['options.samples']"),
            (lambda: passforge.render({"options": {"x": {1, 2}}}), "scene: cannot be written"),
            (lambda: passforge.render(CORNELL, base_dir=b"a\0b"), "base_dir"),
            (lambda: passforge.render(CORNELL, progress=3), "progress"),
            (lambda: passforge.read(None), "path"),
            (lambda: passforge.read(exr, layers="diffuse"), "layers"),
            (lambda: passforge.read(exr, layers=["diffuse", 3]), "layers[1]"),
            (lambda: passforge.info(""), "path"),
            (lambda: passforge.comp(1, out), "input"),
            (lambda: passforge.comp(exr, None), "output"),
            (lambda: passforge.comp(exr, out, recipe=5), "recipe"),
            (lambda: passforge.comp(exr, out, gains=[("diffuse", 1)]), "gains"),
            (lambda: passforge.comp(exr, out, gains={"diffuse": (1, 2)}), "gains['diffuse']"),
            (lambda: passforge.comp(exr, out, gains={"diffuse": float("inf")}),
             "gains['diffuse']"),
            (lambda: passforge.comp(exr, out, gains={"diffuse": 2**2000}), "gains['diffuse']"),
            (lambda: passforge.comp(exr, out, gains={b"diffuse": 1}), "gains key"),
            (lambda: passforge.comp(exr, out, display=None), "display"),
            (lambda: passforge.comp(exr, out, view=1), "view"),
            (lambda: passforge.comp(exr, out, ocio=1.5), "ocio"),
            (lambda: passforge.comp(exr, out, bits="8"), "bits"),
            (lambda: passforge.comp(exr, out, force=1), "force"),
            (lambda: passforge.comp(exr, out, progress="x"), "progress"),
            (lambda: passforge.diff([], exr), "reference"),
            (lambda: passforge.diff(exr, {}), "new"),
            (lambda: passforge.diff(exr, exr, thresholds=1), "thresholds"),
            (lambda: passforge.diff(exr, exr, thresholds={"a": [1j]}), "thresholds"),
            (lambda: passforge.diff(exr, exr, warn="yes"), "warn"),
            (lambda: passforge.diff(exr, exr, progress=1), "progress"),
        ]
        for call, name in cases:
            with self.subTest(name=name):
                message = self.assert_argument_error(call, name)
                self.assertLess(len(message), 300, message)
        self.assertFalse(out.exists())

    def test_values_numpy_and_path_likes_give_are_accepted(self):
        gain = np.array([1.0, 0.5, 0.25], dtype=np.float32)
        out = OUT / "numpy-args.exr"
        passforge.comp(Path(self.exr), out, gains={"diffuse": gain, "indirect": np.float64(1)},
                       threads=np.int64(1), force=np.bool_(False))
        self.assertTrue(out.exists())
        result = passforge.render(CORNELL, resolution=np.array([8, 6]), samples=np.int32(1),
                                  region=[0, 0, 4, 3], threads=1)
        self.assertEqual(result["dataWindow"], {"x": 0, "y": 0, "width": 4, "height": 3})
        self.assertEqual(passforge.read(os.fsencode(self.exr))["file"], self.exr)

    def test_a_file_name_that_is_not_utf8_round_trips_in_the_error(self):
        exr = os.fsencode(str(OUT)) + b"/caf\xe9.exr"  # Latin-1: not UTF-8
        with self.assertRaises(passforge.InputError) as caught:  # was a UnicodeDecodeError
            passforge.read(exr)
        self.assertIn("caf\ufffd.exr", str(caught.exception))
        scene = os.fsencode(str(OUT)) + b"/caf\xe9.json"
        with self.assertRaises(passforge.InputError) as caught:
            passforge.render(scene)
        self.assertEqual(caught.exception.file, os.fsdecode(scene))  # the same file again

    def test_a_value_shown_in_a_message_is_cut(self):
        message = self.assert_argument_error(
            lambda: passforge.render(CORNELL, threads=10**100000), "threads")
        self.assertLess(len(message), 200, message)
        deep = []
        for _ in range(100000):
            deep = [deep]
        message = self.assert_argument_error(lambda: passforge.render(CORNELL, region=deep),
                                             "region")
        self.assertLess(len(message), 200, message)
        message = self.assert_argument_error(
            lambda: passforge.render({"options": deep}), "scene: cannot be written as JSON")


class ThreadsBeforeNumpyTest(unittest.TestCase):
    def test_first_renders_from_threads_before_numpy_is_imported_do_not_hang(self):
        # Before the fix: the second thread blocked on pybind11's numpy-API static holding the
        # GIL while the first, inside that static's `import numpy`, waited for the GIL.
        script = r"""
import sys, threading
assert "numpy" not in sys.modules
import passforge
errors = []
def render():
    try:
        passforge.render(sys.argv[1], resolution=(8, 6), samples=1, threads=1)
    except BaseException as e:
        errors.append(e)
def import_numpy():
    import numpy
threads = [threading.Thread(target=render) for _ in range(3)]
threads.append(threading.Thread(target=import_numpy))
for t in threads:
    t.start()
for t in threads:
    t.join()
assert not errors, errors
print("all threads finished")
"""
        for attempt in range(3):  # the hang needed the threads to meet; give them chances
            run = subprocess.run([sys.executable, "-c", script, CORNELL], capture_output=True,
                                 text=True, timeout=60)
            self.assertEqual(run.returncode, 0, run.stderr)
            self.assertEqual(run.stdout.strip(), "all threads finished")


@unittest.skipUnless(shutil.which("oiiotool"), "oiiotool (openimageio-tools) makes the files")
class ReadManyLayersTest(unittest.TestCase):
    """read() reads the layers of a part together: near-linear in the number of layers
    (it was quadratic: 23 s for 3,000 layers)."""

    @staticmethod
    def many_layers(count):
        path = OUT / f"layers-{count}.exr"
        if not path.exists():
            OUT.mkdir(parents=True, exist_ok=True)
            # Batches of at most 1020 channels (oiiotool --create makes at most 1024), each
            # named on its own (one argument may not exceed 128 KiB), appended.
            names = [f"layer{i}.{c}" for i in range(count) for c in "RGB"]
            args = ["oiiotool"]
            for first in range(0, len(names), 1020):
                batch = names[first:first + 1020]
                args += ["--create", "4x4", str(len(batch)), "--chnames", ",".join(batch)]
                if first:
                    args.append("--chappend")
            args += ["-d", "half", "--compression", "zip", "-o", str(path)]
            subprocess.run(args, check=True, capture_output=True)
        return str(path)

    def test_10000_layers_read_in_seconds(self):
        path = self.many_layers(10000)
        start = time.perf_counter()
        read = passforge.read(path)
        seconds = time.perf_counter() - start
        self.assertEqual(len(read["passes"]), 10000)
        self.assertEqual(read["passes"]["layer9999"].shape, (4, 4, 3))
        # One read per layer took 29 s on the idle 2-core machine (0.9 s at 1,000 layers,
        # 3.4 s at 3,000); now 2.4 s there, and up to 17 s beside 8 soaking threads.
        self.assertLess(seconds, 20)
        names = [f"layer{i}" for i in range(9999, -1, -1)]
        start = time.perf_counter()
        only = passforge.read(path, layers=names)
        self.assertLess(time.perf_counter() - start, 20)
        self.assertEqual(list(only["passes"]), names)
        for name in ("layer0", "layer5000", "layer9999"):
            np.testing.assert_array_equal(only["passes"][name], read["passes"][name])


class DocTest(unittest.TestCase):
    def test_the_script_in_docs_python_md_is_examples_python_regrade_py(self):
        doc = (ROOT / "docs/python.md").read_text()
        block = doc.split("```python\n", 1)[1].split("```", 1)[0]
        script = (ROOT / "examples/python/regrade.py").read_text().splitlines()
        for line in block.splitlines():
            if line.strip():
                self.assertIn(line, script)


if __name__ == "__main__":
    unittest.main()
