"""The Python module passforge (docs/python.md) against the CLI and the pass invariants.

Run by CTest (python_api) under /usr/bin/python3 with PYTHONPATH at the built module and
PASSFORGE_BIN at the passforge binary.
"""

import json
import os
import subprocess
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
