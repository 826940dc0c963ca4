"""The Python module beside the bidacl tool: on the same frames both give the same
float32 disparities and flows, bit for bit, and the same error messages.

Run by CTest with PYTHONPATH at the built module and BIDACL_TOOL naming the tool."""
import os
import subprocess
import sys
import tempfile
import unittest
import warnings

import numpy as np

import bidacl

TOOL = os.environ.get("BIDACL_TOOL", "bidacl")


def stereo_frames(frames, height, width, disparity, seed=1):
    """A textured plane at `disparity` pixels, moving one pixel per frame: uint8 (T, H, W, 3)."""
    rng = np.random.default_rng(seed)
    texture = rng.integers(0, 256, (height, width + frames + disparity + 32, 3)).astype(np.float64)
    for axis in (0, 1):  # a 3x3 box blur, so SGBM and the flows have structure to match
        texture = (texture + np.roll(texture, 1, axis) + np.roll(texture, -1, axis)) / 3
    texture = texture.round().astype(np.uint8)
    left = np.stack([texture[:, 16 + t:16 + t + width] for t in range(frames)])
    right = np.stack([texture[:, 16 + t + disparity:16 + t + disparity + width] for t in range(frames)])
    return left, right


def write_ppm(path, rgb):
    with open(path, "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (rgb.shape[1], rgb.shape[0]))
        f.write(np.ascontiguousarray(rgb, dtype=np.uint8).tobytes())


def write_frames(directory, frames):
    os.makedirs(directory)
    for i, frame in enumerate(frames):
        write_ppm(os.path.join(directory, "%06d.ppm" % i), frame)
    return directory


def write_pfm(path, image):
    with open(path, "wb") as f:
        f.write(b"Pf\n%d %d\n-1\n" % (image.shape[1], image.shape[0]))
        f.write(np.ascontiguousarray(image[::-1], dtype="<f4").tobytes())


def read_pfm(path):
    with open(path, "rb") as f:
        assert f.readline().strip() == b"Pf"
        width, height = map(int, f.readline().split())
        scale = float(f.readline())
        data = np.frombuffer(f.read(), dtype="<f4" if scale < 0 else ">f4")
    return data.reshape(height, width)[::-1]


def read_flo(path):
    with open(path, "rb") as f:
        assert np.frombuffer(f.read(4), "<f4")[0] == 202021.25
        width, height = np.frombuffer(f.read(8), "<i4")
        return np.frombuffer(f.read(), "<f4").reshape(height, width, 2)


def run_tool(*args):
    """The tool's exit code and stderr."""
    r = subprocess.run([TOOL, *args], capture_output=True, text=True)
    return r.returncode, r.stderr


class SameAsTheTool(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def tool_run(self, left, right, *options):
        out = os.path.join(self.dir, "out")
        code, err = run_tool("run", "--left", write_frames(os.path.join(self.dir, "left"), left), "--right",
                             write_frames(os.path.join(self.dir, "right"), right), "--out", out, "--quiet",
                             "--summary", os.path.join(self.dir, "summary.json"), *options)
        self.assertEqual(code, 0, err)
        return np.stack([read_pfm(os.path.join(out, "%06d.pfm" % i)) for i in range(len(left))])

    def test_sgbm_filter_equals_the_tool(self):
        left, right = stereo_frames(5, 48, 96, disparity=6)
        seen = []
        d = bidacl.run(left, right, method="sgbm+filter", chunk=2, lookahead=1,
                       progress=lambda done, total: seen.append((done, total)))
        self.assertEqual(d.shape, (5, 48, 96))
        self.assertEqual(d.dtype, np.float32)
        self.assertEqual(seen, [(i, 5) for i in range(1, 6)])
        # The plane's disparity where SGBM can search it (right of its 16-pixel range).
        self.assertLess(abs(np.median(d[:, 8:-8, 40:-8]) - 6), 0.25)
        np.testing.assert_array_equal(d, self.tool_run(left, right, "--method", "sgbm+filter", "--chunk", "2",
                                                       "--lookahead", "1"))
        # Float frames on the uint8 scale are the same frames.
        np.testing.assert_array_equal(d, bidacl.run(left.astype(np.float32), right.astype(np.float64),
                                                    chunk=2, lookahead=1))

    def test_a_run_over_its_memory_budget_retries_as_the_tool_does(self):
        left, right = stereo_frames(4, 48, 96, disparity=6)
        with self.assertWarnsRegex(RuntimeWarning, "ran out of memory; retrying with --chunk 4 --lookahead 4"):
            d = bidacl.run(left, right, chunk=8, lookahead=8, max_memory=0.8)
        np.testing.assert_array_equal(d, self.tool_run(left, right, "--chunk", "8", "--lookahead", "8",
                                                       "--max-memory", "0.8"))
        with self.assertRaisesRegex(RuntimeError, "memory limit"), warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # the retries down to one frame
            bidacl.run(left, right, max_memory=0.1)

    def test_sgbm_confidence(self):
        left, right = stereo_frames(2, 32, 64, disparity=4)
        d, c = bidacl.run(left, right, method="sgbm", confidence=True)
        self.assertEqual(c.shape, d.shape)
        self.assertTrue(((c == 0) | (c == 1)).all())  # sgbm: its validity (left-right check)
        self.assertTrue((d[c == 0] == 0).all())  # raw SGBM leaves its invalid pixels at 0
        self.assertGreater((c == 1).mean(), 0.5)

    def test_network_method_equals_the_tool(self):
        left, right = stereo_frames(2, 64, 128, disparity=5, seed=2)
        d = bidacl.run(left, right, method="raftstereo", iters=2, deterministic_weights=True)
        self.assertEqual(d.shape, (2, 64, 128))
        self.assertTrue(np.isfinite(d).all())
        np.testing.assert_array_equal(d, self.tool_run(left, right, "--method", "raftstereo", "--iters", "2",
                                                       "--deterministic-weights"))

    def test_stabilize_equals_the_tool(self):
        left, _ = stereo_frames(3, 64, 128, disparity=5, seed=3)
        y, x = np.mgrid[0:64, 0:128]
        disparity = np.stack([5 + 0.02 * x + 0.1 * t + 0.01 * y for t in range(3)]).astype(np.float32)
        disparity[:, :4, :4] = 0  # holes, filled as the tool fills them
        s = bidacl.stabilize(left, disparity, window=3, deterministic_weights=True)
        self.assertEqual(s.shape, (3, 64, 128))
        os.makedirs(os.path.join(self.dir, "disparity"))
        for i in range(3):
            write_pfm(os.path.join(self.dir, "disparity", "%06d.pfm" % i), disparity[i])
        out = os.path.join(self.dir, "stabilized")
        code, err = run_tool("stabilize", "--left", write_frames(os.path.join(self.dir, "left"), left), "--disparity",
                             os.path.join(self.dir, "disparity"), "--out", out, "--window", "3",
                             "--deterministic-weights", "--quiet", "--summary", os.path.join(self.dir, "s.json"))
        self.assertEqual(code, 0, err)
        np.testing.assert_array_equal(s, np.stack([read_pfm(os.path.join(out, "%06d.pfm" % i)) for i in range(3)]))

    def test_flow_equals_the_tool(self):
        left, _ = stereo_frames(3, 64, 128, disparity=5, seed=4)
        forward, backward = bidacl.flow(left, method="raft", iters=2, deterministic_weights=True)
        self.assertEqual(forward.shape, (2, 64, 128, 2))
        out = os.path.join(self.dir, "flow")
        code, err = run_tool("flow", "--method", "raft", "--iters", "2", "--deterministic-weights", "--left",
                             write_frames(os.path.join(self.dir, "left"), left), "--out", out, "--quiet",
                             "--summary", os.path.join(self.dir, "s.json"))
        self.assertEqual(code, 0, err)
        for i in range(2):
            np.testing.assert_array_equal(forward[i], read_flo(os.path.join(out, "forward", "%06d.flo" % i)))
            np.testing.assert_array_equal(backward[i], read_flo(os.path.join(out, "backward", "%06d.flo" % (i + 1))))


class Errors(unittest.TestCase):
    """Bad arguments raise ValueError with the message the tool prints."""

    def test_the_tool_messages(self):
        left, right = stereo_frames(2, 32, 64, disparity=4)
        with tempfile.TemporaryDirectory() as d:
            write_frames(os.path.join(d, "l"), left)
            write_frames(os.path.join(d, "r"), right)
            cases = [
                (dict(method="nope"), ["--method", "nope"]),
                (dict(method="sgbm", iters=3), ["--method", "sgbm", "--iters", "3"]),
                (dict(method="raftstereo", chunk=4, deterministic_weights=True),
                 ["--method", "raftstereo", "--chunk", "4", "--deterministic-weights"]),
                (dict(method="raftstereo"), ["--method", "raftstereo"]),
                (dict(method="raftstereo", weights="x.pth", deterministic_weights=True),
                 ["--method", "raftstereo", "--weights", "x.pth", "--deterministic-weights"]),
                (dict(method="raftstereo", iters=0, deterministic_weights=True),
                 ["--method", "raftstereo", "--iters", "0", "--deterministic-weights"]),
                (dict(method="igevstereo", confidence=True, deterministic_weights=True),
                 ["--method", "igevstereo", "--confidence", "--deterministic-weights"]),
                (dict(method="raftstereo", window=100001, deterministic_weights=True),
                 ["--method", "raftstereo", "--window", "100001", "--deterministic-weights"]),
                (dict(method="raftstereo", non_strict=True, deterministic_weights=True),
                 ["--method", "raftstereo", "--non-strict", "--deterministic-weights"]),
            ]
            for kwargs, options in cases:
                with self.subTest(options=options):
                    with self.assertRaises(ValueError) as raised:
                        bidacl.run(left, right, **kwargs)
                    code, err = run_tool("run", "--left", os.path.join(d, "l"), "--right", os.path.join(d, "r"),
                                         "--out", os.path.join(d, "o"), "--quiet", *options)
                    self.assertNotEqual(code, 0)
                    self.assertEqual(err.strip(), "bidacl run: error: " + str(raised.exception))
            with self.assertRaises(ValueError) as raised:
                bidacl.stabilize(left, np.ones((2, 32, 64), np.float32), window=2, deterministic_weights=True)
            code, err = run_tool("stabilize", "--left", os.path.join(d, "l"), "--disparity", os.path.join(d, "l"),
                                 "--out", os.path.join(d, "o"), "--window", "2", "--deterministic-weights", "--quiet")
            self.assertNotEqual(code, 0)
            self.assertEqual(err.strip(), "bidacl stabilize: error: " + str(raised.exception))

    def test_arrays(self):
        left, right = stereo_frames(2, 32, 64, disparity=4)
        with self.assertRaisesRegex(ValueError, r"left must be \(T, H, W, 3\) RGB frames, got shape \(32, 64, 3\)"):
            bidacl.run(left[0], right)
        with self.assertRaisesRegex(ValueError, "left is .* but right is .*; they must be alike"):
            bidacl.run(left, right[:1])
        bad = left.astype(np.float32)
        bad[1, 3, 4, 0] = np.nan
        with self.assertRaisesRegex(ValueError, "left: frame 1 holds nan; images are RGB on the uint8 scale"):
            bidacl.run(bad, right)
        # One bad frame: with several, the frames' reads run in parallel and the error
        # names whichever fails first.
        negative = np.ones((2, 32, 64), np.float32)
        negative[1] = -1
        with self.assertRaisesRegex(RuntimeError, "disparity frame 1: holds negative disparities"):
            bidacl.stabilize(left, negative, window=3, deterministic_weights=True)

    def test_a_callback_that_raises_stops_the_run(self):
        left, right = stereo_frames(4, 32, 64, disparity=4)

        class Stop(Exception):
            pass

        def stop(done, total):
            raise Stop("at %d of %d" % (done, total))

        with self.assertRaisesRegex(Stop, "at 1 of 4"):
            bidacl.run(left, right, method="sgbm", progress=stop)


class Metrics(unittest.TestCase):
    def test_known_errors(self):
        left, _ = stereo_frames(3, 32, 64, disparity=4)
        truth = np.full((3, 32, 64), 4, np.float32)
        # One pixel off everywhere, alternately up and down: a flicker of 2 pixels.
        flicker = truth + np.array([1, -1, 1], np.float32)[:, None, None]
        scores = bidacl.metrics(left, flicker, truth, focal_baseline=100.0)
        self.assertEqual(set(scores), {"disp_epe_mean", "disp_epe_bad_3px", "disp_epe_bad_2px", "disp_epe_bad_1px",
                                       "disp_epe_bad_0.5px", "disp_temp_epe_mean", "disp_temp_epe_bad_3px",
                                       "disp_temp_epe_bad_2px", "disp_temp_epe_bad_1px", "disp_temp_epe_bad_0.5px",
                                       "disp_TCC", "disp_TCM", "disp_OPW", "disp_OPW_100", "disp_OPW_50",
                                       "disp_OPW_30", "disp_RTC", "disp_RTC_30"})
        self.assertAlmostEqual(scores["disp_epe_mean"], 1, places=6)
        self.assertAlmostEqual(scores["disp_epe_bad_0.5px"], 100, places=4)
        self.assertEqual(scores["disp_epe_bad_1px"], 0)  # strictly above 1 px
        self.assertAlmostEqual(scores["disp_temp_epe_mean"], 2, places=6)
        self.assertAlmostEqual(scores["disp_temp_epe_bad_1px"], 100, places=4)
        # Pixels outside `valid` do not count.
        valid = np.zeros_like(truth)
        valid[:, :, :32] = 1
        wrong_outside = flicker.copy()
        wrong_outside[:, :, 32:] += 10
        masked = bidacl.metrics(left, wrong_outside, truth, focal_baseline=100.0, valid=valid)
        self.assertAlmostEqual(masked["disp_epe_mean"], 1, places=6)


class Devices(unittest.TestCase):
    def test_one_selected_as_the_tool_says(self):
        devices = bidacl.devices()
        self.assertGreater(len(devices), 0)
        selected = [d for d in devices if d["selected"]]
        self.assertEqual(len(selected), 1)
        listing = subprocess.run([TOOL, "devices"], capture_output=True, text=True, check=True).stdout
        self.assertIn("%s (selected) %s" % (selected[0]["id"], selected[0]["name"]), listing)


if __name__ == "__main__":
    unittest.main(argv=sys.argv)
