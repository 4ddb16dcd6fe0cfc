"""Ctrl-C interrupts a run cleanly.

1. A 30-day run in a child Python process, sent SIGINT after 1.5 s, ends with KeyboardInterrupt within 2 s of the
   signal (the run polls the signal every progress interval, ~0.5 % of the run); the folder it ran in is left
   empty (sunsim.run writes no file).
2. The same with a Python controller (the signal is checked at each call).
3. In-process: SIGINT from a timer thread during sunsim.run raises KeyboardInterrupt in the caller, and the next
   run works.
"""
import os
import signal
import subprocess
import sys
import threading
import time

import pytest

import sunsim

CHILD = r"""
import signal, sys, sunsim
signal.signal(signal.SIGINT, signal.default_int_handler)  # as sigint_default (conftest.py), in the child
# 30 days (well over the 1.5 s before the signal however fast the run: 3 days once took 1.3 s), rows every minute
cfg = sunsim.load_config(sys.argv[1], {"duration_s": 86400 * 30, "output_interval_s": 60})
ctrl = None
if sys.argv[2] == "py":
    class C(sunsim.Controller):
        def step(self, y):
            return {}
    ctrl = C()
print("start", flush=True)
try:
    sunsim.run(cfg, controller=ctrl)
except KeyboardInterrupt as e:
    print("KeyboardInterrupt", type(e).__name__, flush=True)
    sys.exit(42)
print("finished", flush=True)
"""


@pytest.mark.parametrize("kind", ["builtin", "py"])
def test_sigint_in_a_child(root, tmp_path, kind):
    p = subprocess.Popen([sys.executable, "-c", CHILD, str(root / "configs" / "case4000.json"), kind],
                         cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "start"
    time.sleep(1.5)
    p.send_signal(signal.SIGINT)
    t0 = time.monotonic()
    out, err = p.communicate(timeout=30)
    elapsed = time.monotonic() - t0
    assert p.returncode == 42, (out, err)
    assert "KeyboardInterrupt" in out
    assert elapsed < 2.0
    assert os.listdir(tmp_path) == []


def test_sigint_in_process(root, sigint_default):
    cfg = sunsim.load_config(root / "configs" / "case4000.json", {"duration_s": 86400 * 3})
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        sunsim.run(cfg)
    timer.join()
    assert time.monotonic() - t0 < 3
    assert len(sunsim.run(sunsim.load_config(cfg, {"duration_s": 2}))) == 3
