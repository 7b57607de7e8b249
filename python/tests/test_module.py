"""The vesselsim module against the command line: the same log bit for bit, the same tool numbers, the
same errors; stepping, copying, commanding thrusters; arguments of the wrong type or value named."""

import copy
import json
import os
import subprocess
import sys
import tempfile
import threading
import unittest

import vesselsim

SOURCE = os.environ.get("VESSELSIM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("VESSELSIM_BINARY", os.path.join(SOURCE, "build", "app", "vesselsim"))
HEADING = os.path.join(SOURCE, "scenarios", "swath_heading_step_wind_waves.yaml")
ROLL = os.path.join(SOURCE, "scenarios", "swath_roll_decay.yaml")
# What differs between two runs of one scenario: the wall clock, and what names a run folder of the CLI
# (its unique run_id, and files: each file's size and SHA-256, which a folder-less Python run has not).
WALL_CLOCK_KEYS = {"wall_time_s", "real_time_factor", "run_id", "files"}


def have(package):
    try:
        __import__(package)
        return True
    except ImportError:
        return False


def cli(*args, check=True):
    """The built vesselsim binary's stdout (stderr on failure when check is False)."""
    p = subprocess.run([BINARY, *args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"vesselsim {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p


def without_wall_clock(summary):
    return {k: v for k, v in summary.items() if k not in WALL_CLOCK_KEYS}


class RunLikeTheCli(unittest.TestCase):
    def test_a_python_run_writes_the_cli_log_byte_for_byte(self):
        for scenario, seconds in ((HEADING, 15), (ROLL, 20)):
            with tempfile.TemporaryDirectory() as d:
                cli("run", scenario, "-o", os.path.join(d, "cli"), "-q", "--no-plots", "--duration", str(seconds))
                result = vesselsim.run(scenario, simulation__duration_s=seconds, out=os.path.join(d, "py"))
                with open(os.path.join(d, "cli", "log.csv")) as f:
                    cli_log = f.read()
                with open(os.path.join(d, "py", "log.csv")) as f:
                    written = f.read()
                with open(os.path.join(d, "cli", "summary.json")) as f:
                    cli_summary = json.load(f)
            self.assertGreater(len(cli_log.splitlines()), 100)
            self.assertEqual(result.log_csv, cli_log, scenario)
            self.assertEqual(written, cli_log)
            self.assertEqual(without_wall_clock(result.summary), without_wall_clock(cli_summary))
            self.assertIn("wall_time_s", result.summary)

    @unittest.skipUnless(have("pandas"), "pandas is not installed: Result.log (a DataFrame) cannot be built")
    def test_log_is_a_dataframe_of_log_csv(self):
        result = vesselsim.run(ROLL, {"simulation.duration_s": 2})
        header = result.log_csv.splitlines()[0].split(",")
        self.assertEqual(list(result.log.columns), header)
        last = [float(v) for v in result.log_csv.splitlines()[-1].split(",")]
        self.assertEqual(list(result.log.iloc[-1]), last)  # parsed exactly, not to 15 digits

    @unittest.skipUnless(have("numpy"), "numpy is not installed: State.position_ned needs it")
    def test_stepping_with_the_scenario_autopilot_ends_where_the_run_ends(self):
        overrides = {"simulation.duration_s": 5}
        model = vesselsim.load(HEADING, overrides)
        state = model.initial_state()
        model.step(state, model.steps)
        summary = vesselsim.run(HEADING, overrides).summary
        self.assertTrue(state.autopilot)
        self.assertEqual(state.t, summary["final"]["t_s"])
        self.assertEqual(list(state.position_ned), summary["final"]["position_m"])


class Errors(unittest.TestCase):
    def test_an_override_error_names_the_key_and_the_override(self):
        with self.assertRaises(vesselsim.InputError) as caught:
            vesselsim.load(ROLL, {"vessel.payload.mass_kgs": 4.0})
        e = caught.exception
        self.assertIsInstance(e, ValueError)
        self.assertEqual((e.file, e.line), ("override", 0))
        self.assertIn("mass_kgs", e.key)
        self.assertIn("mass_kg", " ".join(d["hint"] for d in e.diagnostics))  # did you mean
        with self.assertRaises(vesselsim.InputError) as wrong_type:
            vesselsim.load(ROLL, {"vessel.payload.mass_kg": "heavy"})
        self.assertEqual(wrong_type.exception.key, "vessel.payload.mass_kg")

    def test_a_file_error_reads_as_the_cli_prints_it(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.yaml")
            with open(ROLL) as f:
                text = f.read()
            with open(bad, "w") as f:
                f.write(text.replace("duration_s: 60", "duration_s: -3"))
            p = cli("validate", bad, check=False)
            with self.assertRaises(vesselsim.InputError) as caught:
                vesselsim.load(bad)
        self.assertEqual(p.returncode, 2)
        self.assertEqual(str(caught.exception), p.stderr.rstrip("\n"))
        self.assertEqual(caught.exception.file, bad)
        self.assertGreater(caught.exception.line, 0)

    def test_wrong_arguments_are_named(self):
        model = vesselsim.load(ROLL)
        state = model.initial_state()
        cases = [(TypeError, "thrust", dict(thrust="abc")), (ValueError, "thrust: expected 4 values", dict(thrust=[1, 2, 3])),
                 (ValueError, "thrust[1]", dict(thrust=[1, float("nan"), 0, 0])), (TypeError, "pwm[0]", dict(pwm=["a", 1, 1, 1])),
                 (ValueError, "thrust, pwm", dict(thrust=[0] * 4, pwm=[1500] * 4)), (TypeError, "n:", dict(n=1.5)),
                 (TypeError, "n:", dict(n=-1))]
        for error, words, kwargs in cases:
            with self.assertRaises(error, msg=kwargs) as caught:
                model.step(state, **kwargs)
            self.assertIn(words, str(caught.exception))
        self.assertEqual(state.step, 0)  # nothing was stepped
        with self.assertRaisesRegex(TypeError, "overrides"):
            vesselsim.load(ROLL, ["vessel.payload.mass_kg", 4])
        with self.assertRaisesRegex(TypeError, "^do: expected a number"):
            vesselsim.wqi(do="x", bod=1, cod=1, an=1, ss=1, ph=7)
        with self.assertRaisesRegex(ValueError, "den"):
            vesselsim.autopilot_analyze(kp=1, ki=0, kd=0, den=[0, 1])
        with self.assertRaisesRegex(ValueError, "state: a State of another model"):
            vesselsim.load(os.path.join(SOURCE, "scenarios", "box_roll_decay.yaml")).step(state)


@unittest.skipUnless(have("numpy"), "numpy is not installed: State arrays need it")
class Stepping(unittest.TestCase):
    def setUp(self):
        self.model = vesselsim.load(HEADING)

    def test_a_copied_state_resumes_identically_and_independently(self):
        a = self.model.initial_state()
        self.model.step(a, 300)
        b, c = a.copy(), copy.copy(a)
        self.model.step(a, 400)
        self.model.step(b, 200)
        self.model.step(b, 200)
        self.assertEqual(c.step, 300)  # untouched by stepping the others
        self.model.step(c, 400, thrust=None)
        for s in (b, c):
            self.assertEqual(s.t, a.t)
            self.assertEqual(list(s.position_ned), list(a.position_ned))
            self.assertEqual(list(s.quaternion), list(a.quaternion))
            self.assertEqual(list(s.nu), list(a.nu))

    def test_thrust_commands_replace_the_autopilot(self):
        names = self.model.thruster_names
        self.assertEqual(len(names), 4)
        state = self.model.initial_state()
        self.model.step(state, 1000, thrust=[8.0, 8.0, 8.0, 8.0])  # 5 s ahead
        self.assertFalse(state.autopilot)
        self.assertEqual(state.status, "ok")
        self.assertAlmostEqual(float(state.thrust[0]), 8.0, delta=0.1)
        self.assertGreater(float(state.nu[0]), 0.3)
        turning = self.model.initial_state()
        self.model.step(turning, 400, thrust=self.model.allocate(0.0, 3.0))
        self.assertGreater(float(turning.nu[5]), 0.05)  # a positive yaw moment turns to starboard
        self.model.step(turning, 10, pwm=[1500] * 4)
        self.assertEqual(list(turning.pwm), [1500.0] * 4)

    def test_initial_state_at_another_heading_and_time(self):
        s = self.model.initial_state(heading=1.0, t=12.3)
        self.assertAlmostEqual(float(s.euler_rad[2]), 1.0, places=12)
        self.assertAlmostEqual(s.t, 12.3, places=9)
        self.assertEqual(s.step, round(12.3 / self.model.dt))

    def test_the_gil_is_released_while_stepping(self):
        state = self.model.initial_state()
        ticks = 0
        worker = threading.Thread(target=self.model.step, args=(state, 3000))
        worker.start()
        while worker.is_alive():
            ticks += 1
        worker.join()
        self.assertEqual(state.step, 3000)
        self.assertGreater(ticks, 1000)  # the main thread ran meanwhile

    def test_a_capsize_stops_the_state_with_its_status(self):
        model = vesselsim.load(ROLL, {"initial.roll_deg": 85, "vessel.payload.mass_kg": 15,
                                      "vessel.payload.position_m": [0.0, 0.0, -1.5]})
        state = model.initial_state()
        model.step(state, 5000)
        self.assertEqual(state.status, "capsized")
        self.assertIn("capsized", state.reason)
        before = state.step
        model.step(state, 10)
        self.assertEqual(state.step, before)


class ToolsLikeTheCli(unittest.TestCase):
    def test_hydrostatics(self):
        expected = json.loads(cli("hydrostatics", ROLL, "--json").stdout)
        self.assertEqual(vesselsim.hydrostatics(ROLL), expected)
        self.assertEqual(vesselsim.load(ROLL).hydrostatics(), expected)
        heavier = vesselsim.hydrostatics(ROLL, {"vessel.payload.mass_kg": 4.0})
        self.assertGreater(heavier["draft_m"], expected["draft_m"])

    def test_wqi(self):
        expected = json.loads(cli("wqi", "--do", "85", "--bod", "3", "--cod", "20", "--an", "0.4", "--ss", "40", "--ph",
                                  "7.1", "--json").stdout)
        self.assertEqual(vesselsim.wqi(do=85, bod=3, cod=20, an=0.4, ss=40, ph=7.1), expected)

    def test_autopilot_analyze(self):
        expected = json.loads(cli("autopilot", "analyze", "--kp", "2", "--ki", "0.1", "--kd", "1", "--json").stdout)
        self.assertEqual(vesselsim.autopilot_analyze(kp=2, ki=0.1, kd=1), expected)
        other = json.loads(cli("autopilot", "analyze", "--num", "0.5", "--den", "2,1", "--kp", "3", "--ki", "0", "--kd",
                               "0.5", "--json").stdout)
        self.assertEqual(vesselsim.autopilot_analyze(kp=3, ki=0, kd=0.5, num=[0.5], den=[2, 1]), other)

    def test_decay_of_a_logged_roll(self):
        with tempfile.TemporaryDirectory() as d:
            result = vesselsim.run(ROLL, simulation__duration_s=30, out=d)
            expected = json.loads(cli("decay", os.path.join(d, "log.csv"), "--signal", "roll_deg", "--json").stdout)
        rows = [line.split(",") for line in result.log_csv.splitlines()]
        column = rows[0].index(expected["signal"])
        t = [float(r[0]) for r in rows[1:]]
        x = [float(r[column]) for r in rows[1:]]
        self.assertEqual(vesselsim.decay(t, x, signal=expected["signal"]), expected)
        self.assertGreater(expected["cycles"], 3)
        with self.assertRaisesRegex(ValueError, "^decay: "):
            vesselsim.decay([0, 1, 2, 3], [0, 0, 0, 0])


class OtherInterpreters(unittest.TestCase):
    def test_every_python3_of_this_minor_version_imports_the_module(self):
        import shutil
        tried = []
        for candidate in {shutil.which("python3"), "/usr/bin/python3", sys.executable} - {None}:
            version = subprocess.run([candidate, "-c", "import sys; print(sys.version_info[:2])"], capture_output=True, text=True)
            if version.stdout.strip() != str(tuple(sys.version_info[:2])):
                continue
            p = subprocess.run([candidate, "-c", f"import vesselsim; print(vesselsim.load({ROLL!r}).dt)"],
                               capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, f"{candidate}: {p.stderr}")
            self.assertEqual(float(p.stdout), vesselsim.load(ROLL).dt)
            tried.append(candidate)
        self.assertIn(sys.executable, tried)


class ImportWithoutNumpy(unittest.TestCase):
    def test_import_works_and_arrays_name_numpy(self):
        code = ("import sys; sys.modules['numpy'] = None; sys.modules['pandas'] = None\n"
                "import vesselsim\n"
                f"m = vesselsim.load({ROLL!r}); s = m.initial_state(); m.step(s, 2)\n"
                "r = vesselsim.run(" + repr(ROLL) + ", simulation__duration_s=0.1)\n"
                "for f in (lambda: s.position_ned, lambda: r.log):\n"
                "    try:\n        f()\n    except ImportError as e:\n        print(e)\n")
        p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        lines = p.stdout.splitlines()
        self.assertEqual(len(lines), 2)
        self.assertIn("numpy", lines[0])
        self.assertIn("pandas", lines[1])


if __name__ == "__main__":
    unittest.main()
